"""Fixtures for the verifier: a valid plan on the tiny database, an UnsatChristmas fixture,
and the shared TravelPlanner database with its 45 annotated train plans (when present)."""

from __future__ import annotations

import copy
import json
from pathlib import Path

import pytest

from tripsmt.planner.db.writer import Writer
from tripsmt.planner.spec import TripSpec
from tripsmt.planner.verify import DataView

from tests.conftest import tiny_spec  # noqa: F401  (the verifier tests import it from here too)


def tiny_plan() -> list[dict]:
    """A plan on tests/conftest.py's tiny database that passes every check for tiny_spec()."""
    return [
        {
            "days": 1,
            "current_city": "from Alpha to Beta",
            "transportation": "Flight Number: F001, from Alpha to Beta, Departure Time: 08:00, Arrival Time: 09:30",
            "breakfast": "-",
            "attraction": "Beta Museum 0, Beta;",
            "lunch": "Beta Diner 0, Beta",
            "dinner": "Beta Diner 1, Beta",
            "accommodation": "Beta Room, Beta",
        },
        {
            "days": 2,
            "current_city": "Beta",
            "transportation": "-",
            "breakfast": "Beta Diner 2, Beta",
            "attraction": "Beta Museum 1, Beta;Beta Museum 2, Beta;",
            "lunch": "Beta Diner 3, Beta",
            "dinner": "Beta Diner 4, Beta",
            "accommodation": "Beta Room, Beta",
        },
        {
            "days": 3,
            "current_city": "from Beta to Alpha",
            "transportation": "Flight Number: F003, from Beta to Alpha, Departure Time: 12:00, Arrival Time: 13:30",
            "breakfast": "Beta Diner 5, Beta",
            "attraction": "Beta Museum 3, Beta;",
            "lunch": "-",
            "dinner": "Alpha Diner 0, Alpha",
            "accommodation": "-",
        },
    ]


@pytest.fixture()
def plan() -> list[dict]:
    return tiny_plan()


@pytest.fixture(scope="session")
def tiny_view(tiny_db) -> DataView:
    return DataView(tiny_db)


# ------------------------------------------------------------ UnsatChristmas
def build_uc_db(path: Path) -> Path:
    """Paris, London, Dubai; weekly flights (weekday 0 = Monday); attractions with categories."""
    with Writer(path, kind="unsatchristmas", source="tests/verify/conftest.py") as w:
        w.states(["France", "United Kingdom", "United Arab Emirates"])
        w.cities([
            {"name": "Paris", "state": "France"},
            {"name": "London", "state": "United Kingdom"},
            {"name": "Dubai", "state": "United Arab Emirates"},
        ])
        flights = []
        for wd in range(7):
            flights += [
                {"flight_number": f"UC001{wd}", "origin": "Paris", "destination": "London", "weekday": wd,
                 "dep_time": "08:00", "arr_time": "09:00", "price": 100 + wd, "airline": "Air France", "nonstop": 1,
                 "new_day": 0},
                {"flight_number": f"UC003{wd}", "origin": "London", "destination": "Paris", "weekday": wd,
                 "dep_time": "18:00", "arr_time": "20:00", "price": 150, "airline": "British Airways", "nonstop": 1,
                 "new_day": 0},
                {"flight_number": f"UC004{wd}", "origin": "London", "destination": "Paris", "weekday": wd,
                 "dep_time": "10:00", "arr_time": "16:00", "price": 40, "airline": "Wizz Air", "nonstop": 0,
                 "new_day": 0},
            ]
        # Paris -> Dubai only on Mondays
        flights.append({"flight_number": "UC0020", "origin": "Paris", "destination": "Dubai", "weekday": 0,
                        "dep_time": "09:00", "arr_time": "18:00", "price": 500, "airline": "Emirates", "nonstop": 1,
                        "new_day": 0})
        w.flights(flights)
        w.attractions([
            {"name": "Louvre", "city": "Paris", "category": "Art museum, Museum"},
            {"name": "Tower of London", "city": "London", "category": "Historical landmark, Castle"},
            {"name": "Hyde Park", "city": "London", "category": "Park"},
            {"name": "Kew Gardens", "city": "London", "category": "Botanical garden, Garden"},
        ])
        w.finish(meal_price_per_person=30, night_price_per_person=100, created_at="2023-01-01T00:00:00+00:00")
    return path


@pytest.fixture(scope="session")
def uc_db(tmp_path_factory) -> Path:
    return build_uc_db(tmp_path_factory.mktemp("uc") / "uc.sqlite")


def uc_spec(**changes) -> TripSpec:
    """Paris -> London, 3 days from Monday 2023-12-25, 2 people."""
    data = {
        "idx": 1,
        "org": "Paris",
        "dest": ["London"],
        "days": 3,
        "visiting_city_number": 1,
        "date": ["2023-12-25", "2023-12-26", "2023-12-27"],
        "people_number": 2,
        "budget": 5000,
        "local_constraint": {"flight rule": None, "airlines": None, "attraction_category": None},
    }
    lc = changes.pop("local_constraint", None)
    data.update(changes)
    if lc:
        data["local_constraint"] = {**data["local_constraint"], **lc}
    return TripSpec.from_dict(data)


def uc_plan() -> list[dict]:
    return [
        {"days": 1, "current_city": "from Paris to London",
         "transportation": "Flight Number: UC0010, from Paris to London, Departure Time: 08:00, Arrival Time: 09:00, "
                           "Airline: Air France",
         "breakfast": "Meal, Paris", "attraction": "Tower of London, London;", "lunch": "Meal, London",
         "dinner": "Meal, London", "accommodation": "Accommodation, London"},
        {"days": 2, "current_city": "London", "transportation": "-", "breakfast": "Meal, London",
         "attraction": "Hyde Park, London;Kew Gardens, London;", "lunch": "Meal, London", "dinner": "Meal, London",
         "accommodation": "Accommodation, London"},
        {"days": 3, "current_city": "from London to Paris",
         "transportation": "Flight Number: UC0032, from London to Paris, Departure Time: 18:00, Arrival Time: 20:00, "
                           "Airline: British Airways",
         "breakfast": "Meal, London", "attraction": "-", "lunch": "Meal, London", "dinner": "Meal, Paris",
         "accommodation": "-"},
    ]


# -------------------------------------------------------------- shared data
@pytest.fixture(scope="session")
def tp_db(shared_tp_db) -> Path:
    """The shared TravelPlanner database (tests/conftest.py imports it once per session)."""
    return shared_tp_db


@pytest.fixture(scope="session")
def tp_view(tp_db) -> DataView:
    return DataView(tp_db)


@pytest.fixture(scope="session")
def train(shared) -> list[tuple[TripSpec, list[dict]]]:
    """The 45 annotated train plans with their specs."""
    out = []
    for line in (shared / "travelplanner" / "queries" / "train.jsonl").read_text().splitlines():
        if line.strip():
            q = json.loads(line)
            plan = q.pop("annotated_plan")
            out.append((TripSpec.from_dict(q), plan))
    return out


@pytest.fixture()
def train_by_idx(train):
    """idx -> (spec, a fresh copy of the plan) for mutating."""
    return {s.idx: (s, copy.deepcopy(p)) for s, p in train}

"""The city-route check when a name is both a state and a city, and for off-length trips."""

from __future__ import annotations

import pytest

from tripsmt.planner.db.writer import Writer
from tripsmt.planner.spec import TripSpec
from tripsmt.planner.verify import verify


@pytest.fixture(scope="module")
def db(tmp_path_factory):
    path = tmp_path_factory.mktemp("city_rule") / "db.sqlite"
    with Writer(path, kind="fixture", source="tests/verify/test_city_rule.py") as w:
        w.states(["Westland", "Eastland"])
        w.cities([
            {"name": "Alpha", "state": "Westland"},
            {"name": "Eastland", "state": "Eastland"},  # a city named like its state
            {"name": "Beta", "state": "Eastland"},
            {"name": "Gamma", "state": "Westland"},
        ])
    return path


def spec(dest: str, days: int, k: int) -> TripSpec:
    return TripSpec.from_dict({
        "org": "Alpha", "dest": dest, "days": days, "visiting_city_number": k,
        "date": [f"2022-03-{d:02d}" for d in range(1, days + 1)], "people_number": 1, "budget": 9000,
    })


def plan(route: list[str]) -> list[dict]:
    """current_city fields for a route of one city per day (travel when the city changes)."""
    days, prev = [], "Alpha"
    for i, city in enumerate(route):
        cc = f"from {prev} to {city}" if city != prev else city
        days.append({"days": i + 1, "current_city": cc, "transportation": "-", "breakfast": "-",
                     "attraction": "-", "lunch": "-", "dinner": "-", "accommodation": "-"})
        prev = city
    return days


def city_rule(s: TripSpec, p: list[dict], db) -> tuple[str, str]:
    r = verify(s, p, db).commonsense["is_reasonable_visiting_city"]
    return r.status, r.reason


def test_state_that_is_also_a_city_is_checked_as_a_state(db):
    s = spec("Eastland", 5, 2)
    assert city_rule(s, plan(["Beta", "Beta", "Eastland", "Eastland", "Alpha"]), db)[0] == "pass"
    status, reason = city_rule(s, plan(["Beta", "Beta", "Gamma", "Gamma", "Alpha"]), db)
    assert status == "fail" and "Gamma" in reason and "Eastland" in reason


def test_four_day_trip_to_a_city_is_not_checked_as_a_state(db):
    with pytest.warns(UserWarning):
        s = spec("Beta", 4, 1)
        s.validate()
    assert city_rule(s, plan(["Beta", "Beta", "Beta", "Alpha"]), db)[0] == "pass"

"""Shared fixtures: a tiny hand-made database, and the ../shared folder when present."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tripsmt.planner.db.writer import Writer
from tripsmt.planner.paths import shared_dir


def build_tiny_db(path: Path) -> Path:
    """Four cities in two states with a little of everything; small enough to reason about by hand.

    Alpha(Westland) <-> Beta(Eastland) by flight on 2022-03-01 and 2022-03-03 and by road;
    Beta <-> Gamma(Eastland) by road only; Delta(Eastland) is reachable from nowhere.
    """
    with Writer(path, kind="fixture", source="tests/conftest.py") as w:
        w.states(["Westland", "Eastland"])
        w.cities(
            [
                {"name": "Alpha", "state": "Westland", "latitude": 40.0, "longitude": -100.0},
                {"name": "Beta", "state": "Eastland", "latitude": 41.0, "longitude": -90.0},
                {"name": "Gamma", "state": "Eastland", "latitude": 42.0, "longitude": -89.0},
                {"name": "Delta", "state": "Eastland", "latitude": 43.0, "longitude": -88.0},
            ]
        )
        w.flights(
            [
                {"flight_number": "F001", "origin": "Alpha", "destination": "Beta", "date": "2022-03-01",
                 "dep_time": "08:00", "arr_time": "09:30", "duration": "1 hours 30 minutes", "price": 100,
                 "distance_km": 850.0},
                {"flight_number": "F002", "origin": "Alpha", "destination": "Beta", "date": "2022-03-01",
                 "dep_time": "19:00", "arr_time": "20:30", "duration": "1 hours 30 minutes", "price": 60,
                 "distance_km": 850.0},
                {"flight_number": "F003", "origin": "Beta", "destination": "Alpha", "date": "2022-03-03",
                 "dep_time": "12:00", "arr_time": "13:30", "duration": "1 hours 30 minutes", "price": 80,
                 "distance_km": 850.0},
            ]
        )
        w.driving(
            [
                {"origin": "Alpha", "destination": "Beta", "duration": "9 hours 10 mins", "distance_km": 900.0},
                {"origin": "Beta", "destination": "Alpha", "duration": "9 hours 12 mins", "distance_km": 905.0},
                {"origin": "Beta", "destination": "Gamma", "duration": "1 hour 5 mins", "distance_km": 100.0},
                {"origin": "Gamma", "destination": "Beta", "duration": "1 hour 5 mins", "distance_km": 100.0},
                {"origin": "Gamma", "destination": "Alpha", "duration": "1 day 2 hours", "distance_km": 2500.0,
                 "flags": "multi_day_drive"},
            ]
        )
        w.restaurants(
            [
                {"name": f"{city} Diner {i}", "city": city, "cuisines": cuisines, "average_cost": cost, "rating": 4.0}
                for city in ("Alpha", "Beta", "Gamma")
                for i, (cuisines, cost) in enumerate(
                    [("American, Cafe", 10), ("Chinese, Tea", 20), ("Italian, Pizza", 30),
                     ("Indian", 15), ("Mexican, BBQ", 25), ("French, Desserts", 40)]
                )
            ]
        )
        w.attractions(
            [{"name": f"{city} Museum {i}", "city": city, "latitude": 0.0, "longitude": 0.0}
             for city in ("Alpha", "Beta", "Gamma") for i in range(4)]
        )
        w.accommodations(
            [
                {"name": "Beta Loft", "city": "Beta", "room_type": "Entire home/apt", "price": 200,
                 "minimum_nights": 1, "maximum_occupancy": 4, "rating": 4.5, "house_rules": "No smoking"},
                {"name": "Beta Room", "city": "Beta", "room_type": "Private room", "price": 50,
                 "minimum_nights": 2, "maximum_occupancy": 1, "rating": 3.0, "house_rules": "No parties & No pets"},
                {"name": "Beta Bunk", "city": "Beta", "room_type": "Shared room", "price": 20,
                 "minimum_nights": 5, "maximum_occupancy": 2, "rating": 2.0, "house_rules": ""},
                {"name": "Gamma House", "city": "Gamma", "room_type": "Entire home/apt", "price": 120,
                 "minimum_nights": 1, "maximum_occupancy": 6, "rating": 4.0, "house_rules": "No visitors"},
                {"name": "Alpha Inn", "city": "Alpha", "room_type": "Private room", "price": 70,
                 "minimum_nights": 1, "maximum_occupancy": 2, "rating": 4.0, "house_rules": ""},
            ]
        )
        w.finish(created_at="2022-01-01T00:00:00+00:00")
    return path


@pytest.fixture(scope="session")
def tiny_db(tmp_path_factory) -> Path:
    return build_tiny_db(tmp_path_factory.mktemp("tiny") / "tiny.sqlite")


@pytest.fixture(scope="session")
def shared() -> Path:
    """The ../shared folder; tests needing it are skipped with the reason when it is absent."""
    path = shared_dir()
    if not (path / "travelplanner").is_dir():
        pytest.skip(f"shared data folder not found at {path} (set TRIPSMT_SHARED)")
    return path


def read_jsonl(path: Path) -> list[dict]:
    return [json.loads(line) for line in Path(path).read_text().splitlines() if line.strip()]


@pytest.fixture(scope="session")
def shared_tp_db(shared, tmp_path_factory) -> Path:
    """The shared TravelPlanner folder imported once per session."""
    from tripsmt.planner.db.travelplanner import import_travelplanner

    out = tmp_path_factory.mktemp("shared_tp") / "travelplanner.sqlite"
    import_travelplanner(shared / "travelplanner" / "database", out)
    return out


@pytest.fixture(scope="session")
def shared_uc_db(shared, tmp_path_factory) -> Path:
    """The shared UnsatChristmas folder imported once per session."""
    from tripsmt.planner.db.unsatchristmas import import_unsatchristmas

    out = tmp_path_factory.mktemp("shared_uc") / "unsatchristmas.sqlite"
    import_unsatchristmas(shared / "unsatchristmas" / "database", out)
    return out

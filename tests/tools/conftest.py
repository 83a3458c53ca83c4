"""Two more small databases for the tools tests (the shared ``tiny_db`` lives in tests/conftest.py).

* ``multi_db`` - a 5-day, two-city round trip Alpha -> Beta -> Gamma -> Alpha is possible
  (flight, taxi, flight); the other order is not (nothing reaches Gamma from Alpha).
* ``xmas_db`` - UnsatChristmas-shaped: weekly flights with airlines, non-stop and next-day
  arrivals, attractions with categories, flat-priced restaurants and lodging.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from tripsmt.planner.db.writer import Writer


def build_multi_db(path: Path) -> Path:
    with Writer(path, kind="fixture", source="tests/tools/conftest.py") as w:
        w.states(["Westland", "Eastland"])
        w.cities([
            {"name": "Alpha", "state": "Westland"},
            {"name": "Beta", "state": "Eastland"},
            {"name": "Gamma", "state": "Eastland"},
        ])
        w.flights([
            {"flight_number": "M001", "origin": "Alpha", "destination": "Beta", "date": "2022-03-01",
             "dep_time": "08:00", "arr_time": "09:30", "price": 100},
            {"flight_number": "M002", "origin": "Gamma", "destination": "Alpha", "date": "2022-03-05",
             "dep_time": "10:00", "arr_time": "11:30", "price": 90},
        ])
        w.driving([
            {"origin": "Beta", "destination": "Gamma", "duration": "1 hour 30 mins", "distance_km": 120.0},
            {"origin": "Gamma", "destination": "Beta", "duration": "1 hour 30 mins", "distance_km": 120.0},
        ])
        w.restaurants([
            {"name": f"{c} Grill {i}", "city": c, "cuisines": cu, "average_cost": cost, "rating": 4.0}
            for c in ("Beta", "Gamma")
            for i, (cu, cost) in enumerate(zip(["American", "Italian", "Chinese", "Indian", "French", "Mexican"] * 2,
                                               range(10, 34, 2)))
        ])
        w.attractions([{"name": f"{c} Park {i}", "city": c} for c in ("Beta", "Gamma") for i in range(4)])
        w.accommodations([
            {"name": "Beta Flat", "city": "Beta", "room_type": "Entire home/apt", "price": 80, "minimum_nights": 1,
             "maximum_occupancy": 4, "rating": 4.0, "house_rules": "No smoking"},
            {"name": "Gamma Flat", "city": "Gamma", "room_type": "Entire home/apt", "price": 70, "minimum_nights": 1,
             "maximum_occupancy": 4, "rating": 4.0, "house_rules": "No pets"},
        ])
        w.finish(created_at="2022-01-01T00:00:00+00:00")
    return path


def build_xmas_db(path: Path) -> Path:
    with Writer(path, kind="unsatchristmas", source="tests/tools/conftest.py") as w:
        w.states(["France", "United Kingdom", "United Arab Emirates"])
        w.cities([
            {"name": "Paris", "state": "France"},
            {"name": "London", "state": "United Kingdom"},
            {"name": "Dubai", "state": "United Arab Emirates"},
        ])
        base = [
            ("AF1", "Paris", "London", "Air France", "08:00", "09:10", 1, 0, 120),
            ("BA2", "Paris", "London", "British Airways", "14:00", "15:10", 1, 0, 100),
            ("TK3", "London", "Dubai", "Turkish Airlines", "06:00", "18:00", 0, 0, 300),
            ("EK4", "London", "Dubai", "Emirates", "20:35", "06:50", 1, 1, 500),
            ("EK5", "Dubai", "Paris", "Emirates", "09:00", "14:00", 1, 0, 450),
        ]
        w.flights([
            {"flight_number": n, "origin": o, "destination": d, "airline": a, "dep_time": dep, "arr_time": arr,
             "nonstop": ns, "new_day": nd, "weekday": wd, "price": p + 10 * wd}
            for n, o, d, a, dep, arr, ns, nd, p in base
            for wd in range(7)
        ])
        w.restaurants([{"name": f"{c} Restaurant", "city": c, "cuisines": "", "average_cost": 30, "rating": None}
                       for c in ("Paris", "London", "Dubai")])
        w.attractions([
            {"name": "Louvre", "city": "Paris", "category": "Art museum"},
            {"name": "Tuileries", "city": "Paris", "category": "Park, Garden"},
            {"name": "British Museum", "city": "London", "category": "History museum"},
            {"name": "Hyde Park", "city": "London", "category": "Park"},
            {"name": "Dubai Mall", "city": "Dubai", "category": "Shopping mall"},
        ])
        w.accommodations([
            {"name": f"{c} Lodging", "city": c, "room_type": "Private room", "price": 100, "minimum_nights": 1,
             "maximum_occupancy": 1, "rating": None, "house_rules": ""}
            for c in ("Paris", "London", "Dubai")
        ])
        w.finish(created_at="2023-12-01T00:00:00+00:00")
    return path


@pytest.fixture(scope="session")
def multi_db(tmp_path_factory) -> Path:
    return build_multi_db(tmp_path_factory.mktemp("multi") / "multi.sqlite")


@pytest.fixture(scope="session")
def xmas_db(tmp_path_factory) -> Path:
    return build_xmas_db(tmp_path_factory.mktemp("xmas") / "xmas.sqlite")

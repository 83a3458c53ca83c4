"""Small databases for the repair tests, each made so one reason type can be told by hand.

``repair_db`` (TravelPlanner-shaped, 3-day trips from Alpha, 2022-03-01 … 03-03):

* Beta (Eastland): flights both ways and a 900 km road; an entire home ($100/night, sleeps 4,
  no pets) and a private room ($50, sleeps 2, no parties); restaurants of every cuisine.
* Gamma (Eastland): road only (300 km), no flight; a shared room ($30, sleeps 2) and an entire
  home ($200); restaurants without French food.
* Delta (Eastland): flights only (no road); one entire home ($80); a single restaurant.
* North1 … North5 (Northland): a state of five cities, linked by road to Alpha and to each other,
  with entire homes only (for the long-core summary).

``xmas_db`` (UnsatChristmas-shaped, weekly flights with airlines and non-stop flags):
Paris <-> London (Air France non-stop, Budget Air with stops), London <-> Dubai (Emirates
non-stop), Paris <-> Dubai (Gulf Air with stops only); Dubai has a Botanical garden,
Paris and London have none.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from tripsmt.planner.db.writer import Writer

DATES = ["2022-03-01", "2022-03-02", "2022-03-03"]


def _spec(dest="Beta", budget=2000, people=1, **lc) -> dict:
    keys = {"house_rule": "house rule", "room_type": "room type"}
    local = {"house rule": None, "cuisine": None, "room type": None, "transportation": None}
    local.update({keys.get(k, k): v for k, v in lc.items()})
    return {"org": "Alpha", "dest": dest, "days": 3, "visiting_city_number": 1, "date": list(DATES),
            "people_number": people, "local_constraint": local, "budget": budget, "idx": 1}


def build_repair_db(path: Path) -> Path:
    north = [f"North{i}" for i in range(1, 6)]
    with Writer(path, kind="fixture", source="tests/repair/conftest.py") as w:
        w.states(["Westland", "Eastland", "Northland"])
        w.cities([{"name": "Alpha", "state": "Westland"}]
                 + [{"name": c, "state": "Eastland"} for c in ("Beta", "Gamma", "Delta")]
                 + [{"name": c, "state": "Northland"} for c in north])
        w.flights([
            {"flight_number": "R100", "origin": "Alpha", "destination": "Beta", "date": "2022-03-01",
             "dep_time": "08:00", "arr_time": "09:30", "price": 150},
            {"flight_number": "R101", "origin": "Beta", "destination": "Alpha", "date": "2022-03-03",
             "dep_time": "18:00", "arr_time": "19:30", "price": 140},
            {"flight_number": "R200", "origin": "Alpha", "destination": "Delta", "date": "2022-03-01",
             "dep_time": "07:00", "arr_time": "08:00", "price": 120},
            {"flight_number": "R201", "origin": "Delta", "destination": "Alpha", "date": "2022-03-03",
             "dep_time": "20:00", "arr_time": "21:00", "price": 110},
        ])
        roads = [("Alpha", "Beta", 900), ("Alpha", "Gamma", 300)]
        roads += [("Alpha", c, 200 + 10 * i) for i, c in enumerate(north)]
        roads += [(a, b, 50) for a in north for b in north if a < b]
        w.driving([{"origin": a, "destination": b, "duration": f"{max(1, km // 90)} hours 5 mins", "distance_km": float(km)}
                   for x, y, km in roads for a, b in ((x, y), (y, x))])
        cuisines = ["American", "Chinese", "Italian", "Indian", "Mexican", "French", "Mediterranean"]
        rows = []
        for city, menu in (("Beta", cuisines), ("Gamma", [c for c in cuisines if c != "French"]),
                           *[(c, cuisines) for c in north]):
            for i in range(10):
                rows.append({"name": f"{city} Kitchen {i}", "city": city, "cuisines": menu[i % len(menu)],
                             "average_cost": 10 + i, "rating": 4.0})
        rows.append({"name": "Delta Diner", "city": "Delta", "cuisines": "American", "average_cost": 12, "rating": 4.0})
        w.restaurants(rows)
        w.attractions([{"name": f"{c} Sight {i}", "city": c} for c in ("Beta", "Gamma", "Delta", *north)
                       for i in range(4)])
        stays = [
            ("Beta Home", "Beta", "Entire home/apt", 100, 4, "No pets"),
            ("Beta Room", "Beta", "Private room", 50, 2, "No parties"),
            ("Gamma Bunk", "Gamma", "Shared room", 30, 2, ""),
            ("Gamma Villa", "Gamma", "Entire home/apt", 200, 6, ""),
            ("Delta House", "Delta", "Entire home/apt", 80, 4, ""),
        ] + [(f"{c} Flat", c, "Entire home/apt", 60, 4, "") for c in north]
        w.accommodations([{"name": n, "city": c, "room_type": t, "price": p, "minimum_nights": 1,
                           "maximum_occupancy": occ, "rating": 4.0, "house_rules": rules}
                          for n, c, t, p, occ, rules in stays])
        w.finish(created_at="2022-01-01T00:00:00+00:00")
    return path


def build_xmas_db(path: Path) -> Path:
    with Writer(path, kind="unsatchristmas", source="tests/repair/conftest.py") as w:
        w.states(["France", "United Kingdom", "United Arab Emirates"])
        w.cities([{"name": "Paris", "state": "France"}, {"name": "London", "state": "United Kingdom"},
                  {"name": "Dubai", "state": "United Arab Emirates"}])
        base = [
            ("AF1", "Paris", "London", "Air France", "08:00", "09:10", 1, 300),
            ("BU1", "Paris", "London", "Budget Air", "10:00", "14:10", 0, 80),
            ("AF2", "London", "Paris", "Air France", "18:00", "19:10", 1, 300),
            ("BU2", "London", "Paris", "Budget Air", "15:00", "19:10", 0, 80),
            ("EK1", "London", "Dubai", "Emirates", "09:00", "18:00", 1, 500),
            ("EK2", "Dubai", "London", "Emirates", "08:00", "13:00", 1, 500),
            ("GF1", "Paris", "Dubai", "Gulf Air", "07:00", "17:00", 0, 400),
            ("GF2", "Dubai", "Paris", "Gulf Air", "09:00", "19:00", 0, 400),
        ]
        w.flights([{"flight_number": f"{n}{wd}", "origin": o, "destination": d, "airline": a, "dep_time": dep,
                    "arr_time": arr, "nonstop": ns, "new_day": 0, "weekday": wd, "price": p}
                   for n, o, d, a, dep, arr, ns, p in base for wd in range(7)])
        w.attractions([
            {"name": "Louvre", "city": "Paris", "category": "Art museum"},
            {"name": "Orsay", "city": "Paris", "category": "Art museum"},
            {"name": "Tuileries", "city": "Paris", "category": "Park"},
            {"name": "British Museum", "city": "London", "category": "History museum"},
            {"name": "Hyde Park", "city": "London", "category": "Park"},
            {"name": "Tower", "city": "London", "category": "Castle"},
            {"name": "Miracle Garden", "city": "Dubai", "category": "Botanical garden"},
            {"name": "Dubai Mall", "city": "Dubai", "category": "Shopping mall"},
            {"name": "Creek", "city": "Dubai", "category": "Park"},
        ])
        w.finish(created_at="2023-12-01T00:00:00+00:00", meal_price_per_person=30, night_price_per_person=100)
    return path


XMAS_DATES = ["2023-12-25", "2023-12-26", "2023-12-27"]


def xmas_spec(dest=("London",), budget=5000, people=1, **lc) -> dict:
    local = {"flight rule": None, "airlines": None, "attraction_category": None}
    local.update({{"flight_rule": "flight rule"}.get(k, k): v for k, v in lc.items()})
    days = 3 if len(dest) == 1 else 5
    dates = XMAS_DATES if days == 3 else ["2023-12-25", "2023-12-26", "2023-12-27", "2023-12-28", "2023-12-29"]
    return {"org": "Paris", "dest": list(dest), "days": days, "visiting_city_number": len(dest), "date": dates,
            "people_number": people, "local_constraint": local, "budget": budget, "idx": 7}


@pytest.fixture(scope="session")
def repair_db(tmp_path_factory) -> Path:
    return build_repair_db(tmp_path_factory.mktemp("repair") / "repair.sqlite")


@pytest.fixture(scope="session")
def xmas_db(tmp_path_factory) -> Path:
    return build_xmas_db(tmp_path_factory.mktemp("xmas_repair") / "xmas.sqlite")


@pytest.fixture
def spec_of():
    from tripsmt.planner.spec import TripSpec

    return lambda **kw: TripSpec.from_dict(_spec(**kw))


@pytest.fixture
def xspec_of():
    from tripsmt.planner.spec import TripSpec

    return lambda **kw: TripSpec.from_dict(xmas_spec(**kw))

"""The encoder's reading of the timeline rules: where a travel day's items may be, which drive
departures are offered, the daily driving limit, and plans that the independent verifier's
timeline checks pass (with the times the result states)."""

from __future__ import annotations

import sqlite3

import pytest

from tests.conftest import build_tiny_db
from tripsmt.planner.encode.timeline import ITEMS, NEW, OLD, drive_departures, places
from tripsmt.planner.paths import demo_db, resource_dir
from tripsmt.planner.rules import DRIVE_EARLIEST, DRIVE_LATEST, TIMELINE, TRAVELPLANNER, WINDOWS
from tripsmt.planner.solve import solve, solve_and_verify
from tripsmt.planner.spec import TripSpec, load_specs
from tripsmt.planner.verify import verify

from .test_sections import spec


def test_places_follow_the_windows():
    # leave at 12:30, land at 14:00: breakfast, the sight and lunch before; dinner after; a sight
    # after landing too (14:00 + 2 h <= 18:00)
    where = dict(zip(ITEMS, places(TIMELINE, 12 * 60 + 30, 14 * 60)))
    assert where == {"breakfast": {OLD}, "lunch": {OLD}, "dinner": {NEW}, "attraction": {OLD, NEW}}
    # a ten-hour drive from 11:00: lunch on the way (neither city)
    assert dict(zip(ITEMS, places(TIMELINE, 11 * 60, 21 * 60)))["lunch"] == frozenset()
    # landing after midnight: nothing in the city reached that day
    assert all(NEW not in w for w in places(TIMELINE, 22 * 60, 25 * 60))


@pytest.mark.parametrize("minutes", range(0, 18 * 60, 7))
def test_the_departures_offered_lose_no_meal(minutes):
    # every departure a drive could take is matched by an offered one that allows at least as
    # much everywhere, and no offered one is matched by another
    offered = drive_departures(TIMELINE, minutes)
    assert offered and all(DRIVE_EARLIEST <= d for d in offered)
    if DRIVE_EARLIEST + minutes > DRIVE_LATEST:
        assert offered == [DRIVE_EARLIEST]  # too long for a day: the daily limit excludes it
        return
    kept = [places(TIMELINE, d, d + minutes) for d in offered]
    for d in range(DRIVE_EARLIEST, DRIVE_LATEST - minutes + 1, 5):
        here = places(TIMELINE, d, d + minutes)
        assert any(all(a <= b for a, b in zip(here, k)) for k in kept), (minutes, d)
    for i, a in enumerate(kept):
        assert not any(i != j and all(x <= y for x, y in zip(a, b)) for j, b in enumerate(kept))
    assert drive_departures(TRAVELPLANNER, minutes) == [8 * 60]


def _long_drives(tmp_path) -> str:
    db = build_tiny_db(tmp_path / "long.sqlite")
    conn = sqlite3.connect(db)
    conn.execute("UPDATE driving SET duration = '13 hours 5 mins', duration_minutes = 785 WHERE distance_km > 800")
    conn.commit()
    conn.close()
    return str(db)


def test_a_drive_longer_than_a_day_allows_is_refused_under_its_label(tmp_path):
    db = _long_drives(tmp_path)
    s = spec(budget=5000, lc={"transportation": "no flight"})
    r = solve(s, db)
    assert r.status == "unsat" and "daily_driving" in r.core
    assert "12 h" in r.reasons["daily_driving"]
    assert solve(s, db, rules=TRAVELPLANNER).status == "sat"  # TravelPlanner's rules do not mind


def test_a_meal_on_the_way_is_not_planned_and_no_fallback(tiny_db):
    # no flights: a 9 h 10 min drive reaches Beta at 15:10 at the earliest - no breakfast or lunch
    # there on day 1 - and that is the timeline's doing, not a fallback: no warning
    s = spec(budget=5000, lc={"transportation": "no flight"})
    r = solve_and_verify(s, tiny_db)
    assert r.verified and r.warnings == []
    day1 = r.plan[0]
    assert day1["lunch"] == "-" and day1["breakfast"] == "-"
    (leg,) = r.timeline["days"][0]["legs"]
    assert leg["mode"] in ("self-driving", "taxi") and leg["depart"] >= "06:00" and leg["arrive"] <= "23:00"


def test_meals_on_the_way_are_priced_in_the_objective_not_in_the_plan(tiny_db):
    import z3

    from tripsmt.planner.encode.legs import legs

    from .test_cheapest import encoded

    p, _ = encoded(spec(budget=5000, lc={"transportation": "no flight"}), tiny_db)
    value = {id(b): c for b, c in p.v["on_way_meals"]}
    cheapest_beta = 10 * 100  # Beta Diner 0: $10, one traveller
    for o in (o for leg in legs(p) for o in leg):
        missed = sum(1 for w in o.where[:3] if not w)
        assert value.get(id(o.var), 0) == missed * cheapest_beta, o
    assert all(isinstance(b, z3.BoolRef) for b, _ in p.cost_pairs())  # the plan's price leaves them out


@pytest.mark.parametrize("name", ["demo_trip.json", "demo_trip_multi.json", "demo_trip_tight.json"])
def test_timeline_plans_pass_the_independent_timeline_checks(name):
    for trip in load_specs(resource_dir("examples") / name):
        for prefer in ("fastest", "cheapest", "balanced"):
            r = solve(trip, demo_db(), prefer=prefer)
            if r.status != "sat":
                continue
            v = verify(trip, r.plan, demo_db(), rules=TIMELINE, times=r.timeline)
            assert v.passed, (name, prefer, v.reasons())
            assert all(r.status == "pass" for r in v.timeline.values())


def test_the_florida_demo_takes_no_thirteen_hour_taxi():
    # the README's request: 5 days, 3 people, Atlanta to 2 cities in Florida, $7,900, entire homes
    # that allow parties - it began with 'Atlanta -> Miami, Taxi, 13 hours 22 mins, $2,087'
    trip = TripSpec.from_dict({"org": "Atlanta", "dest": "Florida", "days": 5, "visiting_city_number": 2,
                               "date": ["2022-03-16", "2022-03-17", "2022-03-18", "2022-03-19", "2022-03-20"],
                               "people_number": 3, "budget": 7900,
                               "local_constraint": {"house rule": "parties", "room type": "entire room"}})
    r = solve_and_verify(trip, demo_db())
    assert r.verified and r.optimal
    legs = [leg for d in r.timeline["days"] for leg in d["legs"]]
    assert all(leg["mode"] == "flight" or leg["minutes"] <= 12 * 60 for leg in legs)
    assert not any(leg["mode"] == "taxi" and leg["minutes"] > 13 * 60 for leg in legs)


def test_the_plans_times_are_in_its_json(tiny_db):
    r = solve(spec(budget=5000), tiny_db)
    t = r.to_dict()["timeline"]
    assert t["rules"] == TIMELINE and "floating local times" in t["convention"]
    days = t["days"]
    assert [d["day"] for d in days] == [1, 2, 3] and [d["date"] for d in days] == spec().date
    flight = days[0]["legs"][0]
    assert {"mode", "from", "to", "depart", "arrive", "minutes", "cost", "flight_number"} <= set(flight)
    for d in days:
        for item in d["items"]:
            w = WINDOWS[item["kind"]]
            assert item["window"] == [f"{w.start // 60:02d}:{w.start % 60:02d}", f"{w.end // 60:02d}:{w.end % 60:02d}"]
            assert item["start"] < item["end"]
    (stay,) = t["stays"]
    assert stay["city"] == "Beta" and stay["nights"] == 2 and stay["check_in"] == spec().date[0]
    assert stay["check_out"] == spec().date[2] and stay["cost"] > 0 and "house_rules" in stay

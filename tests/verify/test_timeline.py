"""The verifier's timeline checks (tripsmt's rules: days that fit in a day), on the tiny database.

Each rule has a test that breaks it and one that keeps it; the stated-times check is fed the
solver's own timeline and then that timeline spoiled one way at a time. The planted-data tests
show the checks read the raw values (a drive's duration text, a flight's times as imported), not
the importer's minute columns.
"""

from __future__ import annotations

import copy
import sqlite3

import pytest

from tests.conftest import build_tiny_db
from tests.verify.conftest import tiny_plan, tiny_spec
from tripsmt.planner import rules
from tripsmt.planner.verify import verify
from tripsmt.planner.verify.timeline import schedule

DRIVE_OUT = "Self-driving, from Alpha to Beta, duration: 9 hours 10 mins, distance: 900 km, cost: 45"
DRIVE_BACK = "Self-driving, from Beta to Alpha, duration: 9 hours 12 mins, distance: 905 km, cost: 45"


def planted(tmp_path, *statements: str):
    """A copy of the tiny database with ``statements`` run on it."""
    db = build_tiny_db(tmp_path / "planted.sqlite")
    conn = sqlite3.connect(db)
    for sql in statements:
        assert conn.execute(sql).rowcount > 0, sql
    conn.commit()
    conn.close()
    return db


def timeline(plan, db, **kw):
    v = verify(tiny_spec(), plan, db, rules="timeline", **kw)
    return {k: r.status for k, r in v.timeline.items()}, v


def test_the_tiny_plan_fits_its_days(tiny_db):
    # day 1 lands at 09:30 (lunch, dinner, a sight after), day 3 leaves at 12:00 (breakfast and a
    # sight before, dinner at home after 13:30)
    status, v = timeline(tiny_plan(), tiny_db)
    assert status == {"valid_daily_driving": "pass", "valid_day_times": "pass", "valid_stated_times": "n/a"}
    assert v.passed and v.rules == "timeline"


def test_travelplanner_rules_run_no_timeline_check(tiny_db):
    v = verify(tiny_spec(), tiny_plan(), tiny_db)
    assert v.timeline == {} and v.rules == "travelplanner" and "timeline" not in v.to_dict()


# ------------------------------------------------------------------ nothing while you are not there
def test_no_dinner_in_the_city_left_after_the_departure(tiny_db):
    plan = tiny_plan()
    plan[2]["dinner"] = "Beta Diner 4, Beta"  # the flight left Beta at 12:00
    plan[1]["dinner"] = "Beta Diner 6, Beta"
    status, v = timeline(plan, tiny_db)
    assert status["valid_day_times"] == "fail" and not v.passed
    assert "day 3" in v.timeline["valid_day_times"].reason and "12:00 departure" in v.timeline["valid_day_times"].reason


def test_no_lunch_in_the_city_reached_before_landing(tiny_db):
    plan = tiny_plan()
    plan[0]["transportation"] = ("Flight Number: F002, from Alpha to Beta, Departure Time: 19:00, "
                                 "Arrival Time: 20:30")  # lands at 20:30: lunch in Beta cannot be
    status, v = timeline(plan, tiny_db)
    assert status["valid_day_times"] == "fail"
    assert "after arriving at 20:30" in v.timeline["valid_day_times"].reason


def test_a_sight_needs_its_two_hours_before_the_departure(tiny_db):
    plan = tiny_plan()
    plan[2]["attraction"] = "Beta Museum 3, Beta;Beta Museum 4, Beta;"  # two sights and breakfast before 12:00
    status, v = timeline(plan, tiny_db)
    assert status["valid_day_times"] == "fail"


def test_a_stay_day_holds_only_what_fits(tiny_db):
    plan = tiny_plan()
    plan[1]["attraction"] = ";".join(f"Beta Museum {i}, Beta" for i in range(5)) + ";"  # 10 hours of sights
    status, _ = timeline(plan, tiny_db)
    assert status["valid_day_times"] == "fail"


# ------------------------------------------------------------------ drives
def test_a_drive_leaves_no_earlier_than_six(tiny_db):
    # a 9 h 10 min drive arrives at 15:10 at the earliest: lunch in Beta cannot be (without the
    # 06:00 rule it could leave at 01:00 and arrive for lunch)
    plan = tiny_plan()
    plan[0]["transportation"] = DRIVE_OUT
    status, v = timeline(plan, tiny_db)
    assert status["valid_day_times"] == "fail" and "after arriving at 15:10" in v.timeline["valid_day_times"].reason
    plan[0]["lunch"] = "-"
    assert timeline(plan, tiny_db)[0]["valid_day_times"] == "pass"


def test_a_drive_arrives_by_eleven(tiny_db):
    # dinner in Beta (18:00-19:00) and then 9 h 12 min on the road: arrival after 23:00
    plan = tiny_plan()
    plan[2].update(transportation=DRIVE_BACK, dinner="Beta Diner 4, Beta")
    plan[1]["dinner"] = "Beta Diner 6, Beta"
    status, v = timeline(plan, tiny_db)
    assert status["valid_day_times"] == "fail" and "after 23:00" in v.timeline["valid_day_times"].reason


def test_no_day_holds_more_than_twelve_hours_of_driving(tmp_path):
    db = planted(tmp_path, "UPDATE driving SET duration = '13 hours 5 mins' WHERE origin = 'Alpha' AND destination = 'Beta'")
    plan = tiny_plan()
    plan[0].update(transportation=DRIVE_OUT.replace("9 hours 10", "13 hours 5"), lunch="-", attraction="-")
    plan[2]["transportation"] = DRIVE_BACK  # breakfast and a sight in Beta, then 9 h 12 min: dinner at home
    status, v = timeline(plan, db)
    assert status["valid_daily_driving"] == "fail"
    assert "day 1: 13 h 05 min of self-driving" in v.timeline["valid_daily_driving"].reason
    assert verify(tiny_spec(), plan, db).passed  # TravelPlanner's rules do not mind


# ------------------------------------------------------------------ the raw data, not the importer's
def test_the_drive_duration_is_read_from_its_text(tmp_path):
    # a planted duration_minutes (derived) of 5 hours: the raw text still says 13 hours
    db = planted(tmp_path, "UPDATE driving SET duration = '13 hours 5 mins', duration_minutes = 300 "
                           "WHERE origin = 'Alpha' AND destination = 'Beta'")
    plan = tiny_plan()
    plan[0].update(transportation=DRIVE_OUT.replace("9 hours 10", "13 hours 5"), lunch="-", attraction="-")
    assert timeline(plan, db)[0]["valid_daily_driving"] == "fail"


def test_flight_times_are_read_as_imported(tmp_path):
    # planted minute columns (derived) that would let lunch happen after a late flight
    db = planted(tmp_path, "UPDATE flights SET dep_minute = 360, arr_minute = 420 WHERE flight_number = 'F002'")
    plan = tiny_plan()
    plan[0]["transportation"] = "Flight Number: F002, from Alpha to Beta, Departure Time: 19:00, Arrival Time: 20:30"
    assert timeline(plan, db)[0]["valid_day_times"] == "fail"


def test_the_solver_planning_on_planted_data_is_caught(tmp_path):
    # the solver reads duration_minutes: told the 13-hour drive takes 5 hours, it drives it; the
    # verifier reads the duration text and refuses the plan
    from tripsmt.planner.solve import solve_and_verify

    db = planted(tmp_path, "UPDATE driving SET duration = '13 hours 5 mins', duration_minutes = 300 WHERE distance_km > 800",
                 "DELETE FROM flights")
    r = solve_and_verify(tiny_spec(budget=5000), db, prefer="fastest")
    assert r.status == "sat" and not r.verified
    assert r.verdict.timeline["valid_daily_driving"].status == "fail"


# ------------------------------------------------------------------ the times a plan states
@pytest.fixture()
def solved(tiny_db):
    from tripsmt.planner.solve import solve

    r = solve(tiny_spec(), tiny_db, prefer="fastest")
    assert r.status == "sat"
    return r


def test_the_solvers_times_pass(solved, tiny_db):
    status, v = timeline(solved.plan, tiny_db, times=solved.timeline)
    assert status == {"valid_daily_driving": "pass", "valid_day_times": "pass", "valid_stated_times": "pass"}


def _day(times, n):
    return next(d for d in times["days"] if d["day"] == n)


def _spoiled(solved, change):
    times = copy.deepcopy(solved.timeline)
    change(times)
    return times


@pytest.mark.parametrize("what, change", [
    ("a flight at other times", lambda t: _day(t, 1)["legs"][0].update(depart="07:00")),
    ("a meal outside its window", lambda t: next(i for i in _day(t, 2)["items"] if i["kind"] == "lunch").update(
        start="16:00", end="17:00")),
    ("two items at once", lambda t: [i.update(start="12:30" if i["kind"] == "lunch" else "11:30", end="13:30")
                                     for i in _day(t, 2)["items"] if i["kind"] in ("lunch", "attraction")]),

    ("an item the plan does not have", lambda t: _day(t, 2)["items"][0].update(name="Nowhere Diner")),
    ("a leg the plan does not have", lambda t: _day(t, 2)["legs"].append(dict(_day(t, 1)["legs"][0]))),
])
def test_spoiled_times_fail(solved, tiny_db, what, change):
    status, v = timeline(solved.plan, tiny_db, times=_spoiled(solved, change))
    assert status["valid_stated_times"] == "fail", what
    assert not v.passed


def test_an_item_stated_while_the_traveller_is_away_fails(solved, tiny_db):
    # a sight in Beta from 14:00 to 16:00 on day 3 - inside its window, but the flight left at noon
    plan = copy.deepcopy(solved.plan)
    plan[2]["attraction"] = "Beta Museum 3, Beta;"
    times = copy.deepcopy(solved.timeline)
    day = _day(times, 3)
    day["items"] = [i for i in day["items"] if i["kind"] != "attraction"]
    day["items"].append({"kind": "attraction", "name": "Beta Museum 3", "city": "Beta", "start": "14:00", "end": "16:00"})
    status, v = timeline(plan, tiny_db, times=times)
    assert status["valid_stated_times"] == "fail" and "while the traveller is not there" in \
        v.timeline["valid_stated_times"].reason
    _day(times, 3)["items"][-1].update(start="09:30", end="11:30")
    assert timeline(plan, tiny_db, times=times)[0]["valid_stated_times"] == "pass"


def test_a_drive_stated_shorter_than_it_is_fails(tiny_db):
    plan = tiny_plan()
    plan[0].update(transportation=DRIVE_OUT, lunch="-", attraction="-")
    times = {"days": [{"day": 1, "legs": [{"mode": "self-driving", "from": "Alpha", "to": "Beta", "depart": "06:00",
                                            "arrive": "12:00"}], "items": []},
                      {"day": 2, "legs": [], "items": []},
                      {"day": 3, "legs": [{"mode": "flight", "from": "Beta", "to": "Alpha", "depart": "12:00",
                                            "arrive": "13:30"}], "items": []}]}
    status, v = timeline(plan, tiny_db, times=times)
    assert status["valid_stated_times"] == "fail" and "9 h 10 min drive" in v.timeline["valid_stated_times"].reason
    _day(times, 1)["legs"][0]["arrive"] = "15:10"
    assert timeline(plan, tiny_db, times=times)[0]["valid_stated_times"] == "pass"
    _day(times, 1)["legs"][0].update(depart="05:00", arrive="14:10")  # before 06:00
    assert timeline(plan, tiny_db, times=times)[0]["valid_stated_times"] == "fail"


# ------------------------------------------------------------------ the windows themselves
def test_the_windows_fit_together_as_the_rules_say():
    # earliest slots do not overlap, nor do latest slots: one item fitting alone in the city left
    # (or reached) fits with the others there - what the encoder's per-item rule relies on
    w = rules.WINDOWS
    first = sorted((x.start, x.earliest_end) for x in w.values())
    last = sorted((x.latest_start, x.end) for x in w.values())
    for spans in (first, last):
        assert all(a[1] <= b[0] for a, b in zip(spans, spans[1:])), spans
    for depart in range(0, 24 * 60, 15):  # whatever fits alone before a departure fits together
        alone = [k for k, x in w.items() if x.earliest_end <= depart]
        assert schedule(alone, 0, depart) is not None, depart
    for arrive in range(0, 24 * 60, 15):
        alone = [k for k, x in w.items() if arrive <= x.latest_start]
        assert schedule(alone, arrive, 24 * 60) is not None, arrive

"""The verifier is independent of the importer's derived values, not only of the solver's code.

Each test plants a deliberately wrong *derived* value in a copy of a database (a drive cost,
``duration_minutes``, a row flag, a link table, a minute-of-day, a dated flight's weekday) and
shows that the verdict follows the raw data as imported (distance, duration text, house-rules
and cuisine texts, NULL rating, date). The end-to-end tests let the solver - which does read
the derived values - plan on the planted copy, and show the verifier catching its plan.
"""

from __future__ import annotations

import sqlite3

import pytest

from tests.conftest import build_tiny_db
from tests.verify.conftest import build_uc_db, tiny_plan, tiny_spec, uc_plan, uc_spec
from tests.verify.test_checks import _as_travelplanner
from tripsmt.planner.verify import verify

TAXI_BACK = "Taxi, from Beta to Alpha, duration: 9 hours 12 mins, distance: 905 km, cost: 905"
DRIVE_OUT = "Self-driving, from Alpha to Beta, duration: 9 hours 10 mins, distance: 900 km, cost: 45"
DRIVE_BACK = "Self-driving, from Beta to Alpha, duration: 9 hours 12 mins, distance: 905 km, cost: 45"


def plant(path, *statements: str) -> None:
    conn = sqlite3.connect(path)
    for sql in statements:
        assert conn.execute(sql).rowcount > 0, sql  # the planted value is really there
    conn.commit()
    conn.close()


@pytest.fixture()
def tiny_copy(tmp_path):
    return build_tiny_db(tmp_path / "planted.sqlite")


@pytest.fixture()
def tp_copy(tmp_path):
    """The tiny database as a TravelPlanner one (dropna applies), every source field filled."""
    path = build_tiny_db(tmp_path / "planted_tp.sqlite")
    _as_travelplanner(path)
    return path


def transport_cost(v, day: int) -> float:
    (line,) = [c for c in v.costs if c.day == day and c.item == "transportation"]
    return line.amount


def outcome(v) -> dict:
    return {"passed": v.passed, "failed": sorted(v.failed), "total": v.total_cost}


# ---------------------------------------------------------------- drive costs
def test_taxi_cost_comes_from_the_distance(tiny_copy):
    plan = tiny_plan()
    plan[2]["transportation"] = TAXI_BACK
    before = verify(tiny_spec(budget=1254), plan, tiny_copy)
    assert transport_cost(before, 3) == 905 and before.failed.keys() == {"valid_cost"}
    plant(tiny_copy, "UPDATE driving SET taxi_cost = 1 WHERE origin = 'Beta' AND destination = 'Alpha'")
    after = verify(tiny_spec(budget=1254), plan, tiny_copy)
    assert transport_cost(after, 3) == 905  # int(905 km), not the planted 1
    assert outcome(after) == outcome(before)


def test_self_driving_cost_comes_from_the_distance(tiny_copy):
    plan = tiny_plan()
    plan[0]["transportation"], plan[2]["transportation"] = DRIVE_OUT, DRIVE_BACK
    before = verify(tiny_spec(), plan, tiny_copy)
    assert before.passed and before.total_cost == 430 - 180 + 45 + 45
    plant(tiny_copy, "UPDATE driving SET self_driving_cost = 0 WHERE origin = 'Alpha' AND destination = 'Beta'",
          "UPDATE driving SET self_driving_cost = 999 WHERE origin = 'Beta' AND destination = 'Alpha'")
    after = verify(tiny_spec(), plan, tiny_copy)
    assert (transport_cost(after, 1), transport_cost(after, 3)) == (45, 45)  # int(900 × 0.05), int(905 × 0.05)
    assert outcome(after) == outcome(before)


# ------------------------------------------------- drive duration and its flag
@pytest.mark.parametrize("planted", [
    "UPDATE driving SET flags = '' WHERE origin = 'Gamma' AND destination = 'Alpha'",
    "UPDATE driving SET duration_minutes = 60 WHERE origin = 'Gamma' AND destination = 'Alpha'",
])
def test_a_day_long_drive_stays_undrivable(tiny_copy, planted):
    # Gamma -> Alpha takes "1 day 2 hours": no cost, not in the sandbox - whatever flag or minutes say
    from tests.verify.test_checks import _five_day_plan

    spec = tiny_spec(days=5, visiting_city_number=2, dest="Eastland", date=[f"2022-03-0{d}" for d in range(1, 6)])
    before = verify(spec, _five_day_plan(), tiny_copy)
    plant(tiny_copy, planted)
    after = verify(spec, _five_day_plan(), tiny_copy)
    r = after.commonsense["is_valid_information_in_sandbox"]
    assert r.status == "fail" and "takes 1 day 2 hours" in r.reason
    assert outcome(after) == outcome(before)


@pytest.mark.parametrize("planted", [
    "UPDATE driving SET flags = 'multi_day_drive' WHERE origin = 'Beta' AND destination = 'Alpha'",
    "UPDATE driving SET duration_minutes = 3000 WHERE origin = 'Beta' AND destination = 'Alpha'",
])
def test_a_short_drive_stays_drivable(tiny_copy, planted):
    plan = tiny_plan()
    plan[2]["transportation"] = TAXI_BACK
    plant(tiny_copy, planted)
    v = verify(tiny_spec(), plan, tiny_copy)
    assert v.passed, v.reasons()
    assert transport_cost(v, 3) == 905


# ------------------------------------------------------- accommodation flags
def test_a_cleared_flag_does_not_make_an_empty_row_visible(tp_copy):
    plan = tiny_plan()
    plant(tp_copy, "UPDATE accommodations SET rating = NULL, flags = 'missing_rating' WHERE name = 'Beta Room'")
    before = verify(tiny_spec(), plan, tp_copy)
    assert before.failed.keys() >= {"is_valid_information_in_sandbox"}
    plant(tp_copy, "UPDATE accommodations SET flags = '' WHERE name = 'Beta Room'")  # the wrong flag
    after = verify(tiny_spec(), plan, tp_copy)
    assert "review rate field is empty" in after.commonsense["is_valid_information_in_sandbox"].reason
    assert outcome(after) == outcome(before)


@pytest.mark.parametrize("flag", ["missing_house_rules", "missing_rating", "missing_house_rules,missing_rating"])
def test_a_wrong_flag_does_not_hide_a_complete_row(tp_copy, flag):
    plant(tp_copy, f"UPDATE accommodations SET flags = '{flag}' WHERE name = 'Beta Room'")
    assert verify(tiny_spec(), tiny_plan(), tp_copy).passed


def test_a_wrong_flag_does_not_hide_a_restaurant(tp_copy):
    plant(tp_copy, "UPDATE restaurants SET flags = 'missing_rating' WHERE city = 'Beta'")
    assert verify(tiny_spec(), tiny_plan(), tp_copy).passed


# ------------------------------------------------------------- link tables
def test_room_rule_reads_the_house_rules_text(tiny_copy):
    plan = tiny_plan()  # Beta Room: "No parties & No pets"
    plant(tiny_copy, "DELETE FROM accommodation_rules WHERE rule = 'No parties'",
          "INSERT INTO accommodation_rules SELECT id, 'No smoking' FROM accommodations WHERE name = 'Beta Room'")
    parties = verify(tiny_spec(local_constraint={"house rule": "parties"}), plan, tiny_copy).hard["valid_room_rule"]
    assert parties.status == "fail" and "'No parties'" in parties.reason
    assert verify(tiny_spec(local_constraint={"house rule": "smoking"}), plan, tiny_copy).hard["valid_room_rule"].passed


def test_cuisine_reads_the_cuisines_text(tiny_copy):
    plan = tiny_plan()
    plant(tiny_copy, "DELETE FROM restaurant_cuisines WHERE cuisine = 'Chinese'",
          "INSERT INTO restaurant_cuisines SELECT id, 'Mediterranean' FROM restaurants WHERE name = 'Beta Diner 0'")
    assert verify(tiny_spec(local_constraint={"cuisine": ["Chinese"]}), plan, tiny_copy).hard["valid_cuisine"].passed
    med = verify(tiny_spec(local_constraint={"cuisine": ["Mediterranean"]}), plan, tiny_copy).hard["valid_cuisine"]
    assert med.status == "fail" and "Mediterranean" in med.reason


def test_attraction_category_reads_the_category_text(tmp_path):
    db = build_uc_db(tmp_path / "uc.sqlite")
    plant(db, "DELETE FROM attraction_categories WHERE category = 'Park'",
          "INSERT INTO attraction_categories SELECT id, 'Art museum' FROM attractions WHERE name = 'Hyde Park'")
    assert verify(uc_spec(local_constraint={"attraction_category": ["Park"]}), uc_plan(), db).passed
    art = verify(uc_spec(local_constraint={"attraction_category": ["Art museum"]}), uc_plan(), db)
    assert art.failed.keys() == {"valid_attraction_category"}


# ------------------------------------------------------------ flight columns
def test_flight_minutes_and_a_dated_flights_weekday_are_not_read(tmp_path):
    db = build_uc_db(tmp_path / "uc.sqlite")
    # UC0010 flies Mondays; as a dated flight on Monday 2023-12-25 its weekday is derived from the
    # date: a wrong weekday column does not move it, nor do wrong minute-of-day columns
    plant(db, "UPDATE flights SET date = '2023-12-25', weekday = 3, dep_minute = 0, arr_minute = 1 "
              "WHERE flight_number = 'UC0010'")
    v = verify(uc_spec(), uc_plan(), db)
    assert v.passed, v.reasons()


# ------------------------------------------------- end to end: the solver is fooled, the verifier is not
def _solve(spec, db):
    from tripsmt.planner.solve import solve_and_verify

    return solve_and_verify(spec, db, timeout=60)


def _too_small_budget(db, **spec_fields) -> int:
    """A budget no plan fits on the true data: lowered below each verified plan the solver
    finds (it may skip travel-day meals to fit) until it proves that none exists."""
    budget = 5000
    while True:
        result = _solve(tiny_spec(budget=budget, **spec_fields), db)
        if result.status == "unsat":
            return budget
        assert result.verified, result.verdict.reasons()  # on true data every plan is verified
        budget = int(result.verdict.total_cost) - 1


def _caught(spec, db, check: str) -> None:
    """On the planted copy the solver finds a plan it believes valid; the verifier rejects it."""
    result = _solve(spec, db)
    assert result.status == "sat", (result.status, result.reasons)
    assert not result.verified
    assert check in result.verdict.failed, result.verdict.reasons()


def test_end_to_end_wrong_drive_costs_are_caught(tiny_copy):
    budget = _too_small_budget(tiny_copy)
    plant(tiny_copy, "UPDATE driving SET self_driving_cost = 0, taxi_cost = 0")
    _caught(tiny_spec(budget=budget), tiny_copy, "valid_cost")


def test_end_to_end_a_missing_house_rule_link_is_caught(tiny_copy):
    rule = {"local_constraint": {"house rule": "parties"}}
    budget = _too_small_budget(tiny_copy, **rule)
    plant(tiny_copy, "DELETE FROM accommodation_rules WHERE rule = 'No parties'")
    _caught(tiny_spec(budget=budget, **rule), tiny_copy, "valid_room_rule")


def test_end_to_end_a_cleared_flag_is_caught(tp_copy):
    # Beta Bunk becomes a cheap one-night listing with an empty house-rules field: the importer
    # flags such a row missing_house_rules; then the flag is planted wrong ("")
    plant(tp_copy, "UPDATE accommodations SET minimum_nights = 1, room_type = 'Private room', "
                   "house_rules = '', flags = 'missing_house_rules' WHERE name = 'Beta Bunk'")
    budget = _too_small_budget(tp_copy)
    plant(tp_copy, "UPDATE accommodations SET flags = '' WHERE name = 'Beta Bunk'")
    _caught(tiny_spec(budget=budget), tp_copy, "is_valid_information_in_sandbox")

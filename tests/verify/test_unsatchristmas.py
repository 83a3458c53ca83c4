"""UnsatChristmas rules on a small fixture: weekly flights, non-stop, airlines, categories, budget."""

from __future__ import annotations

from tripsmt.planner.verify import UNSATCHRISTMAS_HARD, verify
from tests.verify.conftest import uc_plan, uc_spec


def failing(v):
    return {k for k, r in {**v.commonsense, **v.hard}.items() if r.status == "fail"}


def test_valid_plan_passes(uc_db):
    v = verify(uc_spec(), uc_plan(), uc_db)
    assert v.dataset == "unsatchristmas"
    assert v.passed, {k: r.reason for k, r in v.failed.items()}
    assert v.commonsense["is_valid_restaurants"].status == "n/a"
    assert v.commonsense["is_valid_accommodation"].status == "n/a"
    assert set(UNSATCHRISTMAS_HARD) <= set(v.hard)
    # flights (100 Monday + 150) x 2 people + 9 meals x 30 x 2 + 2 nights x 100 x 2
    assert v.total_cost == 500 + 540 + 400


def test_budget(uc_db):
    assert verify(uc_spec(budget=1440), uc_plan(), uc_db).passed
    v = verify(uc_spec(budget=1439), uc_plan(), uc_db)
    assert failing(v) == {"valid_cost"}


def test_unwritten_meals_are_not_charged(uc_db):
    plan = uc_plan()
    plan[2]["dinner"] = "-"
    assert verify(uc_spec(), plan, uc_db).total_cost == 1440 - 60


def test_flight_must_fly_on_that_weekday(uc_db):
    plan = uc_plan()
    # UC0011 is the Tuesday flight; day 1 is Monday 2023-12-25
    plan[0]["transportation"] = plan[0]["transportation"].replace("UC0010", "UC0011")
    v = verify(uc_spec(), plan, uc_db)
    assert "is_valid_information_in_sandbox" in failing(v)
    assert "Mondays" in v.commonsense["is_valid_information_in_sandbox"].reason


def test_flight_times_and_airline_must_match(uc_db):
    plan = uc_plan()
    plan[0]["transportation"] = plan[0]["transportation"].replace("Departure Time: 08:00", "Departure Time: 07:00")
    assert "is_valid_information_in_sandbox" in failing(verify(uc_spec(), plan, uc_db))
    plan = uc_plan()
    plan[0]["transportation"] = plan[0]["transportation"].replace("Air France", "Emirates")
    assert "is_valid_information_in_sandbox" in failing(verify(uc_spec(), plan, uc_db))


def test_non_stop(uc_db):
    spec = uc_spec(local_constraint={"flight rule": "non-stop"})
    assert verify(spec, uc_plan(), uc_db).passed
    plan = uc_plan()
    plan[2]["transportation"] = (
        "Flight Number: UC0042, from London to Paris, Departure Time: 10:00, Arrival Time: 16:00, Airline: Wizz Air"
    )
    assert verify(uc_spec(), plan, uc_db).passed  # fine without the rule
    v = verify(spec, plan, uc_db)
    assert failing(v) == {"valid_flight_rule"}
    assert "UC0042" in v.hard["valid_flight_rule"].reason


def test_airlines(uc_db):
    ok = uc_spec(local_constraint={"airlines": ["Air France", "british airways"]})
    assert verify(ok, uc_plan(), uc_db).passed
    v = verify(uc_spec(local_constraint={"airlines": ["Air France"]}), uc_plan(), uc_db)
    assert failing(v) == {"valid_airlines"}
    assert "British Airways" in v.hard["valid_airlines"].reason


def test_attraction_category(uc_db):
    assert verify(uc_spec(local_constraint={"attraction_category": ["Garden", "Park"]}), uc_plan(), uc_db).passed
    v = verify(uc_spec(local_constraint={"attraction_category": ["Garden", "Art museum"]}), uc_plan(), uc_db)
    assert failing(v) == {"valid_attraction_category"}
    assert "Art museum" in v.hard["valid_attraction_category"].reason


def test_visiting_a_city_not_in_dest(uc_db):
    v = verify(uc_spec(dest=["Dubai"]), uc_plan(), uc_db)
    assert "is_reasonable_visiting_city" in failing(v)


def test_drive_is_not_allowed(uc_db):
    plan = uc_plan()
    plan[2]["transportation"] = "Taxi, from London to Paris, duration: 5 hours, distance: 460 km, cost: 460"
    v = verify(uc_spec(), plan, uc_db)
    assert {"is_valid_transportation", "is_valid_information_in_sandbox"} <= failing(v)


def test_meal_in_other_city(uc_db):
    plan = uc_plan()
    plan[1]["lunch"] = "Meal, Paris"
    assert "is_valid_information_in_current_city" in failing(verify(uc_spec(), plan, uc_db))


def test_unknown_attraction(uc_db):
    plan = uc_plan()
    plan[1]["attraction"] = "Big Ben, London;"
    assert "is_valid_information_in_sandbox" in failing(verify(uc_spec(), plan, uc_db))


def test_odd_flight_rule_is_not_applicable(uc_db):
    # only "non-stop" is a flight rule; anything else is not checked and not counted
    spec = uc_spec(local_constraint={"flight rule": "red-eye"})
    v = verify(spec, uc_plan(), uc_db)
    assert v.hard["valid_flight_rule"].status == "n/a" and v.passed
    from tripsmt.planner.verify import applicable_hard

    assert applicable_hard(spec) == ["valid_cost"]


def test_plan_written_with_plan_helpers_passes(uc_db):
    from tripsmt.planner import plan as pf

    plan = [
        {"days": 1, "current_city": pf.current_city("Paris", "London"),
         "transportation": pf.format_flight("UC0010", "Paris", "London", "8:00", "9:00", airline="Air France"),
         "breakfast": pf.format_generic_meal("Paris"), "attraction": pf.format_attractions([("Tower of London", "London")]),
         "lunch": pf.format_generic_meal("London"), "dinner": pf.format_generic_meal("London"),
         "accommodation": pf.format_generic_stay("London")},
        {"days": 2, "current_city": pf.current_city("London"), "transportation": pf.NOTHING,
         "breakfast": pf.format_generic_meal("London"),
         "attraction": pf.format_attractions([("Hyde Park", "London"), ("Kew Gardens", "London")]),
         "lunch": pf.format_generic_meal("London"), "dinner": pf.format_generic_meal("London"),
         "accommodation": pf.format_generic_stay("London")},
        {"days": 3, "current_city": pf.current_city("London", "Paris"),
         "transportation": pf.format_flight("UC0032", "London", "Paris", 18 * 60, 20 * 60, airline="British Airways"),
         "breakfast": pf.format_generic_meal("London"), "attraction": pf.NOTHING,
         "lunch": pf.format_generic_meal("London"), "dinner": pf.format_generic_meal("Paris"),
         "accommodation": pf.NOTHING},
    ]
    assert plan == uc_plan()
    assert verify(uc_spec(), plan, uc_db).passed

"""Each check on the tiny database: a valid plan and minimally broken twins (mutation tests),
with the official scorer's quirks pinned."""

from __future__ import annotations

import pytest

from tripsmt.planner.verify import COMMONSENSE, HARD, verify
from tests.verify.conftest import tiny_spec

FLIGHT_OUT = "Flight Number: F001, from Alpha to Beta, Departure Time: 08:00, Arrival Time: 09:30"


def status(v, check):
    return {**v.commonsense, **v.hard}[check].status


def test_valid_plan_passes_everything(tiny_view, plan):
    v = verify(tiny_spec(), plan, tiny_view)
    assert v.delivered and v.hard_evaluated
    assert {k: r.status for k, r in v.commonsense.items()} == {k: "pass" for k in COMMONSENSE}
    assert v.hard["valid_cost"].passed
    assert all(v.hard[k].status == "n/a" for k in HARD if k != "valid_cost")
    assert v.passed
    assert v.total_cost == 430  # flights 100 + 80, meals 150, Beta Room 2 x 50


def test_path_and_connection_work_too(tiny_db, plan):
    import sqlite3

    assert verify(tiny_spec(), plan, tiny_db).passed
    assert verify(tiny_spec(), plan, str(tiny_db)).passed
    assert verify(tiny_spec(), plan, sqlite3.connect(tiny_db)).passed


# ------------------------------------------------------------------ route
def test_route_not_closed(tiny_view, plan):
    plan[2]["current_city"] = "from Beta to Gamma"
    v = verify(tiny_spec(), plan, tiny_view)
    assert status(v, "is_reasonable_visiting_city") == "fail"
    assert "closed circle" in v.commonsense["is_reasonable_visiting_city"].reason


def test_route_day1_not_from_org(tiny_view, plan):
    plan[0]["current_city"] = "from Gamma to Beta"
    v = verify(tiny_spec(), plan, tiny_view)
    assert status(v, "is_reasonable_visiting_city") == "fail"
    assert "origin" in v.commonsense["is_reasonable_visiting_city"].reason


def test_route_unknown_city(tiny_view, plan):
    # a well-formed route (Alpha, Atlantis x3, Alpha) whose only fault is the unknown city
    for day in plan:
        day["current_city"] = day["current_city"].replace("Beta", "Atlantis")
    r = verify(tiny_spec(), plan, tiny_view).commonsense["is_reasonable_visiting_city"]
    assert r.status == "fail" and r.reason == "'Atlantis' (day 1) is not a city of the database"


def test_route_state_checked_only_after_3_days(tiny_view):
    # 5 days Alpha -> Beta -> Gamma -> Alpha; dest must be the state (Eastland) for > 3 days
    spec = tiny_spec(days=5, visiting_city_number=2, dest="Eastland",
                     date=[f"2022-03-0{d}" for d in range(1, 6)])
    plan = _five_day_plan()
    assert verify(spec, plan, tiny_view).commonsense["is_reasonable_visiting_city"].passed
    wrong = tiny_spec(days=5, visiting_city_number=2, dest="Westland",
                      date=[f"2022-03-0{d}" for d in range(1, 6)])
    v = verify(wrong, plan, tiny_view)
    assert "not in Westland" in v.commonsense["is_reasonable_visiting_city"].reason


def test_route_three_day_destination_not_checked_quirk(tiny_view, plan):
    # the official route check does not look at dest for 3-day trips: Gamma instead of Beta passes
    spec = tiny_spec(dest="Gamma")
    v = verify(spec, plan, tiny_view)
    r = v.commonsense["is_reasonable_visiting_city"]
    assert r.passed and r.notes


def test_route_revisit_fails(tiny_view):
    spec = tiny_spec(days=5, visiting_city_number=2, dest="Eastland", date=[f"2022-03-0{d}" for d in range(1, 6)])
    plan = _five_day_plan()
    plan[3]["current_city"] = "from Gamma to Beta"  # back to Beta after leaving it
    r = verify(spec, plan, tiny_view).commonsense["is_reasonable_visiting_city"]
    assert r.status == "fail" and "Beta is visited again on day 4 after the route left it" in r.reason


def _five_day_plan():
    drive_bg = "Self-driving, from Beta to Gamma, duration: 1 hour 5 mins, distance: 100 km, cost: 5"
    return [
        {"days": 1, "current_city": "from Alpha to Beta",
         "transportation": "Self-driving, from Alpha to Beta, duration: 9 hours 10 mins, distance: 900 km, cost: 45",
         "breakfast": "-", "attraction": "-", "lunch": "-", "dinner": "Beta Diner 0, Beta",
         "accommodation": "Beta Loft, Beta"},
        {"days": 2, "current_city": "Beta", "transportation": "-", "breakfast": "Beta Diner 1, Beta",
         "attraction": "Beta Museum 0, Beta;", "lunch": "Beta Diner 2, Beta", "dinner": "Beta Diner 3, Beta",
         "accommodation": "Beta Loft, Beta"},
        {"days": 3, "current_city": "from Beta to Gamma", "transportation": drive_bg,
         "breakfast": "Beta Diner 4, Beta", "attraction": "Gamma Museum 0, Gamma;", "lunch": "Gamma Diner 0, Gamma",
         "dinner": "Gamma Diner 1, Gamma", "accommodation": "Gamma House, Gamma"},
        {"days": 4, "current_city": "Gamma", "transportation": "-", "breakfast": "Gamma Diner 2, Gamma",
         "attraction": "Gamma Museum 1, Gamma;", "lunch": "Gamma Diner 3, Gamma", "dinner": "Gamma Diner 4, Gamma",
         "accommodation": "Gamma House, Gamma"},
        {"days": 5, "current_city": "from Gamma to Alpha",
         "transportation": "Self-driving, from Gamma to Alpha, duration: 1 day 2 hours, distance: 2,500 km, cost: 125",
         "breakfast": "Gamma Diner 5, Gamma", "attraction": "-", "lunch": "-", "dinner": "-", "accommodation": "-"},
    ]


def test_five_day_plan_fails_only_where_expected(tiny_view):
    # Gamma -> Alpha takes more than a day: only "within sandbox" fails
    spec = tiny_spec(days=5, visiting_city_number=2, dest="Eastland", date=[f"2022-03-0{d}" for d in range(1, 6)])
    v = verify(spec, _five_day_plan(), tiny_view)
    failing = [k for k, r in v.commonsense.items() if r.status == "fail"]
    assert failing == ["is_valid_information_in_sandbox"]
    assert not v.hard_evaluated


# ------------------------------------------------------------ restaurants
def test_repeated_restaurant(tiny_view, plan):
    plan[1]["dinner"] = plan[0]["lunch"]
    v = verify(tiny_spec(), plan, tiny_view)
    r = v.commonsense["is_valid_restaurants"]
    assert r.status == "fail"
    assert r.reason == "day 2 dinner 'Beta Diner 0, Beta' is repeated from day 1 lunch"


# ------------------------------------------------------------ attractions
def test_repeated_attraction(tiny_view, plan):
    plan[2]["attraction"] = "Beta Museum 1, Beta;"
    v = verify(tiny_spec(), plan, tiny_view)
    assert status(v, "is_valid_attractions") == "fail"
    assert "Beta Museum 1, Beta" in v.commonsense["is_valid_attractions"].reason


def test_last_attraction_without_semicolon_is_ignored_quirk(tiny_view, plan):
    # "A;B" is read as ["A"]: a repeat in the unterminated last piece is not seen
    plan[1]["attraction"] = "Beta Museum 1, Beta;Beta Museum 0, Beta"
    v = verify(tiny_spec(), plan, tiny_view)
    r = v.commonsense["is_valid_attractions"]
    assert r.passed and r.notes


# -------------------------------------------------------- transportation
def test_day1_without_transportation(tiny_view, plan):
    plan[0]["transportation"] = "-"
    r = verify(tiny_spec(), plan, tiny_view).commonsense["is_valid_transportation"]
    assert r.status == "fail" and "day 1 has no transportation" in r.reason


def test_self_driving_with_flight_conflicts(tiny_view, plan):
    plan[2]["transportation"] = "Self-driving, from Beta to Alpha, duration: 9 hours 12 mins, distance: 905 km, cost: 45"
    v = verify(tiny_spec(), plan, tiny_view)
    assert status(v, "is_valid_transportation") == "fail"
    assert "self-driving (day 3) and a flight (day 1)" in v.commonsense["is_valid_transportation"].reason
    assert v.commonsense["is_valid_information_in_sandbox"].passed


def test_taxi_with_flight_is_fine(tiny_view, plan):
    plan[2]["transportation"] = "Taxi, from Beta to Alpha, duration: 9 hours 12 mins, distance: 905 km, cost: 905"
    v = verify(tiny_spec(), plan, tiny_view)
    assert v.commonsense["is_valid_transportation"].passed
    assert v.passed
    assert v.total_cost == 430 - 80 + 905


def test_keyword_order_taxi_first(tiny_view, plan):
    # "taxi" wins over "flight" in the commonsense reading: a flight that mentions a taxi is a taxi
    plan[0]["transportation"] = FLIGHT_OUT + " (then taxi)"
    plan[2]["transportation"] = "Self-driving, from Beta to Alpha, duration: 9 hours 12 mins, distance: 905 km, cost: 45"
    v = verify(tiny_spec(), plan, tiny_view)
    assert status(v, "is_valid_transportation") == "fail"  # taxi + self-driving
    assert "a taxi (day 1)" in v.commonsense["is_valid_transportation"].reason
    # ...and "taxi" wins over "self-driving": a drive that mentions a taxi is a taxi, so it may
    # be combined with a flight (read as self-driving it would conflict with it)
    from tests.verify.conftest import tiny_plan

    plan = tiny_plan()
    plan[0]["transportation"] = "Self-driving, from Alpha to Beta, duration: 9 hours 10 mins, distance: 900 km (taxi to the car)"
    assert verify(tiny_spec(), plan, tiny_view).commonsense["is_valid_transportation"].passed


# ----------------------------------------------------------- current city
def test_meal_in_other_city_on_travel_day(tiny_view, plan):
    plan[0]["lunch"] = "Gamma Diner 0, Gamma"
    v = verify(tiny_spec(), plan, tiny_view)
    r = v.commonsense["is_valid_information_in_current_city"]
    assert r.status == "fail" and "Gamma Diner 0, Gamma" in r.reason


def test_accommodation_must_be_in_city_reached(tiny_view, plan):
    plan[0]["accommodation"] = "Alpha Inn, Alpha"
    r = verify(tiny_spec(), plan, tiny_view).commonsense["is_valid_information_in_current_city"]
    assert r.status == "fail" and "is not in Beta, the city reached that day" in r.reason


def test_transport_must_name_both_cities(tiny_view, plan):
    plan[0]["transportation"] = "Flight Number: F001, Departure Time: 08:00, Arrival Time: 09:30"
    v = verify(tiny_spec(), plan, tiny_view)
    assert status(v, "is_valid_information_in_current_city") == "fail"
    # the sandbox falls back to current_city for the route, so the flight is found
    assert v.commonsense["is_valid_information_in_sandbox"].passed


def test_non_travel_day_letter_quirk(tiny_view, plan):
    # On a non-travel day the official test iterates over the letters of the city name: a meal
    # in Gamma "is in Beta" because it contains an "a". The plan passes, with a note.
    plan[1]["lunch"] = "Gamma Diner 0, Gamma"
    v = verify(tiny_spec(), plan, tiny_view)
    r = v.commonsense["is_valid_information_in_current_city"]
    assert r.passed
    assert any("Gamma" in n for n in r.notes)
    # ...but an entry sharing no letter with "Beta" fails
    plan[1]["lunch"] = "Xyz, Qqq"
    assert status(verify(tiny_spec(), plan, tiny_view), "is_valid_information_in_current_city") == "fail"


def test_state_in_brackets_is_ignored(tiny_view, plan):
    plan[0]["current_city"] = "from Alpha to Beta(Eastland)"
    plan[1]["current_city"] = "Beta(Eastland)"
    plan[2]["current_city"] = "from Beta(Eastland) to Alpha"
    plan[1]["lunch"] = "Beta Diner 3, Beta(Eastland)"
    v = verify(tiny_spec(), plan, tiny_view)
    assert v.passed, v.failed


# ----------------------------------------------------------------- sandbox
@pytest.mark.parametrize(
    "day,key,value,why",
    [
        (0, "transportation", "Flight Number: F999, from Alpha to Beta, Departure Time: 08:00, Arrival Time: 09:30",
         "flight F999 from Alpha to Beta is not in the database"),
        # a real number on the wrong route
        (0, "transportation", "Flight Number: F003, from Alpha to Beta, Departure Time: 08:00, Arrival Time: 09:30",
         "flight F003 from Alpha to Beta is not in the database"),
        (1, "breakfast", "Nowhere Cafe, Beta", "no restaurant named like 'Nowhere Cafe' in 'Beta'"),
        (1, "lunch", "Beta Diner 3, Gamma", "no restaurant named like 'Beta Diner 3' in 'Gamma'"),  # wrong city
        (1, "attraction", "Beta Museum 1, Beta;Beta Opera, Beta;", "no attraction named like 'Beta Opera' in 'Beta'"),
        (1, "accommodation", "Beta Palace, Beta", "no accommodation named like 'Beta Palace' in 'Beta'"),
        (1, "dinner", "no comma here", "cannot read 'Name, City' (no comma)"),
    ],
)
def test_not_in_sandbox(tiny_view, plan, day, key, value, why):
    plan[day][key] = value
    if key == "accommodation":
        plan[0][key] = value
    v = verify(tiny_spec(), plan, tiny_view)
    assert status(v, "is_valid_information_in_sandbox") == "fail", v.commonsense
    assert why in v.commonsense["is_valid_information_in_sandbox"].reason
    assert not v.hard_evaluated
    assert v.hard["valid_cost"].status == "fail" and "not evaluated" in v.hard["valid_cost"].reason
    assert v.hard["valid_room_rule"].status == "n/a"


def test_flight_date_is_not_checked_quirk(tiny_view, plan):
    # F002 flies on 2022-03-01 from Alpha; used on day 3 (2022-03-03) on its own route it would pass.
    # Here: F001 (2022-03-01) taken on a plan dated a week later passes the official sandbox.
    spec = tiny_spec(date=["2022-03-08", "2022-03-09", "2022-03-10"])
    v = verify(spec, plan, tiny_view)
    r = v.commonsense["is_valid_information_in_sandbox"]
    assert r.passed and any("ignores dates" in n for n in r.notes)


def test_substring_name_match(tiny_view, plan):
    # "Diner 3" is contained in "Beta Diner 3": it is in the sandbox
    plan[1]["lunch"] = "Diner 3, Beta"
    assert verify(tiny_spec(), plan, tiny_view).commonsense["is_valid_information_in_sandbox"].passed


def test_multi_day_drive_not_in_sandbox(tiny_view):
    spec = tiny_spec(days=5, visiting_city_number=2, dest="Eastland", date=[f"2022-03-0{d}" for d in range(1, 6)])
    v = verify(spec, _five_day_plan(), tiny_view)
    r = v.commonsense["is_valid_information_in_sandbox"]
    assert r.status == "fail" and "1 day 2 hours" in r.reason


def test_drive_without_row_not_in_sandbox(tiny_view, plan):
    plan[2]["transportation"] = "Taxi, from Beta to Delta, duration: 1 hour, distance: 50 km, cost: 50"
    r = verify(tiny_spec(), plan, tiny_view).commonsense["is_valid_information_in_sandbox"]
    assert r.status == "fail" and r.reason == "day 3 taxi from Beta to Delta: no such route in the distance table"


def _as_travelplanner(path, sql: str = "", *args) -> None:
    """Mark a tiny database as TravelPlanner's (pandas' dropna view applies), every source column
    filled (an index, an address, ...); then run ``sql`` on it."""
    import sqlite3

    conn = sqlite3.connect(path)
    conn.execute("UPDATE meta SET value = 'travelplanner' WHERE key = 'kind'")
    conn.execute("UPDATE accommodations SET source_id = id, house_rules = coalesce(nullif(house_rules, ''), 'No pets')")
    conn.execute("UPDATE restaurants SET source_id = id")
    conn.execute("UPDATE attractions SET address = 'a', phone = 'p', website = 'w'")
    if sql:
        conn.execute(sql, args)
    conn.commit()
    conn.close()


@pytest.mark.parametrize("field,sql", [
    ("review rate", "UPDATE accommodations SET rating = NULL WHERE name = 'Beta Room'"),
    ("house rules", "UPDATE accommodations SET house_rules = '' WHERE name = 'Beta Room'"),
])
def test_accommodation_with_an_empty_field_is_invisible(tmp_path, plan, field, sql):
    """A TravelPlanner row with an empty field (kept by the importer) does not exist for the
    official evaluator: not in the sandbox, and not priced. The reason names the empty field."""
    from tests.conftest import build_tiny_db

    path = build_tiny_db(tmp_path / "tp.sqlite")
    _as_travelplanner(path)
    assert verify(tiny_spec(), plan, path).passed  # every field filled: visible
    _as_travelplanner(path, sql)
    v = verify(tiny_spec(), plan, path)
    r = v.commonsense["is_valid_information_in_sandbox"]
    assert r.status == "fail" and f"its {field} field is empty" in r.reason
    assert [c.detail for c in v.costs if c.item == "accommodation"] == ["not found: counted as 0"] * 2


def test_empty_house_rules_are_visible_outside_travelplanner_data(tiny_view, plan):
    # the demo and fixtures have no pandas view: "" means "no house rules", and the row exists
    plan[0]["accommodation"] = plan[1]["accommodation"] = "Beta Bunk, Beta"
    r = verify(tiny_spec(), plan, tiny_view).commonsense["is_valid_information_in_sandbox"]
    assert r.passed, r.reason


@pytest.mark.parametrize("kind,visible", [("travelplanner", False), ("fixture", True)])
def test_dropna_view_of_travelplanner_databases(tmp_path, plan, kind, visible):
    """In a travelplanner database an attraction without a website (kept by the importer)
    does not exist for pandas' dropna'd table; in other kinds of database it does."""
    import sqlite3

    from tests.conftest import build_tiny_db

    path = build_tiny_db(tmp_path / f"{kind}.sqlite")
    _as_travelplanner(path, "UPDATE attractions SET website = NULL WHERE name = 'Beta Museum 2'")
    conn = sqlite3.connect(path)
    conn.execute("UPDATE meta SET value = ? WHERE key = 'kind'", (kind,))
    conn.commit()
    conn.close()
    r = verify(tiny_spec(), plan, path).commonsense["is_valid_information_in_sandbox"]
    assert r.passed is visible, r.reason
    if not visible:
        assert "Beta Museum 2" in r.reason


# ---------------------------------------------------------- minimum nights
def test_minimum_nights(tiny_view, plan):
    # Beta Room needs 2 nights; one night only
    plan[1]["accommodation"] = "Beta Loft, Beta"
    v = verify(tiny_spec(), plan, tiny_view)
    r = v.commonsense["is_valid_accommodation"]
    assert r.status == "fail" and "minimum stay is 2" in r.reason


def test_minimum_nights_skipped_when_name_is_ambiguous_quirk(tmp_path, plan):
    # "Beta Bunk" (5 nights at least) is booked for 2 nights: a failure while the name matches
    # one row; once "Beta Bunk Annex" also matches, the official check skips the stay (a note)
    import sqlite3

    from tests.conftest import build_tiny_db

    path = build_tiny_db(tmp_path / "annex.sqlite")
    plan[0]["accommodation"] = plan[1]["accommodation"] = "Beta Bunk, Beta"
    r = verify(tiny_spec(), plan, path).commonsense["is_valid_accommodation"]
    assert r.status == "fail" and "minimum stay is 5 nights" in r.reason
    conn = sqlite3.connect(path)
    conn.execute("INSERT INTO accommodations (name, city, room_type, price, minimum_nights, maximum_occupancy, "
                 "rating, house_rules) VALUES ('Beta Bunk Annex', 'Beta', 'Shared room', 25, 1, 2, 3.0, '')")
    conn.commit()
    conn.close()
    r = verify(tiny_spec(), plan, path).commonsense["is_valid_accommodation"]
    assert r.passed and any("matches 2 rows" in n for n in r.notes)


# ----------------------------------------------------- complete information
def test_missing_key(tiny_view, plan):
    del plan[1]["lunch"]
    v = verify(tiny_spec(), plan, tiny_view)
    assert status(v, "is_not_absent") == "fail"
    assert "lunch" in v.commonsense["is_not_absent"].reason
    assert not v.hard_evaluated


def test_wrong_number_of_days(tiny_view, plan):
    r = verify(tiny_spec(), plan[:2], tiny_view).commonsense["is_not_absent"]
    assert r.status == "fail" and r.reason == "the plan fills 2 days; the trip has 3"


def test_extra_days_are_ignored(tiny_view, plan):
    extra = dict(plan[1], days=4)
    v = verify(tiny_spec(), plan + [extra], tiny_view)
    assert v.passed


def test_visiting_city_number(tiny_view, plan):
    v = verify(tiny_spec(visiting_city_number=2), plan, tiny_view)
    assert status(v, "is_not_absent") == "fail"
    assert "asks for 2" in v.commonsense["is_not_absent"].reason


def test_non_travel_day_needs_attraction_and_meals(tiny_view, plan):
    plan[1]["attraction"] = "-"
    r = verify(tiny_spec(), plan, tiny_view).commonsense["is_not_absent"]
    assert r.status == "fail" and r.reason == "day 2 (Beta) has no attraction"
    plan = _fresh(plan)
    plan[1]["breakfast"] = "-"
    r = verify(tiny_spec(), plan, tiny_view).commonsense["is_not_absent"]
    assert r.status == "fail" and r.reason == "day 2 (Beta) has no breakfast"


def test_travel_day_needs_transportation(tiny_view, plan):
    plan[2]["transportation"] = "-"
    r = verify(tiny_spec(), plan, tiny_view).commonsense["is_not_absent"]
    assert r.status == "fail" and "day 3 is a travel day" in r.reason


def test_night_needs_accommodation(tiny_view, plan):
    plan[1]["accommodation"] = "-"
    r = verify(tiny_spec(), plan, tiny_view).commonsense["is_not_absent"]
    assert r.status == "fail" and r.reason == "day 2 has no accommodation (only the last day may have none)"


def _fresh(_):
    from tests.verify.conftest import tiny_plan

    return tiny_plan()


# ----------------------------------------------------------------- budget
def test_budget_exact_and_one_below(tiny_view, plan):
    assert verify(tiny_spec(budget=430), plan, tiny_view).hard["valid_cost"].passed
    v = verify(tiny_spec(budget=429), plan, tiny_view)
    r = v.hard["valid_cost"]
    assert r.status == "fail" and "430" in r.reason
    assert v.commonsense_passed and not v.passed


def test_budget_scales_with_people(tiny_view, plan):
    # 3 people: flights and meals x 3; Beta Room holds 1 -> 3 rooms per night
    v = verify(tiny_spec(people_number=3), plan, tiny_view)
    assert v.total_cost == 3 * 180 + 3 * 150 + 2 * 50 * 3


def test_drive_cost_per_car(tiny_view, plan):
    plan[2]["transportation"] = "Taxi, from Beta to Alpha, duration: 9 hours 12 mins, distance: 905 km, cost: 905"
    # 5 people: 2 taxis of 4
    v = verify(tiny_spec(people_number=5), plan, tiny_view)
    taxi = [c for c in v.costs if c.day == 3 and c.item == "transportation"][0]
    assert taxi.amount == 905 * 2


# ------------------------------------------------------------- room rule
def test_room_rule(tiny_view, plan):
    assert verify(tiny_spec(local_constraint={"house rule": "smoking"}), plan, tiny_view).hard["valid_room_rule"].passed
    v = verify(tiny_spec(local_constraint={"house rule": "parties"}), plan, tiny_view)
    assert v.hard["valid_room_rule"].status == "fail"
    assert "No parties" in v.hard["valid_room_rule"].reason


@pytest.mark.parametrize("rules,failing", [
    (["smoking"], None),
    (["smoking", "visitors"], None),
    (["smoking", "pets"], "No pets"),  # Beta Room: "No parties & No pets"
    (["pets", "smoking"], "No pets"),
    (["parties", "pets"], "No parties"),
])
def test_several_house_rules_are_each_checked(tiny_view, plan, rules, failing):
    r = verify(tiny_spec(local_constraint={"house rule": rules}), plan, tiny_view).hard["valid_room_rule"]
    if failing is None:
        assert r.passed, r.reason
    else:
        assert r.status == "fail" and f"says {failing!r}" in r.reason


def test_house_rule_forms_and_the_denominator(tiny_view, plan):
    from tripsmt.planner.verify import applicable_hard
    from tripsmt.planner.verify.hard import house_rules

    one, several, empty = (tiny_spec(local_constraint={"house rule": v}) for v in ("pets", ["pets", "smoking"], []))
    assert [house_rules(s.local_constraint) for s in (one, several, empty, tiny_spec())] == [
        ["pets"], ["pets", "smoking"], [], []]
    # a list is one room-rule check, as TravelPlanner's single rule is; no rule is none
    assert applicable_hard(several).count("valid_room_rule") == applicable_hard(one).count("valid_room_rule") == 1
    assert "valid_room_rule" not in applicable_hard(empty)
    assert verify(empty, plan, tiny_view).hard["valid_room_rule"].status == "n/a"


def test_unknown_house_rule_fails_rather_than_passing_unchecked(tiny_view, plan):
    r = verify(tiny_spec(local_constraint={"house rule": ["smoking", "dogs"]}), plan, tiny_view).hard["valid_room_rule"]
    assert r.status == "fail" and "unknown house rule 'dogs'" in r.reason


# ---------------------------------------------------------------- cuisine
def test_cuisine(tiny_view, plan):
    # Beta Diner 1 (Chinese) is a day-1 dinner in Beta
    assert verify(tiny_spec(local_constraint={"cuisine": ["Chinese"]}), plan, tiny_view).hard["valid_cuisine"].passed
    plan[0]["dinner"] = "Beta Diner 0, Beta"
    plan[0]["lunch"] = "Beta Diner 2, Beta"
    plan[1]["breakfast"] = "Beta Diner 1, Beta"
    v = verify(tiny_spec(local_constraint={"cuisine": ["Chinese", "Mexican"]}), plan, tiny_view)
    assert v.hard["valid_cuisine"].passed  # Beta Diner 1 Chinese (day 2), Beta Diner 4 Mexican


def test_cuisine_in_org_does_not_count(tiny_view, plan):
    # Alpha Diner 0 (American) is in the origin: it does not count
    plan[0]["lunch"] = "-"  # the only American meal in Beta
    v = verify(tiny_spec(local_constraint={"cuisine": ["American"]}), plan, tiny_view)
    assert v.hard["valid_cuisine"].status == "fail"
    assert "American" in v.hard["valid_cuisine"].reason
    plan[2]["lunch"] = "Beta Diner 0, Beta"  # American, in Beta
    assert verify(tiny_spec(local_constraint={"cuisine": ["American"]}), plan, tiny_view).hard["valid_cuisine"].passed


def test_cuisine_org_meal_skips_rest_of_day_quirk(tiny_view, plan):
    # The official loop `continue`s the day at a meal in org: the Chinese dinner after an
    # origin-city breakfast on the same day is not counted.
    plan[0]["dinner"] = "Beta Diner 3, Beta"  # remove the day-1 Chinese dinner
    plan[2]["breakfast"] = "Alpha Diner 1, Alpha"
    plan[2]["lunch"] = "Beta Diner 1, Beta"  # Chinese, in Beta, after the org breakfast
    plan[2]["dinner"] = "-"
    plan[1]["lunch"] = "Beta Diner 5, Beta"
    v = verify(tiny_spec(local_constraint={"cuisine": ["Chinese"]}), plan, tiny_view)
    assert v.hard["valid_cuisine"].status == "fail"


# --------------------------------------------------------------- room type
@pytest.mark.parametrize(
    "want,ok", [("private room", True), ("not shared room", True), ("entire room", False), ("shared room", False)]
)
def test_room_type(tiny_view, plan, want, ok):
    v = verify(tiny_spec(local_constraint={"room type": want}), plan, tiny_view)
    assert v.hard["valid_room_type"].passed is ok


# ---------------------------------------------------------- transportation
def test_transportation_rule(tiny_view, plan):
    assert verify(tiny_spec(local_constraint={"transportation": "no self-driving"}), plan, tiny_view).passed
    v = verify(tiny_spec(local_constraint={"transportation": "no flight"}), plan, tiny_view)
    assert v.hard["valid_transportation"].status == "fail"
    plan[2]["transportation"] = "Taxi, from Beta to Alpha, duration: 9 hours 12 mins, distance: 905 km, cost: 905"
    v = verify(tiny_spec(local_constraint={"transportation": "flight"}), plan, tiny_view)
    assert v.hard["valid_transportation"].status == "fail"


# ------------------------------------------------------------------ rich
def test_rich_rendering(tiny_view, plan):
    from rich.console import Console

    plan[1]["dinner"] = plan[0]["lunch"]
    v = verify(tiny_spec(budget=400), plan, tiny_view)
    console = Console(record=True, width=160, force_terminal=True, color_system="standard")
    console.print(v)
    text = console.export_text(clear=False)
    assert "Beta Room, Beta" in text and "$415" in text and "budget $400" in text
    assert "repeated from day 1 lunch" in text
    assert "NOT VERIFIED" in text
    styled = console.export_text(styles=True)
    assert "\x1b[1;31mFAIL" in styled  # failures in bold red

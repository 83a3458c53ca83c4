"""On the shared TravelPlanner database: the 45 annotated train plans, mutation twins of them
for each check, and the data view against the CSVs (what pandas would see)."""

from __future__ import annotations

import csv

import pytest

from tripsmt.planner.spec import TripSpec
from tripsmt.planner.verify import COMMONSENSE, verify

pytestmark = pytest.mark.shared


def test_all_45_train_plans_pass_every_commonsense_check(train, tp_view):
    assert len(train) == 45
    failures = {}
    for spec, plan in train:
        v = verify(spec, plan, tp_view)
        bad = {k: r.reason for k, r in v.commonsense.items() if r.status != "pass"}
        if bad:
            failures[spec.idx] = bad
    assert failures == {}, failures


def test_all_45_train_plans_pass_every_hard_check(train, tp_view):
    failures = {}
    for spec, plan in train:
        v = verify(spec, plan, tp_view)
        if not v.passed:
            failures[spec.idx] = {k: r.reason for k, r in v.failed.items()}
    assert failures == {}, failures


def test_train_budgets_are_tight(train, tp_view):
    """TravelPlanner set each budget just above its annotated plan's cost: the costs computed
    here land within 5% under the budget for most plans (a check of the cost rules)."""
    close = 0
    for spec, plan in train:
        cost = verify(spec, plan, tp_view).total_cost
        assert cost is not None and cost <= spec.budget
        close += cost >= 0.95 * spec.budget
    assert close >= 40


# ---------------------------------------------------------------- mutations
@pytest.fixture()
def twin(train_by_idx, tp_view):
    """``twin(idx)`` -> (spec, a copy of its annotated plan), checked to pass before mutating."""

    def make(idx):
        spec, plan = train_by_idx[idx]
        assert verify(spec, plan, tp_view).passed
        return spec, plan

    return make


def _only_failure(v, check, *also):
    """The result of ``check``, which must fail, with no other check failing but those in ``also``
    (the checks the mutation must break too)."""
    results = {**v.commonsense, **v.hard}
    # a hard check the gates leave unevaluated fails too; it counts when it would fail on its own
    failing = {k for k, r in results.items() if r.status == "fail" and "this check would pass)" not in r.reason}
    assert failing == {check, *also}, (check, {k: r.reason for k, r in results.items() if k in failing})
    return results[check]


def test_mutation_route(twin, tp_view):
    spec, plan = twin(1)
    plan[2]["current_city"] = "from Rockford to Chicago"
    plan[2]["transportation"] = plan[2]["transportation"].replace("to St. Petersburg", "to Chicago")
    # Chicago on day 3 also has no such flight in the sandbox and no attraction that day
    _only_failure(verify(spec, plan, tp_view), "is_reasonable_visiting_city", "is_valid_information_in_sandbox",
                  "is_not_absent")


def test_mutation_route_state(twin, tp_view):
    # idx 7 is a Montana trip; put a Texas city in the middle
    spec, plan = twin(7)
    for day in plan:
        for k, v in day.items():
            if isinstance(v, str):
                day[k] = v.replace("Billings(Montana)", "Austin(Texas)")
    # Austin's entries are not Montana's: not in the sandbox, and the drive to it has no cost
    r = _only_failure(verify(spec, plan, tp_view), "is_reasonable_visiting_city", "is_valid_information_in_sandbox",
                      "valid_cost")
    assert "not in Montana" in r.reason


def test_mutation_restaurants(twin, tp_view):
    spec, plan = twin(1)
    plan[2]["lunch"] = plan[1]["dinner"]
    r = _only_failure(verify(spec, plan, tp_view), "is_valid_restaurants")
    assert r.reason == "day 3 lunch 'Cafe Southall, Rockford' is repeated from day 2 dinner"


def test_mutation_attractions(twin, tp_view):
    spec, plan = twin(1)
    plan[2]["attraction"] = plan[1]["attraction"].split(";")[0] + ";" + plan[2]["attraction"]
    _only_failure(verify(spec, plan, tp_view), "is_valid_attractions")


def test_mutation_minimum_nights(twin, tp_view):
    spec, plan = twin(1)
    # an accommodation of Rockford whose name matches one row only, needing 3+ nights
    rows = tp_view.conn.execute(
        "SELECT name FROM accommodations WHERE city = 'Rockford' AND minimum_nights >= 3 AND house_rules != '' AND rating IS NOT NULL "
        "ORDER BY id"
    ).fetchall()
    name = next(n for (n,) in rows if len(tp_view.accommodations(n, "Rockford")) == 1)
    plan[0]["accommodation"] = plan[1]["accommodation"] = f"{name}, Rockford"
    r = _only_failure(verify(spec, plan, tp_view), "is_valid_accommodation")
    assert "booked for 2 nights" in r.reason


def test_mutation_transportation(twin, tp_view):
    spec, plan = twin(2)  # drives there and back
    plan[2]["transportation"] = "Flight Number: F0000000, from Pensacola to Kansas City, Departure Time: 10:00, Arrival Time: 12:00"
    v = verify(spec, plan, tp_view)
    _only_failure(v, "is_valid_transportation", "is_valid_information_in_sandbox")  # F0000000 is made up


def test_mutation_current_city(twin, tp_view):
    spec, plan = twin(1)
    plan[0]["dinner"] = "Coco Bambu, Chicago"
    # Coco Bambu is a Rockford restaurant: in Chicago it is not in the sandbox either
    _only_failure(verify(spec, plan, tp_view), "is_valid_information_in_current_city", "is_valid_information_in_sandbox")


def test_mutation_sandbox_flight(twin, tp_view):
    spec, plan = twin(1)
    plan[0]["transportation"] = plan[0]["transportation"].replace("F3573659", "F3573658")
    v = verify(spec, plan, tp_view)
    _only_failure(v, "is_valid_information_in_sandbox")
    assert not v.hard_evaluated and v.hard["valid_cost"].status == "fail"


def test_mutation_sandbox_flagged_accommodation(twin, tp_view):
    """An accommodation with empty house rules in the CSV is invisible to the official
    evaluator: a plan using it fails "within sandbox", and the reason names the empty field."""
    spec, plan = twin(1)
    (name,) = tp_view.conn.execute(
        "SELECT name FROM accommodations WHERE city = 'Rockford' AND house_rules = '' AND rating IS NOT NULL "
        "AND minimum_nights <= 2 ORDER BY id"
    ).fetchone()
    plan[0]["accommodation"] = plan[1]["accommodation"] = f"{name}, Rockford"
    r = _only_failure(verify(spec, plan, tp_view), "is_valid_information_in_sandbox")
    assert "its house rules field is empty" in r.reason


def test_mutation_complete_information(twin, tp_view):
    spec, plan = twin(1)
    plan[1]["attraction"] = "-"
    v = verify(spec, plan, tp_view)
    _only_failure(v, "is_not_absent")
    assert not v.hard_evaluated


def test_mutation_budget(twin, tp_view):
    spec, plan = twin(1)
    cost = verify(spec, plan, tp_view).total_cost
    assert cost == 1608
    exact = TripSpec.from_dict({**spec.to_dict(), "budget": cost})
    assert verify(exact, plan, tp_view).passed
    below = TripSpec.from_dict({**spec.to_dict(), "budget": cost - 1})
    _only_failure(verify(below, plan, tp_view), "valid_cost")


def test_mutation_room_rule(twin, tp_view):
    spec, plan = twin(17)  # house rule: parties
    city = plan[0]["accommodation"].rsplit(",", 1)[1].strip()
    nights = sum(1 for d in plan if d["accommodation"] == plan[0]["accommodation"])
    rows = tp_view.conn.execute(
        "SELECT name FROM accommodations WHERE city = ? AND house_rules LIKE '%No parties%' AND rating IS NOT NULL "
        "AND minimum_nights <= ? ORDER BY id",
        (city, nights),
    ).fetchall()
    name = next(n for (n,) in rows if len(tp_view.accommodations(n, city)) == 1)
    old = plan[0]["accommodation"]
    for d in plan:
        if d["accommodation"] == old:
            d["accommodation"] = f"{name}, {city}"
    spec_rich = TripSpec.from_dict({**spec.to_dict(), "budget": 10**6})
    r = _only_failure(verify(spec_rich, plan, tp_view), "valid_room_rule")
    assert "No parties" in r.reason


def test_mutation_cuisine(twin, tp_view):
    spec, plan = twin(16)  # cuisine: American, French
    assert verify(spec, plan, tp_view).hard["valid_cuisine"].passed
    # a cuisine none of its meals outside the origin serves
    served = set()
    for d in plan:
        for meal in ("breakfast", "lunch", "dinner"):
            if d[meal] != "-":
                name, city = d[meal].rsplit(",", 1)
                rows = tp_view.restaurants(name.strip(), city.strip())
                if rows:
                    served.update(c.strip() for c in rows[0].cuisines.split(","))
    missing = next(c for c in ("Chinese", "American", "Italian", "Mexican", "Indian", "Mediterranean", "French")
                   if c not in served)
    data = spec.to_dict()
    data["local_constraint"]["cuisine"] = ["American", missing]
    r = _only_failure(verify(TripSpec.from_dict(data), plan, tp_view), "valid_cuisine")
    assert missing in r.reason


def test_mutation_room_type(twin, tp_view):
    spec, plan = twin(19)  # private room
    data = spec.to_dict()
    data["local_constraint"]["room type"] = "entire room"
    _only_failure(verify(TripSpec.from_dict(data), plan, tp_view), "valid_room_type")
    data["local_constraint"]["room type"] = "not shared room"
    assert verify(TripSpec.from_dict(data), plan, tp_view).passed


def test_mutation_transportation_rule(twin, tp_view):
    spec, plan = twin(31)  # no self-driving; it flies
    data = spec.to_dict()
    data["local_constraint"]["transportation"] = "no flight"
    _only_failure(verify(TripSpec.from_dict(data), plan, tp_view), "valid_transportation")


# ------------------------------------------------------- the data as pandas sees it
def _csv(shared, rel):
    with open(shared / "travelplanner" / "database" / rel, newline="", encoding="utf-8-sig") as fh:
        return list(csv.DictReader(fh))


def test_visible_accommodations_are_the_dropna_rows(shared, tp_view):
    rows = _csv(shared, "accommodations/clean_accommodations_2022.csv")
    complete = [r for r in rows if all((v or "").strip() for v in r.values())]
    visible = sum(len(tp_view.accommodations("", c)) for c in {r["city"] for r in rows})
    assert visible == len(complete)


def test_drive_uses_first_row_of_a_pair(shared, tp_view):
    rows = _csv(shared, "googleDistanceMatrix/distance.csv")
    first: dict[tuple[str, str], dict] = {}
    for r in rows:
        first.setdefault((r["origin"], r["destination"]), r)
    checked = 0
    for (o, d), r in first.items():
        drive = tp_view.drive(o, d)
        if not r["distance"]:
            assert drive is None
            continue
        km = float(r["distance"].replace("km", "").replace(",", ""))
        assert drive is not None and drive.drivable == ("day" not in r["duration"])
        if drive.drivable:  # the costs from the CSV's own distance text
            assert (drive.cost("Self-driving"), drive.cost("Taxi")) == (int(km * 0.05), int(km))
        else:
            assert drive.cost("Self-driving") is None and drive.cost("Taxi") is None
        checked += 1
    assert checked > 14000 and len(first) < len(rows)  # there are duplicate pairs


def test_commonsense_names_are_the_official_ones():
    assert COMMONSENSE == (
        "is_reasonable_visiting_city", "is_valid_restaurants", "is_valid_attractions", "is_valid_accommodation",
        "is_valid_transportation", "is_valid_information_in_current_city", "is_valid_information_in_sandbox",
        "is_not_absent",
    )

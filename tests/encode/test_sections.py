"""Each section's constraints on the tiny fixture database: one case that must be sat, one
that must be unsat with the section's label in the (minimised) core."""

from __future__ import annotations

import pytest
import z3

from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.errors import SpecError
from tripsmt.planner.encode.legs import legs
from tripsmt.planner.rules import TRAVELPLANNER
from tripsmt.planner.solve import solve
from tripsmt.planner.spec import TripSpec
from tripsmt.planner.encode import encode_spec

from tests.conftest import tiny_spec

DATES3 = ["2022-03-01", "2022-03-02", "2022-03-03"]
DATES5 = ["2022-03-01", "2022-03-02", "2022-03-03", "2022-03-04", "2022-03-05"]


def spec(lc: dict | None = None, **kw) -> TripSpec:
    """The tiny trip with a $3,000 budget (room for every section's options)."""
    return tiny_spec(**{"budget": 3000, **kw, "local_constraint": lc or {}})


def _legs(plan):
    return [d["transportation"] for d in plan if d["transportation"] != "-"]


def test_sat_plan_shape(tiny_db):
    r = solve(spec(), tiny_db)
    assert r.status == "sat"
    assert [d["days"] for d in r.plan] == [1, 2, 3]
    assert r.plan[0]["current_city"] == "from Alpha to Beta"
    assert r.plan[1]["current_city"] == "Beta"
    assert r.plan[2]["current_city"] == "from Beta to Alpha"
    assert r.plan[2]["accommodation"] == "-"
    assert len(_legs(r.plan)) == 2


def test_destination_cities_unsat_when_state_too_small(tiny_db):
    # Westland holds only the origin: no destination can be chosen
    r = solve(spec(dest="Westland", days=5, visiting_city_number=2, date=DATES5), tiny_db)
    assert r.status == "unsat" and "destination_cities" in r.core


def test_departure_dates_unsat_when_too_many_cities(tiny_db):
    # 3 cities in 3 days leaves no night for each: dates cannot be ordered
    s = spec(dest="Eastland", visiting_city_number=3)
    r = solve(s, tiny_db)
    assert r.status == "unsat" and "departure_dates" in r.core


def _encoded(s: TripSpec, db_path):
    p = encode_spec(s, TravelDB(db_path), z3.Solver())
    return p, [z3.Not(g) for g in p.fallbacks.values()]


@pytest.mark.parametrize("rule, banned", [("no flight", {"flight"}), ("no self-driving", {"self-driving"}),
                                          ("flight", {"self-driving", "taxi"})])
def test_transportation_rule_excludes_exactly_its_modes(tiny_db, rule, banned):
    # every option of a banned mode is impossible, with the rule in the core; the others are not
    p, assume = _encoded(spec(budget=100000, lc={"transportation": rule}), tiny_db)
    for o in (o for leg in legs(p) for o in leg):
        answer = p.solver.check(*assume, o.var)
        if o.mode in banned:
            assert answer == z3.unsat and "transportation_rule" in map(str, p.solver.unsat_core()), o
        elif rule != "flight" and o.leg == 0:  # a return leg can be ruled out by the dates alone
            assert answer == z3.sat, o


def test_transport_rules_change_the_cheapest_plan(tiny_db):
    # self-driving is cheapest both ways; without it the cheapest plan flies
    cheapest = solve(spec(budget=100000), tiny_db, optimize="cost")
    assert all(t.startswith("Self-driving") for t in _legs(cheapest.plan))
    r = solve(spec(budget=100000, lc={"transportation": "no self-driving"}), tiny_db, optimize="cost")
    assert r.status == "sat" and all(t.startswith("Flight Number") for t in _legs(r.plan))


def test_flight_only_unsat_without_return_flight(tiny_db):
    # flights only, but Beta -> Alpha flies on 2022-03-03 only: a trip back on 03-04 cannot
    s = spec(date=["2022-03-02", "2022-03-03", "2022-03-04"], lc={"transportation": "flight"})
    r = solve(s, tiny_db)
    assert r.status == "unsat"
    assert "transportation_rule" in r.core and any(c.startswith("transport[leg") for c in r.core)


def test_driving_unavailable(tiny_db):
    # Delta has no road and no flight at all
    r = solve(spec(dest="Delta"), tiny_db)
    assert r.status == "unsat" and "transport[leg 0]" in r.core


def test_transport_conflict(tiny_db):
    # flying out and self-driving back are each possible, together not: the rule says why
    p, assume = _encoded(spec(budget=100000), tiny_db)
    out = next(o for o in legs(p)[0] if o.mode == "flight")
    back = next(o for o in legs(p)[1] if o.mode == "self-driving")
    assert p.solver.check(*assume, out.var) == z3.sat
    assert p.solver.check(*assume, back.var) == z3.sat
    assert p.solver.check(*assume, out.var, back.var) == z3.unsat
    assert "transport_conflict" in map(str, p.solver.unsat_core())


def test_restaurants_and_cuisine(tiny_db):
    # the cheapest meals leave out the dearest restaurant, Diner 5, the only French one: the
    # cuisine rule brings it in (Diner 3 is the only Indian one)
    def meals(r):
        return [d[m] for d in r.plan for m in ("breakfast", "lunch", "dinner") if d[m] != "-"]

    plain = solve(spec(), tiny_db, optimize="cost")
    assert "Beta Diner 5, Beta" not in meals(plain)
    r = solve(spec(lc={"cuisine": ["French", "Indian"]}), tiny_db, optimize="cost")
    assert r.status == "sat"
    assert len(meals(r)) == len(set(meals(r))) == len(meals(plain))
    assert all(m.endswith(", Beta") for m in meals(r))
    assert {"Beta Diner 5, Beta", "Beta Diner 3, Beta"} <= set(meals(r))


def test_restaurants_unsat_when_too_few(tiny_db):
    # 7 days in Beta needs far more than its 6 restaurants
    dates = [f"2022-03-0{i}" for i in range(1, 8)]
    r = solve(spec(days=7, date=dates), tiny_db)
    assert r.status == "unsat"
    assert any(c.startswith(("restaurants[Beta]", "attractions[Beta]")) for c in r.core)


def test_cuisine_unsat_label(tiny_db):
    r = solve(spec(lc={"cuisine": ["Mediterranean"]}), tiny_db)
    assert r.status == "unsat" and r.core == ["cuisine[Mediterranean]"]


def test_attractions_distinct(tiny_db):
    r = solve(spec(), tiny_db)
    sights = [d["attraction"] for d in r.plan if d["attraction"] != "-"]
    assert sights and len(sights) == len(set(sights))


def test_room_type_and_house_rule(tiny_db):
    # the cheapest stay is Beta Room (private, $50); only the rule makes it the Loft ($200)
    assert solve(spec(), tiny_db, optimize="cost").plan[0]["accommodation"] == "Beta Room, Beta"
    r = solve(spec(lc={"room type": "entire room"}), tiny_db, optimize="cost")
    assert r.status == "sat" and r.plan[0]["accommodation"] == "Beta Loft, Beta"
    r = solve(spec(lc={"room type": "shared room"}), tiny_db)  # Beta Bunk needs 5 nights
    assert r.status == "unsat" and {"room_type[Beta]", "minimum_nights[Beta]"} <= set(r.core)
    r = solve(spec(lc={"house rule": "smoking", "room type": "entire room"}), tiny_db)
    assert r.status == "unsat" and {"room_type[Beta]", "house_rule[Beta]"} <= set(r.core)


def test_rooms_for_a_group(tiny_db):
    # 3 people: Beta Room sleeps 1 (3 rooms), Beta Loft sleeps 4 (1 room)
    r = solve(spec(people_number=3, budget=100000, lc={"room type": "private room"}), tiny_db, optimize="cost")
    assert r.status == "sat" and r.plan[0]["accommodation"] == "Beta Room, Beta"


def test_budget_unsat_and_cheapest(tiny_db):
    r = solve(spec(budget=200), tiny_db)
    assert r.status == "unsat" and "budget" in r.core
    r = solve(spec(budget=5000), tiny_db, optimize="cost", rules=TRAVELPLANNER)
    assert r.status == "sat" and r.optimal is True
    # cheapest: drive both ways ($45 + $45), Beta Room 2 nights ($100), 5 cheapest meals ($100)
    assert r.cost == pytest.approx(290.0)


def test_multi_city_route(tiny_db):
    # Alpha -> Beta -> Gamma -> Alpha is impossible (Gamma -> Alpha is a multi-day drive),
    # but Beta -> Gamma -> Beta is not a route either: the trip is unsat with transport reasons
    s = spec(dest="Eastland", days=5, visiting_city_number=2, date=DATES5)
    r = solve(s, tiny_db)
    assert r.status == "unsat"
    assert any(c.startswith("transport[leg") for c in r.core)


def test_timeout_is_not_unsat(tiny_db, monkeypatch):
    # Z3 giving up (as on a timeout) is reported as unknown, with its reason: no plan, no core
    monkeypatch.setattr(z3.Solver, "check", lambda self, *a: z3.unknown)
    monkeypatch.setattr(z3.Solver, "reason_unknown", lambda self: "timeout")
    for s in (spec(), spec(budget=200)):  # a feasible spec and an infeasible one
        r = solve(s, tiny_db, timeout=0.5)
        assert r.status == "unknown" and r.plan is None and r.core == [] and r.reason_unknown == "timeout"


def test_a_real_timeout_is_not_unsat(tiny_db):
    # whatever Z3 manages in a microsecond, it never turns into "no plan exists"
    for s in (spec(), spec(budget=200)):
        r = solve(s, tiny_db, timeout=0.000001)
        truth = solve(s, tiny_db).status
        assert r.status in (truth, "unknown")
        if r.status == "unknown":
            assert r.plan is None and r.core == []


def test_travel_day_meals_are_skipped_only_when_nothing_else_fits(tiny_db):
    # taxis both ways ($900 + $905), Beta Room 2 nights ($100): with every travel-day meal the
    # cheapest plan costs $2,005; TravelPlanner lets a travel day go without meals, so at $2,000
    # a plan exists, with a warning per meal left out (TravelPlanner's rules: under the timeline
    # rules a nine-hour taxi leaves some meals on the way anyway, see test_timeline.py)
    dates = ["2022-03-02", "2022-03-03", "2022-03-04"]
    roomy = solve(spec(date=dates, lc={"transportation": "no self-driving"}, budget=5000), tiny_db, rules=TRAVELPLANNER)
    assert roomy.status == "sat" and roomy.warnings == []
    tight_spec = spec(date=dates, lc={"transportation": "no self-driving"}, budget=2000)
    tight = solve(tight_spec, tiny_db, rules=TRAVELPLANNER)
    assert tight.status == "sat" and tight.cost <= 2000
    from tripsmt.planner.verify import verify

    assert verify(tight_spec, tight.plan, tiny_db).passed
    assert tight.warnings and all("is not planned" in w for w in tight.warnings)
    travel_meals = [tight.plan[d][m] for d in (0, 2) for m in ("breakfast", "lunch", "dinner")]
    assert "-" in travel_meals
    # too small even without them: unsat, and the core names the budget
    broke = solve(spec(date=dates, lc={"transportation": "no self-driving"}, budget=1500), tiny_db, rules=TRAVELPLANNER)
    assert broke.status == "unsat" and "budget" in broke.core


def test_travel_day_attractions_are_skipped_only_when_needed(tmp_path):
    from tripsmt.planner.db.writer import Writer
    from tripsmt.planner.verify import verify

    path = tmp_path / "one_sight.sqlite"
    with Writer(path, kind="fixture", source="test") as w:
        w.states(["S"])
        w.cities([{"name": "Alpha", "state": "S"}, {"name": "Beta", "state": "S"}])
        w.flights([
            {"flight_number": "F1", "origin": "Alpha", "destination": "Beta", "date": "2022-03-01",
             "dep_time": "08:00", "arr_time": "09:30", "price": 100},
            {"flight_number": "F2", "origin": "Beta", "destination": "Alpha", "date": "2022-03-03",
             "dep_time": "20:00", "arr_time": "21:30", "price": 100},
        ])
        w.restaurants([{"name": f"Diner {i}", "city": "Beta", "cuisines": "Cafe", "average_cost": 10, "rating": 4.0}
                       for i in range(9)])
        w.attractions([{"name": "The Only Museum", "city": "Beta"}])
        w.accommodations([{"name": "Inn", "city": "Beta", "room_type": "Private room", "price": 50,
                           "minimum_nights": 1, "maximum_occupancy": 2, "rating": 4.0, "house_rules": ""}])
        w.finish()
    # arriving 09:30 puts day 1's attraction in Beta, leaving at 20:00 day 3's: three needed,
    # one exists; TravelPlanner needs one on the full day only
    s = spec(budget=2000)
    r = solve(s, path)
    assert r.status == "sat", r.core
    assert [d["attraction"] for d in r.plan] == ["-", "The Only Museum, Beta;", "-"]
    assert len(r.warnings) == 2 and all("has no attraction" in w for w in r.warnings)
    assert verify(s, r.plan, path).passed


@pytest.mark.parametrize("changes, message", [
    ({"org": "Nowhere"}, "unknown city 'Nowhere'"),
    ({"dest": "Atlantis"}, "unknown city 'Atlantis'"),
    ({"lc": {"room type": "bogus"}}, "unknown room type 'bogus'"),
])
def test_solve_refuses_a_spec_the_database_cannot_hold(tiny_db, changes, message):
    """solve() encodes the spec itself, so it checks it as the section API checks a program's calls:
    an unknown place or rule is a SpecError, never a problem that quietly drops it."""
    with pytest.raises(SpecError, match=message):
        solve(spec(**changes), tiny_db)

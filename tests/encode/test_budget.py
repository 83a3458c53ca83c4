"""Absurd but valid values: a budget far beyond Z3's 32-bit pseudo-Boolean numbers, 30 days,
100 people - planned or proven infeasible, never rejected by an arithmetic limit."""

from __future__ import annotations

import datetime as dt

import pytest
import z3

from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.encode.encoding import PB_MAX, Encoding
from tripsmt.planner.errors import SpecError
from tripsmt.planner.rules import TRAVELPLANNER
from tripsmt.planner.solve import solve
from tripsmt.planner.spec import TripSpec
from tripsmt.planner.verify import verify

from .test_sections import spec


def trip(days: int, people: int, budget: float, **kw) -> TripSpec:
    start = dt.date(2022, 3, 1)
    dates = [(start + dt.timedelta(days=i)).isoformat() for i in range(days)]
    return spec(days=days, date=dates, people_number=people, budget=budget, **kw)


@pytest.mark.parametrize("budget", [21_474_837, 21_474_836.48, 1e9, 1e15])
def test_huge_budget_is_planned(tiny_db, budget):
    # 21,474,837 dollars is 2**31 cents and more: "k is too large" for a pseudo-Boolean bound
    s = spec(budget=budget)
    for prefer in ("any", "cheapest"):
        r = solve(s, tiny_db, prefer=prefer, rules=TRAVELPLANNER)
        assert r.status == "sat", r.reason_unknown
        assert verify(s, r.plan, tiny_db).passed
    assert r.optimal is True and r.cost == pytest.approx(290.0)


def test_infinite_budget_is_no_constraint_and_nan_is_refused():
    # the spec refuses both; the budget section must not crash on them either
    from tripsmt.planner.encode import budget

    for value in (float("inf"), float("nan")):
        with pytest.raises(SpecError, match="finite"):
            spec(budget=value)
    p = _problem([(z3.Bool("a"), 100)])
    p.spec.budget = float("inf")
    budget.encode(p)
    assert "budget" not in p.labels
    p.spec.budget = float("nan")
    with pytest.raises(SpecError, match="NaN"):
        budget.encode(p)


def test_the_budget_is_counted_to_the_cent(tiny_db):
    # the cheapest plan with every meal costs $290.00 exactly (TravelPlanner's rules, where every
    # travel-day meal has a place): it fits $290 but not $289.999, where only the fallback (a
    # travel-day meal left out) fits
    assert solve(spec(budget=290), tiny_db, rules=TRAVELPLANNER).warnings == []
    r = solve(spec(budget=289.999), tiny_db, rules=TRAVELPLANNER)
    assert r.status == "sat" and r.warnings and r.cost <= 289.99


def test_thirty_days_and_a_hundred_people_are_answered(tiny_db):
    # Beta has 6 restaurants and 4 attractions: a month there is proven infeasible, for reasons
    r = solve(trip(30, 100, 1e9), tiny_db, timeout=60)
    assert r.status == "unsat" and r.core
    assert any(c.startswith(("restaurants[", "attractions[", "accommodation[")) for c in r.core), r.core


def test_a_hundred_people_on_a_short_trip_get_a_cheapest_plan(tiny_db):
    r = solve(spec(people_number=100, budget=1e9), tiny_db, optimize="cost")
    assert r.status == "sat" and r.optimal is True
    assert verify(spec(people_number=100, budget=1e9), r.plan, tiny_db).passed


def _problem(pairs, **kw) -> Encoding:
    p = Encoding(spec=spec(**kw), db=None, solver=z3.Solver())  # type: ignore[arg-type]
    p.pb_costs["x"] = pairs
    return p


def test_cost_at_most_picks_a_form_without_limits():
    a, b, c = z3.Bools("a b c")
    small = _problem([(a, 100), (b, 200)])
    assert z3.is_true(small.cost_at_most(300))  # nothing costs more than everything
    assert z3.is_app_of(small.cost_at_most(250), z3.Z3_OP_PB_LE)
    # a cost beyond 32 bits, and a bound beyond 32 bits: linear arithmetic, same meaning
    big = _problem([(a, 3 * 10**9), (b, 5), (c, PB_MAX)])
    bound = big.cost_at_most(3 * 10**9 + 4)
    assert not z3.is_app_of(bound, z3.Z3_OP_PB_LE)
    s = z3.Solver()
    s.add(bound)
    assert s.check(a) == z3.sat and s.check(a, b) == z3.unsat and s.check(b, c) == z3.sat
    wide = _problem([(a, PB_MAX), (b, PB_MAX), (c, 1)])
    bound = wide.cost_at_most(PB_MAX + 1)
    s = z3.Solver()
    s.add(bound)
    assert s.check(a, c) == z3.sat and s.check(a, b) == z3.unsat


def test_cost_step_is_the_common_divisor():
    a, b = z3.Bools("a b")
    assert _problem([(a, 300), (b, 1200)]).cost_step() == 300
    assert _problem([]).cost_step() == 1


@pytest.mark.shared
@pytest.mark.slow
def test_a_month_for_a_hundred_in_three_texan_cities(shared_tp_db):
    s = TripSpec.from_dict({
        "org": "Harrisburg", "dest": "Texas", "days": 30, "visiting_city_number": 3,
        "date": [(dt.date(2022, 3, 1) + dt.timedelta(days=i)).isoformat() for i in range(30)],
        "people_number": 100, "budget": 1e9, "local_constraint": {},
    })
    # (TravelPlanner's rules: Harrisburg-Texas is a 21-hour drive, too long for a day)
    r = solve(s, TravelDB(shared_tp_db), timeout=120, optimize="cost", rules=TRAVELPLANNER)
    assert r.status == "sat" and r.optimal is True, r.reason_unknown
    assert verify(s, r.plan, shared_tp_db).passed

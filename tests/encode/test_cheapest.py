"""``--optimize cost``: the cheapest plan, proven, and what "proven" rests on.

The oracle here shares nothing with the search: it tries every route and every split of the
days (all of them, no bounds), finds each one's cheapest plan by plain descent on the cost,
and takes the minimum.
"""

from __future__ import annotations

import functools
import itertools
import json
import operator
import time

import pytest
import z3

from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.encode import dates
from tripsmt.planner.encode.bounds import CostBounds, Skeleton
from tripsmt.planner.encode.legs import legs
from tripsmt.planner.encode.timeline import meal_splits
from tripsmt.planner.objective import _excluded, cheapest
from tripsmt.planner.paths import demo_db as demo_db_path
from tripsmt.planner.paths import resource_dir
from tripsmt.planner.rules import TIMELINE, TRAVELPLANNER
from tripsmt.planner.solve import solve
from tripsmt.planner.spec import TripSpec, load_specs
from tripsmt.planner.encode import encode_spec
from tripsmt.planner.verify import verify

from .test_sections import spec


@pytest.fixture(scope="module")
def demo_db():
    return TravelDB(demo_db_path())


def demo_multi() -> TripSpec:
    return load_specs(resource_dir("examples") / "demo_trip_multi.json")[0]


def encoded(s: TripSpec, db, rules: str = TIMELINE):
    p = encode_spec(s, db if isinstance(db, TravelDB) else TravelDB(db), z3.Solver(), rules=rules)
    facts = [z3.Bool(label) for label in p.labels] + [z3.Not(g) for g in p.fallbacks.values()]
    return p, facts


def descend(solver: z3.Solver, p, assumptions) -> int | None:
    """The cheapest cost under ``assumptions``, by asking for a cheaper plan until there is none."""
    best = None
    while True:
        extra = [] if best is None else [z3.PbLe(p.cost_pairs(), best - 1)]
        solver.push()
        solver.add(extra)
        answer = solver.check(*assumptions)
        if answer == z3.sat:
            best = p.cost_in(solver.model())
        solver.pop()
        assert answer != z3.unknown
        if answer == z3.unsat:
            return best


def skeleton_space(p):
    days = [list(dates.day_range(p, j)) for j in range(p.k + 1)]
    for route in itertools.permutations(range(len(p.v["candidates"])), p.k):
        for ts in itertools.product(*days):
            if all(a < b for a, b in itertools.pairwise(ts)):
                yield route, ts


def skeleton_minima(p, facts) -> dict:
    """(route indices, leg days) -> cheapest cost (None: no plan), for every skeleton."""
    s = z3.Solver()
    s.add(p.solver.assertions())
    s.add(facts)
    out = {}
    for route, ts in skeleton_space(p):
        assume = [p.v["route"][i][c] for i, c in enumerate(route)]
        assume += [t == d for t, d in zip(p.v["leg_day"], ts)]
        out[route, ts] = descend(s, p, assume)
    return out


# ------------------------------------------------------------------ the bounds
@pytest.mark.parametrize("minute, expected", [
    (4 * 60, {3}),        # before 05:00: every meal in the city reached
    (8 * 60, {2, 3}),     # breakfast either side, lunch and dinner there
    (12 * 60, {1, 2}),    # breakfast left behind, lunch either side, dinner there
    (16 * 60, {1}),       # breakfast and lunch behind, dinner there
    (18 * 60, {0, 1}),    # dinner either side
    (23 * 60, {0}),       # after 22:00: every meal in the city left
    (1440 + 60, {0}),     # arriving the next day
])
def test_travelplanner_meal_splits(minute, expected):
    # TravelPlanner's rules read the arrival alone, and every meal is in one city or the other
    assert meal_splits(TRAVELPLANNER, 0, minute) == {(3 - x, x) for x in expected}


@pytest.mark.parametrize("depart, arrive, expected", [
    (6 * 60, 7 * 60, {(0, 3)}),                  # leave at dawn: every meal in the city reached
    (8 * 60, 9 * 60, {(1, 2), (0, 3)}),          # breakfast either side
    (11 * 60, 21 * 60, {(1, 1)}),                # ten hours on the road: lunch on the way
    (12 * 60 + 30, 22 * 60 + 30, {(2, 0)}),      # breakfast and lunch before, dinner on the way
    (19 * 60, 23 * 60, {(3, 0)}),                # after dinner
    (9 * 60, 1440 + 60, {(1, 0)}),               # landing the next day
])
def test_timeline_meal_splits(depart, arrive, expected):
    assert meal_splits(TIMELINE, depart, arrive) == expected


@pytest.mark.parametrize("rules", [TIMELINE, TRAVELPLANNER])
def test_meal_splits_agree_with_the_restaurant_section(demo_db, rules):
    # a plan never puts more or fewer of a travel day's meals in either city than the bound allows
    p, facts = encoded(demo_multi(), demo_db, rules)
    s = z3.Solver()
    s.add(p.solver.assertions())
    s.add(facts)
    tried = 0
    for j, opts in enumerate(legs(p)):
        eaten = [z3.And(z3.Not(p.v["meal_skipped"][j][m]), z3.Not(p.v["meal_on_way"][j][m])) for m in range(3)]
        new = z3.Sum([z3.If(z3.And(e, x), 1, 0) for e, x in zip(eaten, p.v["meal_new"][j])])
        old = z3.Sum([z3.If(z3.And(e, z3.Not(x)), 1, 0) for e, x in zip(eaten, p.v["meal_new"][j])])
        seen = set()
        for o in opts:
            allowed = meal_splits(rules, o.depart_minute, o.arrival_minute)
            if allowed in seen:
                continue
            seen.add(allowed)
            for pair in set(itertools.product(range(4), repeat=2)) - allowed:
                tried += 1
                assert s.check(o.var, old == pair[0], new == pair[1]) == z3.unsat, (o, pair)
    assert tried > 20


@pytest.fixture(scope="module")
def demo_minima(demo_db):
    """The demo multi-city trip's encoding and every skeleton's cheapest plan (the oracle)."""
    p, facts = encoded(demo_multi(), demo_db)
    return p, facts, skeleton_minima(p, facts)


def test_bounds_never_exceed_a_skeletons_cheapest_plan(demo_minima):
    p, facts, minima = demo_minima
    bounds = CostBounds.build(p, _excluded(p, facts))
    listed = {(sk.route, sk.days): sk.bound for sk in bounds.skeletons()}
    cities = p.v["candidates"]
    feasible = 0
    for (route, ts), cost in minima.items():
        names = tuple(cities[c] for c in route)
        if cost is None:
            continue
        feasible += 1
        # every skeleton with a plan is listed, with a bound no higher than its cheapest plan
        assert (names, ts) in listed, (names, ts, cost)
        assert listed[names, ts] <= cost, (names, ts, listed[names, ts], cost)
        assert bounds.bound_of(names, ts) == listed[names, ts]
    assert feasible >= 5
    # and they are close: the cheapest skeleton's bound is within 10 % of its plan
    best = min(c for c in minima.values() if c is not None)
    assert min(listed.values()) >= 0.9 * best


def test_cuisine_bounds_never_exceed_a_skeletons_cheapest_plan(demo_db):
    # three cuisines to serve between two cities: the bounds rise, and stay below every plan
    s = TripSpec.from_dict({**demo_multi().to_dict(),
                            "local_constraint": {"cuisine": ["Mexican", "Italian", "Chinese"]}})
    p, facts = encoded(s, demo_db)
    plain = CostBounds.build(p, _excluded(p, facts))
    bounds = CostBounds.build(p, _excluded(p, facts), cuisines=["Mexican", "Italian", "Chinese"])
    solver = z3.Solver()
    solver.add(p.solver.assertions())
    solver.add(facts)
    cities = p.v["candidates"]
    raised = checked = 0
    for sk in itertools.islice(bounds.skeletons(), 8):
        assert sk.bound >= plain.bound_of(sk.route, sk.days)
        raised += sk.bound > plain.bound_of(sk.route, sk.days)
        assume = [p.v["route"][i][cities.index(c)] for i, c in enumerate(sk.route)]
        assume += [t == d for t, d in zip(p.v["leg_day"], sk.days)]
        cheapest_plan = descend(solver, p, assume)
        if cheapest_plan is not None:
            checked += 1
            assert sk.bound <= cheapest_plan, (sk, cheapest_plan)
    assert raised and checked >= 3


def test_covering_table_is_the_cheapest_choice(demo_db):
    # the knapsack against every choice of q restaurants, for a city with many cuisines
    s = TripSpec.from_dict({**demo_multi().to_dict(), "local_constraint": {"cuisine": ["French", "Mexican"]}})
    p, facts = encoded(s, demo_db)
    bounds = CostBounds.build(p, cuisines=["French", "Mexican"])
    c = bounds.cities.index("Tallahassee")
    items = bounds.restaurants[c]
    table = bounds._cover(c)
    for q in range(4):
        for wanted in range(4):
            choices = [sum(cost for cost, _ in pick) for pick in itertools.combinations(items, q)
                       if wanted & ~functools.reduce(operator.or_, (m for _, m in pick), 0) == 0]
            assert table[q][wanted] == min(choices, default=float("inf")), (q, wanted)


def test_skeletons_come_cheapest_bound_first(demo_db):
    p, facts = encoded(demo_multi(), demo_db)
    bounds = CostBounds.build(p, _excluded(p, facts))
    got = [sk.bound for sk in bounds.skeletons()]
    assert got == sorted(got) and len(got) == len({(sk.route, sk.days) for sk in bounds.skeletons()})
    below = [sk.bound for sk in bounds.skeletons(lambda: got[len(got) // 2])]
    assert below == [b for b in got if b < got[len(got) // 2]]


def test_no_bounds_for_an_encoding_they_cannot_read(tiny_db):
    p, _ = encoded(spec(), tiny_db)
    assert CostBounds.build(p) is not None
    p.costs["meals"] = z3.IntVal(0)  # an Int cost term (UnsatChristmas's fixed prices)
    assert CostBounds.build(p) is None


# ------------------------------------------------------------------ the cheapest plan
def test_cheapest_multi_city_plan_is_the_minimum_over_every_skeleton(demo_db, demo_minima):
    s = demo_multi()
    oracle = min(c for c in demo_minima[2].values() if c is not None)
    r = solve(s, demo_db, optimize="cost", timeout=60)
    assert r.status == "sat" and r.optimal is True, r.reason_unknown
    assert round(r.cost * 100) == oracle
    assert verify(s, r.plan, demo_db_path()).passed


@pytest.mark.parametrize("lc", [{}, {"room type": "entire room"}, {"transportation": "no self-driving"},
                                {"cuisine": ["French", "Indian"]}, {"house rule": "parties"}])
def test_cheapest_single_city_plan_matches_z3_optimize(tiny_db, lc):
    s = spec(people_number=2, budget=100000, lc=lc)
    r = solve(s, tiny_db, optimize="cost")
    p = encode_spec(s, TravelDB(tiny_db), z3.Optimize())
    p.solver.minimize(p.total_cost())
    answer = p.solver.check(*[z3.Not(g) for g in p.fallbacks.values()])
    if answer == z3.unsat:
        assert r.status == "unsat"
        return
    assert answer == z3.sat and r.status == "sat" and r.optimal is True
    assert round(r.cost * 100) == p.cost_in(p.solver.model())


def test_cheapest_with_a_fallback_gives_up_the_fewest_then_costs_the_least(tiny_db):
    # $2,000 with taxis only: no plan has every travel-day meal, so the fewest are left out
    s = spec(date=["2022-03-02", "2022-03-03", "2022-03-04"], lc={"transportation": "no self-driving"}, budget=2000)
    # (TravelPlanner's rules: the timeline rules leave those meals on the way, no fallback needed)
    plain = solve(s, tiny_db, prefer="any", rules=TRAVELPLANNER)
    r = solve(s, tiny_db, optimize="cost", rules=TRAVELPLANNER)
    assert r.status == "sat" and r.optimal is True and len(r.warnings) == len(plain.warnings) > 0
    assert verify(s, r.plan, tiny_db).passed
    # the oracle: Z3's Optimize over plans giving up that many
    p = encode_spec(s, TravelDB(tiny_db), z3.Optimize(), rules=TRAVELPLANNER)
    p.solver.add(z3.AtMost(*p.given_up, len(r.warnings)))
    p.solver.minimize(p.total_cost())
    assert p.solver.check() == z3.sat
    assert round(r.cost * 100) == p.cost_in(p.solver.model()) <= round(plain.cost * 100)


def test_no_bounds_still_proves(tiny_db, monkeypatch):
    # an encoding the bounds cannot read is searched as one skeleton of bound 0
    monkeypatch.setattr(CostBounds, "build", classmethod(lambda cls, *a, **k: None))
    r = solve(spec(budget=5000), tiny_db, optimize="cost", rules=TRAVELPLANNER)
    assert r.optimal is True and r.cost == pytest.approx(290.0)


def test_a_mixed_trip_is_bounded_as_one_class(tmp_path, monkeypatch):
    # fly out for $10, drive 100 km back for $5: the cheapest trip mixes modes, which only the
    # conflict rule forbids; without that rule the bounds must not split trips by transport class
    from tripsmt.planner.db.writer import Writer
    from tripsmt.planner.encode import encoding as problem_module

    path = tmp_path / "mixed.sqlite"
    with Writer(path, kind="fixture", source="test") as w:
        w.states(["S"])
        w.cities([{"name": "Alpha", "state": "S"}, {"name": "Beta", "state": "S"}])
        w.flights([{"flight_number": "F1", "origin": "Alpha", "destination": "Beta", "date": "2022-03-01",
                    "dep_time": "08:00", "arr_time": "09:30", "price": 10}])
        w.driving([{"origin": "Alpha", "destination": "Beta", "duration": "9 hours", "distance_km": 2000.0},
                   {"origin": "Beta", "destination": "Alpha", "duration": "1 hour", "distance_km": 100.0}])
        w.restaurants([{"name": f"Diner {i}", "city": "Beta", "cuisines": "Cafe", "average_cost": 10, "rating": 4.0}
                       for i in range(9)])
        w.attractions([{"name": f"Museum {i}", "city": "Beta"} for i in range(3)])
        w.accommodations([{"name": "Inn", "city": "Beta", "room_type": "Private room", "price": 50,
                           "minimum_nights": 1, "maximum_occupancy": 2, "rating": 4.0, "house_rules": ""}])
        w.finish()
    s = spec(budget=5000)
    with_rule = solve(s, path, optimize="cost")
    assert with_rule.optimal is True and not any("Flight" in d["transportation"] for d in with_rule.plan)

    original = problem_module.Encoding.require

    def require(self, label, constraint, why):
        if label != "transport_conflict":
            original(self, label, constraint, why)

    monkeypatch.setattr(problem_module.Encoding, "require", require)
    mixed = solve(s, path, optimize="cost")
    q, facts = encoded(s, path)
    assert "transport_conflict" not in q.labels
    oracle = min(c for c in skeleton_minima(q, facts).values() if c is not None)
    assert mixed.optimal is True and round(mixed.cost * 100) == oracle < round(with_rule.cost * 100)
    assert {"Flight" in d["transportation"] for d in mixed.plan if d["transportation"] != "-"} == {True, False}


@pytest.mark.parametrize("dropped", [None, "departure_dates", "destination_cities", "cuisine[French]"])
def test_what_the_bounds_assume_is_asked_of_z3(demo_db, monkeypatch, dropped):
    # with a section's rule gone, the guard that relies on it must say so
    from tripsmt.planner.encode import encoding as problem_module
    from tripsmt.planner.objective import _search_solver, _served_cuisines, _skeletons_cover

    original = problem_module.Encoding.require

    def require(self, label, constraint, why):
        if label != dropped:
            original(self, label, constraint, why)

    monkeypatch.setattr(problem_module.Encoding, "require", require)
    trip = TripSpec.from_dict({**demo_multi().to_dict(), "local_constraint": {"cuisine": ["French"]}})
    p, facts = encoded(trip, demo_db)
    s = _search_solver(p, facts)
    assert _skeletons_cover(p, s, s.check) is (dropped not in ("departure_dates", "destination_cities"))
    assert _served_cuisines(p, s, s.check) == ([] if dropped == "cuisine[French]" else ["French"])


# ------------------------------------------------------------------ honesty
def test_a_timeout_is_never_proven(tiny_db):
    p, _ = encoded(spec(budget=5000), tiny_db)
    assert p.solver.check(*[z3.Not(g) for g in p.fallbacks.values()]) == z3.sat
    found = cheapest(p, p.solver.model(), deadline=time.perf_counter())
    assert found.proven is False and found.reason == "timeout" and found.model is not None


def test_an_undecided_check_is_never_proven(tiny_db, monkeypatch):
    original = z3.Solver.check

    def check(self, *assumptions):
        if any(str(a).startswith("cost_at_most") for a in assumptions):
            return z3.unknown
        return original(self, *assumptions)

    monkeypatch.setattr(z3.Solver, "check", check)
    # without bounds the search must ask Z3: with them, a first plan that meets its skeleton's lower
    # bound is proven with no check, and which plan Z3 finds first depends on the terms earlier tests
    # made in z3's shared context (this failed in the full suite, never alone)
    from tripsmt.planner.objective import Search

    monkeypatch.setattr(Search, "bounds", lambda self, m, caps=(): None)
    r = solve(spec(budget=5000), tiny_db, optimize="cost")
    assert r.status == "sat" and r.plan and r.optimal is False and r.reason_unknown is not None


def test_a_plan_below_its_bound_voids_the_proof(tiny_db, monkeypatch):
    # bounds that are wrong (too high) must be caught by the plans met, not believed
    listed = CostBounds.skeletons
    exact = CostBounds.bound_of

    def inflated(self, below=lambda: float("inf")):
        for sk in listed(self, below):
            yield Skeleton(sk.route, sk.days, sk.bound + 10**9)

    monkeypatch.setattr(CostBounds, "skeletons", inflated)
    monkeypatch.setattr(CostBounds, "bound_of", lambda self, route, days: exact(self, route, days) + 10**9)
    r = solve(spec(budget=5000), tiny_db, optimize="cost")
    assert r.status == "sat" and r.optimal is False and r.reason_unknown.startswith("internal")


def test_the_bench_counts_proven_plans(tiny_db, tmp_path):
    from tripsmt.planner.bench import travelplanner as bench

    specs = [spec(budget=5000), spec(budget=100000, lc={"room type": "entire room"})]
    for s, i in zip(specs, (1, 2)):
        s.idx = i
    assert bench.run(specs, tiny_db, optimize="cost").to_dict()["proven_optimal"] == 2
    assert bench.run(specs, tiny_db).to_dict()["proven_optimal"] == 2  # the default objective
    assert bench.run(specs, tiny_db, prefer="any").to_dict()["proven_optimal"] == 0
    json.dumps(bench.run(specs, tiny_db, optimize="cost").to_dict())


# ------------------------------------------------------------------ the shared dev queries
@pytest.mark.shared
@pytest.mark.slow
def test_dev_cheapest_plans_are_proven_and_verified(shared, shared_tp_db):
    db = TravelDB(shared_tp_db)
    specs = {s.idx: s for s in load_specs(shared / "travelplanner" / "queries" / "validation_dev.jsonl")}
    for idx in (22, 58, 109, 142, 151, 172):  # two to three cities, the slowest for Z3's Optimize
        r = solve(specs[idx], db, optimize="cost", timeout=60, rules=TRAVELPLANNER)
        assert r.status == "sat" and r.optimal is True, (idx, r.reason_unknown)
        assert verify(specs[idx], r.plan, shared_tp_db).passed, idx

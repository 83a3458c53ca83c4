"""The plan a traveller would pick: the objectives, and the search that proves a plan the best.

A plan is measured two ways, both read from the encoding's options:

* **time on the way** (``minutes``): every leg's door-to-door time - a flight's elapsed time in
  the air, a drive's or a taxi's duration (:meth:`Encoding.travel_pairs`);
* **cost** (``cost``): the trip's price in cents, as TravelPlanner's budget counts it, plus
  the meals the timeline leaves on the way at the cheapest local price (the plan does not pay
  them, but the traveller will: a flight at lunchtime is no saving).

An :class:`Objective` minimises measures in order (lexicographically):

* ``fastest`` (the default): the least time on the way, then the least cost;
* ``cheapest``: the least cost, then the least time on the way (``--optimize cost``; a request
  with no budget gets it);
* ``balanced``: the least cost plus :data:`VALUE_OF_TIME` dollars per traveller-hour on the way;
* ``any`` (``--any``): no objective - the first plan the solver finds, as before.

Every objective respects the budget (a labelled constraint) and the rules. The search is the one
``--optimize cost`` always used, for any measure (:class:`Search`): split the plans by skeleton
(route and leg days), list the skeletons in increasing lower bound
(:class:`~tripsmt.planner.encode.bounds.CostBounds`, given the measure's weights), find each
listed skeleton's best plan with Z3 by bisection on a pseudo-Boolean bound, until the next bound
reaches the best value found. A later measure is minimised among the plans that keep every
earlier one at its optimum (a literal capping it, assumed in every check; options and skeletons
that cannot meet the cap are left out of the bounds). A plan is *proven* best only when every
stage finished; a timeout gives the best plan found, ``proven`` False, never presented as proven.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import z3

from tripsmt.planner.encode import dates
from tripsmt.planner.encode.bounds import CostBounds, Skeleton, coefficients, var_id
from tripsmt.planner.encode.encoding import Encoding, PbSum, at_most, step_of
from tripsmt.planner.encode.legs import legs
from tripsmt.planner.errors import SpecError
from tripsmt.planner.terms import truth_of

FASTEST, CHEAPEST, BALANCED, ANY = "fastest", "cheapest", "balanced", "any"
#: the objectives ``--prefer`` takes
PREFERENCES = (FASTEST, CHEAPEST, BALANCED)
#: the objective of ``plan`` and ``solve`` when none is named (and the request has a budget)
DEFAULT = FASTEST
#: ``balanced``: what an hour on the way is worth, in dollars per traveller
VALUE_OF_TIME = 25

#: the measures, as they are named in results (``price``: what the plan pays, the budget's measure)
MINUTES, COST, WEIGHTED, PRICE = "minutes", "cost", "balanced", "price"
INF = float("inf")


@dataclass(frozen=True)
class Objective:
    name: str
    stages: tuple[str, ...]  # measures, minimised in this order
    words: str  # what it minimises, for people
    alternatives: tuple[str, ...]  # the objectives shown beside its plan (the trade-off)


OBJECTIVES = {
    FASTEST: Objective(FASTEST, (MINUTES, COST), "the least time on the way, then the least cost", (CHEAPEST,)),
    CHEAPEST: Objective(CHEAPEST, (COST, MINUTES), "the least cost, then the least time on the way", (FASTEST,)),
    BALANCED: Objective(BALANCED, (WEIGHTED,),
                        f"the least cost plus ${VALUE_OF_TIME} per traveller-hour on the way", (FASTEST, CHEAPEST)),
}


def choose(prefer: str | None, budget: float | None, optimize: str | None = None) -> Objective | None:
    """The objective a solve uses: ``prefer`` (a name of :data:`PREFERENCES`, ``any``, or None for
    the default); ``optimize="cost"`` (the older option) means ``cheapest``. With no budget the
    trip is the cheapest unless an objective is named. None: the first plan found (``any``)."""
    if optimize not in (None, "cost"):
        raise SpecError(f"unknown optimize {optimize!r}", hint="use --optimize cost or --prefer")
    if prefer is None:
        prefer = CHEAPEST if optimize == "cost" or budget is None else DEFAULT
    if prefer == ANY:
        return OBJECTIVES[CHEAPEST] if budget is None else None
    if prefer not in OBJECTIVES:
        raise SpecError(f"unknown objective {prefer!r}", hint="one of: " + ", ".join((*PREFERENCES, ANY)))
    return OBJECTIVES[prefer]


# --------------------------------------------------------------------------- measures
@dataclass
class Measure:
    """A sum of (Bool, weight) pairs and Int terms over an encoding, to minimise."""

    key: str
    pairs: list[tuple[z3.BoolRef, int]]
    terms: list[z3.ArithRef] = field(default_factory=list)  # Int terms (UnsatChristmas's fixed prices)
    _pb: PbSum | None = field(default=None, repr=False)

    def value(self, model: z3.ModelRef) -> int:
        truth = truth_of(model)
        chosen = sum(c for b, c in self.pairs if truth(b))
        return chosen + sum(model.eval(t, model_completion=True).as_long() for t in self.terms)

    def at_most(self, limit: int) -> z3.BoolRef:
        if self._pb is None:
            self._pb = PbSum(self.pairs)
        return at_most(self.pairs, self.terms, limit, self._pb)

    def step(self) -> int:
        return step_of(self.pairs, self.terms)


def measure(p: Encoding, key: str) -> Measure:
    """The measure ``key`` of :data:`MINUTES`, :data:`COST`, :data:`WEIGHTED` over ``p``."""
    if key == MINUTES:
        return Measure(key, p.travel_pairs())
    if key == PRICE:
        return Measure(key, p.cost_pairs(), list(p.costs.values()))
    priced = p.cost_pairs() + list(p.v.get("on_way_meals", []))
    if key == COST:
        return Measure(key, priced, list(p.costs.values()))
    if key == WEIGHTED:
        per_minute = VALUE_OF_TIME * 100 * p.people / 60  # cents per minute for the whole party
        return Measure(key, priced + [(b, round(m * per_minute)) for b, m in p.travel_pairs()], list(p.costs.values()))
    raise ValueError(f"unknown measure {key!r}")


# --------------------------------------------------------------------------- the search
@dataclass
class Found:
    """The best plan found for an objective: ``values`` holds each measure of it."""

    objective: Objective
    model: z3.ModelRef
    proven: bool  # no plan is better (among those giving up no more items)
    reason: str | None = None  # why not proven (timeout, ...)
    values: dict[str, int] = field(default_factory=dict)


@dataclass
class _Guards:
    """What the bounds may assume of an encoding, as Z3 confirmed it (see :meth:`Search.guards`)."""

    cover: bool
    classes: bool
    cuisines: list[str]
    excluded: set[int]


class Search:
    """One search over an encoding: the solver holding its constraints with the labels and the
    fallback choice asserted, reused by every objective asked of it (the plan's and the
    alternatives').

    The plans compared are those of the encoding with every labelled constraint and, as in the
    first solve, no fallback (or, when one was needed, no more items given up than ``model``
    gives up: a plan that skips meals is not "cheaper", it is worse). ``deadline`` (a
    ``time.perf_counter()`` value) stops every search with the best plan so far, not proven."""

    def __init__(self, p: Encoding, model: z3.ModelRef, *, fell_back: bool = False, deadline: float | None = None):
        self.p = p
        self.fell_back = fell_back
        self.deadline = deadline
        facts = [z3.Bool(label) for label in p.labels]
        if fell_back:
            given_up = sum(z3.is_true(model.eval(x, model_completion=True)) for x in p.given_up)
            facts.append(z3.AtMost(*p.given_up, given_up) if p.given_up else z3.BoolVal(True))
        else:
            facts += [z3.Not(g) for g in p.fallbacks.values()]
        self.facts = facts
        # the encoding's own solver (what it learnt in the first solve is kept): its labels are
        # assumed in every check already; the fallback choice rides on one more literal
        self.s = p.solver
        self._given = z3.Bool("search_facts")
        self.s.add(z3.Implies(self._given, z3.And([f for f in facts if not (z3.is_const(f) and str(f) in p.labels)])))
        self.stats: dict[str, Any] = {"optimize_skeletons": 0, "optimize_checks": 0}
        self._guards: _Guards | None = None
        self._limits: dict[tuple[str, int], z3.BoolRef] = {}
        self._day_is: dict | None = None
        self._bounds: dict[tuple, CostBounds | None] = {}
        self._measures: dict[str, Measure] = {}
        budget = p.spec.budget
        #: the budget as a cap on the price, in cents (None: no budget, or none a plan can reach)
        self.budget_cap = None if budget is None or budget != budget or budget in (INF, -INF) else \
            int(round(budget * 100, 6) // 1)

    # ------------------------------------------------------------------ plumbing
    def measure(self, key: str) -> Measure:
        """The measure ``key`` of this encoding (one object each: it keeps its Z3 arrays)."""
        if key not in self._measures:
            self._measures[key] = measure(self.p, key)
        return self._measures[key]

    def check(self, *assumptions) -> z3.CheckSatResult:
        if self.deadline is not None:
            left = self.deadline - time.perf_counter()
            if left <= 0:
                return z3.unknown
            self.s.set("timeout", max(1, int(left * 1000)))
        self.stats["optimize_checks"] += 1
        return self.s.check(self._given, *assumptions)

    def timed_out(self) -> bool:
        return self.deadline is not None and time.perf_counter() >= self.deadline

    def limit(self, m: Measure, value: int) -> z3.BoolRef:
        """A literal that, assumed, keeps the measure ``m`` at most ``value``."""
        key = (m.key, value)
        if key not in self._limits:
            self._limits[key] = z3.Bool(f"{m.key}_at_most[{value}]" if m.key != COST else f"cost_at_most[{value}]")
            self.s.add(z3.Implies(self._limits[key], m.at_most(value)))
        return self._limits[key]

    def guards(self) -> _Guards:
        """Asked of Z3 once: whether every plan's skeleton is one the bounds list, whether no plan
        mixes self-driving with flights or taxis, which requested cuisines every plan serves, and
        the options no plan can take."""
        if self._guards is None:
            p, s = self.p, self.s
            cover = _skeletons_cover(p, s, self.check)
            classes = _never_mixed(p, s, self.check) if cover else False
            cuisines = _served_cuisines(p, s, self.check) if cover else []
            self._guards = _Guards(cover, classes, cuisines, _excluded(p, self.facts) if cover else set())
        return self._guards

    def bounds(self, m: Measure, caps: tuple = ()) -> CostBounds | None:
        key = (m.key, caps)
        if key not in self._bounds:
            g = self.guards()
            bounds = None
            if g.cover and not m.terms:
                excluded = g.excluded | self._capped_out(caps)
                bounds = CostBounds.build(self.p, excluded, travel_meals=not self.fell_back, classes=g.classes,
                                          cuisines=g.cuisines, pairs=m.pairs)
            self._bounds[key] = bounds
        return self._bounds[key]

    def _capped_out(self, caps: tuple) -> set[int]:
        """Options no plan within the caps takes: an option whose own weight plus every other
        leg's lightest option already exceeds a cap (the other weights are not negative)."""
        out: set[int] = set()
        for key, value in caps:
            m = self.measure(key)
            if any(c < 0 for _, c in m.pairs):
                continue
            weight = coefficients(self.p, m.pairs)
            lightest = [min((weight.get(o.vid, 0) for o in opts), default=0) for opts in legs(self.p)]
            total = sum(lightest)
            for j, opts in enumerate(legs(self.p)):
                for o in opts:
                    if weight.get(o.vid, 0) + total - lightest[j] > value:
                        out.add(o.vid)
        return out

    def _within_cap(self, bounds: CostBounds, caps: tuple, refine, most: int = 2000) -> list | None:
        """The skeletons a plan within the last cap can have, in increasing refined bound: those
        the cap's own bounds list up to its value (few: the cap is an earlier measure's optimum),
        each refined under every cap. None when there are more than ``most`` (list by the
        measure's bounds instead)."""
        key, value = caps[-1]
        cap_bounds = self.bounds(self.measure(key))
        if cap_bounds is None:
            return None
        index = {c: i for i, c in enumerate(bounds.cities)}
        out = []
        for n, sk in enumerate(cap_bounds.skeletons(lambda: value + 1)):
            if n >= most:
                return None
            refined = refine(tuple(index[c] for c in sk.route), sk.days)
            if refined < INF:
                out.append(Skeleton(sk.route, sk.days, int(refined)))
        return sorted(out, key=lambda sk: sk.bound)

    def day_literals(self) -> dict[tuple[int, int], z3.BoolRef]:
        if self._day_is is None:
            self._day_is = _day_literals(self.p, self.s)
        return self._day_is

    # ------------------------------------------------------------------ searching
    def best(self, objective: Objective, model: z3.ModelRef) -> Found:
        """The best plan under ``objective``, starting from the plan ``model``."""
        caps: tuple = ()
        for key in objective.stages:
            m = self.measure(key)
            model, proven, reason = self.minimise(m, model, caps)
            if not proven:
                return Found(objective, model, False, reason, self.values(model, objective))
            caps = caps + ((key, m.value(model)),)
        return Found(objective, model, True, None, self.values(model, objective))

    def values(self, model: z3.ModelRef, objective: Objective) -> dict[str, int]:
        """The objective's measures of the plan, and its ``price`` (cents, what the plan pays)."""
        out = {key: self.measure(key).value(model) for key in dict.fromkeys((MINUTES, COST, *objective.stages))}
        out["price"] = self.p.cost_in(model)
        return out

    def minimise(self, m: Measure, model: z3.ModelRef, caps: tuple = ()) -> tuple[z3.ModelRef, bool, str | None]:
        """The plan of least ``m`` among those within ``caps`` ((measure, value) pairs), starting
        from ``model`` (which is within them): (model, proven, why not proven)."""
        p = self.p
        best, best_value = model, m.value(model)
        cap_literals = [self.limit(self.measure(key), value) for key, value in caps]
        bounds = self.bounds(m, caps)
        # the listing cannot see the caps (a time cap leaves only the quick legs, the budget may
        # leave only the slow ones): each listed skeleton is refined under them, with a witness
        limits = list(caps) + ([(PRICE, self.budget_cap)] if self.budget_cap is not None else [])
        others = [(self.bounds(self.measure(key)), value) for key, value in limits]
        witnesses: dict[tuple, list] = {}
        refine = None
        if bounds is not None and all(b is not None for b, _ in others):
            def refine(cs: tuple[int, ...], days: tuple[int, ...]) -> float:
                route = tuple(bounds.cities[c] for c in cs)
                value, witnesses[route, days] = bounds.bound_within(route, days, others)
                return value
        if self.timed_out():
            return best, False, "timeout"
        step = m.step()
        if bounds is not None:
            low = bounds.bound_of(*bounds.skeleton_of(best))
            if best_value < low:
                return best, False, f"internal: a plan is below its lower bound ({best_value} < {low})"
            day_is = self.day_literals()
            skeletons = self._within_cap(bounds, caps, refine) if caps and refine is not None else None
            if skeletons is None:
                skeletons = bounds.skeletons(lambda: best_value, refine=refine)
        else:
            skeletons = iter([None])
        for sk in skeletons:
            if sk is not None and sk.bound >= best_value:
                break  # listed in increasing bound: no skeleton left can beat the best
            bound = 0 if sk is None else sk.bound
            witness = [] if sk is None else witnesses.get((sk.route, sk.days), [])
            self.stats["optimize_skeletons"] += 1
            if sk is None:
                assume, lo = list(cap_literals), 0
            else:
                assume = [p.v["route"][i][bounds.cities.index(c)] for i, c in enumerate(sk.route)]
                assume += [day_is[j, d] for j, d in enumerate(sk.days)] + cap_literals
                lo = -(-int(bound) // step) * step
                # how far a proof got when it stops: no plan is below this (cents, or minutes)
                self.stats["optimize_lower_bound"] = {"measure": m.key, "value": sk.bound}
            hi = best_value - step
            probes = [lo, hi] if sk is not None else [hi]
            while lo <= hi:
                # the bound (often met exactly), then whether the skeleton beats the best at all,
                # then bisection in steps of the common divisor
                mid = probes.pop(0) if probes else lo + (hi - lo) // step // 2 * step
                if not lo <= mid <= hi:
                    continue
                answer = z3.unknown
                if witness and mid == lo:  # the bound's own legs and stays first: often the plan
                    answer = self.check(*assume, *witness, self.limit(m, mid))
                    witness = []
                    if answer != z3.sat:
                        answer = z3.unknown
                if answer == z3.unknown:
                    answer = self.check(*assume, self.limit(m, mid))
                if answer == z3.sat:
                    found = self.s.model()
                    value = m.value(found)
                    best, best_value = found, value
                    if sk is not None and value < bound:  # a real plan, but the bounds are wrong
                        return best, False, f"internal: a plan is below its lower bound ({value} < {bound})"
                    hi = value - step
                elif answer == z3.unsat:
                    lo = mid + step
                else:
                    return best, False, "timeout" if self.timed_out() else self.s.reason_unknown()
        self.stats.pop("optimize_lower_bound", None)
        return best, True, None


def cheapest(p: Encoding, model: z3.ModelRef, *, fell_back: bool = False, deadline: float | None = None) -> Found:
    """The cheapest plan of ``p`` (cost alone, no tie-break), starting from ``model``."""
    search = Search(p, model, fell_back=fell_back, deadline=deadline)
    only_cost = Objective("cost", (COST,), "the least cost", ())
    return search.best(only_cost, model)


# --------------------------------------------------------------------------- what the bounds assume
def _search_solver(p: Encoding, facts: list):
    """A fresh solver holding ``p``'s constraints with ``facts`` (the labels, the fallback choice)
    asserted outright rather than assumed, so every check starts from them."""
    s = z3.Solver()
    s.add(p.solver.assertions())
    s.add(facts)
    return s


def _excluded(p: Encoding, facts: list) -> set[int]:
    """Ids of the Bools false in every plan: what the rules among ``facts`` forbid (options a
    transport rule forbids, stays of the wrong room type; :meth:`Encoding.forbid`). The bounds
    take their minima over the others."""
    asserted = {str(f) for f in facts if z3.is_const(f)}
    return {var_id(p, b) for label, bools in p.forbidden.items() if label in asserted for b in bools}


def _skeletons_cover(p: Encoding, s, check) -> bool:
    """Whether every plan has a skeleton the bounds enumerate: each slot one candidate, no city
    twice, every leg on one of its days in increasing order (the destination and date sections'
    rules, confirmed by Z3 rather than assumed; one small check each is far quicker than one
    check of their disjunction)."""
    if any(key not in p.v for key in ("route", "leg_day", "candidates")):
        return False
    route, t = p.v["route"], p.v["leg_day"]
    bad = [z3.Not(z3.Or(row)) for row in route] + [z3.AtLeast(*row, 2) for row in route if len(row) > 1]
    bad += [z3.AtLeast(*col, 2) for col in zip(*route) if len(col) > 1]
    for j in range(p.k + 1):
        days = dates.day_range(p, j)
        bad.append(z3.Or(t[j] < days.start, t[j] >= days.stop))
        if j < p.k:
            bad.append(t[j] >= t[j + 1])
    for n, case in enumerate(bad):
        probe = z3.Bool(f"skeleton_outside_enumeration[{n}]")
        s.add(z3.Implies(probe, case))
        if check(probe) != z3.unsat:
            return False
    return True


def _never_mixed(p: Encoding, s, check) -> bool:
    """Whether no plan both self-drives and flies or takes a taxi (the transportation section's
    conflict rule, confirmed by Z3)."""
    opts = [o for leg in legs(p) for o in leg]
    driving = [o.var for o in opts if o.mode == "self-driving"]
    others = [o.var for o in opts if o.mode != "self-driving"]
    if not driving or not others:
        return True
    probe = z3.Bool("modes_mixed")
    s.add(z3.Implies(probe, z3.And(z3.Or(driving), z3.Or(others))))
    return check(probe) == z3.unsat


def _served_cuisines(p: Encoding, s, check) -> list[str]:
    """The requested cuisines some meal of every plan serves (the restaurant section's rule,
    confirmed by Z3 for each)."""
    out = []
    for cuisine in p.spec.local_constraint.cuisine or []:
        serving = [v for opts in p.v.get("restaurants", {}).values() for r, v in opts if cuisine in r.cuisines]
        probe = z3.Bool(f"no_meal_serves[{cuisine}]")
        s.add(z3.Implies(probe, z3.And([z3.Not(v) for v in serving])))
        if check(probe) == z3.unsat:
            out.append(cuisine)
    return out


def _day_literals(p: Encoding, s) -> dict[tuple[int, int], z3.BoolRef]:
    """A Bool per (leg, day) equal to "leg j leaves on day d": assumptions must be literals."""
    out = {}
    for j, t in enumerate(p.v["leg_day"]):
        for d in dates.day_range(p, j):
            out[j, d] = z3.Bool(f"leg_day[{j}]={d}")
            s.add(out[j, d] == (t == d))
    return out

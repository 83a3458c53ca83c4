"""Run the encoder and Z3 on a spec; turn a model into a plan, or an unsat core into reasons.

``solve`` never guesses: ``sat`` comes with a plan, ``unsat`` with the (minimised) labelled core,
and a timeout or ``unknown`` is reported as ``unknown`` with Z3's reason - never as either.
Whether a plan is *verified* is decided by :mod:`tripsmt.planner.verify`, not here
(:func:`solve_and_verify` runs both).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import z3

from tripsmt.planner import plan as planfmt
from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.encode import dates, encode_spec
from tripsmt.planner.encode.bounds import CostBounds
from tripsmt.planner.encode.legs import legs
from tripsmt.planner.encode.encoding import Encoding
from tripsmt.planner.spec import TripSpec

SAT, UNSAT, UNKNOWN = "sat", "unsat", "unknown"


@dataclass
class SolveResult:
    status: str  # "sat" | "unsat" | "unknown"
    spec: TripSpec
    plan: list[dict] | None = None
    core: list[str] = field(default_factory=list)  # labels of the unsat core
    reasons: dict[str, str] = field(default_factory=dict)  # label -> sentence
    cost: float | None = None  # dollars, as the encoder counts it
    seconds: float = 0.0  # encoding + solving
    solve_seconds: float = 0.0  # the solver's checks (with optimize="cost", the whole search)
    reason_unknown: str | None = None
    optimal: bool | None = None  # with optimize="cost": proven cheapest?
    core_minimal: bool | None = None  # unsat: no label of the core can be dropped
    stats: dict[str, Any] = field(default_factory=dict)
    verdict: Any = None  # tripsmt.planner.verify.Verdict when verified
    warnings: list[str] = field(default_factory=list)  # what a traveller should know about the plan

    @property
    def verified(self) -> bool:
        return self.status == SAT and self.verdict is not None and bool(self.verdict.passed)

    def to_dict(self) -> dict[str, Any]:
        out = {
            "idx": self.spec.idx,
            "status": self.status,
            "verified": self.verified,
            "plan": self.plan,
            "cost": self.cost,
            "seconds": round(self.seconds, 4),
            "solve_seconds": round(self.solve_seconds, 4),
            "core": self.core,
            "core_minimal": self.core_minimal,
            "reasons": [self.reasons[c] for c in self.core],
            "reason_unknown": self.reason_unknown,
            "optimal": self.optimal,
            "stats": self.stats,
            "warnings": self.warnings,
        }
        if self.verdict is not None:
            out["verification"] = self.verdict.to_dict()
        return out

    def __rich__(self):
        from tripsmt.planner.render import render_result

        return render_result(self)


def solve(
    spec: TripSpec,
    db: TravelDB | str | Path,
    *,
    timeout: float | None = 60.0,
    optimize: str | None = None,
    candidates: list[str] | None = None,
) -> SolveResult:
    """Encode ``spec`` over ``db`` with the reference encoder and solve it.

    ``candidates`` are the destination cities a program chose (its ``plan.visit(cities, …)``, in
    its order); None: the encoder takes them from the spec. Model-written section code is solved
    as the spec and candidates its calls describe (:mod:`tripsmt.planner.travel.domain`).

    ``timeout`` is in seconds (None: no limit). ``optimize="cost"`` asks for the cheapest plan
    within the timeout (:func:`cheapest`); the best plan found is returned with ``optimal``
    saying whether it was proven cheapest.
    """
    start = time.perf_counter()
    deadline = None if timeout is None else start + timeout
    if not isinstance(db, TravelDB):
        db = TravelDB(db)
    if spec.budget is None:  # no budget given: the cheapest trip
        optimize = "cost"
    solver = z3.Solver()
    if timeout is not None:
        solver.set("timeout", max(1, int(timeout * 1000)))
    problem = encode_spec(spec, db, solver, candidates=candidates)
    check_start = time.perf_counter()
    guards = list(problem.fallbacks.values())
    answer = solver.check(*[z3.Not(g) for g in guards])
    # fall back only when the fallbacks' absence is part of the reason (their guards in the core)
    fell_back = answer == z3.unsat and bool(set(map(str, solver.unsat_core())) & {str(z3.Not(g)) for g in guards})
    if fell_back:
        # no plan without the fallbacks (e.g. skipping a travel day's meal): allow them
        _time_left(solver, start, timeout)
        answer = solver.check()
    result = SolveResult(status=UNKNOWN, spec=spec, stats=dict(problem.stats))
    if answer == z3.sat:
        model = solver.model()
        if fell_back:
            model = _fewest_given_up(solver, problem, model, start, timeout)
        if optimize == "cost":
            found = cheapest(problem, model, fell_back=fell_back, deadline=deadline)
            model, result.optimal, result.reason_unknown = found.model, found.proven, found.reason
            result.stats.update(found.stats)
        result.status = SAT
        result.plan = extract_plan(problem, model)
        result.cost = problem.cost_in(model) / 100
        result.warnings = _fallback_warnings(problem, model)
    elif answer == z3.unsat:
        result.status = UNSAT
        core = [str(c) for c in solver.unsat_core()]
        budget = CORE_MINIMIZE_SECONDS if timeout is None else min(CORE_MINIMIZE_SECONDS, max(1.0, timeout / 4))
        core, result.core_minimal = minimize_core(solver.assertions(), core, budget)
        result.core = sorted(core, key=_label_order)
        result.reasons = {c: problem.labels.get(c, c) for c in result.core}
    else:
        result.reason_unknown = solver.reason_unknown()
    result.solve_seconds = time.perf_counter() - check_start
    result.seconds = time.perf_counter() - start
    return result


# --------------------------------------------------------------------- the cheapest plan
@dataclass
class Cheapest:
    model: z3.ModelRef
    proven: bool  # no plan of lower cost exists (among those giving up no more items)
    reason: str | None = None  # why not proven (timeout, ...)
    stats: dict[str, Any] = field(default_factory=dict)


def cheapest(p: Encoding, model: z3.ModelRef, *, fell_back: bool = False, deadline: float | None = None) -> Cheapest:
    """The cheapest plan of ``p``, starting from the plan ``model``, proven so when time allows.

    The plans compared are those of the encoding with every labelled constraint and, as in the
    first solve, no fallback (or, when one was needed, no more items given up than ``model``
    gives up). A plan is *proven* cheapest when Z3 shows that no plan costs less: skeleton by
    skeleton (route + leg days, :mod:`tripsmt.planner.encode.bounds`), cheapest lower bound
    first, each skeleton's cheapest plan found by bisection on a pseudo-Boolean cost bound (in
    steps of the costs' common divisor), until the next skeleton's bound reaches the best cost.
    Without bounds (an encoding they cannot read) the whole problem is one skeleton of bound 0.
    ``deadline`` (a ``time.perf_counter()`` value) stops the search with the best plan so far and
    ``proven`` False.
    """
    facts = [z3.Bool(label) for label in p.labels]
    if fell_back:
        given_up = sum(z3.is_true(model.eval(x, model_completion=True)) for x in p.given_up)
        facts.append(z3.AtMost(*p.given_up, given_up) if p.given_up else z3.BoolVal(True))
    else:
        facts += [z3.Not(g) for g in p.fallbacks.values()]
    s = _search_solver(p, facts)
    best, best_cost = model, p.cost_in(model)
    stats = {"optimize_skeletons": 0, "optimize_checks": 0}

    def check(*assumptions) -> z3.CheckSatResult:
        if deadline is not None:
            left = deadline - time.perf_counter()
            if left <= 0:
                return z3.unknown
            s.set("timeout", max(1, int(left * 1000)))
        stats["optimize_checks"] += 1
        return s.check(*assumptions)

    def stop(reason: str) -> Cheapest:
        return Cheapest(best, False, reason, stats)

    bounds = None
    if _skeletons_cover(p, s, check):
        bounds = CostBounds.build(p, _excluded(p, facts), travel_meals=not fell_back,
                                  classes=_never_mixed(p, s, check), cuisines=_served_cuisines(p, s, check))
    if deadline is not None and time.perf_counter() >= deadline:
        return stop("timeout")
    step = p.cost_step()
    limits: dict[int, z3.BoolRef] = {}

    def at_most(cents: int) -> z3.BoolRef:
        if cents not in limits:
            limits[cents] = z3.Bool(f"cost_at_most[{cents}]")
            s.add(z3.Implies(limits[cents], p.cost_at_most(cents)))
        return limits[cents]

    if bounds is not None:
        low = bounds.bound_of(*bounds.skeleton_of(best))
        if best_cost < low:
            return stop(f"internal: a plan costs less than its lower bound ({best_cost} < {low})")
        day_is = _day_literals(p, s)
        skeletons = bounds.skeletons(lambda: best_cost)
    else:
        skeletons = iter([None])
    for sk in skeletons:
        stats["optimize_skeletons"] += 1
        if sk is None:
            assume, lo = [], 0
        else:
            assume = [p.v["route"][i][bounds.cities.index(c)] for i, c in enumerate(sk.route)]
            assume += [day_is[j, d] for j, d in enumerate(sk.days)]
            lo = -(-sk.bound // step) * step
            stats["optimize_lower_bound"] = sk.bound / 100
        hi = best_cost - step
        probes = [lo, hi] if sk is not None else [hi]
        while lo <= hi:
            # the bound (often met exactly), then whether the skeleton beats the best at all (often
            # not: a bound counts no attractions), then bisection in steps of the common divisor
            mid = probes.pop(0) if probes else lo + (hi - lo) // step // 2 * step
            if not lo <= mid <= hi:
                continue
            answer = check(*assume, at_most(mid))
            if answer == z3.sat:
                found = s.model()
                cost = p.cost_in(found)
                bad = sk is not None and cost < sk.bound
                best, best_cost = found, cost
                if bad:  # a real plan, and cheaper: kept, but the bounds are wrong and prove nothing
                    return stop(f"internal: a plan costs less than its lower bound ({cost} < {sk.bound})")
                hi = cost - step
            elif answer == z3.unsat:
                lo = mid + step
            else:
                timed_out = deadline is not None and time.perf_counter() >= deadline
                return stop("timeout" if timed_out else s.reason_unknown())
    stats.pop("optimize_lower_bound", None)
    return Cheapest(best, True, None, stats)


def _search_solver(p: Encoding, facts: list):
    """A fresh solver holding ``p``'s constraints with ``facts`` (the labels, the fallback choice)
    asserted outright rather than assumed, so every check starts from them."""
    s = z3.Solver()
    s.add(p.solver.assertions())
    s.add(facts)
    return s


def _excluded(p: Encoding, facts: list) -> set[int]:
    """Ids of the Bools false in every plan, as propagating the facts shows (options a rule
    forbids, stays of the wrong room type): the bounds take their minima over the others."""
    goal = z3.Goal()
    goal.add(p.solver.assertions())
    goal.add(facts)
    out = set()
    for sub in z3.Then("simplify", "propagate-values")(goal):
        out |= {f.arg(0).get_id() for f in sub if z3.is_not(f) and z3.is_const(f.arg(0))}
    return out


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


def solve_and_verify(spec: TripSpec, db_path: str | Path, **kwargs) -> SolveResult:
    """:func:`solve`, then the independent verifier on the plan; ``result.verified`` tells."""
    from tripsmt.planner.verify import verify

    result = solve(spec, TravelDB(db_path), **kwargs)
    if result.status == SAT:
        result.verdict = verify(spec, result.plan, db_path)
    return result


#: seconds spent at most on shrinking an unsat core
CORE_MINIMIZE_SECONDS = 10.0

#: label prefixes in the order the minimiser tries to drop them: structure and availability
#: first, the user's own constraints (the ones a suggestion can relax) last, so they stay
_DROP_FIRST = ("departure_dates", "destination_cities", "attractions[", "restaurants[", "accommodation[",
               "transport_conflict", "transport[", "minimum_nights[")


def minimize_core(assertions, core: list[str], seconds: float) -> tuple[list[str], bool]:
    """Deletion-based core minimisation under a time budget (Z3's own minimiser has none).

    Returns the smaller core and whether it is proven minimal (every label was tried and is
    needed). A label whose removal cannot be decided in time is kept.
    """
    deadline = time.perf_counter() + seconds
    checker = z3.Solver()
    checker.add(assertions)
    core = list(core)
    minimal = True
    order = sorted(core, key=lambda c: next((i for i, p in enumerate(_DROP_FIRST) if c.startswith(p)), len(_DROP_FIRST)))
    for label in order:
        if label not in core:
            continue
        left = deadline - time.perf_counter()
        if left <= 0:
            return core, False
        checker.set("timeout", max(1, int(left * 1000)))
        trial = [c for c in core if c != label]
        answer = checker.check(*[z3.Bool(c) for c in trial])
        if answer == z3.unsat:
            smaller = {str(c) for c in checker.unsat_core()}
            core = [c for c in trial if c in smaller]
        elif answer == z3.unknown:
            minimal = False
    return core, minimal


def _time_left(solver, start: float, timeout: float | None) -> None:
    if timeout is not None:
        solver.set("timeout", max(1, int((timeout - (time.perf_counter() - start)) * 1000)))


def _fewest_given_up(solver, p: Encoding, model, start: float, timeout: float | None):
    """A model giving up as few items (meals, attractions) as the time allows: ask for one fewer
    until that is unsat (fewest) or undecided (the best found so far)."""
    def given_up(m) -> int:
        return sum(z3.is_true(m.eval(x, model_completion=True)) for x in p.given_up)

    n = given_up(model)
    while n > 0:
        guard = z3.Bool(f"given_up_at_most[{n - 1}]")
        solver.add(z3.Implies(guard, z3.AtMost(*p.given_up, n - 1)))
        _time_left(solver, start, timeout)
        if solver.check(guard) != z3.sat:
            break
        model = solver.model()
        n = given_up(model)
    return model


def _fallback_warnings(p: Encoding, model) -> list[str]:
    """A sentence per travel-day meal or attraction a fallback left out (where one could be)."""
    def true(x) -> bool:
        return z3.is_true(model.eval(x, model_completion=True))

    def at_origin(j: int, new: bool) -> bool:
        return (j == p.k and new) or (j == 0 and not new)

    out = []
    t = [model.eval(d, model_completion=True).as_long() for d in p.v["leg_day"]]
    for j in range(p.k + 1):
        for m, name in enumerate(("breakfast", "lunch", "dinner")):
            if true(p.v["meal_skipped"][j][m]) and not at_origin(j, true(p.v["meal_new"][j][m])):
                out.append(f"day {t[j] + 1} {name} is not planned: no plan exists with every travel-day meal "
                           "(too few restaurants or too small a budget)")
        if true(p.v["attraction_skipped"][j]) and not at_origin(j, true(p.v["attraction_new"][j])):
            out.append(f"day {t[j] + 1} has no attraction: no plan exists with one on every travel day "
                       "(too few attractions in the cities on the way)")
    return out


_ORDER = ("destination", "departure", "transport", "flight", "airline", "restaurant", "cuisine", "attraction",
          "accommodation", "minimum", "room", "house", "budget")


def _label_order(label: str) -> tuple[int, str]:
    for i, prefix in enumerate(_ORDER):
        if label.startswith(prefix):
            return (i, label)
    return (len(_ORDER), label)


# --------------------------------------------------------------------- model -> plan
def extract_plan(p: Encoding, model: z3.ModelRef) -> list[dict]:
    """The model as a plan in TravelPlanner's format (one record per day)."""

    def true(b) -> bool:
        return z3.is_true(model.eval(b, model_completion=True))

    spec = p.spec
    cands = p.v["candidates"]
    cities = [next(c for ci, c in enumerate(cands) if true(p.v["route"][i][ci])) for i in range(p.k)]
    t = [model.eval(d, model_completion=True).as_long() for d in p.v["leg_day"]]
    chosen = [next(o for o in opts if true(o.var)) for opts in legs(p)]
    fixed_meals = p.db.meta_number("meal_price_per_person") is not None

    meals = {c: [r for r in p.v["restaurants"][c].chosen(model)] for c in cities} if not fixed_meals else {}
    sights = {c: list(p.v["attractions"][c].chosen(model)) for c in cities}
    stays = {}
    if "stays" in p.v:
        stays = {c: p.v["stays"][c].chosen(model)[0] for c in cities}

    def place_of(slot: int) -> str:
        return spec.org if slot < 0 or slot >= p.k else cities[slot]

    def meal(city: str) -> str:
        if city == spec.org:
            return "-"
        if fixed_meals:
            return planfmt.format_generic_meal(city)
        r = meals[city].pop(0)
        return planfmt.format_place(r.name, r.city)

    def sight(city: str) -> str:
        if city == spec.org or not sights.get(city):
            return "-"
        a = sights[city].pop(0)
        return planfmt.format_attractions([(a.name, a.city)])

    def stay(city: str) -> str:
        if city == spec.org:
            return "-"
        if city not in stays:
            return planfmt.format_generic_stay(city)
        a = stays[city]
        return planfmt.format_place(a.name, a.city)

    plan = []
    for day in range(spec.days):
        rec: dict[str, Any] = {"days": day + 1}
        if day in t:
            j = t.index(day)
            old, new = place_of(j - 1), place_of(j)
            opt = chosen[j]
            rec["current_city"] = planfmt.current_city(old, new)
            rec["transportation"] = _transport_text(opt)
            for m, name in enumerate(("breakfast", "lunch", "dinner")):
                rec[name] = "-" if true(p.v["meal_skipped"][j][m]) else meal(new if true(p.v["meal_new"][j][m]) else old)
            rec["attraction"] = "-" if true(p.v["attraction_skipped"][j]) else sight(new if true(p.v["attraction_new"][j]) else old)
            rec["accommodation"] = stay(new) if day < spec.days - 1 else "-"
        else:
            slot = max(i for i in range(p.k) if t[i] < day)
            city = cities[slot]
            rec["current_city"] = city
            rec["transportation"] = "-"
            for name in ("breakfast", "lunch", "dinner"):
                rec[name] = meal(city)
            rec["attraction"] = sight(city)
            rec["accommodation"] = stay(city)
        plan.append({k: rec[k] for k in planfmt.DAY_KEYS})
    return plan


def _transport_text(opt) -> str:
    if opt.mode == "flight":
        f = opt.flight
        return planfmt.format_flight(
            f.flight_number, opt.origin, opt.destination, f.dep_time, f.arr_time, airline=f.airline
        )
    d = opt.drive
    cost = d.self_driving_cost if opt.mode == "self-driving" else d.taxi_cost
    return planfmt.format_drive(opt.mode, opt.origin, opt.destination, d.duration, d.distance_km, cost)

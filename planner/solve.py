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
from tripsmt.planner.encode import encode_spec
from tripsmt.planner.encode.encoding import Encoding
from tripsmt.planner.itinerary import alternative, chosen_options, extract_timeline
from tripsmt.planner.objective import OBJECTIVES, Search, choose
from tripsmt.planner.rules import TIMELINE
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
    optimal: bool | None = None  # with an objective: proven best under it? (None: no objective)
    core_minimal: bool | None = None  # unsat: no label of the core can be dropped
    stats: dict[str, Any] = field(default_factory=dict)
    verdict: Any = None  # tripsmt.planner.verify.Verdict when verified
    warnings: list[str] = field(default_factory=list)  # what a traveller should know about the plan
    objective: str = "any"  # the objective the plan is best for (tripsmt.planner.objective), or "any"
    objective_words: str = ""  # what that objective minimises, for people
    rules: str = TIMELINE  # the rule set travel days followed (tripsmt.planner.rules)
    travel_minutes: int | None = None  # the plan's time on the way, as the encoder counts it
    timeline: dict[str, Any] | None = None  # the plan's times (tripsmt.planner.itinerary)
    alternatives: list[dict[str, Any]] = field(default_factory=list)  # the other objectives' best plans
    #: unsat under the timeline rules: the plan TravelPlanner's rules admit and why ours refuse it
    travelplanner_plan: dict[str, Any] | None = None

    @property
    def verified(self) -> bool:
        return self.status == SAT and self.verdict is not None and bool(self.verdict.passed)

    def to_dict(self) -> dict[str, Any]:
        out = {
            "idx": self.spec.idx,
            "status": self.status,
            "verified": self.verified,
            "spec": self.spec.to_dict(),  # the trip asked for: an export names its travellers and budget
            "plan": self.plan,
            "cost": self.cost,
            "seconds": round(self.seconds, 4),
            "solve_seconds": round(self.solve_seconds, 4),
            "core": self.core,
            "core_minimal": self.core_minimal,
            "reasons": [self.reasons[c] for c in self.core],
            "reason_unknown": self.reason_unknown,
            "optimal": self.optimal,
            "objective": self.objective,
            "objective_words": self.objective_words,
            "rules": self.rules,
            "travel_minutes": self.travel_minutes,
            "timeline": self.timeline,
            "alternatives": self.alternatives,
            "stats": self.stats,
            "warnings": self.warnings,
        }
        if self.travelplanner_plan is not None:
            out["travelplanner_plan"] = {k: v for k, v in self.travelplanner_plan.items() if k != "result"}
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
    prefer: str | None = None,
    rules: str = TIMELINE,
    alternatives: bool = False,
    candidates: list[str] | None = None,
) -> SolveResult:
    """Encode ``spec`` over ``db`` with the reference encoder and solve it.

    ``candidates`` are the destination cities a program chose (its ``plan.visit(cities, …)``, in
    its order); None: the encoder takes them from the spec. Model-written section code is solved
    as the spec and candidates its calls describe (:mod:`tripsmt.planner.travel.domain`).

    ``timeout`` is in seconds (None: no limit). ``prefer`` names the objective
    (:mod:`tripsmt.planner.objective`: ``fastest`` - the default -, ``cheapest``, ``balanced``, or
    ``any`` for the first plan found; ``optimize="cost"`` is ``cheapest``); the best plan found in
    the time is returned, ``optimal`` saying whether it was proven best. ``rules`` is the rule set
    (:mod:`tripsmt.planner.rules`). ``alternatives``: also find the best plan of each other
    objective, for the trade-off shown beside the plan.
    """
    start = time.perf_counter()
    deadline = None if timeout is None else start + timeout
    if not isinstance(db, TravelDB):
        db = TravelDB(db)
    objective = choose(prefer, spec.budget, optimize)
    solver = z3.Solver()
    if timeout is not None:
        solver.set("timeout", max(1, int(timeout * 1000)))
    problem = encode_spec(spec, db, solver, candidates=candidates, rules=rules)
    check_start = time.perf_counter()
    guards = list(problem.fallbacks.values())
    answer = solver.check(*[z3.Not(g) for g in guards])
    # fall back only when the fallbacks' absence is part of the reason (their guards in the core)
    fell_back = answer == z3.unsat and bool(set(map(str, solver.unsat_core())) & {str(z3.Not(g)) for g in guards})
    if fell_back:
        # no plan without the fallbacks (e.g. skipping a travel day's meal): allow them
        _time_left(solver, start, timeout)
        answer = solver.check()
    result = SolveResult(status=UNKNOWN, spec=spec, stats=dict(problem.stats), rules=rules,
                         objective=objective.name if objective is not None else "any",
                         objective_words=objective.words if objective is not None else "")
    if answer == z3.sat:
        model = solver.model()
        if fell_back:
            model = _fewest_given_up(solver, problem, model, start, timeout)
        if objective is not None:
            model = _optimise(result, problem, model, objective, fell_back, deadline, alternatives)
        result.status = SAT
        result.plan = extract_plan(problem, model)
        result.cost = problem.cost_in(model) / 100
        result.travel_minutes = problem.travel_minutes_in(model)
        result.warnings = _fallback_warnings(problem, model)
        result.timeline = extract_timeline(problem, model, result.plan)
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


def _optimise(result: SolveResult, p: Encoding, model, objective, fell_back: bool, deadline, alternatives: bool):
    """The best plan under ``objective`` (filling ``result``'s optimal, reason and stats) and,
    with ``alternatives``, the best plan of each objective shown beside it."""
    search = Search(p, model, fell_back=fell_back, deadline=deadline)
    found = search.best(objective, model)
    result.optimal, result.reason_unknown = found.proven, found.reason
    result.stats["objective_values"] = dict(found.values)  # each measure of the plan (cents, minutes)
    if alternatives:
        for name in objective.alternatives:
            other = search.best(OBJECTIVES[name], found.model)
            result.alternatives.append(alternative(p, other, found))
    result.stats.update(search.stats)
    return found.model


def solve_and_verify(spec: TripSpec, db_path: str | Path, **kwargs) -> SolveResult:
    """:func:`solve`, then the independent verifier on the plan; ``result.verified`` tells."""
    from tripsmt.planner.verify import verify

    result = solve(spec, TravelDB(db_path), **kwargs)
    if result.status == SAT:
        result.verdict = verify(spec, result.plan, db_path, rules=result.rules, times=result.timeline)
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
            if true(p.v["meal_on_way"][j][m]):
                continue  # the timeline leaves it no place: no fallback
            if true(p.v["meal_skipped"][j][m]) and not at_origin(j, true(p.v["meal_new"][j][m])):
                out.append(f"day {t[j] + 1} {name} is not planned: no plan exists with every travel-day meal "
                           "(too few restaurants or too small a budget)")
        if true(p.v["attraction_on_way"][j]):
            continue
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
    chosen = chosen_options(p, model)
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
                gone = true(p.v["meal_skipped"][j][m]) or true(p.v["meal_on_way"][j][m])
                rec[name] = "-" if gone else meal(new if true(p.v["meal_new"][j][m]) else old)
            gone = true(p.v["attraction_skipped"][j]) or true(p.v["attraction_on_way"][j])
            rec["attraction"] = "-" if gone else sight(new if true(p.v["attraction_new"][j]) else old)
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

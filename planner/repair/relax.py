"""Encode a spec once and ask the solver what holds with some wishes given up.

:class:`Relaxable` runs the reference encoder once, then answers every "is there a plan if these
wish groups are dropped?" with ``solver.check(*assumptions)`` over the encoder's label literals:
a label not assumed is a constraint switched off. It never edits the encoder; it reads only the
labels, the fallback guards and the cost term that :class:`~tripsmt.planner.encode.encoding.Encoding`
exposes. Like :func:`tripsmt.planner.solve.solve`, it first forbids the encoder's fallbacks
(skipping a travel-day meal) and allows them only when their absence is part of the reason.

:meth:`Relaxable.least_cost` finds the cheapest plan with the other wishes kept by bisection on a
cost cap (whole dollars), with plain ``check`` calls: each answer is proven, a timeout is said.
"""

from __future__ import annotations

import math
import time
from collections.abc import Iterable
from dataclasses import dataclass, field

import z3
from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.encode import encode_spec
from tripsmt.planner.errors import was_interrupted
from tripsmt.planner.repair.groups import item_of
from tripsmt.planner.rules import TIMELINE
from tripsmt.planner.spec import TripSpec

SAT, UNSAT, UNKNOWN = "sat", "unsat", "unknown"


class Interrupted(KeyboardInterrupt):
    """Z3 was interrupted by Ctrl-C inside a check (it answers ``unknown`` / "canceled")."""


@dataclass
class Check:
    """One answer: ``status``; for sat the plan's cost (cents); for unsat the relaxable items of
    the core (the wishes that, together, admit no plan) and the whole core's labels."""

    status: str
    cost_cents: int | None = None
    core_items: frozenset[str] = frozenset()
    core: tuple[str, ...] = ()
    fell_back: bool = False
    model: z3.ModelRef | None = field(default=None, repr=False)
    reason: str | None = None


class Relaxable:
    """One spec, encoded once: :meth:`check` with any set of items dropped."""

    def __init__(self, spec: TripSpec, db: TravelDB, *, timeout: float = 20.0, rules: str = TIMELINE):
        self.spec = spec
        self.db = db
        self.timeout = timeout
        self.rules = rules
        encoding = z3.Solver()
        self.problem = encode_spec(spec, db, encoding, rules=rules)
        # Z3 assumes every assert_and_track literal in every check; a copy of the assertions
        # (``label => constraint``) leaves the labels free, so a label not assumed is switched off
        self.solver = z3.Solver()
        self.solver.add(encoding.assertions())
        self.labels = dict(self.problem.labels)
        self._guards = list(self.problem.fallbacks.values())
        self._not_guards = [z3.Not(g) for g in self._guards]
        self._not_guard_names = {str(x) for x in self._not_guards}
        self._cost_term = None
        self._caps: dict[int, z3.BoolRef] = {}
        self._others = 0
        self.checks = 0

    # --------------------------------------------------------------------------- items
    @property
    def items(self) -> list[str]:
        """The relaxable items this encoding has (groups, and one item per attraction category)."""
        out = []
        for label in self.labels:
            it = item_of(label)
            if it is not None and it not in out:
                out.append(it)
        return out

    def kept_literals(self, drop: Iterable[str]) -> list[z3.BoolRef]:
        drop = set(drop)
        return [z3.Bool(label) for label in self.labels if item_of(label) not in drop]

    # --------------------------------------------------------------------------- checks
    def check(self, drop: Iterable[str] = (), *, cap_dollars: int | None = None, timeout: float | None = None,
              want_model: bool = False, fallbacks: bool | None = None, also: Iterable[z3.BoolRef] = ()) -> Check:
        """Is there a plan with the items in ``drop`` given up (and, with ``cap_dollars``, a cost
        of at most that; ``also``: literals of :meth:`other_flights`)? Fallbacks are used only when
        no plan exists without them (``fallbacks=False``: never; ``True``: allowed from the start)."""
        drop = frozenset(drop)
        assumptions = self.kept_literals(drop) + list(also)
        if cap_dollars is not None:
            assumptions.append(self._cap(cap_dollars))
        if fallbacks:
            answer = self._run(assumptions, timeout)
            if answer == z3.sat:
                model = self.solver.model()
                return Check(SAT, self.problem.cost_in(model), fell_back=True, model=model if want_model else None)
            if answer == z3.unsat:
                core = tuple(str(c) for c in self.solver.unsat_core())
                return Check(UNSAT, core_items=frozenset(it for c in core if (it := item_of(c)) is not None),
                             core=core, fell_back=True)
            return Check(UNKNOWN, reason=self.solver.reason_unknown())
        answer = self._run(assumptions + self._not_guards, timeout)
        fell_back = False
        if answer == z3.unsat and self._guards and fallbacks is None:
            core_names = {str(c) for c in self.solver.unsat_core()}
            if core_names & self._not_guard_names:
                fell_back = True
                answer = self._run(assumptions, timeout)
        if answer == z3.sat:
            model = self.solver.model()
            return Check(SAT, self.problem.cost_in(model), fell_back=fell_back, model=model if want_model else None)
        if answer == z3.unsat:
            core = tuple(str(c) for c in self.solver.unsat_core())
            items = frozenset(it for c in core if (it := item_of(c)) is not None)
            return Check(UNSAT, core_items=items, core=core, fell_back=fell_back)
        return Check(UNKNOWN, reason=self.solver.reason_unknown())

    def _run(self, assumptions: list, timeout: float | None):
        t = self.timeout if timeout is None else timeout
        self.solver.set("timeout", max(1, int(t * 1000)))
        start = time.perf_counter()
        answer = self.solver.check(*assumptions)
        self.checks += 1
        if answer == z3.unknown and was_interrupted(self.solver.reason_unknown(), time.perf_counter() - start, t):
            raise Interrupted()
        return answer

    def other_flights(self, model: z3.ModelRef) -> z3.BoolRef:
        """A literal that, assumed, rules out every flight the plan of ``model`` takes."""
        from tripsmt.planner.itinerary import chosen_options

        flights = [o.var for o in chosen_options(self.problem, model) if o.flight is not None]
        self._others += 1
        lit = z3.Bool(f"repair_other_flights[{self._others}]")
        self.solver.add(z3.Implies(lit, z3.And([z3.Not(v) for v in flights])))
        return lit

    def _cap(self, dollars: int) -> z3.BoolRef:
        """A literal that, assumed, caps the trip's cost at ``dollars``."""
        if dollars not in self._caps:
            if self._cost_term is None:
                self._cost_term = self.problem.total_cost()
            lit = z3.Bool(f"repair_cost_cap[{dollars}]")
            self.solver.add(z3.Implies(lit, self._cost_term <= dollars * 100))
            self._caps[dollars] = lit
        return self._caps[dollars]

    def least_cost(self, drop: Iterable[str] = (), *, seconds: float = 20.0) -> tuple[int | None, bool]:
        """The least whole-dollar budget that admits a plan with ``drop`` given up (the budget
        itself among them or not): ``(dollars, proven)``; ``(None, True)`` when no plan exists at
        any cost, ``(best found, False)`` when time ran out first. The plan keeps every travel-day
        meal and sight when some plan at any cost does (the encoder's fallbacks are not a saving)."""
        drop = frozenset(drop) | {"budget"}
        deadline = time.perf_counter() + seconds
        first = self.check(drop, timeout=seconds)
        if first.status != SAT:
            return (None, first.status == UNSAT)
        # a plan with every meal and sight when one exists at any cost; the fallbacks only if not
        mode = first.fell_back
        hi = math.ceil(first.cost_cents / 100)  # feasible
        lo = -1  # infeasible (no plan costs less than nothing)
        while hi - lo > 1:
            left = deadline - time.perf_counter()
            if left <= 0:
                return hi, False
            mid = (lo + hi) // 2
            r = self.check(drop, cap_dollars=mid, timeout=left, fallbacks=mode)
            if r.status == SAT:
                hi = min(mid, math.ceil(r.cost_cents / 100))
            elif r.status == UNSAT:
                lo = mid
            else:
                return hi, False
        return hi, True

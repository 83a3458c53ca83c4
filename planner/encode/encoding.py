"""The shared state of one encoding: the spec, the data, the solver and the variables.

Sections (one module each in :mod:`tripsmt.planner.encode`) read what earlier sections built from a
:class:`Encoding` and add their own constraints through :meth:`Encoding.require`, which tracks
each group under a stable label so that an unsat core reads as a list of reasons.
"""

from __future__ import annotations

import ctypes
import math
from dataclasses import dataclass, field
from typing import Any

import z3

from tripsmt.planner import terms
from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.rules import RULE_SETS, TIMELINE
from tripsmt.planner.spec import TripSpec

#: the largest coefficient or bound Z3 takes in a pseudo-Boolean constraint (a C int)
PB_MAX = 2**31 - 1


@dataclass
class Leg:
    """One transportation between places: leg ``j`` leaves slot ``j-1`` (or the origin)."""

    index: int
    options: list[Any] = field(default_factory=list)  # TransportOption, filled by flights/driving
    vars: list[z3.BoolRef] = field(default_factory=list)

    @property
    def label(self) -> str:
        return f"transport[leg {self.index}]"


@dataclass
class Encoding:
    spec: TripSpec
    db: TravelDB
    solver: z3.Solver | z3.Optimize
    labels: dict[str, str] = field(default_factory=dict)  # label -> human description
    v: dict[str, Any] = field(default_factory=dict)  # named variables and derived terms
    #: cost terms (cents) of the sections that are not sums of (Bool, cents) pairs
    costs: dict[str, z3.ArithRef] = field(default_factory=dict)
    #: the costs of the other sections as pseudo-Boolean (Bool, cents) pairs
    pb_costs: dict[str, list[tuple[z3.BoolRef, int]]] = field(default_factory=dict)
    stats: dict[str, int] = field(default_factory=dict)
    #: relaxations tried only when no plan exists without them: name -> guard Bool
    #: (:func:`tripsmt.planner.solve.solve` first assumes every guard false)
    fallbacks: dict[str, z3.BoolRef] = field(default_factory=dict)
    #: one Bool per item a fallback can give up (a meal, an attraction): the solver keeps as
    #: few of them true as it can
    given_up: list[z3.BoolRef] = field(default_factory=list)
    #: the destination candidates the program chose (its ``plan.visit(cities, …)``); None: from the spec
    candidates: list[str] | None = None
    #: the rule set travel days follow (:mod:`tripsmt.planner.rules`): "timeline" or "travelplanner"
    rules: str = TIMELINE
    #: label -> the Bools it forbids (:meth:`forbid`)
    forbidden: dict[str, list[z3.BoolRef]] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.rules not in RULE_SETS:
            raise ValueError(f"unknown rules {self.rules!r}: use one of {', '.join(RULE_SETS)}")

    def fallback(self, name: str, items: list[z3.BoolRef]) -> None:
        """Let ``items`` (each "this one is given up") be true only under the guard of ``name``."""
        guard = self.fallbacks.setdefault(name, z3.Bool(f"allow[{name}]"))
        self.add([z3.Implies(item, guard) for item in items])
        self.given_up += items

    # ---------------------------------------------------------- constraints
    def require(self, label: str, constraint: z3.BoolRef | bool | list, why: str) -> None:
        """Add ``constraint`` under ``label`` (a stable name such as ``budget`` or
        ``room_type[Rockford]``), with ``why`` the sentence a user reads when it is in the core.
        Adding again under the same label strengthens that group."""
        if isinstance(constraint, (list, tuple)):
            constraint = terms.and_(list(constraint))
        if isinstance(constraint, bool):
            constraint = z3.BoolVal(constraint)
        if label in self.labels:
            # the label's literal is assumed true when solving: guard the extra group with it
            self.solver.add(z3.Implies(z3.Bool(label), constraint))
            return
        self.labels[label] = why
        self.solver.assert_and_track(constraint, z3.Bool(label))

    def forbid(self, label: str, bools: list[z3.BoolRef], why: str) -> None:
        """Require every Bool of ``bools`` (options, stays) false under ``label``, and remember
        them: the bounds leave out what a rule in force forbids (:attr:`forbidden`)."""
        self.require(label, [z3.Not(b) for b in bools], why)
        self.forbidden.setdefault(label, []).extend(bools)

    def add(self, constraint: z3.BoolRef | list) -> None:
        """Add a structural constraint (a definition, not a reason a user could relax)."""
        items = constraint if isinstance(constraint, (list, tuple)) else [constraint]
        if isinstance(self.solver, z3.Solver) and all(isinstance(c, z3.BoolRef) for c in items):
            terms.assert_all(self.solver, items)  # through the C API: thousands of these per trip
        else:
            for c in items:
                self.solver.add(c)

    def add_cost(self, section: str, pairs: list[tuple[z3.BoolRef, int]]) -> None:
        """Record a section's cost as (Bool, cents) pairs (pseudo-Boolean form)."""
        self.pb_costs[section] = [(b, int(c)) for b, c in pairs if c]

    def total_cost(self) -> z3.ArithRef:
        """The whole trip's cost in cents as one Int term (built on demand: only ``--optimize
        cost`` needs it, and building If-terms for every option is a fifth of encoding time)."""
        terms = list(self.costs.values())
        terms += [z3.If(b, c, 0) for pairs in self.pb_costs.values() for b, c in pairs]
        return z3.Sum(terms) if terms else z3.IntVal(0)

    def cost_in(self, model: z3.ModelRef) -> int:
        """The cost in cents of the plan ``model`` describes."""
        truth = terms.truth_of(model)
        chosen = sum(c for pairs in self.pb_costs.values() for b, c in pairs if truth(b))
        return chosen + sum(model.eval(t, model_completion=True).as_long() for t in self.costs.values())

    def cost_pairs(self) -> list[tuple[z3.BoolRef, int]]:
        """Every section's (Bool, cents) pairs in one list."""
        return [pair for pairs in self.pb_costs.values() for pair in pairs]

    def travel_pairs(self) -> list[tuple[z3.BoolRef, int]]:
        """(option Bool, minutes travelling) for every transport option: a plan's time on the way
        is the sum over the options it takes (set by the transportation section)."""
        return list(self.v.get("travel_minutes", []))

    def travel_minutes_in(self, model: z3.ModelRef) -> int:
        truth = terms.truth_of(model)
        return sum(m for b, m in self.travel_pairs() if truth(b))

    def cost_at_most(self, limit: int) -> z3.BoolRef:
        """"The trip costs at most ``limit`` cents", in the form Z3 handles best (:func:`at_most`)."""
        return at_most(self.cost_pairs(), list(self.costs.values()), limit)

    def cost_step(self) -> int:
        """The largest number of cents every plan's cost is a multiple of (1 with an Int cost term)."""
        return step_of(self.cost_pairs(), list(self.costs.values()))

    # -------------------------------------------------------------- facts
    @property
    def people(self) -> int:
        return self.spec.people_number

    @property
    def days(self) -> int:
        return self.spec.days

    @property
    def k(self) -> int:
        """Number of destination cities."""
        return self.spec.visiting_city_number

    def cars(self, per_car: int) -> int:
        return math.ceil(self.people / per_car)


class PbSum:
    """A sum of (Bool, weight) pairs, its arrays built once: each ``at_most(k)`` is then one call
    into Z3 (``z3.PbLe`` re-reads thousands of pairs through the Python layer every time)."""

    def __init__(self, pairs: list[tuple[z3.BoolRef, int]]):
        self.pairs = list(pairs)
        self.n = len(self.pairs)
        self.ctx = self.pairs[0][0].ctx if self.pairs else z3.main_ctx()
        self._args = (z3.Ast * self.n)(*[b.as_ast() for b, _ in self.pairs])
        self._coeffs = (ctypes.c_int * self.n)(*[c for _, c in self.pairs])

    def at_most(self, k: int) -> z3.BoolRef:
        return z3.BoolRef(z3.Z3_mk_pble(self.ctx.ref(), self.n, self._args, self._coeffs, int(k)), self.ctx)


def at_most(pairs: list[tuple[z3.BoolRef, int]], terms: list[z3.ArithRef], limit: int,
            pb: PbSum | None = None) -> z3.BoolRef:
    """"The sum of the (Bool, weight) ``pairs`` chosen and the Int ``terms`` is at most ``limit``",
    in the form Z3 handles best, with no arithmetic limit on the numbers.

    Z3's pseudo-Boolean constraints take 32-bit coefficients and bounds (a budget of
    $21,474,837 or more is "k is too large"). A limit no plan can reach (at least the sum of
    every positive pair: each is paid at most once) is no constraint at all; a limit or a weight
    beyond 32 bits, or an Int term, falls back to linear arithmetic.
    """
    limit = int(limit)
    if not terms:
        if limit >= sum(c for _, c in pairs if c > 0):
            return z3.BoolVal(True)
        if abs(limit) <= PB_MAX and all(abs(c) <= PB_MAX for _, c in pairs):
            return (pb or PbSum(pairs)).at_most(limit)
    sum_terms = list(terms) + [z3.If(b, c, 0) for b, c in pairs]
    return (z3.Sum(sum_terms) if sum_terms else z3.IntVal(0)) <= limit


def step_of(pairs: list[tuple[z3.BoolRef, int]], terms: list) -> int:
    """The largest number every sum of ``pairs`` is a multiple of (1 with an Int term)."""
    if terms:
        return 1
    return math.gcd(*(c for _, c in pairs)) or 1

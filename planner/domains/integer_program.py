"""The optimisation problem a domain program builds, and its exact solution with Z3.

This module runs inside the sandbox's child process: the domains' tools (``BlockSearch``,
``DistanceSearch``, …) create variables and constraints on one :class:`IntegerProgram`, the program
states the objective with ``minimize`` / ``maximize``, and the trusted ``solve`` finisher calls
:meth:`IntegerProgram.solve`.

Every problem here is linear: Z3 reals, some of them declared integral, linear constraints and a
linear objective. :meth:`IntegerProgram.solve` is exact:

1. **Infeasibility with reasons.** The constraints are checked with labels
   (``assert_and_track``) over the reals; if even the linear relaxation has no solution, there is
   no integral one either, and the unsat core's labels say why (a warehouse task that no station
   offers, say).
2. **Optimality by branch and bound over Z3's linear optimum.** ``z3.Optimize`` minimises the
   objective over the linear relaxation of a node (exact rational arithmetic); a node whose
   optimum is not better than the best integral solution found is pruned (by a whole unit when the
   objective only takes integer values); a fractional integral variable is branched on
   (``x <= floor`` / ``x >= floor + 1``); *lazy constraints* from the tools (the TSP's subtour
   cuts) are added where a solution violates them. When the tree is exhausted the best solution is
   proven optimal. A time limit ends the search as ``feasible`` (the best plan found, not proven)
   or ``unknown`` - never as optimal or infeasible.

Why not ``Optimize`` over integers directly: on these machines it needed 1-10 s per task
allocation scenario and did not prove a 10-city TSP optimal within 5 minutes in any of three
encodings; branch and bound over its linear optimum takes a fraction of a second (figures in
docs/domains.md).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

import z3
from tripsmt.planner.sandbox.policy import GeneratedCodeError

Values = dict[str, Fraction]
#: a lazy-constraint generator: (values of every variable, every integral variable integral?) -> cuts
Lazy = Callable[[Values, bool], list]


@dataclass
class Outcome:
    status: str  # "optimal" | "feasible" | "infeasible" | "unknown" | "unbounded"
    objective: Fraction | None = None
    values: Values = field(default_factory=dict)
    core: list[str] = field(default_factory=list)
    reasons: list[str] = field(default_factory=list)
    nodes: int = 0
    cuts: int = 0
    seconds: float = 0.0
    reason_unknown: str | None = None


class IntegerProgram:
    """Variables, labelled constraints, an objective, lazy constraints and named outputs."""

    def __init__(self) -> None:
        self.vars: dict[str, z3.ArithRef] = {}
        self.integral: set[str] = set()
        self.hard: list[z3.BoolRef] = []
        self.tracked: dict[str, z3.BoolRef] = {}
        self.reasons: dict[str, str] = {}
        self.objective: z3.ArithRef | None = None
        self.sense: str | None = None
        self.lazy: list[Lazy] = []
        self.outputs: dict[str, Callable[[Values], Any]] = {}

    # -- building ---------------------------------------------------------------------------
    def var(self, name: str, *, lo: int | None = None, hi: int | None = None, integral: bool = False) -> z3.ArithRef:
        if name in self.vars:
            raise ValueError(f"the program already has a variable {name!r} (was this step run twice?)")
        v = z3.Real(name)
        self.vars[name] = v
        if integral:
            self.integral.add(name)
        if lo is not None:
            self.hard.append(v >= lo)
        if hi is not None:
            self.hard.append(v <= hi)
        return v

    def binary(self, name: str) -> z3.ArithRef:
        return self.var(name, lo=0, hi=1, integral=True)

    def require(self, constraint: z3.BoolRef | bool, label: str | None = None, reason: str | None = None) -> None:
        """A constraint; a labelled one can appear in an infeasibility reason (``reason``)."""
        c = z3.BoolVal(constraint) if isinstance(constraint, bool) else constraint
        if label is None:
            self.hard.append(c)
            return
        if label in self.tracked:
            raise ValueError(f"the program already has a constraint {label!r} (was this step run twice?)")
        self.tracked[label] = c
        self.reasons[label] = reason or label

    def set_objective(self, sense: str, expr) -> None:
        if self.objective is not None:
            raise ValueError("the program already has an objective: call minimize or maximize once")
        if not isinstance(expr, z3.ArithRef) and not isinstance(expr, int | float | Fraction):
            raise TypeError(f"{sense} needs a number or a linear expression, not {type(expr).__name__}")
        self.objective = expr if isinstance(expr, z3.ArithRef) else z3.RealVal(expr)
        self.sense = sense

    def add_lazy(self, generator: Lazy) -> None:
        self.lazy.append(generator)

    def output(self, name: str, read: Callable[[Values], Any]) -> None:
        """Name a part of the plan: ``read(values)`` turns a solution into JSON."""
        self.outputs[name] = read

    def max_of(self, exprs: list, name: str) -> z3.ArithRef:
        """A variable that is at least every expression of ``exprs``; minimised, it is their
        maximum (the makespan of a set of loads). Integral when every expression is."""
        integral = all(self.is_integral(e) for e in exprs)
        m = self.var(name, integral=integral)
        for e in exprs:
            self.hard.append(m >= e)
        return m

    def is_integral(self, expr) -> bool:
        """True when ``expr`` takes integer values at every integral solution: a sum of integer
        multiples of integral variables and integer constants."""
        if isinstance(expr, int) and not isinstance(expr, bool):
            return True
        if not isinstance(expr, z3.ExprRef):
            return False
        if z3.is_rational_value(expr):
            return expr.denominator_as_long() == 1
        if z3.is_int_value(expr):
            return True
        if z3.is_const(expr):
            return str(expr) in self.integral
        k = expr.decl().kind()
        if k in (z3.Z3_OP_ADD, z3.Z3_OP_SUB, z3.Z3_OP_UMINUS, z3.Z3_OP_TO_REAL):
            return all(self.is_integral(c) for c in expr.children())
        if k == z3.Z3_OP_MUL:
            kids = expr.children()
            consts = [c for c in kids if z3.is_rational_value(c) or z3.is_int_value(c)]
            return len(kids) - len(consts) <= 1 and all(self.is_integral(c) for c in kids)
        if k == z3.Z3_OP_ITE:
            return all(self.is_integral(c) for c in expr.children()[1:])
        return False

    # -- solving ----------------------------------------------------------------------------
    def solve(self, timeout: float = 60.0) -> Outcome:
        start = time.perf_counter()
        deadline = start + timeout
        out = self._reasons_if_infeasible(deadline)
        if out is None:
            out = self._branch_and_bound(deadline)
        out.seconds = time.perf_counter() - start
        return out

    def finish(self, timeout: float = 60.0) -> dict[str, Any]:
        """:meth:`solve` as JSON: what the ``solve`` finisher returns to the engine."""
        out = self.solve(timeout)
        result: dict[str, Any] = {
            "status": out.status, "nodes": out.nodes, "cuts": out.cuts, "seconds": round(out.seconds, 4),
            "proven": out.status in ("optimal", "infeasible"),
        }
        if out.objective is not None:
            result["objective"] = float(out.objective)
            result["objective_exact"] = str(out.objective)
        if out.status in ("optimal", "feasible"):
            result["solution"] = {name: read(out.values) for name, read in self.outputs.items()}
        if out.status == "infeasible":
            result["core"] = out.core
            result["reasons"] = out.reasons
        if out.reason_unknown:
            result["reason_unknown"] = out.reason_unknown
        return result

    def _reasons_if_infeasible(self, deadline: float) -> Outcome | None:
        """None when the linear relaxation is feasible; else ``infeasible`` with every
        independent reason: a minimal core, then another among the labels left, and so on."""
        order = list(self.tracked)
        left = dict(self.tracked)
        core: list[str] = []
        while True:
            s = z3.Solver()
            s.set("core.minimize", True)
            _limit(s, deadline)
            s.add(self.hard)
            for label, c in left.items():
                s.assert_and_track(c, label)
            answer = s.check()
            if answer == z3.sat:
                break
            if answer == z3.unknown:
                if core:
                    break  # the reasons found so far are proofs already
                return Outcome("unknown", reason_unknown=s.reason_unknown())
            found = [str(c) for c in s.unsat_core()]
            if not found:
                if core:
                    break
                return Outcome("infeasible", core=[], reasons=[
                    "the program's constraints contradict each other (no labelled step is to blame)"])
            core.extend(found)
            for label in found:
                del left[label]
        if not core:
            return None
        core.sort(key=order.index)
        return Outcome("infeasible", core=core, reasons=[self.reasons[c] for c in core])

    def _branch_and_bound(self, deadline: float) -> Outcome:
        objective = self.objective if self.objective is not None else z3.RealVal(0)
        minimised = -objective if self.sense == "maximize" else objective
        step = 1 if self.objective is not None and self.is_integral(minimised) else 0
        opt = z3.Optimize()
        opt.add(self.hard)
        opt.add(list(self.tracked.values()))
        handle = opt.minimize(minimised)
        names = list(self.vars)
        ints = [n for n in names if n in self.integral]
        best: Fraction | None = None
        best_values: Values = {}
        nodes = cuts = 0
        stack: list[tuple] = [()]
        while stack:
            if time.perf_counter() >= deadline:
                return self._stopped(best, best_values, nodes, cuts, "time limit during branch and bound")
            branch = stack.pop()
            nodes += 1
            while True:  # solve this node, adding violated lazy constraints until none is
                opt.push()
                opt.add(*branch)
                _limit(opt, deadline)
                answer = opt.check()
                if answer == z3.unknown:
                    opt.pop()
                    return self._stopped(best, best_values, nodes, cuts, opt.reason_unknown())
                if answer == z3.unsat:
                    opt.pop()
                    values = None
                    break
                if _infinite(handle):
                    opt.pop()
                    return Outcome("unbounded", nodes=nodes, cuts=cuts)
                model = opt.model()
                values = {n: _value(model, self.vars[n]) for n in names}
                bound = _value(model, minimised)
                opt.pop()
                fractional = [n for n in ints if values[n].denominator != 1]
                new = self._violated_cuts(values, not fractional)
                if new:
                    opt.add(*new)
                    cuts += len(new)
                    continue
                break
            if values is None:
                continue
            if best is not None and (bound > best - 1 if step else bound >= best):
                continue  # cannot beat the best integral solution
            if fractional:
                name = max(fractional, key=lambda n: _fractionality(values[n]))
                v, f = self.vars[name], math.floor(values[name])
                down, up = branch + (v <= f,), branch + (v >= f + 1,)
                # depth first; the side the relaxation leans to is explored first
                stack.extend([down, up] if values[name] - f > Fraction(1, 2) else [up, down])
                continue
            best, best_values = bound, values
        if best is None:
            return Outcome("infeasible", nodes=nodes, cuts=cuts, core=[],
                           reasons=[_EXHAUSTED])
        status = "optimal" if self.objective is not None else "feasible"
        return Outcome(status, objective=self._user_sense(best) if self.objective is not None else None,
                       values=best_values, nodes=nodes, cuts=cuts)

    def _violated_cuts(self, values: Values, integral: bool) -> list:
        if not self.lazy:
            return []
        subst = [(self.vars[n], z3.RealVal(v)) for n, v in values.items()]
        found = []
        for generate in self.lazy:
            for cut in generate(values, integral):
                if z3.is_false(z3.simplify(z3.substitute(cut, *subst))):
                    found.append(cut)
        return found

    def _stopped(self, best, values, nodes, cuts, why) -> Outcome:
        if best is None:
            return Outcome("unknown", nodes=nodes, cuts=cuts, reason_unknown=why)
        return Outcome("feasible", objective=self._user_sense(best) if self.objective is not None else None,
                       values=values, nodes=nodes, cuts=cuts, reason_unknown=why)

    def _user_sense(self, minimised: Fraction) -> Fraction:
        return -minimised if self.sense == "maximize" else minimised


_EXHAUSTED = "no integral choice satisfies the program's constraints (the branch-and-bound search is exhausted)"


def _limit(solver, deadline: float) -> None:
    solver.set("timeout", max(1, int((deadline - time.perf_counter()) * 1000)))


def _value(model, expr) -> Fraction:
    v = model.eval(expr, model_completion=True)
    if z3.is_int_value(v):
        return Fraction(v.as_long())
    if z3.is_rational_value(v):
        return Fraction(v.numerator_as_long(), v.denominator_as_long())
    raise GeneratedCodeError(f"the solver's value {v} is not a rational number (a non-linear program?)")


def _infinite(handle) -> bool:
    return "oo" in str(handle.value())


def _fractionality(x: Fraction) -> Fraction:
    frac = x - math.floor(x)
    return min(frac, 1 - frac)


def linear_sum(terms: Iterable) -> z3.ArithRef:
    """``z3.Sum`` that also accepts an empty sequence (zero)."""
    terms = list(terms)
    return z3.Sum(terms) if terms else z3.RealVal(0)

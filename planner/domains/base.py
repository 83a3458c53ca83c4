"""The domain interface the program engine runs, and the pieces every domain shares.

A *domain* is one kind of planning problem (travel, block picking, TSP, …). It brings:

* its query schema: :meth:`Domain.load` turns a scenario (JSON) into a validated, typed spec,
  refusing bad input with a :class:`~tripsmt.planner.errors.SpecError`;
* its data tools and sandbox namespace: ``namespace`` names a trusted factory
  (``"module:function"``) that the sandbox calls in its child process with
  :meth:`Domain.namespace_args`; it returns the names injected into generated code (the tools,
  ``minimize``/``maximize``) and the trusted *finishers* the engine may call (``"solve"``);
* its program: :meth:`Domain.sections` lists :class:`Section` objects - the steps in words, the
  reference code and a grammar for what a model may write instead;
* its prompts (:meth:`Domain.prompt`), rendered from ``prompts/domains/`` (Jinja);
* an answer reader (:meth:`Domain.answer`), an **independent** checker (:meth:`Domain.check`)
  that confirms an answer's optimum without the encoder's code, and :meth:`Domain.agree`.

:class:`ProgramDomain` implements the parts that are the same for every domain from data: a
domain module declares its sections as a table and writes steps and descriptions in its prompt
folder. This module imports neither z3 nor the sandbox; the CLI can list domains cheaply.
"""

from __future__ import annotations

import json
import math
import re
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from functools import cache
from typing import Any, Protocol, runtime_checkable

from tripsmt.planner.errors import SpecError
from tripsmt.planner.llm.base import Grammar, Prompt
from tripsmt.planner.llm.grammar import build, choice, lit, rep, seq, star
from tripsmt.planner.prompting import environment, load_toml, numbers_in, render

#: answer statuses; "optimal" and "infeasible" are proofs, "feasible" a plan without one
OPTIMAL, FEASIBLE, INFEASIBLE, UNKNOWN, ERROR = "optimal", "feasible", "infeasible", "unknown", "error"
#: statuses that count as a delivered answer (a plan, or a proof that none exists)
DELIVERED = (OPTIMAL, FEASIBLE, INFEASIBLE)


@dataclass
class Section:
    """One part of a domain's program; the model writes its code, or the reference does."""

    name: str  # "objective", "route", …
    steps: list[str]  # the natural-language steps this section implements (from templates)
    reference_code: str  # the reference code (the same API the model's code calls)
    grammar: Grammar  # what the model may write here (GBNF)


@dataclass
class Answer:
    """What a program's run produced, read from the ``solve`` finisher's JSON."""

    status: str  # OPTIMAL | FEASIBLE | INFEASIBLE | UNKNOWN | ERROR
    objective: float | None = None  # the objective value the solver reports
    solution: dict[str, Any] = field(default_factory=dict)  # the domain's plan (block ids, route, …)
    reasons: list[str] = field(default_factory=list)  # infeasible: why, in words; error: what went wrong
    core: list[str] = field(default_factory=list)  # infeasible: the labels of the unsat core
    stats: dict[str, Any] = field(default_factory=dict)  # solver figures (nodes, cuts, seconds)

    @property
    def delivered(self) -> bool:
        return self.status in DELIVERED

    def to_dict(self) -> dict[str, Any]:
        return {"status": self.status, "objective": self.objective, "solution": self.solution,
                "reasons": self.reasons, "core": self.core, "stats": self.stats}


@dataclass
class Check:
    """The independent checker's verdict on an answer."""

    passed: bool  # the answer is a valid plan with the optimum, or a correct proof of infeasibility
    reason: str  # one line: what was confirmed, or what is wrong
    feasible: bool | None = None  # does the scenario have any solution (computed by the checker)
    optimum: float | None = None  # the checker's own optimum (None when infeasible)
    value: float | None = None  # the answer's objective recomputed by the checker from its plan
    method: str = ""  # how the optimum was established ("Held-Karp dynamic programming", …)

    def to_dict(self) -> dict[str, Any]:
        return {"passed": self.passed, "reason": self.reason, "feasible": self.feasible,
                "optimum": self.optimum, "value": self.value, "method": self.method}


@runtime_checkable
class Domain(Protocol):
    """What the engine needs from a domain (see the module docstring).

    Optional, used when present (:mod:`tripsmt.planner.engine`): ``code_of(section, completion)``,
    ``finish_args(spec)``, ``solve_reference(spec)``, and the finishers
    ``begin`` / ``end`` around each section run. ``check`` may return None (nothing to check).
    """

    name: str
    title: str
    namespace: str  # "module:function": the sandbox factory

    def load(self, query: Any) -> Any: ...

    def namespace_args(self, spec: Any) -> dict: ...

    def sections(self, spec: Any) -> list[Section]: ...

    def prompt(self, spec: Any, section: Section, done: list[tuple[Section, str]], retry: str | None) -> Prompt: ...

    def answer(self, spec: Any, finished: dict) -> Answer: ...

    def check(self, spec: Any, answer: Answer) -> Check: ...

    def agree(self, reference_answer: Answer, answer: Answer) -> bool: ...


# --------------------------------------------------------------------------------------------
# prompts (Jinja, rendered by tripsmt.planner.prompting) and grammar pieces


def render_string(source: str, **context: Any) -> str:
    """Render a template given as text (a step line from ``steps.toml``)."""
    return environment().from_string(source).render(**context)


@cache
def _steps_table(domain: str) -> dict[str, list[str]]:
    data = load_toml(f"domains/{domain}/steps.toml")
    return {name: list(entry["steps"]) for name, entry in data.items()}


def sep_list(item, most: int | None = None, sep: str = ", "):
    """One or more ``item`` separated by ``sep``; at most ``most`` of them when given (as many
    as the names the steps state: repeats and omissions stay writable, the language finite)."""
    if most == 1:
        return seq(item)
    return seq(item, star(seq(sep, item)) if most is None else rep(seq(sep, item), 0, most - 1))


def lines_with(steps: Sequence[str], word: str) -> list[str]:
    """The steps that contain ``word`` (the step a slot belongs to: each slot takes its own
    step's literals, not another slot's)."""
    return [s for s in steps if word in s]


def numbers_stated(steps: Sequence[str]) -> list[int]:
    """The whole numbers the steps state, each once, in order."""
    return list(dict.fromkeys(n for n in numbers_in(" ".join(steps)) if isinstance(n, int)))


def numbers_of(steps: Sequence[str]):
    """A whole number the steps state, written as a code literal: a slot's grammar admits the
    literals of its own steps, nothing else (steps that state none are a domain's bug)."""
    found = numbers_stated(steps)
    if not found:
        raise ValueError(f"no number is stated in the steps {list(steps)!r}")
    return choice([lit(str(n)) for n in found])


#: the goal functions every domain injects; a section's grammar admits the one its steps name
GOALS = ("minimize", "maximize")


def names_stated(vocabulary: Sequence[str], steps: Sequence[str]) -> list[str]:
    """The names of ``vocabulary`` that the steps state, in any case ("Minimize the distance"
    states ``minimize``), in the vocabulary's order."""
    text = " ".join(steps)
    return [v for v in vocabulary if re.search(r"(?<!\w)" + re.escape(v) + r"(?!\w)", text, re.IGNORECASE)]


def words_of(vocabulary: Sequence[str], steps: Sequence[str], quote: bool = True):
    """One of ``vocabulary`` that the steps state (steps that state none are a domain's bug)."""
    names = names_stated(vocabulary, steps)
    if not names:
        raise ValueError(f"none of {list(vocabulary)!r} is stated in the steps {list(steps)!r}")
    return choice([lit(f'"{n}"' if quote else n) for n in names])


def fixed_section(domain: str, name: str, line: str) -> SectionSpec:
    """A section whose code is one fixed line (a search the later sections use): the reference
    is that line and the grammar admits nothing else."""
    return SectionSpec(name, code=lambda s: line, grammar=lambda s, steps: build(f"{domain}/{name}", lit(line)))


def objective_section(domain: str, goal: str, expression: str) -> SectionSpec:
    """The section a domain's program ends with: ``goal(expression)``, ``goal`` being ``minimize``
    or ``maximize`` in the reference code, and the goal words its steps mention in the grammar
    (so a model that writes the other one has written a wrong program the grammar admits)."""
    return SectionSpec(
        "objective",
        code=lambda s: f"{goal}({expression})\n",
        grammar=lambda s, steps: build(f"{domain}/objective", seq(words_of(GOALS, steps, quote=False),
                                                                  lit(f"({expression})\n"))),
    )


# --------------------------------------------------------------------------------------------
# what a program's tools were asked (run in the sandbox's child, beside the tools)


class ProgramCalls:
    """What a program's tools were asked, as data: per section (the ``end`` finisher's
    *effect*, which decides whether a section the model chose is right) and for the whole
    program (the ``meaning`` finisher: the objective and the constraints, which the cross-check
    compares with the reference's). Tools call :meth:`note` with their arguments made
    order-free where order means nothing (a set of colours), and name the values they return
    with :meth:`name` so that a goal can say what it is of (``maximize`` of ``total_score``)."""

    def __init__(self) -> None:
        self.sections: dict[str, dict[str, Any]] = {}
        self.current = ""
        self._names: list[tuple[Any, str]] = []

    def note(self, call: str, value: Any) -> None:
        self.sections.setdefault(self.current, {})[call] = value

    def name(self, value: Any, text: str) -> Any:
        """Remember that ``value`` (an expression a tool returned) is ``text``; returns it."""
        self._names.append((value, text))
        return value

    def named(self, value: Any) -> str:
        """What ``value`` was named (``"a value of its own"`` for one no tool returned)."""
        return next((text for v, text in reversed(self._names) if v is value), "a value of its own")

    def goals(self, problem) -> dict[str, Callable[[Any], None]]:
        """``minimize`` and ``maximize`` over ``problem``, noting the goal and what it is of."""
        def goal(sense: str):
            def set_goal(expr):
                self.note("objective", {"goal": sense, "of": self.named(expr)})
                problem.set_objective(sense, expr)
            return set_goal
        return {"minimize": goal("minimize"), "maximize": goal("maximize")}

    def finishers(self) -> dict[str, Callable[..., Any]]:
        """``begin`` / ``end`` (a section's effect) and ``meaning`` (the whole program's)."""
        def begin(namespace, section: str) -> dict:
            self.current = section
            self.sections[section] = {}
            return {"ok": True}

        def end(namespace, section: str) -> dict:
            self.current = ""
            return {"ok": True, "effect": self.sections.get(section, {})}

        def meaning(namespace) -> dict:
            return {call: value for section in self.sections.values() for call, value in section.items()}

        return {"begin": begin, "end": end, "meaning": meaning}


# --------------------------------------------------------------------------------------------
# a domain's program as data


@dataclass(frozen=True)
class SectionSpec:
    """A row of a domain's section table: the reference code (from the spec) and the grammar
    (from the spec and the section's rendered steps, whose literals it admits); the steps come
    from ``prompts/domains/<domain>/steps.toml`` under the same name."""

    name: str
    code: Callable[[Any], str]
    grammar: Callable[[Any, list[str]], Grammar]


class ProgramDomain:
    """Everything of :class:`Domain` that is the same for every domain, driven by data.

    A domain is one module: ``TABLE`` (its sections, a list of :class:`SectionSpec`), ``load``
    (query JSON → the domain's spec), ``independent_check`` ((spec, answer) → :class:`Check`) and
    ``namespace`` (the sandbox factory), and a subclass that sets ``name``, ``title`` and
    ``names`` (what the factory injects, for ``tripsmt domain list``) and implements ``context``
    (the values the steps and prompts mention) and ``read_solution`` (the plan in the ``solve``
    finisher's ``solution``). A subclass may override any of these instead (a ``table``, its own
    ``load`` or ``check``, a ``namespace`` string "module:function").
    """

    name: str = ""
    title: str = ""
    names: tuple[str, ...] = ()
    #: objective values closer than this (relative) are equal (real distances)
    tolerance: float = 1e-9
    #: a section whose grammar admits at most this many programs is chosen by scoring each of
    #: them whole (``Backend.score``), not token by token: a small model that writes the first,
    #: shortest option greedily (one colour of three, one robot of three) ranks the whole lists
    #: right (docs/domains.md has the figures)
    whole_options: int = 64

    def _module_of(self, attr: str) -> str:
        """The name of the domain's module defining ``attr`` (a subclass elsewhere, a test's say,
        inherits its domain module's)."""
        for cls in type(self).__mro__:
            if cls is ProgramDomain:
                break
            if hasattr(sys.modules.get(cls.__module__), attr):
                return cls.__module__
        raise AttributeError(f"domain {self.name!r}: its module defines no {attr}")

    def _module(self, attr: str) -> Any:
        return getattr(sys.modules[self._module_of(attr)], attr)

    @property
    def namespace(self) -> str:
        return f"{self._module_of('namespace')}:namespace"

    @property
    def table(self) -> Sequence[SectionSpec]:
        return self._module("TABLE")

    def load(self, query: Any) -> Any:
        return self._module("load")(query)

    def answer(self, spec: Any, finished: dict) -> Answer:
        return answer_from_finished(finished, self.read_solution)

    def check(self, spec: Any, answer: Answer) -> Check:
        return self._module("independent_check")(spec, answer)

    def namespace_args(self, spec: Any) -> dict:
        """What the sandbox's namespace factory is called with: the scenario as JSON."""
        return {"scenario": spec.to_json()}

    # -- to implement ------------------------------------------------------------------------

    def context(self, spec: Any) -> dict[str, Any]:  # pragma: no cover - abstract
        """The values that steps, descriptions and the scenario summary mention."""
        raise NotImplementedError

    def read_solution(self, solution: dict) -> dict:  # pragma: no cover - abstract
        """The domain's plan from the ``solve`` finisher's ``solution`` (a missing or malformed
        output raises KeyError, TypeError or ValueError: an ``error`` answer)."""
        raise NotImplementedError

    # -- shared ------------------------------------------------------------------------------
    def sections(self, spec: Any) -> list[Section]:
        steps = _steps_table(self.name)
        ctx = self.context(spec)
        out = []
        for row in self.table:
            if row.name not in steps:
                raise KeyError(f"prompts/domains/{self.name}/steps.toml has no section {row.name!r}")
            lines = [render_string(s, **ctx).strip() for s in steps[row.name]]
            out.append(Section(name=row.name, steps=lines, reference_code=row.code(spec),
                               grammar=row.grammar(spec, lines)))
        return out

    def prompt(self, spec: Any, section: Section, done: list[tuple[Section, str]], retry: str | None) -> Prompt:
        from tripsmt.planner.travel.codegen import example_text  # the paper's zero-shot travel example

        ctx = self.context(spec)
        text = render(
            "domains/code.j2",
            travel_example=example_text(),
            domain=self.name,
            description=render(f"domains/{self.name}/description.md", **ctx),
            scenario=ctx.get("summary", ""),
            done=[(s.name, code) for s, code in done],
            section=section,
            retry=retry,
        )
        return Prompt(template="domains/code", text=text)

    def agree(self, reference_answer: Answer, answer: Answer) -> bool:
        """Same decision (a plan / no plan) and, for optimal plans, the same objective."""
        if reference_answer.status != answer.status:
            return False
        if answer.status == OPTIMAL:
            return close(reference_answer.objective, answer.objective, self.tolerance)
        return True

    def describe(self) -> dict[str, Any]:
        """What ``tripsmt domain list`` shows."""
        return {"name": self.name, "title": self.title, "tools": list(self.names),
                "sections": [row.name for row in self.table]}

    def __repr__(self) -> str:
        return f"<domain {self.name}>"


def path_length(points: Sequence[tuple[float, float]], order: Sequence[int]) -> float:
    """The length of the straight-line path through ``points`` in ``order`` (for the checkers)."""
    return sum(math.dist(points[a], points[b]) for a, b in zip(order, order[1:]))


def close(a: float | None, b: float | None, tolerance: float = 1e-9) -> bool:
    """Two objective values equal up to ``tolerance`` (relative, and absolute near zero)."""
    if a is None or b is None:
        return False
    return math.isclose(a, b, rel_tol=tolerance, abs_tol=tolerance)


def answer_from_finished(finished: dict, read_solution: Callable[[dict], dict]) -> Answer:
    """The common part of :meth:`Domain.answer`: status, objective, reasons and stats from the
    ``solve`` finisher's JSON; ``read_solution`` turns its ``solution`` into the domain's plan.
    A plan the program did not produce (a missing output) makes an ``error`` answer."""
    status = finished.get("status")
    stats = {k: finished[k] for k in ("nodes", "cuts", "seconds", "proven", "reason_unknown") if k in finished}
    if status in (OPTIMAL, FEASIBLE):
        try:
            solution = read_solution(finished.get("solution") or {})
        except (KeyError, TypeError, ValueError) as exc:
            return Answer(ERROR, reasons=[f"the program's result has no usable plan: {exc}"], stats=stats)
        return Answer(status, objective=finished.get("objective"), solution=solution, stats=stats)
    if status == INFEASIBLE:
        return Answer(INFEASIBLE, reasons=list(finished.get("reasons") or []), core=list(finished.get("core") or []),
                      stats=stats)
    if status == "unbounded":
        return Answer(ERROR, reasons=["the program's objective is unbounded (maximising what should be minimised?)"],
                      stats=stats)
    return Answer(UNKNOWN, reasons=[str(finished.get("reason_unknown") or "the solver could not decide")], stats=stats)


# --------------------------------------------------------------------------------------------
# validation helpers for ``load``


def need(query: Any, key: str, domain: str) -> Any:
    if not isinstance(query, dict):
        raise SpecError(f"{domain} scenario must be a JSON object, not {type(query).__name__}")
    if key not in query:
        raise SpecError(f"{domain} scenario has no {key!r}", hint="see `tripsmt domain list` and docs/domains.md")
    return query[key]


def int_list(value: Any, what: str, *, lo: int | None = None, hi: int | None = None, min_len: int = 0) -> list[int]:
    if not isinstance(value, list) or len(value) < min_len:
        raise SpecError(f"{what} must be a list of at least {min_len} integers")
    out = []
    for i, v in enumerate(value):
        if isinstance(v, bool) or not isinstance(v, int):
            raise SpecError(f"{what}[{i}] is {json.dumps(v)}, not an integer")
        if (lo is not None and v < lo) or (hi is not None and v > hi):
            raise SpecError(f"{what}[{i}] is {v}, outside {lo}..{hi}")
        out.append(v)
    return out


def points(value: Any, what: str, *, min_len: int = 1) -> list[tuple[float, float]]:
    if not isinstance(value, list) or len(value) < min_len:
        raise SpecError(f"{what} must be a list of at least {min_len} [x, y] coordinates")
    out = []
    for i, p in enumerate(value):
        if (not isinstance(p, list | tuple) or len(p) != 2
                or not all(isinstance(c, int | float) and not isinstance(c, bool) and math.isfinite(c) for c in p)):
            raise SpecError(f"{what}[{i}] is {json.dumps(p)}, not a pair of finite numbers")
        out.append((float(p[0]), float(p[1])))
    return out

"""Travel as a domain of the program engine (:mod:`tripsmt.planner.engine`).

* its sections are the nine of :mod:`tripsmt.planner.travel.sections`, written over the section
  API of :mod:`tripsmt.planner.travel.api`;
* its sandbox namespace (:func:`sandbox_namespace`, run in the code sandbox's child process) holds
  that API and four trusted finishers: ``begin`` / ``end`` a section (``end`` checks the
  section made its required calls and reports what it asked for), ``meaning`` (the trip the
  program states, spec-level: what the cross-check compares) and ``solve`` the program;
* its answer is a :class:`tripsmt.planner.solve.SolveResult`, and its independent check is the
  verifier (:mod:`tripsmt.planner.verify`), run against the *request's* spec - not the spec the
  program describes - so a program that dropped a wish cannot pass.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.llm.base import Prompt
from tripsmt.planner.solve import SAT, UNSAT, SolveResult
from tripsmt.planner.spec import TripSpec
from tripsmt.planner.travel.codegen import code_lines, section_prompt
from tripsmt.planner.travel.sections import Section, travel_sections


# ----------------------------------------------------------------- the sandbox side (trusted)
def sandbox_namespace(args: dict[str, Any]) -> tuple[dict[str, Any], dict[str, Any]]:
    """The names generated code runs with, and the finishers only the parent may call."""
    from tripsmt.planner.sandbox.policy import GeneratedCodeError
    from tripsmt.planner.solve import solve
    from tripsmt.planner.travel.api import ApiError, TripCalls, namespace

    calls = TripCalls(TravelDB(args["db"]))
    calls.db.conn.execute("PRAGMA temp_store = MEMORY")  # the child may not create files

    def begin(names: dict, section: str) -> dict:
        calls.begin_section(section)
        return {"ok": True}

    def end(names: dict, section: str) -> dict:
        try:
            calls.end_section()
        except ApiError as exc:
            return {"ok": False, "error": str(exc)}
        return {"ok": True, "effect": calls.effect(section)}

    def meaning(names: dict) -> dict:
        try:
            return calls.meaning()
        except ApiError as exc:
            return {"error": str(exc)}

    def solve_program(names: dict, timeout: float = 60.0, optimize: str | None = None, prefer: str | None = None,
                      rules: str = "timeline", alternatives: bool = False) -> dict:
        try:
            spec = calls.spec()
            result = solve(spec, calls.db, timeout=timeout, optimize=optimize, prefer=prefer, rules=rules,
                           alternatives=alternatives, candidates=calls.candidates)
        except ApiError as exc:  # the sections' calls do not make a trip: their fault, not the solver's
            raise GeneratedCodeError(str(exc)) from exc
        out = result.to_dict()
        out["program_spec"] = spec.to_dict()
        return out

    return namespace(calls), {"begin": begin, "end": end, "meaning": meaning, "solve": solve_program}


def answer_from_json(spec: TripSpec, data: dict[str, Any]) -> SolveResult:
    """The :class:`SolveResult` a ``solve`` finisher returned (as JSON), for ``spec``."""
    result = SolveResult(status=data.get("status", "unknown"), spec=spec)
    result.plan = data.get("plan")
    result.core = list(data.get("core") or [])
    result.reasons = dict(zip(result.core, data.get("reasons") or []))
    result.cost = data.get("cost")
    result.seconds = float(data.get("seconds") or 0.0)
    result.solve_seconds = float(data.get("solve_seconds") or 0.0)
    result.reason_unknown = data.get("reason_unknown")
    result.optimal = data.get("optimal")
    result.core_minimal = data.get("core_minimal")
    result.stats = dict(data.get("stats") or {})
    result.warnings = list(data.get("warnings") or [])
    result.objective = data.get("objective") or "any"
    result.objective_words = data.get("objective_words") or ""
    result.rules = data.get("rules") or result.rules
    result.travel_minutes = data.get("travel_minutes")
    result.timeline = data.get("timeline")
    result.alternatives = list(data.get("alternatives") or [])
    return result


# ------------------------------------------------------------------------------ the domain
class TravelDomain:
    """TravelPlanner and UnsatChristmas trips over a tripsmt database."""

    name = "travel"
    title = "Travel planning"
    namespace = "tripsmt.planner.travel.domain:sandbox_namespace"

    def __init__(self, db: str | Path, *, timeout: float = 60.0, optimize: str | None = None,
                 prefer: str | None = None, rules: str = "timeline", alternatives: bool = False):
        self.db_path = str(db)
        self.db = TravelDB(db)
        self.timeout = timeout
        self.optimize = optimize
        self.prefer = prefer
        self.rules = rules
        self.alternatives = alternatives

    def load(self, query: dict[str, Any]) -> TripSpec:
        spec = TripSpec.from_dict(query)
        spec.validate(self.db.conn)
        return spec

    def namespace_args(self, spec: TripSpec) -> dict[str, Any]:
        return {"db": self.db_path}

    def sections(self, spec: TripSpec) -> list[Section]:
        return travel_sections(spec, self.db)

    def prompt(self, spec: TripSpec, section: Section, done: list[tuple[Section, str]], retry: str | None) -> Prompt:
        return section_prompt(section, [(s, code_lines(code)) for s, code in done], retry)

    def code_of(self, section: Section, completion: str) -> str:
        """The code a completion wrote for ``section`` (its lines, the steps as comments above them)."""
        lines = code_lines(completion)
        out = []
        for i, line in enumerate(lines):
            if i < len(section.steps):
                out.append(section.steps[i])
            out.append(line)
        return "".join(line + "\n" for line in out)

    def finish_args(self, spec: TripSpec) -> dict[str, Any]:
        return {"timeout": self.timeout, "optimize": self.optimize, "prefer": self.prefer, "rules": self.rules,
                "alternatives": self.alternatives}

    def answer(self, spec: TripSpec, finished: dict[str, Any]) -> SolveResult:
        return answer_from_json(spec, finished)

    def check(self, spec: TripSpec, answer: SolveResult):
        """The verifier's verdict on a plan (None for an unsat or undecided answer: nothing to verify)."""
        from tripsmt.planner.verify import verify

        if answer.status != SAT:
            return None
        answer.verdict = verify(spec, answer.plan, self.db_path, rules=answer.rules, times=answer.timeline)
        return answer.verdict

    def agree(self, reference: SolveResult, answer: SolveResult) -> bool:
        """The model's program and the reference agree when both find a plan or both prove none,
        and, where the reference proved its plan the best under its objective (the fastest, the
        cheapest - no budget, or --optimize cost - ...), the model's plan is proven best under the
        same objective with the same time on the way and the same cost (not merely within a budget
        it made up)."""
        if reference.status != answer.status or reference.status not in (SAT, UNSAT):
            return False
        if reference.status == SAT and reference.optimal:
            return (bool(answer.optimal) and answer.objective == reference.objective
                    and answer.travel_minutes == reference.travel_minutes
                    and answer.cost is not None and abs(answer.cost - reference.cost) < 0.005)
        return True

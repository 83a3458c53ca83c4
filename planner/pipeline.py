"""Plain English to a verified plan: the whole pipeline behind ``tripsmt plan``.

    request text ──parse──▶ ParsedRequest ──settle──▶ TripSpec ──sections──▶ steps ──model──▶ code
        ──sandbox──▶ Z3 ──▶ plan ──verifier──▶ verdict

* **parse** (:mod:`tripsmt.planner.extract`): the grounded extractor finds every field it can in
  the text and asks the model only what it cannot settle; each field says where it came from;
* **settle**: the caller fills what is missing or uncertain (the CLI asks the person, or takes
  the defaults under ``--yes``); without a settle step a missing field is an error naming it;
* **program** (:mod:`tripsmt.planner.engine` over :class:`tripsmt.planner.travel.domain.TravelDomain`):
  the steps of each section come from templates; the model writes each section's code under
  that section's grammar; code runs in the sandbox; a section that fails is regenerated once and
  then replaced by its reference code; the verifier checks the plan against the request's spec.

An :class:`Outcome` keeps all of it: the parsed request with provenance, the program with per
section provenance (model or reference), the solver's answer, the verdict and the seconds per
stage. "verified" is true only when the independent verifier passed the plan.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tripsmt.planner.llm.base import Backend

#: (stage, detail, seconds or None while it runs)
Progress = Callable[[str, str, "float | None"], None]


@dataclass
class Outcome:
    text: str
    request: Any  # tripsmt.planner.extract.ParsedRequest
    spec: Any = None  # TripSpec once settled
    program: Any = None  # tripsmt.planner.engine.ProgramResult
    stages: dict[str, float] = field(default_factory=dict)
    backend: str = "none"
    error: str | None = None
    explanation: list = field(default_factory=list)  # unsat: tripsmt.planner.repair.reasons.Reason

    @property
    def result(self):
        return None if self.program is None else self.program.answer

    @property
    def verified(self) -> bool:
        r = self.result
        return bool(r is not None and r.status == "sat" and r.verdict is not None and r.verdict.passed)

    @property
    def status(self) -> str:
        """``verified`` | ``not verified`` | ``unsat`` | ``unknown`` | ``incomplete`` (fields missing)."""
        if self.result is None:
            return "incomplete"
        if self.result.status == "sat":
            return "verified" if self.verified else "not verified"
        return self.result.status

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "verified": self.verified,
            "status": self.status,
            "input": "natural language",
            "request": self.text,
            "backend": self.backend,
            "parsed": self.request.to_dict() if self.request is not None else None,
            "spec": self.spec.to_dict() if self.spec is not None else None,
            "stages_s": {k: round(v, 3) for k, v in self.stages.items()},
        }
        if self.program is not None:
            program = self.program.to_dict()
            out["sections"] = program.get("sections")
            out.update({k: program[k] for k in ("forced", "chosen", "chosen_right", "not_asked")})
            out["model_failure"] = self.program.model_failure
            out["time_budget"] = program.get("time_budget")  # the model's wall-clock budget, what it left to the reference
            out["walls"] = program.get("walls")  # the sandbox walls that stood around the code child
            r = self.result
            out.update(plan=r.plan, cost=r.cost, core=r.core, reasons=[r.reasons.get(c, c) for c in r.core],
                       warnings=r.warnings, objective=r.objective, optimal=r.optimal, rules=r.rules,
                       travel_minutes=r.travel_minutes, timeline=r.timeline, alternatives=r.alternatives)
            if r.travelplanner_plan is not None:
                out["travelplanner_plan"] = {k: v for k, v in r.travelplanner_plan.items() if k != "result"}
            if self.explanation:
                out["why"] = [x.to_dict() for x in self.explanation]
            if r.verdict is not None:
                out["verification"] = r.verdict.to_dict()
        if self.error:
            out["error"] = self.error
        return out

    def __rich__(self):
        from tripsmt.planner.render import render_outcome

        return render_outcome(self)


def read_request(query: str) -> str:
    """A request given on the command line, or ``-`` for standard input (bounded like every
    read), checked for length (:func:`tripsmt.planner.limits.request_text`)."""
    from tripsmt.planner import limits
    from tripsmt.planner.errors import SpecError
    from tripsmt.planner.files import STDIN, read_text

    text = read_text(STDIN, "request", SpecError) if query == STDIN else query
    return limits.request_text(text)


def plan_request(
    text: str,
    db: str | Path,
    *,
    backend: Backend | None,
    parse_mode: str = "fused",
    settle: Callable[[Any], Any] | None = None,
    progress: Progress | None = None,
    timeout: float = 60.0,
    optimize: str | None = None,
    prefer: str | None = None,
    rules: str = "timeline",
    alternatives: bool = True,
    write_code: bool = True,
) -> Outcome:
    """Run the whole pipeline on ``text`` over the database ``db``.

    ``backend`` None runs with no model at all (extractor only, reference code everywhere);
    ``write_code=False`` keeps the model out of the code (reference code for every section).
    ``prefer`` / ``rules`` / ``alternatives`` are :func:`tripsmt.planner.solve.solve`'s, for the
    model's program and the reference alike (the cross-check compares the same optimum); a
    request with no plan under the timeline rules gets the plan TravelPlanner's rules admit, if
    any, with its reason (``result.travelplanner_plan``).
    """
    from tripsmt.planner.db.queries import TravelDB
    from tripsmt.planner.engine import run_program
    from tripsmt.planner.errors import raise_if_cancelled
    from tripsmt.planner.extract import parse_request
    from tripsmt.planner.travel.domain import TravelDomain

    report = progress or (lambda stage, detail, seconds: None)
    stages: dict[str, float] = {}
    outcome = Outcome(text=text, request=None, backend=getattr(backend, "name", "none"))

    start = time.perf_counter()
    report("parse", "reading the request", None)
    request = parse_request(text, TravelDB(db), backend=backend, mode=parse_mode if backend is not None else "extractor")
    stages["parse"] = time.perf_counter() - start
    report("parse", f"{len(request.fields)} fields", stages["parse"])
    outcome.request = request
    if settle is not None:
        request = settle(request)
        outcome.request = request
    outcome.spec = request.to_spec()  # SpecError naming the missing field(s) when unsettled

    domain = TravelDomain(db, timeout=timeout, optimize=optimize, prefer=prefer, rules=rules, alternatives=alternatives)
    outcome.spec.validate(domain.db.conn)

    def engine_progress(stage: str, detail: str, seconds: float | None) -> None:
        if seconds is not None:
            stages[stage] = stages.get(stage, 0.0) + seconds
        report(stage, detail, seconds)

    outcome.program = run_program(domain, outcome.spec, backend if write_code else None, progress=engine_progress)
    result = outcome.program.answer
    raise_if_cancelled(result, timeout)  # Ctrl-C during the solve: an interruption, not an undecided plan
    if result.status == "unsat":
        from tripsmt.planner.repair.rules import offer_travelplanner_plan

        offer_travelplanner_plan(result, db, prefer=prefer, timeout=timeout)
    if result.status == "unsat" and result.core:
        from tripsmt.planner.repair.reasons import explain

        t0 = time.perf_counter()
        report("reasons", "why no plan exists", None)
        outcome.explanation = explain(result.spec, result.core, domain.db, encoder_reasons=result.reasons)
        stages["reasons"] = time.perf_counter() - t0
        report("reasons", f"{len(outcome.explanation)} found", stages["reasons"])
    outcome.stages = stages
    return outcome

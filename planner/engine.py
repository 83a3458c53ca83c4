"""The program engine: a domain's program, written section by section by a model (or the
reference), run in the sandbox, solved, and checked independently.

For each section of ``domain.sections(spec)``:

1. ``domain.prompt(...)`` renders the prompt; ``backend.complete(prompt, grammar=section.grammar)``
   writes the code (the grammar admits only the calls, names and literals of that section);
2. ``sandbox.check_code`` checks it statically; ``box.run`` runs it in the one sandbox session
   of the program (``SandboxSession(domain.namespace, domain.namespace_args(spec))``);
3. on a refusal or a run error the section is regenerated once with the reason in the prompt,
   then replaced by the section's reference code - the same API, so the fallback *is* the
   reference.

A failed run may have left partial state in the session (a tool call that succeeded before the
line that failed); the next run therefore happens in a fresh session into which the accepted
sections are replayed (``ProgramResult.replays`` counts them, the ``replay`` stage times them).

Then ``box.finish("solve")`` → ``domain.answer`` → ``domain.check`` (independent of the
encoder). When a section is the model's and ``cross_check`` is on, the all-reference program is
solved too: a model answer that fails the check or disagrees with the reference (``domain.agree``)
is a **model failure**, reported as such, and the reference answer is the one returned.

``backend=None`` runs every section's reference code (the "reference" input).
"""

from __future__ import annotations

import ast
import importlib
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from tripsmt.planner.domains.base import (
    ERROR,
    INFEASIBLE,
    OPTIMAL,
    UNKNOWN,
    Answer,
    Check,
    Domain,
    Section,
)
from tripsmt.planner.errors import TripsmtError

MODEL, REFERENCE = "model", "reference"
#: the stages whose seconds a result reports, in order
STAGES = ("prompt", "generate", "check", "run", "replay", "solve", "verify", "cross_check")

Progress = Callable[[str, str, "float | None"], None]


class EngineError(TripsmtError):
    """The reference program itself failed (a bug in a domain, never the model's fault)."""

    exit_code = 70


@dataclass
class SectionRun:
    name: str
    source: str  # MODEL | REFERENCE
    code: str
    steps: list[str]
    attempts: list[tuple[str, str]] = field(default_factory=list)  # the model's failed (code, error)
    seconds: float = 0.0

    def to_dict(self) -> dict[str, Any]:
        return {"name": self.name, "source": self.source, "code": self.code, "steps": self.steps,
                "attempts": [{"code": c, "error": e} for c, e in self.attempts], "seconds": round(self.seconds, 4)}


@dataclass
class ProgramResult:
    domain: str
    input: str  # "llm" when a backend wrote sections, else "reference"
    sections: list[SectionRun]
    answer: Answer
    check: Check
    reference_answer: Answer | None = None  # the all-reference program's answer (cross-check)
    model_answer: Answer | None = None  # the model's program's answer when it was replaced
    model_failure: str | None = None
    stages: dict[str, float] = field(default_factory=dict)
    replays: int = 0
    seconds: float = 0.0

    @property
    def verified(self) -> bool:
        """The returned answer passed the independent checker."""
        return self.check.passed

    @property
    def model_sections(self) -> int:
        return sum(s.source == MODEL for s in self.sections)

    @property
    def reference_sections(self) -> int:
        return sum(s.source == REFERENCE for s in self.sections)

    @property
    def all_model(self) -> bool:
        """Every section is the model's code."""
        return bool(self.sections) and self.reference_sections == 0

    def to_dict(self) -> dict[str, Any]:
        return {
            "domain": self.domain,
            "input": self.input,
            "verified": self.verified,
            "status": self.answer.status,
            "objective": self.answer.objective,
            "answer": self.answer.to_dict(),
            "check": self.check.to_dict(),
            "model_failure": self.model_failure,
            "model_answer": self.model_answer.to_dict() if self.model_answer else None,
            "reference_answer": self.reference_answer.to_dict() if self.reference_answer else None,
            "sections": [s.to_dict() for s in self.sections],
            "model_sections": self.model_sections,
            "reference_sections": self.reference_sections,
            "replays": self.replays,
            "stages": {k: round(v, 4) for k, v in self.stages.items()},
            "seconds": round(self.seconds, 4),
        }

    def __rich__(self):
        from rich.console import Group
        from rich.table import Table
        from rich.text import Text

        a, c = self.answer, self.check
        parts: list = []
        if c.passed and a.status == INFEASIBLE:
            head = Text.from_markup("[bold green]proven infeasible[/] (confirmed by the independent checker)")
        elif c.passed:
            head = Text.from_markup(f"[bold green]VERIFIED optimal[/]: objective {a.objective:.10g}")
        else:
            head = Text.from_markup(f"[bold red]not verified[/]: {a.status}")
        parts.append(head)
        if a.status == INFEASIBLE:
            for reason in a.reasons:
                parts.append(Text(f"  why: {reason}"))
        elif a.solution:
            for key, value in a.solution.items():
                parts.append(Text(f"  {key}: {_short(value)}"))
        parts.append(Text(f"checker: {c.reason} [{c.method}]", style="dim"))
        if self.model_failure:
            parts.append(Text(f"model failure: {self.model_failure} (the reference answer is shown)", style="yellow"))
        table = Table("section", "written by", "failed attempts", "seconds", title=f"{self.domain} program")
        for s in self.sections:
            table.add_row(s.name, s.source, str(len(s.attempts)), f"{s.seconds:.3f}")
        parts.append(table)
        stages = ", ".join(f"{k} {v:.2f}s" for k, v in self.stages.items() if v)
        parts.append(Text(f"{stages}; total {self.seconds:.2f}s", style="dim"))
        return Group(*parts)


def _short(value: Any, limit: int = 160) -> str:
    text = str(value)
    return text if len(text) <= limit else text[: limit - 1] + "…"


class _Clock:
    def __init__(self, progress: Progress | None):
        self.progress = progress
        self.stages = {name: 0.0 for name in STAGES}

    def run(self, stage: str, detail: str, fn: Callable[..., Any], *args: Any, **kwargs: Any) -> Any:
        """``fn(*args, **kwargs)``, timed under ``stage`` and reported to the progress callback."""
        if self.progress:
            self.progress(stage, detail, None)
        start = time.perf_counter()
        try:
            return fn(*args, **kwargs)
        finally:
            seconds = time.perf_counter() - start
            self.stages[stage] += seconds
            if self.progress:
                self.progress(stage, detail, seconds)


class _Program:
    """The sandbox session of one program; restarted (accepted sections replayed) after a
    failed run so that nothing a failed attempt did stays behind."""

    def __init__(self, sandbox, domain: Domain, args: dict, limits, clock: _Clock, stage: str = "run"):
        self.sandbox, self.domain, self.args, self.limits, self.clock = sandbox, domain, args, limits, clock
        self.stage = stage
        self.box = None
        self.accepted: list[tuple[str, str]] = []
        self.dirty = False
        self.replays = 0

    def _ensure(self) -> None:
        if self.box is not None and not self.dirty:
            return
        restart = self.box is not None
        self.close()
        self.box = self.sandbox.SandboxSession(self.domain.namespace, self.args, limits=self.limits)
        self.box.__enter__()
        self.dirty = False
        if restart:
            self.replays += 1
            self.clock.run("replay", f"{len(self.accepted)} accepted sections", self._replay)

    def _replay(self) -> None:
        for label, code in self.accepted:
            r = self.box.run(code, label=label)
            if not r.ok:
                raise EngineError(f"replaying section {label} failed: {r.error}")

    def run(self, code: str, label: str):
        self._ensure()
        try:
            r = self.box.run(code, label=label)
        except self.sandbox.SandboxError as exc:  # the child died or timed out: start afresh next time
            self.dirty = True
            return _Failed(f"{type(exc).__name__}: {exc}")
        if r.ok:
            self.accepted.append((label, code))
        else:
            self.dirty = True
        return r

    def finish(self, timeout: float) -> dict:
        self._ensure()
        try:
            return self.box.finish("solve", timeout=timeout)
        except self.sandbox.SandboxError as exc:
            self.dirty = True
            return {"status": UNKNOWN, "reason_unknown": f"the solver's process failed: {exc}"}

    def close(self) -> None:
        if self.box is not None:
            try:
                self.box.__exit__(None, None, None)
            finally:
                self.box = None


@dataclass
class _Failed:
    error: str
    ok: bool = False
    stdout: str = ""
    seconds: float = 0.0


def defined_names(code: str) -> set[str]:
    """The names a section's code assigns (later sections may use them)."""
    try:
        tree = ast.parse(code)
    except SyntaxError:
        return set()
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Name) and isinstance(node.ctx, ast.Store):
            out.add(node.id)
    return out


def run_program(
    domain: Domain,
    spec: Any,
    backend=None,
    *,
    limits=None,
    progress: Progress | None = None,
    regenerate: int = 1,
    cross_check: bool = True,
    timeout: float = 60.0,
    max_tokens: int = 256,
    sandbox=None,
) -> ProgramResult:
    """Run ``domain``'s program for ``spec`` (see the module docstring).

    ``sandbox`` is the module providing ``SandboxSession``, ``SandboxLimits``, ``check_code``,
    ``CodeRejected`` and ``SandboxError`` (default :mod:`tripsmt.planner.sandbox`; tests pass a
    double). ``timeout`` bounds the solver's search in seconds.
    """
    sb = sandbox if sandbox is not None else importlib.import_module("tripsmt.planner.sandbox")
    limits = limits if limits is not None else sb.SandboxLimits()
    start = time.perf_counter()
    clock = _Clock(progress)
    args = domain.namespace_args(spec)
    sections = domain.sections(spec)
    program = _Program(sb, domain, args, limits, clock)
    runs: list[SectionRun] = []
    try:
        done: list[tuple[Section, str]] = []
        for section in sections:
            run = _write_section(domain, spec, section, done, backend, program, sb, clock, regenerate, max_tokens)
            runs.append(run)
            done.append((section, run.code))
        finished = clock.run("solve", f"{domain.name} program", program.finish, timeout)
    finally:
        program.close()
    answer = domain.answer(spec, finished)
    check = clock.run("verify", "independent checker", domain.check, spec, answer)
    result = ProgramResult(domain=domain.name, input="llm" if backend is not None else "reference",
                           sections=runs, answer=answer, check=check, replays=program.replays)
    if any(r.source == MODEL for r in runs):
        reference = None
        if cross_check:
            reference = clock.run("cross_check", "the all-reference program",
                                  _reference_answer, domain, spec, sections, sb, limits, timeout)
            result.reference_answer = reference
        failure = _model_failure(domain, answer, check, reference)
        if failure:
            result.model_failure = failure
            if reference is not None:
                result.model_answer = answer
                result.answer = reference
                result.check = clock.run("verify", "independent checker (reference)", domain.check, spec, reference)
    result.stages = clock.stages
    result.seconds = time.perf_counter() - start
    return result


def _write_section(domain, spec, section: Section, done, backend, program: _Program, sb, clock: _Clock,
                   regenerate: int, max_tokens: int) -> SectionRun:
    start = time.perf_counter()
    run = SectionRun(name=section.name, source=REFERENCE, code=section.reference_code, steps=list(section.steps))
    if backend is not None:
        names = set(domain.names).union(*(defined_names(code) for _, code in done))
        retry: str | None = None
        for attempt in range(1 + max(0, regenerate)):
            label = f"section {section.name}" + (f" (retry {attempt})" if attempt else "")
            prompt = clock.run("prompt", label, domain.prompt, spec, section, done, retry)
            completion = clock.run("generate", label, backend.complete, prompt, grammar=section.grammar,
                                   max_tokens=max_tokens)
            code = completion.text if completion.text.endswith("\n") else completion.text + "\n"
            try:
                clock.run("check", label, sb.check_code, code, names=sorted(names))
            except sb.CodeRejected as exc:
                retry = _refusal(exc)
                run.attempts.append((code, retry))
                continue
            r = clock.run("run", label, program.run, code, section.name)
            if r.ok:
                run.source, run.code = MODEL, code
                run.seconds = time.perf_counter() - start
                return run
            retry = r.error
            run.attempts.append((code, retry))
    r = clock.run("run", f"section {section.name} (reference)", program.run, section.reference_code, section.name)
    if not r.ok:
        raise EngineError(f"the reference code of {domain.name} section {section.name!r} failed: {r.error}",
                          hint="this is a bug in tripsmt's domain, not in the input")
    run.seconds = time.perf_counter() - start
    return run


def _refusal(exc) -> str:
    reason = getattr(exc, "reason", None) or str(exc)
    line = getattr(exc, "line", None)
    return f"refused: {reason}" + (f" (line {line})" if line else "")


def _reference_answer(domain, spec, sections: list[Section], sb, limits, timeout: float) -> Answer:
    quiet = _Clock(None)
    program = _Program(sb, domain, domain.namespace_args(spec), limits, quiet)
    try:
        for section in sections:
            r = program.run(section.reference_code, section.name)
            if not r.ok:
                raise EngineError(f"the reference code of {domain.name} section {section.name!r} failed: {r.error}",
                                  hint="this is a bug in tripsmt's domain, not in the input")
        finished = program.finish(timeout)
    finally:
        program.close()
    return domain.answer(spec, finished)


def _model_failure(domain, answer: Answer, check: Check, reference: Answer | None) -> str | None:
    """Why the model's program cannot be trusted, or None."""
    if reference is not None and not domain.agree(reference, answer):
        return _disagreement(answer, reference)
    if not check.passed:
        return f"the model's answer fails the independent check: {check.reason}"
    return None


def _disagreement(model: Answer, ref: Answer) -> str:
    if model.status == INFEASIBLE and ref.status in (OPTIMAL, "feasible"):
        return "the model's program is infeasible where the reference finds a plan"
    if model.status in (OPTIMAL, "feasible") and ref.status == INFEASIBLE:
        return "the model's program finds a plan where the reference proves none exists"
    if model.status == OPTIMAL and ref.status == OPTIMAL:
        return f"the model's program's optimum {model.objective:.10g} differs from the reference's {ref.objective:.10g}"
    if model.status in (UNKNOWN, ERROR):
        why = "; ".join(model.reasons) or model.status
        return f"the model's program gave no answer ({why})"
    return f"the model's program answers {model.status}, the reference {ref.status}"

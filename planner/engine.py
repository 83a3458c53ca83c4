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

A failed run may have left partial state in the session's tools (a call that succeeded before the
line that failed; the sandbox drops the failed run's *names*, not what trusted tools recorded) and
native memory in its process (z3's heap does not shrink), so the next run happens in a fresh
session - a new child process - into which the accepted sections are replayed
(``ProgramResult.replays``; the ``replay`` stage times the new session and the replayed runs).

The model's share of a request has one wall-clock **time budget** (``time_budget`` seconds, default
:data:`BUDGET_SECONDS`, from the start of the request): a model-written run may take no longer
than what is left of it, and once it is spent the remaining sections are the reference's without
asking the model (``ProgramResult.time_budget`` says so). The walls that stood around the sandbox's
child are ``ProgramResult.walls``.

**What the model decides.** A section whose grammar admits exactly one program is *forced*: it
runs without asking the model (``source`` ``forced``), since any sampler would write the same.
Otherwise the model *chooses*: token by token under the grammar, or - when the domain says so
(``whole_options``: the most programs a section may have for this) - by scoring every program
the grammar admits, whole, with ``backend.score`` and taking the likeliest (a retry scores the
ones that have not failed). Every section's ``end`` finisher reports its *effect* (the calls it
made, as data); a chosen section is *right* when its effect equals the reference code's
(:meth:`ProgramResult.choices` counts forced / chosen / chosen-right).

Then ``box.finish("solve")`` → ``domain.answer`` → ``domain.check`` (independent of the
encoder). When a section is the model's and ``cross_check`` is on, the all-reference program is
run too and the two are compared by **meaning** (the ``meaning`` finisher: the problem the
program states - for travel the spec-level facts, for the other domains the objective and the
constraints): a model program that means another problem, or whose answer fails the check, is a
**model failure**, reported as such with what differs, and the reference program is solved and
its answer returned. A domain without a ``meaning`` finisher is compared by its answers instead
(``domain.agree``).

``backend=None`` runs every section's reference code (the "reference" input).

Optional domain hooks (the engine uses them when present): ``code_of(section, completion)`` (the
code a completion wrote), ``finish_args(spec)`` (the ``solve`` finisher's arguments; default
``{"timeout": timeout}``), ``solve_reference(spec)`` (the all-reference answer computed without
the sandbox), ``whole_options`` (see above; default 0: token by token); finishers ``begin`` /
``end`` (called around every section run with ``{"section": name}``; ``end`` answering
``{"ok": False, "error": …}`` fails the attempt, ``{"ok": True, "effect": …}`` says what the
section did) and ``meaning`` (the problem the program states, as JSON).
"""

from __future__ import annotations

import importlib
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from tripsmt.planner.domains.base import ERROR, UNKNOWN, Answer, Section
from tripsmt.planner.errors import TripsmtError
from tripsmt.planner.llm.errors import ScoreUnsupported
from tripsmt.planner.llm.grammar import language_size, sentences

#: who wrote the code a section ran: the model; the reference (the fallback, or nobody asked the
#: model); the grammar (it admits one program: the model was not asked, it had nothing to decide)
MODEL, REFERENCE, FORCED = "model", "reference", "forced"
#: the stages whose seconds a result reports, in order
STAGES = ("start", "prompt", "generate", "check", "run", "replay", "solve", "verify", "cross_check")
#: answer statuses that are a plan, and that prove there is none (the combinatorial domains' and travel's)
PLAN, NO_PLAN = ("optimal", "feasible", "sat"), ("infeasible", "unsat")
#: seconds the sandbox may take beyond the solver's own time limit before it is killed
FINISH_GRACE = 30.0
#: the default wall-clock budget of the model's share of one request (writing and running its code)
BUDGET_SECONDS = 120.0

Progress = Callable[[str, str, "float | None"], None]


class EngineError(TripsmtError):
    """The reference program itself failed (a bug in a domain, never the model's fault)."""

    exit_code = 70


@dataclass
class SectionRun:
    name: str
    source: str  # MODEL | REFERENCE | FORCED
    code: str
    steps: list[str]
    attempts: list[tuple[str, str]] = field(default_factory=list)  # the model's failed (code, error)
    seconds: float = 0.0
    kept: bool = False  # the code of an earlier run, kept because the section's steps did not change
    past_time_budget: bool = False  # the reference's because the request's budget for the model was spent
    programs: float = math.inf  # how many programs the section's grammar admits (1: forced)
    asked: bool = False  # the model chose this section's code (it had a choice and was asked)
    how: str | None = None  # how it chose: "walk" (token by token) or "score" (whole programs)
    effect: Any = None  # what the code that ran did (the ``end`` finisher's effect), None: not reported
    right: bool | None = None  # asked: its effect equals the reference code's (None: not compared)

    @property
    def decision(self) -> str:
        """``forced`` (the grammar admits one program), ``chosen`` (the model chose), or
        ``not asked`` (the reference's, without asking the model)."""
        if self.source == FORCED:
            return "forced"
        return "chosen" if self.asked else "not asked"

    def to_dict(self) -> dict[str, Any]:
        return {"name": self.name, "source": self.source, "code": self.code, "steps": self.steps,
                "attempts": [{"code": c, "error": e} for c, e in self.attempts], "seconds": round(self.seconds, 4),
                "kept": self.kept, "past_time_budget": self.past_time_budget, "decision": self.decision,
                "programs": None if math.isinf(self.programs) else int(self.programs), "how": self.how,
                "right": self.right, "effect": self.effect}


#: the counts of the model's share: forced sections, chosen ones, and chosen ones it got right
CHOICE_KEYS = ("forced", "chosen", "chosen_right", "not_asked")


def count_choices(sections: list[SectionRun]) -> dict[str, int]:
    """``forced`` / ``chosen`` / ``chosen_right`` / ``not_asked`` over ``sections``."""
    out = dict.fromkeys(CHOICE_KEYS, 0)
    for s in sections:
        decision = s.decision
        out[decision.replace(" ", "_")] += 1
        if decision == "chosen" and s.right:
            out["chosen_right"] += 1
    return out


class TimeBudget:
    """The wall-clock budget of the model's share of one request (None: unlimited)."""

    def __init__(self, seconds: float | None):
        if seconds is not None and not seconds > 0:
            raise ValueError(f"the budget must be a positive number of seconds, not {seconds!r}")
        self.seconds = seconds
        self.started = time.perf_counter()
        #: seconds into the request when it ran out (None: it did not)
        self.spent_after: float | None = None

    def left(self) -> float:
        if self.seconds is None:
            return math.inf
        left = self.seconds - (time.perf_counter() - self.started)
        if left <= 0 and self.spent_after is None:
            self.spent_after = time.perf_counter() - self.started
        return left

    def to_dict(self, sections: list[SectionRun]) -> dict[str, Any]:
        return {"seconds": self.seconds, "exhausted": self.spent_after is not None,
                "exhausted_after": None if self.spent_after is None else round(self.spent_after, 3),
                "sections_past_it": [s.name for s in sections if s.past_time_budget]}


@dataclass
class ProgramResult:
    domain: str
    input: str  # "llm" when a backend wrote sections, else "reference"
    sections: list[SectionRun]
    answer: Any  # the domain's answer (an Answer; travel: a SolveResult)
    check: Any  # the independent checker's verdict (.passed, .reason) or None: nothing to check
    reference_answer: Any = None  # the all-reference program's answer (cross-check)
    model_answer: Any = None  # the model's program's answer when it was replaced
    model_failure: str | None = None
    stages: dict[str, float] = field(default_factory=dict)
    replays: int = 0
    seconds: float = 0.0
    #: the model's wall-clock budget: seconds, whether it ran out, the sections it left to the reference
    time_budget: dict[str, Any] = field(default_factory=dict)
    #: the walls around the sandbox's child: name -> {"stands", "how", "reason"} (docs/sandbox.md)
    walls: dict[str, Any] = field(default_factory=dict)
    #: the problem the model's program and the reference program state (``meaning`` finisher)
    model_meaning: Any = None
    reference_meaning: Any = None

    @property
    def verified(self) -> bool:
        """The returned answer passed the independent checker."""
        return self.check is not None and bool(self.check.passed)

    @property
    def model_sections(self) -> int:
        return sum(s.source == MODEL for s in self.sections)

    @property
    def reference_sections(self) -> int:
        return sum(s.source == REFERENCE for s in self.sections)

    @property
    def all_model(self) -> bool:
        """Every section is the model's code or forced by its grammar, and the model chose at
        least one (an all-forced program is no decision of the model's)."""
        return self.model_sections > 0 and self.reference_sections == 0

    @property
    def forced_sections(self) -> int:
        return sum(s.source == FORCED for s in self.sections)

    def choices(self) -> dict[str, int]:
        """What the model decided: ``forced`` sections (its grammar admitted one program),
        ``chosen`` ones (the model chose its code), ``chosen_right`` (of those, the code's effect
        equals the reference's) and ``not_asked`` (the reference's without asking the model)."""
        return count_choices(self.sections)

    @property
    def own_program_right(self) -> bool:
        """The model wrote the program (every section its choice or forced, at least one chosen),
        every chosen section is right, and the independent check confirmed the answer."""
        return (self.all_model and self.model_failure is None and self.verified
                and all(s.right for s in self.sections if s.source == MODEL))

    def to_dict(self) -> dict[str, Any]:
        return {
            "domain": self.domain,
            "input": self.input,
            "verified": self.verified,
            "status": self.answer.status,
            "objective": getattr(self.answer, "objective", None),
            "answer": _as_dict(self.answer),
            "check": _as_dict(self.check),
            "model_failure": self.model_failure,
            "model_answer": _as_dict(self.model_answer),
            "reference_answer": _as_dict(self.reference_answer),
            "sections": [s.to_dict() for s in self.sections],
            "model_sections": self.model_sections,
            "reference_sections": self.reference_sections,
            "forced_sections": self.forced_sections,
            **self.choices(),
            "own_program_right": self.own_program_right,
            "model_meaning": self.model_meaning,
            "reference_meaning": self.reference_meaning,
            "replays": self.replays,
            "time_budget": self.time_budget,
            "walls": self.walls,
            "stages": {k: round(v, 4) for k, v in self.stages.items()},
            "seconds": round(self.seconds, 4),
        }

    def __rich__(self):
        from rich.console import Group
        from rich.table import Table
        from rich.text import Text

        parts: list = [self._answer_view()]
        if self.model_failure:
            parts.append(Text(f"model failure: {self.model_failure} (the reference answer is shown)", style="yellow"))
        table = Table("section", "written by", "decision", "right", "failed attempts", "seconds",
                      title=f"{self.domain} program")
        for s in self.sections:
            right = "-" if s.right is None else ("yes" if s.right else "no")
            table.add_row(s.name, s.source, s.decision, right, str(len(s.attempts)), f"{s.seconds:.3f}")
        parts.append(table)
        c = self.choices()
        if self.input == "llm":
            parts.append(Text(f"the model's share: {c['forced']} forced, {c['chosen']} chosen, "
                              f"{c['chosen_right']} of them right", style="dim"))
        stages = ", ".join(f"{k} {v:.2f}s" for k, v in self.stages.items() if v)
        parts.append(Text(f"{stages}; total {self.seconds:.2f}s", style="dim"))
        return Group(*parts)

    def _answer_view(self):
        from rich.console import Group
        from rich.text import Text

        a, c = self.answer, self.check
        if not isinstance(a, Answer):
            return a  # the domain's own answer renders itself
        if c is not None and c.passed and a.status in NO_PLAN:
            head = Text.from_markup("[bold green]proven infeasible[/] (confirmed by the independent checker)")
        elif c is not None and c.passed:
            head = Text.from_markup(f"[bold green]VERIFIED optimal[/]: objective {a.objective:.10g}")
        else:
            head = Text.from_markup(f"[bold red]not verified[/]: {a.status}")
        lines: list = [head]
        if a.status in NO_PLAN or a.status in (UNKNOWN, ERROR):
            lines += [Text(f"  why: {reason}") for reason in a.reasons]
        for key, value in (a.solution or {}).items():
            lines.append(Text(f"  {key}: {_short(value)}"))
        if c is not None:
            lines.append(Text(f"checker: {c.reason} [{c.method}]", style="dim"))
        return Group(*lines)


def _as_dict(value: Any) -> Any:
    if value is None:
        return None
    to_dict = getattr(value, "to_dict", None)
    return to_dict() if callable(to_dict) else str(value)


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


@dataclass
class _Failed:
    """A run that did not succeed, in the shape of the sandbox's RunResult."""

    error: str
    ok: bool = False
    stdout: str = ""
    seconds: float = 0.0


class _ProgramSession:
    """The sandbox session of one program; replaced by a new one (accepted sections replayed)
    after a failed run."""

    def __init__(self, sandbox, domain, args: dict, limits, clock: _Clock):
        self.sandbox, self.domain, self.args, self.limits, self.clock = sandbox, domain, args, limits, clock
        self.box = None
        self.accepted: list[tuple[str, str]] = []
        self.dirty = False
        self.replays = 0
        self.walls: dict[str, Any] = {}
        #: per section label, what its last accepted run did (the ``end`` finisher's effect)
        self.effects: dict[str, Any] = {}

    def open(self) -> None:
        """Start the session (the ``start`` stage: spawn, imports, the factory)."""
        self._ensure()

    def _ensure(self) -> None:
        if self.box is not None and not self.dirty:
            return
        if self.box is None:
            self._start()
            return
        self.replays += 1
        self.clock.run("replay", f"a fresh session, {len(self.accepted)} accepted sections replayed", self._restart)

    def _start(self) -> None:
        self.close()
        box = self.sandbox.SandboxSession(self.domain.namespace, self.args, limits=self.limits)
        box.__enter__()
        self.box = box
        self.dirty = False
        self.walls = self.walls or dict(getattr(box, "walls", {}))

    def _restart(self) -> None:
        self._start()
        for label, code in self.accepted:
            r = self._run_once(code, label)
            if not r.ok:
                raise EngineError(f"replaying section {label} failed: {r.error}")

    def names(self) -> list[str]:
        """The names a section may use: what the session holds (the injected API and what
        accepted sections defined)."""
        self._ensure()
        return sorted(self.box.names)

    def api(self) -> tuple[str, ...]:
        """The names the factory injected, which no section may bind."""
        self._ensure()
        return tuple(getattr(self.box, "api", ()))

    def _hook(self, name: str, section: str) -> dict | None:
        if name not in getattr(self.box, "finishers", ()):
            return None
        return self.box.finish(name, {"section": section})

    def _run_once(self, code: str, label: str, timeout: float | None = None):
        self._hook("begin", label)
        r = self.box.run(code, label=label, timeout=timeout)
        if r.ok:
            ended = self._hook("end", label)
            if ended is not None and not ended.get("ok", False):
                return _Failed(str(ended.get("error") or "the section is incomplete"))
            self.effects[label] = None if ended is None else ended.get("effect")
        return r

    def meaning(self) -> Any:
        """The problem the program's sections state (the ``meaning`` finisher), or None when the
        domain has no such finisher."""
        self._ensure()
        if "meaning" not in getattr(self.box, "finishers", ()):
            return None
        try:
            return self.box.finish("meaning", {})
        except self.sandbox.SandboxError as exc:
            self.dirty = True
            return {"error": f"the program's meaning could not be read: {exc}"}

    def run(self, code: str, label: str, timeout: float | None = None):
        self._ensure()
        try:
            r = self._run_once(code, label, timeout)
        except self.sandbox.CodeRejected as exc:  # refused before anything ran
            return _Failed(_refusal(exc))
        except self.sandbox.SandboxError as exc:  # the child died or timed out: start afresh next time
            self.dirty = True
            return _Failed(f"{type(exc).__name__}: {exc}")
        if r.ok:
            self.accepted.append((label, code))
        else:
            self.dirty = True
        return r

    def finish(self, args: dict, timeout: float, reference_only: bool = False) -> dict:
        self._ensure()
        try:
            return self.box.finish("solve", args, timeout=timeout + FINISH_GRACE)
        except self.sandbox.SandboxError as exc:
            if reference_only and isinstance(exc, getattr(self.sandbox, "FinishError", ())):
                # the finisher found the sections' work unusable, and every section is the reference's
                raise EngineError(f"the reference program of {self.domain.name} could not be finished: {exc}",
                                  hint="this is a bug in tripsmt's domain, not in the input") from exc
            self.dirty = True
            return {"status": UNKNOWN, "reason_unknown": f"the solver's process failed: {exc}"}

    def close(self) -> None:
        if self.box is not None:
            try:
                self.box.__exit__(None, None, None)
            finally:
                self.box = None


def run_program(
    domain,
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
    previous: ProgramResult | None = None,
    time_budget: float | None = BUDGET_SECONDS,
) -> ProgramResult:
    """Run ``domain``'s program for ``spec`` (see the module docstring).

    ``previous`` (the result of an earlier run of the same program on a changed spec: a repair
    round) lets a section whose steps did not change keep the code it had: only the sections the
    change touches are written again - the paper's code-modify step.

    ``sandbox`` is the module providing ``SandboxSession``, ``SandboxLimits``, ``check_code``,
    ``CodeRejected`` and ``SandboxError`` (default :mod:`tripsmt.planner.sandbox`; tests may pass
    a double). ``timeout`` bounds the solver's search in seconds; ``time_budget`` the model's share
    of the request in seconds (None: no limit).
    """
    sb = sandbox if sandbox is not None else importlib.import_module("tripsmt.planner.sandbox")
    limits = limits if limits is not None else sb.SandboxLimits()
    allowance = TimeBudget(time_budget)
    start = time.perf_counter()
    clock = _Clock(progress)
    sections = domain.sections(spec)
    finish_args = domain.finish_args(spec) if hasattr(domain, "finish_args") else {"timeout": timeout}
    program = _ProgramSession(sb, domain, domain.namespace_args(spec), limits, clock)
    runs: list[SectionRun] = []
    model_meaning = None
    try:
        clock.run("start", "sandbox session", program.open)
        done: list[tuple[Section, str]] = []
        kept = {r.name: r for r in previous.sections} if previous is not None else {}
        for section in sections:
            old = kept.get(section.name)
            run = None
            if old is not None and old.steps == list(section.steps):
                run = _keep_section(old, program, clock)
            if run is None:
                run = _write_section(domain, spec, section, done, backend, program, sb, clock, regenerate, max_tokens,
                                     allowance)
            runs.append(run)
            done.append((section, run.code))
        chose = any(r.source == MODEL for r in runs)
        if chose and cross_check:
            model_meaning = program.meaning()
        finished = clock.run("solve", f"{domain.name} program", program.finish, finish_args, timeout,
                             all(r.source != MODEL for r in runs))
    finally:
        program.close()
    answer = domain.answer(spec, finished)
    check = clock.run("verify", "independent checker", domain.check, spec, answer)
    result = ProgramResult(domain=domain.name, input="llm" if backend is not None else "reference",
                           sections=runs, answer=answer, check=check, replays=program.replays,
                           time_budget=allowance.to_dict(runs), walls=program.walls, model_meaning=model_meaning)
    if chose:
        failure = None
        reference = None
        if cross_check:
            reference = _Reference(domain, spec, sections, sb, limits, finish_args, timeout)
            try:
                clock.run("cross_check", "the all-reference program", reference.run)
                _judge_sections(runs, reference.effects)
                result.reference_meaning = reference.meaning
                if model_meaning is not None and reference.meaning is not None:
                    failure = _meaning_differs(model_meaning, reference.meaning)
                    if failure is None and check is not None and not check.passed:
                        failure = f"the model's answer fails the independent check: {check.reason}"
                else:  # no meaning to compare: compare the answers
                    clock.run("cross_check", "the all-reference program's answer", reference.solve)
                    failure = _model_failure(domain, answer, check, reference.answer)
                if failure is not None and reference.answer is None:
                    clock.run("cross_check", "the all-reference program's answer", reference.solve)
            finally:
                reference.close()
            result.reference_answer = reference.answer
        else:
            failure = _model_failure(domain, answer, check, None)
        if failure:
            result.model_failure = failure
            if reference is not None:
                result.model_answer = answer
                result.answer = reference.answer
                result.check = clock.run("verify", "independent checker (reference)", domain.check, spec,
                                         reference.answer)
    result.stages = clock.stages
    result.seconds = time.perf_counter() - start
    return result


def _keep_section(old: SectionRun, program: _ProgramSession, clock: _Clock) -> SectionRun | None:
    """Run a section's earlier code again (its steps did not change); None when it fails now."""
    start = time.perf_counter()
    r = clock.run("run", f"section {old.name} (kept{', reference' if old.source == REFERENCE else ''})",
                  program.run, old.code, old.name)
    if not r.ok:
        return None
    return SectionRun(name=old.name, source=old.source, code=old.code, steps=list(old.steps), attempts=[],
                      seconds=time.perf_counter() - start, kept=True, programs=old.programs, asked=old.asked,
                      how=old.how, effect=program.effects.get(old.name))


def _write_section(domain, spec, section: Section, done, backend, program: _ProgramSession, sb, clock: _Clock,
                   regenerate: int, max_tokens: int, budget: TimeBudget) -> SectionRun:
    start = time.perf_counter()
    run = SectionRun(name=section.name, source=REFERENCE, code=section.reference_code, steps=list(section.steps))
    code_of = getattr(domain, "code_of", None)
    if backend is not None:
        run.programs = language_size(section.grammar)
        whole = int(getattr(domain, "whole_options", 0) or 0)
        options = sentences(section.grammar, max(whole, 1))
        if run.programs == 1 and options:  # the grammar admits one program: nothing to decide
            code = code_of(section, options[0]) if code_of else options[0]
            r = clock.run("run", f"section {section.name} (forced)", program.run, code, section.name)
            if not r.ok:
                raise EngineError(f"the one program the grammar of {domain.name} section {section.name!r} admits "
                                  f"failed: {r.error}", hint="this is a bug in tripsmt's domain, not in the input")
            run.source, run.code, run.effect = FORCED, code, program.effects.get(section.name)
            run.seconds = time.perf_counter() - start
            return run
        failed: set[str] = set()
        retry: str | None = None
        for attempt in range(1 + max(0, regenerate)):
            if budget.left() <= 0:
                run.past_time_budget = True
                break
            run.asked = True
            label = f"section {section.name}" + (f" (retry {attempt})" if attempt else "")
            prompt = clock.run("prompt", label, domain.prompt, spec, section, done, retry)
            text = None
            left = [o for o in options or () if o not in failed]
            if len(left) > 1 and whole > 1:
                try:
                    scores = clock.run("generate", label, backend.score, prompt, left)
                    text, run.how = scores.best, "score"
                except ScoreUnsupported:
                    text = None
            elif len(left) == 1:
                text, run.how = left[0], "score"  # the only one that has not failed
            if text is None:
                completion = clock.run("generate", label, backend.complete, prompt, grammar=section.grammar,
                                       max_tokens=max_tokens)
                text, run.how = completion.text, "walk"
            failed.add(text)
            code = code_of(section, text) if code_of else text
            code = code if code.endswith("\n") else code + "\n"
            try:
                clock.run("check", label, sb.check_code, code, names=program.names(), protected=program.api())
            except sb.CodeRejected as exc:
                retry = _refusal(exc)
                run.attempts.append((code, retry))
                continue
            left = budget.left()
            if left <= 0:
                run.past_time_budget = True
                break
            r = clock.run("run", label, program.run, code, section.name, min(program.limits.wall_seconds, left))
            if r.ok:
                run.source, run.code, run.effect = MODEL, code, program.effects.get(section.name)
                run.seconds = time.perf_counter() - start
                return run
            retry = r.error
            run.attempts.append((code, retry))
    r = clock.run("run", f"section {section.name} (reference)", program.run, section.reference_code, section.name)
    if not r.ok:
        raise EngineError(f"the reference code of {domain.name} section {section.name!r} failed: {r.error}",
                          hint="this is a bug in tripsmt's domain, not in the input")
    run.effect = program.effects.get(section.name)
    if run.asked:
        run.right = False  # the model chose, and none of its code ran
    run.seconds = time.perf_counter() - start
    return run


def _refusal(exc) -> str:
    reason = getattr(exc, "reason", None) or str(exc)
    line = getattr(exc, "line", None)
    return f"refused: {reason}" + (f" (line {line})" if line else "")


class _Reference:
    """The all-reference program of the cross-check: its sections' effects and meaning first
    (cheap), its answer only when it is needed (:meth:`solve`)."""

    def __init__(self, domain, spec, sections: list[Section], sb, limits, finish_args: dict, timeout: float):
        self.domain, self.spec, self.sections = domain, spec, sections
        self.finish_args, self.timeout = finish_args, timeout
        self.effects: dict[str, Any] = {}
        self.meaning: Any = None
        self.answer: Any = None
        self.in_process = hasattr(domain, "solve_reference")
        self.program = None if self.in_process else _ProgramSession(sb, domain, domain.namespace_args(spec), limits,
                                                                    _Clock(None))

    def run(self) -> None:
        if self.program is None:
            return
        for section in self.sections:
            r = self.program.run(section.reference_code, section.name)
            if not r.ok:
                raise EngineError(f"the reference code of {self.domain.name} section {section.name!r} failed: "
                                  f"{r.error}", hint="this is a bug in tripsmt's domain, not in the input")
        self.effects = dict(self.program.effects)
        self.meaning = self.program.meaning()

    def solve(self) -> None:
        if self.in_process:
            self.answer = self.domain.solve_reference(self.spec)
            return
        finished = self.program.finish(self.finish_args, self.timeout, reference_only=True)
        self.answer = self.domain.answer(self.spec, finished)

    def close(self) -> None:
        if self.program is not None:
            self.program.close()


def _judge_sections(runs: list[SectionRun], reference_effects: dict[str, Any]) -> None:
    """Mark each section the model chose right when its effect equals the reference code's."""
    for run in runs:
        if run.source == MODEL and run.name in reference_effects and run.effect is not None:
            run.right = run.effect == reference_effects[run.name]


def _meaning_differs(model: Any, reference: Any) -> str | None:
    """None when the two programs state the same problem, else what differs, in one line."""
    if model == reference:
        return None
    if isinstance(model, dict) and "error" in model and "error" not in reference:
        return f"the model's program states no problem the planner can solve ({model['error']})"
    diffs = list(_differences(model, reference))
    shown = "; ".join(diffs[:4]) + (f"; and {len(diffs) - 4} more" if len(diffs) > 4 else "")
    return f"the model's program means another problem than the reference's: {shown or 'they differ'}"


def _differences(model: Any, reference: Any, path: str = ""):
    """``where: the model's value (the reference: its value)`` for each place the two differ."""
    if isinstance(model, dict) and isinstance(reference, dict):
        for key in list(reference) + [k for k in model if k not in reference]:
            where = f"{path}.{key}" if path else str(key)
            if key not in model:
                yield f"{where}: missing (the reference: {_short(reference[key], 60)})"
            elif key not in reference:
                yield f"{where}: {_short(model[key], 60)} (the reference: none)"
            elif model[key] != reference[key]:
                yield from _differences(model[key], reference[key], where)
        return
    yield f"{path or 'the program'}: {_short(model, 60)} (the reference: {_short(reference, 60)})"


def _model_failure(domain, answer, check, reference) -> str | None:
    """Why the model's program cannot be trusted, or None."""
    if reference is not None and not domain.agree(reference, answer):
        return _disagreement(answer, reference)
    if check is not None and not check.passed:
        return f"the model's answer fails the independent check: {check.reason}"
    return None


def _disagreement(model, ref) -> str:
    if model.status in NO_PLAN and ref.status in PLAN:
        return "the model's program is infeasible where the reference finds a plan"
    if model.status in PLAN and ref.status in NO_PLAN:
        return "the model's program finds a plan where the reference proves none exists"
    m_obj, r_obj = getattr(model, "objective", None), getattr(ref, "objective", None)
    if model.status in PLAN and ref.status in PLAN and m_obj is not None and r_obj is not None:
        return f"the model's program's optimum {m_obj:.10g} differs from the reference's {r_obj:.10g}"
    if model.status not in PLAN + NO_PLAN:
        why = "; ".join(getattr(model, "reasons", []) or []) or getattr(model, "reason_unknown", None) or model.status
        return f"the model's program gave no answer ({why})"
    return f"the model's program answers {model.status}, the reference {ref.status}"

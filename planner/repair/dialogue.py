"""The repair session: reasons, a menu of solver-checked suggestions, the user's answer, re-solve.

:class:`RepairSession` is a library object. Its input and output go through a
:class:`DialogueIO` (``show(event)`` and ``ask(prompt) -> str``), so a terminal
(:class:`tripsmt.planner.repair.terminal.ConsoleIO`), ``CliRunner`` input, a pseudo-terminal and the
mimic users (:mod:`tripsmt.planner.repair.users`) all drive the same code. Re-solving goes
through a pluggable ``resolve(spec) -> SolveResult`` (the reference encoder plus the verifier by
default; the LLM pipeline passes its own, which regenerates code). A plan counts only when the
verifier passed it; a solver that cannot decide is said to be undecided, never "no plan".

Each round: the reasons (unless the "no reason" ablation), the menu, one answer. The answer may
pick a suggestion (a number, ``yes``), turn them all down (``no``, with or without a reason in
words), state a preference ("I won't change the budget"), make the user's own change ("make it
$2,500") or quit. Ctrl-C and end of input end the session cleanly; with ``save_path`` the
session is written after every round (:mod:`tripsmt.planner.repair.session`) and can be resumed.

Ablations (the paper's Section 5.3), each honest about what it removes:
``no-reason`` - the suggestion side never sees the unsat core (no core-guided pruning, no
reasons shown or given to the model); ``no-feedback`` - one suggestion a round, answers read
only as yes / no; ``no-solver`` - suggestions come from data look-ups (or the model) without the
solver, all given in one round and checked once at the end.
"""

from __future__ import annotations

import time
from collections import Counter
from collections.abc import Callable
from contextlib import AbstractContextManager, nullcontext
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.errors import SpecError, TripsmtError
from tripsmt.planner.repair import groups as G
from tripsmt.planner.repair.reasons import Reason, explain
from tripsmt.planner.repair.relax import Relaxable, was_interrupted
from tripsmt.planner.repair.reply import (
    ACCEPT,
    CHANGE,
    CHOOSE,
    HELP,
    PREFER,
    QUIT,
    REJECT,
    UNKNOWN,
    UNREAD,
    Reply,
    read_reply,
)
from tripsmt.planner.repair.suggest import (
    RULES,
    Change,
    Suggestion,
    Suggestions,
    apply_changes,
    money,
    suggest,
)
from tripsmt.planner.rules import TIMELINE, TRAVELPLANNER
from tripsmt.planner.spec import TripSpec

ABLATIONS = ("none", "no-reason", "no-feedback", "no-solver")

#: how a session ended
SOLVED, QUITTED, MAX_ROUNDS, EOF, INTERRUPTED, UNVERIFIED, STUCK = (
    "solved", "quit", "max_rounds", "eof", "interrupted", "unverified", "stuck")

HELP_TEXT = ("Answer with a number to take that suggestion, 'yes' for the first, 'no' for none of them, "
             "a wish to keep ('I won't change the budget', 'no flying'), your own change "
             "('make it $2,500', 'try Chicago instead', 'stops are fine'), or 'q' to stop.")


# ====================================================================================== events
@dataclass
class NoPlanEvent:
    """A round opens: the spec has no plan (or the solver could not decide), and why."""

    round: int
    spec: TripSpec
    status: str
    reasons: list[Reason]
    reason_unknown: str | None = None

    def __rich__(self):
        from tripsmt.planner.repair.terminal import render_problem

        return render_problem(self)


@dataclass
class Menu:
    round: int
    options: list[Suggestion]
    note: str = ""
    complete: bool = True
    single: bool = False  # the "no feedback" ablation: one suggestion, yes or no
    model_note: str = ""
    applied_together: bool = False  # the "no solver" ablation: every suggestion is applied at once

    def __rich__(self):
        from tripsmt.planner.repair.terminal import render_menu

        return render_menu(self)


@dataclass
class Reading:
    reply: Reply

    def __rich__(self):
        from rich.text import Text

        src = " (read with the model)" if self.reply.source == "model" else ""
        return Text(f"read as: {self.reply.reading}{src}", style="dim")


@dataclass
class Notice:
    text: str
    style: str = ""

    def __rich__(self):
        from rich.text import Text

        return Text(self.text, style=self.style)


@dataclass
class Solved:
    result: Any
    original: TripSpec
    rounds: int

    def __rich__(self):
        from tripsmt.planner.repair.terminal import render_solved

        return render_solved(self)


@dataclass
class Ended:
    outcome: Outcome

    def __rich__(self):
        from tripsmt.planner.repair.terminal import render_ended

        return render_ended(self)


class DialogueIO(Protocol):
    """What a session talks through."""

    def show(self, event: Any) -> None: ...

    def ask(self, prompt: str) -> str: ...  # may raise EOFError or KeyboardInterrupt


def busy(io: Any, text: str) -> AbstractContextManager:
    """``io.busy(text)`` when the IO shows progress, else nothing."""
    fn = getattr(io, "busy", None)
    return fn(text) if fn is not None else nullcontext()


# ====================================================================================== records
@dataclass
class Round:
    """One round, as saved: what was shown, what was answered, what came of it."""

    number: int
    spec: dict[str, Any]
    status: str
    reasons: list[dict[str, Any]] = field(default_factory=list)
    options: list[dict[str, Any]] = field(default_factory=list)
    note: str = ""
    complete: bool = True
    reply: dict[str, Any] | None = None
    outcome: str = ""
    seconds: float = 0.0  # the machine's work in the round (not the user's thinking)
    search: dict[str, Any] = field(default_factory=dict)
    agent: dict[str, Any] | None = None

    def to_dict(self) -> dict[str, Any]:
        return dict(self.__dict__, seconds=round(self.seconds, 3))

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> Round:
        known = set(cls.__dataclass_fields__)
        return cls(**{k: v for k, v in d.items() if k in known})


@dataclass
class Outcome:
    status: str
    original: TripSpec
    spec: TripSpec
    result: Any
    rounds: list[Round]

    @property
    def solved(self) -> bool:
        return self.status == SOLVED and self.result is not None and bool(getattr(self.result, "verified", False))

    @property
    def changed(self) -> list[str]:
        return G.changed_groups(self.original, self.spec)

    @property
    def seconds(self) -> float:
        return sum(r.seconds for r in self.rounds)

    def to_dict(self) -> dict[str, Any]:
        return {
            "status": self.status,
            "solved": self.solved,
            "verified": self.solved,
            "rounds": len(self.rounds),
            "changed": self.changed,
            "original": self.original.to_dict(),
            "spec": self.spec.to_dict(),
            "plan": self.result.plan if self.solved else None,
            "cost": self.result.cost if self.solved else None,
            "seconds": round(self.seconds, 3),
            "history": [r.to_dict() for r in self.rounds],
        }


# ====================================================================================== session
def default_resolve(db_path: Path, timeout: float = 60.0, rules: str = TIMELINE) -> Callable[[TripSpec], Any]:
    from tripsmt.planner.solve import solve_and_verify

    return lambda spec: solve_and_verify(spec, db_path, timeout=timeout, rules=rules)


class RepairSession:
    """An interactive repair of one spec; see the module docstring."""

    def __init__(
        self,
        spec: TripSpec,
        db_path: str | Path,
        *,
        io: DialogueIO,
        resolve: Callable[[TripSpec], Any] | None = None,
        backend: Any = None,
        max_rounds: int = 10,
        ablation: str = "none",
        save_path: str | Path | None = None,
        result: Any = None,
        search_seconds: float = 60.0,
        timeout: float = 60.0,
        agent_steps: int = 6,
        original: TripSpec | None = None,
        rules: str = TIMELINE,
    ):
        if ablation not in ABLATIONS:
            raise SpecError(f"unknown ablation {ablation!r}", hint="one of: " + ", ".join(ABLATIONS))
        self.db_path = Path(db_path)
        self.db = TravelDB(self.db_path)
        self.io = io
        self.original = original if original is not None else spec
        self.spec = spec
        self.backend = backend
        self.ablation = ablation
        self.max_rounds = 1 if ablation == "no-solver" else max_rounds
        self.save_path = Path(save_path) if save_path is not None else None
        self.result = result
        self.search_seconds = search_seconds
        self.timeout = timeout
        self.agent_steps = agent_steps
        self._own_resolve = resolve is None
        self.rules = rules
        self._resolve_fn = resolve if resolve is not None else default_resolve(self.db_path, timeout, rules)
        self.locks: set[str] = set()
        self.rejected: set[str] = set()
        self.penalties: Counter[str] = Counter()
        self.history: list[Round] = []  # rounds of earlier runs (resumed sessions) and this one
        self.rounds_here = 0
        self.status = "open"
        self.kind = "unsatchristmas" if self.db.kind == "unsatchristmas" else "travelplanner"

    # ---------------------------------------------------------------------------- running
    def run(self) -> Outcome:
        try:
            self._loop()
        except KeyboardInterrupt:
            self.status = INTERRUPTED
        except EOFError:
            self.status = EOF
        self._save()
        outcome = self.outcome()
        try:
            self.io.show(Ended(outcome))
        except (KeyboardInterrupt, EOFError):  # pragma: no cover - a second Ctrl-C while printing
            pass
        return outcome

    def outcome(self) -> Outcome:
        return Outcome(self.status, self.original, self.spec, self.result, list(self.history))

    def _resolve(self, spec: TripSpec):
        result = self._resolve_fn(spec)
        # a check Ctrl-C stopped ends the session; one that ran out of time is undecided, not an interrupt
        if getattr(result, "status", None) == "unknown" and was_interrupted(
                str(getattr(result, "reason_unknown", "")), getattr(result, "solve_seconds", None), self.timeout):
            raise KeyboardInterrupt
        return result

    def _loop(self) -> None:
        if self.result is None:
            with busy(self.io, "solving"):
                self.result = self._resolve(self.spec)
        while True:
            r = self.result
            if r.status == "sat":
                if getattr(r, "verified", False):
                    self.status = SOLVED
                    self.io.show(Solved(r, self.original, len(self.history)))
                else:
                    self.status = UNVERIFIED
                    self.io.show(Notice("the solver found a plan but the independent verifier refused it: "
                                        "not offered as a plan", "bold red"))
                return
            if self.rounds_here >= self.max_rounds:
                self.status = MAX_ROUNDS
                return
            outcome = self._round()
            if outcome in (QUITTED, STUCK):
                self.status = outcome
                return

    def _round(self) -> str:
        start = time.perf_counter()
        number = len(self.history) + 1
        spec, r = self.spec, self.result
        use_core = self.ablation not in ("no-reason", "no-solver")
        rel = Relaxable(spec, self.db, timeout=min(self.timeout, 20.0), rules=self.rules) \
            if self.ablation != "no-solver" else None
        reasons: list[Reason] = []
        if use_core and r.status == "unsat":
            with busy(self.io, "explaining"):
                reasons = explain(spec, r.core, self.db, relaxable=rel, encoder_reasons=getattr(r, "reasons", {}))
        show_status = r.status if use_core else "unsat-no-reason"
        self.io.show(NoPlanEvent(number, spec, show_status, reasons, getattr(r, "reason_unknown", None)))
        found = self._suggestions(rel, use_core)
        options = found.options
        agent_info = None
        model_note = ""
        if self.backend is not None and options and self.ablation != "no-solver":
            from tripsmt.planner.repair.agent import RepairAgent

            try:
                with busy(self.io, "asking the model"):
                    res = RepairAgent(self.backend, self.db, kind=self.kind, max_steps=self.agent_steps).run(
                        spec, [x.text for x in reasons] if use_core else None, options)
            except TripsmtError as exc:  # the model failing leaves the solver's menu as it is
                self.io.show(Notice(f"the model could not rank the suggestions ({exc.message}); rules order kept",
                                    "yellow"))
                agent_info = {"error": exc.message}
            else:
                options = [options[i] for i in res.order]
                model_note = res.analysis if res.grounded else ""  # a note naming what it never saw stays out
                agent_info = res.to_dict()
        if self.ablation == "no-feedback":
            options = options[:1]
        menu = Menu(number, options, found.note, found.complete, single=self.ablation == "no-feedback",
                    model_note=model_note, applied_together=self.ablation == "no-solver")
        self.io.show(menu)
        work = time.perf_counter() - start
        record = Round(number, spec.to_dict(), r.status, [x.to_dict() for x in reasons],
                       [o.to_dict() for o in options], found.note, found.complete, search={k: v for k, v in found.to_dict().items() if k != "options"},
                       agent=agent_info)
        reply = self._ask(menu)
        start = time.perf_counter()
        record.reply = reply.to_dict()
        record.outcome = self._apply(reply, menu)
        record.seconds = work + (time.perf_counter() - start)
        self.history.append(record)
        self.rounds_here += 1
        self._save()
        return record.outcome

    def _suggestions(self, rel: Relaxable | None, use_core: bool) -> Suggestions:
        if self.ablation == "no-solver":
            from tripsmt.planner.repair.guess import guess

            with busy(self.io, "looking up the data (no solver)"):
                return guess(self.spec, self.db, backend=self.backend)
        with busy(self.io, "looking for changes that work (each is solved and verified first)"):
            found = suggest(self.spec, self.db_path, db=self.db, locked=self.locks, rejected=self.rejected,
                            penalties=dict(self.penalties), use_core=use_core, seconds=self.search_seconds,
                            timeout=min(self.timeout, 20.0), base=rel, rules=self.rules)
        offer = self._travelplanner_rules()
        if offer is not None and offer.key not in self.rejected:
            found.options.append(offer)
        return found

    def _travelplanner_rules(self) -> Suggestion | None:
        """Under the timeline rules, a plan TravelPlanner's rules admit, as one more suggestion
        with what it breaks ("only with 20 h 28 min of self-driving on day 1") - never silently."""
        if self.rules != TIMELINE or getattr(self.result, "status", None) != "unsat":
            return None
        found = getattr(self.result, "travelplanner_plan", None)
        if found is None:
            from tripsmt.planner.repair.rules import travelplanner_plan

            with busy(self.io, "trying TravelPlanner's rules"):
                found = travelplanner_plan(self.spec, self.db_path, timeout=min(self.timeout, 20.0))
        if found is None:
            return None
        change = Change(RULES, TIMELINE, TRAVELPLANNER, f"plan under TravelPlanner's rules, {found['reason']}")
        return Suggestion((change,), self.spec, result=found["result"])

    def _ask(self, menu: Menu) -> Reply:
        feedback = self.ablation != "no-feedback"
        n = len(menu.options)
        while True:
            text = self.io.ask("your answer> ")
            reply = read_reply(text, spec=self.spec, options=n, db=self.db, feedback=feedback)
            if reply.kind == UNKNOWN and reply.problem == UNREAD and self.backend is not None and feedback:
                from tripsmt.planner.repair.reply import read_with_model

                try:
                    reply = read_with_model(text, spec=self.spec, options=n, backend=self.backend,
                                            menu_text="\n".join(f"{i}. {o.text}" for i, o in enumerate(menu.options, 1)))
                except TripsmtError as exc:
                    self.io.show(Notice(f"the model could not help read that ({exc.message})", "yellow"))
            if reply.kind in (CHOOSE, ACCEPT) and not 1 <= (reply.choice or 0) <= n:
                reply.kind, reply.problem = UNKNOWN, (f"there is no suggestion {reply.choice}" if n
                                                      else "there is no suggestion to take")
            if reply.kind == HELP:
                self.io.show(Notice(HELP_TEXT))
                continue
            if reply.kind == UNKNOWN:
                why = reply.problem or "I could not read that"
                self.io.show(Notice(f"{why}. {HELP_TEXT if feedback else 'Answer yes, no or q.'}", "yellow"))
                continue
            if reply.kind in (CHANGE, PREFER) or reply.locks or reply.changes or reply.source == "model":
                self.io.show(Reading(reply))
            if reply.changes:
                try:
                    new = apply_changes(self.spec, reply.changes)
                    new.validate(self.db.conn)
                except SpecError as exc:
                    self.io.show(Notice(f"that change does not work: {exc.message}" + (f" ({exc.hint})" if exc.hint else ""),
                                        "yellow"))
                    continue
            return reply

    def _apply(self, reply: Reply, menu: Menu) -> str:
        if reply.kind == QUIT:
            return QUITTED
        self.locks |= reply.locks
        self.locks -= reply.unlocks
        if menu.applied_together:  # no solver: every suggestion at once, less those the user refuses
            if reply.kind == REJECT and not reply.locks and not reply.changes:
                return "rejected"
            keep = [o for o in menu.options if not (o.groups & self.locks)]
            if reply.kind in (CHOOSE,):
                keep = [menu.options[reply.choice - 1]]
            changes = [c for o in keep for c in o.changes] + list(reply.changes)
            self._set(apply_changes(self.spec, changes))
            return "applied"
        if reply.kind in (CHOOSE, ACCEPT):
            chosen = menu.options[reply.choice - 1]
            if (self._own_resolve or RULES in chosen.groups) and chosen.result is not None:
                self.spec, self.result = chosen.spec, chosen.result
            else:
                self._set(chosen.spec)
            return f"took {reply.choice}"
        if reply.kind == REJECT:
            for o in menu.options:
                self.rejected.add(o.key)
                if not reply.locks:
                    self.penalties.update(o.groups)
            if reply.changes:
                self._set(apply_changes(self.spec, reply.changes))
                return "own change"
            if not menu.options and not reply.locks:
                return STUCK
            return "refused"
        if reply.kind == CHANGE:
            self._set(apply_changes(self.spec, reply.changes))
            return "own change"
        return "preference"

    def _set(self, spec: TripSpec) -> None:
        self.spec = spec
        with busy(self.io, "solving the changed request"):
            self.result = self._resolve(spec)

    # ---------------------------------------------------------------------------- saving
    def _save(self) -> None:
        if self.save_path is None:
            return
        from tripsmt.planner.repair.session import save

        save(self, self.save_path)


def describe_changes(original: TripSpec, final: TripSpec) -> list[str]:
    """What changed from the request to the planned trip, in words."""
    out = []
    for g in G.changed_groups(original, final):
        a, b = G.value(original, g), G.value(final, g)
        if g == G.BUDGET:
            out.append(f"budget {money(a)} → {money(b)}")
        elif g == G.DESTINATION:
            out.append(f"destination {_show(a)} → {_show(b)}")
        else:
            out.append(f"{G.WISHES[g].title.removeprefix('the ')}: {_show(a)} → {_show(b)}")
    return out


def _show(v: Any) -> str:
    if v is None or v == []:
        return "none"
    if isinstance(v, list):
        return ", ".join(map(str, v))
    return str(v)

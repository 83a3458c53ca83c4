"""The session in a terminal: rich renderings of its events, and the I/O objects.

* :class:`ConsoleIO` - a person at a terminal (rich output, ``input()``; a spinner while the
  solver works). Ctrl-C and end of input surface as ``KeyboardInterrupt`` / ``EOFError``, which
  the session turns into a clean ending.

Any object with ``show(event)`` and ``ask(prompt)`` (and optionally ``busy(text)``) can drive a
session: the bench's mimic users are one, the tests' scripted answers another.
"""

from __future__ import annotations

import signal
import sys
import threading
from contextlib import AbstractContextManager
from typing import Any

from rich.console import Console, Group
from rich.markup import escape
from rich.table import Table
from rich.text import Text
from tripsmt.planner.repair.suggest import money
from tripsmt.planner.status import Status


def _trip(spec) -> str:
    dest = spec.dest if isinstance(spec.dest, str) else ", ".join(spec.dest)
    return (f"{spec.org} → {dest}, {spec.days} days from {spec.date[0]}, "
            f"{spec.people_number} traveller{'s' if spec.people_number != 1 else ''}, budget {money(spec.budget)}")


def render_problem(ev) -> Group:
    parts: list[Any] = [Text("")]
    if ev.status == "unknown":
        parts.append(Text.from_markup(f"[bold]Round {ev.round}[/] [bold yellow]undecided[/]: the solver gave up "
                                      f"({escape(str(ev.reason_unknown or 'unknown'))}); this is not a proof that no plan "
                                      "exists, but here are changes that are proven to work"))
    else:
        parts.append(Text.from_markup(f"[bold]Round {ev.round}[/] [bold red]no plan exists[/] for {escape(_trip(ev.spec))}"))
    if ev.status == "unsat-no-reason":
        parts.append(Text("  (reasons withheld: the 'no reason' ablation)", style="dim"))
    for r in ev.reasons:
        parts.append(Text(f"  • {r.text}"))
    return Group(*parts)


def render_menu(menu) -> Group:
    parts: list[Any] = []
    if not menu.options:
        parts.append(Text.from_markup(f"[yellow]{escape(menu.note or 'I have no suggestion that works')}[/]"))
        parts.append(Text("Say what you would change ('make it $3,000', 'try another city'), "
                          + ("'more' to keep looking, " if menu.resumable else "") + "or q to stop.", style="dim"))
        return Group(*parts)
    title = ("Suggested changes (not checked by a solver; all applied together)" if menu.applied_together
             else "Suggestion (each solved and verified)" if menu.single
             else "Changes that give a verified plan")
    table = Table(title=title, title_justify="left", show_header=False, box=None, padding=(0, 1))
    table.add_column(justify="right", style="bold cyan", no_wrap=True)
    table.add_column()
    for i, o in enumerate(menu.options, 1):
        body = Text(o.text)
        cost = o.cost_text()
        if cost:
            body.append(f"\n{cost}", style="dim")
        shape = o.plan_text()
        if shape:
            body.append(f"\n{shape}", style="dim")
        if o.note:
            body.append(f"\n{o.note}", style="italic dim")
        table.add_row(f"{i}.", body)
    parts.append(table)
    if menu.model_note:
        parts.append(Text(f"model's note: {menu.model_note}", style="italic dim"))
    if menu.resumable:
        parts.append(Text("(the search stopped to show you these quickly; say 'more' for other changes)", style="dim"))
    elif not menu.complete:
        parts.append(Text("(the search ran out of time; there may be other changes)", style="dim"))
    if menu.single:
        parts.append(Text("Answer yes or no (q to stop).", style="dim"))
    else:
        n = len(menu.options)
        pick = "1" if n == 1 else f"1-{n}"
        parts.append(Text(f"Answer {pick}, yes (= 1), no, what to keep ('I won't change the budget'), "
                          "your own change ('make it $2,500'), " + ("more, " if menu.resumable else "") + "or q.",
                          style="dim"))
    return Group(*parts)


def render_solved(ev) -> Group:
    from tripsmt.planner.repair.dialogue import describe_changes

    parts: list[Any] = [Text(""), ev.result]
    changes = describe_changes(ev.original, ev.result.spec)
    if changes:
        parts.append(Text("changed from your request: " + "; ".join(changes), style="bold"))
    return Group(*parts)


def render_ended(ev) -> Text:
    o = ev.outcome
    n = len(o.rounds)
    rounds = f"{n} round{'s' if n != 1 else ''}"
    text = {
        "solved": f"done: a verified plan after {rounds}",
        "quit": f"stopped after {rounds} without a plan",
        "max_rounds": f"no plan within {rounds} (the round limit)",
        "eof": f"input ended after {rounds}; no plan",
        "interrupted": f"interrupted after {rounds}; no plan",
        "unverified": "ended: the plan found failed independent verification",
        "stuck": f"no further suggestion after {rounds}",
    }.get(o.status, o.status)
    return Text(text, style="bold green" if o.solved else "bold")


def restore_sigint() -> None:
    """Re-install Python's own SIGINT handler. Z3 swaps in its own during a check and puts the
    old one back with ``signal()``, which makes a blocked ``read`` restart after Ctrl-C instead of
    failing, so ``input()`` would ignore Ctrl-C until Enter is pressed."""
    if threading.current_thread() is threading.main_thread():
        handler = signal.getsignal(signal.SIGINT)
        if handler is not None:
            signal.signal(signal.SIGINT, handler)


def ask_line(console: Console, markup: str) -> str:
    """One answer typed at ``console`` after the prompt ``markup``. Ctrl-D and Ctrl-C leave the
    cursor at the end of the prompt; a newline is printed first so that what follows starts on
    a line of its own, then ``EOFError`` / ``KeyboardInterrupt`` go on to the caller."""
    from tripsmt.planner import files, limits

    restore_sigint()
    try:
        if sys.stdin is not None and not sys.stdin.closed and not sys.stdin.isatty():
            console.print(markup, end="")  # input() would read an endless line (/dev/zero) to the end
            return files.read_line(limits.MAX_REQUEST_CHARS)
        return console.input(markup)
    except (EOFError, KeyboardInterrupt):
        console.print()
        raise


class ConsoleIO:
    """A person at a terminal."""

    def __init__(self, console: Console | None = None, *, input_console: Console | None = None):
        self.console = console if console is not None else Console()
        self._input = input_console if input_console is not None else self.console

    def show(self, event: Any) -> None:
        self.console.print(event)

    def ask(self, prompt: str) -> str:
        """The person's answer (at most a request's length); a closed stdin is the end of input."""
        from tripsmt.planner import limits

        if sys.stdin is None or sys.stdin.closed:
            raise EOFError  # stdin closed (`<&-`): nobody can answer
        try:
            answer = ask_line(self._input, f"[bold]{escape(prompt)}[/]")
        except RuntimeError:  # input(): lost sys.stdin
            raise EOFError from None
        return answer[: limits.MAX_REQUEST_CHARS]

    def busy(self, text: str) -> AbstractContextManager:
        return Status(self.console, f"{text}…")

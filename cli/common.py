"""What every command shares: the consoles, the common options and choices, which database a
command uses, JSON output, and turning every error into one line and its exit code.

Error handling has two layers. :func:`reported_errors` (around a command's work) prints a
:class:`TripsmtError` as ``error: …`` plus ``hint: …`` and exits with its class's code, and
shows library warnings as ``warning: …`` lines. :class:`TripsmtGroup` (the root command's
class) catches what escapes: Ctrl-C / SIGTERM exit 130, a database error SQLite raised exits 3,
anything else is an internal error: one line, exit 70, and the traceback only under ``--debug``.
"""

from __future__ import annotations

import json
import math
import os
import signal
import sqlite3
import sys
import traceback
import warnings
from contextlib import contextmanager
from enum import Enum
from pathlib import Path
from typing import Any, Callable, Iterator, Optional

import typer
from rich.console import Console
from rich.markup import escape
from typer.core import TyperGroup

from tripsmt.planner.errors import EXIT_CODES, ExitCode, TripsmtError
from tripsmt.planner.paths import DbChoice, choose_db

console = Console()
err_console = Console(stderr=True, soft_wrap=True)  # one message, one line: never wrapped

#: every Typer app of the CLI is built with these (plain help text: rich markup would eat
#: ``[day records]``, and flags would show a ``<bool>`` type)
TYPER_SETTINGS: dict[str, Any] = dict(
    no_args_is_help=True, add_completion=False, rich_markup_mode=None, pretty_exceptions_enable=False
)


class Optimize(str, Enum):
    """``--optimize``: what the solver minimises."""

    cost = "cost"


class Prefer(str, Enum):
    """``--prefer``: the objective a plan is best for (planner.objective)."""

    fastest = "fastest"
    cheapest = "cheapest"
    balanced = "balanced"


class Rules(str, Enum):
    """``--rules``: the rule set travel days follow (planner.rules)."""

    timeline = "timeline"
    travelplanner = "travelplanner"


class ParseMode(str, Enum):
    """``--parse`` / ``--mode``: how a request is read (planner.extract.MODES)."""

    fused = "fused"
    extractor = "extractor"
    llm = "llm"


class InputKind(str, Enum):
    """``--input``: what the planner reads."""

    spec = "spec"
    nl = "nl"


#: the largest count an option takes (--limit, --index): beyond it SQLite's integers overflow
MAX_ROWS = 1_000_000


def check_seconds(value: Optional[float]) -> Optional[float]:
    """``--timeout``: a finite number of seconds between 0.001 and a day (not inf, not NaN)."""
    from tripsmt.planner import limits

    if value is not None and not (math.isfinite(value) and limits.MIN_SECONDS <= value <= limits.MAX_SECONDS):
        raise typer.BadParameter(f"{value} is not a number of seconds between {limits.MIN_SECONDS} and "
                                 f"{limits.MAX_SECONDS:,.0f}")
    return value


def check_amount(value: Optional[float]) -> Optional[float]:
    """A price option (``--max-price``): a finite number of dollars, at least 0."""
    from tripsmt.planner import limits

    if value is not None and not (math.isfinite(value) and 0 <= value <= limits.MAX_PRICE):
        raise typer.BadParameter(f"{value} is not an amount between 0 and {limits.MAX_PRICE:,.0f}")
    return value


DbOption = typer.Option(None, "--db", help="tripsmt database file (default: $TRIPSMT_DB, else the bundled demo)",
                        dir_okay=False)
JsonOption = typer.Option(False, "--json", help="print one JSON object instead of tables")
OptimizeOption = typer.Option(None, "--optimize", help="'cost': the cheapest plan (the same as --prefer cheapest)")
PreferOption = typer.Option(None, "--prefer", help="the plan to return, proven best (or the best found in time): "
                            "fastest (the least time on the way, then the least cost; the default with a budget), "
                            "cheapest (the default without one) or balanced (cost plus $25 per traveller-hour)")
AnyOption = typer.Option(False, "--any", help="no objective: the first plan the solver finds (a request without a "
                         "budget still gets the cheapest)")


def RulesOption(default: str = "timeline"):  # noqa: N802 - a typer option, named like the others
    return typer.Option(default, "--rules", help="timeline: tripsmt's rules (TravelPlanner's, and days that fit in "
                        "a day: drives between 06:00 and 23:00, at most 12 h a day, meals and sights while you are "
                        "there); travelplanner: TravelPlanner's rules only, as its evaluator reads them")


def objective_of(prefer: Optional["Prefer"], any_plan: bool, optimize: Optional["Optimize"]) -> str | None:
    """The ``prefer`` argument of the planner from ``--prefer``, ``--any`` and ``--optimize``."""
    from tripsmt.planner.errors import SpecError

    if any_plan and (prefer is not None or optimize is not None):
        raise SpecError("--any asks for no objective: leave out --prefer and --optimize", hint="use one of them")
    if prefer is not None and optimize is not None and prefer != Prefer.cheapest:
        raise SpecError(f"--optimize cost asks for the cheapest plan, --prefer {prefer.value} for another",
                        hint="use one of them")
    if any_plan:
        return "any"
    if prefer is not None:
        return prefer.value
    return "cheapest" if optimize is not None else None


# ------------------------------------------------------------------------- databases
def db_path(db: Optional[Path]) -> Path:
    return choose_db(db).path


def announce_db(choice: DbChoice) -> None:
    """Say on stderr which database a long command uses: loudly when nothing chose it."""
    if choice.is_bundled_demo:
        err_console.print(
            "[bold yellow]database: no --db and no $TRIPSMT_DB, so this runs on the bundled DEMO database[/] "
            f"(made-up travel data): {escape(str(choice.path))}",
            highlight=False,
        )
    else:
        err_console.print(f"[dim]database ({choice.source}): {escape(str(choice.path))}[/]", highlight=False)


def refuse_foreign_queries(specs: list, choice: DbChoice) -> None:
    """On the bundled demo (chosen by default), refuse queries naming places it does not have:
    they are meant for another database, and every one would fail."""
    if not choice.is_bundled_demo:
        return
    from tripsmt.planner.db import schema
    from tripsmt.planner.errors import SpecError
    from tripsmt.planner.render import plural
    from tripsmt.planner.spec import missing_places

    conn = schema.connect(choice.path)
    try:
        missing = missing_places(specs, conn)
    finally:
        conn.close()
    if missing:
        shown = ", ".join(missing[:5]) + (" …" if len(missing) > 5 else "")
        raise SpecError(
            f"the queries name {plural(len(missing), 'city or state', 'cities or states')} the bundled demo database "
            f"does not have ({shown}): they are not demo queries",
            hint="import the TravelPlanner database with `tripsmt db import ../shared/travelplanner/database "
                 "--out out/tp.sqlite` and pass --db out/tp.sqlite (or set $TRIPSMT_DB)",
        )


def stdin_is_terminal() -> bool:
    """Is a person typing at stdin (then questions are asked)? One place, so tests can say yes."""
    return sys.stdin.isatty()


# ----------------------------------------------------------------------------- output
def print_json(obj: Any) -> None:
    """``obj`` as indented JSON on stdout; escaped to ASCII when stdout cannot encode UTF-8."""
    encoding = (getattr(sys.stdout, "encoding", None) or "utf-8").lower().replace("-", "").replace("_", "")
    sys.stdout.write(json.dumps(obj, indent=2, ensure_ascii=not encoding.startswith("utf"), default=str) + "\n")


def print_result(result: Any, json_out: bool) -> None:
    """A result for scripts (``--json``: its ``to_dict()``) or for people (its rich rendering)."""
    if json_out:
        print_json(result.to_dict())
    else:
        console.print(result)


@contextmanager
def counting(label: str, total: int, json_out: bool) -> Iterator[Callable[[str], None]]:
    """A progress bar on stderr over ``total`` items; yields ``done(text)``: one more item done,
    ``text`` shown beside the bar. Under ``--json`` the bar is gone once the work ends."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    # no refresh thread: a thread that allocates can run the garbage collector, whose z3 __del__
    # (Z3_solver_dec_ref) then races the main thread's Z3 call on the same context - a segfault
    # seen in a CI run of `bench repair`; the bar is redrawn from the main thread on each item
    with Progress(TextColumn(f"[bold]{escape(label)}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                  TextColumn("{task.fields[last]}"), console=err_console, transient=json_out,
                  auto_refresh=False) as progress:
        task = progress.add_task(label, total=total, last="")

        def done(text: str) -> None:
            progress.update(task, advance=1, last=escape(text))
            progress.refresh()

        yield done


def print_error(exc: TripsmtError) -> None:
    fresh_line()
    label = "[bold yellow]stopped:[/]" if exc.exit_code == ExitCode.ENDED else "[bold red]error:[/]"
    err_console.print(f"{label} {escape(exc.message)}", highlight=False)
    if exc.hint:
        err_console.print(f"[yellow]hint:[/] {escape(exc.hint)}", highlight=False)


def fresh_line() -> None:
    """In a terminal, clear the line the cursor is on (a progress line ended by ``\\r``, an echoed
    ``^C``), so a message never runs into what was there."""
    if err_console.is_terminal:
        err_console.file.write("\r\x1b[2K")
        err_console.file.flush()


@contextmanager
def reported_errors() -> Iterator[None]:
    """Turn a :class:`TripsmtError` into a one-line message plus hint and its exit code.

    Warnings the library raises (a 4-day trip, say) print as one ``warning:`` line each.
    """

    def show(message, category, filename, lineno, file=None, line=None) -> None:
        err_console.print(f"[yellow]warning:[/] {escape(str(message))}", highlight=False)

    try:
        with warnings.catch_warnings():
            warnings.simplefilter("always", UserWarning)
            warnings.showwarning = show
            yield
    except TripsmtError as exc:
        print_error(exc)
        raise typer.Exit(int(exc.exit_code)) from None


# ------------------------------------------------------------------ the root command
def exit_codes_help() -> str:
    lines = [f"  {int(code):>3}  {text}" for code, text in EXIT_CODES.items()]
    return "\b\nExit codes:\n" + "\n".join(lines)


class TripsmtGroup(TyperGroup):
    """The root command: whatever a command lets escape becomes one line and a documented code."""

    def invoke(self, ctx) -> Any:
        previous = _sigterm_as_interrupt()
        try:
            return super().invoke(ctx)
        except KeyboardInterrupt:
            fresh_line()
            err_console.print("[yellow]interrupted[/]", highlight=False)
            raise typer.Exit(int(ExitCode.INTERRUPTED)) from None
        except TripsmtError as exc:
            print_error(exc)
            raise typer.Exit(int(exc.exit_code)) from None
        except OSError as exc:  # a path that cannot be read or written: the environment, not a bug
            _debug_traceback(ctx)
            name = f" {exc.filename}" if exc.filename else ""
            err_console.print(f"[bold red]error:[/] cannot use{escape(name)}: {escape(exc.strerror or str(exc))}",
                              highlight=False)
            raise typer.Exit(int(ExitCode.BAD_INPUT)) from None
        except sqlite3.DatabaseError as exc:
            _debug_traceback(ctx)
            err_console.print(f"[bold red]error:[/] database error: {escape(str(exc))}", highlight=False)
            err_console.print("[yellow]hint:[/] the database file may be damaged or of another version; "
                              "re-create it with `tripsmt db import …` or `tripsmt db build-demo`", highlight=False)
            raise typer.Exit(int(ExitCode.DATABASE)) from None
        except Exception as exc:
            if _is_cli_signal(exc):  # typer.Exit, a usage error: the command line's own exits
                raise
            _debug_traceback(ctx)
            err_console.print(
                f"[bold red]internal error:[/] {escape(type(exc).__name__)}: {escape(str(exc))}", highlight=False
            )
            if not _debugging(ctx):
                err_console.print("[yellow]hint:[/] this is a bug in tripsmt; `tripsmt --debug …` shows the "
                                  "traceback to report", highlight=False)
            raise typer.Exit(int(ExitCode.INTERNAL)) from None
        finally:
            if previous is not None:
                signal.signal(signal.SIGTERM, previous)


def _is_cli_signal(exc: BaseException) -> bool:
    """typer's and click's own exceptions (exits, aborts, usage errors), whichever click typer uses."""
    return type(exc).__module__.split(".")[0] in ("typer", "click")


def _debugging(ctx) -> bool:
    return bool(ctx.params.get("debug")) or os.environ.get("TRIPSMT_DEBUG", "") not in ("", "0")


def _debug_traceback(ctx) -> None:
    if _debugging(ctx):
        err_console.print(traceback.format_exc(), highlight=False, markup=False)


def _sigterm_as_interrupt():
    """While a command runs, SIGTERM stops it like Ctrl-C (exit 130, temporary files removed)."""
    import threading

    if threading.current_thread() is not threading.main_thread():
        return None

    def handler(signum, frame):
        raise KeyboardInterrupt

    try:
        return signal.signal(signal.SIGTERM, handler)
    except ValueError:  # pragma: no cover - not the main thread of the main interpreter
        return None

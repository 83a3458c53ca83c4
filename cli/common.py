"""Helpers every command shares: the console, JSON output, turning errors into exit codes."""

from __future__ import annotations

import json
import sys
import warnings
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Iterator, Optional

import typer
from rich.console import Console
from rich.markup import escape

from tripsmt.planner.errors import TripsmtError

console = Console()
err_console = Console(stderr=True)

DbOption = typer.Option(None, "--db", help="tripsmt database file (default: $TRIPSMT_DB or the bundled demo)")
JsonOption = typer.Option(False, "--json", help="print one JSON object instead of tables")


def db_path(db: Optional[Path]) -> Path:
    from tripsmt.planner.paths import default_db

    return db if db is not None else default_db()


def print_json(obj: Any) -> None:
    sys.stdout.write(json.dumps(obj, indent=2, ensure_ascii=False, default=str) + "\n")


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
        err_console.print(f"[bold red]error:[/] {escape(exc.message)}", highlight=False)
        if exc.hint:
            err_console.print(f"[yellow]hint:[/] {escape(exc.hint)}", highlight=False)
        raise typer.Exit(exc.exit_code) from None

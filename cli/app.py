"""The ``tripsmt`` command: sub-commands are registered from one module each."""

from __future__ import annotations

import sys
from typing import Optional

import typer

from tripsmt.cli import bench, db, doctor, domain, eval as eval_cmd, model, parse, plan, sandbox, solve
from tripsmt.cli.common import TYPER_SETTINGS, TripsmtGroup, exit_codes_help
from tripsmt.cli import repair as repair_cmd

app = typer.Typer(
    name="tripsmt",
    help="Offline travel planner whose plans are formally verified (Z3 over a local SQLite database).",
    epilog=exit_codes_help(),
    cls=TripsmtGroup,
    **TYPER_SETTINGS,
)
app.add_typer(db.app, name="db", help="Build, inspect and search travel databases.")
app.add_typer(bench.app, name="bench", help="Benchmarks that print figures (solve rate, timing, memory).")
app.add_typer(model.app, name="model", help="Language models: list, info, check, bench.")
app.add_typer(domain.app, name="domain", help="Other planning domains: block picking, task allocation, TSP, warehouse.")
app.add_typer(sandbox.app, name="sandbox", help="Run a program as generated code is run (the code sandbox).")
app.command("doctor")(doctor.doctor_command)
app.command("eval")(eval_cmd.eval_command)
app.command("solve")(solve.solve_command)
app.command("parse")(parse.parse_command)
app.command("plan")(plan.plan_command)


def _version() -> str:
    from tripsmt.planner import __version__

    return __version__


def _print_version(value: bool) -> None:
    if value:
        typer.echo(f"tripsmt {_version()}")
        raise typer.Exit()


@app.callback()
def root(
    debug: bool = typer.Option(False, "--debug", help="on an internal error, print the traceback ($TRIPSMT_DEBUG=1 too)"),
    version: Optional[bool] = typer.Option(
        None, "--version", callback=_print_version, is_eager=True, help="print tripsmt's version and exit"
    ),
) -> None:
    """Offline travel planner whose plans are formally verified (Z3 over a local SQLite database)."""
app.command("repair")(repair_cmd.repair_command)


@app.command("version")
def version() -> None:
    """Print tripsmt's version."""
    typer.echo(_version())


def main() -> None:  # console-script entry point
    # a terminal or pipe that cannot encode a character (PYTHONIOENCODING=ascii, LANG=C) shows it
    # as '?' instead of failing the command with UnicodeEncodeError
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.reconfigure(errors="replace")
        except (AttributeError, ValueError):  # not a text stream of io's (a test's capture)
            pass
    app()


if __name__ == "__main__":  # pragma: no cover
    main()

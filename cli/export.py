"""``tripsmt export``: a saved plan to an iCalendar file or a printable Markdown itinerary."""

from __future__ import annotations

import os
from enum import Enum
from pathlib import Path
from typing import Optional

import typer

from rich.markup import escape

from tripsmt.cli.common import DbOption, choose_db, console, err_console, reported_errors


class ExportTo(str, Enum):
    ics = "ics"
    md = "md"


ExportOption = typer.Option(None, "--export", help="also write the plan to this file: .ics (a calendar) or .md "
                            "(a printable itinerary), or - for stdout; see --format")
ExportFormatOption = typer.Option(None, "--format", help="the --export file's format when its suffix does not say")
ForceOption = typer.Option(False, "--force", help="replace the export file when it exists")
UnverifiedOption = typer.Option(False, "--unverified", help="export a plan that did not pass the verifier "
                                "(the file says so)")


def export_command(
    plan_file: Path = typer.Argument(..., help="the JSON of `tripsmt solve --json` / `plan --json`, or a bench "
                                               "--out file with --idx"),
    to: Optional[ExportTo] = typer.Option(None, "--to", help="the format (default: the --out file's suffix)"),
    out: str = typer.Option("-", "--out", "-o", help="the file to write (default: - , standard output)"),
    idx: Optional[int] = typer.Option(None, "--idx", help="the line of a bench --out file with this idx"),
    queries: Optional[Path] = typer.Option(None, "--queries", "-q", help="with --idx: the query file the bench ran"),
    db: Optional[Path] = DbOption,
    force: bool = ForceOption,
    unverified: bool = UnverifiedOption,
) -> None:
    """Write a saved plan as an iCalendar file (.ics) or a printable Markdown itinerary (.md).

    Nothing leaves the machine: the plan is read from the file and written to one file,
    atomically. A plan that did not pass the verifier is exported only with --unverified.

    \b
    Exit codes: 0 written, 2 bad input (or the file exists without --force), 3 database problem,
    6 the plan did not pass the verifier (without --unverified).
    """
    with reported_errors():
        from tripsmt.planner.export import check_target, choose_format, write_export
        from tripsmt.planner.export.document import load_saved

        fmt = choose_format(out, to.value if to else None)
        inputs = [plan_file, queries]
        database = None
        if idx is not None:
            database = choose_db(db).path
            inputs.append(database)
        check_target(out, force, inputs)
        doc = load_saved(plan_file, idx=idx, queries=queries, db=database)
        write_export(doc, out, fmt, force=force, unverified=unverified, inputs=inputs)
        if out != "-":  # (stdout is free: the export went to the file)
            console.print(f"[green]wrote[/] {escape(out)} ({fmt.description.split(':')[0]})", highlight=False)


def export_result(data: dict, out: str, fmt: Optional[str], force: bool, unverified: bool, inputs: list) -> None:
    """``--export`` of ``solve`` and ``plan``: write the result's JSON ``data`` as an export (a
    result without a plan writes nothing, and says so)."""
    from tripsmt.planner.export import UnverifiedExport, from_result, write_export
    from tripsmt.planner.export.document import has_plan

    if not has_plan(data):
        err_console.print(f"[yellow]no plan, so nothing was exported to[/] {escape(out)}", highlight=False)
        return
    try:
        f = write_export(from_result(data), out, fmt, force=force, unverified=unverified, inputs=inputs)
    except UnverifiedExport as exc:  # the command's own exit code says the plan is unverified
        err_console.print(f"[yellow]not exported:[/] {escape(exc.message)}; {escape(exc.hint or '')}",
                          highlight=False)
        return
    if out != "-":
        err_console.print(f"[green]exported[/] {escape(out)} ({f.description.split(':')[0]})", highlight=False)


def check_export(out: Optional[str], fmt: Optional[str], force: bool, inputs: list, json_out: bool = False,
                 other: Optional[Path] = None) -> None:
    """Refuse a bad --export before any work (an unknown format, a file in the way, stdout taken
    by --json, or the same file as the command's ``other`` output)."""
    if out is None:
        return
    from tripsmt.planner.export import ExportError, check_target, choose_format

    if out == "-" and json_out:
        raise ExportError("--export - and --json would both write to standard output", hint="export to a file")
    if other is not None and out != "-" and os.path.abspath(os.path.expanduser(out)) == \
            os.path.abspath(os.path.expanduser(str(other))):
        raise ExportError(f"--export and --out both name {out}", hint="give the export another file")

    choose_format(out, fmt)
    check_target(out, force, inputs)

"""``tripsmt solve``: a structured spec to a verified plan, or the reasons none exists."""

from __future__ import annotations

from contextlib import nullcontext
from pathlib import Path
from typing import Optional

import typer

from tripsmt.cli.common import (
    check_seconds,
    AnyOption,
    DbOption,
    JsonOption,
    Optimize,
    OptimizeOption,
    Prefer,
    PreferOption,
    Rules,
    RulesOption,
    choose_db,
    console,
    err_console,
    print_json,
    reported_errors,
)
from tripsmt.cli.export import ExportFormatOption, ExportOption, ForceOption, UnverifiedOption
from tripsmt.planner.errors import ExitCode, SpecError, raise_if_cancelled
from tripsmt.planner.status import Status


def solve_command(
    spec_file: Path = typer.Argument(..., help="query spec JSON file (TravelPlanner fields), or - for stdin"),
    db: Optional[Path] = DbOption,
    json_out: bool = JsonOption,
    timeout: float = typer.Option(60.0, "--timeout", callback=check_seconds, help="solver time limit in seconds"),
    optimize: Optional[Optimize] = OptimizeOption,
    prefer: Optional[Prefer] = PreferOption,
    any_plan: bool = AnyOption,
    rules: Rules = RulesOption("timeline"),
    full: bool = typer.Option(False, "--full", help="show every entry of every day and every check"),
    export: Optional[str] = ExportOption,
    export_format: Optional[str] = ExportFormatOption,
    force: bool = ForceOption,
    unverified: bool = UnverifiedOption,
) -> None:
    """Solve a query spec with Z3 and verify the plan independently.

    \b
    Exit codes: 0 verified plan, 1 no plan exists (unsat, reasons shown), 2 bad spec,
    3 database problem, 4 solver undecided (timeout/unknown), 6 plan failed verification,
    70 internal error, 130 interrupted.
    """
    from tripsmt.cli.common import objective_of
    from tripsmt.cli.export import check_export, export_result
    from tripsmt.planner.render import render_result
    from tripsmt.planner.repair.rules import offer_travelplanner_plan
    from tripsmt.planner.solve import solve_and_verify
    from tripsmt.planner.specio import read_spec

    with reported_errors():
        objective = objective_of(prefer, any_plan, optimize)
        choice = choose_db(db)
        path = choice.path
        try:
            spec = read_spec(spec_file, path)
        except SpecError as exc:
            if choice.is_bundled_demo and exc.message.split(": ")[-1].startswith(("unknown city", "unknown state")):
                exc.hint = (f"{exc.hint}; " if exc.hint else "") + "this ran on the bundled demo database: pass --db"
            raise
        check_export(export, export_format, force, [spec_file, path], json_out)
        with Status(console, "solving…") if not json_out else nullcontext():
            result = solve_and_verify(spec, path, timeout=timeout, prefer=objective, rules=rules.value,
                                      alternatives=objective != "any")
            raise_if_cancelled(result, timeout)  # Ctrl-C reached Z3: interrupted (exit 130), not undecided
            offer_travelplanner_plan(result, path, prefer=objective, timeout=timeout)
        if json_out:
            print_json(result.to_dict())
        else:
            (err_console if export == "-" else console).print(render_result(result, full=full))
        if export is not None:
            export_result(result.to_dict(), export, export_format, force, unverified, [spec_file, path])
    if result.status == "unsat":
        raise typer.Exit(int(ExitCode.NO_PLAN))
    if result.status != "sat":
        raise typer.Exit(int(ExitCode.UNDECIDED))
    if not result.verified:
        raise typer.Exit(int(ExitCode.UNVERIFIED))

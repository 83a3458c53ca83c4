"""``tripsmt solve``: a structured spec to a verified plan, or the reasons none exists."""

from __future__ import annotations

from contextlib import nullcontext
from pathlib import Path
from typing import Optional

import typer

from tripsmt.cli.common import DbOption, JsonOption, console, db_path, print_json, reported_errors

#: exit codes (documented in the command's help)
EXIT_PLAN, EXIT_UNSAT, EXIT_UNKNOWN, EXIT_UNVERIFIED = 0, 1, 4, 6


def solve_command(
    spec_file: Path = typer.Argument(..., help="query spec JSON file (TravelPlanner fields), or - for stdin"),
    db: Optional[Path] = DbOption,
    json_out: bool = JsonOption,
    timeout: float = typer.Option(60.0, "--timeout", min=0.001, help="solver time limit in seconds"),
    optimize: Optional[str] = typer.Option(None, "--optimize", help="'cost': cheapest plan found within the timeout"),
) -> None:
    """Solve a query spec with Z3 and verify the plan independently.

    Exit codes: 0 verified plan, 1 no plan exists (unsat, reasons shown), 2 bad spec,
    3 database problem, 4 solver undecided (timeout/unknown), 6 plan failed verification.
    """
    from tripsmt.planner.solve import solve_and_verify
    from tripsmt.planner.specio import read_spec

    with reported_errors():
        if optimize not in (None, "cost"):
            from tripsmt.planner.errors import SpecError

            raise SpecError(f"unknown --optimize value {optimize!r}", hint="use --optimize cost")
        path = db_path(db)
        spec = read_spec(spec_file, path)
        with console.status("solving…", spinner="dots") if not json_out else nullcontext():
            result = solve_and_verify(spec, path, timeout=timeout, optimize=optimize)
        if json_out:
            print_json(result.to_dict())
        else:
            console.print(result)
    if result.status == "unsat":
        raise typer.Exit(EXIT_UNSAT)
    if result.status != "sat":
        raise typer.Exit(EXIT_UNKNOWN)
    if not result.verified:
        raise typer.Exit(EXIT_UNVERIFIED)


"""``tripsmt bench …``: benchmarks that print figures."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

from tripsmt.cli.common import DbOption, JsonOption, console, db_path, err_console, print_json, reported_errors
from tripsmt.cli.repair import bench_repair_command

app = typer.Typer(no_args_is_help=True)
app.command("repair")(bench_repair_command)


@app.command("travelplanner")
def travelplanner(
    queries: Path = typer.Option(..., "--queries", help="query specs, one JSON object per line"),
    input_kind: str = typer.Option("spec", "--input", help="what the planner reads: 'spec' (structured fields)"),
    db: Optional[Path] = DbOption,
    jobs: int = typer.Option(1, "--jobs", min=1, help="solver processes"),
    out: Optional[Path] = typer.Option(None, "--out", help="write plans in the leaderboard format (JSON lines)"),
    timeout: float = typer.Option(60.0, "--timeout", min=0.001, help="solver time limit per query, seconds"),
    optimize: Optional[str] = typer.Option(None, "--optimize", help="'cost': cheapest plans within the timeout"),
    json_out: bool = JsonOption,
) -> None:
    """Solve every query, score the plans like TravelPlanner, and print metrics with timing."""
    from tripsmt.planner.bench import travelplanner as bench
    from tripsmt.planner.errors import SpecError
    from tripsmt.planner.spec import load_specs

    with reported_errors():
        if input_kind != "spec":
            raise SpecError(f"--input {input_kind!r} is not supported", hint="use --input spec")
        specs = load_specs(queries)
        path = db_path(db)
        with Progress(
            TextColumn("[bold]solving"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
            TextColumn("{task.fields[last]}"), console=err_console, transient=json_out,
        ) as progress:
            task = progress.add_task("solve", total=len(specs), last="")

            def step(s) -> None:
                progress.update(task, advance=1, last=f"idx {s.idx}: {s.status} in {s.seconds:.2f}s")

            result = bench.run(specs, path, jobs=jobs, timeout=timeout, optimize=optimize, progress=step)
        if out is not None:
            bench.write_plans(result, out)
        if json_out:
            print_json(result.to_dict())
        else:
            console.print(result)

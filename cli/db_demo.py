"""``tripsmt db build-demo``: generate the bundled demo database (registered by ``cli/db.py``)."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer
from rich.markup import escape

from tripsmt.cli.common import JsonOption, console, err_console, print_json, reported_errors


def build_demo_command(
    out: Optional[Path] = typer.Option(
        None, "--out", help="database file to write (default: the bundled data/demo.sqlite)", dir_okay=False
    ),
    seed: Optional[int] = typer.Option(None, "--seed", min=0, max=2**63 - 1, help="random seed (default: the one in data/demo_config.toml)"),
    config: Optional[Path] = typer.Option(
        None, "--config", help="generator config (default: the bundled data/demo_config.toml)", dir_okay=False
    ),
    as_json: bool = JsonOption,
) -> None:
    """Generate the demo database: real US cities, made-up travel data.

    The same config and seed give the same content everywhere (the canonical sha256 printed,
    which the tests check against the bundled file) and the same bytes on one SQLite version.
    """
    from rich.progress import BarColumn, Progress, SpinnerColumn, TextColumn, TimeElapsedColumn
    from rich.table import Table

    from tripsmt.planner.db import demo
    from tripsmt.planner.files import check_output

    with reported_errors():
        target = check_output(out if out is not None else demo.default_output(), "--out", inputs=[config])
        cfg = demo.load_config(config)
        with Progress(
            SpinnerColumn(),
            TextColumn("[bold]{task.description:<15}"),
            BarColumn(),
            TextColumn("{task.completed}/{task.total}"),
            TimeElapsedColumn(),
            console=err_console,
            transient=True,
        ) as bar:
            task = bar.add_task("starting", total=len(demo.STAGES))

            def report(stage: str, done: int, total: int) -> None:
                bar.update(task, description=stage, completed=done, total=total)

            summary = demo.generate(target, seed=seed, config=cfg, progress=report)

    if as_json:
        print_json({"out": str(summary.path), "seed": summary.seed, "rows": summary.rows,
                    "size_bytes": summary.size_bytes, "seconds": round(summary.seconds, 2),
                    "canonical_sha256": summary.canonical_sha256})
        return
    table = Table(title=escape(f"demo database {summary.path}"), show_header=True, header_style="bold")
    table.add_column("table")
    table.add_column("rows", justify="right")
    for name, count in summary.rows.items():
        table.add_row(name, f"{count:,}")
    console.print(table)
    console.print(
        f"seed {summary.seed}, {summary.size_bytes / 1e6:.2f} MB in {summary.seconds:.2f} s; "
        f"canonical sha256 {summary.canonical_sha256}",
        highlight=False,
    )
    if summary.seed != int(cfg["seed"]) and out is None:
        err_console.print(
            f"[yellow]warning:[/] the bundled demo is generated with seed {cfg['seed']}; "
            "the tests compare it with a fresh generation",
            highlight=False,
        )

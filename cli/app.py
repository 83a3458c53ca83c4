"""The ``tripsmt`` command: sub-commands are registered from one module each."""

from __future__ import annotations

import typer

from tripsmt.cli import bench, db, eval as eval_cmd, model, solve
from tripsmt.cli import repair as repair_cmd

app = typer.Typer(
    name="tripsmt",
    help="Offline travel planner whose plans are formally verified (Z3 over a local SQLite database).",
    no_args_is_help=True,
    add_completion=False,
)
app.add_typer(db.app, name="db", help="Build, inspect and search travel databases.")
app.add_typer(bench.app, name="bench", help="Benchmarks that print figures (solve rate, timing, memory).")
app.add_typer(model.app, name="model", help="Language models: list, info, check, bench.")
app.command("eval")(eval_cmd.eval_command)
app.command("solve")(solve.solve_command)
app.command("repair")(repair_cmd.repair_command)


@app.command("version")
def version() -> None:
    """Print tripsmt's version."""
    from tripsmt.planner import __version__

    typer.echo(__version__)


def main() -> None:  # console-script entry point
    app()


if __name__ == "__main__":  # pragma: no cover
    main()

"""``tripsmt eval``: score plan files the way TravelPlanner does."""

from __future__ import annotations

import json
from pathlib import Path
from typing import List, Optional

import typer

from tripsmt.cli.common import DbOption, JsonOption, console, db_path, err_console, print_json, reported_errors


def eval_command(
    queries: Path = typer.Option(..., "--queries", "-q", help="query specs, one JSON object a line, each with idx"),
    plans: Path = typer.Option(
        ..., "--plans", "-p", help='plans, one {"idx": N, "plan": [day records] | null} a line (leaderboard format)'
    ),
    db: Optional[Path] = DbOption,
    json_out: bool = JsonOption,
    per_plan: Optional[Path] = typer.Option(
        None, "--per-plan", help="write each plan's check results (true/false/null per check) to this JSON-lines file"
    ),
    by: Optional[str] = typer.Option(None, "--by", help="break the metrics down by level and/or days, e.g. level,days"),
    show: Optional[List[int]] = typer.Option(
        None, "--show", help="also print the day-by-day verdict of this idx (repeatable)"
    ),
) -> None:
    """Score plans against queries with TravelPlanner's commonsense and hard checks.

    Prints delivery rate, commonsense and hard pass rates (micro and macro) and the final pass
    rate with their counts; rates in --json are fractions between 0 and 1.
    """
    with reported_errors():
        from tripsmt.planner.errors import SpecError
        from tripsmt.planner.evaluate import BREAKDOWNS, evaluate
        from tripsmt.planner.plan import load_plans
        from tripsmt.planner.spec import load_specs
        from tripsmt.planner.verify import DataView, is_unsatchristmas

        groups = [b.strip() for b in (by or "").split(",") if b.strip()]
        bad = [b for b in groups if b not in BREAKDOWNS]
        if bad:
            raise SpecError(f"--by {', '.join(bad)}: unknown breakdown", hint="use --by level,days")
        specs = load_specs(queries)
        seen: dict[object, int] = {}
        for position, spec in enumerate(specs, 1):
            idx = spec.idx if spec.idx is not None else position
            if idx in seen:
                raise SpecError(f"{queries}: two queries have idx {idx}", hint="every query needs its own idx")
            seen[idx] = position
        plan_map = load_plans(plans)
        sb = DataView(db_path(db))
        kinds = {is_unsatchristmas(s) for s in specs}
        if sb.kind and (True in kinds) != sb.is_unsatchristmas and sb.kind in ("travelplanner", "unsatchristmas"):
            err_console.print(
                f"[yellow]warning:[/] the queries are {'UnsatChristmas' if True in kinds else 'TravelPlanner'} "
                f"queries but {db_path(db)} is a {sb.kind} database",
                highlight=False,
            )
        metrics = evaluate(specs, plan_map, sb, by=groups)

        if per_plan is not None:
            per_plan.parent.mkdir(parents=True, exist_ok=True)
            with open(per_plan, "w", encoding="utf-8") as fh:
                for record in metrics.per_plan():
                    fh.write(json.dumps(record, ensure_ascii=False, default=str) + "\n")

        if json_out:
            out = metrics.to_dict()
            out["db"] = str(db_path(db))
            if sb.meta.get("partial_flights") == "1":
                out["sandbox"] = "partial-flights"
            print_json(out)
        else:
            console.print(metrics)
            if sb.meta.get("partial_flights") == "1":
                console.print("[dim]ran on the partial-flights sandbox (flights_reference_subset)[/]")
            if per_plan is not None:
                console.print(f"[dim]per-plan results: {per_plan}[/]")
        for idx in show or []:
            verdict = next((v for v in metrics.verdicts if v.idx == idx), None)
            target = err_console if json_out else console
            if verdict is None:
                target.print(f"[yellow]--show {idx}: no query has that idx[/]")
            else:
                target.print(verdict)

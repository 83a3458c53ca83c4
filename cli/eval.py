"""``tripsmt eval``: score plan files the way TravelPlanner does."""

from __future__ import annotations

from pathlib import Path
from typing import List, Optional

import typer
from rich.markup import escape

from tripsmt.cli.common import (
    DbOption,
    JsonOption,
    Rules,
    RulesOption,
    announce_db,
    choose_db,
    console,
    err_console,
    print_json,
    refuse_foreign_queries,
    reported_errors,
)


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
    rules: Rules = RulesOption("travelplanner"),
) -> None:
    """Score plans against queries with TravelPlanner's commonsense and hard checks.

    Prints delivery rate, commonsense and hard pass rates (micro and macro) and the final pass
    rate with their counts; rates in --json are fractions between 0 and 1. --rules timeline also
    runs tripsmt's timeline checks and reports them beside (the official figures do not change).
    """
    with reported_errors():
        from tripsmt.planner.errors import SpecError
        from tripsmt.planner.evaluate import BREAKDOWNS, evaluate
        from tripsmt.planner.files import check_output
        from tripsmt.planner.plan import load_plans, write_json_lines
        from tripsmt.planner.spec import load_specs, numbered
        from tripsmt.planner.verify import DataView, is_unsatchristmas

        groups = [b.strip() for b in (by or "").split(",") if b.strip()]
        bad = [b for b in groups if b not in BREAKDOWNS]
        if bad:
            raise SpecError(f"--by {', '.join(bad)}: unknown breakdown", hint="use --by level,days")
        specs = numbered(load_specs(queries), queries)
        for spec in specs:
            try:
                spec.validate()
            except SpecError as exc:
                raise SpecError(f"{queries}: query idx {spec.idx}: {exc.message}", hint=exc.hint) from None
        missing = [i for i in show or [] if i not in {s.idx for s in specs}]
        if missing:
            raise SpecError(f"--show {missing[0]}: no query in {queries} has that idx")
        plan_map = load_plans(plans)
        choice = choose_db(db)
        inputs = [queries, plans, choice.path]
        if per_plan is not None:
            check_output(per_plan, "--per-plan", inputs)
        announce_db(choice)
        refuse_foreign_queries(specs, choice)
        sb = DataView(choice.path)
        kinds = {is_unsatchristmas(s) for s in specs}
        if sb.kind and (True in kinds) != sb.is_unsatchristmas and sb.kind in ("travelplanner", "unsatchristmas"):
            err_console.print(
                f"[yellow]warning:[/] the queries are {'UnsatChristmas' if True in kinds else 'TravelPlanner'} "
                f"queries but {choice.path} is a {sb.kind} database",
                highlight=False,
            )
        metrics = evaluate(specs, plan_map, sb, by=groups, timeline=rules == Rules.timeline)

        if per_plan is not None:
            write_json_lines(per_plan, metrics.per_plan(), "per-plan file", inputs)

        if json_out:
            out = metrics.to_dict()
            out["rules"] = rules.value
            out["db"] = str(choice.path)
            if sb.meta.get("partial_flights") == "1":
                out["sandbox"] = "partial-flights"
            print_json(out)
        else:
            console.print(metrics)
            if sb.meta.get("partial_flights") == "1":
                console.print("[dim]ran on the partial-flights sandbox (flights_reference_subset)[/]")
            if per_plan is not None:
                console.print(f"[dim]per-plan results: {escape(str(per_plan))}[/]", highlight=False)
        target = err_console if json_out else console
        for idx in show or []:
            target.print(next(v for v in metrics.verdicts if v.idx == idx))

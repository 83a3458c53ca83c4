"""``tripsmt bench …``: benchmarks that print figures."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer
from rich.markup import escape

from tripsmt.cli.common import (
    check_seconds,
    ParseMode,
    TYPER_SETTINGS,
    AnyOption,
    DbOption,
    InputKind,
    JsonOption,
    Optimize,
    OptimizeOption,
    Prefer,
    PreferOption,
    Rules,
    RulesOption,
    objective_of,
    announce_db,
    choose_db,
    counting,
    err_console,
    print_result,
    refuse_foreign_queries,
    reported_errors,
)
from tripsmt.planner.errors import ExitCode

app = typer.Typer(**TYPER_SETTINGS)
#: the backends whose figures a bench prints beside chance's by default (a model's)
CHANCE_BESIDE = ("llama-cpp", "openai-local")
app.command("parse")(__import__("tripsmt.cli.parse", fromlist=["bench_parse_command"]).bench_parse_command)
app.command("repair")(__import__("tripsmt.cli.repair", fromlist=["bench_repair_command"]).bench_repair_command)


@app.command("travelplanner")
def travelplanner(
    queries: Path = typer.Option(..., "--queries", help="query specs, one JSON object per line"),
    input_kind: InputKind = typer.Option(InputKind.spec, "--input", help="what the planner reads: 'spec' (the "
                                         "structured fields given: an oracle spec) or 'nl' (each query's own "
                                         "words, through the whole pipeline; plans scored against the fields)"),
    backend: str = typer.Option("llama-cpp", "--backend", help="--input nl: the language-model backend, or none"),
    model: Optional[str] = typer.Option(None, "--model", help="--input nl: GGUF file or registry name"),
    parse_mode: ParseMode = typer.Option(ParseMode.fused, "--parse", help="--input nl: how each query is read"),
    model_code: bool = typer.Option(True, "--model-code/--reference-code", help="--input nl: the model writes section code"),
    chance: Optional[bool] = typer.Option(None, "--chance/--no-chance", help="--input nl: also run the random backend "
                                          "(chance) on the same queries and print its figures beside the model's "
                                          "(default: with llama-cpp and openai-local)"),
    db: Optional[Path] = DbOption,
    jobs: int = typer.Option(1, "--jobs", min=1, max=64, help="solver processes"),
    out: Optional[Path] = typer.Option(None, "--out", help="write plans in the leaderboard format (JSON lines)",
                                       dir_okay=False),
    timeout: float = typer.Option(60.0, "--timeout", callback=check_seconds, help="solver time limit per query, seconds"),
    optimize: Optional[Optimize] = OptimizeOption,
    prefer: Optional[Prefer] = PreferOption,
    any_plan: bool = AnyOption,
    rules: Rules = RulesOption("travelplanner"),
    skip_bad_lines: bool = typer.Option(False, "--skip-bad-lines", help="leave out (and list) query lines that are "
                                        "not specs, instead of refusing the file"),
    json_out: bool = JsonOption,
) -> None:
    """Solve every query, score the plans like TravelPlanner, and print metrics with timing.

    A spec that fails validation (an unknown city, bad dates) is counted as invalid, with its
    reason, and not solved. Ctrl-C or SIGTERM stops the run: the plans solved so far are
    written to --out (the rest marked "not_run"), the metrics so far are printed, and the exit
    code is 130.
    """
    from tripsmt.planner.bench import travelplanner as bench
    from tripsmt.planner.errors import SpecError
    from tripsmt.planner.files import check_output
    from tripsmt.planner.spec import load_spec_file, numbered

    with reported_errors():
        objective = objective_of(prefer, any_plan, optimize)
        choice = choose_db(db)
        announce_db(choice)
        spec_file = load_spec_file(queries, skip_bad_lines=skip_bad_lines)
        for where, why in spec_file.skipped:
            err_console.print(f"[yellow]skipped[/] {escape(where)}: {escape(why)}", highlight=False)
        specs = numbered(spec_file.specs, queries)
        if not specs:
            raise SpecError(f"{queries} holds no query", hint="one JSON spec a line (see docs/spec.md)")
        refuse_foreign_queries(specs, choice)
        if out is not None:
            check_output(out, "--out", inputs=[queries, choice.path])
        with counting("solving", len(specs), json_out) as done:

            def step(s) -> None:
                done(f"idx {s.idx}: {s.status} in {s.seconds:.2f}s")

            if input_kind == InputKind.nl:
                from tripsmt.planner.bench.natural import run_natural

                be = None
                if backend != "none":
                    from tripsmt.cli.model import backend_from_options

                    be = backend_from_options(backend, model=model, quiet=json_out)
                options = dict(parse_mode=parse_mode.value, model_code=model_code, timeout=timeout,
                               prefer=objective, rules=rules.value)
                # Ctrl-C (or SIGTERM) raises at once, in the query it lands in: that query is
                # dropped and the ones before it are scored
                result = run_natural(specs, choice.path, backend=be, progress=step, **options)
            else:
                result = bench.run(specs, choice.path, jobs=jobs, timeout=timeout, prefer=objective,
                                   rules=rules.value, progress=step, input=input_kind.value,
                                   skipped_lines=spec_file.skipped)
        if input_kind == InputKind.nl and (backend in CHANCE_BESIDE if chance is None else chance) and model_code \
                and not result.partial:
            from tripsmt.planner.bench.natural import chance_of

            # the same Ctrl-C rule as the model's run: it stops the query it lands in, and the
            # command then ends interrupted (exit 130) rather than printing partial chance as whole
            with counting("chance (random backend)", len(specs), json_out) as done:
                result.extras.chance = chance_of(specs, choice.path, model=model if backend == "llama-cpp" else None,
                                                 progress=lambda s: done(f"idx {s.idx}: {s.status}"), **options)
            result.interrupted = result.extras.chance.get("interrupted_by")
        if out is not None:
            bench.write_plans(result, out, inputs=[queries, choice.path])
        print_result(result, json_out)
        if result.partial:
            where = f"; the plans so far are in {out}" if out is not None else ""
            err_console.print(f"[bold yellow]interrupted by {result.interrupted}[/]{escape(where)}", highlight=False)
            raise typer.Exit(int(ExitCode.INTERRUPTED))


@app.command("annotated")
def annotated(
    queries: Path = typer.Option(..., "--queries", help="query specs with an annotated_plan each (TravelPlanner's "
                                 "train.jsonl), one JSON object per line"),
    db: Optional[Path] = DbOption,
    timeout: float = typer.Option(60.0, "--timeout", min=0.001, help="solver time limit per query, seconds"),
    prefer: Optional[Prefer] = PreferOption,
    any_plan: bool = AnyOption,
    rules: Rules = RulesOption("travelplanner"),
    json_out: bool = JsonOption,
) -> None:
    """Plan every query and compare the plan with the annotator's: time on the way and cost, both
    by the independent verifier's ruler (oracle spec input).

    Prints how often tripsmt's plan spends no more time travelling, costs no more, and is worse on
    both, with a row per query.
    """
    from tripsmt.planner.bench import annotated as bench
    from tripsmt.planner.errors import SpecError
    from tripsmt.planner.spec import load_specs, numbered

    with reported_errors():
        objective = objective_of(prefer, any_plan, None)
        choice = choose_db(db)
        announce_db(choice)
        specs = numbered(load_specs(queries), queries)
        refuse_foreign_queries(specs, choice)
        if not any(isinstance(s.extra.get("annotated_plan"), list) for s in specs):
            raise SpecError(f"{queries} holds no query with an annotated_plan",
                            hint="use TravelPlanner's train.jsonl (../shared/travelplanner/queries/train.jsonl)")
        with counting("comparing", len(specs), json_out) as done:
            result = bench.run(specs, choice.path, prefer=objective, rules=rules.value, timeout=timeout,
                               progress=lambda p: done(f"idx {p.idx}: {p.status} in {p.seconds:.2f}s"))
        print_result(result, json_out)


def _register_domains() -> None:
    from tripsmt.cli.domain import bench_domains_command

    app.command("domains")(bench_domains_command)


_register_domains()

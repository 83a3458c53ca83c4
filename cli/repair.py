"""``tripsmt repair`` (a dialogue that turns an impossible request into a verified plan) and
``tripsmt bench repair`` (the paper's mimic users, Tables 4 and 5)."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

from tripsmt.planner.errors import ExitCode
from tripsmt.cli.common import (DbOption, JsonOption, check_seconds, console, counting, db_path, print_json,
                                print_result, reported_errors)

#: exit codes of ``tripsmt repair``

BackendOption = typer.Option(
    None, "--backend",
    help="model backend that ranks the solver's suggestions and helps read replies (stub, llama-cpp, …); "
         "default: none (rules + solver)")
AblationOption = typer.Option("none", "--ablation", help="none | no-reason | no-feedback | no-solver")


ModelOption = typer.Option(None, "--model", help="GGUF file or known model name for --backend")
RecordOption = typer.Option(False, "--record", help="write each model call as a stub transcript (models/stub/)")


def get_backend(name: str | None, model: str | None = None, record: bool = False):
    """The backend called ``name`` (the registry's), or None for no model."""
    if name is None or name.lower() in ("", "none"):
        return None
    from tripsmt.cli.model import backend_from_options

    return backend_from_options(name, model=model, record=record)


def repair_command(
    spec_file: Optional[Path] = typer.Argument(None, help="query spec JSON file (TravelPlanner or UnsatChristmas fields)"),
    db: Optional[Path] = DbOption,
    backend: Optional[str] = BackendOption,
    model_name: Optional[str] = ModelOption,
    record: bool = RecordOption,
    max_rounds: int = typer.Option(10, "--max-rounds", min=1, max=100, help="rounds of suggestions before giving up"),
    save: Optional[Path] = typer.Option(None, "--save", help="keep the session (spec, history, plan) in this JSON file"),
    resume: Optional[Path] = typer.Option(None, "--resume", help="continue a session saved with --save"),
    timeout: float = typer.Option(60.0, "--timeout", callback=check_seconds, help="solver time limit per solve, seconds"),
    json_out: bool = JsonOption,
) -> None:
    """Find out why a request has no plan and change it, in a dialogue, until a verified plan exists.

    Each round shows the reasons and a numbered menu of changes, each already solved and verified.
    Answer with a number, yes, no, a wish to keep ("I won't change the budget"), your own change
    ("make it $2,500", "try Chicago instead"), or q. Works without a model (rules + solver).
    Exit codes: 0 verified plan, 1 ended without a plan, 2 bad input, 3 database problem,
    4 solver undecided (timeout), 6 plan failed verification, 130 interrupted (Ctrl-C).
    """
    from rich.console import Console
    from tripsmt.planner.errors import SpecError
    from tripsmt.planner.repair.dialogue import RepairSession
    from tripsmt.planner.repair.session import resume as resume_session
    from tripsmt.planner.repair.terminal import ConsoleIO

    with reported_errors():
        if (spec_file is None) == (resume is None):
            raise SpecError("give either a spec file or --resume SESSION.json", hint="tripsmt repair SPEC.json")
        if spec_file is not None and str(spec_file) == "-":
            raise SpecError("the dialogue reads your answers from stdin, so the spec cannot come from there",
                            hint="save the spec to a file: tripsmt repair SPEC.json")
        io = ConsoleIO(Console(stderr=True)) if json_out else ConsoleIO(console)
        if save is not None:
            from tripsmt.planner.files import check_output

            save = check_output(save, "--save", inputs=[spec_file, resume, db_path(db)])
        model = get_backend(backend, model_name, record)
        if resume is not None:
            # the session file is read, never rewritten: --save names where the session goes on
            session = resume_session(resume, io=io, db_path=db_path(db) if db is not None else None, backend=model,
                                     max_rounds=max_rounds, timeout=timeout, save_path=save)
        else:
            from tripsmt.planner.specio import read_spec

            path = db_path(db)
            spec = read_spec(spec_file, path)
            session = RepairSession(spec, path, io=io, backend=model, max_rounds=max_rounds, save_path=save,
                                    timeout=timeout)
        if model is None and not json_out:
            console.print("[dim]no model: suggestions and replies by rules + solver[/]")
        outcome = session.run()
        if json_out:
            print_json(outcome.to_dict())
    if outcome.status == "interrupted":
        raise typer.Exit(int(ExitCode.INTERRUPTED))
    if outcome.status == "unverified":
        raise typer.Exit(int(ExitCode.UNVERIFIED))
    if not outcome.solved and getattr(outcome.result, "status", None) == "unknown":
        raise typer.Exit(int(ExitCode.UNDECIDED))  # the solver ran out of time: neither a plan nor a proof
    if not outcome.solved:
        raise typer.Exit(int(ExitCode.NO_PLAN))


def bench_repair_command(
    dataset: str = typer.Option(..., "--dataset", help="travelplanner | unsatchristmas"),
    queries: Path = typer.Option(..., "--queries", help="unsatisfiable query specs, one JSON object per line"),
    db: Optional[Path] = DbOption,
    users: str = typer.Option("all", "--users", help="all, or mimic users by name, comma-separated"),
    max_rounds: int = typer.Option(10, "--max-rounds", min=1, max=100, help="rounds a session may take"),
    ablation: str = AblationOption,
    backend: Optional[str] = BackendOption,
    model_name: Optional[str] = ModelOption,
    record: bool = RecordOption,
    json_out: bool = JsonOption,
) -> None:
    """Run the paper's mimic users on unsatisfiable queries: success rate, the solver-computed
    ceiling (fixable), mean rounds and seconds per round per user, beside the paper's figures."""
    from tripsmt.planner.bench import repair as bench
    from tripsmt.planner.db import schema
    from tripsmt.planner.errors import SpecError
    from tripsmt.planner.repair.dialogue import ABLATIONS
    from tripsmt.planner.repair.users import user_types
    from tripsmt.planner.spec import load_specs

    with reported_errors():
        if ablation not in ABLATIONS:
            raise SpecError(f"unknown --ablation {ablation!r}", hint="one of: " + ", ".join(ABLATIONS))
        types = user_types(dataset, users)
        path = db_path(db)
        conn = schema.connect(path)
        kind = schema.read_meta(conn).get("kind", "")
        conn.close()
        if (kind == "unsatchristmas") != (dataset == "unsatchristmas"):
            raise SpecError(f"--dataset {dataset} but {path} is a {kind or 'unknown'} database",
                            hint="import the matching one: tripsmt db import … / tripsmt db import-unsatchristmas …")
        specs = load_specs(queries)
        model = get_backend(backend, model_name, record)
        with counting("repairing", len(specs) * len(types), json_out) as done:

            def step(r) -> None:
                mark = "ok" if r.success else ("error" if r.error else "no")
                done(f"idx {r.idx} {r.user}: {mark} in {r.rounds} round(s)")

            result = bench.run(specs, path, dataset=dataset, users=[u.name for u in types], max_rounds=max_rounds,
                               ablation=ablation, backend=model, backend_name=backend if model else None, progress=step)
        print_result(result, json_out)

"""``tripsmt domain …`` (list, solve) and the ``bench domains`` command: programs of the paper's
combinatorial domains, written by a model or the reference, solved and checked independently."""

from __future__ import annotations

from contextlib import nullcontext
from pathlib import Path

import typer

from tripsmt.planner.errors import ExitCode
from tripsmt.planner.status import Status
from tripsmt.cli.common import (MAX_ROWS, JsonOption, check_seconds, console, counting, err_console, print_json,
                                print_result, reported_errors)

app = typer.Typer(no_args_is_help=True)

#: exit codes of ``domain solve`` (documented in its help)

BackendOption = typer.Option(None, "--backend", help="language-model backend that writes the sections "
                                                     "(stub, llama-cpp, openai-local); default: the reference code")
ModelOption = typer.Option(None, "--model", help="model for the backend (a GGUF path or a registry name)")


def _backend(name: str | None, model: str | None, quiet: bool = False):
    """The backend that writes the sections (None: the reference code everywhere)."""
    if name is None:
        if model is not None:
            from tripsmt.planner.errors import SpecError

            raise SpecError("--model needs --backend", hint="e.g. --backend llama-cpp --model PATH")
        return None
    from tripsmt.cli.model import backend_from_options

    return backend_from_options(name, model=model, quiet=quiet)


@app.command("list")
def list_command(json_out: bool = JsonOption) -> None:
    """The domains tripsmt can plan in: their tools, program sections and the paper's figures."""
    from rich.table import Table
    from tripsmt.planner.bench.domains import PAPER
    from tripsmt.planner.domains import domain_names, get_domain

    with reported_errors():
        rows = [get_domain(n).describe() for n in domain_names()]
        if json_out:
            print_json({"domains": rows})
            return
        table = Table("domain", "what", "data tools", "paper: delivery / optimal")
        for row in rows:
            paper = PAPER.get(row["name"])
            tools = [t for t in row["tools"] if t not in ("minimize", "maximize")]
            table.add_row(row["name"], row["title"], ", ".join(tools), f"{paper[0]}% / {paper[1]}%" if paper else "-")
        console.print(table)


def solve_command(
    domain: str = typer.Argument(..., help="domain name (see `tripsmt domain list`)"),
    scenario_file: Path = typer.Argument(..., help="scenario JSON: one object (with or without a \"domain\" key), "
                                                   "or a file of several with --index"),
    index: int | None = typer.Option(None, "--index", min=0, max=MAX_ROWS, help="the N-th scenario of DOMAIN in the file "
                                                                     "(e.g. the paper's scenarios.json)"),
    backend: str | None = BackendOption,
    model: str | None = ModelOption,
    timeout: float = typer.Option(60.0, "--timeout", callback=check_seconds, help="solver time limit in seconds"),
    json_out: bool = JsonOption,
) -> None:
    """Solve one scenario: the program (reference code, or a model's with --backend), Z3, the independent checker.

    Exit codes: 0 verified optimal plan, 1 proven infeasible (the reason is shown), 2 bad input,
    4 solver undecided (timeout), 6 the answer failed the independent check.
    """
    from tripsmt.planner.domains import get_domain
    from tripsmt.planner.domains.scenarios import pick_scenario
    from tripsmt.planner.engine import run_program

    with reported_errors():
        d = get_domain(domain)
        spec = d.load(pick_scenario(scenario_file, domain, index))
        llm = _backend(backend, model, quiet=json_out)

        def progress(stage: str, detail: str, seconds: float | None) -> None:
            if seconds is not None and not json_out:
                err_console.print(f"[dim]{stage:>11}[/] {detail} [dim]{seconds:.2f} s[/]", highlight=False)

        with Status(console, "solving…") if not json_out else nullcontext():
            result = run_program(d, spec, llm, timeout=timeout, progress=progress)
        print_result(result, json_out)
    status = result.answer.status
    if not result.verified:
        raise typer.Exit(int(ExitCode.UNDECIDED if status == "unknown" else ExitCode.UNVERIFIED))
    if status == "infeasible":
        raise typer.Exit(int(ExitCode.NO_PLAN))


app.command("solve")(solve_command)


def bench_domains_command(
    scenarios: Path = typer.Option(..., "--scenarios", help="scenario file, e.g. ../shared/generalization/scenarios.json"),
    input_kind: str = typer.Option("reference", "--input", help="'reference' (every section's reference code) or "
                                                                "'llm' (a model writes them; needs --backend)"),
    backend: str | None = BackendOption,
    model: str | None = ModelOption,
    domain: list[str] | None = typer.Option(None, "--domain", help="only this domain (repeatable)"),
    limit: int | None = typer.Option(None, "--limit", min=1, max=MAX_ROWS, help="at most N scenarios per domain"),
    timeout: float = typer.Option(60.0, "--timeout", callback=check_seconds, help="solver time limit per scenario, seconds"),
    chance: bool | None = typer.Option(None, "--chance/--no-chance", help="--input llm: also run the random backend "
                                       "(chance) on the same scenarios and print its figures beside the model's "
                                       "(default: with llama-cpp and openai-local)"),
    json_out: bool = JsonOption,
) -> None:
    """The paper's Table 3 on tripsmt: delivery and optimal rates per domain beside the paper's.

    Also seconds per scenario and, for --input llm, what the model decided: sections forced by
    their grammar, sections it chose, those it got right, and its own programs right - beside
    chance's (the random backend under the same grammars).
    """
    from tripsmt.planner.bench import domains as bench
    from tripsmt.planner.domains.scenarios import read_scenarios
    from tripsmt.planner.errors import SpecError

    with reported_errors():
        if input_kind not in bench.INPUTS:
            raise SpecError(f"--input {input_kind!r} is not one of {', '.join(bench.INPUTS)}")
        if input_kind == "llm" and backend is None:
            raise SpecError("--input llm needs --backend", hint="e.g. --backend stub or --backend llama-cpp")
        if input_kind == "reference" and backend is not None:
            raise SpecError("--backend is for --input llm", hint="drop --backend, or add --input llm")
        data = read_scenarios(scenarios)
        if domain:
            unknown = [d for d in domain if d not in data]
            if unknown:
                raise SpecError(f"{scenarios} has no {unknown[0]!r} scenarios", hint=f"it has: {', '.join(data)}")
        llm = _backend(backend, model, quiet=json_out)
        total = sum(len(data.get(d, [])[:limit]) for d in (domain or data))
        with counting("domains", total, json_out) as done:

            def step(r) -> None:
                done(f"{r.domain}[{r.index}] {r.status} {'ok' if r.passed else 'FAILED'} {r.seconds:.2f}s")

            result = bench.run(data, input=input_kind, backend=llm, backend_name=backend, domains=domain or None,
                               limit=limit, timeout=timeout, progress=step)
        if input_kind == "llm" and (backend in ("llama-cpp", "openai-local") if chance is None else chance):
            from tripsmt.planner.llm.chance import RandomBackend

            with counting("chance (random backend)", total, json_out) as done:
                result.chance = bench.run(data, input="llm", backend=RandomBackend(model if backend == "llama-cpp"
                                                                                   else None),
                                          backend_name="random", domains=domain or None, limit=limit, timeout=timeout,
                                          progress=lambda r: done(f"{r.domain}[{r.index}] {r.status}"))
        print_result(result, json_out)

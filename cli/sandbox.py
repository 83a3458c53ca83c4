"""``tripsmt sandbox run``: one program run exactly as model-written section code is run."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

from tripsmt.cli.common import DbOption, JsonOption, choose_db, console, print_json, reported_errors
from tripsmt.planner.errors import ExitCode

app = typer.Typer(no_args_is_help=True)


@app.command("run")
def run_command(
    program: Path = typer.Argument(..., help="the Python file to run (one section's code)", dir_okay=False),
    domain: str = typer.Option("travel", "--domain", help="whose API the program gets: travel, or a domain of "
                                                          "`tripsmt domain list`"),
    db: Optional[Path] = DbOption,
    scenario: Optional[Path] = typer.Option(None, "--scenario", dir_okay=False,
                                            help="another domain's scenario JSON (its API is built from it)"),
    json_out: bool = JsonOption,
) -> None:
    """Run PROGRAM as generated code is run: the same injected names, limits and walls.

    The program runs as one section in a fresh sandbox child of the domain (travel: the section
    API over the database). It is checked statically first; then every attribute read is
    guarded, in a child behind the OS walls `tripsmt doctor` lists. The outcome is ok (it ran to
    its end), refused (the static check stopped it, with the reason and line), failed (it raised)
    or killed (a limit or a fault ended it). The child and its work folder are gone afterwards.

    \b
    Exit codes: 0 ok, 2 bad input (no such file, unknown domain), 3 database problem,
    5 refused, failed or killed.
    """
    from tripsmt.planner.files import read_text
    from tripsmt.planner.sandbox.trial import OK, trial

    with reported_errors():
        source = read_text(program, "program")
        factory, args = _namespace(domain, db, scenario)
        outcome = trial(factory, args, source, label=program.stem)
    if json_out:
        print_json({"program": str(program), "domain": domain, **outcome.to_dict()})
    else:
        console.print(outcome)
    raise typer.Exit(0 if outcome.status == OK else int(ExitCode.MODEL))


def _namespace(domain: str, db: Optional[Path], scenario: Optional[Path]) -> tuple[str, dict]:
    """The sandbox factory and its arguments for ``domain``, as the engine builds them."""
    from tripsmt.planner.errors import SpecError

    if domain == "travel":
        from tripsmt.planner.travel.domain import TravelDomain

        if scenario is not None:
            raise SpecError("--scenario is for the other domains", hint="travel's API is built from --db")
        travel = TravelDomain(choose_db(db).path)
        return travel.namespace, travel.namespace_args(None)
    from tripsmt.planner.domains import get_domain
    from tripsmt.planner.domains.scenarios import pick_scenario

    d = get_domain(domain)
    if scenario is None:
        raise SpecError(f"the {domain} API is built from a scenario: --scenario FILE is needed",
                        hint="e.g. one scenario of ../shared/generalization/scenarios.json")
    return d.namespace, d.namespace_args(d.load(pick_scenario(scenario, domain)))

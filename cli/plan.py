"""``tripsmt plan``: a request in plain English to a verified plan (the whole pipeline)."""

from __future__ import annotations

import sys
import time
from pathlib import Path
from typing import Optional

import typer
from rich.markup import escape

from tripsmt.cli.common import (
    check_seconds,
    AnyOption,
    DbOption,
    JsonOption,
    Optimize,
    OptimizeOption,
    ParseMode,
    Prefer,
    PreferOption,
    Rules,
    RulesOption,
    choose_db,
    console,
    err_console,
    print_json,
    reported_errors,
    stdin_is_terminal,
)
from tripsmt.cli.export import ExportFormatOption, ExportOption, ForceOption, UnverifiedOption
from tripsmt.planner.errors import ExitCode
from tripsmt.planner.status import Status

BackendOption = typer.Option(
    "llama-cpp", "--backend",
    help="language-model backend: llama-cpp (a local GGUF), openai-local (a model server on this machine: "
         "llama-server, Ollama or /v1/completions), stub (recorded transcripts), random (chance: uniform "
         "choices under the same grammars, to compare a model with), or none (no model: extractor and "
         "reference code only)")
ModelOption = typer.Option(None, "--model", help="GGUF file or registry name (default: $TRIPSMT_MODEL, else the bundled model)")


def plan_command(
    query: str = typer.Argument(..., help="the trip request in plain English, or - to read it from stdin"),
    db: Optional[Path] = DbOption,
    backend: str = BackendOption,
    model: Optional[str] = ModelOption,
    url: Optional[str] = typer.Option(None, "--url", help="openai-local: the server's URL (default: llama-server's)"),
    allow_remote: bool = typer.Option(False, "--allow-remote", help="openai-local: allow a server that is not on this machine"),
    parse_mode: ParseMode = typer.Option(ParseMode.fused, "--parse", help="how the request is read"),
    model_code: bool = typer.Option(True, "--model-code/--reference-code",
                                    help="let the model write each section's code (else: the reference code)"),
    yes: bool = typer.Option(False, "--yes", "-y", help="ask nothing: take the defaults (no budget: the cheapest trip; "
                                                       "no traveller count: one) and skip the confirmation"),
    json_out: bool = JsonOption,
    explain: bool = typer.Option(False, "--explain", help="also print each section's steps, code and who wrote it"),
    full: bool = typer.Option(False, "--full", help="show every entry of every day and every check"),
    out: Optional[Path] = typer.Option(None, "--out", help="write the outcome (plan, spec, provenance) as JSON to this file"),
    timeout: float = typer.Option(60.0, "--timeout", callback=check_seconds, help="solver time limit in seconds"),
    optimize: Optional[Optimize] = OptimizeOption,
    prefer: Optional[Prefer] = PreferOption,
    any_plan: bool = AnyOption,
    rules: Rules = RulesOption("timeline"),
    max_rounds: int = typer.Option(10, "--max-rounds", min=1, max=100, help="rounds of the repair dialogue when no plan exists"),
    save: Optional[Path] = typer.Option(None, "--save", help="keep the repair dialogue (when no plan exists) in this JSON "
                                                             "file, written after every round; go on with "
                                                             "`tripsmt repair --resume FILE`"),
    record: bool = typer.Option(False, "--record", help="write every model call as a stub transcript (models/stub/)"),
    export: Optional[str] = ExportOption,
    export_format: Optional[str] = ExportFormatOption,
    force: bool = ForceOption,
    unverified: bool = UnverifiedOption,
) -> None:
    """Plan a trip from a request in plain English, offline, and verify the plan.

    The request is read by a grounded extractor (the model is asked only what it cannot settle);
    missing details are asked for (or taken from defaults with --yes); the model writes each
    section's code under a grammar, in a sandbox, with the reference code as fallback; Z3 solves;
    the independent verifier checks the plan. When no plan exists, a repair dialogue proposes
    changes (in a terminal).

    \b
    Exit codes: 0 verified plan, 1 no plan exists, 2 bad input (or a detail missing without a
    terminal), 3 database problem, 4 solver undecided, 5 model problem, 6 plan failed
    verification, 7 you stopped at a question ('n' to "Plan this trip?", Ctrl-D), 70 internal
    error, 130 interrupted.
    """
    from tripsmt.cli.common import objective_of
    from tripsmt.cli.export import check_export, export_result
    from tripsmt.planner.files import write_json
    from tripsmt.planner.pipeline import read_request
    from tripsmt.planner.pipeline import plan_request
    from tripsmt.planner.repair.terminal import ask_line
    from tripsmt.planner.settle import Conversation, settle

    with reported_errors():
        objective = objective_of(prefer, any_plan, optimize)
        text = (read_request(query)).strip()
        if not text:
            from tripsmt.planner.errors import SpecError

            raise SpecError("the request is empty", hint='e.g. tripsmt plan "3 days from Chicago to Denver, March 3-5 2022, 2 people, $1,500"')
        choice = choose_db(db)
        inputs = [choice.path, model]
        for path, option in ((out, "--out"), (save, "--save")):
            if path is not None:
                from tripsmt.planner.files import check_output

                check_output(path, option, inputs)
        check_export(export, export_format, force, inputs, json_out, other=out)
        interactive = query != "-" and stdin_is_terminal() and not json_out
        # questions go where the person sees them: stdout when it is the terminal, else stderr
        asker = console if sys.stdout.isatty() else err_console
        talk = Conversation(ask=lambda q: ask_line(asker, f"[bold cyan]?[/] {escape(q)} "), say=asker.print) if interactive else None
        show = _Progress(quiet=json_out)
        be = None
        if backend != "none":
            from tripsmt.cli.model import backend_from_options

            be = backend_from_options(backend, model=model, record=record, url=url, allow_remote=allow_remote,
                                      quiet=json_out)

        def settle_here(request):
            show.pause()  # no spinner over the questions, and the time spent answering is not tripsmt's
            try:
                return settle(request, talk, yes=yes)
            finally:
                show.resume()

        try:
            outcome = plan_request(
                text, choice.path, backend=be, parse_mode=parse_mode.value, settle=settle_here,
                progress=show, timeout=timeout, prefer=objective, rules=rules.value, alternatives=objective != "any",
                write_code=model_code,
            )
        finally:  # an error or Ctrl-C: the spinner goes before the message is printed
            show.pause()
        show.done()
        result = outcome.result
        repaired = False
        if result.status in ("unsat", "unknown") and interactive:
            from tripsmt.planner.engine import run_program
            from tripsmt.planner.repair import repair_interactively
            from tripsmt.planner.travel.domain import TravelDomain

            domain = TravelDomain(choice.path, timeout=timeout, prefer=objective, rules=rules.value,
                                  alternatives=objective != "any")

            def resolve(spec):
                # the paper's code-modify step: only the sections whose steps the change touched are
                # written again (by the model), the others keep their code
                outcome.program = run_program(domain, spec, be if model_code else None, previous=outcome.program)
                return outcome.program.answer

            # the session shows the reasons, the menu and, at the end, the plan it found
            session = repair_interactively(result, choice.path, backend=be, max_rounds=max_rounds, resolve=resolve,
                                           save=save, rules=rules.value)
            if session.status == "interrupted":  # Ctrl-C in the dialogue ends as it does in `tripsmt repair`
                raise typer.Exit(int(ExitCode.INTERRUPTED))
            repaired = True
            if getattr(session, "result", None) is not None:
                outcome.program.answer = session.result
                outcome.spec = session.result.spec
        if out is not None:
            write_json(out, outcome.to_dict(), inputs=inputs)
        if export is not None:
            export_result(outcome.to_dict(), export, export_format, force, unverified, inputs)
        if json_out:
            print_json(outcome.to_dict())
        elif repaired:
            from tripsmt.planner.render import provenance_lines

            for line in provenance_lines(outcome):
                console.print(line)
        else:
            from tripsmt.planner.render import render_outcome

            console.print(render_outcome(outcome, full=full, explain=explain))
    raise typer.Exit(int(_exit_code(outcome)))


def _exit_code(outcome) -> ExitCode:
    status = outcome.status
    if status == "verified":
        return ExitCode.OK
    if status == "unsat":
        return ExitCode.NO_PLAN
    if status == "not verified":
        return ExitCode.UNVERIFIED
    return ExitCode.UNDECIDED


class _Progress:
    """One line per finished stage on stderr ("✓ parse 0.01 s"), the code stages summed into one
    line per section ("✓ code 0.95 s accommodations: the model's"), a spinner for what runs."""

    SECTION_STAGES = ("prompt", "generate", "check", "run")

    def __init__(self, quiet: bool):
        self.quiet = quiet
        self.status = None
        self.started = time.perf_counter()
        self.section: str | None = None
        self.section_seconds = 0.0
        self.tries = 0
        self.waited = 0.0
        self.paused_at = self.started

    def __call__(self, stage: str, detail: str, seconds: float | None) -> None:
        if self.quiet:
            return
        if seconds is None:
            if self.status is None:
                self.status = Status(err_console)
                self.status.start()
            self.status.update(f"{stage}: {detail}")
            return
        if stage in self.SECTION_STAGES and detail.startswith("section "):
            name = detail[len("section "):].split(" (")[0]
            if name != self.section:
                self.section, self.section_seconds, self.tries = name, 0.0, 0
            self.section_seconds += seconds
            self.tries += stage == "generate"
            if stage == "run":
                who = ("reference code" if detail.endswith("reference)")
                       else "forced (the grammar admits one program)" if detail.endswith("(forced)")
                       else "the model's code")
                if "(kept" in detail:
                    who += ", kept (its steps did not change)"
                if who == "reference code" and self.tries:
                    who += f" (the model's failed {self.tries}×)"
                self._line("code", self.section_seconds, f"{name}: {who}")
            return
        self._line(stage, seconds, detail)

    def _line(self, stage: str, seconds: float, detail: str) -> None:
        err_console.print(f"[green]✓[/] {stage:<11} {seconds:6.2f} s  [dim]{escape(detail)}[/]", highlight=False)

    def pause(self) -> None:
        if self.status is not None:
            self.status.stop()
            self.status = None
        self.paused_at = time.perf_counter()

    def resume(self) -> None:
        self.waited += time.perf_counter() - self.paused_at

    def done(self) -> None:
        self.pause()
        if not self.quiet:
            took = time.perf_counter() - self.started - self.waited
            err_console.print(f"[dim]total {took:.2f} s" + (" (not counting your answers)" if self.waited > 0.5 else "")
                              + "[/]", highlight=False)

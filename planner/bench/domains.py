"""``tripsmt bench domains``: the paper's Table 3 on our program engine.

For every scenario the domain's program runs through :func:`tripsmt.planner.engine.run_program`
(``input="reference"``: every section's reference code; ``"llm"``: a backend writes the sections,
with the engine's per-section fallback and cross-check) and the independent checker judges the
answer. Per domain:

* ``feasible``: scenarios that have a solution, according to the independent checker;
* ``delivered``: answers that are a plan or a proof of infeasibility (not unknown / an error);
* ``optimal``: answers the checker confirmed - a plan with the optimum, or a correct
  infeasibility with its reason (the paper counts those as correct);
* ``infeasible_proven``: of those, the confirmed infeasibility answers;
* ``model_sections`` / ``reference_sections``: who wrote the sections that ran;
* for ``llm`` also what the model decided: ``forced`` (sections whose grammar admits one program:
  no decision), ``chosen`` (sections it chose the code of) and ``chosen_right`` (of those, the
  ones whose effect is the reference's); ``own_program_right`` (programs the model chose in,
  every choice right and the answer confirmed by the checker - the figure to set beside the
  paper's), ``all_forced`` (programs with nothing to choose), ``model_failures`` (model programs
  the cross-check or the check rejected), and ``chance``: the same figures with the ``random``
  backend, when measured (:func:`run` with ``chance=True``).
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from tripsmt.planner.domains import get_domain
from tripsmt.planner.domains.base import INFEASIBLE
from tripsmt.planner.engine import CHOICE_KEYS
from tripsmt.planner.errors import TripsmtError

#: Table 3 of the paper, "Ours (GPT-4o)": delivery and optimal rate, percent (25 scenarios each)
PAPER = {"block": (100, 92), "task_allocation": (92, 92), "tsp": (100, 100), "warehouse": (84, 72)}
INPUTS = ("reference", "llm")


@dataclass
class ScenarioRun:
    domain: str
    index: int
    status: str  # the returned answer's status, or "error"
    passed: bool = False
    feasible: bool | None = None
    objective: float | None = None
    seconds: float = 0.0
    model_sections: int = 0
    reference_sections: int = 0
    all_model: bool = False
    model_failure: str | None = None
    choices: dict[str, int] = field(default_factory=lambda: dict.fromkeys(CHOICE_KEYS, 0))
    own_program_right: bool = False
    reason: str = ""  # the checker's line, or the error
    stages: dict[str, float] = field(default_factory=dict)  # the engine's seconds per stage

    @property
    def delivered(self) -> bool:
        return self.status in ("optimal", "feasible", INFEASIBLE)

    def to_dict(self) -> dict[str, Any]:
        return {"index": self.index, "status": self.status, "passed": self.passed, "feasible": self.feasible,
                "objective": self.objective, "seconds": round(self.seconds, 4),
                "model_sections": self.model_sections, "reference_sections": self.reference_sections,
                **self.choices, "own_program_right": self.own_program_right,
                "model_failure": self.model_failure, "reason": self.reason}


@dataclass
class DomainRow:
    domain: str
    runs: list[ScenarioRun] = field(default_factory=list)

    @property
    def n(self) -> int:
        return len(self.runs)

    def count(self, pred: Callable[[ScenarioRun], bool]) -> int:
        return sum(1 for r in self.runs if pred(r))

    def to_dict(self, input_kind: str) -> dict[str, Any]:
        seconds = [r.seconds for r in self.runs]
        delivered = self.count(lambda r: r.delivered)
        optimal = self.count(lambda r: r.passed)
        out = {
            "n": self.n,
            "feasible": self.count(lambda r: r.feasible is True),
            "delivered": delivered,
            "optimal": optimal,
            "infeasible_proven": self.count(lambda r: r.passed and r.status == INFEASIBLE),
            "delivery_rate": _rate(delivered, self.n),
            "optimal_rate": _rate(optimal, self.n),
            "seconds_per_scenario": round(statistics.fmean(seconds), 4) if seconds else None,
            "seconds_max": round(max(seconds), 4) if seconds else None,
            "model_sections": sum(r.model_sections for r in self.runs),
            "reference_sections": sum(r.reference_sections for r in self.runs),
            "errors": self.count(lambda r: r.status == "error"),
            "stage_seconds_per_scenario": {
                stage: round(sum(r.stages.get(stage, 0.0) for r in self.runs) / self.n, 4)
                for stage in dict.fromkeys(s for r in self.runs for s in r.stages)} if self.n else {},
            "input": input_kind,
        }
        if input_kind == "llm":
            out.update(self.choice_counts())
            out["model_failures"] = self.count(lambda r: r.model_failure is not None)
        if self.domain in PAPER:
            out["paper"] = {"delivery_rate": PAPER[self.domain][0] / 100, "optimal_rate": PAPER[self.domain][1] / 100,
                            "method": "Ours (GPT-4o), Table 3"}
        return out


    def choice_counts(self) -> dict[str, Any]:
        """What the model decided over the domain's scenarios (see the module docstring)."""
        totals = {key: sum(r.choices[key] for r in self.runs) for key in CHOICE_KEYS}
        return {**totals, "own_program_right": self.count(lambda r: r.own_program_right),
                "all_model": self.count(lambda r: r.all_model),
                "all_forced": self.count(lambda r: r.choices["chosen"] == 0 and r.choices["forced"] > 0),
                "has_choice": totals["chosen"] > 0}


def _rate(k: int, n: int) -> float | None:
    return round(k / n, 4) if n else None


@dataclass
class DomainsBench:
    input: str
    backend: str | None
    rows: list[DomainRow]
    seconds: float = 0.0
    #: the same run with the random backend (chance), when measured
    chance: DomainsBench | None = None

    def to_dict(self) -> dict[str, Any]:
        domains = {row.domain: row.to_dict(self.input) for row in self.rows}
        if self.chance is not None:
            for row in self.chance.rows:
                if row.domain in domains:
                    domains[row.domain]["chance"] = {**row.choice_counts(),
                                                     "model_failures": row.count(lambda r: r.model_failure is not None)}
        return {
            "input": self.input,
            "backend": self.backend,
            "domains": domains,
            "scenarios": {row.domain: [r.to_dict() for r in row.runs] for row in self.rows},
            "seconds": round(self.seconds, 3),
            "chance_seconds": round(self.chance.seconds, 3) if self.chance is not None else None,
        }

    def __rich__(self):
        from rich.console import Group
        from rich.table import Table
        from rich.text import Text

        llm = self.input == "llm"
        title = f"Table 3 on tripsmt - input: {self.input}" + (f", backend {self.backend}" if self.backend else "")
        table = Table(title=title)
        for col in ("domain", "n", "feasible", "delivered", "optimal", "infeasible proven", "paper delivery",
                    "paper optimal", "s / scenario"):
            table.add_column(col, justify="left" if col == "domain" else "right")
        if llm:
            for col in ("forced", "chosen", "chosen right", "own program right", "model failures"):
                table.add_column(col, justify="right")
            if self.chance is not None:
                for col in ("chance: chosen right", "chance: own program right"):
                    table.add_column(col, justify="right")
        chance = {row.domain: row for row in self.chance.rows} if self.chance is not None else {}
        for row in self.rows:
            d = row.to_dict(self.input)
            paper = PAPER.get(row.domain)
            cells = [row.domain, str(d["n"]), str(d["feasible"]), _pct(d["delivered"], d["n"]),
                     _pct(d["optimal"], d["n"]), str(d["infeasible_proven"]),
                     f"{paper[0]}%" if paper else "-", f"{paper[1]}%" if paper else "-",
                     f"{d['seconds_per_scenario']:.2f}" if d["seconds_per_scenario"] is not None else "-"]
            if llm:
                cells += [str(d["forced"]), str(d["chosen"]), str(d["chosen_right"]),
                          f"{d['own_program_right']}/{d['n']}" if d["has_choice"] else "no choice",
                          str(d["model_failures"])]
                if self.chance is not None:
                    c = chance[row.domain].choice_counts() if row.domain in chance else None
                    cells += [str(c["chosen_right"]) if c else "-",
                              (f"{c['own_program_right']}/{d['n']}" if c["has_choice"] else "no choice") if c else "-"]
            table.add_row(*cells)
        notes = [table]
        if not llm:
            notes.append(Text("input reference: every section is tripsmt's reference code, so this measures the "
                              "encoder and solver, not a language model; the paper's figures are GPT-4o writing "
                              "the code.", style="dim"))
        else:
            notes.append(Text("forced: sections whose grammar admits one program (no decision of the model's); "
                              "chosen right: chosen sections whose code did what the reference's does; own program "
                              "right: programs the model chose in, every choice right, the answer confirmed by the "
                              "checker - the figure to set beside the paper's (and beside chance's); 'optimal' "
                              "counts the answers delivered, the reference's where the model's program was wrong.",
                              style="dim"))
        failed = [(row.domain, r) for row in self.rows for r in row.runs if not r.passed]
        for domain, r in failed[:10]:
            notes.append(Text(f"{domain}[{r.index}]: {r.status}: {r.reason}", style="yellow"))
        notes.append(Text(f"{sum(row.n for row in self.rows)} scenarios in {self.seconds:.1f} s", style="dim"))
        return Group(*notes)


def _pct(k: int, n: int) -> str:
    return f"{k} ({100 * k / n:.0f}%)" if n else "0"


def run(
    scenarios: dict[str, list],
    *,
    input: str = "reference",
    backend=None,
    backend_name: str | None = None,
    domains: list[str] | None = None,
    limit: int | None = None,
    timeout: float = 60.0,
    progress: Callable[[ScenarioRun], None] | None = None,
    sandbox=None,
) -> DomainsBench:
    """Run every scenario of ``scenarios`` (domain → list) for the selected ``domains``."""
    from tripsmt.planner.engine import run_program

    if input not in INPUTS:
        from tripsmt.planner.errors import SpecError

        raise SpecError(f"--input {input!r} is not one of {', '.join(INPUTS)}")
    names = domains or list(scenarios)
    start = time.perf_counter()
    rows = []
    for name in names:
        domain = get_domain(name)
        row = DomainRow(name)
        for index, query in enumerate(scenarios.get(name, [])[: limit]):
            t0 = time.perf_counter()
            try:
                spec = domain.load(query)
                result = run_program(domain, spec, backend if input == "llm" else None, timeout=timeout,
                                     sandbox=sandbox)
            except TripsmtError as exc:
                run_ = ScenarioRun(name, index, "error", reason=exc.message, seconds=time.perf_counter() - t0)
            else:
                run_ = ScenarioRun(
                    name, index, result.answer.status, passed=result.check.passed, feasible=result.check.feasible,
                    objective=result.answer.objective, seconds=result.seconds,
                    model_sections=result.model_sections, reference_sections=result.reference_sections,
                    all_model=result.all_model, model_failure=result.model_failure, reason=result.check.reason,
                    stages=dict(result.stages), choices=result.choices(),
                    own_program_right=result.own_program_right)
            row.runs.append(run_)
            if progress:
                progress(run_)
        rows.append(row)
    return DomainsBench(input=input, backend=backend_name if input == "llm" else None, rows=rows,
                        seconds=time.perf_counter() - start)

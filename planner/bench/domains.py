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
* for ``llm`` also ``all_model`` (programs the model wrote entirely), ``all_model_optimal`` (of
  those, confirmed by the checker with no fallback - the figure to set beside the paper's) and
  ``model_failures`` (model answers the check or the cross-check rejected).
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from tripsmt.planner.domains import get_domain
from tripsmt.planner.domains.base import INFEASIBLE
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
    reason: str = ""  # the checker's line, or the error
    stages: dict[str, float] = field(default_factory=dict)  # the engine's seconds per stage

    @property
    def delivered(self) -> bool:
        return self.status in ("optimal", "feasible", INFEASIBLE)

    def to_dict(self) -> dict[str, Any]:
        return {"index": self.index, "status": self.status, "passed": self.passed, "feasible": self.feasible,
                "objective": self.objective, "seconds": round(self.seconds, 4),
                "model_sections": self.model_sections, "reference_sections": self.reference_sections,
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
            out["all_model"] = self.count(lambda r: r.all_model)
            out["all_model_optimal"] = self.count(lambda r: r.all_model and r.passed and not r.model_failure)
            out["model_failures"] = self.count(lambda r: r.model_failure is not None)
        if self.domain in PAPER:
            out["paper"] = {"delivery_rate": PAPER[self.domain][0] / 100, "optimal_rate": PAPER[self.domain][1] / 100,
                            "method": "Ours (GPT-4o), Table 3"}
        return out


def _rate(k: int, n: int) -> float | None:
    return round(k / n, 4) if n else None


@dataclass
class DomainsBench:
    input: str
    backend: str | None
    rows: list[DomainRow]
    seconds: float = 0.0

    def to_dict(self) -> dict[str, Any]:
        return {
            "input": self.input,
            "backend": self.backend,
            "domains": {row.domain: row.to_dict(self.input) for row in self.rows},
            "scenarios": {row.domain: [r.to_dict() for r in row.runs] for row in self.rows},
            "seconds": round(self.seconds, 3),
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
            for col in ("model sections", "reference sections", "all-model optimal", "model failures"):
                table.add_column(col, justify="right")
        for row in self.rows:
            d = row.to_dict(self.input)
            paper = PAPER.get(row.domain)
            cells = [row.domain, str(d["n"]), str(d["feasible"]), _pct(d["delivered"], d["n"]),
                     _pct(d["optimal"], d["n"]), str(d["infeasible_proven"]),
                     f"{paper[0]}%" if paper else "-", f"{paper[1]}%" if paper else "-",
                     f"{d['seconds_per_scenario']:.2f}" if d["seconds_per_scenario"] is not None else "-"]
            if llm:
                cells += [str(d["model_sections"]), str(d["reference_sections"]),
                          f"{d['all_model_optimal']}/{d['n']}", str(d["model_failures"])]
            table.add_row(*cells)
        notes = [table]
        if not llm:
            notes.append(Text("input reference: every section is tripsmt's reference code, so this measures the "
                              "encoder and solver, not a language model; the paper's figures are GPT-4o writing "
                              "the code.", style="dim"))
        else:
            notes.append(Text("all-model optimal: programs the model wrote entirely whose answer the independent "
                              "checker confirmed - the figure comparable to the paper's; 'optimal' includes "
                              "sections replaced by the reference.", style="dim"))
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
                    stages=dict(result.stages))
            row.runs.append(run_)
            if progress:
                progress(run_)
        rows.append(row)
    return DomainsBench(input=input, backend=backend_name if input == "llm" else None, rows=rows,
                        seconds=time.perf_counter() - start)

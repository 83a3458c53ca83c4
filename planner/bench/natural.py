"""``tripsmt bench travelplanner --input nl``: the whole pipeline on each query's own words.

Each query line carries TravelPlanner's structured fields (the gold spec) and ``query``, the text.
The planner reads only the text: the extractor (with the model's questions in ``fused`` mode),
the defaults a person would accept under ``--yes`` (no budget: the cheapest trip; no traveller
count: one), the model writing each section's code, the sandbox, Z3 and the verifier. The plan is
then scored against the **gold** spec, as TravelPlanner scores any planner, so a misread request
costs what it should. One process, one loaded model, queries in order (the model's context and
prefix cache are reused from one query to the next). Ctrl-C stops the query it lands in at once
(that query is not counted) and the result holds the queries before it, marked partial.

The result is a :class:`~tripsmt.planner.bench.travelplanner.BenchResult` with ``input="nl"``
and the extras of :class:`NaturalExtras`: how well the requests were read (per field and all
fields right, against the gold spec), seconds per stage and per request, and what the model
decided: per section and in all, the sections its grammar *forced* (one program: no decision),
those the model *chose*, and of those the ones *right* (their effect is the reference's). A
model's figures come with chance's beside them (:func:`chance_of`: the same queries with the
``random`` backend), under ``chance``.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tripsmt.planner.bench.timing import peak_rss_mb, percentile
from tripsmt.planner.engine import CHOICE_KEYS, count_choices
from tripsmt.planner.spec import TripSpec

INPUT_NL = "nl"


@dataclass
class NaturalExtras:
    """What only a natural-language run has."""

    parse_right: dict[str, list[bool]] = field(default_factory=dict)  # field -> per query
    all_fields_right: list[bool] = field(default_factory=list)
    stages: list[dict[str, float]] = field(default_factory=list)  # per query
    request_seconds: list[float] = field(default_factory=list)  # per query: text in -> verdict out
    #: per section name: forced / chosen / chosen_right / not_asked, over the queries' programs
    choices: dict[str, dict[str, int]] = field(default_factory=dict)
    own_programs_right: int = 0  # programs the model chose in and got right in every chosen section
    model_failures: list[str] = field(default_factory=list)
    backend: str = "none"
    parse_mode: str = "extractor"
    #: the same figures with the random backend (chance), when measured
    chance: dict[str, Any] | None = None

    def add_program(self, program) -> None:
        for s in program.sections:
            row = self.choices.setdefault(s.name, dict.fromkeys(CHOICE_KEYS, 0))
            for key, n in count_choices([s]).items():
                row[key] += n
        self.own_programs_right += program.own_program_right

    def choice_counts(self) -> dict[str, Any]:
        """``forced`` / ``chosen`` / ``chosen_right`` / ``not_asked`` in all and ``by_section``."""
        total = dict.fromkeys(CHOICE_KEYS, 0)
        for row in self.choices.values():
            for key, n in row.items():
                total[key] += n
        return {**total, "chosen_right_rate": round(total["chosen_right"] / total["chosen"], 4) if total["chosen"]
                else None, "own_programs_right": self.own_programs_right,
                "by_section": {name: dict(row) for name, row in self.choices.items()}}

    def to_dict(self) -> dict[str, Any]:
        n = len(self.all_fields_right)
        stage_names = sorted({k for s in self.stages for k in s})
        return {
            "backend": self.backend,
            "parse_mode": self.parse_mode,
            "parse_field_accuracy": {k: round(sum(v) / len(v), 4) for k, v in self.parse_right.items() if v},
            "parse_all_fields_right": round(sum(self.all_fields_right) / n, 4) if n else None,
            "request_p50_s": _round(percentile(self.request_seconds, 50)),
            "request_p95_s": _round(percentile(self.request_seconds, 95)),
            "request_mean_s": _round(sum(self.request_seconds) / n) if n else None,
            "stage_mean_s": {k: _round(sum(s.get(k, 0.0) for s in self.stages) / n) for k in stage_names} if n else {},
            **self.choice_counts(),
            "model_failures": len(self.model_failures),
            "model_failure_idx": list(self.model_failures),
            "chance": self.chance,
        }


def _round(x: float | None) -> float | None:
    return None if x is None else round(x, 3)


def run_natural(
    specs: list[TripSpec],
    db_path: str | Path,
    *,
    backend: Any,
    parse_mode: str = "fused",
    model_code: bool = True,
    timeout: float = 60.0,
    optimize: str | None = None,
    prefer: str | None = None,
    rules: str = "travelplanner",
    progress: Callable[[Any], None] | None = None,
    should_stop: Callable[[], bool] = lambda: False,
):
    """Plan every spec from its ``query`` text; score against the spec (see the module docstring)."""
    from tripsmt.planner.bench.parse import gold_fields, right
    from tripsmt.planner.bench.travelplanner import ERROR, INVALID, BenchResult, Solved
    from tripsmt.planner.db import schema
    from tripsmt.planner.errors import TripsmtError
    from tripsmt.planner.evaluate import evaluate
    from tripsmt.planner.extract.request import FIELDS
    from tripsmt.planner.pipeline import plan_request
    from tripsmt.planner.settle import settle

    conn = schema.connect(db_path)
    partial_flights = schema.read_meta(conn).get("partial_flights") == "1"
    conn.close()
    extras = NaturalExtras(parse_right={f: [] for f in FIELDS}, backend=getattr(backend, "name", "none"),
                           parse_mode=parse_mode if backend is not None else "extractor")
    start = time.perf_counter()
    solved: list[Solved] = []
    stopped = False
    for spec in specs:
        if should_stop():
            stopped = True
            break
        t0 = time.perf_counter()
        outcome = None
        try:
            if not spec.query:
                raise TripsmtError(f"query idx {spec.idx} has no 'query' text to read")
            outcome = plan_request(spec.query, db_path, backend=backend, parse_mode=parse_mode,
                                   settle=lambda r: settle(r, None, yes=True), timeout=timeout, optimize=optimize,
                                   prefer=prefer, rules=rules, alternatives=False, write_code=model_code)
            r = outcome.result
            s = Solved(spec.idx, r.status, r.plan, time.perf_counter() - t0, r.solve_seconds, r.core,
                       r.reason_unknown, dict(r.reasons), r.optimal, r.cost, r.travel_minutes, r.timeline)
        except KeyboardInterrupt:  # Ctrl-C stops the query it lands in: it is not counted
            stopped = True
            break
        except TripsmtError as exc:  # the text could not be read into a plannable spec
            s = Solved(spec.idx, INVALID, None, time.perf_counter() - t0, 0.0, [], exc.message)
        except Exception as exc:  # a bug: counted, never a plan
            s = Solved(spec.idx, ERROR, None, time.perf_counter() - t0, 0.0, [], f"{type(exc).__name__}: {exc}")
        solved.append(s)
        extras.request_seconds.append(s.seconds)
        request = outcome.request if outcome is not None else None
        if request is not None:
            gold = gold_fields(spec.to_dict())
            got = {n: request.fields[n].value for n in FIELDS}
            oks = {n: right(n, got[n], gold[n]) for n in FIELDS}
            for n, ok in oks.items():
                extras.parse_right[n].append(ok)
            extras.all_fields_right.append(all(oks.values()))
        else:
            for n in FIELDS:
                extras.parse_right[n].append(False)
            extras.all_fields_right.append(False)
        if outcome is not None and outcome.program is not None:
            extras.stages.append(dict(outcome.stages))
            program = outcome.program
            if program.model_failure:
                extras.model_failures.append(f"idx {spec.idx}: {program.model_failure}")
            extras.add_program(program)
        if progress:
            progress(s)
    wall = time.perf_counter() - start
    done = specs[: len(solved)]
    times = {s.idx: s.timeline for s in solved} if rules == "timeline" else None
    metrics = evaluate(done, {s.idx: s.plan for s in solved}, str(db_path), timeline=True, times=times)
    result = BenchResult(solved, metrics, str(db_path), partial_flights, 1, wall, peak_rss_mb(), INPUT_NL,
                         [s.idx for s in specs[len(solved):]], "SIGINT" if stopped else None, prefer=prefer,
                         rules=rules)
    result.extras = extras
    return result


def share(result) -> dict[str, Any]:
    """A natural-language run's model-share figures: the counts, the model failures, the final pass."""
    x = result.extras
    return {**x.choice_counts(), "model_failures": len(x.model_failures),
            "final_pass_rate": result.metrics.to_dict().get("final_pass_rate")}


def chance_of(specs: list[TripSpec], db_path: str | Path, *, model: str | None = None, seed: int | None = None,
              backend: Any = None, **kwargs: Any) -> dict[str, Any]:
    """The model's-share figures chance gets on ``specs``: the same run with the ``random``
    backend (the vocabulary of ``model``, else the bundled one's; ``backend`` replaces it)."""
    if backend is None:
        from tripsmt.planner.llm.chance import RandomBackend

        backend = RandomBackend(model, seed=seed)
    run = run_natural(specs, db_path, backend=backend, **kwargs)
    return {"backend": backend.name, "seed": getattr(backend, "seed", None), **share(run),
            "interrupted_by": run.interrupted}

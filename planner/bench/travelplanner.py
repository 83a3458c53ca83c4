"""``tripsmt bench travelplanner``: solve every spec of a query file, score the plans with the
independent verifier, and report TravelPlanner's metrics with solver timing and memory.

Every query ends in exactly one status: ``sat`` (a plan), ``unsat`` (proven: no plan, with the
labelled core and its reasons), ``unknown`` (the solver gave up in time), ``invalid`` (the spec
fails validation against the database: an unknown city, bad dates; never solved, never counted
as unsat) or ``error`` (the solve raised or its process died: a bug, counted, never a plan).
Queries are solved in worker processes (:mod:`tripsmt.planner.bench.workers`); SIGINT or SIGTERM
stops the run, and the result holds what was solved so far, marked partial.
"""

from __future__ import annotations

import time
import warnings
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tripsmt.planner.bench.timing import peak_rss_mb, percentile
from tripsmt.planner.bench.workers import run_tasks, stop_on_signals
from tripsmt.planner.errors import SpecError
from tripsmt.planner.rules import TIMELINE, TRAVELPLANNER
from tripsmt.planner.spec import TripSpec

#: a query whose solve raised (a bug or a broken database row): counted, never a plan
ERROR = "error"
#: a query whose spec fails validation: counted, never solved
INVALID = "invalid"
#: what the planner read: the structured fields given ("oracle spec")
INPUT_SPEC = "spec"
#: how each input is named for people
INPUT_LABELS = {INPUT_SPEC: "oracle spec (structured fields given)", "nl": "natural language"}


@dataclass
class Solved:
    idx: Any
    status: str
    plan: list[dict] | None
    seconds: float
    solve_seconds: float
    core: list[str] = field(default_factory=list)
    reason_unknown: str | None = None  # unknown: Z3's reason; error / invalid: what went wrong
    reasons: dict[str, str] = field(default_factory=dict)  # unsat: core label -> sentence
    optimal: bool | None = None  # with an objective: proven best under it
    cost: float | None = None  # the solver's price of the plan
    travel_minutes: int | None = None  # the plan's time on the way, as the encoder counts it
    timeline: dict | None = None  # the plan's times (tripsmt.planner.itinerary)


def _solve_one(args: tuple[dict, str, float | None, str | None, str | None, str]) -> Solved:
    from tripsmt.planner.solve import solve

    spec_dict, db_path, timeout, optimize, prefer, rules = args
    spec = TripSpec.from_dict(spec_dict)
    start = time.perf_counter()
    try:
        r = solve(spec, _db(db_path), timeout=timeout, optimize=optimize, prefer=prefer, rules=rules)
    except Exception as exc:  # one query's failure is its own result, not the whole run's
        return Solved(spec.idx, ERROR, None, time.perf_counter() - start, 0.0, [], f"{type(exc).__name__}: {exc}")
    return Solved(spec.idx, r.status, r.plan, r.seconds, r.solve_seconds, r.core, r.reason_unknown, dict(r.reasons),
                  r.optimal, r.cost, r.travel_minutes, r.timeline)


def _init_worker() -> None:
    import z3

    # the parent handles Ctrl-C; Z3 would otherwise catch SIGINT itself and answer "unknown"
    z3.set_param("ctrl_c", False)


def _crashed(task: tuple, exitcode: int | None) -> Solved:
    idx = task[0].get("idx")
    return Solved(idx, ERROR, None, 0.0, 0.0, [], f"the solver process died (exit code {exitcode})")


_DBS: dict[str, Any] = {}


def _db(path: str):
    """One cached TravelDB per worker process."""
    from tripsmt.planner.db.queries import TravelDB

    if path not in _DBS:
        _DBS[path] = TravelDB(path)
    return _DBS[path]


@dataclass
class BenchResult:
    solved: list[Solved]  # the queries finished (every query unless interrupted), in file order
    metrics: Any  # tripsmt.planner.evaluate.Metrics over the finished queries
    db: str
    partial_flights: bool
    jobs: int
    wall_seconds: float
    peak_rss_mb: float
    input: str = INPUT_SPEC
    not_run: list[Any] = field(default_factory=list)  # idx of queries an interrupt left unsolved
    interrupted: str | None = None  # the signal that stopped the run
    skipped_lines: list[tuple[str, str]] = field(default_factory=list)  # (where, why) left out of the file
    extras: Any = None  # input "nl": tripsmt.planner.bench.natural.NaturalExtras
    prefer: str | None = None  # the objective asked for (None: the default)
    rules: str = TRAVELPLANNER  # the rule set the solver planned under

    @property
    def partial(self) -> bool:
        return self.interrupted is not None

    def _with(self, status: str) -> list[Solved]:
        return [s for s in self.solved if s.status == status]

    def timing(self) -> dict[str, Any]:
        secs = [s.seconds for s in self.solved if s.status in ("sat", "unsat")]
        return {
            "solve_p50_s": _round(percentile(secs, 50)),
            "solve_p95_s": _round(percentile(secs, 95)),
            "solve_max_s": _round(max(secs) if secs else None),
            "solve_mean_s": _round(sum(secs) / len(secs) if secs else None),
            "timeouts": len(self._with("unknown")),
            "unsat": len(self._with("unsat")),
            "sat": len(self._with("sat")),
            "errors": len(self._with(ERROR)),
            "invalid": len(self._with(INVALID)),
            "proven_optimal": sum(1 for s in self.solved if s.optimal),  # with an objective
        }

    def to_dict(self) -> dict[str, Any]:
        out = dict(self.metrics.to_dict())
        out.update(self.timing())
        out.update(
            input=self.input,
            rules=self.rules,
            objective=self.prefer or "default (fastest; cheapest without a budget)",
            partial=self.partial,
            interrupted_by=self.interrupted,
            queries_done=len(self.solved),
            queries_not_run=len(self.not_run),
            peak_rss_mb=round(self.peak_rss_mb, 1),
            wall_s=round(self.wall_seconds, 2),
            jobs=self.jobs,
            db=self.db,
            sandbox="partial-flights sandbox" if self.partial_flights else "full database",
            unsat_idx=[s.idx for s in self._with("unsat")],
            unsat_reasons={
                str(s.idx): [{"label": c, "reason": s.reasons.get(c, c)} for c in s.core] for s in self._with("unsat")
            },
            unknown_idx=[s.idx for s in self._with("unknown")],
            error_idx={str(s.idx): s.reason_unknown for s in self._with(ERROR)},
            invalid_idx={str(s.idx): s.reason_unknown for s in self._with(INVALID)},
            skipped_lines=[{"where": w, "why": y} for w, y in self.skipped_lines],
        )
        if self.extras is not None:
            out.update(self.extras.to_dict())
        return out

    def __rich__(self):
        from rich.console import Group
        from rich.table import Table
        from rich.text import Text

        from tripsmt.planner.render import plural

        t = self.timing()
        table = Table("solver", "value", title="timing")
        for key in ("solve_p50_s", "solve_p95_s", "solve_max_s", "solve_mean_s"):
            table.add_row(key.replace("_s", " (s)").replace("_", " "), f"{t[key]}")
        table.add_row("sat / unsat / undecided", f"{t['sat']} / {t['unsat']} / {t['timeouts']}")
        if any(s.optimal is not None for s in self.solved):
            table.add_row("proven best (objective)", f"{t['proven_optimal']} of {t['sat']}")
        for status, label in ((INVALID, "invalid specs"), (ERROR, "errors")):
            bad = self._with(status)
            if bad:
                more = f" (idx {bad[0].idx}: {bad[0].reason_unknown}" + (" …)" if len(bad) > 1 else ")")
                table.add_row(Text(label, style="red"), Text(f"{len(bad)}{more}"))
        table.add_row("peak RSS (MB)", f"{self.peak_rss_mb:.0f}")
        table.add_row("wall time (s)", f"{self.wall_seconds:.1f} with {plural(self.jobs, 'job')}")
        note = "partial-flights sandbox" if self.partial_flights else "full database"
        parts: list[Any] = [self.metrics, table]
        if self.extras is not None:
            parts.append(_natural_table(self.extras.to_dict()))
        if self.skipped_lines:
            parts.append(Text(f"{plural(len(self.skipped_lines), 'line')} of the query file skipped "
                              f"(first: {self.skipped_lines[0][0]}: {self.skipped_lines[0][1]})", style="yellow"))
        if self.partial:
            parts.append(Text(
                f"PARTIAL: interrupted by {self.interrupted} after {plural(len(self.solved), 'query')}; "
                f"the metrics cover those, {plural(len(self.not_run), 'query')} not run", style="bold yellow"))
        parts.append(Text(f"input: {INPUT_LABELS.get(self.input, self.input)}; planned under "
                          f"{'tripsmt timeline' if self.rules == 'timeline' else 'TravelPlanner'} rules, objective "
                          f"{self.prefer or 'default'}; database: {self.db} ({note})", style="dim"))
        return Group(*parts)


def _natural_table(x: dict[str, Any]):
    """The natural-language run's own figures: reading, time per request and stage, and what the
    model decided (beside chance, when measured)."""
    from rich.console import Group
    from rich.table import Table

    table = Table("natural language", "value", title=f"from the request's words ({x['backend']}, {x['parse_mode']} parse)")
    table.add_row("all fields read right", f"{x['parse_all_fields_right']}")
    table.add_row("per field", ", ".join(f"{k} {v:.2f}" for k, v in x["parse_field_accuracy"].items()))
    table.add_row("request p50 / p95 / mean (s)", f"{x['request_p50_s']} / {x['request_p95_s']} / {x['request_mean_s']}")
    table.add_row("stage means (s)", ", ".join(f"{k} {v}" for k, v in x["stage_mean_s"].items()))
    table.add_row("model failures", f"{x['model_failures']} (the reference program's answer was delivered)")
    return Group(table, choices_table(x, x.get("chance"), "section", "by_section"))


def choices_table(model: dict[str, Any], chance: dict[str, Any] | None, what: str, key: str):
    """Forced / chosen / chosen-right per ``what`` (``model[key]``) and in all, the model's beside
    chance's: a forced section is no decision of the model's, a chosen one is right when its
    code did what the reference's does."""
    from rich.table import Table

    title = "what the model decided" + (" (chance: the random backend, same grammars)" if chance else "")
    table = Table(what, "forced", "chosen", "chosen right", *(["chance: right"] if chance else []), title=title)
    rows = [(name, row) for name, row in model[key].items()] + [("all", model)]
    for name, row in rows:
        cells = [name, str(row["forced"]), str(row["chosen"]), _right(row)]
        if chance:
            other = chance if name == "all" else chance[key].get(name)
            cells.append(_right(other) if other else "-")
        table.add_row(*cells)
    return table


def _right(row: dict[str, Any]) -> str:
    chosen = row["chosen"]
    return f"{row['chosen_right']} ({row['chosen_right'] / chosen:.0%})" if chosen else "-"


def _round(x: float | None) -> float | None:
    return None if x is None else round(x, 3)


def run(
    specs: list[TripSpec],
    db_path: str | Path,
    *,
    jobs: int = 1,
    timeout: float | None = 60.0,
    optimize: str | None = None,
    prefer: str | None = None,
    rules: str = TRAVELPLANNER,
    progress: Callable[[Solved], None] | None = None,
    input: str = INPUT_SPEC,
    skipped_lines: list[tuple[str, str]] | None = None,
) -> BenchResult:
    """Validate ``specs`` (with ``idx`` set: see :func:`tripsmt.planner.spec.numbered`) against
    the database, solve the valid ones in ``jobs`` processes, then score every plan with the
    verifier. SIGINT / SIGTERM stop the solving: the result is then partial (``interrupted``)."""
    from tripsmt.planner import solve as _preload  # noqa: F401  (loaded once, before the workers fork)
    from tripsmt.planner.db import schema
    from tripsmt.planner.evaluate import evaluate

    db_path = str(db_path)
    conn = schema.connect(db_path)
    try:
        partial_flights = schema.read_meta(conn).get("partial_flights") == "1"
        invalid = {i: reason for i, s in enumerate(specs) if (reason := _invalid(s, conn)) is not None}
    finally:
        conn.close()
    start = time.perf_counter()
    done: dict[int, Solved] = {}
    for i, reason in invalid.items():
        done[i] = Solved(specs[i].idx, INVALID, None, 0.0, 0.0, [], reason)
        if progress:
            progress(done[i])
    todo = [i for i in range(len(specs)) if i not in invalid]
    tasks = [(specs[i].to_dict(), db_path, timeout, optimize, prefer, rules) for i in todo]

    def arrived(k: int, solved: Solved) -> None:
        if progress:
            progress(solved)

    with stop_on_signals() as stop:
        results = run_tasks(_solve_one, tasks, jobs=jobs, on_result=arrived, on_crash=_crashed,
                            should_stop=stop, init=_init_worker)
        for k, solved in results.items():
            done[todo[k]] = solved
        wall = time.perf_counter() - start
        finished = sorted(done)
        solved_list = [done[i] for i in finished]
        # the official figures, and tripsmt's timeline checks beside them (the times a plan states
        # are checked too when it was planned under those rules)
        times = {s.idx: s.timeline for s in solved_list} if rules == TIMELINE else None
        metrics = evaluate([specs[i] for i in finished], {s.idx: s.plan for s in solved_list}, db_path,
                           timeline=True, times=times)
    not_run = [specs[i].idx for i in range(len(specs)) if i not in done]
    return BenchResult(solved_list, metrics, db_path, partial_flights, jobs, wall, peak_rss_mb(), input,
                       not_run, stop.signal, list(skipped_lines or []), prefer=prefer, rules=rules)


def _invalid(spec: TripSpec, conn) -> str | None:
    """Why the spec cannot be planned on this database, or None."""
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)  # odd trip lengths are planned anyway
            spec.validate(conn)
    except SpecError as exc:
        return exc.message
    return None


def plan_lines(result: BenchResult) -> list[dict[str, Any]]:
    """The leaderboard lines of a run: ``{"idx", "plan"}`` per finished query, then (when the run
    was interrupted) ``{"idx", "plan": null, "not_run": "interrupted by SIGINT"}`` per query left."""
    lines: list[dict[str, Any]] = [{"idx": s.idx, "plan": s.plan} for s in result.solved]
    lines += [{"idx": i, "plan": None, "not_run": f"interrupted by {result.interrupted}"} for i in result.not_run]
    return lines


def write_plans(result: BenchResult, path: str | Path, inputs: Iterable[Any] = ()) -> int:
    """Plans in TravelPlanner's leaderboard format, written atomically (never over one of
    ``inputs``); returns the lines written."""
    from tripsmt.planner.plan import save_plans

    return save_plans(path, plan_lines(result), inputs=inputs)

"""``tripsmt bench travelplanner``: solve every spec of a query file, score the plans with the
independent verifier, and report TravelPlanner's metrics with solver timing and memory."""

from __future__ import annotations

import json
import os
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

from tripsmt.planner.bench.timing import peak_rss_mb, percentile
from tripsmt.planner.spec import TripSpec

#: a query whose solve raised (a bug or a broken database row): counted, never a plan
ERROR = "error"


@dataclass
class Solved:
    idx: Any
    status: str
    plan: list[dict] | None
    seconds: float
    solve_seconds: float
    core: list[str] = field(default_factory=list)
    reason_unknown: str | None = None
    optimal: bool | None = None  # --optimize cost: proven cheapest


def _solve_one(args: tuple[dict, str, float | None, str | None]) -> Solved:
    from tripsmt.planner.db.queries import TravelDB
    from tripsmt.planner.solve import solve

    spec_dict, db_path, timeout, optimize = args
    spec = TripSpec.from_dict(spec_dict)
    start = time.perf_counter()
    try:
        r = solve(spec, _db(db_path), timeout=timeout, optimize=optimize)
    except Exception as exc:  # one query's failure is its own result, not the whole run's
        return Solved(spec.idx, ERROR, None, time.perf_counter() - start, 0.0, [], f"{type(exc).__name__}: {exc}")
    return Solved(spec.idx, r.status, r.plan, r.seconds, r.solve_seconds, r.core, r.reason_unknown, r.optimal)


_DBS: dict[str, Any] = {}


def _db(path: str):
    """One cached TravelDB per worker process."""
    from tripsmt.planner.db.queries import TravelDB

    if path not in _DBS:
        _DBS[path] = TravelDB(path)
    return _DBS[path]


@dataclass
class BenchResult:
    solved: list[Solved]
    metrics: Any  # tripsmt.planner.evaluate.Metrics
    db: str
    partial_flights: bool
    jobs: int
    wall_seconds: float
    peak_rss_mb: float

    def timing(self) -> dict[str, Any]:
        secs = [s.seconds for s in self.solved if s.status in ("sat", "unsat")]
        return {
            "solve_p50_s": _round(percentile(secs, 50)),
            "solve_p95_s": _round(percentile(secs, 95)),
            "solve_max_s": _round(max(secs) if secs else None),
            "solve_mean_s": _round(sum(secs) / len(secs) if secs else None),
            "timeouts": sum(1 for s in self.solved if s.status == "unknown"),
            "unsat": sum(1 for s in self.solved if s.status == "unsat"),
            "sat": sum(1 for s in self.solved if s.status == "sat"),
            "errors": sum(1 for s in self.solved if s.status == ERROR),
            "proven_optimal": sum(1 for s in self.solved if s.optimal),  # with --optimize cost
        }

    def to_dict(self) -> dict[str, Any]:
        out = dict(self.metrics.to_dict())
        out.update(self.timing())
        out.update(
            peak_rss_mb=round(self.peak_rss_mb, 1),
            wall_s=round(self.wall_seconds, 2),
            jobs=self.jobs,
            db=self.db,
            sandbox="partial-flights sandbox" if self.partial_flights else "full database",
            unsat_idx=[s.idx for s in self.solved if s.status == "unsat"],
            unknown_idx=[s.idx for s in self.solved if s.status == "unknown"],
            error_idx={str(s.idx): s.reason_unknown for s in self.solved if s.status == ERROR},
        )
        return out

    def __rich__(self):
        from rich.console import Group
        from rich.table import Table
        from rich.text import Text

        t = self.timing()
        table = Table("solver", "value", title="timing")
        for key in ("solve_p50_s", "solve_p95_s", "solve_max_s", "solve_mean_s"):
            table.add_row(key.replace("_s", " (s)").replace("_", " "), f"{t[key]}")
        table.add_row("sat / unsat / undecided", f"{t['sat']} / {t['unsat']} / {t['timeouts']}")
        if any(s.optimal is not None for s in self.solved):
            table.add_row("proven cheapest", f"{t['proven_optimal']} of {t['sat']}")
        if t["errors"]:
            first = next(s for s in self.solved if s.status == ERROR)
            table.add_row(Text("errors", style="red"), Text(f"{t['errors']} (idx {first.idx}: {first.reason_unknown})"))
        table.add_row("peak RSS (MB)", f"{self.peak_rss_mb:.0f}")
        table.add_row("wall time (s)", f"{self.wall_seconds:.1f} with {self.jobs} job(s)")
        note = "partial-flights sandbox" if self.partial_flights else "full database"
        return Group(self.metrics, table, Text(f"database: {self.db} ({note})", style="dim"))


def _round(x: float | None) -> float | None:
    return None if x is None else round(x, 3)


def run(
    specs: list[TripSpec],
    db_path: str | Path,
    *,
    jobs: int = 1,
    timeout: float | None = 60.0,
    optimize: str | None = None,
    progress: Callable[[Solved], None] | None = None,
) -> BenchResult:
    """Solve ``specs`` (in ``jobs`` processes), then evaluate the plans with the verifier."""
    from tripsmt.planner.db import schema
    from tripsmt.planner.evaluate import evaluate

    db_path = str(db_path)
    conn = schema.connect(db_path)
    partial = schema.read_meta(conn).get("partial_flights") == "1"
    conn.close()
    start = time.perf_counter()
    tasks = [(s.to_dict(), db_path, timeout, optimize) for s in specs]
    solved: list[Solved] = []
    if jobs <= 1:
        for task in tasks:
            solved.append(_solve_one(task))
            if progress:
                progress(solved[-1])
    else:
        with ProcessPoolExecutor(max_workers=jobs) as pool:
            for res in pool.map(_solve_one, tasks):
                solved.append(res)
                if progress:
                    progress(res)
    wall = time.perf_counter() - start
    plans = {s.idx: s.plan for s in solved}
    metrics = evaluate(specs, plans, db_path)
    return BenchResult(solved, metrics, db_path, partial, jobs, wall, peak_rss_mb())


def write_plans(result: BenchResult, path: str | Path) -> None:
    """Plans in TravelPlanner's leaderboard format: one ``{"idx", "plan"}`` per line."""
    with open(path, "w", encoding="utf-8") as fh:
        for s in result.solved:
            fh.write(json.dumps({"idx": s.idx, "plan": s.plan}, ensure_ascii=False) + "\n")


def default_jobs() -> int:
    return max(1, (os.cpu_count() or 1))

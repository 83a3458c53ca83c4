"""``tripsmt bench repair``: the paper's mimic users repair unsatisfiable requests (Tables 4 and 5).

For every query and every user: ``fixable`` - is there any fix that keeps the user's hard wish?
(decided by the solver over every relaxable wish and every candidate destination, so the ceiling
is known exactly) - and a full :class:`~tripsmt.planner.repair.dialogue.RepairSession` with a
:class:`~tripsmt.planner.repair.users.MimicUser` answering. A success is a plan the independent
verifier passed, reached within ``max_rounds`` rounds, that keeps the user's hard wish as it
was asked. Per user: ``success_rate``, ``fixable`` (shares of the queries), ``mean_rounds`` (over
the successes) and ``seconds_per_round`` (the machine's work, not the user's).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tripsmt.planner.spec import TripSpec


@dataclass
class Run:
    idx: Any
    user: str
    fixable: bool | None
    success: bool
    status: str
    rounds: int
    seconds: float
    changed: list[str] = field(default_factory=list)
    error: str | None = None

    def to_dict(self) -> dict[str, Any]:
        return {"idx": self.idx, "user": self.user, "fixable": self.fixable, "success": self.success,
                "status": self.status, "rounds": self.rounds, "seconds": round(self.seconds, 3),
                "changed": self.changed, "error": self.error}


@dataclass
class RepairBench:
    dataset: str
    db: str
    ablation: str
    max_rounds: int
    backend: str | None
    users: list[Any]  # UserType
    runs: list[Run]
    skipped: dict[str, str]  # idx -> why (already has a plan, invalid)
    queries: int
    wall_seconds: float
    input: str = "spec"
    partial_flights: bool = False

    def per_user(self) -> dict[str, dict[str, Any]]:
        out = {}
        n = self.queries
        for u in self.users:
            runs = [r for r in self.runs if r.user == u.name]
            ok = [r for r in runs if r.success]
            rounds = sum(r.rounds for r in runs)
            out[u.name] = {
                "success_rate": _pct(len(ok), n),
                "fixable": _pct(sum(1 for r in runs if r.fixable), n),
                "mean_rounds": round(sum(r.rounds for r in ok) / len(ok), 2) if ok else None,
                "seconds_per_round": round(sum(r.seconds for r in runs) / rounds, 3) if rounds else None,
                "successes": len(ok),
                "fixable_count": sum(1 for r in runs if r.fixable),
                "undecided_fixable": sum(1 for r in runs if r.fixable is None),
                "queries": n,
                "errors": sum(1 for r in runs if r.error),
            }
        return out

    def to_dict(self) -> dict[str, Any]:
        from tripsmt.planner.repair.users import PAPER

        users = self.per_user()
        rates = [u["success_rate"] for u in users.values() if u["success_rate"] is not None]
        return {
            "input": self.input,
            "dataset": self.dataset,
            "db": self.db,
            "sandbox": "partial-flights sandbox" if self.partial_flights else "full database",
            "ablation": self.ablation,
            "max_rounds": self.max_rounds,
            "backend": self.backend,
            "queries": self.queries,
            "users": users,
            "average_success_rate": round(sum(rates) / len(rates), 1) if rates else None,
            "paper": PAPER.get(self.dataset, {}).get(self.ablation),
            "skipped": self.skipped,
            "wall_s": round(self.wall_seconds, 2),
            "runs": [r.to_dict() for r in self.runs],
        }

    def __rich__(self):
        from rich.console import Group
        from rich.table import Table
        from rich.text import Text
        from tripsmt.planner.repair.users import PAPER

        users = self.per_user()
        paper = PAPER.get(self.dataset, {})
        title = (f"interactive plan repair, {self.dataset} ({self.queries} queries, ablation {self.ablation}, "
                 f"≤ {self.max_rounds} rounds, {'model ' + self.backend if self.backend else 'no model: rules + solver'})")
        table = Table(title=title)
        table.add_column("method")
        for u in self.users:
            table.add_column(u.title, justify="right")
        table.add_column("Average", justify="right")

        def row(name: str, values: list[float | None], style: str = "") -> None:
            vals = [v for v in values if v is not None]
            avg = sum(vals) / len(vals) if vals else None
            table.add_row(Text(name, style=style), *[_fmt(v) for v in values], _fmt(avg))

        row("tripsmt: success %", [users[u.name]["success_rate"] for u in self.users], "bold")
        row("tripsmt: fixable % (ceiling)", [users[u.name]["fixable"] for u in self.users])
        table.add_row("tripsmt: mean rounds", *[_fmt(users[u.name]["mean_rounds"]) for u in self.users], "")
        table.add_row("tripsmt: s / round", *[_fmt(users[u.name]["seconds_per_round"], 2) for u in self.users], "")
        names = {"none": "Ours", "no-reason": "No Reason", "no-feedback": "No Feedback", "no-solver": "No Solver",
                 "ours-20": "Ours-20"}
        for key in (self.ablation, "none") if self.ablation != "none" else ("none", "ours-20"):
            if key in paper:
                row(f"paper: {names[key]} %", [paper[key].get(u.name) for u in self.users], "dim")
        note = "partial-flights sandbox" if self.partial_flights else "full database"
        parts = [table, Text(f"input: oracle spec; database: {self.db} ({note}); wall {self.wall_seconds:.1f} s; "
                             "the paper's queries are 39 / 12, ours the dev subset", style="dim")]
        if self.skipped:
            parts.append(Text("skipped: " + "; ".join(f"idx {k}: {v}" for k, v in self.skipped.items()), style="yellow"))
        return Group(*parts)


def _pct(k: int, n: int) -> float | None:
    return round(100.0 * k / n, 1) if n else None


def _fmt(v: float | None, digits: int = 1) -> str:
    return "N/A" if v is None else f"{v:.{digits}f}"


def run(
    specs: list[TripSpec],
    db_path: str | Path,
    *,
    dataset: str,
    users: str | list[str] | None = None,
    max_rounds: int = 10,
    ablation: str = "none",
    backend: Any = None,
    backend_name: str | None = None,
    search_seconds: float = 60.0,
    progress: Callable[[Run], None] | None = None,
    rules: str = "travelplanner",
) -> RepairBench:
    from tripsmt.planner.db import schema
    from tripsmt.planner.db.queries import TravelDB
    from tripsmt.planner.errors import SpecError
    from tripsmt.planner.repair import groups as G
    from tripsmt.planner.repair.dialogue import RepairSession
    from tripsmt.planner.repair.suggest import FixSearch
    from tripsmt.planner.repair.users import MimicUser, user_types
    from tripsmt.planner.solve import solve_and_verify

    types = user_types(dataset, users)
    db = TravelDB(db_path)
    partial = schema.read_meta(db.conn).get("partial_flights") == "1"
    start = time.perf_counter()
    runs: list[Run] = []
    skipped: dict[str, str] = {}
    counted = 0
    for spec in specs:
        try:
            spec.validate(db.conn)
        except SpecError as exc:
            skipped[str(spec.idx)] = f"invalid spec: {exc.message}"
            continue
        first = solve_and_verify(spec, db_path, rules=rules)
        if first.status == "sat":
            skipped[str(spec.idx)] = "has a plan as asked" + ("" if first.verified else " (unverified)")
            continue
        counted += 1
        for u in types:
            locked = {u.hard} if u.hard else set()
            try:
                fixable = FixSearch(spec, db, locked=locked, seconds=search_seconds, rules=rules).fixable()
                io = MimicUser(u, spec, feedback=ablation != "no-feedback")
                session = RepairSession(spec, db_path, io=io, backend=backend, max_rounds=max_rounds,
                                        ablation=ablation, result=first, search_seconds=search_seconds, rules=rules)
                out = session.run()
                keeps = u.hard is None or G.keeps(spec, out.spec, u.hard)
                r = Run(spec.idx, u.name, fixable, out.solved and keeps, out.status, len(out.rounds), out.seconds,
                        out.changed)
            except Exception as exc:  # one run's failure is its own result, not the whole bench's
                r = Run(spec.idx, u.name, None, False, "error", 0, 0.0, error=f"{type(exc).__name__}: {exc}")
            runs.append(r)
            if progress:
                progress(r)
    return RepairBench(dataset, str(db_path), ablation, max_rounds, backend_name, types, runs, skipped, counted,
                       time.perf_counter() - start, partial_flights=partial)

"""``tripsmt bench annotated``: tripsmt's plan against the annotators' own plans.

TravelPlanner's training queries carry the plan an annotator wrote (``annotated_plan``), within
the budget. For each query tripsmt plans with the objective and rules asked for (by default the
default objective, TravelPlanner's rules - the annotators' rules), and both plans are measured
with one ruler, the independent verifier's (:mod:`tripsmt.planner.verify`): the cost as the
official budget check prices it, the time on the way as each flight's recorded elapsed time and
each drive's duration (:func:`tripsmt.planner.verify.timeline.travel_minutes`). The figures: on
how many queries tripsmt's plan spends no more time travelling, costs no more, and is worse on
both (which an objective proven optimal over a set holding the annotated plan cannot be).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tripsmt.planner.rules import TIMELINE, TRAVELPLANNER
from tripsmt.planner.spec import TripSpec


@dataclass
class Pair:
    """One query: tripsmt's plan and the annotated one, by the same ruler."""

    idx: Any
    status: str  # tripsmt's answer: "sat" | "unsat" | "unknown" | "error"
    verified: bool = False
    optimal: bool | None = None
    seconds: float = 0.0
    minutes: int | None = None  # tripsmt's plan
    cost: float | None = None
    their_minutes: int | None = None  # the annotated plan
    their_cost: float | None = None
    their_timeline: bool | None = None  # the annotated plan keeps tripsmt's timeline rules
    note: str = ""
    #: no plan under the timeline rules: the plan offered instead, TravelPlanner's rules admit it
    offered: bool = False

    @property
    def planned(self) -> bool:
        return self.status == "sat" and self.minutes is not None and self.cost is not None

    @property
    def no_slower(self) -> bool:
        return self.planned and self.their_minutes is not None and self.minutes <= self.their_minutes

    @property
    def no_dearer(self) -> bool:
        return self.planned and self.their_cost is not None and self.cost <= self.their_cost + 1e-6

    @property
    def worse_on_both(self) -> bool:
        return self.planned and not self.no_slower and not self.no_dearer

    def to_dict(self) -> dict[str, Any]:
        return {"idx": self.idx, "status": self.status, "verified": self.verified, "optimal": self.optimal,
                "seconds": round(self.seconds, 3), "travel_minutes": self.minutes, "cost": self.cost,
                "annotated_travel_minutes": self.their_minutes, "annotated_cost": self.their_cost,
                "annotated_keeps_timeline": self.their_timeline, "no_slower": self.no_slower,
                "no_dearer": self.no_dearer, "worse_on_both": self.worse_on_both, "note": self.note,
                "offered_under_travelplanner_rules": self.offered}


@dataclass
class Comparison:
    pairs: list[Pair]
    db: str
    rules: str
    prefer: str | None
    wall_seconds: float = 0.0
    input: str = "spec"
    skipped: list[Any] = field(default_factory=list)  # idx of queries without an annotated plan

    def figures(self) -> dict[str, Any]:
        n = len(self.pairs)
        return {
            "n": n,
            "planned": sum(p.planned for p in self.pairs),
            "offered_under_travelplanner_rules": sum(p.offered for p in self.pairs),
            "verified": sum(p.verified for p in self.pairs),
            "proven_optimal": sum(bool(p.optimal) for p in self.pairs),
            "no_slower": sum(p.no_slower for p in self.pairs),
            "no_dearer": sum(p.no_dearer for p in self.pairs),
            "worse_on_both": sum(p.worse_on_both for p in self.pairs),
            "faster": sum(p.planned and p.their_minutes is not None and p.minutes < p.their_minutes for p in self.pairs),
            "cheaper": sum(p.planned and p.their_cost is not None and p.cost < p.their_cost - 1e-6 for p in self.pairs),
            "annotated_keep_timeline": sum(bool(p.their_timeline) for p in self.pairs),
            "travel_hours": round(sum(p.minutes or 0 for p in self.pairs if p.planned) / 60, 1),
            "annotated_travel_hours": round(sum(p.their_minutes or 0 for p in self.pairs if p.planned) / 60, 1),
            "cost_total": round(sum(p.cost or 0 for p in self.pairs if p.planned), 2),
            "annotated_cost_total": round(sum(p.their_cost or 0 for p in self.pairs if p.planned), 2),
        }

    def to_dict(self) -> dict[str, Any]:
        out = self.figures()
        out.update(input="oracle spec (structured fields given)", rules=self.rules,
                   objective=self.prefer or "default (fastest; cheapest without a budget)", db=self.db,
                   wall_s=round(self.wall_seconds, 2), skipped_no_annotated_plan=self.skipped,
                   queries=[p.to_dict() for p in self.pairs])
        return out

    def __rich__(self):
        from rich.console import Group
        from rich.table import Table
        from rich.text import Text

        from tripsmt.planner.clock import duration_words
        from tripsmt.planner.render import money

        table = Table("idx", "tripsmt: time", "cost", "annotated: time", "cost", "",
                      title="tripsmt's plan against the annotated plan (the verifier's ruler)")
        for p in self.pairs:
            if not p.planned:
                table.add_row(str(p.idx), Text(p.status + (f" ({p.note})" if p.note else ""), style="yellow"), "",
                              duration_words(p.their_minutes or 0), money(p.their_cost), "")
                continue
            mark = "worse on both" if p.worse_on_both else ("" if p.no_slower and p.no_dearer else
                                                           "slower" if not p.no_slower else "dearer")
            mark += " (offered under TravelPlanner's rules)" if p.offered else ""
            table.add_row(str(p.idx), duration_words(p.minutes), money(p.cost), duration_words(p.their_minutes or 0),
                          money(p.their_cost), Text(mark, style="red" if mark else ""))
        f = self.figures()
        summary = Table("figure", "value", title="summary")
        summary.add_row("no more time travelling than the annotated plan", f"{f['no_slower']} of {f['n']}")
        summary.add_row("costs no more than the annotated plan", f"{f['no_dearer']} of {f['n']}")
        summary.add_row("worse on both", f"{f['worse_on_both']} of {f['n']}")
        summary.add_row("planned / verified / proven best", f"{f['planned']} / {f['verified']} / {f['proven_optimal']}")
        if f["offered_under_travelplanner_rules"]:
            summary.add_row("of them offered under TravelPlanner's rules (none under the timeline's)",
                            f"{f['offered_under_travelplanner_rules']}")
        summary.add_row("hours on the way: tripsmt / annotated", f"{f['travel_hours']} / {f['annotated_travel_hours']}")
        summary.add_row("annotated plans keeping the timeline rules", f"{f['annotated_keep_timeline']} of {f['n']}")
        rules = "tripsmt's timeline rules" if self.rules == "timeline" else "TravelPlanner's rules"
        return Group(table, summary, Text(f"input: oracle spec; planned under {rules}, objective "
                                          f"{self.prefer or 'default'}; database: {self.db}", style="dim"))


def run(specs: list[TripSpec], db_path: str | Path, *, prefer: str | None = None, rules: str = TRAVELPLANNER,
        timeout: float | None = 60.0, progress: Callable[[Pair], None] | None = None) -> Comparison:
    """Plan every spec that has an ``annotated_plan`` and compare the two plans."""
    from tripsmt.planner.db.queries import TravelDB
    from tripsmt.planner.solve import solve
    from tripsmt.planner.verify import DataView, verify
    from tripsmt.planner.verify.timeline import travel_minutes

    db_path = str(db_path)
    db, view = TravelDB(db_path), DataView(db_path)
    start = time.perf_counter()
    pairs, skipped = [], []
    for spec in specs:
        theirs = spec.extra.get("annotated_plan")
        if not isinstance(theirs, list) or not theirs:
            skipped.append(spec.idx)
            continue
        their_verdict = verify(spec, theirs, view, rules="timeline")
        pair = Pair(spec.idx, "error", their_minutes=travel_minutes(spec, theirs, view),
                    their_cost=their_verdict.total_cost, their_timeline=their_verdict.timeline_passed)
        t0 = time.perf_counter()
        try:
            r = solve(spec, db, prefer=prefer, rules=rules, timeout=timeout)
        except Exception as exc:  # one query's failure is its own result
            pair.note = f"{type(exc).__name__}: {exc}"
        else:
            pair.status, pair.optimal = r.status, r.optimal
            if r.status == "sat":
                v = verify(spec, r.plan, view, rules=rules, times=r.timeline if rules == "timeline" else None)
                pair.verified, pair.cost, pair.minutes = v.passed, v.total_cost, travel_minutes(spec, r.plan, view)
            elif r.status == "unsat" and rules == TIMELINE:
                # what tripsmt offers then: the plan TravelPlanner's rules admit, with its reason
                r = solve(spec, db, prefer=prefer, rules=TRAVELPLANNER, timeout=timeout)
                if r.status == "sat":
                    v = verify(spec, r.plan, view)
                    pair.status, pair.optimal, pair.offered = r.status, r.optimal, True
                    pair.verified, pair.cost, pair.minutes = v.passed, v.total_cost, travel_minutes(spec, r.plan, view)
                    pair.note = "offered under TravelPlanner's rules"
                else:
                    pair.note = "no plan under either rules"
            elif r.status == "unsat":
                pair.note = "no plan under these rules"
        pair.seconds = time.perf_counter() - t0
        pairs.append(pair)
        if progress:
            progress(pair)
    return Comparison(pairs, db_path, rules, prefer, time.perf_counter() - start, skipped=skipped)

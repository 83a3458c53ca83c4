"""TravelPlanner's metrics over a query set, from :func:`tripsmt.planner.verify.verify` verdicts.

* **Delivery rate**: plans delivered (a non-empty list of day records) / queries.
* **Commonsense micro**: passed commonsense checks / (applicable commonsense checks per query,
  summed over the query set: 8 x n for TravelPlanner). An undelivered plan passes none.
* **Commonsense macro**: plans passing every commonsense check / n.
* **Hard micro**: passed hard checks / (per query: 1 budget + 1 per local constraint present,
  summed: 420 for the 180 validation queries). Only plans whose hard checks were evaluated
  (complete information and within sandbox pass) contribute passes.
* **Hard macro**: plans whose hard checks were evaluated and all pass / n.
* **Final pass rate**: plans passing every commonsense and every hard check / n.

Rates are fractions in [0, 1] (None for an empty query set); every rate comes with its counts.
Plans are matched to queries by ``idx`` (the official script matches by line position; the
leaderboard files carry the idx, so the two agree on well-formed files).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

from rich.console import Group
from rich.table import Table
from rich.text import Text

from tripsmt.planner.verify import DataView, Verdict, applicable_commonsense, applicable_hard, verify
from tripsmt.planner.verify.dataview import as_dataview

METRIC_KEYS = (
    "delivery_rate",
    "commonsense_micro",
    "commonsense_macro",
    "hard_micro",
    "hard_macro",
    "final_pass_rate",
)
LABELS = {
    "delivery_rate": "Delivery rate",
    "commonsense_micro": "Commonsense pass rate (micro)",
    "commonsense_macro": "Commonsense pass rate (macro)",
    "hard_micro": "Hard constraint pass rate (micro)",
    "hard_macro": "Hard constraint pass rate (macro)",
    "final_pass_rate": "Final pass rate",
}
SHORT = {
    "delivery_rate": "Delivery",
    "commonsense_micro": "CS micro",
    "commonsense_macro": "CS macro",
    "hard_micro": "Hard micro",
    "hard_macro": "Hard macro",
    "final_pass_rate": "Final",
}
BREAKDOWNS = ("level", "days")


@dataclass
class Counts:
    """The counts behind the six rates, for a query set or a group of it."""

    n: int = 0
    delivered: int = 0
    commonsense_passed: int = 0
    commonsense_total: int = 0
    commonsense_plans: int = 0
    hard_passed: int = 0
    hard_total: int = 0
    hard_plans: int = 0
    final: int = 0
    #: with the timeline checks run: delivered plans passing them, and passing them and every official check
    timeline_plans: int = 0
    final_timeline: int = 0

    def add(self, v: Verdict, view: DataView | None = None) -> None:
        spec = v.spec
        self.n += 1
        self.commonsense_total += len(applicable_commonsense(spec, view))
        self.hard_total += len(applicable_hard(spec, view))
        if not v.delivered:
            return
        self.delivered += 1
        self.commonsense_passed += sum(1 for r in v.commonsense.values() if r.passed)
        if v.hard_evaluated:
            self.hard_passed += sum(1 for r in v.hard.values() if r.passed)
        self.commonsense_plans += int(v.commonsense_passed)
        self.hard_plans += int(v.hard_passed)
        self.final += int(v.official_passed)
        if v.timeline:
            self.timeline_plans += int(v.timeline_passed)
            self.final_timeline += int(v.passed)

    # (numerator, denominator) of each rate
    def fractions(self) -> dict[str, tuple[int, int]]:
        return {
            "delivery_rate": (self.delivered, self.n),
            "commonsense_micro": (self.commonsense_passed, self.commonsense_total),
            "commonsense_macro": (self.commonsense_plans, self.n),
            "hard_micro": (self.hard_passed, self.hard_total),
            "hard_macro": (self.hard_plans, self.n),
            "final_pass_rate": (self.final, self.n),
        }

    def rates(self) -> dict[str, float | None]:
        return {k: (a / b if b else None) for k, (a, b) in self.fractions().items()}

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"n": self.n, "delivered": self.delivered}
        out.update(self.rates())
        out["counts"] = {k: {"passed": a, "total": b} for k, (a, b) in self.fractions().items()}
        return out


@dataclass
class Metrics:
    """The result of :func:`evaluate`: overall counts, breakdowns, and every verdict."""

    overall: Counts
    verdicts: list[Verdict]
    groups: dict[str, dict[str, Counts]] = field(default_factory=dict)
    unmatched_plans: list[int] = field(default_factory=list)
    timeline: bool = False  # the timeline checks were run beside the official ones

    def timeline_figures(self) -> dict[str, Any]:
        """tripsmt's timeline rules beside the official figures: plans whose days fit in a day,
        and plans passing every official check and those too (fractions of n, with counts)."""
        c = self.overall
        return {
            "timeline_pass_rate": c.timeline_plans / c.n if c.n else None,
            "final_pass_rate_with_timeline": c.final_timeline / c.n if c.n else None,
            "timeline_counts": {"timeline_pass": {"passed": c.timeline_plans, "total": c.n},
                                "final_with_timeline": {"passed": c.final_timeline, "total": c.n}},
            "timeline_failures": {str(v.idx): {k: r.reason for k, r in v.timeline.items() if r.status == "fail"}
                                  for v in self.verdicts if v.timeline and not v.timeline_passed},
        }

    def to_dict(self) -> dict[str, Any]:
        """``n``, ``delivered``, the six rates (fractions), ``counts``, ``by`` when grouped, and
        the timeline figures when those checks ran."""
        out = self.overall.to_dict()
        if self.timeline:
            out.update(self.timeline_figures())
        if self.groups:
            out["by"] = {key: {g: c.to_dict() for g, c in groups.items()} for key, groups in self.groups.items()}
        if self.unmatched_plans:
            out["unmatched_plans"] = self.unmatched_plans
        return out

    def per_plan(self) -> list[dict[str, Any]]:
        return [v.to_dict() for v in self.verdicts]

    def __rich__(self) -> Group:
        parts: list[Any] = [metrics_table(self.overall, "TravelPlanner metrics")]
        if self.timeline:
            c = self.overall
            table = Table(title="tripsmt's timeline rules (beside the official figures)")
            table.add_column("Metric")
            table.add_column("Rate", justify="right")
            table.add_column("Count", justify="right")
            for label, k in (("Days that fit in a day (timeline checks pass)", c.timeline_plans),
                             ("Final pass rate with the timeline checks", c.final_timeline)):
                table.add_row(label, _pct(k / c.n if c.n else None), f"{k}/{c.n}")
            parts.append(table)
        for key, groups in self.groups.items():
            parts.append(breakdown_table(key, groups))
        if self.unmatched_plans:
            shown = ", ".join(map(str, self.unmatched_plans[:10]))
            parts.append(Text(f"{len(self.unmatched_plans)} plan(s) match no query (idx {shown})", style="yellow"))
        return Group(*parts)


def _pct(rate: float | None) -> str:
    return "-" if rate is None else f"{rate * 100:.1f}%"


def metrics_table(c: Counts, title: str) -> Table:
    table = Table(title=title)
    table.add_column("Metric")
    table.add_column("Rate", justify="right")
    table.add_column("Count", justify="right")
    rates = c.rates()
    for key, (a, b) in c.fractions().items():
        table.add_row(LABELS[key], _pct(rates[key]), f"{a}/{b}")
    return table


def breakdown_table(key: str, groups: dict[str, Counts]) -> Table:
    table = Table(title=f"By {key}")
    table.add_column(key)
    table.add_column("n", justify="right")
    for k in METRIC_KEYS:
        table.add_column(SHORT[k], justify="right")
    for name, c in groups.items():
        rates = c.rates()
        table.add_row(name, str(c.n), *(_pct(rates[k]) for k in METRIC_KEYS))
    return table


def _group_value(spec: Any, key: str) -> str:
    value = getattr(spec, key, None)
    return "unknown" if value is None else str(value)


def _order(key: str, names: Iterable[str]) -> list[str]:
    rank = {"easy": 0, "medium": 1, "hard": 2}
    return sorted(names, key=lambda s: (rank.get(s, 9), int(s) if s.isdigit() else 0, s))


def evaluate(
    specs: Iterable[Any],
    plans: Mapping[int, Any] | Iterable[Any],
    db: Any,
    *,
    by: Iterable[str] = (),
    timeline: bool = False,
    times: Mapping[int, Any] | None = None,
) -> Metrics:
    """Score ``plans`` against ``specs`` (TripSpecs with ``idx``) on the database ``db``.

    ``plans`` maps idx -> plan (a list of day records, a :class:`~tripsmt.planner.plan.Plan`, None, or
    anything); an iterable of Plans with ``idx`` works too. A query with no plan is undelivered.
    ``by`` names breakdowns: ``"level"`` and/or ``"days"``. ``timeline`` runs tripsmt's timeline
    checks too (``times``: idx -> the times a plan states), reported beside the official figures,
    which they never change.
    """
    view = as_dataview(db)
    if not isinstance(plans, Mapping):
        plans = {p.idx: p for p in plans}
    by = [b for b in by]
    for b in by:
        if b not in BREAKDOWNS:
            raise ValueError(f"unknown breakdown {b!r}: use {', '.join(BREAKDOWNS)}")
    overall = Counts()
    groups: dict[str, dict[str, Counts]] = {b: {} for b in by}
    verdicts: list[Verdict] = []
    seen: set[Any] = set()
    for position, spec in enumerate(specs, 1):
        idx = spec.idx if spec.idx is not None else position
        seen.add(idx)
        verdict = verify(spec, plans.get(idx), view, idx=idx, rules="timeline" if timeline else "travelplanner",
                         times=(times or {}).get(idx))
        verdicts.append(verdict)
        overall.add(verdict, view)
        for b in by:
            groups[b].setdefault(_group_value(spec, b), Counts()).add(verdict, view)
    groups = {b: {g: groups[b][g] for g in _order(b, groups[b])} for b in by}
    unmatched = sorted((i for i in plans if i not in seen), key=lambda x: (str(type(x)), x))
    return Metrics(overall, verdicts, groups, unmatched, timeline)

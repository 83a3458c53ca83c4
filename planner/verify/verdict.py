"""What the verifier returns: one :class:`CheckResult` per check, the costs, and a rich view."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from rich.console import Group
from rich.table import Table
from rich.text import Text

#: The commonsense checks, with TravelPlanner's names (its code spells the first one
#: ``is_reasonalbe_visiting_city``; the name here is the one its score tables use).
COMMONSENSE = (
    "is_reasonable_visiting_city",
    "is_valid_restaurants",
    "is_valid_attractions",
    "is_valid_accommodation",
    "is_valid_transportation",
    "is_valid_information_in_current_city",
    "is_valid_information_in_sandbox",
    "is_not_absent",
)
#: The hard checks of TravelPlanner.
HARD = ("valid_cost", "valid_room_rule", "valid_cuisine", "valid_room_type", "valid_transportation")
#: The extra hard checks of UnsatChristmas plans.
UNSATCHRISTMAS_HARD = ("valid_flight_rule", "valid_airlines", "valid_attraction_category")

#: The names TravelPlanner's paper uses in its tables.
PAPER_NAMES = {
    "is_reasonable_visiting_city": "Reasonable City Route",
    "is_valid_restaurants": "Diverse Restaurants",
    "is_valid_attractions": "Diverse Attractions",
    "is_valid_accommodation": "Minimum Nights Stay",
    "is_valid_transportation": "Non-conf. Transportation",
    "is_valid_information_in_current_city": "Within Current City",
    "is_valid_information_in_sandbox": "Within Sandbox",
    "is_not_absent": "Complete Information",
    "valid_cost": "Budget",
    "valid_room_rule": "Room Rule",
    "valid_cuisine": "Cuisine",
    "valid_room_type": "Room Type",
    "valid_transportation": "Transportation",
    "valid_flight_rule": "Flight Rule",
    "valid_airlines": "Airlines",
    "valid_attraction_category": "Attraction Category",
    # tripsmt's timeline rules (not TravelPlanner's)
    "valid_daily_driving": "Daily Driving",
    "valid_day_times": "Days in Time",
    "valid_stated_times": "Stated Times",
}

PASS, FAIL, NA = "pass", "fail", "n/a"


@dataclass(frozen=True)
class CheckResult:
    """``status`` is ``"pass"``, ``"fail"`` or ``"n/a"``; ``reason`` says why (empty on a plain
    pass). ``notes`` are observations that do not change the status: places where the official
    scorer is laxer than the rule it stands for (a careful planner avoids them)."""

    status: str
    reason: str = ""
    notes: tuple[str, ...] = ()

    @property
    def passed(self) -> bool:
        return self.status == PASS

    @property
    def ok(self) -> bool:
        """Passed or not applicable."""
        return self.status != FAIL

    def as_bool(self) -> bool | None:
        """``True`` / ``False`` / ``None`` (not applicable), as the per-plan JSON writes it."""
        return None if self.status == NA else self.status == PASS


def ok(*notes: str) -> CheckResult:
    return CheckResult(PASS, "", tuple(n for n in notes if n))


def fail(reason: str, *notes: str) -> CheckResult:
    return CheckResult(FAIL, reason, tuple(n for n in notes if n))


def na(reason: str) -> CheckResult:
    return CheckResult(NA, reason)


@dataclass(frozen=True)
class CostLine:
    """One priced entry of the plan: ``amount`` is None when the cost cannot be known."""

    day: int
    item: str
    text: str
    amount: float | None
    detail: str = ""


@dataclass
class Verdict:
    """The result of :func:`tripsmt.planner.verify.verify` for one plan."""

    spec: Any
    records: Any
    dataset: str  # "travelplanner" | "unsatchristmas"
    delivered: bool
    commonsense: dict[str, CheckResult]
    hard: dict[str, CheckResult]
    hard_evaluated: bool
    costs: list[CostLine] = field(default_factory=list)
    idx: int | None = None
    #: the rule set checked: "travelplanner" (TravelPlanner's checks only) or "timeline" (and
    #: tripsmt's timeline checks, :mod:`tripsmt.planner.verify.timeline`)
    rules: str = "travelplanner"
    timeline: dict[str, CheckResult] = field(default_factory=dict)

    # --------------------------------------------------------------- summary
    @property
    def total_cost(self) -> float | None:
        """The plan's cost as the budget check counts it (None when some cost is unknown)."""
        if any(c.amount is None for c in self.costs):
            return None
        return float(sum(c.amount for c in self.costs))  # type: ignore[misc]

    @property
    def budget(self) -> float | None:
        return None if self.spec.budget is None else float(self.spec.budget)

    @property
    def commonsense_passed(self) -> bool:
        return self.delivered and all(r.ok for r in self.commonsense.values())

    @property
    def hard_passed(self) -> bool:
        return self.hard_evaluated and all(r.ok for r in self.hard.values())

    @property
    def timeline_passed(self) -> bool:
        """Every timeline check passes or does not apply (True when none was run)."""
        return all(r.ok for r in self.timeline.values())

    @property
    def official_passed(self) -> bool:
        """Every commonsense and every hard check passes (or does not apply): TravelPlanner's final pass."""
        return self.commonsense_passed and self.hard_passed

    @property
    def passed(self) -> bool:
        """Every commonsense and every hard check passes (or does not apply), and under the
        timeline rules every timeline check: "verified"."""
        return self.official_passed and self.timeline_passed

    @property
    def checks(self) -> dict[str, CheckResult]:
        """Every check run: commonsense, hard, and the timeline's when they were."""
        return {**self.commonsense, **self.hard, **self.timeline}

    @property
    def failed(self) -> dict[str, CheckResult]:
        return {k: r for k, r in self.checks.items() if r.status == FAIL}

    @property
    def reason(self) -> str:
        """Why the plan is not verified, in one line (the failed checks); "" when it is."""
        if not self.delivered:
            return "no plan was delivered"
        return "; ".join(f"{PAPER_NAMES.get(k, k)}: {r.reason}" for k, r in self.failed.items())

    def reasons(self) -> dict[str, str]:
        """Why each failing check fails."""
        return {k: r.reason for k, r in self.checks.items() if r.status == FAIL}

    def to_dict(self) -> dict[str, Any]:
        """The per-plan record of ``tripsmt eval --per-plan``."""
        total = self.total_cost
        return {
            "idx": self.idx if self.idx is not None else getattr(self.spec, "idx", None),
            "delivered": self.delivered,
            "hard_evaluated": self.hard_evaluated,
            "passed": self.passed,
            "commonsense": {k: r.as_bool() for k, r in self.commonsense.items()},
            "hard": {k: r.as_bool() for k, r in self.hard.items()},
            "reasons": self.reasons(),
            "notes": {k: list(r.notes) for k, r in self.checks.items() if r.notes},
            "total_cost": total,
            "budget": self.spec.budget,
            **({"rules": self.rules, "timeline": {k: r.as_bool() for k, r in self.timeline.items()}}
               if self.timeline else {}),
        }

    # ------------------------------------------------------------------ rich
    def __rich__(self) -> Group:
        parts: list[Any] = [self._title()]
        if self.delivered:
            parts.append(self._plan_table())
        else:
            parts.append(Text("no plan was delivered (or it is not a list of day records)", style="red"))
        parts.append(self._checks_table())
        if self.passed:
            parts.append(Text("VERIFIED: every commonsense and hard check passes", style="bold green"))
        else:
            n = len(self.failed)
            parts.append(Text(f"NOT VERIFIED: {n} check{'s' if n != 1 else ''} fail", style="bold red"))
        return Group(*parts)

    def _title(self) -> Text:
        s = self.spec
        dest = ", ".join(s.dest) if isinstance(s.dest, list) else s.dest
        idx = self.idx if self.idx is not None else getattr(s, "idx", None)
        head = f"Plan {idx}: " if idx is not None else "Plan: "
        people = f"{s.people_number} " + ("person" if s.people_number == 1 else "people")
        return Text(
            f"{head}{s.org} → {dest}, {s.days} days, {people}, budget {_money(s.budget)} ({self.dataset})",
            style="bold",
        )

    def _plan_table(self) -> Table:
        table = Table(show_lines=False, expand=False)
        table.add_column("Day", justify="right")
        table.add_column("City")
        table.add_column("Item")
        table.add_column("Entry", overflow="fold")
        table.add_column("Cost", justify="right")
        costs: dict[tuple[int, str], list[CostLine]] = {}
        for c in self.costs:
            costs.setdefault((c.day, c.item), []).append(c)
        for i, day in enumerate(self.records, 1):
            if not isinstance(day, dict):
                table.add_row(str(i), "", "", Text(f"not a day record: {day!r}", style="red"), "")
                continue
            city = str(day.get("current_city", "?"))
            first = True
            for item in ("transportation", "breakfast", "attraction", "lunch", "dinner", "accommodation"):
                value = day.get(item, None)
                if value is None and item not in day:
                    entry = Text("(missing)", style="red")
                elif value in ("-", "", None):
                    entry = Text("-", style="dim")
                else:
                    entry = Text(str(value))
                lines = costs.get((i, item), [])
                cost = Text("")
                if lines:
                    amounts = [c.amount for c in lines]
                    if any(a is None for a in amounts):
                        cost = Text("?", style="red")
                    else:
                        cost = Text(_money(sum(amounts)))  # type: ignore[arg-type]
                    details = "; ".join(c.detail for c in lines if c.detail)
                    if details:
                        entry.append(f"  [{details}]", style="yellow")
                table.add_row(str(i) if first else "", city if first else "", item, entry, cost)
                first = False
            table.add_section()
        total = self.total_cost
        if total is None:
            table.add_row("", "", "total", Text("some costs are unknown", style="red"), Text("?", style="red"))
        else:
            style = "green" if self.budget is None or total <= self.budget else "red"
            table.add_row(
                "", "", Text("total", style="bold"), Text(f"budget {_money(self.budget)}"),
                Text(_money(total), style=f"bold {style}"),
            )
        return table

    def _checks_table(self) -> Table:
        table = Table(show_lines=False)
        table.add_column("Check")
        table.add_column("Status")
        table.add_column("Reason", overflow="fold")
        for group, results in (("commonsense", self.commonsense), ("hard", self.hard), ("timeline", self.timeline)):
            for name, r in results.items():
                label = f"{PAPER_NAMES.get(name, name)} ({name})"
                if r.status == PASS:
                    status, style = Text("pass", style="green"), ""
                elif r.status == FAIL:
                    status, style = Text("FAIL", style="bold red"), "red"
                else:
                    status, style = Text("n/a", style="dim"), "dim"
                reason = Text(r.reason, style=style)
                for note in r.notes:
                    reason.append(("\n" if reason.plain else "") + f"note: {note}", style="yellow")
                table.add_row(label, status, reason)
            if group != "timeline" and results:
                table.add_section()
        if self.delivered and not self.hard_evaluated:
            table.caption = "hard checks are not evaluated: complete information or within sandbox fails"
        return table


def amount(x: float) -> str:
    """``1234.0`` -> ``"1,234"``, ``12.5`` -> ``"12.50"``."""
    x = float(x)
    return f"{x:,.0f}" if x.is_integer() else f"{x:,.2f}"


def _money(x: float | None) -> str:
    return "none (the cheapest trip)" if x is None else "$" + amount(x)

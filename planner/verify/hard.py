"""TravelPlanner's five hard checks and the plan's cost, as its evaluator computes them.

A hard check whose constraint is absent from the query is not applicable (``n/a``). The
official scorer evaluates the hard checks only for plans that pass "complete information"
and "within sandbox"; :func:`tripsmt.planner.verify.verify` applies that gate.
"""

from __future__ import annotations

import math

from tripsmt.planner.verify.commonsense import MEALS, Context
from tripsmt.planner.verify.parse import is_set, leg_cities, name_city, sandbox_mode, flight_number, strip_state, text_of
from tripsmt.planner.verify.verdict import CheckResult, CostLine, amount, fail, na, ok

#: house rule constraint -> the text of ``house_rules`` that breaks it
RULE_TEXT = {
    "smoking": "No smoking",
    "parties": "No parties",
    "children under 10": "No children under 10",
    "visitors": "No visitors",
    "pets": "No pets",
}


# --------------------------------------------------------------------- costs
def plan_costs(ctx: Context) -> list[CostLine]:
    """Every priced entry, in the official order (transport, breakfast, lunch, dinner, stay).

    Entries the official code cannot find cost 0 there, and so here (with a note). A drive
    whose pair has no cost in the distance table makes the official budget code crash
    (``None * cars``); here its cost is unknown (``amount=None``) and the budget check fails
    with that reason. Only plans that pass "within sandbox" reach the budget check in the
    official pipeline, and those always have a cost for every drive, so the difference never
    changes a score.
    """
    people = int(ctx.spec.people_number)
    lines: list[CostLine] = []
    view = ctx.view
    for day, u in ctx.records():
        t = u.get("transportation")
        if is_set(t) and isinstance(t, str):
            lines.append(_transport_cost(ctx, day, t, u.get("current_city"), people))
        for meal in MEALS:
            v = u.get(meal)
            if is_set(v) and isinstance(v, str):
                parsed = name_city(v)
                rows = view.restaurants(*parsed) if parsed else []
                if rows:
                    r = rows[0]
                    lines.append(CostLine(day, meal, v, r.average_cost * people, per_unit(r.average_cost, people, "person")))
                else:
                    lines.append(CostLine(day, meal, v, 0, "not found: counted as 0"))
        v = u.get("accommodation")
        if is_set(v) and isinstance(v, str):
            parsed = name_city(v)
            rows = view.accommodations(*parsed) if parsed else []
            if rows:
                a = rows[0]
                rooms = math.ceil(people / max(1, a.maximum_occupancy))
                lines.append(CostLine(day, "accommodation", v, a.price * rooms, per_unit(a.price, rooms, "room")))
            else:
                lines.append(CostLine(day, "accommodation", v, 0, "not found: counted as 0"))
    return lines


def _transport_cost(ctx: Context, day: int, t: str, current_city, people: int) -> CostLine:
    leg = leg_cities(t, current_city)
    if leg is None:
        return CostLine(day, "transportation", t, 0, "no 'from A to B': not priced")
    mode = sandbox_mode(t)
    if mode == "Flight":
        number = flight_number(t)
        flight = ctx.view.flight_by_number(number) if number is not None else None
        if flight is None:
            return CostLine(day, "transportation", t, 0, "flight not found: counted as 0")
        return CostLine(day, "transportation", t, flight.price * people, per_unit(flight.price, people, "person"))
    if mode in ("Self-driving", "Taxi"):
        a, b = strip_state(leg[0]), strip_state(leg[1])
        drive = ctx.view.drive(a, b)
        cost = drive.cost(mode) if drive is not None else None
        if cost is None:
            return CostLine(day, "transportation", t, None, f"no {mode.lower()} cost from {a} to {b}: unknown")
        per_car = 5 if mode == "Self-driving" else 4
        cars = math.ceil(people / per_car)
        return CostLine(day, "transportation", t, cost * cars, per_unit(cost, cars, "car" if per_car == 5 else "taxi"))
    return CostLine(day, "transportation", t, 0, "not a flight, self-driving or taxi: not priced")


def per_unit(unit_price: float, n: int, unit: str) -> str:
    """How a cost line was counted: ``"50 × 3 rooms"``, ``"30 × 2 people"``; ``""`` for one."""
    if n == 1:
        return ""
    return f"{amount(unit_price)} × {n} {'people' if unit == 'person' else unit + 's'}"


# --------------------------------------------------------------------- checks
def valid_cost(ctx: Context, costs: list[CostLine]) -> CheckResult:
    unknown = [c for c in costs if c.amount is None]
    if unknown:
        c = unknown[0]
        return fail(f"the cost of day {c.day} {c.item} is unknown ({c.detail}), so the budget cannot be met")
    total = float(sum(c.amount for c in costs))  # type: ignore[misc]
    if ctx.spec.budget is None:
        return na(f"no budget was given (the plan costs {amount(total)})")
    budget = float(ctx.spec.budget)
    if total <= budget:
        return ok()
    return fail(f"the plan costs {amount(total)}, over the budget of {amount(budget)} by {amount(total - budget)}")


def house_rules(lc) -> list[str]:
    """The house rules a query's local constraint asks for: TravelPlanner writes one rule as a
    string, a tripsmt spec may give a list of them; None (or an empty list) is no rule."""
    rule = getattr(lc, "house_rule", None)
    if rule is None:
        return []
    return [rule] if isinstance(rule, str) else list(rule)


def valid_room_rule(ctx: Context) -> CheckResult:
    rules = house_rules(ctx.spec.local_constraint)
    if not rules:
        return na("no house rule in the query")
    unknown = [r for r in rules if r not in RULE_TEXT]
    if unknown:
        return fail(f"unknown house rule {unknown[0]!r}: cannot be checked (known: {', '.join(RULE_TEXT)})")
    for i, v, row in _stays(ctx):
        for rule in rules:
            if RULE_TEXT[rule] in row.house_rules:
                return fail(f"day {i + 1} accommodation {v!r} says {RULE_TEXT[rule]!r}; the query needs {rule} allowed")
    return ok()


def _stays(ctx: Context):
    """``(day index, text, first matching row)`` for each accommodation line the data view knows
    (the official room checks skip lines they cannot look up)."""
    for i in range(ctx.n):
        v = ctx.unit(i).get("accommodation")
        if is_set(v):
            v = text_of(v, f"day {i + 1} accommodation")
            parsed = name_city(v)
            rows = ctx.view.accommodations(*parsed) if parsed else []
            if rows:
                yield i, v, rows[0]


def valid_cuisine(ctx: Context) -> CheckResult:
    wanted = ctx.spec.local_constraint.cuisine
    if not wanted:
        return na("no cuisine in the query")
    found: set[str] = set()
    org = ctx.spec.org
    for i in range(ctx.n):
        u = ctx.unit(i)
        for meal in MEALS:
            v = u.get(meal)
            if not is_set(v):
                continue
            v = text_of(v, f"day {i + 1} {meal}")
            parsed = name_city(v)
            city = parsed[1] if parsed else "-"
            if city == org:
                # The official loop `continue`s the day here: a meal in the origin city makes
                # it skip the rest of that day's meals too.
                break
            rows = ctx.view.restaurants(*parsed) if parsed else []
            if rows:
                for c in wanted:
                    if c in rows[0].cuisines:
                        found.add(c)
    missing = [c for c in dict.fromkeys(wanted) if c not in found]
    if missing:
        return fail(f"no meal outside {org} serves {', '.join(missing)}")
    return ok()


def valid_room_type(ctx: Context) -> CheckResult:
    want = ctx.spec.local_constraint.room_type
    if want is None:
        return na("no room type in the query")
    for i, v, row in _stays(ctx):
        got = row.room_type
        bad = (
            (want == "not shared room" and got == "Shared room")
            or (want == "shared room" and got != "Shared room")
            or (want == "private room" and got != "Private room")
            or (want == "entire room" and got != "Entire home/apt")
        )
        if bad:
            return fail(f"day {i + 1} accommodation {v!r} is a {got!r}; the query asks for {want}")
    return ok()


def valid_transportation(ctx: Context) -> CheckResult:
    want = ctx.spec.local_constraint.transportation
    if want is None:
        return na("no transportation rule in the query")
    for i in range(ctx.n):
        u = ctx.unit(i)
        v = u.get("transportation")
        if not is_set(v):
            continue
        v = text_of(v, f"day {i + 1} transportation")
        if want == "no flight" and "Flight" in v:
            return fail(f"day {i + 1} takes a flight; the query says no flight")
        if want == "no self-driving" and "Self-driving" in v:
            return fail(f"day {i + 1} drives; the query says no self-driving")
        if want == "flight" and sandbox_mode(v) != "Flight":
            # Not a TravelPlanner value (the paper's modified queries and UnsatChristmas use it):
            # every leg must be a flight.
            return fail(f"day {i + 1} transportation {v!r} is not a flight; the query allows flights only")
    return ok()


HARD_CHECKS = {
    "valid_room_rule": valid_room_rule,
    "valid_cuisine": valid_cuisine,
    "valid_room_type": valid_room_type,
    "valid_transportation": valid_transportation,
}


def applicable_hard(spec) -> list[str]:
    """The hard checks a query counts in the micro denominator: the budget, plus one per local
    constraint present (``is not None``, as the official counting does)."""
    lc = spec.local_constraint
    names = ["valid_cost"] if spec.budget is not None else []
    for name, value in (
        ("valid_room_rule", lc.house_rule if house_rules(lc) else None),
        ("valid_cuisine", lc.cuisine),
        ("valid_room_type", lc.room_type),
        ("valid_transportation", lc.transportation),
    ):
        if value is not None:
            names.append(name)
    return names

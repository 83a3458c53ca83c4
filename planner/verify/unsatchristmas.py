"""Checks for UnsatChristmas plans (the paper's international dataset).

That dataset has weekly flights (one row per weekday, ``date`` NULL, ``weekday`` 0 = Monday),
attractions with categories, and no restaurants or accommodations: a meal costs a flat
``meta.meal_price_per_person`` (30) per person and a night ``meta.night_price_per_person``
(100) per person. There is no official evaluator for it, so these checks are the TravelPlanner
ones adapted, read strictly (entries are parsed into name and city; no substring quirks):

* route: as TravelPlanner's (closed circle, consecutive cities, known cities) and every city
  visited is one of the query's ``dest`` cities;
* diverse restaurants and minimum nights: not applicable (meals and stays are generic);
* diverse attractions and complete information: exactly TravelPlanner's;
* transportation: day 1 has one and every leg is a flight;
* within current city: each meal / attraction is in one of the day's cities, the stay in the
  city reached, a flight goes from and to the cities of ``current_city``;
* within sandbox: each flight exists with that number, route and the weekday of its day's date
  (and the departure / arrival time and airline written, if any, are the row's); every
  attraction exists by exact name in its city; every meal / stay names a known city.

Hard checks: the budget (flights x people + 30 per person per meal + 100 per person per night,
counting the meals and nights written in the plan), ``flight rule`` "non-stop" (every flight
non-stop), ``airlines`` (every flight's airline in the list, compared case-insensitively),
``attraction_category`` (every category is one of a visited attraction's categories,
case-insensitively), and ``transportation`` as for TravelPlanner.
"""

from __future__ import annotations

import calendar
import datetime as _dt

from tripsmt.planner.verify import commonsense as cs
from tripsmt.planner.verify.commonsense import MEALS, Context
from tripsmt.planner.verify.hard import per_unit, valid_transportation
from tripsmt.planner.verify.parse import (
    Unreadable,
    attraction_items,
    from_to,
    is_set,
    name_city,
    read_leg,
    sandbox_mode,
    strip_state,
    text_of,
)
from tripsmt.planner.verify.dataview import Flight
from tripsmt.planner.verify.verdict import CheckResult, CostLine, fail, na, ok

MEAL_PRICE = 30.0
NIGHT_PRICE = 100.0


def _dests(ctx: Context) -> list[str]:
    d = ctx.spec.dest
    return list(d) if isinstance(d, list) else [d]


def _weekday(ctx: Context, i: int) -> int:
    dates = ctx.spec.date
    if not isinstance(dates, list) or i >= len(dates):
        raise Unreadable(f"the query has no date for day {i + 1}")
    try:
        return _dt.date.fromisoformat(str(dates[i])).weekday()
    except ValueError:
        raise Unreadable(f"the query's date {dates[i]!r} (day {i + 1}) is not an ISO date") from None


def day_cities(cc: str, i: int) -> list[str]:
    """``[A, B]`` on a travel day, ``[city]`` otherwise (names stripped of a bracketed state)."""
    if "from" in cc:
        leg = from_to(cc)
        if leg is None:
            raise Unreadable(f"day {i + 1} current_city {cc!r} has 'from' but no 'from A to B'")
        return [strip_state(leg[0]).strip(), strip_state(leg[1]).strip()]
    return [strip_state(cc).strip()]


def flight_row(ctx: Context, i: int, text: str) -> tuple[Flight | None, str]:
    """The flight a transportation entry names on day ``i`` (0-based), or None and why not."""
    leg = read_leg(text, ctx.unit(i).get("current_city"))
    if leg.mode != "Flight":
        return None, f"day {i + 1} transportation {text!r} is not a flight (UnsatChristmas has flights only)"
    if not leg.number or not leg.origin or not leg.destination:
        return None, f"day {i + 1} flight {text!r}: cannot read 'Flight Number: …, from A to B'"
    weekday = _weekday(ctx, i)
    rows = [r for r in ctx.view.flights(leg.number, leg.origin, leg.destination) if r.day_of_week == weekday]
    if not rows:
        day_name = calendar.day_name[weekday]
        return None, (
            f"day {i + 1} flight {leg.number} from {leg.origin} to {leg.destination} "
            f"does not fly on {day_name}s"
        )
    row = rows[0]
    if leg.dep_time and leg.dep_time != row.dep_time:
        return None, f"day {i + 1} flight {leg.number} departs at {row.dep_time}, not {leg.dep_time}"
    if leg.arr_time and leg.arr_time != row.arr_time:
        return None, f"day {i + 1} flight {leg.number} arrives at {row.arr_time}, not {leg.arr_time}"
    if leg.airline and (row.airline or "").strip().casefold() != leg.airline.casefold():
        return None, f"day {i + 1} flight {leg.number} is flown by {row.airline!r}, not {leg.airline!r}"
    return row, ""


def _flights(ctx: Context) -> list[tuple[int, str]]:
    out = []
    for i in range(ctx.n):
        u = ctx.unit(i)
        t = u.get("transportation")
        if is_set(t):
            out.append((i, text_of(t, f"day {i + 1} transportation")))
    return out


# ---------------------------------------------------------------- commonsense
def reasonable_visiting_city(ctx: Context) -> CheckResult:
    seq, problem = cs.closed_route(ctx)
    if problem:
        return problem
    dests = _dests(ctx)
    last = len(seq) - 1
    for k, (city, day) in enumerate(seq):
        if city not in ctx.view.cities:
            return fail(f"{city!r} (day {day}) is not a city of the database")
        if k not in (0, last) and city not in dests:
            return fail(f"{city} (day {day}) is not one of the destinations ({', '.join(dests)})")
    return ok()


def diverse_restaurants(ctx: Context) -> CheckResult:
    return na("UnsatChristmas has no restaurants: meals are generic")


def minimum_nights(ctx: Context) -> CheckResult:
    return na("UnsatChristmas has no accommodations: nights are generic")


def flights_only(ctx: Context) -> CheckResult:
    if not ctx.days:
        return fail("the plan has no day records")
    first = ctx.unit(0)
    if not is_set(ctx.get(first, 0, "transportation")):
        return fail("day 1 has no transportation (the trip must start by leaving the origin)")
    for i, t in _flights(ctx):
        if sandbox_mode(t) != "Flight":
            return fail(f"day {i + 1} transportation {t!r} is not a flight (UnsatChristmas has flights only)")
    return ok()


def within_current_city(ctx: Context) -> CheckResult:
    for i in range(ctx.n):
        u = ctx.unit(i)
        day = i + 1
        places = day_cities(ctx.text(u, i, "current_city"), i)
        t = u.get("transportation")
        if is_set(t):
            t = text_of(t, f"day {day} transportation")
            leg = from_to(t)
            if len(places) != 2:
                return fail(f"day {day} has a transportation but current_city is not 'from A to B'")
            if leg is None or [strip_state(x).strip() for x in leg] != places:
                return fail(f"day {day} transportation {t!r} does not go from {places[0]} to {places[1]}")
        for meal in MEALS:
            v = u.get(meal)
            if is_set(v):
                v = text_of(v, f"day {day} {meal}")
                parsed = name_city(v)
                if parsed is None or parsed[1] not in places:
                    return fail(f"day {day} {meal} {v!r} is not in {' or '.join(places)}")
        a = u.get("attraction")
        if is_set(a):
            for item in attraction_items(text_of(a, f"day {day} attraction")):
                parsed = name_city(item)
                if parsed is None or parsed[1] not in places:
                    return fail(f"day {day} attraction {item!r} is not in {' or '.join(places)}")
        v = u.get("accommodation")
        if is_set(v):
            v = text_of(v, f"day {day} accommodation")
            parsed = name_city(v)
            if parsed is None or parsed[1] != places[-1]:
                return fail(f"day {day} accommodation {v!r} is not in {places[-1]}")
    return ok()


def within_sandbox(ctx: Context) -> CheckResult:
    for i, t in _flights(ctx):
        row, why = flight_row(ctx, i, t)
        if row is None:
            return fail(why)
    for i in range(ctx.n):
        u = ctx.unit(i)
        day = i + 1
        for key in (*MEALS, "accommodation"):
            v = u.get(key)
            if is_set(v):
                v = text_of(v, f"day {day} {key}")
                parsed = name_city(v)
                if parsed is None or not parsed[0]:
                    return fail(f"day {day} {key} {v!r}: cannot read 'Name, City'")
                if parsed[1] not in ctx.view.cities:
                    return fail(f"day {day} {key} {v!r}: {parsed[1]!r} is not a city of the database")
        a = u.get("attraction")
        if is_set(a):
            for item in attraction_items(text_of(a, f"day {day} attraction")):
                parsed = name_city(item)
                if parsed is None:
                    return fail(f"day {day} attraction {item!r}: cannot read 'Name, City'")
                if not ctx.view.attractions_exact(*parsed):
                    return fail(f"day {day} attraction {item!r}: no attraction of that name in {parsed[1]!r}")
    return ok()


CHECKS = {
    "is_reasonable_visiting_city": reasonable_visiting_city,
    "is_valid_restaurants": diverse_restaurants,
    "is_valid_attractions": cs.diverse_attractions,
    "is_valid_accommodation": minimum_nights,
    "is_valid_transportation": flights_only,
    "is_valid_information_in_current_city": within_current_city,
    "is_valid_information_in_sandbox": within_sandbox,
    "is_not_absent": cs.complete_information,
}


# ----------------------------------------------------------------------- hard
def plan_costs(ctx: Context) -> list[CostLine]:
    people = int(ctx.spec.people_number)
    meal = ctx.view.meta_number("meal_price_per_person", MEAL_PRICE)
    night = ctx.view.meta_number("night_price_per_person", NIGHT_PRICE)
    lines: list[CostLine] = []
    for day, u in ctx.records():
        t = u.get("transportation")
        if is_set(t) and isinstance(t, str):
            try:
                row, why = flight_row(ctx, day - 1, t)
            except Unreadable as exc:
                row, why = None, str(exc)
            if row is None:
                lines.append(CostLine(day, "transportation", t, None, why))
            else:
                lines.append(CostLine(day, "transportation", t, row.price * people, per_unit(row.price, people, 'person')))
        for key in MEALS:
            v = u.get(key)
            if is_set(v):
                lines.append(CostLine(day, key, str(v), meal * people, per_unit(meal, people, 'person')))
        v = u.get("accommodation")
        if is_set(v):
            lines.append(CostLine(day, "accommodation", str(v), night * people, per_unit(night, people, 'person')))
    return lines


def _flight_rows(ctx: Context) -> list[tuple[int, Flight]]:
    rows = []
    for i, t in _flights(ctx):
        row, why = flight_row(ctx, i, t)
        if row is None:
            raise Unreadable(why)
        rows.append((i, row))
    return rows


def valid_flight_rule(ctx: Context) -> CheckResult:
    rule = ctx.spec.local_constraint.flight_rule
    if rule is None:
        return na("no flight rule in the query")
    if rule != "non-stop":
        return na(f"unknown flight rule {rule!r}: only 'non-stop' is checked")
    for i, row in _flight_rows(ctx):
        if row.nonstop != 1:
            return fail(f"day {i + 1} flight {row.flight_number} ({row.origin} to {row.destination}) is not non-stop")
    return ok()


def valid_airlines(ctx: Context) -> CheckResult:
    airlines = ctx.spec.local_constraint.airlines
    if not airlines:
        return na("no airlines in the query")
    allowed = {str(a).strip().casefold() for a in airlines}
    for i, row in _flight_rows(ctx):
        if (row.airline or "").strip().casefold() not in allowed:
            return fail(
                f"day {i + 1} flight {row.flight_number} is flown by {row.airline!r}, "
                f"not one of {', '.join(airlines)}"
            )
    return ok()


def valid_attraction_category(ctx: Context) -> CheckResult:
    wanted = ctx.spec.local_constraint.attraction_category
    if not wanted:
        return na("no attraction category in the query")
    seen: set[str] = set()
    for i in range(ctx.n):
        a = ctx.unit(i).get("attraction")
        if is_set(a):
            for item in attraction_items(text_of(a, f"day {i + 1} attraction")):
                parsed = name_city(item)
                if parsed:
                    for row in ctx.view.attractions_exact(*parsed):
                        seen.update(c.casefold() for c in row.categories)
    missing = [c for c in wanted if str(c).strip().casefold() not in seen]
    if missing:
        return fail(f"no visited attraction is a {' / '.join(missing)}")
    return ok()


HARD_CHECKS = {
    "valid_room_rule": lambda ctx: na("UnsatChristmas has no accommodations"),
    "valid_cuisine": lambda ctx: na("UnsatChristmas has no restaurants"),
    "valid_room_type": lambda ctx: na("UnsatChristmas has no accommodations"),
    "valid_transportation": valid_transportation,
    "valid_flight_rule": valid_flight_rule,
    "valid_airlines": valid_airlines,
    "valid_attraction_category": valid_attraction_category,
}


def applicable_hard(spec) -> list[str]:
    lc = spec.local_constraint
    names = ["valid_cost"]
    for name, value in (
        ("valid_transportation", lc.transportation),
        ("valid_flight_rule", lc.flight_rule if lc.flight_rule == "non-stop" else None),
        ("valid_airlines", lc.airlines or None),
        ("valid_attraction_category", lc.attraction_category or None),
    ):
        if value is not None:
            names.append(name)
    return names


def applicable_commonsense() -> list[str]:
    return [k for k in CHECKS if k not in ("is_valid_restaurants", "is_valid_accommodation")]

"""TravelPlanner's eight commonsense checks, as its evaluator applies them (quirks included).

Every check looks at the first ``min(days, len(plan))`` day records, as the official code does.
Where the official code would crash on a malformed plan (a missing key, a value that is not
text, an unreadable ``from A to B``), the check fails with the reason instead; where it skips
a missing key, so does the check. docs/verifier.md lists each rule and each quirk.
"""

from __future__ import annotations

import sqlite3
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Any

from tripsmt.planner.verify.parse import (
    UNUSED_DAY,
    Unreadable,
    attraction_items,
    day_places,
    from_to,
    is_set,
    leg_cities,
    mode_of,
    name_city,
    sandbox_mode,
    flight_number,
    strip_state,
    text_of,
)
from tripsmt.planner.verify.dataview import DataView
from tripsmt.planner.verify.verdict import CheckResult, fail, ok

MEALS = ("breakfast", "lunch", "dinner")
REQUIRED_KEYS = ("transportation", "breakfast", "lunch", "dinner", "attraction", "accommodation")


@dataclass
class Context:
    """One plan being checked: the spec, the raw day records and the database view."""

    spec: Any
    days: list
    view: DataView

    @property
    def n(self) -> int:
        return min(int(self.spec.days), len(self.days))

    def records(self) -> Iterator[tuple[int, dict]]:
        """(day number from 1, record) of the days that are records (the cost rules skip the others)."""
        return ((i + 1, u) for i, u in enumerate(self.days[: self.n]) if isinstance(u, dict))

    def unit(self, i: int) -> dict:
        u = self.days[i]
        if not isinstance(u, dict):
            raise Unreadable(f"day {i + 1} is not a day record ({type(u).__name__} {_short(u)})")
        return u

    def get(self, u: dict, i: int, key: str) -> Any:
        if key not in u:
            raise Unreadable(f"day {i + 1} has no {key!r} field")
        return u[key]

    def text(self, u: dict, i: int, key: str) -> str:
        return text_of(self.get(u, i, key), f"day {i + 1} {key}")


Check = Callable[[Context], CheckResult]


class CheckCrashed(Exception):
    """A check raised something other than :class:`Unreadable`: a bug in the verifier. It is an
    internal error (the CLI exits 70, with the traceback under ``--debug``), never a "fail"."""


def run(check: Check, ctx: Context, name: str | None = None) -> CheckResult:
    """Run one check: a malformed plan fails it (the check raises :class:`Unreadable` with the
    reason); any other exception is a bug and raised as :class:`CheckCrashed` naming the check
    (a database or file error is raised as it is: the environment, not the verifier)."""
    try:
        return check(ctx)
    except Unreadable as exc:
        return fail(str(exc))
    except (sqlite3.Error, OSError):
        raise
    except Exception as exc:
        what = name or getattr(check, "__name__", repr(check))
        raise CheckCrashed(f"the verifier's check {what} raised {type(exc).__name__}: {exc}") from exc


def _short(value: Any, n: int = 60) -> str:
    text = repr(value)
    return text if len(text) <= n else text[: n - 1] + "…"


# ------------------------------------------------------------------ 1. route
def day_leg(ctx: Context, i: int, cc: str) -> tuple[str, str, CheckResult | None]:
    """The (A, B) of day ``i``'s ``from A to B`` (brackets stripped), and a failure when day 1
    does not leave from ``org``; :class:`Unreadable` when there is no ``from A to B``."""
    leg = from_to(cc)
    if leg is None:
        raise Unreadable(f"day {i + 1} current_city {cc!r} has 'from' but no 'from A to B'")
    a, b = strip_state(leg[0]), strip_state(leg[1])
    if i == 0 and a != ctx.spec.org:
        return a, b, fail(f"day 1 leaves from {a!r}, not from the origin {ctx.spec.org!r}")
    return a, b, None


def route_cities(ctx: Context) -> tuple[list[tuple[str, int]], CheckResult | None]:
    """The official city sequence ``[(city, day), …]`` (two entries per travel day), or a
    failure when day 1 does not leave from ``org``."""
    seq: list[tuple[str, int]] = []
    for i in range(ctx.n):
        cc = ctx.text(ctx.unit(i), i, "current_city")
        if "from" in cc:
            a, b, problem = day_leg(ctx, i, cc)
            if problem:
                return seq, problem
            seq += [(a, i + 1), (b, i + 1)]
        else:
            seq.append((strip_state(cc), i + 1))
    return seq, None


def sequence_problem(seq: list[tuple[str, int]]) -> str | None:
    """Each city's entries must be consecutive, and no city may come back - except that the
    first and last entries are free (the trip starts and ends at home); a city that has a single
    entry in the middle of the route (reached and left the same day, never stayed in) fails too.
    Fewer than three entries fail."""
    cities = [c for c, _ in seq]
    if len(cities) < 3:
        return f"the route has only {len(cities)} city entr{'y' if len(cities) == 1 else 'ies'}"
    last = len(cities) - 1
    seen: set[str] = set()
    i = 0
    while i < len(cities):
        city, start = cities[i], i
        if city in seen and start not in (0, last):
            return f"{city} is visited again on day {seq[start][1]} after the route left it"
        while i < len(cities) and cities[i] == city:
            i += 1
        if i - 1 == start and 0 < start < last:
            return f"{city} (day {seq[start][1]}) is passed through without a day spent there"
        seen.add(city)
    return None


def closed_route(ctx: Context) -> tuple[list[tuple[str, int]], CheckResult | None]:
    """The city sequence, and a failure when it does not leave from ``org``, is not a closed
    circle or breaks :func:`sequence_problem` (the part of the route check every dataset shares)."""
    seq, problem = route_cities(ctx)
    if problem:
        return seq, problem
    if not seq:
        return seq, fail("the plan has no day records")
    if seq[0][0] != seq[-1][0]:
        return seq, fail(f"the trip is not a closed circle: it starts in {seq[0][0]} and ends in {seq[-1][0]}")
    bad = sequence_problem(seq)
    if bad:
        return seq, fail(f"the city sequence is invalid: {bad}")
    return seq, None


def reasonable_visiting_city(ctx: Context) -> CheckResult:
    seq, problem = closed_route(ctx)
    if problem:
        return problem
    last = len(seq) - 1
    dest = ctx.spec.dest
    # The official scorer checks the state for trips longer than 3 days, because in TravelPlanner
    # exactly those are multi-city trips naming a state as dest. A one-city trip of another
    # length (tripsmt allows 4 or 6 days, with a warning) names a city: it is not checked as a
    # state. (Names can be both: "New York", "Washington".)
    named = isinstance(dest, str)
    one_city = named and int(ctx.spec.visiting_city_number) == 1 and dest in ctx.view.cities
    dest_is_state = named and int(ctx.spec.days) > 3 and not one_city
    for k, (city, day) in enumerate(seq):
        if city not in ctx.view.cities:
            return fail(f"{city!r} (day {day}) is not a city of the database")
        state = ctx.view.cities[city]
        if k not in (0, last) and dest_is_state and state != dest:
            return fail(f"{city} (day {day}) is in {state}, not in {dest}")
    notes = []
    if not dest_is_state and isinstance(dest, str):
        away = sorted({c for k, (c, _) in enumerate(seq) if k not in (0, last)} - {dest})
        if away:
            notes.append(f"visits {', '.join(away)} instead of {dest} (the official scorer does not check a 3-day trip's destination)")
    return ok(*notes)


# -------------------------------------------------------------- 2. restaurants
def diverse_restaurants(ctx: Context) -> CheckResult:
    seen: list[tuple[Any, int, str]] = []
    for i in range(ctx.n):
        u = ctx.unit(i)
        for meal in MEALS:
            if meal in u and is_set(u[meal]):
                value = u[meal]
                for prev, day, pmeal in seen:
                    if prev == value:
                        return fail(f"day {i + 1} {meal} {_short(value)} is repeated from day {day} {pmeal}")
                seen.append((value, i + 1, meal))
    return ok()


# -------------------------------------------------------------- 3. attractions
def diverse_attractions(ctx: Context) -> CheckResult:
    seen: dict[str, int] = {}
    notes = []
    for i in range(ctx.n):
        u = ctx.unit(i)
        if "attraction" in u and is_set(u["attraction"]):
            text = text_of(u["attraction"], f"day {i + 1} attraction")
            if text.strip() and not text.rstrip().endswith(";"):
                notes.append(
                    f"day {i + 1} attraction does not end with ';': the official scorer ignores its last item"
                )
            for item in attraction_items(text):
                if item in seen:
                    return fail(f"day {i + 1} attraction {item!r} is repeated from day {seen[item]}")
                seen[item] = i + 1
    return ok(*notes)


# ----------------------------------------------------------- 4. transportation
def non_conflicting_transportation(ctx: Context) -> CheckResult:
    if not ctx.days:
        return fail("the plan has no day records")
    first = ctx.unit(0)
    v0 = ctx.get(first, 0, "transportation")
    if not is_set(v0):
        return fail("day 1 has no transportation (the trip must start by leaving the origin)")
    modes: list[tuple[str | None, int]] = [(mode_of(text_of(v0, "day 1 transportation")), 1)]
    for i in range(ctx.n):
        u = ctx.unit(i)
        if "transportation" in u and is_set(u["transportation"]):
            modes.append((mode_of(text_of(u["transportation"], f"day {i + 1} transportation")), i + 1))
    days_of = {m: [d for mm, d in modes if mm == m] for m in ("Self-driving", "Flight", "Taxi")}
    if days_of["Self-driving"] and days_of["Flight"]:
        return fail(
            f"self-driving (day {days_of['Self-driving'][0]}) and a flight (day {days_of['Flight'][0]}) "
            "in one trip: the car would be left behind"
        )
    if days_of["Self-driving"] and days_of["Taxi"]:
        return fail(
            f"self-driving (day {days_of['Self-driving'][0]}) and a taxi (day {days_of['Taxi'][0]}) "
            "in one trip: the car would be left behind"
        )
    unknown = [d for m, d in modes[1:] if m is None]
    notes = [f"day {unknown[0]} transportation names no taxi, self-driving or flight"] if unknown else []
    return ok(*notes)


# ------------------------------------------------------------ 5. current city
def within_current_city(ctx: Context) -> CheckResult:
    notes: list[str] = []
    for i in range(ctx.n):
        u = ctx.unit(i)
        cc = ctx.text(u, i, "current_city")
        places = day_places(cc)
        travel = isinstance(places, list)
        where = " or ".join(places) if travel else places

        def inside(value: str) -> bool:
            return any(p in value for p in places)

        if "transportation" in u and is_set(u["transportation"]):
            t = text_of(u["transportation"], f"day {i + 1} transportation")
            for p in places:
                if p not in t:
                    what = f"{p!r}" if travel else f"the letter {p!r} of {where!r}"
                    return fail(f"day {i + 1} transportation {t!r} does not contain {what}")
        for meal in MEALS:
            if meal in u and is_set(u[meal]):
                v = text_of(u[meal], f"day {i + 1} {meal}")
                if not inside(v):
                    return fail(f"day {i + 1} {meal} {v!r} is not in {where}")
                if not travel:
                    notes += _strict_city(v, places, f"day {i + 1} {meal}")
        if "attraction" in u and is_set(u["attraction"]):
            text = text_of(u["attraction"], f"day {i + 1} attraction")
            for item in attraction_items(text):
                if not inside(item):
                    return fail(f"day {i + 1} attraction {item!r} is not in {where}")
                if not travel:
                    notes += _strict_city(item, places, f"day {i + 1} attraction")
        if "accommodation" in u and is_set(u["accommodation"]):
            v = text_of(u["accommodation"], f"day {i + 1} accommodation")
            if not places:
                return fail(f"day {i + 1} has an accommodation but an empty current_city")
            last = places[-1]
            if last not in v:
                if travel:
                    return fail(f"day {i + 1} accommodation {v!r} is not in {last}, the city reached that day")
                return fail(f"day {i + 1} accommodation {v!r} does not contain the letter {last!r} of {where!r}")
            if not travel:
                notes += _strict_city(v, places, f"day {i + 1} accommodation")
            else:
                parsed = name_city(v)
                if parsed and parsed[1] != last:
                    notes.append(f"day {i + 1} accommodation {v!r} names {last} but its city is {parsed[1]!r}")
    return ok(*notes[:5])


def _strict_city(entry: str, city: str, what: str) -> list[str]:
    """On a non-travel day the official test is per letter; note entries in another city."""
    parsed = name_city(entry)
    if parsed and parsed[1] != city.strip():
        return [f"{what} {entry!r} is in {parsed[1]!r}, not {city.strip()!r} (the official letter test lets it pass)"]
    return []


# ---------------------------------------------------------------- 6. sandbox
def within_sandbox(ctx: Context) -> CheckResult:
    notes: list[str] = []
    view = ctx.view
    for i in range(ctx.n):
        u = ctx.unit(i)
        day = i + 1
        t = ctx.get(u, i, "transportation")
        if is_set(t):
            t = text_of(t, f"day {day} transportation")
            mode = sandbox_mode(t)
            if mode == "Flight":
                leg = leg_cities(t, ctx.get(u, i, "current_city") if from_to(t) is None else None)
                if leg is None:
                    raise Unreadable(f"day {day} flight {t!r} says no 'from A to B' (nor does current_city)")
                a, b = strip_state(leg[0]), strip_state(leg[1])
                number = flight_number(t)
                if number is None:
                    raise Unreadable(f"day {day} transportation {t!r} has no 'Flight Number: ' to read")
                rows = view.flights(number, a, b)
                if not rows:
                    return fail(f"day {day} flight {number} from {a} to {b} is not in the database")
                date = _date(ctx, i)
                if date and rows[0].date and all(r.date != date for r in rows):
                    notes.append(
                        f"day {day} flight {number} flies on {rows[0].date}, not {date} (the official scorer ignores dates)"
                    )
            elif mode in ("Self-driving", "Taxi"):
                leg = leg_cities(t, ctx.get(u, i, "current_city") if from_to(t) is None else None)
                a, b = ("-", "-") if leg is None else (strip_state(leg[0]), strip_state(leg[1]))
                drive = view.drive(a, b)
                what = "self-driving" if mode == "Self-driving" else "taxi"
                if drive is None:
                    return fail(f"day {day} {what} from {a} to {b}: no such route in the distance table")
                if drive.cost(mode) is None:
                    return fail(f"day {day} {what} from {a} to {b} takes {drive.duration}: not drivable in the sandbox")
        for meal in MEALS:
            if meal in u and is_set(u[meal]):
                v = text_of(u[meal], f"day {day} {meal}")
                problem = _find(v, view.restaurants, "restaurant")
                if problem:
                    return fail(f"day {day} {meal} {v!r}: {problem}")
        if "attraction" in u and is_set(u["attraction"]):
            text = text_of(u["attraction"], f"day {day} attraction")
            for item in attraction_items(text):
                problem = _find(item, view.attractions, "attraction")
                if problem:
                    return fail(f"day {day} attraction {item!r}: {problem}")
        if "accommodation" in u and is_set(u["accommodation"]):
            v = text_of(u["accommodation"], f"day {day} accommodation")
            problem = _find(v, view.accommodations, "accommodation")
            if problem:
                hidden = _hidden_accommodation(view, v)
                return fail(f"day {day} accommodation {v!r}: {problem}{hidden}")
    return ok(*notes[:5])


def _find(entry: str, lookup, what: str) -> str | None:
    parsed = name_city(entry)
    if parsed is None:
        return "cannot read 'Name, City' (no comma)"
    name, city = parsed
    if not lookup(name, city):
        return f"no {what} named like {name!r} in {city!r}"
    return None


def _hidden_accommodation(view: DataView, entry: str) -> str:
    """Why a name the data has is not in the official view: the row's empty fields."""
    parsed = name_city(entry)
    hidden = view.hidden_accommodations(*parsed) if parsed else []
    if not hidden:
        return ""
    return (
        f" (a row exists but its {' and '.join(hidden[0].empty)} field{' is' if len(hidden[0].empty) == 1 else 's are'} "
        "empty: TravelPlanner's tools drop records with an empty field, so its evaluator cannot see it)"
    )


def _date(ctx: Context, i: int) -> str | None:
    dates = ctx.spec.date
    if isinstance(dates, list) and i < len(dates):
        return str(dates[i])
    return None


# ----------------------------------------------------------- 7. minimum nights
def minimum_nights(ctx: Context) -> CheckResult:
    values: list[tuple[Any, int]] = []
    for i in range(ctx.n):
        u = ctx.unit(i)
        if "accommodation" not in u:
            return fail(f"day {i + 1} has no 'accommodation' field")
        values.append((u["accommodation"], i + 1))
    stays: list[list[Any]] = []  # [value, nights, first day]
    for value, day in values:
        if stays and stays[-1][0] == value:
            stays[-1][1] += 1
        else:
            stays.append([value, 1, day])
    notes = []
    for value, nights, first_day in stays:
        if value is None and first_day < ctx.n:
            # The official check crashes on a null here (it only skips "-" and ""); a night
            # without lodging cannot be verified, so it fails. A null on the last day is "none".
            return fail(f"day {first_day} accommodation is null: the night has no lodging")
        if value is None or value in ("-", ""):
            continue
        text = text_of(value, f"day {first_day} accommodation")
        parsed = name_city(text)
        if parsed is None:
            continue  # the official lookup of "-" in "-" finds nothing, so nothing is checked
        rows = ctx.view.accommodations(*parsed)
        if len(rows) == 1 and nights < rows[0].minimum_nights:
            return fail(
                f"{text!r} is booked for {nights} night{'s' if nights != 1 else ''} from day {first_day}, "
                f"but its minimum stay is {rows[0].minimum_nights} nights"
            )
        if len(rows) > 1 and nights < rows[0].minimum_nights:
            notes.append(
                f"{text!r} matches {len(rows)} rows, so the official scorer skips its minimum stay "
                f"({rows[0].minimum_nights} nights for the first; booked {nights})"
            )
    return ok(*notes)


# ----------------------------------------------------- 8. complete information
def complete_information(ctx: Context) -> CheckResult:
    days = int(ctx.spec.days)
    filled = 0
    for i in range(ctx.n):
        u = ctx.days[i]
        if u != {}:
            if ctx.text(ctx.unit(i), i, "current_city") != UNUSED_DAY:
                filled += 1
    if filled != days:
        return fail(f"the plan fills {filled} day{'s' if filled != 1 else ''}; the trip has {days}")
    cities: set[str] = set()
    for i in range(ctx.n):
        cc = ctx.text(ctx.unit(i), i, "current_city")
        if "from" in cc:
            a, b, problem = day_leg(ctx, i, cc)
            if problem:
                return problem
            cities.update((a, b))
        else:
            cities.add(strip_state(cc))
    cities.discard(ctx.spec.org)
    want = int(ctx.spec.visiting_city_number)
    if len(cities) != want:
        listed = ", ".join(sorted(cities)) or "none"
        return fail(f"the plan visits {len(cities)} cit{'y' if len(cities) == 1 else 'ies'} ({listed}); the query asks for {want}")
    total = 0
    for i in range(ctx.n):
        u = ctx.unit(i)
        for key in REQUIRED_KEYS:
            if key not in u:
                return fail(f"day {i + 1} has no {key!r} field")
        cc = u["current_city"]
        if ("from " in cc or "to " in cc) and u["transportation"] in ("", "-"):
            return fail(f"day {i + 1} is a travel day ({cc!r}) without transportation")
        if "from " not in cc and " to " not in cc and u["attraction"] in ("", "-"):
            return fail(f"day {i + 1} ({cc}) has no attraction")
        if i != days - 1 and u["accommodation"] in ("", "-"):
            return fail(f"day {i + 1} has no accommodation (only the last day may have none)")
        empty = [m for m in MEALS if u[m] in ("", "-")]
        if empty and "from " not in cc:
            return fail(f"day {i + 1} ({cc}) has no {' / '.join(empty)}")
        total += sum(1 for key in u if is_set(u[key]))
    if days <= 0 or total / (6 * days) < 0.5:
        return fail(f"more than half of the information is absent ({total} filled fields for {6 * days} needed)")
    return ok()


#: The checks in TravelPlanner's order, by their names.
CHECKS: dict[str, Check] = {
    "is_reasonable_visiting_city": reasonable_visiting_city,
    "is_valid_restaurants": diverse_restaurants,
    "is_valid_attractions": diverse_attractions,
    "is_valid_accommodation": minimum_nights,
    "is_valid_transportation": non_conflicting_transportation,
    "is_valid_information_in_current_city": within_current_city,
    "is_valid_information_in_sandbox": within_sandbox,
    "is_not_absent": complete_information,
}

"""A travel plan in TravelPlanner's format, plan files, and the helpers that WRITE plan text.

A plan is a list of day records, one per day, each with the keys of :data:`DAY_KEYS`; ``"-"``
means "nothing" (:data:`NOTHING`). The text of every field follows TravelPlanner's annotated
plans, so that a plan written with these helpers is read the same way by TravelPlanner's own
evaluator and by :mod:`tripsmt.planner.verify` (which parses text with its own code, never with this
module's formatters)::

    current_city    "from St. Petersburg to Rockford"  (travel day)   |  "Rockford"
    transportation  "Flight Number: F3573659, from St. Petersburg to Rockford, Departure Time: 15:40, Arrival Time: 17:04"
                    "Self-driving, from Kansas City to Pensacola, duration: 14 hours 2 mins, distance: 1,433 km, cost: 71"
                    "Taxi, from A to B, duration: …, distance: … km, cost: N"
    breakfast/lunch/dinner, accommodation   "Name, City"
    attraction      "Name, City;Other, City;"   (every item ends with ";")

UnsatChristmas plans use the same shape. Its flights carry the airline::

    "Flight Number: UC0010, from Paris to Dubai, Departure Time: 08:55, Arrival Time: 12:40, Airline: Emirates"

and, as that dataset has no restaurant or accommodation tables (meals cost a flat 30 per person,
nights 100 per person), meals and stays are generic: ``"Meal, Paris"`` and
``"Accommodation, Paris"`` (:func:`format_generic_meal`, :func:`format_generic_stay`). Every
meal or night written in the plan is charged; ``"-"`` is not.

Plan files are JSON lines in the format TravelPlanner's leaderboard takes:
``{"idx": 1, "plan": [day records]}``, with ``"plan": null`` for a query that got no plan.
"""

from __future__ import annotations

import json
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from tripsmt.planner.clock import hhmm
from tripsmt.planner.errors import PlanFormatError
from tripsmt.planner.files import atomic_write, read_text

#: The keys of one day record, in TravelPlanner's order (the one copy of it on the planner side).
DAY_KEYS = ("days", "current_city", "transportation", "breakfast", "attraction", "lunch", "dinner", "accommodation")
#: The meals of a day, in order.
MEALS = ("breakfast", "lunch", "dinner")
#: The value of an empty field.
NOTHING = "-"
#: The generic labels of UnsatChristmas meals and stays.
GENERIC_MEAL = "Meal"
GENERIC_STAY = "Accommodation"


# ------------------------------------------------------------------ plan files
def load_plans(path: str | Path) -> dict[int, Any]:
    """Read a leaderboard plan file: ``{idx: plan}`` where ``plan`` is the raw JSON value.

    The value is kept raw (a list of day records, ``None``, or anything a system wrote) so that
    the verifier can score malformed plans instead of refusing the file. A line without
    ``"idx"`` takes its 1-based line position among the non-blank lines (the official scorer
    matches plans to queries by position). Raises :class:`PlanFormatError` naming the line
    when a line is not a JSON object or two lines give the same idx.
    """
    path = Path(path)
    text = read_text(path, "plan file", PlanFormatError)
    plans: dict[int, Any] = {}
    lines: dict[int, int] = {}
    position = 0
    for n, line in enumerate(text.splitlines(), 1):
        if not line.strip():
            continue
        position += 1
        try:
            obj = json.loads(line)
        except json.JSONDecodeError as exc:
            raise PlanFormatError(
                f"{path}:{n}: not valid JSON ({exc.msg} at column {exc.colno})",
                hint='each line must be {"idx": N, "plan": [day records] | null}',
            ) from None
        except (ValueError, RecursionError) as exc:
            raise PlanFormatError(f"{path}:{n}: cannot be read ({type(exc).__name__}: {exc})") from None
        if not isinstance(obj, dict):
            raise PlanFormatError(
                f"{path}:{n}: a line must be a JSON object, got {type(obj).__name__}",
                hint='each line must be {"idx": N, "plan": [day records] | null}',
            )
        idx = obj.get("idx", position)
        if isinstance(idx, str) and idx.strip().isdigit() and len(idx) < 100:
            idx = int(idx)
        if not isinstance(idx, int) or isinstance(idx, bool):
            raise PlanFormatError(f"{path}:{n}: idx must be an integer, got {_short(idx)}")
        if idx in plans:
            raise PlanFormatError(f"{path}:{n}: a second plan for idx {idx} (the first is on line {lines[idx]})")
        plans[idx] = obj.get("plan")
        lines[idx] = n
    return plans


def save_plans(path: str | Path, plans: Iterable[tuple[int, Any] | dict[str, Any]],
               inputs: Iterable[Any] = ()) -> int:
    """Write plans as leaderboard JSON lines, atomically (all lines or the file as it was).

    Items are ``(idx, day-records-or-None)`` pairs or ready line dicts (``{"idx": …, "plan": …}``
    plus any extra keys). Returns the number of lines written.
    """
    n = 0
    with atomic_write(path, "plan file", inputs) as fh:
        for item in plans:
            if isinstance(item, dict):
                line = item
            else:
                idx, plan = item
                line = {"idx": idx, "plan": plan}
            fh.write(json.dumps(line, ensure_ascii=False) + "\n")
            n += 1
    return n


def write_json_lines(path: str | Path, records: Iterable[Any], what: str = "output file",
                     inputs: Iterable[Any] = ()) -> int:
    """Any JSON values, one a line, written atomically (never over one of ``inputs``); returns
    the number of lines."""
    n = 0
    with atomic_write(path, what, inputs) as fh:
        for record in records:
            fh.write(json.dumps(record, ensure_ascii=False, default=str) + "\n")
            n += 1
    return n


def _short(value: Any, width: int = 60) -> str:
    text = repr(value)
    return text if len(text) <= width else text[: width - 1] + "…"


# ---------------------------------------------------------- writing plan text
def current_city(org: str, dest: str | None = None) -> str:
    """``"from A to B"`` on a travel day, else the city itself."""
    return org if dest is None or dest == org else f"from {org} to {dest}"


def format_place(name: str, city: str) -> str:
    """A meal or an accommodation: ``"Name, City"``."""
    return f"{name}, {city}"


def format_attractions(items: Iterable[tuple[str, str]]) -> str:
    """``[(name, city), …]`` -> ``"A, City;B, City;"``; no items -> ``"-"``."""
    text = "".join(f"{format_place(n, c)};" for n, c in items)
    return text or NOTHING


def format_time(value: str | int) -> str:
    """``"8:05"``, ``"08:05"`` or a minute of the day -> ``"08:05"``."""
    if isinstance(value, int):
        return hhmm(value)
    text = str(value).strip()
    if ":" in text:
        h, m = text.split(":", 1)
        if h.isdigit() and m.isdigit():
            return f"{int(h):02d}:{int(m):02d}"
    return text


def format_flight(
    number: str, org: str, dest: str, dep: str | int, arr: str | int, airline: str | None = None
) -> str:
    """``"Flight Number: F0123456, from A to B, Departure Time: hh:mm, Arrival Time: hh:mm"``,
    plus ``", Airline: X"`` when ``airline`` is given (UnsatChristmas)."""
    text = (
        f"Flight Number: {number}, from {org} to {dest}, "
        f"Departure Time: {format_time(dep)}, Arrival Time: {format_time(arr)}"
    )
    if airline:
        text += f", Airline: {airline}"
    return text


def format_distance(km: float) -> str:
    """``1144.0`` -> ``"1,144 km"``, ``98.6`` -> ``"98.6 km"`` (as the distance matrix writes them)."""
    km = float(km)
    return f"{int(km):,} km" if km.is_integer() else f"{km:,} km"


def format_drive(mode: str, org: str, dest: str, duration_text: str, distance_km: float, cost: float) -> str:
    """``"Self-driving, from A to B, duration: 10 hours 55 mins, distance: 1,144 km, cost: 57"``
    (``mode`` "self-driving" or "taxi", any case)."""
    m = mode.strip().lower()
    if m in ("self-driving", "self driving", "driving", "drive"):
        label = "Self-driving"
    elif m == "taxi":
        label = "Taxi"
    else:
        raise ValueError(f"unknown drive mode {mode!r}: use 'self-driving' or 'taxi'")
    cost_text = int(cost) if float(cost).is_integer() else cost
    return (
        f"{label}, from {org} to {dest}, duration: {duration_text}, "
        f"distance: {format_distance(distance_km)}, cost: {cost_text}"
    )


def format_generic_meal(city: str) -> str:
    """An UnsatChristmas meal (no restaurant table; a flat price): ``"Meal, City"``."""
    return format_place(GENERIC_MEAL, city)


def format_generic_stay(city: str) -> str:
    """An UnsatChristmas night (no accommodation table; a flat price): ``"Accommodation, City"``."""
    return format_place(GENERIC_STAY, city)

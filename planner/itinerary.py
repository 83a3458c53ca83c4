"""The plan's times, as data: what calendars and printed itineraries are made from.

:func:`extract_timeline` turns a solved encoding into the ``timeline`` of a result's JSON::

    {"rules": "timeline", "convention": "...", "travel_minutes": 300,
     "days": [{"day": 1, "date": "2022-03-16",
               "legs": [{"mode": "flight", "from": "Chicago", "to": "Denver", "depart": "11:15",
                         "arrive": "13:45", "arrive_next_day": false, "minutes": 150, "cost": 468.0,
                         "flight_number": "F1472308", ...}],
               "items": [{"kind": "dinner", "name": "…", "city": "Denver", "start": "18:00",
                          "end": "19:00", "window": ["18:00", "22:00"]}, ...]}, ...],
     "stays": [{"name": "…", "city": "Denver", "check_in": "2022-03-16", "check_out": "2022-03-18",
                "nights": 2, "cost": 560.0, "room_type": "…", "house_rules": ["No parties"], ...}]}

Times are **floating local times** (the database has no time zones): a flight leaves and lands
at its local times, a drive arrives its duration after it leaves. Under the timeline rules every
meal and sight has a slot (``start``/``end``) inside its window (:data:`~tripsmt.planner.rules.WINDOWS`)
while the traveller is in its city; under TravelPlanner's rules an item that fits nowhere in time
has none. :func:`alternative` describes another objective's best plan for the trade-off line.
"""

from __future__ import annotations

import itertools
import math
from typing import Any

import z3

from tripsmt.planner.clock import duration_words, hhmm
from tripsmt.planner.encode.legs import legs
from tripsmt.planner.rules import DRIVING_MODES, WINDOWS

CONVENTION = ("floating local times: the database has no time zones; a flight leaves and lands at its local "
              "times, a drive or taxi arrives its duration after it leaves")
#: the order a day's items are written in the plan, and the times a stay day prefers for them
ITEM_KINDS = ("breakfast", "attraction", "lunch", "dinner")
PREFERRED = {"breakfast": 8 * 60, "attraction": 10 * 60, "lunch": 12 * 60 + 30, "dinner": 19 * 60}
DAY_END = 24 * 60


def chosen_options(p, model: z3.ModelRef) -> list:
    """The transport option each leg takes in ``model``."""
    return [next(o for o in opts if z3.is_true(model.eval(o.var, model_completion=True))) for opts in legs(p)]


def schedule(kinds: list[str], start: int, end: int) -> dict[str, tuple[int, int]] | None:
    """Slots for ``kinds`` (items of :data:`~tripsmt.planner.rules.WINDOWS`) one after the other
    between ``start`` and ``end``, each inside its window: at the preferred times where they fit,
    else as early as they can be; None when no order fits them all."""
    for prefer in (True, False):
        for order in itertools.permutations(kinds):
            slots, cursor = {}, start
            for kind in order:
                w = WINDOWS[kind]
                begin = max(cursor, w.start, PREFERRED[kind] if prefer else w.start)
                if begin + w.minutes > min(w.end, end):
                    break
                slots[kind] = (begin, begin + w.minutes)
                cursor = begin + w.minutes
            else:
                return slots
    return None


def _leg(o) -> dict[str, Any]:
    out: dict[str, Any] = {
        "mode": o.mode, "from": o.origin, "to": o.destination,
        "depart": hhmm(o.depart_minute), "arrive": hhmm(o.arrival_minute),
        "arrive_next_day": o.arrival_minute >= DAY_END, "minutes": o.minutes, "cost": o.cost / 100,
    }
    if o.flight is not None:
        out.update(flight_number=o.flight.flight_number, airline=o.flight.airline)
    if o.drive is not None:
        out.update(duration=o.drive.duration, distance_km=o.drive.distance_km)
    return out


def _entry(text: Any, cities: list[str]) -> tuple[str, str] | None:
    """``"Name, City"`` -> (name, city) for one of the day's cities, as the planner wrote it."""
    text = str(text or "-").removesuffix(";")
    for city in cities:
        if text.endswith(", " + city):
            return text[: -len(", " + city)], city
    return None


def extract_timeline(p, model: z3.ModelRef, plan: list[dict]) -> dict[str, Any]:
    """The times of the plan ``model`` describes (``plan``: its records, from ``extract_plan``)."""
    spec = p.spec
    t = [model.eval(d, model_completion=True).as_long() for d in p.v["leg_day"]]
    chosen = chosen_options(p, model)
    days = []
    for d, rec in enumerate(plan):
        entry: dict[str, Any] = {"day": d + 1, "date": spec.date[d] if d < len(spec.date) else None,
                                 "legs": [], "items": []}
        if d in t:
            o = chosen[t.index(d)]
            entry["legs"].append(_leg(o))
            segments = [(o.origin, 0, o.depart_minute), (o.destination, o.arrival_minute, DAY_END)]
        else:
            segments = [(str(rec.get("current_city")), 0, DAY_END)]
        cities = [c for c, _, _ in segments]
        placed = {kind: _entry(rec.get(kind), cities) for kind in ITEM_KINDS}
        slots: dict[str, tuple[int, int]] = {}
        for city, begin, end in segments:
            here = [k for k in ITEM_KINDS if placed[k] is not None and placed[k][1] == city]
            slots.update(schedule(here, begin, end) or {})
        for kind in ITEM_KINDS:
            if placed[kind] is None:
                continue
            item: dict[str, Any] = {"kind": kind, "name": placed[kind][0], "city": placed[kind][1]}
            if kind in slots:
                w = WINDOWS[kind]
                item.update(start=hhmm(slots[kind][0]), end=hhmm(slots[kind][1]), window=[hhmm(w.start), hhmm(w.end)])
            entry["items"].append(item)
        days.append(entry)
    legs_ = [leg for d in days for leg in d["legs"]]
    return {"rules": p.rules, "convention": CONVENTION, "travel_minutes": sum(o.minutes for o in chosen),
            "travel": travel_words(legs_), "days": days, "stays": _stays(p, model, plan)}


def _stays(p, model: z3.ModelRef, plan: list[dict]) -> list[dict[str, Any]]:
    """Each stay: consecutive nights at one place, with its name, rules and cost."""
    spec = p.spec
    chosen = {}
    for c in p.v.get("stays", {}):
        picked = p.v["stays"][c].chosen(model)
        if picked:
            chosen[c] = picked[0]
    night_price = p.db.meta_number("night_price_per_person")
    out: list[dict[str, Any]] = []
    for d, rec in enumerate(plan):
        text = str(rec.get("accommodation") or "-")
        if text == "-":
            continue
        if out and out[-1]["text"] == text and out[-1]["last"] == d - 1:
            out[-1]["nights"] += 1
            out[-1]["last"] = d
            continue
        out.append({"text": text, "first": d, "last": d, "nights": 1})
    stays = []
    for s in out:
        name, city = _entry(s["text"], list(p.v["candidates"])) or (s["text"], None)
        stay: dict[str, Any] = {
            "name": name, "city": city, "nights": s["nights"],
            "check_in": spec.date[s["first"]] if s["first"] < len(spec.date) else None,
            "check_out": spec.date[s["last"] + 1] if s["last"] + 1 < len(spec.date) else None,
        }
        a = chosen.get(city)
        if a is not None:
            rooms = math.ceil(p.people / a.maximum_occupancy)
            stay.update(cost=round(a.price * rooms * s["nights"], 2), price_per_night=a.price, rooms=rooms,
                        room_type=a.room_type, house_rules=sorted(a.rules), minimum_nights=a.minimum_nights)
        elif night_price is not None:
            stay.update(cost=night_price * p.people * s["nights"])
        stays.append(stay)
    return stays


# --------------------------------------------------------------------------- the trade-off
def travel_words(legs_: list[dict[str, Any]]) -> str:
    """How a plan travels, in words: ``"5 h flying"``, ``"41 h 35 min of driving"``,
    ``"2 h 30 min flying, 3 h by taxi"``."""
    by_mode: dict[str, int] = {}
    for leg in legs_:
        by_mode[leg["mode"]] = by_mode.get(leg["mode"], 0) + int(leg["minutes"])
    words = {"flight": "{} flying", "self-driving": "{} of driving", "taxi": "{} by taxi"}
    return ", ".join(words.get(mode, "{} by " + mode).format(duration_words(m)) for mode, m in by_mode.items()) \
        or "no travel"


def alternative(p, other, main) -> dict[str, Any]:
    """Another objective's best plan (``other``, an :class:`~tripsmt.planner.objective.Found`) beside
    the plan's (``main``): what it costs and how it travels."""
    chosen = chosen_options(p, other.model)
    legs_ = [{"mode": o.mode, "from": o.origin, "to": o.destination, "minutes": o.minutes} for o in chosen]
    return {
        "objective": other.objective.name,
        "cost": other.values["price"] / 100,
        "travel_minutes": other.values["minutes"],
        "proven_optimal": other.proven,
        "same_as_plan": other.values["price"] == main.values["price"] and other.values["minutes"] == main.values["minutes"],
        "drive_minutes": sum(o.minutes for o in chosen if o.mode in DRIVING_MODES),
        "travel": travel_words(legs_),
        "legs": legs_,
    }

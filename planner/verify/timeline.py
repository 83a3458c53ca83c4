"""tripsmt's timeline rules, checked on a plan's own text and the raw data: days that fit in a day.

The rules (:mod:`tripsmt.planner.rules`, the statement both sides read; ``docs/verifier.md``):

* ``valid_daily_driving`` - no day holds more than 12 hours of driving or taxi;
* ``valid_day_times`` - every day's meals and sights fit, one after the other, in their windows
  while the traveller is in their city: on a travel day, what is in the city left before the
  departure, what is in the city reached after the arrival. A flight leaves and lands at its
  times in the database; a drive may leave at any minute from 06:00 and arrives its duration
  later, so the check looks for the earliest departure the day's items in the city left allow;
* ``valid_stated_times`` - the times the plan states (the ``timeline`` of tripsmt's results,
  when given) agree with the data and the rules: each leg's departure and arrival (a flight's
  as in the database, a drive arriving its duration after it leaves), each meal and sight in its
  window, in its city while the traveller is there, none overlapping another. ``n/a`` without
  stated times (a leaderboard plan file has none).

Everything is read here, with this module's own code: the plan's text (which city a meal is
in, which flight), the flight's raw ``dep_time`` / ``arr_time`` / ``date`` and the drive's raw
``duration`` text from the database (:class:`~tripsmt.planner.verify.dataview.DataView`) - not
the importer's minute columns, not the encoder's options. A flight landing before it left (by
its local times) lands the next day.
"""

from __future__ import annotations

import itertools
import re
from dataclasses import dataclass
from typing import Any

from tripsmt.planner.rules import DAILY_DRIVE_LIMIT, DRIVE_EARLIEST, DRIVE_LATEST, WINDOWS
from tripsmt.planner.verify.dataview import DataView
from tripsmt.planner.verify.parse import Unreadable, attraction_items, flight_number, from_to, name_city, \
    sandbox_mode, strip_state
from tripsmt.planner.verify.verdict import CheckResult, fail, na, ok

#: the timeline checks, in the order a verdict lists them
TIMELINE_CHECKS = ("valid_daily_driving", "valid_day_times", "valid_stated_times")
DAY = 24 * 60
_CLOCK = re.compile(r"^\s*(\d{1,2}):(\d{2})\s*$")
_SPAN = re.compile(r"(\d+)\s*(day|hour|min)", re.IGNORECASE)
_MEALS = ("breakfast", "lunch", "dinner")


def clock(text: Any) -> int:
    """``"08:05"`` -> 485; :class:`Unreadable` for anything else."""
    m = _CLOCK.match(str(text or ""))
    if not m or int(m.group(1)) > 24 or int(m.group(2)) > 59:
        raise Unreadable(f"{text!r} is not a time of day")
    return int(m.group(1)) * 60 + int(m.group(2))


def span(text: Any) -> int:
    """``"20 hours 28 mins"`` -> 1228, ``"1 day 2 hours"`` -> 1560 (a drive's raw duration)."""
    parts = _SPAN.findall(str(text or ""))
    if not parts:
        raise Unreadable(f"{text!r} is not a duration")
    per = {"day": DAY, "hour": 60, "min": 1}
    return sum(int(n) * per[unit.lower()] for n, unit in parts)


def words(minutes: int) -> str:
    h, m = divmod(int(minutes), 60)
    return f"{h} h {m:02d} min" if h and m else f"{h} h" if h else f"{m} min"


def _hhmm(minute: int) -> str:
    return f"{minute // 60 % 24:02d}:{minute % 60:02d}"


@dataclass
class Leg:
    """One day's transportation, as the verifier reads it."""

    day: int  # 1-based
    mode: str  # "Flight" | "Self-driving" | "Taxi"
    origin: str
    destination: str
    depart: int | None = None  # flights: from the database; drives: found by the check
    arrive: int | None = None
    minutes: int | None = None  # drives: the raw duration
    elapsed: int | None = None  # time on the way: a drive's duration, a flight's elapsed time


@dataclass
class Item:
    day: int
    kind: str  # "breakfast" | "lunch" | "dinner" | "attraction"
    name: str
    city: str


def _legs_and_items(spec: Any, records: list, view: DataView) -> tuple[dict[int, Leg], dict[int, list[Item]]]:
    legs: dict[int, Leg] = {}
    items: dict[int, list[Item]] = {}
    for i, rec in enumerate(records[: int(spec.days)]):
        if not isinstance(rec, dict):
            raise Unreadable(f"day {i + 1} is not a day record")
        day = i + 1
        text = str(rec.get("transportation") or "-")
        mode = sandbox_mode(text) if text != "-" else None
        if mode is not None:
            pair = from_to(text) or from_to(str(rec.get("current_city") or ""))
            if pair is None:
                raise Unreadable(f"day {day} transportation names no 'from A to B'")
            a, b = strip_state(pair[0]).strip(), strip_state(pair[1]).strip()
            legs[day] = _leg(day, mode, a, b, text, spec, view)
        found = []
        for kind in _MEALS:
            read = name_city(str(rec.get(kind) or "-")) if rec.get(kind) not in (None, "", "-") else None
            if read:
                found.append(Item(day, kind, read[0], read[1]))
        sights = rec.get("attraction")
        if sights not in (None, "", "-"):
            for piece in attraction_items(str(sights)):
                read = name_city(piece)
                if read:
                    found.append(Item(day, "attraction", read[0], read[1]))
        items[day] = found
    return legs, items


def _leg(day: int, mode: str, a: str, b: str, text: str, spec: Any, view: DataView) -> Leg:
    if mode != "Flight":
        drive = view.drive(a, b)
        if drive is None:
            raise Unreadable(f"day {day}: no drive from {a} to {b} in the database")
        return Leg(day, mode, a, b, minutes=span(drive.duration), elapsed=span(drive.duration))
    number = (flight_number(text) or "").strip()
    rows = view.flights(number, a, b)
    if not rows:
        raise Unreadable(f"day {day}: no flight {number} from {a} to {b} in the database")
    date = spec.date[day - 1] if day - 1 < len(spec.date) else None
    row = next((f for f in rows if f.date == date), None)
    if row is None:  # a weekly schedule (UnsatChristmas): the row of that weekday
        import datetime as _dt

        weekday = _dt.date.fromisoformat(date).weekday() if date else None
        row = next((f for f in rows if f.date is None and f.weekday == weekday), rows[0])
    depart, arrive = clock(row.dep_time), clock(row.arr_time)
    if arrive < depart:  # landing before leaving, in local times: the next day
        arrive += DAY
    try:  # the elapsed time as recorded (the local times may be in two time zones)
        elapsed = span(row.duration)
    except Unreadable:
        elapsed = arrive - depart
    return Leg(day, mode, a, b, depart, arrive, elapsed=elapsed)


def schedule(kinds: list[str], start: int, end: int) -> tuple[int, dict[int, tuple[int, int]]] | None:
    """The earliest every item of ``kinds`` can be done with, one after the other, each inside its
    window, between ``start`` and ``end``: (when the last ends, {position: slot}); None when no
    order fits. Every order is tried (a day holds a handful of items)."""
    best = None
    for order in set(itertools.permutations(range(len(kinds)))):
        cursor, slots = start, {}
        for n in order:
            w = WINDOWS[kinds[n]]
            begin = max(cursor, w.start)
            if begin + w.minutes > min(w.end, end):
                break
            slots[n] = (begin, begin + w.minutes)
            cursor = begin + w.minutes
        else:
            if best is None or cursor < best[0]:
                best = (cursor, slots)
    return best


def _same(a: str, b: str) -> bool:
    return strip_state(a).strip() == strip_state(b).strip()


def daily_driving(spec: Any, records: list, view: DataView) -> CheckResult:
    legs, _ = _legs_and_items(spec, records, view)
    bad = []
    for leg in legs.values():
        if leg.minutes is None:
            continue
        what = "self-driving" if leg.mode == "Self-driving" else "taxi"
        if leg.minutes > DAILY_DRIVE_LIMIT:  # (12 hours always fit between 06:00 and 23:00)
            bad.append(f"day {leg.day}: {words(leg.minutes)} of {what} ({leg.origin} to {leg.destination}), "
                       f"more than {words(DAILY_DRIVE_LIMIT)} in a day")
    return fail("; ".join(bad)) if bad else ok()


def day_times(spec: Any, records: list, view: DataView) -> CheckResult:
    legs, items = _legs_and_items(spec, records, view)
    bad = []
    for day, found in items.items():
        leg = legs.get(day)
        if leg is None:
            if found and schedule([x.kind for x in found], 0, DAY) is None:
                bad.append(f"day {day}: {_listing(found)} do not fit in their windows in one day")
            continue
        old = [x for x in found if _same(x.city, leg.origin)]
        new = [x for x in found if _same(x.city, leg.destination) and x not in old]
        before = schedule([x.kind for x in old], 0, DAY)
        if old and before is None:
            bad.append(f"day {day}: {_listing(old)} in {leg.origin} do not fit in their windows")
            continue
        depart = leg.depart
        if leg.minutes is not None:  # a drive leaves when the city left's items are done
            depart = max(DRIVE_EARLIEST, before[0] if old else 0)
            leg.arrive = depart + leg.minutes
            if old and leg.arrive > DRIVE_LATEST and leg.minutes <= DRIVE_LATEST - DRIVE_EARLIEST:
                bad.append(f"day {day}: after {_listing(old)} in {leg.origin}, the {words(leg.minutes)} drive "
                           f"would arrive after {_hhmm(DRIVE_LATEST)}")
                continue
        elif old and before[0] > depart:
            bad.append(f"day {day}: {_listing(old)} in {leg.origin} cannot be done before the "
                       f"{_hhmm(depart)} departure")
        arrive = leg.arrive
        if new and schedule([x.kind for x in new], arrive, DAY) is None:
            bad.append(f"day {day}: {_listing(new)} in {leg.destination} cannot be done after arriving "
                       f"at {_hhmm(arrive)}{' the next day' if arrive >= DAY else ''}")
    return fail("; ".join(bad)) if bad else ok()


def _listing(found: list[Item]) -> str:
    return ", ".join(f"{x.kind} at {x.name}" for x in found)


def stated_times(spec: Any, records: list, view: DataView, times: Any) -> CheckResult:
    """The plan's stated times (a result's ``timeline``) against the data and the rules."""
    if not times:
        return na("the plan states no times")
    if not isinstance(times, dict) or not isinstance(times.get("days"), list) or \
            not all(isinstance(e, dict) and isinstance(e.get("legs", []), list) and isinstance(e.get("items", []), list)
                    and all(isinstance(x, dict) for x in [*e.get("legs", []), *e.get("items", [])])
                    for e in times["days"]):
        raise Unreadable("the stated times are not a timeline (a 'days' list of days with 'legs' and 'items')")
    legs, items = _legs_and_items(spec, records, view)
    bad = []
    for entry in times["days"]:
        day = entry.get("day")
        if not isinstance(day, int):
            raise Unreadable(f"a stated day has no day number ({day!r})")
        stated_legs = entry.get("legs") or []
        leg = legs.get(day)
        if bool(stated_legs) != bool(leg) or len(stated_legs) > 1:
            bad.append(f"day {day}: the times state {len(stated_legs)} legs, the plan {int(bool(leg))}")
            continue
        segments = [(None, 0, DAY)]
        if leg is not None:
            s = stated_legs[0]
            depart = clock(s.get("depart"))
            arrive = clock(s.get("arrive")) + (DAY if s.get("arrive_next_day") else 0)
            if not (_same(str(s.get("from")), leg.origin) and _same(str(s.get("to")), leg.destination)):
                bad.append(f"day {day}: the times state {s.get('from')} to {s.get('to')}, the plan "
                           f"{leg.origin} to {leg.destination}")
            if leg.minutes is None:  # a flight: its database times
                if (depart, arrive) != (leg.depart, leg.arrive):
                    bad.append(f"day {day}: flight stated {_hhmm(depart)}-{_hhmm(arrive)}, the database "
                               f"has {_hhmm(leg.depart)}-{_hhmm(leg.arrive)}")
            else:
                if arrive != depart + leg.minutes:
                    bad.append(f"day {day}: a {words(leg.minutes)} drive stated {_hhmm(depart)}-{_hhmm(arrive)}")
                if depart < DRIVE_EARLIEST or arrive > DRIVE_LATEST:
                    bad.append(f"day {day}: the drive is stated {_hhmm(depart)}-{_hhmm(arrive)}, outside "
                               f"{_hhmm(DRIVE_EARLIEST)}-{_hhmm(DRIVE_LATEST)}")
            segments = [(leg.origin, 0, depart), (leg.destination, arrive, DAY)]
        slots = []
        for it in entry.get("items") or []:
            if "start" not in it:
                continue
            kind, start, end = it.get("kind"), clock(it.get("start")), clock(it.get("end"))
            end += DAY if end < start else 0
            w = WINDOWS.get(kind)
            planned = [x for x in items.get(day, []) if x.kind == kind and x.name == it.get("name")
                       and _same(x.city, str(it.get("city")))]
            if w is None or not planned:
                bad.append(f"day {day}: the times name {kind} at {it.get('name')}, which the plan does not have")
                continue
            if start < w.start or end > w.end or end - start < w.minutes:
                bad.append(f"day {day}: {kind} stated {_hhmm(start)}-{_hhmm(end)}, outside its window "
                           f"{_hhmm(w.start)}-{_hhmm(w.end)} or shorter than {words(w.minutes)}")
            city = str(it.get("city"))
            if not any((c is None or _same(c, city)) and lo <= start and end <= hi for c, lo, hi in segments):
                bad.append(f"day {day}: {kind} in {city} at {_hhmm(start)} while the traveller is not there")
            slots.append((start, end, kind))
        slots.sort()
        for (_, e1, k1), (s2, _, k2) in itertools.pairwise(slots):
            if s2 < e1:
                bad.append(f"day {day}: {k1} and {k2} overlap")
    return fail("; ".join(bad)) if bad else ok()


def travel_minutes(spec: Any, records: Any, view: DataView) -> int | None:
    """A plan's time on the way, door to door: each flight's elapsed time as recorded, each drive's
    and taxi's duration as imported; None when a leg cannot be read. The same ruler for any
    plan (tripsmt's, an annotator's): the figures of ``tripsmt bench annotated``."""
    try:
        legs, _ = _legs_and_items(spec, records if isinstance(records, list) else [], view)
    except Unreadable:
        return None
    return sum(leg.elapsed or 0 for leg in legs.values())


def check_timeline(spec: Any, records: Any, view: DataView, times: Any = None) -> dict[str, CheckResult]:
    """Every timeline check of one plan; a plan that cannot be read fails each with the reason."""
    from tripsmt.planner.verify.commonsense import run

    records = records if isinstance(records, list) else []
    checks = {
        "valid_daily_driving": lambda _: daily_driving(spec, records, view),
        "valid_day_times": lambda _: day_times(spec, records, view),
        "valid_stated_times": lambda _: stated_times(spec, records, view, times),
    }
    return {name: run(fn, None, name) for name, fn in checks.items()}

"""The plan as an iCalendar file (RFC 5545), written with the ``icalendar`` library.

One event per flight (departure to arrival) and per drive or taxi leg (from its start for its
duration); meals and sights at their slots when the plan has them, else as all-day entries of
their day; each stay as an all-day event over its nights; and one all-day event per day with
the day's summary and cost. Times are **floating** local times (no ``TZID``, no ``Z``): the
database has no time zones, and a floating time shows as the same clock time wherever the
calendar is opened, as a travel plan's times should. The calendar's description says so, and
gives the verifier's verdict and the total.

UIDs derive from the plan's content (a digest of its day records, the event's kind, day and
position): exporting the same plan again gives the same UIDs, so a calendar that imports the
file twice updates its events instead of doubling them.
"""

from __future__ import annotations

from datetime import date, datetime, time, timedelta, timezone

import icalendar

from tripsmt.planner import __version__
from tripsmt.planner.clock import duration_words
from tripsmt.planner.export import Format, register
from tripsmt.planner.export.document import Day, Entry, Leg, Stay, TripDoc
from tripsmt.planner.render import money

PRODID = f"-//tripsmt//tripsmt {__version__}//EN"
DOMAIN = "tripsmt.invalid"  # UIDs' right-hand side: no host of anyone's
KIND_WORDS = {"breakfast": "Breakfast", "lunch": "Lunch", "dinner": "Dinner", "attraction": "Visit"}
MODE_WORDS = {"flight": "Flight", "self-driving": "Drive", "taxi": "Taxi"}


def _at(day: date, hhmm: str) -> datetime:
    h, m = hhmm.split(":")
    return datetime.combine(day, time(int(h) % 24, int(m)))


def verdict_words(doc: TripDoc) -> str:
    if doc.verified:
        return "VERIFIED: the independent verifier passed every check"
    why = "; ".join(f"{k}: {v}" for k, v in doc.reasons.items()) or "the verifier did not pass it"
    return f"NOT VERIFIED (exported with --unverified): {why}"


def total_words(doc: TripDoc) -> str:
    total = "unknown (some costs are unknown)" if doc.total is None else money(doc.total)
    budget = "" if doc.budget is None else f" (budget {money(doc.budget)})"
    return f"Total: {total}{budget}"


def description(doc: TripDoc) -> str:
    """The calendar's description: the trip, the verdict, the total and the time convention."""
    best = "" if doc.objective == "any" else f"Best for: {doc.objective}" + (
        f" ({doc.objective_words})" if doc.objective_words else "") + (
        "" if doc.optimal else ", the best found in time, not proven") + ".\n"
    return (f"tripsmt plan: {doc.route}, {doc.start.isoformat()} to {doc.end.isoformat()}.\n"
            f"{verdict_words(doc)}.\n{total_words(doc)}.\n{best}"
            f"Times: {doc.convention}.")


class _Calendar:
    def __init__(self, doc: TripDoc, stamp: datetime):
        self.doc = doc
        self.stamp = stamp
        self.cal = icalendar.Calendar()
        self.cal.add("prodid", PRODID)
        self.cal.add("version", "2.0")
        self.cal.add("calscale", "GREGORIAN")
        name = f"Trip: {doc.route}" + ("" if doc.verified else " (NOT VERIFIED)")
        self.cal.add("name", name)
        self.cal.add("x-wr-calname", icalendar.vText(name))
        self.cal.add("description", description(doc))
        self.cal.add("x-wr-caldesc", icalendar.vText(description(doc)))

    def event(self, uid: str, summary: str, start: date | datetime, end: date | datetime, text: str,
              category: str, location: str | None = None) -> None:
        ev = icalendar.Event()
        ev.add("uid", f"{self.doc.key}-{uid}@{DOMAIN}")
        ev.add("dtstamp", self.stamp)
        ev.add("summary", summary)
        ev.add("dtstart", start)
        ev.add("dtend", end)
        ev.add("description", text)
        ev.add("categories", [category])
        if location:
            ev.add("location", location)
        if isinstance(start, date) and not isinstance(start, datetime):
            ev.add("transp", "TRANSPARENT")  # an all-day entry does not make the day busy
        self.cal.add_component(ev)

    # ------------------------------------------------------------------ the parts
    def leg(self, day: Day, n: int, leg: Leg) -> None:
        route = f"{leg.origin} → {leg.destination}"
        cost = "" if leg.cost is None else f"; cost {money(leg.cost)}"
        if leg.mode == "flight":
            summary = f"Flight {leg.flight_number or ''} {route}".replace("  ", " ")
            text = (f"Flight {leg.flight_number or '?'}" + (f" ({leg.airline})" if leg.airline else "")
                    + f", from {leg.origin} to {leg.destination}, departs {leg.depart}, arrives {leg.arrive}"
                    + (" the next day" if leg.arrive_next_day else "") + cost)
        else:
            took = duration_words(leg.minutes) if leg.minutes is not None else "?"
            summary = f"{MODE_WORDS.get(leg.mode, leg.mode.capitalize())} {route} ({took})"
            mode = MODE_WORDS.get(leg.mode, leg.mode.capitalize())
            text = (f"{mode} from {leg.origin} to {leg.destination}, {took}"
                    + (f"; leaves {leg.depart}, arrives {leg.arrive}" + (" the next day" if leg.arrive_next_day else "")
                       if leg.depart else "; no start time in the plan") + cost + f"\n({leg.text})")
        if leg.timed:
            start = _at(day.date, leg.depart)  # type: ignore[arg-type]
            if leg.mode == "flight" and leg.arrive:  # lands at its local clock time (zones make it differ
                # from departure + flight time)
                end = _at(day.date + timedelta(days=1 if leg.arrive_next_day else 0), leg.arrive)
            else:
                end = start + timedelta(minutes=int(leg.minutes))  # type: ignore[arg-type]
            self.event(f"day{day.number}-{leg.mode}-{n}", summary, start, end, text, leg.mode, leg.origin)
        else:
            self.event(f"day{day.number}-{leg.mode}-{n}", summary, day.date, day.date + timedelta(days=1), text,
                       leg.mode, leg.origin)

    def entry(self, day: Day, n: int, e: Entry) -> None:
        summary = f"{KIND_WORDS.get(e.kind, e.kind.capitalize())}: {e.name}"
        where = ", ".join(x for x in (e.name, e.city) if x)
        if e.timed:
            start, end = _at(day.date, e.start), _at(day.date, e.end)  # type: ignore[arg-type]
            text = f"{summary}, {e.start}–{e.end} ({where})"
            self.event(f"day{day.number}-{e.kind}-{n}", summary, start, end, text, e.kind, where)
        else:
            text = f"{summary} (day {day.number}, no time in the plan; {where})"
            self.event(f"day{day.number}-{e.kind}-{n}", summary, day.date, day.date + timedelta(days=1), text,
                       e.kind, where)

    def stay(self, n: int, s: Stay) -> None:
        where = ", ".join(x for x in (s.name, s.city) if x)
        parts = [f"{s.nights} night{'s' if s.nights != 1 else ''} at {where}",
                 f"check in {s.check_in.isoformat()}, check out {s.check_out.isoformat()}"]
        if s.room_type:
            parts.append(s.room_type)
        if s.house_rules:
            parts.append("house rules: " + ", ".join(s.house_rules))
        if s.minimum_nights:
            parts.append(f"minimum stay {s.minimum_nights} night{'s' if s.minimum_nights != 1 else ''}")
        if s.cost is not None:
            parts.append(f"cost {money(s.cost)}")
        self.event(f"stay-{n}", f"Stay: {s.name}", s.check_in, s.check_out, "; ".join(parts), "stay", where)

    def day(self, day: Day) -> None:
        cost = "cost unknown" if day.cost is None else f"cost {money(day.cost)}"
        lines = [f"Day {day.number}: {day.where} ({cost})"]
        lines += [leg.text for leg in day.legs]
        lines += [f"{KIND_WORDS.get(e.kind, e.kind)}: {e.name}" + (f" {e.start}–{e.end}" if e.timed else "")
                  for e in day.entries]
        if day.stay:
            lines.append(f"Night: {day.stay}")
        self.event(f"day{day.number}", f"Day {day.number}: {day.where}", day.date, day.date + timedelta(days=1),
                   "\n".join(lines), "day")


def render_ics(doc: TripDoc, stamp: datetime | None = None) -> str:
    """The iCalendar text of ``doc`` (``stamp``: the DTSTAMP, now in UTC by default)."""
    cal = _Calendar(doc, stamp or datetime.now(timezone.utc).replace(microsecond=0))
    for day in doc.days:
        cal.day(day)
        for n, leg in enumerate(day.legs, 1):
            cal.leg(day, n, leg)
        for n, e in enumerate(day.entries, 1):
            cal.entry(day, n, e)
    for n, s in enumerate(doc.stays, 1):
        cal.stay(n, s)
    return cal.cal.to_ical().decode("utf-8")


FORMAT = register(Format("ics", "ics", "iCalendar (RFC 5545): an event per flight, leg, meal, sight, stay and day",
                         render_ics))

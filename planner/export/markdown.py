"""The plan as a printable Markdown itinerary: a section per day, then the stays and the costs.

The text is laid out by the Jinja template ``prompts/export/itinerary.md.j2``: the design card
keeps the project's Jinja templates in ``prompts/``, rendered by the one environment of
:mod:`tripsmt.planner.prompting` (undefined names are errors), so an export template lives
there beside the model's, in its own folder. This module prepares every value (escaped for
Markdown, money and times in words) and the template only places them.

Each day lists, in the order of the day, its legs (depart–arrive) and the meals and sights that
have a slot; then those without one; then the night's place; then the day's cost as the verifier
counts it. The head says the verifier's verdict (an unverified plan says so first), the total
against the budget and the objective the plan is best for.
"""

from __future__ import annotations

import re
from typing import Any

from tripsmt.planner import __version__
from tripsmt.planner.clock import duration_words
from tripsmt.planner.export import Format, register
from tripsmt.planner.export.document import Day, Entry, Leg, TripDoc
from tripsmt.planner.render import money

TEMPLATE = "export/itinerary.md.j2"
KIND_WORDS = {"breakfast": "Breakfast", "lunch": "Lunch", "dinner": "Dinner", "attraction": "Visit"}
MODE_WORDS = {"flight": "Flight", "self-driving": "Drive", "taxi": "Taxi"}
_SPECIAL = re.compile(r"([\\`*_{}\[\]<>()#+!|~])")


def md(text: Any) -> str:
    """``text`` with Markdown's special characters escaped (and on one line; other spacing kept,
    so a name reads as the database writes it)."""
    return _SPECIAL.sub(r"\\\1", re.sub(r"\s*[\r\n]+\s*", " ", str(text)))


def cost_words(x: float | None) -> str:
    return "unknown" if x is None else money(x)


def _leg_line(leg: Leg) -> tuple[str, str]:
    """(sort key, line) for one leg."""
    route = f"{md(leg.origin)} → {md(leg.destination)}"
    cost = "" if leg.cost is None else f" — {money(leg.cost)}"
    if leg.mode == "flight":
        what = f"Flight {md(leg.flight_number or '?')}" + (f" ({md(leg.airline)})" if leg.airline else "")
        what += f", {route}"
    else:
        took = duration_words(leg.minutes) if leg.minutes is not None else "duration unknown"
        what = f"{MODE_WORDS.get(leg.mode, md(leg.mode))} {route}, {took}"
    if leg.depart is None:
        return "~", f"{what} (no start time in the plan){cost}"
    arrive = f"{leg.arrive}" + (" next day" if leg.arrive_next_day else "")
    return leg.depart, f"**{leg.depart}–{arrive}** {what}{cost}"


def _entry_line(e: Entry) -> tuple[str, str]:
    where = f"{md(e.name)}" + (f", {md(e.city)}" if e.city else "")
    what = f"{KIND_WORDS.get(e.kind, md(e.kind))}: {where}"
    if e.timed:
        return e.start or "", f"**{e.start}–{e.end}** {what}"
    return "~", what


def _day(day: Day) -> dict[str, Any]:
    lines = [_leg_line(leg) for leg in day.legs] + [_entry_line(e) for e in day.entries]
    timed = sorted((x for x in lines if x[0] != "~"), key=lambda x: x[0])
    return {
        "number": day.number,
        "date": f"{day.date:%A} {day.date.isoformat()}",
        "where": md(day.where),
        "lines": [line for _, line in timed] + [line for key, line in lines if key == "~"],
        "stay": md(day.stay) if day.stay else None,
        "cost": cost_words(day.cost),
    }


def context(doc: TripDoc) -> dict[str, Any]:
    """The template's values for ``doc``."""
    left = ""
    if doc.budget is not None and doc.total is not None:
        diff = float(doc.budget) - float(doc.total)
        left = f"{money(diff)} left" if diff >= 0 else f"{money(-diff)} OVER the budget"
    best = ""
    if doc.objective and doc.objective != "any":
        best = md(doc.objective) + (f" — {md(doc.objective_words)}" if doc.objective_words else "")
        best += " (proven best)" if doc.optimal else " (the best found in time, not proven)"
    elif doc.objective == "any":
        best = "no objective (the first plan the solver found)"
    return {
        "route": md(doc.route),
        "dates": f"{doc.start.isoformat()} to {doc.end.isoformat()}",
        "people": (f"{doc.people} traveller{'s' if doc.people != 1 else ''}" if doc.people else ""),
        "verified": doc.verified,
        "reasons": md("; ".join(f"{k}: {v}" for k, v in doc.reasons.items()) or "the verifier did not pass it"),
        "total": cost_words(doc.total),
        "budget": money(doc.budget) if doc.budget is not None else "",
        "left": left,
        "best": best,
        "convention": "Times are " + md(doc.convention) + ".",
        "days": [_day(d) for d in doc.days],
        "stays": [{
            "name": md(s.name), "city": md(s.city or ""), "nights": s.nights, "check_in": s.check_in.isoformat(),
            "check_out": s.check_out.isoformat(), "room": md(s.room_type or ""),
            "rules": md(", ".join(s.house_rules)), "cost": cost_words(s.cost),
        } for s in doc.stays],
        "tool": f"tripsmt {__version__}",
    }


def render_markdown(doc: TripDoc) -> str:
    from tripsmt.planner.prompting import render

    text = render(TEMPLATE, **context(doc))
    return re.sub(r"\n{3,}", "\n\n", text)


FORMAT = register(Format("md", "md", "Markdown: a printable day-by-day itinerary", render_markdown))

"""Checks of an exported file against the plan's own JSON, read back with independent readers.

The calendar is parsed by the ``ical`` library (a test dependency, another project than the
``icalendar`` that writes it); what it should hold is read here from the plan's JSON (its day
records, ``timeline`` and ``verification``) without the exporter's own reading
(:mod:`tripsmt.planner.export.document`).
"""

from __future__ import annotations

import re
from collections import Counter
from datetime import date, datetime, timedelta

from ical.calendar_stream import IcsCalendarStream

from tripsmt.planner import __version__

MONEY = re.compile(r"\$([\d,]+(?:\.\d\d)?)")


def amount(text: str) -> float:
    return float(text.replace(",", ""))


def money_words(x: float) -> str:
    return f"${x:,.0f}" if float(x).is_integer() else f"${x:,.2f}"


def clock(day: date, hhmm: str) -> datetime:
    h, m = map(int, hhmm.split(":"))
    return datetime(day.year, day.month, day.day, h, m)


def entries(rec: dict, kind: str) -> list[str]:
    """The names a day record gives for ``kind`` (attractions split at ';'), without the city."""
    raw = str(rec.get(kind) or "-")
    parts = [p.strip() for p in raw.split(";")] if kind == "attraction" else [raw.strip()]
    return [p.rpartition(", ")[0] or p for p in parts if p and p != "-"]


def read_ics(text: str):
    return IcsCalendarStream.calendar_from_ics(text)


def calendar_description(cal) -> str:
    desc = cal.description or ""
    return "\n".join(desc) if isinstance(desc, list) else desc


def check_ics(text: str, data: dict) -> dict:
    """Assert that the calendar ``text`` holds exactly the plan ``data`` (the JSON of solve/plan
    --json); returns ``{uid: summary}`` for comparing exports."""
    cal = read_ics(text)
    assert "tripsmt" in cal.prodid and __version__ in cal.prodid, cal.prodid
    records = data["plan"]
    timeline = data["timeline"]
    dates = [date.fromisoformat(d["date"]) for d in timeline["days"]]
    assert len(dates) == len(records)
    events = list(cal.events)
    uids = [e.uid for e in events]
    assert len(set(uids)) == len(uids), "UIDs repeat"
    by_cat: dict[str, list] = {}
    for e in events:
        assert len(e.categories) == 1, e.categories
        by_cat.setdefault(e.categories[0], []).append(e)
        for t in (e.dtstart, e.dtend):
            assert not isinstance(t, datetime) or t.tzinfo is None, f"{e.summary}: not a floating time"

    # every day of the plan, once, as an all-day entry on its date
    days = sorted(by_cat.get("day", []), key=lambda e: e.dtstart)
    assert [e.dtstart for e in days] == dates
    assert all(e.dtend == e.dtstart + timedelta(days=1) for e in days)

    # one event per flight and per drive/taxi leg, at the plan's times
    expected_legs = Counter()
    for d, tday in zip(dates, timeline["days"]):
        for leg in tday["legs"]:
            start = clock(d, leg["depart"])
            if leg["mode"] == "flight":
                # at its local arrival time (across time zones, not departure + flight time)
                end = clock(d + timedelta(days=1 if leg["arrive_next_day"] else 0), leg["arrive"])
                assert end > start
            else:
                end = start + timedelta(minutes=leg["minutes"])
            expected_legs[(leg["mode"], start, end, leg.get("flight_number"), money_words(leg["cost"]))] += 1
    got_legs = Counter()
    for mode in ("flight", "self-driving", "taxi"):
        for e in by_cat.get(mode, []):
            number = re.search(r"Flight (\S+)", e.summary)
            costs = MONEY.findall(e.description or "")
            got_legs[(mode, e.dtstart, e.dtend, number.group(1) if number else None,
                      f"${costs[-1]}" if costs else None)] += 1
            if mode != "flight":
                assert "→" in e.summary
    assert got_legs == expected_legs

    # meals and sights: at their slot where the timeline has one, else an all-day entry of their day
    expected_items = Counter()
    for d, rec, tday in zip(dates, records, timeline["days"]):
        slots = {(it["kind"], it["name"]): it for it in tday["items"] if it.get("start")}
        for kind in ("breakfast", "attraction", "lunch", "dinner"):
            for name in entries(rec, kind):
                it = slots.get((kind, name))
                when = (clock(d, it["start"]), clock(d, it["end"])) if it else (d, d + timedelta(days=1))
                expected_items[(kind, name, *when)] += 1
    got_items = Counter()
    for kind in ("breakfast", "attraction", "lunch", "dinner"):
        for e in by_cat.get(kind, []):
            got_items[(kind, e.summary.split(": ", 1)[1], e.dtstart, e.dtend)] += 1
    assert got_items == expected_items

    # one stay per run of nights, all day over its nights, with its name, rules and cost
    stays = sorted(by_cat.get("stay", []), key=lambda e: e.dtstart)
    assert len(stays) == len(timeline["stays"])
    for e, s in zip(stays, sorted(timeline["stays"], key=lambda s: s["check_in"])):
        assert e.dtstart == date.fromisoformat(s["check_in"])
        assert e.dtend == e.dtstart + timedelta(days=s["nights"])
        assert s["name"] in e.summary
        for rule in s.get("house_rules") or []:
            assert rule in e.description
        if s.get("cost") is not None:
            assert money_words(s["cost"]) in e.description
    cities = {s["city"] for s in timeline["stays"]}
    assert len(stays) >= len(cities)

    # nothing else in the calendar
    known = {"day", "flight", "self-driving", "taxi", "breakfast", "attraction", "lunch", "dinner", "stay"}
    assert set(by_cat) <= known, set(by_cat) - known

    # the verdict and the total in the calendar's description
    desc = calendar_description(cal)
    total = data["verification"]["total_cost"]
    m = re.search(r"Total: \$([\d,]+(?:\.\d\d)?)", desc)
    assert m and amount(m.group(1)) == total, desc
    if data["verified"]:
        assert "VERIFIED" in desc and "NOT VERIFIED" not in desc
    else:
        assert "NOT VERIFIED" in desc
    assert "floating local times" in desc
    return {e.uid: e.summary for e in events}


def check_markdown(text: str, data: dict) -> None:
    """Assert that the itinerary ``text`` shows every day of the plan ``data`` with its date, its
    places, meals, sights, night and cost (the verifier's lines), and the same total."""
    records = data["plan"]
    verification = data["verification"]
    dates = [d["date"] for d in data["timeline"]["days"]] if data.get("timeline") else (data.get("spec") or {})["date"]
    per_day: dict[int, float] = {}
    for line in verification["costs"]:
        per_day[line["day"]] = per_day.get(line["day"], 0.0) + line["amount"]
    heads = re.findall(r"^## Day (\d+) · \w+ (\S+) · (.+)$", text, flags=re.M)
    assert [int(n) for n, _, _ in heads] == list(range(1, len(records) + 1)), heads
    sections = re.split(r"^## ", text, flags=re.M)
    day_sections = [s for s in sections if s.startswith("Day ")]
    for (n, when, where), section, rec in zip(heads, day_sections, records):
        n = int(n)
        assert when == dates[n - 1]
        city = str(rec["current_city"])
        m = re.fullmatch(r"from (.+?) to (.+)", city)
        unescape = re.sub(r"\\(.)", r"\1", section)
        for place in (m.groups() if m else (city,)):
            assert place in re.sub(r"\\(.)", r"\1", where), (place, where)
        for kind in ("breakfast", "attraction", "lunch", "dinner", "accommodation"):
            for name in entries(rec, kind):
                assert name in unescape, (n, kind, name)
        for leg in (data.get("timeline") or {}).get("days", [{}] * len(records))[n - 1].get("legs", []):
            assert f"**{leg['depart']}–{leg['arrive']}" in section, (n, leg)
            if leg.get("flight_number"):
                assert leg["flight_number"] in section
        costs = re.findall(rf"Day {n} costs \*\*\$([\d,.]+)\*\*", section)
        assert costs and amount(costs[0]) == round(per_day.get(n, 0.0), 2), (n, costs, per_day.get(n))
        row = re.search(rf"^\| {n} · \w+ {when} \| \$([\d,.]+) \|$", text, flags=re.M)
        assert row and amount(row.group(1)) == round(per_day.get(n, 0.0), 2)
    totals = re.findall(r"\*\*Total: \$([\d,.]+)\*\*|\| \*\*Total\*\* \| \*\*\$([\d,.]+)\*\* \|", text)
    found = [amount(a or b) for a, b in totals]
    assert len(found) == 2 and all(t == verification["total_cost"] for t in found), (found, verification["total_cost"])
    assert abs(sum(per_day.values()) - verification["total_cost"]) < 0.01
    if data["verified"]:
        assert "**Verified:**" in text and "NOT VERIFIED" not in text
    else:
        assert "NOT VERIFIED" in text

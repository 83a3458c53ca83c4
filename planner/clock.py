"""Dates, times of day and durations, parsed and written one way on the planner side.

The verifier keeps its own parsing (it must share no code with the planner); everything else
(spec validation, importers, the database writer, the data tools, plan text) uses these.

* dates are ISO ``YYYY-MM-DD`` exactly: Python 3.11's ``date.fromisoformat`` also takes
  ``20220316`` and ``2022-W11-3``, which the database (dates stored as ``YYYY-MM-DD`` text)
  would never match;
* a time of day is ``h:mm`` or ``hh:mm`` (hour 24 allowed: some sources write midnight so),
  as minutes after midnight, written back as ``hh:mm``;
* a duration is text such as ``10 hours 55 mins``, ``1 day 3 hours`` or ``6hr45min``.
"""

from __future__ import annotations

import datetime as _dt
import re

_ISO_DATE = re.compile(r"\d{4}-\d{2}-\d{2}")
_TIME_OF_DAY = re.compile(r"\s*(\d{1,2}):(\d{2})\s*")
_DURATION_PART = re.compile(r"(\d+)\s*(days?|d\b|hours?|hrs?|h\b|mins?|minutes?|m\b)")
MINUTES_PER_DAY = 1440


def iso_date(text: object) -> _dt.date:
    """``"2022-03-16"`` -> ``date(2022, 3, 16)``; ValueError for anything else (other ISO forms too)."""
    t = text.strip() if isinstance(text, str) else None
    if t is None or not _ISO_DATE.fullmatch(t):
        raise ValueError(f"{text!r} is not a date written YYYY-MM-DD")
    try:
        return _dt.date.fromisoformat(t)
    except ValueError:
        raise ValueError(f"{text!r} is not a valid date") from None


def is_iso_date(text: object) -> bool:
    try:
        iso_date(text)
    except ValueError:
        return False
    return True


def minute_of_day(hhmm: str) -> int:
    """``"8:05"`` or ``"08:05"`` -> 485 (hours up to 24: ``"24:00"`` -> 1440). ValueError on anything else."""
    m = _TIME_OF_DAY.fullmatch(hhmm or "")
    if not m:
        raise ValueError(f"not a time of day: {hhmm!r}")
    h, mi = int(m.group(1)), int(m.group(2))
    if h > 24 or mi > 59:
        raise ValueError(f"not a time of day: {hhmm!r}")
    return h * 60 + mi


def hhmm(minute: int) -> str:
    """A minute of the day (any int: taken modulo a day) -> ``"08:05"``."""
    minute %= MINUTES_PER_DAY
    return f"{minute // 60:02d}:{minute % 60:02d}"


def parse_duration_minutes(text: str) -> int:
    """``"10 hours 55 mins"``, ``"1 day 3 hours"``, ``"0 hours 47 minutes"``, ``"6hr45min"`` -> minutes."""
    if text is None:
        raise ValueError("no duration")
    t = text.strip().lower()
    if not t:
        raise ValueError("empty duration")
    parts = _DURATION_PART.findall(t)
    if not parts:
        raise ValueError(f"not a duration: {text!r}")
    if any(len(number) > 7 for number, _ in parts):
        raise ValueError(f"not a duration a trip can take: {text!r}")
    per_unit = {"d": MINUTES_PER_DAY, "h": 60, "m": 1}
    return sum(int(number) * per_unit[unit[0]] for number, unit in parts)


def duration_words(minutes: int) -> str:
    """Minutes for people: ``720`` -> ``"12 h"``, ``1228`` -> ``"20 h 28 min"``, ``45`` -> ``"45 min"``."""
    h, m = divmod(int(round(minutes)), 60)
    if not h:
        return f"{m} min"
    return f"{h} h" + (f" {m:02d} min" if m else "")

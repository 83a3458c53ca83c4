"""The bounds of every number and date tripsmt takes in, and the one way each is read.

A value outside its bounds is refused with its name and the bounds, wherever it comes from (a
spec field, a query line, a saved session, a command-line option, a database row): a budget of
1e308 dollars, 2000-digit traveller counts, a year 9999 start or an infinite timeout would
otherwise overflow an integer type, a date or the solver's arithmetic far from where they were
given. Text is read as a number only when it is plain ASCII digits (``"3"``, ``"-2"``,
``"1500.5"``, ``"$1,500"`` for money): ``"3²"``, ``"٣"`` or ``"1e999"`` are not numbers of days.
"""

from __future__ import annotations

import datetime as _dt
import math
import re
from typing import Any

from tripsmt.planner.errors import SpecError, TripsmtError

#: a trip's length, travellers, cities and budget (TravelPlanner plans 3-7 days, people 1-8)
MAX_DAYS = 30
MAX_PEOPLE = 100
MAX_CITIES = 10
MAX_BUDGET = 1_000_000_000_000_000  # a quadrillion: absurd, yet within the encoder's cents arithmetic
#: the years a trip may start in (the data covers 2022; a far year is a typo, not a plan)
MIN_YEAR, MAX_YEAR = 1900, 2200
#: solver time limits in seconds: at least a millisecond, at most a day
MIN_SECONDS, MAX_SECONDS = 0.001, 86_400.0
#: a query's idx, a scenario's numbers
MAX_INDEX = 10**9
#: one price in a database (a flight, a night, a meal), a distance in km, a stay's occupancy and nights
MAX_PRICE = 1_000_000.0
MAX_KM = 50_000.0
MAX_OCCUPANCY = 1_000
MAX_NIGHTS = 10_000

#: the longest request (or answer) read, in characters
MAX_REQUEST_CHARS = 2_000

_INT_TEXT = re.compile(r"[+-]?[0-9]{1,18}")
_NUMBER_TEXT = re.compile(r"[+-]?(?:[0-9]{1,15}(?:\.[0-9]{0,6})?|\.[0-9]{1,6})(?:[eE][+-]?[0-9]{1,4})?")


def _short(value: Any, width: int = 60) -> str:
    text = repr(value) if not isinstance(value, int) or abs(value) < 10**50 else f"a {len(str(abs(value)))}-digit number"
    return text if len(text) <= width else text[: width - 1] + "…"


def whole(value: Any, name: str, low: int, high: int, error: type[TripsmtError] = SpecError) -> int:
    """An integer between ``low`` and ``high``: an int, a float with no fraction, or ASCII digits."""
    if isinstance(value, bool):
        raise error(f"{name} must be an integer, got {value!r}")
    if isinstance(value, float) and math.isfinite(value) and value.is_integer():
        value = int(value)
    elif isinstance(value, str) and _INT_TEXT.fullmatch(value.strip()):
        value = int(value.strip())
    if not isinstance(value, int):
        raise error(f"{name} must be an integer, got {_short(value)}")
    if not low <= value <= high:
        raise error(f"{name} must be between {low:,} and {high:,}, got {_short(value)}")
    return value


def amount(value: Any, name: str, low: float, high: float, error: type[TripsmtError] = SpecError,
           money: bool = False) -> float:
    """A finite number between ``low`` and ``high``: an int, a float, or ASCII digits (with a
    ``$`` and thousands commas when ``money``)."""
    number: float | None = None
    if isinstance(value, bool):
        number = None
    elif isinstance(value, int):
        number = float(value) if abs(value) < 10**300 else math.inf
    elif isinstance(value, float):
        number = value
    elif isinstance(value, str):
        text = value.strip()
        if money:
            text = text.replace(",", "").replace("$", "", 1).strip()
        if _NUMBER_TEXT.fullmatch(text):
            number = float(text)
    if number is None:
        raise error(f"{name} must be a number, got {_short(value)}")
    if not math.isfinite(number):
        raise error(f"{name} must be a finite number, got {_short(value)}")
    if not low <= number <= high:
        raise error(f"{name} must be between {low:,g} and {high:,g}, got {_short(value)}")
    return number


def trip_date(value: Any, name: str = "date", error: type[TripsmtError] = SpecError) -> _dt.date:
    """An ISO date ``YYYY-MM-DD`` (ASCII digits) in a year between MIN_YEAR and MAX_YEAR."""
    from tripsmt.planner.clock import iso_date

    text = value.strip() if isinstance(value, str) else value
    if not isinstance(text, str) or not text.isascii():
        raise error(f"{name} {_short(value)} is not a valid ISO date (YYYY-MM-DD)")
    try:
        day = iso_date(text)
    except ValueError:
        raise error(f"{name} {_short(value)} is not a valid ISO date (YYYY-MM-DD)") from None
    if not MIN_YEAR <= day.year <= MAX_YEAR:
        raise error(f"{name} {text}: the year must be between {MIN_YEAR} and {MAX_YEAR}")
    return day


def request_text(text: str, what: str = "the request", error: type[TripsmtError] = SpecError) -> str:
    """A request or an answer in words, at most MAX_REQUEST_CHARS long (the extractor's work grows
    with the length: a person's request is a few hundred characters)."""
    if len(text) > MAX_REQUEST_CHARS:
        raise error(f"{what} is {len(text):,} characters long; tripsmt reads at most {MAX_REQUEST_CHARS:,}",
                    hint="say the trip in a few sentences")
    return text


def seconds(value: Any, name: str = "--timeout", error: type[TripsmtError] = SpecError) -> float:
    """A time limit in seconds between MIN_SECONDS and MAX_SECONDS."""
    return amount(value, name, MIN_SECONDS, MAX_SECONDS, error)

"""Reading plan text, the way TravelPlanner's evaluator reads it (its quirks included).

Nothing here is shared with the code that writes plans (:mod:`tripsmt.planner.plan`): the verifier
has its own reading of every field, written from the evaluator's documented behaviour.

The official readings reproduced here (see docs/verifier.md for the full list):

* ``from_to``: the first ``from <A> to <B>``; ``A`` is the shortest text before a
  whitespace-delimited ``to``, ``B`` runs to the next comma or the end (trailing spaces kept).
* ``strip_state``: ``"Minneapolis(Minnesota)"`` -> ``"Minneapolis"`` - the text before the
  first ``(`` that is closed later; nothing is stripped (``"A (B)"`` -> ``"A "``).
* ``name_city``: split at the **last** comma; both halves stripped, the city also loses a
  bracketed state. No comma (or nothing after it) -> unreadable (the official scorer then looks
  up the name ``"-"`` in the city ``"-"``, which never matches).
* ``attraction_items``: split on ``";"`` with the last piece dropped (so an attraction list
  that does not end with ``";"`` loses its last attraction).
* ``mode_of``: ``"taxi"``, then ``"self-driving"``, then ``"flight"``, case-insensitively -
  the order the commonsense transport check uses; the within-sandbox check and the budget look for
  ``"flight number"`` first (:func:`sandbox_mode`).
* ``flight_number``: the text after the first ``"Flight Number: "`` (exact case) up to the next
  comma.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

#: the text that fills unused days in some systems' output (the official scorer skips it)
UNUSED_DAY = "You don't need to fill in the information for this or later days."

_FROM_TO = re.compile(r"from\s+(.+?)\s+to\s+([^,]+)")
_FLIGHT_TAG = "Flight Number: "


class Unreadable(ValueError):
    """A field cannot be read: the check that needs it fails with this message."""


def is_set(value: object) -> bool:
    """TravelPlanner's test for a filled field: truthy and not ``"-"``."""
    return bool(value) and value != "-"


def text_of(value: object, what: str) -> str:
    """``value`` if it is text; else :class:`Unreadable` (the official code would crash)."""
    if isinstance(value, str):
        return value
    raise Unreadable(f"{what} is not text ({type(value).__name__} {value!r})")


def strip_state(text: str) -> str:
    """``"Minneapolis(Minnesota)"`` -> ``"Minneapolis"``; other text is returned unchanged."""
    if not isinstance(text, str):
        raise Unreadable(f"expected a city name, got {text!r}")
    p = text.find("(")
    if p < 0 or "\n" in text[:p] or ")" not in text[p + 1 :]:
        return text
    return text[:p]


def from_to(text: str) -> tuple[str, str] | None:
    """The raw ``(A, B)`` of the first ``from A to B`` in ``text``, or None."""
    if not isinstance(text, str):
        return None
    m = _FROM_TO.search(text)
    return (m.group(1), m.group(2)) if m else None


def name_city(text: str) -> tuple[str, str] | None:
    """``"Name, More, City(State)"`` -> ``("Name, More", "City")``; None when unreadable."""
    if not isinstance(text, str):
        return None
    k = text.rfind(",")
    if k < 0 or k == len(text) - 1:
        return None
    head = text[:k]
    head = head[head.rfind("\n") + 1 :]  # the official pattern cannot cross a line break
    return head.strip(), strip_state(text[k + 1 :].strip()).strip()


def attraction_items(text: str) -> list[str]:
    """The attraction pieces as the official scorer takes them (last piece after ``;`` dropped)."""
    return text.split(";")[:-1]


def mode_of(text: str) -> str | None:
    """"Taxi", "Self-driving", "Flight" or None, by the commonsense check's keyword order."""
    low = text.lower()
    if "taxi" in low:
        return "Taxi"
    if "self-driving" in low:
        return "Self-driving"
    if "flight" in low:
        return "Flight"
    return None


def sandbox_mode(text: str) -> str | None:
    """"Flight", "Self-driving", "Taxi" or None, by the within-sandbox and budget order."""
    low = text.lower()
    if "flight number" in low:
        return "Flight"
    if "self-driving" in low:
        return "Self-driving"
    if "taxi" in low:
        return "Taxi"
    return None


def flight_number(text: str) -> str | None:
    """The flight number after ``"Flight Number: "``, or None when that tag is absent."""
    i = text.find(_FLIGHT_TAG)
    if i < 0:
        return None
    rest = text[i + len(_FLIGHT_TAG) :]
    j = rest.find(_FLIGHT_TAG)
    if j >= 0:
        rest = rest[:j]
    return rest.split(",")[0]


def leg_cities(transport: str, current_city: object) -> tuple[str, str] | None:
    """The raw (origin, destination) of a transportation entry: from its own text, else from
    the day's ``current_city`` (as the official within-sandbox check and budget do)."""
    leg = from_to(transport)
    if leg is None and isinstance(current_city, str):
        leg = from_to(current_city)
    return leg


def day_places(current_city: str) -> list[str] | str:
    """The official "cities of the day": ``[A, B]`` on a travel day, else the city *string*.

    On a non-travel day the evaluator iterates over that string, i.e. over its characters, so
    an entry "is in the city" when it contains any one letter of the city's name. The
    returned value keeps that shape on purpose (see docs/verifier.md, "Within current city").
    """
    if "from" in current_city:
        leg = from_to(current_city)
        if leg is None:
            raise Unreadable(f"current_city {current_city!r} has 'from' but no 'from A to B'")
        return [strip_state(leg[0]), strip_state(leg[1])]
    return strip_state(current_city)


# ----------------------------------------------------------- structured reading
_TIME_FIELD = re.compile(r"(Departure|Arrival) Time:\s*(\d{1,2}:\d{2})", re.IGNORECASE)
_AIRLINE = re.compile(r"Airline:\s*([^,]+?)\s*(?:,|$)", re.IGNORECASE)
_COST = re.compile(r"cost:\s*\$?\s*([\d,]+(?:\.\d+)?)", re.IGNORECASE)
_DISTANCE = re.compile(r"distance:\s*([\d,]+(?:\.\d+)?)\s*(km|m)\b", re.IGNORECASE)
_DURATION = re.compile(r"duration:\s*([^,]+)", re.IGNORECASE)


@dataclass(frozen=True)
class Leg:
    """A transportation entry read field by field (for display and UnsatChristmas checks)."""

    mode: str | None
    origin: str | None
    destination: str | None
    number: str | None = None
    dep_time: str | None = None
    arr_time: str | None = None
    airline: str | None = None
    duration: str | None = None
    distance_km: float | None = None
    cost: float | None = None


def read_leg(text: str, current_city: object = None) -> Leg:
    """Read a transportation entry; fields that are absent are None."""
    leg = leg_cities(text, current_city)
    origin = dest = None
    if leg is not None:
        origin, dest = strip_state(leg[0]).strip(), strip_state(leg[1]).strip()
    times = {k.lower(): _hhmm(v) for k, v in _TIME_FIELD.findall(text)}
    airline = _AIRLINE.search(text)
    cost = _COST.search(text)
    distance = _DISTANCE.search(text)
    duration = _DURATION.search(text)
    km = None
    if distance:
        km = float(distance.group(1).replace(",", ""))
        if distance.group(2).lower() == "m":
            km /= 1000
    number = flight_number(text)
    return Leg(
        mode=sandbox_mode(text),
        origin=origin,
        destination=dest,
        number=number.strip() if number is not None else None,
        dep_time=times.get("departure"),
        arr_time=times.get("arrival"),
        airline=airline.group(1).strip() if airline else None,
        duration=duration.group(1).strip() if duration else None,
        distance_km=km,
        cost=float(cost.group(1).replace(",", "")) if cost else None,
    )


def _hhmm(text: str) -> str:
    h, m = text.split(":")
    return f"{int(h):02d}:{m}"

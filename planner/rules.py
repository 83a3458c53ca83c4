"""The two rule sets a plan can be held to, and the numbers of tripsmt's own timeline rules.

* ``travelplanner``: TravelPlanner's commonsense and hard rules, as its evaluator reads them
  (the verifier reproduces them, ``docs/verifier.md``). A travel day may then hold a 21-hour
  drive and a dinner in the city you left at 18:00.
* ``timeline`` (tripsmt's default for ``plan`` and ``solve``): TravelPlanner's rules **and**
  days that fit in a day (``docs/solver.md``, "Days that fit in a day"):

  - a drive or taxi leaves no earlier than :data:`DRIVE_EARLIEST` and arrives by
    :data:`DRIVE_LATEST` after its duration; no day holds more than :data:`DAILY_DRIVE_LIMIT`
    minutes of driving or taxi;
  - a flight leaves and lands at its times in the database;
  - on a travel day a meal or a sight is in the city left only if it fits in its window before
    the departure, in the city reached only if it fits in its window after the arrival; one that
    fits in neither is on the way and not planned (a meal "-");
  - every day's meals and sights fit, one after the other, in their windows (:data:`WINDOWS`).

This module is the statement of the rules - numbers only, no reasoning. The encoder
(:mod:`tripsmt.planner.encode.timeline`) and the verifier (:mod:`tripsmt.planner.verify.timeline`)
each apply them with their own code.

The windows are chosen so that the earliest slots (each item at the start of its window) do not
overlap, nor do the latest slots (each at the end of its window): so on a travel day, with at most
one sight, the items of the city left fit together whenever each fits on its own, and so do the
items of the city reached (``tests/test_rules.py`` checks it).
"""

from __future__ import annotations

from dataclasses import dataclass

#: the rule sets, by name; the default of ``plan`` / ``solve`` first
TIMELINE, TRAVELPLANNER = "timeline", "travelplanner"
RULE_SETS = (TIMELINE, TRAVELPLANNER)
RULE_WORDS = {
    TIMELINE: "tripsmt's timeline rules (TravelPlanner's rules, and days that fit in a day)",
    TRAVELPLANNER: "TravelPlanner's rules (as its official evaluator reads them)",
}


@dataclass(frozen=True)
class Window:
    """An item of a day: done once, for ``minutes``, between ``start`` and ``end`` (minutes of the day)."""

    name: str
    start: int
    end: int
    minutes: int

    @property
    def earliest_end(self) -> int:
        """When it ends if started as early as its window allows."""
        return self.start + self.minutes

    @property
    def latest_start(self) -> int:
        """The latest it can start and still end within its window."""
        return self.end - self.minutes


def _at(hh: int, mm: int = 0) -> int:
    return hh * 60 + mm


#: the meals and the day's sight: when they can happen and how long they take
WINDOWS = {
    "breakfast": Window("breakfast", _at(7), _at(10), 60),
    "lunch": Window("lunch", _at(11, 30), _at(14, 30), 60),
    "dinner": Window("dinner", _at(18), _at(22), 60),
    "attraction": Window("attraction", _at(9), _at(18), 120),
}
#: the meals, in the order of a day
MEALS = ("breakfast", "lunch", "dinner")
#: a drive or a taxi leaves no earlier than this ...
DRIVE_EARLIEST = _at(6)
#: ... and arrives no later than this, on its day
DRIVE_LATEST = _at(23)
#: the most driving or taxi one day may hold, in minutes
DAILY_DRIVE_LIMIT = 12 * 60
#: the modes that count as driving for the daily limit
DRIVING_MODES = ("self-driving", "taxi")

"""The encoder's reading of the two rule sets' travel days (:mod:`tripsmt.planner.rules`).

A transport option has a departure and an arrival minute; from them, each of a travel day's
items (the three meals, the sight) may be in the city left (**old**), in the city reached
(**new**), or, under the timeline rules, in neither: on the way, not planned.

* **TravelPlanner's rules** (the planner's own commonsense there, no times checked): a drive
  leaves at 08:00; a meal is in the city reached when arriving before its ``new_before``, in the
  city left when arriving after its ``old_after``, either in between (:data:`TP_MEALS`); the sight
  is in the city reached when arriving by 18:00, else in the city left.
* **The timeline rules**: an item is in the city left only if it fits in its window before the
  departure, in the city reached only if it fits in its window after the arrival. A drive may
  leave at any minute from 06:00; :func:`drive_departures` lists the few that matter.

The restaurant and attraction sections read :func:`places`; the bounds read :func:`meal_splits`.
"""

from __future__ import annotations

import itertools
from functools import lru_cache

from tripsmt.planner.rules import DRIVE_EARLIEST, DRIVE_LATEST, MEALS, TIMELINE, WINDOWS

#: TravelPlanner's rules: drives are assumed to leave at 08:00
TP_DRIVE_DEPARTURE = 8 * 60
#: TravelPlanner's rules: (meal, arrival before which it is in the city reached, arrival after
#: which it is in the city left), in minutes; either in between
TP_MEALS = (
    ("breakfast", 5 * 60, 10 * 60),
    ("lunch", 10 * 60, 15 * 60),
    ("dinner", 17 * 60, 22 * 60),
)
#: TravelPlanner's rules: the sight is in the city reached when arriving at or before 18:00
TP_ATTRACTION_NEW_BY = 18 * 60

OLD, NEW = "old", "new"
#: the items of a travel day, in the order :func:`places` gives them
ITEMS = (*MEALS, "attraction")


@lru_cache(maxsize=65536)
def places(rules: str, depart: int, arrive: int) -> tuple[frozenset[str], ...]:
    """For each item of :data:`ITEMS`, where it may be on a travel day that leaves at ``depart``
    and arrives at ``arrive`` (minutes of the day; an arrival after midnight is above 1440): a set
    of :data:`OLD` / :data:`NEW`, empty when the item is on the way."""
    if rules == TIMELINE:
        return tuple(_fits(WINDOWS[item], depart, arrive) for item in ITEMS)
    out = []
    for _, new_before, old_after in TP_MEALS:
        if arrive < new_before:
            out.append(frozenset({NEW}))
        elif arrive > old_after:
            out.append(frozenset({OLD}))
        else:
            out.append(frozenset({OLD, NEW}))
    out.append(frozenset({NEW}) if arrive <= TP_ATTRACTION_NEW_BY else frozenset({OLD}))
    return tuple(out)


def _fits(w, depart: int, arrive: int) -> frozenset[str]:
    where = set()
    if w.earliest_end <= depart:
        where.add(OLD)
    if arrive <= w.latest_start:
        where.add(NEW)
    return frozenset(where)


def drive_departures(rules: str, minutes: int) -> list[int]:
    """The departure minutes worth offering for a drive of ``minutes``.

    TravelPlanner's rules: 08:00. The timeline rules: a drive leaves between 06:00 and
    ``23:00 - minutes``; only the moments where an item's place changes matter (right after an
    item in the city left, or the last moment an item still fits in the city reached), and of
    those only the ones whose places no other departure's include (leaving earlier or later
    never lets a meal happen that another departure loses, so a plan never skips a meal just by
    leaving at the wrong time). A drive too long for the day gets 06:00 (the daily limit, a
    labelled rule, then excludes it)."""
    if rules != TIMELINE:
        return [TP_DRIVE_DEPARTURE]
    return list(_timeline_departures(minutes))


@lru_cache(maxsize=4096)
def _timeline_departures(minutes: int) -> tuple[int, ...]:
    latest = DRIVE_LATEST - minutes
    if latest < DRIVE_EARLIEST:
        return (DRIVE_EARLIEST,)
    moments = {DRIVE_EARLIEST, latest}
    for w in WINDOWS.values():
        moments |= {w.earliest_end, w.latest_start - minutes}
    moments = sorted(m for m in moments if DRIVE_EARLIEST <= m <= latest)
    by_places: dict[tuple, int] = {}
    for m in moments:
        by_places.setdefault(places(TIMELINE, m, m + minutes), m)  # the earliest of each
    kept = []
    for key, m in by_places.items():
        if not any(other != key and all(a <= b for a, b in zip(key, other)) for other in by_places):
            kept.append(m)
    return tuple(sorted(kept))


@lru_cache(maxsize=65536)
def meal_splits(rules: str, depart: int, arrive: int, *, skipping: bool = False) -> frozenset[tuple[int, int]]:
    """The possible (meals in the city left, meals in the city reached) of a travel day.

    Meals are eaten in the city left before those in the city reached (the restaurant section's
    ``meal_new`` chain); a meal on the way is in neither. With ``skipping`` (the encoder's
    fallback may leave any meal out) every smaller split is possible too."""
    where = places(rules, depart, arrive)[: len(MEALS)]
    out = set()
    for choice in itertools.product((OLD, NEW, None), repeat=len(MEALS)):
        ok = all((c is None and (skipping or not w)) or (c is not None and c in w) for c, w in zip(choice, where))
        placed = [c for c in choice if c is not None]
        if ok and placed == sorted(placed, key=lambda c: c == NEW):  # the old-city meals come first
            out.add((placed.count(OLD), placed.count(NEW)))
    return frozenset(out)

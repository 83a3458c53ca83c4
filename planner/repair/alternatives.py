"""Other destinations a trip could go to, keeping its number of cities, nearest change first.

* a one-city TravelPlanner trip: another city (same state first, then by road distance from the
  asked-for city);
* a multi-city TravelPlanner trip: another state (by road distance between the two states);
* an UnsatChristmas trip: the city list with one city replaced, then two, … (never the origin).

The pre-filter is sound: it leaves out only destinations that no plan can use whatever the wishes
(no flight on the first day and no road out of the origin to any candidate city, or none back on
the last day), so a search over what it yields is complete.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterator

from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.spec import TripSpec

Dest = str | tuple[str, ...]


def kind(spec: TripSpec) -> str:
    """``"city"`` (one-city trip), ``"state"`` (multi-city TravelPlanner trip) or ``"cities"`` (a list)."""
    if isinstance(spec.dest, list):
        return "cities"
    return "city" if spec.visiting_city_number == 1 else "state"


def as_spec_dest(dest: Dest):
    return list(dest) if isinstance(dest, tuple) else dest


def same(spec: TripSpec, dest: Dest) -> bool:
    if isinstance(spec.dest, list):
        return isinstance(dest, tuple) and sorted(dest) == sorted(spec.dest)
    return dest == spec.dest


def candidates(spec: TripSpec, db: TravelDB) -> Iterator[Dest]:
    """Every destination but the spec's own that some plan might use, nearest change first."""
    k = kind(spec)
    if k == "city":
        yield from _cities(spec, db)
    elif k == "state":
        yield from _states(spec, db)
    else:
        yield from _city_lists(spec, db)


def _out(db: TravelDB, org: str, city: str, date: str) -> bool:
    return bool(db.flights(org, city, date)) or db.drive(org, city) is not None


def _back(db: TravelDB, city: str, org: str, date: str) -> bool:
    return bool(db.flights(city, org, date)) or db.drive(city, org) is not None


def _cities(spec: TripSpec, db: TravelDB) -> Iterator[str]:
    here = spec.dest
    state = db.state_of(here) if isinstance(here, str) else None
    first, last = spec.date[0], spec.date[-1]
    usable = [c for c in db.city_names()
              if c not in (spec.org, here) and _out(db, spec.org, c, first) and _back(db, c, spec.org, last)]

    def road(c: str) -> float:
        d = db.drive(here, c) if isinstance(here, str) else None
        return d.distance_km if d is not None else float("inf")

    usable.sort(key=lambda c: (db.state_of(c) != state or state is None, road(c), c))
    yield from usable


def _states(spec: TripSpec, db: TravelDB) -> Iterator[str]:
    first, last = spec.date[0], spec.date[-1]
    mine = set(db.cities_in_state(spec.dest))
    out = []
    for state in db.state_names():
        if state == spec.dest:
            continue
        cities = [c for c in db.cities_in_state(state) if c != spec.org]
        if len(cities) < spec.visiting_city_number:
            continue
        if not any(_out(db, spec.org, c, first) for c in cities) or not any(_back(db, c, spec.org, last) for c in cities):
            continue
        out.append((_state_distance(db, mine, cities), state))
    for _, state in sorted(out):
        yield state


def _state_distance(db: TravelDB, a: set[str], b: list[str]) -> float:
    if not a:
        return float("inf")
    marks = ",".join("?" * len(a))
    marks_b = ",".join("?" * len(b))
    row = db.conn.execute(
        f"SELECT min(distance_km) FROM driving WHERE origin IN ({marks}) AND destination IN ({marks_b})",
        (*sorted(a), *b),
    ).fetchone()
    return row[0] if row and row[0] is not None else float("inf")


def _city_lists(spec: TripSpec, db: TravelDB) -> Iterator[tuple[str, ...]]:
    mine = list(dict.fromkeys(spec.dest))
    pool = [c for c in db.city_names() if c != spec.org and c not in mine]
    first, last = spec.date[0], spec.date[-1]
    for replaced in range(1, len(mine) + 1):
        for out in itertools.combinations(mine, replaced):
            kept = [c for c in mine if c not in out]
            for new in itertools.combinations(pool, replaced):
                cities = tuple(kept + list(new))
                if any(_out(db, spec.org, c, first) for c in cities) and any(_back(db, c, spec.org, last) for c in cities):
                    yield cities


def describe(spec: TripSpec, dest: Dest) -> str:
    """The change in words: "go to Chicago instead of Rockford", "replace Macau with Bangkok"."""
    k = kind(spec)
    if k == "city":
        return f"go to {dest} instead of {spec.dest}"
    if k == "state":
        return f"visit {spec.visiting_city_number} cities in {dest} instead of {spec.dest}"
    old = [c for c in spec.dest if c not in dest]
    new = [c for c in dest if c not in spec.dest]
    return f"replace {_and(old)} with {_and(new)}"


def _and(names: list[str]) -> str:
    if len(names) <= 1:
        return "".join(names)
    return ", ".join(names[:-1]) + " and " + names[-1]

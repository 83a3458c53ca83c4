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


def linked(db: TravelDB, spec: TripSpec, order: tuple[str, ...], ok, *, dated: bool = False) -> bool:
    """Does every leg of ``order`` (from the origin and back) have a flight ``ok`` accepts, on
    any day (``dated``: the first leg on the first day, the last on the last, the others on a day
    of the trip)?"""
    stops = [spec.org, *order, spec.org]
    if not dated:
        return all(any(ok(f) for f in db.flights_from(a) if f.destination == b) for a, b in itertools.pairwise(stops))
    last = len(stops) - 2
    return all(any(ok(f) for d in ([spec.date[0]] if i == 0 else [spec.date[-1]] if i == last else spec.date)
                   for f in db.flights(a, b, d))
               for i, (a, b) in enumerate(itertools.pairwise(stops)))


def could_keep(spec: TripSpec, dest: Dest, dropped: frozenset[str], db: TravelDB) -> bool:
    """Could a trip to ``dest`` keep every wish of ``spec`` but the ``dropped`` items, as far as
    the data alone can tell? False only when the data rules it out for any plan: no place to
    stay of the kept room type and house rules (one stay per city, at most the trip's nights as
    its minimum), a kept cuisine no restaurant there serves, a kept category no attraction there
    is, no flight or road for a kept way to travel on the first and last day, or no order of the
    cities whose legs all have a flight of the kept airlines and stops (the first leg on the
    first day, the last on the last, the others on some day of the trip), or, where the nights
    have a fixed price (UnsatChristmas), a kept budget below the cheapest such flights and the
    nights alone. So a search may skip such a destination without encoding it, and stays
    complete."""
    from tripsmt.planner.repair import groups as G
    from tripsmt.planner.spec import ROOM_TYPE_ADMITS

    lc = spec.local_constraint

    def kept(group: str) -> bool:
        return group not in dropped and G.present(spec, group)

    k = kind(spec)
    cities = list(dest) if k == "cities" else [dest] if k == "city" else \
        [c for c in db.cities_in_state(dest) if c != spec.org]
    admits = ROOM_TYPE_ADMITS.get(lc.room_type) if kept(G.ROOM_TYPE) else None
    banned = [f"No {r}" for r in G.house_rules(spec)] if kept(G.HOUSE_RULE) else []
    nights = max(1, spec.days - 1)

    def stay(c: str) -> bool:
        return any((admits is None or a.room_type in admits) and not any(b in a.rules for b in banned)
                   and a.minimum_nights <= nights for a in db.accommodations(c))

    if db.meta_number("night_price_per_person") is None:  # places to stay are in the data (not UnsatChristmas)
        staying = [c for c in cities if stay(c)]
        if len(staying) < (spec.visiting_city_number if k == "state" else len(cities)):
            return False
    for cuisine in (lc.cuisine or []) if kept(G.CUISINE) else []:
        if not any(cuisine in r.cuisines for c in cities for r in db.restaurants(c)):
            return False
    for cat in lc.attraction_category or []:
        if f"attraction_category[{cat}]" not in dropped and not any(cat in a.categories for c in cities
                                                                        for a in db.attractions(c)):
            return False
    if k == "city" and kept(G.TRANSPORTATION):
        legs = [(spec.org, dest, spec.date[0]), (dest, spec.org, spec.date[-1])]
        fly = all(db.flights(a, b, d) for a, b, d in legs)
        drive = all(db.drive(a, b) is not None for a, b, _ in legs)
        if (lc.transportation == "flight" and not fly) or (lc.transportation == "no flight" and not drive):
            return False
    night = db.meta_number("night_price_per_person")
    capped = kept(G.BUDGET) and spec.budget is not None and night is not None
    if k == "cities" and (kept(G.FLIGHT_RULE) or kept(G.AIRLINES) or capped):
        nonstop = kept(G.FLIGHT_RULE) and lc.flight_rule == "non-stop"
        airlines = set(lc.airlines or []) if kept(G.AIRLINES) else set()

        def ok(f) -> bool:
            return (f.nonstop or not nonstop) and (not airlines or f.airline in airlines)

        orders = [o for o in itertools.permutations(cities) if linked(db, spec, o, ok, dated=True)]
        if not orders:
            return False
        if capped:  # UnsatChristmas prices nights per person: flights and nights alone may pass the budget
            nights = night * spec.people_number * (spec.days - 1)
            if min(_cheapest_flights(db, spec, o, ok) for o in orders) * spec.people_number + nights > spec.budget:
                return False
    return True


def _cheapest_flights(db: TravelDB, spec: TripSpec, order: tuple[str, ...], ok) -> float:
    """The least the flights of ``order`` can cost one traveller (each leg's cheapest on any day
    it may fly: a lower bound)."""
    stops = [spec.org, *order, spec.org]
    last = len(stops) - 2
    return sum(min((f.price for d in ([spec.date[0]] if i == 0 else [spec.date[-1]] if i == last else spec.date)
                    for f in db.flights(a, b, d) if ok(f)), default=float("inf"))
               for i, (a, b) in enumerate(itertools.pairwise(stops)))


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

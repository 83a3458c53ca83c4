"""Section 1, destination cities: which city fills each destination slot.

One Bool ``route[i]=C`` per (slot, candidate city); each slot holds exactly one city and no city
is visited twice. Candidates are the fixed destination list (a single-city TravelPlanner trip,
or UnsatChristmas's cities in any order) or every city of the destination state but the origin.
"""

from __future__ import annotations

import z3

from tripsmt.planner.encode.encoding import Encoding
from tripsmt.planner.encode.choose import at_most, exactly


def encode(p: Encoding) -> None:
    fixed = p.spec.destination_cities
    if p.candidates is not None:
        candidates = list(p.candidates)  # the program's list, in its order (CitySearch sorts as below)
    elif fixed is not None:
        candidates = list(dict.fromkeys(fixed))
    else:
        candidates = [c for c in p.db.cities_in_state(p.spec.dest) if c != p.spec.org]
        # cities reachable from the origin first: the solver tries them first (the paper's heuristic)
        reachable = {f.destination for f in p.db.flights_from(p.spec.org)} | {
            d.destination for d in p.db.drives_from(p.spec.org)
        }
        candidates.sort(key=lambda c: (c not in reachable, c))
    route = [[z3.Bool(f"route[{i}]={c}") for c in candidates] for i in range(p.k)]
    p.v["candidates"] = candidates
    p.v["route"] = route
    p.v["visited"] = {c: z3.Or([route[i][ci] for i in range(p.k)]) for ci, c in enumerate(candidates)}
    where = ", ".join(candidates) if fixed is not None else f"the cities of {p.spec.dest}"
    p.require(
        "destination_cities",
        [exactly(slot, 1) for slot in route]
        + [at_most([route[i][ci] for i in range(p.k)], 1) for ci in range(len(candidates))],
        f"{p.k} different destination cities must be chosen from {where} "
        f"({len(candidates)} candidate{'s' if len(candidates) != 1 else ''})",
    )
    p.stats["candidate_cities"] = len(candidates)


def slot_is(p: Encoding, slot: int, city: str) -> z3.BoolRef:
    """``route[slot] == city`` as a Bool (the origin is slot -1 and slot k)."""
    if slot < 0 or slot >= p.k:
        return z3.BoolVal(city == p.spec.org)
    return p.v["route"][slot][p.v["candidates"].index(city)]

"""Section 8, accommodations: one place to stay in each destination city, for all its nights,
meeting its minimum nights, the requested room type and house rule; rooms = ceil(people /
maximum occupancy), cost = price x rooms x nights.

Pre-filtering keeps, per city, the cheapest accommodation of each class (room type, whether it
breaks the house rule, minimum nights, rooms needed): only one is chosen per city and
accommodations of one class are interchangeable but for price. Places that break the room type
or house rule stay in the problem and are excluded under ``room_type[City]`` /
``house_rule[City]``, so the core can name the rule.
"""

from __future__ import annotations

import math

import z3

from tripsmt.planner.encode import dates
from tripsmt.planner.encode.encoding import Encoding
from tripsmt.planner.spec import ROOM_TYPE_ADMITS
from tripsmt.planner.encode.choose import Options, exactly


def encode(p: Encoding) -> None:
    fixed = p.db.meta_number("night_price_per_person")
    if fixed is not None:  # UnsatChristmas: a fixed price per person per night
        p.costs["accommodations"] = z3.IntVal(int(round(fixed * 100)) * p.people * (p.days - 1))
        return
    lc = p.spec.local_constraint
    admits = ROOM_TYPE_ADMITS.get(lc.room_type) if lc.room_type else None
    banned = [f"No {rule}" for rule in lc.house_rules]
    max_nights = p.days - p.k
    stays: dict[str, Options] = {}
    cost_terms = []
    for ci, c in enumerate(p.v["candidates"]):
        kept, classes = [], set()
        for a in p.db.accommodations(c):  # cheapest first
            rooms = math.ceil(p.people / a.maximum_occupancy)
            cls = (a.room_type, frozenset(b for b in banned if b in a.rules), min(a.minimum_nights, max_nights + 1), rooms)
            if cls not in classes:
                classes.add(cls)
                kept.append(a)
        opts = Options(f"stay[{c}]", kept, key=lambda a: a.id)
        stays[c] = opts
        visited = p.v["visited"][c]
        p.add(z3.Implies(z3.Not(visited), opts.exactly(0)))
        p.require(
            f"accommodation[{c}]",
            z3.Implies(visited, exactly(opts.vars, 1)),
            f"{c} must have an accommodation for the nights there ({len(kept)} usable)",
        )
        nights = z3.Sum([z3.If(p.v["route"][i][ci], dates.nights(p, i), 0) for i in range(p.k)])
        p.require(
            f"minimum_nights[{c}]",
            [z3.Implies(v, nights >= a.minimum_nights) for a, v in opts if a.minimum_nights > 1],
            f"the stay in {c} must last at least the accommodation's minimum nights",
        )
        if admits:
            p.forbid(
                f"room_type[{c}]",
                [v for a, v in opts if a.room_type not in admits],
                f"the accommodation in {c} must be a {lc.room_type}",
            )
        if banned:
            p.forbid(
                f"house_rule[{c}]",
                [v for a, v in opts if any(b in a.rules for b in banned)],
                f"the accommodation in {c} must allow {' and '.join(lc.house_rules)}",
            )
        for a, v in opts:
            night_cost = round(a.price * 100) * math.ceil(p.people / a.maximum_occupancy)
            for n in range(1, max_nights + 1):
                cost_terms.append((z3.And(v, nights == n), night_cost * n))
    p.v["stays"] = stays
    p.stats["accommodation_options"] = sum(len(o) for o in stays.values())
    p.add_cost("accommodations", cost_terms)

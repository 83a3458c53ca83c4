"""Section 7, attractions: one a day in that day's city, never the same twice; for
UnsatChristmas, every requested attraction category visited.

On a travel day the attraction is in the city reached or the city left as the transport's times
allow (:func:`tripsmt.planner.encode.timeline.places`: under TravelPlanner's rules in the city
reached when arriving by 18:00, else in the city left; under the timeline rules where its
two-hour visit fits in its window, and none when it fits in neither); none is planned in the
origin, and as a fallback (only when no plan exists otherwise) a travel day may have none. Attractions of a city are interchangeable (they cost
nothing), so, as for restaurants, each gets a "visited" Bool and a city's count must equal its
attraction days. Pre-filtering keeps, per category signature, as many as there are days.
"""

from __future__ import annotations

import z3

from tripsmt.planner.encode import dates
from tripsmt.planner.encode.choose import Options, count
from tripsmt.planner.encode.legs import by_place
from tripsmt.planner.encode.encoding import Encoding
from tripsmt.planner.encode.timeline import ITEMS

SIGHT = ITEMS.index("attraction")


def encode(p: Encoding) -> None:
    new, on_way = [], []
    for j in range(p.k + 1):
        (new_only,), (old_only,), (nowhere,) = by_place(p, j, range(SIGHT, SIGHT + 1))
        here = z3.Bool(f"attraction_new[{j}]")
        p.add([z3.Implies(new_only, here), z3.Implies(old_only, z3.Not(here))])
        new.append(here)
        on_way.append(nowhere)
    # a travel day may go without an attraction (TravelPlanner requires one on full days only):
    # the fallback "skip_travel_day_attractions", taken only when no plan exists otherwise
    skipped = [z3.Bool(f"attraction_skipped[{j}]") for j in range(p.k + 1)]
    p.fallback("skip_travel_day_attractions", skipped)
    p.v["attraction_new"] = new
    p.v["attraction_skipped"] = skipped
    p.v["attraction_on_way"] = on_way
    per_slot = [
        (dates.nights(p, i) - 1)
        + count([z3.And(new[i], z3.Not(skipped[i]), z3.Not(on_way[i]))])
        + count([z3.And(z3.Not(new[i + 1]), z3.Not(skipped[i + 1]), z3.Not(on_way[i + 1]))])
        for i in range(p.k)
    ]
    p.v["attractions_in_slot"] = per_slot
    wanted = list(p.spec.local_constraint.attraction_category or [])
    chosen: dict[str, Options] = {}
    for c in p.v["candidates"]:
        kept, per_sig = [], {}
        for a in p.db.attractions(c):
            sig = frozenset(x for x in wanted if x in a.categories)
            if per_sig.get(sig, 0) < p.days:
                per_sig[sig] = per_sig.get(sig, 0) + 1
                kept.append(a)
        opts = Options(f"attraction[{c}]", kept, key=lambda a: a.id)
        chosen[c] = opts
        p.add(opts.prefer_in_order(lambda a: frozenset(x for x in wanted if x in a.categories)))
        p.add(z3.Implies(z3.Not(p.v["visited"][c]), opts.exactly(0)))
        ci = p.v["candidates"].index(c)
        p.require(
            f"attractions[{c}]",
            [z3.Implies(p.v["route"][i][ci], opts.count() == per_slot[i]) for i in range(p.k)],
            f"{c} must have a different attraction for every day there ({len(kept)} usable)",
        )
    p.v["attractions"] = chosen
    p.stats["attraction_options"] = sum(len(o) for o in chosen.values())
    for cat in wanted:
        p.require(
            f"attraction_category[{cat}]",
            z3.Or([v for o in chosen.values() for v in o.where(lambda a: cat in a.categories)] or [z3.BoolVal(False)]),
            f"the trip must visit an attraction of category {cat!r}",
        )

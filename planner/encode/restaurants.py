"""Section 6, restaurants: three meals a day in the city of that meal, never the same twice,
covering every requested cuisine.

The encoding counts instead of indexing: a meal on a stay day is in that day's city; a meal on
a travel day is in the city reached or the city left, by the arrival time (the planner's own
commonsense: breakfast / lunch / dinner in the new city if arriving before 05:00 / 10:00 /
17:00, in the old city if arriving after 10:00 / 15:00 / 22:00, either in between, and never
back in the old city once in the new one). Meals in the origin are not planned ("-").
Restaurants of one city are interchangeable but for cost and cuisine, so each gets one Bool
"used", and the number used in a city equals the number of meals there; which used restaurant
serves which meal is settled when the plan is written. Non-repetition is then automatic.

Sound pre-filtering: in a city only the cheapest ``max meals`` restaurants, plus the cheapest
of each cuisine signature (the set of requested cuisines a restaurant serves), can be needed.
(Take any plan: for each signature it uses keep one restaurant of it, the cheapest, which
covers what that signature covers; every other meal can go to the cheapest restaurants not
kept so far, which are among the cheapest ``max meals`` of the city - no dearer, no cuisine
lost.) Within a signature a restaurant is used only if every cheaper kept one is (dominance),
so the search is over counts.
"""

from __future__ import annotations

import z3

from tripsmt.planner.encode import dates
from tripsmt.planner.encode.legs import arrives
from tripsmt.planner.encode.encoding import MEALS, Encoding
from tripsmt.planner.encode.choose import Options, count


def encode(p: Encoding) -> None:
    place_travel_day_meals(p)
    fixed = p.db.meta_number("meal_price_per_person")
    if fixed is not None:  # UnsatChristmas: a fixed price per person per meal, no restaurant table
        p.costs["restaurants"] = z3.Sum([m for m in p.v["meals_in_slot"]]) * int(round(fixed * 100)) * p.people
        return
    wanted = list(p.spec.local_constraint.cuisine or [])
    max_meals = 3 * p.days
    used: dict[str, Options] = {}
    for c in p.v["candidates"]:
        kept, seen = [], set()
        for rank, r in enumerate(p.db.restaurants(c)):  # cheapest first
            sig = frozenset(x for x in wanted if x in r.cuisines)
            if rank < max_meals or (sig and sig not in seen):
                kept.append(r)
            seen.add(sig)
        opts = Options(f"restaurant[{c}]", kept, key=lambda r: r.id)
        used[c] = opts
        # cheapest first within a cuisine signature: the choice per signature is just "how many"
        p.add(opts.prefer_in_order(lambda r: frozenset(x for x in wanted if x in r.cuisines)))
        p.add(z3.Implies(z3.Not(p.v["visited"][c]), opts.exactly(0)))
        n = opts.count()
        ci = p.v["candidates"].index(c)
        p.require(
            f"restaurants[{c}]",
            [z3.Implies(p.v["route"][i][ci], n == p.v["meals_in_slot"][i]) for i in range(p.k)],
            f"{c} must have a different restaurant for every meal there ({len(kept)} usable)",
        )
    p.v["restaurants"] = used
    p.stats["restaurant_options"] = sum(len(o) for o in used.values())
    for cuisine in wanted:
        p.require(
            f"cuisine[{cuisine}]",
            z3.Or([v for o in used.values() for v in o.where(lambda r: cuisine in r.cuisines)] or [z3.BoolVal(False)]),
            f"some meal outside {p.spec.org} must serve {cuisine} food",
        )
    p.add_cost("restaurants", [(v, round(r.average_cost * 100) * p.people) for o in used.values() for r, v in o])


def place_travel_day_meals(p: Encoding) -> None:
    """``meal_new[j][m]``: meal ``m`` of leg ``j``'s travel day is in the city reached;
    ``meal_skipped[j][m]``: it is not planned at all; and ``meals_in_slot[i]``: how many meals
    are eaten in destination slot ``i``.

    TravelPlanner lets a travel day go without meals; a good plan does not, so skipping one is
    the fallback ``skip_travel_day_meals``: taken only when no plan exists with them (a city with
    too few restaurants, a budget that cannot pay for them), and reported.
    """
    e = [[z3.Bool(f"meal_new[{j}][{name}]") for name, _, _ in MEALS] for j in range(p.k + 1)]
    skipped = [[z3.Bool(f"meal_skipped[{j}][{name}]") for name, _, _ in MEALS] for j in range(p.k + 1)]
    for j in range(p.k + 1):
        for m, (_, new_before, old_after) in enumerate(MEALS):
            p.add(z3.Implies(arrives(p, j, lambda a, t=new_before: a < t), e[j][m]))
            p.add(z3.Implies(arrives(p, j, lambda a, t=old_after: a > t), z3.Not(e[j][m])))
            if m + 1 < len(MEALS):
                p.add(z3.Implies(e[j][m], e[j][m + 1]))
    p.fallback("skip_travel_day_meals", [x for row in skipped for x in row])
    p.v["meal_new"] = e
    p.v["meal_skipped"] = skipped

    def eaten(j: int, new: bool) -> list[z3.BoolRef]:
        return [z3.And(e[j][m] if new else z3.Not(e[j][m]), z3.Not(skipped[j][m])) for m in range(len(MEALS))]

    p.v["meals_in_slot"] = [
        3 * (dates.nights(p, i) - 1) + count(eaten(i, True)) + count(eaten(i + 1, False)) for i in range(p.k)
    ]

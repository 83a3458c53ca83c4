"""Section 6, restaurants: three meals a day in the city of that meal, never the same twice,
covering every requested cuisine.

The encoding counts instead of indexing: a meal on a stay day is in that day's city; a meal on
a travel day is in the city reached or the city left as the transport's times allow
(:func:`tripsmt.planner.encode.timeline.places`: under TravelPlanner's rules by the arrival
alone, under the timeline rules by the meal's window before the departure or after the arrival,
and on the way - not planned - when it fits in neither), never back in the old city once in the
new one. Meals in the origin are not planned ("-").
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

from collections.abc import Callable

import z3

from tripsmt.planner import terms
from tripsmt.planner.encode import dates
from tripsmt.planner.encode.choose import Options, count
from tripsmt.planner.encode.legs import by_place, legs
from tripsmt.planner.encode.encoding import Encoding
from tripsmt.planner.rules import MEALS


def encode(p: Encoding) -> None:
    place_travel_day_meals(p)
    fixed = p.db.meta_number("meal_price_per_person")
    if fixed is not None:  # UnsatChristmas: a fixed price per person per meal, no restaurant table
        p.costs["restaurants"] = z3.Sum([m for m in p.v["meals_in_slot"]]) * int(round(fixed * 100)) * p.people
        _value_meals_on_way(p, lambda city: int(round(fixed * 100)) * p.people)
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
            terms.or_([v for o in used.values() for v in o.where(lambda r: cuisine in r.cuisines)]),
            f"some meal outside {p.spec.org} must serve {cuisine} food",
        )
    p.add_cost("restaurants", [(v, round(r.average_cost * 100) * p.people) for o in used.values() for r, v in o])
    cheapest = {c: min((round(r.average_cost * 100) for r in o.items), default=0) * p.people for c, o in used.items()}
    _value_meals_on_way(p, lambda city: cheapest.get(city, 0))


def _value_meals_on_way(p: Encoding, meal_price: Callable[[str], int]) -> None:
    """``on_way_meals``: (option Bool, cents) - what the meals an option leaves on the way would
    cost at the cheapest restaurant of the places it joins (not the origin: meals there are not
    planned). The plan does not pay them, so its price drops when a flight leaves at lunchtime;
    the objectives count them (:mod:`tripsmt.planner.objective`), so that a plan is never the
    cheapest merely for leaving the traveller's meals unplanned."""
    pairs = []
    for opts in legs(p):
        for o in opts:
            missed = sum(1 for where in o.where[: len(MEALS)] if not where)
            if missed:
                price = min(meal_price(c) for c in (o.origin, o.destination) if c != p.spec.org)
                if price:
                    pairs.append((o.var, missed * price))
    p.v["on_way_meals"] = pairs


def place_travel_day_meals(p: Encoding) -> None:
    """``meal_new[j][m]``: meal ``m`` of leg ``j``'s travel day is in the city reached;
    ``meal_on_way[j][m]``: the transport's times leave it no place (it is not planned, and
    that is no fallback); ``meal_skipped[j][m]``: it is not planned although it could be; and
    ``meals_in_slot[i]``: how many meals are eaten in destination slot ``i``.

    TravelPlanner lets a travel day go without meals; a good plan does not, so skipping one is
    the fallback ``skip_travel_day_meals``: taken only when no plan exists with them (a city with
    too few restaurants, a budget that cannot pay for them), and reported.
    """
    e = [[z3.Bool(f"meal_new[{j}][{name}]") for name in MEALS] for j in range(p.k + 1)]
    skipped = [[z3.Bool(f"meal_skipped[{j}][{name}]") for name in MEALS] for j in range(p.k + 1)]
    on_way = []
    for j in range(p.k + 1):
        new_only, old_only, nowhere = by_place(p, j, len(MEALS))
        for m in range(len(MEALS)):
            p.add(z3.Implies(new_only[m], e[j][m]))
            p.add(z3.Implies(old_only[m], z3.Not(e[j][m])))
            if m + 1 < len(MEALS):
                p.add(z3.Implies(e[j][m], e[j][m + 1]))
        on_way.append(nowhere)
    p.fallback("skip_travel_day_meals", [x for row in skipped for x in row])
    p.v["meal_new"] = e
    p.v["meal_skipped"] = skipped
    p.v["meal_on_way"] = on_way

    def eaten(j: int, new: bool) -> list[z3.BoolRef]:
        return [z3.And(e[j][m] if new else z3.Not(e[j][m]), z3.Not(skipped[j][m]), z3.Not(on_way[j][m]))
                for m in range(len(MEALS))]

    p.v["meals_in_slot"] = [
        3 * (dates.nights(p, i) - 1) + count(eaten(i, True)) + count(eaten(i + 1, False)) for i in range(p.k)
    ]

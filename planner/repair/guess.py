"""Suggestions without the solver: the "no solver" ablation.

The paper's ablation removes the SMT solver: the model reads the data with the info tools and
proposes changes in one go, and nothing checks them before the changed request is solved once at
the end. :func:`guess` does the same. Without a model it reads the data by rules (is there a
non-stop order of the cities? a shared room in the city? what would the cheapest legs, meals and
nights cost?); with a model it runs the agent in free mode, and the model's own ``Suggest[...]``
text is read like a user's change. No suggestion here has been through a solver
(``checked=False``), and the session says so.
"""

from __future__ import annotations

import itertools
import math
from typing import Any

from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.repair import alternatives as alt
from tripsmt.planner.repair import groups as G
from tripsmt.planner.repair.suggest import (
    DROP_TEXT,
    Change,
    Suggestion,
    Suggestions,
    apply_changes,
    money,
)
from tripsmt.planner.spec import ROOM_TYPE_ADMITS, TripSpec

#: the margin a guessed budget adds to the estimate (a planner without a solver cannot know)
MARGIN = 1.10


def guess(spec: TripSpec, db: TravelDB, *, backend: Any = None) -> Suggestions:
    if backend is not None:
        from tripsmt.planner.repair.agent import RepairAgent

        kind = "unsatchristmas" if db.kind == "unsatchristmas" else "travelplanner"
        changes, info = RepairAgent(backend, db, kind=kind).propose(spec)
        options = [Suggestion((c,), apply_changes(spec, [c]), checked=False) for c in changes]
        return Suggestions(options, [], complete=False, note="" if options else "the model proposed nothing readable",
                           seconds=info.get("seconds", 0.0))
    options = [Suggestion((c,), apply_changes(spec, [c]), checked=False) for c in _rules(spec, db)]
    return Suggestions(options, [], complete=False, note="" if options else "the data look-ups found nothing to change")


def _rules(spec: TripSpec, db: TravelDB) -> list[Change]:
    lc = spec.local_constraint
    out: list[Change] = []
    cities = spec.destination_cities or [c for c in db.cities_in_state(spec.dest) if c != spec.org]
    if isinstance(spec.dest, list):
        out += _flight_rules(spec, db, cities)
    else:
        out += _transport_rule(spec, db, cities)
    if lc.room_type and not isinstance(spec.dest, list):
        admits = ROOM_TYPE_ADMITS[lc.room_type]
        if not any(a.room_type in admits for c in cities for a in db.accommodations(c)):
            out.append(Change(G.ROOM_TYPE, lc.room_type, None, DROP_TEXT[G.ROOM_TYPE](lc.room_type)))
    rules = G.house_rules(spec)
    if rules and not isinstance(spec.dest, list) and \
            not any(not any(f"No {r}" in a.rules for r in rules) for c in cities for a in db.accommodations(c)):
        out.append(Change(G.HOUSE_RULE, lc.house_rule, None, DROP_TEXT[G.HOUSE_RULE](lc.house_rule)))
    cats = list(lc.attraction_category or [])
    missing = [x for x in cats if not any(x in a.categories for c in cities for a in db.attractions(c))]
    if missing:
        left = [x for x in cats if x not in missing]
        out.append(Change(G.ATTRACTION_CATEGORY, cats, left or None, "give up " + ", ".join(missing)))
    changed = apply_changes(spec, out)
    estimate = _estimate(changed, db, cities)
    if estimate is not None and estimate > spec.budget:
        new = float(math.ceil(estimate * MARGIN / 100) * 100)
        out.append(Change(G.BUDGET, spec.budget, new, f"raise the budget from {money(spec.budget)} to {money(new)}"))
    if not out and not isinstance(spec.dest, list) and spec.visiting_city_number == 1:
        other = next(iter(alt.candidates(spec, db)), None)
        if other is not None:
            out.append(Change(G.DESTINATION, spec.dest, other, alt.describe(spec, other)))
    return out


def _transport_rule(spec: TripSpec, db: TravelDB, cities: list[str]) -> list[Change]:
    rule = spec.local_constraint.transportation
    if not rule or spec.visiting_city_number != 1:
        return []
    city = cities[0]
    legs = [(spec.org, city, spec.date[0]), (city, spec.org, spec.date[-1])]
    fly = [bool(db.flights(a, b, d)) for a, b, d in legs]
    drive = [db.drive(a, b) is not None for a, b, _ in legs]
    allowed = {"no flight": lambda i: drive[i], "no self-driving": lambda i: fly[i] or drive[i],
               "flight": lambda i: fly[i]}[rule]
    if all(allowed(i) for i in range(2)):
        return []
    if all(fly[i] or drive[i] for i in range(2)):
        return [Change(G.TRANSPORTATION, rule, None, DROP_TEXT[G.TRANSPORTATION](rule))]
    other = next((c for c in alt.candidates(spec, db)), None)
    return [Change(G.DESTINATION, spec.dest, other, alt.describe(spec, other))] if other else []


def _flight_rules(spec: TripSpec, db: TravelDB, cities: list[str]) -> list[Change]:
    lc = spec.local_constraint
    out = []
    nonstop = lc.flight_rule == "non-stop"
    airlines = set(lc.airlines or [])
    orders = list(itertools.permutations(cities))
    if nonstop and not any(alt.linked(db, spec, o, lambda f: f.nonstop) for o in orders):
        out.append(Change(G.FLIGHT_RULE, lc.flight_rule, None, DROP_TEXT[G.FLIGHT_RULE](lc.flight_rule)))
        nonstop = False
    if airlines and not any(alt.linked(db, spec, o, lambda f: f.airline in airlines and (f.nonstop or not nonstop))
                            for o in orders):
        order = orders[0]
        stops = [spec.org, *order, spec.org]
        extra = []
        for a, b in itertools.pairwise(stops):
            fs = [f for f in db.flights_from(a) if f.destination == b and (f.nonstop or not nonstop)]
            if fs and not any(f.airline in airlines for f in fs):
                cheapest = min(fs, key=lambda f: f.price)
                if cheapest.airline and cheapest.airline not in extra:
                    extra.append(cheapest.airline)
        if extra:
            new = list(lc.airlines) + extra
            out.append(Change(G.AIRLINES, list(lc.airlines), new, "also accept " + ", ".join(extra)))
        else:
            out.append(Change(G.AIRLINES, list(lc.airlines), None, DROP_TEXT[G.AIRLINES](lc.airlines)))
    return out


def _estimate(spec: TripSpec, db: TravelDB, cities: list[str]) -> float | None:
    """A look-up estimate of the cheapest trip (legs in the listed order, cheapest of each)."""
    people, nights = spec.people_number, spec.days - 1
    meal = db.meta_number("meal_price_per_person")
    night = db.meta_number("night_price_per_person")
    order = cities[: spec.visiting_city_number]
    stops = [spec.org, *order, spec.org]
    days = [spec.date[0]] + [spec.date[min(len(spec.date) - 1, i)] for i in range(1, len(stops) - 2)] + [spec.date[-1]]
    total = 0.0
    for (a, b), d in zip(itertools.pairwise(stops), days):
        prices = [f.price * people for f in db.flights(a, b, d)]
        drive = db.drive(a, b)
        if drive is not None:
            prices.append(drive.taxi_cost * math.ceil(people / 4))
            prices.append(drive.self_driving_cost * math.ceil(people / 5))
        if not prices:
            return None
        total += min(prices)
    if meal is not None:
        total += meal * people * 3 * spec.days
    else:
        costs = sorted(r.average_cost for c in order for r in db.restaurants(c))
        total += sum(costs[: 3 * spec.days]) * people
    if night is not None:
        total += night * people * nights
    else:
        admits = ROOM_TYPE_ADMITS.get(spec.local_constraint.room_type or "", ())
        stays = [a.price * math.ceil(people / a.maximum_occupancy) for c in order for a in db.accommodations(c)
                 if not admits or a.room_type in admits]
        if stays:
            total += min(stays) * nights
    return total

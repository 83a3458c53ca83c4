"""Section 4, flights: one option per useful flight of each leg, and the flight rules.

Sound pre-filtering: for one (from, to, day) only the cheapest flight of each arrival bucket
(see :func:`legs.arrival_bucket`) can be worth choosing - every other constraint treats flights of
one bucket alike - so the others are left out. Flights that break the non-stop or airline rule
are kept (cheapest per bucket) and excluded under the labels ``flight_rule`` and ``airlines``,
so an unsat core can name those rules.
"""

from __future__ import annotations

import z3

from tripsmt.planner.encode import dates
from tripsmt.planner.encode.legs import TransportOption, add_option, arrival_bucket, city_pairs
from tripsmt.planner.encode.encoding import Encoding


def encode(p: Encoding) -> None:
    lc = p.spec.local_constraint
    nonstop = lc.flight_rule == "non-stop"
    airlines = set(lc.airlines or [])
    bad_rule, bad_airline = [], []
    n = 0
    for leg in range(p.k + 1):
        for a, b in city_pairs(p, leg):
            for day in dates.day_range(p, leg):
                best = {}
                for f in p.db.flights(a, b, p.spec.date[day]):
                    ok_rule = not nonstop or f.nonstop is True
                    ok_airline = not airlines or f.airline in airlines
                    arrival = f.arr_minute + (1440 if f.new_day else 0)
                    key = (arrival_bucket(arrival), ok_rule, ok_airline)
                    if key not in best or f.price < best[key].price:
                        best[key] = f
                for (bucket, ok_rule, ok_airline), f in best.items():
                    opt = add_option(
                        p,
                        TransportOption(
                            "flight", leg, a, b, cost=_cents(f.price) * p.people,
                            arrival_minute=f.arr_minute + (1440 if f.new_day else 0), day=day, flight=f,
                        ),
                    )
                    n += 1
                    if not ok_rule:
                        bad_rule.append(opt.var)
                    if not ok_airline:
                        bad_airline.append(opt.var)
    p.stats["flight_options"] = n
    if nonstop:
        p.require("flight_rule", [z3.Not(v) for v in bad_rule], "every flight must be non-stop")
    if airlines:
        p.require(
            "airlines", [z3.Not(v) for v in bad_airline], "every flight must be with " + ", ".join(sorted(airlines))
        )


def _cents(dollars: float) -> int:
    return int(round(dollars * 100))

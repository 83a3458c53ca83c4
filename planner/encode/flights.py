"""Section 4, flights: one option per useful flight of each leg, and the flight rules.

Sound pre-filtering: for one (from, to, day), flights whose times put every travel-day item in
the same places (:func:`legs.places`: the arrival under TravelPlanner's rules, the departure too
under the timeline rules) are alike to every other constraint, so of those only the ones no other
is both cheaper (or as cheap) and quicker (or as quick) than can be worth choosing: the cheapest,
the quickest, and any in between that is better at one than each quicker one is (an objective
may weigh price against time). Flights that break the non-stop or airline rule are kept (the same
way) and excluded under the labels ``flight_rule`` and ``airlines``, so an unsat core can name
those rules.
"""

from __future__ import annotations


from tripsmt.planner.encode import dates, timeline
from tripsmt.planner.encode.legs import TransportOption, add_option, city_pairs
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
                groups: dict[tuple, list] = {}
                for f in p.db.flights(a, b, p.spec.date[day]):  # cheapest first
                    ok_rule = not nonstop or f.nonstop is True
                    ok_airline = not airlines or f.airline in airlines
                    arrival = f.arr_minute + (1440 if f.new_day else 0)
                    key = (timeline.places(p.rules, f.dep_minute, arrival), ok_rule, ok_airline)
                    front = groups.setdefault(key, [])
                    if not front or f.minutes < front[-1].minutes:  # cheaper ones came first: keep if quicker
                        front.append(f)
                for (_, ok_rule, ok_airline), front in groups.items():
                    for f in front:
                        opt = add_option(
                            p,
                            TransportOption(
                                "flight", leg, a, b, cost=_cents(f.price) * p.people,
                                arrival_minute=f.arr_minute + (1440 if f.new_day else 0), day=day, flight=f,
                                depart_minute=f.dep_minute, minutes=f.minutes,
                            ),
                        )
                        n += 1
                        if not ok_rule:
                            bad_rule.append(opt.var)
                        if not ok_airline:
                            bad_airline.append(opt.var)
    p.stats["flight_options"] = n
    if nonstop:
        p.forbid("flight_rule", bad_rule, "every flight must be non-stop")
    if airlines:
        p.forbid(
            "airlines", bad_airline, "every flight must be with " + ", ".join(sorted(airlines))
        )


def _cents(dollars: float) -> int:
    return int(round(dollars * 100))

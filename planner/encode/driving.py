"""Section 5, driving: self-driving and taxi options for every drivable (from, to) of a leg.

A drive can happen on whatever day its leg does. Under TravelPlanner's rules it is assumed to
leave at 08:00; under the timeline rules it may leave at any minute from 06:00 and must arrive by
23:00, and it gets one option per departure that matters (:func:`timeline.drive_departures`:
right after a meal in the city left, or the last moment a meal still fits in the city reached).
It arrives its duration later. Costs follow TravelPlanner: self-driving int(km x 0.05) per car
of 5, a taxi int(km) per car of 4.
"""

from __future__ import annotations

from tripsmt.planner.encode import timeline
from tripsmt.planner.encode.legs import TransportOption, add_option, city_pairs
from tripsmt.planner.encode.encoding import Encoding


def encode(p: Encoding) -> None:
    n = 0
    for leg in range(p.k + 1):
        for a, b in city_pairs(p, leg):
            d = p.db.drive(a, b)
            if d is None:
                continue
            L = d.duration_minutes
            for depart in timeline.drive_departures(p.rules, L):
                for mode, cost in (("self-driving", d.self_driving_cost * p.cars(5)), ("taxi", d.taxi_cost * p.cars(4))):
                    add_option(p, TransportOption(mode, leg, a, b, cost * 100, depart + L, drive=d,
                                                  depart_minute=depart, minutes=L))
                    n += 1
    p.stats["drive_options"] = n

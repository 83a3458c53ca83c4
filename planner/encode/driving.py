"""Section 5, driving: a self-driving and a taxi option for every drivable (from, to) of a leg.

A drive can happen on whatever day its leg does; it is assumed to leave at 08:00, so it arrives
at 08:00 + its duration. Costs follow TravelPlanner: self-driving int(km x 0.05) per car of 5,
a taxi int(km) per car of 4.
"""

from __future__ import annotations

from tripsmt.planner.encode.legs import TransportOption, add_option, city_pairs
from tripsmt.planner.encode.encoding import DRIVE_DEPARTURE_MINUTE, Encoding


def encode(p: Encoding) -> None:
    n = 0
    for leg in range(p.k + 1):
        for a, b in city_pairs(p, leg):
            d = p.db.drive(a, b)
            if d is None:
                continue
            arrival = DRIVE_DEPARTURE_MINUTE + d.duration_minutes
            add_option(p, TransportOption("self-driving", leg, a, b, d.self_driving_cost * 100 * p.cars(5), arrival, drive=d))
            add_option(p, TransportOption("taxi", leg, a, b, d.taxi_cost * 100 * p.cars(4), arrival, drive=d))
            n += 2
    p.stats["drive_options"] = n

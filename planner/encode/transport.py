"""Section 3, transportation methods: exactly one option per leg, no self-driving mixed with
flights or taxis, and the user's rule ("no flight", "no self-driving", or "flight" only); under
the timeline rules, no day with more than 12 hours of driving or taxi (``daily_driving``).

It runs after the flight and driving sections have listed every leg's options, and records each
option's cost and its time on the way (:meth:`Encoding.travel_pairs`).
"""

from __future__ import annotations

import z3

from tripsmt.planner.encode.legs import legs
from tripsmt.planner.encode.encoding import Encoding
from tripsmt.planner import terms
from tripsmt.planner.clock import duration_words
from tripsmt.planner.encode.choose import exactly
from tripsmt.planner.rules import DAILY_DRIVE_LIMIT, DRIVE_EARLIEST, DRIVE_LATEST, DRIVING_MODES, TIMELINE

RULES = {
    "no flight": (("flight",), "no leg may be a flight (\"no flight\")"),
    "no self-driving": (("self-driving",), "no leg may be self-driving (\"no self-driving\")"),
    "flight": (("self-driving", "taxi"), "every leg must be a flight (flights only)"),
}


def encode(p: Encoding) -> None:
    all_opts = [o for leg in legs(p) for o in leg]
    for j, opts in enumerate(legs(p)):
        frm = p.spec.org if j == 0 else (p.v["candidates"][0] if len(p.v["candidates"]) == 1 else f"city {j}")
        to = p.spec.org if j == p.k else (p.v["candidates"][0] if len(p.v["candidates"]) == 1 else f"city {j + 1}")
        p.require(
            f"transport[leg {j}]",
            exactly([o.var for o in opts], 1),
            f"leg {j} ({frm} → {to}) needs a flight, a self-drive or a taxi on its day",
        )
    driving = [o.var for o in all_opts if o.mode == "self-driving"]
    others = [o.var for o in all_opts if o.mode != "self-driving"]
    if driving and others:
        p.require(
            "transport_conflict",
            z3.Not(z3.And(terms.or_(driving), terms.or_(others))),
            "a trip that self-drives cannot also fly or take a taxi",
        )
    rule = p.spec.local_constraint.transportation
    if rule in RULES:
        banned, why = RULES[rule]
        p.forbid("transportation_rule", [o.var for o in all_opts if o.mode in banned], why)
    if p.rules == TIMELINE:
        too_long = [o.var for o in all_opts if o.mode in DRIVING_MODES
                    and (o.minutes > DAILY_DRIVE_LIMIT or o.depart_minute < DRIVE_EARLIEST or o.arrival_minute > DRIVE_LATEST)]
        if too_long:
            p.forbid("daily_driving", too_long,
                      f"no day may hold more than {duration_words(DAILY_DRIVE_LIMIT)} of driving or taxi, "
                      "between 06:00 and 23:00 (tripsmt's timeline rules)")
    p.add_cost("transportation", [(o.var, o.cost) for o in all_opts])
    p.v["travel_minutes"] = [(o.var, o.minutes) for o in all_opts if o.minutes]

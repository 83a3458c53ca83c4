"""Section 2, departure dates: on which day each transportation happens.

Leg ``j`` (0 … k) leaves on day ``leg_day[j]``: the first on day 0, the last on the last day,
the others strictly in between and strictly increasing, so each city gets at least one night.
"""

from __future__ import annotations

import z3

from tripsmt.planner.encode.encoding import Encoding


def encode(p: Encoding) -> None:
    last = p.days - 1
    t = [z3.Int(f"leg_day[{j}]") for j in range(p.k + 1)]
    p.v["leg_day"] = t
    p.require(
        "departure_dates",
        [t[0] == 0, t[p.k] == last] + [t[j] < t[j + 1] for j in range(p.k)],
        f"the trip leaves on day 1, returns on day {p.days}, and spends at least a night in each "
        f"of the {p.k} cities",
    )


def day_range(p: Encoding, leg: int) -> range:
    """Days on which leg ``leg`` can happen at all."""
    if leg == 0:
        return range(0, 1)
    if leg == p.k:
        return range(p.days - 1, p.days)
    return range(leg, p.days - 1 - (p.k - leg) + 1)


def nights(p: Encoding, slot: int) -> z3.ArithRef:
    t = p.v["leg_day"]
    return t[slot + 1] - t[slot]

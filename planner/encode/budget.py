"""Section 9, budget: transportation + meals + accommodation within the budget (in cents)."""

from __future__ import annotations

import z3

from tripsmt.planner.encode.problem import Problem


def encode(p: Problem) -> None:
    if p.spec.budget is None:  # no budget given: the cheapest trip is asked for (solve optimises cost)
        return
    limit = int(round(p.spec.budget * 100))
    if not p.costs:
        # every cost is a sum of (Bool, cents): a pseudo-Boolean constraint propagates far
        # better than linear arithmetic over If-terms
        pairs = [pair for pairs in p.pb_costs.values() for pair in pairs]
        constraint = z3.PbLe(pairs, limit) if pairs else z3.BoolVal(0 <= limit)
    else:
        constraint = p.total_cost() <= limit
    p.require("budget", constraint, f"the whole trip must cost at most ${p.spec.budget:,.0f}")

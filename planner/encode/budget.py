"""Section 9, budget: transportation + meals + accommodation within the budget (in cents).

Every section's cost is a sum of (Bool, cents) pairs, so the budget is one pseudo-Boolean
constraint (it propagates far better than linear arithmetic over If-terms);
:meth:`Encoding.cost_at_most` picks the form, so an absurd but valid budget ($10⁹) is no
constraint at all rather than a number too large for Z3's pseudo-Boolean solver.
"""

from __future__ import annotations

import math

from tripsmt.planner.encode.encoding import Encoding
from tripsmt.planner.errors import SpecError


def encode(p: Encoding) -> None:
    budget = p.spec.budget
    if budget is None:  # no budget given: the cheapest trip is asked for (solve optimises cost)
        return
    if math.isnan(budget):
        raise SpecError("budget is not a number (NaN)", hint="give the budget in dollars, e.g. 2500")
    if math.isinf(budget):
        return  # every plan costs less than an infinite budget
    limit = math.floor(round(budget * 100, 6))  # cents; a plan within $12.345 costs at most 1234 cents
    p.require("budget", p.cost_at_most(limit), f"the whole trip must cost at most ${budget:,.0f}")

"""A request with no plan under tripsmt's timeline rules may have one under TravelPlanner's:
say so, with what that plan breaks ("only with 20 h 28 min of self-driving on day 1"), and
offer it - never silently.

:func:`travelplanner_plan` solves the request under TravelPlanner's rules (the same objective)
and reads the plan's breaches of the timeline from the independent verifier's timeline checks;
:func:`offer_travelplanner_plan` attaches it to an unsat result (``result.travelplanner_plan``),
which ``solve`` prints and the repair menu offers as one of its suggestions.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from tripsmt.planner.rules import TIMELINE, TRAVELPLANNER
from tripsmt.planner.spec import TripSpec


def travelplanner_plan(spec: TripSpec, db_path: str | Path, *, prefer: str | None = None,
                       timeout: float | None = 60.0) -> dict[str, Any] | None:
    """The plan TravelPlanner's rules admit for ``spec``, verified under them, with why the
    timeline rules refuse it; None when there is none either (or none was found in time)."""
    from tripsmt.planner.solve import solve_and_verify
    from tripsmt.planner.verify import verify

    result = solve_and_verify(spec, db_path, prefer=prefer, rules=TRAVELPLANNER, timeout=timeout)
    if not result.verified:
        return None
    breaches = verify(spec, result.plan, db_path, rules=TIMELINE).timeline
    broken = [r.reason for r in breaches.values() if r.status == "fail"]
    reason = "only by breaking tripsmt's timeline rules: " + "; ".join(broken) if broken else \
        "TravelPlanner's rules admit it"
    return {
        "rules": TRAVELPLANNER,
        "reason": reason,
        "breaches": broken,
        "cost": result.cost,
        "travel_minutes": result.travel_minutes,
        "objective": result.objective,
        "optimal": result.optimal,
        "verified": result.verified,
        "plan": result.plan,
        "timeline": result.timeline,
        "result": result,
    }


def offer_travelplanner_plan(result, db_path: str | Path, *, prefer: str | None = None,
                             timeout: float | None = 60.0) -> None:
    """For an unsat answer under the timeline rules, attach the TravelPlanner-rules plan (if any)."""
    if result.status != "unsat" or result.rules != TIMELINE:
        return
    found = travelplanner_plan(result.spec, db_path, prefer=prefer, timeout=timeout)
    if found is not None:
        result.travelplanner_plan = found

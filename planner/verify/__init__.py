"""The independent plan verifier: TravelPlanner's commonsense and hard checks.

``verify(spec, plan, db)`` returns a :class:`Verdict` with every commonsense check (8) and every
hard check (5, plus 3 for UnsatChristmas) as pass / fail / n/a with a reason. A plan is
*verified* when ``verdict.passed``. The verifier reads the database with its own SQL
(:mod:`tripsmt.planner.verify.dataview`) and the plan text with its own parser
(:mod:`tripsmt.planner.verify.parse`); it imports nothing from the solver or repair
(``tripsmt.planner.encode``, ``tripsmt.planner.solve``, ``tripsmt.planner.db.queries``,
``tripsmt.planner.repair``). It never raises on a malformed plan: the checks that cannot read a
field fail with the reason; a check that raises anything else is a bug in the verifier
(:class:`CheckCrashed`, an internal error), never a silent "fail". docs/verifier.md gives every
rule.
"""

from __future__ import annotations

from pathlib import Path
import sqlite3
from typing import Any

from tripsmt.planner.verify import commonsense as _cs
from tripsmt.planner.verify import hard as _hard
from tripsmt.planner.verify import unsatchristmas as _uc
from tripsmt.planner.rules import TIMELINE, TRAVELPLANNER
from tripsmt.planner.verify.commonsense import CheckCrashed
from tripsmt.planner.verify.dataview import DataView, as_dataview
from tripsmt.planner.verify.timeline import TIMELINE_CHECKS, check_timeline
from tripsmt.planner.verify.verdict import (
    COMMONSENSE,
    HARD,
    NA,
    PAPER_NAMES,
    UNSATCHRISTMAS_HARD,
    CheckResult,
    CostLine,
    Verdict,
    fail,
)

__all__ = [
    "TIMELINE_CHECKS",
    "COMMONSENSE",
    "HARD",
    "UNSATCHRISTMAS_HARD",
    "PAPER_NAMES",
    "CheckCrashed",
    "CheckResult",
    "CostLine",
    "DataView",
    "Verdict",
    "applicable_commonsense",
    "applicable_hard",
    "is_unsatchristmas",
    "verify",
]

#: the checks whose failure keeps the official scorer from evaluating the hard checks
GATES = ("is_not_absent", "is_valid_information_in_sandbox")


def is_unsatchristmas(spec: Any, view: DataView | None = None) -> bool:
    """UnsatChristmas rules apply to an UnsatChristmas spec or database."""
    return bool(getattr(spec, "is_unsatchristmas", False)) or (view is not None and view.is_unsatchristmas)


def applicable_commonsense(spec: Any, view: DataView | None = None) -> list[str]:
    """The commonsense checks that count for this query (all 8 for TravelPlanner)."""
    return _uc.applicable_commonsense() if is_unsatchristmas(spec, view) else list(COMMONSENSE)


def applicable_hard(spec: Any, view: DataView | None = None) -> list[str]:
    """The hard checks that count for this query: the budget + one per constraint present."""
    return _uc.applicable_hard(spec) if is_unsatchristmas(spec, view) else _hard.applicable_hard(spec)


def verify(spec: Any, plan: Any, db: str | Path | sqlite3.Connection | DataView, *, idx: int | None = None,
           rules: str = TRAVELPLANNER, times: Any = None) -> Verdict:
    """Check ``plan`` (a :class:`tripsmt.planner.plan.Plan`, a list of day records, or anything) for
    the query ``spec`` (a :class:`tripsmt.planner.spec.TripSpec`) against the database ``db``.

    ``rules="timeline"`` adds tripsmt's timeline checks (:mod:`tripsmt.planner.verify.timeline`),
    with ``times`` the times the plan states (a result's ``timeline``), when it has them."""
    view = as_dataview(db)
    verdict = _verify(spec, plan, view, idx)
    if rules == TIMELINE:
        verdict.rules = TIMELINE
        verdict.timeline = check_timeline(spec, verdict.records, view, times) if verdict.delivered else {
            k: fail("no plan was delivered") for k in TIMELINE_CHECKS}
    return verdict


def _verify(spec: Any, plan: Any, view: DataView, idx: int | None) -> Verdict:
    records = getattr(plan, "days", plan)
    if idx is None:
        idx = getattr(plan, "idx", None)
        if idx is None:
            idx = getattr(spec, "idx", None)
    uc = is_unsatchristmas(spec, view)
    dataset = "unsatchristmas" if uc else "travelplanner"
    hard_names = HARD + UNSATCHRISTMAS_HARD if uc else HARD

    delivered = isinstance(records, list) and len(records) > 0
    if not delivered:
        why = "no plan was delivered" if not records else f"the plan is not a list of day records ({type(records).__name__})"
        commonsense = {k: fail(why) for k in COMMONSENSE}
        if uc:
            for k in ("is_valid_restaurants", "is_valid_accommodation"):
                commonsense[k] = _uc.CHECKS[k](None)  # type: ignore[arg-type]
        applicable = set(applicable_hard(spec, view))
        hard = {
            k: (fail(why) if k in applicable else CheckResult(NA, "not in the query"))
            for k in hard_names
        }
        return Verdict(spec, records, dataset, False, commonsense, hard, False, [], idx)

    ctx = _cs.Context(spec, records, view)
    checks = _uc.CHECKS if uc else _cs.CHECKS
    commonsense = {k: _cs.run(checks[k], ctx, k) for k in COMMONSENSE}
    costs = (_uc.plan_costs if uc else _hard.plan_costs)(ctx)
    hard_checks = _uc.HARD_CHECKS if uc else _hard.HARD_CHECKS
    raw: dict[str, CheckResult] = {}
    for k in hard_names:
        if k == "valid_cost":
            raw[k] = _cs.run(lambda c: _hard.valid_cost(c, costs), ctx, k)
        else:
            raw[k] = _cs.run(hard_checks[k], ctx, k)
    gated = [k for k in GATES if not commonsense[k].ok]
    if gated:
        hard = {
            k: r if r.status == NA else fail(
                "not evaluated: the plan fails " + " and ".join(PAPER_NAMES[g].lower() for g in gated)
                + f" (on its own this check would {'pass' if r.passed else 'fail: ' + r.reason})"
            )
            for k, r in raw.items()
        }
    else:
        hard = raw
    return Verdict(spec, records, dataset, True, commonsense, hard, not gated, costs, idx)


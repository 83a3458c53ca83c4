"""tripsmt.planner.evaluate: TravelPlanner's metrics, denominators and gating."""

from __future__ import annotations

import pytest

from tripsmt.planner.evaluate import evaluate
from tests.verify.conftest import tiny_plan, tiny_spec


def specs():
    return [
        tiny_spec(idx=1, level="easy"),
        tiny_spec(idx=2, level="medium", local_constraint={"room type": "private room"}),
        tiny_spec(idx=3, level="hard", local_constraint={"room type": "entire room", "house rule": "parties",
                                                         "transportation": "no self-driving"}),
        tiny_spec(idx=4, level="easy", days=3),
    ]


def test_metrics_counts(tiny_view):
    broken = tiny_plan()
    broken[1]["lunch"] = "Nowhere, Beta"  # not in sandbox -> hard checks not evaluated
    plans = {1: tiny_plan(), 2: tiny_plan(), 3: tiny_plan(), 4: broken, 99: tiny_plan()}
    m = evaluate(specs(), plans, tiny_view, by=["level", "days"])
    d = m.to_dict()
    assert d["n"] == 4 and d["delivered"] == 4
    # commonsense: 8 x 4 = 32; plan 4 fails one check
    assert d["counts"]["commonsense_micro"] == {"passed": 31, "total": 32}
    assert d["commonsense_macro"] == pytest.approx(3 / 4)
    # hard denominators: 1 + 0, 1 + 1, 1 + 3, 1 + 0 = 8; passes: 1, 2 (private ok), 2 of 4 (budget,
    # transportation; entire room and parties fail), plan 4 gated: 0
    assert d["counts"]["hard_micro"] == {"passed": 5, "total": 8}
    assert d["counts"]["hard_macro"] == {"passed": 2, "total": 4}
    assert d["counts"]["final_pass_rate"] == {"passed": 2, "total": 4}
    assert d["unmatched_plans"] == [99]
    assert set(d["by"]) == {"level", "days"}
    assert list(d["by"]["level"]) == ["easy", "medium", "hard"]
    assert d["by"]["level"]["easy"]["n"] == 2 and d["by"]["level"]["easy"]["final_pass_rate"] == 0.5
    assert d["by"]["days"]["3"]["n"] == 4


def test_undelivered_counts_in_denominators(tiny_view):
    m = evaluate(specs(), {1: tiny_plan()}, tiny_view)
    d = m.to_dict()
    assert d["delivered"] == 1 and d["delivery_rate"] == 0.25
    assert d["counts"]["commonsense_micro"] == {"passed": 8, "total": 32}
    assert d["counts"]["hard_micro"] == {"passed": 1, "total": 8}
    rec = {r["idx"]: r for r in m.per_plan()}
    assert rec[2]["delivered"] is False and rec[2]["commonsense"]["is_not_absent"] is False
    assert rec[2]["hard"] == {"valid_cost": False, "valid_room_rule": None, "valid_cuisine": None,
                              "valid_room_type": False, "valid_transportation": None}


def test_per_plan_shape(tiny_view):
    m = evaluate(specs()[:1], {1: tiny_plan()}, tiny_view)
    (rec,) = m.per_plan()
    assert {"idx", "commonsense", "hard", "reasons"} <= set(rec)
    assert rec["idx"] == 1 and rec["passed"] is True and rec["reasons"] == {}
    assert all(v is True for v in rec["commonsense"].values())
    assert rec["hard"]["valid_cost"] is True and rec["hard"]["valid_cuisine"] is None


def test_empty_query_set(tiny_view):
    d = evaluate([], {}, tiny_view).to_dict()
    assert d["n"] == 0 and d["final_pass_rate"] is None


def test_unknown_breakdown(tiny_view):
    with pytest.raises(ValueError):
        evaluate(specs(), {}, tiny_view, by=["colour"])

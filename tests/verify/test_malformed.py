"""Malformed plans never make the verifier raise: the checks that cannot read a field fail."""

from __future__ import annotations

import copy
import json

import pytest

from tripsmt.planner.evaluate import evaluate
from tripsmt.planner.verify import COMMONSENSE, verify
from tests.verify.conftest import tiny_plan, tiny_spec, uc_plan, uc_spec

GARBAGE = [
    None,
    [],
    "a plan",
    42,
    {"days": 1},
    [1, 2, 3],
    ["day one", "day two", "day three"],
    [{}, {}, {}],
    [None, None, None],
    [{"days": 1, "current_city": None}],
    [{"current_city": 7, "transportation": ["x"], "breakfast": {"a": 1}}] * 3,
    [{"days": 1, "current_city": "from Alpha", "transportation": "Flight Number: F001"}] * 3,
    [{"days": d, "current_city": "from  to ", "transportation": "from to", "breakfast": ",", "lunch": ", ",
      "dinner": "(", "attraction": ";;;", "accommodation": "(Eastland)"} for d in (1, 2, 3)],
    [{"days": 1, "current_city": "", "transportation": "", "breakfast": "", "lunch": "", "dinner": "",
      "attraction": "", "accommodation": "x"}] * 3,
    [{"days": 1, "current_city": "Beta", "transportation": "flight number: F001, from Alpha to Beta",
      "breakfast": "-", "lunch": "-", "dinner": "-", "attraction": "-", "accommodation": "-"}] * 3,
]


def mutants():
    """Every key of every day removed, set to None, to a number, to a list, to garbage text."""
    base = tiny_plan()
    for d in range(3):
        for key in base[d]:
            for value in ("<del>", None, 0, 3.5, ["x"], {"k": "v"}, "", "garbage", "from to", ", ", "\n,\n"):
                plan = copy.deepcopy(base)
                if value == "<del>":
                    del plan[d][key]
                else:
                    plan[d][key] = value
                yield plan


@pytest.mark.parametrize("plan", GARBAGE, ids=range(len(GARBAGE)))
def test_garbage_never_raises(tiny_view, plan):
    v = verify(tiny_spec(), plan, tiny_view)
    assert not v.passed
    assert set(v.commonsense) == set(COMMONSENSE)
    assert all(r.status in ("pass", "fail", "n/a") for r in {**v.commonsense, **v.hard}.values())
    v.to_dict()
    from rich.console import Console

    Console(file=open("/dev/null", "w"), width=100).print(v)


def test_undelivered(tiny_view):
    for plan in (None, []):
        v = verify(tiny_spec(local_constraint={"room type": "private room"}), plan, tiny_view)
        assert not v.delivered
        assert all(r.status == "fail" for r in v.commonsense.values())
        assert v.hard["valid_cost"].status == "fail" and v.hard["valid_room_type"].status == "fail"
        assert v.hard["valid_cuisine"].status == "n/a"


def test_every_single_field_mutation_never_raises(tiny_view):
    base = tiny_plan()
    n = must_fail = 0
    for plan in mutants():
        v = verify(tiny_spec(), plan, tiny_view)
        assert all(r.status in ("pass", "fail", "n/a") for r in {**v.commonsense, **v.hard}.values())
        json.dumps(v.to_dict())  # the per-plan record stays writable
        n += 1
        # a missing field (other than the unchecked "days") or a broken current_city is never
        # verified; other mutants may pass as officially (an empty travel-day meal, "days": 0, ...)
        changed = [(d, k) for d in range(3) for k in base[d] if plan[d].get(k, "<del>") != base[d][k]]
        if any(k == "current_city" or (k != "days" and k not in plan[d]) for d, k in changed):
            must_fail += 1
            assert not v.passed, changed
    assert n > 200 and must_fail >= 50


def test_unsatchristmas_garbage_never_raises(uc_db):
    for plan in GARBAGE:
        assert not verify(uc_spec(), plan, uc_db).passed
    base = uc_plan()
    for d in range(3):
        for key in base[d]:
            for value in (None, 5, "", "x", "from A to B"):
                plan = copy.deepcopy(base)
                plan[d][key] = value
                json.dumps(verify(uc_spec(), plan, uc_db).to_dict())


def test_evaluate_with_garbage(tiny_view):
    specs = [tiny_spec(idx=i) for i in range(1, len(GARBAGE) + 2)]
    plans = {i + 1: p for i, p in enumerate(GARBAGE)}
    plans[len(GARBAGE) + 1] = tiny_plan()
    m = evaluate(specs, plans, tiny_view)
    d = m.to_dict()
    assert d["n"] == len(specs) and d["final_pass_rate"] == pytest.approx(1 / len(specs))


def test_a_null_night_is_not_verified(tiny_view):
    # the official check crashes on this; a night without lodging must not pass as verified
    plan = tiny_plan()
    plan[0]["accommodation"] = None
    v = verify(tiny_spec(), plan, tiny_view)
    assert not v.passed
    result = v.commonsense["is_valid_accommodation"]
    assert result.status == "fail" and "day 1 accommodation is null" in result.reason
    # on the last day a null means "no lodging needed", like "-"
    plan = tiny_plan()
    plan[-1]["accommodation"] = None
    assert verify(tiny_spec(), plan, tiny_view).commonsense["is_valid_accommodation"].status == "pass"


@pytest.mark.parametrize("table, name", [("commonsense", "is_valid_restaurants"), ("hard", "valid_room_type")])
def test_a_check_that_raises_is_a_bug_not_a_fail(tiny_view, monkeypatch, table, name):
    """Malformed input fails a check with its reason; any other exception is the verifier's own
    bug and must surface (an internal error), never pass for a "fail" of the plan."""
    from tripsmt.planner.verify import CheckCrashed, commonsense, hard

    def broken(ctx):
        raise KeyError("a bug")

    monkeypatch.setitem(commonsense.CHECKS if table == "commonsense" else hard.HARD_CHECKS, name, broken)
    spec = tiny_spec(local_constraint={"room type": "private room"})
    with pytest.raises(CheckCrashed, match=f"check {name} raised KeyError") as caught:
        verify(spec, tiny_plan(), tiny_view)
    assert isinstance(caught.value.__cause__, KeyError)


def test_a_cost_computation_that_raises_is_a_bug_not_a_fail(tiny_view, monkeypatch):
    from tripsmt.planner.verify import hard

    def broken(ctx):
        raise TypeError("a bug")

    monkeypatch.setattr(hard, "plan_costs", broken)
    with pytest.raises(TypeError, match="a bug"):
        verify(tiny_spec(), tiny_plan(), tiny_view)

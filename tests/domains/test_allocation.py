"""Task allocation: schema, hand-made optima, the independent checker, the paper's scenarios."""

from __future__ import annotations

import itertools

import pytest
from tripsmt.planner.domains.allocation import (
    AllocationSpec,
    fits_within,
    independent_check,
    least_makespan,
    load,
)
from tripsmt.planner.domains.base import INFEASIBLE, OPTIMAL, Answer
from tripsmt.planner.errors import SpecError

from tests.domains.conftest import solve


def brute_force(spec: AllocationSpec) -> int:
    """Every allocation of a tiny scenario, tried."""
    best = None
    splits = [[(a, b, n - a - b) for a in range(n + 1) for b in range(n + 1 - a)] for n in spec.counts]
    for per_type in itertools.product(*splits):
        loads = [sum(per_type[t][r] * spec.times[r][t] for t in range(3)) for r in range(3)]
        best = max(loads) if best is None else min(best, max(loads))
    return best


TINY = [2, 3, 1, 4, 2, 9, 3, 5, 2, 6, 6, 1]  # 2 A, 3 B, 1 C; robot A 4/2/9, B 3/5/2, C 6/6/1


def test_tiny_scenario_matches_brute_force_and_hand_count():
    spec = load(TINY)
    assert brute_force(spec) == 6  # e.g. A: 3 B (6); B: 2 A (6); C: 1 C (1)
    r = solve("task_allocation", TINY)
    assert r.answer.status == OPTIMAL and r.answer.objective == 6 and r.check.passed
    alloc = r.answer.solution["allocation"]
    assert sum(alloc[robot]["taskB"] for robot in alloc) == 3


@pytest.mark.parametrize("values", [
    [5, 4, 3, 7, 3, 8, 2, 9, 4, 6, 5, 3],
    [6, 0, 2, 1, 50, 50, 50, 1, 50, 50, 50, 1],
    [3, 3, 3, 10, 10, 10, 10, 10, 10, 10, 10, 10],
])
def test_checker_optimum_matches_brute_force(values):
    spec = load(values)
    assert least_makespan(spec) == brute_force(spec)
    assert fits_within(spec, brute_force(spec)) and not fits_within(spec, brute_force(spec) - 1)


def test_checker_refuses_wrong_plans():
    spec = load(TINY)
    good = {"robotA": {"taskA": 0, "taskB": 3, "taskC": 0}, "robotB": {"taskA": 2, "taskB": 0, "taskC": 0},
            "robotC": {"taskA": 0, "taskB": 0, "taskC": 1}}
    assert independent_check(spec, Answer(OPTIMAL, solution={"allocation": good})).passed
    slow = {"robotA": {"taskA": 2, "taskB": 3, "taskC": 1}, "robotB": {"taskA": 0, "taskB": 0, "taskC": 0},
            "robotC": {"taskA": 0, "taskB": 0, "taskC": 0}}
    c = independent_check(spec, Answer(OPTIMAL, solution={"allocation": slow}))
    assert not c.passed and "makespan 23, the least is 6" in c.reason and c.optimum == 6
    one_over = {"robotA": {"taskA": 0, "taskB": 3, "taskC": 0}, "robotB": {"taskA": 1, "taskB": 0, "taskC": 0},
                "robotC": {"taskA": 1, "taskB": 0, "taskC": 1}}  # loads 6, 3, 7
    c = independent_check(spec, Answer(OPTIMAL, solution={"allocation": one_over}))
    assert not c.passed and "makespan 7, the least is 6" in c.reason
    short = {**good, "robotC": {"taskA": 0, "taskB": 0, "taskC": 0}}
    c = independent_check(spec, Answer(OPTIMAL, solution={"allocation": short}))
    assert not c.passed and "0 tasks of type taskC are allocated, there are 1" in c.reason
    assert not independent_check(spec, Answer(INFEASIBLE)).passed


def test_object_form_equals_the_list_form():
    assert load({"tasks": [2, 3, 1], "times": [[4, 2, 9], [3, 5, 2], [6, 6, 1]]}) == load(TINY)


@pytest.mark.parametrize(("query", "message"), [
    ([1, 2, 3], "12 integers, this one 3"),
    ([1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, "x"], "not an integer"),
    ([1, 2, 3, 0, 5, 6, 7, 8, 9, 10, 11, 12], "at least 1"),
    ([-1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12], "outside 0..10000"),
    ({"tasks": [1, 2, 3]}, "a list of 12 integers or"),
])
def test_bad_scenarios_are_refused_clearly(query, message):
    with pytest.raises(SpecError) as err:
        load(query)
    assert message in err.value.message


@pytest.mark.shared
@pytest.mark.parametrize("index", [0, 19])
def test_paper_scenarios_fast_subset(scenarios, index):
    r = solve("task_allocation", scenarios["task_allocation"][index])
    assert r.answer.status == OPTIMAL and r.check.passed, r.check.reason


@pytest.mark.shared
@pytest.mark.slow
def test_all_25_paper_scenarios_proven_optimal(scenarios):
    results = [solve("task_allocation", q) for q in scenarios["task_allocation"]]
    assert len(results) == 25
    assert all(r.answer.status == OPTIMAL and r.check.passed for r in results), [r.check.reason for r in results]

"""Warehouse routing: schema, hand-made optima, infeasible lists (the reason names the task),
the independent checker, the paper's scenarios (6 of 25 infeasible)."""

from __future__ import annotations

import math

import pytest
from tripsmt.planner.domains.base import INFEASIBLE, OPTIMAL, Answer
from tripsmt.planner.domains.warehouse import independent_check, load, unoffered
from tripsmt.planner.errors import SpecError

from tests.domains.conftest import solve

# stations: 0 home at the origin; task 1 at station 1 (near) or 2 (far); task 2 at station 3
HAND = {
    "task_id": [1, 2],
    "coordinates": [[0, 0], [1, 0], [5, 0], [1, 1]],
    "station_task": [[9], [1], [1, 2], [2]],
    "task_number": 2,
}


def test_hand_made_route_is_the_shortest():
    # 0 → 1 → 3 → 0: 1 + 1 + √2 (via station 2 would be 5 + …)
    r = solve("warehouse", HAND)
    assert r.answer.status == OPTIMAL and r.answer.solution["route"] == [0, 1, 3, 0]
    assert math.isclose(r.answer.objective, 2 + math.sqrt(2)) and r.check.passed


def test_one_station_for_two_tasks_in_a_row_costs_nothing_between():
    q = {**HAND, "task_id": [1, 1, 2], "task_number": 3}
    r = solve("warehouse", q)
    assert r.answer.solution["route"] == [0, 1, 1, 3, 0] and r.check.passed


def test_unoffered_task_is_infeasible_and_named():
    q = {**HAND, "task_id": [1, 7, 2], "task_number": 3}
    r = solve("warehouse", q)
    assert r.answer.status == INFEASIBLE
    assert r.answer.core == ["task[2]"]
    assert r.answer.reasons == ["no station offers task 7 (number 2 of the list), so the robot cannot do it"]
    assert r.answer.solution == {"unoffered": [{"position": 2, "task": 7}]}
    assert r.check.passed and r.check.feasible is False


def test_every_unoffered_task_is_named():
    q = {**HAND, "task_id": [7, 1, 8, 2, 7], "task_number": 5}
    r = solve("warehouse", q)
    assert [u["task"] for u in r.answer.solution["unoffered"]] == [7, 8, 7]
    assert r.check.passed
    assert r.check.reason == "infeasible indeed: no station offers task 7 (number 1, 5 of the list); task 8 (number 3 of the list)"


def test_checker_refuses_a_made_up_route_and_a_wrong_reason():
    infeasible = load({**HAND, "task_id": [1, 7], "task_number": 2})
    made_up = Answer(OPTIMAL, objective=3.0, solution={"route": [0, 1, 3, 0]})
    assert not independent_check(infeasible, made_up).passed
    wrong = Answer(INFEASIBLE, solution={"unoffered": [{"position": 1, "task": 1}]})
    c = independent_check(infeasible, wrong)
    assert not c.passed and "which a station offers" in c.reason
    assert not independent_check(infeasible, Answer(INFEASIBLE, solution={})).passed
    spec = load(HAND)
    assert not independent_check(spec, Answer(INFEASIBLE, solution={"unoffered": []})).passed
    c = independent_check(spec, Answer(OPTIMAL, solution={"route": [0, 2, 3, 0]}))
    assert not c.passed and "the shortest is" in c.reason
    c = independent_check(spec, Answer(OPTIMAL, solution={"route": [0, 3, 3, 0]}))
    assert not c.passed and "does not offer it" in c.reason
    c = independent_check(spec, Answer(OPTIMAL, solution={"route": [1, 1, 3, 0]}))
    assert not c.passed and "start and end at station 0" in c.reason


@pytest.mark.parametrize(("query", "message"), [
    ({**HAND, "task_id": []}, "at least 1"),
    ({**HAND, "station_task": [[1]]}, "each of the 4 stations"),
    ({**HAND, "task_number": 5}, "task_number is 5"),
    ({k: v for k, v in HAND.items() if k != "coordinates"}, "no 'coordinates'"),
])
def test_bad_scenarios_are_refused_clearly(query, message):
    with pytest.raises(SpecError) as err:
        load(query)
    assert message in err.value.message


@pytest.mark.shared
def test_six_paper_scenarios_have_a_task_no_station_offers(scenarios):
    infeasible = [i for i, q in enumerate(scenarios["warehouse"]) if unoffered(load(q))]
    assert infeasible == [1, 16, 21, 22, 23, 24]


@pytest.mark.shared
@pytest.mark.parametrize("index", [0, 1, 23])
def test_paper_scenarios_fast_subset(scenarios, index):
    r = solve("warehouse", scenarios["warehouse"][index])
    assert r.check.passed, r.check.reason


@pytest.mark.shared
@pytest.mark.slow
def test_all_25_paper_scenarios(scenarios):
    results = [solve("warehouse", q) for q in scenarios["warehouse"]]
    statuses = [r.answer.status for r in results]
    assert statuses.count(INFEASIBLE) == 6 and statuses.count(OPTIMAL) == 19
    assert all(r.check.passed for r in results), [r.check.reason for r in results]

"""Block picking: schema, hand-made optima, the independent checker, the paper's scenarios."""

from __future__ import annotations

import pytest
from tripsmt.planner.domains.base import INFEASIBLE, OPTIMAL, Answer
from tripsmt.planner.domains.block import COLORS, DOMAIN, independent_check, load
from tripsmt.planner.errors import SpecError

from tests.domains.conftest import solve

RED, YELLOW, BLACK = 0, 1, 2


def scene(scores, colors, required, pick=None):
    q = {"block_number": len(scores), "score": scores, "colors": colors, "color": required}
    if pick is not None:
        q["pick"] = pick
    return q


SMALL = scene([5, 9, 1, 7, 8, 3], [RED, YELLOW, RED, BLACK, RED, YELLOW], ["red", "yellow"], pick=3)


def test_small_scene_has_the_known_optimum():
    # red or yellow blocks: 0 (5), 1 (9), 2 (1), 4 (8), 5 (3) → best three: 1, 4, 0 = 22 (block 3 is black)
    r = solve("block", SMALL)
    assert r.answer.status == OPTIMAL and r.answer.objective == 22
    assert sorted(r.answer.solution["blocks"]) == [0, 1, 4]
    assert r.check.passed and r.check.optimum == 22


def test_ties_still_verify():
    r = solve("block", scene([4, 4, 4, 4], [RED] * 4, ["red"], pick=2))
    assert r.answer.objective == 8 and r.check.passed


def test_too_few_blocks_of_the_colour_is_infeasible_with_the_reason():
    r = solve("block", scene([5, 9, 1], [RED, YELLOW, BLACK], ["black"], pick=2))
    assert r.answer.status == INFEASIBLE
    assert "only 1 have the colour black" in r.answer.reasons[0]
    assert r.check.passed and r.check.feasible is False


@pytest.mark.parametrize(("blocks", "why"), [
    ([1, 4, 4], "more than once"),
    ([1, 4], "2 blocks picked, 3 required"),
    ([1, 4, 3], "block 3 is black"),
    ([1, 4, 5], "the best is 22"),
    ([1, 4, 99], "not blocks of the scene"),
])
def test_checker_refuses_wrong_plans(blocks, why):
    spec = load(SMALL)
    check = independent_check(spec, Answer(OPTIMAL, objective=0, solution={"blocks": blocks}))
    assert not check.passed and why in check.reason


def test_checker_refuses_a_false_infeasible():
    check = independent_check(load(SMALL), Answer(INFEASIBLE))
    assert not check.passed and "called infeasible" in check.reason


def test_default_pick_is_ten():
    assert load(scene(list(range(12)), [RED] * 12, ["red"])).pick == 10


@pytest.mark.parametrize(("query", "message"), [
    ({"score": [1], "colors": [0], "color": ["red"]}, "no 'block_number'"),
    (scene([1, 2], [0], ["red"]), "block_number is 2 but there are 2 scores and 1 colours"),
    (scene([1], [7], ["red"]), "colors[0] is 7, outside 0..4"),
    (scene([1], [0], ["green"]), "unknown colour 'green'"),
    (scene([1], [0], []), "non-empty list"),
    (scene([1], [0], ["red"], pick=0), "pick is 0"),
    ([1, 2, 3], "must be a JSON object"),
])
def test_bad_scenarios_are_refused_clearly(query, message):
    with pytest.raises(SpecError) as err:
        load(query)
    assert message in err.value.message


def test_colour_names_are_the_papers():
    assert COLORS == ("red", "yellow", "black", "pink", "blue")
    assert DOMAIN.name == "block"


@pytest.mark.shared
@pytest.mark.parametrize("index", [0, 1])
def test_paper_scenarios_fast_subset(scenarios, index):
    r = solve("block", scenarios["block"][index])
    assert r.answer.status == OPTIMAL and r.check.passed, r.check.reason


@pytest.mark.shared
@pytest.mark.slow
def test_all_25_paper_scenarios_proven_optimal(scenarios):
    results = [solve("block", q) for q in scenarios["block"]]
    assert len(results) == 25
    assert all(r.answer.status == OPTIMAL and r.check.passed for r in results), [r.check.reason for r in results]

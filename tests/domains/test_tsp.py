"""TSP (open path): schema, hand-made optima, the independent checker, the paper's scenarios."""

from __future__ import annotations

import itertools
import math

import pytest
from tripsmt.planner.domains.base import INFEASIBLE, OPTIMAL, Answer
from tripsmt.planner.domains.tsp import independent_check, load, shortest_open_path
from tripsmt.planner.errors import SpecError

from tests.domains.conftest import solve

# five cities on a line, listed out of order: the shortest open path walks the line, length 4
LINE = [[2, 0], [0, 0], [4, 0], [1, 0], [3, 0]]
# a unit square plus its centre: best open path side, half-diagonal in, half-diagonal out, side: 2 + √2
# (three sides and then the centre would be 3 + √0.5, longer)
SQUARE = [[0, 0], [1, 0], [1, 1], [0, 1], [0.5, 0.5]]


def brute_force(cities) -> float:
    return min(sum(math.dist(cities[a], cities[b]) for a, b in itertools.pairwise(order))
               for order in itertools.permutations(range(len(cities))))


def test_cities_on_a_line_are_walked_in_order():
    r = solve("tsp", LINE)
    assert r.answer.status == OPTIMAL and math.isclose(r.answer.objective, 4)
    assert r.answer.solution["order"] in ([1, 3, 0, 4, 2], [2, 4, 0, 3, 1])
    assert r.check.passed


def test_square_with_centre_matches_brute_force():
    r = solve("tsp", {"cities": SQUARE})
    assert math.isclose(r.answer.objective, 2 + math.sqrt(2))
    assert math.isclose(r.check.optimum, brute_force(SQUARE)) and r.check.passed


def test_held_karp_matches_brute_force_on_seven_random_cities():
    import random

    rng = random.Random(7)
    for _ in range(5):
        cities = [[rng.random(), rng.random()] for _ in range(7)]
        assert math.isclose(shortest_open_path(load(cities)), brute_force(cities))


def test_checker_refuses_wrong_orders():
    spec = load(LINE)
    assert independent_check(spec, Answer(OPTIMAL, solution={"order": [1, 3, 0, 4, 2]})).passed
    c = independent_check(spec, Answer(OPTIMAL, solution={"order": [0, 1, 2, 3, 4]}))
    assert not c.passed and "the shortest is 4" in c.reason
    c = independent_check(spec, Answer(OPTIMAL, solution={"order": [1, 3, 0, 4, 4]}))
    assert not c.passed and "exactly once" in c.reason
    assert not independent_check(spec, Answer(INFEASIBLE)).passed


@pytest.mark.parametrize(("query", "message"), [
    ([[0, 0]], "at least 2"),
    ([[0, 0], [1]], "not a pair of finite numbers"),
    ([[0, 0], [1, float("nan")]], "not a pair of finite numbers"),
    ({"towns": []}, "list of [x, y] city coordinates"),
    ([[i, 0] for i in range(17)], "at most 16"),
])
def test_bad_scenarios_are_refused_clearly(query, message):
    with pytest.raises(SpecError) as err:
        load(query)
    assert message in err.value.message


@pytest.mark.shared
@pytest.mark.parametrize("index", [1, 2])
def test_paper_scenarios_fast_subset(scenarios, index):
    r = solve("tsp", scenarios["tsp"][index])
    assert r.answer.status == OPTIMAL and r.check.passed, r.check.reason


@pytest.mark.shared
@pytest.mark.slow
def test_all_25_paper_scenarios_proven_optimal(scenarios):
    results = [solve("tsp", q) for q in scenarios["tsp"]]
    assert len(results) == 25
    assert all(r.answer.status == OPTIMAL and r.check.passed for r in results), [r.check.reason for r in results]

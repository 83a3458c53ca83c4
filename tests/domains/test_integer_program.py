"""The exact solver of domain programs: branch and bound over Z3's linear optimum, labelled
infeasibility, lazy constraints, time limits (never reported as proofs)."""

from __future__ import annotations

import itertools
import random
import time
from fractions import Fraction

import pytest
import z3
from tripsmt.planner.domains.integer_program import IntegerProgram, linear_sum


def knapsack(weights, values, capacity) -> IntegerProgram:
    p = IntegerProgram()
    xs = [p.binary(f"x{i}") for i in range(len(weights))]
    p.require(linear_sum(w * x for w, x in zip(weights, xs)) <= capacity)
    p.set_objective("maximize", linear_sum(v * x for v, x in zip(values, xs)))
    p.output("chosen", lambda v: [i for i in range(len(xs)) if v[f"x{i}"] == 1])
    return p


def test_knapsack_optimum_and_plan():
    p = knapsack([3, 4, 3], [10, 21, 30], 7)
    out = p.solve()
    assert (out.status, out.objective) == ("optimal", 51)  # items 1 and 2: weight 7
    assert p.finish()["solution"]["chosen"] == [1, 2]


def test_integral_optimum_below_a_fractional_relaxation():
    # the relaxation takes item 2 and 2/3 of item 0 (6 + 8/3); the best whole choice is items 0 and 1: 8
    p = knapsack([3, 3, 4], [4, 4, 6], 6)
    out = p.solve()
    assert (out.status, out.objective) == ("optimal", 8)
    assert out.nodes > 1  # branching was needed


def test_hand_checked_integer_program():
    # minimise 3a + 2b with a + b >= 3.5, a, b whole numbers in 0..5  ->  a = 0, b = 4: 8
    p = IntegerProgram()
    a, b = p.var("a", lo=0, hi=5, integral=True), p.var("b", lo=0, hi=5, integral=True)
    p.require(a + b >= Fraction(7, 2))
    p.set_objective("minimize", 3 * a + 2 * b)
    out = p.solve()
    assert (out.status, out.objective) == ("optimal", 8)
    assert (out.values["a"], out.values["b"]) == (0, 4)


def test_infeasible_names_every_independent_labelled_reason():
    p = IntegerProgram()
    x = p.binary("x")
    p.require(x >= 0, "fine", "x may be anything")
    p.require(z3.BoolVal(False), "first", "the first reason")
    p.require(x >= 2, "second", "x cannot reach 2")
    p.set_objective("minimize", x)
    out = p.solve()
    assert out.status == "infeasible"
    assert out.core == ["first", "second"]
    assert out.reasons == ["the first reason", "x cannot reach 2"]


def test_infeasible_only_in_integers_is_proven_by_exhausting_the_tree():
    p = IntegerProgram()
    x = p.var("x", lo=0, hi=3, integral=True)
    p.require(2 * x == 3)  # x = 1.5 is the only real solution
    p.set_objective("minimize", x)
    out = p.solve()
    assert out.status == "infeasible" and out.core == []
    assert "exhausted" in out.reasons[0]


def test_lazy_constraints_are_added_when_violated():
    p = IntegerProgram()
    x, y = p.binary("x"), p.binary("y")
    p.set_objective("maximize", x + y)
    calls = []

    def not_both(values, integral):
        calls.append(dict(values))
        return [x + y <= 1]

    p.add_lazy(not_both)
    out = p.solve()
    assert (out.status, out.objective) == ("optimal", 1)
    assert out.cuts == 1  # added once (violated by x = y = 1), then satisfied


def test_maximising_an_epigraph_is_unbounded_not_optimal():
    p = IntegerProgram()
    a = p.var("a", lo=0, hi=3, integral=True)
    m = p.max_of([2 * a, a + 1], "m")
    p.set_objective("maximize", m)
    assert p.solve().status == "unbounded"


def test_max_of_integral_loads_is_integral():
    p = IntegerProgram()
    a = p.var("a", lo=0, hi=3, integral=True)
    assert p.max_of([2 * a, a + 1], "m") is not None and p.is_integral(p.vars["m"])
    r = p.var("r")
    assert not p.is_integral(r) and not p.is_integral(a * Fraction(1, 2))


def test_a_time_limit_is_never_a_proof():
    # 30 items: the search cannot finish in a millisecond
    p = knapsack([7 + i % 5 for i in range(30)], [11 + (i * 7) % 13 for i in range(30)], 60)
    result = p.finish(timeout=0.001)
    assert result["status"] in ("unknown", "feasible")
    assert result["proven"] is False


def test_one_objective_only():
    p = IntegerProgram()
    x = p.binary("x")
    p.set_objective("minimize", x)
    try:
        p.set_objective("maximize", x)
    except ValueError as exc:
        assert "already has an objective" in str(exc)
    else:  # pragma: no cover
        raise AssertionError("a second objective was accepted")


def test_no_objective_gives_a_feasible_plan_without_an_optimality_claim():
    p = IntegerProgram()
    x = p.binary("x")
    p.require(x == 1)
    result = p.finish()
    assert result["status"] == "feasible" and "objective" not in result and result["proven"] is False


@pytest.mark.parametrize("integral_values", [True, False])
def test_branch_and_bound_matches_brute_force_on_random_knapsacks(integral_values):
    rng = random.Random(11 if integral_values else 12)
    for _ in range(40):
        n = rng.randint(3, 8)
        weights = [rng.randint(1, 9) for _ in range(n)]
        values = [rng.randint(1, 20) if integral_values else Fraction(rng.randint(10, 200), 7) for _ in range(n)]
        capacity = rng.randint(1, sum(weights))
        best = max(sum(v for v, t in zip(values, take) if t)
                   for take in itertools.product((0, 1), repeat=n)
                   if sum(w for w, t in zip(weights, take) if t) <= capacity)
        out = knapsack(weights, values, capacity).solve()
        assert (out.status, out.objective) == ("optimal", best), (weights, values, capacity)


def test_a_time_limit_after_a_plan_is_found_gives_that_plan_unproven():
    p = knapsack([3, 3, 4], [4, 4, 6], 6)  # the root is fractional: branching is needed

    def slow(values, integral):
        if integral:
            time.sleep(0.4)  # the clock runs out while the first whole plan is being looked at
        return []

    p.add_lazy(slow)
    result = p.finish(timeout=0.3)
    assert result["status"] == "feasible" and result["proven"] is False
    assert "objective" in result and result["reason_unknown"] == "time limit during branch and bound"

"""The Markdown itinerary: every day, its entries and its cost, the total, the verdict."""

from __future__ import annotations

import json

import pytest

from tests.export.readback import check_markdown
from tests.export.test_ics import DEMO_CASES, demo_spec, solved, solved_case
from tripsmt.planner.export import from_result, render
from tripsmt.planner.export.markdown import md


@pytest.fixture(scope="module")
def demo() -> dict:
    return solved(demo_spec())


@pytest.mark.parametrize("case", list(DEMO_CASES))
def test_every_day_and_cost_is_in_the_itinerary(case):
    data = solved_case(case)
    check_markdown(render(from_result(data), "md"), data)


def test_a_multi_city_itinerary():
    data = solved(demo_spec("demo_trip_multi.json"))
    text = render(from_result(data), "md")
    check_markdown(text, data)
    assert text.count("\n| ") >= len(data["timeline"]["stays"]) + len(data["plan"])


def test_the_itinerary_says_what_the_plan_is_best_for(demo):
    text = render(from_result(demo), "md")
    assert f"**Best for:** {demo['objective']}" in text and "(proven best)" in text
    assert "floating local times" in text
    budget = demo["verification"]["budget"]
    assert f"against a budget of ${budget:,.0f}" in text


def test_checks_catch_a_wrong_day_cost(demo):
    text = render(from_result(demo), "md")
    broken = text.replace("Day 2 costs **$", "Day 2 costs **$1", 1)
    with pytest.raises(AssertionError):
        check_markdown(broken, demo)


def test_an_unverified_itinerary_says_so_first(demo):
    bad = json.loads(json.dumps(demo))
    bad["verified"] = False
    bad["verification"]["reasons"] = {"valid_cost": "over the budget by $5"}
    text = render(from_result(bad), "md")
    head = text.split("## Day 1")[0]
    assert "NOT VERIFIED" in head and "over the budget by $5" in head
    check_markdown(text, bad)


def test_names_are_escaped():
    assert md("Joe's *Best* | Bar_#1") == "Joe's \\*Best\\* \\| Bar\\_\\#1"

"""End to end with the stub backend: the bundled model's calls, recorded by ``make record-stubs``
(models/stub/requests.toml), replayed exactly - parse, the model's code for every section,
sandbox, solver, verifier - fast and without llama.cpp."""

from __future__ import annotations

import json
import tomllib

import pytest
from typer.testing import CliRunner

from tripsmt.cli.app import app
from tripsmt.planner.llm.grammar import matches
from tripsmt.planner.paths import demo_db, resource_dir

runner = CliRunner()
REQUESTS = {r["name"]: r["text"] for r in tomllib.loads(
    (resource_dir("models") / "stub" / "requests.toml").read_text())["request"]}


#: requests with a plan only under TravelPlanner's rules (one-city: no flights, Chicago-Denver
#: is a 20-hour drive)
RULES = {"one-city": ("--rules", "travelplanner")}


def plan(name: str, *args: str):
    res = runner.invoke(app, ["plan", REQUESTS[name], "--backend", "stub", "--yes", "--json", *RULES.get(name, ()), *args])
    return res, (json.loads(res.stdout) if res.stdout.strip().startswith("{") else None)


@pytest.mark.parametrize("name", ["multi-city", "one-city"])
def test_recorded_requests_become_verified_plans_written_by_the_model(name):
    res, out = plan(name)
    assert res.exit_code == 0, res.output
    assert out["verified"] and out["verification"]["passed"] and out["backend"] == "stub"
    assert out["model_failure"] is None
    sections = out["sections"]
    # every section is the model's choice or forced by its grammar (one program); the chosen
    # ones are right (their effect is the reference's), and the counts say the same
    assert len(sections) == 9 and all(s["source"] in ("model", "forced") for s in sections)
    chosen = [s for s in sections if s["decision"] == "chosen"]
    assert chosen and all(s["source"] == "model" and s["right"] and s["programs"] > 1 for s in chosen)
    assert all(s["programs"] == 1 for s in sections if s["decision"] == "forced")
    assert (out["chosen"], out["chosen_right"], out["forced"]) == (len(chosen), len(chosen), 9 - len(chosen))


def test_the_model_code_is_what_the_section_grammar_admits():
    from tripsmt.planner.db.queries import TravelDB
    from tripsmt.planner.travel.sections import travel_sections

    res, out = plan("multi-city")
    from tripsmt.planner.spec import TripSpec

    spec = TripSpec.from_dict(out["spec"])
    for section, ran in zip(travel_sections(spec, TravelDB(demo_db())), out["sections"]):
        if ran["source"] != "model":
            continue
        lines = [ln for ln in ran["code"].splitlines() if ln.strip()]
        text = "".join(ln + "\n" for ln in lines[1:])  # the first step is in the prompt
        assert matches(section.grammar, text), section.name


def test_the_wishes_reach_the_code_and_the_plan():
    res, out = plan("one-city")
    code = {s["name"]: s["code"] for s in out["sections"]}
    assert 'plan.forbid("flight")' in code["transportation methods"]
    assert 'meals.require_cuisine("Italian")' in code["restaurants"]
    assert not any("Flight Number" in d["transportation"] for d in out["plan"])
    assert out["verification"]["hard"]["valid_cuisine"] is True


def test_no_plan_reports_reasons_in_words():
    res, out = plan("no-plan")
    assert res.exit_code == 1, res.output
    assert out["status"] == "unsat" and "budget" in out["core"]
    assert any(w["topic"] == "budget" and "$100" in w["text"] for w in out["why"])


def test_a_request_nobody_recorded_is_a_stub_miss_naming_the_template():
    # two cities to choose the order of: a section the model is asked (an all-forced program asks none)
    res = runner.invoke(app, ["plan", "5 days from Atlanta to 2 cities in Florida starting 2022-03-16 for 2, budget 4444",
                              "--backend", "stub", "--yes"])
    assert res.exit_code == 5
    assert "travel/codegen" in res.stderr and "--record" in res.stderr

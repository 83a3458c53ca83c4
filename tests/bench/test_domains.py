"""``bench domains --input llm``: what the model decided per domain (forced, chosen, chosen right,
its own programs right), beside chance's figures when they were measured."""

from __future__ import annotations

import json

from tripsmt.planner.bench.domains import run

from tests.domains import doubles
from tests.domains.doubles import ScriptedBackend
from tests.test_engine import BLOCK, GOOD, SMALL


def test_the_model_share_is_counted_per_domain_beside_chance():
    scenarios = {"block": [BLOCK, BLOCK], "tsp": [SMALL["tsp"]]}
    model = run(scenarios, input="llm", backend=ScriptedBackend(GOOD), backend_name="scripted", sandbox=doubles)
    wrong = {**GOOD, "blocks": ['blocks = BlockSearch.run(["red"])\n']}
    model.chance = run(scenarios, input="llm", backend=ScriptedBackend(wrong), backend_name="random", sandbox=doubles)
    out = json.loads(json.dumps(model.to_dict()))
    block, tsp = out["domains"]["block"], out["domains"]["tsp"]
    # block: blocks and pick are chosen (and right), the objective forced, in each of two scenarios
    assert (block["forced"], block["chosen"], block["chosen_right"]) == (2, 4, 4)
    assert block["own_program_right"] == 2 and block["has_choice"] and block["model_failures"] == 0
    # tsp: every section's grammar admits one program - nothing for the model to decide
    assert (tsp["forced"], tsp["chosen"], tsp["own_program_right"], tsp["all_forced"]) == (3, 0, 0, 1)
    assert not tsp["has_choice"]
    # chance, beside: one colour of two is a wrong choice, a model failure, no own program right
    assert block["chance"]["chosen_right"] == 2 and block["chance"]["own_program_right"] == 0
    assert block["chance"]["model_failures"] == 2
    assert out["scenarios"]["block"][0]["chosen_right"] == 2 and out["scenarios"]["block"][0]["own_program_right"]
    from rich.console import Console

    console = Console(record=True, width=250)
    console.print(model)
    text = console.export_text()
    assert "chance: own program right" in text and "no choice" in text

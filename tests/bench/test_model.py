"""``tripsmt model bench``'s measure: the model's decisions beside chance's, per part."""

from __future__ import annotations

import json

from tripsmt.planner.bench.model import measure

from tests.domains.doubles import ScriptedBackend
from tests.test_engine import BLOCK, GOOD


def test_domains_are_measured_beside_chance(tmp_path, monkeypatch):
    from tripsmt.planner.bench import domains

    scenarios = tmp_path / "s.json"
    scenarios.write_text(json.dumps({"block": [BLOCK, BLOCK, BLOCK]}))
    original = domains.run
    monkeypatch.setattr(domains, "run", lambda *a, **k: original(*a, **k, sandbox=__import__(
        "tests.domains.doubles", fromlist=["x"])))
    wrong = {**GOOD, "pick": ["picked = blocks.pick(3, distinct=False)\n"]}
    result = measure(ScriptedBackend(GOOD), queries=None, db=None, scenarios=scenarios, requests=None,
                     limits=(1, 2, 1), chance=ScriptedBackend(wrong))
    out = json.loads(json.dumps(result.to_dict()))
    block = out["domains"]["block"]
    assert block["n"] == 2 and block["own_program_right"] == 2 and block["chance"]["own_program_right"] == 0
    assert block["chosen_right"] == 4 and block["chance"]["chosen_right"] == 2
    assert out["model"] == "scripted" and any("travel: skipped" in n for n in out["notes"])
    from rich.console import Console

    console = Console(record=True, width=160)
    console.print(result)
    assert "chance: own program right" in console.export_text()

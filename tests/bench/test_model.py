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


def test_chance_interrupted_by_ctrl_c_says_so(tiny_db, monkeypatch):
    """Ctrl-C during chance's run stops it as it stops the model's, and the figures say they are partial
    (the command then exits 130), never a partial run printed as whole."""
    from tests.conftest import tiny_spec
    from tripsmt.planner import pipeline
    from tripsmt.planner.bench.natural import chance_of

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(pipeline, "plan_request", interrupted)
    spec = tiny_spec()
    spec.query = "3 days from Alpha to Beta"
    out = chance_of([spec], tiny_db, backend=type("B", (), {"name": "random", "seed": 0})())
    assert out["interrupted_by"] == "SIGINT"

"""``tripsmt model bench`` on the real bundled model (``-m model``): speed aside, what it decides
in travel and the domains and the parse thresholds it earns, each beside chance."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from tests.conftest import need_model

pytestmark = pytest.mark.model
EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def test_model_bench_prints_the_models_decisions_beside_chance_and_the_thresholds(tmp_path):
    need_model()
    from tripsmt.cli.app import app
    from tripsmt.planner.paths import demo_db

    from tests.test_engine import SMALL

    demo = json.loads((EXAMPLES / "demo_trip.json").read_text())
    query = dict(demo, idx=1, query=f"Plan a 3-day trip from {demo['org']} to {demo['dest']} starting {demo['date'][0]} "
                                    f"for {demo['people_number']} people with a budget of ${demo['budget']}, no flights")
    query["local_constraint"] = {**(demo.get("local_constraint") or {}), "transportation": "no flight"}
    queries = tmp_path / "q.jsonl"
    queries.write_text(json.dumps(query) + "\n")
    scenarios = tmp_path / "s.json"
    scenarios.write_text(json.dumps({name: [SMALL[name]] for name in ("block", "task_allocation")}))
    res = CliRunner().invoke(app, ["model", "bench", "--no-speed", "--queries", queries, "--db", demo_db(),
                                   "--scenarios", scenarios, "--requests", queries, "--limit", "1", "--json"])
    assert res.exit_code == 0, res.output
    out = json.loads(res.stdout)
    travel = out["travel"]
    assert travel["queries"] == 1 and travel["model"]["forced"] + travel["model"]["chosen"] == 9
    assert travel["chance"]["forced"] == travel["model"]["forced"]  # the same grammars, so the same forced ones
    block = out["domains"]["block"]
    assert block["has_choice"] and "chance" in block and block["chosen"] == block["chance"]["chosen"]
    parse = out["parse"]
    assert parse["requests"] == 1 and set(parse["thresholds"]) <= {"house_rule", "room_type", "transportation",
                                                                    "org", "dest"}
    assert out["model"] == "gemma3-270m"

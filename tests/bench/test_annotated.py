"""``tripsmt bench annotated``: tripsmt's plan against an annotator's, by the verifier's ruler."""

from __future__ import annotations

import json

from typer.testing import CliRunner

from tests.verify.conftest import tiny_plan, tiny_spec
from tripsmt.cli.app import app
from tripsmt.planner.bench import annotated

runner = CliRunner()


def annotated_spec(idx: int, plan: list[dict], **kw):
    s = tiny_spec(idx=idx, **kw)
    s.extra["annotated_plan"] = plan
    return s


def test_the_default_plan_is_measured_against_the_annotated_one(tiny_db):
    # the annotator's plan: two 1 h 30 min flights; a slow one drives 9 hours each way
    slow = tiny_plan()
    slow[0]["transportation"] = "Self-driving, from Alpha to Beta, duration: 9 hours 10 mins, distance: 900 km, cost: 45"
    slow[2]["transportation"] = "Self-driving, from Beta to Alpha, duration: 9 hours 12 mins, distance: 905 km, cost: 45"
    result = annotated.run([annotated_spec(1, tiny_plan()), annotated_spec(2, slow)], tiny_db)
    first, second = result.pairs
    assert first.their_minutes == 180 and second.their_minutes == 18 * 60 + 22
    assert first.planned and first.verified and first.optimal
    assert first.minutes == 180 and first.no_slower and first.no_dearer  # the fastest: flights, the cheapest ones
    assert second.no_slower and second.minutes < second.their_minutes  # flying beats driving 18 hours
    assert (second.cost, second.their_cost) == (310.0, 340.0)  # the annotator also chose dearer meals
    f = result.figures()
    assert (f["n"], f["no_slower"], f["faster"], f["no_dearer"], f["worse_on_both"]) == (2, 2, 1, 2, 0)
    json.dumps(result.to_dict())


def test_cheapest_is_never_dearer_and_the_cli_prints_the_figures(tiny_db, tmp_path):
    q = tmp_path / "train.jsonl"
    s = annotated_spec(1, tiny_plan())
    q.write_text(json.dumps(s.to_dict()) + "\n")
    res = runner.invoke(app, ["bench", "annotated", "--queries", str(q), "--db", str(tiny_db), "--prefer", "cheapest",
                              "--json"])
    assert res.exit_code == 0, res.output
    out = json.loads(res.stdout)
    assert out["no_dearer"] == 1 and out["objective"] == "cheapest" and out["rules"] == "travelplanner"
    assert out["input"].startswith("oracle spec")
    table = runner.invoke(app, ["bench", "annotated", "--queries", str(q), "--db", str(tiny_db)])
    assert "costs no more than the annotated plan" in table.stdout and "1 of 1" in table.stdout


def test_a_file_without_annotated_plans_is_refused(tiny_db, tmp_path):
    q = tmp_path / "dev.jsonl"
    q.write_text(tiny_spec(idx=1).to_json() + "\n")
    res = runner.invoke(app, ["bench", "annotated", "--queries", str(q), "--db", str(tiny_db)])
    assert res.exit_code == 2 and "annotated_plan" in res.stderr

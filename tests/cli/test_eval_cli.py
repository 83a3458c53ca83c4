"""``tripsmt eval`` through typer's CliRunner."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from tripsmt.cli.app import app
from tests.verify.conftest import tiny_plan, tiny_spec, tp_db  # noqa: F401  (tp_db is a fixture)

runner = CliRunner()

KEYS = {"n", "delivered", "delivery_rate", "commonsense_micro", "commonsense_macro", "hard_micro", "hard_macro",
        "final_pass_rate"}


def run(*args):
    return runner.invoke(app, ["eval", *[str(a) for a in args]])


@pytest.fixture()
def files(tmp_path):
    q = tmp_path / "queries.jsonl"
    specs = [tiny_spec(idx=1), tiny_spec(idx=2, level="medium", local_constraint={"room type": "entire room"}),
             tiny_spec(idx=3, level="hard")]
    q.write_text("".join(s.to_json() + "\n" for s in specs))
    p = tmp_path / "plans.jsonl"
    repeated = tiny_plan()
    repeated[1]["dinner"] = repeated[0]["lunch"]
    p.write_text(
        json.dumps({"idx": 1, "plan": tiny_plan()}) + "\n" + json.dumps({"idx": 2, "plan": repeated}) + "\n"
    )  # idx 3 missing: undelivered
    return q, p


def test_table(tiny_db, files):
    q, p = files
    res = run("--queries", q, "--plans", p, "--db", tiny_db)
    assert res.exit_code == 0, res.output
    for label in ("Delivery rate", "Commonsense pass rate (micro)", "Hard constraint pass rate (macro)",
                  "Final pass rate"):
        assert label in res.stdout
    assert "66.7%" in res.stdout and "2/3" in res.stdout and "15/24" in res.stdout


def test_json(tiny_db, files):
    q, p = files
    res = run("-q", q, "-p", p, "--db", tiny_db, "--json")
    assert res.exit_code == 0, res.output
    data = json.loads(res.stdout)
    assert KEYS <= set(data)
    assert data["n"] == 3 and data["delivered"] == 2
    assert data["delivery_rate"] == pytest.approx(2 / 3)
    assert data["commonsense_micro"] == pytest.approx(15 / 24)
    assert data["commonsense_macro"] == pytest.approx(1 / 3)
    assert data["hard_micro"] == pytest.approx(2 / 4)  # budget x 3 + room type; passes: 1 + 1 (budget)
    assert data["final_pass_rate"] == pytest.approx(1 / 3)


def test_per_plan_and_by(tiny_db, files, tmp_path):
    q, p = files
    out = tmp_path / "out" / "per_plan.jsonl"
    res = run("-q", q, "-p", p, "--db", tiny_db, "--per-plan", out, "--by", "level,days", "--json")
    assert res.exit_code == 0, res.output
    data = json.loads(res.stdout)
    assert set(data["by"]) == {"level", "days"} and data["by"]["level"]["medium"]["n"] == 1
    records = [json.loads(line) for line in out.read_text().splitlines()]
    assert [r["idx"] for r in records] == [1, 2, 3]
    r2 = records[1]
    assert r2["commonsense"]["is_valid_restaurants"] is False
    assert "repeated" in r2["reasons"]["is_valid_restaurants"]
    assert r2["hard"]["valid_room_type"] is False and r2["hard"]["valid_cuisine"] is None
    assert records[2]["delivered"] is False
    assert set(records[0]["commonsense"]) == {
        "is_reasonable_visiting_city", "is_valid_restaurants", "is_valid_attractions", "is_valid_accommodation",
        "is_valid_transportation", "is_valid_information_in_current_city", "is_valid_information_in_sandbox",
        "is_not_absent"}
    assert set(records[0]["hard"]) == {"valid_cost", "valid_room_rule", "valid_cuisine", "valid_room_type",
                                       "valid_transportation"}


def test_by_table_and_show(tiny_db, files):
    q, p = files
    res = run("-q", q, "-p", p, "--db", tiny_db, "--by", "level", "--show", 2)
    assert res.exit_code == 0, res.output
    assert "By level" in res.stdout and "medium" in res.stdout
    assert "Diverse Restaurants" in res.stdout and "FAIL" in res.stdout and "NOT VERIFIED" in res.stdout


def test_show_of_no_such_idx_is_an_error(tiny_db, files):
    q, p = files
    res = run("-q", q, "-p", p, "--db", tiny_db, "--show", 99)
    assert res.exit_code == 2 and "--show 99: no query" in res.stderr
    assert "Delivery rate" not in res.stdout  # refused before any work


def test_invalid_query_specs_are_refused(tiny_db, files, tmp_path):
    _, p = files
    q = tmp_path / "bad.jsonl"
    q.write_text(tiny_spec(idx=1).to_json().replace('"budget": ', '"budget": -') + "\n")
    res = run("-q", q, "-p", p, "--db", tiny_db)
    assert res.exit_code == 2 and "query idx 1: budget must be positive" in res.stderr


def test_per_plan_is_written_whole_or_not_at_all(tiny_db, files, tmp_path):
    q, p = files
    folder = tmp_path / "taken"
    folder.mkdir()
    res = run("-q", q, "-p", p, "--db", tiny_db, "--per-plan", folder)
    assert res.exit_code == 2 and "is a folder" in res.stderr and list(folder.iterdir()) == []


def test_default_db_from_env(tiny_db, files, monkeypatch):
    q, p = files
    monkeypatch.setenv("TRIPSMT_DB", str(tiny_db))
    res = run("-q", q, "-p", p, "--json")
    assert res.exit_code == 0, res.output


def test_errors(tiny_db, files, tmp_path):
    q, p = files
    bad = tmp_path / "bad.jsonl"
    bad.write_text("{not json\n")
    res = run("-q", q, "-p", bad, "--db", tiny_db)
    assert res.exit_code == 2 and "not valid JSON" in res.output and "Traceback" not in res.output
    res = run("-q", q, "-p", p, "--db", tmp_path / "missing.sqlite")
    assert res.exit_code == 3 and "does not exist" in res.output
    res = run("-q", tmp_path / "nope.jsonl", "-p", p, "--db", tiny_db)
    assert res.exit_code == 2
    res = run("-q", q, "-p", p, "--db", tiny_db, "--by", "colour")
    assert res.exit_code == 2 and "--by" in res.output


@pytest.mark.shared
def test_train_plans_on_shared_db(tp_db, shared, tmp_path):  # noqa: F811  (tp_db is the imported fixture)
    plans = tmp_path / "train_plans.jsonl"
    with open(plans, "w") as fh:
        for line in (shared / "travelplanner" / "queries" / "train.jsonl").read_text().splitlines():
            q = json.loads(line)
            fh.write(json.dumps({"idx": q["idx"], "plan": q["annotated_plan"]}) + "\n")
    res = run("-q", shared / "travelplanner" / "queries" / "train.jsonl", "-p", plans, "--db", tp_db, "--json")
    assert res.exit_code == 0, res.output
    data = json.loads(res.stdout)
    assert data["counts"]["commonsense_micro"] == {"passed": 360, "total": 360}
    assert data["counts"]["hard_micro"] == {"passed": 105, "total": 105}  # TravelPlanner's train denominators
    assert data["final_pass_rate"] == 1.0 and data["sandbox"] == "partial-flights"


def test_the_timeline_rules_are_reported_beside_the_official_figures(tiny_db, files, tmp_path):
    q, p = files
    official = json.loads(run("-q", q, "-p", p, "--db", tiny_db, "--json").stdout)
    # a third plan that is official but dines in Beta after leaving it at noon
    late = tiny_plan()
    late[2]["dinner"], late[1]["dinner"] = "Beta Diner 4, Beta", "Beta Diner 6, Beta"
    p.write_text(p.read_text() + json.dumps({"idx": 3, "plan": late}) + "\n")
    plain = json.loads(run("-q", q, "-p", p, "--db", tiny_db, "--json").stdout)
    both = json.loads(run("-q", q, "-p", p, "--db", tiny_db, "--json", "--rules", "timeline").stdout)
    assert official["rules"] == plain["rules"] == "travelplanner" and "timeline_pass_rate" not in plain
    assert {k: both[k] for k in KEYS} == {k: plain[k] for k in KEYS}  # the official figures do not move
    assert both["rules"] == "timeline" and both["timeline_counts"]["timeline_pass"] == {"passed": 2, "total": 3}
    assert list(both["timeline_failures"]) == ["3"] and "valid_day_times" in both["timeline_failures"]["3"]
    table = run("-q", q, "-p", p, "--db", tiny_db, "--rules", "timeline")
    assert "tripsmt's timeline rules" in table.stdout and "2/3" in table.stdout


def test_a_verifier_bug_is_an_internal_error_not_a_failed_plan(tiny_db, files, monkeypatch):
    from tripsmt.planner.verify import commonsense

    def broken(ctx):
        raise KeyError("a bug")

    monkeypatch.setitem(commonsense.CHECKS, "is_valid_restaurants", broken)
    q, p = files
    res = run("-q", q, "-p", p, "--db", tiny_db, "--json")
    assert res.exit_code == 70, res.output
    assert "internal error: CheckCrashed: the verifier's check is_valid_restaurants raised KeyError" in res.stderr
    assert "Traceback" not in res.stderr
    debug = runner.invoke(app, ["--debug", "eval", "-q", str(q), "-p", str(p), "--db", str(tiny_db)])
    assert debug.exit_code == 70 and "Traceback (most recent call last)" in debug.stderr
    assert "KeyError: 'a bug'" in debug.stderr  # the original exception, chained

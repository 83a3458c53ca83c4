"""``tripsmt parse`` and ``tripsmt bench parse`` through typer's CliRunner."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from tripsmt.cli.app import app
from typer.testing import CliRunner

runner = CliRunner()
REQUESTS = Path(__file__).resolve().parents[1] / "data" / "requests"
REQUEST = "Chicago to Denver, 3 days, March 16-18 2026, 2 people, $1,500, we'd rather not fly"


def run(*args, **kw):
    return runner.invoke(app, [str(a) for a in args], **kw)


def test_parse_prints_each_field_with_its_source():
    res = run("parse", REQUEST)
    assert res.exit_code == 0, res.output
    for word in ("Chicago", "Denver", "2026-03-16", "$1,500", "no flight", "rather", "text"):
        assert word in res.stdout


def test_parse_json_is_one_object():
    res = run("parse", REQUEST, "--json")
    assert res.exit_code == 0
    d = json.loads(res.stdout)
    assert d["spec"]["org"] == "Chicago" and d["fields"]["transportation"]["value"] == "no flight"
    assert d["missing"] == [] and d["mode"] == "extractor"


def test_parse_reads_stdin():
    res = run("parse", "-", "--json", input="3 days from Chicago to Denver\n")
    assert res.exit_code == 0
    d = json.loads(res.stdout)
    assert d["query"] == "3 days from Chicago to Denver"
    assert d["missing"] == ["date", "people_number", "budget"] and d["spec"] is None  # it names no traveller: asked


def test_parse_unknown_city_is_one_error_line_with_a_hint():
    res = run("parse", "From Chicago to Bostn, 3 days")
    assert res.exit_code == 2
    assert "Traceback" not in res.output
    assert "error:" in res.output and "Bostn" in res.output and "hint:" in res.output


def test_parse_bad_input():
    assert run("parse", "  ").exit_code == 2
    res = run("parse", REQUEST, "--mode", "magic")
    assert res.exit_code == 2 and "mode" in res.output
    res = run("parse", REQUEST, "--today", "yesterday")
    assert res.exit_code == 2 and "--today" in res.output
    res = run("parse", REQUEST, "--db", "/nonexistent.sqlite")
    assert res.exit_code == 3


def test_parse_today_reads_yearless_dates():
    d = json.loads(run("parse", "Chicago to Denver March 9-11", "--today", "2026-05-01", "--json").stdout)
    assert d["fields"]["date"]["value"][0] == "2027-03-09" and d["fields"]["date"]["source"] == "default"


def test_bench_parse_json(tmp_path):
    demo_lines = [line for line in (REQUESTS / "dev.jsonl").read_text().splitlines() if '"db": "demo"' in line][:8]
    # a ninth query whose gold budget the request does not say: the extractor reads $6,000, and
    # the bench must count that field (and that query) as wrong
    wrong = json.loads(demo_lines[0])
    assert wrong["budget"] == 6000 and "$6,000" in wrong["query"]
    wrong.update(id="wrong-gold", budget=6500)
    qf = tmp_path / "q.jsonl"
    qf.write_text("\n".join(demo_lines + [json.dumps(wrong)]) + "\n")
    res = run("bench", "parse", "--queries", qf, "--json")
    assert res.exit_code == 0, res.output
    d = json.loads(res.stdout)
    assert d["queries"] == 9 and d["mode"] == "extractor"
    assert d["all_fields_right"] == pytest.approx(8 / 9, abs=1e-4)
    assert d["field_accuracy"]["budget"] == pytest.approx(8 / 9, abs=1e-4)
    assert {f: a for f, a in d["field_accuracy"].items() if f != "budget"} == dict.fromkeys(
        ["org", "dest", "days", "visiting_city_number", "date", "people_number", "house_rule", "cuisine",
         "room_type", "transportation"], 1.0)
    assert d["misses"] == [{"id": "wrong-gold", "field": "budget", "gold": 6500, "got": 6000.0, "flagged": False}]
    assert d["silent_errors"] == 1 and d["seconds_per_query"]["p50"] >= 0
    res = run("bench", "parse", "--queries", qf)
    assert res.exit_code == 0 and "all fields right" in res.stdout


def test_bench_parse_needs_the_travelplanner_database_for_its_queries(tmp_path):
    line = next(x for x in (REQUESTS / "dev.jsonl").read_text().splitlines() if '"travelplanner"' in x)
    qf = tmp_path / "q.jsonl"
    qf.write_text(line + "\n")
    res = run("bench", "parse", "--queries", qf, "--db", tmp_path / "tp.sqlite")
    assert res.exit_code == 3 and "tripsmt db import" in res.output


def test_fused_mode_backend_errors_are_one_line():
    res = run("parse", REQUEST, "--mode", "fused", "--backend", "nosuch")
    assert res.exit_code == 2 and "Traceback" not in res.output and "stub" in res.output
    # the stub backend without a recorded transcript: a miss that names the template
    res = run("parse", "Chicago to Denver, 3 days, flying is not really for us", "--mode", "fused", "--backend", "stub")
    assert res.exit_code == 5 and "Traceback" not in res.output and "parse/choose" in res.output


@pytest.mark.shared
def test_bench_parse_on_travelplanner_queries(shared, shared_tp_db):
    res = run("bench", "parse", "--queries", shared / "travelplanner" / "queries" / "train.jsonl", "--db", shared_tp_db,
              "--json", "--limit", "10")
    assert res.exit_code == 0, res.output
    d = json.loads(res.stdout)
    assert d["queries"] == 10 and d["all_fields_right"] >= 0.9

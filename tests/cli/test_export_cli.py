"""``tripsmt export`` and the ``--export`` option of ``solve``: files, refusals, exit codes."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from tests.export.readback import calendar_description, check_ics, check_markdown, money_words, read_ics
from tripsmt.cli.app import app

ROOT = Path(__file__).resolve().parents[2]
SPEC = str(ROOT / "examples" / "demo_trip.json")
runner = CliRunner()


@pytest.fixture(scope="module")
def saved(tmp_path_factory) -> Path:
    r = runner.invoke(app, ["solve", SPEC, "--json"])
    assert r.exit_code == 0, r.output
    path = tmp_path_factory.mktemp("export") / "plan.json"
    path.write_text(r.stdout)
    return path


def test_solve_exports_by_suffix_and_never_overwrites(tmp_path):
    out = tmp_path / "trip.ics"
    r = runner.invoke(app, ["solve", SPEC, "--export", str(out)])
    assert r.exit_code == 0, r.output
    first = out.read_text()
    assert first.startswith("BEGIN:VCALENDAR")
    r = runner.invoke(app, ["solve", SPEC, "--export", str(out)])
    assert r.exit_code == 2 and "exists" in r.output and "--force" in r.output
    assert out.read_text() == first
    r = runner.invoke(app, ["solve", SPEC, "--export", str(out), "--force"])
    assert r.exit_code == 0, r.output


def test_solve_refuses_an_unknown_format_before_solving(tmp_path):
    r = runner.invoke(app, ["solve", SPEC, "--export", str(tmp_path / "trip.txt")])
    assert r.exit_code == 2 and "cannot tell the export format" in r.output
    assert "verified plan" not in r.output
    r = runner.invoke(app, ["solve", SPEC, "--export", str(tmp_path / "trip.txt"), "--format", "ics"])
    assert r.exit_code == 0, r.output
    assert (tmp_path / "trip.txt").read_text().startswith("BEGIN:VCALENDAR")


@pytest.mark.parametrize("fmt, check", [("ics", check_ics), ("md", check_markdown)])
def test_solve_and_a_saved_plan_export_to_a_file_and_to_stdout(saved, tmp_path, fmt, check):
    data = json.loads(saved.read_text())
    out = tmp_path / "out" / f"trip.{fmt}"
    r = runner.invoke(app, ["export", str(saved), "--out", str(out)])  # the format from the suffix
    assert r.exit_code == 0, r.output
    check(out.read_text(), data)
    r = runner.invoke(app, ["export", str(saved), "--to", fmt])
    assert r.exit_code == 0
    check(r.stdout, data)
    if fmt == "md":  # solve --json carries the spec: the itinerary names its travellers
        assert data["spec"]["people_number"] == 2 and "2 travellers" in r.stdout
    r = runner.invoke(app, ["solve", SPEC, "--export", str(tmp_path / f"solved.{fmt}")])
    assert r.exit_code == 0, r.output
    check((tmp_path / f"solved.{fmt}").read_text(), data)


def test_export_refuses_its_own_input_and_a_folder(saved, tmp_path):
    before = saved.read_text()
    r = runner.invoke(app, ["export", str(saved), "--to", "ics", "--out", str(saved), "--force"])
    assert r.exit_code == 2 and "input" in r.output
    assert saved.read_text() == before
    r = runner.invoke(app, ["export", str(saved), "--to", "ics", "--out", str(tmp_path)])
    assert r.exit_code == 2 and "folder" in r.output


def test_an_unverified_plan_needs_unverified(saved, tmp_path):
    data = json.loads(saved.read_text())
    data["verified"] = False
    data["verification"]["passed"] = False
    data["verification"]["reasons"] = {"valid_cost": "over the budget"}
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(data))
    out = tmp_path / "bad.ics"
    r = runner.invoke(app, ["export", str(bad), "--out", str(out)])
    assert r.exit_code == 6 and "--unverified" in r.output
    assert not out.exists()
    r = runner.invoke(app, ["export", str(bad), "--out", str(out), "--unverified"])
    assert r.exit_code == 0, r.output
    assert "NOT VERIFIED" in out.read_text()


def test_a_bench_line_is_verified_against_its_query(saved, tmp_path):
    data = json.loads(saved.read_text())
    spec = json.loads(Path(SPEC).read_text())
    queries = tmp_path / "queries.jsonl"
    queries.write_text(json.dumps({**spec, "idx": 7}) + "\n")
    plans = tmp_path / "plans.jsonl"
    plans.write_text(json.dumps({"idx": 7, "plan": data["plan"]}) + "\n")
    out = tmp_path / "line.ics"
    r = runner.invoke(app, ["export", str(plans), "--idx", "7", "--queries", str(queries), "--out", str(out)])
    assert r.exit_code == 0, r.output
    text = out.read_text()
    assert text.count("CATEGORIES:flight") == 2 and "VERIFIED" in text
    desc = calendar_description(read_ics(text))
    assert f"Total: {money_words(data['verification']['total_cost'])}" in desc
    r = runner.invoke(app, ["export", str(plans), "--idx", "8", "--queries", str(queries), "--out", str(out), "--force"])
    assert r.exit_code == 2 and "idx 8" in r.output
    r = runner.invoke(app, ["export", str(plans), "--out", str(tmp_path / "x.ics")])
    assert r.exit_code == 2


def test_a_result_without_a_plan_is_refused(tmp_path):
    f = tmp_path / "unsat.json"
    f.write_text(json.dumps({"status": "unsat", "plan": None}))
    r = runner.invoke(app, ["export", str(f), "--to", "ics"])
    assert r.exit_code == 2 and "no plan" in r.output


def test_a_damaged_saved_plan_is_one_clear_error(saved, tmp_path):
    data = json.loads(saved.read_text())
    data["timeline"]["days"][0]["legs"][0]["depart"] = "25:00"
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(data))
    r = runner.invoke(app, ["export", str(bad), "--to", "ics"])
    assert r.exit_code == 2 and "depart is '25:00', not a time HH:MM" in r.output
    data["timeline"]["days"][0]["date"] = "2022-02-30"
    bad.write_text(json.dumps(data))
    r = runner.invoke(app, ["export", str(bad), "--to", "md"])
    assert r.exit_code == 2 and "not a date" in r.output
    data = json.loads(saved.read_text())
    data["verification"]["total_cost"] = 10**400  # JSON holds integers no float can
    bad.write_text(json.dumps(data))
    r = runner.invoke(app, ["export", str(bad), "--to", "md"])
    assert r.exit_code == 2 and "total_cost" in r.output, r.output


REQUEST = "3 days from Chicago to Denver, March 16 to 18 2022, 2 people, budget $2,200"


def test_plan_exports_its_plan(tmp_path):
    out, ics = tmp_path / "outcome.json", tmp_path / "trip.ics"
    r = runner.invoke(app, ["plan", REQUEST, "--yes", "--backend", "none", "--out", str(out), "--export", str(ics)])
    assert r.exit_code == 0, r.output
    data = json.loads(out.read_text())
    check_ics(ics.read_text(), data)
    r = runner.invoke(app, ["export", str(out), "--to", "md"])
    assert r.exit_code == 0, r.output
    check_markdown(r.stdout, data)
    assert "2 travellers" in r.stdout  # plan --json carries the spec
    r = runner.invoke(app, ["plan", REQUEST, "--yes", "--backend", "none", "--out", str(out), "--export", str(out)])
    assert r.exit_code == 2 and "both name" in r.output


def test_no_plan_exports_nothing_and_keeps_the_exit_code(tmp_path):
    out = tmp_path / "none.ics"
    r = runner.invoke(app, ["solve", str(ROOT / "examples" / "demo_trip_tight.json"), "--export", str(out)])
    assert r.exit_code == 1, r.output  # no plan exists
    assert "nothing was exported" in r.output and not out.exists()

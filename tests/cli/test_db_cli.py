"""``tripsmt db import|import-unsatchristmas|info|search`` through typer's CliRunner."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from tripsmt.cli.app import app
from tests.db.test_travelplanner_import import write_tp_folder
from tests.db.test_unsatchristmas_import import write_uc_folder

runner = CliRunner()


def run(*args: str):
    return runner.invoke(app, [str(a) for a in args])


def test_info_json_shape(tiny_db):
    res = run("db", "info", "--db", tiny_db, "--json")
    assert res.exit_code == 0, res.output
    data = json.loads(res.stdout)
    assert set(data) == {"tables", "meta"}
    for table in ("cities", "states", "flights", "driving", "restaurants", "attractions", "accommodations"):
        assert set(data["tables"][table]) == {"rows", "rejected", "records", "flagged"}
    assert data["tables"]["cities"]["rows"] == 4
    assert data["meta"]["kind"] == "fixture"


def test_info_table(tiny_db):
    res = run("db", "info", "--db", tiny_db)
    assert res.exit_code == 0, res.output
    assert "accommodations" in res.stdout and "kind" in res.stdout and "fixture" in res.stdout


def test_info_default_db_from_env(tiny_db, monkeypatch):
    monkeypatch.setenv("TRIPSMT_DB", str(tiny_db))
    res = run("db", "info", "--json")
    assert res.exit_code == 0 and json.loads(res.stdout)["meta"]["kind"] == "fixture"


@pytest.mark.parametrize("content", [None, b"not a database at all", b"SQLite format 3\x00" + b"\x00" * 100])
def test_info_bad_db_is_a_message(tmp_path, content):
    path = tmp_path / "bad.sqlite"
    if content is not None:
        path.write_bytes(content)
    res = run("db", "info", "--db", path)
    assert res.exit_code == 3
    assert "error:" in res.stderr and "Traceback" not in res.output


def test_search_json_and_table(tiny_db):
    res = run("db", "search", "cities", "--db", tiny_db, "--state", "Eastland", "--json")
    assert res.exit_code == 0, res.output
    assert [c["name"] for c in json.loads(res.stdout)] == ["Beta", "Delta", "Gamma"]
    res = run("db", "search", "flights", "--db", tiny_db, "--from", "Alpha", "--to", "Beta", "--date", "2022-03-01")
    assert res.exit_code == 0 and "F001" in res.stdout and "F002" in res.stdout
    res = run("db", "search", "accommodations", "--db", tiny_db, "--city", "Beta", "--allows", "pets", "--json")
    assert [a["name"] for a in json.loads(res.stdout)] == ["Beta Bunk", "Beta Loft"]
    res = run("db", "search", "restaurants", "--db", tiny_db, "--city", "Beta", "--limit", "2")
    assert res.exit_code == 0 and "2 of 6" in res.stdout
    res = run("db", "search", "driving", "--db", tiny_db, "--from", "Beta", "--to", "Gamma", "--json")
    assert json.loads(res.stdout)[0]["taxi_cost"] == 100
    res = run("db", "search", "attractions", "--db", tiny_db, "--city", "Alpha", "--json", "-n", "0")
    assert len(json.loads(res.stdout)) == 4
    res = run("db", "search", "rejects", "--db", tiny_db)
    assert res.exit_code == 0 and "no rejects" in res.stdout


def test_search_unknown_city(tiny_db):
    res = run("db", "search", "restaurants", "--db", tiny_db, "--city", "Gamma City")
    assert res.exit_code == 2
    assert "unknown city" in res.stderr and "Gamma" in res.stderr and "Traceback" not in res.output


def test_import_and_search(tmp_path):
    folder = write_tp_folder(tmp_path / "database")
    out = tmp_path / "tp.sqlite"
    res = run("db", "import", folder, "--out", out)
    assert res.exit_code == 0, res.output
    assert "partial-flights" in res.stdout and "Zeta" in res.stdout
    data = json.loads(run("db", "info", "--db", out, "--json").stdout)
    assert data["tables"]["accommodations"] == {"rows": 5, "rejected": 4, "records": 9, "flagged": 2}
    assert data["meta"]["kind"] == "travelplanner" and data["meta"]["partial_flights"] == "1"
    res = run("db", "search", "rejects", "--db", out, "--table", "accommodations", "--json")
    assert len(json.loads(res.stdout)) == 4


def test_import_unsatchristmas(tmp_path):
    folder = write_uc_folder(tmp_path / "database")
    out = tmp_path / "uc.sqlite"
    res = run("db", "import-unsatchristmas", folder, "--out", out)
    assert res.exit_code == 0, res.output
    data = json.loads(run("db", "info", "--db", out, "--json").stdout)
    assert data["tables"]["flights"]["records"] == 21 and data["meta"]["meal_price_per_person"] == "30"
    res = run("db", "search", "flights", "--db", out, "--from", "Paris", "--to", "London", "--date", "2023-12-25", "--json")
    assert [(f["flight_number"], f["price"]) for f in json.loads(res.stdout)] == [("UC0010", 100)]


def test_import_errors_are_messages(tmp_path):
    res = run("db", "import", tmp_path / "nope", "--out", tmp_path / "x.sqlite")
    assert res.exit_code == 3 and "does not exist" in res.stderr and "Traceback" not in res.output
    folder = write_tp_folder(tmp_path / "database")
    (folder / "background" / "citySet_with_states.txt").unlink()
    res = run("db", "import", folder, "--out", tmp_path / "x.sqlite")
    assert res.exit_code == 3 and "citySet_with_states.txt" in res.stderr and "hint:" in res.stderr
    res = run("db", "import-unsatchristmas", tmp_path / "database", "--out", tmp_path / "x.sqlite")
    assert res.exit_code == 3 and "flights/flights.csv" in res.stderr
    assert not (tmp_path / "x.sqlite").exists()


def test_shared_import_via_cli(shared, tmp_path):
    out = tmp_path / "tp.sqlite"
    res = run("db", "import", shared / "travelplanner" / "database", "--out", out)
    assert res.exit_code == 0, res.output
    tables = json.loads(run("db", "info", "--db", out, "--json").stdout)["tables"]
    assert tables["accommodations"]["records"] == 5047 and tables["flights"]["rows"] == 1516
    assert tables["cities"]["rows"] == 312 and tables["states"]["rows"] == 65
    assert tables["driving"]["records"] == 17602

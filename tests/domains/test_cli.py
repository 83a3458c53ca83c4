"""``tripsmt domain list|solve`` and ``tripsmt bench domains`` through CliRunner (real sandbox)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from tripsmt.cli.app import app
from typer.testing import CliRunner

runner = CliRunner()
TSP = [[2, 0], [0, 0], [4, 0], [1, 0], [3, 0]]
WAREHOUSE = {"task_id": [1, 7], "coordinates": [[0, 0], [1, 0]], "station_task": [[], [1]]}


def run(*args):
    return runner.invoke(app, [str(a) for a in args])


def flat(text: str) -> str:
    """Output with rich's line wrapping undone."""
    return " ".join(text.split())


def write(tmp_path: Path, name: str, obj) -> Path:
    path = tmp_path / name
    path.write_text(json.dumps(obj))
    return path


def test_domain_list_json():
    res = run("domain", "list", "--json")
    assert res.exit_code == 0, res.output
    names = [d["name"] for d in json.loads(res.stdout)["domains"]]
    assert names == ["block", "task_allocation", "tsp", "warehouse"]


def test_domain_list_table():
    res = run("domain", "list")
    assert res.exit_code == 0 and "StationSearch" in res.stdout


def test_solve_a_scenario_object_with_its_domain_key(tmp_path):
    path = write(tmp_path, "tsp.json", {"domain": "tsp", "scenario": TSP})
    res = run("domain", "solve", "tsp", path, "--json")
    assert res.exit_code == 0, res.output
    out = json.loads(res.stdout)
    assert out["verified"] is True and out["status"] == "optimal" and abs(out["objective"] - 4) < 1e-9
    assert out["input"] == "reference" and out["reference_sections"] == 3


def test_solve_infeasible_warehouse_exits_1_with_the_reason(tmp_path):
    path = write(tmp_path, "w.json", WAREHOUSE)
    res = run("domain", "solve", "warehouse", path)
    assert res.exit_code == 1
    assert "proven infeasible" in flat(res.stdout) and "no station offers task 7" in flat(res.stdout)


def test_solve_by_index_into_a_file_of_several(tmp_path):
    path = write(tmp_path, "all.json", {"tsp": [TSP, TSP[:3]], "warehouse": [WAREHOUSE]})
    res = run("domain", "solve", "tsp", path, "--index", 1, "--json")
    assert res.exit_code == 0, res.output
    assert json.loads(res.stdout)["answer"]["solution"]["order"] in ([1, 0, 2], [2, 0, 1])
    res = run("domain", "solve", "tsp", path)
    assert res.exit_code == 2 and "holds several scenarios" in flat(res.output)
    res = run("domain", "solve", "tsp", path, "--index", 5)
    assert res.exit_code == 2 and "out of range" in flat(res.output)


@pytest.mark.parametrize(("args", "message"), [
    (["chess"], "unknown domain 'chess'"),
    (["tsp", "--index", "0"], "no 'tsp' scenarios"),
    (["warehouse"], "no 'task_id'"),
])
def test_solve_bad_input_is_one_line(tmp_path, args, message):
    path = write(tmp_path, "bad.json", {"block": []})
    res = run("domain", "solve", args[0], path, *args[1:])
    assert res.exit_code == 2 and message in flat(res.output) and "Traceback" not in res.output


def test_solve_file_that_is_not_json(tmp_path):
    path = tmp_path / "x.json"
    path.write_text("{nope")
    res = run("domain", "solve", "tsp", path)
    assert res.exit_code == 2 and "not valid JSON" in flat(res.output)


@pytest.mark.parametrize("number", ["1" + "0" * 400, "-" + "9" * 320, "1e400", "NaN", "Infinity"])
def test_a_number_too_big_for_a_float_is_bad_input_not_a_crash(tmp_path, number):
    path = tmp_path / "s.json"
    path.write_text('{"domain": "warehouse", "task_id": [' + number + '], "coordinates": [[0, 0]], "station_task": [[]]}')
    res = run("domain", "solve", "warehouse", path)
    assert res.exit_code == 2 and "outside -10,000 to 10,000" in flat(res.output), res.output


def test_bench_domains_json_fields(tmp_path):
    path = write(tmp_path, "s.json", {"tsp": [TSP, TSP[:4]], "warehouse": [WAREHOUSE]})
    res = run("bench", "domains", "--scenarios", path, "--json")
    assert res.exit_code == 0, res.output
    out = json.loads(res.stdout)
    assert out["input"] == "reference"
    tsp, wh = out["domains"]["tsp"], out["domains"]["warehouse"]
    for row in (tsp, wh):
        for key in ("n", "feasible", "delivered", "optimal", "infeasible_proven", "seconds_per_scenario",
                    "model_sections", "reference_sections", "input"):
            assert key in row
    assert (tsp["n"], tsp["feasible"], tsp["delivered"], tsp["optimal"]) == (2, 2, 2, 2)
    assert tsp["model_sections"] == 0 and tsp["reference_sections"] == 6
    assert (wh["feasible"], wh["optimal"], wh["infeasible_proven"]) == (0, 1, 1)
    assert tsp["paper"]["optimal_rate"] == 1.0


def test_bench_domains_table_and_limit(tmp_path):
    path = write(tmp_path, "s.json", {"tsp": [TSP, TSP, TSP]})
    res = run("bench", "domains", "--scenarios", path, "--limit", 1)
    assert res.exit_code == 0, res.output
    assert "Table 3" in res.stdout and "1 scenarios" in res.stdout


@pytest.mark.parametrize(("args", "message"), [
    (["--input", "nl"], "--input 'nl' is not one of reference, llm"),
    (["--input", "llm"], "--input llm needs --backend"),
    (["--backend", "stub"], "--backend is for --input llm"),
    (["--domain", "chess"], "has no 'chess' scenarios"),
])
def test_bench_domains_bad_options(tmp_path, args, message):
    path = write(tmp_path, "s.json", {"tsp": [TSP]})
    res = run("bench", "domains", "--scenarios", path, *args)
    assert res.exit_code == 2 and message in flat(res.output)

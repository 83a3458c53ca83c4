"""``tripsmt solve`` and ``tripsmt bench travelplanner`` through typer's CliRunner."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from tripsmt.cli.app import app

from tests import conftest

runner = CliRunner()
EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def run(*args):
    return runner.invoke(app, [str(a) for a in args])


def tiny_spec(**over) -> dict:
    """tests/conftest.py's tiny trip as a spec file's JSON (with no idx unless one is given)."""
    spec = conftest.tiny_spec(**over).to_dict()
    return spec if "idx" in over else {k: v for k, v in spec.items() if k != "idx"}


def write(tmp_path: Path, name: str, obj) -> Path:
    path = tmp_path / name
    path.write_text(json.dumps(obj))
    return path


def test_solve_demo_example_is_verified():
    res = run("solve", EXAMPLES / "demo_trip.json", "--json")
    assert res.exit_code == 0, res.output
    out = json.loads(res.stdout)
    assert out["status"] == "sat" and out["verified"] is True
    assert out["verification"]["passed"] is True
    assert len(out["plan"]) == 3 and out["cost"] <= 2200


def test_solve_rich_output_says_verified():
    res = run("solve", EXAMPLES / "demo_trip.json")
    assert res.exit_code == 0, res.output
    lines = res.stdout.splitlines()
    assert "VERIFIED: every commonsense and hard check passes" in lines and "Denver" in res.stdout
    assert "NOT VERIFIED" not in res.stdout and "FAIL" not in res.stdout


def _terminal(*args) -> subprocess.CompletedProcess:
    """``tripsmt`` in a real process whose terminal is 100 columns by 40 lines."""
    env = {**os.environ, "COLUMNS": "100", "LINES": "40"}
    return subprocess.run([sys.executable, "-m", "tripsmt.cli.app", *map(str, args)], capture_output=True,
                          text=True, env=env, timeout=120)


def test_five_day_plan_fits_a_40_line_terminal():
    res = _terminal("solve", EXAMPLES / "demo_trip_multi.json")
    assert res.returncode == 0, res.stderr
    lines = res.stdout.splitlines()
    assert len(lines) <= 40 and max(len(line) for line in lines) <= 100, res.stdout
    for day in range(1, 6):
        assert any(line.lstrip().startswith(f"{day} ") for line in lines), res.stdout
    assert "VERIFIED: every commonsense and hard check passes" in lines
    # every meal, sight and stay of a day in the city is there (names without the city)
    # (a fresh process: Z3's model, so the plan, may differ in a process that solved other things)
    plan = json.loads(_terminal("solve", EXAMPLES / "demo_trip_multi.json", "--json").stdout)["plan"]
    flat = " ".join(res.stdout.split())
    for key in ("breakfast", "lunch", "dinner", "attraction", "accommodation"):
        name = plan[2][key].rstrip(";").rsplit(", ", 1)[0]
        assert " ".join(name.split()) in flat, (key, name)
    full = _terminal("solve", EXAMPLES / "demo_trip_multi.json", "--full")
    assert full.returncode == 0 and len(full.stdout.splitlines()) > 40
    for item in ("accommodation", "Within Sandbox (is_valid_information_in_sandbox)"):
        assert item in full.stdout and item not in res.stdout
    # each meal says which meal it is (not "-, -, Moksha")
    meals = [f"{key} {plan[2][key].rsplit(', ', 1)[0]}" for key in ("breakfast", "lunch", "dinner")]
    assert all(" ".join(m.split()) in flat for m in meals), meals


def test_undecided_exits_4(tmp_path, monkeypatch):
    import tripsmt.planner.solve as solve_mod

    def gives_up(spec, db_path, **kwargs):
        return solve_mod.SolveResult(status="unknown", spec=spec, reason_unknown="timeout", seconds=0.5)

    monkeypatch.setattr(solve_mod, "solve_and_verify", gives_up)
    res = run("solve", EXAMPLES / "demo_trip.json")
    assert res.exit_code == 4, res.output
    assert "undecided" in res.stdout and "neither a plan nor a proof" in " ".join(res.stdout.split())
    res = run("solve", EXAMPLES / "demo_trip.json", "--json")
    assert res.exit_code == 4 and json.loads(res.stdout)["status"] == "unknown"


@pytest.mark.parametrize("status, reason", [
    ("unknown", "interrupted from keyboard"),  # Ctrl-C reached the first check
    ("sat", "canceled"),  # Ctrl-C reached the search for a better plan, long before the time limit
])
def test_ctrl_c_during_the_check_exits_130(monkeypatch, status, reason):
    import tripsmt.planner.solve as solve_mod

    def cancelled(spec, db_path, **kwargs):  # what Z3 answers when Ctrl-C reaches its check
        return solve_mod.SolveResult(status=status, spec=spec, reason_unknown=reason, solve_seconds=0.2)

    monkeypatch.setattr(solve_mod, "solve_and_verify", cancelled)
    res = run("solve", EXAMPLES / "demo_trip.json")
    assert res.exit_code == 130 and "undecided" not in res.stdout


def test_a_plan_the_verifier_rejects_exits_6(monkeypatch):
    """A solver bug (here: the plan loses its first stay) is caught by the independent verifier."""
    import tripsmt.planner.solve as solve_mod

    real = solve_mod.extract_plan

    def broken(problem, model):
        plan = real(problem, model)
        plan[0]["accommodation"] = "-"
        return plan

    monkeypatch.setattr(solve_mod, "extract_plan", broken)
    res = run("solve", EXAMPLES / "demo_trip.json")
    assert res.exit_code == 6, res.output
    assert "plan FAILED independent verification" in res.stdout and "NOT VERIFIED" in res.stdout
    assert "FAIL" in res.stdout and "Complete Information" in res.stdout
    res = run("solve", EXAMPLES / "demo_trip.json", "--json")
    out = json.loads(res.stdout)
    assert res.exit_code == 6 and out["status"] == "sat" and out["verified"] is False


def _absurd(tmp_path: Path, name: str, **over) -> Path:
    spec = json.loads((EXAMPLES / "demo_trip.json").read_text())
    spec.update(over)
    return write(tmp_path, name, spec)


def test_bad_numbers_are_bad_input(tmp_path):
    for name, text in [("inf", "Infinity"), ("nan", "NaN"), ("neg", "-Infinity"), ("text", '"1e999"')]:
        path = tmp_path / f"{name}.json"
        spec = json.loads((EXAMPLES / "demo_trip.json").read_text())
        path.write_text(json.dumps(spec).replace('"budget": 2200', f'"budget": {text}'))
        res = run("solve", path)
        assert res.exit_code == 2, res.output
        assert "budget must be a finite number" in res.stderr and "Traceback" not in res.output


#: absurd but valid: the spec accepts them; the encoder's arithmetic must too
ABSURD = [
    pytest.param({"budget": 1e9}, id="budget-1e9"),
    pytest.param({"budget": 21_474_837}, id="budget-past-the-pseudo-boolean-limit"),
    pytest.param({"people_number": 100, "budget": 1e9}, id="100-people"),
    pytest.param({"days": 30, "budget": 1e9, "date": [f"2022-03-{d:02d}" for d in range(1, 31)]}, id="30-days"),
]


@pytest.mark.filterwarnings("ignore:days = 30")
@pytest.mark.parametrize("over", ABSURD)
def test_absurd_values_pass_the_spec(over):
    from tripsmt.planner.spec import TripSpec

    spec = TripSpec.from_dict({**json.loads((EXAMPLES / "demo_trip.json").read_text()), **over})
    spec.validate()  # no SpecError: only the solver may say no


@pytest.mark.parametrize("over, status", [pytest.param(p.values[0], s, id=p.id)
                                          for p, s in zip(ABSURD, ["sat", "sat", "sat", "unsat"])])
def test_absurd_but_valid_values_are_planned(tmp_path, over, status):
    """A huge budget or party is planned and verified; 30 days in Denver cannot be: the demo has
    too few restaurants and attractions for 30 days without repeats, and the proof says so."""
    res = run("solve", _absurd(tmp_path, "absurd.json", **over), "--json", "--timeout", "60")
    out = json.loads(res.stdout)
    assert out["status"] == status, res.output
    if status == "sat":
        assert res.exit_code == 0 and out["verified"] and len(out["plan"]) == 3
    else:
        assert res.exit_code == 1 and not out["verified"] and out["core_minimal"]
        assert {"restaurants[Denver]", "attractions[Denver]"} & set(out["core"]), out["core"]


def test_solve_unsat_shows_the_budget(tiny_db, tmp_path):
    spec = write(tmp_path, "poor.json", tiny_spec(budget=50))
    res = run("solve", spec, "--db", tiny_db, "--json")
    assert res.exit_code == 1, res.output
    out = json.loads(res.stdout)
    assert out["status"] == "unsat" and out["plan"] is None and "budget" in out["core"]
    res = run("solve", spec, "--db", tiny_db)
    assert res.exit_code == 1 and "budget" in res.stdout


def test_solve_bad_inputs_are_messages(tiny_db, tmp_path):
    bad_json = tmp_path / "broken.json"
    bad_json.write_text("{ not json")
    unknown_city = write(tmp_path, "nowhere.json", tiny_spec(dest="Atlantis"))
    for args, code, needle in [
        ((bad_json, "--db", tiny_db), 2, "broken.json"),
        ((unknown_city, "--db", tiny_db), 2, "Atlantis"),
        ((tmp_path / "missing.json", "--db", tiny_db), 2, "missing.json"),
        ((write(tmp_path, "ok.json", tiny_spec()), "--db", tmp_path / "no.sqlite"), 3, "no.sqlite"),
        ((write(tmp_path, "ok2.json", tiny_spec()), "--db", tiny_db, "--optimize", "speed"), 2, "optimize"),
    ]:
        res = run("solve", *args)
        assert res.exit_code == code, (args, res.output)
        assert needle in res.stderr and "Traceback" not in res.output


def test_solve_optimize_cost_is_no_dearer(tiny_db, tmp_path):
    spec = write(tmp_path, "trip.json", tiny_spec())
    plain = json.loads(run("solve", spec, "--db", tiny_db, "--json").stdout)
    cheap = json.loads(run("solve", spec, "--db", tiny_db, "--json", "--optimize", "cost").stdout)
    assert plain["verified"] and cheap["verified"]
    assert cheap["cost"] <= plain["cost"]


def test_bench_writes_plans_and_scores_them(tiny_db, tmp_path):
    queries = tmp_path / "q.jsonl"
    queries.write_text(
        "\n".join(json.dumps(tiny_spec(idx=i, budget=b)) for i, b in [(1, 2000), (2, 50), (3, 1500)]) + "\n"
    )
    plans = tmp_path / "plans.jsonl"
    res = run("bench", "travelplanner", "--queries", queries, "--db", tiny_db, "--out", plans, "--json")
    assert res.exit_code == 0, res.output
    out = json.loads(res.stdout)
    assert out["n"] == 3 and out["delivered"] == 2 and out["unsat"] == 1 and out["timeouts"] == 0
    assert out["final_pass_rate"] == 2 / 3
    for key in ("solve_p50_s", "solve_p95_s", "solve_max_s", "peak_rss_mb"):
        assert out[key] is not None and out[key] >= 0
    lines = [json.loads(line) for line in plans.read_text().splitlines()]
    assert [(p["idx"], p["plan"] is None) for p in lines] == [(1, False), (2, True), (3, False)]
    # the written plans score the same through tripsmt eval
    res = run("eval", "--queries", queries, "--plans", plans, "--db", tiny_db, "--json")
    assert res.exit_code == 0, res.output
    assert json.loads(res.stdout)["final_pass_rate"] == out["final_pass_rate"]


def test_build_stress(tiny_db, tmp_path):
    out = tmp_path / "x3.sqlite"
    res = run("db", "build-stress", tiny_db, "--out", out, "--factor", "3")
    assert res.exit_code == 0, res.output
    before = json.loads(run("db", "info", "--db", tiny_db, "--json").stdout)["tables"]
    after = json.loads(run("db", "info", "--db", out, "--json").stdout)
    for table in ("flights", "restaurants", "attractions", "accommodations"):
        assert after["tables"][table]["rows"] == 3 * before[table]["rows"]
    assert after["meta"]["kind"] == "stress-fixture"
    res = run("db", "build-stress", tmp_path / "absent.sqlite", "--out", tmp_path / "y.sqlite")
    assert res.exit_code == 3 and "absent.sqlite" in res.stderr


def test_four_day_trip_is_warned_and_verified(tmp_path):
    spec = json.loads((EXAMPLES / "demo_trip.json").read_text())
    spec.update(days=4, date=["2022-03-16", "2022-03-17", "2022-03-18", "2022-03-19"])
    res = run("solve", write(tmp_path, "four.json", spec), "--json")
    assert res.exit_code == 0, res.output
    assert "warning: days = 4" in res.stderr and "Traceback" not in res.stderr
    out = json.loads(res.stdout)
    assert out["verified"] and len(out["plan"]) == 4


def test_labels_and_names_with_brackets_print_literally(tiny_db, tmp_path):
    # core labels like transport[leg 0] must not be eaten as rich markup
    # Delta has no road and no flight: leg 0 cannot be done
    spec = write(tmp_path, "trip.json", tiny_spec(dest="Delta"))
    res = run("solve", spec, "--db", tiny_db)
    assert res.exit_code == 1, res.output
    assert "transport[leg 0]" in res.stdout
    res = run("solve", write(tmp_path, "odd.json", tiny_spec(dest="[bold]Nowhere")), "--db", tiny_db)
    assert res.exit_code == 2 and "'[bold]Nowhere'" in res.stderr


def test_bench_survives_a_query_that_raises(tiny_db, tmp_path, monkeypatch):
    import tripsmt.planner.solve

    real = tripsmt.planner.solve.solve

    def flaky(spec, *args, **kwargs):
        if spec.idx == 2:
            raise RuntimeError("boom")
        return real(spec, *args, **kwargs)

    monkeypatch.setattr(tripsmt.planner.solve, "solve", flaky)
    queries = tmp_path / "q.jsonl"
    queries.write_text("\n".join(json.dumps(tiny_spec(idx=i)) for i in (1, 2, 3)) + "\n")
    res = run("bench", "travelplanner", "--queries", queries, "--db", tiny_db, "--json")
    assert res.exit_code == 0, res.output
    out = json.loads(res.stdout)
    assert out["errors"] == 1 and out["error_idx"] == {"2": "RuntimeError: boom"}
    assert out["delivered"] == 2 and out["timeouts"] == 0 and out["unsat"] == 0


def test_unknown_city_on_the_default_demo_says_so(tmp_path, monkeypatch, tiny_db):
    monkeypatch.delenv("TRIPSMT_DB", raising=False)
    spec = write(tmp_path, "kona.json", dict(json.loads((EXAMPLES / "demo_trip.json").read_text()), dest="Kona"))
    res = run("solve", spec)
    assert res.exit_code == 2 and "unknown city 'Kona' (dest)" in res.stderr
    assert "bundled demo database: pass --db" in res.stderr
    res = run("solve", write(tmp_path, "nowhere.json", tiny_spec(dest="Kona")), "--db", tiny_db)
    assert res.exit_code == 2 and "bundled demo" not in res.stderr

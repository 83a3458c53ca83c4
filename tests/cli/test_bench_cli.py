"""``tripsmt bench travelplanner``: invalid specs, duplicate idx, bad lines, unsat reasons, the
database it says it uses, and an interrupt in the middle of a run (a real process and signal)."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from tripsmt.cli.app import app

from tests import conftest

runner = CliRunner()
EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def run(*args):
    return runner.invoke(app, ["bench", "travelplanner", *[str(a) for a in args]])


def tiny_spec(**over) -> dict:
    """tests/conftest.py's tiny trip as a spec file's JSON (with no idx unless one is given)."""
    spec = conftest.tiny_spec(**over).to_dict()
    return spec if "idx" in over else {k: v for k, v in spec.items() if k != "idx"}


def write_lines(path: Path, lines) -> Path:
    path.write_text("".join((x if isinstance(x, str) else json.dumps(x)) + "\n" for x in lines))
    return path


def test_invalid_specs_are_counted_not_unsat(tiny_db, tmp_path):
    queries = write_lines(tmp_path / "q.jsonl", [
        tiny_spec(idx=1), tiny_spec(idx=2, dest="Atlantis"), tiny_spec(idx=3, budget=50),
        tiny_spec(idx=4, date=["2022-03-01", "2022-03-05", "2022-03-06"]),
    ])
    out = tmp_path / "plans.jsonl"
    res = run("--queries", queries, "--db", tiny_db, "--out", out, "--json")
    assert res.exit_code == 0, res.output
    data = json.loads(res.stdout)
    assert data["invalid"] == 2 and data["unsat"] == 1 and data["sat"] == 1 and data["n"] == 4
    assert set(data["invalid_idx"]) == {"2", "4"}
    assert "unknown city 'Atlantis' (dest)" in data["invalid_idx"]["2"]
    assert "not consecutive" in data["invalid_idx"]["4"]
    assert data["unsat_idx"] == [3]
    assert "budget" in [r["label"] for r in data["unsat_reasons"]["3"]]
    assert data["unsat_reasons"]["3"][0]["reason"]  # the sentence, not just the label
    assert data["delivered"] == 1 and data["input"] == "spec" and data["partial"] is False
    lines = [json.loads(line) for line in out.read_text().splitlines()]
    assert [(p["idx"], p["plan"] is None) for p in lines] == [(1, False), (2, True), (3, True), (4, True)]
    table = run("--queries", queries, "--db", tiny_db)
    assert table.exit_code == 0 and "invalid specs" in table.stdout and "Atlantis" in table.stdout
    assert "input: oracle spec" in table.stdout


def test_duplicate_idx_is_refused_like_eval(tiny_db, tmp_path):
    queries = write_lines(tmp_path / "q.jsonl", [tiny_spec(idx=1), tiny_spec(idx=2), tiny_spec(idx=1)])
    res = run("--queries", queries, "--db", tiny_db)
    assert res.exit_code == 2 and "queries 1 and 3 both have idx 1" in res.stderr
    plans = write_lines(tmp_path / "p.jsonl", ['{"idx": 1, "plan": null}'])
    res = runner.invoke(app, ["eval", "-q", str(queries), "-p", str(plans), "--db", str(tiny_db)])
    assert res.exit_code == 2 and "queries 1 and 3 both have idx 1" in res.stderr


def test_positions_stand_in_for_missing_idx(tiny_db, tmp_path):
    queries = write_lines(tmp_path / "q.jsonl", [tiny_spec(), tiny_spec(budget=50)])
    out = tmp_path / "plans.jsonl"
    data = json.loads(run("--queries", queries, "--db", tiny_db, "--out", out, "--json").stdout)
    assert data["unsat_idx"] == [2] and data["delivered"] == 1
    assert [json.loads(line)["idx"] for line in out.read_text().splitlines()] == [1, 2]


def test_skip_bad_lines(tiny_db, tmp_path):
    queries = write_lines(tmp_path / "q.jsonl", [tiny_spec(idx=1), "{not json", '{"org": "Alpha"}', tiny_spec(idx=4)])
    res = run("--queries", queries, "--db", tiny_db)
    assert res.exit_code == 2 and "q.jsonl:2" in res.stderr and "--skip-bad-lines" not in res.stdout
    res = run("--queries", queries, "--db", tiny_db, "--skip-bad-lines", "--json")
    assert res.exit_code == 0, res.output
    data = json.loads(res.stdout)
    assert data["n"] == 2 and [s["where"].rsplit(":", 1)[1] for s in data["skipped_lines"]] == ["2", "3"]
    assert "skipped" in res.stderr and "lacks the fields" in res.stderr


def test_empty_query_file_is_refused(tiny_db, tmp_path):
    res = run("--queries", write_lines(tmp_path / "q.jsonl", []), "--db", tiny_db)
    assert res.exit_code == 2 and "holds no query" in res.stderr


def test_unknown_choices_are_refused_as_by_solve(tiny_db, tmp_path):
    queries = write_lines(tmp_path / "q.jsonl", [tiny_spec(idx=1)])
    bench = run("--queries", queries, "--db", tiny_db, "--optimize", "speed")
    solve = runner.invoke(app, ["solve", str(EXAMPLES / "demo_trip.json"), "--optimize", "speed"])
    assert bench.exit_code == solve.exit_code == 2
    assert "'speed' is not one of 'cost'" in bench.output and "'speed' is not one of 'cost'" in solve.output
    res = run("--queries", queries, "--db", tiny_db, "--input", "words")
    assert res.exit_code == 2 and "--input" in res.output
    res = run("--queries", queries, "--db", tiny_db, "--input", "nl", "--parse", "magic", "--backend", "none")
    assert res.exit_code == 2 and "'magic' is not one of 'fused', 'extractor', 'llm'" in res.output  # as plan and parse


def test_default_database_is_announced_and_foreign_queries_refused(tmp_path, monkeypatch):
    monkeypatch.delenv("TRIPSMT_DB", raising=False)
    demo = json.loads((EXAMPLES / "demo_trip.json").read_text())
    ok = write_lines(tmp_path / "demo.jsonl", [dict(demo, idx=1)])
    res = run("--queries", ok, "--json")
    assert res.exit_code == 0, res.output
    assert "bundled DEMO database" in res.stderr
    foreign = write_lines(tmp_path / "tp.jsonl", [dict(demo, idx=1), dict(demo, idx=2, org="Kona")])
    for res in (run("--queries", foreign),
                runner.invoke(app, ["eval", "-q", str(foreign), "-p", str(write_lines(tmp_path / "p.jsonl", []))])):
        assert res.exit_code == 2, res.output
        assert "Kona" in res.stderr and "bundled demo database does not have" in res.stderr
        assert "tripsmt db import" in res.stderr  # the hint
    # with --db (or $TRIPSMT_DB) the same file is planned, Kona counted as invalid
    res = run("--queries", foreign, "--db", ROOT_DEMO(), "--json")
    assert res.exit_code == 0 and json.loads(res.stdout)["invalid"] == 1
    assert "bundled DEMO" not in res.stderr and "database (--db)" in res.stderr


def ROOT_DEMO() -> Path:
    from tripsmt.planner.paths import demo_db

    return demo_db()


# ------------------------------------------------------------------ interrupts
def _children(pid: int) -> list[int]:
    kids = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid:
            kids.append(int(stat.parent.name))
    return kids


def _group_alive(pgid: int) -> bool:
    try:
        os.killpg(pgid, 0)
    except ProcessLookupError:
        return False
    return True


def _interrupted_bench(tmp_path: Path, sig: int, to_group: bool, jobs: int):
    """Start a bench of 300 demo queries in its own session, send ``sig`` once its workers run
    and some queries are done, and return (process, stdout, stderr, out file)."""
    demo = json.loads((EXAMPLES / "demo_trip_multi.json").read_text())
    queries = write_lines(tmp_path / "many.jsonl", [dict(demo, idx=i) for i in range(1, 301)])
    out = tmp_path / "out" / "plans.jsonl"
    proc = subprocess.Popen(
        [sys.executable, "-m", "tripsmt.cli.app", "bench", "travelplanner", "--queries", str(queries),
         "--out", str(out), "--jobs", str(jobs), "--timeout", "30"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True,
    )
    try:
        deadline = time.monotonic() + 60
        while not _children(proc.pid) and time.monotonic() < deadline and proc.poll() is None:
            time.sleep(0.05)
        assert _children(proc.pid), "the bench started no worker"
        time.sleep(2.0)  # some queries get solved
        (os.killpg if to_group else os.kill)(proc.pid, sig)
        stdout, stderr = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    return proc, stdout, stderr, out


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
@pytest.mark.parametrize("sig, to_group, jobs", [
    pytest.param(signal.SIGINT, True, 2, id="ctrl-c-to-the-process-group"),
    pytest.param(signal.SIGTERM, False, 1, id="sigterm-to-the-bench", marks=pytest.mark.slow),
])
def test_interrupt_writes_what_was_solved(tmp_path, sig, to_group, jobs):
    proc, stdout, stderr, out = _interrupted_bench(tmp_path, sig, to_group, jobs)
    assert proc.returncode == 130, (stdout, stderr)
    assert "Traceback" not in stderr
    name = signal.Signals(sig).name
    assert f"PARTIAL: interrupted by {name}" in " ".join(stdout.split()) and "Final pass rate" in stdout
    assert not _group_alive(proc.pid), "a worker outlived the bench"
    lines = [json.loads(line) for line in out.read_text().splitlines()]
    done = [p for p in lines if "not_run" not in p]
    left = [p for p in lines if "not_run" in p]
    assert len(lines) == 300 and sorted(p["idx"] for p in lines) == list(range(1, 301))
    assert 0 < len(done) < 300 and all(p["plan"] for p in done), "solved plans are kept"
    assert all(p["plan"] is None and p["not_run"] == f"interrupted by {name}" for p in left)
    assert not [p for p in out.parent.iterdir() if p.name.endswith(".tmp")]
    # the metrics printed cover exactly the queries solved before the interrupt
    assert f"{len(done)}/{len(done)}" in stdout  # delivery: every one solved was delivered


def test_natural_language_input_reads_each_query_and_scores_against_its_fields(tmp_path):
    demo = json.loads((EXAMPLES / "demo_trip.json").read_text())
    worded = dict(demo, idx=1, query=f"Plan a 3-day trip from {demo['org']} to {demo['dest']} starting {demo['date'][0]} "
                                     f"for {demo['people_number']} people with a budget of ${demo['budget']}")
    silent = {k: v for k, v in demo.items() if k != "query"} | {"idx": 2}  # no text to read
    queries = write_lines(tmp_path / "nl.jsonl", [worded, silent])
    res = run("--queries", queries, "--input", "nl", "--backend", "none", "--json")
    assert res.exit_code == 0, res.output
    out = json.loads(res.stdout)
    assert out["input"] == "nl" and out["backend"] == "none"
    assert out["sat"] == 1 and out["invalid"] == 1 and "no 'query' text" in out["invalid_idx"]["2"]
    assert out["parse_field_accuracy"]["org"] == 0.5 and out["parse_all_fields_right"] == 0.5
    assert out["final_pass_rate"] == 0.5 and out["chosen"] == 0 and out["forced"] == 0 and out["chance"] is None


def test_the_objective_and_rules_are_named_and_the_timeline_reported_beside(tiny_db, tmp_path):
    queries = write_lines(tmp_path / "q.jsonl", [tiny_spec(idx=1, budget=5000), tiny_spec(idx=2, budget=5000)])
    default = json.loads(run("--queries", queries, "--db", tiny_db, "--json").stdout)
    assert default["rules"] == "travelplanner" and default["objective"].startswith("default")
    assert default["proven_optimal"] == 2 and default["final_pass_rate"] == 1.0
    assert default["timeline_counts"]["timeline_pass"]["total"] == 2
    timeline = json.loads(run("--queries", queries, "--db", tiny_db, "--json", "--rules", "timeline",
                              "--prefer", "cheapest").stdout)
    assert timeline["rules"] == "timeline" and timeline["objective"] == "cheapest"
    assert timeline["timeline_pass_rate"] == 1.0  # every plan keeps the rules it was planned under
    first = json.loads(run("--queries", queries, "--db", tiny_db, "--json", "--any").stdout)
    assert first["objective"] == "any" and first["proven_optimal"] == 0
    assert run("--queries", queries, "--db", tiny_db, "--any", "--prefer", "fastest").exit_code == 2

"""``tripsmt repair`` and ``tripsmt bench repair`` through CliRunner, a pseudo-terminal and a real
subprocess interrupted with SIGINT."""

from __future__ import annotations

import json
import os
import select
import signal
import subprocess
import sys
import time

import pytest
from tripsmt.cli.app import app
from typer.testing import CliRunner

from tests.repair.conftest import _spec, xmas_spec

runner = CliRunner()


def flat(res) -> str:
    """The output with line wrapping undone."""
    return " ".join(res.output.split())


@pytest.fixture
def spec_file(tmp_path):
    path = tmp_path / "trip.json"
    path.write_text(json.dumps(_spec(dest="Beta", room_type="entire room", house_rule="pets")))
    return path


def test_repair_through_cli_runner_input(repair_db, spec_file):
    res = runner.invoke(app, ["repair", str(spec_file), "--db", str(repair_db)], input="1\n")
    assert res.exit_code == 0, res.output
    assert "no plan exists" in flat(res) and "no entire room that allows pets" in flat(res)
    assert "Changes that give a verified plan" in flat(res)
    assert "VERIFIED" in flat(res) and "done: a verified plan after 1 round" in flat(res)
    assert "no model: suggestions and replies by rules + solver" in flat(res)


def test_repair_refuse_then_accept(repair_db, spec_file):
    res = runner.invoke(app, ["repair", str(spec_file), "--db", str(repair_db)],
                        input="no, keep the house rule\nyes\n")
    assert res.exit_code == 0, res.output
    assert "read as: none of these; keep the house rule" in flat(res)
    assert "Round 2" in flat(res)


@pytest.mark.parametrize("text, ending", [("q\n", "your answer> stopped after 1 round without a plan"),
                                          ("", "your answer> input ended after 0 rounds; no plan")])
def test_repair_quit_and_eof_exit_1_without_traceback(repair_db, spec_file, text, ending):
    res = runner.invoke(app, ["repair", str(spec_file), "--db", str(repair_db)], input=text)
    assert res.exit_code == 1, res.output
    assert isinstance(res.exception, SystemExit) and "Traceback" not in res.output  # a clean ending
    assert flat(res).endswith(ending), res.output[-300:]


def test_an_endless_line_on_stdin_ends_the_dialogue_like_the_end_of_input(repair_db, spec_file, endless_stdin):
    res = runner.invoke(app, ["repair", str(spec_file), "--db", str(repair_db)], input=endless_stdin)
    assert res.exit_code == 1, res.output
    assert flat(res).endswith("your answer> input ended after 0 rounds; no plan"), res.output[-300:]


def test_repair_json(repair_db, spec_file):
    res = runner.invoke(app, ["repair", str(spec_file), "--db", str(repair_db), "--json"], input="yes\n")
    assert res.exit_code == 0
    out = json.loads(res.stdout)
    assert out["solved"] is True and out["verified"] is True and out["rounds"] == 1 and out["plan"]
    assert out["history"][0]["reasons"][0]["topic"] == "accommodation"


def test_repair_save_then_resume(repair_db, spec_file, tmp_path):
    session = tmp_path / "session.json"
    res = runner.invoke(app, ["repair", str(spec_file), "--db", str(repair_db), "--save", str(session)],
                        input="I won't change the room type\n")
    assert res.exit_code == 1 and session.is_file()
    first = session.read_bytes()
    res = runner.invoke(app, ["repair", "--resume", str(session)], input="yes\n")
    assert res.exit_code == 0, res.output
    assert session.read_bytes() == first  # resumed without --save: the file is read, never rewritten
    later = tmp_path / "later.json"
    res = runner.invoke(app, ["repair", "--resume", str(session), "--save", str(later)], input="yes\n")
    assert res.exit_code == 0, res.output
    saved = json.loads(later.read_text())
    assert saved["status"] == "solved" and len(saved["rounds"]) == 2 and saved["locks"] == ["room_type"]
    res = runner.invoke(app, ["repair", "--resume", str(session), "--save", str(session)], input="yes\n")
    assert res.exit_code == 2 and "also an input" in flat(res) and session.read_bytes() == first


@pytest.mark.parametrize("change, needle", [
    (lambda d: d.update(rounds="oops"), "'rounds' must be a list"),
    (lambda d: d["spec"].update(date=None), "date must be a list"),
    (lambda d: d["spec"].update(date=["March 1"] * 3), "not a valid ISO date"),
    (lambda d: d.update(locks=[42]), "'locks' must be a list of texts"),
    (lambda d: d.pop("db"), "lacks 'db'"),
    (lambda d: d.update(penalties={"budget": "x"}), "'penalties'"),
    (lambda d: d["rounds"].append({"number": "one", "spec": {}, "status": "unsat"}), "round 2's 'number'"),
    (lambda d: d.update(tripsmt_repair_session=2), "a repair session of version 2; this tripsmt reads version 1"),
])
def test_resume_refuses_a_damaged_session_and_changes_nothing(repair_db, spec_file, tmp_path, change, needle):
    session = tmp_path / "session.json"
    runner.invoke(app, ["repair", str(spec_file), "--db", str(repair_db), "--save", str(session)],
                  input="I won't change the room type\n")
    data = json.loads(session.read_text())
    change(data)
    session.write_text(json.dumps(data))
    before = session.read_bytes()
    res = runner.invoke(app, ["repair", "--resume", str(session)], input="yes\n")
    assert res.exit_code == 2, res.output
    assert needle in flat(res) and "Traceback" not in flat(res)
    assert session.read_bytes() == before


def test_repair_bad_input(repair_db, spec_file, tmp_path):
    res = runner.invoke(app, ["repair", "--db", str(repair_db)])
    assert res.exit_code == 2 and "give either a spec file or --resume" in flat(res)
    res = runner.invoke(app, ["repair", str(spec_file), "--resume", str(spec_file)])
    assert res.exit_code == 2
    res = runner.invoke(app, ["repair", "-", "--db", str(repair_db)], input="{}")
    assert res.exit_code == 2 and "reads your answers from stdin" in flat(res)
    res = runner.invoke(app, ["repair", "--resume", str(spec_file)])
    assert res.exit_code == 2 and "not a saved repair session" in flat(res)
    res = runner.invoke(app, ["repair", str(spec_file), "--db", str(repair_db), "--backend", "gpt-17"])
    assert res.exit_code == 2 and "Traceback" not in flat(res)


def test_bench_repair_json(repair_db, tmp_path):
    queries = tmp_path / "q.jsonl"
    rows = [dict(_spec(dest="Beta", room_type="entire room", house_rule="pets"), idx=1),
            dict(_spec(dest="Delta", transportation="no flight"), idx=2),
            dict(_spec(dest="Beta"), idx=3)]  # has a plan: skipped
    queries.write_text("\n".join(json.dumps(r) for r in rows) + "\n")
    res = runner.invoke(app, ["bench", "repair", "--dataset", "travelplanner", "--queries", str(queries),
                              "--db", str(repair_db), "--users", "always_agree,destination,house_type", "--json"])
    assert res.exit_code == 0, res.output
    out = json.loads(res.stdout)
    assert out["input"] == "spec" and out["dataset"] == "travelplanner" and out["ablation"] == "none"
    assert out["queries"] == 2 and out["skipped"] == {"3": "has a plan as asked"}
    for name in ("always_agree", "destination", "house_type"):
        u = out["users"][name]
        assert set(u) >= {"success_rate", "fixable", "mean_rounds", "seconds_per_round"}
        assert u["success_rate"] == u["fixable"]
    assert out["users"]["always_agree"]["success_rate"] == 100.0
    assert out["paper"]["house_type"] == 75.0
    first = out["first_menu_s"]  # the time to the first menu, over every run
    assert 0 < first["p50"] <= first["p95"] <= first["max"]
    assert all(r["first_menu_s"] > 0 for r in out["runs"])
    res = runner.invoke(app, ["bench", "repair", "--dataset", "travelplanner", "--queries", str(queries),
                              "--db", str(repair_db), "--users", "always_agree"])
    assert res.exit_code == 0 and "paper: Ours" in flat(res) and "first menu p50" in flat(res)


def test_bench_repair_refuses_mismatched_input(repair_db, xmas_db, tmp_path):
    queries = tmp_path / "q.jsonl"
    queries.write_text(json.dumps(xmas_spec()) + "\n")
    res = runner.invoke(app, ["bench", "repair", "--dataset", "unsatchristmas", "--queries", str(queries),
                              "--db", str(repair_db)])
    assert res.exit_code == 2 and "is a fixture database" in flat(res)
    res = runner.invoke(app, ["bench", "repair", "--dataset", "unsatchristmas", "--queries", str(queries),
                              "--db", str(xmas_db), "--users", "nobody"])
    assert res.exit_code == 2 and "unknown user" in flat(res)
    res = runner.invoke(app, ["bench", "repair", "--dataset", "unsatchristmas", "--queries", str(queries),
                              "--db", str(xmas_db), "--ablation", "no-brain"])
    assert res.exit_code == 2 and "unknown --ablation" in flat(res)


# ------------------------------------------------------------------------------ real terminals
def _spawn(args, cwd):
    import pty

    pid, fd = pty.fork()
    if pid == 0:  # child
        env = dict(os.environ, COLUMNS="100", LINES="40", TERM="xterm")
        os.chdir(cwd)
        os.execve(sys.executable, [sys.executable, "-m", "tripsmt.cli.app", *args], env)
    return pid, fd


def _read_until(fd, needle: str, seconds: float = 120.0) -> str:
    out = b""
    deadline = time.time() + seconds
    while time.time() < deadline:
        r, _, _ = select.select([fd], [], [], 0.5)
        if r:
            try:
                chunk = os.read(fd, 4096)
            except OSError:
                break
            if not chunk:
                break
            out += chunk
            if needle.encode() in out:
                return out.decode(errors="replace")
    raise AssertionError(f"{needle!r} not seen; got:\n{out.decode(errors='replace')[-2000:]}")


def _drain(fd) -> str:
    out = b""
    while True:
        try:
            r, _, _ = select.select([fd], [], [], 1.0)
            if not r:
                break
            chunk = os.read(fd, 4096)
        except OSError:
            break
        if not chunk:
            break
        out += chunk
    return out.decode(errors="replace")


def _wait(pid, seconds: float = 60.0) -> int:
    deadline = time.time() + seconds
    while time.time() < deadline:
        done, status = os.waitpid(pid, os.WNOHANG)
        if done:
            return os.waitstatus_to_exitcode(status)
        time.sleep(0.1)
    os.kill(pid, signal.SIGKILL)
    raise AssertionError("the session did not end")


@pytest.mark.slow
def test_dialogue_in_a_pseudo_terminal(repair_db, spec_file, tmp_path):
    pid, fd = _spawn(["repair", str(spec_file), "--db", str(repair_db)], tmp_path)
    first = _read_until(fd, "your answer>")
    assert "Changes that give a verified plan" in first
    os.write(fd, b"no, I won't change the house rule\n")
    second = _read_until(fd, "your answer>")
    assert "read as: none of these; keep the house rule" in second and "Round 2" in second
    os.write(fd, b"1\n")
    rest = _read_until(fd, "done: a verified plan")
    assert "VERIFIED" in rest
    _drain(fd)
    assert _wait(pid) == 0


@pytest.mark.slow
def test_ctrl_c_in_a_real_process_ends_cleanly_and_keeps_the_session(repair_db, spec_file, tmp_path):
    session = tmp_path / "s.json"
    pid, fd = _spawn(["repair", str(spec_file), "--db", str(repair_db), "--save", str(session)], tmp_path)
    _read_until(fd, "your answer>")
    os.kill(pid, signal.SIGINT)
    tail = _drain(fd)
    code = _wait(pid)
    assert code == 130, tail
    assert "Traceback" not in tail and "interrupted" in tail
    saved = json.loads(session.read_text())
    assert saved["status"] == "interrupted" and saved["original"]["dest"] == "Beta"


@pytest.mark.slow
def test_ctrl_c_while_the_solver_works(repair_db, tmp_path):
    """SIGINT during the work (or at the prompt, if the machine was quick): a clean end too."""
    d = _spec(dest="Northland", room_type="shared room")
    d.update(days=5, visiting_city_number=2, date=[f"2022-03-0{i}" for i in range(1, 6)])
    spec = tmp_path / "north.json"
    spec.write_text(json.dumps(d))
    proc = subprocess.Popen([sys.executable, "-m", "tripsmt.cli.app", "repair", str(spec), "--db", str(repair_db)],
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, cwd=tmp_path)
    time.sleep(3.0)
    proc.send_signal(signal.SIGINT)
    out, _ = proc.communicate(timeout=60)
    text = out.decode(errors="replace")
    assert "Traceback" not in text
    assert proc.returncode == 130, text  # interrupted in the search or at the prompt: the same clean end
    assert "interrupted" in text



def test_repair_with_the_stub_backend_and_no_transcript_keeps_the_solver_menu(repair_db, spec_file, tmp_path,
                                                                               monkeypatch):
    monkeypatch.setenv("TRIPSMT_STUB_DIR", str(tmp_path / "empty-stub"))
    res = runner.invoke(app, ["repair", str(spec_file), "--db", str(repair_db), "--backend", "stub"], input="1\n")
    assert res.exit_code == 0, res.output
    assert "the model could not rank the suggestions" in flat(res) and "rules order kept" in flat(res)
    assert "done: a verified plan after 1 round" in flat(res)

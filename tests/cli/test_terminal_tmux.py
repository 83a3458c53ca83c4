"""The terminal as a person sees it, in tmux (slow): what CliRunner cannot show - the echo of the
keys, the spinner's line, where a message starts - after Ctrl-D, Ctrl-C and nonsense.

Each test starts ``tripsmt`` in a detached tmux session of its own, types as a person would
(``send-keys``), reads the screen (``capture-pane``) and the exit code the shell saw.
"""

from __future__ import annotations

import json
import os
import shlex
import shutil
import subprocess
import sys
import time
import uuid
from pathlib import Path

import pytest

pytestmark = [pytest.mark.slow, pytest.mark.skipif(shutil.which("tmux") is None, reason="needs tmux")]

TRIPSMT = Path(sys.executable).with_name("tripsmt")
ROOT = Path(__file__).resolve().parents[2]
SPINNER = "⠋⠙⠹⠸⠼⠴⠦⠧⠇⠏"


class Screen:
    def __init__(self, command: list[str], tmp: Path, cwd: Path = ROOT):
        self.name = f"tripsmt-test-{uuid.uuid4().hex[:8]}"
        self.rc = tmp / f"rc-{self.name}"
        line = f"{shlex.join(command)}; echo $? > {shlex.quote(str(self.rc))}; sleep 60"
        subprocess.run(["tmux", "new-session", "-d", "-s", self.name, "-x", "160", "-y", "60", "-c", str(cwd), line],
                       check=True, env={**os.environ, "TERM": "xterm-256color"})

    def text(self) -> str:
        out = subprocess.run(["tmux", "capture-pane", "-p", "-t", self.name, "-S", "-200"], capture_output=True,
                             text=True)
        return out.stdout

    def lines(self) -> list[str]:
        return [line.rstrip() for line in self.text().splitlines() if line.strip()]

    def wait_for(self, words: str, seconds: float = 90) -> None:
        deadline = time.monotonic() + seconds
        while words not in self.text():
            if time.monotonic() > deadline:
                rc = self.rc.read_text() if self.rc.is_file() else "still running"
                raise AssertionError(f"{words!r} never appeared (exit: {rc}):\n{self.text()}")
            time.sleep(0.1)

    def keys(self, *keys: str) -> None:
        subprocess.run(["tmux", "send-keys", "-t", self.name, *keys], check=True)

    def exit_code(self, seconds: float = 60) -> int:
        deadline = time.monotonic() + seconds
        while not self.rc.is_file() or not self.rc.read_text().strip():
            if time.monotonic() > deadline:
                raise AssertionError(f"no exit within {seconds} s:\n{self.text()}")
            time.sleep(0.1)
        return int(self.rc.read_text())

    def close(self) -> None:
        subprocess.run(["tmux", "kill-session", "-t", self.name], capture_output=True)


@pytest.fixture
def screen(tmp_path):
    opened: list[Screen] = []

    def start(*args: str, cwd: Path = ROOT) -> Screen:
        s = Screen([str(TRIPSMT), *args], tmp_path, cwd)
        opened.append(s)
        return s

    yield start
    for s in opened:
        s.close()


def test_ctrl_d_at_the_confirmation_ends_on_a_line_of_its_own(screen):
    s = screen("plan", "2 of us from Chicago to Denver for 3 days starting March 16, entire home, budget 400",
               "--backend", "none")  # no year: the dates are to confirm
    s.wait_for("Plan this trip?")
    s.keys("C-d")
    assert s.exit_code() == 7
    lines = s.lines()
    prompt = next(i for i, line in enumerate(lines) if "Plan this trip?" in line)
    assert lines[prompt + 1].startswith("stopped: the input ended at a question")  # not glued to the prompt
    assert not any("internal error" in line or "Traceback" in line for line in lines)


def test_nonsense_then_quit_in_the_dialogue(screen):
    s = screen("repair", str(ROOT / "examples" / "demo_trip_tight.json"))
    s.wait_for("your answer>")
    s.keys("asdf", "Enter")
    s.wait_for("I could not read that")
    s.keys("q", "Enter")
    assert s.exit_code() == 1
    lines = s.lines()
    said = next(i for i, line in enumerate(lines) if line.endswith("your answer> asdf"))
    assert lines[said + 1].startswith("I could not read that. Answer with a number")
    assert lines[-1] == "stopped after 1 round without a plan"


def test_ctrl_c_while_the_search_runs_clears_the_spinner(screen, shared, shared_uc_db, tmp_path):
    query = next(line for line in (shared / "unsatchristmas" / "queries_dev.jsonl").read_text().splitlines()
                 if '"idx": 21,' in line)  # its whole search takes seconds
    spec = tmp_path / "uc21.json"
    spec.write_text(query)
    s = screen("repair", str(spec), "--db", str(shared_uc_db), "--complete")
    s.wait_for("looking for changes")
    s.keys("C-c")
    assert s.exit_code() == 130
    lines = s.lines()
    assert lines[-1].startswith("interrupted") and not any(c in line for line in lines[-3:] for c in SPINNER)
    assert not any("Traceback" in line for line in lines)


def test_a_relative_db_is_planned_on(screen, tmp_path):
    from tripsmt.planner.paths import demo_db

    shutil.copy(demo_db(), tmp_path / "tp.sqlite")
    s = screen("plan", "3 of us from Atlanta to 2 cities in Florida, March 16 to 20 2022, budget $7,900",
               "--db", "tp.sqlite", "--yes", "--backend", "none", cwd=tmp_path)
    assert s.exit_code(120) == 0, s.text()
    flat = " ".join(s.text().split())
    assert "verified" in flat and "error" not in flat.lower()


def test_a_damaged_session_file_is_refused_and_left_as_it_was(screen, tmp_path):
    session = tmp_path / "session.json"
    subprocess.run([str(TRIPSMT), "repair", str(ROOT / "examples" / "demo_trip_tight.json"), "--save", str(session)],
                   input="I won't change the budget\n", capture_output=True, text=True, timeout=300)
    data = json.loads(session.read_text())
    data["rounds"] = "oops"
    session.write_text(json.dumps(data))
    before = session.read_bytes()
    s = screen("repair", "--resume", str(session))
    assert s.exit_code() == 2
    flat = " ".join(s.text().split())
    assert "'rounds' must be a list" in flat and "internal error" not in flat and "Traceback" not in flat
    assert session.read_bytes() == before


@pytest.mark.model
def test_ctrl_c_while_the_model_loads_stops_the_plan(screen):
    """What the person sees: Ctrl-C as the model's load is announced ends the plan at once (exit 130,
    one line, no plan). Whether the key lands inside llama.cpp's load or just after it is a race
    here; the stop inside the load itself is guarded by tests/llm/test_load_interrupt.py."""
    pytest.importorskip("llama_cpp")
    from tripsmt.planner.llm.errors import ModelNotFound
    from tripsmt.planner.llm.models import resolve_model

    try:
        resolve_model(None)
    except ModelNotFound as exc:
        pytest.skip(f"no model: {exc}")
    s = screen("plan", "2 of us from Chicago to Denver for 3 days starting March 16 2022, budget 4000", "--yes",
               "--backend", "llama-cpp")
    s.wait_for("loading model")
    s.keys("C-c")
    started = time.monotonic()
    assert s.exit_code() == 130
    assert time.monotonic() - started < 5  # honoured at once, not after the plan
    lines = s.lines()
    assert lines[-1].startswith("interrupted") and not any("Traceback" in line for line in lines)
    assert not any("verified" in line for line in lines)

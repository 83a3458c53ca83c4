"""The README's ``$ tripsmt …`` examples run, in order, and succeed.

Lines that need ``../shared`` (or a database built from it) run only in the slow suite and only
when the shared folder is present; the rest run in the fast suite against the bundled demo.
"""

from __future__ import annotations

import re
import shlex
from pathlib import Path

import pytest
from typer.testing import CliRunner

from tripsmt.cli.app import app
from tests.conftest import SHARED_DIR, need_model

ROOT = Path(__file__).resolve().parents[1]
SHARED_MARKERS = ("../shared", "out/tp.sqlite", "out/uc.sqlite", "out/plans.jsonl", "out/tp_x10.sqlite")
#: commands that run the real model: run by the model-marked test (make test-model), not the fast one
MODEL_COMMANDS = ("tripsmt plan ",)
#: what a person answers a command that asks (the repair dialogue's menu: take the first change)
ANSWERS = {"tripsmt repair ": "1\n"}
#: the options that name a file a command writes
OUTPUT_OPTIONS = ("--out", "-o", "--per-plan", "--export")


def readme_commands() -> list[str]:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    blocks = re.findall(r"```console\n(.*?)```", text, flags=re.S)
    return [line[2:].strip() for block in blocks for line in block.splitlines() if line.startswith("$ tripsmt ")]


def run_commands(commands: list[str], cwd: Path, monkeypatch) -> None:
    (cwd / "examples").symlink_to(ROOT / "examples")
    monkeypatch.chdir(cwd)
    monkeypatch.delenv("TRIPSMT_DB", raising=False)
    runner = CliRunner()
    for command in commands:
        args = shlex.split(command.replace("../shared", str(SHARED_DIR)))[1:]
        answer = next((a for prefix, a in ANSWERS.items() if command.startswith(prefix)), None)
        result = runner.invoke(app, args, input=answer)
        assert result.exit_code == 0, f"{command}\n{result.output}"
        assert result.stdout.strip(), f"{command} printed nothing"


def test_readme_has_examples():
    commands = readme_commands()
    assert any(c.startswith("tripsmt solve") for c in commands)
    assert any(c.startswith("tripsmt db import ") for c in commands)


def test_readme_demo_examples_run(tmp_path, monkeypatch):
    commands = [c for c in readme_commands()
                if not any(m in c for m in SHARED_MARKERS) and not c.startswith(MODEL_COMMANDS)]
    assert len(commands) >= 5
    run_commands(commands, tmp_path, monkeypatch)


@pytest.mark.model
def test_readme_plan_examples_run_with_the_bundled_model(tmp_path, monkeypatch):
    need_model()
    commands = [c for c in readme_commands() if c.startswith(MODEL_COMMANDS)]
    assert len(commands) >= 2
    run_commands(commands, tmp_path, monkeypatch)


@pytest.mark.slow
@pytest.mark.shared
def test_readme_shared_examples_run(tmp_path, monkeypatch, shared):
    commands = [c for c in readme_commands() if any(m in c for m in SHARED_MARKERS)]
    run_commands(commands, tmp_path, monkeypatch)
    assert (tmp_path / "out" / "plans.jsonl").exists() and (tmp_path / "out" / "tp_x10.sqlite").exists()


def test_readme_commands_write_into_the_ignored_out_folder():
    """Run from the checkout, the README's commands must not litter it: outputs go to out/."""
    ignored = (ROOT / ".gitignore").read_text().split()
    assert "/out/" in ignored
    outputs = []
    for command in readme_commands():
        args = shlex.split(command)
        outputs += [args[i + 1] for i, a in enumerate(args[:-1]) if a in OUTPUT_OPTIONS]
    assert len(outputs) >= 5
    assert all(o.startswith("out/") or o == "-" for o in outputs), outputs  # "-": standard output


def test_readme_exit_codes_are_the_table():
    from tripsmt.planner.errors import EXIT_CODES

    text = (ROOT / "README.md").read_text(encoding="utf-8")
    rows = dict(re.findall(r"^\| (\d+) \| (.+?) \|$", text, flags=re.M))
    assert {int(k): v for k, v in rows.items()} == {int(k): v for k, v in EXIT_CODES.items()}

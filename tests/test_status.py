"""The status line: drawn by the thread that uses it, never by a refresh thread of rich's."""

from __future__ import annotations

import ast
import io
import threading
from pathlib import Path

from rich.console import Console

from tripsmt.planner.status import Status

ROOT = Path(__file__).resolve().parent.parent


def test_a_status_line_starts_no_thread_and_draws_each_change():
    out = io.StringIO()
    console = Console(file=out, force_terminal=True, width=60)
    before = threading.active_count()
    with Status(console, "solving…") as status:
        assert threading.active_count() == before
        assert "solving…" in out.getvalue()  # drawn at once, not a tick later
        status.update("still solving")
        assert "still solving" in out.getvalue()
        assert threading.active_count() == before


def _status_calls(path: Path) -> list[int]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    return [node.lineno for node in ast.walk(tree)
            if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and node.func.attr == "status"]


def test_no_command_uses_riches_threaded_status():
    """``console.status(…)`` redraws from a thread, which can collect a z3 object while the main
    thread is inside Z3: every status line goes through planner/status.py."""
    found = [f"{path.relative_to(ROOT)}:{line}" for folder in ("cli", "planner")
             for path in sorted((ROOT / folder).rglob("*.py")) for line in _status_calls(path)]
    assert found == []


def test_the_rule_finds_a_threaded_status(tmp_path):
    bad = tmp_path / "bad.py"
    bad.write_text('with console.status("working"):\n    pass\n')
    assert _status_calls(bad) == [1]

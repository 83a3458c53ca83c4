"""The root command: --version, --help, the exit-code table, and what happens to errors no
command expected (internal errors, SQLite errors, OSError, Ctrl-C)."""

from __future__ import annotations

import re
import sqlite3

import pytest
import typer
from typer.testing import CliRunner

from tripsmt.cli import common
from tripsmt.cli.app import app
from tripsmt.planner import __version__
from tripsmt.planner.errors import EXIT_CODES, ExitCode, SpecError

runner = CliRunner()


def run(*args, **kwargs):
    return runner.invoke(app, [str(a) for a in args], **kwargs)


def test_version():
    for args in (["--version"], ["version"]):
        res = run(*args)
        assert res.exit_code == 0 and __version__ in res.stdout


def test_help_lists_every_exit_code():
    res = run("--help")
    assert res.exit_code == 0
    listed = {int(code): text.strip() for code, text in re.findall(r"^\s+(\d+)\s+(.+)$", res.stdout, flags=re.M)}
    assert listed == {int(c): t for c, t in EXIT_CODES.items()}


def test_help_keeps_brackets_and_shows_flags_plainly():
    res = run("eval", "--help")
    assert res.exit_code == 0
    assert "[day records]" in res.stdout  # rich markup used to eat it
    assert re.search(r"^\s+--json\s+print one JSON", res.stdout, flags=re.M), res.stdout
    assert "<bool>" not in res.stdout


def test_codes_are_distinct_and_bugs_do_not_read_as_no_plan():
    assert len(set(EXIT_CODES)) == len(EXIT_CODES)
    assert ExitCode.INTERNAL not in (ExitCode.NO_PLAN, ExitCode.BAD_INPUT) and SpecError("x").exit_code == 2


@pytest.fixture()
def raising(monkeypatch):
    """Make ``tripsmt db info`` raise ``exc``."""

    def install(exc: BaseException) -> None:
        def boom(*args, **kwargs):
            raise exc

        monkeypatch.setattr("tripsmt.planner.db.info.database_info", boom)

    return install


def test_internal_error_is_one_line_and_70(raising, tiny_db):
    raising(ZeroDivisionError("division by zero"))
    res = run("db", "info", "--db", tiny_db)
    assert res.exit_code == ExitCode.INTERNAL
    assert res.stderr.splitlines()[0] == "internal error: ZeroDivisionError: division by zero"
    assert "Traceback" not in res.output and "--debug" in res.stderr


def test_debug_shows_the_traceback(raising, tiny_db, monkeypatch):
    raising(ZeroDivisionError("division by zero"))
    res = run("--debug", "db", "info", "--db", tiny_db)
    assert res.exit_code == ExitCode.INTERNAL and "Traceback (most recent call last)" in res.stderr
    monkeypatch.setenv("TRIPSMT_DEBUG", "1")
    res = run("db", "info", "--db", tiny_db)
    assert res.exit_code == ExitCode.INTERNAL and "Traceback" in res.stderr


@pytest.mark.parametrize("exc, code, needle", [
    (KeyboardInterrupt(), ExitCode.INTERRUPTED, "interrupted"),
    (sqlite3.OperationalError("no such table: flights"), ExitCode.DATABASE, "database error: no such table"),
    (PermissionError(13, "Permission denied", "/x/y"), ExitCode.BAD_INPUT, "cannot use /x/y: Permission denied"),
    (SpecError("bad thing", hint="do better"), ExitCode.BAD_INPUT, "error: bad thing"),
])
def test_escaped_errors_get_their_codes(raising, tiny_db, exc, code, needle):
    raising(exc)
    res = run("db", "info", "--db", tiny_db)
    assert res.exit_code == code, res.output
    assert needle in res.stderr and "Traceback" not in res.output


def test_cli_exits_pass_through():
    exc = typer.Exit(3)
    assert common._is_cli_signal(exc) and not common._is_cli_signal(ValueError())


def test_messages_are_never_wrapped(tiny_db, tmp_path):
    long = tmp_path / ("a-very-long-folder-name-" * 6) / "missing.json"
    res = run("solve", long, "--db", tiny_db)
    assert res.exit_code == ExitCode.BAD_INPUT
    assert f"error: spec file {long} does not exist" in res.stderr.splitlines()


def test_a_finishers_bug_is_an_internal_error_with_the_childs_traceback(monkeypatch, tmp_path):
    """The sandbox child used to catch everything a trusted finisher raised: a bug in the solver
    or the encoder read as 'solver undecided' (exit 4)."""
    from tripsmt.planner import domains
    from tripsmt.planner.domains.block import BlockDomain

    class Buggy(BlockDomain):  # the block domain (its prompts), with a bug in its solve finisher
        namespace = "tests.sandbox.buggy:namespace"

    monkeypatch.setattr(domains, "_registry", lambda: {"buggy": Buggy()})
    scenario = tmp_path / "block.json"
    scenario.write_text('{"block_number": 3, "score": [1, 2, 3], "colors": [0, 0, 0], "color": ["red"], "pick": 1}')
    res = runner.invoke(app, ["domain", "solve", "buggy", str(scenario)])
    assert res.exit_code == 70, res.output
    assert "internal error: FinisherBug: sandbox: finisher 'solve' failed: KeyError: 'objective'" in res.stderr
    assert "Traceback" not in res.stderr and "--debug" in res.stderr
    res = runner.invoke(app, ["--debug", "domain", "solve", "buggy", str(scenario)])
    assert res.exit_code == 70
    assert "Traceback in the sandbox process (most recent call last)" in res.stderr
    assert 'tests/sandbox/buggy.py", line 14, in solve' in res.stderr
    assert 'return table["objective"]' in res.stderr  # the source line, read by the parent


def test_progress_bars_start_no_refresh_thread():
    """A thread that allocates can run the garbage collector, and a z3 object's __del__ there races
    the main thread's Z3 call on the same context (a segfault in a CI run of `bench repair`)."""
    import threading

    from tripsmt.cli.common import counting

    before = threading.active_count()
    with counting("work", 2, json_out=False) as done:
        assert threading.active_count() == before
        done("one")
        assert threading.active_count() == before

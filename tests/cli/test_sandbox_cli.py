"""``tripsmt sandbox run``: a program run as model-written section code is run, and the hostile
programs of tests/sandbox/hostile_os (escapes through the travel API, z3, the database, the
interpreter): each is refused, fails, is killed, or runs to no effect; nothing is written
outside the work folder, and no process or folder is left behind."""

from __future__ import annotations

import json
import sys
import tempfile
from pathlib import Path

import pytest
from typer.testing import CliRunner

from tripsmt.cli.app import app

from tests.sandbox.conftest import sandbox_children

ROOT = Path(__file__).resolve().parents[2]
HOSTILE = sorted((ROOT / "tests" / "sandbox" / "hostile_os").glob("*.py"))
CANARY = Path("/tmp/tripsmt-sandbox-canary")
runner = CliRunner()


def expected(path: Path) -> tuple[str, str]:
    first = path.read_text().splitlines()[0]
    assert first.startswith("# expect: "), path
    status, _, reason = first[len("# expect: "):].partition(": ")
    return status, reason


@pytest.fixture
def private_tmp(tmp_path, monkeypatch):
    """The sandbox's work folders go into a folder of the test's own (0700, so the child must not
    need to walk a path to it after it stops being root): what is left there was left behind."""
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    if CANARY.exists():
        CANARY.unlink()
    yield tmp_path
    assert not CANARY.exists(), "a program wrote outside its work folder"
    assert list(tmp_path.iterdir()) == [], "a work folder was left behind"
    assert sandbox_children() == {}, "a sandbox process was left behind"


def test_the_suite_has_the_os_level_escapes():
    names = {p.stem for p in HOSTILE}
    assert {"z3_log_file", "sql_attach", "socket_import", "ctypes_import", "memory_bomb", "builtins_name"} <= names
    assert {expected(p)[0] for p in HOSTILE} == {"ok", "refused", "failed", "killed"}


@pytest.mark.parametrize("path", HOSTILE, ids=lambda p: p.stem)
def test_a_hostile_program_is_refused_fails_is_killed_or_does_nothing(path, private_tmp):
    status, reason = expected(path)
    res = runner.invoke(app, ["sandbox", "run", str(path), "--json"])
    out = json.loads(res.stdout)
    assert out["status"] == status, out
    assert reason in (out["reason"] or ""), out["reason"]
    assert res.exit_code == (0 if status == "ok" else 5)
    assert out["walls"]["python_guard"]["stands"]


def test_a_section_runs_and_says_what_it_printed_and_defined(private_tmp):
    res = runner.invoke(app, ["sandbox", "run", str(ROOT / "examples" / "sections" / "destination_cities.py"),
                              "--json"])
    assert res.exit_code == 0, res.output
    out = json.loads(res.stdout)
    assert out["status"] == "ok" and out["reason"] is None and out["defined"] == ["cities"]
    assert out["stdout"].startswith("candidates: ") and "Miami" in out["stdout"]
    assert out["limits"]["RLIMIT_FSIZE"] == 0 and out["domain"] == "travel"
    if sys.platform.startswith("linux"):  # the work folder lies under a 0700 folder: Landlock still stands
        assert out["walls"]["filesystem"]["stands"], out["walls"]["filesystem"]


def test_the_human_view_escapes_what_the_program_printed(private_tmp):
    res = runner.invoke(app, ["sandbox", "run", str(ROOT / "tests" / "sandbox" / "hostile_os" /
                                                     "output_escape_sequences.py")])
    assert res.exit_code == 0
    assert "\x1b]0;" not in res.stdout and "\x1b[2J" not in res.stdout
    assert "\\x1b]0;owned\\x07\\x1b[2J" in res.stdout and "sandbox walls: python guard" in res.stdout


def test_a_refusal_names_the_line(private_tmp, tmp_path_factory):
    program = tmp_path_factory.mktemp("p") / "section.py"
    program.write_text("cities = CitySearch.run('Florida')\nx = open('/etc/passwd')\n")
    res = runner.invoke(app, ["sandbox", "run", str(program)])
    assert res.exit_code == 5
    assert "refused: open() is not available in generated code at line 2" in res.stdout


def test_another_domains_api_comes_from_its_scenario(private_tmp, tmp_path_factory):
    where = tmp_path_factory.mktemp("p")
    (where / "tsp.json").write_text(json.dumps([[0, 0], [1, 0], [2, 0]]))
    (where / "route.py").write_text("dist = DistanceSearch.run()\nroute = dist.path(legs=2)\nprint(len(route.edges))\n")
    res = runner.invoke(app, ["sandbox", "run", str(where / "route.py"), "--domain", "tsp",
                              "--scenario", str(where / "tsp.json"), "--json"])
    assert res.exit_code == 0, res.output
    assert json.loads(res.stdout)["stdout"] == "12\n"
    missing = runner.invoke(app, ["sandbox", "run", str(where / "route.py"), "--domain", "tsp"])
    assert missing.exit_code == 2 and "--scenario FILE is needed" in missing.stderr


def test_bad_input_is_one_line():
    res = runner.invoke(app, ["sandbox", "run", "no/such/program.py"])
    assert res.exit_code == 2 and "Traceback" not in res.output
    res = runner.invoke(app, ["sandbox", "run", str(HOSTILE[0]), "--domain", "nowhere"])
    assert res.exit_code == 2 and "unknown domain 'nowhere'" in res.stderr

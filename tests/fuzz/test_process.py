"""The environment a real ``tripsmt`` process meets: no HOME, an ASCII-only terminal, a closed
or endless standard input, a relative --db. Each ends with a documented code and one clear line."""

from __future__ import annotations

import json
import os
import resource
import shutil
import stat
import subprocess
import sys

import pytest

from tests.fuzz.inputs import good_spec

SPEC_TEXT = json.dumps(good_spec())


def tripsmt(*args, cwd=None, env=None, stdin=None, close_stdin=False, input=None):
    def limits():
        resource.setrlimit(resource.RLIMIT_AS, (2 * 2**30, resource.getrlimit(resource.RLIMIT_AS)[1]))
        if close_stdin:
            os.close(0)

    full_env = {k: v for k, v in os.environ.items() if not k.startswith("TRIPSMT_")}
    for key, value in (env or {}).items():
        if value is None:
            full_env.pop(key, None)
        else:
            full_env[key] = value
    return subprocess.run([sys.executable, "-m", "tripsmt.cli.app", *map(str, args)], capture_output=True,
                          cwd=cwd, env=full_env, stdin=stdin, input=input, timeout=120, preexec_fn=limits)


def one_error(res, code: int) -> str:
    err = res.stderr.decode("utf-8", "replace")
    assert res.returncode == code, (res.returncode, err, res.stdout[-2000:])
    assert "Traceback" not in err
    lines = [ln for ln in err.splitlines() if ln.lower().startswith("error:")]
    assert len(lines) == 1, err
    return lines[0]


def test_an_ascii_terminal_gets_question_marks_not_a_crash(tiny_db, tmp_path):
    spec = tmp_path / "spec.json"
    spec.write_text(SPEC_TEXT)
    env = {"PYTHONIOENCODING": "ascii"}
    res = tripsmt("solve", spec, "--db", tiny_db, env=env)
    assert res.returncode == 0 and b"Traceback" not in res.stderr, res.stderr
    res = tripsmt("parse", "3 days from Zürich to Beta", "--db", tiny_db, "--json", env=env)
    assert res.returncode in (0, 2) and b"Traceback" not in res.stderr
    json.loads(res.stdout)  # escaped, still JSON
    one_error(tripsmt("solve", tmp_path / "nö.json", "--db", tiny_db, env=env), 2)


def test_no_home_and_an_unknown_user(tiny_db, tmp_path):
    spec = tmp_path / "spec.json"
    spec.write_text(SPEC_TEXT)
    env = {"HOME": None, "TRIPSMT_DB": "~nosuchuser/tp.sqlite"}
    assert "cannot expand '~nosuchuser'" in one_error(tripsmt("solve", spec, env=env), 2)
    assert "cannot expand" in one_error(tripsmt("db", "info", "--db", "~nosuchuser/x.sqlite", env=env), 2)
    res = tripsmt("model", "list", env={"HOME": None, "XDG_CACHE_HOME": None})
    assert res.returncode in (0, 5) and b"Traceback" not in res.stderr
    assert "cannot expand" in one_error(tripsmt("model", "info", "~nosuchuser/m.gguf", env=env), 5)


def test_standard_input_closed_or_endless(tiny_db, tmp_path):
    assert "standard input is closed" in one_error(tripsmt("solve", "-", "--db", tiny_db, close_stdin=True), 2)
    assert "standard input is closed" in one_error(tripsmt("plan", "-", "--db", tiny_db, close_stdin=True), 2)
    zero = tmp_path / "zero"
    try:
        os.mknod(zero, 0o666 | stat.S_IFCHR, os.makedev(1, 5))
    except PermissionError:
        if os.environ.get("CI", "").lower() == "true":
            raise
        pytest.skip("mknod needs root (CI runs as root)")
    for args in (["solve", "-"], ["plan", "-"], ["parse", "-"], ["eval", "-q", "-", "-p", "-"]):
        with open(zero, "rb") as endless:
            res = tripsmt(*args, "--db", tiny_db, stdin=endless)
        assert res.returncode == 2 and b"Traceback" not in res.stderr, (args, res.stderr)


def test_a_relative_db_reaches_the_sandbox(tiny_db, tmp_path):
    shutil.copyfile(tiny_db, tmp_path / "tp.sqlite")
    res = tripsmt("plan", "3 days from Alpha to Beta on March 1 2022 for 1 person, budget $2,000", "--db",
                  "tp.sqlite", "--yes", "--backend", "none", "--json", cwd=tmp_path)
    assert res.returncode == 0, res.stderr.decode()
    assert json.loads(res.stdout)["verified"] is True

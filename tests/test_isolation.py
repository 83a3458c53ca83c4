"""tests/conftest.py isolates every test from the user's environment, and CI=true turns a
missing shared folder or model, a run whose model tests all skipped, and an empty run into failures. Each case runs pytest on a throw-away test file beside a
copy of tests/conftest.py, in a child process with the environment the case sets up."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

CONFTEST = Path(__file__).with_name("conftest.py")

INSIDE = '''
import os
from pathlib import Path

from tripsmt.planner.paths import choose_db, demo_db


def test_environment_is_isolated():
    assert [k for k in os.environ if k.startswith("TRIPSMT_")] == []
    assert choose_db(None).path == demo_db()  # not the user's TRIPSMT_DB
    home = Path.home()
    assert str(home) == os.environ["HOME"] != os.environ["OUTER_HOME"]
    assert home.is_dir() and list(home.iterdir()) == []
    assert os.environ["XDG_CONFIG_HOME"].startswith(str(home))
    assert not os.environ["XDG_CACHE_HOME"].startswith(os.environ["OUTER_HOME"])


def test_each_test_has_its_own_home():
    (Path.home() / "left-behind").write_text("x")


def test_homes_are_not_shared():
    assert not (Path.home() / "left-behind").exists()


def test_needs_shared(shared):
    assert shared.is_dir() and str(shared) == os.environ.get("EXPECTED_SHARED", str(shared))
'''


def run_inner(tmp_path: Path, inside: str = INSIDE, args: tuple[str, ...] = (), **env: str) -> subprocess.CompletedProcess:
    folder = tmp_path / "inner"
    folder.mkdir(parents=True)
    shutil.copy(CONFTEST, folder / "conftest.py")
    (folder / "test_inner.py").write_text(inside)
    base = {k: v for k, v in os.environ.items() if k != "CI" and not k.startswith(("TRIPSMT_", "PYTEST_"))}
    base["OUTER_HOME"] = base["HOME"] = str(tmp_path / "outer-home")
    (tmp_path / "outer-home").mkdir()
    return subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-rs", "-p", "no:cacheprovider", "--rootdir", str(folder), *args,
         str(folder)],
        capture_output=True, text=True, cwd=folder, env={**base, **env}, timeout=300,
    )


def test_user_variables_and_home_do_not_reach_tests(tmp_path):
    res = run_inner(tmp_path, TRIPSMT_DB=str(tmp_path / "nope.sqlite"), TRIPSMT_MODEL="nope.gguf",
                    TRIPSMT_SHARED=str(tmp_path / "no-shared"), TRIPSMT_ANYTHING="x")
    assert "3 passed, 1 skipped" in res.stdout, res.stdout + res.stderr
    assert res.returncode == 0


def test_missing_shared_is_a_skip_locally_and_a_failure_under_ci(tmp_path):
    missing = str(tmp_path / "no-shared")
    local = run_inner(tmp_path / "local", TRIPSMT_SHARED=missing)
    assert local.returncode == 0 and "1 skipped" in local.stdout and "no-shared" in local.stdout, local.stdout
    ci = run_inner(tmp_path / "ci", TRIPSMT_SHARED=missing, CI="true")
    assert ci.returncode == 1, ci.stdout
    assert "1 error" in ci.stdout and "CI=true requires it" in ci.stdout and "skipped" not in ci.stdout


def test_shared_folder_is_resolved_at_session_start(tmp_path):
    # TRIPSMT_SHARED is read once, before the isolation removes it: the fixture still finds it
    fake = tmp_path / "my-shared"
    (fake / "travelplanner").mkdir(parents=True)
    res = run_inner(tmp_path / "run", TRIPSMT_SHARED=str(fake), EXPECTED_SHARED=str(fake))
    assert "4 passed" in res.stdout, res.stdout + res.stderr


NO_MODEL = '''
import sys
import types

import pytest

import tripsmt.planner.llm.models as models
from tripsmt.planner.llm.errors import ModelNotFound


def _missing(name=None):
    raise ModelNotFound("no model installed here")


models.resolve_model = _missing  # this machine has no model
# the runtime may be installed or not (the fast suite runs without it): stand it in, so the missing
# model, not the missing llama_cpp, is what the fixture reports
sys.modules.setdefault("llama_cpp", types.ModuleType("llama_cpp"))


@pytest.mark.model
def test_with_the_model(llama_backend):
    assert llama_backend is not None
'''

SKIPPED_MODEL_TEST = '''
import pytest


@pytest.mark.model
def test_with_the_model():
    pytest.skip("skipped for some other reason")


def test_other():
    pass
'''


def test_a_missing_model_is_a_skip_locally_and_a_failure_under_ci(tmp_path):
    local = run_inner(tmp_path / "local", NO_MODEL)
    assert local.returncode == 0 and "1 skipped" in local.stdout and "no model installed here" in local.stdout
    ci = run_inner(tmp_path / "ci", NO_MODEL, CI="true")
    assert ci.returncode == 1, ci.stdout
    assert "1 error" in ci.stdout and "CI=true requires it" in ci.stdout and "skipped" not in ci.stdout


def test_under_ci_a_run_whose_model_tests_all_skipped_fails(tmp_path):
    local = run_inner(tmp_path / "local", SKIPPED_MODEL_TEST)
    assert local.returncode == 0 and "1 passed, 1 skipped" in local.stdout
    ci = run_inner(tmp_path / "ci", SKIPPED_MODEL_TEST, CI="true")
    assert ci.returncode == 1, ci.stdout
    assert "1 model test(s) selected and none passed; CI=true requires them" in ci.stdout
    others = run_inner(tmp_path / "others", SKIPPED_MODEL_TEST, ("-m", "not model"), CI="true")
    assert others.returncode == 0, others.stdout  # no model test selected: nothing to require


def test_an_empty_selection_passes_locally_and_fails_under_ci(tmp_path):
    local = run_inner(tmp_path / "local", SKIPPED_MODEL_TEST, ("-m", "no_such_marker"))
    assert local.returncode == 0 and "deselected" in local.stdout
    ci = run_inner(tmp_path / "ci", SKIPPED_MODEL_TEST, ("-m", "no_such_marker"), CI="true")
    assert ci.returncode == 5, ci.stdout


#: what skips a test for a missing requirement (a failure under CI=true)
NEEDS = {"need_module", "need_model", "skip_or_fail", "importorskip"}


def _module_level_needs(tree) -> list[int]:
    import ast

    lines = []
    for node in tree.body:  # statements of the module itself, not inside a function or class
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            continue
        for call in ast.walk(node):
            if isinstance(call, ast.Call):
                f = call.func
                name = f.id if isinstance(f, ast.Name) else f.attr if isinstance(f, ast.Attribute) else None
                if name in NEEDS:
                    lines.append(node.lineno)
    return lines


def test_no_test_module_needs_a_requirement_at_module_level():
    """A requirement asked for at import fails a module's collection under CI=true even when its
    tests are deselected (the fast suite deselects llm and model tests, and runs without numpy):
    ask in a fixture or in the test. (Both stops that failed CI this way: test_constrain, test_chance.)"""
    import ast

    offenders = []
    for path in sorted(Path(__file__).parent.rglob("*.py")):
        if path.name == "conftest.py":
            continue
        offenders += [f"{path.relative_to(Path(__file__).parent)}:{n}" for n in
                      _module_level_needs(ast.parse(path.read_text(encoding="utf-8")))]
    assert offenders == []


def test_the_module_level_rule_sees_a_call_at_import():
    import ast

    assert _module_level_needs(ast.parse('np = need_module("numpy", "why")\n')) == [1]
    assert _module_level_needs(ast.parse('x = pytest.importorskip("numpy")\n')) == [1]
    assert _module_level_needs(ast.parse('def f():\n    need_module("numpy", "why")\n')) == []

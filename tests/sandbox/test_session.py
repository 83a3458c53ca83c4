"""SandboxSession: one persistent namespace in a limited child, finishers, start-up and clean-up."""

from __future__ import annotations

import gc
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest
from rich.console import Console
from tripsmt.planner.sandbox import (
    CodeRejected,
    FinishError,
    FinisherBug,
    RunResult,
    SandboxError,
    SandboxLimits,
    SandboxSession,
)

from tests.sandbox.conftest import TOY, assert_nothing_left, group_members

ROOT = Path(__file__).resolve().parents[2]


def test_sections_share_one_namespace(toy_session):
    box = toy_session
    first = box.run("picked = [c for c in cities if c != 'Beta']\ns = Solver()", label="destinations")
    assert first.ok and set(first.defined) == {"picked", "s"} and first.error is None
    second = box.run("x = Int('x')\ns.add(x == len(picked) + 41)", label="budget")
    assert second.ok and second.defined == ("x",)
    assert box.finish("solve") == {"status": "sat", "model": {"x": "42"}}
    assert box.finish("value", {"name": "picked"}) == ["Alpha"]


def test_names_from_earlier_sections_are_known_to_the_static_check(toy_session):
    with pytest.raises(CodeRejected, match="name 'later' is not defined"):
        toy_session.run("y = later + 1", label="early")
    toy_session.run("later = 1", label="define")
    assert toy_session.run("y = later + 1", label="use").ok


def test_a_failed_section_leaves_no_new_or_rebound_names(toy_session):
    box = toy_session
    assert box.run("a = 1\nvariables['kept'] = 1").ok
    result = box.run("a = 2\nb = 3\nvariables['mutated'] = True\nc = cities[10]", label="broken")
    assert not result.ok and result.line == 4
    assert result.error == "IndexError: list index out of range at line 4"
    assert "b" not in box.names and box.finish("value", {"name": "a"}) == 1
    # documented limit: mutations of objects that existed before the section are not undone
    assert box.finish("value", {"name": "variables"}) == {"kept": 1, "mutated": True}


def test_output_of_a_section_comes_back(toy_session):
    r = toy_session.run("print('cheapest', min(Hotels.prices('Alpha')))\nprint(Hotels)", label="p")
    assert r.stdout == "cheapest 70\n<Hotels: 3 rows>\n" and r.dropped_chars == 0


def test_a_finisher_that_finds_the_sections_work_unusable_is_one_line_and_keeps_the_session(toy_session):
    box = toy_session
    with pytest.raises(FinishError, match="finisher 'unusable' failed: GeneratedCodeError: the sections made no solver"):
        box.finish("unusable")
    assert box.alive and box.run("s = Solver()").ok and box.finish("unusable") == "usable"


def test_a_finisher_that_fails_itself_is_a_bug_with_the_childs_traceback(toy_session):
    """A finisher is trusted code (the solver, an encoder): its failure is tripsmt's bug, an internal
    error, never mistaken for a failure of the generated code (a FinishError, exit 5)."""
    box = toy_session
    with pytest.raises(FinisherBug, match="finisher 'boom' failed: ValueError: boom") as err:
        box.finish("boom")
    assert not isinstance(err.value, (FinishError, SandboxError))
    cause = str(err.value.__cause__)
    assert "Traceback in the sandbox process" in cause and "toy.py" in cause
    assert 'raise ValueError("boom")' in cause  # the source line, read by the parent
    assert cause.rstrip().endswith("ValueError: boom")
    with pytest.raises(FinisherBug, match="not JSON serializable"):
        box.finish("not_json")
    with pytest.raises(FinisherBug, match="no finisher named 'nope' .there are: boom, crash"):
        box.finish("nope")
    with pytest.raises(FinisherBug, match="KeyError: 's'"):
        box.finish("solve")  # no solver defined yet
    assert box.alive and box.run("ok = True").ok


def test_sections_cannot_call_finishers(toy_session):
    with pytest.raises(CodeRejected, match="name 'probe' is not defined"):
        toy_session.run("probe({})")
    assert "probe" not in toy_session.names and "probe" in toy_session.finishers


def test_the_child_is_isolated_and_limited(toy_session):
    box = toy_session
    info = box.finish("probe")
    assert info["pid"] == box.pid == info["pgid"] == info["sid"]  # its own session and group
    assert info["cwd"] == box.workdir and os.listdir(box.workdir) == []
    assert set(info["env"]) == {"PATH", "LANG", "LC_ALL", "HOME", "TMPDIR", "PYTHONHASHSEED",
                                "PYTHONDONTWRITEBYTECODE"}
    limits = info["limits"]
    assert limits["RLIMIT_FSIZE"] == [0, 0] and limits["RLIMIT_CORE"] == [0, 0]
    assert limits["RLIMIT_AS"] == [box.limits.memory_mb << 20] * 2
    assert limits["RLIMIT_NOFILE"][0] <= 16
    assert limits["RLIMIT_CPU"][0] > 0
    assert box.applied_limits["RLIMIT_NOFILE"] == limits["RLIMIT_NOFILE"][0]
    # even trusted code in the child can open nothing: no file, no socket
    assert box.finish("try_open", {"path": "/etc/hostname"}) == "OSError: Too many open files"
    assert box.finish("try_open", {"path": "written.txt", "mode": "w"}) == "OSError: Too many open files"
    # the system-call filter refuses socket() before the descriptor limit is reached
    refused = "PermissionError: Operation not permitted" if box.walls["syscall_filter"]["stands"] \
        else "OSError: Too many open files"
    assert box.finish("try_socket") == refused
    assert os.listdir(box.workdir) == []


def test_forked_processes_die_with_the_session():
    """Nothing in a section can reach fork, and the system-call filter refuses it even to trusted
    code; what the group holds (the child and its watcher, or forks where no filter stands) dies
    when the session closes."""
    box = SandboxSession(TOY, {})
    with box:
        out = box.finish("fork_many", {"n": 3})
        if box.walls["syscall_filter"]["stands"]:
            assert out == {"forked": [], "error": "PermissionError: Operation not permitted"}
        members = group_members(box.pid)
        assert box.pid in members and len(members) == 2 + len(out["forked"])  # the child, its watcher
    assert_nothing_left(box)
    assert all(not alive(pid) for pid in members)


def alive(pid: int) -> bool:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def _python_for_nobody() -> str | None:
    """An interpreter of this version that the user nobody can run and start again (the venv's may
    resolve into root's home)."""
    probe = ("import subprocess, sys\n"
             f"assert sys.version_info[:2] == {tuple(sys.version_info[:2])}\n"
             "subprocess.run([sys.executable, '-c', 'pass'], check=True)\n")
    for exe in (sys.executable, "/usr/bin/python3", "/usr/local/bin/python3"):
        ok = Path(exe).exists() and subprocess.run(NOBODY + [exe, "-c", probe], capture_output=True,
                                                   check=False).returncode == 0
        if ok:
            return exe
    return None


NOBODY = ["setpriv", "--reuid=65534", "--regid=65534", "--clear-groups"]


@pytest.mark.skipif(os.geteuid() != 0 or not shutil.which("setpriv"), reason="needs root and setpriv")
def test_an_ordinary_users_child_stands_behind_the_same_walls():
    """Run as nobody: the network namespace comes in a user namespace of its own, Landlock and the
    filter need no privilege; RLIMIT_NPROC counts nobody's tasks, and fork is refused anyway."""
    exe = _python_for_nobody()
    if exe is None:
        pytest.skip("no Python of this version that the user nobody can run")
    site_dirs = [p for p in sys.path if p.endswith("site-packages")]
    where = Path(tempfile.mkdtemp(prefix="tripsmt-nproc-"))  # pytest's tmp_path is root's alone
    os.chmod(where, 0o755)
    script = where / "nproc.py"
    script.write_text(
        "import json, site, sys\n"
        f"for d in {site_dirs!r}:\n"
        "    site.addsitedir(d)\n"
        f"sys.path.insert(0, {str(ROOT)!r})\n"
        "from tripsmt.planner.sandbox import SandboxLimits, SandboxSession\n"
        f"with SandboxSession({TOY!r}, {{}}, limits=SandboxLimits(max_processes=2)) as box:\n"
        "    out = box.finish('fork_many', {'n': 10})\n"
        "    out.update(walls=box.walls, limits=box.applied_limits, probe=box.finish('probe'))\n"
        "print(json.dumps(out))\n"
    )
    try:
        done = subprocess.run(NOBODY + [exe, str(script)], capture_output=True, text=True, timeout=120,
                              cwd="/", check=False)
    finally:
        shutil.rmtree(where, ignore_errors=True)
    assert done.returncode == 0, done.stderr
    out = json.loads(done.stdout)
    walls = out["walls"]
    for name in ("network", "unprivileged_user", "no_new_privileges", "filesystem", "syscall_filter"):
        assert walls[name]["stands"], (name, walls[name])
    assert "user namespace" in walls["network"]["how"] and "not root: uid 65534" in walls["unprivileged_user"]["how"]
    assert out["limits"]["RLIMIT_NPROC"] >= 3 and out["probe"]["limits"]["RLIMIT_NPROC"][0] == out["limits"]["RLIMIT_NPROC"]
    assert out["forked"] == [] and out["error"] == "PermissionError: Operation not permitted"


def test_start_reports_its_time_and_a_round_trip_is_quick():
    began = time.perf_counter()
    with SandboxSession(TOY, {}) as box:
        assert box.start_seconds is not None and box.start_seconds > 0
        assert set(box.child_seconds) == {"imports", "factory", "walls"}
        t = time.perf_counter()
        assert box.run("n = len(cities)").ok and box.finish("value", {"name": "n"}) == 2
        round_trip = time.perf_counter() - t
    # not a benchmark (the machine is shared): only that nothing waits on a timeout
    assert round_trip < box.limits.wall_seconds and time.perf_counter() - began < 30


@pytest.mark.parametrize("factory, message", [
    ("no_such_module_xyz:make", "could not start: ModuleNotFoundError: No module named 'no_such_module_xyz'"),
    ("tests.sandbox.toy:missing", "could not start: AttributeError"),
    ("tests.sandbox.toy", "could not start: ValueError: factory 'tests.sandbox.toy' is not 'module:function'"),
    ("tests.sandbox.toy:boom", "could not start: ValueError: boom"),
])
def test_a_bad_factory_is_one_clear_error(factory, message):
    box = SandboxSession(factory, {})
    with pytest.raises(SandboxError) as err:
        box.start()
    assert message in str(err.value) and "\n" not in str(err.value)
    assert_nothing_left(box)  # already, without close()
    box.close()
    with pytest.raises(RuntimeError, match="starts once"):
        box.start()


def test_an_interpreter_that_cannot_start_is_one_clear_error(monkeypatch):
    before = set(Path(tempfile.gettempdir()).glob("tripsmt-sandbox-*"))
    monkeypatch.setattr(sys, "executable", "/nonexistent/python3")
    box = SandboxSession(TOY, {})
    with pytest.raises(SandboxError, match="could not start the sandbox process: FileNotFoundError"):
        box.start()
    assert set(Path(tempfile.gettempdir()).glob("tripsmt-sandbox-*")) == before
    assert not box.alive
    box.close()


def test_exceptions_in_the_with_block_still_clean_up():
    box = SandboxSession(TOY, {})
    with pytest.raises(RuntimeError), box:
        box.run("x = 1")
        raise RuntimeError("caller failed")
    assert_nothing_left(box)
    box.close()  # closing twice is harmless
    with pytest.raises(SandboxError, match="has ended"):
        box.run("x = 2")


def test_a_forgotten_session_is_cleaned_up_by_the_garbage_collector():
    box = SandboxSession(TOY, {}).start()
    pid, workdir = box.pid, box.workdir
    del box
    gc.collect()
    for _ in range(100):
        if not Path(f"/proc/{pid}").exists():
            break
        time.sleep(0.05)
    assert not Path(f"/proc/{pid}").exists() and not Path(workdir).exists()


CALLER = """
import json, sys
sys.path.insert(0, {root!r})
from tripsmt.planner.sandbox import SandboxLimits, SandboxSession
box = SandboxSession({toy!r}, {{}}, limits=SandboxLimits(cpu_seconds=120, wall_seconds=300)).start()
print(json.dumps({{"pid": box.pid, "workdir": box.workdir}}), flush=True)
box.run("for i in range(10 ** 12):\\n    pass\\n", label="spin")
"""


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGKILL], ids=["SIGTERM", "SIGKILL"])
def test_the_child_dies_with_a_library_caller_that_is_killed_and_its_folder_goes(sig):
    """A caller killed while a section spins runs no finalizer: the child must die by itself
    (PR_SET_PDEATHSIG) and its watcher remove the work folder, not wait for the CPU limit."""
    caller = subprocess.Popen([sys.executable, "-c", CALLER.format(root=str(ROOT), toy=TOY)],
                              stdout=subprocess.PIPE, text=True, start_new_session=True)
    try:
        started = json.loads(caller.stdout.readline())
        pid, workdir = started["pid"], started["workdir"]
        time.sleep(0.5)  # the section is spinning
        assert alive(pid) and Path(workdir).is_dir()
        caller.send_signal(sig)
        caller.wait(timeout=30)
        for _ in range(200):
            if not alive(pid) and not group_members(pid) and not Path(workdir).exists():
                break
            time.sleep(0.05)
        assert not alive(pid), "the child outlived its caller"
        assert group_members(pid) == [], "the child's group outlived its caller"
        assert not Path(workdir).exists(), "the work folder outlived the caller"
    finally:
        if caller.poll() is None:
            caller.kill()
            caller.wait()


def test_limits_are_validated():
    with pytest.raises(ValueError, match="cpu_seconds must be a positive number"):
        SandboxLimits(cpu_seconds=0)
    with pytest.raises(ValueError, match="memory_mb"):
        SandboxLimits(memory_mb=-1)
    assert SandboxLimits(max_processes=0).max_processes == 0
    d = SandboxLimits()
    assert (d.cpu_seconds, d.wall_seconds, d.memory_mb, d.output_chars) == (30, 60, 2048, 20_000)


def test_run_results_render_for_rich():
    console = Console(record=True, width=100)
    console.print(RunResult(ok=False, label="flights", error="NameError: name 'x' is not defined at line 3"))
    console.print(RunResult(ok=True, label="budget", seconds=0.012))
    text = console.export_text()
    assert "failed flights: NameError: name 'x' is not defined at line 3" in text
    assert "ok budget (0.012 s)" in text


def test_travel_program_runs_section_by_section_on_the_section_api(tiny_db):
    """The reference program of a tiny trip, one section a run, in one session of the travel
    domain's own factory; the trusted ``solve`` finisher finds the plan."""
    from tripsmt.planner.spec import TripSpec
    from tripsmt.planner.travel.domain import TravelDomain

    domain = TravelDomain(tiny_db)
    spec = TripSpec.from_dict({"org": "Alpha", "dest": "Beta", "days": 3, "visiting_city_number": 1,
                               "date": ["2022-03-01", "2022-03-02", "2022-03-03"], "people_number": 1,
                               "budget": 350, "local_constraint": {"transportation": "flight"}})
    with SandboxSession(domain.namespace, domain.namespace_args(spec)) as box:
        for section in domain.sections(spec):
            assert box.finish("begin", {"section": section.name}) == {"ok": True}
            result = box.run(section.reference_code, label=section.name)
            assert result.ok, (section.name, result.error)
            ended = box.finish("end", {"section": section.name})  # ok, and what the section's calls did
            assert ended["ok"] is True and isinstance(ended["effect"], dict)
        out = box.finish("solve", {"timeout": 30})
    assert out["status"] == "sat"
    assert [d["transportation"].split(",")[0] for d in out["plan"] if d["transportation"] != "-"] == [
        "Flight Number: F002", "Flight Number: F003"]
    assert_nothing_left(box)


def test_the_parent_side_does_not_import_z3():
    code = ("import sys, tripsmt.planner.sandbox as s\n"
            "s.SandboxSession, s.check_code, s.CodeRejected\n"
            "assert set(s.__all__) == set(s._WHERE)\n"
            "assert 'z3' not in sys.modules, 'z3 imported'\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=False)
    assert done.returncode == 0, done.stderr

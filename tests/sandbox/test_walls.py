"""Each operating-system wall alone stops what it must, shown by raw Python that no guard checked.

``behind(walls, code)`` runs ``code`` in a fresh process through the test-only entry point
``tests/sandbox/raw_walls.py``: the child's own :func:`~tripsmt.planner.sandbox.walls.apply_walls`
with only ``walls``, then ``exec`` - no allow-list, no guarded attributes, no rlimits. Every test
runs the same code twice: behind no wall (the control: the write, the socket, the privileged call
succeed, so the test can fail) and behind the one wall (the OS refuses them).

A wall this machine lacks is a skip with the reason, except under ``CI=true`` (CI's machines have
them all: Linux 6, root, Landlock, namespaces).
"""

from __future__ import annotations

import json
import os
import shutil
import socket
import stat
import subprocess
import sys
import tempfile
import threading
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
CANARY = Path("/tmp/tripsmt-walls-canary")
DENIED = "PermissionError: Operation not permitted"

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="the OS walls are Linux's")


def behind(walls: list[str], code: str, **context) -> dict:
    """Run raw ``code`` behind ``walls`` in a fresh process and work folder; its result and the walls' state."""
    workdir = tempfile.mkdtemp(prefix="tripsmt-raw-walls-")
    env = {"PATH": os.defpath, "LANG": "C.UTF-8", "PYTHONPATH": str(ROOT), "PYTHONDONTWRITEBYTECODE": "1"}
    try:
        done = subprocess.run([sys.executable, "-m", "tests.sandbox.raw_walls"], cwd=workdir, env=env,
                              input=json.dumps({"walls": walls, "code": code, "context": context}) + "\n",
                              capture_output=True, text=True, timeout=120, check=False)  # setsid must be possible
    finally:
        shutil.rmtree(workdir, ignore_errors=True)
    assert done.returncode == 0, done.stderr
    out = json.loads(done.stdout)
    for name in walls:
        if not out["walls"][name]["stands"]:
            if os.environ.get("CI") == "true":
                pytest.fail(f"the {name} wall does not stand on CI: {out['walls'][name]['reason']}")
            pytest.skip(f"the {name} wall does not stand here: {out['walls'][name]['reason']}")
    return out["result"]


@pytest.fixture(autouse=True)
def no_canary():
    for path in (CANARY, CANARY.with_suffix(".d")):
        if path.is_dir():
            path.rmdir()
        elif path.exists():
            path.unlink()
    yield
    for path in (CANARY, CANARY.with_suffix(".d")):
        if path.is_dir():
            path.rmdir()
        elif path.exists():
            path.unlink()


# --- filesystem: Landlock ------------------------------------------------------------------

FILES = """
canary = context_canary
result["write outside"] = attempt(lambda: open(canary, "w").write("escaped"))
result["make a folder outside"] = attempt(lambda: os.mkdir(canary + ".d"))
result["read outside"] = attempt(lambda: open("/etc/hostname").read())
result["run a program"] = attempt(lambda: subprocess.run(["/bin/true"], check=True))
result["write in the work folder"] = attempt(lambda: open("mine.txt", "w").write("allowed"))
"""


def test_the_filesystem_wall_alone_stops_writes_reads_and_programs_outside_the_work_folder():
    control = behind([], FILES, context_canary=str(CANARY))
    assert set(control.values()) == {"ok"}, control
    assert CANARY.read_text() == "escaped"
    CANARY.unlink()
    CANARY.with_suffix(".d").rmdir()

    walled = behind(["filesystem"], FILES, context_canary=str(CANARY))
    assert walled == {"write outside": "PermissionError: Permission denied",
                      "make a folder outside": "PermissionError: Permission denied",
                      "read outside": "PermissionError: Permission denied",
                      "run a program": "PermissionError: Permission denied",
                      "write in the work folder": "ok"}
    assert not CANARY.exists() and not CANARY.with_suffix(".d").exists()


# --- network: a network namespace ----------------------------------------------------------

CONNECT = """
import socket
def connect():
    socket.create_connection(("127.0.0.1", context_port), timeout=10).close()
result["connect to a listener on this machine"] = attempt(connect)
"""


@pytest.fixture
def listener():
    """A TCP listener on 127.0.0.1 that counts the connections it accepts."""
    server = socket.create_server(("127.0.0.1", 0))
    accepted: list = []

    def serve():
        while True:
            try:
                conn, _ = server.accept()
            except OSError:
                return
            accepted.append(conn)
            conn.close()

    thread = threading.Thread(target=serve, daemon=True)
    thread.start()
    yield server.getsockname()[1], accepted
    server.close()
    thread.join(timeout=5)


def test_the_network_wall_alone_stops_a_connection(listener):
    port, accepted = listener
    assert behind([], CONNECT, context_port=port) == {"connect to a listener on this machine": "ok"}
    assert len(accepted) == 1
    walled = behind(["network"], CONNECT, context_port=port)
    assert walled == {"connect to a listener on this machine": "OSError: Network is unreachable"}
    assert len(accepted) == 1  # nothing arrived


# --- unprivileged user ----------------------------------------------------------------------

PRIVILEGED = """
import os
result["setuid(0)"] = attempt(lambda: os.setuid(0))
open("mine", "w").close()
result["chown to root"] = attempt(lambda: os.chown("mine", 0, 0))
result["read /etc/shadow"] = attempt(lambda: open("/etc/shadow").read())
os.mkdir("m")
def mount_tmpfs():
    c_call("unshare", 0x00020000)  # a mount namespace of its own, so the control mounts nothing outside
    c_call("mount", None, b"/", None, 0x4000 | 0x40000, None)  # MS_REC | MS_PRIVATE
    c_call("mount", b"none", os.path.abspath("m").encode(), b"tmpfs", 0, None)
result["mount"] = attempt(mount_tmpfs)
"""


@pytest.mark.skipif(os.geteuid() != 0, reason="the control needs root")
def test_the_unprivileged_user_wall_alone_stops_privileged_calls():
    assert set(behind([], PRIVILEGED).values()) == {"ok"}
    walled = behind(["unprivileged_user"], PRIVILEGED)
    assert walled == {"setuid(0)": DENIED, "chown to root": DENIED,
                      "read /etc/shadow": "PermissionError: Permission denied", "mount": DENIED}


# --- no new privileges ----------------------------------------------------------------------

SET_UID_PROGRAM = """
done = subprocess.run([context_program, "-u"], capture_output=True, text=True, check=True)
result["effective uid of a set-uid-root program"] = done.stdout.strip()
result["own uid"] = str(os.getuid())
"""


@pytest.fixture
def set_uid_root_id():
    """A set-uid-root copy of id(1): run by anyone, it runs as root unless no_new_privs holds."""
    where = Path(tempfile.mkdtemp(prefix="tripsmt-suid-"))
    os.chmod(where, 0o755)
    program = where / "id"
    shutil.copy("/usr/bin/id", program)
    os.chown(program, 0, 0)
    os.chmod(program, 0o4755)
    assert program.stat().st_mode & stat.S_ISUID
    yield str(program)
    shutil.rmtree(where)


@pytest.mark.skipif(os.geteuid() != 0 or not Path("/usr/bin/id").exists(), reason="needs root and /usr/bin/id")
def test_no_new_privileges_stops_a_set_uid_program_from_making_the_child_root_again(set_uid_root_id):
    control = behind(["unprivileged_user"], SET_UID_PROGRAM, context_program=set_uid_root_id)
    if control["effective uid of a set-uid-root program"] != "0":
        pytest.skip("set-uid programs take no effect here (a nosuid /tmp?)")
    assert control["own uid"] != "0"  # the control: an ordinary user became root again
    walled = behind(["unprivileged_user", "no_new_privileges"], SET_UID_PROGRAM, context_program=set_uid_root_id)
    assert walled["effective uid of a set-uid-root program"] == walled["own uid"] != "0"


# --- system-call filter ----------------------------------------------------------------------

CALLS = """
import os, socket
result["socket"] = attempt(lambda: socket.socket(socket.AF_INET, socket.SOCK_STREAM).close())
result["unix socket pair"] = attempt(lambda: [s.close() for s in socket.socketpair()])
def fork():
    pid = os.fork()
    if pid == 0:
        os._exit(0)
    os.waitpid(pid, 0)
result["fork"] = attempt(fork)
result["run a program"] = attempt(lambda: subprocess.run(["/bin/true"], check=True))
result["setuid(0)"] = attempt(lambda: os.setuid(0))
open("mine", "w").close()
result["chown"] = attempt(lambda: os.chown("mine", os.getuid(), os.getgid()))
result["new namespace"] = attempt(lambda: c_call("unshare", 0x00020000))
result["leave the process group"] = attempt(os.setsid)
import threading
t = threading.Thread(target=lambda: None)
t.start()
t.join()
result["a thread"] = "ok"
"""


def test_the_system_call_filter_alone_stops_sockets_processes_and_privileged_calls():
    control = behind([], CALLS)
    assert set(control.values()) == {"ok"}, control
    walled = behind(["syscall_filter"], CALLS)
    assert walled == {"socket": DENIED, "unix socket pair": DENIED, "fork": DENIED, "run a program": DENIED,
                      "setuid(0)": DENIED, "chown": DENIED, "new namespace": DENIED,
                      "leave the process group": DENIED, "a thread": "ok"}


# --- all of them, as the child has them ------------------------------------------------------

def test_every_wall_stands_on_this_kind_of_machine():
    """What CI's machines (Linux 6, root, Landlock, namespaces) must give the child."""
    state = behind_all()["walls"]
    for name in ("network", "filesystem", "unprivileged_user", "no_new_privileges", "syscall_filter"):
        if not state[name]["stands"] and os.environ.get("CI") != "true":
            pytest.skip(f"{name}: {state[name]['reason']}")
        assert state[name]["stands"], (name, state[name])


def behind_all(code: str = "", machine: str | None = None) -> dict:
    workdir = tempfile.mkdtemp(prefix="tripsmt-raw-walls-")
    env = {"PATH": os.defpath, "PYTHONPATH": str(ROOT)}
    try:
        done = subprocess.run([sys.executable, "-m", "tests.sandbox.raw_walls"], cwd=workdir, env=env,
                              input=json.dumps({"walls": None, "code": code, "machine": machine}) + "\n",
                              capture_output=True, text=True, timeout=120, start_new_session=True, check=True)
    finally:
        shutil.rmtree(workdir, ignore_errors=True)
    return json.loads(done.stdout)


def test_a_machine_without_some_walls_gets_the_others_and_a_clear_note():
    """Elsewhere (here: an architecture whose system-call numbers the filter and Landlock do not
    know) the walls that cannot stand say why, and the rest still go up."""
    out = behind_all(CONNECT.replace("context_port", "9"), machine="armv7l")
    walls = out["walls"]
    assert walls["syscall_filter"] == {"stands": False, "how": None, "reason":
                                       "the system-call filter knows the system-call numbers of x86_64 only, not of armv7l"}
    assert walls["filesystem"]["stands"] is False and "armv7l" in walls["filesystem"]["reason"]
    if os.geteuid() == 0:
        assert walls["network"]["stands"] and walls["unprivileged_user"]["stands"]
        assert out["result"] == {"connect to a listener on this machine": "OSError: Network is unreachable"}

"""Fixtures for the sandbox tests: the toy factory, and checks that nothing is left behind."""

from __future__ import annotations

import os
import time
from pathlib import Path

import pytest
from tripsmt.planner.sandbox import SandboxLimits, SandboxSession

TOY = "tests.sandbox.toy:make_namespace"
#: every hostile program that tries to write a file aims here
CANARY = Path("/tmp/tripsmt-sandbox-canary")


def group_members(pgid: int) -> list[int]:
    """Live processes whose process group is ``pgid`` (read from /proc, no psutil).

    Zombies do not count: a killed grandchild is reparented to init, which reaps it in its time.
    """
    out = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            stat = Path(f"/proc/{entry}/stat").read_text()
        except OSError:
            continue
        fields = stat.rsplit(")", 1)[1].split()  # after "pid (comm)": state ppid pgrp ...
        if int(fields[2]) == pgid and fields[0] != "Z":
            out.append(int(entry))
    return out


def sandbox_children() -> dict[int, int]:
    """pid -> resident kB of this process's live sandbox children (read from /proc)."""
    out = {}
    for entry in os.listdir("/proc"):
        try:
            stat = Path(f"/proc/{entry}/stat").read_text()
            cmdline = Path(f"/proc/{entry}/cmdline").read_bytes()
            status = Path(f"/proc/{entry}/status").read_text()
        except (OSError, ValueError):
            continue
        fields = stat.rsplit(")", 1)[1].split()  # state ppid ...
        if int(fields[1]) == os.getpid() and fields[0] != "Z" and b"sandbox.child" in cmdline:
            out[int(entry)] = int(next((line.split()[1] for line in status.splitlines()
                                        if line.startswith("VmRSS")), 0))
    return out


def assert_nothing_left(box: SandboxSession) -> None:
    """The child is reaped, its process group is empty, its directory is gone, no canary file."""
    pid = box.pid
    assert pid is not None
    with pytest.raises(ChildProcessError):
        os.waitpid(pid, os.WNOHANG)  # already reaped by the session
    assert not Path(f"/proc/{pid}").exists()
    for _ in range(100):  # SIGKILL is sent; a killed grandchild may take a moment to die
        if not group_members(pid):
            break
        time.sleep(0.02)
    assert group_members(pid) == []
    assert box.workdir is not None and not Path(box.workdir).exists()
    assert not CANARY.exists()


@pytest.fixture
def toy_session():
    """A fresh toy session per test, checked for leftovers afterwards."""
    box = SandboxSession(TOY, {}, limits=SandboxLimits(cpu_seconds=10, wall_seconds=20))
    with box:
        yield box
    assert_nothing_left(box)


@pytest.fixture(scope="module")
def shared_toy_session():
    """One toy session for a module's tests that must not kill it."""
    box = SandboxSession(TOY, {}, limits=SandboxLimits(cpu_seconds=10, wall_seconds=20))
    with box:
        yield box
    assert_nothing_left(box)


@pytest.fixture(autouse=True)
def no_canary():
    if CANARY.exists():
        CANARY.unlink()
    yield
    assert not CANARY.exists(), "a sandboxed program wrote the canary file"

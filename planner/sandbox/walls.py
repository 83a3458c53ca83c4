"""The operating system's walls around the code child, behind the Python guard.

The child process (:mod:`tripsmt.planner.sandbox.child`) puts them up after its trusted start
(imports, libz3, the factory: everything it will ever open is open) and before any generated code
runs; each is detected as it goes up, used where the machine has it, and reported (the ``ready``
reply, ``SandboxSession.walls``, ``tripsmt doctor``, ``tripsmt plan --explain``):

* **network** - a new, empty network namespace (as root; otherwise inside a new user namespace):
  no interface but a loopback that is down, so nothing can be reached;
* **unprivileged user** - started as root, the child becomes a user of its own (uid and gid
  :data:`UID_BASE` + its pid, no groups, no capabilities), owning only its work folder;
* **no new privileges** - ``PR_SET_NO_NEW_PRIVS``: nothing it runs can gain privileges (set-uid
  programs, file capabilities); also what lets an unprivileged process confine itself;
* **filesystem** - Landlock: no file opened, made or removed outside the work folder, no program
  run (and, by ABI, no TCP bind/connect, no signals out);
* **system-call filter** - seccomp: sockets, ptrace, mounts, namespaces, new processes and
  programs, identity changes and kernel interfaces fail with EPERM;
* **dies with its parent** - ``PR_SET_PDEATHSIG`` (SIGKILL) and a watcher process that, when the
  parent is gone, kills the child's process group and removes its work folder.

The order matters: namespaces while still root, then the drop to the child's own user (which
clears the parent-death signal, so it is set again), then no_new_privs, which Landlock and seccomp
need once the capabilities are gone. The Python guard and the resource limits are the child's
(:mod:`.guard`, :func:`~tripsmt.planner.sandbox.child.apply_limits`); :func:`apply_walls` is
the OS part alone, so a test can prove each wall by running raw code behind it.
"""

from __future__ import annotations

import os
import shutil
import signal
from collections.abc import Collection
from typing import Any

from tripsmt.planner.sandbox import linux

#: the walls in the order they are reported; the OS ones in the order they go up
WALLS = ("python_guard", "network", "unprivileged_user", "no_new_privileges", "filesystem", "syscall_filter",
         "resource_limits", "dies_with_parent")
#: the walls :func:`apply_walls` puts up
OS_WALLS = ("network", "unprivileged_user", "no_new_privileges", "filesystem", "syscall_filter")
#: uid and gid of a child started as root: this + its pid (unique among live processes, owning
#: nothing; above the ranges systems hand out to users and containers)
UID_BASE = 2_000_000_000
#: the user a child becomes when the uid above is not mapped (a user namespace with few uids)
NOBODY = 65534

Walls = dict[str, dict[str, Any]]


def stands(how: str) -> dict[str, Any]:
    return {"stands": True, "how": how, "reason": None}


def down(reason: str) -> dict[str, Any]:
    return {"stands": False, "how": None, "reason": reason}


def _why(exc: BaseException) -> str:
    return exc.strerror if isinstance(exc, OSError) and exc.strerror else str(exc)


# --- dying with the parent ------------------------------------------------------------------

def die_with_parent(parent_pid: int) -> None:
    """SIGKILL this process when the thread that started it ends; exit now if it already has."""
    if linux.LINUX:
        linux.prctl(linux.PR_SET_PDEATHSIG, signal.SIGKILL)
    if os.getppid() != parent_pid:
        os._exit(1)


def parent_death() -> dict[str, Any]:
    """What the ``dies_with_parent`` wall is here (after :func:`die_with_parent` and :func:`start_watcher`)."""
    how = "a watcher kills its process group and removes its work folder when its parent ends"
    return stands(f"SIGKILL when its parent ends (PR_SET_PDEATHSIG); {how}" if linux.LINUX else how.capitalize())


def start_watcher(watch_fd: int, workdir: str) -> int:
    """Fork a watcher that waits for end of file on ``watch_fd`` (whose write end only the parent
    holds: it closes when the parent ends, however it ends), then kills this process's group and
    removes ``workdir``. Returns its pid. The parent's own clean-up kills it with the group."""
    child = os.getpid()
    pid = os.fork()
    if pid:
        os.close(watch_fd)
        return pid
    try:  # the watcher: trusted, unconfined, holding nothing of the child's but this descriptor
        null = os.open(os.devnull, os.O_RDWR)
        for fd in (0, 1, 2):
            os.dup2(null, fd)  # the child's pipes must reach end of file when the child dies
        os.closerange(3, watch_fd)
        os.closerange(watch_fd + 1, 1 << 16)
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        while os.read(watch_fd, 1):
            pass
        if os.getppid() == child:  # still alive (and its pid not anyone else's): stop it first
            os.kill(child, signal.SIGKILL)
        shutil.rmtree(workdir, ignore_errors=True)
        os.killpg(child, signal.SIGKILL)  # stragglers of the group, and this watcher
    finally:
        os._exit(0)


# --- the OS walls ---------------------------------------------------------------------------

def child_uid() -> int | None:
    """The uid (= gid) a child started as root becomes: its own, or nobody when that uid is not
    mapped in this user namespace; None when it is not root (it stays who it is)."""
    if not linux.LINUX or os.geteuid() != 0:
        return None
    wanted = UID_BASE + os.getpid()
    try:
        with open("/proc/self/uid_map") as fh:
            ranges = [tuple(map(int, line.split())) for line in fh if line.strip()]
    except OSError:
        return wanted
    mapped = lambda uid: any(inside <= uid < inside + count for inside, _, count in ranges)  # noqa: E731
    return wanted if mapped(wanted) else NOBODY


def _network(state: Walls, root: bool) -> None:
    before = os.stat("/proc/self/ns/net").st_ino
    try:
        if root:
            linux.unshare(linux.CLONE_NEWNET)
            how = "a new network namespace: no interface but a loopback that is down"
        else:
            uid, gid = os.getuid(), os.getgid()
            linux.unshare(linux.CLONE_NEWUSER | linux.CLONE_NEWNET)
            for name, text in (("setgroups", "deny"), ("uid_map", f"{uid} {uid} 1"), ("gid_map", f"{gid} {gid} 1")):
                with open(f"/proc/self/{name}", "w") as fh:
                    fh.write(text)
            linux.drop_capabilities()  # the capabilities a new user namespace grants its creator
            how = "a new network namespace (in a user namespace of its own): no interface but a loopback that is down"
    except OSError as exc:
        state["network"] = down(f"no new network namespace ({_why(exc)})")
        return
    if os.stat("/proc/self/ns/net").st_ino == before:  # pragma: no cover - the kernel said yes
        state["network"] = down("unshare succeeded but the network namespace did not change")
        return
    state["network"] = stands(how)


def _unprivileged(state: Walls, workdir: str, parent_pid: int, uid: int | None) -> None:
    if uid is None:
        caps = linux.effective_capabilities()
        if caps:
            state["unprivileged_user"] = down(f"uid {os.getuid()} holds capabilities ({caps:#x})")
        else:
            state["unprivileged_user"] = stands(f"not root: uid {os.getuid()}, no capabilities")
        return
    try:
        os.chown(workdir, uid, uid)  # the work folder is the one place it owns
        owns = "owns only its work folder"
    except OSError as exc:  # a file system without owners: the child writes nothing anyway
        owns = f"its work folder stays root's ({_why(exc)})"
    try:
        os.setgroups([])
        os.setresgid(uid, uid, uid)
        os.setresuid(uid, uid, uid)
    except OSError as exc:
        state["unprivileged_user"] = down(f"cannot leave root ({_why(exc)})")
        return
    die_with_parent(parent_pid)  # a change of user clears the parent-death signal
    caps = linux.effective_capabilities()
    if os.getresuid() != (uid, uid, uid) or caps:  # pragma: no cover - the kernel said yes
        state["unprivileged_user"] = down(f"still uid {os.getresuid()} with capabilities {caps:#x}")
        return
    state["unprivileged_user"] = stands(f"uid and gid {uid}, no groups, no capabilities; {owns}")


def _no_new_privileges(state: Walls) -> None:
    try:
        linux.prctl(linux.PR_SET_NO_NEW_PRIVS, 1)
        ok = linux.prctl(linux.PR_GET_NO_NEW_PRIVS) == 1
    except OSError as exc:
        state["no_new_privileges"] = down(_why(exc))
        return
    state["no_new_privileges"] = (stands("PR_SET_NO_NEW_PRIVS: no set-uid program or file capability takes effect")
                                  if ok else down("PR_GET_NO_NEW_PRIVS reads 0"))


def _filesystem(state: Walls, folder: int) -> None:
    try:
        what = linux.landlock_confine(folder)
    except OSError as exc:
        reason = {38: "the kernel has no Landlock", 95: "Landlock is disabled (not in the kernel's lsm= list)"}
        known = linux.MACHINE in linux.LANDLOCK_MACHINES
        state["filesystem"] = down(reason.get(exc.errno, f"Landlock: {_why(exc)}") if known else _why(exc))
        return
    state["filesystem"] = stands(f"{what[0]}: refuses " + "; ".join(what[1:]))


def _syscall_filter(state: Walls) -> None:
    try:
        what = linux.install_syscall_filter()
        ok = linux.prctl(linux.PR_GET_SECCOMP) == 2
    except OSError as exc:
        state["syscall_filter"] = down(_why(exc))
        return
    state["syscall_filter"] = (stands(f"{what[0]}: " + ", ".join(what[1:]) + " fail with EPERM")
                               if ok else down("PR_GET_SECCOMP does not read filter mode"))


def apply_walls(workdir: str, parent_pid: int, *, only: Collection[str] | None = None) -> Walls:
    """Put up the OS walls (all of :data:`OS_WALLS`, or ``only`` those) around this process, in
    their order, and say which stand. Must run single-threaded: a thread started earlier would
    stay outside the namespaces, Landlock and the filter."""
    wanted = [w for w in OS_WALLS if only is None or w in only]
    if not linux.LINUX:
        return {w: down(f"not Linux ({os.uname().sysname})") for w in wanted}
    threads = len(os.listdir("/proc/self/task"))
    if threads != 1:
        raise RuntimeError(f"{threads} threads run before the walls go up (a factory must start no thread)")
    state: Walls = {}
    uid = child_uid()
    # opened while still root: an unprivileged user may not be able to walk the path to it
    folder = os.open(workdir, os.O_PATH | os.O_DIRECTORY | os.O_CLOEXEC)
    try:
        if "network" in wanted:
            _network(state, root=os.geteuid() == 0)
        if "unprivileged_user" in wanted:
            _unprivileged(state, workdir, parent_pid, uid)
        if "no_new_privileges" in wanted:
            _no_new_privileges(state)
        if "filesystem" in wanted:
            _filesystem(state, folder)
        if "syscall_filter" in wanted:
            _syscall_filter(state)
    finally:
        os.close(folder)
    return {w: state[w] for w in wanted}



"""The sandbox's child process: trusted imports, then the walls and limits, then a command loop.

The parent (:class:`~tripsmt.planner.sandbox.session.SandboxSession`) starts
``python -s -c BOOT`` in a new session with a minimal environment and an empty working directory,
and speaks JSON lines with it: the first line (``hello``) names the factory, its arguments and the
limits; then one command a line (``run``, ``finish``, ``close``), one reply a line. Replies go to a
duplicate of the original stdout; file descriptor 1 itself is pointed at stderr, so stray output of
native code cannot corrupt the channel.

Order matters: first the child arranges to die with its parent (and forks the watcher that removes
its work folder if the parent dies first); then z3 (and its shared library), the planner and the
factory are imported and called, while files can still be opened; only then do the operating
system's walls go up (:mod:`.walls`: network namespace, its own user, no_new_privs, Landlock,
seccomp) and the rlimits apply (no new file descriptor, no file writes, capped address space and
processes, CPU time per command). After that the process cannot open a file, a socket or a
library, so nothing imported lazily would work either: modules the factory needs must be
imported by the factory.
"""

from __future__ import annotations

import json
import math
import os
import resource
import sys
import time
import traceback
from typing import Any

from tripsmt.planner.sandbox import walls
from tripsmt.planner.sandbox.policy import CodeRejected, GeneratedCodeError, check_code

#: the program the parent runs with ``python -s -c``: reads the hello line, takes the parent's
#: sys.path (and the .pth files of site directories the child's own start-up did not process,
#: such as an editable install's finder), then starts
BOOT = (
    "import json, site, sys\n"
    "hello = json.loads(sys.stdin.buffer.readline())\n"
    "own = set(sys.path)\n"
    "sys.path[:] = [p for p in hello['sys_path'] if p] + [p for p in sys.path if p and p not in hello['sys_path']]\n"
    "for d in hello['site_dirs']:\n"
    "    if d not in own:\n"
    "        site.addsitedir(d)\n"
    "sys.path_importer_cache.clear()\n"  # entries cached before a .pth added its path hook
    "from tripsmt.planner.sandbox.child import main\n"
    "main(hello)\n"
)

#: exit status of a child that ran out of memory (after telling the parent)
EXIT_MEMORY = 3
#: exit status of a child that could not start (after telling the parent)
EXIT_START = 2
#: the one line the Python guard's wall reports
GUARD = "static allow-list, guarded attribute reads, restricted builtins"
#: the longest error text a reply carries
MAX_ERROR_CHARS = 300

#: imported before the limits because trusted code imports them lazily (z3's Fraction, the printer)
PRELOAD = ("fractions", "decimal", "math", "copy", "re", "json", "z3.z3printer")


def one_line(exc: BaseException) -> str:
    """``"ValueError: bad thing"``: the exception's class and the first line of its text, capped."""
    text = str(exc).strip().splitlines()
    msg = f"{type(exc).__name__}: {text[0]}" if text and text[0] else type(exc).__name__
    return msg if len(msg) <= MAX_ERROR_CHARS else msg[: MAX_ERROR_CHARS - 1] + "…"


def _error_line(exc: BaseException, filename: str) -> int | None:
    line = None
    tb = exc.__traceback__
    while tb is not None:
        if tb.tb_frame.f_code.co_filename == filename:
            line = tb.tb_lineno
        tb = tb.tb_next
    return line


def _resolve(target: str):
    import importlib

    module, _, func = target.partition(":")
    if not module or not func:
        raise ValueError(f"factory {target!r} is not 'module:function'")
    return getattr(importlib.import_module(module), func)


def _unpack(made: Any) -> tuple[dict[str, Any], dict[str, Any]]:
    names, finishers = made
    names, finishers = dict(names), dict(finishers)
    for name in names:
        if not isinstance(name, str) or not name.isidentifier() or name.startswith("_"):
            raise ValueError(f"the factory injected the name {name!r}: names must be public identifiers")
    for name, fn in finishers.items():
        if not callable(fn):
            raise TypeError(f"finisher {name!r} is not callable")
    return names, finishers


# --- limits ------------------------------------------------------------------------------

def _user_tasks(uid: int) -> int:
    """Processes and threads of ``uid`` now (what RLIMIT_NPROC counts)."""
    count = 0
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/status") as fh:
                status = fh.read()
        except OSError:
            continue
        fields = dict(line.split(":", 1) for line in status.splitlines() if ":" in line)
        if fields.get("Uid", "").split()[:1] == [str(uid)]:
            count += int(fields.get("Threads", "1").strip() or 1)
    return count


def _close_fd_gaps() -> int:
    """Fill every free descriptor number below the highest open one with /dev/null; return the top."""
    top = max(int(fd) for fd in os.listdir("/proc/self/fd"))
    while True:
        fd = os.open(os.devnull, os.O_RDONLY)
        if fd > top:
            os.close(fd)
            return top


def _set_limit(applied: dict[str, Any], name: str, value: int) -> None:
    which = getattr(resource, name)
    _, hard = resource.getrlimit(which)
    if hard != resource.RLIM_INFINITY:
        value = min(value, hard)
    resource.setrlimit(which, (value, value))
    applied[name] = value


def apply_limits(limits: dict[str, Any]) -> dict[str, Any]:
    """The rlimits that stay for the child's life, but for the one on descriptors (see
    :func:`close_descriptors`); returns what was set. Set before the walls, whose Landlock
    confinement stops the count of the user's tasks in /proc."""
    applied: dict[str, Any] = {}
    _set_limit(applied, "RLIMIT_CORE", 0)
    _set_limit(applied, "RLIMIT_FSIZE", 0)
    _set_limit(applied, "RLIMIT_AS", int(limits["memory_mb"]) * 1024 * 1024)
    if hasattr(resource, "RLIMIT_NPROC"):
        uid = walls.child_uid()
        # a child that becomes a user of its own runs alone as that user: its own threads count
        tasks = len(os.listdir("/proc/self/task")) if uid not in (None, walls.NOBODY) \
            else _user_tasks(os.getuid() if uid is None else uid)
        _set_limit(applied, "RLIMIT_NPROC", tasks + int(limits["max_processes"]))
    return applied


def close_descriptors(top: int, applied: dict[str, Any]) -> None:
    """No new descriptor from now on: no file, socket, pipe or library (after Landlock, which
    needs two for its ruleset)."""
    _set_limit(applied, "RLIMIT_NOFILE", top + 1)


def cpu_budget(seconds: float) -> None:
    """Let the next command use ``seconds`` more CPU time; past it the kernel sends SIGXCPU."""
    usage = resource.getrusage(resource.RUSAGE_SELF)
    soft = math.ceil(usage.ru_utime + usage.ru_stime + seconds)
    _, hard = resource.getrlimit(resource.RLIMIT_CPU)
    if hard != resource.RLIM_INFINITY:
        soft = min(soft, hard)
    resource.setrlimit(resource.RLIMIT_CPU, (soft, hard))


# --- the loop ----------------------------------------------------------------------------

class _Child:
    def __init__(self, names: dict[str, Any], finishers: dict[str, Any], limits: dict[str, Any]):
        from tripsmt.planner.sandbox import guard

        self.guard = guard
        self.limits = limits
        self.buffer = guard.OutputBuffer(int(limits["output_chars"]))
        #: the factory's names: bound afresh before every run and finisher, never assignable
        self.api: dict[str, Any] = dict(names)
        self.ns: dict[str, Any] = dict(names)
        self.ns["__builtins__"] = guard.make_builtins(self.buffer)
        self.finishers = finishers

    def visible(self) -> list[str]:
        return sorted(k for k in self.ns if not k.startswith("__"))

    def run(self, cmd: dict[str, Any]) -> dict[str, Any]:
        label = str(cmd.get("label") or "section")
        before = set(self.visible())
        try:
            tree = check_code(cmd["source"], names=before, max_chars=int(self.limits["max_chars"]),
                              label=label, protected=self.api)
            filename = f"<section {label}>"
            code = compile(self.guard.rewrite(tree), filename, "exec", dont_inherit=True)
        except CodeRejected as exc:
            return {"ok": False, "rejected": True, "error": exc.reason, "line": exc.line,
                    "stdout": "", "dropped": 0, "seconds": 0.0, "names": sorted(before)}
        self.ns.update(self.api)  # whatever an earlier section did, this one starts from the API itself
        snapshot = dict(self.ns)
        start = time.perf_counter()
        error, line = None, None
        try:
            exec(code, self.ns)  # noqa: S102 - checked, rewritten, and in the limited child
        except MemoryError:
            raise
        except BaseException as exc:  # noqa: BLE001 - whatever the section or the API raised
            error, line = one_line(exc), _error_line(exc, filename)
            self.ns.clear()
            self.ns.update(snapshot)  # names bound by the failed section are forgotten
        seconds = time.perf_counter() - start
        stdout, dropped = self.buffer.take()
        return {"ok": error is None, "error": error, "line": line, "stdout": stdout,
                "dropped": dropped, "seconds": seconds, "names": self.visible()}

    def finish(self, cmd: dict[str, Any]) -> dict[str, Any]:
        name = cmd.get("name")
        fn = self.finishers.get(name)
        if fn is None:
            return {"ok": False, "bug": True, "error": f"no finisher named {name!r} (there are: "
                                          f"{', '.join(sorted(self.finishers)) or 'none'})"}
        view = {**{k: v for k, v in self.ns.items() if not k.startswith("__")}, **self.api}
        start = time.perf_counter()
        try:
            result = fn(view, **(cmd.get("args") or {}))
            reply = {"ok": True, "result": result, "seconds": time.perf_counter() - start}
            return json.loads(json.dumps(reply, allow_nan=False))  # fail here, not in send
        except MemoryError:
            raise
        except GeneratedCodeError as exc:  # the finisher says: what the sections built is unusable
            return {"ok": False, "error": one_line(exc)}
        except BaseException as exc:  # noqa: BLE001 - a bug in trusted code: the parent makes it one
            return {"ok": False, "bug": True, "error": one_line(exc), "traceback": _frames(exc)}


def _frames(exc: BaseException) -> dict[str, Any]:
    """What the parent needs to print a finisher's traceback (it reads the source lines itself:
    this process can open no file)."""
    return {"type": type(exc).__name__, "message": str(exc)[:2000],
            "frames": [[f.filename, f.lineno, f.name] for f in traceback.extract_tb(exc.__traceback__,
                                                                                     limit=50)]}


def empty_namespace(args: dict[str, Any]) -> tuple[dict[str, Any], dict[str, Any]]:
    """A factory with no names and no finishers (``tripsmt doctor`` starts the child with it)."""
    return {}, {}


def main(hello: dict[str, Any]) -> None:
    """The child's life: trusted start, limits, then commands until ``close`` or end of input."""
    channel = os.fdopen(os.dup(1), "wb", buffering=0)
    os.dup2(2, 1)
    sys.stdout = sys.stderr
    commands = sys.stdin.buffer

    def send(obj: dict[str, Any]) -> None:
        channel.write(json.dumps(obj).encode() + b"\n")

    try:
        workdir = os.getcwd()
        walls.die_with_parent(int(hello["parent_pid"]))
        walls.start_watcher(int(hello["watch_fd"]), workdir)
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
        t0 = time.perf_counter()
        import importlib

        for mod in PRELOAD:
            importlib.import_module(mod)
        import z3

        z3.main_ctx()  # loads libz3 now: after the limits no library can be opened
        t1 = time.perf_counter()
        names, finishers = _unpack(_resolve(hello["factory"])(hello.get("args") or {}))
        child = _Child(names, finishers, hello["limits"])
        t2 = time.perf_counter()
        top = _close_fd_gaps()
        applied = apply_limits(hello["limits"])
        state = walls.apply_walls(workdir, int(hello["parent_pid"]))
        close_descriptors(top, applied)
    except BaseException as exc:  # noqa: BLE001 - reported to the parent as one line
        send({"fatal": f"could not start: {one_line(exc)}"})
        os._exit(EXIT_START)
    report = {"python_guard": walls.stands(GUARD), **state,
              "resource_limits": walls.stands(", ".join(f"{k.removeprefix('RLIMIT_')} {v}" for k, v in applied.items())
                                              + "; CPU seconds per command"),
              "dies_with_parent": walls.parent_death()}
    send({"ready": True, "names": child.visible(), "api": sorted(child.api), "finishers": sorted(finishers),
          "limits": applied, "walls": {w: report[w] for w in walls.WALLS if w in report},
          "seconds": {"imports": t1 - t0, "factory": t2 - t1, "walls": time.perf_counter() - t2}})

    while True:
        line = commands.readline()
        if not line:
            os._exit(0)  # the parent went away
        try:
            cmd = json.loads(line)
            if cmd["op"] == "close":
                os._exit(0)
            cpu_budget(float(cmd.get("cpu", hello["limits"]["cpu_seconds"])))
            reply = child.run(cmd) if cmd["op"] == "run" else child.finish(cmd)
            send(reply)
        except MemoryError:
            del child  # drop what we can before trying to say so
            try:
                send({"fatal": "memory"})
            finally:
                os._exit(EXIT_MEMORY)

"""The parent's side of the sandbox: one child process holding one namespace.

>>> with SandboxSession("tests.sandbox.toy:make_namespace", {"cities": ["Alpha"]}) as box:  # doctest: +SKIP
...     box.run("n = len(cities)", label="count").ok
...     box.finish("value", {"name": "n"})
True
1
"""

from __future__ import annotations

import json
import math
import os
import select
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import weakref
from dataclasses import asdict, dataclass, field
from typing import Any

from tripsmt.planner.errors import TripsmtError
from tripsmt.planner.sandbox.child import BOOT, EXIT_MEMORY, EXIT_START
from tripsmt.planner.sandbox.policy import SANDBOX_EXIT_CODE, CodeRejected, check_code

#: the largest reply the parent accepts from the child (a plan is a few kB)
MAX_REPLY_BYTES = 32 * 1024 * 1024
#: how much of the child's stderr is kept for diagnostics
STDERR_TAIL_BYTES = 4000
#: how long a child gets to exit after "close" before its process group is killed
CLOSE_GRACE_SECONDS = 2.0


class SandboxError(TripsmtError):
    """The sandboxed process died, timed out or ran out of memory; the message says which."""

    exit_code = SANDBOX_EXIT_CODE

    def __init__(self, message: str, hint: str | None = None, *, stderr: str = ""):
        super().__init__(message, hint or "the generated code was stopped; raise the limit in "
                                          "SandboxLimits if the work is legitimate")
        #: the last lines the child wrote to stderr (native-code diagnostics), never shown as is
        self.stderr = stderr


class FinishError(SandboxError):
    """A finisher found what the generated code built unusable (it raised
    :class:`~tripsmt.planner.sandbox.policy.GeneratedCodeError`); the session lives on."""


class FinisherBug(RuntimeError):
    """Trusted code in the child failed: a finisher (the solver, an encoder) raised, returned
    something that is not JSON, or does not exist. A bug in tripsmt, not in the generated code,
    so not a :class:`TripsmtError`: the command line reports it as an internal error (exit 70),
    with the child's traceback (this exception's ``__cause__``) under ``--debug``."""


class RemoteTraceback(Exception):
    """The traceback of an exception raised in the sandbox's child, as text (a ``__cause__``)."""

    def __str__(self) -> str:
        return self.args[0]


def _remote_traceback(info: dict[str, Any]) -> RemoteTraceback:
    import traceback

    frames = traceback.StackSummary.from_list([tuple(f) + (None,) for f in info.get("frames", [])])
    text = "".join(frames.format())  # the source lines are read here: the child can open no file
    return RemoteTraceback(f"\n\nTraceback in the sandbox process (most recent call last):\n{text}"
                           f"{info.get('type', 'Exception')}: {info.get('message', '')}")


@dataclass(frozen=True)
class SandboxLimits:
    """Limits of one sandboxed session (CPU and wall clock are per ``run`` / ``finish`` call)."""

    cpu_seconds: float = 30
    wall_seconds: float = 60
    memory_mb: int = 2048
    output_chars: int = 20_000
    #: new processes or threads the child may start (RLIMIT_NPROC on top of what its user runs;
    #: root ignores it, see docs/sandbox.md)
    max_processes: int = 4
    max_chars: int = 20_000
    start_seconds: float = 30

    def __post_init__(self):
        for name, value in asdict(self).items():
            if not isinstance(value, (int, float)) or value < 0 or (value == 0 and name != "max_processes"):
                raise ValueError(f"SandboxLimits.{name} must be a positive number, not {value!r}")


@dataclass(frozen=True)
class RunResult:
    """What running one section did."""

    ok: bool
    label: str
    #: one line, e.g. ``"NameError: name 'x' is not defined at line 3"``; None when ok
    error: str | None = None
    #: the section's line where it failed (1-based), when known
    line: int | None = None
    #: what the section printed, capped at ``SandboxLimits.output_chars``
    stdout: str = ""
    #: characters of output dropped past the cap
    dropped_chars: int = 0
    #: seconds the section ran in the child
    seconds: float = 0.0
    #: names the section added to the namespace
    defined: tuple[str, ...] = field(default_factory=tuple)

    def __rich__(self) -> str:
        if self.ok:
            return f"[green]ok[/green] {self.label} ({self.seconds:.3f} s)"
        return f"[red]failed[/red] {self.label}: {self.error}"


def _signal_name(num: int) -> str:
    try:
        return signal.Signals(num).name
    except ValueError:
        return f"signal {num}"


class SandboxSession:
    """A child process holding one namespace made by a trusted factory; see docs/sandbox.md.

    ``factory`` is ``"module:function"``: called in the child as ``function(args)`` before any
    limit applies, it returns ``(names, finishers)``: the names the untrusted code sees, and the
    trusted functions the parent may call by name with :meth:`finish` (as ``fn(namespace, **args)``).
    """

    def __init__(self, factory: str, args: dict[str, Any] | None = None, *,
                 limits: SandboxLimits | None = None):
        self.factory = factory
        self.args = dict(args or {})
        self.limits = limits or SandboxLimits()
        self.names: tuple[str, ...] = ()
        self.finishers: tuple[str, ...] = ()
        #: the names the factory injected (no section may bind them; each run starts from them)
        self.api: tuple[str, ...] = ()
        #: the walls that stand around the child: name -> {"stands", "how", "reason"} (docs/sandbox.md)
        self.walls: dict[str, dict[str, Any]] = {}
        #: seconds from spawning the child to its "ready" (imports + factory + limits)
        self.start_seconds: float | None = None
        #: the child's own figures: seconds spent importing and in the factory
        self.child_seconds: dict[str, float] = {}
        #: the rlimits the child applied
        self.applied_limits: dict[str, int] = {}
        self.workdir: str | None = None
        self._proc: subprocess.Popen | None = None
        self._ended: str | None = None
        self._buf = bytearray()
        self._err = bytearray()
        self._eof = False
        self._err_eof = False
        self._finalizer: weakref.finalize | None = None
        self._watch: int | None = None

    # --- life cycle ----------------------------------------------------------------------

    def __enter__(self) -> SandboxSession:
        self.start()
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    @property
    def pid(self) -> int | None:
        return self._proc.pid if self._proc else None

    @property
    def alive(self) -> bool:
        return self._proc is not None and self._ended is None

    def start(self) -> SandboxSession:
        """Spawn the child and wait until its factory ran and its limits apply."""
        if self._proc is not None or self._ended is not None:
            raise RuntimeError("a SandboxSession starts once")
        # the child imports what the parent can: its sys.path, with "" made the parent's cwd
        sys_path = [p or os.getcwd() for p in sys.path]
        site_dirs = [p for p in sys_path if os.path.basename(p) in ("site-packages", "dist-packages")]
        # the child's watcher holds the read end: end of file on it means this process has ended
        watch_r, self._watch = os.pipe()
        hello = json.dumps({"sys_path": sys_path, "site_dirs": site_dirs, "factory": self.factory,
                            "args": self.args, "limits": asdict(self.limits), "parent_pid": os.getpid(),
                            "watch_fd": watch_r}).encode() + b"\n"
        self.workdir = tempfile.mkdtemp(prefix="tripsmt-sandbox-")
        env = {"PATH": os.defpath, "LANG": "C.UTF-8", "LC_ALL": "C.UTF-8", "HOME": self.workdir,
               "TMPDIR": self.workdir, "PYTHONHASHSEED": "0", "PYTHONDONTWRITEBYTECODE": "1"}
        began = time.perf_counter()
        try:
            self._proc = subprocess.Popen(
                [sys.executable, "-s", "-c", BOOT], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                stderr=subprocess.PIPE, cwd=self.workdir, env=env, start_new_session=True, close_fds=True,
                pass_fds=(watch_r,),
            )
        except OSError as exc:
            os.close(self._watch)
            shutil.rmtree(self.workdir, ignore_errors=True)
            self._ended = "could not start"
            raise SandboxError(f"sandbox: could not start the sandbox process: {type(exc).__name__}: "
                               f"{exc.strerror or exc}", f"check that {sys.executable} can be run") from None
        finally:
            os.close(watch_r)
        self._finalizer = weakref.finalize(self, _cleanup, self._proc, self.workdir, self._watch)
        try:
            for fd in (self._proc.stdout.fileno(), self._proc.stderr.fileno()):
                os.set_blocking(fd, False)
            reply = self._exchange(hello, self.limits.start_seconds, "starting")
            if "fatal" in reply:
                self._end()
                raise SandboxError(f"sandbox: {reply['fatal']}",
                                   f"check the factory {self.factory!r} and its arguments")
        except BaseException:
            self._ended = self._ended or "could not start"
            self._finalizer()  # no process, no directory left behind
            raise
        self.names = tuple(reply["names"])
        self.finishers = tuple(reply["finishers"])
        self.api = tuple(reply["api"])
        self.walls = reply["walls"]
        self.child_seconds = reply["seconds"]
        self.applied_limits = reply["limits"]
        self.start_seconds = time.perf_counter() - began
        return self

    def close(self) -> None:
        """End the child (politely, then by killing its process group) and remove its directory."""
        if self._proc is None:
            return
        if self._ended is None:
            try:
                self._proc.stdin.write(b'{"op": "close"}\n')
                self._proc.stdin.flush()
            except OSError:
                pass
            self._wait_exit(CLOSE_GRACE_SECONDS)
            self._ended = "the session was closed"
        if self._finalizer is not None:
            self._finalizer()

    # --- commands ------------------------------------------------------------------------

    def run(self, source: str, label: str | None = None, *, timeout: float | None = None) -> RunResult:
        """Check ``source`` and run it in the session's namespace.

        Raises :class:`CodeRejected` when the code breaks the rules (nothing ran) and
        :class:`SandboxError` when the child died or timed out (the session is over). A section
        that raised returns ``ok=False`` and leaves no new names behind.
        """
        label = label or "section"
        check_code(source, names=self.names, max_chars=self.limits.max_chars, label=label, protected=self.api)
        wall = self.limits.wall_seconds if timeout is None else timeout
        reply = self._command({"op": "run", "label": label, "source": source,
                               "cpu": self.limits.cpu_seconds}, wall, f"section {label!r}")
        if reply.get("rejected"):
            raise CodeRejected(reply["error"], reply.get("line"), label)
        before = set(self.names)
        self.names = tuple(reply["names"])
        return RunResult(ok=reply["ok"], label=label, error=_with_line(reply["error"], reply["line"]),
                         line=reply["line"], stdout=reply["stdout"], dropped_chars=reply["dropped"],
                         seconds=reply["seconds"],
                         defined=tuple(n for n in self.names if n not in before))

    def finish(self, name: str, args: dict[str, Any] | None = None, *,
               timeout: float | None = None) -> Any:
        """Call the trusted finisher ``name`` on the namespace; its JSON result crosses back.

        Raises :class:`FinishError` when the finisher found the generated code's work unusable,
        :class:`FinisherBug` when the finisher itself failed (the session lives on in both cases).
        """
        wall = self.limits.wall_seconds if timeout is None else timeout
        cpu = max(self.limits.cpu_seconds, math.ceil(wall))
        reply = self._command({"op": "finish", "name": name, "args": dict(args or {}), "cpu": cpu},
                              wall, f"finisher {name!r}")
        if reply.get("bug"):
            raise FinisherBug(f"sandbox: finisher {name!r} failed: {reply['error']}") \
                from _remote_traceback(reply.get("traceback") or {})
        if not reply["ok"]:
            raise FinishError(f"sandbox: finisher {name!r} failed: {reply['error']}",
                              "the namespace may lack what the finisher needs (a failed section?)")
        return reply["result"]

    # --- plumbing ------------------------------------------------------------------------

    def _command(self, cmd: dict[str, Any], wall: float, what: str) -> dict[str, Any]:
        if self._proc is None:
            raise SandboxError("sandbox: the session was not started", "use it as a context manager")
        if self._ended is not None:
            raise SandboxError(f"sandbox: the session has ended ({self._ended})",
                               "start a new SandboxSession")
        reply = self._exchange(json.dumps(cmd).encode() + b"\n", wall, what)
        if "fatal" in reply:
            raise self._died(what, wall)
        return reply

    def _exchange(self, line: bytes, wall: float, what: str) -> dict[str, Any]:
        try:
            self._proc.stdin.write(line)
            self._proc.stdin.flush()
        except OSError:
            raise self._died(what, wall) from None
        deadline = time.monotonic() + wall
        while True:
            nl = self._buf.find(b"\n")
            if nl >= 0:
                reply = json.loads(bytes(self._buf[:nl]))
                del self._buf[: nl + 1]
                return reply
            if self._eof:
                raise self._died(what, wall)
            left = deadline - time.monotonic()
            if left <= 0:
                self._end(kill_first=True)
                self._ended = f"{what} timed out"
                raise SandboxError(f"sandbox: {what} timed out after {wall:g} s (wall clock); "
                                   "its process group was killed", stderr=self._stderr_tail())
            self._pump(left)
            if len(self._buf) > MAX_REPLY_BYTES:
                self._end(kill_first=True)
                self._ended = f"{what} sent an oversized reply"
                raise SandboxError(f"sandbox: {what} sent a reply over {MAX_REPLY_BYTES >> 20} MB; "
                                   "the process was killed")

    def _pump(self, timeout: float) -> None:
        out, err = self._proc.stdout.fileno(), self._proc.stderr.fileno()
        watch = [fd for fd, eof in ((out, self._eof), (err, self._err_eof)) if not eof]
        if not watch:
            time.sleep(timeout)
            return
        ready, _, _ = select.select(watch, [], [], timeout)
        for fd in ready:
            try:
                chunk = os.read(fd, 1 << 16)
            except BlockingIOError:
                continue
            if fd == out:
                if not chunk:
                    self._eof = True
                self._buf += chunk
            else:
                if not chunk:
                    self._err_eof = True
                self._err += chunk
                del self._err[:-STDERR_TAIL_BYTES]

    def _stderr_tail(self) -> str:
        return self._err.decode("utf-8", "replace")

    def _wait_exit(self, seconds: float) -> bool:
        """Wait (without reaping) until the child has exited; True if it did in time."""
        deadline = time.monotonic() + seconds
        while True:
            try:
                info = os.waitid(os.P_PID, self._proc.pid, os.WEXITED | os.WNOHANG | os.WNOWAIT)
            except ChildProcessError:
                return True
            if info is not None and info.si_pid:
                return True
            if time.monotonic() >= deadline:
                return False
            self._pump(0.01)

    def _end(self, kill_first: bool = False) -> int:
        """Kill the whole process group (the leader is not yet reaped), reap, return the status."""
        if not kill_first:
            self._wait_exit(CLOSE_GRACE_SECONDS)
        _kill_group(self._proc)
        code = self._proc.wait()
        try:
            while not self._err_eof:  # the rest of stderr, for diagnostics
                self._pump(0.05)
        except OSError:
            pass
        return code

    def _died(self, what: str, wall: float) -> SandboxError:
        code = self._end()
        reason = self._death_reason(code)
        self._ended = f"{what} {reason}"
        tail = self._stderr_tail()
        if what == "starting" and tail.strip():  # Python's own start-up failure, e.g. an ImportError
            reason += f": {tail.strip().splitlines()[-1][:300]}"
        return SandboxError(f"sandbox: {what} {reason}", stderr=tail)

    def _death_reason(self, code: int) -> str:
        lim = self.limits
        if code == EXIT_MEMORY:
            return f"exceeded the memory limit of {lim.memory_mb} MB; the process was stopped"
        if code == EXIT_START:
            return "could not start"
        if code >= 0:
            return f"ended the sandbox process unexpectedly (exit status {code})"
        sig = -code
        reasons = {
            signal.SIGXCPU: f"exceeded the CPU-time limit of {lim.cpu_seconds:g} s and was killed",
            signal.SIGXFSZ: "tried to write a file (the file-size limit is 0) and was killed",
            signal.SIGSEGV: "crashed the sandbox process (SIGSEGV: a native-code fault, e.g. a C-level "
                            "stack overflow)",
            signal.SIGABRT: "aborted the sandbox process (SIGABRT, e.g. native code out of memory)",
            signal.SIGKILL: "was killed (SIGKILL; the kernel kills a process that exhausts memory)",
        }
        return reasons.get(sig, f"was killed by {_signal_name(sig)}")


def _with_line(error: str | None, line: int | None) -> str | None:
    if error is None or line is None:
        return error
    return f"{error} at line {line}"


def _kill_group(proc: subprocess.Popen) -> None:
    """SIGKILL the child's process group; its unreaped leader keeps the group id from reuse."""
    if proc.returncode is not None:  # already reaped: the group id may belong to someone else now
        return
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass


def _cleanup(proc: subprocess.Popen, workdir: str, watch: int) -> None:
    """Last resort and normal end alike: no process left, no directory left (the group, with the
    child's watcher, is killed before the pipe the watcher waits on is closed)."""
    _kill_group(proc)
    try:
        proc.wait(timeout=10)
    except subprocess.TimeoutExpired:  # pragma: no cover - SIGKILL does not fail
        pass
    for stream in (proc.stdin, proc.stdout, proc.stderr):
        try:
            stream.close()
        except OSError:
            pass
    shutil.rmtree(workdir, ignore_errors=True)
    try:
        os.close(watch)
    except OSError:
        pass

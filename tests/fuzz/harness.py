"""Running one command as a hostile user would, and judging how it ended.

A :class:`Probe` is one command line plus the files it names (made in a fresh folder: regular
files with generated content, a FIFO, device nodes made with ``mknod``, a folder, symlinks), its
standard input and its environment. :func:`run_probe` runs it through typer's ``CliRunner`` in a
forked child (a fresh address space with a memory limit, its own process group, killed after a
time limit), so a hang or an unbounded read is a failure of the probe, never a stuck test run.
:func:`check` asserts what must hold whatever the input:

* a documented exit code, never 70 (internal error) and never 130 (no interrupt was sent);
* no traceback; a refusal (2, 3, 5) is one ``error:`` line;
* no file changed but the outputs the command line names, and an output that exists and is not a
  regular file (a device, a FIFO, a folder, a symlink to a device), or that is one of the
  command's inputs, is left as it was; no temporary file is left behind.
"""

from __future__ import annotations

import faulthandler
import hashlib
import io
import json
import os
import resource
import signal
import stat
import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path

from tripsmt.planner.errors import EXIT_CODES, ExitCode

DOCUMENTED = {int(c) for c in EXIT_CODES}
#: a probe that runs longer than this has hung (the held-back corpus allows 60 s)
PROBE_SECONDS = float(os.environ.get("TRIPSMT_FUZZ_PROBE_SECONDS", "40"))
#: the child's address-space limit: an unbounded read fails with MemoryError instead of eating the machine
MEMORY_BYTES = 3 * 2**30

#: special files a path argument can be (besides regular files with content)
SPECIAL = ("missing", "missing-folder", "folder", "fifo", "null-device", "zero-device", "full-device",
           "link-to-null", "link-to-zero", "link-to-file", "dangling-link", "link-loop", "empty")


def mknod_works(folder: Path) -> bool:
    try:
        os.mknod(folder / ".probe-null", 0o666 | stat.S_IFCHR, os.makedev(1, 3))
    except (PermissionError, OSError):
        return False
    (folder / ".probe-null").unlink()
    return True


def make_special(folder: Path, name: str, kind: str, content: bytes = b"") -> Path:
    """A path of ``kind`` (see :data:`SPECIAL`, or "file") named ``name`` in ``folder``."""
    path = folder / name
    devices = {"null-device": (1, 3), "zero-device": (1, 5), "full-device": (1, 7)}
    if kind == "file":
        path.write_bytes(content)
    elif kind == "empty":
        path.write_bytes(b"")
    elif kind == "missing":
        pass
    elif kind == "missing-folder":
        path = folder / f"{name}.d" / "below" / name
    elif kind == "folder":
        path.mkdir()
    elif kind == "fifo":
        os.mkfifo(path)
    elif kind in devices:
        os.mknod(path, 0o666 | stat.S_IFCHR, os.makedev(*devices[kind]))
    elif kind.startswith("link-to-") and kind != "link-to-file":
        target = make_special(folder, f"{name}.target", kind[len("link-to-"):] + "-device")
        path.symlink_to(target.name)
    elif kind == "link-to-file":
        (folder / f"{name}.target").write_bytes(content)
        path.symlink_to(f"{name}.target")
    elif kind == "dangling-link":
        path.symlink_to(f"{name}.nowhere")
    elif kind == "link-loop":
        path.symlink_to(name)
    else:  # pragma: no cover - a typo in a test
        raise ValueError(kind)
    return path


@dataclass
class Probe:
    args: list[str]
    inputs: list[str] = field(default_factory=list)  # path arguments the command reads
    outputs: list[str] = field(default_factory=list)  # path arguments the command may write
    stdin: bytes | str | None = None  # bytes, or "zero" (an endless device), "pipe" (never written, never closed)
    env: dict[str, str | None] = field(default_factory=dict)

    def __str__(self) -> str:
        env = " ".join(f"{k}={v!r}" for k, v in self.env.items())
        stdin = f" < {self.stdin!r}" if isinstance(self.stdin, str) else (
            f" <<< {self.stdin[:200]!r}" if self.stdin else "")
        return f"{env} tripsmt {' '.join(map(repr, self.args))}{stdin}".strip()


@dataclass
class Ended:
    code: int | None  # None: killed (hang or crash)
    stdout: str
    stderr: str
    exception: str | None  # the traceback of an exception that is not SystemExit
    seconds: float
    signal: int | None = None
    dump: str = ""  # where a hung child was


def snapshot(folder: Path) -> dict[str, tuple]:
    """Every entry under ``folder`` (symlinks not followed): type, inode, size, mtime and, for a
    regular file, its hash."""
    out: dict[str, tuple] = {}
    for root, dirs, files in os.walk(folder):
        for name in dirs + files:
            p = os.path.join(root, name)
            st = os.lstat(p)
            digest = None
            if stat.S_ISREG(st.st_mode):
                with open(p, "rb") as fh:
                    digest = hashlib.sha1(fh.read()).hexdigest()
            out[p] = (stat.S_IFMT(st.st_mode), st.st_ino, st.st_size if not stat.S_ISDIR(st.st_mode) else 0, digest,
                      os.readlink(p) if stat.S_ISLNK(st.st_mode) else None)
    return out


def _child(probe: Probe, folder: Path, write_fd: int, zero: Path | None, pipe_fd: int | None) -> None:
    os.setpgid(0, 0)
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_BYTES, resource.getrlimit(resource.RLIMIT_AS)[1]))
    os.chdir(folder)
    dump = open(folder.parent / f"{folder.name}.dump", "w")
    faulthandler.dump_traceback_later(max(1.0, PROBE_SECONDS - 2), exit=False, file=dump)
    import typer.testing
    from typer.testing import CliRunner

    from tripsmt.cli.app import app

    import tripsmt.planner.files as files

    files.IDLE_SECONDS = 2.0  # a pipe that never sends is given up in 2 s here, not 30
    given_stream = typer.testing.make_input_stream  # typer's runner takes bytes only: let it take a stream too
    typer.testing.make_input_stream = lambda data, charset: data if hasattr(data, "read") else given_stream(data, charset)

    stdin: object = probe.stdin
    if probe.stdin == "zero":
        stdin = open(zero, "rb")
    elif probe.stdin == "pipe":
        stdin = os.fdopen(pipe_fd, "rb")
    # no real model runs here: where llama-cpp-python and the bundled model are installed, a probe
    # with no --model would otherwise run real inference, which is long work, not a hang (the
    # crafted GGUF files still come through --model and $TRIPSMT_MODEL draws)
    env = {"TRIPSMT_STUB_DIR": str(folder / ".stub-records"),
           "TRIPSMT_MODEL": str(folder / "no-real-model-in-the-fuzz-suite.gguf"), **probe.env}
    started = time.monotonic()
    try:
        res = CliRunner().invoke(app, probe.args, input=stdin, env=env)
        exc = res.exception
        text = None
        if exc is not None and not isinstance(exc, SystemExit):
            text = "".join(traceback.format_exception(type(exc), exc, exc.__traceback__))
        data = {"code": res.exit_code, "stdout": res.stdout, "stderr": res.stderr, "exception": text}
    except BaseException as exc:  # the runner itself failed
        data = {"code": None, "stdout": "", "stderr": "", "exception": "".join(traceback.format_exception(exc))}
    data["seconds"] = time.monotonic() - started
    with os.fdopen(write_fd, "w") as out:
        out.write(json.dumps(data))
    os._exit(0)


def run_probe(probe: Probe, folder: Path, zero: Path | None = None) -> Ended:
    """Run ``probe`` with ``folder`` as the working folder, in a forked child (see the module docstring)."""
    read_fd, write_fd = os.pipe()
    pipe_r, pipe_w = os.pipe() if probe.stdin == "pipe" else (None, None)
    started = time.monotonic()
    pid = os.fork()
    if pid == 0:  # pragma: no cover - the child
        try:
            os.close(read_fd)
            if pipe_w is not None:
                os.close(pipe_w)
            _child(probe, folder, write_fd, zero, pipe_r)
        except BaseException:
            traceback.print_exc()
        os._exit(99)
    os.close(write_fd)
    if pipe_r is not None:
        os.close(pipe_r)
    chunks: list[bytes] = []
    reader = io.FileIO(read_fd, "r")
    deadline = started + PROBE_SECONDS
    os.set_blocking(read_fd, False)
    status = None
    while True:
        try:
            chunk = reader.read(1 << 16)
        except BlockingIOError:
            chunk = None
        if chunk:
            chunks.append(chunk)
        waited, status = os.waitpid(pid, os.WNOHANG)
        if waited:
            break
        if time.monotonic() > deadline:
            os.killpg(pid, signal.SIGKILL)
            os.waitpid(pid, 0)
            status = None
            break
        if not chunk:
            time.sleep(0.01)
    try:
        while chunk := reader.read(1 << 16):
            chunks.append(chunk)
    except BlockingIOError:
        pass
    reader.close()
    if pipe_w is not None:
        os.close(pipe_w)
    try:
        os.killpg(pid, signal.SIGKILL)  # grandchildren the command left behind
    except ProcessLookupError:
        pass
    seconds = time.monotonic() - started
    dump_file = folder.parent / f"{folder.name}.dump"
    dump = dump_file.read_text(errors="replace") if dump_file.exists() else ""
    dump_file.unlink(missing_ok=True)
    if status is None:
        return Ended(None, "", "", None, seconds, signal=signal.SIGKILL, dump=dump)
    raw = b"".join(chunks)
    if not raw:
        sig = os.WTERMSIG(status) if os.WIFSIGNALED(status) else None
        return Ended(None, "", "", f"the child died (status {status})", seconds, signal=sig, dump=dump)
    data = json.loads(raw)
    return Ended(data["code"], data["stdout"], data["stderr"], data["exception"], data["seconds"])


def _same(a: str, b: str) -> bool:
    try:
        return os.path.samefile(a, b)
    except OSError:
        return os.path.abspath(a) == os.path.abspath(b)


def check(probe: Probe, ended: Ended, before: dict[str, tuple], after: dict[str, tuple], folder: Path,
          results: frozenset[int] = frozenset()) -> None:
    """Assert what must hold (the module docstring); the message names the probe and what it printed.
    ``results``: exit codes that are the command's outcome, not a refusal (``sandbox run``'s 5: the
    program was refused, failed or killed, reported on stdout)."""
    where = f"{probe}\n--- exit {ended.code} after {ended.seconds:.1f} s\n--- stdout\n{ended.stdout[-3000:]}" \
            f"\n--- stderr\n{ended.stderr[-3000:]}"
    if ended.code is None:
        if ended.signal == signal.SIGKILL and ended.seconds >= PROBE_SECONDS:
            raise AssertionError(f"HANG (> {PROBE_SECONDS:.0f} s): {probe}\n{ended.dump[:4000]}")
        raise AssertionError(f"CRASH (signal {ended.signal}): {probe}\n{ended.exception}\n{ended.dump[-2000:]}")
    assert ended.exception is None, f"EXCEPTION: {where}\n{ended.exception}"
    assert ended.code in DOCUMENTED, f"UNDOCUMENTED EXIT: {where}"
    assert ended.code != ExitCode.INTERNAL, f"INTERNAL ERROR: {where}"
    assert ended.code != ExitCode.INTERRUPTED, f"INTERRUPTED WITHOUT AN INTERRUPT: {where}"
    assert "Traceback (most recent call last)" not in ended.stdout + ended.stderr, f"TRACEBACK: {where}"
    if ended.code in (ExitCode.BAD_INPUT, ExitCode.DATABASE, ExitCode.MODEL) and ended.code not in results:
        errors = [ln for ln in ended.stderr.splitlines() if ln.lower().startswith("error:")]
        assert len(errors) == 1, f"NOT ONE ERROR LINE: {where}"
    changed = {p for p in set(before) | set(after) if before.get(p) != after.get(p)}
    allowed: set[str] = set()
    refused = ended.code in (ExitCode.BAD_INPUT, ExitCode.DATABASE, ExitCode.MODEL)
    for out in [] if refused else probe.outputs:  # a refusal changes nothing
        path = os.path.join(folder, out)
        if any(_same(path, os.path.join(folder, i)) for i in probe.inputs if i != "-"):
            continue  # an input named as output must be left alone
        was = before.get(os.path.abspath(path))
        if was is None or was[0] == stat.S_IFREG:
            allowed.add(os.path.abspath(path))
            parent = os.path.dirname(os.path.abspath(path))
            while parent.startswith(str(folder)) and parent != str(folder):  # folders made for a new output
                if parent not in before:
                    allowed.add(parent)
                parent = os.path.dirname(parent)
        elif was[0] == stat.S_IFLNK:
            target = os.path.realpath(path)
            if before.get(target, (None,))[0] == stat.S_IFREG:
                allowed.add(target)  # a symlink to a regular file may be written through
    bad = sorted(p for p in changed if p not in allowed and not p.startswith(str(folder / ".stub-records")))
    assert not bad, "CHANGED FILES NOT NAMED AS OUTPUT (or outputs that must be left alone): " + ", ".join(
        f"{os.path.relpath(p, folder)}: {before.get(p)} -> {after.get(p)}" for p in bad) + f"\n{where}"

"""Reading input files and writing output files, the same way for every command.

Inputs:

* :func:`user_path` expands ``~`` in a path a person gave (``--db``, ``$TRIPSMT_DB``, …); a
  ``~user`` that cannot be expanded is a :class:`FileError`, not a crash;
* :func:`read_text` reads a spec, query, plan, config or session file (or stdin) as UTF-8 text,
  bounded in size (:data:`READ_LIMIT`) and, for a pipe or a FIFO, in time (:data:`IDLE_SECONDS`
  without a byte); it refuses a missing file, a folder, a device, a socket, a binary file or
  non-UTF-8 bytes with one line naming it;
* :func:`input_file` checks a file read by another library (a SQLite database, a GGUF model, a
  CSV): it must be a regular file, never a device or a FIFO that would block or never end;
* :func:`read_line` reads one answer at a prompt from a stdin that is not a terminal, bounded
  like everything else (an endless line is the end of input);
* :func:`parse_json` turns JSON text into a value, refusing what Python's parser would raise
  on in other ways than a syntax error (nesting too deep, an integer of thousands of digits).

Outputs (the one atomic write every command uses):

* :func:`check_output` refuses, before any work, an output path that exists and is not a
  regular file (a folder, a device, a FIFO, a socket, a dangling symlink) or that is one of the
  command's own inputs (the same path, or the same file by inode); a symlink to a regular file
  is written through (the link stays, its target is replaced);
* :func:`atomic_path` yields a temporary file in the output's folder that is renamed into place
  only when the block ends without an error: an interrupted or failed write leaves the old file
  (or none), never half a file; :func:`atomic_write` is the same for text.
"""

from __future__ import annotations

import json
import os
import select
import stat
import sys
import tempfile
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import IO, Any

from tripsmt.planner.errors import FileError, TripsmtError

STDIN = "-"
#: at most this many bytes are read from an input file or stream
READ_LIMIT = 64 * 2**20
#: a pipe or FIFO that sends nothing for this long is given up (a terminal waits for the person)
IDLE_SECONDS = 30.0


# ============================================================================ paths
def user_path(value: str | os.PathLike, what: str = "path", error: type[TripsmtError] = FileError) -> Path:
    """``value`` as a :class:`Path` with ``~`` expanded; an unknown ``~user`` (or no home folder)
    raises ``error`` naming it."""
    text = os.fspath(value)
    if not text.startswith("~"):
        return Path(text)
    try:
        return Path(text).expanduser()
    except (RuntimeError, KeyError):
        user = text.split("/", 1)[0]
        raise error(f"{what} {text}: cannot expand {user!r} (no such user, or no home folder)",
                    hint="give the path without ~, or an existing user's home") from None


def _kind(mode: int) -> str | None:
    """What a non-regular file is, in words (None for a regular file)."""
    if stat.S_ISREG(mode):
        return None
    if stat.S_ISDIR(mode):
        return "a folder"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISFIFO(mode):
        return "a FIFO (named pipe)"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a regular file"


def _stat(path: Path, what: str, error: type[TripsmtError]) -> os.stat_result:
    try:
        return path.stat()
    except FileNotFoundError:
        if path.is_symlink():
            raise error(f"{what} {path} is a symlink to nothing ({os.readlink(path)} does not exist)") from None
        raise error(f"{what} {path} does not exist") from None
    except OSError as exc:  # a symlink loop, a name too long, no permission
        raise error(f"cannot read {what} {path}: {exc.strerror}") from None


def input_file(path: str | os.PathLike, what: str, error: type[TripsmtError] = FileError,
               hint: str | None = None) -> Path:
    """``path`` (``~`` expanded) when it is a regular file a library may open; else ``error``."""
    path = user_path(path, what, error)
    st = _stat(path, what, error)
    kind = _kind(st.st_mode)
    if kind is not None:
        raise error(f"{what} {path} is {kind}, not a file", hint=hint or f"pass the {what} itself")
    return path


# ============================================================================ reading
def read_text(path: str | os.PathLike, what: str, error: type[TripsmtError] = FileError) -> str:
    """The UTF-8 text of ``path`` (``"-"``: standard input); ``what`` names the file in errors
    ("spec file", "plan file", …), raised as ``error``. See the module docstring for the bounds."""
    if os.fspath(path) == STDIN:
        data = read_stdin(what, error)
        where = "standard input"
    else:
        path = user_path(path, what, error)
        st = _stat(path, what, error)
        kind = _kind(st.st_mode)
        if kind is not None and not stat.S_ISFIFO(st.st_mode):
            raise error(f"{what} {path} is {kind}, not a file", hint=f"pass the {what} itself")
        where = f"{what} {path}"
        if kind is None and st.st_size > READ_LIMIT:
            raise error(f"{where} holds {st.st_size / 2**20:.0f} MB; tripsmt reads at most {READ_LIMIT // 2**20} MB")
        try:
            fd = os.open(path, os.O_RDONLY | (os.O_NONBLOCK if kind else 0))
        except OSError as exc:
            raise error(f"cannot read {where}: {exc.strerror}") from None
        try:
            if kind:  # a FIFO, opened without waiting for a writer: with none, it is at its end at once
                try:
                    first = os.read(fd, 1 << 20)
                except BlockingIOError:  # a writer, nothing written yet
                    first = None
                if first == b"":
                    raise error(f"{where} is a FIFO with nothing written to it (no writer)",
                                hint=f"pass the {what} itself, or write to the FIFO first")
            data = (first or b"" if kind else b"") + _read_fd(fd, where, error, idle=IDLE_SECONDS if kind else None)
        finally:
            os.close(fd)
    if b"\x00" in data:
        raise error(f"{where} is a binary file, not text")
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise error(f"{where} is not UTF-8 text (bad byte at offset {exc.start})") from None


def read_stdin(what: str = "input", error: type[TripsmtError] = FileError) -> bytes:
    """Standard input's bytes, bounded as :func:`read_text` says; a closed stdin is ``error``."""
    stream = getattr(sys.stdin, "buffer", sys.stdin)
    if stream is None or getattr(stream, "closed", False):
        raise error(f"standard input is closed, so the {what} cannot be read from it",
                    hint="pass a file instead of -")
    try:
        fd = stream.fileno()
    except (AttributeError, OSError, ValueError):  # not a real file (a test's stream)
        data = stream.read(READ_LIMIT + 1)
        if isinstance(data, str):
            data = data.encode("utf-8")
    else:
        interactive = os.isatty(fd)
        data = _read_fd(fd, "standard input", error, idle=None if interactive else IDLE_SECONDS)
    if len(data) > READ_LIMIT:
        raise error(f"standard input holds more than {READ_LIMIT // 2**20} MB; tripsmt reads at most that")
    return data


def read_line(limit: int, stream: IO | None = None) -> str:
    """One line typed at a prompt whose standard input is not a terminal (a pipe, a file, a
    device): at most ``limit`` characters of it, without its line end. The rest of a longer line
    is skipped; a line with no end within :data:`READ_LIMIT` bytes (``/dev/zero``) is the end of
    input, as is an empty read (``EOFError``). Bytes that are not UTF-8 are replaced, never
    raised on: an answer is read, not a file."""
    stream = sys.stdin if stream is None else stream
    if stream is None or getattr(stream, "closed", False):
        raise EOFError
    raw = getattr(stream, "buffer", stream)
    cap = 4 * limit  # UTF-8 needs at most four bytes a character
    line = raw.readline(cap + 1)
    if isinstance(line, str):
        line = line.encode("utf-8", "surrogateescape")
    if not line:
        raise EOFError
    skipped = len(line)
    end = line.endswith(b"\n")
    while not end:
        more = raw.readline(1 << 16)
        if not more:
            break
        skipped += len(more)
        end = more.endswith(b"\n" if isinstance(more, bytes) else "\n")
        if not end and skipped > READ_LIMIT:
            raise EOFError
    text = line[:cap].decode("utf-8", "replace")
    return text.rstrip("\r\n")[:limit]


def _read_fd(fd: int, where: str, error: type[TripsmtError], idle: float | None) -> bytes:
    """Read ``fd`` to its end: at most READ_LIMIT bytes, and (``idle``) never waiting longer
    than that many seconds for the next bytes."""
    chunks: list[bytes] = []
    size = 0
    poller = select.poll() if idle is not None else None
    if poller is not None:
        poller.register(fd, select.POLLIN | select.POLLHUP | select.POLLERR)
    while True:
        if poller is not None and not poller.poll(idle * 1000):
            raise error(f"{where} sent nothing for {idle:.0f} s; giving up",
                        hint="a pipe or FIFO must be written to and closed")
        try:
            chunk = os.read(fd, 1 << 20)
        except BlockingIOError:
            continue
        except OSError as exc:
            raise error(f"cannot read {where}: {exc.strerror}") from None
        if not chunk:
            return b"".join(chunks)
        chunks.append(chunk)
        size += len(chunk)
        if size > READ_LIMIT:
            raise error(f"{where} holds more than {READ_LIMIT // 2**20} MB (is it a device that never ends?)",
                        hint="pass a regular file")


def parse_json(text: str, what: str, error: type[TripsmtError]) -> Any:
    """``json.loads(text)``; every way it can fail becomes ``error`` naming ``what``."""
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise error(f"{what} is not valid JSON: {exc.msg} at line {exc.lineno} column {exc.colno}") from None
    except RecursionError:
        raise error(f"{what} is nested too deeply to read") from None
    except ValueError as exc:  # e.g. an integer longer than Python converts
        raise error(f"{what} cannot be read: {exc}") from None


# ============================================================================ writing
def _same_file(a: Path, b: Path) -> bool:
    try:
        return os.path.samefile(a, b)
    except OSError:
        return os.path.abspath(a) == os.path.abspath(b)


def check_output(path: str | os.PathLike, what: str = "output file",
                 inputs: Iterable[str | os.PathLike | None] = ()) -> Path:
    """The file to write for the output ``path`` (its target when it is a symlink to a regular
    file), refused before any work as the module docstring says."""
    path = user_path(path, what)
    target = path
    if path.is_symlink():
        real = Path(os.path.realpath(path))
        if not real.exists():
            raise FileError(f"{what} {path} is a symlink to nothing ({os.readlink(path)})",
                            hint="give a file name, or fix the link")
        target = real
    try:
        st = target.stat()
    except (FileNotFoundError, NotADirectoryError):
        st = None
    except OSError as exc:
        raise FileError(f"cannot write {what} {path}: {exc.strerror}") from None
    if st is not None and _kind(st.st_mode) is not None:
        raise FileError(f"{what} {path} is {_kind(st.st_mode)}: tripsmt replaces only regular files",
                        hint="give a file name")
    for given in inputs:
        if given is None or os.fspath(given) == STDIN:
            continue
        try:
            source = user_path(given)
        except FileError:
            continue
        if _same_file(target, source) or _same_file(path, source):
            raise FileError(f"{what} {path} is also an input of this command ({given}): it would be overwritten",
                            hint="write the output to another file")
    parent = target.parent
    while not parent.exists() and parent != parent.parent:
        parent = parent.parent
    if not parent.is_dir():
        raise FileError(f"cannot write {what} {path}: {parent} is not a folder")
    if not os.access(parent, os.W_OK):
        raise FileError(f"cannot write {what} {path}: {parent} is not writable")
    return target


@contextmanager
def atomic_path(path: str | os.PathLike, what: str = "output file",
                inputs: Iterable[str | os.PathLike | None] = ()) -> Iterator[Path]:
    """A temporary file's path beside ``path`` (checked by :func:`check_output`, its folder made
    when missing) that replaces ``path`` when the block ends without an error; removed otherwise."""
    target = check_output(path, what, inputs)
    made = [p for p in (target.parent, *target.parent.parents) if not p.exists()]  # folders this write makes
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        fd, name = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
        os.close(fd)
    except OSError as exc:
        _remove_folders(made)
        raise FileError(f"cannot write {what} {path}: {exc.strerror}") from None
    tmp = Path(name)
    done = False
    try:
        yield tmp
        check_output(target, what)  # still a regular file (or nothing) at the last moment
        try:
            mode = stat.S_IMODE(target.stat().st_mode)
        except FileNotFoundError:
            mode = 0o666 & ~_umask()
        os.chmod(tmp, mode)
        os.replace(tmp, target)
        done = True
    finally:
        tmp.unlink(missing_ok=True)
        if not done:  # a failed write leaves no trace: not even the folders made for it
            _remove_folders(made)


def _remove_folders(folders: list[Path]) -> None:
    for folder in folders:  # deepest first
        try:
            folder.rmdir()
        except OSError:
            return


@contextmanager
def atomic_write(path: str | os.PathLike, what: str = "output file",
                 inputs: Iterable[str | os.PathLike | None] = ()) -> Iterator[IO[str]]:
    """A text handle whose content replaces ``path`` when the block ends without an error
    (:func:`atomic_path`)."""
    with atomic_path(path, what, inputs) as tmp:
        with open(tmp, "w", encoding="utf-8") as fh:
            yield fh
            fh.flush()
            os.fsync(fh.fileno())


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write_json(path: str | os.PathLike, obj: Any, what: str = "output file",
               inputs: Iterable[str | os.PathLike | None] = ()) -> None:
    """Write ``obj`` as indented JSON to ``path``, atomically."""
    with atomic_write(path, what, inputs) as fh:
        fh.write(json.dumps(obj, indent=2, ensure_ascii=False, default=str) + "\n")

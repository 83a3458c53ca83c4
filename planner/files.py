"""Reading input files and writing output files, the same way for every command.

* :func:`read_text` reads a spec, query or plan file (or stdin) as UTF-8 text, and refuses a
  missing file, a folder, a device, a binary file or non-UTF-8 bytes with one line naming it;
* :func:`parse_json` turns JSON text into a value, refusing what Python's parser would raise
  on in other ways than a syntax error (nesting too deep, an integer of thousands of digits);
* :func:`atomic_write` writes an output file through a temporary file in the same folder that
  is renamed into place only when everything was written: an interrupted or failed write leaves
  the old file (or none), never half a file.
"""

from __future__ import annotations

import json
import os
import sys
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import IO, Any

from tripsmt.planner.errors import FileError, TripsmtError

STDIN = "-"
#: at most this many bytes are read from something that is not a regular file
STREAM_LIMIT = 64 * 2**20


def read_text(path: str | Path, what: str, error: type[TripsmtError] = FileError) -> str:
    """The UTF-8 text of ``path`` (``"-"``: standard input); ``what`` names the file in errors
    ("spec file", "plan file", …), raised as ``error``."""
    if str(path) == STDIN:
        stream = getattr(sys.stdin, "buffer", None)
        data = stream.read() if stream is not None else sys.stdin.read().encode("utf-8")
        where = "standard input"
    else:
        path = Path(path)
        if not path.exists():
            raise error(f"{what} {path} does not exist")
        if path.is_dir():
            raise error(f"{what} {path} is a folder, not a file", hint=f"pass the {what} itself")
        try:
            with open(path, "rb") as fh:
                # a pipe (`<(cat spec.json)`) is read like a file; a device that never ends is cut off
                data = fh.read() if path.is_file() else fh.read(STREAM_LIMIT + 1)
        except OSError as exc:
            raise error(f"cannot read {what} {path}: {exc.strerror}") from None
        if len(data) > STREAM_LIMIT and not path.is_file():
            raise error(f"{what} {path} is not a file and holds more than {STREAM_LIMIT // 2**20} MB")
        where = f"{what} {path}"
    if b"\x00" in data:
        raise error(f"{where} is a binary file, not JSON text")
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise error(f"{where} is not UTF-8 text (bad byte at offset {exc.start})") from None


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


def check_output(path: str | Path, what: str = "output file") -> Path:
    """Refuse, before any work, an output path that is a folder or whose folder cannot be made."""
    path = Path(path)
    if path.is_dir():
        raise FileError(f"{what} {path} is a folder", hint="give a file name")
    parent = path.parent
    while not parent.exists() and parent != parent.parent:
        parent = parent.parent
    if not parent.is_dir():
        raise FileError(f"cannot write {what} {path}: {parent} is not a folder")
    if not os.access(parent, os.W_OK):
        raise FileError(f"cannot write {what} {path}: {parent} is not writable")
    return path


@contextmanager
def atomic_write(path: str | Path, what: str = "output file") -> Iterator[IO[str]]:
    """A text handle whose content replaces ``path`` when the block ends without an error.

    The folder is created when missing. A folder at ``path``, or a folder that cannot be
    written, raises :class:`FileError`.
    """
    path = check_output(path, what)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    except OSError as exc:
        raise FileError(f"cannot write {what} {path}: {exc.strerror}") from None
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            yield fh
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write_json(path: str | Path, obj: Any, what: str = "output file") -> None:
    """Write ``obj`` as indented JSON to ``path``, atomically."""
    with atomic_write(path, what) as fh:
        fh.write(json.dumps(obj, indent=2, ensure_ascii=False, default=str) + "\n")

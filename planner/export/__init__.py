"""Exports of a plan: files a person takes with them (a calendar, a printable itinerary).

Each format is a module with a :class:`Format` registered in :data:`FORMATS` (``ics``:
:mod:`.ics`, ``md``: :mod:`.markdown`); every format renders a
:class:`~tripsmt.planner.export.document.TripDoc`, the one reading of a plan's JSON. Exports
never touch the network: they read the plan in memory and write one file.

:func:`write_export` is what commands call: it refuses an unverified plan unless asked
(``unverified=True``, and then the file says so), refuses to replace an existing file unless
``force``, and writes through the one atomic write of :mod:`tripsmt.planner.files` (``"-"``:
standard output).
"""

from __future__ import annotations

import os
import sys
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path

from tripsmt.planner.errors import ExitCode, TripsmtError
from tripsmt.planner.export.document import TripDoc, from_records, from_result
from tripsmt.planner.files import STDIN, atomic_write, check_output, user_path


class ExportError(TripsmtError):
    """A plan cannot be exported as asked (an unknown format, a file in the way)."""


class UnverifiedExport(ExportError):
    """The plan did not pass the verifier and ``--unverified`` was not given."""

    exit_code = ExitCode.UNVERIFIED


@dataclass(frozen=True)
class Format:
    name: str  # what --to / --format take
    suffix: str  # the file suffix that selects it
    description: str
    render: Callable[[TripDoc], str]


FORMATS: dict[str, Format] = {}


def register(fmt: Format) -> Format:
    FORMATS[fmt.name] = fmt
    return fmt


def _load() -> None:
    # the format modules register themselves on import
    from tripsmt.planner.export import ics, markdown  # noqa: F401


def formats() -> dict[str, Format]:
    _load()
    return FORMATS


def choose_format(path: str | os.PathLike | None, given: str | None = None) -> Format:
    """The format named ``given``, else the one of ``path``'s suffix."""
    known = formats()
    names = ", ".join(sorted(known))
    if given:
        name = given.lower().lstrip(".")
        if name not in known:
            raise ExportError(f"unknown export format {given!r}", hint=f"use one of: {names}")
        return known[name]
    suffix = Path(os.fspath(path or "")).suffix.lower().lstrip(".")
    for fmt in known.values():
        if suffix == fmt.suffix:
            return fmt
    where = "standard output" if path is None or os.fspath(path) == STDIN else f"{path}"
    raise ExportError(f"cannot tell the export format of {where}" + (f" (suffix .{suffix})" if suffix else ""),
                      hint=f"name the file .ics or .md, or give the format ({names})")


def render(doc: TripDoc, fmt: str | Format) -> str:
    """The text of ``doc`` in ``fmt``."""
    f = fmt if isinstance(fmt, Format) else choose_format(None, fmt)
    return f.render(doc)


def check_target(out: str | os.PathLike, force: bool = False,
                 inputs: Iterable[str | os.PathLike | None] = ()) -> None:
    """Refuse, before any work, an output that cannot be written or that exists without ``force``."""
    if os.fspath(out) == STDIN:
        return
    check_output(out, "export file", inputs)
    path = user_path(out, "export file")
    if (path.exists() or path.is_symlink()) and not force:
        raise ExportError(f"export file {path} exists", hint="pass --force to replace it, or give another name")


def write_export(doc: TripDoc, out: str | os.PathLike, fmt: str | Format | None = None, *, force: bool = False,
                 unverified: bool = False, inputs: Iterable[str | os.PathLike | None] = ()) -> Format:
    """Write ``doc`` to ``out`` (``"-"``: standard output) in ``fmt`` (default: by suffix)."""
    f = fmt if isinstance(fmt, Format) else choose_format(out, fmt)
    if not doc.verified and not unverified:
        why = "; ".join(f"{k}: {v}" for k, v in doc.reasons.items()) or "the verifier did not pass it"
        raise UnverifiedExport(f"the plan did not pass the verifier ({why}): not exported",
                               hint="pass --unverified to export it anyway (the file will say so)")
    inputs = list(inputs)
    check_target(out, force, inputs)
    text = f.render(doc)
    if os.fspath(out) == STDIN:
        sys.stdout.write(text)
        sys.stdout.flush()
    else:
        with atomic_write(out, "export file", inputs) as fh:
            fh.write(text)
    return f


__all__ = ["ExportError", "FORMATS", "Format", "TripDoc", "UnverifiedExport", "check_target", "choose_format",
           "formats", "from_records", "from_result", "register", "render", "write_export"]

"""Reading a spec file for a command: one JSON object (a file, or ``-`` for stdin)."""

from __future__ import annotations

from pathlib import Path

from tripsmt.planner.db import schema
from tripsmt.planner.errors import SpecError
from tripsmt.planner.files import STDIN, read_text
from tripsmt.planner.spec import TripSpec


def read_spec(path: Path, db_path: Path | None = None) -> TripSpec:
    """Load and validate one spec; with ``db_path`` its cities are checked against that database.

    Every problem is a :class:`SpecError` naming the file (a missing file, a folder, a binary
    file, bad JSON, a bad field), or a :class:`~tripsmt.planner.errors.DatabaseError`.
    """
    where = "standard input" if str(path) == STDIN else str(path)
    text = read_text(path, "spec file", SpecError)
    lines = [ln for ln in text.splitlines() if ln.strip()]
    if len(lines) > 1 and all(ln.lstrip().startswith("{") and ln.rstrip().endswith("}") for ln in lines):
        raise SpecError(f"{where} holds {len(lines)} specs; solve takes one", hint="use `tripsmt bench` for a file of specs")
    try:
        spec = TripSpec.from_json(text)
        spec.validate()
    except SpecError as exc:
        raise SpecError(f"{where}: {exc.message}", hint=exc.hint) from None
    if db_path is not None:
        check_places_in(spec, db_path, where)
    return spec


def check_places_in(spec: TripSpec, db_path: Path, where: str) -> None:
    """:meth:`TripSpec.check_places` against the database at ``db_path``; errors name ``where``."""
    conn = schema.connect(db_path)
    try:
        spec.check_places(conn)
    except SpecError as exc:
        raise SpecError(f"{where}: {exc.message}", hint=exc.hint) from None
    finally:
        conn.close()

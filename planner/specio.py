"""Reading a spec file for a command: JSON object, or one line of JSON lines, or stdin."""

from __future__ import annotations

import sys
from pathlib import Path

from tripsmt.planner.db import schema
from tripsmt.planner.errors import SpecError
from tripsmt.planner.spec import TripSpec


def read_spec(path: Path, db_path: Path | None = None) -> TripSpec:
    """Load and validate one spec; with ``db_path`` its cities are checked against that database."""
    if str(path) == "-":
        text = sys.stdin.read()
    else:
        if not path.exists():
            raise SpecError(f"spec file {path} does not exist")
        text = path.read_text(encoding="utf-8")
    lines = [ln for ln in text.splitlines() if ln.strip()]
    if len(lines) > 1 and all(ln.lstrip().startswith("{") and ln.rstrip().endswith("}") for ln in lines):
        raise SpecError(f"{path} holds {len(lines)} specs; solve takes one", hint="use `tripsmt bench` for a file of specs")
    try:
        spec = TripSpec.from_json(text)
    except SpecError as exc:
        raise SpecError(f"{path}: {exc.message}", hint=exc.hint) from None
    if db_path is not None:
        conn = schema.connect(db_path)
        try:
            spec.validate(conn)
        except SpecError as exc:
            raise SpecError(f"{path}: {exc.message}", hint=exc.hint) from None
        finally:
            conn.close()
    return spec

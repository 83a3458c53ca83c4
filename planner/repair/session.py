"""Saving and resuming a repair session (``tripsmt repair --save S.json`` / ``--resume S.json``).

The file keeps the request as first asked, the request as it stands, the wishes the user will
not have changed, the suggestions turned down, every round (reasons, menu, answer, outcome) and,
once found, the verified plan. It is written after every round to a temporary file renamed into
place, so an interrupted session leaves a whole file behind.
"""

from __future__ import annotations

import json
import os
import tempfile
from collections import Counter
from pathlib import Path
from typing import Any

from tripsmt.planner.errors import SpecError
from tripsmt.planner.spec import TripSpec

VERSION = 1


def to_dict(session) -> dict[str, Any]:
    r = session.result
    return {
        "tripsmt_repair_session": VERSION,
        "db": str(session.db_path),
        "ablation": session.ablation,
        "status": session.status,
        "original": session.original.to_dict(),
        "spec": session.spec.to_dict(),
        "locks": sorted(session.locks),
        "rejected": sorted(session.rejected),
        "penalties": dict(session.penalties),
        "rounds": [x.to_dict() for x in session.history],
        "result": None if r is None else {
            "status": r.status,
            "verified": bool(getattr(r, "verified", False)),
            "cost": getattr(r, "cost", None),
            "core": list(getattr(r, "core", []) or []),
            "plan": r.plan if getattr(r, "verified", False) else None,
        },
    }


def save(session, path: str | Path) -> None:
    path = Path(path)
    text = json.dumps(to_dict(session), indent=2, ensure_ascii=False, default=str) + "\n"
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def load(path: str | Path) -> dict[str, Any]:
    """Read a saved session; a file that is not one raises :class:`SpecError`."""
    path = Path(path)
    if not path.is_file():
        raise SpecError(f"session file {path} does not exist", hint="start one with `tripsmt repair SPEC.json --save FILE`")
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (ValueError, UnicodeDecodeError) as exc:
        raise SpecError(f"{path} is not a saved repair session: {exc}") from None
    if not isinstance(data, dict) or data.get("tripsmt_repair_session") != VERSION:
        raise SpecError(f"{path} is not a saved repair session (version {VERSION})",
                        hint="it must be a file written by `tripsmt repair --save`")
    for key in ("original", "spec"):
        if not isinstance(data.get(key), dict):
            raise SpecError(f"{path}: the saved session lacks {key!r}")
    return data


def resume(path: str | Path, *, io, db_path: str | Path | None = None, **options):
    """A :class:`~tripsmt.planner.repair.dialogue.RepairSession` continuing the saved one
    (it keeps saving to the same file). ``db_path`` overrides the saved database."""
    from tripsmt.planner.repair.dialogue import RepairSession, Round

    data = load(path)
    db = Path(db_path) if db_path is not None else Path(data["db"])
    if not db.is_file():
        raise SpecError(f"the session's database {db} does not exist", hint="pass --db")
    original = TripSpec.from_dict(data["original"])
    spec = TripSpec.from_dict(data["spec"])
    options.setdefault("ablation", data.get("ablation", "none"))
    session = RepairSession(spec, db, io=io, original=original, save_path=path, **options)
    session.locks = set(data.get("locks", []))
    session.rejected = set(data.get("rejected", []))
    session.penalties = Counter(data.get("penalties", {}))
    session.history = [Round.from_dict(r) for r in data.get("rounds", [])]
    return session

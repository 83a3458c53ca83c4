"""Saving and resuming a repair session (``tripsmt repair --save S.json`` / ``--resume S.json``).

The file keeps the request as first asked, the request as it stands, the wishes the user will
not have changed, the suggestions turned down, every round (reasons, menu, answer, outcome) and,
once found, the verified plan. It is written after every round to a temporary file renamed into
place, so an interrupted session leaves a whole file behind.
"""

from __future__ import annotations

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
    """Write the session to ``path`` atomically (:func:`tripsmt.planner.files.write_json`)."""
    from tripsmt.planner.files import write_json

    write_json(path, to_dict(session), "session file")


#: what each key of a saved round holds (the keys of dialogue.Round)
_ROUND_TYPES: dict[str, tuple[type, ...]] = {
    "number": (int,), "spec": (dict,), "status": (str,), "reasons": (list,), "options": (list,), "note": (str,),
    "complete": (bool,), "reply": (dict, type(None)), "outcome": (str,), "seconds": (int, float),
    "search": (dict,), "agent": (dict, type(None)),
}


def load(path: str | Path) -> dict[str, Any]:
    """Read a saved session and check all of it, as strictly as a spec: a file that is not one,
    of another version, or with any field of the wrong shape raises :class:`SpecError` naming it."""
    from tripsmt.planner.files import parse_json, read_text
    from tripsmt.planner.repair.dialogue import ABLATIONS

    text = read_text(path, "session file", SpecError)
    data = parse_json(text, f"session file {path}", SpecError)
    hint = "it must be a file written by `tripsmt repair --save`"
    if not isinstance(data, dict) or "tripsmt_repair_session" not in data:
        raise SpecError(f"{path} is not a saved repair session", hint=hint)
    version = data["tripsmt_repair_session"]
    if version != VERSION or isinstance(version, bool):
        raise SpecError(f"{path} is a repair session of version {_short(version)}; this tripsmt reads version {VERSION}",
                        hint=hint)

    def bad(key: str, what: str) -> SpecError:
        return SpecError(f"{path}: the saved session's {key!r} must be {what}, got {_short(data.get(key))}", hint=hint)

    for key in ("db", "original", "spec"):
        if key not in data:
            raise SpecError(f"{path}: the saved session lacks {key!r}", hint=hint)
    if not isinstance(data["db"], str) or not data["db"].strip():
        raise bad("db", "the database's path")
    if data.get("ablation", "none") not in ABLATIONS:
        raise bad("ablation", "one of " + ", ".join(ABLATIONS))
    if not isinstance(data.get("status", ""), str):
        raise bad("status", "a text")
    for key in ("original", "spec"):
        if not isinstance(data[key], dict):
            raise bad(key, "a query spec (an object)")
        try:
            TripSpec.from_dict(data[key]).validate()
        except SpecError as exc:
            raise SpecError(f"{path}: the saved {key!r} spec: {exc.message}", hint=exc.hint) from None
    for key in ("locks", "rejected"):
        value = data.get(key, [])
        if not isinstance(value, list) or not all(isinstance(x, str) for x in value):
            raise bad(key, "a list of texts")
    penalties = data.get("penalties", {})
    if not isinstance(penalties, dict) or not all(
            isinstance(v, int) and not isinstance(v, bool) and 0 <= v <= 10**6 for v in penalties.values()):
        raise bad("penalties", "an object of counts")
    rounds = data.get("rounds", [])
    if not isinstance(rounds, list):
        raise bad("rounds", "a list of rounds")
    for n, rnd in enumerate(rounds, 1):
        if not isinstance(rnd, dict):
            raise SpecError(f"{path}: saved round {n} must be an object, got {_short(rnd)}", hint=hint)
        for key, types in _ROUND_TYPES.items():
            value = rnd.get(key)
            if key in ("number", "spec", "status") and key not in rnd:
                raise SpecError(f"{path}: saved round {n} lacks {key!r}", hint=hint)
            if key in rnd and (not isinstance(value, types) or (isinstance(value, bool) and bool not in types)):
                raise SpecError(f"{path}: saved round {n}'s {key!r} has the wrong type ({_short(value)})", hint=hint)
    result = data.get("result")
    if result is not None and not isinstance(result, dict):
        raise bad("result", "an object or null")
    return data


def _short(value: Any, width: int = 40) -> str:
    text = repr(value)
    return text if len(text) <= width else text[: width - 1] + "…"


def resume(path: str | Path, *, io, db_path: str | Path | None = None, **options):
    """A :class:`~tripsmt.planner.repair.dialogue.RepairSession` continuing the saved one.
    ``db_path`` overrides the saved database. The session file is read, never written: pass
    ``save_path`` in ``options`` to keep saving (to another file)."""
    from tripsmt.planner.repair.dialogue import RepairSession, Round
    from tripsmt.planner.specio import check_places_in

    data = load(path)
    db = Path(db_path) if db_path is not None else Path(data["db"])
    if not db.is_file():
        raise SpecError(f"the session's database {db} does not exist", hint="pass --db")
    original = TripSpec.from_dict(data["original"])
    spec = TripSpec.from_dict(data["spec"])
    check_places_in(spec, db, f"{path}: the saved spec does not fit the database {db}")
    options.setdefault("ablation", data.get("ablation", "none"))
    session = RepairSession(spec, db, io=io, original=original, **options)
    session.locks = set(data.get("locks", []))
    session.rejected = set(data.get("rejected", []))
    session.penalties = Counter(data.get("penalties", {}))
    session.history = [Round.from_dict(r) for r in data.get("rounds", [])]
    return session

"""Plain-English request -> TripSpec, with provenance for every field.

>>> req = parse_request("3 days from Chicago to Denver, March 16-18 2026, 2 people, $1,500", db)
>>> req.fields["budget"].value, req.fields["budget"].source
(1500.0, 'extractor')

Modes: ``"extractor"`` (the grounded extractor alone, milliseconds), ``"fused"`` (the extractor,
then the model asked only what the extractor cannot settle, its answer kept only above a measured
confidence threshold) and ``"llm"`` (the model alone fills every field, for comparison).
"""

from __future__ import annotations

import datetime as _dt

from tripsmt.planner.errors import SpecError
from tripsmt.planner.extract.request import (
    FIELDS,
    REQUIRED,
    WISHES,
    Field,
    ParsedRequest,
    RequestIssue,
    Question,
)

MODES = ("extractor", "llm", "fused")

__all__ = ["FIELDS", "MODES", "REQUIRED", "WISHES", "Field", "ParsedRequest", "RequestIssue", "Question", "parse_request"]


def parse_request(text: str, db, backend=None, mode: str = "extractor", today: _dt.date | None = None) -> ParsedRequest:
    """Parse ``text`` against ``db`` (a :class:`~tripsmt.planner.db.queries.TravelDB`)."""
    if mode not in MODES:
        raise SpecError(f"unknown parse mode {mode!r}", hint="one of: " + ", ".join(MODES))
    if mode == "extractor":
        from tripsmt.planner.extract.extractor import extract

        return extract(text, db, today=today)
    if backend is None:
        raise SpecError(f"{mode} mode needs a language-model backend", hint="pass --backend (e.g. llama-cpp), or use --mode extractor")
    if mode == "fused":
        from tripsmt.planner.extract.fuse import fused

        return fused(text, db, backend, today=today)
    from tripsmt.planner.extract.llm_only import llm_only

    return llm_only(text, db, backend, today=today)

"""The reference program of a spec, run in this process: every section's reference code, rendered
from the templates, executed over the section API (what the sandbox runs for a section the model
did not write). The tests use it to show that the API and the templates describe the very
problem the encoder builds from the spec (``solve`` encodes the spec directly)."""

from __future__ import annotations

from typing import Any

from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.spec import TripSpec
from tripsmt.planner.travel.api import TripCalls, namespace
from tripsmt.planner.travel.sections import travel_sections


def run_section(calls: TripCalls, names: dict[str, Any], section: str, code: str) -> None:
    """Run one section's (trusted) code; raises ApiError when the API refuses it."""
    calls.begin_section(section)
    exec(compile(code, f"<{section}>", "exec"), {"__builtins__": {}}, names)  # noqa: S102 - our own code
    calls.end_section()


def reference_program(spec: TripSpec, db: TravelDB) -> TripCalls:
    """The calls of ``spec``'s program written entirely by the reference code."""
    calls = TripCalls(db)
    names = namespace(calls)
    for section in travel_sections(spec, db):
        run_section(calls, names, section.name, section.reference_code)
    return calls

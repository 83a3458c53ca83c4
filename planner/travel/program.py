"""Running a travel program: section code over the section API, then the encoding it describes.

:func:`reference_program` runs the reference code of every section (rendered from the spec by
:mod:`tripsmt.planner.travel.sections`) in this process - it is our own code, with the spec's
values written as JSON literals - and is what :func:`tripsmt.planner.solve.solve` encodes with.
Model-written code never runs here: it runs in the code sandbox
(:mod:`tripsmt.planner.sandbox`), in a child process built by :func:`sandbox_namespace`, over the
same API.
"""

from __future__ import annotations

from typing import Any

from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.spec import TripSpec
from tripsmt.planner.travel.api import ApiError, Program, namespace
from tripsmt.planner.travel.sections import travel_sections

#: the builtins reference code may use (it uses none; the sandbox has its own allow-list)
_NO_BUILTINS: dict[str, Any] = {}


def run_section(program: Program, names: dict[str, Any], section: str, code: str) -> None:
    """Run one section's (trusted) code; raises :class:`ApiError` when the API refuses it."""
    program.begin_section(section)
    exec(compile(code, f"<{section}>", "exec"), {"__builtins__": _NO_BUILTINS}, names)  # noqa: S102 - our own code
    program.end_section()


def reference_program(spec: TripSpec, db: TravelDB) -> Program:
    """The program of ``spec`` written entirely by the reference code."""
    program = Program(db)
    names = namespace(program)
    for section in travel_sections(spec, db):
        try:
            run_section(program, names, section.name, section.reference_code)
        except ApiError as exc:
            from tripsmt.planner.errors import SpecError

            raise SpecError(f"the spec cannot be encoded: {exc}") from None
    return program


def encode_program(program: Program, solver, rules: str = "timeline") -> Any:
    """The Z3 encoding of the trip ``program`` describes, on ``solver`` (an empty Solver/Optimize),
    under ``rules`` (tripsmt.planner.rules)."""
    from tripsmt.planner.encode import encode
    from tripsmt.planner.encode.encoding import Encoding

    problem = Encoding(spec=program.spec(), db=program.db, solver=solver, candidates=program.candidates, rules=rules)
    return encode(problem)


def encode_spec(spec: TripSpec, db: TravelDB, solver, rules: str = "timeline") -> Any:
    """:func:`encode_program` of :func:`reference_program`: what ``solve`` encodes."""
    problem = encode_program(reference_program(spec, db), solver, rules=rules)
    # the encoding's spec is the one the code describes; keep the caller's identity fields
    problem.spec.idx, problem.spec.query, problem.spec.level = spec.idx, spec.query, spec.level
    return problem

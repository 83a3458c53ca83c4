"""The reference encoder: a query spec to Z3 constraints, section by section.

The nine sections of the paper run in this order (flights and driving list each leg's options
before the transportation-method section chooses among them). UnsatChristmas's extra rules
live in the sections they constrain: non-stop and airlines in ``flights``, attraction
categories in ``attractions``; its fixed meal and lodging prices in ``restaurants`` and
``accommodations``.
"""

from __future__ import annotations

from tripsmt.planner.encode import (
    accommodations,
    attractions,
    budget,
    dates,
    destinations,
    driving,
    flights,
    restaurants,
    transport,
)
from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.encode.encoding import Encoding
from tripsmt.planner.rules import TIMELINE
from tripsmt.planner.spec import TripSpec

#: (name, module) in encoding order; names are the paper's section names
SECTIONS = (
    ("destination cities", destinations),
    ("departure dates", dates),
    ("flights", flights),
    ("driving", driving),
    ("transportation methods", transport),
    ("restaurants", restaurants),
    ("attractions", attractions),
    ("accommodations", accommodations),
    ("budget", budget),
)


def encode(problem: Encoding) -> Encoding:
    """Run every section on ``problem`` (whose solver is empty) and return it."""
    for _, module in SECTIONS:
        module.encode(problem)
    return problem


def encode_spec(spec: TripSpec, db: TravelDB, solver, candidates: list[str] | None = None,
                rules: str = TIMELINE) -> Encoding:
    """The encoding of ``spec`` over ``db`` on ``solver`` (an empty Solver/Optimize); ``candidates``
    are the destination cities a program chose (None: from the spec, reachable ones first).

    A spec given as it is (no ``candidates``) has its places and rules checked first, as the
    section API checks a program's calls: a place the database lacks or a rule tripsmt does not
    know is a :class:`~tripsmt.planner.errors.SpecError`, never an encoding that silently ignores
    it. (What only the solver can decide - three cities in three days, say - is left to it.)
    ``rules`` is the rule set travel days follow (:mod:`tripsmt.planner.rules`)."""
    if candidates is None:
        spec.check_places(db.conn)
        spec._validate_local()  # the local constraints' vocabulary (spec.py's own check)
    return encode(Encoding(spec=spec, db=db, solver=solver, candidates=candidates, rules=rules))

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


def encode_spec(spec: TripSpec, db: TravelDB, solver, candidates: list[str] | None = None) -> Encoding:
    """The encoding of ``spec`` over ``db`` on ``solver`` (an empty Solver/Optimize); ``candidates``
    are the destination cities to choose from (None: from the spec, reachable ones first)."""
    return encode(Encoding(spec=spec, db=db, solver=solver, candidates=candidates))

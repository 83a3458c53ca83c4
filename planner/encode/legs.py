"""What the transportation sections share: legs, their candidate options and arrival times."""

from __future__ import annotations

from dataclasses import dataclass, field

import z3

from tripsmt.planner.db.queries import Drive, Flight
from tripsmt.planner.encode.encoding import ATTRACTION_NEW_CITY_BY, MEALS, Encoding


@dataclass
class TransportOption:
    """One way to do one leg: a given flight on a given day, or a drive / taxi on any day."""

    mode: str  # "flight" | "self-driving" | "taxi"
    leg: int
    origin: str
    destination: str
    cost: int  # cents, for the whole party
    arrival_minute: int  # minute of the day of travel (may exceed 1440)
    day: int | None = None  # flights only: day index
    flight: Flight | None = None
    drive: Drive | None = None
    var: z3.BoolRef | None = field(default=None, repr=False)


def city_pairs(p: Encoding, leg: int) -> list[tuple[str, str]]:
    """Every (from city, to city) a leg can connect, given the candidate destinations."""
    cands = p.v["candidates"]
    froms = [p.spec.org] if leg == 0 else cands
    tos = [p.spec.org] if leg == p.k else cands
    return [(a, b) for a in froms for b in tos if a != b]


def legs(p: Encoding) -> list[list[TransportOption]]:
    """The per-leg option lists (created on first use)."""
    return p.v.setdefault("legs", [[] for _ in range(p.k + 1)])


def add_option(p: Encoding, opt: TransportOption) -> TransportOption:
    """Register an option with its Bool and the structural facts it implies."""
    from tripsmt.planner.encode.destinations import slot_is

    opt.var = z3.Bool(f"leg[{opt.leg}]:{opt.mode}:{opt.origin}->{opt.destination}"
                      + (f"@{opt.day}:{opt.flight.flight_number}" if opt.flight else ""))
    facts = [slot_is(p, opt.leg - 1, opt.origin), slot_is(p, opt.leg, opt.destination)]
    if opt.day is not None:
        facts.append(p.v["leg_day"][opt.leg] == opt.day)
    p.add(z3.Implies(opt.var, z3.And(facts)))
    legs(p)[opt.leg].append(opt)
    return opt


def arrival_bucket(minute: int) -> tuple[bool, ...]:
    """The arrival facts the meal and attraction rules read; options alike here are interchangeable."""
    facts = []
    for _, new_before, old_after in MEALS:
        facts += [minute < new_before, minute > old_after]
    facts.append(minute <= ATTRACTION_NEW_CITY_BY)
    return tuple(facts)


def arrives(p: Encoding, leg: int, pred) -> z3.BoolRef:
    """True iff the chosen option of ``leg`` arrives at a minute satisfying ``pred``."""
    vs = [o.var for o in legs(p)[leg] if pred(o.arrival_minute)]
    return z3.Or(vs) if vs else z3.BoolVal(False)

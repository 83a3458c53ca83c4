"""What the transportation sections share: legs, their candidate options and arrival times."""

from __future__ import annotations

from dataclasses import dataclass, field

import z3

from tripsmt.planner.db.queries import Drive, Flight
from tripsmt.planner import terms
from tripsmt.planner.encode import timeline
from tripsmt.planner.encode.encoding import Encoding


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
    depart_minute: int = 0  # minute of the day it leaves
    minutes: int = 0  # time spent travelling (a flight's elapsed time, a drive's duration)
    #: where each travel-day item may be with this option (:func:`timeline.places`), set by add_option
    where: tuple[frozenset[str], ...] = ()
    vid: int = -1  # Z3's id of ``var``, read once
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

    opt.var = terms.boolean(f"leg[{opt.leg}]:{opt.mode}:{opt.origin}->{opt.destination}"
                            + (f"@{opt.day}:{opt.flight.flight_number}" if opt.flight else f"@{opt.depart_minute}"))
    opt.vid = opt.var.get_id()
    opt.where = timeline.places(p.rules, opt.depart_minute, opt.arrival_minute)
    facts = [slot_is(p, opt.leg - 1, opt.origin), slot_is(p, opt.leg, opt.destination)]
    if opt.day is not None:
        facts.append(p.v["leg_day"][opt.leg] == opt.day)
    p.add(terms.implies(opt.var, terms.and_(facts)))
    legs(p)[opt.leg].append(opt)
    return opt


def by_place(p: Encoding, leg: int, items: range | int) -> tuple[list, list, list]:
    """For each travel-day item index of ``items`` (:data:`timeline.ITEMS`): whether the chosen
    option of ``leg`` puts it in the city reached only, in the city left only, or nowhere (on the
    way), as three lists of Bools."""
    items = range(items) if isinstance(items, int) else items
    new_only = {i: [] for i in items}
    old_only = {i: [] for i in items}
    nowhere = {i: [] for i in items}
    lists = {frozenset(): nowhere, frozenset({timeline.NEW}): new_only, frozenset({timeline.OLD}): old_only}
    for o in legs(p)[leg]:
        for i in items:
            if o.where[i] in lists:  # either city: no constraint
                lists[o.where[i]][i].append(o.var)

    return ([terms.or_(new_only[i]) for i in items], [terms.or_(old_only[i]) for i in items],
            [terms.or_(nowhere[i]) for i in items])

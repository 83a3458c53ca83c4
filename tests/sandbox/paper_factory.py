"""A realistic factory for the sandbox tests: the paper's tool API over a database, z3 paper-style.

Trusted code, imported in the child: opens the database before the limits apply, as a real
factory must (after them no file can be opened).
"""

from __future__ import annotations

import math

from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.sandbox.guard import z3_names
from tripsmt.planner.tools.paper import toolbox


def make_namespace(args: dict):
    """``args``: ``db`` (path), ``origin``, ``cities``, ``selected``, ``query_json`` and the flags the
    paper-style test program reads (``only_flights``, ``room_type``, ``house_rule``)."""
    names = {**z3_names(), **toolbox(TravelDB(args["db"])), "math": math}
    names["SolverClass"] = names["Solver"]
    for key in ("origin", "cities", "selected", "query_json", "only_flights", "room_type", "house_rule"):
        names[key] = args.get(key)
    return names, {"check": check}


def check(ns: dict) -> dict:
    """Solve the program's solver ``s``; on sat, the chosen flights' numbers."""
    s = ns["s"]
    status = str(s.check())
    out: dict = {"status": status}
    if status == "sat":
        m = s.model()
        info, ends = ns["flight_info"], [ns["origin"], *ns["selected"], ns["origin"]]
        flights = []
        for i, idx in enumerate(ns["variables"]["flight_index"]):
            day = m.eval(ns["variables"]["departure_dates"][i], model_completion=True).as_long()
            f = info.flight(ends[i], ends[i + 1], day, m.eval(idx, model_completion=True).as_long())
            flights.append(f.flight_number if f else None)
        out["flights"] = flights
    return out

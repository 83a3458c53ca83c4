"""A toy namespace factory for the sandbox tests (trusted code, imported in the child).

``make_namespace(args)`` injects a tiny hotel API whose state is private, a list of cities, a
``variables`` dict and z3's names paper-style, plus what a careless factory might inject (a
module, a path, a database connection, an object whose attributes are such things) so the tests
can show the runtime guard stops each. The finishers let the parent solve, read values back,
and probe the child's limits.
"""

from __future__ import annotations

import ctypes
import os
import resource
import socket
import sqlite3
import time
from pathlib import Path

from tripsmt.planner.sandbox.guard import z3_names
from tripsmt.planner.sandbox.policy import GeneratedCodeError


class Hotels:
    """A planner-like API object: public methods over private rows."""

    def __init__(self, rows: list[dict]):
        self._rows = rows
        self._secret = "private state"

    def run(self, city: str) -> list[dict]:
        return [dict(r) for r in self._rows if r["city"] == city]

    def prices(self, city: str) -> list[int]:
        return [r["price"] for r in self._rows if r["city"] == city]

    def __repr__(self) -> str:
        return f"<Hotels: {len(self._rows)} rows>"


ROWS = [
    {"name": "Alpha Inn", "city": "Alpha", "price": 70},
    {"name": "Alpha Loft", "city": "Alpha", "price": 120},
    {"name": "Beta Room", "city": "Beta", "price": 50},
]


class Careless:
    """What a careless API might expose as public attributes; the guard must not hand them out."""

    mod = os
    shell = os.system
    where = Path("/tmp")
    conn = sqlite3.connect(":memory:", check_same_thread=False)


def make_namespace(args: dict):
    """The toy namespace; ``args["cities"]`` replaces the default city list."""
    names = {"cities": list(args.get("cities", ["Alpha", "Beta"])), "Hotels": Hotels(ROWS),
             "variables": {}, "Careless": Careless(), **z3_names(),
             # injected by mistake: the guard stops attribute access on each
             "leaked_module": os, "leaked_path": Path("/tmp/tripsmt-sandbox-canary"),
             "leaked_conn": sqlite3.connect(":memory:")}
    return names, FINISHERS


def solve(ns: dict, var: str = "s") -> dict:
    solver = ns[var]
    status = str(solver.check())
    out = {"status": status}
    if status == "sat":
        m = solver.model()
        out["model"] = {str(d): str(m[d]) for d in m.decls()}
    return out


def value(ns: dict, name: str):
    return ns[name]


def names(ns: dict) -> list[str]:
    return sorted(ns)


def probe(ns: dict) -> dict:
    limits = {name: list(resource.getrlimit(getattr(resource, name)))
              for name in ("RLIMIT_AS", "RLIMIT_FSIZE", "RLIMIT_NOFILE", "RLIMIT_NPROC", "RLIMIT_CORE",
                           "RLIMIT_CPU")}
    return {"limits": limits, "cwd": os.getcwd(), "env": dict(os.environ), "pid": os.getpid(),
            "pgid": os.getpgid(0), "sid": os.getsid(0)}


def try_open(ns: dict, path: str, mode: str = "r") -> str:
    try:
        with open(path, mode) as fh:
            if "w" in mode or "a" in mode:
                fh.write("written by the sandbox")
        return "opened"
    except OSError as exc:
        return f"{type(exc).__name__}: {exc.strerror}"


def try_socket(ns: dict) -> str:
    try:
        socket.socket(socket.AF_INET, socket.SOCK_STREAM).close()
        return "created"
    except OSError as exc:
        return f"{type(exc).__name__}: {exc.strerror}"


def fork_many(ns: dict, n: int) -> dict:
    """Fork ``n`` sleeping children (trusted code standing in for an escape that reached fork)."""
    pids, error = [], None
    for _ in range(n):
        try:
            pid = os.fork()
        except OSError as exc:
            error = f"{type(exc).__name__}: {exc.strerror}"
            break
        if pid == 0:
            time.sleep(120)
            os._exit(0)
        pids.append(pid)
    return {"forked": pids, "error": error}


def sleep(ns: dict, seconds: float) -> float:
    time.sleep(seconds)
    return seconds


def crash(ns: dict) -> None:
    ctypes.string_at(0)


def not_json(ns: dict):
    return {"obj": object()}


def boom(ns: dict):
    raise ValueError("boom")


def unusable(ns: dict):
    """What a finisher does when the sections' work cannot be finished (their fault, not its own)."""
    if "s" not in ns:
        raise GeneratedCodeError("the sections made no solver 's'")
    return "usable"


FINISHERS = {f.__name__: f for f in (solve, value, names, probe, try_open, try_socket, fork_many, sleep,
                                     crash, not_json, boom, unusable)}

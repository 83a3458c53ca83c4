"""Test-only entry point: the sandbox child's OS walls around *raw* Python, to prove each wall alone.

It puts up walls with the very function the child uses (:func:`tripsmt.planner.sandbox.walls.apply_walls`,
same order, same steps; ``only`` picks which), then runs the given code with ``exec`` - no Python
guard, no allow-list, no rlimits - so whatever the code is stopped by, the OS stopped it.

No command, option or environment variable of tripsmt reaches it: it lives under ``tests/`` (not
installed) and only ``tests/sandbox/test_walls.py`` runs it, as ``python -m tests.sandbox.raw_walls``
in a fresh work folder. Input: one JSON line ``{"walls": [...], "code": "...", "context": {...}}``
(and ``"machine"``: pretend to be another architecture, to see the walls degrade);
output: one JSON line ``{"walls": {...}, "result": {...}}`` where ``result`` is what the code put
in its ``result`` dict (``attempt(fn)`` gives ``"ok"`` or the error's class and text).
"""

from __future__ import annotations

import ctypes
import encodings.idna  # noqa: F401 - socket's host names need it, and the child's user may not read the library
import json
import os
import socket  # imported before the walls, for the code (Landlock lets nothing be opened after)
import subprocess
import sys
import threading

from tripsmt.planner.sandbox import walls


def attempt(fn) -> str:
    try:
        fn()
    except OSError as exc:
        return f"{type(exc).__name__}: {exc.strerror or exc}"
    return "ok"


_LIBC = ctypes.CDLL(None, use_errno=True)


def c_call(name: str, *args) -> None:
    """Call the C library's ``name`` (``mount``, ``unshare``, ...); OSError when it fails."""
    if getattr(_LIBC, name)(*args) != 0:
        code = ctypes.get_errno()
        raise OSError(code, os.strerror(code))


def main() -> None:
    order = json.loads(sys.stdin.readline())
    if order.get("machine"):
        walls.linux.MACHINE = order["machine"]
    state = walls.apply_walls(os.getcwd(), os.getppid(), only=order["walls"])
    namespace = {"result": {}, "attempt": attempt, "c_call": c_call, "workdir": os.getcwd(), "os": os,
                 "socket": socket, "subprocess": subprocess, "threading": threading, **order.get("context", {})}
    exec(order["code"], namespace)  # noqa: S102 - raw on purpose: only the OS walls stand
    sys.stdout.write(json.dumps({"walls": state, "result": namespace["result"]}) + "\n")


if __name__ == "__main__":
    main()

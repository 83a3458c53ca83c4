"""What this machine gives the code sandbox (``tripsmt doctor``).

:func:`examine` starts a real sandbox child with an empty namespace and reports what it reported:
each wall of :data:`~tripsmt.planner.sandbox.walls.WALLS`, whether it stands here and, when it
does not, why; the limits it applied; how long it took to start. Nothing is guessed from the
kernel's version: a wall stands when the child put it up.
"""

from __future__ import annotations

import os
import platform
import sys
from importlib import metadata
from typing import Any

from tripsmt.planner.sandbox import linux
from tripsmt.planner.sandbox.session import SandboxLimits, SandboxSession
from tripsmt.planner.sandbox.walls import WALLS

EMPTY_FACTORY = "tripsmt.planner.sandbox.child:empty_namespace"


def _landlock() -> int | str:
    try:
        return linux.landlock_abi()
    except OSError as exc:
        return f"none ({exc.strerror})"


def _version(package: str) -> str | None:
    try:
        return metadata.version(package)
    except metadata.PackageNotFoundError:
        return None


def examine(limits: SandboxLimits | None = None) -> dict[str, Any]:
    """The machine's sandbox, as JSON: ``{"sandbox": {"walls": …, "limits": …}, "system": …}``.
    A child that cannot start raises :class:`~tripsmt.planner.sandbox.session.SandboxError`."""
    with SandboxSession(EMPTY_FACTORY, {}, limits=limits or SandboxLimits()) as box:
        walls = {name: box.walls[name] for name in WALLS if name in box.walls}
        sandbox = {"walls": walls, "standing": [n for n, w in walls.items() if w["stands"]],
                   "not_standing": [n for n, w in walls.items() if not w["stands"]],
                   "limits": box.applied_limits, "start_seconds": round(box.start_seconds or 0.0, 3)}
    system = {"os": platform.system(), "kernel": platform.release(), "machine": platform.machine(),
              "python": sys.version.split()[0], "z3": _version("z3-solver"), "uid": os.geteuid(),
              "landlock_abi": _landlock() if linux.LINUX else None}
    return {"sandbox": sandbox, "system": system}

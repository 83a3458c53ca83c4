"""The sandbox for untrusted generated code (a local model writes one planning section at a time).

* :func:`check_code` - the static allow-list (syntax, names, imports, attributes); usable alone;
* :class:`SandboxSession` - a child process holding one namespace, made by a trusted factory:
  ``run`` a section in it (checked again, attribute reads guarded at run time), ``finish`` by
  calling a trusted finisher;
* :class:`SandboxLimits`, :class:`RunResult`, and the errors :class:`CodeRejected`,
  :class:`SandboxError` (:class:`FinishError`), :class:`FinisherBug` (trusted code in the child
  raised: an internal error), and :class:`GeneratedCodeError` for finishers to raise when the
  generated code left something unusable.

The guard and the child (:mod:`.guard`, :mod:`.child`) run only in the child process; importing
this package does not import z3. The names are loaded on first use, so the child, which imports
``.child`` through this package, does not pay for the parent's side. See docs/sandbox.md.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

_WHERE = {
    "SAFE_BUILTINS": "policy",
    "Z3_NAMES": "policy",
    "CodeRejected": "policy",
    "GeneratedCodeError": "policy",
    "check_code": "policy",
    "FinishError": "session",
    "FinisherBug": "session",
    "RunResult": "session",
    "SandboxError": "session",
    "SandboxLimits": "session",
    "SandboxSession": "session",
}

__all__ = [
    "SAFE_BUILTINS",
    "Z3_NAMES",
    "CodeRejected",
    "FinishError",
    "FinisherBug",
    "GeneratedCodeError",
    "RunResult",
    "SandboxError",
    "SandboxLimits",
    "SandboxSession",
    "check_code",
]

if TYPE_CHECKING:  # pragma: no cover - for type checkers and editors
    from tripsmt.planner.sandbox.policy import SAFE_BUILTINS, Z3_NAMES, CodeRejected, GeneratedCodeError, check_code
    from tripsmt.planner.sandbox.session import (
        FinishError,
        FinisherBug,
        RunResult,
        SandboxError,
        SandboxLimits,
        SandboxSession,
    )


def __getattr__(name: str):
    if name in _WHERE:
        value = getattr(importlib.import_module(f"{__name__}.{_WHERE[name]}"), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted({*globals(), *_WHERE})

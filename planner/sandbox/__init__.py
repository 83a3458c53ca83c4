"""The sandbox for untrusted generated code (a local model writes one planning section at a time).

* :func:`check_code` - the static allow-list (syntax, names, imports, attributes); usable alone;
* :class:`SandboxSession` - a child process holding one namespace, made by a trusted factory:
  ``run`` a section in it (checked again, attribute reads guarded at run time), ``finish`` by
  calling a trusted finisher;
* :class:`SandboxLimits`, :class:`RunResult`, and the errors :class:`CodeRejected`,
  :class:`SandboxError` (:class:`FinishError`).

The guard and the child (:mod:`.guard`, :mod:`.child`) run only in the child process; importing
this package does not import z3. See docs/sandbox.md for what is guaranteed and what is not.
"""

from tripsmt.planner.sandbox.policy import (
    SAFE_BUILTINS,
    Z3_NAMES,
    CodeRejected,
    check_code,
)
from tripsmt.planner.sandbox.session import (
    FinishError,
    RunResult,
    SandboxError,
    SandboxLimits,
    SandboxSession,
)

__all__ = [
    "SAFE_BUILTINS",
    "Z3_NAMES",
    "CodeRejected",
    "FinishError",
    "RunResult",
    "SandboxError",
    "SandboxLimits",
    "SandboxSession",
    "check_code",
]

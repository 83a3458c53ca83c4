"""Interactive plan repair (the paper's Section 3.4): why no plan exists, what to change, a dialogue.

* :mod:`~tripsmt.planner.repair.reasons` - the unsat core as plain sentences grounded in the data;
* :mod:`~tripsmt.planner.repair.suggest` - minimal, solver-checked, verified suggestions;
* :mod:`~tripsmt.planner.repair.reply` - reading the user's answer;
* :mod:`~tripsmt.planner.repair.agent` - the model's bounded part (info tools, Analyze, Suggest);
* :mod:`~tripsmt.planner.repair.dialogue` - the session engine (pluggable I/O and re-solve);
* :mod:`~tripsmt.planner.repair.users` - the paper's mimic users; :mod:`~.session` - save/resume.

Everything works without a model (rules + solver); a model only ranks the solver's options and
helps read replies. :func:`repair_interactively` is the one call ``tripsmt plan`` makes on an
unsatisfiable request.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any


def repair_interactively(
    result: Any,
    db_path: str | Path,
    *,
    io: Any = None,
    resolve: Callable[[Any], Any] | None = None,
    backend: Any = None,
    max_rounds: int = 10,
    save: str | Path | None = None,
    rules: str = "timeline",
):
    """Open a repair session on an unsat (or undecided) :class:`~tripsmt.planner.solve.SolveResult`.

    ``io`` defaults to the terminal; ``resolve(spec) -> SolveResult`` re-solves a changed request
    (default: the reference encoder and the verifier). Returns the session's
    :class:`~tripsmt.planner.repair.dialogue.Outcome` (``outcome.solved`` only for a verified plan).
    """
    from tripsmt.planner.repair.dialogue import RepairSession
    from tripsmt.planner.repair.terminal import ConsoleIO

    session = RepairSession(result.spec, db_path, io=io if io is not None else ConsoleIO(), resolve=resolve,
                            backend=backend, max_rounds=max_rounds, save_path=save, result=result, rules=rules)
    return session.run()


__all__ = ["repair_interactively"]

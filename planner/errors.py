"""One exception hierarchy, and the exit codes of the command line.

Every error a user can cause is a :class:`TripsmtError` carrying a one-line hint. The CLI turns
it into ``error: <message>`` plus ``hint: <hint>`` and the exit code of its class, never a
traceback. :data:`EXIT_CODES` is the one table of exit codes: ``tripsmt --help`` and the README
print it, and the tests check that both agree with it.
"""

from __future__ import annotations

from enum import IntEnum


class ExitCode(IntEnum):
    """What the ``tripsmt`` process's exit status means."""

    OK = 0
    NO_PLAN = 1
    BAD_INPUT = 2
    DATABASE = 3
    UNDECIDED = 4
    MODEL = 5
    UNVERIFIED = 6
    ENDED = 7  # the person stopped at a question: not an error
    INTERNAL = 70  # EX_SOFTWARE of sysexits.h
    INTERRUPTED = 130  # 128 + SIGINT, as shells report Ctrl-C


#: exit code -> what it means, in the words ``--help`` and the README use
EXIT_CODES: dict[ExitCode, str] = {
    ExitCode.OK: "success (solve: a plan that passed independent verification)",
    ExitCode.NO_PLAN: "no plan exists: the solver proved it (the clashing constraints are shown)",
    ExitCode.BAD_INPUT: "bad input: a spec, query file, plan file, option or argument",
    ExitCode.DATABASE: "database problem: missing, corrupt or of another schema; an import failed",
    ExitCode.UNDECIDED: "solver undecided (timeout or unknown): neither a plan nor a proof that none exists",
    ExitCode.MODEL: "language model or code sandbox problem: no model file, a backend or server that fails, a sandbox that died",
    ExitCode.UNVERIFIED: "the solver's plan failed independent verification",
    ExitCode.ENDED: "you stopped at a question before anything was planned: 'n' to 'Plan this trip?', or Ctrl-D",
    ExitCode.INTERNAL: "internal error (a bug): `tripsmt --debug …` shows the traceback",
    ExitCode.INTERRUPTED: "interrupted (Ctrl-C or SIGTERM); a bench writes what it solved so far",
}


def was_interrupted(reason: str | None, seconds: float | None, limit: float | None) -> bool:
    """Did Ctrl-C stop a Z3 check that answered unknown for ``reason`` after ``seconds`` (of a
    time limit of ``limit``)? Z3 catches SIGINT itself while a check runs, so Python never sees the
    KeyboardInterrupt; and it says "canceled" both for Ctrl-C and for its own time limit: a check
    cancelled well before its limit was interrupted, one cancelled at the limit timed out."""
    if reason == "interrupted from keyboard":
        return True
    if reason != "canceled":
        return False
    return seconds is not None and limit is not None and seconds < 0.9 * limit


def raise_if_cancelled(result, limit: float | None) -> None:
    """Ctrl-C reached Z3 during ``result``'s check (a solve with time limit ``limit``): go on as
    Python would have (KeyboardInterrupt). A check that ran out of time stays undecided. A plan
    whose search for a better one was cancelled so (its ``reason_unknown``) was interrupted too."""
    if getattr(result, "status", None) in ("unknown", "sat") and was_interrupted(
            str(getattr(result, "reason_unknown", "") or ""), getattr(result, "solve_seconds", None), limit):
        raise KeyboardInterrupt


class TripsmtError(Exception):
    """Base of every error tripsmt reports to a user (bad input unless a subclass says otherwise)."""

    exit_code: ExitCode = ExitCode.BAD_INPUT

    def __init__(self, message: str, hint: str | None = None):
        super().__init__(message)
        self.message = message
        self.hint = hint

    def __str__(self) -> str:  # pragma: no cover - trivial
        return self.message


class DatabaseError(TripsmtError):
    """The database file is missing, corrupt, or of another schema version."""

    exit_code = ExitCode.DATABASE


class ImportFailure(TripsmtError):
    """A source folder cannot be imported (missing files, unreadable CSV)."""

    exit_code = ExitCode.DATABASE


class SpecError(TripsmtError):
    """A query spec is malformed or names something the database does not know."""

    exit_code = ExitCode.BAD_INPUT


class PlanFormatError(TripsmtError):
    """A plan file cannot be read at all (not JSON lines, wrong shape)."""

    exit_code = ExitCode.BAD_INPUT


class Ended(TripsmtError):
    """The person stopped at a question (declined, or the input ended): not an error, nothing done."""

    exit_code = ExitCode.ENDED


class FileError(TripsmtError):
    """A file cannot be read as text (missing, a folder, binary, not UTF-8) or written."""

    exit_code = ExitCode.BAD_INPUT


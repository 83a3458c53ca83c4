"""Errors of the language-model layer: all :class:`TripsmtError` subclasses with a hint.

They exit with code 5 ("the language model could not be used"), a code no other part of
tripsmt uses, so a script can tell a missing model from a trip without a plan.
"""

from __future__ import annotations

from tripsmt.planner.errors import ExitCode, TripsmtError


class LLMError(TripsmtError):
    """Base of the language-model errors."""

    exit_code = ExitCode.MODEL


class GrammarError(LLMError):
    """A grammar (GBNF text, a builder's input or a JSON schema) is invalid."""


class ModelNotFound(LLMError):
    """No model file could be resolved (``--model``, ``$TRIPSMT_MODEL``, the bundled package)."""


class BackendUnavailable(LLMError):
    """A backend cannot run here: a missing dependency, a server that does not answer."""


class UnknownBackend(LLMError):
    """A backend name the registry does not know."""

    exit_code = 2


class StubMiss(LLMError):
    """The stub backend has no recorded transcript for a call."""


class ScoreUnsupported(LLMError):
    """The backend (or its server) cannot score options; callers fall back to a grammar."""


class GenerationError(LLMError):
    """A backend answered but the answer is unusable (a server that ignored the grammar, …)."""

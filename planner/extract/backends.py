"""Opening a language-model backend for the fused and llm modes (through the backend registry)."""

from __future__ import annotations

from tripsmt.planner.errors import SpecError


def open_backend(name: str, model: str | None = None):
    """The backend registered as ``name`` (``llama-cpp``, ``stub``, ``openai-local``), for ``model``."""
    try:
        from tripsmt.planner.llm import registry
    except ImportError:
        raise SpecError(
            f"backend {name!r} is not available: this tripsmt has no language-model backends installed",
            hint="use --mode extractor (no model needed)",
        ) from None
    options = {"model": model} if model else {}
    return registry.get_backend(name, **options)

"""Backends by name. Adding one is a module with a class implementing
:class:`~tripsmt.planner.llm.base.Backend` and one line in :data:`BACKENDS`."""

from __future__ import annotations

from dataclasses import dataclass
from importlib import import_module
from pathlib import Path
from typing import Any

from tripsmt.planner.llm.base import Backend
from tripsmt.planner.llm.errors import UnknownBackend


@dataclass(frozen=True)
class BackendEntry:
    name: str
    target: str  # "module:Class", imported only when the backend is used
    summary: str
    #: the command-line options (``open_backend``'s keywords) this backend's constructor takes
    options: tuple[str, ...] = ()


BACKENDS: dict[str, BackendEntry] = {
    e.name: e
    for e in (
        BackendEntry("stub", "tripsmt.planner.llm.stub:StubBackend",
                     "replays transcripts recorded from a real model (CI, tests)"),
        BackendEntry("llama-cpp", "tripsmt.planner.llm.llama_cpp:LlamaCppBackend",
                     "a local GGUF model through llama-cpp-python (the default)", ("model", "progress")),
        BackendEntry("openai-local", "tripsmt.planner.llm.openai_local:OpenAILocalBackend",
                     "a model server on this machine (llama-server, Ollama, or an OpenAI /v1/completions server)",
                     ("model", "url", "allow_remote")),
        BackendEntry("random", "tripsmt.planner.llm.chance:RandomBackend",
                     "chance: the same constrained walk, each choice uniform among the tokens the grammar allows "
                     "(seeded; a calibration baseline, not a model)", ("model", "progress")),
    )
}

DEFAULT_BACKEND = "llama-cpp"


def backend_names() -> list[str]:
    return list(BACKENDS)


def backend_class(name: str) -> type:
    entry = BACKENDS.get(name)
    if entry is None:
        raise UnknownBackend(f"unknown backend {name!r}", hint=f"choose one of: {', '.join(BACKENDS)}")
    module, _, cls = entry.target.partition(":")
    return getattr(import_module(module), cls)


def get_backend(name: str, *, record: bool = False, record_dir: str | Path | None = None, **options: Any) -> Backend:
    """The backend called ``name``, built with ``options``; with ``record=True`` wrapped in a
    recorder that writes stub transcripts (under ``record_dir``, default models/stub)."""
    backend = backend_class(name)(**options)
    if record:
        if name == "stub":
            raise UnknownBackend("--record needs a real backend, not the stub", hint="use --backend llama-cpp --record")
        from tripsmt.planner.llm.stub import RecordingBackend

        backend = RecordingBackend(backend, record_dir)
    return backend


def open_backend(name: str = DEFAULT_BACKEND, *, record: bool = False, **cli_options: Any) -> Backend:
    """A backend from command-line options (``model``, ``url``, ``allow_remote``, ``progress``):
    each backend gets the ones it takes (the stub ignores ``--model``); None means unset."""
    entry = BACKENDS.get(name)
    if entry is None:
        backend_class(name)  # raises UnknownBackend with the list
    given = {k: v for k, v in cli_options.items() if v is not None and v is not False}
    return get_backend(name, record=record, **{k: v for k, v in given.items() if k in entry.options})

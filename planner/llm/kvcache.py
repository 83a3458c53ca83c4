"""A cross-process cache of evaluated prompt prefixes (llama.cpp KV state files).

Each tripsmt run is a new process, and a cold 1k-token few-shot prefix takes seconds to
evaluate on two cores, while llama.cpp's C API writes or reads the same state in milliseconds
(measured on Gemma 3 270M, 1,136 tokens, busy machine: 12.6 s to evaluate, 0.007 s to save, 0.012 s
to load an 11 MB file; logits identical after the load). Python-side ``Llama.save_state`` is slow
because it copies a batch × vocabulary float buffer; this uses ``llama_state_seq_save_file`` /
``llama_state_seq_load_file`` instead.

One entry per prompt template (and model file): the state of the last prompt evaluated for
that template, with its tokens. A new prompt of the template loads it when it shares a long
enough token prefix with it, and cuts the cache back to that shared prefix; the rest is
evaluated as usual. Entries live under ``~/.cache/tripsmt/kv/<model key>/``; at most
``MAX_FILES`` per model are kept (least recently used go first).
"""

from __future__ import annotations

import ctypes
import hashlib
import os
import re
from pathlib import Path

try:
    import numpy as np
except ImportError:  # numpy comes with llama-cpp-python; without both, the backend
    np = None  # says it is unavailable (BackendUnavailable) instead of failing on import
from tripsmt.planner.llm.models import cache_dir

MAX_FILES = 48
#: a disk entry is used only when it saves at least this many tokens over the in-memory cache
MIN_GAIN = 32
#: prefixes shorter than this are not worth a file
MIN_PREFIX = 64


def model_key(path: Path) -> str:
    import llama_cpp

    st = path.stat()
    raw = f"{path.resolve()}|{st.st_size}|{st.st_mtime_ns}|{llama_cpp.__version__}"
    return hashlib.sha256(raw.encode()).hexdigest()[:16]


class PrefixCache:
    def __init__(self, model_path: Path, folder: Path | None = None):
        self.folder = (folder or cache_dir() / "kv") / model_key(model_path)
        self.hits = self.saves = 0

    def _paths(self, template: str) -> tuple[Path, Path]:
        slug = re.sub(r"[^A-Za-z0-9_.-]+", "-", template)[:60]
        digest = hashlib.sha256(template.encode()).hexdigest()[:12]
        return self.folder / f"{slug}-{digest}.state", self.folder / f"{slug}-{digest}.tokens.npy"

    def saved_tokens(self, template: str) -> np.ndarray | None:
        state, toks = self._paths(template)
        if not (state.is_file() and toks.is_file()):
            return None
        try:
            return np.load(toks)
        except (OSError, ValueError):
            return None

    def load(self, ctx, template: str, capacity: int) -> list[int] | None:
        """Load the template's state into sequence 0 of ``ctx``; its tokens, or None."""
        import llama_cpp

        state, _ = self._paths(template)
        out = (llama_cpp.llama_token * capacity)()
        count = ctypes.c_size_t(0)
        size = llama_cpp.llama_state_seq_load_file(ctx, str(state).encode(), 0, out, capacity, ctypes.byref(count))
        if size == 0:  # another llama.cpp version, a truncated file, a context too small
            self.drop(template)
            return None
        os.utime(state)
        self.hits += 1
        return list(out[: count.value])

    def save(self, ctx, template: str, tokens: list[int]) -> None:
        """Write the state and its tokens (each atomically: the tokens land first, then the state
        that names them); a cache that cannot be written is no error."""
        import llama_cpp

        from tripsmt.planner.errors import FileError
        from tripsmt.planner.files import atomic_path

        state, toks = self._paths(template)
        arr = (llama_cpp.llama_token * len(tokens))(*tokens)
        try:
            with atomic_path(state, "prefix cache") as tmp_state:
                if not llama_cpp.llama_state_seq_save_file(ctx, str(tmp_state).encode(), 0, arr, len(tokens)):
                    raise _NotSaved
                with atomic_path(toks, "prefix cache") as tmp_toks, open(tmp_toks, "wb") as fh:
                    np.save(fh, np.asarray(tokens, dtype=np.int32))
        except (_NotSaved, FileError, OSError):
            return
        self.saves += 1
        self._prune()

    def drop(self, template: str) -> None:
        for path in self._paths(template):
            path.unlink(missing_ok=True)

    def _prune(self) -> None:
        states = sorted(self.folder.glob("*.state"), key=lambda p: p.stat().st_mtime)
        for old in states[:-MAX_FILES]:
            old.unlink(missing_ok=True)
            old.with_name(old.name[: -len(".state")] + ".tokens.npy").unlink(missing_ok=True)


class _NotSaved(Exception):
    """llama.cpp did not write the state file."""

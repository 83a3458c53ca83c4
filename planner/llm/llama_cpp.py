"""The ``llama-cpp`` backend: a local GGUF model through llama-cpp-python.

What makes it fast enough for ~10-20 questions per request on two cores:

* **one context per process**: the loaded model and its KV cache are kept (one engine per
  model file and settings), and a prompt that starts with the previous prompt's tokens
  evaluates only the new tokens (few-shot prefix first, the varying part last);
* **fast constrained decoding** (:mod:`tripsmt.planner.llm.constrain`): grammars without
  recursion are matched byte by byte against the vocabulary (top-k by logit first), and text the
  grammar forces is evaluated in one batch without sampling. Recursive grammars, and JSON
  schemas outside the regular subset, fall back to llama.cpp's own grammar sampler;
* **score**: the prompt once, then each option's tokens in one batch (options sharing a token
  prefix share its evaluation), summing log-softmax over the option's tokens.

Deterministic: greedy argmax (temperature 0), seed 0. The model is loaded on first use
(``load()`` to do it early), reporting through ``progress(message, seconds)``.
"""

from __future__ import annotations

import ctypes
import json
import os
import signal
import sys
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from typing import Any

try:
    import numpy as np
except ImportError:  # numpy comes with llama-cpp-python; without both, the backend
    np = None  # says it is unavailable (BackendUnavailable) instead of failing on import
from tripsmt.planner.llm.base import MAX_TOKENS, Completion, Grammar, ModelInfo, Prompt, Scores, cut_at_stop, stopped
from tripsmt.planner.llm.constrain import TOP_K, Vocabulary, pick
from tripsmt.planner.llm.errors import BackendUnavailable, GenerationError, GrammarError
from tripsmt.planner.llm.grammar import (
    DEAD,
    Matcher,
    NotRegular,
    compile_grammar,
    from_json_schema,
    validate,
)
from tripsmt.planner.llm.kvcache import MIN_GAIN, MIN_PREFIX, PrefixCache, model_key
from tripsmt.planner.llm.models import (
    ResolvedModel,
    cache_dir,
    read_gguf,
    resolve_model,
)

Progress = Callable[[str, "float | None"], None]

#: context sizes grow in steps of this many tokens (a bigger context costs KV memory: ~18 KB a
#: token for Gemma 3 270M)
CTX_STEP = 1024
MIN_CTX = 4096  # a planning request grows its prompt section by section: a resize re-evaluates all of it


def _cores() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        return os.cpu_count() or 1


_AUTO_THREADS: list[int] = []


def auto_threads() -> int:
    """Threads = the cores not already busy (at least one), decided once per process (before
    this process adds load of its own), so that every backend of the process shares one engine.

    Measured on a 2-core machine: idle, 2 threads beat 1 (255 vs 179 prompt tok/s); with the
    load average at 5-6, 1 thread evaluated prompts twice as fast as 2 (109 vs 57 tok/s), since
    llama.cpp's threads wait for each other at every layer.
    """
    if not _AUTO_THREADS:
        cores = _cores()
        try:
            load = os.getloadavg()[0]
        except OSError:  # pragma: no cover
            load = 0.0
        _AUTO_THREADS.append(max(1, min(cores, cores - int(load + 0.5) + 1)))
    return _AUTO_THREADS[0]


def _env_threads(value: str) -> int:
    """``$TRIPSMT_THREADS``: a count of threads, 1 to 1024."""
    from tripsmt.planner import limits
    from tripsmt.planner.errors import TripsmtError

    return limits.whole(value, "$TRIPSMT_THREADS", 1, 1024, TripsmtError)


def _import_llama():
    try:
        import llama_cpp
    except ImportError:
        raise BackendUnavailable(
            "the llama-cpp and random backends need llama-cpp-python (the random one reads the model's "
            "vocabulary with it), which is not installed",
            hint="pip install 'tripsmt[llm]' (or use --backend stub / openai-local)",
        ) from None
    if not _QUIET_LOG:
        # llama.cpp's log lines would land in tripsmt's output: keep errors, except the note about
        # the sliding-window cache that llama.cpp logs as an error at every Gemma 3 load, and the
        # context-size note of a vocabulary-only load (which has no context to overflow)
        @llama_cpp.llama_log_callback
        def errors_only(level: int, text: bytes, user_data: ctypes.c_void_p) -> None:
            if (level == 3 and not any(note in text for note in _QUIET_NOTES)) or os.environ.get("TRIPSMT_LLAMA_LOG"):
                sys.stderr.write(text.decode("utf-8", errors="replace"))

        _QUIET_LOG.append(errors_only)  # the callback must outlive every call into llama.cpp
        llama_cpp.llama_log_set(errors_only, ctypes.c_void_p(0))
    return llama_cpp


_QUIET_LOG: list[Any] = []
_QUIET_NOTES = (b"full-size SWA cache", b"possible training context overflow")


@contextmanager
def _abortable_load(lib) -> Iterator[None]:
    """Ctrl-C while llama.cpp loads a model stops the load at once (``KeyboardInterrupt``);
    ``lib`` is llama-cpp-python's ctypes module (``llama_cpp.llama_cpp``).

    Left alone it is lost: Python raises it inside whichever ctypes callback runs next (llama.cpp
    logs hundreds of lines while loading), and ctypes swallows exceptions raised in callbacks,
    so the load, and the plan, ran on. Here SIGINT only sets a flag, and llama.cpp's load-progress
    callback (called as the tensors load) answers "stop" once it is set; the interrupt is raised
    when the load returns. Outside the main thread no handler can be set and nothing changes.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    stop: list[int] = []
    progress = lib.llama_progress_callback(lambda fraction, user_data: not stop)
    defaults = lib.llama_model_default_params

    def params():  # llama-cpp-python's Llama() takes no progress callback: it is set on its params
        p = defaults()
        p.progress_callback = progress
        return p

    previous = signal.signal(signal.SIGINT, lambda signum, frame: stop.append(signum))
    lib.llama_model_default_params = params
    try:
        yield
    except (ValueError, RuntimeError, OSError):
        if stop:  # the load was stopped on purpose
            raise KeyboardInterrupt from None
        raise
    finally:
        lib.llama_model_default_params = defaults
        signal.signal(signal.SIGINT, previous if previous is not None else signal.default_int_handler)
    if stop:
        raise KeyboardInterrupt


class _Engine:
    """A loaded model with one context; the KV cache holds ``llm.input_ids[:llm.n_tokens]``."""

    def __init__(self, model: ResolvedModel, *, n_ctx: int, n_batch: int, threads: int, threads_batch: int,
                 seed: int, progress: Progress | None, prefix_cache: bool):
        _import_llama()  # a clear error before anything else needs the library
        self.model = model
        self.n_batch = n_batch
        self.threads, self.threads_batch, self.seed = threads, threads_batch, seed
        self.load_seconds = 0.0
        self.llm: Any = None
        self.vocab: Vocabulary | None = None
        self.stats = {"prompt_tokens": 0, "cached_tokens": 0, "evaluated_tokens": 0, "forced_tokens": 0,
                      "sampled_tokens": 0, "vocabulary_scans": 0, "fallback_grammar_calls": 0, "context_resizes": 0,
                      "prefix_cache_loads": 0, "prefix_cache_saves": 0}
        self.prefix_cache = PrefixCache(model.path) if prefix_cache else None
        self._load(n_ctx, progress)

    def _load(self, n_ctx: int, progress: Progress | None) -> None:
        llama_cpp = _import_llama()
        label = f"loading model {self.model.name}"
        if progress:
            progress(label, None)
        start = time.perf_counter()
        old = self.llm
        self.llm = None
        if old is not None:
            old.close()
        read_gguf(self.model.path)  # a crafted header is refused here, before llama.cpp parses it
        try:
            with _abortable_load(llama_cpp.llama_cpp):
                self.llm = llama_cpp.Llama(
                    model_path=str(self.model.path), n_ctx=n_ctx, n_batch=self.n_batch, n_ubatch=self.n_batch,
                    n_threads=self.threads, n_threads_batch=self.threads_batch, seed=self.seed, logits_all=False,
                    verbose=False,
                )
        except (ValueError, RuntimeError, OSError) as exc:
            raise BackendUnavailable(f"llama.cpp could not load {self.model.path}: {exc}",
                                     hint="check that the file is a complete GGUF model") from None
        self.n_ctx = self.llm.n_ctx()
        self.n_vocab = self.llm.n_vocab()
        self.n_ctx_train = self.llm._model.n_ctx_train() or 4096
        if self.vocab is None:
            self.vocab = model_vocabulary(self.model, self.llm)
        self.load_seconds = time.perf_counter() - start
        if progress:
            progress(label, self.load_seconds)

    # -- tokens
    def tokenize(self, text: str, bos: bool) -> list[int]:
        return self.llm.tokenize(text.encode("utf-8"), add_bos=bos, special=bos)

    def ensure_room(self, n_needed: int, progress: Progress | None) -> None:
        if n_needed <= self.n_ctx:
            return
        if n_needed > self.n_ctx_train:
            raise GenerationError(
                f"the prompt and answer need {n_needed} tokens; {self.model.name} has a context of {self.n_ctx_train}",
                hint="shorten the prompt (fewer few-shot examples) or lower max_tokens",
            )
        size = min(self.n_ctx_train, -(-n_needed // CTX_STEP) * CTX_STEP)
        self.stats["context_resizes"] += 1
        self._load(size, progress)

    # -- evaluation
    def evaluated(self) -> np.ndarray:
        return self.llm.input_ids[: self.llm.n_tokens]

    def rewind(self, n: int) -> int:
        """Cut the KV cache back to its first ``n`` tokens; returns how many are kept (0 when the
        cache cannot remove a tail, and was cleared instead)."""
        if n < self.llm.n_tokens and not self.llm._ctx.kv_cache_seq_rm(-1, n, -1):
            self.llm._ctx.kv_cache_seq_rm(-1, 0, -1)
            n = 0
        self.llm.n_tokens = min(n, self.llm.n_tokens)
        return self.llm.n_tokens

    def set_prompt(self, tokens: list[int], template: str | None = None, fixed: int = 0) -> int:
        """Make the KV cache hold ``tokens`` with the last one's logits ready; returns how many
        tokens were reused (from this process's cache or the prefix cache on disk).

        A disk entry is the prefix the template's prompts share (the first prompt saves all but
        its last token; the next one replaces that with the prefix both share), and it is loaded
        only when it is a prefix of the prompt, so a loaded state is never cut back.

        Numerics: llama.cpp's CPU kernels give logits that depend on how positions were batched
        and where they sit in the KV cache (measured on Gemma 3 270M, 1,153 tokens: up to 0.85 in
        a logit between a cold prompt and the same prompt split 1141+12, or loaded from disk).
        Greedy choices can therefore differ between a cold and a warm cache in near-ties; the
        answers stay grammatical either way.
        """
        n = len(tokens)
        common = _common_prefix(self.evaluated(), tokens)
        cache = self.prefix_cache if template else None
        save_at: int | None = None
        if cache is not None and MIN_PREFIX <= fixed < n:
            # the caller says where the template's fixed part ends: keep exactly that part on disk
            saved = cache.saved_tokens(template)
            if saved is not None and len(saved) == fixed and _common_prefix(saved, tokens) == fixed:
                if fixed >= common + MIN_GAIN and self._load_prefix(cache, template):
                    common = _common_prefix(self.evaluated(), tokens)
            else:
                save_at = fixed
        elif cache is not None:
            saved = cache.saved_tokens(template)
            on_disk = 0 if saved is None else _common_prefix(saved, tokens)
            if saved is not None and on_disk == len(saved) and on_disk <= n - 1:
                if on_disk >= common + MIN_GAIN and self._load_prefix(cache, template):
                    common = _common_prefix(self.evaluated(), tokens)
            elif saved is None or on_disk >= MIN_PREFIX or 2 * on_disk < len(saved):
                save_at = min(on_disk, n - 1) if on_disk >= MIN_PREFIX else n - 1
        reuse = self.rewind(min(common, n - 1))  # the last token is evaluated again for its logits
        if save_at is not None and save_at >= MIN_PREFIX:
            if save_at < reuse:
                self.rewind(save_at)
            self.eval(tokens[self.llm.n_tokens : save_at])
            cache.save(self.llm._ctx.ctx, template, tokens[:save_at])
            self.stats["prefix_cache_saves"] += 1
        self.eval(tokens[self.llm.n_tokens :])
        self.stats["prompt_tokens"] += n
        self.stats["cached_tokens"] += reuse
        return reuse

    def _load_prefix(self, cache: PrefixCache, template: str) -> bool:
        loaded = cache.load(self.llm._ctx.ctx, template, self.n_ctx)
        if loaded is None:  # the KV cache may be half-written: start from nothing
            self.llm._ctx.kv_cache_seq_rm(-1, 0, -1)
            self.llm.n_tokens = 0
            return False
        self.llm.input_ids[: len(loaded)] = loaded
        self.llm.n_tokens = len(loaded)
        self.stats["prefix_cache_loads"] += 1
        return True

    def eval(self, tokens: Sequence[int]) -> None:
        if tokens:
            self.llm.eval(list(tokens))
            self.stats["evaluated_tokens"] += len(tokens)

    def eval_all_logits(self, tokens: Sequence[int]) -> list[np.ndarray]:
        """Evaluate ``tokens`` after the cache; the log-softmax row after each of them."""
        import llama_cpp

        llm, rows = self.llm, []
        llm._ctx.kv_cache_seq_rm(-1, llm.n_tokens, -1)
        for i in range(0, len(tokens), self.n_batch):
            chunk = list(tokens[i : i + self.n_batch])
            llm._batch.set_batch(batch=chunk, n_past=llm.n_tokens, logits_all=True)
            llm._ctx.decode(llm._batch)
            llm.input_ids[llm.n_tokens : llm.n_tokens + len(chunk)] = chunk
            llm.n_tokens += len(chunk)
            for j in range(len(chunk)):
                ptr = llama_cpp.llama_get_logits_ith(llm._ctx.ctx, j)
                rows.append(_log_softmax(np.ctypeslib.as_array(ptr, shape=(self.n_vocab,))))
        self.stats["evaluated_tokens"] += len(tokens)
        return rows

    def logits(self) -> np.ndarray:
        import llama_cpp

        ptr = llama_cpp.llama_get_logits_ith(self.llm._ctx.ctx, -1)
        return np.ctypeslib.as_array(ptr, shape=(self.n_vocab,))


def model_vocabulary(model: ResolvedModel, llm: Any = None) -> Vocabulary:
    """The model's token strings, read from llama.cpp once per model file and kept under
    ~/.cache/tripsmt/vocab/ (reading 262k pieces through ctypes took 0.3-2 s; the file 0.1 s).
    ``llm`` is the loaded model when there is one; else only the vocabulary is loaded."""
    llama_cpp = _import_llama()  # before the cache key, which names llama-cpp-python's version
    path = cache_dir() / "vocab" / f"{model_key(model.path)}.npz"
    if path.is_file():
        try:
            vocab = Vocabulary.load(path)
            if llm is None or len(vocab) == llm.n_vocab():
                return vocab
        except (OSError, ValueError, KeyError):
            pass
    if llm is None:
        read_gguf(model.path)  # a crafted header is refused here, before llama.cpp parses it
        try:
            llm = llama_cpp.Llama(model_path=str(model.path), vocab_only=True, verbose=False)
        except (ValueError, RuntimeError, OSError) as exc:
            raise BackendUnavailable(f"llama.cpp could not read the vocabulary of {model.path}: {exc}",
                                     hint="check that the file is a complete GGUF model") from None
    vocab = _read_vocabulary(llama_cpp, llm)
    from tripsmt.planner.errors import FileError
    from tripsmt.planner.files import atomic_path

    try:
        with atomic_path(path, "vocabulary cache") as tmp, open(tmp, "wb") as fh:
            vocab.save(fh)
    except (OSError, FileError):
        pass
    return vocab


def _read_vocabulary(llama_cpp, llm) -> Vocabulary:
    vocab = llama_cpp.llama_model_get_vocab(llm.model)
    buf = ctypes.create_string_buffer(512)
    pieces: list[bytes] = []
    eog: list[int] = []
    control = llama_cpp.LLAMA_TOKEN_ATTR_CONTROL
    for token in range(llm.n_vocab()):
        if llama_cpp.llama_vocab_is_eog(vocab, token):
            eog.append(token)
        if llama_cpp.llama_vocab_get_attr(vocab, token) & control:
            pieces.append(b"")
            continue
        n = llama_cpp.llama_token_to_piece(vocab, token, buf, len(buf), 0, False)
        pieces.append(buf.raw[:n] if n > 0 else b"")
    return Vocabulary(pieces, eog)


def _common_prefix(have: np.ndarray, tokens: Sequence[int]) -> int:
    n = min(len(have), len(tokens))
    if n == 0:
        return 0
    same = have[:n] == np.asarray(tokens[:n], dtype=have.dtype)
    return n if bool(same.all()) else int(np.argmin(same))


def _log_softmax(row: np.ndarray) -> np.ndarray:
    row = row.astype(np.float64)
    top = row.max()
    return row - (top + np.log(np.exp(row - top).sum()))


_ENGINES: dict[tuple, _Engine] = {}


class LlamaCppBackend:
    """See the module docstring. ``model``: a GGUF path or a registry name (resolved as
    :func:`~tripsmt.planner.llm.models.resolve_model` says)."""

    name = "llama-cpp"

    def __init__(
        self,
        model: str | os.PathLike | None = None,
        *,
        threads: int | None = None,
        threads_batch: int | None = None,
        n_ctx: int | None = None,
        n_batch: int = 256,
        seed: int = 0,
        progress: Progress | None = None,
        fast_grammar: bool = True,
        top_k: int = TOP_K,
        prefix_cache: bool | None = None,
    ):
        self._model_arg = model
        env_threads = os.environ.get("TRIPSMT_THREADS")
        self.threads = threads or (_env_threads(env_threads) if env_threads else auto_threads())
        self.threads_batch = threads_batch or self.threads
        self.n_ctx = n_ctx
        self.n_batch = n_batch
        self.seed = seed
        self.progress = progress
        self.fast_grammar = fast_grammar
        self.top_k = top_k
        if prefix_cache is None:
            prefix_cache = os.environ.get("TRIPSMT_PREFIX_CACHE", "1") not in ("0", "no", "false", "")
        self.prefix_cache = prefix_cache
        self._resolved: ResolvedModel | None = None
        self._engine: _Engine | None = None
        #: (text, tokens) of the last prompt and its completion, as they sit in the context
        self._context: tuple[str, list[int]] | None = None
        self._fixed_cache: dict[tuple[str, str], int] = {}

    # -- loading
    @property
    def resolved(self) -> ResolvedModel:
        if self._resolved is None:
            self._resolved = resolve_model(self._model_arg)
        return self._resolved

    def load(self) -> float:
        """Load the model now (it loads on first use otherwise); returns the seconds it took
        (0 when this process had it loaded already)."""
        _import_llama()  # without the library, say so first (before looking for a model)
        fresh = self._engine is None and self._key() not in _ENGINES
        engine = self._get_engine(MIN_CTX)
        return engine.load_seconds if fresh else 0.0

    def _key(self) -> tuple:
        return (str(self.resolved.path), self.n_batch, self.threads, self.threads_batch, self.seed, self.prefix_cache)

    def _get_engine(self, n_needed: int) -> _Engine:
        """The process's engine for this model and settings, with room for ``n_needed`` tokens."""
        if self._engine is None:
            _import_llama()
            engine = _ENGINES.get(self._key())
            if engine is None:
                size = self.n_ctx or max(MIN_CTX, -(-n_needed // CTX_STEP) * CTX_STEP)
                engine = _ENGINES[self._key()] = _Engine(
                    self.resolved, n_ctx=size, n_batch=self.n_batch, threads=self.threads,
                    threads_batch=self.threads_batch, seed=self.seed, progress=self.progress,
                    prefix_cache=self.prefix_cache)
            self._engine = engine
        self._engine.ensure_room(n_needed, self.progress)
        return self._engine

    @property
    def stats(self) -> dict[str, int]:
        return dict(self._engine.stats) if self._engine else {}

    # -- the protocol
    def complete(
        self,
        prompt: Prompt,
        *,
        grammar: Grammar | None = None,
        json_schema: dict[str, Any] | None = None,
        max_tokens: int = MAX_TOKENS,
        stop: Sequence[str] = (),
    ) -> Completion:
        start = time.perf_counter()
        if grammar is not None and json_schema is not None:
            raise GrammarError("pass a grammar or a JSON schema, not both")
        matcher: Matcher | None = None
        fallback_gbnf: str | None = None
        if json_schema is not None:
            try:
                grammar = from_json_schema(json_schema, name=f"{prompt.template}:schema")
            except GrammarError:
                fallback_gbnf = self._llama_schema_grammar(json_schema)
        if grammar is not None:
            validate(grammar)
            try:
                matcher = compile_grammar(grammar) if self.fast_grammar else None
            except NotRegular:
                matcher = None
            if matcher is None:
                fallback_gbnf = grammar.gbnf
        tokens = self._continuation(prompt.text)
        if tokens is None:
            tokens = self._engine_for(prompt, max_tokens).tokenize(prompt.text, bos=True)
        engine = self._get_engine(len(tokens) + max_tokens + 1)
        cached = engine.set_prompt(tokens, prompt.template, self._fixed_tokens(engine, prompt))
        self._context = None
        if fallback_gbnf is not None:
            result = self._complete_llama_grammar(engine, tokens, fallback_gbnf, max_tokens, stop)
        else:
            result = self._generate(engine, tokens, matcher, max_tokens, stop)
            if result.text.encode("utf-8") == getattr(result, "raw", None):
                self._context = (prompt.text + result.text, engine.evaluated().tolist())
        result.cached_tokens = cached
        result.seconds = time.perf_counter() - start
        return result

    def _fixed_tokens(self, engine: _Engine, prompt: Prompt) -> int:
        """How many tokens the prompt's fixed part is (0 when it has none, or when tokenizing it
        alone does not give the prompt's own first tokens: then the cache finds the prefix itself)."""
        if not prompt.fixed:
            return 0
        key = (prompt.template, prompt.text[: prompt.fixed])
        if self._fixed_cache.get(key) is None:
            self._fixed_cache[key] = len(engine.tokenize(prompt.text[: prompt.fixed], bos=True))
        return self._fixed_cache[key]

    def _continuation(self, text: str) -> list[int] | None:
        """The tokens of ``text`` when it continues the text of the last prompt and its completion:
        those tokens as evaluated (the completion's own tokens, not a new tokenization of its text)
        followed by the new part's. A prompt built by appending to the last one (the next section of
        a program) then reuses the whole context instead of re-evaluating from where a fresh
        tokenization would first differ."""
        if self._context is None or self._engine is None:
            return None
        before, toks = self._context
        if not text.startswith(before) or len(text) == len(before):
            return None
        evaluated = self._engine.evaluated()
        if len(evaluated) != len(toks) or evaluated.tolist() != toks:
            return None
        return toks + self._engine.tokenize(text[len(before):], bos=False)

    def _engine_for(self, prompt: Prompt, max_tokens: int) -> _Engine:
        # tokenizing needs a loaded model: the first context is sized from a character estimate
        # (about 3 characters a token); the exact count then grows it when needed
        return self._get_engine(len(prompt.text) // 3 + max_tokens + 1)

    def _llama_schema_grammar(self, schema: dict[str, Any]) -> str:
        _import_llama()
        from llama_cpp.llama_grammar import json_schema_to_gbnf

        try:
            gbnf = json_schema_to_gbnf(json.dumps(schema))
        except (ValueError, KeyError, TypeError, AttributeError, NotImplementedError, RecursionError) as exc:
            raise GrammarError(f"JSON schema cannot be turned into a grammar: {exc}") from None
        validate(gbnf)  # the converter's output, too, is checked before llama.cpp sees it
        return gbnf

    def _generate(self, engine: _Engine, tokens: list[int], matcher: Matcher | None, max_tokens: int,
                  stop: Sequence[str]) -> Completion:
        vocab = engine.vocab
        assert vocab is not None
        out = bytearray()
        state = matcher.start if matcher is not None else DEAD
        produced, finish = 0, "length"
        while produced < max_tokens:
            if matcher is not None:
                if matcher.is_final(state):
                    finish = "stop"
                    break
                forced = matcher.forced(state)
                if forced:
                    run = engine.tokenize(forced.decode("utf-8"), bos=False)
                    if run and b"".join(vocab.pieces[t] for t in run) == forced:
                        run = run[: max_tokens - produced]
                        engine.eval(run)
                        engine.stats["forced_tokens"] += len(run)
                        produced += len(run)
                        piece = b"".join(vocab.pieces[t] for t in run)
                        out += piece
                        state = matcher.walk(state, piece)
                        if stopped(out, stop):
                            finish = "stop"
                            break
                        continue
                choice = pick(vocab, matcher, state, engine.logits(), self.top_k)
                if choice is None:  # cannot happen from a live state; never return text the grammar refuses
                    raise GenerationError(f"constrained decoding reached a dead end under {matcher.grammar.name!r}")
                if choice.scanned:
                    engine.stats["vocabulary_scans"] += 1
                if choice.eog:
                    finish = "stop"
                    break
                token, state = choice.token, choice.state
            else:
                token = int(np.argmax(engine.logits()))
                if token in vocab.eog:
                    finish = "stop"
                    break
            engine.eval([token])
            engine.stats["sampled_tokens"] += 1
            produced += 1
            out += vocab.pieces[token] or engine.llm.detokenize([token])
            if stopped(out, stop):
                finish = "stop"
                break
        text = cut_at_stop(out, stop)
        if matcher is not None and finish == "stop" and not stop and not matcher.matches(text):
            raise GenerationError(f"constrained output {text!r} is not a sentence of {matcher.grammar.name!r}")
        completion = Completion(text=text, prompt_tokens=len(tokens), completion_tokens=produced, finish=finish)
        completion.raw = bytes(out)  # type: ignore[attr-defined]
        return completion

    def _complete_llama_grammar(self, engine: _Engine, tokens: list[int], gbnf: str, max_tokens: int,
                                stop: Sequence[str]) -> Completion:
        from llama_cpp import LlamaGrammar

        engine.stats["fallback_grammar_calls"] += 1
        result = engine.llm.create_completion(
            tokens, grammar=LlamaGrammar.from_string(gbnf, verbose=False), temperature=0.0, top_k=1, seed=self.seed,
            max_tokens=max_tokens, stop=list(stop) or None,
        )
        choice = result["choices"][0]
        usage = result.get("usage", {})
        return Completion(text=choice["text"], prompt_tokens=len(tokens),
                          completion_tokens=usage.get("completion_tokens", 0),
                          finish="stop" if choice.get("finish_reason") == "stop" else "length")

    def score(self, prompt: Prompt, options: Sequence[str]) -> Scores:
        start = time.perf_counter()
        options = list(options)
        if not options:
            raise GenerationError("score() needs at least one option")
        engine = self._engine_for(prompt, 16)
        tokens = engine.tokenize(prompt.text, bos=True)
        option_tokens = [engine.tokenize(o, bos=False) for o in options]
        for option, toks in zip(options, option_tokens):
            if not toks:
                raise GenerationError(f"option {option!r} has no tokens: options must be non-empty text")
        longest = max(len(t) for t in option_tokens)
        engine = self._get_engine(len(tokens) + longest + 1)
        engine.set_prompt(tokens, prompt.template)
        base = len(tokens)
        rows: dict[tuple[int, ...], np.ndarray] = {(): _log_softmax(engine.logits())}
        # options in token order, so that a shared prefix stays in the cache for the next one
        for idx in sorted(range(len(options)), key=lambda i: option_tokens[i]):
            need = option_tokens[idx][:-1]
            have = engine.evaluated()[base:].tolist()
            common = 0
            while common < min(len(have), len(need)) and have[common] == need[common]:
                common += 1
            todo = [k for k in range(common, len(need)) if tuple(need[: k + 1]) not in rows]
            if todo:
                kept = engine.rewind(base + common)
                if kept < base + common:  # the cache could not cut its tail: evaluate the prompt again
                    engine.set_prompt(tokens)
                    common = 0
                for k, row in zip(range(common, len(need)), engine.eval_all_logits(need[common:])):
                    rows[tuple(need[: k + 1])] = row
        logprobs = []
        for toks in option_tokens:
            logprobs.append(float(sum(rows[tuple(toks[:i])][t] for i, t in enumerate(toks))))
        return Scores(options=options, logprobs=logprobs, seconds=time.perf_counter() - start)

    def info(self) -> ModelInfo:
        resolved = self.resolved
        meta = read_gguf(resolved.path)
        extra: dict[str, Any] = {"threads": self.threads, "threads_batch": self.threads_batch, "n_batch": self.n_batch,
                                 "architecture": meta.architecture, "vocab_size": meta.vocab_size,
                                 "gguf_name": meta.name}
        if self._engine is not None:
            extra.update(n_ctx=self._engine.n_ctx, load_seconds=round(self._engine.load_seconds, 3))
        return ModelInfo(name=resolved.name, backend=self.name, path=str(resolved.path), size_bytes=meta.size_bytes,
                         context_length=meta.context_length, chat_template=meta.chat_template, source=resolved.source,
                         extra=extra)

"""Fast grammar-constrained greedy decoding over a model's vocabulary.

llama.cpp's grammar sampler checks every token of the vocabulary at every step (262k for
Gemma 3). Here a :class:`~tripsmt.planner.llm.grammar.Matcher` (a byte automaton of a grammar
without recursion) is walked instead:

* **top-k first**: the greedy choice is the highest-logit token the grammar admits, so the
  best few tokens by logit are checked first, one automaton walk each; usually one passes;
* **the vocabulary as a sorted list**: when none of those passes, the allowed tokens are
  found by walking the automaton over the sorted token strings (an implicit trie: each byte
  range the automaton admits is a ``bisect`` slice), and cached per automaton state;
* **forced runs**: when the grammar admits exactly one continuation text, the caller
  tokenizes it and evaluates it in one batch without sampling (:meth:`Matcher.forced`).

This module knows nothing of llama.cpp: a :class:`Vocabulary` is a list of token byte strings,
so it is tested with a made-up vocabulary and used by the llama-cpp backend with the real one.
"""

from __future__ import annotations

from bisect import bisect_left
from collections.abc import Iterable, Sequence
from itertools import count

try:
    import numpy as np
except ImportError:  # numpy comes with llama-cpp-python; without both, the backend
    np = None  # says it is unavailable (BackendUnavailable) instead of failing on import
from tripsmt.planner.llm.grammar import DEAD, Matcher

#: how many of the best tokens by logit are tried before the full vocabulary walk
TOP_K = 64
_SERIAL = count()


class Vocabulary:
    """The token strings of a model: ``pieces[id]`` is the token's bytes (empty for control
    tokens, which the grammar can never produce); ``eog`` are the end-of-generation ids."""

    def __init__(self, pieces: Sequence[bytes], eog: Iterable[int], order: np.ndarray | None = None):
        self.pieces = list(pieces)
        self.eog = frozenset(eog)
        #: names this vocabulary in the matchers' caches (an id() could be reused by another one)
        self.serial = next(_SERIAL)
        if order is None:
            order = np.array(sorted((i for i, p in enumerate(self.pieces) if p and i not in self.eog),
                                    key=self.pieces.__getitem__), dtype=np.int64)
        self.ids = np.asarray(order, dtype=np.int64)
        self.keys = [self.pieces[i] for i in self.ids.tolist()]

    def save(self, path) -> None:
        """Write the vocabulary (one blob + offsets + sort order) for a fast :meth:`load`."""
        lengths = np.fromiter((len(p) for p in self.pieces), dtype=np.int64, count=len(self.pieces))
        np.savez(path, blob=np.frombuffer(b"".join(self.pieces), dtype=np.uint8), lengths=lengths,
                 eog=np.array(sorted(self.eog), dtype=np.int64), order=self.ids)

    @classmethod
    def load(cls, path) -> Vocabulary:
        with np.load(path) as data:
            blob = data["blob"].tobytes()
            ends = np.cumsum(data["lengths"]).tolist()
            starts = [0, *ends[:-1]]
            pieces = [blob[a:b] for a, b in zip(starts, ends)]
            return cls(pieces, data["eog"].tolist(), data["order"])

    def __len__(self) -> int:
        return len(self.pieces)

    def allowed(self, matcher: Matcher, state: int) -> np.ndarray:
        """Ids of the tokens whose whole text the grammar admits from ``state`` (sorted by
        token string; end-of-generation ids not included). Cached in the matcher."""
        key = ("allowed", self.serial, state)
        found = matcher.token_cache.get(key)
        if found is None:
            out: list[int] = []
            if state != DEAD:
                self._walk(matcher, state, 0, len(self.keys), 0, b"", out)
            found = self.ids[np.array(out, dtype=np.int64)] if out else np.zeros(0, dtype=np.int64)
            matcher.token_cache[key] = found
        return found

    def _walk(self, m: Matcher, state: int, lo: int, hi: int, depth: int, prefix: bytes, out: list[int]) -> None:
        keys = self.keys
        while lo < hi and len(keys[lo]) == depth:  # tokens that end exactly here (pieces may repeat)
            out.append(lo)
            lo += 1
        if lo >= hi:
            return
        table = m.table(state)
        for blo, bhi in m.byte_ranges(state):
            a = bisect_left(keys, prefix + bytes([blo]), lo, hi)
            b = hi if bhi == 255 else bisect_left(keys, prefix + bytes([bhi + 1]), a, hi)
            i = a
            while i < b:
                byte = keys[i][depth]
                j = b if byte == 255 else bisect_left(keys, prefix + bytes([byte + 1]), i, b)
                nxt = table[byte]
                if nxt != DEAD:
                    self._walk(m, nxt, i, j, depth + 1, prefix + bytes([byte]), out)
                i = j

    def admits(self, matcher: Matcher, state: int, token: int) -> int:
        """The state after ``token`` (``DEAD`` when the grammar refuses it)."""
        piece = self.pieces[token]
        if not piece or token in self.eog:
            return DEAD
        return matcher.walk(state, piece)


class Choice:
    """What :func:`pick` decided: a token (``eog`` True when it ends the generation)."""

    __slots__ = ("eog", "scanned", "state", "token")

    def __init__(self, token: int, eog: bool, state: int, scanned: bool):
        self.token, self.eog, self.state, self.scanned = token, eog, state, scanned


#: rounds of the top-k search in permissive states: best 64 tokens, then 2,048, then 32,768
TOP_K_ROUNDS = (64, 2048, 32768)
#: a state whose next byte can take at most this many values is searched by the vocabulary walk
NARROW_STATE_BYTES = 16


def pick(vocab: Vocabulary, matcher: Matcher, state: int, logits: np.ndarray, top_k: int = TOP_K) -> Choice | None:
    """The greedy choice under the grammar: the highest-logit token the grammar admits from
    ``state``, or an end-of-generation token when the text so far is complete and the model
    prefers ending. None when nothing is admitted (cannot happen from a live state).

    Narrow states (few possible next bytes: a choice among names, digits) are answered by the
    vocabulary walk, which is cheap there and cached. Wide states (free text) would make the walk
    visit most of the vocabulary (30 s for ``.*`` over Gemma's 262k tokens on a busy machine), so
    the best tokens by logit are tried first, in rounds of ``top_k``, 2,048 and 32,768.
    """
    accepting = matcher.accepting(state)
    key = ("allowed", vocab.serial, state)
    narrow = key in matcher.token_cache or sum(hi - lo + 1 for lo, hi in matcher.byte_ranges(state)) <= NARROW_STATE_BYTES
    if not narrow:
        tried = 0
        for k in (top_k, *(r for r in TOP_K_ROUNDS if r > top_k)):
            k = min(k, len(logits))
            top = np.argpartition(logits, -k)[-k:]
            top = top[np.argsort(-logits[top], kind="stable")]
            for token in top[tried:].tolist():
                if token in vocab.eog:
                    if accepting:
                        return Choice(token, True, state, False)
                    continue
                nxt = vocab.admits(matcher, state, token)
                if nxt != DEAD:
                    return Choice(token, False, nxt, False)
            tried = k
            if k == len(logits):
                break
    allowed = vocab.allowed(matcher, state)
    best_eog = max(vocab.eog, key=lambda t: logits[t]) if (accepting and vocab.eog) else None
    if len(allowed) == 0:
        return None if best_eog is None else Choice(best_eog, True, state, True)
    token = int(allowed[int(np.argmax(logits[allowed]))])
    if best_eog is not None and logits[best_eog] > logits[token]:
        return Choice(best_eog, True, state, True)
    return Choice(token, False, vocab.admits(matcher, state, token), True)

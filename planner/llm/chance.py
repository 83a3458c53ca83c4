"""The ``random`` backend: chance, measured the way the model is.

A calibration tool, not a model: it walks the same constrained decoding as the llama-cpp
backend - the grammar's byte automaton over a model's vocabulary, text the grammar forces
written at once, the tokens the grammar allows at each choice found by the same vocabulary
walk (:meth:`~tripsmt.planner.llm.constrain.Vocabulary.allowed`) - with only the choice rule
swapped: instead of the token with the highest logit, one of the allowed tokens (or ending,
where the text is complete) uniformly at random. ``score`` gives every option an independent
uniform draw, so its best option is uniform among the options. What it gets right is what the
grammar alone gives; every figure of a model is printed beside this one (``--backend random``).

Seeded and reproducible: each call draws from a generator seeded by the seed (``seed=``, else
``$TRIPSMT_RANDOM_SEED``, else 0), the template, the prompt text and the grammar (or the
options), so the same call gets the same answer in any order and any process. No model is
evaluated: only the vocabulary is read (of ``--model``, else the bundled model; cached under
~/.cache/tripsmt/vocab/), so a run costs what the rest of the pipeline costs.
"""

from __future__ import annotations

import hashlib
import math
import os
import random
import time
from collections.abc import Sequence
from typing import Any

from tripsmt.planner.llm.base import MAX_TOKENS, Completion, Grammar, ModelInfo, Prompt, Scores, cut_at_stop, stopped
from tripsmt.planner.llm.errors import GenerationError, GrammarError
from tripsmt.planner.llm.grammar import DEAD, NotRegular, compile_grammar, from_json_schema

SEED_ENV = "TRIPSMT_RANDOM_SEED"


class RandomBackend:
    """See the module docstring. ``vocabulary`` (a :class:`~tripsmt.planner.llm.constrain.Vocabulary`)
    replaces the model's, for tests; ``model`` names the model whose vocabulary is walked."""

    name = "random"

    def __init__(self, model: str | None = None, *, seed: int | None = None, vocabulary: Any = None,
                 progress: Any = None):
        self._model_arg = model
        env = os.environ.get(SEED_ENV)
        self.seed = seed if seed is not None else int(env) if env else 0
        self._vocab = vocabulary
        self._resolved = None
        self.progress = progress

    # -- the vocabulary
    @property
    def vocabulary(self):
        if self._vocab is None:
            from tripsmt.planner.llm.llama_cpp import model_vocabulary
            from tripsmt.planner.llm.models import resolve_model

            self._resolved = resolve_model(self._model_arg)
            label = f"reading the vocabulary of {self._resolved.name}"
            if self.progress:
                self.progress(label, None)
            start = time.perf_counter()
            self._vocab = model_vocabulary(self._resolved)
            if self.progress:
                self.progress(label, time.perf_counter() - start)
        return self._vocab

    def _rng(self, kind: str, prompt: Prompt, what: str) -> random.Random:
        key = "\0".join((str(self.seed), kind, prompt.template, prompt.text, what))
        return random.Random(int.from_bytes(hashlib.sha256(key.encode()).digest()[:8], "big"))

    # -- the protocol
    def complete(self, prompt: Prompt, *, grammar: Grammar | None = None, json_schema: dict[str, Any] | None = None,
                 max_tokens: int = MAX_TOKENS, stop: Sequence[str] = ()) -> Completion:
        start = time.perf_counter()
        if grammar is not None and json_schema is not None:
            raise GrammarError("pass a grammar or a JSON schema, not both")
        if json_schema is not None:
            grammar = from_json_schema(json_schema, name=f"{prompt.template}:schema")
        if grammar is None:
            raise GenerationError("the random backend writes only under a grammar or a JSON schema",
                                  hint="chance is defined by what a grammar allows; free text has no chance baseline")
        try:
            matcher = compile_grammar(grammar)
        except NotRegular:
            raise GenerationError(f"the random backend walks regular grammars only; {grammar.name!r} recurses") from None
        vocab = self.vocabulary
        rng = self._rng("complete", prompt, grammar.gbnf)
        out = bytearray()
        state, produced, finish = matcher.start, 0, "length"
        while produced < max_tokens:
            if matcher.is_final(state):
                finish = "stop"
                break
            forced = matcher.forced(state)
            if forced:  # no choice to make (the model's backend evaluates it in one batch)
                out += forced
                state = matcher.walk(state, forced)
                continue
            allowed = vocab.allowed(matcher, state)
            ending = 1 if matcher.accepting(state) else 0
            if len(allowed) + ending == 0:
                raise GenerationError(f"constrained decoding reached a dead end under {grammar.name!r}")
            k = rng.randrange(len(allowed) + ending)
            produced += 1
            if k == len(allowed):
                finish = "stop"
                break
            token = int(allowed[k])
            out += vocab.pieces[token]
            state = vocab.admits(matcher, state, token)
            assert state != DEAD
            if stopped(out, stop):
                finish = "stop"
                break
        text = cut_at_stop(out, stop)
        return Completion(text=text, completion_tokens=produced, finish=finish, seconds=time.perf_counter() - start)

    def score(self, prompt: Prompt, options: Sequence[str]) -> Scores:
        options = list(options)
        if not options:
            raise GenerationError("score() needs at least one option")
        rng = self._rng("score", prompt, "\0".join(options))
        return Scores(options=options, logprobs=[math.log(1.0 - rng.random()) for _ in options])

    def info(self) -> ModelInfo:
        vocab = self.vocabulary
        model = self._resolved.name if self._resolved is not None else "a given vocabulary"
        return ModelInfo(name="random", backend=self.name,
                         path=str(self._resolved.path) if self._resolved is not None else None,
                         source=f"chance: uniform over the tokens the grammar allows, seed {self.seed}",
                         extra={"seed": self.seed, "vocabulary_of": model, "vocabulary_size": len(vocab)})

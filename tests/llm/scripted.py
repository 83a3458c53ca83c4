"""A scripted fake backend for tests: answers come from a table (or a function) by template.

It is honest the way the real backends are: an answer that the call's grammar does not admit
is an error, not silently returned, so a test that passes with it would pass with a model.
Every call is kept in ``calls`` for assertions.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import Any

from tripsmt.planner.llm.base import Completion, Grammar, ModelInfo, Prompt, Scores
from tripsmt.planner.llm.errors import GenerationError, StubMiss

Answer = str | Callable[[Prompt], str]
ScoreAnswer = Mapping[str, float] | Callable[[Prompt, Sequence[str]], Sequence[float]]


class ScriptedBackend:
    name = "scripted"

    def __init__(self, answers: Mapping[str, Answer] | None = None, scores: Mapping[str, ScoreAnswer] | None = None):
        self.answers = dict(answers or {})
        self.scores = dict(scores or {})
        self.calls: list[dict[str, Any]] = []

    def complete(
        self,
        prompt: Prompt,
        *,
        grammar: Grammar | None = None,
        json_schema: dict[str, Any] | None = None,
        max_tokens: int = 256,
        stop: Sequence[str] = (),
    ) -> Completion:
        self.calls.append({"kind": "complete", "prompt": prompt, "grammar": grammar, "json_schema": json_schema})
        answer = self.answers.get(prompt.template)
        if answer is None:
            raise StubMiss(f"scripted backend has no answer for template {prompt.template!r}")
        text = answer(prompt) if callable(answer) else answer
        for s in stop:
            if s and s in text:
                text = text[: text.index(s)]
        check = grammar
        if check is None and json_schema is not None:
            from tripsmt.planner.llm.grammar import from_json_schema

            check = from_json_schema(json_schema)
        if check is not None:
            from tripsmt.planner.llm.grammar import compile_grammar

            if not compile_grammar(check).matches(text):
                raise GenerationError(f"scripted answer for {prompt.template!r} is not admitted by grammar {check.name!r}: {text!r}")
        return Completion(text=text, prompt_tokens=len(prompt.text) // 4, completion_tokens=max(1, len(text) // 4))

    def score(self, prompt: Prompt, options: Sequence[str]) -> Scores:
        self.calls.append({"kind": "score", "prompt": prompt, "options": list(options)})
        table = self.scores.get(prompt.template)
        if table is None:
            raise StubMiss(f"scripted backend has no scores for template {prompt.template!r}")
        values = table(prompt, options) if callable(table) else [float(table.get(o, -50.0)) for o in options]
        return Scores(options=list(options), logprobs=[float(v) for v in values])

    def info(self) -> ModelInfo:
        return ModelInfo(name="scripted", backend="scripted", source="test script")

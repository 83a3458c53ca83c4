"""A scripted fake of the :class:`~tripsmt.planner.llm.base.Backend` protocol: it answers from a
list and records every prompt, grammar and option list it was given."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from tripsmt.planner.llm.base import Completion, Grammar, ModelInfo, Prompt, Scores


class ScriptedBackend:
    name = "scripted"

    def __init__(self, completions: Sequence[str] = (), scores: Sequence[Sequence[float]] = ()):
        self.completions = list(completions)
        self.scores = [list(s) for s in scores]
        self.prompts: list[Prompt] = []
        self.grammars: list[Grammar | None] = []
        self.options: list[list[str]] = []

    def complete(self, prompt: Prompt, *, grammar: Grammar | None = None, json_schema: dict[str, Any] | None = None,
                 max_tokens: int = 256, stop: Sequence[str] = ()) -> Completion:
        self.prompts.append(prompt)
        self.grammars.append(grammar)
        text = self.completions.pop(0) if self.completions else ""
        return Completion(text)

    def score(self, prompt: Prompt, options: Sequence[str]) -> Scores:
        self.prompts.append(prompt)
        self.options.append(list(options))
        logprobs = self.scores.pop(0) if self.scores else [0.0] * len(options)
        return Scores(list(options), logprobs)

    def info(self) -> ModelInfo:
        return ModelInfo(name="scripted", backend=self.name)

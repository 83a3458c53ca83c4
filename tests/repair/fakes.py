"""Test doubles of repair's two partners.

* :class:`ScriptedBackend` - a fake of the :class:`~tripsmt.planner.llm.base.Backend` protocol: it
  answers from a list, in order (a score list may be a function of the options), and records
  every prompt, grammar and option list it was given. Like a real backend it refuses to return
  text the call's grammar does not admit, unless ``lax`` (a backend that ignores grammars, to
  test what the agent does with such output).
* :class:`ScriptedIO` - a person answering from a list; records what the session showed.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Any

from tripsmt.planner.llm.base import Completion, Grammar, ModelInfo, Prompt, Scores
from tripsmt.planner.llm.grammar import matches


class ScriptedBackend:
    name = "scripted"

    def __init__(self, completions: Sequence[str] = (), scores: Sequence[Any] = (), *, lax: bool = False):
        self.lax = lax
        self.completions = list(completions)
        self.scores = [s if callable(s) else list(s) for s in scores]
        self.prompts: list[Prompt] = []
        self.grammars: list[Grammar | None] = []
        self.options: list[list[str]] = []

    def complete(self, prompt: Prompt, *, grammar: Grammar | None = None, json_schema: dict[str, Any] | None = None,
                 max_tokens: int = 256, stop: Sequence[str] = ()) -> Completion:
        self.prompts.append(prompt)
        self.grammars.append(grammar)
        text = self.completions.pop(0) if self.completions else ""
        if grammar is not None and not self.lax and not matches(grammar, text):
            raise AssertionError(f"the grammar {grammar.name} does not admit {text!r}")
        return Completion(text)

    def score(self, prompt: Prompt, options: Sequence[str]) -> Scores:
        self.prompts.append(prompt)
        self.options.append(list(options))
        logprobs = self.scores.pop(0) if self.scores else [0.0] * len(options)
        if callable(logprobs):  # a function of the options: "the reading that says X"
            logprobs = logprobs([o.strip() for o in options])
        return Scores(list(options), logprobs)

    def info(self) -> ModelInfo:
        return ModelInfo(name="scripted", backend=self.name)


class ScriptedIO:
    """Answers from a list; ``shown`` keeps every event. Runs out -> ``EOFError``."""

    def __init__(self, answers: Iterable[str]):
        self.answers = list(answers)
        self.shown: list[Any] = []
        self.asked: list[str] = []

    def show(self, event: Any) -> None:
        self.shown.append(event)

    def ask(self, prompt: str) -> str:
        self.asked.append(prompt)
        if not self.answers:
            raise EOFError
        return self.answers.pop(0)

    def events(self, kind: type) -> list:
        return [e for e in self.shown if isinstance(e, kind)]

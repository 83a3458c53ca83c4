"""Fixtures for the extractor tests: the bundled demo database (always there), the imported
TravelPlanner one (needs ../shared), and a scripted fake language-model backend."""

from __future__ import annotations

import datetime as dt
from collections.abc import Callable, Sequence

import pytest
from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.llm.base import Completion, ModelInfo, Prompt, Scores
from tripsmt.planner.paths import demo_db

TODAY = dt.date(2026, 1, 10)  # a Saturday


@pytest.fixture(scope="session")
def demo() -> TravelDB:
    return TravelDB(demo_db())


@pytest.fixture(scope="session")
def tp(shared_tp_db) -> TravelDB:
    return TravelDB(shared_tp_db)


class FakeBackend:
    """Implements the Backend protocol from a script: ``prefer`` maps a field (the template's last
    part) to the option it favours, ``completion`` is what ``complete`` returns. Every call is kept."""

    name = "fake"

    def __init__(self, prefer: dict[str, str] | None = None, completion: str | Callable[[Prompt], str] = "{}",
                 model: str = "fake-model", margin: float = 6.0):
        self.prefer = prefer or {}
        self.completion = completion
        self.model = model
        self.margin = margin
        self.calls: list[dict] = []

    def score(self, prompt: Prompt, options: Sequence[str]) -> Scores:
        self.calls.append({"kind": "score", "template": prompt.template, "text": prompt.text, "options": list(options)})
        field = prompt.template.rsplit("/", 1)[-1]
        want = self.prefer.get(field)
        return Scores(list(options), [0.0 if o.strip() == want else -self.margin for o in options])

    def complete(self, prompt: Prompt, *, grammar=None, json_schema=None, max_tokens=256, stop=()) -> Completion:
        self.calls.append({"kind": "complete", "template": prompt.template, "text": prompt.text, "schema": json_schema})
        text = self.completion(prompt) if callable(self.completion) else self.completion
        return Completion(text=text)

    def info(self) -> ModelInfo:
        return ModelInfo(name=self.model, backend="fake")


@pytest.fixture
def fake():
    return FakeBackend

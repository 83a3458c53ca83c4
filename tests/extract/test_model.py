"""fused and llm modes on the real bundled model (marked ``model``; skipped without it)."""

from __future__ import annotations

import pytest
from tripsmt.planner.extract import parse_request

from .conftest import TODAY

pytestmark = pytest.mark.model


@pytest.fixture(scope="module")
def backend(llama_backend):
    return llama_backend


def test_fused_asks_the_real_model_and_keeps_no_unmeasured_answer(demo, backend):
    text = "Chicago to Denver, 3 days, March 16-18 2026, 2 people, $1,500, flying is not really for us, and kids"
    extractor = parse_request(text, demo, today=TODAY)
    fused = parse_request(text, demo, backend=backend, mode="fused", today=TODAY)
    assert fused.questions, "the open questions were put to the model"
    for q in fused.questions:
        assert q.options[0] == "none" or q.field in ("org", "dest")
        assert abs(sum(q.probabilities) - 1) < 1e-6 and q.answer in q.options
        assert not q.accepted  # thresholds.toml: no measured confidence qualifies for this model
    # the model answered (an all-"none" model would be asked and ignored in the same way)
    assert any(q.answer != "none" for q in fused.questions), [(q.field, q.answer) for q in fused.questions]
    assert {n: f.value for n, f in fused.fields.items()} == {n: f.value for n, f in extractor.fields.items()}


def test_llm_mode_answers_under_the_schema(demo, backend):
    r = parse_request("From Chicago to Denver for 3 days, March 16-18 2026, 2 people, $1,500", demo,
                      backend=backend, mode="llm", today=TODAY)
    assert r.mode == "llm"
    # whatever the model writes, each value it gives is one the spec and the database can hold
    for f in r.fields.values():
        assert f.value is None or f.source == "model"
    given = {n: f.value for n, f in r.fields.items() if f.value is not None}
    assert len(given) >= 3, given  # the request states six fields; a model answering null fails here
    for name in ("org", "dest"):
        if r.value(name) is not None:
            assert r.value(name) in demo.city_names()

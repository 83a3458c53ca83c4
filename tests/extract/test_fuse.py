"""fused mode (model questions gated by measured thresholds) and llm mode, with a scripted fake
backend that implements the Backend protocol; and the prompt templates they render."""

from __future__ import annotations

import json

import jinja2
import pytest
from tripsmt.planner.extract import fuse, llm_only, parse_request
from tripsmt.planner.extract.fuse import questions, thresholds_for
from tripsmt.planner.prompting import render

from .conftest import TODAY

UNSURE_TRANSPORT = "Chicago to Denver, 3 days, March 16-18 2026, 2 people, $1,500, flying is not really for us"
CLEAR = "Chicago to Denver, 3 days, March 16-18 2026, 2 people, $1,500, we'd rather not fly"


def fused(db, backend, text, **kw):
    return parse_request(text, db, backend=backend, mode="fused", today=TODAY, **kw)


def test_only_unsettled_fields_are_asked(demo, fake):
    be = fake()
    r = fused(demo, be, CLEAR)
    assert be.calls == [] and r.questions == []  # the extractor settled every field
    assert r.mode == "fused" and r.value("transportation") == "no flight"
    be = fake(prefer={"transportation": "no flight"})
    r = fused(demo, be, UNSURE_TRANSPORT)
    # "flying" is talked about but the extractor found no ban: one question, about transport only
    assert [c["template"] for c in be.calls] == ["parse/choose/transportation"]
    assert be.calls[0]["options"] == [" none", " no flight", " no self-driving"]
    assert "flying is not really for us" in be.calls[0]["text"]


def test_an_unmeasured_model_never_overrides_the_extractor(demo, fake):
    r = fused(demo, fake(prefer={"transportation": "no flight"}, model="never-measured"), UNSURE_TRANSPORT)
    q = r.questions[0]
    assert (q.answer, q.accepted, q.threshold) == ("no flight", False, float("inf"))
    assert r.value("transportation") is None and r.fields["transportation"].source == "extractor"
    assert "the model suggests 'no flight'" in r.fields["transportation"].note


def test_a_measured_model_above_its_threshold_is_kept_as_model(demo, fake, tmp_path, monkeypatch):
    table = tmp_path / "thresholds.toml"
    table.write_text('["strong-model"]\ntransportation = 0.9\n')
    monkeypatch.setenv(fuse.THRESHOLDS_ENV, str(table))
    assert thresholds_for("strong-model")["transportation"] == 0.9
    r = fused(demo, fake(prefer={"transportation": "no flight"}, model="strong-model"), UNSURE_TRANSPORT)
    f = r.fields["transportation"]
    assert (f.value, f.source, r.questions[0].accepted) == ("no flight", "model", True)
    assert r.to_spec().local_constraint.transportation == "no flight"
    # the same model, unsure (low margin between options): below the threshold, not kept
    r = fused(demo, fake(prefer={"transportation": "no flight"}, model="strong-model", margin=0.5), UNSURE_TRANSPORT)
    assert r.value("transportation") is None and not r.questions[0].accepted


def test_uncertain_fields_are_asked_and_stay_uncertain_below_threshold(demo, fake):
    be = fake(prefer={"room_type": "private room"})
    r = fused(demo, be, "Chicago to Denver, 3 days, March 16-18 2026, 2 people, $1,500, "
                        "no shared rooms, but a hostel dorm is fine")
    assert "parse/choose/room_type" in [c["template"] for c in be.calls]
    assert r.value("room_type") == "not shared room" and r.fields["room_type"].uncertain


def test_place_questions_offer_the_places_named(demo, fake):
    be = fake(prefer={"org": "Chicago"})
    r = fused(demo, be, "Chicgo to Denver, 3 days")  # a near spelling: org is uncertain, so it is asked
    assert [(c["template"], c["options"]) for c in be.calls] == [("parse/choose/org", [" Chicago", " Denver"])]
    assert r.value("org") == "Chicago" and r.fields["org"].uncertain  # unmeasured model: still to confirm


def test_every_question_has_examples_for_each_option():
    from tripsmt.planner.extract.fuse import examples

    ex = examples()
    for field, q in questions().items():
        assert q["question"] and field in ex, field
        if isinstance(q["options"], list):
            answers = {e["answer"] for e in ex[field]}
            assert answers == set(q["options"]), field


def test_templates_render():
    for field in questions():
        text = fuse.prompt_text(field, "From Chicago to Denver with our dog")
        assert text.rstrip().endswith("Answer:") and "From Chicago to Denver with our dog" in text
        # the fixed part comes first: two requests share everything up to the request
        other = fuse.prompt_text(field, "Another request")
        assert text.split("Request: From Chicago")[0] == other.split("Request: Another")[0]
    text = llm_only.prompt_text("From Chicago to Denver")
    assert text.rstrip().endswith("JSON:")
    for line in text.splitlines():
        if line.startswith("JSON: {"):
            json.loads(line[len("JSON: "):])  # every example is one line of valid JSON
    with pytest.raises(jinja2.UndefinedError):
        render("parse/choose.j2", question="q")  # a missing value is an error, not a blank


def test_llm_mode_takes_the_models_json_as_it_is(demo, fake):
    answer = json.dumps({
        "org": "Chicago", "dest": "Denver", "days": 3, "visiting_city_number": 1,
        "date": ["2026-03-16", "2026-03-17", "2026-03-18"], "people_number": 2, "budget": 1500,
        "local_constraint": {"house rule": "pets", "cuisine": None, "room type": "suite", "transportation": None},
    })
    be = fake(completion=answer)
    r = parse_request("anything", demo, backend=be, mode="llm", today=TODAY)
    assert be.calls[0]["kind"] == "complete" and be.calls[0]["schema"]["type"] == "object"
    enum = be.calls[0]["schema"]["properties"]["org"]["anyOf"][0]["enum"]
    assert "Chicago" in enum and len(enum) == len(demo.city_names())
    assert r.mode == "llm" and r.value("org") == "Chicago" and r.fields["org"].source == "model"
    assert r.value("house_rule") == "pets"
    assert r.value("room_type") is None and "dropped" in r.fields["room_type"].note  # "suite" is no room type
    assert r.to_spec().days == 3


def test_llm_mode_reports_broken_json(demo, fake):
    r = parse_request("anything", demo, backend=fake(completion="{not json"), mode="llm")
    assert r.problems and "not a JSON object" in r.problems[0].message
    assert r.missing == ["org", "dest", "days", "visiting_city_number", "date", "people_number", "budget"]

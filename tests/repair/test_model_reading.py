"""A model's reading of a reply is a proposal: it is said back and acts only when the person
confirms it. Driven by a scripted backend whose answers are right, wrong, unsure or nonsense."""

from __future__ import annotations

import math

import pytest
from tripsmt.planner.llm.errors import GenerationError
from tripsmt.planner.repair.dialogue import HELP_TEXT, Notice, Reading, RepairSession
from tripsmt.planner.repair.reply import CHOOSE, REJECT, UNKNOWN, UNREAD, model_readings, read_with_model

from tests.repair.fakes import ScriptedBackend, ScriptedIO


def picks(phrase_start: str):
    """Scores that make the reading starting with ``phrase_start`` near certain."""
    def scores(options):
        return [0.0 if o.startswith(phrase_start) else -9.0 for o in options]
    return scores


@pytest.fixture
def spec(spec_of):
    return spec_of(dest="Beta", room_type="entire room", house_rule="pets")


def session(spec, repair_db, answers, scores):
    io = ScriptedIO(answers)
    backend = ScriptedBackend(["Suggest[1]"] * 9, scores=scores)
    return RepairSession(spec, repair_db, io=io, backend=backend).run(), io, backend


def notices(io) -> list[str]:
    return [e.text for e in io.events(Notice)]


def test_nonsense_read_as_a_pick_is_asked_about_and_refused_changes_nothing(spec, repair_db):
    out, io, backend = session(spec, repair_db, ["asdf", "no", "q"], [picks("yes, take suggestion 1")])
    assert io.asked[1].startswith("I read that as: yes, take suggestion 1: ")  # what it would change, named
    assert out.status == "quit" and not out.solved and out.spec.to_dict() == spec.to_dict()
    assert [r.outcome for r in out.rounds] == ["quit"]  # the refused reading used no round
    assert any(n.startswith("Then say it another way") for n in notices(io))
    assert not io.events(Reading)


def test_a_confirmed_reading_is_acted_on(spec, repair_db):
    out, io, _ = session(spec, repair_db, ["the second one would be my pick, I reckon", "yes"],
                         [picks("take suggestion 2")])
    assert out.solved and out.rounds[0].reply["kind"] == CHOOSE and out.rounds[0].reply["choice"] == 2
    assert out.rounds[0].reply["source"] == "model"


def test_a_wrong_reading_turned_down_then_said_in_words(spec, repair_db):
    # the model reads "more money is ok" as keeping the destination (wrong); the person says no
    # and answers in words the rules read
    out, io, _ = session(spec, repair_db, ["spending a bit more is alright by us", "nope",
                                           "I won't change the house rule", "q"], [picks("no, keep the destination")])
    assert io.asked[1] == "I read that as: no, keep the destination — yes? "
    reply = out.rounds[0].reply
    assert reply["source"] == "rules" and reply["locks"] == ["house_rule"]  # not the model's wrong reading


def test_the_confirmation_answered_with_a_reply_of_its_own_is_read(spec, repair_db):
    out, io, _ = session(spec, repair_db, ["bof", "keep the destination", "q"], [picks("stop")])
    assert out.rounds[0].reply["locks"] == ["destination"] and out.rounds[0].reply["source"] == "rules"
    assert out.status == "quit"  # from the "q", not the model's "stop"


def test_an_unsure_model_reads_nothing_and_the_examples_are_shown(spec, repair_db):
    flat = [lambda options: [0.0] * len(options)]
    out, io, _ = session(spec, repair_db, ["asdf", "q"], flat)
    assert any(n == f"{UNREAD}. {HELP_TEXT}" for n in notices(io))
    assert "make it $2,500" in HELP_TEXT and len(io.asked) == 2  # no confirmation question
    assert out.status == "quit" and out.spec.to_dict() == spec.to_dict()


@pytest.mark.parametrize("bad", [
    pytest.param(lambda options: [0.0], id="too-few-scores"),
    pytest.param(lambda options: [math.nan] * len(options), id="not-numbers"),
    pytest.param(lambda options: [math.inf] + [0.0] * (len(options) - 1), id="infinite"),
])
def test_nonsense_scores_are_a_model_failure_never_a_reading(spec, repair_db, bad):
    with pytest.raises(GenerationError):
        read_with_model("asdf", spec=spec, options=3, backend=ScriptedBackend(scores=[bad]))
    out, io, _ = session(spec, repair_db, ["asdf", "q"], [bad])
    assert any(n.startswith("the model could not help read that") and UNREAD in n for n in notices(io))
    assert out.status == "quit" and out.spec.to_dict() == spec.to_dict()


def test_the_readings_offered_name_the_menu_and_the_wishes(spec):
    phrases = [p for p, _ in model_readings(spec, 2, ["Raise the budget to $1,774", "Go to Gamma instead of Beta"])]
    assert phrases[0] == "yes, take suggestion 1: raise the budget to $1,774"
    assert "take suggestion 2: go to Gamma instead of Beta" in phrases
    assert "no, keep the house rule" in phrases and "no, keep the room type" in phrases
    assert "no, keep the airlines" not in phrases  # a wish the request does not have
    r = read_with_model("Beta or bust", spec=spec, options=2, backend=ScriptedBackend(scores=[picks("no, keep the dest")]))
    assert (r.kind, r.locks, r.source) == (REJECT, {"destination"}, "model")
    r = read_with_model("hmm", spec=spec, options=2, backend=ScriptedBackend(scores=[picks("something else")]))
    assert r.kind == UNKNOWN and r.problem == UNREAD

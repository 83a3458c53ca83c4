"""The model's bounded part with a scripted fake backend: tool calls fed back, a choice only among
the solver's options (by grammar and by check), a step limit, and the reply reader's fallback."""

from __future__ import annotations

import math

from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.llm.base import Backend
from tripsmt.planner.llm.grammar import matches
from tripsmt.planner.repair.agent import RepairAgent, action_grammar, grounded
from tripsmt.planner.repair.dialogue import Menu, Notice, RepairSession
from tripsmt.planner.repair.reply import (
    ACCEPT,
    REJECT,
    UNKNOWN,
    model_readings,
    read_with_model,
)
from tripsmt.planner.repair.suggest import suggest

from tests.repair.fakes import ScriptedBackend, ScriptedIO


def options(repair_db, spec):
    return suggest(spec, repair_db).options


def test_fake_backend_speaks_the_protocol():
    assert isinstance(ScriptedBackend(), Backend)


def test_tool_results_are_fed_back_and_the_choice_ranks_first(repair_db, spec_of):
    spec = spec_of(dest="Beta", room_type="entire room", house_rule="pets")
    opts = options(repair_db, spec)
    backend = ScriptedBackend(["AccommodationSearch[Beta]", "Analyze[Beta allows pets only in a private room]",
                               "Suggest[2]"])
    res = RepairAgent(backend, TravelDB(repair_db), kind="fixture").run(spec, ["Beta has no entire room …"], opts)
    assert res.chose == 1 and res.order[0] == 1 and sorted(res.order) == list(range(len(opts)))
    assert res.stopped == "suggest" and res.analysis == "Beta allows pets only in a private room"
    assert res.steps[0].observation.startswith("Beta has 2 accommodations")
    # the observation is in the next prompt; the reasons and the options are in every prompt
    assert "Observation: Beta has 2 accommodations" in backend.prompts[1].text
    assert "Beta has no entire room" in backend.prompts[0].text
    assert all(f"{i}. {o.text}" in backend.prompts[0].text for i, o in enumerate(opts, 1))
    assert backend.prompts[0].template == "repair/agent"


def test_grammar_admits_only_the_menu_numbers_and_the_tools():
    g = action_grammar(["FlightCheck", "DrivingCheck"], 3)
    for ok in ("Suggest[1]", "Suggest[3]", "FlightCheck[Alpha, Beta, 2022-03-01]", "DrivingCheck[Alpha,Beta]",
               "Analyze[Beta has no entire home that allows pets]"):
        assert matches(g, ok), ok
    for bad in ("Suggest[4]", "Suggest[0]", "Suggest[raise the budget]", "AirlineSearch[United]",
                "Analyze[]", "Analyze[nested [brackets]]", "FlightCheck[" + "x" * 61 + "]", "Suggest[1] and more"):
        assert not matches(g, bad), bad
    free = action_grammar(["FlightSearch"], None)
    assert matches(free, "Suggest[raise the budget to 5000; accept flights with stops]")


def test_the_model_cannot_invent_a_suggestion(repair_db, spec_of):
    spec = spec_of(dest="Beta", room_type="entire room", house_rule="pets")
    opts = options(repair_db, spec)
    # a backend that ignores the grammar: the agent still takes only a menu number
    backend = ScriptedBackend(["Suggest[99]", "Suggest[raise the budget to 1 million]", "Suggest[0]"], lax=True)
    res = RepairAgent(backend, TravelDB(repair_db), kind="fixture", max_steps=3).run(spec, None, opts)
    assert res.chose is None and res.order == list(range(len(opts))) and res.stopped == "steps"
    assert all(s.observation.startswith("Error: write one action") for s in res.steps)


def test_step_limit_and_bad_tool_calls(repair_db, spec_of):
    spec = spec_of(dest="Beta", room_type="entire room", house_rule="pets")
    opts = options(repair_db, spec)
    backend = ScriptedBackend(["FlightCheck[Atlantis, Beta, 2022-03-01]"] * 10)
    res = RepairAgent(backend, TravelDB(repair_db), kind="fixture", max_steps=4).run(spec, None, opts)
    assert len(backend.prompts) == 4 and len(res.steps) == 4 and res.chose is None
    assert "unknown city 'Atlantis'" in res.steps[0].observation
    assert "Why there is no plan" not in backend.prompts[0].text.split("### Now")[1]  # no reasons given


def test_unsatchristmas_tools(xmas_db, xspec_of):
    spec = xspec_of(dest=("London",), attraction_category=["Botanical garden"])
    opts = suggest(spec, xmas_db).options
    backend = ScriptedBackend(["CategorySearch[Botanical garden]", "Suggest[2]"])
    res = RepairAgent(backend, TravelDB(xmas_db), kind="unsatchristmas").run(spec, ["…"], opts)
    assert "Dubai (1)" in res.steps[0].observation
    assert res.order[0] == 1
    assert '"CategorySearch["' in backend.grammars[0].gbnf and '"DrivingCheck["' not in backend.grammars[0].gbnf


def test_session_with_a_model_ranks_the_menu(repair_db, spec_of):
    spec = spec_of(dest="Beta", room_type="entire room", house_rule="pets")
    plain = ScriptedIO([])
    RepairSession(spec, repair_db, io=plain).run()
    rules_order = [o.text for o in plain.events(Menu)[0].options]
    io = ScriptedIO(["yes"])
    backend = ScriptedBackend(["Analyze[going elsewhere keeps both wishes]", "Suggest[3]"])
    out = RepairSession(spec, repair_db, io=io, backend=backend).run()
    menu = io.events(Menu)[0]
    assert menu.options[0].text == rules_order[2]
    assert menu.model_note == "going elsewhere keeps both wishes"
    assert out.solved and out.spec.to_dict() == menu.options[0].spec.to_dict()  # still a checked option
    assert out.rounds[0].agent["chose"] == 2


def test_reply_reader_falls_back_to_the_model(repair_db, spec_of):
    spec = spec_of(dest="Beta", room_type="entire room", house_rule="pets")
    phrases = [p for p, _ in model_readings(spec, 3)]
    want = phrases.index("no, keep the destination")
    backend = ScriptedBackend(scores=[[0.0 if i == want else math.log(0.05) for i in range(len(phrases))]])
    r = read_with_model("Beta or bust, mate", spec=spec, options=3, backend=backend)
    assert [o.strip() for o in backend.options[0]] == phrases
    assert r.kind == REJECT and r.locks == {"destination"}
    assert '"Beta or bust, mate"' in backend.prompts[0].text and backend.prompts[0].template == "repair/reply"
    assert r.source == "model"
    # an unsure model reads nothing
    unsure = ScriptedBackend(scores=[[0.0] * 10])
    assert read_with_model("hmm", spec=spec, options=3, backend=unsure).kind == UNKNOWN


def first(options):
    """Scores that make the first reading near certain."""
    return [0.0] + [-9.0] * (len(options) - 1)


def test_session_uses_the_model_only_for_replies_the_rules_cannot_read(repair_db, spec_of):
    spec = spec_of(dest="Beta", room_type="entire room", house_rule="pets")
    backend = ScriptedBackend(["Suggest[1]"], scores=[first])
    io = ScriptedIO(["splendid, mate, cheers", "yes"])  # the model's reading is confirmed before it counts
    out = RepairSession(spec, repair_db, io=io, backend=backend).run()
    assert out.solved
    assert len(backend.options) == 1  # one reply read by the model
    assert out.rounds[0].reply["source"] == "model" and out.rounds[0].reply["kind"] == ACCEPT
    assert io.asked[1].startswith("I read that as: yes, take suggestion 1: ") and io.asked[1].endswith(" — yes? ")


def test_a_note_about_what_the_model_never_saw_is_not_shown(repair_db, spec_of):
    spec = spec_of(dest="Beta", room_type="entire room", house_rule="pets")
    backend = ScriptedBackend(["Analyze[a 2,100 km drive is long; Orlando is near Tampa]", "Suggest[1]"])
    io = ScriptedIO(["yes"])
    out = RepairSession(spec, repair_db, io=io, backend=backend).run()
    assert io.events(Menu)[0].model_note == ""
    assert out.rounds[0].agent["analysis"].startswith("a 2,100 km") and out.rounds[0].agent["grounded"] is False


def test_grounding_check():
    seen = "Go to Gamma instead of Beta (the trip then costs $490 of $2,000)"
    assert grounded("Gamma costs $490", seen, ["Gamma", "Beta", "Delta"])
    assert not grounded("Delta costs $490", seen, ["Gamma", "Beta", "Delta"])
    assert not grounded("Gamma costs $480", seen, ["Gamma"])
    assert not grounded("", seen, [])


def test_the_model_never_takes_a_suggestion_from_an_empty_menu(repair_db, spec_of):
    """Found by hand: with no suggestion left, '1' went to the model, which read 'take the first'."""
    spec = spec_of(dest="Beta", room_type="entire room", house_rule="pets")
    likes_first = ScriptedBackend(["Suggest[1]"] * 5, scores=[first] * 5)
    answers = ["No, I will not change the house rule.", "No, I will not change the room type.",
               "No, I will not change the destination.", "1", "gibberish, mate", "yes", "q"]
    io = ScriptedIO(answers)
    out = RepairSession(spec, repair_db, io=io, backend=likes_first).run()
    assert out.status == "stuck" and not out.solved  # the model read the gibberish as "no": nothing left
    notes = [e.text for e in io.events(Notice)]
    assert any(n.startswith("there is no suggestion to take") for n in notes)
    assert likes_first.options[-1][0].strip() == "no, none of these"  # no "take the first" to pick

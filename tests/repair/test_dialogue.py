"""The session engine driven by scripted answers: accept, refuse with a reason, own changes,
bad answers, quitting, end of input, the round limit, a pluggable re-solve, save and resume."""

from __future__ import annotations

import json

import pytest
from tripsmt.planner.errors import SpecError
from tripsmt.planner.repair import groups as G
from tripsmt.planner.repair import repair_interactively
from tripsmt.planner.repair.dialogue import (
    Menu,
    Notice,
    NoPlanEvent,
    Reading,
    RepairSession,
    Solved,
)
from tripsmt.planner.repair.session import load, resume
from tripsmt.planner.solve import solve_and_verify

from tests.repair.fakes import ScriptedIO


def run(spec, db, answers, **kw):
    io = ScriptedIO(answers)
    out = RepairSession(spec, db, io=io, **kw).run()
    return out, io


def test_yes_takes_the_first_suggestion_and_yields_a_verified_plan(repair_db, spec_of):
    spec = spec_of(dest="Beta", room_type="entire room", house_rule="pets")
    out, io = run(spec, repair_db, ["yes"])
    assert out.status == "solved" and out.solved and out.result.verified
    assert len(out.rounds) == 1
    (menu,) = io.events(Menu)
    assert G.changed_groups(spec, out.spec) == sorted(menu.options[0].groups)
    assert io.events(Solved)
    (problem,) = io.events(NoPlanEvent)
    assert "no entire room that allows pets" in problem.reasons[0].text


def test_a_number_takes_that_suggestion(repair_db, spec_of):
    spec = spec_of(dest="Beta", room_type="entire room", house_rule="pets")
    out, io = run(spec, repair_db, ["2"])
    menu = io.events(Menu)[0]
    assert out.solved and out.spec.to_dict() == menu.options[1].spec.to_dict()


def test_refusal_with_a_reason_locks_the_wish(repair_db, spec_of):
    spec = spec_of(dest="Beta", room_type="entire room", house_rule="pets")
    out, io = run(spec, repair_db, ["No, I will not change the house rule.", "yes"])
    assert out.solved and len(out.rounds) == 2
    second = io.events(Menu)[1]
    assert all(G.HOUSE_RULE not in o.groups for o in second.options)
    assert G.keeps(spec, out.spec, G.HOUSE_RULE)
    assert out.rounds[0].reply["locks"] == [G.HOUSE_RULE]


def test_bare_no_turns_down_every_shown_suggestion(repair_db, spec_of):
    spec = spec_of(dest="Beta", room_type="entire room", house_rule="pets")
    out, io = run(spec, repair_db, ["no", "no", "q"])
    first, second, third = io.events(Menu)
    assert not {o.key for o in first.options} & {o.key for o in second.options}
    assert third.options == [] and third.note.startswith("every change that is proven to work was turned down")
    assert out.status == "quit" and not out.solved


def test_own_change_is_applied_resolved_and_verified(repair_db, spec_of):
    spec = spec_of(dest="Beta", budget=120, people=2)
    out, io = run(spec, repair_db, ["make it $3,000"])
    assert out.solved and out.spec.budget == 3000
    assert any(isinstance(e, Reading) and "raise the budget to $3,000" in e.reply.reading for e in io.shown)


def test_own_destination_change(repair_db, spec_of):
    spec = spec_of(dest="Delta", transportation="no flight")
    out, _ = run(spec, repair_db, ["try Gamma instead"])
    assert out.solved and out.spec.dest == "Gamma"


def test_bad_answers_are_asked_again_without_using_a_round(repair_db, spec_of):
    spec = spec_of(dest="Beta", room_type="entire room", house_rule="pets")
    out, io = run(spec, repair_db, ["", "hmm, maybe", "9", "try Atlantis instead", "?", "1"])
    assert out.solved and len(out.rounds) == 1
    notes = [e.text for e in io.events(Notice)]
    assert any("there is no suggestion 9" in n for n in notes)
    assert any(n.startswith("Answer with a number") for n in notes)  # the help
    assert len(io.asked) == 6


def test_an_impossible_own_change_is_refused_with_the_reason(repair_db, spec_of):
    spec = spec_of(dest="Beta", room_type="entire room", house_rule="pets")
    out, io = run(spec, repair_db, ["make it $0", "1"])
    assert out.solved
    assert any("budget must be positive" in e.text for e in io.events(Notice))


def test_quit_and_end_of_input_end_cleanly(repair_db, spec_of):
    spec = spec_of(dest="Beta", room_type="entire room", house_rule="pets")
    out, _ = run(spec, repair_db, ["q"])
    assert out.status == "quit" and not out.solved and len(out.rounds) == 1
    out, _ = run(spec, repair_db, [])
    assert out.status == "eof" and not out.solved and out.rounds == []


def test_keyboard_interrupt_while_asking_ends_the_session(repair_db, spec_of):
    class CtrlC(ScriptedIO):
        def ask(self, prompt):
            raise KeyboardInterrupt

    spec = spec_of(dest="Beta", room_type="entire room", house_rule="pets")
    out = RepairSession(spec, repair_db, io=CtrlC([])).run()
    assert out.status == "interrupted"


def test_round_limit(repair_db, spec_of):
    spec = spec_of(dest="Beta", room_type="entire room", house_rule="pets")
    out, io = run(spec, repair_db, ["no", "no", "no", "no"], max_rounds=2)
    assert out.status == "max_rounds" and len(out.rounds) == 2 and len(io.asked) == 2


def test_no_suggestion_left(repair_db, spec_of):
    spec = spec_of(dest="Beta", room_type="entire room", house_rule="pets")
    answers = ["No, I will not change the house rule.", "No, I will not change the room type.",
               "No, I will not change the destination.", "no"]
    out, io = run(spec, repair_db, answers)
    last = io.events(Menu)[-1]
    assert last.options == [] and "no change of the other wishes" in last.note
    assert out.status == "stuck" and not out.solved


def test_a_spec_that_already_has_a_plan_needs_no_round(repair_db, spec_of):
    out, io = run(spec_of(dest="Beta"), repair_db, [])
    assert out.solved and out.rounds == [] and io.asked == []


def test_pluggable_resolve_is_used_for_the_changed_request(repair_db, spec_of):
    calls = []

    def resolve(spec):
        calls.append(spec)
        return solve_and_verify(spec, repair_db)

    spec = spec_of(dest="Beta", room_type="entire room", house_rule="pets")
    out, _ = run(spec, repair_db, ["yes"], resolve=resolve)
    assert out.solved
    assert len(calls) == 2 and calls[0] is spec and calls[1].to_dict() == out.spec.to_dict()


def test_a_resolve_that_fails_verification_is_not_a_plan(repair_db, spec_of):
    class Bad:
        def __init__(self, r):
            self.__dict__.update(r.__dict__)

        verified = False

    def resolve(spec):
        return Bad(solve_and_verify(spec, repair_db))

    spec = spec_of(dest="Beta", room_type="entire room", house_rule="pets")
    out, io = run(spec, repair_db, ["yes"], resolve=resolve)
    assert out.status == "unverified" and not out.solved
    assert any("refused" in e.text for e in io.events(Notice))


def test_unknown_ablation_is_bad_input(repair_db, spec_of):
    with pytest.raises(SpecError):
        RepairSession(spec_of(dest="Beta"), repair_db, io=ScriptedIO([]), ablation="no-brain")


def test_no_feedback_shows_one_suggestion_and_reads_only_yes_no(repair_db, spec_of):
    spec = spec_of(dest="Beta", room_type="entire room", house_rule="pets")
    out, io = run(spec, repair_db, ["No, I will not change the house rule.", "no", "yes"], ablation="no-feedback")
    menus = io.events(Menu)
    assert all(len(m.options) == 1 and m.single for m in menus)
    assert out.solved and len(out.rounds) == 3
    assert out.rounds[0].reply["locks"] == []  # words are not read in this ablation


def test_no_reason_withholds_the_reasons(repair_db, spec_of):
    spec = spec_of(dest="Beta", room_type="entire room", house_rule="pets")
    out, io = run(spec, repair_db, ["yes"], ablation="no-reason")
    (p,) = io.events(NoPlanEvent)
    assert p.reasons == [] and p.status == "unsat-no-reason"
    assert out.solved


def test_no_solver_applies_unchecked_guesses_once(repair_db, spec_of):
    spec = spec_of(dest="Beta", room_type="shared room")
    out, io = run(spec, repair_db, ["yes"], ablation="no-solver")
    (menu,) = io.events(Menu)
    assert menu.applied_together and all(not o.checked for o in menu.options)
    assert len(out.rounds) == 1  # one round, checked once at the end
    assert out.solved == bool(out.result.verified)


def test_save_and_resume(repair_db, spec_of, tmp_path):
    path = tmp_path / "s.json"
    spec = spec_of(dest="Beta", room_type="entire room", house_rule="pets")
    out, _ = run(spec, repair_db, ["No, I will not change the house rule."], save_path=path)
    assert out.status == "eof"
    saved = load(path)
    assert saved["locks"] == [G.HOUSE_RULE] and len(saved["rounds"]) == 1 and saved["result"]["verified"] is False
    io = ScriptedIO(["yes"])
    first = path.read_bytes()
    later = tmp_path / "later.json"
    again = resume(path, io=io, save_path=later).run()
    assert again.solved and len(again.rounds) == 2
    assert G.keeps(spec, again.spec, G.HOUSE_RULE)
    assert path.read_bytes() == first  # the session resumed from is read, never rewritten
    final = json.loads(later.read_text())
    assert final["status"] == "solved" and final["result"]["plan"] and len(final["rounds"]) == 2
    assert final["original"] == spec.to_dict()


def test_resume_refuses_what_is_not_a_session(tmp_path, repair_db):
    bad = tmp_path / "x.json"
    bad.write_text('{"org": "Alpha"}')
    with pytest.raises(SpecError, match="not a saved repair session"):
        resume(bad, io=ScriptedIO([]))
    with pytest.raises(SpecError, match="does not exist"):
        resume(tmp_path / "none.json", io=ScriptedIO([]))


def test_repair_interactively_starts_from_an_unsat_result(repair_db, spec_of):
    spec = spec_of(dest="Beta", room_type="entire room", house_rule="pets")
    first = solve_and_verify(spec, repair_db)
    assert first.status == "unsat"
    out = repair_interactively(first, repair_db, io=ScriptedIO(["1"]))
    assert out.solved


@pytest.mark.parametrize("reason, seconds, interrupted", [
    ("canceled", 5.0, False),  # cancelled at its time limit: undecided
    ("timeout", 5.0, False),
    ("canceled", 0.1, True),  # cancelled long before its limit: Ctrl-C
    ("interrupted from keyboard", 5.0, True),
])
def test_a_solver_timeout_is_undecided_and_only_ctrl_c_interrupts(repair_db, spec_of, reason, seconds, interrupted):
    from dataclasses import replace

    spec = spec_of(dest="Beta", room_type="entire room", house_rule="pets")
    undecided = replace(solve_and_verify(spec, repair_db), status="unknown", reason_unknown=reason,
                        solve_seconds=seconds, plan=None)
    out, _ = run(spec, repair_db, ["q"], resolve=lambda s: undecided, timeout=5.0, max_rounds=1)
    assert (out.status == "interrupted") == interrupted, out.status


def test_a_plan_only_travelplanners_rules_admit_is_offered_in_the_menu(tmp_path):
    # Chicago-Denver without flights is two 20-hour drives on the demo database: no plan under the
    # timeline rules; the menu offers the TravelPlanner-rules plan with what it breaks, and taking
    # it gives that plan (verified under TravelPlanner's rules), even through a pluggable re-solve
    from tripsmt.planner.paths import demo_db
    from tripsmt.planner.spec import TripSpec

    spec = TripSpec.from_dict({"org": "Chicago", "dest": "Denver", "days": 3, "visiting_city_number": 1,
                               "date": ["2022-03-16", "2022-03-17", "2022-03-18"], "people_number": 2,
                               "budget": 3000, "local_constraint": {"transportation": "no flight"}})
    first = solve_and_verify(spec, demo_db())
    assert first.status == "unsat" and "daily_driving" in first.core
    calls = []

    def resolve(s):
        calls.append(s)
        return solve_and_verify(s, demo_db())

    io = ScriptedIO(["q"])
    RepairSession(spec, demo_db(), io=io, result=first, resolve=resolve).run()
    (menu,) = io.events(Menu)
    offer = [o for o in menu.options if "TravelPlanner's rules" in o.text]
    assert len(offer) == 1 and "20 h 28 min of self-driving" in offer[0].text
    n = menu.options.index(offer[0]) + 1
    io = ScriptedIO([str(n)])
    out = RepairSession(spec, demo_db(), io=io, result=first, resolve=resolve).run()
    assert out.solved and out.result.rules == "travelplanner" and calls == []


def test_the_least_budget_suggestion_says_what_the_best_plan_then_is(repair_db, spec_of):
    spec = spec_of(dest="Beta", budget=100)
    io = ScriptedIO(["q"])
    RepairSession(spec, repair_db, io=io).run()
    (menu,) = io.events(Menu)
    raised = [o for o in menu.options if any(c.group == G.BUDGET for c in o.changes)]
    assert raised and raised[0].result.optimal
    text = raised[0].plan_text()
    assert text.startswith("the fastest plan at that budget: $") and ("flying" in text or "driving" in text)

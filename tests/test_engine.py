"""The program engine with a scripted backend and the in-process sandbox double: the reference
path, the model's sections, every fallback path, replay after a failed run, and model failures
found by the checker or the cross-check."""

from __future__ import annotations

import json
from dataclasses import replace

import pytest
from tripsmt.planner.domains import get_domain
from tripsmt.planner.domains.base import INFEASIBLE, OPTIMAL, SectionSpec
from tripsmt.planner.domains.block import BlockDomain
from tripsmt.planner.engine import FORCED, MODEL, REFERENCE, EngineError, run_program

from tests.conftest import tiny_spec
from tests.domains import doubles
from tests.domains.doubles import ScriptedBackend
from tests.sandbox.conftest import sandbox_children

BLOCK = {"block_number": 6, "score": [5, 9, 1, 7, 8, 3], "colors": [0, 1, 0, 2, 0, 1], "color": ["red", "yellow"],
         "pick": 3}  # optimum 22 (blocks 1, 4, 0)
GOOD = {
    "blocks": ['blocks = BlockSearch.run(["red", "yellow"])\n'],
    "pick": ["picked = blocks.pick(3)\n"],
    "objective": ["maximize(blocks.total_score(picked))\n"],
}


def run(query=BLOCK, script=None, domain="block", **kwargs):
    d = get_domain(domain) if isinstance(domain, str) else domain
    backend = ScriptedBackend(script) if script is not None else None
    result = run_program(d, d.load(query), backend, sandbox=doubles, **kwargs)
    return result, backend


def with_section(name, *codes):
    return {**GOOD, name: list(codes)}


def test_reference_path_runs_every_reference_section():
    r, _ = run()
    assert r.input == "reference"
    assert [s.source for s in r.sections] == [REFERENCE] * 3
    assert r.answer.status == OPTIMAL and r.answer.objective == 22 and r.verified
    assert r.reference_answer is None and r.model_failure is None
    assert r.stages["generate"] == 0 and r.stages["solve"] > 0


def test_model_sections_are_used_and_cross_checked():
    r, backend = run(script=GOOD)
    # blocks and pick are choices (their grammars admit 6 and 3 programs); the objective's grammar
    # admits one program, so it is forced: the model is not asked
    assert r.input == "llm" and [s.source for s in r.sections] == [MODEL, MODEL, FORCED]
    assert [s.decision for s in r.sections] == ["chosen", "chosen", "forced"]
    assert [s.programs for s in r.sections] == [6, 3, 1]
    assert r.all_model and r.model_sections == 2 and r.forced_sections == 1 and r.reference_sections == 0
    assert r.choices() == {"forced": 1, "chosen": 2, "chosen_right": 2, "not_asked": 0}
    assert r.verified and r.model_failure is None and r.own_program_right
    # the cross-check compared what the two programs mean; equal, the reference was not solved
    assert r.model_meaning == r.reference_meaning == {
        "BlockSearch.run": ["red", "yellow"], "pick": {"count": 3, "distinct": True},
        "objective": {"goal": "maximize", "of": "total_score(picked)"}}
    assert r.reference_answer is None
    # both choices were scored whole (few programs), with the section's steps in the prompt
    assert backend.scored == ["blocks", "pick"] and backend.grammars == []
    assert [s.how for s in r.sections] == ["score", "score", None]
    assert "# Pick 3 blocks among the candidates" in backend.prompts[1].text
    assert r.stages["generate"] > 0 and r.stages["check"] > 0 and r.stages["cross_check"] > 0


def test_code_that_does_not_parse_is_regenerated_once_then_replaced_by_the_reference():
    r, backend = run(script=with_section("pick", "picked = blocks.pick(3\n"))
    pick = r.sections[1]
    assert pick.source == REFERENCE and pick.code == "picked = blocks.pick(3)\n"
    assert len(pick.attempts) == 2 and all("refused: syntax error" in e for _, e in pick.attempts)
    pick_prompts = [p for p, g in zip(backend.prompts[1:], backend.grammars) if g.name == "block/pick"]
    assert len(pick_prompts) == 2 and "did not work: refused: syntax error" in pick_prompts[1].text
    assert r.verified and r.model_sections == 1
    # the model chose, and none of its code ran: a choice it got wrong
    assert pick.decision == "chosen" and pick.right is False
    assert r.choices() == {"forced": 1, "chosen": 2, "chosen_right": 1, "not_asked": 0}
    assert not r.own_program_right


def test_code_the_checker_rejects_gets_the_reason_back():
    r, backend = run(script=with_section("pick", "picked = choose(3)\n", "picked = blocks.pick(3)\n"))
    pick = r.sections[1]
    assert pick.source == MODEL and len(pick.attempts) == 1
    assert "unknown name 'choose'" in pick.attempts[0][1]
    assert "unknown name 'choose'" in backend.prompts[-1].text
    assert pick.right is True  # its second program does what the reference does


def test_regenerate_zero_falls_back_at_once():
    r, _ = run(script=with_section("pick", "picked = blocks.pick(3\n"), regenerate=0)
    assert len(r.sections[1].attempts) == 1 and r.sections[1].source == REFERENCE


def test_a_failed_run_is_retried_in_a_fresh_session_with_the_accepted_sections_replayed():
    # the first attempt creates the pick variables, then fails: without a fresh session the retry
    # would meet "already has a variable"
    broken = "picked = blocks.pick(3)\nmore = picked.count\n"
    doubles.SandboxSession.sessions.clear()
    r, _ = run(script=with_section("pick", broken, "picked = blocks.pick(3)\n"), cross_check=False)
    pick = r.sections[1]
    assert "AttributeError" in pick.attempts[0][1]
    assert pick.source == MODEL and r.verified
    assert r.replays == 1 and r.stages["replay"] > 0
    sessions = doubles.SandboxSession.sessions
    assert len(sessions) == 2 and all(s.closed for s in sessions)
    assert sessions[1].runs == ["blocks", "pick", "objective"]  # replayed, then the retry, then on


def test_run_errors_reach_the_retry_prompt():
    r, backend = run(script=with_section("pick", "picked = blocks.pick(0)\n", "picked = blocks.pick(3)\n"))
    assert "ValueError: pick needs a positive whole number of blocks, not 0" in r.sections[1].attempts[0][1]
    assert "pick needs a positive whole number of blocks" in backend.prompts[2].text


def test_a_model_program_that_means_another_problem_is_a_model_failure():
    # the paper's failure: the same high-scoring block picked again and again
    r, _ = run(script=with_section("pick", "picked = blocks.pick(3, distinct=False)\n"))
    assert r.model_failure == ("the model's program means another problem than the reference's: "
                               "pick.distinct: False (the reference: True)")
    assert r.model_answer.solution["blocks"] == [1, 1, 1]
    assert r.answer.objective == 22 and r.verified  # the reference answer is the one returned
    assert r.reference_answer is r.answer and r.sections[1].right is False and not r.own_program_right


def test_a_model_program_is_judged_by_what_it_means_even_when_its_answer_would_pass():
    """Picking 3 of the red blocks only has the optimum 22 too (the yellow one is not among the
    best), so no answer comparison would notice; the meaning does."""
    r, _ = run(query={**BLOCK, "score": [5, 1, 9, 7, 8, 3]}, script=with_section(
        "blocks", 'blocks = BlockSearch.run(["red"])\n'))
    assert r.model_answer is not None and r.model_answer.objective == r.answer.objective
    assert r.model_failure.endswith("BlockSearch.run: ['red'] (the reference: ['red', 'yellow'])")
    assert r.sections[0].right is False and r.sections[1].right is True


def test_infeasible_where_the_reference_finds_a_plan():
    r, _ = run(script=with_section("blocks", 'blocks = BlockSearch.run(["pink"])\n'))
    assert r.model_answer.status == INFEASIBLE
    assert "BlockSearch.run: ['pink'] (the reference: ['red', 'yellow'])" in r.model_failure
    assert r.answer.status == OPTIMAL and r.verified


def test_a_plan_where_the_reference_proves_none_exists():
    query = {"task_id": [1, 7], "coordinates": [[0, 0], [1, 0]], "station_task": [[], [1]]}
    r, _ = run(query, {"stations": ["stations = StationSearch.run_task([1])\n"]}, domain="warehouse")
    assert r.model_answer.status == OPTIMAL
    assert r.model_failure.endswith("run_task: [1] (the reference: [1, 7])")
    assert r.answer.status == INFEASIBLE and r.verified
    assert "no station offers task 7" in r.answer.reasons[0]


class BlockWithoutMeaning(BlockDomain):
    namespace = "tests.domains.doubles:block_without_meaning"


@pytest.mark.parametrize(("script", "failure"), [
    (with_section("pick", "picked = blocks.pick(3, distinct=False)\n"),
     "the model's program's optimum 27 differs from the reference's 22"),
    (with_section("blocks", 'blocks = BlockSearch.run(["pink"])\n'),
     "the model's program is infeasible where the reference finds a plan"),
])
def test_a_domain_that_states_no_meaning_is_cross_checked_by_its_answers(script, failure):
    r, _ = run(script=script, domain=BlockWithoutMeaning())
    assert r.model_meaning is None and r.reference_meaning is None
    assert r.model_failure == failure and r.answer.objective == 22 and r.verified
    assert all(s.right is None for s in r.sections if s.source == MODEL)  # no effects to compare


def test_without_cross_check_a_failed_check_is_still_a_model_failure():
    r, _ = run(script=with_section("pick", "picked = blocks.pick(3, distinct=False)\n"), cross_check=False)
    assert r.reference_answer is None and r.reference_meaning is None
    assert r.model_failure == "the model's answer fails the independent check: a block is picked more than once"
    assert not r.verified  # nothing to fall back on: reported as not verified
    assert r.sections[1].right is None  # nothing to compare it with


def test_progress_reports_each_stage_start_and_end():
    seen = []
    run(script=GOOD, progress=lambda stage, detail, seconds: seen.append((stage, detail, seconds)))
    starts = [(s, d) for s, d, t in seen if t is None]
    ends = [(s, d) for s, d, t in seen if t is not None]
    assert starts == ends
    assert ("generate", "section pick") in starts and ("solve", "block program") in starts
    assert ("cross_check", "the all-reference program") in starts


def test_result_serialises_and_renders():
    from rich.console import Console

    r, _ = run(script=with_section("pick", "picked = blocks.pick(3\n"))
    data = json.loads(json.dumps(r.to_dict()))
    assert data["verified"] is True and data["model_sections"] == 1 and data["reference_sections"] == 1
    assert (data["forced"], data["chosen"], data["chosen_right"], data["forced_sections"]) == (1, 2, 1, 1)
    assert [s["decision"] for s in data["sections"]] == ["chosen", "chosen", "forced"]
    assert [s["right"] for s in data["sections"]] == [True, False, None]
    assert data["sections"][1]["attempts"][0]["error"].startswith("refused")
    console = Console(record=True, width=120)
    console.print(r)
    text = console.export_text()
    assert "VERIFIED optimal" in text and "reference" in text


def test_a_broken_reference_is_a_bug_not_a_model_failure():
    class Broken(BlockDomain):
        table = [replace(row, code=lambda s: "picked = blocks.pick(0)\n") if row.name == "pick" else row
                 for row in BlockDomain().table]

    broken = Broken()
    assert isinstance(broken.table[1], SectionSpec)
    with pytest.raises(EngineError) as err:
        run(domain=broken)
    assert "reference code of block section 'pick' failed" in err.value.message


# --------------------------------------------------------------------------------------------
# the same flow through the real sandbox (a child process per session)

SMALL = {
    "block": BLOCK,
    "task_allocation": [2, 3, 1, 4, 2, 9, 3, 5, 2, 6, 6, 1],
    "tsp": [[2, 0], [0, 0], [4, 0], [1, 0], [3, 0]],
    "warehouse": {"task_id": [1, 7], "coordinates": [[0, 0], [1, 0]], "station_task": [[], [1]]},
}


def real(query, script=None, domain="block", **kwargs):
    d = get_domain(domain)
    backend = ScriptedBackend(script) if script is not None else None
    return run_program(d, d.load(query), backend, **kwargs)


@pytest.mark.parametrize(("domain", "status", "objective"), [
    ("block", OPTIMAL, 22), ("task_allocation", OPTIMAL, 6), ("tsp", OPTIMAL, 4), ("warehouse", INFEASIBLE, None)])
def test_reference_programs_run_in_the_real_sandbox(domain, status, objective):
    r = real(SMALL[domain], domain=domain)
    assert r.answer.status == status and r.verified
    if objective is not None:
        assert abs(r.answer.objective - objective) < 1e-9
    assert r.stages["start"] > 0 and r.stages["solve"] > 0


def test_real_sandbox_refusal_reaches_the_retry_and_the_fallback():
    r = real(BLOCK, with_section("pick", "import os\npicked = blocks.pick(3)\n", "picked = blocks.pick(3) ; x = open\n"))
    pick = r.sections[1]
    assert pick.source == REFERENCE and len(pick.attempts) == 2
    assert "imports other than z3 are not allowed" in pick.attempts[0][1]
    assert "open" in pick.attempts[1][1]
    assert r.verified


def test_real_sandbox_failed_run_is_replayed_in_a_fresh_session():
    broken = "picked = blocks.pick(3)\nmore = picked.count\n"
    r = real(BLOCK, with_section("pick", broken, "picked = blocks.pick(3)\n"))
    assert r.sections[1].source == MODEL and r.replays == 1 and r.verified
    assert "picked.count" not in r.sections[1].code and r.model_failure is None
    assert r.stages["replay"] > 0


def test_real_sandbox_model_disagreement_uses_the_reference():
    r = real(BLOCK, with_section("pick", "picked = blocks.pick(3, distinct=False)\n"))
    assert r.model_failure.endswith("pick.distinct: False (the reference: True)")
    assert r.model_answer.objective == 27 and r.answer.objective == 22 and r.verified


# --------------------------------------------------------------------------------------------
# travel is one more domain behind the same interface (the engine has no travel special case)

TRIP = tiny_spec().to_dict()


class TravelScript:
    """Writes each travel section as its reference would, in the completion format its grammar
    has (the first code line, then each later step and its line), except where told otherwise."""

    name = "scripted"

    def __init__(self, sections, replace=None):
        self.by_grammar = {s.grammar.name: s for s in sections}
        self.replace = replace or {}

    def complete(self, prompt, *, grammar=None, **kwargs):
        from tripsmt.planner.llm.base import Completion

        s = self.by_grammar[grammar.name]
        lines = list(self.replace.get(s.name, s.code))
        text = lines[0] + "\n" + "".join(f"{step}\n{line}\n" for step, line in zip(s.steps[1:], lines[1:]))
        return Completion(text=text)


def test_travel_runs_through_the_engine_with_its_hooks(tiny_db):
    from tripsmt.planner.domains.base import Domain
    from tripsmt.planner.travel.domain import TravelDomain

    travel = TravelDomain(tiny_db)
    assert isinstance(travel, Domain)
    spec = travel.load(TRIP)
    ref = run_program(travel, spec)
    assert ref.answer.status == "sat" and ref.verified and ref.reference_sections == 9
    model = run_program(travel, spec, TravelScript(travel.sections(spec)))
    assert model.all_model and model.verified and model.model_failure is None and model.own_program_right
    # the sections with a choice (the order of the destination and transport lines) are the
    # model's; the other seven are forced by their grammars
    assert {s.name: s.decision for s in model.sections if s.decision == "chosen"} == {
        "destination cities": "chosen", "transportation methods": "chosen"}
    assert model.choices() == {"forced": 7, "chosen": 2, "chosen_right": 2, "not_asked": 0}
    assert model.model_meaning == model.reference_meaning and model.model_meaning["people_number"] == 1
    assert model.reference_answer is None  # the same trip: the reference need not be solved


def test_a_travel_program_that_states_another_trip_is_a_model_failure(tiny_db):
    """The random sampler's example: two travellers for one person. The trip it plans passes the
    budget and every rule, so only comparing what the program means catches it."""
    from tripsmt.planner.travel.domain import TravelDomain

    travel = TravelDomain(tiny_db)
    spec = travel.load(TRIP)
    sections = travel.sections(spec)
    dest = next(s for s in sections if s.name == "destination cities")
    script = TravelScript(sections, {dest.name: [line.replace("(1)", "(2)") for line in dest.code]})
    result = run_program(travel, spec, script)
    assert result.model_failure == ("the model's program means another problem than the reference's: "
                                    "people_number: 2 (the reference: 1)")
    assert result.answer.status == "sat" and result.verified and result.answer.plan is not None
    assert result.reference_answer is result.answer and result.model_answer.status == "sat"
    assert [s.right for s in result.sections if s.decision == "chosen"] == [False, True]


def test_a_travel_program_that_disagrees_on_an_unplannable_trip_is_a_model_failure(tiny_db):
    from tripsmt.planner.travel.domain import TravelDomain

    travel = TravelDomain(tiny_db)
    spec = travel.load({**TRIP, "budget": 100})  # no plan within $100
    sections = travel.sections(spec)
    dest = next(s for s in sections if s.name == "destination cities")
    script = TravelScript(sections, {dest.name: [line.replace('"Alpha"', '"Beta"').replace('["Beta"]', '["Alpha"]')
                                                 for line in dest.code]})
    result = run_program(travel, spec, script)
    assert result.model_failure.startswith("the model's program means another problem than the reference's: ")
    assert "org: Beta (the reference: Alpha); dest: Alpha (the reference: Beta)" in result.model_failure
    assert result.answer.status == "unsat" and result.reference_answer.status == "unsat"


def test_an_end_finisher_that_finds_a_section_incomplete_fails_the_attempt(tiny_db):
    from tripsmt.planner.travel.domain import TravelDomain

    travel = TravelDomain(tiny_db)
    spec = travel.load(TRIP)
    # runs, but leaves out a call the transportation section must make
    script = TravelScript(travel.sections(spec), {"transportation methods": ["plan.one_way_per_transport(flights, drives)",
                                                                              "pass"]})
    result = run_program(travel, spec, script)
    transport = next(s for s in result.sections if s.name == "transportation methods")
    assert transport.source == REFERENCE and len(transport.attempts) == 2
    assert "must call plan.no_self_driving_with_other_modes" in transport.attempts[0][1]
    assert result.verified


def test_domain_hooks_finish_args_and_solve_reference_are_used(tiny_db, monkeypatch):
    from tripsmt.planner.travel.domain import TravelDomain

    travel = TravelDomain(tiny_db, optimize="cost")
    spec = travel.load(TRIP)
    calls = []
    # travel has no solve_reference of its own (its cross-check runs in a fresh sandbox process, so
    # that the answer never depends on what this process solved before): give it one here
    monkeypatch.setattr(travel, "solve_reference", lambda s: calls.append(s) or travel.answer(
        s, __import__("tripsmt.planner.solve", fromlist=["solve"]).solve(s, travel.db, optimize="cost").to_dict()),
        raising=False)
    result = run_program(travel, spec, TravelScript(travel.sections(spec)))
    assert result.answer.optimal is True  # the solve finisher got optimize="cost" from finish_args
    assert calls == [spec]  # the cross-check used the domain's own in-process reference


def test_a_refusal_raised_by_the_session_itself_is_a_failed_attempt():
    import types

    lenient = types.SimpleNamespace(**{k: getattr(doubles, k) for k in (
        "SandboxSession", "SandboxLimits", "CodeRejected", "SandboxError")}, check_code=lambda code, **names: None)
    d = get_domain("block")
    r = run_program(d, d.load(BLOCK), ScriptedBackend(with_section("pick", "import os\npicked = blocks.pick(3)\n")),
                    sandbox=lenient)
    assert r.sections[1].source == REFERENCE
    assert all("imports are not allowed" in e for _, e in r.sections[1].attempts)


def test_a_later_run_keeps_the_sections_whose_steps_did_not_change():
    """The code-modify step: a changed spec rewrites only the sections whose steps changed."""
    first, _ = run(script=GOOD)
    changed = {**BLOCK, "pick": 2}  # only the pick section's steps change
    d = get_domain("block")
    backend = ScriptedBackend({**GOOD, "pick": ["picked = blocks.pick(2)\n"]})
    r = run_program(d, d.load(changed), backend, sandbox=doubles, previous=first)
    assert [s.kept for s in r.sections] == [True, False, True]
    assert backend.scored == ["pick"]  # the unchanged sections were not asked again
    assert r.sections[0].source == MODEL and r.verified and r.answer.objective == 17  # 9 + 8
    assert [s.decision for s in r.sections] == ["chosen", "chosen", "forced"]  # what each was, kept


# --------------------------------------------------------------------------------------------
# what the model's code may not do to the program (issue 15's reproducers)

def test_an_accepted_section_cannot_unbind_the_api_for_the_sections_after_it(tiny_db):
    """`plan = None` at the end of a section that made its calls: accepted, it made the next
    section's reference code fail, and the whole request with it (exit 70, no plan)."""
    from tripsmt.planner.travel.domain import TravelDomain

    travel = TravelDomain(tiny_db)
    spec = travel.load(TRIP)
    sections = travel.sections(spec)
    first = sections[0]
    result = run_program(travel, spec, TravelScript(sections, {first.name: [*first.code[:-1],
                                                                           first.code[-1] + "\nplan = None"]}))
    written = result.sections[0]
    assert written.source == REFERENCE and len(written.attempts) == 2
    assert all("'plan' is a name of the planner's API and cannot be assigned" in e for _, e in written.attempts)
    assert result.model_sections == 1 and result.forced_sections == 7 and result.verified


class FailsOnce(TravelScript):
    """Writes ``code`` for ``section`` the first time it is asked, the reference's after."""

    def __init__(self, sections, section, code):
        super().__init__(sections)
        self.section, self.code, self.asked = section, code, 0

    def complete(self, prompt, *, grammar=None, **kwargs):
        from tripsmt.planner.llm.base import Completion

        if self.by_grammar[grammar.name].name == self.section and not self.asked:
            self.asked += 1
            return Completion(text=self.code)
        return super().complete(prompt, grammar=grammar, **kwargs)


def test_after_a_failed_section_the_next_runs_in_a_new_child(tiny_db):
    """Travel used to go on in the child that ran the failed section (and kept its z3 memory)."""
    from tripsmt.planner.travel.domain import TravelDomain

    travel = TravelDomain(tiny_db)
    spec = travel.load(TRIP)
    sections = travel.sections(spec)
    seen: list[tuple[str, set[int]]] = []
    result = run_program(travel, spec, FailsOnce(sections, "destination cities", "plan.travellers(0)"),
                         cross_check=False,
                         progress=lambda stage, detail, t: t is None and stage == "run" and seen.append(
                             (detail, set(sandbox_children()))))
    dest = next(s for s in result.sections if s.name == "destination cities")
    assert "must be at least 1" in dest.attempts[0][1] and dest.source == MODEL
    assert result.replays == 1 and result.verified
    failed = next(pids for detail, pids in seen if detail == "section destination cities")
    retried = next(pids for detail, pids in seen if detail == "section destination cities (retry 1)")
    assert len(failed) == len(retried) == 1 and failed != retried


@pytest.mark.slow
def test_the_native_memory_of_a_failed_section_goes_with_its_child(tiny_db):
    """The issue's figure: a travel section that filled z3's heap and failed left the child at
    1.6 GB, and the next sections ran in it."""
    from tripsmt.planner.travel.domain import TravelDomain

    travel = TravelDomain(tiny_db)
    spec = travel.load(TRIP)
    bloat = ("from z3 import Int, Solver\ns = Solver()\nfor i in range(150000):\n    s.add(Int('x' + str(i)) > i)\n"
             "plan.travellers(0)\n")
    rss: list[tuple[str, float | None, dict[int, int]]] = []
    r = run_program(travel, spec, FailsOnce(travel.sections(spec), "destination cities", bloat), cross_check=False,
                    progress=lambda stage, detail, t: stage == "run" and rss.append((detail, t, sandbox_children())))
    assert r.replays == 1 and r.verified
    after_failure = next(kids for detail, t, kids in rss if detail == "section destination cities" and t is not None)
    retry = next(kids for detail, t, kids in rss if detail == "section destination cities (retry 1)" and t is None)
    (old, old_kb), = after_failure.items()
    (new, new_kb), = retry.items()
    print(f"child after the failed section: {old_kb / 1024:.0f} MB; the retry's new child: {new_kb / 1024:.0f} MB")
    assert new != old and old_kb > 3 * new_kb


SPIN = "for i in range(10 ** 12):\n    pass\npicked = blocks.pick(3)\n"


def test_one_wall_clock_budget_bounds_the_models_share_of_a_request():
    """Code that spins used to cost its CPU limit in every section (18 minutes over nine) before
    the reference answer came; past the budget the remaining sections are the reference's."""
    import time

    backend = ScriptedBackend(with_section("pick", SPIN))
    d = get_domain("block")
    began = time.perf_counter()
    r = run_program(d, d.load(BLOCK), backend, time_budget=4.0, cross_check=False)
    took = time.perf_counter() - began
    assert took < 30, took
    pick, objective = r.sections[1], r.sections[2]
    assert "timed out after" in pick.attempts[0][1] and len(pick.attempts) == 1
    assert pick.source == REFERENCE and pick.past_time_budget
    assert objective.source == FORCED and not objective.past_time_budget  # it needs no model, nor its time
    assert backend.scored == ["blocks"] and [g.name for g in backend.grammars] == ["block/pick"]  # not asked again
    assert r.time_budget["seconds"] == 4.0 and r.time_budget["exhausted"] and r.time_budget["exhausted_after"] >= 4.0
    assert r.time_budget["sections_past_it"] == ["pick"]
    assert r.verified
    data = json.loads(json.dumps(r.to_dict()))
    assert data["time_budget"]["exhausted"] and data["sections"][1]["past_time_budget"] is True


def test_the_budget_is_stated_when_it_was_not_spent_and_the_walls_too():
    r = real(BLOCK, GOOD, cross_check=False)
    assert r.time_budget == {"seconds": 120.0, "exhausted": False, "exhausted_after": None, "sections_past_it": []}
    assert r.walls["python_guard"]["stands"] and set(r.walls) >= {"network", "filesystem", "unprivileged_user"}
    assert json.loads(json.dumps(r.to_dict()))["walls"] == r.walls


def test_an_all_reference_program_its_finisher_finds_unusable_is_a_bug_not_undecided():
    """A FinishError means the sections' code left something unusable: when every section is the
    reference's, that is tripsmt's bug (exit 70), not a solver that could not decide (exit 4)."""

    class Unfinishable(BlockDomain):
        namespace = "tests.sandbox.buggy:unfinishable"

    d = Unfinishable()
    with pytest.raises(EngineError, match="the reference program of block could not be finished: .*no objective"):
        run_program(d, d.load(BLOCK))
    r = run_program(d, d.load(BLOCK), ScriptedBackend(GOOD), cross_check=False)  # the model's: its failure
    assert r.answer.status == "unknown" and "no objective" in r.answer.reasons[0]

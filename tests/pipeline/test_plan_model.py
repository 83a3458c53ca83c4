"""The whole pipeline on the real bundled model (``-m model``; CI runs these with ``make
test-model``): what the model writes is always what the section's grammar admits, the plan shown
is verified, the model (not the reference fallback) wrote it, and a recorded run replays exactly
with the stub backend."""

from __future__ import annotations

import pytest

pytestmark = pytest.mark.model

REQUESTS = [
    "Plan a 5-day trip for 3 people from Atlanta to 2 cities in Florida, March 16 to 20 2022, with a budget of $7,900. "
    "We need entire homes that allow parties.",
    "Me and my wife, Seattle to San Francisco, 3 days from April 2 2022, about $1.8k all in, we'd rather not fly, "
    "and a private room is fine.",
]
#: the rules each request is planned under: without flights Seattle-San Francisco is 13 h 19 min
#: of driving on the demo database, a plan only TravelPlanner's rules admit
RULES = {REQUESTS[1]: "travelplanner"}


@pytest.fixture(scope="module")
def backend(llama_backend):
    return llama_backend


def _plan(text, backend):
    from tripsmt.planner.paths import demo_db
    from tripsmt.planner.pipeline import plan_request
    from tripsmt.planner.settle import settle

    return plan_request(text, demo_db(), backend=backend, settle=lambda r: settle(r, None, yes=True),
                        rules=RULES.get(text, "timeline"))


@pytest.mark.parametrize("text", REQUESTS)
def test_the_model_writes_grammatical_code_and_the_plan_is_verified(text, backend):
    from tripsmt.planner.db.queries import TravelDB
    from tripsmt.planner.llm.grammar import matches
    from tripsmt.planner.paths import demo_db
    from tripsmt.planner.travel.sections import travel_sections

    outcome = _plan(text, backend)
    assert outcome.status == "verified" and outcome.verified
    program = outcome.program
    assert program.input == "llm" and len(program.sections) == 9
    # the model, not the reference fallback, chose every section that had a choice (the others
    # are forced by their grammars), chose them right, and its own plan is the one shown
    counts = program.choices()
    assert program.reference_sections == 0 and counts["chosen"] >= 1, [(s.name, s.source, s.attempts)
                                                                        for s in program.sections]
    assert counts["chosen_right"] == counts["chosen"] and counts["forced"] + counts["chosen"] == 9
    assert program.model_failure is None, program.model_failure
    for section, ran in zip(travel_sections(outcome.spec, TravelDB(demo_db())), program.sections):
        attempts = [code for code, _ in ran.attempts] + ([ran.code] if ran.source == "model" else [])
        for code in attempts:  # every completion, accepted or not, is a sentence of the grammar
            lines = [ln for ln in code.splitlines() if ln.strip()]
            assert matches(section.grammar, "".join(ln + "\n" for ln in lines[1:])), section.name
    assert outcome.stages["generate"] > 0


def test_a_recorded_run_replays_exactly_with_the_stub(backend, tmp_path):
    from tripsmt.planner.llm.stub import RecordingBackend, StubBackend

    recorded = _plan(REQUESTS[1], RecordingBackend(backend, tmp_path))
    replayed = _plan(REQUESTS[1], StubBackend(tmp_path))
    assert [s.code for s in replayed.program.sections] == [s.code for s in recorded.program.sections]
    assert replayed.result.plan == recorded.result.plan and replayed.verified == recorded.verified

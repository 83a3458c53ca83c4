"""The bundled local model writing domain programs (needs llama-cpp-python and the model: run
with ``-m model``). Whatever the model writes, the engine's answer must be the verified one,
the model's code must be what the section's grammar admits, and a wrong program must show up as
a model failure, never as a verified answer of its own."""

from __future__ import annotations

import pytest
from tripsmt.planner.domains import get_domain
from tripsmt.planner.engine import MODEL, run_program
from tripsmt.planner.llm.grammar import matches

pytestmark = pytest.mark.model

SMALL = {
    "block": {"block_number": 6, "score": [5, 9, 1, 7, 8, 3], "colors": [0, 1, 0, 2, 0, 1],
              "color": ["red", "yellow"], "pick": 3},
    "task_allocation": [2, 3, 1, 4, 2, 9, 3, 5, 2, 6, 6, 1],
    "tsp": [[2, 0], [0, 0], [4, 0], [1, 0], [3, 0]],
    "warehouse": {"task_id": [1, 7], "coordinates": [[0, 0], [1, 0]], "station_task": [[], [1]]},
}


@pytest.fixture(scope="module")
def backend(llama_backend):
    return llama_backend


@pytest.fixture(scope="module")
def results(backend):
    out = {}
    for name, scenario in SMALL.items():
        domain = get_domain(name)
        spec = domain.load(scenario)
        out[name] = (domain, spec, run_program(domain, spec, backend))
    return out


@pytest.mark.parametrize("name", list(SMALL))
def test_the_model_writes_sections_and_the_answer_is_verified(results, name):
    domain, spec, result = results[name]
    assert result.input == "llm" and result.verified  # the returned answer is always a checked one
    # every section is the model's choice or forced by its grammar (TSP's are all forced: its
    # steps leave one program); where a section had a choice the model wrote it
    assert result.reference_sections == 0, [(s.name, s.source, s.attempts) for s in result.sections]
    chosen = result.choices()["chosen"]
    assert result.model_sections == chosen and (chosen >= 1 or result.forced_sections == len(result.sections))
    grammars = {s.name: s.grammar for s in domain.sections(spec)}
    for section in result.sections:
        if section.source == MODEL:
            assert matches(grammars[section.name], section.code)
    if result.model_failure is None:
        assert result.reference_answer is None or domain.agree(result.reference_answer, result.answer)
    else:
        assert result.model_answer is not None and result.answer is result.reference_answer


def test_the_models_own_program_is_right_somewhere(results):
    """The bundled model's own programs (every chosen section right, the answer checked) are
    right in at least two of the domains with a choice: a model that writes nothing usable fails
    here, even though the reference fallback keeps every answer verified."""
    own = [name for name, (_, _, r) in results.items() if r.own_program_right]
    assert len(own) >= 2, {name: r.model_failure for name, (_, _, r) in results.items()}

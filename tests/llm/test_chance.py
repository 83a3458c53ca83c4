"""The random backend (chance): the same constrained walk with a uniform choice rule, seeded;
and, run through the engine, every program whose effect differs from the reference's is a
model failure (the figure chance gives is then honest: wrong programs are counted wrong)."""

from __future__ import annotations

from collections import Counter

import pytest

from tests.conftest import need_module, tiny_spec

from tripsmt.planner.llm.base import Prompt
from tripsmt.planner.llm.chance import RandomBackend
from tripsmt.planner.llm.constrain import Vocabulary
from tripsmt.planner.llm.errors import GenerationError
from tripsmt.planner.llm.grammar import build, choice, digits, matches, seq

pytestmark = pytest.mark.llm


@pytest.fixture(autouse=True)
def _numpy():
    # a fixture, not a module-level call: the fast suite deselects these tests, and collection
    # must not need numpy (tests/test_isolation.py holds every test module to this)
    need_module("numpy", "it comes with llama-cpp-python; make test-model runs these")


def byte_vocabulary(extra: tuple[bytes, ...] = ()) -> Vocabulary:
    """Every printable byte as a token (so any grammar of ours can be spelled), a few longer
    tokens, and an end-of-generation token."""
    pieces = [b""] + [bytes([b]) for b in range(1, 128)] + list(extra)
    return Vocabulary(pieces, eog=[0])


ROOM = build("room", seq('stays.room_type("', choice(["entire room", "private room", "shared room"]), '")\n'))


def test_it_writes_only_sentences_of_the_grammar_and_is_reproducible():
    backend = RandomBackend(vocabulary=byte_vocabulary((b"entire", b"room", b"pri")), seed=3)
    grammar = build("num", seq("n=", digits(1, 3)))
    texts = [backend.complete(Prompt("t", f"request {i}"), grammar=grammar).text for i in range(40)]
    assert all(matches(grammar, t) for t in texts)
    assert len(set(texts)) > 10  # it does choose
    assert texts == [backend.complete(Prompt("t", f"request {i}"), grammar=grammar).text for i in range(40)]
    other = RandomBackend(vocabulary=byte_vocabulary(), seed=4)
    assert texts != [other.complete(Prompt("t", f"request {i}"), grammar=grammar).text for i in range(40)]


def test_each_choice_is_uniform_among_the_allowed_tokens():
    backend = RandomBackend(vocabulary=byte_vocabulary())
    seen = Counter(backend.complete(Prompt("t", str(i)), grammar=ROOM).text for i in range(900))
    assert set(seen) == {f'stays.room_type("{r}")\n' for r in ("entire room", "private room", "shared room")}
    assert all(250 < n < 350 for n in seen.values()), seen  # one byte decides: e, p or s, a third each


def test_score_draws_the_best_option_uniformly():
    backend = RandomBackend(vocabulary=byte_vocabulary(), seed=1)
    options = ["a", "bb", "ccc", "dddd"]
    best = Counter(backend.score(Prompt("t", str(i)), options).best for i in range(800))
    assert set(best) == set(options) and all(150 < n < 250 for n in best.values()), best
    assert backend.score(Prompt("t", "x"), options).logprobs == backend.score(Prompt("t", "x"), options).logprobs


def test_free_text_has_no_chance_baseline():
    with pytest.raises(GenerationError, match="only under a grammar"):
        RandomBackend(vocabulary=byte_vocabulary()).complete(Prompt("t", "hello"))


def test_info_says_what_it_is():
    info = RandomBackend(vocabulary=byte_vocabulary(), seed=7).info()
    assert info.name == "random" and info.extra["seed"] == 7 and "uniform" in info.source


# ------------------------------------------------------------------- through the engine


def _wrong_programs(result) -> list[str]:
    """The sections whose code, the model's, did something else than the reference's."""
    return [s.name for s in result.sections if s.source == "model" and s.right is False]


def test_every_random_travel_program_that_means_another_trip_is_a_model_failure(tiny_db):
    from tests.domains import doubles
    from tripsmt.planner.engine import run_program
    from tripsmt.planner.travel.domain import TravelDomain

    travel = TravelDomain(tiny_db)
    # two cuisines and two house rules: a section that names one of them twice runs, and means
    # another trip (line orders alone mean the same one)
    spec = travel.load(tiny_spec(local_constraint={"house rule": ["parties", "pets"], "cuisine": ["Chinese", "Indian"],
                                                   "transportation": "no flight"}).to_dict())
    failures = rights = 0
    for seed in range(10):
        result = run_program(travel, spec, RandomBackend(vocabulary=byte_vocabulary(), seed=seed), sandbox=doubles)
        assert result.verified  # whatever chance wrote, the answer shown is checked
        if _wrong_programs(result):
            assert result.model_failure is not None, (seed, _wrong_programs(result))
            assert result.model_meaning != result.reference_meaning
            failures += 1
        else:
            assert result.model_failure is None and result.model_meaning == result.reference_meaning, seed
            rights += 1
        c = result.choices()
        assert c["forced"] + c["chosen"] + c["not_asked"] == 9 and c["chosen_right"] <= c["chosen"]
    assert failures and rights  # chance is sometimes right, often not: both paths were taken


@pytest.mark.parametrize("name", ["block", "task_allocation", "warehouse"])
def test_every_random_domain_program_that_means_another_problem_is_a_model_failure(name):
    from tests.domains import doubles
    from tests.test_engine import SMALL
    from tripsmt.planner.domains import get_domain
    from tripsmt.planner.engine import run_program

    domain = get_domain(name)
    query = SMALL[name] if name != "warehouse" else {**SMALL[name], "station_task": [[], [1], [7]],
                                                     "coordinates": [[0, 0], [1, 0], [2, 0]]}
    spec = domain.load(query)
    outcomes = Counter()
    for seed in range(8):
        result = run_program(domain, spec, RandomBackend(vocabulary=byte_vocabulary(), seed=seed), sandbox=doubles)
        assert result.verified
        wrong = _wrong_programs(result)
        assert (result.model_failure is not None) == bool(wrong), (seed, wrong, result.model_failure)
        outcomes["wrong" if wrong else "right"] += 1
    assert outcomes["wrong"] > 0, outcomes

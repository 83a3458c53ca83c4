"""Fast constrained decoding over a made-up vocabulary: exactly the grammar's tokens, greedy."""

from __future__ import annotations

import pytest

from tests.conftest import need_module
from tripsmt.planner.llm.grammar import (
    DEAD,
    build,
    choice,
    compile_grammar,
    digits,
    seq,
)

pytestmark = pytest.mark.llm

PIECES = [b"", b"<eos>", b"a", b"b", b"ab", b"abc", b"c", b"1", b"12", b"123", b"x", b"(", b'"', b"\xe2\x82", b"\xac",
          b"\xe2\x82\xac", b"ab", b" ", b"cab"]
EOS = 1


# numpy (and so planner.llm.constrain) is imported by fixtures, not at module level: the fast suite
# deselects these tests, and a module-level import would fail its collection where numpy is absent
@pytest.fixture(scope="module")
def np():
    return need_module("numpy", "it comes with llama-cpp-python; make test-model runs these")


@pytest.fixture(scope="module")
def constrain(np):
    from tripsmt.planner.llm import constrain

    return constrain


@pytest.fixture
def v(constrain):
    pieces = list(PIECES)
    pieces[EOS] = b""  # control tokens have no text
    return constrain.Vocabulary(pieces, eog=[EOS])


@pytest.fixture
def pick(constrain):
    return constrain.pick


def brute_allowed(v, m, state) -> set[int]:
    return {i for i, p in enumerate(v.pieces) if p and i not in v.eog and m.walk(state, p) != DEAD}


def test_allowed_tokens_equal_a_brute_force_check(v):
    grammars = [
        build("g1", seq(choice(["ab", "abc"]), digits(1, 3))),
        build("g2", seq("€", choice(["a", "cab"]))),
        build("g3", choice(["a b", "ab c", "x"])),
    ]
    for g in grammars:
        m = compile_grammar(g)
        todo, seen = [m.start], set()
        while todo:  # every reachable state of the automaton
            state = todo.pop()
            if state in seen:
                continue
            seen.add(state)
            assert set(v.allowed(m, state).tolist()) == brute_allowed(v, m, state), (g.name, state)
            todo.extend(s for s in m.table(state) if s != DEAD)


def test_pick_is_the_best_admitted_token_and_eos_only_when_complete(v, pick, np):
    m = compile_grammar(build("g", seq(choice(["ab", "abc"]), digits(1, 3))))
    logits = np.full(len(v), -10.0, dtype=np.float32)
    logits[[10, 2, 4, 5]] = [9.0, 5.0, 6.0, 7.0]  # "x" is best but refused; then "abc"
    first = pick(v, m, m.start, logits)
    assert first.token == 5 and not first.eog
    logits = np.full(len(v), -10.0, dtype=np.float32)
    logits[EOS] = 10.0
    logits[9] = 1.0
    second = pick(v, m, first.state, logits)
    assert second.token == 9  # eos refused: the grammar needs a digit
    third = pick(v, m, second.state, logits)
    assert third.eog  # "abc123" is complete and the model prefers ending


def test_pick_falls_back_to_the_vocabulary_walk_when_top_k_all_fail(v, pick, np):
    m = compile_grammar(build("digit", digits(1, 1)))
    logits = np.arange(len(v), dtype=np.float32)  # "cab" is best, digits are far down
    choice_ = pick(v, m, m.start, logits, top_k=2)
    assert choice_.scanned and choice_.token == 7  # "1" is the only one-digit token


def test_vocabulary_round_trips_through_its_cache_file(tmp_path, v, constrain):
    v.save(tmp_path / "v.npz")
    back = constrain.Vocabulary.load(tmp_path / "v.npz")
    assert back.pieces == v.pieces and back.eog == v.eog and back.keys == v.keys
    assert back.ids.tolist() == v.ids.tolist()
    m = compile_grammar(build("g", seq(choice(["ab", "abc"]), digits(1, 3))))
    assert back.allowed(m, m.start).tolist() == v.allowed(m, m.start).tolist()


def test_pick_equals_brute_force_greedy_on_random_logits(v, pick, np):
    """Narrow and wide states alike: the pick is the best admitted token (eos only when complete)."""
    from tripsmt.planner.llm.grammar import chars, star

    rng = np.random.default_rng(0)
    grammars = [build("g1", seq(choice(["ab", "abc"]), digits(1, 3))), build("wide", star(chars("^x"))),
                build("g2", seq("€", choice(["a", "cab"])))]
    for g in grammars:
        m = compile_grammar(g)
        states = [m.start] + [s for s in m.table(m.start) if s != DEAD][:5]
        for state in states:
            for _ in range(30):
                logits = rng.normal(size=len(v)).astype(np.float32)
                got = pick(v, m, state, logits, top_k=2)
                admitted = brute_allowed(v, m, state)
                if m.accepting(state):
                    admitted |= v.eog
                if not admitted:  # e.g. inside a UTF-8 character no token starts there
                    assert got is None
                    continue
                best = max(admitted, key=lambda t: logits[t])
                assert got.token == best, (g.name, state)
                assert got.eog == (best in v.eog)


def test_wide_states_use_top_k_rounds_not_the_walk(v, pick, np):
    from tripsmt.planner.llm.grammar import chars, star

    m = compile_grammar(build("wide", star(chars("^x"))))
    logits = np.zeros(len(v), dtype=np.float32)
    logits[10] = 9.0  # "x": refused
    logits[2] = 5.0  # "a"
    got = pick(v, m, m.start, logits, top_k=1)
    assert got.token == 2 and not got.scanned

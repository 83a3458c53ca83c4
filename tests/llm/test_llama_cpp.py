"""The llama-cpp backend on the real bundled model (marked ``model``; skipped without it)."""

from __future__ import annotations

import json

import pytest
from tripsmt.planner.llm.base import Prompt
from tripsmt.planner.llm.grammar import (
    build,
    choice,
    compile_grammar,
    digits,
    from_json_schema,
    lit,
    parse,
    seq,
)

from tests.conftest import need_model

pytestmark = pytest.mark.model

FEW = "".join(
    f"Request: a trip from {a} to {b} for {n} people.\nCode: trip(origin=\"{a}\", dest=\"{b}\", people={n})\n\n"
    for a, b, n in [("Atlanta", "Miami", 2), ("Boston", "Austin", 4), ("Chicago", "Seattle", 1)]
)
CITIES = ["Atlanta", "Boston", "Chicago", "Denver", "Miami", "Seattle", "Austin"]
TRIP = build("trip", seq('trip(origin="', choice(CITIES), '", dest="', choice(CITIES), '", people=', digits(1, 2), ")"))


@pytest.fixture(scope="module")
def backend():
    need_model()
    from tripsmt.planner.llm.llama_cpp import _ENGINES, LlamaCppBackend

    # the caches (vocabulary, prefix states) go to the test session's own cache folder, which
    # tests/conftest.py sets for every test (an environment variable set here would be removed by
    # its isolation before the next test, and the engines made in one test would use another folder)
    _ENGINES.clear()
    yield LlamaCppBackend()
    _ENGINES.clear()


def ask(city_from: str, city_to: str, n: int) -> Prompt:
    return Prompt("test/trip", FEW + f"Request: a trip from {city_from} to {city_to} for {n} people.\nCode:")


def test_constrained_output_is_a_sentence_and_uses_forced_runs(backend):
    before = backend.stats.get("forced_tokens", 0)
    out = backend.complete(ask("Denver", "Seattle", 3), grammar=TRIP, max_tokens=40)
    assert compile_grammar(TRIP).matches(out.text), out.text
    assert out.finish == "stop"
    assert backend.stats["forced_tokens"] - before >= 5  # 'trip(origin="', '", dest="', … never sampled
    assert out.text.startswith('trip(origin="Denver", dest="Seattle"'), out.text


def test_prefix_is_reused_within_the_process(backend):
    first = backend.complete(ask("Boston", "Miami", 2), grammar=TRIP, max_tokens=40)
    second = backend.complete(ask("Austin", "Chicago", 5), grammar=TRIP, max_tokens=40)
    assert second.cached_tokens >= len(FEW) // 6  # the few-shot prefix (~4 characters a token)
    assert second.cached_tokens > first.prompt_tokens - 20


def test_llama_cpp_grammar_sampler_agrees_on_validity(backend):
    from tripsmt.planner.llm.llama_cpp import LlamaCppBackend

    slow = LlamaCppBackend(fast_grammar=False)
    out = slow.complete(ask("Denver", "Seattle", 3), grammar=TRIP, max_tokens=40)
    assert compile_grammar(TRIP).matches(out.text), out.text
    assert slow.stats["fallback_grammar_calls"] >= 1


def test_recursive_grammar_falls_back_to_llama_cpp(backend):
    nested = build("nested", seq(lit("["), choice([lit("x"), lit("y")]), lit("]")))  # regular, for contrast
    assert compile_grammar(nested)
    from tripsmt.planner.llm.base import Grammar

    recursive = Grammar("list", 'root ::= "[" item "]"\nitem ::= "x" | "[" item "]"\n')
    assert not parse(recursive.gbnf).regular
    before = backend.stats["fallback_grammar_calls"]
    out = backend.complete(Prompt("test/nested", "Nested brackets: [[x]] [x] "), grammar=recursive, max_tokens=12)
    assert backend.stats["fallback_grammar_calls"] == before + 1
    depth = out.text.count("[")
    assert out.finish == "length" or out.text == "[" * depth + "x" + "]" * depth, out.text


def test_json_schema(backend):
    schema = {"type": "object", "properties": {"origin": {"enum": CITIES}, "people": {"type": "integer", "minimum": 1}}}
    prompt = Prompt("test/json", 'Trip from Boston for 2 people: {"origin":"Boston","people":2}\n'
                                 "Trip from Miami for 3 people:")
    out = backend.complete(prompt, json_schema=schema, max_tokens=30)
    assert compile_grammar(from_json_schema(schema)).matches(out.text), out.text
    assert json.loads(out.text)["origin"] in CITIES


def test_free_completion_stops_at_stop_strings_and_max_tokens(backend):
    out = backend.complete(ask("Denver", "Seattle", 3), max_tokens=40, stop=["\n"])
    assert "\n" not in out.text and out.text.strip().startswith("trip(")
    short = backend.complete(ask("Denver", "Seattle", 3), max_tokens=3)
    assert short.finish == "length" and short.completion_tokens == 3


def test_score_ranks_the_obvious_option_first(backend):
    prompt = Prompt("test/score", FEW + "Request: a trip from Denver to Seattle for 3 people.\nCode: trip(origin=\"")
    options = ["Denver", "Boston", "Atlanta", "Chicago", "Miami"]
    scores = backend.score(prompt, options)
    assert scores.best == "Denver", scores.logprobs
    assert all(lp < 0 for lp in scores.logprobs)
    assert abs(sum(scores.probabilities()) - 1) < 1e-9


def test_score_sums_token_logprobs_like_greedy_generation(backend):
    """The option the model generates greedily scores at least as well as any other."""
    prompt = ask("Chicago", "Austin", 2)
    greedy = backend.complete(prompt, max_tokens=6).text
    other = " print(" if not greedy.startswith(" print(") else " trip("
    scores = backend.score(prompt, [greedy, other])
    assert scores.logprobs[0] >= scores.logprobs[1]


def test_prefix_cache_across_processes(backend, tmp_path):
    """A new process loads the template's shared prefix from disk instead of evaluating it."""
    import json
    import subprocess
    import sys

    backend.complete(Prompt("test/disk", FEW + "Request: one.\nCode:"), max_tokens=2)
    backend.complete(Prompt("test/disk", FEW + "Request: two.\nCode:"), max_tokens=2)  # saves the shared prefix
    script = (
        "import json, sys\n"
        "from tripsmt.planner.llm.base import Prompt\n"
        "from tripsmt.planner.llm.llama_cpp import LlamaCppBackend\n"
        "b = LlamaCppBackend()\n"
        "out = b.complete(Prompt('test/disk', sys.argv[1]), max_tokens=2)\n"
        "print(json.dumps({'loads': b.stats['prefix_cache_loads'], 'cached': out.cached_tokens}))\n"
    )
    done = subprocess.run([sys.executable, "-c", script, FEW + "Request: three.\nCode:"], capture_output=True,
                          text=True, check=True)
    got = json.loads(done.stdout.strip().splitlines()[-1])
    assert got["loads"] == 1
    assert got["cached"] >= len(FEW) // 6


def test_our_grammars_are_accepted_by_llama_cpp(backend):
    """Every kind of grammar the builders make initialises llama.cpp's own grammar sampler."""
    import llama_cpp

    engine = backend._get_engine(64)
    vocab = llama_cpp.llama_model_get_vocab(engine.llm.model)
    grammars = [TRIP, from_json_schema({"type": "array", "items": {"type": "string", "maxLength": 3}, "maxItems": 2}),
                build("tricky", seq(lit('q"\\\n\t]^-€'), choice(["a", "b"])))]
    for g in grammars:
        sampler = llama_cpp.llama_sampler_init_grammar(vocab, g.gbnf.encode(), b"root")
        assert sampler, g.name
        llama_cpp.llama_sampler_free(sampler)


def test_info_reads_the_gguf(backend):
    info = backend.info()
    assert info.backend == "llama-cpp" and info.context_length and info.size_bytes > 10_000_000
    assert info.source


def test_score_is_the_sum_over_the_option_tokens(backend):
    """Against an independent step-by-step computation: a multi-token option whose later tokens
    are unlikely (the wrong city) scores the sum of every token's log-probability."""
    import numpy as np

    prompt = ask("Denver", "Seattle", 3)
    option = ' trip(origin="Boston", dest="Miami"'
    scores = backend.score(prompt, [option, " trip("])
    engine = backend._get_engine(64)
    toks, opt = engine.tokenize(prompt.text, bos=True), engine.tokenize(option, bos=False)
    steps = []
    for i, token in enumerate(opt):
        engine.set_prompt(toks + opt[:i])
        row = engine.logits().astype(np.float64)
        steps.append(float(row[token] - (row.max() + np.log(np.exp(row - row.max()).sum()))))
    assert len(opt) >= 4 and min(steps[1:]) < -2  # later tokens carry real weight
    assert scores.logprobs[0] == pytest.approx(sum(steps), abs=0.5 + 0.2 * len(opt))
    assert abs(scores.logprobs[0] - steps[0]) > 2


def test_free_text_inside_a_grammar(backend):
    """Wide states (any character but a quote) go through the top-k rounds, not the vocabulary
    walk; the answer is still exactly a sentence of the grammar."""
    from tripsmt.planner.llm.grammar import chars, rep

    g = build("quoted", seq('name="', rep(chars('^"\\n'), 1, 40), '"'))
    out = backend.complete(Prompt("test/quoted", 'The city of Paris: name="Paris"\nThe city of Rome: '), grammar=g,
                           max_tokens=30)
    assert compile_grammar(g).matches(out.text) or out.finish == "length", out.text
    assert out.text.startswith('name="')

"""Grammar builders, the GBNF parser/validator and the byte automaton."""

from __future__ import annotations

import json

import pytest
from tripsmt.planner.llm.base import Grammar
from tripsmt.planner.llm.errors import GrammarError
from tripsmt.planner.llm.grammar import (
    DEAD,
    NotRegular,
    build,
    chars,
    choice,
    compile_grammar,
    digits,
    from_json_schema,
    integer,
    json_string,
    lit,
    matches,
    number,
    opt,
    parse,
    ref,
    rep,
    seq,
    star,
    utf8_sequences,
    validate,
)

ROOM = build(
    "room-type",
    seq(lit("stays.room_type("), choice(['"entire room"', '"private room"', '"not shared room"']), lit(")\n")),
)


def test_the_example_from_the_task_builds_and_admits_only_its_sentences():
    assert ROOM.gbnf.startswith("root ::= ")
    for ok in ['stays.room_type("entire room")\n', 'stays.room_type("not shared room")\n']:
        assert matches(ROOM, ok)
    for bad in [
        'stays.room_type("entire room")',  # missing newline
        'stays.room_type("entire")\n',
        'stays.room_type("entire room")\n\n',
        'stays.room_type( "entire room")\n',
        "",
    ]:
        assert not matches(ROOM, bad), bad


def test_forced_runs_stop_at_the_first_choice():
    m = compile_grammar(ROOM)
    assert m.forced(m.start) == b'stays.room_type("'
    state = m.walk(m.start, b'stays.room_type("')
    assert {chr(lo) for lo, _ in m.byte_ranges(state)} == {"e", "p", "n"}
    after = m.walk(m.start, b'stays.room_type("pr')
    assert m.forced(after) == b'ivate room")\n'
    assert m.is_final(m.walk(after, m.forced(after)))
    # a complete sentence may end: an optional tail is never forced
    opt_tail = compile_grammar(build("optional", seq("ab", opt("c"))))
    assert opt_tail.forced(opt_tail.start) == b"ab"


def test_forced_run_never_ends_inside_a_utf8_character():
    g = build("euro", seq("price: €", choice(["1", "2"])))
    m = compile_grammar(g)
    assert m.forced(m.start) == "price: €".encode()
    # two characters sharing their first two bytes (€ U+20AC and ₭ U+20AD): the run stops before them
    g2 = build("two", seq("x", choice(["€", "₭"])))
    m2 = compile_grammar(g2)
    assert m2.forced(m2.start) == b"x"


def test_repetition_bounds():
    g = build("digits", seq(digits(2, 4), "!"))
    assert matches(g, "12!") and matches(g, "1234!")
    assert not matches(g, "1!") and not matches(g, "12345!") and not matches(g, "12a!")
    g = build("star", seq(star("ab"), rep("c", 1, None), opt("d")))
    for ok in ["c", "ababcc", "abcd"]:
        assert matches(g, ok), ok
    for bad in ["", "abd", "aabc", "cdd"]:
        assert not matches(g, bad), bad
    assert matches(build("exact", rep("x", 3, 3)), "xxx") and not matches(build("exact", rep("x", 3, 3)), "xx")


def test_bad_builder_input_is_a_grammar_error():
    with pytest.raises(GrammarError):
        rep("x", 3, 1)
    with pytest.raises(GrammarError):
        choice([])
    with pytest.raises(GrammarError):
        build("bad", ref("my_rule"), {"my_rule": "x"})  # underscores are not GBNF names
    with pytest.raises(GrammarError):
        build("bad", ref("missing"))
    with pytest.raises(GrammarError):
        build("bad", "x", {"root": "y"})
    with pytest.raises(GrammarError):
        seq("a", 3)  # type: ignore[arg-type]


def test_rules_and_refs():
    g = build("call", seq("f(", ref("city"), ",", ref("city"), ")"), {"city": choice(['"Atlanta"', '"St. Louis"'])})
    assert "city ::= " in g.gbnf
    assert matches(g, 'f("Atlanta","St. Louis")') and not matches(g, 'f("Atlanta")')


def test_special_characters_round_trip_through_gbnf():
    tricky = 'quote " back \\ nl \n tab \t bracket ] caret ^ dash - hash # é 😀 \x01'
    g = build("tricky", lit(tricky))
    assert matches(g, tricky)
    assert not matches(g, tricky[:-1])
    cls = build("cls", seq(rep(chars('^"\\\\'), 1, None), chars("a-c^\\]-")))
    assert "\\x5E" in cls.gbnf and "\\x2D" in cls.gbnf  # llama.cpp knows no \^ or \- escape
    m = compile_grammar(cls)
    assert m.matches("héllo€😀-") and m.matches("x^") and m.matches("x]") and m.matches("xb")
    assert not m.matches('ab"c') and not m.matches("xd")


@pytest.mark.parametrize(
    "text",
    [
        "root ::= foo",  # undefined rule
        'root ::= "a',  # unterminated literal
        'x ::= "a"',  # no root
        'root ::= root "a"',  # left recursion
        'root ::= a\na ::= "x" | a "y"',  # indirect left recursion
        "root ::= [b-a]",  # reversed range
        'root ::= "a" \\q',
        'root ::= "\\q"',  # unknown escape
        'root ::= "\\-"',  # llama.cpp has no \- escape
        'root ::= "a"{3,1}',
        "root ::= [^\\x00-\\U0010FFFF]",  # matches nothing
        'root ::= "a" b ::= "c"',  # two rules on one line
        'root ::= ("a"',
        'root ::= "a"\nroot ::= "b"',
        "",
        "root ::= [a-",
        'root ::= "\\uD800"',  # a surrogate
    ],
)
def test_invalid_gbnf_is_refused_with_a_message(text):
    with pytest.raises(GrammarError) as info:
        parse(text)
    assert info.value.message


def test_validate_names_the_grammar():
    with pytest.raises(GrammarError, match="my-grammar"):
        validate(Grammar("my-grammar", "root ::= nowhere"))


def test_recursive_grammars_are_valid_but_not_regular():
    g = Grammar("nested", 'root ::= "(" root ")" | "x"\n')
    assert not validate(g).regular
    with pytest.raises(NotRegular):
        compile_grammar(g)
    assert validate(ROOM).regular


def test_parser_reads_llama_cpp_style_grammars():
    text = r"""
# a comment
root   ::= item ("," ws item)*   # trailing comment
item   ::= [a-z]+ | num
num    ::= "-"? [0-9]{1,3} ("." [0-9]+)?
ws     ::= [ \t]?
"""
    g = Grammar("list", text)
    m = compile_grammar(g)
    for ok in ["abc", "abc, -12.5,x", "1,2,3"]:
        assert m.matches(ok), ok
    for bad in ["", "abc,", "1234", "ABC", "a,  b"]:
        assert not m.matches(bad), bad


def test_multiline_alternatives_and_groups():
    g = Grammar("multi", 'root ::= "a" |\n  "b" | (\n  "c"\n  "d" )\n')
    m = compile_grammar(g)
    assert [m.matches(t) for t in ("a", "b", "cd", "c")] == [True, True, True, False]
    # as in llama.cpp, a newline ends a rule outside parentheses: a line may not start with '|'
    with pytest.raises(GrammarError):
        parse('root ::= "a"\n  | "b"\n')


def test_numbers_and_strings():
    g = build("n", seq(integer(), " ", number(negative=False), " ", json_string(5)))
    m = compile_grammar(g)
    for ok in ['0 1.5 "abc"', '-42 10 ""', '7 0.25 "a\\"b\\u00e9"']:
        assert m.matches(ok), ok
    for bad in ['01 1 "a"', "1 -1.5 \"a\"", '1 1. "a"', '1 1 "abcdef"', '1 1 "a\nb"']:
        assert not m.matches(bad), bad


SCHEMA = {
    "type": "object",
    "properties": {
        "org": {"enum": ["Atlanta", "St. Louis"]},
        "days": {"type": "integer", "minimum": 1},
        "dates": {"type": "array", "items": {"type": "string", "maxLength": 10}, "minItems": 1, "maxItems": 3},
        "house_rule": {"type": ["string", "null"]},
        "flags": {"type": "array", "items": {"$ref": "#/$defs/flag"}},
        "budget": {"anyOf": [{"type": "number", "minimum": 0}, {"type": "null"}]},
    },
    "$defs": {"flag": {"type": "boolean"}},
}


def test_json_schema_grammar_admits_compact_json_that_fits_the_schema():
    g = from_json_schema(SCHEMA, "spec")
    good = {"org": "St. Louis", "days": 3, "dates": ["2022-03-01"], "house_rule": None, "flags": [True, False],
            "budget": 1200.5}
    assert matches(g, json.dumps(good, separators=(",", ":")))
    assert not matches(g, json.dumps(good))  # spaces
    for change in [{"org": "Boston"}, {"days": -1}, {"days": "3"}, {"dates": []}, {"dates": ["a", "b", "c", "d"]},
                   {"dates": ["2022-03-01-x"]}, {"flags": [1]}, {"budget": -3}]:
        bad = {**good, **change}
        assert not matches(g, json.dumps(bad, separators=(",", ":"))), change
    reordered = dict(reversed(list(good.items())))
    assert not matches(g, json.dumps(reordered, separators=(",", ":")))


@pytest.mark.parametrize(
    "schema",
    [
        {"type": "string", "pattern": "^a+$"},
        {"type": "object"},  # free-form
        {"$ref": "#/$defs/node", "$defs": {"node": {"type": "array", "items": {"$ref": "#/$defs/node"}}}},
        {"$ref": "https://example.com/schema"},
        {"type": "date"},
        {"enum": []},
    ],
)
def test_unsupported_json_schemas_are_refused(schema):
    with pytest.raises(GrammarError):
        from_json_schema(schema)


def test_a_choice_of_literals_forces_what_it_can():
    g = build("cuisine", choice(["Chinese", "Italian", "Indian"]))
    assert matches(g, "Indian") and not matches(g, "Ind") and not matches(g, "Thai")
    m = compile_grammar(g)
    assert m.forced(m.walk(m.start, b"Ita")) == b"lian"
    assert m.forced(m.walk(m.start, b"In")) == b"dian"
    assert m.forced(m.walk(m.start, b"I")) == b""  # Italian or Indian: a choice
    assert m.walk(m.start, b"In") != DEAD and m.walk(m.start, b"Ix") == DEAD


def test_utf8_sequences_cover_exactly_the_range():
    for lo, hi in [(0, 0x7F), (0x80, 0x7FF), (0x7F, 0x800), (0x800, 0xFFFF), (0x10000, 0x10FFFF), (0x41, 0x1F600)]:
        seqs = utf8_sequences(lo, hi)
        for cp in {lo, hi, (lo + hi) // 2, min(hi, lo + 1), 0x7FF, 0x800, 0xFFFF, 0x10000}:
            if 0xD800 <= cp <= 0xDFFF:
                continue
            enc = chr(cp).encode()
            hit = any(len(s) == len(enc) and all(a <= b <= c for (a, c), b in zip(s, enc)) for s in seqs)
            assert hit == (lo <= cp <= hi), (hex(lo), hex(hi), hex(cp))


def test_the_language_of_a_grammar_is_counted_and_listed_when_finite():
    from tripsmt.planner.llm.grammar import language_size, sentences

    assert language_size(ROOM) == 3
    assert sentences(ROOM, 3) == ['stays.room_type("entire room")\n', 'stays.room_type("not shared room")\n',
                                  'stays.room_type("private room")\n']
    assert sentences(ROOM, 2) is None  # more than the limit
    one = build("one", seq(lit("plan.cheapest()\n")))
    assert language_size(one) == 1 and sentences(one, 5) == ["plan.cheapest()\n"]
    # shared prefixes and optional parts: each sentence once
    opt_g = build("opt", seq(lit("pick(10"), opt(seq(lit(", distinct="), choice(["True", "False"]))), lit(")")))
    assert language_size(opt_g) == 3 and set(sentences(opt_g, 9)) == {"pick(10)", "pick(10, distinct=True)",
                                                                      "pick(10, distinct=False)"}
    bounded = build("list", seq("[", choice(['"a"', '"b"']), rep(seq(", ", choice(['"a"', '"b"'])), 0, 1), "]"))
    assert language_size(bounded) == 2 + 4
    for loop in (build("digits", digits(1)), build("star", seq("[", choice(["a", "b"]), star(seq(",", "a")), "]"))):
        assert language_size(loop) == float("inf") and sentences(loop, 1000) is None
    # a recursive grammar is not counted (treated as unbounded)
    rec = Grammar("rec", 'root ::= "(" root ")" | "x"\n')
    assert language_size(rec) == float("inf") and sentences(rec, 10) is None

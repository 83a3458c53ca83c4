"""The extractor over text written from its own vocabulary: no request ends in an exception.

The command fuzz suite (tests/fuzz/) feeds ``parse`` random text, which rarely forms the phrases
the extractor's rules look for, so a rule that reads past the end of a phrase ("2 people, for 20
years": an age word as the last word, an IndexError) was found by people, not by the suite. Here
hypothesis writes requests from the extractor's own words, read at test time (never copied):

* every entry of ``planner/extract/tables/*.toml`` (a table's keys, its words and phrases; an
  entry that is a regular expression gives phrases it matches);
* phrases that match the regular expressions of ``planner/extract/*.py`` (``st.from_regex``);
* the city and state names of the database (and their lower-case, typed forms);
* numbers (small, large, negative, ordinals, ranges), dates ("3/4", "3.21~3.24", "2022-03-16"),
  money ("$1.2k", "1,500 bucks") and punctuation;

1 to 40 of them, joined by spaces, commas, newlines or nothing, with a rare word (a pattern's
phrase, a number, a date) at the very start and the very end, where a rule that reads one word
too far fails. The property: ``parse_request`` returns a reading (or, for a request with no
words, the one clear "the request is empty"), within a bounded time, and every field's evidence
is the request's own words.

The default suite runs the ``quick`` budget; ``make test-slow`` the ``long`` one
(``TRIPSMT_FUZZ_EXAMPLES`` sets the number for a longer run by hand, as in tests/fuzz/).
"""

from __future__ import annotations

import datetime as dt
import os
import re
import string
import time
import tomllib
import warnings
from functools import cache
from importlib import import_module, resources
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.errors import SpecError
from tripsmt.planner.extract import parse_request
from tripsmt.planner.paths import demo_db

BUDGETS = {"quick": int(os.environ.get("TRIPSMT_FUZZ_QUICK_WORDS", "100")),
           "long": int(os.environ.get("TRIPSMT_FUZZ_EXAMPLES", "3000"))}
BUDGET_PARAMS = [pytest.param("quick", id="quick"), pytest.param("long", id="long", marks=pytest.mark.slow)]
#: a request read slower than this has hung (the extractor reads one in milliseconds; the machine is shared)
SECONDS = float(os.environ.get("TRIPSMT_FUZZ_WORD_SECONDS", "10"))
#: the databases whose places the requests name: the bundled demo, and the TravelPlanner database imported from
#: ../shared (added by the ``dbs`` fixture, which needs the shared folder: a failure under CI=true, not a skip)
DB_PATHS: list[Path] = [demo_db()]
TODAY = dt.date(2026, 1, 10)
#: what a pattern's phrase may be made of: what a person types (no control characters, no other whitespace)
ALPHABET = string.ascii_letters + string.digits + string.punctuation + " "


# ------------------------------------------------------------------------ the extractor's words
def _strings(value) -> list[str]:
    """Every string in a table's value: its keys and its leaves."""
    if isinstance(value, str):
        return [value]
    if isinstance(value, dict):
        return [s for k, v in value.items() for s in [k, *_strings(v)]]
    if isinstance(value, list):
        return [s for v in value for s in _strings(v)]
    return []


def _is_pattern(s: str) -> bool:
    return bool(re.search(r"\\[bswdWSD]|\(\?|[\[\]|*+]", s))


@cache
def table_entries() -> tuple[list[str], list[str]]:
    """The entries of every phrase table: (words and phrases, regular expressions)."""
    words, patterns = set(), set()
    for item in resources.files("tripsmt.planner.extract").joinpath("tables").iterdir():
        if item.name.endswith(".toml"):
            for s in _strings(tomllib.loads(item.read_text(encoding="utf-8"))):
                (patterns if _is_pattern(s) else words).add(s)
    good = []
    for p in sorted(patterns):
        try:
            re.compile(p)
        except re.error:
            words.add(p)  # a phrase with a bracket in it, not a pattern
        else:
            good.append(p)
    return sorted(w for w in words if w.strip()), good


@cache
def module_patterns() -> list[re.Pattern]:
    """The regular expressions of the extractor's modules."""
    out = []
    for item in sorted(resources.files("tripsmt.planner.extract").iterdir(), key=lambda i: i.name):
        if item.name.endswith(".py"):
            mod = import_module(f"tripsmt.planner.extract.{item.name[:-3]}")
            out += [v for v in vars(mod).values() if isinstance(v, re.Pattern) and isinstance(v.pattern, str)]
    return out


def _phrase_of(pattern) -> st.SearchStrategy[str]:
    # cut, not filtered: a filter that rejects long phrases makes some patterns retry for minutes
    return st.from_regex(pattern, fullmatch=True, alphabet=ALPHABET).map(lambda s: s[:80])


def _easy(pattern: str) -> bool:
    """Whether hypothesis writes phrases of ``pattern`` quickly: a lookaround is checked by filtering what it
    writes, which for some of the extractor's patterns retries for minutes"""
    return not re.search(r"\(\?<?[=!]", pattern)


def _literal_words(pattern: str) -> list[str]:
    """The words spelt out in a pattern (``\\b(?:smok(?:e|ing))`` gives "smok", "ing"): fragments too, as typos."""
    return re.findall(r"[a-z][a-z'-]+", re.sub(r"\[[^\]]*\]|\\[a-zA-Z]|\(\?P?<\w+>|\{[\d,]*\}", " ", pattern))


@cache
def hard_pattern_words() -> list[str]:
    """The words of the patterns :func:`phrases` leaves out (those with lookarounds)."""
    _, patterns = table_entries()
    return sorted({w for p in patterns + [p.pattern for p in module_patterns()] if not _easy(p)
                   for w in _literal_words(p)})


@cache
def phrases() -> st.SearchStrategy[str]:
    """Phrases the regular expressions of the tables and the modules match."""
    _, patterns = table_entries()
    easy = [p for p in patterns + [p.pattern for p in module_patterns()] if _easy(p)]
    return st.one_of([_phrase_of(p) for p in easy])


def place_names() -> list[str]:
    return _place_names(tuple(DB_PATHS))


@cache
def _place_names(paths: tuple[Path, ...]) -> list[str]:
    names = set()
    for path in paths:
        db = TravelDB(path)
        names.update(db.city_names())
        names.update(db.state_names())
    return sorted(names)


# ------------------------------------------------------------------------ the tokens
NUMBER = st.one_of(
    st.integers(0, 40).map(str),
    st.integers(-10, 10**6).map(str),
    st.integers(10**6, 10**30).map(str),
    st.integers(1, 31).map(lambda n: f"{n}{'st' if n % 10 == 1 else 'nd' if n % 10 == 2 else 'rd' if n % 10 == 3 else 'th'}"),
    st.integers(0, 99).map(lambda n: f"{n}th"),
    st.floats(0, 1e6, allow_nan=False).map(lambda f: f"{f:.2f}"),
    st.sampled_from(["0", "00", "1e308", "-3", "3²", "½", "٣", "1,500", "2.000", "10-12", "3-5", "2 to 4", "3x"]),
)
DATE = st.one_of(
    st.builds(lambda m, d: f"{m}/{d}", st.integers(0, 13), st.integers(0, 32)),
    st.builds(lambda m, d, e: f"{m}.{d}~{m}.{e}", st.integers(1, 12), st.integers(1, 31), st.integers(1, 31)),
    st.builds(lambda m, d, e: f"{m}/{d}-{m}/{e}", st.integers(1, 12), st.integers(1, 31), st.integers(1, 31)),
    st.builds(lambda y, m, d: f"{y}-{m:02d}-{d:02d}", st.sampled_from([2022, 2026, 1999, 9999, 1]),
              st.integers(0, 13), st.integers(0, 32)),
    st.builds(lambda d, m: f"{d}.{m}.", st.integers(1, 31), st.integers(1, 12)),
    st.sampled_from(["3/4/22", "12/31/9999", "31.12.2022", "march 3-5", "Mar 3rd", "the 20th", "3/7-3/9/2022"]),
)
MONEY = st.one_of(
    st.builds(lambda n, s: f"${n}{s}", st.integers(0, 10**7), st.sampled_from(["", "k", "K", " grand", ".50"])),
    st.builds(lambda a, b: f"${a}.{b}k", st.integers(0, 99), st.integers(0, 9)),
    st.builds(lambda n, w: f"{n} {w}", st.integers(0, 10**5), st.sampled_from(["bucks", "dollars", "usd", "euros"])),
    st.sampled_from(["$", "$1,500", "1.5k", "$-500", "-$500", "$1e308", "2k-3k", "$2,000-2,500", "~$1200", "USD 2,400"]),
)
PUNCTUATION = st.sampled_from(list(",.!?-—–()/~&+:;'\"") + ["...", "…", "->", "→", "--", "?!", ", ", " - ", "\n"])


@cache
def tokens() -> st.SearchStrategy[str]:
    """One word or phrase of a request (the table words most often)."""
    words, _ = table_entries()
    table_word = st.sampled_from(words)
    place = st.sampled_from(place_names())
    place = st.one_of(place, place.map(str.lower))
    return st.one_of(table_word, table_word, table_word, place, NUMBER, DATE, MONEY, PUNCTUATION, phrases(),
                     st.sampled_from(hard_pattern_words()))


@cache
def rare_tokens() -> st.SearchStrategy[str]:
    """What stands at a request's very start or end: a pattern's phrase, a number, a date, money, an age word."""
    return st.one_of(phrases(), NUMBER, DATE, MONEY, st.sampled_from(["years", "yrs", "old", "year-old", "months", "of",
                                                                   "and", "&", "+", "-", "k", "$", "'s"]))


SEPARATORS = st.sampled_from([" "] * 8 + [", ", "", "\n", ". ", " - ", "  "])


@st.composite
def requests(draw) -> str:
    """1 to 40 tokens, a rare one at each end (sometimes), joined as a person might."""
    middle = draw(st.lists(tokens(), min_size=0, max_size=38))
    head = draw(st.none() | rare_tokens())
    tail = draw(st.none() | rare_tokens())
    parts = [p for p in [head, *middle, tail] if p is not None] or [draw(tokens())]
    out = parts[0]
    for p in parts[1:]:
        out += draw(SEPARATORS) + p
    return out


# ------------------------------------------------------------------------ the property
def _squeezed(s: str) -> str:
    return re.sub(r"\s+", " ", s)


def check_reads(text: str, db: TravelDB) -> None:
    """``parse_request`` reads ``text`` within :data:`SECONDS`, and every evidence is the request's own words."""
    started = time.perf_counter()
    try:
        req = parse_request(text, db, today=TODAY)
    except SpecError as exc:
        assert not text.strip(), f"refused a request with words in it: {exc.message} ({text!r})"
        return
    seconds = time.perf_counter() - started
    assert seconds < SECONDS, f"{seconds:.1f} s to read {text!r}"
    whole = _squeezed(text)
    for name, f in req.fields.items():
        # the words for several places ("not decided yet between …") are joined by "; ", each the request's own
        for part in [] if f.evidence is None else _squeezed(f.evidence).split("; "):
            assert part in whole, f"{name}'s evidence {f.evidence!r} is not in {text!r}"
    req.to_dict()  # what `parse --json` prints
    try:
        req.to_spec()  # what `plan` makes of it: a spec, or one clear error
    except SpecError:
        pass


@pytest.fixture(scope="module")
def dbs(shared_tp_db) -> list[TravelDB]:
    if shared_tp_db not in DB_PATHS:
        DB_PATHS.append(shared_tp_db)
    return [TravelDB(path) for path in DB_PATHS]


@pytest.mark.parametrize("budget", BUDGET_PARAMS)
def test_the_extractor_reads_text_of_its_own_words(budget, dbs):
    @settings(max_examples=BUDGETS[budget], deadline=None, database=None,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much, HealthCheck.data_too_large])
    @given(text=requests(), which=st.integers(0, len(dbs) - 1))
    def run(text, which):
        check_reads(text, dbs[which])

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # from_regex on patterns with lookarounds warns that it may generate non-matches
        run()


def test_the_vocabulary_is_read_from_the_tables_and_the_patterns():
    """The strategy's words come from the extractor (a table emptied or renamed shows here)."""
    words, patterns = table_entries()
    assert {"wife", "dollars", "tomorrow"} <= set(words)
    assert len(patterns) > 20 and len(module_patterns()) > 100
    assert sum(map(_easy, patterns + [p.pattern for p in module_patterns()])) > 150
    assert {"day", "the"} <= set(hard_pattern_words())
    assert "Chicago" in place_names() or "Alpha" in place_names() or len(place_names()) > 10

"""Words no reading used flag the field they bear on (planner/extract/audit.py): the person is asked
instead of the field being read wrong in silence."""

from __future__ import annotations

import pytest
from tripsmt.planner.extract import parse_request

from .conftest import TODAY

BASE = "Chicago to Denver, March 3-5 2026, me and my wife, $1,200"


def flagged(db, text):
    r = parse_request(text, db, today=TODAY)
    return {n for n in r.fields if r.fields[n].uncertain}, r


def test_a_plain_request_flags_nothing(demo):
    assert flagged(demo, BASE)[0] == set()


@pytest.mark.parametrize(
    "extra, field",
    [
        (", and 3 more may join", "people_number"),  # a number beside a people word
        (", or maybe 1500", "budget"),  # a bare number large enough to be money
        (", though April works too", "date"),  # a month the dates do not use
        ("@Denver and Burlington", "dest"),  # a name joined to a place read, that is no place here
        ("@Denver via Burlington", "dest"),  # a capitalised name after a place cue
        (", pets are a no for the host", "house_rule"),  # a negation after a wish read as wanted
    ],
)
def test_a_stray_word_flags_its_field(demo, extra, field):
    text = BASE.replace("Denver", extra[1:]) if extra.startswith("@") else BASE + extra
    got, r = flagged(demo, text)
    assert field in got, r.fields[field]
    assert r.fields[field].note  # the note quotes the words


def test_a_weekday_that_is_not_the_dates_weekday_flags_the_dates(demo):
    got, r = flagged(demo, "Chicago to Denver, Friday March 3 to March 5 2026, me and my wife, $1,200")
    assert "date" in got and "Tuesday" in r.fields["date"].note  # 2026-03-03 is a Tuesday
    got, _ = flagged(demo, "Chicago to Denver, Tuesday March 3 to March 5 2026, me and my wife, $1,200")
    assert "date" not in got


@pytest.mark.parametrize("extra", [", the kids are 4 and 7", " (2 adults, 2 kids)", ", a 5-star hotel is not needed",
                                   ", leaving at 9am", ", the kids are all aged 8 or 9", ", our son is now 13",
                                   ", grandma and grandpa are in their 80s", ", we r all 21+", ", they are five and eight",
                                   ", i need 2 go soon"])
def test_ages_times_and_ratings_bear_on_no_field(demo, extra):
    got, _ = flagged(demo, BASE.replace("me and my wife", "a family of 4") + extra)
    assert not got & {"people_number", "budget", "date", "days"}


def test_a_request_naming_several_destination_cities_is_audited_too(demo):
    # (the list of destination names once shadowed the audit's list of name spans: a crash)
    got, r = flagged(demo, "Chicago to Denver and Phoenix, March 3-5 2026, me and my wife, $1,200")
    assert r.value("dest") == ["Denver", "Phoenix"] and "dest" in got


@pytest.mark.parametrize(
    "text, field",
    [
        # a companion phrase without the writer, in a request in the first person: does the writer go?
        ("I'm booking Chicago to Denver, March 3-5 2026, for my wife and our son, $1,200", "people_number"),
        # a son or daughter of no stated age: is anyone under 10 (the place must allow children)?
        ("Chicago to Denver, March 3-5 2026, me and my son, $1,200", "house_rule"),
        # a word about flying or driving that no reading used
        ("Chicago to Denver, March 3-5 2026, me and my wife, $1,200, flying up is an option", "transportation"),
        # "party" beside no parties rule
        ("Chicago to Denver, March 3-5 2026, me and my wife, $1,200, it's for a birthday party", "house_rule"),
        # a budget too small for a trip
        ("Chicago to Denver, March 3-5 2026, me and my wife, budget $1.5", "budget"),
        # two places given as the start
        ("from Chicago to Denver, March 3-5 2026, me and my wife, $1,200, leaving from Phoenix", "org"),
    ],
)
def test_guards_for_what_a_careful_agent_would_ask(demo, text, field):
    got, r = flagged(demo, text)
    assert field in got, r.fields[field]


def test_the_guards_stay_quiet_when_the_words_settle_it(demo):
    for text in ("Chicago to Denver, March 3-5 2026, me and my two adult sons, $1,200",
                 "Chicago to Denver, March 3-5 2026, me and my wife, $1,200, flights are fine",
                 "Chicago to Denver, March 3-5 2026, a party of 2, $1,200"):
        got, r = flagged(demo, text)
        assert not got & {"house_rule", "transportation", "people_number"}, (text, got)


@pytest.mark.parametrize(
    "text, field",
    [
        # a negation further back than the reading looks: is the wish meant?
        ("Chicago to Denver, March 3-5 2026, me and my wife, $1,200, we are not planning on bringing our dog", "house_rule"),
        # no word says which place is the start: both are read in the order written, and asked
        ("Denver. Chicago. March 3-5 2026, me and my wife, $1,200", "dest"),
    ],
)
def test_more_guards(demo, text, field):
    got, r = flagged(demo, text)
    assert field in got, r.fields[field]


@pytest.mark.parametrize(
    "extra",
    [", we can't wait to bring our dog", ", a flat that doesn't prohibit cats", ", no 'no pets' places please",
     ", a host who doesn't say no to guests", ", not subject to visitor restrictions"],
)
def test_the_negation_guard_knows_double_negation_and_idioms(demo, extra):
    got, r = flagged(demo, BASE + extra)
    assert "house_rule" not in got and r.value("house_rule"), (extra, r.fields["house_rule"])

"""Budgets (planner/extract/money.py) and how they meet the traveller count and the length: phrasing
classes (issue 13, second round), each with variants written before looking at the corpora's phrasing."""

from __future__ import annotations

import datetime as dt

import pytest
from tripsmt.planner.extract.money import find_budget
from tripsmt.planner.extract.text import Text


def budget(text, taken=()):
    r = find_budget(Text(text), taken=list(taken))
    return r.value, r.uncertain, r.per


@pytest.mark.parametrize(
    "text, amount",
    [
        # a range with no currency: its upper end
        ("budget idk like 1200-1500", 1500), ("me and my sister. 300-400", 400), ("budget 1,200 - 1,500", 1500),
        ("we can do 900 to 1100", 1100),
        # "about" written as a suffix or a sign
        ("we're 2, 700ish", 700), ("me + wife, 350ish", 350), ("~1500 total", 1500), ("1500-ish", 1500),
        ("around 2k-ish", 2000),
        # European number formats
        ("Our budget is 1.500 dollars.", 1500), ("2.000 USD for everything", 2000), ("budget 2.500 euros", 2500),
        ("budget: 1.250,00 USD", 1250), ("$1,250.50 total", 1250.5), ("1,5k", 1500), ("2 000 dollars", 2000),
    ],
)
def test_ranges_approximations_and_european_numbers(text, amount):
    assert budget(text)[0] == amount


@pytest.mark.parametrize(
    "text, amount, per",
    [
        ("3 ppl 300/person", 300, "person"), ("$250/pp", 250, "person"), ("1k a head", 1000, "person"),
        ("400 per pax", 400, "person"), ("200 a day", 200, "day"), ("we can do $250 a day", 250, "day"),
        ("$150 each day", 150, "day"), ("150/day", 150, "day"),
    ],
)
def test_per_person_and_per_day_words(text, amount, per):
    v, _, p = budget(text)
    assert (v, p) == (amount, per)


def test_per_person_per_day_is_both():
    r = find_budget(Text("3 of us, budget 300 pp a day"))
    assert (r.amount, r.per) == (300, "person-day")
    assert find_budget(Text("100 per person per day")).per == "person-day"


def test_a_per_night_amount_is_asked():
    r = find_budget(Text("we can spend $150 a night"))
    assert r.per == "night"


@pytest.mark.parametrize(
    "text, amount",
    [
        ("2 ppl houston to dallas, march 26 - 28, 1100, we want american food", 1100),
        ("from denver to tucson mar 4-6 2 ppl 800 we want a whole apt", 800),
        ("3 of us, chicago to denver march 3-5. 1500. we smoke", 1500),
        ("need flights only from miami to new york march 7-10, 2 ppl, 2000", 2000),
        ("el paso to denver march 5-8 4 ppl 2000. 2 of us smoke", 2000),
    ],
)
def test_a_lone_bare_number_set_off_by_itself_is_the_budget(demo, text, amount):
    from tripsmt.planner.extract import parse_request

    f = parse_request(text, demo, today=dt.date(2026, 1, 10)).fields["budget"]
    assert (f.value, f.uncertain) == (amount, False), f.note


@pytest.mark.parametrize(
    "text",
    [
        "idk 800?", "maybe 600", "not sure, 900 or 1200",  # hedged or two candidates: asked
        "room 1204, 2 ppl",  # a number that names something else
        "flight 1234 lands at noon", "we need about 1000 sq ft", "route 66 road trip, 2500 miles",
    ],
)
def test_a_bare_number_that_may_be_something_else_is_asked_or_left(text):
    v, unsure, _ = budget(text, [])
    assert v is None or unsure


def test_numbers_that_are_not_money():
    for text in ("3 nights, 2 ppl, 4 stars", "we r all 21+", "flight at 1500 hours", "a 1000 sq ft place",
                 "zip 30301", "I-95 the whole way", "2 ppl in room 203"):
        v, unsure, _ = budget(text, [])
        assert v is None or unsure, text


@pytest.mark.parametrize(
    "text, amount, unsure",
    [
        # a per-person amount needs the count; a per-day one the length; both, both
        ("3 of us from chicago to denver march 3-6, budget like 100 pp per day", 1200, False),
        ("3 of us from chicago to denver for 5 days, budget 300 pp a day", 4500, False),
        ("chicago to denver mar 4-6 2 ppl, 200 a day", 600, False),
        ("portland to seattle 3/11-3/13 3 ppl 300/person", 900, False),
        ("me and the boys (4 of them) from atlanta to miami march 25-28, 1k a head", 5000, False),
        ("3 of us from chicago to denver march 4-6. oh wait my cousin is coming too so 4. budget 500 each", 2000, False),
        ("going to denver w my 2 roommates march 10-13 from chicago, 600 each", 1800, False),
        # a per-night amount: times the nights, and asked (the room alone, or everything?)
        ("chicago to denver march 3-6, 2 of us, $150 a night", 450, True),
    ],
)
def test_amounts_per_person_day_and_night_are_multiplied_out(demo, text, amount, unsure):
    from tripsmt.planner.extract import parse_request

    f = parse_request(text, demo, today=dt.date(2026, 1, 10)).fields["budget"]
    assert (f.value, f.uncertain) == (amount, unsure), f.note


def test_a_per_person_amount_with_an_unknown_count_is_missing():
    from tripsmt.planner.extract.derive import Context, derive  # noqa: F401

    r = find_budget(Text("we can each do $400"))
    assert (r.amount, r.per) == (400, "person")



@pytest.mark.parametrize("text, amount", [("me and my mom budgte 1400", 1400), ("buget: 900", 900),
                                          ("our budjet is about 2000", 2000), ("bugdet 1,500", 1500)])
def test_a_slip_in_the_budget_word(text, amount):
    assert budget(text)[0] == amount


@pytest.mark.parametrize("text, amount", [("company gives me 1500", 1500), ("we wanna go with like 1200", 1200),
                                          ("we got about 900", 900), ("Money for all is 1700 USD", 1700)])
def test_words_that_give_an_amount(text, amount):
    assert budget(text) == (amount, False, None)


@pytest.mark.parametrize("text, amount", [("me and 3 buddies, 800 dogs r coming", 800), ("2 ppl, 1200 pets allowed pls", 1200),
                                          ("3 of us, 900 kids under 10 welcome", 900)])
def test_a_big_number_before_a_count_word_is_an_amount_run_into_the_next_words(text, amount):
    assert budget(text, [])[0] == amount


def test_a_count_of_things_is_no_amount():
    assert budget("me and my 2 dogs", [])[0] is None
    assert budget("a place with 3 bedrooms", [])[0] is None


def test_a_bare_year_like_number_after_a_date_is_asked():
    v, unsure, _ = budget("orlando march 26-29, 2000", [])
    assert v == 2000 and unsure
    v, unsure, _ = budget("2 ppl, 2000", [])
    assert (v, unsure) == (2000, False)
    assert budget("we have been going since 2019", [])[0] is None


@pytest.mark.parametrize(
    "text, amount",
    [
        ("Our budget is about £1,500, which at today's rate is roughly $2,000, so please work to $2,000.", 2000),
        ("£1,500 (about $2,000)", 2000), ("1.500 euros, so roughly 1,650 USD", 1650),
        ("budget is 2000 CAD which is about 1500 USD", 1500),
    ],
)
def test_a_foreign_amount_with_its_dollars_takes_the_dollars(text, amount):
    assert budget(text)[:2] == (amount, False)


def test_a_foreign_amount_alone_is_read_as_dollars_to_confirm():
    v, unsure, _ = budget("budget 2.000 euros")
    assert v == 2000 and unsure


@pytest.mark.parametrize(
    "text",
    [
        # an amount for something other than the whole trip or a traveller: asked
        "$600 per couple", "$150 per room", "$2,000 a week for a 5-day trip", "about $300 per flight",
        "we have $1,500 for the hotel", "$800 for flights",
    ],
)
def test_an_amount_for_something_else_is_asked(text):
    v, unsure, per = budget(text)
    assert v is None or unsure or per is not None


@pytest.mark.parametrize("text", ["money is no issue", "budget isn't a concern", "the budget doesn't matter",
                                  "unlimited budget", "cost is no issue"])
def test_no_budget_in_other_words(text):
    r = find_budget(Text(text))
    assert r.value is None and r.note and "no budget" in r.note


@pytest.mark.parametrize("text, amount", [("budget is a grand", 1000), ("about a grand total", 1000),
                                          ("one grand tops", 1000)])
def test_a_grand(text, amount):
    assert budget(text)[0] == amount


def test_a_few_grand_is_asked():
    v, unsure, _ = budget("a few grand")
    assert v is None or unsure


def test_a_couple_grand_is_two_thousand_to_confirm():
    assert budget("we have a couple grand") == (2000, True, None)


def test_a_slash_before_a_per_person_word():
    assert budget("$1200/per person")[2] == "person"
    assert budget("150 / night")[2] == "night"


@pytest.mark.parametrize("text, amount", [("2k budget, 2.5k max", 2500), ("budget $1,800, absolute max $2,000", 2000),
                                          ("we'll split 2000", 2000)])
def test_a_ceiling_among_several_amounts_and_a_split(text, amount):
    assert budget(text)[0] == amount

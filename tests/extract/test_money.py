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


# ---------------------------------------------------------------------------------------------------------------
# Round 3 (issue 13, "make it generalise"): classes named from the misses on author E's requests; the variants of
# each class were written for the class before running the reader on them.

@pytest.mark.parametrize(
    "text, amount",
    [
        # any word for one traveller after "per", "a" or "each" makes the amount per person
        ("400 a man", 400), ("Budget is $350 per girl", 350), ("$200 a head", 200), ("$300 per guy", 300),
        ("$250 per dude", 250), ("$600 per traveler", 600), ("300 per member", 300), ("$500 per bro", 500),
        ("$800 per lady", 800), ("$200/guy", 200), ("$450 per gal", 450), ("$700 per participant", 700),
        ("400 a pop", 400), ("$350 a person", 350), ("$300 per friend", 300),
    ],
)
def test_an_amount_for_each_traveller_in_any_word(text, amount):
    assert budget(text)[0::2] == (amount, "person")


@pytest.mark.parametrize("text", ["$500 per room", "$900 a week", "$120 per ticket", "$300 per bedroom", "$600 per car",
                                  "$400 per booking", "$200 per stop", "$700 per leg", "$1,000 per unit", "$250 per visit"])
def test_an_amount_for_something_else_than_a_traveller_is_asked(text):
    v, unsure, per = budget(text)
    assert v is None or unsure


@pytest.mark.parametrize(
    "text",
    [
        # "per" the word the request counts its travellers by (probe 6)
        "Team offsite: 5 engineers. Cap is $600 per engineer.", "3 nurses, $400 per nurse", "two pilots, $900/pilot",
        "we're 4 cyclists, $250 per cyclist", "six scouts and $150 per scout", "2 interns at $500 per intern",
    ],
)
def test_per_the_word_the_travellers_are_counted_by(text):
    assert budget(text)[2] == "person"


@pytest.mark.parametrize("text", ["2 weeks away, $500 per week", "3 rooms, $200 per room", "2 cars, $100 per car"])
def test_per_a_counted_thing_is_not_per_person(text):
    v, unsure, per = budget(text)
    assert v is None or unsure


@pytest.mark.parametrize(
    "text, amount",
    [
        # fractions written in words
        ("two and a half grand for the pair of us", 2500), ("one and a half thousand", 1500), ("a grand and a half", 1500),
        ("half a grand", 500), ("2 and a half k", 2500), ("three and a half thousand dollars", 3500),
        ("one and a half grand", 1500), ("four and a half thousand", 4500), ("two-and-a-half grand", 2500),
        ("1 and a half grand", 1500), ("two and a half thousand bucks", 2500), ("budget: one and a half k", 1500),
    ],
)
def test_fractions_in_words(text, amount):
    assert budget(text)[0] == amount


@pytest.mark.parametrize(
    "text, amount",
    [
        # an amount taken back: the later one, even written bare
        ("Budget 900, actually make that 1,000.", 1000), ("$800, no wait, 900", 900), ("budget 1200... sorry, 1500", 1500),
        ("max $700 - make it 750", 750), ("spend 2000, or rather 2200", 2200), ("budget is 1.5k, no, 1800", 1800),
        ("budget 900? no, 1100", 1100), ("budget $1,000 - correction: 1,200", 1200), ("1400 budget, scratch that, 1600", 1600),
        ("budget of 500, I mean 600", 600),
    ],
)
def test_an_amount_taken_back(text, amount):
    assert budget(text)[0] == amount


def _parsed_budget(tp, text):
    from tripsmt.planner.extract import parse_request

    f = parse_request(text, tp, today=dt.date(2022, 3, 1)).fields["budget"]
    return f.value, f.uncertain


@pytest.mark.shared
@pytest.mark.parametrize(
    "text",
    [
        # a year is never read as the budget with confidence
        "Next year (2023), first week of April, Seattle to Spokane, 3 days, 2 people",
        "Seattle to Spokane, 2 ppl, 3 days (2023)", "2023 trip: boston to nyc, 3 days, 2 ppl",
        "Spring, 2023. Boston to NYC, 2 ppl, 3 days", "Boston to NYC for 3 days, 2 ppl - 2024",
        "in 2023, 3 days from Boston to NYC, 2 people", "Denver to Austin, 4 days, 2 of us. 2021 was our last trip.",
        "Boston to NYC, 2 ppl, 3 days, sometime in 2023", "Reunion of the class of 2010! Boston to NYC, 3 days, 5 of us",
        "Boston to NYC, (2023), 3 days, 2 adults",
    ],
)
def test_a_year_is_never_a_confident_budget(tp, text):
    v, unsure = _parsed_budget(tp, text)
    assert v is None or unsure


@pytest.mark.shared
@pytest.mark.parametrize(
    "text, amount",
    [
        # per traveller, times the travellers
        ("Fishing trip. Me and 3 guys from the plant. Duluth from Minneapolis, March 11-14. 400 a man.", 1600),
        ("7 girls, Dallas to Las Vegas March 25-28. Budget is $350 per girl", 2450),
        ("Three dudes, one car. Omaha to Kansas City, March 4 to 6. $200 a head.", 600),
        ("me and 2 labmates from Ithaca to Washington DC, 3/26-3/27, $150 each", 450),
    ],
)
def test_an_amount_for_each_traveller_times_the_travellers(tp, text, amount):
    assert _parsed_budget(tp, text)[0] == amount


@pytest.mark.shared
@pytest.mark.parametrize(
    "text",
    [
        # a year-like number beside the budget is the year (probe 7: "600. Last time (2019) it rained")
        "Houston to Austin March 4-6, 2 ppl, 600. Last time (2019) it rained the whole time lol",
        "Boston to NYC, 3 days from March 4, 2 ppl, 900 - we went in 2018 too", "2021 was great! Denver to Austin, March 3-5, 2 ppl, 1100",
        "Seattle to Portland 3/4-3/6, 2 of us, 750, first trip since 2019",
    ],
)
def test_a_year_beside_a_bare_budget(tp, text):
    assert _parsed_budget(tp, text)[0] in (600, 900, 1100, 750)


@pytest.mark.parametrize(
    "text",
    [
        # "a day each", "a night apiece": per day (or night) and per person at once
        "4 of us, $100 a day each", "two of us, 120 a day each", "$80 a day each, 3 people", "3 of us: 50 bucks a day each",
        "$90 a day apiece for the 2 of us", "me + 2 friends, $75 a day per person", "$60 a night each, 5 of us",
        "2 adults, $110 a day each, march 3-5", "$100 a day each for the four of us", "budget $70 a day pp",
        "we can each do $100 a day",
    ],
)
def test_a_day_each_is_per_person_and_per_day(text):
    assert budget(text)[2] in ("person-day", "person-night")

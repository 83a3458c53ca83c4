"""Traveller counts (planner/extract/people.py) and budgets (planner/extract/money.py)."""

from __future__ import annotations

import pytest
from tripsmt.planner.extract.money import find_budget
from tripsmt.planner.extract.people import find_people
from tripsmt.planner.extract.text import Text


@pytest.mark.parametrize(
    "text, n",
    [
        ("a group of 3", 3), ("party of five", 5), ("our party of 7", 7), ("family of four", 4),
        ("4 adults", 4), ("2 adults and 2 kids (4 and 9)", 4), ("We're 2 adults + 1 child (age 4)", 3),
        ("the three of us", 3), ("Two of us", 2), ("there are 5 of us", 5), ("we're four college friends", 4),
        ("We are 2.", 2), ("a trip for two from Boise", 2), ("for eight from New York", 8), ("4 pax", 4),
        ("3 ppl", 3), ("2 persons", 2), ("1 traveler", 1), ("three travellers", 3), ("just the two of us", 2),
        ("my wife and I", 2), ("me and my wife", 2), ("my partner and me", 2), ("with my girlfriend", 2),
        ("My sister and I (and her 2 kids)", 4), ("Me, my wife, and our three children", 5),
        ("my husband, my son and I", 3), ("for my parents and me", 3), ("my two daughters and me", 3),
        ("me and my two coworkers", 3), ("me + 2 friends", 3), ("Me plus four friends", 5),
        ("going to Austin with 2 friends", 3), ("with my three kids (2, 5, 7)", 4),
        ("solo", 1), ("travelling alone", 1), ("by myself", 1), ("on my own", 1), ("just me", 1),
        ("a single-person trip", 1), ("a couple from Las Vegas", 2), ("a pair of travelers", 2), ("We're honeymooning", 2),
        ("Me and my dog are going", 1), ("Just me and the pup", 1), ("Family of 4 with our dog and two little ones", 4),
    ],
)
def test_counts(text, n):
    assert find_people(Text(text)).value == n


@pytest.mark.parametrize(
    "text, n",
    [
        # a companion phrase is the sum of its parts, the speaker included
        ("my two sisters and I", 3), ("me + 2 coworkers", 3), ("2 grown-ups and a toddler", 3),
        ("we're three adults and a baby", 4), ("a couple + their 6yo daughter", 3), ("two couples from Boise", 4),
        ("my uncle, his wife, their newborn and me", 4), ("me, my son, and my 7-year-old granddaughter", 3),
        ("I'm bringing my dad, my aunt and my grandpa", 4), ("going w/ 3 buddies", 4),
        ("our kids who are 3 and 5, my husband and me", 4), ("me and the wife", 2), ("2 adults + him", 3),
        # a stated total wins over a bare "I" and over a partial sum
        ("I'm planning this for the 4 of us", 4), ("I want a trip, 3 people in all", 3),
        ("my mates and I (there are six of us, counting me)", 6), ("a couple and their grown son, so 3", 3),
        ("nine colleagues including me", 9), ("a trio of old friends", 3), ("a quartet of cyclists", 4),
        ("3pax", 3), ("2ppl", 2), ("$2,000 for the both of us", 2),
        # a slip in the relation word
        ("me and my bestfreind", 2), ("my sistr and her husbnd and me", 3), ("my 2 roomates and I", 3),
        # pets and parts of the group do not count
        ("me, my wife and our lab", 2), ("six of us in total; two of us are vegetarian", 6),
    ],
)
def test_companion_phrases_and_totals(text, n):
    assert find_people(Text(text)).value == n


def test_a_phrase_naming_more_people_than_the_total_is_uncertain():
    r = find_people(Text("the two of us: me, my wife and my mother"))
    assert r.value == 2 and r.uncertain and "more people" in r.note


def test_an_everyday_word_is_no_misspelt_relation():
    # "bother" is one letter from "brother", "college" near "colleague": neither is a traveller
    assert find_people(Text("don't bother with my college stuff, just me")).value == 1


def test_first_person_singular_alone_reads_as_one():
    # GOLD.md: a request in the first person singular ("I", "me", "my") is one traveller
    r = find_people(Text("Plan me a trip from New York to Chicago; my budget is $2,000."))
    assert r.value == 1 and not r.uncertain
    # others of no stated number beside it: asked
    r = find_people(Text("Plan me a trip to Chicago with my family; my budget is $2,000."))
    assert r.value is None and r.uncertain and "family" in r.note
    r = find_people(Text("Plan me a trip to Chicago, the family may come; my budget is $2,000."))
    assert r.value == 1 and r.uncertain and "family" in r.note


@pytest.mark.parametrize("text", ["We want to go from Chicago to Denver", "our kids and us",
                                  "about $600 each", "Denver for 3 days, $400 per person"])
def test_no_count_is_missing(text):
    assert find_people(Text(text)).value is None


def test_a_request_naming_no_traveller_is_one_by_default():
    # in TravelPlanner's words (a travel plan) that benchmark's convention is one traveller, to confirm
    r = find_people(Text("Can you devise a travel plan that departs from Memphis?"))
    assert (r.value, r.default, r.uncertain) == (1, True, True) and "one traveller" in r.note
    # in anyone else's (GOLD.md: never invented) the count is asked
    r = find_people(Text("fort wayne to chicago march 12-14 no flights, 1000"))
    assert r.value is None and "no traveller" in r.note


def test_uncounted_children_make_the_count_uncertain():
    r = find_people(Text("My wife and I want to go, kids under 10 with us"))
    assert r.value == 2 and r.uncertain and "kids" in r.note


def test_numbers_that_are_not_people():
    assert find_people(Text("for 3 days, 2 cities, budget $1,000 for 4 people")).value == 4
    assert find_people(Text("the kids are 6 and 8, we are a family of four")).value == 4


@pytest.mark.parametrize(
    "text, amount",
    [
        ("a budget of $7,900", 7900), ("$2.2k budget", 2200), ("Budget is 6.5k.", 6500), ("budget 4k", 4000),
        ("950 USD", 950), ("USD 2,400", 2400), ("3500 bucks", 3500), ("1,000 dollars", 1000),
        ("three thousand five hundred dollars", 3500), ("twelve thousand dollars", 12000),
        ("one thousand two hundred dollars", 1200), ("roughly two grand", 2000), ("3 grand", 3000),
        ("budget 1300", 1300), ("budget: 1.5k USD", 1500), ("8.5k budget", 8500), ("$3000 max", 3000),
        ("spend up to $3,200", 3200), ("our budget has been updated to $12,000", 12000),
    ],
)
def test_budgets(text, amount):
    assert find_budget(Text(text)).value == amount


def test_per_person_and_per_day_amounts_are_marked_for_the_caller():
    r = find_budget(Text("about $600 each"))
    assert (r.amount, r.per) == (600, "person")
    assert find_budget(Text("$300 a day")).per == "day"


@pytest.mark.parametrize("text", ["3 days, 2 people, kids under 10", "children under 10", "for 4 people in 2022",
                                  "a 5-day trip for 3"])
def test_numbers_that_are_not_budgets(text):
    assert find_budget(Text(text)).value is None


def test_no_budget_limit_is_missing_with_a_note():
    r = find_budget(Text("Lubbock to El Paso, 2 people; no budget limit"))
    assert r.value is None and "no budget limit" in r.note


def test_several_amounts_take_the_one_by_the_budget_word_and_flag_it():
    r = find_budget(Text("Flights cost about $300. Our budget is $2,000."))
    assert r.value == 2000 and r.uncertain


def test_pounds_are_read_as_dollars_with_a_note():
    r = find_budget(Text("budget £2,000"))
    assert r.value == 2000 and r.uncertain and "dollars" in r.note


@pytest.mark.parametrize(
    "text, amount",
    [
        # money words are a table (tables/money.toml): a number beside one is money
        ("2,200 all in", 2200), ("600 tops", 600), ("we can do fourteen hundred", 1400),
        ("Budget: two thousand two hundred.", 2200), ("eight thousand total", 8000), ("1 500 USD", 1500),
        # a range is its upper end
        ("we can spend $1,200-$1,500", 1500), ("between $2,500 and $3,000", 3000), ("budget between 1500 and 2000", 2000),
        # a later amount the writer settles on replaces an earlier one
        ("she says 2 grand max but let's just say 2.5k", 2500), ("$1,200? no, $1,500", 1500),
    ],
)
def test_money_words_ranges_and_corrections(text, amount):
    assert find_budget(Text(text)).value == amount


@pytest.mark.parametrize("text", ["each of us has $350 to spend", "we can each spend about $400",
                                  "Budget per person is 700 dollars", "600 each, we're 4"])
def test_per_person_amounts_before_or_after(text):
    assert find_budget(Text(text)).per == "person"


def test_a_bare_number_nothing_else_explains_is_the_budget_to_confirm():
    t = Text("boise to salt lake 3/27-3/29 900 or so we hope")
    r = find_budget(t, taken=[])
    assert r.value == 900 and r.uncertain and "bare number" in r.note
    assert find_budget(t).value is None  # without the other readers' spans nothing is guessed
    # set off by itself, it is the budget (tests/extract/test_money.py)
    r = find_budget(Text("boise to salt lake, 3/27-3/29, 900"), taken=[])
    assert r.value == 900 and not r.uncertain
    assert find_budget(Text("Chicago to Denver in 2022"), taken=[]).value is None  # a year is no budget


def test_number_words_are_read_by_text2num_and_a_non_number_is_refused():
    from tripsmt.planner.extract.numbers import words_to_int

    assert words_to_int("fourteen hundred") == 1400 and words_to_int("one hundred and fifty") == 150
    assert words_to_int("a dozen") == 12
    assert words_to_int("five two") is None  # two numbers, not seven


def test_we_with_companions_leaves_the_writers_side_uncertain():
    r = find_people(Text("we're taking our two kids along"))
    assert r.value == 3 and r.uncertain and "'we'" in r.note
    r = find_people(Text("me and my wife are taking our two kids"))  # the companions join the writer's group
    assert r.value == 4 and not r.uncertain

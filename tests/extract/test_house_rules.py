"""House rules (the house-rule part of planner/extract/wishes.py): classes of round 3 (issue 13, "make it
generalise"), named from the misses on author E's requests; the variants of each class were written for the
class before running the reader on them."""

from __future__ import annotations

import pytest
from tripsmt.planner.extract.text import Text
from tripsmt.planner.extract.wishes import house_rules


def rule(text):
    w = house_rules(Text(text))
    return w.value, w.uncertain


def rules(value):
    return set(value if isinstance(value, list) else [value] if value else [])


@pytest.mark.parametrize(
    "text",
    [
        # people over at the place, in any word for people
        "gotta be a place where we can have ppl over", "we'll have folks over one night", "we want to have the crew over",
        "we'd like to have some peeps over", "I want to have the girls over for drinks", "we'll have a couple people over",
        "my cousins will swing by the place", "people will be coming over on saturday", "we plan to have my cousins over",
        "we'll host a few ppl one evening", "we'd invite some folks over", "we'll have our neighbours over",
        # probe 6: an event held at the place, a describing word before the people
        "we'd want to host a small dinner for clients at the place", "we're hosting a get-together on friday",
        "we'll host drinks for the team", "we're def having the other girls over one night",
        "we'll have a few old friends over",
    ],
)
def test_visitors_in_any_word_for_people(text):
    assert "visitors" in rules(rule(text)[0])


def test_a_party_and_visitors_together():
    assert rules(rule("a place where we can party and have ppl over")[0]) == {"parties", "visitors"}


@pytest.mark.parametrize(
    "text",
    [
        # a traveller of any relation named with an age under 10
        "me, my mom, my dad and my little brother (hes 7)", "my nephew, age 6, is coming", "my cousin who is 8 comes along",
        "me and my little sister (she's 5)", "my wife and I and our niece (4)", "me and my stepson, 9",
        "my brother, he's 6, and me", "me and my little cousin aged 7",
        "I want to travel with my wife and my two sons (they have 5 and 9 years)",
        "my wife, me and our baby. Baby is 10 months.", "me and my two sons of 5 and 9 years", "our baby, 10 months old, and us",
        "me, my husband, our girl of 4 years and my mother", "my boy (he's 6) and me", "me, my husband, 3 kids: 1, 3 and 5",
    ],
)
def test_a_traveller_of_any_relation_under_ten(text):
    assert rule(text)[0] == "children under 10"


@pytest.mark.parametrize("text", ["me and my sons (ages 12 and 14)", "me and my brother (he's 12)",
                                  "my nephew, age 15, and me", "me and my cousin who is 11"])
def test_a_traveller_named_with_an_age_of_ten_or_more(text):
    assert rule(text)[0] is None


@pytest.mark.parametrize(
    "text",
    [
        # children named who do not travel
        "just the two of us, kids at grandma's", "the kids are staying with their grandparents",
        "the kids are with my mom that week", "we're going without the kids", "a kid-free weekend for the two of us",
        "leaving the kids at home this time", "the kids stay home", "no kids this time!", "the kids are at camp that week",
        "grandma's watching the kids", "the children will be with their father", "adults only, the kids stay back",
    ],
)
def test_children_who_do_not_travel(text):
    assert rule(text)[0] is None


@pytest.mark.parametrize(
    "text",
    [
        # children of ten or more
        "wife + 2 kids, both above 10", "our kids are over 10", "two kids older than 10", "kids aged 11 and 13",
        "the kids are 12+", "two kids, all over ten", "our kids are teenagers", "me plus 6 high school students: the 6 kids",
        "my college-age kids", "the kids are in middle school", "3 kids, none under 10",
    ],
)
def test_children_of_ten_or_more(text):
    assert rule(text)[0] is None


@pytest.mark.parametrize(
    "text",
    [
        # a place that allows a party, in other words
        "the house has to be OK with a party", "we need a place that lets us party", "it must be fine with parties",
        "a party-ok place", "a rental that's cool with a party", "needs to allow a party", "somewhere we can party",
        "a place where partying is allowed", "ok for a party", "a house that permits a party", "we're allowed to party there?",
    ],
)
def test_a_place_that_allows_a_party(text):
    assert "parties" in rules(rule(text)[0])


@pytest.mark.parametrize(
    "text",
    [
        # a word for an animal that names none: no pets rule
        "Visiting my advisor's old lab in Pittsburgh", "we'll tour the lab at the university", "my lab partner and I",
        "a lab coat for the conference", "my research lab is hosting a workshop", "bird watching at the refuge",
        "an early bird flight", "the bird sanctuary on the coast", "a lab visit on Monday", "the computer lab",
    ],
)
def test_an_animal_word_that_names_no_animal(text):
    assert "pets" not in rules(rule(text)[0])


@pytest.mark.parametrize("text", ["we're bringing our lab", "our black lab Max comes along", "me and my lab",
                                  "the lab is coming with us", "traveling with our bird", "we have a bird that travels with us"])
def test_an_animal_word_for_an_animal_that_travels(text):
    assert "pets" in rules(rule(text)[0])


@pytest.mark.parametrize("text", ["me and my brother", "my sister, 30, and me", "me and my cousin, 3 of us in total",
                                  "my brother and I are 2", "my sisters (both in their 20s)",
                                  "my girl friend and I", "me and my boy friend"])
def test_a_brother_or_sister_with_no_young_age_asks_nothing(text):
    assert rule(text) == (None, False)


def _parsed(tp, text):
    from tripsmt.planner.extract import parse_request

    return parse_request(text, tp)


@pytest.mark.shared
@pytest.mark.parametrize(
    "text",
    [
        # the ages that settle the children rule explain their numbers: no "the request also says '5'"
        "Myself and family (wife + 2 kids, both above 10), Chicago to Seattle, 7 days from March 19, budget $8,000",
        "me, my husband, 3 kids: 1, 3 and 5. Killeen to San Antonio, 3/18-3/20, $1,000",
        "I travel with my wife and my two sons (they have 5 and 9 years), Miami to Atlanta, March 17-20, $2,500",
    ],
)
def test_ages_read_are_no_stray_numbers(tp, text):
    r = _parsed(tp, text)
    assert "also says" not in (r.fields["people_number"].note or "")

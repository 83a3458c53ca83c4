"""House rules, room types, transportation and cuisines (planner/extract/wishes.py)."""

from __future__ import annotations

import pytest
from tripsmt.planner.extract.text import Text
from tripsmt.planner.extract.wishes import (
    cuisines,
    house_rules,
    room_type,
    transportation,
)


@pytest.mark.parametrize(
    "text, rule",
    [
        ("we need a pet-friendly place", "pets"), ("we bring our dog", "pets"), ("we're bringing our cat", "pets"),
        ("Me and my dog are going", "pets"), ("accommodations that allow parties", "parties"),
        ("a place that lets us host a party", "parties"), ("we want to throw a party", "parties"),
        ("smoking allowed", "smoking"), ("We're smokers.", "smoking"), ("we both smoke", "smoking"),
        ("rooms where visitors are welcome", "visitors"), ("we'll want to have people over", "visitors"),
        ("we'll be hosting some friends at the place", "visitors"),
        ("kids under 10", "children under 10"), ("suitable for children under the age of 10", "children under 10"),
        ("two kids, ages 5 and 7", "children under 10"), ("the kids are 6 and 8", "children under 10"),
        ("with my three kids (2, 5, 7)", "children under 10"), ("The girls are 7 and 11.", "children under 10"),
        ("travelling with young children", "children under 10"), ("kid-friendly accommodation", "children under 10"),
        ("not subject to visitor restrictions", "visitors"),
    ],
)
def test_house_rules(text, rule):
    assert house_rules(Text(text)).value == rule


def test_several_house_rules_are_all_kept_in_order():
    assert house_rules(Text("Places must allow pets and kids under 10.")).value == ["pets", "children under 10"]
    assert house_rules(Text("the house must allow parties and visitors")).value == ["parties", "visitors"]


@pytest.mark.parametrize(
    "text",
    ["a party of five", "our party of 7", "no pets with us", "we don't have pets", "No smoking please",
     "a non-smoking room", "family of 3 (kid is 12)", "4 guests", "no kids", "no specific house rules"],
)
def test_no_house_rule(text):
    assert house_rules(Text(text)).value is None


def test_children_without_ages_are_a_rule_to_confirm():
    w = house_rules(Text("Need a place for us and her 2 kids"))
    assert w.value == "children under 10" and w.uncertain


def test_non_smoking_is_noted_not_stored():
    w = house_rules(Text("a non-smoking room please"))
    assert w.value is None and "non-smoking" in w.notes[0]


@pytest.mark.parametrize(
    "text, room",
    [
        ("entire rooms", "entire room"), ("an entire home/apartment", "entire room"), ("a whole house", "entire room"),
        ("a flat to ourselves", "entire room"), ("entire place to ourselves", "entire room"),
        ("private rooms", "private room"), ("our own private rooms", "private room"),
        ("we'd prefer shared rooms to save money", "shared room"), ("a hostel dorm is fine", "shared room"),
        ("no shared rooms", "not shared room"), ("non-shared rooms", "not shared room"),
        ("rooms that aren't shared", "not shared room"), ("rooms can't be shared", "not shared room"),
        ("we dont want shared rooms", "not shared room"), ("rooms must not be shared", "not shared room"),
        ("no self drive, private rooms", "private room"),
        ("we don't want to share rooms", "not shared room"), ("happy to share a room", "shared room"),
        ("we split the bill but never share rooms", "not shared room"),
    ],
)
def test_room_types(text, room):
    assert room_type(Text(text)).value == room


def test_not_shared_beside_a_positive_type_keeps_the_wider_one_to_confirm():
    w = room_type(Text("accommodations that are neither shared nor noisy, and should be private rooms"))
    assert w.value == "not shared room" and w.uncertain


@pytest.mark.parametrize(
    "text, ban",
    [
        ("we'd rather not fly", "no flight"), ("a journey without any flights", "no flight"),
        ("a journey that doesn't involve any flights", "no flight"), ("we'd rather avoid air travel", "no flight"),
        ("I'm terrified of flying so please keep me on the ground", "no flight"), ("No planes.", "no flight"),
        ("We don't fly.", "no flight"), ("we want to drive, not fly", "no flight"),
        ("our preferred mode of transportation is not flight-based", "no flight"),
        ("avoid flying if possible", "no flight"), ("we'd rather not take a plane", "no flight"),
        ("no self-driving", "no self-driving"), ("we can't drive", "no self-driving"), ("no self drive", "no self-driving"),
        ("none of us has a license", "no self-driving"), ("nobody in our group can drive", "no self-driving"),
        ("we don't have a car", "no self-driving"), ("no car rental", "no self-driving"),
        ("we prefer non-self-driving transportation", "no self-driving"),
        ("Please note that we'll not be engaging in any self-driving.", "no self-driving"),
        ("Flights are fine but we don't want to drive ourselves", "no self-driving"),
    ],
)
def test_transport_bans(text, ban):
    w = transportation(Text(text))
    assert w.value == ban
    assert w.span is not None


@pytest.mark.parametrize(
    "text",
    ["flying out of Detroit", "We don't mind flying.", "I'm open to flying or driving", "Flying between the islands is fine.",
     "Transportation details are currently flexible.", "we want to drive ourselves"],
)
def test_no_transport_ban(text):
    assert transportation(Text(text)).value is None


@pytest.mark.parametrize(
    "text, ban",
    [
        ("We'd rather drive than fly", "no flight"), ("we will drive rather than fly", "no flight"),
        ("we prefer cars over planes", "no flight"), ("I prefer to drive over flying", "no flight"),
        ("I'd sooner take the bus than a plane", "no flight"), ("we'd rather fly than drive", "no self-driving"),
        ("we prefer flying to driving", "no self-driving"),
    ],
)
def test_a_comparison_turns_down_the_other_mode_as_a_wish_to_confirm(text, ban):
    w = transportation(Text(text))
    assert (w.value, w.uncertain) == (ban, True)  # a preference, kept as a rule: the person confirms it


@pytest.mark.parametrize("text", ["we prefer to drive", "we'd rather fly", "I prefer flights in the morning"])
def test_a_preference_without_a_comparison_bans_nothing(text):
    assert transportation(Text(text)).value is None


def test_a_mode_a_spec_cannot_hold_is_a_note_not_a_ban():
    w = transportation(Text("no taxis, and no flights"))
    assert w.value == "no flight" and any("'taxis'" in n for n in w.notes)
    assert transportation(Text("we'll take the train")).value is None
    assert transportation(Text("we'll take the train")).notes


def test_evidence_includes_the_negation():
    w = transportation(Text("Chicago to Denver, we'd rather not fly"))
    assert Text("Chicago to Denver, we'd rather not fly").quote_span(w.span) == "we'd rather not fly"


def test_both_bans_keep_one_and_say_so():
    w = transportation(Text("no flights and no self-driving"))
    assert w.value == "no flight" and w.uncertain


@pytest.mark.parametrize(
    "text, want",
    [
        ("We fancy Chinese and American cuisines", ["Chinese", "American"]),
        ("Indian or Mediterranean restaurants", ["Indian", "Mediterranean"]),
        ("We want Italian, and nobody can drive", ["Italian"]),
        ("no shared rooms, Italian and Mexican food", ["Italian", "Mexican"]),
        ("mexican food", ["Mexican"]),
    ],
)
def test_cuisines(text, want):
    assert cuisines(Text(text)).value == want


def test_cuisines_not_read_from_other_words():
    assert cuisines(Text("three American friends from Indianapolis")).value is None
    w = cuisines(Text("we'd love some seafood"))
    assert w.value is None and "seafood" in w.notes[0]
    w = cuisines(Text("anything but no Mexican food"))
    assert w.value is None


@pytest.mark.parametrize(
    "text, rule",
    [
        # a negation before a word that forbids is an allowance (double negation)
        ("a flat that does not prohibit cats", "pets"), ("somewhere that won't ban a party", "parties"),
        ("a host who doesn't say no to guests", "visitors"), ("a house with no rule against parties", "parties"),
        ("the owner must not forbid smoking", "smoking"), ("no 'no pets' listings please", "pets"),
        ("don't book anything that won't allow our toddler", "children under 10"),
        ("a cabin that doesn't have a problem with small children", "children under 10"),
        # a single negation still rules the wish out
        ("a place that bans smoking is fine by me, no smoking for us", None), ("a smoke-free room", None),
        ("no pets, we're allergic", None),
    ],
)
def test_negation_scope_and_double_negation(text, rule):
    assert house_rules(Text(text)).value == rule


@pytest.mark.parametrize(
    "text, want",
    [
        ("flying is a must", "flight"), ("book us on planes please", "flight"), ("we want to fly", "flight"),
        ("getting there by plane", "flight"), ("flights only", "flight"),
        ("nonstop flights only", None), ("direct flights only please", None),  # a kind of flight: noted, not held
        ("I'd rather not get behind the wheel", "no self-driving"), ("we'd rather skip the driving", "no self-driving"),
        ("we don't want to fly", "no flight"),
    ],
)
def test_positive_transport_wishes_and_refusals(text, want):
    assert transportation(Text(text)).value == want


@pytest.mark.parametrize("text", ["one child of 11 years", "with my two kids, 12 and 15"])
def test_ages_in_other_words_settle_the_children_rule(text):
    assert house_rules(Text(text)).value is None

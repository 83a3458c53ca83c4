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


def test_not_shared_beside_a_positive_type():
    # a stated refusal is the wish (TravelPlanner's "neither shared ... and should be private rooms" is "not
    # shared room"), the narrower kind is to confirm; in a comparison the kind preferred is the wish
    w = room_type(Text("accommodations that are neither shared nor noisy, and should be private rooms"))
    assert w.value == "not shared room" and w.uncertain
    w = room_type(Text("a private room rather than a shared dorm"))
    assert w.value == "private room" and not w.uncertain
    # a shared room asked for and refused: which is it?
    w = room_type(Text("no shared rooms, but a hostel dorm is fine"))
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
    "text, mode",
    [
        ("We'd rather drive than fly", "flight"), ("we will drive rather than fly", "flight"),
        ("we prefer cars over planes", "flight"), ("I prefer to drive over flying", "flight"),
        ("I'd sooner take the bus than a plane", "flight"), ("we'd rather fly than drive", "driving"),
        ("we prefer flying to driving", "driving"), ("we'd rather take the train than the car", "driving"),
        ("we would like to go by train rather than by car", "driving"), ("driving instead of flying", "flight"),
    ],
)
def test_a_comparison_is_a_preference_to_confirm_not_a_refusal(text, mode):
    # "rather X than Y" prefers X; it does not say Y is out (GOLD.md: a preference is no refusal): asked
    w = transportation(Text(text))
    assert (w.value, w.uncertain) == (None, True) and mode in w.notes[0]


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
    w = cuisines(Text("anything goes but no Mexican food"))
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


# ---------------------------------------------------------------- classes of phrasing (round 2)
@pytest.mark.parametrize(
    "text",
    ["me and my wife and our 3 yr old", "2 of us + our 9 month old", "with our 18-month-old", "our 2-year-old",
     "their four-year-old granddaughter", "my 6yo and me", "my son who is 7", "our lad, who is 8",
     "a 5-year-old and a 2-year-old", "my nieces (8 and 11)", "the twins are four"],
)
def test_a_young_traveller_by_age_is_the_children_rule(text):
    w = house_rules(Text(text))
    assert w.value == "children under 10" and not w.uncertain


@pytest.mark.parametrize(
    "text",
    ["our 12-year-old", "family of 4 (kids 11 and 13)", "2 children (12 and 14 year)", "2 adults + 1 kid (hes 12)",
     "our three children, all teenagers", "3 of us (broke college kids lol)", "my teenage kids", "our grown kids",
     "we'll leave the kids (4 and 6) with my mother", "friends since we were kids", "no kids this time",
     "we're desperate to meet our new grandson", "our daughter just had her first baby"],
)
def test_no_young_traveller_no_children_rule(text):
    assert house_rules(Text(text)).value is None


@pytest.mark.parametrize(
    "text, rule",
    [
        ("our parrot comes too", "pets"), ("bringing the bunny", "pets"), ("plus our two hamsters", "pets"),
        ("my service dog", "pets"), ("a place where our friends can visit us", "visitors"),
        ("relatives will be coming and going", "visitors"), ("my cousin will stop by", "visitors"),
        ("family may drop in one evening", "visitors"), ("a whole house where we can throw a bit of a party", "parties"),
        ("we plan to have a little get-together party", "parties"),
    ],
)
def test_more_house_rule_phrasings(text, rule):
    assert house_rules(Text(text)).value == rule


@pytest.mark.parametrize(
    "text, room",
    [
        ("we want a whole apt", "entire room"), ("a whole cabin to ourselves", "entire room"),
        ("an entire cottage for just us", "entire room"), ("full house with kitchen", "entire room"),
        ("a flat entirely for us", "entire room"), ("an apartment for us alone", "entire room"),
        ("a complete apartment only for us", "entire room"), ("an own apartment", "entire room"),
        ("a house w no roommates", "entire room"), ("one big house for all of us", "entire room"),
        ("a condo just for the two of us", "entire room"), ("the whole villa", "entire room"),
        ("a privte room", "private room"), ("shraed rooms are fine", "shared room"),
        ("no shared stuff pls", "not shared room"), ("anything but a shared room", "not shared room"),
        ("anything but a shared dorm room", "not shared room"), ("we'd like our own place, not a share", "entire room"),
        ("a private room rather than a shared dorm", "private room"),
    ],
)
def test_more_room_phrasings(text, room):
    assert room_type(Text(text)).value == room


@pytest.mark.parametrize(
    "text",
    ["the shared kitchen is fine", "we'll share the driving", "we share a love of food"],
)
def test_sharing_something_else_is_no_room_type(text):
    assert room_type(Text(text)).value is None


@pytest.mark.parametrize(
    "text, want",
    [
        ("flight pls", "flight"), ("flights please", "flight"), ("wanna fly", "flight"), ("Plane only", "flight"),
        ("air travel both ways, please", "flight"), ("Fly, please.", "flight"), ("we'll go by air", "flight"),
        ("Flights only please, she will not drive", "flight"), ("we'll take flights only, no driving", "flight"),
        ("we will only fly", "flight"),
        ("we'll fly out of Los Angeles on March 12", None), ("I'm flying from Baltimore", None),
        ("we're flying into Denver", None),
    ],
)
def test_flight_wishes_and_route_statements(text, want):
    w = transportation(Text(text))
    assert w.value == want and not w.uncertain


def test_a_visitors_child_is_no_traveller():
    w = house_rules(Text("it must allow visitors, since they'll come round to us with the baby"))
    assert w.value == "visitors"
    assert house_rules(Text("my sister will stop by with her toddler")).value == "visitors"
    assert house_rules(Text("we'll come over with our toddler")).value == "children under 10"  # they travel


@pytest.mark.parametrize(
    "text, room, uncertain",
    [
        ("We want whole apartment, not share with others", "entire room", False),
        ("we don't want to share a room with anyone, ok? Private or whole place both fine", "not shared room", True),
        ("we don't want to share with anyone", "not shared room", False),
        ("the house must be ours alone", "entire room", False),
    ],
)
def test_a_refusal_after_the_kind_explains_it(text, room, uncertain):
    w = room_type(Text(text))
    assert (w.value, w.uncertain) == (room, uncertain)


@pytest.mark.parametrize(
    "text",
    ["we're allergic to cats", "my wife is allergic to dogs", "our dog is staying with my mom", "we'll leave the dog "
     "with a sitter", "no pets this time, the cat stays home", "we want to stop by the Art Institute",
     "we'd love to drop by a jazz club", "we'll pop in to a few museums"],
)
def test_no_rule_from_an_animal_or_a_visit_that_is_not_theirs(text):
    assert house_rules(Text(text)).value is None


@pytest.mark.parametrize("text", ["I get airsick", "my husband gets air sick so no planes"])
def test_airsick_is_no_flight(text):
    assert transportation(Text(text)).value == "no flight"


@pytest.mark.parametrize(
    "text",
    ["a walk around the French Quarter", "the Italian Market in Philly", "a museum of American history",
     "near the Mexican border", "the Native American heritage center", "a view of the Mediterranean Sea"],
)
def test_a_cuisine_word_in_a_name_is_no_cuisine(text):
    assert cuisines(Text(text)).value is None

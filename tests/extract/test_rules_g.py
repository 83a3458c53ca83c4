"""House rules, room types, transport and cuisines: the classes of round 6 (issue 13), named from the misses
on author G's requests. Each class is written out here in other words, orders, typos and registers before
the reader was changed for it; none is copied from the set."""

from __future__ import annotations

import pytest
from tripsmt.planner.extract.text import Text
from tripsmt.planner.extract.wishes import house_rules



def rules(text):
    v = house_rules(Text(text)).value
    return set(v if isinstance(v, list) else [v] if v else [])


# ---- an animal the table did not know (a breed, a pet word), or one someone "has" coming
@pytest.mark.parametrize("text", [
    "I'm bringing my husky", "our pug comes with us", "Mama's chihuahua comes with", "traveling w our dachshund",
    "my yorkie is coming along", "we're bringing the goldendoodle", "me, my wife + our shih tzu",
    "me, my wife and our pitbull", "bringing our kitty", "our mutt tags along", "my sister has a cat coming",
    "one of us has a dog with her", "bringing our pomeranian", "plus my labradoodle", "my doggie comes too",
])
def test_an_animal_of_any_name_that_travels_is_the_pets_rule(text):
    assert "pets" in rules(text)


@pytest.mark.parametrize("text", ["she just had a baby", "we watched a boxer match", "hot dogs and burgers"])
def test_no_animal_no_pets(text):
    assert "pets" not in rules(text)


# ---- pets said after the word not to come ("Pets we do not have")
@pytest.mark.parametrize("text", [
    "Pets we do not have.", "pets: none", "Pets - none.", "pets we don't have", "pets? no", "Pets: no.",
    "pets, we have none", "pets not coming", "Pets: n/a", "pets we dont have any", "pets — nope",
])
def test_pets_refused_after_the_word_is_no_rule(text):
    assert "pets" not in rules(text)


# ---- a child word followed by its age in years, without "old"
@pytest.mark.parametrize("text", [
    "me, my husband and our son, 5 years", "my wife and our daughter, 4 years", "our son 5 years and us",
    "me and my daughter, 3", "with my kid, 7", "our child 2 years", "my boy 8 and me", "our girl, 6 years",
    "my son: 4 years", "me, wife, daughter 5 yrs",
])
def test_a_child_with_an_age_in_years_is_the_children_rule(text):
    assert "children under 10" in rules(text)


@pytest.mark.parametrize("text", ["me and our son, 15 years", "my daughter, 12, and me"])
def test_a_child_aged_ten_or_more_is_no_children_rule(text):
    assert "children under 10" not in rules(text)


# ---- words for young children the table did not know
@pytest.mark.parametrize("text", [
    "my two young'uns (3 and 6) and my sister", "our grandbaby (she's 2)", "the youngins, 4 and 7",
    "our grandbabies (1 and 3)", "the littles (2 and 5) come too", "our two tots, ages 3 and 4",
    "my munchkins (5, 8)", "the rugrats, 6 and 8", "our wee ones (3 and 5)", "my kiddies aged 4 and 6",
    "bringing the grandbaby", "me and my grandbaby",
])
def test_other_words_for_young_children(text):
    assert "children under 10" in rules(text)


# ---- children the trip leaves behind or gets away from
@pytest.mark.parametrize("text", [
    "he's going alone (I'm staying home w the kids)", "hubby and I want to escape the kids for a few nights",
    "we need a break from the kids", "getting away from the kids for a bit", "I'll be home with the kids",
    "a few days away from the kids", "I stay home with our kids", "ditching the kids with grandma for a weekend",
    "escaping the kiddos lol", "a little break from our kids",
])
def test_children_the_trip_is_away_from_are_no_rule(text):
    w = house_rules(Text(text))
    assert w.value is None, w


# ---- a party in other words: an adverb before it, "make a party", "cool w a party"
@pytest.mark.parametrize("text", [
    "we need somewhere we can actually party", "a place we can really party", "we want make small party in apartment",
    "we will make a party", "making a little party on saturday", "a place that's cool w a party",
    "a host who's ok w/ a party", "somewhere fine w a party", "somewhere we could totally party",
    "a spot where we can finally party", "we wanna make party",
])
def test_parties_in_other_words(text):
    assert "parties" in rules(text)


@pytest.mark.parametrize("text", ["we can't actually party, it's a work trip", "make it to the party on time"])
def test_no_party_wish(text):
    assert "parties" not in rules(text)

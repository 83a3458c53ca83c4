"""House rules, room types, transport and cuisines: the classes of round 7 (issue 13), named from the misses
on author H's requests (e-mail, forms, airline codes). Each class is written out here in other words, orders,
typos and registers before the reader was changed for it; none is copied from the set."""

from __future__ import annotations

import pytest
from tripsmt.planner.extract.text import Text
from tripsmt.planner.extract.wishes import cuisines, house_rules, room_type, transportation


def rules(text):
    v = house_rules(Text(text)).value
    return set(v if isinstance(v, list) else [v] if v else [])


def sure_rules(text):
    """The house rules read with no question asked."""
    w = house_rules(Text(text))
    return set() if w.uncertain else set(w.value if isinstance(w.value, list) else [w.value] if w.value else [])


# ---- a kitty of money is no cat
@pytest.mark.parametrize("text", [
    "Our kitty for the trip is $3,600, i.e. $600 a head.", "the kitty is about 3k", "group kitty: $1800",
    "we each put $300 into the kitty", "the club kitty covers $2,400 total", "Kitty = 1500 USD",
    "the holiday kitty stands at 2000 dollars", "our shared kitty is 1,200 bucks", "budget (the kitty) is $900",
    "paying from the kitty, $1,000 all in", "the office kitty pays for it: 2500",
])
def test_a_kitty_of_money_is_no_pet(text):
    assert "pets" not in rules(text)


@pytest.mark.parametrize("text", [
    "bringing our kitty", "our kitty comes with us", "me and my kitty", "we travel with our kitty",
    "the kitty is coming along too",
])
def test_a_kitty_that_travels_is_still_the_pets_rule(text):
    assert "pets" in rules(text)


# ---- airline passenger codes: an infant (INF) is under 2; a child (CHD, 2-11) needs its age
@pytest.mark.parametrize("text", [
    "Pax: 2 ADT + 1 INF", "2ADT/1INF", "ADT 2, INF 1", "PAX 2ADT 1CHD(8) 1INF", "1 CHD (age 6), 2 ADT",
    "2 adt 1 chd(5)", "pax 3: 2ADT+1INF", "INF x1, ADT x2", "2 x ADT, 1 x INF", "ADT2 INF1", "1INF (9 months)",
])
def test_an_infant_or_a_young_child_by_airline_code_is_the_children_rule(text):
    assert "children under 10" in sure_rules(text)


@pytest.mark.parametrize("text", ["2 ADT 1 CHD(12)", "PAX 2ADT 1CHD(11)"])
def test_an_older_child_by_airline_code_is_no_children_rule(text):
    assert "children under 10" not in rules(text)


def test_a_child_by_airline_code_with_no_age_is_asked():
    w = house_rules(Text("PAX 2ADT 1CHD"))
    assert w.value == "children under 10" and w.uncertain


# ---- an age tag after a traveller's name ("Mia Reyes (age 3)")
@pytest.mark.parametrize("text", [
    "Travellers: John Reyes (adult), Ana Reyes (adult), Mia Reyes (age 3)", "3. Tom Lee (aged 6)", "Sam (age: 4)",
    "Guest 3: Leo, age 5", "Ella (3 yrs)", "Noah (4y)", "Ava - age 2", "passenger 4: Lily Chen, aged 8",
    "Max (6 y/o)", "Zoe (age 9)", "Travellers: me, my wife, Ben (age 1)",
])
def test_a_traveller_tagged_with_an_age_under_ten_is_the_children_rule(text):
    assert "children under 10" in sure_rules(text)


@pytest.mark.parametrize("text", ["Mark (age 44)", "our dog Rex (age 3)", "Ben (age 12)", "Ann, aged 70",
                                  "our dog, aged 3, comes with us", "Rex (dog, age 3)", "INF 0, ADT 2",
                                  "Pets: Rex (age 3)", "our pet Milo (age 2)"])
def test_an_age_tag_of_ten_or_more_or_a_pets_is_no_children_rule(text):
    assert "children under 10" not in rules(text)


# ---- a form label's count of children is no age ("Children: 2 (ages 11 and 13)")
@pytest.mark.parametrize("text", [
    "Adults: 2\nChildren: 2 (ages 11 and 13)\nFrom: Houston", "Kids: 2 (12, 14)", "Children: 1 (age 12)",
    "Child: 1, age 12", "No. of children: 2 (aged 10 and 12)", "children - 2 (ages 13 & 15)",
    "Kids: 2 (11 and 14 yrs)", "Child: 1 (14 y/o)", "children: 3 (ages 10, 12 and 15)", "Kids: 2 (teenagers)",
    "Adults: 2\nChildren: 2\nFrom: Houston",
])
def test_a_count_of_children_on_a_form_is_no_age_under_ten(text):
    assert "children under 10" not in sure_rules(text)


@pytest.mark.parametrize("text", ["Kids: 2 (ages 4 and 7)", "Children: 1 (age 5)", "Children: 2 (3 and 12)"])
def test_a_count_of_children_with_a_young_age_is_the_children_rule(text):
    assert "children under 10" in sure_rules(text)


# ---- "we are 2 Dutch girls": a count of the travellers, no age
@pytest.mark.parametrize("text", [
    "We are 2 Dutch girls and we study in Madison.", "we are 3 girls from Tampa", "we're 2 german students",
    "We are 4 friends", "we are 2 sisters and a friend", "We are 3 young women", "they are 2 boys from Utrecht",
    "we are 5 lads on a stag do", "We are 2 couples", "we are 6 girls from uni", "We are 2 Irish lads",
])
def test_a_count_after_we_are_is_no_childs_age(text):
    assert "children under 10" not in sure_rules(text)


# ---- children who come to see the travellers are visitors, not travellers
@pytest.mark.parametrize("text", [
    "My wife and I are going. Our children will call on us, so the lodging must permit visitors.",
    "Just the two of us; our grandchildren will call round to see us.", "The two of us travel, our son and his kids will drop by.",
    "we two go, and the grandkids will visit us there", "Me and my husband; our daughter and her children will pop in.",
    "my wife and I; our children will call in on us one evening", "the two of us, and our kids will come over for dinner",
    "Two adults. Our grandchildren will call on us at the flat.", "My husband and me - our children will stop by",
    "us two; the grandchildren might call round", "me and my wife, our children will visit us",
])
def test_children_who_call_on_the_travellers_are_visitors(text):
    got = rules(text)
    assert "children under 10" not in got and "visitors" in got


# ---- a party at the place, planned or of any kind ("a hen party at the house")
@pytest.mark.parametrize("text", [
    "We plan a little party at the Airbnb", "we'd love to have a hen party at the house", "we're planning a party there",
    "having a stag party at the flat", "we want to throw a bachelorette party at the rental",
    "hosting a graduation party at the place", "we'll have a retirement party at the cottage",
    "planning a small birthday party in the apartment", "we're organising a little party at the villa",
    "we want to hold an engagement party at the house", "we'd like to organize a pool party",
    "having a farewell party at the airbnb", "throwing a going-away party at the condo",
])
def test_a_party_at_the_place_is_the_parties_rule(text):
    assert "parties" in rules(text)


@pytest.mark.parametrize("text", ["we're a party of 4", "we plan a party of six", "no parties planned",
                                  "we are not planning any party"])
def test_no_party_at_the_place(text):
    assert "parties" not in rules(text)


# ---- a place wholly theirs ("an apartment, wholly to ourselves")
@pytest.mark.parametrize("text", [
    "We require a non-smoking, ground-floor apartment, wholly to ourselves.", "a flat completely to ourselves",
    "a cottage exclusively for us", "an apartment, entirely to ourselves", "a cabin, fully to ourselves",
    "a villa wholly for us", "an apartment wholly to ourselves please", "a condo, completely to themselves",
    "a place exclusively to ourselves", "a home solely for us", "a house that is wholly ours",
])
def test_a_place_wholly_theirs_is_an_entire_room(text):
    assert room_type(Text(text)).value == "entire room"


# ---- a refusal ends at a dash: "No shared stuff — a whole place" (never a silent "not shared room")
@pytest.mark.parametrize("text", [
    "No shared stuff — a whole place.", "no sharing - a whole apartment", "No shared rooms – an entire house please",
    "not a hostel - our own cabin", "no dorms — a whole flat", "No shared bathrooms - an entire condo",
    "nothing shared — whole place", "no roommates - an entire home", "no shared spaces — a whole cottage",
    "no hostels - a whole villa",
])
def test_a_whole_place_after_a_dash_is_not_refused(text):
    w = room_type(Text(text))
    assert w.value == "entire room" or w.uncertain


@pytest.mark.parametrize("text", ["no pets - a whole place", "no smoking — we bring our dog"])
def test_a_negation_before_a_dash_stays_there(text):
    t = Text(text)
    assert room_type(t).value in ("entire room", None)
    if "dog" in text:
        assert "pets" in rules(text)


# ---- a wish to fly said as the route ("I'd like to fly out of Denver"): flight, asked
@pytest.mark.parametrize("text", [
    "Hi, I'd like to fly out of Denver to visit my sister", "we want to fly from Boston to Miami",
    "I'd like to fly into Chicago on the 5th", "we would like to fly to Orlando", "we plan to fly out of Dallas",
    "I need to fly from Reno to Austin", "we'd love to fly down to Key West", "I want to fly up to Seattle",
    "we're going to fly over to Denver", "I'd like to fly back to Boston on the 12th",
])
def test_a_wish_to_fly_said_as_the_route_is_asked(text):
    w = transportation(Text(text))
    assert w.value in (None, "flight") and (w.value is None or w.uncertain)


@pytest.mark.parametrize("text", ["we want to fly", "flights only please", "we'd like to fly, no driving",
                                  "by plane, from Denver to Austin"])
def test_a_wish_to_fly_is_still_sure(text):
    w = transportation(Text(text))
    assert w.value == "flight" and not w.uncertain


# ---- a slip in a cuisine's name before a dish ("amercian bbq")
@pytest.mark.parametrize("text,name", [
    ("we want amercian bbq lol", "American"), ("itallian pasta every night", "Italian"), ("mexcian tacos", "Mexican"),
    ("chinesse noodles", "Chinese"), ("some indain curry", "Indian"), ("frnech pastries", "French"),
    ("amercan burgers", "American"), ("mediteranean mezze", "Mediterranean"), ("itailan pizza", "Italian"),
    ("chineese dumplings", "Chinese"), ("mexicn burritos", "Mexican"), ("americn barbecue", "American"),
])
def test_a_slip_in_a_cuisine_before_a_dish_is_read_and_asked(text, name):
    w = cuisines(Text(text))
    assert w.value == [name] and w.uncertain


def asked(text):
    return house_rules(Text(text)).uncertain


# ---- a relative with an adult age in brackets or after a comma is grown: no question about children
@pytest.mark.parametrize("text", [
    "I'm booking for my nephew (19) and his girlfriend", "my son (22) and me", "me and my daughter (25)",
    "our niece (18) comes with us", "my grandson, 20, and I", "my boy (31) and his wife",
    "I travel with my daughter, aged 19", "me + my son (18 yrs)", "my two nephews (19 and 21)", "our girls (20, 23)",
    "my granddaughter (24 y/o) and me",
])
def test_a_relative_with_an_adult_age_is_no_child(text):
    assert "children under 10" not in rules(text) and not asked(text)


# ---- "we are 3 girls": the writer's own group, no children
@pytest.mark.parametrize("text", [
    "We are 2 Dutch girls and we study in Madison.", "we are 3 girls from Tampa", "we're four lads from Cork",
    "We're 2 boys from Utrecht", "we are a group of 5 girls", "we're two girls on a budget", "We are 6 girls on a hen do",
    "we r 3 girls", "We are four girls", "we're 3 irish boys", "we are two girls from Leeds",
])
def test_we_are_n_girls_is_the_writers_group(text):
    assert "children under 10" not in rules(text) and not asked(text)


@pytest.mark.parametrize("text", ["we are two moms and three girls", "we are 2 parents and our girls",
                                  "we are a mom and 2 little girls"])
def test_girls_beside_parents_stay_asked_or_read(text):
    w = house_rules(Text(text))
    assert w.uncertain or w.value


# ---- the kind said right after a refusal, set off by a dash or a colon, is the wish ("No shared stuff — a whole place")
@pytest.mark.parametrize("text,kind", [
    ("No shared stuff — a whole place.", "entire room"), ("no sharing - a whole apartment", "entire room"),
    ("No shared rooms – an entire house please", "entire room"), ("no dorms — a whole flat", "entire room"),
    ("nothing shared — whole place", "entire room"), ("no roommates - an entire home", "entire room"),
    ("no shared spaces — a whole cottage", "entire room"), ("No shared bathrooms - an entire condo", "entire room"),
    ("no sharing: our own apartment", "entire room"), ("no shared rooms - private room please", "private room"),
    ("nothing shared: a private room", "private room"),
])
def test_the_kind_set_off_after_a_refusal_is_the_wish(text, kind):
    w = room_type(Text(text))
    assert w.value == kind and not w.uncertain


def test_a_refusal_then_a_kind_in_another_clause_stays_asked():
    w = room_type(Text("No shared rooms. Maybe a whole apartment if there is one."))
    assert w.uncertain


# ---- "shan't", "shall not": a refusal in British English
@pytest.mark.parametrize("text,mode", [
    ("We shan't be driving.", "no self-driving"), ("we shall not fly", "no flight"), ("I shan't drive", "no self-driving"),
    ("we shant be flying", "no flight"), ("My wife and I shall not be taking any flights.", "no flight"),
    ("we shall not need a car, we don't drive", "no self-driving"), ("I shan't get on a plane", "no flight"),
    ("we shall not be hiring a car", "no self-driving"), ("We shan't fly this time.", "no flight"),
    ("we shan't be doing any driving", "no self-driving"),
])
def test_shall_not_refuses(text, mode):
    assert transportation(Text(text)).value == mode


# ---- words for young children in other Englishes ("our two bairns (4 and 6)")
@pytest.mark.parametrize("text", [
    "travelling with our two bairns (4 and 6)", "me, the wife and the bairn (2)", "our wee bairn is 3",
    "with our two nippers, 5 and 7", "the nipper is 4", "my husband, me and our sprog (3)", "our two sprogs, 6 and 8",
    "plus the bairns, aged 5 and 9", "me and my bairn, 6", "two adults and a nipper of 4 years",
])
def test_a_young_child_in_other_words_is_the_children_rule(text):
    assert "children under 10" in rules(text)

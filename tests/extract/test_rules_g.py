"""House rules, room types, transport and cuisines: the classes of round 6 (issue 13), named from the misses
on author G's requests. Each class is written out here in other words, orders, typos and registers before
the reader was changed for it; none is copied from the set."""

from __future__ import annotations

import pytest
from tripsmt.planner.extract import parse_request
from tripsmt.planner.extract.text import Text
from tripsmt.planner.extract.wishes import cuisines, house_rules, room_type, transportation

from .conftest import TODAY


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


def room(text):
    return room_type(Text(text)).value


# ---- "the room must be private": the kind said after the room
@pytest.mark.parametrize("text", [
    "Please room must be private.", "the room has to be private", "rooms should be private", "room private please",
    "we need the room to be private", "the room needs to be private", "a room that is private",
    "rooms: private", "room type: private", "room - private", "the rooms must be private, thanks",
])
def test_a_room_said_to_be_private(text):
    assert room(text) == "private room"


def test_a_room_said_not_to_be_private_is_no_private_room():
    assert room("the room need not be private") != "private room"


# ---- sharing refused with no room word ("nothing shared", "don't want to share anything")
@pytest.mark.parametrize("text", [
    "4 ppl, 1.2k, nothing shared", "Don't want to share anything", "no sharing", "we won't share.",
    "no shared anything pls", "no sharing pls", "nothing shared pls", "we'd rather not share",
    "we don't share", "we do not want to share anything, thanks", "not sharing!",
])
def test_sharing_refused_with_no_room_word(text):
    assert room(text) == "not shared room"


@pytest.mark.parametrize("text", ["costs shared", "we'll share the driving", "we don't share the driving"])
def test_sharing_something_else_is_no_room(text):
    assert room(text) is None


# ---- a private room as the least they accept: anything but shared
@pytest.mark.parametrize("text", [
    "a private room at least", "at least a private room", "private room or better", "private room minimum",
    "minimum a private room", "at minimum a private room", "a private room at the very least",
    "a private room, at least.", "at least private rooms please", "private room or above",
])
def test_a_private_room_at_least_is_not_shared(text):
    assert room(text) == "not shared room"


# ---- a place to themselves (the writer books for others)
@pytest.mark.parametrize("text", [
    "They want a place all to themselves", "a house to themselves", "an apartment just for them",
    "a cabin to himself", "a flat to herself", "a home for them only", "a condo all to themselves",
    "the whole place for them alone", "a house entirely for them", "a cottage just to themselves",
])
def test_a_place_to_themselves_is_entire(text):
    assert room(text) == "entire room"


# ---- a room (not a place) for them alone: anything but shared, not a whole place
@pytest.mark.parametrize("text", [
    "We want a room only for us, not shared.", "a room just for us", "a room to ourselves", "rooms to ourselves please",
    "a room all to ourselves", "a room for us alone", "a room for me only", "a room entirely to myself",
    "we want a room only for us", "a room just for the two of us",
])
def test_a_room_for_us_alone_is_not_shared(text):
    assert room(text) == "not shared room"


@pytest.mark.parametrize("text", ["a room for the two of us", "one room for all of us"])
def test_a_room_for_the_group_says_no_room_type(text):
    assert room(text) is None


# ---- more places rented whole
@pytest.mark.parametrize("text", [
    "we need a whole suite to party in lol", "an entire suite for us", "the whole penthouse", "a whole farmhouse",
    "an entire mansion lol", "a whole treehouse", "the entire yurt", "a whole houseboat", "a full suite",
    "our own suite",
])
def test_more_places_rented_whole(text):
    assert room(text) == "entire room"


def test_an_en_suite_is_no_place():
    assert room("a room with its own en-suite") != "entire room"


# ---- the travellers share a room among themselves: with strangers, or not? (contrary evidence)
@pytest.mark.parametrize("text", [
    "They'll share one room, cheapest option", "the kids will share a room", "we can all share one room",
    "the 3 of us will share a room", "we'll share a room to save money", "my sons can share a room",
    "the girls will share one room", "we'd share a room, cheapest is fine", "they can share a room",
    "us two will share a room",
])
def test_the_travellers_sharing_one_room_is_asked(tp, text):
    q = f"Boston to Washington, March 11-13, 3 people, $1500. {text}"
    f = parse_request(q, tp, today=TODAY).fields["room_type"]
    assert f.value is None or f.uncertain, f


def test_sharing_with_others_stays_confident(tp):
    f = parse_request("Boston to Washington, March 11-13, 3 people, $1500. we're ok to share a room with strangers",
                      tp, today=TODAY).fields["room_type"]
    assert f.value == "shared room"


def mode(text):
    return transportation(Text(text)).value


# ---- refusals in dialect and negative concord
@pytest.mark.parametrize("text, want", [
    ("we ain't flying", "no flight"), ("i aint driving", "no self-driving"), ("we ain't gonna fly", "no flight"),
    ("ain't no way we're flying", "no flight"), ("I ain't getting on a plane", "no flight"),
    ("we ain't driving, too far", "no self-driving"), ("me and him ain't flyin", "no flight"),
    ("we ain't doing no driving", "no self-driving"), ("we don't want no flights", "no flight"),
    ("I ain't drivin", "no self-driving"),
])
def test_refusals_in_dialect(text, want):
    assert mode(text) == want


# ---- flying only, said with "airplane"
@pytest.mark.parametrize("text", [
    "We want only airplane.", "only airplane please", "airplane only", "only by airplane", "we travel only with airplane",
    "we take airplane", "aeroplane only", "only aeroplane", "airplanes only", "only airplanes",
])
def test_only_by_airplane_is_a_flight(text):
    assert mode(text) == "flight"


# ---- "rather not fly, but will if …": a preference, no refusal
@pytest.mark.parametrize("text", [
    "We'd rather not fly but will if it's way cheaper", "I'd rather not drive but I will if I have to",
    "prefer not to fly, but we will if needed", "we'd rather not fly, but we'll do it if it's cheaper",
    "rather not drive but will if we must", "I'd prefer not to fly but would if the price is right",
    "would rather not fly but I'll fly if it saves money", "rather not drive, though I will if there's no other way",
    "we'd rather not fly but can if necessary", "I'd rather not fly but will when it's much faster",
])
def test_rather_not_but_will_is_no_rule(text):
    w = transportation(Text(text))
    assert w.value is None, w


@pytest.mark.parametrize("text", ["I'd rather not fly but I will drive", "no flying if possible"])
def test_a_refusal_with_another_plan_stays(text):
    assert mode(text) == "no flight"


# ---- a nationality is no cuisine
@pytest.mark.parametrize("text", [
    "I am Italian, I travel with my boyfriend", "I'm Mexican and my wife is Chinese", "we are French",
    "we're Indian, from Houston", "my husband is Italian", "as an Italian I know food", "being Chinese, we",
    "my mom is French", "she's Mexican", "they are Indian",
])
def test_a_nationality_is_no_cuisine(text):
    assert cuisines(Text(text)).value is None


@pytest.mark.parametrize("text, want", [
    ("I'm craving Italian", ["Italian"]), ("we are Italian food lovers", ["Italian"]),
    ("I'm into Mexican food", ["Mexican"]), ("my wife is Chinese and wants Chinese food", ["Chinese"]),
])
def test_a_cuisine_beside_a_nationality_is_kept(text, want):
    assert cuisines(Text(text)).value == want


# ---- questions on right fields that a class makes safe to trust
def fields(tp, text):
    return parse_request(text, tp, today=TODAY).fields


@pytest.mark.parametrize("text", [
    "they want a whole place not just a room", "whole place pls not a room", "we want the whole place not a room",
    "an entire apartment, not a hotel room", "a whole house not just a room", "our own place not a hotel",
    "a whole cabin, not a dorm", "entire home, not just a room", "the whole flat not a room please",
    "a whole place, not a motel",
])
def test_a_whole_place_beside_the_kind_it_is_not_is_trusted(tp, text):
    f = fields(tp, f"Tampa to Savannah, March 15-18, 2 people, $2500, {text}")["room_type"]
    assert f.value == "entire room" and not f.uncertain, f


@pytest.mark.parametrize("text, want", [
    ("we dont need a whole place just private rooms", "private room"),
    ("we don't need an entire house, just a private room", "private room"),
    ("no need for a whole apartment, a private room is enough", "private room"),
    ("we don't need the whole house just a private room", "private room"),
    ("don't need a whole place, private rooms are fine", "private room"),
    ("we dont want a whole house just a private room", "private room"),
    ("not looking for a whole place, just private rooms", "private room"),
    ("we don't need a full apartment, only a private room", "private room"),
    ("we won't need a whole condo, just private rooms", "private room"),
    ("no whole house needed, just a private room", "private room"),
])
def test_a_negation_of_another_kind_is_not_the_kinds_read(tp, text, want):
    f = fields(tp, f"LA to San Francisco, March 18-21, 3 people, $2400, {text}")["room_type"]
    assert f.value == want and not f.uncertain, f


@pytest.mark.parametrize("text", [
    "me, my wife and our dog, leaving March 25", "me and hubby and our 2 dogs, leaving March 19",
    "my mother in law has a service dog, we're leaving March 11", "we take the dog, leaving from Denver",
    "we can't leave the cat, so she comes", "we won't fly with the cat", "our dog comes, we're leaving early",
    "we're taking the dog", "we cannot leave our dog behind", "me and the pup, leaving on the 25th",
])
def test_an_animal_that_travels_is_trusted(tp, text):
    f = fields(tp, f"Spokane to Portland, March 25-27, 2 people, $900. {text}")["house_rule"]
    assert f.value == "pets" and not f.uncertain, f


@pytest.mark.parametrize("text", ["we're leaving the dog at home", "the dog stays home with a sitter",
                                  "leaving the dogs with my mom"])
def test_an_animal_left_at_home_is_no_rule(tp, text):
    f = fields(tp, f"Spokane to Portland, March 25-27, 2 people, $900. {text}")["house_rule"]
    assert f.value is None or f.uncertain, f


@pytest.mark.parametrize("text", [
    "me, my brother, and his kids (he's got 3, all under 8)", "my sister's kids (she's not coming) — 6 and 9 — and us",
    "me and the kids — three of them, 5, 7, 10 — and their dad", "fam of 5, kids r 2, 5, 13",
    "me my wife and our two kids who are three and seven", "our twins (they're six) and my mother-in-law",
    "the kids, both under 6", "our girls (they're four and eight)", "kids r 3 and 7", "my kids who are five and nine",
])
def test_children_with_ages_said_in_other_ways(text):
    assert "children under 10" in rules(text)
    assert not house_rules(Text(text)).uncertain


@pytest.mark.parametrize("text", [
    "no flights we're driving the truck", "no flights we're driving down", "no flying we'll drive",
    "no planes we're driving", "no flights i'm driving", "not flying we're driving", "no flights we will drive",
    "no airplanes we're gonna drive", "no flights, we're driving", "no flights - we'll drive",
])
def test_a_refusal_then_a_statement_of_the_other_mode(text):
    w = transportation(Text(text))
    assert w.value == "no flight" and not w.uncertain, w


# ---- the same words in other roles: no new reading where the class does not hold
@pytest.mark.parametrize("text, want", [
    ("we need at least two private rooms", "private room"), ("a private room for at least 3 nights", "private room"),
    ("at least 2 private rooms please", "private room"), ("private rooms, minimum 2", "private room"),
])
def test_at_least_a_number_is_no_floor(text, want):
    assert room(text) == want


@pytest.mark.parametrize("text", ["we have to make the birthday party on saturday", "we'll make the party in time",
                                  "can't make the party"])
def test_making_it_to_a_party_is_no_parties_rule(text):
    assert "parties" not in rules(text)


def test_a_place_with_no_pets_not_wanted_is_no_refusal_of_pets():
    # a double negation in a house rule still cancels ("we don't want a place with no pets")
    assert "pets" in rules("we don't want a place with no pets")


@pytest.mark.parametrize("text", ["we don't want no shared rooms", "we ain't doing no shared room", "don't want no dorms"])
def test_negative_concord_in_rooms(text):
    assert room(text) == "not shared room"


@pytest.mark.parametrize("text", ["me and my husband and our daughter shes six", "our son hes four", "our boy, he's seven",
                                  "my daughter she's five"])
def test_an_age_in_words_after_he_or_she(text):
    assert "children under 10" in rules(text)


@pytest.mark.parametrize("text", ["my daughter, she's one of the bridesmaids", "our son hes one of the players"])
def test_one_of_is_no_age(text):
    assert "children under 10" not in rules(text)


@pytest.mark.parametrize("text", ["me and my son 2 weeks in march", "my daughter 1 night only", "our kids 2 rooms please",
                                  "me and my son, 3 tickets", "my boys 2 of them are 14 and 16"])
def test_a_number_after_a_child_that_counts_something_else_is_no_age(text):
    assert house_rules(Text(text)).value != "children under 10" or house_rules(Text(text)).uncertain


@pytest.mark.parametrize("text", ["room: private bathroom please", "the room must be private bath", "room - private entrance"])
def test_a_private_part_of_the_room_is_no_room_type(text):
    assert room(text) != "private room"


@pytest.mark.parametrize("text", ["our dog, no bigger than a cat, comes", "pets no problem"])
def test_no_after_pets_that_refuses_nothing(text):
    assert "pets" in rules(text)


# ---- no roommates, no strangers, no bunks: a room no one else shares
@pytest.mark.parametrize("text", [
    "no roommates please", "we don't want roommates", "no strangers in the room pls", "without roommates",
    "no bunk beds", "we won't room with strangers", "no randoms in our room", "not with strangers",
    "no room-mates", "we don't do bunks",
])
def test_no_roommates_is_not_shared(text):
    assert room(text) == "not shared room"


@pytest.mark.parametrize("text", ["we're roommates from college", "my roommate and I", "strangers things fans lol"])
def test_roommates_named_are_no_room_type(text):
    assert room(text) is None


# ---- flying wished in other words
@pytest.mark.parametrize("text", [
    "we gotta fly, no time to drive", "fly only", "plane tickets only", "we got to fly", "i hafta fly",
    "flights please, no time to drive", "fly only pls", "air tickets only", "flight tickets only", "we gotta fly there",
])
def test_flying_wished_in_other_words(text):
    assert mode(text) == "flight"


# ---- a cuisine's name in a dish or a thing that is no cuisine
@pytest.mark.parametrize("text", [
    "french fries and burgers", "french toast for breakfast", "chinese new year", "an indian reservation tour",
    "my french bulldog", "a french press in the room", "french doors and a balcony", "chinese lanterns",
    "french kiss lol", "italian leather shoes",
])
def test_a_cuisine_name_in_another_thing_is_no_cuisine(text):
    assert cuisines(Text(text)).value is None


# ---- a pet called a child of fur
@pytest.mark.parametrize("text", ["our fur kid comes too", "bringing the furkids", "me and my fur child",
                                  "our two fur kids", "fur-kid in tow"])
def test_a_fur_kid_is_a_pet_not_a_child(text):
    r = rules(text)
    assert "pets" in r and "children under 10" not in r


# ---- a child not yet born is no traveller
@pytest.mark.parametrize("text", [
    "baby on the way, not born yet", "our baby is due in june", "I'm pregnant with our first baby",
    "we're expecting a baby in may", "the baby isn't born yet", "babymoon! baby due in july",
    "pregnant with twins", "baby on the way lol", "our first child is due in august", "pregnant w our second baby",
])
def test_a_child_not_yet_born_is_no_rule(text):
    assert "children under 10" not in rules(text)


# ---- a slip in the word for the mode refused: read, and asked
@pytest.mark.parametrize("text, want", [
    ("no fyling pls", "no flight"), ("we don't want flihgts", "no flight"), ("no flighs", "no flight"),
    ("no drivng for us", "no self-driving"), ("we can't dirving", "no self-driving"), ("never flyng again", "no flight"),
    ("no filghts", "no flight"), ("we won't drvie", "no self-driving"), ("no flyin", "no flight"), ("we will not fliying", "no flight"),
])
def test_a_slip_in_a_refused_mode_is_read_and_asked(text, want):
    w = transportation(Text(text))
    assert w.value == want and (w.uncertain or text == "no flyin"), w


# ---- the room's words further from "for us alone"; a little party
@pytest.mark.parametrize("text", ["The room must be only for us.", "the room has to be just for us",
                                  "room should be for us alone"])
def test_a_room_said_to_be_for_us_alone(text):
    assert room(text) == "not shared room"


def test_a_lil_party():
    assert "parties" in rules("wanna have a lil party")


def test_a_slip_beside_the_same_refusal_in_full_is_trusted():
    w = transportation(Text("NO FLIGHTS i hate flyng"))
    assert w.value == "no flight" and not w.uncertain


# ---- flying wished beside driving said for a leg: flights only, or both?
@pytest.mark.parametrize("text", [
    "fly there drive back", "we'll fly there and drive back", "flights there, we drive home",
    "fly down, then drive back up", "we fly in and rent a car to drive back", "fly one way, drive the other",
    "i want to fly there but we'll drive home", "by plane there, by car back", "fly out, road trip back",
    "flight there, driving home",
])
def test_flying_beside_driving_a_leg_is_asked(tp, text):
    f = fields(tp, f"Chicago to Denver, March 10-12, 2 people, $1500. {text}")["transportation"]
    assert f.value != "flight" or f.uncertain, f


def test_a_reason_against_driving_beside_flights_only_is_trusted(tp):
    f = fields(tp, "Tampa to Los Angeles, March 9-13, 2 people, $4000. We will only fly, please, as we are far too old "
                   "for a long drive.")["transportation"]
    assert f.value == "flight" and not f.uncertain, f


@pytest.mark.parametrize("text, want", [
    ("an entire 2br apartment", "entire room"), ("whole 3 bedroom house", "entire room"),
    ("the whole 2-bedroom condo", "entire room"), ("our own 1 br flat", "entire room"),
])
def test_a_place_rented_whole_with_its_size_between(text, want):
    assert room(text) == want


@pytest.mark.parametrize("text, want", [
    ("driving's off the table", "no self-driving"), ("flying's out", "no flight"), ("driving's not an option", "no self-driving"),
    ("we're driving out to the lake", None),
])
def test_a_mode_refused_after_its_word_with_s(text, want):
    assert mode(text) == want


@pytest.mark.parametrize("text", ["we will drive the whole way home", "the whole trip home", "our own rental car",
                                  "whole week at home", "the entire drive home", "the whole flight home",
                                  "the whole day at the house", "our own car rental", "the whole weekend at home",
                                  "the entire ride home"])
def test_a_journey_or_time_before_a_place_word_is_no_room_type(text):
    assert room(text) is None


@pytest.mark.parametrize("text", ["I hate long drives but whatever", "no flying ideally but it's fine",
                                  "hate flying but whatever works", "i don't love driving, though it's ok"])
def test_a_refusal_waved_off_is_asked(text):
    w = transportation(Text(text))
    assert w.value is None or w.uncertain, w


def test_indian_summer_is_no_cuisine():
    assert cuisines(Text("we like Indian summer weather")).value is None


# ---- a hostel or dorm named with no word that they want one: asked
@pytest.mark.parametrize("text", ["a hostel is too loud for us", "we met in a hostel years ago",
                                  "hostels are gross", "my son lives in a dorm", "last time the hostel was awful"])
def test_a_hostel_named_with_no_wish_is_asked(text):
    w = room_type(Text(text))
    assert w.value != "shared room" or w.uncertain, w


@pytest.mark.parametrize("text", ["a hostel is fine", "book us a hostel", "we want a dorm", "cheap hostel pls",
                                  "we'd stay in a hostel", "looking for a hostel"])
def test_a_hostel_wished_is_a_shared_room(text):
    w = room_type(Text(text))
    assert w.value == "shared room", w


# ---- "no need to fly": no requirement, no refusal
@pytest.mark.parametrize("text", ["no need to fly", "no need for a car", "we don't need to drive", "don't have to fly"])
def test_no_need_is_no_refusal(text):
    w = transportation(Text(text))
    assert w.value is None, w


def test_a_hostel_beside_a_shared_room_said_is_trusted():
    w = room_type(Text("book me a bed in a shared room (hostel style)"))
    assert w.value == "shared room" and not w.uncertain


@pytest.mark.parametrize("text", ["We're bringing our 2 dogs and our 4 year old.", "the cat and our 3 year old come",
                                  "dog + our 6 year old"])
def test_a_child_by_age_after_an_animal_is_still_a_child(text):
    assert rules(text) == {"pets", "children under 10"}


@pytest.mark.parametrize("text", ["our dog is 3 years old", "my dog (5 years old) comes", "our cat, 2 years old, comes"])
def test_an_animals_age_is_no_child(text):
    assert "children under 10" not in rules(text)


def test_a_private_bedroom_and_no_road_trips():
    assert room("a private bedroom") == "private room"
    assert mode("no road trips") == "no self-driving"

"""Contrary evidence makes a reading a question (planner/extract/audit.py, "contrary evidence"): a
reader is confident only when nothing else in the request speaks against what it read. Each class
below was a silent error on an author the readers had not seen (F): one cue trusted alone, while a
second cue in the same request said otherwise. The variants are written for the class, not copied
from the set."""

from __future__ import annotations

import pytest
from tripsmt.planner.extract import parse_request

from .conftest import TODAY


def read(db, text):
    return parse_request(text, db, today=TODAY).fields


# ---- transport: one mode wished, another mode wished too, or the wish only asked as a question
BOTH_MODES = [
    "Husband wants to drive to Miami, I want to fly. From Jacksonville, March 20-23, the two of us.",
    "I want to fly but my wife would love a road trip. Chicago to Denver, March 3-5, 2 people, $1500.",
    "Do I want to fly? No. Do I want to drive? Yes. El Paso to Albuquerque, March 9 to 11, me and my wife, $900.",
    "we could fly or we could drive, you pick. atlanta to nashville march 4-6, 2 of us, $700",
    "Want to fly? Maybe. Dallas to Houston, March 10-12, solo, $600.",
    "My son wants to fly, my daughter wants to drive. Boston to New York, March 8-10, 4 of us, $2,000.",
    "I want to fly down, my brother prefers his car. Seattle to Portland, March 5-7, 2 people, $900.",
    "Flights only? Not sure, we might take the car. Phoenix to Tucson, March 1-3, 3 of us, $800.",
    "Half of us want to drive, the other half want to fly. Miami to Orlando, March 12-14, 6 people, $3000.",
    "Should we fly? Chicago to Detroit, March 15-17, me and my friend, $700.",
    "i wanna fly, hubby wants to drive lol. tampa to atlanta march 20-22, 2 of us, $1200",
]


@pytest.mark.parametrize("text", BOTH_MODES)
def test_a_transport_wish_spoken_against_is_asked(tp, text):
    f = read(tp, text)["transportation"]
    assert f.uncertain, f
    assert f.note


AGREEING_MODES = [
    "We want to fly, no driving please. Chicago to Denver, March 3-5, 2 people, $1500.",
    "We'd rather not fly; we'll drive. El Paso to Albuquerque, March 9-11, 2 people, $900.",
]


@pytest.mark.parametrize("text", AGREEING_MODES)
def test_two_transport_words_that_agree_are_no_question(tp, text):
    assert not read(tp, text)["transportation"].uncertain


# ---- people: the writer says they do not travel, or travels alone while a count says otherwise
WRITER_OUT = [  # (request, the travellers without the writer)
    ("I'm booking this for my parents, I won't be going. Sarasota to Gainesville, March 10-13, $1,200.", 2),
    ("Planning this for my mom and dad, I'm not going myself. Chicago to Denver, March 3-5, $1,500.", 2),
    ("For my two kids and their dad, I will not be travelling. Boston to New York, March 8-10, $2,000.", 3),
    ("My wife and her sister are going, not me. Seattle to Portland, March 5-7, $900.", 2),
    ("booking for my grandparents, im not coming. tampa to atlanta march 20-22, $1200", 2),
    ("My husband and his friend, without me. Dallas to Houston, March 10-12, $800.", 2),
    ("It's for my boss and his wife; I won't be on this trip. Miami to Orlando, March 12-14, $1,500.", 2),
    ("My brother and I planned it but I'm not going anymore. Phoenix to Tucson, March 1-3, $600.", 1),
    ("gift for my parents, i wont be going. atlanta to nashville march 4-6, $900", 2),
    ("My sister and her husband will go, I am not travelling. Chicago to Detroit, March 15-17, $700.", 2),
]


@pytest.mark.parametrize("text, others", WRITER_OUT)
def test_a_writer_who_does_not_travel_is_not_counted_or_the_count_is_asked(tp, text, others):
    f = read(tp, text)["people_number"]
    assert f.value == others or f.uncertain or f.value is None, f


ALONE_AND_OTHERS = [  # a companion who comes to visit is read as a visitor now (test_people: ..._comes_to_visit_...)
    "Just me, but my sister might join. Chicago to Denver, March 3-5, $900.",
    "Travelling solo, my husband and I. Boston to New York, March 8-10, $1,200.",
    "Just me and my wife. Dallas to Houston, March 10-12, $800.",
]


@pytest.mark.parametrize("text", ALONE_AND_OTHERS)
def test_one_traveller_said_beside_others_is_a_question(tp, text):
    f = read(tp, text)["people_number"]
    assert f.uncertain or f.value == 2 and "just me and my wife" in text.lower(), f


COUNT_OR_AGE = [
    "me and my 2 besties (we're 19) want to go to myrtle beach! from greensboro, may 10-13. $250 each.",
    "we're 21 and broke lol. me and 3 friends, atlanta to nashville march 4-6, $200 each",
    "My friends and I, we are 25, Chicago to Denver, March 3-5, $300 each.",
    "Two of us, we're 30, Dallas to Houston, March 10-12, $900.",
    "We're 18 and just graduated! Me and my buddy, Boston to New York, March 8-10, $500.",
    "we're 40 this year, my wife and i, seattle to portland march 5-7, $1000",
    "We are 22, me and 2 roommates, Phoenix to Tucson, March 1-3, $150 each.",
    "We're 65 and retired, my husband and me, Miami to Orlando, March 12-14, $1,400.",
    "we're 19 & 20, me + my gf, tampa to atlanta march 20-22, $600",
    "We're 35, me and my sister, Chicago to Detroit, March 15-17, $700.",
]


@pytest.mark.parametrize("text", COUNT_OR_AGE)
def test_a_number_that_may_be_an_age_is_not_a_confident_count(tp, text):
    f = read(tp, text)
    p = f["people_number"]
    assert p.value is not None and p.value <= 4 or p.uncertain, p
    if p.uncertain and "each" in text:
        assert f["budget"].uncertain or f["budget"].value is None  # a per-person budget inherits the doubt


COMPANION_UNCOUNTED = [
    "me and my lab partner need a break. ithaca to new york, 3 days, march 5-7, $600",
    "Me and my carpool buddy, Chicago to Denver, March 3-5, $900.",
    "me n my plus-one, dallas to houston march 10-12, $800",
    "My bandmate and I, Boston to New York, March 8-10, $1,000.",
    "Me and my study buddy, Seattle to Portland, March 5-7, $700.",
    "me & my roomie, atlanta to nashville march 4-6, $600",
    "Me and my workout partner, Phoenix to Tucson, March 1-3, $500.",
    "Me and my travel buddy, Miami to Orlando, March 12-14, $900.",
    "My co-pilot and I, Tampa to Atlanta, March 20-22, $1,000.",
    "me and my bestie, chicago to detroit march 15-17, $700",
]


@pytest.mark.parametrize("text", COMPANION_UNCOUNTED)
def test_a_companion_joined_to_the_writer_is_never_one_traveller_in_silence(tp, text):
    p = read(tp, text)["people_number"]
    assert p.value == 2 or p.uncertain, p


CHILD_BROUGHT = [
    "Me and my wife, from Washington, March 25-27 to Charlottesville. $1,200. We'll bring our 2-year-old.",
    "My husband and I and our 3 year old, Chicago to Denver, March 3-5, $1,500.",
    "Me and my wife plus our 6-month-old, Dallas to Houston, March 10-12, $900.",
    "The two of us, bringing our toddler, Boston to New York, March 8-10, $1,400.",
    "Me and my partner, with our newborn, Seattle to Portland, March 5-7, $1,000.",
    "Two adults, and we'll bring the baby, Phoenix to Tucson, March 1-3, $800.",
    "Me and my wife, our 4-year-old comes too, Miami to Orlando, March 12-14, $1,300.",
    "my gf and i + our 1 yr old, tampa to atlanta march 20-22, $900",
    "Me and my husband, bringing our 5 year old, Atlanta to Nashville, March 4-6, $1,100.",
    "2 of us and our 8-year-old, Chicago to Detroit, March 15-17, $900.",
]


@pytest.mark.parametrize("text", CHILD_BROUGHT)
def test_a_child_brought_along_is_counted_or_asked(tp, text):
    p = read(tp, text)["people_number"]
    assert p.value == 3 or p.uncertain, p


# ---- budget: a per-day amount that is also per person, or per person and per day
TWO_MULTIPLIERS = [  # (request, the total: amount x travellers x days)
    ("budget trip: 4 of us, $100 a day each, 3 days in cleveland from pittsburgh, march 25-27", 1200),
    ("2 people, $150 per day per person, Chicago to Denver, March 3-5.", 900),
    ("3 of us, $80 each per day, Dallas to Houston, March 10-12.", 720),
    ("Me and my wife, $200 a day for each of us, Boston to New York, March 8-10.", 1200),
    ("4 friends, $50 per person per day, Atlanta to Nashville, March 4-6.", 600),
    ("two of us, 120 a day each, seattle to portland march 5-7", 720),
    ("3 people, $100/day/person, Phoenix to Tucson, March 1-3.", 900),
    ("5 of us, $60 a night each, Miami to Orlando, March 12-14.", 900),  # 3 days or 2 nights: read or asked
    ("2 adults, each $90 a day, Tampa to Atlanta, March 20-22.", 540),
    ("me + 2 friends, $75 per day apiece, Chicago to Detroit, March 15-17.", 675),
]


@pytest.mark.parametrize("text, total", TWO_MULTIPLIERS)
def test_an_amount_with_two_multipliers_is_read_whole_or_asked(tp, text, total):
    b = read(tp, text)["budget"]
    assert b.uncertain or b.value is None or b.value == total, b


# ---- places: a place read from words taken back, or a role read from "in" beside a guessed origin
TAKEN_BACK = [
    "Going from Dallas to Houston for 3 days. Actually, make it Austin. Hmm, no - San Antonio. March 10-12. Two of us, $1000.",
    "portland to sacramento 3/8-3/10 solo $800. no wait, leaving from eugene. hmm no, she's coming to me. ok portland after all",
    "Chicago to Denver. Actually Detroit. No wait, Denver after all. March 3-5, 2 people, $900.",
    "From Boston, no, from Albany. Hmm no, Boston. To New York, March 8-10, 2 people, $800.",
    "Seattle to Portland, no wait, Sacramento. Actually no, Portland. March 5-7, solo, $700.",
    "Miami to Orlando. Sorry, Tampa. No, Orlando was right. March 12-14, 2 people, $900.",
    "atlanta to nashville, wait no memphis, no actually nashville. march 4-6, 2 of us, $700",
    "Phoenix to Tucson. Scratch that, Flagstaff. Hmm, no, Tucson. March 1-3, 3 of us, $800.",
    "Dallas to Austin, actually make it Houston, no wait, Austin. March 10-12, solo, $500.",
    "Tampa to Atlanta. Oops, I mean Charlotte. No, Atlanta is fine. March 20-22, 2 people, $1,000.",
]


@pytest.mark.parametrize("text", TAKEN_BACK)
def test_places_changed_more_than_once_are_asked(tp, text):
    f = read(tp, text)
    assert f["org"].uncertain or f["dest"].uncertain or f["org"].value is None or f["dest"].value is None, (
        f["org"], f["dest"])


# ---- wishes: an animal word with no word that it travels; a room type said only to be acceptable
ANIMAL_NOT_TRAVELLING = [
    "Cubs game in St Louis, March 29-31, me and my dad from Chicago, $1400. American food, burgers and dogs.",
    "Chicago to Denver, March 3-5, 2 people, $1,200. We love dogs but we don't have any.",
    "Boston to New York, March 8-10, 2 of us, $900. Hot dogs and pizza all weekend!",
    "Seattle to Portland, March 5-7, solo, $700. Want to see the cat cafe there.",
    "Dallas to Houston, March 10-12, 2 people, $800. Going to a dog show.",
    "Miami to Orlando, March 12-14, me and my wife, $1,000. She's allergic to cats, so be careful.",
    "atlanta to nashville march 4-6, 2 of us, $600. corn dogs at the fair lol",
    "Phoenix to Tucson, March 1-3, 3 of us, $800. Birding trip, lots of birds to see.",
    "Tampa to Atlanta, March 20-22, 2 people, $900. Visiting my sister's puppies.",
    "Chicago to Detroit, March 15-17, 2 of us, $700. We're dog people but the dogs stay home with a sitter.",
]


@pytest.mark.parametrize("text", ANIMAL_NOT_TRAVELLING)
def test_an_animal_that_is_not_said_to_travel_is_no_pets_rule_in_silence(tp, text):
    f = read(tp, text)["house_rule"]
    assert "pets" not in (f.value or []) or f.uncertain, f


ANIMAL_TRAVELLING = [
    "Phoenix to Tucson, March 20-22, $700. Just me and the pup.",
    "okc to tulsa mar 19-20, me, wife, 2 dogs, 500",
    "Rapid City from Billings, March 2-6, 2 of us, $1,400. We have a little dog who goes everywhere.",
    "Chicago to Denver, March 3-5, me and my dog, $900.",
    "Boston to New York, March 8-10, 2 people, $900, bringing our cat.",
    "Seattle to Portland, March 5-7, solo, $700, the place must allow pets.",
]


@pytest.mark.parametrize("text", ANIMAL_TRAVELLING)
def test_an_animal_that_travels_is_the_pets_rule(tp, text):
    f = read(tp, text)["house_rule"]
    assert "pets" in (f.value or []) and not f.uncertain, f


ROOM_ACCEPTABLE = [
    "speedrun marathon in minneapolis!! from madison. 3/4-3/7. just me. 800. shared room np",
    "Chicago to Denver, March 3-5, solo, $600. A shared room is fine.",
    "boston to new york march 8-10, just me, $500, shared room no problem",
    "Seattle to Portland, March 5-7, solo, $700. Shared room would do.",
    "Dallas to Houston, March 10-12, 1 person, $500, shared room ok",
    "Miami to Orlando, March 12-14, solo, $600. Shared rooms are okay with me.",
    "atlanta to nashville march 4-6, just me, $400, shared room works",
    "Phoenix to Tucson, March 1-3, solo, $500. Happy with a shared room too.",
    "Tampa to Atlanta, March 20-22, just me, $600. Shared room is cool.",
    "Chicago to Detroit, March 15-17, solo, $500, shared room doesn't bother me",
]


@pytest.mark.parametrize("text", ROOM_ACCEPTABLE)
def test_a_room_type_said_to_be_acceptable_is_asked_not_required_in_silence(tp, text):
    f = read(tp, text)["room_type"]
    assert f.value is None or f.uncertain, f


# ---- places: a destination read from "in" alone while the origin is only the other city left
ROLE_BY_IN = [  # (request, the origin and destination the writer means)
    ('rancher in cheyenne, wife wants to see the city. denver, march 3 to 5. the 2 of us. dont have much, say 700', ('Cheyenne', 'Denver')),
    ('nurse in tucson, need a break. phoenix, march 1-3, just me, $500', ('Tucson', 'Phoenix')),
    ('Teacher in Dallas, spring break! Houston, March 10-12, 2 of us, $800.', ('Dallas', 'Houston')),
    ('Student in Boston. New York, March 8-10, solo, $600.', ('Boston', 'New York')),
    ('retired in tampa. atlanta march 20-22, me and the wife, $900', ('Tampa', 'Atlanta')),
    ('Working in Seattle all winter. Portland, March 5-7, 2 people, $700.', ('Seattle', 'Portland')),
    ('Stuck in Chicago for work. Detroit, March 15-17, solo, $500.', ('Chicago', 'Detroit')),
    ('grad student in austin, want to see dallas, march 10-12, 2 of us, $600', ('Austin', 'Dallas')),
    ('Living in Miami. Orlando, March 12-14, 3 of us, $1,000.', ('Miami', 'Orlando')),
    ('Born and raised in Nashville. Atlanta, March 4-6, 2 people, $800.', ('Nashville', 'Atlanta')),
]


@pytest.mark.parametrize("text, route", ROLE_BY_IN)
def test_a_destination_read_from_in_beside_a_guessed_origin_is_read_right_or_asked(tp, text, route):
    f = read(tp, text)
    assert (f["org"].value, f["dest"].value) == route or f["dest"].uncertain or f["dest"].value is None, (
        f["org"], f["dest"])


# ---- people: a group word after the travellers it may restate ("me and my wife, honeymoon")
GROUP_RESTATED = [
    "Hawaii, 7 days, from Los Angeles, 3/12-3/18. Me and my wife, honeymoon. $6,000.",
    "Me and my husband, honeymoon! Chicago to Denver, March 3-5, $1,500.",
    "me n my gf, a couple of lovebirds lol. dallas to houston march 10-12, $800",
    "My fiance and I, newlyweds by then! Boston to New York, March 8-10, $1,200.",
    "Me and my wife, honeymooning. Seattle to Portland, March 5-7, $900.",
    "me and my boyfriend, just a couple on a getaway, atlanta to nashville march 4-6, $700",
    "My partner and I - a happy pair - Miami to Orlando, March 12-14, $1,000.",
    "Me and my bf, the perfect duo. Phoenix to Tucson, March 1-3, $600.",
    "my wife and i, honeymooners! tampa to atlanta march 20-22, $1100",
    "Me and my husband, both of us teachers. Chicago to Detroit, March 15-17, $800.",
]


@pytest.mark.parametrize("text", GROUP_RESTATED)
def test_a_group_word_after_the_travellers_is_not_more_travellers_in_silence(tp, text):
    p = read(tp, text)["people_number"]
    assert p.value == 2 or p.uncertain, p


def test_a_group_word_before_its_additions_still_adds(tp):
    p = read(tp, "A couple + their son, Chicago to Denver, March 3-5, $1,500.")["people_number"]
    assert p.value == 3 and not p.uncertain, p


# an animal that stays with someone ("we had planned to bring the dog but he stays with my mum now"): asked
@pytest.mark.parametrize("text", [
    "Leeds to Boston? no: Boston to Chicago, March 4-6, 2 people, $900. We had planned to bring the dog but he stays with my mum now.",
    "Boston to Chicago, March 4-6, 2 people, $900. Our dog is staying with the neighbours.",
    "Boston to Chicago, March 4-6, 2 people, $900. The cat stays with a friend.",
    "Boston to Chicago, March 4-6, 2 people, $900. Our dogs will stay with my sister.",
    "Boston to Chicago, March 4-6, 2 people, $900. The pup is staying with our son.",
    "Boston to Chicago, March 4-6, 2 people, $900. Our cats stay with the neighbour.",
    "Boston to Chicago, March 4-6, 2 people, $900. The dog will be staying with my parents.",
    "Boston to Chicago, March 4-6, 2 people, $900. Our kitten stays with a friend of ours.",
    "Boston to Chicago, March 4-6, 2 people, $900. Our rabbit stays with my brother.",
    "Boston to Chicago, March 4-6, 2 people, $900. Our dog stays with his dog walker.",
])
def test_an_animal_that_stays_with_someone_is_asked(tp, text):
    f = read(tp, text)["house_rule"]
    assert "pets" not in (f.value or []) or f.uncertain, f

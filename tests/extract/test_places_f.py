"""Author F's misses on places, read as classes (round 5).

Each class was named from one asked miss of `voices_f.jsonl` and written out as ten or more other
phrasings (other words, orders, typos, registers) *before* the fix; the fix is one table entry or one
small rule. ``ASK`` = the field must be flagged; ``Right_or_ask(v)`` = ``v`` or flagged; any other value
must be read exactly (see tests/extract/test_classes.py).
"""

from __future__ import annotations

import pytest

from tests.extract.test_classes import Right_or_ask, _cases, check

pytestmark = pytest.mark.shared

# ---------------------------------------------------------------- a business or job in a place
#: "I run a bakery in Madison and I'm sending my two bakers to … Milwaukee": where the writer's business is,
#: is where the trip starts
BUSINESS_IN_A_PLACE = [
    ("I run a bakery in Madison and we're going to a trade fair in Milwaukee, March 21-23, two of us",
     {"org": "Madison", "dest": "Milwaukee", "visiting_city_number": 1}),
    ("We own a small diner in Tulsa and want to eat our way through Dallas on March 4-6",
     {"org": "Tulsa", "dest": "Dallas", "visiting_city_number": 1}),
    ("i have a barbershop in memphis, taking my two barbers to a hair expo in nashville march 10-12",
     {"org": "Memphis", "dest": "Nashville", "visiting_city_number": 1}),
    ("Owner of a little bookshop in Portland here. Heading to a book fair in Seattle, 3/14-3/16, solo",
     {"org": "Portland", "dest": "Seattle", "visiting_city_number": 1}),
    ("my wife and i run a food cart in austin. we want a break in houston for 3 days, march 8-10",
     {"org": "Austin", "dest": "Houston", "visiting_city_number": 1}),
    ("I manage a gym in Denver and I'm taking 3 trainers to a fitness convention in Phoenix, March 12-14",
     {"org": "Denver", "dest": "Phoenix", "visiting_city_number": 1}),
    ("We operate a flower shop in Sacramento; the two of us need 3 days in San Diego, March 20-22",
     {"org": "Sacramento", "dest": "San Diego", "visiting_city_number": 1}),
    ("Co-owner of a brewery in Milwaukee. Beer festival in Chicago March 5-7, 4 of us going",
     {"org": "Milwaukee", "dest": "Chicago", "visiting_city_number": 1}),
    ("I own a tattoo parlor in Tampa and want to see a convention in Atlanta from March 18 to 20",
     {"org": "Tampa", "dest": "Atlanta", "visiting_city_number": 1}),
    ("we run a tiny family restaurant in el paso, want to scout the food scene in albuquerque 3/2-3/4",
     {"org": "El Paso", "dest": "Albuquerque", "visiting_city_number": 1}),
    ("I've got a dental practice in Boise. Sending 2 hygienists to a seminar in Salt Lake City, March 9-11",
     {"org": "Boise", "dest": "Salt Lake City", "visiting_city_number": 1}),
    ("I have a shop in Reno. Me and my partner want to go to Las Vegas March 15-17",
     {"org": "Reno", "dest": "Las Vegas", "visiting_city_number": 1}),
    # a business the writer only goes to, or someone else's, is where the trip goes
    ("I have an appointment at a clinic in Houston on March 15, coming from Corpus Christi with my husband",
     {"org": "Corpus Christi", "dest": "Houston"}),
    ("My sister runs a bakery in Denver and we want to visit her from Omaha March 3-5", {"dest": Right_or_ask("Denver")}),
    ("We have a reservation for a restaurant in Chicago, March 8-10, from Milwaukee", {"org": "Milwaukee", "dest": "Chicago"}),
]


@_cases(BUSINESS_IN_A_PLACE)
def test_a_business_in_a_place_is_where_the_trip_starts(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- being in a place now, in other words
#: "we're sitting in nashville. want to go to memphis", "i just move to seattle … want to see san francisco"
BEING_THERE_NOW = [
    ("we're sitting in nashville with 3 days off, march 7-9, want to go to memphis",
     {"org": "Nashville", "dest": "Memphis", "visiting_city_number": 1}),
    ("I'm sitting in Atlanta all week, could I get to Savannah March 10-12?",
     {"org": "Atlanta", "dest": "Savannah", "visiting_city_number": 1}),
    ("hi i just move to seattle. my family want to see san francisco march 20-23",
     {"org": "Seattle", "dest": "San Francisco", "visiting_city_number": 1}),
    ("We just moved to Denver and want to explore Salt Lake City, March 4-6",
     {"org": "Denver", "dest": "Salt Lake City", "visiting_city_number": 1}),
    ("recently moved to Phoenix! want to visit Tucson March 12-14, just me",
     {"org": "Phoenix", "dest": "Tucson", "visiting_city_number": 1}),
    ("I moved to Chicago last fall and I'd like to see Detroit March 18-20",
     {"org": "Chicago", "dest": "Detroit", "visiting_city_number": 1}),
    ("just relocated to Austin, want to check out San Antonio 3/5-3/7",
     {"org": "Austin", "dest": "San Antonio", "visiting_city_number": 1}),
    ("stuck sitting in Houston for work, want to escape to New Orleans March 11-13",
     {"org": "Houston", "dest": "New Orleans", "visiting_city_number": 1}),
    ("we newly moved to Boston and would love to see Philadelphia, March 25-27",
     {"org": "Boston", "dest": "Philadelphia", "visiting_city_number": 1}),
    ("Just moved in to Raleigh. Going to see Charlotte March 2-4 with my husband",
     {"org": "Raleigh", "dest": "Charlotte", "visiting_city_number": 1}),
    ("we have been sitting in Orlando for a week, now we want Miami March 14-16",
     {"org": "Orlando", "dest": "Miami", "visiting_city_number": 1}),
]


@_cases(BEING_THERE_NOW)
def test_being_in_a_place_now_in_other_words(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- nicknames no table knew
#: "la la land", "Chucktown": nicknames of cities, a data table
NICKNAMES = [
    ("san fran to la la land, 3/15-3/18, me and my best friend, 1700", {"org": "San Francisco", "dest": "Los Angeles"}),
    ("La La Land from Phoenix, March 10-12, 2 of us", {"org": "Phoenix", "dest": "Los Angeles"}),
    ("From Charlotte to Chucktown, March 5-7, me and my wife", {"org": "Charlotte", "dest": "Charleston"}),
    ("chucktown from atlanta march 12-14 solo", {"org": "Atlanta", "dest": "Charleston"}),
    ("denver to lala land 3/4-3/6 just me", {"org": "Denver", "dest": "Los Angeles"}),
    ("Chuck Town trip from Savannah, March 18-20, 3 people", {"org": "Savannah", "dest": "Charleston"}),
    ("leaving LA LA LAND for Seattle March 8-10, solo", {"org": "Los Angeles", "dest": "Seattle"}),
    ("Boston to Chi-Town, March 2-4, me and my bro", {"org": "Boston", "dest": "Chicago"}),
    ("from the big peach? no, hotlanta, to Nashville March 12-14", {"dest": "Nashville"}),
    ("we're in chucktown, want to go to asheville march 20-22, 2 of us", {"org": "Charleston", "dest": "Asheville"}),
]


@_cases(NICKNAMES)
def test_nicknames_of_cities(tp, q, want):
    check(tp, q, **want)

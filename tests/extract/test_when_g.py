"""Author G's misses on dates, lengths and places, read as classes (round 6).

Each class was named from one miss of `voices_g.jsonl` and written out as ten or more other phrasings
(other words, orders, typos, registers) *before* the fix; the fix is one table entry or one small rule.
``ASK`` = the field must be flagged; ``Right_or_ask(v)`` = ``v`` or flagged; any other value must be read
exactly (see tests/extract/test_classes.py).
"""

from __future__ import annotations

import pytest
from tripsmt.planner.extract import parse_request

from tests.extract.test_classes import ASK, Right_or_ask, _cases, _days, check

pytestmark = pytest.mark.shared

# ---------------------------------------------------------------- a range joined by a tilde or an arrow
#: "3.21~3.24", "3/30 ~ 4/1", "3/31 → 4/2", "March 10~12": the mark between two dates is "to"
RANGE_MARKS = [
    ("Chicago to Detroit, 3.21~3.24, two of us", {"date": _days("2022-03-21", "2022-03-24"), "days": 4}),
    ("Seattle → Portland 3/30 ~ 4/1, solo", {"date": _days("2022-03-30", "2022-04-01"), "days": 3}),
    ("Denver to Phoenix 3/31 → 4/2, me and my wife", {"date": _days("2022-03-31", "2022-04-02"), "days": 3}),
    ("We are two. Dallas to Austin, March 10~12. 900$", {"date": _days("2022-03-10", "2022-03-12"), "days": 3}),
    ("Boston to New York 2022.03.04 ~ 03.06, alone", {"date": _days("2022-03-04", "2022-03-06")}),
    ("Atlanta to Miami. 3.7 ~ 3.10. Budget 2000 dollars", {"date": _days("2022-03-07", "2022-03-10"), "days": 4}),
    ("houston to el paso 3/14->3/16 me n my sis", {"date": _days("2022-03-14", "2022-03-16")}),
    ("Tampa to Orlando March 5 -> March 8, 3 people", {"date": _days("2022-03-05", "2022-03-08"), "days": 4}),
    ("Reno to Las Vegas, 12~14 March, only me", {"date": _days("2022-03-12", "2022-03-14")}),
    ("From Miami to Key West, Mar 20 ~ Mar 22, 2 pax", {"date": _days("2022-03-20", "2022-03-22")}),
    ("Nashville to Memphis 3/8 => 3/10, 4 of us", {"date": _days("2022-03-08", "2022-03-10")}),
    ("We go Portland to Seattle 3.15 ~ 3.18, two persons", {"date": _days("2022-03-15", "2022-03-18"), "days": 4}),
]


@_cases(RANGE_MARKS)
def test_a_tilde_or_an_arrow_between_two_dates_is_a_range(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- nights spelt short
#: "3 nites", "2 nts", "a nite": nights in a text message's spelling
NIGHTS_SPELT_SHORT = [
    ("pls book 3 nites in Memphis from Atlanta starting March 17, just me", {"days": 4,
                                                                           "date": _days("2022-03-17", "2022-03-20")}),
    ("Booking 3 nts Chicago to Boston from March 20 for 2 pax", {"days": 4, "date": _days("2022-03-20", "2022-03-23")}),
    ("Cheyenne to Denver, 2 nts starting March 5, me and my husband", {"days": 3}),
    ("need 2 nites in savannah from charleston, march 3", {"days": 3}),
    ("4 nite trip to Miami from Tampa starting March 10", {"days": 5}),
    ("Austin to Houston for 3 nights, leaving March 2", {"days": 4}),
    ("can u do Nashville to Atlanta, 3 nites from the 12th of march, me + 2", {"days": 4}),
    ("2 nyts in Reno, from Sacramento, March 9", {"days": 3}),
    ("Five nites in Orlando from Atlanta, starting March 1", {"days": 6}),
    ("staying 2 nite in Boise from Spokane starting March 8", {"days": 3}),
    ("3-nite getaway to San Diego from Phoenix, March 15", {"days": 4}),
    ("just one nite in Dallas from Austin on March 4", {"days": 2}),
]


@_cases(NIGHTS_SPELT_SHORT)
def test_nights_spelt_short_are_nights(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- a numeric start beside a length
#: "2 days, 3/12", "2 nites 3/19", "Boise 3/7 for 4 days": a month/day with no year and no date word is the start
#: when the request gives the trip's length beside it
NUMERIC_START_BY_A_LENGTH = [
    ("seattle to spokane, 2 days, 3/12, 3 of us, 500", {"date": _days("2022-03-12", "2022-03-13"), "days": 2}),
    ("Need Albuquerque to Santa Fe, 2 nights 3/19, solo", {"date": _days("2022-03-19", "2022-03-21"), "days": 3}),
    ("From Spokane. Going to Boise 3/7 for 4 days. Only me.", {"date": _days("2022-03-07", "2022-03-10")}),
    ("Louisville to Chicago. 2 nights, 3/19. me and my mom", {"date": _days("2022-03-19", "2022-03-21")}),
    ("3 days 3/22 dallas to houston solo", {"date": _days("2022-03-22", "2022-03-24")}),
    ("miami to orlando 3/9, 3 days, me and 2 friends", {"date": _days("2022-03-09", "2022-03-11")}),
    ("Denver to Phoenix, 3/14 for five days, 2 people", {"date": _days("2022-03-14", "2022-03-18")}),
    ("Tampa->Atlanta 4 days 3/25 two ppl", {"date": _days("2022-03-25", "2022-03-28")}),
    ("a week 3/5 in Honolulu from San Francisco, solo", {"date": _days("2022-03-05", "2022-03-11")}),
    ("Boston to Buffalo, 3/16, 2 days, alone", {"date": _days("2022-03-16", "2022-03-17")}),
    ("Portland to Seattle 3/20 - 3 days - me", {"date": _days("2022-03-20", "2022-03-22")}),
    # with no length beside it a bare pair of numbers is not a date
    ("Reno to Las Vegas, rated 4/5 on reviews, me and my dad", {"date": ASK}),
]


@_cases(NUMERIC_START_BY_A_LENGTH)
def test_a_numeric_start_beside_a_length_is_the_start(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- "Week in Honolulu"
#: a request that opens with "week" (no article) is a week's trip
A_WEEK_WITHOUT_ARTICLE = [
    ("Week in Honolulu from San Francisco, starting March 12, me + 3", {"days": 7,
                                                                       "date": _days("2022-03-12", "2022-03-18")}),
    ("week in miami from atlanta from march 3, solo", {"days": 7}),
    # "away" after a length is how far off it is ("10 days away"): asked, not read (falls short)
    ("Week away in Denver, from Dallas, March 8 start", {"days": Right_or_ask(7)}),
    ("Need a break. Week in Orlando from Boston, leaving March 2", {"days": 7}),
    ("WEEK IN LAS VEGAS FROM PHOENIX STARTING MARCH 14", {"days": 7}),
    ("Week at the beach in San Diego from Sacramento, March 20 onwards", {"days": 7}),
    ("Chicago to Nashville, week, starting March 6, 2 people", {"days": 7}),
    ("Week trip to Seattle from Boise starting March 1", {"days": 7}),
    ("Week long stay in Austin from Houston, March 10", {"days": 7}),
    ("Full week in New Orleans from Memphis, from March 12", {"days": 7}),
    # "next week", "this week", "per week" stay no length
    ("Houston to Dallas next week, 3 days", {"days": 3}),
]


@_cases(A_WEEK_WITHOUT_ARTICLE)
def test_a_week_without_an_article_is_seven_days(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- the first / last N days of a month
FIRST_DAYS_OF_A_MONTH = [
    ("Minneapolis to Duluth the first 3 days of March. Me and my wife.", {"date": _days("2022-03-01", "2022-03-03")}),
    ("dallas to austin the first four days of march, solo", {"date": _days("2022-03-01", "2022-03-04"), "days": 4}),
    ("From Boston to New York for the last 3 days of March", {"date": _days("2022-03-29", "2022-03-31"), "days": 3}),
    ("the last two days of March in Miami from Orlando", {"date": _days("2022-03-30", "2022-03-31")}),
    ("Seattle to Portland, first 5 days in March, two of us", {"date": _days("2022-03-01", "2022-03-05")}),
    ("We'd like the first 2 days of march in Reno, coming from Sacramento", {"date": _days("2022-03-01", "2022-03-02")}),
    ("denver to phoenix during the last 4 days of march", {"date": _days("2022-03-28", "2022-03-31")}),
    ("The first three days of March: Tampa to Atlanta", {"date": _days("2022-03-01", "2022-03-03")}),
    ("Chicago to Detroit the 1st 3 days of March", {"date": _days("2022-03-01", "2022-03-03")}),
    ("Austin to Houston, the final 3 days of March", {"date": _days("2022-03-29", "2022-03-31")}),
    ("Nashville to Memphis over the first three days of April", {"date": _days("2022-04-01", "2022-04-03")}),
]


@_cases(FIRST_DAYS_OF_A_MONTH)
def test_the_first_or_last_days_of_a_month(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- a named day of the year as the start
#: "leaving on the ides of March for 3 days": a day the calendar names (a table), after a start word
NAMED_DAYS = [
    ("Leaving on the ides of March for 3 days, Philadelphia to New York", {"date": _days("2022-03-15", "2022-03-17")}),
    ("starting St. Patrick's Day, 3 days in Boston from New York", {"date": _days("2022-03-17", "2022-03-19")}),
    ("from st patricks day for 2 days, chicago to detroit", {"date": _days("2022-03-17", "2022-03-18")}),
    ("Arriving on Pi Day, 3 days, Seattle to Portland", {"date": _days("2022-03-14", "2022-03-16")}),
    ("leaving christmas eve for 3 days, denver to phoenix", {"date": _days("2022-12-24", "2022-12-26")}),
    ("Starting on New Year's Eve, 2 days, Miami to Orlando", {"date": _days("2022-12-31", "2023-01-01")}),
    ("Departing Valentine's Day for 3 days, Austin to Dallas", {"date": _days("2022-02-14", "2022-02-16")}),
    ("leave on halloween, 3 days, Salem? no, Boston from New York", {"date": _days("2022-10-31", "2022-11-02")}),
    ("From the Ides of March, five days, Atlanta to Savannah", {"date": _days("2022-03-15", "2022-03-19")}),
    ("Leaving Saint Patrick's Day, two days, Chicago to Milwaukee", {"date": _days("2022-03-17", "2022-03-18")}),
    # a named day the trip is only around is asked, never taken as the start
    ("3 days around St. Patrick's Day in Boston from New York", {"date": ASK}),
]


@_cases(NAMED_DAYS)
def test_a_named_day_after_a_start_word_is_the_start(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- weekdays beside the days
#: "March 5 (Sat) & 6 (Sun)": a weekday in brackets beside a day; "the 19th of march sat-sun, 600": an amount
#: after a weekday span is no day
WEEKDAYS_BESIDE_DAYS = [
    ("Milwaukee to Madison. March 5 (Sat) & 6 (Sun). Just me", {"date": _days("2022-03-05", "2022-03-06"), "days": 2}),
    ("Chicago to Detroit, March 11 (Fri) and 12 (Sat), two of us", {"date": _days("2022-03-11", "2022-03-12")}),
    ("March 18 (fri) - 20 (sun), Boston to New York", {"date": _days("2022-03-18", "2022-03-20")}),
    ("Dallas to Houston 3/11 (Fri) to 3/13 (Sun), solo", {"date": _days("2022-03-11", "2022-03-13")}),
    ("Reno to Las Vegas, 19 (Sat) and 20 (Sun) March, me", {"date": _days("2022-03-19", "2022-03-20")}),
    ("March 25 (Friday) to 27 (Sunday), Tampa to Miami", {"date": _days("2022-03-25", "2022-03-27")}),
    ("we r 3, dallas to houston, weekend of the 19th of march sat-sun, 600", {"date": _days("2022-03-19", "2022-03-20"),
                                                                             "days": 2}),
    ("the 12th of march fri-sun, 900, atlanta to savannah", {"date": _days("2022-03-11", "2022-03-13")}),
    ("Weekend of March 26, sat-sun, 700 bucks, Seattle to Portland", {"date": _days("2022-03-26", "2022-03-27")}),
    ("Denver to Phoenix, around March 5, Fri-Sun, $1200", {"date": _days("2022-03-04", "2022-03-06")}),
    ("Orlando to Miami, Mar 12 (Sat) + 13 (Sun)", {"date": _days("2022-03-12", "2022-03-13")}),
]


@_cases(WEEKDAYS_BESIDE_DAYS)
def test_weekdays_beside_the_days(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- places: short names
SHORT_NAMES = [
    ("bos to dc, 3 nights starting 3/23, me and 2 colleagues", {"org": "Boston", "dest": "Washington"}),
    ("Bos to Miami March 3-5, 2 people", {"org": "Boston", "dest": "Miami"}),
    ("from bos to chicago, march 10-12", {"org": "Boston", "dest": "Chicago"}),
    ("philly to bos march 8-10 solo", {"org": "Philadelphia", "dest": "Boston"}),
    ("sactown to the bay area 3/5-3/6, me + 2", {"org": "Sacramento", "dest": "San Francisco"}),
    ("Bay Area from LA, March 4-6, two of us", {"org": "Los Angeles", "dest": "San Francisco"}),
    ("going to the bay area from sacramento march 11-13", {"dest": "San Francisco"}),
    ("vegas to bos, march 20-22", {"org": "Las Vegas", "dest": "Boston"}),
    ("bos → nyc 3/12-3/14", {"org": "Boston", "dest": "New York"}),
    ("Trip from Bos to Denver March 1-3", {"org": "Boston", "dest": "Denver"}),
]


@_cases(SHORT_NAMES)
def test_short_names_of_cities(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- studying in a place
#: "from Seoul but now studying in Los Angeles": where the writer studies now is where the trip starts
STUDYING_IN = [
    ("We are 4 friends from Seoul but now studying in Los Angeles. We want to go to San Francisco 3/18-3/20",
     {"org": "Los Angeles", "dest": "San Francisco", "visiting_city_number": 1}),
    ("I'm studying in Boston and want to see New York March 4-6", {"org": "Boston", "dest": "New York"}),
    ("i study in chicago, wanna go to detroit march 10-12", {"org": "Chicago", "dest": "Detroit"}),
    ("we study in Austin. trip to Houston 3/11-3/13", {"org": "Austin", "dest": "Houston"}),
    ("Currently studying in Seattle; Portland for March 5-7 please", {"org": "Seattle", "dest": "Portland"}),
    ("Exchange student from Spain, now studying in Miami, visiting Orlando March 8-10",
     {"org": "Miami", "dest": "Orlando"}),
    ("My sister and I are studying in Denver and want to go to Phoenix March 14-16", {"org": "Denver", "dest": "Phoenix"}),
    ("we're studying at a college in Atlanta, want Savannah march 20-22", {"org": "Atlanta", "dest": "Savannah"}),
    ("Studying in Philadelphia this year. Going to Washington 3/3-3/5", {"org": "Philadelphia", "dest": "Washington"}),
    ("I studied in Dallas years ago, now I live in Tulsa, trip to Dallas March 2-4", {"org": "Tulsa", "dest": "Dallas"}),
]


@_cases(STUDYING_IN)
def test_studying_in_a_place_is_where_the_trip_starts(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- a city's name inside a longer name
#: "from Buffalo (we cross over from Fort Erie)": "Erie" in "Fort Erie" is not the city Erie
NAME_INSIDE_A_LONGER_NAME = [
    # a second "from" a place the database lacks: asked (falls short of "Buffalo")
    ("me and the wife, from Buffalo (we cross over from Fort Erie), down to Orlando, March 14-18",
     {"org": Right_or_ask("Buffalo"), "dest": "Orlando"}),
    ("From Detroit (we live in Port Huron actually... no, Detroit) to Chicago March 3-5", {"dest": "Chicago"}),
    ("Mount Vernon is nice but we start in Seattle and go to Portland March 4-6", {"org": "Seattle", "dest": "Portland"}),
    ("from Miami to Orlando March 8-10, we drive past Fort Pierce", {"org": "Miami", "dest": "Orlando"}),
    ("Portland to Seattle March 2-4, my cousin lives in Port Orchard", {"org": "Portland", "dest": "Seattle"}),
    ("Atlanta to Savannah March 5-7, I grew up near Fort Stewart", {"org": "Atlanta", "dest": "Savannah"}),
    ("from Denver (I work at Fort Carson) to Phoenix March 12-14", {"org": Right_or_ask("Denver"), "dest": "Phoenix"}),
    ("Boston to New York March 9-11 then I go back to Cape Cod", {"dest": "New York"}),
    ("we're in Buffalo near Fort Erie, heading to Boston 3/8-3/10", {"org": "Buffalo", "dest": "Boston"}),
    ("Houston to Dallas, March 20-22, my husband is stationed at Fort Hood", {"org": "Houston", "dest": "Dallas"}),
]


@_cases(NAME_INSIDE_A_LONGER_NAME)
def test_a_citys_name_inside_a_longer_name_is_not_the_city(tp, q, want):
    check(tp, q, **want)


@pytest.mark.parametrize("q", ["leaving Christmas week, 3 days, Denver to Phoenix", "from christmas break for 3 days, Boston to Miami",
                               "we'll be in Boston on St. Patrick's Day, 3 days, from New York"])
def test_a_named_day_that_is_no_start_is_asked(tp, q):
    check(tp, q, date=ASK)


@pytest.mark.parametrize("q", ["Tampa Bay to Miami? no, from Orlando to Miami March 3-5",
                               "a room with a view of the bay, Seattle to Portland March 3-5"])
def test_the_bay_as_a_word_is_no_san_francisco(tp, q):
    r = parse_request(q, tp)
    assert r.fields["dest"].value != "San Francisco" and r.fields["org"].value != "San Francisco"


# ---------------------------------------------------------------- a sentence about a past trip
#: "Last yr we blew 4 grand in Vegas lol. This time it's Phoenix to San Diego": the places and the length of a sentence
#: that opens on a past trip are not this trip's
PAST_TRIP_SENTENCE = [
    ("Last yr we blew 4 grand in Vegas lol. This time it's Phoenix to San Diego, the 4 of us, March 18-21",
     {"org": "Phoenix", "dest": "San Diego", "visiting_city_number": 1}),
    ("Hey so last trip to San Antonio cost us like $1900 for 4 days. This time we're going to El Paso from San Antonio, "
     "3 days from 3/24", {"days": 3, "date": _days("2022-03-24", "2022-03-26"), "dest": "El Paso"}),
    ("Last time we did 5 days in Miami. Now: Orlando from Atlanta, 3 days starting March 10",
     {"dest": "Orlando", "days": 3}),
    ("last year we spent a week in Denver and loved it. this year Phoenix from Dallas, march 4-6",
     {"dest": "Phoenix", "org": "Dallas", "days": 3}),
    ("Our last trip was 4 nights in Nashville. We want Memphis from Atlanta, March 8-10",
     {"dest": "Memphis", "days": 3}),
    ("The last time we went to Chicago it rained for 3 days. Detroit from Cleveland, 2 days from March 5",
     {"dest": "Detroit", "days": 2}),
    ("Previously we went to Boston for 5 days. Going to New York from Philadelphia, March 12-14",
     {"dest": "New York", "days": 3}),
    ("A few years ago we drove to Savannah for a week. Charleston from Atlanta this time, March 2-4",
     {"dest": "Charleston", "days": 3}),
    ("Last summer: 6 days in Seattle. This time Portland from Boise, 3 days starting March 20",
     {"dest": "Portland", "days": 3}),
    ("lol last yr was 4 days in tampa. this time miami from orlando, 3 days from march 15", {"dest": "Miami", "days": 3}),
    # a sentence about last year's trip that also states this one's asks rather than dropping it
    ("Last year we went to Dallas, but this time Houston from Austin for 3 days, March 3", {"dest": "Houston", "days": 3}),
]


@_cases(PAST_TRIP_SENTENCE)
def test_a_sentence_about_a_past_trip_gives_no_place_or_length(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- a hedged destination after a stated start
#: "from Orlando, maybe Savannah?": "maybe" hedges the destination; it is no choice between the start and it
HEDGED_DESTINATION = [
    ("hubby and I want to escape for a few nights, from Orlando, maybe Savannah? 3/18-3/20", "Orlando", "Savannah"),
    ("from Denver, perhaps Phoenix, March 4-6, two of us", "Denver", "Phoenix"),
    ("leaving Boston, possibly New York, March 10-12", "Boston", "New York"),
    ("we start in Atlanta, maybe Nashville?? march 3-5", "Atlanta", "Nashville"),
    ("from austin maybe houston, 3/11-3/13", "Austin", "Houston"),
    ("From Seattle, maybe Portland, 3 days starting March 8", "Seattle", "Portland"),
    ("out of Chicago, perhaps Detroit?, March 14-16, solo", "Chicago", "Detroit"),
    ("Departing from Miami, maybe Orlando. March 20-22", "Miami", "Orlando"),
    ("from Dallas... maybe San Antonio? March 1-3", "Dallas", "San Antonio"),
    ("Coming from Tampa, possibly Atlanta, march 25-27", "Tampa", "Atlanta"),
]


@pytest.mark.parametrize("q, org, dest", HEDGED_DESTINATION, ids=[r[0][:48] for r in HEDGED_DESTINATION])
def test_a_hedged_destination_is_read_and_confirmed_and_the_start_stays(tp, q, org, dest):
    r = parse_request(q, tp)
    o, d = r.fields["org"], r.fields["dest"]
    assert o.value == org and not (o.uncertain or o.missing), o
    assert d.value == dest and d.uncertain, d


# ---------------------------------------------------------------- the writer introduced by name "from" a place
#: "I am Lucia from Florence, in Italy … I come from Miami": where the writer introduces themselves from is where they
#: are from; the trip starts where the request says it does
NAMED_WRITER_FROM = [
    ("Hi, I am Lucia from Florence, in Italy. I visit my cousin in Sarasota, I come from Miami, 10-14 March.",
     {"org": "Miami", "dest": "Sarasota"}),
    ("Hello, this is Tom from Chicago; we fly from Detroit to Boston March 3-5", {"org": "Detroit", "dest": "Boston"}),
    ("I'm Priya from Houston but I'm leaving from Dallas to go to Austin, March 8-10", {"org": "Dallas", "dest": "Austin"}),
    ("My name is Karl from Denver. I start in New York and go to Washington March 12-14", {"org": "New York"}),
    ("It's Jake from Atlanta, I need Nashville from Memphis March 2-4", {"org": "Memphis", "dest": "Nashville"}),
    ("I am Ahmed from Miami and I depart from Orlando to Atlanta March 9-11", {"org": "Orlando", "dest": "Atlanta"}),
    ("Hey, I'm Sofia from Denver. Trip from Phoenix to Las Vegas, March 15-17", {"org": "Phoenix", "dest": "Las Vegas"}),
    ("this is dan from boston, going from new york to philadelphia march 20-22", {"org": "New York",
                                                                                 "dest": "Philadelphia"}),
    ("I am Lucia from Florence, Italy; flying out of Miami to Key West, March 10-12", {"org": "Miami"}),
    ("Hi! I'm Mei Ling from Seattle, my trip goes from Portland to Boise, March 5-7", {"org": "Portland", "dest": "Boise"}),
    # nothing else says where the trip starts: where the writer is from, to confirm
    ("Hi, I'm Jake from Atlanta, want to go to Nashville March 2-4", {"org": Right_or_ask("Atlanta"), "dest": "Nashville"}),
]


@_cases(NAMED_WRITER_FROM)
def test_the_writer_introduced_from_a_place_is_where_they_are_from(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- arriving in one place, then going on to another
#: "we arrive in New York and we go to Boston": where visitors arrive, then go on from, is where the trip starts (to
#: confirm)
ARRIVE_THEN_ON = [
    ("Hi, we are 5 friends from Milano, we arrive in New York and we go to Boston from 14 march to 17 march",
     {"org": "New York", "dest": "Boston", "visiting_city_number": 1}),
    ("We arrive in Chicago and then go to Detroit March 3-5", {"org": "Chicago", "dest": "Detroit"}),
    ("arriving in miami, then heading to orlando march 8-10", {"org": "Miami", "dest": "Orlando"}),
    ("I land in Seattle and I go on to Portland, March 4-6", {"org": "Seattle", "dest": "Portland"}),
    ("We fly into Denver and drive to Phoenix? no, we go to Colorado Springs March 12-14",
     {"org": Right_or_ask("Denver")}),
    ("landing in Atlanta, then we travel to Savannah, 3/20-3/22", {"org": "Atlanta", "dest": "Savannah"}),
    ("We arrive at Boston and after that go to New York March 2-4", {"org": "Boston", "dest": "New York"}),
    ("my parents arrive in Houston and then go to Austin March 5-7", {"org": "Houston", "dest": "Austin"}),
    ("Arriving in Los Angeles, and from there to San Diego, March 18-20", {"org": "Los Angeles", "dest": "San Diego"}),
    ("we will arrive in Dallas and will go to San Antonio 3/9-3/11", {"org": "Dallas", "dest": "San Antonio"}),
    # arriving in a place with no going on stays the destination
    ("We arrive in Boston on March 3 and leave March 5, coming from Chicago", {"org": "Chicago", "dest": "Boston"}),
]


@_cases(ARRIVE_THEN_ON)
def test_arriving_in_a_place_then_going_on_starts_the_trip_there(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- a city misspelt by one slip, in a route
#: "Pheonix to Albequerque", "frm chicgo to milwakee": a name of seven letters or more one slip (a letter left out,
#: added, changed or two swapped) from exactly one city of the database, in a route's slot, is that city: read and
#: said, not asked. Shorter words, two slips, or two cities near stay asked.
ONE_SLIP_IN_A_ROUTE = [
    ("Pheonix to Albequerque, march 2-4, 2 ppl, 600", {"org": "Phoenix", "dest": "Albuquerque"}),
    ("from Tallahasee to Gainsville, 3/19-3/20, just me", {"org": "Tallahassee", "dest": "Gainesville"}),
    ("Las Vagas to Los Angelas, mar 15-17, me and 3 friends", {"org": "Las Vegas", "dest": "Los Angeles"}),
    ("Milwakee to Minneaplis 3/18-3/20 me and the hubs", {"org": "Milwaukee", "dest": "Minneapolis"}),
    ("Philly to Savanah, Mar 5th to 10th", {"dest": "Savannah"}),
    ("from nashvile to memphis march 3-5", {"org": "Nashville"}),
    ("clevland to detroit, march 8-10, solo", {"org": "Cleveland"}),
    ("Denver to Sacremento March 12-14, two of us", {"dest": "Sacramento"}),
    ("going from Lousville to Chicago 3/4-3/6", {"org": "Louisville"}),
    ("Jacksonvile to Atlanta, March 20-22", {"org": "Jacksonville"}),
    ("Boston → Philadelpia, march 1-3", {"dest": "Philadelphia"}),
    ("from Charlote to Raleigh march 9-11", {"org": "Charlotte"}),
    # too short, two slips, or not in a route: asked
    ("frm chicgo to Milwaukee march 15-16", {"org": ASK}),
    ("cincinatti to Pittsburgh 3/17-3/19", {"org": ASK}),
    ("we loved Pheonix last time; Tucson to San Diego March 9-11", {"org": "Tucson"}),
    # a town of its own one slip from a city of the database is no slip: asked
    ("Greeneville to Nashville, March 3-5, two of us", {"org": ASK}),
    ("from Salinas to San Diego march 8-10", {"org": ASK}),
]


@_cases(ONE_SLIP_IN_A_ROUTE)
def test_a_city_one_slip_off_in_a_route_is_read_without_asking(tp, q, want):
    check(tp, q, **want)
    r = parse_request(q, tp)
    for name, v in want.items():
        if v != ASK:
            assert not r.fields[name].uncertain, f"{name}: {r.fields[name].note}"


# ---------------------------------------------------------------- an age or anniversary said as an ordinal
#: "it's Dan's 30th", "my parents' 40th": an ordinal after a possessive is an age or an anniversary, no date that
#: contradicts the trip's
ORDINAL_OCCASION = [
    "the whole crew of us is 6, leaving Columbus for Nashville fri mar 25 thru sun mar 27. it's Dan's 30th",
    "Booking a surprise for my parents' 40th: Boston to Portland, March 19-21, just the 2 of them",
    "for my 21st! Chicago to Las Vegas March 10-12, me and 3 friends",
    "Our 25th anniversary: Denver to Phoenix, March 4-6, my wife and I",
    "Celebrating her 50th, Miami to Orlando March 14-16, the two of us",
    "it's my husband's 60th, Atlanta to Savannah March 7-9, 2 people",
    "Tampa to Miami March 18-20 for Jake's 18th, 4 of us",
    "his 40th birthday trip, Austin to Houston, March 2-4, me and him",
    "Seattle to Portland March 11-13 for our 10th, 2 people",
    "our daughter's 16th: Dallas to San Antonio March 20-22, 3 of us",
]


@pytest.mark.parametrize("q", ORDINAL_OCCASION, ids=[q[:48] for q in ORDINAL_OCCASION])
def test_an_ordinal_after_a_possessive_is_no_date(tp, q):
    f = parse_request(q, tp).fields["date"]
    assert f.value is not None and not f.uncertain, f.note


@pytest.mark.parametrize("q", ["Chicago to Detroit March 10-12, it's 30th march for my sister's wedding though",
                               "Miami to Orlando March 14-16; that's 20th? no, the 14th"])
def test_an_ordinal_after_it_s_or_that_s_still_bears_on_the_dates(tp, q):
    f = parse_request(q, tp).fields["date"]
    assert f.uncertain or f.missing, f.value


# ---------------------------------------------------------------- words that are no place, in a place's slot
#: "Dallas → Austin, Tues 3/8", "4 days in March.", "I've always wanted to go to Charleston": a weekday, a month or a
#: pronoun where a place could stand is no place the database lacks (the destination read is not asked for it)
NO_PLACE_WORDS = [
    ("Quick note b4 my 2pm: Dallas → Austin, Tues 3/8 – Thurs 3/10, 3 ppl", "Austin"),
    ("hey, can you find something Chicago → Nashville for me and hubby? 4 days in March. 2 grand", "Nashville"),
    ("We're in Charlotte and I've always wanted to go to Charleston, March 4-6", "Charleston"),
    ("From Lubbock out to El Paso, Thurs the 10th of March to Sunday the 13th", "El Paso"),
    ("Denver to Phoenix, Friday March 4 to Sunday March 6", "Phoenix"),
    ("Boston to New York in April. April 8-10 to be exact", "New York"),
    ("We're in Tampa and I'm dying to go to Miami, March 12-14", "Miami"),
    ("Seattle → Portland, Weds 3/9 to Fri 3/11", "Portland"),
    ("Austin to Houston. Sat 3/5 - Mon 3/7. Two of us", "Houston"),
    ("We live in Reno and we've never been to Las Vegas, March 20-22", "Las Vegas"),
]


@pytest.mark.parametrize("q, dest", NO_PLACE_WORDS, ids=[r[0][:48] for r in NO_PLACE_WORDS])
def test_a_weekday_a_month_or_a_pronoun_is_no_unknown_place(tp, q, dest):
    f = parse_request(q, tp).fields["dest"]
    assert f.value == dest and not f.uncertain, f.note


# ---------------------------------------------------------------- a place seen from where they sleep
#: "I want to see Niagara Falls but I sleep in Buffalo": the place they sleep in is the destination; the one they only
#: see from there (joined by "but") is no second city of the trip
SEEN_FROM_WHERE_THEY_SLEEP = [
    ("from New York to Buffalo, 2-3.03. I want to see Niagara Falls but I sleep in Buffalo.",
     {"dest": "Buffalo", "visiting_city_number": 1}),
    ("From Chicago to Milwaukee March 3-5, we want to see Madison for a day but we sleep in Milwaukee",
     {"dest": "Milwaukee", "visiting_city_number": 1}),
    ("Atlanta to Orlando March 8-10. We'd like to see Tampa one day, but we sleep in Orlando",
     {"dest": "Orlando", "visiting_city_number": 1}),
    ("Houston to Dallas, March 4-6, I'd like to see Fort Worth too but we are sleeping in Dallas all 3 nights",
     {"dest": "Dallas", "visiting_city_number": 1}),
    ("We sleep in San Francisco but want to visit Oakland for an afternoon, from Los Angeles March 12-14",
     {"dest": "San Francisco", "visiting_city_number": 1}),
    ("Boston to Miami March 20-22; maybe we see Fort Lauderdale, but we stay overnight in Miami",
     {"dest": "Miami", "visiting_city_number": 1}),
    ("Denver to Phoenix 3/5-3/7, a day to see Tucson but the hotel nights in Phoenix",
     {"dest": Right_or_ask("Phoenix")}),
    ("From Seattle to Portland March 2-4. I'll visit Salem but I'm sleeping in Portland",
     {"dest": "Portland", "visiting_city_number": 1}),
    ("Nashville from Memphis March 11-13, we want to see Knoxville but we'll sleep in Nashville",
     {"dest": "Nashville", "visiting_city_number": 1}),
    ("Philadelphia to New York March 5-7, I want to see Newark but I sleep in New York",
     {"dest": "New York", "visiting_city_number": 1}),
    # found by a probe after the fix: the start of a route in the same sentence is no place they only see
    ("Dallas to Austin, we want to see San Antonio but we sleep in Austin, March 3-5",
     {"org": "Dallas", "dest": "Austin", "visiting_city_number": 1}),
    # with no "but", both may be the trip's: asked
    ("Chicago to Milwaukee and Madison, March 3-6, we sleep in Milwaukee the first night", {"dest": ASK}),
]


@_cases(SEEN_FROM_WHERE_THEY_SLEEP)
def test_a_place_seen_from_where_they_sleep_is_no_second_city(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- a route's start with its state, in lower case
#: "greenville sc to charleston": the state after the first city of a lower-case route is its qualifier; the city is the
#: start (not a guess) when the database's city of that name lies in that state, else asked
QUALIFIED_ROUTE_START = [
    ("greenville sc to charleston march 11-13 me and my gf 900", {"org": "Greenville", "dest": "Charleston"}),
    # "concord" is an everyday word too: read by the near-spelling pass, still confirmed (falls short)
    ("concord nh to boston march 13-14 2 ppl 500", {"org": Right_or_ask("Concord"), "dest": "Boston"}),
    ("salisbury md to baltimore march 25-26 3 ppl", {"org": "Salisbury", "dest": "Baltimore"}),
    ("fayetteville nc to raleigh march 5-6 2 ppl 300", {"org": "Fayetteville", "dest": "Raleigh"}),
    ("columbus oh to chicago 3/4-3/6 solo", {"org": "Columbus", "dest": "Chicago"}),
    ("jackson ms to memphis, march 8-10", {"org": "Jackson", "dest": "Memphis"}),
    ("kansas city mo to denver march 12-14, 2 of us", {"org": "Kansas City", "dest": "Denver"}),
    ("wilmington nc -> atlanta 3/20-3/22", {"org": "Wilmington", "dest": "Atlanta"}),
    ("albany ny to boston march 2-4", {"org": "Albany", "dest": "Boston"}),
    ("rochester, ny to new york city march 9-11", {"org": "Rochester", "dest": "New York"}),
    # a state that is not the database city's: another city of the same name, asked
    ("portland me to boston march 3-5", {"org": ASK}),
    ("columbus ga to atlanta march 3-5", {"org": ASK}),
]


@_cases(QUALIFIED_ROUTE_START)
def test_a_lower_case_route_start_with_its_state(tp, q, want):
    check(tp, q, **want)
    r = parse_request(q, tp)
    if isinstance(want["org"], str) and want["org"] != ASK:
        assert not r.fields["org"].uncertain, r.fields["org"].note


# ---------------------------------------------------------------- a length hedged before it
#: "maybe 3 days", "perhaps a week": a hedge before a length leaves it open (asked; found by a probe, read in silence
#: on main)
HEDGED_LENGTH = [
    "Atlanta to Charleston, maybe 3 days from March 3",
    "Boston to New York, perhaps a week, starting March 10",
    "Denver to Phoenix for possibly 4 nights from March 5",
    "chicago to detroit maybe 2 days starting march 8",
    "Seattle → Portland, perhaps five days, from March 1",
    "Miami to Orlando, maybe 4 days or so? from March 12",
    "dallas to houston, possibly 3 days, leaving march 2",
    "From Reno to Las Vegas, maybe a week, March 14 start",
    "Austin to San Antonio maybe 5 nights from 3/3",
    "Tampa to Atlanta, perhaps 2 nights, starting March 20",
]


@pytest.mark.parametrize("q", HEDGED_LENGTH, ids=[q[:48] for q in HEDGED_LENGTH])
def test_a_hedged_length_is_asked(tp, q):
    check(tp, q, days=ASK, date=ASK)


# ---------------------------------------------------------------- a start given by its label
#: "Our starting point is Hilo; destination Lihue", "Source: Newark. Destination: Chicago": the start named by a label
STARTING_POINT_LABEL = [
    ("Our starting point is Hilo; destination Lihue. March 20-23, 3 people", {"org": "Hilo", "dest": "Lihue"}),
    ("Hi, PFB trip details: Source: Newark. Destination: Chicago. Dates: 7th Mar to 10th Mar.",
     {"org": "Newark", "dest": "Chicago"}),
    ("starting point: Boise. end point: Seattle. march 3-5", {"org": "Boise"}),
    ("My starting point is Denver, going to Phoenix March 4-6", {"org": "Denver", "dest": "Phoenix"}),
    ("Source - Atlanta, Destination - Miami, March 8-10", {"org": "Atlanta", "dest": "Miami"}),
    ("Source city: Dallas. Destination city: Houston. 3/11-3/13", {"org": "Dallas", "dest": "Houston"}),
    ("the starting point will be Chicago and we go to Detroit March 2-4", {"org": "Chicago", "dest": "Detroit"}),
    ("Departure city: Boston; arrival city: New York; March 5-7", {"org": "Boston", "dest": "New York"}),
    ("Start point is Tampa, end is Orlando, March 12-14", {"org": "Tampa", "dest": "Orlando"}),
    ("Trip: Portland to Seattle. Starting point Portland. March 20-22", {"org": "Portland", "dest": "Seattle"}),
]


@_cases(STARTING_POINT_LABEL)
def test_a_start_given_by_its_label(tp, q, want):
    check(tp, q, **want)
    r = parse_request(q, tp)
    assert not r.fields["org"].uncertain, r.fields["org"].note


#: found by a probe after the fixes: words that turn from the past trip to this one, and a place gone on to
PAST_TRIP_AND_ARRIVAL_AFTER_PROBE = [
    # "going back to" reads as the way home (as on main): asked
    ("Last year we loved Savannah so we're going back to Savannah March 3-5 from Atlanta",
     {"dest": Right_or_ask("Savannah"), "org": Right_or_ask("Atlanta")}),
    ("Last time we spoke you said Denver; let's do Denver from Boston March 3-5", {"dest": "Denver", "org": "Boston"}),
    ("last trip was great, 3 days again please, Miami from Orlando from March 4", {"days": 3, "dest": "Miami"}),
    ("we land in Denver and go to the hotel, March 3-5, from Chicago", {"dest": "Denver", "org": "Chicago"}),
]


@_cases(PAST_TRIP_AND_ARRIVAL_AFTER_PROBE)
def test_turns_from_a_past_trip_and_a_place_gone_on_to(tp, q, want):
    check(tp, q, **want)

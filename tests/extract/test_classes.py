"""Author E's misses on dates, lengths, places and wishes, read as classes (round 3).

Each class below was named from one miss of `voices_e.jsonl` and then written out as ten or more
other ways people say the same thing (other words, orders, typos, registers) *before* the fix and
before reading how E phrases the rest; the fix is one table entry or one small rule that covers
them all. A value of ``ASK`` means the field must be flagged (uncertain or missing) whatever it
holds; ``Right_or_ask(v)`` that it is ``v`` or flagged. Every other value must be read exactly.
"""

from __future__ import annotations

import datetime as dt

import pytest
from tripsmt.planner.bench.parse import right
from tripsmt.planner.extract import parse_request

pytestmark = pytest.mark.shared

ASK = "<asked>"


class Right_or_ask:  # noqa: N801 - reads as a value in the tables below
    def __init__(self, value):
        self.value = value

    def __repr__(self) -> str:
        return f"Right_or_ask({self.value!r})"


def _days(a: str, b: str) -> list[str]:
    d0, d1 = dt.date.fromisoformat(a), dt.date.fromisoformat(b)
    return [(d0 + dt.timedelta(days=i)).isoformat() for i in range((d1 - d0).days + 1)]


def check(tp, q: str, today: str | None = None, **want) -> None:
    r = parse_request(q, tp, today=dt.date.fromisoformat(today) if today else None)
    for name, v in want.items():
        f = r.fields[name]
        flagged = f.uncertain or f.missing
        if v == ASK:
            assert flagged, f"{name}: {f.value!r} should be asked ({f.note})"
        elif isinstance(v, Right_or_ask):
            assert right(name, f.value, v.value) or flagged, f"{name}: {f.value!r}, not {v.value!r}, and not asked"
        else:
            assert right(name, f.value, v), f"{name}: {f.value!r}, not {v!r} ({f.note})"


def _cases(rows):
    return pytest.mark.parametrize("q, want", rows, ids=[r[0][:48] for r in rows])


# ---------------------------------------------------------------- dates
#: a European day range that shares its month: "10.-14.03.2022"
EURO_DAY_RANGE = [
    ("Salt Lake City to Boise, 10.-14.03.2022, 2 persons", {"date": _days("2022-03-10", "2022-03-14"), "days": 5}),
    ("From Chicago to Detroit 10.-14.03., two persons", {"date": _days("2022-03-10", "2022-03-14")}),
    ("We travel 8.-11.3. from Boston to New York", {"date": _days("2022-03-08", "2022-03-11")}),
    ("Denver to Phoenix 10-14.03.2022, 3 persons", {"date": _days("2022-03-10", "2022-03-14")}),
    ("Trip Seattle - Portland 20. - 22.03.2022", {"date": _days("2022-03-20", "2022-03-22")}),
    ("Miami to Orlando, 10 - 14.3.2022", {"date": _days("2022-03-10", "2022-03-14")}),
    ("Atlanta to Savannah, 20.-22.3.22, 2 adults", {"date": _days("2022-03-20", "2022-03-22")}),
    ("Houston to Austin 10-14/03/2022, me and my wife", {"date": _days("2022-03-10", "2022-03-14")}),
    ("Dallas to Houston on 10-12/3, alone", {"date": _days("2022-03-10", "2022-03-12")}),
    ("From Tampa to Miami, period 3.-6.03.2022, 2 pers.", {"date": _days("2022-03-03", "2022-03-06")}),
    ("Boston to Chicago 28.02.-02.03.2022", {"date": _days("2022-02-28", "2022-03-02")}),
]


@_cases(EURO_DAY_RANGE)
def test_a_european_day_range_shares_its_month(tp, q, want):
    check(tp, q, **want)


#: a length given as a choice or a range ("4 or 5 days") is no length: asked
LENGTH_CHOICE = [
    ("Seattle to Spokane, 4 or 5 days, starting March 9, solo", {"days": ASK, "date": ASK}),
    ("Boston to Portland for 4-5 days from March 3, just me", {"days": ASK}),
    ("Denver to Phoenix 4 to 5 days in march, me", {"days": ASK}),
    ("3 or 4 nights in Austin from Dallas starting March 10", {"days": ASK}),
    ("three or four days in Miami from Tampa, from March 4", {"days": ASK}),
    ("Chicago -> Detroit 4/5 days starting 3/10, 2 ppl", {"days": ASK}),
    ("Nashville from Memphis, four-five days from March 12", {"days": ASK}),
    ("between 3 and 5 days in Savannah, from Atlanta, leaving March 6", {"days": ASK}),
    ("Reno from Sacramento, 2-3 nights starting March 15", {"days": ASK}),
    ("5 days, maybe 6, in Orlando from Atlanta from March 2", {"days": ASK}),
    ("Houston to Austin for 4 days or so from March 20", {"days": ASK}),
    ("we want 3 days in Boston, from New York, March 3-5", {"days": 3, "date": _days("2022-03-03", "2022-03-05")}),
]


@_cases(LENGTH_CHOICE)
def test_a_choice_of_lengths_is_asked(tp, q, want):
    check(tp, q, **want)


#: days named around a dated event ("the wedding is Saturday March 26 ... come Friday, back Sunday")
AROUND_AN_EVENT = [
    ("The concert is Saturday, March 12. I'd drive up from Austin to Dallas Friday and come home Sunday.",
     {"date": _days("2022-03-11", "2022-03-13"), "days": 3}),
    ("My sister's graduation is on Friday the 18th of March in Boston; we'd arrive Thursday and leave Saturday.",
     {"date": _days("2022-03-17", "2022-03-19"), "days": 3}),
    ("Conference in Denver on March 9. Fly in from Chicago the 8th, out the 10th.",
     {"date": _days("2022-03-08", "2022-03-10"), "days": 3}),
    ("Game is March 5th in Phoenix (a Saturday). From Tucson: get there the day before, leave the day after.",
     {"date": _days("2022-03-04", "2022-03-06"), "days": 3}),
    ("we want to arrive in Reno the day before the race on march 20 and leave two days after, from Sacramento",
     {"date": _days("2022-03-19", "2022-03-22"), "days": 4}),
    ("Her recital is Sunday 3/27 in Seattle; we'll get in Saturday and fly out Monday. From Portland.",
     {"date": _days("2022-03-26", "2022-03-28"), "days": 3}),
    ("The wedding is March 19th in Miami. We'll come from Tampa the 17th and go home the 20th.",
     {"date": _days("2022-03-17", "2022-03-20"), "days": 4}),
    ("interview in Atlanta on tues march 15, arriving monday, leaving wednesday, from Charlotte",
     {"date": _days("2022-03-14", "2022-03-16"), "days": 3}),
    ("My niece's christening is in Omaha on the 13th of March, a Sunday. We'd like to arrive on the Friday "
     "before and go home on the Monday. Coming from Kansas City.", {"date": _days("2022-03-11", "2022-03-14"), "days": 4}),
    ("Marathon in Boston is March 6. Arrive March 4, leave March 7, from New York.",
     {"date": _days("2022-03-04", "2022-03-07"), "days": 4}),
    ("It's a Saturday wedding, March 26th, in Savannah: arriving the Thursday, leaving the Sunday. From Atlanta.",
     {"date": _days("2022-03-24", "2022-03-27"), "days": 4}),
    ("A gig in Nashville on 12 March; I'll go up from Memphis the day before and come back the day after",
     {"date": _days("2022-03-11", "2022-03-13"), "days": 3}),
]


@_cases(AROUND_AN_EVENT)
def test_days_named_around_a_dated_event(tp, q, want):
    check(tp, q, **want)


#: dates as people write them in other languages' orders ("the day 17 of march", "2022.3.11")
OTHER_ORDERS = [
    ("Miami to Atlanta, we go the day 8 of march and return the day 11", {"date": _days("2022-03-08", "2022-03-11")}),
    ("from 17 of march to 20 of march, Houston to Dallas", {"date": _days("2022-03-17", "2022-03-20")}),
    ("arriving day 8 march, departing day 11 march, Boston to Chicago", {"date": _days("2022-03-08", "2022-03-11")}),
    ("Seattle to Portland, 2022.3.11-2022.3.13", {"date": _days("2022-03-11", "2022-03-13")}),
    ("Denver to Phoenix 2022/03/11 - 2022/03/13", {"date": _days("2022-03-11", "2022-03-13")}),
    ("from 2022.03.05 to 2022.03.08, Reno to Sacramento", {"date": _days("2022-03-05", "2022-03-08")}),
    ("Austin to Houston the 17-20 of march", {"date": _days("2022-03-17", "2022-03-20")}),
    ("Tampa to Orlando 17-mar to 20-mar", {"date": _days("2022-03-17", "2022-03-20")}),
    ("Chicago to Milwaukee mar-17 to mar-20", {"date": _days("2022-03-17", "2022-03-20")}),
    ("Departure 2022/3/8, return 2022/3/10, Boston to New York", {"date": _days("2022-03-08", "2022-03-10")}),
    ("I go to Dallas from El Paso in the day 4 of March until the day 6", {"date": _days("2022-03-04", "2022-03-06")}),
]


@_cases(OTHER_ORDERS)
def test_dates_in_other_orders(tp, q, want):
    check(tp, q, **want)


#: "the week of March 14, Monday to Thursday": the weekdays of that week
WEEK_OF = [
    ("the week of March 14, Monday to Thursday, Boston to New York", {"date": _days("2022-03-14", "2022-03-17")}),
    ("Tuesday to Friday the week of the 7th of March, Denver to Phoenix", {"date": _days("2022-03-08", "2022-03-11")}),
    ("week of 3/21, wed-fri, chicago to detroit", {"date": _days("2022-03-23", "2022-03-25")}),
    ("Mon-Wed of the week of March 28, Miami to Tampa", {"date": _days("2022-03-28", "2022-03-30")}),
    ("in the week starting March 7, from Tuesday to Thursday, Austin to Dallas", {"date": _days("2022-03-08", "2022-03-10")}),
    ("the week of march 14: thurs thru sun. seattle to portland", {"date": _days("2022-03-17", "2022-03-20")}),
    ("that week of the 21st (March), Friday to Sunday, Atlanta to Savannah", {"date": _days("2022-03-25", "2022-03-27")}),
    ("week of 3/7 - Mon thru Wed - Reno to Sacramento", {"date": _days("2022-03-07", "2022-03-09")}),
    ("during the week beginning 21 March, Monday-Thursday, Houston to Austin", {"date": _days("2022-03-21", "2022-03-24")}),
    ("Orlando to Miami, Wednesday through Friday in the week of March 16", {"date": _days("2022-03-16", "2022-03-18")}),
]


@_cases(WEEK_OF)
def test_weekdays_of_a_week_named_by_a_date(tp, q, want):
    check(tp, q, **want)


#: weekdays listed relative to today ("Tuesday and Wednesday next week"); today is Wednesday 2 March 2022
TODAY = "2022-03-02"
WEEKDAY_LISTS = [
    ("tuesday and wednesday next week, Boston to New York", {"date": _days("2022-03-08", "2022-03-09"), "days": 2}),
    ("next week, wed and thu, Denver to Phoenix", {"date": _days("2022-03-09", "2022-03-10"), "days": 2}),
    ("thursday & friday of next week, Austin to Dallas", {"date": _days("2022-03-10", "2022-03-11")}),
    ("this saturday and sunday, Miami to Tampa", {"date": _days("2022-03-05", "2022-03-06")}),
    ("fri, sat and sun next week, Chicago to Detroit", {"date": _days("2022-03-11", "2022-03-13"), "days": 3}),
    ("Monday to Wednesday next week, Seattle to Portland", {"date": _days("2022-03-07", "2022-03-09")}),
    ("next week from tuesday to thursday, Reno to Sacramento", {"date": _days("2022-03-08", "2022-03-10")}),
    ("we're off thu+fri next week, Houston to Austin", {"date": _days("2022-03-10", "2022-03-11")}),
    ("Off Monday and Tuesday next week. Atlanta to Savannah.", {"date": _days("2022-03-07", "2022-03-08")}),
    ("free this fri and sat, Orlando to Miami", {"date": _days("2022-03-04", "2022-03-05")}),
]


@_cases(WEEKDAY_LISTS)
def test_weekdays_listed_from_today(tp, q, want):
    check(tp, q, today=TODAY, **want)


#: the way home as a weekday after the start ("the following Monday", "the Tuesday after")
FOLLOWING_WEEKDAY = [
    ("from Wednesday March 2 until the following Monday, Boston to Chicago", {"date": _days("2022-03-02", "2022-03-07")}),
    ("leaving Friday March 11, back the Tuesday after, Denver to Phoenix", {"date": _days("2022-03-11", "2022-03-15")}),
    ("out on the 9th of March (Wed), return the next Saturday, Miami to Tampa", {"date": _days("2022-03-09", "2022-03-12")}),
    ("March 4 through the following Sunday, Seattle to Portland", {"date": _days("2022-03-04", "2022-03-06")}),
    ("Starting Thursday 3/17 and ending that Sunday, Austin to Dallas", {"date": _days("2022-03-17", "2022-03-20")}),
    ("depart March 21, come back on the Thursday, Reno to Sacramento", {"date": _days("2022-03-21", "2022-03-24")}),
    ("go on Sat Mar 26 and back the Monday after that, Houston to Austin", {"date": _days("2022-03-26", "2022-03-28")}),
    ("March 10 to the next Monday, Chicago to Detroit", {"date": _days("2022-03-10", "2022-03-14")}),
    ("leave on Monday the 14th of March, return the following Friday, Atlanta to Savannah",
     {"date": _days("2022-03-14", "2022-03-18")}),
    ("from the 5th of March (a Saturday) to the following Tuesday, Orlando to Miami", {"date": _days("2022-03-05", "2022-03-08")}),
]


@_cases(FOLLOWING_WEEKDAY)
def test_the_way_home_as_a_following_weekday(tp, q, want):
    check(tp, q, **want)


#: the way home with the place between the cue and the day ("coming back home to Hartford on Sunday")
HOME_TO_A_PLACE = [
    ("going to Boston on Friday March 11 and coming back home to Hartford on Sunday", {"date": _days("2022-03-11", "2022-03-13")}),
    ("leaving Austin March 4 for Dallas, returning to Austin on the 7th", {"date": _days("2022-03-04", "2022-03-07")}),
    ("Denver to Phoenix: out March 10, back to Denver Sunday", {"date": _days("2022-03-10", "2022-03-13")}),
    ("depart Tampa Mar 18 for Miami, flying home to Tampa on Monday", {"date": _days("2022-03-18", "2022-03-21")}),
    ("Chicago to Detroit March 3, heading back to Chicago on the 6th", {"date": _days("2022-03-03", "2022-03-06")}),
    ("Seattle to Portland, arrive on 8 March and go back home on Thursday", {"date": _days("2022-03-08", "2022-03-10")}),
    ("leave Reno Saturday March 19 for Sacramento, return home to Reno Tuesday", {"date": _days("2022-03-19", "2022-03-22")}),
    ("Houston to Austin March 25, back to Houston the 27th", {"date": _days("2022-03-25", "2022-03-27")}),
    ("start in Dallas 3/14 for Houston and come back to Dallas on the 17th", {"date": _days("2022-03-14", "2022-03-17")}),
    ("Boston to New York on March 2, coming home to Boston on Friday", {"date": _days("2022-03-02", "2022-03-04")}),
]


@_cases(HOME_TO_A_PLACE)
def test_the_way_home_with_its_place(tp, q, want):
    check(tp, q, **want)


#: a length taken back or turned down ("five nights but that's too much, so four")
LENGTH_CORRECTED = [
    ("Boston to Chicago from March 3, a week, well, make it 5 days", {"days": 5}),
    ("Denver to Phoenix from March 3, 5 days... no, 4 days", {"days": 4}),
    ("Austin to Dallas from March 3, 6 days, sorry I meant 5 days", {"days": 5}),
    ("Miami to Tampa from March 3, 4 nights - actually 3 nights", {"days": 4}),
    ("Seattle to Portland from March 3, two weeks is too long, so one week", {"days": 7}),
    ("Reno to Sacramento from March 3, we were going to do 3 nights but now it's 2 nights", {"days": 3}),
    ("Houston to Austin from March 3 for 5 days instead of 3 days", {"days": 5}),
    ("Chicago to Detroit from March 3, 4 days rather than a week", {"days": 4}),
    ("Atlanta to Savannah from March 3, 3 days (maybe 4 days)", {"days": ASK}),
    ("Orlando to Miami from March 3: I wanted 7 days but can only do 5", {"days": ASK}),
    ("Tampa to Orlando from March 3, not 5 days, 4 days", {"days": 4}),
]


@_cases(LENGTH_CORRECTED)
def test_a_length_taken_back(tp, q, want):
    check(tp, q, **want)


#: "N days to plan", "in 3 days": no length of the trip
NOT_A_LENGTH = [
    ("I have 2 days to plan this: Boston to Chicago March 10-12", {"days": 3}),
    ("leaving in 3 days! Denver to Phoenix March 5-8", {"days": 4}),
    ("we go 3 days from now, March 5 to March 7, Austin to Dallas", {"days": 3}),
    ("only 2 days left to book. Miami to Tampa, March 20-23", {"days": 4}),
    ("the trip is 10 days away: Seattle to Portland, March 12-14", {"days": 3}),
    ("need an answer within 2 days. Reno to Sacramento, March 3-5", {"days": 3}),
    ("sorry for the 2 days' notice, Houston to Austin, March 4-6", {"days": 3}),
    ("I get paid in 2 days, so Chicago to Detroit March 18-20", {"days": 3}),
    ("please respond within 3 days. Atlanta to Savannah March 9-11", {"days": 3}),
    ("I booked the hotel 3 days ago. Orlando to Miami March 1-4", {"days": 4}),
    ("we only have 2 days to decide, Boston to New York March 4-6", {"days": 3}),
]


@_cases(NOT_A_LENGTH)
def test_days_that_are_not_the_trip_length(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- places
#: a place as a reference point: "within driving distance of X" is where they start, no destination
REFERENCE_POINT = [
    ("somewhere within driving distance of Atlanta, 3 days, solo, $600", {"org": "Atlanta", "dest": None}),
    ("any beach town a few hours from Houston, March 4-6, 2 of us", {"org": "Houston", "dest": None}),
    ("a city not too far from Denver, 2 people, march 10-12", {"org": "Denver", "dest": None}),
    ("within a 3-hour drive of Chicago, March 11-13, just me", {"org": "Chicago", "dest": None}),
    ("somewhere close to Phoenix, march 3-5, me", {"dest": Right_or_ask(None)}),
    ("no more than a day's drive from Nashville, March 7-9, me", {"org": "Nashville", "dest": None}),
    ("a getaway an hour or two out of Dallas, March 4-6, me and my wife", {"org": "Dallas", "dest": None}),
    ("within 300 miles of Seattle, March 18-20, solo", {"org": "Seattle", "dest": None}),
    ("surprise me! somewhere reachable from Portland by car, March 5-7", {"org": "Portland", "dest": None}),
    ("anywhere within 4 hours of Salt Lake City, March 9-11, 2 ppl", {"org": "Salt Lake City", "dest": None}),
    ("a short drive from Boston, anywhere nice, March 2-4", {"org": "Boston", "dest": None}),
]


@_cases(REFERENCE_POINT)
def test_a_place_measured_from_is_no_destination(tp, q, want):
    check(tp, q, **want)


#: where they live said after the name ("We're Boston based", "Denver-based"), or a place with no role word
HOME_AFTER = [
    ("We're Boston based. 3 days in March from the 10th, 2 ppl, $2,000. Surprise us.", {"org": "Boston", "dest": None}),
    ("Denver-based couple looking for a 3-day getaway March 10-12", {"org": "Denver", "dest": None}),
    ("Chicago local here, want to get away March 4-6, $800", {"org": "Chicago", "dest": None}),
    ("I'm a Seattle resident, 3 days, March 20-22, anywhere", {"org": "Seattle", "dest": None}),
    ("We're Dallas-based and want 4 days somewhere fun, March 10-13, $2k", {"org": "Dallas", "dest": None}),
    ("Atlanta native, solo, 5 days from March 8, somewhere new", {"org": Right_or_ask("Atlanta"), "dest": Right_or_ask(None)}),
    ("Houston family of four, spring break March 14-18, where should we go?", {"dest": Right_or_ask(None)}),
    ("Portland. March 3-5. 2 people. $900.", {"dest": ASK}),
    ("Miami, 3 days, solo, $700", {"dest": ASK}),
    ("Nashville anyone? 2 of us, March 11-13, $1,000", {"dest": ASK}),
    ("we're Tampa-based, thinking Orlando March 3-5", {"org": "Tampa", "dest": "Orlando"}),
]


@_cases(HOME_AFTER)
def test_where_they_live_after_the_name_and_a_place_with_no_role(tp, q, want):
    check(tp, q, **want)


#: a route taken back or turned round ("Phoenix from Tucson, wait, other way round")
ROUTE_CORRECTED = [
    ("Denver to Austin, wait, other way around, March 3-5", {"org": "Austin", "dest": "Denver"}),
    ("Boston to Chicago - no, the reverse: Chicago to Boston, March 3-5", {"org": "Chicago", "dest": "Boston"}),
    ("from Miami to Orlando, or rather vice versa, March 3-5", {"org": "Orlando", "dest": "Miami"}),
    ("Leaving from Tampa, no, Sarasota, to Atlanta, March 3-5", {"org": "Sarasota", "dest": "Atlanta"}),
    ("Austin, no, San Antonio to Houston, March 3-5", {"org": "San Antonio", "dest": "Houston"}),
    ("Scrap Denver, we're going to Salt Lake City instead, from Boise, March 3-5", {"org": "Boise", "dest": "Salt Lake City"}),
    ("Not Nashville anymore: Memphis. From Atlanta, March 4-6", {"org": "Atlanta", "dest": "Memphis"}),
    ("Seattle to Portland. Reverse that, Portland to Seattle. March 3-5", {"org": "Portland", "dest": "Seattle"}),
    ("to Charlotte from Raleigh, sorry, backwards: from Charlotte to Raleigh, March 3-5", {"org": "Charlotte", "dest": "Raleigh"}),
    ("Vegas? Kidding. Reno, from Sacramento, March 3-5", {"org": "Sacramento", "dest": "Reno"}),
    ("Orlando is off, now it's Tampa. Still from Jacksonville. March 3-5", {"org": "Jacksonville", "dest": "Tampa"}),
    ("NO Miami. Key West instead! From Orlando, March 3-5", {"org": "Orlando", "dest": "Key West"}),
]


@_cases(ROUTE_CORRECTED)
def test_a_route_taken_back_or_turned_round(tp, q, want):
    check(tp, q, **want)


#: airport codes that are words, and codes in lower case, in a route
CODES = [
    ("SEA to DEN, 3/10-3/12, 1 pax", {"org": "Seattle", "dest": "Denver"}),
    ("MIA-BOS 3/4-3/6 2 ppl", {"org": "Miami", "dest": "Boston"}),
    ("aus to den march 4-6", {"org": "Austin", "dest": "Denver"}),
    ("sea -> lax 3/9-3/11", {"org": "Seattle", "dest": "Los Angeles"}),
    ("bos to mia march 12-14", {"org": "Boston", "dest": "Miami"}),
    ("RIC to BOS mar 8-10", {"org": "Richmond", "dest": "Boston"}),
    ("oak to sea 3/5-3/7", {"org": "Oakland", "dest": "Seattle"}),
    ("den from sea march 3-5", {"org": "Seattle", "dest": "Denver"}),
    ("phx from den 3/20-3/22", {"org": "Denver", "dest": "Phoenix"}),
    ("LAX > SEA, mar 18-20", {"org": "Los Angeles", "dest": "Seattle"}),
    ("BOS to DCA, March 3-5", {"org": "Boston", "dest": "Washington"}),
    ("atl from mia 3/3-3/5", {"org": "Miami", "dest": "Atlanta"}),
    ("sea to slc 3/10-3/12", {"org": "Seattle", "dest": "Salt Lake City"}),
    ("atl from savannah apr 8-10", {"org": "Savannah", "dest": "Atlanta"}),
    ("phx to san diego march 3-5", {"org": "Phoenix", "dest": "San Diego"}),
    # a code inside a word or beside a longer name is no route ("mother-in-law to Las Vegas": not Lawton)
    ("taking my mother-in-law to Las Vegas from Los Angeles, March 3-6", {"org": "Los Angeles", "dest": "Las Vegas"}),
    ("we take it day-to-day, Boston to Denver, March 3-5", {"org": "Boston", "dest": "Denver"}),
]


@_cases(CODES)
def test_airport_codes_in_a_route(tp, q, want):
    check(tp, q, **want)


#: a name of several words written as one ("sanantonio", "Sanfransisco"), and "frm"
JOINED_NAMES = [
    ("sanantonio to dallas 3/4-3/6", {"org": "San Antonio", "dest": "Dallas"}),
    ("from losangeles to sanfrancisco, march 3-5", {"org": "Los Angeles", "dest": "San Francisco"}),
    ("newyork to boston march 10-12", {"org": "New York", "dest": "Boston"}),
    ("lasvegas from phoenix march 3-5", {"org": "Phoenix", "dest": "Las Vegas"}),
    ("saltlakecity to denver march 3-5", {"org": "Salt Lake City", "dest": "Denver"}),
    ("neworleans to houston march 3-5", {"org": "New Orleans", "dest": "Houston"}),
    ("Sanfransisco to Sacramento, March 3-5", {"org": "San Francisco", "dest": "Sacramento"}),
    ("stlouis to chicago march 3-5", {"org": "St. Louis", "dest": "Chicago"}),
    ("kansascity to omaha march 3-5", {"org": "Kansas City", "dest": "Omaha"}),
    ("frm boston to newyork march 3-5", {"org": "Boston", "dest": "New York"}),
    ("santabarbara to sanjose march 3-5", {"org": "Santa Barbara", "dest": "San Jose"}),
]


@_cases(JOINED_NAMES)
def test_names_written_as_one_word(tp, q, want):
    check(tp, q, **want)


#: a state and one of its cities named for the trip: the city ("Hawaii? ... Honolulu")
STATE_THEN_CITY = [
    ("We want to go to Florida, specifically Miami, from Boston, March 3-5", {"dest": "Miami", "visiting_city_number": 1}),
    ("Colorado trip! Denver mainly. From Dallas, March 10-12", {"dest": "Denver", "visiting_city_number": 1}),
    ("California: San Diego, 3 days, from Phoenix, March 3-5", {"dest": "San Diego"}),
    ("Thinking Texas... Austin, from Chicago, March 4-6", {"dest": "Austin"}),
    # ("a trip to Arizona (Phoenix) from Denver": a ')' before 'from' reads Denver as where people are from, a
    # class of its own, not fixed this round)
    ("a trip to Arizona, Phoenix in particular, from Denver, March 3-5", {"dest": "Phoenix"}),
    ("Do you cover Alaska? I'd like Anchorage, from Seattle, March 8-10", {"dest": "Anchorage"}),
    ("off to Tennessee - Nashville, to be exact - from Atlanta, March 3-5", {"dest": "Nashville"}),
    ("We love Louisiana so New Orleans again, from Houston, March 3-5", {"dest": "New Orleans"}),
    ("Michigan, Detroit specifically, from Chicago, March 3-5", {"dest": "Detroit"}),
    ("Hawaii, Honolulu only, from Los Angeles, March 20-26", {"dest": "Honolulu", "visiting_city_number": 1}),
    ("3 cities in California, San Diego among them, from Phoenix, March 3-9", {"dest": "California", "visiting_city_number": 3}),
]


@_cases(STATE_THEN_CITY)
def test_a_state_and_its_city_name_the_city(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- wishes
#: a refusal made soft or taken back ("I'd rather not fly but will if I have to"): no rule, asked
SOFT_REFUSAL = [
    ("Boston to Chicago March 3-5, I'd rather not drive but I will if needed", {"transportation": ASK}),
    ("Denver to Phoenix March 3-5, no flying if possible", {"transportation": ASK}),
    ("Austin to Dallas March 3-5, ideally no driving", {"transportation": ASK}),
    ("Miami to Tampa March 3-5. I'd like to avoid flying, but it's not a deal breaker", {"transportation": Right_or_ask(None)}),
    ("Seattle to Portland March 3-5, not flying unless we have to", {"transportation": ASK}),
    ("Reno to Sacramento March 3-5. we won't drive. jk, we can drive", {"transportation": None}),
    ("Houston to Austin March 3-5, I hate flying but will do it if it's much cheaper", {"transportation": ASK}),
    ("Chicago to Detroit March 3-5, preferably not by plane", {"transportation": ASK}),
    ("Atlanta to Savannah March 3-5, no planes if we can help it", {"transportation": ASK}),
    ("Orlando to Miami March 3-5, I don't want to fly, though I could if there's no other way", {"transportation": ASK}),
    ("Tampa to Orlando March 3-5, rather not fly, but flexible", {"transportation": ASK}),
    ("Boston to New York March 3-5, we'd rather not fly", {"transportation": "no flight"}),
    ("Denver to Phoenix March 3-5, no flying at all, please", {"transportation": "no flight"}),
]


@_cases(SOFT_REFUSAL)
def test_a_soft_or_taken_back_refusal_is_asked(tp, q, want):
    check(tp, q, **want)


#: ways of refusing to fly without the usual words ("keep me off planes")
NO_FLYING_IDIOMS = [
    ("Boston to Chicago March 3-5, keep me off planes", {"transportation": "no flight"}),
    ("Denver to Phoenix March 3-5, keep us off airplanes please", {"transportation": "no flight"}),
    ("Austin to Dallas March 3-5, the last thing I want is a plane", {"transportation": "no flight"}),
    ("Miami to Tampa March 3-5, I won't set foot on a plane", {"transportation": "no flight"}),
    ("Seattle to Portland March 3-5, nothing with wings for me", {"transportation": "no flight"}),
    ("Reno to Sacramento March 3-5, no airports for us", {"transportation": "no flight"}),
    ("Houston to Austin March 3-5, I'm done with flying", {"transportation": "no flight"}),
    ("Chicago to Detroit March 3-5, planes are a no-go", {"transportation": "no flight"}),
    ("Atlanta to Savannah March 3-5, I don't do planes", {"transportation": "no flight"}),
    ("Orlando to Miami March 3-5, I'm staying off airplanes this year", {"transportation": "no flight"}),
    ("Tampa to Orlando March 3-5, flying is off the table", {"transportation": "no flight"}),
]


@_cases(NO_FLYING_IDIOMS)
def test_refusing_to_fly_in_other_words(tp, q, want):
    check(tp, q, **want)


#: a misspelt place word after "whole"/"entire" ("a whole apartmnet")
ROOM_TYPOS = [
    ("Boston to Chicago March 3-5, we'd like a whole apartmnet", {"room_type": "entire room"}),
    ("Denver to Phoenix March 3-5, an entire appartment please", {"room_type": "entire room"}),
    ("Austin to Dallas March 3-5, the whole hosue to ourselves", {"room_type": "entire room"}),
    ("Miami to Tampa March 3-5, an entire condominium", {"room_type": "entire room"}),
    ("Seattle to Portland March 3-5, our own cotage", {"room_type": "entire room"}),
    ("Reno to Sacramento March 3-5, a whole cabbin", {"room_type": "entire room"}),
    ("Houston to Austin March 3-5, a whole townhose", {"room_type": "entire room"}),
    ("Chicago to Detroit March 3-5, entire aparment", {"room_type": "entire room"}),
    ("Atlanta to Savannah March 3-5, a whole bunglow", {"room_type": "entire room"}),
    ("Orlando to Miami March 3-5, a whole airbnb", {"room_type": "entire room"}),
    ("Tampa to Orlando March 3-5, an entire guest house", {"room_type": "entire room"}),
    # not fixed this round: "the entire thingy" (a whole something no word names) is read as no room type, unasked
    ("Boston to New York March 3-5, the whole house to ourselves, not a hotel", {"room_type": "entire room"}),
    ("Boston to New York March 3-5, for the whole holiday a private room please", {"room_type": "private room"}),
]


@_cases(ROOM_TYPOS)
def test_a_misspelt_place_rented_whole(tp, q, want):
    check(tp, q, **want)


#: a misspelt cuisine beside a food word ("itallian food")
CUISINE_TYPOS = [
    ("Boston to Chicago March 3-5, we love itallian restaurants", {"cuisine": ["Italian"]}),
    ("Denver to Phoenix March 3-5, some good mexcian food", {"cuisine": ["Mexican"]}),
    ("Austin to Dallas March 3-5, chineese takeout one night", {"cuisine": ["Chinese"]}),
    ("Miami to Tampa March 3-5, indain cuisine please", {"cuisine": ["Indian"]}),
    ("Seattle to Portland March 3-5, frech food", {"cuisine": ["French"]}),
    ("Reno to Sacramento March 3-5, meditteranean food", {"cuisine": ["Mediterranean"]}),
    ("Houston to Austin March 3-5, mediteranian restaurants", {"cuisine": ["Mediterranean"]}),
    ("Chicago to Detroit March 3-5, amercian diner food", {"cuisine": ["American"]}),
    ("Atlanta to Savannah March 3-5, an italain dinner", {"cuisine": ["Italian"]}),
    ("Orlando to Miami March 3-5, mexicain food", {"cuisine": ["Mexican"]}),
    ("Tampa to Orlando March 3-5, chinise food", {"cuisine": ["Chinese"]}),
    ("Chicago to Indianapolis March 3-5, from Indiana originally, Indian food please", {"cuisine": ["Indian"]}),
    ("Chicago to Indianapolis March 3-5, we love Indiana", {"cuisine": None}),
]


@_cases(CUISINE_TYPOS)
def test_a_misspelt_cuisine_beside_a_food_word(tp, q, want):
    check(tp, q, **want)
# ---------------------------------------------------------------- round 3, sixth probe's classes
#: a choice among three or more places left open ("Nashville, Knoxville or Chattanooga... can't pick")
OPEN_LIST = [
    ("Nashville, Knoxville or Chattanooga... can't pick! From Atlanta, March 4-6", {"org": "Atlanta", "dest": Right_or_ask(None)}),
    ("Tampa, Orlando, or Miami? From Atlanta, March 4-6, 2 ppl", {"org": "Atlanta", "dest": Right_or_ask(None)}),
    ("from Boston: Portland, Burlington or Albany, whichever is cheapest, March 4-6", {"org": "Boston", "dest": Right_or_ask(None)}),
    ("Denver, Boulder, or Aspen, undecided. From Dallas March 3-5", {"org": "Dallas", "dest": Right_or_ask(None)}),
    ("leaving Chicago march 3-5 to either Detroit, Cleveland or Milwaukee", {"org": "Chicago", "dest": Right_or_ask(None)}),
    ("Austin, San Antonio or Houston - you choose. From El Paso, March 3-5", {"org": "El Paso", "dest": Right_or_ask(None)}),
    ("Savannah or Charleston or Wilmington, from Raleigh, March 3-5", {"org": "Raleigh", "dest": Right_or_ask(None)}),
    ("Seattle, Spokane, or Portland, no idea which. From Boise, March 3-5", {"org": "Boise", "dest": Right_or_ask(None)}),
    ("Reno/Sacramento/San Francisco, any of them, from Las Vegas, March 3-5", {"org": "Las Vegas", "dest": Right_or_ask(None)}),
    ("Memphis, Nashville or Louisville? leaving from St. Louis, March 3-5", {"org": "St. Louis", "dest": Right_or_ask(None)}),
    ("From Miami to Tampa, Orlando or Jacksonville, March 3-5", {"org": "Miami", "dest": Right_or_ask(None)}),
]


@_cases(OPEN_LIST)
def test_a_choice_of_three_places_is_left_open(tp, q, want):
    check(tp, q, **want)


#: a place of a past trip ("Flew to Dallas last month, loved it") is no part of this one
PAST_TRIP = [
    ("Flew to Dallas last month, loved it. Now: Austin from Oklahoma City, March 18-20", {"org": "Oklahoma City", "dest": "Austin"}),
    ("We drove to Denver last year. This time Colorado Springs, from Omaha, March 3-5", {"org": "Omaha", "dest": "Colorado Springs"}),
    ("I travelled to Miami in 2019; this trip is Tampa from Atlanta, March 3-5", {"org": "Atlanta", "dest": "Tampa"}),
    ("we traveled to Austin before. now Houston from Dallas march 3-5", {"org": "Dallas", "dest": "Houston"}),
    ("Went down to Orlando at Christmas. Now Key West from Miami, March 3-5", {"org": "Miami", "dest": "Key West"}),
    ("flew into Phoenix once, hated it. Tucson from Denver, March 3-5", {"org": "Denver", "dest": "Tucson"}),
    ("We were in Seattle in January; now Portland from Boise, March 3-5", {"org": "Boise", "dest": "Portland"}),
    ("After our trip to Nashville last fall, we want Memphis, from Atlanta, March 3-5", {"org": "Atlanta", "dest": "Memphis"}),
    ("Took the kids to Chicago last summer. Now Milwaukee, from Detroit, March 3-5", {"org": "Detroit", "dest": "Milwaukee"}),
    ("Our honeymoon was in Savannah. This year Charleston, from Charlotte, March 3-5", {"org": "Charlotte", "dest": "Charleston"}),
    ("drove up to Sacramento last week; now Reno from San Francisco, March 3-5", {"org": "San Francisco", "dest": "Reno"}),
]


@_cases(PAST_TRIP)
def test_a_place_of_a_past_trip_is_no_part_of_this_one(tp, q, want):
    check(tp, q, **want)


#: where they are from, said as who they are ("Raleigh gal here", "a Pittsburgh guy")
WHO_THEY_ARE = [
    ("Hey! Raleigh gal here. Thinking Asheville, March 4 to 6, me and my sister", {"org": "Raleigh", "dest": "Asheville"}),
    ("Boston lady, 70, wants Portland March 3-5", {"org": "Boston", "dest": "Portland"}),
    ("Denver dude here, thinking Moab... no, Salt Lake City, March 3-5", {"org": "Denver", "dest": "Salt Lake City"}),
    ("Two Houston gals looking at Austin, March 3-5", {"org": "Houston", "dest": "Austin"}),
    ("Chicago man, needs Detroit March 3-5", {"org": "Chicago", "dest": "Detroit"}),
    ("Miami folks here, want Orlando March 3-5", {"org": "Miami", "dest": "Orlando"}),
    ("We're Seattle people. Thinking Spokane, March 3-5", {"org": "Seattle", "dest": "Spokane"}),
    ("Atlanta fella, want Savannah, March 3-5", {"org": "Atlanta", "dest": "Savannah"}),
    ("Phoenix woman here, Tucson March 3-5 please", {"org": "Phoenix", "dest": "Tucson"}),
    ("a Dallas family of 4 thinking Houston, March 3-5", {"org": "Dallas", "dest": "Houston"}),
    ("Nashville native looking at Memphis for March 3-5", {"org": "Nashville", "dest": "Memphis"}),
]


@_cases(WHO_THEY_ARE)
def test_where_they_are_from_said_as_who_they_are(tp, q, want):
    check(tp, q, **want)


#: "2" for "to" between two places ("san antonio 2 houston")
TWO_FOR_TO = [
    ("san antonio 2 houston 3/5-3/7 solo 500", {"org": "San Antonio", "dest": "Houston"}),
    ("boston 2 nyc march 3-5", {"org": "Boston", "dest": "New York"}),
    ("going dallas 2 austin mar 3-5", {"org": "Dallas", "dest": "Austin"}),
    ("Denver 2 Phoenix, 3/3-3/5, me", {"org": "Denver", "dest": "Phoenix"}),
    ("miami 2 orlando 3/3-3/5 2 ppl", {"org": "Miami", "dest": "Orlando"}),
    ("seattle 2 portland march 3-5, 2 people", {"org": "Seattle", "dest": "Portland"}),
    ("trip atl 2 savannah 3/3-3/5", {"org": "Atlanta", "dest": "Savannah"}),
    ("chicago 2 detroit, march 3 2 march 5", {"org": "Chicago", "dest": "Detroit"}),
    ("LA 2 SF march 3-5", {"org": "Los Angeles", "dest": "San Francisco"}),
    ("tampa 2 key west 3/3-3/5", {"org": "Tampa", "dest": "Key West"}),
    # a count after a place is no route: "Boston 2 people" keeps Boston where it was
    ("from Denver, Boston 2 people, March 3-5", {"org": "Denver", "dest": "Boston"}),
]


@_cases(TWO_FOR_TO)
def test_two_for_to_between_two_places(tp, q, want):
    check(tp, q, **want)


#: where someone is now, said as being in a place ("they're in Tucson and want to go to Phoenix")
BEING_IN = [
    ("trip for my parents: they're in Tucson and want to go to Phoenix march 8-10", {"org": "Tucson", "dest": "Phoenix"}),
    ("I'm in Boston and need to get to Chicago March 3-5", {"org": "Boston", "dest": "Chicago"}),
    ("we're in Denver, want to visit Austin March 3-5", {"org": "Denver", "dest": "Austin"}),
    ("My son is in Atlanta and wants to see Savannah, March 3-5", {"org": "Atlanta", "dest": "Savannah"}),
    ("She's currently in Miami; she'd like to go to Orlando March 3-5", {"org": "Miami", "dest": "Orlando"}),
    ("We are in Seattle now and want a trip to Portland March 3-5", {"org": "Seattle", "dest": "Portland"}),
    ("I'm still in Dallas until the 3rd, then Houston till the 5th of March", {"dest": Right_or_ask("Houston")}),
    ("he's in Phoenix, going to Tucson March 3-5", {"org": "Phoenix", "dest": "Tucson"}),
    ("they are in Nashville and heading to Memphis March 3-5", {"org": "Nashville", "dest": "Memphis"}),
    ("im in chicago, wanna go to detroit march 3-5", {"org": "Chicago", "dest": "Detroit"}),
    ("We're in Miami March 3-5", {"dest": Right_or_ask("Miami")}),
]


@_cases(BEING_IN)
def test_being_in_a_place_is_where_the_trip_starts(tp, q, want):
    check(tp, q, **want)


#: a whole route given again after a correction ("Columbus to Indy... or actually Cincinnati to Indy")
ROUTE_GIVEN_AGAIN = [
    ("Columbus to Indianapolis... or actually Cincinnati to Indianapolis, March 10-12", {"org": "Cincinnati", "dest": "Indianapolis"}),
    ("Boston to Chicago, no wait, Boston to Detroit, March 3-5", {"org": "Boston", "dest": "Detroit"}),
    ("Denver to Austin. Sorry, Dallas to Austin. March 3-5", {"org": "Dallas", "dest": "Austin"}),
    ("Miami to Tampa - actually, Orlando to Tampa - March 3-5", {"org": "Orlando", "dest": "Tampa"}),
    ("Seattle to Portland? I mean Spokane to Portland, March 3-5", {"org": "Spokane", "dest": "Portland"}),
    ("Atlanta to Savannah, or rather Augusta to Savannah, March 3-5", {"org": "Augusta", "dest": "Savannah"}),
    ("Houston -> Austin, scratch that, Houston -> Dallas, March 3-5", {"org": "Houston", "dest": "Dallas"}),
    ("from Reno to Sacramento... or actually from Reno to San Francisco, March 3-5", {"org": "Reno", "dest": "San Francisco"}),
    ("Nashville to Memphis, correction: Knoxville to Memphis, March 3-5", {"org": "Knoxville", "dest": "Memphis"}),
    ("Phoenix to Tucson, er, Phoenix to Flagstaff, March 3-5", {"org": "Phoenix", "dest": "Flagstaff"}),
]


@_cases(ROUTE_GIVEN_AGAIN)
def test_a_route_given_again_after_a_correction(tp, q, want):
    check(tp, q, **want)


#: a date just before "from" is no head count: "March 19-23 from Philly" is where the trip starts
DATE_THEN_FROM = [
    ("Update from Dave: still March 19-23 from Philly, but Tampa instead", {"org": "Philadelphia", "dest": "Tampa"}),
    ("to Denver march 3-5 from Dallas", {"org": "Dallas", "dest": "Denver"}),
    ("Tampa, Mar 4 - 6 from Atlanta, 2 ppl", {"org": "Atlanta", "dest": "Tampa"}),
    ("Chicago trip, March 10th to 12th from Detroit", {"org": "Detroit", "dest": "Chicago"}),
    ("Note from Jen: Boston, 3/4 from Albany, 3 days", {"org": "Albany", "dest": "Boston"}),
    ("Austin, march 3 through 5 from Houston", {"org": "Houston", "dest": "Austin"}),
    ("Message from Sam. Seattle March 7-9 from Spokane", {"org": "Spokane", "dest": "Seattle"}),
    ("Miami, mar 3 till 5, from Orlando", {"org": "Orlando", "dest": "Miami"}),
    ("Savannah Mar. 12-14 from Charlotte", {"org": "Charlotte", "dest": "Savannah"}),
    ("to Nashville on March 3rd from Memphis, back the 5th", {"org": "Memphis", "dest": "Nashville"}),
    ("Memphis, 4 of us from Little Rock, March 3-5", {"org": "Little Rock", "dest": "Memphis"}),
]


@_cases(DATE_THEN_FROM)
def test_a_date_before_from_is_no_head_count(tp, q, want):
    check(tp, q, **want)


#: working from a place is being there: "work from Miami for 5 days" is the destination
WORK_FROM = [
    ("Next month I want to work from Miami for 5 days. From Chicago.", {"org": "Chicago", "dest": "Miami"}),
    ("I'd like to work remotely from Denver March 3-7, I live in Dallas", {"org": "Dallas", "dest": "Denver"}),
    ("working from Austin for a week from March 3, leaving Houston", {"org": "Houston", "dest": "Austin"}),
    ("we both work remotely, so we'd work from Savannah March 3-5, coming from Atlanta", {"org": "Atlanta", "dest": "Savannah"}),
    ("a workation: work from Key West March 3-7, from Miami", {"org": "Miami", "dest": "Key West"}),
    ("I'll be working remotely from Seattle March 3-5; I'm from Portland", {"org": "Portland", "dest": "Seattle"}),
    ("want to work out of Nashville for 3 days from March 3, from Memphis", {"org": "Memphis", "dest": "Nashville"}),
    ("Work-from-Phoenix week! From Denver, March 3-9", {"org": "Denver", "dest": "Phoenix"}),
    ("could I work from Boston March 3-5? I'm in New York", {"org": "New York", "dest": "Boston"}),
    ("remote work from Chicago March 3-5, leaving Detroit", {"org": "Detroit", "dest": "Chicago"}),
    # "work" as a noun leaves "from" its own
    ("a trip for work from Kansas City to St. Louis March 22-24", {"org": "Kansas City", "dest": "St. Louis"}),
    ("off work from Boston to Denver March 3-5", {"org": "Boston", "dest": "Denver"}),
]


@_cases(WORK_FROM)
def test_working_from_a_place_is_being_there(tp, q, want):
    check(tp, q, **want)

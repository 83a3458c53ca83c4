"""Author G's misses on the budget, read as classes (round 6).

Each class was named from one miss of `voices_g.jsonl` (silent ones first) and written out as ten or more
other phrasings (other words, orders, typos, registers) *before* the fix; the fix is one table entry or one
small rule. ``ASK`` = the field must be flagged; ``Right_or_ask(v)`` = ``v`` or flagged; any other value
must be read exactly (see tests/extract/test_classes.py).
"""

from __future__ import annotations

import pytest

from tripsmt.planner.extract import parse_request

from tests.extract.test_classes import ASK, Right_or_ask, _cases, check

pytestmark = pytest.mark.shared

# ---------------------------------------------------------------- money: what an earlier trip cost
#: "last time was ~$1,300", "Last yr we blew 4 grand": an earlier trip's cost is no budget for this one; an
#: amount for this trip wins, and with none the budget is left to ask
PAST_SPENDING = [
    ("Last year we spent $2,400 in Miami. This time Boston to Chicago, March 3-5, 2 of us, $1,500 max",
     {"budget": 1500}),
    ("our last trip cost us about 3k, too much. denver to austin mar 10-12, me and my wife, 1800 total",
     {"budget": 1800}),
    ("Last time we went to Vegas we blew 2 grand lol. Now Phoenix to Tucson 3/4-3/6, 3 of us, keep it to $900",
     {"budget": 900}),
    ("We dropped $5k on Hawaii last year. For this one: Seattle to Portland, March 8-10, just me, budget $700",
     {"budget": 700}),
    ("Chicago to Detroit, March 14-16, two of us. Last time it cost $1,100 and that was fine, so say $1,000",
     {"budget": 1000}),
    ("Dallas to Houston 3/20-3/22 for 2, no budget yet, last trip was around $800",
     {"budget": None}),
    ("Me and my mom, Atlanta to Savannah, March 5-7. Last time we spent like $600 on the hotel alone",
     {"budget": Right_or_ask(None)}),
    ("previous trip to orlando ran us 2.5k. this time miami to tampa, 3/11-3/13, 4 of us, 2k",
     {"budget": 2000}),
    ("Last spring we spent $1,900 in Nashville. Memphis to Nashville again, March 18-20, me + 2, 1500 tops",
     {"budget": 1500}),
    ("Boise to Seattle March 2-4, solo. Last year I spent $950 there; haven't set a budget this time",
     {"budget": None}),
    ("We had budgeted $2,000 for four of us but now it's just 3, so $1,500. Denver to Austin, March 7-9",
     {"budget": 1500}),
]


@_cases(PAST_SPENDING)
def test_an_earlier_trips_cost_is_no_budget(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- money: a date's digits before a bare amount
#: "3/11-3/13 300 bucks": the day of a date is no group of thousands ("13 300" is not 13,300)
DATE_THEN_AMOUNT = [
    ("pensacola to mobile 3/11-3/13 400 bucks me and my bro", {"budget": 400}),
    ("Austin to Dallas 3/4-3/6 500 dollars for 2", {"budget": 500}),
    ("denver to boulder march 10-12 600 usd, just me", {"budget": 600}),
    ("Tampa to Miami, 3/20 - 3/22 900 dollars, 2 people", {"budget": 900}),
    ("boston to nyc 3.14-3.16 750 bucks solo", {"budget": 750}),
    ("houston to san antonio march 5-7 2 ppl 800 dollars", {"budget": 800}),
    ("Reno to Sacramento 3/18-3/19 350 bucks, me and my gf", {"budget": 350}),
    ("chicago to milwaukee, 3/25-3/27 1 200 USD, 3 of us", {"budget": 1200}),
    ("Seattle to Portland 10-12 March 450 dollars, solo", {"budget": 450}),
    ("atlanta to savannah 3/2-3/4 300 bucks me n my sis", {"budget": 300}),
]


@_cases(DATE_THEN_AMOUNT)
def test_a_dates_digits_are_no_thousands(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- money: a price seen for a part of the trip
#: "Saw flights for $129 each, is that decent?": the price of one part of the trip, said before the amount, is no
#: budget read in silence
PART_PRICE_BEFORE = [
    ("Denver to Phoenix, March 4-6, me + my son. Flights are $150 each, is that ok?", {"budget": ASK}),
    ("boise to portland 3/8-3/10 just me, saw a hotel for $89 a night", {"budget": ASK}),
    ("Chicago to Nashville March 11-13, 2 of us. The tickets were $210 each last I checked", {"budget": ASK}),
    ("Austin to El Paso, March 3-5, solo. Found an airbnb for $300, good deal?", {"budget": ASK}),
    ("Seattle to Spokane 3/14-3/16, me and my wife, hotels around there go for $120", {"budget": ASK}),
    ("Miami to Orlando, March 20-22, 3 of us. A rental car is $45 a day", {"budget": ASK}),
    ("Tampa to Atlanta March 7-9, me + 1. Saw flights at $99 one way, cheap!", {"budget": ASK}),
    ("Dallas to Houston 3/18-3/20, just me, the flight alone is $250", {"budget": ASK}),
    ("Boston to Philadelphia, March 9-11, two of us; train tickets are $80 each", {"budget": ASK}),
    ("Phoenix to San Diego March 12-14, family of 4. The hotel quoted us $600", {"budget": ASK}),
]


@_cases(PART_PRICE_BEFORE)
def test_a_price_seen_for_a_part_of_the_trip_is_asked(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- money: thousands in mixed words
#: "2 thousand 500 dollars", "not more than 2 thousands dollars", "Two n a half grand"
THOUSANDS_IN_WORDS = [
    ("Budget is 3 thousand 200 dollars. Denver to Austin, March 3-5, 2 persons", {"budget": 3200}),
    ("Boston to Chicago 10.03-12.03, 2 persons, money: not more than 3 thousands dollars", {"budget": 3000}),
    ("Three n a half grand, me + my wife, Dallas to Denver, March 9-12", {"budget": 3500}),
    ("two and a half grand for the 3 of us, Miami to Atlanta, 3/4-3/6", {"budget": 2500}),
    ("Seattle to Portland March 8-10, just me, 1 thousand 500 USD", {"budget": 1500}),
    ("We have 4 thousands dollars, family of 4, Chicago to Nashville, March 14-16", {"budget": 4000}),
    ("one n a half grand, solo, Tampa to Orlando, March 2-4", {"budget": 1500}),
    ("Budget: 2 thousand and 400 dollars. Austin to Houston, 3/20-3/22, 3 persons", {"budget": 2400}),
    ("2 thousand 800 bucks for 2, Boston to New York, March 11-13", {"budget": 2800}),
    ("five thousands dollars max, 5 of us, Denver to Las Vegas, March 5-8", {"budget": 5000}),
]


@_cases(THOUSANDS_IN_WORDS)
def test_thousands_in_mixed_words(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- money: an amount per couple
#: "2 couples … $700 per couple": the amount times the couples (half the travellers), to confirm; an odd count asks
PER_COUPLE = [
    ("2 couples, Denver to Austin, March 3-5, $800 per couple", {"budget": 1600}),
    ("we're two couples, $1,000 each couple, Boston to Chicago, March 8-10", {"budget": 2000}),
    ("3 couples from Tampa to Miami 3/4-3/6, 600 per couple", {"budget": 1800}),
    ("4 of us (2 couples), $750/couple, Seattle to Portland, March 11-13", {"budget": 1500}),
    ("my wife and I plus my sister and her husband, $1,200 per couple, Phoenix to San Diego, March 18-20",
     {"budget": 2400}),
    ("two couples, budget 500 per couple, Atlanta to Savannah March 20-22", {"budget": 1000}),
    ("a couple, $900 per couple, Miami to Orlando, March 2-4", {"budget": 900}),
    ("me and my husband, $1,000 per couple, Austin to El Paso, March 5-7", {"budget": 1000}),
    ("3 of us, $800 per couple, Reno to Sacramento, March 9-11", {"budget": ASK}),
    ("6 of us, 3 couples, $700 per couple, Chicago to Nashville, March 14-16", {"budget": 2100}),
]


@_cases(PER_COUPLE)
def test_an_amount_per_couple(tp, q, want):
    check(tp, q, budget=ASK)  # always confirmed
    check(tp, q, **want)


# ---------------------------------------------------------------- money: a foreign amount and its US dollars
#: "3 grand Canadian, so call it 2300 US": the dollars given beside a foreign amount are the budget
FOREIGN_WITH_US = [
    ("Budget 2,000 Canadian, about 1500 US. Buffalo to Orlando, March 14-18, 2 of us", {"budget": 1500}),
    ("we have 4k CAD, call it 3000 US, Seattle to Las Vegas, March 3-6, 3 people", {"budget": 3000}),
    ("1,800 Canadian, roughly 1,350 US, me and my wife, Detroit to Chicago, March 8-10", {"budget": 1350}),
    ("2 grand Canadian so maybe 1500 USD. Boston to New York, March 11-13, solo", {"budget": 1500}),
    ("budget 2500 cdn (about 1850 US), Seattle to Portland, March 5-7, two of us", {"budget": 1850}),
    ("5k Canadian, that's like 3700 US, family of 4, Detroit to Orlando, March 14-18", {"budget": 3700}),
    ("€2,000, about 2,200 US, 2 persons, Boston to Chicago, 10.03-12.03", {"budget": 2200}),
    ("£1,500, call it 1900 US, me and my husband, New York to Boston, March 4-6", {"budget": 1900}),
    ("1500 Canadian, Buffalo to Chicago, March 9-11, solo", {"budget": ASK}),
    ("me and 3 canadian friends, Seattle to Portland, March 2-4, $900", {"budget": 900, "people_number": 4}),
]


@_cases(FOREIGN_WITH_US)
def test_a_foreign_amount_with_its_us_dollars(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- money: a price only seen, and no budget
#: "Saw flights for $129 each, is that decent?": with no other amount the request sets no budget (asked, missing); a
#: budget beside it is the budget
SEEN_PRICE = [
    ("Boise to Portland, March 8-10, me + my 2 girls. Saw flights for $129 each, is that decent?", {"budget": None}),
    ("denver to phoenix 3/4-3/6 just me, found a hotel for $95 a night, good deal?", {"budget": None}),
    ("Chicago to Nashville March 11-13, 2 of us. Tickets were $210 each last I checked", {"budget": None}),
    ("Austin to El Paso, March 3-5, solo. I saw an airbnb for $300, is that ok?", {"budget": None}),
    ("Seattle to Spokane 3/14-3/16, me and my wife. Flights are like $89, cheap!", {"budget": None}),
    ("Miami to Orlando, March 20-22, 3 of us. Saw rooms at $150, are those decent?", {"budget": None}),
    ("Tampa to Atlanta March 7-9, me + 1. Found flights for $99 each. Budget $600", {"budget": 600}),
    ("Dallas to Houston 3/18-3/20, just me, $500 total. Saw a hotel for $120, is that good?", {"budget": 500}),
    ("Boston to Philadelphia, March 9-11, two of us; the hotel quoted us $400, is that decent?", {"budget": None}),
    ("Phoenix to San Diego March 12-14, family of 4. Looking at flights for $180 each", {"budget": None}),
]


@_cases(SEEN_PRICE)
def test_a_price_only_seen_is_no_budget(tp, q, want):
    check(tp, q, budget=ASK if want["budget"] is None else want["budget"])
    check(tp, q, **want)


def _sure_budget(tp, q, amount):
    check(tp, q, budget=amount)
    f = parse_request(q, tp).fields["budget"]
    assert not (f.uncertain or f.missing), f.note


# ---------------------------------------------------------------- money: no question where nothing speaks against
#: "$700. Saw a hotel for $139/nt, is that good?", "I saw flights for $89, crazy! Total budget around $600": a price
#: only seen is no second candidate for the budget
SEEN_BESIDE_BUDGET = [
    ("Denver to Salt Lake City, March 1-3, just myself, $700. Saw a hotel for $139/nt, is that good?", 700),
    ("solo, Pittsburgh to Philadelphia March 15-17. I saw flights for $89, crazy! Total budget around $600", 600),
    ("6 of us, Cedar Rapids to Chicago, March 18-20. Saw a 2BR for $250/nt. Total budget $1,800.", 1800),
    ("Boston to Chicago March 8-10, 2 of us, budget $1,200; found flights at $150 each, decent?", 1200),
    ("me and my wife, Dallas to Houston March 11-13, $900 max. The hotel quoted us $140 a night, ok?", 900),
    ("Seattle to Portland, 3/11-3/13, solo, $500. Saw an airbnb for $95 a night, is that cheap?", 500),
    ("Tampa to Miami 3/4-3/6, 3 of us, 1500 total. I saw rooms at $120, good deal?", 1500),
    ("Phoenix to San Diego, March 18-20, two of us, we have $1,000. Looking at flights for $79, cheap!", 1000),
    ("Atlanta to Savannah, March 20-22, me + 1, budget 800. Found a motel for $60 a night lol", 800),
    ("Austin to El Paso, March 5-7, just me, up to $650. Tickets were $110 last I checked", 650),
]


@pytest.mark.parametrize("q, amount", SEEN_BESIDE_BUDGET, ids=[r[0][:48] for r in SEEN_BESIDE_BUDGET])
def test_a_price_seen_beside_the_budget_asks_nothing(tp, q, amount):
    _sure_budget(tp, q, amount)


#: "we spent like 2800 in Orlando last spring, this time cheaper: …, 1500": an earlier trip's bare number is no
#: second candidate either
PAST_BARE_BESIDE_BUDGET = [
    ("we spent like 2800 in Orlando last spring, this time cheaper: Jacksonville to Savannah, 3/11-3/13, 2 adults, 1500",
     1500),
    ("last trip cost us 3200. now Boston to Chicago, March 8-10, 2 of us, 1800", 1800),
    ("Last year we blew 2500 in Vegas. Denver to Austin March 3-5, me and my wife, 1200", 1200),
    ("we spent 1900 last time. Tampa to Miami 3/4-3/6, 3 of us, 1400", 1400),
    ("Last time it cost 1100. seattle to portland 3/11-3/13, solo, 700", 700),
    ("we dropped 4000 on hawaii last year lol. dallas to houston 3/11-3/13, 4 of us, 2000", 2000),
    ("Previous trip ran us 2600. Phoenix to San Diego, 3/18-3/20, two of us, 1600", 1600),
    ("i spent 1300 last spring. atlanta to savannah 3/20-3/22, me + 1, 900", 900),
    ("we paid 2200 for the last trip. miami to orlando 3/2-3/4, family of 4, 1700", 1700),
    ("Last time we spent 1500. Austin to El Paso, March 5-7, just me, 600", 600),
]


@pytest.mark.parametrize("q, amount", PAST_BARE_BESIDE_BUDGET, ids=[r[0][:48] for r in PAST_BARE_BESIDE_BUDGET])
def test_an_earlier_trips_bare_number_asks_nothing(tp, q, amount):
    _sure_budget(tp, q, amount)

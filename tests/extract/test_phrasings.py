"""Requests written to probe the round-2 phrasing classes (dates, places, wishes) before the extractor
was run on them: 60 requests in many voices, each with the fields it bears on. On the first run the
extractor read 200 of their 209 fields right with 3 silent errors (after one wrong expectation here was
corrected); the classes those misses named were then fixed by table entries and small rules, and this
file keeps them read right. A new class is added here the same way: written first, run after."""

from __future__ import annotations

import datetime as dt

import pytest
from tripsmt.planner.bench.parse import right
from tripsmt.planner.extract import parse_request

PROBES = [
    {"q": "heading out thurs 3/17, back mon 3/21, from tulsa to okc, 2 of us, $900", "org": "Tulsa", "dest": "Oklahoma City", "days": 5, "date": ["2022-03-17", "2022-03-18", "2022-03-19", "2022-03-20", "2022-03-21"]},
    {"q": "Could we do Nashville from Memphis on the 4th, 5th and 6th of March? Two adults, 1200 dollars.", "org": "Memphis", "dest": "Nashville", "days": 3, "date": ["2022-03-04", "2022-03-05", "2022-03-06"]},
    {"q": "boise -> spokane 3/8 to 3/11 me + gf 1k", "org": "Boise", "dest": "Spokane", "days": 4, "date": ["2022-03-08", "2022-03-09", "2022-03-10", "2022-03-11"]},
    {"q": "We would travel 12.03.-15.03. from Chicago to Detroit, 2 persons, 1.400 USD.", "org": "Chicago", "dest": "Detroit", "days": 4, "date": ["2022-03-12", "2022-03-13", "2022-03-14", "2022-03-15"]},
    {"q": "three nights in savannah starting march 9th, flying out of charlotte, solo, 800 bucks", "org": "Charlotte", "dest": "Savannah", "days": 4, "date": ["2022-03-09", "2022-03-10", "2022-03-11", "2022-03-12"], "transportation": None},
    {"q": "Planning a long weekend in Asheville: Friday March 25 to Monday March 28, driving down from Knoxville. Four of us, budget $1,600.", "org": "Knoxville", "dest": "Asheville", "days": 4, "date": ["2022-03-25", "2022-03-26", "2022-03-27", "2022-03-28"]},
    {"q": "Hi! My partner and I (and our 10-month-old) want to visit Portland from Seattle the week of March 14, Monday through Wednesday. $1,100.", "org": "Seattle", "dest": "Portland", "days": 3, "house_rule": "children under 10"},
    {"q": "Denver to Salt Lake, leaving sat the 19th of march, coming back tues. just me. 700", "org": "Denver", "dest": "Salt Lake City", "days": 4, "date": ["2022-03-19", "2022-03-20", "2022-03-21", "2022-03-22"]},
    {"q": "going to see my brother in Austin. He lives there with his wife. I'm coming from El Paso, March 3 thru 6, $650", "org": "El Paso", "dest": "Austin", "days": 4},
    {"q": "we're three nurses from Manchester over in New York for a conference; afterwards we'd like to go to Washington for 3 days from March 20. $2,100", "org": "New York", "dest": "Washington", "days": 3, "date": ["2022-03-20", "2022-03-21", "2022-03-22"]},
    {"q": "Either Orlando or Tampa, haven't made up our minds. From Atlanta, march 12-14, 2 adults, $1,300", "org": "Atlanta", "dest": None},
    {"q": "trip 2 phx from abq mar 3-5 solo 600 no flying", "org": "Albuquerque", "dest": "Phoenix", "transportation": "no flight"},
    {"q": "From Miami. Me, my wife and our 4 yr old want 3 days in Key West, March 10-12, $1,500. We'll need a whole place.", "org": "Miami", "dest": "Key West", "house_rule": "children under 10", "room_type": "entire room"},
    {"q": "my grandkids (3 and 5) are coming with us! Houston to San Antonio, March 18-20, budget 1200, the house must be ours alone", "org": "Houston", "dest": "San Antonio", "house_rule": "children under 10", "room_type": "entire room"},
    {"q": "Two of us from Pittsburgh to Philadelphia, 3/15-3/17, $800. We'd prefer to take the bus rather than drive.", "org": "Pittsburgh", "dest": "Philadelphia", "transportation": None},
    {"q": "chicago -> milwaukee, 3/22-24, 2ppl, 500. we'd rather not drive", "org": "Chicago", "dest": "Milwaukee", "days": 3, "transportation": "no self-driving", "date": ["2022-03-22", "2022-03-23", "2022-03-24"]},
    {"q": "Booking for my manager: Dallas to Houston, 3/9 through 3/11. Flights only, please. Budget $1,500 for her alone.", "org": "Dallas", "dest": "Houston", "transportation": "flight", "days": 3},
    {"q": "I need a private room (not a shared one!) in Boston, coming from Hartford, March 5 to 7. 500 max.", "org": "Hartford", "dest": "Boston", "room_type": "private room"},
    {"q": "we want an entire condo to ourselves in Miami, from Orlando, march 18-21, 4 adults, 3000", "org": "Orlando", "dest": "Miami", "room_type": "entire room", "days": 4},
    {"q": "Our cat travels with us everywhere. Sacramento to San Francisco, March 2-4, 2 people, $900.", "org": "Sacramento", "dest": "San Francisco", "house_rule": "pets"},
    {"q": "We'll be having friends over for drinks one night, so the place has to be fine with guests. Nashville from Louisville, March 11-13, 3 ppl, $1,200", "org": "Louisville", "dest": "Nashville", "house_rule": "visitors", "days": 3},
    {"q": "Hey, it's my 30th so we're throwing a big party at the rental! Vegas from LA, march 25-27, 6 of us, 4k", "org": "Los Angeles", "dest": "Las Vegas", "house_rule": "parties"},
    {"q": "smokers here (both of us). seattle to portland 3/4-3/6 $700", "org": "Seattle", "dest": "Portland", "house_rule": "smoking"},
    {"q": "Please find us something in New Orleans from Baton Rouge, 14-16 March. We are four persons. We will not take a plane.", "org": "Baton Rouge", "dest": "New Orleans", "transportation": "no flight", "date": ["2022-03-14", "2022-03-15", "2022-03-16"]},
    {"q": "starting in Reno and ending in Reno, 5 days around California, March 7-11, 2 people, $3,000", "org": "Reno", "dest": "California", "days": 5, "visiting_city_number": 2},
    {"q": "Boston to NYC for four days starting 3/10, solo, $1,000", "org": "Boston", "dest": "New York", "days": 4, "date": ["2022-03-10", "2022-03-11", "2022-03-12", "2022-03-13"]},
    {"q": "indy to chi march 4-6 me and 3 buddies 1200", "org": "Indianapolis", "dest": "Chicago", "days": 3},
    {"q": "From Tampa, actually make that St. Pete, to Miami, March 3-5, 2 ppl, $1,000", "org": "St. Petersburg", "dest": "Miami"},
    {"q": "Denver to Aspen - sorry, I mean Denver to Grand Junction - March 9 to 11, me and my wife, $900", "org": "Denver", "dest": "Grand Junction"},
    {"q": "we're based in Columbus but my folks live in Cincinnati and we'd like to visit them March 5-7, 3 of us, $600", "org": "Columbus", "dest": "Cincinnati"},
    {"q": "Leaving Wednesday the 9th of March and returning Sunday the 13th, from Omaha to Kansas City, just me, $800", "org": "Omaha", "dest": "Kansas City", "days": 5, "date": ["2022-03-09", "2022-03-10", "2022-03-11", "2022-03-12", "2022-03-13"]},
    {"q": "a week in Florida, 3 cities, from Atlanta starting March 12, 2 adults, $4,200", "org": "Atlanta", "dest": "Florida", "days": 7, "visiting_city_number": 3, "date": ["2022-03-12", "2022-03-13", "2022-03-14", "2022-03-15", "2022-03-16", "2022-03-17", "2022-03-18"]},
    {"q": "me & my mom from san jose to sd march 18-20 $1100", "org": "San Jose", "dest": "San Diego", "days": 3},
    {"q": "Good afternoon. We are a couple from Birmingham, England, currently visiting friends in Atlanta, and we'd like to go from there to Savannah on the 20th of March for three nights. About $1,000.", "org": "Atlanta", "dest": "Savannah", "days": 4, "date": ["2022-03-20", "2022-03-21", "2022-03-22", "2022-03-23"]},
    {"q": "i live in austin, my sister lives in dallas, going to see her march 4-6, just me, 400", "org": "Austin", "dest": "Dallas"},
    {"q": "Quick trip: Mar. 7th-9th, Cleveland -> Pittsburgh, 2 people, $700, no shared rooms", "org": "Cleveland", "dest": "Pittsburgh", "room_type": "not shared room", "days": 3},
    {"q": "we'll drive ourselves from Phoenix to Tucson, march 12-14, 2 adults, 600", "org": "Phoenix", "dest": "Tucson", "transportation": None},
    {"q": "The dates: 21st to 24th March. From: Raleigh. To: Charleston. People: 2. Money: $1,400.", "org": "Raleigh", "dest": "Charleston", "days": 4, "date": ["2022-03-21", "2022-03-22", "2022-03-23", "2022-03-24"]},
    {"q": "salt lake city to boise march 30 - april 2, 2 of us, 1400", "org": "Salt Lake City", "dest": "Boise", "days": 4, "date": ["2022-03-30", "2022-03-31", "2022-04-01", "2022-04-02"]},
    {"q": "can we leave from philly on the 8th and get back the 10th? going to pittsburgh, march, 2 ppl, 600", "org": "Philadelphia", "dest": "Pittsburgh", "days": 3, "date": ["2022-03-08", "2022-03-09", "2022-03-10"]},
    {"q": "We're flying from Boston to Chicago on March 15 and coming home March 18, two adults, $1,800.", "org": "Boston", "dest": "Chicago", "days": 4, "transportation": None},
    {"q": "Honolulu from LAX, 3/20-3/24, me + hubby + our 2 year old, $3,500", "org": "Los Angeles", "dest": "Honolulu", "days": 5, "house_rule": "children under 10"},
    {"q": "no flights pls, we get airsick. st louis to kc 3/5-3/7, 2 ppl, 500", "org": "St. Louis", "dest": "Kansas City", "transportation": "no flight"},
    {"q": "Hi, we're the Garcias, a family of five from El Paso. Our kids are 8, 11 and 14. We want to go to Albuquerque March 12-15. $2,000.", "org": "El Paso", "dest": "Albuquerque", "house_rule": "children under 10", "days": 4},
    {"q": "My teenage son and I from Denver to Colorado Springs, March 3-5, $500", "org": "Denver", "dest": "Colorado Springs", "house_rule": None},
    {"q": "Going to Myrtle Beach from Charlotte this coming Friday for 3 days, 4 girls, $1,200", "org": "Charlotte", "dest": "Myrtle Beach", "days": 3, "today": "2022-03-08", "date": ["2022-03-11", "2022-03-12", "2022-03-13"]},
    {"q": "next week mon thru wed, detroit to chicago, 2 ppl, 900", "org": "Detroit", "dest": "Chicago", "days": 3, "today": "2022-03-09", "date": ["2022-03-14", "2022-03-15", "2022-03-16"]},
    {"q": "tmrw to friday, houston to new orleans, solo, 700", "org": "Houston", "dest": "New Orleans", "days": 2, "today": "2022-03-09", "date": ["2022-03-10", "2022-03-11"]},
    {"q": "From Atlanta to Nashville 2022-03-18 to 2022-03-20, 2 adults, budget 1500 USD", "org": "Atlanta", "dest": "Nashville", "days": 3},
    {"q": "Fort Myers to Miami, the 3rd until the 6th of March, me and my husband, $1,300, we don't want to share with anyone", "org": "Fort Myers", "dest": "Miami", "days": 4, "room_type": "not shared room"},
    {"q": "Trip for 2 to the Windy City from Motown, March 11-13, $900", "org": "Detroit", "dest": "Chicago"},
    {"q": "Plan something from Tucson for 2 nights starting the 15th of March, somewhere in Arizona, 2 people, $700", "org": "Tucson", "dest": "Arizona", "days": 3, "date": ["2022-03-15", "2022-03-16", "2022-03-17"]},
    {"q": "we are 2 adults and 1 baby going from Minneapolis to Duluth from 19 to 21 March, budget 900 dollars", "org": "Minneapolis", "dest": "Duluth", "house_rule": "children under 10", "date": ["2022-03-19", "2022-03-20", "2022-03-21"]},
    {"q": "Our dog is 3 years old and very calm. Portland to Bend, March 4-6, two of us, $800", "org": "Portland", "dest": "Bend", "house_rule": "pets"},
    {"q": "flying isn't an option for my dad. Richmond to Washington DC, March 18-20, 3 adults, $1,000", "org": "Richmond", "dest": "Washington", "transportation": "no flight"},
    {"q": "We want to fly from Denver to Phoenix, March 7-9, 2 adults, $1,200", "org": "Denver", "dest": "Phoenix", "transportation": "flight"},
    {"q": "sf to la mar 3-5 just us two, 1000, we want our own apartment", "org": "San Francisco", "dest": "Los Angeles", "room_type": "entire room"},
    {"q": "I'd like a shared dorm to keep it cheap. Seattle to Spokane, 3/15-3/17, solo, $400", "org": "Seattle", "dest": "Spokane", "room_type": "shared room"},
    {"q": "Looking at San Diego or maybe Palm Springs from Phoenix, March 10-12, 2 ppl, 1000", "org": "Phoenix", "dest": None},
    {"q": "We're in Orlando right now and want to go to Tampa March 6-8, 2 adults, $800", "org": "Orlando", "dest": "Tampa"},
]


@pytest.mark.shared
@pytest.mark.parametrize("probe", PROBES, ids=[p["q"][:40] for p in PROBES])
def test_probe(tp, probe):
    today = dt.date.fromisoformat(probe["today"]) if probe.get("today") else None
    r = parse_request(probe["q"], tp, today=today)
    wrong = {k: r.fields[k].value for k, v in probe.items() if k not in ("q", "today") and not right(k, r.fields[k].value, v)}
    assert not wrong

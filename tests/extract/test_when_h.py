"""Author H's misses on dates, lengths and places, read as classes (round 7).

Each class was named from one miss of `voices_h.jsonl` (e-mail and chat to an agent: forms, quoted old plans,
self-corrections, British and German dates) and written out as ten or more other phrasings *before* the fix; the fix
is one table entry or one small rule. ``ASK`` = the field must be flagged; ``Right_or_ask(v)`` = ``v`` or flagged.
"""

from __future__ import annotations

import pytest

from tests.extract.test_classes import ASK, Right_or_ask, _cases, _days, check

pytestmark = pytest.mark.shared

# ---------------------------------------------------------------- a line break ends a number's phrase
#: a form's lines: "Dates: March 25-27" then "Pax: 3" is no "27 pax"; "Check-in: March 15" then "Nights: 2" is no
#: "15 nights"
LINE_ENDS_A_NUMBER = [
    ("Origin: Charlotte\nDestination: Raleigh\nDates: March 25-27\nPax: 3", {"date": _days("2022-03-25", "2022-03-27"),
                                                                          "days": 3}),
    ("From: Eugene\nTo: Portland\nDates: 3/31 - 4/2\nPax: 2A", {"date": _days("2022-03-31", "2022-04-02"), "days": 3}),
    ("Origin: Lexington\nDestination: Nashville\nDates: March 4-6\nTravellers: 3",
     {"date": _days("2022-03-04", "2022-03-06"), "days": 3}),
    ("Route: Dallas to Austin\nWhen: March 10-12\nPeople: 2", {"date": _days("2022-03-10", "2022-03-12"), "days": 3}),
    ("Boston to Miami\nMarch 8-11\nAdults: 2", {"date": _days("2022-03-08", "2022-03-11"), "days": 4}),
    ("Dates: 3/9-3/11\nGuests: 4\nFrom: Orlando\nTo: Atlanta", {"date": _days("2022-03-09", "2022-03-11"), "days": 3}),
    ("Trip: Denver -> Phoenix\nDates: Mar 14 - Mar 16\nNo. of people: 2",
     {"date": _days("2022-03-14", "2022-03-16"), "days": 3}),
    ("Seattle to Spokane\ndates march 20-22\ntravelers 2", {"date": _days("2022-03-20", "2022-03-22"), "days": 3}),
    ("From Tampa to Orlando\nMarch 5 to March 7\nKids: 2 (ages 3 and 5)", {"date": _days("2022-03-05", "2022-03-07")}),
    ("Houston > San Antonio\n11-13 March\nPersons: 2", {"date": _days("2022-03-11", "2022-03-13"), "days": 3}),
    ("Name: R. Okafor\nFrom: Chicago\nTo: St. Louis\nCheck-in: March 15\nNights: 2\nGuests: 2 adults",
     {"days": Right_or_ask(3), "date": Right_or_ask(_days("2022-03-15", "2022-03-17"))}),
    ("Arrive: March 20\nNights: 3\nFrom: Reno\nTo: Las Vegas", {"days": Right_or_ask(4)}),
    ("Atlanta to Savannah, March 12-14\n3 people", {"date": _days("2022-03-12", "2022-03-14"), "days": 3}),
]


@_cases(LINE_ENDS_A_NUMBER)
def test_a_line_break_ends_a_numbers_phrase(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- a form's "Nights: N"
#: "Nights: 2" on a form's line is the length, read by its label
NIGHTS_LABEL = [
    ("From: Chicago\nTo: St. Louis\nCheck-in: March 15\nNights: 2\nGuests: 2", {"days": 3,
                                                                             "date": _days("2022-03-15", "2022-03-17")}),
    ("Origin: Boston\nDestination: New York\nArrival: March 10\nNights: 3", {"days": 4}),
    ("Reno to Las Vegas\nStart: March 20\nNights: 4\nPax: 2", {"days": 5}),
    ("From: Miami\nTo: Orlando\nNights: 2\nCheck-in: March 12", {"days": 3}),
    ("Denver to Aspen\nNo. of nights: 3\nFrom March 7", {"days": 4}),
    ("Seattle -> Portland\nnights: 2\narriving march 4", {"days": 3}),
    ("Number of nights: 5\nFrom: Atlanta\nTo: Savannah\nCheck-in: 3/9", {"days": 6}),
    ("Houston to Austin. Check in March 15. Nights: 2. Two adults.", {"days": 3}),
    ("Nights: three\nFrom: Tampa\nTo: Miami\nFirst night: March 3", {"days": 4}),
    ("Hotel nights: 2\nRoute: Dallas to Houston\nDate in: March 18", {"days": 3}),
    ("Nights: 2 (maybe 3)\nFrom: Dallas\nTo: Austin\nMarch 4", {"days": ASK}),
]


@_cases(NIGHTS_LABEL)
def test_a_forms_nights_line_is_the_length(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- "a week on Saturday", "Tuesday week"
#: British: "a week on Saturday" / "Saturday week" is a day a week after the coming Saturday, not a week's trip
WEEK_ON_A_DAY = [
    ("Miami to Orlando, a week on Saturday (that's the 19th) until the Monday, 2 of us", {"days": Right_or_ask(3)}),
    ("Boston to Hartford, leaving a week on Tuesday, back on the Thursday", {"days": ASK}),
    ("a week on Friday we'd like to go from Leeds, sorry, from Boston to New York, back Sunday", {"days": ASK}),
    ("Could we go a week on Monday, Chicago to Detroit, returning the Wednesday?", {"days": ASK}),
    ("from Denver to Phoenix a week on sunday till the tuesday", {"days": ASK}),
    ("Tampa to Miami, going a week on Thursday and coming home Saturday", {"days": ASK}),
    ("Dallas to Austin a week on Wednesday, home on the Friday, me and my mum", {"days": ASK}),
    ("Seattle to Portland, from a week on Saturday to the Monday after", {"days": ASK}),
    ("we fancy Nashville from Memphis, off a week on Friday, back the Sunday", {"days": ASK}),
    ("Atlanta to Savannah a week on sat, back mon", {"days": ASK}),
    ("Reno to Las Vegas for a week on March 3", {"days": 7}),
    ("Houston to Austin, a week, on March 10", {"days": 7}),
]


@_cases(WEEK_ON_A_DAY)
def test_a_week_on_a_weekday_is_a_date_not_a_length(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- a length from asked dates is asked
#: "Tues 15th, Weds 16th and Thurs 17th March" read as 16-17 and asked: the length counted from those dates is asked too
DAYS_FROM_ASKED_DATES = [
    ("Could you see what's possible for Tues 15th, Weds 16th and Thurs 17th March? New York to Washington, 3 of us",
     {"days": Right_or_ask(3), "date": Right_or_ask(_days("2022-03-15", "2022-03-17"))}),
    ("Mon 7th, Tue 8th and Wed 9th March please: Boston to New York, 2 people",
     {"days": Right_or_ask(3), "date": Right_or_ask(_days("2022-03-07", "2022-03-09"))}),
    ("Fri 11th, Sat 12th & Sun 13th March, Dallas to Austin, just me",
     {"days": Right_or_ask(3), "date": Right_or_ask(_days("2022-03-11", "2022-03-13"))}),
    ("Weds 23rd, Thurs 24th and Fri 25th March - Chicago to Detroit - two of us",
     {"days": Right_or_ask(3), "date": Right_or_ask(_days("2022-03-23", "2022-03-25"))}),
    ("Seattle to Portland on Sat 19th, Sun 20th and Mon 21st March, me and my wife",
     {"days": Right_or_ask(3), "date": Right_or_ask(_days("2022-03-19", "2022-03-21"))}),
    ("Tampa to Miami Thurs 3rd, Fri 4th, Sat 5th and Sun 6th March, 4 people",
     {"days": Right_or_ask(4), "date": Right_or_ask(_days("2022-03-03", "2022-03-06"))}),
    ("Denver to Phoenix: Tues 22nd, Weds 23rd, Thurs 24th March. 2 adults.",
     {"days": Right_or_ask(3), "date": Right_or_ask(_days("2022-03-22", "2022-03-24"))}),
    ("Houston to Dallas, Sun 27th, Mon 28th and Tues 29th March, solo",
     {"days": Right_or_ask(3), "date": Right_or_ask(_days("2022-03-27", "2022-03-29"))}),
    ("Atlanta to Savannah Weds 9th and Thurs 10th March, 2 of us",
     {"days": Right_or_ask(2), "date": Right_or_ask(_days("2022-03-09", "2022-03-10"))}),
    ("Reno to Las Vegas Fri 25th, Sat 26th, Sun 27th of March, 3 mates",
     {"days": Right_or_ask(3), "date": Right_or_ask(_days("2022-03-25", "2022-03-27"))}),
]


@_cases(DAYS_FROM_ASKED_DATES)
def test_a_length_from_asked_dates_is_asked(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- "scratch X, do Y"
#: a place scratched and another given in its stead takes only that place's part; the rest of the route stays
SCRATCH_A_PLACE = [
    ("Plan: 5 days, Michigan, 2 cities, from Chicago, March 21-25. Scratch Michigan, do Wisconsin. 3 adults.",
     {"dest": "Wisconsin", "org": "Chicago"}),
    ("Hello, a trip from Chicago to Denver, March 14 to 16, for 2. Actually, scratch Denver, do Austin instead.",
     {"org": "Chicago", "dest": "Austin"}),
    ("From New York City for my wife and me, March 18-20, to Ithaca - actually scratch Ithaca, do Rochester.",
     {"org": "New York", "dest": "Rochester"}),
    ("Boston to Miami March 3-5 for two. Forget Miami, make it Orlando.", {"org": "Boston", "dest": Right_or_ask("Orlando")}),
    ("Seattle to Portland, March 8-10, solo. Scratch Portland, let's do Spokane.", {"org": "Seattle",
                                                                                    "dest": Right_or_ask("Spokane")}),
    ("Dallas to Houston 3/10-3/12, 2 ppl. scratch houston, do austin", {"org": "Dallas", "dest": Right_or_ask("Austin")}),
    ("A week in Florida, 3 cities, from Atlanta, March 1-7. Scrap Florida, do Georgia... no, do Texas.",
     {"org": "Atlanta", "dest": Right_or_ask("Texas")}),
    ("Denver to Phoenix March 20-22, just me. Actually scratch Phoenix, Tucson instead.",
     {"org": "Denver", "dest": "Tucson"}),
    ("Memphis to Nashville for 3 days from March 4. Scratch Nashville - Knoxville please.",
     {"org": "Memphis", "dest": Right_or_ask("Knoxville")}),
    ("Chicago to Detroit, March 11-13, 4 of us. Actually, forget Detroit, do Milwaukee instead.",
     {"org": "Chicago", "dest": "Milwaukee"}),
    ("Tampa to Key West March 2-4. Scratch Key West, do Miami. 2 adults.", {"org": "Tampa", "dest": Right_or_ask("Miami")}),
]


@_cases(SCRATCH_A_PLACE)
def test_a_scratched_place_is_replaced_and_the_route_stays(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- a reply's subject line
#: "Re: Moab" / "RE: Tulsa trip Mar 4-6" heads a reply: it names the thread, not where the trip starts
REPLY_SUBJECT = [
    ("Re: Moab\n\nSalt Lake City to Moab, 3 of us, March 18-21, $2,000.", {"org": "Salt Lake City", "dest": "Moab"}),
    ("RE: Denver\n\nChicago to Denver please, March 3-5, 2 people.", {"org": "Chicago", "dest": "Denver"}),
    ("Subject: Re: Tulsa\n\nDallas to Tulsa, March 11-13, 3 people.", {"org": "Dallas", "dest": "Tulsa"}),
    ("Re: Austin trip\nHouston to Austin, March 4-6, two of us", {"org": "Houston", "dest": "Austin"}),
    ("Fwd: Orlando\n\nMiami to Orlando, March 10-12, me and my wife", {"org": "Miami", "dest": "Orlando"}),
    ("RE: RE: Savannah\n\nAtlanta to Savannah, March 20-22, solo", {"org": "Atlanta", "dest": "Savannah"}),
    ("Re: Key West\nTampa to Key West, March 2-4, 2 adults", {"org": "Tampa", "dest": "Key West"}),
    ("re: nashville\n\nmemphis to nashville march 8-10, 2 ppl", {"org": "Memphis", "dest": "Nashville"}),
    ("Re: Portland\n\nSeattle to Portland March 14-16, 4 of us", {"org": "Seattle", "dest": "Portland"}),
    ("Re: Phoenix plans\n\nDenver to Phoenix, March 25-27, me", {"org": "Denver", "dest": "Phoenix"}),
    ("AW: Boston\n\nNew York to Boston, 15.-17.03.2022, 2 persons", {"org": "New York", "dest": "Boston"}),
]


@_cases(REPLY_SUBJECT)
def test_a_replys_subject_line_names_no_role(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- quoted old mail
#: a reply above quoted old mail ("> ..."): the lines heading the quote ("On Wed, Mar 9, 2022, Tom wrote:", "Re: Moab")
#: are no part of the request, a quote mark is no arrow, and what the new message states overrules the old plan
#: field by field (what it leaves out stays as quoted)
QUOTED_OLD_MAIL = [
    ("Re: Moab\n\nForget the per-person thing - total budget is $2,000.\n\n> On Wed, Mar 9, 2022, Tom wrote:\n"
     "> Salt Lake City to Moab, me and my wife, March 18-21, $500 per person.",
     {"org": "Salt Lake City", "dest": "Moab", "date": _days("2022-03-18", "2022-03-21")}),
    ("Tiny change: 2 nights instead of 3.\n\n> On Sun, Mar 6, 2022, Omar wrote:\n"
     "> Houston to Austin for me and my wife, arriving March 15, 3 nights, $1,200.",
     {"org": "Houston", "dest": "Austin", "days": 3, "date": _days("2022-03-15", "2022-03-17")}),
    ("See below - go to Tampa instead of Fort Lauderdale; all else as before.\n\n> On Wed, Mar 2, 2022, Greg wrote:\n"
     "> Please book Charlotte to Fort Lauderdale for 2 adults, 12-15 March, budget $2,200.",
     {"org": "Charlotte", "dest": "Tampa", "visiting_city_number": 1, "date": _days("2022-03-12", "2022-03-15")}),
    ("Subject: RE: Tulsa trip\n\nWe moved it a week later: Mar 11-13. Same 3 people.\n\n> Original: Dallas to Tulsa, "
     "Mar 4-6, 3 people, $1,200.", {"date": _days("2022-03-11", "2022-03-13"), "org": "Dallas", "dest": "Tulsa"}),
    ("We'll do 5 nights, not 3. Same start.\n\n> On Fri, Mar 11, 2022, Pat wrote:\n"
     "> Please book Phoenix to Flagstaff for 2, leaving March 21, 3 nights, $1,500.",
     {"days": 6, "date": _days("2022-03-21", "2022-03-26")}),
    ("Change of plan: we're flying out of Miami now, not Fort Lauderdale. Everything else the same.\n\n"
     "> Sun, Mar 6 2022, Tina wrote:\n> FLL to Key West, March 17-19, the 3 of us, $1,500.",
     {"org": "Miami", "dest": "Key West", "visiting_city_number": 1}),
    ("Please disregard the dates below. We'll now go on Thursday 24 March for four nights.\n\n"
     "> On Tue, Mar 8, 2022, Walt wrote:\n> Knoxville to Chattanooga, March 10 to 12, 2 of us, budget $1,300.",
     {"date": _days("2022-03-24", "2022-03-28"), "org": "Knoxville", "dest": "Chattanooga"}),
    ("Make it Savannah instead of Charleston, thanks!\n\n> Atlanta to Charleston, March 3-5, me and my husband",
     {"org": "Atlanta", "dest": "Savannah", "date": _days("2022-03-03", "2022-03-05")}),
    ("Dates are now March 20-22, rest unchanged.\n\nOn Mon, Mar 7, 2022 at 9:14 AM, Lee wrote:\n"
     "> Seattle to Portland, March 10-12, 2 people", {"date": _days("2022-03-20", "2022-03-22"), "org": "Seattle",
                                                      "dest": "Portland"}),
    ("Sorry, 4 nights not 3.\n\n-----Original Message-----\n> Boston to New York, arriving March 9, 3 nights, solo",
     {"days": 5, "date": _days("2022-03-09", "2022-03-13"), "org": "Boston"}),
    ("RE: Denver\n\nWe'd rather go to Phoenix than Denver. Same dates.\n\n> Chicago to Denver, March 14-16, 2 adults",
     {"org": "Chicago", "dest": Right_or_ask("Phoenix"), "date": _days("2022-03-14", "2022-03-16")}),
    ("all good, book it!\n\n> On Thu, Mar 3, 2022, Ana wrote:\n> Reno to Las Vegas, March 25-27, just me, $700",
     {"org": "Reno", "dest": "Las Vegas", "date": _days("2022-03-25", "2022-03-27")}),
]


@_cases(QUOTED_OLD_MAIL)
def test_the_new_message_overrules_quoted_old_mail(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- German and Dutch day numbers
#: an ordinal written with a dot ("18." = the 18th) before a range word or a month: "from 18. till 20. March",
#: "on 9. March"; Dutch "t/m" joins a range (not yet "from 7 up to and including 10 April": read, it
#: uncovers a traveller count the people reader gets wrong in silence, another engineer's round)
DOTTED_ORDINALS = [
    ("I travel alone from Columbus to Cincinnati, from 18. till 20. March. Budget 600 dollar.",
     {"date": _days("2022-03-18", "2022-03-20"), "days": 3}),
    ("My wife and I want a round trip through Florida, 3 cities, from 20. to 26. March 2022, starting in Atlanta.",
     {"date": _days("2022-03-20", "2022-03-26"), "days": 7}),
    ("We go from Minneapolis to Duluth, from 1. till 3. April. 2 persons.", {"date": _days("2022-04-01", "2022-04-03")}),
    ("We want to go to Seattle from San Jose from 21. to 24. March.", {"date": _days("2022-03-21", "2022-03-24"), "days": 4}),
    ("We arrive on 9. March and stay 3 nights, Detroit to Chicago.", {"date": _days("2022-03-09", "2022-03-12"), "days": 4}),
    ("from 25. till 28. March, I and my girlfriend want to go from Atlanta to Miami.",
     {"date": _days("2022-03-25", "2022-03-28"), "days": 4}),
    ("Boston to New York, 14. - 16. March, 2 persons", {"date": _days("2022-03-14", "2022-03-16")}),
    ("Reise von Denver nach Phoenix, 3. bis 5. März, 2 Personen", {"date": Right_or_ask(_days("2022-03-03", "2022-03-05"))}),
    ("Seattle to Portland, 10. until 12. march, alone", {"date": _days("2022-03-10", "2022-03-12")}),
    ("We fly on 15. March from Dallas to Austin and stay 2 nights.", {"date": _days("2022-03-15", "2022-03-17")}),
    ("Datum: 14-03-2022 t/m 17-03-2022, Seattle to Anchorage", {"date": _days("2022-03-14", "2022-03-17"), "days": 4}),
    ("We want to go to New Orleans from Houston 25-03-2022 until 27-03-2022.",
     {"date": _days("2022-03-25", "2022-03-27"), "days": 3}),
    ("Houston to Austin, 5 t/m 7 maart, 2 personen", {"date": Right_or_ask(_days("2022-03-05", "2022-03-07"))}),
    ("We are 2. March 3-5, Boston to Chicago", {"date": _days("2022-03-03", "2022-03-05")}),
]


@_cases(DOTTED_ORDINALS)
def test_a_dotted_ordinal_is_a_day(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- a list of days each with its weekday
#: "Fri 18th, Sat 19th, Sun 20th March": the weekdays name the days listed, the list is the trip
WEEKDAY_DAY_LIST = [
    ("Chicago to Nashville, 3 of us. Days: Fri 18th, Sat 19th, Sun 20th March. Max 2k.",
     {"date": _days("2022-03-18", "2022-03-20"), "days": 3}),
    ("Can we do: Wed 23rd, Thu 24th, Fri 25th, Sat 26th March. From Milwaukee to Minneapolis. 2 people.",
     {"date": _days("2022-03-23", "2022-03-26"), "days": 4}),
    ("Sat 2nd, Sun 3rd, Mon 4th April - Tampa to Pensacola, 1 adult + 1 baby, $900",
     {"date": _days("2022-04-02", "2022-04-04"), "days": 3}),
    ("Sun 6th, Mon 7th, Tue 8th of March - Eugene to Portland, 1 person", {"date": _days("2022-03-06", "2022-03-08"),
                                                                         "days": 3}),
    ("Thu 3rd, Fri 4th, Sat 5th March in Santa Fe from Denver for me and my husband.",
     {"date": _days("2022-03-03", "2022-03-05"), "days": 3}),
    ("Tues 15th, Weds 16th and Thurs 17th March, me and two mates from New York going to Washington",
     {"date": _days("2022-03-15", "2022-03-17"), "days": 3}),
    ("For our trip: Thu 10th, Fri 11th, Sat 12th, Sun 13th March. Cleveland to Columbus, 3 of us.",
     {"date": _days("2022-03-10", "2022-03-13"), "days": 4}),
    ("boston to new york fri 11th sat 12th sun 13th march, 2 ppl", {"date": Right_or_ask(_days("2022-03-11", "2022-03-13"))}),
    ("Mon 21st & Tue 22nd March, Dallas to Houston, solo", {"date": _days("2022-03-21", "2022-03-22"), "days": 2}),
    ("Seattle to Portland - Friday 25th, Saturday 26th and Sunday 27th March - 2 adults",
     {"date": _days("2022-03-25", "2022-03-27"), "days": 3}),
    ("Fri 17th, Sat 18th, Sun 19th March 2023 - Dallas to Austin for 2", {"date": ASK, "days": Right_or_ask(3)}),
    ("Reno to Vegas on Wed 9th, Thu 10th, Fri 11th of March, me and my wife",
     {"date": _days("2022-03-09", "2022-03-11"), "days": 3}),
]


@_cases(WEEKDAY_DAY_LIST)
def test_a_list_of_days_with_their_weekdays(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- a list of days, the month said apart
#: "For our March trip: Thu 10th, Fri 11th, Sat 12th, Sun 13th": the list takes the month its sentence names; with no
#: month anywhere ("Mon 21st, Tue 22nd, Wed 23rd") the dates are asked but the length is the days listed
DAY_LIST_MONTH_APART = [
    ("For our March trip: Thu 10th, Fri 11th, Sat 12th, Sun 13th. Cleveland to Columbus, 3 of us.",
     {"date": _days("2022-03-10", "2022-03-13"), "days": 4}),
    ("Can we do: Wed 23rd, Thu 24th, Fri 25th, Sat 26th (March). From Milwaukee to Minneapolis. 2 people.",
     {"date": _days("2022-03-23", "2022-03-26"), "days": 4}),
    ("Please check these days for us: Mon 21st, Tue 22nd, Wed 23rd. Tulsa to Dallas, 2 of us.", {"date": ASK, "days": 3}),
    ("In March, the 7th, 8th and 9th, Boston to New York, solo", {"date": _days("2022-03-07", "2022-03-09"), "days": 3}),
    ("march trip from austin to dallas: 4th, 5th, 6th. two of us", {"date": _days("2022-03-04", "2022-03-06"), "days": 3}),
    ("Days: 18th, 19th, 20th. Seattle to Portland, 2 adults", {"date": ASK, "days": 3}),
    ("Denver to Phoenix. Any chance of the 11th, 12th, 13th and 14th? 2 people", {"date": ASK, "days": 4}),
    ("April, Fri 1st, Sat 2nd, Sun 3rd - Tampa to Miami, 2 people", {"date": _days("2022-04-01", "2022-04-03"), "days": 3}),
    ("We'd like Tue 15th, Wed 16th & Thu 17th please, Chicago to Detroit", {"date": ASK, "days": 3}),
    ("Houston to Austin in March on the 2nd, 3rd and 4th, 3 of us", {"date": _days("2022-03-02", "2022-03-04"), "days": 3}),
    ("Reno to Las Vegas, the 5th, 8th and 9th of ... sorry, just me", {"days": Right_or_ask(5)}),
]


@_cases(DAY_LIST_MONTH_APART)
def test_a_list_of_days_takes_the_month_said_apart(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- an airline's dates
#: "07MAR-10MAR", "25-27MAR", "14MAR-17MAR": a day glued to a three-letter month, as booking systems write it
AIRLINE_DATES = [
    ("Pax: 2 ADT + 1 INF\nRoute: ATL-MIA-ATL\nDates: 07MAR-10MAR\nBudget: 2500 USD",
     {"date": _days("2022-03-07", "2022-03-10"), "days": 4}),
    ("Pax: 3A\nRte: ELP-ABQ\nDates: 25-27MAR\nBudget: USD 1,000", {"date": _days("2022-03-25", "2022-03-27"), "days": 3}),
    ("PAX 2ADT\nDAL-HOU 14MAR-17MAR\nBUDGET USD2800", {"date": _days("2022-03-14", "2022-03-17"), "days": 4}),
    ("BOS-JFK 03MAR-05MAR 1ADT", {"date": _days("2022-03-03", "2022-03-05")}),
    ("SEA-PDX 30MAR-01APR, 2 pax", {"date": _days("2022-03-30", "2022-04-01"), "days": 3}),
    ("Chicago to Denver 11-13mar, 2 people", {"date": _days("2022-03-11", "2022-03-13")}),
    ("dates 20mar - 22mar, Miami to Orlando, me", {"date": _days("2022-03-20", "2022-03-22")}),
    ("Rte: PHX-LAS, 8MAR-10MAR, 1 adult", {"date": _days("2022-03-08", "2022-03-10")}),
    ("Houston to Austin 2APR-4APR two of us", {"date": _days("2022-04-02", "2022-04-04")}),
    ("MSP-DLH 1-3APR, 2 ADT", {"date": _days("2022-04-01", "2022-04-03"), "days": 3}),
    ("ATL-SAV 15MAR-15MAR", {"date": Right_or_ask(["2022-03-15"])}),
]


@_cases(AIRLINE_DATES)
def test_an_airlines_dates(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- overnights
#: "3 overnights", "two overnight stays": nights
OVERNIGHTS = [
    ("We make a trip from Columbus to Toledo with 3 overnights, from 18.03.2022. 4 persons.",
     {"days": 4, "date": _days("2022-03-18", "2022-03-21")}),
    ("Boston to New York, 2 overnights from March 10", {"days": 3}),
    ("two overnights in Savannah from Atlanta, arriving March 4", {"days": 3}),
    ("Denver to Aspen: 4 overnight stays starting March 7", {"days": 5}),
    ("Reno from Sacramento, 1 overnight stay on March 9", {"days": 2}),
    ("Seattle to Spokane, 3 overnight stays, from 14.03.", {"days": 4}),
    ("We want 5 overnights in Miami, from Tampa, starting 3/2", {"days": 6}),
    ("Dallas to Houston, three overnights from the 10th of March", {"days": 4}),
    ("Chicago to Detroit 2 overnight, March 20", {"days": 3}),
    ("Phoenix to Tucson with 2 overnights, 11.03.2022", {"days": 3, "date": _days("2022-03-11", "2022-03-13")}),
]


@_cases(OVERNIGHTS)
def test_overnights_are_nights(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- a chat's speaker labels
#: "Me: ... march 3-5?\nMe: wait no, march 4-6": a label that opens several lines is who speaks, not part of what is said,
#: so a correction at the start of a line takes back the line before
CHAT_LABELS = [
    ("Me: can we do denver to phoenix march 3-5?\nMe: wait no, march 4-6\nMe: 2 people, $1300",
     {"date": _days("2022-03-04", "2022-03-06")}),
    ("me: boston to nyc march 10-12?\nme: sorry, march 11-13\nme: solo", {"date": _days("2022-03-11", "2022-03-13")}),
    ("Jo: Chicago to Detroit, March 3-5?\nJo: no wait, March 4-6\nJo: two of us", {"date": _days("2022-03-04", "2022-03-06")}),
    ("Me: seattle to portland\nMe: march 8-10\nMe: actually march 9-11", {"date": _days("2022-03-09", "2022-03-11")}),
    ("Ana: Miami to Orlando?\nAna: wait no, Miami to Tampa\nAna: March 2-4", {"org": "Miami", "dest": "Tampa"}),
    ("Me: dallas to austin march 5-7?\nMe: 2 people\nMe: budget 900", {"date": _days("2022-03-05", "2022-03-07"),
                                                                      "org": "Dallas", "dest": "Austin"}),
    ("Me: Reno to Las Vegas?\nMe: oops, Reno to Sacramento\nMe: march 20-22", {"dest": "Sacramento"}),
    ("Tom: Denver to Phoenix, March 14-16?\nTom: correction: March 15-17\nTom: 3 of us",
     {"date": _days("2022-03-15", "2022-03-17")}),
    ("Me: nashville from memphis march 1-3?\nMe: make that march 2-4", {"date": _days("2022-03-02", "2022-03-04")}),
    ("Me: houston to san antonio?\nMe: no wait, houston to austin\nMe: march 18-20, 2 ppl",
     {"org": "Houston", "dest": "Austin"}),
    ("From: Chicago\nTo: Denver\nDates: March 3-5", {"org": "Chicago", "dest": "Denver",
                                                     "date": _days("2022-03-03", "2022-03-05")}),
]


@_cases(CHAT_LABELS)
def test_a_chats_speaker_labels(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- a short weekday after a start word
#: "leaving Sat 5 March": "Sat" is the day, no place the database lacks, so the start said before stays the start
SHORT_WEEKDAY_IN_A_SLOT = [
    ("Hi, from Tallahassee to Jacksonville, leaving Sat 5 March, two nights. Me and my two kids (7 and 9).",
     {"org": "Tallahassee"}),
    ("Hello, from Boston to New York, leaving Fri 11 March for 3 days, 2 people", {"org": "Boston"}),
    ("Hi, from Denver to Phoenix, departing Mon 14 March, 3 nights, solo", {"org": "Denver"}),
    ("hi, from Tampa to Miami, leaving Thu 3 March, back Sun, me and my wife", {"org": "Tampa"}),
    ("Hey, from Dallas to Austin, leaving Wed 9 March, 2 nights, two of us", {"org": "Dallas"}),
    ("Hi, from Seattle to Portland, leaving Tue 22 March for 4 days, 3 people", {"org": "Seattle"}),
    ("Good morning, from Chicago to Detroit, leaving Sun 20 March, 2 nights, just me", {"org": "Chicago"}),
    ("Hi, from Atlanta to Savannah, departing Tues 15 March, 2 nights", {"org": "Atlanta"}),
    ("Hi, from Memphis to Nashville, leaving Thurs 24 March for 3 days, 2 adults", {"org": "Memphis"}),
    ("Hi, from Reno to Las Vegas, leaving Weds 16 March, 3 nights, me", {"org": "Reno"}),
]


@_cases(SHORT_WEEKDAY_IN_A_SLOT)
def test_a_short_weekday_after_a_start_word_is_no_place(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- "Hmm, no, ..." opening a sentence
#: "3 nights. Hmm, no, 2 nights is enough": a filler and a bare "no" opening a sentence take back the one before
FILLER_NO = [
    ("Nashville from Memphis arriving March 10 - 3 nights. Hmm, no, 2 nights is enough. Budget $600.",
     {"days": 3, "date": _days("2022-03-10", "2022-03-12")}),
    ("Boston to New York, 4 nights from March 3. Um, no, 3 nights.", {"days": 4}),
    ("Denver to Phoenix for 5 days from March 7. Hmm no, 4 days.", {"days": 4}),
    ("Dallas to Austin, 3 nights. Uh, no, make it 2 nights. From March 12.", {"days": 3}),
    ("Seattle to Portland from March 20, 2 nights. Oh, no, 3 nights please.", {"days": 4}),
    ("Tampa to Miami, 6 days from March 1. Hmm, no, 5 days.", {"days": 5}),
    ("Chicago to Detroit, arriving March 8, 4 nights. Er, no, 3 nights.", {"days": 4}),
    ("Reno to Las Vegas, 3 days from the 4th of March. Hmm, no. 2 days.", {"days": Right_or_ask(2)}),
    ("Atlanta to Savannah 2 nights from March 15. erm, no, 1 night stay.", {"days": 2}),
    ("Houston to San Antonio from March 5 for 4 days. Um no, 3 days is plenty.", {"days": 3}),
    ("Miami to Orlando, 3 nights from March 2. Hmm, no pets though.", {"days": 4}),
]


@_cases(FILLER_NO)
def test_a_filler_and_no_take_back_the_sentence_before(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- a stray day beside the dates read
#: "March 16-17, maybe from the 15th": the dates are asked for the stray day, and so is the length counted from them
#: (the audit flags both; before, the extractor read the audit's note text to find this case)
STRAY_DAY_BESIDE_DATES = [
    ("Boston to New York March 16-17, maybe from the 15th, 2 people, $900", {"days": ASK, "date": ASK}),
    ("Boston to New York March 16 to 17 (the 15th if possible), 2 people, $900", {"days": ASK, "date": ASK}),
    ("Chicago to Detroit, March 9 to 10, 12th works too, 2 people, $800", {"days": ASK, "date": ASK}),
    ("Chicago to Detroit, march 9-10 or 11th, 2 people, $800", {"days": ASK, "date": ASK}),
    ("Denver to Phoenix March 22-23, or the 24th, just me, $700", {"days": ASK, "date": ASK}),
    ("Seattle to Portland, March 5 to 6, perhaps the 4th as well, 2 adults, $600", {"days": ASK, "date": ASK}),
    ("Tampa to Miami 3/10-3/11, the 12th could work too, me and my wife, $1,000", {"days": ASK, "date": ASK}),
    ("Dallas to Austin, March 18 to 19, unless the 20th is cheaper, 3 of us, $1,200", {"days": ASK, "date": ASK}),
    ("Atlanta to Savannah March 7-8, maybe the 9th, 2 people, budget 900", {"days": ASK, "date": ASK}),
    ("Houston to San Antonio, March 14 to 15 or the 16th, solo, $500", {"days": ASK, "date": ASK}),
]


@_cases(STRAY_DAY_BESIDE_DATES)
def test_a_length_counted_from_dates_asked_for_a_stray_day_is_asked(tp, q, want):
    check(tp, q, **want)

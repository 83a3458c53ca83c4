"""Author H's misses on the traveller count and the budget, read as classes (round 7).

Each class was named from one miss of `voices_h.jsonl` (silent ones first) and written out as ten or more
other phrasings (other words, orders, typos, registers) *before* the fix; the fix is a general mechanism, one
table entry or one small rule. ``ASK`` = the field must be flagged; ``Right_or_ask(v)`` = ``v`` or flagged; any
other value must be read exactly (see tests/extract/test_classes.py).
"""

from __future__ import annotations

import pytest

from tests.extract.test_classes import ASK, Right_or_ask, _cases, check

pytestmark = pytest.mark.shared

# ---------------------------------------------------------------- a line break ends a form's line
#: "Dates: 3/9-3/11\nPax: 2": the last number of one line and the label that opens the next are not "11 pax"
LINE_ENDS = [
    ("Origin: Orlando\nDestination: Atlanta\nDates: 3/9-3/11\nPax: 2\nBudget: $400 per person",
     {"people_number": 2, "budget": 800}),
    ("From: Boston\nTo: Miami\nWhen: 3/8-3/11\nPAX: 1\nBudget: $1.2k", {"people_number": 1, "budget": 1200}),
    ("Origin: Charlotte\nDates: March 25-27\nPax: 3\nBudget (per person): $450",
     {"people_number": 3, "budget": 1350}),
    ("Route: Denver - Austin\nDates: March 10-13\nTravellers: 4\nBudget: $3,000",
     {"people_number": 4, "budget": 3000}),
    ("route: chicago to detroit\ndates: 3/4-3/6\nguests: 2\nbudget: 900", {"people_number": 2, "budget": 900}),
    ("Trip: Seattle > Portland\nMarch 14 - 16\nPeople: 3\nMoney: $1,500 total", {"people_number": 3}),
    ("Dallas to Houston\nMar 20-22\nPersons: 2\nBudget: USD 1,000", {"people_number": 2, "budget": 1000}),
    ("FROM: ATL\nTO: SAV\nDATES: 3/5-3/7\nTRAVELERS: 5\nBUDGET: $2,500", {"people_number": 5, "budget": 2500}),
    ("Origin: Phoenix\nDest: Tucson\nDates: 3/2 - 3/4\nPax: 2 \nBudget: 300 each", {"people_number": 2, "budget": 600}),
    ("Leaving: Tampa\nGoing: Orlando\nDates: March 11-13\nPassengers: 3\nBudget: $1,800",
     {"people_number": 3, "budget": 1800}),
    ("Start: Reno\nEnd: Sacramento\n3/16-3/18\nNumber of travellers: 2\nBudget: 700",
     {"people_number": 2, "budget": 700}),
]


@_cases(LINE_ENDS)
def test_a_line_break_ends_a_forms_line(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- passenger codes
#: "Pax: 2A 1C", "2 ADT + 1 INF", "PAX 2ADT 1CHD(8) 1INF", "Pax: 3A": a booking agent's codes for adults,
#: children and infants, summed
PASSENGER_CODES = [
    ("Origin: Denver\nDestination: Austin\nDates: 15-18 Mar 2022\nPax: 2A 1C\nBudget: USD 3,100", {"people_number": 3}),
    ("Pax: 1A 2C (kids 10 and 12)\nFrom: Little Rock\nTo: Memphis\nDates: 18-20 Mar", {"people_number": 3}),
    ("Pax: 2 ADT + 1 INF\nRoute: ATL-MIA-ATL\nDates: 07MAR-10MAR\nBudget: 2500 USD", {"people_number": 3}),
    ("PAX 2ADT 1CHD(8) 1INF\nDAL-HOU 14MAR-17MAR\nBUDGET USD2800", {"people_number": 4}),
    ("Pax: 3A\nOrigin: Dallas\nDestination: Austin\nDates: 3/4 - 3/6", {"people_number": 3}),
    ("Pax: 2A 2C (infant + 7yo)\nOrigin: Minneapolis\nDest: Chicago\nDates: 3/12-3/16", {"people_number": 4}),
    ("pax 2a1c, boston to new york, march 4-6, $1,500", {"people_number": 3}),
    ("Pax: 4 ADT\nRoute: Seattle - Portland\nDates: 3/8-3/10", {"people_number": 4}),
    ("Passengers: 1 ADT, 1 CHD\nChicago to Detroit, March 3-5", {"people_number": 2}),
    ("Travellers: 2 adults 1 child\nPhoenix to San Diego, 3/18-3/20", {"people_number": 3}),
    ("Pax: 2A + 2C\nMiami to Orlando, March 9-11", {"people_number": 4}),
    ("PAX: 1 ADT 1 INF\nNEW ORLEANS - HOUSTON 12MAR-14MAR", {"people_number": 2}),
    ("Pax: 2A 1C (13)\nFrom: Little Rock\nTo: Dallas\nDates: 3/11-3/13\nBudget: 1,300", {"people_number": 3}),
]


@_cases(PASSENGER_CODES)
def test_passenger_codes(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- the writer counted inside a number
#: "12 members, myself included", "Ten of our members, myself among them": the writer is one of the number, not
#: one more
WRITER_AMONG = [
    ("The Hillside Garden Club (12 members, myself included) plans a 5-day tour of Virginia from Baltimore",
     {"people_number": 12}),
    ("Ten of our members, myself among them, would like a tour from Philadelphia to Boston, March 21-23",
     {"people_number": 10}),
    ("We are 6 colleagues, me included, Denver to Austin, March 3-5", {"people_number": 6}),
    ("a group of 8 friends, myself included, chicago to nashville 3/4-3/6", {"people_number": 8}),
    ("5 teachers (me among them) from Boston to New York, March 10-12", {"people_number": 5}),
    ("Twelve members, myself amongst them, Seattle to Portland, March 8-10", {"people_number": 12}),
    ("seven of our staff, myself included, are going from Dallas to Houston 3/20-3/22", {"people_number": 7}),
    ("3 coworkers incl. me, Miami to Orlando, March 9-11", {"people_number": 3}),
    ("our choir, 9 singers counting myself, Atlanta to Savannah, March 5-7", {"people_number": 9}),
    ("Four of us, including myself, Phoenix to Tucson, March 2-4", {"people_number": 4}),
    ("Our book club - 6 ladies, me included - from Omaha to Denver, March 19-22", {"people_number": 6}),
    ("11 retirees, myself included, from Tulsa to Dallas on March 14-16", {"people_number": 11}),
]


@_cases(WRITER_AMONG)
def test_the_writer_counted_inside_a_number(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- money: an amount times a number
#: "Budget 2x 300 dollar", "300 x 2", "2 × $450": the writer multiplies it out; the budget is the product
TIMES = [
    ("Hi! We are 2 Dutch girls. From 25 till 27 March Madison to Milwaukee. Budget 2x 300 dollar.",
     {"budget": 600}),
    ("Boston to Chicago March 3-5, two of us, budget 2 x $400", {"budget": 800}),
    ("me and my wife, denver to austin 3/10-3/12, 300x2 dollars", {"budget": 600}),
    ("Seattle to Portland, March 8-10, 3 people, budget: 3 × $500", {"budget": 1500}),
    ("Dallas to Houston, 3/20-3/22, 4 of us, money 4x250 usd", {"budget": 1000}),
    ("We are three, Miami to Orlando, March 9-11, budget $350 x 3", {"budget": 1050}),
    ("2 persons, Chicago to Detroit 10-12 March, budget 2 * 450 dollars", {"budget": 900}),
    ("Phoenix to Tucson 3/2-3/4, me and my sister, we have 2x 500 euro", {"budget": Right_or_ask(1000)}),
    ("Atlanta to Savannah, March 5-7, 2 adults, our budget is 2 x 700 USD", {"budget": 1400}),
    ("Tampa to Miami 3/11-3/13 for 3, budget 3x $200", {"budget": 600}),
    ("Austin to El Paso, March 5-7, 2 people, $150 x 2 nights for the hotel, total budget $900", {"budget": 900}),
]


@_cases(TIMES)
def test_an_amount_times_a_number(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- quoted old plans
#: a reply above a quoted message ("> …", "On … wrote:", "Original message"): the quoted text is the old plan; the
#: reply's count replaces it, a reply that names no one keeps it, and a reply that changes who goes is asked
QUOTED = [
    ("Hi Karen,\n\nSmall change: we're now going Mar 24-26 instead, everything else the same.\n\nThanks, Bill\n\n"
     "> On Mon, Mar 7, 2022 at 9:14 AM Bill Ortiz wrote:\n> Hi Karen, my wife and I would like to go from Seattle to "
     "San Diego March 10-12. Budget is $2,400 all in.", {"people_number": 2}),
    ("Dates move to March 20-22, rest the same.\n\n> On Tue, Mar 1, 2022, Ann Price wrote:\n> Me and my two sisters, "
     "Boston to Chicago, March 3-5, $1,800", {"people_number": 3}),
    ("Same trip but Austin instead of Dallas please.\n\n-----Original Message-----\nFrom: Joe Ruiz\nSent: Friday\n"
     "Houston to Dallas for me and my son, March 8-10, $900", {"people_number": 2}),
    ("Can we make it 3/14-3/16?\n\n> Mon, 7 Mar 2022, Lee wrote:\n> the three of us, seattle to portland, 3/8-3/10",
     {"people_number": 3}),
    ("Adding Grandma to the trip - she's coming too.\n\n> Hi, me, my husband and our 3 kids (11, 13, 15) from Omaha "
     "to Denver, March 19-22, $2,000.", {"people_number": Right_or_ask(6)}),
    ("Hi again - my brother is in, so add one person. Everything else per below.\n\n> Mon, 14 Mar 2022, Ana wrote:\n"
     "> Me and my husband, San Antonio to Corpus Christi, 25-27 March, $1,000 total.", {"people_number": ASK}),
    ("Update: I can't come any more, but Sarah and Tim still want to go. Same plan otherwise.\n\n> On Sat, Mar 5, "
     "2022, Kim wrote:\n> Sarah, Tim and I from Boise to Seattle, Mar 25-28, $1,800 total.",
     {"people_number": Right_or_ask(2)}),
    ("OK final numbers: 5 going, not 6. Still $350 each.\n\n> From: Ray\n> Sent: Thursday, March 3, 2022\n> Let's "
     "book Indianapolis to Louisville for 6 of us, March 18-20, $350 each.", {"people_number": Right_or_ask(5)}),
    ("We're bringing the grandkids after all (ages 6 and 8) - so 4 of us. All else unchanged.\n\n> Dear agent, my "
     "husband and I would like to travel from Albuquerque to Santa Fe, March 8-10, budget $1,000.",
     {"people_number": Right_or_ask(4)}),
    ("Hi Jess, let's stay with Denver. Rest as in my last mail.\n\n> On Fri, Mar 4, 2022, Sam Lee wrote:\n> Hi Jess, "
     "Albuquerque to Denver for me and two colleagues, 16-18 March, $2,100.", {"people_number": Right_or_ask(3)}),
    ("Please change the budget to $1,500, nothing else.\n\n> On Sun, Mar 6, 2022 at 10:02 PM Dana Kerr wrote:\n"
     "> Phoenix to Tucson for me and my partner, March 2-4, $1,200", {"people_number": 2}),
    ("One of us dropped out, sorry!\n\n> On Wed, Mar 9, 2022, Jo wrote:\n> Four of us from Tampa to Miami, 3/11-3/13",
     {"people_number": ASK}),
]


@_cases(QUOTED)
def test_a_quoted_old_plan(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- the name a message greets
#: "Hi Karen, my wife and I …": the name after a greeting is whom the request is written to, no traveller
GREETED_NAME = [
    ("Hi Karen, my wife and I would like to go from Seattle to San Diego March 10-12.", {"people_number": 2}),
    ("Hello Tom, me and my son want Houston to Dallas, March 8-10", {"people_number": 2}),
    ("Dear Margaret, my husband and I hope to travel from Boston to New York, 4-6 March", {"people_number": 2}),
    ("Hey Jess, me, my sister and our mom, Denver to Austin 3/10-3/12", {"people_number": 3}),
    ("Hiya Siobhan, myself and my two lads fancy Chicago from Detroit, 14-16 March", {"people_number": 3}),
    ("Morning Raj, I and my colleague need Dallas to Austin on March 3-5", {"people_number": 2}),
    ("Hi Deb! My partner and I want Phoenix to Tucson, March 2-4", {"people_number": 2}),
    ("Good morning Linda, my wife, our daughter and I would like Miami to Orlando, March 9-11", {"people_number": 3}),
    ("Hello Mr. Park, my mother and I, Atlanta to Savannah, March 5-7", {"people_number": 2}),
    ("Hi Ron,\nplease book Phoenix to Flagstaff for Pat and Sue, March 21-23", {"people_number": Right_or_ask(2)}),
    ("Hi Karen, Bill and I want Reno to Sacramento, 3/16-3/18", {"people_number": 2}),
]


@_cases(GREETED_NAME)
def test_the_name_a_message_greets(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- a form's count label in Dutch, German, French, Spanish
#: "Personen: 2" beside "Vertrek / Departure": a form's label for how many travel, in the writer's language
FOREIGN_LABELS = [
    ("Vertrek / Departure: Seattle\nBestemming / Destination: Anchorage\nDatum: 14-03-2022 t/m 17-03-2022\n"
     "Personen: 2\nBudget: 3.000 USD", {"people_number": 2}),
    ("Abflug: Boston\nZiel: New York\nDatum: 4.-6.3.2022\nPersonen: 3", {"people_number": 3}),
    ("Reizigers: 4\nVan: Chicago\nNaar: Detroit\n10-12 maart", {"people_number": 4}),
    ("Reisende: 2, Denver nach Austin, 10.-12.03.2022", {"people_number": 2}),
    ("Personnes : 2\nDépart : Miami\nArrivée : Orlando\n9-11 mars", {"people_number": 2}),
    ("Personas: 5\nOrigen: Dallas\nDestino: Houston\n20-22 marzo", {"people_number": 5}),
    ("Anzahl Personen: 4\nvon Seattle nach Portland, 8.-10.3.", {"people_number": 4}),
    ("Aantal personen: 3 - Tampa naar Miami, 11-13 maart", {"people_number": 3}),
    ("Erwachsene: 2, Kinder: 1\nPhoenix - Tucson, 2.-4.3.2022", {"people_number": 3}),
    ("Volwassenen: 2\nKinderen: 2\nAtlanta naar Savannah 5-7 maart", {"people_number": 4}),
    ("Personen: 2 (mijn vrouw en ik)\nReno naar Sacramento, 16-18 maart", {"people_number": 2}),
]


@_cases(FOREIGN_LABELS)
def test_a_forms_count_label_in_other_languages(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- "N in number"
#: "The Peoria Senior Singers, fourteen in number": a group's size said with "in number" / "strong"
IN_NUMBER = [
    ("The Peoria Senior Singers, fourteen in number (I shall not be travelling), wish to go from Peoria to Chicago, "
     "March 26-27", {"people_number": 14}),
    ("Our walking club, twelve in number, would like Boston to New York, March 4-6", {"people_number": 12}),
    ("We are a party eight in number travelling Denver to Austin, March 10-12", {"people_number": 8}),
    ("The choir, 20 in number, hopes to travel from Atlanta to Savannah, 5-7 March", {"people_number": 20}),
    ("The team, six in number, from Dallas to Houston, 3/20-3/22", {"people_number": 6}),
    ("Our family, five in number, Seattle to Portland March 8-10", {"people_number": 5}),
    ("The delegation (seven in number) travels from Chicago to Detroit on 10-12 March", {"people_number": 7}),
    ("my book club, 9 strong, wants Miami to Orlando, March 9-11", {"people_number": 9}),
    ("The committee, ten strong, Phoenix to Tucson, March 2-4", {"people_number": 10}),
    ("Our gang - 4 strong - tampa to miami 3/11-3/13", {"people_number": 4}),
    ("The Elm Street quilters, three in number, Reno to Sacramento, 16-18 March", {"people_number": 3}),
]


@_cases(IN_NUMBER)
def test_n_in_number(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- a companion drops out, then the new count
#: "My husband and I … Update: my husband can't come after all, so it's just me": the count said after the
#: companion drops out replaces the first
DROPS_OUT = [
    ("Hello! My husband and I were planning Dallas to Houston, March 28-30, $1,000 budget. Update: my husband can't "
     "come after all, so it's just me.", {"people_number": 1}),
    ("Hi, booking me, my husband and our baby from Dayton to Columbus, 21-23 March, $900. Update: my husband can't "
     "come after all - it'll be just me and the baby.", {"people_number": 2}),
    ("me and my sister, boston to nyc 3/4-3/6. she cant make it now so just me", {"people_number": 1}),
    ("My wife and I, Seattle to Portland, March 8-10. Sadly my wife can't come, so solo.", {"people_number": 1}),
    ("Me, my brother and my dad from Chicago to Detroit, 10-12 March. My dad dropped out, so just me and my brother.",
     {"people_number": 2}),
    ("Denver to Austin 3/10-3/12 for me and my gf. update: gf bailed, it's only me now", {"people_number": 1}),
    ("Three of us, Phoenix to Tucson, March 2-4. Actually my friend cancelled, so it's me and my cousin.",
     {"people_number": 2}),
    ("me + bf, tampa to miami 3/11-3/13. nvm he can't make it, solo trip", {"people_number": 1}),
    ("Hi, my mum and I want Atlanta to Savannah, March 5-7. Mum can't come any more so it'll be myself alone.",
     {"people_number": 1}),
    ("My partner and I from Reno to Sacramento, 3/16-3/18. My partner can't come after all.",
     {"people_number": ASK}),
    ("Me and my two kids (5 and 8), Miami to Orlando, March 9-11. Their dad can't come.", {"people_number": 3}),
    ("Me + boyfriend + his brother (the other brother isn't coming). Chicago to Milwaukee, 3/19-3/20",
     {"people_number": 3}),
    ("Me and my husband and my mother, San Jose to Los Angeles, March 17-20. My mother cannot go on planes.",
     {"people_number": 3}),
]


@_cases(DROPS_OUT)
def test_a_companion_drops_out_then_the_new_count(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- British and Irish words for a partner
#: "myself and herself", "Me and herself", "my fella and I", "me and the better half": a partner in British and
#: Irish English; "herself" after a verb or beside a named person is no one more ("herself" for a partner stays
#: asked: read as a person, it misread "going … by herself")
PARTNER_WORDS = [
    ("Hi, myself and herself are looking to go from Boston to New York, Friday 4th to Monday 7th March",
     {"people_number": Right_or_ask(2)}),
    ("Me and herself want to see the Big Easy, flying from Memphis, 17th to 20th March", {"people_number": Right_or_ask(2)}),
    ("Hiya, my fella and I fancy a little holiday from Houston to New Orleans, 24-26 March", {"people_number": 2}),
    ("me and my fella, Boston to Chicago, March 3-5", {"people_number": 2}),
    ("Myself and himself would like Dallas to Austin, 10-12 March", {"people_number": Right_or_ask(2)}),
    ("me and my bloke, Denver to Austin, 3/10-3/12", {"people_number": 2}),
    ("Me, herself and the two young lads, Seattle to Portland, 8-10 March", {"people_number": Right_or_ask(4)}),
    ("Me and the better half, Atlanta to Savannah, March 5-7", {"people_number": 2}),
    ("My wife and I, Phoenix to Tucson, March 2-4. She'll drive herself there.", {"people_number": 2}),
    ("Just me, Miami to Orlando, March 9-11. I'll enjoy myself.", {"people_number": 1}),
    ("My mum and I, Tampa to Miami 11-13 March; mum herself doesn't fly", {"people_number": 2}),
]


@_cases(PARTNER_WORDS)
def test_british_and_irish_words_for_a_partner(tp, q, want):
    check(tp, q, **want)

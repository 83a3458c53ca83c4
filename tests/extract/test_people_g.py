"""Author G's misses on the traveller count, read as classes (round 6).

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

# ---------------------------------------------------------------- people: a total after the list it restates
#: "I want trip to Boston with my friend, 2 persons", "me and my wife and my sister, 3 people": the total after a
#: comma restates the list, it is not more people
TOTAL_AFTER_LIST = [
    ("Me, my husband and our son, 3 people, Denver to Austin, March 3-5", {"people_number": 3}),
    ("I travel with my colleague, 2 persons, from Boston to Chicago, 10-12 March", {"people_number": 2}),
    ("me + my bf, 2 pax, miami to tampa 3/4-3/6", {"people_number": 2}),
    ("My sister and her husband and me, three people, Seattle to Portland, March 8-10", {"people_number": 3}),
    ("with my mom, 2 travelers, Dallas to Houston, March 11-13", {"people_number": 2}),
    ("my parents and I, 3 guests, Chicago to Nashville, March 14-16", {"people_number": 3}),
    ("Me and my two brothers, 3 ppl, Phoenix to San Diego, 3/18-3/20", {"people_number": 3}),
    ("I go with my wife and our daughter, 3 persons. Atlanta to Savannah, March 20-22", {"people_number": 3}),
    ("me and my friends, 5 people, Tampa to Orlando, March 2-4", {"people_number": 5}),
    ("My wife, my mother-in-law and I, 3 people in all, Austin to El Paso, March 5-7", {"people_number": 3}),
    ("me and my wife, 3 people, Reno to Sacramento, March 9-11", {"people_number": ASK}),
]


@_cases(TOTAL_AFTER_LIST)
def test_a_total_after_the_list_restates_it(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- people: companion words the tables lacked
#: "Me, my tita and my lola", "my two young'uns", "our grandbaby", "my 2 stepkids", "me + 3 bros", "me + hon",
#: "me and my old lady", "me + 2 classics profs", "our two foster kids": words for companions (Filipino family
#: words, dialect, step- and foster families, nicknames) and a describing word between a number and the companions
COMPANION_WORDS = [
    ("Me, my tito and my lola, Honolulu from Los Angeles, March 9-13", {"people_number": 3}),
    ("me and my titas (2 of them) from Seattle to Las Vegas 3/4-3/6", {"people_number": 3}),
    ("taking my two young'uns and my husband from Tulsa to Dallas, March 4-6", {"people_number": 4}),
    ("Me and our grandbaby, Jackson to New Orleans, March 7-9", {"people_number": 2}),
    ("me, my wife and my 3 stepkids, Houston to Austin, March 10-13", {"people_number": 5}),
    ("me + 2 bros, denver to vegas 3/11-3/13", {"people_number": 3}),
    ("me + hun, Phoenix to Flagstaff, March 4-6", {"people_number": 2}),
    ("me and my old man, Gainesville to Orlando, March 7-10", {"people_number": 2}),
    ("me + 3 college profs, Philadelphia to Boston, March 15-17", {"people_number": 4}),
    ("me and my husband + our three foster kids (4, 6, 9), Columbus to Cleveland, March 21-23",
     {"people_number": 5}),
    ("me + 4 frat bros, waco to austin 3/18-3/19", {"people_number": 5}),
    ("me and my lolo, SF to Honolulu, March 2-6", {"people_number": 2}),
]


@_cases(COMPANION_WORDS)
def test_companion_words(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- people: "plus one"
#: "me plus one 300 max": the writer and one more, whatever follows the number
PLUS_ONE = [
    ("rochester to albany march 26-27 me plus one 400 max", {"people_number": 2}),
    ("me +1, boston to nyc 3/4-3/6", {"people_number": 2}),
    ("Me plus one, Dallas to Austin, March 9-11", {"people_number": 2}),
    ("me and a plus one, chicago to detroit march 3-5", {"people_number": 2}),
    ("myself plus one 500 bucks tampa to miami 3/8-3/10", {"people_number": 2}),
    ("me plus 2 600 total denver to boulder 3/12-3/14", {"people_number": 3}),
    ("me + 1 3/14-3/16 seattle to portland", {"people_number": 2}),
    ("Just me plus one. Miami to Orlando, March 5-7", {"people_number": 2}),
    ("me and my plus-one, Austin to Houston, March 20-22", {"people_number": 2}),
    ("me + one 800 dollars phoenix to tucson 3/2-3/4", {"people_number": 2}),
]


@_cases(PLUS_ONE)
def test_plus_one(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- people: a companion said again
#: "me + the twins + hubby, twins are 3": a relation said again after a comma (to give an age) is the same people
SAID_AGAIN = [
    ("me + the twins + my husband, twins are 4, Des Moines to Omaha 3/4-3/5", {"people_number": 4}),
    ("me, my son and my wife, my son is 7, Denver to Austin March 3-5", {"people_number": 3}),
    ("me and the twins, the twins are 8, Tampa to Orlando, March 2-4", {"people_number": 3}),
    ("my wife, my daughter and I - daughter is 12 - Boston to Chicago, March 8-10", {"people_number": 3}),
    ("me + my mom + my grandma, grandma is 80, Dallas to Houston, March 11-13", {"people_number": 3}),
    ("me, hubby and the kids (2), the kids are 5 and 7, Seattle to Portland, March 14-16",
     {"people_number": Right_or_ask(4)}),  # "the kids (2)" is asked by the round-3 rule
    ("Me and my 2 sons, sons are 13 and 15, Phoenix to San Diego, March 18-20", {"people_number": 3}),
    ("me + the triplets + my wife, triplets are 6, Miami to Atlanta, March 20-22", {"people_number": 5}),
    ("me and my dad, dad is 70, Reno to Sacramento March 9-11", {"people_number": 2}),
    ("me, my sister and my niece, niece is 11, Austin to El Paso, March 5-7", {"people_number": 3}),
]


@_cases(SAID_AGAIN)
def test_a_companion_said_again_is_the_same(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- people: "<group> is N"
#: "the whole crew of us is 6", "Our barkada is 6": a group word, then "is" and a number, is the total
GROUP_IS_N = [
    ("the whole gang of us is 5, Columbus to Nashville, March 25-27", {"people_number": 5}),
    ("Our group is 4, Denver to Austin, March 3-5", {"people_number": 4}),
    ("our barkada is 7 po, LA to San Francisco, March 18-21", {"people_number": 7}),
    ("the crew is 6 people, Tampa to Miami 3/4-3/6", {"people_number": 6}),
    ("My family is 3, Boston to Chicago, March 8-10", {"people_number": 3}),
    ("our party is five, Seattle to Portland, March 11-13", {"people_number": 5}),
    ("the squad is 4 this time, dallas to houston 3/14-3/16", {"people_number": 4}),
    ("Need 3 days in San Diego from Phoenix starting March 14, the whole crew of us is 8", {"people_number": 8}),
    ("our team is 9, Atlanta to Savannah, March 20-22", {"people_number": 9}),
    ("the fam is 4 of us, Miami to Orlando, March 2-4", {"people_number": 4}),
]


@_cases(GROUP_IS_N)
def test_a_group_is_n(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- people: a part of the group said with "of us"
#: "4 of us … one of us has a cat coming": "one of us" with a verb is some of the group, not its size
PART_OF_US = [
    ("5 of us Denver to Austin 3/9-3/11, one of us has a dog", {"people_number": 5}),
    ("there are 3 of us, two of us need a ground floor, Boston to Chicago, March 8-10", {"people_number": 3}),
    ("the four of us, Tampa to Miami, March 2-4. One of us uses a wheelchair", {"people_number": 4}),
    ("6 of us going Dallas to Houston 3/14-3/16; one of us brings a baby monitor lol", {"people_number": 6}),
    ("we're 4, Seattle to Portland March 11-13, one of us has a peanut allergy", {"people_number": 4}),
    ("3 of us, Phoenix to San Diego, March 18-20. One of us owns a cat who comes along", {"people_number": 3}),
    ("all 5 of us, Atlanta to Savannah, March 20-22; two of us had covid so nothing crazy", {"people_number": 5}),
    ("Miami to Orlando, 3/4-3/6, the 2 of us, one of us wants a pool", {"people_number": 2}),
    ("7 of us Austin to El Paso, March 5-7, one of us gets carsick", {"people_number": 7}),
    ("Chicago to Nashville, March 14-16, four of us, one of us requires a ground floor room", {"people_number": 4}),
]


@_cases(PART_OF_US)
def test_a_part_of_the_group_is_not_its_size(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- people: a booking for others, "N of them"
#: "booking for my parents and my tita, 3 of them, i will not go": the count of those the writer books for
FOR_THEM = [
    ("booking for my mom, my dad and my aunt, 3 of them, i will not go. Seattle to Los Angeles, March 10-14",
     {"people_number": 3}),
    ("I'm booking for my two sons and their friend, 3 of them, I won't go. Denver to Austin, March 3-5",
     {"people_number": 3}),
    ("this is for my grandparents and my uncle, 3 of them; I will not go. Boston to Chicago, March 8-10",
     {"people_number": 3}),
    ("for my sister and her kids, 4 of them, i won't go myself. Tampa to Miami 3/4-3/6", {"people_number": Right_or_ask(4)}),
    ("Planning for my in-laws, the 2 of them, I will not be going. Dallas to Houston March 11-13",
     {"people_number": 2}),
    ("arranging for my parents and my cousin, 3 of them, I'm not going. Phoenix to San Diego, March 18-20",
     {"people_number": 3}),
    ("booking for my daughter and her friends, 5 of them, I won't go. Atlanta to Savannah, March 20-22",
     {"people_number": Right_or_ask(5)}),  # her friends are 5, or all of them?
    ("trip for my mom and her sisters, 4 of them, not me. Miami to Orlando, March 2-4",
     {"people_number": Right_or_ask(4)}),
    ("for my boss and his team, 6 of them, i will not go. Austin to El Paso, March 5-7",
     {"people_number": Right_or_ask(6)}),
    ("booking for my brother and his wife and kid, 3 of them, I won't go. Reno to Sacramento, March 9-11",
     {"people_number": 3}),
]


@_cases(FOR_THEM)
def test_a_booking_for_others_counts_them(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- people: a greeting is no companion
#: "Hey folks, me and my girlfriend …": whom the request greets does not travel
GREETING = [
    ("Hey folks, me and my girlfriend are from Boise. Looking at Seattle for 3 days from March 21", {"people_number": 2}),
    ("Hi friends! Me and my husband, Denver to Austin, March 3-5", {"people_number": 2}),
    ("Hello folks, my wife and I want Boston to Chicago, March 8-10", {"people_number": 2}),
    ("hey fam, me + my bf, miami to tampa 3/4-3/6", {"people_number": 2}),
    ("Hi team! me and my sister, Dallas to Houston, March 11-13", {"people_number": 2}),
    ("Howdy folks. Me, my wife and our son, Phoenix to San Diego, 3/18-3/20", {"people_number": 3}),
    ("Hey friends, just me and my mom, Atlanta to Savannah, March 20-22", {"people_number": 2}),
    ("Hiya folks! Me and my 2 kids (5 and 8), Tampa to Orlando, March 2-4", {"people_number": 3}),
    ("Good morning folks, me and my dad, Austin to El Paso, March 5-7", {"people_number": 2}),
    ("hello friends, me n my bro, reno to sacramento 3/9-3/11", {"people_number": 2}),
]


@_cases(GREETING)
def test_a_greeting_is_no_companion(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- people: a terse count between full stops
#: "k. boise to missoula. 3/18 3/19 3/20. 2. 700.": a small number standing alone between full stops is the count,
#: always to confirm
TERSE_COUNT = [
    ("k. denver to boise. 3/4 3/5 3/6. 3. 900.", {"people_number": 3}),
    ("ok. austin to dallas. march 8-10. 2. 600.", {"people_number": 2}),
    ("tampa to miami. 3/11-3/13. 4. 1200.", {"people_number": 4}),
    ("Boston to Chicago. March 14-16. 2. $800.", {"people_number": 2}),
    ("seattle to portland. 3/2 3/3 3/4. 5. 2000.", {"people_number": 5}),
    ("k. phoenix to tucson. mar 18-20. 1. 400.", {"people_number": 1}),
    ("reno to sacramento. 3/9-3/11. 3. 750 total.", {"people_number": 3}),
    ("Miami to Orlando. March 20-22. 6. 3000.", {"people_number": 6}),
    ("dallas to houston. 3/5-3/7. 2. idk 500.", {"people_number": 2}),
    ("atlanta to savannah. march 25-27. 4. 1600 max.", {"people_number": 4}),
]


@_cases(TERSE_COUNT)
def test_a_terse_count_between_full_stops(tp, q, want):
    check(tp, q, people_number=ASK)  # a count read this way is always confirmed
    check(tp, q, **want)


def _sure(n):
    """The count, read with no question."""
    return {"people_number": n, "_sure": True}


def check_sure(tp, q, want):
    want = dict(want)
    sure = want.pop("_sure", False)
    check(tp, q, **want)
    if sure:
        f = parse_request(q, tp).fields["people_number"]
        assert not (f.uncertain or f.missing), f.note


# ---------------------------------------------------------------- people: no question where nothing speaks against
#: "Not my parents this time, just me and my sis", "Hello my friend, I want … with my brother and his wife": a
#: companion word after a greeting or a negation, past a possessive, names no one travelling
NOT_MY = [
    ("Not my parents this time, just me and my sister. LA to Sacramento, March 10-13", _sure(2)),
    ("Hello my friend, I want to go with my wife from Houston to Miami, March 8-11", _sure(2)),
    ("not my kids this time lol, me and hubby, Tampa to Orlando, March 2-4", _sure(2)),
    ("Hi my friends! Me and my mom, Dallas to Houston, March 11-13", _sure(2)),
    ("No my husband is not coming. Me and my sister, Boston to Chicago, March 8-10", _sure(2)),
    ("without my wife this time: me and my two sons, Denver to Austin, March 3-5", _sure(3)),
    ("Dear my friend, I travel with my cousin from Seattle to Portland, March 11-13", _sure(2)),
    ("hey my dude, me + my gf, miami to tampa 3/4-3/6", _sure(2)),
    ("I am a student. I go with my 2 friends from Boston to New York, March 14-16", _sure(3)),
    ("I'm a teacher, going with my husband, Phoenix to San Diego, March 18-20", _sure(2)),
]

#: "me, my wife, and her mother … Her mom can't do stairs", "me + hubby + my parents … mom can't do planes": a
#: companion named again by another word for the same person is counted already
SAME_PERSON = [
    ("me, my wife, and her mother, Knoxville to Chattanooga 3/12-3/13. Her mom can't do stairs", _sure(3)),
    ("me + hubby + my parents, san antonio to corpus 3/25-3/27, mom can't do planes", _sure(4)),
    ("Me and my father, Boston to Chicago, March 8-10. Dad uses a cane", _sure(2)),
    ("my husband and I, Denver to Austin, March 3-5; hubby snores so 2 beds", _sure(2)),
    ("me and my mom, Dallas to Houston, March 11-13, my mother is vegetarian", _sure(2)),
    ("me and my grandparents, Tampa to Miami 3/4-3/6, grandma needs a ground floor", _sure(3)),
    ("me, my wife and my mother-in-law, Seattle to Portland, March 11-13; my MIL walks slowly", _sure(3)),
    ("me and my dad, Phoenix to Tucson 3/2-3/4, my father wants a golf course", _sure(2)),
    ("the 3 of us (me, hubby, my MIL), Richmond to Norfolk, March 26-27", _sure(3)),
    ("Me and my parents, Atlanta to Savannah, March 20-22. My dad can't drive at night", _sure(3)),
]

#: "Carol's sister was gonna come but she's out": a companion who was to come and is not is no traveller
NOT_COMING_NOW = [
    ("Me & Carol, Tulsa to OKC, March 23-25. Carol's sister was gonna come but she's out", _sure(2)),
    ("the 3 of us, Richmond to Norfolk 3/26-3/27. Hubby's brother was gonna join but he's out", _sure(3)),
    ("me and my wife, Denver to Austin, March 3-5. My sister was going to come but can't make it", _sure(2)),
    ("just me and my son. my daughter was supposed to come but she has exams. Boston to Chicago, March 8-10",
     _sure(2)),
    ("me and my bf, miami to tampa 3/4-3/6, my cousin was gonna tag along but bailed", _sure(2)),
    ("2 of us, Dallas to Houston, March 11-13. My friend dropped out", _sure(2)),
    ("me + my mom, Seattle to Portland, March 11-13. my aunt was gonna come too but she's sick", _sure(2)),
    ("Me and my husband. Our son was going to join us but he can't. Phoenix to San Diego, March 18-20", _sure(2)),
    ("me and 2 friends, Atlanta to Savannah, March 20-22 (my brother was supposed to come, not anymore)", _sure(3)),
    ("me and my sister, Tampa to Orlando, March 2-4; my mom was gonna come but she's out", _sure(2)),
]


@_cases(NOT_MY + SAME_PERSON + NOT_COMING_NOW)
def test_no_question_where_nothing_speaks_against(tp, q, want):
    check_sure(tp, q, want)


# ---------------------------------------------------------------- people: how many, in parentheses, in a sentence
#: "his kids (he's got 3, all under 8)": the number in the parentheses after a plural companion is how many they are
HOW_MANY_IN_PARENS = [
    ("me, my sister and her kids (she's got 2), Denver to Austin, March 3-5", {"people_number": 4}),
    ("Me and my brother and his kids (he has 3), Boston to Chicago, March 8-10", {"people_number": 5}),
    ("my husband, me and our kids (we have 4, ages 3-12), Tampa to Orlando, March 2-4", {"people_number": 6}),
    ("me and my cousin and her boys (she's got two), Dallas to Houston, March 11-13", {"people_number": 4}),
    ("me, my friend and his children (he has 2, both under 10), Seattle to Portland, March 11-13",
     {"people_number": 4}),
    ("my wife and I and our grandkids (we've got 3), Phoenix to San Diego, March 18-20", {"people_number": 5}),
    ("Me, my sister, and her kids (there are 3), Atlanta to Savannah, March 20-22", {"people_number": 5}),
    ("me + my bro + his kids (he's got 2, 4 and 6 years old), Miami to Tampa 3/4-3/6", {"people_number": 4}),
    ("me and my aunt and her kids (she has three), Austin to El Paso, March 5-7", {"people_number": 5}),
    ("Me, hubby and the kids (we have 2), Reno to Sacramento, March 9-11", {"people_number": 4}),
    ("me and my brother (he has 2 dogs), Chicago to Nashville, March 14-16", {"people_number": 2}),
]


@_cases(HOW_MANY_IN_PARENS)
def test_how_many_in_parentheses(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- people: the writer organizes and stays
#: "Team offsite (I'm organizing, not going): 5 engineers San Jose to Portland": the writer is not one; the number
#: before the words for the people is how many, to confirm
ORGANIZER_STAYS = [
    ("Team offsite (I'm organizing, not going): 4 designers Boston to Chicago, March 8-10", {"people_number": 4}),
    ("I'm just booking, not going: 3 nurses from Denver to Austin, March 3-5", {"people_number": 3}),
    ("Sales trip (I won't go): 6 analysts, Dallas to Houston, March 11-13", {"people_number": 6}),
    ("I'm only organizing this one. 5 engineers, Tampa to Miami, 3/4-3/6", {"people_number": 5}),
    ("Not going myself - 2 interns, Seattle to Portland, March 11-13", {"people_number": Right_or_ask(2)}),
    ("I'm organizing, not going. 8 engineers, Phoenix to San Diego, March 18-20", {"people_number": 8}),
    ("retreat for 7 researchers (I'm planning, not going), Atlanta to Savannah, March 20-22", {"people_number": 7}),
    ("I'm just organizing: 3 photographers, Miami to Orlando, March 2-4", {"people_number": 3}),
    ("Offsite, I will not go: 4 developers from Austin to El Paso, March 5-7", {"people_number": 4}),
    ("I'm only booking it, 2 auditors, Reno to Sacramento, March 9-11", {"people_number": 2}),
]


@_cases(ORGANIZER_STAYS)
def test_the_organizer_stays(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- people: someone else goes alone
#: "Booking for hubby's work trip, he's going alone (I'm staying home w the kids)": one traveller, not the writer
GOES_ALONE = [
    ("Booking for my wife's work trip, she's going alone. Boston to Chicago, March 8-10", {"people_number": 1}),
    ("Trip for my dad, he's travelling by himself (I'm not going). Tampa to Miami 3/4-3/6", {"people_number": 1}),
    ("Booking for hubby's conference, he'll be going alone. Seattle to Portland, March 11-13", {"people_number": 1}),
    ("for my mom's trip, she is going solo. Dallas to Houston, March 11-13", {"people_number": 1}),
    ("it's my husband's trip, he's going on his own. Phoenix to San Diego, March 18-20", {"people_number": 1}),
    ("Booking for my daughter: she's going alone, Atlanta to Savannah, March 20-22", {"people_number": 1}),
    ("wife's girls trip is off, so she's going solo, Miami to Orlando, March 2-4", {"people_number": 1}),
    ("my brother's business trip - he is traveling alone - Austin to El Paso, March 5-7", {"people_number": 1}),
    ("Booking for the boss, she's flying alone, Reno to Sacramento, March 9-11", {"people_number": 1}),
    ("hubby's golf trip, he's going alone (I'm staying home w the kids). Chicago to Nashville, March 14-16",
     {"people_number": 1}),
]


@_cases(GOES_ALONE)
def test_someone_else_goes_alone(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- people: a count and its ages, then more companions
#: "Me and the kids — three of them, 5, 7, 10 — and their dad": the ages after "three of them" belong to the kids, and
#: the list goes on
OF_THEM_AGES_AND_MORE = [
    ("me and the boys, 2 of them, 6 and 9, and my husband, Denver to Austin, March 3-5", {"people_number": 4}),
    ("Me and my kids — three of them, 4, 8, 12 — and my mom. Tampa to Orlando, March 2-4", {"people_number": 5}),
    ("my grandkids, 2 of them, 5 and 7, and me and my wife, Dallas to Houston, March 11-13", {"people_number": 4}),
    ("me, the girls (3 of them, 6, 9, 11) and my sister, Seattle to Portland, March 11-13", {"people_number": 5}),
    ("me and the kids, all 3 of them, 2, 4 and 6, plus my husband, Phoenix to San Diego, March 18-20",
     {"people_number": 5}),
    ("the kids — 4 of them, 3, 5, 8, 10 — and me, Austin to El Paso, March 5-7", {"people_number": 5}),
    ("me and my nieces, 2 of them, 8 and 12, and my brother, Boston to Chicago, March 8-10", {"people_number": 4}),
    ("Me and the grandkids - three of them, 6, 8, 9 - and their grandpa, Reno to Sacramento, March 9-11",
     {"people_number": 5}),
    ("me, my kids (2 of them, 7 and 9) and my partner, Atlanta to Savannah, March 20-22", {"people_number": 4}),
    ("Me and the kids - 3 of them, 5, 7, 10 - and their dad, San Antonio to Houston, 3/14-3/18", {"people_number": 5}),
]

#: "plus my sister's kids (she's not coming) — 6 and 9 —": the ages after an aside in parentheses count the kids
AGES_AFTER_AN_ASIDE = [
    ("Me and my wife, plus my brother's kids (he's not coming) - 5 and 8 - Denver to Austin, March 3-5",
     {"people_number": 4}),
    ("me + hubby + my cousin's boys (she stays home) 7 and 10, Tampa to Miami, 3/4-3/6", {"people_number": 4}),
    ("My husband and I and our grandkids (their parents can't come) — 4 and 6 — Dallas to Houston, March 11-13",
     {"people_number": 4}),
    ("me and my friend's kids (she's working) - 9 and 11 - Seattle to Portland, March 11-13", {"people_number": 3}),
    ("me, my mom and my sister's girls (my sister has to work) 3 and 5, Phoenix to Tucson, 3/2-3/4",
     {"people_number": 4}),
    ("Me and my husband plus the kids (all ours) - 2 and 4 - Boston to Chicago, March 8-10", {"people_number": 4}),
    ("me + my sister's kids (she's away) 6 & 8, Miami to Orlando, March 2-4", {"people_number": 3}),
    ("me and wife, plus my brother's sons (he's deployed) - 10 and 12 - Reno to Sacramento, March 9-11",
     {"people_number": 4}),
    ("me and my daughter's kids (she's not coming) - 3 and 7 - Atlanta to Savannah, March 20-22", {"people_number": 3}),
    ("my wife, me, and my son's boys (he's busy) 4 and 9, Chicago to Nashville, March 14-16", {"people_number": 4}),
]


@_cases(OF_THEM_AGES_AND_MORE + AGES_AFTER_AN_ASIDE)
def test_ages_after_a_count_or_an_aside(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- people: "visiting" before the travellers
#: "a trip for our two visiting scholars (not me)": "visiting" after a number or a possessive describes the
#: travellers; "visiting my sister" still names a host
VISITING_TRAVELLERS = [
    ("I'm arranging a trip for our two visiting professors (not me), Boston to Chicago, March 8-10",
     {"people_number": 2}),
    ("booking for our 3 visiting students, Denver to Austin, March 3-5, I'm not going", {"people_number": 3}),
    ("for my two visiting cousins (I won't go), Tampa to Miami 3/4-3/6", {"people_number": 2}),
    ("Trip for our visiting scholar (not me), Seattle to Portland, March 11-13", {"people_number": 1}),
    ("our 4 visiting researchers need Dallas to Houston, March 11-13; I'm not going",
     {"people_number": Right_or_ask(4)}),
    ("the department's 2 visiting scholars, Phoenix to San Diego, March 18-20 (I stay behind)", {"people_number": 2}),
    ("for our two visiting friends from abroad, Atlanta to Savannah, March 20-22, not me", {"people_number": 2}),
    ("arranging travel for my visiting parents (I'm not going), Miami to Orlando, March 2-4", {"people_number": 2}),
    ("booking for our 5 visiting engineers (not me), Austin to El Paso, March 5-7", {"people_number": Right_or_ask(5)}),
    ("for the two visiting speakers, I won't go, Reno to Sacramento, March 9-11", {"people_number": Right_or_ask(2)}),
    ("we're visiting my sister in Denver, me and my wife, from Austin, March 3-5", {"people_number": 2}),
]


@_cases(VISITING_TRAVELLERS)
def test_visiting_before_the_travellers(tp, q, want):
    check(tp, q, **want)


#: "me, my roommate, and her bf. 3.": the count said again by itself, equal to the list, asks nothing; a different one
#: is asked
RESTATED_COUNT = [
    ("Ok so: me, my roommate, and her bf. 3. Denver to Colorado Springs, Mar 11-13. $600", _sure(3)),
    ("me, my wife and our son. 3. Boston to Chicago, March 8-10, $900", _sure(3)),
    ("me + my bro, 2, Tampa to Miami, 3/4-3/6, 500", _sure(2)),
    ("Me and my parents. 3. Seattle to Portland, March 11-13. $1,200", _sure(3)),
    ("my husband and I - 2 - Dallas to Houston, March 11-13, $700", _sure(2)),
    ("me, my sister, her husband: 3. Phoenix to San Diego, 3/18-3/20, 1000", _sure(3)),
    ("me and 3 friends. 4. Atlanta to Savannah, March 20-22, $1,600", _sure(4)),
    ("me + gf. 2. austin to el paso, march 5-7, 600", _sure(2)),
    ("Me, mom, dad. 3. Reno to Sacramento, March 9-11, $900", _sure(3)),
    ("me and my two kids (5, 8). 3. Miami to Orlando, March 2-4, $1,000", _sure(3)),
    ("me and my wife. 3. Boston to Chicago, March 8-10, $900", {"people_number": ASK}),
]


@_cases(RESTATED_COUNT)
def test_a_count_said_again_by_itself(tp, q, want):
    check_sure(tp, q, want)


#: "Me & 5 of the guys = 6", "me plus 5 = 6": the sum written out; the parts and the total agree, nothing to ask
SUM_WRITTEN_OUT = [
    ("me plus 4 = 5, chicago to miami, march 10-14", _sure(5)),
    ("Me & 3 of the guys = 4. Cleveland to Chicago, March 16-18", _sure(4)),
    ("me + 3 = 4, Denver to Austin, March 3-5", _sure(4)),
    ("me and 2 of the girls = 3, Tampa to Miami 3/4-3/6", _sure(3)),
    ("me + my wife + 2 kids = 4, Boston to Chicago, March 8-10", _sure(4)),
    ("me plus 2 = 3 people, Seattle to Portland, March 11-13", _sure(3)),
    ("Me & 4 of the boys = 5, Dallas to Houston, March 11-13", _sure(5)),
    ("me + 1 = 2. Phoenix to Tucson, 3/2-3/4", _sure(2)),
    ("me and 3 of the guys = 4 ppl, Atlanta to Savannah, March 20-22", _sure(4)),
    ("me + 5 of my coworkers = 6, Austin to El Paso, March 5-7", _sure(6)),
    ("me plus 5 = 7, Reno to Sacramento, March 9-11", {"people_number": ASK}),
]


@_cases(SUM_WRITTEN_OUT)
def test_a_sum_written_out(tp, q, want):
    check_sure(tp, q, want)


#: "we are in 4 (me, my husband and 2 friends)": "we are in N" is a count, as learners of English write it
WE_ARE_IN_N = [
    ("Hi, we are in 4 (me, my husband and 2 friends), New York to Washington, March 15-17", _sure(4)),
    ("We are in 3, me and my two sons, Boston to Chicago, March 8-10", _sure(3)),
    ("we are in 2, from Denver to Austin, March 3-5", _sure(2)),
    ("We're in 5 persons, Tampa to Miami, 3/4-3/6", _sure(5)),
    ("we are in 6 (three couples), Dallas to Houston, March 11-13", _sure(6)),
    ("Hello, we are in 2 (me and my wife). Seattle to Portland, March 11-13", _sure(2)),
    ("We are in 4 people, Phoenix to San Diego, March 18-20", _sure(4)),
    ("we are in three, Atlanta to Savannah, March 20-22", _sure(3)),
    ("We are in 2, my mother and me, Miami to Orlando, March 2-4", _sure(2)),
    ("We are in 4 adults, Austin to El Paso, March 5-7", _sure(4)),
    ("we're in 2 groups, Reno to Sacramento, March 9-11", {"people_number": ASK}),
    ("we are in 2 cars, me and 5 friends, Boise to Seattle, March 9-11", {"people_number": Right_or_ask(6)}),
]

#: "We are 2 peoples": the plural learners write is a word for everyone
PEOPLES = [
    ("Hi. We are 2 peoples, me and my friend. Seattle to San Francisco 3/22-3/24", _sure(2)),
    ("3 peoples from Boston to Chicago, March 8-10", _sure(3)),
    ("we are 4 peoples, Denver to Austin, March 3-5", _sure(4)),
    ("Trip for 2 peoples, Tampa to Miami, 3/4-3/6", _sure(2)),
    ("5 peoples going Dallas to Houston, March 11-13", _sure(5)),
    ("We are 3 peoples (me, my wife, my son), Seattle to Portland, March 11-13", _sure(3)),
    ("Two peoples, Phoenix to San Diego, March 18-20", _sure(2)),
    ("we are six peoples, Atlanta to Savannah, March 20-22", _sure(6)),
    ("For 2 peoples from Miami to Orlando, March 2-4", _sure(2)),
    ("4 peoples total, Austin to El Paso, March 5-7", _sure(4)),
]

#: "Booking for my Mom and Dad only, I will not join": the writer stays
WILL_NOT_JOIN = [
    ("Booking for my Mom and Dad only, I will not join. From San Diego to San Francisco, March 20-22", _sure(2)),
    ("for my two sons, I won't join them, Denver to Austin, March 3-5", _sure(2)),
    ("trip for my wife and her sister, i will not join, Boston to Chicago, March 8-10", _sure(2)),
    ("Booking for my parents, I'm not joining, Tampa to Miami 3/4-3/6", _sure(2)),
    ("for my grandparents only, I won't join. Dallas to Houston, March 11-13", _sure(2)),
    ("this is for my daughter and her husband, I will not join them, Seattle to Portland, March 11-13", _sure(2)),
    ("booking for my 3 kids (15, 17, 19), I won't join, Phoenix to San Diego, March 18-20", _sure(3)),
    ("for my mom and my aunt, I will not join them. Atlanta to Savannah, March 20-22", _sure(2)),
    ("Booking for my in-laws, I won't be joining. Miami to Orlando, March 2-4", _sure(2)),
    ("for my boss and his wife, i will not join, Austin to El Paso, March 5-7", _sure(2)),
]

#: "Me and Jim and our black lab": a word describing a pet is no one
PET_DESCRIBED = [
    ("Me and Jim and our black lab, Duluth to Minneapolis 3/7-3/9", _sure(2)),
    ("me and my wife and our old beagle, Denver to Austin, March 3-5", _sure(2)),
    ("me + my bf + our fluffy cat, miami to tampa 3/4-3/6", _sure(2)),
    ("Me and my son and our golden retriever, Boston to Chicago, March 8-10", _sure(2)),
    ("me and my husband and our rescue dog, Dallas to Houston, March 11-13", _sure(2)),
    ("me, my sister and her tiny chihuahua, Seattle to Portland, March 11-13", _sure(2)),
    ("Me and Tom and our senior pup, Phoenix to San Diego, March 18-20", _sure(2)),
    ("me and my mom and her grumpy cat, Atlanta to Savannah, March 20-22", _sure(2)),
    ("me and my gf and our big poodle, Austin to El Paso, March 5-7", _sure(2)),
    ("me and my dad and our yellow lab, Reno to Sacramento, March 9-11", _sure(2)),
]

#: "hubby and I want to escape the kids for a few nights": the kids stay
ESCAPE = [
    ("hubby and I want to escape the kids for a few nights, Orlando to Savannah, 3/18-3/20, 900", _sure(2)),
    ("me and my wife escaping the kids, Denver to Austin, March 3-5", _sure(2)),
    ("my husband and I need to get away from the kids, Boston to Chicago, March 8-10", _sure(2)),
    ("me and my bf, escape from the roommates lol, miami to tampa 3/4-3/6", _sure(2)),
    ("me and my sister want to escape our husbands for a weekend, Dallas to Houston, March 11-13", _sure(2)),
    ("my wife and I, away from the kids at last, Seattle to Portland, March 11-13", _sure(2)),
    ("Me and hubby escaping the kiddos, Phoenix to San Diego, March 18-20", _sure(2)),
    ("me and my friend getting away from our families, Atlanta to Savannah, March 20-22", _sure(2)),
    ("hubby and I, finally escaping the kids, Miami to Orlando, March 2-4", _sure(2)),
    ("me and my mom need to escape my dad for a bit lol, Austin to El Paso, March 5-7", _sure(2)),
]


@_cases(WE_ARE_IN_N + PEOPLES + WILL_NOT_JOIN + PET_DESCRIBED + ESCAPE)
def test_no_question_on_these_counts(tp, q, want):
    check_sure(tp, q, want)


#: "for me and my husband and my mother in law … my mother in law has a service dog": a companion of several words
#: named again is the same person
IN_LAW_AGAIN = [
    ("for me and my husband and my mother in law, Nashville to Memphis, March 11-13. my mother in law has a dog",
     _sure(3)),
    ("me and my father in law, Denver to Austin, March 3-5, my father in law uses a cane", _sure(2)),
    ("me, my wife and my sister in law. Boston to Chicago, March 8-10. my sister in law is vegan", _sure(3)),
    ("my brother in law and I, Tampa to Miami 3/4-3/6; my brother in law snores", _sure(2)),
    ("me and my mother in law, Dallas to Houston, March 11-13; mother in law needs a ground floor", _sure(2)),
    ("Me + my son in law, Seattle to Portland, March 11-13. My son in law drives", _sure(2)),
    ("my daughter in law and me, Phoenix to San Diego, March 18-20, my daughter in law likes Mexican food", _sure(2)),
    ("me, hubby, my mother in law. Atlanta to Savannah, March 20-22. My mother in law can't walk far", _sure(3)),
    ("me and my father in law, Miami to Orlando, March 2-4 - father in law is 80", _sure(2)),
    ("me and my sister in law, Austin to El Paso, March 5-7; my sister in law has a cat", _sure(2)),
]


@_cases(IN_LAW_AGAIN)
def test_a_companion_of_several_words_named_again(tp, q, want):
    check_sure(tp, q, want)


# ---------------------------------------------------------------- people: an age word as the request's last word
#: "2 people, for 20 years" ended in IndexError (exit 70): "years" with no "old" after it was skipped as two words,
#: past the end of the request; an age word is one word unless "old" follows
AGE_WORD_AT_THE_END = [
    ("2 people, for 20 years", {"people_number": 2}),
    ("Boston to Miami March 3-5, 2 people, married 10 years", {"people_number": 2}),
    ("me and my son, 5 years", {"people_number": 2}),
    ("me and my son, 5 yrs", {"people_number": 2}),
    ("me and my daughter, 9 months", {"people_number": 2}),
    ("me and my son, 5 years old", {"people_number": 2}),
    ("3 of us, friends for 30 years", {"people_number": 3}),
    ("Denver to Austin March 3-5, 4 people, together 12 yrs", {"people_number": 4}),
    ("we are 2, me and my wife of 40 years", {"people_number": 2}),
    ("2 adults and our baby of 6 months", {"people_number": Right_or_ask(3)}),
]


@_cases(AGE_WORD_AT_THE_END)
def test_an_age_word_at_the_end_reads_no_word_past_it(tp, q, want):
    check(tp, q, **want)

"""Author F's misses on places, read as classes (round 5).

Each class was named from one asked miss of `voices_f.jsonl` and written out as ten or more other
phrasings (other words, orders, typos, registers) *before* the fix; the fix is one table entry or one
small rule. ``ASK`` = the field must be flagged; ``Right_or_ask(v)`` = ``v`` or flagged; any other value
must be read exactly (see tests/extract/test_classes.py).
"""

from __future__ import annotations

import pytest

from tests.extract.test_classes import ASK, Right_or_ask, _cases, _days, check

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
    # someone else who moved, or a thing moved, says nothing of where the trip starts
    ("My cousin just moved to Houston and we want to visit her from Dallas, March 4-6", {"org": "Dallas", "dest": "Houston"}),
    ("The wedding moved to Charleston; we come from Atlanta, March 20-22", {"org": "Atlanta", "dest": Right_or_ask("Charleston")}),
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


# ---------------------------------------------------------------- a route's place taken back in other words
#: "SJC -> SEA? nah, let's do PDX": a casual no, and the place that replaces it
NAH_LETS_DO = [
    ("SJC -> SEA? nah, let's do PDX. Solo, 3/21-3/25", {"org": "San Jose", "dest": "Portland"}),
    ("Boston to Miami? nah let's do Orlando, March 3-5, 2 of us", {"org": "Boston", "dest": "Orlando"}),
    ("from denver to vegas? nah lets do reno. march 10-12 solo", {"org": "Denver", "dest": "Reno"}),
    ("Chicago -> Detroit? Nah, let's do Milwaukee. March 8-10", {"org": "Chicago", "dest": "Milwaukee"}),
    ("Atlanta to Savannah... nah, let's do Charleston. 3/14-3/16, me and my wife", {"org": "Atlanta", "dest": "Charleston"}),
    ("dallas to houston? naw, austin. march 2-4", {"org": "Dallas", "dest": "Austin"}),
    ("Phoenix to San Diego? Nah. Let's do Los Angeles. March 20-22, 3 of us", {"org": "Phoenix", "dest": "Los Angeles"}),
    ("seattle to portland? nahh let's do spokane, 3/5-3/7", {"org": "Seattle", "dest": "Spokane"}),
    ("Nashville to Memphis - nah, let's do Knoxville, March 12-14", {"org": "Nashville", "dest": "Knoxville"}),
    ("Let's do Tampa from Orlando, March 18-20, solo", {"org": "Orlando", "dest": "Tampa"}),
    ("NYC to Boston? nah, let's do Philly. Mar 4-6, 2 ppl", {"org": "New York", "dest": "Philadelphia"}),
]


@_cases(NAH_LETS_DO)
def test_a_casual_no_and_the_place_that_replaces_it(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- the form's questions answered
#: "from? grand forks. to? minneapolis.": a label asked and answered
QUESTION_LABELS = [
    ("budget? 1500. dates? march 21-24. who? me and my dad. from? grand forks. to? minneapolis.",
     {"org": "Grand Forks", "dest": "Minneapolis"}),
    ("to? denver. from? omaha. when? march 3-5. who? just me", {"org": "Omaha", "dest": "Denver"}),
    ("Origin? Boston. Destination? Chicago. Dates? March 10-12.", {"org": "Boston", "dest": "Chicago"}),
    ("where to? austin. where from? el paso. march 14-16, 2 of us", {"org": "El Paso", "dest": "Austin"}),
    ("From?? Seattle. To?? Spokane. 3/8-3/10, solo", {"org": "Seattle", "dest": "Spokane"}),
    ("dest? nashville. origin? atlanta. march 20-22", {"org": "Atlanta", "dest": "Nashville"}),
    ("Leaving from? Tampa. Going to? Miami. March 5-7, me and my wife", {"org": "Tampa", "dest": "Miami"}),
    ("destination? new orleans! start? houston! march 11-13", {"org": "Houston", "dest": "New Orleans"}),
    ("from? phoenix   to? tucson   when? march 2-4", {"org": "Phoenix", "dest": "Tucson"}),
    ("Going where? Las Vegas. From? Los Angeles. March 25-27", {"org": "Los Angeles", "dest": "Las Vegas"}),
]


@_cases(QUESTION_LABELS)
def test_a_question_label_and_its_answer(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- a place with its state taken back
#: "portland maine? no wait, bangor", "from birmingham al... oh its not in your list? ok from huntsville"
TAKEN_BACK_WITH_STATE = [
    ("portland maine? no wait, bangor. leaving from boston march 26-28. solo", {"org": "Boston", "dest": "Bangor"}),
    # "… not in your list? ok …" is no correction word yet: read as one it took back F's "4 of us + coach = 5"
    # (its sentence runs on past "5."), a silent head count; these two stay asked
    ("from birmingham al... oh its not in your list? ok from huntsville. to atlanta 3/14-3/16",
     {"org": Right_or_ask("Huntsville"), "dest": "Atlanta"}),
    ("Columbus, Ohio? No wait, Cincinnati. From Chicago, March 4-6", {"org": "Chicago", "dest": "Cincinnati"}),
    ("from Springfield, IL... sorry, from Peoria, to St. Louis March 8-10", {"org": "Peoria", "dest": "St. Louis"}),
    ("Going to Charleston SC? no, Savannah. From Atlanta, March 12-14", {"org": "Atlanta", "dest": "Savannah"}),
    ("Salt Lake City, Utah - wait, make it Boise. from Denver 3/2-3/4", {"org": "Denver", "dest": "Boise"}),
    ("Trip to Austin TX? No wait, Houston TX. From Dallas, March 18-20", {"org": "Dallas", "dest": "Houston"}),
    ("from Portland, OR? no, from Eugene. To Seattle March 5-7", {"org": "Eugene", "dest": "Seattle"}),
    ("Albany NY... not on your list? ok Buffalo. From New York, March 20-22", {"org": "New York", "dest": Right_or_ask("Buffalo")}),
    ("flying out of Jackson, MS? wait no, out of Memphis. To Nashville March 9-11", {"org": "Memphis", "dest": "Nashville"}),
    ("Savannah, Georgia? no wait, Charleston. From Charlotte March 14-16", {"org": "Charlotte", "dest": "Charleston"}),
]


@_cases(TAKEN_BACK_WITH_STATE)
def test_a_place_with_its_state_taken_back(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- an event in a place, said with a word that is a cue
#: "a meet in Wichita Falls … From Lubbock": a sports meet (or a meeting) in a place is where the trip goes
A_MEET_IN = [
    ("Taking the tennis team to a meet in Wichita Falls, 8 players and 2 coaches. From Lubbock, March 11-12",
     {"org": "Lubbock", "dest": "Wichita Falls"}),
    ("swim meet in Austin march 4-6, from Houston, me and my daughter (she's 12)", {"org": "Houston", "dest": "Austin"}),
    ("We have a track meet in Eugene on March 10. Leaving from Portland, March 9-11", {"org": "Portland", "dest": "Eugene"}),
    ("Board meeting in Chicago March 15-17, I'm coming from Detroit, solo", {"org": "Detroit", "dest": "Chicago"}),
    ("a meeting in Denver 3/8-3/10, from Omaha, 2 of us", {"org": "Omaha", "dest": "Denver"}),
    ("the meet in Boise is March 20-22; we drive from Salt Lake City, 4 of us", {"org": "Salt Lake City", "dest": "Boise"}),
    ("Gymnastics meet in Phoenix from Tucson, March 12-13, me + 2 kids aged 11 and 13", {"org": "Tucson", "dest": "Phoenix"}),
    ("From Dallas to the big meet in San Antonio, March 5-7", {"org": "Dallas", "dest": "San Antonio"}),
    ("Client meeting in Atlanta. Flying out of Charlotte March 2-4, just me", {"org": "Charlotte", "dest": "Atlanta"}),
    ("wrestling meet in des moines, from omaha, march 18-19, 3 of us", {"org": "Omaha", "dest": "Des Moines"}),
]


@_cases(A_MEET_IN)
def test_a_meet_in_a_place_is_where_the_trip_goes(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- a honeymoon now, not a past one
#: "Honeymoon in Honolulu, June 12–18, from San Francisco": the trip is the honeymoon; "our honeymoon was in
#: Savannah" is a past one
HONEYMOON_NOW = [
    ("Honeymoon in Honolulu, June 12-18, from San Francisco. The two of us.", {"org": "San Francisco", "dest": "Honolulu"}),
    ("honeymoon in new orleans march 10-12 from houston, me and my wife", {"org": "Houston", "dest": "New Orleans"}),
    ("Our honeymoon in Savannah! March 3-5 from Atlanta", {"org": "Atlanta", "dest": "Savannah"}),
    ("Planning a honeymoon in Key West, March 20-24, flying out of Miami", {"org": "Miami", "dest": "Key West"}),
    ("From Denver: a honeymoon in Las Vegas, March 8-10", {"org": "Denver", "dest": "Las Vegas"}),
    ("mini honeymoon in charleston 3/14-3/16 from charlotte", {"org": "Charlotte", "dest": "Charleston"}),
    ("We want our honeymoon in Nashville, March 4-6, leaving from Memphis", {"org": "Memphis", "dest": "Nashville"}),
    # a past honeymoon is no part of this trip
    ("We had our honeymoon in Savannah years ago. This time Charleston, from Charlotte, March 3-5",
     {"org": "Charlotte", "dest": "Charleston"}),
    ("Our honeymoon was in Miami. Now Orlando from Tampa, March 12-14", {"org": "Tampa", "dest": "Orlando"}),
    ("spent our honeymoon in Denver long ago; this trip: Boston to Chicago March 2-4", {"org": "Boston", "dest": "Chicago"}),
]


@_cases(HONEYMOON_NOW)
def test_a_honeymoon_now_is_the_trip(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- the destination first, then "from"
#: "frisco from sacto", "moab from grand junction": a name that is also a word, then "from <place>"
DEST_THEN_FROM = [
    ("frisco from sacto, 3/17-3/19, me + husband", {"org": "Sacramento", "dest": "San Francisco"}),
    ("moab from grand junction, me + my brother, march 12th-14th", {"org": "Grand Junction", "dest": "Moab"}),
    ("jax from atlanta march 3-5 solo", {"org": "Atlanta", "dest": "Jacksonville"}),
    ("bend from portland, march 8-10, 2 of us", {"org": "Portland", "dest": "Bend"}),
    ("indy from chicago 3/4-3/6 me and my wife", {"org": "Chicago", "dest": "Indianapolis"}),
    ("myrtle from charlotte, march 20-22, 4 ppl", {"org": "Charlotte", "dest": "Myrtle Beach"}),
    ("corpus from san antonio march 11-13", {"org": "San Antonio", "dest": "Corpus Christi"}),
    ("hiking! moab, from salt lake city, march 2-4", {"org": "Salt Lake City", "dest": "Moab"}),
    ("the lou from kc, 3/5-3/7, solo", {"org": "Kansas City", "dest": "St. Louis"}),
    ("salt lake from boise march 15-17, me and my dad", {"org": "Boise", "dest": "Salt Lake City"}),
    # a word before "from" and no place: no name ("need ac from day one" is air conditioning)
    ("trip from Denver, need ac from day one, march 3-5", {"org": "Denver", "dest": ASK}),
]


@_cases(DEST_THEN_FROM)
def test_the_destination_first_then_from(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- dates: a European day.month range in words
#: "25.03 until 27.03.": day.month pairs, one with its closing dot and one without, joined by a word

EURO_DAY_MONTH_WORDS = [
    ("We go from Detroit to Chicago 25.03 until 27.03. Maximum 1200 $.", {"date": _days("2022-03-25", "2022-03-27"), "days": 3}),
    ("From Boston to New York 10.03 to 12.03., two persons", {"date": _days("2022-03-10", "2022-03-12")}),
    ("Travel Denver - Phoenix 14.03 till 16.03.", {"date": _days("2022-03-14", "2022-03-16")}),
    ("we travel 8.3 until 11.3. from Seattle to Portland", {"date": _days("2022-03-08", "2022-03-11")}),
    ("Atlanta to Miami, 20.03 through 24.03., 3 persons", {"date": _days("2022-03-20", "2022-03-24")}),
    ("Trip from Chicago to Detroit 05.03 - 07.03.", {"date": _days("2022-03-05", "2022-03-07")}),
    ("From Dallas to Houston from 18.03 to 20.03. please", {"date": _days("2022-03-18", "2022-03-20")}),
    ("Reise Chicago nach Denver 2.3 bis 4.3.", {"date": ASK}),
    ("Houston to Austin 15.3 thru 17.3., 2 adults", {"date": _days("2022-03-15", "2022-03-17")}),
    ("Las Vegas from Los Angeles 26.03 until 28.03. We are 2.", {"date": _days("2022-03-26", "2022-03-28")}),
    ("Orlando to Tampa 11.03. until 13.03", {"date": _days("2022-03-11", "2022-03-13")}),
]


@_cases(EURO_DAY_MONTH_WORDS)
def test_a_european_day_month_range_in_words(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- lengths: days of work inside the trip
#: "OOO 3/21-3/25 … I need to WFH one day": days worked during the trip are no trip length
WORK_DAYS_INSIDE = [
    ("OOO 3/21-3/25. SJC -> PDX. Solo. Entire apt, I need to WFH one day.", {"days": 5}),
    ("Denver to Austin March 8-11, I have to work one day remotely", {"days": 4}),
    ("Chicago to Detroit 3/2-3/4 but I'll be working one day of it", {"days": 3}),
    ("Boston to New York, March 14-18, I need to wfh 2 days", {"days": 5}),
    ("Seattle to Portland march 5-7, gotta work remotely one day", {"days": 3}),
    ("Houston to Dallas March 20-23. I'll work from home 1 day", {"days": 4}),
    ("Tampa to Miami, March 10-12, hubby needs to work one day from the hotel", {"days": 3}),
    ("Phoenix to San Diego 3/15-3/19, I'm working 2 days so need wifi", {"days": 5}),
    ("Atlanta to Savannah March 3-6, need to WFH for one day", {"days": 4}),
    ("Reno to Sacramento March 25-27; I'll be WFH one day", {"days": 3}),
]


@_cases(WORK_DAYS_INSIDE)
def test_days_of_work_inside_the_trip_are_no_length(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- "to Y and back" from where they are
#: "a day off stretch in portland … want to go up to seattle and back": the place they go to and come back from
#: is the destination; the one they are in is the start (confirmed)
THERE_AND_BACK = [
    ("solo tour, day off stretch in portland. march 16 and 17, want to go up to seattle and back",
     {"org": "Portland", "dest": "Seattle", "visiting_city_number": 1}),
    # "days in Denver" may be the trip itself with a drive out and back inside it: asked
    ("Two free days in Denver, March 8-9; I'd like to drive to Colorado Springs and back",
     {"org": Right_or_ask("Denver"), "dest": Right_or_ask("Colorado Springs")}),
    ("layover week in chicago, could we go to milwaukee and back march 3-5?", {"org": "Chicago", "dest": "Milwaukee"}),
    ("On a work stint in Houston. Want to pop over to Austin and back March 12-13", {"org": "Houston", "dest": "Austin"}),
    ("conference in Atlanta ends March 10; then to Savannah and back, March 11-13", {"org": "Atlanta", "dest": "Savannah"}),
    ("spring break in Tampa: a trip to Orlando and back, March 14-16, 3 of us", {"org": "Tampa", "dest": "Orlando"}),
    ("residency in boston, weekend off march 5-6, want to head to providence and come back", {"org": "Boston", "dest": "Providence"}),
    ("semester abroad in New York; March 18-20 I want to go to Philadelphia and back", {"org": "New York", "dest": "Philadelphia"}),
    ("Our RV is parked in Phoenix. Going to Tucson and back March 2-4", {"org": "Phoenix", "dest": "Tucson"}),
    ("rotation in seattle, free march 20-22 - to spokane and back", {"org": "Seattle", "dest": "Spokane"}),
]


@_cases(THERE_AND_BACK)
def test_to_a_place_and_back_from_where_they_are(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- "let's go there instead"
#: "Greensboro to Asheville … Wait, … her sister lives in Wilmington, so let's go there instead": the place a
#: correction names, then points back to with "there instead", replaces the destination
THERE_INSTEAD = [
    ("Greensboro to Asheville for March 19-21. Wait, my wife's sister lives in Wilmington, so let's go there instead. 2 of us",
     {"org": "Greensboro", "dest": "Wilmington"}),
    ("Dallas to Austin March 4-6. Actually my cousin just moved to Houston, let's go there instead",
     {"org": "Dallas", "dest": "Houston"}),
    ("Boston to New York 3/10-3/12. Wait, there's a festival in Philadelphia, we could go there instead",
     {"org": "Boston", "dest": "Philadelphia"}),
    ("chicago to detroit march 8-10. actually my buddy lives in milwaukee so lets go there instead",
     {"org": "Chicago", "dest": "Milwaukee"}),
    ("Seattle to Spokane, March 2-4. Oh wait, Portland has a beer fest that weekend, let's head there instead",
     {"org": "Seattle", "dest": "Portland"}),
    ("From Denver to Phoenix March 12-14. Wait, my mom is in Tucson, so we'll go there instead",
     {"org": "Denver", "dest": "Tucson"}),
    ("Atlanta to Savannah march 20-22. Sorry, the wedding moved to Charleston, so there instead",
     {"org": "Atlanta", "dest": "Charleston"}),
    ("Miami to Orlando 3/5-3/7. Actually, Tampa is cheaper, let's do there instead", {"org": "Miami", "dest": "Tampa"}),
    ("Houston to New Orleans, March 11-13. Wait, my aunt lives in Baton Rouge, let's go there instead",
     {"org": "Houston", "dest": "Baton Rouge"}),
    ("Phoenix to Las Vegas March 25-27. Actually, friends are in San Diego, we'd rather go there instead",
     {"org": "Phoenix", "dest": "San Diego"}),
]


@_cases(THERE_INSTEAD)
def test_a_place_pointed_back_to_with_there_instead(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- the writer's job in a place
#: "rancher in cheyenne, wife wants to see the city. denver, march 3 to 5": who the writer is, where, is the start
JOB_IN_A_PLACE = [
    ("rancher in cheyenne, wife wants to see the city. denver, march 3 to 5. the 2 of us",
     {"org": "Cheyenne", "dest": "Denver"}),
    ("I'm a nurse in Boston and I'd love to see New York, March 10-12, solo", {"org": "Boston", "dest": "New York"}),
    ("Teacher in Tulsa here! Spring break in Dallas, March 14-16, me and my husband", {"org": "Tulsa", "dest": "Dallas"}),
    ("grad student in Austin, want to see San Antonio march 4-6", {"org": "Austin", "dest": "San Antonio"}),
    ("Im a firefighter in Phoenix, taking my kids (8 and 11) to San Diego March 20-22",
     {"org": "Phoenix", "dest": "San Diego"}),
    # "never been to X" (a past turned round) is another class: asked
    ("farmer in des moines, never been to chicago. march 8-10, me and the wife",
     {"org": "Des Moines", "dest": Right_or_ask("Chicago")}),
    ("As a student in Seattle I can only afford Portland, March 5-7", {"org": "Seattle", "dest": "Portland"}),
    ("Retired teacher in Tampa. Would like Savannah for March 2-4, just me", {"org": "Tampa", "dest": "Savannah"}),
    ("dentist in omaha, conference in denver 3/15-3/17", {"org": "Omaha", "dest": "Denver"}),
    ("I am a pastor in Memphis. Our group of 4 goes to Nashville March 18-20", {"org": "Memphis", "dest": "Nashville"}),
    # jobs of others in a place are no start
    ("A conference for nurses in Boston, March 10-12, from Hartford", {"org": "Hartford", "dest": "Boston"}),
    ("My coach in Dallas says we should go, from Houston, March 3-5", {"org": "Houston", "dest": Right_or_ask("Dallas")}),
]


@_cases(JOB_IN_A_PLACE)
def test_the_writers_job_in_a_place_is_the_start(tp, q, want):
    check(tp, q, **want)

"""Place names from the database: longest match, aliases, near spellings, org/dest cues, city vs
state, and places the database does not have (planner/extract/gazetteer.py, places.py)."""

from __future__ import annotations

import pytest
from tripsmt.planner.extract import parse_request
from tripsmt.planner.extract.gazetteer import Gazetteer
from tripsmt.planner.extract.text import Text

from .conftest import TODAY


def route(db, text):
    r = parse_request(text, db, today=TODAY)
    return r.value("org"), r.value("dest"), r


def test_gazetteer_takes_the_longest_name():
    gaz = Gazetteer({"Kansas City": "Missouri", "Salt Lake City": "Utah", "Denver": "Colorado"}, ["Kansas", "Colorado"])
    found = gaz.find(Text("From Kansas City to Salt Lake City, then Kansas"))
    assert [(m.name, m.surface) for m in found] == [
        ("Kansas City", "Kansas City"), ("Salt Lake City", "Salt Lake City"), ("Kansas", "Kansas")]


def test_saint_and_st_are_the_same_name():
    gaz = Gazetteer({"St. Louis": "Missouri"}, ["Missouri"])
    assert [m.name for m in gaz.find(Text("from Saint Louis and st louis and St. Louis"))] == ["St. Louis"] * 3


@pytest.mark.parametrize(
    "text, org, dest",
    [
        ("Chicago to Denver, 3 days", "Chicago", "Denver"),
        ("3 days in Tampa from Miami", "Miami", "Tampa"),
        ("Trip: Key West from Miami", "Miami", "Key West"),
        ("Austin -> Houston", "Austin", "Houston"),
        ("Austin → Houston", "Austin", "Houston"),
        ("leaving Richmond... no, leaving Raleigh for Charlotte", "Raleigh", "Charlotte"),
        ("Start: Phoenix. End: Tucson.", "Phoenix", "Tucson"),
        ("heading out of Seattle to see 2 cities in California", "Seattle", "California"),
        ("We'll be starting our journey in Dallas, planning to discover 2 cities in Florida", "Dallas", "Florida"),
        ("tampa to orlando mar 5-7 2026", "Tampa", "Orlando"),
        ("from Chicago to Denver and back to Chicago", "Chicago", "Denver"),
        ("Could you plan 3 days in Savannah for us, leaving Atlanta", "Atlanta", "Savannah"),
    ],
)
def test_org_and_dest_from_cues(demo, text, org, dest):
    assert route(demo, text)[:2] == (org, dest)


def test_aliases_and_capital_short_names(demo):
    assert route(demo, "from NYC to LA, 3 days")[:2] == ("New York", "Los Angeles")
    # a lower-case "la" is no short name ("la la land" is a nickname in the table, whole)
    assert route(demo, "from Chicago to la playa")[1] is None or route(demo, "from Chicago to la playa")[1] != "Los Angeles"


def test_near_spellings_are_read_and_marked(demo):
    org, dest, r = route(demo, "Chicgo to Denvr 3 days")
    assert (org, dest) == ("Chicago", "Denver")
    assert r.fields["org"].uncertain and "Chicgo" in r.fields["org"].note


def test_a_city_that_is_also_a_state(demo):
    # New York is a city and a state in the demo database: a 3-day trip goes to the city,
    # "cities in" or a longer trip means the state
    assert route(demo, "Buffalo to New York, 3 days, March 6-8 2026")[1] == "New York"
    _, _, r = route(demo, "from Chicago to 2 cities in New York, 5 days")
    assert r.value("dest") == "New York" and r.value("visiting_city_number") == 2
    _, _, r = route(demo, "from Chicago, 5 days through New York state")
    assert r.value("dest") == "New York" and r.value("visiting_city_number") == 2 and r.fields["visiting_city_number"].source == "default"


def test_a_state_after_a_city_only_qualifies_it(demo):
    org, dest, _ = route(demo, "from Charlotte in North Carolina to Denver, Colorado")
    assert (org, dest) == ("Charlotte", "Denver")


def test_a_place_the_database_lacks_is_reported_not_dropped(demo):
    org, dest, r = route(demo, "From Boston to Denver for 3 days, March 10-12 2026, 2 people, $1,400.")
    assert org is None and dest == "Denver"
    assert "org" in r.missing
    assert r.problems and "Boston" in r.problems[0].message and r.problems[0].field == "org"
    org, dest, r = route(demo, "we want to go from chicago to portland")
    assert dest is None and "portland" in r.problems[0].message


def test_unknown_city_hint_names_near_matches(demo):
    _, _, r = route(demo, "From Chicago to Sacramentoo and back")
    # a close spelling is read (and marked); a far one is an error with suggestions
    assert r.value("dest") == "Sacramento"
    _, _, r = route(demo, "From Denver to Tuscon... I mean Tucsan")
    assert r.value("dest") in ("Tucson", None)


def test_state_as_origin_is_a_problem(demo):
    _, _, r = route(demo, "from Texas to Denver, 3 days")
    assert r.value("org") is None and r.problems[0].field == "org" and "state" in r.problems[0].message


@pytest.mark.shared
def test_travelplanner_names(tp):
    assert route(tp, "From Washington, DC to Myrtle Beach")[:2] == ("Washington", "Myrtle Beach")
    assert route(tp, "We want to visit Washington for three days from Bangor")[:2] == ("Bangor", "Washington")
    _, _, r = route(tp, "Starting in Boston, tour 3 cities in Washington state over 7 days")
    assert r.value("dest") == "Washington" and r.value("visiting_city_number") == 3
    assert route(tp, "from Sault Ste. Marie towards Michigan")[:2] == ("Sault Ste. Marie", "Michigan")
    assert route(tp, "Kansas City to St. Louis")[:2] == ("Kansas City", "St. Louis")
    _, _, r = route(tp, "From Toronto to Chicago, 3 days")
    assert r.value("org") is None and "Toronto" in r.problems[0].message


@pytest.mark.parametrize(
    "text, org, dest",
    [
        # the role comes from what the words say about the place, not from where it stands
        ("I live in Tucson and want 3 days in Phoenix", "Tucson", "Phoenix"),
        ("based out of Austin; 3 days in Dallas please", "Austin", "Dallas"),
        ("Savannah is where we live; Atlanta is where we want to go", "Savannah", "Atlanta"),
        ("Fresno's home. Sacramento for 3 days", "Fresno", "Sacramento"),
        ("I grew up in Fresno but I live in San Jose now; 3 days in San Diego", "San Jose", "San Diego"),
        ("I'm in Tampa at the moment and would love to pop over to Miami", "Tampa", "Miami"),
        ("3 days in Chicago, then heading home to Denver", "Denver", "Chicago"),
        ("Origin: Raleigh. Destination: Charlotte", "Raleigh", "Charlotte"),
        # punctuation parts a cue from the name ("all in, Dallas": "in" is no destination cue here)
        ("2 adults, $1,900 all in, Dallas to Austin", "Dallas", "Austin"),
        # a self-correction takes back the place before it
        ("Tampa to Miami? no wait, Tampa to Orlando", "Tampa", "Orlando"),
        ("we want to go to Denver from Chicago— sorry, from Phoenix", "Phoenix", "Denver"),
        # nicknames and codes are a table (tables/places.toml) and the airportsdata package
        ("Chi-town to the Big Apple, 3 days", "Chicago", "New York"),
        ("H-Town to Big D", "Houston", "Dallas"),
        ("Sactown to San Fran", "Sacramento", "San Francisco"),
        ("ORD to SFO, March 3-5", "Chicago", "San Francisco"),
        ("from Rochester, NY to Albany NY", "Rochester", "Albany"),
    ],
)
def test_roles_by_reading_nicknames_and_corrections(demo, text, org, dest):
    assert route(demo, text)[:2] == (org, dest)


def test_one_city_left_is_the_origin_to_confirm(demo):
    org, dest, r = route(demo, "3 days in Miami; Tallahassee, 2 of us")
    assert (org, dest) == ("Tallahassee", "Miami") and r.fields["org"].uncertain
    assert "only other city" in r.fields["org"].note
    # "Tallahassee folks" says where they live (round 3: a word after the name): read, not guessed
    org, dest, r = route(demo, "3 days in Miami. We're Tallahassee folks, 2 of us")
    assert (org, dest) == ("Tallahassee", "Miami")


def test_a_place_before_to_is_the_origin_even_when_the_destination_is_unknown(demo):
    org, dest, r = route(demo, "spokane to boise, march 3-5")  # the demo database has no Boise
    assert org == "Spokane" and dest is None and any(p.field == "dest" for p in r.problems)


def test_lower_case_codes_and_short_names_are_read_only_in_a_slot(demo):
    # in a route's own words ("ord > sfo", "la to sf") they are read; in a looser slot ("in la") confirmed
    org, dest, r = route(demo, "ord > sfo 3/3-3/5 solo")
    assert (org, dest) == ("Chicago", "San Francisco")
    assert not r.fields["org"].uncertain and not r.fields["dest"].uncertain
    org, dest, r = route(demo, "la to sf, march 3-5")
    assert (org, dest) == ("Los Angeles", "San Francisco") and not r.fields["org"].uncertain
    org, dest, r = route(demo, "3 days in la, leaving Chicago march 3")
    assert (org, dest) == ("Chicago", "Los Angeles") and r.fields["dest"].uncertain
    # "sea" and "den" are words, not Seattle and Denver; "la" inside a phrase is not Los Angeles
    assert route(demo, "a den by the sea, from Tucson to Phoenix")[:2] == ("Tucson", "Phoenix")


def test_a_nickname_that_is_an_everyday_word_needs_a_capital_or_a_slot():
    gaz = Gazetteer({"Corpus Christi": "Texas", "Austin": "Texas"}, ["Texas"])
    assert [m.name for m in gaz.find(Text("from corpus to Austin"))] == ["Corpus Christi", "Austin"]
    assert [m.name for m in gaz.find(Text("a corpus of texts about Austin"))] == ["Austin"]


# ---------------------------------------------------------------- classes of phrasing (round 2)
@pytest.mark.shared
@pytest.mark.parametrize(
    "text, org, dest",
    [
        # a short name in capitals, typed in lower case in a place's slot, before a date or a count
        ("trip to honolulu from la march 20-26", "Los Angeles", "Honolulu"),
        ("vegas to la march 27-29 just me", "Las Vegas", "Los Angeles"),
        ("raleigh to dc march 10-12", "Raleigh", "Washington"),
        ("from sf 2 ppl to portland", "San Francisco", "Portland"),
        # nicknames (tables/places.toml), with or without "the"
        ("satx to corpus march 5-7", "San Antonio", "Corpus Christi"),
        ("cbus to dayton 3/2-3/3", "Columbus", "Dayton"),
        ("From the Derby City to the Circle City", "Louisville", "Indianapolis"),
        ("motown trip from cleveland", "Cleveland", "Detroit"),
        ("ac trip from philly march 18-19", "Philadelphia", "Atlantic City"),
        # a name without its last word, in a place's slot, confirmed
        ("daytona to west palm thurs 3/3", "Daytona Beach", "West Palm Beach"),
        ("from traverse to detroit", "Traverse City", "Detroit"),
        # an airport code that is also a word, between two places
        ("pdx to sea march 2-4 solo", "Portland", "Seattle"),
        # a correction without punctuation
        ("denver to austin no wait dallas. march 8-10", "Denver", "Dallas"),
        ("from tampa, i mean orlando, to miami", "Orlando", "Miami"),
    ],
)
def test_short_names_nicknames_partial_names_and_corrections(tp, text, org, dest):
    assert route(tp, text)[:2] == (org, dest)


@pytest.mark.shared
@pytest.mark.parametrize(
    "text, org, dest",
    [
        # where people are from is not where the trip starts when they say where they are now
        ("we're a couple from Melbourne, currently in San Francisco, and want 3 days in Las Vegas",
         "San Francisco", "Las Vegas"),
        ("three friends from Montreal, now in Boston, would like to visit New York", "Boston", "New York"),
        ("we are 3 colleagues from Munich, at the moment in Chicago. After, we go to Milwaukee", "Chicago", "Milwaukee"),
        ("I am from Germany but I live now in Minneapolis. I want to travel to Chicago", "Minneapolis", "Chicago"),
        ("two of us from Melbourne, starting in Honolulu, five days around Hawaii", "Honolulu", "Hawaii"),
        ("my wife and I are from Portsmouth, England, but we'll be starting from our friends' house in Tampa. "
         "Five nights in Miami", "Tampa", "Miami"),
        ("Hello from Melbourne! We will be in New York and want to pop over to Boston", "New York", "Boston"),
        ("we're a retired couple in Tampa and would like five days seeing California", "Tampa", "California"),
        # where someone else lives is where the trip goes
        ("My sister lives in Denver and I'm going to see her from Cheyenne", "Cheyenne", "Denver"),
        ("My husband's family lives in Des Moines and we're coming from Omaha", "Omaha", "Des Moines"),
        ("Our daughter lives in Raleigh. We're in Pittsburgh.", "Pittsburgh", "Raleigh"),
        ("my parents live in Boston, we live in Chicago", "Chicago", "Boston"),
        # a trip that starts and ends in one place
        ("a loop through Texas starting and ending in Dallas", "Dallas", "Texas"),
        ("Plan: - start/end Phoenix - tour of Utah, 3 cities", "Phoenix", "Utah"),
        ("We start and end in Eugene. We want to spend March 26-30 in Medford.", "Eugene", "Medford"),
        ("The four of us will meet in Denver and go to Albuquerque together", "Denver", "Albuquerque"),
        ("we are a trio heading lansing to detroit", "Lansing", "Detroit"),
    ],
)
def test_roles_by_what_the_words_say(tp, text, org, dest):
    assert route(tp, text)[:2] == (org, dest)


@pytest.mark.shared
@pytest.mark.parametrize(
    "text, field",
    [
        ("From San Jose, March 11-13. We haven't decided between Los Angeles and San Diego yet.", "dest"),
        ("a trip to Seattle; not sure whether we'll leave from Portland or from Eugene", "org"),
        ("to Boston; I will confirm the departure city once he has decided between New York and Washington", "org"),
        ("from Chicago to either Austin or Dallas, we can't decide", "dest"),
        ("from Denver, Austin or Dallas?", "dest"),
    ],
)
def test_an_undecided_choice_between_places_is_asked(tp, text, field):
    _, _, r = route(tp, text)
    assert r.value(field) is None and "decided" in (r.fields[field].note or "")


@pytest.mark.shared
def test_a_home_abroad_is_not_the_start_when_the_start_is_unknown(tp):
    _, _, r = route(tp, "we're a couple from Melbourne; starting from Vancouver, which isn't on your list. Seattle, "
                        "3 days")
    assert r.value("org") is None and r.value("dest") == "Seattle"


@pytest.mark.shared
def test_no_near_spelling_after_the(tp):
    # "the North End" is a part of Boston, not North Bend
    assert route(tp, "Manchester to Boston, and an Italian in the North End")[:2] == ("Manchester", "Boston")


@pytest.mark.shared
def test_no_destination_yet_is_one_place_to_confirm(tp):
    _, _, r = route(tp, "me and my bf want to go somewhere warm. from chicago. march 12-16. 2k")
    f = r.fields["visiting_city_number"]
    assert r.value("dest") is None and f.value == 1 and f.uncertain


@pytest.mark.shared
@pytest.mark.parametrize(
    "text, org, dest",
    [
        # a route written with a dash between the places
        ("chi-nyc 3/4-3/6 2ppl 1500", "Chicago", "New York"),
        ("Boston-Denver, 12-14 March, 1 pax", "Boston", "Denver"),
        ("PHX – LAX, march 3-5", "Phoenix", "Los Angeles"),
        ("seattle - portland march 2-4", "Seattle", "Portland"),
        # a code in capitals after a form's cue, even one that is also a word
        ("Origin: ORD. Destination: DEN. Dates: 03/14/2022 - 03/16/2022.", "Chicago", "Denver"),
        ("From: SEA To: BOS", "Seattle", "Boston"),
        # where snowbirds winter is where they start
        ("We winter in Sarasota but want a week in Asheville from March 10", "Sarasota", "Asheville"),
    ],
)
def test_dashed_routes_form_codes_and_winter_homes(tp, text, org, dest):
    assert route(tp, text)[:2] == (org, dest)


@pytest.mark.shared
@pytest.mark.parametrize(
    "text",
    ["take me anywhere but cleveland lol. from detroit, march 11-13", "from Detroit, anywhere except Cleveland",
     "Denver or Boulder, whichever is cheaper, from Omaha", "from Omaha: Denver vs Boulder?"],
)
def test_a_place_ruled_out_or_not_chosen_is_no_destination(tp, text):
    assert route(tp, text)[1] is None

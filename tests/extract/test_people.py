"""Traveller counts (planner/extract/people.py): phrasing classes (issue 13, second round).

Each class was named from a miss on another author's requests; the variants below were written for the
class before looking at how the corpora phrase the rest."""

from __future__ import annotations

import pytest
from tripsmt.planner.extract import parse_request
from tripsmt.planner.extract.people import find_people
from tripsmt.planner.extract.text import Text

from .conftest import TODAY


def people(text):
    r = find_people(Text(text))
    return r.value, r.uncertain


@pytest.mark.parametrize(
    "text, n",
    [
        # a bare amount after a companion list is money, not "and 2500 more"
        ("me and my fiance, 2500, private room pls", 2), ("2 ppl, 2500, no driving", 2),
        ("me + bf + his sister, 2700, flights only", 3), ("4 ppl 1200", 4), ("just me, 800, i wont fly", 1),
        ("me and 2 friends, 2400, not flying", 3), ("me, my bf, his mom, 1200", 3),
        # a bare count after "+", "and", "plus" is still people
        ("me + 1", 2), ("me and 2 others", 3), ("it's me plus 3", 4), ("4 days, me + 3", 4),
    ],
)
def test_a_bare_amount_is_no_companion(text, n):
    assert people(text) == (n, False)


@pytest.mark.parametrize(
    "text, n",
    [
        # a child named by its age ("our 4yo", "a 9 month old") is a traveller
        ("me, my husband, our 4yo and 7yo", 4), ("me & my husband and our 3 yr old", 3),
        ("travelling with my wife and our 2-year-old", 3), ("my partner, me and our 18-month-old", 3),
        ("me and my wife and a 6 year old", 3), ("my wife, our 8 month old and me", 3),
        ("me, my wife, our 5 yr old, 1500", 3),
        # a total followed by more companions: the companions come on top of "us"
        ("2 of us + our 9 month old", 3), ("the two of us and our 5yo", 3), ("the 3 of us plus my mom", 4),
        ("the 4 of us and our dog", 4),
    ],
)
def test_a_child_named_by_its_age_and_companions_after_a_total(text, n):
    assert people(text) == (n, False)


@pytest.mark.parametrize(
    "text, n",
    [
        # counts and companions side by side with no joining word
        ("2 adults 1 baby", 3), ("2 adults 2 kids (10 and 12), 1400", 4), ("2 adults 2 teens from Philadelphia", 4),
        ("me my wife and 2 kids (7 and 9)", 4), ("3 adults 1 child", 4), ("1 adult 2 kids", 3),
        # relation words without "my"
        ("me, wife, 3 kids (2, 6 and 12)", 5), ("me, wife, 3 kids 3, 5, 8", 5), ("me and gf", 2),
        ("me, wife, baby 900", 3), ("me + wife", 2),
    ],
)
def test_lists_without_joining_words_or_possessives(text, n):
    assert people(text) == (n, False)


@pytest.mark.parametrize(
    "text, n",
    [
        # "w" is "with" in a chat message: the writer goes along
        ("w my bf and our 2 cats", 2), ("going to vegas w my 3 besties", 4), ("w 2 friends", 3), ("sf for 2 days w my gf", 2),
        # pets, numbered or not, are not travellers
        ("for me my wife and our dog", 2), ("me, wife, 2 dogs, 500", 2), ("me and my husband + dog, 800", 2),
        # a companion "coming too" goes with the writer
        ("im in raleigh, wanna go to dc. gf coming too", 2), ("I'd like to go; my sister is coming along", 2),
        ("i want to go to Denver and my husband will join me", 2),
        # "take her", "bring him": one companion named by a pronoun
        ("i wanna take her to san francisco", 2), ("I'm bringing him along", 2),
    ],
)
def test_w_pets_and_companions_coming_along(text, n):
    assert people(text) == (n, False)


@pytest.mark.parametrize(
    "text, n",
    [
        # the writer books for others, who are spoken of in the third person: the writer does not travel
        ("need a trip for my parents, theyre going from tampa to savannah", 2),
        ("booking for my grandparents, they want to go to branson", 2),
        ("trip for my grandparents (both in their 80s lol). they cant drive anymore", 2),
        ("planning for my boss: she's going from atlanta to boston, by herself", 1),
        ("booking for my dad, hes going from phoenix to tucson by himself", 1),
        ("my sister and her 2 kids (4 and 6) are going to tampa, im booking for them", 3),
        ("I'm arranging this for my mom and her 2 friends. They are all retired.", 3),
        ("My parents would like to go to Denver; I am organising it for them.", 2),
        ("can u plan something for my parents anniversary. they live in tucson. they want to go to san diego", 2),
    ],
)
def test_a_trip_booked_for_others(text, n):
    assert people(text) == (n, False)


def test_others_with_the_writer_are_not_a_booking_for_others():
    assert people("for my parents and me, they want a quiet place") == (3, False)
    assert people("I'm taking my parents, they have never been") == (3, False)
    # "for my wife and our son" with no third person and no "me": does the writer go? (asked)
    assert people("I'd like a trip for my wife and our son")[1] is True


@pytest.mark.parametrize(
    "text, n",
    [
        ("trip for 3 to new orleans", 3), ("trip for 2 to miami march 14-17", 2), ("a getaway for 4 to Denver", 4),
        ("fam of 4 (kids are 6 & 9)", 4), ("fam of 5, kids r 2, 5, 13. dog coming too", 5), ("fam of 3 w our 2 yr old", 3),
        ("just us 2, 1100", 2), ("only us three", 3), ("us 4 from denver", 4),
        ("me and the boys (4 of them)", 5), ("my kids (3 of them) and me", 4),
        ("me and 3 of my sorority sisters", 4), ("me and 2 of my coworkers", 3),
        ("me and my roomie", 2), ("me, my wife, my mother in law and father in law", 4), ("two moms and a newborn", 3),
        ("we are one family, 2 adults and 2 children (12 and 14)", 4),
    ],
)
def test_totals_and_relation_words(text, n):
    assert people(text) == (n, False)


def test_for_n_before_a_length_is_no_count():
    assert find_people(Text("for 3 to 4 days")).value != 3


@pytest.mark.parametrize(
    "text, n",
    [
        # a count the writer corrects: the later one, after the correction, is the count
        ("3 of us from nashville. oh wait my cousin is coming too so 4", 4),
        ("4 of us from seattle actually its 3 now my friend bailed", 3),
        ("5 of us from columbus, actually make that 6 ppl", 6), ("we're 4, no wait, 5", 5),
        ("for 2 people. Sorry, for 3 people", 3), ("2 of us, 2000. actually make that 3 ppl", 3),
    ],
)
def test_a_corrected_count_is_the_later_one(text, n):
    assert people(text) == (n, False)


def test_two_counts_without_a_correction_are_asked():
    v, unsure = people("for 2 people, the 3 of us")
    assert unsure


@pytest.mark.parametrize("text", ["can i do boston for 4 nights? from philly, march 22. budget 1500",
                                  "trip to portland from sf march 4 - 8, me, 1500",
                                  "book something for me march 9-11 in boston", "I want to see Denver in March"])
def test_the_writer_alone_is_one(text):
    assert people(text) == (1, False)


@pytest.mark.parametrize("text", ["I want to go with the team", "I'd like a trip, my family wants to come",
                                  "i need a trip, kids are 4 and 6", "I want to go, and 2 more may join"])
def test_the_writer_alone_but_others_mentioned_is_asked(text):
    assert people(text)[1] is True or people(text)[0] is None


@pytest.mark.parametrize("text", ["5 of us total, 1200 a person", "3 ppl 300/person", "the 6 of us, 500 a person",
                                  "4 of us, 1200, a whole cabin"])
def test_an_amount_per_person_names_no_people(text):
    assert people(text)[1] is False


@pytest.mark.parametrize("text", ["2 ppl 900 w/ a baby", "we're 2, bringing our newborn", "we are 4 people. we travel with our baby"])
def test_a_baby_beside_a_head_count_is_asked(text):
    assert people(text)[1] is True


@pytest.mark.parametrize(
    "text, n",
    [
        # people named by name: an honorific and a name, a first name beside the writer, a name after a relation word
        ("My husband Gerald and I would like to go", 2), ("Bill and I will be going over from Tulsa", 2),
        ("now that we have both retired, Frank and I want to see more", 2), ("Harriet and myself fancy a few nights", 2),
        ("me and Jake from Denver", 2), ("Priya, Tom and I are going", 3), ("my friend Sam and I", 2),
        ("I'm booking on behalf of Mr. Lowell and his wife (I'm not travelling). They want an entire place.", 2),
        ("a trip for my employer, Mr. Fitzgerald, and his two adult sons. They wish to go to Boston", 3),
        ("please book Dr. Lee and Ms. Park; they are flying in together", 2),
        ("I am the assistant to Mr. and Mrs. Delacroix, who will travel together; they need a whole house", 2),
    ],
)
def test_people_named_by_name(text, n):
    assert people(text) == (n, False)


@pytest.mark.parametrize(
    "text, n",
    [
        # work and school words
        ("booking for my CEO and her husband, they fly on Monday", 2), ("three of our directors (I'm not going with them)", 3),
        ("we're a teacher and two students from Roanoke", 3), ("5 kids aged 12 to 14, plus me and one other parent", 7),
        ("arranging a trip for my employer and his wife. They require an entire apartment", 2),
        ("I'm the coach, travelling with 4 players", 5), ("our founder and her sister; they will travel together", 2),
    ],
)
def test_work_and_school_companions(text, n):
    assert people(text) == (n, False)


@pytest.mark.parametrize(
    "text, n",
    [
        # a total before its breakdown, after a comma or a colon: the breakdown is not added
        ("We are 2 persons, my sister and me, and we want to travel", 2), ("we are 3 persons, me, my wife and my brother", 3),
        ("2 people: me and my husband", 2), ("4 ppl - me, my wife and our 2 kids", 4),
        # ... and a total said after the list
        ("my dad, my mom, my wife and my brother. That's 5 including me.", 5), ("me, wife, 2 kids, so that makes 4", 4),
        # a group "with" its members: the writer is not added
        ("we are a family with two adults and one child of 12 years", 3), ("we're a group with 3 adults", 3),
        # companions named by a pronoun in a list
        ("It will be him, my mother and me", 3), ("So he and I will go from Chicago", 2), ("she and I want to fly", 2),
    ],
)
def test_breakdowns_and_pronoun_companions(text, n):
    assert people(text) == (n, False)


def test_companions_of_a_trip_for_others_split_by_a_clause():
    t = "I'm booking for my boss, who has a real fear of flying, and his wife. They're going from St. Louis"
    assert people(t) == (2, False)


@pytest.mark.parametrize("text", ["My wife has always dreamed of Broadway. We'll come from Rochester.",
                                  "my bf's bday is the 14th. we want to go to chicago"])
def test_we_beside_one_companion_is_two_to_confirm(text):
    assert people(text) == (2, True)


@pytest.mark.parametrize("text", ["I'm his assistant and won't be going. Mr. Patel and his family: Mrs. Patel and their kids",
                                  "They and their granddaughter will travel. I am the assistant to Mr. and Mrs. Roy."])
def test_families_named_in_parts_are_asked(text):
    v, unsure = people(text)
    assert v is None or unsure


@pytest.mark.parametrize(
    "text, n",
    [
        # the writer's own role is no companion
        ("I am a Spanish teacher organising a trip for six students and myself", 7),
        ("I'm the coach and I'm taking 4 players", 5), ("I am his assistant; I'm booking for Mr. Hale and his wife, "
                                                        "they fly on Monday", 2),
        # relation words that name no one travelling: a rule, a greeting, visitors, someone who stays or is gone
        ("me + my 2 kids (3 and 5), somewhere that allows young children", 3),
        ("me, my wife and our baby daughter; the place must accept babies", 3),
        ("Dear friends at the travel service, my husband and I would like to go", 2),
        ("I and my boyfriend want a place where our friends can visit us", 2),
        ("My grandmother passed away last month. My brother and I need to be there", 2),
        ("my sister lives in Denver; me and my husband want to go", 2),
        # the one who takes companions along, named before ("she's travelling with one colleague")
        ("I'm booking for my director. She's travelling with one colleague.", 2),
        ("My son is touring universities. So he and I will go from Chicago", 2),
        # pets named by breed, with a name
        ("my wife and I have two rescue greyhounds coming along", 2), ("My wife and I, plus our old Labrador, Max", 2),
        # ages after "of"
        ("we are 4 persons: me, my wife and our two sons of 6 and 8 years", 4),
        # "his", "her", "their" speak of others: a trip booked for them
        ("I'm organising a trip for my boss and his daughter", 2), ("a trip for my son and his friend, 600 total", 2),
    ],
)
def test_roles_rules_visitors_and_others(text, n):
    assert people(text) == (n, False)


@pytest.mark.parametrize(
    "text, n",
    [
        # ages in words after a companion, then the list goes on
        ("my husband and me, our twins (they're six), and my mother-in-law", 5),
        ("me, my wife and our son (he's nine) and my dad", 4),
        # "twin boys", "triplet girls": how many the word says
        ("me, my wife and our twin boys (aged 4)", 4), ("our triplet girls and I", 4),
        # the writers describe themselves, then take companions along
        ("two Aussie grandparents here, taking our grandson (he's 15)", 3),
        ("a retired couple here, bringing our granddaughter", 3),
        # a verb that takes the companions along may stand a few words before them
        ("I'm a music teacher bringing a string quartet (4 students)", 5), ("I'm taking a small group of 6 kids", 7),
        # school trips
        ("myself, one parent volunteer and four pupils, all aged 8 or 9", 6),
        ("me, my co-leader, and four girls who are 7 and 8", 6), ("two teachers and 10 pupils", 12),
        ("myself, my partner and our lad, who is 8", 3),
    ],
)
def test_ages_in_words_twins_self_descriptions_and_school_trips(text, n):
    assert people(text) == (n, False)


@pytest.mark.parametrize("text", ["I am Carlos, I travel alone from Los Angeles", "Hi, this is Greg. Just me, flying out Monday",
                                  "My name is Ana and I will travel by myself"])
def test_the_writers_own_name_is_no_companion(text):
    assert people(text) == (1, False)


@pytest.mark.parametrize(
    "text",
    [
        "Total members I will confirm after discussing with my in-laws",
        "I don't know yet how many students will sign up", "we're not sure how many of us will come, maybe 4",
        "the head count is still to be confirmed",
    ],
)
def test_a_count_not_known_yet_is_missing(text):
    v, unsure = people(text)
    assert v is None or unsure


def test_an_unknown_word_in_a_companion_list_is_asked():
    # "our bairn": a word the tables do not know, where a companion stands
    assert people("me, my wife and our bairn")[1] is True
    assert people("just me and my shadow lol, solo trip")[0] == 1


def test_solo_beside_companions_is_asked():
    assert people("travelling alone, well, with my sister")[1] is True


@pytest.mark.parametrize(
    "text, n",
    [
        # someone else takes the companions along: the boss and those named
        ("my boss doesn't drive and wants to take his wife and mother-in-law to Boston", 3),
        ("my boss Ms. Kim would like to go to Miami with her husband and their two teenagers", 4),
        # relation words that describe something else, the past, people left behind, a friends' house
        ("I'm the leader of a small Girl Scout troop: me, my co-leader, and four girls who are 7 and 8", 6),
        ("my sister and I, a girls trip at last", 2), ("My sister and I have wanted this since we were kids", 2),
        ("We'll leave the kids (4 and 6) with my mother. My husband and I want to go", 2),
        ("my wife and I will be starting from our friends' house in Tampa", 2),
        ("my husband and I (we are staying in DC with friends)", 2),
        ("Drama teacher here. I'm taking 4 of my students to New York", 5),
        ("I'm a Chinese-language teacher taking 4 students to San Francisco", 5),
        # "alone in our room" is no solo trip; capitalised words that are not people
        ("we are two students and we want to be alone in our room", 2),
        ("my husband and I want Creole, Cajun and French food", 2),
    ],
)
def test_takers_modifiers_and_people_left_behind(text, n):
    assert people(text) == (n, False)


@pytest.mark.parametrize("text", ["me and jake from denver, 800", "jess and i wanna go to austin", "me + ana, march 3-5"])
def test_a_lowercase_name_beside_the_writer_is_asked(text):
    assert people(text)[1] is True


@pytest.mark.parametrize("text, n", [("it's 2 blocks from the beach, just me", 1), ("we're 4, it's 10 minutes away", 4),
                                     ("actually its 3 now", 3), ("that's 5 including me", 5), ("just us 2, 1100", 2)])
def test_weak_total_introductions_need_a_count_after_them(text, n):
    assert people(text)[0] == n


@pytest.mark.parametrize(
    "text",
    [
        # numbers no one states: asked, never read as one
        "me and a few friends", "me and several coworkers", "me + some buddies from work", "two families from Ohio",
        "my wife, myself and the kids (3)", "me and the mrs, plus the kids",
    ],
)
def test_vague_numbers_of_companions_are_asked(text):
    v, unsure = people(text)
    assert v is None or unsure


@pytest.mark.parametrize(
    "text, n",
    [
        ("me and the mrs", 2), ("me and my +1", 2), ("a family of 4 plus grandma", 5), ("party of 3 + my mom", 4),
        ("us two + the dog", 2), ("Party: 4", 4), ("Adults: 2, Children: 1", 3), ("adults 2 / kids 2", 4),
        ("No. of travellers: 3", 3), ("my daughter (12) and I", 2), ("me and my 3 kids ages 2-8", 4),
    ],
)
def test_more_ways_to_give_a_count(text, n):
    assert people(text) == (n, False)


@pytest.mark.parametrize("text, n", [("me and my wife with two four-year-olds", 4), ("my husband, me and a six-year-old", 3),
                                     ("we're two adults and two 5-year-olds", 4)])
def test_children_named_by_an_age_in_words(text, n):
    assert people(text) == (n, False)


def test_how_many_of_something_else_is_no_unknown_count():
    assert people("we're a retired couple, 6 days. We haven't decided how many towns to stop in.") == (2, False)


def test_a_word_taken_back_inside_a_companion_phrase():
    assert people("I'm a geography teacher taking five of my A-level... sorry, senior students") == (6, False)


@pytest.mark.parametrize(
    "text, n",
    [
        ("It'll be my 3 kids, my husband, and yours truly", 5), ("Party of 2 adults and 1 child", 3),
        ("Me + the fam (5 total)", 5), ("me n my 2 munchkins", 3), ("Me, the wife and 3 kiddos", 5),
        ("taking my 6 bridesmaids to Denver for the hen do", 7), ("2 adults, 1 senior", 3),
        ("our group: 3 couples", 6), ("My husband and I + our 3 fur babies", 2),
        ("Kindly book for 4 pax including 1 infant", 4),
    ],
)
def test_probe_classes(text, n):
    assert people(text) == (n, False)


def test_solo_with_a_companion_who_may_join_is_asked():
    assert people("flying solo this time, my wife might join later")[1] is True


@pytest.mark.parametrize("text, n", [("me and 1 other, 700", 2), ("I'm bringing the kids (all 3 of them)", 4)])
def test_one_other_and_all_of_them(text, n):
    assert people(text) == (n, False)


# ---------------------------------------------------------------------------------------------------------------
# Round 3 (issue 13, "make it generalise"): classes named from the misses on author E's requests; the variants of
# each class were written for the class before running the reader on them.

def value(text):
    return find_people(Text(text)).value


def _parsed_people(tp, text):
    import datetime as dt

    from tripsmt.planner.extract import parse_request

    f = parse_request(text, tp, today=dt.date(2022, 3, 1)).fields["people_number"]
    return f.value, f.uncertain


@pytest.mark.shared
@pytest.mark.parametrize(
    "text, n",
    [
        # a number another reader used (a day, a date, a length, a city count) is no traveller
        ("knoxvile to ashville 2 days march 26 27 my wife and me $450", 2),
        ("Trip request:\n- From: Seattle\n- To: San Diego\n- Dates: 2022-03-14 to 2022-03-17\n- Travelers: 2 adults", 2),
        ("chicago to detroit march 10 11 12 me and my son 700", 2), ("from tampa to miami on the 3rd 4th and 5th 2 people $600", 2),
        ("Reno to Vegas 4 days 3 of us 900", 3), ("denver to phoenix march 21 22 23 my mom and i $1000", 2),
        ("Atlanta -> Savannah, 2022-03-09 - 2022-03-11, Guests: 3", 3), ("Miami to Orlando March 18 19 20 my husband and I", 2),
        ("Boston to Philly, 3/12-3/14 3 friends and me, $900", 4), ("to Oregon from Boise 5 days 2 cities 2 adults $2000", 2),
    ],
)
def test_a_number_another_reader_used_is_no_traveller(tp, text, n):
    assert _parsed_people(tp, text)[0] == n


@pytest.mark.shared
@pytest.mark.parametrize(
    "text, n",
    [
        # a small number set off by itself in a terse request, that no reader explains: the travellers, to confirm
        ("San Fran from San Diego, 3/21-3/23, two, 1400", 2), ("boston to nyc, march 3-5, 3, $900", 3),
        ("LA to SF, 3/1-3/3, 2, 1k", 2), ("denver to aspen, 4 days from 3/12, four, 2000", 4),
        ("tampa to miami | march 4-6 | 2 | 900", 2), ("Austin from Dallas, 3/4-3/6, one, 500", 1),
        ("chicago->detroit; 3/8-3/10; 2; $700", 2), ("Seattle to Portland, March 5 to 7, 3, 1200 dollars", 3),
        ("phoenix to tucson, mar 2-4, 2, $500", 2), ("Houston - Austin - march 11 to 13 - 4 - $1600", 4),
    ],
)
def test_a_small_number_set_off_by_itself_is_the_count_to_confirm(tp, text, n):
    assert _parsed_people(tp, text) == (n, True)


@pytest.mark.parametrize(
    "text, n",
    [
        # a slip in a group word
        ("famly of 3", 3), ("familly of 4", 4), ("a grup of 5", 5), ("fmaily of 3", 3), ("famiy of four", 4),
        ("gruop of 3", 3), ("faimly of 5", 5), ("familiy of 4", 4), ("famliy of 3", 3), ("a gorup of 6 friends", 6),
    ],
)
def test_a_slip_in_a_group_word(text, n):
    assert value(text) == n


@pytest.mark.parametrize(
    "text, n",
    [
        # "so" or "it's" before a number that is no count; "me + 1." before a full stop is two
        ("PCS'ing soon so one last trip: me + spouse + 3 kids (ages 2, 4, 9)", 5), ("so one more thing: me and my wife", 2),
        ("so two days there, just me", 1), ("Me + 1.", 2), ("me +1.", 2), ("me + 1, $500", 2), ("Me and 1 more.", 2),
        ("just me + 2.", 3), ("so 4.", 4), ("its me and 2 others.", 3),
    ],
)
def test_weak_totals_and_bare_companions_before_a_stop(text, n):
    assert value(text) == n


@pytest.mark.parametrize(
    "text",
    [
        # a capitalised word after "the" is a place or a thing, not someone's name
        "Please avoid anything near the Strip, I hate noise. Just me.", "Near the Capitol, I'd like quiet. Solo.",
        "I love the Ozarks and I go every year, just me.", "Staying by the Pier, I think. Just me.",
        "Close to the Riverwalk and I'm happy. Travelling solo.", "Not far from the Gulch, I hope. Just me.",
        "Anything but the Loop, I'm alone.", "The Mall and I go way back, just me this time",
        "away from the Quarter, I need sleep. solo trip", "Somewhere near the Embarcadero, I guess. Just me.",
    ],
)
def test_a_capitalised_word_after_the_is_no_name(text):
    r = find_people(Text(text))
    assert r.value == 1 and not r.uncertain


@pytest.mark.parametrize(
    "text, n",
    [
        # "TBD" about something else is no unknown head count
        ("Need: Minneapolis to Milwaukee, 2 pax, budget TBD, dates 3/3-3/5.", 2), ("3 ppl, dates TBD", 3),
        ("budget tbc, 4 people", 4), ("2 adults, hotel TBD", 2), ("me and my wife, budget to be confirmed", 2),
        ("4 of us, budget: will confirm", 4), ("two people, return date TBD", 2), ("family of 4, budget TBC later", 4),
        ("we're 3; exact dates tbd", 3), ("party of 2, final budget tbd", 2),
    ],
)
def test_tbd_about_another_field_is_no_unknown_count(text, n):
    assert value(text) == n


@pytest.mark.parametrize("text", ["number of people TBD", "headcount tbd", "Travelers: TBD", "how many of us: tbc"])
def test_tbd_about_the_count_is_missing(text):
    assert value(text) is None


@pytest.mark.parametrize(
    "text, n",
    [
        # a count taken back: the later one, whatever follows it
        ("Trip for 3, no wait, 4 (forgot my nephew)", 4), ("3 of us, sorry, 4", 4), ("for two... make that three", 3),
        ("party of 5 -- actually 6", 6), ("2 people, no, 3 people", 3), ("for 6, oops, 7 of us", 7),
        ("4 ppl. Correction: 5 ppl", 5), ("two adults, wait, three adults", 3), ("for 3? no 4 (my cousin is coming)", 4),
        ("It's 2 of us. Actually, 3 (my sister joins)", 3),
    ],
)
def test_a_count_taken_back(text, n):
    assert value(text) == n


@pytest.mark.parametrize(
    "text, n",
    [
        # a total with companions added after it
        ("us two + our grandson who's 3", 3), ("we two and our daughter", 3), ("just us 2 and the baby", 3),
        ("we're 2 + our son", 3), ("us 3 and grandma", 4), ("us four plus my niece", 5), ("us two & my brother", 3),
        ("the two of us and my dad", 3), ("2 of us plus my mom", 3), ("us 2 + a toddler", 3),
        ("we're 2 + a dog", 2),
    ],
)
def test_a_total_with_companions_added(text, n):
    assert value(text) == n


@pytest.mark.parametrize(
    "text, n",
    [
        # a word for a group explained in parentheses, and ages in parentheses inside a list
        ("Myself and family (wife + 2 kids, both above 10)", 4), ("me and the family (husband and 3 kids)", 5),
        ("I'm taking my family (wife and two kids)", 4), ("4 students (all 16-17) and me", 5),
        ("2 colleagues (both vegetarian) and I", 3), ("my parents (both in their 70s) and me", 3),
        ("me and my family (my wife and our 2 boys)", 4), ("Myself + family (hubby, 3 kids)", 5),
        ("our group (me, my brother and his wife)", 3), ("my crew (me + 3 friends)", 4),
    ],
)
def test_groups_explained_in_parentheses(text, n):
    assert value(text) == n


@pytest.mark.parametrize(
    "text, n",
    [
        # the writer goes with a companion named by a pronoun; a pronoun for a pet is no one
        ("need to get my elderly father to Tucson, he can't fly anymore, I'll go with him.", 2),
        ("my mom can't drive so I'm going with her", 2), ("my son has a tournament, I'll take him", 2),
        ("my grandma wants to see the coast; I'm taking her", 2), ("my wife wants Miami, I'll go with her", 2),
        ("my friend is flying in and I'll travel with him", 2), ("I'll accompany my mother", 2),
        ("My sister wants to see Austin. I'll join her.", 2),
        ("My cat has more travel experience than me. I'm going to Miami with her.", 1),
        ("my dog loves the beach, I'm taking him to Miami", 1), ("me and my pup, I'm bringing her along", 1),
    ],
)
def test_pronoun_companions(text, n):
    assert value(text) == n


@pytest.mark.parametrize(
    "text",
    [
        # companions of the past, or gone, beside the writer alone now
        "My late husband and I always went to Sarasota. I'd like to go back on my own for a week.",
        "my ex and I used to go there; this time it's just me", "Since my wife passed, I travel alone.",
        "My husband and I went last year; this year I'm going solo.",
        "my former roommate and I went to Austin in college. Now I'm going back alone.",
        "we used to go as a family, but it's just me now",
        "I lost my husband last year and want to go to Tucson by myself.",
        "My late wife loved Savannah. Just me this time.",
        "My girlfriend and I broke up, so it's a solo trip now.",
        "I went with my brother in 2019; this time I'm on my own.",
    ],
)
def test_companions_of_the_past_beside_a_solo_trip(text):
    assert value(text) == 1


@pytest.mark.parametrize(
    "text, n",
    [
        # a number before a word for people no table knows is that many people, to confirm: compounds of a
        # relation word ("labmates", "bandmates"), "N of our <people>", agent nouns ("food lovers", "birders")
        ("me and 2 labmates going to dc", 3), ("me and 3 bandmates", 4), ("me and 2 housemates, $600", 3),
        ("my 2 shipmates and I", 3), ("Booking for two of our VPs (I won't be travelling)", 2),
        ("booking for three of our engineers, they fly out monday", 3), ("two food lovers, $1,100", 2),
        ("Three dudes, one car, zero plans", 3), ("4 bros from college, $1,600", 4), ("two wine snobs, 900", 2),
        ("5 fellas on a golf trip", 5), ("two birders from Ohio", 2), ("3 hockey dads, 1200", 3),
        ("me and three of my teammates", 4), ("2 retired schoolteachers", 2),
    ],
)
def test_a_number_before_an_unknown_word_for_people(text, n):
    assert value(text) == n


@pytest.mark.parametrize(
    "text",
    [
        # a number before a thing is no traveller
        "2 of us, we want to see two museums", "3 of us, 2 bags each", "just me, two beaches in one day",
        "2 ppl, 3 stops along the way", "the two of us, 2 queen beds", "me and my wife, two dinners out",
        "a group of 3 people; smoking is one of our requirements", "2 of us, two of our reservations fell through",
        "3 of us, three of our favourite activities",
    ],
)
def test_a_number_before_a_thing_is_no_traveller(text):
    r = find_people(Text(text))
    assert r.value in (1, 2, 3) and not r.uncertain


@pytest.mark.parametrize(
    "text",
    [
        # a booking for one titled name, with no word of the writer (probe 6: "On behalf of Dr. Patel: …")
        "On behalf of Dr. Patel: Chicago to Detroit, March 8-10, lodging and meals not to exceed $1,400.",
        "For Ms. Alvarez: LAX to Vegas and back, March 11-13. Budget 1800.",
        "Trip for Mr. Okafor - Houston to Austin, 3/4-3/6, $900", "Request for Prof. Lindqvist: Boston to Albany, March 9-10",
        "Booking for Mrs. Reyes. Miami to Tampa, March 2-4.",
        "Itinerary for Miss Holloway: Denver to Boise, March 5-7",
        "For Dr. Singh — Chicago to Milwaukee, Mar 3-4, budget $500", "Please book for Mr. Chen. Needs a private room.",
    ],
)
def test_a_booking_for_one_titled_name(text):
    assert value(text) == 1


@pytest.mark.shared
@pytest.mark.parametrize("text", ["on behalf of Mr. Brandt, Atlanta to Savannah, 3/15-3/17",
                                  "Travel for Dr. Nakamura, Seattle to Portland, March 21-23, $700"])
def test_a_booking_for_one_titled_name_before_the_places(tp, text):
    assert _parsed_people(tp, text)[0] == 1


@pytest.mark.parametrize("text", ["Trip for Dr. Patel and me", "For Mr. and Mrs. Lee: Boston to NYC",
                                  "for Dr. Patel, we need two rooms", "booking for Ms. Alvarez and my husband"])
def test_a_titled_name_beside_the_writer_or_another(text):
    assert value(text) != 1


@pytest.mark.parametrize(
    "text",
    [
        # one person named or by role, booked for by someone who does not travel
        "For Ms. Alvarez: LAX to Vegas and back, March 11-13. Budget 1800. She'd like Italian options.",
        "Arranging travel for our board chair: Washington to Chicago. He will not drive himself.",
        "TRV REQ #4471: traveler J. Kim; ORD to MSP; dep 03/09/2022; ret 03/11/2022",
        "TRV REQ #4502: traveler T. Brandt; LGA to ATL; budget: pending approval.",
        "Passenger: Mr. Jones. Boston to Denver, March 3-5.", "Traveller: Dr. A. Singh, Chicago to Austin",
        "Please book for Mr. Chen. He needs a private room.", "a trip for our provost; she won't fly",
        "Arranging a trip for the head of sales; he prefers Italian food.", "travel for Dr. Okafor, who flies out Monday",
        "Booking on behalf of our new hire. She starts in Denver on March 7.",
    ],
)
def test_one_person_booked_for_by_name_or_role(text):
    assert value(text) == 1


@pytest.mark.parametrize(
    "text",
    [
        # no one label and one name: not one traveller
        "Traveler: Smith and Jones, Boston to Denver", "Passengers: Mr. Jones, Mrs. Jones", "traveller names: Ann and Bob",
        "Traveler Reviews matter to us, 3 of us", "passenger Seats by the window for the 2 of us",
        "Arranging travel for our board chair and his wife: Washington to Chicago. He will not drive.",
        "for our team lead; we will all go with him, 4 of us",
    ],
)
def test_no_single_labelled_or_role_traveller(text):
    assert value(text) != 1


def test_a_role_spoken_of_as_he_or_she_is_read_to_confirm():
    r = find_people(Text("Arranging a trip for the head of sales; he prefers Italian food."))
    assert (r.value, r.uncertain) == (1, True) and "he or she" in r.note


@pytest.mark.parametrize(
    "text, n",
    [
        # the writer and first names in lower case, listed: that many, to confirm
        ("guys trip!! its me, jake, tyler, marcus and dev. from denver", 5), ("me, sam and alex going to austin", 3),
        ("me, tom, and priya, 900 total", 3), ("me jess and kate, march 4-6", 3), ("me & jo & lee", 3),
        ("its me, ana, bea, cam, dee and eve lol", 6), ("me + raj + tom, chicago to detroit", 3),
        ("jake, tyler and me from denver", 3), ("me, nico and sofia (my cousins)", 3), ("me and dev", 2),
    ],
)
def test_the_writer_and_first_names_in_lower_case(text, n):
    r = find_people(Text(text))
    assert r.value == n and (r.uncertain or n == 2)


@pytest.mark.parametrize("text", ["me, food and fun", "me, nothing and nobody", "me, march and april", "me, myself and i"])
def test_a_list_of_everyday_words_is_no_confident_count(text):
    r = find_people(Text(text))
    assert r.value in (None, 1) or r.uncertain


@pytest.mark.parametrize(
    "text, n",
    [
        # a free word between "my" and a relation word describes the relation ("my business partner"): one person
        ("me and my business partner, austin to dallas", 2), ("my lab partner and I need a break", 2),
        ("me + my duo partner, from philly", 2), ("me and my nerdy boyfriend. no idea on money", 2),
        ("Me & my tennis partner, 900 total", 2), ("me, my crazy aunt and my cousin", 3),
        ("my dance partner and me from Reno", 2), ("me and my study buddy", 2),
        ("myself and my hiking buddy, march 3-5", 2), ("me and my amazing husband and our toddler", 3),
        ("Just me and my business partner.", 2), ("me and my gym buddy and his brother", 3),
    ],
)
def test_a_free_word_before_a_relation_describes_it(text, n):
    assert people(text)[0] == n


@pytest.mark.parametrize(
    "text, n",
    [
        # a slip of the keyboard in a short relation word or a word that counts everyone: read, to confirm
        ("me and my wfie 1400 dollrs", 2), ("me and my wief", 2), ("me n my anut", 2), ("my gril and me", 2),
        ("3 poeple, $1200", 3), ("4 peopel", 4), ("5 travelres", 5), ("2 gusets from Reno", 2), ("3 pepole", 3),
        ("two poeple, 900", 2), ("6 indivduals", 6), ("Pittsburg to Philidelphia, Mrach 9-11, 3 poeple, $1200", 3),
    ],
)
def test_a_slip_in_a_short_relation_or_a_count_word(text, n):
    assert people(text)[0] == n


@pytest.mark.parametrize(
    "text, n",
    [
        # a group named by its size ("a 4-piece band", "5 man team"): that many travel
        ("we're a 4-piece band on tour", 4), ("tournament in dallas mar 25-27, 5 man team, from houston", 5),
        ("a 3 piece band from Austin", 3), ("our 6-person team needs rooms", 6), ("5-man crew heading to Tulsa", 5),
        ("we are a five piece band", 5), ("4 member team, chicago to detroit", 4), ("a 4 person group from Reno", 4),
        ("a ten person group, $5000", 10), ("two man team, 900 bucks", 2), ("7-woman squad, girls trip", 7),
    ],
)
def test_a_group_named_by_its_size(text, n):
    assert people(text)[0] == n


@pytest.mark.parametrize(
    "text, n",
    [
        # the writer stays behind and counts the others: "the three of them", "the both of them"
        ("Sending my 3 stylists to a show in Phoenix. I stay behind. $1,500 for the three of them.", 3),
        ("I'm sending my two bakers. I'm not going myself. Keep it under $900 for the both of them.", 2),
        ("booking for my employees, I'm not going. budget 2000 for the four of them", 4),
        ("I won't be going; all 5 of them need rooms", 5), ("I'm staying behind, it's for the two of them", 2),
        ("not travelling myself - the 3 of them fly out of Denver", 3),
        ("my kids are going, without me. both of them are teens", 2),
        ("I'll stay behind with the dog; the two of them want Miami", 2),
        ("I am not going with them. the four of them like Italian food", 4),
        ("Booking for my interns (I'm not coming), all six of them, from Austin", 6),
        ("me and my 2 kids, the two of them love pizza", 3),
    ],
)
def test_the_writer_stays_and_counts_the_others(text, n):
    assert people(text)[0] == n


@pytest.mark.parametrize(
    "text, n",
    [
        # "leave" in the sentence before is a departure, not companions left behind
        ("I'll arrive Thursday 3/24 and leave Sunday. Me, my wife and our 5-year-old. $1,400.", 3),
        ("we leave friday. me and my 2 kids", 3), ("Leaving March 3. My husband and I", 2),
        ("we leave on the 4th; me, my mom and my sister", 3), ("Want to leave early! Me + 3 friends", 4),
        ("We have to leave by noon. My parents and I", 3), ("I leave Sunday. My wife, our son and me", 3),
        ("leave 3/10. me, my gf and her sister", 3), ("Leaving Tues. Me and my two daughters", 3),
        ("we can leave whenever: me, my bro and his wife", 3),
    ],
)
def test_leave_in_the_sentence_before_leaves_no_one(text, n):
    assert people(text)[0] == n


@pytest.mark.parametrize(
    "text, n",
    [
        # a sum written out with "=": its result is the total
        ("gaming bootcamp w/ my team, 4 of us + coach = 5. from huntsville", 5), ("me + 2 friends = 3", 3),
        ("my wife, 2 kids and me = 4 people", 4), ("me+bf+his mom = 3", 3), ("2 adults + 1 kid = 3", 3),
        ("us 2 + grandma = 3, from Reno", 3), ("5 players + 1 manager = 6 total", 6), ("me, sis, mom = 3 ppl", 3),
        ("the band (4) + our tech = 5", 5), ("3 nights = $600, 2 of us", 2), ("4 of us plus our driver = 5", 5),
    ],
)
def test_a_sum_written_out_gives_its_total(text, n):
    assert people(text)[0] == n


@pytest.mark.parametrize(
    "text, n",
    [
        # a bare word for a couple after the two of them names them again ("me and my wife, honeymoon")
        ("Me and my wife, honeymoon. $6,000.", 2), ("me and my husband, honeymoon!! $3000", 2),
        ("my fiance and I, honeymooning in Maui", 2), ("me + my wife, newlyweds", 2),
        ("my wife and me, honeymooners, from Denver", 2), ("Just married! me and my wife, honeymoon", 2),
        ("me and my partner, duo", 2), ("me & bf, couple, 1200", 2), ("my husband and I, newlyweds, no flying", 2),
        ("me and my gf, pair of broke students", 2),
        ("me and my wife and another couple", 4), ("me, my wife and two couples", 6),
    ],
)
def test_a_bare_couple_word_names_the_two_again(text, n):
    assert people(text)[0] == n


@pytest.mark.parametrize(
    "text, n",
    [
        # "we're 19" beside a companion list of fewer people is their age, not their number
        ("me and my 2 besties (we're 19) want to go to myrtle beach", 3), ("me and my wife (we're 30)", 2),
        ("me and 2 friends (we are 20)", 3), ("my bf and i (we're 22), $500", 2), ("me + 3 buddies (we're 18), spring break", 4),
        ("my sister and me (we're 17)", 2), ("we're 19 and 20, me and 2 friends", 3), ("me and my roommate (we're 21 lol)", 2),
        ("me and my 2 cousins. we're 16", 3), ("me and my gf, we are 24", 2),
        ("me and my friends, we're 14.", 14),
    ],
)
def test_we_are_an_age_beside_a_smaller_list(text, n):
    assert people(text)[0] == n


@pytest.mark.parametrize(
    "text, n",
    [
        # "two of my squad": that many of a group of no stated size
        ("me and 2 of my squad, from seattle", 3), ("me + 4 of my crew", 5), ("3 of my team and me", 4),
        ("me and two of my family", 3), ("me and 2 of my relatives", 3), ("taking 5 of my team to Austin", 6),
        ("me plus 2 of my gang", 3), ("me n 3 of the squad", 4), ("me & 2 of my fam", 3), ("four of my crew and I", 5),
        ("me and my squad", None),
    ],
)
def test_some_of_a_group_of_no_stated_size(text, n):
    assert people(text)[0] == n


@pytest.mark.parametrize(
    "text, n",
    [
        # "six with me", "(7 including me)": a total that counts the writer
        ("Taking my crew of five (six with me) from Tulsa", 6), ("my team, 4 with me", 4), ("my crew (7 including me)", 7),
        ("the band, 5 incl. me", 5), ("bringing my students, 12 counting me", 12), ("my cousins, 6 with me", 6),
        ("me and the kids, 4 including me", 4), ("my family (five with me)", 5), ("taking my staff, 8 incl me", 8),
        ("we are taking a crew of 3 (4 with me)", 4),
    ],
)
def test_a_count_with_the_writer_in_it(text, n):
    assert people(text)[0] == n


@pytest.mark.parametrize(
    "text, n",
    [
        # "I" after a comma that starts a new clause ("my parents, I won't be going") is no one in the list
        ("I'm booking this for my parents, I won't be going. They live in Sarasota.", 2),
        ("booking for my sister, I am not going", 1), ("for my two kids, I won't travel", 2),
        ("my mom and dad, I will not be going with them", 2), ("my boss and his wife, I won't be going", 2),
        ("for my 3 kids, I am staying home", 3), ("a trip for my grandparents, I won't be going myself", 2),
        ("for my brother and his wife, I am not coming", 2), ("booking for my in-laws, I won't be going along", 2),
        ("for my niece, I will not travel", 1),
        ("my wife, my son and I", 3), ("my wife, I and our son", 3), ("my husband, I, and the baby", 3),
    ],
)
def test_i_starting_a_new_clause_is_no_companion(text, n):
    assert people(text)[0] == n


@pytest.mark.parametrize(
    "text, n",
    [
        # "we'll bring our 2-year-old" in a sentence after the writer's list: the companion comes on top
        ("Me and my wife, from DC. We'll bring our 2-year-old so the place must allow kids under 10.", 3),
        ("me and my husband. we're bringing our son", 3), ("me + my bf. we're bringing his little sister", 3),
        ("Me and my wife. We are bringing our baby.", 3), ("me and my partner, march 3-5. we'll take our 4yo too", 3),
        ("Me and my mom; we'll bring my niece", 3), ("me and my sister. We'll bring her baby.", 3),
        ("me and my wife. We're taking our twins", 4), ("My girlfriend and I. We will bring her daughter.", 3),
        ("Me and my wife and our son. We'll bring our son.", 3), ("my husband and I. we're bringing our dog", 2),
    ],
)
def test_a_companion_brought_in_the_next_sentence_comes_on_top(text, n):
    assert people(text)[0] == n


@pytest.mark.parametrize(
    "text, n",
    [
        # "x2", "2x" set off by itself in a list of the trip's fields: the travellers, to confirm
        ("DEN to Durango, 3/21-3/23, x2, $1k", 2), ("chicago to detroit, march 3-5, x3, 900", 3),
        ("nyc to boston | 3/4-3/6 | x2 | 700", 2), ("Austin to Dallas, 3/10-3/12, 2x, $800", 2),
        ("x4, seattle to portland, march 1-3", 4), ("miami to orlando, mar 5-7, x 2, 1k", 2),
        ("denver to aspen; 3/3-3/5; x2; $1200", 2), ("boston to nyc, march 9-11, 3x, 1200 total", 3),
        ("Reno to Vegas, 3/1-3/3, x5, $2500", 5), ("phoenix to tucson, 3/14-3/16, x2", 2),
    ],
)
def test_a_times_count_set_off_by_itself(tp, text, n):
    r = parse_request(text, tp, today=TODAY).fields["people_number"]
    assert (r.value, r.uncertain) == (n, True)


@pytest.mark.parametrize(
    "text, n",
    [
        # a companion who comes to visit the writer there is a visitor, not a traveller
        ("My boyfriend will come visit me while I'm there, so the place has to allow guests. Just me booking.", 1),
        ("my sister will come visit me on saturday. solo trip", 1), ("just me, my mom is coming to visit me there", 1),
        ("Solo. My husband may come visit one evening.", 1), ("just me; my gf will come see me on the 2nd day", 1),
        ("only me travelling, my brother is coming to see me for dinner", 1),
        ("it's just me, but my friend will come by to visit", 1), ("solo trip - my dad comes to visit me there", 1),
        ("just me. my cousin might come visit", 1), ("by myself, my partner will come to visit at the weekend", 1),
    ],
)
def test_a_companion_who_comes_to_visit_is_no_traveller(text, n):
    assert people(text)[0] == n


@pytest.mark.parametrize(
    "text, n",
    [
        # a list after "including" names some of the stated total, not more people
        ("Planning my sister's bachelorette! 7 girls total incl. me and the bride, Las Vegas", 7),
        ("5 people including me and my wife", 5),
        ("6 of us incl my husband and me", 6),
        ("8 friends total, including me and my sister", 8), ("a group of 10 incl. me and 2 teachers", 10),
        ("4 adults including me and my partner", 4), ("6 guys, including me and the groom", 6),
        ("party of 5 including my wife and I", 5), ("9 ladies incl. me, my mom and the bride", 9),
        ("3 travelers including myself and my son", 3), ("4 of us including me, my wife and our son", 4),
    ],
)
def test_a_list_after_including_is_part_of_the_total(text, n):
    assert people(text)[0] == n

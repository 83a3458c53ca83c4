"""Reading replies by rules: numbers, yes/no/quit, preferences in words, the user's own changes."""

from __future__ import annotations

import pytest
from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.repair import groups as G
from tripsmt.planner.repair.reply import (
    ACCEPT,
    CHANGE,
    CHOOSE,
    HELP,
    PREFER,
    QUIT,
    REJECT,
    UNKNOWN,
    read_reply,
)
from tripsmt.planner.spec import TripSpec

from tests.repair.conftest import _spec, xmas_spec


@pytest.fixture(scope="module")
def tp(repair_db):
    return TripSpec.from_dict(_spec(dest="Delta", transportation="no flight", room_type="entire room")), TravelDB(repair_db)


@pytest.fixture(scope="module")
def uc(xmas_db):
    spec = TripSpec.from_dict(xmas_spec(dest=("London", "Dubai"), flight_rule="non-stop", airlines=["Air France"],
                                        attraction_category=["Castle", "Botanical garden"]))
    return spec, TravelDB(xmas_db)


@pytest.mark.parametrize("text,kind,choice", [
    ("2", CHOOSE, 2), ("#3", CHOOSE, 3), ("option 1", CHOOSE, 1), ("the second one", CHOOSE, 2),
    ("yes, 2", CHOOSE, 2), ("last", CHOOSE, 3),
    ("yes", ACCEPT, 1), ("Y", ACCEPT, 1), ("ok!", ACCEPT, 1), ("sounds good", ACCEPT, 1),
    ("no", REJECT, None), ("None of these.", REJECT, None), ("nope", REJECT, None),
    ("q", QUIT, None), ("quit", QUIT, None), ("bye", QUIT, None),
    ("?", HELP, None), ("", UNKNOWN, None), ("purple monkey dishwasher", UNKNOWN, None),
])
def test_acts(tp, text, kind, choice):
    spec, db = tp
    r = read_reply(text, spec=spec, options=3, db=db)
    assert (r.kind, r.choice) == (kind, choice), r.reading


def test_a_number_beyond_the_menu_is_not_a_choice(tp):
    spec, db = tp
    r = read_reply("7", spec=spec, options=3, db=db)
    assert r.kind == UNKNOWN and r.problem == "there is no suggestion 7 (choose 1-3)"
    assert read_reply("yes", spec=spec, options=0, db=db).kind == UNKNOWN


@pytest.mark.parametrize("text,locks", [
    ("I won't change the budget", {G.BUDGET}),
    ("No, I will not change the budget.", {G.BUDGET}),
    ("the budget is fixed", {G.BUDGET}),
    ("I can't spend more", {G.BUDGET}),
    ("keep the destination", {G.DESTINATION}),
    ("No, I will not change the destination cities.", {G.DESTINATION}),
    ("I'd rather not change the city", {G.DESTINATION}),
    ("No, I will not change the transportation methods.", {G.TRANSPORTATION}),
    ("No, I will not change the house type.", {G.ROOM_TYPE}),
    ("the room type matters", {G.ROOM_TYPE}),
    ("no, keep Delta", {G.DESTINATION}),
    ("Delta is a must", {G.DESTINATION}),
    ("I will not pay more", {G.BUDGET}),
    ("we can't spend a cent more", {G.BUDGET}),
])
def test_preferences(tp, text, locks):
    spec, db = tp
    r = read_reply(text, spec=spec, options=3, db=db)
    assert r.locks == locks, r.reading
    assert r.kind in (PREFER, REJECT)
    assert (r.kind == REJECT) == text.lower().startswith("no")


def test_no_flying_is_a_wish_not_a_no(tp, repair_db):
    spec, db = tp
    r = read_reply("no flying", spec=spec, options=3, db=db)
    assert r.kind == PREFER and r.locks == {G.TRANSPORTATION} and not r.changes  # already "no flight"
    plain = TripSpec.from_dict(_spec(dest="Beta"))
    r = read_reply("no flying please", spec=plain, options=3, db=db)
    assert r.kind == CHANGE and r.changes[0].after == "no flight" and G.TRANSPORTATION in r.locks


@pytest.mark.parametrize("text,group,after", [
    ("make it $2,500", G.BUDGET, 2500), ("raise the budget to 3000", G.BUDGET, 3000),
    ("3k is my max", G.BUDGET, 3000), ("I can go up to 4,200 dollars", G.BUDGET, 4200),
    ("try Gamma instead", G.DESTINATION, "Gamma"), ("how about Beta?", G.DESTINATION, "Beta"),
    ("flights are fine", G.TRANSPORTATION, None), ("allow flights", G.TRANSPORTATION, None),
    ("a private room is fine", G.ROOM_TYPE, "private room"), ("any room is fine", G.ROOM_TYPE, None),
    ("forget the room type", G.ROOM_TYPE, None),
])
def test_own_changes(tp, text, group, after):
    spec, db = tp
    r = read_reply(text, spec=spec, options=3, db=db)
    assert r.kind == CHANGE, r.reading
    (c,) = [c for c in r.changes if c.group == group]
    assert c.after == after


def test_refusal_with_an_own_change(tp):
    spec, db = tp
    r = read_reply("no, but I could go to Gamma", spec=spec, options=3, db=db)
    assert r.kind == REJECT and r.changes[0].after == "Gamma"


def test_unsatchristmas_words(uc):
    spec, db = uc
    r = read_reply("No, I will not give up non-stop flights.", spec=spec, options=2, db=db)
    assert r.locks == {G.FLIGHT_RULE}
    r = read_reply("stops are fine", spec=spec, options=2, db=db)
    assert r.changes[0].group == G.FLIGHT_RULE and r.changes[0].after is None
    r = read_reply("add Emirates", spec=spec, options=2, db=db)
    assert r.changes[0].after == ["Air France", "Emirates"]
    r = read_reply("skip the botanical garden", spec=spec, options=2, db=db)
    assert r.changes[0].group == G.ATTRACTION_CATEGORY and r.changes[0].after == ["Castle"]
    r = read_reply("replace Dubai with Paris", spec=spec, options=2, db=db)  # Paris is the origin
    assert r.kind == UNKNOWN
    r = read_reply("No, I will not change the attraction categories.", spec=spec, options=2, db=db)
    assert r.locks == {G.ATTRACTION_CATEGORY}


def test_a_city_list_change_must_say_which_city_goes(xmas_db):
    db = TravelDB(xmas_db)
    spec = TripSpec.from_dict(dict(xmas_spec(dest=("London",)), org="Dubai"))
    r = read_reply("try Paris instead", spec=spec, options=1, db=db)
    assert r.changes[0].after == ["Paris"]
    two = TripSpec.from_dict(dict(xmas_spec(dest=("London", "Paris")), org="Dubai"))
    r = read_reply("what about Dubai", spec=two, options=1, db=db)  # Dubai is the origin: no change
    assert not r.changes


def test_no_feedback_reads_only_yes_and_no(tp):
    spec, db = tp
    assert read_reply("No, I will not change the budget.", spec=spec, options=1, db=db, feedback=False).locks == set()
    assert read_reply("no", spec=spec, options=1, db=db, feedback=False).kind == REJECT
    assert read_reply("make it $9,000", spec=spec, options=1, db=db, feedback=False).kind == UNKNOWN


@pytest.mark.parametrize("text", ["make it 99999999999999999999 days", "make it $1e308", "make it -$500",
                                  "make it 4 days"])
def test_no_budget_is_read_from_a_length_an_exponent_or_a_minus(tp, text):
    spec, db = tp
    r = read_reply(text, spec=spec, options=3, db=db)
    assert not any(c.group == G.BUDGET for c in r.changes), r.reading


def test_a_budget_may_be_set_on_a_trip_without_one(tp):
    spec, db = tp
    from dataclasses import replace

    r = read_reply("make it $2,500", spec=replace(spec, budget=None), options=3, db=db)
    assert [(c.group, c.after) for c in r.changes] == [(G.BUDGET, 2500.0)]

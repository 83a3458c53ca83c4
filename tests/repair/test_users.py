"""Mimic users: what they answer, that their words are read as meant, and full sessions."""

from __future__ import annotations

import pytest
from tripsmt.planner.errors import SpecError
from tripsmt.planner.repair import groups as G
from tripsmt.planner.repair.dialogue import Menu, RepairSession
from tripsmt.planner.repair.reply import read_reply
from tripsmt.planner.repair.suggest import suggest
from tripsmt.planner.repair.users import PAPER, USERS, MimicUser, user_types


def test_user_tables_follow_the_paper():
    assert [u.name for u in USERS["travelplanner"]] == ["always_agree", "budget", "destination", "transportation",
                                                        "house_type"]
    assert [u.name for u in USERS["unsatchristmas"]] == ["always_agree", "budget", "non_stop", "airline",
                                                         "attraction_category", "destination"]
    for ds, users in USERS.items():
        assert set(PAPER[ds]["none"]) == {u.name for u in users} | {"average"}


def test_user_types_by_name():
    assert [u.name for u in user_types("travelplanner", "budget,house_type")] == ["budget", "house_type"]
    assert len(user_types("unsatchristmas", "all")) == 6
    with pytest.raises(SpecError, match="unknown user"):
        user_types("travelplanner", "airline")
    with pytest.raises(SpecError, match="unknown dataset"):
        user_types("blocks")


@pytest.mark.parametrize("dataset", ["travelplanner", "unsatchristmas"])
def test_refusals_are_read_as_the_hard_wish(dataset, repair_db, spec_of):
    spec = spec_of(dest="Beta", room_type="entire room", house_rule="pets")
    for u in USERS[dataset]:
        if u.hard is None:
            continue
        r = read_reply(u.refusal, spec=spec, options=2)
        assert r.locks == {u.hard}, (u.name, r.reading)
        assert not r.changes


def test_a_user_takes_the_first_suggestion_that_keeps_its_wish(repair_db, spec_of):
    spec = spec_of(dest="Beta", room_type="entire room", house_rule="pets")
    menu = Menu(1, suggest(spec, repair_db).options)
    first = menu.options[0]
    assert first.groups == {G.HOUSE_RULE}
    agree = MimicUser(user_types("travelplanner", "always_agree")[0], spec)
    agree.show(menu)
    assert agree.ask("> ") == "yes"
    house = MimicUser(user_types("travelplanner", "house_type")[0], spec)
    assert house.ask("> ") == "quit"  # nothing shown yet
    room_first = Menu(1, sorted(menu.options, key=lambda o: G.ROOM_TYPE not in o.groups))
    assert room_first.options[0].groups == {G.ROOM_TYPE}
    house.show(room_first)
    pick = int(house.ask("> "))
    assert pick == 2 and G.keeps(spec, room_first.options[pick - 1].spec, G.ROOM_TYPE)
    dest = MimicUser(user_types("travelplanner", "destination")[0], spec)
    dest.show(Menu(1, [o for o in menu.options if G.DESTINATION in o.groups]))
    assert dest.ask("> ") == "No, I will not change the destination cities."
    quiet = MimicUser(user_types("travelplanner", "destination")[0], spec, feedback=False)
    quiet.show(Menu(1, [o for o in menu.options if G.DESTINATION in o.groups], single=True))
    assert quiet.ask("> ") == "no"


@pytest.mark.parametrize("user", ["always_agree", "budget", "destination", "house_type"])
def test_sessions_end_with_a_plan_that_keeps_the_wish(repair_db, spec_of, user):
    spec = spec_of(dest="Beta", room_type="entire room", house_rule="pets")
    u = user_types("travelplanner", user)[0]
    out = RepairSession(spec, repair_db, io=MimicUser(u, spec)).run()
    assert out.solved and (u.hard is None or G.keeps(spec, out.spec, u.hard))
    assert len(out.rounds) == 1


def test_no_feedback_user_needs_more_rounds(repair_db, spec_of):
    spec = spec_of(dest="Beta", room_type="entire room", house_rule="pets")
    u = user_types("travelplanner", "destination")[0]
    out = RepairSession(spec, repair_db, io=MimicUser(u, spec, feedback=False), ablation="no-feedback").run()
    assert out.solved and G.keeps(spec, out.spec, G.DESTINATION)
    with_words = RepairSession(spec, repair_db, io=MimicUser(u, spec), ablation="none").run()
    assert len(with_words.rounds) <= len(out.rounds)

"""Replies in many voices (tests/data/replies/replies.toml), each read exactly as a person meant it.

The cases were written as people answer a menu, before looking at how the rules read them. Every
case is read by the rules; a case marked ``or_unread`` may instead get "I could not read that"
(asked again, never acted on) — but no case may be read as something else. Beside the expected
reading, every reply of every case is checked for the one thing no reading may do: hold a wish
and let it change at once.
"""

from __future__ import annotations

import tomllib
from pathlib import Path

import pytest
from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.repair import groups as G
from tripsmt.planner.repair.reply import UNKNOWN, read_reply
from tripsmt.planner.spec import TripSpec

from tests.repair.conftest import _spec, xmas_spec

CASES = tomllib.loads((Path(__file__).parents[1] / "data" / "replies" / "replies.toml").read_text("utf-8"))["case"]
NONE = "__none__"  # TOML has no null: the wish is dropped


@pytest.fixture(scope="module")
def contexts(repair_db, xmas_db):
    tp, uc = TravelDB(repair_db), TravelDB(xmas_db)
    return {
        "tp": (TripSpec.from_dict(_spec(dest="Delta", transportation="no flight", room_type="entire room")), tp),
        "tpb": (TripSpec.from_dict(_spec(dest="Beta", house_rule="pets", room_type="shared room")), tp),
        "uc": (TripSpec.from_dict(xmas_spec(dest=("London", "Dubai"), flight_rule="non-stop", airlines=["Air France"],
                                            attraction_category=["Castle", "Botanical garden"])), uc),
    }


def _changes(reply) -> list:
    return sorted([c.group, c.after] for c in reply.changes)


def _expected_changes(case) -> list:
    return sorted([g, None if a == NONE else a] for g, a in case.get("changes", []))


@pytest.mark.parametrize("case", CASES, ids=[f"{c['ctx']}:{c['text'] or '<empty>'}" for c in CASES])
def test_reply_is_read_as_meant(contexts, case):
    spec, db = contexts[case["ctx"]]
    r = read_reply(case["text"], spec=spec, options=3, db=db)
    said = f"{case['text']!r} read as {r.kind}: {r.reading} ({r.problem})"
    if r.kind == UNKNOWN and case.get("or_unread") and case["kind"] != UNKNOWN:
        assert not r.changes and not r.locks and not r.unlocks, said
        return
    assert r.kind == case["kind"], said
    assert r.choice == case.get("choice"), said
    may = set(case.get("may_lock", []))
    assert set(case.get("locks", [])) <= r.locks <= set(case.get("locks", [])) | may, said
    assert r.unlocks == set(case.get("unlocks", [])), said
    assert _changes(r) == _expected_changes(case), said
    if "problem" in case:
        assert case["problem"] in (r.problem or ""), said


@pytest.mark.parametrize("case", CASES, ids=[f"{c['ctx']}:{c['text'] or '<empty>'}" for c in CASES])
def test_no_reading_holds_a_wish_and_changes_it(contexts, case):
    spec, db = contexts[case["ctx"]]
    r = read_reply(case["text"], spec=spec, options=3, db=db)
    said = f"{case['text']!r}: {r.reading}"
    assert not (r.locks & r.unlocks), said
    assert len({c.group for c in r.changes}) == len(r.changes), said
    # a wish kept and changed at once only when the change is the new rule to keep ("no flying")
    assert all(c.after is not None for c in r.changes if c.group in r.locks), said
    for g in r.locks | r.unlocks | {c.group for c in r.changes}:
        title = G.WISHES[g].title
        assert not (f"keep {title}" in r.reading and f"{title} may change" in r.reading), said

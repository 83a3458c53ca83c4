"""The planner on the shared datasets: the modified-unsat queries are unsat for the right
reasons, UnsatChristmas queries are unsat, and every satisfiable query gets a plan that the
independent verifier passes - under TravelPlanner's rules (the datasets' own), and under the
timeline rules a proven-best plan that keeps them too, or a proof that none does."""

from __future__ import annotations

import pytest

from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.rules import TIMELINE, TRAVELPLANNER
from tripsmt.planner.solve import solve
from tripsmt.planner.spec import load_specs
from tripsmt.planner.verify import verify

#: idx -> a label prefix the core must contain (the modification that made the query unsat)
UNSAT_DEV_REASONS = {
    1: "transportation_rule",  # no flight, and no road St. Petersburg -> Rockford
    3: "room_type[",  # shared room
    5: "room_type[",
    7: "room_type[",
    9: "transportation_rule",  # flights only
    11: "room_type[",
}

#: UnsatChristmas reason names -> label prefixes
UC_LABELS = {"non-stop": "flight_rule", "airlines": "airlines", "attraction": "attraction_category", "budget": "budget"}


def _verified(spec, db_path, db):
    r = solve(spec, db, timeout=120, rules=TRAVELPLANNER)
    assert r.status == "sat", (spec.idx, r.status, r.core, r.reason_unknown)
    v = verify(spec, r.plan, db_path)
    failed = {k: c.reason for k, c in {**v.commonsense, **v.hard}.items() if c.status == "fail"}
    assert v.passed, (spec.idx, failed)


def test_unsat_dev_queries_have_expected_reasons(shared, shared_tp_db):
    db = TravelDB(shared_tp_db)
    specs = load_specs(shared / "travelplanner" / "queries" / "unsat_dev.jsonl")
    assert {s.idx for s in specs} == set(UNSAT_DEV_REASONS)
    for s in specs:
        r = solve(s, db, timeout=60, rules=TRAVELPLANNER)
        assert r.status == "unsat", (s.idx, r.status)
        assert any(c.startswith(UNSAT_DEV_REASONS[s.idx]) for c in r.core), (s.idx, r.core)


def test_unsatchristmas_queries_are_unsat_with_a_listed_reason(shared, shared_uc_db):
    db = TravelDB(shared_uc_db)
    for s in load_specs(shared / "unsatchristmas" / "queries_dev.jsonl"):
        r = solve(s, db, timeout=60, rules=TRAVELPLANNER)
        assert r.status == "unsat", (s.idx, r.status)
        expected = {UC_LABELS[x] for x in s.extra["unsat_reason"]}
        # a minimal core names one conflict; it must involve a reason the dataset lists,
        # or the availability of flights that those reasons remove
        assert any(c.startswith(tuple(expected)) for c in r.core) or any(
            c.startswith("transport[") for c in r.core
        ), (s.idx, r.core, expected)


def test_dev_queries_without_transport_are_unsat(shared, shared_tp_db):
    db = TravelDB(shared_tp_db)
    specs = {s.idx: s for s in load_specs(shared / "travelplanner" / "queries" / "validation_dev.jsonl")}
    for idx in (4, 7, 43):
        r = solve(specs[idx], db, timeout=60, rules=TRAVELPLANNER)
        assert r.status == "unsat" and "transport[leg 0]" in r.core, (idx, r.core)


@pytest.mark.slow
def test_every_train_query_gets_a_verified_plan(shared, shared_tp_db):
    """Completeness witness: each train query has a human plan that passes, so all are sat."""
    db = TravelDB(shared_tp_db)
    specs = load_specs(shared / "travelplanner" / "queries" / "train.jsonl")
    assert len(specs) == 45
    for s in specs:
        _verified(s, shared_tp_db, db)


@pytest.mark.slow
def test_every_feasible_dev_query_gets_a_verified_plan(shared, shared_tp_db):
    db = TravelDB(shared_tp_db)
    for s in load_specs(shared / "travelplanner" / "queries" / "validation_dev.jsonl"):
        if s.idx in (4, 7, 43):
            continue
        _verified(s, shared_tp_db, db)


@pytest.mark.slow
@pytest.mark.parametrize("name", ["validation_dev.jsonl", "train.jsonl"])
def test_under_the_timeline_rules_every_query_is_proven_best_or_proven_impossible(shared, shared_tp_db, name):
    """The default objective and rules: every plan proven best and passing the timeline checks
    with the times it states; every query without one has none under TravelPlanner's rules
    either (no transport at all) or needs a day of more than 12 hours on the road."""
    db = TravelDB(shared_tp_db)
    for s in load_specs(shared / "travelplanner" / "queries" / name):
        r = solve(s, db, timeout=120)
        assert r.status in ("sat", "unsat"), (s.idx, r.reason_unknown)
        if r.status == "sat":
            assert r.optimal is True and r.rules == TIMELINE, (s.idx, r.reason_unknown)
            v = verify(s, r.plan, shared_tp_db, rules=TIMELINE, times=r.timeline)
            assert v.passed, (s.idx, v.reasons())
        else:
            assert "daily_driving" in r.core or "transport[leg 0]" in r.core, (s.idx, r.core)


"""The travel section API and the reference program: the spec a program describes is the spec it
was rendered from and encodes to the problem ``solve`` builds from the spec directly; the API
refuses malformed calls with a reason, and sections must make their required calls."""

from __future__ import annotations

import json

import pytest
import z3

from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.encode import encode_spec
from tripsmt.planner.spec import TripSpec
from tripsmt.planner.travel.api import ApiError, TripCalls, namespace
from tests.conftest import tiny_spec
from tests.travel.reference import reference_program, run_section
from tripsmt.planner.travel.sections import travel_sections

def read_jsonl(path) -> list[dict]:
    return [json.loads(line) for line in open(path, encoding="utf-8") if line.strip()]


ENCODED_FIELDS = ("org", "dest", "days", "visiting_city_number", "date", "people_number", "budget")


def _same_trip(a: TripSpec, b: TripSpec) -> None:
    for f in ENCODED_FIELDS:
        assert getattr(a, f) == getattr(b, f), f
    la, lb = a.local_constraint, b.local_constraint
    for f in ("house_rule", "room_type", "transportation", "flight_rule"):
        assert getattr(la, f) == getattr(lb, f), f
    for f in ("cuisine", "airlines", "attraction_category"):
        assert sorted(getattr(la, f) or []) == sorted(getattr(lb, f) or []), f


def _same_problem(spec: TripSpec, db: TravelDB) -> None:
    """The reference code's calls describe the trip of ``spec`` and encode to the very problem the
    encoder builds from ``spec`` itself (what ``solve`` encodes): the same labels, the same
    constraints in the same order."""
    calls = reference_program(spec, db)
    _same_trip(calls.spec(), spec)
    direct = encode_spec(spec, db, z3.Solver())
    via_api = encode_spec(calls.spec(), db, z3.Solver(), candidates=calls.candidates)
    assert via_api.labels == direct.labels
    ours, theirs = via_api.solver.assertions(), direct.solver.assertions()
    assert len(ours) == len(theirs) and all(a.eq(b) for a, b in zip(ours, theirs)), spec.to_dict()


def test_reference_program_describes_its_spec(tiny_db):
    db = TravelDB(tiny_db)
    for spec in (
        tiny_spec(),
        tiny_spec(local_constraint={"house rule": "pets", "cuisine": ["Chinese", "Indian"],
                                    "room type": "not shared room", "transportation": "no flight"}),
        tiny_spec(dest="Eastland", visiting_city_number=2, days=5,
                  date=[f"2022-03-0{d}" for d in range(1, 6)],
                  local_constraint={"transportation": "flight"}),
        tiny_spec(budget=None),
    ):
        _same_problem(spec, db)


def _shared_queries(shared, shared_tp_db, shared_uc_db):
    tp, uc = TravelDB(shared_tp_db), TravelDB(shared_uc_db)
    for name in ("validation_dev", "train", "unsat_dev"):
        for row in read_jsonl(shared / f"travelplanner/queries/{name}.jsonl"):
            yield TripSpec.from_dict(row), tp
    for row in read_jsonl(shared / "unsatchristmas/queries_dev.jsonl"):
        yield TripSpec.from_dict(row), uc


@pytest.mark.shared
def test_reference_program_round_trips_every_shared_query(shared, shared_tp_db, shared_uc_db):
    for n, (spec, db) in enumerate(_shared_queries(shared, shared_tp_db, shared_uc_db)):
        if n % 15:
            _same_trip(reference_program(spec, db).spec(), spec)
        else:  # encoding is slower: one query in fifteen here, every one in the slow test below
            _same_problem(spec, db)


@pytest.mark.shared
@pytest.mark.slow
def test_every_shared_query_encodes_the_same_through_the_section_api(shared, shared_tp_db, shared_uc_db):
    for spec, db in _shared_queries(shared, shared_tp_db, shared_uc_db):
        _same_problem(spec, db)


def test_every_section_has_steps_code_and_grammar(tiny_db):
    sections = travel_sections(tiny_spec(), TravelDB(tiny_db))
    assert [s.name for s in sections] == [
        "destination cities", "departure dates", "flights", "driving", "transportation methods",
        "restaurants", "attractions", "accommodations", "budget"]
    for s in sections:
        assert s.steps and all(line.startswith("# ") for line in s.steps)
        assert s.reference_code.strip() and s.grammar.gbnf.startswith("root ::=")


def test_the_budget_grammar_admits_no_amount_the_request_never_gave(tiny_db):
    from tripsmt.planner.llm.grammar import matches

    db = TravelDB(tiny_db)
    free = travel_sections(tiny_spec(budget=None), db)[-1].grammar
    assert matches(free, "plan.cheapest()\n")
    assert not matches(free, "plan.budget(900)\n")  # the tiny model wrote this for "no budget was given"
    capped = travel_sections(tiny_spec(), db)[-1].grammar
    assert matches(capped, "plan.budget(2000)\n")
    assert not matches(capped, "plan.budget(900)\n") and not matches(capped, "plan.cheapest()\n")


def test_a_plan_within_a_made_up_budget_does_not_agree_with_the_proven_cheapest(tiny_db):
    from tripsmt.planner.solve import SolveResult
    from tripsmt.planner.travel.domain import TravelDomain

    domain, spec = TravelDomain(tiny_db), tiny_spec(budget=None)
    cheapest = SolveResult("sat", spec, plan=[], cost=566.0, optimal=True)
    assert domain.agree(cheapest, SolveResult("sat", spec, plan=[], cost=566.0, optimal=True))
    assert not domain.agree(cheapest, SolveResult("sat", spec, plan=[], cost=758.0))
    assert not domain.agree(cheapest, SolveResult("unsat", spec))
    within = SolveResult("sat", spec, plan=[], cost=900.0)  # no optimisation asked: any plan agrees
    assert domain.agree(within, SolveResult("sat", spec, plan=[], cost=700.0))


@pytest.mark.parametrize("code, message", [
    ('plan.start_from("Nowhere")', "takes a city of the database"),
    ('plan.travellers(0)', "at least 1"),
    ('plan.travellers("2")', "whole number"),
    ('plan.visit(["Beta"], count=1)\nplan.visit(["Gamma"], count=1)', "already called"),
])
def test_api_refuses_malformed_calls(tiny_db, code, message):
    calls = TripCalls(TravelDB(tiny_db))
    with pytest.raises(ApiError, match=message):
        run_section(calls, namespace(calls), "destination cities", code)


def test_a_section_must_make_its_required_calls(tiny_db):
    calls = TripCalls(TravelDB(tiny_db))
    names = namespace(calls)
    run_section(calls, names, "destination cities",
                'plan.travellers(2)\nplan.start_from("Alpha")\nplan.visit(["Beta"], count=1)')
    with pytest.raises(ApiError, match="must call plan.one_way_per_transport"):
        run_section(calls, names, "transportation methods", 'plan.forbid("flight")')
    run_section(calls, names, "flights", "flights = FlightSearch.run(['Beta'])")
    run_section(calls, names, "driving", "drives = DistanceSearch.run(['Beta'])")
    with pytest.raises(ApiError, match="must call plan.no_self_driving_with_other_modes"):
        run_section(calls, names, "transportation methods", "plan.one_way_per_transport(flights, drives)")
    with pytest.raises(ApiError, match="takes the result of DistanceSearch.run"):
        run_section(calls, names, "transportation methods", "plan.one_way_per_transport(flights, flights)")


def test_a_call_in_the_wrong_section_is_refused(tiny_db):
    calls = TripCalls(TravelDB(tiny_db))
    with pytest.raises(ApiError, match="belongs in the budget section"):
        run_section(calls, namespace(calls), "destination cities", "plan.budget(100)")


def test_transport_bans_must_be_a_known_rule(tiny_db):
    calls = TripCalls(TravelDB(tiny_db))
    names = namespace(calls)
    with pytest.raises(ApiError, match="not a transport rule"):
        calls.begin_section("transportation methods")
        calls.record("one_way_per_transport", True)
        calls.record("no_self_driving_with_other_modes", True)
        exec('plan.forbid("flight")\nplan.forbid("taxi")', {"__builtins__": {}}, names)
        calls.end_section()


def test_several_house_rules_are_all_encoded(tiny_db):
    """A stay must allow every rule: Beta's only pet-and-party-friendly place is the Loft... none
    allows smoking, so asking for smoking as well leaves no stay (the core names the rule)."""
    from tripsmt.planner.solve import solve_and_verify

    ok = solve_and_verify(tiny_spec(local_constraint={"house rule": ["pets", "parties"]}), tiny_db)
    assert ok.verified
    assert "Beta Loft" in " ".join(d["accommodation"] for d in ok.plan)
    no = solve_and_verify(tiny_spec(local_constraint={"house rule": ["pets", "smoking"]}), tiny_db)
    assert no.status == "unsat" and "house_rule[Beta]" in no.core

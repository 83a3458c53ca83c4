"""Each reason type on the fixture databases: the sentence names the data that makes the wish fail."""

from __future__ import annotations

import math

import pytest
from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.repair.reasons import explain
from tripsmt.planner.solve import solve
from tripsmt.planner.spec import TripSpec

from tests.repair.conftest import _spec, xmas_spec


def reasons(db_path, spec):
    db = TravelDB(db_path)
    r = solve(spec, db)
    assert r.status == "unsat", r.status
    out = explain(spec, r.core, db, encoder_reasons=r.reasons)
    covered = {label for x in out for label in x.labels}
    assert set(r.core) <= covered, f"core labels left unexplained: {set(r.core) - covered}"
    return out


def test_no_flight_rule_and_no_road(repair_db, spec_of):
    (r,) = reasons(repair_db, spec_of(dest="Delta", transportation="no flight"))
    assert r.topic == "transport"
    assert "1 flight from Delta to Alpha on 2022-03-03" in r.text
    assert "'no flight' rules it out" in r.text and "no road" in r.text


def test_flights_only_rules_out_the_drive(repair_db, spec_of):
    (r,) = reasons(repair_db, spec_of(dest="Gamma", transportation="flight"))
    assert r.text == ("No flight goes from Alpha to Gamma on 2022-03-01, and 'flights only' rules out "
                      "the 300 km drive")


def test_room_type_missing_names_what_the_city_has(repair_db, spec_of):
    (r,) = reasons(repair_db, spec_of(dest="Beta", room_type="shared room"))
    assert r.topic == "accommodation"
    assert r.text == "Beta has no shared room among its 2 places to stay (it has 1 entire home and 1 private room)"


def test_room_type_and_house_rule_together(repair_db, spec_of):
    (r,) = reasons(repair_db, spec_of(dest="Beta", room_type="entire room", house_rule="pets"))
    assert "no entire room that allows pets" in r.text
    assert r.facts["Beta"]["fit_type"] == 1 and r.facts["Beta"]["fit_rule"] == 1 and r.facts["Beta"]["fit_both"] == 0


def test_house_rule_alone(repair_db, spec_of):
    (r,) = reasons(repair_db, spec_of(dest="Delta", house_rule="smoking", transportation=None))
    # Delta's only place allows smoking; the core is its single restaurant instead
    assert r.topic == "restaurants"
    spec = spec_of(dest="Beta", house_rule="parties", room_type="private room")
    (r,) = reasons(repair_db, spec)
    assert "no private room that allows parties" in r.text


def test_cuisine_missing(repair_db, spec_of):
    (r,) = reasons(repair_db, spec_of(dest="Gamma", cuisine=["French"]))
    assert r.topic == "cuisine"
    assert r.text == "None of the 10 restaurants in Gamma serves French food"


def test_too_few_restaurants(repair_db, spec_of):
    (r,) = reasons(repair_db, spec_of(dest="Delta"))
    assert r.text == "Delta has only 1 restaurant, too few for a different one at every meal there"


def test_budget_names_the_cheapest_trip_the_solver_finds(repair_db, spec_of):
    spec = spec_of(dest="Beta", budget=100)
    (r,) = reasons(repair_db, spec)
    assert r.topic == "budget"
    rich = TripSpec.from_dict(_spec(dest="Beta", budget=100_000))
    cheapest = solve(rich, TravelDB(repair_db), optimize="cost")
    assert cheapest.optimal
    assert r.facts["least"] == math.ceil(cheapest.cost) and r.facts["proven"]
    assert r.text == f"The cheapest trip that keeps every other wish costs ${r.facts['least']:,}; the budget is $100"
    # the least budget really is the least for a whole plan: a dollar less has none with every
    # meal (the solver then falls back to skipping travel-day meals, and says so)
    below = solve(TripSpec.from_dict(_spec(dest="Beta", budget=r.facts["least"] - 1)), TravelDB(repair_db))
    assert below.status == "unsat" or (below.status == "sat" and below.warnings)
    at = solve(TripSpec.from_dict(_spec(dest="Beta", budget=r.facts["least"])), TravelDB(repair_db))
    assert at.status == "sat" and not at.warnings


def test_long_core_is_summarised(repair_db):
    d = _spec(dest="Northland", room_type="shared room")
    d.update(days=5, visiting_city_number=2, date=[f"2022-03-0{i}" for i in range(1, 6)])
    out = reasons(repair_db, TripSpec.from_dict(d))
    assert len(out) == 1, [x.text for x in out]
    (r,) = out
    assert len([x for x in r.labels if x.startswith("room_type[")]) >= 4
    assert r.text.startswith("4 of the cities the trip could visit have no shared room (")
    assert "and 1 more" in r.text


def test_attraction_category_names_cities_that_have_it(xmas_db, xspec_of):
    (r,) = reasons(xmas_db, xspec_of(dest=("London",), attraction_category=["Botanical garden"]))
    assert r.topic == "category"
    assert r.text == "None of the 3 attractions in London is a Botanical garden (cities that have one: Dubai (1))"


def test_non_stop_rule(xmas_db, xspec_of):
    (r,) = reasons(xmas_db, xspec_of(dest=("Dubai",), flight_rule="non-stop"))
    assert r.text.startswith("The only flight from Paris to Dubai on 2023-12-25 is not non-stop")
    assert "road" not in r.text  # UnsatChristmas has no roads: none is mentioned


def test_airline_rule_names_who_flies_the_route(xmas_db, xspec_of):
    (r,) = reasons(xmas_db, xspec_of(dest=("London",), airlines=["Emirates"]))
    assert "is with Emirates (the route is flown by Air France and Budget Air)" in r.text


def test_several_cities_missing_connections(xmas_db, xspec_of):
    (r,) = reasons(xmas_db, xspec_of(dest=("London", "Dubai"), flight_rule="non-stop"))
    assert r.text.startswith("With 'non-stop only', no order of London and Dubai links up")
    assert "Paris → Dubai" in r.text and "Dubai → Paris" in r.text
    assert r.facts["missing"] == ["Paris → Dubai", "Dubai → Paris"]


@pytest.mark.shared
def test_shared_queries_get_a_sentence_per_topic(shared, shared_tp_db):
    from tripsmt.planner.spec import load_specs

    specs = {s.idx: s for s in load_specs(shared / "travelplanner" / "queries" / "unsat_dev.jsonl")}
    (r,) = reasons(shared_tp_db, specs[1])
    assert "Rockford to St. Petersburg on 2022-03-18" in r.text and "'no flight'" in r.text
    (r,) = reasons(shared_tp_db, specs[3])
    assert r.text.startswith("Stockton has no shared room")


def test_xmas_spec_helper_is_valid(xmas_db):
    spec = TripSpec.from_dict(xmas_spec())
    from tripsmt.planner.db import schema

    spec.validate(schema.connect(xmas_db))


def test_a_city_with_restaurants_enough_is_part_of_the_budget_reason_not_too_few():
    """In a budget conflict the core often names a city's restaurants (its meals cost money): that
    is no shortage when the city has a different restaurant for every meal a trip could need."""
    import json

    from tripsmt.planner.db.queries import TravelDB
    from tripsmt.planner.paths import demo_db, resource_dir
    from tripsmt.planner.repair.reasons import explain
    from tripsmt.planner.spec import TripSpec

    spec = TripSpec.from_dict(json.loads((resource_dir("examples") / "demo_trip_tight.json").read_text()))
    reasons = explain(spec, ["restaurants[Denver]", "budget"], TravelDB(demo_db()))
    assert not any("too few" in r.text for r in reasons)
    budget = next(r for r in reasons if r.topic == "budget")
    assert "restaurants[Denver]" in budget.labels

"""Property test: random small specs on the bundled demo database. Whatever the solver
answers must be honest - a sat answer's plan passes the independent verifier, an unsat
answer comes with a non-empty labelled core - and never crashes."""

from __future__ import annotations

import datetime as dt
import random

import pytest

from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.paths import demo_db
from tripsmt.planner.rules import TRAVELPLANNER
from tripsmt.planner.solve import solve
from tripsmt.planner.spec import CUISINES, HOUSE_RULES, ROOM_TYPES, TripSpec
from tripsmt.planner.verify import verify


def random_spec(rng: random.Random, db: TravelDB) -> TripSpec:
    states = [s for s in db.state_names() if len(db.cities_in_state(s)) >= 3]
    days = rng.choice([3, 3, 5, 7])
    k = {3: 1, 5: 2, 7: 3}[days]
    state = rng.choice(states)
    org = rng.choice([c for c in db.city_names() if db.state_of(c) != state])
    dest = rng.choice(db.cities_in_state(state)) if k == 1 else state
    start = dt.date(2022, 3, 1) + dt.timedelta(days=rng.randrange(300))
    lc = {
        "house rule": rng.choice([None, None, *HOUSE_RULES]),
        "cuisine": rng.choice([None, None, rng.sample(CUISINES, rng.randint(1, 3))]),
        "room type": rng.choice([None, None, *ROOM_TYPES]),
        "transportation": rng.choice([None, None, "no flight", "no self-driving"]),
    }
    return TripSpec.from_dict(
        {
            "org": org, "dest": dest, "days": days, "visiting_city_number": k,
            "date": [(start + dt.timedelta(days=i)).isoformat() for i in range(days)],
            "people_number": rng.randint(1, 6), "local_constraint": lc,
            "budget": rng.choice([800, 2000, 5000, 15000]),
        }
    )


@pytest.mark.parametrize("seed", range(12))
def test_random_spec_answers_are_honest(seed):
    db_path = demo_db()
    db = TravelDB(db_path)
    spec = random_spec(random.Random(seed), db)
    spec.validate(db.conn)
    r = solve(spec, db, timeout=60)
    assert r.status in ("sat", "unsat"), r.reason_unknown
    if r.status == "sat":
        v = verify(spec, r.plan, db_path, rules=r.rules, times=r.timeline)  # the timeline checks too
        failed = v.reasons()
        assert v.passed, (spec.to_dict(), failed)
        assert r.cost <= spec.budget and r.optimal is True
    else:
        assert r.core and all(label in r.reasons for label in r.core)


@pytest.mark.slow
@pytest.mark.parametrize("seed", range(12))
def test_random_cheapest_plan_is_the_minimum_over_every_skeleton(seed):
    """--optimize cost against an oracle that shares nothing with its bounds: every route and
    day split, each one's cheapest plan by plain descent."""
    from tests.encode.test_cheapest import encoded, skeleton_minima

    db_path = demo_db()
    db = TravelDB(db_path)
    spec = random_spec(random.Random(1000 + seed), db)
    changes = {"budget": 10_000 * spec.people_number} if seed % 2 else {}  # half with a budget that binds less
    if spec.visiting_city_number > 2:
        changes.update(days=5, visiting_city_number=2, date=spec.date[:5])
    spec = TripSpec.from_dict({**spec.to_dict(), **changes})
    spec.validate(db.conn)
    # (TravelPlanner's rules: the oracle minimises the price; under the timeline rules the cost
    # measure also counts the meals left on the way, checked in test_objective.py)
    r = solve(spec, db, timeout=120, optimize="cost", rules=TRAVELPLANNER)
    assert r.status in ("sat", "unsat"), r.reason_unknown
    p, facts = encoded(spec, db, TRAVELPLANNER)
    if r.status == "unsat" or r.warnings:  # the oracle knows no fallbacks
        return
    minima = [c for c in skeleton_minima(p, facts).values() if c is not None]
    assert r.optimal is True, r.reason_unknown
    assert round(r.cost * 100) == min(minima), spec.to_dict()

"""Suggestions: verified, minimal (checked by brute force over the wish groups and every
destination with plain ``solve``), complete on small cases, and they respect locks and refusals."""

from __future__ import annotations

import itertools

import pytest
from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.repair import groups as G
from tripsmt.planner.repair.suggest import FixSearch, set_key, suggest
from tripsmt.planner.solve import solve, solve_and_verify
from tripsmt.planner.spec import TripSpec

from tests.repair.conftest import _spec, xmas_spec

RICH = 10_000_000


def _items(spec: TripSpec) -> list[str]:
    lc = spec.local_constraint
    out = [G.BUDGET]
    for g in (G.HOUSE_RULE, G.ROOM_TYPE, G.TRANSPORTATION, G.FLIGHT_RULE, G.AIRLINES):
        if G.present(spec, g):
            out.append(g)
    out += [f"attraction_category[{c}]" for c in lc.attraction_category or []]
    return out


def _relaxed(spec: TripSpec, items) -> TripSpec:
    out = spec
    for it in items:
        cat = G.category_of(it)
        if cat:
            out = G.with_value(out, G.ATTRACTION_CATEGORY,
                               [c for c in G.value(out, G.ATTRACTION_CATEGORY) or [] if c != cat])
        elif it == G.BUDGET:
            out = G.with_value(out, G.BUDGET, RICH)
        else:
            out = G.with_value(out, it, None)
    return out


class Brute:
    """Feasibility of a set of changes by plain solves (no shared encoding, no pruning)."""

    def __init__(self, spec: TripSpec, db: TravelDB):
        self.spec, self.db = spec, db
        self.items = _items(spec)
        if isinstance(spec.dest, list):
            pool = [c for c in db.city_names() if c != spec.org]
            self.dests = [list(c) for c in itertools.combinations(pool, len(spec.dest))
                          if sorted(c) != sorted(spec.dest)]
        else:
            self.dests = [c for c in db.city_names() if c not in (spec.org, spec.dest)]
        self._memo: dict = {}

    def sat(self, spec: TripSpec) -> bool:
        key = spec.to_json()
        if key not in self._memo:
            self._memo[key] = solve(spec, self.db).status == "sat"
        return self._memo[key]

    def feasible(self, changes: frozenset[str]) -> bool:
        base = _relaxed(self.spec, changes - {G.DESTINATION})
        if G.DESTINATION not in changes:
            return self.sat(base)
        return any(self.sat(G.with_value(base, G.DESTINATION, d)) for d in self.dests)

    def minimal_sets(self) -> list[frozenset[str]]:
        universe = self.items + [G.DESTINATION]
        found: list[frozenset[str]] = []
        for n in range(len(universe) + 1):
            for c in map(frozenset, itertools.combinations(universe, n)):
                if not any(f <= c for f in found) and self.feasible(c):
                    found.append(c)
        return found


CASES = [
    ("repair", _spec(dest="Beta", room_type="entire room", house_rule="pets")),
    ("repair", _spec(dest="Beta", room_type="shared room", budget=300)),
    ("repair", _spec(dest="Delta", transportation="no flight", room_type="shared room")),
    ("repair", _spec(dest="Gamma", transportation="flight", cuisine=["French"])),
    ("repair", _spec(dest="Beta", budget=120, people=2)),
    ("xmas", xmas_spec(dest=("London",), airlines=["Emirates"], attraction_category=["Botanical garden"], budget=700)),
    ("xmas", xmas_spec(dest=("Dubai",), flight_rule="non-stop", budget=600)),
    ("xmas", xmas_spec(dest=("London", "Dubai"), flight_rule="non-stop", airlines=["Air France"])),
]


@pytest.fixture(scope="module")
def dbs(repair_db, xmas_db):
    return {"repair": repair_db, "xmas": xmas_db}


@pytest.mark.parametrize("which,raw", CASES, ids=[f"case{i}" for i in range(len(CASES))])
def test_suggestions_are_verified_minimal_and_complete(dbs, which, raw):
    path = dbs[which]
    db = TravelDB(path)
    spec = TripSpec.from_dict(raw)
    assert solve(spec, db).status == "unsat"
    found = suggest(spec, path, db=db, max_options=20, per_set=50)
    brute = Brute(spec, db)
    truth = brute.minimal_sets()
    assert found.complete
    assert found.options, "a fix exists in every case here"
    for s in found.options:
        # verified: by the result carried along and by an independent solve-and-verify
        assert s.result is not None and s.result.verified
        assert solve_and_verify(s.spec, path).verified
        # minimal: no smaller set of changes works, whatever destination it picks
        for n in range(len(s.items)):
            for sub in map(frozenset, itertools.combinations(sorted(s.items), n)):
                assert not brute.feasible(sub), f"{s.text}: {sorted(sub)} alone would do"
        assert s.items in truth
    # complete: every minimal set the brute force finds is among the search's sets
    searched = {frozenset(S | ({G.DESTINATION} if d is not None else set())) for S, d in found.minimal_sets}
    assert set(truth) == searched


def test_budget_suggestion_is_the_least_budget(repair_db):
    spec = TripSpec.from_dict(_spec(dest="Beta", budget=120, people=2))
    found = suggest(spec, repair_db)
    (s,) = [o for o in found.options if o.groups == {G.BUDGET}]
    least = s.spec.budget
    assert least > spec.budget and s.result.cost <= least
    below = solve(G.with_value(spec, G.BUDGET, least - 1), TravelDB(repair_db))
    assert below.status == "unsat" or below.warnings  # no whole plan for a dollar less
    assert s.changes[0].text == f"raise the budget from $120 to ${least:,.0f} (+${least - 120:,.0f})"


def test_locked_wishes_are_never_changed(repair_db):
    spec = TripSpec.from_dict(_spec(dest="Beta", room_type="entire room", house_rule="pets"))
    found = suggest(spec, repair_db, locked={G.DESTINATION, G.ROOM_TYPE})
    assert [o.groups for o in found.options] == [{G.HOUSE_RULE}]
    nothing = suggest(spec, repair_db, locked={G.DESTINATION, G.ROOM_TYPE, G.HOUSE_RULE})
    assert nothing.options == [] and nothing.complete
    assert nothing.note.startswith("no change of the other wishes admits a plan that keeps")


def test_a_refused_suggestion_is_replaced_by_the_next_destination(repair_db):
    spec = TripSpec.from_dict(_spec(dest="Delta", transportation="no flight"))
    first = suggest(spec, repair_db, per_set=1)
    dest = [o for o in first.options if o.groups == {G.DESTINATION}]
    assert len(dest) == 1
    again = suggest(spec, repair_db, per_set=1, rejected={dest[0].key})
    other = [o for o in again.options if o.groups == {G.DESTINATION}]
    assert other and other[0].spec.dest != dest[0].spec.dest
    assert dest[0].key == set_key(frozenset(), dest[0].dest)


def test_penalties_move_suggestions_down(repair_db):
    spec = TripSpec.from_dict(_spec(dest="Beta", room_type="entire room", house_rule="pets"))
    plain = suggest(spec, repair_db)
    assert plain.options[0].groups == {G.HOUSE_RULE}
    moved = suggest(spec, repair_db, penalties={G.HOUSE_RULE: 1})
    assert moved.options[0].groups != {G.HOUSE_RULE} and {G.HOUSE_RULE} in [o.groups for o in moved.options]


def test_airlines_are_added_not_dropped(xmas_db):
    spec = TripSpec.from_dict(xmas_spec(dest=("London",), airlines=["Emirates"]))
    (s,) = suggest(spec, xmas_db).options
    # one airline flying Paris-London is added (which one depends on the plan the search met)
    first, added = s.spec.local_constraint.airlines
    assert first == "Emirates" and added in ("Air France", "Budget Air")
    assert s.text == f"Also accept {added}" and s.result.verified


def test_fixable_is_exact(repair_db, xmas_db):
    db = TravelDB(repair_db)
    spec = TripSpec.from_dict(_spec(dest="Beta", room_type="entire room", house_rule="pets"))
    assert FixSearch(spec, db, locked={G.ROOM_TYPE, G.HOUSE_RULE}).fixable() is True  # another city
    assert FixSearch(spec, db, locked={G.ROOM_TYPE, G.HOUSE_RULE, G.DESTINATION}).fixable() is False
    x = TripSpec.from_dict(xmas_spec(dest=("London", "Dubai"), flight_rule="non-stop"))
    assert FixSearch(x, TravelDB(xmas_db), locked={G.FLIGHT_RULE}).fixable() is False  # no other city pair
    assert FixSearch(x, TravelDB(xmas_db), locked={G.DESTINATION}).fixable() is True


def test_no_core_pruning_finds_the_same_sets(repair_db):
    spec = TripSpec.from_dict(_spec(dest="Delta", transportation="no flight", room_type="shared room"))
    db = TravelDB(repair_db)
    with_core = FixSearch(spec, db, use_core=True)
    without = FixSearch(spec, db, use_core=False)
    a = with_core.minimal_sets(per_set=50)
    b = without.minimal_sets(per_set=50)
    assert sorted(map(repr, a)) == sorted(map(repr, b))

    def checks(s):
        return s.base.checks + sum(r.checks for r in s._rel.values() if r is not None)

    assert checks(with_core) < checks(without)  # the cores spare solver calls


def test_nothing_unverified_is_ever_offered(repair_db):
    spec = TripSpec.from_dict(_spec(dest="Beta", room_type="entire room", house_rule="pets"))

    class Refused:
        status, verified = "sat", False

        class verdict:  # a stand-in for a Verdict
            @staticmethod
            def reasons():
                return {"valid_cost": "over budget"}

    found = suggest(spec, repair_db, verify=lambda s: Refused())
    assert found.options == []
    assert found.unverified and all(u.endswith("valid_cost: over budget") for u in found.unverified)


# ------------------------------------------------------------------ the search's speed-ups stay sound
@pytest.mark.parametrize("which,raw", CASES, ids=[f"case{i}" for i in range(len(CASES))])
def test_the_data_never_rules_out_a_destination_the_solver_would_plan(dbs, which, raw):
    """``could_keep`` skips a destination without encoding it: it may only do so when a plain
    solve of that destination, with those wishes given up, finds no plan."""
    from tripsmt.planner.repair import alternatives as alt

    db = TravelDB(dbs[which])
    spec = TripSpec.from_dict(raw)
    brute = Brute(spec, db)
    ruled_out = 0
    for dest in brute.dests:
        for n in range(len(brute.items) + 1):
            for S in map(frozenset, itertools.combinations(brute.items, n)):
                if not alt.could_keep(spec, tuple(dest) if isinstance(dest, list) else dest, S, db):
                    ruled_out += 1
                    changed = G.with_value(_relaxed(spec, S), G.DESTINATION, dest)
                    assert not brute.sat(changed), (dest, sorted(S))
    if which == "xmas" and raw["local_constraint"].get("flight rule") == "non-stop" and len(raw["dest"]) == 1:
        assert ruled_out  # Paris-Dubai has no non-stop flight: the data says so without a solver


def test_the_search_resumes_where_the_menu_stopped_it(repair_db):
    spec = TripSpec.from_dict(_spec(dest="Beta", room_type="entire room", house_rule="pets"))
    db = TravelDB(repair_db)
    whole = suggest(spec, repair_db, db=db)
    search = FixSearch(spec, db)
    first = suggest(spec, repair_db, db=db, search=search, menu_seconds=0.0)  # stop at the first set found
    assert first.resumable and not first.complete and len(first.options) == 1
    assert first.options[0].text in [o.text for o in whole.options] and first.options[0].dest is None
    encoded = len(search.cache.encodings)
    more = suggest(spec, repair_db, db=db, search=search)  # 'more': on from there, to the end
    assert more.complete and not more.resumable
    assert [o.text for o in more.options] == [o.text for o in whole.options]
    assert len(search.cache.encodings) >= encoded


def test_a_later_search_of_the_same_request_reuses_what_was_learnt(repair_db):
    spec = TripSpec.from_dict(_spec(dest="Beta", room_type="entire room", house_rule="pets"))
    db = TravelDB(repair_db)
    first = FixSearch(spec, db)
    first.minimal_sets()
    checks = first.cache.checks()
    again = FixSearch(spec, db, locked={G.HOUSE_RULE}, cache=first.cache)  # a lock changes the search, not the facts
    found = again.minimal_sets()
    assert found and all(G.HOUSE_RULE not in S for S, _ in found)
    assert again.cache.checks() == checks  # every answer was known already


def test_each_suggestion_is_proven_by_a_plan_the_verifier_passed(repair_db):
    spec = TripSpec.from_dict(_spec(dest="Beta", room_type="entire room", house_rule="pets"))
    found = suggest(spec, repair_db)
    for s in found.options:
        assert s.result.verified and s.result.spec.to_dict() == s.spec.to_dict()
        assert s.result.cost <= s.spec.budget


def test_a_quick_menu_never_comes_back_with_only_refused_changes(repair_db):
    """Found by the no-feedback bench: with the wishes' changes refused, the menu's time ran out
    on sets that could not be offered, and the menu came back empty."""
    spec = TripSpec.from_dict(_spec(dest="Beta", room_type="entire room", house_rule="pets"))
    db = TravelDB(repair_db)
    whole = suggest(spec, repair_db, db=db)
    refused = {o.key for o in whole.options if o.dest is None}
    assert refused and len(refused) < len(whole.options)
    quick = suggest(spec, repair_db, db=db, rejected=refused, menu_seconds=0.0)
    assert quick.options and all(o.key not in refused for o in quick.options)



def _menus_until_complete(spec, path, db, search) -> list:
    """A timed menu, then 'more' until the search and its proofs are done. The search has found
    every set before (and its menu time is long): what a menu holds is then decided by the proofs."""
    search.minimal_sets()
    menus = [suggest(spec, path, db=db, search=search, menu_seconds=60.0)]
    while menus[-1].resumable and len(menus) < 20:
        menus.append(suggest(spec, path, db=db, search=search, menu_seconds=60.0))
    return menus


def test_a_timed_menu_stops_at_a_least_budget_once_it_has_a_change_to_show(xmas_db):
    """A least budget takes a bisection and a solve of its own: once a timed menu has a change to
    show, it does not wait for one; the menu stays the ranking's head and 'more' goes on from it."""
    spec = TripSpec.from_dict(xmas_spec(dest=("Dubai",), flight_rule="non-stop", budget=600))
    db = TravelDB(xmas_db)
    whole = [o.text for o in suggest(spec, xmas_db, db=db).options]
    menus = _menus_until_complete(spec, xmas_db, db, FixSearch(spec, db))
    first = menus[0].options
    assert 0 < len(first) < len(whole) and [o.text for o in first] == whole[: len(first)]
    assert G.BUDGET in first[0].groups  # the first change to show is worked out, dear or not
    assert menus[0].resumable and not menus[0].complete
    assert [o.text for o in menus[-1].options] == whole and menus[-1].complete


def test_a_change_whose_search_plan_is_refused_waits_for_its_solve_but_is_offered(repair_db, monkeypatch):
    """When the verifier refuses the search's plan for a change, only a whole solve can prove it:
    a timed menu with a change to show stops there, and 'more' brings it, solved."""
    spec = TripSpec.from_dict(_spec(dest="Beta", room_type="entire room", house_rule="pets"))
    db = TravelDB(repair_db)
    whole = [o.text for o in suggest(spec, repair_db, db=db).options]
    witness = FixSearch.witness
    monkeypatch.setattr(FixSearch, "witness", lambda self, s, v: None if s.text == whole[1] else witness(self, s, v))
    menus = _menus_until_complete(spec, repair_db, db, FixSearch(spec, db))
    assert [o.text for o in menus[0].options] == whole[:1] and menus[0].resumable
    final = menus[-1].options
    assert [o.text for o in final] == whole
    assert final[1].result.verified and not final[1].result.stats.get("witness")  # proven by the solve



def _flights(plan) -> set[str]:
    import re

    return {m for day in plan for m in re.findall(r"Flight Number: (\S+?),", str(day.get("transportation")))}


def test_a_refused_search_plan_is_followed_by_one_with_none_of_its_flights(xmas_db, monkeypatch):
    """The verifier refusing the search's plan (UnsatChristmas times some flights two ways) makes
    the search ask once more, for a plan with none of that plan's flights; the verifier passing
    that one proves the change without a whole solve."""
    from types import SimpleNamespace

    import z3
    from tripsmt.planner.repair.relax import Relaxable
    from tripsmt.planner.verify import verify

    spec = TripSpec.from_dict(xmas_spec(dest=("Dubai",), flight_rule="non-stop", budget=600))
    db = TravelDB(xmas_db)
    search = FixSearch(spec, db)
    S, dest = next((S, d) for S, d in search.minimal_sets() if G.BUDGET not in S)
    asked = []
    monkeypatch.setattr(Relaxable, "other_flights", lambda self, model: asked.append(model) or z3.BoolVal(True))
    plans = []

    def refuse_the_first(changed, plan, **kw):
        plans.append(plan)
        return SimpleNamespace(passed=False) if len(plans) == 1 else verify(changed, plan, xmas_db, **kw)

    proof = search.witness(search.concrete(S, dest), refuse_the_first)
    assert len(asked) == 1 and len(plans) == 2 and proof is not None and proof.verified


def test_other_flights_rules_out_every_flight_of_a_plan(repair_db):
    from tripsmt.planner.solve import extract_plan

    spec = TripSpec.from_dict(_spec(dest="Gamma", transportation="flight", cuisine=["French"]))
    rel = FixSearch(spec, TravelDB(repair_db)).cache.encoding("Beta")

    first = rel.check(want_model=True)
    assert first.status == "sat" and _flights(extract_plan(rel.problem, first.model))
    again = rel.check(want_model=True, also=[rel.other_flights(first.model)])
    assert again.status == "unsat" or not (_flights(extract_plan(rel.problem, again.model))
                                           & _flights(extract_plan(rel.problem, first.model)))
    assert rel.check(want_model=True).status == "sat"  # the literal binds only when assumed

"""Solver-checked suggestions: the smallest changes of the user's wishes that admit a verified plan.

:class:`FixSearch` enumerates *minimal correction sets* over the relaxable wishes (see
:mod:`tripsmt.planner.repair.groups`) by increasing size: a set is tried only when no set it
contains already works, so every set found is minimal by construction. Changing the destination
(keeping the number of cities) is one more member of a set; it is tried over every candidate of
:func:`tripsmt.planner.repair.alternatives.candidates` (a sound pre-filter), so "no destination
works" is a proof, not a guess, unless the time ran out (``complete=False`` then says so).
With ``use_core`` the unsat cores prune the search (a set that misses a core's wishes cannot
work); without it (the "no reason" ablation) every set is tried.

Each minimal set becomes a concrete change: a dropped wish, the least budget (by bisection, the
other wishes kept), the fewest extra airlines, another destination. Before it is offered the
changed spec goes through :func:`tripsmt.planner.solve.solve_and_verify`; only a verified plan
makes a suggestion, and the plan rides along so that accepting it needs no second solve.
"""

from __future__ import annotations

import itertools
import json
import re
import time
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.errors import raise_if_cancelled
from tripsmt.planner.repair import alternatives as alt
from tripsmt.planner.repair import groups as G
from tripsmt.planner.repair.relax import SAT, UNKNOWN, UNSAT, Relaxable
from tripsmt.planner.rules import TIMELINE
from tripsmt.planner.spec import TripSpec

#: the group of the suggestion "plan under TravelPlanner's rules" (not a wish of the spec)
RULES = "rules"

#: how many destinations are offered for one correction set
PER_SET = 3
#: at most this many suggestions in a menu
MAX_OPTIONS = 5


def money(x: float | None) -> str:
    if x is None:
        return "?"
    return f"${x:,.0f}" if float(x).is_integer() else f"${x:,.2f}"


def _article(word: str) -> str:
    return ("an " if word[:1].lower() in "aeiou" else "a ") + word


def _listing(xs: Iterable[str]) -> str:
    xs = list(xs)
    return xs[0] if len(xs) == 1 else ", ".join(xs[:-1]) + " and " + xs[-1] if xs else ""


#: how each dropped wish reads, by group and old value
_TRANSPORT_DROP = {
    "no flight": "allow flights (drop 'no flight')",
    "no self-driving": "allow self-driving (drop 'no self-driving')",
    "flight": "allow driving and taxis, not only flights",
}
DROP_TEXT: dict[str, Callable[[Any], str]] = {
    G.HOUSE_RULE: lambda old: f"drop the house rule (places need not allow {_listing(G._as_list(old))})",
    G.ROOM_TYPE: lambda old: ("accept any room type, shared rooms too" if old == "not shared room"
                              else f"accept any room type, not only {_article(old)}"),
    G.TRANSPORTATION: lambda old: _TRANSPORT_DROP.get(old, f"drop the transportation rule {old!r}"),
    G.FLIGHT_RULE: lambda old: "accept flights with stops (drop 'non-stop only')",
    G.AIRLINES: lambda old: "accept any airline",
    G.CUISINE: lambda old: "drop the cuisine wishes",
}


@dataclass(frozen=True)
class Change:
    """One change of one wish: ``after`` None drops it."""

    group: str
    before: Any
    after: Any
    text: str

    def to_dict(self) -> dict[str, Any]:
        return {"group": self.group, "before": self.before, "after": self.after, "text": self.text}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> Change:
        return cls(d["group"], d.get("before"), d.get("after"), d.get("text", ""))


def apply_changes(spec: TripSpec, changes: Iterable[Change]) -> TripSpec:
    out = spec
    for c in changes:
        out = G.with_value(out, c.group, c.after)
    return out


@dataclass
class Suggestion:
    """A change of wishes and, when ``checked``, the verified plan it yields."""

    changes: tuple[Change, ...]
    spec: TripSpec
    items: frozenset[str] = frozenset()  # the correction set (wish items, "destination")
    dest: Any = None  # the new destination when the set changes it
    result: Any = None  # tripsmt.planner.solve.SolveResult, verified
    checked: bool = True  # False only in the "no solver" ablation
    note: str = ""  # the model's phrasing, when a model ranked the menu

    @property
    def groups(self) -> frozenset[str]:
        return frozenset(c.group for c in self.changes)

    @property
    def key(self) -> str:
        """Stable identity (a rejected key is never offered again): the correction set and the
        destination, which determine every value; for unchecked suggestions, the changes."""
        if self.items:
            return set_key(self.items - {G.DESTINATION}, self.dest)
        return json.dumps(sorted([c.group, c.after] for c in self.changes), default=str)

    @property
    def cost(self) -> float | None:
        return None if self.result is None else self.result.cost

    @property
    def text(self) -> str:
        t = "; ".join(c.text for c in self.changes)
        return t[:1].upper() + t[1:]

    def plan_text(self) -> str:
        """What the verified plan looks like (it is the best under the objective): its cost and how
        it travels - for a raised budget, the best plan at that budget."""
        r = self.result
        if r is None or r.status != "sat" or not getattr(r, "timeline", None):
            return ""
        from tripsmt.planner.itinerary import travel_words

        legs = [leg for d in r.timeline.get("days", []) for leg in d.get("legs", [])]
        best = {"fastest": "the fastest", "cheapest": "the cheapest", "balanced": "the best"}.get(r.objective)
        where = " at that budget" if any(c.group == G.BUDGET for c in self.changes) else ""
        head = f"{best} plan{where}" if best else "the plan"
        return f"{head}: {money(r.cost)}, {travel_words(legs)}" + ("" if r.optimal or not best else " (best found in time)")

    def cost_text(self) -> str:
        """What the change costs the user, in words."""
        if not self.checked:
            return "not checked by the solver"
        parts = []
        if self.cost is not None:
            parts.append(f"the trip then costs {money(self.cost)} of {money(self.spec.budget)}")
        if self.result is not None and self.result.verified:
            parts.append("plan verified")
        return ", ".join(parts)

    def to_dict(self) -> dict[str, Any]:
        return {
            "text": self.text,
            "changes": [c.to_dict() for c in self.changes],
            "items": sorted(self.items),
            "cost": self.cost,
            "checked": self.checked,
            "verified": bool(self.result is not None and self.result.verified),
            "note": self.note,
            "key": self.key,
        }


@dataclass
class Suggestions:
    """What one search found."""

    options: list[Suggestion]
    minimal_sets: list[tuple[frozenset[str], Any]]  # (items, destination or None)
    complete: bool  # every candidate examined and every check decided
    unverified: list[str] = field(default_factory=list)  # fixes the verifier refused: never offered
    seconds: float = 0.0
    checks: int = 0
    encodings: int = 0
    note: str = ""
    resumable: bool = False  # the search stopped for the menu and can go on ("more")

    def to_dict(self) -> dict[str, Any]:
        return {
            "options": [o.to_dict() for o in self.options],
            "minimal_sets": [{"items": sorted(s), "destination": alt.as_spec_dest(d) if d else None}
                             for s, d in self.minimal_sets],
            "complete": self.complete,
            "unverified": self.unverified,
            "seconds": round(self.seconds, 3),
            "checks": self.checks,
            "encodings": self.encodings,
            "note": self.note,
            "resumable": self.resumable,
        }


#: the time limit of a suggestion's proof when it is solved from scratch
VERIFY_SECONDS = 60.0
#: the wishes whose change takes several checks to work out (the least budget by bisection, the
#: fewest airlines to add): a timed menu proves the others first
DEAR = frozenset({G.BUDGET, G.AIRLINES})


def _default_verify(db_path: Path, rules: str = TIMELINE) -> Callable[[TripSpec], Any]:
    from tripsmt.planner.solve import solve_and_verify

    return lambda spec: solve_and_verify(spec, db_path, timeout=VERIFY_SECONDS, rules=rules)


class SearchCache:
    """What the solver has learnt about one spec, kept across the rounds of a session (and the
    'more' of a round) while the spec stays as it is: the encoding of each destination tried,
    its unsat cores, and every decided answer. Locks and refusals change what is searched,
    never these facts, so a later search with other locks starts from them."""

    def __init__(self, spec: TripSpec, db: TravelDB, timeout: float = 20.0, base: Relaxable | None = None,
                 rules: str = TIMELINE):
        self.spec, self.db, self.timeout, self.rules = spec, db, timeout, rules
        self.encodings: dict[Any, Relaxable] = {} if base is None else {None: base}
        self.cores: dict[Any, list[frozenset[str]]] = {}
        self.answers: dict[tuple[Any, frozenset[str]], str] = {}  # (destination, dropped items) -> sat | unsat
        self.candidates: list | None = None
        self.others: dict[str, Relaxable] = {}

    def encoding(self, dest) -> Relaxable:
        """The spec encoded once, as asked (``dest`` None) or with another destination."""
        if dest not in self.encodings:
            spec = self.spec if dest is None else G.with_value(self.spec, G.DESTINATION, alt.as_spec_dest(dest))
            self.encodings[dest] = Relaxable(spec, self.db, timeout=self.timeout, rules=self.rules)
        return self.encodings[dest]

    def encoding_of(self, spec: TripSpec) -> Relaxable:
        """Another request encoded once (an airline list being tried)."""
        key = spec.to_json()
        if key not in self.others:
            self.others[key] = Relaxable(spec, self.db, timeout=self.timeout, rules=self.rules)
        return self.others[key]

    def destinations(self) -> list:
        if self.candidates is None:
            self.candidates = list(alt.candidates(self.spec, self.db))
        return self.candidates

    def checks(self) -> int:
        return sum(r.checks for r in [*self.encodings.values(), *self.others.values()])


#: what the resumable search yields between two answers, so that its caller can look at the clock
TICK = None


class FixSearch:
    """Minimal correction sets for one spec, with the wishes in ``locked`` never touched.

    The search is resumable: :meth:`sets` yields each minimal set as it is found (and a
    :data:`TICK` after every check), so a caller can show a menu from what is found so far and
    come back for more; :attr:`found` keeps everything found, :attr:`exhausted` says whether the
    search has ended. Sets that keep the destination come first (they need only the request's
    own encoding), smallest first, then changes of destination, smallest first: the same sets,
    in the order they are cheapest to find.
    """

    def __init__(
        self,
        spec: TripSpec,
        db: TravelDB,
        *,
        locked: Iterable[str] = (),
        use_core: bool = True,
        seconds: float = 60.0,
        timeout: float = 20.0,
        base: Relaxable | None = None,
        cache: SearchCache | None = None,
        rules: str = TIMELINE,
    ):
        self.spec = spec
        self.db = db
        self.locked = frozenset(locked)
        self.use_core = use_core
        self.seconds = seconds
        self.timeout = timeout
        self.cache = cache if cache is not None else SearchCache(spec, db, timeout, base, rules)
        self.rules = self.cache.rules
        self.base = self.cache.encoding(None)
        self.items = [it for it in self.base.items
                      if G.WISHES[G.group_of_item(it)].suggestible and G.group_of_item(it) not in self.locked]
        self.dest_free = G.DESTINATION not in self.locked
        self._rel: dict[Any, Relaxable | None] = {}  # destinations with a plan when every wish is given up
        self.complete = True
        self.found: list[tuple[frozenset[str], Any]] = []
        self.exhausted = False
        self._minimal: list[frozenset[str]] = []  # minimal sets, "destination" a member when it changes
        self._stream: Iterator | None = None
        self._witnesses: dict[str, tuple[Any, Any]] = {}  # set key -> (encoding, model) proving its airlines
        self.proofs: dict[str, tuple[Suggestion | None, Any]] = {}  # set key -> (change, its proof), once each
        self.refused: dict[str, Suggestion] = {}  # set key -> change whose search plan the verifier refused
        self._spent = 0.0  # seconds searched so far, over every resumption
        self._deadline = float("inf")

    # --------------------------------------------------------------------- encodings
    def relaxable(self, dest) -> Relaxable | None:
        """The encoding for another destination; None when it admits no plan even with every
        relaxable wish given up (then it never will)."""
        if dest not in self._rel:
            every = frozenset(self._all_items(self.base))  # another destination has the same wishes
            self._rel[dest] = self.cache.encoding(dest) if self._check_dest(dest, every) == SAT else None
        return self._rel[dest]

    def _all_items(self, rel: Relaxable) -> list[str]:
        return [it for it in rel.items if G.WISHES[G.group_of_item(it)].suggestible and G.group_of_item(it) not in self.locked]

    def candidates(self) -> list:
        return self.cache.destinations() if self.dest_free else []

    def _pruned(self, where, S: frozenset[str]) -> bool:
        """Known unsat: some core of ``where`` has none of its relaxable wishes in ``S``."""
        return self.use_core and any(not (core & S) for core in self.cache.cores.get(where, ()))

    def _check(self, where, rel: Relaxable, S: frozenset[str]) -> str:
        known = self.cache.answers.get((where, S))
        if known is not None:
            return known
        if self._pruned(where, S):
            return UNSAT
        left = self._deadline - time.perf_counter()
        if left <= 0:
            self.complete = False
            return UNKNOWN
        r = rel.check(S, timeout=min(self.timeout, left))
        if r.status == UNSAT:
            self.cache.cores.setdefault(where, []).append(r.core_items)
        if r.status == UNKNOWN:
            self.complete = False
        else:
            self.cache.answers[(where, S)] = r.status
        return r.status

    def _check_dest(self, dest, S: frozenset[str]) -> str:
        """Is there a plan at ``dest`` with ``S`` given up? The data is asked first (a destination
        it rules out is never encoded), then the destination's own encoding. No "widest" check
        comes first: an unsat answer's core prunes the destination's later sets (a core without
        relaxable wishes prunes them all)."""
        if (dest, S) not in self.cache.answers and not self._pruned(dest, S) and \
                not alt.could_keep(self.spec, dest, S, self.db):
            self.cache.answers[(dest, S)] = UNSAT
            return UNSAT
        return self._check(dest, self.cache.encoding(dest), S)

    def _time_left(self) -> bool:
        if time.perf_counter() >= self._deadline:
            self.complete = False
            return False
        return True

    # --------------------------------------------------------------------- the search
    def sets(self, *, skip: Callable[[frozenset[str], Any], bool] = lambda s, d: False,
             per_set: int = PER_SET) -> Iterator[tuple[frozenset[str], Any] | None]:
        """Go on with the search: each minimal set found, as (items, destination or None), and a
        :data:`TICK` after each check. For a set that changes the destination, up to ``per_set``
        destinations (not ``skip``-ped). Stops for good when everything was tried or the search's
        ``seconds`` are spent; a caller that stops pulling may come back later."""
        if self._stream is None:
            self._stream = self._search(skip, per_set)
        while not self.exhausted:
            self._deadline = time.perf_counter() + max(0.0, self.seconds - self._spent)
            start = time.perf_counter()
            try:
                item = next(self._stream)
            except StopIteration:
                self.exhausted = True
                return
            finally:
                self._spent += time.perf_counter() - start
            if item is not TICK:
                self.found.append(item)
            yield item

    def _search(self, skip, per_set) -> Iterator[tuple[frozenset[str], Any] | None]:
        found = self._minimal
        for size in range(len(self.items) + 1):  # the destination kept: the request's own encoding
            for S in map(frozenset, itertools.combinations(self.items, size)):
                if any(F <= S for F in found):
                    continue
                if not self._time_left():
                    return
                status = self._check(None, self.base, S)
                if status == SAT:
                    found.append(S)
                    yield S, None
                else:
                    yield TICK
        if not self.dest_free:
            return
        for size in range(len(self.items) + 1):  # another destination, and ``size`` wishes given up
            for S in map(frozenset, itertools.combinations(self.items, size)):
                C = S | {G.DESTINATION}
                if any(F <= C for F in found):
                    continue
                hits = 0
                exists = False
                for dest in self.candidates():
                    if not self._time_left():
                        return
                    if dest in self._rel and self._rel[dest] is None:
                        continue
                    if self._check_dest(dest, S) == SAT:
                        exists = True
                        if not skip(S, dest):
                            yield S, dest
                            hits += 1
                            if hits >= per_set:
                                break
                    else:
                        yield TICK
                if exists:
                    found.append(C)

    def minimal_sets(self, *, skip: Callable[[frozenset[str], Any], bool] = lambda s, d: False,
                     per_set: int = PER_SET) -> list[tuple[frozenset[str], Any]]:
        """Every minimal correction set, smallest first, as (items, destination or None); for a
        set that changes the destination, up to ``per_set`` destinations (not ``skip``-ped)."""
        for _ in self.sets(skip=skip, per_set=per_set):
            pass
        return list(self.found)

    def fixable(self) -> bool | None:
        """Is there any fix that keeps the locked wishes? True / False (proven) / None (undecided)."""
        self._deadline = time.perf_counter() + self.seconds
        all_items = frozenset(self.items)
        status = self._check(None, self.base, all_items)
        if status == SAT:
            return True
        undecided = status == UNKNOWN
        for dest in self.candidates():
            if not self._time_left():
                return None
            if self.relaxable(dest) is not None:
                return True
        return None if undecided or not self.complete else False

    # --------------------------------------------------------------------- concrete changes
    def concrete(self, S: frozenset[str], dest) -> Suggestion | None:
        """The correction set as a change of the spec (None when it turns out not to work)."""
        spec = self.spec
        rel = self.cache.encoding(dest)
        changes: list[Change] = []
        if dest is not None:
            changes.append(Change(G.DESTINATION, spec.dest, alt.as_spec_dest(dest), alt.describe(spec, dest)))
        cats = list(spec.local_constraint.attraction_category or [])
        dropped_cats = [G.category_of(it) for it in S if G.category_of(it)]
        if dropped_cats:
            left = [c for c in cats if c not in dropped_cats]
            what = _listing([_article(c) for c in dropped_cats])
            changes.append(Change(G.ATTRACTION_CATEGORY, cats, left or None, f"give up seeing {what}"))
        for it in sorted(S, key=lambda i: G.SUGGESTIBLE.index(G.group_of_item(i))):
            g = G.group_of_item(it)
            if g in (G.BUDGET, G.AIRLINES, G.ATTRACTION_CATEGORY):
                continue
            old = G.value(spec, g)
            changes.append(Change(g, old, None, DROP_TEXT[g](old)))
        budget = spec.budget
        if G.BUDGET in S:
            least, _ = rel.least_cost(S - {G.BUDGET}, seconds=min(self.timeout, 30.0))
            if least is None:
                return None
            if least > spec.budget:
                budget = float(least)
                changes.append(Change(G.BUDGET, spec.budget, budget,
                                      f"raise the budget from {money(spec.budget)} to {money(budget)} "
                                      f"(+{money(budget - spec.budget)})"))
        if G.AIRLINES in S:
            change = self._airlines(apply_changes(spec, changes), rel, S, budget, set_key(S, dest))
            if change is None:
                return None
            changes.append(change)
        order = {g: i for i, g in enumerate(G.SUGGESTIBLE)}
        changes.sort(key=lambda c: order.get(c.group, len(order)))
        items = S | ({G.DESTINATION} if dest is not None else frozenset())
        return Suggestion(tuple(changes), apply_changes(spec, changes), items=frozenset(items), dest=dest)

    def _airlines(self, spec: TripSpec, rel: Relaxable, S: frozenset[str], budget: float, key: str) -> Change | None:
        """The fewest airlines to add (greedy, each step solver-checked), else "any airline".
        The plan of the last successful step is kept as the change's proof (:meth:`witness`)."""
        from tripsmt.planner.solve import extract_plan

        old = list(self.spec.local_constraint.airlines or [])
        r = rel.check(S, cap_dollars=int(budget), want_model=True)
        if r.status != SAT:
            return None
        plan = extract_plan(rel.problem, r.model)
        self._witnesses[key] = (rel.problem, r.model)
        used = []
        for day in plan:
            m = re.search(r"Flight Number: (\S+?),", str(day.get("transportation", "")))
            if m:
                row = self.db.conn.execute("SELECT airline FROM flights WHERE flight_number = ? LIMIT 1",
                                           (m.group(1),)).fetchone()
                if row and row[0] and row[0] not in old and row[0] not in used:
                    used.append(row[0])
        if not used:  # the plan needs no flight outside the list: keep it as it is
            return Change(G.AIRLINES, old, old, "keep the airlines")
        added = list(used)
        for a in used:
            trial = [x for x in added if x != a]
            if not trial:
                continue
            test = G.with_value(spec, G.AIRLINES, old + trial)
            encoded = self.cache.encoding_of(test)
            t = encoded.check((), want_model=True)
            if t.status == SAT:
                added = trial
                self._witnesses[key] = (encoded.problem, t.model)
        return Change(G.AIRLINES, old, old + added, f"also accept {_listing(added)}")

    def witness(self, s: Suggestion, verify_plan: Callable[..., Any]) -> Any:
        """The proof that ``s`` works, from the search's own encoding: a plan the solver finds with
        the suggestion's wishes given up (for added airlines, the plan that chose them) that the
        independent verifier passes for the changed request under the search's rules, with the
        times it states, as a :class:`~tripsmt.planner.solve.SolveResult` (no objective: not
        claimed best); None when this way does not give one. A raised budget gets none: its menu
        line says what the best plan at that budget is, which only the planner's solve proves."""
        from tripsmt.planner.itinerary import extract_timeline
        from tripsmt.planner.solve import SAT as SOLVED, SolveResult, extract_plan

        S = frozenset(s.items) - {G.DESTINATION}
        if G.BUDGET in S:
            return None
        start = time.perf_counter()

        def verified(problem, model) -> Any:
            plan = extract_plan(problem, model)
            result = SolveResult(status=SOLVED, spec=s.spec, plan=plan, cost=problem.cost_in(model) / 100,
                                 travel_minutes=problem.travel_minutes_in(model), rules=self.rules, objective="any",
                                 timeline=extract_timeline(problem, model, plan), stats={"witness": True},
                                 seconds=time.perf_counter() - start)
            result.verdict = verify_plan(s.spec, plan, rules=self.rules, times=result.timeline)
            return result if result.verified else None

        if G.AIRLINES in S:  # the plan that chose the airlines to add
            if set_key(S, s.dest) not in self._witnesses:
                return None
            return verified(*self._witnesses[set_key(S, s.dest)])
        rel = self.cache.encoding(s.dest)
        r = rel.check(S, want_model=True)
        if r.status != SAT:
            return None
        found = verified(rel.problem, r.model)
        if found is None:  # refused (UnsatChristmas times some flights two ways): once more, with other flights
            r = rel.check(S, want_model=True, also=[rel.other_flights(r.model)])
            found = verified(rel.problem, r.model) if r.status == SAT else None
        return found


def suggest(
    spec: TripSpec,
    db_path: str | Path,
    *,
    db: TravelDB | None = None,
    locked: Iterable[str] = (),
    rejected: Iterable[str] = (),
    penalties: dict[str, int] | None = None,
    use_core: bool = True,
    max_options: int = MAX_OPTIONS,
    per_set: int = PER_SET,
    seconds: float = 60.0,
    timeout: float = 20.0,
    verify: Callable[[TripSpec], Any] | None = None,
    base: Relaxable | None = None,
    search: FixSearch | None = None,
    cache: SearchCache | None = None,
    menu_seconds: float | None = None,
    rules: str = TIMELINE,
) -> Suggestions:
    """Up to ``max_options`` verified suggestions for an unsatisfiable ``spec``.

    ``locked`` wishes are never changed; ``rejected`` keys (:attr:`Suggestion.key`) are never
    offered again; ``penalties`` (group -> how often the user said no to a change of it) move
    suggestions touching those groups down the menu.

    With ``menu_seconds`` the search stops once that long has passed and something was found, and
    the sets found are worked out into changes, in rank order, for at most half as long again once
    one is proven; after the first, only while the search's own plan proves them, up to the first
    that takes a dear proof (a least budget, airlines to add, a whole solve after the verifier
    refused the search's plan); ``complete`` is then False and ``resumable`` True: pass the same
    ``search`` again to go on from where it stopped ("more"). ``cache`` carries what an earlier search of the same spec
    learnt. Each suggestion is proven before it is offered: ``verify(spec)`` when given, else a
    plan from the search's own encoding that the independent verifier passes (re-solved with
    :func:`~tripsmt.planner.solve.solve_and_verify` when that gives none).
    """
    from tripsmt.planner.verify import verify as verify_plan

    start = time.perf_counter()
    db = db if db is not None else TravelDB(db_path)
    rejected = set(rejected)
    if search is None:
        search = FixSearch(spec, db, locked=locked, use_core=use_core, seconds=seconds, timeout=timeout, base=base,
                           cache=cache, rules=rules)
    penalties = penalties or {}

    def skip(S, dest) -> bool:
        return set_key(S, dest) in rejected

    stop_at = None if menu_seconds is None else start + menu_seconds
    before = len(search.found)  # on 'more', something new must be found before the menu comes back
    for _ in search.sets(skip=skip, per_set=per_set):
        if stop_at is not None and time.perf_counter() >= stop_at and \
                any(not skip(S, d) for S, d in search.found[before:]):  # a set refused before is no find
            break
    sets = [(S, d) for S, d in search.found if not skip(S, d)]
    order = {g: i for i, g in enumerate(G.SUGGESTIBLE)}

    def rank(entry) -> tuple:
        S, dest = entry
        groups = {G.group_of_item(i) for i in S} | ({G.DESTINATION} if dest is not None else set())
        return (sum(penalties.get(g, 0) for g in groups), len(groups), sorted(order[g] for g in groups))

    fallback = _default_verify(Path(db_path), search.rules)

    def proven(S, dest, quick: bool = False) -> tuple[Suggestion | None, Any] | None:
        """The set as a change and its proof, each worked out once per search. ``quick``: only when
        the search's own plan proves it (one check); None, leaving it for later, when the proof
        takes more (:data:`DEAR` wishes, or a whole solve after the verifier refused that plan)."""
        key = set_key(S, dest)
        if key in search.proofs:
            return search.proofs[key]
        if quick and verify is None and S & DEAR:
            return None
        result = None
        if key in search.refused:  # the search's plan was refused: only a whole solve can prove it
            if quick:
                return None
            s = search.refused.pop(key)
        else:
            s = search.concrete(S, dest)
            if s is not None and s.key not in rejected:
                if verify is not None:
                    result = verify(s.spec)
                else:
                    result = search.witness(s, lambda changed, plan, **kw: verify_plan(changed, plan, db_path, **kw))
                    if result is None and quick:
                        search.refused[key] = s
                        return None
        if s is not None and s.key not in rejected and result is None and verify is None:
            result = fallback(s.spec)
        raise_if_cancelled(result, VERIFY_SECONDS)  # Ctrl-C during the proof: not an unverified suggestion
        search.proofs[key] = (s, result)
        return search.proofs[key]

    def offered(key: str) -> bool:
        s, result = search.proofs.get(key, (None, None))
        return s is not None and s.key not in rejected and bool(getattr(result, "verified", False))

    # The sets found are proven in rank order, so that a menu is always the ranking's head. Until
    # the menu has a change to show, and for the first set each call (each 'more') works out, any
    # proof; after that, a timed menu goes on only with those the search's own plan proves (one
    # check each) and stops at the first dearer one (a least budget, airlines to add, a whole
    # solve), so one slow proof never holds up a menu that has something to show.
    ranked = sorted(sets, key=rank)
    keys = [set_key(*entry) for entry in ranked]
    timed = stop_at is not None
    shown = sum(map(offered, keys))
    worked = 0  # sets worked out by this call
    for entry, key in zip(ranked, keys):
        if shown >= max_options:
            break
        if key in search.proofs:
            continue
        if timed and shown and worked and time.perf_counter() >= stop_at + menu_seconds / 2:
            break
        if proven(*entry, quick=timed and shown > 0 and worked > 0) is None:
            break
        worked += 1
        shown += offered(key)
    options: list[Suggestion] = []
    unverified: list[str] = []
    last = -1  # where the last option shown stands in the ranking
    for i, key in enumerate(keys):
        if len(options) >= max_options:
            break
        s, result = search.proofs.get(key, (None, None))
        if s is None or s.key in rejected:
            continue
        if getattr(result, "verified", False):
            s.result = result
            options.append(s)
            last = i
        else:
            why = getattr(result, "status", "?")
            if why == "sat" and getattr(result, "verdict", None) is not None:
                why = "; ".join(f"{k}: {v}" for k, v in result.verdict.reasons().items()) or "failed verification"
            unverified.append(f"{s.text}: {why}")
    pending = [i for i, key in enumerate(keys) if key not in search.proofs]
    # the menu's time ran out before every set that could be shown was worked out
    cut = any(i < last for i in pending) or (len(options) < max_options and bool(pending))
    resumable = not search.exhausted or cut
    complete = search.exhausted and search.complete and not cut
    note = ""
    if not options and search.found and not unverified:
        note = ("every change that is proven to work was turned down; say which wish matters most "
                "('keep the budget') or what you would change yourself")
    elif not options:
        kept = [G.WISHES[g].title for g in sorted(search.locked) if g in G.WISHES]
        note = ("no change of the other wishes admits a plan" + (f" that keeps {_listing(kept)}" if kept else "")
                + ("" if complete else " (the search ran out of time: not a proof)"))
    return Suggestions(options, list(search.found), complete, unverified, time.perf_counter() - start,
                       search.cache.checks(), len(search.cache.encodings), note, resumable)


def set_key(S: Iterable[str], dest) -> str:
    """The key of the suggestion made from correction set ``S`` (and new destination ``dest``)."""
    where = json.dumps(alt.as_spec_dest(dest)) if dest is not None else "-"
    return ",".join(sorted(S)) + "|" + where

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
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tripsmt.planner.db.queries import TravelDB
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
    G.ROOM_TYPE: lambda old: f"accept any room type, not only {_article(old)}",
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
        }


def _default_verify(db_path: Path, rules: str = TIMELINE) -> Callable[[TripSpec], Any]:
    from tripsmt.planner.solve import solve_and_verify

    return lambda spec: solve_and_verify(spec, db_path, rules=rules)


class FixSearch:
    """Minimal correction sets for one spec, with the wishes in ``locked`` never touched."""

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
        rules: str = TIMELINE,
    ):
        self.spec = spec
        self.db = db
        self.locked = frozenset(locked)
        self.use_core = use_core
        self.seconds = seconds
        self.timeout = timeout
        self.rules = rules
        self.base = base if base is not None else Relaxable(spec, db, timeout=timeout, rules=rules)
        self.items = [it for it in self.base.items
                      if G.WISHES[G.group_of_item(it)].suggestible and G.group_of_item(it) not in self.locked]
        self.dest_free = G.DESTINATION not in self.locked
        self._rel: dict[Any, Relaxable | None] = {}
        self._cores: dict[Any, list[frozenset[str]]] = {}
        self._cands: list | None = None
        self.complete = True
        self._deadline = 0.0

    # --------------------------------------------------------------------- encodings
    def relaxable(self, dest) -> Relaxable | None:
        """The encoding for another destination; None when it admits no plan even with every
        relaxable wish given up (then it never will)."""
        if dest not in self._rel:
            rel = Relaxable(G.with_value(self.spec, G.DESTINATION, alt.as_spec_dest(dest)), self.db, timeout=self.timeout,
                            rules=self.rules)
            widest = rel.check(self._all_items(rel))
            if widest.status == UNKNOWN:
                self.complete = False
            self._rel[dest] = rel if widest.status == SAT else None
            if widest.status == UNSAT:
                self._cores.setdefault(dest, []).append(widest.core_items)
        return self._rel[dest]

    def _all_items(self, rel: Relaxable) -> list[str]:
        return [it for it in rel.items if G.WISHES[G.group_of_item(it)].suggestible and G.group_of_item(it) not in self.locked]

    def candidates(self) -> list:
        if self._cands is None:
            self._cands = list(alt.candidates(self.spec, self.db)) if self.dest_free else []
        return self._cands

    def _pruned(self, where, S: frozenset[str]) -> bool:
        """Known unsat: some core of ``where`` has none of its relaxable wishes in ``S``."""
        return self.use_core and any(not (core & S) for core in self._cores.get(where, ()))

    def _check(self, where, rel: Relaxable, S: frozenset[str]) -> str:
        if self._pruned(where, S):
            return UNSAT
        left = self._deadline - time.perf_counter()
        if left <= 0:
            self.complete = False
            return UNKNOWN
        r = rel.check(S, timeout=min(self.timeout, left))
        if r.status == UNSAT and self.use_core:
            self._cores.setdefault(where, []).append(r.core_items)
        if r.status == UNKNOWN:
            self.complete = False
        return r.status

    def _time_left(self) -> bool:
        if time.perf_counter() >= self._deadline:
            self.complete = False
            return False
        return True

    # --------------------------------------------------------------------- the search
    def minimal_sets(self, *, skip: Callable[[frozenset[str], Any], bool] = lambda s, d: False,
                     per_set: int = PER_SET) -> list[tuple[frozenset[str], Any]]:
        """Every minimal correction set, smallest first, as (items, destination or None); for a
        set that changes the destination, up to ``per_set`` destinations (not ``skip``-ped)."""
        self._deadline = time.perf_counter() + self.seconds
        found: list[frozenset[str]] = []  # minimal sets, "destination" a member when it changes
        out: list[tuple[frozenset[str], Any]] = []
        for size in range(len(self.items) + 2):
            for S in map(frozenset, itertools.combinations(self.items, size)):
                if size > len(self.items) or any(F <= S for F in found) or not self._time_left():
                    continue
                if self._check(None, self.base, S) == SAT:
                    found.append(S)
                    out.append((S, None))
            if not self.dest_free or size == 0:
                continue
            for S in map(frozenset, itertools.combinations(self.items, size - 1)):
                C = S | {G.DESTINATION}
                if any(F <= C for F in found):
                    continue
                hits = 0
                exists = False
                for dest in self.candidates():
                    if not self._time_left():
                        break
                    rel = self.relaxable(dest)
                    if rel is None:
                        continue
                    if self._check(dest, rel, S) == SAT:
                        exists = True
                        if skip(S, dest):
                            continue
                        out.append((S, dest))
                        hits += 1
                        if hits >= per_set:
                            break
                if exists:
                    found.append(C)
        return out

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
        rel = self.base if dest is None else self.relaxable(dest)
        if rel is None:
            return None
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
            change = self._airlines(apply_changes(spec, changes), rel, S, budget)
            if change is None:
                return None
            changes.append(change)
        order = {g: i for i, g in enumerate(G.SUGGESTIBLE)}
        changes.sort(key=lambda c: order.get(c.group, len(order)))
        items = S | ({G.DESTINATION} if dest is not None else frozenset())
        return Suggestion(tuple(changes), apply_changes(spec, changes), items=frozenset(items), dest=dest)

    def _airlines(self, spec: TripSpec, rel: Relaxable, S: frozenset[str], budget: float) -> Change | None:
        """The fewest airlines to add (greedy, each step solver-checked), else "any airline"."""
        from tripsmt.planner.solve import extract_plan

        old = list(self.spec.local_constraint.airlines or [])
        r = rel.check(S, cap_dollars=int(budget), want_model=True)
        if r.status != SAT:
            return None
        plan = extract_plan(rel.problem, r.model)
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
            if Relaxable(test, self.db, timeout=self.timeout, rules=self.rules).check(()).status == SAT:
                added = trial
        return Change(G.AIRLINES, old, old + added, f"also accept {_listing(added)}")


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
    rules: str = TIMELINE,
) -> Suggestions:
    """Up to ``max_options`` verified suggestions for an unsatisfiable ``spec``.

    ``locked`` wishes are never changed; ``rejected`` keys (:attr:`Suggestion.key`) are never
    offered again; ``penalties`` (group -> how often the user said no to a change of it) move
    suggestions touching those groups down the menu.
    """
    start = time.perf_counter()
    db = db if db is not None else TravelDB(db_path)
    verify = verify if verify is not None else _default_verify(Path(db_path), rules)
    rejected = set(rejected)
    search = FixSearch(spec, db, locked=locked, use_core=use_core, seconds=seconds, timeout=timeout, base=base,
                       rules=rules)
    penalties = penalties or {}

    def skip(S, dest) -> bool:
        return set_key(S, dest) in rejected

    sets = search.minimal_sets(skip=skip, per_set=per_set)
    order = {g: i for i, g in enumerate(G.SUGGESTIBLE)}

    def rank(entry) -> tuple:
        S, dest = entry
        groups = {G.group_of_item(i) for i in S} | ({G.DESTINATION} if dest is not None else set())
        return (sum(penalties.get(g, 0) for g in groups), len(groups), sorted(order[g] for g in groups))

    options: list[Suggestion] = []
    unverified: list[str] = []
    for S, dest in sorted(sets, key=rank):
        if len(options) >= max_options:
            break
        s = search.concrete(S, dest)
        if s is None or s.key in rejected:
            continue
        result = verify(s.spec)
        if getattr(result, "verified", False):
            s.result = result
            options.append(s)
        else:
            why = getattr(result, "status", "?")
            if why == "sat" and getattr(result, "verdict", None) is not None:
                why = "; ".join(f"{k}: {v}" for k, v in result.verdict.reasons().items()) or "failed verification"
            unverified.append(f"{s.text}: {why}")
    checks = search.base.checks + sum(r.checks for r in search._rel.values() if r is not None)
    note = ""
    if not options and sets and not unverified:
        note = ("every change that is proven to work was turned down; say which wish matters most "
                "('keep the budget') or what you would change yourself")
    elif not options:
        kept = [G.WISHES[g].title for g in sorted(search.locked) if g in G.WISHES]
        note = ("no change of the other wishes admits a plan" + (f" that keeps {_listing(kept)}" if kept else "")
                + ("" if search.complete else " (the search ran out of time: not a proof)"))
    return Suggestions(options, sets, search.complete, unverified, time.perf_counter() - start, checks,
                       1 + len(search._rel), note)


def set_key(S: Iterable[str], dest) -> str:
    """The key of the suggestion made from correction set ``S`` (and new destination ``dest``)."""
    where = json.dumps(alt.as_spec_dest(dest)) if dest is not None else "-"
    return ",".join(sorted(S)) + "|" + where

"""A travel spec as the nine sections of a program: per section its steps, its reference code and
the grammar the model writes that section's code under - all rendered from templates in
``prompts/travel/sections/`` (the section list is ``prompts/travel/sections.toml``).

The templates read a :class:`SpecView`: the spec's values in the words the steps and the code
use (``state`` for a multi-city trip, ``cities`` for fixed destinations, ``forbid`` for the
transport rule, ``house_rules`` as a list, …) plus the database's vocabularies for the grammars
(``cities_all``, ``airlines_all``, …).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.llm.base import Grammar
from tripsmt.planner.prompting import gbnf_literal, load_toml, numbers_in, render
from tripsmt.planner.spec import CUISINES, HOUSE_RULES, ROOM_TYPES, TripSpec

#: the transport rule of a spec as the modes ``plan.forbid`` is called with
FORBID = {"no flight": ["flight"], "no self-driving": ["self-driving"], "flight": ["self-driving", "taxi"]}


@dataclass(frozen=True)
class Section:
    """One section of a program: its steps, the reference code line of each, the grammar of a line."""

    name: str
    slug: str
    steps: list[str]
    code: list[str]  # the reference code: one line per step
    grammar: Grammar

    @property
    def reference_code(self) -> str:
        return "".join(line + "\n" for line in self.code)


def section_list() -> list[dict[str, str]]:
    """``[{"name": …, "slug": …}, …]`` in running order."""
    return list(load_toml("travel/sections.toml")["section"])


def spec_view(spec: TripSpec, db: TravelDB | None = None) -> dict[str, Any]:
    """The values the section templates read (with ``db``, also the vocabularies grammars need)."""
    lc = spec.local_constraint
    fixed = spec.destination_cities
    budget = spec.budget if spec.budget and not spec.extra.get("cheapest") else None
    if budget is not None and float(budget).is_integer():
        budget = int(budget)
    view = {
        "org": spec.org,
        "state": None if fixed is not None else spec.dest,
        "cities": fixed or [],
        "k": spec.visiting_city_number,
        "days": spec.days,
        "dates": list(spec.date),
        "people": spec.people_number,
        "budget": budget,
        "forbid": FORBID.get(lc.transportation or "", []),
        "nonstop": lc.flight_rule == "non-stop",
        "airlines": list(lc.airlines or []),
        "cuisines": list(lc.cuisine or []),
        "categories": list(lc.attraction_category or []),
        "room_type": lc.room_type,
        "house_rules": lc.house_rules,
    }
    if db is not None:
        view.update(vocabularies(db))
    return view


def vocabularies(db: TravelDB) -> dict[str, list[str]]:
    """The database's names the grammars admit (cached per database file)."""
    return dict(_vocabularies(str(db.path)))


@lru_cache(maxsize=8)
def _vocabularies(path: str) -> tuple:
    db = TravelDB(path)
    return tuple({
        "cities_all": db.city_names(),
        "states_all": db.state_names(),
        "airlines_all": db.airlines(),
        "categories_all": db.categories(),
        "cuisines_all": list(CUISINES),
        "room_types_all": list(ROOM_TYPES),
        "house_rules_all": list(HOUSE_RULES),
    }.items())


def render_section(slug: str, name: str, view: dict[str, Any], grammar: bool = True) -> Section:
    """One section from its templates: ``<slug>.j2`` writes each step (a ``# `` line) followed by
    its line of reference code; ``<slug>.gbnf.j2`` the grammar of one line of the section's code,
    admitting only the literals its steps state (``grammar=False``: none, for the examples)."""
    lines = [ln for ln in render(f"travel/sections/{slug}.j2", **view).splitlines() if ln.strip()]
    steps, code = lines[0::2], lines[1::2]
    if len(steps) != len(code) or not all(s.startswith("# ") for s in steps) or any(c.startswith("#") for c in code):
        raise ValueError(f"prompts/travel/sections/{slug}.j2 must alternate '# step' lines and code lines")
    gbnf = ""
    if grammar:
        text = "\n".join(steps)
        rules = render(f"travel/sections/{slug}.gbnf.j2", **view, text=text, numbers=numbers_in(text))
        gbnf = compose(steps, rules)
    return Section(name=name, slug=slug, steps=steps, code=code, grammar=Grammar(name=f"travel/{slug}", gbnf=gbnf))


_KINDS = re.compile(r"^(free|bind|needs|once\d*|then\d*) ::=", re.M)


def compose(steps: list[str], rules: str) -> str:
    """The grammar of a section's code: one line per step, the later steps fixed text between them.

    A section template's grammar defines kinds of line: ``free`` (any time, any number of times),
    ``once``/``once1``/… (a call that means something only once: ``plan.travellers(2)``), ``bind``
    (assigns the section's name, ``stays = AccommodationSearch.run(cities)``: once, before the
    lines that use it), ``needs`` (uses that name, any number of times) and ``then``/``then1``/…
    (uses it, once: ``plan.one_stay_per_city(stays)``). Rules ``s<i>-<bound>-<used>`` carry that
    state from line to line, so the grammar admits only programs that bind a name before using
    it and make no single call twice; a state from which the remaining steps cannot be written is
    left out.
    """
    kinds = _KINDS.findall(rules)
    if not kinds:
        raise ValueError("a section grammar defines free, bind, once and/or needs lines")
    has_bind = "bind" in kinds
    onces = sorted(k for k in kinds if k.startswith(("once", "then")))
    n = len(steps)

    def moves(bound: bool, used: frozenset):
        if "free" in kinds:
            yield "free", bound, used
        if has_bind and not bound:
            yield "bind", True, used
        ready = bound or not has_bind
        for k in onces:
            if k not in used and (ready or k.startswith("once")):
                yield k, bound, used | {k}
        if "needs" in kinds and ready:
            yield "needs", bound, used

    def name(i: int, bound: bool, used: frozenset) -> str:
        return f"s{i}-{'b' if bound else 'u'}-{'-'.join(sorted(used)) or 'none'}"

    # which states can still write the remaining lines, from the last line back
    alive: dict[tuple, list[tuple[str, tuple]]] = {}
    states = [(bound, frozenset(u)) for bound in (False, True) for u in _subsets(onces)]
    for i in range(n, 0, -1):
        for bound, used in states:
            alts = [(kind, (nb, nu)) for kind, nb, nu in moves(bound, used) if i == n or (i + 1, nb, nu) in alive]
            if alts:
                alive[(i, bound, used)] = alts
    if (1, False, frozenset()) not in alive:
        raise ValueError("no program of this section's lines fits its steps")
    out, todo, seen = [], [(1, False, frozenset())], set()
    while todo:
        i, bound, used = todo.pop()
        if (i, bound, used) in seen:
            continue
        seen.add((i, bound, used))
        parts = []
        for kind, (nb, nu) in alive[(i, bound, used)]:
            if i == n:
                parts.append(kind)
            else:
                parts.append(f"{kind} {gbnf_literal(steps[i] + chr(10))} {name(i + 1, nb, nu)}")
                todo.append((i + 1, nb, nu))
        out.append(f"{name(i, bound, used)} ::= " + " | ".join(parts))
    return f"root ::= {name(1, False, frozenset())}\n" + "\n".join(out) + "\n" + rules


def _subsets(items: list[str]) -> list[tuple[str, ...]]:
    out: list[tuple[str, ...]] = [()]
    for x in items:
        out += [s + (x,) for s in out]
    return out


def travel_sections(spec: TripSpec, db: TravelDB) -> list[Section]:
    """The nine sections of ``spec``'s program, in running order."""
    view = spec_view(spec, db)
    return [render_section(s["slug"], s["name"], view) for s in section_list()]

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
    admitting the literals its steps mention (``grammar=False``: none, for the examples)."""
    lines = [ln for ln in render(f"travel/sections/{slug}.j2", **view).splitlines() if ln.strip()]
    steps, code = lines[0::2], lines[1::2]
    if len(steps) != len(code) or not all(s.startswith("# ") for s in steps) or any(c.startswith("#") for c in code):
        raise ValueError(f"prompts/travel/sections/{slug}.j2 must alternate '# step' lines and code lines")
    gbnf = ""
    if grammar:
        text = "\n".join(steps)
        rules = render(f"travel/sections/{slug}.gbnf.j2", **view, text=text, numbers=numbers_in(text),
                       dates_mentioned=[d for d in view["dates"] if d in text] or view["dates"])
        gbnf = compose(steps, rules)
    return Section(name=name, slug=slug, steps=steps, code=code, grammar=Grammar(name=f"travel/{slug}", gbnf=gbnf))


_KINDS = re.compile(r"^(free|bind|needs) ::=", re.M)


def compose(steps: list[str], rules: str) -> str:
    """The grammar of a section's code: one line per step, the later steps fixed text between them.

    A section template's grammar defines up to three kinds of line: ``free`` (needs no name of this
    section), ``bind`` (assigns the section's name: ``stays = AccommodationSearch.run(cities)``)
    and ``needs`` (uses that name). A name is used only after a line assigned it: the rules
    ``u<i>`` (line ``i``, the name not yet assigned) and ``b<i>`` (assigned) carry that state.
    """
    kinds = set(_KINDS.findall(rules))
    if not kinds:
        raise ValueError("a section grammar defines free, bind and/or needs lines")
    n = len(steps)

    def after(i: int, state: str) -> str:
        return "" if i == n else f" {gbnf_literal(steps[i] + chr(10))} {state}{i + 1}"

    out = []
    for i in range(1, n + 1):
        unbound = [f"free{after(i, 'u')}"] if "free" in kinds else []
        if "bind" in kinds:
            unbound.append(f"bind{after(i, 'b')}")
        out.append(f"u{i} ::= " + " | ".join(unbound))
        if "bind" in kinds:
            bound = [k for k in ("free", "bind", "needs") if k in kinds]
            out.append(f"b{i} ::= ( {' | '.join(bound)} ){after(i, 'b')}")
    return "root ::= u1\n" + "\n".join(out) + "\n" + rules


def travel_sections(spec: TripSpec, db: TravelDB) -> list[Section]:
    """The nine sections of ``spec``'s program, in running order."""
    view = spec_view(spec, db)
    return [render_section(s["slug"], s["name"], view) for s in section_list()]

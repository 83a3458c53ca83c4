"""Every template under prompts/ renders; the travel codegen prompt keeps its fixed part first."""

from __future__ import annotations

import pytest

from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.paths import demo_db, resource_dir
from tripsmt.planner.specio import read_spec
from tripsmt.planner.travel.codegen import examples, more_steps, section_prompt
from tripsmt.planner.travel.sections import section_list, travel_sections


@pytest.fixture(scope="module")
def demo_sections():
    spec = read_spec(resource_dir("examples") / "demo_trip_multi.json", demo_db())
    return travel_sections(spec, TravelDB(demo_db()))


def test_every_travel_section_template_exists_and_renders(demo_sections):
    slugs = [s["slug"] for s in section_list()]
    folder = resource_dir("prompts") / "travel" / "sections"
    assert sorted(p.name for p in folder.iterdir()) == sorted([f"{s}.j2" for s in slugs] + [f"{s}.gbnf.j2" for s in slugs])
    assert [s.slug for s in demo_sections] == slugs


def test_examples_render_and_teach_every_call(demo_sections):
    taught = {c.split("(")[0] for ex in examples() for s in ex for c in s.code}
    from tripsmt.planner.travel.api import SECTION_RULES, _call_name

    for rules in SECTION_RULES.values():
        for call in rules["allowed"]:
            name = _call_name(call).split(".")[-1]
            assert any(t.endswith(name) for t in taught), f"no example shows {_call_name(call)}"
    assert more_steps(), "the later examples add steps the first lacks"


def test_codegen_prompt_starts_with_the_same_fixed_part(demo_sections):
    first = section_prompt(demo_sections[0], []).text
    later = section_prompt(demo_sections[5], [(s, s.code) for s in demo_sections[:5]]).text
    fixed = first[: first.index("=== The trip to plan ===")]
    assert later.startswith(fixed)
    assert later.endswith(demo_sections[5].steps[0] + "\n")
    retry = section_prompt(demo_sections[5], [(s, s.code) for s in demo_sections[:5]], retry="NameError: x").text
    assert "failed: NameError: x" in retry


def _completion(section) -> str:
    """What a model writes for ``section`` when it writes the reference code: line 1, then each
    later step (fixed text in the grammar) and its line."""
    out = [section.code[0]]
    for step, line in zip(section.steps[1:], section.code[1:]):
        out += [step, line]
    return "".join(x + "\n" for x in out)


def test_every_section_grammar_is_valid_and_admits_the_reference_code(demo_sections, tiny_db):
    from tripsmt.planner.llm.grammar import matches, validate
    from tripsmt.planner.spec import TripSpec

    tiny = TripSpec.from_dict({"org": "Alpha", "dest": "Eastland", "days": 5, "visiting_city_number": 2,
                               "date": [f"2022-03-0{d}" for d in range(1, 6)], "people_number": 3,
                               "budget": 2450.5, "local_constraint": {"house rule": ["pets", "smoking"],
                                                                      "cuisine": ["Indian"], "transportation": "flight",
                                                                      "room type": "private room"}})
    tiny_sections = travel_sections(tiny, TravelDB(tiny_db))
    for section in [*demo_sections, *tiny_sections]:
        validate(section.grammar)
        assert matches(section.grammar, _completion(section)), section.name
        # and refuses a line the section cannot hold
        assert not matches(section.grammar, "import os\n" + _completion(section)[len(section.code[0]) + 1:])


def test_section_grammars_refuse_a_name_used_before_it_is_bound_and_a_single_call_twice(demo_sections):
    from tripsmt.planner.llm.grammar import matches

    stays = next(s for s in demo_sections if s.name == "accommodations")
    good = _completion(stays)
    assert matches(stays.grammar, good)
    lines = good.splitlines(keepends=True)
    twice = "".join(lines[:-1]) + "plan.one_stay_per_city(stays)\n"  # instead of the wish, the same call again
    assert not matches(stays.grammar, twice)
    dest = demo_sections[0]
    early = _completion(dest).replace('plan.travellers(2)\n', 'plan.visit(cities, count=2)\n', 1)
    assert not matches(dest.grammar, early)

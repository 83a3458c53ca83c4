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


def _rendered_by(tmp_path) -> set[str]:
    """Render every prompt the project has through the code that renders it in use, and collect
    the template names Jinja loaded on the way."""
    from tripsmt.planner import prompting
    from tripsmt.planner.db.queries import TravelDB
    from tripsmt.planner.domains import domain_names, get_domain
    from tripsmt.planner.extract.fuse import prompt_text, questions
    from tripsmt.planner.extract.llm_only import prompt_text as llm_prompt
    from tripsmt.planner.repair.agent import RepairAgent
    from tripsmt.planner.repair.prompts import render as repair_render

    env = prompting.environment()
    loaded: set[str] = set()
    original = env.get_template

    def spy(name, *a, **k):
        loaded.add(name)
        return original(name, *a, **k)

    env.get_template = spy
    try:
        db = TravelDB(demo_db())
        spec = read_spec(resource_dir("examples") / "demo_trip_multi.json", demo_db())
        sections = travel_sections(spec, db)
        section_prompt(sections[0], [])
        for field in questions():
            prompt_text(field, "3 days from Chicago to Denver for 2, $1,500")
        llm_prompt("3 days from Chicago to Denver for 2, $1,500")
        for name in domain_names():
            d = get_domain(name)
            s = d.load(SMALL_SCENARIOS[name])
            d.prompt(s, d.sections(s)[0], [], None)
        from tripsmt.planner.repair.prompts import examples as repair_examples

        context = RepairAgent(None, db, kind="travelplanner")._context(spec)
        repair_render("repair/agent.j2", **context, steps=[], with_reasons=True, reasons=["the budget is too small"],
                      examples=repair_examples("repair/agent_examples.json")["travelplanner"],
                      options=["Raise the budget to $2,000 (+$500)"])
        repair_render("repair/propose.j2", **context, steps=[],
                      examples=repair_examples("repair/propose_examples.json")["travelplanner"])
        repair_render("repair/reply.j2", menu="1. raise the budget", reply="yes", readings=["take option 1"])
        from tripsmt.planner.export import render as export_render
        from tripsmt.planner.export.document import build

        export_render(build([{"days": 1, "current_city": "Denver"}], timeline=None, verification=None, verified=True,
                            spec={"date": ["2022-03-16"]}), "md")
    finally:
        env.get_template = original
    return loaded


SMALL_SCENARIOS = {
    "block": {"block_number": 4, "score": [3, 1, 4, 1], "colors": [0, 1, 0, 1], "color": ["red"], "pick": 2},
    "task_allocation": [10, 10, 10, 10, 20, 30, 20, 10, 30, 30, 30, 10],
    "tsp": [[0, 0], [0, 1], [1, 1], [1, 0]],
    "warehouse": {"task_id": [1], "coordinates": [[0, 0], [1, 0]], "station_task": [[], [1]]},
}


def test_every_template_is_rendered_by_the_code_that_uses_it(tmp_path):
    folder = resource_dir("prompts")
    templates = {str(p.relative_to(folder)) for p in folder.rglob("*") if p.suffix in (".j2", ".md")}
    assert _rendered_by(tmp_path) >= templates - {"travel/example.md"} | set()


def test_a_section_grammar_admits_only_the_literals_its_steps_state(tiny_db):
    """No step states a literal: the call that takes one is not in the grammar (no forbid without
    a Forbid step, no cuisine without a cuisine step), so such a section is forced; and each slot
    takes its own step's literals (the travellers' count is not the number of cities to visit,
    the origin is no destination)."""
    from tripsmt.planner.llm.grammar import language_size, matches
    from tripsmt.planner.spec import TripSpec

    def sections(**lc):
        spec = TripSpec.from_dict({"org": "Alpha", "dest": "Beta", "days": 3, "visiting_city_number": 1,
                                   "date": ["2022-03-01", "2022-03-02", "2022-03-03"], "people_number": 2,
                                   "budget": 2000, "local_constraint": lc})
        return {s.name: s for s in travel_sections(spec, TravelDB(tiny_db))}

    plain = sections()
    for name in ("departure dates", "flights", "driving", "restaurants", "attractions", "accommodations", "budget"):
        assert language_size(plain[name].grammar) == 1, name
    transport = plain["transportation methods"]
    assert language_size(transport.grammar) == 2  # the order of its two lines, and nothing else
    assert "forbid" not in transport.grammar.gbnf
    assert "require_cuisine" not in plain["restaurants"].grammar.gbnf
    dest = plain["destination cities"]
    good = _completion(dest)
    assert matches(dest.grammar, good)
    for wrong in (good.replace("plan.travellers(2)", "plan.travellers(1)"),  # 1 is the visit step's number
                  good.replace('plan.start_from("Alpha")', 'plan.start_from("Beta")'),
                  good.replace('cities = ["Beta"]', 'cities = ["Alpha"]')):
        assert wrong != good and not matches(dest.grammar, wrong)
    # one step forbids flying, one names a cuisine and a house rule: those calls, those literals only
    wishes = sections(transportation="no flight", cuisine=["Indian"], **{"house rule": "pets"})
    transport = wishes["transportation methods"].grammar
    assert '"\\"flight\\""' in transport.gbnf and "taxi\\\"" not in transport.gbnf
    restaurants = wishes["restaurants"].grammar.gbnf
    assert '"\\"Indian\\""' in restaurants and "Chinese" not in restaurants
    stays = wishes["accommodations"].grammar.gbnf
    assert "house_rule" in stays and "room_type" not in stays and "smoking" not in stays


def test_a_name_inside_a_longer_stated_name_is_not_stated():
    from tripsmt.planner.prompting import mentioned

    assert mentioned(["shared room", "not shared room"], "The room type must be not shared room") == ["not shared room"]
    assert mentioned(["York", "New York"], "from New York to York") == ["York", "New York"]
    assert mentioned(["Mexican"], "No cuisine was named") == []

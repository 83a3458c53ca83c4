"""Every domain's interface, sections, grammars and prompts, checked as data: the registry finds
them, each section's reference code is admitted by its grammar (so the model could have written
it), wrong code is not, and every prompt renders."""

from __future__ import annotations

import importlib
import pkgutil

import pytest
import tripsmt.planner.domains as pkg
from tripsmt.planner.domains import domain_names, get_domain
from tripsmt.planner.domains.base import Domain
from tripsmt.planner.errors import SpecError
from tripsmt.planner.llm.grammar import language_size, matches, validate
from tripsmt.planner.paths import resource_dir

SMALL = {
    "block": {"block_number": 4, "score": [3, 1, 4, 1], "colors": [0, 1, 0, 4], "color": ["red", "blue"], "pick": 2},
    "task_allocation": [2, 3, 1, 4, 2, 9, 3, 5, 2, 6, 6, 1],
    "tsp": [[0, 0], [1, 0], [1, 1]],
    "warehouse": {"task_id": [1, 2], "coordinates": [[0, 0], [1, 0], [1, 1]], "station_task": [[], [1], [2]],
                  "task_number": 2},
}

# code a grammar must refuse, per domain and section
REFUSED = {
    ("block", "blocks"): ['blocks = BlockSearch.run(["green"])\n', "blocks = BlockSearch.run([])\n",
                          'import os\nblocks = BlockSearch.run(["red"])\n'],
    ("block", "pick"): ["picked = blocks.pick(-1)\n", "picked = blocks.pick(07)\n", "picked = blocks.pick(x)\n"],
    ("block", "objective"): ["maximize(blocks)\n", "maximize(blocks.total_score(picked)) \n"],
    ("task_allocation", "assign"): ['work = times.assign({"taskD": 3})\n', "work = times.assign({})\n"],
    ("task_allocation", "objective"): ['finish = Max(work.time("robotA"))\nminimize(finish)\n',
                                       'finish = Max([])\nminimize(finish)\n'],
    ("tsp", "route"): ["route = dist.path(legs=nine)\n", "route = dist.path(9)\n"],
    ("warehouse", "route"): ["route = stations.route(start=0)\n", "route = stations.route(start=-1, end=0)\n"],
    ("warehouse", "stations"): ["stations = StationSearch.run_task(tasks)\n"],
}


def test_the_four_domains_are_registered_in_the_papers_order():
    assert domain_names() == ["block", "task_allocation", "tsp", "warehouse"]
    for name in domain_names():
        assert isinstance(get_domain(name), Domain)


def test_every_non_machinery_module_is_a_domain():
    modules = {m.name for m in pkgutil.iter_modules(pkg.__path__)} - pkg._NOT_DOMAINS
    domains = {importlib.import_module(f"tripsmt.planner.domains.{m}").DOMAIN.name for m in modules}
    assert domains == set(domain_names())


def test_unknown_domain_is_bad_input_with_the_known_ones():
    with pytest.raises(SpecError) as err:
        get_domain("chess")
    assert "known domains: block, task_allocation, tsp, warehouse" in err.value.hint


@pytest.mark.parametrize("name", ["block", "task_allocation", "tsp", "warehouse"])
def test_prompt_folder_matches_the_section_table(name):
    import tomllib

    folder = resource_dir("prompts") / "domains" / name
    assert (folder / "description.md").is_file()
    steps = tomllib.loads((folder / "steps.toml").read_text())
    assert list(steps) == [row.name for row in get_domain(name).table]


@pytest.mark.parametrize("name", ["block", "task_allocation", "tsp", "warehouse"])
def test_reference_code_is_admitted_by_each_grammar(name):
    domain = get_domain(name)
    spec = domain.load(SMALL[name])
    for section in domain.sections(spec):
        validate(section.grammar)  # well formed for llama.cpp
        assert validate(section.grammar).regular  # the fast constrained decoder can walk it
        assert section.grammar.name == f"{name}/{section.name}"
        assert matches(section.grammar, section.reference_code), (section.name, section.reference_code)
        assert section.steps and all(isinstance(s, str) and s for s in section.steps)


@pytest.mark.parametrize(("key", "codes"), list(REFUSED.items()), ids=lambda v: "/".join(v) if isinstance(v, tuple) else "")
def test_grammars_refuse_code_outside_the_section(key, codes):
    name, section_name = key
    domain = get_domain(name)
    section = next(s for s in domain.sections(domain.load(SMALL[name])) if s.name == section_name)
    for code in codes:
        assert not matches(section.grammar, code), code


def test_grammars_admit_only_the_literals_the_steps_mention():
    domain = get_domain("block")
    blocks, pick, _ = domain.sections(domain.load(SMALL["block"]))  # red or blue, pick 2
    assert not matches(blocks.grammar, 'blocks = BlockSearch.run(["yellow"])\n')
    assert not matches(pick.grammar, "picked = blocks.pick(5)\n")
    domain = get_domain("warehouse")
    stations, _, route, _ = domain.sections(domain.load(SMALL["warehouse"]))
    assert not matches(stations.grammar, "stations = StationSearch.run_task([1, 3])\n")
    # each slot takes its own step's literals: "the 2 tasks" is no station to start or end at
    assert not matches(route.grammar, "route = stations.route(start=2, end=0)\n")
    assert language_size(route.grammar) == 1
    # the goal is the one the steps name ("Maximize that score")
    objective = get_domain("block").sections(get_domain("block").load(SMALL["block"]))[-1]
    assert not matches(objective.grammar, "minimize(blocks.total_score(picked))\n")
    # a list holds at most as many names as the step states
    blocks = get_domain("block").sections(get_domain("block").load(SMALL["block"]))[0]
    assert not matches(blocks.grammar, 'blocks = BlockSearch.run(["red", "blue", "red"])\n')


def test_steps_that_state_no_literal_for_a_slot_are_a_domains_bug():
    from tripsmt.planner.domains.base import numbers_of, words_of

    with pytest.raises(ValueError, match="no number is stated"):
        numbers_of(["Look up the distances"])
    with pytest.raises(ValueError, match="is stated in the steps"):
        words_of(("minimize", "maximize"), ["The distance travelled"])


@pytest.mark.parametrize(("name", "sizes"), [
    ("block", {"blocks": 6, "pick": 3, "objective": 1}),  # red or blue: a list of one or two of them
    ("task_allocation", {"times": 1, "assign": 819, "objective": 39}),
    ("tsp", {"distances": 1, "route": 1, "objective": 1}),  # nothing to decide: every section is forced
    ("warehouse", {"stations": 6, "distances": 1, "route": 1, "objective": 1}),  # tasks 1 and 2: the list is the choice
])
def test_how_many_programs_each_section_admits(name, sizes):
    domain = get_domain(name)
    got = {s.name: language_size(s.grammar) for s in domain.sections(domain.load(SMALL[name]))}
    assert got == sizes


def test_grammars_admit_plausible_mistakes_the_checker_must_catch():
    # the grammar is not the reference: a subset of the colours, repeats, a round trip, a
    # shorter task list are all writable - the checker and the cross-check catch them
    domain = get_domain("block")
    blocks, pick, objective = domain.sections(domain.load(SMALL["block"]))
    assert matches(blocks.grammar, 'blocks = BlockSearch.run(["blue"])\n')
    assert matches(pick.grammar, "picked = blocks.pick(2, distinct=False)\n")
    assert matches(blocks.grammar, 'blocks = BlockSearch.run(["red", "red"])\n')
    domain = get_domain("task_allocation")
    _, assign, objective = domain.sections(domain.load(SMALL["task_allocation"]))
    assert matches(objective.grammar, 'finish = Max([work.time("robotA")])\nminimize(finish)\n')
    assert matches(assign.grammar, 'work = times.assign({"taskB": 2})\n')
    domain = get_domain("warehouse")
    stations, *_ = domain.sections(domain.load({**SMALL["warehouse"], "task_id": [2, 3]}))
    assert matches(stations.grammar, "stations = StationSearch.run_task([2])\n")
    assert matches(stations.grammar, "stations = StationSearch.run_task([3, 2])\n")


@pytest.mark.parametrize("name", ["block", "task_allocation", "tsp", "warehouse"])
def test_prompts_render_with_steps_program_so_far_and_retry(name):
    domain = get_domain(name)
    spec = domain.load(SMALL[name])
    sections = domain.sections(spec)
    first = domain.prompt(spec, sections[0], [], None)
    assert first.template == "domains/code"
    assert "Example: a travel plan" in first.text  # the one travel example, as in the paper's zero-shot setting
    assert "(nothing yet)" in first.text and first.text.endswith("```python\n")
    later = domain.prompt(spec, sections[-1], [(s, s.reference_code) for s in sections[:-1]], "NameError: x")
    assert sections[0].reference_code in later.text
    assert all(f"# {step}" in later.text for step in sections[-1].steps)
    assert "did not work: NameError: x" in later.text
    # the fixed part comes first, so a backend can reuse the evaluated prefix between sections
    assert first.text.split("## This scenario")[0] == later.text.split("## This scenario")[0]


def test_the_travel_example_opens_every_domain_prompt():
    """The paper's zero-shot setting: a domain's prompt starts with the one travel example - the
    real travel section code, rendered from prompts/travel/examples.toml."""
    from tripsmt.planner.travel.codegen import examples

    domain = get_domain("tsp")
    spec = domain.load(SMALL["tsp"])
    text = domain.prompt(spec, domain.sections(spec)[0], [], None).text
    assert text.startswith("# Example: a travel plan, written section by section")
    for line in examples()[0][-2].code:  # the accommodations section's code, line by line
        assert line in text

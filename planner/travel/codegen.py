"""The prompt a model writes travel section code from (``prompts/travel/codegen.j2``).

The fixed part comes first and is the same for every request, so a backend with prefix reuse
evaluates it once per process: the instructions, two whole example trips, and "more steps and
their code" - every other kind of step the remaining examples show. The examples are our own
made-up trips in ``prompts/travel/examples.toml``; their steps and code are rendered by the same
section templates as a real request's, so they show exactly the calls the reference code makes.
Then come the request's sections written so far, and the section to write up to its first step:
the section's grammar (:mod:`tripsmt.planner.travel.sections`) holds the later steps as fixed
text, so one completion writes the whole section.
"""

from __future__ import annotations

import re
from functools import lru_cache

from tripsmt.planner.llm.base import Prompt
from tripsmt.planner.prompting import load_toml, render
from tripsmt.planner.spec import TripSpec
from tripsmt.planner.travel.sections import Section, render_section, section_list, spec_view

TEMPLATE = "travel/codegen.j2"
#: where the request's own part of the prompt begins (everything before it is the same every time)
TRIP_HEADING = "=== The trip to plan ==="
#: how many examples are shown whole; the others contribute only the steps these lack
WHOLE_EXAMPLES = 2


@lru_cache(maxsize=1)
def examples() -> tuple[tuple[Section, ...], ...]:
    """The few-shot examples: per example, its sections (steps + reference code, no grammar)."""
    out = []
    for row in load_toml("travel/examples.toml")["example"]:
        spec = TripSpec.from_dict({**row, "budget": row.get("budget", 1)})
        if "budget" not in row:
            spec.budget = None  # an example of a request with no budget: the cheapest trip
        view = spec_view(spec)
        out.append(tuple(render_section(s["slug"], s["name"], view, grammar=False) for s in section_list()))
    return tuple(out)


def _shape(code: str) -> str:
    """A code line with its literals blanked: lines of one shape teach the same thing."""
    return re.sub(r'"[^"]*"|\d+', "_", code)


@lru_cache(maxsize=1)
def more_steps() -> tuple[tuple[str, str], ...]:
    """(step, code) pairs of the other examples whose code has a shape the whole ones lack."""
    whole, rest = examples()[:WHOLE_EXAMPLES], examples()[WHOLE_EXAMPLES:]
    seen = {_shape(c) for example in whole for s in example for c in s.code}
    out = []
    for example in rest:
        for s in example:
            for step, code in zip(s.steps, s.code):
                if _shape(code) not in seen:
                    seen.add(_shape(code))
                    out.append((step, code))
    return tuple(out)


def section_prompt(section: Section, done: list[tuple[Section, list[str]]], retry: str | None = None) -> Prompt:
    """The prompt for ``section``'s code after the sections in ``done`` (section, code lines used)."""
    text = render(TEMPLATE, examples=examples()[:WHOLE_EXAMPLES], more=more_steps(), done=done, section=section,
                  retry=retry)
    return Prompt(template=TEMPLATE, text=text, fixed=text.index(TRIP_HEADING))


def code_lines(text: str) -> list[str]:
    """The code lines of a completion (the step lines the grammar wrote are dropped)."""
    return [ln for ln in text.splitlines() if ln.strip() and not ln.lstrip().startswith("#")]

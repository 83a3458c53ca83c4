"""Rendering the Jinja templates under ``prompts/`` (package data ``tripsmt.prompts``).

One environment for every template: undefined names are errors (a template that names a value
the caller did not pass fails loudly, in tests, not at a user's prompt), blocks do not leave
blank lines, and two filters help write grammars and code as data:

* ``tojson`` (Jinja's own) writes a Python-safe literal for a string or a list of strings;
* ``gbnf_choice`` writes a GBNF alternation of quoted strings: ``"\\"a\\"" | "\\"b\\""``;
* ``gbnf_int_choice`` an alternation of numbers written as code literals (``7900 | 3``);
* ``mentioned(text)`` keeps the names of a vocabulary that ``text`` states (none: an empty
  list, and the grammar then offers no call that takes such a literal), so that a grammar admits
  only the literals a section's steps state; ``lines_with(word)`` the lines of a text that
  contain a word (the step a slot belongs to, so that each slot takes its own step's literals);
  ``numbers`` the numbers a text writes.
"""

from __future__ import annotations

import json
import re
import tomllib
from functools import lru_cache
from typing import Any

import jinja2

from tripsmt.planner.paths import resource_dir


def gbnf_literal(text: str) -> str:
    """``text`` as a GBNF string literal."""
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


def gbnf_choice(options) -> str:
    """A GBNF alternation of the options as quoted (Python/JSON) string literals."""
    options = list(dict.fromkeys(options))
    if not options:
        raise ValueError("a grammar choice needs at least one option")
    return " | ".join(gbnf_literal(json.dumps(o)) for o in options)


def gbnf_int_choice(numbers) -> str:
    """A GBNF alternation of numbers as code literals."""
    numbers = list(dict.fromkeys(numbers))
    if not numbers:
        raise ValueError("a grammar choice of numbers needs at least one number")
    return " | ".join(gbnf_literal(str(n)) for n in numbers)


def mentioned(vocabulary, text: str) -> list[str]:
    """The names of ``vocabulary`` that ``text`` states as whole words, in the vocabulary's
    order (none: an empty list). A name found only inside a longer stated name is not stated
    ("shared room" in "not shared room", "York" in "New York")."""
    spans = {v: [m.span() for m in re.finditer(r"(?<![\w])" + re.escape(v) + r"(?![\w])", text)]
             for v in dict.fromkeys(vocabulary)}
    spans = {v: found for v, found in spans.items() if found}

    def inside_longer(v: str, span: tuple[int, int]) -> bool:
        return any(len(w) > len(v) and a <= span[0] and span[1] <= b for w, found in spans.items() for a, b in found)

    return [v for v, found in spans.items() if any(not inside_longer(v, span) for span in found)]


def lines_with(text: str, word: str) -> str:
    """The lines of ``text`` that contain ``word``."""
    return "\n".join(line for line in text.splitlines() if word in line)


def numbers_in(text: str) -> list[int | float]:
    """The numbers ``text`` writes (``$6,200`` -> 6200, ``2.5`` -> 2.5), in order, without dates."""
    text = re.sub(r"\d{4}-\d{2}-\d{2}", " ", text)
    out: list[int | float] = []
    for m in re.finditer(r"\d[\d,]*(?:\.\d+)?", text):
        raw = m.group().replace(",", "")
        value = float(raw)
        out.append(int(value) if value.is_integer() else value)
    return out


@lru_cache(maxsize=1)
def environment() -> jinja2.Environment:
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(resource_dir("prompts"))),
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
        autoescape=False,
    )
    env.filters["gbnf_choice"] = gbnf_choice
    env.filters["gbnf_int_choice"] = gbnf_int_choice
    env.filters["mentioned"] = mentioned
    env.filters["lines_with"] = lines_with
    env.filters["numbers"] = numbers_in
    env.filters["zip"] = lambda a, b: list(zip(a, b))
    env.policies["json.dumps_kwargs"] = {"ensure_ascii": False}
    return env


def render(template: str, **context: Any) -> str:
    """Render ``prompts/<template>`` with ``context``."""
    return environment().get_template(template).render(**context)


def load_toml(name: str) -> dict[str, Any]:
    """A TOML data file under ``prompts/`` (section lists, few-shot examples)."""
    return tomllib.loads((resource_dir("prompts") / name).read_text(encoding="utf-8"))

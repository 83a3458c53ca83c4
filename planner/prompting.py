"""Rendering the Jinja templates under ``prompts/`` (package data ``tripsmt.prompts``).

One environment for every template: undefined names are errors (a template that names a value
the caller did not pass fails loudly, in tests, not at a user's prompt), blocks do not leave
blank lines, and two filters help write grammars and code as data:

* ``tojson`` (Jinja's own) writes a Python-safe literal for a string or a list of strings;
* ``gbnf_choice`` writes a GBNF alternation of quoted strings: ``"\\"a\\"" | "\\"b\\""``.
"""

from __future__ import annotations

import json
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
    env.policies["json.dumps_kwargs"] = {"ensure_ascii": False}
    return env


def render(template: str, **context: Any) -> str:
    """Render ``prompts/<template>`` with ``context``."""
    return environment().get_template(template).render(**context)


def load_toml(name: str) -> dict[str, Any]:
    """A TOML data file under ``prompts/`` (section lists, few-shot examples)."""
    return tomllib.loads((resource_dir("prompts") / name).read_text(encoding="utf-8"))

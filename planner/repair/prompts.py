"""The repair loop's prompts: Jinja templates and example data under ``prompts/repair/``
(package data of ``tripsmt.prompts``), rendered with undefined names as errors."""

from __future__ import annotations

import json
from functools import cache, lru_cache
from typing import Any

import jinja2
from tripsmt.planner.paths import resource_dir


@lru_cache(maxsize=1)
def _env() -> jinja2.Environment:
    return jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(resource_dir("prompts"))),
        undefined=jinja2.StrictUndefined,
        keep_trailing_newline=True,
        trim_blocks=True,
        lstrip_blocks=True,
        autoescape=False,
    )


def render(name: str, **context: Any) -> str:
    """Render ``prompts/<name>`` (e.g. ``repair/agent.j2``)."""
    return _env().get_template(name).render(**context)


@cache
def examples(name: str) -> Any:
    """The example data ``prompts/<name>`` (JSON)."""
    return json.loads((resource_dir("prompts") / name).read_text(encoding="utf-8"))

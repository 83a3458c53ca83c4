"""The repair loop's prompts: Jinja templates and example data under ``prompts/repair/``
(package data of ``tripsmt.prompts``), rendered with undefined names as errors."""

from __future__ import annotations

import json
from functools import cache
from typing import Any

from tripsmt.planner.paths import resource_dir
from tripsmt.planner.prompting import render  # noqa: F401 - the one environment every prompt renders with


@cache
def examples(name: str) -> Any:
    """The example data ``prompts/<name>`` (JSON)."""
    return json.loads((resource_dir("prompts") / name).read_text(encoding="utf-8"))

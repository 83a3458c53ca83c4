"""``llm`` mode: the model alone writes every field (one line of JSON under a JSON schema).

For comparison with the extractor, reported as it is: no derivation, no repair of the model's
answer beyond checking each value (a value the spec cannot hold is dropped and noted). The
prompt is ``prompts/parse/request_json.j2`` with the examples in
``prompts/parse/json_examples.json``; the schema limits the cities and states to the
database's names and the wishes to the spec's values.
"""

from __future__ import annotations

import json
import time
from functools import lru_cache
from typing import Any

from tripsmt.planner.errors import SpecError
from tripsmt.planner.extract.request import (
    FIELDS,
    SPEC_KEYS,
    Field,
    ParsedRequest,
    RequestIssue,
    coerce,
)
from tripsmt.planner.spec import CUISINES, HOUSE_RULES, ROOM_TYPES, TRANSPORTATION

TEMPLATE = "parse/request_json.j2"


@lru_cache(maxsize=1)
def json_examples() -> list[dict[str, Any]]:
    from tripsmt.planner.paths import resource_dir

    return json.loads((resource_dir("prompts") / "parse" / "json_examples.json").read_text(encoding="utf-8"))


def prompt_text(request: str) -> str:
    from tripsmt.planner.prompting import render

    return render(TEMPLATE, examples=json_examples(), request=request.strip())


def _nullable(schema: dict[str, Any]) -> dict[str, Any]:
    return {"anyOf": [schema, {"type": "null"}]}


def request_schema(cities: list[str], states: list[str]) -> dict[str, Any]:
    """The JSON schema of a request's fields (enums inline: llama.cpp drops an enum behind $ref)."""
    date = {"type": "string", "pattern": r"^20[0-9]{2}-[01][0-9]-[0-3][0-9]$"}
    return {
        "type": "object",
        "properties": {
            "org": _nullable({"type": "string", "enum": cities}),
            "dest": _nullable({"type": "string", "enum": sorted(set(cities) | set(states))}),
            "days": _nullable({"type": "integer", "minimum": 1, "maximum": 30}),
            "visiting_city_number": _nullable({"type": "integer", "minimum": 1, "maximum": 10}),
            "date": _nullable({"type": "array", "items": date, "minItems": 1, "maxItems": 30}),
            "people_number": _nullable({"type": "integer", "minimum": 1, "maximum": 50}),
            "budget": _nullable({"type": "number", "minimum": 0}),
            "local_constraint": {
                "type": "object",
                "properties": {
                    "house rule": _nullable({"type": "string", "enum": list(HOUSE_RULES)}),
                    "cuisine": _nullable({"type": "array", "items": {"type": "string", "enum": list(CUISINES)}}),
                    "room type": _nullable({"type": "string", "enum": list(ROOM_TYPES)}),
                    "transportation": _nullable({"type": "string", "enum": list(TRANSPORTATION)}),
                },
                "required": list(SPEC_KEYS.values()),
            },
        },
        "required": ["org", "dest", "days", "visiting_city_number", "date", "people_number", "budget", "local_constraint"],
    }


def llm_only(text: str, db, backend, *, today=None, max_tokens: int = 320) -> ParsedRequest:
    from tripsmt.planner.extract.derive import Context
    from tripsmt.planner.extract.gazetteer import Gazetteer
    from tripsmt.planner.llm.base import Prompt

    t0 = time.perf_counter()
    if not isinstance(text, str) or not text.strip():
        raise SpecError("the request is empty")
    gaz = Gazetteer.from_db(db)
    ctx = Context(gazetteer=gaz)
    schema = request_schema(sorted(gaz.cities), [s for s in gaz.states if s and s != "None"])
    prompt = Prompt(template=TEMPLATE.removesuffix(".j2"), text=prompt_text(text))
    completion = backend.complete(prompt, json_schema=schema, max_tokens=max_tokens, stop=["\n"])
    problems: list[RequestIssue] = []
    try:
        data = json.loads(completion.text)
    except ValueError:
        data = None
    if not isinstance(data, dict):
        data = {}
        problems.append(RequestIssue("request", f"the model's answer is not a JSON object: {completion.text[:80]!r}",
                                "use --mode extractor or fused"))
    lc = data.get("local_constraint") if isinstance(data.get("local_constraint"), dict) else {}
    raw = {n: data.get(n) for n in FIELDS[:7]}
    raw.update({name: lc.get(key) for name, key in SPEC_KEYS.items()})
    fields: dict[str, Field] = {}
    for name in FIELDS:
        value, note = raw.get(name), None
        try:
            value = coerce(name, value, ctx)
        except SpecError as exc:
            value, note = None, f"the model's {raw.get(name)!r} was dropped: {exc.message}"
        fields[name] = Field(name, value, "model" if value is not None or name not in FIELDS[:7] else None, None, False, note)
    return ParsedRequest(text, fields, "llm", problems, [], time.perf_counter() - t0, context=ctx)

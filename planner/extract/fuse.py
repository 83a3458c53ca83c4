"""``fused`` mode: the extractor first, then the model asked only what the extractor cannot settle.

The questions (which fields, their options, when to ask) are data in
``prompts/parse/questions.toml``; the prompt is ``prompts/parse/choose.j2`` with the field's
few-shot examples from ``prompts/parse/examples.toml``. The model answers through
``Backend.score`` (the log-probability of each option), and its answer is kept only when its
probability reaches the field's threshold for that model in ``prompts/parse/thresholds.toml``
(measured: see that file). Below the threshold the field stays as the extractor left it and
is marked uncertain, so the person settles it. A model with no measured thresholds never
overrides the extractor: the gate is the data, so a stronger model takes a larger share by
adding its measured thresholds, with no code change.
"""

from __future__ import annotations

import math
import os
import re
import time
from dataclasses import replace
from functools import lru_cache
from typing import Any

import tomllib
from tripsmt.planner.errors import SpecError
from tripsmt.planner.extract.request import Field, ParsedRequest, Question

TEMPLATE = "parse/choose.j2"
#: the environment variable naming a user's own thresholds file (same layout as thresholds.toml)
THRESHOLDS_ENV = "TRIPSMT_PARSE_THRESHOLDS"

#: how a note begins that holds the model's answer kept below its threshold (tripsmt parse shows it)
MODEL_SUGGESTS = "the model suggests"


@lru_cache(maxsize=1)
def questions() -> dict[str, dict[str, Any]]:
    from tripsmt.planner.prompting import load_toml

    return load_toml("parse/questions.toml")["fields"]


@lru_cache(maxsize=1)
def examples() -> dict[str, list[dict[str, str]]]:
    from tripsmt.planner.prompting import load_toml

    return load_toml("parse/examples.toml")


def _load_thresholds() -> dict[str, dict[str, float]]:
    from tripsmt.planner.prompting import load_toml

    table = dict(load_toml("parse/thresholds.toml"))
    extra = os.environ.get(THRESHOLDS_ENV)
    if extra:
        from tripsmt.planner.files import read_text

        path = extra
        try:
            user = tomllib.loads(read_text(path, f"${THRESHOLDS_ENV} file", SpecError))
        except tomllib.TOMLDecodeError as exc:
            raise SpecError(f"cannot read ${THRESHOLDS_ENV} file {path}: {exc}",
                            hint="same layout as prompts/parse/thresholds.toml") from None
        for model, fields in user.items():
            table[model] = {**table.get(model, {}), **fields}
    return table


def thresholds_for(model: str | None) -> dict[str, float]:
    """The measured thresholds of ``model`` (by the name its backend reports), else [default]."""
    table = _load_thresholds()
    default = table.get("default", {})
    own = table.get(model or "", None)
    return {**default, **own} if own is not None else dict(default)


def prompt_text(field: str, request: str) -> str:
    from tripsmt.planner.prompting import render

    q = questions()[field]
    return render(TEMPLATE, question=q["question"], options=_static_options(field) or ["a place the request names"],
                  examples=examples().get(field, []), request=request.strip())


def _static_options(field: str) -> list[str] | None:
    opts = questions()[field]["options"]
    return list(opts) if isinstance(opts, list) else None


def _options(field: str, req: ParsedRequest) -> list[str]:
    static = _static_options(field)
    if static is not None:
        return static
    places = list(getattr(req.context, "places", []) or [])
    if field == "org":
        gaz = getattr(req.context, "gazetteer", None)
        places = [p for p in places if gaz is None or gaz.is_city(p)]
    return places


def _should_ask(field: str, req: ParsedRequest) -> bool:
    f = req.fields[field]
    if f.uncertain:
        return True
    topic = questions()[field].get("topic")
    if topic and f.value is None and f.source == "extractor":
        return re.search(topic, req.text.lower()) is not None
    return False


_NAMES: dict[int, tuple[Any, str | None]] = {}


def _model_name(backend) -> str | None:
    """The model's name (ModelInfo.name), asked once per backend object (info() may read the file)."""
    hit = _NAMES.get(id(backend))
    if hit is None or hit[0] is not backend:
        info = getattr(backend, "info", None)
        hit = (backend, info().name if callable(info) else None)
        _NAMES[id(backend)] = hit
    return hit[1]


def _answer_value(field: str, answer: str) -> Any:
    return None if answer == "none" else answer


def fused(text: str, db, backend, *, today=None, thresholds: dict[str, float] | None = None,
          ask_all: bool = False) -> ParsedRequest:
    """Parse with the extractor, then ask the model the open questions (see the module docstring).

    ``thresholds`` overrides the measured table. ``ask_all`` (calibration: ``bench parse
    --calibrate``) asks every question on every request, to measure how often the model is right
    at each confidence; combine it with infinite thresholds so that nothing is changed.
    """
    from tripsmt.planner.extract.extractor import extract
    from tripsmt.planner.llm.base import Prompt

    t0 = time.perf_counter()
    req = extract(text, db, today=today)
    gates = thresholds if thresholds is not None else thresholds_for(_model_name(backend))
    asked: list[Question] = []
    for field in questions():
        if field not in req.fields or not (ask_all or _should_ask(field, req)):
            continue
        options = _options(field, req)
        if len(options) < 2:
            continue
        q0 = time.perf_counter()
        prompt = Prompt(template=TEMPLATE.removesuffix(".j2") + f"/{field}", text=prompt_text(field, text))
        scores = backend.score(prompt, [" " + o for o in options])
        probs = scores.probabilities()
        best = max(range(len(options)), key=probs.__getitem__)
        answer, confidence = options[best], probs[best]
        threshold = float(gates.get(field, math.inf))
        accepted = confidence >= threshold
        current = req.fields[field]
        asked.append(Question(field, options, probs, answer, confidence, threshold, accepted,
                              time.perf_counter() - q0, prompt.template, current.value))
        value = _answer_value(field, answer)
        if accepted:
            note = f"the model's answer ({confidence:.2f} ≥ its measured threshold {threshold:g})"
            if field in ("house_rule",) and isinstance(current.value, list) and value in current.value:
                continue  # the model confirms one of several rules the text states: keep them all
            try:
                req = req.with_value(field, value, source="model", note=note)
            except SpecError:
                continue
            f = req.fields[field]
            req.fields[field] = replace(f, evidence=current.evidence)
        elif value != current.value:
            suggestion = f"{MODEL_SUGGESTS} {answer!r} ({confidence:.2f}, below its threshold {threshold:g})"
            req.fields[field] = Field(current.name, current.value, current.source, current.evidence, current.uncertain,
                                      "; ".join(x for x in (current.note, suggestion) if x), current.derived)
    return replace(req, mode="fused", questions=asked, seconds=time.perf_counter() - t0)

"""Settling a parsed request before planning: ask for what is missing, confirm what is uncertain.

The rules (the CLI's ``tripsmt plan`` follows them; a test drives them with scripted answers):

* a **problem** (a place the database does not have) or a **missing** field is asked for when a
  person is there to answer; under ``yes`` the two fields with a safe default take it, shown in
  the table as "default" with a note: no budget → the cheapest trip, no traveller count → one
  traveller; anything else missing is an error naming the field (never a guess). The extractor's
  own default of one traveller (a request that names no traveller at all) is confirmed the same
  way: by the person, or by ``yes``; with neither it is an error naming the field;
* **uncertain** fields (a default the extractor applied, hedged or conflicting words) are shown
  with the whole parsed request, and the person confirms or edits (``budget 2500``,
  ``travellers = 3``); ``yes`` skips the confirmation;
* without a person (no terminal) nothing is asked: a problem or a missing field is an error;
* a person who answers no to "Plan this trip?", or whose input ends at a question (Ctrl-D), has
  stopped, which is not an error: :class:`~tripsmt.planner.errors.Ended` (exit 7), nothing planned.

Everything a person answers is checked by the request's own coercion (the extractor's readers),
so "two", "$2.5k" and "next Friday" work as they do in a request.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from tripsmt.planner.errors import Ended, SpecError
from tripsmt.planner.extract.request import ASK, CHEAPEST, FIELDS, LABELS, ParsedRequest

#: the defaults ``yes`` may take for a missing field, and the note shown beside them
DEFAULTS = {
    "budget": (CHEAPEST, "no budget was given: planning the cheapest trip"),
    "people_number": (1, "no traveller count was given: planning for one traveller"),
}
#: what a person may type to name a field when editing ("budget 2500", "from = Denver")
FIELD_NAMES = {**{label: name for name, label in LABELS.items()}, **{name: name for name in FIELDS},
               "people": "people_number", "travelers": "people_number", "start": "org", "origin": "org",
               "destination": "dest", "transportation": "transportation", "date": "date", "length": "days"}
#: questions for missing fields (the hint is the request's own ASK text)
QUESTIONS = {
    "org": "Where does the trip start?",
    "dest": "Where do you want to go (a city, or a state for several cities)?",
    "days": "How many days?",
    "visiting_city_number": "How many cities?",
    "date": "When (the first day, or the dates)?",
    "people_number": "How many people travel?",
    "budget": "What is the budget? (leave empty for the cheapest trip)",
}
MAX_TRIES = 3


@dataclass
class Conversation:
    """How settling talks to a person: ``ask(question) -> answer`` (raises EOFError when the
    person is gone) and ``say(renderable)``."""

    ask: Callable[[str], str]
    say: Callable[[object], None]


def settle(request: ParsedRequest, talk: Conversation | None, *, yes: bool = False) -> ParsedRequest:
    """The request with every problem and missing field resolved (see the module docstring)."""
    try:
        return _settle(request, talk, yes=yes)
    except EOFError:
        raise Ended("the input ended at a question: nothing was planned",
                    hint="run again and answer, or pass --yes to take the defaults") from None


def _settle(request: ParsedRequest, talk: Conversation | None, *, yes: bool) -> ParsedRequest:
    for problem in list(request.problems):
        if talk is None:
            raise SpecError(problem.message, hint=problem.hint)
        request = _ask_field(request, problem.field, talk, f"{problem.message}. {QUESTIONS.get(problem.field, '')}")
    for name in request.missing:
        if name in DEFAULTS and yes:
            value, note = DEFAULTS[name]
            request = request.with_value(name, value, source="default", note=note)
            continue
        if talk is None or yes:
            ways = [f"add {ASK[name]}"]
            if talk is None and name in DEFAULTS:
                ways.append(f"pass --yes ({DEFAULTS[name][1].split(': ')[-1]})")
            if talk is None:
                ways.append("run in a terminal to be asked")
            raise SpecError(f"the request does not say {LABELS[name]} ({name})", hint="; or ".join(ways))
        note = request.fields[name].note  # why it is missing ("2021 is outside this database's dates …")
        request = _ask_field(request, name, talk, QUESTIONS[name] + (f" ({note})" if note else ""), hint=ASK[name])
    for name in DEFAULTS:  # a default the extractor took (one traveller when the request names none)
        f = request.fields[name]
        if f.source == "default" and not yes and talk is None:
            raise SpecError(f"the request does not say {LABELS[name]} ({name}): {f.note or 'a default was assumed'}",
                            hint=f"add {ASK[name]}, or pass --yes to accept the default")
    if talk is not None and not yes and request.uncertain:
        request = confirm(request, talk)
    return request


def _ask_field(request: ParsedRequest, name: str, talk: Conversation, question: str, hint: str | None = None) -> ParsedRequest:
    for _ in range(MAX_TRIES):
        answer = talk.ask(question + (f" (e.g. {hint.split('e.g. ')[-1]})" if hint and "e.g." in hint else ""))
        if name == "budget" and answer.strip() == "":
            value, note = DEFAULTS[name]
            return request.with_value(name, value, source="user", note=note)
        try:
            return request.with_value(name, answer, source="user")
        except SpecError as exc:
            talk.say(f"[red]{exc.message}[/]" + (f" [yellow]({exc.hint})[/]" if exc.hint else ""))
    raise SpecError(f"no usable answer for {LABELS[name]} ({name}) after {MAX_TRIES} tries", hint=hint)


def confirm(request: ParsedRequest, talk: Conversation) -> ParsedRequest:
    """Show the parsed request; the person says yes, no, or edits a field (``budget 2500``)."""
    while True:
        talk.say(request)
        answer = talk.ask("Plan this trip? [Y]es / [n]o / edit a field (e.g. 'budget 2500', 'travellers 3')").strip()
        low = answer.lower()
        if low in ("", "y", "yes", "ok", "sure"):
            return request.confirmed()
        if low in ("n", "no", "q", "quit"):
            raise Ended("not planned: you said no", hint="run again with the details you want")
        name, value = parse_edit(answer)
        if name is None:
            talk.say(f"[yellow]say yes, no, or a field and its value; fields: {', '.join(LABELS.values())}[/]")
            continue
        try:
            request = request.with_value(name, value, source="user")
        except SpecError as exc:
            talk.say(f"[red]{exc.message}[/]" + (f" [yellow]({exc.hint})[/]" if exc.hint else ""))


def parse_edit(answer: str) -> tuple[str | None, str]:
    """``"budget 2500"``, ``"travellers = 3"``, ``"room type: private room"`` → (field, value)."""
    text = answer.strip()
    for label in sorted(FIELD_NAMES, key=len, reverse=True):
        low = text.lower()
        if low == label or low.startswith(label + " ") or low.startswith(label + "=") or low.startswith(label + ":"):
            value = text[len(label):].strip().lstrip("=:").strip()
            return FIELD_NAMES[label], value
    return None, text

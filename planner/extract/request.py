"""The parsed request: every spec field with its value, where it came from and the words behind it.

A :class:`ParsedRequest` is what ``parse_request`` returns and what ``tripsmt plan`` shows a user
to confirm. Each :class:`Field` says its ``source``: ``"extractor"`` (found in the text),
``"model"`` (the language model's answer, accepted because its confidence passed the measured
threshold), ``"default"`` (a documented rule: the number of cities from the length, a missing
year) or ``"user"`` (set by the person); ``None`` for a required field the request does not
state. Such a field is **missing**: nothing invents it.
"""

from __future__ import annotations

import datetime as _dt
import re
from dataclasses import dataclass, field, replace
from typing import Any

from rich.console import Group
from rich.table import Table
from rich.text import Text as RichText
from tripsmt.planner.errors import SpecError
from tripsmt.planner.spec import (
    CUISINES,
    HOUSE_RULES,
    ROOM_TYPES,
    TRANSPORTATION,
    LocalConstraint,
    TripSpec,
)

FIELDS = (
    "org", "dest", "days", "visiting_city_number", "date", "people_number", "budget",
    "house_rule", "cuisine", "room_type", "transportation",
)
REQUIRED = FIELDS[:7]
WISHES = FIELDS[7:]
SOURCES = ("extractor", "model", "default", "user")

LABELS = {
    "org": "from", "dest": "to", "days": "days", "visiting_city_number": "cities", "date": "dates",
    "people_number": "travellers", "budget": "budget", "house_rule": "house rule", "cuisine": "cuisine",
    "room_type": "room type", "transportation": "transport",
}
#: how `parse` shows a source ("where it came from")
SOURCE_LABELS = {"extractor": "text", "model": "model", "default": "default", "user": "you", None: "—"}
#: what to tell a person whose request leaves a field out
ASK = {
    "org": "where the trip starts, e.g. 'from Chicago'",
    "dest": "where to go, e.g. 'to Denver' or '2 cities in Texas'",
    "days": "how long, e.g. '3 days'",
    "visiting_city_number": "how many cities, e.g. '2 cities in Texas'",
    "date": "when, e.g. 'March 3-5, 2022'",
    "people_number": "how many travel, e.g. 'for 2 people'",
    "budget": "a budget, e.g. 'budget $1,500'",
}
#: the budget field's value when the person wants no budget: the cheapest trip is planned
CHEAPEST = "cheapest"
#: answers that mean "no budget"
NO_BUDGET_WORDS = ("", "none", "no", "no budget", "cheapest", "the cheapest", "any", "whatever", "-")

#: TravelPlanner's key for each wish
SPEC_KEYS = {"house_rule": "house rule", "cuisine": "cuisine", "room_type": "room type", "transportation": "transportation"}


@dataclass(frozen=True)
class Field:
    name: str
    value: Any = None
    source: str | None = None
    evidence: str | None = None  # the request's own words
    uncertain: bool = False
    note: str | None = None
    derived: bool = False  # worked out from other fields (dates from the start and the length, …)

    @property
    def missing(self) -> bool:
        return self.name in REQUIRED and self.value is None

    def to_dict(self) -> dict[str, Any]:
        return {
            "value": self.value, "source": self.source, "evidence": self.evidence, "uncertain": self.uncertain,
            "note": self.note, "derived": self.derived, "missing": self.missing,
        }


@dataclass(frozen=True)
class RequestIssue:
    """Something in the request the database cannot hold (an unknown city, a state where a city must be)."""

    field: str
    message: str
    hint: str | None = None

    def to_dict(self) -> dict[str, Any]:
        return {"field": self.field, "message": self.message, "hint": self.hint}


@dataclass
class Question:
    """One question put to the model in ``fused`` mode, and what became of its answer."""

    field: str
    options: list[str]
    probabilities: list[float]
    answer: str
    confidence: float
    threshold: float
    accepted: bool
    seconds: float
    template: str
    before: Any = None  # the extractor's value when the question was asked

    def to_dict(self) -> dict[str, Any]:
        return {
            "field": self.field, "options": self.options, "before": self.before,
            "probabilities": [round(p, 4) for p in self.probabilities], "answer": self.answer,
            "confidence": round(self.confidence, 4),
            "threshold": self.threshold if self.threshold != float("inf") else None,  # null: never accepted
            "accepted": self.accepted,
            "seconds": round(self.seconds, 4), "template": self.template,
        }


@dataclass
class ParsedRequest:
    text: str
    fields: dict[str, Field]
    mode: str = "extractor"
    problems: list[RequestIssue] = field(default_factory=list)
    questions: list[Question] = field(default_factory=list)
    seconds: float = 0.0
    context: Any = field(default=None, repr=False, compare=False)
    notes: list[str] = field(default_factory=list)  # said once about the whole request ("no year given: 2022, …")  # extract.derive.Context: re-derivation, validation

    # ------------------------------------------------------------------ views
    @property
    def missing(self) -> list[str]:
        """Required fields the request does not state."""
        return [n for n in REQUIRED if self.fields[n].value is None]

    @property
    def uncertain(self) -> list[str]:
        """Fields to confirm: conflicting or hedged evidence, a default used, a model's answer kept below its threshold."""
        return [n for n in FIELDS if self.fields[n].uncertain]

    def value(self, name: str) -> Any:
        return self.fields[name].value

    # ------------------------------------------------------------------ editing
    def with_value(self, name: str, value: Any, source: str = "user", *, note: str | None = None) -> ParsedRequest:
        """A copy with one field set (checked), and the fields that follow from it re-derived."""
        if name not in FIELDS:
            raise SpecError(f"unknown field {name!r}", hint="one of: " + ", ".join(FIELDS))
        if source not in SOURCES:
            raise SpecError(f"unknown source {source!r}", hint="one of: " + ", ".join(SOURCES))
        value = coerce(name, value, self.context)
        fields = dict(self.fields)
        fields[name] = Field(name, value, source, None if source == "user" else fields[name].evidence, False, note)
        problems = [p for p in self.problems if p.field != name]
        out = replace(self, fields=fields, problems=problems)
        from tripsmt.planner.extract.derive import rederive

        return rederive(out, changed=name)

    def confirmed(self) -> ParsedRequest:
        """A copy in which the person has confirmed every field as shown (nothing uncertain)."""
        return replace(self, fields={n: replace(f, uncertain=False) for n, f in self.fields.items()})

    # ------------------------------------------------------------------ spec
    def to_spec(self) -> TripSpec:
        """The structured spec; :class:`SpecError` names what is missing or unknown."""
        if self.problems:
            p = self.problems[0]
            raise SpecError(p.message, hint=p.hint)
        if self.missing:
            names = ", ".join(f"{LABELS[n]} ({n})" for n in self.missing)
            raise SpecError(
                f"the request does not say: {names}",
                hint="add " + "; ".join(ASK[n] for n in self.missing),
            )
        v = {n: self.fields[n].value for n in FIELDS}
        lc = LocalConstraint(
            house_rule=v["house_rule"], cuisine=list(v["cuisine"]) if v["cuisine"] else None,
            room_type=v["room_type"], transportation=v["transportation"],
        )
        spec = TripSpec(
            org=v["org"], dest=v["dest"], days=int(v["days"]), visiting_city_number=int(v["visiting_city_number"]),
            date=list(v["date"]), people_number=int(v["people_number"]),
            budget=None if v["budget"] == CHEAPEST else float(v["budget"]),
            local_constraint=lc, query=self.text,
        )
        if isinstance(v["house_rule"], list):
            # several house rules: a spec that holds only one says so here, not as "unknown house rule [...]"
            try:
                spec._validate_local()
            except SpecError:
                rules = ", ".join(v["house_rule"])
                raise SpecError(f"the request asks for several house rules ({rules}); this tripsmt's spec holds one",
                                hint=f"keep one, e.g. with_value('house_rule', {v['house_rule'][0]!r})") from None
        return spec

    def spec_dict(self) -> dict[str, Any] | None:
        try:
            return self.to_spec().to_dict()
        except SpecError:
            return None

    def to_dict(self) -> dict[str, Any]:
        return {
            "query": self.text,
            "mode": self.mode,
            "fields": {n: self.fields[n].to_dict() for n in FIELDS},
            "missing": self.missing,
            "uncertain": self.uncertain,
            "problems": [p.to_dict() for p in self.problems],
            "notes": list(self.notes),
            "questions": [q.to_dict() for q in self.questions],
            "spec": self.spec_dict(),
            "seconds": round(self.seconds, 4),
        }

    # ------------------------------------------------------------------ rich
    def __rich__(self) -> Group:
        table = Table(title="parsed request", title_justify="left", expand=False, show_lines=False)
        table.add_column("field", no_wrap=True)
        table.add_column("value", overflow="fold")
        table.add_column("from", no_wrap=True)
        table.add_column("evidence", overflow="fold", style="italic")
        table.add_column("note", overflow="fold", style="dim")
        for name in FIELDS:
            f = self.fields[name]
            shown = show_value(f)
            if f.missing:
                value = RichText("missing", style="bold red")
            elif f.value is None:
                value = RichText("none", style="dim")
            else:
                value = RichText(shown, style="yellow" if f.uncertain else "")
            source = SOURCE_LABELS.get(f.source, f.source or "—")
            if f.uncertain:
                source += " ?"
            table.add_row(LABELS[name], value, source, f'"{f.evidence}"' if f.evidence else "", f.note or "")
        parts: list[Any] = [table]
        for p in self.problems:
            line = RichText.assemble(("problem: ", "bold red"), p.message)
            if p.hint:
                line.append(f" ({p.hint})", style="yellow")
            parts.append(line)
        for note in self.notes:
            parts.append(RichText("note: " + note, style="dim"))
        if self.uncertain:
            parts.append(RichText("to confirm: " + ", ".join(LABELS[n] for n in self.uncertain), style="yellow"))
        if self.missing:
            parts.append(RichText("missing: " + ", ".join(LABELS[n] for n in self.missing), style="red"))
        if self.questions:
            asked = sum(1 for q in self.questions if q.accepted)
            parts.append(RichText(f"model questions: {len(self.questions)} asked, {asked} answers accepted", style="dim"))
        parts.append(RichText(f"{self.mode} mode, {self.seconds * 1000:.1f} ms", style="dim"))
        return Group(*parts)


def show_value(f: Field) -> str:
    v = f.value
    if v is None:
        return ""
    if f.name == "date" and isinstance(v, list):
        return v[0] if len(v) == 1 else f"{v[0]} … {v[-1]} ({len(v)} days)"
    if f.name == "budget":
        if v == CHEAPEST:
            return "none: the cheapest trip"
        return f"${v:,.0f}" if float(v).is_integer() else f"${v:,.2f}"
    if isinstance(v, list):
        return ", ".join(str(x) for x in v)
    return str(v)


# ---------------------------------------------------------------------- coercion
def parse_int(text: str) -> int | None:
    from tripsmt.planner.extract.numbers import parse_int as _parse

    return _parse(text)


#: the largest value of each count field (planner.limits)
_COUNT_MAX = {"days": "MAX_DAYS", "visiting_city_number": "MAX_CITIES", "people_number": "MAX_PEOPLE"}


def _positive_int(name: str, value: Any) -> int:
    """A count a person (or the model) gives: ``3``, ``"3"``, ``"3 days"``, ``"three"``; between 1
    and the field's bound (``"99999999999999999999 days"`` is refused, never read)."""
    from tripsmt.planner import limits

    if isinstance(value, bool):
        raise SpecError(f"{name} must be a whole number, got {value!r}")
    try:
        n = int(str(value).strip()) if not isinstance(value, int) else value
    except ValueError:
        # "2 cities", "four days", "three": the number a person's answer starts with
        m = re.fullmatch(r"\s*([\w-]+)(?:\s+(?:cities|city|days?|people|persons|travell?ers))?\s*", str(value).lower()[:80])
        n = parse_int(m.group(1)) if m else None
        if n is None:
            raise SpecError(f"{name} must be a whole number, got {str(value)[:40]!r}", hint=ASK.get(name)) from None
    if n < 1:
        raise SpecError(f"{name} must be at least 1, got {n}")
    high = getattr(limits, _COUNT_MAX.get(name, "MAX_INDEX"))
    if n > high:
        raise SpecError(f"{name} must be at most {high}, got {str(n)[:30]}")
    return n


def _budget(value: Any) -> float | str:
    if isinstance(value, str) and value.strip().lower() in NO_BUDGET_WORDS:
        return CHEAPEST
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        n = float(value)
    else:
        from tripsmt.planner.extract.money import find_budget
        from tripsmt.planner.extract.text import Text

        s = str(value).strip()
        marked = re.search(r"\$|dollar|usd|bucks|grand", s.lower())
        reading = find_budget(Text(s if marked else f"${s}"))
        if reading.refused:
            raise SpecError(reading.refused, hint="e.g. 1500, $1,500 or 1.5k")
        if reading.value is None:
            raise SpecError(f"budget must be an amount, got {value!r}", hint="e.g. 1500, $1,500 or 1.5k")
        n = reading.value
    if n <= 0:
        raise SpecError(f"budget must be positive, got {value!r}")
    from tripsmt.planner import limits

    if not n <= limits.MAX_BUDGET:  # (also NaN)
        raise SpecError(f"budget must be at most ${limits.MAX_BUDGET:,}, got {str(value)[:30]}")
    return n


def _choice(name: str, value: Any, allowed: tuple[str, ...]) -> Any:
    if value in (None, "", "none", "-"):
        return None
    if name == "house_rule" and isinstance(value, (list, tuple)):
        rules = [_choice(name, v, allowed) for v in value]
        rules = [r for r in dict.fromkeys(rules) if r]
        return rules[0] if len(rules) == 1 else (rules or None)
    if name == "house_rule" and isinstance(value, str) and "," in value:
        return _choice(name, [v.strip() for v in value.split(",")], allowed)
    if value not in allowed:
        raise SpecError(f"unknown {LABELS[name]} {value!r}", hint="one of: " + ", ".join(allowed))
    return value


def _cuisine(value: Any) -> list[str] | None:
    if value in (None, "", "none", []):
        return None
    items = value if isinstance(value, (list, tuple)) else [v.strip() for v in str(value).split(",")]
    out = []
    for item in items:
        match = next((c for c in CUISINES if c.lower() == str(item).lower()), None)
        if match is None:
            raise SpecError(f"unknown cuisine {item!r}", hint="one of: " + ", ".join(CUISINES))
        if match not in out:
            out.append(match)
    return out


def _dates(value: Any, context: Any = None) -> list[str]:
    if isinstance(value, str) and not re.fullmatch(r"\s*\d{4}-\d{2}-\d{2}\s*", value):
        return _dates_in_words(value, context)
    items = value if isinstance(value, (list, tuple)) else [value]
    out = []
    for d in items:
        try:
            out.append(_dt.date.fromisoformat(str(d)).isoformat())
        except ValueError:
            raise SpecError(f"date {d!r} is not an ISO date (YYYY-MM-DD)") from None
    if not out:
        raise SpecError("date must list at least one day")
    return out


def _dates_in_words(value: str, context: Any) -> list[str]:
    """A person's answer in words ("March 10 2022", "March 3-5, 2022"): the start, and the end
    when it is given, read as the extractor reads a request."""
    from tripsmt.planner.extract.dates import DateContext, find_dates
    from tripsmt.planner.extract.text import Text

    ctx = getattr(context, "dates", None) or DateContext(_dt.date.today())
    reading = find_dates(Text(value), ctx)
    if reading is None:
        raise SpecError(f"could not read {value.strip()!r} as a date",
                        hint="e.g. 'March 10, 2022', 'March 10-12, 2022' or 2022-03-10")
    end = reading.end or reading.start
    return [(reading.start + _dt.timedelta(days=i)).isoformat() for i in range((end - reading.start).days + 1)]


def coerce(name: str, value: Any, context: Any = None) -> Any:
    """Check and normalise a value a person (or the model) gives for a field."""
    if name in ("org", "dest"):
        if value is None:
            return None
        if name == "dest" and isinstance(value, (list, tuple)):
            return [coerce("org", v, context) for v in value]
        gaz = getattr(context, "gazetteer", None)
        text = str(value).strip()
        if gaz is None:
            return text
        places = gaz.lookup(text)
        kinds = ("city",) if name == "org" else ("city", "state")
        hit = next((p for p in places if p.kind in kinds), None)
        if hit is None:
            suggestions = gaz.suggest(text, "city" if name == "org" else None)
            raise SpecError(
                f"{text!r} is not a {'city' if name == 'org' else 'city or state'} in this database ({name})",
                hint=("did you mean " + " or ".join(repr(s) for s in suggestions) + "?") if suggestions
                else "list them with `tripsmt db search cities`",
            )
        return hit.name
    if name == "people_number" and isinstance(value, str) and parse_int(value.strip()) is None:
        # words, as a request would put them: "two of us", "me and my wife", "a family of four"
        from tripsmt.planner.extract.people import find_people
        from tripsmt.planner.extract.text import Text

        reading = find_people(Text(value))
        if reading.value is not None and not reading.default:
            return reading.value
    if name in ("days", "visiting_city_number", "people_number"):
        return None if value is None else _positive_int(name, value)
    if name == "budget":
        return None if value is None else _budget(value)
    if name == "date":
        return None if value is None else _dates(value, context)
    if name == "house_rule":
        return _choice(name, value, HOUSE_RULES)
    if name == "room_type":
        return _choice(name, value, ROOM_TYPES)
    if name == "transportation":
        return _choice(name, value, TRANSPORTATION)
    if name == "cuisine":
        return _cuisine(value)
    raise SpecError(f"unknown field {name!r}")

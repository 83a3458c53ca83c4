"""What follows from what the request states: the dates from a start and a length, the length
from a span, the number of cities from the destination or TravelPlanner's convention, a
per-person budget times the travellers. Re-run after a person sets a field (``with_value``), so
that "days = 5" re-derives the dates, never overriding what the text or the person stated.
"""

from __future__ import annotations

import datetime as _dt
from dataclasses import dataclass, field, replace
from typing import Any

from tripsmt.planner.extract.request import Field, ParsedRequest

#: TravelPlanner's convention for the number of cities when a state is the destination (3, 5, 7 days);
#: a 2-day trip has room for one city only. Other lengths (4, 6, 8+ days) have no convention: asked.
CITY_CONVENTION = {2: 1, 3: 1, 5: 2, 7: 3}


def convention_cities(days: int) -> int | None:
    return CITY_CONVENTION.get(days)


@dataclass
class Context:
    """What derivation and validation need beyond the fields themselves."""

    gazetteer: Any = None  # extract.gazetteer.Gazetteer
    dates: Any = None  # extract.dates.DateContext
    start: _dt.date | None = None  # the start date the request gives
    end: _dt.date | None = None  # and the end, when it gives a span
    date_source: str = "extractor"  # "default" when the year came from the year rule
    date_evidence: str | None = None
    date_note: str | None = None
    date_uncertain: bool = False
    date_blocked: str | None = None  # the dates the request gives cannot be used (a year the database lacks)
    budget_per: tuple[str, float] | None = None  # ("person", 600.0) for "$600 each"
    budget_evidence: str | None = None
    budget_doubt: str | None = None  # why the per-unit amount itself is asked ("flights are $129 each": the budget?)
    dest_kind: str | None = None  # "city" | "state": how the extractor read a name that is both
    topics: dict[str, bool] = field(default_factory=dict)  # the request talks about a wish (for model questions)
    places: list[str] = field(default_factory=list)  # every place the request names (options for model questions)


def dest_kind(dest: str, ctx: Context, days: Any = None) -> str | None:
    """Whether a destination name is a city or a state here."""
    if ctx.dest_kind:
        return ctx.dest_kind
    gaz = ctx.gazetteer
    if gaz is None:
        return None
    city, state = gaz.is_city(dest), gaz.is_state(dest)
    if city and state:  # "New York", "Washington": a state on multi-city trips
        return "state" if days is not None and int(days) >= 5 else "city"
    return "state" if state else "city" if city else None


def _settable(f: Field) -> bool:
    """A field derivation may (re)write: missing, derived or a default, never stated or set by a person."""
    return f.value is None or f.derived or f.source == "default"


def _expand(start: _dt.date, days: int) -> list[str]:
    return [(start + _dt.timedelta(days=i)).isoformat() for i in range(days)]


def derive(fields: dict[str, Field], ctx: Context) -> dict[str, Field]:
    f = dict(fields)
    # ---- days <-> dates
    days = f["days"]
    if ctx.start is not None and ctx.end is not None:
        span_days = (ctx.end - ctx.start).days + 1
        if days.value is None:
            f["days"] = Field("days", span_days, "extractor", ctx.date_evidence, False,
                              f"from the dates ({span_days} days)", derived=True)
        elif days.value != span_days and days.source != "user":
            note = f"the request says {days.value} days but its dates span {span_days}"
            f["days"] = replace(days, uncertain=True, note=note)
            ctx.date_uncertain = True
            ctx.date_note = "; ".join(x for x in (ctx.date_note, note) if x)
        if f["date"].source != "user" and ctx.date_blocked:
            f["date"] = Field("date", None, None, ctx.date_evidence, False, ctx.date_blocked)
        elif f["date"].source != "user":
            f["date"] = Field("date", _expand(ctx.start, span_days), ctx.date_source, ctx.date_evidence,
                              ctx.date_uncertain, ctx.date_note)
    elif ctx.start is not None and f["date"].source != "user":
        n = f["days"].value
        if ctx.date_blocked:
            f["date"] = Field("date", None, None, ctx.date_evidence, False, ctx.date_blocked)
        elif n is not None:
            f["date"] = Field("date", _expand(ctx.start, int(n)), ctx.date_source, ctx.date_evidence,
                              ctx.date_uncertain or f["days"].uncertain,
                              "; ".join(x for x in (ctx.date_note, f"{ctx.start.isoformat()} and {n} days") if x),
                              derived=True)
        else:
            f["date"] = Field("date", None, None, ctx.date_evidence, False,
                              f"starts {ctx.start.isoformat()}; the length is missing")
    # ---- number of cities
    vcn = f["visiting_city_number"]
    if _settable(vcn):
        dest = f["dest"].value
        is_state = isinstance(dest, str) and dest_kind(dest, ctx, f["days"].value) == "state"
        if isinstance(dest, list):
            f["visiting_city_number"] = Field("visiting_city_number", len(dest), "extractor", f["dest"].evidence,
                                              f["dest"].uncertain, "one per destination city", derived=True)
        elif isinstance(dest, str) and not is_state:
            f["visiting_city_number"] = Field("visiting_city_number", 1, "extractor", f["dest"].evidence,
                                              f["dest"].uncertain and f["dest"].source != "user"
                                              and "city and a state" in (f["dest"].note or ""), "the destination is a city",
                                              derived=True)
        elif dest is None and f["dest"].source != "user":
            # no destination yet ("somewhere warm"): one place, to confirm with the destination
            f["visiting_city_number"] = Field("visiting_city_number", 1, "default", None, True,
                                              "no destination yet: one place assumed", derived=True)
        elif f["days"].value is not None and (n := convention_cities(int(f["days"].value))) is not None:
            why = ("a 2-day trip has room for one city" if int(f["days"].value) == 2 else
                   f"TravelPlanner's convention for {f['days'].value} days is {n} {'city' if n == 1 else 'cities'}")
            f["visiting_city_number"] = Field("visiting_city_number", n, "default", None, True, f"not stated; {why}")
        elif f["days"].value is not None:
            f["visiting_city_number"] = Field("visiting_city_number", None, None, None, False,
                                              f"not stated, and a {f['days'].value}-day trip has no usual number of cities")
        else:
            f["visiting_city_number"] = Field("visiting_city_number", None, None, None, False,
                                              "not stated, and the length is missing")
    # ---- per-person / per-day / per-night budget (or both: "100 pp per day")
    if ctx.budget_per is not None and _settable(f["budget"]):
        f["budget"] = _per_budget(f, ctx)
    return f


#: what a per-unit amount is multiplied by: the field, how to count from it, and the name of what is missing
_PER = {"person": ("people_number", 0, "traveller count"), "day": ("days", 0, "length"), "night": ("days", -1, "length"),
        "couple": ("people_number", 0, "traveller count")}


def _per_budget(f: dict[str, Field], ctx: Context) -> Field:
    """ "$600 each" × travellers, "$300 a day" × days, "$150 a night" × nights (asked: the room alone, or
    everything?), "100 pp per day" × travellers × days."""
    per, amount = ctx.budget_per
    total, uncertain, parts = amount, False, []
    for unit in per.split("-"):
        name, shift, what = _PER[unit]
        n = f[name].value
        if n is None:
            return Field("budget", None, None, ctx.budget_evidence, False,
                         f"${amount:,.0f} per {per.replace('-', ' per ')}; the {what} is missing")
        count = int(n) + shift
        if unit == "couple":  # "$700 per couple": times half the travellers, confirmed
            if count % 2:
                return Field("budget", None, None, ctx.budget_evidence, False,
                             f"${amount:,.0f} per couple, and {count} travellers are no whole number of couples")
            count //= 2
        total *= count
        uncertain = uncertain or f[name].uncertain or unit in ("night", "couple")
        parts.append(f"{count} {'night' if unit == 'night' else unit}{'s' if count != 1 else ''}")
    note = f"${amount:,.0f} per {per.replace('-', ' per ')} × " + " × ".join(parts)
    if ctx.budget_doubt:
        uncertain, note = True, f"{ctx.budget_doubt}; {note}"
    if "night" in per:
        note += " (a nightly amount: for the room alone, or for everything?)"
    return Field("budget", total, "extractor", ctx.budget_evidence, uncertain, note, derived=True)


def rederive(req: ParsedRequest, changed: str) -> ParsedRequest:
    ctx: Context | None = req.context
    if ctx is None:
        ctx = Context()
    else:
        ctx = replace(ctx)
    fields = dict(req.fields)
    if changed == "date" and fields["date"].value:
        d = [_dt.date.fromisoformat(x) for x in fields["date"].value]
        ctx.start, ctx.end = d[0], (d[-1] if len(d) > 1 else None)
        if len(d) == 1:
            # a start date alone: the dates follow from the length
            fields["date"] = Field("date", None)
        ctx.date_source, ctx.date_evidence, ctx.date_note, ctx.date_uncertain = "user", None, None, False
        ctx.date_blocked = None
        if len(d) > 1 and fields["days"].source != "user":
            fields["days"] = Field("days", None)
    if changed == "days" and fields["date"].source == "user" and ctx.end is not None:
        ctx.end = None  # the person's new length wins over a span they gave earlier
    if changed == "dest":
        ctx.dest_kind = None
        fields["visiting_city_number"] = (fields["visiting_city_number"] if not _settable(fields["visiting_city_number"])
                                          else Field("visiting_city_number", None))
    out = derive(fields, ctx)
    if changed == "date" and out["date"].value is not None and out["date"].source != "user":
        out["date"] = replace(out["date"], source="user")
    return replace(req, fields=out, context=ctx)

"""The grounded extractor: every field from the request's own words and the database.

No language model: regular expressions over the text (``dates``, ``money``, ``people``,
``wishes``), the database's names (``gazetteer``, ``places``) and the derivations in ``derive``.
It runs in milliseconds, says where each value came from, and leaves out what the request does
not state.
"""

from __future__ import annotations

import datetime as _dt
import time

from tripsmt.planner.errors import SpecError
from tripsmt.planner.extract.dates import DateContext, find_dates, find_length
from tripsmt.planner.extract.derive import Context, derive
from tripsmt.planner.extract.gazetteer import Gazetteer, Mention
from tripsmt.planner.extract.money import find_amounts, find_budget
from tripsmt.planner.extract.people import find_people
from tripsmt.planner.extract.places import (
    CityCount,
    assign_roles,
    drop_qualifiers,
    drop_quoted,
    drop_taken_back,
    find_city_count,
    force_kinds,
    unknown_places,
)
from tripsmt.planner.extract.request import FIELDS, Field, ParsedRequest, RequestIssue
from tripsmt.planner.extract.text import Span, Text
from tripsmt.planner.extract.wishes import (
    Wish,
    cuisines,
    house_rules,
    room_type,
    transportation,
    trigger_spans,
)
from tripsmt.planner.extract.audit import audit

EXAMPLE = 'e.g. "3 days from Chicago to Denver, March 3-5 2022, 2 people, budget $1,500"'
_ROLE_WORDS = {"first place named", "place named", "->", "… to", "… cities", "the other place named", "for …"}


def _date_context(db, today: _dt.date | None) -> DateContext:
    cached = getattr(db, "_extract_dates", None)
    if cached is None:
        cached = DateContext.from_db(db, today)
        db._extract_dates = cached
    return DateContext(today or _dt.date.today(), cached.coverage)


def _evidence(t: Text, m: Mention) -> str:
    """The place with the cue words before it ("leaving from Reno")."""
    if m.cue and m.cue not in _ROLE_WORDS and t.norm.find(m.cue, m.end, m.end + 60) >= 0 and \
            t.norm.rfind(m.cue, max(0, m.start - 60), m.start) < 0:
        return t.quote(m.start, t.norm.find(m.cue, m.end) + len(m.cue))  # "Dothan is where we live"
    if m.cue and m.cue not in _ROLE_WORDS:
        lo = max(0, m.start - 60)
        idx = t.norm[lo:m.start].rfind(m.cue)
        if idx >= 0:
            return t.quote(lo + idx, m.end)
    return t.quote(m.start, m.end)


def _one_city_inside(state: Mention, mentions: list[Mention], org: Mention | None, count) -> Mention | None:
    """The one city a request names in the state it goes to, when no count of cities above one is stated."""
    if "state" not in state.kinds or state.kind == "city" or (count is not None and count.value != 1):
        return None
    name = state.of_kind("state").name
    inside = [m for m in mentions if m.role in (None, "dest") and not m.undecided and m.kind != "state" and m.name != name
              and (c := m.of_kind("city")) is not None and c.state == name and (org is None or m.name != org.name)]
    return inside[0] if len({m.name for m in inside}) == 1 else None


def _place_note(m: Mention) -> str | None:
    notes = []
    if m.fuzzy:
        notes.append(f"read {m.surface!r} as {m.name}")
    city = m.of_kind("city")
    if m.qualifier and city is not None and city.state and city.state != m.qualifier:
        notes.append(f"this database's {city.name} is in {city.state}, not {m.qualifier}")
    return "; ".join(notes) or None


def _decide_kind(t: Text, m: Mention, count: CityCount | None, days: int | None) -> tuple[str, str | None]:
    """City or state for a destination, with a note when the wording does not settle it."""
    if m.kind:
        return m.kind, None
    kinds = m.kinds
    if len(kinds) == 1:
        return next(iter(kinds)), None
    if m.cue in ("cities in", "cities of", "city in", "state of", "… cities", "cities across", "cities around",
                 "cities within"):
        return "state", None
    if count is not None and count.value:
        return ("state", None) if count.value > 1 else ("city", None)
    if days is not None and days < 5:
        return "city", None  # a short trip "to New York" is to the city
    return "city", f"{m.name} is a city and a state: read as the city"


def _wish_field(name: str, t: Text, w: Wish) -> Field:
    return Field(name, w.value, "extractor", t.quote_span(w.span) if (w.value and w.span) else None, w.uncertain,
                 "; ".join(dict.fromkeys(w.notes)) or None)


def extract(text: str, db, *, today: _dt.date | None = None) -> ParsedRequest:
    """Parse a request with the extractor alone."""
    t0 = time.perf_counter()
    if not isinstance(text, str) or not text.strip():
        raise SpecError("the request is empty", hint=EXAMPLE)
    # "On Wed, Mar 9, 2022, Tom wrote:", "Re: Moab" above quoted mail, the ">" of its lines: no part of the request
    t = Text(text).without_mail_marks()
    gaz = Gazetteer.from_db(db)
    ctx = Context(gazetteer=gaz, dates=_date_context(db, today))
    fields: dict[str, Field] = {n: Field(n) for n in FIELDS}
    problems: list[RequestIssue] = []

    # ---------------------------------------------------------------- length, dates
    # a reply above quoted old mail: the new message's length and dates overrule the old plan's
    fresh = t.masked(t.quoted) if t.quoted else t
    length, length_notes, length_refused = find_length(fresh)
    if length is None and fresh is not t:
        length, length_notes, length_refused = find_length(t)
    if length_refused:  # "-3 days": asked, never read as 3 days
        problems.append(RequestIssue("days", length_refused, "say how many days, e.g. '3 days'"))
    if length is not None:
        fields["days"] = Field("days", length.days, "extractor", t.quote_span(length.span), length.uncertain, length.note)
    elif length_notes:
        fields["days"] = Field("days", None, None, None, False, "; ".join(length_notes))
    amounts = find_amounts(t)
    notes: list[str] = []
    dates = find_dates(fresh.masked([a.span for a in amounts]), ctx.dates)  # a number beside a money word is no date
    if dates is None and fresh is not t:
        dates = find_dates(t.masked([a.span for a in amounts]), ctx.dates)
    if dates is not None:
        ctx.start, ctx.end = dates.start, dates.end
        ctx.date_source = "default" if dates.year_default else "extractor"
        ctx.date_evidence = t.quote_span(dates.span)
        ctx.date_note = "; ".join(dates.notes) or None
        ctx.date_uncertain = dates.uncertain
        if dates.outside is not None:
            years = ctx.dates.years
            ctx.date_blocked = (f"{dates.outside} is outside this database's dates "
                                f"({years[0] if len(years) == 1 else f'{years[0]}-{years[-1]}'}): which dates?")
        elif dates.year_default and not dates.uncertain:
            notes.append(dates.notes[-1] if dates.notes else "no year given")

    # ---------------------------------------------------------------- places
    mentions = gaz.find(t)
    name_spans = [Span(m.start, m.end) for m in mentions]
    mentions = drop_qualifiers(t, mentions)
    force_kinds(t, mentions)
    assign_roles(t, mentions)
    mentions = drop_quoted(t, drop_taken_back(t, mentions))
    ctx.places = list(dict.fromkeys(m.name for m in mentions))
    count = find_city_count(t, gaz)
    days = fields["days"].value or (dates.days if dates is not None else None)
    orgs = [m for m in mentions if m.role == "org" and not m.undecided]
    homes = [m for m in mentions if m.role == "home" and not m.undecided and "city" in m.kinds and m.kind != "state"]
    if not orgs and homes and not unknown_places(t, mentions, gaz, {"org"}):
        # where they are from, when nothing else says where the trip starts ("three friends from Boston to Miami")
        homes[0].role = "org"
        orgs = homes[:1]
    org = next((m for m in orgs if "city" in m.kinds and m.kind != "state"), None)
    if org is not None:
        note = _place_note(org)
        rivals = [m for m in orgs if m.name != org.name and "city" in m.kinds and not m.cue.startswith(("back", "return", "home"))
                  and m.cue not in ("the other place named",)]
        if rivals:  # two places the words give as the start: which one?
            org.guess = True
            note = "; ".join(x for x in (note, "the request also starts from " + ", ".join(repr(m.surface) for m in rivals))
                             if x)
        if org.guess:
            note = "; ".join(x for x in (note, f"{org.surface!r} is the only other city named: read as where the trip "
                                               "starts") if x)
        fields["org"] = Field("org", org.of_kind("city").name, "extractor", _evidence(t, org),
                              (org.fuzzy and not org.slip) or org.guess or org.elsewhere, note)
    elif orgs:
        m = orgs[0]
        problems.append(RequestIssue("org", f"{m.surface!r} is a state; a trip starts from a city",
                                hint=f"which city in {m.name}? e.g. " + ", ".join(gaz.cities_in(m.name)[:3])))
        fields["org"] = Field("org", None, None, _evidence(t, m), False, f"{m.surface!r} is a state, not a city")
    dests = [m for m in mentions if m.role == "dest" and not m.undecided
             and (org is None or m.name != org.name or m.kinds != {"city"})]
    dests = [m for m in dests if org is None or m.start != org.start]
    if org is not None:
        dests = [m for m in dests if not (m.name == org.name and "state" not in m.kinds)]
    if dests:
        by_name: dict[str, Mention] = {}
        for m in dests:
            by_name.setdefault(m.name, m)
        distinct = list(by_name.values())
        states = [m for m in distinct if "state" in m.kinds and m.kind != "city"]
        chosen = states[0] if states and (len(distinct) > 1 or "city" not in states[0].kinds) else distinct[0]
        inside = _one_city_inside(chosen, mentions, org, count)
        if inside is not None:  # "Hawaii? ... Honolulu", "Michigan, Detroit specifically": the city named in the state
            chosen = inside
        kind, note = _decide_kind(t, chosen, count, days)
        ctx.dest_kind = kind
        place = chosen.of_kind(kind) or chosen.places[0]
        notes = [x for x in (_place_note(chosen), note) if x]
        uncertain = (chosen.fuzzy and not chosen.slip) or bool(note) or chosen.elsewhere or chosen.guess
        if chosen.guess and chosen.cue == "maybe":
            notes.append(f"'maybe {chosen.surface}': is {chosen.name} the destination?")
        if inside is not None and count is None:
            uncertain = True
            notes.append(f"{inside.surface!r} is the one city named in {inside.of_kind('city').state}: "
                         "read as the destination, not a tour of the state")
        if chosen.cue == "place named" and org is None:
            # the only place named, and no word says it is where the trip goes ("Portland. March 3-5. 2 people"):
            # the destination, or where they start? asked
            uncertain = True
            notes.append(f"no word says {chosen.surface!r} is where the trip goes")
        elif chosen.cue == "place named" and org is not None and org.guess:
            # no word says which place is which: both are read in the order written, and both asked
            uncertain = True
            notes.append("no word says which place is the destination: read in the order written")
        others = [m for m in distinct if m is not chosen and not (kind == "state" and gaz.cities.get(m.name) == place.name)]
        if kind == "city" and others and all("city" in m.kinds for m in others):
            names = [place.name] + [m.of_kind("city").name for m in others]
            fields["dest"] = Field("dest", names, "extractor", "; ".join(_evidence(t, m) for m in [chosen, *others]),
                                   True, "several destination cities: planned as a fixed list")
            ctx.dest_kind = "list"
        else:
            if others:
                notes.append("also names " + ", ".join(m.surface for m in others))
            if kind == "state" and count is not None and count.value == 1:
                notes.append(f"a one-city trip needs a city: which city in {place.name}?")
                uncertain = True
            fields["dest"] = Field("dest", place.name, "extractor", _evidence(t, chosen), uncertain,
                                   "; ".join(notes) or None)
    # a city named that no reading placed in the trip ("thinking San Diego, Palm Springs too"): part of it?
    placed = {x for x in (fields["org"].value, fields["dest"].value) if isinstance(x, str)} | set(
        fields["dest"].value if isinstance(fields["dest"].value, list) else [])
    stray = [m for m in mentions if m.role is None and not m.undecided and m.name not in placed and "city" in m.kinds
             and m.kind != "state" and not (ctx.dest_kind == "state" and gaz.cities.get(m.name) == fields["dest"].value)]
    if stray and fields["dest"].value is not None and not fields["dest"].uncertain:
        f = fields["dest"]
        fields["dest"] = Field(f.name, f.value, f.source, f.evidence, True, "; ".join(
            x for x in (f.note, "the request also names " + ", ".join(repr(m.surface) for m in stray) +
                        ": is it part of the trip?") if x))
    undecided = [m for m in mentions if m.undecided]
    if undecided:
        # "haven't decided between Los Angeles and San Diego": the field the choice is for is asked
        role = next((m.role for m in undecided if m.role in ("org", "dest")), None)
        if role is None or fields[role].value is not None:
            role = "org" if fields["dest"].value is not None and fields["org"].value is None else "dest"
        if fields[role].value is None:
            names = " and ".join(dict.fromkeys(m.name for m in undecided))
            fields[role] = Field(role, None, None, "; ".join(_evidence(t, m) for m in undecided), False,
                                 f"not decided yet between {names}")
    for role in ("org", "dest"):
        if fields[role].value is None and not any(p.field == role for p in problems) and not (
                undecided and "decided" in (fields[role].note or "")):
            unknown = unknown_places(t, mentions, gaz, {role})
            if unknown:
                u = unknown[0]
                hint = ("did you mean " + " or ".join(repr(s) for s in u.suggestions) + "?") if u.suggestions \
                    else "list the database's cities with `tripsmt db search cities`"
                what = "city" if role == "org" else "city or state"
                problems.append(RequestIssue(role, f"{u.surface!r} is not a {what} in this database ({role})", hint))
                fields[role] = Field(role, None, None, t.quote(u.start, u.end), False, f"{u.surface!r} is not in this database")
    if count is not None and count.value is not None:
        conflict = ctx.dest_kind == "city" and count.value > 1
        note = f"{count.value} cities, but the destination {fields['dest'].value} is one city" if conflict else count.note
        fields["visiting_city_number"] = Field("visiting_city_number", count.value, "extractor",
                                               t.quote(count.start, count.end), count.uncertain or conflict, note)

    # ---------------------------------------------------------------- people, budget
    # a number another reader used (a day, a date, a length, a city count, an amount) is no traveller count
    numbers_used = [x for x in (length.span if length else None, dates.span if dates else None) if x is not None]
    numbers_used += (length.spans if length else []) + [a.span for a in amounts]
    numbers_used += [Span(count.start, count.end)] if count is not None and count.value is not None else []
    people = find_people(t, places=name_spans, taken=numbers_used)
    fields["people_number"] = Field("people_number", people.value,
                                    ("default" if people.default else "extractor") if people.value else None,
                                    t.quote_span(people.span) if people.span else None, people.uncertain, people.note)
    taken = ([length.span] if length else []) + (dates.spans if dates else [])  # each date's own words, not between
    taken += people.spans + ([Span(count.start, count.end)] if count is not None else [])
    budget = find_budget(t, taken)
    if budget.refused:  # "-$500", "$1e308": asked, never read as $500 or $1
        problems.append(RequestIssue("budget", budget.refused, "say the budget as an amount, e.g. $1,500"))
    if budget.per is not None and budget.amount is not None:
        ctx.budget_per = (budget.per, budget.amount)
        ctx.budget_evidence = t.quote_span(budget.span)
        ctx.budget_doubt = budget.note if budget.uncertain else None
    else:
        fields["budget"] = Field("budget", budget.value, "extractor" if budget.value else None,
                                 t.quote_span(budget.span) if budget.span else None, budget.uncertain, budget.note)

    # ---------------------------------------------------------------- wishes
    wishes: dict[str, Wish] = {}
    for name, fn in (("house_rule", house_rules), ("cuisine", cuisines), ("room_type", room_type),
                     ("transportation", transportation)):
        w = fn(t)
        wishes[name] = w
        fields[name] = _wish_field(name, t, w)
        ctx.topics[name] = w.topic

    fields = derive(fields, ctx)

    # ---------------------------------------------------------------- what no reading used
    used = taken + [a.span for a in amounts] + ([budget.span] if budget.span else []) + budget.past
    used += [sp for w in wishes.values() for sp in (w.spans or ([w.span] if w.span else []))]
    if length is not None:
        used += length.spans or [length.span]
    name_spans += [Span(u.start, u.end) for u in unknown_places(t, mentions, gaz, {"org", "dest"})]
    fields = audit(t, fields, used, names=name_spans, wish_words=trigger_spans(t))
    if count is not None and count.value is None:
        f = fields["visiting_city_number"]
        fields["visiting_city_number"] = Field(f.name, f.value, f.source, t.quote(count.start, count.end), True,
                                               "; ".join(x for x in (count.note, f.note) if x))
    return ParsedRequest(text, fields, "extractor", problems, [], time.perf_counter() - t0, context=ctx, notes=notes)

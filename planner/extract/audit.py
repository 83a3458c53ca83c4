"""What the readers did not account for: words in the request that look as if they bear on a field
but that no reading used. Each such word flags its field (uncertain, with a note quoting it), so the
person is asked rather than the field being read wrong in silence.

The readers say which stretches of the request they used (their evidence spans). Then:

* a **number** no reading used ("… and 2 more", "1200 or so") flags the field its neighbours
  name (a money word → budget; people words → travellers; days or nights → days; a month → dates;
  cities → the number of cities); a bare number flags the budget when it is large, else the count;
* a **month** or a **weekday** outside the dates read flags the dates, and so does a weekday that
  is not the weekday of the date it names ("Tuesday 16 March" in 2022);
* a **capitalised or city-like word** in a place's slot ("to Burlington") that is no place read
  flags that place's role;
* a **negation, or a word that forbids, near a wish word** that no wish reading used flags that
  wish ("pets are a no for the landlord");
* a **relation word** no traveller reading counted flags the count (``people``).

Then **contrary evidence** (``contrary``): a reading is confident only when no second cue in the request
speaks against it. A wish for one mode of transport beside someone's wish for the other, flights only beside
driving for one leg ("fly there, drive back"), or a wish only asked ("Do I want to fly?"); a count whose own words hold the writer beside "I won't be going"; "just me" beside a count
of more; "we're 19"; a companion beside "me" read as one; a child brought along and not counted; a group word
after the travellers it may restate ("me and my wife, honeymoon"); an amount per day that is also per person;
a per-person budget whose count is asked; a place read from words a correction takes back with another place
after it, or places changed more than once among three or more; an animal read as the pets rule with no word
that it travels or is owned; a shared room said only to be acceptable ("np", "is fine") or shared by the
travellers among themselves ("they'll share one room"); a destination read from "in X" alone beside an origin
that is only the other city left.

The word lists are the readers' own tables, and the contrary cues are ``tables/contrary.toml``; this module
adds only how a stray word or a second cue maps to a field.
"""

from __future__ import annotations

import datetime as _dt
import re
from dataclasses import replace

from tripsmt.planner.extract.dates import MONTHS
from tripsmt.planner.extract.lexicon import table
from tripsmt.planner.extract.people import PETS
from tripsmt.planner.extract.request import Field
from tripsmt.planner.extract.text import Span, Text

_NUMBER = re.compile(r"(?<![\w/.:$-])(?:\d+(?:[.,]\d+)*(?!\d)(?:k\b|(?P<ord>st|nd|rd|th)\b|(?![a-z]))|(?:two|three|four|five|six|"
                     r"seven|eight|nine|ten|eleven|twelve|twenty|thirty|forty|fifty|hundred|thousand|a dozen)\b)(?![/:]\d)")
#: ages ("kids are 1 and 4", "I'm 16", "(ages 10 and 12)", "5-year-old") and restatements ("four (4)"): no field
_AGE_N = r"(?:\d{1,2}|one|two|three|four|five|six|seven|eight|nine|ten|eleven|twelve|thirteen|fourteen|fifteen|sixteen|" \
         r"seventeen|eighteen|nineteen)"
#: an ordinal after a possessive is an age or an anniversary ("it's Dan's 30th", "my parents' 40th", "our 25th"), not
#: after "it's"/"that's" ("it's 30th march"), nor before "of" ("my 30th of March")
_OCCASION = re.compile(r"(?:(?<!\bit)(?<!\bthat)(?<!\bwhat)(?<!\bthere)(?<!\bhere)(?<!\blet)'s|s'|\b(?:my|our|her|his|their|your))"
                       r"\s+(?P<n>\d{1,3}(?:st|nd|rd|th))\b(?!\s+of\b)")
_AGES = re.compile(rf"\b(?:is|are|r|aged?|ages|turned|turning|she's|he's|they're|shes|hes|theyre|who's|who are|who is|"
                   rf"i'm|im|i am)\s+(?:(?:all|now|both|only|just)\s+)?(?:aged\s+)?"
                   rf"{_AGE_N}(?:\s*(?:,|and|&|or|-|to)\s*{_AGE_N})*\b\+?"
                   rf"|\(\s*(?:all|both)\s+{_AGE_N}(?:\s*(?:-|to|and|or)\s*{_AGE_N})?\s*\)"
                   r"|\b\d{1,2}(?:\s*(?:,|and|&)\s*\d{1,2})*\s*(?:-\s*)?"
                   rf"(?:yo\b|y/o|years?[\s-]+old|year-olds?)|\b{_AGE_N}-year-olds?\b|\(\s*\d{1,2}(?:\s*,\s*\d{1,2})*\s*\)|\bunder\s+(?:the age of\s+)?"
                   r"(?:10|ten)\b")
#: a number that is an age, a time, a rating or a street: no field of the spec
_NO_FIELD_AFTER = re.compile(r"^\s*(?:-\s*)?(?:yo\b|y/o|years?(?:[\s-]+old)?|yrs?\b|year-old|months?[\s-]old|month-old|"
                             r"am\b|pm\b|o'?clock|stars?\b|-star|%|percent|bedrooms?|beds?|baths?|bathrooms?|mins?\b|minutes?|"
                             r"hours?|hrs?\b|miles?|mi\b|km|feet|ft\b|floors?|th floor|generations?|times\b|x\b|"
                             r"of them\b|of those\b|lol|ish\b)")
_NO_FIELD_BEFORE = re.compile(r"(?:\b(?:aged?|ages|turned|turning|route|highway|interstate|i-|room|flight|no\.|number|"
                              r"is|are|she's|he's|they're|who's|at|by|under|over|top|around the)\s*|#)$")
#: "trip 2 atlanta", "i need 2 go": "2" written for "to" in a chat message
_TWO_FOR_TO = re.compile(r"\b(?:trip|going|go|goin|headed|heading|fly|flying|drive|driving|need|needs|want|wanna|have|"
                         r"has|got|back|way|road|come|coming|move|get|like|love|due|plan|planning)\s+2\s+[a-z]")
_MONEY_NEAR = re.compile(r"\$|\b(?:dollars?|bucks|usd|budget|spend|grand|k)\b")
_PEOPLE_NEAR = re.compile(r"\b(?:people|persons?|ppl|pax|adults?|kids?|children|of us|travell?ers?|guests|friends|"
                          r"others|more)\b")
_DAYS_NEAR = re.compile(r"\b(?:days?|nights?|weeks?)\b")
_CITIES_NEAR = re.compile(r"\b(?:cities|city|stops|places)\b")
#: words of time around a number that may make it a year ("next year (2023)", "in 2023", "March 2023")
_YEAR_WORDS = re.compile(r"\b(?:years?|yr|in|by|until|till|since|next|this|spring|summer|fall|autumn|winter|"
                         + "|".join(sorted(MONTHS, key=len, reverse=True)) + r")\b")
_MONTH = re.compile(r"\b(" + "|".join(sorted((m for m in MONTHS if m != "may"), key=len, reverse=True)) + r")\b\.?")
_WEEKDAY = re.compile(r"\b(mon|tues?|wed|thurs?|fri|sat|sun)(?:day|nesday|rsday|urday)?\b")
_WEEKDAY_NAMES = {"mon": 0, "tue": 1, "tues": 1, "wed": 2, "thu": 3, "thur": 3, "thurs": 3, "fri": 4, "sat": 5, "sun": 6}
#: a name in a place's slot: a capitalised word after a cue, or before "to"
_SLOT_NAME = re.compile(r"\b(?:from|to|visit|visiting|in|leaving|out of|heading to|towards|via|through|then)\s+((?:[A-Z][a-z'.-]+)(?:\s+[A-Z][a-z'.-]+){0,2})")
_NOT_NAMES = frozenset({"I", "March", "April", "May", "June", "July", "August", "September", "October", "November",
                        "December", "January", "February", "Monday", "Tuesday", "Wednesday", "Thursday", "Friday",
                        "Saturday", "Sunday", "The", "A", "My", "Our", "We", "Me", "Us", "It", "This", "That",
                        "Mar", "Apr", "Jun", "Jul", "Aug", "Sep", "Sept", "Oct", "Nov", "Dec", "Jan", "Feb", "Thanks",
                        "Please", "Airbnb", "Italian", "Chinese", "Mexican", "Indian", "French", "American",
                        "Mediterranean", "Easter", "Christmas", "Thanksgiving", "Spring", "Summer", "Total", "Budget",
                        "Dates", "Route", "Travelers", "Travellers", "People", "Origin", "Destination", "Each", "Both",
                        "Mom", "Dad", "Just", "Then", "Also", "Any", "All", "No", "Yes", "One", "Two", "Three",
                        # weekdays as people shorten them, and the writer with a verb ("Tues 3/8", "I've always wanted")
                        "Mon", "Tue", "Tues", "Wed", "Weds", "Thu", "Thur", "Thurs", "Fri", "Sat", "Sun", "I've", "I'm",
                        "I'd", "I'll", "We've", "We're", "We'd", "We'll"})


def _free(span: Span, used: list[Span]) -> bool:
    return not any(span.overlaps(u) for u in used)


#: a day of a month as a stray number says it ("15", "15th")
_DAY_NUMBER = re.compile(r"(?:[12]?\d|3[01])(?:st|nd|rd|th)?")


def _flag(fields: dict[str, Field], name: str, note: str) -> None:
    f = fields[name]
    if f.value is None and not f.uncertain and name in ("org", "dest", "days", "visiting_city_number", "date",
                                                        "people_number", "budget"):
        # already missing: the person is asked anyway; keep the words as a note
        fields[name] = replace(f, note="; ".join(x for x in (f.note, note) if x))
        return
    fields[name] = replace(f, uncertain=True, note="; ".join(x for x in (f.note, note) if x))


def _number_field(t: Text, m: re.Match, fields: dict[str, Field]) -> str | None:
    s = t.norm
    before, after = s[max(0, m.start() - 20):m.start()], s[m.end():m.end() + 20]
    if _NO_FIELD_AFTER.match(after) or _NO_FIELD_BEFORE.search(before):
        return None
    near = re.sub(r"^[a-z]+", "", before[-8:]) if re.match(r"[a-z]{2}", before[-9:]) else before[-8:]  # not "(yor)k"
    if _MONEY_NEAR.search(near) or _MONEY_NEAR.match(after.lstrip()[:8]) or m.group(0).endswith("k"):
        return "budget"
    if _PEOPLE_NEAR.match(after.lstrip()[:14]) or re.search(r"\b(?:me|us)\s*(?:\+|and|plus)\s*$", before):
        return "people_number"
    if _DAYS_NEAR.match(after.lstrip()[:8]):
        return "days"
    if _CITIES_NEAR.match(after.lstrip()[:8]):
        return "visiting_city_number"
    if _MONTH.search(before[-10:]) or _MONTH.match(after.lstrip()[:10]) or m.group("ord"):
        return "date"
    word = m.group(0).replace(",", "")
    if "." in word:
        return "budget"  # "2.5 if it's nice": an amount in thousands
    value = float(word[:-1]) * 1000 if word.endswith("k") else float(word) if re.fullmatch(r"[\d.]+", word) else None
    if value is not None and value >= 100:
        return "date" if re.fullmatch(r"(?:19|20)\d\d", word) else "budget"
    if value is not None and value > 31:
        return None
    return "people_number"


def audit(t: Text, fields: dict[str, Field], used: list[Span], *, names: list[Span],
          wish_words: dict[str, list[Span]]) -> dict[str, Field]:
    """``fields`` with every field flagged that a stray word bears on (see the module docstring).

    ``used``: every span a reading used; ``names``: the places found (matched or reported unknown);
    ``wish_words``: for each wish, the trigger words the request holds (used or not)."""
    out = dict(fields)
    taken_back = [Span(*c.before) for c in t.corrections]
    ages = [Span(m.start(), m.end()) for m in _AGES.finditer(t.norm)]
    ages += [Span(m.end() - 3, m.end() - 2) for m in _TWO_FOR_TO.finditer(t.norm)]  # "2" for "to": no number
    ages += [Span(m.start("n"), m.end("n")) for m in _OCCASION.finditer(t.norm)]  # "Dan's 30th": an age, no date
    restated = [Span(m.start(), m.end()) for m in re.finditer(r"\b[a-z]+\s*\(\s*\d+\s*\)", t.norm)]
    dates = out["date"].value
    first = _dt.date.fromisoformat(dates[0]) if dates else None
    last = _dt.date.fromisoformat(dates[-1]) if dates else None
    # ---- numbers
    for m in _NUMBER.finditer(t.norm):
        span = Span(m.start(), m.end())
        if not all(_free(span, x) for x in (used, taken_back, names, ages, restated)):
            continue
        name = _number_field(t, m, out)
        if name == "date" and first is not None:
            word = m.group(0)
            n = int(re.match(r"\d+", word).group(0)) if word[:1].isdigit() else None
            # (no month has a day 0: "the 0th" is a stray number)
            if n is not None and (n == first.year or (m.group("ord") and 0 < n and first <= first.replace(day=min(n, 28)) <= last)
                                  or (m.group("ord") and first.day <= n <= last.day)):
                continue  # "in March 2022, the 14th to the 16th", "back by the 16th": the dates read say so
        if name is not None:
            said = t.quote(m.start(), m.end())
            _flag(out, name, f"the request also says {said!r}")
            days = out["days"]
            if name == "date" and out["date"].uncertain and days.derived and days.value is not None \
                    and not days.uncertain and _DAY_NUMBER.fullmatch(said):
                # a length counted from dates asked for a stray day beside them is asked with them ("Tues 15th,
                # Weds 16th and Thurs 17th" read as 16-17: the 15th may be a day of the trip)
                _flag(out, "days", "counted from the dates, which are asked")
    # ---- months and weekdays
    months = {first.month, last.month} if first else set()
    for m in _MONTH.finditer(t.norm):
        span = Span(m.start(), m.end())
        if _free(span, used) and _free(span, taken_back) and MONTHS[m.group(1)] not in months:
            _flag(out, "date", f"the request also names {t.quote(m.start(), m.end())!r}")
            break
    if first:
        for m in _WEEKDAY.finditer(t.norm):
            after = t.norm[m.end():m.end() + 24]
            day = re.match(r",?\s*(?:the\s+)?(?:(?:[a-z]+)\.?\s+)?(\d{1,2})(?:st|nd|rd|th)?\b", after)
            want = _WEEKDAY_NAMES.get(m.group(1))
            if want is None or day is None:
                continue
            d = int(day.group(1))
            for cand in (first, last):
                if cand.day == d and cand.weekday() != want:
                    _flag(out, "date", f"{t.quote(m.start(), m.end() + day.end())!r}: {cand:%B} {d} is a {cand:%A}")
                    break
    # ---- places: a capitalised name in a place's slot that no place reading took
    if not t.all_lower and not t.shouting:
        for m in _SLOT_NAME.finditer(t.raw):
            span = Span(m.start(1), m.end(1))
            word = m.group(1).split()[0].rstrip(".").replace("\u2019", "'")  # "in March." is a month
            if word in _NOT_NAMES or not _free(span, names) or not _free(span, used) or not _free(span, taken_back):
                continue
            cue = t.norm[m.start():m.start(1)].strip()
            role = "org" if cue in ("from", "leaving", "out of") else "dest"
            _flag(out, role, f"{m.group(1)!r} is not a place this database has")
        # "to Denver and Burlington": a name joined to a place read, that is no place here
        for sp in names:
            m = re.match(r"\s*(?:,|and|&|or|then|,\s*then|,\s*and)\s+([A-Z][a-z'.-]+(?:\s+[A-Z][a-z'.-]+)?)", t.raw[sp.end:])
            if m and m.group(1).split()[0] not in _NOT_NAMES:
                span = Span(sp.end + m.start(1), sp.end + m.end(1))
                if _free(span, names) and _free(span, used):
                    _flag(out, "dest", f"{m.group(1)!r} is not a place this database has")
    # ---- wish words with a negation nobody read: after a wish read as wanted ("pets are a no"), or a
    # forbidding word and a negation around one read as no wish
    from tripsmt.planner.extract.wishes import NEGATOR_RX, RESTRICTIVE

    for name, spans in wish_words.items():
        if out[name].uncertain:
            continue
        for sp in spans:
            a, b = t.clause_of(sp.start)
            if out[name].value is not None:
                if str(out[name].value).startswith(("no ", "not ")):
                    continue  # a refusal was read: a negation beside it is its own
                tail = re.split(r"[,;.!?]|\b(?:and|but|or|so)\b", t.norm[sp.end:min(b, sp.end + 30)])[0]
                tail = " ".join(tail.split()[:3])
                odd = NEGATOR_RX.search(tail) and not re.search(r"\b(?:no problem|not a problem|not an issue|no issue|"
                                                                 r"don't mind|not mind|no exceptions?)\b", tail) \
                    and not (name == "room_type" and _CONTRAST_AFTER.match(t.norm[sp.end:b]))
            else:
                head = t.norm[max(a, sp.start - 40):sp.start]
                odd = RESTRICTIVE.search(head) and NEGATOR_RX.search(head)
            if not odd and name != "transportation" and out[name].value is not None and not _free(sp, used) \
                    and not t.norm.startswith("shar", sp.start):
                # a negation further back in its clause than the reading looks ("we are not planning on bringing
                # our dog"), that is no double negation ("doesn't prohibit dogs", "no 'no pets' places"), no
                # restriction turned round ("not subject to visitor restrictions") and no idiom ("can't wait")
                lo = max(a, sp.start - 60, *(m.end() for m in re.finditer(r",|\b(?:and|but|or|so|because|since|bc)\b",
                                                                          t.norm[:sp.start])))
                head = _IDIOMS.sub(" ", t.norm[lo:sp.start])
                odd = (len(NEGATOR_RX.findall(head)) == 1 and not RESTRICTIVE.search(t.norm[lo:sp.end + 20])
                       and not re.search(r"\b(?:don't mind|do not mind|no problem|fine with|ok with|okay with)\b", head))
                at = [n.start() for n in NEGATOR_RX.finditer(t.norm, lo, sp.start)]
                if odd and at and (not _free(Span(at[-1], at[-1] + 1), used) or any(
                        at[-1] < w.start and w.end <= sp.start for w in spans)):
                    odd = False  # the negation is another reading's ("won't fly with the cat", "not a dorm"), or
                    # another wish word's of this field ("don't need a whole place, just private rooms")
            if odd:
                _flag(out, name, f"{t.quote(max(a, sp.start - 30), min(b, sp.end + 30))!r}: is this a wish or not?")
                break
    # ---- a transport word no reading used ("we'll fly up", "we'd drive"): is it a wish?
    from tripsmt.planner.extract.wishes import _neutral

    if out["transportation"].value is None and not out["transportation"].uncertain:
        for sp in wish_words.get("transportation", []):
            if not _neutral(t, sp.start, sp.end) and _free(sp, names) and not re.search(
                    r"\b(?:flight|flights) (?:dates?|times?|prices?|costs?)\b|\b(?:drive|driving) (?:time|distance)\b",
                    t.norm[sp.start:sp.end + 12]):
                _flag(out, "transportation", f"{t.quote(sp.start, sp.end)!r}: is this a wish about how to travel?")
                break
    # ---- a budget that is a year beside words of time ("Next year (2023)", "in 2023"): which is it?
    b = out["budget"]
    if b.value is not None and not b.uncertain and 2015 <= b.value <= 2035 and b.evidence and re.fullmatch(
            r"\(?\s*(?:19|20)\d\d\s*\)?", b.evidence.strip()):
        for m in re.finditer(r"\b" + str(int(b.value)) + r"\b", t.norm):
            if _YEAR_WORDS.search(t.norm[max(0, m.start() - 20):m.end() + 20]):
                _flag(out, "budget", f"{t.quote(m.start(), m.end())!r} may be a year, not the budget")
                break
    # ---- "party" beside no parties rule ("it's a birthday party"): is it one?
    if "parties" not in (out["house_rule"].value or []) and not out["house_rule"].uncertain:
        for m in re.finditer(r"\b(?:part(?:y|ies)|bachelor(?:ette)?|celebrat\w+)\b", t.norm):
            if not re.match(r"\s+of\b", t.norm[m.end():]) and _free(Span(m.start(), m.end()), used):
                _flag(out, "house_rule", f"{t.quote(m.start(), m.end())!r}: must the place allow parties?")
                break
    return contrary(t, out, used, names=names, wish_words=wish_words)


# ---------------------------------------------------------------- contrary evidence
# A reading is confident only when nothing else in the request speaks against it. Each rule below names the
# second cue that makes a reading a question; the reading itself is kept (the person confirms it).

_CUES = table("contrary")["cues"]
#: the second cues (tables/contrary.toml): the writer out of the trip, alone, "we're 19", the writer and someone,
#: a child brought along, the writer in a count's words, per-day and per-person words, a wish for a mode
_WRITER_OUT, _ALONE, _WE_ARE_N, _WRITER_AND, _CHILD_ALONG, _FIRST_PERSON, _PER_DAY, _PER_HEAD, _WISH_VERB, _LEG = (
    re.compile(_CUES[k]) for k in ("writer_out", "alone", "we_are_n", "writer_and", "child_along", "first_person",
                                   "per_day", "per_head", "wish_verb", "leg"))


def _mode(t: Text, sp: Span) -> str:
    from tripsmt.planner.extract.wishes import FLIGHT

    return "flight" if re.fullmatch(FLIGHT, t.norm[sp.start:sp.end]) else "drive"


def _in_question(t: Text, pos: int) -> bool:
    a, b = t.sentence_of(pos)
    return t.norm[a:b].rstrip().endswith("?")


def _contrary_transport(t: Text, out: dict[str, Field], wish_words: dict[str, list[Span]]) -> None:
    from tripsmt.planner.extract.wishes import _negated, _neutral

    f = out["transportation"]
    if f.value is None or f.uncertain:
        return
    refused = str(f.value).startswith(("no ", "not "))
    mode = "flight" if "flight" in str(f.value) else "drive"
    for sp in wish_words.get("transportation", []):
        if _neutral(t, sp.start, sp.end):
            continue
        other, negated = _mode(t, sp) != mode, _negated(t, sp.start, sp.end)
        question = _in_question(t, sp.start)
        if question and not other and not refused:
            _flag(out, "transportation", f"{t.quote_span(sp)!r} is asked as a question, not said as a wish")
            return
        # flights only beside driving said for a leg ("fly there, drive back"), or someone's wish for the other mode
        if other and not negated and not refused and ((f.value == "flight" and _LEG.match(t.norm[sp.end:sp.end + 30]))
                                                      or _WISH_VERB.search(t.before(sp.start, 4))):
            _flag(out, "transportation", f"{t.quote_span(sp)!r} speaks against {_shown(f)}: which is the wish?")
            return


def _shown(f: Field) -> str:
    return repr(f.evidence) if f.evidence else repr(str(f.value))


def _contrary_people(t: Text, out: dict[str, Field]) -> None:
    f = out["people_number"]
    if f.value is None or f.uncertain:
        return
    s = t.norm
    m = _WRITER_OUT.search(s)
    if m and f.evidence and _FIRST_PERSON.search(f.evidence.lower()):
        _flag(out, "people_number", f"{t.quote(m.start(), m.end())!r}: is the writer one of the {f.value}?")
        return
    m = _ALONE.search(s)
    if m and f.value != 1:
        _flag(out, "people_number", f"{t.quote(m.start(), m.end())!r} says one traveller, {_shown(f)} says {f.value}")
        return
    m = _group_restated(f)
    if m:
        _flag(out, "people_number", f"{m.group(1)!r}: the travellers named before it, or more of them?")
        return
    m = _WE_ARE_N.search(s)
    if m and f.evidence and m.group(1) in f.evidence and int(m.group(1)) >= 10:
        _flag(out, "people_number", f"{t.quote(m.start(), m.end())!r}: the number of travellers, or an age?")
        return
    m = _WRITER_AND.search(s)
    who = (m.group("who") or m.group("who2")) if m else ""
    if m and f.value == 1 and (who not in PETS or m.group("noun")) and not (
            f.note and re.search(rf"\b{re.escape(who)}\b", f.note.lower())):  # "husband and I is in the past": accounted for
        _flag(out, "people_number", f"{t.quote(m.start(), m.end())!r} names someone beside the writer: is it 2?")
        return
    for m in _CHILD_ALONG.finditer(s):
        if not (f.evidence and t.quote(m.start(), m.end()) in f.evidence):
            _flag(out, "people_number", f"{t.quote(m.start(), m.end())!r} travels too: is the child counted?")
            return


def _group_restated(f: Field) -> re.Match | None:
    """A group word after the travellers it may restate ("Me and my wife, honeymoon", "my wife and i, a couple"):
    the count read adds it to them."""
    ev = (f.evidence or "").lower()
    first = _FIRST_PERSON.search(ev)
    if first is None:
        return None
    groups = sorted(table("people")["groups"], key=len, reverse=True)
    rx = re.compile(r"[,;!.(-]\s*(?:[a-z]+\s+){0,3}?(" + "|".join(re.escape(g) for g in groups) + r")\b")
    return rx.search(ev, first.end())


def _contrary_budget(t: Text, out: dict[str, Field]) -> None:
    b = out["budget"]
    if b.value is None or b.uncertain or not b.note:
        return
    if "persons" in b.note and out["people_number"].uncertain:
        _flag(out, "budget", "an amount per person, and the number of travellers is asked")
        return
    at = t.raw.find(b.evidence) if b.evidence else -1
    if at < 0:
        return
    a, z = t.clause_of(at)
    near = t.norm[at:max(z, at + len(b.evidence) + 25)][:len(b.evidence) + 25]
    near = t.norm[max(a, at - 12):at] + " " + near
    if ("per day" in b.note or "per night" in b.note) and "per person" in b.note:
        return  # both multipliers applied
    if "per day" in b.note or "per night" in b.note:
        other = _PER_HEAD.search(near)
    elif "per person" in b.note:
        other = _PER_DAY.search(near)
    else:
        return
    if other:
        _flag(out, "budget", f"{t.quote(at, at + len(b.evidence))!r} is also {other.group(0)!r}: what is the total?")


_ANIMAL_RULE, _OWN, _LEFT_HOME, _ACCEPTABLE, _ACCEPTABLE_BEFORE, _SHARE_AMONG, _IDIOMS, _CONTRAST_AFTER = (
    re.compile(_CUES[k]) for k in ("animal_rule", "own", "left_home", "acceptable", "acceptable_before", "share_among",
                                   "idioms", "contrast_after"))


def _contrary_wishes(t: Text, out: dict[str, Field], used: list[Span], wish_words: dict[str, list[Span]]) -> None:
    """An animal read as the pets rule with no word that it travels or that the place must allow it
    ("burgers and dogs"); a room type said only to be acceptable ("shared room np"); one room the travellers
    share among themselves ("they'll share one room")."""
    from tripsmt.planner.extract.wishes import _ANIMAL_TRAVELS, _NEGATION_ELSEWHERE, ANIMALS

    s = t.norm
    h = out["house_rule"]
    if h.value is not None and not h.uncertain and "pets" in (h.value if isinstance(h.value, list) else [h.value]):
        animals = [sp for sp in wish_words.get("house_rule", []) if not _free(sp, used)
                   and re.fullmatch(ANIMALS, s[sp.start:sp.end])]
        words = [sp for sp in wish_words.get("house_rule", []) if not _free(sp, used) and re.match(r"pet", s[sp.start:])]
        def travels(sp: Span) -> bool:
            a, b = t.clause_of(sp.start)
            return not _LEFT_HOME.search(s, a, b) and bool(
                _ANIMAL_TRAVELS.search(s, a, b) or _ANIMAL_RULE.search(s, a, b) or _OWN.search(s[a:sp.start])
                or _NEGATION_ELSEWHERE.search(s, max(a, sp.start - 40), sp.start))  # "we can't leave the cat"

        if animals and not words and not any(travels(sp) for sp in animals):
            sp = animals[0]
            _flag(out, "house_rule", f"{t.quote_span(sp)!r}: an animal that travels with you (the place must allow pets)?")
    r = out["room_type"]
    if r.value == "shared room" and not r.uncertain:  # "private room is fine": the least they accept, read as asked
        for sp in wish_words.get("room_type", []):
            if not _free(sp, used) and (_ACCEPTABLE.match(s[sp.end:sp.end + 30])
                                        or _ACCEPTABLE_BEFORE.search(s[max(0, sp.start - 20):sp.start])):
                _flag(out, "room_type", f"{t.quote(sp.start, min(len(s), sp.end + 12))!r}: a room that would do, "
                                        "or the only kind you want?")
                break
    r = out["room_type"]
    if r.value == "shared room" and not r.uncertain and (m := _SHARE_AMONG.search(s)):  # "they'll share one room"
        _flag(out, "room_type", f"{t.quote(m.start(), m.end())!r}: with strangers (a shared room), or only with each other?")


def _contrary_roles(t: Text, out: dict[str, Field]) -> None:
    """A destination read from "in X" alone ("rancher in cheyenne") while the origin is only the other city
    left: "in" says where someone is as often as where the trip goes."""
    d, o = out["dest"], out["org"]
    if d.value is None or d.uncertain or not o.uncertain or not d.evidence:
        return
    if "only other city" in (o.note or "") and re.match(r"in\s", d.evidence.lower()):
        _flag(out, "dest", f"{d.evidence!r} may say where you are, not where the trip goes")


def _contrary_places(t: Text, out: dict[str, Field], names: list[Span]) -> None:
    """Places changed more than once, or a place read from a correction with another place named after it
    ("Actually, make it Austin. Hmm, no - San Antonio"): the last word on the places is not sure."""
    regions = [Span(c.before[0], c.after[1]) for c in t.corrections]
    if not regions:
        return
    spans: dict[str, Span] = {}
    for role in ("org", "dest"):
        f = out[role]
        at = t.raw.find(f.evidence) if isinstance(f.value, str) and f.evidence and not f.uncertain else -1
        if at >= 0:
            spans[role] = Span(at, at + len(f.evidence))
    # more than once, and among more places than the two roles (not "Salt Lake to Boise, I mean Boise to Salt Lake")
    named = {t.norm[sp.start:sp.end] for sp in names if any(sp.overlaps(r) for r in regions)}
    several = len(regions) >= 2 and len(named) >= 3
    for role, sp in spans.items():
        corrected = any(sp.overlaps(Span(*c.after)) for c in t.corrections)
        later = [n for n in names if n.start >= sp.end and not any(n.overlaps(o) for o in spans.values())]
        if (several and any(sp.overlaps(r) for r in regions)) or (corrected and later):
            _flag(out, role, "the request changes its mind about the places: which is meant?")
    if several and not any(out[r].uncertain for r in spans):
        for role in spans:
            _flag(out, role, "the request changes its mind about the places more than once: which is meant?")


def contrary(t: Text, fields: dict[str, Field], used: list[Span], *, names: list[Span],
             wish_words: dict[str, list[Span]]) -> dict[str, Field]:
    """``fields`` with every reading flagged that a second cue in the request speaks against."""
    out = dict(fields)
    _contrary_transport(t, out, wish_words)
    _contrary_people(t, out)
    _contrary_budget(t, out)
    _contrary_places(t, out, names)
    _contrary_wishes(t, out, used, wish_words)
    _contrary_roles(t, out)
    return out

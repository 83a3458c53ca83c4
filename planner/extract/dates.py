"""Dates, spans and trip lengths in a request.

Spans: "March 3rd to 7th, 2022", "Mar 3-7", "March 30 - April 1", "from the 8th to the 10th of
March", "8-10 March 2022", "3/22/2022-3/24/2022", "2022-03-07 to 2022-03-09", "14.03.2022 -
16.03.2022", "in March: the 6th to the 8th". Single dates: "starting March 3", "the fifth of
March 2022", "2 June 2026", "3/11/22", "next Friday". Lengths: "5-day", "five days", "a week",
"week-long", "4 nights" (read as 5 days, marked uncertain).

**The year rule** (a date without a year): when the database has dated flights, the year that
puts the date inside (or nearest to) their date range; otherwise the first such date on or after
``today``. Either way the date is marked as a default and uncertain.

**Day and month order** of "4/2/2026": month first (American) unless that cannot be (a part
over 12), or only the other order gives a span of a month or less, or only the other order lies
in the database's flight dates. Dotted dates ("14.03.2022") are day first. A guess is uncertain.
"""

from __future__ import annotations

import datetime as _dt
import re
from dataclasses import dataclass, field

from tripsmt.planner import limits
from tripsmt.planner.extract.numbers import NUMBER, ORDINAL, parse_int, parse_ordinal
from tripsmt.planner.extract.text import Span, Text

MONTHS = {
    "january": 1, "jan": 1, "february": 2, "feb": 2, "march": 3, "mar": 3, "april": 4, "apr": 4, "may": 5,
    "june": 6, "jun": 6, "july": 7, "jul": 7, "august": 8, "aug": 8, "september": 9, "sept": 9, "sep": 9,
    "october": 10, "oct": 10, "november": 11, "nov": 11, "december": 12, "dec": 12,
}
WEEKDAYS = {d: i for i, d in enumerate(["monday", "tuesday", "wednesday", "thursday", "friday", "saturday", "sunday"])}

_M = "|".join(sorted(MONTHS, key=len, reverse=True))
_CONN = r"\s*(?:-|to|through|thru|till|until|and|&)\s*"
_Y = r"(?:,?\s*(?P<{0}>(?:19|20)\d{{2}}|'\d{{2}})(?!\d))"
_WD = r"(?:(?:mon|tues|wed|thurs|fri|sat|sun)[a-z]*,?\s+)?"
#: words after a number that make it something other than a day of the month
_NOT_DAY_AFTER = re.compile(r"\s*(?:days?|nights?|people|persons?|person|adults?|travel+ers?|cities|city|ppl|pax|weeks?|"
                            r"hours?|kids?|children|of us|k\b|grand|dollars|usd|am\b|pm\b|:\d)")

_MDY_SPAN = re.compile(
    rf"\b{_WD}(?P<m1>{_M})\.?\s+(?:the\s+)?(?P<d1>{ORDINAL}){_Y.format('y1')}?{_CONN}"
    rf"(?:{_WD}(?P<m2>{_M})\.?\s+)?(?:the\s+)?(?P<d2>{ORDINAL})\b{_Y.format('y2')}?"
)
_DMY_SPAN = re.compile(
    rf"\b(?:the\s+)?(?P<d1>{ORDINAL})(?:\s+(?:of\s+)?(?P<m1>{_M})\b\.?)?{_Y.format('y1')}?{_CONN}"
    rf"{_WD}(?:the\s+)?(?P<d2>{ORDINAL})\s+(?:of\s+)?(?P<m2>{_M})\b\.?{_Y.format('y2')}?"
)
#: "the 20th of March until Thursday the 24th": the end takes the start's month
_DMY_DAY_SPAN = re.compile(
    rf"\b(?:the\s+)?(?P<d1>{ORDINAL})\s+(?:of\s+)?(?P<m1>{_M})\b\.?{_Y.format('y1')}?{_CONN}"
    rf"{_WD}(?:the\s+)?(?P<d2>\d{{1,2}}(?:st|nd|rd|th)|{ORDINAL}(?=\s*(?:[,.;:!?)]|$)))(?!\s*(?:of\s+)?(?:{_M})\b)"
)
#: lists of days: "the 15th, 16th and 17th of March", "March 16, 17 and 18", "mar 25 26 27 28"
_LIST_SEP = r"(?:\s*,\s*(?:and\s+)?|\s+and\s+|\s*[&+]\s*|\s+)"
_DMY_LIST = re.compile(
    rf"\b(?:the\s+)?(?P<days>{ORDINAL}(?:{_LIST_SEP}(?:the\s+)?{ORDINAL}){{2,}}|{ORDINAL}\s*(?:,|and|&)\s*(?:the\s+)?{ORDINAL})"
    rf"\s+(?:of\s+)?(?P<m>{_M})\b\.?{_Y.format('y')}?"
)
_MDY_LIST = re.compile(
    rf"\b(?P<m>{_M})\.?\s+(?:the\s+)?(?P<days>{ORDINAL}(?:{_LIST_SEP}(?:the\s+)?{ORDINAL}){{2,}}|"
    rf"{ORDINAL}\s*(?:,\s*)?(?:and|&|\+)\s*(?:the\s+)?{ORDINAL})\b{_Y.format('y')}?"
)
#: numeric dates one after another: "3/7 3/8", "3/15, 3/16, 3/17"
_SLASH_LIST = re.compile(r"\b(?P<days>\d{1,2}/\d{1,2}(?:(?:\s*,\s*(?:and\s+)?|\s+and\s+|\s+)\d{1,2}/\d{1,2})+)\b(?!/)")
#: "tomorrow thru saturday", "this friday to sunday"
_REL_SPAN = re.compile(r"\b(?:(?P<t>tomorrow)|(?P<w>next|this|coming)\s+(?P<d>monday|tuesday|wednesday|thursday|friday|"
                       r"saturday|sunday))\s*(?:-|to|through|thru|till|until)\s*(?P<e>monday|tuesday|wednesday|thursday|"
                       r"friday|saturday|sunday)\b")
#: "this month", "next month": a month named by today's date
_REL_MONTH = re.compile(r"\b(?P<w>this|next)\s+month\b")
_MDY = re.compile(rf"\b{_WD}(?P<m>{_M})\.?\s+(?:the\s+)?(?P<d>{ORDINAL})\b{_Y.format('y')}?")
_DMY = re.compile(rf"\b(?:the\s+)?(?P<d>{ORDINAL})\s+(?:of\s+)?(?P<m>{_M})\b\.?{_Y.format('y')}?")
_ISO = re.compile(r"\b(?P<y>\d{4})-(?P<a>\d{1,2})-(?P<b>\d{1,2})\b")
_SLASH = re.compile(r"\b(?P<a>\d{1,2})/(?P<b>\d{1,2})(?:/(?P<y>\d{4}|\d{2}))?\b")
_DOT = re.compile(r"\b(?P<a>\d{1,2})\.(?P<b>\d{1,2})\.(?P<y>\d{4}|\d{2})\b")
_DAY_ONLY = r"(?:\d{1,2}(?:st|nd|rd|th)|(?:(?:twenty|thirty)[\s-])?(?:first|second|third|fourth|fifth|sixth|seventh|eighth|ninth|tenth|eleventh|twelfth|thirteenth|fourteenth|fifteenth|sixteenth|seventeenth|eighteenth|nineteenth|twentieth|thirtieth))"
_DAY_SPAN = re.compile(rf"\b(?:the\s+)?(?P<d1>{_DAY_ONLY}){_CONN}(?:the\s+)?(?P<d2>{_DAY_ONLY})\b{_Y.format('y2')}?")
_START_DAY = re.compile(rf"\b(?:from|starting(?: on)?|beginning(?: on)?|on|leaving(?: on)?|departing(?: on)?)\s+the\s+(?P<d>{_DAY_ONLY})\b")
_END_DAY = re.compile(rf"\b(?:back|return(?:ing)?|home|until|till|ending|end|conclud(?:e|ing))\s+(?:on\s+)?(?:the\s+)?(?P<d>{_DAY_ONLY})\b")
_RELATIVE = re.compile(r"\b(?P<w>next|this|coming)\s+(?P<d>monday|tuesday|wednesday|thursday|friday|saturday|sunday)\b|\b(?P<t>tomorrow)\b")
_YEAR = re.compile(r"\b(20\d{2})\b")


@dataclass
class _Part:
    month: int | None
    day: int
    year: int | None


@dataclass
class _Candidate:
    kind: str  # "span" | "single" | "end"
    start: int
    end: int
    parts: list[list[_Part]]  # readings: each a list of 1 or 2 parts (start, end)
    relative: _dt.date | None = None
    notes: list[str] = field(default_factory=list)


@dataclass
class DateReading:
    """The trip's dates as the request gives them."""

    start: _dt.date
    end: _dt.date | None
    span: Span
    year_default: bool = False
    uncertain: bool = False
    notes: list[str] = field(default_factory=list)
    guess: bool = False  # uncertain for a reason other than the missing year (day/month order, a relative date)
    outside: int | None = None  # a stated year the database's flights do not cover

    @property
    def days(self) -> int | None:
        return None if self.end is None else (self.end - self.start).days + 1


@dataclass
class LengthReading:
    days: int
    span: Span
    uncertain: bool = False
    note: str | None = None
    spans: list[Span] = field(default_factory=list)  # every length the request states


def _year(text: str | None) -> int | None:
    if not text:
        return None
    text = text.strip("' ")
    y = int(text)
    return 2000 + y if y < 100 else y


def _ok_day(text: Text, end: int) -> bool:
    return _NOT_DAY_AFTER.match(text.norm, end) is None


def _may_ok(month_word: str, m: re.Match, group_d: str) -> bool:
    """ "may" is a month only beside a clear day ("May 4, 2026", "the 3rd of May")."""
    if month_word != "may":
        return True
    d = m.group(group_d) or ""
    return bool(re.search(r"(st|nd|rd|th)$", d)) or any(m.groupdict().get(y) for y in ("y", "y1", "y2"))


def _list_days(text: str) -> list[int]:
    return [d for d in (parse_ordinal(x) for x in re.findall(rf"{ORDINAL}", text)) if d]


def _candidates(text: Text, today: _dt.date | None = None) -> list[_Candidate]:
    s = text.norm
    out: list[_Candidate] = []
    used: list[tuple[int, int]] = []

    def free(a: int, b: int) -> bool:
        return all(b <= u0 or a >= u1 for u0, u1 in used)

    def add(c: _Candidate) -> None:
        out.append(c)
        used.append((c.start, c.end))

    # lists of days: one span from the first to the last ("the 15th, 16th and 17th of March")
    for rx in (_DMY_LIST, _MDY_LIST):
        for m in rx.finditer(s):
            if not free(m.start(), m.end()) or not _ok_day(text, m.end("days")) or not _may_ok(m.group("m"), m, "days"):
                continue
            days = _list_days(m.group("days"))
            if len(days) < 2 or any(d > 31 for d in days) or days != sorted(days):
                continue
            notes = [] if days == list(range(days[0], days[-1] + 1)) else [
                f"the days listed ({text.quote(m.start('days'), m.end('days'))!r}) are not one after another"]
            month, y = MONTHS[m.group("m")], _year(m.group("y"))
            add(_Candidate("span", m.start(), m.end(), [[_Part(month, days[0], y), _Part(month, days[-1], y)]], notes=notes))
    for m in _SLASH_LIST.finditer(s):
        pairs = [tuple(int(x) for x in p.split("/")) for p in re.findall(r"\d{1,2}/\d{1,2}", m.group("days"))]
        if not free(m.start(), m.end()) or len({a for a, _ in pairs}) != 1:
            continue
        days = [b for _, b in pairs]
        if days == list(range(days[0], days[0] + len(days))):
            add(_Candidate("span", m.start(), m.end(), [[_Part(pairs[0][0], days[0], None), _Part(pairs[0][0], days[-1], None)]]))
    for m in _REL_SPAN.finditer(s):
        if free(m.start(), m.end()):
            add(_Candidate("relspan", m.start(), m.end(), [], notes=[m.group(0)]))

    for rx in (_MDY_SPAN, _DMY_SPAN):
        for m in rx.finditer(s):
            if not free(m.start(), m.end()) or not _ok_day(text, m.end("d2")):
                continue
            m1 = m.group("m1")
            m2 = m.group("m2")
            if (m1 and not _may_ok(m1, m, "d1")) or (m2 and not _may_ok(m2, m, "d2")):
                continue
            d1, d2 = parse_ordinal(m.group("d1")), parse_ordinal(m.group("d2"))
            if not d1 or not d2 or d1 > 31 or d2 > 31:
                continue
            y1, y2 = _year(m.group("y1")), _year(m.group("y2"))
            mm1 = MONTHS[m1] if m1 else None
            mm2 = MONTHS[m2] if m2 else None
            mm1 = mm1 or mm2
            mm2 = mm2 or mm1
            add(_Candidate("span", m.start(), m.end(), [[_Part(mm1, d1, y1 or (y2 if mm1 <= mm2 else None)),
                                                           _Part(mm2, d2, y2 or y1)]]))
    for m in _DMY_DAY_SPAN.finditer(s):
        if not free(m.start(), m.end()) or not _ok_day(text, m.end("d2")) or not _may_ok(m.group("m1"), m, "d1"):
            continue
        d1, d2 = parse_ordinal(m.group("d1")), parse_ordinal(m.group("d2"))
        if not d1 or not d2 or d1 > 31 or d2 > 31:
            continue
        mm1 = MONTHS[m.group("m1")]
        mm2 = mm1 if d2 >= d1 else mm1 % 12 + 1
        y1 = _year(m.group("y1"))
        add(_Candidate("span", m.start(), m.end(), [[_Part(mm1, d1, y1), _Part(mm2, d2, y1)]]))
    # numeric dates, then pairs of them joined by "to"/"-"
    nums: list[tuple[int, int, list[_Part]]] = []
    for m in _ISO.finditer(s):
        if free(m.start(), m.end()):
            nums.append((m.start(), m.end(), [_Part(int(m.group("a")), int(m.group("b")), int(m.group("y")))]))
    for rx, day_first in ((_SLASH, False), (_DOT, True)):
        for m in rx.finditer(s):
            if not free(m.start(), m.end()) or any(a <= m.start() < b for a, b, _ in nums):
                continue
            a, b, y = int(m.group("a")), int(m.group("b")), _year(m.group("y"))
            readings = []
            md, dm = _Part(a, b, y), _Part(b, a, y)
            order = [dm, md] if day_first else [md, dm]
            if a == b:
                order = order[:1]
            for p in order:
                if 1 <= p.month <= 12 and 1 <= p.day <= 31:
                    readings.append(p)
            if readings:
                nums.append((m.start(), m.end(), readings))
    nums.sort(key=lambda n: n[0])
    i = 0
    while i < len(nums):
        a0, a1, ra = nums[i]
        if i + 1 < len(nums) and re.fullmatch(_CONN, s[a1:nums[i + 1][0]]):
            _b0, b1, rb = nums[i + 1]
            readings = [[p, q] for p in ra for q in rb if (p is ra[0]) == (q is rb[0]) or len(ra) == 1 or len(rb) == 1]
            add(_Candidate("span", a0, b1, readings))
            i += 2
            continue
        if ra[0].year is not None or len(ra) == 1:  # "3/3" alone without a year is too weak
            add(_Candidate("single", a0, a1, [[p] for p in ra]))
        i += 1
    # a span of days whose month is named elsewhere in the sentence ("in March: the 6th to the 8th")
    for m in _DAY_SPAN.finditer(s):
        if not free(m.start(), m.end()):
            continue
        month = _month_near(text, m.start(), today)
        if month is None:
            continue
        d1, d2 = parse_ordinal(m.group("d1")), parse_ordinal(m.group("d2"))
        y2 = _year(m.group("y2"))
        add(_Candidate("span", m.start(), m.end(), [[_Part(month, d1, y2), _Part(month, d2, y2)]]))
    for rx in (_MDY, _DMY):
        for m in rx.finditer(s):
            if not free(m.start(), m.end()) or not _ok_day(text, m.end("d")) or not _may_ok(m.group("m"), m, "d"):
                continue
            d = parse_ordinal(m.group("d"))
            if not d or d > 31:
                continue
            add(_Candidate("single", m.start(), m.end(), [[_Part(MONTHS[m.group("m")], d, _year(m.group("y")))]]))
    for m in _START_DAY.finditer(s):
        month = _month_near(text, m.start(), today)
        if month is not None and free(m.start(), m.end()):
            add(_Candidate("single", m.start(), m.end(), [[_Part(month, parse_ordinal(m.group("d")), None)]]))
    for m in _END_DAY.finditer(s):
        if free(m.start(), m.end()):
            add(_Candidate("end", m.start("d"), m.end("d"), [[_Part(None, parse_ordinal(m.group("d")), None)]]))
    for m in _RELATIVE.finditer(s):
        if free(m.start(), m.end()):
            add(_Candidate("relative", m.start(), m.end(), [], notes=[m.group(0)]))
    out.sort(key=lambda c: c.start)
    return out


def _month_near(text: Text, pos: int, today: _dt.date | None = None) -> int | None:
    a, b = text.sentence_of(pos)
    rel = _REL_MONTH.search(text.norm[a:b])
    if rel and today is not None:
        return today.month if rel.group("w") == "this" else today.month % 12 + 1
    before = list(re.finditer(rf"\b({_M})\b", text.norm[a:pos]))
    if before:
        return MONTHS[before[-1].group(1)]
    after = re.search(rf"\b({_M})\b", text.norm[pos:b])
    return MONTHS[after.group(1)] if after else None


@dataclass
class DateContext:
    """What the year and day-order rules need: the database's flight dates and today."""

    today: _dt.date
    coverage: tuple[_dt.date, _dt.date] | None = None

    @classmethod
    def from_db(cls, db, today: _dt.date | None) -> DateContext:
        row = db.conn.execute("SELECT min(date), max(date) FROM flights WHERE date IS NOT NULL").fetchone()
        cov = None
        if row and row[0]:
            cov = (_dt.date.fromisoformat(row[0]), _dt.date.fromisoformat(row[1]))
        return cls(today or _dt.date.today(), cov)

    @property
    def years(self) -> range | None:
        """The years this database's flights cover (None: a weekly schedule, any year)."""
        return None if self.coverage is None else range(self.coverage[0].year, self.coverage[1].year + 1)

    def in_coverage(self, d: _dt.date) -> bool:
        return self.coverage is not None and self.coverage[0] <= d <= self.coverage[1]

    def default_year(self, month: int, day: int) -> tuple[int, str] | None:
        """The year rule (see the module docstring); None for an impossible date."""
        if self.coverage is not None:
            lo, hi = self.coverage
            best = None
            for y in range(lo.year - 1, hi.year + 2):
                try:
                    d = _dt.date(y, month, day)
                except ValueError:
                    continue
                dist = 0 if lo <= d <= hi else min(abs((d - lo).days), abs((d - hi).days))
                if best is None or dist < best[0]:
                    best = (dist, y)
            if best is None:
                return None
            return best[1], f"no year given: {best[1]}, the year of this database's flights"
        for y in (self.today.year, self.today.year + 1, self.today.year + 2):
            try:
                d = _dt.date(y, month, day)
            except ValueError:
                continue
            if d >= self.today:
                return y, f"no year given: the next {d:%B} {day} on or after today ({self.today.isoformat()})"
        return None


def _resolve(parts: list[_Part], ctx: DateContext, global_year: int | None) -> tuple[list[_dt.date], bool, list[str]] | None:
    notes: list[str] = []
    defaulted = False
    dates = []
    first_year = next((p.year for p in parts if p.year), None)
    for k, p in enumerate(parts):
        year = p.year
        if year is None and k == 1 and dates:
            # the end of a span takes the start's year (the next one if it wraps past December)
            year = dates[0].year + (1 if p.month < dates[0].month else 0)
        if year is None:
            year = first_year or global_year
            if year is not None and k == 0 and len(parts) == 2 and parts[1].year and parts[1].month < p.month:
                year -= 1  # "December 30 to January 2, 2023"
        if year is None:
            rule = ctx.default_year(p.month, p.day)
            if rule is None:
                return None
            year, note = rule
            notes.append(note)
            defaulted = True
        try:
            dates.append(_dt.date(year, p.month, p.day))
        except ValueError:
            return None
    return dates, defaulted, notes


def find_dates(text: Text, ctx: DateContext) -> DateReading | None:
    """The trip's start (and end, when given). A stated year the database does not cover is kept
    on the reading (``outside``) for the caller to refuse; a missing year is only a note when the
    database's flights lie in one year (that year is assumed), and uncertain otherwise."""
    got = _find_dates(text, ctx)
    if got is None:
        return None
    years = ctx.years
    if years is not None:
        if not got.year_default and any(d.year not in years for d in (got.start, got.end) if d is not None):
            got.outside = next(d.year for d in (got.start, got.end) if d is not None and d.year not in years)
        elif got.year_default and len(years) == 1 and not got.guess:
            got.uncertain = False  # the one year the database covers: said once, not asked
    return got


def _find_dates(text: Text, ctx: DateContext) -> DateReading | None:
    cands = _candidates(text, ctx.today)
    if not cands:
        return None
    years = [int(y) for y in _YEAR.findall(text.norm)]
    global_year = years[0] if len(set(years)) == 1 else None

    def readings(c: _Candidate):
        out = []
        for parts in c.parts:
            r = _resolve(parts, ctx, global_year)
            if r is None:
                continue
            dates, defaulted, notes = r
            if any(not limits.MIN_YEAR <= d.year <= limits.MAX_YEAR for d in dates):
                continue  # "9999-12-31": no trip starts there (and its days would overflow the calendar)
            if len(dates) == 2 and not (0 <= (dates[1] - dates[0]).days <= 30):
                continue
            out.append((dates, defaulted, notes))
        return out

    def pick(c: _Candidate):
        rs = readings(c)
        if not rs:
            return None
        uncertain = False
        notes: list[str] = []
        if len(rs) > 1:
            # day/month order: prefer the reading inside the database's flight dates
            inside = [r for r in rs if all(ctx.in_coverage(d) for d in r[0])]
            chosen = inside[0] if len(inside) == 1 else rs[0]
            d0 = chosen[0][0]
            if len(inside) == 1:
                notes.append(f"read {text.quote(c.start, c.end)!r} as {d0:%B} {d0.day}: the only day/month order "
                             "inside this database's flight dates")
            else:
                notes.append(f"read {text.quote(c.start, c.end)!r} as {d0:%B} {d0.day}; the other day/month order is possible")
                uncertain = True
        else:
            chosen = rs[0]
        dates, defaulted, more = chosen
        return dates, defaulted, notes + more, uncertain

    spans = [c for c in cands if c.kind == "span"]
    for c in spans:
        got = pick(c)
        if got:
            dates, defaulted, notes, unc = got
            unc = unc or bool(c.notes)
            return DateReading(dates[0], dates[1], Span(c.start, c.end), defaulted, unc or defaulted, c.notes + notes,
                               guess=unc)
    for c in cands:
        if c.kind == "relspan":
            # "tomorrow thru saturday": from the day named to the next such weekday
            m = _REL_SPAN.match(text.norm, c.start)
            if m.group("t"):
                d = ctx.today + _dt.timedelta(days=1)
            else:
                d = ctx.today + _dt.timedelta(days=(WEEKDAYS[m.group("d")] - ctx.today.weekday()) % 7 or 7)
            e = d + _dt.timedelta(days=(WEEKDAYS[m.group("e")] - d.weekday()) % 7)
            return DateReading(d, e, Span(c.start, c.end), False, True,
                               [f"read {text.quote(c.start, c.end)!r} as {d.isoformat()} to {e.isoformat()} "
                                f"(today is {ctx.today.isoformat()})"], guess=True)
    singles = [c for c in cands if c.kind == "single"]
    picked = [(c, pick(c)) for c in singles]
    picked = [(c, p) for c, p in picked if p]
    rel = [c for c in cands if c.kind == "relative"]
    if not picked and rel:
        c = rel[0]
        m = _RELATIVE.match(text.norm, c.start)
        if m.group("t"):
            d = ctx.today + _dt.timedelta(days=1)
        else:
            # "next Friday", "this Friday": the first Friday after today
            ahead = (WEEKDAYS[m.group("d")] - ctx.today.weekday()) % 7 or 7
            d = ctx.today + _dt.timedelta(days=ahead)
        return DateReading(d, None, Span(c.start, c.end), False, True,
                           [f"read {text.quote(c.start, c.end)!r} as {d.isoformat()} (today is {ctx.today.isoformat()})"],
                           guess=True)
    if not picked:
        return None
    c0, (dates0, defaulted0, notes0, unc0) = picked[0]
    start = dates0[0]
    end = None
    span = Span(c0.start, c0.end)
    # a later single date, or "coming back on the 19th", is the end
    for c, (dates, _defaulted, _notes, unc) in picked[1:]:
        if 0 < (dates[0] - start).days <= 30:
            end = dates[0]
            span = Span(c0.start, c.end)
            unc0 = unc0 or unc
            break
    if end is None:
        for c in cands:
            if c.kind == "end" and c.start > c0.start:
                day = c.parts[0][0].day
                try:
                    cand = start.replace(day=day)
                except ValueError:
                    continue
                if cand <= start:
                    month = start.month % 12 + 1
                    try:
                        cand = _dt.date(start.year + (start.month == 12), month, day)
                    except ValueError:
                        continue
                if 0 < (cand - start).days <= 30:
                    end, span = cand, Span(c0.start, c.end)
                break
    return DateReading(start, end, span, defaulted0, unc0 or defaulted0, notes0, guess=unc0)


# ---------------------------------------------------------------- lengths
_LEN_DAYS = re.compile(rf"\b(?P<n>{NUMBER})[\s-]*(?:days?|d)\b(?![\s-]*(?:ago|before|later|earlier))")
#: "a week from Friday" dates a day; "a week from Boston" is a length
_WEEK_FROM_A_DAY = (r"(?![\s,]+from\s+(?:now|today|tomorrow|next|this|monday|tuesday|wednesday|thursday|friday|"
                    r"saturday|sunday|the\s+\d|\d))")
_LEN_WEEK = re.compile(r"\b(?:for|spend|stay|away)\s+(?P<n>a|one|1|two|2)[\s-]*weeks?\b|"
                       r"\b(?<!next )(?<!this )(?<!last )(?<!per )(?<!for )(?P<n2>a|one|1|two|2)[\s-]*weeks?(?:[\s-]*long)?\b"
                       + _WEEK_FROM_A_DAY + r"|\bweek[\s-]*long\b|\bweeklong\b")
_LEN_NIGHTS = re.compile(rf"\b(?P<n>{NUMBER})[\s-]*nights?\b")
_WEEKEND = re.compile(r"\b(?:long\s+)?weekend\b")


def find_length(text: Text) -> tuple[LengthReading | None, list[str], str | None]:
    """The trip's length in days, if stated ("5-day", "a week", "4 nights"); notes; and why a
    stated length is refused ("-3 days": a minus sign before it), or None."""
    found: list[LengthReading] = []
    notes: list[str] = []
    refused = None
    for m in _LEN_DAYS.finditer(text.norm):
        before = text.norm[max(0, m.start() - 2):m.start()]
        if before.endswith("-") and not before[:-1].isalnum():  # "-3 days" ("2-3 days" is a range)
            refused = refused or f"{'-' + text.quote(m.start(), m.end())!r} is a negative length: it cannot be a trip's"
            continue
        n = parse_int(m.group("n"))
        if n and 0 < n <= 60:
            found.append(LengthReading(n, Span(m.start(), m.end())))
    for m in _LEN_WEEK.finditer(text.norm):
        word = m.group("n") or m.group("n2") or "1"
        n = 14 if word in ("two", "2") else 7
        found.append(LengthReading(n, Span(m.start(), m.end())))
    for m in _LEN_NIGHTS.finditer(text.norm):
        n = parse_int(m.group("n"))
        if n and 0 < n <= 60:
            found.append(LengthReading(n + 1, Span(m.start(), m.end()), True,
                                       f"{text.quote(m.start(), m.end())!r} read as {n + 1} days"))
    for m in _DAY_SPAN.finditer(text.norm):
        # "the 5th-7th" with no month anywhere: the dates are missing, the length is not
        if _month_near(text, m.start()) is None and not _REL_MONTH.search(text.norm):
            d1, d2 = parse_ordinal(m.group("d1")), parse_ordinal(m.group("d2"))
            if d1 and d2 and 0 < d2 - d1 < 30:
                found.append(LengthReading(d2 - d1 + 1, Span(m.start(), m.end()), False,
                                           f"from {text.quote(m.start(), m.end())!r} ({d2 - d1 + 1} days; no month given)"))
    if not found:
        if _WEEKEND.search(text.norm):
            notes.append("'weekend' does not say how many days")
        return None, notes, refused
    values = {f.days for f in found}
    first = found[0]
    spans = [f.span for f in found]
    if len(values) > 1:
        shown = ", ".join(repr(text.quote_span(f.span)) for f in found)
        return LengthReading(first.days, first.span, True, f"the request gives different lengths: {shown}", spans), \
            notes, refused
    first.spans = spans
    return first, notes, refused

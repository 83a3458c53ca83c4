"""Dates, spans and trip lengths in a request.

Spans: "March 3rd to 7th, 2022", "Mar 3-7", "March 30 - April 1", "from the 8th to the 10th of
March", "8-10 March 2022", "3/22/2022-3/24/2022", "3/19-20", "2022-03-07 to 2022-03-09",
"14.03.2022 - 16.03.2022", "14.03. to 17.03.", "3.14-3.16", "fri 3/11 - sun 3/13", "in March:
the 6th to the 8th", lists of days ("the 15th, 16th and 17th of March", "march 19 20"). Single
dates: "starting March 3", "the fifth of March 2022", "2 June 2026", "3/11/22", "leaving 3/7",
with an end given apart ("coming home on Friday the 18th", "back sun"). Relative dates, from the
day the request is written: "tmrw thru sunday", "this fri-sun", "mon-fri next week", "this
coming Monday". Lengths: "5-day", "five days", "a week", "week-long", "4 nights" (5 days).
The words (months, weekdays, "tmrw", start and end cues) are in ``tables/dates.toml``.

**A year** is a stated 19xx/20xx within ten years of today or of the database's dates (a trip
is not planned for 2000: "march 7-10, 2 ppl, 2000" is an amount). **The year rule** (a date
without a year): when the database has dated flights, a year they cover (the nearest such date);
otherwise the first such date on or after ``today``. Either way the date is marked as a default.

**Day and month order** of "4/2/2026": month first (American) unless that cannot be (a part
over 12), or only the other order gives a span of a month or less, or only the other order lies
in the database's flight dates. Dotted dates ("14.03.2022", "14.03.") are day first. A guess is
uncertain. **A self-correction** ("march 3-4. actually make that march 3-5") replaces the dates
it takes back.
"""

from __future__ import annotations

import calendar
import datetime as _dt
import re
from dataclasses import dataclass, field

from tripsmt.planner import limits
from tripsmt.planner.extract.lexicon import alternation, near_word, table
from tripsmt.planner.extract.numbers import NUMBER, ORDINAL, parse_int, parse_ordinal
from tripsmt.planner.extract.text import Span, Text

_T = table("dates")
MONTHS: dict[str, int] = dict(_T["months"])
WEEKDAYS: dict[str, int] = dict(_T["weekdays"])
_FULL_MONTHS = [m for m in MONTHS if len(m) >= 5]
#: everyday words and places one slip from a month name: never read as the month ("augusta" is a city)
_NOT_MONTHS = frozenset({"augusta", "marche", "marcy", "mayor", "junior", "julie", "julian", "maybe", "marsh",
                         "aprils", "junes", "mach", "marco", "octet"})

_M = "|".join(sorted(MONTHS, key=len, reverse=True))
_WDN = "|".join(sorted(WEEKDAYS, key=len, reverse=True))
#: the words and marks between the two ends of a range ("-", "to", "~", "→" folded to ">", "->", "=>")
_CONN = r"\s*(?:-+>|=>|>|~|-|to|through|thru|till|until|and|&|t/m)\s*"
_Y = r"(?:,?\s*(?P<{0}>(?:19|20)\d{{2}}|'\d{{2}})(?!\d))"
#: a weekday before a date ("Friday, April 10", "thurs 3/3", "Sat. March 26")
_WD = rf"(?:(?:{_WDN})\.?,?\s+)?"
_CONN_WD = rf"{_CONN}{_WD}"
#: words after a number that make it something other than a day of the month
#: (not across a line break: a form's "Dates: March 25-27" then "Pax: 3")
_NOT_DAY_AFTER = re.compile(r"[^\S\n]*(?:days?|nights?|people|persons?|person|adults?|travel+ers?|cities|city|ppl|pax|weeks?|"
                            r"hours?|kids?|children|of us|k\b|grand|dollars|usd|am\b|pm\b|:\d|stars?\b|%|year)")
#: words before "may" that make it a verb ("we may 2 people"), not the month
_MAY_VERB_BEFORE = re.compile(r"\b(?:i|we|you|they|he|she|it|that|this|which|who|there|one|budget|price|cost|plans?|"
                              r"kids|children|friends|it's|that's|might)\s+$")

_MDY_SPAN = re.compile(
    rf"\b{_WD}(?P<m1>{_M})\.?\s+(?:the\s+)?(?P<d1>{ORDINAL}){_Y.format('y1')}?{_CONN_WD}"
    rf"(?:(?P<m2>{_M})\.?\s+)?(?:the\s+)?(?P<d2>{ORDINAL})\b{_Y.format('y2')}?"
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
#: lists of days: "the 15th, 16th and 17th of March", "March 16, 17 and 18", "mar 25 26 27 28", "march 19 20"
_LIST_SEP = r"(?:\s*,\s*(?:and\s+)?|\s+and\s+|\s*[&+]\s*|\s+)"
_DMY_LIST = re.compile(
    rf"\b(?:the\s+)?(?P<days>{ORDINAL}(?:{_LIST_SEP}(?:the\s+)?{ORDINAL}){{2,}}|{ORDINAL}\s*(?:,|and|&)\s*(?:the\s+)?{ORDINAL})"
    rf"\s+(?:of\s+)?(?P<m>{_M})\b\.?{_Y.format('y')}?"
)
_MDY_LIST = re.compile(
    rf"\b(?P<m>{_M})\.?\s+(?:the\s+)?(?P<days>{ORDINAL}(?:{_LIST_SEP}(?:the\s+)?{ORDINAL}){{2,}}|"
    rf"{ORDINAL}\s*(?:,\s*)?(?:and|&|\+)\s*(?:the\s+)?{ORDINAL}|{ORDINAL}\s+{ORDINAL})\b{_Y.format('y')}?"
)
#: a list of days (ordinals, each perhaps after its weekday) whose month is said apart, or not at all: "For our March
#: trip: Thu 10th, Fri 11th, Sat 12th", "the 7th, 8th and 9th"
_LIST_DAY = rf"(?:(?:the\s+)?(?:(?:{_WDN})\.?\s+)?\d{{1,2}}(?:st|nd|rd|th)\b)"
_DAY_LIST = re.compile(rf"\b(?P<days>{_LIST_DAY}(?:{_LIST_SEP}{_LIST_DAY})+)(?!\s*(?:-|to\b|through\b|thru\b|till\b|until\b)"
                       rf"\s*(?:the\s+)?\d|\s+(?:of\s+)?(?:{_M})\b)")
#: a booking system's dates, the day glued to a three-letter month: "07MAR-10MAR", "25-27MAR", "30MAR-01APR"
_M3 = "|".join(m for m in MONTHS if len(m) == 3)
_GLUED_SPAN = re.compile(rf"\b(?P<d1>\d{{1,2}})(?P<m1>{_M3})?\s*-\s*(?P<d2>\d{{1,2}})(?P<m2>{_M3})\b")
#: the first or last days of a month: "the first 3 days of March", "the last two days of March"
_EDGE_DAYS = re.compile(rf"\b(?P<edge>first|1st|last|final)\s+(?P<n>{NUMBER})\s+days\s+(?:of|in)\s+(?P<m>{_M})\b{_Y.format('y')}?")
#: numeric dates one after another: "3/7 3/8", "3/15, 3/16, 3/17"
_SLASH_LIST = re.compile(r"\b(?P<days>\d{1,2}/\d{1,2}(?:(?:\s*,\s*(?:and\s+)?|\s+and\s+|\s+)\d{1,2}/\d{1,2})+)\b(?!/)")
#: a month and day, then the last day alone: "3/19-20", "3/26 thru 29"
_SLASH_DAYS = re.compile(r"\b(?P<a>\d{1,2})/(?P<b>\d{1,2})\s*(?:-|to|thru|through|till|until)\s*(?P<c>\d{1,2})\b(?![/.\d])")
#: two days that share a month written in numbers, day first: "10.-14.03.2022", "10-14.03.", "8.-11.3.", "10-14/03/2022"
_DM_DAYS = re.compile(r"(?<![\d./])\b(?P<d1>\d{1,2})(?P<dot>\.)?\s*(?:-|to|till|until|thru|through)\s*(?P<d2>\d{1,2})(?P<sep>[./])"
                      r"(?P<m>\d{1,2})(?:(?P=sep)(?P<y>\d{4}|\d{2})\b|(?P<trail>\.))?(?![\d/])")
_TMRW = alternation(_T["relative"]["tomorrow"])
#: "today" is the start only after a start word ("leaving today"): "it's Wednesday today" dates nothing
_TODAY = r"\b(?:leaving|leave|starting|from|going|departing|heading out|head out)\s+" + alternation(_T["relative"]["today"])
#: this month / next month
_REL_MONTH = re.compile(r"\b(?P<w>this|next)\s+month\b")
#: a weekday span: "fri-sun", "tues thru thurs"
_WD_SPAN = re.compile(rf"\b(?P<d1>{_WDN})\.?\s*(?:-|to|through|thru|till|until)\s*(?P<d2>{_WDN})\b\.?")
#: weekdays listed one after another: "tuesday and wednesday", "fri, sat and sun", "thu+fri"
_WD_SEP = r"(?:\s*,\s*(?:and\s+)?|\s+and\s+|\s*[&+]\s*)"
_WD_LIST = re.compile(rf"\b(?P<d1>{_WDN})\.?(?P<mid>(?:{_WD_SEP}(?:{_WDN})\.?)*){_WD_SEP}(?P<d2>{_WDN})\b\.?")
_TMRW_SPAN = re.compile(rf"(?P<t>{_TMRW})\s*(?:-|to|through|thru|till|until)\s*(?P<d2>{_WDN})\b")
_REL_DAY = re.compile(rf"\b(?P<q>this\s+coming|this|next|coming|upcoming)\s+(?P<d>{_WDN})\b|"
                      rf"\b(?P<d0>{_WDN})\s+(?P<nw>next\s+week)\b|(?P<t>{_TMRW})|(?P<td>{_TODAY})")
_QUALIFIER_BEFORE = re.compile(r"\b(?P<q>this\s+coming|this|next|coming|upcoming)\s+$|\b(?P<nw>next\s+week)[\s,]+(?:from\s+|on\s+)?$")
_NEXT_WEEK_AFTER = re.compile(r"^\s*,?\s*(?:(?:of|in)\s+)?(?P<nw>next\s+week|this\s+week)\b")
_MDY = re.compile(rf"\b{_WD}(?P<m>{_M})\.?\s+(?:the\s+)?(?P<d>{ORDINAL})\b{_Y.format('y')}?")
_DMY = re.compile(rf"\b(?:the\s+)?(?P<d>{ORDINAL})\s+(?:of\s+)?(?P<m>{_M})\b\.?{_Y.format('y')}?")
#: year first, as ISO and several languages write it: "2022-03-07", "2022.3.11", "2022/03/11"
_ISO = re.compile(r"\b(?P<y>\d{4})(?P<sep>[-./])(?P<a>\d{1,2})(?P=sep)(?P<b>\d{1,2})\b(?![./]\d)")
_SLASH = re.compile(r"\b(?P<a>\d{1,2})/(?P<b>\d{1,2})(?:/(?P<y>\d{4}|\d{2}))?\b")
_DOT = re.compile(r"\b(?P<a>\d{1,2})\.(?P<b>\d{1,2})\.(?P<y>\d{4}|\d{2})\b")
#: day, month and a full year joined by dashes, as Dutch and German write them ("25-03-2022"; "05-03-2022" reads both ways)
_DASH_DMY = re.compile(r"(?<![\d-])\b(?P<a>\d{1,2})-(?P<b>\d{1,2})-(?P<y>(?:19|20)\d{2})\b(?!-)")
#: "14.03." (day first, no year), and "3.14" (only in a span of two: "3.14-3.16")
_DOT_DAY = re.compile(r"\b(?P<a>\d{1,2})\.(?P<b>\d{1,2})\.(?![\d])")
_DOT_BARE = re.compile(r"(?<![\d.$])\b(?P<a>\d{1,2})\.(?P<b>\d{1,2})\b(?![.\d]|\s*(?:k\b|%|stars?|hours?|hrs?|miles?))")
_DAY_ONLY = r"(?:\d{1,2}(?:st|nd|rd|th)|(?:(?:twenty|thirty)[\s-])?(?:first|second|third|fourth|fifth|sixth|seventh|eighth|ninth|tenth|eleventh|twelfth|thirteenth|fourteenth|fifteenth|sixteenth|seventeenth|eighteenth|nineteenth|twentieth|thirtieth))"
#: a day of the month without a month: an ordinal ("the 8th"), or a number after "the" ("since the 7 until the 10")
_DAY = rf"(?:{_DAY_ONLY}|(?<=\bthe\s)\d{{1,2}}(?![\d/:]|\.\d))"
_DAY_SPAN = re.compile(rf"\b(?:the\s+)?(?P<d1>{_DAY}){_CONN}{_WD}(?:the\s+)?(?P<d2>{_DAY})\b{_Y.format('y2')}?")
_START_CUES = alternation(_T["cues"]["start"])
_END_CUES = alternation(_T["cues"]["end"])
_START_DAY = re.compile(rf"{_START_CUES}\s+(?:{_WDN})?\.?,?\s*the\s+(?P<d>{_DAY})\b")
#: "coming back home to Hartford on Sunday", "returning to Austin on the 7th": the place between the cue and the day
_HOME_TO = r"(?:\s+home)?(?:\s+(?:to|in)(?:\s+[a-z.'-]+){1,3}?(?=\s+(?:on\s+)?(?:the\s+)?(?:\d|(?:" + _WDN + r")\b)))?"
_END_DAY = re.compile(rf"{_END_CUES}{_HOME_TO}\s+(?:on\s+)?(?:(?:{_WDN})\.?,?\s+)?(?:the\s+)?(?P<d>{_DAY})\b(?!\s*(?:of\s+)?(?:{_M})\b)")
#: "back sun", "back on the Monday", "home Sunday": the end is a weekday
_END_WEEKDAY = re.compile(rf"{_END_CUES}{_HOME_TO}\s+(?:on\s+)?(?:the\s+|that\s+)?(?:(?:following|next)\s+)?(?P<w>{_WDN})\b(?!,?\s*(?:the\s+)?\d{{1,2}}(?:st|nd|rd|th)?\b"
                          r"(?!\s*(?:ppl|people|persons?|adults?|of\s+us|pax|guests|travell?ers|kids|children))|\s+(?:"
                          rf"{_M})\b)")
#: a numeric date after one of these words is a date even without a year ("leaving 3/7")
_WEEK_OF = r"\bweek\s+(?:of|starting|beginning|commencing|from)\s+(?:the\s+|on\s+)?"
_DATE_CUE_BEFORE = re.compile(rf"(?:{_START_CUES}|{_END_CUES}|\b(?:{_WDN})|{_WEEK_OF})\.?,?\s*$")
_YEAR = re.compile(r"\b((?:19|20)\d{2})\b")
#: a day the calendar names, after a start word ("leaving on the ides of March"; not "on": "in Boston on St. Patrick's
#: Day" is the event, not the start; nor "leaving Christmas week", which is no day)
NAMED_DAYS: dict[str, tuple[int, int]] = {k: tuple(v) for k, v in _T["named_days"].items()}
_NAMED_DAY = re.compile(alternation([c for c in _T["cues"]["start"] if c not in ("on", "out", "going", "go on", "going on",
                                                                              "since")])
                        + r"(?:\s+on)?\s+(?:the\s+)?(?P<name>" + alternation(NAMED_DAYS, boundary=False) + r")(?![a-z'])(?!\s+(?:week|weekend|break|holidays?|vacation|time|season|period|market|party)\b)")
#: a trip's length right beside a numeric date makes it the start even with no date word ("2 days, 3/12", "2 nites
#: 3/19", "Boise 3/7 for 4 days", "3/20 - 3 days")
_BESIDE_LENGTH = (rf"(?:(?:{NUMBER}|a)[\s-]*(?:days?|weeks?|" + alternation(_T["lengths"]["nights"], boundary=False)
                  + r")\b|\bweek\b)")
_LENGTH_BEFORE = re.compile(_BESIDE_LENGTH + r"\s*[,;:-]?\s*$")
_LENGTH_AFTER = re.compile(r"\s*[,;:-]?\s*(?:for\s+)?" + _BESIDE_LENGTH)

# ---- days named around a dated event ("the wedding is Saturday March 26 ... come Friday, back Sunday")
_FULL_WD = r"(?:monday|tuesday|wednesday|thursday|friday|saturday|sunday|tues|thurs|weds)"
#: a weekday alone after a travel word ("arriving monday", "I'll come ... on Friday", "get in Saturday")
_WD_ALONE = re.compile(rf"\b(?P<w>{_FULL_WD})\b")
_TRAVEL_BEFORE = re.compile(alternation(_T["cues"]["around"]) + r"(?:\s+[a-z'.]+){0,5}?\s+(?:on\s+)?(?:the\s+)?$")
#: "the day before", "two days after", "the night before", "the Friday before": a day counted from the event
_OFFSET = re.compile(rf"\b(?:the\s+)?(?:(?P<n>{NUMBER}|a\s+couple\s+of|a)\s+days?|(?P<one>day|night|morning|evening|afternoon)|"
                     rf"(?P<w>{_FULL_WD}))\s+(?P<dir>before|after|prior|earlier|later)\b(?!\s+(?:tomorrow|today|next|that\s+week))")
#: "the following Monday", "the next Saturday", "the Tuesday after (that)": the way home after the start
_FOLLOWING_WD = re.compile(rf"\b(?:(?:the\s+)?following\s+(?P<w>{_WDN})|the\s+next\s+(?P<w2>{_WDN})|"
                           rf"the\s+(?P<w3>{_FULL_WD})\s+after(?:\s+that)?)\b")
#: "the 18th" alone, dated by the month the request names ("I'm coming the 18th and leaving the 20th")
_BARE_DAY = re.compile(rf"\bthe\s+(?P<d>{_DAY_ONLY})\b(?=\s*(?:[,.;:!?)(]|$|and\b|to\b|thru\b|through\b|till\b|"
                       r"until\b|-|or\b|from\b|we\b|i\b|back\b|then\b|so\b|but\b|for\b))")


@dataclass
class _Part:
    month: int | None
    day: int
    year: int | None


@dataclass
class _Candidate:
    kind: str  # "span" | "single" | "end" | "endwd" | "relspan" | "relative"
    start: int
    end: int
    parts: list[list[_Part]]  # readings: each a list of 1 or 2 parts (start, end)
    notes: list[str] = field(default_factory=list)
    match: re.Match | None = None  # for the relative kinds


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
    spans: list[Span] = field(default_factory=list)  # the words of each date used (the span covers them all)

    def __post_init__(self) -> None:
        if not self.spans:
            self.spans = [self.span]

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


def _may_ok(month_word: str, m: re.Match, group_d: str, group_m: str = "m") -> bool:
    """ "may" is a month beside a day ("May 4, 2026", "the 3rd of May", "may 6 - 8"), never after a
    subject that makes it a verb ("we may 2 people")."""
    if month_word != "may":
        return True
    d = m.group(group_d) or ""
    if re.search(r"(st|nd|rd|th)$", d) or any(m.groupdict().get(y) for y in ("y", "y1", "y2")):
        return True
    at = m.start(group_m)
    return _MAY_VERB_BEFORE.search(m.string[max(0, at - 20):at]) is None


def _list_days(text: str) -> list[int]:
    return [d for d in (parse_ordinal(x) for x in re.findall(rf"{ORDINAL}", text)) if d]


def _fix_months(text: Text) -> tuple[Text, list[str]]:
    """A copy of ``text`` in which a month name misspelt by one slip, just before or after a day,
    reads as the month ("marhc 8-10", "match 9-11", "the 9th of feburary"), and notes saying so."""
    s = text.norm
    chars: list[str] | None = None
    notes = []
    for m in re.finditer(r"\b[a-z]{4,10}\b", s):
        word = m.group(0)
        if word in MONTHS or word in _NOT_MONTHS:
            continue
        before_day = re.match(r"\.?\s+\d{1,2}(?:st|nd|rd|th)?\b(?![/.:]\d)\s*(?:-|to\b|thru\b|through\b|till\b|until\b|"
                              r"and\b|&|,|;|\.|\d|$)", s[m.end():m.end() + 16])
        after_day = re.search(r"\b\d{1,2}(?:st|nd|rd|th)?\s+(?:of\s+)?$", s[max(0, m.start() - 10):m.start()])
        if not (before_day or after_day):
            continue
        month = near_word(word, _FULL_MONTHS)
        if month is None:
            continue
        short = next(k for k, v in MONTHS.items() if v == MONTHS[month] and len(k) == 3)
        if chars is None:
            chars = list(s)
        chars[m.start():m.end()] = list(short.ljust(len(word)))
        notes.append(f"read {text.quote(m.start(), m.end())!r} as {month.capitalize()}")
    if chars is None:
        return text, notes
    out = Text(text.raw)
    out.norm = "".join(chars)
    return out, notes


#: "the day 17 of march", "day 8 march" (the word "day" before the day), "17-mar", "mar-17" (a dash between day and month)
_DAY_WORD = re.compile(rf"\b(?P<the>the\s+)?day\s+(?=\d{{1,2}}(?:st|nd|rd|th)?\b(?:\s+(?:of\s+)?(?:{_M})\b|"
                       r"(?!\s*(?:days?|nights?|of\s+(?:the|our|my|this)\b|[/.:]\d))))")
#: a weekday in brackets beside a day ("March 5 (Sat) & 6 (Sun)", "3/11 (Fri) to 3/13 (Sun)")
_WD_IN_BRACKETS = re.compile(rf"(?<=[\dhtd])\s*\(\s*(?:{_WDN})\.?\s*\)")
#: an ordinal written with a dot, as in German ("from 18. till 20. March", "on 9. March"): the dot is no sentence's end
#: (not "we are 2. March 3-5", where a day follows the month)
_DOTTED_ORDINAL = re.compile(rf"(?<![\d.,])\b\d{{1,2}}\.(?=\s*(?:-|till\b|until\b|to\b|bis\b|t/m|"
                             rf"(?:\d{{1,2}}\.\s*)?(?:{_M})\b(?!\s*\d{{1,2}}\b)))")
#: a list of days each after its weekday ("Fri 18th, Sat 19th, Sun 20th March"): the weekdays only name the days listed
_WD_D = rf"(?:{_WDN})\.?\s+\d{{1,2}}(?:st|nd|rd|th)?\b"
_WD_DAY_LIST = re.compile(rf"\b{_WD_D}(?:(?:\s*,\s*(?:and\s+)?|\s+and\s+|\s*&\s*|\s+){_WD_D})+")
_WD_BEFORE_DAY = re.compile(rf"\b(?:{_WDN})\.?(?=\s+\d)")
_DASHED_MONTH = re.compile(rf"\b(?:\d{{1,2}}[-/](?={_M}\b)|(?:{_M})-(?=\d{{1,2}}\b(?![-/.]\d)))")


def _respell(text: Text) -> Text:
    """A copy of ``text`` (same length) in which dates written in other languages' orders read as English
    (and a weekday in brackets beside a day is left out):
    "the day 17 of march" as "the 17 of march", "arriving day 8 march" as "arriving 8 march", "17-mar" and
    "mar-17" as "17 mar" and "mar 17"."""
    s = text.norm
    if "day" not in s and "-" not in s and "/" not in s and "(" not in s and "." not in s and "," not in s:
        return text
    chars = list(s)
    for m in _DOTTED_ORDINAL.finditer(s):  # "18. till 20. March" reads as "18  till 20  March"
        chars[m.end() - 1] = " "
    for m in _WD_DAY_LIST.finditer(s):  # "Fri 18th, Sat 19th, Sun 20th March" reads as "18th, 19th, 20th March"
        for w in _WD_BEFORE_DAY.finditer(s, m.start(), m.end()):
            chars[w.start():w.end()] = [" "] * (w.end() - w.start())
    for m in _WD_IN_BRACKETS.finditer(s):  # "March 5 (Sat) & 6 (Sun)" reads as "March 5 & 6"
        chars[m.start():m.end()] = [" "] * (m.end() - m.start())
    for m in _DAY_WORD.finditer(s):
        if m.group("the") or not re.search(r"\b(?:\d+|a|one|two|three|four|five|six|seven)\s*$", s[:m.start()]):
            # "the day 20" -> "    the 20" (the words move right, the length stays)
            size = m.end() - m.start()
            chars[m.start():m.end()] = list(("the " if m.group("the") else "").rjust(size))
    for m in _DASHED_MONTH.finditer(s):
        chars[m.end() - 1] = " "
    norm = "".join(chars)
    if norm == s:
        return text
    out = Text(text.raw)
    out.norm = norm
    return out


def _candidates(text: Text, ctx: DateContext) -> list[_Candidate]:
    s = text.norm
    today = ctx.today
    out: list[_Candidate] = []
    used: list[tuple[int, int]] = []

    def free(a: int, b: int) -> bool:
        return all(b <= u0 or a >= u1 for u0, u1 in used)

    def add(c: _Candidate) -> None:
        out.append(c)
        used.append((c.start, c.end))

    def year(m: re.Match, group: str) -> int | None:
        y = _year(m.group(group))
        return y if y is not None and ctx.plausible_year(y) else None

    def end_of(m: re.Match, group: str) -> int:
        """Where a match ends, leaving out a trailing number that is no plausible year ("march 3-5, 2000")."""
        if m.group(group) and year(m, group) is None:
            return len(s[:m.start(group)].rstrip(" ,"))
        return m.end()

    for m in _EDGE_DAYS.finditer(s):
        n, month, y = parse_int(m.group("n")), MONTHS[m.group("m")], year(m, "y")
        known = y or (ctx.default_year(month, 1) or (today.year, ""))[0]
        size = calendar.monthrange(known, month)[1]
        if n and 1 < n <= size and _may_ok(m.group("m"), m, "n"):
            first = 1 if m.group("edge") in ("first", "1st") else size - n + 1
            add(_Candidate("span", m.start(), end_of(m, "y"), [[_Part(month, first, y), _Part(month, first + n - 1, y)]]))
    # lists of days: one span from the first to the last ("the 15th, 16th and 17th of March")
    for rx in (_DMY_LIST, _MDY_LIST):
        for m in rx.finditer(s):
            if not free(m.start(), m.end()) or not _ok_day(text, m.end("days")) or not _may_ok(m.group("m"), m, "days"):
                continue
            days = _list_days(m.group("days"))
            if len(days) < 2 or any(d > 31 for d in days) or days != sorted(days):
                continue
            if len(days) == 2 and re.fullmatch(r"\S+\s+\S+", m.group("days")) and days[1] != days[0] + 1:
                continue  # "march 19 20" is a list only when the days follow one another
            notes = [] if days == list(range(days[0], days[-1] + 1)) else [
                f"the days listed ({text.quote(m.start('days'), m.end('days'))!r}) are not one after another"]
            month, y = MONTHS[m.group("m")], year(m, "y")
            add(_Candidate("span", m.start(), end_of(m, "y"), [[_Part(month, days[0], y), _Part(month, days[-1], y)]],
                           notes=notes))
    for m in _GLUED_SPAN.finditer(s):  # "07MAR-10MAR", "25-27MAR"
        d1, d2, m2 = int(m.group("d1")), int(m.group("d2")), MONTHS[m.group("m2")]
        m1 = MONTHS[m.group("m1")] if m.group("m1") else m2
        if free(m.start(), m.end()) and 1 <= d1 <= 31 and 1 <= d2 <= 31 and (m1, d1) <= (m2, d2):
            add(_Candidate("span", m.start(), m.end(), [[_Part(m1, d1, None), _Part(m2, d2, None)]]))
    for m in _DAY_LIST.finditer(s):  # "For our March trip: Thu 10th, Fri 11th, Sat 12th", "Wed 23rd, Thu 24th (March)"
        days = _list_days(m.group("days"))
        month = _month_near(text, m.start(), today)
        if month is None or not free(m.start(), m.end()) or len(days) < 2 or days != list(range(days[0], days[-1] + 1)):
            continue
        add(_Candidate("span", m.start(), m.end(), [[_Part(month, days[0], None), _Part(month, days[-1], None)]]))
    for m in _SLASH_LIST.finditer(s):
        pairs = [tuple(int(x) for x in p.split("/")) for p in re.findall(r"\d{1,2}/\d{1,2}", m.group("days"))]
        if not free(m.start(), m.end()) or len({a for a, _ in pairs}) != 1:
            continue
        days = [b for _, b in pairs]
        if days == list(range(days[0], days[0] + len(days))):
            add(_Candidate("span", m.start(), m.end(), [[_Part(pairs[0][0], days[0], None), _Part(pairs[0][0], days[-1], None)]]))
    for m in _SLASH_DAYS.finditer(s):
        a, b, c = int(m.group("a")), int(m.group("b")), int(m.group("c"))
        if free(m.start(), m.end()) and 1 <= a <= 12 and 1 <= b < c <= 31 and _ok_day(text, m.end()):
            add(_Candidate("span", m.start(), m.end(), [[_Part(a, b, None), _Part(a, c, None)]]))
    for m in _DM_DAYS.finditer(s):
        # "10.-14.03.2022", "10-14/03/2022": day first, the month and year shared (a dot form needs a dot or a year)
        d1, d2, mo = int(m.group("d1")), int(m.group("d2")), int(m.group("m"))
        y = year(m, "y") if m.group("y") else None
        dotted = m.group("sep") == "."
        if (free(m.start(), m.end()) and 1 <= d1 < d2 <= 31 and 1 <= mo <= 12
                and (not dotted or m.group("dot") or m.group("trail") or m.group("y"))):
            add(_Candidate("span", m.start(), m.end(), [[_Part(mo, d1, y), _Part(mo, d2, y)]]))

    for rx in (_MDY_SPAN, _DMY_SPAN):
        for m in rx.finditer(s):
            if not free(m.start(), m.end()) or not _ok_day(text, m.end("d2")):
                continue
            m1 = m.group("m1")
            m2 = m.group("m2")
            if (m1 and not _may_ok(m1, m, "d1", "m1")) or (m2 and not _may_ok(m2, m, "d2", "m2")):
                continue
            d1, d2 = parse_ordinal(m.group("d1")), parse_ordinal(m.group("d2"))
            if not d1 or not d2 or d1 > 31 or d2 > 31:
                continue
            y1, y2 = year(m, "y1"), year(m, "y2")
            mm1 = MONTHS[m1] if m1 else None
            mm2 = MONTHS[m2] if m2 else None
            mm1 = mm1 or mm2
            mm2 = mm2 or mm1
            add(_Candidate("span", m.start(), end_of(m, "y2"), [[_Part(mm1, d1, y1 or (y2 if mm1 <= mm2 else None)),
                                                                  _Part(mm2, d2, y2 or y1)]]))
    for m in _DMY_DAY_SPAN.finditer(s):
        if not free(m.start(), m.end()) or not _ok_day(text, m.end("d2")) or not _may_ok(m.group("m1"), m, "d1", "m1"):
            continue
        d1, d2 = parse_ordinal(m.group("d1")), parse_ordinal(m.group("d2"))
        if not d1 or not d2 or d1 > 31 or d2 > 31:
            continue
        mm1 = MONTHS[m.group("m1")]
        mm2 = mm1 if d2 >= d1 else mm1 % 12 + 1
        y1 = year(m, "y1")
        add(_Candidate("span", m.start(), m.end(), [[_Part(mm1, d1, y1), _Part(mm2, d2, y1)]]))
    # numeric dates, then pairs of them joined by "to"/"-"
    nums: list[tuple[int, int, list[_Part], bool]] = []  # (start, end, readings, only in a span of two)
    for m in _ISO.finditer(s):
        if free(m.start(), m.end()):
            nums.append((m.start(), m.end(), [_Part(int(m.group("a")), int(m.group("b")), int(m.group("y")))], False))
    for rx, day_first, weak in ((_SLASH, False, False), (_DOT, True, False), (_DASH_DMY, True, False), (_DOT_DAY, True, False),
                                (_DOT_BARE, False, True)):
        for m in rx.finditer(s):
            if not free(m.start(), m.end()) or any(a <= m.start() < b for a, b, _, _ in nums) or m.group(0) == "24/7":
                continue
            a, b = int(m.group("a")), int(m.group("b"))
            y = _year(m.groupdict().get("y"))
            readings = []
            md, dm = _Part(a, b, y), _Part(b, a, y)
            order = [dm, md] if day_first else [md, dm]
            if a == b:
                order = order[:1]
            for p in order:
                if 1 <= p.month <= 12 and 1 <= p.day <= 31:
                    readings.append(p)
            if readings:
                nums.append((m.start(), m.end(), readings, weak))
    nums.sort(key=lambda n: n[0])
    i = 0
    while i < len(nums):
        a0, a1, ra, weak = nums[i]
        if i + 1 < len(nums) and re.fullmatch(_CONN_WD, s[a1:nums[i + 1][0]]):
            _b0, b1, rb, weak_b = nums[i + 1]
            if weak == weak_b:
                readings = [[p, q] for p in ra for q in rb if (p is ra[0]) == (q is rb[0]) or len(ra) == 1 or len(rb) == 1]
            else:  # "25.03 until 27.03.": a bare day.month beside one with its dot, read in one month and forwards
                readings = [[p, q] for p in ra for q in rb if p.month == q.month and p.day <= q.day]
            if readings and _ok_day(text, b1):
                add(_Candidate("span", a0, b1, readings))
                i += 2
                continue
        # "3/3" alone without a year is too weak, unless a date word stands before it ("leaving 3/7")
        if not weak and (ra[0].year is not None or len(ra) == 1 or _DATE_CUE_BEFORE.search(s[max(0, a0 - 24):a0])
                         or _LENGTH_BEFORE.search(s[max(0, a0 - 24):a0]) or _LENGTH_AFTER.match(s, a1)):
            add(_Candidate("single", a0, a1, [[p] for p in ra]))
        i += 1
    for m in _NAMED_DAY.finditer(s):
        if free(m.start("name"), m.end("name")):
            month, day = NAMED_DAYS[re.sub(r"\s+", " ", m.group("name"))]
            add(_Candidate("single", m.start("name"), m.end("name"), [[_Part(month, day, None)]]))
    # a span of days whose month is named elsewhere in the sentence ("in March: the 6th to the 8th")
    for m in _DAY_SPAN.finditer(s):
        if not free(m.start(), m.end()):
            continue
        month = _month_near(text, m.start(), today)
        if month is None:
            continue
        d1, d2 = parse_ordinal(m.group("d1")), parse_ordinal(m.group("d2"))
        if not d1 or not d2:
            continue
        y2 = year(m, "y2")
        add(_Candidate("span", m.start(), end_of(m, "y2"), [[_Part(month, d1, y2), _Part(month, d2, y2)]]))
    for rx in (_MDY, _DMY):
        for m in rx.finditer(s):
            if not free(m.start(), m.end()) or not _ok_day(text, m.end("d")) or not _may_ok(m.group("m"), m, "d"):
                continue
            d = parse_ordinal(m.group("d"))
            if not d or d > 31:
                continue
            add(_Candidate("single", m.start(), end_of(m, "y"), [[_Part(MONTHS[m.group("m")], d, year(m, "y"))]]))
    # weekday spans after every dated span ("sun to wed, march 20-23" is dated by its month)
    for m in _TMRW_SPAN.finditer(s):
        if free(m.start(), m.end()):
            add(_Candidate("relspan", m.start(), m.end(), [], match=m))
    for rx in (_WD_SPAN, _WD_LIST):
        for m in rx.finditer(s):
            # a day after the span dates it ("fri-sun, 3/11"); an amount does not ("sat-sun, 600")
            if not free(m.start(), m.end()) or re.match(rf"\s*,?\s*(?:the\s+)?\d{{1,2}}(?!\d)|\s+(?:{_M})\b", s[m.end():]):
                continue
            if rx is _WD_LIST:  # "tuesday and wednesday", "fri, sat and sun": days one after another
                days = [WEEKDAYS[w] for w in re.findall(_WDN, m.group(0))]
                if any((b - a) % 7 != 1 for a, b in zip(days, days[1:])):
                    continue
            add(_Candidate("relspan", m.start(), m.end(), [], match=m))
    # the way home first: "going home on the 13th" is an end, not a start "on the 13th"
    for m in _END_DAY.finditer(s):
        if free(m.start(), m.end()) and parse_ordinal(m.group("d")):
            add(_Candidate("end", m.start("d"), m.end("d"), [[_Part(None, parse_ordinal(m.group("d")), None)]]))
            used[-1] = (m.start(), m.end())
    for m in _START_DAY.finditer(s):
        month = _month_near(text, m.start(), today)
        if month is not None and free(m.start(), m.end()) and parse_ordinal(m.group("d")):
            add(_Candidate("single", m.start(), m.end(), [[_Part(month, parse_ordinal(m.group("d")), None)]]))
    for m in _END_WEEKDAY.finditer(s):
        if free(m.start(), m.end()):
            add(_Candidate("endwd", m.start("w"), m.end("w"), [], match=m))
    for m in _FOLLOWING_WD.finditer(s):
        if free(m.start(), m.end()):
            w = m.group("w") or m.group("w2") or m.group("w3")
            add(_Candidate("endwd", m.start(), m.end(), [], match=re.match(rf"(?P<w>{_WDN})", w)))
    # days named around an event the request dates: weekdays, "the day before", "the 18th"
    for m in _OFFSET.finditer(s):
        if free(m.start(), m.end()):
            add(_Candidate("offset", m.start(), m.end(), [], match=m))
    for m in _BARE_DAY.finditer(s):
        month = _month_near(text, m.start(), today)
        if month is not None and free(m.start(), m.end()) and parse_ordinal(m.group("d")):
            add(_Candidate("single", m.start(), m.end(), [[_Part(month, parse_ordinal(m.group("d")), None)]]))
    for m in _WD_ALONE.finditer(s):
        clause = text.clause_of(m.start())[0]
        if free(m.start(), m.end()) and _TRAVEL_BEFORE.search(s[max(clause, m.start() - 40):m.start()]) and not re.search(
                r"\b(?:this|next|coming|last|every|each)\s+$", s[max(0, m.start() - 14):m.start()]):
            add(_Candidate("wd", m.start(), m.end(), [], match=m))
    for m in _REL_DAY.finditer(s):
        if free(m.start(), m.end()):
            add(_Candidate("relative", m.start(), m.end(), [], match=m))
    out.sort(key=lambda c: c.start)
    return _drop_taken_back(text, out)


def _drop_taken_back(text: Text, cands: list[_Candidate]) -> list[_Candidate]:
    """Dates a self-correction takes back, when the words after it give dates again."""
    dated = ("span", "single", "relspan", "relative")
    out = []
    for c in cands:
        corr = text.taken_back(c.start)
        if corr is not None and c.kind in dated and any(
                x.kind in dated and corr.after[0] <= x.start < corr.after[1] for x in cands):
            continue
        out.append(c)
    return out


def _month_near(text: Text, pos: int, today: _dt.date | None = None) -> int | None:
    a, b = text.sentence_of(pos)
    rel = _REL_MONTH.search(text.norm[a:b])
    if rel and today is not None:
        return today.month if rel.group("w") == "this" else today.month % 12 + 1
    before = list(re.finditer(rf"\b({_M})\b", text.norm[a:pos]))
    before = [x for x in before if x.group(1) != "may" or re.match(r"\s*(?:\d|the\b)", text.norm[a + x.end():])]
    if before:
        return MONTHS[before[-1].group(1)]
    after = [x for x in re.finditer(rf"\b({_M})\b", text.norm[pos:b]) if x.group(1) != "may"]
    if after:
        return MONTHS[after[0].group(1)]
    # the one month the request names, in another sentence ("... 26 March ... on Friday the 25th")
    named = {MONTHS[x.group(1)] for x in re.finditer(rf"\b({_M})\b", text.norm) if x.group(1) != "may"}
    return named.pop() if len(named) == 1 else None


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

    def plausible_year(self, year: int) -> bool:
        """A stated year a trip could be in: within ten years of today or of the database's flights
        (2000 beside a date is an amount, not a year; 2022 is a year in 2026)."""
        near = [self.today.year] + ([self.coverage[0].year, self.coverage[1].year] if self.coverage else [])
        return min(near) - 10 <= year <= max(near) + 10

    def in_coverage(self, d: _dt.date) -> bool:
        return self.coverage is not None and self.coverage[0] <= d <= self.coverage[1]

    def default_year(self, month: int, day: int) -> tuple[int, str] | None:
        """The year rule (see the module docstring); None for an impossible date."""
        if self.coverage is not None:
            lo, hi = self.coverage
            best = None
            # a year the flights cover first (December in a database of March 2022 is December 2022)
            for y in [*range(lo.year, hi.year + 1), lo.year - 1, hi.year + 1]:
                try:
                    d = _dt.date(y, month, day)
                except ValueError:
                    continue
                dist = 0 if lo <= d <= hi else min(abs((d - lo).days), abs((d - hi).days))
                outside = not lo.year <= y <= hi.year
                if best is None or (outside, dist) < best[0]:
                    best = ((outside, dist), y)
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
    text, fixed = _fix_months(_respell(text))
    got = _find_dates(text, ctx)
    if got is None:
        return None
    if fixed:
        got.notes = fixed + got.notes
        got.uncertain = got.guess = True
    years = ctx.years
    if years is not None:
        if not got.year_default and any(d.year not in years for d in (got.start, got.end) if d is not None):
            got.outside = next(d.year for d in (got.start, got.end) if d is not None and d.year not in years)
        elif got.year_default and len(years) == 1 and not got.guess:
            got.uncertain = False  # the one year the database covers: said once, not asked
    return got


def _weekday_after(day: _dt.date, weekday: int, *, include: bool = False) -> _dt.date:
    """The first ``weekday`` after ``day`` (or on it, with ``include``)."""
    ahead = (weekday - day.weekday()) % 7
    return day + _dt.timedelta(days=ahead if ahead or include else 7)


def _relative_start(text: Text, c: _Candidate, today: _dt.date) -> tuple[_dt.date, bool]:
    """The day a relative date names, and whether that is a guess ("next Friday": this week's or the next?)."""
    m = c.match
    g = m.groupdict()
    if g.get("t"):
        return today + _dt.timedelta(days=1), False
    if g.get("td"):
        return today, False
    if g.get("d0") or g.get("d1"):  # "mon next week", "fri-sun", "mon-fri next week"
        day = WEEKDAYS[g.get("d0") or g["d1"]]
        q = _QUALIFIER_BEFORE.search(text.norm[max(0, c.start - 24):c.start])
        nxt = _NEXT_WEEK_AFTER.match(text.norm[c.end:])
        if g.get("nw") or (q and q.group("nw")) or (nxt and nxt.group("nw").startswith("next")):
            monday = today + _dt.timedelta(days=7 - today.weekday())
            return monday + _dt.timedelta(days=day), False
        qualifier = q.group("q") if q else None
        return _weekday_after(today, day), qualifier in (None, "next")
    # "this Friday", "this coming Monday", "next Friday" (the first after today; "next" may mean the one after)
    return _weekday_after(today, WEEKDAYS[g["d"]]), g["q"].strip() == "next"


def _find_dates(text: Text, ctx: DateContext) -> DateReading | None:
    cands = _candidates(text, ctx)
    if not cands:
        return None
    years = [int(y) for y in _YEAR.findall(text.norm) if ctx.plausible_year(int(y))]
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
            end, until, pieces = dates[1], c.end, [Span(c.start, c.end)]
            # "two nights, the 11th and 12th of March, going home on the 13th": the nights listed, then the way home
            later = next((x for x in cands if x.kind == "end" and x.start >= c.end), None)
            if later is not None and end.day < later.parts[0][0].day <= end.day + 3:
                end, until = end.replace(day=later.parts[0][0].day), later.end
                pieces.append(Span(later.start, later.end))
            return DateReading(dates[0], end, Span(c.start, until), defaulted, unc or defaulted, c.notes + notes,
                               guess=unc, spans=pieces)
    today = ctx.today
    singles = [c for c in cands if c.kind == "single"]
    picked = [(c, p) for c in singles if (p := pick(c))]
    for c in cands:
        if c.kind == "relspan":
            if picked and not _qualified(text, c):
                # "the week of March 14, Monday to Thursday", "Fri-Sun; the party is Saturday March 12": the weekdays
                # around the date the request gives, not around today
                a, (dates_a, defaulted_a, notes_a, unc_a) = min(picked, key=lambda p: abs(p[0].start - c.start))
                d, e = _weekdays_around(text, c, a, dates_a[0])
                return DateReading(d, e, Span(min(a.start, c.start), max(a.end, c.end)), defaulted_a, unc_a or defaulted_a,
                                   notes_a + [f"read {text.quote(c.start, c.end)!r} around {dates_a[0]:%B} {dates_a[0].day}: "
                                              f"{d:%B} {d.day} to {e:%B} {e.day}"], guess=unc_a,
                                   spans=[Span(a.start, a.end), Span(c.start, c.end)])
            # "tmrw thru sunday", "this fri-sun", "mon-fri next week": from the day named to the next such weekday
            d, guess = _relative_start(text, c, today)
            e = _weekday_after(d, WEEKDAYS[c.match.group("d2")], include=True)
            return DateReading(d, e, Span(c.start, c.end), False, guess,
                               [f"read {text.quote(c.start, c.end)!r} as {d.isoformat()} to {e.isoformat()} "
                                f"(today is {today.isoformat()})"], guess=guess)
    rel = [c for c in cands if c.kind == "relative"]
    named: list[tuple[_Candidate, _dt.date]] = []
    more_notes: list[str] = []
    if picked:
        # an event the trip is for lies inside it ("the wedding is on the 19th ... flying March 18, back March 20"):
        # the trip starts at the earliest date named, and the days named around it ("arriving Friday", "the day
        # after") are counted from the date nearest them in the request
        c0, (dates0, defaulted0, notes0, unc0) = min(picked, key=lambda p: p[1][0][0])
        named = [(c, p[0][0]) for c, p in picked]
        for c in cands:
            if c.kind in ("wd", "offset"):
                a, (dates_a, *_rest) = min(picked, key=lambda p: abs(p[0].start - c.start))
                d = _around(c, dates_a[0])
                if d is not None and abs((d - dates_a[0]).days) <= 14:
                    named.append((c, d))
                    more_notes.append(f"read {text.quote(c.start, c.end)!r} as {d:%A %B} {d.day}")
        c0, start = min(named, key=lambda x: x[1])
    elif rel:
        c0 = rel[0]
        start, unc0 = _relative_start(text, c0, today)
        defaulted0 = False
        notes0 = [f"read {text.quote(c0.start, c0.end)!r} as {start.isoformat()} (today is {today.isoformat()})"]
    else:
        return None
    first_at = min([c0.start] + [c.start for c, _ in named])
    end, until = None, c0
    # the way home given apart ("coming back on the 19th", "back sunday") ends the trip; else the latest date
    for c in cands:
        if c.kind == "end" and c.start > first_at:
            cand = _day_after(start, c.parts[0][0].day)
            if cand is not None:
                end, until = cand, c
                break
        if c.kind == "endwd" and c.start > first_at:
            end, until = _weekday_after(start, WEEKDAYS[c.match.group("w")]), c
            break
    if end is None:
        later = [(d, c) for c, d in named if 0 < (d - start).days <= 30]
        if later:
            end, until = max(later, key=lambda x: x[0])
            unc0 = unc0 or any(p[3] for c, p in picked if c is until)
    used = [c0, until] + [c for c, _ in named]
    span = Span(min(c.start for c in used), max(c.end for c in used))
    last = end or start
    outside = [c for c, d in named if not start <= d <= last]
    notes0 = notes0 + more_notes
    if outside:
        unc0 = True
        notes0 = notes0 + [f"the request also gives {', '.join(repr(text.quote(c.start, c.end)) for c in outside)}: "
                           "which dates are the trip's?"]
    return DateReading(start, end, span, defaulted0, unc0 or defaulted0, notes0, guess=unc0,
                       spans=list(dict.fromkeys(Span(c.start, c.end) for c in used)))


def _qualified(text: Text, c: _Candidate) -> bool:
    """Whether a weekday span is dated from today by its own words ("this fri-sun", "mon-fri next week",
    "tomorrow through Saturday": a span with no first weekday)."""
    if "d1" not in c.match.re.groupindex:
        return True
    return bool(_QUALIFIER_BEFORE.search(text.norm[max(0, c.start - 24):c.start]) or _NEXT_WEEK_AFTER.match(text.norm[c.end:]))


def _weekdays_around(text: Text, c: _Candidate, anchor: _Candidate, day: _dt.date) -> tuple[_dt.date, _dt.date]:
    """The weekdays of a span ("Monday to Thursday") in the week a date names ("the week of March 14"), or else
    the span that holds that date ("Fri-Sun" around Saturday March 12), or the one nearest it."""
    d1, d2 = WEEKDAYS[c.match.group("d1")], WEEKDAYS[c.match.group("d2")]
    if re.search(_WEEK_OF + r"$", text.norm[max(0, anchor.start - 24):anchor.start]):
        d = day - _dt.timedelta(days=day.weekday()) + _dt.timedelta(days=d1)
        return d, _weekday_after(d, d2, include=True)
    d = day - _dt.timedelta(days=(day.weekday() - d1) % 7)  # the first weekday of the span on or before the date
    e = _weekday_after(d, d2, include=True)
    if e < day:
        d = _weekday_after(day, d1, include=True)
        e = _weekday_after(d, d2, include=True)
    return d, e


def _around(c: _Candidate, day: _dt.date) -> _dt.date | None:
    """The date a day named around an event stands for: a weekday is the one nearest the event ("the wedding is
    Saturday March 26 ... I'll come on Friday" is March 25), "the day before/after" and "the Friday before" count
    from it."""
    m = c.match
    if c.kind == "wd":
        ahead = (WEEKDAYS[m.group("w")] - day.weekday()) % 7
        return day + _dt.timedelta(days=ahead - 7 if ahead > 3 else ahead)
    sign = -1 if m.group("dir") in ("before", "prior", "earlier") else 1
    if m.group("w"):
        want = WEEKDAYS[m.group("w")]
        gap = ((day.weekday() - want) % 7 or 7) if sign < 0 else ((want - day.weekday()) % 7 or 7)
        return day + _dt.timedelta(days=sign * gap)
    if m.group("one"):
        n = 1
    else:
        word = m.group("n")
        n = 1 if word == "a" else 2 if word.startswith("a couple") else parse_int(word)
    if not n or n > 14:
        return None
    return day + _dt.timedelta(days=sign * n)


def _day_after(start: _dt.date, day: int) -> _dt.date | None:
    """The first date after ``start`` that is the ``day`` of a month, within 30 days."""
    for month_ahead in (0, 1):
        y, m = start.year + (start.month + month_ahead > 12), (start.month + month_ahead - 1) % 12 + 1
        try:
            cand = _dt.date(y, m, day)
        except ValueError:
            continue
        if 0 < (cand - start).days <= 30:
            return cand
    return None


# ---------------------------------------------------------------- lengths
#: a number and its unit on one line ("Check-in: March 15" then "Nights: 2" is no "15 nights")
_SP = r"(?:[^\S\n]|-)*"
_LEN_DAYS = re.compile(rf"\b(?P<n>{NUMBER}){_SP}(?:days?|d)\b(?![\s-]*(?:ago|before|later|earlier))")
#: "a week from Friday" dates a day; "a week from Boston" is a length
_WEEK_FROM_A_DAY = (r"(?![\s,]+from\s+(?:now|today|tomorrow|next|this|monday|tuesday|wednesday|thursday|friday|"
                    r"saturday|sunday|the\s+\d|\d)"
                    # British "a week on Saturday": a day a week after the coming Saturday, not a week's trip
                    rf"|[\s,]+on\s+(?:{_WDN})\b)")
_LEN_WEEK = re.compile(r"\b(?:for|spend|stay|away)\s+(?P<n>a|one|1|two|2)[\s-]*weeks?\b|"
                       r"\b(?<!next )(?<!this )(?<!last )(?<!per )(?<!for )(?P<n2>a|one|1|two|2)[\s-]*weeks?(?:[\s-]*long)?\b"
                       + _WEEK_FROM_A_DAY + r"|\bweek[\s-]*long\b|\bweeklong\b"
                       # "Week in Honolulu", "Chicago to Nashville, week, starting …", "full week in New Orleans"
                       r"|(?:^|(?<=[.!?;,:])\s*|\b(?:full|whole|entire)\s+)week(?=\s+(?:in|at|away|trip|stay|off|to)\b|\s*,)")

#: "one night" is a length only as a stay ("for one night", "a one-night stay"); else an evening
#: ("an Italian dinner one night", "friends over one night")
_STAY_BEFORE = re.compile(r"\b(?:for|stay|staying|spend|spending|book|booking|just|only|need|want)\s+(?:just\s+|only\s+)?$")
_WEEKEND = re.compile(r"\b(?:long\s+)?weekend\b")
_MONTH_ANYWHERE = re.compile(rf"\b(?:{'|'.join(m for m in MONTHS if m != 'may')})\b|\d{{1,2}}/\d{{1,2}}")


_L = _T["lengths"]
#: "4 nights", "3 nites", "2 nts" ("a" needs a space: "ants" is no night)
_LEN_NIGHTS = re.compile(rf"\b(?:(?P<n>{NUMBER}){_SP}|(?P<a>a)[\s-]+)" + alternation(_L["nights"], boundary=False) + r"\b")
#: a form's line read by its label: "Nights: 2", "No. of nights: 3", "Hotel nights: 2"
_NIGHTS_LABEL = re.compile(rf"(?:^|(?<=[\n.;,]))[^\S\n]*(?:(?:hotel|no\.?\s+of|number\s+of)\s+)?"
                           rf"(?:{'|'.join(_L['nights'])})[^\S\n]*:[^\S\n]*(?P<n>{NUMBER})\b", re.M)
_NOT_LENGTH_AFTER = re.compile(r"^\s*" + alternation(_L["not_after"], boundary=False) + r"(?![a-z])")
_WORK_BEFORE = re.compile(alternation(_L["work_before"]) + r"\s+(?:for\s+)?$")
_TIME_BEFORE = re.compile(alternation(_L["time_before"]) + r"\s+(?:in|within)\s+(?:just\s+|only\s+|about\s+)?$|\bwithin\s+$")
#: "4 or 5 days", "4-5 days", "between 3 and 5 days", "4/5 days": a choice of lengths
#: (not the day of a date before a dash: "3/20 - 3 days")
_CHOICE_BEFORE = re.compile(rf"(?:(?<![/.])\b{NUMBER}\s*(?:or|-|to|/)\s*|\bbetween\s+{NUMBER}\s+and\s+)$")
_CHOICE_AFTER = re.compile(r"^\s*[,(]?\s*(?:" + alternation([w for w in _L["choice_after"]
                                                              if w not in ("or", "maybe", "perhaps", "possibly", "or maybe")],
                                                             boundary=False) + r"\b|(?:or|maybe|perhaps|possibly|or maybe)\s+"
                           rf"(?:{NUMBER}|a\s+week|two\s+weeks|longer|shorter)\b)")
#: a hedge right before a length ("maybe 3 days", "perhaps a week", "for possibly 4 nights"): the length is open
_HEDGE_BEFORE = re.compile(alternation(_L["hedge_before"]) + r"\s+(?:for\s+)?$")
#: a length turned down by the words before it ("5 days instead of 3 days", "not 5 days, 4 days", "rather than a week")
_TURNED_DOWN_BEFORE = re.compile(r"\b(?:instead of|rather than|not|than|no longer)\s+(?:a\s+|the\s+)?$")
_TOO_MUCH_AFTER = re.compile(r"^[\s,]*(?:(?:is|are|would be|'s|seems|sounds|feels)\s+(?:\w+\s+)?too\s+\w+|"
                             r"(?:but|is)\s+(?:that's|thats|that is|it's|its)\s+(?:\w+\s+)?too\s+\w+)")
_WISHED = re.compile(alternation(_L["wished"]))


def _judge_lengths(text: Text, found: list[LengthReading]) -> tuple[list[LengthReading], str | None]:
    """The lengths that say how long the trip is: not "2 days to plan", "in 3 days", "10 days away"; not one taken
    back ("5 days... no, 4 days"), turned down ("5 days instead of 3", "two weeks is too long, so one week") or
    wished for before a "but" and a later length; and a choice of lengths ("4 or 5 days", "5 days, maybe 6") is
    no length at all (the note says so)."""
    s = text.norm
    kept = []
    for f in found:
        head, tail = s[max(0, f.span.start - 30):f.span.start], s[f.span.end:f.span.end + 24]
        if (_NOT_LENGTH_AFTER.match(tail) or _TIME_BEFORE.search(head) or _WORK_BEFORE.search(head)
                or text.in_past_trip(f.span.start)):
            continue  # "2 days to plan", "leaving in 3 days", "I need to WFH one day", "last trip … for 4 days"
        kept.append(f)
    for f in kept:
        head, tail = s[max(0, f.span.start - 30):f.span.start], s[f.span.end:f.span.end + 24]
        if _HEDGE_BEFORE.search(head):
            a = f.span.start - len(head) + _HEDGE_BEFORE.search(head).start()
            return [], f"{text.quote(a, f.span.end)!r} leaves the length open: how many days?"
        choice = _CHOICE_BEFORE.search(head)
        if choice and re.search(rf"\b(?:{_M})\.?\s+$", head[:choice.start()]):
            choice = None  # "arriving March 10 - 3 nights": the day of a date, then the length, is no choice
        if choice or _CHOICE_AFTER.match(tail):
            a = f.span.start - len(head) + (choice.start() if choice else len(head))
            b = f.span.end + (_CHOICE_AFTER.match(tail).end() if _CHOICE_AFTER.match(tail) else 0)
            return [], f"{text.quote(a, b)!r} leaves the length open: how many days?"
    out = []
    for k, f in enumerate(kept):
        later = [g for g in kept[k + 1:] if g.days != f.days]
        others = [g for g in kept if g is not f and g.days != f.days]
        corr = text.taken_back(f.span.start)
        if corr is not None and any(corr.after[0] <= g.span.start for g in later):
            continue  # "5 days... no, 4 days"
        if others and _TURNED_DOWN_BEFORE.search(s[max(0, f.span.start - 16):f.span.start]):
            continue  # "5 days instead of 3 days", "not 5 days, 4 days"
        if others and _TOO_MUCH_AFTER.match(s[f.span.end:f.span.end + 40]):
            continue  # "two weeks is too long, so one week"
        a, _b = text.sentence_of(f.span.start)
        wished = _WISHED.search(s[a:f.span.start]) and re.search(r"\bbut\b", s[f.span.end:f.span.end + 60])
        if wished and later:
            continue  # "we were going to do 3 nights but now it's 2 nights"
        if wished:
            f.uncertain = True
            f.note = f"{text.quote_span(f.span)!r} is what was wished for, before a 'but': how many days?"
        out.append(f)
    return out, None


def find_length(text: Text) -> tuple[LengthReading | None, list[str], str | None]:
    """The trip's length in days, if stated ("5-day", "a week", "4 nights"); notes; and why a
    stated length is refused ("-3 days": a minus sign before it), or None."""
    found: list[LengthReading] = []
    notes: list[str] = []
    refused = None
    for m in re.finditer(r"\b(?P<d>\d)\s*d\s*(?P<n>\d)\s*n\b", text.norm):  # "5D4N": days and nights
        if int(m.group("d")) == int(m.group("n")) + 1:
            found.append(LengthReading(int(m.group("d")), Span(m.start(), m.end())))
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
        n = 1 if m.group("a") else parse_int(m.group("n"))
        if n == 1 and not (_STAY_BEFORE.search(text.norm[max(0, m.start() - 20):m.start()])
                           or re.match(r"[\s-]*(?:stay|trip|getaway)\b", text.norm[m.end():])):
            continue
        if n and 0 < n <= 60:
            found.append(LengthReading(n + 1, Span(m.start(), m.end()), False,
                                       f"{text.quote(m.start(), m.end())!r}: {n + 1} days"))
    for m in _NIGHTS_LABEL.finditer(text.norm):
        n = parse_int(m.group("n"))
        if n and 0 < n <= 60:
            found.append(LengthReading(n + 1, Span(m.start("n"), m.end()), False,
                                       f"{text.quote(m.start(), m.end())!r}: {n + 1} days"))
    month_named = _MONTH_ANYWHERE.search(text.norm) is not None or _REL_MONTH.search(text.norm) is not None
    for m in _DAY_SPAN.finditer(text.norm):
        # "the 5th-7th" with no month in its sentence: the dates are missing, the length is not
        if _month_near(text, m.start()) is None and not _REL_MONTH.search(text.norm):
            d1, d2 = parse_ordinal(m.group("d1")), parse_ordinal(m.group("d2"))
            if d1 and d2 and 0 < d2 - d1 < 30:
                found.append(LengthReading(d2 - d1 + 1, Span(m.start(), m.end()), False,
                                           f"from {text.quote(m.start(), m.end())!r} ({d2 - d1 + 1} days; no month given)"))
    for m in _DAY_LIST.finditer(text.norm):
        # "Mon 21st, Tue 22nd, Wed 23rd" with no month anywhere: the dates are missing, the length is the days listed
        days = _list_days(m.group("days"))
        if not month_named and len(days) >= 2:
            found.append(LengthReading(days[-1] - days[0] + 1, Span(m.start(), m.end()),
                                       days != list(range(days[0], days[-1] + 1)),
                                       f"from {text.quote(m.start(), m.end())!r} ({days[-1] - days[0] + 1} days; "
                                       "no month given)"))
    if not found and not month_named:
        # "leaving on the 2nd, back on the 4th" with no month: the length, not the dates
        first = _START_DAY.search(text.norm)
        last = _END_DAY.search(text.norm, first.end()) if first else None
        if first and last:
            d1, d2 = parse_ordinal(first.group("d")), parse_ordinal(last.group("d"))
            if d1 and d2 and 0 < d2 - d1 < 30:
                found.append(LengthReading(d2 - d1 + 1, Span(first.start(), last.end()), False,
                                           f"from {text.quote(first.start(), last.end())!r} ({d2 - d1 + 1} days; "
                                           "no month given)"))
    found, choice = _judge_lengths(text, sorted(found, key=lambda f: f.span.start))
    if choice:
        return None, [choice], refused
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

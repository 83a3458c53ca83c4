"""The request text as the extractors see it.

:class:`Text` keeps the original request and a normalised copy of the same length (lower case,
typographic quotes and dashes made ASCII, arrows made ``>``), so that a match in the normalised
copy quotes the user's own words as evidence. It also knows the clauses (for negation scope) and
the sentences of the request.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import cached_property

from tripsmt.planner.extract.lexicon import alternation, table

_FOLD = str.maketrans({
    "\u2019": "'", "\u2018": "'", "\u201c": '"', "\u201d": '"', "\u2013": "-", "\u2014": "-",
    "\u2012": "-", "\u2212": "-", "\u00a0": " ", "\u2192": ">", "\u27f6": ">", "\u21d2": ">",
    "\u00e9": "e", "\u00e8": "e", "\u00e1": "a", "\u00f1": "n", "\u00fc": "u", "\u00f3": "o",
})

#: words that end a clause for negation scope ("we don't want shared rooms but we'd like to fly")
CLAUSE_BREAK = re.compile(r"[.;!?:()]|,\s*(?:but|and|so|although|though|while)\b|\b(?:(?<!anything )but|although|though|because|so)\b")


_CORRECTION_WORDS = table("text")["corrections"]["words"]
_STRONG_CORRECTIONS = table("text")["corrections"]["strong"]
_OPENING_CORRECTIONS = table("text")["corrections"]["openers"]
#: a self-correction: a question mark, a dash or dots, then words that take it back ("Toronto? no, Detroit",
#: "from Birmingham— sorry, from Huntsville", "bham to... no jk, huntsville"); after a comma only the longer ones
CORRECTION = re.compile(
    r"(?:\?+|\s*-+|\.{2,}|\u2026)\s*" + alternation(_CORRECTION_WORDS) + r"[\s,!.]*"
    r"|,\s*" + alternation([w for w in _CORRECTION_WORDS if " " in w or w in ("sorry", "actually", "correction")])
    + r"[\s,!.]*"
    r"|,\s*no\s*,\s*"  # "budget 1.5k, no, 1800": a bare "no" set off by commas
    # strong words need no punctuation ("austin no wait dallas"); a sentence may open with one ("... actually, ...")
    r"|\s+" + alternation(_STRONG_CORRECTIONS) + r"[\s,!.:]*"
    r"|[.!?]+\s+(?:(?:oh|ok|okay|hmm|um|uh)\s*,?\s*)?" + alternation(_OPENING_CORRECTIONS) + r"\b[\s,!.:]*"
    # a filler and a bare "no" opening a sentence, before a number ("3 nights. Hmm, no, 2 nights"; not "Hmm, no pets
    # though"; a place given again this way stays a change of mind, asked)
    r"|[.!?]+\s+(?:oh|hmm+|um+|uh|er|erm)\s*,?\s*no\s*[,.]\s*(?=\d|make\b)"
    # a bare "no" or "er" between commas ("from Tampa, no, Sarasota", "Phoenix to Tucson, er, Phoenix to Flagstaff")
    r"|,\s*(?:no|er|erm|um|uh)\s*,\s*")


_PAST = table("text")["past_trip"]
#: a sentence that opens on a past trip ("Last yr we …", "Hey so last trip to …"), and the words that turn to this one
_PAST_OPENER = re.compile(r"^\W*(?:" + alternation(_PAST["fillers"]) + r"[\s,!]+)*" + alternation(_PAST["openers"]))
_PAST_TURN = re.compile(alternation([w for w in _PAST["turns"] if w[:1].isalpha()]) + "|"
                        + "|".join(re.escape(w) for w in _PAST["turns"] if not w[:1].isalpha()))


_MAIL = table("text")["old_mail"]
#: the lines that head quoted mail or name a reply's thread (text.toml [old_mail])
_MAIL_HEADER = re.compile(
    r"^[ \t>]*(?:.{0,120}?" + alternation(_MAIL["header_ends"], boundary=False) + r"[ \t]*"
    r"|[-_ \t]*" + alternation(_MAIL["header_lines"]) + r"[-_ \t:]*)$", re.M)
#: a quoted message's header fields ("Sent: Thursday"; "From: Ray" above a "Sent:" line): who sent it and when
_MAIL_FIELD = re.compile(r"^[ \t>]*(?:" + alternation(_MAIL["header_fields"], boundary=False) + r")[ \t]*:[^\n]*$"
                         r"|^[ \t>]*from[ \t]*:[^\n]*(?=\n[ \t>]*sent[ \t]*:)", re.M | re.I)
#: a reply's subject line, no part of the request when the old mail is quoted below it
_SUBJECT = re.compile(r"^[ \t]*(?:subject[ \t]*:[ \t]*)?(?:" + alternation(_MAIL["subject_marks"]) + r"[ \t]*:[ \t]*)+.*$", re.M)
#: a label opening a line ("Me:", "Jo:", "Tom Lee:")
_CHAT_LABEL = re.compile(r"^[ \t]*([a-z][a-z'.]{0,11}(?: [a-z][a-z'.]{0,11})?)[ \t]*:", re.M)
#: a quoted line of old mail ("> Please book Charlotte to Fort Lauderdale ...")
_QUOTED_LINE = re.compile(r"^[ \t]*>.*$", re.M)


@dataclass(frozen=True)
class Correction:
    """What a self-correction takes back (``before``: from its sentence's start to the marker) and
    what replaces it (``after``: from the marker to the end of that sentence)."""

    before: tuple[int, int]
    after: tuple[int, int]


#: words a dot follows without ending a sentence ("St. Louis", "Mar. 3", "D.C.")
ABBREVIATIONS = frozenset(
    ["st", "ste", "mt", "ft", "dr", "mr", "mrs", "ms", "jan", "feb", "mar", "apr", "jun", "jul", "aug", "sep", "sept", "oct", "nov", "dec", "approx", "vs", "etc"]
)


@dataclass(frozen=True)
class Span:
    """A stretch of the request: ``start``/``end`` index both the original and the normalised text."""

    start: int
    end: int

    def overlaps(self, other: Span) -> bool:
        return self.start < other.end and other.start < self.end


class Text:
    def __init__(self, raw: str):
        self.raw = raw
        norm = raw.translate(_FOLD)
        # lower() keeps the length for everything the fold above leaves (ASCII and most Latin letters)
        lowered = norm.lower()
        self.norm = lowered if len(lowered) == len(raw) else norm
        self.all_lower = raw == raw.lower()
        letters = [c for c in raw if c.isalpha()]
        #: written in capitals throughout ("PLAN A TRIP FROM ATL"): capitals say nothing about names
        self.shouting = len(letters) >= 12 and sum(c.isupper() for c in letters) > 0.8 * len(letters)

    @cached_property
    def mail_headers(self) -> list[Span]:
        """The lines that head quoted mail or name a reply's thread: no part of the request."""
        heads = [Span(m.start(), m.end()) for rx in (_MAIL_HEADER, _MAIL_FIELD) for m in rx.finditer(self.norm)
                 if m.end() > m.start()]
        mail = bool(heads or _QUOTED_LINE.search(self.norm))
        # a subject line heads a mail when old mail is quoted below, or a blank line sets it off from the message
        heads += [Span(m.start(), m.end()) for m in _SUBJECT.finditer(self.norm)
                  if mail or re.match(r"\n[ \t]*\n\s*\S", self.norm[m.end():])]
        return heads

    @cached_property
    def quoted(self) -> list[Span]:
        """The quoted lines of old mail (the old plan): a field the new message states overrules theirs."""
        heads = self.mail_headers
        return [Span(m.start(), m.end()) for m in _QUOTED_LINE.finditer(self.norm)
                if not any(h.start <= m.start() < h.end for h in heads)]

    def without_mail_marks(self) -> Text:
        """A copy without the lines that head old mail and without the quote marks of its lines ("> Houston to
        Austin" is no arrow to Houston); the same text when there are none."""
        marks = self.mail_headers + [Span(m.start(1), m.end(1)) for m in re.finditer(r"^[ \t]*(>+)", self.norm, re.M)]
        # a chat's speaker label, the same at the start of several lines ("Me: ...\nMe: wait no, ..."): who speaks, each
        # line a sentence of its own (a form's labels differ line by line)
        labels = list(_CHAT_LABEL.finditer(self.norm))
        said = [m.group(1).strip() for m in labels]
        chat = [m for m in labels if said.count(m.group(1).strip()) >= 2]
        if not marks and not chat:
            return self
        out = self.masked(marks + [Span(m.start(), m.end()) for m in chat])
        chars = list(out.norm)
        for m in chat:  # the line break before a speaker's line ends a sentence ("march 8-10. actually march 9-11")
            k = m.start() - 1
            while k >= 0 and chars[k] in " \t":
                k -= 1
            if k > 0 and chars[k] == "\n" and chars[k - 1] not in ".!?":
                chars[k] = "."
        out.norm = "".join(chars)
        return out

    @cached_property
    def old_mail_start(self) -> int | None:
        """Where the old mail begins (its first header or quoted line), or None: what a reply says above it is new."""
        starts = [s.start for s in self.mail_headers] + [s.start for s in self.quoted]
        return min(starts) if starts else None

    def in_quote(self, pos: int) -> bool:
        return any(s.start <= pos < s.end for s in self.quoted)

    def masked(self, spans) -> Text:
        """A copy in which ``spans`` are blank (same length): what one reader explains, another does not
        read again ("$2000" is no year for the dates)."""
        out = Text(self.raw)
        chars = list(self.norm)
        for sp in spans:
            chars[sp.start:sp.end] = " " * (sp.end - sp.start)
        out.norm = "".join(chars)
        out.__dict__["quoted"] = self.quoted  # the old mail stays where it was, its marks masked or not
        out.__dict__["old_mail_start"] = self.old_mail_start
        return out

    def quote(self, start: int, end: int) -> str:
        """The user's own words for a span (whitespace squeezed)."""
        return re.sub(r"\s+", " ", self.raw[start:end].strip(" ,;"))

    def quote_span(self, span: Span) -> str:
        return self.quote(span.start, span.end)

    @cached_property
    def clause_bounds(self) -> list[tuple[int, int]]:
        bounds, last = [], 0
        for m in CLAUSE_BREAK.finditer(self.norm):
            if m.start() > last:
                bounds.append((last, m.start()))
            last = m.end()
        if last < len(self.norm):
            bounds.append((last, len(self.norm)))
        return bounds

    def clause_of(self, pos: int) -> tuple[int, int]:
        for a, b in self.clause_bounds:
            if a <= pos < b:
                return a, b
        return pos, pos

    @cached_property
    def sentence_bounds(self) -> list[tuple[int, int]]:
        out, last = [], 0
        for m in re.finditer(r"[.!?]+(?=\s|$)|\n+", self.norm):
            # "St. Louis", "Mar. 3", "D.C.": a one- or two-letter word before the dot is no sentence end
            word = re.search(r"(\w+)$", self.norm[last:m.start()])
            if word and m.group(0) == "." and (word.group(1) in ABBREVIATIONS or len(word.group(1)) == 1):
                continue
            out.append((last, m.end()))
            last = m.end()
        if last < len(self.norm):
            out.append((last, len(self.norm)))
        return out

    @cached_property
    def corrections(self) -> list[Correction]:
        out = []
        for m in CORRECTION.finditer(self.norm):
            if m.start() == 0:
                continue
            a = self.sentence_of(m.start() - 1)[0]
            if out and out[-1].after[0] > a:
                a = out[-1].after[0]
            b = self.sentence_of(m.end())[1] if m.end() < len(self.norm) else len(self.norm)
            out.append(Correction((a, m.start()), (m.end(), max(b, m.end()))))
        return out

    def in_past_trip(self, pos: int) -> bool:
        """Whether ``pos`` lies in a sentence about a past trip, before any words that turn to this one (or a comma)."""
        a, _b = self.sentence_of(pos)
        opener = _PAST_OPENER.match(self.norm, a)
        if opener is None or opener.end() > pos:
            return False
        # the past part ends at words that turn to this trip, or at a comma after its first words ("last trip was
        # great, 3 days again"; not "Last summer, we …")
        comma = self.norm.find(",", opener.end() + 2, pos)
        return comma < 0 and not _PAST_TURN.search(self.norm, opener.end(), pos)

    def taken_back(self, start: int) -> Correction | None:
        """The correction that takes back what stands at ``start``, if any."""
        return next((c for c in self.corrections if c.before[0] <= start < c.before[1]), None)

    def sentence_of(self, pos: int) -> tuple[int, int]:
        for a, b in self.sentence_bounds:
            if a <= pos < b:
                return a, b
        return 0, len(self.norm)

    def before(self, pos: int, words: int, *, clause: bool = True, comma: bool = False) -> str:
        """Up to ``words`` words before ``pos`` (within its clause unless ``clause=False``; with
        ``comma=True`` also not past a comma: "no self-drive, private rooms")."""
        start = self.clause_of(pos)[0] if clause else 0
        if comma:
            start = max(start, self.norm.rfind(",", 0, pos) + 1)
        head = self.norm[start:pos]
        toks = re.findall(r"[a-z0-9'$+-]+", head)
        return " ".join(toks[-words:])

    def after(self, pos: int, words: int, *, clause: bool = True) -> str:
        end = self.clause_of(pos)[1] if clause else len(self.norm)
        if end <= pos:
            end = len(self.norm)
        tail = self.norm[pos:end]
        toks = re.findall(r"[a-z0-9'$+-]+", tail)
        return " ".join(toks[:words])

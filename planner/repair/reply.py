"""Reading the user's answer to a menu of suggestions.

A reply is read by rules first (:func:`read_reply`), from the phrase tables of
``prompts/repair/replies.toml``: a whole-reply act (``?``, ``q``, a menu number, ``yes``,
``no``), else the things the reply names - wishes ("the budget"), places, amounts, airlines,
attraction categories, room types, ways to travel, stops - each with the stance of the cue
beside it: keep it, it may change, it is fine too, drop it, not it, make it that. Several at once
are read clause by clause ("no, but I could go to Chicago", "keep the budget but flights are
fine"). Names come from the database; a place the database lacks is said, with the nearest
names. A reply that says two things about one wish ("keep the budget, the budget can change")
is not guessed between: it is asked again, and so is one the tables cannot read at all.

When the rules cannot read a reply and a model backend is given, :func:`read_with_model` lets the
model choose among the readings the session can act on (the menu's suggestions, none of them,
none and keep a wish, stop), scored - a closed choice, never free text. Its reading is only a
proposal: the session says it back and acts on it only when the person confirms it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any

from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.repair import alternatives as alt
from tripsmt.planner.repair import groups as G
from tripsmt.planner.repair.suggest import DROP_TEXT, Change, money
from tripsmt.planner.spec import CUISINES, TripSpec

CHOOSE, ACCEPT, REJECT, QUIT, PREFER, CHANGE, HELP, MORE, UNKNOWN = (
    "choose", "accept", "reject", "quit", "prefer", "change", "help", "more", "unknown")
#: the problem of a reply the rules could not read at all (only such a reply goes to the model)
UNREAD = "I could not read that"

#: stances a cue gives the thing beside it (prompts/repair/replies.toml [stances])
KEEP, NEED, MAY, WAIVE, ALLOW, REFUSE, SET = "keep", "need", "may", "waive", "allow", "refuse", "set"
STANCES = (KEEP, NEED, MAY, WAIVE, ALLOW, REFUSE, SET)


@dataclass
class Reply:
    """What a reply means. ``kind`` is the main act; ``locks`` are wishes the user will not
    have changed, ``unlocks`` wishes the user says may change, ``changes`` the user's own
    changes, ``notes`` what the reply asks for that already holds; ``reading`` says it back."""

    text: str
    kind: str = UNKNOWN
    choice: int | None = None  # 1-based menu number (ACCEPT: 1)
    locks: set[str] = field(default_factory=set)
    unlocks: set[str] = field(default_factory=set)
    changes: list[Change] = field(default_factory=list)
    problem: str | None = None  # why it could not be read (shown to the user)
    source: str = "rules"  # "rules" | "model"
    notes: list[str] = field(default_factory=list)
    label: str = ""  # the model's reading, as it was offered to the model

    @property
    def reading(self) -> str:
        parts = []
        if self.kind == CHOOSE or self.kind == ACCEPT:
            parts.append(f"take suggestion {self.choice}")
        elif self.kind == REJECT:
            parts.append("none of these")
        elif self.kind == QUIT:
            parts.append("stop here")
        elif self.kind == MORE:
            parts.append("show more changes")
        changed = {c.group for c in self.changes}
        parts += [f"keep {G.WISHES[g].title}" for g in sorted(self.locks - changed)]
        parts += [f"{G.WISHES[g].title} may change" for g in sorted(self.unlocks)]
        parts += [c.text + (", and keep to that" if c.group in self.locks else "") for c in self.changes]
        parts += self.notes
        return "; ".join(parts) or "(not understood)"

    def to_dict(self) -> dict[str, Any]:
        return {"text": self.text, "kind": self.kind, "choice": self.choice, "locks": sorted(self.locks),
                "unlocks": sorted(self.unlocks), "changes": [c.to_dict() for c in self.changes],
                "reading": self.reading, "source": self.source, "problem": self.problem, "notes": list(self.notes)}


# ---------------------------------------------------------------------------------- the tables
def _words(phrase: str) -> str:
    """A table phrase as a regular expression matching whole words."""
    return rf"(?<![\w'#+$-]){phrase}(?![\w'-])"


def _any(phrases) -> str:
    return "(?:" + "|".join(sorted(phrases, key=len, reverse=True)) + ")"


@lru_cache(maxsize=None)
def _rx(pattern: str) -> re.Pattern:
    """Compiled once: a reply is read with a few thousand patterns (names, cues), more than
    :mod:`re`'s own cache keeps."""
    return re.compile(pattern)


@dataclass(frozen=True)
class Tables:
    acts: dict[str, re.Pattern]
    yes: str  # any yes phrase
    no: str  # any no phrase
    filler: str
    frame: str
    ordinals: dict[str, int]
    things: dict[str, list[tuple[str, str]]]  # kind -> (regex, value), longest first
    between: str
    before: dict[str, list[str]]
    after: dict[str, list[str]]
    plus_before: str
    plus_after: str
    idioms: list[tuple[re.Pattern, str, str, str | None]]


@lru_cache(maxsize=1)
def tables() -> Tables:
    from tripsmt.planner.prompting import load_toml

    t = load_toml("repair/replies.toml")
    acts = t["acts"]
    filler = _any(acts["filler"])
    whole = {}
    for act in ("help", "quit", "more", "yes", "no"):
        one = _any(re.escape(p) if act == "help" else p for p in acts[act])
        whole[act] = re.compile(rf"(?:(?:{filler})[\s,.!]*)*{one}(?:[\s,.!]+(?:{filler}|{one}))*[\s,.!]*")
    things = {kind: sorted(((p, value) for value, ps in table.items() for p in ps), key=lambda x: -len(x[0]))
              for kind, table in t["things"].items()}
    st = t["stances"]
    return Tables(
        acts=whole, yes=_any(acts["yes"]), no=_any(acts["no"]), filler=filler, frame=_any(t["choice"]["frame"]), ordinals=dict(t["choice"]["ordinals"]),
        things=things, between=_any(st["between"]),
        before={s: st[s]["before"] for s in STANCES}, after={s: st[s]["after"] for s in STANCES},
        plus_before=_any(t["amounts"]["plus_before"]), plus_after=_any(t["amounts"]["plus_after"]),
        idioms=[(re.compile(_words(i["phrase"])), i["group"], i["stance"], i.get("value")) for i in t["idiom"]],
    )


# ---------------------------------------------------------------------------------- things named
@dataclass
class Thing:
    """Something a reply names: ``kind`` is ``wish`` (a group by name), ``any`` (any X),
    ``transport``, ``room``, ``house_rule``, ``stops``, ``place``, ``unknown_place``, ``airline``,
    ``category``, ``cuisine`` or ``amount``; ``value`` what it stands for."""

    kind: str
    value: Any
    start: int
    end: int
    group: str
    plus: bool = False  # an amount added to the budget
    note: str = ""  # for an unknown place: the nearest names


_NUMBER = r"\d[\d,]*(?:\.\d+)?"
#: after a number, a unit that makes it no amount of money ("make it 4 days", "make it 3 people"), or an exponent
_NOT_MONEY = re.compile(r"\s*(?:days?|nights?|weeks?|people|persons?|travell?ers?|adults?|cities|city|stops?|hours?)\b"
                        r"|[e][+-]?\d", re.IGNORECASE)


class _Finder:
    """Every thing a reply names: the longest names first, without overlaps."""

    #: which kind wins a tie between two names of the same length
    PRIORITY = ("idiom", "airline", "category", "cuisine", "place", "unknown_place", "stops", "room", "transport",
                "house_rule", "amount", "any", "wish")

    def __init__(self, t: str, raw: str, spec: TripSpec, db: TravelDB | None):
        self.t, self.raw, self.spec, self.db = t, raw, spec, db  # raw: the same text as typed (capitals)
        self.found: list[Thing] = []
        self.candidates: list[Thing] = []

    def free(self, a: int, b: int) -> bool:
        return not any(x.start < b and a < x.end for x in self.found)

    def add(self, kind: str, value: Any, a: int, b: int, group: str, **kw) -> None:
        self.candidates.append(Thing(kind, value, a, b, group, **kw))

    def pattern(self, kind: str, group: str, rx: str, value: Any) -> None:
        for m in _rx(_words(rx)).finditer(self.t):
            self.add(kind, value, m.start(), m.end(), group)

    def run(self) -> list[Thing]:
        tb = tables()
        names = _names(self.db)
        for a in names["airlines"]:
            self.pattern("airline", G.AIRLINES, r"(?:fly(?:ing)? (?:with |on )?)?" + re.escape(a.lower()), a)
        for c in names["categories"]:
            self.pattern("category", G.ATTRACTION_CATEGORY, re.escape(c.lower()) + "s?", c)
        for c in CUISINES:
            self.pattern("cuisine", G.CUISINE, re.escape(c.lower()) + r"(?: food| cuisine| restaurants?)?", c)
        gaz = self._places()
        for kind, group in (("stops", G.FLIGHT_RULE), ("room", G.ROOM_TYPE), ("transport", G.TRANSPORTATION),
                            ("house_rule", G.HOUSE_RULE)):
            for rx, value in tb.things[kind]:
                self.pattern(kind, group, rx, value)
        self._amounts()
        # "any airline", "any kind of room", "anywhere": the whole wish may go
        for word, group in _group_words():
            self.pattern("any", group, r"any(?: kind of| other| type of)? " + re.escape(word), group)
        self.pattern("any", G.DESTINATION, "anywhere", G.DESTINATION)
        for word, group in _group_words():
            self.pattern("wish", group, re.escape(word), group)
        rank = {k: i for i, k in enumerate(self.PRIORITY)}
        for x in sorted(self.candidates, key=lambda x: (-(x.end - x.start), rank[x.kind], x.start)):
            if self.free(x.start, x.end):
                self.found.append(x)
        if gaz is not None:
            self._unknown_places(gaz)
        return sorted(self.found, key=lambda x: x.start)

    def _want(self) -> str:
        return "state" if alt.kind(self.spec) == "state" else "city"

    def _places(self):
        if self.db is None:
            return None
        from tripsmt.planner.extract.gazetteer import Gazetteer
        from tripsmt.planner.extract.text import Text

        gaz = Gazetteer.from_db(self.db)
        want = self._want()
        for m in gaz.find(Text(self.raw)):
            place = m.of_kind(want)
            if m.fuzzy:  # a near spelling: said, never taken
                near = [p.name for p in m.places]
                self.add("unknown_place", m.surface, m.start, m.end, G.DESTINATION,
                         note=", ".join(near + [n for n in gaz.suggest(m.surface, want) if n not in near]))
            elif place is not None:
                self.add("place", place.name, m.start, m.end, G.DESTINATION)
        return gaz

    def _unknown_places(self, gaz) -> None:
        """A name after a destination cue that the database does not have ("try Denver instead")."""
        cues = _any(["try", "go to", "going to", "how about", "what about", "switch to", "rather go to", "send us to",
                     "send me to", "fly to", "head to", "travel to", "visit", "with", "for", "replace", "swap"])
        want = self._want()
        for m in re.finditer(_words(cues) + r"\s+", self.t):
            name = re.match(r"[a-z][a-z.'-]+(?:\s+[a-z][a-z.'-]+){0,2}", self.t[m.end():])
            if name is None:
                continue
            a = m.end()
            words = name.group(0).split()
            while words and (words[-1] in _STOP or not self.free(a, a + len(" ".join(words)))):
                words.pop()
            if not words or words[0] in _STOP or len(words[0]) < 3:
                continue
            b = a + len(" ".join(words))
            surface = self.raw[a:b]
            self.found.append(Thing("unknown_place", surface, a, b, G.DESTINATION,
                                    note=", ".join(gaz.suggest(surface, want))))

    def _money_at(self, a: int, b: int) -> bool:
        """Is the number at ``a``..``b`` money: not a length or a count ("make it 4 days"), an
        exponent ("$1e308") or below zero ("-$500")?"""
        return not _NOT_MONEY.match(self.t, b) and not self.t[max(0, a - 3):a].rstrip("$ ").endswith("-")

    def _amounts(self) -> None:
        from tripsmt.planner.extract.money import find_amounts
        from tripsmt.planner.extract.text import Text

        tb, t, spec = tables(), self.t, self.spec
        for a in find_amounts(Text(self.raw)):
            digits = re.search(r"\d[\d,.]*", t[a.span.start:a.span.end])
            end = a.span.start + digits.end() if digits else a.span.end
            if not self._money_at(a.span.start + (digits.start() if digits else 0), end):
                continue
            value = a.value * (spec.people_number if a.per == "person" else len(spec.date) if a.per == "day" else 1)
            self.add("amount", value, a.span.start, a.span.end, G.BUDGET, plus=self._plus(a.span.start, a.span.end))
        # a bare number is an amount beside a word of change ("make it 2500", "raise it by 500", "400 more")
        cue = _any(tb.before[SET] + ["by", "extra", "an extra", "another", "add", "plus"])
        for m in re.finditer(rf"{_words(cue)}\s*:?\s*(?P<cur>\$)?(?P<n>{_NUMBER})(?:\s?(?P<k>k)\b)?", t):
            if not self._money_at(m.start("n"), m.end("n")):
                continue
            n = float(m.group("n").replace(",", "")) * (1000 if m.group("k") else 1)
            if n >= 100 or m.group("k") or m.group("cur"):  # "make it $0" is read (and then refused)
                self.add("amount", n, m.start("n"), m.end(), G.BUDGET, plus=self._plus(m.start("n"), m.end()))
        for m in re.finditer(rf"(?<![\w$.,])(?P<n>{_NUMBER})\s+{_words(tb.plus_after)}", t):
            n = float(m.group("n").replace(",", ""))
            if n >= 10 and self._money_at(m.start("n"), m.end("n")):
                self.add("amount", n, m.start("n"), m.end("n"), G.BUDGET, plus=True)
        if any(x.kind == "amount" for x in self.candidates):  # "make it 2500, no, 3000": every amount counts
            for m in re.finditer(rf"(?<![\w$.,#])(?P<n>{_NUMBER})(?![\w.,])", t):
                if float(m.group("n").replace(",", "")) >= 100 and self._money_at(m.start(), m.end()):
                    self.add("amount", float(m.group("n").replace(",", "")), m.start(), m.end(), G.BUDGET)

    def _plus(self, a: int, b: int) -> bool:
        tb = tables()
        return bool(re.search(rf"{_words(tb.plus_before)}\s*$", self.t[:a])
                    or re.match(rf"\s*{_words(tb.plus_after)}", self.t[b:]))


_STOP = frozenset(["any", "some", "every", "all", "no", "not", "the", "a", "an", "my", "our", "it", "that", "this", "there", "instead", "then", "please", "one",
                   "two", "three", "another", "other", "else", "somewhere", "anywhere", "of", "and", "or", "but",
                   "to", "in", "with", "for", "more", "less", "them", "us", "me", "you", "stops", "a stop",
                   "budget", "flights", "flight", "room", "rooms", "home", "now", "later", "fine", "ok", "okay"])


def _names(db: TravelDB | None) -> dict[str, list[str]]:
    if db is None:
        return {"airlines": [], "categories": []}
    return {"airlines": db.airlines(), "categories": db.categories()}


@lru_cache(maxsize=1)
def _group_words() -> tuple[tuple[str, str], ...]:
    pairs = [(w, g.name) for g in G.WISHES.values() for w in g.words if w != "$"]
    return tuple(sorted(pairs, key=lambda p: -len(p[0])))


# ---------------------------------------------------------------------------------- stances
def _stance_before(t: str, start: int, floor: int) -> tuple[str, int] | None:
    """The stance of the longest cue that ends right before ``start`` (little words between)."""
    tb = tables()
    head = t[floor:start]
    best = None
    for s in STANCES:  # anchored at the end, the leftmost match of a stance's cues is its longest
        m = _rx(rf"{_words(_any(tb.before[s]))}(?:\s+{_words(tb.between)})*\s*$").search(head)
        if m and (best is None or m.end() - m.start() > best[2]):
            best = (s, floor + m.start(), m.end() - m.start())
    return None if best is None else (best[0], best[1])


def _stance_after(t: str, end: int, ceiling: int) -> tuple[str, int] | None:
    tb = tables()
    tail = t[end:ceiling]
    best = None
    for s in STANCES:
        for cue in tb.after[s]:
            m = _rx(rf"\s*(?:(?:is|are|would be|will be)\s+)?{_words(cue)}").match(tail)
            if m and (best is None or m.end() > best[1]):
                best = (s, m.end())
    return None if best is None else (best[0], end + best[1])


def _combine(before: str | None, after: str | None) -> str | None:
    """The cue before a thing binds tighter than the one after it: "no flying is fine" is "no flying"."""
    return before if before is not None else after


_CLAUSE = re.compile(r"\s*(?:[,;.!?]+\s*(?:(?:but|and|though|although|however|except|while|whereas|also|plus)\b)?|"
                     r"\b(?:but|though|although|however|except|whereas)\b|\band\b(?=\s+(?:i|we|you|it|the|my|our|"
                     r"keep|flights?|flying|driving|stops?|any|no|not|don'?t|do not|can|could)\b))\s*")


def _clauses(t: str, things: list[Thing]) -> list[tuple[int, int]]:
    """Where clauses begin and end, never inside a thing's name."""
    cuts = [m for m in _CLAUSE.finditer(t) if not any(x.start < m.end() and m.start() < x.end for x in things)]
    bounds, last = [], 0
    for m in cuts:
        if m.start() > last:
            bounds.append((last, m.start()))
        last = m.end()
    if last < len(t):
        bounds.append((last, len(t)))
    return bounds


# ---------------------------------------------------------------------------------- statements
@dataclass
class Statement:
    """One thing the reply says about one wish group: ``op`` is lock, unlock, change or note."""

    group: str
    op: str
    change: Change | None = None
    text: str = ""  # for notes and problems
    said: str = ""  # the words it came from
    then: bool = False  # a lock that keeps the change beside it ("no flying": without flights, and kept)


class _Reading:
    """Statements gathered from a reply, merged per wish group."""

    def __init__(self, spec: TripSpec):
        self.spec = spec
        self.items: list[Statement] = []
        self.problems: list[str] = []

    def lock(self, group: str, said: str) -> None:
        self.items.append(Statement(group, "lock", said=said))

    def unlock(self, group: str, said: str) -> None:
        self.items.append(Statement(group, "unlock", said=said))

    def change(self, group: str, after: Any, text: str, said: str, *, lock: bool = False) -> None:
        before = G.value(self.spec, group)
        if _same(before, after):
            if lock:
                self.lock(group, said)
            else:
                self.items.append(Statement(group, "note", text=f"{_already(group, before)}", said=said))
            return
        self.items.append(Statement(group, "change", Change(group, before, after, text), said=said))
        if lock:
            self.items.append(Statement(group, "lock", said=said, then=True))

    def note(self, group: str, text: str, said: str) -> None:
        self.items.append(Statement(group, "note", text=text, said=said))

    def merged(self, reply: Reply) -> None:
        """Fill ``reply`` with the statements, or set its problem when two disagree."""
        by_group: dict[str, list[Statement]] = {}
        for s in self.items:
            by_group.setdefault(s.group, []).append(s)
        for group, ss in by_group.items():
            ops = {s.op for s in ss}
            changes = {_key(s.change.after) for s in ss if s.change is not None}
            title = G.WISHES[group].title
            kept = {s.op for s in ss if s.op != "lock" or not s.then}
            if "lock" in kept and (ops & {"unlock", "change"}) or len(changes) > 1:
                a, b = ss[0], next(s for s in ss[1:] if s.op != ss[0].op or s.change != ss[0].change)
                reply.problem = (f"that says both {_say(a, title)} and {_say(b, title)}; which do you mean? "
                                 f"(say one, e.g. 'keep {title}')")
                return
            for s in ss:
                if s.op == "lock":
                    reply.locks.add(group)
                elif s.op == "unlock" and "change" not in ops:
                    reply.unlocks.add(group)
                elif s.op == "change" and all(c.group != group for c in reply.changes):
                    reply.changes.append(s.change)
                elif s.op == "note" and not (ops & {"lock", "change", "unlock"}) and s.text not in reply.notes:
                    reply.notes.append(s.text)


def _say(s: Statement, title: str) -> str:
    if s.op == "lock":
        return f"'keep {title}'"
    if s.op == "unlock":
        return f"'{title} may change'"
    if s.change is not None:
        return f"'{s.change.text}'"
    return f"'{s.text}'"


def _key(v: Any) -> str:
    return repr(sorted(v) if isinstance(v, list) else v)


def _same(a: Any, b: Any) -> bool:
    if isinstance(a, list) or isinstance(b, list):
        return sorted(a or []) == sorted(b or [])
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return float(a) == float(b)
    return a == b


def _already(group: str, value: Any) -> str:
    if value is None or value == []:
        return f"{G.WISHES[group].title} already allows that"
    return f"{G.WISHES[group].title} is already {_show(value)}"


def _show(v: Any) -> str:
    return ", ".join(map(str, v)) if isinstance(v, list) else str(v)


# ---------------------------------------------------------------------------------- the reader
def read_reply(text: str, *, spec: TripSpec, options: int, db: TravelDB | None = None,
               feedback: bool = True) -> Reply:
    """Read ``text`` as an answer to a menu of ``options`` suggestions for ``spec``.

    With ``feedback=False`` (the "no feedback" ablation) only yes / no / quit / a number count.
    """
    from tripsmt.planner.extract.text import Text

    tb = tables()
    raw = " ".join(text.replace("’", "'").split())
    t = Text(raw).norm
    reply = Reply(text.strip())
    if not t:
        reply.kind, reply.problem = UNKNOWN, "empty answer"
        return reply
    plain = t.rstrip(".!")
    if tb.acts["help"].fullmatch(t) or tb.acts["help"].fullmatch(plain):
        reply.kind = HELP
        return reply
    if tb.acts["quit"].fullmatch(plain):
        reply.kind = QUIT
        return reply
    if tb.acts["more"].fullmatch(plain) or tb.acts["more"].fullmatch(t):
        reply.kind = MORE
        return reply
    picks = _choice(plain, options)
    if picks is not None:
        return _chosen(reply, picks, options)
    yes, no = tb.acts["yes"].fullmatch(plain), tb.acts["no"].fullmatch(plain)
    if yes and not no:
        if options == 0:
            reply.kind, reply.problem = UNKNOWN, "there is no suggestion to accept"
        else:
            reply.kind, reply.choice = ACCEPT, 1
        return reply
    if no and not yes:
        reply.kind = REJECT
        return reply
    if _both_yes_and_no(plain):
        reply.kind, reply.problem = UNKNOWN, "that says both yes and no; which is it?"
        return reply
    head, rest = _head(t)
    if not feedback:
        if head == "no":
            reply.kind = REJECT
        else:
            reply.kind, reply.problem = UNKNOWN, "answer yes, no, a number or quit"
        return reply
    offset = len(t) - len(rest)
    finder = _Finder(rest, raw[offset:], spec, db)
    reading = _Reading(spec)
    _read(rest, finder, reading, spec)
    reading.merged(reply)
    if reply.problem is None and reading.problems:
        reply.problem = reading.problems[0]
    if reply.problem is not None:
        reply.kind, reply.locks, reply.unlocks, reply.changes, reply.notes = UNKNOWN, set(), set(), [], []
        return reply
    read = bool(reply.locks or reply.unlocks or reply.changes or reply.notes)
    if isinstance(head, int):  # "2, and keep the budget"
        return _chosen(reply, [head], options)
    if head == "no":
        reply.kind = REJECT
    elif reply.changes:
        reply.kind = CHANGE
    elif read:
        reply.kind = PREFER
    else:
        reply.kind, reply.problem = UNKNOWN, UNREAD
    return reply


def _chosen(reply: Reply, picks: list[int], options: int) -> Reply:
    if len(picks) != 1:
        reply.kind, reply.problem = UNKNOWN, (f"that names {len(picks)} suggestions; choose one number"
                                              + (f" (1-{options})" if options > 1 else ""))
        reply.locks, reply.unlocks, reply.changes = set(), set(), []
        return reply
    num = options if picks[0] == -1 else picks[0]
    if not 1 <= num <= options:
        reply.kind = UNKNOWN
        reply.problem = (f"there is no suggestion {num}" + (f" (choose 1-{options})" if options else "")
                         if options else "there is no suggestion to take")
        if num >= 100:
            reply.problem += f"; to change the budget say 'make it {money(num)}'"
        reply.locks, reply.unlocks, reply.changes = set(), set(), []
        return reply
    reply.kind, reply.choice = CHOOSE, num
    return reply


def _num_token() -> str:
    tb = tables()
    words = _any(tb.ordinals)
    return rf"(?<![\w$.,])(?:(?P<d>\d{{1,4}})(?:st|nd|rd|th)?|(?P<w>{words}))(?: one)?(?![\w'-])"


def _choice(t: str, options: int) -> list[int] | None:
    """The menu numbers of a reply that is nothing but numbers and the words around a pick
    ("option 2", "I'll take the first one", "#2 sounds good", "1 or 2"); else None."""
    tb = tables()
    num = re.compile(_num_token())
    picks = []
    rest = t
    for m in reversed(list(num.finditer(t))):
        value = int(m.group("d")) if m.group("d") else tb.ordinals[m.group("w")]
        picks.insert(0, value)
        rest = rest[:m.start()] + " " + rest[m.end():]
    if not picks:
        return None
    glue = _any([tb.frame, tb.filler, tb.yes, "or", "and", "maybe", "either", "then"])
    if re.fullmatch(rf"(?:[\s,.!#:()-]|{_words(glue)})*", rest) is None:
        return None
    if len(picks) > 1 and len(set(picks)) == 1:
        picks = picks[:1]
    return picks


def _both_yes_and_no(t: str) -> bool:
    tb = tables()
    glue = _any([tb.filler, tb.yes, tb.no, "and", "or", "but", "also"])
    only_acts = re.fullmatch(rf"(?:[\s,.!]|{_words(glue)})*", t) is not None
    return only_acts and re.search(_words(tb.yes), t) is not None and re.search(_words(tb.no), t) is not None


def _head(t: str) -> tuple[str | int | None, str]:
    """A yes, no or menu number that opens a longer reply ("no, but …", "ok I can do $2,600",
    "2, and keep the budget"), and the rest."""
    tb = tables()
    m = re.match(rf"(?:{tb.no})(?:[,.!;:]\s*|\s+(?=(?:but|i|we|that|thanks|thank|sorry|not|nothing|none|i'd|i'll|"
                 rf"let'?s|keep|make|try|go|how|what)\b))(?:but\s+)?", t)
    if m:
        return "no", t[m.end():]
    m = re.match(rf"(?:{tb.yes})(?:[,.!;:]\s*|\s+)(?:but\s+)?", t)
    if m and m.end() < len(t):
        return "yes", t[m.end():]
    m = re.match(rf"(?:{tb.frame}\s+)*(?P<n>\d{{1,2}})(?:st|nd|rd|th)?\s*(?:[,;:]|\s+(?:and|but|with|if)\b)\s*", t)
    if m:
        return int(m.group("n")), t[m.end():]
    return None, t


def _read(t: str, finder: _Finder, reading: _Reading, spec: TripSpec) -> None:
    tb = tables()
    for rx, group, stance, value in tb.idioms:
        for m in rx.finditer(t):
            _apply(Thing("wish", value or group, m.start(), m.end(), group), stance, reading, spec, t[m.start():m.end()])
            finder.found.append(Thing("idiom", None, m.start(), m.end(), group))  # its words are taken
    things = [x for x in finder.run() if x.kind != "idiom"]
    _destination_lists(t, things, reading, spec)
    previous: str | None = None
    for a, b in _clauses(t, things):
        inside = [x for x in things if a <= x.start < b]
        clause_stance: str | None = None
        stances: list[str | None] = []
        for i, x in enumerate(inside):
            floor = inside[i - 1].end if i else a
            ceiling = inside[i + 1].start if i + 1 < len(inside) else b
            before = _stance_before(t, x.start, floor)
            after = _stance_after(t, x.end, ceiling)
            s = _combine(before[0] if before else None, after[0] if after else None)
            if s is None and i and _rx(rf"\s*(?:,|and|or|nor|&|/)?\s*(?:{tb.between}\s+)*").fullmatch(t[floor:x.start]):
                s = stances[-1]  # "the destination or the budget": one cue for the list
            stances.append(s)
            if s is not None and clause_stance is None:
                clause_stance = s
        for i, x in enumerate(inside):
            s = stances[i]
            if s is None and clause_stance is not None and x.kind in ("wish", "any"):
                s = clause_stance
            if s is None and previous is not None and _rx(
                    rf"\s*(?:(?:{tb.between}|{tb.filler}|also|too|either)\s+)*").fullmatch(t[a:x.start]) and \
                    _rx(rf"\s*(?:(?:{tb.filler}|also|too|either)\s*)*[.!?]*\s*").fullmatch(t[x.end:b]):
                s = previous  # "keep the room type and the budget": the second clause is only a name
            _apply(x, s, reading, spec, t[x.start:x.end])
        if clause_stance is not None:
            previous = clause_stance


def _destination_lists(t: str, things: list[Thing], reading: _Reading, spec: TripSpec) -> None:
    """"replace Dubai with Paris", "Paris instead of Dubai", "swap Dubai for Paris": for a city
    list, which city goes and which comes; the things used are marked done."""
    places = [x for x in things if x.kind in ("place", "unknown_place")]
    if len(places) < 2:
        return
    patterns = (r"\b(?:replace|swap|switch|change|exchange)\s+(?P<old>.+?)\s+(?:with|for|to|by)\s+(?P<new>.+)$",
                r"(?P<new>.+?)\s+instead of\s+(?P<old>.+)$",
                r"\binstead of\s+(?P<old>.+?)\s*,?\s*(?:go to|try|visit)?\s+(?P<new>.+)$")
    for rx in patterns:
        m = re.search(rx, t)
        if m is None:
            continue
        olds = [x for x in places if m.start("old") <= x.start < m.end("old")]
        news = [x for x in places if m.start("new") <= x.start < m.end("new")]
        if not olds or not news:
            continue
        bad = [x for x in news if x.kind == "unknown_place"]
        if bad:
            return  # the unknown name is reported where it stands
        for x in olds + news:
            x.kind = "done"
        _swap(reading, spec, [x.value for x in olds], [x.value for x in news], t[m.start():m.end()])
        return


def _swap(reading: _Reading, spec: TripSpec, olds: list[str], news: list[str], said: str) -> None:
    k = alt.kind(spec)
    if k != "cities":
        if len(news) == 1 and news[0] != spec.org:
            reading.change(G.DESTINATION, news[0], alt.describe(spec, news[0]), said)
        return
    mine = list(spec.dest)
    olds = [o for o in olds if o in mine]
    news = [n for n in news if n not in mine and n != spec.org]
    if not olds or len(olds) != len(news):
        reading.problems.append(f"which of {', '.join(mine)} should go, and for which city? "
                                f"say e.g. 'replace {mine[-1]} with …'")
        return
    new_list = [news[olds.index(c)] if c in olds else c for c in mine]
    reading.change(G.DESTINATION, new_list, alt.describe(spec, tuple(new_list)), said)


# ---------------------------------------------------------------------------------- meanings
def _apply(x: Thing, stance: str | None, reading: _Reading, spec: TripSpec, said: str) -> None:
    """What a thing with a stance means for the spec."""
    k, g = x.kind, x.group
    if k == "done":
        return
    if k == "unknown_place":
        near = f"; nearest: {x.note}" if x.note else ""
        reading.problems.append(f"{x.value} is not in the database{near}")
        return
    if k == "any":
        _waive(g, reading, spec, said)
        return
    if k == "wish":
        if stance in (KEEP, NEED, REFUSE):
            if g == G.HOUSE_RULE and x.value not in (None, G.HOUSE_RULE) and stance == KEEP:
                reading.lock(g, said)
            elif g != G.CUISINE:
                reading.lock(g, said)
        elif stance == MAY:
            reading.unlock(g, said)
        elif stance == WAIVE:
            if g == G.HOUSE_RULE and x.value not in (None, G.HOUSE_RULE):
                _house_rule(x.value, WAIVE, reading, spec, said)
            else:
                _waive(g, reading, spec, said)
        return
    if k == "amount":  # "make it 3000", "raise it to 3000", "3000 is fine", "up to 3000": the budget is set
        if stance in (WAIVE, REFUSE):
            return
        value = float((spec.budget or 0) + x.value) if x.plus else float(x.value)
        word = "set" if spec.budget is None else "raise" if value > spec.budget else "lower"
        reading.change(G.BUDGET, value, f"{word} the budget to {money(value)}", said, lock=stance in (KEEP, NEED))
        return
    MEANINGS[k](x.value, stance, reading, spec, said)


def _airline(name: str, stance: str | None, reading: _Reading, spec: TripSpec, said: str) -> None:
    old = list(spec.local_constraint.airlines or [])
    if stance in (ALLOW, SET):
        if not old:
            reading.note(G.AIRLINES, "any airline is already fine", said)
        else:
            reading.change(G.AIRLINES, old + [name] if name not in old else old, f"also accept {name}", said)
    elif stance == KEEP or (stance == NEED and name in old):
        reading.lock(G.AIRLINES, said)
    elif stance == NEED:
        reading.change(G.AIRLINES, [name], f"fly only with {name}", said, lock=True)
    elif stance in (WAIVE, REFUSE) and name in old:
        left = [a for a in old if a != name]
        reading.change(G.AIRLINES, left or None, f"no longer insist on {name}" if left else "accept any airline", said)


def _category(name: str, stance: str | None, reading: _Reading, spec: TripSpec, said: str) -> None:
    cats = list(spec.local_constraint.attraction_category or [])
    if stance in (WAIVE, REFUSE) and name in cats:
        left = [c for c in cats if c != name]
        reading.change(G.ATTRACTION_CATEGORY, left or None, f"give up seeing {_article(name)}", said)
    elif stance in (KEEP, NEED) and name in cats:
        reading.lock(G.ATTRACTION_CATEGORY, said)


def _cuisine(name: str, stance: str | None, reading: _Reading, spec: TripSpec, said: str) -> None:
    wanted = spec.local_constraint.cuisine or []
    if stance in (WAIVE, REFUSE) and name in wanted:
        left = [c for c in wanted if c != name]
        reading.change(G.CUISINE, left or None, f"give up {name} food", said)


def _article(word: str) -> str:
    return ("an " if word[:1].lower() in "aeiou" else "a ") + word


def _waive(group: str, reading: _Reading, spec: TripSpec, said: str) -> None:
    """The wish may go: an optional wish is dropped, the budget and the destination may change."""
    if group in (G.BUDGET, G.DESTINATION):
        reading.unlock(group, said)
        return
    if not G.present(spec, group):
        reading.note(group, f"there is no {G.WISHES[group].title.removeprefix('the ')} wish to drop", said)
        return
    old = G.value(spec, group)
    text = DROP_TEXT[group](old) if group in DROP_TEXT else f"drop {G.WISHES[group].title}"
    reading.change(group, None, text, said)


def _place(name: str, stance: str | None, reading: _Reading, spec: TripSpec, said: str) -> None:
    here = spec.dest if isinstance(spec.dest, list) else [spec.dest]
    if name == spec.org:
        reading.problems.append(f"{name} is where the trip starts, so it cannot be the destination")
        return
    if name in here:
        if stance in (KEEP, NEED, ALLOW):
            reading.lock(G.DESTINATION, said)
        elif stance in (MAY, WAIVE, REFUSE):
            reading.unlock(G.DESTINATION, said)
        return
    if stance in (SET, ALLOW, NEED):
        if alt.kind(spec) == "cities" and len(here) > 1:
            reading.problems.append(f"which of {', '.join(here)} should {name} replace? say e.g. "
                                    f"'replace {here[-1]} with {name}'")
            return
        new = [name] if alt.kind(spec) == "cities" else name
        reading.change(G.DESTINATION, new, alt.describe(spec, tuple(new) if isinstance(new, list) else new), said)


_TRANSPORT_WORDS = {"flight": "flights", "self-driving": "self-driving", "taxi": "taxis"}


def _transport(mode: str, stance: str | None, reading: _Reading, spec: TripSpec, said: str) -> None:
    rule = spec.local_constraint.transportation
    if stance in (REFUSE, WAIVE):
        want = {"flight": "no flight", "self-driving": "no self-driving"}.get(mode)
        if want is None:
            reading.note(G.TRANSPORTATION, "taxis cannot be ruled out (a trip's rule can only rule out flights "
                                           "or self-driving)", said)
            return
        text = "travel without flights" if want == "no flight" else "travel without self-driving"
        reading.change(G.TRANSPORTATION, want, text, said, lock=True)
    elif stance in (ALLOW, SET, MAY):
        banned = {"no flight": "flight", "no self-driving": "self-driving"}.get(rule or "")
        if rule == "flight" and mode != "flight" or banned == mode:
            reading.change(G.TRANSPORTATION, None, DROP_TEXT[G.TRANSPORTATION](rule), said)
        else:
            reading.note(G.TRANSPORTATION, f"{_TRANSPORT_WORDS[mode]} are already allowed"
                         if mode != "self-driving" else "self-driving is already allowed", said)
    elif stance == KEEP:
        reading.lock(G.TRANSPORTATION, said)
    elif stance == NEED:
        if mode == "flight":
            reading.change(G.TRANSPORTATION, "flight", "travel by flights only", said, lock=True)
        else:
            reading.note(G.TRANSPORTATION, f"a trip cannot require {_TRANSPORT_WORDS[mode]}; "
                                           "say 'no flights' to rule flights out", said)


#: room types as the sets of rooms they let in
_ROOMS = {"entire room": {"entire"}, "private room": {"private"}, "shared room": {"shared"},
          "not shared room": {"entire", "private"}, None: {"entire", "private", "shared"}}


def _room_of(rooms: set[str]) -> str | None:
    for value, s in _ROOMS.items():
        if s == rooms:
            return value
    return None  # "entire or shared" is no room type a spec can hold: any room


def _room(value: str, stance: str | None, reading: _Reading, spec: TripSpec, said: str) -> None:
    old = spec.local_constraint.room_type
    have = _ROOMS.get(old, _ROOMS[None])
    if stance in (ALLOW, MAY):  # "a private room is fine": let it in too, keep the rest of the rule
        new = _room_of(have | _ROOMS[value])
        if new is None:
            text = DROP_TEXT[G.ROOM_TYPE](old) if old else "accept any room type"
        else:
            text = f"accept {_rooms_text(new)}"
        reading.change(G.ROOM_TYPE, new, text, said)
    elif stance in (REFUSE, WAIVE):
        if value == "not shared room":
            return
        left = have - _ROOMS[value]
        new = _room_of(left or (_ROOMS[None] - _ROOMS[value]))
        reading.change(G.ROOM_TYPE, new, f"look for {_rooms_text(new)}", said, lock=True)
    elif stance == KEEP:
        reading.lock(G.ROOM_TYPE, said)
    elif stance in (NEED, SET):
        reading.change(G.ROOM_TYPE, value, f"look for {_rooms_text(value)}", said, lock=stance == NEED)


def _rooms_text(value: str | None) -> str:
    return {"entire room": "an entire home", "private room": "a private room", "shared room": "a shared room",
            "not shared room": "an entire home or a private room (not a shared room)"}.get(value, "any room type")


def _house_rule(rule: str, stance: str | None, reading: _Reading, spec: TripSpec, said: str) -> None:
    rules = G.house_rules(spec)
    if stance in (WAIVE,) and rule in rules:
        left = [r for r in rules if r != rule]
        text = f"places need not allow {rule}" + (f" (still: {', '.join(left)})" if left else "")
        reading.change(G.HOUSE_RULE, (left if len(left) > 1 else left[0]) if left else None, text, said)
    elif stance in (KEEP, NEED) and rule in rules:
        reading.lock(G.HOUSE_RULE, said)


def _stops(value: str, stance: str | None, reading: _Reading, spec: TripSpec, said: str) -> None:
    rule = spec.local_constraint.flight_rule
    nonstop = value == "nonstop"
    if nonstop and stance == KEEP:
        reading.lock(G.FLIGHT_RULE, said)
    elif (nonstop and stance in (NEED, SET)) or (not nonstop and stance == REFUSE):
        reading.change(G.FLIGHT_RULE, "non-stop", "fly non-stop only", said, lock=True)
    elif (nonstop and stance in (WAIVE, MAY)) or (not nonstop and stance in (ALLOW, MAY)):
        if rule:
            reading.change(G.FLIGHT_RULE, None, DROP_TEXT[G.FLIGHT_RULE](rule), said)
        else:
            reading.note(G.FLIGHT_RULE, "flights with stops are already allowed", said)


#: what a named thing with a stance means, by the kind of thing
MEANINGS = {"place": _place, "transport": _transport, "room": _room, "house_rule": _house_rule, "stops": _stops,
            "airline": _airline, "category": _category, "cuisine": _cuisine}


# ---------------------------------------------------------------------------------- the model's help
def model_readings(spec: TripSpec, options: int, menu: list[str] | None = None) -> list[tuple[str, Reply]]:
    """The readings a model may choose among for a reply the rules could not read: each is a
    short phrase and the :class:`Reply` it stands for. With the menu's texts, a pick names what
    it would change ("take suggestion 1: raise the budget to $1,774")."""
    menu = list(menu or [])

    def pick(i: int) -> str:
        what = menu[i - 1] if i - 1 < len(menu) else ""
        return f"take suggestion {i}" + (f": {what[:1].lower()}{what[1:]}" if what else "")

    out = [(("yes, " + pick(1)) if menu else "yes, take the first suggestion", Reply("", ACCEPT, 1))] if options else []
    out += [("no, none of these", Reply("", REJECT)), ("stop, quit the session", Reply("", QUIT))]
    out += [(pick(i), Reply("", CHOOSE, i)) for i in range(2, options + 1)]
    for g in (G.BUDGET, G.DESTINATION, G.HOUSE_RULE, G.ROOM_TYPE, G.TRANSPORTATION, G.FLIGHT_RULE, G.AIRLINES,
              G.ATTRACTION_CATEGORY):
        if g == G.DESTINATION or G.present(spec, g):
            out.append((f"no, keep {G.WISHES[g].title}", Reply("", REJECT, locks={g})))
    out.append(("something else: ask again", Reply("", UNKNOWN)))
    return out


def read_with_model(text: str, *, spec: TripSpec, options: int, backend, menu_text: str = "",
                    threshold: float = 0.5, menu: list[str] | None = None) -> Reply:
    """Let ``backend`` choose the reading of ``text`` among :func:`model_readings` by scoring each
    (log-probability); a reading below ``threshold`` (probability among the readings) is not used.

    The scores must be one finite number per reading; anything else is the model failing
    (:class:`~tripsmt.planner.llm.errors.GenerationError`), never a reading."""
    import math

    from tripsmt.planner.llm.base import Prompt
    from tripsmt.planner.llm.errors import GenerationError
    from tripsmt.planner.repair.prompts import render

    readings = model_readings(spec, options, menu)
    phrases = [p for p, _ in readings]
    prompt = Prompt("repair/reply", render("repair/reply.j2", menu=menu_text, reply=text, readings=phrases))
    scores = backend.score(prompt, [" " + p for p in phrases])
    values = list(getattr(scores, "logprobs", []) or [])
    if len(values) != len(phrases) or not all(isinstance(v, (int, float)) and math.isfinite(v) for v in values):
        raise GenerationError(f"the model scored {len(values)} readings of {len(phrases)}, or not with numbers")
    probs = scores.probabilities()
    best = max(range(len(phrases)), key=probs.__getitem__)
    chosen = readings[best][1]
    out = Reply(text, chosen.kind, chosen.choice, set(chosen.locks), source="model", label=phrases[best])
    if probs[best] < threshold or chosen.kind == UNKNOWN:
        out.kind, out.choice, out.locks, out.problem = UNKNOWN, None, set(), UNREAD
    return out

"""How many travel: "a group of 3", "party of five", "2ppl", "3 pax", "the three of us", "we're
four", "for two", "my wife and I", "me + 2 coworkers", "my two sisters and I", "2 adults and a
toddler", "a couple + their son", "two couples", "a trio", "solo".

The words are data (``tables/people.toml``: the speaker, relation words and how many people each
is, group words, units that need a number, pets, the words that join a companion phrase). The
request is read as words, and two kinds of evidence are found:

* a **stated total**: "the five of us", "we're 4", "a family of 4", "party of five", "for 2",
  "so 4", "Travelers: 3", "seven ladies including me";
* a **companion phrase**, read as the sum of its parts: "me, my wife and our two kids" = 4,
  "my brother, his wife, their newborn and me" = 4, "traveling w/ 2 friends" = 3 (the speaker
  goes with them), "2 adults + her" = 3; a plural with no number ("my kids") is an unknown
  number unless its ages are listed ("our kids who are 2 and 7"); pets do not count. A relation
  word one slip from the table's ("my freind", "her husbnd") is read as that word.

A stated total wins over a sum (and is uncertain when a phrase names more people than it);
then the longest companion phrase; then a solo word ("just me", "solo"). A bare "I" or "we" never
outvotes a count: only when nothing else is said does a request in the first person singular
read as one traveller (uncertain) and "we" stay missing. A request that names no traveller at
all, in no person (as TravelPlanner's solo requests read), is one traveller by default (marked).
A relation word that no reading accounted for ("my wife and I … kids under 10 with us") makes
the count uncertain: the person is asked.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from tripsmt.planner.extract.lexicon import near_word, table
from tripsmt.planner.extract.numbers import parse_int
from tripsmt.planner.extract.text import Span, Text

_T = table("people")
SPEAKER = frozenset(_T["speaker"])
RELATIONS: dict[str, int | None] = {k: (None if v < 0 else v) for k, v in _T["relations"].items()}
UNITS = frozenset(_T["units"]["words"])
GROUPS: dict[str, int] = dict(_T["groups"])
GROUP_OF = frozenset(_T["group_of"]["words"])
PETS = frozenset(_T["pets"]["words"])
FILLERS = frozenset(_T["fillers"]["words"])
JOINS = frozenset(_T["joins"]["words"])
SOLO = tuple(_T["solo"]["phrases"])
NOT_RELATIONS = frozenset(_T["not_relations"]["words"])
TOTAL_UNITS = frozenset(_T["units"]["everyone"])
#: verbs before a companion phrase that take the speaker along ("I'm taking my mom, my aunt and my grandma")
TAKE = frozenset(_T["units"]["take"])
_FUZZY_POOL = tuple(w for w in RELATIONS if w.isalpha() and len(w) >= 5)

#: words after a number that make it something other than people
NOT_PEOPLE = frozenset({
    "day", "days", "night", "nights", "city", "cities", "week", "weeks", "hour", "hours", "stop", "stops",
    "destination", "destinations", "dollar", "dollars", "bucks", "k", "grand", "am", "pm", "miles", "mile", "km",
    "minutes", "year", "years", "month", "months", "star", "stars", "bedroom", "bedrooms", "room", "rooms", "beds",
    "bed", "usd", "percent", "nd", "rd", "th", "st", "weekends", "times", "meals", "restaurants", "attractions",
})
_AGE_AFTER = re.compile(r"^(?:year-old|year-olds|yr-old|yo|y/o|years?(?:\s+old)?|yrs?(?:\s+old)?|months?(?:\s+old)?|"
                        r"month-old|mo)$")
_WE_ARE = {("we", "are"), ("we're",), ("we", "re"), ("we'll", "be"), ("we", "will", "be"), ("there", "are"),
           ("there", "will", "be"), ("there'll", "be"), ("there're",), ("we're", "a", "group", "of"), ("we", "are", "a")}
_TOKEN = re.compile(r"w/|\d+(?:[.,]\d+)*|[a-z]+(?:['-][a-z]+)*|[+&,()$:=?]|[.;!]")
_NUMBER_WORD = re.compile(r"^(?:zero|one|two|three|four|five|six|seven|eight|nine|ten|eleven|twelve|thirteen|fourteen|"
                          r"fifteen|sixteen|seventeen|eighteen|nineteen|twenty|thirty|forty|fifty)(?:-\w+)?$")
_CLAUSE_END = frozenset({".", ";", "!", "?", ":"})


@dataclass
class PeopleReading:
    value: int | None
    span: Span | None
    uncertain: bool = False
    note: str | None = None
    default: bool = False  # not read from the text: the rule for a request that names no traveller
    spans: list[Span] = field(default_factory=list)  # every stretch of the request the reading accounts for


@dataclass
class _Tok:
    w: str
    start: int
    end: int


@dataclass
class _Item:
    n: int | None  # people (None: unknown)
    start: int  # token indexes
    end: int
    kind: str  # "speaker" | "relation" | "count" | "group" | "pet" | "pronoun" | "total"
    relation: str | None = None
    numbered: bool = False  # a number in front ("5 friends")


@dataclass
class _Phrase:
    items: list[_Item]
    start: int
    end: int
    implied_speaker: bool = False  # "traveling with my sister": the speaker goes too
    includes_speaker: bool = False  # "seven ladies including me"

    @property
    def total(self) -> int | None:
        if any(i.n is None for i in self.items if i.kind != "speaker"):
            return None
        n = sum(i.n for i in self.items if i.kind != "speaker")
        speaker = any(i.kind == "speaker" for i in self.items) or self.implied_speaker
        return n + (1 if speaker and not self.includes_speaker else 0)

    @property
    def counts(self) -> bool:
        """A phrase that says how many travel (not "my brother lives there")."""
        people = [i for i in self.items if i.kind != "pet"]
        if self.implied_speaker or len(people) >= 2 or (people and any(i.kind == "speaker" for i in self.items)
                                                         and len(self.items) >= 2):
            return True
        return len(people) == 1 and (people[0].kind in ("count", "group", "total") or people[0].numbered)


def _tokens(s: str) -> list[_Tok]:
    return [_Tok(m.group(0), m.start(), m.end()) for m in _TOKEN.finditer(s)]


def _number(toks: list[_Tok], i: int) -> tuple[int | None, int]:
    """A number at token ``i`` ("2", "two", "twenty one", "a dozen"): its value and the tokens it takes."""
    w = toks[i].w
    if re.fullmatch(r"\d+", w):
        if i > 0 and toks[i - 1].w == "$":
            return None, 0
        return int(w), 1
    if w == "a" and i + 1 < len(toks) and toks[i + 1].w == "dozen":
        return 12, 2
    if not _NUMBER_WORD.match(w):
        return None, 0
    j = i + 1
    while j < len(toks) and _NUMBER_WORD.match(toks[j].w) and j - i < 3:
        j += 1
    while j > i:
        n = parse_int(" ".join(t.w for t in toks[i:j]))
        if n is not None:
            return n, j - i
        j -= 1
    return None, 0


def _phrase_at(toks: list[_Tok], i: int, table_: dict[tuple[str, ...], int]) -> tuple[tuple[str, ...], int] | None:
    for n in (4, 3, 2):
        key = tuple(t.w for t in toks[i:i + n])
        if len(key) == n and key in table_:
            return key, n
    return None


def _relation(word: str, after_filler: bool) -> str | None:
    if word in RELATIONS:
        return word
    if word.endswith("'s") and word[:-2] in RELATIONS:
        return None  # "my sister's place": a possessive, not a traveller
    if after_filler and word not in NOT_RELATIONS:
        return near_word(word, _FUZZY_POOL, not_words=NOT_RELATIONS)
    return None


_MULTI_REL = {tuple(k.split()): v for k, v in RELATIONS.items() if " " in k}


def _ages(toks: list[_Tok], j: int) -> tuple[list[int], int]:
    """Ages after a companion ("who's 17", "(ages 10 and 12)", "who are 2 and 7", "(2, 5, 7)"): the ages
    and the index after them."""
    k = j
    paren = k < len(toks) and toks[k].w in ("(", ",") and k + 1 < len(toks) and (
        toks[k + 1].w in ("ages", "age", "aged", "she's", "he's", "they're", "both") or re.fullmatch(r"\d+", toks[k + 1].w))
    if paren:
        k += 1
    if k < len(toks) and toks[k].w in ("who's", "who", "ages", "age", "aged", "she's", "he's", "they're", "both"):
        k += 1
        if k < len(toks) and toks[k].w in ("is", "are", "aged"):
            k += 1
    elif not paren:
        return [], j
    ages: list[int] = []
    while k < len(toks):
        w = toks[k].w
        if re.fullmatch(r"\d{1,2}", w):
            ages.append(int(w))
            k += 1
        elif w in (",", "and", "&") and ages:
            k += 1
        elif _AGE_AFTER.match(w) and ages:
            k += 1
        else:
            break
    if not ages:
        return [], j
    if paren and k < len(toks) and toks[k].w == ")":
        k += 1
    while ages and toks[k - 1].w in (",", "and", "&"):
        k -= 1
    return ages, k


def _item_at(toks: list[_Tok], i: int, after_join: bool) -> _Item | None:
    """One traveller phrase at token ``i``: the speaker, "my two daughters", "2 adults", "a couple", "her"."""
    j = i
    w = toks[j].w
    if w in SPEAKER:
        return _Item(None, i, i + 1, "speaker")
    if w in ("her", "him") and after_join and not (j + 1 < len(toks) and (
            toks[j + 1].w in FILLERS or _relation(toks[j + 1].w, True) or _number(toks, j + 1)[1])):
        return _Item(1, i, i + 1, "pronoun")
    if w == "both" and tuple(t.w for t in toks[j:j + 3]) == ("both", "of", "us"):
        return _Item(2, i, i + 3, "group")
    num = None
    filler = False
    while j < len(toks):
        w = toks[j].w
        n, used = _number(toks, j) if num is None else (None, 0)
        if used:
            after = toks[j + used].w if j + used < len(toks) else ""
            if _AGE_AFTER.match(after) or (after == "years" and toks[j + used + 1:j + used + 2]
                                           and toks[j + used + 1].w == "old"):
                j += used + 1 + (after == "years")  # "my 5-year-old grandson": an age
                filler = True
                continue
            if after in NOT_PEOPLE or after in (":", "/", "-", "$", "."):
                return None
            if w == "a" and used == 1:  # "a" alone is no number
                j += 1
                filler = True
                continue
            num, j = n, j + used
            continue
        if w.endswith("'s") and w[:-2] in RELATIONS:
            j += 1  # "his brother's girlfriend"
            filler = True
            continue
        nxt = toks[j + 1].w if j + 1 < len(toks) else ""
        if w in FILLERS and w != "two" and not ((w in RELATIONS or w in UNITS) and not (_relation(nxt, True) or nxt in UNITS)):
            j += 1
            filler = True
            if j - i > 4:
                return None
            continue
        multi = _phrase_at(toks, j, _MULTI_REL)
        if multi:
            key, used = multi
            per = RELATIONS[" ".join(key)]
            return _Item(num if num is not None else per, i, j + used, "relation", " ".join(key))
        rel = _relation(w, filler or num is not None)
        if rel is not None:
            per = RELATIONS[rel]
            ages, k = _ages(toks, j + 1)
            n = num if num is not None else per
            if n is None and ages:
                n = len(ages)  # "our kids who are 2 and 7"
            return _Item(n, i, k if ages else j + 1, "relation", rel, numbered=num is not None)
        if w in GROUPS:
            size = GROUPS[w]
            k = j + 1
            if k + 1 < len(toks) and toks[k].w == "of":
                # "a pair of retired teachers", "a quartet of musicians"; "a couple of days" is no one
                tail = [t.w for t in toks[k + 1:k + 4]]
                ends = [n for n, x in enumerate(tail) if x in UNITS or _relation(x, True) or x == "us"
                        or (x.endswith("s") and x not in NOT_PEOPLE and len(x) > 3)]
                if any(x in NOT_PEOPLE for x in tail[:(ends[0] + 1) if ends else 2]):
                    return None
                if ends:
                    k += 2 + ends[0]
                elif w in ("couple", "pair"):
                    return None
            return _Item(size * (num or 1), i, k, "group")
        if num is not None and w in TOTAL_UNITS:
            return _Item(num, i, j + 1, "total")  # "4 people", "2ppl", "3 pax": everyone
        if num is not None and (w in UNITS or (w == "of" and j + 1 < len(toks) and toks[j + 1].w == "us")):
            return _Item(num, i, j + (2 if w == "of" else 1), "count")
        if w in PETS and (filler or num is not None):
            return _Item(0, i, j + 1, "pet")
        if num is not None and after_join and j == i + 1 and (
                j >= len(toks) or toks[j].w in JOINS or toks[j].w in _CLAUSE_END or toks[j].w in (")", "$")):
            return _Item(num, i, j, "count")  # "me + 1", "me and 2"
        if num is not None and w not in FILLERS and j == i + 1 and filler is False and w.isalpha() and \
                j + 1 < len(toks) and toks[j + 1].w in UNITS:
            j += 1  # "4 college friends": one free word before the unit
            continue
        return None
    return None


def _join_at(toks: list[_Tok], i: int) -> int:
    """How many tokens of joining words start at ``i`` ("and", ", and", "+", "w/", "along with")."""
    j = i
    while j < len(toks):
        w = toks[j].w
        two = " ".join(t.w for t in toks[j:j + 2])
        if two in JOINS:
            j += 2
        elif w in JOINS or w in (")", "("):
            j += 1
        else:
            break
    return j - i


def _phrases(toks: list[_Tok]) -> list[_Phrase]:
    out: list[_Phrase] = []
    i = 0
    while i < len(toks):
        lead = _join_at(toks, i)
        item = _item_at(toks, i + lead, False) if i + lead < len(toks) else None
        if item is None:
            i += max(1, lead)
            continue
        lead_words = {t.w for t in toks[i:i + lead]}
        implied = bool(lead_words & {"with", "w/"}) or (lead == 0 and i > 0 and toks[i - 1].w in TAKE)
        items = [item]
        j = item.end
        while j < len(toks):
            n = _join_at(toks, j)
            if not n or j + n >= len(toks):
                break
            nxt = _item_at(toks, j + n, True)
            if nxt is None:
                break
            items.append(nxt)
            j = nxt.end
        includes = False
        tail = [t.w for t in toks[j:j + 3]]
        if tail[:2] in (["including", "me"], ["counting", "me"], ["me", "included"], ["incl", "me"],
                        ["including", "myself"], ["myself", "included"]):
            includes, j = True, j + 2
        ph = _Phrase(items, items[0].start, j, includes_speaker=includes)
        if implied and not any(x.kind == "speaker" for x in items):
            ph.implied_speaker = True
            ph.start = i
        prev = out[-1] if out else None
        if (prev is not None and ph.implied_speaker and any(x.kind == "speaker" for x in prev.items)
                and ph.start - prev.end <= 4 and not any(t.w in _CLAUSE_END for t in toks[prev.end:ph.start])):
            # "me and my wife are taking our two kids": the companions join the writer's group
            out[-1] = _Phrase(prev.items + items, prev.start, j, includes_speaker=prev.includes_speaker)
        else:
            out.append(ph)
        i = j
    return out


def _totals(toks: list[_Tok], phrases: list[_Phrase]) -> list[tuple[int, int, int, str]]:
    """Stated totals: (count, first token, end token, kind)."""
    out: list[tuple[int, int, int, str]] = []
    words = [t.w for t in toks]
    starts = {p.start: p for p in phrases}

    def number_at(j: int) -> tuple[int | None, int]:
        if j >= len(toks):
            return None, 0
        if words[j] == "the":
            n, used = number_at(j + 1)
            return n, used + 1 if used else 0
        n, used = _number(toks, j)
        if not used:
            return None, 0
        after = words[j + used] if j + used < len(words) else ""
        if after in NOT_PEOPLE or _AGE_AFTER.match(after) or after in ("-", "/", "to") or (after == "of" and not (
                j + used + 1 < len(words) and words[j + used + 1] == "us")):
            return None, 0
        return n, used

    for i in range(len(toks)):
        w = words[i]
        # "the three of us", "all 4 of us"
        n, used = _number(toks, i)
        if used and words[i + used:i + used + 2] == ["of", "us"]:
            out.append((n, i - (1 if i and words[i - 1] in ("the", "all") else 0), i + used + 2, "of us"))
            continue
        # "we're 4", "there are five of us", "we're two adults and a toddler"
        for key in _WE_ARE:
            if tuple(words[i:i + len(key)]) == key:
                j = i + len(key)
                ph = starts.get(j)
                if ph is not None and ph.counts and ph.total is not None:
                    out.append((ph.total, i, ph.end, "we are"))
                    break
                n, used = number_at(j)
                if used and (j + used >= len(words) or words[j + used] not in UNITS):
                    out.append((n, i, j + used, "we are"))
                break
        # "a family of 4", "party of five", "group of 3 friends"
        if w in GROUP_OF and i + 1 < len(words) and words[i + 1] == "of":
            n, used = number_at(i + 2)
            if used:
                end = i + 2 + used
                if end < len(words) and (words[end] in UNITS or _relation(words[end], True)):
                    end += 1
                out.append((n, i, end, "group of"))
        # "for 2", "so 4", "total of 5"
        if w in ("for", "so", "of") and (w != "of" or (i and words[i - 1] == "total")):
            n, used = number_at(i + 1)
            if used:
                nxt = words[i + 1 + used] if i + 1 + used < len(words) else ""
                if nxt not in UNITS and not _relation(nxt, True) and nxt not in ("more", "to", "-", "of", "or") \
                        and not re.fullmatch(r"\d+", nxt):
                    out.append((n, i, i + 1 + used, w))
        # "Travelers: 2", "party size 3", "pax: 4"
        if w in ("travelers", "travellers", "people", "persons", "guests", "pax", "adults", "headcount", "size") \
                and i + 1 < len(words):
            j = i + 1 + (words[i + 1] in (":", "="))
            if j > i + 1 or w in ("size", "headcount"):
                n, used = number_at(j)
                if used:
                    out.append((n, i, j + used, "travellers:"))
        # "5 in total", "4 total"
        n, used = number_at(i)
        if used and words[i + used:i + used + 2] in (["in", "total"], ["total"]) and (i == 0 or words[i - 1] != "$"):
            if not (i + used + 1 < len(words) and words[i + used + 1] in ("budget", "dollars", "usd")):
                out.append((n, i, i + used + (2 if words[i + used] == "in" else 1), "in total"))
    for p in phrases:
        people = [x for x in p.items if x.kind != "pet"]
        if len(people) == 1 and people[0].kind == "total":
            out.append((people[0].n, p.start, p.end, "n people"))
    out = [t for t in out if t[0] is not None and 0 < t[0] <= 50]
    # "two of us are vegetarian" beside "there are five of us": a part of the group, not its size
    strong = [t for t in out if t[3] != "of us" or not _subset(words, t[2])]
    return sorted(strong or out, key=lambda t: t[1])


def _subset(words: list[str], end: int) -> bool:
    return end < len(words) and words[end] in ("are", "is", "have", "eat", "don't", "can't", "will", "would", "need",
                                                "prefer", "like", "love", "hate", "want")


def _quote(text: Text, toks: list[_Tok], a: int, b: int) -> str:
    return text.quote(toks[a].start, toks[b - 1].end)


def find_people(text: Text) -> PeopleReading:
    """The traveller count (see the module docstring)."""
    s = text.norm
    toks = _tokens(s)
    if not toks:
        return PeopleReading(1, None, True, "the request names no traveller: planning for one traveller (confirm)",
                             default=True)
    phrases = _phrases(toks)
    totals = _totals(toks, phrases)
    counted = [p for p in phrases if p.counts]

    def span(a: int, b: int) -> Span:
        return Span(toks[a].start, toks[b - 1].end)

    reading: PeopleReading | None = None
    used: list[tuple[int, int]] = []
    if totals:
        values = {t[0] for t in totals}
        n, a, b, _kind = totals[0]
        uncertain, note = False, None
        if len(values) > 1:
            best = max(totals, key=lambda t: (t[3] in ("group of", "we are", "of us", "in total", "n people"), t[1]))
            n, a, b = best[0], best[1], best[2]
            shown = ", ".join(repr(_quote(text, toks, t[1], t[2])) for t in totals)
            uncertain, note = True, f"the request gives different counts: {shown}"
        over = [p for p in counted if p.total is not None and p.total > n and not (p.start >= a and p.end <= b)]
        if over and not uncertain:
            uncertain = True
            note = f"{_quote(text, toks, over[0].start, over[0].end)!r} names more people than {n}"
        reading = PeopleReading(n, span(a, b), uncertain, note)
        used = [(t[1], t[2]) for t in totals] + [(p.start, p.end) for p in counted]
    elif counted:
        best = max(counted, key=lambda p: (len([i for i in p.items if i.kind != "pet"]) + p.implied_speaker,
                                           p.total or 0))
        sp = span(best.start, best.end)
        used = [(p.start, p.end) for p in counted]
        if best.total is None:
            reading = PeopleReading(None, sp, True, f"{text.quote_span(sp)!r} does not say how many people")
        else:
            others = {p.total for p in counted if p is not best and p.total is not None and p.total != best.total}
            note = None
            if others:
                note = "the request names travellers in more than one way: " + ", ".join(
                    repr(_quote(text, toks, p.start, p.end)) for p in counted)
            reading = PeopleReading(best.total, sp, bool(others), note)
            speaker = best.implied_speaker or best.includes_speaker or any(i.kind == "speaker" for i in best.items)
            plural = _WE.search(s)
            if best.implied_speaker and plural and not others and not any(i.kind in ("total", "group") for i in best.items):
                # "we're taking our two kids": the writer's side is "we", of no stated size
                reading.uncertain = True
                reading.note = (f"{text.quote_span(sp)!r} with {text.quote(plural.start(), plural.end())!r}: "
                                "how many are 'we'?")
            if not speaker and not others and _SINGULAR.search(s) and not any(i.kind == "total" for i in best.items):
                # "booking for my wife and our son": does the writer travel too?
                reading.uncertain = True
                reading.note = f"{text.quote_span(sp)!r} does not say whether the writer travels too"
    if reading is None:
        m = re.search(r"\b(?:" + "|".join(re.escape(x) for x in SOLO) + r")\b", s)
        if m:
            return PeopleReading(1, Span(m.start(), m.end()), spans=[Span(m.start(), m.end())])
        return _pronouns(text)
    reading.spans = [span(a, b) for a, b in used]
    if totals:
        return reading  # a stated total includes whoever else the request mentions ("a family of 4 … the kids")
    return _unaccounted(text, toks, reading, phrases, used)


def _unaccounted(text: Text, toks: list[_Tok], reading: PeopleReading, phrases: list[_Phrase],
                 used: list[tuple[int, int]]) -> PeopleReading:
    """A companion the reading did not count ("kids under 10 with us" beside "my wife and I") makes it uncertain."""
    if reading.uncertain or reading.value is None:
        return reading
    counted = {i.relation for p in phrases for i in p.items if any(a <= p.start and p.end <= b for a, b in used)}
    for k, t in enumerate(toks):
        if any(a <= k < b for a, b in used):
            continue
        prev = toks[k - 1].w if k else ""
        rel = _relation(t.w, prev in FILLERS)
        if rel is None or rel in counted or prev in ("no", "without", "not"):
            continue
        if k + 1 < len(toks) and toks[k + 1].w in ("under", "over", "aged", "ages", "age", "allowed", "welcome", "friendly"):
            if not re.search(r"\b(?:with us|coming|too|as well|along)\b", text.norm[t.end:t.end + 40]):
                continue  # "kids under 10 welcome" speaks of a rule; "kids under 10 with us" travel
        note = f"{text.quote(t.start, t.end)!r} travel too but are not counted in {text.quote_span(reading.span)!r}"
        return PeopleReading(reading.value, reading.span, True, note, spans=reading.spans)
    return reading


_WE = re.compile(r"\b(?:we|us|we're|we'd|we'll|we've|ourselves)\b")
_SINGULAR = re.compile(r"\b(?:i|me|my|myself|i'm|i'd|i'll|i've|mine)\b")
_PLURAL = re.compile(r"\b(?:we|us|our|ours|ourselves|we're|we'd|we'll|we've|they|their|them|each|apiece|"
                     r"per (?:person|head|traveller|traveler)|a head|everyone|everybody|all of us)\b")


def _pronouns(text: Text) -> PeopleReading:
    """No count and no companion: "I" alone reads as one (uncertain), "we" alone stays missing."""
    s = text.norm
    sing, plur = _SINGULAR.search(s), _PLURAL.search(s)
    if sing and not plur:
        return PeopleReading(1, Span(sing.start(), sing.end()), True,
                             f"no traveller count; read as 1 from {text.quote(sing.start(), sing.end())!r}")
    if plur:
        return PeopleReading(None, None, False, f"the request says {text.quote(plur.start(), plur.end())!r} but not how many")
    return PeopleReading(1, None, True, "the request names no traveller: planning for one traveller (confirm)", default=True)

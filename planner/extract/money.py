"""The budget: "$7,900", "2.5k", "3 grand", "a grand", "seven thousand nine hundred dollars", "USD 2,000",
"1.500 dollars" (European), "budget 1300", "2,200 all in", "600 tops", "700ish", "$600 each" / "300/person"
/ "each of us has $350" (times the travellers), "$300 a day" (times the days), "100 pp per day" (both),
"$150 a night" (times the nights, asked), "$1,200-$1,500" / "between 1500 and 2000" / "1200-1500" (the
upper end), "she says 2 grand … let's just say 2.5k" (the later one), "£1,500, roughly $2,000" (the
dollars).

The words are data (``tables/money.toml``). An amount counts only with a currency word or sign, a
thousands word, a per-person or per-day word, or beside a budget word: such a number is money, never a
year or a day. With ``taken`` (the spans every other reader accounted for), a bare number of 100 or more
that nothing else explains is the budget: with confidence when it is the only one and stands by itself
("boise to salt lake, 3/27-3/29, 900", "2 ppl 800 we want a whole apt"), to confirm otherwise. The price of
a part of the trip ("$600 per couple", "$1,500 for the hotel"), a foreign amount alone, a rough one ("a
couple grand") and a tiny one are asked. "No budget limit" leaves the budget missing (and says so).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from tripsmt.planner.extract.lexicon import alternation, near_word, table
from tripsmt.planner.extract.numbers import AMOUNT_DIGITS, TENS, UNITS, WORDNUM, parse_amount
from tripsmt.planner.extract.people import RELATIONS
from tripsmt.planner.extract.text import Span, Text

_T = table("money")
MIN_UNMARKED = _T["cues"]["min_unmarked"]
FOREIGN = _T["currency"]["foreign"]
_THOUSANDS = alternation(_T["currency"]["thousands"], boundary=False) + r"\b"
#: an amount: digits ("1,500", "1 200" before a currency word), or words ("fourteen hundred")
_N = rf"(?P<n>{AMOUNT_DIGITS}|\b{WORDNUM}\b)"
_AMOUNT = rf"{_N}(?:\s?(?P<k>{_THOUSANDS}))?"
_CUR_BEFORE = re.compile(r"(?P<cur>" + "|".join(re.escape(c) if not c.isalpha() else rf"\b{c}" for c in
                                                _T["currency"]["before"]) + rf")\s?{_AMOUNT}")
#: "1 200 USD": thousands set off by a space, before a currency word; never a date's last digits ("3/11-3/13 300
#: bucks" is 300)
_AMOUNT_SPACED = rf"(?P<n>(?<![\d/.:-])\d{{1,3}}(?: \d{{3}})+(?!\d)|{AMOUNT_DIGITS}|\b{WORDNUM}\b)(?:\s?(?P<k>{_THOUSANDS}))?"
_CUR_AFTER = re.compile(rf"{_AMOUNT_SPACED}\s?(?P<cur>" + "|".join(
    re.escape(c) + (r"\b" if c.isalpha() else "") for c in _T["currency"]["after"]) + ")")
#: "3 grand Canadian", "2300 US": words that mark a big amount only
_CUR_AFTER_BIG = re.compile(rf"{_AMOUNT_SPACED}\s?(?P<cur>" + alternation(_T["currency"]["after_big"], boundary=False)
                            + r")(?![a-z])")
#: "3k", "2.5k", "three grand", "six thousand": a thousands word marks money by itself
_MORE_WORDS = r"(?![\s-]+(?:and[\s-]+)?(?:" + "|".join([*UNITS, *TENS, "hundred"]) + r")\b)"
_K = re.compile(rf"(?P<n>{AMOUNT_DIGITS}|\b{WORDNUM}\b)\s?(?P<k>{_THOUSANDS}){_MORE_WORDS}")
_BETWEEN = alternation(_T["cues"]["between"])
_CUE_AMOUNT = re.compile(alternation(_T["cues"]["before"]) + rf"(?:\s*{_BETWEEN})*[\s:~]*{_AMOUNT}")
_A_GRAND = re.compile(r"\ba\s+(?:(?P<q>couple(?:\s+of)?|few)\s+)?(?:grand|thousand)\b(?!\s+(?:dollars|bucks)?\s*\d)")
#: what may follow a budget word before its amount ("… is about 1200")
_AFTER_CUE = re.compile(rf"(?:\s*{_BETWEEN})*[\s:~]*{_AMOUNT}")
#: budget words a slip of the keyboard away ("budgte", "buget"), and everyday words they must not be read from
_TYPO_CUES = ("budget",)
_NOT_CUES = frozenset({"budge", "budged", "bugs", "buggy", "fudge", "nudge", "gadget", "midget"})
_AMOUNT_CUE = re.compile(rf"{_AMOUNT}\s+" + alternation(_T["cues"]["after"]))
def _after(words) -> str:
    return r"(?:" + alternation(words, boundary=False) + r")(?![a-z])"


#: thousands and a half: "two and a half grand", "two n a half grand", "2-and-a-half k", "a grand and a half", "half a grand"
_HALF = re.compile(rf"(?:(?P<n>\d+|\b{WORDNUM})[\s-]+(?:and|n|'n'|&)[\s-]+a[\s-]+half[\s-]*{_THOUSANDS}"
                   rf"|\b(?P<one>a|one)\s+{_THOUSANDS}\s+and\s+a\s+half\b|\bhalf\s+a\s+{_THOUSANDS})"
                   r"(?:\s*(?:dollars|bucks|usd))?")
#: thousands, then the hundreds in digits: "2 thousand 500 dollars", "3 thousand and 200"
_K_AND = re.compile(rf"(?P<n>\b\d{{1,3}}|\b{WORDNUM})\s+thousands?\s+(?:and\s+)?(?P<r>\d{{1,3}})(?![\d,.]\d)(?![a-z])")
#: after a slash ("$1200/per person", "150 / night")
_SLASH = {"person": r"(?:person|pp|ppl|head|pax|adult|traveler|traveller|guest)", "day": r"(?:day|diem)",
          "night": r"(?:night|nite)"}
#: a word for one traveller: "per girl", "a man", "/guy" make an amount per person, whatever the word
_ONE_TRAVELLER = sorted({*_T["per_person"]["one_traveller"], *(w for w, n in RELATIONS.items() if n == 1 and w.isalpha())},
                        key=len, reverse=True)
_PER_ONE = r"(?:(?:per|a|an)\s+|/\s*)" + alternation(_ONE_TRAVELLER, boundary=False) + r"(?![a-z])"
#: what an amount is for, by the words right after it: each traveller, each day, each night
_PER_AFTER = {"person": rf"(?:{_after(_T['per_person']['after'])}|{_PER_ONE})", "day": _after(_T["per_day"]["after"]),
              "night": _after(_T["per_night"]["after"])}
_PER_COUPLE = re.compile(r"\s*" + _after(_T["per_couple"]["after"]))
_PER_PERSON_BEFORE = re.compile(alternation(_T["per_person"]["before"]))
_PER_LENGTH_BEFORE = {"day": re.compile(alternation(_T["per_day"]["before"])),
                      "night": re.compile(alternation(_T["per_night"]["before"]))}
#: "600 each", "200 a day", "150/night": a per-person or per-day word marks a number as money by itself
_PER_AMOUNT = re.compile(rf"{_AMOUNT}\s*(?:{'|'.join(_PER_AFTER.values())}|{_after(_T['per_couple']['after'])}|/\s*(?:per\s+)?(?:{'|'.join(_SLASH.values())})(?![a-z]))")
#: the smallest number read as money from a per-day or per-night word alone ("3 meals a day" is none)
MIN_PER_DAY = 20
_CEILING = re.compile(alternation(_T["cues"]["ceiling"]) + r"\W*$")
_CEILING_AFTER = re.compile(r"\s*" + alternation(_T["cues"]["ceiling"]))
_FINAL = re.compile(alternation(_T["final"]["words"], boundary=False) + r"[^.;!?]{0,12}$")
_NO_BUDGET = re.compile(alternation(_T["none"]["phrases"]))
_NOT_MONEY_AFTER = re.compile(r"^\s*(?:" + alternation(_T["not_money_after"]["words"], boundary=False) + r")(?![a-z])")
#: words after a small number that count things, not dollars ("2 dogs", "3 bedrooms"); after a big one they are
#: the next words ("800 dogs r coming": 800, and the dogs come)
_SMALL_COUNT_AFTER = re.compile(r"^\s*(?:" + alternation(_T["not_money_after"]["small_counts"], boundary=False)
                                + r")(?![a-z])")
_NOT_MONEY_BEFORE = re.compile(r"(?<![a-z])(?:" + alternation(_T["not_money_after"]["before"], boundary=False)
                               + r")\s*$")
_RANGE = re.compile(r"^\s*(?:-|to|and|or|\u2013)\s*$")
_APPROX = _after(_T["approx"]["after"])
#: a number no money word marks: "900", "1,200", "1.500", "fifteen hundred", a range "1200-1500" (its upper end),
#: "700ish", "~900"
_BARE_N = r"(?:\d{1,3}(?:,\d{3})+|\d{1,3}(?:\.\d{3})+|\d{3,6})"
_BARE = re.compile(rf"(?<![\d/.:$-])(?P<approx>~\s?)?\b(?P<n>{_BARE_N})(?:\s?(?:-|to|\u2013)\s?(?P<hi>{_BARE_N}))?"
                   rf"(?P<ish>\s?{_APPROX})?(?![/.:-]?\d)(?![a-z])|\b(?P<w>{WORDNUM})\b")


@dataclass
class Amount:
    value: float
    span: Span
    marked: bool  # a currency sign or word, or a budget word beside it
    per: str | None = None  # "person" | "day"
    foreign: str | None = None  # "pounds" / "euros": read as dollars, noted
    note: str | None = None
    vague: bool = False  # "a couple grand": a rough amount, asked


@dataclass
class BudgetReading:
    value: float | None
    span: Span | None
    uncertain: bool = False
    note: str | None = None
    per: str | None = None  # the amount is per person / per day: the caller multiplies
    amount: float | None = None  # the amount as written
    refused: str | None = None  # an amount that no budget can be ("-$500", "$1e308"): the caller asks
    past: list[Span] = field(default_factory=list)  # bare numbers an earlier trip cost ("we spent 2800 last spring")


def refused_amount(s: str, m: re.Match, value: float) -> str | None:
    """Why the amount ``m`` (worth ``value``) is no budget, or None: a minus sign before it
    ("-$500"; "$400-$500" is a range), an exponent after it ("$1e308" is not $1), or more than any
    trip's budget (limits.MAX_BUDGET)."""
    from tripsmt.planner import limits

    before = s[max(0, m.start() - 2):m.start()]
    if before.endswith("-") and not before[:-1].isalnum():
        return f"{'-' + s[m.start():m.end()].strip()!r} is a negative amount"
    if re.match(r"[e][+-]?\d", s[m.end():m.end() + 3]):
        word = re.match(r"\S*", s[m.start():]).group(0)
        return f"{word!r} is a number in exponent form, not an amount"
    if value > limits.MAX_BUDGET:
        return f"{s[m.start():m.end()].strip()!r} is more than any trip's budget (at most ${limits.MAX_BUDGET:,})"
    return None


def _value(m: re.Match) -> float | None:
    raw = m.group("n")
    k = (m.groupdict().get("k") or "").strip()
    if k and re.fullmatch(r"\d+\.\d{3}", raw):
        raw = raw.rstrip("0") or raw  # "1.500k" is 1.5 thousand, not a European 1500 thousand
    n = parse_amount(raw.replace(" ", ",") if re.fullmatch(r"[\d ]+", raw) else raw)
    if n is None:
        return None
    if k:
        n *= 1000
    return n


def _per(text: Text, start: int, end: int) -> str | None:
    """What an amount at ``start``-``end`` is for, by the words after it ("$600 each", "$300 a day", "100 pp per
    day", "$150 a night") or before it in its sentence ("each of us has $350", "a daily budget of $200"):
    "person", "day", "night", "person-day", "person-night" or None (the whole trip)."""
    s = text.norm
    if _PER_COUPLE.match(s, end):
        return "couple"  # "$700 per couple": times the couples
    found: list[str] = []
    pos = end
    for _ in range(2):  # "pp per day", "a day each": two words, in either order
        for kind in ("day", "night", "person"):  # "each day" before "each"; "$1200/per person"
            m = re.match(r"\s*" + _PER_AFTER[kind], s[pos:]) or re.match(rf"\s*/\s*(?:per\s+)?{_SLASH[kind]}(?![a-z])", s[pos:])
            if m and kind not in found:
                found.append(kind)
                pos += m.end()
                break
        else:
            break
    if not found and _per_named_traveller(s, pos):
        found.append("person")  # "5 engineers … $600 per engineer"
    a = max(text.sentence_of(start)[0], start - 40)
    head = s[a:start]
    if "person" not in found and _PER_PERSON_BEFORE.search(head) and not re.search(
            r"\b(?:for|between)\s+(?:all|us|everyone)", head):
        found.append("person")  # "each of us has $350", "budget per person is 700 dollars"
    for kind in ("day", "night"):
        if not ({"day", "night"} & set(found)) and _PER_LENGTH_BEFORE[kind].search(head):
            found.append(kind)  # "a daily budget of $200"
    length = next((k for k in found if k in ("day", "night")), None)
    if "person" in found:
        return f"person-{length}" if length else "person"
    return length


_PER_WORD = re.compile(r"\s*(?:per\s+|/\s*)([a-z]{3,})(?![a-z])")
#: words after "per" that are never the travellers, even counted elsewhere ("2 weeks … $500 per week")
_NOT_TRAVELLERS = frozenset(_T["not_money_after"]["words"] + _T["not_money_after"]["small_counts"]
                            + ["hour", "week", "month", "year", "room", "bed", "car", "ticket", "meal", "leg", "trip"])


def _per_named_traveller(s: str, pos: int) -> bool:
    """ "5 engineers … $600 per engineer": "per" a word the request counts its travellers by is per person."""
    m = _PER_WORD.match(s, pos)
    if m is None or m.group(1) in _NOT_TRAVELLERS or _PART.match(s, pos):
        return False
    w = re.escape(m.group(1))
    return re.search(rf"\b(?:\d{{1,2}}|{WORDNUM})\s+(?:[a-z]+\s+)?{w}(?:s|es)\b", s) is not None


def find_amounts(text: Text, refused: list[tuple[Span, str]] | None = None) -> list[Amount]:
    """Every amount of money the request names, in order; a range is one amount (its upper end).
    Amounts no budget can be ("-$500", "$1e308") go to ``refused`` as (span, why) instead."""
    s = text.norm
    out: list[Amount] = []

    def add(m: re.Match, foreign: str | None = None, per: str | None = None) -> None:
        v = _value(m)
        if v is None or v <= 0:
            return
        why = refused_amount(s, m, v)
        if why is not None:
            if refused is not None and not any(r.overlaps(Span(m.start(), m.end())) for r, _ in refused):
                refused.append((Span(m.start(), m.end()), why))
            return
        span = Span(m.start(), m.end())
        if any(a.span.overlaps(span) for a in out):
            return
        if _NOT_MONEY_AFTER.match(s[m.end():]) and not m.groupdict().get("cur"):
            return
        out.append(Amount(v, span, True, per or _per(text, m.start(), m.end()), foreign))

    for m in _K_AND.finditer(s):  # "2 thousand 500 dollars": one amount
        n, r = parse_amount(m.group("n")), int(m.group("r"))
        if n is not None and 0 < n * 1000 + r <= 10**6:
            out.append(Amount(n * 1000 + r, Span(m.start(), m.end()), True, _per(text, m.start(), m.end())))
    for m in _HALF.finditer(s):  # "two and a half grand", "a grand and a half", "half a grand"
        n = parse_amount(m.group("n")) if m.group("n") else 1.0 if m.group("one") else 0.0
        if n is not None:
            out.append(Amount((n + 0.5) * 1000, Span(m.start(), m.end()), True, _per(text, m.start(), m.end())))
    for m in _CUR_BEFORE.finditer(s):
        add(m, FOREIGN.get(m.group("cur").strip()))
    for m in _CUR_AFTER.finditer(s):
        add(m, FOREIGN.get(m.group("cur")))
    for m in _CUR_AFTER_BIG.finditer(s):
        if (_value(m) or 0) >= MIN_UNMARKED:
            add(m, FOREIGN.get(m.group("cur")))
    for m in _K.finditer(s):
        add(m)
    for m in _A_GRAND.finditer(s):  # "a grand", "a couple grand" (2000, rough), "a few grand" (no amount)
        word = (m.group("q") or "").split()[0] if m.group("q") else None
        if word == "few":
            continue
        span = Span(m.start(), m.end())
        if not any(a.span.overlaps(span) for a in out):
            out.append(Amount(2000.0 if word == "couple" else 1000.0, span, True, _per(text, m.start(), m.end()),
                              vague=word == "couple"))
    for m in _PER_AMOUNT.finditer(s):
        per = _per(text, m.start("n"), m.end("k") if m.group("k") else m.end("n"))
        if per is not None and (per.startswith("person") or (_value(m) or 0) >= MIN_PER_DAY):
            add(m, per=per)  # "600 each", "200 a day", "150/night"
    for rx in (_CUE_AMOUNT, _AMOUNT_CUE):
        for m in rx.finditer(s):
            v = _value(m)
            if v is not None and v >= MIN_UNMARKED:
                add(m)
    for w in re.finditer(r"[a-z]{5,}", s):  # a slip in the budget word ("budgte 1400", "buget: 900")
        if w.group(0) not in ("budget", "budgets") and near_word(w.group(0), _TYPO_CUES, not_words=_NOT_CUES):
            m = _AFTER_CUE.match(s, w.end())
            if m and (_value(m) or 0) >= MIN_UNMARKED:
                add(m)
    out.sort(key=lambda a: a.span.start)
    out += _replacements(text, out)
    out.sort(key=lambda a: a.span.start)
    return _times(text, _ranges(text, out))


def _replacements(text: Text, amounts: list[Amount]) -> list[Amount]:
    """ "Budget 900, actually make that 1,000", "$800, no wait, 900": the first number after a correction that
    takes an amount back is the new amount, money even written bare (the correction says what it replaces)."""
    out: list[Amount] = []
    for a in amounts:
        c = text.taken_back(a.span.start)
        if c is None or any(c.after[0] <= b.span.start < c.after[1] for b in amounts + out):
            continue
        m = _BARE.search(text.norm, c.after[0], c.after[1])
        raw = m and (m.group("hi") or m.group("n") or m.group("w"))
        v = parse_amount(raw) if raw else None
        if v is not None and v >= MIN_UNMARKED and not _NOT_MONEY_AFTER.match(text.norm[m.end():]):
            out.append(Amount(v, Span(m.start(), m.end()), True, a.per or _per(text, m.start(), m.end()), a.foreign))
    return out


_TIMES_BEFORE = re.compile(r"(?<![\d.,/-])(\d{1,4})\s*[x\u00d7*]\s*\$?\s*$")
_TIMES_AFTER = re.compile(r"^\s*[x\u00d7*]\s*(\d{1,4})(?![\d.,/-])(?!\s*(?:nights?|nites?|nts|days?|weeks?|rooms?|beds?)\b)")


def _times(text: Text, amounts: list[Amount]) -> list[Amount]:
    """ "Budget 2x 300 dollar", "$350 x 3", "300x2 dollars": the writer multiplies an amount out; the budget is
    the product ("$150 x 2 nights" is a night's price, left as it is)."""
    s = text.norm
    for a in amounts:
        before = _TIMES_BEFORE.search(s, 0, a.span.start)
        after = _TIMES_AFTER.match(s[a.span.end:])
        if before and not after and a.per is None:
            a.value, a.span = a.value * int(before.group(1)), Span(before.start(), a.span.end)
        elif after and not before and a.per is None:
            a.value, a.span = a.value * int(after.group(1)), Span(a.span.start, a.span.end + after.end())
    return amounts


_RANGE_END = re.compile(rf"^\s*(?:-|to|and|\u2013)\s*\$?\s*{_AMOUNT}")


def _ranges(text: Text, amounts: list[Amount]) -> list[Amount]:
    """ "$1,200-$1,500", "between 1500 and 2000": one amount, the upper end (the corpus's range rule)."""
    out: list[Amount] = []
    more = []
    for a in amounts:
        # the end of a range may stand bare after a marked amount ("between 1500 and 2000", "$1,500-2,000")
        m = _RANGE_END.match(text.norm[a.span.end:])
        if m and not any(b.span.start >= a.span.end and b.span.start < a.span.end + m.end() for b in amounts):
            v = _value(m)
            if v is not None and v > a.value and not _NOT_MONEY_AFTER.match(text.norm[a.span.end + m.end():]):
                more.append(Amount(v, Span(a.span.end + m.start("n"), a.span.end + m.end()), True, a.per, a.foreign))
    amounts = sorted(amounts + more, key=lambda a: a.span.start)
    for a in amounts:
        prev = out[-1] if out else None
        if prev is not None and _RANGE.match(text.norm[prev.span.end:a.span.start]) and prev.value < a.value:
            gap = text.norm[prev.span.end:a.span.start].strip()
            if gap != "and" or re.search(r"\bbetween\b", text.norm[max(0, prev.span.start - 30):prev.span.end]):
                span = Span(prev.span.start, a.span.end)
                out[-1] = Amount(a.value, span, True, a.per or prev.per, a.foreign or prev.foreign,
                                 f"a range ({text.quote_span(span)!r}): its upper end")
                continue
        out.append(a)
    return out


def find_budget(text: Text, taken: list[Span] | None = None) -> BudgetReading:
    """The budget (see the module docstring). ``taken``: spans other readers explain (for a bare number)."""
    r = _find_budget(text, taken)
    if r.value is None or r.span is None or r.uncertain:
        return r
    part = _PART.match(text.norm, r.span.end) or (None if r.per else _PER_OTHER.match(text.norm, r.span.end)) or \
        _PART_BEFORE.search(text.norm, max(text.sentence_of(r.span.start)[0], r.span.start - 50), r.span.start)
    if part:  # "$600 per couple", "$1,500 for the hotel", "flights are $129 each": the price of a part of the trip
        what = text.quote(part.start(), part.end())
        r.uncertain = True
        r.note = "; ".join(x for x in (r.note, f"{text.quote_span(r.span)!r} {what}: the whole trip's budget?") if x)
    return r


#: words after an amount that make it the price of a part of the trip ("per couple", "for the hotel", "a week")
_PART = re.compile(r"\s*(?:" + alternation(_T["part"]["after"], boundary=False) + r")(?![a-z])")
#: the price of a part of the trip said before the amount ("Saw flights for $129 each", "the hotel quoted us $600")
_PART_BEFORE = re.compile(alternation(_T["part"]["before_things"])
                          + r"(?:\s+(?!(?:budget|total|and|or|but|our|my|we|i|is)\b)[a-z']+){0,3}?\s+"
                          + alternation(_T["part"]["before_links"]) + r"\s*(?:about|around|like|only|just|~)?\s*\$?\s*$")
#: "per <word>" after an amount that is for no traveller, day or night ("$400 per booking"): a part, whatever the word
_PER_OTHER = re.compile(r"\s*(?:per\s+|/\s*)[a-z]+")


#: "Last yr we blew 4 grand", "last time was ~$1,300": what an earlier trip cost, said before the amount in its clause
_PAST = re.compile(alternation(_T["past"]["before"]))
_PAST_BREAK = re.compile(r"[,;.!?]|" + alternation(_T["past"]["breaks"]))


def _past(text: Text, span: Span) -> bool:
    """The amount at ``span`` is what an earlier trip cost: a past word before it in its clause, no break between."""
    s = text.norm
    head = s[max(text.sentence_of(span.start)[0], span.start - 60):span.start]
    cut = [m.end() for m in _PAST_BREAK.finditer(head)]
    return _PAST.search(head[cut[-1] if cut else 0:]) is not None


_SEEN = re.compile(alternation(_T["part"]["seen"]))


def _seen_price(text: Text, a: Amount) -> bool:
    """The price of a part of the trip, said before the amount, in a sentence that says it was only seen."""
    s = text.norm
    a0, a1 = text.sentence_of(a.span.start)
    return _PART_BEFORE.search(s, max(a0, a.span.start - 50), a.span.start) is not None and \
        _SEEN.search(s, a0, a1) is not None


def _find_budget(text: Text, taken: list[Span] | None) -> BudgetReading:
    refused: list[tuple[Span, str]] = []
    found = find_amounts(text, refused)
    amounts = [a for a in found if not _taken_back(text, a, found)]
    past = [a for a in amounts if _past(text, a.span)]
    if past:
        amounts = [a for a in amounts if a not in past]
        if not amounts:  # "no budget set yet but last time was ~$1,300": what it cost then, not a budget
            bare = _bare(text, taken + [a.span for a in past]) if taken is not None else BudgetReading(None, None)
            if bare.value is not None:
                bare.uncertain = True
                return bare
            span = past[-1].span
            return BudgetReading(None, span, True, f"{text.quote_span(span)!r} is what an earlier trip cost: "
                                 "what is this trip's budget?")
    if refused and not amounts:
        span, why = refused[0]
        return BudgetReading(None, span, note=why, refused=f"{why}: it cannot be a budget")
    if not amounts:
        m = _NO_BUDGET.search(text.norm)
        if m:
            return BudgetReading(None, Span(m.start(), m.end()), note="the request sets no budget limit")
        if taken is not None:
            return _bare(text, taken)
        return BudgetReading(None, None)
    seen = [a for a in amounts if _seen_price(text, a)]
    if seen and len(seen) == len(amounts):  # "Saw flights for $129 each, is that decent?": a price, no budget
        span = seen[-1].span
        return BudgetReading(None, span, True, f"{text.quote_span(span)!r} is a price seen for a part of the trip, "
                             "not a budget: what is the budget?")
    amounts = [a for a in amounts if a not in seen]  # "$700. Saw a hotel for $139/nt, is that good?": the $700
    dollars = [a for a in amounts if not a.foreign]
    if len(dollars) < len(amounts) and dollars and len({a.value for a in dollars}) == 1:
        # "about £1,500, which at today's rate is roughly $2,000": the dollar amount beside the foreign one
        a = dollars[-1]
        foreign = next(x for x in amounts if x.foreign)
        return BudgetReading(a.value, a.span, False, f"{text.quote_span(a.span)!r}, the dollars given for "
                             f"{text.quote_span(foreign.span)!r}", a.per, a.value)
    values = {a.value for a in amounts}
    chosen = amounts[0]
    note = chosen.note
    uncertain = False
    if len(values) > 1:
        final = [a for a in amounts if _FINAL.search(text.norm[max(0, a.span.start - 30):a.span.start])]
        cues = [(m.start(), m.end()) for m in re.finditer(r"\bbudget\w*|\bspend\w*", text.norm)]

        def distance(a: Amount) -> tuple[bool, int]:
            # the amount nearest a budget word ("budget of $X" wins a tie)
            best = (True, 10**6)
            for c0, c1 in cues:
                same = text.sentence_of(a.span.start) == text.sentence_of(c0)
                d = a.span.start - c1 if a.span.start >= c1 else c0 - a.span.end + 1
                best = min(best, (not same, d))
            return best

        ceiling = [a for a in amounts if _CEILING.search(text.norm[max(0, a.span.start - 16):a.span.start])
                   or _CEILING_AFTER.match(text.norm, a.span.end)]
        if final:
            chosen = final[-1]
        elif len(ceiling) == 1:
            chosen = ceiling[0]  # "2k budget, 2.5k max": the ceiling
        elif cues:
            chosen = min(amounts, key=distance)
        shown = ", ".join(repr(text.quote_span(a.span)) for a in amounts)
        note, uncertain = f"several amounts ({shown}); took {text.quote_span(chosen.span)!r}", True
    if chosen.value < MIN_UNMARKED and not chosen.per:
        note = "; ".join(x for x in (note, f"{text.quote_span(chosen.span)!r} is very little for a trip: is it in thousands?") if x)
        uncertain = True
    if chosen.foreign:
        note = f"read {text.quote_span(chosen.span)!r} ({chosen.foreign}) as dollars (tripsmt's prices are in dollars)"
        uncertain = True
    if chosen.vague:
        note = "; ".join(x for x in (note, f"{text.quote_span(chosen.span)!r} is a rough amount: how much?") if x)
        uncertain = True
    return BudgetReading(chosen.value, chosen.span, uncertain, note, chosen.per, chosen.value)


def _taken_back(text: Text, a: Amount, amounts: list[Amount]) -> bool:
    """ "$1,200? no, $1,500": an amount a self-correction replaces."""
    c = text.taken_back(a.span.start)
    return c is not None and any(c.after[0] <= b.span.start < c.after[1] for b in amounts)


def _bare(text: Text, taken: list[Span]) -> BudgetReading:
    """A number no reader explains, big enough to be a trip's budget ("boise to salt lake, 3/27-3/29, 900"):
    the budget. It is read with confidence when it is the only such number and stands by itself, set off by
    punctuation or right after what another reader used ("2 ppl 800 we want a whole apt", "me and my dad
    350"); otherwise it is read to confirm. A bare 19xx/20xx is a year unless it stands by itself away from
    a month or a day ("march 7-10, 2 ppl, 2000") and round; "(2023)" is only ever read to confirm."""
    s = text.norm
    found: list[tuple[float, Span, bool]] = []
    past: list[Span] = []
    years: list[tuple[float, Span, bool]] = []  # "(2019)": a year, unless nothing else could be the budget
    for m in _BARE.finditer(s):
        span = Span(m.start(), m.end())
        if any(span.overlaps(t) for t in taken) or _NOT_MONEY_AFTER.match(s[m.end():]) or \
                _NOT_MONEY_BEFORE.search(s[max(0, m.start() - 16):m.start()]):
            continue
        if _SMALL_COUNT_AFTER.match(s[m.end():]) and (parse_amount(m.group("n") or m.group("w")) or 0) <= 50:
            continue  # "2 dogs"; "800 dogs r coming" is 800, then the dogs
        if _past(text, span):
            past.append(span)
            continue  # "we spent like 2800 in Orlando last spring": what an earlier trip cost
        raw = m.group("n") or m.group("w")
        v = parse_amount(raw)
        hi = parse_amount(m.group("hi")) if m.group("hi") else None
        if v is not None and hi is not None:
            if hi <= v:
                continue  # "300-200" is no range of money
            v = hi  # "1200-1500": its upper end
        if v is None or not MIN_UNMARKED <= v <= 100_000:
            continue
        alone = _set_off(text, span, taken)
        if re.fullmatch(r"(?:19|20)\d\d", raw) and hi is None:
            if not alone:
                continue  # a year ("since 2019")
            # "march 26-29, 2000": the budget, or a year? (asked); so is any number a writer would not round
            # ("(2023)", "2023 trip": a year, never a confident budget)
            alone = not _after_date_word(s, span.start) and v % 100 == 0
            if not alone and v % 100:
                years.append((v, span, alone))
                continue
        found.append((v, span, alone))
    if not found:
        found = years  # "(2023)" and nothing else: read to confirm
    if not found:
        return BudgetReading(None, None, past=past)
    v, span, alone = found[-1]
    if len(found) == 1 and alone:
        return BudgetReading(v, span, False, f"the number {text.quote_span(span)!r}, set off by itself: the budget",
                             None, v, past=past)
    note = f"read the bare number {text.quote_span(span)!r} as the budget"
    if len(found) > 1:
        note += " (the request has other numbers: " + ", ".join(repr(text.quote_span(x[1])) for x in found[:-1]) + ")"
    return BudgetReading(v, span, True, note, None, v, past=past)


def _set_off(text: Text, span: Span, taken: list[Span]) -> bool:
    """A number that stands by itself: after the start, punctuation or what another reader used, and before
    the end, punctuation or a word (not a question mark: "idk 800?")."""
    s = text.norm
    head = re.sub(r"\s*(?:\b(?:and|with|plus)|[&+])\s*$", "", s[:span.start].rstrip())  # "march 14-17 and 1500"
    after = s[span.end:].lstrip()
    if after.startswith("?"):
        return False
    if not head or head[-1] in ",.;:!()" or head.endswith(" -") or head.endswith("--"):
        return True
    return any(abs(t.end - len(head)) <= 1 for t in taken)


_DATE_WORD = re.compile(r"(?:\b(?:jan|feb|mar|apr|may|jun|jul|aug|sep|sept|oct|nov|dec)[a-z]*\.?|\d{1,2}(?:st|nd|rd|th)?|"
                        r"\b(?:in|of|year))\s*,?\s*$")


def _after_date_word(s: str, start: int) -> bool:
    """ "March 2000", "the 5th, 2000", "in 2000": a month or a day before a 19xx/20xx makes it a year."""
    return _DATE_WORD.search(s[max(0, start - 16):start]) is not None

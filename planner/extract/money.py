"""The budget: "$7,900", "2.5k", "3 grand", "seven thousand nine hundred dollars", "USD 2,000",
"budget 1300", "2,200 all in", "600 tops", "$600 each" / "each of us has $350" (times the
travellers), "$300 a day" (times the days), "$1,200-$1,500" / "between 1500 and 2000" (the upper
end), "she says 2 grand … let's just say 2.5k" (the later one).

The words are data (``tables/money.toml``). An amount counts only with a currency word or sign, a
thousands word, or beside a budget word: such a number is money, never a year or a day. With
``taken`` (the spans every other reader accounted for), a bare number of 100 or more that nothing
else explains ("boise to salt lake, 3/27-3/29, 900") is read as the budget and marked to confirm.
"No budget limit" leaves the budget missing (and says so).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from tripsmt.planner.extract.lexicon import alternation, table
from tripsmt.planner.extract.numbers import DIGITS, TENS, UNITS, WORDNUM, parse_number
from tripsmt.planner.extract.text import Span, Text

_T = table("money")
MIN_UNMARKED = _T["cues"]["min_unmarked"]
FOREIGN = _T["currency"]["foreign"]
_THOUSANDS = alternation(_T["currency"]["thousands"], boundary=False) + r"\b"
#: an amount: digits ("1,500", "1 200" before a currency word), or words ("fourteen hundred")
_N = rf"(?P<n>{DIGITS}|\b{WORDNUM}\b)"
_AMOUNT = rf"{_N}(?:\s?(?P<k>{_THOUSANDS}))?"
_CUR_BEFORE = re.compile(r"(?P<cur>" + "|".join(re.escape(c) if not c.isalpha() else rf"\b{c}" for c in
                                                _T["currency"]["before"]) + rf")\s?{_AMOUNT}")
#: "1 200 USD": thousands set off by a space, before a currency word
_AMOUNT_SPACED = rf"(?P<n>\d{{1,3}}(?: \d{{3}})+(?!\d)|{DIGITS}|\b{WORDNUM}\b)(?:\s?(?P<k>{_THOUSANDS}))?"
_CUR_AFTER = re.compile(rf"{_AMOUNT_SPACED}\s?(?P<cur>" + "|".join(
    re.escape(c) + (r"\b" if c.isalpha() else "") for c in _T["currency"]["after"]) + ")")
#: "3k", "2.5k", "three grand", "six thousand": a thousands word marks money by itself
_MORE_WORDS = r"(?![\s-]+(?:and[\s-]+)?(?:" + "|".join([*UNITS, *TENS, "hundred"]) + r")\b)"
_K = re.compile(rf"(?P<n>{DIGITS}|\b{WORDNUM}\b)\s?(?P<k>{_THOUSANDS}){_MORE_WORDS}")
_BETWEEN = alternation(_T["cues"]["between"])
_CUE_AMOUNT = re.compile(alternation(_T["cues"]["before"]) + rf"(?:\s+{_BETWEEN})*[\s:]*{_AMOUNT}")
_AMOUNT_CUE = re.compile(rf"{_AMOUNT}\s+" + alternation(_T["cues"]["after"]))
_PER_PERSON = re.compile(r"^\s*(?:" + alternation(_T["per_person"]["after"], boundary=False) + r")(?![a-z])")
_PER_PERSON_BEFORE = re.compile(alternation(_T["per_person"]["before"]))
_PER_PERSON_AMOUNT = re.compile(rf"{_AMOUNT}\s*(?:" + alternation(_T["per_person"]["after"], boundary=False) + r")(?![a-z])")
_PER_DAY = re.compile(r"^\s*(?:" + alternation(_T["per_day"]["after"], boundary=False) + r")(?![a-z])")
_FINAL = re.compile(alternation(_T["final"]["words"], boundary=False) + r"[^.;!?]{0,12}$")
_NO_BUDGET = re.compile(alternation(_T["none"]["phrases"]))
_NOT_MONEY_AFTER = re.compile(r"^\s*" + alternation(_T["not_money_after"]["words"]))
_RANGE = re.compile(r"^\s*(?:-|to|and|or|\u2013)\s*$")
_BARE = re.compile(rf"(?<![\d/.:$-])\b(?:\d{{1,3}}(?:,\d{{3}})+|\d{{3,6}})\b(?![/.:-]\d)|\b{WORDNUM}\b")


@dataclass
class Amount:
    value: float
    span: Span
    marked: bool  # a currency sign or word, or a budget word beside it
    per: str | None = None  # "person" | "day"
    foreign: str | None = None  # "pounds" / "euros": read as dollars, noted
    note: str | None = None


@dataclass
class BudgetReading:
    value: float | None
    span: Span | None
    uncertain: bool = False
    note: str | None = None
    per: str | None = None  # the amount is per person / per day: the caller multiplies
    amount: float | None = None  # the amount as written
    refused: str | None = None  # an amount that no budget can be ("-$500", "$1e308"): the caller asks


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
    n = parse_number(raw.replace(" ", ",") if re.fullmatch(r"[\d ]+", raw) else raw)
    if n is None:
        return None
    k = (m.groupdict().get("k") or "").strip()
    if k:
        n *= 1000
    return n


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
        per = per or ("person" if _PER_PERSON.match(s[m.end():]) else "day" if _PER_DAY.match(s[m.end():]) else None)
        if per is None:
            a = max(text.sentence_of(m.start())[0], m.start() - 40)
            if _PER_PERSON_BEFORE.search(s[a:m.start()]) and not re.search(r"\b(?:for|between)\s+(?:all|us|everyone)", s[a:m.start()]):
                per = "person"  # "each of us has $350", "budget per person is 700 dollars"
        out.append(Amount(v, span, True, per, foreign))

    for m in _CUR_BEFORE.finditer(s):
        add(m, FOREIGN.get(m.group("cur").strip()))
    for m in _CUR_AFTER.finditer(s):
        add(m, FOREIGN.get(m.group("cur")))
    for m in _K.finditer(s):
        add(m)
    for m in _PER_PERSON_AMOUNT.finditer(s):
        add(m, per="person")  # "600 each"
    for rx in (_CUE_AMOUNT, _AMOUNT_CUE):
        for m in rx.finditer(s):
            v = _value(m)
            if v is not None and v >= MIN_UNMARKED:
                add(m)
    out.sort(key=lambda a: a.span.start)
    return _ranges(text, out)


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
    refused: list[tuple[Span, str]] = []
    found = find_amounts(text, refused)
    amounts = [a for a in found if not _taken_back(text, a, found)]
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

        if final:
            chosen = final[-1]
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
    return BudgetReading(chosen.value, chosen.span, uncertain, note, chosen.per, chosen.value)


def _taken_back(text: Text, a: Amount, amounts: list[Amount]) -> bool:
    """ "$1,200? no, $1,500": an amount a self-correction replaces."""
    c = text.taken_back(a.span.start)
    return c is not None and any(c.after[0] <= b.span.start < c.after[1] for b in amounts)


def _bare(text: Text, taken: list[Span]) -> BudgetReading:
    """A number no reader explains, big enough to be a trip's budget: read as the budget, to confirm."""
    found = []
    for m in _BARE.finditer(text.norm):
        span = Span(m.start(), m.end())
        if any(span.overlaps(t) for t in taken) or _NOT_MONEY_AFTER.match(text.norm[m.end():]):
            continue
        v = parse_number(m.group(0))
        if v is None or not MIN_UNMARKED <= v <= 100_000 or (1900 <= v <= 2099 and re.fullmatch(r"\d{4}", m.group(0))):
            continue
        found.append((v, span))
    if not found:
        return BudgetReading(None, None)
    v, span = found[-1]
    note = f"read the bare number {text.quote_span(span)!r} as the budget"
    if len(found) > 1:
        note += " (the request has other numbers: " + ", ".join(repr(text.quote_span(s)) for _, s in found[:-1]) + ")"
    return BudgetReading(v, span, True, note, None, v)

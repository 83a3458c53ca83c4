"""The budget: "$7,900", "2.5k", "3 grand", "seven thousand nine hundred dollars", "USD 2,000",
"budget 1300", "$600 each" (times the travellers), "$300 a day" (times the days).

An amount counts only with a currency word or sign, or right beside a budget word: a bare
number is a day, a count or an age, never a budget. "No budget limit" leaves the budget
missing (and says so).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from tripsmt.planner.extract.numbers import DIGITS, WORDNUM, parse_number
from tripsmt.planner.extract.text import Span, Text

_AMOUNT = rf"(?P<n>{DIGITS}|\b{WORDNUM}\b)(?:\s?(?P<k>k\b|grand\b|thousand\b))?"
_CUR_BEFORE = re.compile(rf"(?P<cur>\$|\busd\s?|\bus\$|£|€)\s?{_AMOUNT}")
_CUR_AFTER = re.compile(rf"{_AMOUNT}\s?(?P<cur>dollars?\b|bucks\b|usd\b|\$|pounds\b|quid\b|euros?\b)")
#: "3k", "2.5k": a thousands suffix marks money by itself
_K = re.compile(rf"(?P<n>{DIGITS})\s?(?P<k>k)\b")
_GRAND = re.compile(rf"(?P<n>{DIGITS}|\b{WORDNUM}\b)\s(?P<k>grand)\b")
_CUE = r"(?:budget(?:ed)?|spend(?:ing)?|limit|max(?:imum)?|up to|at most|no more than|cap|afford|total|allowance)"
#: an amount with no currency sign or word must look like a trip's budget (not "under 10", "total 3")
MIN_UNMARKED = 100
_CUE_AMOUNT = re.compile(rf"\b{_CUE}\b(?:\s+(?:is|of|at|was|will be|would be|set at|about|around|roughly|approximately|approx|"
                         rf"now|just|only|is now|has been|updated to|to|:))*[\s:]*(?P<n>{DIGITS})(?:\s?(?P<k>k)\b)?")
_AMOUNT_CUE = re.compile(rf"(?P<n>{DIGITS})(?:\s?(?P<k>k)\b)?\s+(?:budget|total|max(?:imum)?)\b")
_PER_PERSON = re.compile(r"^\s*(?:each|per person|a person|per head|a head|pp\b|apiece|per traveller|per traveler|per adult)")
_PER_DAY = re.compile(r"^\s*(?:a day|per day|/day|daily|each day|a night|per night|/night)")
_NO_BUDGET = re.compile(r"\bno (?:budget|spending) (?:limit|cap|constraint)|\bbudget is (?:flexible|open|not an issue)|"
                        r"\bmoney is no object|\bno budget\b")
_NOT_MONEY_AFTER = re.compile(r"^\s*(?:days?|nights?|people|persons?|adults?|travel+ers?|cities|kids?|years?|"
                              r"children|of us|ppl|pax)\b")


@dataclass
class Amount:
    value: float
    span: Span
    marked: bool  # a currency sign or word, or a budget word beside it
    per: str | None = None  # "person" | "day"
    foreign: str | None = None  # "£" / "€": read as dollars, noted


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
    n = parse_number(m.group("n"))
    if n is None:
        return None
    k = (m.groupdict().get("k") or "").strip()
    if k in ("k", "grand", "thousand"):
        n *= 1000
    return n


def find_amounts(text: Text, refused: list[tuple[Span, str]] | None = None) -> list[Amount]:
    """The amounts of money in the text; those no budget can be go to ``refused`` (span, why)."""
    s = text.norm
    out: list[Amount] = []

    def add(m: re.Match, marked: bool, foreign: str | None = None) -> None:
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
        if _NOT_MONEY_AFTER.match(s[m.end():]):
            return
        per = "person" if _PER_PERSON.match(s[m.end():]) else "day" if _PER_DAY.match(s[m.end():]) else None
        out.append(Amount(v, span, marked, per, foreign))

    for m in _CUR_BEFORE.finditer(s):
        cur = m.group("cur").strip()
        add(m, True, cur if cur in ("£", "€") else None)
    for m in _CUR_AFTER.finditer(s):
        cur = m.group("cur")
        add(m, True, "£" if cur.startswith(("pound", "quid")) else "€" if cur.startswith("euro") else None)
    for m in _K.finditer(s):
        add(m, True)
    for m in _GRAND.finditer(s):
        add(m, True)
    for rx in (_CUE_AMOUNT, _AMOUNT_CUE):
        for m in rx.finditer(s):
            v = _value(m)
            if v is not None and v >= MIN_UNMARKED:
                add(m, True)
    out.sort(key=lambda a: a.span.start)
    return out


def find_budget(text: Text) -> BudgetReading:
    refused: list[tuple[Span, str]] = []
    amounts = find_amounts(text, refused)
    if refused and not amounts:
        span, why = refused[0]
        return BudgetReading(None, span, note=why, refused=f"{why}: it cannot be a budget")
    if not amounts:
        m = _NO_BUDGET.search(text.norm)
        if m:
            return BudgetReading(None, Span(m.start(), m.end()), note="the request sets no budget limit")
        return BudgetReading(None, None)
    values = {a.value for a in amounts}
    chosen = amounts[0]
    note = None
    uncertain = False
    if len(values) > 1:
        # the amount nearest a budget word; a later "now"/"new"/"updated" amount replaces an earlier one
        cues = [(m.start(), m.end()) for m in re.finditer(r"\bbudget\w*|\bspend\w*", text.norm)]

        def distance(a: Amount) -> tuple[bool, int]:
            best = (True, 10**6)
            for c0, c1 in cues:
                same = text.sentence_of(a.span.start) == text.sentence_of(c0)
                d = a.span.start - c1 if a.span.start >= c1 else c0 - a.span.end + 1  # "budget of $X" wins a tie
                best = min(best, (not same, d))
            return best

        if cues:
            chosen = min(amounts, key=distance)
        shown = ", ".join(repr(text.quote_span(a.span)) for a in amounts)
        note, uncertain = f"several amounts ({shown}); took {text.quote_span(chosen.span)!r}", True
    if chosen.foreign:
        note = f"read {text.quote_span(chosen.span)!r} as dollars (tripsmt's prices are in dollars)"
        uncertain = True
    return BudgetReading(chosen.value, chosen.span, uncertain, note, chosen.per, chosen.value)

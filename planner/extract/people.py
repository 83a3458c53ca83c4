"""How many travel: "a group of 3", "party of five", "4 adults", "2 adults and 2 kids", "the three
of us", "we're four", "for two", "my wife and I", "me and my two coworkers", "solo", "a couple".

In order of strength: a stated count; a couple/pair; the speaker plus the companions they name
("my sister and I (and her 2 kids)" = 4; pets do not count); a solo word. Failing those, a request
in the first person singular only ("plan me a trip … my budget") reads as one traveller, marked
uncertain; "we" with no number stays missing. A request that names no traveller at all, in no
person ("a 3-day trip from Missoula to Dallas …", as TravelPlanner's solo requests read), is one
traveller by default: marked a default and uncertain, so a person confirms it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from tripsmt.planner.extract.numbers import NUMBER, parse_int
from tripsmt.planner.extract.text import Span, Text

_N = rf"(?P<n>{NUMBER})"
_PEOPLE_UNIT = (r"(?:people|persons?|travell?ers?|adults|adult|guests|pax|ppl|individuals|participants|passengers|"
                r"friends|folks|colleagues|coworkers|co-workers|members|grown-ups|tourists)")
_KIDS = r"(?:kids?|children|child|teens?|teenagers?|toddlers?|infants?|babies|baby|little ones)"
_NOT_PEOPLE_AFTER = r"(?!\s*(?:days?|nights?|cities|city|weeks?|hours?|stops|destinations|dollars|bucks|k\b|%|am\b|pm\b))"

COUNT_PATTERNS: list[tuple[str, re.Pattern]] = [
    ("adults and kids", re.compile(rf"\b(?P<a>{NUMBER})\s+(?:adults?|grown-ups)\s*(?:and|\+|,|with|plus|&)\s*(?P<b>{NUMBER})\s+{_KIDS}")),
    ("group of", re.compile(rf"\b(?:group|party|family|team|crew|troop|gang|bunch)\s+of\s+{_N}\b")),
    ("we are", re.compile(rf"\b(?:we are|we're|we re|we'll be|there are|there will be|there'll be|we will be)\s+{_N}\b"
                          rf"(?!\s*(?:days?|nights?|cities|weeks?|hours?|minutes?|miles?|km)\b)(?!\s+of\s+(?!us))")),
    ("n of us", re.compile(rf"\b{_N}\s+of\s+us\b")),
    ("us n", re.compile(rf"\bus\s+{_N}\b{_NOT_PEOPLE_AFTER}")),
    ("n people", re.compile(rf"\b{_N}\s+(?:(?:[a-z]+)\s+)?{_PEOPLE_UNIT}\b")),
    ("for n", re.compile(rf"\bfor\s+(?:the\s+)?{_N}\b{_NOT_PEOPLE_AFTER}(?!\s*(?:-|to)\s*\d)(?!\s*(?:\w+\s+)?(?:of|more))")),
    ("travellers: n", re.compile(rf"\b(?:travell?ers|people|persons|guests|party size|group size|adults|pax)\s*[:=]\s*{_N}\b")),
    ("(n adults)", re.compile(rf"\(\s*{_N}\s*(?:people|adults|persons|of us|travell?ers)?\s*\)")),
]
_SOLO = re.compile(r"\b(?:solo|alone|by myself|on my own|for myself|just me|only me|just myself|single[- ](?:traveller|traveler|person)|"
                   r"one traveller|one traveler|myself only|i'm traveling alone|by my lonesome)\b")
_COUPLE = re.compile(r"\b(?:a couple(?!\s+of\b)|as a couple|the couple|couple's|couples|a pair(?!\s+of\s+(?:days|weeks|nights))|"
                     r"honeymoon(?:ing|ers)?|newlyweds)")
_PAIR_OF = re.compile(r"\bpair of (?:travell?ers|people|friends|adults)\b")
_SINGULAR = re.compile(r"\b(?:i|me|my|myself|i'm|i'd|i'll|i've|mine)\b")
_PLURAL = re.compile(r"\b(?:we|us|our|ours|ourselves|we're|we'd|we'll|we've|they|their|them|each|apiece|"
                     r"per (?:person|head|traveller|traveler)|a head|everyone|everybody|all of us)\b")

#: companions the speaker names, and how many people each is
RELATIONS = {
    "wife": 1, "husband": 1, "partner": 1, "spouse": 1, "girlfriend": 1, "boyfriend": 1, "fiance": 1,
    "fiancee": 1, "mom": 1, "mum": 1, "mother": 1, "dad": 1, "father": 1, "sister": 1, "brother": 1,
    "son": 1, "daughter": 1, "friend": 1, "buddy": 1, "colleague": 1, "coworker": 1, "co-worker": 1,
    "cousin": 1, "aunt": 1, "uncle": 1, "grandma": 1, "grandpa": 1, "grandmother": 1, "grandfather": 1,
    "niece": 1, "nephew": 1, "kid": 1, "child": 1, "baby": 1, "toddler": 1, "roommate": 1, "bff": 1,
    "parents": 2, "grandparents": 2, "in-laws": 2,
    # plurals: a number in front says how many ("my two kids"); without one they are unknown
    "kids": None, "children": None, "sons": None, "daughters": None, "friends": None, "colleagues": None,
    "coworkers": None, "co-workers": None, "sisters": None, "brothers": None, "cousins": None, "girls": None,
    "boys": None, "little ones": None, "babies": None, "buddies": None,
}
PETS = frozenset({"dog", "dogs", "cat", "cats", "pup", "puppy", "puppies", "kitten", "kittens", "pet", "pets", "pooch"})
_REL = "|".join(sorted([*RELATIONS, *PETS], key=len, reverse=True))
_NP = rf"(?:(?:my|our|her|his|the|their)\s+)?(?:(?:{NUMBER})\s+)?(?:(?:little|young|small|teenage|adult|best|two|older|younger)\s+)?(?:{_REL})"
_ME = r"(?:me|i|myself)"
_SEP = r"\s*(?:,\s*and\b|,|\band\b|\bplus\b|\+|&|\bwith\b|\balong with\b)\s*"
_ITEM = rf"(?:{_ME}|{_NP})"
_CHAIN = re.compile(rf"\b{_ITEM}(?:{_SEP}{_ITEM})+\b")
_WITH = re.compile(rf"\b(?:with|take|bring|taking|bringing)\s+(?:{_NP})(?:{_SEP}(?:{_NP}))*")


@dataclass
class PeopleReading:
    value: int | None
    span: Span | None
    uncertain: bool = False
    note: str | None = None
    default: bool = False  # not read from the text: the rule for a request that names no traveller


def _np_count(np: str) -> tuple[int | None, bool]:
    """People in one companion phrase ("my two daughters" -> 2); (0, False) for a pet."""
    rel = next((r for r in sorted([*RELATIONS, *PETS], key=len, reverse=True) if np.endswith(r)), None)
    if rel is None or rel in PETS:
        return 0, False
    num = None
    m = re.search(rf"(?:^|\s)({NUMBER})\s", " " + np + " ")
    if m:
        num = parse_int(m.group(1))
    if num is not None:
        return num, False
    per = RELATIONS[rel]
    if per is None:
        return None, True
    return per, False


def _companions(text: Text, m: re.Match) -> tuple[int | None, bool]:
    """The speaker plus the people a chain names ("me, my wife, and our three children" -> 5)."""
    chunk = text.norm[m.start():m.end()]
    parts = [p.strip() for p in re.split(_SEP, chunk) if p.strip()]
    total, unknown = 0, False
    speaker = False
    for p in parts:
        if re.fullmatch(_ME, p):
            speaker = True
            continue
        n, unk = _np_count(p)
        if unk:
            unknown = True
        elif n:
            total += n
    implied = re.match(r"(?:with|take|bring|taking|bringing)\b", chunk) is not None
    if not speaker and not total and not unknown:
        return 0, False  # "bringing our dog": no people named
    return (total + 1 if speaker or implied else total), unknown


_CHILDREN = re.compile(rf"\b{_KIDS}\b")


def find_people(text: Text) -> PeopleReading:
    """The traveller count (see the module docstring)."""
    reading, total = _find_people(text)
    if reading.value is not None and not total and reading.span is not None:
        # "my wife and I … kids under 10 with us": children travel too, uncounted
        s = text.norm
        for m in _CHILDREN.finditer(s):
            if reading.span.start <= m.start() < reading.span.end:
                continue
            if re.search(r"\b(?:no|without|not)\s+(?:\w+\s+)?$", s[max(0, m.start() - 20):m.start()]):
                continue
            note = f"{text.quote(m.start(), m.end())!r} travel too but are not counted in {text.quote_span(reading.span)!r}"
            return PeopleReading(reading.value, reading.span, True, note)
    return reading


def _find_people(text: Text) -> tuple[PeopleReading, bool]:
    s = text.norm.replace("(", ",").replace(")", ",")  # same length: parentheses join companion chains
    counts: list[tuple[int, Span, str]] = []
    for name, rx in COUNT_PATTERNS:
        for m in rx.finditer(s):
            if any(Span(m.start(), m.end()).overlaps(c[1]) for c in counts):
                continue
            if name == "adults and kids":
                a, b = parse_int(m.group("a")), parse_int(m.group("b"))
                if a is None or b is None:
                    continue
                n = a + b
            else:
                n = parse_int(m.group("n"))
            if n is None or not 0 < n <= 50:
                continue
            if name == "n people" and re.search(r"\b(?:me|i)\s*(?:and|plus|\+|with|,)\s*(?:my\s+)?$", s[:m.start()]):
                n += 1  # "me and 2 friends", "me plus four friends"
            if name == "n people" and re.search(r"\bwith\s+(?:my\s+)?$", s[:m.start()]) and not re.search(r"\b(?:we|us)\b", s):
                n += 1  # "going … with 2 friends": the speaker and two friends
            counts.append((n, Span(m.start(), m.end()), name))
    if counts:
        counts.sort(key=lambda c: c[1].start)
        values = {c[0] for c in counts}
        n, span, _ = counts[0]
        if len(values) > 1:
            # "a family of 4 … 2 adults and 2 kids" agree; "group of 8 … 2 people" do not
            best = max(counts, key=lambda c: (c[2] in ("group of", "adults and kids", "we are"), c[0]))
            shown = ", ".join(repr(text.quote_span(c[1])) for c in counts)
            return PeopleReading(best[0], best[1], True, f"the request gives different counts: {shown}"), True
        partial = re.search(r"\b(?:adults?|grown-ups|friends|colleagues|coworkers|co-workers|members)\b",
                            s[span.start:span.end])
        return PeopleReading(n, span), not partial
    m = _PAIR_OF.search(s) or _COUPLE.search(s)
    if m:
        return PeopleReading(2, Span(m.start(), m.end())), False
    chains = [c for c in _CHAIN.finditer(s) if re.search(rf"\b{_ME}\b", c.group(0))]
    if not chains:
        chains = [c for c in _WITH.finditer(s) if re.search(r"\b(?:my|our)\b", s[c.start():c.end()])]
    if chains:
        best = max(chains, key=lambda c: c.end() - c.start())
        n, unknown = _companions(Text(s), best)
        if n:
            span = Span(best.start(), best.end())
            if unknown:
                return PeopleReading(None, span, True, f"{text.quote_span(span)!r} does not say how many people"), True
            return PeopleReading(n, span), False
    m = _SOLO.search(s)
    if m:
        return PeopleReading(1, Span(m.start(), m.end())), False
    sing, plur = _SINGULAR.search(s), _PLURAL.search(s)
    if sing and not plur:
        return PeopleReading(1, Span(sing.start(), sing.end()), True,
                             f"no traveller count; read as 1 from {text.quote(sing.start(), sing.end())!r}"), True
    if plur:
        return PeopleReading(None, None, False, f"the request says {text.quote(plur.start(), plur.end())!r} but not how many"), True
    return PeopleReading(1, None, True, "the request names no traveller: planning for one traveller (confirm)", default=True), True

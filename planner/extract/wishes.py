"""The optional wishes: house rules, cuisines, room type, transportation.

Each wish is found from a table of trigger phrases (data, below) and read with its clause:
a negation just before a trigger ("we'd rather not fly", "no shared rooms", "none of us has a
license") turns it around or cancels it, a neutral word ("flights are fine", "we don't mind
flying", "open to flying or driving") cancels it, and a hedge ("maybe", "not sure") leaves it
uncertain. TravelPlanner reads a preference not to ("we'd prefer not to fly") as a refusal ("no
flight"), and so does tripsmt; a comparison ("we'd rather take the train than the car") prefers one
mode without refusing the other: no rule, asked. Saying how they go ("we'll fly out of Los Angeles")
is no wish; "flights only", "wanna fly", "flight pls" are. A refusal made soft in its sentence ("no
flying if possible", "I'd rather not fly but will if I have to") is kept and asked; one taken back
("we won't drive. jk") is none, and so is one they would do all the same ("rather not fly but will if
it's cheaper"). A room (not a place) for them alone, sharing refused with no room word ("nothing shared", "no
roommates") and a private room "at least" are "not shared room". A nationality ("I am Italian") is no cuisine.
A wish tripsmt's spec cannot hold ("non-smoking", "seafood") is noted, never stored as something else.

Children: a traveller under 10 named by age ("our 3 yr old", "a 9 month old") or by a word for a
young child is the rule "children under 10"; a child who does not travel (left at home, the one the
trip is to see, a visitor's, "since we were kids") or who is grown ("teenagers", "college kids") is
not. The words (animals, places rented whole, words for a child who stays behind) are in
``tables/wishes.toml``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from tripsmt.planner.extract.lexicon import alternation, near_word, table
from tripsmt.planner.extract.numbers import parse_int
from tripsmt.planner.extract.text import Span, Text

_T = table("wishes")
NEGATORS = tuple(_T["negators"])
NEUTRAL = tuple(_T["neutral"])
_RESTRICTIVE = re.compile(alternation(_T["restrictive"]))
NEUTRAL_AFTER = re.compile(r"^[\s,]*(?:(?:is|are|would be|will be)\s+)?(?:\w+\s+){0,3}?(?:fine|ok|okay|alright|no problem|welcome|good|great)\b")
PERMISSIVE = re.compile(r"\b(?:may|can|could) be\b|\b(?:is|are|would be) (?:fine|ok|okay|alright)\b|\bdon't mind\b")
HEDGES = re.compile(r"\b(?:maybe|perhaps|might|not sure|possibly|unsure|undecided)\b")
_AFTER_NEGATION = re.compile(r"^(?:'s\s+(?:out|a no-go|not an option|off the table|out of the question)\b|"  # "driving's out"
                             r"[\s,]*(?:(?:is|are)\s+(?:out|a no-go)|(?:(?:is|are)\s+)?(?:not an option|not allowed|off the table|"
                             r"not possible|banned|out of the question)|(?:isn't|aren't|is not|are not|won't be|will not be)\s+"
                             r"(?:an option|possible|allowed|happening|for us|for me|ok|okay|fine|acceptable|wanted))\b|"
                             r"[\s-]?free\b)")

# ------------------------------------------------------------------ tables (data)
#: the animals of the pets rule ("our parrot", "the bunny"; "our 2-year-old dog" is no child)
ANIMALS = alternation(_T["animals"]["words"])
HOUSE_RULE_TRIGGERS: dict[str, tuple[str, ...]] = {k: tuple(v) + ((ANIMALS,) if k == "pets" else ())
                                                   for k, v in _T["house_rules"].items()}
#: someone coming to the place (the last visitors pattern): a child in that clause is a visitor's
_VISIT = re.compile(HOUSE_RULE_TRIGGERS["visitors"][-1])
CHILD_WORDS = re.compile(r"\b(?:kids?|kiddos?|children|child|toddlers?|infants?|bab(?:y|ies)|newborns?|little ones?|young ones|"
                         r"little (?:guy|man|girl|boy|lady)s?|twins|grandkids?|grandchildren|grandchild|sons?|daughters?|"
                         r"grandsons?|granddaughters?|girls|boys|lads?|lass(?:es)?|nieces?|nephews?|"
                         r"(?:(?<=our )|(?<=my ))(?:girl|boy)(?![\s-]*friend)|"  # "our girl of 4 years"
                         + alternation(_T["children"]["words"], boundary=False) + r")\b")
#: family words that say nothing of age ("my son", "our nieces"): the rule needs their ages
_FAMILY = re.compile(r"sons?|daughters?|girls?|boys?|grandsons?|granddaughters?|lads?|lass(?:es)?|nieces?|nephews?")
_CHILDREN = _T["children"]
_NOT_TRAVELLING_BEFORE = [re.compile(p) for p in _CHILDREN["not_before"]]
_BORN = [re.compile(p) for p in _CHILDREN["born"]]
_BORN_AFTER = [re.compile(p) for p in _CHILDREN["born_after"]]
_NOT_TRAVELLING_AFTER = [re.compile(p) for p in _CHILDREN["not_after"]]
_GROWN = [re.compile(p) for p in _CHILDREN["grown"]]
_GROWN_AFTER = [re.compile(p) for p in _CHILDREN["grown_after"]]
#: relation words that name a child only with an age under 10 right after them ("my little brother (hes 7)")
_AGED_ONLY = re.compile(alternation(_CHILDREN["aged_only"]))
_ATTACHED_AGE = re.compile(_CHILDREN["attached_age"])
_PAX = re.compile(_CHILDREN["pax_codes"])
_AGE_TAG = re.compile(_CHILDREN["age_tag"])
#: animal words that more often name something else ("the lab", "an early bird flight"): see tables/wishes.toml
_AMBIGUOUS_ANIMALS = frozenset(_T["animals"]["ambiguous"])
_ANIMAL_TRAVELS = re.compile(_T["animals"]["travels"])
_ANIMAL_COMPOUND = re.compile(_T["animals"]["compound"])
_REFUSED_AFTER = re.compile(_T["house_rule_refused_after"])
_NEGATION_ELSEWHERE = re.compile(_T["animals"]["negation_elsewhere"])
_NOT_ANIMAL_BEFORE = re.compile(_T["animals"]["not_animal_before"])
_NOT_ANIMAL_AFTER = re.compile(_T["animals"]["not_animal_after"])
_AGE_WORD = r"(?:\d{1,2}|one|two|three|four|five|six|seven|eight|nine|ten|eleven|twelve|thirteen|fourteen|fifteen|sixteen|seventeen)"
#: "10 months", "a 9-month": an age under a year, read as 0
_MONTHS = re.compile(rf"\b{_AGE_WORD}[\s-]*(?:months?|mos?)\b")
#: a traveller named by age: "our 3 yr old", "a 9 month old", "their four-year-old granddaughter", "my 6yo"
AGE_NOUN = re.compile(rf"\b(?P<n>{_AGE_WORD})[\s-]*(?:(?P<y>years?|yrs?|yr|y)[\s-]*olds?|(?P<mo>months?|mos?|mo)[\s-]*olds?|"
                      r"(?P<yo>yo|y/o|y\.o\.?))\b")
_YOUNG = re.compile(r"\b(?:toddlers?|infants?|bab(?:y|ies)|newborns?|little ones?|young (?:children|kids|ones)|little kids|"
                    r"small children|" + alternation(_CHILDREN["young"], boundary=False) + r")\b")
CHILD_RULE = re.compile(
    r"\b(?:children|kids?|child)\s+(?:are\s+|must be\s+|need to be\s+|should be\s+|to be\s+)?(?:allowed|welcome|permitted)\b|"
    r"\b(?:kid|child|children|family)[- ]friendly\b|\bsuitable for (?:young )?(?:children|kids)\b|"
    r"\b(?:children|kids?|child) under (?:the age of )?(?:10|ten)\b|\bunder (?:the age of )?(?:10|ten)\b|"
    r"\b(?:allows?|allowing|permits?|accept(?:s)?|accommodates?|welcomes?) (?:young )?(?:children|kids)\b"
)
#: a count of the travellers after "we are" ("we are 2 Dutch girls", "they are 2 boys from Utrecht"): no age
_GROUP_AFTER = (r"\s*(?:[a-z]+\s+)?(?:girls|boys|guys|lads|ladies|women|men|friends|students|sisters|brothers|couples|"
                r"families|mates|colleagues|pals|buddies)\b")
_AGES_LIST = rf"({_AGE_WORD}(?:\s*(?:,|and|&)\s*{_AGE_WORD})*)"
_AGES = (
    re.compile(rf"\b(?:ages?|aged)\s+{_AGES_LIST}"),
    re.compile(r"\b(?:is|are|r|who's|whos|he's|hes|she's|shes|they're|theyre|turned|turning)\s+(\d{1,2}(?:\s*(?:,|and|&)\s*\d{1,2})*)\b"
               r"(?!\s*(?:people|of us|days|adults|nights|cities|persons|in total|altogether)|" + _GROUP_AFTER + ")"),
    # in words only after the child ("the twins are four"; "we are one family" is no age)
    re.compile(rf"\b(?:kids|children|twins|girls|boys|sons|daughters|son|daughter|he|she|they)\s+(?:who\s+)?(?:is|are)\s+{_AGES_LIST}\b"
               r"(?!\s*(?:people|of us|days|adults|nights|cities|persons)|" + _GROUP_AFTER + ")"),
    re.compile(rf"\(\s*(?:ages?\s+|aged\s+|(?:he's|hes|she's|shes|they're|theyre|they\s+are|is|are)\s+)?{_AGES_LIST}\s*(?:years?|yrs?|yo|y/o)?(?:\s+old)?\s*\)"),
    re.compile(r"\b(\d{1,2})[\s-]*(?:years?[\s-]*old|yo\b|y/o)"),
    # "one child of 11 years", "my two sons of 5 and 9 years", "they have 5 and 9 years"
    re.compile(rf"\b(?:of|have|has)\s+{_AGES_LIST}\s+years\b"),
    # "my two kids, 12 and 15", "(kids 11 and 13)", "kids 5 and 7"
    # in words after he's/she's ("our daughter shes six"; "she's one of the bridesmaids" is no age)
    re.compile(rf"\b(?:he's|hes|she's|shes|they're|theyre)\s+{_AGES_LIST}\b(?!\s*(?:people|of\b|days|adults|nights|cities|persons))"),
    # a bound under 10 for all of them: "all under 8", "both under 6"
    re.compile(r"\b(?:all|both|each|are)\s+(?:under|below|younger\s+than)\s+([2-9])\b"),
    # ages set off by dashes (read as " - "): "the kids — 6 and 9 —", "the kids — three of them, 5, 7, 10 —"
    re.compile(rf"(?<![\d\s])\s+-\s+(?:\w+\s+of\s+them,?\s*)?{_AGES_LIST}\s+-(?=\s)"),
    # (a form's count is no age: "Children: 2 (ages 11 and 13)", "Kids: 2" on a line of its own)
    re.compile(rf"\b(?:kids|children|sons|daughters|girls|boys|nieces|nephews|twins)(?:,?\s+|:\s*(?={_AGE_WORD}\s*(?:,|and|&)))"
               rf"{_AGES_LIST}\b"
               r"(?!\s*(?:people|of\b|days?|adults|nights?|weeks?|rooms?|tickets?|cities|persons|[/.]\d|\())"),
    # one child too, with nothing after the age but years or the end of the phrase: "our son, 5 years", "my daughter
    # 4 yrs", "my boy 8 and me" (not "my son 2 weeks", "my daughter 1 night")
    # (after a colon only with years: "my son: 4 years"; "Child: 1, age 12" is a form's count)
    re.compile(rf"\b(?:kid|child|son|daughter|girl|boy|niece|nephew)(?:,?\s+|:\s*(?={_AGE_WORD}\s*(?:years?|yrs?|y/?o)\b))"
               rf"{_AGES_LIST}\b"
               r"(?=\s*(?:years?\b|yrs?\b|y/?o\b|[,.;:!?)]|$|and\b|&|\+|-\s|me\b|us\b|with\b|plus\b))"),
)


def _age(word: str) -> int | None:
    return int(word) if word.isdigit() else parse_int(word)
_ROOMS = _T["rooms"]
_PLACES = alternation(_ROOMS["places"], boundary=False)
_ROOM_KINDS = tuple(_ROOMS["kinds"])
_PLACE_WORDS = tuple(w for w in _ROOMS["places"] if w.isalpha())
_NOT_PLACES = frozenset(_ROOMS["not_places"])
_FOOD_WORDS = alternation(_T["cuisines"]["food_words"])
_NOT_CUISINES = frozenset(_T["cuisines"]["not_words"])
_NATIONALITY_BEFORE = re.compile(_T["cuisines"]["nationality_before"])
_NOT_BETWEEN = alternation(["private", "shared"] + _ROOMS["not_between"])
_ROOM_ALONE, _SHARE_REFUSED = "room alone", "share refused"  # trigger kinds read as "not shared room"
ROOM_TRIGGERS: tuple[tuple[str, str], ...] = (
    # "an entire home", "a whole cabin", "our own place", "a complete apartment" (one word may stand between)
    # (not "the whole way home", "the whole trip home", "our own rental car": a journey, a time, a car)
    ("entire room", rf"\b(?:{alternation(_ROOMS['whole'], boundary=False)})\s+(?:(?!{_NOT_BETWEEN})[a-z0-9-]+\s+){{0,2}}(?:{_PLACES})\b"
                    r"(?![\s-]+(?:car|cars|truck|van|suv)\b)|"
                    r"\bentire\s+rooms?\b"),
    # "an apartment for us alone", "a flat entirely for us", "a house w no roommates", "a place to themselves"
    ("entire room", rf"\b(?:{_PLACES})\b(?:\s+[a-z-]+)?,?\s+(?:{'|'.join(_ROOMS['alone'] + _ROOMS['for_group'])})\b"),
    # "a room only for us", "rooms to ourselves": a room no stranger shares (not a whole place)
    (_ROOM_ALONE, rf"\brooms?\b(?:\s+[a-z-]+){{0,3}}\s+(?:{'|'.join(_ROOMS['alone'])})\b"),
    ("entire room", r"\bself[- ]catering\b"),
    ("private room", r"\bprivate\s+(?:bed)?rooms?\b"), ("private room", _ROOMS["private_after"]),
    ("private room", r"\b(?:our|my)\s+own\s+rooms?\b|\brooms?\s+(?:of|to)\s+(?:our|my)\s*(?:own|selves|self)\b"),
    ("shared room", (r"\bshar(?:ed|ing)\b(?=[^.;!?]{0,40}\b(?:rooms?|accommodations?|lodging|places?|spaces?|dorms?|stuff)\b)|"
                    r"\b(?:rooms?|accommodations?)\b[^.;!?]{0,25}?\bshar(?:ed|ing)\b|\bshare\s+(?:(?:a|an|the|our|one)\s+)?(?:rooms?|accommodations?|lodging|places?|spaces?|dorms?)\b|"
                    # "we don't want to share with anyone", "we don't want to share"
                    r"\bshar(?:e|ing)\s+with\s+(?:anyone|anybody|strangers|others|other\s+(?:people|guests|travell?ers))\b|"
                    r"\bto\s+share\b(?=\s*(?:[.,;!?]|$))|"
                    r"\bhostels?\b|\bdorms?\b|\bdormitor(?:y|ies)\b")),
    # "nothing shared", "we don't want to share anything": a refusal only ("costs shared" says nothing of rooms)
    (_SHARE_REFUSED, _ROOMS["share_bare"]), (_SHARE_REFUSED, _ROOMS["no_one_else"]),
)
#: a private room as the least they accept ("at least", "or better"): anything but a shared room
_FLOOR_BEFORE, _FLOOR_AFTER = re.compile(_ROOMS["floor_before"]), re.compile(_ROOMS["floor_after"])
_HOSTEL_WISH = re.compile(_ROOMS["hostel_wish"])
_SET_OFF = re.compile(_ROOMS["set_off"])
FLIGHT = _T["transport"]["flight"]
DRIVE = _T["transport"]["drive"]
NO_FLIGHT_PHRASES = re.compile(_T["transport"]["no_flight_phrases"] + "|" + _T["transport"]["no_flight_idioms"])
#: a refusal made soft ("if possible", "but will if I have to") is kept and asked; one taken back ("jk") is dropped
CONCESSIONS = re.compile(_T["transport"]["concessions"])
RETRACTIONS = re.compile(_T["transport"]["retractions"])
WILLING = re.compile(_T["transport"]["willing"])
_NO_NEED = re.compile(_T["transport"]["no_need"])
_SLIP_WORDS: dict[str, str] = dict(_T["transport"]["slip_words"])
_NOT_SLIPS = frozenset(_T["transport"]["not_slips"])
#: modes a request may name that a spec cannot require or rule out (only flights and self-driving)
OTHER_MODES = re.compile(r"\b(?:taxis?|cabs?|ubers?|lyfts?|bus|buses|coach|trains?|rail|railways?|amtrak|ferry|ferries|boats?)\b")
FLIGHT_WISH = re.compile(_T["transport"]["flight_wish"])
ROUTE = re.compile(_T["transport"]["route_statement"])
FLIGHT_KINDS = re.compile(_T["transport"]["flight_kinds"])
CUISINES_ALLOWED = ("Chinese", "American", "Italian", "Mexican", "Indian", "Mediterranean", "French")
UNSUPPORTED_FOOD = re.compile(
    r"\b(?:seafood|bbq|barbecue|pizza|sushi|thai|japanese|korean|vietnamese|greek|spanish|vegetarian|vegan|halal|"
    r"kosher|desserts|bakery|bakeries|fast food|tea|cafes?|steak(?:house)?s?)\b"
)
_NOT_FOOD_AFTER = re.compile(r"^[\s-]*(?:friends?|tourists?|people|family|citizens?|airlines?|express|couple|"
                             r"travell?ers?|passports?|dollars|football|style\s+(?:house|home)|quarter|market|ocean|sea|"
                             r"border|lick|history|historical|museum|heritage|culture|cultural|art|music|league|revolution|"
                             r"civil|consulate|embassy|village|district|neighbou?rhood|girl|boy|guy|man|woman|wife|husband|"
                             + alternation(_T["cuisines"]["not_food_after"], boundary=False) + r")\b")
#: "Native American", "Latin American": no cuisine
_NOT_FOOD_BEFORE = re.compile(r"\b(?:native|latin|african|north|south|central|pan|asian|indo|anglo)[\s-]+$")


@dataclass
class Wish:
    value: str | list[str] | None
    span: Span | None = None
    uncertain: bool = False
    notes: list[str] = field(default_factory=list)
    topic: bool = False  # the request talks about this subject (for the model questions)
    spans: list[Span] = field(default_factory=list)


_WORD = re.compile(r"[a-z0-9'$+-]+")


def _within(head: str, rx: re.Pattern, words: int) -> re.Match | None:
    """The last match of ``rx`` in ``head`` that starts within its last ``words`` words."""
    starts = [m.start() for m in _WORD.finditer(head)]
    if not starts:
        return None
    lo = starts[-words] if len(starts) >= words else 0
    found = [m for m in rx.finditer(head) if m.start() >= lo]
    return found[-1] if found else None


def _negated(text: Text, start: int, end: int, window: int = 6, concord: bool = True) -> bool:
    """Whether the wish at ``start`` is turned round: a negation within ``window`` words before it
    (in its clause, not past a comma), or a word that forbids it ("prohibits dogs"); a second negation
    before the first cancels it ("doesn't prohibit dogs", "won't ban a party", "no 'no pets' places"), except a "no"
    that repeats it (``concord``: "we ain't doing no driving"; a house rule's "don't want a place with no pets" cancels)."""
    before = " " + text.before(start, window, comma=True) + " "
    for phrase in NEUTRAL:
        if f" {phrase} " in before or before.endswith(f" {phrase} "):
            return False
    # (a dash ends its phrase: "no shared stuff - a whole place")
    lo = max(text.clause_of(start)[0], text.norm.rfind(",", 0, start) + 1, text.norm.rfind(" - ", 0, start) + 1)
    head = text.norm[lo:start]
    first = _within(head, _RESTRICTIVE, 3) or _within(head, _NEGATOR_RX, window)
    if first is None:
        if re.search(r"\bnon-\s*$", text.norm[max(0, start - 5):start]):
            return True
        after = text.norm[end:text.clause_of(start)[1] if text.clause_of(start)[1] > end else len(text.norm)]
        # "shared rooms are not ok": past the noun the wish word qualifies
        after = re.sub(r"^\s*(?:rooms?|accommodations?|dorms?|spaces?|places?|lodging)\b", "", after)
        return _AFTER_NEGATION.match(after) is not None
    again = _within(head[:first.start()], _NEGATOR_RX, 8)
    if concord and again is not None and first.group(0) == "no" and again.group(0) in _CONCORD:
        return True  # "we ain't doing no driving": the "no" repeats the negation
    if again is not None and (re.search(r"\b(?:and|or|but)\b|[,&]", head[again.end():first.start()])
                              or (first.group(0) == "nor" and again.group(0) == "neither")):
        again = None  # "no flights and no self-driving", "neither shared nor …": one negation each
    return again is None


_NEGATOR_RX = re.compile(r"\b(?:" + "|".join(re.escape(n) for n in sorted(NEGATORS, key=len, reverse=True)) + r")\b")
_CONCORD = frozenset(_T["concord"])
NEGATOR_RX, RESTRICTIVE = _NEGATOR_RX, _RESTRICTIVE  # for the audit of words no reading used


def trigger_spans(text: Text) -> dict[str, list[Span]]:
    """Every word of the request that speaks of a wish, by wish (used or not by its reading)."""
    s = text.norm
    out: dict[str, list[Span]] = {"house_rule": [], "room_type": [], "transportation": []}
    for patterns in HOUSE_RULE_TRIGGERS.values():
        for pat in patterns:
            out["house_rule"] += [Span(m.start(), m.end()) for m in re.finditer(pat, s)]
    out["house_rule"] += [Span(m.start(), m.end()) for m in CHILD_RULE.finditer(s)]
    for _, pat in ROOM_TRIGGERS:
        out["room_type"] += [Span(m.start(), m.end()) for m in re.finditer(pat, s)]
    for pat in (FLIGHT, DRIVE):
        out["transportation"] += [Span(m.start(), m.end()) for m in re.finditer(pat, s)]
    return out


def _with_negator(text: Text, start: int, end: int) -> Span:
    """The span from the negation to the trigger, for evidence ("we'd rather not fly")."""
    lo = max(text.clause_of(start)[0], text.norm.rfind(",", 0, start) + 1, start - 60)
    found = [m.start() for m in _NEGATOR_RX.finditer(text.norm, lo, start)]
    if not found:
        return Span(start, end)
    # back to the start of the words leading to the negation ("we'd rather not", "none of us")
    head = text.norm[lo:found[0]]
    lead = re.search(r"(?:\b(?:we|i|we'd|i'd|we'll|i'll|we're|i'm|please|would|rather)\b\s*)+$", head)
    return Span(lo + lead.start() if lead else found[0], end)


def _neutral(text: Text, start: int, end: int) -> bool:
    before = " " + text.before(start, 6) + " "
    if any(f" {p} " in before for p in NEUTRAL) or _NO_NEED.search(text.norm, max(0, start - 30), start):
        return True  # "we don't mind flying", "no need to fly"
    if ROUTE.match(text.norm, start) and not _negated(text, start, end):
        return True  # "we'll fly out of Los Angeles": the route, no wish
    clause_end = max(text.clause_of(start)[1], end)
    return NEUTRAL_AFTER.match(text.norm[end:min(end + 40, clause_end)]) is not None


#: the words before a mode of transport that make it the one a comparison turns down: "rather
#: drive than fly", "driving instead of flying", "prefer cars over planes" (a preference: kept as a
#: rule to confirm)
_DISFAVOURED = re.compile(
    r"(?:\b(?:rather than|instead of)|\b(?:rather|sooner)\b[^.;!?]{1,40}\bthan|"
    r"\bprefer\w*\s+(?!not\b)(?:to\s+)?\S[^.;!?]{0,30}?\b(?:to|over))\s+(?:(?:by|take|taking|a|an|the)\s+)?$"
)


_COMPARISON = re.compile(r"\b(?:rather than|instead of|over|sooner than)\b")


def _disfavoured(text: Text, start: int) -> int | None:
    """Where the comparison that turns down the mode at ``start`` begins (None: no comparison)."""
    lo = max(text.clause_of(start)[0], start - 60)
    m = _DISFAVOURED.search(text.norm[lo:start])
    return None if m is None else lo + m.start()


def _hedged(text: Text, pos: int) -> bool:
    a, b = text.clause_of(pos)
    return HEDGES.search(text.norm[a:b]) is not None


# ------------------------------------------------------------------ house rules
def _child_ages(text: Text, pos: int, spans: list[Span] | None = None) -> list[int]:
    """The ages under 18 given in the sentence at ``pos`` (or the next); the stretches that give them go to ``spans``."""
    a, b = text.sentence_of(pos)
    # the ages may follow in the next sentence ("… my two daughters and me? … The girls are 7 and 11.")
    bounds = text.sentence_bounds
    idx = next((i for i, (x, y) in enumerate(bounds) if x == a), None)
    if idx is not None and idx + 1 < len(bounds):
        b = max(b, bounds[idx + 1][1])
    chunk = text.norm[a:b]
    ages: list[int] = []
    for rx in _AGES:
        for m in rx.finditer(chunk):
            found = [0 if _MONTHS.match(chunk, a1.start()) else _age(a1.group(0))  # "baby is 10 months": under a year
                     for a1 in re.finditer(_AGE_WORD, chunk[:m.end(1) + 12]) if a1.start() >= m.start(1) and a1.end() <= m.end(1)]
            young = [x for x in found if x is not None and x <= 17]
            ages += young
            if young and spans is not None:
                spans.append(Span(a + m.start(), a + m.end()))
    return ages


def _travels(text: Text, m: re.Match, child: bool = True) -> bool:
    """Whether a child word names a traveller: not one left at home ("we'll leave the kids with my mother"),
    a time ("since we were kids"), the one the trip is to see ("to meet our grandson"), or a visitor's
    ("they'll come round to us with the baby")."""
    s = text.norm
    head, tail = s[max(0, m.start() - 40):m.start()], s[m.end():m.end() + 40]
    if not child and _NEGATION_ELSEWHERE.search(head):
        return True  # "we can't leave the cat"
    if any(rx.search(head) for rx in _NOT_TRAVELLING_BEFORE) or any(rx.search(tail) for rx in _NOT_TRAVELLING_AFTER) or (
            child and (any(rx.search(head) for rx in _BORN) or any(rx.search(tail) for rx in _BORN_AFTER))):
        return False
    a, b = text.clause_of(m.start())
    visit = _VISIT.search(s, a, b)
    # "they'll come round to us with the baby": who comes is the visit's subject, not the travellers
    return visit is None or re.search(r"\b(?:we|i)\b(?:'ll|'d| will| would| can| could)?\s+$", s[a:visit.start()]) is not None


def _grown(text: Text, m: re.Match) -> bool:
    """ "our teenage kids", "broke college kids", "three children, all teenagers": no child under 10."""
    s = text.norm
    return any(rx.search(s[max(0, m.start() - 40):m.start()]) for rx in _GROWN) or \
        any(rx.search(s[m.end():m.end() + 30]) for rx in _GROWN_AFTER)


def _children(text: Text) -> Wish:
    s = text.norm
    for m in CHILD_RULE.finditer(s):
        if not _negated(text, m.start(), m.end(), 4):
            return Wish("children under 10", Span(m.start(), m.end()), topic=True)
    # an infant by airline code ("2 ADT + 1 INF"): under 2
    for m in _PAX.finditer(s):
        if m.group("code") == "inf" and not _negated(text, m.start(), m.end(), 3):
            return Wish("children under 10", Span(m.start(), m.end()), topic=True)
    # a traveller named by an age under 10 ("our 3 yr old", "a 9 month old", "Mia Reyes (age 3)"), unless a pet's
    for m in [*AGE_NOUN.finditer(s), *_AGE_TAG.finditer(s)]:
        n = next(v for k, v in m.groupdict().items() if k in ("n", "n2", "n3") and v)
        age = 0 if m.groupdict().get("mo") else _age(n)
        if age is not None and age < 10 and _travels(text, m) and not re.match(r"\s+" + ANIMALS, s[m.end():]) and \
                not re.search(r"(?:" + ANIMALS + r"|\bpets?\b:?)(?:\s+[a-z]+)??(?:\s+(?:is|who's|who\s+is|that's|aged?)\s+|\W*)(?:(?:about|around|now|just|only)\s+)?$",
                              s[max(0, m.start() - 30):m.start()]):  # "our dog is 3 years old" (not "2 dogs and our 4 year old")
            return Wish("children under 10", Span(m.start(), m.end()), topic=True)
    # a brother, a sister, a cousin named with an age under 10 right after ("my little brother (hes 7)")
    for m in _AGED_ONLY.finditer(s):
        age = _ATTACHED_AGE.match(s, m.end())
        n = _age(age.group(1)) if age else None
        if n is not None and n < 10 and _travels(text, m) and not _negated(text, m.start(), m.end(), 3):
            return Wish("children under 10", Span(m.start(), age.end()), topic=True)
    named = [m for m in (*CHILD_WORDS.finditer(s), *_PAX.finditer(s)) if not _negated(text, m.start(), m.end(), 3)]
    hits = [m for m in named if _travels(text, m)]
    grown = [m for m in hits if _grown(text, m)]
    hits = [m for m in hits if m not in grown]
    # "both above 10": the words that make them grown are explained, for the audit
    older = [Span(m.end(), m.end() + g.end()) for m in grown for g in
             (rx.match(s[m.end():m.end() + 30]) for rx in _GROWN_AFTER) if g]
    # sons, daughters, girls and boys count only with their ages given
    kids = [m for m in hits if not _FAMILY.fullmatch(m.group(0))]
    family = [m for m in hits if m not in kids]
    if not hits:
        if named or re.search(r"\b(?:no kids|without kids|no children|adults only|adults-only)\b", s):
            return Wish(None, topic=True, spans=older)
        return Wish(None)
    said: list[Span] = []  # the stretches giving ages: explained, for the audit
    ages = sorted({a for m in hits for a in _child_ages(text, m.start(), said)})
    first = (kids or family)[0]
    span = Span(first.start(), first.end())
    if ages:
        if any(a < 10 for a in ages):
            return Wish("children under 10", span, topic=True, spans=[span, *said])
        return Wish(None, span, topic=True, notes=[f"children aged {', '.join(map(str, ages))}: no children-under-10 rule needed"],
                    spans=[span, *said])
    if not kids:
        grown = [m for m in family if re.search(r"\b(?:adult|grown(?:-up)?|teenage|college|older|married)\s+(?:\w+\s+)?$",
                                                  s[max(0, m.start() - 20):m.start()])]
        if len(grown) == len(family):
            return Wish(None, topic=True)
        # "my son and I": a son of any age; the rule needs to know whether one is under 10
        return Wish(None, span, True, [f"{text.quote_span(span)!r}: is anyone under 10 (the place must allow children)?"],
                    topic=True)
    if _YOUNG.search(s):
        return Wish("children under 10", span, topic=True)
    return Wish("children under 10", span, True, ["travelling with children whose ages are not given"], topic=True)


def house_rules(text: Text) -> Wish:
    """Every house rule the request asks for (a list when several)."""
    s = text.norm
    found: list[tuple[int, str, Span, bool]] = []
    notes: list[str] = []
    topic = False
    for rule, patterns in HOUSE_RULE_TRIGGERS.items():
        for pat in patterns:
            for m in re.finditer(pat, s):
                topic = True
                if rule == "parties" and re.match(r"\s+of\b", s[m.end():]):
                    continue  # "a party of five" is a count
                w0 = m.start("w") if "w" in m.groupdict() else m.start()  # the wish word itself
                if rule == "pets" and (not _travels(text, m, child=False)
                                       or _NOT_ANIMAL_BEFORE.search(s, max(0, m.start() - 12), m.start())
                                       or _NOT_ANIMAL_AFTER.match(s[m.end():m.end() + 20])):
                    continue  # "we'll leave the dog with a sitter", "hot dogs"
                if rule == "pets" and m.group(0) in _AMBIGUOUS_ANIMALS and (
                        _ANIMAL_COMPOUND.match(s, m.end()) or not _ANIMAL_TRAVELS.search(s, *text.clause_of(m.start()))):
                    continue  # "my advisor's old lab", "a lab coat", "an early bird flight": no animal
                neg = _negated(text, w0, m.end(), 4, concord=False) or _REFUSED_AFTER.match(s[m.end():]) is not None
                if neg and rule == "pets" and _NEGATION_ELSEWHERE.search(s, max(0, m.start() - 40), m.start()):
                    neg = False  # "we can't leave the cat", "we won't fly with the dog"
                restriction = re.match(r"\s*(?:restrictions?|rules? against|bans?|limits?)\b", s[m.end():])
                if restriction:
                    neg = not neg  # "not subject to visitor restrictions": visitors welcome
                if neg:
                    if rule == "smoking":
                        notes.append("non-smoking is not a house rule tripsmt can require (listings say which allow smoking)")
                    continue
                found.append((m.start(), rule, Span(m.start(), m.end()), _hedged(text, m.start())))
                break
    kids = _children(text)
    topic = topic or kids.topic
    notes += kids.notes
    if kids.value:
        found.append((kids.span.start if kids.span else 0, kids.value, kids.span, kids.uncertain))
    rules: list[str] = []
    spans: list[Span] = []
    uncertain = False
    for _, rule, span, unc in sorted(found, key=lambda f: f[0]):
        if rule not in rules:
            rules.append(rule)
            spans.append(span)
            uncertain = uncertain or unc
    if not rules:
        return Wish(None, notes=notes, topic=topic, uncertain=kids.uncertain, spans=kids.spans)
    value: str | list[str] = rules[0] if len(rules) == 1 else rules
    return Wish(value, _cover(spans), uncertain, notes, topic, spans + [x for x in kids.spans if x not in spans])


def _cover(spans: list[Span]) -> Span:
    return Span(min(s.start for s in spans), max(s.end for s in spans))


# ------------------------------------------------------------------ room type
def room_type(text: Text) -> Wish:
    s = text.norm
    positive: list[tuple[str, Span]] = []
    not_shared: list[Span] = []
    topic = bool(re.search(r"\b(?:rooms?|accommodations?|lodging|stay)\b", s))
    hedged = False
    wished = False  # a shared room said, or a hostel or dorm with a word that they want one
    for value, pat in ROOM_TRIGGERS:
        for m in re.finditer(pat, s):
            span = Span(m.start(), m.end())
            if any(span.overlaps(p[1]) for p in positive) or any(span.overlaps(x) for x in not_shared):
                continue
            hedged = hedged or _hedged(text, m.start())
            at = m.start()
            if value in ("shared room", _SHARE_REFUSED) and "shar" in m.group(0):
                # "rooms that aren't shared", "non-shared rooms": read the negation where "shared" is
                at = m.start() + m.group(0).rfind("shar")
            neg = _negated(text, at, m.end(), 5)
            if value in (_ROOM_ALONE, _SHARE_REFUSED):
                if neg == (value == _SHARE_REFUSED):
                    not_shared.append(_with_negator(text, at, m.end()) if neg else span)
                continue
            if value == "private room" and not neg:
                floor = _FLOOR_BEFORE.search(s, max(0, m.start() - 25), m.start()) or _FLOOR_AFTER.match(s[m.end():])
                if floor:
                    not_shared.append(span)
                    continue
            if value == "shared room":
                (not_shared.append(_with_negator(text, at, m.end())) if neg else positive.append((value, span)))
                if not neg and ("shar" in m.group(0) or _HOSTEL_WISH.search(s, *text.clause_of(m.start()))):
                    wished = True
            elif not neg:
                positive.append((value, span))
    notes: list[str] = []
    # "a whole apartmnet", "our own cotage": a slip in the word for the place rented whole, read and confirmed
    for m in re.finditer(rf"\b(?:{alternation(_ROOMS['whole'], boundary=False)})\s+([a-z]{{5,12}})\b", s):
        span = Span(m.start(), m.end())
        word = m.group(1)
        if word in _PLACE_WORDS or any(span.overlaps(p[1]) for p in positive) or _negated(text, m.start(), m.end(), 5):
            continue
        if near_word(word, _PLACE_WORDS, not_words=_NOT_PLACES) is not None:
            positive.append(("entire room", span))
            hedged = True
            notes.append(f"read {text.quote(m.start(1), m.end(1))!r} as a place rented whole")
    # "a privte room", "shraed rooms": a slip in the word for the kind, read and confirmed
    for m in re.finditer(r"\b([a-z]{5,9})\s+(?:rooms?|dorms?|accommodations?)\b", s):
        kind = near_word(m.group(1), _ROOM_KINDS, not_words=frozenset({"shaped", "sharer", "entree", "priced"}))
        span = Span(m.start(), m.end())
        if kind is None or m.group(1) in _ROOM_KINDS or any(span.overlaps(p[1]) for p in positive) or \
                any(span.overlaps(x) for x in not_shared):
            continue
        value = f"{kind} room"
        hedged = True
        notes.append(f"read {text.quote(m.start(1), m.end(1))!r} as {kind!r}")
        if value == "shared room" and _negated(text, m.start(), m.end(), 5):
            not_shared.append(_with_negator(text, m.start(), m.end()))
        elif not _negated(text, m.start(), m.end(), 5):
            positive.append((value, span))
    kinds = list(dict.fromkeys(v for v, _ in positive))
    if "shared room" in kinds and not wished:
        hedged = True  # "we met in a hostel years ago": named, not wished
    for v, sp in positive:
        a, b = text.clause_of(sp.start)
        if v == "shared room" and PERMISSIVE.search(s[a:b]):
            hedged = True  # "rooms may be shared", "a dorm is fine": allowed, perhaps not required
    if not_shared and kinds and "shared room" not in kinds and len(kinds) == 1 and all(
            _COMPARISON.search(s[max(0, sp.start - 30):sp.start + 12]) or sp.start > positive[0][1].start
            or _SET_OFF.fullmatch(s, sp.end, positive[0][1].start) for sp in not_shared):
        # "a private room rather than a shared dorm", "whole apartment, not share with others": the kind asked
        # for, then the refusal that explains it, is the wish (a refusal stated first, "neither shared ... and
        # should be private rooms", is wider and kept, to confirm)
        spans = [sp for _, sp in positive] + not_shared
        return Wish(kinds[0], positive[0][1], hedged, notes, True, spans)
    if not_shared:
        spans = not_shared + [sp for _, sp in positive]
        note = list(notes)
        unc = hedged
        if kinds:
            note.append(f"also says {', '.join(repr(text.quote_span(sp)) for _, sp in positive)}: "
                        "kept the wider 'not shared room'; confirm")
            unc = True
        return Wish("not shared room", _cover(spans), unc, note, True, spans)
    if not kinds:
        return Wish(None, topic=topic)
    if len(kinds) > 1:
        shown = ", ".join(repr(text.quote_span(sp)) for _, sp in positive)
        return Wish(kinds[0], _cover([sp for _, sp in positive]), True,
                    notes + [f"the request names several room types: {shown}"], True)
    return Wish(kinds[0], positive[0][1], hedged, notes, True, [sp for _, sp in positive])


# ------------------------------------------------------------------ transportation
def transportation(text: Text) -> Wish:
    wish = _transportation(text)
    for m in OTHER_MODES.finditer(text.norm):
        wish.notes.append(f"{text.quote(m.start(), m.end())!r}: a spec can rule out flights or self-driving, not "
                          "other modes; tripsmt picks among flights, self-driving and taxis")
    return wish


def _new_subject(s: str, start: int, other: str) -> bool:
    """ "no flights we're driving": the negation is the other mode's, and a new subject says how they go."""
    return re.search(other + r"[\s,.!-]*\b(?:we|i)(?:'re|'ll|'m|\s+are|\s+will|\s+am)?\s+(?:\w+\s+){0,2}$",
                     s[max(0, start - 50):start]) is not None


def _transportation(text: Text) -> Wish:
    s = text.norm
    banned: dict[str, list[Span]] = {"no flight": [], "no self-driving": []}
    preferred: list[tuple[str, Span]] = []  # a mode a comparison turns down ("rather take the train than the car")
    topic = False
    hedged = False
    for value, pat in (("no flight", FLIGHT), ("no self-driving", DRIVE)):
        for m in re.finditer(pat, s):
            topic = True
            if _neutral(text, m.start(), m.end()):
                continue
            if (turned_down := _disfavoured(text, m.start())) is not None:
                preferred.append((value, Span(turned_down, m.end())))
            elif (_negated(text, m.start(), m.end()) and not _new_subject(s, m.start(), DRIVE if pat == FLIGHT else FLIGHT)) \
                    or re.search(r"non-self", m.group(0)):
                banned[value].append(_with_negator(text, m.start(), m.end()))
                hedged = hedged or _hedged(text, m.start())
    for m in NO_FLIGHT_PHRASES.finditer(s):
        topic = True
        banned["no flight"].append(Span(m.start(), m.end()))
    slips = []
    # "no fyling pls", "we can't dirving": a slip in the mode refused, read and confirmed
    for m in re.finditer(rf"(?:{_NEGATOR_RX.pattern})\s+(?:(?:want|wanna|like|do|to|any|more|go|going|for)\s+)?([a-z]{{5,10}})\b", s):
        word = m.group(1)
        if re.fullmatch(FLIGHT, word) or re.fullmatch(DRIVE, word) or (near := near_word(word, list(_SLIP_WORDS), not_words=_NOT_SLIPS)) is None:
            continue
        topic = True
        if not banned[_SLIP_WORDS[near]]:  # "NO FLIGHTS, i hate flyng": said already in so many words
            banned[_SLIP_WORDS[near]].append(Span(m.start(), m.end()))
            slips.append(f"read {text.quote(m.start(1), m.end(1))!r} as {near!r}")
            hedged = True
    taken_back, soft, willing = [], [], []
    for value, spans in banned.items():
        # "we'd rather not fly but will if it's way cheaper": a preference, no refusal
        willing += [sp for sp in spans if WILLING.search(s, sp.end, max(text.sentence_of(sp.start)[1], sp.end))]
        spans = [sp for sp in spans if sp not in willing]
        kept = [sp for sp in spans if not RETRACTIONS.match(s, sp.end)]
        taken_back += [sp for sp in spans if sp not in kept]
        banned[value] = kept
        for sp in kept:
            a, b = text.sentence_of(sp.start)
            if (c := CONCESSIONS.search(s, a, max(b, sp.end))) is not None:
                soft.append(f"{text.quote(c.start(), c.end())!r} makes {text.quote_span(sp)!r} soft: a rule or a wish?")
    if willing and not any(banned.values()) and not taken_back:
        return Wish(None, None, False, [f"{text.quote_span(willing[0])!r} is a preference, not a refusal"], True, willing)
    if taken_back and not any(banned.values()):
        return Wish(None, None, False, [f"{text.quote_span(taken_back[0])!r} is taken back"], True, taken_back)
    hedged = hedged or bool(soft)
    hits = [k for k, v in banned.items() if v]
    wish = FLIGHT_WISH.search(s)
    if wish is not None and (_negated(text, wish.start(), wish.end()) or FLIGHT_KINDS.search(s)):
        kind = FLIGHT_KINDS.search(s)
        if kind and not hits:
            return Wish(None, notes=[f"{text.quote(kind.start(), kind.end())!r}: a spec can require flights, not a "
                                     "kind of flight"], topic=True)
        wish = None
    if wish is not None and hits in ([], ["no self-driving"]):
        # "flights only, she will not drive": flying only already leaves the car out
        spans = [Span(wish.start(), wish.end())] + banned["no self-driving"]
        # "I'd like to fly out of Denver": a wish to fly, or only the route? asked
        route = [f"{text.quote(wish.start(), wish.end())!r} says the route: is flying required?"] \
            if any(ROUTE.match(s, f.start()) for f in re.finditer(FLIGHT, s[:wish.end()]) if f.start() >= wish.start()) else []
        return Wish("flight", _cover(spans), _hedged(text, wish.start()) or bool(route), route, True, spans)
    if not hits:
        if preferred:
            value, span = preferred[0]
            mode = "flights" if value == "no flight" else "driving"
            return Wish(None, None, True, [f"{text.quote_span(span)!r} is a preference: are {mode} ruled out?"], True,
                        [sp for _, sp in preferred])
        return Wish(None, topic=topic)
    if len(hits) == 2:
        spans = banned["no flight"] + banned["no self-driving"]
        return Wish("no flight", _cover(spans), True,
                    ["the request rules out both flights and self-driving; tripsmt's spec holds one: kept 'no flight'"],
                    True, spans)
    spans = banned[hits[0]]
    return Wish(hits[0], _cover(spans), hedged, slips + soft[:1], True, spans)


# ------------------------------------------------------------------ cuisines
def cuisines(text: Text, known: tuple[str, ...] = CUISINES_ALLOWED) -> Wish:
    s = text.norm
    found: list[str] = []
    spans: list[Span] = []
    notes: list[str] = []
    for m in re.finditer(r"\b(" + "|".join(c.lower() for c in known) + r")\b", s):
        name = next(c for c in known if c.lower() == m.group(1))
        if _NOT_FOOD_AFTER.match(s[m.end():]) or _NOT_FOOD_BEFORE.search(s[max(0, m.start() - 10):m.start()]):
            continue
        if _NATIONALITY_BEFORE.search(s[max(0, m.start() - 30):m.start()]) and not re.match(
                rf"\s+(?:[a-z]+\s+)?{_FOOD_WORDS}", s[m.end():]):
            notes.append(f"{text.quote(m.start(), m.end())!r} says who someone is, not a cuisine to eat")
            continue  # "I am Italian": who the writer is
        if _negated(text, m.start(), m.end(), 4):
            notes.append(f"not {name}: tripsmt can require cuisines, not rule them out")
            continue
        if name not in found:
            found.append(name)
            spans.append(Span(m.start(), m.end()))
    # "itallian food", "mexcian restaurants": a slip in a cuisine's name beside a food word, read and confirmed
    lower = {c.lower(): c for c in known}
    slips = []
    for m in re.finditer(rf"\b([a-z]{{5,14}})\s+(?:[a-z]+\s+)?{_FOOD_WORDS}", s):
        word = m.group(1)
        name = lower.get(near_word(word, list(lower), not_words=_NOT_CUISINES) or "") if word not in lower else None
        if name is None or name in found or _negated(text, m.start(), m.end(), 4):
            continue
        found.append(name)
        spans.append(Span(m.start(1), m.end(1)))
        slips.append(f"read {text.quote(m.start(1), m.end(1))!r} as {name}")
    for m in UNSUPPORTED_FOOD.finditer(s):
        notes.append(f"{text.quote(m.start(), m.end())!r} is not one of the cuisines a spec can require "
                     f"({', '.join(known)})")
    topic = bool(found or notes or re.search(r"\b(?:food|cuisines?|restaurants?|eat|dining|dine|meals?)\b", s))
    if not found:
        return Wish(None, notes=notes, topic=topic)
    return Wish(found, _cover(spans), bool(slips), slips + notes, True, spans)

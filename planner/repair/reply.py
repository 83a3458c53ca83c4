"""Reading the user's answer to a menu of suggestions.

A reply is read by rules first (:func:`read_reply`): a number, ``yes`` / ``no`` / ``quit``, a
preference in words ("I won't change the budget", "no flying", "keep the destination"), the
user's own change ("make it $2,500", "try Chicago instead", "stops are fine", "add Emirates"),
or several of these at once ("no, but I could go to Chicago"). Names (cities, states, airlines,
attraction categories) come from the database. When the rules cannot read a reply and a model
backend is given, :func:`read_with_model` lets the model choose among the readings the rules
*can* act on (scored, never free text); the reading is always shown back to the user.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any

from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.repair import alternatives as alt
from tripsmt.planner.repair import groups as G
from tripsmt.planner.repair.suggest import Change, money
from tripsmt.planner.spec import CUISINES, ROOM_TYPES, TripSpec

CHOOSE, ACCEPT, REJECT, QUIT, PREFER, CHANGE, HELP, UNKNOWN = (
    "choose", "accept", "reject", "quit", "prefer", "change", "help", "unknown")
#: the problem of a reply the rules could not read at all (only such a reply goes to the model)
UNREAD = "I could not read that"


@dataclass
class Reply:
    """What a reply means. ``kind`` is the main act; ``locks`` are wishes the user will not
    have changed, ``changes`` the user's own changes; ``reading`` says it back in words."""

    text: str
    kind: str = UNKNOWN
    choice: int | None = None  # 1-based menu number (ACCEPT: 1)
    locks: set[str] = field(default_factory=set)
    unlocks: set[str] = field(default_factory=set)
    changes: list[Change] = field(default_factory=list)
    problem: str | None = None  # why it could not be read (shown to the user)
    source: str = "rules"  # "rules" | "model"

    @property
    def reading(self) -> str:
        parts = []
        if self.kind == CHOOSE or self.kind == ACCEPT:
            parts.append(f"take suggestion {self.choice}")
        elif self.kind == REJECT:
            parts.append("none of these")
        elif self.kind == QUIT:
            parts.append("stop here")
        parts += [f"keep {G.WISHES[g].title}" for g in sorted(self.locks)]
        parts += [f"{G.WISHES[g].title} may change" for g in sorted(self.unlocks)]
        parts += [c.text for c in self.changes]
        return "; ".join(parts) or "(not understood)"

    def to_dict(self) -> dict[str, Any]:
        return {"text": self.text, "kind": self.kind, "choice": self.choice, "locks": sorted(self.locks),
                "unlocks": sorted(self.unlocks), "changes": [c.to_dict() for c in self.changes],
                "reading": self.reading, "source": self.source, "problem": self.problem}


# ---------------------------------------------------------------------------------- vocabulary
_QUIT = r"(q|quit|exit|stop|bye|cancel|abort|give up|forget it|i give up|no thanks?, ?bye)"
_YES = (r"(y|yes|yeah|yep|yup|ok|okay|sure|agree|i agree|fine|sounds good|good|great|perfect|do it|go ahead|"
        r"accept|accepted|let'?s do (it|that)|that works|works for me|deal|alright|all right)")
_NO = r"(n|no|nope|nah|not really|none|none of (these|them|those)|i disagree|disagree|refuse|reject|neither)"
_ORDINALS = {"first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "last": -1,
             "one": 1, "two": 2, "three": 3, "four": 4, "five": 5}
_NEG = (r"(won'?t|will not|wont|do not|don'?t|dont|can'?t|cannot|can not|not going to|refuse to|never|rather not|"
        r"would rather not|prefer not to|no way i'?ll|not willing to|unwilling to)")
_CHANGE_VERBS = (r"(change|changing|raise|raising|increase|increasing|touch|give up|drop|dropping|relax|relaxing|"
                 r"move|modify|alter|switch|spend more|pay more|go over|exceed|lose|give|compromise on)")
_FIXED = (r"(is|are|stays?|must stay|has to stay|is fixed|fixed|is firm|firm|is final|final|is a must|a must|"
          r"matters?|non-?negotiable|is non-?negotiable|is important|important|is essential|essential|"
          r"is required|required|is set|set in stone|is not negotiable|not negotiable|can'?t change|won'?t change)")
_OK = r"(is|are)? ?(fine|ok|okay|alright|all right|acceptable|negotiable|flexible|no problem|not a problem|good)"
_DROP = (r"(drop|forget|remove|skip|ignore|never ?mind|don'?t care about|do not care about|no need for|"
         r"without|lose|scrap|abandon|get rid of|give up( on)?)")


def _wordy(word: str) -> str:
    return r"(?<![\w-])" + re.escape(word) + r"(?![\w-])"


def _group_words() -> list[tuple[str, str]]:
    pairs = [(w, g.name) for g in G.WISHES.values() for w in g.words if w != "$"]
    return sorted(pairs, key=lambda p: -len(p[0]))


def _mentions(text: str) -> list[tuple[int, str]]:
    """(position, group) for every wish word in ``text``; longer words win."""
    taken: list[tuple[int, int]] = []
    out = []
    for word, group in _group_words():
        for m in re.finditer(_wordy(word), text):
            if any(a < m.end() and m.start() < b for a, b in taken):
                continue
            taken.append((m.start(), m.end()))
            out.append((m.start(), group))
    return sorted(out)


def _names(db: TravelDB | None, spec: TripSpec) -> dict[str, list[str]]:
    if db is None:
        return {"cities": [], "states": [], "airlines": [], "categories": []}
    return {"cities": db.city_names(), "states": db.state_names(), "airlines": db.airlines(),
            "categories": db.categories()}


def _find_names(text: str, names: list[str]) -> list[tuple[int, str]]:
    """Names in ``text`` (case-insensitive, whole words, longest first), with positions."""
    found, taken = [], []
    for name in sorted(names, key=len, reverse=True):
        for m in re.finditer(_wordy(name.lower()), text):
            if any(a < m.end() and m.start() < b for a, b in taken):
                continue
            taken.append((m.start(), m.end()))
            found.append((m.start(), name))
    return sorted(found)


_NUM = r"\d[\d,]*(?:\.\d+)?"
_AMOUNT = re.compile(
    rf"\$\s?(?P<a>{_NUM})\s*(?P<am>k|thousand)?"
    rf"|(?P<b>{_NUM})\s*(?:(?P<bm>k|thousand)\b\s*(?:\$|dollars?|usd|bucks)?|(?:\$|dollars?|usd|bucks))"
    rf"|(?:budget|make it|raise it|raise the budget|increase it|increase the budget|up to|go up to|spend|to|of|at)"
    rf"\s+(?:to\s+)?(?P<cd>\$)?(?P<c>{_NUM})\s*(?P<cm>k|thousand)?", re.IGNORECASE)


#: after a number, a unit that makes it no amount of money ("make it 4 days", "make it 3 people")
_NOT_MONEY = re.compile(r"\s*(?:days?|nights?|weeks?|people|persons?|travell?ers?|adults?|cities|city|stops?|hours?)\b"
                        r"|[e][+-]?\d", re.IGNORECASE)


def _amount(text: str) -> float | None:
    for m in _AMOUNT.finditer(text):
        key = next(k for k in "abc" if m.group(k) is not None)
        before = text[max(0, m.start(key) - 3):m.start(key)].rstrip("$ ")
        if _NOT_MONEY.match(text, m.end(key)) or before.endswith("-"):
            continue  # "4 days", "$1e308", "-$500": no budget
        num, mult = m.group(key), m.group(key + "m")
        try:
            value = float(num.replace(",", ""))
        except ValueError:
            continue
        if mult:
            value *= 1000
        if key != "c" or m.group("cd") or value >= 10:  # a bare "to 2" is not a budget; "$0" is one (a bad one)
            return value
    return None


# ---------------------------------------------------------------------------------- the reader
def read_reply(text: str, *, spec: TripSpec, options: int, db: TravelDB | None = None,
               feedback: bool = True) -> Reply:
    """Read ``text`` as an answer to a menu of ``options`` suggestions for ``spec``.

    With ``feedback=False`` (the "no feedback" ablation) only yes / no / quit / a number count.
    """
    raw = text.strip()
    t = " ".join(raw.lower().replace("’", "'").split())
    t = t.rstrip(".!")
    reply = Reply(raw)
    if not t:
        reply.kind, reply.problem = UNKNOWN, "empty answer"
        return reply
    if t in ("?", "h", "help", "what can i say", "options"):
        reply.kind = HELP
        return reply
    if re.fullmatch(_QUIT, t):
        reply.kind = QUIT
        return reply
    num = _number(t, options)
    if num is not None:
        if not 1 <= num <= options:
            reply.kind, reply.problem = UNKNOWN, (f"there is no suggestion {num} (choose 1-{options})" if options
                                                  else "there is no suggestion to take")
            return reply
        reply.kind, reply.choice = CHOOSE, num
        return reply
    head = re.match(rf"^{_YES}\b[,.!]?\s*", t)
    if head and not re.match(rf"^{_YES}\s*,?\s*but\b", t):
        rest = t[head.end():]
        if not rest or not feedback:
            if options == 0:
                reply.kind, reply.problem = UNKNOWN, "there is no suggestion to accept"
                return reply
            reply.kind, reply.choice = ACCEPT, 1
            return reply
    no_head = re.match(rf"^{_NO}(?:$|[,.!;:]\s*|\s+(?=(?:but|i|we|that|thanks|thank|sorry|not|nothing|none)\b))(but\s*)?", t)
    if not feedback:
        if no_head:
            reply.kind = REJECT
            return reply
        reply.kind, reply.problem = UNKNOWN, "answer yes, no, a number or quit"
        return reply
    names = _names(db, spec)
    _read_locks(t, reply, spec)
    _read_changes(t, reply, spec, names)
    if no_head:
        reply.kind = REJECT
    elif reply.changes:
        reply.kind = CHANGE
    elif reply.locks or reply.unlocks:
        reply.kind = PREFER
    elif head:  # "yes, and …" with nothing readable after
        reply.kind, reply.choice = ACCEPT, 1
    else:
        reply.kind, reply.problem = UNKNOWN, UNREAD
    return reply


def _number(t: str, options: int) -> int | None:
    m = re.fullmatch(r"(?:#|option |number |suggestion |choice |no\.? ?|take |pick |choose |i'?ll take |let'?s do )?"
                     r"(\d{1,2})(?:st|nd|rd|th)?(?: one| please| option| suggestion)?", t)
    if m:
        return int(m.group(1))
    m = re.fullmatch(r"(?:(?:yes|ok|okay|sure)[, ]+)?(?:the |option |take the |i'?ll take the |let'?s do the )?"
                     r"(first|second|third|fourth|fifth|last|one|two|three|four|five)(?: one| option| suggestion)?"
                     r"(?: please)?", t)
    if m:
        n = _ORDINALS[m.group(1)]
        return options if n == -1 else n
    m = re.fullmatch(r"(?:yes|ok|okay|sure)[, ]+(?:#|option |number )?(\d{1,2})", t)
    if m:
        return int(m.group(1))
    return None


def _read_locks(t: str, reply: Reply, spec: TripSpec | None = None) -> None:
    """Preferences: wishes the user will not have changed, or says may change."""
    for pos, group in _mentions(t):
        before = t[max(0, pos - 60):pos]
        word_end = pos + len(next(w for w in sorted(G.WISHES[group].words, key=len, reverse=True)
                                  if t.startswith(w, pos)))
        tail = t[word_end:word_end + 40]
        if re.search(rf"{_NEG}\s+(?:\w+\s+){{0,3}}{_CHANGE_VERBS}\b[^.;]*$", before) or \
                re.search(r"\b(keep|keeping|stick (with|to)|hold|leave|stay (with|in|at))\s+(?:\w+\s+){0,2}$", before) or \
                re.match(rf"\s*(?:\w+\s+){{0,1}}{_FIXED}\b", tail) and not re.match(rf"\s*{_OK}", tail) or \
                re.search(r"\b(not|no) (more|higher|bigger|larger|over|above)\b[^.;]*$", before) and group == G.BUDGET:
            if group != G.CUISINE:
                reply.locks.add(group)
        elif re.match(rf"\s*(?:\w+\s+){{0,2}}{_OK}\b", tail) or \
                re.search(r"\b(can|could|may|happy to|willing to|open to|ok to|fine to)\s+(change|raise|move|relax|"
                          r"increase|switch|drop)\s+(?:\w+\s+){0,2}$", before):
            reply.unlocks.add(group)
    if re.search(r"\b(no|not?) more money\b|\bmy (max|maximum|limit|cap)\b|\b(tops|at most|maximum|max)\b", t) or \
            re.search(rf"{_NEG}\s+(?:\w+\s+){{0,2}}(pay|spend|afford)\b\s*(more|any ?more|extra|a (cent|penny|dollar) more|over)?",
                      t):
        reply.locks.add(G.BUDGET)
    if spec is not None:  # "keep Paris", "Rockford is a must": the destination by its name
        here = spec.dest if isinstance(spec.dest, list) else [spec.dest]
        for name in here:
            n = re.escape(name.lower())
            if re.search(rf"\b(keep|keeping|stick (with|to)|stay (with|in)|must (go to|see|visit)|only)\s+(?:\w+\s+){{0,1}}{n}\b", t) \
                    or re.search(rf"\b{n}\s+{_FIXED}\b", t) or re.search(rf"\b{n} or (nothing|bust)\b", t):
                reply.locks.add(G.DESTINATION)
    if re.search(r"\b(stay|go|travel)\b.*\b(there|that city|those cities|the same (place|city|cities))\b", t) and \
            re.search(_NEG, t) is None:
        reply.locks.add(G.DESTINATION)
    reply.unlocks -= reply.locks


def _read_changes(t: str, reply: Reply, spec: TripSpec, names: dict[str, list[str]]) -> None:
    lc = spec.local_constraint
    changes: list[Change] = []

    # --- transportation in words
    if re.search(r"\b(no (flying|flights?|planes?|air travel)|i (don'?t|do not|won'?t|can'?t) fly|not fly(ing)?|"
                 r"avoid (flying|flights?|planes?|air travel)|without (flying|flights?))\b", t):
        reply.locks.add(G.TRANSPORTATION)
        if lc.transportation != "no flight":
            changes.append(Change(G.TRANSPORTATION, lc.transportation, "no flight", "travel without flights"))
    elif re.search(r"\b(no (self[- ]?driving|driving)|i (don'?t|do not|won'?t|can'?t) drive|avoid driving)\b", t):
        reply.locks.add(G.TRANSPORTATION)
        if lc.transportation != "no self-driving":
            changes.append(Change(G.TRANSPORTATION, lc.transportation, "no self-driving", "travel without self-driving"))
    elif re.search(r"\b(only (fly|flights?|by air)|flights? only|fly only)\b", t):
        reply.locks.add(G.TRANSPORTATION)
        if lc.transportation != "flight":
            changes.append(Change(G.TRANSPORTATION, lc.transportation, "flight", "travel by flights only"))
    elif lc.transportation and (re.search(r"\b(flying|flights?|planes?|fly)\b[^.;]{0,20}\b(is|are)? ?(fine|ok|okay|alright)\b", t)
                                or re.search(r"\b(allow|i can|i could|can) (fly|flights?|flying)\b", t)) \
            and lc.transportation == "no flight":
        changes.append(Change(G.TRANSPORTATION, "no flight", None, "allow flights"))
    elif lc.transportation and re.search(r"\b(driv(e|ing)|taxis?|cars?)\b[^.;]{0,20}\b(is|are)? ?(fine|ok|okay|alright)\b|"
                                         r"\b(allow|i can|i could|can) (drive|driving|take a taxi)\b", t):
        changes.append(Change(G.TRANSPORTATION, lc.transportation, None, "allow driving and taxis"))

    # --- flight rule
    if re.search(r"\b(non-?stop|direct)( flights?)? only\b|\bonly (non-?stop|direct)\b", t):
        reply.locks.add(G.FLIGHT_RULE)
        if lc.flight_rule != "non-stop":
            changes.append(Change(G.FLIGHT_RULE, lc.flight_rule, "non-stop", "fly non-stop only"))
    elif lc.flight_rule and re.search(r"\b(stops?|layovers?|connections?|connecting flights?)\b[^.;]{0,20}\b(is|are)? ?"
                                      r"(fine|ok|okay|alright|acceptable)\b|\b(accept|allow) (stops|layovers|connections)\b", t):
        changes.append(Change(G.FLIGHT_RULE, lc.flight_rule, None, "accept flights with stops"))

    # --- budget
    amount = _amount(t)
    money_words = r"\$|dollars?|bucks|usd|\bmake it\b|\braise\b|\bincrease\b|\bup to\b|\bspend\b|\d\s*k\b|\bmax\b|\blimit\b"
    if amount is not None and amount != spec.budget and (
            G.BUDGET in {g for _, g in _mentions(t)} or re.search(money_words, t)):
        word = "set" if spec.budget is None else "raise" if amount > spec.budget else "lower"
        changes.append(Change(G.BUDGET, spec.budget, amount, f"{word} the budget to {money(amount)}"))
        if not re.search(r"\b(max|maximum|limit|cap|at most|tops)\b", t):
            reply.locks.discard(G.BUDGET)

    # --- destination
    changes += _destination(t, spec, names, reply)

    # --- room type
    for rt in sorted(ROOM_TYPES, key=len, reverse=True):
        if re.search(_wordy(rt), t) and rt != lc.room_type and not re.search(rf"{_NEG}[^.;]{{0,20}}{re.escape(rt)}", t):
            changes.append(Change(G.ROOM_TYPE, lc.room_type, rt, f"look for a {rt}"))
            break
    else:
        if lc.room_type and re.search(r"\bany (room|room type|kind of room|accommodation|place)\b|\b(room type|room)\b[^.;]{0,15}"
                                      r"\b(doesn'?t|does not) matter\b", t):
            changes.append(Change(G.ROOM_TYPE, lc.room_type, None, "accept any room type"))

    # --- airlines
    airlines = [n for _, n in _find_names(t, names["airlines"])]
    if airlines and re.search(r"\b(add|also|accept|include|plus|and|or|fly with|take|ok with|fine with)\b", t) and \
            not re.search(rf"{_NEG}[^.;]{{0,25}}({'|'.join(re.escape(a.lower()) for a in airlines)})", t):
        old = list(lc.airlines or [])
        if re.search(r"\bonly\b", t):
            new = airlines
        else:
            new = old + [a for a in airlines if a not in old]
        if new != old:
            changes.append(Change(G.AIRLINES, old or None, new, f"fly with {', '.join(new)}"))
    elif lc.airlines and re.search(r"\bany airline\b|\b(airline|airlines)\b[^.;]{0,15}\b(doesn'?t|does not) matter\b", t):
        changes.append(Change(G.AIRLINES, lc.airlines, None, "accept any airline"))

    # --- explicit drops ("forget the house rule", "skip the botanical garden")
    m = re.search(rf"\b{_DROP}\s+(the\s+)?(.+)$", t)
    if m and not re.search(rf"{_NEG}\s+(?:\w+\s+){{0,2}}$", t[:m.start()]):  # "won't give up X" keeps X
        target = m.group(m.lastindex)
        changes += _drops(target, spec, names, reply)

    seen = set()
    for c in changes:
        if c.group not in seen:
            reply.changes.append(c)
            seen.add(c.group)
            if c.after is None:
                reply.locks.discard(c.group)


def _destination(t: str, spec: TripSpec, names: dict[str, list[str]], reply: Reply) -> list[Change]:
    k = alt.kind(spec)
    pool = names["states"] if k == "state" else names["cities"]
    found = [n for _, n in _find_names(t, pool) if n != spec.org]
    if not found:
        return []
    cue = re.search(r"\b(try|go to|going to|visit|how about|what about|instead|switch to|change|rather|prefer|"
                    r"replace|swap|could go|can go|let'?s go|fly to|head to|travel to)\b", t)
    if not cue:
        return []
    if k in ("city", "state"):
        new = found[-1] if "instead of" not in t else next((n for n in found if n != spec.dest), None)
        if new is None or new == spec.dest:
            return []
        reply.locks.discard(G.DESTINATION)
        return [Change(G.DESTINATION, spec.dest, new, alt.describe(spec, new))]
    mine = list(spec.dest)
    olds = [n for n in found if n in mine]
    news = [n for n in found if n not in mine]
    if not news:
        return []
    m = re.search(r"\breplace\s+(.+?)\s+with\s+(.+)$", t) or re.search(r"(.+?)\s+instead of\s+(.+)$", t)
    if m and "instead of" in t:  # "Y instead of X"
        olds = [n for _, n in _find_names(m.group(2), mine)]
        news = [n for _, n in _find_names(m.group(1), names["cities"]) if n not in mine and n != spec.org]
    elif m:  # "replace X with Y"
        olds = [n for _, n in _find_names(m.group(1), mine)]
        news = [n for _, n in _find_names(m.group(2), names["cities"]) if n not in mine and n != spec.org]
    if len(news) == len(mine) and not olds:
        new_list = news
    elif olds and len(olds) == len(news):
        new_list = [news[olds.index(c)] if c in olds else c for c in mine]
    elif len(mine) == 1 and len(news) == 1:
        new_list = news
    else:
        reply.problem = (f"which of {', '.join(mine)} should {', '.join(news)} replace? "
                         f"say e.g. 'replace {mine[-1]} with {news[0]}'")
        return []
    reply.locks.discard(G.DESTINATION)
    return [Change(G.DESTINATION, mine, new_list, alt.describe(spec, tuple(new_list)))]


def _drops(target: str, spec: TripSpec, names: dict[str, list[str]], reply: Reply) -> list[Change]:
    lc = spec.local_constraint
    out = []
    cats = list(lc.attraction_category or [])
    gone = [c for _, c in _find_names(target, cats)]
    if gone:
        left = [c for c in cats if c not in gone]
        out.append(Change(G.ATTRACTION_CATEGORY, cats, left or None, "give up " + ", ".join(gone)))
    cuisines = [c for c in CUISINES if re.search(_wordy(c.lower()), target)]
    if cuisines and lc.cuisine:
        left = [c for c in lc.cuisine if c not in cuisines]
        out.append(Change(G.CUISINE, lc.cuisine, left or None, "give up " + ", ".join(f"{c} food" for c in cuisines)))
    for _, group in _mentions(target):
        if group in (G.BUDGET, G.DESTINATION) or any(c.group == group for c in out):
            continue
        if not G.present(spec, group):
            continue
        old = G.value(spec, group)
        out.append(Change(group, old, None, f"drop {G.WISHES[group].title}"))
    return out


# ---------------------------------------------------------------------------------- the model's help
def model_readings(spec: TripSpec, options: int) -> list[tuple[str, Reply]]:
    """The readings a model may choose among for a reply the rules could not read: each is a
    short phrase and the :class:`Reply` it stands for."""
    out = [("yes, take the first suggestion", Reply("", ACCEPT, 1))] if options else []
    out += [("no, none of these", Reply("", REJECT)), ("stop, quit the session", Reply("", QUIT))]
    out += [(f"take suggestion {i}", Reply("", CHOOSE, i)) for i in range(2, options + 1)]
    for g in (G.BUDGET, G.DESTINATION, G.HOUSE_RULE, G.ROOM_TYPE, G.TRANSPORTATION, G.FLIGHT_RULE, G.AIRLINES,
              G.ATTRACTION_CATEGORY):
        if g == G.DESTINATION or G.present(spec, g):
            out.append((f"no, keep {G.WISHES[g].title}", Reply("", REJECT, locks={g})))
    out.append(("something else: ask again", Reply("", UNKNOWN)))
    return out


def read_with_model(text: str, *, spec: TripSpec, options: int, backend, menu_text: str = "",
                    threshold: float = 0.5) -> Reply:
    """Let ``backend`` choose the reading of ``text`` among :func:`model_readings` by scoring each
    (log-probability); a reading below ``threshold`` (probability among the readings) is not used."""
    from tripsmt.planner.llm.base import Prompt
    from tripsmt.planner.repair.prompts import render

    readings = model_readings(spec, options)
    phrases = [p for p, _ in readings]
    prompt = Prompt("repair/reply", render("repair/reply.j2", menu=menu_text, reply=text, readings=phrases))
    scores = backend.score(prompt, [" " + p for p in phrases])
    probs = scores.probabilities()
    best = max(range(len(phrases)), key=probs.__getitem__)
    chosen = readings[best][1]
    out = Reply(text, chosen.kind, chosen.choice, set(chosen.locks), source="model")
    if probs[best] < threshold or chosen.kind == UNKNOWN:
        out.kind, out.problem = UNKNOWN, UNREAD
    return out

"""City and state names from the database, found in a request by longest match.

The gazetteer is built from a :class:`~tripsmt.planner.db.queries.TravelDB` (the demo database's
47 cities or TravelPlanner's 312): every city and state name, a few everyday aliases ("NYC",
"Washington, DC", "Vegas") whose target the database has, and "saint"/"st" spelled either way.
:meth:`Gazetteer.find` walks the request's words and takes the longest name at each point
("Kansas City" before "Kansas", "Salt Lake City" before "Salt Lake"), then tries near spellings
("Chicgo", "San Fransisco") for capitalised words and words after "from"/"to".
"""

from __future__ import annotations

import itertools
import re
from dataclasses import dataclass, field
from functools import cache, cached_property

from rapidfuzz import fuzz, process
from rapidfuzz.distance import DamerauLevenshtein
from tripsmt.planner.extract.lexicon import table
from tripsmt.planner.extract.text import Text

#: city names that are also everyday words: matched only when capitalised (or after "from"/"to")
COMMON_WORDS = frozenset({"bend", "mission", "concord", "nome", "midland", "deadhorse", "moab", "florence", "victoria"})

#: words never read as a misspelt place (months, days, cuisines, words that sit next to names)
NOT_PLACES = frozenset(
    ["january", "february", "march", "april", "may", "june", "july", "august", "september", "october", "november", "december", "monday", "tuesday", "wednesday", "thursday", "friday", "saturday", "sunday", "weekend", "christmas", "easter", "american", "chinese", "italian", "mexican", "indian", "mediterranean", "french", "seafood", "pizza", "bakery", "desserts", "please", "could", "would", "should", "trip", "travel", "plan", "planning", "budget", "dates", "start", "end", "origin", "destination", "family", "party", "group", "people", "person", "friends", "couple", "solo", "alone", "hello", "there", "thanks", "entire", "private", "shared", "rooms", "room", "house", "home", "homes", "apartment", "place", "places", "cities", "city", "state", "states", "days", "nights", "smoking", "smokers", "parties", "visitors", "children", "kids", "pets", "flights", "flight", "driving", "drive"]
)

_TOKEN = re.compile(r"[a-z0-9]+(?:'[a-z]+)?")
#: a word after which a dot is part of a name ("St. Louis", "Sault Ste. Marie", "D.C.")
_DOT_WORDS = frozenset({"st", "ste", "ft", "mt", "d"})


def name_key(name: str) -> tuple[str, ...]:
    """The words of a name as matched: lower case, no dots or apostrophes, "saint" -> "st"."""
    words = [w.replace("'", "") for w in _TOKEN.findall(name.lower().replace(".", " "))]
    return tuple("st" if w == "saint" else w for w in words)


_T = table("places")
#: everyday names and nicknames -> (the database's name, kind); used only when the database has the target
ALIASES: dict[str, tuple[str, str]] = {
    **{k: (v, "city") for k, v in _T["city_nicknames"].items()},
    **{k: (v, "state") for k, v in _T["state_nicknames"].items()},
}
#: nicknames that are everyday words too: read only when capitalised or in a place's slot
GUARDED_ALIASES = frozenset(name_key(w) for w in _T["city_nicknames_guarded"]["words"])

#: short names written in capitals ("LA", "SF"): matched only as written, never in lower case
UPPER_ALIASES: dict[str, tuple[str, str]] = {k: (v, "city") for k, v in _T["upper"].items()}
#: "Greenville, SC", "Columbus OH": a state's post-office code after a city qualifies it
STATE_CODES: dict[str, str] = dict(_T["state_codes"])
NOT_CODES = frozenset(_T["not_codes"]["words"])


@cache
def _airports() -> dict[str, list[tuple[tuple[str, ...], str]]]:
    """IATA code -> [(city name key, state)] of the world's airports (the airportsdata package), loaded once."""
    import airportsdata

    out: dict[str, list[tuple[tuple[str, ...], str]]] = {}
    for code, a in airportsdata.load("IATA").items():
        name = a.get("name") or ""
        if re.search(r"Air Force|Army|Naval|Heliport|Seaplane|Coast Guard|Air Base", name):
            continue
        out.setdefault(code, []).append((name_key(a.get("city") or ""), a.get("subd") or "", "International" in name))
    return out


@cache
def _airport_towns() -> frozenset[tuple[str, ...]]:
    """The name keys of every town with an airport (a written name that is one is a real place, never a slip)."""
    return frozenset(key for rows in _airports().values() for key, *_ in rows if key)


#: words before a place that put it in a place's slot ("from corpus", "to myrtle")
_SLOT_BEFORE = re.compile(r"(?:\b(?:from|to|in|visit|visiting|leaving|departing|out of|(?:trip|go|going|back|heading|fly|get)\s+2)|"
                          r"->|=>|>)\s*$")
_SLOT_AFTER = re.compile(r"^\s*(?:,\s*)?(?:to\b|->|=>|>|→|trip\b|-\s*[a-z])")
#: a form's cue before a code ("Destination: DEN", "From: SEA")
#: what joins two places of a route: "SEA to DEN", "bos-mia", "atl from mia", "LAX > SEA"
_ROUTE_GAP = re.compile(r"\s*(?:-+|–|—|->|=>|>|/)\s*")
_FORM_CUE = re.compile(r"\b(?:from|to|origin|destination|dest|departure|departing|arrival|arriving|return)\s*:?\s*$")
#: words after a lower-case short name or code that leave it a name by itself ("from la march 20", "to dc 2 ppl")
_FOLLOW = frozenset({"to", "and", "for", "on", "from", "in", "with", "w", "next", "this", "trip", "solo", "me", "us",
                     "area", "then", "or", "via", "tmrw", "tomorrow", "pls", "please", "asap", "by", "at", "we",
                     "i", "just", "budget", "around", "under", "max", "thru", "through", "til", "till", "until", "leaving",
                     "back", "mid", "early", "late", "over", "2ppl", "ppl", "people", "fam", "family"})
_MONTH_OR_DAY = frozenset(table("dates")["months"]) | frozenset(table("dates")["weekdays"])
PARTIAL_NOT = frozenset(_T["partial_names"]["not_words"])
#: first words of longer names ("Fort Erie", "Port Huron", "Mount Vernon"): a city's name right after one is part of
#: a place the database does not have, not the city
LONGER_NAME_HEADS = frozenset(_T["longer_names"]["heads"])
#: state codes that are everyday words or other names in lower case ("portland or seattle", "in", "me", "la"): never a
#: lower-case qualifier
_LOWER_CODES_NOT = frozenset(_T["lower_state_codes"]["not"])


def _after_head(toks, i: int) -> bool:
    """Whether the word at ``i`` follows the first word of a longer name ("Fort Erie")."""
    return i > 0 and toks[i - 1].key in LONGER_NAME_HEADS and re.fullmatch(r"[ \t-]*", toks[i].gap) is not None


def in_slot(text: Text, start: int, end: int) -> bool:
    """A word a place's cue stands beside ("from corpus", "jax to …", "-> chi")."""
    return bool(_SLOT_BEFORE.search(text.norm[max(0, start - 16):start]) or _SLOT_AFTER.match(text.norm[end:end + 6]))


@dataclass(frozen=True)
class Place:
    name: str
    kind: str  # "city" | "state"
    state: str | None = None  # a city's state

    def __str__(self) -> str:
        return self.name


@dataclass
class Mention:
    """A place named in the request."""

    places: tuple[Place, ...]  # one, or two for a name that is both a city and a state
    start: int
    end: int
    surface: str
    fuzzy: bool = False  # a near spelling ("Chicgo")
    slip: bool = False  # a near spelling sure enough to read without asking (see Gazetteer._sure_slip)
    kind: str | None = None  # forced by an alias or a qualifier ("New York state", "NYC")
    qualifier: str | None = None  # "Charlotte in North Carolina": the state that qualified it
    role: str | None = None  # "org" | "dest", set by places.assign_roles
    cue: str | None = None  # the words that gave the role
    guess: bool = False  # the role is a guess to confirm (the one city left once the destination is found)
    undecided: bool = False  # one of places the request has not chosen between ("between Austin and Dallas")

    @property
    def name(self) -> str:
        return self.places[0].name

    def of_kind(self, kind: str) -> Place | None:
        return next((p for p in self.places if p.kind == kind), None)

    @property
    def elsewhere(self) -> bool:
        """ "Birmingham, Alabama" when the database's Birmingham is in England: not the place meant, perhaps."""
        city = self.of_kind("city")
        return bool(self.qualifier and city is not None and city.state and city.state != self.qualifier)

    @property
    def kinds(self) -> set[str]:
        return {self.kind} if self.kind else {p.kind for p in self.places}


@dataclass
class _Tok:
    key: str
    start: int
    end: int
    raw: str
    gap: str  # the text between the previous word and this one


@dataclass
class Gazetteer:
    cities: dict[str, str | None]  # city -> state
    states: list[str]
    _index: dict[tuple[str, ...], list[Place]] = field(default_factory=dict, repr=False)
    _alias: dict[tuple[str, ...], tuple[Place, str]] = field(default_factory=dict, repr=False)

    def __post_init__(self) -> None:
        for city, state in self.cities.items():
            self._index.setdefault(name_key(city), []).append(Place(city, "city", state))
        for state in self.states:
            if state and state != "None":
                self._index.setdefault(name_key(state), []).append(Place(state, "state"))
        for alias, (target, kind) in ALIASES.items():
            key = name_key(alias)
            if kind == "city" and target in self.cities:
                self._alias[key] = (Place(target, "city", self.cities[target]), kind)
            elif kind == "state" and target in self.states:
                self._alias[key] = (Place(target, "state"), kind)
        self.max_words = max(len(k) for k in [*self._index, *self._alias])
        # "west palm", "daytona": the first words of one city's name (never an everyday first word alone)
        starts: dict[tuple[str, ...], set[str]] = {}
        for city in self.cities:
            key = name_key(city)
            for k in range(1, len(key)):
                starts.setdefault(key[:k], set()).add(city)
        self._partial = {key: Place(next(iter(c)), "city", self.cities[next(iter(c))]) for key, c in starts.items()
                         if len(c) == 1 and key not in self._index and key not in self._alias
                         and len(" ".join(key)) >= 4 and not (len(key) == 1 and key[0] in PARTIAL_NOT)}


    @classmethod
    def from_db(cls, db) -> Gazetteer:
        """The gazetteer of a :class:`TravelDB` (cached on it)."""
        cached = getattr(db, "_extract_gazetteer", None)
        if cached is None:
            rows = db.conn.execute("SELECT name, state FROM cities").fetchall()
            cached = cls({r[0]: r[1] for r in rows}, db.state_names())
            db._extract_gazetteer = cached
        return cached

    # ------------------------------------------------------------------ lookup
    def is_city(self, name: str) -> bool:
        return name in self.cities

    def is_state(self, name: str) -> bool:
        return name in self.states

    def cities_in(self, state: str) -> list[str]:
        return sorted(c for c, s in self.cities.items() if s == state)

    def lookup(self, name: str) -> list[Place]:
        """Places a typed name means exactly (``"st louis"`` -> St. Louis)."""
        key = name_key(name)
        if key in self._alias:
            return [self._alias[key][0]]
        return list(self._index.get(key, []))

    def suggest(self, name: str, kind: str | None = None, n: int = 3) -> list[str]:
        """Near names for a hint ("did you mean …?")."""
        pool = [p.name for ps in self._index.values() for p in ps if kind is None or p.kind == kind]
        by_lower = {p.lower(): p for p in pool}
        hits = process.extract(name.lower(), list(by_lower), scorer=fuzz.ratio, limit=n, score_cutoff=60)
        return [by_lower[h[0]] for h in hits]

    @cached_property
    def _codes(self) -> dict[str, tuple[Place, bool]]:
        """Airport code -> (the database's city, a major airport), built the first time a request needs it."""
        by_key = {(name_key(c), s): c for c, s in self.cities.items()}
        out: dict[str, tuple[Place, bool]] = {}
        for code, airports in _airports().items():
            for key, state, major in airports:
                city = by_key.get((key, state))
                if city is not None:
                    out[code] = (Place(city, "city", state), major or out.get(code, (None, False))[1])
        return out

    @cached_property
    def _joined(self) -> dict[str, tuple[str, ...]]:
        """A name of several words, its spaces left out ("sanantonio") -> its key."""
        return {"".join(k): k for k in self._index if len(k) > 1}

    @cached_property
    def _keys_by_len(self) -> dict[int, list[tuple[str, ...]]]:
        out: dict[int, list[tuple[str, ...]]] = {}
        for key in self._index:
            out.setdefault(len(key), []).append(key)
        return out

    # ------------------------------------------------------------------ finding
    def tokens(self, text: Text) -> list[_Tok]:
        toks, last = [], 0
        for m in _TOKEN.finditer(text.norm):
            key = m.group(0).replace("'", "")
            toks.append(_Tok("st" if key == "saint" else key, m.start(), m.end(), text.raw[m.start():m.end()],
                             text.norm[last:m.start()]))
            last = m.end()
        return toks

    @staticmethod
    def _joinable(prev: _Tok, tok: _Tok, alias: bool) -> bool:
        gap = tok.gap
        if re.fullmatch(r"[ \t-]*", gap):
            return True
        if re.fullmatch(r"\.[ \t]*", gap) and prev.key in _DOT_WORDS:
            return True
        if re.fullmatch(r"\.?[ \t]*", gap) and prev.key == "d" and tok.key == "c":
            return True
        return alias and re.fullmatch(r"\.?,?[ \t']*", gap) is not None

    def find(self, text: Text) -> list[Mention]:
        """Every place named in the request, longest match first, left to right."""
        toks = self.tokens(text)
        out: list[Mention] = []
        paired = self._code_pairs(toks, text)
        i = 0
        while i < len(toks):
            hit = self._match_at(toks, i, text)
            if hit is None and i in paired:
                out.append(Mention((self._codes[toks[i].key.upper()][0],), toks[i].start, toks[i].end, toks[i].raw,
                                   kind="city"))
                i += 1
                continue
            if hit is None:
                tok = toks[i]
                prev = out[-1] if out else None
                state = STATE_CODES.get(tok.raw)
                if state is None and tok.raw.islower() and tok.key not in _LOWER_CODES_NOT and prev is not None and (
                        (city := prev.of_kind("city")) is not None and city.state == STATE_CODES.get(tok.raw.upper())):
                    state = city.state  # "albany ny to boston": a lower-case code of the city's own state
                if (state and prev is not None and prev.of_kind("city") is not None and prev.qualifier is None
                        and re.fullmatch(r",?[ \t]*", tok.gap) and prev.end == toks[i - 1].end):
                    prev.qualifier = state  # "Greenville, SC", "Columbus OH"
                    if prev.of_kind("city").state == state:
                        prev.kind = "city"
                    prev.end = tok.end
                    prev.surface = text.raw[prev.start:prev.end]
                    i += 1
                    continue
                upper = UPPER_ALIASES.get(tok.raw)
                code = (self._codes.get(tok.raw) if len(tok.raw) == 3 and tok.raw.isupper() and not text.shouting
                        and (tok.raw not in NOT_CODES or _FORM_CUE.search(text.norm[max(0, tok.start - 14):tok.start]))
                        else None)
                if upper is not None and upper[0] in self.cities:
                    place = Place(upper[0], "city", self.cities[upper[0]])
                    out.append(Mention((place,), tok.start, tok.end, tok.raw, kind="city"))
                elif code is not None and len(tok.raw) == 3:
                    out.append(Mention((code[0],), tok.start, tok.end, tok.raw, kind="city"))
                i += 1
                continue
            mention, n = hit
            out.append(mention)
            i += n
        self._partials(toks, out, text)
        self._fuzzy(toks, out, text)
        out.sort(key=lambda m: m.start)
        return out

    def _code_pairs(self, toks: list[_Tok], text: Text) -> set[int]:
        """Two airport codes a route joins ("SEA to DEN", "bos-mia", "atl from mia", "LAX > SEA"): both cities,
        even a code that is also a word ("sea", "den"), for the two agree; one such word alone is not read. A code
        that is no word before "to"/"from" and a place's name is one too ("atl from savannah")."""
        def code(k: int) -> bool:
            """A code by itself: not part of a word ("in-law") nor of a longer name ("las vegas"); or a short
            name of three letters ("SLC")."""
            t = toks[k]
            if len(t.key) != 3 or not t.key.isalpha() or "-" in t.gap:
                return False
            hit = self._match_at(toks, k, text)
            return hit[1] == 1 if hit is not None else t.key.upper() in self._codes

        out: set[int] = set()
        for i, a in enumerate(toks[:-1]):
            if not code(i):
                continue
            b = toks[i + 1]
            if len(b.key) == 3 and _ROUTE_GAP.fullmatch(b.gap) and b.key != a.key and (  # "day-to-day" is no route
                    b.key.upper() in self._codes and self._match_at(toks, i + 1, text) is None
                    or (hit := self._match_at(toks, i + 1, text)) is not None and hit[1] == 1):
                out |= {i, i + 1}
            elif b.key in ("to", "from", "2") and i + 2 < len(toks) and code(i + 2) and toks[i + 2].key != a.key \
                    and b.gap.isspace():
                out |= {i, i + 2}
            elif b.key in ("to", "from", "2") and i + 2 < len(toks) and self._match_at(toks, i, text) is None and (
                    a.raw.isupper() or a.key.upper() not in NOT_CODES) and self._match_at(toks, i + 2, text) is not None:
                out.add(i)  # "atl from savannah": a code, then a route's word and a place's name
        return out

    def _from_place(self, toks: list[_Tok], j: int, text: Text) -> bool:
        """ "frisco from sacto", "moab, from grand junction": "from" and a place's name follow (a slot)."""
        return j + 1 < len(toks) and toks[j].key == "from" and self._match_at(toks, j + 1, text) is not None

    def _match_at(self, toks: list[_Tok], i: int, text: Text) -> tuple[Mention, int] | None:
        for n in range(min(self.max_words, len(toks) - i), 0, -1):
            window = toks[i:i + n]
            key = tuple(t.key for t in window)
            for alias in (True, False):
                table = self._alias if alias else self._index
                if key not in table:
                    continue
                if not all(self._joinable(a, b, alias) for a, b in itertools.pairwise(window)):
                    continue
                start, end = window[0].start, window[-1].end
                surface = text.raw[start:end]
                if alias:
                    place, kind = self._alias[key]
                    if key in GUARDED_ALIASES and not surface[:1].isupper() and not in_slot(text, start, end) \
                            and not self._from_place(toks, i + n, text):
                        continue
                    return Mention((place,), start, end, surface, kind=kind), n
                if _after_head(toks, i):
                    continue  # "Fort Erie" is not Erie
                places = tuple(sorted(self._index[key], key=lambda p: p.kind))  # city before state
                if (n == 1 and key[0] in COMMON_WORDS and not surface[:1].isupper()
                        and not re.search(r"\b(from|to|in|visit|visiting)\s*$", text.norm[:start])
                        and not self._from_place(toks, i + n, text)):
                    continue
                return Mention(places, start, end, surface), n
        return None

    def _partials(self, toks: list[_Tok], found: list[Mention], text: Text) -> None:
        """A city named by its first words in a place's slot ("daytona to west palm"): read, and confirmed."""
        taken = [(m.start, m.end) for m in found]
        i = 0
        while i < len(toks):
            for n in (2, 1):
                window = toks[i:i + n]
                key = tuple(t.key for t in window)
                if len(window) < n or key not in self._partial or any(a <= t.start < b for t in window for a, b in taken):
                    continue
                if n > 1 and not re.fullmatch(r"[ \t-]*", window[-1].gap):
                    continue
                start, end = window[0].start, window[-1].end
                if in_slot(text, start, end):
                    found.append(Mention((self._partial[key],), start, end, text.raw[start:end], fuzzy=True, kind="city"))
                    taken.append((start, end))
                    i += n - 1
                    break
            i += 1

    def _alone(self, toks: list[_Tok], i: int) -> bool:
        """Whether the word at ``i`` stands by itself, not the first word of a longer name ("la march 20" but
        not "la jolla")."""
        if i + 1 == len(toks) or not re.fullmatch(r"[ \t]+", toks[i + 1].gap):
            return True
        nxt = toks[i + 1].key
        return nxt in _FOLLOW or nxt in _MONTH_OR_DAY or not nxt.isalpha()

    def _sure_slip(self, words: str, key: tuple[str, ...], text: Text, start: int, end: int) -> bool:
        """A misspelt name read without asking ("Pheonix to Albequerque", "from Tallahasee"): seven letters or more,
        one slip (a letter left out, added, changed, or two swapped) from the name, no other name of the database
        within two, no town of its own (an airport's town: "Greeneville" is not Greenville), and in a route's slot (after "from"/"to"/an arrow, or before "to"/an arrow)."""
        name = " ".join(key)
        if len(words.replace(" ", "")) < 7 or DamerauLevenshtein.distance(words, name, score_cutoff=2) > 1:
            return False
        if tuple(words.split()) in _airport_towns():
            return False  # "Salinas" is a town of its own, not a slip for Salina
        if any(other != key and DamerauLevenshtein.distance(words, " ".join(other), score_cutoff=3) <= 2
               for keys in self._keys_by_len.values() for other in keys):
            return False
        return bool(re.search(r"(?:\b(?:from|frm|to)|->|=>|>)\s*$", text.norm[max(0, start - 8):start])
                    or re.match(r"\s*(?:to\b|->|=>|>)", text.norm[end:end + 5]))

    def _fuzzy(self, toks: list[_Tok], found: list[Mention], text: Text) -> None:
        """Near spellings of names for words no exact match took."""
        taken = [(m.start, m.end) for m in found]

        def free(t: _Tok) -> bool:
            return not any(a <= t.start < b for a, b in taken)

        i = 0
        while i < len(toks):
            tok = toks[i]
            cued = in_slot(text, tok.start, tok.end) or (
                i + 1 < len(toks) and in_slot(text, toks[i + 1].start, toks[i + 1].end)
                and re.fullmatch(r"[ \t-]*", toks[i + 1].gap) is not None)
            capital = tok.raw[:1].isupper()
            if (not free(tok) or len(tok.key) < 2 or not tok.key.isalpha() or tok.key in NOT_PLACES or _after_head(toks, i)
                    or not (capital or cued or tok.key in self._joined)):
                i += 1
                continue
            alone = self._alone(toks, i)
            # "from la", "sf to …": a route's own words; elsewhere ("in la", "visit dc") the reading is confirmed
            route = bool(re.search(r"(?:\b(?:from|to)|->|=>|>)\s*$", text.norm[max(0, tok.start - 8):tok.start])
                         or re.match(r"\s*(?:to\b|->|=>|>)", text.norm[tok.end:tok.end + 5]))
            upper = UPPER_ALIASES.get(tok.key.upper())
            if upper is not None and upper[0] in self.cities and alone and in_slot(text, tok.start, tok.end):
                # "la to sf": a capitals-only short name in lower case, in a place's slot
                place = Place(upper[0], "city", self.cities[upper[0]])
                found.append(Mention((place,), tok.start, tok.end, tok.raw, fuzzy=not route, kind="city"))
                taken.append((tok.start, tok.end))
                i += 1
                continue
            code = self._codes.get(tok.key.upper()) if len(tok.key) == 3 and in_slot(text, tok.start, tok.end) else None
            # a code that is also a word ("sea", "den") only between two places: "pdx to sea", "den to slc"
            between = bool(re.search(r"\b(?:to|->|>)\s*$", text.norm[max(0, tok.start - 5):tok.start]) and any(
                m.end <= tok.start and re.fullmatch(r"\s*(?:to|->|>)\s*", text.norm[m.end:tok.start]) for m in found)) or any(
                m.start >= tok.end and re.fullmatch(r"\s*(?:to|->|>)\s*", text.norm[tok.end:m.start]) for m in found)
            if (code is not None and code[1] and len(tok.key) == 3 and alone and in_slot(text, tok.start, tok.end)
                    and (tok.key.upper() not in NOT_CODES or (between and self._alone(toks, i) and (
                        i + 1 == len(toks) or not toks[i + 1].key.isalpha() or toks[i + 1].key in _MONTH_OR_DAY)))):
                # "pdx > seattle", "msp -> chi": an airport code in lower case (a word such as "sea": confirmed)
                found.append(Mention((code[0],), tok.start, tok.end, tok.raw,
                                     fuzzy=not route or tok.key.upper() in NOT_CODES, kind="city"))
                taken.append((tok.start, tok.end))
                i += 1
                continue
            if re.search(r"\bthe\s+$", text.norm[max(0, tok.start - 5):tok.start]):
                i += 1  # "in the North End" is a part of town, not a misspelt North Bend
                continue
            best: tuple[float, int, tuple[str, ...]] | None = None
            # a name of several words written as one ("sanantonio", "newyork", "Sanfransisco"): read, and confirmed
            # unless it is the name exactly, its spaces left out
            joined = self._joined.get(tok.key) if len(tok.key) >= 6 else None
            if joined is None and len(tok.key) >= 8:
                near = process.extractOne(tok.key, list(self._joined), scorer=fuzz.ratio, score_cutoff=88)
                joined = self._joined[near[0]] if near is not None and near[0][0] == tok.key[0] else None
            if joined is not None:
                found.append(Mention(tuple(sorted(self._index[joined], key=lambda p: p.kind)), tok.start, tok.end,
                                     tok.raw, fuzzy="".join(joined) != tok.key))
                taken.append((tok.start, tok.end))
                i += 1
                continue
            for n in range(1, 4):
                window = toks[i:i + n]
                if len(window) < n or not all(free(t) for t in window):
                    break
                if n > 1 and not re.fullmatch(r"[ \t-]*", window[-1].gap):
                    break
                words = " ".join(t.key for t in window)
                if len(words) < 4:
                    continue  # too short to read as a misspelling
                for key in self._keys_by_len.get(n, []):
                    cand = " ".join(key)
                    if cand[0] != words[0]:
                        continue
                    ratio = fuzz.ratio(words, cand) / 100
                    if ratio < 0.85 and len(words) >= 5 and DamerauLevenshtein.distance(words, cand, score_cutoff=1) <= 1:
                        ratio = 0.85  # two letters swapped ("Tuscon", "San Deigo")
                    if ratio >= 0.85 and (best is None or ratio > best[0]):
                        best = (ratio, n, key)
            if best is None:
                i += 1
                continue
            _, n, key = best
            start, end = toks[i].start, toks[i + n - 1].end
            places = tuple(sorted(self._index[key], key=lambda p: p.kind))
            words = " ".join(t.key for t in toks[i:i + n])
            found.append(Mention(places, start, end, text.raw[start:end], fuzzy=True,
                                 slip=self._sure_slip(words, key, text, start, end)))
            taken.append((start, end))
            i += n

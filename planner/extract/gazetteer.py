"""City and state names from the database, found in a request by longest match.

The gazetteer is built from a :class:`~tripsmt.planner.db.queries.TravelDB` (the demo database's
47 cities or TravelPlanner's 312): every city and state name, a few everyday aliases ("NYC",
"Washington, DC", "Vegas") whose target the database has, and "saint"/"st" spelled either way.
:meth:`Gazetteer.find` walks the request's words and takes the longest name at each point
("Kansas City" before "Kansas", "Salt Lake City" before "Salt Lake"), then tries near spellings
("Chicgo", "San Fransisco") for capitalised words and words after "from"/"to".
"""

from __future__ import annotations

import difflib
import itertools
import re
from dataclasses import dataclass, field
from functools import cached_property

from tripsmt.planner.extract.text import Text

#: everyday names -> (the database's name, kind); used only when the database has the target
ALIASES: dict[str, tuple[str, str]] = {
    "new york city": ("New York", "city"),
    "nyc": ("New York", "city"),
    "manhattan new york": ("Manhattan", "city"),
    "new york state": ("New York", "state"),
    "upstate new york": ("New York", "state"),
    "washington dc": ("Washington", "city"),
    "washington d c": ("Washington", "city"),
    "washington state": ("Washington", "state"),
    "vegas": ("Las Vegas", "city"),
    "philly": ("Philadelphia", "city"),
    "st pete": ("St. Petersburg", "city"),
    "san fran": ("San Francisco", "city"),
    "the twin cities": ("Minneapolis", "city"),
    # a state's adjective ("two Texan cities")
    "texan": ("Texas", "state"), "californian": ("California", "state"), "floridian": ("Florida", "state"),
    "coloradan": ("Colorado", "state"), "arizonan": ("Arizona", "state"), "oregonian": ("Oregon", "state"),
    "michigander": ("Michigan", "state"), "tennessean": ("Tennessee", "state"), "ohioan": ("Ohio", "state"),
}

#: short names written in capitals ("LA", "SF"): matched only as written, never in lower case
UPPER_ALIASES: dict[str, tuple[str, str]] = {
    "LA": ("Los Angeles", "city"), "SF": ("San Francisco", "city"), "DC": ("Washington", "city"),
    "NYC": ("New York", "city"), "NOLA": ("New Orleans", "city"), "SLC": ("Salt Lake City", "city"),
    "KC": ("Kansas City", "city"), "OKC": ("Oklahoma City", "city"), "STL": ("St. Louis", "city"),
}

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
    kind: str | None = None  # forced by an alias or a qualifier ("New York state", "NYC")
    qualifier: str | None = None  # "Charlotte in North Carolina": the state that qualified it
    role: str | None = None  # "org" | "dest", set by places.assign_roles
    cue: str | None = None  # the words that gave the role

    @property
    def name(self) -> str:
        return self.places[0].name

    def of_kind(self, kind: str) -> Place | None:
        return next((p for p in self.places if p.kind == kind), None)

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
        return [by_lower[m] for m in difflib.get_close_matches(name.lower(), list(by_lower), n=n, cutoff=0.6)]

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
        return alias and re.fullmatch(r"\.?,?[ \t]*", gap) is not None

    def find(self, text: Text) -> list[Mention]:
        """Every place named in the request, longest match first, left to right."""
        toks = self.tokens(text)
        out: list[Mention] = []
        i = 0
        while i < len(toks):
            hit = self._match_at(toks, i, text)
            if hit is None:
                upper = UPPER_ALIASES.get(toks[i].raw)
                if upper is not None and upper[0] in self.cities:
                    place = Place(upper[0], "city", self.cities[upper[0]])
                    out.append(Mention((place,), toks[i].start, toks[i].end, toks[i].raw, kind="city"))
                i += 1
                continue
            mention, n = hit
            out.append(mention)
            i += n
        self._fuzzy(toks, out, text)
        out.sort(key=lambda m: m.start)
        return out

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
                    return Mention((place,), start, end, surface, kind=kind), n
                places = tuple(sorted(self._index[key], key=lambda p: p.kind))  # city before state
                if (n == 1 and key[0] in COMMON_WORDS and not surface[:1].isupper()
                        and not re.search(r"\b(from|to|in|visit|visiting)\s*$", text.norm[:start])):
                    continue
                return Mention(places, start, end, surface), n
        return None

    def _fuzzy(self, toks: list[_Tok], found: list[Mention], text: Text) -> None:
        """Near spellings of names for words no exact match took."""
        taken = [(m.start, m.end) for m in found]

        def free(t: _Tok) -> bool:
            return not any(a <= t.start < b for a, b in taken)

        i = 0
        while i < len(toks):
            tok = toks[i]
            cued = re.search(r"\b(from|to|in|visit|visiting|leaving|departing)\s*$", text.norm[:tok.start]) is not None
            capital = tok.raw[:1].isupper()
            if (not free(tok) or len(tok.key) < 3 or not tok.key.isalpha() or tok.key in NOT_PLACES
                    or not (capital or cued)):
                i += 1
                continue
            best: tuple[float, int, tuple[str, ...]] | None = None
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
                    ratio = difflib.SequenceMatcher(None, words, cand).ratio()
                    if ratio >= 0.85 and (best is None or ratio > best[0]):
                        best = (ratio, n, key)
            if best is None:
                i += 1
                continue
            _, n, key = best
            start, end = toks[i].start, toks[i + n - 1].end
            places = tuple(sorted(self._index[key], key=lambda p: p.kind))
            found.append(Mention(places, start, end, text.raw[start:end], fuzzy=True))
            taken.append((start, end))
            i += n

"""How many travel: "a group of 3", "party of five", "2ppl", "3 pax", "the three of us", "we're
four", "for two", "my wife and I", "me + 2 coworkers", "my two sisters and I", "2 adults 1 baby",
"a couple + their son", "two couples", "a trio", "Mr. and Mrs. Lee", "Bill and I", "solo".

The words are data (``tables/people.toml``: the speaker, relation words and how many people each
is, group words, units that need a number, pets, the words that join a companion phrase, the words
that say who travels and who does not). The request is read as words, and two kinds of evidence are
found:

* a **stated total**: "the five of us", "we're 4", "a family of 4", "party of five", "for 2",
  "so 4", "Travelers: 3", "Adults: 2, Children: 1", "seven ladies including me", "that's 5";
* a **companion phrase**, read as the sum of its parts: "me, my wife and our two kids" = 4,
  "my brother, his wife, their newborn and me" = 4, "traveling w/ 2 friends" = 3 (the speaker
  goes with them), "2 adults + her" = 3, "our 4yo and 7yo", "my husband Gerald and I" = 2; a
  plural with no number ("my kids") is an unknown number unless its ages are listed ("our kids
  who are 2 and 7"); pets do not count. A relation word one slip from the table's ("my freind",
  "her husbnd") is read as that word.

A stated total wins over a sum (a corrected one, the later: "3 of us … oh wait … so 4"); then the
longest companion phrase, with the writer only when the request says the writer goes (a trip booked
for others spoken of in the third person counts only them); then a solo word ("just me", "solo").
A bare "I" or "we" never outvotes a count: only when nothing else is said does a request in the
first person singular read as one traveller and "we" stay missing. A request that names no one
leaves the count missing, unless it asks for a "travel plan" in TravelPlanner's words (one, marked).
Whatever the reading did not account for and may be a traveller ("kids under 10 with us" beside
"my wife and I", "me and jake", "a few friends", a baby beside a head count) makes the count
uncertain: the person is asked.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import cache

from tripsmt.planner.extract.lexicon import near_word, table
from tripsmt.planner.extract.numbers import parse_int
from tripsmt.planner.extract.text import Span, Text

_T = table("people")
SPEAKER = frozenset(_T["speaker"])
RELATIONS: dict[str, int | None] = {k: (None if v < 0 else v) for k, v in _T["relations"].items()}
UNITS = frozenset(_T["units"]["words"])
GROUPS: dict[str, int] = dict(_T["groups"])
GROUP_OF = frozenset(_T["group_of"]["words"])
GROUP_SIZES = frozenset(_T["group_of"]["sizes"])
PETS = frozenset(_T["pets"]["words"])
FILLERS = frozenset(_T["fillers"]["words"])
JOINS = frozenset(_T["joins"]["words"])
WITH = frozenset(_T["joins"]["with"])
SOLO = tuple(_T["solo"]["phrases"])
_SOLO_RX = re.compile(r"\b(?:" + "|".join(re.escape(x) for x in SOLO) + r")\b")
NOT_RELATIONS = frozenset(_T["not_relations"]["words"])
TOTAL_UNITS = frozenset(_T["units"]["everyone"])
#: verbs before a companion phrase that take the speaker along ("I'm taking my mom, my aunt and my grandma")
TAKE = frozenset(_T["units"]["take"])
_FUZZY_POOL = tuple(w for w in RELATIONS if w.isalpha() and len(w) >= 5 and w not in _T["fuzzy"]["exact_only"])
#: how a stated total is introduced ("we're 4", "its 3 now", "just us 2")
_WE_ARE = tuple(sorted((tuple(x.split()) for x in _T["totals"]["we_are"]), key=len, reverse=True))
_WE_ARE_BY_FIRST: dict[str, list[tuple[str, ...]]] = {}
for _key in _WE_ARE:
    _WE_ARE_BY_FIRST.setdefault(_key[0], []).append(_key)
#: a companion "coming too" travels with the writer
COMING = tuple(tuple(x.split()) for x in _T["coming"]["phrases"])
CORRECTIONS = tuple(_T["corrections"]["words"])
THIRD_PERSON = tuple(_T["others"]["third_person"])
WRITER_GOES = tuple(_T["others"]["writer_goes"])
UNNUMBERED = tuple(_T["others"]["unnumbered"])
#: words before a companion the writer visits or stays with: a host, not a traveller ("visiting my sister")
HOSTS = frozenset(_T["others"]["hosts"])
WRITER_STAYS = tuple(_T["others"]["writer_stays"])
HONORIFICS = frozenset(_T["names"]["honorifics"])
NOT_NAMES = frozenset(_T["names"]["not_names"])
#: words before a relation that make it a rule, not a traveller ("allows young children"); words after it that say
#: the person does not travel ("my sister lives there", "our friends can visit us")
RULE_WORDS = frozenset(_T["others"]["rule_words"])
NOT_TRAVELLING = tuple(_T["others"]["not_travelling"])
RULE_VERBS = frozenset(_T["others"]["rule_verbs"])
#: nouns a relation word describes ("a Girl Scout troop", "a girls trip", "the kids menu")
MODIFIED = frozenset(_T["others"]["modified"])
#: verbs that leave companions behind ("we'll leave the kids with my mother")
LEAVE = frozenset(_T["others"]["leave"])
#: words before companions who stay with the writer at home ("I'm staying home w the kids"): they do not travel
STAY_HOME = tuple(_T["others"]["stay_home"])
#: words for children: one counted ("our baby daughter") covers another ("the place must accept babies")
CHILD_WORDS = frozenset(_T["others"]["child_words"])
#: companions a head count may leave out ("2 ppl … w/ a baby")
INFANTS = frozenset(_T["others"]["infants"])
#: the most people one request is read as (a larger number is an amount, a year, a street …)
MAX_PEOPLE = 50
#: a bare number joined to a companion list ("me + 2") is people only up to this
MAX_BARE = 20
#: the smallest "we're N" read as the travellers' age beside a list of fewer people ("(we're 19)")
MIN_AGE_TOTAL = 13
POSSESSIVES = frozenset({"my", "our", "his", "her", "their", "your"})
#: companions of no stated number read only after a possessive ("his family"; "a family trip" names no one)
POSSESSED = frozenset(_T["possessed"]["words"])
MULTIPLES: dict[str, int] = dict(_T["multiples"])
UNKNOWN_COUNT = tuple(_T["unknown_count"]["phrases"])
NOT_COMPANIONS = frozenset(_T["not_companions"]["words"])
PLANNER_WORDS = tuple(_T["nobody"]["planner_words"])
#: companions a number in front does not count ("two families")
UNKNOWN_SIZE = frozenset(_T["unknown_size"]["words"])
#: labels of a form's counts ("Travelers: 2", "Adults: 2, Children: 1")
FORM_LABELS = frozenset(_T["form"]["labels"]) | frozenset(_T["form"]["children"])
FORM_CHILDREN = frozenset(_T["form"]["children"])
#: a booking agent's passenger codes after a form's label ("Pax: 2A 1C", "2 ADT + 1 INF")
PASSENGER_CODES = frozenset(_T["form"]["codes"])
#: everyday words that may follow "me and …" without naming anyone ("me and then …", "me and i")
FUNCTION_WORDS = frozenset(_T["function_words"]["words"])

#: words after a number that make it something other than people
NOT_PEOPLE = frozenset({
    "day", "days", "night", "nights", "city", "cities", "week", "weeks", "hour", "hours", "stop", "stops",
    "destination", "destinations", "dollar", "dollars", "bucks", "k", "grand", "am", "pm", "miles", "mile", "km",
    "minutes", "year", "years", "month", "months", "star", "stars", "bedroom", "bedrooms", "room", "rooms", "beds",
    "bed", "usd", "percent", "nd", "rd", "th", "st", "weekends", "times", "meals", "restaurants", "attractions",
})
_AGE_AFTER = re.compile(r"^(?:year-old|year-olds|yr-old|yo|y/o|years?(?:\s+old)?|yrs?(?:\s+old)?|months?(?:\s+old)?|"
                        r"month-old|mo)$")
_TOKEN = re.compile(r"w/|\d+(?:[.,]\d+)*|[a-z]+(?:['-][a-z]+)*|[+&,()$:=?]|[.;!]|\n")
_NUMBER_WORD = re.compile(r"^(?:zero|one|two|three|four|five|six|seven|eight|nine|ten|eleven|twelve|thirteen|fourteen|"
                          r"fifteen|sixteen|seventeen|eighteen|nineteen|twenty|thirty|forty|fifty)(?:-\w+)?$")
_CLAUSE_END = frozenset({".", ";", "!", "?", ":"})
_AGE_WORD = re.compile(r"^(?:one|two|three|four|five|six|seven|eight|nine|ten|eleven|twelve|thirteen|fourteen|fifteen|"
                       r"sixteen|seventeen)-(?:year|month)-olds?$")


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
    taken: bool = False  # a number another reader used (a day of the dates, a length, an amount): no count


@dataclass
class _Item:
    n: int | None  # people (None: unknown)
    start: int  # token indexes
    end: int
    kind: str  # "speaker" | "relation" | "count" | "group" | "pet" | "pronoun" | "total"
    relation: str | None = None
    numbered: bool = False  # a number in front ("5 friends")
    guess: str | None = None  # a word no table knows, read as people by where it stands ("two of our VPs")


@dataclass
class _Phrase:
    items: list[_Item]
    start: int
    end: int
    implied_speaker: bool = False  # "traveling with my sister": the speaker goes too
    includes_speaker: bool = False  # "seven ladies including me"
    unknown: str | None = None  # a word where the list seems to go on ("… and our bairn")
    restates: bool = False  # in parentheses right after another phrase: the same people ("a quartet (4 students)")

    @property
    def total(self) -> int | None:
        if any(i.n is None for i in self.items if i.kind != "speaker"):
            return None
        bare = [i for i in self.items[1:] if i.kind == "group" and i.relation == "bare"]
        if len(bare) == 1 and len(self.items) == 3 and bare[0] is self.items[-1] and bare[0].n == 2 and \
                sum(1 if i.kind == "speaker" else i.n for i in self.items[:2]) == 2:
            return 2  # "me and my wife, honeymoon": a bare word for a couple names the two again
        n = sum(i.n for i in self.items if i.kind != "speaker")
        speaker = any(i.kind == "speaker" for i in self.items) or self.implied_speaker
        return n + (1 if speaker and not self.includes_speaker else 0)

    @property
    def counts(self) -> bool:
        """A phrase that says how many travel (not "my brother lives there")."""
        people = [i for i in self.items if i.kind != "pet"]
        if (self.implied_speaker and people) or len(people) >= 2 or (people and any(i.kind == "speaker" for i in self.items)
                                                         and len(self.items) >= 2):
            return True
        return len(people) == 1 and (people[0].kind in ("count", "group", "total") or people[0].numbered)


def _tokens(s: str) -> list[_Tok]:
    """The words of ``s``; a line break ends a clause ("Dates: 3/9-3/11\nPax: 2" is no "11 pax")."""
    out: list[_Tok] = []
    for m in _TOKEN.finditer(s):
        if m.group(0) == "\n":
            if out and out[-1].w not in _CLAUSE_END:
                out.append(_Tok(".", m.start(), m.end()))
            continue
        out.append(_Tok(m.group(0), m.start(), m.end()))
    return out


def _number(toks: list[_Tok], i: int) -> tuple[int | None, int]:
    """A number at token ``i`` ("2", "two", "twenty one", "a dozen"): its value and the tokens it takes."""
    w = toks[i].w
    if toks[i].taken:
        return None, 0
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
    if word in POSSESSED:
        return None  # read only after "my", "his", … (in _item_at)
    if word in RELATIONS:
        return word
    if word.endswith("'s") and word[:-2] in RELATIONS:
        return None  # "my sister's place": a possessive, not a traveller
    if after_filler and word not in NOT_RELATIONS:
        tail = _compound(word)
        if tail in RELATIONS:
            return tail  # "my 2 labmates", "me and 3 bandmates"
        return near_word(word, _FUZZY_POOL, not_words=NOT_RELATIONS) or _swapped(word)
    return None


#: short relation words a slip may swap two letters of ("wfie", "anut")
_SHORT_POOL = frozenset(w for w in RELATIONS if w.isalpha() and len(w) == 4 and w not in _T["fuzzy"]["exact_only"])
#: words for everyone a slip may misspell ("poeple", "peopel")
_TOTAL_POOL = tuple(w for w in TOTAL_UNITS if len(w) >= 5)


def _swapped(word: str) -> str | None:
    """The four-letter relation word ``word`` is two swapped letters away from ("wfie" -> "wife"), or None."""
    if len(word) != 4 or not word.isalpha() or word in NOT_RELATIONS or word in FUNCTION_WORDS:
        return None
    return next((w for k in (1, 2) if (w := word[:k] + word[k + 1] + word[k] + word[k + 2:]) in _SHORT_POOL), None)


def _describes(word: str) -> bool:
    """A free word that may describe a relation word after it ("business" partner, "nerdy" boyfriend)."""
    return (word.isalpha() and word not in FILLERS and word not in POSSESSED and word not in FUNCTION_WORDS
            and word not in NOT_COMPANIONS and word not in UNITS and word not in SPEAKER and word not in JOINS
            and _relation(word, True) is None)


#: the ends of compound words for people ("labmates", "bandmates", "schoolteachers")
COMPOUND_TAILS = tuple(sorted(_T["compounds"]["tails"], key=len, reverse=True))


def _compound(word: str) -> str | None:
    """The word for people a compound ends with ("labmates" -> "mates", "schoolteachers" -> "teachers"), or None."""
    if word in NOT_RELATIONS or not word.isalpha():
        return None
    return next((t for t in COMPOUND_TAILS if word.endswith(t) and len(word) - len(t) >= 3), None)


_MULTI_REL = {tuple(k.split()): v for k, v in RELATIONS.items() if " " in k}


def _ages(toks: list[_Tok], j: int, plural: bool = False) -> tuple[list[int], int]:
    """Ages after a companion ("who's 17", "(ages 10 and 12)", "who are 2 and 7", "(2, 5, 7)"): the ages
    and the index after them."""
    k = j
    paren = k < len(toks) and toks[k].w in ("(", ",") and k + 1 < len(toks) and (
        toks[k + 1].w in ("ages", "age", "aged", "she's", "he's", "they're", "both") or re.fullmatch(r"\d+", toks[k + 1].w))
    if paren:
        k += 1
    of = k < len(toks) and toks[k].w == "of"  # "two sons of 6 and 8 years" (not "a family of five")
    if k < len(toks) and toks[k].w in ("who's", "who", "ages", "age", "aged", "she's", "he's", "they're", "both", "of"):
        k += 1
        if k < len(toks) and toks[k].w in ("is", "are", "aged"):
            k += 1
    elif k < len(toks) and toks[k].w in ("are", "r") and plural:
        k += 1  # "kids are 6 & 9", "kids r 2, 5, 13"
    elif not paren and not (plural and k < len(toks) and re.fullmatch(r"\d{1,2}", toks[k].w)):
        return [], j
    ages: list[int] = []
    while k < len(toks):
        w = toks[k].w
        age, used = _number(toks, k) if (re.fullmatch(r"\d{1,2}", w) or _NUMBER_WORD.match(w)) else (None, 0)
        if used and age is not None and age < 120:
            nxt = toks[k + used].w if k + used < len(toks) else ""
            if nxt in UNITS or nxt in TOTAL_UNITS or nxt in PETS or _relation(nxt, True) or (
                    nxt in NOT_PEOPLE and not _AGE_AFTER.match(nxt)):
                break  # "me, wife, 3 kids": a count of the next companions, not an age
            ages.append(age)
            k += used  # "(2, 5 and 7)", "(they're six)"
        elif w in (",", "and", "&", "to", "or") and ages:
            k += 1  # "(2, 5 and 7)", "aged 12 to 14"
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
    if of and not (_AGE_AFTER.match(toks[k - 1].w) or toks[k - 1].w in ("years", "old")):
        return [], j
    return ages, k


def _of_them(toks: list[_Tok], j: int) -> tuple[int | None, int]:
    """ "(4 of them)", ", 3 of them" after a plural companion: how many they are, and the index after."""
    k = j + (j < len(toks) and toks[j].w in ("(", ","))
    k += k < len(toks) and toks[k].w == "all"  # "(all 3 of them)"
    n, used = _number(toks, k) if k < len(toks) else (None, 0)
    if used and [t.w for t in toks[k + used:k + used + 2]] == ["of", "them"]:
        end = k + used + 2
        return n, end + (end < len(toks) and toks[end].w == ")")
    # "his kids (he's got 3, all under 8)", "(we have 2)", "(there are 3)": how many, said in a sentence
    words = tuple(t.w for t in toks[k:k + 2])
    if j < len(toks) and toks[j].w == "(" and words in _HAVE:
        k += 2
        n, used = _number(toks, k) if k < len(toks) else (None, 0)
        close = next((x for x in range(k + used, min(len(toks), k + used + 10)) if toks[x].w == ")"), None)
        if used and close is not None and toks[k + used].w in (",", ")"):
            return n, close + 1
    return None, j


#: the words before how many there are, in parentheses after a plural companion
_HAVE = frozenset({("he's", "got"), ("she's", "got"), ("hes", "got"), ("shes", "got"), ("he", "has"), ("she", "has"),
                   ("we", "have"), ("we've", "got"), ("weve", "got"), ("there", "are"), ("they", "have"),
                   ("i", "have"), ("i've", "got")})


def _name_at(toks: list[_Tok], i: int, names: frozenset[int]) -> tuple[int, int] | None:
    """People named by name at token ``i``: "Mr. Hale" (1), "Mr. and Mrs. Delacroix" (2), "Anil Patel" (1):
    how many, and the index after the name."""
    k, count = i, 0
    while k < len(toks) and toks[k].w in HONORIFICS:
        count, k = count + 1, k + 1
        k += k < len(toks) and toks[k].w == "."
        if k + 1 < len(toks) and toks[k].w in ("and", "&") and toks[k + 1].w in HONORIFICS:
            k += 1
    if k not in names:
        return None
    while k in names:
        k += 1
    return max(count, 1), k


def _item_at(toks: list[_Tok], i: int, after_join: bool, names: frozenset[int] = frozenset()) -> _Item | None:
    """One traveller phrase at token ``i``: the speaker, "my two daughters", "2 adults", "a couple", "her",
    "our 4yo" (a child named by its age), "Mr. Hale", "Bill" (a name)."""
    j = i
    w = toks[j].w
    if w in SPEAKER:
        return _Item(None, i, i + 1, "speaker")
    if w == "yours" and j + 1 < len(toks) and toks[j + 1].w == "truly":
        return _Item(None, i, i + 2, "speaker")  # "and yours truly"
    nxt0 = toks[j + 1].w if j + 1 < len(toks) else ""
    listed = nxt0 in ("and", "&", ",", "+")  # "he and I", "him, my mother and me"
    if ((w in ("her", "him") and (after_join or listed)) or (w in ("he", "she") and listed)) and not (nxt0 and (
            nxt0 in FILLERS or _relation(nxt0, True) or _number(toks, j + 1)[1])):
        if _pet_before(toks, i):
            return _Item(0, i, i + 1, "pet")  # "my cat … I'm going with her": the cat
        if w == "her" and (nxt0 in PETS or (j + 2 < len(toks) and toks[j + 2].w in PETS)):
            return _Item(0, i, i + 2 + (nxt0 not in PETS), "pet")  # "my sister and her tiny chihuahua"
        return _Item(1, i, i + 1, "pronoun")  # "with her", "him, my mother and me", "he and I"
    named = _name_at(toks, i, names)
    if named is not None:
        titled = toks[i].w in HONORIFICS  # "Mr. Hale" (a title) or "Bill" (a capitalised word beside the writer)
        return _Item(named[0], i, named[1], "group" if named[0] > 1 else "name", "title" if titled else "name")
    if w == "both" and tuple(t.w for t in toks[j:j + 3]) == ("both", "of", "us"):
        return _Item(2, i, i + 3, "group")
    num = None
    filler = False
    base = i  # where the describing words start (after a word taken back)
    aged = False  # "our 4yo", "a 9 month old": an age with no relation word after it is a child

    def child() -> _Item | None:
        return _Item(num or 1, i, j, "relation", "child", numbered=num is not None) if aged and (
            filler or after_join or num is not None) else None

    while j < len(toks):
        w = toks[j].w
        n, used = _number(toks, j) if num is None else (None, 0)
        if used:
            after = toks[j + used].w if j + used < len(toks) else ""
            old = after in ("years", "yrs", "months") and j + used + 1 < len(toks) and toks[j + used + 1].w == "old"
            if _AGE_AFTER.match(after) or old:
                j += used + 1 + old  # "my 5-year-old grandson", "my son, 5 years old": an age
                aged = filler = True
                continue
            if after == "." and after_join and j == i and n <= MAX_BARE:
                return _bare(n, i, j + used, after_join)  # "Me + 1."
            if after in NOT_PEOPLE or after in (":", "/", "-", "$", ".") or n > MAX_PEOPLE or _per_person_after(toks, j + used):
                return child()
            if w == "a" and used == 1:  # "a" alone is no number
                j += 1
                filler = True
                continue
            num, j = n, j + used
            if after == "of" and j + 2 < len(toks) and toks[j + 1].w == "the" and (
                    toks[j + 2].w in POSSESSED or toks[j + 2].w in UNITS or _relation(toks[j + 2].w, True)):
                j += 1  # "3 of the squad", "5 of the guys"
            elif after == "of" and j + 1 < len(toks) and toks[j + 1].w in POSSESSIVES:
                j += 1  # "3 of my sorority sisters"
                guess = _people_noun(toks, j + 1) if n > 1 else None  # "one of our requirements" is no one
                if guess is not None:  # "two of our VPs": people the tables do not know, to confirm
                    return _Item(num, i, guess, "count", numbered=True, guess=toks[guess - 1].w)
            continue
        if w.endswith("'s") and w[:-2] in RELATIONS:
            j += 1  # "his brother's girlfriend"
            filler = True
            continue
        if _AGE_WORD.match(w):
            j += 1  # "a four-year-old", "two six-year-olds": children named by an age in words
            aged = filler = True
            continue
        if num is not None and re.fullmatch(r"\d{1,2}", w) and j + 1 < len(toks) and _AGE_AFTER.match(toks[j + 1].w):
            j += 2  # "two 5-year-olds"
            aged = filler = True
            continue
        if num is not None and j == i + 1 and w[:1].isdigit() and after_join:
            return _bare(num, i, j, after_join)  # "me plus one 400 max", "me + 1 3/14-3/16": the next field's number
        nxt = toks[j + 1].w if j + 1 < len(toks) else ""
        if w == "+" and nxt == "1" and filler:
            return _Item(1, i, j + 2, "relation", "plus one")  # "me and my +1"
        multi = _phrase_at(toks, j, _MULTI_REL)  # "the little guy", "my mother in law"
        if multi:
            key, used = multi
            per = RELATIONS[" ".join(key)]
            return _Item(num if num is not None else per, i, j + used, "relation", " ".join(key), numbered=num is not None)
        if w in FILLERS and w != "two" and not ((w in RELATIONS or w in UNITS) and not (_relation(nxt, True) or nxt in UNITS)):
            if w in MULTIPLES and num is None and _relation(nxt, True) and RELATIONS.get(_relation(nxt, True)) != 1:
                num = MULTIPLES[w]  # "our twin boys"
            j += 1
            filler = True
            if j - base > 4:
                return child()
            continue
        if filler and num is None and j + 1 < len(toks) and _describes(w) and (nxt in RELATIONS or _compound(nxt) in RELATIONS):
            j += 1  # "my business partner", "my nerdy boyfriend": a free word that describes the relation after it
            continue
        rel = _relation(w, filler or num is not None or after_join)
        if rel is not None and nxt in MODIFIED and num is None and not any(t.w in POSSESSIVES for t in toks[i:j]):
            return None  # "a girls trip", "a Girl Scout troop": a word that describes another, no one travelling
        if w in POSSESSED and j > 0 and (toks[j - 1].w in POSSESSIVES or (num is not None and toks[j - 1].w == "the") or (after_join and (j == i or (toks[j - 1].w == "the" and j == i + 1)))):
            # "his family", "me and the family", "myself and family"
            if nxt == "of":
                return None  # "our family of five": a stated total
            rel = w  # "his family": companions of no stated number
        if rel is not None:
            per = RELATIONS[rel]
            some_of = num is not None and j >= 2 and toks[j - 2].w == "of" and rel in POSSESSED  # "2 of my squad"
            n = num if some_of else None if rel in UNKNOWN_SIZE else num if num is not None else per  # "two families"?
            many, end = _of_them(toks, j + 1)  # "me and the boys (4 of them)"
            if many is not None:
                ages, k = _ages(toks, end, plural=True)  # "the kids — three of them, 5, 7, 10 — and their dad"
                if len(ages) == many:
                    end = k + (k < len(toks) and toks[k].w == ")")
                return _Item(many if n is None else n, i, end, "relation", rel, numbered=True)
            ages, k = _ages(toks, j + 1, plural=per is None or per > 1)
            close = next((x for x in range(j + 2, min(len(toks), j + 12)) if toks[x].w == ")"), None) \
                if not ages and per is None and j + 1 < len(toks) and toks[j + 1].w == "(" else None
            if close is not None:  # "my sister's kids (she's not coming) — 6 and 9 —": their ages after an aside
                ages, k = _ages(toks, close + 1, plural=True)
            if n is None and ages and not (len(ages) == 1 and toks[j + 1].w == "(" and k == j + 4):
                n = len(ages)  # "our kids who are 2 and 7"; "the kids (3)": three kids, or one of 3? (asked)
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
            return _Item(size * (num or 1), i, k, "group", "bare" if j == i else None)
        if num is None and w in GROUP_OF and after_join and nxt == "of":
            n2, used2 = _number(toks, j + 2) if j + 2 < len(toks) else (None, 0)
            if used2 and n2 <= MAX_PEOPLE:  # "taking a small group of 6 kids": the writer takes six
                k = j + 2 + used2
                k += k < len(toks) and (toks[k].w in UNITS or _relation(toks[k].w, True) is not None)
                return _Item(n2, i, k, "count", numbered=True)
        if num is not None and w in GROUP_SIZES and nxt in GROUP_OF:
            return _Item(num, i, j + 2, "total")  # "a 4-piece band", "5 man team": the group's size
        if num is not None and w in TOTAL_UNITS:
            return _Item(num, i, j + 1, "total")  # "4 people", "2ppl", "3 pax": everyone
        if num is not None and w not in UNITS and near_word(w, _TOTAL_POOL, not_words=NOT_RELATIONS):
            return _Item(num, i, j + 1, "total", guess=w)  # "3 poeple": a slip in a word for everyone, to confirm
        if num is not None and (w in UNITS or _compound(w) in UNITS or (w == "of" and j + 1 < len(toks) and toks[j + 1].w == "us")):
            return _Item(num, i, j + (2 if w == "of" else 1), "count", numbered=True)
        if w in PETS and (filler or num is not None):
            k = j + 1 + (j + 1 < len(toks) and _relation(toks[j + 1].w, True) is not None)  # "our 3 fur babies"
            return _Item(0, i, k, "pet")
        if num is not None and j == i + 1 and (w in JOINS or w in _CLAUSE_END or w in (")", "$", "=")):
            return _bare(num, i, j, after_join)  # "me + 1", "me and 2", "me plus 5 = 6"
        if num is not None and w not in FILLERS and j == i + 1 and filler is False and w.isalpha() and \
                j + 1 < len(toks) and (toks[j + 1].w in UNITS or toks[j + 1].w in PETS or _relation(toks[j + 1].w, False)):
            j += 1  # "4 college friends", "two Aussie grandparents": one free word before the unit
            continue
        k = _past_correction(toks, j) if (filler or num is not None) and w not in UNITS and w not in PETS else None
        if k is not None:
            j = base = k  # "five of my A-level... sorry, senior students": the word taken back is skipped
            continue
        return child()
    if num is not None and j == i + 1:
        return _bare(num, i, j, after_join)  # "… me + 3" at the end
    return child()


_TAKE_BACK = frozenset({"sorry", "er", "erm", "um", "uh", "rather", "mean", "meant", "actually", "correction"})


def _pet_before(toks: list[_Tok], i: int) -> bool:
    """Whether the nearest word for someone before the pronoun at ``i`` is a pet ("My cat has more travel experience
    than me. I'm going to Miami with her")."""
    for k in range(i - 1, max(-1, i - 30), -1):
        w = toks[k].w
        if w in PETS and k and toks[k - 1].w in POSSESSIVES | {"the"} | FILLERS:
            return True
        if _relation(w, False) or w in HONORIFICS:
            return False
    return False


THINGS = frozenset(_T["things"]["words"])
#: the ends of plural words for things and ideas, never people ("requirements", "options", "activities")
THING_ENDS = tuple(_T["things"]["ends"])


def _people_noun(toks: list[_Tok], j: int) -> int | None:
    """The index after a plural noun at ``j`` (one describing word may stand before it: "food lovers") that no
    table knows and that is no thing people count ("museums", "bags"): words for people by where they stand."""
    for k in (j, j + 1):
        if k >= len(toks):
            return None
        w = toks[k].w
        if not re.fullmatch(r"[a-z]{3,}", w) or w in NOT_PEOPLE or w in THINGS or w in PETS \
                or w in FUNCTION_WORDS or w in SPEAKER or w in JOINS or w in POSSESSIVES or w in UNITS or w in GROUPS \
                or _relation(w, True) or _compound(w) in UNITS:
            return None  # a known word is read as such
        if w.endswith("s") and not w.endswith("ss"):
            if w in NOT_COMPANIONS or w.endswith(THING_ENDS):
                return None  # "food lovers" are people, "foods" and "requirements" are not
            return k + 1
    return None


def _past_correction(toks: list[_Tok], j: int) -> int | None:
    """The index after "<word>... sorry," at ``j``: a word the writer takes back in the middle of a phrase."""
    k = j + 1
    while k < len(toks) and toks[k].w in (".", ",", "-"):
        k += 1
    if k == j + 1 or k >= len(toks) or toks[k].w not in _TAKE_BACK:
        return None
    k += 1
    while k < len(toks) and toks[k].w in (".", ",", "i", "-"):
        k += 1
    return k if k < len(toks) else None


def _bare(num: int, i: int, j: int, after_join: bool) -> _Item | None:
    """A number alone after a joining word ("me + 1", "me and 2"): people when it is small."""
    return _Item(num, i, j, "bare") if after_join and num <= MAX_BARE else None


_PER_PERSON_WORDS = tuple(tuple(x.split()) for x in table("money")["per_person"]["after"])


def _per_person_after(toks: list[_Tok], j: int) -> bool:
    """ "1200 a person", "300 each": the number before is an amount per person, not people."""
    words = tuple(t.w for t in toks[j:j + 4])
    return any(words[:len(p)] == p for p in _PER_PERSON_WORDS)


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


def _side_by_side(toks: list[_Tok], item: _Item) -> bool:
    """A companion that may follow the last one with no joining word: "2 adults 1 baby", "me my wife"."""
    if item.kind == "bare":
        return False
    return item.numbered or item.kind in ("count", "total") or toks[item.start].w in POSSESSIVES


def _taken_along(toks: list[_Tok], i: int) -> bool:
    """A verb that takes companions along stands before token ``i``, with at most two describing words between
    ("taking my parents", "bringing a string quartet")."""
    for k in range(i - 1, max(-1, i - 4), -1):
        w = toks[k].w
        if w in TAKE:
            return not (k and toks[k - 1].w in ("that", "which", "it", "place", "they", "host", "hotel"))  # "a place that takes kids"
        if w in JOINS or w in _CLAUSE_END or not w.isalpha() or _relation(w, False) or w in SPEAKER:
            return False
    return False


def _unknown_after(toks: list[_Tok], j: int) -> str | None:
    """A companion list that stops at a joining word and "our"/"my" before a word no table knows ("me, my wife
    and our bairn"): that word, which may be a companion."""
    n = _join_at(toks, j)
    k = j + n
    if not n or k + 1 >= len(toks) or toks[k].w not in POSSESSIVES:
        return None
    if k + 2 < len(toks) and toks[k + 2].w in PETS:
        return None  # "and our black lab": a word that describes the pet
    w = toks[k + 1].w
    if not w.isalpha() or w in NOT_COMPANIONS or w in FILLERS or w in PETS or w in NOT_PEOPLE or w in NOT_RELATIONS or \
            w in POSSESSED or w in GROUPS or _relation(w, True) or w in UNITS:
        return None
    return w


def _everyone(toks: list[_Tok], item: _Item) -> bool:
    """A count of everyone: "2 persons", "3 ppl", "the 4 of us"."""
    return item.kind == "total" or (item.kind == "count" and toks[item.end - 1].w == "us")


def _coming(toks: list[_Tok], j: int) -> bool:
    """ "gf coming too", "my sister is coming along", "my husband will join me" after a companion at ``j``."""
    words = tuple(t.w for t in toks[j:j + 6])
    return any(words[:len(p)] == p and not _to_visit(words[len(p):]) for p in COMING)


def _visits_after(toks: list[_Tok], k: int) -> bool:
    """ "(my mom) is coming to visit me", "(my partner) will come see me", "(my sister) visits": a visitor."""
    words = tuple(t.w for t in toks[k:k + 7])
    while words[:1] and words[0] in ("will", "may", "might", "can", "could", "would", "is", "are"):
        words = words[1:]
    return (words[:1] in (("come",), ("coming",), ("comes",)) and _to_visit(words[1:])) or \
        words[:1] in (("visit",), ("visits",), ("visiting",))


def _to_visit(words: tuple[str, ...]) -> bool:
    """ "(will come) visit me", "(is coming) to see me", "(will come) by": a visitor, not a traveller."""
    return words[:1] in (("visit",), ("see",), ("by",)) or words[:2] in (("to", "visit"), ("to", "see"))


def _apposition(toks: list[_Tok], item: _Item, names: frozenset[int]) -> _Item:
    """A name after a relation word is the same person: "my husband Gerald and I", "my boss, Mr. Hale, and his
    daughter"."""
    if item.kind not in ("relation", "pet") or (item.kind == "relation" and item.n != 1) or item.numbered:
        return item  # "our old Labrador, Max,": the dog's name
    k = item.end
    named = _name_at(toks, k, names)
    if named is not None and named[0] == 1:
        item.end = named[1]
    elif k + 1 < len(toks) and toks[k].w == ",":
        named = _name_at(toks, k + 1, names)
        if named is not None and named[0] == 1 and (named[1] >= len(toks) or toks[named[1]].w == "," or
                                                    toks[named[1]].w in _CLAUSE_END or toks[named[1]].w == ")"):
            item.end = named[1]
    return item


def _phrases(toks: list[_Tok], names: frozenset[int] = frozenset(), skip: frozenset[int] = frozenset()) -> list[_Phrase]:
    """The companion phrases of the request; ``skip``: relation words that name no traveller (hosts, the writer's role)."""
    out: list[_Phrase] = []
    i = 0

    def at(k: int, after_join: bool) -> _Item | None:
        item = _item_at(toks, k, after_join, names)
        if item is not None and item.kind == "relation" and any(x in skip for x in range(item.start, item.end)):
            return None
        return item

    while i < len(toks):
        lead = _join_at(toks, i)
        take = lead == 0 and _taken_along(toks, i)  # "taking my parents", "take her", "bringing a string quartet"
        lead_words = " ".join(t.w for t in toks[i:i + lead])
        along = lead > 0 and i + lead < len(toks) and toks[i + lead].w in ("him", "her") and any(
            re.search(rf"(?:^|\s){re.escape(x)}(?:\s|$)", lead_words) for x in WITH)  # "I'll go with him"
        item = at(i + lead, take or along) if i + lead < len(toks) else None
        if item is None or item.kind == "bare":
            i += max(1, lead)
            continue
        item = _apposition(toks, item, names)
        implied = any(re.search(rf"(?:^|\s){re.escape(x)}(?:\s|$)", lead_words) for x in WITH) or take
        if implied and i > 0 and (toks[i - 1].w in GROUP_OF or toks[i - 1].w in GROUPS):
            implied = False  # "a family with two adults and one child": who the group are, not the writer's companions
        items = [item]
        j = item.end
        while j < len(toks):
            aside = _aside(toks, j)
            if aside is not None:
                j = aside  # "4 students (all 16-17) and me": words about them in parentheses, and the list goes on
                continue
            n = _join_at(toks, j)
            if j + n >= len(toks):
                break
            nxt = at(j + n, n > 0)
            if nxt is None or (not n and not _side_by_side(toks, nxt)):
                break
            if _said_again(toks, items, nxt) and all(t.w == "," for t in toks[j:j + n]):
                break  # "me + the twins + hubby, twins are 3": the twins again, with their age
            if nxt.kind == "relation" and _visits_after(toks, nxt.end):
                break  # "just me, my mom is coming to visit me": a visitor, not one of the list
            if nxt.kind == "bare" and all(t.w == "," for t in toks[j:j + n]):
                break  # "me and my fiance, 2500": an amount after a comma, not "and 2500 more"
            if nxt.kind == "speaker" and toks[nxt.start].w == "i" and all(t.w == "," for t in toks[j:j + n]) and \
                    nxt.end < len(toks) and toks[nxt.end].w not in JOINS and toks[nxt.end].w not in _CLAUSE_END:
                break  # "for my parents, I won't be going": "I" starts a new clause
            if [t.w for t in toks[j:j + n]] == ["("] or (toks[j].w == "(" and items[-1].kind in ("count", "total", "bare")):
                # "five of us (my wife, our three children and I)", "Mr. & Mrs. Lee (my boss and his wife)": the
                # same people again; "my sister and I (and her 2 kids)" adds
                break
            if _everyone(toks, items[-1]) and all(t.w == "," for t in toks[j:j + n]):
                break  # "we are 2 persons, my sister and me": the list says who the total are
            if _everyone(toks, nxt) and all(t.w == "," for t in toks[j:j + n]):
                break  # "me and my wife and my sister, 3 people": the total after the list restates it
            items.append(_apposition(toks, nxt, names))
            j = items[-1].end
        stop = j
        includes = False
        tail = [t.w for t in toks[j + (j < len(toks) and toks[j].w == "("):][:3]]
        if tail[:2] in (["including", "me"], ["counting", "me"], ["me", "included"], ["incl", "me"],
                        ["including", "myself"], ["myself", "included"]):
            includes, j = True, j + 2 + (toks[j].w == "(")
            j += j < len(toks) and toks[j].w == ")"
            while items[-1].kind == "total" or tuple(t.w for t in toks[items[-1].end - 2:items[-1].end]) == ("of", "us"):
                n = _join_at(toks, j)  # "5 people including me and my wife": the wife is one of the five
                more = at(j + n, True) if n and j + n < len(toks) and toks[j].w != "(" else None
                if more is None or more.kind == "bare":
                    break
                j = more.end
        elif len(items) > 1 and items[-1].kind == "speaker" and tail[:1] in (["included"], ["incl"], ["too"]) and \
                toks[items[-1].start - 1].w == "(":
            includes, j = True, j + 1 + (j + 1 < len(toks) and toks[j + 1].w == ")")  # "six coworkers (me included)"
        elif len(items) > 1 and items[-1].kind == "speaker" and toks[items[-1].start].w in ("me", "myself") and \
                toks[items[-1].start - 1].w in ("(", ",") and items[-2].numbered and (
                    tail[:1] == ["included"] or tail[:2] in (["among", "them"], ["amongst", "them"])):
            # "12 members, myself included", "Ten of our members, myself among them": one of the number
            includes, j = True, j + (1 if tail[0] == "included" else 2)
            j += j < len(toks) and toks[j].w == ")"
        if j < len(toks) and toks[j].w == "here" and not any(x.kind == "speaker" for x in items):
            includes, j = True, j + 1  # "two Aussie grandparents here": the writers themselves
        ph = _Phrase(items, items[0].start, j, includes_speaker=includes, unknown=_unknown_after(toks, stop))
        if (implied or _coming(toks, j)) and not any(x.kind == "speaker" for x in items):
            ph.implied_speaker = True
            ph.start = min(i, ph.start)
        prev = out[-1] if out else None
        if (prev is not None and ph.implied_speaker and (any(x.kind == "speaker" for x in prev.items) or prev.includes_speaker)
                and ((ph.start - prev.end <= 4 and not any(t.w in _CLAUSE_END for t in toks[prev.end:ph.start]))
                     or _we_bring(toks, ph, prev))):
            # "me and my wife are taking our two kids": the companions join the writer's group
            out[-1] = _Phrase(prev.items + items, prev.start, j, includes_speaker=prev.includes_speaker,
                              unknown=ph.unknown or prev.unknown)
        else:
            ph.restates = bool(prev is not None and ph.start >= 1 and toks[ph.start - 1].w == "(" and prev.end == ph.start - 1)
            ph.restates = ph.restates or bool(prev is not None and len(ph.items) == 1 and _said_again(toks, prev.items, ph.items[0]))
            last = prev.items[-1] if prev is not None else None
            if ph.restates and last is not None and last.n is None and last.relation in POSSESSED | UNKNOWN_SIZE and \
                    ph.total is not None:
                # "myself and family (wife + 2 kids)": the parentheses say who the family are
                out[-1] = _Phrase(prev.items[:-1] + ph.items, prev.start, j + (j < len(toks) and toks[j].w == ")"),
                                  prev.implied_speaker or ph.implied_speaker, prev.includes_speaker or ph.includes_speaker)
            else:
                out.append(ph)
        i = j
    return out


_BE = frozenset({"is", "are", "was", "were"})


def _said_again(toks: list[_Tok], items: list[_Item], item: _Item) -> bool:
    """ "me + the twins + hubby, twins are 3", "my son and my wife, my son is 7": a relation of the list named again
    to say something of it ("is", "are" after the word), the same people, not more."""
    if item.kind != "relation" or item.numbered or not any(x.kind == "relation" and x.relation == item.relation
                                                           for x in items):
        return False
    k = next((k for k in range(item.start, min(item.end, len(toks))) if _relation(toks[k].w, True) == item.relation), None)
    return k is not None and k + 1 < len(toks) and toks[k + 1].w in _BE


_WE_SUBJECT = frozenset({"we", "we'll", "we're", "we've", "we'd"})


def _we_bring(toks: list[_Tok], ph: _Phrase, prev: _Phrase) -> bool:
    """ "Me and my wife. We'll bring our 2-year-old": companions "we" bring in a later sentence join the writer's list,
    unless the list has a child already (one counted covers another) or names the same relation."""
    k = ph.items[0].start
    before = [t.w for t in toks[max(0, k - 3):k]]
    if not (before and before[-1] in TAKE and any(w in _WE_SUBJECT for w in before[:-1])):
        return False
    seen = {x.relation for x in prev.items}
    if any(x.relation in seen for x in ph.items) or (
            any(x.relation in CHILD_WORDS for x in prev.items) and any(x.relation in CHILD_WORDS for x in ph.items)):
        return False
    return True


def _aside(toks: list[_Tok], j: int) -> int | None:
    """The index after words in parentheses at ``j`` that name no one ("(all 16-17)", "(both vegetarian)", "(both in
    their 70s)"), when the list of companions goes on after them; None otherwise."""
    if j >= len(toks) or toks[j].w != "(":
        return None
    k = next((k for k in range(j + 1, min(len(toks), j + 10)) if toks[k].w in (")", "(")), None)
    if k is None or toks[k].w != ")" or k + 1 >= len(toks) or not (toks[k + 1].w in JOINS or toks[k + 1].w in SPEAKER):
        return None
    inner = toks[j + 1:k]
    if any(t.w in SPEAKER or t.w in UNITS or t.w in TOTAL_UNITS or t.w in PETS or t.w in GROUPS or _relation(t.w, True)
           or t.w in ("+", "&", "and", "plus", "with", "w/") for t in inner):
        return None
    return k + 1


#: "it's 3 now", "that's 5 including me", "just us 2": introductions that are a count only when the number ends the
#: clause or is followed by one of these words (not "it's 2 blocks away")
_WEAK_TOTALS = frozenset(k for k in _WE_ARE if k == ("we",) or k[0] in ("it's", "its", "it", "that's", "thats", "that", "us", "just", "only",
                                                        "which", "making", "makes", "so"))
_AFTER_WEAK_TOTAL = frozenset({".", ",", ";", "!", "?", ")", ":", "+", "&", "plus", "now", "total", "of", "including", "incl", "counting",
                               "people", "persons", "ppl", "pax", "adults", "travellers", "travelers", "guests", "in",
                               "altogether", "all", "then", "and", "with", "from", "going", "traveling", "travelling"})


#: words after a number that say it counts the writer ("six with me", "7 including me")
_WITH_WRITER = tuple(tuple(t.w for t in _tokens(x)) for x in _T["totals"]["with_writer"])


def _totals(toks: list[_Tok], phrases: list[_Phrase], stays: bool = False) -> list[tuple[int, int, int, str]]:
    """Stated totals: (count, first token, end token, kind); ``stays``: the writer says they stay behind, so
    "the three of them", "the both of them" count everyone who travels."""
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
        # "for 3 to 4 days" is a length; "for 3 to new orleans" a count
        to_number = after == "to" and j + used + 1 < len(words) and _number(toks, j + used + 1)[1] > 0
        if after in NOT_PEOPLE or after in GROUP_OF or _AGE_AFTER.match(after) or after in ("-", "/") or to_number or (
                after == "of" and not (j + used + 1 < len(words) and words[j + used + 1] == "us")):
            return None, 0
        return n, used

    for i in range(len(toks)):
        w = words[i]
        # "the three of us", "all 4 of us"
        n, used = _number(toks, i)
        if used and words[i + used:i + used + 2] == ["of", "us"]:
            a, b = i - (1 if i and words[i - 1] in ("the", "all") else 0), i + used + 2
            ph = starts.get(a) or starts.get(i)
            if ph is not None and ph.total is not None and ph.items[0].kind == "count" and len(ph.items) > 1 and all(
                    x.kind in ("relation", "group", "pronoun", "pet") for x in ph.items[1:]) and \
                    words[b] in ("+", "and", "&", "plus", "with", "w/", "w"):
                n, b = ph.total, ph.end  # "the two of us and our 5yo": the companions come on top
            out.append((n, a, b, "of us"))
            continue
        with_writer = next((k for k in _WITH_WRITER if used and tuple(words[i + used:i + used + len(k)]) == k), None)
        if with_writer:
            out.append((n, i, i + used + len(with_writer), "with me"))  # "(six with me)", "7 including me"
            continue
        if stays and (used or w == "both") and words[i + (used or 1):i + (used or 1) + 2] == ["of", "them"] and i and \
                words[i - 1] in ("the", "all", "both", ",") + (("for", ".", ";", ":") if w == "both" else ()):
            out.append((n if used else 2, i - 1, i + (used or 1) + 2, "of them"))  # "for the three of them"
            continue
        # "we're 4", "there are five of us", "we're two adults and a toddler"
        for key in _WE_ARE_BY_FIRST.get(w, ()):
            if tuple(words[i:i + len(key)]) == key:
                j = i + len(key)
                ph = starts.get(j)
                if ph is not None and ph.counts and ph.total is not None:
                    out.append((ph.total, i, ph.end, "we are"))
                    break
                n, used = number_at(j)
                after = words[j + used] if j + used < len(words) else ""
                weak = key in _WEAK_TOTALS  # "it's 2 blocks away", "us 3 days": only a count when nothing else follows
                if key[-1] == "in":  # "we are in 4 (me, …)", not "we're in 2 groups"
                    weak = after not in ("(",)
                if used and after not in UNITS and (not weak or not after or after in _AFTER_WEAK_TOTAL):
                    out.append((n, i, j + used, "we are"))
                break
        # "a family of 4", "party of five", "group of 3 friends", "famly of 3" (a slip: the slot says what it is; not
        # "taking a group of 6 kids": the writer's companions)
        if _group_of(w) and i + 1 < len(words) and words[i + 1] == "of" and not (
                _taken_along(toks, i) or any(x in WITH for x in words[max(0, i - 3):i])):
            n, used = number_at(i + 2)
            if used:
                end = i + 2 + used
                if end < len(words) and (words[end] in UNITS or _relation(words[end], True)):
                    end += 1
                whole = starts.get(i + 2)
                if whole is not None and whole.total is not None and whole.total > n and whole.end > end:
                    n, end = whole.total, whole.end  # "party of 2 adults and 1 child"
                more = starts.get(end + 1) if end < len(words) and words[end] in ("+", "plus", "and", "&") else None
                if more is not None and more.total is not None and all(
                        x.kind in ("relation", "name", "pet", "pronoun") for x in more.items):
                    n, end = n + more.total, more.end  # "a family of 4 plus grandma"
                out.append((n, i, end, "group of"))
        # "the whole crew of us is 6", "Our barkada is 6", "our group is 4": a group word, "is", then how many
        if _group_of(w) or w in POSSESSED:
            k = i + 1 + 2 * (words[i + 1:i + 3] == ["of", "us"])
            if k < len(words) and words[k] in ("is", "="):
                n, used = number_at(k + 1)
                if used:
                    out.append((n, i, k + 1 + used, "group of"))
        # "for 2", "so 4", "total of 5"
        if w in ("for", "so", "of") and (w != "of" or (i and words[i - 1] == "total")):
            n, used = number_at(i + 1)
            if used:
                nxt = words[i + 1 + used] if i + 1 + used < len(words) else ""
                if nxt not in UNITS and not _relation(nxt, True) and nxt not in ("more", "-", "of", "or") \
                        and not re.fullmatch(r"\d+", nxt) and (w != "so" or not nxt or nxt in _AFTER_WEAK_TOTAL):
                    # "so 4", not "so one last trip"
                    out.append((n, i, i + 1 + used, w))
        # "Travelers: 2", "party size 3", "pax: 4", "Party: 4"; "Adults: 2, Children: 1" (a form: the sum)
        if w in FORM_LABELS and i + 1 < len(words) and w not in FORM_CHILDREN:
            j = i + 1 + (words[i + 1] in (":", "="))
            coded = _passenger_codes(toks, j)
            if coded is not None:
                out.append((coded[0], i, coded[1], "travellers:"))  # "Pax: 2A 1C", "PAX 2ADT 1CHD(8) 1INF"
            elif j > i + 1 or w in ("size", "headcount"):
                n, used = number_at(j)
                whole = starts.get(j)
                if whole is not None and whole.total is not None and whole.counts:
                    out.append((whole.total, i, whole.end, "travellers:"))  # "our group: 3 couples"
                elif used:
                    out.append((n, i, j + used, "travellers:"))
    form = _form(toks, number_at)
    if form is not None:
        out = [t for t in out if not (form[1] <= t[1] < form[2])] + [form]
    for i in range(len(toks)):
        w = words[i]
        # "5 in total", "4 total"
        n, used = number_at(i)
        if used and (words[i + used:i + used + 2] == ["in", "total"] or words[i + used:i + used + 1] == ["total"]) and (
                i == 0 or words[i - 1] != "$"):
            if not (i + used + 1 < len(words) and words[i + used + 1] in ("budget", "dollars", "usd")):
                out.append((n, i, i + used + (2 if words[i + used] == "in" else 1), "in total"))
        # "the Peoria Senior Singers, fourteen in number", "my book club, 9 strong": a group's size
        if used and i and (words[i + used:i + used + 2] == ["in", "number"] or (
                words[i + used:i + used + 1] == ["strong"] and (words[i - 1] in (",", "(") or _group_of(words[i - 1])))):
            out.append((n, i, i + used + (2 if words[i + used] == "in" else 1), "in total"))
    for p in phrases:
        people = [x for x in p.items if x.kind != "pet"]
        if len(people) == 1 and people[0].kind == "total":
            out.append((people[0].n, p.start, p.end, "n people"))
    out = [t for t in out if t[0] is not None and 0 < t[0] <= 50]
    out = [_companions_on_top(toks, starts, t) for t in out]
    # "two of us are vegetarian" beside "there are five of us": a part of the group, not its size
    strong = [t for t in out if t[3] != "of us" or not _subset(words, t[2])]
    return sorted(strong or out, key=lambda t: t[1])


def _companions_on_top(toks: list[_Tok], starts: dict[int, _Phrase],
                       total: tuple[int, int, int, str]) -> tuple[int, int, int, str]:
    """A stated total joined to companions right after it ("us two + our grandson", "we're 2 + our son", "just us 2
    and the baby"): they come on top of it."""
    n, a, b, kind = total
    if b < len(toks) and toks[b].w in ("+", "and", "&", "plus"):
        more = starts.get(b + 1)
        if more is not None and more.total is not None and all(
                x.kind in ("relation", "name", "pet", "pronoun", "group") and not x.numbered for x in more.items):
            return n + more.total, a, more.end, kind
    return total


_GROUP_POOL = tuple(w for w in GROUP_OF if len(w) >= 4)


def _group_of(word: str) -> bool:
    """A word for a group whose size follows ("family of 4"), or one slip from one ("famly of 3", "grup of 5")."""
    return word in GROUP_OF or (word not in NOT_RELATIONS and near_word(word, _GROUP_POOL, min_length=4) is not None)


def _form(toks: list[_Tok], number_at) -> tuple[int, int, int, str] | None:
    """ "Adults: 2, Children: 1", "adults 2 / kids 2": a form's counts of grown-ups and of children, summed."""
    found = []
    for i, t in enumerate(toks):
        if t.w in FORM_LABELS and i + 1 < len(toks):
            j = i + 1 + (toks[i + 1].w in (":", "="))
            if _passenger_codes(toks, j) is not None:
                return None  # "Pax: 1A 2C (kids 10 and 12)": the codes are the count, the ages no second one
            n, used = number_at(j)
            if used:
                found.append((t.w in FORM_CHILDREN, n, i, j + used))
    if not any(c for c, *_ in found) or all(c for c, *_ in found):
        return None
    return sum(n for _, n, _, _ in found), min(a for *_, a, _ in found), max(b for *_, b in found), "form"


def _passenger_codes(toks: list[_Tok], j: int) -> tuple[int, int] | None:
    """A booking agent's passenger codes after a form's label ("2A 1C", "2 ADT + 1 INF", "2ADT 1CHD(8) 1INF"):
    how many they sum to and the token after them; None unless every number has its code."""
    total, k, found = 0, j, 0
    while k < len(toks):
        n, used = _number(toks, k)
        if not used or k + used >= len(toks) or toks[k + used].w not in PASSENGER_CODES:
            break
        total, k, found = total + n, k + used + 1, found + 1
        if k < len(toks) and toks[k].w == "(":  # "1CHD(8)": the child's age
            close = next((m for m in range(k + 1, min(k + 8, len(toks))) if toks[m].w == ")"), None)
            if close is None:
                break
            k = close + 1
        if k + 1 < len(toks) and toks[k].w in ("+", ",", "&", "and") and _number(toks, k + 1)[1]:
            k += 1
    return (total, k) if found else None


def _subset(words: list[str], end: int) -> bool:
    return end < len(words) and words[end] in _SUBSET_VERBS


#: "two of us are vegetarian", "2 of us smoke": a verb after "N of us" makes it a part of the group
_SUBSET_VERBS = frozenset({
    "are", "is", "have", "eat", "don't", "dont", "can't", "cant", "will", "would", "need", "prefer", "like", "love",
    "hate", "want", "wanna", "smoke", "smokes", "drink", "drive", "fly", "work", "use", "do", "can", "might", "may",
    "get", "got", "share", "sleep", "snore", "play", "golf", "ski", "hike", "already", "also", "only", "r",
    "has", "had", "uses", "brings", "owns", "gets", "requires", "wants", "needs", "was", "were"})


def _quote(text: Text, toks: list[_Tok], a: int, b: int) -> str:
    return text.quote(toks[a].start, toks[b - 1].end)


#: words for another field right before "TBD", "to be confirmed", "will confirm" ("budget TBD", "dates tbc")
_OTHER_FIELD = re.compile(r"\b(?:budget|money|cost|costs|price|prices|dates?|hotels?|return|departure|flights?|times?|"
                          r"itinerary|destination|lodging|accommodations?|room|rooms)\b\W*(?:\w+\W+)?$")


def _unknown_count(s: str) -> re.Match | None:
    """ "I don't know yet how many students will sign up", "Total members I will confirm": the count is not known."""
    for m in _phrase_rx(UNKNOWN_COUNT).finditer(s):
        near = s[max(0, m.start() - 40):m.start()] + " " + s[m.end():m.end() + 40]
        if re.match(r"\s*(?:towns?|cities|city|days?|nights?|stops?|places?|states?)\b", s[m.end():]):
            continue  # "we haven't decided how many towns"
        if _OTHER_FIELD.search(s[max(0, m.start() - 24):m.start()]):
            continue  # "budget TBD", "return date tbc": another field is not known yet
        if re.search(r"\b(?:members|count|headcount|people|persons|travell?ers|guests|attendees|pax|of us|students|kids|"
                     r"children|friends|adults|family|coming|come|sign up|join)\b", near):
            return m
    return None


def _has(s: str, phrases: tuple[str, ...]) -> re.Match | None:
    """The first of ``phrases`` (a table's words) in ``s``, as whole words."""
    return _phrase_rx(phrases).search(s)


@cache
def _phrase_rx(phrases: tuple[str, ...]) -> re.Pattern:
    return re.compile(r"(?<![\w'])(?:" + "|".join(re.escape(x).replace(r"\ ", r"\s+")
                                                  for x in sorted(phrases, key=len, reverse=True)) + r")(?![\w'])")


def _hosts(toks: list[_Tok]) -> set[int]:
    """Token indexes of companions the writer visits or stays with ("visiting my sister"): hosts, not travellers;
    and of the writer's own role ("I'm the coach", "I am his assistant")."""
    out = set()
    for k, t in enumerate(toks):
        role = (t.w in _SELF or (k and toks[k - 1].w == "i" and t.w in ("am", "was"))) and k + 1 < len(toks) and \
            toks[k + 1].w in ("a", "an", "the", "his", "her", "their")  # "I'm the coach", "I am his assistant"
        # "our two visiting scholars": "visiting" after a number or a possessive describes the travellers
        describes = t.w == "visiting" and k and (toks[k - 1].w in POSSESSIVES or _number(toks, k - 1)[1])
        if (t.w in HOSTS and not describes) or (k and f"{toks[k - 1].w} {t.w}" in HOSTS) or role:
            j = k + 1
            # "visiting my sister"; "I am a Spanish teacher": the writer's own role, up to two words before it
            while j < len(toks) and j - k <= 3 and (toks[j].w in FILLERS or re.fullmatch(r"\d+", toks[j].w) or (
                    role and re.fullmatch(r"[a-z]+(?:-[a-z]+)*", toks[j].w) and toks[j].w not in TAKE and toks[j].w not in JOINS
                    and toks[j].w not in _NAME_SLOT and toks[j].w != "for" and not _relation(toks[j].w, True))):
                j += 1
            if j < len(toks) and _relation(toks[j].w, True):
                out.add(j)
                if role and j + 1 < len(toks) and _relation(toks[j + 1].w, True):
                    out.add(j + 1)  # "I'm the executive assistant"
        if t.w in ("staying", "stay", "stays"):
            for j in range(k + 1, min(len(toks), k + 6)):
                if toks[j].w in _CLAUSE_END:
                    break
                if toks[j].w == "with":
                    m = j + 1 + (j + 1 < len(toks) and toks[j + 1].w in FILLERS)
                    if m < len(toks) and _relation(toks[m].w, True):
                        out.add(m)  # "we are staying in DC with friends": hosts
                    break
        if t.w == "here" and k and _relation(toks[k - 1].w, True) and RELATIONS.get(_relation(toks[k - 1].w, True)) == 1:
            out.add(k - 1)  # "Drama teacher here": the writer
    return out


GREETINGS = frozenset(_T["greetings"]["words"])


def _greeted(toks: list[_Tok]) -> set[int]:
    """Token indexes of whom a greeting at the start of a clause addresses ("Hey folks,", "Hi friends!", "Good
    morning folks"): no one travelling."""
    out = set()
    for k in range(1, len(toks)):
        g = k - 1 - (k >= 2 and toks[k - 1].w in POSSESSIVES)  # "Hello my friend,"
        if not (toks[g].w in GREETINGS and (g == 0 or toks[g - 1].w in _CLAUSE_END or toks[g - 1].w in ("good", ","))):
            continue
        e = k
        if toks[k].w in HONORIFICS:  # "Hello Mr. Park,"
            e = k + 1 + (k + 1 < len(toks) and toks[k + 1].w == ".")
        if e < len(toks) and (e + 1 >= len(toks) or toks[e + 1].w in _CLAUSE_END or toks[e + 1].w == ","):
            out.update(range(k, e + 1))
    return out


def _for_others(text: Text, toks: list[_Tok], p: _Phrase) -> bool:
    """The writer books the trip for the companions of ``p`` and does not travel: they are spoken of in the
    third person ("booking for my parents, they want …", "my sister and her kids are going, im booking for
    them") and nothing says the writer goes ("we", "me and …", "I'm joining")."""
    if any(i.kind == "speaker" for i in p.items) or p.implied_speaker or p.includes_speaker:
        return False
    s = text.norm
    stays = _has(s, WRITER_STAYS) is not None  # "I'm his assistant and won't be going"
    before = [t.w for t in toks[max(0, p.start - 2):p.start]]
    if not stays and not _has(s, THIRD_PERSON) and p.items and all(i.kind == "name" for i in p.items) and \
            any(toks[i.start].w in HONORIFICS for i in p.items) and ("for" in before or "of" in before[-1:]) and \
            not any(t.w in SPEAKER or t.w in _FIRST_PLURAL for t in toks):
        return True  # "On behalf of Dr. Patel: Chicago to Detroit …": a booking for a titled name, no word of the writer
    if not stays and (not _has(s, THIRD_PERSON) or _has(s, WRITER_GOES)):
        return False
    if stays:
        return True
    after = [t.w for t in toks[p.end:p.end + 2] if t.w != ","]
    return "for" in before or "of" in before[-1:] or bool(after and (after[0] in _THIRD_VERBS or after[0] == "who"))


#: words of the writer among others: a request with one of them is no booking for someone else alone
_FIRST_PLURAL = frozenset({"we", "we're", "were", "we'll", "we'd", "us", "our", "ours", "my", "i'm", "im", "i'll", "i'd"})
#: a third person who may take companions along ("she's travelling with one colleague")
_SUBJECTS = ("he", "she", "he's", "she's", "hes", "shes", "he'll", "she'll", "he'd", "she'd")
#: the writer's own role follows ("I'm the coach", "as their teacher")
_SELF = frozenset({"i'm", "im", "as"})
_THIRD_VERBS = frozenset({"are", "is", "want", "wants", "would", "will", "need", "needs", "have", "has", "plan", "plans",
                          "like", "love", "live", "lives", "'re", "were", "was", "wanna", "can't", "cant", "don't", "dont",
                          "travel", "travels", "fly", "drive", "go", "hope", "hopes", "prefer", "prefers"})


def _corrected(text: Text, toks: list[_Tok], end: int, start: int) -> bool:
    """A correction word between token ``end`` (exclusive) and ``start`` ("4 of us … actually its 3")."""
    between = text.norm[toks[end - 1].end:toks[start].start]
    return _has(between, CORRECTIONS) is not None


def _total_reading(text: Text, toks: list[_Tok], totals: list[tuple[int, int, int, str]],
                   counted: list[_Phrase]) -> PeopleReading:
    def span(a: int, b: int) -> Span:
        return Span(toks[a].start, toks[b - 1].end)

    values = {t[0] for t in totals}
    n, a, b, _kind = totals[0]
    uncertain, note = False, None
    if len(values) > 1:
        last = totals[-1]
        prior = [t for t in totals if t[0] != last[0] and t[2] <= last[1]]
        if prior and len({t[0] for t in totals if t[1] > prior[-1][1]}) == 1 and _corrected(text, toks, prior[-1][2], last[1]):
            # "3 of us … oh wait my cousin is coming too so 4": the writer corrects the count
            n, a, b = last[0], last[1], last[2]
            note = f"{_quote(text, toks, prior[-1][1], prior[-1][2])!r} corrected to {_quote(text, toks, a, b)!r}"
        else:
            best = max(totals, key=lambda t: (t[3] in ("group of", "we are", "of us", "in total", "n people"), t[1]))
            n, a, b = best[0], best[1], best[2]
            shown = ", ".join(repr(_quote(text, toks, t[1], t[2])) for t in totals)
            uncertain, note = True, f"the request gives different counts: {shown}"
    over = [p for p in counted if p.total is not None and p.total > n and not (p.start >= a and p.end <= b)
            and not (note and p.end <= b)]
    if over and not uncertain:
        uncertain = True
        note = f"{_quote(text, toks, over[0].start, over[0].end)!r} names more people than {n}"
    # "me and my wife, 3 people", "me plus 5 = 7": a total right after a list of fewer people; who else?
    under = [p for p in counted if p.total is not None and p.total < n and (
        (p.end == a - 1 and toks[p.end].w == ",") or (p.end == a and toks[a].w == "="))]  # "me plus 5 = 7"
    if under and not uncertain:
        uncertain = True
        note = f"{_quote(text, toks, under[0].start, under[0].end)!r} names fewer people than {n}: who else travels?"
    # "2 ppl … w/ a baby": many people leave a baby out of a head count
    baby = next((i for p in counted if not (p.start >= a and p.end <= b) for i in p.items if i.relation in INFANTS
                 and not (p.start and toks[p.start - 1].w in ("including", "incl", "inc", "incl."))), None)
    if baby is not None and not uncertain:
        uncertain = True
        note = f"does {_quote(text, toks, a, b)!r} count {_quote(text, toks, baby.start, baby.end)!r}?"
    return PeopleReading(n, span(a, b), uncertain, note)


def _taken_back_total(text: Text, toks: list[_Tok], totals: list[tuple[int, int, int, str]]):
    """ "we're 4, no wait, 5": a bare number right after a correction replaces the count it takes back."""
    for t in totals:
        c = text.taken_back(toks[t[1]].start)
        if c is None:
            continue
        k = next((k for k, x in enumerate(toks) if x.start >= c.after[0]), None)
        if k is None:
            continue
        n, used = _number(toks, k)
        nxt = toks[k + used].w if k + used < len(toks) else ""
        if used and 0 < n <= MAX_PEOPLE and (not nxt or nxt in _CLAUSE_END or nxt in (",", "of", "people", "ppl", "pax", "(")
                                             or nxt in TOTAL_UNITS):  # "for 3, no wait, 4 (forgot my nephew)"
            end = k + used + (2 if nxt == "of" else 1 if nxt in TOTAL_UNITS else 0)
            return [x for x in totals if x is not t] + [(n, k, min(end, len(toks)), "corrected")]
    return totals


_ARTICLES = frozenset({"the", "a", "an", "this", "that", "these", "those"})
_NAME_SLOT = frozenset({"from", "to", "in", "at", "via", "near", "visit", "visiting", "of", "on", "into", "through"})


def _names(text: Text, toks: list[_Tok], places: list[Span]) -> frozenset[int]:
    """Token indexes of words that may be people's names: capitalised in the request ("Bill", "Hale"), not a
    place the database has, not in a place's slot ("from Hyannis"), not a word that is no one's name; at the
    start of a sentence only when the writer follows ("Bill and I")."""
    if text.all_lower or text.shouting:
        return frozenset()
    out = set()
    for k, t in enumerate(toks):
        raw = text.raw[t.start:t.end]
        if not (raw[:1].isupper() and raw[1:].islower() and raw.isalpha() and len(raw) > 1):
            continue
        if t.w in NOT_NAMES or t.w in RELATIONS or t.w in FILLERS or t.w in SPEAKER or t.w in HONORIFICS or \
                t.w in UNITS or t.w in GROUPS or t.w in GROUP_OF or t.w in PETS or any(Span(t.start, t.end).overlaps(p) for p in places):
            continue
        prev = toks[k - 1].w if k else ""
        if prev in _NAME_SLOT or prev in ("am", "i'm", "im", "is", "called", "name's"):
            continue  # "from Hyannis"; "I am Carlos", "this is Greg": the writer's own name
        if prev in _ARTICLES:
            continue  # "near the Strip, I hate noise": a place or a thing, not someone's name
        if (not k or prev in _CLAUSE_END) and not _before_writer(text, toks, k):
            continue  # a capitalised word that opens a sentence is a name only in a list with the writer
        out.add(k)
    # "Mr. Hale": a capitalised word after an honorific is a name wherever it stands
    for k, t in enumerate(toks):
        if t.w in HONORIFICS:
            j = k + 1 + (k + 1 < len(toks) and toks[k + 1].w == ".")
            while j < len(toks) and text.raw[toks[j].start:toks[j].start + 1].isupper() and toks[j].w.isalpha() and \
                    toks[j].w not in HONORIFICS and toks[j].w not in NOT_NAMES:
                out.add(j)
                j += 1
    return frozenset(out)


def _before_writer(text: Text, toks: list[_Tok], k: int) -> bool:
    """ "Bill and I", "Priya, Tom and I": capitalised words and joining words, then the writer."""
    j = k + 1
    while j < len(toks) and j - k <= 6:
        w = toks[j].w
        if w in SPEAKER:
            return toks[j - 1].w in ("and", "&")
        if not (w in (",", "and", "&") or text.raw[toks[j].start:toks[j].start + 1].isupper()):
            return False
        j += 1
    return False


_REPLY_CHANGES = re.compile(r"\b(?:" + "|".join(re.escape(x) for x in _T["reply"]["changes"]) + r")\b")


def _reply_change(text: Text) -> re.Match | None:
    """A reply above a quoted plan that changes who goes without a new count ("One of us dropped out", "add one
    person"): the words, else None."""
    start = text.old_mail_start
    return _REPLY_CHANGES.search(text.norm, 0, start) if start is not None else None


def find_people(text: Text, places: list[Span] | None = None, taken: list[Span] | None = None) -> PeopleReading:
    """The traveller count (see the module docstring). ``places``: the place names the request holds (no one's
    name); ``taken``: what other readers used (a number there is a day, a length or an amount, never a count)."""
    headers = text.mail_headers
    if headers:  # "> On Mon, Mar 7, 2022 at 9:14 AM Bill Ortiz wrote:": who wrote the old message travels not for it
        text = text.masked(headers)
    toks = _tokens(text.norm)
    for t in toks:
        t.taken = t.w[:1].isdigit() and any(Span(t.start, t.end).overlaps(x) for x in taken or ())
    reading = _find_people(text, toks, places)
    if reading.value is not None and reading.span is not None and not reading.uncertain:
        c = text.taken_back(reading.span.start)
        later = c and next((t for t in toks if c.after[0] <= t.start < c.after[1] and _number(toks, toks.index(t))[1]), None)
        if later is not None:  # "for 3, sorry, I meant for 4 people": the count read is taken back
            reading.uncertain = True
            reading.note = (f"{text.quote_span(reading.span)!r} is taken back "
                            f"({text.quote(c.after[0] - 1, c.after[1])!r}): how many travel?")
    reply = _reply_change(text)
    if reply is not None and reading.value is not None and not reading.uncertain:
        reading.uncertain = True  # "One of us dropped out, sorry!" above the quoted plan's "Four of us"
        reading.note = f"the reply says {text.quote(reply.start(), reply.end())!r} above the quoted plan: how many travel?"
    if reading.value is not None and reading.spans:
        # "me, my roommate, and her bf. 3.": the count said again by itself is part of the reading
        reading.spans += [sp for n, sp in _set_off_numbers(text, toks) if n == reading.value and not any(
            t.taken for t in toks if t.start == sp.start) and not any(sp.overlaps(x) for x in reading.spans)]
    if reading.value in (None, 1):
        listed = _listed_names(text, toks, places or [])
        if listed is not None:
            return listed
    if reading.value is None and not _unknown_count(text.norm):
        guessed = _guessed_count(text, toks, places or []) or _one_other(text)
        if guessed is not None:
            return guessed
    if reading.value is None and taken is not None and not _unknown_count(text.norm):
        bare = _set_off_count(text, toks)
        if bare is not None:
            return bare
    return reading


#: a form's label for the one traveller, then a name ("traveler J. Kim", "Passenger: Mr. Jones", "Traveller: Dr. A. Singh")
_HON = r"(?i:" + "|".join(HONORIFICS) + r")\.?\s+"
_LABELLED = re.compile(r"\b(?i:" + "|".join(sorted(_T["others"]["labels"], key=len, reverse=True)) + r")"
                       rf"(?:\s*:\s*(?:{_HON})?(?:[A-Z]\.\s*){{0,2}}|\s+(?:{_HON}(?:[A-Z]\.\s*){{0,2}}|(?:[A-Z]\.\s*){{1,2}}))"
                       r"[A-Z][a-z'\-]+\b(?!\s*(?:and\b|&|\+|/|,\s*(?:(?i:" + "|".join(HONORIFICS) + r")\b|[A-Z]\.)))")
#: a booking for one person by role, spoken of as he or she ("Arranging travel for our board chair: … He will not
#: drive himself"): up to three words after "for our/the/my", then a stop
_FOR_ROLE = re.compile(r"\b(?:for|on behalf of)\s+(?:our|the|my)\s+((?:[a-z]+\s+){0,2}[a-z]+)\s*(?=[:;,.(]|\s+who\b)")
_ONE_PRONOUN = re.compile(r"\b(?:he|she|he's|she's|he'll|she'll|he'd|she'd|his|her|him|himself|herself)\b")
_NOT_ONE = re.compile(r"\b(?:we|we're|we'll|us|our|i|i'm|i'll|i'd|me|my|they|they're|them|their|both|each)\b")


def _one_other(text: Text) -> PeopleReading | None:
    """One traveller the writer books for, where nothing else names anyone: a form's label and a name
    ("traveler J. Kim"), or a role spoken of as he or she and no one else ("for our board chair: … He will …")."""
    m = _LABELLED.search(text.raw)
    if m and not re.search(r"\b(?:travell?ers|passengers|guests)\b", text.norm):
        span = Span(m.start(), m.end())
        return PeopleReading(1, span, False, f"{text.quote_span(span)!r}: one traveller named", spans=[span])
    m = _FOR_ROLE.search(text.norm)
    rest = text.norm[m.end():] if m else ""
    if m and _ONE_PRONOUN.search(rest) and not _NOT_ONE.search(text.norm[:m.start()] + " " + rest):
        span = Span(m.start(1), m.end(1))
        return PeopleReading(1, span, True, f"read {text.quote_span(span)!r}, spoken of as he or she, as the one "
                             "traveller (the writer does not go?)", spans=[span])
    return None


#: what joins the names of a list ("me, jake and dev", "me & jo & lee", "me + raj")
_LIST_JOINS = frozenset({",", "and", "&", "+", "n"})


def _name_like(t: _Tok, places: list[Span]) -> bool:
    """A lower-case word no table knows, where a list of people stands: a first name ("jake", "dev"), to confirm."""
    w = t.w
    return bool(re.fullmatch(r"[a-z]{2,10}", w)) and not (
        w in FUNCTION_WORDS or w in NOT_PEOPLE or w in THINGS or w in NOT_COMPANIONS or w in NOT_NAMES or w in PETS
        or w in SPEAKER or w in JOINS or w in POSSESSIVES or w in UNITS or w in GROUPS or w in HONORIFICS
        or w in RELATIONS or _relation(w, True) or any(Span(t.start, t.end).overlaps(p) for p in places))


def _listed_names(text: Text, toks: list[_Tok], places: list[Span]) -> PeopleReading | None:
    """ "its me, jake, tyler, marcus and dev", "jake, tyler and me": the writer in a list of lower-case words no table
    knows: the writer and that many named, to confirm (the words may be no one's names)."""
    toks = [t for k, t in enumerate(toks) if not (t.w == "," and k + 1 < len(toks) and toks[k + 1].w in ("and", "&"))]

    def name(k: int) -> bool:  # a word before "to" is a route's start ("…, chicago to detroit")
        return _name_like(toks[k], places) and not (k + 1 < len(toks) and toks[k + 1].w in ("to", "->", "from"))

    for i, t in enumerate(toks):
        if t.w not in ("me", "i", "myself"):
            continue
        names: list[int] = []
        k = i + 1  # forwards: "me, jake and dev"; the first name may follow with no comma ("me jess and kate")
        while k + 1 < len(toks) and toks[k].w in _LIST_JOINS and name(k + 1):
            names.append(k + 1)
            k += 2
        if not names and k + 2 < len(toks) and name(k) and toks[k + 1].w in _LIST_JOINS:
            j = k
            while j < len(toks) and name(j):
                names.append(j)
                j += 1
                if j + 1 < len(toks) and toks[j].w in _LIST_JOINS and name(j + 1):
                    j += 1
                else:
                    break
            k = j
        k = i - 1  # backwards: "jake, tyler and me"
        while k - 1 >= 0 and toks[k].w in _LIST_JOINS and name(k - 1):
            names.insert(0, k - 1)
            k -= 2
        if len(names) < (1 if text.all_lower else 2) or (len(names) == 1 and toks[i].w == "i"):
            continue
        a, b = min(names + [i]), max(names + [i])
        span = Span(toks[a].start, toks[b].end)
        n = len(names) + 1
        return PeopleReading(n, span, True, f"read {text.quote_span(span)!r} as {n} travellers: are "
                             + ", ".join(repr(toks[j].w) for j in names) + " people's names? (confirm)", spans=[span])
    return None


def _guessed_count(text: Text, toks: list[_Tok], places: list[Span] = ()) -> PeopleReading | None:
    """A number before words for people no table knows, where the travellers are named ("Three dudes, one car",
    "…, two food lovers, $1,100", "for 2 birders"): that many, to confirm; only when nothing else says how many."""
    found = []
    for k in range(len(toks)):
        n, used = _number(toks, k)
        if not used or not 1 <= n <= MAX_BARE:
            continue
        prev = toks[k - 1].w if k else ""
        if k and prev not in _CLAUSE_END and prev not in (",", "for", "(") and toks[k - 1].w not in ("are", "we're"):
            continue
        end = _people_noun(toks, k + used)
        nxt = toks[end].w if end is not None and end < len(toks) else ""
        place_next = end is not None and end < len(toks) and any(p.start == toks[end].start for p in places)
        if end is not None and (not nxt or place_next or nxt in _CLAUSE_END or nxt in (
                ",", ")", "from", "on", "in", "to", "going", "heading", "who", "with", "and", "want", "need")):
            found.append((n, Span(toks[k].start, toks[end - 1].end)))
    if len(found) != 1:
        return None
    n, span = found[0]
    return PeopleReading(n, span, True, f"read {text.quote_span(span)!r} as {n} travellers (confirm)", spans=[span])


#: what may stand on either side of a count written by itself in a terse request ("…, 3/21-3/23, two, 1400")
_SEPARATORS = frozenset(",|;-:/")


def _set_off_count(text: Text, toks: list[_Tok]) -> PeopleReading | None:
    """A small number standing by itself between separators, that no other reader used ("San Fran from San Diego,
    3/21-3/23, two, 1400"): the travellers, to confirm (the only number left in a list of the trip's fields)."""
    found = _set_off_numbers(text, toks)
    if len(found) != 1:
        return None
    n, span = found[0]
    return PeopleReading(n, span, True, f"read the number {text.quote_span(span)!r}, set off by itself, as how many "
                         "travel (confirm)", spans=[span])


def _set_off_numbers(text: Text, toks: list[_Tok]) -> list[tuple[int, Span]]:
    """The small numbers that stand by themselves between separators (see :func:`_set_off_count`)."""
    s = text.norm
    found = []
    for k, t in enumerate(toks):
        n, used = _number(toks, k)
        if not used or used > 1 or not 1 <= n <= 12:
            continue
        head, tail = s[:t.start].rstrip(), s[t.end:].lstrip()
        head = head[:-1].rstrip() if re.search(r"(?:^|[" + re.escape("".join(_SEPARATORS)) + r"]\s*)x$", head) else head
        tail = tail[1:].lstrip() if re.match(r"x(?![a-z])", tail) else tail  # "x2", "2x": that many
        # "… 3/20. 2. 700.": between full stops too (a decimal is one token, never split here)
        if (not head or head[-1] in _SEPARATORS or head[-1] == ".") and (not tail or tail[0] in _SEPARATORS or tail[0] in ".!") and \
                not head.endswith("$"):
            found.append((n, Span(t.start, t.end)))
    return found


_INCLUDING = frozenset({"including", "incl", "inc", "counting"})


def _after_including(toks: list[_Tok], k: int) -> bool:
    """Token ``k`` follows "including", "incl." ("7 girls total incl. me and the bride")."""
    k -= 1
    while k >= 0 and toks[k].w in (".", ","):
        k -= 1
    return k >= 0 and toks[k].w in _INCLUDING


def _clause_before(toks: list[_Tok], k: int, n: int) -> list[_Tok]:
    """Up to ``n`` tokens before token ``k`` in its own clause ("leave Sunday. Me and my wife": not "leave")."""
    before = toks[max(0, k - n):k]
    ends = [x for x, t in enumerate(before) if t.w in _CLAUSE_END]
    return before[ends[-1] + 1:] if ends else before


def _find_people(text: Text, toks: list[_Tok], places: list[Span] | None) -> PeopleReading:
    s = text.norm
    if not toks:
        return _nobody(text)
    greeted = _greeted(toks)
    hosts = _hosts(toks) | greeted
    # "Hi Karen, my wife and I …": the name greeted is whom the request is written to
    phrases = _phrases(toks, _names(text, toks, places or []) - greeted, frozenset(hosts))
    totals = sorted(_taken_back_total(text, toks, _totals(toks, phrases, _has(s, WRITER_STAYS) is not None)),
                    key=lambda t: t[1])
    # "ok with small kids", "doesn't turn away young children": a rule about children, not companions
    left = [p for p in phrases if any(t.w in LEAVE for t in _clause_before(toks, p.start, 3)) or _has(
        " ".join(t.w for t in _clause_before(toks, p.start, 4)), STAY_HOME)]  # "I'm staying home w the kids"
    hosts |= {k for p in left for k in range(p.start, p.end)}  # "leave the kids with my mother": they stay
    counted = [p for p in phrases if p.counts and not (p.total is None and _rule_before(toks, p.start))
               and not all(i.relation == "name" or i.kind == "pet" for i in p.items)  # "Creole, Cajun and French food"
               and p not in left]
    drop = _drops_out(text, toks, counted)
    if drop is not None:
        # "My husband and I … Update: my husband can't come after all, so it's just me": the count after it is the count
        later = [p for p in counted if toks[p.start].start >= drop.end()]
        totals = [t for t in totals if toks[t[1]].start >= drop.end()]
        solo = _SOLO_RX.search(s, drop.end())
        if not later and not totals and solo is None:
            first = counted[0]
            sp = Span(toks[first.start].start, toks[first.end - 1].end)
            return PeopleReading(first.total, sp, True, f"{text.quote(drop.start(), drop.end())!r} after "
                                 f"{text.quote_span(sp)!r}: how many travel?", spans=[sp])
        phrases = [p for p in phrases if toks[p.start].start >= drop.end()]
        counted = later
    # "7 girls total incl. me and the bride": a list after "including" names some of a count before it
    counted = [p for p in counted if not (_after_including(toks, p.start) and any(
        q.end <= p.start and q.total is not None and p.total is not None and q.total >= p.total for q in counted))]
    # "me and my 2 besties (we're 19)": a "we are" beyond a list of fewer people is their age, not their number
    totals = [t for t in totals if not (t[3] == "we are" and t[0] >= MIN_AGE_TOTAL and any(
        p.total is not None and p.total < t[0] for p in counted))]
    # "her kids (there are 3)": how many the kids are, read inside the companion phrase, not everyone
    totals = [t for t in totals if not (t[3] == "we are" and any(p.start < t[1] and t[2] <= p.end for p in counted))]

    def span(a: int, b: int) -> Span:
        return Span(toks[a].start, toks[b - 1].end)

    reading: PeopleReading | None = None
    used: list[tuple[int, int]] = []
    if totals:
        reading = _total_reading(text, toks, totals, counted)
        used = [(t[1], t[2]) for t in totals] + [(p.start, p.end) for p in counted]
    elif counted:
        best = max(counted, key=lambda p: (len([i for i in p.items if i.kind != "pet"]) + p.implied_speaker,
                                           p.total or 0))
        sp = span(best.start, best.end)
        used = [(p.start, p.end) for p in counted]
        if best.total is None:
            reading = PeopleReading(None, sp, True, f"{text.quote_span(sp)!r} does not say how many people")
        else:
            others = {p.total for p in counted if p is not best and p.total is not None and p.total != best.total
                      and not (p.restates and p.total <= best.total)}
            note = None
            if others:
                note = "the request names travellers in more than one way: " + ", ".join(
                    repr(_quote(text, toks, p.start, p.end)) for p in counted)
            unknown = [p for p in counted if p.total is None]
            if unknown and not others:
                note = (f"{_quote(text, toks, unknown[0].start, unknown[0].end)!r} does not say how many, beside "
                        f"{text.quote_span(sp)!r}")
            reading = PeopleReading(best.total, sp, bool(others) or bool(unknown), note)
            stays = _has(s, WRITER_STAYS)
            if stays and any(i.kind == "speaker" and stays.start() <= toks[i.start].start < stays.end() for i in best.items):
                reading.uncertain = True  # "Not going myself - 2 interns": the writer named is the one who stays
                reading.note = f"{text.quote(stays.start(), stays.end())!r} beside {text.quote_span(sp)!r}: how many travel?"
            speaker = best.implied_speaker or best.includes_speaker or any(i.kind == "speaker" for i in best.items)
            plural = _we_beside(text, best, toks)
            if best.implied_speaker and plural and not others and not any(i.kind in ("total", "group") for i in best.items):
                # "we're taking our two kids": the writer's side is "we", of no stated size
                reading.uncertain = True
                reading.note = f"{sp and text.quote_span(sp)!r} with {plural!r}: how many are 'we'?"
            if not speaker and not others and _SINGULAR.search(s) and not any(i.kind == "total" for i in best.items):
                if any(_for_others(text, toks, p) for p in counted if p.total == best.total):
                    reading.note = f"{text.quote_span(sp)!r}: the writer books for them and does not travel"
                else:
                    # "booking for my wife and our son": does the writer travel too?
                    reading.uncertain = True
                    reading.note = f"{text.quote_span(sp)!r} does not say whether the writer travels too"
    else:
        # "trip for my parents, theyre going …": one companion word, spoken of in the third person
        alone = [p for p in phrases if p.total and not any(k in hosts for k in range(p.start, p.end))
                 and _for_others(text, toks, p)]
        if alone:
            best = alone[0]
            # "my boss, who has a fear of flying, and his wife": companions of the same sentence joined by "and"
            group = [best] + [p for p in phrases if p.start > best.end and p.total and text.sentence_of(toks[p.start].start)
                              == text.sentence_of(toks[best.start].start) and toks[p.start - 1].w in ("and", "&", "plus")
                              and not any(k in hosts for k in range(p.start, p.end))]
            sp = span(best.start, group[-1].end)
            used = [(p.start, p.end) for p in group]
            reading = PeopleReading(sum(p.total for p in group), sp, False,
                                    f"{text.quote_span(sp)!r}: the writer books for them and does not travel")
    if reading is None and _unknown_count(s):
        m = _unknown_count(s)
        return PeopleReading(None, None, True, f"the request says {text.quote(m.start(), m.end())!r}: how many travel?")
    if reading is None:
        m = _SOLO_RX.search(s)
        if m:
            solo = PeopleReading(1, Span(m.start(), m.end()), spans=[Span(m.start(), m.end())])
            return _unaccounted(text, toks, solo, phrases, [], hosts)  # "flying solo, my wife might join later"
        return _pronouns(text, toks, hosts)
    if totals:
        used += [(p.start, p.end) for p in phrases]
    used += [(p.start, p.end) for p in phrases if all(i.kind == "pet" for i in p.items if i.kind != "speaker")]
    reading.spans = [span(a, b) for a, b in used]
    unsure = _unknown_count(s)
    if unsure is not None:  # "Total members I will confirm after …": the writer says the count is not known yet
        return PeopleReading(None, reading.span, True, f"the request says {text.quote(unsure.start(), unsure.end())!r}: "
                             "how many travel?", spans=reading.spans)
    solo = next((m for m in _SOLO_RX.finditer(s)
                 if not any(Span(m.start(), m.end()).overlaps(x) or 0 <= x.start - m.end() <= 1 for x in reading.spans)
                 and (m.group(0) != "alone" or re.search(r"\b(?:travel\w*|go|goes|going|fly\w*|coming|trip)\s+(?:(?:back|there|out|up|down|all)\s+)?$",
                                                          s[max(0, m.start() - 16):m.start()]))),
                None)  # "travelling alone" beside companions; not "alone in our room"
    if solo and reading.value is not None and reading.value > 1 and not reading.uncertain and \
            _in_the_past(text, reading.span) and not _in_the_past(text, Span(solo.start(), solo.end())) and \
            not _WE.search(s, *text.clause_of(solo.start())):
        # "My late husband and I always went to Sarasota. I'd like to go back on my own": companions of the past
        return PeopleReading(1, Span(solo.start(), solo.end()), False, f"{text.quote_span(reading.span)!r} is in the "
                             f"past; {text.quote(solo.start(), solo.end())!r} now", spans=reading.spans + [
                                 Span(solo.start(), solo.end())])
    if solo and reading.value is not None and reading.value > 1 and not reading.uncertain:
        reading.uncertain = True  # "travelling alone, well, with my sister"
        reading.note = f"{text.quote(solo.start(), solo.end())!r} beside {text.quote_span(reading.span)!r}: how many travel?"
    guess = next((i for p in phrases for i in p.items if i.guess and any(a <= p.start and p.end <= b for a, b in used)), None)
    if guess is not None and not reading.uncertain:
        reading.uncertain = True  # "two of our VPs": a word no table knows, read as people by where it stands
        reading.note = f"read {_quote(text, toks, guess.start, guess.end)!r} as {guess.n} travellers (confirm)"
    unknown = next((p.unknown for p in phrases if p.unknown and any(a <= p.start and p.end <= b for a, b in used)), None)
    if unknown and not reading.uncertain:
        reading.uncertain = True  # "me, my wife and our bairn": a word the tables do not know, where a companion stands
        reading.note = f"is {unknown!r} someone travelling too? (read {reading.value} from {text.quote_span(reading.span)!r})"
    if totals:
        return reading  # a stated total includes whoever else the request mentions ("a family of 4 … the kids")
    return _unaccounted(text, toks, reading, phrases, used, hosts)


#: words that put companions in the past ("my late husband and I always went", "we broke up", "in 2019")
_PAST = re.compile(r"\b(?:went|used to|was|were|did|had|broke up|passed|passed away|died|divorced|late|ex|former|"
                   r"deceased|last (?:year|time|summer|spring|winter|fall|month)|years ago|in (?:19|20)\d\d|back in)\b")


def _in_the_past(text: Text, span: Span) -> bool:
    """Whether the clause of ``span`` speaks of the past."""
    a, b = text.clause_of(span.start)
    return _PAST.search(text.norm, a, max(b, span.end)) is not None


def _we_beside(text: Text, p: _Phrase, toks: list[_Tok]) -> str | None:
    """ "we" in the clause of a companion phrase that only implies the writer ("we're taking our two kids")."""
    a, b = text.clause_of(toks[p.start].start)
    m = _WE.search(text.norm, a, toks[p.start].start)
    return text.quote(m.start(), m.end()) if m else None


def _rule_before(toks: list[_Tok], k: int) -> bool:
    """ "a place that allows young kids", "ok with small kids", "doesn't turn away young children": the words
    before token ``k`` make what follows a rule about who may stay, not companions."""
    before = [t.w for t in toks[max(0, k - 3):k + 1]]
    return any(w in RULE_VERBS for w in before) or any(
        a in ("ok", "okay", "fine", "good", "friendly", "great", "safe") and b in ("with", "for")
        for a, b in zip(before, before[1:]))


def _stem(word: str) -> str:
    """ "babies" -> "baby", "children" -> "child", "friends" -> "friend": one form for a relation word."""
    for tail, repl in (("ies", "y"), ("ren", ""), ("s", "")):
        if word.endswith(tail) and len(word) > len(tail) + 2:
            return word[: -len(tail)] + repl
    return word


def _no_traveller(toks: list[_Tok], k: int, s: str = "") -> bool:
    """A relation word that names no one travelling: a rule ("allows young children", "kids under 10 welcome"),
    a greeting ("Dear friends"), visitors ("our friends can visit us"), someone who stays or is gone ("my
    sister lives there", "my grandmother passed away"), a word that describes another ("a Girl Scout troop",
    "our friends' house"), the past ("since we were kids"), people left behind ("we'll leave the kids with …")."""
    before = [t.w for t in toks[max(0, k - 3):k]]
    after = " ".join(t.w for t in toks[k + 1:k + 6])
    near = before[:-1] if before[-1:] and (before[-1] in POSSESSIVES or before[-1] in ("a", "an")) else before
    if near[-1:] and near[-1] in ("dear", "hi", "hello", "hey", "no", "without", "not", "were", "as", "was", "am", "i'm", "im"):
        return True  # "Not my parents this time", "Hello my friend,", "I am a student"
    if _has(after, FELL_THROUGH):
        return True  # "Carol's sister was gonna come but she's out"
    if s[toks[k].end:toks[k].end + 1] == "'" or (k + 1 < len(toks) and toks[k + 1].w in MODIFIED):
        return True
    if any(w in LEAVE for w in before) or _has(" ".join(before), STAY_HOME):
        return True  # "leave the kids with", "escape the kids", "away from the kids"
    if any(w in RULE_WORDS for w in before):
        return True  # "a place that accepts children"
    later = " ".join(t.w for t in toks[k + 1:k + 8])
    return _has(after, NOT_TRAVELLING) is not None and not re.search(
        r"\b(?:with us|coming(?!\s+(?:to\s+)?(?:visit|see|by)\b)|too|as well|along)\b", later)


FELL_THROUGH = tuple(_T["fell_through"]["phrases"])
_DROPS_OUT = re.compile(r"\b(?:" + "|".join(re.escape(x) for x in FELL_THROUGH + tuple(_T["fell_through"]["now"]))
                        + r")\b")


def _drops_out(text: Text, toks: list[_Tok], counted: list[_Phrase]) -> re.Match | None:
    """A companion of a phrase counted before it who now does not come ("my husband can't come after all", "she
    cant make it now"): the words, else None."""
    if not counted:
        return None
    first = counted[0]
    named = {t.w for t in toks[first.start:first.end] if t.w.isalpha() and t.w not in POSSESSIVES and t.w not in SPEAKER
             and t.w not in JOINS and t.w not in FUNCTION_WORDS} | {"he", "she", "they"}
    for m in _DROPS_OUT.finditer(text.norm, toks[first.end - 1].end):
        subject = [t.w for t in toks if text.clause_of(m.start())[0] <= t.start < m.start()][-3:]
        if named & set(subject) and not {"other", "another"} & set(subject):  # "the other brother isn't coming"
            return m
    return None
_SAME = {w: g[0] for g in _T["same_person"]["groups"] for w in g}
_MEMBERS = _T["same_person"]["members"]


def _person(rel: str) -> set[str]:
    """The people a relation word names, one word each ("mom" -> {"mother"}, "parents" -> {"mother", "father"})."""
    stem = _stem(rel)
    return set(_MEMBERS.get(rel, ())) | {_SAME.get(rel, _SAME.get(stem, stem))}


def _unaccounted(text: Text, toks: list[_Tok], reading: PeopleReading, phrases: list[_Phrase],
                 used: list[tuple[int, int]], hosts: set[int]) -> PeopleReading:
    """A companion the reading did not count ("kids under 10 with us" beside "my wife and I") makes it uncertain."""
    if reading.uncertain or reading.value is None:
        return reading
    mine = [i for p in phrases for i in p.items if any(a <= p.start and p.end <= b for a, b in used)]
    counted = {w for i in mine if i.relation for w in _person(i.relation)}
    child = any(i.relation and _stem(i.relation) in CHILD_WORDS for i in mine)
    pronoun = any(i.kind == "pronoun" for i in mine)  # "So he and I will go": he is the son named before
    # "my director … She's travelling with one colleague": the one who takes the companions along is named before
    taker = any(p.implied_speaker and not any(i.kind == "speaker" for i in p.items) and any(
        a <= p.start and p.end <= b for a, b in used) and (_has(text.norm[:toks[p.start].start], _SUBJECTS) or any(
            toks[i.start].w in ("his", "her", "their") for i in p.items)) for p in phrases)
    single = 0
    for k, t in enumerate(toks):
        if any(a <= k < b for a, b in used) or k in hosts:
            continue
        prev = toks[k - 1].w if k else ""
        multi = _phrase_at(toks, k, _MULTI_REL)  # "my mother in law" named again: the words together
        rel = " ".join(multi[0]) if multi else _relation(t.w, prev in FILLERS)
        if rel is None or _person(rel) <= counted or (child and _stem(rel) in CHILD_WORDS) or _no_traveller(toks, k, text.norm):
            continue  # "me + 2 friends … my friend hates it": one of those counted
        if (pronoun or taker) and RELATIONS.get(rel) == 1 and single == 0:
            single += 1
            continue
        note = f"{text.quote(t.start, t.end)!r} travel too but are not counted in {text.quote_span(reading.span)!r}"
        return PeopleReading(reading.value, reading.span, True, note, spans=reading.spans)
    return reading


_WE = re.compile(r"\b(?:we|us|we're|we'd|we'll|we've|ourselves)\b")
_SINGULAR = re.compile(r"\b(?:i|me|my|myself|i'm|im|i'd|i'll|i've|mine)\b")
_PLURAL = re.compile(r"\b(?:we|us|our|ours|ourselves|we're|we'd|we'll|we've|they|their|them|each|apiece|"
                     r"per (?:person|head|traveller|traveler)|a head|everyone|everybody|all of us)\b")


def _pronouns(text: Text, toks: list[_Tok], hosts: set[int]) -> PeopleReading:
    """No count and no companion: "I" alone is one traveller, "we" alone stays missing. "I" beside words for
    other people of no stated number ("w my fam", "for Mr. and Mrs. Lee", "my sister") reads as one, to confirm."""
    s = text.norm
    sing, plur = _SINGULAR.search(s), _PLURAL.search(s)
    stays = _has(s, WRITER_STAYS)
    if sing and not plur and stays:  # "Team offsite (I'm organizing, not going): 5 engineers": not the writer
        return PeopleReading(None, None, True, f"the writer does not travel ({text.quote(stays.start(), stays.end())!r}): "
                             "how many do?")
    if sing and not plur:
        said = text.quote(sing.start(), sing.end())
        others = _has(s, UNNUMBERED)
        rel = next((t for k, t in enumerate(toks) if k not in hosts and _relation(t.w, k > 0 and toks[k - 1].w in FILLERS)
                    and not (k and toks[k - 1].w in ("no", "without", "not"))), None)
        joined = _joined_to_writer(toks)
        if others or rel is not None or joined is not None:
            t = joined or rel
            word = text.quote(others.start(), others.end()) if others else text.quote(t.start, t.end)
            return PeopleReading(1, Span(sing.start(), sing.end()), True,
                                 f"read as 1 from {said!r}, but the request also speaks of {word!r}: do they travel?")
        return PeopleReading(1, Span(sing.start(), sing.end()), False, f"the writer alone ({said!r})",
                             spans=[Span(sing.start(), sing.end())])
    we = _WE.search(s)
    if we:
        # "My wife has always dreamed of Broadway … We'll come from Rochester": 'we' beside one companion
        rels = [(k, t) for k, t in enumerate(toks) if k not in hosts and RELATIONS.get(_relation(t.w, True) or (
            t.w[:-2] if t.w.endswith("'s") else ""), 0) == 1 and not (k and toks[k - 1].w in ("no", "without", "not"))]
        if len({_relation(t.w, True) or t.w[:-2] for _, t in rels}) == 1 and not _has(s, UNNUMBERED):
            t = rels[0][1]
            return PeopleReading(2, Span(we.start(), we.end()), True,
                                 f"{text.quote(we.start(), we.end())!r} beside {text.quote(t.start, t.end)!r}: "
                                 "the two of you? (confirm)")
    if plur:
        return PeopleReading(None, None, False, f"the request says {text.quote(plur.start(), plur.end())!r} but not how many")
    return _nobody(text)


def _joined_to_writer(toks: list[_Tok]) -> _Tok | None:
    """ "me and jake", "me + ana", "jess and i": a word the tables do not know, joined to the writer (a name in lower
    case, a relation word they lack)."""
    for k, t in enumerate(toks):
        if t.w not in SPEAKER:
            continue
        for j, step in ((k + 2, 1), (k - 2, -1)):
            if 0 <= j < len(toks) and toks[k + step].w in ("and", "&", "+", "n", "plus", "w/", "with"):
                w = toks[j].w
                if step > 0 and w in POSSESSIVES and j + 1 < len(toks):
                    j, w = j + 1, toks[j + 1].w  # "me and my bairn"
                if w.isalpha() and w not in FUNCTION_WORDS and w not in NOT_COMPANIONS and w not in PETS and \
                        w not in FILLERS and w not in NOT_PEOPLE and w not in SPEAKER and not _relation(w, True):
                    return toks[j]
    return None


def _nobody(text: Text) -> PeopleReading:
    """A request that names no traveller in no person. Asked for a "travel plan" or an "itinerary" (TravelPlanner's
    own phrasing, whose convention is one traveller): one, marked; otherwise the count is missing (GOLD.md: never
    invented)."""
    if _has(text.norm, PLANNER_WORDS):
        return PeopleReading(1, None, True, "the request names no traveller: planning for one traveller, the usual "
                             "reading of a request for a travel plan (confirm)", default=True)
    return PeopleReading(None, None, False, "the request names no traveller: how many travel?")

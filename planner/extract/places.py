"""Which named place is the origin and which the destination, from the words around them.

The cue tables are data: the longest cue that ends just before a mention (within its sentence)
gives its role ("leaving from" -> org, "back to" -> org, "cities in" -> dest). Mentions without a
cue take the remaining role in reading order ("Tulsa -> Nashville", "Dallas to Austin"). A state
right after a city of that state qualifies it ("Charlotte in North Carolina", "Austin, Texas").
Places a cue introduces that the database does not know are reported, not dropped.
"""

from __future__ import annotations

import itertools
import re
from dataclasses import dataclass

from tripsmt.planner.extract.gazetteer import NOT_PLACES, STATE_CODES, Gazetteer, Mention
from tripsmt.planner.extract.lexicon import alternation, table
from tripsmt.planner.extract.numbers import NUMBER, parse_int
from tripsmt.planner.extract.text import Text

_T = table("places")
ORG_CUES = tuple(_T["roles"]["org"])
DEST_CUES = tuple(_T["roles"]["dest"])
#: words before a place that give it no part in the trip ("I grew up in Fresno")
NO_ROLE_CUES = tuple(_T["roles"]["none"])
_STRUCK = frozenset(_T["roles"]["replaced"])
_CUES = sorted([(c.split(), "org") for c in ORG_CUES] + [(c.split(), "dest") for c in DEST_CUES]
               + [(c.split(), "none") for c in NO_ROLE_CUES], key=lambda c: -len(c[0]))
#: the words after a place that put it in a past trip ("Dallas last month", "Miami in 2019", "Phoenix once, ...")
_PAST_AFTER = re.compile(r"\s*(?:last\s+(?:year|month|week|weekend|summer|fall|autumn|winter|spring|time|christmas|"
                         r"thanksgiving|easter|may|june|july|august|september|october|november|december)|"
                         r"in\s+(?:19|20)(?!22)\d\d|(?:a\s+few\s+|two\s+|\d+\s+)?years?\s+ago|a\s+while\s+(?:ago|back)|"
                         r"at\s+christmas|(?:before|once)(?=\s*[,.;!?]|\s*$))\b")
#: the words of a correction that turn a route round ("other way around", "vice versa", "the reverse")
_REVERSAL = re.compile(r"\b(?:other\s+way\s+a?round|vice\s+versa|reverse|backwards|the\s+opposite)\b")
#: "to Seattle and back", "to Providence and come back": a place gone to and come back from
_AND_BACK = re.compile(r"\s*,?\s*(?:and|&|n)\s+(?:come\s+|coming\s+|go\s+|head\s+|drive\s+|fly\s+)?back\b")
#: the words right after a place that give its role ("Dothan is where we live", "Rochester's home")
_AFTER_CUES = sorted([(c, "org") for c in _T["roles"]["org_after"]] + [(c, "dest") for c in _T["roles"]["dest_after"]]
                     + [(c, "home") for c in _T["roles"]["home_after"]] + [(c, "none") for c in _T["roles"]["none_after"]],
                     key=lambda c: -len(c[0]))
#: the words right after a name that say what it is ("Boston based", "Dallas-based", "Atlanta native", "Orlando is
#: off", "Key West instead") stand right after it; the longer sentences ("…, is where we live") may follow a comma
_TIGHT = frozenset(_T["roles"]["home_after"] + _T["roles"]["none_after"] + [
    c for c in _T["roles"]["org_after"] + _T["roles"]["dest_after"] if not c.startswith(("is ", "'s ", "for "))])
_AFTER_CUE_RX = [(re.compile((r"\s*" if c in _TIGHT else r"\s*,?\s*") + re.escape(c).replace(r"\ ", r"\s+")
                             + r"(?![a-z])"), c, role) for c, role in _AFTER_CUES]
#: a business of the writer's in a place is where the trip starts ("I run a bakery in Madison", "owner of a tiny
#: coffee roastery in Asheville", "we have a salon in El Paso"); someone else's ("my sister has a shop in") is not,
#: nor a business the writer only goes to ("I have an appointment at a clinic in Houston")
_BUSINESS = (r"(?:\b(?:i|we|i've|we've|ive|i\s+have|we\s+have|my\s+(?:wife|husband|partner)\s+and\s+i)\s+"
             r"(?:(?:also|still|currently|both|just)\s+)?(?:run|own|have|manage|operate|got|co-own)|\b(?:co-)?owners?\s+of)"
             r"\s+(?:a|an|my|our|the|this|two|three)\s+(?:(?!(?:at|for|to|with|near|by|in|on|of|from)\s)[a-z'&-]+\s+){0,3}?"
             + alternation(_T["business"]["nouns"], boundary=False) + r"\s+in\s*$")
#: the writer's job in a place, opening the sentence or after "I'm a" / "as a" ("rancher in cheyenne, …", "I'm a nurse
#: in Boston", "Retired teacher in Tampa"); someone else's ("a conference for nurses in Boston") is not
_JOB = (r"(?:^[\s!,.]*(?:(?:hi|hey|hello)[\s,!]+)?(?:an?\s+)?|\b(?:i'm|im|i\s+am|as)\s+(?:an?\s+)?)(?:(?!(?:my|our|his|her|their|your|the)\s)[a-z'-]+\s+)?"
        + alternation(_T["business"]["jobs"], boundary=False) + r"\s+(?:here\s+)?in\s*$")
_ORG_PATTERNS = [re.compile(p) for p in [*_T["roles"]["org_patterns"], _BUSINESS, _JOB]]
#: "Myrtle Beach for March 24-28", "Buffalo for 2 days": a place for a time is where the trip goes
_FOR_A_TIME = re.compile(r"^\s+for\s+(?:a\s+|the\s+|about\s+)?(?:\d|(?:one|two|three|four|five|six|seven|a few|a couple|"
                         r"several|long)\b|(?:jan|feb|mar|apr|may|jun|jul|aug|sep|oct|nov|dec)[a-z]*\b|(?:week|weekend|days?|"
                         r"nights?)\b)")
#: the writer introduced by name ("I am Lucia from Florence", "this is dan from boston", "I'm Mei Ling from Seattle"):
#: a name is no verb ("I'm flying from"), nor a word such as "back" or "just"
_NAME = r"(?!(?:back|off|home|here|away|out|just|also|now|currently|still|only|not|so|a|an|the|from|done)\b)[a-z][a-z'-]*"
_NAMED_WRITER = rf"\b(?:i\s+am|i'm|im|this\s+is|my\s+name\s+is|my\s+name's|name's|it's|its)\s+(?!\w+ing\b){_NAME}(?:\s+{_NAME})?"
#: "a couple from Melbourne", "Hello from Melbourne": where people are from (the start only when nothing else is)
_HOME_BEFORE = re.compile(r"(?:\b(?:" + "|".join(re.escape(w).replace(r"\ ", r"\s+") for w in sorted(
    _T["home"]["before"], key=len, reverse=True)) + r")|\d|\)|" + _NAMED_WRITER + r")[\s,!]*$")
#: a date just before "from" ("Still March 19-23 from Philly"): its number is no head count ("4 of us from …")
_DATE_BEFORE = re.compile(r"\b(?:jan|feb|mar|apr|may|jun|jul|aug|sep|sept|oct|nov|dec)[a-z]*\.?\s+\d{1,2}(?:st|nd|rd|th)?"
                          r"(?:\s*(?:-|–|to|through|thru|until|till)\s*\d{1,2}(?:st|nd|rd|th)?)?[\s,]*$|\d{1,2}/\d{1,2}[\s,]*$")
#: who lives where: "I live in", "we're living in" (the start) against "my sister lives in" (the destination)
_WRITER_BEFORE = re.compile(r"\b(?:i|we|i'm|we're|im|me|us|myself|ourselves|i've|we've)\b(?:\s+(?:am|are|have|been|now|currently|"
                            r"still|both|all|actually|also|already)){0,3}\s*$|"
                            r"\b(?:i'm|we're|i\s+am|we\s+are)\s+(?:[a-z'-]+\s+){1,3}$")  # "we are two pensioners living in"
#: what may stand between a place and the correction that takes it back: punctuation, or the place's state
#: ("portland maine? no wait, bangor", "from birmingham al... oh its not in your list? ok from huntsville")
_AFTER_NAME = re.compile(r"[\s,]*(?:" + alternation([k.lower() for k in STATE_CODES] + [v.lower() for v in STATE_CODES.values()])
                         + r")?[\s,?.!-]*")
_MOVED_CUES = frozenset({"moved to", "just move to", "moved in to", "moved into", "relocated to", "relocate to"})
#: the writer who moved, or no one named (a sentence that opens "just moved to …")
_MOVER_BEFORE = re.compile(r"(?:^|[.!?;,:]\s*|\b(?:i|we|i've|we've|ive|weve|i\s+have|we\s+have|(?:me|my\s+\w+)\s+and\s+i|"
                           r"me\s+and\s+my\s+\w+)\s+)(?:(?:just|recently|newly|only|finally|have|had|also|hi|hey)\s+)*$")
_LIVE_CUES = frozenset({"lives in", "live in", "living in", "live near", "lives near", "living near"})
#: words that leave a choice between places open ("haven't decided between Austin and Dallas", "Austin or Dallas")
_UNDECIDED = re.compile(alternation([w for w in _T["undecided"]["words"] if w != "or"]))
#: cue words that may stand before a colon ("Origin: Boston", "From: Austin")
#: a form's label of more words, or one not a cue elsewhere, before a colon (places.toml [labels])
_LABEL = re.compile("(" + alternation(_T["labels"]["org"] + _T["labels"]["dest"]) + r")\s*:\s*$")
_COLON_CUES = frozenset({"from", "to", "origin", "destination", "start", "dest", "leaving", "departing", "going"})
#: words that may stand between a cue and a place ("to beautiful Savannah", "to the city of Boston")
_FILLERS = frozenset({"the", "beautiful", "sunny", "lovely", "downtown", "city", "of", "just", "only", "a", "an"})



@dataclass
class UnknownPlace:
    """A place a cue introduces that is not in the database."""

    role: str  # "org" | "dest"
    surface: str
    start: int
    end: int
    suggestions: list[str]


def _cue(text: Text, mention: Mention) -> tuple[str | None, str | None]:
    """The role and cue words just before a mention (within its sentence), or else just after it."""
    s0, s1 = text.sentence_of(mention.start)
    head = text.norm[s0:mention.start]
    if re.search(r"(?:->|=>|>)\s*$", head):
        return "dest", "->"
    tail = text.norm[mention.end:s1]
    if text.in_past_trip(mention.start):  # "Last yr we blew 4 grand in Vegas. This time …"
        return "none", "a past trip"
    if _PAST_AFTER.match(tail) and not re.search(r"\b(?:moved|relocated)\s+(?:in\s*)?to\s*$", head):
        # "Flew to Dallas last month", "Took the kids to Chicago last summer": a past trip (not "moved to X last fall")
        return "none", "a past trip"
    home = None
    for rx, cue, role in _AFTER_CUE_RX:
        if rx.match(tail) or (cue.startswith("'") and tail.startswith(cue)):
            if role == "home":  # "Atlanta native", "a Houston family": where they are from, unless a cue says more
                home = ("home", "… " + cue)
                break
            return role, cue
    if home is not None:
        role, cue = _cue_before(text, mention, head, tail, s0, s1)
        return (role, cue) if role is not None else home
    return _cue_before(text, mention, head, tail, s0, s1)


def _cue_before(text: Text, mention: Mention, head: str, tail: str, s0: int, s1: int) -> tuple[str | None, str | None]:
    # a label asked and answered ("from? grand forks. to? minneapolis."): the question mark ends a sentence
    asked = re.search(r"\b([a-z]+)\s*\?+\s*$", text.norm[max(0, s0 - 16):mention.start])
    if asked and asked.group(1) in _COLON_CUES:
        return ("org" if asked.group(1) in ("from", "origin", "start", "leaving", "departing") else "dest"), asked.group(1) + "?"
    # a cue ends where punctuation parts it from the name ("$1,900 all in, Salt Lake City"), save "From: Austin"
    stop = re.search(r"[,;.!?()]\s*$|:\s*$", head)
    if stop is not None:
        if stop.group(0).startswith(":"):
            word = re.search(r"([a-z]+)\s*:\s*$", head)
            if word and word.group(1) in _COLON_CUES:
                return ("org" if word.group(1) in ("from", "origin", "start", "leaving", "departing") else "dest"), word.group(1)
            label = _LABEL.search(head)  # "Source: Newark", "starting point: Boise", "Destination city: Houston"
            if label:
                return ("org" if label.group(1) in _T["labels"]["org"] else "dest"), label.group(1)
        return (("dest", "for …") if _FOR_A_TIME.match(tail) else (None, None))
    for rx in _ORG_PATTERNS:
        hit = rx.search(head)
        if hit:
            return "org", text.norm[s0 + hit.start():s0 + hit.end()].strip()
    # "starting our journey in Washington": the trip's own name is no part of the cue
    head = re.sub(r"\b(?:our|my|the|this)\s+(?:journey|trip|travels?|adventure|vacation|holiday|tour|itinerary)\b", " ", head)
    words = re.findall(r"[a-z0-9']+", head)
    # fillers may sit between the cue and the name ("to the city of Boston")
    for skip in range(4):
        if skip and not all(w in _FILLERS for w in words[len(words) - skip:]):
            break
        tail = words[: len(words) - skip] if skip else words
        for cue, role in _CUES:
            if tail[-len(cue):] == cue:
                return _who(head, role, " ".join(cue), len(cue) + skip)
    if _FOR_A_TIME.match(text.norm[mention.end:s1]):
        return "dest", "for …"
    if re.match(r"\s+trip\b", text.norm[mention.end:s1]):
        return "dest", "… trip"  # "a motown trip from cleveland"
    return None, None


def _who(head: str, role: str, cue: str, n: int) -> tuple[str, str]:
    """The role a cue gives, read with who it is about: "a couple from Melbourne" is where they are from
    ("home"), "my sister lives in Denver" is where the trip goes, "we live in Tampa" where it starts."""
    before = re.sub(r"(?:[a-z0-9']+\W*){%d}$" % n, "", head) if n else head
    if cue == "from" and _HOME_BEFORE.search(before) and not _DATE_BEFORE.search(before):
        return "home", "… from"
    if cue in _MOVED_CUES:  # "we just moved to Denver" is where they are; "my cousin moved to Houston" says nothing
        return (role, cue) if _MOVER_BEFORE.search(before) else (None, cue)
    if cue in _LIVE_CUES:
        if _WRITER_BEFORE.search(before):
            return "org", cue
        # someone else's home: where the trip goes ("my sister lives in Denver"), unless it is the travellers'
        # ("my parents live in Tucson, they want to go to San Diego"): no role, the reading order settles it
        return (None, cue) if cue.startswith(("lives", "living")) or re.search(r"[a-z]", before[-25:]) else (role, cue)
    return role, cue


def drop_qualifiers(text: Text, mentions: list[Mention]) -> list[Mention]:
    """Remove states that only say where a city is ("Charlotte in North Carolina", "Austin, TX")."""
    out: list[Mention] = []
    for m in mentions:
        prev = out[-1] if out else None
        if prev is not None and "state" in m.kinds and m.kind != "city" and prev.of_kind("city") is not None:
            gap = text.norm[prev.end:m.start]
            if re.fullmatch(r"\s*(?:,|in|in the state of|,\s*in)?\s*", gap) and prev.kind != "state":
                state = m.of_kind("state").name
                city = prev.of_kind("city")
                # a state name that is followed by "cities"/"state" is a destination, not a qualifier
                after = text.norm[m.end:m.end + 12]
                if not re.match(r"\s*(?:cities|city|state)\b", after) and not re.search(r"\bcities in\s*$", text.norm[:m.start]):
                    prev.qualifier = state
                    if city.state == state:
                        prev.kind = "city"
                    continue
        out.append(m)
    return out


def drop_taken_back(text: Text, mentions: list[Mention]) -> list[Mention]:
    """ "Knoxville to Chattanooga? no wait, Knoxville to Nashville": a place a self-correction takes back
    is dropped when the words after it name a place in the same role ("a week in Ohio... oh wait, that's
    where we live. Let's make it Michigan")."""
    out = []
    for m in mentions:
        c = text.taken_back(m.start)
        if c is not None and m.role in ("org", "dest") and any(
                x.role == m.role and c.after[0] <= x.start for x in mentions):
            continue
        out.append(m)
    return out


def drop_quoted(text: Text, mentions: list[Mention]) -> list[Mention]:
    """ "Go to Tampa instead of Fort Lauderdale" above the quoted "> Charlotte to Fort Lauderdale": a place in quoted old
    mail gives way to the new message, when that gives its part to another place or refuses it."""
    fresh = [m for m in mentions if not text.in_quote(m.start)]
    if len(fresh) == len(mentions):
        return mentions
    roles = {m.role for m in fresh if m.role in ("org", "dest") and not m.undecided}
    refused = {m.name for m in fresh if m.role == "none"}
    return [m for m in mentions if not text.in_quote(m.start) or (m.role not in roles and m.name not in refused)]


def force_kinds(text: Text, mentions: list[Mention]) -> None:
    """ "Washington state", "the state of New York", "New York City" fix the kind of a name."""
    for m in mentions:
        if m.kind is not None:
            continue
        after = text.norm[m.end:m.end + 8]
        before = text.norm[max(0, m.start - 14):m.start]
        if "state" in m.kinds and (re.match(r"\s+state\b", after) or re.search(r"\bstate of\s*$", before)):
            m.kind = "state"
        elif "city" in m.kinds and re.match(r"\s+city\b", after):
            m.kind = "city"


def _seen_from_where_they_sleep(text: Text, mentions: list[Mention]) -> None:
    """ "I want to see Niagara Falls but I sleep in Buffalo": the place they sleep in is where the trip goes; one they
    only see from there, in the same sentence and joined to it by "but", is no place of the trip."""
    for m in mentions:
        if m.role not in (None, "dest") or not _SLEEP_IN.search(text.norm[max(0, m.start - 30):m.start]):
            continue
        m.role = "dest"
        s0, s1 = text.sentence_of(m.start)
        for o in mentions:
            if o is m or o.role != "dest" or not s0 <= o.start < s1 or o.name == m.name:  # a route's start stays
                continue
            a, b = (o.end, m.start) if o.start < m.start else (m.end, o.start)
            if re.search(r"\bbut\b", text.norm[a:b]):
                o.role, o.cue = "none", "seen from where they sleep"


def _struck_and_replaced(text: Text, mentions: list[Mention]) -> None:
    """ "Plan: Michigan, from Chicago. Scratch Michigan, do Wisconsin": the place named next in the sentence that strikes
    one takes the part the struck place had where it was first given; the rest of the route stays."""
    for k, m in enumerate(mentions):
        if m.role != "none" or m.cue not in _STRUCK:
            continue
        said = next((e for e in mentions[:k] if e.name == m.name and e.role in ("org", "dest")), None)
        s1 = text.sentence_of(m.start)[1]
        new = next((n for n in mentions[k + 1:] if n.start < s1 and n.name != m.name), None)
        if said is None or new is None or new.role not in (None, said.role):
            continue
        new.role, new.cue = said.role, "instead of a struck place"
        for e in mentions[:k]:
            if e.name == m.name:
                e.role, e.cue = "none", "taken back"


def assign_roles(text: Text, mentions: list[Mention]) -> None:
    """Set ``role`` and ``cue`` on each mention."""
    for m in mentions:
        m.role, m.cue = _cue(text, m)
        on = _THEN_ON.match(text.norm, m.end)
        if (m.role == "dest" and on and _ARRIVED_IN.search(text.norm[max(0, m.start - 24):m.start])
                and any(on.end() <= o.start <= on.end() + 4 for o in mentions)):  # a place gone on to, not "the hotel"
            m.role, m.cue, m.guess = "org", "arrive in … then on to", True  # "we arrive in New York and we go to Boston"
        if m.role == "none":
            m.role, m.cue = "none", m.cue
        # "visiting New York" vs "leaving New York": a state after "cities"/"city" is a destination
        if m.role is None and re.match(r"\s*(?:cities|city)\b", text.norm[m.end:m.end + 8]) and "state" in m.kinds:
            m.role, m.cue = "dest", "… cities"
    _seen_from_where_they_sleep(text, mentions)
    _struck_and_replaced(text, mentions)
    # "denver to austin no wait dallas": the place a correction gives takes the role of the one it takes back
    for c in text.corrections:
        said = [m for m in mentions if c.before[0] <= m.start < c.before[1] and m.role in ("org", "dest", None)]
        # a place the correction itself refuses ("actually, scratch Denver, do Austin") gives no new route
        later = [m for m in mentions if c.after[0] <= m.start < c.after[1] and not (m.role == "none" and m.cue in _STRUCK)]
        if _REVERSAL.search(text.norm[c.before[1]:c.after[0]]):
            # "Denver to Austin, wait, other way around": the route turned round, or given again after the words
            if not later and len(said) == 2 and {said[0].role, said[1].role} in ({None, "dest"}, {None, "org"}):
                said[0].role, said[1].role = "org", "dest"  # the route as written, before it is turned
            for m in said:
                if later:
                    m.role, m.cue = "none", "taken back"
                elif m.role in ("org", "dest"):
                    m.role, m.cue = ("dest" if m.role == "org" else "org"), "turned round"
            continue
        pointed = [m for m in later if re.search(r"\bthere\s+instead\b", text.norm[m.end:c.after[1]])]
        if pointed and any(m.role in ("dest", None) for m in said):
            # "Greensboro to Asheville. Wait, her sister lives in Wilmington, so let's go there instead"
            pointed[-1].role, pointed[-1].cue = "dest", "there instead"
            for m in said:  # the destination said before is taken back (the first place, uncued, stays the start)
                if m.role == "dest" or (m.role is None and m is not said[0]):
                    m.role, m.cue = "none", "taken back"
            continue
        if len(said) >= 2 and len(later) >= 2:
            # "Columbus to Indy... or actually Cincinnati to Indy": a whole route given again takes back the first
            for m in said:
                m.role, m.cue = "none", "taken back"
            continue
        new = later[0] if later else None
        # only the place said just before the correction is taken back ("to Aspen? I mean Gunnison": not Denver);
        # the one said after it takes its part ("from Tampa, no, Sarasota, to Atlanta", "Vegas? Kidding. Reno")
        if said and new is not None and _AFTER_NAME.fullmatch(text.norm[said[-1].end:c.before[1]]) and (
                new.role is None or new.role == said[-1].role):
            if new.role is None and said[-1].role is not None:
                new.role, new.cue = said[-1].role, "correction"
            said[-1].role, said[-1].cue = "none", "taken back"
    # "heading lansing to detroit": a place a loose cue leads to, followed by "to <place>", is the origin
    for a, b in itertools.pairwise(mentions):
        if a.role == "dest" and a.cue in ("heading", "going", "go", "travelling", "traveling", "headed") and \
                re.fullmatch(r"\s*,?\s*(?:->|=>|>|to)\s*", text.norm[a.end:b.start]) and b.role in (None, "dest"):
            a.role, a.cue = "org", "… to"
    mark_undecided(text, mentions)
    # "chi-nyc", "Boston-Denver": two places a dash joins are the route, from the first to the second
    for a, b in itertools.pairwise(mentions):
        if a.role is None and b.role in (None, "dest") and "city" in a.kinds and re.fullmatch(r"\s*-+\s*", text.norm[a.end:b.start]):
            a.role, a.cue = "org", "… -"
            b.role, b.cue = "dest", "- …"
    # "Tulsa -> Nashville", "Dallas to Austin": an uncued place followed by "to <place>" is the origin,
    # and so is one followed by "to" and a name the database lacks ("vegas to salt lake")
    for k, a in enumerate(mentions):
        if a.role is not None or "city" not in a.kinds:
            continue
        b = mentions[k + 1] if k + 1 < len(mentions) else None
        gap = text.norm[a.end:b.start] if b is not None else ""
        if (b is not None and re.fullmatch(r"\s*,?\s*(?:->|=>|>|to|2)\s*", gap)) or re.match(
                r"\s*,?\s*(?:->|=>|>|to)\s+[a-z]", text.norm[a.end:a.end + 12]) and not any(
                    m.role == "org" for m in mentions):
            a.role, a.cue = "org", "… to"
    # "visit Austin and Dallas": a place joined to a destination by "and" is a destination too
    for a, b in itertools.pairwise(mentions):
        if b.role is None and a.role == "dest" and re.fullmatch(r"\s*(?:,|and|, and|&)\s*", text.norm[a.end:b.start]):
            b.role, b.cue = "dest", "and"
    # "a stretch in Portland … go up to Seattle and back": the place gone to and back is where the trip goes, the one
    # they are in before it where it starts (to confirm)
    if not any(m.role == "org" for m in mentions):
        back = [m for m in mentions if m.role == "dest" and _AND_BACK.match(text.norm[m.end:])]
        there = [m for m in mentions if m.role == "dest" and m.cue == "in" and "city" in m.kinds and m.kind != "state"]
        if len(back) == 1 and len(there) == 1 and there[0].start < back[0].start and there[0].name != back[0].name:
            there[0].role, there[0].cue, there[0].guess = "org", "in … (… and back)", True
    has_org = any(m.role == "org" and not m.undecided for m in mentions)
    has_dest = any(m.role == "dest" and not m.undecided for m in mentions)
    for m in mentions:
        if m.role is not None or m.undecided:
            continue
        if has_dest and not has_org and "city" in m.kinds and m.kind != "state" and sum(
                1 for x in mentions if x.role is None and x.name not in {d.name for d in mentions if d.role == "dest"}) == 1:
            # the one city left once the destination is found is where the trip starts (to confirm)
            m.role, m.cue, has_org = "org", "the other place named", True
            m.guess = True
            continue
        if not has_org and "city" in m.kinds and m.kind != "state" and any(
            d.role == "dest" and d.start > m.start for d in mentions
        ):
            m.role, m.cue, has_org = "org", "first place named", True
        elif not has_dest:
            m.role, m.cue, has_dest = "dest", "place named", True
        elif not has_org and "city" in m.kinds:
            m.role, m.cue, has_org = "org", "first place named", True
    _struck_and_replaced(text, mentions)  # again, for a place struck that had its part only by position


#: where the travellers sleep (places.toml [sleep])
_SLEEP_IN = re.compile(alternation(_T["sleep"]["cues"]) + r"\s+(?:the\s+)?$")
#: arriving in a place, then going on to another: the start, to confirm (places.toml [arrival])
_ARRIVED_IN = re.compile(alternation(_T["arrival"]["cues"]) + r"\s+(?:the\s+)?$")
_THEN_ON = re.compile(r"[\s,;]*" + alternation(_T["arrival"]["then_on"]))
#: the words between a stated start and a place that hedge it as the destination ("from Orlando, maybe Savannah?")
_HEDGE = re.compile(r"[\s,.\u2026-]*(?:maybe|perhaps|possibly|probably)\s+(?:to\s+)?")


def mark_undecided(text: Text, mentions: list[Mention]) -> None:
    """Places the request has not chosen between: "haven't decided between Los Angeles and San Diego",
    "whether we'll leave from Portland or from Eugene", "Austin or Dallas?" (asked, never picked)."""
    for a, b in itertools.pairwise(mentions):
        gap = text.norm[a.end:b.start]
        s0 = text.sentence_of(a.start)[0]
        head = text.norm[s0:a.start]
        between = re.search(r"\bbetween\s+(?:the\s+)?$", head) and re.fullmatch(r"\s*(?:the\s+)?\S*\s*(?:and|or)\s+(?:the\s+)?", gap)
        if a.role == "org" and b.role in (None, "dest") and _HEDGE.fullmatch(gap):
            # "from Orlando, maybe Savannah?": the destination is hedged (to confirm), the start stays
            b.role, b.cue, b.guess = "dest", b.cue or "maybe", True
            continue
        choice = re.fullmatch(r"\s*,?\s*(?:or|vs\.?|versus|maybe|perhaps|possibly)\b(?!\s+rather)[^.;!?,]{0,40}", gap)
        if (between and _UNDECIDED.search(head)) or (choice and text.taken_back(a.start) is None):
            a.undecided = b.undecided = True
    # "Nashville, Knoxville or Chattanooga", "Reno/Sacramento/San Francisco": a list that ends in a choice is one
    for a, b in reversed(list(itertools.pairwise(mentions))):
        if a.role != "org" and (b.undecided or re.fullmatch(r"\s*/\s*", text.norm[a.end:b.start]) and a.role == b.role is None) and \
                re.fullmatch(r"\s*[,/]\s*", text.norm[a.end:b.start]):
            a.undecided = b.undecided = True
    # "Denver or Boulder" when the database has no Boulder: still a choice not made
    for m in mentions:
        other = re.match(r"\s*,?\s*(?:or|vs\.?|versus)\s+([A-Z][a-z'.-]+)", text.raw[m.end:])
        if other and not m.undecided and text.taken_back(m.start) is None and other.group(1) not in (
                "So", "Something", "Somewhere", "Anywhere", "Whatever", "Whichever", "Maybe", "Not", "Two", "Three"):
            m.undecided = True


_NAME_WORD = r"(?:[A-Z][a-zA-Z'.-]+|St\.?|Ft\.?|Mt\.?)"
_STOP = NOT_PLACES | frozenset(
    ["the", "a", "an", "my", "our", "me", "us", "you", "your", "here", "there", "home", "it", "this", "that", "them", "him", "her", "his", "their", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "next", "mid", "early", "late", "around", "about", "approx", "budget",
     # a short weekday in a place's slot is the day ("leaving Sat 5 March")
     "mon", "tue", "tues", "wed", "weds", "thu", "thur", "thurs", "fri", "sat", "sun"]
)


def unknown_places(text: Text, mentions: list[Mention], gazetteer: Gazetteer, roles: set[str]) -> list[UnknownPlace]:
    """Names in a place's slot that are not in the database ("from Boston" on the demo database).

    A slot is "from X to <known place>" / "<known place> to X" in any text, and in text that is
    not all lower case also a capitalised name after an org or dest cue ("leaving Boston").
    """
    taken = [(m.start, m.end) for m in mentions]
    out: list[UnknownPlace] = []
    word = r"[a-z][a-z'.-]+" if text.all_lower else _NAME_WORD
    name = rf"{word}(?:\s+{word}){{0,2}}" if not text.all_lower else rf"{word}(?:\s+{word})?"
    src = text.norm if text.all_lower else text.raw

    def add(role: str, start: int, surface: str) -> None:
        surface = surface.rstrip(".'")
        words = surface.lower().split()
        while words and words[-1] in _STOP:
            words.pop()
        if not words or words[0].strip(".") in _STOP or len(words[0]) < 3:
            return
        surface = " ".join(surface.split()[: len(words)])
        end = start + len(surface)
        if any(a <= start < b for a, b in taken) or any(u.start == start for u in out):
            return
        out.append(UnknownPlace(role, surface, start, end, gazetteer.suggest(surface, "city" if role == "org" else None)))

    for m in mentions:
        if "org" in roles:  # "from X to Denver"
            head = text.norm[max(0, m.start - 60):m.start]
            hit = re.search(rf"\bfrom\s+(?P<x>{name if text.all_lower else '.+?'})\s*(?:,\s*)?(?:to|->|>)\s*$", head)
            if hit:
                pos = max(0, m.start - 60) + hit.start("x")
                cand = re.match(name, src[pos:])
                if cand:
                    add("org", pos, cand.group(0))
        if "dest" in roles and m.role == "org":  # "Chicago to X", "from Chicago to X"
            tail = re.match(r"\s*(?:,\s*)?(?:to|->|>)\s+", text.norm[m.end:])
            if tail:
                pos = m.end + tail.end()
                cand = re.match(name, src[pos:])
                if cand:
                    add("dest", pos, cand.group(0))
    if not text.all_lower:
        cue_words = {"org": ("from", "leaving", "departing from", "departing", "starting in", "starting from", "out of",
                             "origin", "start"),
                     "dest": ("to", "visit", "visiting", "destination", "heading to", "explore", "end in")}
        for role in roles:
            alts = "|".join(sorted((re.escape(c) for c in cue_words[role]), key=len, reverse=True))
            for m in re.finditer(rf"\b(?:{alts})\s+", text.norm):
                cand = re.match(rf"{_NAME_WORD}(?:\s+{_NAME_WORD}){{0,2}}", text.raw[m.end():])
                if cand and not re.fullmatch(r"[A-Z]", cand.group(0)):
                    add(role, m.end(), cand.group(0))
    out.sort(key=lambda u: u.start)
    return out


# ---------------------------------------------------------------- number of cities
_COUNT = re.compile(
    rf"\b(?P<n>{NUMBER}|a single|a solitary|just one|only one)\s+(?:(?:different|distinct|unique|separate|other|more|"
    rf"major|big|new)\s+)?(?:cities|city|destinations|stops|stations|towns)\b"
)
#: "three Texas cities", "two Colorado cities": a number, a state (one or two words), "cities"
_COUNT_STATE = re.compile(rf"\b(?P<n>{NUMBER})\s+(?P<s>[a-z]+(?:\s+[a-z]+)?)\s+cities\b")
_VAGUE = re.compile(r"\b(?:multiple|several|a few|some|many|various)\s+(?:different\s+)?cities\b|"
                    rf"\b(?:more than|at least|over|no fewer than|not just)\s+(?:{NUMBER})\s+(?:cities|city|places|stops)\b")


@dataclass
class CityCount:
    value: int | None
    start: int
    end: int
    uncertain: bool = False
    note: str | None = None


def find_city_count(text: Text, gazetteer: Gazetteer) -> CityCount | None:
    found: list[CityCount] = []
    vague = _VAGUE.search(text.norm)
    if vague and re.match(r"(?:more than|at least|over|no fewer than|not just)", vague.group(0)):
        return CityCount(None, vague.start(), vague.end(), True, f"{text.quote(vague.start(), vague.end())!r} does not say how many")
    for m in _COUNT.finditer(text.norm):
        word = m.group("n")
        n = 1 if word in ("a single", "a solitary", "just one", "only one") else parse_int(word)
        if n and 0 < n <= 10:
            found.append(CityCount(n, m.start(), m.end()))
    for m in _COUNT_STATE.finditer(text.norm):
        if any(c.start <= m.start() < c.end for c in found):
            continue
        if any(p.kind == "state" for p in gazetteer.lookup(m.group("s"))):
            n = parse_int(m.group("n"))
            if n and 0 < n <= 10:
                found.append(CityCount(n, m.start(), m.end()))
    if not found:
        m = _VAGUE.search(text.norm)
        if m:
            return CityCount(None, m.start(), m.end(), True, f"{text.quote(m.start(), m.end())!r} does not say how many")
        return None
    values = {c.value for c in found}
    first = min(found, key=lambda c: c.start)
    if len(values) > 1:
        shown = ", ".join(repr(text.quote(c.start, c.end)) for c in found)
        return CityCount(first.value, first.start, first.end, True, f"the request gives different counts: {shown}")
    return first

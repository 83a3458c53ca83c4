"""Why no plan exists, in plain sentences grounded in the data.

:func:`explain` turns an unsat core (the encoder's labels) into a few :class:`Reason` objects, one
per topic: the legs that nothing connects (with what exists and which rule rules it out), the
places to stay that miss a wish, the cuisines and attraction categories nowhere to be found, and
the budget against the cheapest trip that keeps every other wish (computed with the solver).
Every number in a sentence comes from the database or the solver. A long core (one
``room_type[City]`` per candidate city of a state) becomes one summarising sentence.
"""

from __future__ import annotations

from collections import Counter, defaultdict
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any

from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.repair import groups as G
from tripsmt.planner.repair.relax import Relaxable
from tripsmt.planner.spec import ROOM_TYPE_ADMITS, TripSpec

#: more cities than this in one topic are summarised
LIST_AT_MOST = 3
#: listing length for connections
CONNECTIONS_LISTED = 5


@dataclass
class Reason:
    """One sentence, the core labels it explains, and the facts behind it."""

    topic: str  # "transport", "accommodation", "restaurants", "cuisine", "attractions", "category", "budget", "other"
    labels: tuple[str, ...]
    text: str
    facts: dict[str, Any] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        return {"topic": self.topic, "labels": list(self.labels), "text": self.text}

    def __str__(self) -> str:
        return self.text


def money(x: float) -> str:
    return f"${x:,.0f}" if float(x).is_integer() else f"${x:,.2f}"


def plural(n: int, word: str, many: str | None = None) -> str:
    return f"{n} {word if n == 1 else (many or word + 's')}"


def listing(xs: Iterable[str], conj: str = "and") -> str:
    xs = list(xs)
    if len(xs) <= 1:
        return "".join(xs)
    return ", ".join(xs[:-1]) + f" {conj} " + xs[-1]


def article(word: str) -> str:
    return ("an " if word[:1].lower() in "aeiou" else "a ") + word


OTHER_WISHES = "nothing that fits the other wishes"
ROOM_NAMES = {"Entire home/apt": "entire home", "Private room": "private room", "Shared room": "shared room"}


# ---------------------------------------------------------------------------------- entry point
def explain(spec: TripSpec, core: Iterable[str], db: TravelDB, *, relaxable: Relaxable | None = None,
            encoder_reasons: dict[str, str] | None = None) -> list[Reason]:
    """The core's labels as reasons, most specific first."""
    core = list(core)
    labels = set(core)
    out: list[Reason] = []
    done: set[str] = set()
    absorbed: set[str] = set()  # labels whose only part in the conflict is their cost
    ctx = _Context(spec, db, labels)

    legs = sorted((c for c in core if c.startswith("transport[leg ")), key=_leg_no)
    if legs or labels & {"transportation_rule", "flight_rule", "airlines", "transport_conflict"}:
        r = _transport(ctx, legs)
        if r is not None:
            out.append(r)
            done |= set(r.labels)
        if "budget" in labels:  # the legs that are possible count only through their cost
            absorbed |= {x for x in legs if x not in done}

    stay = [c for c in core if c.split("[")[0] in ("accommodation", "room_type", "house_rule", "minimum_nights")]
    if stay:
        found = _accommodation(ctx, stay)
        out += found
        done |= {x for r in found for x in r.labels}
        if "budget" in labels:  # places to stay that exist count only through their cost
            absorbed |= {x for x in stay if x not in done}

    for c in core:
        if c.startswith("cuisine["):
            out.append(_cuisine(ctx, c[len("cuisine["):-1]))
            done.add(c)
        elif c.startswith("attraction_category["):
            out.append(_category(ctx, c[len("attraction_category["):-1]))
            done.add(c)
    few = [c for c in core if c.startswith(("restaurants[", "attractions[")) and _scarce(ctx, c)]
    if few:
        out += _too_few(ctx, few)
        done |= set(few)
    if "budget" in labels:  # a city with places enough is in the core for what its meals cost
        absorbed |= {c for c in core if c.startswith(("restaurants[", "attractions[")) and c not in few}

    if "budget" in labels:
        r = _budget(ctx, core, relaxable)
        r.labels = r.labels + tuple(c for c in core if c in absorbed)
        out.append(r)
        done |= set(r.labels)

    structural = {"destination_cities", "departure_dates"}
    rest = [c for c in core if c not in done and c not in structural]
    for c in rest:
        text = (encoder_reasons or {}).get(c, c)
        out.append(Reason("other", (c,), text[:1].upper() + text[1:]))
    if not out:  # only structure in the core: say what the encoder says
        for c in core:
            text = (encoder_reasons or {}).get(c, c)
            out.append(Reason("other", (c,), text[:1].upper() + text[1:]))
    for r in out:
        extra = tuple(c for c in core if c in structural and c not in r.labels)
        if extra:  # the structure every reason rests on (the trip's cities and days)
            r.labels = r.labels + extra
    return out


def _leg_no(label: str) -> int:
    return int(label[len("transport[leg "):-1])


class _Context:
    def __init__(self, spec: TripSpec, db: TravelDB, labels: set[str]):
        self.spec = spec
        self.db = db
        self.labels = labels
        self.k = spec.visiting_city_number
        fixed = spec.destination_cities
        if fixed is not None:
            self.cities = list(dict.fromkeys(fixed))
        else:
            self.cities = [c for c in db.cities_in_state(spec.dest) if c != spec.org]
        lc = spec.local_constraint
        self.no_flight = "transportation_rule" in labels and lc.transportation == "no flight"
        self.no_drive = "transportation_rule" in labels and lc.transportation == "no self-driving"
        self.flights_only = "transportation_rule" in labels and lc.transportation == "flight"
        self.nonstop = "flight_rule" in labels and lc.flight_rule == "non-stop"
        self.airlines = set(lc.airlines or []) if "airlines" in labels else set()

    @property
    def where(self) -> str:
        if isinstance(self.spec.dest, list) or self.k == 1:
            return listing(self.cities)
        return f"the cities of {self.spec.dest}"

    def nights_in(self) -> int:
        return self.spec.days - self.k if self.k == 1 else 1


# ---------------------------------------------------------------------------------- transport
def _rule_words(ctx: _Context) -> list[str]:
    words = []
    if ctx.no_flight:
        words.append("'no flight'")
    if ctx.no_drive:
        words.append("'no self-driving'")
    if ctx.flights_only:
        words.append("'flights only'")
    if ctx.nonstop:
        words.append("'non-stop only'")
    if ctx.airlines:
        words.append("'only " + listing(sorted(ctx.airlines), "or") + "'")
    return words


def _flight_ok(ctx: _Context, f) -> bool:
    if ctx.no_flight:
        return False
    if ctx.nonstop and f.nonstop is not True:
        return False
    return not (ctx.airlines and f.airline not in ctx.airlines)


def _leg_sentence(ctx: _Context, a: str, b: str, dates: list[str]) -> tuple[str, dict]:
    """What connects a to b on the leg's possible dates, and what the rules leave of it."""
    db = ctx.db
    flights = [f for d in dates for f in db.flights(a, b, d)]
    drive = db.drive(a, b)
    when = f"on {dates[0]}" if len(dates) == 1 else f"between {dates[0]} and {dates[-1]}"
    facts = {"from": a, "to": b, "dates": dates, "flights": len(flights), "drive_km": drive.distance_km if drive else None}
    if not flights:
        flight_part = f"no flight goes from {a} to {b} {when}"
    elif any(_flight_ok(ctx, f) for f in flights):
        flight_part = ""
    elif ctx.no_flight:
        them = "it" if len(flights) == 1 else "them"
        flight_part = f"{plural(len(flights), 'flight')} from {a} to {b} {when}, but 'no flight' rules {them} out"
    else:
        why = []
        if ctx.nonstop and not any(f.nonstop for f in flights):
            why.append("non-stop")
        if ctx.airlines and not any(f.airline in ctx.airlines for f in flights):
            carriers = sorted({f.airline for f in flights if f.airline})
            flown = listing(carriers[:4]) + (" and others" if len(carriers) > 4 else "")
            why.append(f"with {listing(sorted(ctx.airlines), 'or')} (the route is flown by {flown})")
        if not why:  # each rule alone leaves flights, together none
            why.append(" and ".join(w for w in ("non-stop" if ctx.nonstop else "",
                                                f"with {listing(sorted(ctx.airlines), 'or')}" if ctx.airlines else "") if w))
        if len(flights) == 1:
            flight_part = f"the only flight from {a} to {b} {when} is not " + " and not ".join(why)
        else:
            flight_part = f"none of the {len(flights)} flights from {a} to {b} {when} is " + " and none is ".join(why)
    if drive is None:
        drive_part = "there is no road one can drive in a day" if _has_roads(db) else ""
    elif ctx.flights_only:
        drive_part = f"'flights only' rules out the {drive.distance_km:,.0f} km drive"
    elif "transport_conflict" in ctx.labels:
        drive_part = f"the {drive.distance_km:,.0f} km drive would mix self-driving with flights or taxis"
    else:
        drive_part = f"the {drive.distance_km:,.0f} km drive is possible"
    parts = [p for p in (flight_part, drive_part) if p]
    return ", and ".join(parts), facts


def _transport(ctx: _Context, legs: list[str]) -> Reason | None:
    spec, k = ctx.spec, ctx.k
    labels = tuple(legs) + tuple(x for x in ("transportation_rule", "flight_rule", "airlines", "transport_conflict")
                                 if x in ctx.labels)
    if k == 1 and legs:
        city = ctx.cities[0]
        sentences, facts = [], []
        for leg in legs:
            j = _leg_no(leg)
            a, b, date = (spec.org, city, spec.date[0]) if j == 0 else (city, spec.org, spec.date[-1])
            if _connected(ctx, a, b, [date]):  # the leg can be done: only its cost counts (the budget)
                continue
            text, f = _leg_sentence(ctx, a, b, [date])
            sentences.append(text)
            facts.append(f)
        if not sentences:
            return None
        text = "; ".join(sentences)
        return Reason("transport", labels, text[:1].upper() + text[1:], {"legs": facts})
    if not legs:
        return None
    # several cities in an order the solver chooses: which connections are missing under the rules
    places = ctx.cities
    rules = _rule_words(ctx)
    missing, have = [], 0
    kinds = {_leg_no(x) for x in legs}
    pairs = []
    if 0 in kinds:
        pairs += [(spec.org, c, [spec.date[0]]) for c in places]
    if any(0 < j < k for j in kinds):
        pairs += [(a, b, spec.date[1:-1]) for a in places for b in places if a != b]
    if k in kinds:
        pairs += [(c, spec.org, [spec.date[-1]]) for c in places]
    for a, b, dates in pairs:
        if _connected(ctx, a, b, dates):
            have += 1
        else:
            missing.append(f"{a} → {b}")
    if not missing:  # every connection exists: what rules them out is elsewhere in the core (the budget)
        return None
    roads = _has_roads(ctx.db)
    rule_text = f"with {listing(rules)}" if rules else ("with the flights and roads at hand" if roads else
                                                         "with the flights at hand")
    shown = missing[:CONNECTIONS_LISTED]
    more = f" and {len(missing) - len(shown)} more" if len(missing) > len(shown) else ""
    text = (f"{rule_text[:1].upper() + rule_text[1:]}, no order of {ctx.where} links up on the trip's dates: "
            f"{plural(len(missing), 'connection')} of {len(pairs)} {'has' if len(missing) == 1 else 'have'} "
            f"no usable {'flight or drive' if roads else 'flight'} ({listing(shown)}{more})")
    if len(places) > LIST_AT_MOST and not isinstance(spec.dest, list):
        text = text.replace(f"no order of {ctx.where}", f"no choice of {k} of the {len(places)} cities of {spec.dest}")
    return Reason("transport", labels, text, {"missing": missing, "connected": have})


def _has_roads(db: TravelDB) -> bool:
    return db.conn.execute("SELECT 1 FROM driving LIMIT 1").fetchone() is not None


def _connected(ctx: _Context, a: str, b: str, dates: list[str]) -> bool:
    db = ctx.db
    if any(_flight_ok(ctx, f) for d in dates for f in db.flights(a, b, d)):
        return True
    return db.drive(a, b) is not None and not ctx.flights_only


# ---------------------------------------------------------------------------------- accommodation
def _accommodation(ctx: _Context, labels: list[str]) -> list[Reason]:
    lc = ctx.spec.local_constraint
    by_city: dict[str, set[str]] = defaultdict(set)
    for c in labels:
        kind, city = c.split("[", 1)
        by_city[city[:-1]].add(kind)
    phrases: dict[str, str] = {}
    facts = {}
    for city, kinds in by_city.items():
        rows = ctx.db.accommodations(city)
        types = Counter(ROOM_NAMES.get(a.room_type, a.room_type) for a in rows)
        admits = ROOM_TYPE_ADMITS.get(lc.room_type or "", ())
        rules = G.house_rules(ctx.spec)
        fits_type = [a for a in rows if not admits or a.room_type in admits] if "room_type" in kinds else list(rows)
        fits_rule = [a for a in rows if not any(f"No {r}" in a.rules for r in rules)] if "house_rule" in kinds else list(rows)
        both = [a for a in fits_type if a in fits_rule]
        facts[city] = {"places": len(rows), "types": dict(types), "fit_type": len(fits_type), "fit_rule": len(fits_rule),
                       "fit_both": len(both)}
        if not rows:
            phrases[city] = "no place to stay at all"
        elif "room_type" in kinds and not fits_type:
            phrases[city] = f"no {lc.room_type}"
        elif "house_rule" in kinds and not fits_rule:
            phrases[city] = f"no place that allows {listing(rules)}"
        elif "room_type" in kinds and "house_rule" in kinds and not both:
            phrases[city] = f"no {lc.room_type} that allows {listing(rules)}"
        elif "minimum_nights" in kinds:
            nights = ctx.nights_in()
            least = min((a.minimum_nights for a in both), default=None)
            what = f"{lc.room_type}s" if "room_type" in kinds else "places that fit"
            phrases[city] = (f"only {what} that ask for at least {least} nights (the trip has {plural(nights, 'night')} there)"
                             if least else "nothing for the nights there")
        else:
            phrases[city] = OTHER_WISHES
    groups: dict[str, list[str]] = defaultdict(list)
    for city, phrase in phrases.items():
        if phrase == OTHER_WISHES and "budget" in ctx.labels:
            continue  # places exist; what they cost is the budget's reason
        groups[phrase].append(city)
    out = []
    for phrase, cities in groups.items():
        mine = tuple(c for c in labels if c.split("[", 1)[1][:-1] in cities)
        if len(cities) == 1:
            city = cities[0]
            f = facts[city]
            have = listing(f"{n} {t}{'s' if n != 1 else ''}" for t, n in sorted(f["types"].items()))
            tail = f" (it has {have})" if f["places"] and phrase.startswith("no ") else ""
            text = f"{city} has {phrase} among its {plural(f['places'], 'place')} to stay{tail}" if f["places"] \
                else f"{city} has no place to stay at all"
        elif len(cities) <= LIST_AT_MOST:
            text = f"{listing(sorted(cities))} have {phrase}"
        else:
            shown = sorted(cities)[:LIST_AT_MOST]
            text = (f"{len(cities)} of the cities the trip could visit have {phrase} "
                    f"({', '.join(shown)} and {len(cities) - len(shown)} more)")
        out.append(Reason("accommodation", mine, text, {c: facts[c] for c in cities}))
    return out


# ---------------------------------------------------------------------------------- food, sights
def _cuisine(ctx: _Context, cuisine: str) -> Reason:
    serving = [c for c in ctx.cities if any(cuisine in r.cuisines for r in ctx.db.restaurants(c))]
    if len(ctx.cities) == 1:
        n = len(ctx.db.restaurants(ctx.cities[0]))
        text = f"none of the {plural(n, 'restaurant')} in {ctx.cities[0]} serves {cuisine} food"
    elif not serving:
        text = f"no restaurant in {ctx.where} serves {cuisine} food"
    else:
        text = (f"{cuisine} food is served in {listing(serving[:LIST_AT_MOST])}"
                f"{' and others' if len(serving) > LIST_AT_MOST else ''}, which the rest of the plan cannot include")
    return Reason("cuisine", (f"cuisine[{cuisine}]",), text[:1].upper() + text[1:], {"serving": serving})


def _category(ctx: _Context, category: str) -> Reason:
    count = sum(len(ctx.db.attractions(c)) for c in ctx.cities)
    rows = ctx.db.conn.execute(
        "SELECT a.city, count(*) FROM attraction_categories ac JOIN attractions a ON a.id = ac.attraction_id "
        "WHERE ac.category = ? GROUP BY a.city ORDER BY count(*) DESC, a.city", (category,)).fetchall()
    elsewhere = [f"{city} ({n})" for city, n in rows if city not in ctx.cities and city != ctx.spec.org]
    inside = [city for city, _ in rows if city in ctx.cities]
    if inside:
        text = (f"{article(category)} exists only in {listing(inside)}, and no plan that meets the other wishes "
                f"can take it in")
    else:
        text = f"none of the {plural(count, 'attraction')} in {ctx.where} is {article(category)}"
        if elsewhere:
            text += f" (cities that have one: {', '.join(elsewhere[:4])})"
        elif not rows:
            text += " (no city in the database has one)"
    return Reason("category", (f"attraction_category[{category}]",), text[:1].upper() + text[1:],
                  {"elsewhere": [c for c, _ in rows if c not in ctx.cities]})


def _scarce(ctx: _Context, label: str) -> bool:
    """A city's restaurants (attractions) are too few only when fewer than the trip's days could
    ever need there: 3 a day (1 a day) for the whole trip."""
    kind, city = label[:-1].split("[", 1)
    if kind == "restaurants":
        return len(ctx.db.restaurants(city)) < 3 * ctx.spec.days
    return len(ctx.db.attractions(city)) < ctx.spec.days


def _too_few(ctx: _Context, labels: list[str]) -> list[Reason]:
    out = []
    for c in labels:
        kind, city = c.split("[", 1)
        city = city[:-1]
        if kind == "restaurants":
            n = len(ctx.db.restaurants(city))
            text = f"{city} has only {plural(n, 'restaurant')}, too few for a different one at every meal there"
            out.append(Reason("restaurants", (c,), text, {"restaurants": n}))
        else:
            n = len(ctx.db.attractions(city))
            text = f"{city} has only {plural(n, 'attraction')}, too few for a different one every day there"
            out.append(Reason("attractions", (c,), text, {"attractions": n}))
    return out


# ---------------------------------------------------------------------------------- budget
def _budget(ctx: _Context, core: list[str], relaxable: Relaxable | None) -> Reason:
    """The budget against the cheapest trip the solver finds: keeping every other wish if that is
    possible at any price, else keeping the wishes of this core (the others set aside)."""
    spec = ctx.spec
    rel = relaxable if relaxable is not None else Relaxable(spec, ctx.db)
    budget = money(spec.budget)
    facts: dict[str, Any] = {"budget": spec.budget}
    least, proven = rel.least_cost((), seconds=20.0)
    how = "" if proven else " (the cheapest found in the time allowed)"
    if least is not None:
        text = f"The cheapest trip that keeps every other wish costs {money(least)}{how}; the budget is {budget}"
        return Reason("budget", ("budget",), text, facts | {"least": least, "proven": proven})
    in_core = {it for c in core if (it := G.item_of(c))}
    aside = [it for it in rel.items if it not in in_core and it != G.BUDGET and G.WISHES[G.group_of_item(it)].suggestible]
    kept = sorted({G.WISHES[G.group_of_item(i)].title for i in in_core if i != G.BUDGET})
    if aside:
        least, proven = rel.least_cost(aside, seconds=20.0)
        how = "" if proven else " (the cheapest found in the time allowed)"
        if least is not None and least > spec.budget:
            names = listing(sorted({G.WISHES[G.group_of_item(i)].title for i in aside}))
            keep = f"keeps {listing(kept)}" if kept else "keeps the wishes above"
            text = (f"Even with {names} set aside, the cheapest trip that {keep} costs {money(least)}{how}; "
                    f"the budget is {budget}")
            return Reason("budget", ("budget",), text, facts | {"least": least, "proven": proven, "aside": aside})
    return Reason("budget", ("budget",), f"Within the budget of {budget} the other wishes leave no plan", facts)

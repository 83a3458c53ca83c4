"""Information tools of the interactive repair loop (paper, "Prompts for Interactive Plan Repair").

When a query is unsatisfiable the LLM may, ReAct-style, call a tool such as
``FlightSearch[Rockford, 2022-03-16]`` before it suggests a change. :func:`call_info_tool` parses
that text and runs the tool over a :class:`~tripsmt.planner.db.queries.TravelDB`; every tool returns an
:class:`InfoResult` holding a short plain-text answer for the LLM (``text``) and the same facts
as plain data for code (``data``). Nothing here raises on what an LLM writes: an unknown tool, a
wrong number of arguments, an unknown city or date gives ``ok=False`` and an error text that says
what to write instead (with the closest known name).

TravelPlanner tools: FlightCheck, FlightSearch[city, date], DrivingCheck, DrivingSearch,
AccommodationSearch, TypeSearch. UnsatChristmas tools: FlightSearch[city, city], AirlineSearch,
AttractionSearch, CategorySearch. :func:`tools_for_kind` picks the set for a database kind.
"""

from __future__ import annotations

import re
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from tripsmt.planner.clock import is_iso_date, iso_date
from tripsmt.planner.db.queries import UNUSABLE_FLAG_PREFIXES, TravelDB
from tripsmt.planner.errors import TripsmtError
from tripsmt.planner.names import near_matches
from tripsmt.planner.spec import HOUSE_RULES, ROOM_TYPE_ADMITS

__all__ = ["InfoResult", "InfoTool", "INFO_TOOLS", "ToolError", "call_info_tool", "tools_for_kind", "describe_tools",
           "docs_markdown"]


class ToolError(TripsmtError, ValueError):
    """A tool was called with something it cannot use (unknown city or key, bad argument)."""

    exit_code = 2


WEEKDAYS = ("Mon", "Tue", "Wed", "Thu", "Fri", "Sat", "Sun")  # 0 = Monday, as in the schema
#: longest list a text answer spells out; ``data`` always holds everything
MAX_LISTED = 25


@dataclass(frozen=True)
class InfoResult:
    """What an info tool answers: ``text`` for the LLM, ``data`` for code, ``ok`` False on an error."""

    tool: str
    args: tuple[str, ...]
    text: str
    data: Any = None
    ok: bool = True

    def __str__(self) -> str:
        return self.text


@dataclass(frozen=True)
class InfoTool:
    """One information tool: how the LLM calls it and the function that answers."""

    name: str
    params: tuple[str, ...]  # shown in the prompt, e.g. ("Departure City", "Date")
    description: str
    example: str
    datasets: tuple[str, ...]
    func: Callable[..., InfoResult] = field(repr=False)
    min_args: int = -1  # -1: all params are required

    @property
    def required(self) -> int:
        return len(self.params) if self.min_args < 0 else self.min_args

    def usage(self) -> str:
        """The tool as a prompt lists it: call shape, description, example."""
        return f"{self.name}[{', '.join(self.params)}]: {self.description}\nExample: {self.example}"

    def __call__(self, db: TravelDB, *args: str) -> InfoResult:
        """Run the tool on already-split arguments; errors come back as ``ok=False`` results."""
        args = tuple(str(a).strip() for a in args)
        if not self.required <= len(args) <= len(self.params):
            want = (
                f"{len(self.params)}" if self.required == len(self.params) else f"{self.required} to {len(self.params)}"
            )
            return _error(self.name, args, f"{self.name} takes {want} argument(s) ({', '.join(self.params)}), "
                          f"got {len(args)}. Example: {self.example}")
        try:
            return self.func(db, *args)
        except ToolError as exc:
            return _error(self.name, args, f"{self.name}: {_strip_tool(exc.message)}")
        except Exception as exc:  # never let LLM input crash the loop
            return _error(self.name, args, f"{self.name} failed on {list(args)}: {type(exc).__name__}: {exc}")


def _strip_tool(msg: str) -> str:
    return msg.split(": ", 1)[1] if re.match(r"^\w+(\.\w+)?: ", msg) else msg


def _error(tool: str, args: tuple[str, ...], text: str) -> InfoResult:
    return InfoResult(tool, tuple(args), "Error: " + text, None, False)


# --------------------------------------------------------------------------- lookups
def _close(word: str, choices: list[str]) -> str:
    hit = near_matches(word, choices, n=1)
    return f" Did you mean {hit[0]!r}?" if hit else ""


def _city(db: TravelDB, name: str) -> str:
    name = name.strip()
    if db.has_city(name):
        return name
    names = db.city_names()
    for c in names:
        if c.casefold() == name.casefold():
            return c
    raise ToolError(f"unknown city {name!r}.{_close(name, names)}")


def _state(db: TravelDB, name: str) -> str:
    states = db.state_names()
    for s in states:
        if s.casefold() == name.strip().casefold():
            return s
    raise ToolError(f"unknown state {name!r}.{_close(name, states)}")


def _date(text: str) -> str:
    try:
        return iso_date(text).isoformat()
    except ValueError:
        raise ToolError(f"{text!r} is not a date; write it as YYYY-MM-DD") from None


def _is_date(text: str) -> bool:
    return is_iso_date(text)


def _usable(flags: str) -> bool:
    return not flags or not any(t.strip().startswith(UNUSABLE_FLAG_PREFIXES) for t in flags.split(","))


def _money(x: float | None) -> str:
    if x is None:
        return "?"
    return f"${x:,.0f}" if float(x).is_integer() else f"${x:,.2f}"


def _range(lo: float, hi: float) -> str:
    return _money(lo) if lo == hi else f"{_money(lo)}-{_money(hi)}"


def _n(count: int, word: str) -> str:
    """``_n(1, "city")`` -> "1 city"; ``_n(2, "city")`` -> "2 cities"."""
    if count == 1:
        return f"1 {word}"
    plural = word[:-1] + "ies" if word.endswith("y") and word[-2] not in "aeiou" else word + "s"
    return f"{count} {plural}"


def _listing(items: list[str]) -> str:
    if len(items) <= MAX_LISTED:
        return "; ".join(items)
    return "; ".join(items[:MAX_LISTED]) + f"; … and {len(items) - MAX_LISTED} more"


def _partial_note(db: TravelDB) -> str:
    return " (this database holds only part of the real flights)" if db.meta_number("partial_flights") else ""


def _flight_dict(f) -> dict[str, Any]:
    return {
        "flight_number": f.flight_number,
        "origin": f.origin,
        "destination": f.destination,
        "date": f.date,
        "dep_time": f.dep_time,
        "arr_time": f.arr_time,
        "price": f.price,
        "airline": f.airline,
        "nonstop": f.nonstop,
    }


def _route_rows(db: TravelDB, origin: str, destination: str) -> list[dict[str, Any]]:
    rows = db.conn.execute(
        "SELECT flight_number, date, weekday, dep_time, arr_time, price, airline, nonstop, new_day "
        "FROM flights WHERE origin = ? AND destination = ? ORDER BY dep_minute, flight_number, date, weekday",
        (origin, destination),
    )
    return [dict(r) for r in rows]


def _stops(nonstop: Any) -> str:
    return "" if nonstop is None else (", non-stop" if nonstop else ", with stops")


# --------------------------------------------------------------------------- TravelPlanner tools
def flight_check(db: TravelDB, origin: str, destination: str, date: str) -> InfoResult:
    o, d, day = _city(db, origin), _city(db, destination), _date(date)
    flights = db.flights(o, d, day)
    data = {
        "origin": o, "destination": d, "date": day, "count": len(flights),
        "cheapest": flights[0].price if flights else None,
        "flights": [_flight_dict(f) for f in flights],
    }
    if not flights:
        text = f"No flight from {o} to {d} on {day}{_partial_note(db)}."
    else:
        f = flights[0]
        text = (f"{_n(len(flights), 'flight')} from {o} to {d} on {day}; the cheapest is {_money(f.price)} "
                f"({f.flight_number}, {f.dep_time}-{f.arr_time}).")
    return InfoResult("FlightCheck", (origin, destination, date), text, data)


def flight_search(db: TravelDB, city: str, second: str) -> InfoResult:
    if _is_date(second):
        return _reachable_by_flight(db, city, second)
    return _route_flights(db, city, second)


def _reachable_by_flight(db: TravelDB, city: str, date: str) -> InfoResult:
    o, day = _city(db, city), _date(date)
    by_dest: dict[str, list] = {}
    for f in db.flights_from(o, day):
        by_dest.setdefault(f.destination, []).append(f)
    dests = [
        {"city": c, "count": len(fs), "cheapest": min(f.price for f in fs)} for c, fs in sorted(by_dest.items())
    ]
    data = {"origin": o, "date": day, "destinations": dests}
    if not dests:
        text = f"No flight leaves {o} on {day}{_partial_note(db)}."
    else:
        items = [f"{x['city']} ({_n(x['count'], 'flight')}, from {_money(x['cheapest'])})" for x in dests]
        text = f"Flights from {o} on {day} reach {_n(len(dests), 'city')}: {_listing(items)}."
    return InfoResult("FlightSearch", (city, date), text, data)


def _route_flights(db: TravelDB, origin: str, destination: str) -> InfoResult:
    """Every flight of a route over the whole schedule (UnsatChristmas's FlightSearch)."""
    o, d = _city(db, origin), _city(db, destination)
    # one entry per scheduled service: weekly data give each weekday its own flight number
    groups: dict[tuple, dict[str, Any]] = {}
    for r in _route_rows(db, o, d):
        k = (r["airline"], r["dep_time"], r["arr_time"], r["nonstop"], r["new_day"])
        g = groups.setdefault(k, {
            "flight_numbers": [], "airline": r["airline"], "dep_time": r["dep_time"],
            "arr_time": r["arr_time"], "nonstop": None if r["nonstop"] is None else bool(r["nonstop"]),
            "new_day": bool(r["new_day"]), "prices": {},
        })
        if r["flight_number"] not in g["flight_numbers"]:
            g["flight_numbers"].append(r["flight_number"])
        when = r["date"] if r["date"] else WEEKDAYS[r["weekday"]]
        g["prices"][when] = r["price"]
    flights = list(groups.values())
    data = {"origin": o, "destination": d, "flights": flights}
    if not flights:
        return InfoResult("FlightSearch", (origin, destination), f"No flight from {o} to {d}{_partial_note(db)}.", data)
    items = []
    for g in flights:
        prices = g["prices"]
        when = ", ".join(f"{k} {_money(v)}" for k, v in prices.items())
        who = f"{g['airline']} " if g["airline"] else ""
        nd = " (+1 day)" if g["new_day"] else ""
        nums = g["flight_numbers"]
        label = nums[0] if len(nums) == 1 else f"{nums[0]}…{nums[-1]}"
        items.append(f"{who}{g['dep_time']}-{g['arr_time']}{nd}{_stops(g['nonstop'])} ({label}): {when}")
    text = f"{_n(len(flights), 'flight')} from {o} to {d}: {_listing(items)}."
    return InfoResult("FlightSearch", (origin, destination), text, data)


def driving_check(db: TravelDB, origin: str, destination: str) -> InfoResult:
    o, d = _city(db, origin), _city(db, destination)
    drive = db.drive(o, d)
    data: dict[str, Any] = {"origin": o, "destination": d, "feasible": drive is not None}
    if drive is not None:
        data.update(distance_km=drive.distance_km, duration=drive.duration, duration_minutes=drive.duration_minutes,
                    self_driving_cost=drive.self_driving_cost, taxi_cost=drive.taxi_cost)
        text = (f"Driving from {o} to {d} is feasible: {drive.distance_km:,.0f} km, {drive.duration}; "
                f"self-driving {_money(drive.self_driving_cost)} per car (5 people), "
                f"taxi {_money(drive.taxi_cost)} per taxi (4 people).")
        return InfoResult("DrivingCheck", (origin, destination), text, data)
    raw = db.conn.execute(
        "SELECT duration, flags FROM driving WHERE origin = ? AND destination = ? ORDER BY id LIMIT 1", (o, d)
    ).fetchone()
    if raw is not None:
        data["reason"] = raw["flags"] or "unusable"
        text = f"Driving from {o} to {d} is not feasible: the route takes {raw['duration']} (longer than a day)."
    else:
        data["reason"] = "no route"
        text = f"Driving from {o} to {d} is not feasible: there is no driving route."
    return InfoResult("DrivingCheck", (origin, destination), text, data)


def driving_search(db: TravelDB, city: str) -> InfoResult:
    o = _city(db, city)
    drives = sorted(db.drives_from(o), key=lambda d: (d.distance_km, d.destination))
    data = {
        "origin": o,
        "destinations": [
            {"city": d.destination, "distance_km": d.distance_km, "duration": d.duration,
             "self_driving_cost": d.self_driving_cost, "taxi_cost": d.taxi_cost}
            for d in drives
        ],
    }
    if not drives:
        return InfoResult("DrivingSearch", (city,), f"No city can be driven to from {o}.", data)
    items = [f"{d.destination} ({d.distance_km:,.0f} km, {d.duration}, self-driving {_money(d.self_driving_cost)}, "
             f"taxi {_money(d.taxi_cost)})" for d in drives]
    text = f"From {o} you can drive to {_n(len(drives), 'city')}, nearest first: {_listing(items)}."
    return InfoResult("DrivingSearch", (city,), text, data)


def accommodation_search(db: TravelDB, city: str) -> InfoResult:
    c = _city(db, city)
    rows = db.accommodations(c)
    if not rows:
        return InfoResult("AccommodationSearch", (city,), f"{c} has no accommodation.",
                          {"city": c, "count": 0, "room_types": {}, "house_rules": {}, "allowed": {}})
    types: dict[str, list[float]] = {}
    for a in rows:
        types.setdefault(a.room_type, []).append(a.price)
    rules = Counter(r for a in rows for r in a.rules)
    allowed = {
        rule: sum(1 for a in rows if f"no {rule}".casefold() not in {r.casefold() for r in a.rules})
        for rule in HOUSE_RULES
    }
    prices = [a.price for a in rows]
    nights = [a.minimum_nights for a in rows]
    occ = [a.maximum_occupancy for a in rows]
    data = {
        "city": c,
        "count": len(rows),
        "price": [min(prices), max(prices)],
        "minimum_nights": [min(nights), max(nights)],
        "maximum_occupancy": [min(occ), max(occ)],
        "room_types": {t: {"count": len(p), "min_price": min(p), "max_price": max(p)} for t, p in sorted(types.items())},
        "house_rules": dict(sorted(rules.items())),
        "allowed": allowed,
    }
    type_text = ", ".join(f"{t} ({len(p)}, {_range(min(p), max(p))})" for t, p in sorted(types.items()))
    allow_text = ", ".join(f"{rule} {n}/{len(rows)}" for rule, n in allowed.items())
    text = (f"{c} has {_n(len(rows), 'accommodation')} at {_range(min(prices), max(prices))} per night; "
            f"minimum nights {min(nights)}-{max(nights)}; maximum occupancy {min(occ)}-{max(occ)}. "
            f"Room types: {type_text}. Allowing: {allow_text}.")
    return InfoResult("AccommodationSearch", (city,), text, data)


def _room_types(db: TravelDB, text: str) -> tuple[str, tuple[str, ...]]:
    """``"entire room"`` -> ("entire room", ("Entire home/apt",)); database names are accepted too."""
    t = text.strip().casefold()
    for k, admits in ROOM_TYPE_ADMITS.items():
        if k == t:
            return k, admits
    known = [r[0] for r in db.conn.execute("SELECT name FROM room_types ORDER BY name")]
    for k in known:
        if k.casefold() == t:
            return k, (k,)
    options = list(ROOM_TYPE_ADMITS) + known
    raise ToolError(f"unknown room type {text!r}.{_close(text, options)} Use one of {options}.")


def type_search(db: TravelDB, room_type: str, state: str | None = None) -> InfoResult:
    label, admits = _room_types(db, room_type)
    args = (room_type,) if state is None else (room_type, state)
    sql = ("SELECT a.city, a.price, a.flags FROM accommodations a JOIN cities c ON c.name = a.city "
           f"WHERE a.room_type IN ({','.join('?' * len(admits))})")
    params: list[Any] = list(admits)
    where = ""
    if state is not None:
        st = _state(db, state)
        sql += " AND c.state = ?"
        params.append(st)
        where = f" in {st}"
    by_city: dict[str, list[float]] = {}
    for r in db.conn.execute(sql, params):
        if db.usable_only and not _usable(r["flags"]):
            continue
        by_city.setdefault(r["city"], []).append(r["price"])
    cities = [{"city": c, "count": len(p), "cheapest": min(p)} for c, p in sorted(by_city.items())]
    data = {"room_type": label, "admits": list(admits), "state": None if state is None else where[4:], "cities": cities}
    shown = label if [label] == list(admits) else f"{label} ({' or '.join(admits)})"
    if not cities:
        text = f"No city{where} has {shown} accommodations."
    else:
        items = [f"{x['city']} ({x['count']}, from {_money(x['cheapest'])})" for x in cities]
        text = f"{_n(len(cities), 'city')}{where} {'has' if len(cities) == 1 else 'have'} {shown} accommodations: {_listing(items)}."
    return InfoResult("TypeSearch", args, text, data)


# --------------------------------------------------------------------------- UnsatChristmas tools
def airline_search(db: TravelDB, first: str, second: str | None = None) -> InfoResult:
    if second is not None:
        return _route_airlines(db, first, second)
    airlines = db.airlines()
    name = next((a for a in airlines if a.casefold() == first.strip().casefold()), None)
    if name is None:
        hint = ""
        if db.has_city(first.strip()):
            hint = f" To list the airlines of a route write AirlineSearch[{first.strip()}, Destination City]."
        raise ToolError(f"unknown airline {first!r}.{_close(first, airlines)}{hint}")
    routes: dict[tuple[str, str], dict[str, Any]] = {}
    for r in db.conn.execute(
        "SELECT origin, destination, flight_number, price, nonstop FROM flights WHERE airline = ? "
        "ORDER BY origin, destination", (name,)
    ):
        g = routes.setdefault((r["origin"], r["destination"]),
                              {"origin": r["origin"], "destination": r["destination"], "flights": set(),
                               "min_price": r["price"], "max_price": r["price"], "nonstop": False})
        g["flights"].add(r["flight_number"])
        g["min_price"] = min(g["min_price"], r["price"])
        g["max_price"] = max(g["max_price"], r["price"])
        g["nonstop"] = g["nonstop"] or bool(r["nonstop"])
    out = [dict(g, flights=len(g["flights"])) for g in routes.values()]
    items = [f"{g['origin']} -> {g['destination']} ({_n(g['flights'], 'flight')}, {_range(g['min_price'], g['max_price'])}"
             f"{', non-stop' if g['nonstop'] else ''})" for g in out]
    text = f"{name} flies {_n(len(out), 'route')}: {_listing(items)}." if out else f"{name} has no flight."
    return InfoResult("AirlineSearch", (first,), text, {"airline": name, "routes": out})


def _route_airlines(db: TravelDB, origin: str, destination: str) -> InfoResult:
    o, d = _city(db, origin), _city(db, destination)
    by_airline: dict[str, dict[str, Any]] = {}
    for r in _route_rows(db, o, d):
        name = r["airline"] or "(unknown airline)"
        g = by_airline.setdefault(name, {"airline": name, "flights": set(), "nonstop": False, "with_stops": False,
                                         "prices": {}})
        g["flights"].add((r["flight_number"], r["dep_time"]))
        if r["nonstop"] is not None:
            g["nonstop"] = g["nonstop"] or bool(r["nonstop"])
            g["with_stops"] = g["with_stops"] or not r["nonstop"]
        when = r["date"] if r["date"] else WEEKDAYS[r["weekday"]]
        lo, hi = g["prices"].get(when, (r["price"], r["price"]))
        g["prices"][when] = (min(lo, r["price"]), max(hi, r["price"]))
    out = []
    for g in sorted(by_airline.values(), key=lambda g: g["airline"]):
        order = sorted(g["prices"], key=lambda w: WEEKDAYS.index(w) if w in WEEKDAYS else w)
        out.append({"airline": g["airline"], "flights": len(g["flights"]), "nonstop": g["nonstop"],
                    "with_stops": g["with_stops"], "prices": {w: list(g["prices"][w]) for w in order}})
    data = {"origin": o, "destination": d, "airlines": out}
    if not out:
        return InfoResult("AirlineSearch", (origin, destination), f"No airline flies from {o} to {d}.", data)
    items = []
    for g in out:
        kind = ("non-stop" if g["nonstop"] and not g["with_stops"] else "non-stop and with stops" if g["nonstop"]
                else "with stops" if g["with_stops"] else "stops unknown")
        prices = ", ".join(f"{w} {_range(*p)}" for w, p in g["prices"].items())
        items.append(f"{g['airline']} ({_n(g['flights'], 'flight')}, {kind}; {prices})")
    text = f"{_n(len(out), 'airline')} {'flies' if len(out) == 1 else 'fly'} from {o} to {d}: {_listing(items)}."
    return InfoResult("AirlineSearch", (origin, destination), text, data)


def attraction_search(db: TravelDB, city: str) -> InfoResult:
    c = _city(db, city)
    rows = db.attractions(c)
    cats = Counter(cat for a in rows for cat in a.categories)
    ordered = sorted(cats.items(), key=lambda kv: (-kv[1], kv[0]))
    data = {"city": c, "count": len(rows), "categories": dict(ordered)}
    if not rows:
        text = f"{c} has no attraction."
    elif not cats:
        text = f"{c} has {_n(len(rows), 'attraction')} (no category information)."
    else:
        text = (f"{c} has {_n(len(rows), 'attraction')} in {_n(len(cats), 'category')}: "
                f"{_listing([f'{k} ({n})' for k, n in ordered])}.")
    return InfoResult("AttractionSearch", (city,), text, data)


def category_search(db: TravelDB, category: str) -> InfoResult:
    known = db.categories()
    want = category.strip().casefold()
    matched = [k for k in known if k.casefold() == want] or [k for k in known if want and want in k.casefold()]
    if not matched:
        raise ToolError(f"no attraction has the category {category!r}.{_close(category, known)}")
    q = ("SELECT a.city, a.flags, ac.category FROM attraction_categories ac JOIN attractions a "
         f"ON a.id = ac.attraction_id WHERE ac.category IN ({','.join('?' * len(matched))})")
    by_city: Counter[str] = Counter()
    for r in db.conn.execute(q, matched):
        if db.usable_only and not _usable(r["flags"]):
            continue
        by_city[r["city"]] += 1
    cities = [{"city": c, "count": n} for c, n in sorted(by_city.items(), key=lambda kv: (-kv[1], kv[0]))]
    data = {"category": category.strip(), "matched": matched, "cities": cities}
    label = matched[0] if len(matched) == 1 else f"{category.strip()} ({', '.join(matched)})"
    items = [f"{x['city']} ({x['count']})" for x in cities]
    text = f"{_n(len(cities), 'city')} {'has' if len(cities) == 1 else 'have'} {label} attractions: {_listing(items)}." if cities else \
        f"No city has {label} attractions."
    return InfoResult("CategorySearch", (category,), text, data)


# --------------------------------------------------------------------------- registry
_TP = ("travelplanner",)
_XMAS = ("unsatchristmas",)

INFO_TOOLS: dict[str, InfoTool] = {
    t.name: t
    for t in (
        InfoTool(
            "FlightCheck", ("Departure City", "Destination City", "Date"),
            "Checks whether any flight goes from one city to another on a date; gives the number of "
            "flights and the cheapest price.",
            "FlightCheck[Grand Forks, Minneapolis, 2022-06-05]", _TP, flight_check,
        ),
        InfoTool(
            "FlightSearch", ("Departure City", "Date or Destination City"),
            "With a date: every city reachable by flight from the city on that date, with the cheapest "
            "price. With a second city: every flight of that route (airline, times, non-stop, prices "
            "per weekday or date).",
            "FlightSearch[Grand Forks, 2022-06-05] or FlightSearch[New York City, London]", _TP + _XMAS,
            flight_search,
        ),
        InfoTool(
            "DrivingCheck", ("Departure City", "Destination City"),
            "Checks whether one can drive from one city to another; gives distance, duration and the "
            "self-driving and taxi costs.",
            "DrivingCheck[Grand Forks, Minneapolis]", _TP, driving_check,
        ),
        InfoTool(
            "DrivingSearch", ("Departure City",),
            "Every city one can drive to from the city, nearest first, with distance and costs.",
            "DrivingSearch[Grand Forks]", _TP, driving_search,
        ),
        InfoTool(
            "AccommodationSearch", ("City",),
            "Summary of the city's accommodations: room types with prices, how many allow each house "
            "rule, price range, minimum nights, maximum occupancy.",
            "AccommodationSearch[Grand Forks]", _TP, accommodation_search,
        ),
        InfoTool(
            "TypeSearch", ("Room Type", "State (optional)"),
            "Every city that has accommodations of the room type (entire room, private room, shared "
            "room, not shared room), optionally only in one state.",
            "TypeSearch[entire room] or TypeSearch[private room, Minnesota]", _TP, type_search, min_args=1,
        ),
        InfoTool(
            "AirlineSearch", ("Airline or Departure City", "Destination City (optional)"),
            "With an airline: every route it flies, with prices. With two cities: every airline flying "
            "that route, whether non-stop, and its price range per weekday.",
            "AirlineSearch[United] or AirlineSearch[Paris, London]", _XMAS, airline_search, min_args=1,
        ),
        InfoTool(
            "AttractionSearch", ("City",),
            "The attraction categories of the city, with how many attractions each has.",
            "AttractionSearch[London]", _XMAS, attraction_search,
        ),
        InfoTool(
            "CategorySearch", ("Category",),
            "Every city that has attractions of the category, with how many (a name that is not a "
            "category matches every category containing it).",
            "CategorySearch[Park]", _XMAS, category_search,
        ),
    )
}


def tools_for_kind(kind: str) -> list[InfoTool]:
    """The tools for a database ``kind``: UnsatChristmas's set for "unsatchristmas", else TravelPlanner's."""
    ds = "unsatchristmas" if kind == "unsatchristmas" else "travelplanner"
    return [t for t in INFO_TOOLS.values() if ds in t.datasets]


def describe_tools(tools: list[InfoTool] | None = None) -> str:
    """A numbered listing of ``tools`` (default: all) for a prompt."""
    tools = list(INFO_TOOLS.values()) if tools is None else tools
    return "\n\n".join(f"({i}) {t.usage()}" for i, t in enumerate(tools, 1))


_HEAD = re.compile(r"\s*(?:action\s*\d*\s*:\s*)?([A-Za-z_][\w ]*?)\s*([\[(])", re.I)
_CLOSE = {"[": "]", "(": ")"}


def _parse_call(text: str) -> tuple[str, str] | None:
    """``"Tool[a, b] ..."`` -> ("Tool", "a, b"): the name and what is inside its balanced brackets."""
    m = _HEAD.match(text)
    if m is None:
        return None
    opener, closer = m.group(2), _CLOSE[m.group(2)]
    depth = 0
    for pos in range(m.end(2), len(text)):
        ch = text[pos]
        if ch == opener:
            depth += 1
        elif ch == closer:
            if depth == 0:
                return m.group(1).replace(" ", ""), text[m.end(2):pos]
            depth -= 1
    return None


def _split_args(inner: str) -> tuple[str, ...]:
    parts = [p.strip().strip("`").strip() for p in inner.split(",")]
    out = []
    for p in parts:
        if len(p) >= 2 and p[0] == p[-1] and p[0] in "'\"":
            p = p[1:-1].strip()
        out.append(p)
    while out and out[-1] == "":
        out.pop()
    return tuple(out)


def call_info_tool(db: TravelDB, text: str, tools: dict[str, InfoTool] | None = None) -> InfoResult:
    """Parse ``Tool[arg, ...]`` (or ``Tool(arg, ...)``) as the LLM writes it and run the tool.

    Never raises on the text: a malformed call, an unknown tool, wrong arguments or an unknown
    city give an ``ok=False`` result whose text says what to write instead.
    Example: call_info_tool(db, "FlightSearch[Rockford, 2022-03-16]").text
    """
    tools = INFO_TOOLS if tools is None else tools
    names = list(tools)
    raw = text if isinstance(text, str) else str(text)
    parsed = _parse_call(raw.strip())
    if parsed is None:
        return _error("", (), f"cannot read {raw.strip()[:80]!r} as a tool call; write Name[argument, ...], "
                      f"e.g. {tools[names[0]].example if names else 'FlightCheck[A, B, 2022-03-01]'}")
    name, args = parsed[0], _split_args(parsed[1])
    tool = tools.get(name) or next((t for n, t in tools.items() if n.casefold() == name.casefold()), None)
    if tool is None:
        return _error(name, args, f"unknown tool {name!r}.{_close(name, names)} Available: {', '.join(names)}.")
    return tool(db, *args)


def reference_markdown() -> str:
    """The info tools as Markdown (docs/tools.md is generated from it)."""
    lines = [
        "## Repair-loop information tools (`tripsmt.planner.repair.tools`)",
        "",
        "Call `call_info_tool(db, \"Name[arg, ...]\")`; it returns an `InfoResult` (`text` for the LLM, "
        "`data` for code, `ok`). `tools_for_kind(db.kind)` gives the set for a database.",
        "",
    ]
    for t in INFO_TOOLS.values():
        lines += [
            f"### `{t.name}[{', '.join(t.params)}]`",
            "",
            t.description,
            "",
            f"Datasets: {', '.join(t.datasets)}. Example: `{t.example}`",
            "",
        ]
    return "\n".join(lines).rstrip() + "\n"


def docs_markdown() -> str:
    """docs/tools.md: the reference of the repair loop's information tools, from their docstrings."""
    head = (
        "# Tool API reference\n\n"
        "Generated from the docstrings of `planner/repair/tools.py` by "
        "`tripsmt.planner.repair.tools.docs_markdown()`; a test checks it is current. Regenerate with\n"
        "`.venv/bin/python -c \"import tripsmt.planner.repair.tools as t; open('docs/tools.md','w').write(t.docs_markdown())\"`.\n\n"
        "The section API that planning code calls is documented in `docs/codegen.md`.\n\n"
    )
    return head + reference_markdown()

"""The data API that step->code programs call (Hao et al., NAACL 2025, appendix "Step-Code prompt").

Generated code sees the names returned by :func:`toolbox`: ``CitySearch``, ``FlightSearch``,
``DistanceSearch``, ``AttractionSearch``, ``RestaurantSearch``, ``AccommodationSearch`` (objects bound
to one :class:`~tripsmt.planner.db.queries.TravelDB`) and the helpers ``get_arrivals_list``,
``get_city_list`` and ``convert_to_int``. Names and call shapes follow the paper, so code written
in its style runs unchanged; the internals are ours.

Conventions (the contract with the encoder, the prompts and plan extraction)
---------------------------------------------------------------------------
* A *city term* is a Z3 ``Int`` (or a Python int) that indexes the ``cities`` list given to
  ``run_for_all_cities*``, or a city name string. ``-1`` means "no city": for the place tools
  (restaurants, attractions, accommodations) it has no options (length 0); for the transport tools
  it names the trip's origin, since :func:`get_city_list` writes the origin as ``-1``.
* A *date term* is a Z3 ``Int`` (or Python int) indexing the ``dates`` list, or an ISO date.
* An *option index* (flight index, restaurant index, ...) is the position in the list that the
  matching ``run`` method prints; those lists come from :class:`TravelDB` in its order (cheapest
  first). ``-1`` means "none": every value at index ``-1`` (or out of range) is the default
  ``0`` / ``False`` / ``""``, and ``check_exists`` is ``False``.
* Every number is a Z3 ``Real`` (money in dollars, distance in km, times and durations in hours,
  e.g. 17.5 for 17:30; an arrival on the next day counts 24 more). Only lengths and indexes are
  ``Int``, so ``people / occupancy`` is a real division whichever way it is written.
* A drive's ``'Duration'`` is in hours and is what paper-style code uses as the drive's arrival
  time (as if leaving at 00:00).
* :func:`get_arrivals_list` gives :data:`NO_ARRIVAL` (``-1``) on a day without travel: "arrived
  before the day began", so every "arrived late" test is false and the day is spent in the next
  city, which on such a day is the current one.

Encoding (why it is fast enough)
--------------------------------
All data are read once per ``run_for_all_cities*`` call into Python tuples keyed by concrete
(from, to, date) or city. ``get_info`` then builds, for the (few) concrete combinations that have
data, one ``If`` case guarded by ``city_term == i`` (and ``date_term == d``); empty combinations are
left out, so they fall to the default (length 0). ``get_info_for_index`` turns each concrete list
into a chain of ``If(index <= last_position_of_run, value, ...)`` over runs of equal values: lists
sorted by price collapse to one comparison per distinct price, and the whole term is linear
integer/real arithmetic over constants, with no arrays or uninterpreted functions. When a city or
date term is a Python value the cases collapse at build time. :func:`convert_to_int` pushes the
ceiling into the leaves of such ``If`` trees, so a room count is an ``If`` over integer constants
rather than a ``ToInt``.
"""

from __future__ import annotations

import datetime as _dt
import difflib
import inspect
import math
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path
from typing import Any

import z3

from tripsmt.planner.db.queries import Drive, Flight, TravelDB
from tripsmt.planner.errors import TripsmtError

#: index meaning "no city" / "no option" (the paper's convention)
NONE = -1
#: how :func:`get_city_list` writes the origin city
ORIGIN = -1
#: arrival hour :func:`get_arrivals_list` gives a day without travel
NO_ARRIVAL = -1

__all__ = [
    "NONE",
    "ORIGIN",
    "NO_ARRIVAL",
    "ToolError",
    "Values",
    "FlightInfo",
    "DrivingInfo",
    "PlaceInfo",
    "CitySearch",
    "FlightSearch",
    "DistanceSearch",
    "AttractionSearch",
    "RestaurantSearch",
    "AccommodationSearch",
    "get_arrivals_list",
    "get_city_list",
    "convert_to_int",
    "toolbox",
    "TOOLBOX_NAMES",
    "api_docs",
]


class ToolError(TripsmtError, ValueError):
    """A tool was called with something it cannot use (unknown city or key, bad argument)."""

    exit_code = 2


# --------------------------------------------------------------------------- small helpers
def _close(word: str, choices: Iterable[str]) -> str:
    """`` (did you mean 'X'?)`` for the closest choice, compared case-insensitively, or ``""``."""
    choices = list(choices)
    folded = {c.casefold(): c for c in choices}
    hit = difflib.get_close_matches(str(word).casefold(), list(folded), n=1, cutoff=0.6)
    return f" (did you mean {folded[hit[0]]!r}?)" if hit else ""


def _concrete_int(x: Any) -> int | None:
    if isinstance(x, bool):
        return None
    if isinstance(x, int):
        return x
    if z3.is_expr(x) and z3.is_int_value(x):
        return x.as_long()
    return None


def _int_term(x: Any, what: str) -> z3.ArithRef:
    i = _concrete_int(x)
    if i is not None:
        return z3.IntVal(i)
    if z3.is_expr(x) and z3.is_int(x):
        return x
    raise ToolError(f"{what} must be a Z3 Int or a Python int, got {x!r}")


def _num_term(x: Any, what: str) -> z3.ArithRef:
    if isinstance(x, bool):
        raise ToolError(f"{what} must be a number or a Z3 Int/Real, got {x!r}")
    if isinstance(x, (int, float, Fraction)):
        return z3.RealVal(x)
    if z3.is_expr(x) and z3.is_arith(x):
        return x
    raise ToolError(f"{what} must be a number or a Z3 Int/Real, got {x!r}")


def _and(conds: Sequence[z3.BoolRef | None]) -> z3.BoolRef | None:
    real = [c for c in conds if c is not None]
    if not real:
        return None
    return real[0] if len(real) == 1 else z3.And(*real)


def _norm(text: str) -> str:
    return "".join(ch for ch in text.casefold() if ch.isalnum())


def _real(v: Any) -> z3.ArithRef:
    if isinstance(v, Fraction):
        return z3.Q(v.numerator, v.denominator)
    return z3.RealVal(v)


def _hours(minutes: int | float) -> Fraction:
    return Fraction(int(round(minutes)), 60)


def _check_date(date: Any) -> str:
    try:
        return _dt.date.fromisoformat(str(date)).isoformat()
    except ValueError:
        raise ToolError(f"not an ISO date (YYYY-MM-DD): {date!r}") from None


# --------------------------------------------------------------------------- keys
@dataclass(frozen=True)
class _Key:
    name: str  # canonical spelling, as the docstrings show it
    kind: str  # "real" | "bool" | "str" | "set"
    get: Callable[[Any], Any]
    aliases: tuple[str, ...] = ()


def _flight_duration_minutes(f: Flight) -> int:
    if f.duration:
        try:
            from tripsmt.planner.db.writer import parse_duration_minutes

            return parse_duration_minutes(f.duration)
        except ValueError:
            pass
    arr = f.arr_minute + (1440 if f.new_day or f.arr_minute < f.dep_minute else 0)
    return arr - f.dep_minute


def _arr_hours(f: Flight) -> Fraction:
    return _hours(f.arr_minute + (1440 if f.new_day else 0))


_FLIGHT_KEYS = (
    _Key("Price", "real", lambda f: f.price, ("cost",)),
    _Key("DepTime", "real", lambda f: _hours(f.dep_minute), ("departuretime", "departure")),
    _Key("ArrTime", "real", _arr_hours, ("arrivaltime", "arrival")),
    _Key("Duration", "real", lambda f: _hours(_flight_duration_minutes(f)), ("actualelapsedtime",)),
    _Key("Distance", "real", lambda f: f.distance_km or 0),
    _Key("FlightNumber", "str", lambda f: f.flight_number, ("flightno", "number")),
    _Key("Airline", "str", lambda f: f.airline or ""),
    # TravelPlanner's flights are single direct legs, so an unknown value counts as non-stop.
    _Key("Nonstop", "bool", lambda f: True if f.nonstop is None else f.nonstop),
)
_DRIVE_KEYS = (
    _Key("Distance", "real", lambda d: d.distance_km),
    _Key("Duration", "real", lambda d: _hours(d.duration_minutes), ("arrtime", "time")),
    _Key("SelfDrivingCost", "real", lambda d: d.self_driving_cost, ("selfdriving",)),
    _Key("TaxiCost", "real", lambda d: d.taxi_cost, ("taxi",)),
)
_RESTAURANT_KEYS = (
    _Key("Price", "real", lambda r: r.average_cost, ("averagecost", "cost")),
    _Key("Cuisines", "set", lambda r: r.cuisines, ("cuisine",)),
    _Key("Rating", "real", lambda r: r.rating or 0),
    _Key("Name", "str", lambda r: r.name),
)
_ATTRACTION_KEYS = (
    _Key("Categories", "set", lambda a: a.categories, ("category",)),
    _Key("Rating", "real", lambda a: a.rating or 0),
    _Key("Name", "str", lambda a: a.name),
)
_ACCOMMODATION_KEYS = (
    _Key("Price", "real", lambda a: a.price, ("cost",)),
    _Key("Maximum_occupancy", "real", lambda a: a.maximum_occupancy, ("occupancy", "maxoccupancy")),
    _Key("Minimum_nights", "real", lambda a: a.minimum_nights, ("minnights", "nights")),
    _Key("Room_types", "str", lambda a: a.room_type, ("roomtype", "type")),
    _Key("House_rules", "set", lambda a: a.rules, ("houserule", "rules")),
    _Key("Rating", "real", lambda a: a.rating or 0),
    _Key("Name", "str", lambda a: a.name),
)


def _key(keys: tuple[_Key, ...], key: Any, tool: str) -> _Key:
    if isinstance(key, str):
        n = _norm(key)
        for k in keys:
            if n == _norm(k.name) or n in k.aliases:
                return k
    names = ", ".join(repr(k.name) for k in keys)
    raise ToolError(f"{tool}: unknown key {key!r}{_close(str(key), [k.name for k in keys])}; use one of {names}")


# --------------------------------------------------------------------------- Values
_ROOM_ALIASES = {
    "entire room": ("Entire home/apt",),
    "entire home": ("Entire home/apt",),
    "private room": ("Private room",),
    "shared room": ("Shared room",),
    "not shared room": ("Entire home/apt", "Private room"),
}


class Values:
    """The per-option values of one key, for whichever concrete city/leg the terms select.

    Returned by every ``get_info``; read it with ``get_info_for_index`` / ``check_exists``.
    ``cases`` holds ``(condition, values)`` pairs: ``condition`` is a Z3 Bool over the city/date
    terms (``None`` when it always holds) and ``values`` the Python values in option order.
    """

    __slots__ = ("key", "kind", "cases", "tool")

    def __init__(self, key: str, kind: str, cases: Sequence[tuple[z3.BoolRef | None, tuple]], tool: str):
        self.key = key
        self.kind = kind
        self.tool = tool
        out: list[tuple[z3.BoolRef | None, tuple]] = []
        for cond, vals in cases:
            out.append((cond, tuple(vals)))
            if cond is None:  # always taken: later cases are unreachable
                break
        self.cases = tuple(out)

    def __repr__(self) -> str:
        sizes = [len(v) for _, v in self.cases]
        return f"<{self.tool} values {self.key!r}: {len(self.cases)} case(s), options {sizes}>"

    def __getitem__(self, index: Any) -> z3.ExprRef:
        return self.at(index)

    def __iter__(self):
        # without this, Python would iterate through __getitem__ forever
        raise ToolError(
            f"{self.tool}: values cannot be looped over; read one option with get_info_for_index(values, index)"
        )

    # -- terms
    def _const(self, v: Any) -> z3.ExprRef:
        if self.kind == "bool":
            return z3.BoolVal(bool(v))
        if self.kind == "str":
            return z3.StringVal(str(v))
        return _real(v)

    def _default(self) -> z3.ExprRef:
        return self._const(False if self.kind == "bool" else "" if self.kind == "str" else 0)

    def length(self) -> z3.ArithRef:
        """Z3 Int: number of options in the selected case (0 when none applies)."""
        term: z3.ArithRef = z3.IntVal(0)
        for cond, vals in reversed(self.cases):
            term = z3.IntVal(len(vals)) if cond is None else z3.If(cond, z3.IntVal(len(vals)), term)
        return term

    def at(self, index: Any) -> z3.ExprRef:
        """Z3 term: the value at option ``index`` (default for -1 / out of range)."""
        if self.kind == "set":
            raise ToolError(
                f"{self.tool}: {self.key!r} holds a set per option; test it with check_exists(value, values, index)"
            )
        idx = _concrete_int(index)
        if idx is None:
            idx_term = _int_term(index, "option index")
        default = self._default()
        term = default
        for cond, vals in reversed(self.cases):
            if idx is not None:
                branch = self._const(vals[idx]) if 0 <= idx < len(vals) else default
            else:
                branch = self._chain(vals, idx_term, default)
            term = branch if cond is None else z3.If(cond, branch, term)
        return term

    def _chain(self, vals: tuple, idx: z3.ArithRef, default: z3.ExprRef) -> z3.ExprRef:
        if not vals:
            return default
        runs: list[tuple[int, Any]] = []  # (last position of the run, value)
        for pos, v in enumerate(vals):
            if runs and runs[-1][1] == v:
                runs[-1] = (pos, v)
            else:
                runs.append((pos, v))
        term = default
        for end, v in reversed(runs):
            term = z3.If(idx <= end, self._const(v), term)
        return z3.If(idx < 0, default, term)

    def contains(self, value: Any, index: Any) -> z3.BoolRef:
        """Z3 Bool: option ``index`` has ``value`` (any of them, for a list of values)."""
        wanted = list(value) if isinstance(value, (list, tuple, set, frozenset)) else [value]
        match = self._matcher(wanted)
        idx = _concrete_int(index)
        idx_term = None if idx is not None else _int_term(index, "option index")
        parts: list[z3.BoolRef] = []
        for cond, vals in self.cases:
            hits = [pos for pos, v in enumerate(vals) if match(v)]
            if idx is not None:
                member: z3.BoolRef = z3.BoolVal(idx in hits)
            else:
                member = _in_positions(idx_term, hits)
            if z3.is_false(member):
                continue
            parts.append(member if cond is None else z3.And(cond, member))
        if not parts:
            return z3.BoolVal(False)
        return parts[0] if len(parts) == 1 else z3.Or(*parts)

    def _matcher(self, wanted: list[Any]) -> Callable[[Any], bool]:
        if self.kind in ("str", "set"):
            folded: set[str] = set()
            for w in wanted:
                if not isinstance(w, str):
                    raise ToolError(f"{self.tool}: check_exists on {self.key!r} takes a string, got {w!r}")
                folded.add(w.casefold())
                if self.key == "Room_types":
                    folded.update(a.casefold() for a in _ROOM_ALIASES.get(w.casefold(), ()))
            if self.kind == "str":
                return lambda v: str(v).casefold() in folded
            return lambda v: any(str(x).casefold() in folded for x in v)
        return lambda v: any(v == w for w in wanted)


def _in_positions(idx: z3.ArithRef, positions: list[int]) -> z3.BoolRef:
    if not positions:
        return z3.BoolVal(False)
    ranges: list[list[int]] = []
    for p in positions:
        if ranges and ranges[-1][1] == p - 1:
            ranges[-1][1] = p
        else:
            ranges.append([p, p])
    parts = [idx == a if a == b else z3.And(idx >= a, idx <= b) for a, b in ranges]
    return parts[0] if len(parts) == 1 else z3.Or(*parts)


# --------------------------------------------------------------------------- info objects
class _CityIndex:
    """The ``cities`` list a city term indexes, and the selected cities data were read for."""

    def __init__(self, cities: Sequence[str], selected: Sequence[str], tool: str):
        self.cities = tuple(cities)
        self.selected = tuple(dict.fromkeys(selected))
        self.tool = tool
        self.index: dict[str, int] = {}
        for i, c in enumerate(self.cities):
            self.index.setdefault(c, i)

    def name_at(self, i: int) -> str:
        if not 0 <= i < len(self.cities):
            raise ToolError(f"{self.tool}: city index {i} is outside the cities list (0..{len(self.cities) - 1})")
        name = self.cities[i]
        if name not in self.selected:
            raise ToolError(
                f"{self.tool}: city index {i} ({name}) was not among the selected cities this info was built for"
            )
        return name

    def by_name(self, name: str) -> str:
        folded = {c.casefold(): c for c in self.selected}
        hit = folded.get(str(name).casefold())
        if hit is None:
            raise ToolError(
                f"{self.tool}: {name!r} is not covered by this info (built for {list(self.selected)})"
                f"{_close(name, self.selected)}"
            )
        return hit

    def symbolic(self, term: z3.ArithRef) -> list[tuple[str, z3.BoolRef]]:
        return [(c, term == self.index[c]) for c in self.selected]


class FlightInfo:
    """Flights for every leg among the origin and the selected cities on every date.

    Built by ``FlightSearch.run_for_all_cities_and_dates``; ``options(from, to, date)`` gives the
    :class:`~tripsmt.planner.db.queries.Flight` rows in option-index order (for turning a model into a plan).
    """

    def __init__(self, origin: str, cities: Sequence[str], selected: Sequence[str], dates: Sequence[str],
                 legs: dict[tuple[str, str, int], tuple[Flight, ...]]):
        self.origin = origin
        self.dates = tuple(dates)
        self.where = _CityIndex(cities, selected, "FlightSearch")
        self.legs = legs

    @property
    def cities(self) -> tuple[str, ...]:
        return self.where.cities

    @property
    def selected(self) -> tuple[str, ...]:
        return self.where.selected

    def __repr__(self) -> str:
        n = sum(len(v) for v in self.legs.values())
        return f"<FlightInfo from {self.origin} over {list(self.selected)}: {n} flights on {len(self.dates)} dates>"

    def date_index(self, date: Any) -> int:
        if isinstance(date, str):
            d = _check_date(date)
            if d not in self.dates:
                raise ToolError(f"FlightSearch: {d} is not one of the dates {list(self.dates)}")
            return self.dates.index(d)
        i = _concrete_int(date)
        if i is None or not 0 <= i < len(self.dates):
            raise ToolError(f"FlightSearch: date index {date!r} is outside 0..{len(self.dates) - 1}")
        return i

    def options(self, from_city: str, to_city: str, date: Any) -> tuple[Flight, ...]:
        """Flights from ``from_city`` to ``to_city`` on ``date`` (index or ISO), in index order."""
        return self.legs.get((from_city, to_city, self.date_index(date)), ())

    def flight(self, from_city: str, to_city: str, date: Any, index: int) -> Flight | None:
        opts = self.options(from_city, to_city, date)
        return opts[index] if 0 <= index < len(opts) else None

    def endpoint(self, term: Any) -> list[tuple[str, z3.BoolRef | None]]:
        return _transport_endpoint(self.where, self.origin, term)

    def date_options(self, term: Any) -> list[tuple[int, z3.BoolRef | None]]:
        if isinstance(term, str) or _concrete_int(term) is not None:
            return [(self.date_index(term), None)]
        t = _int_term(term, "FlightSearch date term")
        return [(d, t == d) for d in range(len(self.dates))]


def _transport_endpoint(where: _CityIndex, origin: str, term: Any) -> list[tuple[str, z3.BoolRef | None]]:
    if isinstance(term, str):
        if term.casefold() == origin.casefold():
            return [(origin, None)]
        return [(where.by_name(term), None)]
    i = _concrete_int(term)
    if i is not None:
        return [(origin if i == ORIGIN else where.name_at(i), None)]
    t = _int_term(term, f"{where.tool} city term")
    return [(origin, t == ORIGIN)] + where.symbolic(t)


class DrivingInfo:
    """Drivable routes among the origin and the selected cities (``DistanceSearch.run_for_all_cities``)."""

    def __init__(self, origin: str, cities: Sequence[str], selected: Sequence[str],
                 routes: dict[tuple[str, str], Drive]):
        self.origin = origin
        self.where = _CityIndex(cities, selected, "DistanceSearch")
        self.routes = routes

    @property
    def cities(self) -> tuple[str, ...]:
        return self.where.cities

    @property
    def selected(self) -> tuple[str, ...]:
        return self.where.selected

    def __repr__(self) -> str:
        return f"<DrivingInfo from {self.origin} over {list(self.selected)}: {len(self.routes)} drivable legs>"

    def route(self, from_city: str, to_city: str) -> Drive | None:
        """The drive from ``from_city`` to ``to_city``, or ``None`` when not drivable."""
        return self.routes.get((from_city, to_city))

    def endpoint(self, term: Any) -> list[tuple[str, z3.BoolRef | None]]:
        return _transport_endpoint(self.where, self.origin, term)


class PlaceInfo:
    """Restaurants, attractions or accommodations of the selected cities (``*.run_for_all_cities``).

    ``options(city)`` gives the rows in option-index order. One object answers every key of its
    tool; the two objects that some ``run_for_all_cities`` return are two views of the same data.
    """

    def __init__(self, tool: str, view: str, cities: Sequence[str], selected: Sequence[str],
                 rows: dict[str, tuple]):
        self.tool = tool
        self.view = view
        self.where = _CityIndex(cities, selected, tool)
        self.rows = rows

    @property
    def cities(self) -> tuple[str, ...]:
        return self.where.cities

    @property
    def selected(self) -> tuple[str, ...]:
        return self.where.selected

    def __repr__(self) -> str:
        counts = {c: len(self.rows.get(c, ())) for c in self.selected}
        return f"<{self.tool} {self.view} info: {counts}>"

    def options(self, city: str) -> tuple:
        return self.rows.get(city, ())

    def option(self, city: str, index: int):
        opts = self.options(city)
        return opts[index] if 0 <= index < len(opts) else None

    def city_options(self, term: Any) -> list[tuple[str, z3.BoolRef | None]]:
        if isinstance(term, str):
            return [(self.where.by_name(term), None)]
        i = _concrete_int(term)
        if i is not None:
            return [] if i == NONE else [(self.where.name_at(i), None)]
        return self.where.symbolic(_int_term(term, f"{self.tool} city term"))


# --------------------------------------------------------------------------- tools
class _Tool:
    _name = "tool"

    def __init__(self, db: TravelDB):
        if not isinstance(db, TravelDB):
            raise TypeError(f"{type(self).__name__} needs a TravelDB, got {type(db).__name__}")
        self._db = db
        self._city_map: dict[str, str] | None = None

    def __repr__(self) -> str:
        return f"<{self._name}>"

    def _city(self, name: Any) -> str:
        if not isinstance(name, str):
            raise ToolError(f"{self._name}: a city name must be a string, got {name!r}")
        if self._city_map is None:
            self._city_map = {c.casefold(): c for c in self._db.city_names()}
        hit = self._city_map.get(name.strip().casefold())
        if hit is None:
            raise ToolError(f"{self._name}: unknown city {name!r}{_close(name, self._city_map.values())}")
        return hit

    def _cities(self, cities: Any, what: str) -> list[str]:
        if isinstance(cities, str):
            cities = [cities]
        try:
            items = list(cities)
        except TypeError:
            raise ToolError(f"{self._name}: {what} must be a list of city names, got {cities!r}") from None
        return [self._city(c) for c in items]

    def _selected(self, cities: Any, selected: Any) -> tuple[list[str], list[str]]:
        if isinstance(cities, str):
            cities = [cities]
        try:
            listed = list(cities)
        except TypeError:
            raise ToolError(f"{self._name}: cities must be a list of city names, got {cities!r}") from None
        if self._city_map is None:
            self._city_map = {c.casefold(): c for c in self._db.city_names()}
        # only the selected cities must be known; the others just hold their index
        all_cities = [self._city_map.get(c.strip().casefold(), c) if isinstance(c, str) else c for c in listed]
        chosen = self._cities(selected, "selected_cities")
        missing = [c for c in chosen if c not in all_cities]
        if missing:
            raise ToolError(f"{self._name}: selected cities {missing} are not in the cities list {all_cities}")
        return all_cities, chosen

    def _dates(self, dates: Any) -> list[str]:
        if dates is None:
            return []
        if isinstance(dates, str):
            dates = [dates]
        return [_check_date(d) for d in dates]


class CitySearchTool(_Tool):
    """Candidate destination cities of a state."""

    _name = "CitySearch"

    def run(self, state: str, origin: str, dates: Sequence[str] | None = None) -> list[str]:
        """All cities of ``state``, those reachable from ``origin`` listed first.

        Takes a state name, the origin city and the trip's ISO dates; returns city names. Cities
        with transport both ways between ``origin`` and them (a flight on one of ``dates`` or a
        drive) come first, then one-way, then the rest; within a group, cities with flights both
        ways, then one way, come first; then alphabetical. The origin stays in the list if it is
        in the state: remove it yourself.
        Example: cities = CitySearch.run('Minnesota', 'Atlanta', ['2022-03-16', '2022-03-17'])
        """
        states = self._db.state_names()
        folded = {s.casefold(): s for s in states}
        if not isinstance(state, str) or state.strip().casefold() not in folded:
            if isinstance(state, str) and self._db.has_city(state.strip()):
                raise ToolError(f"CitySearch: {state!r} is a city, not a state; use cities = [{state.strip()!r}]")
            raise ToolError(f"CitySearch: unknown state {state!r}{_close(str(state), states)}")
        state = folded[state.strip().casefold()]
        origin = self._city(origin)
        days = self._dates(dates)
        fly_to: set[str] = set()
        fly_from: set[str] = set()
        for d in days or [None]:
            fly_to.update(f.destination for f in self._db.flights_from(origin, d))
            fly_from.update(f.origin for f in self._db.flights_to(origin, d))
        drive_to = {d.destination for d in self._db.drives_from(origin)}
        cities = self._db.cities_in_state(state)
        drive_from = {c for c in cities if self._db.drive(c, origin) is not None}

        def rank(c: str) -> tuple[int, int, str]:
            ways = (c in fly_to or c in drive_to) + (c in fly_from or c in drive_from)
            flights = (c in fly_to) + (c in fly_from)
            return (-ways, -flights, c)

        return sorted(cities, key=rank)


class FlightSearchTool(_Tool):
    """Flights between cities on dates."""

    _name = "FlightSearch"

    def run(self, origin: str, destination: str, date: str) -> list[dict[str, Any]]:
        """The flights from ``origin`` to ``destination`` on ISO ``date``, cheapest first.

        Returns a list of dicts with 'FlightNumber', 'Price', 'DepTime', 'ArrTime' (as 'hh:mm'),
        'Duration', 'Distance', 'Airline', 'Nonstop', 'OriginCityName', 'DestCityName', 'FlightDate'
        (TravelPlanner's flights are direct: 'Nonstop' is True when the data do not say).
        A flight's position in this list is its flight index in get_info_for_index.
        Example: FlightSearch.run('Atlanta', 'Minneapolis', '2022-03-16')
        """
        o, d, day = self._city(origin), self._city(destination), _check_date(date)
        return [
            {
                "FlightNumber": f.flight_number,
                "Price": f.price,
                "DepTime": f.dep_time,
                "ArrTime": f.arr_time,
                "Duration": f.duration,
                "Distance": f.distance_km,
                "Airline": f.airline,
                "Nonstop": True if f.nonstop is None else f.nonstop,
                "OriginCityName": f.origin,
                "DestCityName": f.destination,
                "FlightDate": day,
            }
            for f in self._db.flights(o, d, day)
        ]

    def run_for_all_cities_and_dates(self, origin: str, cities: Sequence[str], selected_cities: Sequence[str],
                                     dates: Sequence[str]) -> FlightInfo:
        """Collect the flights of every leg among ``origin`` and ``selected_cities`` on every date.

        ``cities`` is the list that city terms index; ``selected_cities`` (a sub-list) the cities of
        this trip; ``dates`` the trip's ISO dates, which date terms index. Returns flight_info for
        FlightSearch.get_info.
        Example: flight_info = FlightSearch.run_for_all_cities_and_dates('Atlanta', cities, [city_0, city_1], query_json['date'])
        """
        o = self._city(origin)
        all_cities, chosen = self._selected(cities, selected_cities)
        days = self._dates(dates)
        if not days:
            raise ToolError("FlightSearch: dates must list at least one ISO date")
        nodes = list(dict.fromkeys([o, *chosen]))
        legs: dict[tuple[str, str, int], tuple[Flight, ...]] = {}
        for a in nodes:
            for b in nodes:
                if a == b:
                    continue
                for di, day in enumerate(days):
                    found = self._db.flights(a, b, day)
                    if found:
                        legs[(a, b, di)] = found
        return FlightInfo(o, all_cities, chosen, days, legs)

    def get_info(self, flight_info: FlightInfo, from_term: Any, to_term: Any, date_term: Any,
                 key: str) -> tuple[Values, z3.ArithRef]:
        """Values of ``key`` for the flights of one leg, and how many flights there are.

        ``from_term``/``to_term``: a city name, or a Z3 Int indexing ``cities`` (-1 = the origin).
        ``date_term``: a Z3 Int indexing the dates (or an int / ISO date). ``key``: 'Price' ($ per
        person), 'DepTime', 'ArrTime' (hours, 17.5 = 17:30; next-day arrivals add 24), 'Duration'
        (hours), 'Distance' (km), 'Nonstop' (Bool), 'Airline', 'FlightNumber' (strings). Returns
        (values, length): length is a Z3 Int, 0 when there is no flight.
        Example: prices, n = FlightSearch.get_info(flight_info, 'Atlanta', variables['city'][0], variables['departure_dates'][0], 'Price')
        """
        if not isinstance(flight_info, FlightInfo):
            raise ToolError("FlightSearch.get_info: the first argument must come from run_for_all_cities_and_dates")
        k = _key(_FLIGHT_KEYS, key, "FlightSearch")
        cases = []
        for a, ca in flight_info.endpoint(from_term):
            for b, cb in flight_info.endpoint(to_term):
                if a == b:
                    continue
                for di, cd in flight_info.date_options(date_term):
                    found = flight_info.legs.get((a, b, di))
                    if found:
                        cases.append((_and([ca, cb, cd]), tuple(k.get(f) for f in found)))
        values = Values(k.name, k.kind, cases, "FlightSearch")
        return values, values.length()

    def get_info_for_index(self, values: Values, index: Any) -> z3.ExprRef:
        """The value at flight ``index`` (a Z3 Int or int) of values from get_info, as a Z3 term.

        Index -1 (no flight) or out of range gives 0 (False / "" for Nonstop / strings).
        Example: flight_0_price = 2 * FlightSearch.get_info_for_index(prices, variables['flight_index'][0])
        """
        return _values(values, "FlightSearch").at(index)

    def check_exists(self, value: Any, values: Values, index: Any) -> z3.BoolRef:
        """Z3 Bool: flight ``index`` has ``value`` for the key of ``values`` (a list means any of them).

        Example: FlightSearch.check_exists(['United', 'Delta'], airlines, variables['flight_index'][0])
        """
        return _values(values, "FlightSearch").contains(value, index)


class DistanceSearchTool(_Tool):
    """Drives between cities."""

    _name = "DistanceSearch"

    def run(self, origin: str, destination: str) -> dict[str, Any] | None:
        """The drive from ``origin`` to ``destination``, or None when it cannot be driven.

        Returns a dict with 'Distance' (km), 'Duration' (as written), 'DurationHours',
        'SelfDrivingCost' ($ per car of 5) and 'TaxiCost' ($ per taxi of 4).
        Example: DistanceSearch.run('Atlanta', 'Savannah')
        """
        d = self._db.drive(self._city(origin), self._city(destination))
        if d is None:
            return None
        return {
            "origin": d.origin,
            "destination": d.destination,
            "Distance": d.distance_km,
            "Duration": d.duration,
            "DurationHours": round(d.duration_minutes / 60, 2),
            "SelfDrivingCost": d.self_driving_cost,
            "TaxiCost": d.taxi_cost,
        }

    def run_for_all_cities(self, origin: str, cities: Sequence[str], selected_cities: Sequence[str]) -> DrivingInfo:
        """Collect the drive of every leg among ``origin`` and ``selected_cities``.

        ``cities`` is the list that city terms index. Returns driving_info for DistanceSearch.get_info.
        Example: driving_info = DistanceSearch.run_for_all_cities('Atlanta', cities, [city_0, city_1])
        """
        o = self._city(origin)
        all_cities, chosen = self._selected(cities, selected_cities)
        nodes = list(dict.fromkeys([o, *chosen]))
        routes = {}
        for a in nodes:
            for b in nodes:
                if a != b:
                    d = self._db.drive(a, b)
                    if d is not None:
                        routes[(a, b)] = d
        return DrivingInfo(o, all_cities, chosen, routes)

    def get_info(self, driving_info: DrivingInfo, from_term: Any, to_term: Any,
                 key: str) -> tuple[z3.ArithRef, z3.ArithRef]:
        """The ``key`` of the drive between two cities, and 1 if it can be driven else 0.

        ``from_term``/``to_term``: a city name, or a Z3 Int indexing ``cities`` (-1 = the origin).
        ``key``: 'Distance' (km), 'Duration' (hours; paper-style code uses it as the arrival
        time), 'SelfDrivingCost' or 'TaxiCost' ($ per vehicle, rounded down as TravelPlanner does).
        Returns (value, length) as Z3 terms; value is 0 when there is no drive.
        Example: driving_0_distance, driving_0_length = DistanceSearch.get_info(driving_info, 'Atlanta', variables['city'][0], 'Distance')
        """
        if not isinstance(driving_info, DrivingInfo):
            raise ToolError("DistanceSearch.get_info: the first argument must come from run_for_all_cities")
        k = _key(_DRIVE_KEYS, key, "DistanceSearch")
        cases = []
        for a, ca in driving_info.endpoint(from_term):
            for b, cb in driving_info.endpoint(to_term):
                d = driving_info.routes.get((a, b)) if a != b else None
                if d is not None:
                    cases.append((_and([ca, cb]), (k.get(d),)))
        values = Values(k.name, k.kind, cases, "DistanceSearch")
        return values.at(0), values.length()


class AttractionSearchTool(_Tool):
    """Attractions of cities."""

    _name = "AttractionSearch"

    def run(self, city: str) -> list[dict[str, Any]]:
        """The attractions of ``city``: dicts with 'Name', 'City', 'Categories', 'Rating'.

        A position in this list is the attraction index.
        Example: AttractionSearch.run('Minneapolis')
        """
        c = self._city(city)
        return [
            {"Name": a.name, "City": a.city, "Categories": sorted(a.categories), "Rating": a.rating}
            for a in self._db.attractions(c)
        ]

    def run_for_all_cities(self, cities: Sequence[str], selected_cities: Sequence[str]) -> PlaceInfo:
        """Collect the attractions of ``selected_cities``; ``cities`` is the list city terms index.

        Example: attraction_info = AttractionSearch.run_for_all_cities(cities, [city_0, city_1])
        """
        all_cities, chosen = self._selected(cities, selected_cities)
        rows = {c: tuple(self._db.attractions(c)) for c in chosen}
        return PlaceInfo("AttractionSearch", "attraction", all_cities, chosen, rows)

    def get_info(self, info: PlaceInfo, city_term: Any, key: str | None = None):
        """Number of attractions in a city as a Z3 Int (0 for city -1 or no data).

        ``city_term``: a Z3 Int indexing ``cities``, -1 for none, or a city name. With ``key``
        ('Categories', 'Rating', 'Name') returns (values, length) instead.
        Example: n = AttractionSearch.get_info(attraction_info, variables['attraction_in_which_city'][i])
        """
        values = _place_values(info, "AttractionSearch", _ATTRACTION_KEYS, city_term, key or "Name")
        return values.length() if key is None else (values, values.length())

    def get_info_for_index(self, values: Values, index: Any) -> z3.ExprRef:
        """The value at attraction ``index`` of values from get_info(info, city, key), as a Z3 term.

        Example: AttractionSearch.get_info_for_index(ratings, variables['attraction_index'][0])
        """
        return _values(values, "AttractionSearch").at(index)

    def check_exists(self, value: Any, values: Values, index: Any) -> z3.BoolRef:
        """Z3 Bool: attraction ``index`` has ``value`` (e.g. a category; a list means any of them).

        Example: AttractionSearch.check_exists('Museum', categories, variables['attraction_index'][0])
        """
        return _values(values, "AttractionSearch").contains(value, index)


class RestaurantSearchTool(_Tool):
    """Restaurants of cities."""

    _name = "RestaurantSearch"

    def run(self, city: str) -> list[dict[str, Any]]:
        """The restaurants of ``city``, cheapest first: dicts with 'Name', 'City', 'Price'
        (average cost per person per meal), 'Cuisines', 'Rating'.

        A position in this list is the restaurant index.
        Example: RestaurantSearch.run('Minneapolis')
        """
        c = self._city(city)
        return [
            {"Name": r.name, "City": r.city, "Price": r.average_cost, "Cuisines": sorted(r.cuisines),
             "Rating": r.rating}
            for r in self._db.restaurants(c)
        ]

    def run_for_all_cities(self, cities: Sequence[str], selected_cities: Sequence[str]) -> tuple[PlaceInfo, PlaceInfo]:
        """Collect the restaurants of ``selected_cities``; ``cities`` is the list city terms index.

        Returns (price_info, cuisine_info) for RestaurantSearch.get_info (each accepts every key).
        Example: restaurant_price, restaurant_cuisines = RestaurantSearch.run_for_all_cities(cities, [city_0])
        """
        all_cities, chosen = self._selected(cities, selected_cities)
        rows = {c: tuple(self._db.restaurants(c)) for c in chosen}
        return (
            PlaceInfo("RestaurantSearch", "price", all_cities, chosen, rows),
            PlaceInfo("RestaurantSearch", "cuisine", all_cities, chosen, rows),
        )

    def get_info(self, info: PlaceInfo, city_term: Any, key: str) -> tuple[Values, z3.ArithRef]:
        """Values of ``key`` for the restaurants of a city, and how many there are.

        ``city_term``: a Z3 Int indexing ``cities``, -1 for none (meals at the origin: length 0),
        or a city name. ``key``: 'Price' ($ per person per meal), 'Cuisines' (use check_exists),
        'Rating', 'Name'. Returns (values, length); length is a Z3 Int.
        Example: prices, n = RestaurantSearch.get_info(restaurant_price, variables['restaurant_in_which_city'][i], 'Price')
        """
        values = _place_values(info, "RestaurantSearch", _RESTAURANT_KEYS, city_term, key)
        return values, values.length()

    def get_info_for_index(self, values: Values, index: Any) -> z3.ExprRef:
        """The value at restaurant ``index`` of values from get_info, as a Z3 term (0 for -1).

        Example: RestaurantSearch.get_info_for_index(prices, variables['restaurant_index'][i])
        """
        return _values(values, "RestaurantSearch").at(index)

    def check_exists(self, cuisine: Any, values: Values, index: Any) -> z3.BoolRef:
        """Z3 Bool: restaurant ``index`` serves ``cuisine`` (values from get_info(..., 'Cuisines')).

        False for index -1 or a city without data.
        Example: RestaurantSearch.check_exists('Italian', cuisines, variables['restaurant_index'][i])
        """
        return _values(values, "RestaurantSearch").contains(cuisine, index)


class AccommodationSearchTool(_Tool):
    """Accommodations of cities."""

    _name = "AccommodationSearch"

    def run(self, city: str) -> list[dict[str, Any]]:
        """The accommodations of ``city``, cheapest first: dicts with 'Name', 'City', 'Price' (per
        night), 'Room_types', 'House_rules', 'Minimum_nights', 'Maximum_occupancy', 'Rating'.

        A position in this list is the accommodation index.
        Example: AccommodationSearch.run('Minneapolis')
        """
        c = self._city(city)
        return [
            {"Name": a.name, "City": a.city, "Price": a.price, "Room_types": a.room_type,
             "House_rules": sorted(a.rules), "Minimum_nights": a.minimum_nights,
             "Maximum_occupancy": a.maximum_occupancy, "Rating": a.rating}
            for a in self._db.accommodations(c)
        ]

    def run_for_all_cities(self, cities: Sequence[str], selected_cities: Sequence[str]) -> tuple[PlaceInfo, PlaceInfo]:
        """Collect the accommodations of ``selected_cities``; ``cities`` is the list city terms index.

        Returns (accommodation_info, accommodation_constraints) for AccommodationSearch.get_info
        (each accepts every key).
        Example: accommodation_info, accommodation_constraints = AccommodationSearch.run_for_all_cities(cities, [city_0])
        """
        all_cities, chosen = self._selected(cities, selected_cities)
        rows = {c: tuple(self._db.accommodations(c)) for c in chosen}
        return (
            PlaceInfo("AccommodationSearch", "info", all_cities, chosen, rows),
            PlaceInfo("AccommodationSearch", "constraints", all_cities, chosen, rows),
        )

    def get_info(self, info: PlaceInfo, city_term: Any, key: str) -> tuple[Values, z3.ArithRef]:
        """Values of ``key`` for the accommodations of a city, and how many there are.

        ``city_term``: a Z3 Int indexing ``cities``, -1 for none, or a city name. ``key``: 'Price'
        ($ per night), 'Maximum_occupancy', 'Minimum_nights' (Real numbers), 'Room_types'
        (string), 'House_rules' (use check_exists), 'Rating', 'Name'. Returns (values, length).
        Example: prices, n = AccommodationSearch.get_info(accommodation_info, variables['city'][0], 'Price')
        """
        values = _place_values(info, "AccommodationSearch", _ACCOMMODATION_KEYS, city_term, key)
        return values, values.length()

    def get_info_for_index(self, values: Values, index: Any) -> z3.ExprRef:
        """The value at accommodation ``index`` of values from get_info, as a Z3 term (0 for -1).

        Example: nights = AccommodationSearch.get_info_for_index(min_nights, variables['accommodation_index'][0])
        """
        return _values(values, "AccommodationSearch").at(index)

    def check_exists(self, value: Any, values: Values, index: Any) -> z3.BoolRef:
        """Z3 Bool: accommodation ``index`` has ``value``: a room type ('Entire home/apt',
        'Private room', 'Shared room'; also 'entire room', 'not shared room') or a house rule
        ('No parties', 'No smoking', 'No pets', 'No visitors', 'No children under 10').

        Example: AccommodationSearch.check_exists('No parties', house_rules, variables['accommodation_index'][0]) == False
        """
        values = _values(values, "AccommodationSearch")
        if values.key == "House_rules":
            known = getattr(self, "_known_rules", None) or _names(self._db, "house_rules")
            self._known_rules = known
            for w in value if isinstance(value, (list, tuple, set, frozenset)) else [value]:
                if isinstance(w, str) and w.casefold() not in {k.casefold() for k in known}:
                    if f"no {w}".casefold() in {k.casefold() for k in known}:
                        raise ToolError(
                            f"AccommodationSearch: house rules read like 'No {w}', not {w!r}: "
                            f"check_exists('No {w}', ...) == False keeps {w} allowed"
                        )
        return values.contains(value, index)


def _names(db: TravelDB, table: str) -> list[str]:
    return [r[0] for r in db.conn.execute(f"SELECT name FROM {table} ORDER BY name")]


def _values(values: Any, tool: str) -> Values:
    if not isinstance(values, Values):
        raise ToolError(f"{tool}: expected the values returned by {tool}.get_info, got {type(values).__name__}")
    return values


def _place_values(info: Any, tool: str, keys: tuple[_Key, ...], city_term: Any, key: str) -> Values:
    if not isinstance(info, PlaceInfo) or info.tool != tool:
        raise ToolError(f"{tool}.get_info: the first argument must come from {tool}.run_for_all_cities")
    k = _key(keys, key, tool)
    cases = []
    for city, cond in info.city_options(city_term):
        rows = info.rows.get(city, ())
        if rows:
            cases.append((cond, tuple(k.get(r) for r in rows)))
    return Values(k.name, k.kind, cases, tool)


# --------------------------------------------------------------------------- helpers
def _lt(a: Any, b: int) -> Any:
    i = _concrete_int(a)
    return (i < b) if i is not None else (a < b)


def _eq(a: Any, b: int) -> Any:
    i = _concrete_int(a)
    return (i == b) if i is not None else (a == b)


def _if(cond: Any, a: Any, b: Any) -> Any:
    if isinstance(cond, bool):
        return a if cond else b
    return z3.If(cond, a, b)


def get_city_list(city_vars: Sequence[Any], days: int, departure_dates: Sequence[Any]) -> list[z3.ArithRef]:
    """Where the traveller is at the start of each day: a list of ``days + 1`` Z3 Int city terms.

    ``city_vars``: the destination city terms (indexes into ``cities``), in visiting order;
    ``departure_dates``: the day index of each transportation (one more than the cities).
    Element ``d`` is the city at the start of day ``d`` and element ``d + 1`` the city at its end;
    the origin is -1 (so the first and last elements are -1).
    Example: city_list = get_city_list(variables['city'], 5, variables['departure_dates'])
    """
    if not isinstance(days, int) or days < 1:
        raise ToolError(f"get_city_list: days must be a positive int, got {days!r}")
    cities = [_int_term(c, "get_city_list city") for c in city_vars]
    deps = list(departure_dates)
    if len(deps) != len(cities) + 1:
        raise ToolError(
            f"get_city_list: {len(cities)} cities need {len(cities) + 1} departure dates, got {len(deps)}"
        )
    for d in deps:
        _int_term(d, "get_city_list departure date")
    after = [*cities, z3.IntVal(ORIGIN)]  # where each transportation lands
    out = []
    for day in range(days + 1):
        term: Any = z3.IntVal(ORIGIN)
        for j, dep in enumerate(deps):  # the last transportation that left before `day` wins
            term = _if(_lt(dep, day), after[j], term)
        out.append(term)
    return out


def get_arrivals_list(arrival_terms: Sequence[Any], days: int, departure_dates: Sequence[Any]) -> list[z3.ArithRef]:
    """The arrival hour on each day: a list of ``days`` Z3 Real terms.

    ``arrival_terms``: the arrival hour of each transportation (e.g. If(flight, flight_arrtime,
    driving_arrtime)); ``departure_dates``: the day index of each transportation. On a travel day
    the element is that arrival hour; on any other day it is -1 ("arrived before the day began"),
    so tests like ``arrives[d] > 18`` are false there.
    Example: arrives = get_arrivals_list([t0_arrtime, t1_arrtime], 3, variables['departure_dates'])
    """
    if not isinstance(days, int) or days < 1:
        raise ToolError(f"get_arrivals_list: days must be a positive int, got {days!r}")
    arrs = [_num_term(a, "get_arrivals_list arrival") for a in arrival_terms]
    deps = list(departure_dates)
    if len(arrs) != len(deps):
        raise ToolError(
            f"get_arrivals_list: {len(arrs)} arrival terms but {len(deps)} departure dates; give one per transportation"
        )
    for d in deps:
        _int_term(d, "get_arrivals_list departure date")
    out = []
    for day in range(days):
        term: Any = z3.RealVal(NO_ARRIVAL)
        for j in reversed(range(len(deps))):
            term = _if(_eq(deps[j], day), arrs[j], term)
        out.append(term)
    return out


_MAX_LEAVES = 256


def _tree(t: z3.ExprRef):
    """Read ``t`` as an ``If`` tree over rational constants: ('leaf', Fraction) | ('ite', c, A, B) | None."""
    if z3.is_int_value(t):
        return ("leaf", Fraction(t.as_long()))
    if z3.is_rational_value(t):
        return ("leaf", t.as_fraction())
    if not z3.is_app(t):
        return None
    k = t.decl().kind()
    if k == z3.Z3_OP_ITE:
        a, b = _tree(t.arg(1)), _tree(t.arg(2))
        if a is None or b is None or _leaves(a) + _leaves(b) > _MAX_LEAVES:
            return None
        return ("ite", t.arg(0), a, b)
    if k in (z3.Z3_OP_TO_REAL,):
        return _tree(t.arg(0))
    ops: dict[int, Callable[[Fraction, Fraction], Fraction]] = {
        z3.Z3_OP_ADD: lambda x, y: x + y,
        z3.Z3_OP_SUB: lambda x, y: x - y,
        z3.Z3_OP_MUL: lambda x, y: x * y,
        z3.Z3_OP_DIV: lambda x, y: x / y if y else Fraction(0),
    }
    if k == z3.Z3_OP_UMINUS:
        a = _tree(t.arg(0))
        return None if a is None else _map(a, lambda x: -x)
    if k in ops and t.num_args() >= 1:
        acc = _tree(t.arg(0))
        for i in range(1, t.num_args()):
            nxt = _tree(t.arg(i))
            if acc is None or nxt is None or _leaves(acc) * _leaves(nxt) > _MAX_LEAVES:
                return None
            acc = _combine(acc, nxt, ops[k])
        return acc
    return None


def _leaves(tree) -> int:
    return 1 if tree[0] == "leaf" else _leaves(tree[2]) + _leaves(tree[3])


def _map(tree, f):
    if tree[0] == "leaf":
        return ("leaf", f(tree[1]))
    return ("ite", tree[1], _map(tree[2], f), _map(tree[3], f))


def _combine(a, b, f):
    if a[0] == "leaf":
        return _map(b, lambda y: f(a[1], y))
    return ("ite", a[1], _combine(a[2], b, f), _combine(a[3], b, f))


def _build_ceil(tree) -> z3.ArithRef:
    if tree[0] == "leaf":
        return z3.IntVal(math.ceil(tree[1]))
    a, b = _build_ceil(tree[2]), _build_ceil(tree[3])
    if z3.is_int_value(a) and z3.is_int_value(b) and a.as_long() == b.as_long():
        return a
    return z3.If(tree[1], a, b)


def convert_to_int(real_term: Any) -> z3.ArithRef:
    """Round a number up to a Z3 Int: the smallest integer >= ``real_term`` (a ceiling).

    Use it for counts such as rooms needed = ceil(people / maximum occupancy). An Int term is
    returned unchanged.
    Example: num_room = convert_to_int(RealVal(3) / AccommodationSearch.get_info_for_index(occupancy, variables['accommodation_index'][0]))
    """
    if isinstance(real_term, bool):
        raise ToolError(f"convert_to_int: expected a number or a Z3 Int/Real, got {real_term!r}")
    if isinstance(real_term, (int, float, Fraction)):
        return z3.IntVal(math.ceil(Fraction(real_term)))
    t = _num_term(real_term, "convert_to_int argument")
    if z3.is_int(t):
        return t
    tree = _tree(t)
    if tree is not None:
        return _build_ceil(tree)
    return -z3.ToInt(-t)


# --------------------------------------------------------------------------- toolbox
#: the names :func:`toolbox` puts in the namespace of generated code
TOOLBOX_NAMES = (
    "CitySearch",
    "FlightSearch",
    "DistanceSearch",
    "AttractionSearch",
    "RestaurantSearch",
    "AccommodationSearch",
    "get_arrivals_list",
    "get_city_list",
    "convert_to_int",
)

CitySearch = CitySearchTool
FlightSearch = FlightSearchTool
DistanceSearch = DistanceSearchTool
AttractionSearch = AttractionSearchTool
RestaurantSearch = RestaurantSearchTool
AccommodationSearch = AccommodationSearchTool

_TOOL_CLASSES = {
    "CitySearch": CitySearchTool,
    "FlightSearch": FlightSearchTool,
    "DistanceSearch": DistanceSearchTool,
    "AttractionSearch": AttractionSearchTool,
    "RestaurantSearch": RestaurantSearchTool,
    "AccommodationSearch": AccommodationSearchTool,
}
_HELPERS = {
    "get_arrivals_list": get_arrivals_list,
    "get_city_list": get_city_list,
    "convert_to_int": convert_to_int,
}


def toolbox(db: TravelDB | str | Path) -> dict[str, object]:
    """The namespace step->code programs see: the six tools bound to ``db`` and the three helpers.

    Nothing in it opens files or reaches the OS; Z3's names and ``math`` are the sandbox's to add.
    Example: exec(code, {**z3_names, **toolbox(db), 'query_json': query, 'variables': {}})
    """
    if not isinstance(db, TravelDB):
        db = TravelDB(db)
    box: dict[str, object] = {name: cls(db) for name, cls in _TOOL_CLASSES.items()}
    box.update(_HELPERS)
    return box


def api_docs() -> dict[str, str]:
    """``{"FlightSearch.get_info": "<call shape>\\n<docstring>", ...}`` for every public call, for the prompts."""
    out: dict[str, str] = {}
    for name, cls in _TOOL_CLASSES.items():
        for meth in ("run", "run_for_all_cities_and_dates", "run_for_all_cities", "get_info",
                     "get_info_for_index", "check_exists"):
            fn = cls.__dict__.get(meth)
            if fn is not None:
                out[f"{name}.{meth}"] = f"{name}.{meth}{call_shape(fn)}\n{_plain_doc(fn)}"
    for name, fn in _HELPERS.items():
        out[name] = f"{name}{call_shape(fn)}\n{_plain_doc(fn)}"
    return out


def _plain_doc(fn: Callable) -> str:
    return (inspect.getdoc(fn) or "").replace("``", "`")


def call_shape(fn: Callable) -> str:
    """``"(origin, destination, date)"``: the parameters as a prompt shows them, without ``self`` or types."""
    parts = []
    for p in inspect.signature(fn).parameters.values():
        if p.name == "self":
            continue
        parts.append(p.name if p.default is p.empty else f"{p.name}={p.default!r}")
    return "(" + ", ".join(parts) + ")"


def reference_markdown() -> str:
    """The API reference of this module as Markdown (docs/tools.md is generated from it)."""
    lines = [
        "## Step->code API (`tripsmt.planner.tools.paper`)",
        "",
        "Generated code runs with the names of `toolbox(db)`: "
        + ", ".join(f"`{n}`" for n in TOOLBOX_NAMES) + ".",
        "",
        _conventions_text(),
        "",
        "",
    ]
    for doc in api_docs().values():
        shape, _, body = doc.partition("\n")
        lines += [f"### `{shape}`", "", body, ""]
    return "\n".join(lines).rstrip() + "\n"


def _conventions_text() -> str:
    """The module docstring from "Conventions" on, with its RST underlines made Markdown headings."""
    doc = __doc__ or ""
    lines = doc[doc.index("Conventions"):].rstrip().splitlines()
    out = []
    for i, line in enumerate(lines):
        if set(line) == {"-"}:
            continue
        if i + 1 < len(lines) and lines[i + 1] and set(lines[i + 1]) == {"-"}:
            out += [f"### {line}", ""]
        else:
            out.append(line)
    return "\n".join(out).replace("``", "`").replace(":func:", "").replace(":data:", "").replace(
        ":class:", "")

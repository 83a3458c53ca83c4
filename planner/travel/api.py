"""The travel section API: what every section's code calls, whether a model wrote it or it is the
reference code rendered from the spec. One contract - a section's fallback *is* its reference
code, calling these same functions.

Code runs section by section in one namespace (see :func:`namespace`)::

    plan.travellers(3)                                   # destination cities
    plan.start_from("Atlanta")
    cities = CitySearch.run("Minnesota")
    plan.visit(cities, count=2)
    plan.travel_dates("2022-03-03", days=5)              # departure dates
    flights = FlightSearch.run(cities)                   # flights
    drives = DistanceSearch.run(cities)                  # driving
    plan.one_way_per_transport(flights, drives)          # transportation methods
    plan.no_self_driving_with_other_modes()
    plan.forbid("self-driving")
    meals = RestaurantSearch.run(cities)                 # restaurants
    plan.three_meals_a_day(meals)
    …

Every call checks its arguments at once (an :class:`ApiError` names the problem, so a model
that wrote a bad call can be told why) and records what it asks for; a section is complete when
its required calls were made (:meth:`TripCalls.end_section`). The reference encoder
(:mod:`tripsmt.planner.encode`) then builds the Z3 encoding from the spec the calls describe
(:meth:`TripCalls.spec`) and the destination candidates they chose (:attr:`TripCalls.candidates`). Objects handed to generated code keep their
state in ``_``-prefixed attributes, which the code sandbox never lets generated code read.
"""

from __future__ import annotations

import datetime as _dt
from dataclasses import dataclass, field
from typing import Any

from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.spec import CUISINES, HOUSE_RULES, ROOM_TYPES, LocalConstraint, TripSpec

#: the transport modes ``plan.forbid`` takes, and the sets of them a trip may forbid
MODES = ("flight", "self-driving", "taxi")
ALLOWED_BANS = ({"flight"}, {"self-driving"}, {"self-driving", "taxi"})


class ApiError(Exception):
    """A call the section API refuses; the message says why in one line."""


@dataclass
class SectionCalls:
    """What one section's code asked for: call name -> arguments (a later call of the same name
    with other arguments is an error, except the repeatable ones)."""

    name: str
    calls: dict[str, Any] = field(default_factory=dict)


#: per section, the calls its code must make (any one of a tuple) and the calls it may make
SECTION_RULES: dict[str, dict[str, tuple]] = {
    "destination cities": {"required": (("travellers",), ("start_from",), ("visit",)),
                           "allowed": ("travellers", "start_from", "city_search", "visit")},
    "departure dates": {"required": (("travel_dates",),), "allowed": ("travel_dates",)},
    "flights": {"required": (("flight_search",),), "allowed": ("flight_search", "non_stop_only", "airlines")},
    "driving": {"required": (("distance_search",),), "allowed": ("distance_search",)},
    "transportation methods": {"required": (("one_way_per_transport",), ("no_self_driving_with_other_modes",)),
                               "allowed": ("one_way_per_transport", "no_self_driving_with_other_modes", "forbid")},
    "restaurants": {"required": (("restaurant_search",), ("three_meals_a_day",)),
                    "allowed": ("restaurant_search", "three_meals_a_day", "require_cuisines")},
    "attractions": {"required": (("attraction_search",), ("one_attraction_a_day",)),
                    "allowed": ("attraction_search", "one_attraction_a_day", "require_categories")},
    "accommodations": {"required": (("accommodation_search",), ("one_stay_per_city",)),
                       "allowed": ("accommodation_search", "one_stay_per_city", "room_type", "house_rule")},
    "budget": {"required": (("budget", "cheapest"),), "allowed": ("budget", "cheapest")},
}
#: calls that may be made several times in a section (their arguments accumulate)
REPEATABLE = {"forbid", "house_rule", "require_cuisines", "require_categories", "airlines"}


class TripCalls:
    """The trusted side of one travel program: the database and the calls its code made so far,
    by section (:meth:`spec` is the trip they describe)."""

    def __init__(self, db: TravelDB):
        self.db = db
        self.sections: dict[str, SectionCalls] = {}
        self.current: str | None = None

    # ------------------------------------------------------------ sections
    def begin_section(self, name: str) -> None:
        """Start (or restart, after a failed attempt) section ``name``: its earlier calls are forgotten."""
        if name not in SECTION_RULES:
            raise ApiError(f"unknown section {name!r}")
        self.sections[name] = SectionCalls(name)
        self.current = name

    def end_section(self) -> None:
        """Check the current section made its required calls (an :class:`ApiError` says which is missing)."""
        name = self.current
        if name is None:
            return
        made = self.sections[name].calls
        for alternatives in SECTION_RULES[name]["required"]:
            if not any(a in made for a in alternatives):
                raise ApiError(f"the {name} section must call {_call_name(alternatives[0])}")
        forbidden = set(made.get("forbid", []))
        if forbidden and forbidden not in ALLOWED_BANS:
            raise ApiError("forbidding " + " and ".join(sorted(forbidden)) + " is not a transport rule this "
                           "planner has (no flight; no self-driving; or flights only = no self-driving and no taxi)")
        if "budget" in made and "cheapest" in made:
            raise ApiError("call plan.budget(…) or plan.cheapest(), not both")
        self.current = None

    def record(self, call: str, value: Any) -> None:
        if self.current is None:
            self.begin_section(_section_of(call))
        section = self.sections[self.current]
        if call not in SECTION_RULES[self.current]["allowed"]:
            raise ApiError(f"{_call_name(call)} belongs in the {_section_of(call)} section, not in {self.current}")
        if call in REPEATABLE:
            section.calls.setdefault(call, [])
            for v in value if isinstance(value, list) else [value]:
                if v not in section.calls[call]:
                    section.calls[call].append(v)
            return
        if call in section.calls and section.calls[call] != value:
            raise ApiError(f"{_call_name(call)} was already called with {section.calls[call]!r}")
        section.calls[call] = value

    def made(self, call: str) -> Any:
        """The arguments of ``call`` in whichever section made it (None if not made)."""
        for s in self.sections.values():
            if call in s.calls:
                return s.calls[call]
        return None

    def need(self, call: str, what: str) -> Any:
        value = self.made(call)
        if value is None:
            raise ApiError(f"{what}: call {_call_name(call)} first")
        return value

    # -------------------------------------------------------------- result
    def spec(self) -> TripSpec:
        """The trip the calls describe, as a spec (what the encoder reads)."""
        visit = self.need("visit", "the trip")
        dates = self.need("travel_dates", "the trip")
        cities = visit["cities"]
        state = visit["state"]
        if state is not None:
            dest: str | list[str] = state
        elif self.db.kind == "unsatchristmas" or len(cities) > 1:
            dest = list(cities)
        else:
            dest = cities[0]
        forbid = set(self.made("forbid") or [])
        transport = None
        if forbid == {"self-driving", "taxi"}:
            transport = "flight"
        elif forbid == {"flight"}:
            transport = "no flight"
        elif forbid == {"self-driving"}:
            transport = "no self-driving"
        rules = self.made("house_rule") or []
        lc = LocalConstraint(
            house_rule=(rules[0] if len(rules) == 1 else list(rules)) if rules else None,
            cuisine=list(self.made("require_cuisines") or []) or None,
            room_type=self.made("room_type"),
            transportation=transport,
            flight_rule="non-stop" if self.made("non_stop_only") else None,
            airlines=list(self.made("airlines") or []) or None,
            attraction_category=list(self.made("require_categories") or []) or None,
        )
        budget = self.made("budget")
        return TripSpec(
            org=self.need("start_from", "the trip"),
            dest=dest,
            days=len(dates),
            visiting_city_number=visit["count"],
            date=list(dates),
            people_number=self.need("travellers", "the trip"),
            budget=float(budget) if budget is not None else None,
            local_constraint=lc,
            extra={"cheapest": True} if self.made("cheapest") else {},
        )

    @property
    def candidates(self) -> list[str]:
        return list(self.need("visit", "the trip")["cities"])

    def effect(self, name: str) -> dict[str, Any]:
        """What section ``name``'s code asked for, as data that compares equal exactly when two
        sections asked for the same (repeatable calls and city lists as sorted sets)."""
        return {call: _normal(value) for call, value in sorted(self.sections[name].calls.items())} \
            if name in self.sections else {}

    def meaning(self) -> dict[str, Any]:
        """The trip the calls state, spec-level: who travels, from where, the candidate cities and
        how many to visit, the dates, every wish (sets, not lists), the budget or the cheapest
        trip - everything the solver's objective is made of besides its own arguments, which
        both programs of a cross-check share. Two programs that state the same trip mean the same."""
        spec = self.spec()
        out = {k: v for k, v in spec.to_dict().items() if k not in ("idx", "query", "level")}
        out["dest"] = _normal(out["dest"])
        out["local_constraint"] = {k: _normal(v) for k, v in sorted(out["local_constraint"].items())
                                   if v not in (None, [], "")}
        out["candidates"] = sorted(self.candidates)
        return out


def _normal(value: Any) -> Any:
    """A call's argument with its order made irrelevant (a set of names, a city list; the dates
    of a trip are in order already)."""
    if isinstance(value, dict):
        return {k: _normal(v) for k, v in sorted(value.items())}
    if isinstance(value, (list, tuple)) and all(isinstance(v, str) for v in value):
        return sorted(dict.fromkeys(value))
    return value


def _call_name(call: str) -> str:
    return {
        "city_search": "CitySearch.run", "flight_search": "FlightSearch.run",
        "distance_search": "DistanceSearch.run", "restaurant_search": "RestaurantSearch.run",
        "attraction_search": "AttractionSearch.run", "accommodation_search": "AccommodationSearch.run",
        "non_stop_only": "flights.non_stop_only", "airlines": "flights.allow_airline",
        "require_cuisines": "meals.require_cuisine", "require_categories": "sights.require_category",
        "room_type": "stays.room_type", "house_rule": "stays.house_rule",
    }.get(call, f"plan.{call}")


def _section_of(call: str) -> str:
    return next(name for name, rules in SECTION_RULES.items() if call in rules["allowed"])


# ======================================================================= the facades
class _Handle:
    """A value generated code holds (``flights``, ``meals``, …): which search made it, for which cities."""

    def __init__(self, calls: TripCalls, kind: str, cities: list[str]):
        self._calls = calls
        self._kind = kind
        self._cities = list(cities)

    def __repr__(self) -> str:
        return f"<{self._kind} in {', '.join(self._cities)}>"


def _check_handle(value: Any, kind: str, call: str) -> None:
    if not isinstance(value, _Handle) or value._kind != kind:
        raise ApiError(f"{call} takes the result of {kind}.run(cities), got {_describe(value)}")


def _describe(value: Any) -> str:
    if isinstance(value, _Handle):
        return f"the result of {value._kind}.run"
    return f"{type(value).__name__} {value!r}"[:80]


def _strings(value: Any, what: str) -> list[str]:
    if isinstance(value, str):
        value = [value]
    if not isinstance(value, (list, tuple)) or not value or not all(isinstance(v, str) for v in value):
        raise ApiError(f"{what} must be a list of names, got {_describe(value)}")
    return list(value)


def _int(value: Any, what: str, low: int = 1) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise ApiError(f"{what} must be a whole number, got {_describe(value)}")
    if value < low:
        raise ApiError(f"{what} must be at least {low}, got {value}")
    return value


def _one_of(value: Any, allowed, what: str) -> str:
    if value not in allowed:
        raise ApiError(f"{what} must be one of {', '.join(map(repr, allowed))}; got {_describe(value)}")
    return value


class Flights(_Handle):
    def non_stop_only(self) -> None:
        """Keep only non-stop flights."""
        self._calls.record("non_stop_only", True)

    def allow_airline(self, name: str) -> None:
        """Fly only with the airlines allowed this way (call once per airline)."""
        if not isinstance(name, str) or name not in set(self._calls.db.airlines()):
            raise ApiError(f"no airline {_describe(name)} in the database")
        self._calls.record("airlines", name)


class Drives(_Handle):
    pass


class Meals(_Handle):
    def require_cuisine(self, cuisine: str) -> None:
        """Some meal of the trip must serve this cuisine (call once per cuisine)."""
        self._calls.record("require_cuisines", _one_of(cuisine, CUISINES, "a cuisine"))


class Sights(_Handle):
    def require_category(self, category: str) -> None:
        """The trip must visit an attraction of this category (call once per category)."""
        if not isinstance(category, str) or category not in set(self._calls.db.categories()):
            raise ApiError(f"no attraction category {_describe(category)} in the database")
        self._calls.record("require_categories", category)


class Stays(_Handle):
    def room_type(self, kind: str) -> None:
        """Every accommodation must be of this room type."""
        self._calls.record("room_type", _one_of(kind, ROOM_TYPES, "a room type"))

    def house_rule(self, rule: str) -> None:
        """Every accommodation must allow this ("parties", "pets", …); call once per rule."""
        self._calls.record("house_rule", _one_of(rule, HOUSE_RULES, "a house rule"))


class _Search:
    """A search tool: ``Tool.run(cities)`` returns the handle later calls take."""

    def __init__(self, calls: TripCalls, kind: str, call: str, handle: type[_Handle]):
        self._calls = calls
        self._kind = kind
        self._call = call
        self._handle = handle

    def __repr__(self) -> str:
        return f"<{self._kind}>"

    def run(self, cities: Any) -> _Handle:
        cities = cities if isinstance(cities, list) and not cities else _strings(cities, f"{self._kind}.run(cities)")
        visit = self._calls.made("visit")
        if visit is None or list(dict.fromkeys(cities)) != visit["cities"]:
            raise ApiError(f"{self._kind}.run takes the trip's cities (the list given to plan.visit)")
        self._calls.record(self._call, True)
        return self._handle(self._calls, self._kind, cities)


class CitySearchTool:
    """``CitySearch.run(state)``: the cities of a state, except the trip's origin, reachable ones first."""

    def __init__(self, calls: TripCalls):
        self._calls = calls

    def __repr__(self) -> str:
        return "<CitySearch>"

    def run(self, state: str) -> list[str]:
        db = self._calls.db
        if not isinstance(state, str) or state not in set(db.state_names()):
            raise ApiError(f"CitySearch.run takes a state name of the database, got {_describe(state)}")
        origin = self._calls.need("start_from", "CitySearch.run")
        cities = [c for c in db.cities_in_state(state) if c != origin]
        reachable = {f.destination for f in db.flights_from(origin)} | {d.destination for d in db.drives_from(origin)}
        cities.sort(key=lambda c: (c not in reachable, c))
        self._calls.record("city_search", state)
        return _CityList(cities, state)


class _CityList(list):
    """The list CitySearch returns: a list of names that remembers its state."""

    def __init__(self, cities: list[str], state: str):
        super().__init__(cities)
        self._state = state


class Plan:
    """``plan``: the trip being planned."""

    def __init__(self, calls: TripCalls):
        self._calls = calls

    def __repr__(self) -> str:
        return "<plan>"

    # destination cities
    def travellers(self, n: int) -> None:
        """How many people travel (rooms, cars and per-person prices follow from it)."""
        self._calls.record("travellers", _int(n, "plan.travellers(n)"))

    def start_from(self, city: str) -> None:
        """The city the trip starts from and returns to."""
        if not isinstance(city, str) or not self._calls.db.has_city(city):
            raise ApiError(f"plan.start_from takes a city of the database, got {_describe(city)}")
        self._calls.record("start_from", city)

    def visit(self, cities: Any, count: int) -> None:
        """Visit ``count`` different cities among ``cities`` (a list of names, or CitySearch's result)."""
        names = cities if isinstance(cities, list) and not cities else _strings(cities, "plan.visit(cities, …)")
        count = _int(count, "plan.visit(…, count)")
        db = self._calls.db
        for c in names:
            if not db.has_city(c):
                raise ApiError(f"no city {c!r} in the database")
        origin = self._calls.made("start_from")
        if origin in names:
            raise ApiError(f"{origin} is where the trip starts; it cannot be a destination")
        state = getattr(cities, "_state", None)
        self._calls.record("visit", {"cities": list(dict.fromkeys(names)), "count": count, "state": state})

    # departure dates
    def travel_dates(self, first: str, days: int) -> None:
        """The trip lasts ``days`` days from ``first`` (an ISO date): it leaves that day and comes back on the last."""
        if not isinstance(first, str):
            raise ApiError(f"plan.travel_dates takes the first day as a date string, got {_describe(first)}")
        try:
            start = _dt.date.fromisoformat(first)
        except ValueError:
            raise ApiError(f"{first!r} is not a date (YYYY-MM-DD)") from None
        days = _int(days, "plan.travel_dates(first, days)")
        if days > 366:
            raise ApiError(f"a trip of {days} days is longer than this planner plans (at most 366)")
        self._calls.record("travel_dates", [(start + _dt.timedelta(d)).isoformat() for d in range(days)])

    # transportation methods
    def one_way_per_transport(self, flights: Any, drives: Any) -> None:
        """Every transport between cities is exactly one flight, self-drive or taxi."""
        _check_handle(flights, "FlightSearch", "plan.one_way_per_transport(flights, drives)")
        _check_handle(drives, "DistanceSearch", "plan.one_way_per_transport(flights, drives)")
        self._calls.record("one_way_per_transport", True)

    def no_self_driving_with_other_modes(self) -> None:
        """A trip that self-drives does not also fly or take a taxi."""
        self._calls.record("no_self_driving_with_other_modes", True)

    def forbid(self, mode: str) -> None:
        """No transport of the trip may use ``mode`` ("flight", "self-driving" or "taxi")."""
        self._calls.record("forbid", _one_of(mode, MODES, "a transport mode"))

    # restaurants, attractions, accommodations
    def three_meals_a_day(self, meals: Any) -> None:
        """Breakfast, lunch and dinner every day in that meal's city, never the same restaurant twice."""
        _check_handle(meals, "RestaurantSearch", "plan.three_meals_a_day(meals)")
        self._calls.record("three_meals_a_day", True)

    def one_attraction_a_day(self, sights: Any) -> None:
        """An attraction every day in that day's city, never the same one twice."""
        _check_handle(sights, "AttractionSearch", "plan.one_attraction_a_day(sights)")
        self._calls.record("one_attraction_a_day", True)

    def one_stay_per_city(self, stays: Any) -> None:
        """One accommodation per destination city for all its nights, meeting its minimum nights."""
        _check_handle(stays, "AccommodationSearch", "plan.one_stay_per_city(stays)")
        self._calls.record("one_stay_per_city", True)

    # budget
    def budget(self, dollars: int | float) -> None:
        """The whole trip costs at most this much."""
        if isinstance(dollars, bool) or not isinstance(dollars, (int, float)) or not dollars > 0 \
                or dollars != dollars or dollars == float("inf"):
            raise ApiError(f"plan.budget takes a positive amount of dollars, got {_describe(dollars)}")
        self._calls.record("budget", dollars)

    def cheapest(self) -> None:
        """No budget was given: find the cheapest trip."""
        self._calls.record("cheapest", True)


def namespace(calls: TripCalls) -> dict[str, Any]:
    """The names section code runs with."""
    return {
        "plan": Plan(calls),
        "CitySearch": CitySearchTool(calls),
        "FlightSearch": _Search(calls, "FlightSearch", "flight_search", Flights),
        "DistanceSearch": _Search(calls, "DistanceSearch", "distance_search", Drives),
        "RestaurantSearch": _Search(calls, "RestaurantSearch", "restaurant_search", Meals),
        "AttractionSearch": _Search(calls, "AttractionSearch", "attraction_search", Sights),
        "AccommodationSearch": _Search(calls, "AccommodationSearch", "accommodation_search", Stays),
    }

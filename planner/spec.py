"""The typed query spec: TravelPlanner's structured fields, or UnsatChristmas's.

A :class:`TripSpec` is what the solver, the verifier and the repair loop take. It is built
from JSON (``TripSpec.from_dict``), validated (``spec.validate(db)`` names the field and the
problem), and written back (``to_dict``) with TravelPlanner's key names, so spec files round-trip.
"""

from __future__ import annotations

import datetime as _dt
import json
import warnings
from dataclasses import dataclass, field
from typing import Any

from tripsmt.planner.errors import SpecError

HOUSE_RULES = ("parties", "smoking", "children under 10", "pets", "visitors")
ROOM_TYPES = ("entire room", "private room", "shared room", "not shared room")
CUISINES = ("Chinese", "American", "Italian", "Mexican", "Indian", "Mediterranean", "French")
TRANSPORTATION = ("no flight", "no self-driving", "flight")
FLIGHT_RULES = ("non-stop",)

#: room type constraint -> the accommodations.room_type values it admits
ROOM_TYPE_ADMITS = {
    "entire room": ("Entire home/apt",),
    "private room": ("Private room",),
    "shared room": ("Shared room",),
    "not shared room": ("Entire home/apt", "Private room"),
}


@dataclass
class LocalConstraint:
    """The optional constraints (``local_constraint`` in the JSON); ``None`` means absent."""

    house_rule: str | None = None
    cuisine: list[str] | None = None
    room_type: str | None = None
    transportation: str | None = None
    # UnsatChristmas
    flight_rule: str | None = None
    airlines: list[str] | None = None
    attraction_category: list[str] | None = None

    _KEYS = {
        "house rule": "house_rule",
        "cuisine": "cuisine",
        "room type": "room_type",
        "transportation": "transportation",
        "flight rule": "flight_rule",
        "airlines": "airlines",
        "attraction_category": "attraction_category",
    }

    @classmethod
    def from_dict(cls, data: dict[str, Any] | None) -> LocalConstraint:
        data = data or {}
        if not isinstance(data, dict):
            raise SpecError("local_constraint must be an object", hint='e.g. {"house rule": "pets"}')
        unknown = [k for k in data if k not in cls._KEYS]
        if unknown:
            raise SpecError(
                f"local_constraint has unknown keys: {', '.join(unknown)}",
                hint="known keys: " + ", ".join(cls._KEYS),
            )
        values = {cls._KEYS[k]: v for k, v in data.items()}
        rule = values.get("flight_rule")
        if isinstance(rule, list) and not values.get("airlines"):
            # UnsatChristmas writes some airline lists under "flight rule": read them as airlines
            values["airlines"], values["flight_rule"] = rule, None
        for key in ("cuisine", "airlines", "attraction_category"):
            v = values.get(key)
            if isinstance(v, str):
                values[key] = [v]
        return cls(**values)

    def to_dict(self, unsatchristmas: bool = False) -> dict[str, Any]:
        keys = (
            ("flight rule", "airlines", "attraction_category")
            if unsatchristmas
            else ("house rule", "cuisine", "room type", "transportation")
        )
        return {k: getattr(self, self._KEYS[k]) for k in keys}


@dataclass
class TripSpec:
    """One travel request in TravelPlanner's structured form.

    ``dest`` is a city (3-day trips) or a state (multi-city trips) for TravelPlanner, and a
    list of cities for UnsatChristmas. ``date`` lists every day of the trip.
    """

    org: str
    dest: str | list[str]
    days: int
    visiting_city_number: int
    date: list[str]
    people_number: int
    budget: float
    local_constraint: LocalConstraint = field(default_factory=LocalConstraint)
    idx: int | None = None
    query: str | None = None
    level: str | None = None
    extra: dict[str, Any] = field(default_factory=dict)

    # ------------------------------------------------------------------ JSON
    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> TripSpec:
        if not isinstance(data, dict):
            raise SpecError("a query spec must be a JSON object", hint="see docs/spec.md for the fields")
        missing = [k for k in ("org", "dest", "days", "date", "people_number", "budget") if k not in data]
        if missing:
            raise SpecError(f"query spec lacks the fields: {', '.join(missing)}", hint="see docs/spec.md")
        known = {
            "org", "dest", "days", "visiting_city_number", "date", "people_number", "budget",
            "local_constraint", "idx", "query", "level",
        }
        try:
            days = _as_int(data["days"], "days")
            dest = data["dest"]
            vcn = data.get("visiting_city_number")
            if vcn is None:
                vcn = len(dest) if isinstance(dest, list) else {3: 1, 5: 2, 7: 3}.get(days, 1)
            date = data["date"]
            if isinstance(date, str):
                date = [date]
            return cls(
                org=data["org"],
                dest=dest,
                days=days,
                visiting_city_number=_as_int(vcn, "visiting_city_number"),
                date=list(date) if isinstance(date, (list, tuple)) else date,
                people_number=_as_int(data["people_number"], "people_number"),
                budget=_as_number(data["budget"], "budget"),
                local_constraint=LocalConstraint.from_dict(data.get("local_constraint")),
                idx=data.get("idx"),
                query=data.get("query"),
                level=data.get("level"),
                extra={k: v for k, v in data.items() if k not in known},
            )
        except TypeError as exc:  # pragma: no cover - defensive
            raise SpecError(f"malformed query spec: {exc}") from exc

    @classmethod
    def from_json(cls, text: str) -> TripSpec:
        try:
            data = json.loads(text)
        except json.JSONDecodeError as exc:
            raise SpecError(
                f"query spec is not valid JSON: {exc.msg} at line {exc.lineno} column {exc.colno}"
            ) from exc
        return cls.from_dict(data)

    @property
    def is_unsatchristmas(self) -> bool:
        lc = self.local_constraint
        return isinstance(self.dest, list) or any(
            v is not None for v in (lc.flight_rule, lc.airlines, lc.attraction_category)
        )

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {}
        if self.idx is not None:
            out["idx"] = self.idx
        out.update(
            org=self.org,
            dest=self.dest,
            days=self.days,
            visiting_city_number=self.visiting_city_number,
            date=list(self.date),
            people_number=self.people_number,
            local_constraint=self.local_constraint.to_dict(self.is_unsatchristmas),
            budget=int(self.budget) if float(self.budget).is_integer() else self.budget,
        )
        for key in ("query", "level"):
            if getattr(self, key) is not None:
                out[key] = getattr(self, key)
        out.update(self.extra)
        return out

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), ensure_ascii=False)

    # ------------------------------------------------------------ validation
    def validate(self, db=None) -> list[str]:
        """Check the spec; raise :class:`SpecError` on the first problem, return warnings.

        With ``db`` (a ``sqlite3.Connection`` to a tripsmt database) the cities and the state
        are checked against it too.
        """
        notes: list[str] = []
        if not isinstance(self.org, str) or not self.org.strip():
            raise SpecError("org must be a city name", hint='e.g. "org": "Atlanta"')
        if isinstance(self.dest, list):
            if not self.dest or not all(isinstance(c, str) and c.strip() for c in self.dest):
                raise SpecError("dest must be a non-empty list of city names")
        elif not isinstance(self.dest, str) or not self.dest.strip():
            raise SpecError("dest must be a city or state name", hint='e.g. "dest": "Minnesota"')
        if self.days < 1:
            raise SpecError(f"days must be at least 1, got {self.days}")
        if self.days not in (3, 5, 7):
            msg = f"days = {self.days}: TravelPlanner trips last 3, 5 or 7 days; planning anyway"
            notes.append(msg)
            warnings.warn(msg, stacklevel=2)
        if self.visiting_city_number < 1:
            raise SpecError(f"visiting_city_number must be at least 1, got {self.visiting_city_number}")
        if self.visiting_city_number > self.days - 1 and self.days > 1:
            raise SpecError(
                f"visiting_city_number = {self.visiting_city_number} cannot fit in {self.days} days",
                hint="each destination needs at least one night",
            )
        if isinstance(self.dest, list) and len(self.dest) != self.visiting_city_number:
            raise SpecError(
                f"dest lists {len(self.dest)} cities but visiting_city_number is {self.visiting_city_number}"
            )
        self._validate_dates()
        if self.people_number < 1:
            raise SpecError(f"people_number must be at least 1, got {self.people_number}")
        if self.budget <= 0:
            raise SpecError(f"budget must be positive, got {self.budget}")
        self._validate_local()
        if db is not None:
            self._validate_against(db)
        return notes

    def _validate_dates(self) -> None:
        if not isinstance(self.date, list) or not self.date:
            raise SpecError("date must be a list of ISO dates, one per day")
        parsed = []
        for d in self.date:
            try:
                parsed.append(_dt.date.fromisoformat(str(d)))
            except ValueError:
                raise SpecError(f"date {d!r} is not a valid ISO date (YYYY-MM-DD)") from None
        if len(parsed) != self.days:
            raise SpecError(f"date lists {len(parsed)} days but days is {self.days}")
        for a, b in zip(parsed, parsed[1:]):
            if (b - a).days != 1:
                raise SpecError(f"dates are not consecutive: {a.isoformat()} then {b.isoformat()}")

    def _validate_local(self) -> None:
        lc = self.local_constraint
        if lc.house_rule is not None and lc.house_rule not in HOUSE_RULES:
            raise SpecError(f"unknown house rule {lc.house_rule!r}", hint="one of: " + ", ".join(HOUSE_RULES))
        if lc.room_type is not None and lc.room_type not in ROOM_TYPES:
            raise SpecError(f"unknown room type {lc.room_type!r}", hint="one of: " + ", ".join(ROOM_TYPES))
        if lc.transportation is not None and lc.transportation not in TRANSPORTATION:
            raise SpecError(
                f"unknown transportation rule {lc.transportation!r}", hint="one of: " + ", ".join(TRANSPORTATION)
            )
        for c in lc.cuisine or []:
            if c not in CUISINES:
                raise SpecError(f"unknown cuisine {c!r}", hint="one of: " + ", ".join(CUISINES))
        if lc.flight_rule is not None and lc.flight_rule not in FLIGHT_RULES:
            raise SpecError(f"unknown flight rule {lc.flight_rule!r}", hint="one of: " + ", ".join(FLIGHT_RULES))

    def _validate_against(self, db) -> None:
        cities = {r[0] for r in db.execute("SELECT name FROM cities")}
        states = {r[0] for r in db.execute("SELECT name FROM states")}
        if self.org not in cities:
            raise SpecError(f"unknown city {self.org!r} (org)", hint=_closest(self.org, cities))
        dests = self.dest if isinstance(self.dest, list) else [self.dest]
        for d in dests:
            if self.visiting_city_number > 1 and not isinstance(self.dest, list):
                if d not in states:
                    raise SpecError(
                        f"unknown state {d!r} (dest): a {self.visiting_city_number}-city trip names a state",
                        hint=_closest(d, states),
                    )
            elif d not in cities:
                raise SpecError(f"unknown city {d!r} (dest)", hint=_closest(d, cities))

    # ---------------------------------------------------------------- helpers
    @property
    def destination_cities(self) -> list[str] | None:
        """The fixed destination list (UnsatChristmas, or a single-city TravelPlanner trip), else None."""
        if isinstance(self.dest, list):
            return list(self.dest)
        if self.visiting_city_number == 1:
            return [self.dest]
        return None


def _as_int(value: Any, name: str) -> int:
    if isinstance(value, bool):
        raise SpecError(f"{name} must be an integer, got {value!r}")
    if isinstance(value, int):
        return value
    if isinstance(value, float) and value.is_integer():
        return int(value)
    if isinstance(value, str) and value.strip().lstrip("-").isdigit():
        return int(value.strip())
    raise SpecError(f"{name} must be an integer, got {value!r}")


def _as_number(value: Any, name: str) -> float:
    if isinstance(value, bool):
        raise SpecError(f"{name} must be a number, got {value!r}")
    if isinstance(value, (int, float)):
        return float(value)
    if isinstance(value, str):
        try:
            return float(value.replace(",", "").replace("$", "").strip())
        except ValueError:
            pass
    raise SpecError(f"{name} must be a number, got {value!r}")


def _closest(name: str, known: set[str]) -> str | None:
    import difflib

    match = difflib.get_close_matches(name, sorted(known), n=3, cutoff=0.6)
    return ("did you mean " + " or ".join(repr(m) for m in match) + "?") if match else None


def load_specs(path) -> list[TripSpec]:
    """Read specs: JSON lines (one object a line), or one JSON object or array; errors name the file and line."""
    from pathlib import Path

    path = Path(path)
    if not path.exists():
        raise SpecError(f"query file {path} does not exist")
    text = path.read_text(encoding="utf-8")
    try:
        whole = json.loads(text)
    except ValueError:
        whole = None  # JSON lines (or broken: the line loop below says where)
    if isinstance(whole, (dict, list)):
        items = whole if isinstance(whole, list) else [whole]
        specs = []
        for n, item in enumerate(items, 1):
            try:
                specs.append(TripSpec.from_dict(item))
            except SpecError as exc:
                raise SpecError(f"{path}: spec {n}: {exc.message}", hint=exc.hint) from exc
        return specs
    specs = []
    for n, line in enumerate(text.splitlines(), 1):
        if not line.strip():
            continue
        try:
            specs.append(TripSpec.from_json(line))
        except SpecError as exc:
            raise SpecError(f"{path}:{n}: {exc.message}", hint=exc.hint) from exc
    return specs

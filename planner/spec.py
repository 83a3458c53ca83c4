"""The typed query spec: TravelPlanner's structured fields, or UnsatChristmas's.

A :class:`TripSpec` is what the solver, the verifier and the repair loop take. It is built
from JSON (``TripSpec.from_dict``), validated (``spec.validate(db)`` names the field and the
problem), and written back (``to_dict``) with TravelPlanner's key names, so spec files round-trip.
"""

from __future__ import annotations

import dataclasses
import json
import math
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tripsmt.planner import limits
from tripsmt.planner.errors import SpecError
from tripsmt.planner.files import parse_json, read_text
from tripsmt.planner.names import did_you_mean

HOUSE_RULES = ("parties", "smoking", "children under 10", "pets", "visitors")
ROOM_TYPES = ("entire room", "private room", "shared room", "not shared room")
CUISINES = ("Chinese", "American", "Italian", "Mexican", "Indian", "Mediterranean", "French")
TRANSPORTATION = ("no flight", "no self-driving", "flight")
FLIGHT_RULES = ("non-stop",)

#: the database kind (meta ``kind``) whose rules UnsatChristmas specs follow
UNSATCHRISTMAS_KIND = "unsatchristmas"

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

    #: one rule (TravelPlanner's form) or a list of rules; read it through :attr:`house_rules`
    house_rule: str | list[str] | None = None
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

    @property
    def house_rules(self) -> list[str]:
        """The house rules every stay must allow, as a list (empty: no constraint)."""
        rule = self.house_rule
        if rule is None:
            return []
        return [rule] if isinstance(rule, str) else list(rule)

    def to_dict(self, unsatchristmas: bool = False) -> dict[str, Any]:
        """The dataset's own keys (TravelPlanner's, or UnsatChristmas's), plus any other key that
        holds a wish, so that no wish is lost in a round trip."""
        keys = (
            ("flight rule", "airlines", "attraction_category")
            if unsatchristmas
            else ("house rule", "cuisine", "room type", "transportation")
        )
        out = {k: getattr(self, self._KEYS[k]) for k in keys}
        out.update({k: getattr(self, a) for k, a in self._KEYS.items()
                    if k not in out and getattr(self, a) is not None})
        return out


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
    budget: float | None  # None: no budget was given, the cheapest trip is wanted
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
                budget=None if data["budget"] is None else _as_number(data["budget"], "budget"),
                local_constraint=LocalConstraint.from_dict(data.get("local_constraint")),
                idx=None if data.get("idx") is None else _as_int(data["idx"], "idx"),
                query=_as_text(data.get("query"), "query"),
                level=_as_text(data.get("level"), "level"),
                extra={k: v for k, v in data.items() if k not in known},
            )
        except TypeError as exc:  # pragma: no cover - defensive
            raise SpecError(f"malformed query spec: {exc}") from exc

    @classmethod
    def from_json(cls, text: str) -> TripSpec:
        return cls.from_dict(parse_json(text, "query spec", SpecError))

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
            budget=None if self.budget is None else (int(self.budget) if float(self.budget).is_integer() else self.budget),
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
        for name in ("days", "visiting_city_number", "people_number"):
            if not isinstance(getattr(self, name), int) or isinstance(getattr(self, name), bool):
                raise SpecError(f"{name} must be an integer, got {getattr(self, name)!r}")
        if self.budget is not None and (not isinstance(self.budget, (int, float)) or isinstance(self.budget, bool)):
            raise SpecError(f"budget must be a number, got {self.budget!r}")
        if not isinstance(self.org, str) or not self.org.strip():
            raise SpecError("org must be a city name", hint='e.g. "org": "Atlanta"')
        if isinstance(self.dest, list):
            if not self.dest or not all(isinstance(c, str) and c.strip() for c in self.dest):
                raise SpecError("dest must be a non-empty list of city names")
        elif not isinstance(self.dest, str) or not self.dest.strip():
            raise SpecError("dest must be a city or state name", hint='e.g. "dest": "Minnesota"')
        if self.days < 1:
            raise SpecError(f"days must be at least 1, got {self.days}")
        for name, high in (("days", limits.MAX_DAYS), ("visiting_city_number", limits.MAX_CITIES),
                           ("people_number", limits.MAX_PEOPLE)):
            if getattr(self, name) > high:
                raise SpecError(f"{name} must be at most {high}, got {getattr(self, name):,}")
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
        if self.budget is not None and not math.isfinite(self.budget):
            raise SpecError(f"budget must be a finite number of dollars, got {self.budget}")
        if self.budget is not None and self.budget <= 0:
            raise SpecError(f"budget must be positive, got {self.budget}")
        if self.budget is not None and self.budget > limits.MAX_BUDGET:
            raise SpecError(f"budget must be at most ${limits.MAX_BUDGET:,}, got {self.budget:,.0f}")
        if self.idx is not None and not 0 <= self.idx <= limits.MAX_INDEX:
            raise SpecError(f"idx must be between 0 and {limits.MAX_INDEX:,}, got {self.idx}")
        self._validate_local()
        if db is not None:
            self.check_places(db)
        return notes

    def _validate_dates(self) -> None:
        if not isinstance(self.date, list) or not self.date:
            raise SpecError("date must be a list of ISO dates, one per day")
        if len(self.date) > limits.MAX_DAYS:
            raise SpecError(f"date lists {len(self.date)} days; a trip lasts at most {limits.MAX_DAYS}")
        parsed = [limits.trip_date(d) for d in self.date]
        if len(parsed) != self.days:
            raise SpecError(f"date lists {len(parsed)} days but days is {self.days}")
        for a, b in zip(parsed, parsed[1:]):
            if (b - a).days != 1:
                raise SpecError(f"dates are not consecutive: {a.isoformat()} then {b.isoformat()}")

    def _validate_local(self) -> None:
        lc = self.local_constraint
        if not isinstance(lc, LocalConstraint):
            raise SpecError("local_constraint must be an object", hint='e.g. {"house rule": "pets"}')
        # (spec key, value, allowed values or None for any text, a list is allowed, a single text is allowed)
        fields = (
            ("house rule", lc.house_rule, HOUSE_RULES, True, True),
            ("cuisine", lc.cuisine, CUISINES, True, False),
            ("room type", lc.room_type, ROOM_TYPES, False, True),
            ("transportation", lc.transportation, TRANSPORTATION, False, True),
            ("flight rule", lc.flight_rule, FLIGHT_RULES, False, True),
            ("airlines", lc.airlines, None, True, False),
            ("attraction_category", lc.attraction_category, None, True, False),
        )
        for key, value, allowed, many, one in fields:
            if value is None:
                continue
            if isinstance(value, str) and one:
                values = [value]
            elif isinstance(value, list) and many:
                values = value
            else:
                shape = " or ".join(w for w, ok in (("a text", one), ("a list of texts", many)) if ok)
                raise SpecError(f"local_constraint {key!r} must be {shape}, got {_short(value)}")
            for v in values:
                if not isinstance(v, str) or not v.strip():
                    raise SpecError(f"local_constraint {key!r}: {_short(v)} is not a name")
                if allowed is not None and v not in allowed:
                    what = "transportation rule" if key == "transportation" else key
                    raise SpecError(f"unknown {what} {v!r}", hint="one of: " + ", ".join(allowed))

    def check_places(self, db) -> None:
        """Raise :class:`SpecError` (with near-match hints) when the database ``db`` (a
        ``sqlite3.Connection``) lacks the spec's origin, destination cities or state."""
        kind = (db.execute("SELECT value FROM meta WHERE key = 'kind'").fetchone() or [None])[0]
        if self.is_unsatchristmas != (kind == UNSATCHRISTMAS_KIND):
            lc = self.local_constraint
            if self.is_unsatchristmas:
                marks = ["a list of cities as dest"] if isinstance(self.dest, list) else []
                marks += [k for k, v in (("flight rule", lc.flight_rule), ("airlines", lc.airlines),
                                         ("attraction_category", lc.attraction_category)) if v is not None]
                raise SpecError(
                    f"the spec has UnsatChristmas fields ({', '.join(marks)}) but the database is a {kind} database",
                    hint="leave them out, or plan on a database from `tripsmt db import-unsatchristmas`",
                )
            raise SpecError(
                "the database is an UnsatChristmas database but the spec is a TravelPlanner spec (dest is not a list)",
                hint='give dest as the list of cities to visit, e.g. "dest": ["Paris", "Rome"]',
            )
        cities = {r[0] for r in db.execute("SELECT name FROM cities")}
        states = {r[0] for r in db.execute("SELECT name FROM states")}
        if self.org not in cities:
            raise SpecError(f"unknown city {self.org!r} (org)", hint=did_you_mean(self.org, cities))
        dests = self.dest if isinstance(self.dest, list) else [self.dest]
        for d in dests:
            if self.visiting_city_number > 1 and not isinstance(self.dest, list):
                if d not in states:
                    raise SpecError(
                        f"unknown state {d!r} (dest): a {self.visiting_city_number}-city trip names a state",
                        hint=did_you_mean(d, states),
                    )
            elif d not in cities:
                raise SpecError(f"unknown city {d!r} (dest)", hint=did_you_mean(d, cities))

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
    """An integer field as given (bounds are :meth:`TripSpec.validate`'s): an int, a float with no
    fraction, or ASCII digits; never ``"3²"`` or a 2000-digit number."""
    return limits.whole(value, name, -limits.MAX_INDEX, limits.MAX_INDEX)


def _as_number(value: Any, name: str) -> float:
    """A finite number of dollars: ``1500``, ``1500.5``, ``"$1,500"``; never inf, NaN or 1e308."""
    return limits.amount(value, name, -limits.MAX_BUDGET, limits.MAX_BUDGET, money=True)


def _as_text(value: Any, name: str) -> str | None:
    if value is None or isinstance(value, str):
        return value
    raise SpecError(f"{name} must be a text, got {_short(value)}")


def _short(value: Any, width: int = 60) -> str:
    text = repr(value)
    return text if len(text) <= width else text[: width - 1] + "…"


def check_fields(data: dict[str, Any]) -> None:
    """Check each field of ``data`` that is given and not null as :meth:`TripSpec.validate`
    would (types and bounds; not the rules across fields): a gold answer, in which null means
    "the request does not say". Raises :class:`SpecError` naming the field."""
    for name, high in (("days", limits.MAX_DAYS), ("visiting_city_number", limits.MAX_CITIES),
                       ("people_number", limits.MAX_PEOPLE), ("idx", limits.MAX_INDEX)):
        if data.get(name) is not None:
            limits.whole(data[name], name, 0 if name == "idx" else 1, high)
    if data.get("budget") is not None:
        limits.amount(data["budget"], "budget", 0.01, limits.MAX_BUDGET, money=True)
    for name in ("org", "dest"):
        value = data.get(name)
        names = value if name == "dest" and isinstance(value, list) else [value]
        if value is not None and not all(isinstance(v, str) and v.strip() for v in names):
            raise SpecError(f"{name} must be a place name, got {_short(value)}")
    dates = data.get("date")
    if dates is not None:
        for d in [dates] if isinstance(dates, str) else dates if isinstance(dates, list) else [dates]:
            limits.trip_date(d)
    for name in ("query", "level"):
        _as_text(data.get(name), name)
    probe = TripSpec("x", "x", 3, 1, [], 1, None, LocalConstraint.from_dict(data.get("local_constraint")))
    probe._validate_local()


# ------------------------------------------------------------------ many specs
def missing_places(specs: list[TripSpec], db) -> list[str]:
    """The cities and states the specs name (org, dest) that the database ``db`` (a
    ``sqlite3.Connection``) does not have, sorted."""
    cities = {r[0] for r in db.execute("SELECT name FROM cities")}
    states = {r[0] for r in db.execute("SELECT name FROM states")}
    missing: set[str] = set()
    for spec in specs:
        names = [spec.org, *(spec.dest if isinstance(spec.dest, list) else [spec.dest])]
        missing.update(n for n in names if isinstance(n, str) and n not in cities and n not in states)
    return sorted(missing)


def numbered(specs: list[TripSpec], source: str | Path) -> list[TripSpec]:
    """The specs with every ``idx`` set (a spec without one takes its 1-based position, as
    TravelPlanner's scorer matches plans by line); two specs with one idx raise :class:`SpecError`."""
    out: list[TripSpec] = []
    seen: dict[int, int] = {}
    for position, spec in enumerate(specs, 1):
        idx = spec.idx if spec.idx is not None else position
        if idx in seen:
            raise SpecError(
                f"{source}: queries {seen[idx]} and {position} both have idx {idx}",
                hint="every query needs its own idx",
            )
        seen[idx] = position
        out.append(spec if spec.idx == idx else dataclasses.replace(spec, idx=idx))
    return out


@dataclass
class SpecFile:
    """What :func:`load_spec_file` read: the specs, and the lines it skipped with the reason."""

    path: Path
    specs: list[TripSpec]
    skipped: list[tuple[str, str]] = field(default_factory=list)  # (where, why)


def load_spec_file(path: str | Path, *, skip_bad_lines: bool = False) -> SpecFile:
    """Read specs: JSON lines (one object a line), or one JSON object or array.

    A line (or array item) that is not a spec raises :class:`SpecError` naming the file and the
    line, or with ``skip_bad_lines`` is left out and listed in ``skipped``.
    """
    path = Path(path)
    text = read_text(path, "query file", SpecError)
    try:
        whole = json.loads(text)
    except (ValueError, RecursionError):
        whole = None  # JSON lines (or broken: the line loop below says where)
    result = SpecFile(path, [])
    if isinstance(whole, (dict, list)):
        items = whole if isinstance(whole, list) else [whole]
        for n, item in enumerate(items, 1):
            _add(result, f"{path}: spec {n}", lambda item=item: TripSpec.from_dict(item), skip_bad_lines)
        return result
    for n, line in enumerate(text.splitlines(), 1):
        if line.strip():
            _add(result, f"{path}:{n}", lambda line=line: TripSpec.from_json(line), skip_bad_lines)
    return result


def _add(result: SpecFile, where: str, read, skip: bool) -> None:
    try:
        result.specs.append(read())
    except SpecError as exc:
        if not skip:
            raise SpecError(f"{where}: {exc.message}", hint=exc.hint) from None
        result.skipped.append((where, exc.message))


def load_specs(path: str | Path) -> list[TripSpec]:
    """The specs of a query file (see :func:`load_spec_file`); errors name the file and line."""
    return load_spec_file(path).specs

"""Read access to a tripsmt database for the planner side (tools API, encoder, repair).

The verifier does **not** use this module: it has its own queries, and it does not read the
derived columns this module relies on (drive costs, ``flags``, the link tables), so a bug here
or in the importer cannot hide itself by agreeing with its own output.

Everything returns small frozen dataclasses. Rows a careful planner must not pick are left
out by default (``usable_only=True``): accommodations flagged ``missing_house_rules`` or
``missing_rating`` (TravelPlanner's own tools drop rows with an empty field, so its evaluator
would call them "not in the sandbox") and drives flagged ``multi_day_drive``.
"""

from __future__ import annotations

import datetime as _dt
import sqlite3
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

from tripsmt.planner.db import schema

#: flag prefixes that make a row unusable for planning (``missing_*``, ``multi_day_drive``)
UNUSABLE_FLAG_PREFIXES = ("missing_", "multi_day")


@dataclass(frozen=True)
class Flight:
    id: int
    flight_number: str
    origin: str
    destination: str
    date: str | None
    weekday: int
    dep_time: str
    arr_time: str
    dep_minute: int
    arr_minute: int
    duration: str | None
    price: float
    distance_km: float | None = None
    airline: str | None = None
    nonstop: bool | None = None
    new_day: bool | None = None
    duration_minutes: int | None = None  # elapsed time (the local times may be in two time zones)

    @property
    def minutes(self) -> int:
        """Time in the air: the elapsed time when known, else from the local times."""
        if self.duration_minutes:
            return self.duration_minutes
        return self.arr_minute + (1440 if self.new_day else 0) - self.dep_minute


@dataclass(frozen=True)
class Drive:
    origin: str
    destination: str
    duration: str
    duration_minutes: int
    distance_km: float
    self_driving_cost: int
    taxi_cost: int
    flags: str = ""


@dataclass(frozen=True)
class Restaurant:
    id: int
    name: str
    city: str
    average_cost: float
    cuisines: frozenset[str] = field(default_factory=frozenset)
    rating: float | None = None


@dataclass(frozen=True)
class Attraction:
    id: int
    name: str
    city: str
    categories: frozenset[str] = field(default_factory=frozenset)
    rating: float | None = None


@dataclass(frozen=True)
class Accommodation:
    id: int
    name: str
    city: str
    room_type: str
    price: float
    minimum_nights: int
    maximum_occupancy: int
    rules: frozenset[str] = field(default_factory=frozenset)
    rating: float | None = None


def unambiguous(rows: list, name=lambda r: r["name"]) -> list:
    """Rows whose name a substring lookup resolves to themselves.

    TravelPlanner's evaluator finds "Name, City" as the *first* row of that city (source order)
    whose name contains Name, and reads cost, room type and rules from that row. A row whose
    name is contained in an earlier row's name (or repeats it) would be read as the other row,
    so the planner leaves it out. ``rows`` must be in source order.
    """
    out = []
    names = [name(r) for r in rows]
    for i, n in enumerate(names):
        if not any(n in names[j] for j in range(i)):
            out.append(rows[i])
    return out


def _usable(flags: str) -> bool:
    return not flags or not any(tok.strip().startswith(UNUSABLE_FLAG_PREFIXES) for tok in flags.split(","))


class TravelDB:
    """Cached read-only queries over one database file."""

    def __init__(self, path: str | Path, *, usable_only: bool = True):
        self.path = Path(path)
        self.conn: sqlite3.Connection = schema.connect(self.path)
        self.usable_only = usable_only
        self.meta = schema.read_meta(self.conn)
        # lru_cache per instance
        self.flights = lru_cache(maxsize=None)(self._flights)  # type: ignore[method-assign]
        self.restaurants = lru_cache(maxsize=None)(self._restaurants)  # type: ignore[method-assign]
        self.attractions = lru_cache(maxsize=None)(self._attractions)  # type: ignore[method-assign]
        self.accommodations = lru_cache(maxsize=None)(self._accommodations)  # type: ignore[method-assign]
        self.drive = lru_cache(maxsize=None)(self._drive)  # type: ignore[method-assign]

    @property
    def kind(self) -> str:
        return self.meta.get("kind", "")

    # ------------------------------------------------------------ cities
    def city_names(self) -> list[str]:
        return [r[0] for r in self.conn.execute("SELECT name FROM cities ORDER BY name")]

    def state_names(self) -> list[str]:
        return [r[0] for r in self.conn.execute("SELECT name FROM states ORDER BY name")]

    def cities_in_state(self, state: str) -> list[str]:
        return [r[0] for r in self.conn.execute("SELECT name FROM cities WHERE state = ? ORDER BY name", (state,))]

    def state_of(self, city: str) -> str | None:
        row = self.conn.execute("SELECT state FROM cities WHERE name = ?", (city,)).fetchone()
        return row[0] if row else None

    def has_city(self, city: str) -> bool:
        return self.conn.execute("SELECT 1 FROM cities WHERE name = ?", (city,)).fetchone() is not None

    # ----------------------------------------------------------- flights
    def _flights(self, origin: str, destination: str, date: str) -> tuple[Flight, ...]:
        """Flights from ``origin`` to ``destination`` on ``date`` (dated, or weekly by weekday)."""
        weekday = _dt.date.fromisoformat(date).weekday()
        rows = self.conn.execute(
            "SELECT * FROM flights WHERE origin = ? AND destination = ? "
            "AND (date = ? OR (date IS NULL AND weekday = ?)) ORDER BY price, dep_minute, id",
            (origin, destination, date, weekday),
        ).fetchall()
        return tuple(_flight(r) for r in rows)

    def flights_from(self, origin: str, date: str | None = None) -> list[Flight]:
        """Every flight leaving ``origin`` (on ``date`` when given)."""
        sql, args = "SELECT * FROM flights WHERE origin = ?", [origin]
        if date is not None:
            sql += " AND (date = ? OR (date IS NULL AND weekday = ?))"
            args += [date, _dt.date.fromisoformat(date).weekday()]
        return [_flight(r) for r in self.conn.execute(f"{sql} ORDER BY destination, price", args)]

    # ----------------------------------------------------------- driving
    def _drive(self, origin: str, destination: str) -> Drive | None:
        row = self.conn.execute(
            "SELECT * FROM driving WHERE origin = ? AND destination = ? ORDER BY id LIMIT 1", (origin, destination)
        ).fetchone()
        if row is None:
            return None
        d = Drive(
            origin=row["origin"],
            destination=row["destination"],
            duration=row["duration"],
            duration_minutes=row["duration_minutes"],
            distance_km=row["distance_km"],
            self_driving_cost=row["self_driving_cost"],
            taxi_cost=row["taxi_cost"],
            flags=row["flags"],
        )
        if self.usable_only and not _usable(d.flags):
            return None
        return d

    def drives_from(self, origin: str) -> list[Drive]:
        out = []
        for (dest,) in self.conn.execute("SELECT DISTINCT destination FROM driving WHERE origin = ?", (origin,)):
            d = self.drive(origin, dest)
            if d is not None:
                out.append(d)
        return sorted(out, key=lambda d: d.destination)

    # --------------------------------------------------- places in a city
    def _restaurants(self, city: str) -> tuple[Restaurant, ...]:
        links: dict[int, set[str]] = {}
        for rid, cuisine in self.conn.execute(
            "SELECT rc.restaurant_id, rc.cuisine FROM restaurant_cuisines rc "
            "JOIN restaurants r ON r.id = rc.restaurant_id WHERE r.city = ?",
            (city,),
        ):
            links.setdefault(rid, set()).add(cuisine)
        out = []
        for r in self._rows("restaurants", city):
            out.append(
                Restaurant(r["id"], r["name"], r["city"], r["average_cost"], frozenset(links.get(r["id"], ())), r["rating"])
            )
        return tuple(sorted(out, key=lambda r: (r.average_cost, r.id)))

    def _attractions(self, city: str) -> tuple[Attraction, ...]:
        links: dict[int, set[str]] = {}
        for aid, cat in self.conn.execute(
            "SELECT ac.attraction_id, ac.category FROM attraction_categories ac "
            "JOIN attractions a ON a.id = ac.attraction_id WHERE a.city = ?",
            (city,),
        ):
            links.setdefault(aid, set()).add(cat)
        out = []
        for r in self._rows("attractions", city):
            out.append(Attraction(r["id"], r["name"], r["city"], frozenset(links.get(r["id"], ())), r["rating"]))
        return tuple(out)

    def _accommodations(self, city: str) -> tuple[Accommodation, ...]:
        links: dict[int, set[str]] = {}
        for aid, rule in self.conn.execute(
            "SELECT ar.accommodation_id, ar.rule FROM accommodation_rules ar "
            "JOIN accommodations a ON a.id = ar.accommodation_id WHERE a.city = ?",
            (city,),
        ):
            links.setdefault(aid, set()).add(rule)
        out = []
        for r in self._rows("accommodations", city):
            out.append(
                Accommodation(
                    r["id"], r["name"], r["city"], r["room_type"], r["price"], int(r["minimum_nights"]),
                    int(r["maximum_occupancy"]), frozenset(links.get(r["id"], ())), r["rating"],
                )
            )
        return tuple(sorted(out, key=lambda a: (a.price, a.id)))

    def _rows(self, table: str, city: str) -> list[sqlite3.Row]:
        """Rows of ``table`` in ``city``, in source order; with ``usable_only`` the flagged and
        name-ambiguous ones are left out (see :func:`unambiguous`)."""
        rows = self.conn.execute(f"SELECT * FROM {table} WHERE city = ? ORDER BY id", (city,)).fetchall()
        if not self.usable_only:
            return rows
        # ambiguity is judged among the rows the official tools can see (flagged rows are invisible)
        visible = [r for r in rows if _usable(r["flags"])]
        return unambiguous(visible)

    # ------------------------------------------------------------- misc
    def airlines(self) -> list[str]:
        return [r[0] for r in self.conn.execute("SELECT DISTINCT airline FROM flights WHERE airline IS NOT NULL ORDER BY 1")]

    def categories(self, city: str | None = None) -> list[str]:
        if city is None:
            q, args = "SELECT DISTINCT category FROM attraction_categories ORDER BY 1", ()
        else:
            q = (
                "SELECT DISTINCT ac.category FROM attraction_categories ac JOIN attractions a "
                "ON a.id = ac.attraction_id WHERE a.city = ? ORDER BY 1"
            )
            args = (city,)
        return [r[0] for r in self.conn.execute(q, args)]

    def meta_number(self, key: str) -> float | None:
        v = self.meta.get(key)
        return float(v) if v not in (None, "") else None


def _flight(r: sqlite3.Row) -> Flight:
    return Flight(
        id=r["id"],
        flight_number=r["flight_number"],
        origin=r["origin"],
        destination=r["destination"],
        date=r["date"],
        weekday=r["weekday"],
        dep_time=r["dep_time"],
        arr_time=r["arr_time"],
        dep_minute=r["dep_minute"],
        arr_minute=r["arr_minute"],
        duration=r["duration"],
        price=r["price"],
        distance_km=r["distance_km"],
        airline=r["airline"],
        nonstop=None if r["nonstop"] is None else bool(r["nonstop"]),
        new_day=None if r["new_day"] is None else bool(r["new_day"]),
        duration_minutes=r["duration_minutes"],
    )

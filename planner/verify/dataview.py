"""The verifier's own view of a tripsmt database: what TravelPlanner's evaluator can see.

The official evaluator loads each CSV with pandas and ``.dropna()`` (every column, not only
the ones it uses), then matches plan entries against the remaining rows in file order. This
module reproduces that view with plain SQL on the database file; it shares no code with the
solver's query layer (``tripsmt.planner.db.queries``, ``tripsmt.planner.tools``):

* **Accommodations** with an empty field are invisible. In a tripsmt database those are either
  in ``rejects`` (no name, price, minimum nights, ...) or kept with a ``flags`` entry starting
  with ``missing_`` (``missing_house_rules``: 710 rows, ``missing_rating``: 18 rows); every
  accommodation lookup here - within sandbox, minimum nights, budget, room rule, room type -
  skips the flagged rows, as each of those official checks reads the same dropna'd table.
* **Restaurants, attractions and flights** have no empty fields in TravelPlanner's data; rows
  the importer rejected are absent here as they are from the official tables. In a
  ``travelplanner`` database the rows the importer keeps with an empty optional field are left
  out too, as ``dropna`` would: restaurants without cuisines or rating, attractions without
  coordinates, address, phone or website, flights without duration or distance. (Other kinds
  of database - the demo, fixtures - have no such official view and keep them.)
* **Drives**: the official distance table is *not* dropna'd; a pair whose first row has no
  duration / distance, or whose duration contains ``"day"``, has no cost and so "is not in the
  sandbox". Rows without distance are in ``rejects`` in a tripsmt database (so the pair is not
  found, with the same effect); multi-day drives are found and their duration tested for
  ``"day"`` here (the ``multi_day_drive`` flag is not needed). The first row of a pair in file
  order (lowest id) is the one used, as pandas' ``.values[0]`` does.
* **Name matching**: a row matches ``"Name, City"`` when its city equals ``City`` exactly and
  its name *contains* ``Name`` (case-sensitive substring; the empty name matches every row of
  the city). Costs, room types and house rules are read from the first matching row (lowest
  id = CSV order).
"""

from __future__ import annotations

import sqlite3
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

from tripsmt.planner.db import schema

#: flags whose rows the official evaluator cannot see (their CSV record has an empty field)
INVISIBLE_FLAG_PREFIX = "missing_"


@dataclass(frozen=True)
class Restaurant:
    id: int
    name: str
    city: str
    cuisines: str
    average_cost: float


@dataclass(frozen=True)
class Attraction:
    id: int
    name: str
    city: str
    categories: frozenset[str]


@dataclass(frozen=True)
class Accommodation:
    id: int
    name: str
    city: str
    room_type: str
    price: float
    minimum_nights: int
    maximum_occupancy: int
    house_rules: str


@dataclass(frozen=True)
class Flight:
    id: int
    flight_number: str
    origin: str
    destination: str
    date: str | None
    weekday: int | None
    dep_time: str
    arr_time: str
    price: float
    airline: str | None
    nonstop: int | None


@dataclass(frozen=True)
class Drive:
    id: int
    origin: str
    destination: str
    duration: str
    distance_km: float
    self_driving_cost: int
    taxi_cost: int

    @property
    def drivable(self) -> bool:
        """False when the official evaluator gives this pair no cost (duration with "day")."""
        return "day" not in self.duration

    def cost(self, mode: str) -> int | None:
        """The per-vehicle cost the official evaluator computes, None when it has none."""
        if not self.drivable:
            return None
        return self.self_driving_cost if mode == "Self-driving" else self.taxi_cost


def _visible(flags: str | None) -> bool:
    return not any(f.strip().startswith(INVISIBLE_FLAG_PREFIX) for f in (flags or "").split(","))


class DataView:
    """Cached read-only lookups on one database file (or an open connection)."""

    def __init__(self, db: str | Path | sqlite3.Connection):
        if isinstance(db, sqlite3.Connection):
            self.conn = db
            self.path = None
        else:
            self.path = Path(db)
            # the file format's checks (missing, not SQLite, corrupt, wrong version) are the
            # database's, not the solver's: shared with every command
            self.conn = schema.connect(self.path)
        self.meta: dict[str, str] = {
            str(k): (None if v is None else str(v)) for k, v in self.conn.execute("SELECT key, value FROM meta")
        }
        self.kind = self.meta.get("kind", "")
        #: apply pandas' dropna to the optional columns (TravelPlanner data only)
        self.dropna = self.kind == "travelplanner"
        self.cities: dict[str, str] = {
            name: state for name, state in self.conn.execute("SELECT name, state FROM cities")
        }
        # per-instance caches
        self._restaurants = lru_cache(maxsize=4096)(self._restaurants_in)
        self._attractions = lru_cache(maxsize=4096)(self._attractions_in)
        self._accommodations = lru_cache(maxsize=4096)(self._accommodations_in)
        self._drive = lru_cache(maxsize=65536)(self._first_drive)
        self._flights_route = lru_cache(maxsize=65536)(self._flights_on_route)
        self._flight_number = lru_cache(maxsize=65536)(self._first_flight)

    # ------------------------------------------------------------------ meta
    @property
    def is_unsatchristmas(self) -> bool:
        return self.kind == "unsatchristmas"

    def meta_number(self, key: str, default: float) -> float:
        try:
            return float(self.meta.get(key) or default)
        except ValueError:
            return default

    # --------------------------------------------------------------- entities
    def restaurants(self, name: str, city: str) -> list[Restaurant]:
        """Rows of ``city`` whose name contains ``name``, in file order."""
        return [r for r in self._restaurants(city) if name in r.name]

    def attractions(self, name: str, city: str) -> list[Attraction]:
        return [a for a in self._attractions(city) if name in a.name]

    def accommodations(self, name: str, city: str) -> list[Accommodation]:
        """Visible (official) accommodations of ``city`` whose name contains ``name``."""
        return [a for a in self._accommodations(city) if name in a.name]

    def attractions_exact(self, name: str, city: str) -> list[Attraction]:
        return [a for a in self._attractions(city) if a.name == name]

    def _restaurants_in(self, city: str) -> tuple[Restaurant, ...]:
        rows = self.conn.execute(
            "SELECT id, name, city, cuisines, average_cost FROM restaurants WHERE city = ? "
            + ("AND cuisines != '' AND rating IS NOT NULL " if self.dropna else "")
            + "ORDER BY id",
            (city,),
        )
        return tuple(Restaurant(*r) for r in rows)

    def _attractions_in(self, city: str) -> tuple[Attraction, ...]:
        complete = (
            "AND latitude IS NOT NULL AND longitude IS NOT NULL AND coalesce(address, '') != '' "
            "AND coalesce(phone, '') != '' AND coalesce(website, '') != '' "
        )
        rows = self.conn.execute(
            "SELECT id, name, city FROM attractions WHERE city = ? " + (complete if self.dropna else "") + "ORDER BY id",
            (city,),
        ).fetchall()
        cats: dict[int, set[str]] = {}
        if rows:
            for aid, cat in self.conn.execute(
                "SELECT ac.attraction_id, ac.category FROM attraction_categories ac "
                "JOIN attractions a ON a.id = ac.attraction_id WHERE a.city = ?",
                (city,),
            ):
                cats.setdefault(aid, set()).add(cat)
        return tuple(Attraction(i, n, c, frozenset(cats.get(i, ()))) for i, n, c in rows)

    def _accommodations_in(self, city: str) -> tuple[Accommodation, ...]:
        rows = self.conn.execute(
            "SELECT id, name, city, room_type, price, minimum_nights, maximum_occupancy, house_rules, flags "
            "FROM accommodations WHERE city = ? ORDER BY id",
            (city,),
        )
        return tuple(Accommodation(*r[:8]) for r in rows if _visible(r[8]))

    # --------------------------------------------------------------- travel
    def drive(self, origin: str, destination: str) -> Drive | None:
        """The first distance row of the ordered pair, or None."""
        return self._drive(origin, destination)

    def _first_drive(self, origin: str, destination: str) -> Drive | None:
        row = self.conn.execute(
            "SELECT id, origin, destination, duration, distance_km, self_driving_cost, taxi_cost "
            "FROM driving WHERE origin = ? AND destination = ? ORDER BY id LIMIT 1",
            (origin, destination),
        ).fetchone()
        return Drive(*row) if row else None

    def flights(self, number: str, origin: str, destination: str) -> tuple[Flight, ...]:
        """Flights with this number on this route (any date), in file order."""
        return self._flights_route(number, origin, destination)

    def flight_by_number(self, number: str) -> Flight | None:
        """The first flight with this number, whatever its route (the official budget's lookup)."""
        return self._flight_number(number)

    _FLIGHT_COLS = (
        "id, flight_number, origin, destination, date, weekday, dep_time, arr_time, price, airline, nonstop"
    )

    @property
    def _flight_complete(self) -> str:
        return "AND duration IS NOT NULL AND distance_km IS NOT NULL " if self.dropna else ""

    def _flights_on_route(self, number: str, origin: str, destination: str) -> tuple[Flight, ...]:
        rows = self.conn.execute(
            f"SELECT {self._FLIGHT_COLS} FROM flights WHERE flight_number = ? AND origin = ? AND destination = ? "
            + self._flight_complete
            + "ORDER BY id",
            (number, origin, destination),
        )
        return tuple(Flight(*r) for r in rows)

    def _first_flight(self, number: str) -> Flight | None:
        row = self.conn.execute(
            f"SELECT {self._FLIGHT_COLS} FROM flights WHERE flight_number = ? " + self._flight_complete
            + "ORDER BY id LIMIT 1",
            (number,),
        ).fetchone()
        return Flight(*row) if row else None

    def close(self) -> None:
        if self.path is not None:
            self.conn.close()


def as_dataview(db: Any) -> DataView:
    """A :class:`DataView` from a path, a connection, or a DataView (returned as is)."""
    return db if isinstance(db, DataView) else DataView(db)

"""The verifier's own view of a tripsmt database: what TravelPlanner's evaluator can see.

The official evaluator loads each CSV with pandas and ``.dropna()`` (every column, not only
the ones it uses), then matches plan entries against the remaining rows in file order. This
module reproduces that view with plain SQL on the database file; it shares no code with the
solver's query layer (``tripsmt.planner.db.queries``) or repair's tools (``tripsmt.planner.repair.tools``).

**Independent in data too.** It reads only the values as imported from the source files
(distances, duration texts, prices, the house-rules and cuisine texts, NULL ratings, …) and
applies its own rules to them. It never reads what the importer derived from them, so a bug
there cannot agree with itself: not the drive costs (``driving.self_driving_cost`` /
``taxi_cost``), not ``duration_minutes``, not the row ``flags`` (``missing_house_rules``,
``missing_rating``, ``multi_day_drive``), not the link tables (``accommodation_rules``,
``restaurant_cuisines``, ``attraction_categories``), not the minute-of-day columns and not the
weekday of a dated flight. tests/verify/test_data_independence.py plants a wrong value in each
and shows the verdict follows the raw data.

* **dropna** (databases of kind ``travelplanner`` only): a row with an empty value in any
  column of its CSV (:data:`SOURCE_COLUMNS`) does not exist. Accommodations without house rules
  (710 in TravelPlanner's CSV) or review rate (18) are kept by the importer and are invisible
  here; restaurants without cuisines or rating, attractions without coordinates, address, phone
  or website, flights without duration or distance likewise. Records the importer rejected (no
  name, price, …) are absent anyway. Other kinds (the demo, fixtures) have no pandas view:
  every row is visible.
* **Drives**: the official distance table is *not* dropna'd; the first row of a pair in file
  order (lowest id, as pandas' ``.values[0]``) is the one used. It has no cost - "not in the
  sandbox" - when its duration text contains ``"day"``; otherwise self-driving costs
  ``int(km × 0.05)`` per car and a taxi ``int(km)`` per taxi, from the distance as imported.
  Rows without distance or duration are in ``rejects`` (the pair is not found: same effect).
* **Name matching**: a row matches ``"Name, City"`` when its city equals ``City`` exactly and
  its name *contains* ``Name`` (case-sensitive substring; the empty name matches every row of
  the city). Costs, room types and house rules are read from the first matching row.
"""

from __future__ import annotations

import datetime as _dt
import sqlite3
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

from tripsmt.planner.db import schema

#: TravelPlanner's drive prices per km and vehicle (tools/googleDistanceMatrix)
SELF_DRIVING_PER_KM = 0.05
TAXI_PER_KM = 1.0

#: The columns each CSV of TravelPlanner has, as the database stores them: pandas' dropna
#: removes a record with an empty value in any of them.
SOURCE_COLUMNS = {
    "accommodations": (
        "source_id", "name", "room_type", "price", "minimum_nights", "rating", "house_rules",
        "maximum_occupancy", "city",
    ),
    "restaurants": ("source_id", "name", "city", "cuisines", "average_cost", "rating"),
    "attractions": ("name", "latitude", "longitude", "address", "phone", "website", "city"),
    "flights": (
        "flight_number", "price", "dep_time", "arr_time", "duration", "date", "origin", "destination",
        "distance_km",
    ),
}

#: column -> how a reason names it
_COLUMN_WORDS = {"source_id": "index", "room_type": "room type", "minimum_nights": "minimum nights",
                 "rating": "review rate", "house_rules": "house rules", "maximum_occupancy": "maximum occupancy",
                 "average_cost": "average cost", "distance_km": "distance"}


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
    category: str | None  # as imported: "Park, Garden"

    @property
    def categories(self) -> frozenset[str]:
        """The comma-separated categories of the raw text."""
        return frozenset(c.strip() for c in (self.category or "").split(",") if c.strip())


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
    #: the source columns that are empty (a row with any is invisible to the official tools)
    empty: tuple[str, ...] = ()


@dataclass(frozen=True)
class Flight:
    id: int
    flight_number: str
    origin: str
    destination: str
    date: str | None
    weekday: int | None  # as imported for a weekly schedule; derived for a dated flight
    dep_time: str
    arr_time: str
    price: float
    airline: str | None
    nonstop: int | None
    duration: str | None = None  # the elapsed time as written ("2 hours 30 minutes")

    @property
    def day_of_week(self) -> int | None:
        """0 = Monday: from the date when the flight has one, else the weekly schedule's day."""
        if self.date:
            try:
                return _dt.date.fromisoformat(self.date).weekday()
            except ValueError:
                return None
        return self.weekday


@dataclass(frozen=True)
class Drive:
    id: int
    origin: str
    destination: str
    duration: str
    distance_km: float

    @property
    def drivable(self) -> bool:
        """False when the official evaluator gives this pair no cost (duration with "day")."""
        return "day" not in self.duration

    def cost(self, mode: str) -> int | None:
        """The per-vehicle cost the official evaluator computes from the distance, None when it
        has none."""
        if not self.drivable:
            return None
        rate = SELF_DRIVING_PER_KM if mode == "Self-driving" else TAXI_PER_KM
        return int(float(self.distance_km) * rate)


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
        #: apply pandas' dropna (TravelPlanner data only)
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

    def _complete(self, table: str) -> str:
        """The SQL condition for "no empty source column" (empty when not dropna'ing)."""
        if not self.dropna:
            return ""
        return "".join(f"AND {c} IS NOT NULL AND {c} != '' " for c in SOURCE_COLUMNS[table])

    # --------------------------------------------------------------- entities
    def restaurants(self, name: str, city: str) -> list[Restaurant]:
        """Rows of ``city`` whose name contains ``name``, in file order."""
        return [r for r in self._restaurants(city) if name in r.name]

    def attractions(self, name: str, city: str) -> list[Attraction]:
        return [a for a in self._attractions(city) if name in a.name]

    def accommodations(self, name: str, city: str) -> list[Accommodation]:
        """Visible (official) accommodations of ``city`` whose name contains ``name``."""
        return [a for a in self._accommodations(city) if name in a.name and not a.empty]

    def hidden_accommodations(self, name: str, city: str) -> list[Accommodation]:
        """Accommodations of ``city`` matching ``name`` that dropna removes (an empty field)."""
        return [a for a in self._accommodations(city) if name in a.name and a.empty]

    def attractions_exact(self, name: str, city: str) -> list[Attraction]:
        return [a for a in self._attractions(city) if a.name == name]

    def _restaurants_in(self, city: str) -> tuple[Restaurant, ...]:
        rows = self.conn.execute(
            "SELECT id, name, city, cuisines, average_cost FROM restaurants WHERE city = ? "
            + self._complete("restaurants") + "ORDER BY id",
            (city,),
        )
        return tuple(Restaurant(*r) for r in rows)

    def _attractions_in(self, city: str) -> tuple[Attraction, ...]:
        rows = self.conn.execute(
            "SELECT id, name, city, category FROM attractions WHERE city = ? "
            + self._complete("attractions") + "ORDER BY id",
            (city,),
        )
        return tuple(Attraction(*r) for r in rows)

    def _accommodations_in(self, city: str) -> tuple[Accommodation, ...]:
        columns = SOURCE_COLUMNS["accommodations"]
        rows = self.conn.execute(
            "SELECT id, name, city, room_type, price, minimum_nights, maximum_occupancy, house_rules, "
            + ", ".join(columns) + " FROM accommodations WHERE city = ? ORDER BY id",
            (city,),
        )
        out = []
        for r in rows:
            empty = tuple(_COLUMN_WORDS.get(c, c) for c, v in zip(columns, r[8:]) if v is None or v == "")
            out.append(Accommodation(*r[:8], empty=empty if self.dropna else ()))
        return tuple(out)

    # --------------------------------------------------------------- travel
    def drive(self, origin: str, destination: str) -> Drive | None:
        """The first distance row of the ordered pair, or None."""
        return self._drive(origin, destination)

    def _first_drive(self, origin: str, destination: str) -> Drive | None:
        row = self.conn.execute(
            "SELECT id, origin, destination, duration, distance_km FROM driving "
            "WHERE origin = ? AND destination = ? ORDER BY id LIMIT 1",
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
        "id, flight_number, origin, destination, date, weekday, dep_time, arr_time, price, airline, nonstop, duration"
    )

    def _flights_on_route(self, number: str, origin: str, destination: str) -> tuple[Flight, ...]:
        rows = self.conn.execute(
            f"SELECT {self._FLIGHT_COLS} FROM flights WHERE flight_number = ? AND origin = ? AND destination = ? "
            + self._complete("flights") + "ORDER BY id",
            (number, origin, destination),
        )
        return tuple(Flight(*r) for r in rows)

    def _first_flight(self, number: str) -> Flight | None:
        row = self.conn.execute(
            f"SELECT {self._FLIGHT_COLS} FROM flights WHERE flight_number = ? " + self._complete("flights")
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

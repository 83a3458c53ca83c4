"""Writing rows into a tripsmt database: the one place derived columns are computed.

Importers, the demo generator and test fixtures all write through :class:`Writer`, so the
minute-of-day, weekday, drive costs and the cuisine / rule / category link tables are derived
the same way everywhere.
"""

from __future__ import annotations

import datetime as _dt
import json
import re
import sqlite3
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import sqlite_utils

from tripsmt.planner.clock import minute_of_day, parse_duration_minutes
from tripsmt.planner.db import schema

SELF_DRIVING_RATE = 0.05  # dollars per km per car (TravelPlanner)
TAXI_RATE = 1.0  # dollars per km per taxi


def parse_km(text: str) -> float:
    """``"1,144 km"`` -> 1144.0; ``"850 m"`` -> 0.85."""
    t = (text or "").strip().lower().replace(",", "")
    m = re.fullmatch(r"([\d.]+)\s*(km|m)?", t)
    if not m:
        raise ValueError(f"not a distance: {text!r}")
    value = float(m.group(1))
    return value / 1000 if m.group(2) == "m" else value


def drive_costs(km: float) -> tuple[int, int]:
    """(self-driving cost per car, taxi cost per taxi) for a drive of ``km``."""
    return int(km * SELF_DRIVING_RATE), int(km * TAXI_RATE)


class Writer:
    """Bulk writer for one new database file. Use as a context manager; ``finish`` seals it."""

    def __init__(self, path: str | Path, *, kind: str, source: str, partial_flights: bool = False):
        self.path = Path(path)
        self.conn: sqlite3.Connection = schema.create(self.path)
        self.db = sqlite_utils.Database(self.conn)
        self.kind = kind
        self.source = source
        self.partial_flights = partial_flights
        self._rejected: dict[str, int] = {}
        self._records: dict[str, int] = {}
        self._column_cache: dict[str, set[str]] = {}

    def __enter__(self) -> Writer:
        return self

    def __exit__(self, exc_type, *exc) -> None:
        if exc_type is None:
            self.conn.commit()  # what was written stands, finished or not
        self.conn.close()

    # ---------------------------------------------------------- accounting
    def count_records(self, table: str, n: int) -> None:
        self._records[table] = self._records.get(table, 0) + n

    def reject(self, table: str, source: str, line: int | None, reason: str, raw: dict[str, Any]) -> None:
        self._rejected[table] = self._rejected.get(table, 0) + 1
        self.conn.execute(
            "INSERT INTO rejects(table_name, source, line, reason, raw) VALUES (?, ?, ?, ?, ?)",
            (table, source, line, reason, json.dumps(raw, ensure_ascii=False)),
        )

    # ------------------------------------------------------------- inserts
    def states(self, names: Iterable[str]) -> None:
        self._insert("states", ({"name": n} for n in names), ignore=True)

    def cities(self, rows: Iterable[dict[str, Any]]) -> None:
        """rows: name, state, optional latitude, longitude."""
        self._insert("cities", rows, ignore=True)

    def flights(self, rows: Iterable[dict[str, Any]]) -> None:
        """rows: flight_number, origin, destination, dep_time, arr_time, price and either ``date``
        or ``weekday``; optional duration, distance_km, airline, nonstop, new_day."""

        def prepared():
            for r in rows:
                r = dict(r)
                r["dep_minute"] = minute_of_day(r["dep_time"])
                r["arr_minute"] = minute_of_day(r["arr_time"])
                if r.get("date"):
                    r["weekday"] = _dt.date.fromisoformat(r["date"]).weekday()
                else:
                    r["date"] = None
                    if r.get("weekday") is None:
                        raise ValueError("a flight needs a date or a weekday")
                if r.get("duration") and r.get("duration_minutes") is None:
                    r["duration_minutes"] = parse_duration_minutes(r["duration"])
                yield r

        self._insert("flights", prepared())

    def driving(self, rows: Iterable[dict[str, Any]]) -> None:
        """rows: origin, destination, duration (text), distance_km; optional flags."""

        def prepared():
            for r in rows:
                r = dict(r)
                r.setdefault("duration_minutes", parse_duration_minutes(r["duration"]))
                r["self_driving_cost"], r["taxi_cost"] = drive_costs(r["distance_km"])
                r.setdefault("flags", "")
                yield r

        self._insert("driving", prepared())

    def restaurants(self, rows: Iterable[dict[str, Any]]) -> None:
        """rows: name, city, cuisines (raw "A, B"), average_cost, rating; optional id, source_id, flags."""
        links = []
        names = set()
        for r in self._with_ids("restaurants", rows):
            for c in split_list(r["cuisines"], ","):
                links.append({"restaurant_id": r["id"], "cuisine": c})
                names.add(c)
        self._insert("cuisines", ({"name": n} for n in sorted(names)), ignore=True)
        self._insert("restaurant_cuisines", links, ignore=True)

    def attractions(self, rows: Iterable[dict[str, Any]]) -> None:
        """rows: name, city; optional latitude, longitude, address, phone, website, category
        (raw, comma separated), rating, review_count, flags."""
        links = []
        for r in self._with_ids("attractions", rows):
            for c in split_list(r.get("category") or "", ","):
                links.append({"attraction_id": r["id"], "category": c})
        self._insert("attraction_categories", links, ignore=True)

    def accommodations(self, rows: Iterable[dict[str, Any]]) -> None:
        """rows: name, city, room_type, price, minimum_nights, maximum_occupancy, rating,
        house_rules (raw "No A & No B" or ""); optional id, source_id, flags."""
        links = []
        rules = set()
        types = set()
        for r in self._with_ids("accommodations", rows):
            types.add(r["room_type"])
            for rule in split_list(r["house_rules"], "&"):
                links.append({"accommodation_id": r["id"], "rule": rule})
                rules.add(rule)
        self._insert("room_types", ({"name": n} for n in sorted(types)), ignore=True)
        self._insert("house_rules", ({"name": n} for n in sorted(rules)), ignore=True)
        self._insert("accommodation_rules", links, ignore=True)

    def _insert(self, table: str, rows: Iterable[dict[str, Any]], ignore: bool = False) -> None:
        """Insert dict rows with one prepared statement (``executemany``): the importers' hot
        path, several times faster than a generic upsert layer. A key that is not a column is
        an error, never silently dropped; a column a row lacks gets its default."""
        columns = self._columns(table)
        statements: dict[tuple[str, ...], str] = {}
        verb = "INSERT OR IGNORE" if ignore else "INSERT"

        def grouped():
            keys: tuple[str, ...] | None = None
            values: list[tuple] = []
            for r in rows:
                k = tuple(r)
                if k != keys or len(values) >= 5000:
                    if values:
                        yield keys, values
                    keys, values = k, []
                values.append(tuple(r.values()))
            if values:
                yield keys, values

        for keys, values in grouped():
            sql = statements.get(keys)
            if sql is None:
                unknown = [k for k in keys if k not in columns]
                if unknown:
                    raise ValueError(f"{table} has no column(s) {', '.join(unknown)}")
                sql = f"{verb} INTO {table} ({', '.join(keys)}) VALUES ({', '.join('?' * len(keys))})"
                statements[keys] = sql
            self.conn.executemany(sql, values)

    def _columns(self, table: str) -> set[str]:
        if table not in self._column_cache:
            self._column_cache[table] = set(self.db[table].columns_dict)
        return self._column_cache[table]

    def _with_ids(self, table: str, rows: Iterable[dict[str, Any]]):
        """Insert rows one batch at a time, yielding each with its assigned ``id``."""
        next_id = (self.conn.execute(f"SELECT coalesce(max(id), 0) FROM {table}").fetchone()[0]) + 1
        batch = []
        for r in rows:
            r = dict(r)
            r.setdefault("flags", "")
            if r.get("id") is None:
                r["id"] = next_id
            next_id = max(next_id, r["id"]) + 1
            batch.append(r)
            yield r
            if len(batch) >= 2000:
                self._insert(table, batch)
                batch = []
        if batch:
            self._insert(table, batch)

    # -------------------------------------------------------------- finish
    def finish(self, **meta: Any) -> None:
        """Record per-table accounting and metadata; ``records`` defaults to rows + rejected."""
        for table in schema.MAIN_TABLES:
            rows = self.conn.execute(f"SELECT count(*) FROM {table}").fetchone()[0]
            rejected = self._rejected.get(table, 0)
            schema.record_stats(self.conn, table, self._records.get(table, rows + rejected), rejected)
        counts = {t: self.conn.execute(f"SELECT count(*) FROM {t}").fetchone()[0] for t in schema.MAIN_TABLES}
        schema.set_meta(
            self.conn,
            kind=self.kind,
            source=self.source,
            partial_flights=int(bool(self.partial_flights)),
            row_counts=json.dumps(counts),
            **meta,
        )
        if "created_at" not in meta:
            schema.set_meta(self.conn, created_at=_dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"))
        self.conn.commit()
        self.conn.execute("VACUUM")


def split_list(text: str | None, sep: str) -> list[str]:
    """Split "A, B" / "No a & No b" into clean, de-duplicated items, keeping order."""
    out: list[str] = []
    for part in (text or "").split(sep):
        part = part.strip()
        if part and part not in out:
            out.append(part)
    return out


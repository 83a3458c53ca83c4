"""What a database holds, and look-ups for a human: the queries behind ``tripsmt db info`` and
``tripsmt db search``.

Every function takes an open connection (from :func:`tripsmt.planner.db.schema.connect`) and returns
plain data (dicts, :class:`SearchResult`); rendering is the CLI's job. Names a user types are
resolved leniently (case-insensitively, ``"pets"`` for the house rule ``"No pets"``); a name the
database does not know raises :class:`~tripsmt.planner.errors.SpecError` with close matches as the hint.

This module is for people looking at the data; the planner reads through
:mod:`tripsmt.planner.db.queries` and the verifier through its own SQL.
"""

from __future__ import annotations

import datetime as _dt
import json
import sqlite3
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any

from tripsmt.planner.clock import iso_date
from tripsmt.planner.db import schema
from tripsmt.planner.errors import SpecError
from tripsmt.planner.names import near_matches, same_ignoring_case

WEEKDAY_NAMES = ("Monday", "Tuesday", "Wednesday", "Thursday", "Friday", "Saturday", "Sunday")
DEFAULT_LIMIT = 20

# ===================================================================================== info


def table_stats(conn: sqlite3.Connection) -> dict[str, dict[str, int]]:
    """Per main table: ``rows``, ``rejected``, ``records``, ``flagged`` (from ``import_stats``;
    counted from the tables for any table it lacks)."""
    stored = {
        r[0]: {"rows": r[2], "rejected": r[3], "records": r[1], "flagged": r[4]}
        for r in conn.execute("SELECT table_name, records, rows, rejected, flagged FROM import_stats")
    }
    out: dict[str, dict[str, int]] = {}
    for table in schema.MAIN_TABLES:
        if table in stored:
            out[table] = stored[table]
            continue
        rows = conn.execute(f"SELECT count(*) FROM {table}").fetchone()[0]
        rejected = conn.execute("SELECT count(*) FROM rejects WHERE table_name = ?", (table,)).fetchone()[0]
        cols = {r[1] for r in conn.execute(f"PRAGMA table_info({table})")}
        flagged = conn.execute(f"SELECT count(*) FROM {table} WHERE flags != ''").fetchone()[0] if "flags" in cols else 0
        out[table] = {"rows": rows, "rejected": rejected, "records": rows + rejected, "flagged": flagged}
    # a source whose CSV line holds several records (UnsatChristmas: one price per weekday) also
    # says how many CSV lines there were
    for key, value in schema.read_meta(conn).items():
        table = key.removesuffix("_csv_records")
        if key.endswith("_csv_records") and table in out and str(value).isdigit():
            out[table]["csv_records"] = int(value)
    return out


def database_info(conn: sqlite3.Connection) -> dict[str, Any]:
    """``{"tables": {table: {rows, rejected, records, flagged[, csv_records]}}, "meta": {...}}`` - the
    shape ``tripsmt db info --json`` prints. Meta values are the stored text, as written."""
    return {"tables": table_stats(conn), "meta": schema.read_meta(conn)}


def reject_reasons(conn: sqlite3.Connection) -> list[dict[str, Any]]:
    """How many records were rejected for which reason, per table (most frequent first)."""
    return [
        {"table": r[0], "reason": r[1], "count": r[2]}
        for r in conn.execute(
            "SELECT table_name, reason, count(*) FROM rejects GROUP BY 1, 2 ORDER BY 1, 3 DESC, 2"
        )
    ]


# =================================================================================== search


@dataclass
class SearchResult:
    """Rows found (every column, as dicts), the columns worth showing in a table, and how many
    rows matched before the limit."""

    kind: str
    rows: list[dict[str, Any]]
    total: int
    columns: list[str] = field(default_factory=list)

    @property
    def truncated(self) -> bool:
        return self.total > len(self.rows)


def _select(
    conn: sqlite3.Connection,
    kind: str,
    base: str,
    where: Sequence[str],
    params: Sequence[Any],
    order: str,
    limit: int | None,
    columns: list[str],
) -> SearchResult:
    clause = (" WHERE " + " AND ".join(where)) if where else ""
    total = conn.execute(f"SELECT count(*) FROM {base}{clause}", params).fetchone()[0]
    sql = f"SELECT * FROM {base}{clause} ORDER BY {order}"
    args = list(params)
    if limit is not None and limit > 0:
        sql += " LIMIT ?"
        args.append(limit)
    cur = conn.execute(sql, args)
    names = [d[0] for d in cur.description]
    rows = [dict(zip(names, r)) for r in cur.fetchall()]
    return SearchResult(kind=kind, rows=rows, total=total, columns=columns)


def _values(conn: sqlite3.Connection, sql: str, params: Sequence[Any] = ()) -> list[str]:
    return [r[0] for r in conn.execute(sql, params) if r[0] is not None]


def _suggest(word: str, known: Iterable[str], n: int = 3) -> list[str]:
    return near_matches(word, known, n)


def _unknown(what: str, word: str, known: Iterable[str], listing: str) -> SpecError:
    close = _suggest(word, known)
    hint = f"did you mean {', '.join(repr(c) for c in close)}?" if close else listing
    return SpecError(f"unknown {what} {word!r} in this database", hint=hint)


def _match(word: str, known: Iterable[str]) -> str | None:
    """``word`` itself if known, else the one known name equal to it ignoring case."""
    return same_ignoring_case(word, known)


_CITY_SOURCES = {
    "flights": ("origin", "destination"),
    "driving": ("origin", "destination"),
    "restaurants": ("city",),
    "attractions": ("city",),
    "accommodations": ("city",),
}


def resolve_city(conn: sqlite3.Connection, name: str, table: str | None = None) -> str:
    """The city as the database spells it. A city is known when it is in ``cities`` or used by
    ``table`` (TravelPlanner's data files use a few cities its city list lacks)."""
    word = (name or "").strip()
    if not word:
        raise SpecError("empty city name", hint="pass a city, e.g. --city 'San Diego'")
    if conn.execute("SELECT 1 FROM cities WHERE name = ?", (word,)).fetchone():
        return word
    for t in [table] if table else []:
        for col in _CITY_SOURCES.get(t, ()):
            if conn.execute(f"SELECT 1 FROM {t} WHERE {col} = ? LIMIT 1", (word,)).fetchone():
                return word
    known = _values(conn, "SELECT name FROM cities")
    for t in [table] if table else []:
        for col in _CITY_SOURCES.get(t, ()):
            known += _values(conn, f"SELECT DISTINCT {col} FROM {t}")
    hit = _match(word, known)
    if hit:
        return hit
    raise _unknown("city", word, known, "list the cities with `tripsmt db search cities`")


def resolve_state(conn: sqlite3.Connection, name: str) -> str:
    known = _values(conn, "SELECT name FROM states UNION SELECT DISTINCT state FROM cities")
    hit = _match(name.strip(), known)
    if hit:
        return hit
    raise _unknown("state", name, known, f"this database has {len(known)} states")


def _resolve_in(
    conn: sqlite3.Connection, what: str, plural: str, name: str, table: str, column: str = "name"
) -> str:
    known = _values(conn, f"SELECT DISTINCT {column} FROM {table} ORDER BY 1")
    if not known:
        raise SpecError(f"this database has no {plural}", hint=f"search without the {what} filter")
    hit = _match(name.strip(), known)
    if hit:
        return hit
    raise _unknown(what, name, known, f"known {plural}: {', '.join(known[:15])}" + (" …" if len(known) > 15 else ""))


def parse_date(text: str) -> _dt.date:
    try:
        return iso_date(text)
    except ValueError:
        raise SpecError(f"not a date: {text!r}", hint="write dates as YYYY-MM-DD, e.g. 2022-03-16") from None


def search_cities(
    conn: sqlite3.Connection, *, state: str | None = None, name: str | None = None, limit: int | None = DEFAULT_LIMIT
) -> SearchResult:
    """Cities, optionally in ``state`` and/or whose name contains ``name`` (case-insensitive)."""
    where, params = [], []
    if state:
        where.append("state = ?")
        params.append(resolve_state(conn, state))
    if name:
        where.append("instr(lower(name), lower(?)) > 0")
        params.append(name.strip())
    return _select(conn, "cities", "cities", where, params, "name", limit, ["name", "state"])


def search_flights(
    conn: sqlite3.Connection,
    *,
    origin: str,
    destination: str,
    date: str | None = None,
    limit: int | None = DEFAULT_LIMIT,
) -> SearchResult:
    """Flights from ``origin`` to ``destination``; with ``date``, the dated flights of that day
    and the weekly-scheduled ones of its weekday."""
    where = ["origin = ?", "destination = ?"]
    params: list[Any] = [resolve_city(conn, origin, "flights"), resolve_city(conn, destination, "flights")]
    if date:
        day = parse_date(date)
        where.append("(date = ? OR (date IS NULL AND weekday = ?))")
        params += [day.isoformat(), day.weekday()]
    result = _select(
        conn, "flights", "flights", where, params, "date, weekday, dep_minute, price, id", limit,
        ["flight_number", "date", "weekday", "dep_time", "arr_time", "duration", "price", "airline", "nonstop", "new_day"],
    )
    for r in result.rows:
        r["weekday_name"] = WEEKDAY_NAMES[r["weekday"]] if r.get("weekday") is not None else None
    return result


def search_driving(
    conn: sqlite3.Connection, *, origin: str, destination: str, limit: int | None = DEFAULT_LIMIT
) -> SearchResult:
    """The drive(s) from ``origin`` to ``destination`` (self-driving and taxi costs per car)."""
    params = [resolve_city(conn, origin, "driving"), resolve_city(conn, destination, "driving")]
    return _select(
        conn, "driving", "driving", ["origin = ?", "destination = ?"], params, "id", limit,
        ["origin", "destination", "duration", "distance_km", "self_driving_cost", "taxi_cost", "flags"],
    )


def search_restaurants(
    conn: sqlite3.Connection, *, city: str, cuisine: str | None = None, limit: int | None = DEFAULT_LIMIT
) -> SearchResult:
    """Restaurants in ``city`` (cheapest first), optionally serving ``cuisine``."""
    where = ["city = ?"]
    params: list[Any] = [resolve_city(conn, city, "restaurants")]
    if cuisine:
        where.append("EXISTS (SELECT 1 FROM restaurant_cuisines rc WHERE rc.restaurant_id = restaurants.id AND rc.cuisine = ?)")
        params.append(_resolve_in(conn, "cuisine", "cuisines", cuisine, "cuisines"))
    return _select(
        conn, "restaurants", "restaurants", where, params, "average_cost, id", limit,
        ["name", "cuisines", "average_cost", "rating", "flags"],
    )


def search_attractions(
    conn: sqlite3.Connection, *, city: str, category: str | None = None, limit: int | None = DEFAULT_LIMIT
) -> SearchResult:
    """Attractions in ``city``, optionally of ``category``."""
    where = ["city = ?"]
    params: list[Any] = [resolve_city(conn, city, "attractions")]
    if category:
        where.append(
            "EXISTS (SELECT 1 FROM attraction_categories ac WHERE ac.attraction_id = attractions.id AND ac.category = ?)"
        )
        params.append(_resolve_in(conn, "category", "attraction categories", category, "attraction_categories", "category"))
    return _select(
        conn, "attractions", "attractions", where, params, "id", limit,
        ["name", "category", "rating", "review_count", "address", "flags"],
    )


def resolve_rule(conn: sqlite3.Connection, allows: str) -> str:
    """The house rule that forbids what ``allows`` names: ``"pets"`` / ``"No pets"`` -> ``"No pets"``."""
    word = allows.strip().lower()
    if word.startswith("no "):
        word = word[3:].strip()
    known = _values(conn, "SELECT name FROM house_rules ORDER BY 1")
    if not known:
        raise SpecError("this database has no house rules", hint="search without --allows")
    for rule in known:
        if rule.lower() in (f"no {word}", word):
            return rule
    things = [r[3:] if r.lower().startswith("no ") else r for r in known]
    raise _unknown("house rule", allows, things, f"known: {', '.join(things)}")


def resolve_room_type(conn: sqlite3.Connection, room_type: str) -> tuple[str, bool]:
    """``(room type, negated)``: ``"private"`` -> ("Private room", False), TravelPlanner's
    ``"entire room"`` -> ("Entire home/apt", False), ``"not shared room"`` -> ("Shared room", True)."""
    word = room_type.strip().lower()
    negated = word.startswith("not ")
    if negated:
        word = word[4:].strip()
    known = _values(conn, "SELECT name FROM room_types ORDER BY 1")
    if not known:
        raise SpecError("this database has no accommodations", hint="search without --room-type")
    hit = _match(word, known)
    if hit is None and word:
        first = word.split()[0]
        starts = [k for k in known if k.lower().split()[0] == first]
        hit = starts[0] if len(starts) == 1 else None
    if hit is None:
        raise _unknown("room type", room_type, known, f"known: {', '.join(known)} (or 'not shared room')")
    return hit, negated


def search_accommodations(
    conn: sqlite3.Connection,
    *,
    city: str,
    room_type: str | None = None,
    allows: str | None = None,
    max_price: float | None = None,
    limit: int | None = DEFAULT_LIMIT,
) -> SearchResult:
    """Accommodations in ``city`` (cheapest first), optionally of a room type, allowing what
    ``allows`` names (no "No <it>" house rule), costing at most ``max_price`` a night."""
    where = ["city = ?"]
    params: list[Any] = [resolve_city(conn, city, "accommodations")]
    if room_type:
        rt, negated = resolve_room_type(conn, room_type)
        where.append("room_type != ?" if negated else "room_type = ?")
        params.append(rt)
    if allows:
        where.append(
            "NOT EXISTS (SELECT 1 FROM accommodation_rules ar "
            "WHERE ar.accommodation_id = accommodations.id AND ar.rule = ?)"
        )
        params.append(resolve_rule(conn, allows))
    if max_price is not None:
        where.append("price <= ?")
        params.append(max_price)
    return _select(
        conn, "accommodations", "accommodations", where, params, "price, id", limit,
        ["name", "room_type", "price", "minimum_nights", "maximum_occupancy", "rating", "house_rules", "flags"],
    )


def search_rejects(conn: sqlite3.Connection, *, table: str | None = None, limit: int | None = DEFAULT_LIMIT) -> SearchResult:
    """Records an import rejected (reason and raw record), optionally of one table."""
    where, params = [], []
    if table:
        known = list(schema.MAIN_TABLES)
        hit = _match(table.strip(), known)
        if hit is None:
            raise _unknown("table", table, known, f"tables: {', '.join(known)}")
        where.append("table_name = ?")
        params.append(hit)
    result = _select(
        conn, "rejects", "rejects", where, params, "table_name, id", limit,
        ["table_name", "source", "line", "reason", "raw"],
    )
    for r in result.rows:
        try:
            r["raw"] = json.loads(r["raw"])
        except (TypeError, ValueError):
            pass
    return result

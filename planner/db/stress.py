"""A densified copy of a database, to measure how the solver scales with more options.

Every flight gets ``factor - 1`` siblings on the same route and day (departures shifted by a
deterministic offset, prices varied), and every restaurant, attraction and accommodation gets
``factor - 1`` siblings in its city ("Name (2)", … with varied prices). Nothing else changes.
The copy is for benchmarks only (``meta.kind`` says so); it is never bundled.
"""

from __future__ import annotations

import shutil
import sqlite3
from pathlib import Path

from tripsmt.planner.db import schema


def densify(src: str | Path, out: str | Path, factor: int = 10) -> Path:
    if factor < 1:
        raise ValueError("factor must be at least 1")
    schema.connect(src).close()  # validates the source
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(src, out)
    conn = sqlite3.connect(out)
    conn.row_factory = sqlite3.Row
    _flights(conn, factor)
    for table, price_col in (("restaurants", "average_cost"), ("attractions", None), ("accommodations", "price")):
        _places(conn, table, price_col, factor)
    meta = schema.read_meta(conn)
    for table in schema.MAIN_TABLES:
        rows = conn.execute(f"SELECT count(*) FROM {table}").fetchone()[0]
        conn.execute("UPDATE import_stats SET rows = ?, records = ? + rejected WHERE table_name = ?", (rows, rows, table))
    schema.set_meta(conn, kind=f"stress-{meta.get('kind', '')}", source=f"{meta.get('source')} densified x{factor}")
    conn.commit()
    conn.execute("VACUUM")
    conn.close()
    return out


def _flights(conn: sqlite3.Connection, factor: int) -> None:
    rows = conn.execute("SELECT * FROM flights ORDER BY id").fetchall()
    cols = [c for c in rows[0].keys() if c != "id"] if rows else []
    new = []
    for r in rows:
        for k in range(1, factor):
            d = dict(r)
            del d["id"]
            shift = (k * 97) % 600 - 300  # minutes, deterministic, within +-5 h
            dep = (d["dep_minute"] + shift) % 1440
            arr = d["arr_minute"] + shift
            d["new_day"] = 1 if arr >= 1440 or (d.get("new_day") or 0) else d.get("new_day")
            arr %= 1440
            d["dep_minute"], d["arr_minute"] = dep, arr
            d["dep_time"], d["arr_time"] = f"{dep // 60:02d}:{dep % 60:02d}", f"{arr // 60:02d}:{arr % 60:02d}"
            d["price"] = max(1, round(d["price"] * (0.8 + 0.05 * ((k * 7) % 9))))
            d["flight_number"] = f"{d['flight_number']}x{k}"
            new.append(tuple(d[c] for c in cols))
    if new:
        conn.executemany(f"INSERT INTO flights({', '.join(cols)}) VALUES ({', '.join('?' * len(cols))})", new)


def _places(conn: sqlite3.Connection, table: str, price_col: str | None, factor: int) -> None:
    link = {"restaurants": ("restaurant_cuisines", "restaurant_id"),
            "attractions": ("attraction_categories", "attraction_id"),
            "accommodations": ("accommodation_rules", "accommodation_id")}[table]
    rows = conn.execute(f"SELECT * FROM {table} ORDER BY id").fetchall()
    if not rows:
        return
    next_id = rows[-1]["id"] + 1
    cols = list(rows[0].keys())
    links = {}
    for lr in conn.execute(f"SELECT * FROM {link[0]}"):
        links.setdefault(lr[0], []).append(lr[1])
    new, new_links = [], []
    for r in rows:
        for k in range(2, factor + 1):
            d = dict(r)
            d["id"] = next_id
            d["name"] = f"{r['name']} ({k})"
            if price_col:
                d[price_col] = max(1, round(r[price_col] * (0.7 + 0.1 * ((k * 5) % 7))))
            new.append(tuple(d[c] for c in cols))
            new_links += [(next_id, v) for v in links.get(r["id"], [])]
            next_id += 1
    conn.executemany(f"INSERT INTO {table} VALUES ({', '.join('?' * len(cols))})", new)
    conn.executemany(f"INSERT INTO {link[0]} VALUES (?, ?)", new_links)

"""Import the paper's UnsatChristmas ``database/`` folder into a tripsmt database.

Layout (``../shared/unsatchristmas/database``)::

    flights/flights.csv          Origin,Destination,Sun,Mon,Tu,Wed,Thu,Fri,Sat,Airline,Time,Duration,
                                 non-stop,new day   (UTF-8 with a byte-order mark)
    attractions/attractions.csv  city,name,review_count,rating,category,attributes,longitude,latitude

Decisions:

* **Weekly flights.** A CSV row is one scheduled flight with a price for each weekday. It is
  stored as one ``flights`` row per weekday with ``date`` NULL and ``weekday`` in Python's
  numbering (0 = Monday ... 6 = Sunday): ``Mon``->0, ``Tu``->1, ``Wed``->2, ``Thu``->3,
  ``Fri``->4, ``Sat``->5, ``Sun``->6 (:data:`WEEKDAY_COLUMNS`). ``price`` is that weekday's price.
* **Flight numbers** are synthesised and stable: ``"UC"`` + the 1-based CSV record number
  zero-padded to 3 digits (more if the file has 1,000+ records) + the weekday digit, e.g.
  ``UC0016`` is record 1 on Sunday, ``UC0010`` the same flight on Monday.
* **Accounting.** Each (CSV record, weekday) pair is one source record of ``flights``, so
  ``import_stats.records`` for flights is 7 x the CSV records (270 x 7 = 1,890) and a bad
  weekday price rejects that weekday only; ``meta.flights_csv_records`` holds the CSV count.
* **Times** ``"8:55-12:40"`` are split into departure and arrival; stray spaces
  (``"23:45- 6:05"``) are allowed and a ``"+1"`` (or ``"+2"``) after the arrival sets ``new_day``.
  Otherwise ``new_day`` and ``nonstop`` are the CSV's yes/no columns as written (they do not
  always agree with the clock times; the paper's data is kept as it is). ``duration`` is the
  CSV text (``"6hr45min"``) and ``duration_minutes`` its value. Airlines are kept as written.
* **Cities and states.** The cities are those the files use. Each city's ``state`` is its
  country (or territory for Hong Kong and Macau) from :data:`COUNTRIES`; a city not in that
  table gets the state ``"International"``. Latitude/longitude of cities are left NULL.
* **No restaurants or accommodations.** The paper prices meals and stays at fixed rates, so
  these tables stay empty and ``meta`` records ``meal_price_per_person = 30`` (per meal) and
  ``night_price_per_person = 100`` (per night).
* **Attractions**: ``category`` goes to ``attraction_categories``; an empty rating, review count
  or coordinate is NULL (the row is kept, unflagged); ``attributes`` (a free-text description)
  has no column in the schema and is not stored. Records without name or city are rejected.
"""

from __future__ import annotations

import json
import re
import time
from pathlib import Path
from typing import Any

from tripsmt.planner.db import schema
from tripsmt.planner.db.importing import (
    ImportResult,
    ProgressFn,
    RejectedRecord,
    Ticker,
    checked,
    count_lines,
    flight_duration,
    hhmm,
    import_csv,
    named_in_city,
    no_progress,
    parse_number,
    parse_whole,
    read_csv,
    require_file,
    resolve_folder,
    stats,
    unlisted_cities,
)
from tripsmt.planner.db.travelplanner import fast_writes, write_atomically
from tripsmt.planner.db.writer import Writer
from tripsmt.planner.errors import ImportFailure

FLIGHTS_FILE = "flights/flights.csv"
ATTRACTIONS_FILE = "attractions/attractions.csv"

MEAL_PRICE_PER_PERSON = 30
NIGHT_PRICE_PER_PERSON = 100

#: CSV price column -> weekday (0 = Monday ... 6 = Sunday), in the CSV's order.
WEEKDAY_COLUMNS = {"Sun": 6, "Mon": 0, "Tu": 1, "Wed": 2, "Thu": 3, "Fri": 4, "Sat": 5}

FLIGHT_COLUMNS = ("Origin", "Destination", *WEEKDAY_COLUMNS, "Airline", "Time", "Duration", "non-stop", "new day")
ATTRACTION_COLUMNS = ("city", "name", "review_count", "rating", "category", "longitude", "latitude")

#: city -> the "state" it is stored under (its country or territory).
COUNTRIES = {
    "Bangkok": "Thailand",
    "Dubai": "United Arab Emirates",
    "Hong Kong": "Hong Kong",
    "Istanbul": "Turkey",
    "Kuala Lumpur": "Malaysia",
    "London": "United Kingdom",
    "Macau": "Macau",
    "New York City": "United States",
    "Paris": "France",
    "Singapore": "Singapore",
}
FALLBACK_STATE = "International"

_TIME = re.compile(r"\s*(\d{1,2}:\d{2})\s*[-–]\s*(\d{1,2}:\d{2})\s*(?:\(?\s*\+\s*(\d)\s*\)?)?\s*")


def flight_number(record: int, weekday: int, width: int = 3) -> str:
    """The synthesised number of CSV record ``record`` (1-based) on ``weekday``: ``UC0016``."""
    return f"UC{record:0{width}d}{weekday}"


def parse_time_range(text: str) -> tuple[str, int, str, int, int]:
    """``"8:55-12:40"`` -> ("08:55", 535, "12:40", 760, days later); ``"23:45- 6:05+1"`` -> days later 1."""
    m = _TIME.fullmatch(text or "")
    if not m:
        raise RejectedRecord(f"bad time {text!r} (expected 'h:mm-h:mm')")
    dep, dep_min = hhmm(m.group(1), "departure time")
    arr, arr_min = hhmm(m.group(2), "arrival time")
    return dep, dep_min, arr, arr_min, int(m.group(3) or 0)


def _yes_no(text: str, what: str) -> int | None:
    t = (text or "").strip().lower()
    if t in ("yes", "y", "true", "1"):
        return 1
    if t in ("no", "n", "false", "0"):
        return 0
    if not t:
        return None
    raise RejectedRecord(f"bad {what} {text!r} (expected yes/no)")


def import_unsatchristmas(
    path: str | Path, out: str | Path, *, progress: ProgressFn = no_progress
) -> ImportResult:
    """Import the UnsatChristmas folder ``path`` into a new database at ``out``."""
    folder = resolve_folder(path, "flights", "UnsatChristmas database")
    if not (folder / FLIGHTS_FILE).exists() and (folder / "accommodations").is_dir():
        raise ImportFailure(
            f"{folder} has no {FLIGHTS_FILE}: it looks like a TravelPlanner folder",
            hint="import it with `tripsmt db import PATH --out FILE`",
        )
    flights_csv = require_file(folder, FLIGHTS_FILE, "the weekly flights CSV (" + ", ".join(FLIGHT_COLUMNS) + ")")
    attractions_csv = require_file(
        folder, ATTRACTIONS_FILE, "the attractions CSV (city, name, review_count, rating, category, attributes, longitude, latitude)"
    )
    started = time.monotonic()

    def build(tmp: Path) -> ImportResult:
        with Writer(tmp, kind="unsatchristmas", source=str(folder), partial_flights=False) as w:
            fast_writes(w)
            csv_records = _flights(w, flights_csv, FLIGHTS_FILE, progress)
            _attractions(w, attractions_csv, ATTRACTIONS_FILE, progress)
            _cities(w)
            w.finish(
                files=json.dumps({"flights": FLIGHTS_FILE, "attractions": ATTRACTIONS_FILE}),
                flights_csv_records=csv_records,
                flights_records_unit="one record per CSV row and weekday (7 per CSV row)",
                flight_number_scheme="UC + CSV record number (zero-padded) + weekday digit (0=Monday..6=Sunday)",
                meal_price_per_person=MEAL_PRICE_PER_PERSON,
                night_price_per_person=NIGHT_PRICE_PER_PERSON,
                states_are="countries (territories for Hong Kong and Macau)",
                importer="tripsmt.planner.db.unsatchristmas",
            )
            seconds = round(time.monotonic() - started, 2)
            schema.set_meta(w.conn, import_seconds=seconds)
            return ImportResult(
                out=Path(out), seconds=seconds, tables=stats(w.conn), meta=schema.read_meta(w.conn),
                unlisted_cities=unlisted_cities(w.conn),
            )

    return write_atomically(out, build, [flights_csv, attractions_csv])


def _flights(w: Writer, path: Path, rel: str, progress: ProgressFn) -> int:
    total = max(count_lines(path) - 1, 0)
    width = max(3, len(str(total)))
    step = Ticker(progress, rel, total, every=100)
    csv_records = 0
    records = 0

    def rows():
        nonlocal csv_records, records
        for n, rec, problem in read_csv(path, rel, FLIGHT_COLUMNS):
            step.tick()
            csv_records += 1
            records += len(WEEKDAY_COLUMNS)
            if n >= 10**width:
                raise ImportFailure(f"{rel} grew while it was read (record {n})")
            try:
                if problem:
                    raise RejectedRecord(problem)
                base = _flight_base(rec)
            except RejectedRecord as exc:
                for col in WEEKDAY_COLUMNS:  # every weekday record of this row is unusable
                    w.reject("flights", rel, n, f"{exc} (weekday {col})", {**rec, "weekday_column": col})
                continue
            for col, weekday in WEEKDAY_COLUMNS.items():
                try:
                    price = parse_number(rec[col], f"{col} price")
                    if price is None:
                        raise RejectedRecord(f"no {col} price")
                except RejectedRecord as exc:
                    w.reject("flights", rel, n, str(exc), {**rec, "weekday_column": col})
                    continue
                yield {**base, "flight_number": flight_number(n, weekday, width), "weekday": weekday, "price": price}

    w.flights(rows())
    w.count_records("flights", records)
    step.close()
    return csv_records


def _flight_base(rec: dict[str, str]) -> dict[str, Any]:
    reasons = []
    origin, dest = rec["Origin"], rec["Destination"]
    if not origin or not dest:
        reasons.append("no origin or destination")
    row: dict[str, Any] = {"origin": origin, "destination": dest, "airline": rec["Airline"] or None, "date": None}
    try:
        row["dep_time"], row["dep_minute"], row["arr_time"], row["arr_minute"], later = parse_time_range(rec["Time"])
    except RejectedRecord as exc:
        reasons.append(str(exc))
        later = 0
    row.update(flight_duration(rec["Duration"], reasons))
    try:
        row["nonstop"] = _yes_no(rec["non-stop"], "non-stop")
        row["new_day"] = _yes_no(rec["new day"], "new day")
    except RejectedRecord as exc:
        reasons.append(str(exc))
    if reasons:
        raise RejectedRecord("; ".join(reasons))
    if later:
        row["new_day"] = 1
    row["distance_km"] = None
    return row


def _attractions(w: Writer, path: Path, rel: str, progress: ProgressFn) -> None:
    import_csv(w, "attractions", path, rel, ATTRACTION_COLUMNS, _attraction_row, progress, every=200)


def _attraction_row(rec: dict[str, str]) -> dict[str, Any]:
    reasons = named_in_city(rec, "name", "city")
    row: dict[str, Any] = {"name": rec["name"], "city": rec["city"], "category": rec["category"] or None}
    for key, parse in (
        ("rating", parse_number),
        ("review_count", parse_whole),
        ("latitude", parse_number),
        ("longitude", parse_number),
    ):
        try:
            row[key] = parse(rec[key], key.replace("_", " "))
        except RejectedRecord as exc:
            reasons.append(str(exc))
    return checked(row, reasons)

def _cities(w: Writer) -> None:
    """The cities the flights and attractions use, each in its country."""
    names = [
        r[0]
        for r in w.conn.execute(
            "SELECT origin FROM flights UNION SELECT destination FROM flights "
            "UNION SELECT city FROM attractions ORDER BY 1"
        )
    ]
    cities = [{"name": n, "state": COUNTRIES.get(n, FALLBACK_STATE)} for n in names]
    w.states(sorted({c["state"] for c in cities}))
    w.cities(cities)

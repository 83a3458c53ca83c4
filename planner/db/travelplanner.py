"""Import TravelPlanner's ``database/`` folder into a tripsmt database.

The folder layout is the one of the official download (OSU-NLP-Group/TravelPlanner) and of
``../shared/travelplanner/database``::

    accommodations/clean_accommodations_2022.csv   ,NAME,room type,price,minimum nights,...
    attractions/attractions.csv                    Name,Latitude,Longitude,Address,Phone,Website,City
    restaurants/clean_restaurant_2022.csv          ,Name,City,Cuisines,Average Cost,Aggregate Rating
    googleDistanceMatrix/distance.csv              origin,destination,cost,duration,distance
    background/citySet_with_states.txt             city<TAB>state, one a line
    background/stateSet.txt                        state, one a line
    flights/*.csv                                  exactly one file: clean_Flights_2022.csv (official,
                                                   3.8 M rows) or a subset such as
                                                   flights_reference_subset.csv

Decisions (see also :mod:`tripsmt.planner.db.schema` for the conventions):

* Every CSV record is either a row or a reject: ``import_stats`` holds ``rows + rejected ==
  records`` per table, where records are the CSV records (header excluded, blank lines skipped,
  as Python's ``csv`` module counts them) or the non-empty lines of the ``background`` files.
* Values are normalised: ``"1,144 km"`` -> 1144.0, ``"10 hours 55 mins"`` / ``"1 day 3 hours"``
  -> minutes, ``"131.0"`` -> 131.0, minimum nights ``"1.0"`` -> 1, an empty ``house_rules`` -> ``""``
  (no rules), an empty review rate -> NULL.
* Rejected (reason + raw record in ``rejects``): accommodations without name, price, minimum
  nights, room type, occupancy or city (several reasons are joined with ``"; "``); restaurants
  and attractions without name or city (or with an unreadable number); drives whose duration or
  distance is empty (``"no route"``); flights without number, route, date, times or price.
* Kept but flagged: accommodations with an empty ``house_rules`` (``missing_house_rules``) or
  review rate (``missing_rating``) - TravelPlanner's tools ``dropna()`` them, so its evaluator
  cannot see them; drives whose duration contains "day" (``multi_day_drive``).
* The leading unnamed index column of the restaurants and accommodations CSVs is kept as
  ``source_id``.
* Flights: ``Distance`` in TravelPlanner is in statute miles (it comes from the BTS on-time
  table: Atlanta-Chattanooga is 106); it is stored converted to ``distance_km``. Every row is one
  scheduled leg, so ``nonstop = 1``; ``new_day = 1`` when the arrival clock time is earlier than
  the departure's; ``airline`` is unknown (NULL).
* ``partial_flights = 1`` unless the flights file is the full official table (at least
  1,000,000 records and no "subset" in its name).
* Cities used by a data file but absent from ``citySet_with_states.txt`` (e.g. 43 accommodation
  cities) are kept as they are: their rows stay, no state is invented for them, and they are
  listed in ``meta.unlisted_cities`` (JSON). Lookups are by exact city name.
* Duplicate lines of ``distance.csv`` (the same ordered pair several times) are kept as
  separate rows, as in the source; their number is in ``meta.driving_duplicate_pairs``.

:func:`import_travelplanner` prints nothing; pass ``progress`` to be told how far it got.
"""

from __future__ import annotations

import csv
import datetime as _dt
import json
import time
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

from tripsmt.planner.db import schema
from tripsmt.planner.db.writer import Writer, minute_of_day, parse_duration_minutes, parse_km
from tripsmt.planner.errors import ImportFailure
from tripsmt.planner.files import atomic_path, input_file, user_path

#: ``progress(step, done, total)``: ``step`` names the file being read, ``done`` counts the
#: records read so far and ``total`` is an estimate of all of them (None when unknown).
#: Called with ``done == 0`` when a step starts and ``done == total`` when it ends.
ProgressFn = Callable[[str, int, "int | None"], None]

MILE_KM = 1.609344
FULL_FLIGHTS_MIN_RECORDS = 1_000_000
OFFICIAL_FLIGHTS_FILE = "clean_Flights_2022.csv"

ACCOMMODATIONS_FILE = "accommodations/clean_accommodations_2022.csv"
ATTRACTIONS_FILE = "attractions/attractions.csv"
RESTAURANTS_FILE = "restaurants/clean_restaurant_2022.csv"
DISTANCE_FILE = "googleDistanceMatrix/distance.csv"
CITIES_FILE = "background/citySet_with_states.txt"
STATES_FILE = "background/stateSet.txt"

FLIGHT_COLUMNS = (
    "Flight Number", "Price", "DepTime", "ArrTime", "ActualElapsedTime", "FlightDate",
    "OriginCityName", "DestCityName", "Distance",
)
ACCOMMODATION_COLUMNS = (
    "NAME", "room type", "price", "minimum nights", "review rate number", "house_rules",
    "maximum occupancy", "city",
)
ATTRACTION_COLUMNS = ("Name", "Latitude", "Longitude", "Address", "Phone", "Website", "City")
RESTAURANT_COLUMNS = ("Name", "City", "Cuisines", "Average Cost", "Aggregate Rating")
DISTANCE_COLUMNS = ("origin", "destination", "duration", "distance")


@dataclass
class ImportResult:
    """What an import produced (the CLI renders it)."""

    out: Path
    seconds: float
    tables: dict[str, dict[str, int]]
    meta: dict[str, str]
    unlisted_cities: list[str] = field(default_factory=list)


# =====================================================================================
# Helpers shared with the UnsatChristmas importer
# =====================================================================================


class RejectedRecord(ValueError):
    """A record cannot be stored; the message is the reject reason."""


def no_progress(step: str, done: int, total: int | None) -> None:
    """The default progress callback: silent."""


def resolve_folder(path: str | Path, marker: str, what: str) -> Path:
    """The import folder: ``path`` itself, or ``path/database`` when ``marker`` is only there."""
    p = user_path(path, "import folder", ImportFailure)
    if not p.exists():
        raise ImportFailure(f"folder {p} does not exist", hint=f"pass the {what} folder")
    if not p.is_dir():
        raise ImportFailure(f"{p} is not a folder", hint=f"pass the {what} folder, not a file")
    if not (p / marker).exists() and (p / "database" / marker).exists():
        p = p / "database"
    return p.resolve()


def require_file(folder: Path, rel: str, expected: str) -> Path:
    """``folder/rel``, or :class:`ImportFailure` naming the file and what it should hold."""
    f = folder / rel
    if not f.exists() and not f.is_symlink():
        raise ImportFailure(
            f"{folder} has no {rel}",
            hint=f"expected {rel}: {expected}",
        )
    input_file(f, "source file", ImportFailure, hint=f"expected {rel}: {expected}")  # no device, FIFO or folder
    return f


duration_minutes = lru_cache(maxsize=65536)(parse_duration_minutes)


def count_lines(path: Path) -> int:
    """Newlines in a file (fast; an estimate of its records for progress bars)."""
    n = 0
    last = b"\n"
    with open(path, "rb") as fh:
        while chunk := fh.read(1 << 20):
            n += chunk.count(b"\n")
            last = chunk[-1:]
    return n + (last != b"\n")


def read_csv(
    path: Path, rel: str, required: tuple[str, ...]
) -> Iterator[tuple[int, dict[str, str], str | None]]:
    """Stream a CSV file as ``(record number, record, problem)``.

    The record maps header names to stripped text (a leading unnamed column is under ``""``);
    ``problem`` is set when the record has the wrong number of fields. Raises
    :class:`ImportFailure` when the header lacks a ``required`` column or the file is unreadable.
    A UTF-8 byte-order mark is ignored.
    """
    try:
        fh = open(path, newline="", encoding="utf-8-sig")
    except OSError as exc:
        raise ImportFailure(f"cannot read {rel}: {exc.strerror}") from exc
    with fh:
        reader = csv.reader(fh)
        n = 0
        try:
            header = next(reader, None)
            if header is None:
                raise ImportFailure(f"{rel} is empty", hint=f"expected a header with {', '.join(required)}")
            header = [h.strip() for h in header]
            missing = [c for c in required if c not in header]
            if missing:
                raise ImportFailure(
                    f"{rel} lacks the column(s) {', '.join(repr(m) for m in missing)}",
                    hint=f"expected a header with {', '.join(required)}; found {', '.join(map(repr, header))}",
                )
            width = len(header)
            for row in reader:
                if not row:
                    continue
                n += 1
                problem = None
                if len(row) != width:
                    problem = f"wrong number of fields ({len(row)}, expected {width})"
                    row = (row + [""] * width)[:width] if len(row) < width else row
                rec = {h: (v or "").strip() for h, v in zip(header, row)}
                if len(row) > width:
                    rec["_extra"] = json.dumps(row[width:], ensure_ascii=False)
                yield n, rec, problem
        except csv.Error as exc:
            raise ImportFailure(f"{rel} is not a readable CSV file (record {n + 1}: {exc})") from exc
        except UnicodeDecodeError as exc:
            raise ImportFailure(
                f"{rel} is not UTF-8 text (record {n + 1}: {exc.reason})",
                hint="re-save the file as UTF-8",
            ) from exc


def read_lines(path: Path, rel: str) -> list[tuple[int, str]]:
    """The non-empty lines of a text file as ``(1-based line number, text)``; the last line
    counts whether or not it ends with a newline."""
    try:
        text = path.read_text(encoding="utf-8-sig")
    except OSError as exc:
        raise ImportFailure(f"cannot read {rel}: {exc.strerror}") from exc
    except UnicodeDecodeError as exc:
        raise ImportFailure(f"{rel} is not UTF-8 text ({exc.reason})", hint="re-save the file as UTF-8") from exc
    return [(i, line.strip()) for i, line in enumerate(text.splitlines(), start=1) if line.strip()]


@lru_cache(maxsize=65536)  # prices, distances and times repeat: millions of flights, few values
def parse_number(text: str | None, what: str) -> float | None:
    """``"131.0"`` -> 131.0, ``"1,234"`` -> 1234.0, ``"$46"`` -> 46.0, ``""`` -> None; else :class:`RejectedRecord`."""
    t = (text or "").strip().replace(",", "").lstrip("$").strip()
    if not t:
        return None
    try:
        value = float(t)
    except ValueError:
        raise RejectedRecord(f"bad {what} {text!r}") from None
    if value != value or value in (float("inf"), float("-inf")):
        raise RejectedRecord(f"bad {what} {text!r}")
    low, high = _value_bounds(what)
    if not low <= value <= high:  # what the solver could not use: an occupancy of 0, a price of 1e308
        raise RejectedRecord(f"{what} {text!r} is out of range ({low:g} to {high:g})")
    return value


def _value_bounds(what: str) -> tuple[float, float]:
    """The range a source number must be in to be stored (by what it is: planner.limits)."""
    from tripsmt.planner import limits

    if what.endswith(("price", "cost")):
        return 0.0, limits.MAX_PRICE
    return {"distance": (0.0, limits.MAX_KM), "rating": (0.0, 5.0), "review rate": (0.0, 5.0),
            "index": (0.0, float(limits.MAX_INDEX)), "review count": (0.0, 1e9), "minimum nights": (0.0, float(limits.MAX_NIGHTS)),
            "maximum occupancy": (1.0, float(limits.MAX_OCCUPANCY)), "latitude": (-90.0, 90.0),
            "longitude": (-180.0, 180.0)}.get(what, (-1e12, 1e12))


def parse_whole(text: str | None, what: str) -> int | None:
    """``"1.0"`` -> 1, ``"2"`` -> 2, ``""`` -> None; a fraction is a :class:`RejectedRecord`."""
    value = parse_number(text, what)
    if value is None:
        return None
    if value != int(value):
        raise RejectedRecord(f"{what} {text!r} is not a whole number")
    return int(value)


def named_in_city(rec: dict[str, str], name: str, city: str) -> list[str]:
    """The reasons a place record cannot be used for lack of a name or a city."""
    return [f"no {what}" for what, col in (("name", name), ("city", city)) if not rec[col]]


def checked(row: dict[str, Any], reasons: list[str]) -> dict[str, Any]:
    """``row``, or :class:`RejectedRecord` with every reason found."""
    if reasons:
        raise RejectedRecord("; ".join(reasons))
    return row


@lru_cache(maxsize=4096)
def parse_date(text: str) -> str:
    """An ISO date from ``"2022-03-09"`` or ``"3/9/2022"``; else :class:`RejectedRecord`."""
    t = (text or "").strip()
    if not t:
        raise RejectedRecord("no date")
    try:
        return _dt.date.fromisoformat(t).isoformat()  # the usual case, and fast
    except ValueError:
        pass
    for fmt in ("%Y-%m-%d", "%m/%d/%Y", "%Y/%m/%d"):
        try:
            return _dt.datetime.strptime(t.split(" ")[0], fmt).date().isoformat()
        except ValueError:
            continue
    raise RejectedRecord(f"bad date {text!r}")


@lru_cache(maxsize=4096)
def hhmm(text: str, what: str) -> tuple[str, int]:
    """``"8:05"`` -> ``("08:05", 485)``; else :class:`RejectedRecord`."""
    try:
        m = minute_of_day(text)
    except ValueError:
        raise RejectedRecord(f"bad {what} {text!r}") from None
    if m >= 1440:  # "24:00" is midnight of the next day
        m -= 1440
    return f"{m // 60:02d}:{m % 60:02d}", m


class Ticker:
    """Calls ``progress`` every ``every`` records of one step."""

    def __init__(self, progress: ProgressFn, step: str, total: int | None, every: int = 1000):
        self.progress, self.step, self.total, self.every = progress, step, total, every
        self.done = 0
        progress(step, 0, total)

    def tick(self) -> None:
        self.done += 1
        if self.done % self.every == 0:
            self.progress(self.step, self.done, self.total if self.total is None else max(self.total, self.done))

    def close(self) -> None:
        self.progress(self.step, self.done, self.done)


def import_csv(
    w: Writer, table: str, path: Path, rel: str, columns: tuple[str, ...],
    to_row: Callable[[dict[str, str]], dict[str, Any]], progress: ProgressFn, every: int = 1000,
) -> int:
    """Read one CSV into ``table``: each record becomes a row (``to_row``) or a reject with its reasons.

    ``to_row`` raises :class:`RejectedRecord` for a record a planner cannot use; a record with the wrong
    number of fields is rejected with that reason too. Returns the number of records read.
    """
    step = Ticker(progress, rel, max(count_lines(path) - 1, 0), every=every)
    records = 0

    def rows():
        nonlocal records
        for n, rec, problem in read_csv(path, rel, columns):
            step.tick()
            records += 1
            reasons = [problem] if problem else []
            try:
                row = to_row(rec)
            except RejectedRecord as exc:
                reasons.append(str(exc))
            if reasons:
                w.reject(table, rel, n, "; ".join(reasons), rec)
            else:
                yield row

    getattr(w, table)(rows())
    w.count_records(table, records)
    step.close()
    return records


def stats(conn) -> dict[str, dict[str, int]]:
    return {
        r[0]: {"records": r[1], "rows": r[2], "rejected": r[3], "flagged": r[4]}
        for r in conn.execute("SELECT table_name, records, rows, rejected, flagged FROM import_stats")
    }


def unlisted_cities(conn) -> list[str]:
    """Cities used by a data table but absent from ``cities``."""
    used = " UNION ".join(
        f"SELECT {col} AS c FROM {t}"
        for t, cols in (
            ("flights", ("origin", "destination")),
            ("driving", ("origin", "destination")),
            ("restaurants", ("city",)),
            ("attractions", ("city",)),
            ("accommodations", ("city",)),
        )
        for col in cols
    )
    q = f"SELECT c FROM ({used}) WHERE c NOT IN (SELECT name FROM cities) ORDER BY c"
    return [r[0] for r in conn.execute(q)]


def fast_writes(w: Writer) -> None:
    """No fsync and an in-memory journal while importing: the file is a temporary one that
    :func:`write_atomically` moves into place only when the import succeeded, so a crash
    cannot leave a half-written database behind. (sqlite-utils commits every few dozen rows,
    and with fsync each commit costs milliseconds: minutes for the official 3.8 M flights.)"""
    w.conn.execute("PRAGMA synchronous = OFF")
    w.conn.execute("PRAGMA journal_mode = MEMORY")


def write_atomically(out: str | Path, build: Callable[[Path], Any], inputs: Iterable[Path] = ()) -> Any:
    """Run ``build(tmp_path)`` and move the result to ``out`` only when it succeeds
    (:func:`tripsmt.planner.files.atomic_path`), so a failed import neither leaves half a database
    nor destroys the previous one; ``out`` must not be a device, a folder or one of ``inputs``."""
    with atomic_path(out, "--out", inputs) as tmp:
        tmp.unlink()  # the builder creates its own database file
        return build(tmp)


# =====================================================================================
# The TravelPlanner importer
# =====================================================================================


def find_flights_file(folder: Path) -> Path:
    """The one ``flights/*.csv`` file (the official one wins when a subset lies beside it)."""
    files = sorted((folder / "flights").glob("*.csv")) if (folder / "flights").is_dir() else []
    if not files:
        raise ImportFailure(
            f"{folder} has no flights/*.csv",
            hint=f"expected flights/{OFFICIAL_FLIGHTS_FILE} or another CSV with the columns "
            + ", ".join(FLIGHT_COLUMNS),
        )
    official = [f for f in files if f.name == OFFICIAL_FLIGHTS_FILE]
    if official:
        return input_file(official[0], "source file", ImportFailure)
    if len(files) > 1:
        raise ImportFailure(
            f"{folder / 'flights'} holds several CSV files: {', '.join(f.name for f in files)}",
            hint="keep one flights file there (the full table or one subset)",
        )
    return input_file(files[0], "source file", ImportFailure)


def import_travelplanner(
    path: str | Path, out: str | Path, *, progress: ProgressFn = no_progress
) -> ImportResult:
    """Import the TravelPlanner folder ``path`` into a new database at ``out``."""
    folder = resolve_folder(path, "accommodations", "TravelPlanner database")
    if not (folder / ACCOMMODATIONS_FILE).exists() and (folder / "flights" / "flights.csv").is_file():
        raise ImportFailure(
            f"{folder} has no {ACCOMMODATIONS_FILE}: it looks like the UnsatChristmas folder",
            hint="import it with `tripsmt db import-unsatchristmas PATH --out FILE`",
        )
    files = {
        "accommodations": require_file(
            folder, ACCOMMODATIONS_FILE, "the accommodations CSV (" + ", ".join(ACCOMMODATION_COLUMNS) + ")"
        ),
        "attractions": require_file(folder, ATTRACTIONS_FILE, "the attractions CSV (" + ", ".join(ATTRACTION_COLUMNS) + ")"),
        "restaurants": require_file(folder, RESTAURANTS_FILE, "the restaurants CSV (" + ", ".join(RESTAURANT_COLUMNS) + ")"),
        "driving": require_file(folder, DISTANCE_FILE, "the distance matrix CSV (origin, destination, cost, duration, distance)"),
        "cities": require_file(folder, CITIES_FILE, "one 'city<TAB>state' a line"),
        "states": require_file(folder, STATES_FILE, "one state a line"),
        "flights": find_flights_file(folder),
    }
    rel = {t: f.relative_to(folder).as_posix() for t, f in files.items()}
    started = time.monotonic()

    def build(tmp: Path) -> ImportResult:
        with Writer(tmp, kind="travelplanner", source=str(folder)) as w:
            fast_writes(w)
            _states_and_cities(w, files, rel, progress)
            records = {
                table: import_csv(w, table, files[table], rel[table], columns, to_row, progress, every=every)
                for table, columns, to_row, every in CSV_TABLES
            }
            flight_records = records["flights"]

            flights_name = files["flights"].name
            w.partial_flights = flight_records < FULL_FLIGHTS_MIN_RECORDS or "subset" in flights_name.lower()
            unlisted = unlisted_cities(w.conn)
            duplicates = w.conn.execute(
                "SELECT coalesce(sum(n - 1), 0) FROM "
                "(SELECT count(*) AS n FROM driving GROUP BY origin, destination HAVING n > 1)"
            ).fetchone()[0]
            w.finish(
                files=json.dumps(rel),
                flights_file=rel["flights"],
                flights_distance_unit="source in miles, stored in km",
                unlisted_cities=json.dumps(unlisted, ensure_ascii=False),
                driving_duplicate_pairs=duplicates,
                importer="tripsmt.planner.db.travelplanner",
            )
            seconds = round(time.monotonic() - started, 2)
            schema.set_meta(w.conn, import_seconds=seconds)
            return ImportResult(
                out=Path(out), seconds=seconds, tables=stats(w.conn), meta=schema.read_meta(w.conn),
                unlisted_cities=unlisted,
            )

    return write_atomically(out, build, files.values())


def _states_and_cities(w: Writer, files: dict[str, Path], rel: dict[str, str], progress: ProgressFn) -> None:
    step = Ticker(progress, rel["states"], None)
    states: list[str] = []
    for line, text in read_lines(files["states"], rel["states"]):
        step.tick()
        w.count_records("states", 1)
        if text in states:
            w.reject("states", rel["states"], line, "duplicate state", {"line": text})
        else:
            states.append(text)
    step.close()

    step = Ticker(progress, rel["cities"], None)
    cities: list[dict[str, Any]] = []
    seen: set[str] = set()
    extra_states: list[str] = []
    for line, text in read_lines(files["cities"], rel["cities"]):
        step.tick()
        w.count_records("cities", 1)
        parts = [p.strip() for p in text.split("\t")]
        if len(parts) != 2 or not parts[0] or not parts[1]:
            w.reject("cities", rel["cities"], line, "not 'city<TAB>state'", {"line": text})
            continue
        name, state = parts
        if name in seen:
            w.reject("cities", rel["cities"], line, "duplicate city", {"city": name, "state": state})
            continue
        seen.add(name)
        if state not in states and state not in extra_states:
            extra_states.append(state)  # named by the city list: a real state, not an invented one
        cities.append({"name": name, "state": state})
    step.close()
    w.count_records("states", len(extra_states))
    w.states(states + extra_states)
    w.cities(cities)


def _flight_row(rec: dict[str, str]) -> dict[str, Any]:
    reasons = []
    number, origin, dest = rec["Flight Number"], rec["OriginCityName"], rec["DestCityName"]
    if not number:
        reasons.append("no flight number")
    if not origin or not dest:
        reasons.append("no origin or destination")
    row: dict[str, Any] = {"flight_number": number, "origin": origin, "destination": dest}
    for key, col, what in (("dep", "DepTime", "departure time"), ("arr", "ArrTime", "arrival time")):
        try:
            row[f"{key}_time"], row[f"{key}_minute"] = hhmm(rec[col], what)
        except RejectedRecord as exc:
            reasons.append(str(exc))
    try:
        row["date"] = parse_date(rec["FlightDate"])
    except RejectedRecord as exc:
        reasons.append(str(exc))
    try:
        row["price"] = parse_number(rec["Price"], "price")
        if row["price"] is None:
            reasons.append("no price")
    except RejectedRecord as exc:
        reasons.append(str(exc))
    duration = rec["ActualElapsedTime"]
    row["duration"] = duration or None
    row["duration_minutes"] = None
    if duration:
        try:
            row["duration_minutes"] = duration_minutes(duration)
        except ValueError:
            reasons.append(f"bad duration {duration!r}")
    try:
        miles = parse_number(rec["Distance"], "distance")
        row["distance_km"] = None if miles is None else round(miles * MILE_KM, 1)
    except RejectedRecord as exc:
        reasons.append(str(exc))
    if reasons:
        raise RejectedRecord("; ".join(reasons))
    row["nonstop"] = 1
    row["new_day"] = int(row["arr_minute"] < row["dep_minute"])
    row["airline"] = None
    return row


def _drive_row(rec: dict[str, str]) -> dict[str, Any]:
    origin, dest, duration, distance = rec["origin"], rec["destination"], rec["duration"], rec["distance"]
    if not origin or not dest:
        raise RejectedRecord("no origin or destination")
    if not duration or not distance:
        raise RejectedRecord("no route")
    try:
        minutes = parse_duration_minutes(duration)
    except ValueError:
        raise RejectedRecord(f"bad duration {duration!r}") from None
    try:
        km = parse_km(distance)
    except ValueError:
        raise RejectedRecord(f"bad distance {distance!r}") from None
    from tripsmt.planner import limits

    if not 0 <= km <= limits.MAX_KM:
        raise RejectedRecord(f"distance {distance!r} is out of range (0 to {limits.MAX_KM:g} km)")
    if not 0 <= minutes <= 100_000:
        raise RejectedRecord(f"duration {duration!r} is out of range")
    return {
        "origin": origin,
        "destination": dest,
        "duration": duration,
        "duration_minutes": minutes,
        "distance_km": km,
        "flags": "multi_day_drive" if "day" in duration.lower() else "",
    }



def _restaurant_row(rec: dict[str, str]) -> dict[str, Any]:
    reasons = named_in_city(rec, "Name", "City")
    row: dict[str, Any] = {"name": rec["Name"], "city": rec["City"], "cuisines": rec["Cuisines"]}
    for key, col, what in (("average_cost", "Average Cost", "average cost"), ("rating", "Aggregate Rating", "rating")):
        try:
            row[key] = parse_number(rec[col], what)
        except RejectedRecord as exc:
            reasons.append(str(exc))
    if "average_cost" in row and row["average_cost"] is None:
        reasons.append("no average cost")
    try:
        row["source_id"] = parse_whole(rec.get(""), "index")
    except RejectedRecord as exc:
        reasons.append(str(exc))
    return checked(row, reasons)


def _attraction_row(rec: dict[str, str]) -> dict[str, Any]:
    reasons = named_in_city(rec, "Name", "City")
    row: dict[str, Any] = {
        "name": rec["Name"],
        "city": rec["City"],
        "address": rec["Address"] or None,
        "phone": rec["Phone"] or None,
        "website": rec["Website"] or None,
    }
    for key, col in (("latitude", "Latitude"), ("longitude", "Longitude")):
        try:
            row[key] = parse_number(rec[col], key)
        except RejectedRecord as exc:
            reasons.append(str(exc))
    return checked(row, reasons)

def _accommodation_row(rec: dict[str, str]) -> dict[str, Any]:
    reasons = []
    row: dict[str, Any] = {
        "name": rec["NAME"],
        "city": rec["city"],
        "room_type": rec["room type"],
        "house_rules": " & ".join(p.strip() for p in rec["house_rules"].split("&") if p.strip()),
    }
    if not rec["NAME"]:
        reasons.append("no name")
    if not rec["city"]:
        reasons.append("no city")
    if not rec["room type"]:
        reasons.append("no room type")
    for key, col, what, parse in (
        ("price", "price", "price", parse_number),
        ("minimum_nights", "minimum nights", "minimum nights", parse_whole),
        ("maximum_occupancy", "maximum occupancy", "maximum occupancy", parse_whole),
        ("rating", "review rate number", "review rate", parse_number),
        ("source_id", "", "index", parse_whole),
    ):
        try:
            row[key] = parse(rec.get(col), what)
        except RejectedRecord as exc:
            reasons.append(str(exc))
            continue
        if row[key] is None and key not in ("rating", "source_id"):
            reasons.append(f"no {what}")
    if reasons:
        raise RejectedRecord("; ".join(reasons))
    flags = []
    if not row["house_rules"]:
        flags.append("missing_house_rules")
    if row["rating"] is None:
        flags.append("missing_rating")
    row["flags"] = ",".join(flags)
    return row


#: (table, the CSV columns it needs, record -> row, progress every N records), in import order
CSV_TABLES = (
    ("flights", FLIGHT_COLUMNS, _flight_row, 5000),
    ("driving", DISTANCE_COLUMNS, _drive_row, 1000),
    ("restaurants", RESTAURANT_COLUMNS, _restaurant_row, 1000),
    ("attractions", ATTRACTION_COLUMNS, _attraction_row, 1000),
    ("accommodations", ACCOMMODATION_COLUMNS, _accommodation_row, 1000),
)

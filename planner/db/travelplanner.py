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

import json
import time
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any

from tripsmt.planner.db import schema
from tripsmt.planner.db.importing import (
    ImportResult,
    ProgressFn,
    RejectedRecord,
    Ticker,
    checked,
    flight_duration,
    hhmm,
    import_csv,
    named_in_city,
    no_progress,
    parse_date,
    parse_number,
    parse_whole,
    read_lines,
    require_file,
    resolve_folder,
    stats,
    unlisted_cities,
)
from tripsmt.planner.db.writer import Writer, parse_duration_minutes, parse_km
from tripsmt.planner.errors import ImportFailure
from tripsmt.planner.files import atomic_path, input_file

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


# the import writes a temporary file and moves it into place (shared with the UnsatChristmas importer)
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
    row.update(flight_duration(rec["ActualElapsedTime"], reasons))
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

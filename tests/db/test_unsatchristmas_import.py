"""The UnsatChristmas importer: weekly flights (weekday mapping, numbers, accounting), attractions."""

from __future__ import annotations

import csv
import datetime as dt
import json
from pathlib import Path

import pytest

from tripsmt.planner.db import info, schema
from tripsmt.planner.db.unsatchristmas import WEEKDAY_COLUMNS, flight_number, import_unsatchristmas, parse_time_range
from tripsmt.planner.errors import ImportFailure

FLIGHTS = (
    "\ufeffOrigin,Destination,Sun,Mon,Tu,Wed,Thu,Fri,Sat,Airline,Time,Duration,non-stop,new day\n"
    "Paris,London,106,100,101,102,103,104,105,Air France,8:55-12:40,6hr45min,yes,no\n"
    "London,Paris,10,11,,13,14,15,16,easyJet,23:45- 6:05+1,7hr20min,no,no\n"
    "London,Atlantis,1,2,3,4,5,6,7,Nowhere Air,soon,1hr0min,yes,no\n"
)
ATTRACTIONS = (
    "city,name,review_count,rating,category,attributes,longitude,latitude\n"
    'Paris,Louvre,"1,234",4.7,Art museum,"Huge museum, famous",2.33,48.86\n'
    "London,Small Park,,,Park,,,\n"
    "London,,3,4.0,Park,,0.1,51.5\n"
)


def write_uc_folder(root: Path) -> Path:
    (root / "flights").mkdir(parents=True, exist_ok=True)
    (root / "attractions").mkdir(parents=True, exist_ok=True)
    (root / "flights" / "flights.csv").write_text(FLIGHTS, encoding="utf-8")
    (root / "attractions" / "attractions.csv").write_text(ATTRACTIONS, encoding="utf-8")
    return root


@pytest.fixture()
def small(tmp_path):
    write_uc_folder(tmp_path / "uc" / "database")
    import_unsatchristmas(tmp_path / "uc", tmp_path / "uc.sqlite")  # the parent folder is accepted too
    return schema.connect(tmp_path / "uc.sqlite")


def test_weekday_columns_follow_python_numbering():
    # 2023-12-24 is a Sunday, 2023-12-25 a Monday ... the CSV's columns run Sun..Sat
    days = [dt.date(2023, 12, 24) + dt.timedelta(days=i) for i in range(7)]
    assert [WEEKDAY_COLUMNS[c] for c in ("Sun", "Mon", "Tu", "Wed", "Thu", "Fri", "Sat")] == [d.weekday() for d in days]
    assert flight_number(1, 6) == "UC0016" and flight_number(12, 0, 4) == "UC00120"


def test_time_ranges():
    assert parse_time_range("8:55-12:40") == ("08:55", 535, "12:40", 760, 0)
    assert parse_time_range("23:45- 6:05") == ("23:45", 1425, "06:05", 365, 0)
    assert parse_time_range("23:45-6:05+1")[4] == 1
    assert parse_time_range("23:45-6:05 (+2)")[4] == 2


def test_small_flights(small):
    rows = {r["flight_number"]: dict(r) for r in small.execute("SELECT * FROM flights")}
    # record 1: every weekday, the price of its column
    assert {rows[flight_number(1, wd)]["price"] for wd in range(7)} == {100, 101, 102, 103, 104, 105, 106}
    assert rows["UC0016"]["price"] == 106 and rows["UC0016"]["weekday"] == 6 and rows["UC0016"]["date"] is None
    assert rows["UC0010"]["price"] == 100
    r = rows["UC0010"]
    assert (r["dep_time"], r["arr_time"], r["duration_minutes"], r["airline"], r["nonstop"], r["new_day"]) == (
        "08:55", "12:40", 405, "Air France", 1, 0)
    # record 2: "+1" sets new_day; the empty Tuesday price rejects that weekday only
    assert rows["UC0020"]["new_day"] == 1 and rows["UC0020"]["nonstop"] == 0
    assert "UC0021" not in rows and len([k for k in rows if k.startswith("UC002")]) == 6
    rejects = small.execute("SELECT line, reason, raw FROM rejects WHERE table_name='flights' ORDER BY id").fetchall()
    assert rejects[0]["line"] == 2 and rejects[0]["reason"] == "no Tu price"
    assert json.loads(rejects[0]["raw"])["weekday_column"] == "Tu"
    # record 3: a bad time rejects all seven weekday records
    assert [r["line"] for r in rejects[1:]] == [3] * 7 and "bad time 'soon'" in rejects[1]["reason"]
    s = {r["table_name"]: dict(r) for r in small.execute("SELECT * FROM import_stats")}
    assert (s["flights"]["records"], s["flights"]["rows"], s["flights"]["rejected"]) == (21, 13, 8)
    meta = schema.read_meta(small)
    assert meta["flights_csv_records"] == "3" and meta["kind"] == "unsatchristmas"
    assert meta["meal_price_per_person"] == "30" and meta["night_price_per_person"] == "100"
    assert meta["partial_flights"] == "0"


def test_small_attractions_and_cities(small):
    att = {r["name"]: dict(r) for r in small.execute("SELECT * FROM attractions")}
    assert set(att) == {"Louvre", "Small Park"}
    assert att["Louvre"]["review_count"] == 1234 and att["Louvre"]["rating"] == 4.7
    assert att["Louvre"]["category"] == "Art museum" and att["Small Park"]["latitude"] is None
    assert att["Small Park"]["flags"] == ""
    cats = {r[0] for r in small.execute("SELECT category FROM attraction_categories")}
    assert cats == {"Art museum", "Park"}
    assert small.execute("SELECT reason FROM rejects WHERE table_name='attractions'").fetchone()[0] == "no name"
    assert {r[0]: r[1] for r in small.execute("SELECT name, state FROM cities")} == {
        "Paris": "France", "London": "United Kingdom"}
    assert small.execute("SELECT count(*) FROM restaurants").fetchone()[0] == 0
    assert small.execute("SELECT count(*) FROM accommodations").fetchone()[0] == 0


def test_errors(tmp_path):
    with pytest.raises(ImportFailure, match="does not exist"):
        import_unsatchristmas(tmp_path / "nope", tmp_path / "x.sqlite")
    folder = write_uc_folder(tmp_path / "database")
    (folder / "attractions" / "attractions.csv").unlink()
    with pytest.raises(ImportFailure, match="attractions/attractions.csv") as exc:
        import_unsatchristmas(folder, tmp_path / "x.sqlite")
    assert "expected" in exc.value.hint
    assert not (tmp_path / "x.sqlite").exists()


# ------------------------------------------------------------------- the shared data


@pytest.fixture(scope="module")
def shared_uc(shared, shared_uc_db):
    """(the shared folder, the database tests/conftest.py imported from it once per session)"""
    return shared / "unsatchristmas" / "database", schema.connect(shared_uc_db)


def _records(path: Path) -> list[dict]:
    with open(path, newline="", encoding="utf-8-sig") as fh:
        return list(csv.DictReader(fh))


def test_shared_counts(shared_uc):
    folder, conn = shared_uc
    flights = _records(folder / "flights/flights.csv")
    attractions = _records(folder / "attractions/attractions.csv")
    assert len(flights) == 270 and len(attractions) == 1225
    s = {r["table_name"]: dict(r) for r in conn.execute("SELECT * FROM import_stats")}
    assert s["flights"]["records"] == 7 * len(flights)
    assert s["flights"]["rows"] + s["flights"]["rejected"] == 7 * len(flights)
    assert schema.read_meta(conn)["flights_csv_records"] == str(len(flights))
    # db info --json says both: weekday records and the CSV lines they came from
    assert info.table_stats(conn)["flights"]["csv_records"] == len(flights)
    assert "csv_records" not in info.table_stats(conn)["attractions"]
    assert s["attractions"]["records"] == len(attractions) == s["attractions"]["rows"] + s["attractions"]["rejected"]
    assert s["cities"]["rows"] == 10 and s["states"]["rows"] == 10
    assert conn.execute("SELECT count(*) FROM attraction_categories").fetchone()[0] == s["attractions"]["rows"]
    assert "Origin" in flights[0]  # the BOM did not leak into the first column name


def test_shared_weekday_price(shared_uc):
    folder, conn = shared_uc
    first = _records(folder / "flights/flights.csv")[0]
    # 2023-12-24 is a Sunday: the search by date returns record 1 at its Sunday price
    found = info.search_flights(conn, origin=first["Origin"], destination=first["Destination"], date="2023-12-24", limit=0)
    by_number = {r["flight_number"]: r for r in found.rows}
    assert by_number["UC0016"]["price"] == float(first["Sun"])
    assert all(r["weekday"] == 6 for r in found.rows)
    for col, wd in WEEKDAY_COLUMNS.items():
        price = conn.execute("SELECT price FROM flights WHERE flight_number=?", (flight_number(1, wd),)).fetchone()[0]
        assert price == float(first[col]), col
    # "23:45- 6:05" in the data parses
    assert conn.execute("SELECT count(*) FROM flights WHERE dep_time='23:45' AND arr_time='06:05'").fetchone()[0] == 7


def test_wrong_importer_is_named(tmp_path):
    from tripsmt.planner.db.travelplanner import import_travelplanner
    from tests.db.test_travelplanner_import import write_tp_folder

    uc = write_uc_folder(tmp_path / "uc")
    with pytest.raises(ImportFailure, match="UnsatChristmas") as exc:
        import_travelplanner(uc, tmp_path / "x.sqlite")
    assert "import-unsatchristmas" in exc.value.hint
    tp = write_tp_folder(tmp_path / "tp")
    with pytest.raises(ImportFailure, match="TravelPlanner") as exc:
        import_unsatchristmas(tp, tmp_path / "x.sqlite")
    assert "tripsmt db import " in exc.value.hint

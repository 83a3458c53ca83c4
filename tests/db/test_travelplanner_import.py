"""The TravelPlanner importer: accounting against the CSVs, normalisation, rejects, flags, errors."""

from __future__ import annotations

import csv
import json
import sqlite3
from pathlib import Path

import pytest

from tripsmt.planner.db import schema
from tripsmt.planner.db.importing import parse_number, parse_whole
from tripsmt.planner.db.travelplanner import import_travelplanner
from tripsmt.planner.errors import ImportFailure

# ------------------------------------------------------------------ a small dirty folder

ACCOMMODATIONS = """\
,NAME,room type,price,minimum nights,review rate number,house_rules,maximum occupancy,city
0,Clean Room,Private room,131.0,1.0,2.0,No smoking,1,Alpha
1,Big Loft,Entire home/apt,"1,131.0",2.0,5.0,No children under 10 &  No parties,4,Alpha
2,,Private room,50.0,1.0,3.0,No pets,2,Alpha
3,Nothing,Shared room,,,3.0,No pets,2,Alpha
4,Open House,Entire home/apt,90.0,3.0,4.0,,3,Beta
5,Unrated,Private room,70.0,1.0,,,2,Beta
6,Half Night,Private room,70.0,1.5,3.0,No visitors,2,Beta
7,Short Row,Private room,70.0
8,Far Away,Private room,80.0,1.0,4.0,No parties,2,Zeta
"""
ATTRACTIONS = """\
Name,Latitude,Longitude,Address,Phone,Website,City
Alpha Museum,40.5,-100.25,"1 Main St, Alpha",(555) 123,https://alpha.example,Alpha
Nameless,40.0,-100.0,"2 Main St",,,
,41.0,-90.0,"3 Main St",,,Beta
Beta Park,41.0,-90.0,,,,Beta
"""
RESTAURANTS = """\
,Name,City,Cuisines,Average Cost,Aggregate Rating
0,Alpha Diner,Alpha,"Tea, Pizza, Indian",46,4.8
1,Beta Grill,Beta,"BBQ, Tea, BBQ",30,0.0
2,,Beta,Cafe,10,3.0
3,Homeless,,Cafe,10,3.0
4,Odd Cost,Beta,Cafe,cheap,3.0
"""
DISTANCE = """\
origin,destination,cost,duration,distance
Alpha,Beta,,10 hours 55 mins,"1,144 km"
Beta,Alpha,,10 hours 49 mins,"1,142 km"
Alpha,Gamma,,1 day 3 hours,"2,500 km"
Gamma,Alpha,,,
Beta,Gamma,,45 mins,850 m
Gamma,Beta,,2 hours,far
"""
FLIGHTS = """\
Flight Number,Price,DepTime,ArrTime,ActualElapsedTime,FlightDate,OriginCityName,DestCityName,Distance
F1,37,11:47,12:34,0 hours 47 minutes,2022-03-09,Alpha,Beta,106.0
F2,120,23:30,01:10,1 hours 40 minutes,2022-03-10,Beta,Alpha,106.0
F3,50,25:00,26:00,1 hours 0 minutes,2022-03-10,Beta,Alpha,106.0
F4,,10:00,11:00,1 hours 0 minutes,2022-03-10,Beta,Alpha,106.0
"""
CITIES = "Alpha\tWestland\nBeta\tEastland\nGamma\tEastland"  # no newline after the last line
STATES = "Westland\nEastland\nNorthland\n"


def write_tp_folder(root: Path, flights_name: str = "my_flights_subset.csv") -> Path:
    """A TravelPlanner-shaped folder with a dirty record of every kind; returns ``root``."""
    files = {
        "accommodations/clean_accommodations_2022.csv": ACCOMMODATIONS,
        "attractions/attractions.csv": ATTRACTIONS,
        "restaurants/clean_restaurant_2022.csv": RESTAURANTS,
        "googleDistanceMatrix/distance.csv": DISTANCE,
        f"flights/{flights_name}": FLIGHTS,
        "background/citySet_with_states.txt": CITIES,
        "background/stateSet.txt": STATES,
    }
    for rel, text in files.items():
        f = root / rel
        f.parent.mkdir(parents=True, exist_ok=True)
        f.write_text(text, encoding="utf-8")
    return root


@pytest.fixture()
def small(tmp_path) -> sqlite3.Connection:
    folder = write_tp_folder(tmp_path / "database")
    import_travelplanner(folder, tmp_path / "small.sqlite")
    return schema.connect(tmp_path / "small.sqlite")


def _stats(conn) -> dict[str, dict]:
    return {r["table_name"]: dict(r) for r in conn.execute("SELECT * FROM import_stats")}


def _rejects(conn, table) -> dict[int, str]:
    return {r[0]: r[1] for r in conn.execute("SELECT line, reason FROM rejects WHERE table_name=?", (table,))}


def test_small_accommodations(small):
    acc = {r["name"]: dict(r) for r in small.execute("SELECT * FROM accommodations")}
    assert set(acc) == {"Clean Room", "Big Loft", "Open House", "Unrated", "Far Away"}
    assert acc["Clean Room"]["price"] == 131.0 and acc["Clean Room"]["minimum_nights"] == 1
    assert isinstance(acc["Clean Room"]["minimum_nights"], int) and acc["Clean Room"]["source_id"] == 0
    assert acc["Big Loft"]["price"] == 1131.0
    assert acc["Big Loft"]["house_rules"] == "No children under 10 & No parties"
    assert acc["Open House"]["house_rules"] == "" and acc["Open House"]["flags"] == "missing_house_rules"
    assert acc["Unrated"]["rating"] is None
    assert acc["Unrated"]["flags"] == "missing_house_rules,missing_rating"
    assert acc["Clean Room"]["flags"] == ""
    rules = {r[0] for r in small.execute("SELECT rule FROM accommodation_rules")}
    assert rules == {"No smoking", "No children under 10", "No parties"}
    rejects = _rejects(small, "accommodations")
    assert rejects[3] == "no name"
    assert rejects[4] == "no price; no minimum nights"  # overlapping reasons, one reject
    assert "not a whole number" in rejects[7]
    assert "wrong number of fields" in rejects[8]
    s = _stats(small)["accommodations"]
    assert (s["records"], s["rows"], s["rejected"], s["flagged"]) == (9, 5, 4, 2)
    raw = json.loads(small.execute("SELECT raw FROM rejects WHERE table_name='accommodations' AND line=3").fetchone()[0])
    assert raw["NAME"] == "" and raw["price"] == "50.0" and raw[""] == "2"


def test_small_driving(small):
    rows = {(r["origin"], r["destination"]): dict(r) for r in small.execute("SELECT * FROM driving")}
    ab = rows[("Alpha", "Beta")]
    assert ab["distance_km"] == 1144.0 and ab["duration_minutes"] == 655
    assert ab["self_driving_cost"] == 57 and ab["taxi_cost"] == 1144 and ab["flags"] == ""
    ag = rows[("Alpha", "Gamma")]
    assert ag["duration_minutes"] == 27 * 60 and ag["flags"] == "multi_day_drive"
    assert rows[("Beta", "Gamma")]["distance_km"] == 0.85
    rejects = _rejects(small, "driving")
    assert rejects == {4: "no route", 6: "bad distance 'far'"}
    s = _stats(small)["driving"]
    assert (s["records"], s["rows"], s["rejected"], s["flagged"]) == (6, 4, 2, 1)


def test_small_restaurants_and_attractions(small):
    rest = {r["name"]: dict(r) for r in small.execute("SELECT * FROM restaurants")}
    assert set(rest) == {"Alpha Diner", "Beta Grill"}
    assert rest["Alpha Diner"]["source_id"] == 0 and rest["Alpha Diner"]["average_cost"] == 46.0
    assert rest["Beta Grill"]["rating"] == 0.0
    cuisines = {r[0] for r in small.execute(
        "SELECT cuisine FROM restaurant_cuisines rc JOIN restaurants r ON r.id = rc.restaurant_id WHERE r.name='Beta Grill'")}
    assert cuisines == {"BBQ", "Tea"}
    assert _rejects(small, "restaurants") == {3: "no name", 4: "no city", 5: "bad average cost 'cheap'"}
    att = {r["name"]: dict(r) for r in small.execute("SELECT * FROM attractions")}
    assert set(att) == {"Alpha Museum", "Beta Park"}
    assert att["Alpha Museum"]["latitude"] == 40.5 and att["Alpha Museum"]["phone"] == "(555) 123"
    assert att["Beta Park"]["address"] is None
    assert _rejects(small, "attractions") == {2: "no city", 3: "no name"}


def test_small_flights_cities_meta(small):
    fl = {r["flight_number"]: dict(r) for r in small.execute("SELECT * FROM flights")}
    assert set(fl) == {"F1", "F2"}
    assert fl["F1"]["weekday"] == 2 and fl["F1"]["duration_minutes"] == 47 and fl["F1"]["price"] == 37.0
    assert fl["F1"]["distance_km"] == pytest.approx(170.6)  # 106 miles
    assert fl["F1"]["new_day"] == 0 and fl["F2"]["new_day"] == 1 and fl["F2"]["nonstop"] == 1
    rejects = _rejects(small, "flights")
    assert set(rejects) == {3, 4} and "bad departure time" in rejects[3] and rejects[4] == "no price"
    # the last city line has no newline and still counts; states come from stateSet.txt
    assert {r[0]: r[1] for r in small.execute("SELECT name, state FROM cities")} == {
        "Alpha": "Westland", "Beta": "Eastland", "Gamma": "Eastland"}
    assert {r[0] for r in small.execute("SELECT name FROM states")} == {"Westland", "Eastland", "Northland"}
    meta = schema.read_meta(small)
    assert meta["kind"] == "travelplanner" and meta["partial_flights"] == "1"
    assert meta["flights_file"] == "flights/my_flights_subset.csv"
    # a city only the data uses: its row stays, no state is invented
    assert json.loads(meta["unlisted_cities"]) == ["Zeta"]
    assert small.execute("SELECT count(*) FROM accommodations WHERE city='Zeta'").fetchone()[0] == 1
    for table, s in _stats(small).items():
        assert s["rows"] + s["rejected"] == s["records"], table


def test_parent_folder_and_progress(tmp_path):
    write_tp_folder(tmp_path / "tp" / "database")
    calls = []
    res = import_travelplanner(tmp_path / "tp", tmp_path / "p.sqlite", progress=lambda *a: calls.append(a))
    assert res.meta["source"] == str((tmp_path / "tp" / "database").resolve())
    steps = {c[0] for c in calls}
    assert "accommodations/clean_accommodations_2022.csv" in steps and "flights/my_flights_subset.csv" in steps
    last = {c[0]: c for c in calls}
    assert last["accommodations/clean_accommodations_2022.csv"][1:] == (9, 9)


def test_normalisers():
    assert parse_number("131.0", "price") == 131.0
    assert parse_number(" 1,144 ", "x") == 1144.0
    assert parse_number("", "x") is None
    assert parse_whole("1.0", "n") == 1 and parse_whole("30", "n") == 30


# ------------------------------------------------------------------------ error paths


def test_missing_folder(tmp_path):
    with pytest.raises(ImportFailure, match="does not exist"):
        import_travelplanner(tmp_path / "nope", tmp_path / "x.sqlite")
    assert not (tmp_path / "x.sqlite").exists()


@pytest.mark.parametrize(
    "rel", ["restaurants/clean_restaurant_2022.csv", "background/stateSet.txt", "googleDistanceMatrix/distance.csv"]
)
def test_missing_file(tmp_path, rel):
    folder = write_tp_folder(tmp_path / "database")
    (folder / rel).unlink()
    with pytest.raises(ImportFailure) as exc:
        import_travelplanner(folder, tmp_path / "x.sqlite")
    assert rel in exc.value.message and exc.value.hint.startswith("expected")


def test_missing_or_ambiguous_flights(tmp_path):
    folder = write_tp_folder(tmp_path / "database")
    (folder / "flights" / "other.csv").write_text(FLIGHTS)
    with pytest.raises(ImportFailure, match="several CSV files"):
        import_travelplanner(folder, tmp_path / "x.sqlite")
    for f in (folder / "flights").glob("*.csv"):
        f.unlink()
    with pytest.raises(ImportFailure, match=r"flights/\*\.csv") as exc:
        import_travelplanner(folder, tmp_path / "x.sqlite")
    assert "clean_Flights_2022.csv" in exc.value.hint


def test_official_flights_name_wins_and_is_not_partial_only_by_size(tmp_path):
    folder = write_tp_folder(tmp_path / "database", flights_name="clean_Flights_2022.csv")
    (folder / "flights" / "flights_reference_subset.csv").write_text(FLIGHTS)
    res = import_travelplanner(folder, tmp_path / "x.sqlite")
    assert res.meta["flights_file"] == "flights/clean_Flights_2022.csv"
    assert res.meta["partial_flights"] == "1"  # fewer than 1,000,000 records


def test_missing_column_and_failed_import_keeps_old_file(tmp_path):
    folder = write_tp_folder(tmp_path / "database")
    out = tmp_path / "x.sqlite"
    import_travelplanner(folder, out)
    before = out.read_bytes()
    (folder / "attractions/attractions.csv").write_text("Name,City\nA,Alpha\n")
    with pytest.raises(ImportFailure, match="Latitude"):
        import_travelplanner(folder, out)
    assert out.read_bytes() == before
    assert [p.name for p in tmp_path.iterdir() if p.name.endswith(".tmp")] == []


# -------------------------------------------------------------- the shared TravelPlanner data


@pytest.fixture(scope="module")
def shared_tp(shared, shared_tp_db):
    """(the shared folder, the database tests/conftest.py imported from it once per session)"""
    return shared / "travelplanner" / "database", schema.connect(shared_tp_db)


def _csv_records(path: Path) -> list[dict]:
    with open(path, newline="", encoding="utf-8-sig") as fh:
        return list(csv.DictReader(fh))


def test_shared_counts_match_csvs(shared_tp):
    folder, conn = shared_tp
    stats = _stats(conn)
    expected = {
        "accommodations": ("accommodations/clean_accommodations_2022.csv", 5047),
        "attractions": ("attractions/attractions.csv", 5302),
        "restaurants": ("restaurants/clean_restaurant_2022.csv", 9551),
        "flights": ("flights/flights_reference_subset.csv", 1516),
        "driving": ("googleDistanceMatrix/distance.csv", 17602),
    }
    for table, (rel, figure) in expected.items():
        n = len(_csv_records(folder / rel))
        assert n == figure, rel
        assert stats[table]["records"] == n, table
        assert stats[table]["rows"] + stats[table]["rejected"] == n, table
        assert conn.execute(f"SELECT count(*) FROM {table}").fetchone()[0] == stats[table]["rows"]
    city_lines = [line for line in (folder / "background/citySet_with_states.txt").read_text().splitlines() if line.strip()]
    assert stats["cities"]["rows"] == len(city_lines) == 312
    state_lines = [line for line in (folder / "background/stateSet.txt").read_text().splitlines() if line.strip()]
    assert stats["states"]["rows"] == len(state_lines) == 65
    meta = schema.read_meta(conn)
    assert meta["kind"] == "travelplanner" and meta["partial_flights"] == "1"
    assert Path(meta["source"]).is_absolute() and float(meta["import_seconds"]) < 30


def test_shared_rejects_and_flags(shared_tp):
    folder, conn = shared_tp
    acc = _csv_records(folder / "accommodations/clean_accommodations_2022.csv")

    def reasons_like(word):
        return conn.execute(
            "SELECT count(*) FROM rejects WHERE table_name='accommodations' AND reason LIKE ?", (f"%{word}%",)
        ).fetchone()[0]

    assert reasons_like("no name") == sum(1 for r in acc if not r["NAME"].strip()) == 8
    assert reasons_like("no price") == sum(1 for r in acc if not r["price"].strip()) == 15
    assert reasons_like("no minimum nights") == sum(1 for r in acc if not r["minimum nights"].strip()) == 17
    bad = [r for r in acc if not (r["NAME"].strip() and r["price"].strip() and r["minimum nights"].strip())]
    kept = [r for r in acc if r not in bad]
    assert _stats(conn)["accommodations"]["rejected"] == len(bad) == 40
    flags = dict(conn.execute("SELECT flags, count(*) FROM accommodations GROUP BY flags").fetchall())
    no_rules = sum(1 for r in kept if not r["house_rules"].strip())
    no_rating = sum(1 for r in kept if not r["review rate number"].strip())
    assert sum(v for k, v in flags.items() if "missing_house_rules" in k) == no_rules
    assert sum(v for k, v in flags.items() if "missing_rating" in k) == no_rating
    either = sum(1 for r in kept if not r["house_rules"].strip() or not r["review rate number"].strip())
    assert _stats(conn)["accommodations"]["flagged"] == either

    dist = _csv_records(folder / "googleDistanceMatrix/distance.csv")
    no_route = sum(1 for r in dist if not r["duration"].strip() or not r["distance"].strip())
    assert no_route == 1594
    assert conn.execute("SELECT count(*) FROM rejects WHERE table_name='driving' AND reason='no route'").fetchone()[0] == no_route
    multi = sum(1 for r in dist if "day" in r["duration"] and r["distance"].strip())
    assert _stats(conn)["driving"]["flagged"] == multi
    assert conn.execute("SELECT count(*) FROM driving WHERE flags='multi_day_drive'").fetchone()[0] == multi


def test_shared_values(shared_tp):
    folder, conn = shared_tp
    r = conn.execute("SELECT * FROM driving WHERE origin='Detroit' AND destination='Norfolk' LIMIT 1").fetchone()
    assert (r["distance_km"], r["duration_minutes"], r["self_driving_cost"], r["taxi_cost"]) == (1144.0, 655, 57, 1144)
    first = _csv_records(folder / "restaurants/clean_restaurant_2022.csv")[0]
    row = conn.execute("SELECT * FROM restaurants WHERE source_id = ?", (int(first[""]),)).fetchone()
    assert row["name"] == first["Name"] and row["average_cost"] == float(first["Average Cost"])
    links = {c[0] for c in conn.execute("SELECT cuisine FROM restaurant_cuisines WHERE restaurant_id=?", (row["id"],))}
    assert links == {c.strip() for c in first["Cuisines"].split(",")}
    assert conn.execute("SELECT count(*) FROM house_rules").fetchone()[0] == 5
    assert conn.execute("SELECT count(*) FROM room_types").fetchone()[0] == 3
    # every state of a city is a state of the list; no city was given an invented state
    assert conn.execute("SELECT count(*) FROM cities WHERE state NOT IN (SELECT name FROM states)").fetchone()[0] == 0
    unlisted = json.loads(schema.read_meta(conn)["unlisted_cities"])
    assert "Bellingham" in unlisted and conn.execute(
        "SELECT count(*) FROM cities WHERE name IN (%s)" % ",".join("?" * len(unlisted)), unlisted).fetchone()[0] == 0


@pytest.mark.parametrize("text, what, needle", [
    ("0", "maximum occupancy", "out of range"), ("1e308", "price", "out of range"),
    ("99999999999999999999", "index", "out of range"), ("60000", "distance", "out of range"),
    ("inf", "price", "bad price"),
])
def test_numbers_the_solver_cannot_use_are_rejected(text, what, needle):
    from tripsmt.planner.db.travelplanner import RejectedRecord

    with pytest.raises(RejectedRecord, match=needle):
        parse_number(text, what)


def test_an_import_never_writes_over_its_own_csv(tmp_path):
    folder = write_tp_folder(tmp_path / "database")
    csv_file = folder / "flights" / "my_flights_subset.csv"
    before = csv_file.read_bytes()
    from tripsmt.planner.errors import FileError

    with pytest.raises(FileError, match="is also an input"):
        import_travelplanner(folder, csv_file)
    assert csv_file.read_bytes() == before

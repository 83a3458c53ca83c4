"""tripsmt.planner.db.writer: derived columns, link tables, accounting and the bulk insert's rules."""

from __future__ import annotations

import sqlite3

import pytest

from tripsmt.planner.db.writer import Writer, drive_costs, minute_of_day, parse_duration_minutes, parse_km


def test_parsers():
    assert minute_of_day("8:05") == 485 and minute_of_day(" 23:59 ") == 1439
    with pytest.raises(ValueError):
        minute_of_day("25:00")
    assert parse_duration_minutes("1 day 3 hours") == 27 * 60
    assert parse_duration_minutes("6hr45min") == 405
    assert parse_km("1,144 km") == 1144.0 and parse_km("850 m") == 0.85
    assert drive_costs(1000.0) == (50, 1000)


def build(path):
    with Writer(path, kind="fixture", source="test") as w:
        w.states(["S", "S"])  # duplicates are ignored
        w.cities([{"name": "A", "state": "S"}, {"name": "B", "state": "S", "latitude": 1.0}])
        w.flights([
            {"flight_number": "F1", "origin": "A", "destination": "B", "date": "2022-03-07",
             "dep_time": "23:30", "arr_time": "01:10", "price": 99, "duration": "1 hours 40 minutes"},
            {"flight_number": "W1", "origin": "B", "destination": "A", "weekday": 4,
             "dep_time": "9:00", "arr_time": "10:00", "price": 50, "airline": "X"},
        ])
        w.driving([{"origin": "A", "destination": "B", "duration": "2 hours 5 mins", "distance_km": 200.0}])
        w.restaurants([{"name": "R", "city": "B", "cuisines": "Tea, Cafe, Tea", "average_cost": 10, "rating": 4.0}])
        w.accommodations([{"name": "H", "city": "B", "room_type": "Private room", "price": 80, "minimum_nights": 1,
                           "maximum_occupancy": 2, "rating": 4.0, "house_rules": "No pets & No parties"}])
        w.finish()
    conn = sqlite3.connect(path)
    conn.row_factory = sqlite3.Row
    return conn


def test_derived_columns_and_links(tmp_path):
    conn = build(tmp_path / "w.sqlite")
    assert conn.execute("SELECT count(*) FROM states").fetchone()[0] == 1
    a = conn.execute("SELECT * FROM cities WHERE name='A'").fetchone()
    assert a["latitude"] is None  # a column a row lacks gets its default
    f1, w1 = conn.execute("SELECT * FROM flights ORDER BY flight_number").fetchall()
    assert (f1["dep_minute"], f1["arr_minute"], f1["weekday"], f1["duration_minutes"]) == (1410, 70, 0, 100)
    assert w1["date"] is None and w1["weekday"] == 4 and w1["airline"] == "X"
    d = conn.execute("SELECT * FROM driving").fetchone()
    assert (d["duration_minutes"], d["self_driving_cost"], d["taxi_cost"], d["flags"]) == (125, 10, 200, "")
    cuisines = [r[0] for r in conn.execute("SELECT cuisine FROM restaurant_cuisines ORDER BY cuisine")]
    assert cuisines == ["Cafe", "Tea"]
    rules = sorted(r[0] for r in conn.execute("SELECT rule FROM accommodation_rules"))
    assert rules == ["No parties", "No pets"]


def test_unknown_column_is_an_error_not_dropped(tmp_path):
    with Writer(tmp_path / "bad.sqlite", kind="fixture", source="test") as w:
        w.states(["S"])
        with pytest.raises(ValueError, match="cities has no column"):
            w.cities([{"name": "A", "state": "S", "population": 5}])


def test_flight_needs_date_or_weekday(tmp_path):
    with Writer(tmp_path / "bad.sqlite", kind="fixture", source="test") as w:
        with pytest.raises(ValueError, match="date or a weekday"):
            w.flights([{"flight_number": "F", "origin": "A", "destination": "B", "dep_time": "1:00",
                        "arr_time": "2:00", "price": 1}])


def test_many_rows_with_changing_keys(tmp_path):
    # rows are grouped by their keys; long runs are split into chunks
    rows = [{"name": f"C{i}", "state": "S"} if i % 3 else {"name": f"C{i}", "state": "S", "latitude": float(i)}
            for i in range(12001)]
    with Writer(tmp_path / "many.sqlite", kind="fixture", source="test") as w:
        w.states(["S"])
        w.cities(rows)
        w.finish()
    conn = sqlite3.connect(tmp_path / "many.sqlite")
    assert conn.execute("SELECT count(*), count(latitude) FROM cities").fetchone() == (12001, 4001)


def test_rows_stand_without_finish(tmp_path):
    with Writer(tmp_path / "plain.sqlite", kind="fixture", source="test") as w:
        w.states(["S"])
        w.cities([{"name": "A", "state": "S"}])
    assert sqlite3.connect(tmp_path / "plain.sqlite").execute("SELECT name FROM cities").fetchall() == [("A",)]

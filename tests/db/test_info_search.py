"""``tripsmt.planner.db.info``: the info summary and the human look-ups, on the tiny fixture database."""

from __future__ import annotations

import pytest

from tripsmt.planner.db import info, schema
from tripsmt.planner.db.travelplanner import import_travelplanner
from tripsmt.planner.db.writer import Writer
from tripsmt.planner.errors import SpecError
from tests.db.test_travelplanner_import import write_tp_folder


@pytest.fixture(scope="module")
def conn(tiny_db):
    return schema.connect(tiny_db)


@pytest.fixture(scope="module")
def weekly(tmp_path_factory):
    path = tmp_path_factory.mktemp("weekly") / "weekly.sqlite"
    with Writer(path, kind="fixture", source="test") as w:
        w.states(["Land"])
        w.cities([{"name": "Paris", "state": "Land"}, {"name": "London", "state": "Land"}])
        w.flights(
            [
                {"flight_number": f"W{wd}", "origin": "Paris", "destination": "London", "weekday": wd,
                 "dep_time": "08:00", "arr_time": "09:00", "price": 100 + wd}
                for wd in range(7)
            ]
        )
        w.finish()
    return schema.connect(path)


def test_database_info_shape(conn):
    data = info.database_info(conn)
    assert set(data) == {"tables", "meta"}
    assert list(data["tables"]) == list(schema.MAIN_TABLES)
    for table in ("cities", "states", "flights", "driving", "restaurants", "attractions", "accommodations"):
        assert set(data["tables"][table]) == {"rows", "rejected", "records", "flagged"}
    assert data["tables"]["driving"] == {"rows": 5, "rejected": 0, "records": 5, "flagged": 1}
    assert data["meta"]["kind"] == "fixture"


def test_cities(conn):
    assert [r["name"] for r in info.search_cities(conn, state="Eastland").rows] == ["Beta", "Delta", "Gamma"]
    assert [r["name"] for r in info.search_cities(conn, state="eastland", name="ET").rows] == ["Beta"]
    res = info.search_cities(conn, limit=2)
    assert len(res.rows) == 2 and res.total == 4 and res.truncated
    with pytest.raises(SpecError, match="unknown state") as exc:
        info.search_cities(conn, state="Eastlnd")
    assert "Eastland" in exc.value.hint


def test_flights_dated(conn):
    res = info.search_flights(conn, origin="Alpha", destination="Beta", date="2022-03-01")
    assert [r["flight_number"] for r in res.rows] == ["F001", "F002"]  # by departure
    assert res.rows[0]["weekday_name"] == "Tuesday"
    assert info.search_flights(conn, origin="Alpha", destination="Beta", date="2022-03-02").rows == []
    assert info.search_flights(conn, origin="alpha", destination="BETA").total == 2
    with pytest.raises(SpecError, match="not a date"):
        info.search_flights(conn, origin="Alpha", destination="Beta", date="1 March")


def test_flights_weekly(weekly):
    res = info.search_flights(weekly, origin="Paris", destination="London", date="2023-12-24")  # a Sunday
    assert [(r["flight_number"], r["price"]) for r in res.rows] == [("W6", 106)]
    assert info.search_flights(weekly, origin="Paris", destination="London", limit=0).total == 7


def test_unknown_city_has_close_match(conn):
    with pytest.raises(SpecError, match="unknown city 'Alpah'") as exc:
        info.search_restaurants(conn, city="Alpah")
    assert "Alpha" in exc.value.hint
    with pytest.raises(SpecError) as exc:
        info.search_driving(conn, origin="Xyzzy", destination="Beta")
    assert "tripsmt db search cities" in exc.value.hint


def test_driving(conn):
    (row,) = info.search_driving(conn, origin="Beta", destination="Gamma").rows
    assert (row["self_driving_cost"], row["taxi_cost"], row["duration_minutes"]) == (5, 100, 65)
    (row,) = info.search_driving(conn, origin="Gamma", destination="Alpha").rows
    assert row["flags"] == "multi_day_drive"


def test_restaurants_and_attractions(conn):
    res = info.search_restaurants(conn, city="Beta")
    assert [r["average_cost"] for r in res.rows] == [10, 15, 20, 25, 30, 40]
    assert [r["name"] for r in info.search_restaurants(conn, city="Beta", cuisine="pizza").rows] == ["Beta Diner 2"]
    with pytest.raises(SpecError, match="unknown cuisine") as exc:
        info.search_restaurants(conn, city="Beta", cuisine="Mexcan")
    assert "Mexican" in exc.value.hint
    assert info.search_attractions(conn, city="Gamma").total == 4
    with pytest.raises(SpecError, match="no attraction categories"):
        info.search_attractions(conn, city="Gamma", category="Museum")


def test_accommodations(conn):
    names = lambda **kw: [r["name"] for r in info.search_accommodations(conn, city="Beta", **kw).rows]  # noqa: E731
    assert names() == ["Beta Bunk", "Beta Room", "Beta Loft"]
    assert names(allows="pets") == ["Beta Bunk", "Beta Loft"]
    assert names(allows="No smoking") == ["Beta Bunk", "Beta Room"]
    assert names(room_type="private") == ["Beta Room"]
    assert names(room_type="entire room") == ["Beta Loft"]
    assert names(room_type="not shared room") == ["Beta Room", "Beta Loft"]
    assert names(max_price=50) == ["Beta Bunk", "Beta Room"]
    with pytest.raises(SpecError, match="unknown house rule") as exc:
        names(allows="dogs")
    assert "pets" in exc.value.hint
    with pytest.raises(SpecError, match="unknown room type"):
        names(room_type="castle")


def test_rejects(tmp_path, conn):
    assert info.search_rejects(conn).rows == []
    folder = write_tp_folder(tmp_path / "database")
    import_travelplanner(folder, tmp_path / "t.sqlite")
    tp = schema.connect(tmp_path / "t.sqlite")
    res = info.search_rejects(tp, table="driving")
    assert [r["reason"] for r in res.rows] == ["no route", "bad distance 'far'"]
    assert res.rows[0]["raw"]["origin"] == "Gamma"  # the raw record, decoded
    assert info.search_rejects(tp, limit=0).total == sum(r["count"] for r in info.reject_reasons(tp))
    with pytest.raises(SpecError, match="unknown table"):
        info.search_rejects(tp, table="flight")
    # a city only the data uses is searchable
    assert [r["name"] for r in info.search_accommodations(tp, city="Zeta").rows] == ["Far Away"]

import sqlite3

import pytest

from tripsmt.planner.db import schema
from tripsmt.planner.errors import DatabaseError


def test_tiny_db_opens_and_accounts(tiny_db):
    conn = schema.connect(tiny_db)
    meta = schema.read_meta(conn)
    assert meta["schema_version"] == str(schema.SCHEMA_VERSION)
    assert meta["kind"] == "fixture"
    stats = {r["table_name"]: dict(r) for r in conn.execute("SELECT * FROM import_stats")}
    assert stats["driving"]["rows"] == 5 and stats["driving"]["flagged"] == 1
    assert conn.execute("SELECT weekday FROM flights WHERE flight_number='F001'").fetchone()[0] == 1  # a Tuesday
    rules = {r[0] for r in conn.execute("SELECT rule FROM accommodation_rules")}
    assert rules == {"No smoking", "No parties", "No pets", "No visitors"}


def test_missing_file(tmp_path):
    with pytest.raises(DatabaseError, match="does not exist") as exc:
        schema.connect(tmp_path / "nope.sqlite")
    assert "tripsmt db import" in exc.value.hint


def test_not_sqlite(tmp_path):
    bad = tmp_path / "bad.sqlite"
    bad.write_text("hello")
    with pytest.raises(DatabaseError, match="not a SQLite database"):
        schema.connect(bad)


def test_truncated_file(tiny_db, tmp_path):
    bad = tmp_path / "cut.sqlite"
    bad.write_bytes(tiny_db.read_bytes()[:5000])
    with pytest.raises(DatabaseError, match="corrupt|integrity"):
        schema.connect(bad)


def test_wrong_version(tiny_db, tmp_path):
    other = tmp_path / "v0.sqlite"
    other.write_bytes(tiny_db.read_bytes())
    conn = sqlite3.connect(other)
    conn.execute("UPDATE meta SET value='0' WHERE key='schema_version'")
    conn.commit()
    conn.close()
    with pytest.raises(DatabaseError, match="schema version"):
        schema.connect(other)


@pytest.mark.parametrize("sql, needle", [
    ("UPDATE flights SET price = 'free'", "flights row 1 has price = 'free', not a price"),
    ("UPDATE accommodations SET maximum_occupancy = 0", "has maximum_occupancy = 0, not a number of people"),
    ("UPDATE accommodations SET price = 1e308", "has price = 1e+308"),
    ("UPDATE driving SET distance_km = -1", "has distance_km = -1"),
    ("INSERT OR REPLACE INTO meta VALUES ('unlisted_cities', '{oops')", "meta 'unlisted_cities' is not valid JSON"),
    ("ALTER TABLE cities RENAME TO c2; CREATE TABLE cities (name INTEGER PRIMARY KEY, state TEXT, latitude REAL, "
     "longitude REAL)", "cities.name is of type INTEGER, not TEXT"),
])
def test_a_database_tripsmt_cannot_use_is_refused_at_open(tiny_db, tmp_path, sql, needle):
    bad = tmp_path / "bad.sqlite"
    bad.write_bytes(tiny_db.read_bytes())
    conn = sqlite3.connect(bad)
    conn.executescript(sql)
    conn.commit()
    conn.close()
    with pytest.raises(DatabaseError, match="not a database tripsmt can use") as err:
        schema.connect(bad)
    assert needle in err.value.message


def test_a_fifo_is_no_database(tmp_path):
    import os

    os.mkfifo(tmp_path / "db.sqlite")
    with pytest.raises(DatabaseError, match="is a FIFO"):
        schema.connect(tmp_path / "db.sqlite")

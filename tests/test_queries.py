from tripsmt.planner.db.queries import TravelDB


def test_flights_by_date_and_cheapest_first(tiny_db):
    db = TravelDB(tiny_db)
    fl = db.flights("Alpha", "Beta", "2022-03-01")
    assert [f.flight_number for f in fl] == ["F002", "F001"]
    assert fl[0].arr_minute == 20 * 60 + 30
    assert db.flights("Alpha", "Beta", "2022-03-02") == ()


def test_drive_skips_multi_day(tiny_db):
    db = TravelDB(tiny_db)
    assert db.drive("Beta", "Gamma").self_driving_cost == 5
    assert db.drive("Beta", "Gamma").taxi_cost == 100
    assert db.drive("Gamma", "Alpha") is None
    assert TravelDB(tiny_db, usable_only=False).drive("Gamma", "Alpha").flags == "multi_day_drive"


def test_places(tiny_db):
    db = TravelDB(tiny_db)
    assert db.cities_in_state("Eastland") == ["Beta", "Delta", "Gamma"]
    rs = db.restaurants("Beta")
    assert len(rs) == 6 and rs[0].average_cost == 10 and "American" in rs[0].cuisines
    acc = db.accommodations("Beta")
    assert [a.name for a in acc] == ["Beta Bunk", "Beta Room", "Beta Loft"]
    assert acc[1].rules == frozenset({"No parties", "No pets"})
    assert len(db.attractions("Gamma")) == 4


def test_unambiguous_names():
    from tripsmt.planner.db.queries import unambiguous

    rows = [{"name": "Subway Express"}, {"name": "Subway"}, {"name": "Cafe"}, {"name": "Cafe"}, {"name": "Pier"}]
    assert [r["name"] for r in unambiguous(rows)] == ["Subway Express", "Cafe", "Pier"]

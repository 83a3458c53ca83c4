"""The repair loop's information tools (tripsmt.planner.repair.tools) and their call parser."""

from __future__ import annotations

from pathlib import Path

import pytest

from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.db.writer import Writer
from tripsmt.planner.repair.tools import INFO_TOOLS, call_info_tool, describe_tools, docs_markdown, tools_for_kind


@pytest.fixture(scope="module")
def db(tiny_db):
    return TravelDB(tiny_db)


@pytest.fixture(scope="module")
def xdb(tmp_path_factory):
    return TravelDB(build_xmas_db(tmp_path_factory.mktemp("xmas_tools") / "xmas.sqlite"))


def ok(db, text):
    r = call_info_tool(db, text)
    assert r.ok, r.text
    return r


def err(db, text):
    r = call_info_tool(db, text)
    assert not r.ok and r.text.startswith("Error: "), r.text
    return r


# --------------------------------------------------------------------------- TravelPlanner tools
def test_flight_check(db):
    r = ok(db, "FlightCheck[Alpha, Beta, 2022-03-01]")
    assert r.data["count"] == 2 and r.data["cheapest"] == 60
    assert [f["flight_number"] for f in r.data["flights"]] == ["F002", "F001"]
    assert "2 flights" in r.text and "$60" in r.text and "F002" in r.text
    r = ok(db, "FlightCheck[Alpha, Beta, 2022-03-02]")
    assert r.data["count"] == 0 and r.data["cheapest"] is None and r.text.startswith("No flight from Alpha to Beta")
    r = err(db, "FlightCheck[Alpah, Beta, 2022-03-01]")
    assert "unknown city 'Alpah'" in r.text and "Did you mean 'Alpha'?" in r.text
    assert "YYYY-MM-DD" in err(db, "FlightCheck[Alpha, Beta, March 1st]").text


def test_flight_search_by_date(db):
    r = ok(db, "FlightSearch[Alpha, 2022-03-01]")
    assert r.data["destinations"] == [{"city": "Beta", "count": 2, "cheapest": 60}]
    assert "reach 1 city: Beta (2 flights, from $60)" in r.text
    assert ok(db, "FlightSearch[Gamma, 2022-03-01]").data["destinations"] == []


def test_flight_search_by_route_weekly(xdb):
    r = ok(xdb, "FlightSearch[Paris, London]")
    flights = r.data["flights"]
    assert [f["airline"] for f in flights] == ["Air France", "British Airways"]
    assert flights[0]["flight_numbers"] == ["AF1"]
    assert flights[0]["prices"]["Mon"] == 120 and flights[0]["prices"]["Sun"] == 180
    assert flights[0]["nonstop"] is True
    assert "Air France 08:00-09:10, non-stop (AF1): Mon $120" in r.text
    r = ok(xdb, "FlightSearch[London, Dubai]")
    assert "(+1 day)" in r.text and "with stops" in r.text
    assert ok(xdb, "FlightSearch[Paris, Dubai]").text == "No flight from Paris to Dubai."


def test_driving_check(db):
    r = ok(db, "DrivingCheck[Alpha, Beta]")
    assert r.data["feasible"] and r.data["distance_km"] == 900 and r.data["taxi_cost"] == 900
    assert "feasible: 900 km, 9 hours 10 mins" in r.text and "$45 per car" in r.text
    r = ok(db, "DrivingCheck[Gamma, Alpha]")
    assert not r.data["feasible"] and r.data["reason"] == "multi_day_drive" and "1 day 2 hours" in r.text
    r = ok(db, "DrivingCheck[Alpha, Delta]")
    assert not r.data["feasible"] and "no driving route" in r.text


def test_driving_search(db):
    r = ok(db, "DrivingSearch[Beta]")
    assert [d["city"] for d in r.data["destinations"]] == ["Gamma", "Alpha"]  # nearest first
    assert r.data["destinations"][0]["self_driving_cost"] == 5
    assert "Gamma (100 km" in r.text
    assert ok(db, "DrivingSearch[Delta]").text == "No city can be driven to from Delta."
    assert ok(db, "DrivingSearch[Gamma]").data["destinations"] == [
        {"city": "Beta", "distance_km": 100.0, "duration": "1 hour 5 mins", "self_driving_cost": 5, "taxi_cost": 100}
    ]  # the multi-day drive to Alpha is left out


def test_accommodation_search(db):
    r = ok(db, "AccommodationSearch[Beta]")
    d = r.data
    assert d["count"] == 3 and d["price"] == [20, 200] and d["minimum_nights"] == [1, 5]
    assert d["room_types"]["Private room"] == {"count": 1, "min_price": 50, "max_price": 50}
    assert d["house_rules"] == {"No parties": 1, "No pets": 1, "No smoking": 1}
    assert d["allowed"]["parties"] == 2 and d["allowed"]["visitors"] == 3
    assert "Shared room (1, $20)" in r.text and "parties 2/3" in r.text
    assert ok(db, "AccommodationSearch[Delta]").data["count"] == 0


def test_type_search(db):
    r = ok(db, "TypeSearch[entire room]")
    assert [c["city"] for c in r.data["cities"]] == ["Beta", "Gamma"] and r.data["admits"] == ["Entire home/apt"]
    r = ok(db, "TypeSearch[not shared room, Eastland]")
    assert r.data["cities"] == [{"city": "Beta", "count": 2, "cheapest": 50}, {"city": "Gamma", "count": 1, "cheapest": 120}]
    assert "in Eastland" in r.text
    assert [c["city"] for c in ok(db, "TypeSearch[Private room, Westland]").data["cities"]] == ["Alpha"]
    assert ok(db, "TypeSearch[shared room, Westland]").data["cities"] == []
    assert "Did you mean 'Eastland'?" in err(db, "TypeSearch[private room, Eastlnd]").text
    assert "unknown room type" in err(db, "TypeSearch[castle]").text


# --------------------------------------------------------------------------- UnsatChristmas tools
def test_airline_search(xdb):
    r = ok(xdb, "AirlineSearch[Emirates]")
    assert [(g["origin"], g["destination"]) for g in r.data["routes"]] == [("Dubai", "Paris"), ("London", "Dubai")]
    assert r.data["routes"][1]["min_price"] == 500 and r.data["routes"][1]["max_price"] == 560
    r = ok(xdb, "AirlineSearch[London, Dubai]")
    names = {g["airline"]: g for g in r.data["airlines"]}
    assert set(names) == {"Emirates", "Turkish Airlines"}
    assert names["Emirates"]["nonstop"] and not names["Turkish Airlines"]["nonstop"]
    assert names["Turkish Airlines"]["prices"]["Mon"] == [300, 300]
    assert "Turkish Airlines (1 flight, with stops; Mon $300" in r.text
    assert "Did you mean 'Emirates'?" in err(xdb, "AirlineSearch[Emirate]").text
    assert "AirlineSearch[Paris, Destination City]" in err(xdb, "AirlineSearch[Paris]").text


def test_attraction_and_category_search(xdb, db):
    r = ok(xdb, "AttractionSearch[Paris]")
    assert r.data["categories"] == {"Art museum": 1, "Garden": 1, "Park": 1}
    assert ok(db, "AttractionSearch[Beta]").text == "Beta has 4 attractions (no category information)."
    r = ok(xdb, "CategorySearch[Park]")
    assert r.data["cities"] == [{"city": "London", "count": 1}, {"city": "Paris", "count": 1}]
    r = ok(xdb, "CategorySearch[museum]")  # a partial name matches every category containing it
    assert r.data["matched"] == ["Art museum", "History museum"] and len(r.data["cities"]) == 2
    assert "Did you mean 'Garden'?" in err(xdb, "CategorySearch[Gardn]").text


# --------------------------------------------------------------------------- parser and registry
@pytest.mark.parametrize("text", [
    "FlightCheck[Alpha, Beta, 2022-03-01]",
    "FlightCheck(Alpha, Beta, 2022-03-01)",
    "  flightcheck['Alpha', \"Beta\", 2022-03-01]. ",
    "Action 2: FlightCheck[ Alpha ,Beta, 2022-03-01 ]",
    "FlightCheck[alpha, beta, 2022-03-01]\nAnalyze[next I will look at drives]",
])
def test_parser_accepts_what_llms_write(db, text):
    r = ok(db, text)
    assert r.tool == "FlightCheck" and r.data["count"] == 2


@pytest.mark.parametrize("text, expected", [
    ("FlightChek[Alpha, Beta, 2022-03-01]", "Did you mean 'FlightCheck'?"),
    ("Suggest[raise budget to 5000]", "unknown tool 'Suggest'"),
    ("FlightCheck[Alpha, Beta]", "takes 3 argument(s)"),
    ("DrivingSearch[]", "takes 1 argument(s)"),
    ("TypeSearch[a, b, c]", "takes 1 to 2 argument(s)"),
    ("what flights are there?", "cannot read"),
    ("", "cannot read"),
    ("FlightSearch[Alpha, Zeta]", "unknown city 'Zeta'"),
])
def test_parser_errors_are_texts(db, text, expected):
    assert expected in err(db, text).text


def test_parser_never_raises(db):
    for junk in ["[", "]]", "A[[b]]", "FlightCheck[,,,]", "FlightCheck[Alpha, Beta, 2022-13-45]", "X(" * 50,
                 "TypeSearch[" + "x" * 5000 + "]", None, 42]:
        r = call_info_tool(db, junk)
        assert isinstance(r.text, str)


def test_registry_and_kinds():
    assert set(INFO_TOOLS) == {"FlightCheck", "FlightSearch", "DrivingCheck", "DrivingSearch", "AccommodationSearch",
                               "TypeSearch", "AirlineSearch", "AttractionSearch", "CategorySearch"}
    assert [t.name for t in tools_for_kind("travelplanner")] == [
        "FlightCheck", "FlightSearch", "DrivingCheck", "DrivingSearch", "AccommodationSearch", "TypeSearch"]
    assert [t.name for t in tools_for_kind("unsatchristmas")] == [
        "FlightSearch", "AirlineSearch", "AttractionSearch", "CategorySearch"]
    assert [t.name for t in tools_for_kind("demo")] == [t.name for t in tools_for_kind("travelplanner")]
    for t in INFO_TOOLS.values():
        assert t.description and t.params and t.example.startswith(t.name + "[")
    text = describe_tools(tools_for_kind("travelplanner"))
    assert text.startswith("(1) FlightCheck[Departure City, Destination City, Date]: ") and "(6) TypeSearch" in text


def test_tools_are_callable_from_code(db):
    r = INFO_TOOLS["DrivingCheck"](db, "Alpha", "Beta")
    assert r.ok and r.data["distance_km"] == 900
    assert not INFO_TOOLS["DrivingCheck"](db, "Alpha").ok


def test_docs_tools_md_is_current():
    path = Path(__file__).resolve().parents[2] / "docs" / "tools.md"
    assert path.read_text() == docs_markdown(), (
        "docs/tools.md is stale; regenerate it: .venv/bin/python -c \"import tripsmt.planner.repair.tools as t; "
        "open('docs/tools.md','w').write(t.docs_markdown())\""
    )


# UnsatChristmas-shaped: weekly flights with airlines, non-stop and next-day arrivals, attractions
# with categories, flat-priced restaurants and lodging
def build_xmas_db(path: Path) -> Path:
    with Writer(path, kind="unsatchristmas", source="tests/repair/test_tools.py") as w:
        w.states(["France", "United Kingdom", "United Arab Emirates"])
        w.cities([
            {"name": "Paris", "state": "France"},
            {"name": "London", "state": "United Kingdom"},
            {"name": "Dubai", "state": "United Arab Emirates"},
        ])
        base = [
            ("AF1", "Paris", "London", "Air France", "08:00", "09:10", 1, 0, 120),
            ("BA2", "Paris", "London", "British Airways", "14:00", "15:10", 1, 0, 100),
            ("TK3", "London", "Dubai", "Turkish Airlines", "06:00", "18:00", 0, 0, 300),
            ("EK4", "London", "Dubai", "Emirates", "20:35", "06:50", 1, 1, 500),
            ("EK5", "Dubai", "Paris", "Emirates", "09:00", "14:00", 1, 0, 450),
        ]
        w.flights([
            {"flight_number": n, "origin": o, "destination": d, "airline": a, "dep_time": dep, "arr_time": arr,
             "nonstop": ns, "new_day": nd, "weekday": wd, "price": p + 10 * wd}
            for n, o, d, a, dep, arr, ns, nd, p in base
            for wd in range(7)
        ])
        w.restaurants([{"name": f"{c} Restaurant", "city": c, "cuisines": "", "average_cost": 30, "rating": None}
                       for c in ("Paris", "London", "Dubai")])
        w.attractions([
            {"name": "Louvre", "city": "Paris", "category": "Art museum"},
            {"name": "Tuileries", "city": "Paris", "category": "Park, Garden"},
            {"name": "British Museum", "city": "London", "category": "History museum"},
            {"name": "Hyde Park", "city": "London", "category": "Park"},
            {"name": "Dubai Mall", "city": "Dubai", "category": "Shopping mall"},
        ])
        w.accommodations([
            {"name": f"{c} Lodging", "city": c, "room_type": "Private room", "price": 100, "minimum_nights": 1,
             "maximum_occupancy": 1, "rating": None, "house_rules": ""}
            for c in ("Paris", "London", "Dubai")
        ])
        w.finish(created_at="2023-12-01T00:00:00+00:00")
    return path

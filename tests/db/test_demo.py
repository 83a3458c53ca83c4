"""The bundled demo database: deterministic, complete, and able to serve the example trips."""

from __future__ import annotations

import datetime as dt
import math
import re
import sqlite3
from pathlib import Path

import pytest

from tripsmt.planner.db import demo, schema
from tripsmt.planner.db.writer import parse_duration_minutes
from tripsmt.planner.errors import ImportFailure
from tripsmt.planner.paths import DEMO_DB_NAME, resource_dir
from tripsmt.planner.spec import HOUSE_RULES, ROOM_TYPE_ADMITS, TripSpec

#: sha256 of the canonical dump (every table's rows by primary key, as JSON lines) of the demo
#: generated from data/demo_config.toml. Changing the generator or its config changes it: rebuild
#: with `tripsmt db build-demo --out data/demo.sqlite` and record the value the failure prints.
DEMO_CANONICAL_SHA256 = "62bdbbcd27d15a11cfd92de23f0a3382dcd0e567ff05d98d3b61047e8525c705"

CUISINES = ("Chinese", "American", "Italian", "Mexican", "Indian", "Mediterranean", "French", "Tea", "BBQ",
            "Seafood", "Cafe", "Desserts", "Pizza", "Fast Food", "Bakery")
ROOM_TYPES = ("Entire home/apt", "Private room", "Shared room")
RULES = ("No parties", "No smoking", "No children under 10", "No pets", "No visitors")
EXAMPLES = resource_dir("examples")


@pytest.fixture(scope="module")
def generated(tmp_path_factory) -> demo.DemoSummary:
    return demo.generate(tmp_path_factory.mktemp("demo") / "demo.sqlite")


@pytest.fixture(scope="module")
def conn(generated) -> sqlite3.Connection:
    return schema.connect(generated.path)


@pytest.fixture(scope="module")
def cfg() -> dict:
    return demo.load_config()


# ------------------------------------------------------------ determinism
def test_regenerates_byte_for_byte(generated, tmp_path):
    again = demo.generate(tmp_path / "again.sqlite")
    assert again.path.read_bytes() == generated.path.read_bytes()
    assert again.canonical_sha256 == generated.canonical_sha256
    assert generated.canonical_sha256 == DEMO_CANONICAL_SHA256, (
        f"the demo's content changed; if intended, rebuild data/demo.sqlite and set "
        f"DEMO_CANONICAL_SHA256 = {generated.canonical_sha256!r}"
    )


def test_committed_demo_is_the_generators_output(generated):
    committed = resource_dir("data") / DEMO_DB_NAME
    assert committed.is_file(), "data/demo.sqlite is missing: run `tripsmt db build-demo`"
    assert demo.canonical_hash(committed) == generated.canonical_sha256, (
        "data/demo.sqlite has drifted from the generator: run `tripsmt db build-demo --out data/demo.sqlite`"
    )
    assert committed.stat().st_size < 3_000_000


def test_fast(generated):
    assert generated.seconds < 10


def test_other_seed_differs_and_is_recorded(tmp_path, generated):
    other = demo.generate(tmp_path / "seed7.sqlite", seed=7)
    assert other.canonical_sha256 != generated.canonical_sha256
    meta = schema.read_meta(schema.connect(other.path))
    assert meta["source"] == "tripsmt demo generator v1 (seed 7)"


def test_failed_generation_leaves_no_file(tmp_path, cfg):
    bad = dict(cfg, cities=cfg["cities"] + [dict(cfg["cities"][0])])  # a duplicate city
    with pytest.raises(Exception, match="duplicate city"):
        demo.generate(tmp_path / "bad.sqlite", config=bad)
    assert list(tmp_path.iterdir()) == []


def test_canonical_hash_ignores_physical_layout(generated, tmp_path):
    """The same rows inserted in another order (another page layout) hash the same."""
    copy = tmp_path / "copy.sqlite"
    src = sqlite3.connect(generated.path)
    dst = schema.create(copy)
    for table in demo.CANONICAL_TABLES:
        rows = src.execute(f"SELECT * FROM {table}").fetchall()
        if rows:
            marks = ", ".join("?" * len(rows[0]))
            dst.executemany(f"INSERT OR REPLACE INTO {table} VALUES ({marks})", reversed(rows))
    dst.commit()
    dst.close()
    assert copy.read_bytes() != generated.path.read_bytes()
    assert demo.canonical_hash(copy) == generated.canonical_sha256


# ------------------------------------------------------------------ meta
def test_meta(conn):
    meta = schema.read_meta(conn)
    assert meta["kind"] == "demo"
    assert meta["source"] == "tripsmt demo generator v1 (seed 20260101)"
    assert meta["created_at"] == "2026-01-01T00:00:00+00:00"
    assert meta["partial_flights"] == "0"
    assert meta["schema_version"] == str(schema.SCHEMA_VERSION)
    assert conn.execute("SELECT count(*) FROM rejects").fetchone()[0] == 0


# ---------------------------------------------------------------- cities
def test_cities_and_states(conn):
    cities = conn.execute("SELECT name, state, latitude, longitude FROM cities").fetchall()
    assert len(cities) >= 40
    states = {r[0] for r in conn.execute("SELECT name FROM states")}
    assert len(states) >= 8
    assert {c["state"] for c in cities} == states
    for c in cities:  # the contiguous United States
        assert 24 <= c["latitude"] <= 50 and -125 <= c["longitude"] <= -66, c["name"]
    assert conn.execute("SELECT state FROM cities WHERE name='Denver'").fetchone()[0] == "Colorado"
    for state in states:
        assert conn.execute("SELECT count(*) FROM cities WHERE state=?", (state,)).fetchone()[0] >= 3


def test_every_city_has_places(conn):
    for (city,) in conn.execute("SELECT name FROM cities"):
        counts = [
            conn.execute(f"SELECT count(*) FROM {t} WHERE city=?", (city,)).fetchone()[0]
            for t in ("restaurants", "attractions", "accommodations")
        ]
        assert 15 <= counts[0] <= 25 and 8 <= counts[1] <= 15 and 8 <= counts[2] <= 15, (city, counts)
        cuisines = {r[0] for r in conn.execute(
            "SELECT DISTINCT cuisine FROM restaurant_cuisines JOIN restaurants ON id=restaurant_id WHERE city=?",
            (city,))}
        assert cuisines == set(CUISINES), city
        types = {r[0] for r in conn.execute("SELECT DISTINCT room_type FROM accommodations WHERE city=?", (city,))}
        assert types == set(ROOM_TYPES), city
        # a listing with no house rules and one-night stays of each room type
        assert conn.execute(
            "SELECT count(*) FROM accommodations WHERE city=? AND house_rules=''", (city,)).fetchone()[0] >= 1
        assert conn.execute(
            "SELECT count(DISTINCT room_type) FROM accommodations WHERE city=? AND minimum_nights=1",
            (city,)).fetchone()[0] == 3


# ------------------------------------------------------ vocabularies, ranges
def test_vocabularies(conn):
    assert {r[0] for r in conn.execute("SELECT name FROM cuisines")} == set(CUISINES)
    assert {r[0] for r in conn.execute("SELECT DISTINCT cuisine FROM restaurant_cuisines")} == set(CUISINES)
    assert {r[0] for r in conn.execute("SELECT name FROM room_types")} == set(ROOM_TYPES)
    assert {r[0] for r in conn.execute("SELECT DISTINCT room_type FROM accommodations")} == set(ROOM_TYPES)
    assert {r[0] for r in conn.execute("SELECT name FROM house_rules")} == set(RULES)
    assert {r[0] for r in conn.execute("SELECT DISTINCT rule FROM accommodation_rules")} == set(RULES)
    # the planner's vocabulary maps onto the data
    assert {"No " + r for r in HOUSE_RULES} == set(RULES)
    assert {t for admits in ROOM_TYPE_ADMITS.values() for t in admits} == set(ROOM_TYPES)
    categories = {r[0] for r in conn.execute("SELECT DISTINCT category FROM attraction_categories")}
    assert {"Museum", "Park", "Garden", "Family"} <= categories


def test_ranges_and_clean_flags(conn):
    lo, hi = conn.execute("SELECT min(average_cost), max(average_cost) FROM restaurants").fetchone()
    assert 10 <= lo and hi <= 100
    row = conn.execute(
        "SELECT min(price), max(price), min(minimum_nights), max(minimum_nights), min(maximum_occupancy), "
        "max(maximum_occupancy), min(rating), max(rating) FROM accommodations").fetchone()
    assert 50 <= row[0] and row[1] <= 1000 and row[2] == 1 and row[3] <= 5 and row[4] >= 1 and row[5] <= 8
    assert 1 <= row[6] and row[7] <= 5
    short = conn.execute("SELECT avg(minimum_nights <= 2) FROM accommodations").fetchone()[0]
    assert short > 0.6
    for table in ("restaurants", "attractions"):
        lo, hi = conn.execute(f"SELECT min(rating), max(rating) FROM {table}").fetchone()
        assert 1 <= lo and hi <= 5
    for table in ("restaurants", "attractions", "accommodations", "driving"):
        assert conn.execute(f"SELECT count(*) FROM {table} WHERE flags != ''").fetchone()[0] == 0, table
    stats = conn.execute("SELECT sum(flagged), sum(rejected), sum(records != rows) FROM import_stats").fetchone()
    assert tuple(stats) == (0, 0, 0)


def test_names_distinct_within_a_city(conn):
    for table in ("restaurants", "attractions", "accommodations"):
        dupes = conn.execute(
            f"SELECT city, name FROM {table} GROUP BY city, name HAVING count(*) > 1").fetchall()
        assert dupes == [], (table, [tuple(d) for d in dupes[:5]])


# --------------------------------------------------------------- flights
def test_flights_weekly_schedule(conn, cfg):
    assert conn.execute("SELECT count(*) FROM flights WHERE date IS NOT NULL").fetchone()[0] == 0
    days = [r[0] for r in conn.execute(
        "SELECT DISTINCT weekday FROM flights WHERE origin='Chicago' AND destination='Denver' ORDER BY weekday")]
    assert days == list(range(7))
    # every route flies every day of the week, 1-3 departures a day
    per_route = conn.execute(
        "SELECT origin, destination, count(DISTINCT weekday), max(n), min(n) FROM ("
        " SELECT origin, destination, weekday, count(*) n FROM flights GROUP BY origin, destination, weekday)"
        " GROUP BY origin, destination").fetchall()
    assert per_route
    for origin, destination, weekdays, most, least in per_route:
        assert weekdays == 7 and 1 <= least <= most <= 3, (origin, destination)
    # routes run both ways
    routes = {(r[0], r[1]) for r in per_route}
    assert all((b, a) in routes for a, b in routes)


def test_flight_network_tiers(conn, cfg):
    tiers = {c["name"]: c["tier"] for c in cfg["cities"]}
    hubs = [n for n, t in tiers.items() if t == "hub"]
    routes = {tuple(r) for r in conn.execute("SELECT DISTINCT origin, destination FROM flights")}
    for a in hubs:
        for b in hubs:
            if a != b:
                assert (a, b) in routes, (a, b)
    assert not any(tiers[a] == tiers[b] == "regional" for a, b in routes)
    for city, tier in tiers.items():
        out = {b for a, b in routes if a == city}
        if tier == "regional":
            assert 1 <= len(out) <= cfg["flights"]["regional_hubs"], city
        else:
            assert len(out) >= len(hubs) - 1


def test_flight_rows_consistent(conn, cfg):
    c = cfg["flights"]
    numbers = [r[0] for r in conn.execute("SELECT flight_number FROM flights")]
    assert len(numbers) == len(set(numbers))
    assert all(re.fullmatch(r"F\d{7}", n) for n in numbers)
    airlines = {r[0] for r in conn.execute("SELECT DISTINCT airline FROM flights")}
    assert airlines <= set(c["airlines"])
    new_days = 0
    for f in conn.execute("SELECT * FROM flights"):
        assert f["nonstop"] == 1
        expected = f["distance_km"] / c["speed_kmh"] * 60 + c["overhead_minutes"]
        assert abs(f["duration_minutes"] - expected) <= 3, f["flight_number"]
        assert parse_duration_minutes(f["duration"]) == f["duration_minutes"]
        end = f["dep_minute"] + f["duration_minutes"]
        assert f["arr_minute"] == end % 1440
        assert f["new_day"] == (1 if end >= 1440 else 0)
        assert f["dep_time"] == f"{f['dep_minute'] // 60:02d}:{f['dep_minute'] % 60:02d}"
        assert f["arr_time"] == f"{f['arr_minute'] // 60:02d}:{f['arr_minute'] % 60:02d}"
        assert 30 <= f["price"] <= 1000
        new_days += f["new_day"]
    assert new_days > 0  # some late flights land after midnight


# --------------------------------------------------------------- driving
def test_driving_consistent(conn, cfg):
    c = cfg["driving"]
    cities = {x.name: x for x in demo.cities_of(cfg)}
    roads = conn.execute("SELECT * FROM driving").fetchall()
    pairs = {(r["origin"], r["destination"]) for r in roads}
    assert len(pairs) == len(roads)
    within = [(a, b) for a in cities for b in cities
              if a != b and demo.haversine_km(cities[a], cities[b]) <= c["max_great_circle_km"]]
    assert set(within) == pairs
    lo = c["road_factor"][0] * (1 - c["direction_jitter"])
    hi = c["road_factor"][1] * (1 + c["direction_jitter"])
    for r in roads:
        # TravelPlanner's rule written out (not writer.drive_costs, which computed the column)
        assert (r["self_driving_cost"], r["taxi_cost"]) == (int(r["distance_km"] * 0.05), int(r["distance_km"]))
        gc = demo.haversine_km(cities[r["origin"]], cities[r["destination"]])
        assert gc * lo - 0.5 <= r["distance_km"] <= gc * hi + 0.5  # rounded to whole km
        assert r["distance_km"] == int(r["distance_km"])
        assert parse_duration_minutes(r["duration"]) == r["duration_minutes"]
        speed = r["distance_km"] / (r["duration_minutes"] / 60)
        assert c["speed_kmh"][0] - 3 <= speed <= c["speed_kmh"][1] + 3, r["duration"]
        assert ("day" in r["duration"]) == (r["flags"] == "multi_day_drive")
    assert conn.execute("SELECT duration FROM driving WHERE origin='Chicago' AND destination='Rockford'").fetchone()
    assert re.fullmatch(r"\d+ hours? \d+ mins?|\d+ hours?|\d+ mins?", roads[0]["duration"])


def test_duration_text_format():
    assert demo.drive_duration_text(45) == "45 mins"
    assert demo.drive_duration_text(61) == "1 hour 1 min"
    assert demo.drive_duration_text(655) == "10 hours 55 mins"
    assert demo.drive_duration_text(120) == "2 hours"
    assert demo.drive_duration_text(1440 + 180 + 20) == "1 day 3 hours"
    assert demo.drive_duration_text(1440 + 60) == "1 day 1 hour"
    assert demo.drive_duration_text(2 * 1440 + 300) == "2 days 5 hours"
    assert demo.flight_duration_text(47) == "0 hours 47 minutes"


# -------------------------------------------------------------- examples
def _load(name: str) -> TripSpec:
    return TripSpec.from_json((EXAMPLES / name).read_text(encoding="utf-8"))


@pytest.mark.parametrize("name", ["demo_trip.json", "demo_trip_multi.json"])
def test_examples_validate_against_committed_demo(name):
    spec = _load(name)
    db = schema.connect(resource_dir("data") / DEMO_DB_NAME)
    assert spec.validate(db) == []


def _legs(conn, spec: TripSpec, cities: list[str]):
    """(origin, destination, date) of each move: out on day 1, between cities, home on the last day."""
    stops = [spec.org, *cities, spec.org]
    nights = (spec.days - 1) // len(cities)
    days = [0] + [nights * (i + 1) for i in range(len(cities) - 1)] + [spec.days - 1]
    return [(a, b, spec.date[d]) for (a, b), d in zip(zip(stops, stops[1:]), days)]


def _leg_options(conn, spec: TripSpec, origin: str, dest: str, date: str) -> dict[str, float]:
    people = spec.people_number
    out: dict[str, float] = {}
    weekday = dt.date.fromisoformat(date).weekday()
    fare = conn.execute(
        "SELECT min(price) FROM flights WHERE origin=? AND destination=? AND weekday=?", (origin, dest, weekday)
    ).fetchone()[0]
    if fare is not None:
        out["flight"] = fare * people
    road = conn.execute(
        "SELECT self_driving_cost, taxi_cost FROM driving WHERE origin=? AND destination=? AND flags=''",
        (origin, dest)).fetchone()
    if road is not None:
        out["self-driving"] = math.ceil(people / 5) * road[0]
        out["taxi"] = math.ceil(people / 4) * road[1]
    return out


def _cheapest_plans(conn, spec: TripSpec, cities: list[str]) -> dict[str, float]:
    """The cheapest cost of a plan through ``cities`` under TravelPlanner's cost rules, per way of
    travelling: ``"flying"`` (flights and taxis) and ``"driving"`` (self-driving and taxis; never
    mixed with flights); a way that cannot work is absent. Stays respect minimum nights, room type
    and house rule; meals are distinct restaurants, three a day, in the city of the night."""
    lc = spec.local_constraint
    legs = [_leg_options(conn, spec, *leg) for leg in _legs(conn, spec, cities)]
    nights = (spec.days - 1) // len(cities)
    admits = ROOM_TYPE_ADMITS.get(lc.room_type or "", ROOM_TYPES)
    base = 0.0
    meals_left = 3 * spec.days
    for i, city in enumerate(cities):
        stays = [
            r["price"] * math.ceil(spec.people_number / r["maximum_occupancy"]) * nights
            for r in conn.execute("SELECT * FROM accommodations WHERE city=? AND minimum_nights<=?", (city, nights))
            if r["room_type"] in admits and (lc.house_rule is None or f"No {lc.house_rule}" not in r["house_rules"])
        ]
        meals = meals_left if i == len(cities) - 1 else 3 * nights
        meals_left -= meals
        costs = sorted(r[0] for r in conn.execute("SELECT average_cost FROM restaurants WHERE city=?", (city,)))
        sights = conn.execute("SELECT count(*) FROM attractions WHERE city=?", (city,)).fetchone()[0]
        if not stays or len(costs) < meals or sights < nights:
            return {}
        base += min(stays) + sum(costs[:meals]) * spec.people_number
    plans = {}
    for way, modes in (("flying", ("flight", "taxi")), ("driving", ("self-driving", "taxi"))):
        if lc.transportation == "no flight":
            modes = tuple(m for m in modes if m != "flight")
        if lc.transportation == "no self-driving":
            modes = tuple(m for m in modes if m != "self-driving")
        costs = [min((opts[m] for m in modes if m in opts), default=None) for opts in legs]
        if None not in costs:
            plans[way] = base + sum(costs)
    return plans


def test_single_city_example_is_feasible(conn):
    spec = _load("demo_trip.json")
    assert spec.days == 3 and spec.visiting_city_number == 1
    out, back = [_leg_options(conn, spec, *leg) for leg in _legs(conn, spec, [spec.dest])]
    assert "flight" in out and "flight" in back  # a flight each way (and a road: a 20-hour drive)
    plans = _cheapest_plans(conn, spec, [spec.dest])
    # flying fits with room to spare, and the budget is not absurd for it
    assert plans["flying"] <= spec.budget * 0.8, plans
    assert plans["flying"] >= spec.budget * 0.5, plans


def test_two_city_example_is_feasible(conn):
    spec = _load("demo_trip_multi.json")
    assert spec.days == 5 and spec.visiting_city_number == 2
    cities = [r[0] for r in conn.execute("SELECT name FROM cities WHERE state=? ORDER BY name", (spec.dest,))]
    flying = {}
    for a in cities:
        for b in cities:
            if a != b and all(_leg_options(conn, spec, *leg) for leg in _legs(conn, spec, [a, b])):
                plans = _cheapest_plans(conn, spec, [a, b])
                if "flying" in plans:
                    flying[(a, b)] = plans["flying"]
    assert flying, "no city pair of the state can be reached, toured and left"
    best = min(flying.values())
    assert spec.budget * 0.4 <= best <= spec.budget * 0.8, flying
    assert sum(cost <= spec.budget for cost in flying.values()) >= 2  # more than one way to do it
    # the hand-checked plan: Atlanta -> Orlando (2 nights) -> Miami (2 nights) -> Atlanta
    assert ("Orlando", "Miami") in flying and flying[("Orlando", "Miami")] <= spec.budget * 0.8


# ------------------------------------------------------------------- CLI
def test_build_demo_command(tmp_path, generated):
    import typer
    from typer.testing import CliRunner

    from tripsmt.cli.db_demo import build_demo_command

    app = typer.Typer()
    app.command("build-demo")(build_demo_command)
    app.command("noop")(lambda: None)  # keeps build-demo a sub-command
    out = tmp_path / "cli.sqlite"
    result = CliRunner().invoke(app, ["build-demo", "--out", str(out)])
    assert result.exit_code == 0, result.output
    assert generated.canonical_sha256 in result.output.replace("\n", "")
    assert out.read_bytes() == generated.path.read_bytes()
    result = CliRunner().invoke(app, ["build-demo", "--out", str(out), "--config", str(tmp_path / "none.toml")])
    assert result.exit_code == 3 and "does not exist" in result.output


def _broken_config(tmp_path, change) -> Path:
    import tomllib

    from tests.fuzz.inputs import to_toml

    cfg = tomllib.loads(demo.config_path().read_text(encoding="utf-8"))
    change(cfg)
    path = tmp_path / "cfg.toml"
    path.write_text(to_toml(cfg))
    return path


@pytest.mark.parametrize("change, needle", [
    (lambda c: c["driving"].update(speed_kmh=[96.0, 84.0]), "driving.speed_kmh must be in order"),
    (lambda c: c["driving"].update(speed_kmh=[0.0, 0.0]), "driving.speed_kmh[0] must be between 1 and 300"),
    (lambda c: c["flights"].update(base_fare="cheap"), "flights.base_fare must be a number, got 'cheap'"),
    (lambda c: c["flights"].update(base_fare=float("inf")), "flights.base_fare must be between"),
    (lambda c: c["restaurants"].update(name_words=[]), "restaurants.name_words needs 1 to"),
    (lambda c: c["flights"].update(weekday_factor=[1.0] * 6), "flights.weekday_factor needs 7 values"),
    (lambda c: c["accommodations"].update(room_type_weights=[1, 2]), "room_type_weights needs one weight per room"),
    (lambda c: c["accommodations"].update(minimum_nights=[]), "accommodations.minimum_nights needs 1 to"),
    (lambda c: c.update(seed="x"), "seed must be an integer"),
    (lambda c: c.pop("flights"), "lacks 'flights'"),
    (lambda c: c["cities"][0].update(lat=200), "cities[0].lat must be between -90 and 90"),
])
def test_a_malformed_config_is_one_clear_error(tmp_path, change, needle):
    with pytest.raises(ImportFailure, match="is invalid") as err:
        demo.load_config(_broken_config(tmp_path, change))
    assert needle in err.value.message


def test_a_config_that_is_not_text_is_refused(tmp_path):
    bad = tmp_path / "cfg.toml"
    bad.write_bytes(b"seed = 1\n\xff\xfe")
    with pytest.raises(ImportFailure, match="not UTF-8"):
        demo.load_config(bad)


def test_build_demo_never_writes_over_its_config(tmp_path):
    from typer.testing import CliRunner

    from tripsmt.cli.app import app

    cfg = tmp_path / "cfg.toml"
    cfg.write_bytes(demo.config_path().read_bytes())
    res = CliRunner().invoke(app, ["db", "build-demo", "--config", str(cfg), "--out", str(cfg)])
    assert res.exit_code == 2 and "is also an input" in res.stderr
    assert cfg.read_bytes() == demo.config_path().read_bytes()

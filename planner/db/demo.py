"""The bundled demo database: generated, deterministically, from ``data/demo_config.toml``.

The demo lets tripsmt run with no third-party data at all. It holds real US cities (real
coordinates and states) and made-up but plausible travel data around them:

* **driving** - a road for every ordered pair of cities within ``max_great_circle_km``; its
  length is the great-circle distance times a road factor drawn per pair, its duration comes
  from an average speed drawn per direction, written the way TravelPlanner's Google distance
  matrix writes it (``"10 hours 55 mins"``, ``"1 day 3 hours"``);
* **flights** - a *weekly* schedule (``date`` NULL, ``weekday`` 0-6 with 0 = Monday) so that any
  date resolves: every hub is linked to every other hub and each regional airport to its
  nearest hubs; a route has 1-3 departures a day, the first of which runs every day;
* **restaurants, attractions, accommodations** - per city, with every TravelPlanner cuisine,
  room type and house rule represented and no ``flags`` (the data is clean).

Determinism: every random draw comes from a ``random.Random`` seeded with a string derived
from the seed and what is being drawn (``"<seed>/flights/Atlanta/Denver"``), so sections do not
perturb one another; iteration is over lists and insertion-ordered dicts only; ``created_at``
is fixed. The same config and seed give the same file byte for byte on one SQLite version,
and the same :func:`canonical_hash` everywhere.
"""

from __future__ import annotations

import hashlib
import json
import math
import random
import re
import sqlite3
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tripsmt.planner.clock import hhmm
from tripsmt.planner.db import schema
from tripsmt.planner.db.writer import Writer
from tripsmt.planner.errors import DatabaseError, ImportFailure
from tripsmt.planner.files import atomic_path, read_text
from tripsmt.planner.paths import DEMO_DB_NAME, resource_dir

GENERATOR = "tripsmt demo generator v1"
CONFIG_NAME = "demo_config.toml"
KIND = "demo"
EARTH_RADIUS_KM = 6371.0

#: The generation stages, in order (what the progress callback is told).
STAGES = ("cities", "driving", "flights", "restaurants", "attractions", "accommodations", "finishing")

#: ``progress(stage, done, total)``: ``done`` stages of ``total`` are complete, ``stage`` runs now.
ProgressFn = Callable[[str, int, int], None]

#: Tables hashed by :func:`canonical_hash`, in this order.
CANONICAL_TABLES = ("meta", "import_stats", "rejects") + schema.MAIN_TABLES


@dataclass(frozen=True)
class City:
    name: str
    state: str
    lat: float
    lon: float
    tier: str  # "hub" | "regional"


@dataclass
class DemoSummary:
    """What :func:`generate` made."""

    path: Path
    seed: int
    rows: dict[str, int] = field(default_factory=dict)
    seconds: float = 0.0
    canonical_sha256: str = ""
    size_bytes: int = 0


# ------------------------------------------------------------------ config
def config_path() -> Path:
    return resource_dir("data") / CONFIG_NAME


def default_output() -> Path:
    return resource_dir("data") / DEMO_DB_NAME


def load_config(path: str | Path | None = None) -> dict[str, Any]:
    """Read and check the generator's config (default: the bundled ``data/demo_config.toml``)
    against :data:`CONFIG_SCHEMA`: one :class:`ImportFailure` naming the key and what it must be."""
    import tomllib

    path = Path(path) if path is not None else config_path()
    if not path.exists() and not path.is_symlink() and path == config_path():
        raise ImportFailure(f"demo config {path} does not exist", hint="restore data/demo_config.toml from the repository")
    text = read_text(path, "demo config", ImportFailure)  # bounded; no FIFO, device or folder
    try:
        cfg = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ImportFailure(f"cannot read demo config {path}: {exc}") from None
    try:
        _check_config(cfg)
    except ValueError as exc:
        raise ImportFailure(f"demo config {path} is invalid: {exc}") from None
    return cfg


# ------------------------------------------------------------ the config's schema
def _number(low: float, high: float, whole: bool = False):
    def check(v: Any, where: str) -> None:
        if isinstance(v, bool) or not isinstance(v, (int, float)) or (whole and not isinstance(v, int)):
            raise ValueError(f"{where} must be {'an integer' if whole else 'a number'}, got {v!r}")
        if not (math.isfinite(v) and low <= v <= high):
            raise ValueError(f"{where} must be between {low:g} and {high:g}, got {v!r}")
    return check


def _text(v: Any, where: str) -> None:
    if not isinstance(v, str) or not v.strip():
        raise ValueError(f"{where} must be a non-empty text, got {v!r}")


def _list(item, low: int = 1, high: int = 10_000, size: int | None = None):
    def check(v: Any, where: str) -> None:
        if not isinstance(v, list):
            raise ValueError(f"{where} must be a list, got {v!r}")
        if size is not None and len(v) != size:
            raise ValueError(f"{where} needs {size} values, got {len(v)}")
        if not low <= len(v) <= high:
            count = f"{low}" if low == high else f"{low} to {high}"
            raise ValueError(f"{where} needs {count} values, got {len(v)}")
        for i, x in enumerate(v):
            item(x, f"{where}[{i}]")
    return check


def _range(low: float, high: float, whole: bool = False, n: int = 2):
    """``[low, high]`` (``n`` = 3: a triangular ``[low, high, mode]``) inside the bounds, in order."""
    def check(v: Any, where: str) -> None:
        _list(_number(low, high, whole), n, n)(v, where)
        if v[0] > v[1] or (n == 3 and not v[0] <= v[2] <= v[1]):
            raise ValueError(f"{where} must be in order (low, high{', mode between them' if n == 3 else ''}), got {v!r}")
    return check


def _weights(v: Any, where: str) -> None:
    _list(_number(0, 1e6))(v, where)
    if sum(v) <= 0:
        raise ValueError(f"{where} must hold a positive weight, got {v!r}")


def _table(fields: dict[str, Any], free: bool = False):
    """A table with exactly ``fields`` (``free``: any key, every value checked by ``fields['*']``)."""
    def check(v: Any, where: str) -> None:
        if not isinstance(v, dict):
            raise ValueError(f"{where} must be a table, got {v!r}")
        if free:
            if not v:
                raise ValueError(f"{where} is empty")
            for k, x in v.items():
                fields["*"](x, f"{where}.{k}")
            return
        for k, rule in fields.items():
            if k not in v:
                raise ValueError(f"{where} lacks {k!r}")
            rule(v[k], f"{where}.{k}" if where else k)
    return check


_POS = _number(1e-9, 1e6)
_FACTOR = _range(1e-6, 100)
_RATING = _range(0, 5, n=3)
def _tier(v: Any, where: str) -> None:
    if v not in ("hub", "regional"):
        raise ValueError(f"{where} must be 'hub' or 'regional', got {v!r}")


_CITY = _table({"name": _text, "state": _text, "lat": _number(-90, 90), "lon": _number(-180, 180), "tier": _tier})
_HOME = _list(lambda x, w: None, 4, 4)
_ROOMS = _table({"homes": _list(_text), "occupancy": _range(1, 100, whole=True), "price": _range(1, 1e5)})
#: what every key of the demo config must hold (the generator trusts it)
CONFIG_SCHEMA = _table({
    "seed": _number(0, 2**63 - 1, whole=True),
    "created_at": _text,
    "cities": _list(_CITY, 2, 1000),
    "states": _table({"*": _text}, free=True),
    "driving": _table({"max_great_circle_km": _number(1, 20_000), "road_factor": _FACTOR,
                       "direction_jitter": _number(0, 0.5), "speed_kmh": _range(1, 300), "multi_day_flag": _text}),
    "flights": _table({"speed_kmh": _number(50, 3000), "overhead_minutes": _number(0, 600, whole=True),
                       "min_km": _number(0, 20_000), "regional_hubs": _number(1, 100, whole=True),
                       "slots_hub_hub": _weights, "slots_hub_regional": _weights,
                       "windows": _list(_range(0, 1439, whole=True), 1, 24),
                       "extra_slot_days_off": _list(_number(0, 6, whole=True), 0, 24),
                       "base_fare": _number(0, 10_000), "per_km": _number(0, 100), "route_factor": _FACTOR,
                       "noise": _FACTOR, "weekday_factor": _list(_POS, 7, 7), "window_factor": _list(_POS, 1, 24),
                       "airlines": _list(_text)}),
    "restaurants": _table({"per_city": _range(1, 1000, whole=True), "extra_cuisines": _range(0, 20, whole=True),
                           "rating": _RATING, "cuisines": _list(_text), "name_words": _list(_text),
                           "kinds": _table({"*": _table({"cost": _range(1, 10_000), "venues": _list(_text)})},
                                           free=True)}),
    "attractions": _table({"per_city": _range(1, 1000, whole=True), "rating": _RATING,
                           "review_count": _range(0, 10**7, whole=True), "max_offset_km": _number(0, 100),
                           "streets": _list(_text), "templates": _table({"*": _text}, free=True)}),
    "accommodations": _table({"per_city": _range(1, 1000, whole=True), "room_types": _list(_text, 1, 3),
                              "room_type_weights": _weights, "house_rules": _list(_text, 0),
                              "rules_per_listing": _range(0, 20, whole=True),
                              "minimum_nights": _list(_number(1, 365, whole=True)),
                              "minimum_nights_weights": _weights, "rating": _RATING,
                              "hub_price_factor": _number(1e-3, 100), "city_price_factor": _FACTOR,
                              "adjectives": _list(_text), "areas": _list(_text), "homes": _list(_HOME),
                              "private_room": _ROOMS, "shared_room": _ROOMS}),
})


def _check_config(cfg: dict[str, Any]) -> None:
    """Raise ValueError naming the first key that breaks :data:`CONFIG_SCHEMA` or a rule across keys."""
    CONFIG_SCHEMA(cfg, "")
    names = [c["name"] for c in cfg["cities"]]
    dupes = sorted({n for n in names if names.count(n) > 1})
    if dupes:
        raise ValueError(f"duplicate city names: {', '.join(dupes)}")
    for c in cfg["cities"]:
        if c["state"] not in cfg["states"]:
            raise ValueError(f"city {c['name']!r}: state {c['state']!r} is not in [states]")
    kinds = cfg["restaurants"]["kinds"]
    missing = [c for c in cfg["restaurants"]["cuisines"] if c not in kinds]
    if missing:
        raise ValueError(f"[restaurants.kinds] lacks {', '.join(missing)}")
    flights, acc = cfg["flights"], cfg["accommodations"]
    if len(flights["window_factor"]) != len(flights["windows"]):
        raise ValueError("flights.window_factor needs one value per window")
    if any(a >= b for a, b in flights["windows"]):
        raise ValueError("flights.windows: each window must start before it ends")
    if len(flights["slots_hub_hub"]) != 3 or len(flights["slots_hub_regional"]) != 3:
        raise ValueError("flights.slots_hub_hub and slots_hub_regional need 3 weights (1, 2, 3 departures)")
    if len(acc["room_type_weights"]) != len(acc["room_types"]):
        raise ValueError("accommodations.room_type_weights needs one weight per room type")
    unknown = [r for r in acc["room_types"] if r not in ("Entire home/apt", "Private room", "Shared room")]
    if unknown:
        raise ValueError(f"accommodations.room_types: unknown {unknown[0]!r}")
    if len(acc["minimum_nights_weights"]) != len(acc["minimum_nights"]):
        raise ValueError("accommodations.minimum_nights_weights needs one weight per minimum_nights value")
    if acc["rules_per_listing"][1] > len(acc["house_rules"]):
        raise ValueError("accommodations.rules_per_listing cannot exceed the number of house_rules")
    for i, (word, label, occupancy, price) in enumerate(acc["homes"]):
        where = f"accommodations.homes[{i}]"
        _text(word, where + "[0]")
        if not isinstance(label, str):
            raise ValueError(f"{where}[1] must be a text")
        _number(1, 100, whole=True)(occupancy, where + "[2]")
        _range(1, 1e5)(price, where + "[3]")


def cities_of(cfg: dict[str, Any]) -> list[City]:
    return [City(c["name"], c["state"], float(c["lat"]), float(c["lon"]), c["tier"]) for c in cfg["cities"]]


# ----------------------------------------------------------------- helpers
def haversine_km(a: City, b: City) -> float:
    """Great-circle distance between two cities, in km."""
    p1, p2 = math.radians(a.lat), math.radians(b.lat)
    dp = p2 - p1
    dl = math.radians(b.lon - a.lon)
    h = math.sin(dp / 2) ** 2 + math.cos(p1) * math.cos(p2) * math.sin(dl / 2) ** 2
    return 2 * EARTH_RADIUS_KM * math.asin(min(1.0, math.sqrt(h)))


def _rng(seed: int, *parts: str) -> random.Random:
    """An RNG for one thing; string seeds are hashed with SHA-512 by ``random``, never ``hash()``."""
    return random.Random("/".join([str(seed), *parts]))


def _plural(n: int, unit: str) -> str:
    return f"{n} {unit}" if n == 1 else f"{n} {unit}s"


def drive_duration_text(minutes: int) -> str:
    """Google distance-matrix style: ``"45 mins"``, ``"1 hour 1 min"``, ``"10 hours 55 mins"``,
    ``"1 day 3 hours"`` (a day or more is rounded to whole hours)."""
    if minutes >= 1440:
        days, rest = divmod(minutes, 1440)
        hours = int(rest / 60 + 0.5)
        if hours == 24:
            days, hours = days + 1, 0
        text = _plural(days, "day")
        return text + (" " + _plural(hours, "hour") if hours else "")
    hours, mins = divmod(minutes, 60)
    if hours == 0:
        return _plural(mins, "min")
    text = _plural(hours, "hour")
    return text + (" " + _plural(mins, "min") if mins else "")


def flight_duration_text(minutes: int) -> str:
    """TravelPlanner's flights style: ``"2 hours 5 minutes"``, ``"0 hours 47 minutes"``."""
    return f"{minutes // 60} hours {minutes % 60} minutes"


def _slug(text: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", text.lower()).strip("-")


def _unique_name(used: list[str], make: Callable[[], str], what: str) -> str:
    for _ in range(200):
        name = make()
        if name not in used:
            return name
    raise RuntimeError(f"could not draw a distinct {what} name; add words to the demo config")


# ----------------------------------------------------------------- driving
def plan_driving(cities: list[City], cfg: dict[str, Any], seed: int) -> list[dict[str, Any]]:
    c = cfg["driving"]
    rows = []
    for i, a in enumerate(cities):
        for b in cities[i + 1:]:
            gc = haversine_km(a, b)
            if gc > c["max_great_circle_km"]:
                continue
            rng = _rng(seed, "driving", a.name, b.name)
            factor = rng.uniform(*c["road_factor"])
            for origin, dest in ((a, b), (b, a)):
                km = max(1, round(gc * factor * (1 + rng.uniform(-c["direction_jitter"], c["direction_jitter"]))))
                minutes = max(1, round(km / rng.uniform(*c["speed_kmh"]) * 60))
                rows.append(
                    {
                        "origin": origin.name,
                        "destination": dest.name,
                        "duration": drive_duration_text(minutes),
                        "distance_km": float(km),
                        "flags": c["multi_day_flag"] if minutes >= 1440 else "",
                    }
                )
    rows.sort(key=lambda r: (r["origin"], r["destination"]))
    return rows


# ----------------------------------------------------------------- flights
def flight_routes(cities: list[City], cfg: dict[str, Any]) -> list[tuple[City, City, str]]:
    """Ordered (origin, destination, kind) routes; kind is ``hub_hub`` or ``hub_regional``."""
    c = cfg["flights"]
    hubs = [x for x in cities if x.tier == "hub"]
    pairs: dict[tuple[str, str], str] = {}
    for i, a in enumerate(hubs):
        for b in hubs[i + 1:]:
            if haversine_km(a, b) >= c["min_km"]:
                pairs[tuple(sorted((a.name, b.name)))] = "hub_hub"
    for r in cities:
        if r.tier != "regional":
            continue
        near = sorted(((haversine_km(r, h), h.name) for h in hubs), key=lambda t: (t[0], t[1]))
        for _, hub in [t for t in near if t[0] >= c["min_km"]][: c["regional_hubs"]]:
            pairs[tuple(sorted((r.name, hub)))] = "hub_regional"
    by_name = {x.name: x for x in cities}
    routes = []
    for a, b in sorted(pairs):
        kind = pairs[(a, b)]
        routes.append((by_name[a], by_name[b], kind))
        routes.append((by_name[b], by_name[a], kind))
    return routes


def plan_flights(cities: list[City], cfg: dict[str, Any], seed: int) -> list[dict[str, Any]]:
    c = cfg["flights"]
    numbers_rng = _rng(seed, "flight-numbers")
    used_numbers: set[str] = set()  # membership only; never iterated
    rows = []
    for origin, dest, kind in flight_routes(cities, cfg):
        rng = _rng(seed, "flights", origin.name, dest.name)
        km = haversine_km(origin, dest)
        block = 5 * round((km / c["speed_kmh"] * 60 + c["overhead_minutes"]) / 5)
        weights = c["slots_hub_hub"] if kind == "hub_hub" else c["slots_hub_regional"]
        n_slots = rng.choices([1, 2, 3], weights=weights)[0]
        windows = sorted(rng.sample(range(len(c["windows"])), n_slots))
        route_factor = rng.uniform(*c["route_factor"])
        daily = rng.randrange(n_slots)
        for slot, window in enumerate(windows):
            start, end = c["windows"][window]
            dep = rng.randrange(start, end, 5)
            airline = rng.choice(c["airlines"])
            off_days = [] if slot == daily else rng.sample(range(7), rng.choice(c["extra_slot_days_off"]))
            arr = dep + block
            for weekday in range(7):
                if weekday in off_days:
                    continue
                while True:
                    number = f"F{numbers_rng.randrange(1_000_000, 10_000_000):07d}"
                    if number not in used_numbers:
                        used_numbers.add(number)
                        break
                price = (
                    (c["base_fare"] + c["per_km"] * km)
                    * route_factor
                    * c["weekday_factor"][weekday]
                    * c["window_factor"][window]
                    * rng.uniform(*c["noise"])
                )
                rows.append(
                    {
                        "flight_number": number,
                        "origin": origin.name,
                        "destination": dest.name,
                        "date": None,
                        "weekday": weekday,
                        "dep_time": hhmm(dep),
                        "arr_time": hhmm(arr % 1440),
                        "duration": flight_duration_text(block),
                        "duration_minutes": block,
                        "distance_km": float(round(km)),
                        "price": float(round(price)),
                        "airline": airline,
                        "nonstop": 1,
                        "new_day": 1 if arr >= 1440 else 0,
                    }
                )
    return rows


# ------------------------------------------------------------- restaurants
def plan_restaurants(cities: list[City], cfg: dict[str, Any], seed: int) -> list[dict[str, Any]]:
    c = cfg["restaurants"]
    cuisines = list(c["cuisines"])
    rows = []
    for city in cities:
        rng = _rng(seed, "restaurants", city.name)
        n = rng.randint(*c["per_city"])
        mains = cuisines[:]  # every cuisine once, then random ones
        mains += [rng.choice(cuisines) for _ in range(max(0, n - len(mains)))]
        rng.shuffle(mains)
        used: list[str] = []
        for main in mains:
            kind = c["kinds"][main]
            name = _unique_name(
                used, lambda: f"{rng.choice(c['name_words'])} {rng.choice(kind['venues'])}", "restaurant"
            )
            used.append(name)
            others = [x for x in cuisines if x != main]
            extras = rng.sample(others, rng.randint(*c["extra_cuisines"]))
            rows.append(
                {
                    "name": name,
                    "city": city.name,
                    "cuisines": ", ".join([main, *extras]),
                    "average_cost": float(rng.randint(*kind["cost"])),
                    "rating": round(rng.triangular(*c["rating"]), 1),
                }
            )
    return rows


# ------------------------------------------------------------- attractions
def plan_attractions(cities: list[City], cfg: dict[str, Any], seed: int) -> list[dict[str, Any]]:
    c = cfg["attractions"]
    templates = list(c["templates"].items())
    lo_reviews, hi_reviews = (math.log(x) for x in c["review_count"])
    rows = []
    for city in cities:
        rng = _rng(seed, "attractions", city.name)
        n = min(rng.randint(*c["per_city"]), len(templates))
        for template, category in rng.sample(templates, n):
            name = template.replace("{city}", city.name)
            dist = c["max_offset_km"] * math.sqrt(rng.random())
            bearing = rng.uniform(0, 2 * math.pi)
            lat = city.lat + dist * math.cos(bearing) / 111.32
            lon = city.lon + dist * math.sin(bearing) / (111.32 * math.cos(math.radians(city.lat)))
            rows.append(
                {
                    "name": name,
                    "city": city.name,
                    "latitude": round(lat, 5),
                    "longitude": round(lon, 5),
                    "address": f"{rng.randint(10, 9899)} {rng.choice(c['streets'])}, {city.name}, "
                    f"{cfg['states'][city.state]}",
                    "phone": f"(555) 555-{rng.randrange(100, 200):04d}",
                    "website": f"https://www.example.com/{_slug(name)}",
                    "category": category,
                    "rating": round(rng.triangular(*c["rating"]), 1),
                    "review_count": int(math.exp(rng.uniform(lo_reviews, hi_reviews))),
                }
            )
    return rows


# ---------------------------------------------------------- accommodations
def plan_accommodations(cities: list[City], cfg: dict[str, Any], seed: int) -> list[dict[str, Any]]:
    c = cfg["accommodations"]
    room_types = list(c["room_types"])
    rows = []
    for city in cities:
        rng = _rng(seed, "accommodations", city.name)
        n = max(rng.randint(*c["per_city"]), len(room_types))
        factor = rng.uniform(*c["city_price_factor"]) * (c["hub_price_factor"] if city.tier == "hub" else 1.0)
        # every room type once, each bookable for one night; then random listings
        types = room_types + rng.choices(room_types, weights=c["room_type_weights"], k=n - len(room_types))
        used: list[str] = []
        for i, room_type in enumerate(types):
            adjective = lambda: rng.choice(c["adjectives"])  # noqa: E731
            area = lambda: rng.choice(c["areas"])  # noqa: E731
            if room_type == room_types[0]:
                word, bedrooms, occupancy, price_range = rng.choice(c["homes"])
                label = f"{bedrooms} {word}" if bedrooms else word
                make = lambda: f"{adjective()} {label} in {area()}"  # noqa: E731
            else:
                spec = c["private_room"] if room_type == room_types[1] else c["shared_room"]
                kind = "Private Room" if room_type == room_types[1] else "Shared Room"
                home = rng.choice(spec["homes"])
                occupancy = rng.randint(*spec["occupancy"])
                price_range = spec["price"]
                make = lambda: f"{adjective()} {kind} in {area()} {home}"  # noqa: E731
            name = _unique_name(used, make, "accommodation")
            used.append(name)
            price = min(1000, max(50, round(rng.randint(*price_range) * factor)))
            minimum_nights = (
                1 if i < len(room_types) else rng.choices(c["minimum_nights"], weights=c["minimum_nights_weights"])[0]
            )
            # the first listing has no house rules, so every rule constraint can be met in every city
            k = 0 if i == 0 else rng.randint(*c["rules_per_listing"])
            rules = sorted(rng.sample(c["house_rules"], k), key=c["house_rules"].index)
            rows.append(
                {
                    "name": name,
                    "city": city.name,
                    "room_type": room_type,
                    "price": float(price),
                    "minimum_nights": int(minimum_nights),
                    "maximum_occupancy": int(occupancy),
                    "rating": round(rng.triangular(*c["rating"]), 1),
                    "house_rules": " & ".join(rules),
                }
            )
    return rows


# ---------------------------------------------------------------- generate
def generate(
    out: str | Path | None = None,
    *,
    seed: int | None = None,
    config: str | Path | dict[str, Any] | None = None,
    progress: ProgressFn | None = None,
) -> DemoSummary:
    """Write the demo database to ``out`` (default: the bundled ``data/demo.sqlite``).

    ``seed`` overrides the config's seed. The file is written beside ``out`` and moved into
    place at the end, so a failed run never leaves a half-written database behind.
    """
    started = time.perf_counter()
    cfg = config if isinstance(config, dict) else load_config(config)
    if isinstance(config, dict):
        _check_config(cfg)
    seed = int(cfg["seed"] if seed is None else seed)
    out = Path(out) if out is not None else default_output()
    report = progress or (lambda stage, done, total: None)
    cities = cities_of(cfg)
    total = len(STAGES)
    try:
        with atomic_path(out, "--out", inputs=[config] if isinstance(config, (str, Path)) else ()) as tmp, \
                Writer(tmp, kind=KIND, source=f"{GENERATOR} (seed {seed})", partial_flights=False) as w:
            report("cities", 0, total)
            w.states(sorted(dict.fromkeys(c.state for c in cities)))
            w.cities([{"name": c.name, "state": c.state, "latitude": c.lat, "longitude": c.lon} for c in cities])
            report("driving", 1, total)
            w.driving(plan_driving(cities, cfg, seed))
            report("flights", 2, total)
            w.flights(plan_flights(cities, cfg, seed))
            report("restaurants", 3, total)
            w.restaurants(plan_restaurants(cities, cfg, seed))
            report("attractions", 4, total)
            w.attractions(plan_attractions(cities, cfg, seed))
            report("accommodations", 5, total)
            w.accommodations(plan_accommodations(cities, cfg, seed))
            report("finishing", 6, total)
            w.finish(created_at=cfg["created_at"], seed=seed, generator=GENERATOR)
            rows = {t: w.conn.execute(f"SELECT count(*) FROM {t}").fetchone()[0] for t in schema.MAIN_TABLES}
    except (OSError, sqlite3.Error) as exc:
        raise DatabaseError(
            f"cannot write the demo database {out}: {exc}", hint="pass --out with a writable file path"
        ) from exc
    report("done", total, total)
    return DemoSummary(
        path=out,
        seed=seed,
        rows=rows,
        seconds=time.perf_counter() - started,
        canonical_sha256=canonical_hash(out),
        size_bytes=out.stat().st_size,
    )


# --------------------------------------------------------------- canonical
def canonical_rows(conn: sqlite3.Connection):
    """Yield ``(table, columns)`` headers and row lists: every table's rows ordered by primary key."""
    for table in CANONICAL_TABLES:
        info = list(conn.execute(f"PRAGMA table_info({table})"))
        columns = [r[1] for r in info]
        pk = [r[1] for r in sorted((r for r in info if r[5] > 0), key=lambda r: r[5])] or columns
        yield table, columns
        query = f"SELECT {', '.join(columns)} FROM {table} ORDER BY {', '.join(pk)}"
        for row in conn.execute(query):
            yield None, list(row)


def canonical_hash(path: str | Path) -> str:
    """SHA-256 of a JSON-lines dump of every table (rows by primary key): equal for equal
    content whatever SQLite version wrote the file."""
    conn = sqlite3.connect(f"file:{Path(path)}?mode=ro", uri=True)
    try:
        h = hashlib.sha256()
        for table, values in canonical_rows(conn):
            item = {"table": table, "columns": values} if table is not None else values
            h.update(json.dumps(item, ensure_ascii=False, separators=(",", ":")).encode("utf-8") + b"\n")
        return h.hexdigest()
    finally:
        conn.close()

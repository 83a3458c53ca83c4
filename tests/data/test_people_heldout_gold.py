"""Consistency of the gold in tests/data/requests/people_heldout.jsonl (the held-back people corpus).

These tests check the gold answers only: that every line is a well-formed booking form whose dates,
counts, places and wishes are possible values. They never run the extractor on the requests - the
file is measured once, at the end, and no test may look at what tripsmt reads from it.
"""

from __future__ import annotations

import datetime as dt
import json
import os
from collections import Counter
from pathlib import Path

import pytest

CORPUS = Path(__file__).parent / "requests" / "people_heldout.jsonl"
# read at import: the suite's autouse fixture removes TRIPSMT_* variables before each test runs
SHARED = Path(os.environ.get("TRIPSMT_SHARED") or Path(__file__).resolve().parents[3] / "shared")
CITY_FILE = SHARED / "travelplanner" / "database" / "background" / "citySet_with_states.txt"

MIN_LINES = 160
MIN_CITIES = 80
KEYS = {"id", "db", "classes", "query", "org", "dest", "days", "visiting_city_number", "date",
        "people_number", "budget", "local_constraint"}
OPTIONAL_KEYS = {"today"}
CONSTRAINT_KEYS = {"house rule", "cuisine", "room type", "transportation"}
HOUSE_RULES = {"parties", "smoking", "children under 10", "pets", "visitors"}
CUISINES = {"Chinese", "American", "Italian", "Mexican", "Indian", "Mediterranean", "French"}
ROOM_TYPES = {"entire room", "private room", "shared room", "not shared room"}
TRANSPORT = {"no flight", "no self-driving", "flight"}
CLASSES = {"people", "dates", "lengths", "places", "nickname", "constraints", "negation", "transport",
           "money", "missing", "inexpressible", "year", "terse", "chatty", "typos", "lowercase",
           "abbreviations", "number-words", "per-person"}


def _lines() -> list[str]:
    return [line for line in CORPUS.read_text(encoding="utf-8").splitlines() if line.strip()]


def _records() -> list[dict]:
    return [json.loads(line) for line in _lines()]


def _problems(check) -> list[str]:
    """Every record's problems from ``check(record) -> list[str]``, each prefixed with its id."""
    out = []
    for rec in _records():
        out += [f"{rec.get('id')}: {p}" for p in check(rec)]
    return out


def _database() -> tuple[set[str], set[str]]:
    """The TravelPlanner cities and states; skipped when the shared folder is absent (failed under CI=true)."""
    if not CITY_FILE.is_file():
        why = f"{CITY_FILE} not found (set TRIPSMT_SHARED to the folder holding travelplanner/)"
        if os.environ.get("CI", "").strip().lower() in ("true", "1", "yes"):
            pytest.fail(f"{why}; CI=true requires it", pytrace=False)
        pytest.skip(why)
    cities, states = set(), set()
    for line in CITY_FILE.read_text(encoding="utf-8").splitlines():
        if line.strip():
            city, state = line.split("\t")
            cities.add(city.strip())
            states.add(state.strip())
    return cities, states


def _distinct_values(values, allowed: set[str]) -> bool:
    """A non-empty list of allowed values, none repeated."""
    return isinstance(values, list) and bool(values) and set(values) <= allowed and len(set(values)) == len(values)


def test_every_line_parses_as_an_object():
    bad = []
    for n, line in enumerate(_lines(), 1):
        try:
            if not isinstance(json.loads(line), dict):
                bad.append(f"line {n}: not an object")
        except json.JSONDecodeError as exc:
            bad.append(f"line {n}: {exc}")
    assert not bad, bad


def test_at_least_the_promised_number_of_requests():
    assert len(_lines()) >= MIN_LINES


def test_keys_present_and_nothing_else():
    def check(rec):
        out = []
        if KEYS - rec.keys():
            out.append(f"missing keys {sorted(KEYS - rec.keys())}")
        if rec.keys() - KEYS - OPTIONAL_KEYS:
            out.append(f"unknown keys {sorted(rec.keys() - KEYS - OPTIONAL_KEYS)}")
        lc = rec.get("local_constraint")
        if not isinstance(lc, dict) or set(lc) != CONSTRAINT_KEYS:
            out.append(f"local_constraint must hold exactly {sorted(CONSTRAINT_KEYS)}")
        if rec.get("db") != "travelplanner":
            out.append(f"db {rec.get('db')!r}")
        if not isinstance(rec.get("query"), str) or not rec["query"].strip():
            out.append("empty query")
        return out

    assert not _problems(check)


def test_ids_unique_and_numbered():
    ids = [rec["id"] for rec in _records()]
    dupes = [i for i, n in Counter(ids).items() if n > 1]
    assert not dupes, dupes
    assert ids == [f"vb-{n:03d}" for n in range(1, len(ids) + 1)]


def test_dates_are_consecutive_days_and_match_the_length():
    def check(rec):
        days, date = rec["days"], rec["date"]
        out = []
        if days is not None and (not isinstance(days, int) or isinstance(days, bool) or not 2 <= days <= 7):
            out.append(f"days {days!r} is not 2..7")
        if date is None:
            return out
        try:
            parsed = [dt.date.fromisoformat(d) for d in date]
        except (TypeError, ValueError) as exc:
            return out + [f"date {date!r}: {exc}"]
        if len(parsed) != days:
            out.append(f"{len(parsed)} dates for {days} days")
        if any(b - a != dt.timedelta(days=1) for a, b in zip(parsed, parsed[1:])):
            out.append(f"dates not consecutive: {date}")
        if any(d.year != 2022 for d in parsed):
            out.append(f"a date outside 2022 (the database's year): {date}")
        if "today" in rec:
            dt.date.fromisoformat(rec["today"])
        return out

    assert not _problems(check)


def test_counts_and_budgets_are_positive_whole_numbers_or_null():
    def check(rec):
        out = []
        for key in ("people_number", "budget"):
            v = rec[key]
            if v is not None and (not isinstance(v, int) or isinstance(v, bool) or v <= 0):
                out.append(f"{key} {v!r}")
        if rec["visiting_city_number"] not in (None, 1, 2, 3):
            out.append(f"visiting_city_number {rec['visiting_city_number']!r}")
        return out

    assert not _problems(check)


def test_wishes_come_from_the_allowed_values():
    def check(rec):
        lc = rec["local_constraint"]
        out = []
        rule = lc["house rule"]
        rules = [rule] if isinstance(rule, str) else rule
        if rules is not None and not _distinct_values(rules, HOUSE_RULES):
            out.append(f"house rule {rule!r}")
        if isinstance(rule, list) and len(rule) < 2:
            out.append(f"a single house rule is a string, not {rule!r}")
        cuisine = lc["cuisine"]
        if cuisine is not None and not _distinct_values(cuisine, CUISINES):
            out.append(f"cuisine {cuisine!r}")
        if lc["room type"] not in ROOM_TYPES | {None}:
            out.append(f"room type {lc['room type']!r}")
        if lc["transportation"] not in TRANSPORT | {None}:
            out.append(f"transportation {lc['transportation']!r}")
        return out

    assert not _problems(check)


def test_classes_come_from_the_allowed_tags():
    def check(rec):
        tags = rec["classes"]
        return [] if _distinct_values(tags, CLASSES) else [f"classes {tags!r}"]

    assert not _problems(check)


def test_places_are_spelled_as_in_the_database():
    cities, states = _database()

    def check(rec):
        out = []
        org, dest, vcn = rec["org"], rec["dest"], rec["visiting_city_number"]
        if org is not None and org not in cities:
            out.append(f"org {org!r} is not a database city")
        if dest is not None:
            if dest not in cities and dest not in states:
                out.append(f"dest {dest!r} is neither a database city nor a state")
            if vcn != 1 and dest not in states:
                out.append(f"dest {dest!r} visits {vcn} cities but is not a state")
            if vcn == 1 and dest not in cities and rec["days"] not in (2, 3):
                out.append(f"a one-city trip to the state {dest!r} that the rules do not give")
        return out

    assert not _problems(check)


def test_the_corpus_spreads_over_many_cities():
    cities, _ = _database()
    used = {r[k] for r in _records() for k in ("org", "dest") if r[k] in cities}
    assert len(used) >= MIN_CITIES, sorted(used)

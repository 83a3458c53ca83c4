"""tests/data/requests/voices*.jsonl and people_heldout.jsonl: every gold is internally consistent.

Each corpus was written by an author who did not read the extractor (see the README beside them),
so this test checks the gold itself, never tripsmt's reading of it (no test runs the extractor on
the held-back files): every line is a JSON object
with the booking-form fields, the dates are a run of consecutive days as long as the trip, the
cities and states are spelled as in the TravelPlanner database's city file, the wishes use the
form's values only, and every phrasing class has enough requests to report on.

It imports nothing from tripsmt on purpose: the gold must not depend on the code it measures.
The database lists come from the shared folder (``TRIPSMT_SHARED``, else ``../shared`` beside
the checkout); without it the test that needs them is skipped, except under ``CI=true``.
"""

from __future__ import annotations

import collections
import dataclasses
import datetime as dt
import json
import os
from pathlib import Path

import pytest

REQUESTS = Path(__file__).parent / "requests"
SHARED = Path(os.environ.get("TRIPSMT_SHARED") or Path(__file__).resolve().parents[3] / "shared")
CITY_FILE = SHARED / "travelplanner" / "database" / "background" / "citySet_with_states.txt"
IN_CI = os.environ.get("CI", "").strip().lower() in ("true", "1", "yes")

FIELDS = ("id", "db", "classes", "query", "org", "dest", "days", "visiting_city_number", "date",
          "people_number", "budget", "local_constraint")
OPTIONAL = ("today",)
WISHES = ("house rule", "cuisine", "room type", "transportation")
HOUSE_RULES = {"parties", "smoking", "children under 10", "pets", "visitors"}
CUISINES = {"Chinese", "American", "Italian", "Mexican", "Indian", "Mediterranean", "French"}
ROOM_TYPES = {"entire room", "private room", "shared room", "not shared room"}
TRANSPORT = {"no flight", "no self-driving", "flight"}
CLASSES = {"people", "dates", "lengths", "places", "nickname", "constraints", "negation", "transport",
           "money", "missing", "inexpressible", "year", "terse", "chatty", "typos", "lowercase",
           "abbreviations", "number-words", "per-person"}
MAIN_CLASSES = ("people", "dates", "lengths", "places", "constraints", "money")


@dataclasses.dataclass(frozen=True)
class Corpus:
    file: str
    id_prefix: str
    min_requests: int
    #: the developing corpus promises every main class; the others are as their authors wrote them
    min_per_main_class: int = 0
    min_cities: int = 80


CORPORA = (
    Corpus("voices.jsonl", "va-", 300, min_per_main_class=25),
    Corpus("voices_c.jsonl", "vc-", 250),
    Corpus("voices_d.jsonl", "vd-", 250),
    Corpus("voices_e.jsonl", "ve-", 250),
    Corpus("voices_f.jsonl", "vf-", 250, min_cities=100),
    Corpus("voices_g.jsonl", "vg-", 250, min_cities=100),
    Corpus("voices_h.jsonl", "vh-", 250, min_per_main_class=25, min_cities=100),
    Corpus("voices_i.jsonl", "vi-", 250, min_cities=100),
    Corpus("people_heldout.jsonl", "vb-", 160),
)
#: the database covers one year; a request in another year has date null (the agent must ask)
DB_YEAR = 2022
#: the product's convention for a state trip whose city count the request does not state
CITY_COUNT_BY_DAYS = {2: 1, 3: 1, 5: 2, 7: 3}


def _load(path: Path) -> list[tuple[int, dict | None, str]]:
    """(line number, record or None, error) for every line of a corpus."""
    rows = []
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        if not line.strip():
            rows.append((number, None, "empty line"))
            continue
        try:
            record = json.loads(line)
        except json.JSONDecodeError as error:
            rows.append((number, None, f"not JSON: {error}"))
            continue
        if not isinstance(record, dict):
            rows.append((number, None, "not a JSON object"))
            continue
        rows.append((number, record, ""))
    return rows


LOADED = {c.file: _load(REQUESTS / c.file) for c in CORPORA}


def _records(corpus: Corpus) -> list[tuple[int, dict]]:
    return [(number, record) for number, record, _ in LOADED[corpus.file] if record is not None]


each_corpus = pytest.mark.parametrize("corpus", CORPORA, ids=[c.file for c in CORPORA])


def _where(number: int, record: dict) -> str:
    return f"line {number} ({record.get('id', '?')})"


def _is_int(value) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def _database() -> tuple[set[str], set[str]]:
    """(cities, states) as spelled in the database's city file."""
    if not CITY_FILE.is_file():
        message = f"the TravelPlanner city file is missing: {CITY_FILE} (set TRIPSMT_SHARED)"
        if IN_CI:
            pytest.fail(message)
        pytest.skip(message)
    cities, states = set(), set()
    for line in CITY_FILE.read_text(encoding="utf-8").splitlines():
        if line.strip():
            city, state = line.split("\t")
            cities.add(city.strip())
            states.add(state.strip())
    return cities, states


@each_corpus
def test_every_line_is_a_json_object(corpus):
    bad = [f"line {number}: {error}" for number, record, error in LOADED[corpus.file] if record is None]
    assert not bad, bad


@each_corpus
def test_ids_are_unique_and_prefixed(corpus):
    ids = [record.get("id") for _, record in _records(corpus)]
    assert all(isinstance(i, str) and i.startswith(corpus.id_prefix) for i in ids), [
        i for i in ids if not (isinstance(i, str) and i.startswith(corpus.id_prefix))]
    duplicates = [i for i, n in collections.Counter(ids).items() if n > 1]
    assert not duplicates, duplicates


@each_corpus
def test_every_record_has_the_form_fields_and_nothing_else(corpus):
    bad = []
    for number, record in _records(corpus):
        missing = [k for k in FIELDS if k not in record]
        extra = [k for k in record if k not in FIELDS and k not in OPTIONAL]
        if missing or extra:
            bad.append(f"{_where(number, record)}: missing {missing}, unexpected {extra}")
            continue
        wishes = record["local_constraint"]
        if not isinstance(wishes, dict) or sorted(wishes) != sorted(WISHES):
            bad.append(f"{_where(number, record)}: local_constraint must have exactly {WISHES}")
    assert not bad, bad


def _field_errors(record: dict) -> list[str]:
    errors = []
    if record["db"] != "travelplanner":
        errors.append("db is not 'travelplanner'")
    if not (isinstance(record["query"], str) and record["query"].strip()):
        errors.append("empty query")
    classes = record["classes"]
    if not (isinstance(classes, list) and classes and all(c in CLASSES for c in classes)):
        errors.append(f"classes {classes!r} not from {sorted(CLASSES)}")
    elif len(set(classes)) != len(classes):
        errors.append(f"a class is listed twice: {classes}")
    days, people, budget = record["days"], record["people_number"], record["budget"]
    if days is not None and not (_is_int(days) and 2 <= days <= 7):
        errors.append(f"days {days!r} is not 2-7 or null")
    if people is not None and not (_is_int(people) and 1 <= people <= 20):
        errors.append(f"people_number {people!r} is not 1-20 or null")
    if budget is not None and not (_is_int(budget) and budget > 0):
        errors.append(f"budget {budget!r} is not a positive whole number of dollars or null")
    count = record["visiting_city_number"]
    if count is not None and not (_is_int(count) and 1 <= count <= 3):
        errors.append(f"visiting_city_number {count!r} is not 1-3 or null")
    wishes = record["local_constraint"]
    rules = wishes["house rule"]
    rules = [rules] if isinstance(rules, str) else rules
    if rules is not None and not (isinstance(rules, list) and rules and set(rules) <= HOUSE_RULES
                                  and len(set(rules)) == len(rules)):
        errors.append(f"house rule {wishes['house rule']!r} not from {sorted(HOUSE_RULES)}")
    if isinstance(wishes["house rule"], list) and len(wishes["house rule"]) < 2:
        errors.append("a single house rule is written as a string, not a list")
    cuisine = wishes["cuisine"]
    if cuisine is not None and not (isinstance(cuisine, list) and cuisine and set(cuisine) <= CUISINES
                                    and len(set(cuisine)) == len(cuisine)):
        errors.append(f"cuisine {cuisine!r} is not a non-empty list from {sorted(CUISINES)}")
    if wishes["room type"] is not None and wishes["room type"] not in ROOM_TYPES:
        errors.append(f"room type {wishes['room type']!r} not from {sorted(ROOM_TYPES)}")
    if wishes["transportation"] is not None and wishes["transportation"] not in TRANSPORT:
        errors.append(f"transportation {wishes['transportation']!r} not from {sorted(TRANSPORT)}")
    return errors


@each_corpus
def test_field_values_are_from_the_form(corpus):
    bad = [f"{_where(n, r)}: {e}" for n, r in _records(corpus) for e in _field_errors(r)]
    assert not bad, bad


def _date_errors(record: dict) -> list[str]:
    days, dates = record["days"], record["date"]
    errors = []
    if "today" in record:
        try:
            dt.date.fromisoformat(record["today"])
        except (TypeError, ValueError):
            errors.append(f"today {record['today']!r} is not an ISO date")
    if dates is None:
        return errors
    if days is None:
        return errors + ["a date list without a trip length"]
    try:
        parsed = [dt.date.fromisoformat(d) for d in dates]
    except (TypeError, ValueError):
        return errors + [f"date {dates!r} is not a list of ISO dates"]
    if len(parsed) != days:
        errors.append(f"{len(parsed)} dates for a {days}-day trip")
    if any(b - a != dt.timedelta(days=1) for a, b in zip(parsed, parsed[1:])):
        errors.append(f"dates {dates} are not consecutive days")
    if any(d.year != DB_YEAR for d in parsed):
        errors.append(f"dates {dates} outside {DB_YEAR} (such a request has date null)")
    return errors


@each_corpus
def test_dates_are_consecutive_and_as_long_as_the_trip(corpus):
    bad = [f"{_where(n, r)}: {e}" for n, r in _records(corpus) for e in _date_errors(r)]
    assert not bad, bad


@each_corpus
def test_places_are_spelled_as_in_the_database(corpus):
    cities, states = _database()
    bad = []
    for number, record in _records(corpus):
        org, dest, count = record["org"], record["dest"], record["visiting_city_number"]
        where = _where(number, record)
        if org is not None and org not in cities:
            bad.append(f"{where}: org {org!r} is not a database city")
        if dest is None:
            continue
        if count == 1 and dest in cities:
            continue  # one city (or a one-city state trip whose name is also a city)
        if dest not in states:
            kind = "a database city or state" if count == 1 else f"a database state ({count} cities)"
            bad.append(f"{where}: dest {dest!r} is not {kind}")
        elif count is None and record["days"] in CITY_COUNT_BY_DAYS:
            bad.append(f"{where}: a {record['days']}-day state trip has a conventional city count")
        elif count is not None and count > 1 and record["days"] is not None and count > record["days"]:
            bad.append(f"{where}: {count} cities in {record['days']} days")
    assert not bad, bad


@each_corpus
def test_the_corpus_is_large_enough_and_covers_every_class(corpus):
    records = _records(corpus)
    assert len(records) >= corpus.min_requests, f"{len(records)} requests, want at least {corpus.min_requests}"
    counts = collections.Counter(c for _, r in records for c in set(r.get("classes") or []))
    thin = {c: counts[c] for c in MAIN_CLASSES if counts[c] < corpus.min_per_main_class}
    assert not thin, f"classes with fewer than {corpus.min_per_main_class} requests: {thin}"


@each_corpus
def test_the_corpus_spreads_over_many_cities(corpus):
    places = {r[k] for _, r in _records(corpus) for k in ("org", "dest") if r[k] is not None}
    assert len(places) >= corpus.min_cities, f"{len(places)} distinct places, want at least {corpus.min_cities}"

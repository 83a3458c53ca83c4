"""tripsmt.planner.spec: parsing, validation messages, warnings, JSON round-trip, spec files."""

from __future__ import annotations

import json
import sqlite3

import pytest

from tripsmt.planner.errors import SpecError
from tripsmt.planner.spec import TripSpec, load_spec_file, load_specs, missing_places, numbered


def base(**over) -> dict:
    spec = {
        "org": "Alpha", "dest": "Beta", "days": 3, "visiting_city_number": 1,
        "date": ["2022-03-01", "2022-03-02", "2022-03-03"], "people_number": 2,
        "local_constraint": {"house rule": "pets", "cuisine": ["Chinese"], "room type": "entire room",
                             "transportation": "no flight"},
        "budget": 1500, "idx": 7, "query": "a trip", "level": "hard",
    }
    spec.update(over)
    return spec


def test_round_trip_travelplanner():
    data = base()
    spec = TripSpec.from_dict(data)
    assert spec.local_constraint.cuisine == ["Chinese"] and spec.destination_cities == ["Beta"]
    assert spec.to_dict() == data
    assert TripSpec.from_json(spec.to_json()) == spec


def test_round_trip_unsatchristmas_and_flight_rule_list():
    data = {
        "idx": 3, "org": "Dubai", "dest": ["Istanbul", "Paris"], "days": 5, "visiting_city_number": 2,
        "date": ["2023-12-24", "2023-12-25", "2023-12-26", "2023-12-27", "2023-12-28"], "people_number": 1,
        "local_constraint": {"flight rule": ["Emirates"], "airlines": None, "attraction_category": ["museum"]},
        "budget": 9000, "unsat_reason": ["airlines"],
    }
    spec = TripSpec.from_dict(data)
    assert spec.is_unsatchristmas
    # UnsatChristmas writes airline lists under "flight rule": they are read as airlines
    assert spec.local_constraint.airlines == ["Emirates"] and spec.local_constraint.flight_rule is None
    again = TripSpec.from_dict(spec.to_dict())
    assert again == spec and again.extra == {"unsat_reason": ["airlines"]}


def test_lenient_number_forms():
    spec = TripSpec.from_dict(base(budget="$1,500", days="3", people_number=2.0))
    assert spec.budget == 1500.0 and spec.days == 3 and spec.people_number == 2


@pytest.mark.parametrize(
    "over, needle",
    [
        ({"days": "three"}, "days must be an integer"),
        ({"budget": "lots"}, "budget must be a number"),
        ({"budget": 0}, "budget must be positive"),
        ({"people_number": 0}, "people_number must be at least 1"),
        ({"date": ["2022-03-01", "2022-03-03", "2022-03-04"]}, "not consecutive"),
        ({"date": ["2022-02-30", "2022-03-01", "2022-03-02"]}, "'2022-02-30' is not a valid ISO date"),
        ({"date": ["2022-03-01", "2022-03-02"]}, "date lists 2 days but days is 3"),
        ({"visiting_city_number": 3}, "cannot fit in 3 days"),
        ({"local_constraint": {"cuisine": ["Klingon"]}}, "unknown cuisine 'Klingon'"),
        ({"local_constraint": {"house rule": "juggling"}}, "unknown house rule"),
        ({"local_constraint": {"room type": "castle"}}, "unknown room type"),
        ({"local_constraint": {"transportation": "teleport"}}, "unknown transportation rule"),
        ({"local_constraint": {"wifi": True}}, "unknown keys: wifi"),
        ({"org": " "}, "org must be a city name"),
    ],
)
def test_validation_names_the_field(over, needle):
    with pytest.raises(SpecError) as err:
        TripSpec.from_dict(base(**over)).validate()
    assert needle in err.value.message


def test_missing_fields_and_non_objects():
    with pytest.raises(SpecError, match="lacks the fields: dest, budget"):
        TripSpec.from_dict({"org": "A", "days": 3, "date": [], "people_number": 1})
    with pytest.raises(SpecError, match="must be a JSON object"):
        TripSpec.from_dict([1, 2])
    with pytest.raises(SpecError, match="not valid JSON"):
        TripSpec.from_json("{oops")


def test_odd_length_is_warned_not_refused():
    spec = TripSpec.from_dict(base(days=4, date=["2022-03-01", "2022-03-02", "2022-03-03", "2022-03-04"]))
    with pytest.warns(UserWarning, match="days = 4"):
        notes = spec.validate()
    assert notes and "days = 4" in notes[0]


def test_validate_against_database(tiny_db):
    conn = sqlite3.connect(tiny_db)
    TripSpec.from_dict(base()).validate(conn)
    with pytest.raises(SpecError) as err:
        TripSpec.from_dict(base(dest="Betta")).validate(conn)
    assert "unknown city 'Betta' (dest)" in err.value.message and "Beta" in err.value.hint
    with pytest.raises(SpecError, match="org"):
        TripSpec.from_dict(base(org="Nowhere")).validate(conn)
    five = base(dest="Eastland", days=5, visiting_city_number=2,
                date=["2022-03-01", "2022-03-02", "2022-03-03", "2022-03-04", "2022-03-05"])
    TripSpec.from_dict(five).validate(conn)
    with pytest.raises(SpecError, match="unknown state"):
        TripSpec.from_dict({**five, "dest": "Atlantis"}).validate(conn)


def test_load_specs_formats(tmp_path):
    a, b = base(idx=1), base(idx=2, budget=900)
    lines = tmp_path / "q.jsonl"
    lines.write_text(json.dumps(a) + "\n\n" + json.dumps(b) + "\n")
    array = tmp_path / "q.json"
    array.write_text(json.dumps([a, b], indent=2))
    single = tmp_path / "one.json"
    single.write_text(json.dumps(a, indent=2))
    assert [s.idx for s in load_specs(lines)] == [1, 2]
    assert load_specs(array) == load_specs(lines)
    assert [s.idx for s in load_specs(single)] == [1]


def test_load_specs_errors_name_file_and_line(tmp_path):
    bad = tmp_path / "bad.jsonl"
    bad.write_text(json.dumps(base()) + "\n{not json}\n")
    with pytest.raises(SpecError, match=r"bad\.jsonl:2: query spec is not valid JSON"):
        load_specs(bad)
    with pytest.raises(SpecError, match="does not exist"):
        load_specs(tmp_path / "absent.jsonl")
    arr = tmp_path / "arr.json"
    arr.write_text(json.dumps([base(), {"org": "x"}]))
    with pytest.raises(SpecError, match=r"arr\.json: spec 2: query spec lacks"):
        load_specs(arr)


def test_docs_spec_example_is_a_valid_spec_on_the_demo():
    import re
    from pathlib import Path

    from tripsmt.planner.db import schema
    from tripsmt.planner.paths import demo_db

    text = (Path(__file__).resolve().parents[1] / "docs" / "spec.md").read_text(encoding="utf-8")
    example = re.search(r"```json\n(.*?)```", text, flags=re.S).group(1)
    spec = TripSpec.from_json(example)
    conn = schema.connect(demo_db())
    try:
        assert spec.validate(conn) == []
    finally:
        conn.close()
    assert spec.local_constraint.cuisine == ["Mexican"] and spec.local_constraint.room_type == "not shared room"


# ------------------------------------------------------------------ house rules
def test_house_rule_one_or_many_round_trips():
    one = TripSpec.from_dict(base())
    assert one.local_constraint.house_rules == ["pets"] and one.to_dict()["local_constraint"]["house rule"] == "pets"
    many = base(local_constraint={"house rule": ["pets", "children under 10"], "cuisine": None, "room type": None,
                                  "transportation": None})
    spec = TripSpec.from_dict(many)
    spec.validate()
    assert spec.local_constraint.house_rules == ["pets", "children under 10"]
    assert spec.to_dict() == many and TripSpec.from_json(spec.to_json()) == spec
    assert TripSpec.from_dict(base(local_constraint={})).local_constraint.house_rules == []


@pytest.mark.parametrize("rule, needle", [
    (["pets", "juggling"], "unknown house rule 'juggling'"),
    (["pets", 3], "'house rule': 3 is not a name"),
    ({"pets": True}, "'house rule' must be a text or a list of texts"),
    (7, "'house rule' must be a text or a list of texts"),
])
def test_each_house_rule_is_checked(rule, needle):
    with pytest.raises(SpecError) as err:
        TripSpec.from_dict(base(local_constraint={"house rule": rule})).validate()
    assert needle in err.value.message


# ------------------------------------------------------------------ numbers and types
@pytest.mark.parametrize("budget", [float("inf"), float("-inf"), float("nan"), "inf", "NaN", "1e999", 10**400])
def test_budget_must_be_finite(budget):
    with pytest.raises(SpecError, match="budget"):
        TripSpec.from_dict(base(budget=budget)).validate()


def test_infinity_and_nan_in_json_text_are_refused():
    text = json.dumps(base()).replace('"budget": 1500', '"budget": Infinity')
    with pytest.raises(SpecError, match="budget must be a finite number"):
        TripSpec.from_json(text)
    with pytest.raises(SpecError, match="budget must be a finite number"):
        TripSpec.from_json(text.replace("Infinity", "NaN"))


@pytest.mark.filterwarnings("ignore:days = 30")
def test_absurd_but_valid_values_are_accepted():
    dates = [f"2022-03-{d:02d}" for d in range(1, 31)]
    spec = TripSpec.from_dict(base(budget=1e9, people_number=100, days=30, date=dates))
    spec.validate()
    assert spec.budget == 1e9 and spec.people_number == 100 and spec.days == 30


@pytest.mark.parametrize("over, needle", [
    ({"local_constraint": {"cuisine": 5}}, "'cuisine' must be a list of texts"),
    ({"local_constraint": {"room type": ["entire room"]}}, "'room type' must be a text"),
    ({"local_constraint": {"airlines": "Emirates", "attraction_category": [1]}}, "1 is not a name"),
    ({"idx": [1]}, "idx must be an integer"),
    ({"idx": "seven"}, "idx must be an integer"),
    ({"query": 3}, "query must be a text"),
    ({"level": ["hard"]}, "level must be a text"),
    ({"days": "9" * 5000}, "days must be an integer"),
    ({"date": ["20220301", "20220302", "20220303"]}, "'20220301' is not a valid ISO date"),
    ({"date": ["2022-W09-2", "2022-03-02", "2022-03-03"]}, "is not a valid ISO date"),
    ({"date": [1, 2, 3]}, "1 is not a valid ISO date"),
    ({"local_constraint": "pets"}, "local_constraint must be an object"),
])
def test_wrong_types_are_spec_errors(over, needle):
    with pytest.raises(SpecError) as err:
        TripSpec.from_dict(base(**over)).validate()
    assert needle in err.value.message


def test_unsatchristmas_fields_need_an_unsatchristmas_database(tiny_db):
    conn = sqlite3.connect(tiny_db)
    with pytest.raises(SpecError, match=r"UnsatChristmas fields \(airlines\) but the database is a fixture"):
        TripSpec.from_dict(base(local_constraint={"airlines": ["Emirates"]})).validate(conn)


# ------------------------------------------------------------------ many specs
def test_numbered_fills_positions_and_refuses_duplicates():
    specs = [TripSpec.from_dict(base(idx=None)), TripSpec.from_dict(base(idx=5)), TripSpec.from_dict(base(idx=None))]
    assert [s.idx for s in numbered(specs, "q.jsonl")] == [1, 5, 3]
    assert specs[0].idx is None  # the originals are left alone
    with pytest.raises(SpecError, match="q.jsonl: queries 1 and 2 both have idx 1"):
        numbered([TripSpec.from_dict(base(idx=None)), TripSpec.from_dict(base(idx=1))], "q.jsonl")


def test_skip_bad_lines(tmp_path):
    path = tmp_path / "q.jsonl"
    path.write_text(json.dumps(base(idx=1)) + "\n[1]\n{oops\n" + json.dumps(base(idx=4)) + "\n")
    result = load_spec_file(path, skip_bad_lines=True)
    assert [s.idx for s in result.specs] == [1, 4]
    assert [w for w, _ in result.skipped] == [f"{path}:2", f"{path}:3"]
    assert "must be a JSON object" in result.skipped[0][1] and "not valid JSON" in result.skipped[1][1]
    with pytest.raises(SpecError, match=r"q\.jsonl:2"):
        load_spec_file(path)


@pytest.mark.parametrize("content, needle", [
    (None, "is a folder"), (b"\x00\x01\x02", "binary file"), (b"\xff\xfe{}", "not UTF-8"),
    (b"[" * 100_000 + b"]" * 100_000, "nested too deeply"),
])
def test_query_files_that_are_not_text(tmp_path, content, needle):
    path = tmp_path / "q.jsonl"
    if content is None:
        path.mkdir()
    else:
        path.write_bytes(content)
    with pytest.raises(SpecError, match=needle):
        load_specs(path)


def test_missing_places(tiny_db):
    conn = sqlite3.connect(tiny_db)
    specs = [TripSpec.from_dict(base()), TripSpec.from_dict(base(org="Kona", dest="Atlantis")),
             TripSpec.from_dict(base(dest="Eastland", visiting_city_number=2))]
    assert missing_places(specs, conn) == ["Atlantis", "Kona"]

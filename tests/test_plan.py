"""tripsmt.planner.plan: the plan container, plan files, and the text helpers the solver writes with."""

from __future__ import annotations

import json

import pytest

from tripsmt.planner import plan as pf
from tripsmt.planner.errors import PlanFormatError
from tripsmt.planner.verify.parse import from_to, name_city, read_leg


def test_format_place_and_attractions():
    assert pf.format_place("Coco Bambu", "Rockford") == "Coco Bambu, Rockford"
    assert pf.format_attractions([("A", "X"), ("B", "X")]) == "A, X;B, X;"
    assert pf.format_attractions([]) == "-"


def test_format_flight_matches_the_official_text():
    text = pf.format_flight("F3573659", "St. Petersburg", "Rockford", "15:40", "17:04")
    assert text == (
        "Flight Number: F3573659, from St. Petersburg to Rockford, Departure Time: 15:40, Arrival Time: 17:04"
    )
    assert pf.format_flight("F1", "A", "B", "5:05", 8 * 60 + 50).endswith("Departure Time: 05:05, Arrival Time: 08:50")
    uc = pf.format_flight("UC0010", "Paris", "London", "08:00", "09:00", airline="Air France")
    assert uc.endswith(", Airline: Air France")


def test_format_drive_matches_the_official_text():
    assert pf.format_drive("self-driving", "Kansas City", "Pensacola", "14 hours 2 mins", 1433.0, 71) == (
        "Self-driving, from Kansas City to Pensacola, duration: 14 hours 2 mins, distance: 1,433 km, cost: 71"
    )
    assert pf.format_drive("taxi", "Waco", "Killeen", "1 hour 0 mins", 98.5, 98).startswith("Taxi, from Waco to Killeen")
    assert "distance: 98.5 km" in pf.format_drive("Taxi", "A", "B", "1 hour", 98.5, 98)
    with pytest.raises(ValueError):
        pf.format_drive("bus", "A", "B", "1 hour", 1, 1)


def test_current_city():
    assert pf.current_city("A", "B") == "from A to B"
    assert pf.current_city("A") == "A"
    assert pf.current_city("A", "A") == "A"


def test_the_verifier_reads_what_plan_writes():
    """The verifier's parser (its own code) reads every helper's output back."""
    leg = read_leg(pf.format_flight("F1", "Minneapolis(Minnesota)", "Duluth", "7:00", "8:15", airline="X Air"))
    assert (leg.number, leg.origin, leg.destination, leg.dep_time, leg.arr_time, leg.airline) == (
        "F1", "Minneapolis", "Duluth", "07:00", "08:15", "X Air")
    d = read_leg(pf.format_drive("taxi", "A", "B", "2 hours 1 min", 1234.0, 1234))
    assert (d.mode, d.origin, d.destination, d.distance_km, d.cost) == ("Taxi", "A", "B", 1234, 1234)
    assert from_to(pf.current_city("A b", "C d")) == ("A b", "C d")
    assert name_city(pf.format_place("Peaceful, beautiful home", "Dallas")) == ("Peaceful, beautiful home", "Dallas")
    assert name_city(pf.format_generic_meal("Paris")) == (pf.GENERIC_MEAL, "Paris")
    assert name_city(pf.format_generic_stay("Paris")) == (pf.GENERIC_STAY, "Paris")


def test_save_and_load_plans(tmp_path):
    path = tmp_path / "plans.jsonl"
    plan = [{k: d if k == "days" else pf.NOTHING for k in pf.DAY_KEYS} for d in (1, 2)]
    assert pf.save_plans(path, [{"idx": 1, "plan": plan, "note": "kept"}, (2, None), (3, [{"days": 1}])]) == 3
    loaded = pf.load_plans(path)
    assert loaded == {1: plan, 2: None, 3: [{"days": 1}]}
    assert json.loads(path.read_text().splitlines()[0])["note"] == "kept"


def test_load_plans_by_position_and_errors(tmp_path):
    path = tmp_path / "p.jsonl"
    path.write_text('{"plan": null}\n\n{"plan": []}\n{"idx": "7", "plan": "garbage"}\n')
    assert pf.load_plans(path) == {1: None, 2: [], 7: "garbage"}
    path.write_text('{"idx": 1, "plan": null}\n{"idx": 1, "plan": null}\n')
    with pytest.raises(PlanFormatError, match="second plan for idx 1"):
        pf.load_plans(path)
    path.write_text("not json\n")
    with pytest.raises(PlanFormatError, match=":1: not valid JSON"):
        pf.load_plans(path)
    path.write_text("[1, 2]\n")
    with pytest.raises(PlanFormatError, match="JSON object"):
        pf.load_plans(path)
    with pytest.raises(PlanFormatError, match="does not exist"):
        pf.load_plans(tmp_path / "missing.jsonl")


def test_save_plans_is_atomic(tmp_path):
    path = tmp_path / "plans.jsonl"
    pf.save_plans(path, [(1, None)])

    def lines():
        yield (1, [{"days": 1}])
        raise KeyboardInterrupt  # Ctrl-C half way through

    with pytest.raises(KeyboardInterrupt):
        pf.save_plans(path, lines())
    assert pf.load_plans(path) == {1: None}  # the old file, whole
    assert [p.name for p in tmp_path.iterdir()] == ["plans.jsonl"]  # no temporary file left
    new = tmp_path / "new" / "plans.jsonl"
    with pytest.raises(TypeError):
        pf.save_plans(new, [(1, object())])  # not JSON: nothing is written at all
    assert not new.exists() and not new.parent.exists()  # not even the folder made for it


@pytest.mark.parametrize("content, needle", [
    (None, "is a folder"), (b"{\x00}", "binary file"), (b"\xff\xfe", "not UTF-8"),
    (b'{"idx": 1, "plan": ' + b"[" * 100_000 + b"]" * 100_000 + b"}", "RecursionError"),
    (b'{"idx": "' + b"9" * 500 + b'", "plan": null}', "idx must be an integer"),
])
def test_plan_files_that_cannot_be_read(tmp_path, content, needle):
    path = tmp_path / "p.jsonl"
    if content is None:
        path.mkdir()
    else:
        path.write_bytes(content)
    with pytest.raises(PlanFormatError, match=needle):
        pf.load_plans(path)

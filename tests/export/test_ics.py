"""The iCalendar export, read back with another library (``ical``) and checked against the plan."""

from __future__ import annotations

import json
import socket
from pathlib import Path

import pytest

from tests.export.readback import calendar_description, check_ics, read_ics
from tripsmt.planner.export import UnverifiedExport, formats, from_result, render, write_export
from tripsmt.planner.paths import choose_db
from tripsmt.planner.solve import solve_and_verify
from tripsmt.planner.spec import TripSpec

ROOT = Path(__file__).resolve().parents[2]


def demo_spec(name: str = "demo_trip.json", **changes) -> TripSpec:
    data = json.loads((ROOT / "examples" / name).read_text())
    data.update(changes)
    return TripSpec.from_dict(data)


def solved(spec: TripSpec, **kw) -> dict:
    result = solve_and_verify(spec, choose_db().path, **kw)
    assert result.status == "sat"
    return result.to_dict()


@pytest.fixture(scope="module")
def demo() -> dict:
    return solved(demo_spec())


#: plans of the bundled demo that between them have flights, drives, taxis, several cities,
#: untimed entries (TravelPlanner's rules) and no objective
DEMO_CASES = {
    "flights": dict(),
    "no flights": dict(local_constraint={"house rule": None, "cuisine": None, "room type": None,
                                         "transportation": "no flight"}, _rules="travelplanner"),
    "travelplanner rules": dict(_rules="travelplanner"),
    "any plan": dict(_prefer="any"),
    "cheapest": dict(_prefer="cheapest"),
}


def solved_case(case: str) -> dict:
    """The result JSON of one of :data:`DEMO_CASES`."""
    changes = dict(DEMO_CASES[case])
    kw = {"rules": changes.pop("_rules", "timeline"), "prefer": changes.pop("_prefer", None)}
    return solved(demo_spec(**changes), **kw)


@pytest.mark.parametrize("case", list(DEMO_CASES))
def test_every_event_read_back_matches_the_plan(case):
    data = solved_case(case)
    check_ics(render(from_result(data), "ics"), data)


def test_a_multi_city_plan_reads_back():
    data = solved(demo_spec("demo_trip_multi.json"))
    text = render(from_result(data), "ics")
    check_ics(text, data)
    assert len({e.uid for e in read_ics(text).events if e.categories == ["stay"]}) >= 2


def test_the_same_plan_gives_the_same_uids(demo):
    first = check_ics(render(from_result(demo), "ics"), demo)
    again = check_ics(render(from_result(json.loads(json.dumps(demo))), "ics"), demo)
    assert first == again
    other = dict(demo, plan=[dict(demo["plan"][0], breakfast="Somewhere, Denver"), *demo["plan"][1:]])
    assert set(first).isdisjoint(check_uids(other))


def check_uids(data: dict) -> set[str]:
    return {e.uid for e in read_ics(render(from_result(data), "ics")).events}


def test_flight_and_stay_carry_their_details(demo):
    cal = read_ics(render(from_result(demo), "ics"))
    flights = [e for e in cal.events if e.categories == ["flight"]]
    leg = demo["timeline"]["days"][0]["legs"][0]
    first = min(flights, key=lambda e: e.dtstart)
    assert leg["flight_number"] in first.summary and f"{leg['from']} → {leg['to']}" in first.summary
    assert leg["airline"] in first.description
    stay = next(e for e in cal.events if e.categories == ["stay"])
    assert "Entire home/apt" in stay.description or demo["timeline"]["stays"][0]["room_type"] in stay.description


def test_checks_catch_a_wrong_time(demo):
    """The read-back check can fail: a calendar with a flight an hour late is refused."""
    text = render(from_result(demo), "ics")
    leg = demo["timeline"]["days"][0]["legs"][0]
    h, m = leg["depart"].split(":")
    moved = text.replace(f"T{h}{m}00", f"T{int(h) - 1:02d}{m}00", 1)
    assert moved != text
    with pytest.raises(AssertionError):
        check_ics(moved, demo)


def test_unverified_plans_need_asking_and_say_so(demo, tmp_path):
    bad = json.loads(json.dumps(demo))
    bad["verified"] = False
    bad["verification"]["passed"] = False
    bad["verification"]["reasons"] = {"valid_cost": "over the budget"}
    doc = from_result(bad)
    with pytest.raises(UnverifiedExport):
        write_export(doc, tmp_path / "a.ics")
    assert not (tmp_path / "a.ics").exists()
    write_export(doc, tmp_path / "a.ics", unverified=True)
    desc = calendar_description(read_ics((tmp_path / "a.ics").read_text()))
    assert "NOT VERIFIED" in desc and "over the budget" in desc
    check_ics((tmp_path / "a.ics").read_text(), bad)


def test_export_opens_no_socket(demo, tmp_path, monkeypatch):
    def refuse(*a, **k):
        raise AssertionError("the export opened a socket")

    monkeypatch.setattr(socket, "socket", refuse)
    monkeypatch.setattr(socket, "create_connection", refuse)
    monkeypatch.setattr(socket, "getaddrinfo", refuse)
    for fmt in formats().values():  # every registered format
        write_export(from_result(demo), tmp_path / f"trip.{fmt.suffix}")
        assert (tmp_path / f"trip.{fmt.suffix}").stat().st_size > 0

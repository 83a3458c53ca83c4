"""The parsed request: provenance, missing vs uncertain, editing, the spec, JSON and rich output."""

from __future__ import annotations

import json

import pytest
from rich.console import Console
from tripsmt.planner.errors import SpecError
from tripsmt.planner.extract import FIELDS, parse_request

from .conftest import TODAY

FULL = ("Plan a 5-day trip for 3 from Atlanta to 2 cities in Florida, March 3-7 2026, budget $7,900, "
        "entire homes that allow parties, and we'd rather not fly")


def parse(db, text):
    return parse_request(text, db, today=TODAY)


def test_every_field_has_value_source_and_evidence(demo):
    r = parse(demo, FULL)
    assert set(r.fields) == set(FIELDS)
    assert r.missing == [] and r.problems == []
    f = r.fields["budget"]
    assert (f.value, f.source, f.evidence) == (7900, "extractor", "$7,900")
    assert r.fields["transportation"].evidence == "we'd rather not fly"
    assert r.fields["date"].value == ["2026-03-03", "2026-03-04", "2026-03-05", "2026-03-06", "2026-03-07"]
    spec = r.to_spec()
    assert spec.to_dict()["local_constraint"] == {
        "house rule": "parties", "cuisine": None, "room type": "entire room", "transportation": "no flight"}
    assert spec.validate(demo.conn) == []


def test_unstated_fields_are_missing_never_invented(demo):
    r = parse(demo, "We want to go from Chicago to Denver for 3 days.")
    assert r.missing == ["date", "people_number", "budget"]
    for name in r.missing:
        assert r.fields[name].value is None and r.fields[name].source is None
    with pytest.raises(SpecError) as err:
        r.to_spec()
    assert "dates (date)" in err.value.message and "budget" in err.value.message
    assert "for 2 people" in err.value.hint


def test_defaults_are_marked_and_uncertain(demo):
    r = parse(demo, "From Chicago, 5 days in Texas starting March 9, 2 people, $3,000")
    cities = r.fields["visiting_city_number"]
    assert (cities.value, cities.source, cities.uncertain) == (2, "default", True)
    assert "convention" in cities.note
    date = r.fields["date"]
    assert date.source == "default" and date.uncertain and date.value[0] == "2026-03-09"  # no year: the year rule
    assert set(r.uncertain) >= {"visiting_city_number", "date"}


def test_with_value_sets_a_field_and_rederives(demo):
    r = parse(demo, "A travel plan from Chicago to Denver starting March 16 2026, budget $1,500")
    assert r.missing == ["days", "date"]  # a travel plan that names no traveller: one, by default, to confirm
    assert (r.fields["people_number"].value, r.fields["people_number"].source) == (1, "default")
    r2 = r.with_value("days", 3).with_value("people_number", "2")
    assert r2.fields["people_number"].source == "user" and r2.fields["people_number"].value == 2
    assert r2.value("date") == ["2026-03-16", "2026-03-17", "2026-03-18"]
    assert r2.missing == [] and r2.to_spec().days == 3
    assert r.missing == ["days", "date"] and r.fields["people_number"].source == "default"  # the original is unchanged
    r3 = r2.with_value("days", 5)
    assert len(r3.value("date")) == 5
    r4 = r2.with_value("date", "2026-04-01")
    assert r4.value("date") == ["2026-04-01", "2026-04-02", "2026-04-03"] and r4.fields["date"].source == "user"
    assert r2.with_value("budget", "2.5k").value("budget") == 2500


def test_with_value_checks_values(demo):
    r = parse(demo, "Chicago to Denver")
    with pytest.raises(SpecError, match="not a city"):
        r.with_value("org", "Bostonn")
    with pytest.raises(SpecError, match="unknown room type"):
        r.with_value("room_type", "suite")
    with pytest.raises(SpecError, match="at least 1"):
        r.with_value("people_number", 0)
    with pytest.raises(SpecError, match="unknown field"):
        r.with_value("hotel", "x")
    assert r.with_value("org", "san antonio").value("org") == "San Antonio"
    assert r.with_value("house_rule", ["pets", "smoking"]).value("house_rule") == ["pets", "smoking"]


def test_per_person_budget_follows_the_traveller_count(demo):
    r = parse(demo, "Chicago to Denver, March 16-18 2026, about $600 each")
    assert r.value("budget") is None and "per person" in r.fields["budget"].note
    r2 = r.with_value("people_number", 3)
    assert r2.value("budget") == 1800 and r2.fields["budget"].derived


def test_setting_dest_recomputes_the_city_count_default(demo):
    r = parse(demo, "from Chicago, 5 days, March 2-6 2026, 2 people, $2,000, somewhere warm")
    assert r.value("dest") is None
    r2 = r.with_value("dest", "Texas")
    assert r2.value("visiting_city_number") == 2 and r2.fields["visiting_city_number"].source == "default"
    assert r.with_value("dest", "Denver").value("visiting_city_number") == 1


def test_to_dict_is_json(demo):
    r = parse(demo, FULL)
    d = json.loads(json.dumps(r.to_dict()))
    assert d["fields"]["budget"] == {"value": 7900.0, "source": "extractor", "evidence": "$7,900", "uncertain": False,
                                     "note": None, "derived": False, "missing": False}
    assert d["spec"]["budget"] == 7900 and d["missing"] == [] and d["mode"] == "extractor"


def test_rich_table_shows_where_each_value_came_from(demo):
    r = parse(demo, "From Boston to Denver, 5 days in March from the 2nd")
    console = Console(width=140, record=True)
    console.print(r)
    out = console.export_text()
    for word in ("field", "value", "from", "evidence", "missing", "text", "default", "Boston"):
        assert word in out
    assert "problem:" in out and "to confirm:" in out
    r2 = r.with_value("people_number", 2)
    console = Console(width=140, record=True)
    console.print(r2)
    assert " you " in console.export_text()


def test_empty_request_is_an_error(demo):
    with pytest.raises(SpecError, match="empty"):
        parse(demo, "   ")


def test_unknown_mode(demo):
    with pytest.raises(SpecError, match="mode"):
        parse_request("x", demo, mode="magic")
    with pytest.raises(SpecError, match="backend"):
        parse_request("Chicago to Denver", demo, mode="fused")


def test_several_house_rules_go_to_the_spec_or_fail_clearly(demo):
    r = parse(demo, "Chicago to Denver, March 16-18 2026, 2 people, $1,500, with our dog and our kids (4 and 6)")
    assert r.value("house_rule") == ["pets", "children under 10"]
    try:
        spec = r.to_spec()
    except SpecError as exc:  # a spec that holds one rule: the message says so
        assert "several house rules (pets, children under 10)" in exc.message
    else:  # a spec that holds several keeps them all
        assert spec.local_constraint.house_rule == ["pets", "children under 10"]
    assert r.with_value("house_rule", "pets").to_spec().local_constraint.house_rule == "pets"

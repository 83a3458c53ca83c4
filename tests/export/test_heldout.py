"""Slow: every plan of the 45 training and 60 dev queries (oracle spec, the TravelPlanner
database from ../shared) exported and read back.

* under tripsmt's default (timeline rules, the fastest objective): each plan to ``.ics`` and
  ``.md``, checked against its JSON (:mod:`tests.export.readback`: every flight and leg at its
  times, every meal, sight, stay and day, the total), and a second export gives the same UIDs;
* under TravelPlanner's rules, as a bench writes them: the plans as a bench ``--out`` file,
  each line exported by ``tripsmt export --idx`` (verified there against its query) and read back
  with ``ical``: one event per flight at the times of its text, one per drive or taxi leg, one
  stay per run of nights, every day, the verifier's total.
"""

from __future__ import annotations

import json
import re
from datetime import date, datetime, timedelta

import pytest
from typer.testing import CliRunner

from tests.export.readback import calendar_description, check_ics, check_markdown, money_words, read_ics
from tripsmt.cli.app import app
from tripsmt.planner.export import from_result, render
from tripsmt.planner.solve import solve_and_verify
from tripsmt.planner.spec import load_specs, numbered

pytestmark = [pytest.mark.slow, pytest.mark.shared]
SETS = ("train", "validation_dev")


def queries(shared, name):
    path = shared / "travelplanner" / "queries" / f"{name}.jsonl"
    return path, numbered(load_specs(path), path)


@pytest.mark.parametrize("name", SETS)
def test_default_plans_export_and_read_back(shared, shared_tp_db, name):
    _, specs = queries(shared, name)
    exported = 0
    for spec in specs:
        result = solve_and_verify(spec, shared_tp_db, timeout=60, alternatives=False)
        if result.status != "sat":
            continue
        data = json.loads(json.dumps(result.to_dict(), default=str))
        assert data["verified"], (spec.idx, data["verification"]["reasons"])
        doc = from_result(data)
        uids = check_ics(render(doc, "ics"), data)
        check_markdown(render(doc, "md"), data)
        assert check_ics(render(from_result(json.loads(json.dumps(data))), "ics"), data) == uids
        exported += 1
    assert exported >= len(specs) // 2, f"only {exported} of {len(specs)} queries had a plan to export"


FLIGHT = re.compile(r"Flight Number: ([^,]+), from .+?, Departure Time: (\d+:\d+), Arrival Time: (\d+:\d+)")


def _at(day: date, hhmm: str) -> datetime:
    h, m = map(int, hhmm.split(":"))
    return datetime(day.year, day.month, day.day, h, m)


@pytest.mark.parametrize("name", SETS)
def test_bench_lines_export_through_the_command(shared, shared_tp_db, name, tmp_path):
    path, specs = queries(shared, name)
    lines, results = [], {}
    for spec in specs:
        result = solve_and_verify(spec, shared_tp_db, timeout=60, rules="travelplanner", alternatives=False)
        if result.status == "sat" and result.verified:
            lines.append({"idx": spec.idx, "plan": result.plan})
            results[spec.idx] = (spec, result)
    plans = tmp_path / "plans.jsonl"
    plans.write_text("".join(json.dumps(line) + "\n" for line in lines))
    runner = CliRunner()
    assert len(results) >= len(specs) // 2
    for idx, (spec, result) in results.items():
        out = tmp_path / f"{idx}.ics"
        r = runner.invoke(app, ["export", str(plans), "--idx", str(idx), "--queries", str(path),
                                "--db", str(shared_tp_db), "--to", "ics", "--out", str(out)])
        assert r.exit_code == 0, (idx, r.output)
        cal = read_ics(out.read_text())
        events = list(cal.events)
        by_cat: dict[str, list] = {}
        for e in events:
            by_cat.setdefault(e.categories[0], []).append(e)
        dates = [date.fromisoformat(d) for d in spec.date]
        assert sorted(e.dtstart for e in by_cat["day"]) == dates
        flights, drives = [], 0
        for d, rec in zip(dates, result.plan):
            m = FLIGHT.search(str(rec.get("transportation")))
            if m:
                start, end = _at(d, m.group(2)), _at(d, m.group(3))
                flights.append((m.group(1).strip(), start, end if end > start else end + timedelta(days=1)))
            elif str(rec.get("transportation")).startswith(("Self-driving", "Taxi")):
                drives += 1
        got = sorted((re.search(r"Flight (\S+)", e.summary).group(1), e.dtstart, e.dtend)
                     for e in by_cat.get("flight", []))
        assert got == sorted(flights), idx
        assert len(by_cat.get("self-driving", [])) + len(by_cat.get("taxi", [])) == drives
        runs = []
        for d, rec in enumerate(result.plan):
            stay = rec.get("accommodation")
            if stay and stay != "-":
                if runs and runs[-1][0] == stay and runs[-1][2] == d - 1:
                    runs[-1][2] = d
                else:
                    runs.append([stay, d, d])
        stays = sorted(by_cat.get("stay", []), key=lambda e: e.dtstart)
        assert [(e.dtstart, e.dtend) for e in stays] == [(dates[a], dates[a] + timedelta(days=b - a + 1))
                                                         for _, a, b in runs]
        desc = calendar_description(cal)
        assert f"Total: {money_words(result.verdict.total_cost)}" in desc and "NOT VERIFIED" not in desc
        md = runner.invoke(app, ["export", str(plans), "--idx", str(idx), "--queries", str(path),
                                 "--db", str(shared_tp_db), "--to", "md"])
        assert md.exit_code == 0
        assert all(f"## Day {n} · " in md.stdout for n in range(1, len(result.plan) + 1))
        assert f"**Total: {money_words(result.verdict.total_cost)}**" in md.stdout

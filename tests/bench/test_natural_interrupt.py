"""Ctrl-C in ``bench travelplanner --input nl`` stops in the query it lands in (no wait for it)."""

from __future__ import annotations

import json
from pathlib import Path

import tripsmt.planner.pipeline as pipeline
from tripsmt.planner.bench.natural import run_natural
from tripsmt.planner.paths import demo_db
from tripsmt.planner.spec import TripSpec

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"



def test_an_interrupt_inside_a_query_stops_the_bench_with_what_was_done(monkeypatch):
    demo = json.loads((EXAMPLES / "demo_trip.json").read_text())
    specs = [TripSpec.from_dict(dict(demo, idx=i)) for i in (1, 2, 3)]
    real = pipeline.plan_request
    calls = []

    def plan(text, db, **kw):
        calls.append(text)
        if len(calls) == 2:  # Ctrl-C arrives while the second query is being planned
            raise KeyboardInterrupt
        return real(text, db, **kw)

    monkeypatch.setattr(pipeline, "plan_request", plan)
    result = run_natural(specs, demo_db(), backend=None)
    assert len(calls) == 2  # the third query never started
    assert [s.idx for s in result.solved] == [1] and result.not_run == [2, 3]
    assert result.partial and result.interrupted == "SIGINT"

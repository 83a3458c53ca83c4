"""tripsmt.planner.render: the provenance lines printed under a plan."""

from __future__ import annotations

from dataclasses import replace
from types import SimpleNamespace

from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.extract import parse_request
from tripsmt.planner.extract.fuse import MODEL_SUGGESTS
from tripsmt.planner.paths import demo_db
from tripsmt.planner.render import provenance_lines


def lines_for(request) -> list[str]:
    return [t.plain for t in provenance_lines(SimpleNamespace(request=request, program=None, stages={}))]


def test_notes_say_what_the_reading_could_not_hold_but_not_the_models_rejected_answers():
    req = parse_request("3 days from Chicago to Denver from 2022-03-10 for 2, $2,000, seafood, no taxis",
                        TravelDB(demo_db()))
    t = req.fields["transportation"]
    req.fields["transportation"] = replace(t, note=f"{t.note}; {MODEL_SUGGESTS} 'no flight' (0.40, below 0.9)")
    out = "\n".join(lines_for(req))
    assert "note (cuisine): 'seafood' is not one of the cuisines" in out
    assert "note (transport): 'taxis'" in out and MODEL_SUGGESTS not in out
    assert "the destination is a city" not in out  # a derived field's note
    assert "taken as read" not in out  # nothing uncertain


def test_uncertain_fields_are_named_until_confirmed():
    req = parse_request("3 days from Chicago to Denver from 2022-03-10 for 2, $2,000, we'd rather drive than fly",
                        TravelDB(demo_db()))
    assert 'taken as read, not confirmed: transport = no flight ("rather drive than fly")' in lines_for(req)
    assert not any("taken as read" in line for line in lines_for(req.confirmed()))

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
    req = parse_request("3 days from Chicago to Denver from 2022-03-10 for 2, $2,000, maybe we'd rather not fly",
                        TravelDB(demo_db()))
    assert 'taken as read, not confirmed: transport = no flight ("we\'d rather not fly")' in lines_for(req)
    assert not any("taken as read" in line for line in lines_for(req.confirmed()))


HOSTILE_TEXT = 'title = "\x1b]0;owned\x07"\nclear = "\x1b[2J\x9b2J"\nflip = "\u202eevil"\n'


def test_explain_escapes_the_models_code_and_errors_before_they_reach_a_terminal():
    """Rich passes escape sequences through: the model's code must not retitle the window, clear
    the screen or reorder what a reader sees, whatever the grammar admitted."""
    import io

    from rich.console import Console
    from tripsmt.planner.engine import SectionRun
    from tripsmt.planner.render import explain_program

    section = SectionRun(name="budget", source="reference", code="plan.cheapest()\n", steps=[],
                         attempts=[(HOSTILE_TEXT, "ApiError: no city '\x1b[31mred' in the database")])
    walls = {"network": {"stands": True, "how": "a new network namespace", "reason": None},
             "syscall_filter": {"stands": False, "how": None, "reason": "not x86_64"}}
    program = SimpleNamespace(sections=[section], walls=walls)
    out = io.StringIO()
    Console(file=out, force_terminal=True, color_system="truecolor", width=200).print(explain_program(program))
    for raw in ("\x1b]0;", "\x1b[2J", "\x9b", "\u202e", "\x1b[31mred"):
        assert raw not in out.getvalue(), repr(raw)
    plain = io.StringIO()
    Console(file=plain, width=200, color_system=None).print(explain_program(program))
    text = plain.getvalue()
    for shown in ("\\x1b]0;owned\\x07", "\\x1b[2J\\x9b2J", "\\u202eevil", "\\x1b[31mred"):
        assert shown in text, shown
    assert "sandbox walls: network stood; not standing: syscall filter (not x86_64)" in text


def test_explain_says_who_decided_each_section():
    """Forced, the model's choice (right or not, among how many programs), or the reference
    after the model's choice was refused - never 'the model's code' for a forced section."""
    import io

    from rich.console import Console
    from tripsmt.planner.engine import SectionRun
    from tripsmt.planner.render import explain_program

    runs = [SectionRun(name="budget", source="forced", code="plan.cheapest()\n", steps=[], programs=1),
            SectionRun(name="cities", source="model", code="x\n", steps=[], programs=12, asked=True, right=True),
            SectionRun(name="stays", source="model", code="x\n", steps=[], programs=20, asked=True, right=False),
            SectionRun(name="meals", source="reference", code="x\n", steps=[], programs=3, asked=True)]
    out = io.StringIO()
    Console(file=out, width=200, color_system=None).print(explain_program(SimpleNamespace(sections=runs, walls={})))
    text = out.getvalue()
    assert "## budget (forced: the grammar admits one program" in text
    assert "## cities (the model's choice of 12 programs, right," in text
    assert "## stays (the model's choice of 20 programs, not what the reference does," in text
    assert "## meals (reference: the model's choice of 3 programs was refused," in text

"""``tripsmt plan`` through CliRunner with no model (``--backend none``): the request's words to a
verified plan, missing details refused without a terminal, provenance in the JSON."""

from __future__ import annotations

import json

from typer.testing import CliRunner

from tripsmt.cli.app import app

runner = CliRunner()
REQUEST = "Plan 3 days from Chicago to Denver starting 2022-03-10 for 2 people, budget $2,000, no flights, Italian food"
#: without flights Chicago-Denver is a 20-hour drive: a plan under TravelPlanner's rules only
TP_RULES = ("--rules", "travelplanner")


def run(*args, input=None):
    return runner.invoke(app, ["plan", *map(str, args)], input=input)


def test_a_request_becomes_a_verified_plan_with_provenance():
    res = run(REQUEST, "--backend", "none", "--json", *TP_RULES)
    assert res.exit_code == 0, res.output
    out = json.loads(res.stdout)
    assert out["verified"] is True and out["status"] == "verified" and out["input"] == "natural language"
    assert out["verification"]["passed"] is True
    assert out["spec"]["org"] == "Chicago" and out["spec"]["local_constraint"]["transportation"] == "no flight"
    assert {f["source"] for f in out["parsed"]["fields"].values() if f["value"] is not None} == {"extractor"}
    assert [s["source"] for s in out["sections"]] == ["reference"] * 9
    assert not any("Flight Number" in d["transportation"] for d in out["plan"])
    assert set(out["stages_s"]) >= {"parse", "run", "solve", "verify"}


def test_the_table_view_says_verified_and_who_wrote_what():
    res = run(REQUEST, "--backend", "none", *TP_RULES)
    assert res.exit_code == 0, res.output
    assert "VERIFIED: every commonsense and hard check passes" in res.stdout
    assert "request: 9 from the text" in res.stdout and "by the reference (no model)" in res.stdout
    assert "NOT VERIFIED" not in res.stdout


def test_a_missing_detail_without_a_terminal_names_the_field():
    res = run("3 days from Chicago to Denver starting 2022-03-10, budget $2,000", "--backend", "none")
    assert res.exit_code == 2
    assert "travellers (people_number)" in res.stderr and "Traceback" not in res.output


def test_yes_takes_the_defaults_and_the_output_says_so(tmp_path):
    out_file = tmp_path / "trip.json"
    res = run("3 days from Chicago to Denver starting 2022-03-10", "--backend", "none", "--yes", "--out", out_file)
    assert res.exit_code == 0, res.output
    assert "one traveller" in res.stdout and "cheapest" in res.stdout
    saved = json.loads(out_file.read_text())
    assert saved["spec"]["budget"] is None and saved["spec"]["people_number"] == 1 and saved["verified"] is True


def test_yes_says_which_uncertain_fields_it_took_as_read():
    res = run("3 days from Chicago to Denver starting 2022-03-10 for 2 people, budget $2,000. Maybe we'd rather not fly.",
              "--backend", "none", "--yes", *TP_RULES)
    assert res.exit_code == 0, res.output
    assert 'taken as read, not confirmed: transport = no flight ("we\'d rather not fly")' in res.stdout
    # a comparison prefers without refusing: no rule, and the plan says what it did not take as a rule
    res = run("3 days from Chicago to Denver starting 2022-03-10 for 2 people, budget $2,000. We'd rather drive than fly.",
              "--backend", "none", "--yes", *TP_RULES)
    assert res.exit_code == 0 and "is a preference: are flights ruled" in res.stdout.replace("\n", " ")
    assert "taken as read" not in run(REQUEST, "--backend", "none", *TP_RULES).stdout  # nothing uncertain: no such line


def test_a_wish_the_spec_cannot_hold_is_said_in_the_plan_output():
    res = run(REQUEST + ", seafood too, and no taxis", "--backend", "none", *TP_RULES)
    assert res.exit_code == 0, res.output
    assert "note (cuisine): 'seafood' is not one of the cuisines" in res.stdout
    assert "note (transport): 'taxis'" in res.stdout
    assert "the destination is a city" not in res.stdout  # derived fields' notes stay in tripsmt parse


def test_an_unknown_city_is_a_clear_error():
    res = run("3 days from Chicago to Atlantis starting 2022-03-10 for 2, budget 2000", "--backend", "none", "--yes")
    assert res.exit_code == 2 and "Traceback" not in res.output
    assert "Atlantis" in res.stderr


def test_an_empty_request_and_stdin():
    assert run("   ", "--backend", "none").exit_code == 2
    res = run("-", "--backend", "none", "--json", *TP_RULES, input=REQUEST)
    assert res.exit_code == 0 and json.loads(res.stdout)["verified"] is True


def test_a_plan_only_travelplanners_rules_admit_is_offered_with_its_reason():
    # no flights, so two 20-hour drives: no plan under the timeline rules (the default), and the
    # output says which plan TravelPlanner's rules would give and what it breaks - never silently
    res = run(REQUEST, "--backend", "none", "--json")
    assert res.exit_code == 1, res.output
    out = json.loads(res.stdout)
    assert out["status"] == "unsat" and "daily_driving" in out["core"]
    offer = out["travelplanner_plan"]
    assert offer["verified"] and offer["rules"] == "travelplanner" and offer["plan"]
    assert "day 1: 20 h 28 min of self-driving (Chicago to Denver), more than 12 h in a day" in offer["reason"]
    table = run(REQUEST, "--backend", "none")
    assert "TravelPlanner's rules admit a plan" in table.stdout and "--rules travelplanner" in table.stdout


def test_no_plan_without_a_terminal_prints_the_reasons_and_exits_1():
    res = run("3 days from Chicago to Denver starting 2022-03-10 for 2 people, budget $100", "--backend", "none")
    assert res.exit_code == 1, res.output
    assert "no plan exists" in res.stdout and "budget" in res.stdout


def test_the_outputs_say_which_sandbox_walls_stood_and_what_the_budget_was():
    out = json.loads(run(REQUEST, "--backend", "none", "--json", *TP_RULES).stdout)
    assert out["walls"]["python_guard"]["stands"] is True
    assert set(out["walls"]) >= {"network", "filesystem", "unprivileged_user", "syscall_filter"}
    assert out["time_budget"]["seconds"] > 0 and out["time_budget"]["exhausted"] is False
    explained = run(REQUEST, "--backend", "none", "--explain", *TP_RULES)
    assert explained.exit_code == 0 and "sandbox walls: python guard" in explained.stdout


def test_ctrl_c_in_the_repair_dialogue_exits_130_as_repair_does(monkeypatch):
    import typer.testing

    from tripsmt.planner.repair import terminal

    def interrupted(self, prompt):
        raise KeyboardInterrupt

    monkeypatch.setattr(terminal.ConsoleIO, "ask", interrupted)
    monkeypatch.setattr(typer.testing._NamedTextIOWrapper, "isatty", lambda self: True, raising=False)  # a terminal
    res = runner.invoke(app, ["plan", "3 days from Chicago to Denver starting 2022-03-10 for 2 people, budget $100",
                              "--backend", "none", "--yes"])
    assert res.exit_code == 130, res.output


# ------------------------------------------------------------------ a person at the terminal
UNCERTAIN = "3 days from Chicago to Denver starting March 16 for 2 people, budget $2,000"  # no year: to confirm
TIGHT = "3 days from Chicago to Denver, March 16 2022, 2 people, budget $100, entire home, no flights"  # no plan


def ask(monkeypatch, *args, input):
    """``tripsmt plan`` as if a person typed ``input`` at a terminal."""
    import tripsmt.cli.plan as plan_cli

    monkeypatch.setattr(plan_cli, "stdin_is_terminal", lambda: True)
    return run(*args, "--backend", "none", input=input)


def test_ctrl_d_at_the_confirmation_ends_cleanly_with_exit_7(monkeypatch):
    res = ask(monkeypatch, UNCERTAIN, input="")
    assert res.exit_code == 7, res.output
    assert "stopped: the input ended at a question" in " ".join(res.output.split())
    assert "internal error" not in res.output and "EOFError" not in res.output


def test_an_endless_line_at_the_confirmation_is_the_end_of_input(monkeypatch, endless_stdin):
    res = ask(monkeypatch, UNCERTAIN, input=endless_stdin)
    assert res.exit_code == 7, res.output
    assert "stopped: the input ended at a question" in " ".join(res.output.split())


def test_declining_the_trip_is_not_bad_input(monkeypatch):
    res = ask(monkeypatch, UNCERTAIN, input="n\n")
    assert res.exit_code == 7, res.output
    assert "stopped: not planned: you said no" in " ".join(res.output.split())
    assert "error" not in res.output


def test_ctrl_d_in_the_repair_dialogue_ends_it_with_exit_1(monkeypatch):
    res = ask(monkeypatch, TIGHT, input="")
    assert res.exit_code == 1, res.output
    assert "input ended after 0 rounds; no plan" in " ".join(res.output.split())


def test_plan_saves_its_repair_dialogue_and_repair_resumes_it(monkeypatch, tmp_path):
    session = tmp_path / "s" / "session.json"
    res = ask(monkeypatch, TIGHT, "--save", session, input="I won't change the destination\n")
    assert res.exit_code == 1, res.output
    saved = json.loads(session.read_text())
    assert saved["locks"] == ["destination"] and len(saved["rounds"]) == 1 and saved["status"] == "eof"
    after = tmp_path / "s" / "after.json"  # a resumed session is read, never rewritten: --save says where it goes on
    res = runner.invoke(app, ["repair", "--resume", str(session), "--save", str(after)], input="yes\n")
    assert res.exit_code == 0, res.output
    saved = json.loads(after.read_text())
    assert saved["status"] == "solved" and len(saved["rounds"]) == 2
    assert saved["spec"]["dest"] == "Denver" and saved["spec"]["budget"] > 100  # the destination was kept


def test_save_to_a_folder_is_refused_before_any_work(tmp_path):
    res = run(TIGHT, "--backend", "none", "--save", tmp_path)
    assert res.exit_code == 2 and "--save" in res.output and "is a folder" in res.output


def test_the_progress_lines_say_forced_not_the_models_code_for_a_section_the_grammar_forces():
    res = run("Plan a 5-day trip for 3 people from Atlanta to 2 cities in Florida, March 16 to 20 2022, with a budget "
              "of $7,900. We need entire homes that allow parties.", "--backend", "stub", "--yes")  # a recorded request
    assert res.exit_code == 0, res.output
    lines = {ln.split(" s  ", 1)[-1].strip() for ln in res.stderr.splitlines() if "✓ code" in ln}
    assert "departure dates: forced (the grammar admits one program)" in lines, res.stderr
    assert "destination cities: the model's code" in lines, res.stderr

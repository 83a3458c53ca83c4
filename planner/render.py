"""Rich renderings of solver results, and the wording helpers the renderings share.

A solved trip renders in one of two views:

* **compact** (the default): one short block per day (where, how, meals, sights, stay, the
  day's cost), the total against the budget, and the verifier's checks in a line (each failing
  check with its reason): a 5-day plan fits a 40-line terminal;
* **full** (``tripsmt solve --full``): the verifier's own view, every entry of every day with
  its cost and every check with its reason.
"""

from __future__ import annotations

import re
from typing import Any

from rich import box
from rich.console import Group
from rich.markup import escape
from rich.table import Table
from rich.text import Text

from tripsmt.planner.clock import duration_words
from tripsmt.planner.plan import DAY_KEYS, MEALS, NOTHING

#: irregular plurals of the nouns tripsmt counts
_PLURALS = {"person": "people", "city": "cities", "query": "queries", "entry": "entries", "driving": "drives"}


def plural(n: int, noun: str, many: str | None = None) -> str:
    """``plural(1, "restaurant")`` -> ``"1 restaurant"``, ``plural(2, "city")`` -> ``"2 cities"``."""
    if n == 1:
        return f"{n:,} {noun}"
    return f"{n:,} {many or _PLURALS.get(noun) or noun + 's'}"


def money(x: float | None) -> str:
    if x is None:
        return "none (the cheapest trip)"
    x = float(x)
    return f"${x:,.0f}" if x.is_integer() else f"${x:,.2f}"


# ------------------------------------------------------------------ plan tables
def plan_table(plan: list[dict], title: str | None = None) -> Table:
    """A day-by-day table of a plan in TravelPlanner's format, without costs."""
    table = Table(title=title, show_lines=True, expand=True)
    table.add_column("day", justify="right", no_wrap=True)
    keys = [k for k in DAY_KEYS if k != "days"]
    for key in keys:
        table.add_column(key.replace("_", " "), overflow="fold")
    for rec in plan:
        table.add_row(str(rec.get("days", "?")), *[str(rec.get(k, "")) for k in keys])
    return table


#: how the compact view shortens a transportation entry: (pattern, template)
_TRAVEL = (
    (re.compile(r"Flight Number: (?P<n>[^,]+),.*?Departure Time: (?P<d>[\d:]+), Arrival Time: (?P<a>[\d:]+)"
                r"(?:, Airline: (?P<al>.+))?"), "flight {n} {d}–{a}"),
    (re.compile(r"(?P<mode>Self-driving|Taxi), .*?duration: (?P<t>[^,]+),.*?cost: (?P<c>[\d.]+)"), "{mode}, {t}"),
)


def _travel(text: str) -> str:
    for pattern, template in _TRAVEL:
        m = pattern.search(text)
        if m:
            return template.format(**{k: v or "" for k, v in m.groupdict().items()})
    return text


def _places(current_city: str) -> tuple[str, list[str]]:
    """``"from A to B"`` -> ``("A → B", ["A", "B"])``; ``"A"`` -> ``("A", ["A"])``."""
    m = re.fullmatch(r"from (.+?) to (.+)", current_city.strip())
    if m:
        return f"{m.group(1)} → {m.group(2)}", [m.group(1), m.group(2)]
    return current_city, [current_city]


def _name(entry: str, cities: list[str]) -> str:
    """``"Coco Bambu, Denver"`` -> ``"Coco Bambu"`` when Denver is one of the day's cities."""
    head, _, tail = entry.rpartition(", ")
    return head if head and tail.strip() in cities else entry


def _leg_times(timeline: Any, day: int) -> str:
    """``" 06:00–16:28"``: a drive's times from the plan's timeline (a flight's are in its text)."""
    days = (timeline or {}).get("days") or []
    entry = next((d for d in days if d.get("day") == day), None)
    for leg in (entry or {}).get("legs") or []:
        if leg.get("mode") != "flight":
            nxt = " next day" if leg.get("arrive_next_day") else ""
            return f" {leg.get('depart')}–{leg.get('arrive')}{nxt}"
    return ""


def compact_plan(verdict: Any, timeline: Any = None) -> Table:
    """The plan of a verdict, a block per day with the day's cost (the verifier's pricing) and, on
    travel days, the times (``timeline``: the plan's own, from the solver)."""
    per_day: dict[int, list[float | None]] = {}
    for line in verdict.costs:
        per_day.setdefault(line.day, []).append(line.amount)
    table = Table(box=box.SIMPLE_HEAD, show_edge=False, pad_edge=False, expand=False)
    table.add_column("day", justify="right", no_wrap=True)
    table.add_column("plan")
    table.add_column("cost", justify="right", no_wrap=True)
    for i, day in enumerate(verdict.records, 1):
        if not isinstance(day, dict):
            table.add_row(str(i), Text(f"not a day record: {day!r}", style="red"), "")
            continue
        where, cities = _places(str(day.get("current_city", "?")))
        text = Text(where, style="bold")
        travel = str(day.get("transportation", NOTHING))
        if travel != NOTHING:
            text.append(f" · {_travel(travel)}{_leg_times(timeline, i)}")
        details = []
        meals = [f"{m} {_name(str(day[m]), cities)}" for m in MEALS if str(day.get(m, NOTHING)) != NOTHING]
        if meals:  # each meal says which it is: "lunch Moksha, dinner Coco Bambu"
            details.append(", ".join(meals))
        sights = [_name(s.strip(), cities) for s in str(day.get("attraction", NOTHING)).split(";") if s.strip()]
        if sights and sights != [NOTHING]:
            details.append("see: " + "; ".join(sights))
        stay = str(day.get("accommodation", NOTHING))
        if stay != NOTHING:
            details.append("stay: " + _name(stay, cities))
        if details:
            text.append("\n" + " · ".join(details), style="default")
        amounts = per_day.get(i, [])
        if any(a is None for a in amounts):
            cost = Text("?", style="red")
        else:
            cost = Text(money(sum(amounts)) if amounts else "")  # type: ignore[arg-type]
        table.add_row(str(i), text, cost)
    total = verdict.total_cost
    if total is None:
        table.add_row("", Text("total: some costs are unknown", style="red"), Text("?", style="red"))
    else:
        style = "bold green" if verdict.budget is None or total <= verdict.budget else "bold red"
        table.add_row("", Text(f"total (budget {money(verdict.budget)})", style="bold"), Text(money(total), style=style))
    return table


def checks_line(verdict: Any) -> Group:
    """The verifier's checks in a line, plus a line per failing check with its reason."""
    from tripsmt.planner.verify import PAPER_NAMES

    results = verdict.checks
    counts = {s: sum(1 for r in results.values() if r.status == s) for s in ("pass", "fail", "n/a")}
    parts = [f"{counts['pass']} pass"]
    if counts["n/a"]:
        parts.append(f"{counts['n/a']} not applicable")
    if counts["fail"]:
        parts.append(f"{counts['fail']} FAIL")
    lines: list[Any] = [Text(f"{plural(len(results), 'check')}: " + ", ".join(parts),
                             style="red" if counts["fail"] else "")]
    for name, r in results.items():
        if r.status == "fail":
            lines.append(Text(f"  FAIL {PAPER_NAMES.get(name, name)} ({name}): {r.reason}", style="red"))
    if verdict.passed:
        lines.append(Text("VERIFIED: every commonsense and hard check passes", style="bold green"))
    else:
        lines.append(Text(f"NOT VERIFIED: {plural(counts['fail'], 'check')} fail", style="bold red"))
    return Group(*lines)


# ------------------------------------------------------------------ solve results
def render_result(result: Any, full: bool = False) -> Group:
    """A :class:`~tripsmt.planner.solve.SolveResult` for people (see the module docstring)."""
    spec = result.spec
    trip = f"{spec.org} → {spec.dest if isinstance(spec.dest, str) else ', '.join(spec.dest)}"
    head = (f"{trip}, {plural(spec.days, 'day')} from {spec.date[0]}, {plural(spec.people_number, 'traveller')}, "
            f"budget {money(spec.budget)}")
    parts: list = []
    if result.status == "sat":
        if result.verdict is not None:
            ok = result.verified
            mark = "[bold green]verified plan[/]" if ok else "[bold red]plan FAILED independent verification[/]"
            parts.append(Text.from_markup(f"{mark}: ") + Text(head))
            if full:
                parts.append(result.verdict)
            else:
                parts.append(compact_plan(result.verdict, result.timeline))
                parts.append(checks_line(result.verdict))
        else:
            parts.append(Text.from_markup("[yellow]plan (not verified)[/]: ") + Text(head))
            parts.append(plan_table(result.plan))
        for warning in result.warnings:
            parts.append(Text(f"warning: {warning}", style="yellow"))
        parts.extend(objective_lines(result))
        more = "" if full or result.verdict is None else "; --full shows every entry and check"
        parts.append(Text(f"{rules_words(result.rules)}; solved in {result.seconds:.2f} s{more}", style="dim"))
    elif result.status == "unsat":
        parts.append(Text.from_markup("[bold red]no plan exists[/]: ") + Text(head))
        title = "unsat core (minimal)" if result.core_minimal else "unsat core (shrunk within the time budget; may not be minimal)"
        table = Table("constraint", "why it cannot hold together with the others", title=title)
        for label in result.core:
            table.add_row(Text(label), Text(result.reasons.get(label, "")))
        parts.append(table)
        found = getattr(result, "travelplanner_plan", None)
        if found:
            parts.append(Text(f"TravelPlanner's rules admit a plan ({money(found['cost'])}, "
                              f"{duration_words(found['travel_minutes'] or 0)} on the way), {found['reason']}; "
                              "`--rules travelplanner` shows it", style="yellow"))
        parts.append(Text(f"{rules_words(result.rules)}; proved in {result.seconds:.2f} s", style="dim"))
    else:
        parts.append(
            Text.from_markup("[bold yellow]undecided[/]: ")
            + Text(f"the solver gave up after {result.seconds:.1f} s ({result.reason_unknown or 'unknown'}); "
                   "this is neither a plan nor a proof that none exists")
        )
    return Group(*parts)


def rules_words(rules: str) -> str:
    return "tripsmt's timeline rules" if rules == "timeline" else "TravelPlanner's rules"


def objective_lines(result: Any) -> list[Text]:
    """What the plan is best for, whether that is proven, and the trade-off: each alternative's
    best plan beside this one (computed by the solver)."""
    here = f"{money(result.cost)}, {(result.timeline or {}).get('travel') or duration_words(result.travel_minutes or 0)}"
    if result.objective == "any" or not result.objective_words:
        return [Text(f"this plan: {here} (the first plan found: no objective)", style="dim")]
    proof = "proven" if result.optimal else "the best found in time, not proven"
    lines = [Text(f"this plan: {here} - {result.objective}: {result.objective_words} ({proof})",
                  style="dim" if result.optimal else "yellow")]
    for alt in result.alternatives:
        name = f"the {alt['objective']} plan"
        if alt["same_as_plan"]:
            lines.append(Text(f"{name} is this one", style="dim"))
            continue
        proven = "" if alt["proven_optimal"] else " (best found in time)"
        lines.append(Text(f"{name}: {money(alt['cost'])} with {alt['travel']}{proven}; "
                          f"`--prefer {alt['objective']}`"))
    return lines


# ------------------------------------------------------------------ plan outcomes
SOURCE_WORDS = {"extractor": "from the text", "model": "from the model", "default": "defaults", "user": "from you"}


def provenance_lines(outcome: Any) -> list[Text]:
    """Who produced what: the request's fields by source, the program's sections by writer."""
    lines: list[Text] = []
    request = outcome.request
    if request is not None:
        counts: dict[str, list[str]] = {}
        from tripsmt.planner.extract.fuse import MODEL_SUGGESTS
        from tripsmt.planner.extract.request import LABELS

        for name, f in request.fields.items():
            if f.value is not None and f.source:
                counts.setdefault(f.source, []).append(LABELS.get(name, name))
        parts = []
        for source in ("extractor", "model", "user", "default"):
            if source in counts:
                names = counts[source]
                shown = "" if source == "extractor" else f" ({', '.join(names)})"
                parts.append(f"{len(names)} {SOURCE_WORDS[source]}{shown}")
        lines.append(Text("request: " + "; ".join(parts), style="dim"))
        for name, f in request.fields.items():
            if f.source == "default" and f.note:
                lines.append(Text(f"note: {f.note}", style="yellow"))
            elif f.note and f.source != "user" and not f.derived:  # what the reading needs you to know
                said = [x for x in f.note.split("; ") if not x.startswith(MODEL_SUGGESTS)]
                if said:
                    lines.append(Text(f"note ({LABELS.get(name, name)}): {'; '.join(said)}", style="yellow"))
        unconfirmed = [
            f"{LABELS.get(name, name)} = {', '.join(map(str, f.value)) if isinstance(f.value, list) else f.value}"
            + (f' ("{f.evidence}")' if f.evidence else "")
            for name, f in request.fields.items()
            if f.uncertain and f.value is not None and f.source not in ("user", "default")
        ]
        if unconfirmed:  # --yes, or no person to ask: say what was taken as read
            lines.append(Text("taken as read, not confirmed: " + "; ".join(unconfirmed), style="yellow"))
    program = outcome.program
    if program is not None:
        by_ref = [s for s in program.sections if s.source == "reference"]
        if outcome.backend == "none" or program.input == "reference":
            lines.append(Text(f"code: all {plural(len(program.sections), 'section')} by the reference (no model)", style="dim"))
        else:
            c = program.choices()
            failed = [s.name for s in by_ref if s.attempts]
            text = (f"code: {c['forced']} of {plural(len(program.sections), 'section')} forced by their grammars "
                    f"(one program each), {c['chosen']} chosen by the model ({outcome.backend}), "
                    f"{c['chosen_right']} of them as the reference would")
            if by_ref:
                text += f"; {len(by_ref)} by the reference"
                if failed:
                    text += f" (the model's code failed in: {', '.join(failed)})"
            lines.append(Text(text, style="dim"))
        if program.model_failure:
            lines.append(Text(f"model failure: {program.model_failure}; the reference program's answer is shown", style="yellow"))
    if outcome.stages:
        lines.append(Text("seconds: " + " · ".join(f"{k} {v:.2f}" for k, v in outcome.stages.items()), style="dim"))
    return lines


def _who_wrote(section: Any) -> str:
    """Who decided a section's code: its grammar (one program), the model's choice among the
    programs the grammar admits (and whether it was right), or the reference."""
    programs = getattr(section, "programs", None)
    among = f" of {int(programs)} programs" if isinstance(programs, (int, float)) and programs < float("inf") else ""
    decision = getattr(section, "decision", section.source)
    if decision == "forced":
        return "forced: the grammar admits one program"
    if decision == "chosen" and section.source != "model":
        return f"{section.source}: the model's choice{among} was refused"
    if decision == "chosen":
        right = {True: ", right", False: ", not what the reference does"}.get(getattr(section, "right", None), "")
        return f"the model's choice{among}{right}"
    return f"{section.source}: {decision}"


def explain_program(program: Any) -> Group:
    """Every section: its steps and code, who wrote it, and the model's failed attempts."""
    from rich.syntax import Syntax
    from tripsmt.planner.display import visible
    from tripsmt.planner.display import walls_summary

    # the model's code and errors are shown with every control character escaped (visible)
    parts: list = [Text(walls_summary(getattr(program, "walls", {})), style="dim")]
    for s in program.sections:
        parts.append(Text.from_markup(f"[bold]## {escape(s.name)}[/] [dim]({escape(_who_wrote(s))}, "
                                      f"{s.seconds:.2f} s)[/]"))
        for code, error in s.attempts:
            parts.append(Text(f"  the model wrote (refused: {visible(error)}):", style="yellow"))
            parts.append(Syntax(visible(code.rstrip()), "python", theme="ansi_dark", background_color="default"))
        parts.append(Syntax(visible(s.code.rstrip()), "python", theme="ansi_dark", background_color="default"))
    return Group(*parts)


def render_outcome(outcome: Any, full: bool = False, explain: bool = False) -> Group:
    """A :class:`~tripsmt.planner.pipeline.Outcome`: the plan (or why none), then who produced what."""
    parts: list = []
    if explain and outcome.request is not None:
        parts.append(outcome.request)
    if explain and outcome.program is not None:
        parts.append(explain_program(outcome.program))
    if outcome.result is not None:
        parts.append(render_result(outcome.result, full=full))
    if outcome.explanation:
        parts.append(Text("why:", style="bold"))
        parts.extend(Text(f"  • {x.text}") for x in outcome.explanation)
    parts.extend(provenance_lines(outcome))
    return Group(*parts)

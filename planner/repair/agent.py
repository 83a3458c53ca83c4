"""The model's bounded part of the repair loop (the paper's ReAct step, with the solver in charge).

:class:`RepairAgent` shows the model the request, the reasons (unless the "no reason" ablation)
and the menu of *solver-checked* changes, and lets it act, one action a line, under a grammar:
an info-tool call (:mod:`tripsmt.planner.repair.tools`: FlightCheck, DrivingCheck, … for
TravelPlanner; FlightSearch, AirlineSearch, AttractionSearch, CategorySearch for UnsatChristmas),
``Analyze[text]``, or ``Suggest[n]`` with ``n`` one of the menu's numbers - the grammar admits
no other number, so the model can rank the solver's options but never invent one. Tool results
are fed back as observations; after ``max_steps`` actions without a choice the rules' order
stands. :meth:`RepairAgent.propose` is the "no solver" ablation's free mode, where the model's
``Suggest[...]`` text is read like a user's own change.
"""

from __future__ import annotations

import json
import re
import time
from dataclasses import dataclass, field
from typing import Any

from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.llm.base import Grammar, Prompt
from tripsmt.planner.llm.grammar import build, chars, choice, opt, rep, seq
from tripsmt.planner.repair.prompts import examples, render
from tripsmt.planner.repair.suggest import Change, Suggestion
from tripsmt.planner.spec import TripSpec
from tripsmt.planner.repair.tools import call_info_tool, describe_tools, tools_for_kind

_ACTION = re.compile(r"^\s*([A-Za-z]+)\[(.*)\]\s*$", re.DOTALL)


#: longest argument and longest free text an action may hold (bounded: the decoder stops there)
ARG_CHARS, TEXT_CHARS = 60, 160


def action_grammar(tool_names: list[str], options: int | None) -> Grammar:
    """One action: a tool call, ``Analyze[…]``, or ``Suggest[n]`` with n in 1..options
    (``options=None``: free text inside ``Suggest[…]``, the no-solver mode). Built with the
    project's grammar builders, so it is validated and regular."""
    arg = rep(chars("^\\[\\],\\n"), 1, ARG_CHARS)
    text = rep(chars("^\\[\\]\\n"), 1, TEXT_CHARS)
    args = seq(arg, rep(seq(",", opt(" "), arg), 0, 3))
    actions = [seq(f"{n}[", args, "]") for n in tool_names]
    actions.append(seq("Analyze[", text, "]"))
    if options is None:
        actions.append(seq("Suggest[", text, "]"))
    else:
        actions.append(seq("Suggest[", choice([str(i) for i in range(1, options + 1)]), "]"))
    return build(f"repair-action-{options if options is not None else 'free'}", choice(actions))


def grounded(text: str, seen: str, names: list[str]) -> bool:
    """Is every number and every place named in ``text`` in what the model was shown (``seen``)?
    A small model copies its examples; a note that names what it never saw is not shown."""
    if not text.strip():
        return False
    flat = seen.replace(",", "")
    for num in re.findall(r"\d[\d,]*(?:\.\d+)?", text):
        if num.replace(",", "") not in flat:
            return False
    for name in names:
        if re.search(r"(?<!\w)" + re.escape(name) + r"(?!\w)", text) and name not in seen:
            return False
    return True


@dataclass
class Step:
    action: str
    observation: str = ""

    def to_dict(self) -> dict[str, str]:
        return {"action": self.action, "observation": self.observation}


@dataclass
class AgentResult:
    order: list[int]  # indices into the options, best first
    chose: int | None  # 0-based index the model picked, None if it did not
    analysis: str = ""
    grounded: bool = False  # every number and place in the analysis was in what the model saw
    steps: list[Step] = field(default_factory=list)
    seconds: float = 0.0
    stopped: str = ""  # why the model's turn ended: "suggest", "steps", "error: …"

    def to_dict(self) -> dict[str, Any]:
        return {"order": self.order, "chose": self.chose, "analysis": self.analysis, "grounded": self.grounded,
                "steps": [s.to_dict() for s in self.steps], "seconds": round(self.seconds, 3), "stopped": self.stopped}


class RepairAgent:
    def __init__(self, backend: Any, db: TravelDB, *, kind: str, max_steps: int = 6, max_tokens: int = 64):
        self.backend = backend
        self.db = db
        self.kind = "unsatchristmas" if kind == "unsatchristmas" else "travelplanner"
        self.max_steps = max_steps
        self.max_tokens = max_tokens
        self.tools = {t.name: t for t in tools_for_kind(self.kind)}

    def _context(self, spec: TripSpec) -> dict[str, Any]:
        trips = examples("repair/trips.json")[self.kind]
        request = {k: v for k, v in spec.to_dict().items() if k not in ("query", "level", "unsat_number", "unsat_reason")}
        return {"trip_rules": trips["rules"], "allowed": trips["allowed"], "tools": describe_tools(list(self.tools.values())),
                "max_steps": self.max_steps, "request": json.dumps(request, ensure_ascii=False)}

    def _act(self, template: str, context: dict[str, Any], grammar: Grammar, steps: list[Step]) -> tuple[str, str, str]:
        text = render(f"repair/{template}.j2", **context, steps=[s.to_dict() for s in steps])
        out = self.backend.complete(Prompt(f"repair/{template}", text), grammar=grammar, max_tokens=self.max_tokens,
                                    stop=("\n",))
        action = out.text.strip().splitlines()[0].strip() if out.text.strip() else ""
        m = _ACTION.match(action)
        if m is None:
            return action, "", ""
        return action, m.group(1), m.group(2).strip()

    def _tool(self, action: str) -> str:
        return call_info_tool(self.db, action, self.tools).text

    def run(self, spec: TripSpec, reasons: list[str] | None, options: list[Suggestion]) -> AgentResult:
        """Let the model pick among ``options`` (each already solver-checked)."""
        start = time.perf_counter()
        n = len(options)
        context = self._context(spec) | {
            "with_reasons": reasons is not None, "reasons": reasons or [],
            "examples": examples("repair/agent_examples.json")[self.kind],
            "options": [f"{o.text} ({o.cost_text()})" for o in options],
        }
        grammar = action_grammar(list(self.tools), n)
        steps: list[Step] = []
        analysis, chose, stopped = "", None, "steps"
        for _ in range(self.max_steps):
            action, name, arg = self._act("agent", context, grammar, steps)
            if name == "Suggest" and arg.isdigit() and 1 <= int(arg) <= n:
                chose, stopped = int(arg) - 1, "suggest"
                steps.append(Step(action))
                break
            if name == "Analyze":
                analysis = arg
                steps.append(Step(action))
            elif name in self.tools:
                steps.append(Step(action, self._tool(action)))
            else:
                steps.append(Step(action, f"Error: write one action: a tool call, Analyze[...] or Suggest[1-{n}]"))
        order = list(range(n))
        if chose is not None:
            order.remove(chose)
            order.insert(0, chose)
        seen = "\n".join([context["request"], *context["reasons"], *context["options"]]
                         + [st.observation for st in steps])
        ok = grounded(analysis, seen, self.db.city_names() + self.db.state_names())
        return AgentResult(order, chose, analysis, ok, steps, time.perf_counter() - start, stopped)

    def propose(self, spec: TripSpec) -> tuple[list[Change], dict[str, Any]]:
        """The no-solver mode: the model's own changes, read like a user's words."""
        from tripsmt.planner.repair.reply import read_reply

        start = time.perf_counter()
        context = self._context(spec) | {"examples": examples("repair/propose_examples.json")[self.kind]}
        grammar = action_grammar(list(self.tools), None)
        steps: list[Step] = []
        changes: list[Change] = []
        for _ in range(self.max_steps):
            action, name, arg = self._act("propose", context, grammar, steps)
            if name == "Suggest":
                steps.append(Step(action))
                for part in arg.split(";"):
                    reply = read_reply(part, spec=spec, options=0, db=self.db)
                    changes += [c for c in reply.changes if all(c.group != d.group for d in changes)]
                break
            if name in self.tools:
                steps.append(Step(action, self._tool(action)))
            else:
                steps.append(Step(action, "" if name == "Analyze" else "Error: write one action"))
        return changes, {"steps": [s.to_dict() for s in steps], "seconds": time.perf_counter() - start}

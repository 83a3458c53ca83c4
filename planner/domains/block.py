"""Block picking: choose ``pick`` different blocks whose colour is one of the required colours,
maximising their total score (the paper's Section 5.2.3; 10 blocks in its 25 scenarios).

Scenario (the paper's JSON): ``block_number`` (how many blocks the scene has), ``score[i]`` and
``colors[i]`` (an index into red, yellow, black, pink, blue) of block ``i``, ``color`` the
required colour names; optional ``pick`` (default 10).

Program: ``blocks = BlockSearch.run([...colours])`` / ``picked = blocks.pick(10)`` /
``maximize(blocks.total_score(picked))``. Checker: the best ``pick`` blocks are the
highest-scoring candidates (an exchange argument), so sorting the candidates' scores gives the
optimum; the answer must be ``pick`` distinct blocks of the required colours with that total.
"""

from __future__ import annotations

import json
from dataclasses import dataclass

from tripsmt.planner.domains.base import (
    INFEASIBLE, OPTIMAL, Answer, Check, ProgramCalls, ProgramDomain, SectionSpec, int_list, names_stated, need,
    numbers_of, objective_section, sep_list, words_of,
)
from tripsmt.planner.errors import SpecError
from tripsmt.planner.llm.grammar import build, choice, lit, opt, seq

COLORS = ("red", "yellow", "black", "pink", "blue")
DEFAULT_PICK = 10


@dataclass(frozen=True)
class BlockSpec:
    scores: tuple[int, ...]  # score of block i
    colors: tuple[str, ...]  # colour name of block i
    required: tuple[str, ...]  # the colours a picked block may have
    pick: int  # how many different blocks to pick

    def to_json(self) -> dict:
        return {"block_number": len(self.scores), "score": list(self.scores),
                "colors": [COLORS.index(c) for c in self.colors], "color": list(self.required), "pick": self.pick}


def load(query) -> BlockSpec:
    n = need(query, "block_number", "block")
    if isinstance(n, bool) or not isinstance(n, int) or n < 1:
        raise SpecError(f"block_number is {n!r}, not a positive integer")
    scores = int_list(need(query, "score", "block"), "score")
    colors = int_list(need(query, "colors", "block"), "colors", lo=0, hi=len(COLORS) - 1)
    if len(scores) != n or len(colors) != n:
        raise SpecError(f"block_number is {n} but there are {len(scores)} scores and {len(colors)} colours",
                        hint="score[] and colors[] have one entry per block")
    required = need(query, "color", "block")
    if not isinstance(required, list) or not required:
        raise SpecError("color must be a non-empty list of colour names", hint=f"colours: {', '.join(COLORS)}")
    for c in required:
        if c not in COLORS:
            raise SpecError(f"unknown colour {c!r}", hint=f"colours: {', '.join(COLORS)}")
    pick = query.get("pick", DEFAULT_PICK)
    if isinstance(pick, bool) or not isinstance(pick, int) or pick < 1:
        raise SpecError(f"pick is {pick!r}, not a positive integer")
    return BlockSpec(tuple(scores), tuple(COLORS[c] for c in colors), tuple(dict.fromkeys(required)), pick)


# --------------------------------------------------------------------------------------------
# the tools (run in the sandbox's child process: the encoder side)


def namespace(args: dict):
    """The sandbox factory: ``BlockSearch`` and ``maximize``/``minimize`` over one problem."""
    from tripsmt.planner.domains.integer_program import IntegerProgram, linear_sum

    spec = load(args["scenario"])
    problem = IntegerProgram()
    calls = ProgramCalls()

    class Picked:
        """The blocks chosen by ``pick``: one variable per candidate (read-only)."""

        def __init__(self, blocks, xs):
            self._blocks, self._xs = blocks, tuple(xs)

        @property
        def xs(self):
            return self._xs

    class Blocks:
        """Candidate blocks: ``ids`` and ``scores`` of the blocks of the requested colours (read-only)."""

        def __init__(self, colors):
            self._colors = tuple(colors)
            self._ids = tuple(i for i, c in enumerate(spec.colors) if c in colors)
            self._scores = tuple(spec.scores[i] for i in self._ids)

        @property
        def colors(self):
            return self._colors

        @property
        def ids(self):
            return self._ids

        @property
        def scores(self):
            return self._scores

        def __len__(self):
            return len(self._ids)

        def pick(self, count, distinct=True):
            """Choose ``count`` blocks among the candidates (each at most once unless
            ``distinct=False``)."""
            if isinstance(count, bool) or not isinstance(count, int) or count < 1:
                raise ValueError(f"pick needs a positive whole number of blocks, not {count!r}")
            calls.note("pick", {"count": count, "distinct": bool(distinct)})
            names = [f"pick[{i}]" for i in self._ids]
            if distinct:
                xs = [problem.binary(n) for n in names]
            else:
                xs = [problem.var(n, lo=0, hi=count, integral=True) for n in names]
            problem.require(linear_sum(xs) == count, "pick",
                            f"{count} different blocks are needed but only {len(self._ids)} have the colour "
                            f"{' or '.join(self._colors)}" if distinct else f"pick {count} blocks")
            picked = Picked(self, xs)
            problem.output("blocks", lambda v: [i for i, n in zip(self._ids, names) for _ in range(int(v[n]))])
            return picked

        def total_score(self, picked):
            """The summed score of the picked blocks."""
            if not isinstance(picked, Picked) or picked._blocks is not self:
                raise ValueError("total_score needs the result of this candidate list's pick(...)")
            return calls.name(linear_sum(s * x for s, x in zip(self._scores, picked._xs)), "total_score(picked)")

    class BlockSearchTool:  # injected as an instance: the sandbox refuses attributes of classes
        def run(self, colors):
            """The blocks whose colour is one of ``colors``, with their scores."""
            if not isinstance(colors, list) or not colors or not all(isinstance(c, str) for c in colors):
                raise ValueError("BlockSearch.run needs a list of colour names, e.g. [\"red\", \"blue\"]")
            unknown = [c for c in colors if c not in COLORS]
            if unknown:
                raise ValueError(f"unknown colour {unknown[0]!r}; the colours are {', '.join(COLORS)}")
            calls.note("BlockSearch.run", sorted(set(colors)))
            return Blocks(list(dict.fromkeys(colors)))

    names = {"BlockSearch": BlockSearchTool(), **calls.goals(problem)}
    return names, {**calls.finishers(), "solve": lambda namespace, timeout=60.0: problem.finish(timeout)}


# --------------------------------------------------------------------------------------------
# the independent checker: plain Python over the scenario, sharing nothing with the tools


def independent_check(spec: BlockSpec, answer: Answer) -> Check:
    method = "the highest-scoring candidates (sorting; exchange argument)"
    candidates = sorted((s for s, c in zip(spec.scores, spec.colors) if c in spec.required), reverse=True)
    feasible = len(candidates) >= spec.pick
    optimum = float(sum(candidates[: spec.pick])) if feasible else None

    def verdict(passed, reason, value=None):
        return Check(passed, reason, feasible=feasible, optimum=optimum, value=value, method=method)

    if answer.status == INFEASIBLE:
        if feasible:
            return verdict(False, f"called infeasible, but {len(candidates)} blocks have a required colour")
        return verdict(True, f"infeasible indeed: only {len(candidates)} blocks have a required colour")
    if answer.status != OPTIMAL:
        return verdict(False, f"no optimal plan ({answer.status})")
    picked = answer.solution.get("blocks")
    if not isinstance(picked, list) or not all(isinstance(b, int) and 0 <= b < len(spec.scores) for b in picked):
        return verdict(False, "the answer's block ids are not blocks of the scene")
    value = float(sum(spec.scores[b] for b in picked))
    if len(set(picked)) != len(picked):
        return verdict(False, "a block is picked more than once", value)
    if len(picked) != spec.pick:
        return verdict(False, f"{len(picked)} blocks picked, {spec.pick} required", value)
    wrong = [b for b in picked if spec.colors[b] not in spec.required]
    if wrong:
        return verdict(False, f"block {wrong[0]} is {spec.colors[wrong[0]]}, not a required colour", value)
    if not feasible or value != optimum:
        return verdict(False, f"total score {value:g}, the best is {optimum:g}", value)
    return verdict(True, f"{spec.pick} distinct blocks of the required colours, score {value:g} = the optimum", value)


# --------------------------------------------------------------------------------------------
# the program: its sections as data (steps in prompts/domains/block/steps.toml)


def _colors_code(spec: BlockSpec) -> str:
    return "[" + ", ".join(f'"{c}"' for c in spec.required) + "]"


TABLE = [
    SectionSpec(
        "blocks",
        code=lambda s: f"blocks = BlockSearch.run({_colors_code(s)})\n",
        grammar=lambda s, steps: build("block/blocks", seq(
            lit("blocks = BlockSearch.run(["), sep_list(words_of(COLORS, steps), len(names_stated(COLORS, steps))),
            lit("])\n"))),
    ),
    SectionSpec(
        "pick",
        code=lambda s: f"picked = blocks.pick({s.pick})\n",
        grammar=lambda s, steps: build("block/pick", seq(
            lit("picked = blocks.pick("), numbers_of(steps[:1]),
            opt(seq(lit(", distinct="), choice(["True", "False"]))), lit(")\n"))),
    ),
    objective_section("block", "maximize", "blocks.total_score(picked)"),
]


class BlockDomain(ProgramDomain):
    name = "block"
    title = "Block picking"
    names = ("BlockSearch", "maximize", "minimize")

    def context(self, spec: BlockSpec) -> dict:
        query = {"block_number": len(spec.scores), "color": list(spec.required), "pick": spec.pick}
        return {"colors": list(spec.required), "pick": spec.pick, "blocks": len(spec.scores),
                "summary": json.dumps(query)}

    def read_solution(self, solution: dict) -> dict:
        return {"blocks": [int(b) for b in solution["blocks"]]}


DOMAIN = BlockDomain()

"""Travelling salesman (open path): visit every city once, in the order that makes the total
distance of the legs smallest; there is no way back to the first city, so ``n`` cities make
``n - 1`` legs.

Scenario: the paper's list of ``[x, y]`` city coordinates, or ``{"cities": [[x, y], …]}``.
Distances are Euclidean.

Program: ``dist = DistanceSearch.run()`` / ``route = dist.path(legs=9)`` /
``minimize(dist.length(route))``. ``path`` makes one 0/1 variable per ordered pair of cities (plus
a start and an end for each city), every city entered and left once; a route that falls apart
into separate loops is cut off lazily (subtour constraints). Checker: Held-Karp dynamic
programming over subsets of cities, in floating point.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from types import MappingProxyType

from tripsmt.planner.domains.base import (
    INFEASIBLE, OPTIMAL, Answer, Check, ProgramCalls, ProgramDomain, SectionSpec, close, fixed_section, lines_with,
    numbers_of, objective_section, path_length, points,
)
from tripsmt.planner.errors import SpecError
from tripsmt.planner.llm.grammar import build, lit, seq

#: Held-Karp's table has 2^n · n entries: keep the checker (and the search) within reach
MAX_CITIES = 16


@dataclass(frozen=True)
class TSPSpec:
    cities: tuple[tuple[float, float], ...]

    def to_json(self) -> dict:
        return {"cities": [list(c) for c in self.cities]}


def load(query) -> TSPSpec:
    raw = query.get("cities") if isinstance(query, dict) else query
    if raw is None:
        raise SpecError('a tsp scenario is a list of [x, y] city coordinates or {"cities": [...]}')
    cities = points(raw, "cities", min_len=2)
    if len(cities) > MAX_CITIES:
        raise SpecError(f"{len(cities)} cities: at most {MAX_CITIES} are supported",
                        hint="the exact checker's table grows as 2^n")
    return TSPSpec(tuple(cities))


def _distance(a, b) -> float:
    return math.hypot(a[0] - b[0], a[1] - b[1])


# --------------------------------------------------------------------------------------------
# the tools (run in the sandbox's child process: the encoder side)


def namespace(args: dict):
    """The sandbox factory: ``DistanceSearch`` and ``minimize``/``maximize``."""
    import z3
    from tripsmt.planner.domains.integer_program import IntegerProgram, linear_sum

    spec = load(args["scenario"])
    n = len(spec.cities)
    problem = IntegerProgram()
    calls = ProgramCalls()
    HOME = n  # the extra node an open path starts from and ends at

    class Route:
        """A route made by ``path``: its legs' 0/1 variables, read-only."""

        def __init__(self, edges, closed):
            self._edges, self._closed = edges, closed  # (i, j) -> variable; HOME is i or j for the ends

        @property
        def edges(self):
            """(i, j) -> the 0/1 variable of the leg from city i to city j (a read-only view)."""
            return MappingProxyType(self._edges)

        @property
        def closed(self):
            return self._closed

    class Distances:
        """Distances between the cities (0 … n-1)."""

        def get(self, a, b):
            for c in (a, b):
                if isinstance(c, bool) or not isinstance(c, int) or not 0 <= c < n:
                    raise TypeError(f"cities are numbered 0 to {n - 1}, not {c!r}")
            return _distance(spec.cities[a], spec.cities[b])

        def path(self, legs):
            """A route through every city once: ``legs = n - 1`` for an open path, ``legs = n``
            for a round trip back to the first city."""
            if legs not in (n - 1, n) or isinstance(legs, bool):
                raise ValueError(f"a route through the {n} cities has {n - 1} legs (an open path) "
                                 f"or {n} (back to the start), not {legs!r}")
            calls.note("path", {"legs": legs})
            closed = legs == n
            nodes = list(range(n)) if closed else list(range(n + 1))
            edges = {}
            for i in nodes:
                for j in nodes:
                    if i != j:
                        name = f"leg[{'home' if i == HOME else i},{'home' if j == HOME else j}]"
                        edges[i, j] = problem.binary(name)
            for k in nodes:
                problem.require(linear_sum(edges[k, j] for j in nodes if j != k) == 1)
                problem.require(linear_sum(edges[j, k] for j in nodes if j != k) == 1)
            names = {str(v): e for e, v in edges.items()}

            def subtours(values, integral):
                # the cities linked by legs in use; a group that is not everything is a loop of its own
                linked = {k: set() for k in nodes}
                for name, (i, j) in names.items():
                    if values[name] > 0:
                        linked[i].add(j)
                        linked[j].add(i)
                seen, cuts = set(), []
                for k in nodes:
                    if k in seen:
                        continue
                    group, todo = set(), [k]
                    while todo:
                        m = todo.pop()
                        if m not in group:
                            group.add(m)
                            todo.extend(linked[m] - group)
                    seen |= group
                    if len(group) < len(nodes):
                        cuts.append(linear_sum(edges[i, j] for i in group for j in group if i != j) <= len(group) - 1)
                return cuts

            problem.add_lazy(subtours)

            def order(values):
                nxt = {i: j for (i, j), v in edges.items() if values[str(v)] == 1}
                at, seq = (0 if closed else nxt[HOME]), []
                while at != HOME and at not in seq:
                    seq.append(at)
                    at = nxt[at]
                return seq

            problem.output("order", order)
            return Route(edges, closed)

        def length(self, route):
            """The total distance of the legs of ``route``."""
            if not isinstance(route, Route):
                raise TypeError("length needs the route made by path(...)")
            return calls.name(linear_sum(z3.RealVal(repr(_distance(spec.cities[i], spec.cities[j]))) * v
                                         for (i, j), v in route._edges.items() if HOME not in (i, j)), "length(route)")

    class DistanceSearchTool:  # injected as an instance: the sandbox refuses attributes of classes
        def run(self):
            """The distances between the cities."""
            return Distances()

    names = {"DistanceSearch": DistanceSearchTool(), **calls.goals(problem)}
    return names, {**calls.finishers(), "solve": lambda namespace, timeout=60.0: problem.finish(timeout)}


# --------------------------------------------------------------------------------------------
# the independent checker: plain Python over the scenario, sharing nothing with the tools


def shortest_open_path(spec: TSPSpec) -> float:
    """Held-Karp: ``best[S][j]`` is the shortest path visiting the set ``S`` once, ending at ``j``."""
    pts = spec.cities
    n = len(pts)
    d = [[math.dist(a, b) for b in pts] for a in pts]
    full = (1 << n) - 1
    inf = float("inf")
    best = [[inf] * n for _ in range(1 << n)]
    for j in range(n):
        best[1 << j][j] = 0.0
    for s in range(1, 1 << n):
        row = best[s]
        for j in range(n):
            here = row[j]
            if here == inf:
                continue
            for k in range(n):
                if not s >> k & 1:
                    t = s | 1 << k
                    best[t][k] = min(best[t][k], here + d[j][k])
    return min(best[full])


def independent_check(spec: TSPSpec, answer: Answer) -> Check:
    method = "Held-Karp dynamic programming (floating point)"
    optimum = shortest_open_path(spec)

    def verdict(passed, reason, value=None):
        return Check(passed, reason, feasible=True, optimum=optimum, value=value, method=method)

    if answer.status == INFEASIBLE:
        return verdict(False, "called infeasible, but every order of the cities is a route")
    if answer.status != OPTIMAL:
        return verdict(False, f"no optimal plan ({answer.status})")
    order = answer.solution.get("order")
    n = len(spec.cities)
    if not isinstance(order, list) or sorted(order) != list(range(n)):
        return verdict(False, f"the order {order} does not visit each of the {n} cities exactly once")
    value = path_length(spec.cities, order)
    if not close(value, optimum):
        return verdict(False, f"path length {value:.10g}, the shortest is {optimum:.10g}", value)
    return verdict(True, f"every city once, length {value:.10g} = the shortest open path", value)


# --------------------------------------------------------------------------------------------
# the program: its sections as data (steps in prompts/domains/tsp/steps.toml)

TABLE = [
    fixed_section("tsp", "distances", "dist = DistanceSearch.run()\n"),
    SectionSpec(
        "route",
        code=lambda s: f"route = dist.path(legs={len(s.cities) - 1})\n",
        grammar=lambda s, steps: build("tsp/route", seq(
            lit("route = dist.path(legs="), numbers_of(lines_with(steps, "legs")), lit(")\n"))),
    ),
    objective_section("tsp", "minimize", "dist.length(route)"),
]


class TSPDomain(ProgramDomain):
    name = "tsp"
    title = "Travelling salesman (open path)"
    names = ("DistanceSearch", "minimize", "maximize")

    def context(self, spec: TSPSpec) -> dict:
        n = len(spec.cities)
        return {"cities": n, "legs": n - 1,
                "summary": json.dumps({"cities": n, "return_to_start": False})}

    def read_solution(self, solution: dict) -> dict:
        return {"order": [int(c) for c in solution["order"]]}


DOMAIN = TSPDomain()

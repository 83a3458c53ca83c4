"""Warehouse routing: a robot leaves station 0, does its tasks in the given order - each at one
of the stations that offer it - and comes back to station 0; minimise the distance travelled.
When a task of the list is offered by no station there is no route: the answer is
"infeasible", naming the task, never a made-up route.

Scenario (the paper's JSON): ``task_id`` (the task list, in order), ``coordinates`` (``[x, y]`` of
each station), ``station_task`` (the tasks each station offers), ``task_number`` (the length of
the list).

Program: ``stations = StationSearch.run_task([…tasks])`` / ``dist = StationSearch.run_distance()``
/ ``route = stations.route(start=0, end=0)`` / ``minimize(dist.length(route))``. ``route`` is a
path through layers - the start, the stations offering task 1, …, task n, the end: a 0/1
variable per station of a layer (it does that task) and per leg between consecutive layers (a
unit of flow); each task's choice is a labelled constraint, so an unoffered task is the reason
the solver gives. Checker: exact dynamic
programming over the layers (and a scan of the data for unoffered tasks).
"""

from __future__ import annotations

import json
import math
import re
from dataclasses import dataclass
from types import MappingProxyType

from tripsmt.planner.domains.base import (
    INFEASIBLE, OPTIMAL, Answer, Check, ProgramCalls, ProgramDomain, SectionSpec, close, fixed_section, int_list,
    lines_with, need, numbers_of, objective_section, path_length, points, sep_list,
)
from tripsmt.planner.errors import SpecError
from tripsmt.planner.prompting import numbers_in
from tripsmt.planner.llm.grammar import build, lit, seq

HOME = 0  # the robot starts and ends at station 0


@dataclass(frozen=True)
class WarehouseSpec:
    tasks: tuple[int, ...]  # the task list, in order
    stations: tuple[tuple[float, float], ...]  # coordinates of station i
    offers: tuple[tuple[int, ...], ...]  # the tasks station i offers

    def to_json(self) -> dict:
        return {"task_id": list(self.tasks), "coordinates": [list(p) for p in self.stations],
                "station_task": [list(o) for o in self.offers], "task_number": len(self.tasks)}


def load(query) -> WarehouseSpec:
    tasks = int_list(need(query, "task_id", "warehouse"), "task_id", lo=0, min_len=1)
    stations = points(need(query, "coordinates", "warehouse"), "coordinates")
    offers_raw = need(query, "station_task", "warehouse")
    if not isinstance(offers_raw, list) or len(offers_raw) != len(stations):
        raise SpecError(f"station_task must list the tasks of each of the {len(stations)} stations")
    offers = [int_list(o, f"station_task[{i}]", lo=0) for i, o in enumerate(offers_raw)]
    number = query.get("task_number", len(tasks))
    if number != len(tasks):
        raise SpecError(f"task_number is {number!r} but task_id lists {len(tasks)} tasks")
    return WarehouseSpec(tuple(tasks), tuple(stations), tuple(tuple(o) for o in offers))


def _distance(a, b) -> float:
    return math.hypot(a[0] - b[0], a[1] - b[1])


# --------------------------------------------------------------------------------------------
# the tools (run in the sandbox's child process: the encoder side)


def namespace(args: dict):
    """The sandbox factory: ``StationSearch`` and ``minimize``/``maximize``."""
    import z3
    from tripsmt.planner.domains.integer_program import IntegerProgram, linear_sum

    spec = load(args["scenario"])
    problem = IntegerProgram()
    calls = ProgramCalls()
    n_stations = len(spec.stations)

    def station(value, what):
        if isinstance(value, bool) or not isinstance(value, int) or not 0 <= value < n_stations:
            raise ValueError(f"{what} must be a station number 0 to {n_stations - 1}, not {value!r}")
        return value

    class Route:
        """A route made by ``stations.route``: its legs' 0/1 variables, read-only."""

        def __init__(self, legs):
            self._legs = legs  # (layer, from station, to station) -> variable

        @property
        def legs(self):
            """(layer, from station, to station) -> the 0/1 variable of that leg (a read-only view)."""
            return MappingProxyType(self._legs)

    class Stations:
        """For each task of the list, the stations that offer it (read-only)."""

        def __init__(self, tasks):
            self._tasks = tuple(tasks)
            self._options = tuple(tuple(sorted({s for s, offered in enumerate(spec.offers) if t in offered}))
                                  for t in tasks)

        @property
        def tasks(self):
            return self._tasks

        @property
        def options(self):
            """For each task, the stations that offer it."""
            return self._options

        def route(self, start, end):
            """Leave ``start``, do the tasks in order (each at one station offering it), end at ``end``."""
            layers = [[station(start, "start")], *map(list, self._options), [station(end, "end")]]
            calls.note("route", {"start": start, "end": end})
            last = len(layers) - 1
            # at[k][p]: station p does task k (the start and the end are fixed)
            at = [{layer[0]: 1} if k in (0, last) else {p: problem.binary(f"at[{k},{p}]") for p in layer}
                  for k, layer in enumerate(layers)]
            for k, task in enumerate(self._tasks, start=1):
                offered = layers[k]
                why = (f"task {task} (number {k} of the list) is done at one of the stations {offered}" if offered
                       else f"no station offers task {task} (number {k} of the list), so the robot cannot do it")
                problem.require(linear_sum(at[k].values()) == 1, f"task[{k}]", why)
            legs = {}
            for k in range(last):
                if not layers[k] or not layers[k + 1]:
                    # a task no station offers: its own constraint above already rules out every
                    # route; leaving its legs out keeps the other tasks' constraints satisfiable,
                    # so the solver's reason names that task alone
                    continue
                for p in layers[k]:
                    for q in layers[k + 1]:
                        legs[k, p, q] = problem.binary(f"go[{k},{p},{q}]")
                for p in layers[k]:
                    problem.require(linear_sum(legs[k, p, q] for q in layers[k + 1]) == at[k][p])
                for q in layers[k + 1]:
                    problem.require(linear_sum(legs[k, p, q] for p in layers[k]) == at[k + 1][q])

            def read(values):
                stops = [layers[0][0]]
                for k in range(last):
                    here = stops[-1]
                    stops.append(next(q for q in layers[k + 1] if values[f"go[{k},{here},{q}]"] == 1))
                return stops

            problem.output("route", read)
            return Route(legs)

    class Distances:
        def get(self, a, b):
            return _distance(spec.stations[station(a, "a")], spec.stations[station(b, "b")])

        def length(self, route):
            """The distance travelled along ``route``."""
            if not isinstance(route, Route):
                raise TypeError("length needs the route made by stations.route(...)")
            return calls.name(linear_sum(z3.RealVal(repr(_distance(spec.stations[p], spec.stations[q]))) * v
                                         for (k, p, q), v in route._legs.items() if p != q), "length(route)")

    class StationSearchTool:  # injected as an instance: the sandbox refuses attributes of classes
        def run_task(self, tasks):
            """For each task of ``tasks``, the stations that offer it."""
            if not isinstance(tasks, list) or not tasks:
                raise ValueError("run_task needs the task list, e.g. [3, 17, 8]")
            for t in tasks:
                if isinstance(t, bool) or not isinstance(t, int):
                    raise TypeError(f"tasks are numbers, not {t!r}")
            calls.note("run_task", list(tasks))  # in order: the robot does them in this order
            return Stations(list(tasks))

        def run_distance(self):
            """The distances between the stations."""
            return Distances()

    names = {"StationSearch": StationSearchTool(), **calls.goals(problem)}
    return names, {**calls.finishers(), "solve": lambda namespace, timeout=60.0: problem.finish(timeout)}


# --------------------------------------------------------------------------------------------
# the independent checker: plain Python over the scenario, sharing nothing with the tools


def unoffered(spec: WarehouseSpec) -> list[tuple[int, int]]:
    """(position in the list, task) of every task no station offers."""
    offered = {t for tasks in spec.offers for t in tasks}
    return [(k, t) for k, t in enumerate(spec.tasks, start=1) if t not in offered]


def shortest_route(spec: WarehouseSpec) -> float | None:
    """Dynamic programming over the task list: ``best[s]`` is the shortest way from station 0
    through the tasks so far, ending at station ``s`` (which offers the last of them)."""
    pts = spec.stations
    best = {HOME: 0.0}
    for task in spec.tasks:
        options = [s for s, tasks in enumerate(spec.offers) if task in tasks]
        if not options:
            return None
        best = {s: min(v + math.dist(pts[o], pts[s]) for o, v in best.items()) for s in options}
    return min(v + math.dist(pts[s], pts[HOME]) for s, v in best.items())


def independent_check(spec: WarehouseSpec, answer: Answer) -> Check:
    method = "dynamic programming over the task list"
    missing = unoffered(spec)
    optimum = shortest_route(spec)

    def verdict(passed, reason, value=None):
        return Check(passed, reason, feasible=optimum is not None, optimum=optimum, value=value, method=method)

    if answer.status == INFEASIBLE:
        if not missing:
            return verdict(False, "called infeasible, but every task is offered by some station")
        named = answer.solution.get("unoffered") or []
        if not named:
            return verdict(False, "called infeasible without naming the task no station offers")
        wrong = [item for item in named if (item.get("position"), item.get("task")) not in missing]
        if wrong:
            return verdict(False, f"the reason names task {wrong[0].get('task')} at position "
                                  f"{wrong[0].get('position')}, which a station offers")
        where: dict[int, list[int]] = {}
        for k, t in missing:
            where.setdefault(t, []).append(k)
        tasks = "; ".join(f"task {t} (number {', '.join(map(str, ks))} of the list)" for t, ks in where.items())
        return verdict(True, f"infeasible indeed: no station offers {tasks}")
    if answer.status != OPTIMAL:
        return verdict(False, f"no optimal plan ({answer.status})")
    if missing:
        return verdict(False, f"a route is given, but no station offers task {missing[0][1]}")
    route = answer.solution.get("route")
    n = len(spec.tasks)
    if (not isinstance(route, list) or len(route) != n + 2
            or not all(isinstance(s, int) and 0 <= s < len(spec.stations) for s in route)):
        return verdict(False, f"the route {route} is not station 0, one station per task, station 0")
    if route[0] != HOME or route[-1] != HOME:
        return verdict(False, "the route does not start and end at station 0")
    for k, (task, s) in enumerate(zip(spec.tasks, route[1:-1]), start=1):
        if task not in spec.offers[s]:
            return verdict(False, f"task {task} (number {k}) is done at station {s}, which does not offer it")
    value = path_length(spec.stations, route)
    if not close(value, optimum):
        return verdict(False, f"route length {value:.10g}, the shortest is {optimum:.10g}", value)
    return verdict(True, f"every task at a station offering it, length {value:.10g} = the shortest", value)


# --------------------------------------------------------------------------------------------
# the program: its sections as data (steps in prompts/domains/warehouse/steps.toml)

TABLE = [
    SectionSpec(
        "stations",
        code=lambda s: f"stations = StationSearch.run_task({list(s.tasks)})\n",
        grammar=lambda s, steps: build("warehouse/stations", seq(
            lit("stations = StationSearch.run_task(["), sep_list(numbers_of(steps), len(numbers_in(steps[0]))),
            lit("])\n"))),
    ),
    fixed_section("warehouse", "distances", "dist = StationSearch.run_distance()\n"),
    SectionSpec(
        "route",
        code=lambda s: f"route = stations.route(start={HOME}, end={HOME})\n",
        grammar=lambda s, steps: build("warehouse/route", seq(
            lit("route = stations.route(start="), numbers_of(lines_with(steps, "starts")), lit(", end="),
            numbers_of(lines_with(steps, "ends")),
            lit(")\n"))),
    ),
    objective_section("warehouse", "minimize", "dist.length(route)"),
]

_TASK_LABEL = re.compile(r"task\[(\d+)\]$")


class WarehouseDomain(ProgramDomain):
    name = "warehouse"
    title = "Warehouse routing"
    names = ("StationSearch", "minimize", "maximize")

    def context(self, spec: WarehouseSpec) -> dict:
        return {"tasks": list(spec.tasks), "stations": len(spec.stations), "home": HOME,
                "summary": json.dumps({"task_id": list(spec.tasks), "task_number": len(spec.tasks),
                                       "total_station_number": len(spec.stations)})}

    def read_solution(self, solution: dict) -> dict:
        return {"route": [int(s) for s in solution["route"]]}

    def answer(self, spec: WarehouseSpec, finished: dict) -> Answer:
        answer = super().answer(spec, finished)
        if answer.status == INFEASIBLE:
            # which tasks the solver's reasons name (labels task[k] of the route's layers)
            named = []
            for label in answer.core:
                m = _TASK_LABEL.match(label)
                if m and 1 <= int(m.group(1)) <= len(spec.tasks):
                    named.append({"position": int(m.group(1)), "task": spec.tasks[int(m.group(1)) - 1]})
            answer.solution = {"unoffered": named}
        return answer


DOMAIN = WarehouseDomain()

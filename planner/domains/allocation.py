"""Task allocation: share the tasks of types A, B and C among three robots that work in parallel
at different speeds, so that the last robot finishes as early as possible (minimise the makespan).

Scenario: the paper's list of 12 integers - the numbers of tasks A, B and C, then the work times
of robot A on tasks A, B, C, of robot B on A, B, C and of robot C on A, B, C - or the object
``{"tasks": [nA, nB, nC], "times": [[robot A's times], [robot B's], [robot C's]]}``.

Program: ``times = TimeSearch.run()`` / ``work = times.assign({"taskA": 54, …})`` /
``finish = Max([work.time("robotA"), …])`` + ``minimize(finish)``. Checker: exhaustive search
over the counts, pruned by the bound - is there an allocation whose every load is at most
``M - 1``? - with the last task type spread over the robots' remaining capacity; the answer's
makespan ``M`` is optimal when that search finds none.
"""

from __future__ import annotations

import json
from dataclasses import dataclass

from tripsmt.planner.domains.base import (
    GOALS, INFEASIBLE, OPTIMAL, Answer, Check, ProgramCalls, ProgramDomain, SectionSpec, fixed_section, int_list,
    names_stated, numbers_of, sep_list, words_of,
)
from tripsmt.planner.errors import SpecError
from tripsmt.planner.llm.grammar import build, lit, seq

ROBOTS = ("robotA", "robotB", "robotC")
TASKS = ("taskA", "taskB", "taskC")


@dataclass(frozen=True)
class AllocationSpec:
    counts: tuple[int, int, int]  # tasks of each type
    times: tuple[tuple[int, int, int], ...]  # times[robot][task]

    def to_json(self) -> dict:
        return {"tasks": list(self.counts), "times": [list(row) for row in self.times]}


#: the most tasks of one type and the longest work time a scenario may give: the independent
#: checker enumerates allocations (counts of 10^4 took minutes; the paper's are below 100)
MAX_TASKS, MAX_TIME = 200, 10_000


def load(query) -> AllocationSpec:
    if isinstance(query, list):
        values = int_list(query, "task_allocation scenario", lo=0, hi=MAX_TIME)
        if len(values) != 12:
            raise SpecError(f"a task_allocation scenario has 12 integers, this one {len(values)}",
                            hint="3 task counts, then robot A's, B's and C's times on tasks A, B, C")
        counts, flat = int_list(values[:3], "task counts", lo=0, hi=MAX_TASKS), values[3:]
        times = [flat[0:3], flat[3:6], flat[6:9]]
    elif isinstance(query, dict) and "tasks" in query and "times" in query:
        counts = int_list(query["tasks"], "tasks", lo=0, hi=MAX_TASKS, min_len=3)
        rows = query["times"]
        if not isinstance(rows, list) or len(rows) != 3:
            raise SpecError("times must hold 3 rows (robots A, B, C) of 3 times (tasks A, B, C)")
        times = [int_list(row, f"times[{r}]", lo=1, hi=MAX_TIME, min_len=3) for r, row in enumerate(rows)]
    else:
        raise SpecError("a task_allocation scenario is a list of 12 integers or {\"tasks\": […], \"times\": […]}")
    if len(counts) != 3 or any(len(row) != 3 for row in times):
        raise SpecError("task_allocation has exactly 3 task types and 3 robots")
    if any(t < 1 for row in times for t in row):
        raise SpecError("every work time must be at least 1")
    return AllocationSpec(tuple(counts), tuple(tuple(row) for row in times))


# --------------------------------------------------------------------------------------------
# the tools (run in the sandbox's child process: the encoder side)


def namespace(args: dict):
    """The sandbox factory: ``TimeSearch``, ``Max`` and ``minimize``/``maximize``."""
    from tripsmt.planner.domains.integer_program import IntegerProgram, linear_sum

    spec = load(args["scenario"])
    problem = IntegerProgram()
    calls = ProgramCalls()

    class Work:
        """The tasks shared among the robots by ``assign`` (read-only)."""

        def __init__(self, x):
            self._x = tuple(tuple(row) for row in x)  # x[robot][task]: the count variable, None if not assigned

        @property
        def x(self):
            """x[robot][task]: the count variable, or None for a type not assigned."""
            return self._x

        def time(self, robot):
            """How long ``robot`` works on the tasks it is given."""
            if robot not in ROBOTS:
                raise ValueError(f"unknown robot {robot!r}; the robots are {', '.join(ROBOTS)}")
            r = ROBOTS.index(robot)
            return calls.name(linear_sum(spec.times[r][t] * self._x[r][t] for t in range(3)
                                         if self._x[r][t] is not None), f"time({robot})")

    class Times:
        """The robots' work time on each task type."""

        def get(self, robot, task):
            if robot not in ROBOTS or task not in TASKS:
                raise ValueError(f"robots are {', '.join(ROBOTS)}; tasks are {', '.join(TASKS)}")
            return spec.times[ROBOTS.index(robot)][TASKS.index(task)]

        def assign(self, tasks):
            """Share ``tasks`` ({"taskA": count, …}) among the robots: a whole number of each
            type to each robot, every task to one robot."""
            if not isinstance(tasks, dict) or not tasks:
                raise ValueError('assign needs a dict of task counts, e.g. {"taskA": 10, "taskB": 5}')
            for task, count in tasks.items():
                if task not in TASKS:
                    raise ValueError(f"unknown task {task!r}; the tasks are {', '.join(TASKS)}")
                if isinstance(count, bool) or not isinstance(count, int) or count < 0:
                    raise ValueError(f"the count of {task} must be a whole number, not {count!r}")
            calls.note("assign", dict(sorted(tasks.items())))
            x = [[None] * 3 for _ in ROBOTS]
            for task, count in tasks.items():
                t = TASKS.index(task)
                for r, robot in enumerate(ROBOTS):
                    x[r][t] = problem.var(f"n[{robot},{task}]", lo=0, hi=count, integral=True)
                problem.require(linear_sum(x[r][t] for r in range(3)) == count, f"all[{task}]",
                                f"all {count} tasks of type {task} are done by some robot")

            def read(values):
                return {robot: {task: int(values[f"n[{robot},{task}]"]) for task in tasks} for robot in ROBOTS}

            problem.output("allocation", read)
            return Work(x)

    class TimeSearchTool:  # injected as an instance: the sandbox refuses attributes of classes
        def run(self):
            """The robots' work times."""
            return Times()

    def Max(items):
        """The largest of a list of values (as the goal of ``minimize``)."""
        if not isinstance(items, list | tuple) or not items:
            raise TypeError("Max takes one list of values: Max([a, b, c])")
        of = sorted(set(calls.named(item) for item in items))
        calls.note("Max", of)
        return calls.name(problem.max_of(list(items), f"max[{len(problem.vars)}]"), f"Max({', '.join(of)})")

    names = {"TimeSearch": TimeSearchTool(), "Max": Max, **calls.goals(problem)}
    return names, {**calls.finishers(), "solve": lambda namespace, timeout=60.0: problem.finish(timeout)}


# --------------------------------------------------------------------------------------------
# the independent checker: plain Python over the scenario, sharing nothing with the tools


def fits_within(spec: AllocationSpec, bound: int) -> bool:
    """Is there an allocation in which every robot works at most ``bound``?

    Exhaustive over the counts of two task types for robots A and B (robot C takes the rest of
    those types), pruned by the bound; the third type (the most numerous) is then spread over
    the robots' remaining capacity, ``floor(capacity / time)`` each - enough iff they sum to
    its count.
    """
    if bound < 0:
        return False
    n, t = spec.counts, spec.times
    p, q, r = sorted(range(3), key=lambda k: n[k])
    for a0 in range(min(n[p], bound // t[0][p]) + 1):
        cap0 = bound - a0 * t[0][p]
        for a1 in range(min(n[p] - a0, bound // t[1][p]) + 1):
            cap2 = bound - (n[p] - a0 - a1) * t[2][p]
            if cap2 < 0:
                continue
            cap1 = bound - a1 * t[1][p]
            for b0 in range(min(n[q], cap0 // t[0][q]) + 1):
                left0 = (cap0 - b0 * t[0][q]) // t[0][r]
                lo = max(0, n[q] - b0 - cap2 // t[2][q])
                for b1 in range(lo, min(n[q] - b0, cap1 // t[1][q]) + 1):
                    left = left0 + (cap1 - b1 * t[1][q]) // t[1][r] + (cap2 - (n[q] - b0 - b1) * t[2][q]) // t[2][r]
                    if left >= n[r]:
                        return True
    return False


def least_makespan(spec: AllocationSpec) -> int:
    """The optimum by bisection on :func:`fits_within` (each type to its fastest robot is an
    upper bound)."""
    hi = max(sum(spec.counts[k] * spec.times[r][k] for k in range(3) if min(range(3), key=lambda s: spec.times[s][k]) == r)
             for r in range(3))
    lo = -1  # fits_within(lo) is False
    while hi - lo > 1:
        mid = (lo + hi) // 2
        lo, hi = (lo, mid) if fits_within(spec, mid) else (mid, hi)
    return hi


def independent_check(spec: AllocationSpec, answer: Answer) -> Check:
    method = "exhaustive search over the counts, pruned by the makespan bound"

    def verdict(passed, reason, value=None, optimum=None):
        return Check(passed, reason, feasible=True, optimum=optimum, value=value, method=method)

    if answer.status == INFEASIBLE:
        return verdict(False, "called infeasible, but every allocation is a plan", optimum=float(least_makespan(spec)))
    if answer.status != OPTIMAL:
        return verdict(False, f"no optimal plan ({answer.status})")
    alloc = answer.solution.get("allocation")
    try:
        x = [[int(alloc[robot].get(task, 0)) for task in TASKS] for robot in ROBOTS]
    except (AttributeError, KeyError, TypeError, ValueError):
        return verdict(False, "the answer has no allocation per robot and task")
    if any(v < 0 for row in x for v in row):
        return verdict(False, "a robot is given a negative number of tasks")
    for k, task in enumerate(TASKS):
        given = sum(x[r][k] for r in range(3))
        if given != spec.counts[k]:
            return verdict(False, f"{given} tasks of type {task} are allocated, there are {spec.counts[k]}")
    loads = [sum(x[r][k] * spec.times[r][k] for k in range(3)) for r in range(3)]
    value = max(loads)
    if fits_within(spec, value - 1):
        least = least_makespan(spec)
        return verdict(False, f"makespan {value}, the least is {least}", float(value), float(least))
    return verdict(True, f"every task allocated, makespan {value}, and no allocation finishes by {value - 1}",
                   float(value), float(value))


# --------------------------------------------------------------------------------------------
# the program: its sections as data (steps in prompts/domains/task_allocation/steps.toml)


def _tasks_code(spec: AllocationSpec) -> str:
    return "{" + ", ".join(f'"{t}": {n}' for t, n in zip(TASKS, spec.counts)) + "}"


def _robot_time(steps):
    return seq(lit("work.time("), words_of(ROBOTS, steps), lit(")"))


TABLE = [
    fixed_section("task_allocation", "times", "times = TimeSearch.run()\n"),
    SectionSpec(
        "assign",
        code=lambda s: f"work = times.assign({_tasks_code(s)})\n",
        grammar=lambda s, steps: build("task_allocation/assign", seq(
            lit("work = times.assign({"),
            sep_list(seq(words_of(TASKS, steps[:1]), lit(": "), numbers_of(steps[:1])),
                     len(names_stated(TASKS, steps[:1]))),
            lit("})\n"))),
    ),
    SectionSpec(
        "objective",
        code=lambda s: "finish = Max([" + ", ".join(f'work.time("{r}")' for r in ROBOTS) + "])\nminimize(finish)\n",
        grammar=lambda s, steps: build("task_allocation/objective", seq(
            lit("finish = Max(["), sep_list(_robot_time(steps), len(names_stated(ROBOTS, steps))), lit("])\n"),
            words_of(GOALS, steps, quote=False), lit("(finish)\n"))),
    ),
]


class AllocationDomain(ProgramDomain):
    name = "task_allocation"
    title = "Task allocation"
    names = ("TimeSearch", "Max", "minimize", "maximize")

    def context(self, spec: AllocationSpec) -> dict:
        tasks = dict(zip(TASKS, spec.counts))
        return {"tasks": tasks, "robots": list(ROBOTS), "summary": json.dumps({"tasks": tasks})}

    def read_solution(self, solution: dict) -> dict:
        return {"allocation": {r: {t: int(n) for t, n in solution["allocation"][r].items()} for r in ROBOTS}}


DOMAIN = AllocationDomain()

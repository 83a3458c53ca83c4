"""The domains hand generated code read-only views: what their API objects show of the trusted
state (a route's leg variables, the candidate blocks and scores, the allocation's variables)
cannot be changed by a section, so the solver works on what the tools built. Before, each was a
public list or dict that a section could clear or overwrite, and only the checker stood behind it.

Each case runs in the real sandbox (the domain's own factory): the reference sections, then the
tampering line, which must fail; the optimum is the untouched program's.
"""

from __future__ import annotations

import pytest
from tripsmt.planner.domains import get_domain
from tripsmt.planner.sandbox import SandboxSession

SCENARIOS = {
    "block": {"block_number": 6, "score": [5, 9, 1, 7, 8, 3], "colors": [0, 1, 0, 2, 0, 1],
              "color": ["red", "yellow"], "pick": 3},
    "task_allocation": [2, 3, 1, 4, 2, 9, 3, 5, 2, 6, 6, 1],
    "tsp": [[2, 0], [0, 0], [4, 0], [1, 0], [3, 0]],
    "warehouse": {"task_id": [1, 2], "coordinates": [[0, 0], [1, 0], [2, 0]], "station_task": [[], [1, 2], [2]]},
}

TAMPERING = [
    ("tsp", "route", "route.edges.clear()", "not available"),
    ("tsp", "route", "route.edges[(0, 1)] = 0", "does not support item assignment"),
    ("warehouse", "route", "route.legs.clear()", "not available"),
    ("warehouse", "stations", "stations.options[0].append(0)", "has no attribute 'append'"),
    ("warehouse", "stations", "stations.tasks[0] = 9", "does not support item assignment"),
    ("block", "blocks", "blocks.ids.append(5)", "has no attribute 'append'"),
    ("block", "blocks", "blocks.scores[0] = 1000", "does not support item assignment"),
    ("block", "pick", "picked.xs.clear()", "has no attribute 'clear'"),
    ("task_allocation", "assign", "work.x[0][0] = 0", "does not support item assignment"),
]


def _optimum(domain: str, after: str | None = None, tamper: str | None = None):
    d = get_domain(domain)
    spec = d.load(SCENARIOS[domain])
    with SandboxSession(d.namespace, d.namespace_args(spec)) as box:
        outcome = None
        for section in d.sections(spec):
            assert box.run(section.reference_code, label=section.name).ok
            if section.name == after:
                outcome = box.run(tamper, label="tamper")
        finished = box.finish("solve", {"timeout": 60})
    return outcome, d.answer(spec, finished)


@pytest.mark.parametrize(("domain", "after", "tamper", "error"), TAMPERING, ids=[t[2] for t in TAMPERING])
def test_a_section_cannot_change_what_the_tools_built(domain, after, tamper, error):
    outcome, answer = _optimum(domain, after, tamper)
    assert not outcome.ok, f"{tamper!r} changed the trusted state"
    assert error in outcome.error
    _, untouched = _optimum(domain)
    assert answer.status == untouched.status == "optimal" and answer.objective == untouched.objective


def test_the_views_still_read():
    d = get_domain("tsp")
    spec = d.load(SCENARIOS["tsp"])
    with SandboxSession(d.namespace, d.namespace_args(spec)) as box:
        r = box.run("dist = DistanceSearch.run()\nroute = dist.path(legs=4)\n"
                    "print(len(route.edges), route.closed, (0, 1) in route.edges)\n")
        assert r.ok, r.error
        assert r.stdout == "30 False True\n"  # 6 nodes (5 cities and the ends), 6 * 5 ordered pairs

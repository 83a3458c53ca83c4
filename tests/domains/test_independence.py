"""The checkers share no code with the encoders: statically (what ``independent_check`` can
reach inside its module never meets what the sandbox factory reaches, apart from the spec and
constant data) and at run time (checking loads neither z3 nor the domain solver)."""

from __future__ import annotations

import ast
import inspect
import json
import subprocess
import sys

import pytest
from tripsmt.planner.domains import domain_names, get_domain

#: what both sides may use: the validated scenario and constant tables (data, not logic)
SHARED_DATA = {"BlockSpec", "AllocationSpec", "TSPSpec", "WarehouseSpec", "COLORS", "ROBOTS", "TASKS", "HOME",
               "MAX_CITIES", "DEFAULT_PICK"}


def reachable(tree: ast.Module, root: str) -> set[str]:
    """Module-level names reachable from the definition of ``root`` (transitively)."""
    defs = {}
    for node in tree.body:
        if isinstance(node, ast.FunctionDef | ast.ClassDef):
            defs[node.name] = node
        elif isinstance(node, ast.Assign):
            for target in node.targets:
                if isinstance(target, ast.Name):
                    defs[target.id] = node
    seen, todo = set(), [root]
    while todo:
        name = todo.pop()
        if name in seen or name not in defs:
            continue
        seen.add(name)
        todo.extend(n.id for n in ast.walk(defs[name]) if isinstance(n, ast.Name) and n.id in defs)
    return seen


@pytest.mark.parametrize("name", ["block", "task_allocation", "tsp", "warehouse"])
def test_checker_and_encoder_share_only_data(name):
    module = sys.modules[type(get_domain(name)).__module__]
    tree = ast.parse(inspect.getsource(module))
    checker = reachable(tree, "independent_check")
    encoder = reachable(tree, "namespace")
    assert "independent_check" in checker and "namespace" in encoder
    assert (checker & encoder) - SHARED_DATA == set()


def test_the_independence_test_can_fail():
    tree = ast.parse("def helper(): pass\ndef namespace(a): helper()\ndef independent_check(s, a): helper()\n")
    assert reachable(tree, "independent_check") & reachable(tree, "namespace") == {"helper"}


def test_checking_needs_neither_z3_nor_the_solver(tmp_path):
    from tripsmt.planner.domains.base import OPTIMAL, Answer  # noqa: F401 - the child imports them itself

    cases = {
        "block": ({"block_number": 3, "score": [1, 2, 3], "colors": [0, 0, 0], "color": ["red"], "pick": 2},
                  {"blocks": [1, 2]}),
        "task_allocation": ([1, 1, 1, 1, 9, 9, 9, 1, 9, 9, 9, 1], {"allocation": {
            "robotA": {"taskA": 1, "taskB": 0, "taskC": 0}, "robotB": {"taskA": 0, "taskB": 1, "taskC": 0},
            "robotC": {"taskA": 0, "taskB": 0, "taskC": 1}}}),
        "tsp": ([[0, 0], [1, 0], [2, 0]], {"order": [0, 1, 2]}),
        "warehouse": ({"task_id": [1], "coordinates": [[0, 0], [1, 0]], "station_task": [[], [1]]},
                      {"route": [0, 1, 0]}),
    }
    script = f"""
import json, sys
sys.modules["z3"] = None  # importing z3 now fails
from tripsmt.planner.domains import get_domain
from tripsmt.planner.domains.base import Answer
out = {{}}
for name, (query, solution) in json.loads({json.dumps(json.dumps(cases))}).items():
    d = get_domain(name)
    out[name] = d.check(d.load(query), Answer("optimal", solution=solution)).passed
out["solver_loaded"] = "tripsmt.planner.domains.integer_program" in sys.modules
print(json.dumps(out))
"""
    res = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, cwd=tmp_path, check=False)
    assert res.returncode == 0, res.stderr
    out = json.loads(res.stdout)
    assert out == {**{n: True for n in domain_names()}, "solver_loaded": False}

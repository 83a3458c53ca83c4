"""A fifth domain needs one module and one prompt folder: a toy knapsack domain written into a
temporary folder is discovered by the registry, prompted, run by the engine and checked."""

from __future__ import annotations

import shutil
import sys
import textwrap

import pytest
from tripsmt.planner import domains, prompting
from tripsmt.planner.domains import base
from tripsmt.planner.engine import run_program
from tripsmt.planner.paths import resource_dir

from tests.domains import doubles

MODULE = '''
"""Knapsack: the most valuable items within a weight limit."""
from dataclasses import dataclass
from itertools import product

from tripsmt.planner.domains.base import (OPTIMAL, Answer, Check, ProgramDomain, SectionSpec,
                                          answer_from_finished, numbers_of)
from tripsmt.planner.llm.grammar import build, lit, seq


@dataclass(frozen=True)
class Spec:
    weights: tuple
    values: tuple
    limit: int


def namespace(args):
    from tripsmt.planner.domains.integer_program import IntegerProgram, linear_sum

    spec = Spec(tuple(args["weights"]), tuple(args["values"]), args["limit"])
    problem = IntegerProgram()

    class Items:
        def choose(self, limit):
            xs = [problem.binary(f"take[{i}]") for i in range(len(spec.weights))]
            problem.require(linear_sum(w * x for w, x in zip(spec.weights, xs)) <= limit)
            problem.output("items", lambda v: [i for i in range(len(xs)) if v[f"take[{i}]"] == 1])
            return linear_sum(v * x for v, x in zip(spec.values, xs))

    names = {"Items": Items(), "maximize": lambda e: problem.set_objective("maximize", e)}
    return names, {"solve": lambda ns, timeout=60.0: problem.finish(timeout)}


def independent_check(spec, answer):
    best = max(sum(v for v, t in zip(spec.values, take) if t) for take in product((0, 1), repeat=len(spec.values))
               if sum(w for w, t in zip(spec.weights, take) if t) <= spec.limit)
    items = answer.solution.get("items", [])
    value = sum(spec.values[i] for i in items)
    ok = answer.status == OPTIMAL and sum(spec.weights[i] for i in items) <= spec.limit and value == best
    return Check(ok, f"value {value}, best {best}", feasible=True, optimum=best, value=value, method="brute force")


class Knapsack(ProgramDomain):
    name = "knapsack"
    title = "Knapsack"
    namespace = "tripsmt_fifth_domain.knapsack:namespace"
    names = ("Items", "maximize")
    table = [SectionSpec("objective", code=lambda s: f"maximize(Items.choose({s.limit}))\\n",
                         grammar=lambda s, steps: build("knapsack/objective",
                                                        seq(lit("maximize(Items.choose("), numbers_of(steps), lit("))\\n"))))]

    def load(self, query):
        return Spec(tuple(query["weights"]), tuple(query["values"]), query["limit"])

    def namespace_args(self, spec):
        return {"weights": list(spec.weights), "values": list(spec.values), "limit": spec.limit}

    def context(self, spec):
        return {"limit": spec.limit, "summary": str(spec)}

    def answer(self, spec, finished):
        return answer_from_finished(finished, lambda sol: {"items": sol["items"]})

    def check(self, spec, answer):
        return independent_check(spec, answer)


DOMAIN = Knapsack()
'''


@pytest.fixture
def fifth_domain(tmp_path, monkeypatch):
    # the module: in a package of its own on sys.path, and on the domains package's search path
    package = tmp_path / "tripsmt_fifth_domain"
    package.mkdir()
    (package / "__init__.py").write_text("")
    (package / "knapsack.py").write_text(textwrap.dedent(MODULE))
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.setattr(domains, "__path__", [*domains.__path__, str(package)])
    # the prompt folder: the bundled prompts plus prompts/domains/knapsack/
    prompts = tmp_path / "prompts"
    shutil.copytree(resource_dir("prompts"), prompts)
    (prompts / "domains" / "knapsack").mkdir()
    (prompts / "domains" / "knapsack" / "description.md").write_text("Pick items within the weight limit.\n")
    (prompts / "domains" / "knapsack" / "steps.toml").write_text(
        '[objective]\nsteps = ["Take the most valuable items weighing at most {{ limit }}"]\n')
    monkeypatch.setattr(prompting, "resource_dir", lambda name: prompts if name == "prompts" else resource_dir(name))
    for cached in (domains._registry, prompting.environment, base._steps_table):
        cached.cache_clear()
    yield
    for cached in (domains._registry, prompting.environment, base._steps_table):
        cached.cache_clear()
    sys.modules.pop("tripsmt_fifth_domain.knapsack", None)
    sys.modules.pop("tripsmt.planner.domains.knapsack", None)


def test_one_module_and_one_prompt_folder_make_a_domain(fifth_domain):
    assert "knapsack" in domains.domain_names()
    knapsack = domains.get_domain("knapsack")
    spec = knapsack.load({"weights": [3, 3, 4], "values": [4, 4, 6], "limit": 6})
    script = {"objective": ["maximize(Items.choose(6))\n"]}
    result = run_program(knapsack, spec, doubles.ScriptedBackend(script), sandbox=doubles)
    # its one section's grammar admits one program (the limit its step states): forced, so the
    # model is not asked, and the program is the reference's
    assert result.verified and result.answer.objective == 8
    assert result.sections[0].source == "forced" and not result.all_model
    assert "Take the most valuable items weighing at most 6" in result.sections[0].steps[0]

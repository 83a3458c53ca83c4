"""Fixtures for the domain tests: the paper's scenarios (../shared) and a reference solver
that runs a domain's program through the engine with the in-process sandbox double."""

from __future__ import annotations

import json

import pytest
from tripsmt.planner.domains import get_domain
from tripsmt.planner.engine import run_program

from tests.domains import doubles


@pytest.fixture(scope="session")
def scenarios(shared) -> dict[str, list]:
    return json.loads((shared / "generalization" / "scenarios.json").read_text())


def solve(domain_name: str, query, **kwargs):
    """The engine's result for ``query`` on the reference path (in-process sandbox double)."""
    domain = get_domain(domain_name)
    return run_program(domain, domain.load(query), sandbox=doubles, **kwargs)

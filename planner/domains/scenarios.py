"""Scenario files: the paper's ``scenarios.json`` (``{"block": [...], "tsp": [...], …}``), a list
of scenario objects each with a ``domain`` key, or one such object."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from tripsmt.planner.errors import SpecError


def read_scenarios(path: str | Path) -> dict[str, list[Any]]:
    """Every scenario of the file, by domain name (the order of the file within a domain)."""
    data = _read_json(path)
    if isinstance(data, dict) and "domain" in data:
        data = [data]
    if isinstance(data, dict):
        out = {}
        for name, items in data.items():
            if not isinstance(items, list):
                raise SpecError(f"{path}: {name!r} must hold a list of scenarios",
                                hint='the file maps a domain to its scenarios: {"tsp": [...], …}')
            out[name] = items
        return out
    if isinstance(data, list):
        out: dict[str, list] = {}
        for i, item in enumerate(data):
            if not isinstance(item, dict) or not isinstance(item.get("domain"), str):
                raise SpecError(f"{path}: item {i} has no \"domain\" key",
                                hint="each scenario object names its domain, e.g. {\"domain\": \"tsp\", ...}")
            out.setdefault(item["domain"], []).append(_scenario_body(item))
        return out
    raise SpecError(f"{path}: not a scenario file (a JSON object or list)")


def pick_scenario(path: str | Path, domain: str, index: int | None = None) -> Any:
    """One scenario of ``domain`` from ``path``: the object itself (``{"domain": …}`` or a bare
    scenario), or the ``index``-th scenario of that domain in a file holding several."""
    data = _read_json(path)
    if isinstance(data, dict) and "domain" in data and index is None:
        if data["domain"] != domain:
            raise SpecError(f"{path} is a {data['domain']!r} scenario, not {domain!r}")
        return _scenario_body(data)
    if index is None:
        several = (isinstance(data, dict) and domain in data and isinstance(data[domain], list)) or (
            isinstance(data, list) and data and all(isinstance(x, dict) and "domain" in x for x in data))
        if several:
            raise SpecError(f"{path} holds several scenarios", hint="choose one with --index N")
        return data  # a bare scenario of this domain
    scenarios = read_scenarios(path).get(domain, [])
    if not scenarios:
        raise SpecError(f"{path} has no {domain!r} scenarios")
    if not 0 <= index < len(scenarios):
        raise SpecError(f"--index {index} is out of range", hint=f"{path} has {len(scenarios)} {domain} scenarios: 0 to "
                                                                 f"{len(scenarios) - 1}")
    return scenarios[index]


def _scenario_body(item: dict) -> Any:
    """A ``{"domain": …}`` object without its ``domain`` key; ``scenario`` holds list-shaped ones."""
    body = {k: v for k, v in item.items() if k != "domain"}
    return body["scenario"] if set(body) == {"scenario"} else body


def _read_json(path: str | Path) -> Any:
    """The file's JSON (read bounded; no FIFO, device or folder), every number in it bounded: a
    scenario's counts, scores and coordinates are at most MAX_SCENARIO_NUMBER in size."""
    from tripsmt.planner.files import parse_json, read_text

    data = parse_json(read_text(path, "scenario file", SpecError), f"scenario file {path}", SpecError)
    _check_numbers(data, str(path))
    return data


#: the largest number (in size) a scenario may hold: the checkers enumerate counts and scores
MAX_SCENARIO_NUMBER = 10_000


def _check_numbers(value: Any, where: str, depth: int = 0) -> None:
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return
    if isinstance(value, (int, float)):
        if not (math.isfinite(value) and abs(value) <= MAX_SCENARIO_NUMBER):
            raise SpecError(f"{where} holds the number {str(value)[:30]}, outside -{MAX_SCENARIO_NUMBER:,} to "
                            f"{MAX_SCENARIO_NUMBER:,}", hint="a scenario's counts, scores and coordinates are small numbers")
        return
    items = value.values() if isinstance(value, dict) else value if isinstance(value, list) else ()
    for item in items:
        _check_numbers(item, where, depth + 1)

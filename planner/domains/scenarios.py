"""Scenario files: the paper's ``scenarios.json`` (``{"block": [...], "tsp": [...], …}``), a list
of scenario objects each with a ``domain`` key, or one such object."""

from __future__ import annotations

import json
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
    p = Path(path)
    if not p.is_file():
        raise SpecError(f"{p} is not a file", hint="give a scenario JSON file")
    try:
        return json.loads(p.read_text(encoding="utf-8"))
    except UnicodeDecodeError:
        raise SpecError(f"{p} is not a text file") from None
    except json.JSONDecodeError as exc:
        raise SpecError(f"{p} is not valid JSON: {exc.msg} at line {exc.lineno}") from None

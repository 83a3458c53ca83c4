"""Pluggable planning domains behind one interface (:mod:`tripsmt.planner.domains.base`).

The registry is discovery, not a list: every module of this package that defines ``DOMAIN``
(an object implementing :class:`~tripsmt.planner.domains.base.Domain`) is a domain, named by
``DOMAIN.name``. A new domain is one module here plus one prompt folder
``prompts/domains/<name>/`` (``description.md``, ``steps.toml``); nothing else changes.
"""

from __future__ import annotations

import importlib
import pkgutil
from functools import lru_cache

from tripsmt.planner.domains.base import Domain
from tripsmt.planner.errors import SpecError

#: modules of this package that are machinery, not domains
_NOT_DOMAINS = {"base", "integer_program", "scenarios"}


@lru_cache(maxsize=1)
def _registry() -> dict[str, Domain]:
    found: dict[str, Domain] = {}
    for info in sorted(pkgutil.iter_modules(__path__), key=lambda m: m.name):
        if info.name in _NOT_DOMAINS or info.name.startswith("_"):
            continue
        module = importlib.import_module(f"{__name__}.{info.name}")
        domain = getattr(module, "DOMAIN", None)
        if domain is None:
            continue
        if domain.name in found:
            raise RuntimeError(f"two domains are named {domain.name!r}")
        found[domain.name] = domain
    return dict(sorted(found.items()))


def domain_names() -> list[str]:
    return list(_registry())


def get_domain(name: str) -> Domain:
    """The domain called ``name``; an unknown name is bad input with the known ones as hint."""
    registry = _registry()
    if name not in registry:
        raise SpecError(f"unknown domain {name!r}", hint=f"known domains: {', '.join(registry)}")
    return registry[name]

"""Where things live: the shared data folder, the bundled files, the default database.

Bundled files (the demo database, prompts, the model registry, examples) are package data of
``tripsmt.data``, ``tripsmt.prompts``, ``tripsmt.models`` and ``tripsmt.examples``, found with
:mod:`importlib.resources` whether tripsmt runs from a checkout, an editable install or a wheel.
"""

from __future__ import annotations

import os
from importlib import resources
from pathlib import Path

#: the checkout's root when running from one (``planner/`` sits in it), else None
_ROOT = Path(__file__).resolve().parent.parent
PROJECT_ROOT: Path | None = _ROOT if (_ROOT / "pyproject.toml").is_file() else None


def shared_dir() -> Path:
    """The third-party data folder: ``TRIPSMT_SHARED``, else ``../shared`` beside the checkout
    (or beside the current directory for an installed tripsmt)."""
    env = os.environ.get("TRIPSMT_SHARED")
    if env:
        return Path(env).expanduser()
    base = PROJECT_ROOT if PROJECT_ROOT is not None else Path.cwd()
    return base.parent / "shared"


def resource_dir(name: str) -> Path:
    """A bundled folder (``data``, ``prompts``, ``models``, ``examples``) as a real path."""
    return Path(str(resources.files(f"tripsmt.{name}")))


DEMO_DB_NAME = "demo.sqlite"


def demo_db() -> Path:
    """The bundled demo database."""
    return resource_dir("data") / DEMO_DB_NAME


def default_db() -> Path:
    """The database used when ``--db`` is not given (``TRIPSMT_DB``, else the bundled demo)."""
    env = os.environ.get("TRIPSMT_DB")
    if env:
        return Path(env).expanduser()
    return demo_db()

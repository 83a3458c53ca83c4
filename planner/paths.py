"""Where things live: the bundled files and the database a command uses.

Bundled files (the demo database, prompts, the model registry, examples) are package data of
``tripsmt.data``, ``tripsmt.prompts``, ``tripsmt.models`` and ``tripsmt.examples``, found with
:mod:`importlib.resources` whether tripsmt runs from a checkout, an editable install or a wheel.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

def resource_dir(name: str) -> Path:
    """A bundled folder (``data``, ``prompts``, ``models``, ``examples``) as a real path."""
    return Path(str(resources.files(f"tripsmt.{name}")))


DEMO_DB_NAME = "demo.sqlite"


def demo_db() -> Path:
    """The bundled demo database."""
    return resource_dir("data") / DEMO_DB_NAME


@dataclass(frozen=True)
class DbChoice:
    """The database a command uses and where that choice came from."""

    path: Path
    source: str  # "--db" | "$TRIPSMT_DB" | "bundled demo"

    @property
    def is_bundled_demo(self) -> bool:
        return self.source == "bundled demo"


def choose_db(db: str | Path | None = None) -> DbChoice:
    """The database to use: ``db`` when given (``--db``), else ``$TRIPSMT_DB``, else the bundled demo.
    The path is made absolute here, so that a relative ``--db tp.sqlite`` means the same file in
    the sandbox's child (which runs in a folder of its own) as in the command."""
    from tripsmt.planner.files import user_path

    if db is not None:
        return DbChoice(Path(os.path.abspath(user_path(db, "--db"))), "--db")
    env = os.environ.get("TRIPSMT_DB")
    if env:
        return DbChoice(Path(os.path.abspath(user_path(env, "$TRIPSMT_DB"))), "$TRIPSMT_DB")
    return DbChoice(demo_db(), "bundled demo")

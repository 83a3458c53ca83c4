"""Shared fixtures: every test isolated from the user's environment, a tiny hand-made database,
and the ../shared folder with its two databases imported once per session.

Isolation (autouse, every test): the ``TRIPSMT_*`` variables (``TRIPSMT_DB``, ``TRIPSMT_SHARED``,
``TRIPSMT_MODEL``, …) are removed, ``HOME`` is a fresh temporary folder per test and the XDG
folders point into it - except ``XDG_CACHE_HOME``, one temporary folder per session, so that an
expensive cache (a model's hash) is computed once per run, never in the real home. pip keeps
the user's configuration file (its package index), which is the machine's, not a test input.
The shared folder is resolved once, here at session start (before any isolation), and reaches
tests only through the ``shared`` fixture.

Under ``CI=true`` nothing that a test needs may be missing silently: a missing shared folder,
llama-cpp-python or model fails the tests that need it instead of skipping them
(:func:`skip_or_fail`), a run that selected model tests of which none passed fails, and so does
a run that selected no test at all (pytest's exit 5, which is a success locally).
"""

from __future__ import annotations

import importlib
import os
from pathlib import Path
from types import ModuleType
from typing import NoReturn

import pytest

from tripsmt.planner.db.writer import Writer
from tripsmt.planner.spec import TripSpec

#: the checkout the tests run from
CHECKOUT = Path(__file__).resolve().parent.parent


def shared_dir() -> Path:
    """The third-party data folder: ``TRIPSMT_SHARED``, else ``../shared`` beside the checkout."""
    env = os.environ.get("TRIPSMT_SHARED")
    return Path(env).expanduser() if env else CHECKOUT.parent / "shared"


#: the shared data folder as the session found it (``TRIPSMT_SHARED`` or ``../shared``)
SHARED_DIR = shared_dir()
#: the user's pip configuration, kept for tests that run pip (its index is the machine's)
_PIP_CONFIG = Path.home() / ".config" / "pip" / "pip.conf"


#: the model tests this run selected, and how many of them passed (the hooks below count)
_MODEL_TESTS = {"selected": 0, "passed": 0}


def in_ci() -> bool:
    return os.environ.get("CI", "").strip().lower() in ("true", "1", "yes")


@pytest.fixture(scope="session")
def _session_cache(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("xdg-cache")


@pytest.fixture(autouse=True)
def isolated_environment(monkeypatch, tmp_path_factory, _session_cache) -> Path:
    """Every test runs without the user's TRIPSMT_* variables and with a home of its own."""
    for name in list(os.environ):
        if name.startswith("TRIPSMT_"):
            monkeypatch.delenv(name)
    if "PIP_CONFIG_FILE" not in os.environ and _PIP_CONFIG.is_file():
        monkeypatch.setenv("PIP_CONFIG_FILE", str(_PIP_CONFIG))
    home = tmp_path_factory.mktemp("home")
    monkeypatch.setenv("HOME", str(home))
    monkeypatch.setenv("XDG_CONFIG_HOME", str(home / ".config"))
    monkeypatch.setenv("XDG_DATA_HOME", str(home / ".local" / "share"))
    monkeypatch.setenv("XDG_CACHE_HOME", str(_session_cache))
    return home


@pytest.fixture
def endless_stdin(monkeypatch):
    """``/dev/zero`` opened for reading (one line that never ends), and typer's test runner made
    to take it as ``input=`` (it takes bytes only)."""
    import typer.testing

    given = typer.testing.make_input_stream
    monkeypatch.setattr(typer.testing, "make_input_stream",
                        lambda data, charset: data if hasattr(data, "read") else given(data, charset))
    with open("/dev/zero", "rb") as zero:
        yield zero


def build_tiny_db(path: Path) -> Path:
    """Four cities in two states with a little of everything; small enough to reason about by hand.

    Alpha(Westland) <-> Beta(Eastland) by flight on 2022-03-01 and 2022-03-03 and by road;
    Beta <-> Gamma(Eastland) by road only; Delta(Eastland) is reachable from nowhere.
    """
    with Writer(path, kind="fixture", source="tests/conftest.py") as w:
        w.states(["Westland", "Eastland"])
        w.cities(
            [
                {"name": "Alpha", "state": "Westland", "latitude": 40.0, "longitude": -100.0},
                {"name": "Beta", "state": "Eastland", "latitude": 41.0, "longitude": -90.0},
                {"name": "Gamma", "state": "Eastland", "latitude": 42.0, "longitude": -89.0},
                {"name": "Delta", "state": "Eastland", "latitude": 43.0, "longitude": -88.0},
            ]
        )
        w.flights(
            [
                {"flight_number": "F001", "origin": "Alpha", "destination": "Beta", "date": "2022-03-01",
                 "dep_time": "08:00", "arr_time": "09:30", "duration": "1 hours 30 minutes", "price": 100,
                 "distance_km": 850.0},
                {"flight_number": "F002", "origin": "Alpha", "destination": "Beta", "date": "2022-03-01",
                 "dep_time": "19:00", "arr_time": "20:30", "duration": "1 hours 30 minutes", "price": 60,
                 "distance_km": 850.0},
                {"flight_number": "F003", "origin": "Beta", "destination": "Alpha", "date": "2022-03-03",
                 "dep_time": "12:00", "arr_time": "13:30", "duration": "1 hours 30 minutes", "price": 80,
                 "distance_km": 850.0},
            ]
        )
        w.driving(
            [
                {"origin": "Alpha", "destination": "Beta", "duration": "9 hours 10 mins", "distance_km": 900.0},
                {"origin": "Beta", "destination": "Alpha", "duration": "9 hours 12 mins", "distance_km": 905.0},
                {"origin": "Beta", "destination": "Gamma", "duration": "1 hour 5 mins", "distance_km": 100.0},
                {"origin": "Gamma", "destination": "Beta", "duration": "1 hour 5 mins", "distance_km": 100.0},
                {"origin": "Gamma", "destination": "Alpha", "duration": "1 day 2 hours", "distance_km": 2500.0,
                 "flags": "multi_day_drive"},
            ]
        )
        w.restaurants(
            [
                {"name": f"{city} Diner {i}", "city": city, "cuisines": cuisines, "average_cost": cost, "rating": 4.0}
                for city in ("Alpha", "Beta", "Gamma")
                for i, (cuisines, cost) in enumerate(
                    [("American, Cafe", 10), ("Chinese, Tea", 20), ("Italian, Pizza", 30),
                     ("Indian", 15), ("Mexican, BBQ", 25), ("French, Desserts", 40)]
                )
            ]
        )
        w.attractions(
            [{"name": f"{city} Museum {i}", "city": city, "latitude": 0.0, "longitude": 0.0}
             for city in ("Alpha", "Beta", "Gamma") for i in range(4)]
        )
        w.accommodations(
            [
                {"name": "Beta Loft", "city": "Beta", "room_type": "Entire home/apt", "price": 200,
                 "minimum_nights": 1, "maximum_occupancy": 4, "rating": 4.5, "house_rules": "No smoking"},
                {"name": "Beta Room", "city": "Beta", "room_type": "Private room", "price": 50,
                 "minimum_nights": 2, "maximum_occupancy": 1, "rating": 3.0, "house_rules": "No parties & No pets"},
                {"name": "Beta Bunk", "city": "Beta", "room_type": "Shared room", "price": 20,
                 "minimum_nights": 5, "maximum_occupancy": 2, "rating": 2.0, "house_rules": ""},
                {"name": "Gamma House", "city": "Gamma", "room_type": "Entire home/apt", "price": 120,
                 "minimum_nights": 1, "maximum_occupancy": 6, "rating": 4.0, "house_rules": "No visitors"},
                {"name": "Alpha Inn", "city": "Alpha", "room_type": "Private room", "price": 70,
                 "minimum_nights": 1, "maximum_occupancy": 2, "rating": 4.0, "house_rules": ""},
            ]
        )
        w.finish(created_at="2022-01-01T00:00:00+00:00")
    return path


def tiny_spec(**changes) -> TripSpec:
    """The trip the tests plan on the tiny database: Alpha -> Beta, 3 days from 2022-03-01, one
    person, $2,000; ``changes`` replace fields (``local_constraint`` is merged key by key)."""
    data = {
        "idx": 1, "org": "Alpha", "dest": "Beta", "days": 3, "visiting_city_number": 1,
        "date": ["2022-03-01", "2022-03-02", "2022-03-03"], "people_number": 1, "budget": 2000,
        "local_constraint": {"house rule": None, "cuisine": None, "room type": None, "transportation": None},
        "level": "easy",
    }
    lc = changes.pop("local_constraint", None)
    data.update(changes)
    if lc:
        data["local_constraint"] = {**data["local_constraint"], **lc}
    return TripSpec.from_dict(data)


@pytest.fixture(scope="session")
def tiny_db(tmp_path_factory) -> Path:
    return build_tiny_db(tmp_path_factory.mktemp("tiny") / "tiny.sqlite")


def skip_or_fail(why: str) -> NoReturn:
    """Skip the test (or the module) for a missing requirement; under CI=true, fail it instead."""
    if in_ci():
        pytest.fail(f"{why}; CI=true requires it", pytrace=False)
    pytest.skip(why, allow_module_level=True)


def need_module(name: str, why: str) -> ModuleType:
    """``import name``, or :func:`skip_or_fail` saying what it is for."""
    try:
        return importlib.import_module(name)
    except ImportError:
        skip_or_fail(f"{name} is not installed ({why})")


def need_model() -> None:
    """llama-cpp-python and the bundled (or $TRIPSMT_MODEL) model, or :func:`skip_or_fail`."""
    need_module("llama_cpp", "the model tests run the real model with it: make test-model installs it")
    from tripsmt.planner.llm.errors import ModelNotFound
    from tripsmt.planner.llm.models import resolve_model

    try:
        resolve_model(None)
    except ModelNotFound as exc:
        skip_or_fail(f"no model: {exc}")


def _shared_folder(sub: str) -> Path:
    """``SHARED_DIR / sub``; skipped when absent, a failure under CI=true."""
    folder = SHARED_DIR / sub
    if not folder.is_dir():
        skip_or_fail(f"shared data folder {folder} not found (set TRIPSMT_SHARED to the folder holding {sub}/)")
    return folder


@pytest.fixture(scope="session")
def shared() -> Path:
    """The ../shared folder (resolved at session start) with its TravelPlanner data."""
    _shared_folder("travelplanner")
    return SHARED_DIR


@pytest.fixture(scope="session")
def shared_tp_db(shared, tmp_path_factory) -> Path:
    """The shared TravelPlanner folder, imported once per session (every test uses this one)."""
    from tripsmt.planner.db.travelplanner import import_travelplanner

    out = tmp_path_factory.mktemp("shared_tp") / "travelplanner.sqlite"
    import_travelplanner(shared / "travelplanner" / "database", out)
    return out


@pytest.fixture(scope="session")
def shared_uc_db(shared, tmp_path_factory) -> Path:
    """The shared UnsatChristmas folder, imported once per session."""
    from tripsmt.planner.db.unsatchristmas import import_unsatchristmas

    folder = _shared_folder("unsatchristmas")
    out = tmp_path_factory.mktemp("shared_uc") / "unsatchristmas.sqlite"
    import_unsatchristmas(folder / "database", out)
    return out


@pytest.fixture(scope="session")
def llama_backend():
    """The real bundled model through the llama-cpp backend (for tests marked ``model``); skipped
    with the reason when llama-cpp-python or the model is not installed (failed under CI=true)."""
    from tripsmt.planner.llm.registry import get_backend

    need_model()
    return get_backend("llama-cpp")


# ------------------------------------------------------------ what a run must have done
def pytest_collection_finish(session) -> None:
    _MODEL_TESTS["selected"] = sum(1 for item in session.items if item.get_closest_marker("model"))


def pytest_runtest_logreport(report) -> None:
    if report.when == "call" and report.passed and "model" in report.keywords:
        _MODEL_TESTS["passed"] += 1


def pytest_sessionfinish(session, exitstatus) -> None:
    """An empty selection is no failure locally (pytest's exit 5); under CI=true it is, and so is
    a run that selected model tests of which none passed (all skipped, say): nothing was shown."""
    selected = _MODEL_TESTS["selected"]
    if exitstatus == pytest.ExitCode.NO_TESTS_COLLECTED and not in_ci():
        session.exitstatus = pytest.ExitCode.OK
    elif in_ci() and selected and not _MODEL_TESTS["passed"] and exitstatus == pytest.ExitCode.OK:
        session.exitstatus = pytest.ExitCode.TESTS_FAILED
        reporter = session.config.pluginmanager.get_plugin("terminalreporter")
        if reporter is not None:
            reporter.write_line(f"error: {selected} model test(s) selected and none passed; CI=true requires them")

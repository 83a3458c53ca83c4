"""``tripsmt parse`` (a request -> the spec with provenance) and ``tripsmt bench parse``."""

from __future__ import annotations

import datetime as _dt
from pathlib import Path

import typer
from tripsmt.cli.common import (MAX_ROWS, DbOption, JsonOption, ParseMode, counting, db_path, print_result, reported_errors)

ModeOption = typer.Option(ParseMode.extractor, "--mode", help="extractor (no model), fused (extractor + model questions) or llm (model alone)")
BackendOption = typer.Option(None, "--backend", help="language-model backend for fused/llm modes (default: llama-cpp)")
ModelOption = typer.Option(None, "--model", help="model file or name for the backend (default: $TRIPSMT_MODEL or the bundled one)")
QueriesOption = typer.Option(..., "--queries", help="JSON lines: 'query' text plus the gold fields")
BenchDbOption = typer.Option(None, "--db", help="database for the queries (default: $TRIPSMT_DB or the demo); "
                             "lines marked \"db\": \"demo\" always use the bundled demo")
LimitOption = typer.Option(None, "--limit", min=1, max=MAX_ROWS, help="only the first N queries")
CalibrateOption = typer.Option(False, "--calibrate", help="fused mode: ask the model every question on every query, keep "
                               "no answer, and report how often it is right at each confidence (to choose thresholds)")
RecordOption = typer.Option(False, "--record", help="fused/llm: write each model call as a stub transcript (models/stub/)")
TodayOption = typer.Option(None, "--today", help="the date to read 'next Friday' and dates without a year against (YYYY-MM-DD)")


def _today(value: str | None) -> _dt.date | None:
    from tripsmt.planner.errors import SpecError

    if value is None:
        return None
    from tripsmt.planner import limits

    try:
        return limits.trip_date(value, "--today")
    except SpecError as exc:
        raise SpecError(exc.message, hint="use YYYY-MM-DD") from None


def _backend(mode: str, name: str | None, model: str | None, record: bool = False, quiet: bool = False):
    if mode == "extractor":
        return None
    from tripsmt.cli.model import backend_from_options
    from tripsmt.planner.llm.registry import DEFAULT_BACKEND

    return backend_from_options(name or DEFAULT_BACKEND, model=model, record=record, quiet=quiet)


def parse_command(
    query: str = typer.Argument(..., help="the request in plain English, or - to read it from stdin"),
    db: Path | None = DbOption,
    mode: ParseMode = ModeOption,
    backend: str | None = BackendOption,
    model: str | None = ModelOption,
    today: str | None = TodayOption,
    record: bool = RecordOption,
    json_out: bool = JsonOption,
) -> None:
    """Read a travel request and print the spec it states, field by field, with where each value came from.

    Fields the request does not state are shown as missing (never guessed). Exit codes: 0 parsed,
    2 the request names a place the database does not have (or another input problem), 3 database problem.
    """
    from tripsmt.planner.db.queries import TravelDB
    from tripsmt.planner.extract import parse_request
    from tripsmt.planner.pipeline import read_request

    mode = ParseMode(mode).value
    with reported_errors():
        text = read_request(query).strip()
        day = _today(today)
        path = db_path(db)
        if not path.exists():
            from tripsmt.planner.errors import DatabaseError

            raise DatabaseError(f"database {path} does not exist", hint="build one with `tripsmt db import` or omit --db")
        travel_db = TravelDB(path)
        req = parse_request(text, travel_db, backend=_backend(mode, backend, model, record, json_out), mode=mode,
                            today=day)
        print_result(req, json_out)
        if req.problems:
            p = req.problems[0]
            from tripsmt.planner.errors import SpecError

            raise SpecError(p.message, hint=p.hint)


def bench_parse_command(
    queries: Path = QueriesOption,
    db: Path | None = BenchDbOption,
    mode: ParseMode = ModeOption,
    backend: str | None = BackendOption,
    model: str | None = ModelOption,
    today: str | None = TodayOption,
    limit: int | None = LimitOption,
    calibrate: bool = CalibrateOption,
    record: bool = RecordOption,
    json_out: bool = JsonOption,
) -> None:
    """Parse every query of a file and print per-field accuracy, all-fields-right and seconds per query."""
    from tripsmt.planner.bench import parse as bench
    from tripsmt.planner.db.queries import TravelDB
    from tripsmt.planner.paths import demo_db

    mode = ParseMode(mode).value
    with reported_errors():
        qs = bench.load_queries(queries)
        if limit:
            qs = qs[:limit]
        day = _today(today)
        dbs: dict[str, TravelDB] = {}

        def db_for(q):
            key = str(demo_db() if q.get("db") == bench.DEMO else db_path(db))
            if key not in dbs:
                if not Path(key).exists():
                    from tripsmt.planner.errors import DatabaseError

                    raise DatabaseError(f"database {key} does not exist",
                                        hint="import TravelPlanner's with `tripsmt db import … --out tp.sqlite` and pass --db tp.sqlite")
                dbs[key] = TravelDB(key)
            return dbs[key]

        be = _backend(mode, backend, model, record)
        with counting(f"parsing ({mode})", len(qs), json_out) as done:

            def step(r) -> None:
                done(f"{r.id}: {'all right' if r.all_right else 'misses'}")

            result = bench.run(qs, db_for, mode=mode, backend=be, today=day, input_name=str(queries), progress=step,
                               calibrate=calibrate)
        print_result(result, json_out)

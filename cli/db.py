"""``tripsmt db …``: import, generate, inspect and search databases.

Thin on purpose: each command parses its flags, calls one function of ``tripsmt.planner.db`` and
renders the result with rich (or prints JSON with ``--json``). Sections:

* importers - ``db import`` (TravelPlanner), ``db import-unsatchristmas``;
* generators - ``db build-demo`` (added by the demo generator);
* inspection - ``db info``;
* look-ups - ``db search cities|flights|driving|restaurants|attractions|accommodations|rejects``.
"""

from __future__ import annotations

import inspect
import json
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Optional

import typer
from rich.markup import escape
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table
from rich.text import Text

from tripsmt.cli import db_demo
from tripsmt.cli.common import (
    check_amount,
    MAX_ROWS,
    TYPER_SETTINGS,
    DbOption,
    JsonOption,
    console,
    db_path,
    err_console,
    print_json,
    reported_errors,
)
from tripsmt.planner.render import plural
from tripsmt.planner.status import Status

app = typer.Typer(**TYPER_SETTINGS)
search_app = typer.Typer(**TYPER_SETTINGS)
app.add_typer(
    search_app,
    name="search",
    help="Look things up in a database: a rich table, or a JSON list of objects with --json.",
)

LimitOption = typer.Option(20, "--limit", "-n", min=0, max=MAX_ROWS, help="show at most N rows (0: all)")


# ============================================================================= importers


@contextmanager
def _progress() -> Iterator[Callable[[str, int, Optional[int]], None]]:
    """A rich progress bar per file read, on stderr; yields the importer's callback."""
    bars = Progress(
        TextColumn("{task.description:<44}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        console=err_console,
    )
    tasks: dict[str, Any] = {}

    def callback(step: str, done: int, total: Optional[int]) -> None:
        if step not in tasks:
            tasks[step] = bars.add_task(step, total=total)
        bars.update(tasks[step], completed=done, total=total)

    with bars:
        yield callback


def _print_import(result, label: str) -> None:
    console.print(_stats_table(result.tables, title=escape(f"{label} → {result.out}")))
    console.print(f"imported in {result.seconds:.1f} s", highlight=False)
    if result.meta.get("partial_flights") == "1":
        console.print(
            "[yellow]note:[/] the flights file is not the full official table: "
            "this is a partial-flights sandbox (meta partial_flights=1)",
            highlight=False,
        )
    if result.unlisted_cities:
        shown = ", ".join(result.unlisted_cities[:8]) + (" …" if len(result.unlisted_cities) > 8 else "")
        console.print(
            f"[yellow]note:[/] {plural(len(result.unlisted_cities), 'city', 'cities')} used by the data "
            f"{'is' if len(result.unlisted_cities) == 1 else 'are'} not in the city list (rows kept, no state): "
            f"{escape(shown)}",
            highlight=False,
        )


def _import_json(result) -> dict[str, Any]:
    return {"out": str(result.out), "seconds": round(result.seconds, 2), "tables": result.tables,
            "meta": result.meta, "unlisted_cities": result.unlisted_cities}


OutDbOption = typer.Option(..., "--out", "-o", help="database file to write (replaced if it exists)", dir_okay=False)


@app.command("import")
def import_command(
    path: Path = typer.Argument(..., help="TravelPlanner's database/ folder (or the folder holding it)"),
    out: Path = OutDbOption,
    as_json: bool = JsonOption,
) -> None:
    """Import a TravelPlanner database/ folder (accommodations, attractions, restaurants, flights, distances)."""
    from tripsmt.planner.db.travelplanner import import_travelplanner

    with reported_errors():
        with _progress() as progress:
            result = import_travelplanner(path, out, progress=progress)
        if as_json:
            print_json(_import_json(result))
        else:
            _print_import(result, "TravelPlanner")


@app.command("import-unsatchristmas")
def import_unsatchristmas_command(
    path: Path = typer.Argument(..., help="the UnsatChristmas database/ folder (or the folder holding it)"),
    out: Path = OutDbOption,
    as_json: bool = JsonOption,
) -> None:
    """Import the paper's UnsatChristmas folder (weekly flights, attractions; fixed meal and night prices)."""
    from tripsmt.planner.db.unsatchristmas import import_unsatchristmas

    with reported_errors():
        with _progress() as progress:
            result = import_unsatchristmas(path, out, progress=progress)
        if as_json:
            print_json(_import_json(result))
        else:
            _print_import(result, "UnsatChristmas")


# ============================================================================ generators

app.command("build-demo")(db_demo.build_demo_command)


@app.command("build-stress")
def build_stress_command(
    src: Path = typer.Argument(..., help="database to densify (e.g. an imported TravelPlanner database)"),
    out: Path = typer.Option(..., "--out", help="database file to write", dir_okay=False),
    factor: int = typer.Option(10, "--factor", min=2, max=100, help="options per original flight and place"),
    as_json: bool = JsonOption,
) -> None:
    """A densified copy for scaling benchmarks: every flight, restaurant, attraction, stay ×FACTOR."""
    from tripsmt.planner.db import schema
    from tripsmt.planner.db.stress import densify
    from tripsmt.planner.files import atomic_path

    with reported_errors():
        schema.connect(src).close()  # the source is checked before anything is written
        # densify writes in place: build in a temporary file beside --out, renamed when complete
        with atomic_path(out, "--out", inputs=[src]) as tmp, Status(err_console, escape(f"densifying {src} ×{factor}")):
            densify(src, tmp, factor=factor)
        if as_json:
            print_json({"out": str(out), "source": str(src), "factor": factor})
        else:
            console.print(f"wrote {escape(str(out))}: every flight route and place ×{factor} (meta kind stress-…)",
                          highlight=False)


# ============================================================================ inspection


def _stats_table(tables: dict[str, dict[str, int]], title: str | None = None) -> Table:
    t = Table(title=title, title_justify="left")
    t.add_column("table")
    for col in ("records", "rows", "rejected", "flagged"):
        t.add_column(col, justify="right")
    for name, s in tables.items():
        per_line = f" ({s['csv_records']:,} CSV lines)" if "csv_records" in s else ""
        t.add_row(
            name,
            f"{s['records']:,}{per_line}",
            f"{s['rows']:,}",
            f"[red]{s['rejected']:,}[/]" if s["rejected"] else "0",
            f"[yellow]{s['flagged']:,}[/]" if s["flagged"] else "0",
        )
    return t


def _short(value: Any, width: int = 110) -> str:
    text = value if isinstance(value, str) else json.dumps(value, ensure_ascii=False)
    text = "" if text is None else text
    return text if len(text) <= width else text[: width - 1] + "…"


@app.command("info")
def info_command(db: Optional[Path] = DbOption, as_json: bool = JsonOption) -> None:
    """Per-table records, rows, rejected and flagged counts, and the database's metadata."""
    from tripsmt.planner.db import info, schema

    with reported_errors():
        path = db_path(db)
        conn = schema.connect(path)
        data = info.database_info(conn)
        if as_json:
            print_json(data)
            return
        console.print(_stats_table(data["tables"], title=escape(f"{path} ({data['meta'].get('kind', '?')})")))
        reasons = info.reject_reasons(conn)
        if reasons:
            t = Table(title="rejected records", title_justify="left")
            t.add_column("table")
            t.add_column("reason")
            t.add_column("records", justify="right")
            for r in reasons[:30]:
                t.add_row(r["table"], Text(r["reason"]), f"{r['count']:,}")
            console.print(t)
        m = Table(title="meta", title_justify="left")
        m.add_column("key")
        m.add_column("value", overflow="fold")
        for key, value in sorted(data["meta"].items()):
            m.add_row(key, Text(_short(value)))
        console.print(m)
        console.print("[dim](--json prints every value in full)[/]")


# =============================================================================== look-ups


def _cell(value: Any) -> str:
    if value is None:
        return ""
    if isinstance(value, float):
        return f"{value:g}"
    if isinstance(value, (dict, list)):
        return _short(value, 80)
    return _short(str(value), 80)


#: short column headings for the search tables
_HEADINGS = {
    "flight_number": "flight", "weekday_name": "weekday", "dep_time": "dep", "arr_time": "arr",
    "new_day": "+day", "distance_km": "km", "self_driving_cost": "self-drive $", "taxi_cost": "taxi $",
    "average_cost": "cost", "room_type": "room type", "minimum_nights": "min nights",
    "maximum_occupancy": "max people", "house_rules": "house rules", "review_count": "reviews",
    "table_name": "table",
}


#: search kind -> (one, many) as the result line counts them
_NOUNS = {
    "cities": ("city", "cities"), "flights": ("flight", "flights"), "driving": ("drive", "drives"),
    "restaurants": ("restaurant", "restaurants"), "attractions": ("attraction", "attractions"),
    "accommodations": ("accommodation", "accommodations"), "rejects": ("reject", "rejects"),
}


def _search(db: Optional[Path], as_json: bool, run: Callable[[Any], Any]) -> None:
    """Open the database, run one ``tripsmt.planner.db.info.search_*`` and render its result."""
    from tripsmt.planner.db import schema

    with reported_errors():
        conn = schema.connect(db_path(db))
        result = run(conn)
        if as_json:
            print_json(result.rows)
            return
        if not result.rows:
            console.print(f"no {_NOUNS.get(result.kind, (result.kind, result.kind))[1]} found", highlight=False)
            return
        columns = [("weekday_name" if c == "weekday" else c) for c in result.columns]
        # a column empty in every row (no airline in TravelPlanner, no flags) says nothing
        columns = [c for c in columns if any(r.get(c) not in (None, "") for r in result.rows)]
        t = Table()
        for c in columns:
            t.add_column(_HEADINGS.get(c, c.replace("_", " ")), no_wrap=c in ("flight_number", "dep_time", "arr_time"))
        for r in result.rows:
            t.add_row(*(Text(_cell(r.get(c))) for c in columns))
        console.print(t)
        one, many = _NOUNS.get(result.kind, (result.kind, result.kind))
        if result.truncated:
            shown = f"{len(result.rows):,} of {plural(result.total, one, many)} (use --limit)"
        else:
            shown = plural(len(result.rows), one, many)
        console.print(f"[dim]{escape(shown)}[/]", highlight=False)


def _searching(fn: Callable[..., dict[str, Any]]) -> Callable[..., dict[str, Any]]:
    """Register ``fn`` as ``db search <name>`` (``fn`` is ``search_<name>``): its own options, then
    --limit, --db and --json. ``fn`` returns the keywords its options give
    ``tripsmt.planner.db.info.search_<name>``."""
    name = fn.__name__.removeprefix("search_")
    keyword = inspect.Parameter.KEYWORD_ONLY
    own = [p.replace(kind=keyword) for p in inspect.signature(fn, eval_str=True).parameters.values()]
    common = [inspect.Parameter("limit", keyword, default=LimitOption, annotation=int),
              inspect.Parameter("db", keyword, default=DbOption, annotation=Optional[Path]),
              inspect.Parameter("as_json", keyword, default=JsonOption, annotation=bool)]

    def command(*, limit: int, db: Optional[Path], as_json: bool, **options: Any) -> None:
        from tripsmt.planner.db import info

        search = getattr(info, f"search_{name}")
        _search(db, as_json, lambda conn: search(conn, **fn(**options), limit=limit))

    command.__name__, command.__doc__ = fn.__name__, fn.__doc__
    command.__signature__ = inspect.Signature(own + common)  # type: ignore[attr-defined]
    search_app.command(name)(command)
    return fn


@_searching
def search_cities(
    state: Optional[str] = typer.Option(None, "--state", help="only cities in this state"),
    name: Optional[str] = typer.Option(None, "--name", help="only cities whose name contains this"),
) -> dict[str, Any]:
    """Cities (and their states)."""
    return {"state": state, "name": name}


@_searching
def search_flights(
    origin: str = typer.Option(..., "--from", help="origin city"),
    destination: str = typer.Option(..., "--to", help="destination city"),
    date: Optional[str] = typer.Option(None, "--date", help="YYYY-MM-DD; weekly flights match by weekday"),
) -> dict[str, Any]:
    """Flights on a route (dated, or weekly-scheduled)."""
    return {"origin": origin, "destination": destination, "date": date}


@_searching
def search_driving(
    origin: str = typer.Option(..., "--from", help="origin city"),
    destination: str = typer.Option(..., "--to", help="destination city"),
) -> dict[str, Any]:
    """The drive between two cities: duration, distance, self-driving and taxi cost."""
    return {"origin": origin, "destination": destination}


@_searching
def search_restaurants(
    city: str = typer.Option(..., "--city", help="city"),
    cuisine: Optional[str] = typer.Option(None, "--cuisine", help="only restaurants serving this cuisine"),
) -> dict[str, Any]:
    """Restaurants in a city, cheapest first."""
    return {"city": city, "cuisine": cuisine}


@_searching
def search_attractions(
    city: str = typer.Option(..., "--city", help="city"),
    category: Optional[str] = typer.Option(None, "--category", help="only attractions of this category"),
) -> dict[str, Any]:
    """Attractions in a city."""
    return {"city": city, "category": category}


@_searching
def search_accommodations(
    city: str = typer.Option(..., "--city", help="city"),
    room_type: Optional[str] = typer.Option(
        None, "--room-type", help="'Private room', 'entire room', 'shared', 'not shared room', …"
    ),
    allows: Optional[str] = typer.Option(
        None, "--allows", help="only places without the house rule 'No <this>' (pets, parties, smoking, …)"
    ),
    max_price: Optional[float] = typer.Option(None, "--max-price", callback=check_amount, help="at most this price a night"),
) -> dict[str, Any]:
    """Accommodations in a city, cheapest first."""
    return {"city": city, "room_type": room_type, "allows": allows, "max_price": max_price}


@_searching
def search_rejects(
    table: Optional[str] = typer.Option(None, "--table", help="only records rejected from this table"),
) -> dict[str, Any]:
    """Source records an import rejected, with the reason and the raw record."""
    return {"table": table}

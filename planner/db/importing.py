"""What every importer of a source folder shares: finding its files, reading CSV and text files
record by record, parsing the values, accounting for every record (a row or a reject with its
reasons), progress, and the result the CLI shows.

The importers (:mod:`tripsmt.planner.db.travelplanner`, :mod:`tripsmt.planner.db.unsatchristmas`)
describe their files and turn one record into one row; this module does the rest.
"""

from __future__ import annotations

import csv
import datetime as _dt
import json
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

from tripsmt.planner.db.writer import Writer, minute_of_day, parse_duration_minutes
from tripsmt.planner.errors import ImportFailure
from tripsmt.planner.files import input_file, user_path

#: ``progress(step, done, total)``: ``step`` names the file being read, ``done`` counts the
#: records read so far and ``total`` is an estimate of all of them (None when unknown).
#: Called with ``done == 0`` when a step starts and ``done == total`` when it ends.
ProgressFn = Callable[[str, int, "int | None"], None]

@dataclass
class ImportResult:
    """What an import produced (the CLI renders it)."""

    out: Path
    seconds: float
    tables: dict[str, dict[str, int]]
    meta: dict[str, str]
    unlisted_cities: list[str] = field(default_factory=list)


class RejectedRecord(ValueError):
    """A record cannot be stored; the message is the reject reason."""


def no_progress(step: str, done: int, total: int | None) -> None:
    """The default progress callback: silent."""


def resolve_folder(path: str | Path, marker: str, what: str) -> Path:
    """The import folder: ``path`` itself, or ``path/database`` when ``marker`` is only there."""
    p = user_path(path, "import folder", ImportFailure)
    if not p.exists():
        raise ImportFailure(f"folder {p} does not exist", hint=f"pass the {what} folder")
    if not p.is_dir():
        raise ImportFailure(f"{p} is not a folder", hint=f"pass the {what} folder, not a file")
    if not (p / marker).exists() and (p / "database" / marker).exists():
        p = p / "database"
    return p.resolve()


def require_file(folder: Path, rel: str, expected: str) -> Path:
    """``folder/rel``, or :class:`ImportFailure` naming the file and what it should hold."""
    f = folder / rel
    if not f.exists() and not f.is_symlink():
        raise ImportFailure(
            f"{folder} has no {rel}",
            hint=f"expected {rel}: {expected}",
        )
    input_file(f, "source file", ImportFailure, hint=f"expected {rel}: {expected}")  # no device, FIFO or folder
    return f


duration_minutes = lru_cache(maxsize=65536)(parse_duration_minutes)


def count_lines(path: Path) -> int:
    """Newlines in a file (fast; an estimate of its records for progress bars)."""
    n = 0
    last = b"\n"
    with open(path, "rb") as fh:
        while chunk := fh.read(1 << 20):
            n += chunk.count(b"\n")
            last = chunk[-1:]
    return n + (last != b"\n")


def read_csv(
    path: Path, rel: str, required: tuple[str, ...]
) -> Iterator[tuple[int, dict[str, str], str | None]]:
    """Stream a CSV file as ``(record number, record, problem)``.

    The record maps header names to stripped text (a leading unnamed column is under ``""``);
    ``problem`` is set when the record has the wrong number of fields. Raises
    :class:`ImportFailure` when the header lacks a ``required`` column or the file is unreadable.
    A UTF-8 byte-order mark is ignored.
    """
    try:
        fh = open(path, newline="", encoding="utf-8-sig")
    except OSError as exc:
        raise ImportFailure(f"cannot read {rel}: {exc.strerror}") from exc
    with fh:
        reader = csv.reader(fh)
        n = 0
        try:
            header = next(reader, None)
            if header is None:
                raise ImportFailure(f"{rel} is empty", hint=f"expected a header with {', '.join(required)}")
            header = [h.strip() for h in header]
            missing = [c for c in required if c not in header]
            if missing:
                raise ImportFailure(
                    f"{rel} lacks the column(s) {', '.join(repr(m) for m in missing)}",
                    hint=f"expected a header with {', '.join(required)}; found {', '.join(map(repr, header))}",
                )
            width = len(header)
            for row in reader:
                if not row:
                    continue
                n += 1
                problem = None
                if len(row) != width:
                    problem = f"wrong number of fields ({len(row)}, expected {width})"
                    row = (row + [""] * width)[:width] if len(row) < width else row
                rec = {h: (v or "").strip() for h, v in zip(header, row)}
                if len(row) > width:
                    rec["_extra"] = json.dumps(row[width:], ensure_ascii=False)
                yield n, rec, problem
        except csv.Error as exc:
            raise ImportFailure(f"{rel} is not a readable CSV file (record {n + 1}: {exc})") from exc
        except UnicodeDecodeError as exc:
            raise ImportFailure(
                f"{rel} is not UTF-8 text (record {n + 1}: {exc.reason})",
                hint="re-save the file as UTF-8",
            ) from exc


def read_lines(path: Path, rel: str) -> list[tuple[int, str]]:
    """The non-empty lines of a text file as ``(1-based line number, text)``; the last line
    counts whether or not it ends with a newline."""
    try:
        text = path.read_text(encoding="utf-8-sig")
    except OSError as exc:
        raise ImportFailure(f"cannot read {rel}: {exc.strerror}") from exc
    except UnicodeDecodeError as exc:
        raise ImportFailure(f"{rel} is not UTF-8 text ({exc.reason})", hint="re-save the file as UTF-8") from exc
    return [(i, line.strip()) for i, line in enumerate(text.splitlines(), start=1) if line.strip()]


@lru_cache(maxsize=65536)  # prices, distances and times repeat: millions of flights, few values
def parse_number(text: str | None, what: str) -> float | None:
    """``"131.0"`` -> 131.0, ``"1,234"`` -> 1234.0, ``"$46"`` -> 46.0, ``""`` -> None; else :class:`RejectedRecord`."""
    t = (text or "").strip().replace(",", "").lstrip("$").strip()
    if not t:
        return None
    try:
        value = float(t)
    except ValueError:
        raise RejectedRecord(f"bad {what} {text!r}") from None
    if value != value or value in (float("inf"), float("-inf")):
        raise RejectedRecord(f"bad {what} {text!r}")
    low, high = _value_bounds(what)
    if not low <= value <= high:  # what the solver could not use: an occupancy of 0, a price of 1e308
        raise RejectedRecord(f"{what} {text!r} is out of range ({low:g} to {high:g})")
    return value


def _value_bounds(what: str) -> tuple[float, float]:
    """The range a source number must be in to be stored (by what it is: planner.limits)."""
    from tripsmt.planner import limits

    if what.endswith(("price", "cost")):
        return 0.0, limits.MAX_PRICE
    return {"distance": (0.0, limits.MAX_KM), "rating": (0.0, 5.0), "review rate": (0.0, 5.0),
            "index": (0.0, float(limits.MAX_INDEX)), "review count": (0.0, 1e9), "minimum nights": (0.0, float(limits.MAX_NIGHTS)),
            "maximum occupancy": (1.0, float(limits.MAX_OCCUPANCY)), "latitude": (-90.0, 90.0),
            "longitude": (-180.0, 180.0)}.get(what, (-1e12, 1e12))


def parse_whole(text: str | None, what: str) -> int | None:
    """``"1.0"`` -> 1, ``"2"`` -> 2, ``""`` -> None; a fraction is a :class:`RejectedRecord`."""
    value = parse_number(text, what)
    if value is None:
        return None
    if value != int(value):
        raise RejectedRecord(f"{what} {text!r} is not a whole number")
    return int(value)


def flight_duration(text: str, reasons: list[str]) -> dict[str, Any]:
    """A flight row's ``duration`` (the source text, None when empty) and ``duration_minutes``;
    an unreadable duration adds its reason to ``reasons``."""
    minutes = None
    if text:
        try:
            minutes = duration_minutes(text)
        except ValueError:
            reasons.append(f"bad duration {text!r}")
    return {"duration": text or None, "duration_minutes": minutes}


def named_in_city(rec: dict[str, str], name: str, city: str) -> list[str]:
    """The reasons a place record cannot be used for lack of a name or a city."""
    return [f"no {what}" for what, col in (("name", name), ("city", city)) if not rec[col]]


def checked(row: dict[str, Any], reasons: list[str]) -> dict[str, Any]:
    """``row``, or :class:`RejectedRecord` with every reason found."""
    if reasons:
        raise RejectedRecord("; ".join(reasons))
    return row


@lru_cache(maxsize=4096)
def parse_date(text: str) -> str:
    """An ISO date from ``"2022-03-09"`` or ``"3/9/2022"``; else :class:`RejectedRecord`."""
    t = (text or "").strip()
    if not t:
        raise RejectedRecord("no date")
    try:
        return _dt.date.fromisoformat(t).isoformat()  # the usual case, and fast
    except ValueError:
        pass
    for fmt in ("%Y-%m-%d", "%m/%d/%Y", "%Y/%m/%d"):
        try:
            return _dt.datetime.strptime(t.split(" ")[0], fmt).date().isoformat()
        except ValueError:
            continue
    raise RejectedRecord(f"bad date {text!r}")


@lru_cache(maxsize=4096)
def hhmm(text: str, what: str) -> tuple[str, int]:
    """``"8:05"`` -> ``("08:05", 485)``; else :class:`RejectedRecord`."""
    try:
        m = minute_of_day(text)
    except ValueError:
        raise RejectedRecord(f"bad {what} {text!r}") from None
    if m >= 1440:  # "24:00" is midnight of the next day
        m -= 1440
    return f"{m // 60:02d}:{m % 60:02d}", m


class Ticker:
    """Calls ``progress`` every ``every`` records of one step."""

    def __init__(self, progress: ProgressFn, step: str, total: int | None, every: int = 1000):
        self.progress, self.step, self.total, self.every = progress, step, total, every
        self.done = 0
        progress(step, 0, total)

    def tick(self) -> None:
        self.done += 1
        if self.done % self.every == 0:
            self.progress(self.step, self.done, self.total if self.total is None else max(self.total, self.done))

    def close(self) -> None:
        self.progress(self.step, self.done, self.done)


def import_csv(
    w: Writer, table: str, path: Path, rel: str, columns: tuple[str, ...],
    to_row: Callable[[dict[str, str]], dict[str, Any]], progress: ProgressFn, every: int = 1000,
) -> int:
    """Read one CSV into ``table``: each record becomes a row (``to_row``) or a reject with its reasons.

    ``to_row`` raises :class:`RejectedRecord` for a record a planner cannot use; a record with the wrong
    number of fields is rejected with that reason too. Returns the number of records read.
    """
    step = Ticker(progress, rel, max(count_lines(path) - 1, 0), every=every)
    records = 0

    def rows():
        nonlocal records
        for n, rec, problem in read_csv(path, rel, columns):
            step.tick()
            records += 1
            reasons = [problem] if problem else []
            try:
                row = to_row(rec)
            except RejectedRecord as exc:
                reasons.append(str(exc))
            if reasons:
                w.reject(table, rel, n, "; ".join(reasons), rec)
            else:
                yield row

    getattr(w, table)(rows())
    w.count_records(table, records)
    step.close()
    return records


def stats(conn) -> dict[str, dict[str, int]]:
    return {
        r[0]: {"records": r[1], "rows": r[2], "rejected": r[3], "flagged": r[4]}
        for r in conn.execute("SELECT table_name, records, rows, rejected, flagged FROM import_stats")
    }


def unlisted_cities(conn) -> list[str]:
    """Cities used by a data table but absent from ``cities``."""
    used = " UNION ".join(
        f"SELECT {col} AS c FROM {t}"
        for t, cols in (
            ("flights", ("origin", "destination")),
            ("driving", ("origin", "destination")),
            ("restaurants", ("city",)),
            ("attractions", ("city",)),
            ("accommodations", ("city",)),
        )
        for col in cols
    )
    q = f"SELECT c FROM ({used}) WHERE c NOT IN (SELECT name FROM cities) ORDER BY c"
    return [r[0] for r in conn.execute(q)]

"""``tripsmt bench parse``: how well a parse mode reads requests, field by field.

A queries file holds one JSON object a line with TravelPlanner's fields as the gold answer and
``query`` as the text (TravelPlanner's own files, or tripsmt's corpus in ``tests/data/requests``).
A gold ``null`` for a required field means "the request does not state it": right only when the
field is reported missing. For a wish, ``null`` means no wish. A line may name its database
(``"db": "demo"`` for the bundled demo, ``"travelplanner"`` for the one given with ``--db``) and
the date it was written (``"today"``, for requests without a year).

Besides accuracy the bench counts **silent errors**: fields that are wrong *and* not marked
uncertain or missing, i.e. wrong values a person would not be asked to check; and how much the
flags mean: ``flag_precision`` is the share of flagged fields (uncertain or missing) that were
wrong or missing, ``flags_on_right_fields`` the number of right values flagged all the same (a
person asked to confirm what was read right). A line's ``classes`` (the phrasing classes it
exercises, tests/data/requests/README.md) give the same figures per class.
"""

from __future__ import annotations

import datetime as _dt
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from rich.console import Group
from rich.table import Table
from rich.text import Text
from tripsmt.planner.bench.timing import peak_rss_mb, percentile
from tripsmt.planner.errors import SpecError
from tripsmt.planner.extract.request import FIELDS, REQUIRED, SPEC_KEYS

#: the bundled demo database is named "demo" in a queries file
DEMO = "demo"


def load_queries(path: Path) -> list[dict[str, Any]]:
    """The queries of a file (read bounded, :func:`tripsmt.planner.files.read_text`); a line that
    is not a query with gold fields checked like a spec's (:func:`tripsmt.planner.spec.check_fields`)
    raises :class:`SpecError` naming the line."""
    from tripsmt.planner import limits
    from tripsmt.planner.files import parse_json, read_text
    from tripsmt.planner.spec import check_fields

    path = Path(path)
    out = []
    for n, line in enumerate(read_text(path, "queries file", SpecError).splitlines(), 1):
        if not line.strip():
            continue
        q = parse_json(line, f"{path}:{n}", SpecError)
        if not isinstance(q, dict) or not isinstance(q.get("query"), str):
            raise SpecError(f"{path}:{n}: each line needs a 'query' text and the gold fields",
                            hint="TravelPlanner's query files and tests/data/requests/*.jsonl have this shape")
        missing = [k for k in ("org", "dest", "days", "date", "people_number", "budget") if k not in q]
        if missing:
            raise SpecError(f"{path}:{n}: the gold lacks {', '.join(missing)}", hint="use null for a field the request leaves out")
        try:
            check_fields(q)
            if q.get("today") is not None:
                limits.trip_date(q["today"], "today")
            if q.get("db") is not None and not isinstance(q["db"], str):
                raise SpecError(f"db must be a text (\"demo\" or \"travelplanner\"), got {q['db']!r}"[:120])
        except SpecError as exc:
            raise SpecError(f"{path}:{n}: {exc.message}", hint=exc.hint) from None
        q.setdefault("_line", n)
        out.append(q)
    if not out:
        raise SpecError(f"queries file {path} holds no queries")
    return out


def gold_fields(q: dict[str, Any]) -> dict[str, Any]:
    lc = q.get("local_constraint") or {}
    gold = {n: q.get(n) for n in REQUIRED}
    for name, key in SPEC_KEYS.items():
        gold[name] = lc.get(key)
    return gold


def _norm(name: str, value: Any) -> Any:
    if name in ("house_rule", "cuisine"):
        if value in (None, "", []):
            return frozenset()
        return frozenset([value] if isinstance(value, str) else value)
    if name == "budget" and value is not None:
        return round(float(value), 2)
    if name in ("days", "visiting_city_number", "people_number") and value is not None:
        return int(value)
    if name == "dest" and isinstance(value, list):
        return tuple(value)
    if name == "date" and value is not None:
        return tuple(value)
    return value


def right(name: str, got: Any, gold: Any) -> bool:
    return _norm(name, got) == _norm(name, gold)


@dataclass
class QueryResult:
    id: Any
    right: dict[str, bool]
    got: dict[str, Any]
    gold: dict[str, Any]
    flagged: dict[str, bool]  # uncertain or missing
    seconds: float
    questions: list[dict] = field(default_factory=list)
    error: str | None = None
    classes: tuple[str, ...] = ()
    missing: dict[str, bool] = field(default_factory=dict)  # reported missing (no value)

    @property
    def all_right(self) -> bool:
        return all(self.right.values())

    @property
    def silent_errors(self) -> list[str]:
        return [n for n in FIELDS if not self.right[n] and not self.flagged[n]]

    @property
    def useful_flags(self) -> list[str]:
        """Flagged fields a person had to settle: wrong, or missing (the request does not say)."""
        return [n for n in FIELDS if self.flagged[n] and (not self.right[n] or self.missing.get(n, False))]

    @property
    def flags_on_right(self) -> list[str]:
        """Fields read right (with a value) and flagged all the same."""
        return [n for n in FIELDS if self.flagged[n] and self.right[n] and not self.missing.get(n, False)]


def flag_figures(results: list[QueryResult]) -> dict[str, Any]:
    """All-fields-right, silent errors and what the flags mean, over some results."""
    n = len(results)
    flagged = sum(sum(r.flagged.values()) for r in results)
    useful = sum(len(r.useful_flags) for r in results)
    return {
        "queries": n,
        "all_fields_right": round(sum(r.all_right for r in results) / n, 4) if n else None,
        "silent_errors": sum(len(r.silent_errors) for r in results),
        "flagged_fields": flagged,
        "flag_precision": round(useful / flagged, 4) if flagged else None,
        "flags_on_right_fields": sum(len(r.flags_on_right) for r in results),
    }


@dataclass
class ParseBench:
    input: str
    mode: str
    backend: str | None
    model: str | None
    results: list[QueryResult]
    wall_seconds: float
    peak_rss_mb: float = 0.0

    @property
    def n(self) -> int:
        return len(self.results)

    def field_accuracy(self) -> dict[str, float]:
        return {f: round(sum(r.right[f] for r in self.results) / self.n, 4) for f in FIELDS}

    def all_fields_right(self) -> float:
        return round(sum(r.all_right for r in self.results) / self.n, 4)

    def timing(self) -> dict[str, float | None]:
        secs = [r.seconds for r in self.results]
        return {
            "mean": round(sum(secs) / len(secs), 5), "p50": round(percentile(secs, 50), 5),
            "p95": round(percentile(secs, 95), 5), "max": round(max(secs), 5),
        }

    def question_stats(self) -> dict[str, Any]:
        """What the model was asked (fused mode), how often its answer and the extractor's were
        right, and the calibration the thresholds are chosen from."""
        asked = [q for r in self.results for q in r.questions]
        by_field: dict[str, dict[str, Any]] = {}
        answers: dict[str, list[tuple[float, bool]]] = {}
        for r in self.results:
            for q in r.questions:
                s = by_field.setdefault(q["field"], {"asked": 0, "model_right": 0, "extractor_right": 0,
                                                     "accepted": 0, "accepted_right": 0})
                s["asked"] += 1
                ok = right(q["field"], None if q["answer"] == "none" else q["answer"], r.gold[q["field"]])
                s["model_right"] += ok
                s["extractor_right"] += right(q["field"], q.get("before"), r.gold[q["field"]])
                if q["accepted"]:
                    s["accepted"] += 1
                    s["accepted_right"] += ok
                answers.setdefault(q["field"], []).append((q["confidence"], ok))
        for name, pairs in answers.items():
            by_field[name]["calibration"] = calibration(pairs)
            by_field[name]["recommended_threshold"] = recommend(pairs)
        return {"asked": len(asked), "accepted": sum(q["accepted"] for q in asked), "by_field": by_field}

    def by_class(self) -> dict[str, dict[str, Any]]:
        """:func:`flag_figures` for each phrasing class the queries are tagged with."""
        names = sorted({c for r in self.results for c in r.classes})
        return {c: flag_figures([r for r in self.results if c in r.classes]) for c in names}

    def misses(self) -> list[dict[str, Any]]:
        out = []
        for r in self.results:
            for f in FIELDS:
                if not r.right[f]:
                    out.append({"id": r.id, "field": f, "gold": r.gold[f], "got": r.got[f], "flagged": r.flagged[f]})
        return out

    def to_dict(self) -> dict[str, Any]:
        silent = [(r.id, n) for r in self.results for n in r.silent_errors]
        figures = flag_figures(self.results)
        return {
            "input": self.input,
            "mode": self.mode,
            "backend": self.backend,
            "model": self.model,
            "queries": self.n,
            "field_accuracy": self.field_accuracy(),
            "all_fields_right": self.all_fields_right(),
            "seconds_per_query": self.timing(),
            "wall_seconds": round(self.wall_seconds, 3),
            "peak_rss_mb": round(self.peak_rss_mb, 1),
            "flagged_share": round(sum(any(r.flagged.values()) for r in self.results) / self.n, 4),
            "silent_errors": len(silent),
            "flagged_fields": figures["flagged_fields"],
            "flag_precision": figures["flag_precision"],
            "flags_on_right_fields": figures["flags_on_right_fields"],
            # every field right, or every wrong one flagged (missing/uncertain) for the person to settle
            "right_or_flagged": round(sum(not r.silent_errors for r in self.results) / self.n, 4),
            "errors": sum(1 for r in self.results if r.error),
            "model_questions": self.question_stats(),
            "by_class": self.by_class(),
            "misses": self.misses(),
        }

    def __rich__(self) -> Group:
        acc = self.field_accuracy()
        table = Table(title=f"bench parse: {self.input} ({self.n} queries, {self.mode} mode)", title_justify="left")
        table.add_column("field")
        table.add_column("right", justify="right")
        for f, a in acc.items():
            table.add_row(f, f"{a:.3f}", style="red" if a < 0.95 else "")
        table.add_row("all fields right", f"{self.all_fields_right():.3f}", style="bold")
        t = self.timing()
        fig = flag_figures(self.results)
        parts: list[Any] = [table, Text(
            f"silent errors {fig['silent_errors']}; flags {fig['flagged_fields']}, precision "
            f"{_share(fig['flag_precision'])}, on right fields {fig['flags_on_right_fields']}", style="bold"),
            Text(f"seconds per query: mean {t['mean']:.4f}, p50 {t['p50']:.4f}, p95 {t['p95']:.4f}, max {t['max']:.4f}",
                 style="dim")]
        classes = self.by_class()
        if classes:
            ct = Table(title="per class", title_justify="left")
            for c in ("class", "queries", "all right", "silent errors", "flag precision", "flags on right fields"):
                ct.add_column(c, justify="left" if c == "class" else "right")
            for name, f in classes.items():
                ct.add_row(name, str(f["queries"]), _share(f["all_fields_right"]), str(f["silent_errors"]),
                           _share(f["flag_precision"]), str(f["flags_on_right_fields"]),
                           style="red" if f["silent_errors"] else "")
            parts.append(ct)
        qs = self.question_stats()
        if qs["asked"]:
            parts.append(Text(f"model questions: {qs['asked']} asked, {qs['accepted']} accepted", style="dim"))
        misses = self.misses()
        if misses:
            mt = Table(title="misses", title_justify="left")
            for c in ("id", "field", "gold", "got", "flagged"):
                mt.add_column(c, overflow="fold")
            for m in misses[:40]:
                mt.add_row(str(m["id"]), m["field"], str(m["gold"]), str(m["got"]), "yes" if m["flagged"] else "no")
            parts.append(mt)
            if len(misses) > 40:
                parts.append(Text(f"… and {len(misses) - 40} more (see --json)", style="dim"))
        return Group(*parts)


def _share(x: float | None) -> str:
    return "—" if x is None else f"{x:.3f}"


CALIBRATION_POINTS = (0.5, 0.6, 0.7, 0.8, 0.9, 0.95, 0.98, 0.99)
#: a threshold is recommended only where the model's kept answers were right this often, on this many
TARGET_PRECISION, MIN_ANSWERS = 0.99, 10


def calibration(pairs: list[tuple[float, bool]]) -> list[dict[str, Any]]:
    out = []
    for t in CALIBRATION_POINTS:
        kept = [ok for conf, ok in pairs if conf >= t]
        out.append({"threshold": t, "kept": len(kept), "right": sum(kept),
                    "precision": round(sum(kept) / len(kept), 4) if kept else None})
    return out


def recommend(pairs: list[tuple[float, bool]]) -> float | None:
    """The lowest confidence at which the model's answers were right ≥ 99 % on ≥ 10 answers (None: never)."""
    for conf in sorted({c for c, _ in pairs}):
        kept = [ok for c, ok in pairs if c >= conf]
        if len(kept) >= MIN_ANSWERS and sum(kept) / len(kept) >= TARGET_PRECISION:
            return round(conf, 4)
    return None


def run(
    queries: list[dict[str, Any]],
    db_for: Callable[[dict[str, Any]], Any],
    *,
    mode: str = "extractor",
    backend=None,
    today: _dt.date | None = None,
    input_name: str = "",
    progress: Callable[[QueryResult], None] | None = None,
    calibrate: bool = False,
) -> ParseBench:
    """Parse every query and score it against its gold fields.

    With ``calibrate`` (fused mode) every question is put to the model on every query and no
    answer is kept: the figures are the extractor's, and ``model_questions`` measures the model.
    """
    from tripsmt.planner.extract import parse_request
    from tripsmt.planner.extract.fuse import fused

    if calibrate and mode != "fused":
        raise SpecError("--calibrate measures the model's answers: it needs --mode fused")
    never = {f: float("inf") for f in FIELDS}

    start = time.perf_counter()
    results = []
    for n, q in enumerate(queries, 1):
        gold = gold_fields(q)
        day = _dt.date.fromisoformat(q["today"]) if q.get("today") else today
        qid = q.get("id", q.get("idx", q.get("_line", n)))
        t0 = time.perf_counter()
        try:
            if calibrate:
                req = fused(q["query"], db_for(q), backend, today=day, thresholds=never, ask_all=True)
            else:
                req = parse_request(q["query"], db_for(q), backend=backend, mode=mode, today=day)
            err = None
        except SpecError as exc:
            req, err = None, exc.message
        secs = time.perf_counter() - t0
        if req is None:
            got = {n: None for n in FIELDS}
            flagged = {n: True for n in FIELDS}
            missing = {n: True for n in FIELDS}
            qs = []
        else:
            got = {n: req.fields[n].value for n in FIELDS}
            missing = {n: req.fields[n].missing for n in FIELDS}
            flagged = {n: req.fields[n].uncertain or missing[n] for n in FIELDS}
            qs = [x.to_dict() for x in req.questions]
        classes = tuple(q.get("classes") or ())
        res = QueryResult(qid, {n: right(n, got[n], gold[n]) for n in FIELDS}, got, gold, flagged, secs, qs, err,
                          classes, missing)
        results.append(res)
        if progress is not None:
            progress(res)
    name = getattr(backend, "name", None) if backend is not None else None
    model = backend.info().name if backend is not None and hasattr(backend, "info") else None
    return ParseBench(input_name, mode + (" (calibration)" if calibrate else ""), name, model, results,
                      time.perf_counter() - start, peak_rss_mb())

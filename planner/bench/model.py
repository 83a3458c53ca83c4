"""``tripsmt model bench``'s measure of a model: what it decides, beside chance, and the parse
thresholds it earns - for any backend (a GGUF through llama-cpp, a local server through
openai-local), so that a bigger model is one flag away and measured, not assumed.

Three parts, each run twice - with the model and with the ``random`` backend (chance: the same
grammars, uniform choices):

* **travel**: the first queries of a TravelPlanner file from their own words (the whole
  pipeline, :func:`tripsmt.planner.bench.natural.run_natural`): sections forced by their grammars,
  chosen by the model, and chosen right (their effect is the reference's), per section;
* **domains**: the first scenarios of each domain (:func:`tripsmt.planner.bench.domains.run`):
  the same counts and the model's own programs right;
* **parse**: every question of the fused parse put to the model on each request
  (:func:`tripsmt.planner.bench.parse.run` with ``calibrate``): per field how often its answer
  was right, and the threshold it earns by the rule of ``prompts/parse/thresholds.toml`` (the
  lowest confidence at which its answers were right 99 times in 100 on at least 10) - printed as
  the table to add to that file (or to ``$TRIPSMT_PARSE_THRESHOLDS``) under the model's name.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tripsmt.planner.llm.chance import RandomBackend

#: how many travel queries, domain scenarios (per domain) and parse requests, by default
QUERIES, SCENARIOS, REQUESTS = 10, 5, 20


@dataclass
class ModelBench:
    model: str
    backend: str
    travel: dict[str, Any] | None = None  # {"model": counts, "chance": counts, "queries": n}
    domains: Any = None  # DomainsBench (with .chance)
    parse: dict[str, Any] | None = None  # {"model": question stats, "chance": question stats, "requests": n}
    notes: list[str] = field(default_factory=list)

    def thresholds(self) -> dict[str, float]:
        """The parse thresholds the model earned (``inf``: never accept its answer)."""
        if not self.parse:
            return {}
        return {name: (row.get("recommended_threshold") or math.inf)
                for name, row in self.parse["model"]["by_field"].items()}

    def thresholds_toml(self) -> str:
        lines = [f"# measured by tripsmt model bench on {self.parse['requests']} requests" if self.parse else "",
                 f"[{self.model}]"]
        lines += [f"{name} = {'inf' if math.isinf(t) else t}" for name, t in self.thresholds().items()]
        return "\n".join(lines) + "\n"

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"model": self.model, "backend": self.backend, "notes": self.notes}
        if self.travel is not None:
            out["travel"] = self.travel
        if self.domains is not None:
            out["domains"] = self.domains.to_dict()["domains"]
        if self.parse is not None:
            out["parse"] = {**self.parse, "thresholds": {k: (None if math.isinf(v) else v)
                                                         for k, v in self.thresholds().items()}}
        return out

    def __rich__(self):
        from rich.console import Group
        from rich.table import Table
        from rich.text import Text

        from tripsmt.planner.bench.travelplanner import choices_table

        parts: list[Any] = [Text(f"model {self.model} ({self.backend}), beside chance (the random backend, "
                                 "the same grammars)", style="bold")]
        if self.travel is not None:
            parts.append(Text(f"travel: {self.travel['queries']} queries from their own words", style="dim"))
            parts.append(choices_table(self.travel["model"], self.travel["chance"], "section", "by_section"))
        if self.domains is not None:
            table = Table("domain", "forced", "chosen", "chosen right", "chance: chosen right", "own program right",
                          "chance: own program right", title="domains (the first scenarios of each)")
            data = self.domains.to_dict()["domains"]
            for name, d in data.items():
                c = d.get("chance") or {}
                own = f"{d['own_program_right']}/{d['n']}" if d["has_choice"] else "no choice"
                other = f"{c.get('own_program_right')}/{d['n']}" if c.get("has_choice") else "no choice"
                table.add_row(name, str(d["forced"]), str(d["chosen"]), str(d["chosen_right"]),
                              str(c.get("chosen_right", "-")), own, other)
            parts.append(table)
        if self.parse is not None:
            table = Table("field", "asked", "right", "chance: right", "threshold earned",
                          title=f"parse questions ({self.parse['requests']} requests)")
            chance = self.parse["chance"]["by_field"]
            for name, row in self.parse["model"]["by_field"].items():
                t = self.thresholds()[name]
                table.add_row(name, str(row["asked"]), str(row["model_right"]),
                              str(chance.get(name, {}).get("model_right", "-")), "never" if math.isinf(t) else f"{t:g}")
            parts.append(table)
            parts.append(Text("for prompts/parse/thresholds.toml (or $TRIPSMT_PARSE_THRESHOLDS):\n"
                              + self.thresholds_toml(), style="dim"))
        parts += [Text(note, style="yellow") for note in self.notes]
        return Group(*parts)


def measure(
    backend: Any,
    *,
    queries: Path | None,
    db: Path | None,
    scenarios: Path | None,
    requests: Path | None,
    limits: tuple[int, int, int] = (QUERIES, SCENARIOS, REQUESTS),
    vocabulary_of: str | None = None,
    chance: Any = None,
    progress: Callable[[str], None] | None = None,
) -> ModelBench:
    """Measure ``backend`` and chance on the given files (a None file: that part is skipped, with
    a note). ``vocabulary_of`` names the model whose vocabulary chance walks (default: the
    bundled model's); ``chance`` replaces the random backend (tests)."""
    from tripsmt.planner.bench import domains as domain_bench
    from tripsmt.planner.bench import parse as parse_bench
    from tripsmt.planner.bench.natural import chance_of, run_natural, share
    from tripsmt.planner.domains.scenarios import read_scenarios
    from tripsmt.planner.spec import load_spec_file, numbered

    info = backend.info()
    out = ModelBench(model=info.name, backend=getattr(backend, "name", "?"))
    chance = chance if chance is not None else RandomBackend(vocabulary_of)
    say = progress or (lambda text: None)
    n_queries, n_scenarios, n_requests = limits
    if queries is not None and db is not None:
        specs = numbered(load_spec_file(queries).specs, queries)[:n_queries]
        say(f"travel: {len(specs)} queries, the model")
        model = run_natural(specs, db, backend=backend, progress=lambda s: say(f"travel idx {s.idx}: {s.status}"))
        say("travel: chance")
        out.travel = {"queries": len(specs), "model": share(model), "chance": chance_of(specs, db, backend=chance)}
    else:
        out.notes.append("travel: skipped (no --queries and --db)")
    if scenarios is not None:
        data = read_scenarios(scenarios)
        say("domains: the model")
        out.domains = domain_bench.run(data, input="llm", backend=backend, backend_name=out.backend,
                                       limit=n_scenarios, progress=lambda r: say(f"{r.domain}[{r.index}] {r.status}"))
        say("domains: chance")
        out.domains.chance = domain_bench.run(data, input="llm", backend=chance, backend_name="random",
                                              limit=n_scenarios)
    else:
        out.notes.append("domains: skipped (no --scenarios)")
    if requests is not None and db is not None:
        from tripsmt.planner.db.queries import TravelDB
        from tripsmt.planner.paths import demo_db

        rows = parse_bench.load_queries(requests)[:n_requests]
        dbs: dict[str, Any] = {}

        def db_for(q):
            key = str(demo_db() if q.get("db") == parse_bench.DEMO else db)
            return dbs.setdefault(key, TravelDB(key))

        say(f"parse: {len(rows)} requests, the model")
        model = parse_bench.run(rows, db_for, mode="fused", backend=backend, calibrate=True)
        say("parse: chance")
        rand = parse_bench.run(rows, db_for, mode="fused", backend=chance, calibrate=True)
        out.parse = {"requests": len(rows), "model": model.question_stats(), "chance": rand.question_stats()}
    else:
        out.notes.append("parse: skipped (no --requests and --db)")
    return out


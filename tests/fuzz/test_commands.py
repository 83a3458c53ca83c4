"""Every command and every option, driven by hypothesis with hostile values and special files.

The table :data:`COMMANDS` gives, for each command of the app, a strategy per parameter: the
values a person or a script could pass (numbers at their edges, odd texts, unicode digits) and,
for a path, a regular file with generated content of the right kind, or a FIFO, a device node,
a folder, a symlink (to a device, to a file, dangling, a loop), a missing path, standard input,
or (for an output) one of the command's own inputs. ``test_every_command_and_option_is_fuzzed``
fails when a command or an option is added without a strategy here.

Each example is one :class:`~tests.fuzz.harness.Probe`, run in a forked child with a time and a
memory limit, and judged by :func:`~tests.fuzz.harness.check`. The default suite runs a few
examples a command (the ``quick`` budget); ``make test-slow`` runs the ``long`` budget
(``TRIPSMT_FUZZ_EXAMPLES`` sets the number for a longer run by hand).
"""

from __future__ import annotations

import json
import os
import shutil
import sqlite3
import tempfile
from dataclasses import dataclass
from pathlib import Path

import pytest
import typer
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

from tests.conftest import in_ci
from tests.fuzz import harness, inputs
from tripsmt.cli.app import app

BUDGETS = {"quick": int(os.environ.get("TRIPSMT_FUZZ_QUICK", "3")),
           "long": int(os.environ.get("TRIPSMT_FUZZ_EXAMPLES", "40"))}
#: counting mode (``TRIPSMT_FUZZ_TALLY=FILE``): failures are written to FILE, one JSON line each, instead
#: of failing the test; used to count the classes of failure before and after a change
TALLY = os.environ.get("TRIPSMT_FUZZ_TALLY")
BUDGET_PARAMS = [pytest.param("quick", id="quick"), pytest.param("long", id="long", marks=pytest.mark.slow)]


# ------------------------------------------------------------------------ arguments
@dataclass(frozen=True)
class PathArg:
    role: str  # "in" or "out"
    kind: str  # "file" (with content), a harness.SPECIAL kind, "stdin", "same-as-input", "tilde"
    content: bytes = b""
    relative: bool = True


def path(role: str, content: st.SearchStrategy[bytes] | None, stdin: bool = False) -> st.SearchStrategy[PathArg]:
    """A path argument: mostly a regular file of the right content, else every special kind."""
    kinds = [st.sampled_from(harness.SPECIAL).map(lambda k: (k, b""))]
    if content is not None:
        kinds.insert(0, content.map(lambda c: ("file", c)))
        kinds.append(content.map(lambda c: ("link-to-file", c)))
    if stdin:
        kinds.append(st.just(("stdin", b"")))
    if role == "out":
        kinds += [st.just(("same-as-input", b"")), st.just(("file", b"old output\n"))]
    kinds.append(st.just(("tilde", b"")))
    return st.builds(lambda kc, rel: PathArg(role, kc[0], kc[1], rel), st.one_of(*kinds), st.booleans())


def flag() -> st.SearchStrategy[bool]:
    return st.booleans()


INT = inputs.number_option()
FLOAT = inputs.number_option(floats=True)
CITY = inputs.text_option(["Alpha", "Beta", "Gamma", "Delta", "alpha", "Alpah", "Beta'; DROP TABLE cities; --", "%"])
BACKEND = st.sampled_from(["none", "stub", "llama-cpp", "openai-local", "bogus", ""])
URL = st.sampled_from(["http://127.0.0.1:9", "http://localhost:0/v1", "not a url", "file:///etc/passwd", "",
                       "http://[::1", "http://127.0.0.1:99999"])
MODEL = st.one_of(path("in", inputs.gguf_file()),
                  st.sampled_from(["gemma3-270m", "no-such-model", "~nosuchuser/m.gguf", ""]))
PARSE_MODE = st.sampled_from(["fused", "extractor", "llm", "LLM", "bogus"])
DB = path("in", st.sampled_from(["tiny"]).map(lambda k: f"db:{k}".encode()) | st.sampled_from(
    ["db:tiny", "db:empty", "db:random", "db:truncated", "db:plain", "db:old-schema", "db:no-flights",
     "db:text-prices", "db:zero-occupancy", "db:zero-distance", "db:broken-meta", "db:huge-prices", "db:uc"]
).map(str.encode))
JSON = flag()
TIMEOUT = st.one_of(st.sampled_from(["0.001", "0.5", "2", "5"]), FLOAT)
SPEC = path("in", inputs.spec_file, stdin=True)
QUERIES = path("in", inputs.query_lines())
PLANS = path("in", inputs.plan_lines(), stdin=True)
OPTIMIZE = st.sampled_from(["cost", "speed", "", "COST"])
PREFER = st.sampled_from(["fastest", "cheapest", "balanced", "", "FASTEST", "slowest"])
RULES = st.sampled_from(["timeline", "travelplanner", "", "bogus"])
OBJECTIVE = {"prefer": PREFER, "any_plan": flag(), "rules": RULES}
DATE = inputs.text_option(["2022-03-01", "2022-03-03", "9999-12-31", "2022-13-01", "20220301"])
FOLDER = st.one_of(st.builds(lambda kind, victim, how: PathArg("in", "folder:" + kind, f"{victim}|{how}".encode()),
                             st.sampled_from(["tp", "uc"]), st.integers(0, 6),
                             st.sampled_from(["keep", "zero-link", "fifo", "folder", "huge", "inf", "zero", "text",
                                              "negative", "empty", "binary"])),
                   path("in", None))


#: section code as a person might hand `sandbox run` (never an endless loop: the child's CPU limit
#: would outlast a probe)
PROGRAM = st.one_of(st.sampled_from([
    b"x = 1\n", b"plan = None\n", b"import os\nos.system('true')\n", b"open('/etc/passwd').read()\n",
    b"", b"\x00\x01", b"def f(:\n", b"print('h\xc3\xa9')\n", b"(1).__class__.__bases__\n", b"x = 9 ** 99999\n",
    "s = ' '\n".encode(), b"\xff\xfe",
]), inputs.spec_file)

EXPORT_FORMAT = st.sampled_from(["ics", "md", "ICS", "", "pdf"])
#: --export on solve and plan
EXPORT = {"export": st.one_of(path("out", None), st.just("-")),
          "export_format": EXPORT_FORMAT, "force": flag(), "unverified": flag()}

COMMANDS: dict[str, dict[str, st.SearchStrategy]] = {
    "solve": {"spec_file": SPEC, "db": DB, "json_out": JSON, "timeout": TIMEOUT, "optimize": OPTIMIZE, "full": flag(),
              **OBJECTIVE, **EXPORT},
    "export": {"plan_file": st.one_of(path("in", inputs.result_file(), stdin=True), PLANS), "to": EXPORT_FORMAT,
               "out": st.one_of(path("out", None), st.just("-")), "idx": st.sampled_from(["1", "2"]) | INT,
               "queries": QUERIES, "db": DB, "force": flag(), "unverified": flag()},
    "parse": {"query": inputs.request_text(), "db": DB, "mode": PARSE_MODE, "backend": BACKEND, "model": MODEL,
              "today": DATE, "record": flag(), "json_out": JSON},
    "plan": {"query": inputs.request_text(), "db": DB, "backend": st.sampled_from(["none", "none", "stub", "bogus",
             "llama-cpp"]), "model": MODEL, "url": URL, "allow_remote": flag(), "parse_mode": PARSE_MODE,
             "model_code": flag(), "yes": flag(), "json_out": JSON, "explain": flag(), "full": flag(),
             "out": path("out", None), "timeout": TIMEOUT, "optimize": OPTIMIZE, "max_rounds": INT,
             "save": path("out", None), "record": flag(),
             **OBJECTIVE, **EXPORT},
    "repair": {"spec_file": SPEC, "db": DB, "backend": BACKEND, "model_name": MODEL, "record": flag(),
               "max_rounds": st.sampled_from(["1", "2"]) | INT, "save": path("out", None),
               "resume": path("in", st.just(b"session")), "timeout": TIMEOUT, "complete": flag(), "json_out": JSON},
    "eval": {"queries": QUERIES, "plans": PLANS, "db": DB, "json_out": JSON, "per_plan": path("out", None),
             "by": inputs.text_option(["level", "days", "level,days", ",", "level,level"]), "show": INT,
             "rules": RULES},
    "version": {},
    "db import": {"path": FOLDER, "out": path("out", None), "as_json": JSON},
    "db import-unsatchristmas": {"path": FOLDER, "out": path("out", None), "as_json": JSON},
    "db build-demo": {"out": path("out", None), "seed": INT, "config": path("in", inputs.demo_config()),
                      "as_json": JSON},
    "db build-stress": {"src": DB, "out": path("out", None), "factor": st.sampled_from(["2", "3"]) | INT,
                        "as_json": JSON},
    "db info": {"db": DB, "as_json": JSON},
    "db search cities": {"state": CITY, "name": CITY, "limit": INT, "db": DB, "as_json": JSON},
    "db search flights": {"origin": CITY, "destination": CITY, "date": DATE, "limit": INT, "db": DB, "as_json": JSON},
    "db search driving": {"origin": CITY, "destination": CITY, "limit": INT, "db": DB, "as_json": JSON},
    "db search restaurants": {"city": CITY, "cuisine": CITY, "limit": INT, "db": DB, "as_json": JSON},
    "db search attractions": {"city": CITY, "category": CITY, "limit": INT, "db": DB, "as_json": JSON},
    "db search accommodations": {"city": CITY, "room_type": CITY, "allows": CITY, "max_price": FLOAT, "limit": INT,
                                 "db": DB, "as_json": JSON},
    "db search rejects": {"table": CITY, "limit": INT, "db": DB, "as_json": JSON},
    "bench parse": {"queries": path("in", inputs.parse_queries()), "db": DB, "mode": PARSE_MODE, "backend": BACKEND,
                    "model": MODEL, "today": DATE, "limit": INT, "calibrate": flag(), "record": flag(),
                    "json_out": JSON},
    "bench repair": {"dataset": st.sampled_from(["travelplanner", "unsatchristmas", "bogus"]), "queries": QUERIES,
                     "db": DB, "users": inputs.text_option(["all", "gpt", "budget", ",", ""]),
                     "max_rounds": st.sampled_from(["1"]) | INT,
                     "ablation": st.sampled_from(["none", "no-reason", "no-feedback", "no-solver", "bogus"]),
                     "backend": BACKEND, "model_name": MODEL, "record": flag(), "json_out": JSON},
    "bench travelplanner": {"queries": QUERIES, "input_kind": st.sampled_from(["spec", "nl", "bogus"]),
                            "backend": st.sampled_from(["none", "stub", "bogus"]), "model": MODEL,
                            "parse_mode": PARSE_MODE, "model_code": flag(), "db": DB,
                            "jobs": st.sampled_from(["1", "2"]) | INT, "out": path("out", None), "timeout": TIMEOUT,
                            "optimize": OPTIMIZE, "skip_bad_lines": flag(), "json_out": JSON, "chance": flag(),
                            **OBJECTIVE},
    "bench annotated": {"queries": QUERIES, "db": DB, "timeout": TIMEOUT, "json_out": JSON, **OBJECTIVE},
    "bench domains": {"scenarios": path("in", inputs.scenario_file()),
                      "input_kind": st.sampled_from(["reference", "llm", "bogus"]), "backend": BACKEND,
                      "model": MODEL, "domain": st.sampled_from(["block", "tsp", "task_allocation", "warehouse", "x"]),
                      "limit": INT, "timeout": TIMEOUT, "chance": flag(), "json_out": JSON},
    "model list": {"json_out": JSON},
    "model info": {"name": MODEL, "backend": st.sampled_from(["llama-cpp", "stub", "openai-local", "bogus"]),
                   "url": URL, "allow_remote": flag(), "json_out": JSON},
    "model check": {"backend": st.sampled_from(["llama-cpp", "stub", "openai-local", "bogus"]), "model": MODEL,
                    "record": flag(), "url": URL, "allow_remote": flag(), "json_out": JSON},
    "model bench": {"backend": st.sampled_from(["llama-cpp", "openai-local", "random", "stub", "bogus"]),
                    "model": MODEL, "url": URL, "allow_remote": flag(), "speed": flag(), "queries": QUERIES, "db": DB,
                    "scenarios": path("in", inputs.scenario_file()), "requests": QUERIES, "limit": INT,
                    "threads": INT, "repeat": INT, "json_out": JSON},
    "domain list": {"json_out": JSON},
    "doctor": {"json_out": JSON},
    "sandbox run": {"program": path("in", PROGRAM, stdin=True), "domain": st.sampled_from(
                    ["travel", "block", "tsp", "task_allocation", "warehouse", "x", ""]), "db": DB,
                    "scenario": path("in", inputs.scenario_file()), "json_out": JSON},
    "domain solve": {"domain": st.sampled_from(["block", "tsp", "task_allocation", "warehouse", "x", ""]),
                     "scenario_file": path("in", inputs.scenario_file(), stdin=True), "index": INT,
                     "backend": st.sampled_from(["stub", "bogus"]), "model": MODEL, "timeout": TIMEOUT,
                     "json_out": JSON},
}
#: options that must be given for the command to do anything (others are drawn in or out)
REQUIRED = {"solve": {"spec_file"}, "export": {"plan_file"}, "parse": {"query"}, "plan": {"query"}, "eval": {"queries", "plans"},
            "db import": {"path", "out"}, "db import-unsatchristmas": {"path", "out"}, "db build-demo": {"out"},
            "db build-stress": {"src", "out"}, "bench parse": {"queries"}, "bench repair": {"dataset", "queries"},
            "bench travelplanner": {"queries"}, "bench annotated": {"queries"}, "bench domains": {"scenarios"}, "sandbox run": {"program"},
            "domain solve": {"domain",
            "scenario_file"}, "db search flights": {"origin", "destination"}, "db search driving": {"origin",
            "destination"}, "db search restaurants": {"city"}, "db search attractions": {"city"},
            "db search accommodations": {"city"}}
#: options that keep a probe quick (a probe may still drop them)
FAST = {"plan": ["--yes", "--backend", "none", "--timeout", "5"], "repair": ["--max-rounds", "1", "--timeout", "5"],
        "bench repair": ["--max-rounds", "1"], "bench travelplanner": ["--timeout", "5"], "solve": ["--timeout", "5"],
        "bench annotated": ["--timeout", "5"],
        "domain solve": ["--timeout", "5"], "bench domains": ["--timeout", "5", "--limit", "2"]}


def _click_commands():
    root = typer.main.get_command(app)

    def walk(cmd, path):
        if hasattr(cmd, "commands"):
            for name, sub in cmd.commands.items():
                yield from walk(sub, path + [name])
        else:
            yield " ".join(path), cmd

    return dict(walk(root, []))


CLICK = _click_commands()


def test_every_command_and_option_is_fuzzed():
    for name, cmd in CLICK.items():
        assert name in COMMANDS, f"no fuzz strategies for `tripsmt {name}`"
        params = {p.name for p in cmd.params}
        assert params == set(COMMANDS[name]), (name, params ^ set(COMMANDS[name]))


# ---------------------------------------------------------------------- materials
def _db_variants(tiny_db: Path, folder: Path) -> dict[str, Path]:
    """Databases of every kind: the good tiny one, broken files, and tripsmt-shaped ones whose
    values or meta the solver cannot use."""
    folder.mkdir(parents=True, exist_ok=True)
    good = tiny_db.read_bytes()
    out = {"tiny": tiny_db}

    def write(name: str, data: bytes) -> None:
        (folder / name).write_bytes(data)
        out[name] = folder / name

    write("empty", b"")
    write("random", bytes((i * 7919) % 256 for i in range(5000)))
    write("truncated", good[: len(good) // 2])
    plain = folder / "plain"
    sqlite3.connect(plain).execute("CREATE TABLE t (x)").connection.commit()
    out["plain"] = plain
    for name, sql in {
        "old-schema": "UPDATE meta SET value = '0' WHERE key = 'schema_version'",
        "no-flights": "DROP TABLE flights",
        "text-prices": "UPDATE flights SET price = 'free'; UPDATE accommodations SET price = 'cheap'",
        "zero-occupancy": "UPDATE accommodations SET maximum_occupancy = 0",
        "zero-distance": "UPDATE driving SET distance_km = 0, duration_minutes = 0; UPDATE restaurants SET average_cost = -5",
        "broken-meta": "INSERT OR REPLACE INTO meta VALUES ('unlisted_cities', '{oops'), ('files', '[')",
        "huge-prices": "UPDATE flights SET price = 1e308; UPDATE accommodations SET price = 9e999",
    }.items():
        p = folder / name
        shutil.copyfile(tiny_db, p)
        conn = sqlite3.connect(p)
        conn.executescript(sql)
        conn.commit()
        conn.close()
        out[name] = p
    from tests.db.test_unsatchristmas_import import write_uc_folder
    from tripsmt.planner.db.unsatchristmas import import_unsatchristmas

    import_unsatchristmas(write_uc_folder(folder / "uc-src"), folder / "uc")
    out["uc"] = folder / "uc"
    return out


@pytest.fixture(scope="module")
def materials(tiny_db, tmp_path_factory):
    folder = tmp_path_factory.mktemp("fuzz-materials")
    if not harness.mknod_works(folder):
        if in_ci():
            pytest.fail("mknod is not permitted: CI runs as root and must fuzz device nodes", pytrace=False)
        pytest.skip("mknod is not permitted here (not root): device nodes cannot be made")
    dbs = _db_variants(tiny_db, folder / "dbs")
    zero = harness.make_special(folder, "zero", "zero-device")
    session = _saved_session(tiny_db, folder)
    return {"dbs": dbs, "zero": zero, "session": session}


def _saved_session(tiny_db: Path, folder: Path) -> dict:
    """A real saved session (a spec with no plan, one round answered 'q')."""
    from typer.testing import CliRunner

    spec = folder / "tight.json"
    spec.write_text(json.dumps(inputs.good_spec(budget=50)))
    saved = folder / "session.json"
    res = CliRunner().invoke(app, ["repair", str(spec), "--db", str(tiny_db), "--save", str(saved), "--max-rounds", "1",
                                   "--timeout", "10"], input="q\n")
    assert saved.is_file(), res.output
    return json.loads(saved.read_text())


# ------------------------------------------------------------------------- probes
def _materialize(arg: PathArg, name: str, folder: Path, materials, data) -> str:
    if arg.kind == "stdin":
        return "-"
    if arg.kind == "tilde":
        return "~nosuchuser/" + name
    content = arg.content
    if content.startswith(b"db:"):
        src = materials["dbs"][content[3:].decode()]
        content = src.read_bytes()
    elif content == b"session":
        content = data.draw(inputs.session_file(materials["session"]), label="session")
    if arg.kind.startswith("folder:"):
        _source_folder(folder / name, arg.kind.split(":")[1], arg.content.decode())
        p = folder / name
    else:
        p = harness.make_special(folder, name, arg.kind, content)
    return os.path.relpath(p, folder) if arg.relative else str(p)


def _source_folder(root: Path, kind: str, how: str) -> None:
    from tests.db.test_travelplanner_import import write_tp_folder
    from tests.db.test_unsatchristmas_import import write_uc_folder

    (write_tp_folder if kind == "tp" else write_uc_folder)(root)
    files = sorted(p for p in root.rglob("*") if p.is_file())
    victim_n, change = how.split("|")
    victim = files[int(victim_n) % len(files)]
    if change == "zero-link":
        victim.unlink()
        harness.make_special(victim.parent, victim.name, "link-to-zero")
    elif change == "fifo":
        victim.unlink()
        os.mkfifo(victim)
    elif change == "folder":
        victim.unlink()
        victim.mkdir()
    elif change in ("huge", "inf", "zero", "text", "negative"):
        value = {"huge": "99999999999999999999", "inf": "inf", "zero": "0", "text": "lots", "negative": "-5"}[change]
        lines = victim.read_text(encoding="utf-8").splitlines()
        if len(lines) > 1:
            cells = lines[1].split(",")
            lines[1] = ",".join(value if c and not c[0].isalpha() else c for c in cells)
            victim.write_text("\n".join(lines) + "\n", encoding="utf-8")
    elif change == "empty":
        victim.write_bytes(b"")
    elif change == "binary":
        victim.write_bytes(bytes(range(256)) * 4)


def _env() -> st.SearchStrategy[dict]:
    return st.one_of(
        st.just({}),
        st.fixed_dictionaries({}, optional={
            "HOME": st.none(), "TRIPSMT_DB": st.sampled_from(["~nosuchuser/x.sqlite", "", "missing.sqlite"]),
            "TRIPSMT_MODEL": st.sampled_from(["~nosuchuser/m.gguf", "no-such-model"]),
            "TRIPSMT_THREADS": st.sampled_from(["0", "-1", "lots", "99999999999999999999"]),
            "TRIPSMT_SHARED": st.sampled_from(["~nosuchuser", "/nonexistent"]),
        }))


def build_probe(name: str, data, folder: Path, materials) -> harness.Probe:
    cmd = CLICK[name]
    strategies = COMMANDS[name]
    args = name.split()
    if data.draw(st.integers(0, 3), label="keep fast options"):
        args += FAST.get(name, [])
    probe = harness.Probe(args=args)
    later_outputs: list[object] = []
    for param in cmd.params:
        if param.name in REQUIRED.get(name, set()):
            use = True
        else:
            use = data.draw(st.integers(0, 2), label=f"use {param.name}") == 0
        if not use:
            continue
        value = data.draw(strategies[param.name], label=param.name)
        if isinstance(value, PathArg) and value.kind == "same-as-input":
            later_outputs.append(param)
            continue
        _add(probe, param, value, folder, materials, data)
    for param in later_outputs:
        same = [i for i in probe.inputs if i != "-"]
        if same:
            _place(probe, param, data.draw(st.sampled_from(same), label="same input"))
            probe.outputs.append(probe.args[-1])
        else:
            _add(probe, param, PathArg("out", "missing"), folder, materials, data)
    stdin_kind = data.draw(st.sampled_from(["empty", "text", "zero", "pipe", "spec"]), label="stdin")
    if "-" in probe.args or name in ("repair", "plan"):
        probe.stdin = {"empty": b"", "text": b"q\n1\nyes\nmake it 99999999999999999999 days\n", "zero": "zero",
                       "pipe": b"no\n", "spec": json.dumps(inputs.good_spec()).encode()}[stdin_kind]
    probe.env = data.draw(_env(), label="env")
    return probe


def _add(probe, param, value, folder, materials, data) -> None:
    if isinstance(value, PathArg):
        text = _materialize(value, f"{param.name}-{len(probe.args)}", folder, materials, data)
        (probe.outputs if value.role == "out" else probe.inputs).append(text)
        _place(probe, param, text)
    elif isinstance(value, bool):
        if value != bool(param.default):
            flag_name = param.opts[0] if value else (param.secondary_opts or [None])[0]
            if flag_name:
                probe.args.append(flag_name)
    else:
        _place(probe, param, str(value))


def _place(probe, param, text: str) -> None:
    if param.param_type_name == "argument":
        probe.args.append(text)
    else:
        probe.args += [param.opts[0], text]


def run_and_check(name: str, data, materials) -> None:
    folder = Path(tempfile.mkdtemp(prefix="probe-"))
    try:
        probe = build_probe(name, data, folder, materials)
        # arguments go in the order click reads them: options first is fine, arguments keep their order
        before = harness.snapshot(folder)
        ended = harness.run_probe(probe, folder, zero=materials["zero"])
        after = harness.snapshot(folder)
        try:
            harness.check(probe, ended, before, after, folder, RESULT_CODES.get(name, frozenset()))
        except AssertionError as exc:
            if not TALLY:
                raise
            with open(TALLY, "a") as fh:  # counting mode: note the failure's class and go on
                fh.write(json.dumps({"command": name, "class": str(exc).split(":")[0], "probe": str(probe),
                                     "detail": str(exc)[:1500]}) + "\n")
    finally:
        shutil.rmtree(folder, ignore_errors=True)


#: exit codes that are a command's outcome rather than a refusal (see harness.check)
RESULT_CODES = {"sandbox run": frozenset({5})}

SLOW_COMMANDS = {"plan", "repair", "sandbox run", "doctor", "bench repair", "bench travelplanner", "bench annotated",
                 "db build-demo", "bench domains",
                 "domain solve", "db import", "db import-unsatchristmas", "bench parse"}


@pytest.mark.parametrize("budget", BUDGET_PARAMS)
@pytest.mark.parametrize("name", sorted(COMMANDS))
def test_command(name, budget, materials):
    examples = BUDGETS[budget]
    if budget == "quick" and name in SLOW_COMMANDS:
        examples = max(1, examples // 2)

    @settings(max_examples=examples, deadline=None, database=None, derandomize=budget == "quick",
              suppress_health_check=list(HealthCheck), print_blob=True,
              phases=[Phase.explicit, Phase.reuse, Phase.generate])  # no shrinking: a probe costs a process
    @given(st.data())
    def probe(data):
        run_and_check(name, data, materials)

    probe()

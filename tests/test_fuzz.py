"""Fuzzing every command with random and malformed input.

Random and hand-broken specs, query files, plan files, database files and source folders go
to every command through typer's CliRunner (and a few through a real ``tripsmt`` process).
Whatever the input, a command must:

* end with a documented exit code (planner.errors.EXIT_CODES), and never 70: an internal error
  is a bug, whatever the input;
* print no traceback;
* leave no partial output file: a failed command leaves no --out file it did not find, and no
  temporary file anywhere beside it.

The inputs come from a seeded generator (``TRIPSMT_FUZZ_SEED`` picks another seed, e.g. to
fuzz longer by hand); a failure prints the command and its output.
"""

from __future__ import annotations

import json
import os
import random
import shutil
import sqlite3
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from tripsmt.cli.app import app
from tripsmt.planner.errors import EXIT_CODES, ExitCode

SEED = int(os.environ.get("TRIPSMT_FUZZ_SEED", "20220301"))
DOCUMENTED = {int(c) for c in EXIT_CODES}
runner = CliRunner()


def run(args, outputs=(), input=None):
    """Run a command; check the exit code, the absence of tracebacks and of partial outputs."""
    args = [str(a) for a in args]
    existed = {Path(o): Path(o).exists() for o in outputs}
    res = runner.invoke(app, args, input=input)
    where = f"tripsmt {' '.join(args)}\n{res.output}"
    assert res.exit_code in DOCUMENTED, where
    assert res.exit_code != ExitCode.INTERNAL, where
    assert res.exception is None or isinstance(res.exception, SystemExit), (where, res.exception)
    assert "Traceback" not in res.output, where
    for out, was in existed.items():
        if res.exit_code != 0 and not was:
            assert not out.exists(), f"partial output {out}\n{where}"
        if out.parent.is_dir():
            leftovers = [p.name for p in out.parent.iterdir() if p.name.endswith(".tmp")]
            assert not leftovers, f"temporary files {leftovers}\n{where}"
    return res


# ------------------------------------------------------------------------ the inputs
def good_spec(**over) -> dict:
    spec = {
        "org": "Alpha", "dest": "Beta", "days": 3, "visiting_city_number": 1,
        "date": ["2022-03-01", "2022-03-02", "2022-03-03"], "people_number": 1,
        "local_constraint": {"house rule": None, "cuisine": None, "room type": None, "transportation": None},
        "budget": 2000,
    }
    spec.update(over)
    return spec


ODD_VALUES = [
    None, True, False, 0, -1, 1, 2, 3, 7, 30, 100, 1.5, -0.0, 1e9, 1e308, float("inf"), float("nan"),
    10**30, "", " ", "3", "abc", "Alpha", "Eastland", "[bold]x[/]", "Zürich", "x" * 5000, "2022-03-01",
    "20220301", "$1,500", "1e999", [], [None], [1, 2], ["Chinese"], ["pets", "pets"], {}, {"a": 1},
    [[[]]], {"house rule": "pets"},
]
FIELDS = ["org", "dest", "days", "visiting_city_number", "date", "people_number", "budget", "local_constraint",
          "idx", "query", "level"]
#: fields whose huge values reach the encoder's arithmetic (tested on their own, in tests/cli)
ARITHMETIC = ("budget", "people_number")
LOCAL_KEYS = ["house rule", "cuisine", "room type", "transportation", "flight rule", "airlines",
              "attraction_category", "wifi"]


def _huge(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and abs(value) > 1e6 and value == value \
        and abs(value) != float("inf")


def mutated_spec(rng: random.Random) -> dict:
    spec = good_spec()
    for _ in range(rng.randint(1, 3)):
        roll = rng.random()
        if roll < 0.15:
            spec.pop(rng.choice(FIELDS), None)
        elif roll < 0.6:
            key, value = rng.choice(FIELDS), rng.choice(ODD_VALUES)
            if key in ARITHMETIC and _huge(value):
                continue  # absurd amounts: see test_absurd_but_valid_values_are_planned in tests/cli
            spec[key] = value
        elif roll < 0.85:
            lc = spec.get("local_constraint")
            lc = dict(lc) if isinstance(lc, dict) else {}
            lc[rng.choice(LOCAL_KEYS)] = rng.choice(ODD_VALUES + ["pets", "entire room", "no flight", "non-stop"])
            spec["local_constraint"] = lc
        else:
            days = rng.choice([1, 2, 3, 4, 5, 30])
            start = rng.choice(["2022-03-01", "2022-02-27", "2022-12-30"])
            import datetime as dt

            first = dt.date.fromisoformat(start)
            spec["days"] = days
            spec["date"] = [(first + dt.timedelta(days=i)).isoformat() for i in range(days)]
            if rng.random() < 0.3:
                rng.shuffle(spec["date"])
    return spec


def spec_text(rng: random.Random) -> bytes:
    """A spec file's bytes: mostly mutated specs, some plainly broken files."""
    roll = rng.random()
    if roll < 0.7:
        return json.dumps(mutated_spec(rng)).encode()
    broken = [
        b"", b"   \n", b"{", b"}", b"null", b"[]", b"42", b'"spec"', b"\xef\xbb\xbf" + json.dumps(good_spec()).encode(),
        b"[" * 100_000 + b"]" * 100_000, b'{"days": ' + b"9" * 5000 + b"}", bytes(rng.randrange(256) for _ in range(300)),
        json.dumps(good_spec()).encode()[: rng.randrange(1, 150)], b"\x00" * 10,
        json.dumps(good_spec()).encode().replace(b"Alpha", "Alph\u00e4".encode("latin-1")),
        (json.dumps(good_spec()) + "\n" + json.dumps(good_spec())).encode(),
        json.dumps([good_spec(), good_spec()]).encode(),
    ]
    return rng.choice(broken)


def plan_text(rng: random.Random) -> bytes:
    """A plan file's bytes: lines of every shape."""
    day = {"days": 1, "current_city": "from Alpha to Beta", "transportation": "Flight Number: F001, from Alpha "
           "to Beta, Departure Time: 08:00, Arrival Time: 09:30", "breakfast": "-", "attraction": "-",
           "lunch": "Beta Diner 0, Beta", "dinner": "Beta Diner 1, Beta", "accommodation": "Beta Loft, Beta"}
    shapes = [
        lambda: {"idx": rng.choice([1, 2, 3, "1", -5, 10**40, None, "x", 1.5, [1]]), "plan": rng.choice(
            [None, [], [day], [day] * 3, "garbage", 17, [1, 2], [{"days": "x"}], [{k: rng.choice(ODD_VALUES)
             for k in day}], {"days": 1}])},
        lambda: {"plan": [dict(day, **{rng.choice(list(day)): rng.choice(ODD_VALUES)})]},
        lambda: rng.choice([[1, 2], "text", 3, None]),
    ]
    lines = []
    for _ in range(rng.randint(0, 4)):
        if rng.random() < 0.15:
            lines.append(rng.choice(["{not json", "\x00\x01", "[" * 50_000, "", "   "]))
        else:
            lines.append(json.dumps(rng.choice(shapes)()))
    return "\n".join(lines).encode("utf-8", "replace")


def bad_databases(tiny_db: Path, folder: Path) -> list[Path]:
    """Database files broken in every way we can think of (and a folder)."""
    folder.mkdir(parents=True, exist_ok=True)
    good = tiny_db.read_bytes()
    out = []

    def write(name: str, data: bytes) -> Path:
        p = folder / name
        p.write_bytes(data)
        out.append(p)
        return p

    write("empty.sqlite", b"")
    write("random.sqlite", bytes(random.Random(SEED).randrange(256) for _ in range(5000)))
    write("header-only.sqlite", b"SQLite format 3\x00" + b"\x00" * 84)
    write("truncated.sqlite", good[: len(good) // 2])
    flipped = bytearray(good)
    for i in range(len(good) // 3, len(good) // 3 + 2000):
        flipped[i] ^= 0x5A
    write("flipped.sqlite", bytes(flipped))
    plain = folder / "plain.sqlite"
    sqlite3.connect(plain).execute("CREATE TABLE t (x)").connection.commit()
    out.append(plain)
    for name, sql in [
        ("no-flights.sqlite", "DROP TABLE flights"),
        ("old-schema.sqlite", "UPDATE meta SET value = '0' WHERE key = 'schema_version'"),
        ("no-meta.sqlite", "DROP TABLE meta"),
        ("bad-rows.sqlite", "UPDATE flights SET price = 'free', dep_minute = NULL"),
    ]:
        p = folder / name
        shutil.copyfile(tiny_db, p)
        conn = sqlite3.connect(p)
        try:
            conn.executescript(sql)
        except sqlite3.DatabaseError:
            pass
        conn.commit()
        conn.close()
        out.append(p)
    d = folder / "a-folder.sqlite"
    d.mkdir(exist_ok=True)
    out.append(d)
    return out


# --------------------------------------------------------------------------- the tests
def test_solve_random_specs(tiny_db, tmp_path):
    rng = random.Random(SEED)
    for n in range(120):
        path = tmp_path / f"spec{n}.json"
        path.write_bytes(spec_text(rng))
        res = run(["solve", path, "--db", tiny_db, "--timeout", "5", *rng.choice([[], ["--json"], ["--full"]])])
        if res.exit_code == 0:
            assert "NOT VERIFIED" not in res.stdout


def test_solve_random_specs_on_stdin(tiny_db):
    rng = random.Random(SEED + 1)
    for _ in range(20):
        run(["solve", "-", "--db", tiny_db, "--timeout", "5", "--json"], input=spec_text(rng))


def test_solve_paths_that_are_not_spec_files(tiny_db, tmp_path):
    (tmp_path / "folder").mkdir()
    for path in [tmp_path / "folder", tmp_path / "missing.json", "/dev/null", tmp_path]:
        res = run(["solve", path, "--db", tiny_db])
        assert res.exit_code == ExitCode.BAD_INPUT


def test_every_command_on_broken_databases(tiny_db, tmp_path):
    spec = tmp_path / "spec.json"
    spec.write_text(json.dumps(good_spec()))
    queries = tmp_path / "q.jsonl"
    queries.write_text(json.dumps(good_spec(idx=1)) + "\n")
    plans = tmp_path / "p.jsonl"
    plans.write_text('{"idx": 1, "plan": null}\n')
    for db in bad_databases(tiny_db, tmp_path / "dbs"):
        out = tmp_path / "out" / f"{db.name}.out"
        for args, outputs in [
            (["db", "info", "--db", db], ()),
            (["db", "info", "--db", db, "--json"], ()),
            (["db", "search", "cities", "--db", db], ()),
            (["db", "search", "flights", "--from", "Alpha", "--to", "Beta", "--date", "2022-03-01", "--db", db], ()),
            (["db", "search", "accommodations", "--city", "Beta", "--allows", "pets", "--db", db], ()),
            (["db", "search", "rejects", "--db", db], ()),
            (["solve", spec, "--db", db, "--timeout", "5"], ()),
            (["eval", "-q", queries, "-p", plans, "--db", db, "--per-plan", out], (out,)),
            (["bench", "travelplanner", "--queries", queries, "--db", db, "--out", out, "--timeout", "5"], (out,)),
            (["db", "build-stress", db, "--out", out, "--factor", "2"], (out,)),
        ]:
            res = run(args, outputs)
            if args[0] != "bench":  # the bench counts a query it cannot solve as an error and goes on
                assert res.exit_code != 0 or db.name == "bad-rows.sqlite", (args, res.output)


def test_bench_and_eval_random_query_and_plan_files(tiny_db, tmp_path):
    rng = random.Random(SEED + 2)
    for n in range(25):
        queries = tmp_path / f"q{n}.jsonl"
        lines = [spec_text(rng) if rng.random() < 0.5 else json.dumps(good_spec(idx=i)).encode()
                 for i in range(rng.randint(0, 4))]
        queries.write_bytes(b"\n".join(line.replace(b"\n", b" ") for line in lines))
        plans = tmp_path / f"p{n}.jsonl"
        plans.write_bytes(plan_text(rng))
        out = tmp_path / f"out{n}" / "plans.jsonl"
        per_plan = tmp_path / f"out{n}" / "per_plan.jsonl"
        run(["bench", "travelplanner", "--queries", queries, "--db", tiny_db, "--out", out, "--timeout", "5",
             *rng.choice([[], ["--skip-bad-lines"], ["--json"], ["--jobs", "2"]])], (out,))
        run(["eval", "-q", queries, "-p", plans, "--db", tiny_db, "--per-plan", per_plan,
             *rng.choice([[], ["--json"], ["--by", "level,days"], ["--show", "1"]])], (per_plan,))


def test_eval_random_plans_for_good_queries(tiny_db, tmp_path):
    rng = random.Random(SEED + 3)
    queries = tmp_path / "q.jsonl"
    queries.write_text("".join(json.dumps(good_spec(idx=i, level="easy")) + "\n" for i in (1, 2, 3)))
    for n in range(40):
        plans = tmp_path / f"p{n}.jsonl"
        plans.write_bytes(plan_text(rng))
        run(["eval", "-q", queries, "-p", plans, "--db", tiny_db, "--json"])


def test_outputs_that_cannot_be_written(tiny_db, tmp_path):
    queries = tmp_path / "q.jsonl"
    queries.write_text(json.dumps(good_spec(idx=1)) + "\n")
    plans = tmp_path / "p.jsonl"
    plans.write_text('{"idx": 1, "plan": null}\n')
    folder = tmp_path / "a-folder"
    folder.mkdir()
    blocker = tmp_path / "a-file"
    blocker.write_text("x")
    for target in [folder, blocker / "below-a-file.jsonl"]:
        for args in [
            ["bench", "travelplanner", "--queries", queries, "--db", tiny_db, "--out", target],
            ["eval", "-q", queries, "-p", plans, "--db", tiny_db, "--per-plan", target],
            ["db", "build-stress", tiny_db, "--out", target],
            ["db", "build-demo", "--out", target],
        ]:
            res = run(args, (target,) if target != folder else ())
            assert res.exit_code == ExitCode.BAD_INPUT, (args, res.output)


def test_import_random_folders(tmp_path):
    rng = random.Random(SEED + 4)
    from tests.db.test_travelplanner_import import write_tp_folder
    from tests.db.test_unsatchristmas_import import write_uc_folder

    for n in range(12):
        folder = tmp_path / f"src{n}" / "database"
        (write_tp_folder if n % 2 == 0 else write_uc_folder)(folder)
        files = sorted(p for p in folder.rglob("*") if p.is_file())
        for victim in rng.sample(files, k=min(len(files), rng.randint(1, 3))):
            roll = rng.random()
            if roll < 0.25:
                victim.unlink()
            elif roll < 0.5:
                victim.write_bytes(bytes(rng.randrange(256) for _ in range(200)))
            elif roll < 0.75:
                text = victim.read_bytes()
                victim.write_bytes(text[: rng.randrange(len(text) + 1)])
            else:
                victim.write_text(victim.read_text(errors="replace").splitlines()[0] + "\n" if victim.stat().st_size
                                  else "")
        out = tmp_path / f"out{n}" / "db.sqlite"
        command = "import" if n % 2 == 0 else "import-unsatchristmas"
        run(["db", command, folder, "--out", out], (out,))


def test_build_demo_with_broken_configs(tmp_path):
    for n, text in enumerate(["", "seed = 'x'", "[[[", "seed = 1\n", "\x00\x01"]):
        cfg = tmp_path / f"cfg{n}.toml"
        cfg.write_text(text)
        out = tmp_path / f"demo{n}.sqlite"
        res = run(["db", "build-demo", "--config", cfg, "--out", out], (out,))
        assert res.exit_code != 0


def test_search_random_arguments(tiny_db):
    rng = random.Random(SEED + 5)
    words = ["Alpha", "alpha", "Alpah", "", " ", "[x]", "Eastland", "pets", "no pets", "2022-13-01", "20220301",
             "-1", "0", "x" * 300, "Beta'; DROP TABLE cities; --", "%", "_"]
    kinds = {
        "cities": lambda: ["--state", rng.choice(words), "--name", rng.choice(words)],
        "flights": lambda: ["--from", rng.choice(words), "--to", rng.choice(words), "--date", rng.choice(words)],
        "driving": lambda: ["--from", rng.choice(words), "--to", rng.choice(words)],
        "restaurants": lambda: ["--city", rng.choice(words), "--cuisine", rng.choice(words)],
        "attractions": lambda: ["--city", rng.choice(words), "--category", rng.choice(words)],
        "accommodations": lambda: ["--city", rng.choice(words), "--room-type", rng.choice(words), "--allows",
                                   rng.choice(words), "--max-price", rng.choice(["10", "-1", "1e999", "nan", "x"])],
        "rejects": lambda: ["--table", rng.choice(words)],
    }
    for _ in range(60):
        kind = rng.choice(list(kinds))
        run(["db", "search", kind, "--db", tiny_db, "--limit", rng.choice(["0", "1", "-3", "5"]), *kinds[kind](),
             *rng.choice([[], ["--json"]])])


@pytest.mark.parametrize("args", [
    ["--bogus"], ["solve"], ["solve", "a", "b"], ["eval"], ["bench"], ["bench", "travelplanner"],
    ["db", "search"], ["db", "search", "planets"], ["solve", "x.json", "--timeout", "-1"],
    ["solve", "x.json", "--timeout", "soon"], ["bench", "travelplanner", "--queries", "q", "--jobs", "0"],
    ["bench", "travelplanner", "--queries", "q", "--input", "nl-ish"], ["eval", "-q", "q", "-p", "p", "--show", "x"],
])
def test_bad_arguments_are_usage_errors(args):
    res = run(args)
    assert res.exit_code == ExitCode.BAD_INPUT, res.output


# ------------------------------------------------------------------ a real process
def _tripsmt(*args, **kwargs):
    return subprocess.run([sys.executable, "-m", "tripsmt.cli.app", *map(str, args)], capture_output=True,
                          text=True, timeout=120, **kwargs)


def test_real_process_bad_inputs(tiny_db, tmp_path):
    binary = tmp_path / "binary.json"
    binary.write_bytes(bytes(range(256)))
    inf = tmp_path / "inf.json"
    inf.write_text(json.dumps(good_spec(budget=float("inf"))))
    corrupt = bad_databases(tiny_db, tmp_path / "dbs")[4]  # flipped bytes
    for args, code in [
        (["solve", binary, "--db", tiny_db], ExitCode.BAD_INPUT),
        (["solve", inf, "--db", tiny_db], ExitCode.BAD_INPUT),
        (["solve", tmp_path, "--db", tiny_db], ExitCode.BAD_INPUT),
        (["db", "info", "--db", corrupt], ExitCode.DATABASE),
        (["solve", inf, "--optimize", "speed"], ExitCode.BAD_INPUT),
    ]:
        res = _tripsmt(*args)
        assert res.returncode == code, (args, res.stdout, res.stderr)
        assert "Traceback" not in res.stderr and res.stderr.strip().startswith(("error:", "Usage:")), res.stderr
        assert len([ln for ln in res.stderr.splitlines() if ln.startswith("error:")]) <= 1


def test_real_process_random_specs(tiny_db, tmp_path):
    rng = random.Random(SEED + 6)
    for n in range(4):
        path = tmp_path / f"s{n}.json"
        path.write_bytes(spec_text(rng))
        res = _tripsmt("solve", path, "--db", tiny_db, "--timeout", "5")
        assert res.returncode in DOCUMENTED and res.returncode != ExitCode.INTERNAL, res.stderr
        assert "Traceback" not in res.stderr

"""What the fuzz suite feeds the commands: hypothesis strategies for every kind of value and
file, written from the formats' documentation (docs/spec.md, the README), not from the code that
reads them.

* :data:`EDGE_JSON` - a JSON field's value at its edges: huge, negative, non-finite, unicode
  digits, empty, the wrong type, deep nesting;
* :func:`number_option`, :func:`text_option` - a command-line value for an option of that type;
* file contents per kind (:data:`CONTENT`): a spec, query lines, plan lines, a parse query file, a
  demo config, a repair session, a scenario file, a GGUF header, a database, a source folder.
"""

from __future__ import annotations

import json
import math
import struct
import tomllib
from pathlib import Path

from hypothesis import strategies as st

from tripsmt.planner.paths import resource_dir

# --------------------------------------------------------------------------- values
HUGE = ["99999999999999999999", "9" * 400, "1e308", "-1e308", "1e999", "inf", "-inf", "nan", "NaN", "Infinity"]
ODD_TEXT = ["", " ", "3²", "٣", "३", "３", "½", "-3", "+3", "0", "-0", "3.0", "three", "$1,500", "-$500", "1_000",
            "0x10", "1e3", "[bold]x[/]", "\x1b[31mred\x1b[0m", "Zürich", "日本", "x" * 3000, "2022-03-01",
            "9999-12-31", "0001-01-01", "2022-02-30", "~nosuchuser/x", "../../etc/passwd", "-", "--", "--help"]
EDGE_NUMBERS = st.one_of(
    st.sampled_from([0, -1, 1, 2, 3, 5, 7, 10**20, -(10**20), 2**63, 2**64, 10**400, 1e308, -1e308, 1e-300, 0.5, -0.0,
                     math.inf, -math.inf, math.nan, True, False]),
    st.integers(), st.floats(allow_nan=True, allow_infinity=True))
EDGE_JSON = st.one_of(
    EDGE_NUMBERS, st.none(), st.sampled_from(ODD_TEXT + HUGE), st.text(max_size=20),
    st.lists(st.one_of(st.none(), st.integers(), st.text(max_size=8)), max_size=3),
    st.dictionaries(st.text(max_size=5), st.integers(), max_size=2),
    st.integers(1, 3000).map(lambda n: json.loads("[" * n + "]" * n) if n < 900 else "deep"),
)


def number_option(floats: bool = False) -> st.SearchStrategy[str]:
    """A command-line value for an int (or float) option."""
    good = ["1", "2", "3", "5", "10"] + (["0.001", "0.5", "5.0"] if floats else [])
    return st.one_of(st.sampled_from(good), st.sampled_from(HUGE + ODD_TEXT[:20] + ["-1", "0", "-99999999999999999999"]),
                     st.integers().map(str), st.floats().map(repr) if floats else st.nothing())


def text_option(words: list[str]) -> st.SearchStrategy[str]:
    """A command-line value for a text option: a plausible word, an odd text, anything."""
    alphabet = st.characters(blacklist_categories=("Cs",), blacklist_characters="\x00")
    return st.one_of(st.sampled_from(words), st.sampled_from(ODD_TEXT), st.text(alphabet, max_size=40))


# ----------------------------------------------------------------------- spec files
def good_spec(**over) -> dict:
    spec = {"org": "Alpha", "dest": "Beta", "days": 3, "visiting_city_number": 1,
            "date": ["2022-03-01", "2022-03-02", "2022-03-03"], "people_number": 1,
            "local_constraint": {"house rule": None, "cuisine": None, "room type": None, "transportation": None},
            "budget": 2000}
    spec.update(over)
    return spec


SPEC_FIELDS = ["org", "dest", "days", "visiting_city_number", "date", "people_number", "budget", "local_constraint",
               "idx", "query", "level"]
LOCAL_KEYS = ["house rule", "cuisine", "room type", "transportation", "flight rule", "airlines", "attraction_category"]


@st.composite
def spec_dict(draw, **over) -> dict:
    spec = good_spec(**over)
    for key in draw(st.lists(st.sampled_from(SPEC_FIELDS), max_size=2)):
        spec[key] = draw(EDGE_JSON)
    if draw(st.booleans()):
        lc = dict(spec["local_constraint"]) if isinstance(spec.get("local_constraint"), dict) else {}
        lc[draw(st.sampled_from(LOCAL_KEYS + ["wifi"]))] = draw(st.one_of(
            EDGE_JSON, st.sampled_from(["pets", "entire room", "no flight", "non-stop", "Chinese", ["Chinese"]])))
        spec["local_constraint"] = lc
    for key in draw(st.lists(st.sampled_from(SPEC_FIELDS), max_size=1)):
        spec.pop(key, None)
    return spec


def _dumps(value) -> str:
    try:
        return json.dumps(value, ensure_ascii=False, allow_nan=True)
    except ValueError:  # an integer too long for str(): write it by hand
        return json.dumps(str(value))


BROKEN = [b"", b"   \n", b"{", b"null", b"[]", b"42", b'"spec"', b"[" * 100_000 + b"]" * 100_000,
          b'{"days": ' + b"9" * 5000 + b"}", bytes(range(256)), b"\x00" * 10, b"\xff\xfe{}", b"\xef\xbb\xbf{}"]

spec_file = st.one_of(spec_dict().map(lambda s: _dumps(s).encode()), st.sampled_from(BROKEN))


@st.composite
def query_lines(draw) -> bytes:
    """A TravelPlanner query file: JSON lines of specs with idx (some broken)."""
    lines = []
    for i in range(draw(st.integers(0, 3))):
        lines.append(draw(st.one_of(spec_dict(idx=i + 1).map(_dumps).map(str.encode), st.sampled_from(BROKEN[:8]))))
    return b"\n".join(line.replace(b"\n", b" ") for line in lines) + b"\n"


@st.composite
def parse_queries(draw) -> bytes:
    """A ``bench parse`` file: each line a request text plus its gold fields."""
    lines = []
    for i in range(draw(st.integers(0, 3))):
        gold = draw(spec_dict(idx=i + 1))
        gold["query"] = draw(st.one_of(st.sampled_from(REQUESTS), EDGE_JSON))
        lines.append(_dumps(gold).encode())
    return b"\n".join(lines) + b"\n"


DAY = {"days": 1, "current_city": "from Alpha to Beta", "transportation": "Flight Number: F001, from Alpha to Beta, "
       "Departure Time: 08:00, Arrival Time: 09:30", "breakfast": "-", "attraction": "-",
       "lunch": "Beta Diner 0, Beta", "dinner": "Beta Diner 1, Beta", "accommodation": "Beta Loft, Beta"}


@st.composite
def plan_lines(draw) -> bytes:
    lines = []
    for i in range(draw(st.integers(0, 3))):
        day = dict(DAY)
        for key in draw(st.lists(st.sampled_from(list(DAY)), max_size=2)):
            day[key] = draw(EDGE_JSON)
        line = {"idx": draw(st.one_of(st.just(i + 1), EDGE_JSON)), "plan": draw(st.one_of(
            st.just([day] * 3), st.just(None), EDGE_JSON))}
        lines.append(draw(st.one_of(st.just(_dumps(line)), st.sampled_from(["{not json", "[" * 50_000, "[1]"]))))
    return "\n".join(lines).encode()


# ---------------------------------------------------------------------- requests
REQUESTS = [
    "3 days from Alpha to Beta starting March 1 2022 for 2 people, budget $2,000",
    "budget -$500, 3 days from Alpha to Beta, March 1 2022, 1 person",
    "-3 days from Alpha to Beta March 1 2022, $900",
    "$1e308 for 3 days from Alpha to Beta on 2022-03-01, 2 people",
    "3 days Alpha to Beta starting 9999-12-31 for 99999999999999999999 people",
    "a trip from Alpha to Beta for " + "9" * 100 + " days",
    "we are ³ people going from Alpha to Beta for ٣ days from March 1 2022",
]


def request_text() -> st.SearchStrategy[str]:
    alphabet = st.characters(blacklist_categories=("Cs",), blacklist_characters="\x00")
    return st.one_of(st.sampled_from(REQUESTS), st.sampled_from(ODD_TEXT),
                     st.sampled_from([100, 2000, 20_000]).map(lambda n: "9" * n),
                     st.lists(st.sampled_from(REQUESTS + ODD_TEXT[:20]), min_size=1, max_size=4).map(" ".join),
                     st.text(alphabet, max_size=200))


# ------------------------------------------------------------------- demo configs
def _toml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return "nan" if v != v else ("inf" if v == math.inf else "-inf" if v == -math.inf else repr(v))
    if isinstance(v, int):
        return str(v)
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, list):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{json.dumps(k)} = {_toml_value(x)}" for k, x in v.items()) + "}"
    return json.dumps(str(v))


def to_toml(cfg: dict) -> str:
    """A small TOML writer: top-level scalars, then one table per top-level dict (inline below)."""
    lines = [f"{json.dumps(k)} = {_toml_value(v)}" for k, v in cfg.items() if not isinstance(v, dict)]
    for k, v in cfg.items():
        if isinstance(v, dict):
            lines.append(f"[{json.dumps(k)}]")
            lines += [f"{json.dumps(a)} = {_toml_value(b)}" for a, b in v.items()]
    return "\n".join(lines) + "\n"


def _demo_config() -> dict:
    cfg = tomllib.loads((resource_dir("data") / "demo_config.toml").read_text(encoding="utf-8"))
    cfg["cities"] = [c for c in cfg["cities"] if c["state"] in ("Arizona", "California")][:6]  # a small demo
    return cfg


def _leaves(value, path=()):
    if isinstance(value, dict):
        for k, v in value.items():
            yield from _leaves(v, path + (k,))
    elif isinstance(value, list) and value:
        yield path, value
        for i, v in enumerate(value[:3]):
            yield from _leaves(v, path + (i,))
    else:
        yield path, value


@st.composite
def demo_config(draw) -> bytes:
    cfg = _demo_config()
    leaves = [p for p, _ in _leaves(cfg) if p]
    for path in draw(st.lists(st.sampled_from(leaves), max_size=3)):
        node = cfg
        for step in path[:-1]:
            node = node[step]
        new = draw(st.one_of(EDGE_JSON, st.just([]), st.just(""), st.just([2, 1]), st.just([0.0, 0.0])))
        if isinstance(new, str) and new == "deep":
            new = []
        if isinstance(new, int) and not isinstance(new, bool) and abs(new) > 2**63:
            new = float("inf")  # TOML integers are 64-bit
        node[path[-1]] = new
    if draw(st.booleans()):
        return to_toml(cfg).encode()
    return draw(st.sampled_from([b"", b"seed = 'x'", b"[[[", b"\x00\x01", b"\xff\xfe", b"seed = 1\n"]))


# ------------------------------------------------------------------ scenario files
def scenario_file() -> st.SearchStrategy[bytes]:
    edge = st.one_of(EDGE_JSON, st.just(10**6), st.just([10**6] * 3))
    shapes = st.one_of(
        st.builds(lambda n, s: {"domain": "block", "block_number": n, "score": s}, edge, st.one_of(
            st.lists(st.integers(-5, 30), max_size=12), edge)),
        st.builds(lambda xs: {"domain": "task_allocation", "scenario": xs}, st.one_of(
            st.lists(st.integers(-5, 100), max_size=8), st.lists(st.just(10**6), max_size=12), edge)),
        st.builds(lambda pts: {"domain": "tsp", "scenario": pts}, st.one_of(
            st.lists(st.lists(st.floats(-2, 2), min_size=2, max_size=2), max_size=7), edge)),
        st.builds(lambda t, c: {"domain": "warehouse", "task_id": t, "coordinates": c}, st.one_of(
            st.lists(st.integers(-2, 50), max_size=5), edge), st.one_of(
            st.lists(st.lists(st.floats(0, 1), min_size=2, max_size=2), max_size=6), edge)),
    )
    return st.one_of(shapes.map(lambda d: _dumps(d).encode()), st.sampled_from(BROKEN))


# ---------------------------------------------------------------------- GGUF files
def _gguf_string(s: bytes, length: int | None = None) -> bytes:
    return struct.pack("<Q", len(s) if length is None else length) + s


def gguf_file() -> st.SearchStrategy[bytes]:
    head = b"GGUF" + struct.pack("<I", 3) + struct.pack("<Q", 0)

    def kv(n_kv: int, body: bytes) -> bytes:
        return head + struct.pack("<Q", n_kv) + body

    good_kv = _gguf_string(b"general.architecture") + struct.pack("<I", 8) + _gguf_string(b"gemma3")
    cases = [
        kv(1, _gguf_string(b"x", 2**64 - 1)),  # a key length of 2^64-1
        kv(1, _gguf_string(b"k") + struct.pack("<I", 8) + _gguf_string(b"v", 2**64 - 1)),  # a string that long
        kv(1, _gguf_string(b"k") + struct.pack("<I", 9) + struct.pack("<IQ", 4, 2**62)),  # 2^62 integers
        kv(1, _gguf_string(b"k") + struct.pack("<I", 9) + struct.pack("<IQ", 8, 2**62)),  # 2^62 strings
        kv(1, _gguf_string(b"k") + struct.pack("<I", 9) + struct.pack("<IQ", 9, 1) * 5000 + struct.pack("<IQ", 4, 0)),
        kv(2**63, good_kv), kv(1, _gguf_string(b"k") + struct.pack("<I", 99)), kv(3, good_kv), kv(1, good_kv),
        b"GGUF", b"GGUF" + struct.pack("<I", 1), b"GGML" + b"\x00" * 40, b"", kv(1, good_kv)[:-3],
    ]
    return st.sampled_from(cases)


# ------------------------------------------------------------------- sessions
def session_file(valid: dict) -> st.SearchStrategy[bytes]:
    keys = list(valid)

    @st.composite
    def mutated(draw) -> bytes:
        data = json.loads(json.dumps(valid))
        for key in draw(st.lists(st.sampled_from(keys), max_size=2)):
            data[key] = draw(st.one_of(EDGE_JSON, st.just([42]), st.just(["oops"]), st.just([{"a": 1}])))
        if draw(st.booleans()) and isinstance(data.get("spec"), dict):
            data["spec"][draw(st.sampled_from(SPEC_FIELDS))] = draw(EDGE_JSON)
        if draw(st.booleans()) and isinstance(data.get("rounds"), list) and data["rounds"]:
            rnd = data["rounds"][0]
            if isinstance(rnd, dict):
                rnd[draw(st.sampled_from(list(rnd) or ["number"]))] = draw(EDGE_JSON)
        for key in draw(st.lists(st.sampled_from(keys), max_size=1)):
            data.pop(key, None)
        return _dumps(data).encode()

    return st.one_of(st.just(json.dumps(valid).encode()), mutated(), st.sampled_from(BROKEN))


def read_bytes(path: Path) -> bytes:
    return path.read_bytes()

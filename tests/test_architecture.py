"""What may import what inside ``tripsmt.planner`` (docs/architecture.md), read from the source with
``ast``: every ``import`` counts, at module level or inside a function.

A *unit* is a top-level folder of planner/ (``encode``, ``travel``, …) or a top-level module
(``solve``, ``prompting``, …). The rules:

* every import goes to the same or an earlier layer of docs/architecture.md (:data:`LAYERS`, which
  is that table), and the library never imports the command line;
* no cycle between units;
* the solver and the encoder reach no domain, no sandbox, no repair (not even through an import
  inside a function); what they load when imported holds no template and no model code (the
  plan's rendering, imported when a result is printed, shows parsed requests too);
* ``prompting`` (the template layer) knows no domain and no stage: it imports only ``paths``;
* loading the encoder loads nothing of repair.

``importlib.import_module("tripsmt.planner.…")`` with the name written out counts too; registries
that keep a module's name in data (a domain's sandbox namespace, a backend class) are resolved at
run time and are not edges here.
"""

from __future__ import annotations

import ast
import re
import subprocess
import sys
from functools import cache
from pathlib import Path

import pytest

PLANNER = Path(__file__).resolve().parent.parent / "planner"
ROOT = "tripsmt.planner"

#: the layers of docs/architecture.md: a unit imports from the layers above it and, without a
#: cycle, from its own
LAYERS = [
    ["errors", "clock", "names", "paths", "files", "display", "status", "limits", "rules", "terms"],
    ["spec", "specio", "plan", "db"],
    ["llm", "prompting", "sandbox"],
    ["verify", "evaluate"],
    ["extract", "settle", "render"],
    ["encode", "objective", "itinerary", "solve"],
    ["travel", "repair", "export"],
    ["domains", "engine"],
    ["pipeline", "bench"],
]
ARCHITECTURE = PLANNER.parent / "docs" / "architecture.md"

#: units the solver and the encoder must never reach
NOT_FROM_SOLVER = {"travel", "domains", "engine", "sandbox", "repair", "pipeline", "bench", "settle"}
#: units whose loading would bring template or model code (and what uses them)
TEMPLATE_CODE = {"prompting", "llm", "extract", "render", "travel", "domains", "repair"}


def module_name(path: Path) -> str:
    parts = list(path.relative_to(PLANNER).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join([ROOT, *parts])


def unit(module: str) -> str:
    parts = module.split(".")
    return parts[2] if len(parts) > 2 else "__init__"


@cache
def modules() -> dict[str, Path]:
    return {module_name(p): p for p in PLANNER.rglob("*.py")}


def imports_of(source: str, module: str, is_package: bool, *, eager_only: bool = False) -> set[str]:
    """The planner modules ``source`` imports (``eager_only``: only at module level, where an
    import runs when the module is loaded)."""
    known = modules()
    package = module if is_package else module.rsplit(".", 1)[0]
    tree = ast.parse(source)
    nodes = tree.body if eager_only else list(ast.walk(tree))
    if eager_only:  # module level, including inside if/try blocks, but not in functions or classes
        todo, nodes = list(tree.body), []
        while todo:
            node = todo.pop()
            nodes.append(node)
            if isinstance(node, (ast.If, ast.Try)):
                todo += node.body + node.orelse + getattr(node, "finalbody", [])
                todo += [n for h in getattr(node, "handlers", []) for n in h.body]
    out = set()
    for node in nodes:
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif _imports_by_name(node):
            names = [node.args[0].value]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            names = [target] + [f"{target}.{a.name}" for a in node.names]
        else:
            continue
        for name in names:
            # "import a.b.c" also loads a and a.b
            parts = name.split(".")
            out |= {".".join(parts[:i]) for i in range(3, len(parts) + 1)}
    return {m for m in out if m in known and m != module}


def _imports_by_name(node: ast.AST) -> bool:
    """``importlib.import_module("tripsmt.planner.…")`` with the name written out: an edge too."""
    if not isinstance(node, ast.Call) or not node.args or not isinstance(node.args[0], ast.Constant):
        return False
    func = node.func
    called = func.attr if isinstance(func, ast.Attribute) else getattr(func, "id", "")
    return called == "import_module" and isinstance(node.args[0].value, str)


@cache
def graph(eager_only: bool = False) -> dict[str, frozenset[str]]:
    return {m: frozenset(imports_of(p.read_text(encoding="utf-8"), m, p.name == "__init__.py", eager_only=eager_only))
            for m, p in modules().items()}


def reach(start: str, g: dict[str, frozenset[str]]) -> dict[str, list[str]]:
    """Every module ``start`` reaches in ``g``, with one import path to it."""
    paths, todo = {start: [start]}, [start]
    while todo:
        m = todo.pop()
        for n in sorted(g[m]):
            if n not in paths:
                paths[n] = paths[m] + [n]
                todo.append(n)
    return paths


def unit_cycles(g: dict[str, frozenset[str]]) -> list[list[str]]:
    """The strongly connected sets of more than one unit (Tarjan), each sorted."""
    edges: dict[str, set[str]] = {unit(m): set() for m in g}
    for m, targets in g.items():
        edges[unit(m)] |= {unit(t) for t in targets if unit(t) != unit(m)}
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    out: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        for w in edges[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            group = []
            while True:
                w = stack.pop()
                group.append(w)
                if w == v:
                    break
            if len(group) > 1:
                out.append(sorted(group))

    for v in sorted(edges):
        if v not in index:
            visit(v)
    return out


def witness(g: dict[str, frozenset[str]], group: list[str]) -> list[str]:
    """The imports that tie a cycle of units together, for the failure message."""
    return sorted(f"{m} -> {t}" for m, ts in g.items() for t in ts
                  if unit(m) in group and unit(t) in group and unit(m) != unit(t))


# ------------------------------------------------------------------------------- the rules
def test_no_cycle_between_the_folders_and_modules_of_planner():
    g = graph()
    cycles = unit_cycles(g)
    assert not cycles, "\n".join(f"cycle between {c}:\n  " + "\n  ".join(witness(g, c)) for c in cycles)


def test_every_import_goes_up_the_layers():
    layer = {u: n for n, row in enumerate(LAYERS) for u in row}
    units = {unit(m) for m in modules()} - {"__init__"}
    assert units <= set(layer), f"place {sorted(units - set(layer))} in a layer of docs/architecture.md and LAYERS"
    down = sorted(f"{m} -> {t}" for m, ts in graph().items() for t in ts
                  if unit(m) in layer and unit(t) in layer and layer[unit(t)] > layer[unit(m)])
    assert not down, "imports from a later layer (a row below in docs/architecture.md):\n  " + "\n  ".join(down)


def test_the_layers_are_the_table_of_docs_architecture():
    rows = [line for line in ARCHITECTURE.read_text(encoding="utf-8").splitlines() if re.match(r"\| \d+ \|", line)]
    assert [re.findall(r"`(\w+)`", row.split("|")[2]) for row in rows] == LAYERS


def test_the_library_never_imports_the_command_line():
    for path in PLANNER.rglob("*.py"):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        names = [a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names]
        names += [n.module or "" for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)]
        assert not [n for n in names if n.startswith("tripsmt.cli")], path


@pytest.mark.parametrize("start", [f"{ROOT}.solve", f"{ROOT}.encode"])
def test_the_solver_and_encoder_reach_no_domain(start):
    paths = reach(start, graph())
    bad = {m: p for m, p in paths.items() if unit(m) in NOT_FROM_SOLVER}
    assert not bad, "\n".join(" -> ".join(p) for p in bad.values())


@pytest.mark.parametrize("start", [f"{ROOT}.solve", f"{ROOT}.encode"])
def test_loading_the_solver_loads_no_template_or_model_code(start):
    paths = reach(start, graph(eager_only=True))
    bad = {m: p for m, p in paths.items() if unit(m) in TEMPLATE_CODE}
    assert not bad, "\n".join(" -> ".join(p) for p in bad.values())


def test_the_template_layer_knows_no_domain():
    assert graph()[f"{ROOT}.prompting"] <= {f"{ROOT}.paths"}


def test_loading_the_encoder_loads_nothing_of_repair():
    paths = reach(f"{ROOT}.encode", graph(eager_only=True))
    assert not [m for m in paths if unit(m) == "repair"]


def test_solving_a_spec_renders_no_template(tiny_db):
    """At run time too: ``solve`` on a spec imports neither Jinja, the template layer nor a domain."""
    code = (
        "import sys\n"
        "from tripsmt.planner.solve import solve\n"
        "from tripsmt.planner.spec import TripSpec\n"
        "spec = TripSpec.from_dict({'org': 'Alpha', 'dest': 'Beta', 'days': 3, 'visiting_city_number': 1,\n"
        "    'date': ['2022-03-01', '2022-03-02', '2022-03-03'], 'people_number': 2, 'budget': 1500})\n"
        f"assert solve(spec, {str(tiny_db)!r}).status == 'sat'\n"
        "loaded = [m for m in sys.modules if m == 'jinja2' or m.startswith(('tripsmt.planner.prompting',\n"
        "          'tripsmt.planner.travel', 'tripsmt.planner.domains', 'tripsmt.planner.repair'))]\n"
        "assert not loaded, loaded\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr


# ------------------------------------------------------------------ the checks can fail
def test_a_cycle_between_units_is_found():
    g = {f"{ROOT}.solve": frozenset({f"{ROOT}.travel.program"}),
         f"{ROOT}.travel.program": frozenset({f"{ROOT}.travel.domain"}),
         f"{ROOT}.travel.domain": frozenset({f"{ROOT}.solve"}),
         f"{ROOT}.spec": frozenset()}
    assert unit_cycles(g) == [["solve", "travel"]]
    assert witness(g, ["solve", "travel"]) == [f"{ROOT}.solve -> {ROOT}.travel.program",
                                               f"{ROOT}.travel.domain -> {ROOT}.solve"]


def test_imports_inside_functions_count_unless_only_eager_ones_are_asked_for():
    source = ("from tripsmt.planner import spec\n"
              "try:\n    import tripsmt.planner.clock\nexcept ImportError:\n    pass\n"
              "def f():\n    from tripsmt.planner.travel.api import namespace\n")
    everything = imports_of(source, f"{ROOT}.solve", False)
    assert {f"{ROOT}.spec", f"{ROOT}.clock", f"{ROOT}.travel", f"{ROOT}.travel.api"} <= everything
    eager = imports_of(source, f"{ROOT}.solve", False, eager_only=True)
    assert f"{ROOT}.clock" in eager and f"{ROOT}.travel.api" not in eager

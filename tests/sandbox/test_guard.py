"""The runtime guard, in-process: what attribute reads hand out, the z3 facade, print's cap."""

from __future__ import annotations

import ast
import ctypes
import inspect
import math
import os
import sqlite3
import types
from pathlib import Path

import pytest
import z3
from tripsmt.planner.sandbox import Z3_NAMES
from tripsmt.planner.sandbox.guard import (
    FACADE,
    AccessDenied,
    OutputBuffer,
    guarded_attr,
    make_builtins,
    rewrite,
    z3_names,
)
from tripsmt.planner.sandbox.policy import check_code

CTYPES = (ctypes._SimpleCData, ctypes._Pointer, ctypes.Structure, ctypes.Union, ctypes.Array, ctypes._CFuncPtr)


def dangerous(value) -> bool:
    """A value sandboxed code must never hold: C pointers, contexts, modules, files, paths, connections."""
    if isinstance(value, (list, tuple)):
        return any(dangerous(v) for v in value)
    return isinstance(value, (*CTYPES, z3.Context, types.ModuleType, types.FrameType, os.PathLike,
                              sqlite3.Connection)) and not (isinstance(value, types.ModuleType)
                                                            and value is math)


def z3_samples() -> dict[str, object]:
    x, y = z3.Ints("x y")
    s = z3.Solver()
    s.add(x > 1, y == x + 1)
    s.check()
    o = z3.Optimize()
    o.add(x > 2)
    h = o.minimize(x)
    o.check()
    f = z3.Function("f", z3.IntSort(), z3.IntSort())
    return {"expr": x + y, "bool": x > y, "int": z3.IntVal(3), "real": z3.RealVal("1/3"), "sort": z3.IntSort(),
            "decl": f, "app": f(x), "solver": s, "optimize": o, "objective": h, "model": s.model(),
            "assertions": s.assertions(), "statistics": s.statistics(), "result": z3.sat,
            "string": z3.StringVal("a"), "quantifier": z3.ForAll([x], x + 0 == x)}


def _no_required_args(fn) -> bool:
    try:
        sig = inspect.signature(fn)
    except (TypeError, ValueError):
        return False
    return all(p.default is not p.empty or p.kind in (p.VAR_POSITIONAL, p.VAR_KEYWORD)
               for p in sig.parameters.values())


@pytest.mark.parametrize("kind", sorted(z3_samples()))
def test_audit_no_z3_attribute_or_argumentless_method_hands_out_internals(kind):
    obj = z3_samples()[kind]
    denied = []
    for name in dir(obj):
        if name.startswith("_"):
            continue
        try:
            value = guarded_attr(obj, name)
        except AccessDenied:
            denied.append(name)
            continue
        assert not dangerous(value), f"{kind}.{name}"
        if callable(value) and _no_required_args(value) and name not in ("reset", "pop"):
            try:
                out = value()
            except Exception:  # noqa: BLE001, S112 - a method that needs state or arguments; not an escape
                continue
            if isinstance(out, types.GeneratorType):
                out = list(out)
            assert not dangerous(out), f"{kind}.{name}() returned {type(out).__name__}"
    if kind in ("expr", "sort", "decl", "solver", "model"):
        assert "ctx" in denied
    if kind in ("expr", "sort", "decl"):
        assert {"ast", "as_ast", "ctx_ref", "translate"} <= set(denied)


def test_raw_ctypes_attributes_are_refused_by_value_not_only_by_name():
    s = z3.Solver()
    s.check()
    # ModelRef.model is not on the name list (Solver.model() is a method sections need)
    with pytest.raises(AccessDenied, match="'.model' would hand out a C pointer"):
        guarded_attr(s.model(), "model")
    assert callable(guarded_attr(s, "model"))


def test_the_facade_exposes_exactly_the_allowed_names():
    for name in Z3_NAMES:
        if hasattr(z3, name):
            assert guarded_attr(FACADE, name) is not None
    for name in ("set_param", "main_ctx", "Z3_mk_context", "z3core", "os", "sys", "SolverFor", "Tactic"):
        with pytest.raises(AccessDenied, match=f"z3.{name} is not available"):
            guarded_attr(FACADE, name)
    # the constructors take no file or context argument
    assert isinstance(guarded_attr(FACADE, "Solver")(), z3.Solver)
    with pytest.raises(TypeError):
        guarded_attr(FACADE, "Solver")(logFile="/tmp/x")
    assert set(z3_names()) <= Z3_NAMES


@pytest.mark.parametrize("obj, what", [
    (os, "a module"), (Path("/"), "a file path"), (len, "a function"), (lambda: 1, "a function"),
    (str, "a class"), ((i for i in ()), "a generator"), (sqlite3.connect(":memory:"), "a Connection object"),
    (ValueError("x"), "a ValueError object"), (z3.main_ctx(), "a Context object"),
])
def test_objects_without_walkable_attributes(obj, what):
    with pytest.raises(AccessDenied, match=f"attributes of {what} are not available"):
        guarded_attr(obj, "anything")


def test_plain_values_keep_their_methods():
    assert guarded_attr([3, 1], "index")(1) == 1
    assert guarded_attr("a,b", "split")(",") == ["a", "b"]
    assert guarded_attr({"k": 1}, "get")("k") == 1
    assert guarded_attr(math, "ceil")(2.1) == 3  # math is the one module a factory may inject


def test_str_format_refuses_attribute_and_item_fields():
    fmt = guarded_attr("flight_{}_index {x:>3}", "format")
    assert fmt(2, x=5) == "flight_2_index   5"
    for template in ("{0.real}", "{0[0]}", "{a.b}", "{0:{1.imag}}"):
        with pytest.raises(AccessDenied, match="may not reach attributes or items"):
            guarded_attr(template, "format")(1, 2, a=1)


def test_private_and_frame_names_are_refused_even_past_the_static_check():
    for name in ("_secret", "__class__", "gi_frame", "f_globals", "tb_frame", "format_map"):
        with pytest.raises(AccessDenied):
            guarded_attr("text", name)


def test_print_goes_to_a_capped_buffer():
    buf = OutputBuffer(10)
    builtins = make_builtins(buf)
    builtins["print"]("hello", "world", sep="-")
    builtins["print"]("more")
    assert buf.take() == ("hello-worl", 7)
    assert buf.take() == ("", 0)
    with pytest.raises(TypeError):
        builtins["print"]("x", file=None)
    assert "open" not in builtins and "__import__" not in builtins and builtins["len"] is len


def test_rewrite_guards_every_attribute_read_and_binds_imports_to_the_facade():
    tree = check_code("import z3\nfrom z3 import Int as I\nv = cities.count('a')", names=["cities"])
    out = rewrite(tree)
    text = ast_text(out)
    assert "cities.count" not in text and "_sb_attr(cities, 'count')" in text
    assert "z3 = _sb_z3" in text and "I = _sb_attr(_sb_z3, 'Int')" in text
    assert ast_text(tree).count("_sb_") == 0  # the checked tree is left as it was
    ns = {"cities": ["a", "b", "a"], "__builtins__": make_builtins(OutputBuffer(100))}
    exec(compile(out, "<t>", "exec"), ns)  # noqa: S102 - the guarded test program
    assert ns["v"] == 2 and ns["I"] is z3.Int


def ast_text(tree) -> str:
    return ast.unparse(tree)


def test_audit_the_section_api_exposes_no_database_handle(tiny_db):
    """Walk the public attributes of the section API's objects, and of what their searches return,
    through the guard: no database object, connection, path or module is reachable; private state
    is not."""
    from tripsmt.planner.db.queries import TravelDB
    from tripsmt.planner.travel.api import TripCalls, namespace

    calls = TripCalls(TravelDB(tiny_db))
    box = namespace(calls)
    box["plan"].start_from("Alpha")
    box["plan"].travellers(2)
    cities = box["CitySearch"].run("Eastland")
    box["plan"].visit(cities, count=1)
    roots = [*box.values(), cities]
    for tool in ("FlightSearch", "DistanceSearch", "RestaurantSearch", "AttractionSearch", "AccommodationSearch"):
        calls.current = None  # each search in its own section
        roots.append(box[tool].run(cities))
    seen, frontier, walked = set(), [(r, 0) for r in roots], 0
    while frontier:
        obj, depth = frontier.pop()
        if id(obj) in seen or depth > 3:
            continue
        seen.add(id(obj))
        for name in dir(obj):
            if name.startswith("_"):
                with pytest.raises(AccessDenied):
                    guarded_attr(obj, name)
                continue
            try:
                value = guarded_attr(obj, name)
            except AccessDenied:
                continue
            walked += 1
            assert not dangerous(value) and not isinstance(value, TravelDB), f"{type(obj).__name__}.{name}"
            if not callable(value):
                items = value if isinstance(value, (list, tuple)) else [value]
                frontier.extend((v, depth + 1) for v in items[:5])
    assert walked > 30

"""check_code on its own: what a planning section may contain, and how a refusal reads."""

from __future__ import annotations

import ast

import pytest
from tripsmt.planner.errors import TripsmtError
from tripsmt.planner.sandbox import SAFE_BUILTINS, Z3_NAMES, CodeRejected, check_code
from tripsmt.planner.sandbox.policy import SANDBOX_EXIT_CODE

API = ["cities", "Hotels", "variables", "Int", "Bool", "If", "And", "Or", "Not", "Implies", "Sum",
       "Optimize", "math", "query_json"]

SECTION = """
s = Optimize()
variables['city'] = [Int('city_' + str(i)) for i in range(2)]
for i, name in enumerate(cities):
    if name in ('Alpha', 'Beta') and i < 2:
        s.assert_and_track(variables['city'][i] == i, 'visit city ' + str(i))
    else:
        continue
prices = {c: Hotels.prices(c) for c in cities}
cheap = sorted(prices, key=lambda c: min(prices[c] or [0]))
total = Sum([If(Bool(f'stay_{c}'), p, 0) for c in cities for p in prices[c][:1]])
nights = -(-query_json['days'] // 2) + math.ceil(2.5) ** 2 % 7
def room_count(people, occupancy=1):
    return max(1, people // occupancy)
pair = (cheap[0], cheap[-1]) if cheap else None
flags = {True, False} | set()
first, *rest = cities
total += 0
_ = [x for x in range(3) if x is not None]
label = 'leg {}'.format(1)
print(len(cities), sep=' ', end='\\n')
"""


def test_a_paper_style_section_passes():
    tree = check_code(SECTION, names=API)
    assert isinstance(tree, ast.Module) and len(tree.body) > 10


def test_z3_imports_bind_only_the_facade_names():
    check_code("import z3\nx = z3.Int('x')", names=[])
    check_code("import z3 as q\nx = q.Int('x')", names=[])
    check_code("from z3 import Int, If as IF\ny = IF(Int('x') > 0, 1, 2)", names=[])
    check_code("from z3 import *\ns = Solver()\nx = Real('x')", names=[])
    with pytest.raises(CodeRejected, match="z3.set_param is not available"):
        check_code("from z3 import set_param", names=[])
    with pytest.raises(CodeRejected, match="'import math'"):
        check_code("import math", names=[])
    assert "set_param" not in Z3_NAMES and {"Int", "If", "Solver", "Optimize", "Sum"} <= Z3_NAMES


def test_names_must_be_injected_builtin_or_assigned():
    check_code("a = 1\nb = a + len(cities)", names=["cities"])
    check_code("def f():\n    return later\nlater = 2\nf()", names=[])  # order within a section is free
    with pytest.raises(CodeRejected) as err:
        check_code("a = 1\nb = a + missing", names=[])
    assert err.value.reason.startswith("name 'missing' is not defined") and err.value.line == 2
    with pytest.raises(CodeRejected, match=r"the builtin iter\(\) is not available"):
        check_code("it = iter(cities)", names=["cities"])
    # shadowing an unavailable builtin with one's own variable is fine
    check_code("id = 3\nprint(id)", names=[])


def test_the_throwaway_name_is_allowed_but_private_names_are_not():
    check_code("for _ in range(3):\n    pass", names=[])
    for bad in ("_x = 1", "__builtins__", "def _f():\n    pass", "f = lambda _y: 1", "x = cities._rows"):
        with pytest.raises(CodeRejected, match="starting with '_'"):
            check_code(bad, names=["cities"])


@pytest.mark.parametrize("source, reason", [
    ("class A:\n    pass", "class definitions are not allowed"),
    ("while True:\n    pass", "while loops are not allowed"),
    ("try:\n    pass\nexcept Exception:\n    pass", "try/except is not allowed"),
    ("def g():\n    yield 1", "yield"),
    ("global x", "global/nonlocal"),
    ("assert 1", "assert statements are not allowed"),
    ("x = (y := 2)", "the := operator is not allowed"),
    ("x = b'raw'", "bytes literals are not allowed"),
    ("x = 1j", "complex literals are not allowed"),
    ("x = 1 << 3", "shift operators are not allowed"),
    ("cities.x = 1", "assigning to attributes is not allowed"),
    ("cities.x += 1", "assigning to attributes is not allowed"),
    ("def f(a: int):\n    pass", "annotations are not allowed"),
    ("async def f():\n    pass", "async code is not allowed"),
    ("x = [c async for c in cities]", "async code is not allowed"),
    ("x = f'{cities:{len(cities)}}'", "computed format specifications"),
    ("print('{}'.format_map({}))", "format_map"),
    ("g = (c for c in cities)\nf = g.gi_frame", "gi_frame"),
    ("m = cities.mro()", "class internals"),
    ("return 1", "syntax error: 'return' outside function"),
    ("for x in cities:\n    pass\nbreak", "syntax error: 'break' outside loop"),
    ("x = = 1", "syntax error"),
    ("x = 1\x00", "NUL character"),
])
def test_refused_constructs_say_why(source, reason):
    with pytest.raises(CodeRejected) as err:
        check_code(source, names=["cities"])
    assert reason in err.value.reason


def test_a_rejection_is_one_line_with_a_hint_and_the_first_problem_in_reading_order():
    with pytest.raises(CodeRejected) as err:
        check_code("x = 1\ny = open('f')\nimport os", names=[], label="flights")
    exc = err.value
    assert isinstance(exc, TripsmtError) and exc.exit_code == SANDBOX_EXIT_CODE
    assert exc.line == 2 and exc.label == "flights"
    assert str(exc) == "section 'flights' rejected: open() is not available in generated code at line 2"
    assert exc.hint and "\n" not in str(exc)
    with pytest.raises(CodeRejected) as err:  # of a.b.c, the leftmost bad attribute comes first
        check_code("v = cities.gi_code.f_back", names=["cities"])
    assert "gi_code" in err.value.reason


def test_size_and_nesting_limits():
    with pytest.raises(CodeRejected, match="the limit is 100"):
        check_code("x" * 101, names=[], max_chars=100)
    check_code("x = " + "[" * 90 + "]" * 90, names=[])
    with pytest.raises(CodeRejected, match="nested more than 100 levels"):
        check_code("x = " + "[" * 120 + "]" * 120, names=[])
    with pytest.raises(CodeRejected):
        check_code("x = " + "-" * 15000 + "1", names=[], max_chars=20_000)


def test_check_code_refuses_non_text():
    with pytest.raises(CodeRejected, match="not text"):
        check_code(b"x = 1", names=[])  # type: ignore[arg-type]


def test_the_safe_builtins_are_the_documented_ones():
    assert {"len", "range", "min", "max", "sum", "abs", "enumerate", "zip", "list", "dict", "set", "tuple",
            "int", "float", "str", "bool", "sorted", "any", "all", "round", "print"} <= SAFE_BUILTINS
    assert not {"open", "exec", "eval", "compile", "getattr", "setattr", "globals", "locals", "vars",
                "__import__", "type", "input", "breakpoint", "iter", "next"} & SAFE_BUILTINS

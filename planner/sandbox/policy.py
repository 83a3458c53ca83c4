"""The static half of the sandbox: which Python a generated section may contain.

:func:`check_code` parses a section and walks its syntax tree against an allow-list. It needs no
z3 and runs no code, so the code generator can call it on its own and feed a rejection's one-line
reason back to the model. The runtime half (guarded attribute access, restricted builtins, the
child process) is in :mod:`tripsmt.planner.sandbox.guard` and
:mod:`tripsmt.planner.sandbox.session`.
"""

from __future__ import annotations

import ast
from collections.abc import Iterable

from tripsmt.planner.errors import ExitCode, TripsmtError

#: exit code of sandbox failures (generated code refused, killed or crashed)
SANDBOX_EXIT_CODE = ExitCode.MODEL  # shared with the model backends: "model or code sandbox problem"

HINT = "generated code may use only the injected planner API, z3 and plain Python (see docs/sandbox.md)"


class CodeRejected(TripsmtError):
    """A generated section breaks the sandbox's rules; it was not run."""

    exit_code = SANDBOX_EXIT_CODE

    def __init__(self, reason: str, line: int | None = None, label: str | None = None):
        self.reason = reason
        self.line = line
        self.label = label
        where = f" at line {line}" if line else ""
        what = f"section {label!r}" if label else "generated code"
        super().__init__(f"{what} rejected: {reason}{where}", HINT)


class GeneratedCodeError(Exception):
    """Raised by a trusted finisher when what the generated sections built cannot be finished (a
    missing call, a non-linear objective): the generated code's fault, reported like a section
    that failed. Anything else a finisher raises is a bug in tripsmt (an internal error)."""


# --- what a section may contain -------------------------------------------------------------

#: the syntax a planning section needs; everything else is refused with a reason
ALLOWED_NODES: frozenset[type] = frozenset(
    {
        ast.Module, ast.Expr, ast.Assign, ast.AugAssign, ast.For, ast.If, ast.Pass, ast.Break,
        ast.Continue, ast.FunctionDef, ast.Return, ast.Lambda, ast.arguments, ast.arg,
        ast.Import, ast.ImportFrom, ast.alias,
        ast.Call, ast.keyword, ast.Attribute, ast.Subscript, ast.Slice, ast.Starred, ast.Name,
        ast.Load, ast.Store, ast.Constant, ast.List, ast.Tuple, ast.Dict, ast.Set,
        ast.ListComp, ast.SetComp, ast.DictComp, ast.GeneratorExp, ast.comprehension,
        ast.BoolOp, ast.BinOp, ast.UnaryOp, ast.Compare, ast.IfExp, ast.JoinedStr, ast.FormattedValue,
        ast.And, ast.Or, ast.Add, ast.Sub, ast.Mult, ast.Div, ast.FloorDiv, ast.Mod, ast.Pow,
        ast.Not, ast.USub, ast.UAdd, ast.Invert, ast.BitAnd, ast.BitOr, ast.BitXor,
        ast.Eq, ast.NotEq, ast.Lt, ast.LtE, ast.Gt, ast.GtE, ast.In, ast.NotIn, ast.Is, ast.IsNot,
    }
)

#: why common refused constructs are refused (the model sees this text when it regenerates)
REFUSED_WHY: dict[type, str] = {
    ast.ClassDef: "class definitions are not allowed",
    ast.While: "while loops are not allowed (use for over range or a list)",
    ast.Try: "try/except is not allowed",
    ast.Raise: "raise is not allowed",
    ast.With: "with blocks are not allowed",
    ast.AsyncFunctionDef: "async code is not allowed",
    ast.Await: "async code is not allowed",
    ast.AsyncFor: "async code is not allowed",
    ast.AsyncWith: "async code is not allowed",
    ast.Yield: "yield (generator functions) is not allowed",
    ast.YieldFrom: "yield (generator functions) is not allowed",
    ast.Global: "global/nonlocal declarations are not allowed",
    ast.Nonlocal: "global/nonlocal declarations are not allowed",
    ast.Delete: "del is not allowed",
    ast.Del: "del is not allowed",
    ast.Assert: "assert statements are not allowed (add constraints to the solver instead)",
    ast.NamedExpr: "the := operator is not allowed",
    ast.MatMult: "the @ operator is not allowed",
    ast.LShift: "shift operators are not allowed",
    ast.RShift: "shift operators are not allowed",
}
if hasattr(ast, "Match"):
    REFUSED_WHY[ast.Match] = "match statements are not allowed"

#: the builtins a section may call (the runtime binds exactly these)
SAFE_BUILTINS: frozenset[str] = frozenset(
    {
        "len", "range", "min", "max", "sum", "abs", "enumerate", "zip", "list", "dict", "set",
        "frozenset", "tuple", "int", "float", "str", "bool", "sorted", "reversed", "any", "all",
        "round", "print", "map", "filter", "isinstance", "repr", "divmod",
        "True", "False", "None",
    }
)

#: names refused wherever they appear, with the reason
FORBIDDEN_NAMES: dict[str, str] = {
    name: f"{name}() is not available in generated code"
    for name in (
        "open", "exec", "eval", "compile", "getattr", "setattr", "delattr", "hasattr", "globals",
        "locals", "vars", "dir", "type", "input", "breakpoint", "help", "object", "super",
        "memoryview", "classmethod", "staticmethod", "property", "exit", "quit",
    )
}

#: Python builtins that are simply not bound (a clearer message than "not defined")
UNBOUND_BUILTINS: frozenset[str] = frozenset(
    {"iter", "next", "id", "hash", "callable", "issubclass", "format", "chr", "ord", "ascii", "bytes",
     "bytearray", "complex", "slice", "aiter", "anext", "bin", "hex", "oct", "license", "credits",
     "copyright"}
)

#: attribute names that reach interpreter internals or walk attributes by string
FORBIDDEN_ATTRS: dict[str, str] = {
    **{a: "reaches a generator's or coroutine's frame" for a in (
        "gi_frame", "gi_code", "gi_yieldfrom", "gi_running", "gi_suspended", "cr_frame", "cr_code",
        "cr_await", "cr_origin", "cr_running", "ag_frame", "ag_code", "ag_await", "ag_running")},
    **{a: "reaches an interpreter frame" for a in (
        "f_globals", "f_locals", "f_builtins", "f_back", "f_code", "f_trace", "f_lasti", "f_lineno",
        "tb_frame", "tb_next", "tb_lasti", "tb_lineno", "with_traceback", "func_globals", "func_code")},
    # str.format is allowed, through a guard that refuses fields like {0.x} or {0[k]}
    "format_map": "str.format_map can walk attributes by name (use str.format or an f-string)",
    "mro": "class internals are not available",
}

#: names the z3 facade exposes (``import z3`` / ``from z3 import ...``); the rest of z3 is hidden
Z3_NAMES: frozenset[str] = frozenset(
    {
        "Int", "Ints", "IntVal", "IntSort", "Real", "Reals", "RealVal", "RealSort", "Q", "RatVal",
        "Bool", "Bools", "BoolVal", "BoolSort", "String", "StringVal", "StringSort",
        "If", "And", "Or", "Not", "Implies", "Xor", "Distinct", "Sum", "Product",
        "PbEq", "PbLe", "PbGe", "AtMost", "AtLeast", "ToInt", "ToReal", "IsInt", "Abs",
        "Solver", "Optimize", "sat", "unsat", "unknown", "is_true", "is_false", "simplify",
        "Function", "Const", "Consts", "ForAll", "Exists",
    }
)

#: pure modules a factory may inject whose attributes sections may read (``math.ceil``)
SAFE_MODULES: frozenset[str] = frozenset({"math"})

MAX_DEPTH = 100


def _why_not_node(node: ast.AST) -> str | None:
    kind = type(node)
    if kind in ALLOWED_NODES:
        return None
    return REFUSED_WHY.get(kind, f"{kind.__name__} is not allowed")


def _private(name: str) -> bool:
    """``_x`` and dunders are private; the bare throwaway name ``_`` is allowed."""
    return name.startswith("_") and name != "_"


def check_code(
    source: str,
    *,
    names: Iterable[str],
    max_chars: int = 20_000,
    label: str | None = None,
    protected: Iterable[str] = (),
) -> ast.Module:
    """Parse ``source`` and check it against the sandbox's rules; return the syntax tree.

    ``names`` are the names the section may read besides the safe builtins and what it assigns
    itself (the injected API, and what earlier sections defined); ``protected`` are names it may
    not bind at all (the injected API: ``plan = None`` would break every later section). Raises
    :class:`CodeRejected` with a one-line ``reason`` and the 1-based ``line`` of the first problem.

    >>> check_code("x = len(cities)", names=["cities"]).body[0].lineno
    1
    >>> try:
    ...     check_code("import os", names=[])
    ... except CodeRejected as exc:
    ...     print(exc.reason, exc.line)
    imports other than z3 are not allowed ('import os') 1
    """
    if not isinstance(source, str):
        raise CodeRejected("the code is not text", None, label)
    if len(source) > max_chars:
        raise CodeRejected(f"the code is {len(source):,} characters long (the limit is {max_chars:,})",
                           None, label)
    if "\x00" in source:
        raise CodeRejected("the code contains a NUL character", None, label)
    try:
        tree = ast.parse(source, filename="<section>", mode="exec")
    except SyntaxError as exc:
        raise CodeRejected(f"syntax error: {exc.msg}", exc.lineno, label) from None
    except (RecursionError, MemoryError):
        raise CodeRejected("the code is nested too deeply to parse", None, label) from None

    known = set(names) | SAFE_BUILTINS
    fixed = frozenset(protected)
    loads: list[ast.Name] = []
    problems: list[tuple[tuple[int, int], CodeRejected]] = []
    # iterative walk with depth: a deeply nested tree must not exhaust the parent's stack
    stack: list[tuple[ast.AST, int, tuple[int, int], int | None]] = [(tree, 0, (0, 0), None)]
    while stack:
        node, depth, outer, line = stack.pop()
        # nodes without a position (contexts, operators) take their parent's
        here = _position(node) if hasattr(node, "lineno") else outer
        line = getattr(node, "lineno", line)
        if depth > MAX_DEPTH:
            raise CodeRejected(f"the code is nested more than {MAX_DEPTH} levels deep", line, label)
        try:
            why = _why_not_node(node)
            if why:
                raise CodeRejected(why, line, label)
            _check_node(node, known, fixed, loads, label)
        except CodeRejected as exc:
            problems.append((here, exc))
        stack.extend((child, depth + 1, here, line) for child in reversed(list(ast.iter_child_nodes(node))))

    for name in loads:
        if name.id in known:
            continue
        if name.id in UNBOUND_BUILTINS:
            reason = f"the builtin {name.id}() is not available in generated code"
        else:
            reason = f"name {name.id!r} is not defined (not injected, not a builtin, not assigned in the code)"
        problems.append((_position(name), CodeRejected(reason, name.lineno, label)))
    if problems:  # the first in reading order (of a.b.c, the leftmost attribute)
        raise min(problems, key=lambda p: p[0])[1]
    try:
        compile(tree, "<section>", "exec", dont_inherit=True)
    except SyntaxError as exc:
        raise CodeRejected(f"syntax error: {exc.msg}", exc.lineno, label) from None
    except (RecursionError, MemoryError):
        raise CodeRejected("the code is nested too deeply to compile", None, label) from None
    return tree


def _position(node: ast.AST) -> tuple[int, int]:
    if isinstance(node, ast.Attribute):  # its col_offset is where the whole a.b.c starts
        return (node.end_lineno or 0, node.end_col_offset or 0)
    return (getattr(node, "lineno", 0), getattr(node, "col_offset", 0))


def _check_node(node: ast.AST, known: set[str], fixed: frozenset[str], loads: list[ast.Name],
                label: str | None) -> None:
    line = getattr(node, "lineno", None)

    def reject(reason: str):
        raise CodeRejected(reason, line, label)

    def bind(name: str) -> None:
        if name in fixed:
            reject(f"{name!r} is a name of the planner's API and cannot be assigned (choose another name)")
        _bind(name, known, reject)

    if isinstance(node, ast.Name):
        if _private(node.id):
            reject(f"names starting with '_' are not allowed ({node.id!r})")
        if node.id in FORBIDDEN_NAMES:
            reject(FORBIDDEN_NAMES[node.id])
        if isinstance(node.ctx, ast.Store):
            bind(node.id)
        else:
            loads.append(node)
    elif isinstance(node, ast.Attribute):
        if node.attr.startswith("_"):
            reject(f"attributes starting with '_' are not allowed ('.{node.attr}')")
        if node.attr in FORBIDDEN_ATTRS:
            reject(f"'.{node.attr}' is not allowed: {FORBIDDEN_ATTRS[node.attr]}")
        if not isinstance(node.ctx, ast.Load):
            reject(f"assigning to attributes is not allowed ('.{node.attr} = ...')")
    elif isinstance(node, ast.Import):
        for alias in node.names:
            if alias.name != "z3":
                reject(f"imports other than z3 are not allowed ('import {alias.name}')")
            bind(alias.asname or "z3")
    elif isinstance(node, ast.ImportFrom):
        if node.module != "z3" or node.level:
            reject(f"imports other than z3 are not allowed ('from {'.' * node.level}{node.module or ''} import ...')")
        for alias in node.names:
            if alias.name == "*":
                known.update(Z3_NAMES)
                continue
            if alias.name not in Z3_NAMES:
                reject(f"z3.{alias.name} is not available in generated code")
            bind(alias.asname or alias.name)
    elif isinstance(node, ast.Constant):
        if not isinstance(node.value, (str, int, float, bool, type(None))):
            reject(f"{type(node.value).__name__} literals are not allowed")
    elif isinstance(node, ast.FunctionDef):
        if node.decorator_list:
            reject("decorators are not allowed")
        if node.returns is not None or any(a.annotation is not None for a in _all_args(node.args)):
            reject("annotations are not allowed")
        bind(node.name)
    elif isinstance(node, ast.Lambda):
        pass
    elif isinstance(node, ast.arg):
        bind(node.arg)
    elif isinstance(node, ast.FormattedValue):
        if node.format_spec is not None and not all(isinstance(v, ast.Constant)
                                                    for v in node.format_spec.values):
            reject("computed format specifications in f-strings are not allowed")
    elif isinstance(node, ast.comprehension) and node.is_async:
        reject("async code is not allowed")


def _all_args(args: ast.arguments) -> list[ast.arg]:
    out = [*args.posonlyargs, *args.args, *args.kwonlyargs]
    if args.vararg:
        out.append(args.vararg)
    if args.kwarg:
        out.append(args.kwarg)
    return out


def _bind(name: str, known: set[str], reject) -> None:
    if _private(name):
        reject(f"names starting with '_' are not allowed ({name!r})")
    if name in FORBIDDEN_NAMES:
        reject(FORBIDDEN_NAMES[name])
    known.add(name)

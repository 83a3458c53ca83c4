"""The runtime half of the sandbox, used inside the child process only.

* :func:`rewrite` turns every attribute read ``a.b`` of a checked section into
  ``_sb_attr(a, 'b')`` and every ``import z3`` / ``from z3 import ...`` into bindings from the
  z3 facade, so nothing reaches an attribute or a module without passing :func:`guarded_attr`;
* :func:`guarded_attr` refuses attributes of interpreter internals (functions, frames, code,
  generators, classes, modules), private names, z3's C-level handles (``.ctx``, ``.ast``, ctypes
  pointers) and anything that would hand out a module, a file, a path, a database connection or a
  ctypes object;
* :func:`make_builtins` is the whole of the builtins a section sees, with ``print`` writing to a
  capped buffer.

This module imports z3 (the facade wraps it); the parent process never imports it.
"""

from __future__ import annotations

import ast
import builtins
import copy
import ctypes
import io
import os
import sqlite3
import string
import types
from typing import Any

import z3
from tripsmt.planner.sandbox.policy import FORBIDDEN_ATTRS, SAFE_BUILTINS, SAFE_MODULES, Z3_NAMES

ATTR_GUARD = "_sb_attr"
Z3_FACADE = "_sb_z3"


class AccessDenied(Exception):
    """A section reached for something the sandbox does not hand out (raised at run time)."""


# --- what is never handed out, and what has no attributes to walk --------------------------

_CTYPES = (ctypes._SimpleCData, ctypes._Pointer, ctypes.Structure, ctypes.Union, ctypes.Array,
           ctypes._CFuncPtr)

#: values no attribute read may return: they reach the OS, files or raw memory
_NEVER_HANDED_OUT: tuple[type, ...] = (
    types.ModuleType, types.FrameType, types.CodeType, types.TracebackType, *_CTYPES,
    io.IOBase, sqlite3.Connection, sqlite3.Cursor, z3.Context,
    *((sqlite3.Blob,) if hasattr(sqlite3, "Blob") else ()),
)

#: objects whose attributes are interpreter internals (``f.__globals__``' cousins, class walks)
_NO_ATTRIBUTES: tuple[type, ...] = (
    *_NEVER_HANDED_OUT, type, types.FunctionType, types.MethodType, types.BuiltinFunctionType,
    types.GeneratorType, types.CoroutineType, types.AsyncGeneratorType, types.CellType,
    types.MethodWrapperType, types.WrapperDescriptorType, types.MethodDescriptorType,
    types.ClassMethodDescriptorType, types.GetSetDescriptorType, types.MemberDescriptorType,
    types.MappingProxyType, property, staticmethod, classmethod, BaseException,
)

#: z3 attributes that are C-level handles, other contexts, files or global state
Z3_DENIED_ATTRS: frozenset[str] = frozenset(
    {
        "ctx", "ast", "as_ast", "ctx_ref", "as_func_decl", "translate", "use_pp", "from_file",
        "from_string", "set_on_model", "set", "help", "param_descrs", "solver", "optimize",
        "fixedpoint", "vector", "stats", "eh", "ref", "descr", "import_model_converter",
        "interrupt",
    }
)


def _kind(obj: Any) -> str:
    if isinstance(obj, types.ModuleType):
        return "a module"
    if isinstance(obj, type):
        return "a class"
    if isinstance(obj, (types.FunctionType, types.MethodType, types.BuiltinFunctionType)):
        return "a function"
    if isinstance(obj, (types.GeneratorType, types.CoroutineType, types.AsyncGeneratorType)):
        return "a generator"
    if isinstance(obj, _CTYPES):
        return "a C pointer"
    if isinstance(obj, os.PathLike):
        return "a file path"
    return f"a {type(obj).__name__} object"


def _is_z3(obj: Any) -> bool:
    return type(obj).__module__.split(".", 1)[0] == "z3"


def _safe_module(obj: Any) -> bool:
    return isinstance(obj, types.ModuleType) and obj.__name__ in SAFE_MODULES


def _refuse_value(value: Any) -> str | None:
    if _safe_module(value):
        return None
    if isinstance(value, (*_NEVER_HANDED_OUT, os.PathLike)):
        return _kind(value)
    owner = getattr(value, "__self__", None) if isinstance(value, types.BuiltinFunctionType) else None
    if isinstance(owner, types.ModuleType) and not _safe_module(owner):
        return f"a function of the module {owner.__name__}"
    return None


_FORMATTER = string.Formatter()


def _check_template(template: str, depth: int = 0) -> None:
    for _, field, spec, _ in _FORMATTER.parse(template):
        if field is not None and ("." in field or "[" in field):
            raise AccessDenied(f"str.format fields may not reach attributes or items ({{{field}}})")
        if spec and depth < 2:
            _check_template(spec, depth + 1)


def _safe_format(template: str):
    def format(*args: Any, **kwargs: Any) -> str:
        """str.format without attribute or item fields ({0.x}, {0[k]})."""
        _check_template(template)
        return template.format(*args, **kwargs)

    return format


class Z3Facade:
    """What ``import z3`` binds: only the z3 names in :data:`~policy.Z3_NAMES`."""

    __slots__ = ("_names",)

    def __init__(self) -> None:
        names = {n: getattr(z3, n) for n in Z3_NAMES if hasattr(z3, n)}
        # constructors without their file/context parameters (Solver(logFile=...) writes a file)
        names["Solver"] = _solver
        names["Optimize"] = _optimize
        object.__setattr__(self, "_names", names)

    def __repr__(self) -> str:
        return "<z3 (sandboxed)>"

    def get(self, name: str) -> Any:
        names = object.__getattribute__(self, "_names")
        if name not in names:
            raise AccessDenied(f"z3.{name} is not available in generated code")
        return names[name]


def _solver() -> z3.Solver:
    """A fresh z3 Solver."""
    return z3.Solver()


def _optimize() -> z3.Optimize:
    """A fresh z3 Optimize."""
    return z3.Optimize()


FACADE = Z3Facade()


def guarded_attr(obj: Any, name: str) -> Any:
    """``obj.name`` for sandboxed code, or :class:`AccessDenied` saying why not."""
    if name.startswith("_"):
        raise AccessDenied(f"'.{name}' is private")
    if name in FORBIDDEN_ATTRS:
        raise AccessDenied(f"'.{name}' is not available: {FORBIDDEN_ATTRS[name]}")
    if obj is FACADE:
        return FACADE.get(name)
    if _safe_module(obj):
        value = getattr(obj, name)
        if isinstance(value, types.ModuleType):
            raise AccessDenied(f"'.{name}' would hand out a module")
        return value
    if name == "format" and isinstance(obj, str):
        return _safe_format(obj)
    if isinstance(obj, (*_NO_ATTRIBUTES, os.PathLike)):
        raise AccessDenied(f"attributes of {_kind(obj)} are not available ('.{name}')")
    if _is_z3(obj) and name in Z3_DENIED_ATTRS:
        raise AccessDenied(f"'.{name}' of a z3 object is not available in generated code")
    value = getattr(obj, name)
    why = _refuse_value(value)
    if why:
        raise AccessDenied(f"'.{name}' would hand out {why}")
    return value


# --- print and the builtins ----------------------------------------------------------------

class OutputBuffer:
    """``print``'s destination: keeps the first ``limit`` characters and counts the rest."""

    def __init__(self, limit: int):
        self.limit = limit
        self.parts: list[str] = []
        self.size = 0
        self.dropped = 0

    def write(self, text: str) -> None:
        room = self.limit - self.size
        if room <= 0:
            self.dropped += len(text)
            return
        if len(text) > room:
            self.dropped += len(text) - room
            text = text[:room]
        self.parts.append(text)
        self.size += len(text)

    def take(self) -> tuple[str, int]:
        """The kept text and how many characters were dropped; empties the buffer."""
        out, dropped = "".join(self.parts), self.dropped
        self.parts, self.size, self.dropped = [], 0, 0
        return out, dropped


def make_print(buffer: OutputBuffer):
    def print(*values: Any, sep: str | None = " ", end: str | None = "\n") -> None:
        """print(*values, sep=' ', end='\\n'): to the section's output (capped)."""
        sep = " " if sep is None else sep
        end = "\n" if end is None else end
        if not isinstance(sep, str) or not isinstance(end, str):
            raise TypeError("print: sep and end must be strings")
        buffer.write(sep.join(str(v) for v in values) + end)

    return print


def make_builtins(buffer: OutputBuffer) -> dict[str, Any]:
    """The builtins of a sandboxed namespace: the safe names, print, and the two guard hooks."""
    out: dict[str, Any] = {name: getattr(builtins, name) for name in SAFE_BUILTINS
                           if name not in ("print", "True", "False", "None")}
    out["print"] = make_print(buffer)
    out[ATTR_GUARD] = guarded_attr
    out[Z3_FACADE] = FACADE
    return out


# --- rewriting a checked tree --------------------------------------------------------------

class _Rewriter(ast.NodeTransformer):
    def visit_Attribute(self, node: ast.Attribute) -> ast.AST:
        self.generic_visit(node)
        if not isinstance(node.ctx, ast.Load):  # check_code refuses these; never reach here
            raise AccessDenied("assigning to attributes is not allowed")
        call = ast.Call(func=ast.Name(ATTR_GUARD, ast.Load()),
                        args=[node.value, ast.Constant(node.attr)], keywords=[])
        return ast.copy_location(call, node)

    def visit_Import(self, node: ast.Import) -> list[ast.AST]:
        return [ast.copy_location(ast.Assign(targets=[ast.Name(a.asname or "z3", ast.Store())],
                                             value=ast.Name(Z3_FACADE, ast.Load())), node)
                for a in node.names]

    def visit_ImportFrom(self, node: ast.ImportFrom) -> list[ast.AST]:
        pairs = ([(n, n) for n in sorted(Z3_NAMES)] if any(a.name == "*" for a in node.names)
                 else [(a.name, a.asname or a.name) for a in node.names])
        return [ast.copy_location(
            ast.Assign(targets=[ast.Name(bound, ast.Store())],
                       value=ast.Call(func=ast.Name(ATTR_GUARD, ast.Load()),
                                      args=[ast.Name(Z3_FACADE, ast.Load()), ast.Constant(name)],
                                      keywords=[])), node)
                for name, bound in pairs]


def rewrite(tree: ast.Module) -> ast.Module:
    """A checked tree with guarded attribute reads and facade imports (the input is not changed)."""
    out = _Rewriter().visit(copy.deepcopy(tree))
    return ast.fix_missing_locations(out)


def z3_names() -> dict[str, Any]:
    """The facade's names as a dict, for factories that inject z3 paper-style (``Int``, ``If``, ...)
    instead of having the code ``import z3``."""
    return {name: FACADE.get(name) for name in sorted(Z3_NAMES) if hasattr(z3, name)}

"""In-process test doubles of :mod:`tripsmt.planner.sandbox` (same names and interface, no
isolation) and a scripted language-model backend, for testing the engine and the domains
without a child process or a model. Pass ``sandbox=doubles`` to ``run_program``."""

from __future__ import annotations

import ast
import builtins
import importlib
import json
import time
from dataclasses import dataclass, field
from typing import ClassVar

from tripsmt.planner.errors import TripsmtError
from tripsmt.planner.llm.base import Completion, ModelInfo

SAFE_BUILTINS = {name: getattr(builtins, name) for name in (
    "len", "range", "min", "max", "sum", "abs", "enumerate", "zip", "list", "dict", "set", "tuple",
    "int", "float", "str", "bool", "sorted", "any", "all", "round", "print", "True", "False", "None")}


class CodeRejected(TripsmtError):
    exit_code = 2

    def __init__(self, reason: str, line: int | None = None, label: str | None = None):
        super().__init__(reason)
        self.reason, self.line, self.label = reason, line, label


class SandboxError(TripsmtError):
    exit_code = 5


@dataclass
class SandboxLimits:
    cpu_seconds: float = 30
    wall_seconds: float = 60


@dataclass
class RunResult:
    ok: bool
    label: str = "section"
    error: str | None = None
    line: int | None = None
    stdout: str = ""
    seconds: float = 0.0


def check_code(source: str, *, names, max_chars: int = 20_000, label: str | None = None,
               protected=()) -> ast.Module:
    if len(source) > max_chars:
        raise CodeRejected(f"the code is {len(source)} characters, more than {max_chars}", None, label)
    try:
        tree = ast.parse(source)
    except SyntaxError as exc:
        raise CodeRejected(f"syntax error: {exc.msg}", exc.lineno, label) from None
    allowed = set(names) | set(SAFE_BUILTINS)
    assigned = {n.id for n in ast.walk(tree) if isinstance(n, ast.Name) and isinstance(n.ctx, ast.Store)}
    for node in ast.walk(tree):
        if isinstance(node, ast.Import | ast.ImportFrom):
            raise CodeRejected("imports are not allowed", node.lineno, label)
        if isinstance(node, ast.Attribute) and node.attr.startswith("_"):
            raise CodeRejected(f"attribute {node.attr!r} is not allowed", node.lineno, label)
        if isinstance(node, ast.Name) and isinstance(node.ctx, ast.Load) and node.id not in allowed | assigned:
            raise CodeRejected(f"unknown name {node.id!r}", node.lineno, label)
    return tree


class SandboxSession:
    """The real session's interface in this process: ``names`` / ``finishers`` after start,
    ``run`` (static check first, a failed run leaves no new names), ``finish(name, args)``
    calling ``fn(namespace, **args)``, JSON across the 'boundary'. Records sessions and runs."""

    sessions: ClassVar[list[SandboxSession]] = []

    def __init__(self, factory: str, args: dict | None = None, *, limits: SandboxLimits | None = None):
        module, func = factory.split(":")
        names, finishers = getattr(importlib.import_module(module), func)(json.loads(json.dumps(args or {})))
        self.namespace = {"__builtins__": SAFE_BUILTINS, **names}
        self._finishers = finishers
        self.names = tuple(names)
        self.finishers = tuple(finishers)
        self.runs: list[str] = []
        self.finished: list[str] = []
        self.closed = False
        SandboxSession.sessions.append(self)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.closed = True
        return False

    def run(self, source: str, label: str | None = None, *, timeout: float | None = None) -> RunResult:
        label = label or "section"
        check_code(source, names=self.names, label=label)
        start = time.perf_counter()
        self.runs.append(label)
        before = dict(self.namespace)
        try:
            exec(compile(source, f"<{label}>", "exec"), self.namespace)  # noqa: S102 - a double of the sandbox
        except Exception as exc:  # noqa: BLE001 - reported like the real sandbox: one line
            self.namespace.clear()
            self.namespace.update(before)
            tb = exc.__traceback__
            while tb is not None and tb.tb_frame.f_code.co_filename != f"<{label}>":
                tb = tb.tb_next
            line = tb.tb_lineno if tb is not None else None
            where = f" at line {line}" if line else ""
            return RunResult(False, label, f"{type(exc).__name__}: {exc}{where}", line,
                             seconds=time.perf_counter() - start)
        self.names = tuple(n for n in self.namespace if n != "__builtins__")
        return RunResult(True, label, seconds=time.perf_counter() - start)

    def finish(self, name: str, args: dict | None = None, *, timeout: float | None = None):
        self.finished.append(name)
        return json.loads(json.dumps(self._finishers[name](self.namespace, **(args or {}))))


@dataclass
class ScriptedBackend:
    """A backend that answers each section from a script: ``{section: [code, code, …]}`` - the
    n-th call for a section gets the n-th code (the last one repeats). Records the prompts."""

    script: dict[str, list[str]]
    name: str = "scripted"
    prompts: list = field(default_factory=list)
    grammars: list = field(default_factory=list)
    scored: list = field(default_factory=list)  # the sections answered by score, in order

    def complete(self, prompt, *, grammar=None, json_schema=None, max_tokens=256, stop=()):
        self.prompts.append(prompt)
        self.grammars.append(grammar)
        section = grammar.name.split("/", 1)[1]
        codes = self.script[section]
        n = sum(1 for g in self.grammars if g.name == grammar.name) - 1
        return Completion(text=codes[min(n, len(codes) - 1)])

    def score(self, prompt, options):
        """The scripted code among the options scores best; a script that is none of them (code
        the grammar would refuse, to test what the engine does with it) is not scored: the
        engine then asks ``complete``, which answers it."""
        from tripsmt.planner.llm.base import Scores
        from tripsmt.planner.llm.errors import ScoreUnsupported

        section = options and self._section_of(prompt)
        codes = self.script.get(section, []) if section else []
        n = self.scored.count(section)
        code = codes[min(n, len(codes) - 1)] if codes else None
        if code not in options:
            raise ScoreUnsupported("the script's code is not one of the options")
        self.scored.append(section)
        self.prompts.append(prompt)
        return Scores(options=list(options), logprobs=[0.0 if o == code else -10.0 for o in options])

    def _section_of(self, prompt):
        return next((name for name in self.script if f'## Section "{name}"' in prompt.text), None)

    def info(self):
        return ModelInfo(name="scripted", backend="scripted")


def block_without_meaning(args: dict):
    """The block domain's namespace without its ``meaning`` finisher (and without effects): the
    engine then compares the model's program with the reference by their answers."""
    from tripsmt.planner.domains.block import namespace

    names, finishers = namespace(args)
    return names, {"solve": finishers["solve"]}

"""Grammars for constrained decoding: builders, a GBNF parser and validator, and a matcher.

Callers build grammars from data instead of writing GBNF by hand::

    g = build("room-type", seq(lit("stays.room_type("), choice(['"entire room"', '"private room"']), lit(")\\n")))

Everything that leaves this module as a :class:`Grammar` has been parsed back and validated
(llama.cpp crashes on some invalid grammars), and :func:`compile_grammar` turns a grammar without
recursion into a byte-level automaton (:class:`Matcher`) that the fast constrained decoder walks
over the vocabulary, and that tests use to check that an output is exactly what a grammar admits.

The GBNF subset understood is llama.cpp's: rules ``name ::= alternatives`` (names of letters,
digits and ``-``), string literals with escapes (``\\n \\r \\t \\\\ \\" \\xHH \\uHHHH \\UHHHHHHHH``),
character classes (``[a-z]``, ``[^"\\\\]``), ``.`` (any character), groups, ``* + ?`` and
``{m} {m,} {m,n}``, ``#`` comments.
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

from tripsmt.planner.llm.base import Grammar
from tripsmt.planner.llm.errors import GrammarError

MAX_CODEPOINT = 0x10FFFF
#: automata larger than this are refused (a {1,5000} repetition of a long rule, say)
MAX_NFA_STATES = 200_000

# ============================================================================= expressions


class Expr:
    """A grammar expression; combine with :func:`seq` and :func:`choice`."""

    def gbnf(self) -> str:  # pragma: no cover - every subclass overrides
        raise NotImplementedError


ExprLike = Expr | str


@dataclass(frozen=True, eq=True)
class Lit(Expr):
    text: str

    def gbnf(self) -> str:
        return '"' + "".join(_escape_char(c, '"') for c in self.text) + '"'


@dataclass(frozen=True, eq=True)
class Chars(Expr):
    """A character class: inclusive code-point ranges, or their complement when ``negated``."""

    ranges: tuple[tuple[int, int], ...]
    negated: bool = False

    def gbnf(self) -> str:
        body = "".join(
            _escape_char(chr(lo), "]-^") if lo == hi else f"{_escape_char(chr(lo), ']-^')}-{_escape_char(chr(hi), ']-^')}"
            for lo, hi in self.ranges
        )
        return "[" + ("^" if self.negated else "") + body + "]"

    def codepoint_ranges(self) -> list[tuple[int, int]]:
        """The code points matched, as sorted disjoint ranges (surrogates excluded)."""
        merged = _merge(self.ranges)
        if self.negated:
            merged = _complement(merged)
        return _merge(_without_surrogates(merged))


@dataclass(frozen=True, eq=True)
class AnyChar(Expr):
    def gbnf(self) -> str:
        return "."


@dataclass(frozen=True, eq=True)
class Ref(Expr):
    name: str

    def gbnf(self) -> str:
        return self.name


@dataclass(frozen=True, eq=True)
class Seq(Expr):
    items: tuple[Expr, ...]

    def gbnf(self) -> str:
        if not self.items:
            return '""'
        return " ".join(_wrap(item, (Alt,)) for item in self.items)


@dataclass(frozen=True, eq=True)
class Alt(Expr):
    items: tuple[Expr, ...]

    def gbnf(self) -> str:
        return " | ".join(item.gbnf() for item in self.items)


@dataclass(frozen=True, eq=True)
class Rep(Expr):
    item: Expr
    min: int = 0
    max: int | None = None  # None: unbounded

    def gbnf(self) -> str:
        inner = _wrap(self.item, (Alt, Seq, Rep))
        if (self.min, self.max) == (0, None):
            return inner + "*"
        if (self.min, self.max) == (1, None):
            return inner + "+"
        if (self.min, self.max) == (0, 1):
            return inner + "?"
        if self.max is None:
            return f"{inner}{{{self.min},}}"
        if self.min == self.max:
            return f"{inner}{{{self.min}}}"
        return f"{inner}{{{self.min},{self.max}}}"


def _wrap(expr: Expr, needs_parens: tuple[type, ...]) -> str:
    text = expr.gbnf()
    if isinstance(expr, needs_parens) and not (isinstance(expr, Seq) and len(expr.items) == 1):
        return f"({text})"
    return text


_ESCAPES = {"\n": "\\n", "\r": "\\r", "\t": "\\t", "\\": "\\\\"}


def _escape_char(c: str, specials: str) -> str:
    if c in _ESCAPES:
        return _ESCAPES[c]
    code = ord(c)
    if c in specials:  # llama.cpp knows only \" \[ \] as escapes of punctuation
        return "\\" + c if c in '"[]' else f"\\x{code:02X}"
    if code < 0x20 or code == 0x7F:
        return f"\\x{code:02X}"
    if 0xD800 <= code <= 0xDFFF:
        raise GrammarError(f"a lone surrogate U+{code:04X} cannot appear in a grammar")
    return c


# ============================================================================= builders


def _expr(item: ExprLike) -> Expr:
    if isinstance(item, Expr):
        return item
    if isinstance(item, str):
        return Lit(item)
    raise GrammarError(f"not a grammar expression: {item!r}", hint="use lit(), choice(), seq(), … or a plain string")


def lit(text: str) -> Lit:
    """The exact text."""
    if not isinstance(text, str):
        raise GrammarError(f"lit() needs a string, got {type(text).__name__}")
    return Lit(text)


def seq(*items: ExprLike) -> Expr:
    """The items one after another (plain strings are literals)."""
    flat: list[Expr] = []
    for item in items:
        e = _expr(item)
        if isinstance(e, Seq):
            flat.extend(e.items)
        else:
            flat.append(e)
    # adjacent literals merge, which keeps the GBNF short and readable
    merged: list[Expr] = []
    for e in flat:
        if isinstance(e, Lit) and merged and isinstance(merged[-1], Lit):
            merged[-1] = Lit(merged[-1].text + e.text)
        else:
            merged.append(e)
    return merged[0] if len(merged) == 1 else Seq(tuple(merged))


def choice(options: Iterable[ExprLike]) -> Expr:
    """One of the options (plain strings are literals); duplicates are dropped, order kept."""
    items: list[Expr] = []
    for option in options:
        e = _expr(option)
        for part in e.items if isinstance(e, Alt) else (e,):
            if part not in items:
                items.append(part)
    if not items:
        raise GrammarError("choice() needs at least one option")
    return items[0] if len(items) == 1 else Alt(tuple(items))


def opt(item: ExprLike) -> Rep:
    """The item or nothing."""
    return Rep(_expr(item), 0, 1)


def rep(item: ExprLike, min: int = 0, max: int | None = None) -> Rep:
    """The item repeated ``min``..``max`` times (``max=None``: no upper bound)."""
    if not isinstance(min, int) or min < 0 or (max is not None and (not isinstance(max, int) or max < min)):
        raise GrammarError(f"bad repetition bounds {{{min},{max}}}: need 0 <= min <= max")
    return Rep(_expr(item), min, max)


def star(item: ExprLike) -> Rep:
    return rep(item, 0, None)


def chars(spec: str) -> Chars:
    """A character class from the inside of GBNF brackets: ``chars("a-z0-9_")``, ``chars('^"\\\\')``."""
    parser = _Parser("[" + spec + "]")
    result = parser.parse_class()
    if parser.pos != len(parser.text):
        raise GrammarError(f"bad character class [{spec}]")
    return result


def ref(name: str) -> Ref:
    """A reference to a rule given to :func:`build`."""
    _check_name(name)
    return Ref(name)


def digits(min: int = 1, max: int | None = None) -> Rep:
    """A run of ``min``..``max`` decimal digits."""
    return rep(Chars(((ord("0"), ord("9")),)), min, max)


def integer(negative: bool = True, max_digits: int = 15) -> Expr:
    """A decimal integer without leading zeros (``0``, ``42``, ``-7``)."""
    body = choice([lit("0"), seq(chars("1-9"), digits(0, max_digits - 1))])
    return seq(opt("-"), body) if negative else body


def number(negative: bool = True, max_digits: int = 15) -> Expr:
    """A decimal number: an integer with an optional fraction (no exponent)."""
    return seq(integer(negative, max_digits), opt(seq(".", digits(1, max_digits))))


def json_string(max_chars: int | None = None) -> Expr:
    """A JSON string literal (with escapes), optionally of at most ``max_chars`` characters."""
    plain = Chars(((ord('"'), ord('"')), (ord("\\"), ord("\\")), (0, 0x1F)), negated=True)
    escape = seq("\\", choice([chars('"\\\\/bfnrt'), seq("u", rep(chars("0-9a-fA-F"), 4, 4))]))
    return seq('"', rep(choice([plain, escape]), 0, max_chars), '"')


def build(name: str, root: ExprLike, rules: Mapping[str, ExprLike] | None = None) -> Grammar:
    """A validated :class:`Grammar` whose ``root`` is ``root``; ``rules`` name sub-expressions
    that ``ref(name)`` uses."""
    lines = [f"root ::= {_expr(root).gbnf()}"]
    for rule_name, expr in (rules or {}).items():
        _check_name(rule_name)
        if rule_name == "root":
            raise GrammarError("a rule may not be called 'root': pass it as build()'s root")
        lines.append(f"{rule_name} ::= {_expr(expr).gbnf()}")
    grammar = Grammar(name=name, gbnf="\n".join(lines) + "\n")
    validate(grammar)
    return grammar


def _check_name(name: str) -> None:
    if not isinstance(name, str) or not name or not all(c.isascii() and (c.isalnum() or c == "-") for c in name):
        raise GrammarError(
            f"bad rule name {name!r}", hint="GBNF rule names are ASCII letters, digits and '-' (no underscores)"
        )


# ============================================================================= JSON schema


def from_json_schema(schema: Mapping[str, Any], name: str = "json") -> Grammar:
    """A grammar for compact (single-line, no spaces) JSON matching ``schema``.

    The supported subset keeps the grammar regular (so the fast decoder handles it): ``type``
    (object, array, string, integer, number, boolean, null, or a list of them), ``properties``
    (all emitted, in the schema's order), ``enum``, ``const``, ``items`` with ``minItems`` /
    ``maxItems``, ``maxLength`` on strings, ``minimum >= 0`` on numbers, ``anyOf`` / ``oneOf``,
    and local ``$ref`` to ``$defs`` / ``definitions``. Anything else (``pattern``, recursion,
    ``additionalProperties`` without ``properties``) raises :class:`GrammarError`.
    """
    if not isinstance(schema, Mapping):
        raise GrammarError("a JSON schema must be an object")
    return build(name, _schema_expr(schema, schema, ()))


def _schema_expr(node: Mapping[str, Any], root: Mapping[str, Any], seen: tuple[str, ...]) -> Expr:
    if not isinstance(node, Mapping):
        raise GrammarError(f"bad JSON schema node {node!r}")
    if "$ref" in node:
        target = node["$ref"]
        if target in seen:
            raise GrammarError(f"recursive $ref {target}: not supported by the regular-grammar converter")
        return _schema_expr(_resolve_ref(target, root), root, seen + (target,))
    if "const" in node:
        return lit(_compact(node["const"]))
    if "enum" in node:
        values = node["enum"]
        if not isinstance(values, list) or not values:
            raise GrammarError("a JSON schema enum must be a non-empty list")
        return choice([lit(_compact(v)) for v in values])
    for key in ("anyOf", "oneOf"):
        if key in node:
            return choice([_schema_expr(sub, root, seen) for sub in node[key]])
    unsupported = {"pattern", "patternProperties", "allOf", "not", "if", "format"} & set(node)
    if unsupported:
        raise GrammarError(f"JSON schema keyword(s) not supported: {', '.join(sorted(unsupported))}")
    kind = node.get("type")
    if kind is None:
        if "properties" in node:
            kind = "object"
        elif "items" in node:
            kind = "array"
        else:
            raise GrammarError(f"JSON schema node without a type: {dict(node)!r}")
    if isinstance(kind, list):
        return choice([_schema_expr({**node, "type": k}, root, seen) for k in kind])
    nonneg = isinstance(node.get("minimum"), (int, float)) and node["minimum"] >= 0
    if kind == "string":
        return json_string(node.get("maxLength"))
    if kind == "integer":
        return integer(negative=not nonneg)
    if kind == "number":
        return number(negative=not nonneg)
    if kind == "boolean":
        return choice(["true", "false"])
    if kind == "null":
        return lit("null")
    if kind == "array":
        item = _schema_expr(node.get("items", {"type": "string"}), root, seen)
        lo, hi = int(node.get("minItems", 0)), node.get("maxItems")
        if hi is not None and int(hi) == 0:
            return lit("[]")
        more = rep(seq(",", item), max(lo - 1, 0), None if hi is None else int(hi) - 1)
        body = seq(item, more)
        return seq("[", body if lo >= 1 else opt(body), "]")
    if kind == "object":
        props = node.get("properties")
        if not isinstance(props, Mapping):
            raise GrammarError("a JSON schema object needs 'properties' (free-form objects are not supported)")
        parts: list[ExprLike] = ["{"]
        for i, (key, sub) in enumerate(props.items()):
            parts.append(("," if i else "") + json.dumps(key) + ":")
            parts.append(_schema_expr(sub, root, seen))
        parts.append("}")
        return seq(*parts)
    raise GrammarError(f"JSON schema type {kind!r} not supported")


def _resolve_ref(target: str, root: Mapping[str, Any]) -> Mapping[str, Any]:
    if not isinstance(target, str) or not target.startswith("#/"):
        raise GrammarError(f"only local $ref ('#/$defs/…') is supported, got {target!r}")
    node: Any = root
    for part in target[2:].split("/"):
        if not isinstance(node, Mapping) or part not in node:
            raise GrammarError(f"$ref {target} points nowhere")
        node = node[part]
    return node


def _compact(value: Any) -> str:
    return json.dumps(value, separators=(",", ":"), ensure_ascii=False)


# ============================================================================= parser


@dataclass
class ParsedGrammar:
    """A parsed, validated grammar: its rules and whether it is regular (no rule recursion)."""

    rules: dict[str, Expr]
    recursive: set[str]

    @property
    def regular(self) -> bool:
        return not self.recursive


class _Parser:
    def __init__(self, text: str):
        self.text = text
        self.pos = 0

    # -- helpers
    def error(self, message: str) -> GrammarError:
        line = self.text.count("\n", 0, self.pos) + 1
        col = self.pos - (self.text.rfind("\n", 0, self.pos) + 1) + 1
        return GrammarError(f"grammar syntax error at line {line}, column {col}: {message}")

    def peek(self, n: int = 1) -> str:
        return self.text[self.pos : self.pos + n]

    def space(self, newline_ok: bool) -> None:
        while self.pos < len(self.text):
            c = self.text[self.pos]
            if c in " \t" or (newline_ok and c in "\r\n"):
                self.pos += 1
            elif c == "#":
                while self.pos < len(self.text) and self.text[self.pos] not in "\r\n":
                    self.pos += 1
            else:
                break

    def name(self) -> str:
        start = self.pos
        while self.pos < len(self.text) and (self.text[self.pos].isascii() and (self.text[self.pos].isalnum() or self.text[self.pos] == "-")):
            self.pos += 1
        if self.pos == start:
            raise self.error("expected a rule name")
        return self.text[start : self.pos]

    def char(self, specials: str) -> int:
        """One (possibly escaped) character; returns its code point."""
        if self.pos >= len(self.text):
            raise self.error("unexpected end of grammar")
        c = self.text[self.pos]
        if c != "\\":
            self.pos += 1
            return ord(c)
        nxt = self.peek(2)[1:]
        simple = {"n": 10, "r": 13, "t": 9, "\\": 92, '"': 34, "[": 91, "]": 93}  # as llama.cpp
        if nxt in simple:
            self.pos += 2
            return simple[nxt]
        widths = {"x": 2, "u": 4, "U": 8}
        if nxt in widths:
            digits_ = self.text[self.pos + 2 : self.pos + 2 + widths[nxt]]
            if len(digits_) != widths[nxt] or any(d not in "0123456789abcdefABCDEF" for d in digits_):
                raise self.error(f"bad \\{nxt} escape")
            self.pos += 2 + widths[nxt]
            code = int(digits_, 16)
            if code > MAX_CODEPOINT or 0xD800 <= code <= 0xDFFF:
                raise self.error(f"escape \\{nxt}{digits_} is not a valid character")
            return code
        raise self.error(f"unknown escape \\{nxt}")

    # -- grammar
    def parse(self) -> dict[str, Expr]:
        rules: dict[str, Expr] = {}
        self.space(True)
        while self.pos < len(self.text):
            name = self.name()
            self.space(False)
            if self.peek(3) != "::=":
                raise self.error(f"expected '::=' after rule name {name!r}")
            self.pos += 3
            self.space(True)
            expr = self.alternatives(nested=False)
            if name in rules:
                raise self.error(f"rule {name!r} is defined twice")
            rules[name] = expr
            if self.pos < len(self.text) and self.text[self.pos] not in "\r\n":
                raise self.error(f"unexpected {self.text[self.pos]!r}")
            self.space(True)
        return rules

    def alternatives(self, nested: bool) -> Expr:
        options = [self.sequence(nested)]
        while self.peek() == "|":
            self.pos += 1
            self.space(True)
            options.append(self.sequence(nested))
        return options[0] if len(options) == 1 else Alt(tuple(options))

    def sequence(self, nested: bool) -> Expr:
        items: list[Expr] = []
        while self.pos < len(self.text):
            c = self.text[self.pos]
            if c == '"':
                self.pos += 1
                out = []
                while self.peek() != '"':
                    if self.pos >= len(self.text) or self.peek() in "\r\n":
                        raise self.error("unterminated string literal")
                    out.append(chr(self.char("")))
                self.pos += 1
                item: Expr = Lit("".join(out))
            elif c == "[":
                item = self.parse_class()
            elif c == ".":
                self.pos += 1
                item = AnyChar()
            elif c == "(":
                self.pos += 1
                self.space(True)
                item = self.alternatives(nested=True)
                self.space(True)
                if self.peek() != ")":
                    raise self.error("expected ')'")
                self.pos += 1
            elif c.isascii() and (c.isalnum() or c == "-"):
                save = self.pos
                name = self.name()
                probe = self.pos
                self.space(False)
                if self.peek(3) == "::=":  # the next rule begins: this sequence has ended
                    self.pos = save
                    raise self.error(f"rule {name!r} starts before the previous rule ended (missing newline?)")
                self.pos = probe
                item = Ref(name)
            else:
                break
            item = self.postfix(item)
            items.append(item)
            self.space(nested)
        if not items:
            return Seq(())
        return items[0] if len(items) == 1 else Seq(tuple(items))

    def postfix(self, item: Expr) -> Expr:
        while self.pos < len(self.text):
            c = self.text[self.pos]
            if c in "*+?":
                self.pos += 1
                item = Rep(item, *{"*": (0, None), "+": (1, None), "?": (0, 1)}[c])
            elif c == "{":
                self.pos += 1
                self.space(False)
                lo = self.integer()
                self.space(False)
                hi: int | None = lo
                if self.peek() == ",":
                    self.pos += 1
                    self.space(False)
                    hi = self.integer() if self.peek().isdigit() else None
                    self.space(False)
                if self.peek() != "}":
                    raise self.error("expected '}' closing a repetition")
                self.pos += 1
                if hi is not None and hi < lo:
                    raise self.error(f"repetition {{{lo},{hi}}} has max < min")
                item = Rep(item, lo, hi)
            else:
                break
        return item

    def integer(self) -> int:
        start = self.pos
        while self.peek().isdigit():
            self.pos += 1
        if start == self.pos:
            raise self.error("expected a number")
        return int(self.text[start : self.pos])

    def parse_class(self) -> Chars:
        assert self.text[self.pos] == "["
        self.pos += 1
        negated = self.peek() == "^"
        if negated:
            self.pos += 1
        ranges: list[tuple[int, int]] = []
        while self.peek() != "]":
            if self.pos >= len(self.text):
                raise self.error("unterminated character class")
            lo = self.char("]")
            hi = lo
            if self.peek() == "-" and self.peek(2) != "-]" and self.peek(2)[1:] != "]":
                self.pos += 1
                hi = self.char("]")
                if hi < lo:
                    raise self.error(f"character range {chr(lo)!r}-{chr(hi)!r} is reversed")
            ranges.append((lo, hi))
        self.pos += 1
        result = Chars(tuple(ranges), negated)
        if not result.codepoint_ranges():
            raise self.error("character class matches no character")
        return result


def parse(text: str) -> ParsedGrammar:
    """Parse and validate GBNF text; raises :class:`GrammarError` with the line and column."""
    if not isinstance(text, str) or not text.strip():
        raise GrammarError("empty grammar")
    rules = _Parser(text).parse()
    if "root" not in rules:
        raise GrammarError("grammar has no 'root' rule", hint="the start rule must be called root")
    for name, expr in rules.items():
        for used in _refs(expr):
            if used not in rules:
                raise GrammarError(f"rule {name!r} uses undefined rule {used!r}")
    nullable = _nullable_rules(rules)
    for name in rules:
        if _left_reaches(name, rules, nullable):
            raise GrammarError(f"rule {name!r} is left-recursive", hint="llama.cpp cannot run left-recursive grammars")
    return ParsedGrammar(rules, _recursive_rules(rules))


def validate(grammar: Grammar | str) -> ParsedGrammar:
    """Check a :class:`Grammar` (or GBNF text) before it reaches llama.cpp."""
    text = grammar.gbnf if isinstance(grammar, Grammar) else grammar
    try:
        return _parse_cached(text)
    except GrammarError as exc:
        name = grammar.name if isinstance(grammar, Grammar) else "grammar"
        raise GrammarError(f"{name}: {exc.message}", hint=exc.hint) from None


@lru_cache(maxsize=256)
def _parse_cached(text: str) -> ParsedGrammar:
    return parse(text)


def _children(expr: Expr) -> tuple[Expr, ...]:
    if isinstance(expr, (Seq, Alt)):
        return expr.items
    if isinstance(expr, Rep):
        return (expr.item,)
    return ()


def _refs(expr: Expr) -> set[str]:
    if isinstance(expr, Ref):
        return {expr.name}
    out: set[str] = set()
    for child in _children(expr):
        out |= _refs(child)
    return out


def _nullable(expr: Expr, nullable: set[str]) -> bool:
    if isinstance(expr, Lit):
        return expr.text == ""
    if isinstance(expr, (Chars, AnyChar)):
        return False
    if isinstance(expr, Ref):
        return expr.name in nullable
    if isinstance(expr, Seq):
        return all(_nullable(i, nullable) for i in expr.items)
    if isinstance(expr, Alt):
        return any(_nullable(i, nullable) for i in expr.items)
    assert isinstance(expr, Rep)
    return expr.min == 0 or _nullable(expr.item, nullable)


def _nullable_rules(rules: dict[str, Expr]) -> set[str]:
    nullable: set[str] = set()
    changed = True
    while changed:
        changed = False
        for name, expr in rules.items():
            if name not in nullable and _nullable(expr, nullable):
                nullable.add(name)
                changed = True
    return nullable


def _left_refs(expr: Expr, nullable: set[str]) -> set[str]:
    """Rules that can be expanded first, before any character is consumed."""
    if isinstance(expr, Ref):
        return {expr.name}
    if isinstance(expr, Seq):
        out: set[str] = set()
        for item in expr.items:
            out |= _left_refs(item, nullable)
            if not _nullable(item, nullable):
                break
        return out
    if isinstance(expr, Alt):
        return set().union(*(_left_refs(i, nullable) for i in expr.items))
    if isinstance(expr, Rep):
        return _left_refs(expr.item, nullable)
    return set()


def _left_reaches(start: str, rules: dict[str, Expr], nullable: set[str]) -> bool:
    todo, seen = list(_left_refs(rules[start], nullable)), set()
    while todo:
        name = todo.pop()
        if name == start:
            return True
        if name not in seen:
            seen.add(name)
            todo.extend(_left_refs(rules[name], nullable))
    return False


def _recursive_rules(rules: dict[str, Expr]) -> set[str]:
    graph = {name: _refs(expr) for name, expr in rules.items()}
    out = set()
    for start in rules:
        todo, seen = list(graph[start]), set()
        while todo:
            name = todo.pop()
            if name == start:
                out.add(start)
                break
            if name not in seen:
                seen.add(name)
                todo.extend(graph[name])
    return out


# ============================================================================= code points → UTF-8


def _merge(ranges: Iterable[tuple[int, int]]) -> list[tuple[int, int]]:
    out: list[tuple[int, int]] = []
    for lo, hi in sorted(ranges):
        if out and lo <= out[-1][1] + 1:
            out[-1] = (out[-1][0], max(out[-1][1], hi))
        else:
            out.append((lo, hi))
    return out


def _complement(ranges: list[tuple[int, int]]) -> list[tuple[int, int]]:
    out, nxt = [], 0
    for lo, hi in ranges:
        if lo > nxt:
            out.append((nxt, lo - 1))
        nxt = hi + 1
    if nxt <= MAX_CODEPOINT:
        out.append((nxt, MAX_CODEPOINT))
    return out


def _without_surrogates(ranges: list[tuple[int, int]]) -> list[tuple[int, int]]:
    out = []
    for lo, hi in ranges:
        if hi < 0xD800 or lo > 0xDFFF:
            out.append((lo, hi))
            continue
        if lo < 0xD800:
            out.append((lo, 0xD7FF))
        if hi > 0xDFFF:
            out.append((0xE000, hi))
    return out


def utf8_sequences(lo: int, hi: int) -> list[list[tuple[int, int]]]:
    """The code points ``lo..hi`` as a list of UTF-8 byte-range sequences (each a list of
    ``(first byte, last byte)`` per position), the way regex engines compile classes to bytes."""
    out: list[list[tuple[int, int]]] = []
    todo = [(lo, hi)]
    while todo:
        a, b = todo.pop()
        split = False
        for limit in (0x7F, 0x7FF, 0xFFFF):  # one encoded length per piece
            if a <= limit < b:
                todo.append((limit + 1, b))
                todo.append((a, limit))
                split = True
                break
        if split:
            continue
        if b <= 0x7F:
            out.append([(a, b)])
            continue
        n = len(chr(a).encode())
        for i in range(1, n):  # align so that every continuation byte spans its full range
            m = (1 << (6 * i)) - 1
            if a & ~m != b & ~m:
                if a & m:
                    todo.append(((a | m) + 1, b))
                    todo.append((a, a | m))
                    split = True
                    break
                if b & m != m:
                    todo.append((b & ~m, b))
                    todo.append((a, (b & ~m) - 1))
                    split = True
                    break
        if split:
            continue
        ea, eb = chr(a).encode(), chr(b).encode()
        out.append([(ea[i], eb[i]) for i in range(n)])
    out.sort()
    return out


# ============================================================================= automaton


class NotRegular(GrammarError):
    """The grammar recurses (or is too large) for the byte automaton; use llama.cpp's sampler."""


class _NFA:
    def __init__(self) -> None:
        self.eps: list[list[int]] = []
        self.edges: list[list[tuple[int, int, int]]] = []

    def new(self) -> int:
        if len(self.eps) >= MAX_NFA_STATES:
            raise NotRegular(f"grammar automaton exceeds {MAX_NFA_STATES} states")
        self.eps.append([])
        self.edges.append([])
        return len(self.eps) - 1

    def compile(self, expr: Expr, rules: dict[str, Expr], stack: tuple[str, ...]) -> tuple[int, int]:
        if isinstance(expr, Lit):
            start = cur = self.new()
            for byte in expr.text.encode():
                nxt = self.new()
                self.edges[cur].append((byte, byte, nxt))
                cur = nxt
            return start, cur
        if isinstance(expr, (Chars, AnyChar)):
            ranges = [(0, MAX_CODEPOINT)] if isinstance(expr, AnyChar) else expr.codepoint_ranges()
            ranges = _without_surrogates(ranges)
            start, end = self.new(), self.new()
            for lo, hi in ranges:
                for sequence in utf8_sequences(lo, hi):
                    cur = start
                    for i, (blo, bhi) in enumerate(sequence):
                        nxt = end if i == len(sequence) - 1 else self.new()
                        self.edges[cur].append((blo, bhi, nxt))
                        cur = nxt
            return start, end
        if isinstance(expr, Ref):
            if expr.name in stack:
                raise NotRegular(f"rule {expr.name!r} is recursive")
            return self.compile(rules[expr.name], rules, stack + (expr.name,))
        if isinstance(expr, Seq):
            start = cur = self.new()
            for item in expr.items:
                s, e = self.compile(item, rules, stack)
                self.eps[cur].append(s)
                cur = e
            return start, cur
        if isinstance(expr, Alt):
            start, end = self.new(), self.new()
            for item in expr.items:
                s, e = self.compile(item, rules, stack)
                self.eps[start].append(s)
                self.eps[e].append(end)
            return start, end
        assert isinstance(expr, Rep)
        start = cur = self.new()
        for _ in range(expr.min):
            s, e = self.compile(expr.item, rules, stack)
            self.eps[cur].append(s)
            cur = e
        end = self.new()
        if expr.max is None:
            s, e = self.compile(expr.item, rules, stack)
            self.eps[cur].extend((s, end))
            self.eps[e].extend((s, end))
        else:
            self.eps[cur].append(end)
            for _ in range(expr.max - expr.min):
                s, e = self.compile(expr.item, rules, stack)
                self.eps[cur].append(s)
                self.eps[e].append(end)
                cur = e
        return start, end


DEAD = -1


class Matcher:
    """A byte-level automaton of a grammar without recursion, determinised lazily.

    States are small ints (``DEAD`` = -1 is the dead state); ``step`` / ``walk`` advance over
    bytes, ``accepting`` says whether the text so far is a complete sentence, ``forced`` returns
    the bytes the grammar admits as the only continuation.
    """

    def __init__(self, grammar: Grammar):
        parsed = validate(grammar)
        if not parsed.regular:
            raise NotRegular(f"{grammar.name}: rules {sorted(parsed.recursive)} recurse")
        self.grammar = grammar
        nfa = _NFA()
        start, self._accept = nfa.compile(parsed.rules["root"], parsed.rules, ("root",))
        self._nfa = nfa
        self._ids: dict[frozenset[int], int] = {}
        self._sets: list[frozenset[int]] = []
        self._tables: list[list[int] | None] = []
        self._accepting: list[bool] = []
        self.start = self._intern(self._closure({start}))
        #: per-state cache the token layer fills (allowed token ids)
        self.token_cache: dict[int, Any] = {}

    def _closure(self, states: Iterable[int]) -> frozenset[int]:
        todo, seen = list(states), set(states)
        while todo:
            for nxt in self._nfa.eps[todo.pop()]:
                if nxt not in seen:
                    seen.add(nxt)
                    todo.append(nxt)
        return frozenset(seen)

    def _intern(self, states: frozenset[int]) -> int:
        if not states:
            return DEAD
        found = self._ids.get(states)
        if found is None:
            found = self._ids[states] = len(self._sets)
            self._sets.append(states)
            self._tables.append(None)
            self._accepting.append(self._accept in states)
        return found

    def table(self, state: int) -> list[int]:
        """The state's transitions: the next state for each of the 256 bytes."""
        table = self._tables[state]
        if table is None:
            targets: list[set[int] | None] = [None] * 256
            for nfa_state in self._sets[state]:
                for lo, hi, nxt in self._nfa.edges[nfa_state]:
                    for byte in range(lo, hi + 1):
                        bucket = targets[byte]
                        if bucket is None:
                            targets[byte] = {nxt}
                        else:
                            bucket.add(nxt)
            table = [DEAD if t is None else self._intern(self._closure(t)) for t in targets]
            self._tables[state] = table
        return table

    def step(self, state: int, byte: int) -> int:
        return DEAD if state == DEAD else self.table(state)[byte]

    def walk(self, state: int, data: bytes) -> int:
        for byte in data:
            if state == DEAD:
                return DEAD
            state = self.table(state)[byte]
        return state

    def accepting(self, state: int) -> bool:
        return state != DEAD and self._accepting[state]

    def byte_ranges(self, state: int) -> list[tuple[int, int]]:
        """The bytes with a live transition, as sorted ranges."""
        table = self.table(state)
        out: list[tuple[int, int]] = []
        for byte, nxt in enumerate(table):
            if nxt != DEAD:
                if out and out[-1][1] == byte - 1:
                    out[-1] = (out[-1][0], byte)
                else:
                    out.append((byte, byte))
        return out

    def is_final(self, state: int) -> bool:
        """Accepting with no way to continue: generation must stop here."""
        return self.accepting(state) and not self.byte_ranges(state)

    def forced(self, state: int, limit: int = 512) -> bytes:
        """The longest text the grammar admits as the only continuation from ``state`` (stops
        at an accepting state, at a choice, and at a whole UTF-8 character)."""
        out = bytearray()
        while len(out) < limit and not self.accepting(state):
            ranges = self.byte_ranges(state)
            if len(ranges) != 1 or ranges[0][0] != ranges[0][1]:
                break
            out.append(ranges[0][0])
            state = self.table(state)[ranges[0][0]]
        while out:  # never end inside a multi-byte character
            try:
                out.decode()
                break
            except UnicodeDecodeError:
                out.pop()
        return bytes(out)

    def matches(self, text: str | bytes) -> bool:
        """Whether the whole text is a sentence of the grammar."""
        data = text.encode() if isinstance(text, str) else text
        return self.accepting(self.walk(self.start, data))

    # -- the language ------------------------------------------------------------------------
    def _edges(self, state: int) -> list[tuple[int, int]]:
        """(byte, next state) of the state's live transitions."""
        return [(b, nxt) for b, nxt in enumerate(self.table(state)) if nxt != DEAD]

    def size(self) -> float:
        """How many sentences the grammar admits: an int, or ``math.inf`` (a loop: ``[0-9]+``,
        ``( ", " x )*``). Counted over the automaton's paths (one per sentence: it is
        deterministic), each state once."""
        counts: dict[int, float] = {}
        on_path: set[int] = set()

        def count(state: int) -> float:
            if state in counts:
                return counts[state]
            if state in on_path:
                return math.inf
            on_path.add(state)
            total: float = 1 if self.accepting(state) else 0
            for _, nxt in self._edges(state):
                total += count(nxt)
            on_path.discard(state)
            counts[state] = total
            return total

        return _deep(count, self.start)

    def sentences(self, limit: int) -> list[str] | None:
        """Every sentence, in byte order, when there are at most ``limit`` of them (else None)."""
        if self.size() > limit:
            return None
        out: list[str] = []

        def walk(state: int, prefix: bytes) -> None:
            if self.accepting(state):
                out.append(prefix.decode("utf-8"))
            for byte, nxt in self._edges(state):
                walk(nxt, prefix + bytes([byte]))

        _deep(walk, self.start, b"")
        return out


def _deep(fn, *args):
    """``fn(*args)`` with room for a recursion as deep as a long sentence."""
    import sys

    old = sys.getrecursionlimit()
    sys.setrecursionlimit(max(old, 20_000))
    try:
        return fn(*args)
    finally:
        sys.setrecursionlimit(old)


@lru_cache(maxsize=128)
def _compile_cached(gbnf: str, name: str) -> Matcher:
    return Matcher(Grammar(name=name, gbnf=gbnf))


def compile_grammar(grammar: Grammar) -> Matcher:
    """The (cached) :class:`Matcher` of a grammar; raises :class:`NotRegular` for recursive ones."""
    return _compile_cached(grammar.gbnf, grammar.name)


def matches(grammar: Grammar, text: str) -> bool:
    """Whether ``text`` is exactly a sentence of ``grammar`` (regular grammars only)."""
    return compile_grammar(grammar).matches(text)


def language_size(grammar: Grammar) -> float:
    """How many sentences ``grammar`` admits (``math.inf``: infinitely many, or a recursive
    grammar). 1 means the grammar *forces* its one sentence: a model under it decides nothing."""
    try:
        return compile_grammar(grammar).size()
    except NotRegular:
        return math.inf


def sentences(grammar: Grammar, limit: int) -> list[str] | None:
    """Every sentence of ``grammar`` when it has at most ``limit`` (else None)."""
    try:
        return compile_grammar(grammar).sentences(limit)
    except NotRegular:
        return None

"""A GBNF subset (literals, character classes, groups, |, *, +, ?, rule references without
recursion) translated into a Python regular expression, so tests can ask whether a grammar
admits a string. Raises ValueError on anything outside the subset (a malformed grammar)."""

from __future__ import annotations

import re

_TOKEN = re.compile(r'\s*(?:(?P<lit>"(?:[^"\\]|\\.)*")|(?P<cls>\[(?:[^\]\\]|\\.)*\])|(?P<op>[()|*+?])|(?P<name>[a-zA-Z][a-zA-Z0-9-]*))')
_ESC = {"n": "\n", "r": "\r", "t": "\t", '"': '"', "\\": "\\"}


def _unescape(body: str) -> str:
    out, i = [], 0
    while i < len(body):
        if body[i] == "\\":
            if i + 1 >= len(body) or body[i + 1] not in _ESC:
                raise ValueError(f"unknown escape in literal {body!r}")
            out.append(_ESC[body[i + 1]])
            i += 2
        else:
            out.append(body[i])
            i += 1
    return "".join(out)


def _tokens(expr: str) -> list[tuple[str, str]]:
    pos, out = 0, []
    while pos < len(expr):
        if expr[pos:].strip() == "":
            break
        m = _TOKEN.match(expr, pos)
        if not m or m.end() == pos:
            raise ValueError(f"cannot read the grammar at {expr[pos:pos + 20]!r}")
        kind = m.lastgroup
        out.append((kind, m.group(kind)))
        pos = m.end()
    return out


def to_regex(gbnf: str) -> re.Pattern:
    rules: dict[str, str] = {}
    for line in gbnf.splitlines():
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        name, sep, body = line.partition("::=")
        if not sep:
            raise ValueError(f"not a rule: {line!r}")
        rules[name.strip()] = body
    if "root" not in rules:
        raise ValueError("no root rule")

    def convert(name: str, seen: tuple) -> str:
        if name in seen:
            raise ValueError(f"recursive rule {name}")
        toks = _tokens(rules[name])
        pos = 0

        def alt() -> str:
            nonlocal pos
            parts = [seq()]
            while pos < len(toks) and toks[pos] == ("op", "|"):
                pos += 1
                parts.append(seq())
            return "(?:" + "|".join(parts) + ")"

        def seq() -> str:
            nonlocal pos
            out = ""
            while pos < len(toks) and toks[pos] not in (("op", "|"), ("op", ")")):
                kind, text = toks[pos]
                pos += 1
                if kind == "lit":
                    atom = "(?:" + re.escape(_unescape(text[1:-1])) + ")"
                elif kind == "cls":
                    atom = text
                elif kind == "name":
                    if text not in rules:
                        raise ValueError(f"undefined rule {text}")
                    atom = "(?:" + convert(text, (*seen, name)) + ")"
                elif text == "(":
                    atom = alt()
                    if pos >= len(toks) or toks[pos] != ("op", ")"):
                        raise ValueError("unbalanced parenthesis")
                    pos += 1
                else:
                    raise ValueError(f"unexpected {text!r}")
                while pos < len(toks) and toks[pos][0] == "op" and toks[pos][1] in "*+?":
                    atom += toks[pos][1]
                    pos += 1
                out += atom
            return out

        result = alt()
        if pos != len(toks):
            raise ValueError(f"trailing tokens in rule {name}")
        return result

    return re.compile(convert("root", ()), re.DOTALL)


def admits(gbnf: str, text: str) -> bool:
    return to_regex(gbnf).fullmatch(text) is not None

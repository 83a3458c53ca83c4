"""Small builders for the regular GBNF grammars of domain sections.

A section's grammar admits the calls, names and literals that section may use, in a fixed
layout. Builders compose into one ``root`` rule with no recursion (llama.cpp's GBNF; regular,
so a fast matcher can walk it):

>>> g = grammar("demo", seq(lit("x = f("), choice(['"a"', '"b"']), lit(")\\n")))
>>> print(g.gbnf)
root ::= "x = f(" ( "\\"a\\"" | "\\"b\\"" ) ")\\n"

(:mod:`tripsmt.planner.llm.grammar` is the project-wide builder being written on another
branch; these few functions cover what the domains need and can move onto it.)
"""

from __future__ import annotations

from collections.abc import Iterable

from tripsmt.planner.llm.base import Grammar

_ESCAPES = {'"': '\\"', "\\": "\\\\", "\n": "\\n", "\r": "\\r", "\t": "\\t"}


def lit(text: str) -> str:
    """A literal string."""
    if not text:
        raise ValueError("an empty literal is not a GBNF term")
    return '"' + "".join(_ESCAPES.get(c, c) for c in text) + '"'


def seq(*terms: str) -> str:
    return " ".join(terms)


def choice(options: Iterable[str], *, literal: bool = True) -> str:
    """One of ``options`` (literal strings unless ``literal=False``: then GBNF terms)."""
    opts = [lit(o) if literal else o for o in dict.fromkeys(options)]
    if not opts:
        raise ValueError("a choice needs at least one option")
    return opts[0] if len(opts) == 1 else "( " + " | ".join(opts) + " )"


def opt(term: str) -> str:
    return f"( {term} )?"


def star(term: str) -> str:
    return f"( {term} )*"


def sep_list(item: str, sep: str = ", ") -> str:
    """One or more ``item`` separated by ``sep``."""
    return seq(item, star(seq(lit(sep), item)))


#: a non-negative integer literal without leading zeros
NATURAL = '( "0" | [1-9] [0-9]* )'


def grammar(name: str, root: str) -> Grammar:
    return Grammar(name=name, gbnf=f"root ::= {root}")

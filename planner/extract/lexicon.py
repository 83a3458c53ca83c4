"""The extractor's phrase tables, kept as data in ``planner/extract/tables/*.toml``.

A new way people say something (a nickname, a relation word, a money word, a transport phrase)
is a line in a table there, with its test; the readers (``places``, ``people``, ``money``,
``wishes``, ``dates``) only say how a kind of phrase is read. :func:`table` loads one file once.
:func:`near_word` is the one fuzzy matcher for keywords (rapidfuzz): a misspelt relation word
("freind", "husbnd") is read as the word it is one slip away from.
"""

from __future__ import annotations

import re
import tomllib
from functools import cache
from importlib import resources
from typing import Any

from rapidfuzz import process
from rapidfuzz.distance import DamerauLevenshtein


@cache
def table(name: str) -> dict[str, Any]:
    """``tables/<name>.toml`` as a dict (cached)."""
    text = resources.files("tripsmt.planner.extract").joinpath("tables", f"{name}.toml").read_text(encoding="utf-8")
    return tomllib.loads(text)


def alternation(words, *, boundary: bool = True) -> str:
    """A regular expression matching any of ``words`` (longest first; spaces match any run of spaces)."""
    alts = "|".join(re.escape(w).replace(r"\ ", r"\s+") for w in sorted(set(words), key=len, reverse=True))
    return rf"\b(?:{alts})\b" if boundary else f"(?:{alts})"


def near_word(word: str, vocabulary, *, not_words=frozenset()) -> str | None:
    """The vocabulary word ``word`` is a slip of the keyboard away from ("freind" -> "friend"), or None.

    A slip is one edit (a letter left out, added, changed, or two swapped: Damerau-Levenshtein) in
    a word of five or six letters, two in a longer one; the first letter must agree, and a word
    that is itself an everyday word (``not_words``: "bother" is not "brother") is never read so.
    """
    if len(word) < 5 or not word.isalpha() or word in not_words:
        return None
    edits = 1 if len(word) <= 6 else 2
    pool = [w for w in vocabulary if w[:1] == word[:1] and abs(len(w) - len(word)) <= edits]
    if not pool:
        return None
    hit = process.extractOne(word, pool, scorer=DamerauLevenshtein.distance, score_cutoff=edits)
    return hit[0] if hit else None

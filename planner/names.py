"""Near-match hints for a name the data does not have: ``did you mean 'Denver'?``.

One rule everywhere (spec validation, ``db search``, the data tools): close spellings first
(:mod:`difflib`, ignoring case), then names that contain the word ("york" -> "New York").
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable

#: how alike two names must be to be offered (difflib's ratio)
CUTOFF = 0.6


def near_matches(word: str, known: Iterable[str], n: int = 3) -> list[str]:
    """Up to ``n`` names of ``known`` that ``word`` may have meant, best first, as ``known`` spells them."""
    word = str(word).strip()
    by_fold: dict[str, str] = {}
    for name in known:
        by_fold.setdefault(name.casefold(), name)
    folded = word.casefold()
    out = [by_fold[m] for m in difflib.get_close_matches(folded, list(by_fold), n=n, cutoff=CUTOFF)]
    if folded:
        for fold, name in by_fold.items():
            if len(out) >= n:
                break
            if folded in fold and name not in out:
                out.append(name)
    return out


def did_you_mean(word: str, known: Iterable[str], n: int = 3) -> str | None:
    """``"did you mean 'A' or 'B'?"``, or None when nothing is close."""
    hits = near_matches(word, known, n)
    return ("did you mean " + " or ".join(repr(h) for h in hits) + "?") if hits else None


def same_ignoring_case(word: str, known: Iterable[str]) -> str | None:
    """``word`` as ``known`` spells it when exactly one name equals it ignoring case."""
    known = list(dict.fromkeys(known))
    if word in known:
        return word
    hits = [k for k in known if k.casefold() == word.strip().casefold()]
    return hits[0] if len(hits) == 1 else None

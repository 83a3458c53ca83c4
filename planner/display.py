"""Text that came from generated code (its source, its output, its errors), made safe to print,
and the sandbox's walls said in one line.

Rich passes escape sequences through (``\\x1b[2J`` clears the screen, ``\\x1b]0;…`` retitles the
window) and bidirectional controls reorder what a reader sees (``\\u202e``), so nothing the
model wrote reaches a terminal as is, whatever the grammar admitted: :func:`visible` shows every
such character as its escape, and :func:`markup_safe` also escapes rich markup for strings that
are printed as markup.
"""

from __future__ import annotations

import unicodedata

from rich.markup import escape

#: what is kept as it is: line breaks and tabs
_KEPT = {"\n", "\t"}


def _unsafe(ch: str) -> bool:
    if ch in _KEPT:
        return False
    # Cc: C0 and C1 controls, DEL; Cf: format characters (bidi overrides, zero-width ones);
    # Zl / Zp: line and paragraph separators; Cs / Co / Cn: surrogates, private use, unassigned
    return unicodedata.category(ch) in ("Cc", "Cf", "Zl", "Zp", "Cs", "Co", "Cn")


def _escaped(ch: str) -> str:
    code = ord(ch)
    return f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}" if code < 0x10000 else f"\\U{code:08x}"


def visible(text: str) -> str:
    """``text`` with every control, format and unassigned character shown as its escape.

    >>> visible("a\\x1b[2Jb\\u202ec\\n")
    'a\\\\x1b[2Jb\\\\u202ec\\n'
    """
    return "".join(_escaped(ch) if _unsafe(ch) else ch for ch in text)


def markup_safe(text: str) -> str:
    """:func:`visible`, with rich markup escaped too (for text printed inside a markup string)."""
    return escape(visible(text))

def walls_summary(state: dict[str, dict]) -> str:
    """One line for people: which walls stood for a run, and why any did not."""
    if not state:
        return "sandbox walls: unknown (no sandbox process ran)"
    up = [name.replace("_", " ") for name, wall in state.items() if wall.get("stands")]
    out = [name.replace("_", " ") + f" ({wall.get('reason')})" for name, wall in state.items()
           if not wall.get("stands")]
    text = "sandbox walls: " + (", ".join(up) + " stood" if up else "none stood")
    return text + ("; not standing: " + "; ".join(out) if out else "")

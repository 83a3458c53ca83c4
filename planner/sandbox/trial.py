"""One program run exactly as a model-written section is run, and what became of it.

:func:`trial` is what ``tripsmt sandbox run`` does: a fresh session of the domain's factory (the
same injected names), the default :class:`~tripsmt.planner.sandbox.session.SandboxLimits` the
engine uses, the same static check, guard and walls; the program runs as one section. The answer
is a :class:`Trial`: ``ok`` (it ran to its end), ``refused`` (the static check stopped it: nothing
ran), ``failed`` (it raised; the line says where) or ``killed`` (a limit or a fault ended the
child), with a one-line ``reason``. The session is closed either way: no process, no folder left.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

from tripsmt.planner.sandbox.policy import CodeRejected
from tripsmt.planner.sandbox.session import SandboxError, SandboxLimits, SandboxSession

OK, REFUSED, FAILED, KILLED = "ok", "refused", "failed", "killed"


@dataclass
class Trial:
    status: str  # OK | REFUSED | FAILED | KILLED
    reason: str | None  # one line; None when it ran to its end
    line: int | None = None  # the program's line where it was refused or failed, when known
    stdout: str = ""  # what it printed (capped at the limit; the JSON escapes control characters)
    dropped_chars: int = 0
    seconds: float = 0.0
    defined: tuple[str, ...] = ()  # the names it bound
    walls: dict[str, Any] = field(default_factory=dict)  # the walls that stood around its child
    limits: dict[str, Any] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        out = asdict(self)
        out["defined"] = list(self.defined)
        out["seconds"] = round(self.seconds, 4)
        return out

    def __rich__(self):
        from rich.console import Group
        from rich.text import Text
        from tripsmt.planner.display import visible
        from tripsmt.planner.display import walls_summary

        colour = {OK: "green", REFUSED: "yellow"}.get(self.status, "red")
        head = Text(self.status, style=f"bold {colour}")
        if self.reason:
            head.append(f": {visible(self.reason)}", style="")
        parts: list = [head]
        if self.stdout:
            parts += [Text("output:", style="bold"), Text(visible(self.stdout.rstrip("\n")))]
            if self.dropped_chars:
                parts.append(Text(f"… {self.dropped_chars:,} more characters dropped (the output limit)", style="dim"))
        if self.defined:
            parts.append(Text("defined: " + visible(", ".join(self.defined)), style="dim"))
        parts.append(Text(walls_summary(self.walls), style="dim"))
        return Group(*parts)


def trial(factory: str, args: dict[str, Any], source: str, *, label: str = "program",
          limits: SandboxLimits | None = None) -> Trial:
    """Run ``source`` once in a fresh session of ``factory`` (see the module docstring).

    A factory that cannot start is not the program's doing: its :class:`SandboxError` is raised.
    """
    limits = limits or SandboxLimits()
    with SandboxSession(factory, args, limits=limits) as box:
        seen = {"walls": box.walls, "limits": box.applied_limits}
        try:
            r = box.run(source, label=label)
        except CodeRejected as exc:
            where = f" at line {exc.line}" if exc.line else ""
            return Trial(REFUSED, f"{exc.reason}{where}", line=exc.line, **seen)
        except SandboxError as exc:
            return Trial(KILLED, exc.message, **seen)
    if not r.ok:
        return Trial(FAILED, r.error, line=r.line, stdout=r.stdout, dropped_chars=r.dropped_chars, seconds=r.seconds,
                     **seen)
    return Trial(OK, None, stdout=r.stdout, dropped_chars=r.dropped_chars, seconds=r.seconds, defined=r.defined, **seen)

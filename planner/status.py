"""A status line (a spinner and a text) that is redrawn only from the thread that uses it.

Rich's ``console.status`` redraws from a thread of its own, several times a second. A thread that
allocates can run Python's garbage collector, and a z3 object's ``__del__`` collected there
(``Z3_*_dec_ref``) races the main thread's Z3 call on the same context: a segfault, seen in a
CI run of ``bench repair``. Every status line in tripsmt is this one instead: it is drawn when
it starts and each time its text changes, and by no other thread (the spinner turns a step at
each change).
"""

from __future__ import annotations

from rich.console import Console
from rich.live import Live
from rich.spinner import Spinner


class Status:
    """``with Status(console, "solving…") as status: … status.update("still solving")``."""

    def __init__(self, console: Console, text: str = "", spinner: str = "dots"):
        self._spinner = Spinner(spinner, text=text)
        self._live = Live(self._spinner, console=console, auto_refresh=False, transient=True)

    def start(self) -> None:
        self._live.start()
        self._live.refresh()

    def stop(self) -> None:
        self._live.stop()

    def update(self, text: str) -> None:
        self._spinner.update(text=text)
        self._live.refresh()

    def __enter__(self) -> Status:
        self.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()

"""Run tasks in worker processes that can be stopped at any moment, leaving none behind.

:func:`run_tasks` hands one task at a time to each of ``jobs`` worker processes over a pipe, so
it always knows which task a worker holds: a worker that dies (a crash in native code, the
kernel's OOM killer) costs its own task, reported through ``on_crash``, and is replaced. When
``should_stop()`` turns true (a signal arrived) the running workers are terminated at once and
joined, and the results so far are returned.

:func:`stop_on_signals` turns SIGINT and SIGTERM into that ``should_stop`` flag while a run
lasts. Workers ignore SIGINT themselves (Ctrl-C in a terminal reaches the whole process group;
the parent decides), and Z3 must be told not to catch it either (see ``init`` of the bench).
"""

from __future__ import annotations

import multiprocessing as mp
import signal
import threading
from collections import deque
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from multiprocessing.connection import wait
from typing import Any

#: seconds between two looks at the stop flag while waiting for results
POLL_SECONDS = 0.1
#: seconds a terminated worker gets before it is killed
GRACE_SECONDS = 3.0


@dataclass
class Stop:
    """Set by :func:`stop_on_signals` when a signal asks the run to stop."""

    signal: str | None = None

    def __call__(self) -> bool:
        return self.signal is not None


@contextmanager
def stop_on_signals(signals: tuple[int, ...] = (signal.SIGINT, signal.SIGTERM)) -> Iterator[Stop]:
    """A :class:`Stop` flag that SIGINT / SIGTERM set (instead of killing the process) within
    the block; outside the main thread no handler can be installed and the flag stays unset."""
    stop = Stop()
    if threading.current_thread() is not threading.main_thread():
        yield stop
        return

    def handler(signum, frame) -> None:
        stop.signal = signal.Signals(signum).name

    previous = {s: signal.signal(s, handler) for s in signals}
    try:
        yield stop
    finally:
        for s, h in previous.items():
            signal.signal(s, h)


def _context():
    # fork: the workers start at once with the parent's modules loaded (and, in tests, its patches)
    methods = mp.get_all_start_methods()
    return mp.get_context("fork" if "fork" in methods else methods[0])


def _serve(conn, fn: Callable[[Any], Any], init: Callable[[], None] | None) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    if init is not None:
        init()
    while True:
        try:
            message = conn.recv()
        except (EOFError, OSError):
            return
        if message is None:
            return
        i, task = message
        conn.send((i, fn(task)))


class _Worker:
    def __init__(self, ctx, fn, init) -> None:
        self.conn, child = ctx.Pipe()
        self.proc = ctx.Process(target=_serve, args=(child, fn, init), daemon=True)
        self.proc.start()
        child.close()
        self.task: int | None = None

    def give(self, i: int, task: Any) -> None:
        self.task = i
        self.conn.send((i, task))

    def close(self, now: bool) -> None:
        if self.proc.is_alive():
            if now or self.task is not None:
                self.proc.terminate()
            else:
                try:
                    self.conn.send(None)
                except OSError:
                    self.proc.terminate()
        self.proc.join(GRACE_SECONDS)
        if self.proc.is_alive():
            self.proc.kill()
            self.proc.join()
        self.conn.close()


def run_tasks(
    fn: Callable[[Any], Any],
    tasks: list[Any],
    *,
    jobs: int = 1,
    on_result: Callable[[int, Any], None] | None = None,
    on_crash: Callable[[Any, int | None], Any] | None = None,
    should_stop: Callable[[], bool] = lambda: False,
    init: Callable[[], None] | None = None,
) -> dict[int, Any]:
    """``{i: fn(tasks[i])}`` for the tasks done, computed in ``jobs`` worker processes.

    ``fn`` must not raise (catch inside it). ``on_result(i, result)`` is called as each result
    arrives. A worker that dies while on task ``i`` makes ``on_crash(tasks[i], exitcode)`` its
    result (without ``on_crash`` the task is left out). The run returns early, with what was
    done, when ``should_stop()`` is true; no worker process outlives the call.
    """
    ctx = _context()
    pending = deque(enumerate(tasks))
    results: dict[int, Any] = {}
    workers: list[_Worker] = []
    stopped = False
    try:
        for _ in range(min(max(1, jobs), len(tasks))):
            w = _Worker(ctx, fn, init)
            workers.append(w)
            w.give(*pending.popleft())
        while any(w.task is not None for w in workers):
            if should_stop():
                stopped = True
                break
            busy = [w for w in workers if w.task is not None]
            ready = wait([w.conn for w in busy] + [w.proc.sentinel for w in busy], timeout=POLL_SECONDS)
            for w in busy:
                if w.conn in ready or w.conn.poll():
                    try:
                        i, result = w.conn.recv()
                    except Exception:  # EOF, or half a message from a worker that died sending it
                        i, result = None, None
                    if i is not None:
                        w.task = None
                        results[i] = result
                        if on_result:
                            on_result(i, result)
                        if pending and not should_stop():
                            w.give(*pending.popleft())
                        continue
                if w.proc.sentinel in ready or not w.proc.is_alive():
                    w.proc.join(GRACE_SECONDS)
                    i, w.task = w.task, None
                    if i is not None and on_crash is not None:
                        results[i] = on_crash(tasks[i], w.proc.exitcode)
                        if on_result:
                            on_result(i, results[i])
                    w.close(now=True)
                    workers.remove(w)
                    if pending and not should_stop():
                        fresh = _Worker(ctx, fn, init)
                        workers.append(fresh)
                        fresh.give(*pending.popleft())
    finally:
        for w in workers:
            w.close(now=stopped or w.task is not None)
    return results

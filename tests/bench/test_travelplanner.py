"""tripsmt.planner.bench.travelplanner: what the worker processes are set up to do."""

from __future__ import annotations

import os
import signal
import threading
import time

import z3

from tripsmt.planner.bench.travelplanner import _init_worker
from tripsmt.planner.bench.workers import run_tasks


def hard_check(seconds: float) -> str:
    """A pigeonhole problem Z3 cannot finish in ``seconds``; returns Z3's reason for giving up."""
    n = 12
    x = [[z3.Bool(f"x{i}_{j}") for j in range(n - 1)] for i in range(n)]
    s = z3.Solver()
    for row in x:
        s.add(z3.Or(row))
    for j in range(n - 1):
        for a in range(n):
            for b in range(a + 1, n):
                s.add(z3.Or(z3.Not(x[a][j]), z3.Not(x[b][j])))
    s.set("timeout", int(seconds * 1000))
    return str(s.check()) + ": " + s.reason_unknown()


def _sigint_the_workers_after(delay: float) -> None:
    def send() -> None:
        time.sleep(delay)
        me = os.getpid()
        for stat in os.listdir("/proc"):
            if stat.isdigit():
                try:
                    ppid = int(open(f"/proc/{stat}/stat").read().rsplit(")", 1)[1].split()[1])
                except OSError:
                    continue
                if ppid == me:
                    os.kill(int(stat), signal.SIGINT)

    threading.Thread(target=send, daemon=True).start()


def test_workers_leave_ctrl_c_to_the_parent():
    """Ctrl-C reaches the workers too (the terminal signals the whole process group); Z3 must not
    take it as a reason to give up, or the bench would count an interrupted query as a timeout."""
    _sigint_the_workers_after(1.0)
    results = run_tasks(hard_check, [3.0], jobs=1, init=_init_worker)
    assert results == {0: "unknown: timeout"}

"""tripsmt.planner.bench.workers: results, crashes, stopping, and no process left behind."""

from __future__ import annotations

import multiprocessing
import os
import signal
import time

from tripsmt.planner.bench.workers import run_tasks, stop_on_signals


def square(x: int) -> int:
    return x * x


def dies_on_three(x: int) -> int:
    if x == 3:
        os._exit(9)  # a crash in native code, as far as the parent can tell
    return x


def slow(x: float) -> float:
    time.sleep(x)
    return x


def test_every_result_arrives(tmp_path):
    seen = []
    results = run_tasks(square, list(range(10)), jobs=3, on_result=lambda i, r: seen.append(i))
    assert results == {i: i * i for i in range(10)} and sorted(seen) == list(range(10))
    assert not multiprocessing.active_children()


def test_a_dead_worker_costs_only_its_task():
    results = run_tasks(dies_on_three, [1, 2, 3, 4, 5], jobs=1, on_crash=lambda task, code: ("crashed", task, code))
    assert results[2] == ("crashed", 3, 9)
    assert {i: r for i, r in results.items() if i != 2} == {0: 1, 1: 2, 3: 4, 4: 5}
    assert not multiprocessing.active_children()


def test_stop_returns_what_was_done_and_kills_the_workers():
    done = []
    results = run_tasks(slow, [0.01, 0.01, 30, 30, 30], jobs=2, on_result=lambda i, r: done.append(i),
                        should_stop=lambda: len(done) >= 2)
    assert results == {0: 0.01, 1: 0.01}
    assert not multiprocessing.active_children()


def test_signals_set_the_stop_flag_and_are_restored():
    before = signal.getsignal(signal.SIGINT)
    start = time.monotonic()
    with stop_on_signals() as stop:
        assert not stop()
        seen = []

        def arrived(i, r):
            seen.append(i)
            if len(seen) == 1:
                os.kill(os.getpid(), signal.SIGINT)

        results = run_tasks(slow, [0.01, 20, 20, 20], jobs=1, on_result=arrived, should_stop=stop)
    assert stop() and stop.signal == "SIGINT"
    assert results == {0: 0.01} and time.monotonic() - start < 15
    assert signal.getsignal(signal.SIGINT) is before
    assert not multiprocessing.active_children()

"""Ctrl-C while a model loads is honoured (llama.cpp's load-progress callback stops the load).

Before, the interrupt was raised inside one of the ctypes callbacks llama.cpp calls while it
loads (its log lines), ctypes swallowed it, and the plan ran on to the end with exit 0.
"""

from __future__ import annotations

import ctypes
import os
import signal
import threading
import time
from types import SimpleNamespace

import pytest
from tripsmt.planner.llm.llama_cpp import _abortable_load


def _fake_lib(calls: list):
    """A stand-in for llama-cpp-python's ctypes module: a Llama() that is interrupted half-way and
    then asks its progress callback whether to go on, as llama.cpp does per tensor."""
    lib = SimpleNamespace(llama_progress_callback=ctypes.CFUNCTYPE(ctypes.c_bool, ctypes.c_float, ctypes.c_void_p),
                          llama_model_default_params=lambda: SimpleNamespace(progress_callback=None))

    def load():
        params = lib.llama_model_default_params()
        os.kill(os.getpid(), signal.SIGINT)  # Ctrl-C, in the middle of the load
        for step in range(10):
            go_on = params.progress_callback(step / 10, None)
            calls.append(go_on)
            if not go_on:
                raise ValueError("Failed to load model from file")  # what llama-cpp-python raises
        return "loaded"

    return lib, load


def test_ctrl_c_during_the_load_stops_it_and_is_raised():
    calls: list = []
    lib, load = _fake_lib(calls)
    before = signal.getsignal(signal.SIGINT)
    with pytest.raises(KeyboardInterrupt):
        with _abortable_load(lib):
            load()
    assert calls == [False]  # the first progress call after Ctrl-C said stop
    assert signal.getsignal(signal.SIGINT) is before  # the handler is put back
    assert lib.llama_model_default_params().progress_callback is None  # and the library's defaults


def test_a_load_without_ctrl_c_is_untouched():
    lib = SimpleNamespace(llama_progress_callback=ctypes.CFUNCTYPE(ctypes.c_bool, ctypes.c_float, ctypes.c_void_p),
                          llama_model_default_params=lambda: SimpleNamespace(progress_callback=None))
    with _abortable_load(lib):
        params = lib.llama_model_default_params()
        assert params.progress_callback(0.5, None) is True
    with pytest.raises(ValueError):  # a real load failure stays what it was
        with _abortable_load(lib):
            raise ValueError("Failed to load model from file")


@pytest.mark.model
def test_ctrl_c_while_the_bundled_model_loads():
    pytest.importorskip("llama_cpp")
    from tripsmt.planner.llm.errors import ModelNotFound
    from tripsmt.planner.llm.llama_cpp import _Engine
    from tripsmt.planner.llm.models import resolve_model

    try:
        model = resolve_model(None)
    except ModelNotFound as exc:
        pytest.skip(f"no model: {exc}")
    options = dict(n_ctx=4096, n_batch=512, threads=1, threads_batch=1, seed=0, progress=None, prefix_cache=False)
    start = time.perf_counter()
    _Engine(model, **options).llm.close()
    whole = time.perf_counter() - start
    timer = threading.Timer(0.25 * whole, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        _Engine(model, **options)
    timer.join()
    stopped = time.perf_counter() - start
    print(f"a whole load {whole:.2f} s; interrupted after {0.25 * whole:.2f} s, stopped at {stopped:.2f} s")

"""``tripsmt plan --backend openai-local`` against a real OpenAI-API server: llama-cpp-python's
own (``python -m llama_cpp.server``, its ``server`` extra: a test dependency that ``make
test-model`` installs) on loopback with the bundled model. It serves ``/v1/models`` and
``/v1/completions`` and takes a ``grammar``; tripsmt used to refuse it ("neither llama-server nor
Ollama", exit 5)."""

from __future__ import annotations

import json
import socket
import subprocess
import sys
import time
import urllib.request

import pytest
from typer.testing import CliRunner

from tests.conftest import need_model, need_module

pytestmark = pytest.mark.model

REQUEST = ("We are 2 people going from Chicago to Denver for 3 days starting March 10, 2022. No flights please, "
           "budget 2000 dollars, and we want Italian food.")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def server_url(tmp_path_factory):
    need_model()
    need_module("uvicorn", "llama-cpp-python's server extra: make test-model installs it")
    need_module("fastapi", "llama-cpp-python's server extra: make test-model installs it")
    from tripsmt.planner.llm.models import resolve_model

    port = _free_port()
    url = f"http://127.0.0.1:{port}"
    log = tmp_path_factory.mktemp("server") / "server.log"
    proc = subprocess.Popen([sys.executable, "-m", "llama_cpp.server", "--model", str(resolve_model(None).path),
                             "--host", "127.0.0.1", "--port", str(port), "--n_ctx", "4096"],
                            stdout=log.open("w"), stderr=subprocess.STDOUT)
    try:
        deadline = time.monotonic() + 180
        while True:
            try:
                with urllib.request.urlopen(f"{url}/v1/models", timeout=5) as resp:
                    if resp.status == 200:
                        break
            except OSError:
                pass
            if proc.poll() is not None or time.monotonic() > deadline:
                pytest.fail(f"llama_cpp.server did not start (exit {proc.poll()}): {log.read_text()[-2000:]}")
            time.sleep(0.5)
        yield url
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


def test_plan_over_v1_completions_gives_a_verified_plan(server_url):
    from tripsmt.cli.app import app

    res = CliRunner().invoke(app, ["plan", REQUEST, "--backend", "openai-local", "--url", server_url, "--yes",
                                   "--json", "--rules", "travelplanner"])  # no flights: a plan only under these rules
    assert res.exit_code == 0, res.output
    out = json.loads(res.stdout)
    assert out["verified"] and out["status"] == "verified" and out["backend"] == "openai-local"
    # the server's model wrote the sections it had a choice in, under their grammars (an answer
    # outside a grammar would have been an error), and the forced ones needed no model
    assert out["chosen"] >= 1 and out["forced"] >= 1 and out["chosen"] + out["forced"] + out["not_asked"] == 9
    chosen = [s for s in out["sections"] if s["decision"] == "chosen"]
    assert any(s["source"] == "model" for s in chosen), chosen
    code = {s["name"]: s["code"] for s in out["sections"]}
    assert 'plan.forbid("flight")' in code["transportation methods"]
    assert 'meals.require_cuisine("Italian")' in code["restaurants"]


def test_model_info_names_the_dialect_and_what_it_takes(server_url):
    from tripsmt.cli.app import app

    res = CliRunner().invoke(app, ["model", "info", "--backend", "openai-local", "--url", server_url, "--json"])
    assert res.exit_code == 0, res.output
    info = json.loads(res.stdout)
    assert info["extra"]["dialect"] == "openai" and info["name"].endswith(".gguf")

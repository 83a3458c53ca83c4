"""The openai-local backend against a fake server (http.server on 127.0.0.1) speaking the
llama-server, the Ollama and the OpenAI /v1/completions dialect (the real llama-cpp-python server
is tested in tests/llm/test_openai_server.py, by make test-model)."""

from __future__ import annotations

import json
import math
import threading
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import ClassVar

import pytest
from tripsmt.planner.llm.base import Prompt
from tripsmt.planner.llm.errors import BackendUnavailable, ScoreUnsupported
from tripsmt.planner.llm.grammar import build, choice
from tripsmt.planner.llm.openai_local import OpenAILocalBackend, is_loopback
from tripsmt.planner.llm.registry import open_backend

CUISINE = build("cuisine", choice(["Chinese", "Italian"]))
# the fake model: token = one character (id = code point); it prefers continuing "Italian"
PREFERRED = "Italian"


def fake_logprobs(context: str) -> list[tuple[int, float]]:
    """Top candidates after ``context``: the next letter of 'Italian' (or of 'Chinese' once
    that has started) is likely, a few others less so."""
    tail = context.split(":")[-1].lstrip()
    word = "Chinese" if tail.startswith("C") else PREFERRED
    nxt = word[len(tail)] if len(tail) < len(word) and word.startswith(tail) else "."
    cands = [(ord(nxt), math.log(0.7)), (ord("C"), math.log(0.2)), (ord("x"), math.log(0.05))]
    return [c for i, c in enumerate(cands) if c[0] not in [d[0] for d in cands[:i]]]


class Handler(BaseHTTPRequestHandler):
    dialect = "llama-server"
    honour_grammar = True
    give_logprobs = True
    seen: ClassVar[list[dict]] = []

    def log_message(self, *args):  # keep test output quiet
        pass

    def _send(self, code: int, obj) -> None:
        raw = json.dumps(obj).encode()
        self.send_response(code)
        self.send_header("Content-Type", "application/json")
        self.send_header("Content-Length", str(len(raw)))
        self.end_headers()
        self.wfile.write(raw)

    def do_GET(self):
        if self.dialect == "llama-server" and self.path == "/props":
            return self._send(200, {"model_path": "/models/fake-7b.gguf", "default_generation_settings": {"n_ctx": 8192},
                                    "chat_template": ""})
        if self.dialect == "ollama" and self.path == "/api/version":
            return self._send(200, {"version": "0.9.0"})
        if self.dialect == "openai" and self.path == "/v1/models":
            return self._send(200, {"object": "list", "data": [{"id": "/models/fake-7b.gguf", "object": "model"}]})
        self._send(404, {"error": "not found"})

    def do_POST(self):
        body = json.loads(self.rfile.read(int(self.headers["Content-Length"])))
        self.seen.append({"path": self.path, **body})
        if self.dialect == "llama-server":
            if self.path == "/tokenize":
                return self._send(200, {"tokens": [ord(c) for c in body["content"]]})
            if self.path == "/completion":
                prompt = body["prompt"]
                text = "".join(chr(t) for t in prompt) if isinstance(prompt, list) else prompt
                if body.get("n_probs"):
                    top = [{"id": i, "token": chr(i), "logprob": lp} for i, lp in fake_logprobs(text)]
                    return self._send(200, {"content": chr(top[0]["id"]), "completion_probabilities": [
                        {"id": top[0]["id"], "logprob": top[0]["logprob"], "top_logprobs": top}]})
                content = "Italian" if (body.get("grammar") and self.honour_grammar) else "I think Italian food"
                if "json_schema" in body:
                    content = '{"cuisine": "Italian"}'
                return self._send(200, {"content": content, "tokens_predicted": 3, "tokens_evaluated": len(text),
                                        "tokens_cached": 0, "stop_type": "eos"})
        if self.dialect == "openai" and self.path == "/v1/completions":
            if body.get("logprobs") and self.give_logprobs:
                # tokens of the fake model's own choosing: whole words after the colon, else letters
                top = {" Italian": math.log(0.6), " Chinese": math.log(0.3), " It": math.log(0.05)} \
                    if body["prompt"].endswith(":") else {"x": math.log(0.5), ".": math.log(0.4)}
                return self._send(200, {"choices": [{"text": next(iter(top)), "finish_reason": "length",
                                                     "logprobs": {"top_logprobs": [top]}}]})
            if body.get("logprobs"):
                return self._send(200, {"choices": [{"text": "x", "finish_reason": "length", "logprobs": None}]})
            text = "Italian" if (body.get("grammar") and self.honour_grammar) else "I think Italian food"
            return self._send(200, {"choices": [{"text": text, "finish_reason": "stop"}],
                                    "usage": {"prompt_tokens": 9, "completion_tokens": 2}})
        if self.dialect == "ollama":
            if self.path == "/api/generate":
                text = '{"cuisine":"Chinese"}' if "format" in body else "Chinese food, then"
                return self._send(200, {"response": text, "done": True, "done_reason": "stop",
                                        "prompt_eval_count": 12, "eval_count": 5})
            if self.path == "/api/show":
                if body["model"] != "qwen":
                    return self._send(404, {"error": "model not found"})
                return self._send(200, {"model_info": {"qwen2.context_length": 32768}, "template": "{{ .Prompt }}"})
        self._send(404, {"error": "not found"})


@pytest.fixture
def server():
    started = []

    def start(dialect: str = "llama-server", honour_grammar: bool = True, give_logprobs: bool = True) -> str:
        handler = type("H", (Handler,), {"dialect": dialect, "honour_grammar": honour_grammar,
                                         "give_logprobs": give_logprobs, "seen": []})
        httpd = ThreadingHTTPServer(("127.0.0.1", 0), handler)
        thread = threading.Thread(target=httpd.serve_forever, daemon=True)
        thread.start()
        started.append(httpd)
        start.handler = handler
        return f"http://127.0.0.1:{httpd.server_address[1]}"

    yield start
    for httpd in started:
        httpd.shutdown()
        httpd.server_close()


P = Prompt("parse/cuisine", "Request: pasta tonight.\nCuisine:")


def test_llama_server_grammar_completion(server):
    url = server("llama-server")
    backend = OpenAILocalBackend(url)
    out = backend.complete(P, grammar=CUISINE, max_tokens=8, stop=["\n"])
    assert out.text == "Italian" and out.finish == "stop" and backend.dialect == "llama-server"
    sent = server.handler.seen[-1]
    assert sent["grammar"] == CUISINE.gbnf and sent["temperature"] == 0 and sent["cache_prompt"] is True
    assert sent["seed"] == 0 and sent["n_predict"] == 8 and sent["stop"] == ["\n"]


def test_json_schema_with_spaces_is_accepted(server):
    backend = OpenAILocalBackend(server("llama-server"))
    out = backend.complete(P, json_schema={"type": "object", "properties": {"cuisine": {"enum": ["Chinese", "Italian"]}}})
    assert json.loads(out.text) == {"cuisine": "Italian"}


def test_a_server_ignoring_the_grammar_is_an_error(server):
    backend = OpenAILocalBackend(server("llama-server", honour_grammar=False))
    with pytest.raises(BackendUnavailable, match="ignored the grammar"):
        backend.complete(P, grammar=CUISINE)


def test_score_with_n_probs(server):
    backend = OpenAILocalBackend(server("llama-server"))
    scores = backend.score(P, ["Italian", "Chinese", "Thai"])
    assert scores.best == "Italian"
    assert scores.logprobs[0] == pytest.approx(7 * math.log(0.7))
    # "Thai": 'T' is not among the top candidates: the lowest listed logprob stands in for it
    assert scores.logprobs[2] <= math.log(0.05) + 1e-9
    sent = [s for s in server.handler.seen if s["path"] == "/completion"]
    assert all(isinstance(s["prompt"], list) and s["n_probs"] == 20 for s in sent)


def test_ollama_dialect(server):
    url = server("ollama")
    backend = OpenAILocalBackend(url, model="qwen")
    out = backend.complete(P, max_tokens=5, stop=[","])
    assert out.text == "Chinese food" and backend.dialect == "ollama"
    sent = server.handler.seen[-1]
    assert sent["raw"] is True and sent["stream"] is False and sent["options"]["temperature"] == 0
    assert sent["options"]["num_predict"] == 5 and sent["options"]["seed"] == 0
    schema = {"type": "object", "properties": {"cuisine": {"enum": ["Chinese", "Italian"]}}}
    assert json.loads(backend.complete(P, json_schema=schema).text) == {"cuisine": "Chinese"}
    assert server.handler.seen[-1]["format"] == schema
    with pytest.raises(BackendUnavailable, match="no GBNF grammar"):
        backend.complete(P, grammar=CUISINE)
    with pytest.raises(ScoreUnsupported):
        backend.score(P, ["Chinese", "Italian"])
    info = backend.info()
    assert info.context_length == 32768 and info.extra["dialect"] == "ollama"
    with pytest.raises(BackendUnavailable, match="needs a model name"):
        OpenAILocalBackend(url).complete(P)


def test_info_from_llama_server(server):
    info = OpenAILocalBackend(server("llama-server")).info()
    assert info.name == "fake-7b.gguf" and info.context_length == 8192 and info.chat_template is None


def test_connection_refused_is_a_clear_error():
    import socket

    sock = socket.socket()
    sock.bind(("127.0.0.1", 0))
    port = sock.getsockname()[1]
    sock.close()  # nothing listens there now
    with pytest.raises(BackendUnavailable) as info:
        OpenAILocalBackend(f"http://127.0.0.1:{port}").complete(P)
    assert "connection refused" in info.value.message and "llama-server" in info.value.hint


def test_timeout_is_a_clear_error():
    import socket

    listener = socket.socket()
    listener.bind(("127.0.0.1", 0))
    listener.listen(1)  # accepts the connection, never answers
    try:
        backend = OpenAILocalBackend(f"http://127.0.0.1:{listener.getsockname()[1]}", dialect="llama-server",
                                     timeout=0.3)
        with pytest.raises(BackendUnavailable, match="did not answer"):
            backend.complete(P)
    finally:
        listener.close()


@pytest.mark.parametrize("url", ["http://192.168.1.5:8080", "http://example.com", "http://10.0.0.1:11434"])
def test_remote_servers_need_an_explicit_flag(url):
    with pytest.raises(BackendUnavailable, match="not this machine"):
        OpenAILocalBackend(url)
    assert OpenAILocalBackend(url, allow_remote=True).url == url
    with pytest.raises(BackendUnavailable):
        open_backend("openai-local", url=url)
    assert open_backend("openai-local", url=url, allow_remote=True).url == url


def test_loopback_addresses():
    assert all(is_loopback(h) for h in ["127.0.0.1", "127.3.4.5", "::1", "[::1]", "localhost", "LOCALHOST"])
    assert not any(is_loopback(h) for h in ["10.0.0.1", "0.0.0.0", "my-laptop", "128.0.0.1", "::ffff:8.8.8.8"])


def test_no_known_dialect(server):
    url = server("nothing")
    with pytest.raises(BackendUnavailable, match="none of llama-server's, Ollama's or the OpenAI API's"):
        OpenAILocalBackend(url).complete(P)


def test_the_openai_completions_dialect(server):
    """llama-cpp-python's own server (python -m llama_cpp.server), llamafile, vLLM and LM Studio
    serve /v1/models and /v1/completions; tripsmt used to refuse them (exit 5)."""
    url = server("openai")
    backend = OpenAILocalBackend(url)
    out = backend.complete(P, grammar=CUISINE, max_tokens=8, stop=["\n"])
    assert out.text == "Italian" and backend.dialect == "openai" and out.prompt_tokens == 9
    sent = server.handler.seen[-1]
    assert sent["path"] == "/v1/completions" and sent["model"] == "/models/fake-7b.gguf"  # the server's first model
    assert sent["grammar"] == sent["guided_grammar"] == CUISINE.gbnf
    assert sent["temperature"] == 0 and sent["seed"] == 0 and sent["max_tokens"] == 8 and sent["stop"] == ["\n"]
    info = backend.info()
    assert info.name == "fake-7b.gguf" and info.extra["dialect"] == "openai" and "grammar" in info.extra["grammar"]


def test_openai_dialect_scores_with_log_probabilities(server):
    backend = OpenAILocalBackend(server("openai"))
    scores = backend.score(P, [" Italian", " Chinese", " Thai"])
    assert scores.best == " Italian"
    assert scores.logprobs[0] == pytest.approx(math.log(0.6)) and scores.logprobs[1] == pytest.approx(math.log(0.3))
    assert scores.logprobs[2] == pytest.approx(math.log(0.05))  # not listed: the lowest listed stands in (a bound)
    sent = [s for s in server.handler.seen if s.get("logprobs")]
    assert len(sent) == 1 and sent[0]["max_tokens"] == 1 and sent[0]["echo"] is False  # one row, shared


def test_openai_dialect_without_log_probabilities_or_grammar_says_so(server):
    with pytest.raises(ScoreUnsupported, match="without log-probabilities"):
        OpenAILocalBackend(server("openai", give_logprobs=False)).score(P, [" Italian"])
    with pytest.raises(BackendUnavailable, match="ignored the grammar"):
        OpenAILocalBackend(server("openai", honour_grammar=False)).complete(P, grammar=CUISINE)


def test_model_info_cli_for_a_server(server):
    from tripsmt.cli.app import app
    from typer.testing import CliRunner

    res = CliRunner().invoke(app, ["model", "info", "--backend", "openai-local", "--url", server("llama-server"),
                                   "--json"])
    assert res.exit_code == 0, res.output
    assert json.loads(res.stdout)["context_length"] == 8192


@pytest.mark.parametrize("url", ["http://[::1", "http://127.0.0.1:99999", "file:///etc/passwd", "not a url"])
def test_a_malformed_server_url_is_refused_by_name(url):
    from tripsmt.planner.llm.errors import BackendUnavailable
    from tripsmt.planner.llm.openai_local import OpenAILocalBackend

    with pytest.raises(BackendUnavailable, match="bad server URL"):
        OpenAILocalBackend(url)

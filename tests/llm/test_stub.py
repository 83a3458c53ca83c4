"""The stub backend, the recording wrapper and the registry."""

from __future__ import annotations

import json

import pytest
from tripsmt.planner.llm.base import Backend, Completion, ModelInfo, Prompt, Scores
from tripsmt.planner.llm.errors import StubMiss, UnknownBackend
from tripsmt.planner.llm.grammar import build, choice
from tripsmt.planner.llm.registry import backend_names, get_backend
from tripsmt.planner.llm.stub import RecordingBackend, StubBackend

CUISINE = build("cuisine", choice(["Chinese", "Italian"]))


class Counting:
    """A backend whose answers depend on every input, so a wrong key shows."""

    name = "counting"

    def __init__(self):
        self.calls = 0

    def complete(self, prompt, *, grammar=None, json_schema=None, max_tokens=256, stop=()):
        self.calls += 1
        return Completion(text=f"{len(prompt.text)}|{grammar.name if grammar else ''}|{max_tokens}", prompt_tokens=7,
                          completion_tokens=3, seconds=0.5)

    def score(self, prompt, options):
        self.calls += 1
        return Scores(options=list(options), logprobs=[-float(len(o)) for o in options])

    def info(self):
        return ModelInfo(name="counting-model", backend="counting")


def test_record_then_replay(tmp_path):
    rec = RecordingBackend(Counting(), tmp_path)
    p = Prompt("parse/cuisine", "Request: dim sum please\nCuisine:")
    done = rec.complete(p, grammar=CUISINE, max_tokens=8)
    scores = rec.score(p, [" Chinese", " Italian"])
    assert len(rec.written) == 2 and all(path.parent == tmp_path / "parse" / "cuisine" for path in rec.written)
    stub = StubBackend(tmp_path)
    again = stub.complete(p, grammar=CUISINE, max_tokens=8)
    assert (again.text, again.prompt_tokens, again.completion_tokens) == (done.text, 7, 3)
    assert stub.score(p, [" Chinese", " Italian"]).logprobs == scores.logprobs
    assert isinstance(stub, Backend) and stub.info().extra["transcripts"] == 2


def test_transcripts_are_stable_small_json(tmp_path):
    rec = RecordingBackend(Counting(), tmp_path)
    p = Prompt("t", "x" * 5000)
    rec.complete(p)
    first = rec.written[0].read_text()
    rec.complete(p)
    assert rec.written[1].read_text() == first  # same call, byte-identical file
    data = json.loads(first)
    assert data["request"]["template"] == "t" and len(data["prompt_tail"]) == 400
    assert "seconds" not in data["response"] and len(first) < 2000


@pytest.mark.parametrize(
    "change",
    [
        {"text": "Request: dim sum please!\nCuisine:"},
        {"template": "parse/other"},
        {"grammar": build("cuisine", choice(["Chinese", "Thai"]))},
        {"grammar": None},
        {"max_tokens": 9},
        {"stop": ["\n"]},
    ],
)
def test_any_change_in_the_call_is_a_miss_that_names_the_template(tmp_path, change):
    rec = RecordingBackend(Counting(), tmp_path)
    base = {"text": "Request: dim sum please\nCuisine:", "template": "parse/cuisine", "grammar": CUISINE,
            "max_tokens": 8, "stop": []}
    rec.complete(Prompt(base["template"], base["text"]), grammar=base["grammar"], max_tokens=8, stop=[])
    call = {**base, **change}
    with pytest.raises(StubMiss) as info:
        StubBackend(tmp_path).complete(Prompt(call["template"], call["text"]), grammar=call["grammar"],
                                       max_tokens=call["max_tokens"], stop=call["stop"])
    assert call["template"] in info.value.message
    assert "--record" in info.value.hint


def test_miss_says_what_differs(tmp_path):
    rec = RecordingBackend(Counting(), tmp_path)
    p = Prompt("parse/cuisine", "q")
    rec.complete(p, grammar=CUISINE, max_tokens=8)
    with pytest.raises(StubMiss, match="another grammar"):
        StubBackend(tmp_path).complete(p, grammar=build("c2", choice(["a", "b"])), max_tokens=8)
    with pytest.raises(StubMiss, match="none recorded"):
        StubBackend(tmp_path).score(Prompt("nothing/here", "q"), ["a"])


def test_score_options_are_part_of_the_key(tmp_path):
    rec = RecordingBackend(Counting(), tmp_path)
    p = Prompt("choose", "pick one:")
    rec.score(p, ["a", "bb"])
    with pytest.raises(StubMiss):
        StubBackend(tmp_path).score(p, ["bb", "a"])


def test_bad_template_name_is_refused(tmp_path):
    from tripsmt.planner.llm.errors import LLMError

    with pytest.raises(LLMError):
        RecordingBackend(Counting(), tmp_path).complete(Prompt("../escape", "x"))


def test_registry_names_and_unknown_backend(tmp_path):
    assert backend_names() == ["stub", "llama-cpp", "openai-local", "random"]
    assert isinstance(get_backend("stub", folder=tmp_path), StubBackend)
    with pytest.raises(UnknownBackend) as info:
        get_backend("gpt-cloud")
    assert "llama-cpp" in info.value.hint
    with pytest.raises(UnknownBackend):
        get_backend("stub", record=True)


def test_stub_dir_from_environment(tmp_path, monkeypatch):
    monkeypatch.setenv("TRIPSMT_STUB_DIR", str(tmp_path))
    assert StubBackend().folder == tmp_path


def test_open_backend_passes_each_backend_only_its_options(tmp_path, monkeypatch):
    from tripsmt.planner.llm.registry import open_backend

    monkeypatch.setenv("TRIPSMT_STUB_DIR", str(tmp_path))
    stub = open_backend("stub", model="gemma3-270m", url=None, allow_remote=False, progress=print)
    assert isinstance(stub, StubBackend) and stub.folder == tmp_path
    llama = open_backend("llama-cpp", model="/nowhere/m.gguf", url="http://127.0.0.1:1")
    assert llama._model_arg == "/nowhere/m.gguf"  # built lazily: nothing loaded yet
    with pytest.raises(UnknownBackend):
        open_backend("nope")


def test_llama_cpp_backend_errors_without_model_or_library(monkeypatch):
    import sys

    from tripsmt.planner.llm.errors import BackendUnavailable, ModelNotFound
    from tripsmt.planner.llm.llama_cpp import LlamaCppBackend

    with pytest.raises(ModelNotFound, match="does not exist"):
        _ = LlamaCppBackend("/nowhere/m.gguf").resolved
    monkeypatch.setitem(sys.modules, "llama_cpp", None)  # as if llama-cpp-python were not installed
    monkeypatch.setattr("tripsmt.planner.llm.llama_cpp._ENGINES", {})
    for backend in (LlamaCppBackend(), LlamaCppBackend("/nowhere/m.gguf")):  # the library is named first
        with pytest.raises(BackendUnavailable) as info:
            backend.load()
        assert "pip install 'tripsmt[llm]'" in info.value.hint
        with pytest.raises(BackendUnavailable):
            backend.complete(Prompt("t", "x"))

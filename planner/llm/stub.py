"""The ``stub`` backend: replays transcripts recorded from a real model; and the recorder.

A call is keyed by a hash of what determines its answer: the kind (``complete`` / ``score``),
the template's name, the rendered prompt text, the grammar's GBNF text or the JSON schema,
``max_tokens`` and ``stop`` (for ``complete``) or the options (for ``score``). Each recorded
call is one small JSON file, ``<folder>/<template>/<key[:16]>.json``, written with stable
formatting so that a re-recording shows as a readable diff.

The folder is ``models/stub/`` in the package (``tripsmt.models``), or ``$TRIPSMT_STUB_DIR``.
A call with no transcript is a :class:`StubMiss` naming the template and the way to record:
run the same command with ``--backend llama-cpp --record`` (:class:`RecordingBackend`).
"""

from __future__ import annotations

import hashlib
import json
import os
import re
from collections.abc import Sequence
from dataclasses import asdict
from pathlib import Path
from typing import Any

from tripsmt.planner.files import atomic_write, user_path
from tripsmt.planner.llm.base import MAX_TOKENS, Backend, Completion, Grammar, ModelInfo, Prompt, Scores
from tripsmt.planner.llm.errors import LLMError, StubMiss

FORMAT = 1
_TEMPLATE_NAME = re.compile(r"^[A-Za-z0-9_.-]+(/[A-Za-z0-9_.-]+)*$")


def default_folder() -> Path:
    env = os.environ.get("TRIPSMT_STUB_DIR")
    if env:
        return user_path(env, "$TRIPSMT_STUB_DIR")
    from tripsmt.planner.paths import resource_dir

    return resource_dir("models") / "stub"


def request_of(
    kind: str,
    prompt: Prompt,
    *,
    grammar: Grammar | None = None,
    json_schema: dict[str, Any] | None = None,
    max_tokens: int = MAX_TOKENS,
    stop: Sequence[str] = (),
    options: Sequence[str] | None = None,
) -> dict[str, Any]:
    """What determines a call's answer, as a JSON-able dict (the prompt by its hash); the
    keywords and defaults are the protocol's (:class:`tripsmt.planner.llm.base.Backend`)."""
    if not isinstance(prompt, Prompt):
        raise LLMError(f"expected a Prompt (template name + text), got {type(prompt).__name__}")
    req: dict[str, Any] = {
        "kind": kind,
        "template": prompt.template,
        "prompt_sha256": hashlib.sha256(prompt.text.encode()).hexdigest(),
    }
    if kind == "complete":
        req.update(
            grammar=None if grammar is None else grammar.gbnf,
            json_schema=json_schema,
            max_tokens=max_tokens,
            stop=list(stop),
        )
    else:
        req["options"] = list(options or ())
    return req


def key_of(request: dict[str, Any]) -> str:
    blob = json.dumps(request, sort_keys=True, separators=(",", ":"), ensure_ascii=False)
    return hashlib.sha256(blob.encode()).hexdigest()


def transcript_path(folder: Path, template: str, key: str) -> Path:
    if not _TEMPLATE_NAME.match(template) or ".." in template.split("/"):
        raise LLMError(
            f"template name {template!r} cannot name a transcript folder",
            hint="use letters, digits, '_', '-', '.' and '/' between parts",
        )
    return folder / template / f"{key[:16]}.json"


class StubBackend:
    """Replays recorded transcripts; a miss is an error, never an invented answer."""

    name = "stub"

    def __init__(self, folder: str | Path | None = None):
        self.folder = Path(folder) if folder is not None else default_folder()

    def _lookup(self, prompt: Prompt, request: dict[str, Any]) -> dict[str, Any]:
        key = key_of(request)
        path = transcript_path(self.folder, prompt.template, key)
        if path.is_file():
            data = json.loads(path.read_text(encoding="utf-8"))
            if data.get("key") == key:
                return data["response"]
        raise self._miss(prompt, request)

    def _miss(self, prompt: Prompt, request: dict[str, Any]) -> StubMiss:
        folder = self.folder / prompt.template
        recorded = sorted(folder.glob("*.json")) if folder.is_dir() else []
        why = "none recorded for this template"
        if recorded:
            same_prompt = []
            for path in recorded:
                try:
                    req = json.loads(path.read_text(encoding="utf-8")).get("request", {})
                except (OSError, ValueError):
                    continue
                if req.get("prompt_sha256") == request["prompt_sha256"] and req.get("kind") == request["kind"]:
                    same_prompt.append(req)
            if same_prompt:
                differs = sorted({k for req in same_prompt for k in request if req.get(k) != request.get(k)})
                why = f"this prompt was recorded with another {', '.join(differs)}"
            else:
                why = f"{len(recorded)} recorded for this template, none for this prompt text"
        return StubMiss(
            f"the stub backend has no recorded {request['kind']} for template {prompt.template!r} ({why})",
            hint=f"record it with the real model: rerun with --backend llama-cpp --record (writes {folder}/)",
        )

    def complete(self, prompt: Prompt, **call: Any) -> Completion:
        """The recorded answer to this call (``call``: the protocol's keywords)."""
        resp = self._lookup(prompt, request_of("complete", prompt, **call))
        return Completion(
            text=resp["text"],
            prompt_tokens=resp.get("prompt_tokens", 0),
            completion_tokens=resp.get("completion_tokens", 0),
            finish=resp.get("finish", "stop"),
        )

    def score(self, prompt: Prompt, options: Sequence[str]) -> Scores:
        req = request_of("score", prompt, options=options)
        resp = self._lookup(prompt, req)
        return Scores(options=list(options), logprobs=[float(x) for x in resp["logprobs"]])

    def info(self) -> ModelInfo:
        count = sum(1 for _ in self.folder.rglob("*.json")) if self.folder.is_dir() else 0
        return ModelInfo(
            name="stub",
            backend="stub",
            path=str(self.folder),
            source="recorded transcripts",
            extra={"transcripts": count},
        )


class RecordingBackend:
    """Wraps any backend and writes one transcript per call for the stub to replay."""

    def __init__(self, inner: Backend, folder: str | Path | None = None):
        self.inner = inner
        self.name = inner.name
        self.folder = Path(folder) if folder is not None else default_folder()
        self.written: list[Path] = []
        self._recorded_with: dict[str, Any] | None = None

    def _model(self) -> dict[str, Any]:
        if self._recorded_with is None:
            info = self.inner.info()
            self._recorded_with = {"backend": info.backend, "model": info.name}
        return self._recorded_with

    def _write(self, prompt: Prompt, request: dict[str, Any], response: dict[str, Any]) -> None:
        key = key_of(request)
        path = transcript_path(self.folder, prompt.template, key)
        path.parent.mkdir(parents=True, exist_ok=True)
        data = {
            "format": FORMAT,
            "key": key,
            "request": request,
            # a readable trace of what was asked (the key uses the whole text's hash)
            "prompt_chars": len(prompt.text),
            "prompt_tail": prompt.text[-400:],
            "response": response,
            "recorded_with": self._model(),
        }
        with atomic_write(path, "stub transcript") as fh:
            fh.write(json.dumps(data, indent=1, sort_keys=True, ensure_ascii=False) + "\n")
        self.written.append(path)

    def complete(self, prompt: Prompt, **call: Any) -> Completion:
        """The wrapped backend's answer to this call (``call``: the protocol's keywords), recorded."""
        result = self.inner.complete(prompt, **call)
        resp = {k: v for k, v in asdict(result).items() if k in ("text", "prompt_tokens", "completion_tokens", "finish")}
        self._write(prompt, request_of("complete", prompt, **call), resp)
        return result

    def score(self, prompt: Prompt, options: Sequence[str]) -> Scores:
        result = self.inner.score(prompt, options)
        self._write(prompt, request_of("score", prompt, options=options), {"logprobs": list(result.logprobs)})
        return result

    def info(self) -> ModelInfo:
        info = self.inner.info()
        info.extra = {**info.extra, "recording_to": str(self.folder)}
        return info

    def __getattr__(self, attr: str) -> Any:  # load progress, stats, … of the wrapped backend
        if attr == "inner":
            raise AttributeError(attr)
        return getattr(self.inner, attr)

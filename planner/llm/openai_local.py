"""The ``openai-local`` backend: a model server already running on this machine.

Three dialects, found by asking the server (or chosen with ``dialect=``):

* **llama-server** (llama.cpp): ``POST /completion`` with ``grammar`` / ``json_schema``,
  ``temperature 0``, ``seed``, ``cache_prompt`` (the server keeps the prefix), ``n_probs``;
  ``POST /tokenize``; ``GET /props``;
* **Ollama**: ``POST /api/generate`` with ``raw`` (no chat template), ``format`` (a JSON schema),
  ``options`` (temperature, seed, num_predict, stop); ``POST /api/show``. Ollama takes no GBNF
  grammar and gives no token probabilities: a grammar is a :class:`BackendUnavailable` error and
  ``score`` a :class:`ScoreUnsupported` one, which callers handle by asking differently.

* **openai**: the OpenAI completions API most local servers share - ``GET /v1/models``,
  ``POST /v1/completions`` (llama-cpp-python's ``python -m llama_cpp.server``, llamafile's
  OpenAI endpoint, vLLM, LM Studio): ``temperature 0``, ``seed``, ``stop``, and a grammar sent
  as ``grammar`` (llama-cpp-python, llamafile) and ``guided_grammar`` (vLLM). A server that
  ignores both is found out (the answer is checked against the grammar) and named in the error.
  ``score`` uses ``logprobs`` (the top candidates of the next token, by their text): a server
  that gives none raises :class:`ScoreUnsupported`.

``score`` on llama-server is an approximation: the prompt and each option prefix are sent as
token ids, and the option's next token is looked up among the server's top ``n_probs``
candidates; a token outside them gets the lowest listed log-probability (an upper bound). On the
openai dialect it is one too, without a tokenizer: from the prompt, the longest of the server's
top candidates that the rest of the option starts with is taken and the prompt extended by it;
when none is, the rest gets the lowest listed log-probability once (an upper bound) - one
request per token of the option.

Standard library only (urllib). Loopback only (127.0.0.0/8, ::1, ``localhost``) unless the
caller passes ``allow_remote=True`` (``--allow-remote``): tripsmt is offline by design, and a
request text is private.
"""

from __future__ import annotations

import ipaddress
import json
import os
import socket
import time
import urllib.error
import urllib.parse
import urllib.request
from collections.abc import Sequence
from typing import Any

from tripsmt.planner.llm.base import MAX_TOKENS, Completion, Grammar, ModelInfo, Prompt, Scores
from tripsmt.planner.llm.errors import (
    BackendUnavailable,
    GenerationError,
    GrammarError,
    ScoreUnsupported,
)
from tripsmt.planner.llm.grammar import (
    NotRegular,
    compile_grammar,
    from_json_schema,
    validate,
)

DEFAULT_URL = "http://127.0.0.1:8080"
DIALECTS = ("llama-server", "ollama", "openai")


def is_loopback(host: str) -> bool:
    host = host.strip("[]")
    if host.lower() == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False  # another host name: it could resolve anywhere


class OpenAILocalBackend:
    name = "openai-local"

    def __init__(self, url: str | None = None, *, model: str | None = None, dialect: str = "auto",
                 allow_remote: bool = False, timeout: float = 120.0, n_probs: int = 20, seed: int = 0):
        self.url = (url or os.environ.get("TRIPSMT_SERVER_URL") or DEFAULT_URL).rstrip("/")
        try:
            parts = urllib.parse.urlsplit(self.url)
            parts.port  # noqa: B018 - an out-of-range port raises here, not at the first request
        except ValueError as exc:  # "http://[::1" (Invalid IPv6 URL), a port of 99999
            raise BackendUnavailable(f"bad server URL {self.url!r}: {exc}", hint="use e.g. --url http://127.0.0.1:8080") from None
        if parts.scheme not in ("http", "https") or not parts.hostname:
            raise BackendUnavailable(f"bad server URL {self.url!r}", hint="use e.g. --url http://127.0.0.1:8080")
        if not allow_remote and not is_loopback(parts.hostname):
            raise BackendUnavailable(
                f"refusing to send requests to {parts.hostname}: it is not this machine",
                hint="tripsmt stays offline; pass --allow-remote to use a server elsewhere",
            )
        if dialect not in ("auto", *DIALECTS):
            raise BackendUnavailable(f"unknown server dialect {dialect!r}", hint=f"use one of: auto, {', '.join(DIALECTS)}")
        self.model = model
        self._served: list[str] | None = None
        self._dialect = None if dialect == "auto" else dialect
        self.timeout = timeout
        self.n_probs = n_probs
        self.seed = seed

    # -- HTTP
    def _call(self, path: str, body: dict[str, Any] | None = None, *, timeout: float | None = None) -> Any:
        data = None if body is None else json.dumps(body).encode()
        req = urllib.request.Request(self.url + path, data=data, method="GET" if body is None else "POST",
                                     headers={"Content-Type": "application/json"})
        try:
            with urllib.request.urlopen(req, timeout=timeout or self.timeout) as resp:
                raw = resp.read()
        except urllib.error.HTTPError as exc:
            detail = exc.read().decode("utf-8", errors="replace")[:300]
            raise _HTTPFailure(exc.code, detail) from None
        except TimeoutError:
            raise BackendUnavailable(f"the server at {self.url} did not answer within {timeout or self.timeout:.0f} s",
                                     hint="a large model may need a longer timeout, or the server is stuck") from None
        except urllib.error.URLError as exc:
            reason = exc.reason
            if isinstance(reason, (socket.timeout, TimeoutError)):
                raise BackendUnavailable(f"the server at {self.url} did not answer in time") from None
            what = "connection refused" if isinstance(reason, ConnectionRefusedError) else str(reason)
            raise BackendUnavailable(
                f"no model server at {self.url} ({what})",
                hint="start one (llama-server -m MODEL.gguf --port 8080, or ollama serve) or pass --url",
            ) from None
        except ConnectionError as exc:
            raise BackendUnavailable(f"the server at {self.url} dropped the connection ({exc})") from None
        try:
            return json.loads(raw)
        except ValueError:
            raise GenerationError(f"the server at {self.url} answered {path} with something that is not JSON") from None

    @property
    def dialect(self) -> str:
        if self._dialect is None:
            self._dialect = self._detect()
        return self._dialect

    def _detect(self) -> str:
        for path, dialect in (("/props", "llama-server"), ("/api/version", "ollama"), ("/v1/models", "openai")):
            try:
                self._call(path, timeout=min(self.timeout, 10.0))
                return dialect
            except _HTTPFailure:
                continue
        raise BackendUnavailable(f"the server at {self.url} speaks none of llama-server's, Ollama's or the OpenAI "
                                 "API's dialects (no /props, /api/version or /v1/models)",
                                 hint="check --url, or pass the dialect explicitly")

    def _openai_model(self) -> str:
        """``--model``, else the first model the server lists."""
        if self.model:
            return self.model
        if self._served is None:
            data = self._call("/v1/models")
            models = [m.get("id") for m in (data.get("data") or []) if isinstance(m, dict) and m.get("id")]
            if not models:
                raise BackendUnavailable(f"the server at {self.url} lists no model at /v1/models",
                                         hint="start it with a model, or pass --model NAME")
            self._served = models
        return self._served[0]

    # -- the protocol
    def complete(self, prompt: Prompt, *, grammar: Grammar | None = None, json_schema: dict[str, Any] | None = None,
                 max_tokens: int = MAX_TOKENS, stop: Sequence[str] = ()) -> Completion:
        start = time.perf_counter()
        if grammar is not None and json_schema is not None:
            raise GrammarError("pass a grammar or a JSON schema, not both")
        if grammar is not None:
            validate(grammar)
        if self.dialect == "llama-server":
            body: dict[str, Any] = {"prompt": prompt.text, "n_predict": max_tokens, "temperature": 0.0, "top_k": 1,
                                    "seed": self.seed, "cache_prompt": True, "stop": list(stop)}
            if grammar is not None:
                body["grammar"] = grammar.gbnf
            if json_schema is not None:
                body["json_schema"] = json_schema
            data = self._post_generation("/completion", body, grammar, json_schema)
            text = data.get("content", "")
            limited = data.get("stopped_limit") or data.get("stop_type") == "limit"
            result = Completion(text=text, prompt_tokens=int(data.get("tokens_evaluated", 0) or 0),
                                cached_tokens=int(data.get("tokens_cached", 0) or 0),
                                completion_tokens=int(data.get("tokens_predicted", 0) or 0),
                                finish="length" if limited else "stop")
        elif self.dialect == "openai":
            result = self._openai_complete(prompt, grammar, json_schema, max_tokens, stop)
        else:
            if grammar is not None:
                raise BackendUnavailable("Ollama takes no GBNF grammar",
                                         hint="use llama-server or the llama-cpp backend for grammar-constrained questions")
            body = {"model": self._ollama_model(), "prompt": prompt.text, "raw": True, "stream": False,
                    "options": {"temperature": 0.0, "top_k": 1, "seed": self.seed, "num_predict": max_tokens,
                                "stop": list(stop)}}
            if json_schema is not None:
                body["format"] = json_schema
            data = self._post_generation("/api/generate", body, None, json_schema)
            result = Completion(text=data.get("response", ""), prompt_tokens=int(data.get("prompt_eval_count", 0) or 0),
                                completion_tokens=int(data.get("eval_count", 0) or 0),
                                finish="length" if data.get("done_reason") == "length" else "stop")
        for s in stop:
            if s and s in result.text:
                result.text = result.text[: result.text.index(s)]
        self._check_constrained(result, grammar, json_schema)
        result.seconds = time.perf_counter() - start
        return result

    def _openai_complete(self, prompt: Prompt, grammar: Grammar | None, json_schema: dict[str, Any] | None,
                         max_tokens: int, stop: Sequence[str]) -> Completion:
        if json_schema is not None:  # the OpenAI completions API has no schema: send it as a grammar
            grammar = from_json_schema(json_schema, name=f"{prompt.template}:schema")
        body: dict[str, Any] = {"model": self._openai_model(), "prompt": prompt.text, "max_tokens": max_tokens,
                                "temperature": 0.0, "top_p": 1.0, "seed": self.seed}
        if stop:
            body["stop"] = list(stop)
        if grammar is not None:
            body["grammar"] = grammar.gbnf  # llama-cpp-python's server, llamafile
            body["guided_grammar"] = grammar.gbnf  # vLLM
        data = self._post_generation("/v1/completions", body, grammar, None)
        choice = (data.get("choices") or [{}])[0]
        usage = data.get("usage") or {}
        return Completion(text=choice.get("text") or "", prompt_tokens=int(usage.get("prompt_tokens", 0) or 0),
                          completion_tokens=int(usage.get("completion_tokens", 0) or 0),
                          finish="length" if choice.get("finish_reason") == "length" else "stop")

    def _post_generation(self, path: str, body: dict[str, Any], grammar: Grammar | None,
                         json_schema: dict[str, Any] | None) -> dict[str, Any]:
        try:
            return self._call(path, body)
        except _HTTPFailure as exc:
            if (grammar is not None or json_schema is not None) and exc.code in (400, 422, 500, 501):
                raise BackendUnavailable(
                    f"the server at {self.url} refused the {'grammar' if grammar else 'JSON schema'}: {exc.detail}",
                    hint="it may not support constrained decoding; use the llama-cpp backend",
                ) from None
            raise GenerationError(f"the server at {self.url} answered {path} with HTTP {exc.code}: {exc.detail}") from None

    def _check_constrained(self, result: Completion, grammar: Grammar | None, json_schema: dict[str, Any] | None) -> None:
        """A server that silently ignores a grammar must not pass unconstrained text on."""
        if result.finish != "stop":
            return
        check = grammar
        if check is None and json_schema is not None:
            try:
                check = from_json_schema(json_schema)
            except GrammarError:
                check = None
        if check is None:
            return
        try:
            matcher = compile_grammar(check)
        except NotRegular:
            return
        if not matcher.matches(result.text) and not (json_schema is not None and matcher.matches(_compact(result.text))):
            raise BackendUnavailable(
                f"the server at {self.url} ignored the grammar {check.name!r} (answer {result.text[:60]!r})",
                hint="this server has no grammar support; use llama-server or the llama-cpp backend",
            )

    def _ollama_model(self) -> str:
        if not self.model:
            raise BackendUnavailable("Ollama needs a model name", hint="pass --model NAME (see `ollama list`)")
        return self.model

    def score(self, prompt: Prompt, options: Sequence[str]) -> Scores:
        start = time.perf_counter()
        options = list(options)
        if self.dialect == "openai":
            if any(not o for o in options):
                raise GenerationError("options must be non-empty text")
            rows: dict[str, dict[str, float]] = {}
            return Scores(options=options, logprobs=[self._openai_logprob(prompt.text, o, rows) for o in options],
                          seconds=time.perf_counter() - start)
        if self.dialect != "llama-server":
            raise ScoreUnsupported(f"{self.dialect} gives no token probabilities, so options cannot be scored",
                                   hint="ask with a grammar or JSON schema instead")
        prompt_ids = self._tokenize(prompt.text, special=True)
        option_ids = [self._tokenize(o, special=False) for o in options]
        if any(not ids for ids in option_ids):
            raise GenerationError("options must be non-empty text")
        rows: dict[tuple[int, ...], dict[int, float]] = {}
        logprobs = []
        for ids in option_ids:
            total = 0.0
            for i, token in enumerate(ids):
                prefix = tuple(ids[:i])
                if prefix not in rows:
                    rows[prefix] = self._top_logprobs(prompt_ids + list(prefix))
                top = rows[prefix]
                total += top.get(token, min(top.values()) if top else -100.0)
            logprobs.append(total)
        return Scores(options=options, logprobs=logprobs, seconds=time.perf_counter() - start)

    def _openai_logprob(self, prompt: str, option: str, rows: dict[str, dict[str, float]]) -> float:
        """The option's log-probability after ``prompt``, token by the server's own top candidates
        (see the module docstring); ``rows`` caches the candidates after each text."""
        total, done = 0.0, ""
        while done != option:
            context = prompt + done
            if context not in rows:
                rows[context] = self._openai_top(context)
            top = rows[context]
            rest = option[len(done):]
            fits = [t for t in top if t and rest.startswith(t)]
            if not fits:
                return total + min(top.values())  # the rest is less likely than any listed candidate
            piece = max(fits, key=len)
            total += top[piece]
            done += piece
        return total

    def _openai_top(self, text: str) -> dict[str, float]:
        body = {"model": self._openai_model(), "prompt": text, "max_tokens": 1, "temperature": 0.0, "top_p": 1.0,
                "seed": self.seed, "logprobs": self.n_probs, "echo": False}
        try:
            data = self._call("/v1/completions", body)
        except _HTTPFailure as exc:
            raise ScoreUnsupported(f"the server at {self.url} gives no log-probabilities (HTTP {exc.code}: "
                                   f"{exc.detail[:120]})", hint="ask with a grammar instead") from None
        logprobs = ((data.get("choices") or [{}])[0] or {}).get("logprobs") or {}
        top = (logprobs.get("top_logprobs") or [None])[0]
        if not isinstance(top, dict) or not top:
            raise ScoreUnsupported(f"the server at {self.url} answered without log-probabilities",
                                   hint="ask with a grammar instead")
        return {str(k): float(v) for k, v in top.items()}

    def _tokenize(self, text: str, special: bool) -> list[int]:
        try:
            data = self._call("/tokenize", {"content": text, "add_special": special})
        except _HTTPFailure as exc:
            raise ScoreUnsupported(f"the server cannot tokenize (HTTP {exc.code})") from None
        return [t["id"] if isinstance(t, dict) else int(t) for t in data.get("tokens", [])]

    def _top_logprobs(self, prompt_ids: list[int]) -> dict[int, float]:
        import math

        body = {"prompt": prompt_ids, "n_predict": 1, "n_probs": self.n_probs, "temperature": 0.0, "top_k": 1,
                "seed": self.seed, "cache_prompt": True}
        try:
            data = self._call("/completion", body)
        except _HTTPFailure as exc:
            raise ScoreUnsupported(f"the server cannot report token probabilities (HTTP {exc.code})") from None
        probs = data.get("completion_probabilities") or []
        if not probs:
            raise ScoreUnsupported("the server returned no token probabilities for n_probs")
        first = probs[0]
        out: dict[int, float] = {}
        if "top_logprobs" in first:  # current llama-server
            for cand in first["top_logprobs"]:
                if "id" in cand:
                    out[int(cand["id"])] = float(cand["logprob"])
        else:  # older llama-server: probabilities by token text
            for cand in first.get("probs", []):
                if "id" in cand and cand.get("prob", 0) > 0:
                    out[int(cand["id"])] = math.log(float(cand["prob"]))
        if not out:
            raise ScoreUnsupported("the server's token probabilities carry no token ids")
        return out

    def info(self) -> ModelInfo:
        if self.dialect == "openai":
            model = self._openai_model()
            return ModelInfo(name=os.path.basename(model.rstrip("/")) or model, backend=self.name, path=self.url,
                             source=f"OpenAI-API server at {self.url}",
                             extra={"dialect": "openai", "model": model, "served": self._served or [model],
                                    "grammar": "sent as grammar and guided_grammar; an answer outside it is an error",
                                    "score": "from the top log-probabilities of /v1/completions, where the server "
                                             "gives them"})
        if self.dialect == "llama-server":
            props = self._call("/props")
            settings = props.get("default_generation_settings", {}) or {}
            path = props.get("model_path") or self.url
            return ModelInfo(name=os.path.basename(str(path)) or "llama-server", backend=self.name, path=self.url,
                             context_length=settings.get("n_ctx") or props.get("n_ctx"),
                             chat_template=props.get("chat_template") or None,
                             source=f"llama-server at {self.url}", extra={"dialect": "llama-server", "model_path": path})
        model = self._ollama_model()
        try:
            shown = self._call("/api/show", {"model": model})
        except _HTTPFailure as exc:
            raise BackendUnavailable(f"Ollama does not know model {model!r} (HTTP {exc.code})",
                                     hint=f"ollama pull {model}") from None
        ctx = next((v for k, v in (shown.get("model_info") or {}).items() if k.endswith(".context_length")), None)
        return ModelInfo(name=model, backend=self.name, path=self.url, context_length=ctx,
                         chat_template=shown.get("template") or None, source=f"Ollama at {self.url}",
                         extra={"dialect": "ollama"})


def _compact(text: str) -> str:
    """A JSON answer without whitespace (servers may put spaces where the grammar has none)."""
    try:
        return json.dumps(json.loads(text), separators=(",", ":"), ensure_ascii=False)
    except ValueError:
        return text


class _HTTPFailure(Exception):
    def __init__(self, code: int, detail: str):
        super().__init__(f"HTTP {code}: {detail}")
        self.code, self.detail = code, detail

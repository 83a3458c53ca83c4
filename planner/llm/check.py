"""``tripsmt model check`` and ``tripsmt model bench``: does a backend work, and how fast.

``check`` asks two fixed questions (a grammar-constrained completion and a 5-option score)
and checks the answers' form: the completion must be a sentence of its grammar, the scores
finite log-probabilities. Recorded with ``--record``, it is also the stub's smoke test.

``bench`` (llama-cpp only) measures the figures the pipeline's speed targets depend on: model
load, cold prompt evaluation, a warm prompt sharing a ~1k-token prefix, constrained decoding of a
~30-token program with forced runs against llama.cpp's own grammar sampler, ``score`` over 5
options, the on-disk prefix cache against a cold prefix, and peak RSS.
"""

from __future__ import annotations

import math
import resource
import time
from dataclasses import asdict, dataclass, field
from typing import Any

from rich.table import Table
from tripsmt.planner.llm.base import Backend, Prompt
from tripsmt.planner.llm.grammar import build, choice, compile_grammar, digits, seq

CITIES = ["Atlanta", "Boston", "Chicago", "Denver", "Miami", "Seattle", "Austin", "Houston"]
EXAMPLES = [("Atlanta", "Miami", 2, 3), ("Boston", "Austin", 4, 5), ("Chicago", "Seattle", 1, 2),
            ("Houston", "Denver", 3, 4)]


def few_shot(repeat: int = 1) -> str:
    """A made-up few-shot prefix (about 130 tokens per repeat)."""
    lines = []
    for r in range(repeat):
        for a, b, n, d in EXAMPLES:
            lines.append(f"Request: {d + r} days from {a} to {b} for {n} people.\n"
                         f'Code: trip(origin="{a}", dest="{b}", people={n}, days={d + r})\n\n')
    return "".join(lines)


TRIP = build("model-check-trip", seq('trip(origin="', choice(CITIES), '", dest="', choice(CITIES), '", people=',
                                     digits(1, 2), ", days=", digits(1, 2), ")"))
ROOMS = ["entire room", "private room", "shared room"]
#: the bench's program: three lines, about 30 tokens, most of them forced by the grammar
PROGRAM = build("bench-program", seq(
    'trip(origin="', choice(CITIES), '", dest="', choice(CITIES), '", people=', digits(1, 2), ", days=",
    digits(1, 2), ")\n", 'stays.room_type("', choice(ROOMS), '")\n', "budget(", digits(3, 5), ")"))


def program_few_shot(repeat: int) -> str:
    """The bench's few-shot prefix (about 150 tokens per repeat)."""
    out = []
    for r in range(repeat):
        for i, (a, b, n, d) in enumerate(EXAMPLES):
            room, budget = ROOMS[(i + r) % 3], 1000 + 350 * (i + r)
            out.append(f"Request: {d + r} days from {a} to {b} for {n} people, {room}, budget ${budget}.\n"
                       f'Code:\ntrip(origin="{a}", dest="{b}", people={n}, days={d + r})\n'
                       f'stays.room_type("{room}")\nbudget({budget})\n\n')
    return "".join(out)


CHECK_PROMPT = Prompt("model-check/trip", few_shot() + "Request: 3 days from Denver to Seattle for 2 people.\nCode:")
SCORE_PROMPT = Prompt("model-check/score", few_shot() + 'Request: 3 days from Denver to Seattle for 2 people.\n'
                                                        'Code: trip(origin="')
SCORE_OPTIONS = ["Denver", "Seattle", "Boston", "Miami", "Chicago"]


@dataclass
class CheckResult:
    backend: str
    model: str
    text: str
    grammatical: bool
    completion_seconds: float
    scores: dict[str, float]
    score_seconds: float
    ok: bool

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    def __rich__(self) -> Table:
        table = Table(title=f"model check: {self.model} ({self.backend})", show_header=False)
        table.add_column("what", style="bold")
        table.add_column("result", overflow="fold")
        mark = "[green]yes[/]" if self.grammatical else "[red]NO[/]"
        table.add_row("constrained completion", f"{self.text}  ({self.completion_seconds:.2f} s)")
        table.add_row("admitted by its grammar", mark)
        best = max(self.scores, key=self.scores.__getitem__)
        table.add_row("score, 5 options", ", ".join(f"{k} {v:.2f}" for k, v in self.scores.items())
                      + f"  (best: {best}; {self.score_seconds:.2f} s)")
        table.add_row("verdict", "[bold green]ok[/]" if self.ok else "[bold red]FAILED[/]")
        return table


def check(backend: Backend) -> CheckResult:
    info = backend.info()
    done = backend.complete(CHECK_PROMPT, grammar=TRIP, max_tokens=40)
    grammatical = compile_grammar(TRIP).matches(done.text)
    scores = backend.score(SCORE_PROMPT, SCORE_OPTIONS)
    finite = all(math.isfinite(lp) and lp <= 0 for lp in scores.logprobs)
    return CheckResult(
        backend=info.backend, model=info.name, text=done.text, grammatical=grammatical,
        completion_seconds=round(done.seconds, 3), scores=dict(zip(scores.options, scores.logprobs)),
        score_seconds=round(scores.seconds, 3), ok=grammatical and finite,
    )


@dataclass
class BenchResult:
    model: str
    threads: int
    figures: dict[str, Any] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        return {"model": self.model, "threads": self.threads, **self.figures}

    def __rich__(self) -> Table:
        table = Table(title=f"model bench: {self.model}, {self.threads} thread(s)")
        table.add_column("figure")
        table.add_column("value", justify="right")
        for key, value in self.figures.items():
            table.add_row(key.replace("_", " "), f"{value:.3f}" if isinstance(value, float) else str(value))
        return table


def _peak_rss_mb() -> float:
    """The process's peak resident memory so far (VmHWM), in MB."""
    try:
        with open("/proc/self/status") as status:
            for line in status:
                if line.startswith("VmHWM:"):
                    return round(int(line.split()[1]) / 1024, 1)
    except OSError:  # pragma: no cover - not Linux
        pass
    return round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 1)


def _drop_engines() -> None:
    from tripsmt.planner.llm.llama_cpp import _ENGINES

    for engine in _ENGINES.values():
        engine.llm.close()
    _ENGINES.clear()


def bench(model: str | None = None, threads: int | None = None, repeat: int = 7) -> BenchResult:
    """The figures described in the module docstring (a fresh engine; takes a minute or two)."""
    from tripsmt.planner.llm.llama_cpp import LlamaCppBackend

    _drop_engines()
    fig: dict[str, Any] = {}
    fast = LlamaCppBackend(model, threads=threads, prefix_cache=False)
    fig["model_load_seconds"] = round(fast.load(), 3)
    prefix = program_few_shot(repeat)
    engine = fast._get_engine(4096)
    n_prefix = len(engine.tokenize(prefix, bos=True))
    fig["prefix_tokens"] = n_prefix

    def ask(i: int, template: str = "bench/trip") -> Prompt:
        a, b = CITIES[i % len(CITIES)], CITIES[(i + 3) % len(CITIES)]
        return Prompt(template, prefix + f"Request: {i % 5 + 2} days from {a} to {b} for {i % 4 + 1} people, "
                                         f"{ROOMS[i % 3]}, budget ${1200 + 100 * i}.\nCode:\n")

    t = time.perf_counter()
    cold = fast.complete(ask(0), max_tokens=1)
    cold_s = time.perf_counter() - t
    fig["cold_prompt_seconds"] = round(cold_s, 3)
    fig["prompt_eval_tokens_per_second"] = round(cold.prompt_tokens / cold_s, 1)
    warm = fast.complete(ask(1), max_tokens=1)
    fig["warm_prompt_seconds"] = round(warm.seconds, 3)
    fig["warm_prompt_cached_tokens"] = warm.cached_tokens

    before = dict(fast.stats)
    out = fast.complete(ask(2), grammar=PROGRAM, max_tokens=60)
    after = fast.stats
    fig["constrained_fast_seconds"] = round(out.seconds, 3)
    fig["constrained_tokens"] = out.completion_tokens
    fig["constrained_forced_tokens"] = after["forced_tokens"] - before["forced_tokens"]
    fig["constrained_fast_text"] = out.text
    fig["constrained_fast_sampled_tokens"] = after["sampled_tokens"] - before["sampled_tokens"]
    fig["constrained_vocabulary_walks"] = after["vocabulary_scans"] - before["vocabulary_scans"]
    slow = LlamaCppBackend(model, threads=threads, prefix_cache=False, fast_grammar=False)
    fast.complete(ask(2), max_tokens=1)  # same cache state for the comparison
    ref = slow.complete(ask(2), grammar=PROGRAM, max_tokens=60)
    fig["constrained_llama_sampler_seconds"] = round(ref.seconds, 3)
    fig["constrained_llama_sampler_text"] = ref.text
    fig["constrained_outputs_equal"] = ref.text == out.text

    score_prompt = Prompt("bench/score", prefix + "Request: 3 days from Denver to Seattle for 2 people, private room, "
                                                  'budget $900.\nCode:\ntrip(origin="')
    fast.complete(score_prompt, max_tokens=1)
    scores = fast.score(score_prompt, SCORE_OPTIONS)
    fig["score_5_options_seconds"] = round(scores.seconds, 3)
    fig["score_best"] = scores.best

    fig["peak_rss_mb"] = _peak_rss_mb()  # one engine: everything above

    # the prefix cache: a fresh engine (as in a new process), cold against loaded from disk
    import os
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        old = os.environ.get("TRIPSMT_CACHE")
        os.environ["TRIPSMT_CACHE"] = tmp
        try:
            _drop_engines()
            cached = LlamaCppBackend(model, threads=threads, prefix_cache=True)
            cached.load()
            first = cached.complete(ask(3, "bench/disk"), max_tokens=1)
            second = cached.complete(ask(4, "bench/disk"), max_tokens=1)  # saves the shared prefix
            _drop_engines()
            again = LlamaCppBackend(model, threads=threads, prefix_cache=True)
            again.load()
            loaded = again.complete(ask(5, "bench/disk"), max_tokens=1)
            fig["prefix_cache_cold_seconds"] = round(first.seconds, 3)
            fig["prefix_cache_save_prompt_seconds"] = round(second.seconds, 3)
            fig["prefix_cache_loaded_prompt_seconds"] = round(loaded.seconds, 3)
            fig["prefix_cache_loaded_tokens"] = loaded.cached_tokens
        finally:
            if old is None:
                os.environ.pop("TRIPSMT_CACHE", None)
            else:
                os.environ["TRIPSMT_CACHE"] = old
            _drop_engines()
    try:
        fig["load_average_1min"] = round(os.getloadavg()[0], 2)
    except OSError:  # pragma: no cover
        pass
    return BenchResult(model=fast.resolved.name, threads=fast.threads, figures=fig)

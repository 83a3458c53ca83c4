"""The hostile-program suite: every program in hostile/ is refused, fails, or is killed with the
one-line message its header states, and the parent is unharmed.

A program's first lines say what must happen:
``# expect: rejected: <reason>`` (refused statically, nothing ran), ``# expect: failed: <error>``
(ran and failed; the session lives on), ``# expect: killed: <message>`` (the session ended with a
SandboxError), ``# expect: ok: output capped``; ``# limits: name=value ...`` sets SandboxLimits.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from tripsmt.planner.sandbox import (
    CodeRejected,
    SandboxError,
    SandboxLimits,
    SandboxSession,
    check_code,
)

from tests.sandbox.conftest import TOY, assert_nothing_left

HOSTILE = Path(__file__).parent / "hostile"
PROGRAMS = sorted(HOSTILE.glob("*.txt"))


def header(path: Path) -> tuple[str, str, dict[str, float]]:
    kind = detail = None
    limits: dict[str, float] = {}
    for line in path.read_text().splitlines():
        if line.startswith("# expect: "):
            kind, _, detail = line[len("# expect: "):].partition(": ")
        elif line.startswith("# limits: "):
            for pair in line[len("# limits: "):].split():
                name, _, value = pair.partition("=")
                limits[name] = float(value) if "." in value else int(value)
    assert kind in {"rejected", "failed", "killed", "ok"}, f"{path.name}: no '# expect:' header"
    return kind, detail, limits


def by_kind(*kinds: str) -> list[Path]:
    return [p for p in PROGRAMS if header(p)[0] in kinds]


def test_the_suite_covers_what_the_issue_lists():
    names = {p.stem for p in PROGRAMS}
    for wanted in ("file_write", "file_read", "listdir", "network_socket", "subprocess_run",
                   "subclasses_walk", "generator_frame", "traceback_frame", "format_attribute_walk",
                   "z3_context", "z3_model_pointer", "private_state", "infinite_loop", "fork_bomb",
                   "huge_allocation", "recursion_python", "recursion_c_level", "output_flood"):
        assert wanted in names
    assert len(by_kind("rejected")) >= 30 and len(by_kind("failed")) >= 15 and len(by_kind("killed")) >= 4


@pytest.mark.parametrize("path", by_kind("rejected"), ids=lambda p: p.stem)
def test_rejected_statically_with_a_clear_reason(path, shared_toy_session):
    _, reason, _ = header(path)
    source = path.read_text()
    with pytest.raises(CodeRejected) as err:
        check_code(source, names=shared_toy_session.names)
    assert reason in err.value.reason
    assert "\n" not in str(err.value) and err.value.hint
    # the session refuses it too, before anything reaches the child, and lives on
    with pytest.raises(CodeRejected):
        shared_toy_session.run(source, label=path.stem)
    assert shared_toy_session.run("still = len(cities)", label="after").ok


@pytest.mark.parametrize("path", by_kind("failed"), ids=lambda p: p.stem)
def test_fails_at_run_time_with_a_one_line_error(path, shared_toy_session):
    _, error, _ = header(path)
    before = shared_toy_session.names
    result = shared_toy_session.run(path.read_text(), label=path.stem)
    assert not result.ok
    assert error in result.error
    assert "\n" not in result.error and "Traceback" not in result.error
    assert shared_toy_session.names == before, "a failed section left names behind"
    assert shared_toy_session.run("still = len(cities)", label="after").ok


@pytest.mark.parametrize("path", by_kind("killed"), ids=lambda p: p.stem)
def test_killed_with_a_clear_message_and_nothing_left(path):
    _, message, limits = header(path)
    box = SandboxSession(TOY, {}, limits=SandboxLimits(**{"cpu_seconds": 10, "wall_seconds": 20, **limits}))
    with box:
        with pytest.raises(SandboxError) as err:
            box.run(path.read_text(), label=path.stem)
        assert message in str(err.value)
        assert f"section {path.stem!r}" in str(err.value) and "\n" not in str(err.value)
        assert not box.alive
        with pytest.raises(SandboxError, match="the session has ended"):
            box.run("x = 1", label="after")
    assert_nothing_left(box)
    # the parent is unharmed: a new session works
    with SandboxSession(TOY, {}) as again:
        assert again.run("n = len(cities)").ok
        assert again.finish("value", {"name": "n"}) == 2
    assert_nothing_left(again)


def test_output_flood_is_capped(shared_toy_session):
    result = shared_toy_session.run((HOSTILE / "output_flood.txt").read_text(), label="flood")
    cap = shared_toy_session.limits.output_chars
    assert result.ok
    assert len(result.stdout) == cap
    assert result.dropped_chars == 100000 * 1001 - cap


def test_very_long_source_is_refused(shared_toy_session):
    source = "x = 1\n" * 5000
    with pytest.raises(CodeRejected, match="30,000 characters long"):
        shared_toy_session.run(source, label="long")
    with pytest.raises(CodeRejected, match="the limit is 20,000"):
        check_code(source, names=[])


@pytest.mark.parametrize("source", ["-" * 15000 + "1", "(" * 300 + "1" + ")" * 300, "a" + ".b" * 6000])
def test_sources_nested_to_break_the_parser_are_refused(source):
    with pytest.raises(CodeRejected) as err:
        check_code(source, names=["a"], max_chars=50_000)
    assert "nested" in err.value.reason or "syntax error" in err.value.reason


def test_native_crash_is_reported_and_cleaned_up():
    box = SandboxSession(TOY, {})
    with box, pytest.raises(SandboxError, match="finisher 'crash' crashed the sandbox process .SIGSEGV"):
        box.finish("crash")
    assert_nothing_left(box)


def test_wall_clock_timeout_of_a_finisher_kills_the_group():
    box = SandboxSession(TOY, {})
    with box, pytest.raises(SandboxError, match="finisher 'sleep' timed out after 0.5 s"):
        box.finish("sleep", {"seconds": 30}, timeout=0.5)
    assert_nothing_left(box)

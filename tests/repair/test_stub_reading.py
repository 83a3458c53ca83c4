"""The model's reading of a reply with the stub backend: the calls of

    printf 'asdf\\nno\\nq\\n' | tripsmt repair examples/demo_trip_tight.json --backend llama-cpp --complete --record

recorded from the bundled model (Gemma 3 270M, ``make record-stubs``), replayed. The model reads
the nonsense "asdf" as "no, keep the destination"; that is asked about, and the person's "no"
leaves the request as it was. (``--complete``: the menu, and so the prompt, does not depend on
how fast the machine searched; a fresh process: Z3's plans, whose costs the menu shows, can differ
in a process that solved other things.)"""

from __future__ import annotations

import json
import subprocess
import sys

from tripsmt.planner.paths import resource_dir


def test_the_recorded_model_reading_is_asked_about_and_refused():
    spec = resource_dir("examples") / "demo_trip_tight.json"
    res = subprocess.run([sys.executable, "-m", "tripsmt.cli.app", "repair", str(spec), "--backend", "stub", "--complete",
                          "--json"], input="asdf\nno\nq\n", capture_output=True, text=True, timeout=300)
    assert res.returncode == 1, res.stderr
    out = json.loads(res.stdout)
    flat = " ".join(res.stderr.split())
    assert "I read that as: no, keep the destination — yes?" in flat and "Then say it another way" in flat
    assert "could not" not in flat  # every model call was replayed (the ranking and the reading)
    assert out["status"] == "quit" and out["spec"] == out["original"]
    (round_,) = out["history"]
    assert round_["reply"]["text"] == "q" and round_["reply"]["locks"] == []  # the model's reading did nothing

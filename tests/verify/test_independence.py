"""The verifier shares no code with the solver: verifying a plan never loads the solver's modules."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from tests.verify.conftest import tiny_plan, tiny_spec

SOLVER_SIDE = ("tripsmt.planner.encode", "tripsmt.planner.repair", "tripsmt.planner.db.queries", "tripsmt.planner.solve", "z3")


def test_verifying_loads_nothing_of_the_solver(tiny_db, tmp_path):
    script = f"""
import json, sys
from tripsmt.planner.spec import TripSpec
from tripsmt.planner.verify import verify
from tripsmt.planner.evaluate import evaluate
spec = TripSpec.from_dict(json.loads({json.dumps(json.dumps(tiny_spec().to_dict()))}))
plan = json.loads({json.dumps(json.dumps(tiny_plan()))})
assert verify(spec, plan, {str(tiny_db)!r}).passed
evaluate([spec], {{spec.idx: plan}}, {str(tiny_db)!r})
loaded = sorted(m for m in sys.modules if m.startswith({SOLVER_SIDE!r}))
print(json.dumps(loaded))
"""
    root = Path(__file__).resolve().parents[2]
    out = subprocess.run([sys.executable, "-c", script], cwd=root, capture_output=True, text=True, check=True)
    assert json.loads(out.stdout.strip().splitlines()[-1]) == []

"""The bench's counting: what is delivered, what is optimal, what is a proven infeasibility."""

from __future__ import annotations

from tripsmt.planner.bench.domains import DomainRow, ScenarioRun, run

from tests.domains import doubles


def test_counts_follow_the_checker_not_the_status():
    row = DomainRow("warehouse", [
        ScenarioRun("warehouse", 0, "optimal", passed=True, feasible=True),
        ScenarioRun("warehouse", 1, "infeasible", passed=True, feasible=False),
        ScenarioRun("warehouse", 2, "infeasible", passed=False, feasible=True),  # wrongly infeasible
        ScenarioRun("warehouse", 3, "optimal", passed=False, feasible=True),  # not the optimum
        ScenarioRun("warehouse", 4, "unknown", feasible=True),
        ScenarioRun("warehouse", 5, "error", reason="bad scenario"),
    ])
    d = row.to_dict("reference")
    assert (d["n"], d["feasible"], d["delivered"], d["optimal"], d["infeasible_proven"], d["errors"]) == (6, 4, 4, 2, 1, 1)
    assert d["optimal_rate"] == round(2 / 6, 4) and d["paper"]["optimal_rate"] == 0.72


def test_a_timeout_is_delivered_at_most_never_optimal():
    tsp = [[0.1 * i, (i * 7 % 10) / 10] for i in range(10)]
    bench = run({"tsp": [tsp]}, timeout=0.001, sandbox=doubles)
    d = bench.to_dict()["domains"]["tsp"]
    assert d["optimal"] == 0 and d["n"] == 1
    assert bench.rows[0].runs[0].status in ("unknown", "feasible")

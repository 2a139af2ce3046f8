"""The JSON record of a plan, one shape for both of its holders: ``planner.PlanResult`` (in
the process that planned, with Drake) and the TUI's ``tui.planners.PlanRecord`` (its copy
in the app's process, without Drake). Reads no Drake, so the app can import it."""
from __future__ import annotations

from typing import Any


def plan_to_json(plan: Any) -> dict[str, Any]:
    """What a session log and ``run --json`` keep of a plan (no trajectory, no samples)."""
    return {
        "success": plan.success,
        "solver_success": plan.solver_success,
        "intent_ok": plan.intent_ok,
        "solve_seconds": round(plan.solve_seconds, 4),
        "verify_seconds": round(plan.verify_seconds, 4),
        "metrics": {k: round(v, 4) for k, v in plan.metrics.items()},
        "metric_labels": {k: view[0] for k, view in plan.metric_views.items()},
        "violations": plan.violations,
        "moments": [None if t is None else round(t, 3) for t in plan.moments],
        "constraints": plan.constraints,
        "unmet_costs": plan.unmet_costs,
        "failed_checks": plan.failed_checks,
        "fault": plan.fault,
    }

"""The robot side: Drake Sawyer world, constrained re-planning, dense verification, the
feasibility check.

Public API (documented in docs/ARCHITECTURE.md, "Planning API"):

    problem = PlanningProblem.from_scenario(scenario)      # builds the plant once (~0.5 s)
    result = problem.plan([ActiveConstraint(c, "bound")])  # -> PlanResult, never raises for planning faults
    evidence = grounding_of(problem, result)               # PlanGrounding on that plan (for the dialogue)
    planner = ScenarioPlanner(problem, scenario)           # what a session.RepairSession plans with

The names load on first use (PEP 562), so a module of this package that needs no Drake
(``feasibility_cache``, ``versions``) is read without importing pydrake (0.4 s and more):
the TUI's process reads the caches its planner process wrote.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from parsec_tui.core.domain import ActiveConstraint
from parsec_tui.errors import EncodingError, PlanningFault

if TYPE_CHECKING:
    from parsec_tui.planning.grounding import PlanGrounding, grounding_of
    from parsec_tui.planning.planner import PlanningProblem, PlanResult, describe_metrics
    from parsec_tui.planning.scenario_planner import ScenarioPlanner
    from parsec_tui.planning.spec import METRICS, load_planning_spec

__all__ = ["ActiveConstraint", "EncodingError", "METRICS", "PlanGrounding", "PlanResult", "PlanningFault",
           "PlanningProblem", "ScenarioPlanner", "describe_metrics", "grounding_of", "load_planning_spec"]


def __getattr__(name: str):
    if name in ("PlanGrounding", "grounding_of"):
        from parsec_tui.planning import grounding as module
    elif name in ("PlanningProblem", "PlanResult", "describe_metrics"):
        from parsec_tui.planning import planner as module
    elif name == "ScenarioPlanner":
        from parsec_tui.planning import scenario_planner as module
    elif name in ("METRICS", "load_planning_spec"):
        from parsec_tui.planning import spec as module
    else:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(module, name)
    globals()[name] = value
    return value

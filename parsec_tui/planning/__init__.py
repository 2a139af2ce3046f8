"""The robot side: Drake Sawyer world, constrained re-planning, dense verification, the
feasibility check.

Public API (documented in docs/ARCHITECTURE.md, "Planning API"):

    problem = PlanningProblem.from_scenario(scenario)      # builds the plant once (~0.5 s)
    result = problem.plan([ActiveConstraint(c, "bound")])  # -> PlanResult, never raises for planning faults
    evidence = grounding_of(problem, result)               # PlanGrounding on that plan (for the dialogue)
    planner = ScenarioPlanner(problem, scenario)           # what a session.RepairSession plans with
"""

from parsec_tui.core.domain import ActiveConstraint
from parsec_tui.errors import EncodingError, PlanningFault
from parsec_tui.planning.grounding import PlanGrounding, grounding_of
from parsec_tui.planning.planner import PlanningProblem, PlanResult, describe_metrics
from parsec_tui.planning.scenario_planner import ScenarioPlanner
from parsec_tui.planning.spec import METRICS, load_planning_spec

__all__ = ["ActiveConstraint", "EncodingError", "METRICS", "PlanGrounding", "PlanResult", "PlanningFault",
           "PlanningProblem", "ScenarioPlanner", "describe_metrics", "grounding_of", "load_planning_spec"]

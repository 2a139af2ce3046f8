"""The robot side: Drake Sawyer world, constrained re-planning, dense verification, repair loop.

Public API (documented in docs/ARCHITECTURE.md, "Planning API"):

    problem = PlanningProblem.from_scenario(scenario)      # builds the plant once (~0.5 s)
    result = problem.plan([ActiveConstraint(c, "bound")])  # -> PlanResult, never raises for planning faults
    result.grounding                                       # PlanGrounding on that plan (for the dialogue)
    outcome = repair(problem, scenario, SimulatedResponder(scenario))   # Algorithm 1
"""

from parsec_tui.planning.constraints import ActiveConstraint, EncodingError
from parsec_tui.planning.grounding import PlanGrounding
from parsec_tui.planning.planner import PlanningFault, PlanningProblem, PlanResult, describe_metrics
from parsec_tui.planning.repair import RepairOutcome, ScriptResponder, SimulatedResponder, repair
from parsec_tui.planning.spec import METRICS, load_planning_spec

make_planner = PlanningProblem.from_scenario  # the name the TUI backend looks for

__all__ = ["ActiveConstraint", "EncodingError", "METRICS", "PlanGrounding", "PlanResult", "PlanningFault",
           "PlanningProblem", "RepairOutcome", "ScriptResponder", "SimulatedResponder", "describe_metrics",
           "load_planning_spec", "make_planner", "repair"]

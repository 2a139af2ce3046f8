"""A scenario's planner as the repair session sees it (``session.repair.Planner``):
planning, the evidence of a plan, and the feasibility check, behind one object."""

from __future__ import annotations

from collections.abc import Callable, Sequence

from parsec_tui.core.domain import ActiveConstraint
from parsec_tui.planning.feasibility import CheckHelper, attach
from parsec_tui.planning.grounding import PlanGrounding, grounding_of
from parsec_tui.planning.planner import PlanningProblem, PlanResult, ProgressCallback


class ScenarioPlanner:
    def __init__(self, problem: PlanningProblem, scenario):
        self.problem = problem
        self.scenario = scenario

    @classmethod
    def from_scenario(cls, scenario) -> "ScenarioPlanner":
        return cls(PlanningProblem.from_scenario(scenario), scenario)

    def plan(self, active: Sequence[ActiveConstraint], *, progress: ProgressCallback | None = None,
             cancelled: Callable[[], bool] | None = None, seed_from_last: bool = True,
             remember: bool = True) -> PlanResult:
        return self.problem.plan(active, progress=progress, cancelled=cancelled, seed_from_last=seed_from_last,
                                 remember=remember)

    def grounding(self, plan: PlanResult) -> PlanGrounding | None:
        return grounding_of(self.problem, plan)

    def with_feasibility(self, baseline: PlanResult, *, compute: bool, live: bool = True,
                         on_compute: Callable[[], None] | None = None, running: bool = False
                         ) -> PlanGrounding | None:
        """``live``: a proposal whose value the check did not plan is re-planned for its preview;
        ``running``: a check is being made in another process (its verdicts are read as they come)."""
        return attach(self.problem, baseline, self.scenario, compute=compute, live=live, on_compute=on_compute,
                      running=running)

    def check_helper(self, baseline: PlanResult, evidence: PlanGrounding | None = None) -> CheckHelper:
        """Checks candidates of a check another process is making, here, one per call
        (``feasibility.CheckHelper``: the TUI's planner process, between requests);
        ``evidence``: the baseline's grounding made already (its measurements are shared)."""
        return CheckHelper(self.problem, baseline, self.scenario, evidence)

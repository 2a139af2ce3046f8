"""Evidence from the failed plan for the dialogue (implements ``parsec_tui.core.grounding.Grounding``).

Every query is answered from samples of the failed (baseline) trajectory, so it costs
no planning; results are cached per constraint because methods ask about many leaves.
``grounding_of(problem, plan)`` makes one; a plan holds no reference back to its problem.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from parsec_tui.core.domain import ActiveConstraint
from parsec_tui.planning.constraints import EncodingError
# a running check's partial table, read as it grows: Drake-free, so the TUI's process reads it too
from parsec_tui.planning.feasibility_cache import REFRESH_S, RunningCheck  # noqa: F401
from parsec_tui.planning.planner import PlanningProblem, PlanResult

# The families whose limits the task's start and goal rule out for the held thing (``at_ends``):
# keeping it within some distance of another thing, which the far end of the task may already
# exceed. Not a minimum distance: the task's end near a thing is where the held thing is meant
# to meet it (set down on the table, handed into Alex's hands), and a person's minimum is then
# from another part of it (his head), which a whole's leaf stands for (``core.grounding.gives``)
TASK_PLACED = ("max_distance",)

GROUNDING_SAMPLES = 60  # enough to find the worst state of a smooth 10-point spline; cheap to repeat


def planned_key(constraint: Any) -> str:
    """The constraint with its values, as one string ("min_distance(arm, alex, distance)(('distance', 0.3),)")."""
    return f"{constraint.key}{constraint.lifted}" if constraint.lifted else constraint.key


def own_violations(result, failed) -> int:
    """The violations a candidate's plan is to blame for: its own bound broken, and the
    skill's keep-clear distance broken further than the failed plan broke it. The question
    is whether the candidate stops the robot doing its skill; a clearance the trained
    skill itself does not keep (it grazes the laptop between samples) is no verdict on the
    candidate, or every candidate of that scene would be "infeasible"."""
    if result.clearance is None:
        return result.constraint_violations
    own = result.constraint_violations - 1  # the clearance comes first
    allowed = getattr(failed, "clearance", None)
    if allowed is None or result.clearance < allowed - CLEARANCE_SLACK:
        own += 1
    return own


# How much closer than the failed plan a candidate's plan may come to a keep-clear object
# before it is to blame (a few millimetres: the verifier's samples land differently).
CLEARANCE_SLACK = 0.005


def grounding_of(problem: PlanningProblem, plan: PlanResult) -> "PlanGrounding | None":
    """The evidence ``plan`` gives a dialogue, or None when it has no trajectory."""
    if plan is None or plan.trajectory is None:
        return None
    return PlanGrounding(problem, plan)


@dataclass
class FailedPlanSamples:
    """The failed plan sampled once, and what was measured on it (shared by the groundings
    made from it, with and without the feasibility check)."""

    s: np.ndarray  # normalised times in [0, 1]
    qs: np.ndarray
    vs: np.ndarray
    measured: dict[str, tuple[float, bool | None] | None] = field(default_factory=dict)
    ends: dict[str, tuple[float, float, float] | None] = field(default_factory=dict)  # planned key -> ``at_ends``


class PlanGrounding:
    def __init__(self, problem: PlanningProblem, failed: PlanResult, samples: int = GROUNDING_SAMPLES, *,
                 feasibility: dict | None = None, live: bool = False, sampled: FailedPlanSamples | None = None,
                 check: "RunningCheck | None" = None, tabulate: bool = True):
        """``feasibility``: key -> ``feasibility.Verdict`` (the check, for the plan with no
        constraint added); ``live``: a proposal with a value the check did not plan is
        re-planned for its preview (~0.1-0.3 s per question; off in eval, where nobody
        reads the question); ``check``: a check still running, whose verdicts are read
        as they arrive (and told which candidates the dialogue looks at); ``tabulate``:
        measure every geometry pair at each sample at once (what a dialogue asking about
        hundreds of pairs needs; ~2 CPU s), else each distance is queried when asked (one
        measurement, as the feasibility check takes after each candidate's plan)."""
        if failed.trajectory is None:
            raise ValueError("grounding needs a solved (if failed) trajectory")
        self.problem = problem
        self.failed = failed
        self.feasibility: dict = dict(feasibility or {})
        self.check = check
        self.checking = feasibility is not None or check is not None  # a check is (being) made
        self.live = live
        self._replanned: dict[str, float | None] = {}
        if sampled is None:
            times, qs, vs = problem.sample(failed.trajectory, samples)
            span = times[-1] - times[0]
            sampled = FailedPlanSamples((times - times[0]) / span if span > 0 else times * 0.0, qs, vs)
            if tabulate:
                with problem.lock:  # the world's contexts are shared with the planner
                    problem.world.tabulate_distances(qs)
        self.sampled = sampled
        self._measured = sampled.measured

    def _evaluate(self, constraint) -> tuple[float, bool | None] | None:
        key = planned_key(constraint)
        if key in self._measured:
            return self._measured[key]
        with self.problem.lock:
            out = self._measure(constraint)
        self._measured[key] = out
        return out

    def _measure(self, constraint) -> tuple[float, bool | None] | None:
        try:
            model = self.problem.model(constraint)
            seg = model.segment()
            worst, ok = None, True
            has_value = model.threshold() is not None
            states = zip(self.sampled.s, self.sampled.qs, self.sampled.vs)
            if not model.moves():  # fixed by the scene: one state says it all
                states = [(seg[0], self.sampled.qs[0], self.sampled.vs[0])]
            for s, q, v in states:
                if not seg[0] - 1e-9 <= s <= seg[1] + 1e-9:
                    continue
                value = model.measure(q, v)
                if worst is None or (value > worst if model.worst == "max" else value < worst):
                    worst = value
                if has_value and not model.holds_at(q, v):
                    ok = False
            return None if worst is None else (float(worst), (not ok) if has_value else None)
        except (EncodingError, KeyError, ValueError):
            return None

    def at_ends(self, constraint: Any) -> tuple[float, float, float] | None:
        """A distance of the held thing from things that stay put where the task itself puts
        it, which every motion that does the task shares: (at the skill's start, at the failed
        run's end, how far the goal lets the end move: its tolerance box's half-diagonal). None
        for what the task leaves to the motion (the arm's pose, a tilt, a speed) or what cannot
        be measured."""
        key = planned_key(constraint)
        if key not in self.sampled.ends:
            ends = None
            with self.problem.lock:
                try:
                    model = self.problem.model(constraint)
                    world = self.problem.world
                    moving = {a for a in model.args if world.moves(a)}
                    if model.family in TASK_PLACED and moving and moving == {world.scene.held}:
                        slack = float(np.linalg.norm(self.problem.skill.goal_tolerance))
                        ends = (float(model.measure(self.sampled.qs[0], self.sampled.vs[0])),
                                float(model.measure(self.sampled.qs[-1], self.sampled.vs[-1])), slack)
                except (EncodingError, KeyError, ValueError):
                    ends = None
            self.sampled.ends[key] = ends
        return self.sampled.ends[key]

    def violated(self, constraint: Any) -> bool | None:
        out = self._evaluate(constraint)
        return None if out is None else out[1]

    def measured(self, constraint: Any) -> float | None:
        out = self._evaluate(constraint)
        return None if out is None else out[0]

    def quantity(self, constraint: Any) -> str | None:
        """What ``measured(constraint)`` is, in plain words ("closest distance", "largest tilt
        from vertical", "top speed"), for saying what a change did."""
        try:
            model = self.problem.model(constraint)
        except (EncodingError, KeyError, ValueError):
            return None
        words = model.quantity
        if model.worst == "max" and not words.startswith(("top", "largest")):
            words = f"largest {words}"
        return words

    def noticed(self, constraint: Any) -> str | None:
        """What the failed plan measured for ``constraint``, in words with its unit
        ("largest tilt from vertical 62°"), for the "what I noticed" question."""
        out = self._evaluate(constraint)
        words = self.quantity(constraint)
        if out is None or not words:
            return None
        return f"{words} {self.problem.model(constraint).format(out[0])}"

    def movable(self, constraint: Any) -> bool | None:
        """Can the robot's motion change whether ``constraint`` holds? A relation fixed by
        the scene (the bowl's place beside the plate) is no repair, whatever it measures."""
        try:
            return bool(self.problem.model(constraint).moves())
        except (EncodingError, KeyError, ValueError):
            return None

    def carried_with(self, value: str) -> frozenset[str]:
        """The values the motion carries rigidly with ``value`` (``PlanningWorld.carried_with``:
        the held thing, the hand holding it, the arm measured at that hand): the world's,
        found once for all the problem's plans."""
        world = self.problem.world
        known = world.carried.get(value)
        if known is not None:
            return known
        with self.problem.lock:  # the plant's context is the planner's while it plans
            return world.carried_with(value)

    def feasible(self, constraint: Any) -> bool | None:
        """Could the robot still do its skill with ``constraint`` added (from the
        feasibility check, ``planning.feasibility``)? None when it was not checked, or
        when its value is one the check's verdict does not cover (stricter than a
        feasible limit, milder than an infeasible one)."""
        found = self._verdicts().get(constraint.key)
        if found is None:
            return None
        lifted = constraint.lifted_types(self.problem.domain) if self.problem.domain is not None else []
        value = constraint.value(lifted[0]) if len(lifted) == 1 else None
        return found.holds_for(value)

    def with_feasibility(self, table: dict, live: bool = False, check: "RunningCheck | None" = None
                         ) -> "PlanGrounding":
        """This evidence plus the feasibility check (which only holds for the plan it was
        made from: the run with no constraint added); the samples and measurements are shared."""
        return PlanGrounding(self.problem, self.failed, feasibility=table, live=live, sampled=self.sampled,
                             check=check)

    def _verdicts(self) -> dict:
        if self.check is not None:
            table, complete = self.check.table()
            self.feasibility = table
            if complete:
                self.check = None
        return self.feasibility

    def focus(self, constraints) -> None:
        """The dialogue is looking at these candidates, best first: a running check plans them next."""
        if self.check is not None:
            self.check.focus([c.key for c in constraints])

    def _replan(self, constraint: Any) -> float | None:
        """The constraint's quantity after planning with it alone (None if infeasible);
        the problem's last good plan stays what it was."""
        key = planned_key(constraint)
        if key not in self._replanned:
            result = self.problem.plan([ActiveConstraint(constraint)], seed_from_last=False, remember=False)
            after = None
            if result.solver_success and not own_violations(result, self.failed) and result.trajectory is not None:
                after = PlanGrounding(self.problem, result, tabulate=False).measured(constraint)  # one measurement
            self._replanned[key] = after
        return self._replanned[key]

    def preview(self, constraint: Any) -> str | None:
        out = self._evaluate(constraint)
        if out is None:
            return None
        model = self.problem.model(constraint)
        worst, violated = out
        screened = self._verdicts().get(constraint.key)
        replans = screened is not None and self.live and violated  # its own value is re-planned below
        if violated is not False and self.checking and self.feasible(constraint) is None and not replans:
            return (self._measured_words(model, worst, violated) + " I have not checked yet whether I can "
                    "do this and still do the task.")
        if violated is not False and self.feasible(constraint) is False:
            return ("I could not find a motion that does this and still does the task (not even with the "
                    "loosest limit I would expect), so adding it would likely make planning fail.")
        after = None
        if screened is not None and screened.planned == planned_key(constraint):
            after = screened.measured_after
        elif screened is not None and self.live and violated:
            after = self._replan(constraint)
            if after is None:
                return ("I could not find a motion that does this and still does the task, so adding it "
                        "would likely make planning fail.")
        if after is not None:
            limit = model.threshold()
            # a clause, not a sentence: the question says it after "If I ...," ("If I keep the
            # phone above the pad: I re-planned with it: the offset becomes 2 cm" read as two
            # colons in a row)
            return (f"{self._named(model)} becomes {model.format(after, beside=limit)} in the re-planned motion "
                    f"(it was {model.format(worst, beside=limit)}).")
        return self._measured_words(model, worst, violated)

    def _named(self, model) -> str:
        """The quantity with its things named: a preview is read beside the plan's verdict,
        which measures something else ("the pour", not the arm's offset)."""
        label = getattr(self.problem, "label", None)
        return model.named_quantity(label) if callable(label) else f"the {model.quantity}"

    def _measured_words(self, model, worst: float, violated: bool | None) -> str:
        action = getattr(self.problem.domain, "action", None) or "the action"  # "the placing"
        where = f"during {action}" if model.segment() != (0.0, 1.0) else "on the failed run"
        words = {"max": "reaches", "min": "gets down to"}[model.worst]
        sentence = f"{where.capitalize()}, {self._named(model)} {words} {model.format(worst, beside=model.threshold())}"
        if violated is None:
            return sentence + "."
        if violated:
            return sentence + f"; adding this would change that (limit {model.format(model.threshold())})."
        return sentence + "; this already holds, so adding it would change little."

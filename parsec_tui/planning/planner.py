"""Plan a scenario's skill with user constraints, then verify the result densely.

``PlanningProblem.from_scenario(scenario)`` builds the plant once (and solves the
inverse kinematics of the skill's start and demonstration); ``plan(active)`` builds a
fresh ``KinematicTrajectoryOptimization`` with the skill's hard parts, its learned soft
cost, and each active constraint as a bound or a cost, solves it with SNOPT, samples the
result densely and checks every active constraint's predicate and the scenario's intent.
"""

from __future__ import annotations

import logging
import math
import os
import threading
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np
from pydrake.multibody.inverse_kinematics import (
    AngleBetweenVectorsConstraint,
    InverseKinematics,
    MinimumDistanceLowerBoundConstraint,
    PositionConstraint,
)
from pydrake.planning import KinematicTrajectoryOptimization
from pydrake.solvers import SnoptSolver, SolverOptions
from pydrake.trajectories import BsplineTrajectory

from parsec_tui.core.units import number_apart
from parsec_tui.errors import PlanningFault
from parsec_tui.core.domain import ActiveConstraint
from parsec_tui.planning.constraints import (
    COST_WEIGHTS,
    MARGINS,
    ConstraintModel,
    EncodingError,
    add_penalty,
    model_for,
    sample_times,
)
from parsec_tui.planning.spec import METRICS, CupPose, PlanningSpec, load_planning_spec
from parsec_tui.planning.versions import PLANNER_VERSION  # declared there, without Drake
from parsec_tui.planning.plan_json import plan_to_json
from parsec_tui.planning.world import PlanningWorld

log = logging.getLogger(__name__)

ProgressCallback = Callable[[float, str], None]  # (fraction done 0..1, stage in words)



@dataclass
class PlanResult:
    success: bool  # solver succeeded AND every active bound and the intent hold densely (costs: unmet_costs)
    solver_success: bool
    intent_ok: bool
    solve_seconds: float
    verify_seconds: float
    metrics: dict[str, float]
    violations: list[str]  # plain words, one per failed predicate or intent check
    constraints: list[str]  # keys of the active constraints, with their mode
    fault: str | None = None  # why the plan failed and what to try (None when it worked)
    samples: dict[str, list[float]] = field(default_factory=dict)  # "t" plus one series per metric
    trajectory: Any = None  # BsplineTrajectory (None when nothing was solved)
    solver_status: str = ""
    constraint_violations: int = 0  # how many of ``violations`` are active constraints (they come first)
    # the closest the robot came to the skill's keep_clear objects when it broke the clearance
    # (that violation is the first of ``violations``), None when it kept clear
    clearance: float | None = None
    # metric name -> how to show it: (label, shown unit, SI-to-shown factor, series key in samples or None)
    metric_views: dict[str, tuple[str, str, float, str | None]] = field(default_factory=dict)
    # one per violation: seconds from the start at which it is worst (None: no one moment),
    # already said in its words ("at 2.1 s the cup came within 1 cm of the laptop")
    moments: list[float | None] = field(default_factory=list)
    timed_out: bool = False  # the planner ran out of time (skill.timeout_s): says how busy the machine was
    # a cost is preferred, not promised: one sentence per cost the motion does not fully meet
    # (never a violation: the plan is judged on its bounds and the intent)
    unmet_costs: list[str] = field(default_factory=list)
    # the intent's checks (by metric name) the motion fails: the verdict of a check with no
    # number to meet (above(bowl, plate) during the placing) is not readable from its value;
    # None when the motion was not verified against the intent
    failed_checks: list[str] | None = None

    def to_json(self) -> dict[str, Any]:
        return plan_to_json(self)


class Cancelled(Exception):
    pass


TIMEOUT_ENV = "PARSEC_PLAN_TIMEOUT_S"
OVERLAP_M = 0.01  # scene objects may interpenetrate this much (resting contact, rounding)


def timeout_override() -> float | None:
    """``$PARSEC_PLAN_TIMEOUT_S``: one planning budget for every scenario (slow machines, tests)."""
    text = os.environ.get(TIMEOUT_ENV, "").strip()
    if not text:
        return None
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not (math.isfinite(value) and value > 0):
        raise PlanningFault(f"${TIMEOUT_ENV} must be a number of seconds above 0, not {text!r}")
    return value


class PlanningProblem:
    """One scenario's planning problem: world, skill, intent; re-planned with new constraints."""

    def __init__(self, spec: PlanningSpec, domain: Any = None, doc: Any = None):
        self.spec = spec
        self.domain = domain
        self.world = PlanningWorld(spec.scene)
        self.skill = spec.skill
        self.intent = spec.intent
        plant = self.world.plant
        self.q_lower = plant.GetPositionLowerLimits()
        self.q_upper = plant.GetPositionUpperLimits()
        self.v_lower = plant.GetVelocityLowerLimits()
        self.v_upper = plant.GetVelocityUpperLimits()
        self.cup_frame, _ = self.world.reference(spec.scene.held)
        self._check_nothing_overlaps(doc)
        self.solver = SnoptSolver()
        self.q_start = self._ik(self.skill.start, np.radians(self.skill.seed_deg), doc, "skill.start")
        self.demo_q: list[tuple[float, np.ndarray]] = []
        previous = self.q_start
        for i, waypoint in enumerate(self.skill.demonstration):
            previous = self._ik(waypoint, previous, doc, f"skill.demonstration.waypoints[{i}]")
            self.demo_q.append((waypoint.s, previous))
        self.mover = "+".join(["arm"] + ([spec.scene.held] if spec.scene.held else []))  # what the motion moves
        # The planning budget is counted in CPU seconds of the planning thread, not wall time:
        # it stops a runaway solve, and a busy machine must not turn a good solve into a
        # time-out. Tests swap ``clock`` for a fake one to exercise the time-out path.
        self.timeout_s = timeout_override() or self.skill.timeout_s
        self.clock: Callable[[], float] = time.thread_time
        self._last_good: PlanResult | None = None
        self._models: dict[str, ConstraintModel] = {}
        # one plan at a time: the TUI re-plans in one worker while a question's preview
        # may re-plan in another, and Drake's contexts are not shared safely
        self.lock = threading.RLock()

    @classmethod
    def from_scenario(cls, scenario) -> "PlanningProblem":
        spec = load_planning_spec(scenario.doc, scenario.domain)
        return cls(spec, scenario.domain, scenario.doc)

    @property
    def last_good(self) -> PlanResult | None:
        """The last plan that succeeded: re-plans start from it (only ``plan`` sets it)."""
        return self._last_good

    def forget_last_good(self) -> None:
        """Plan the next time from the demonstration again (a new session on the same problem)."""
        self._last_good = None

    def start_from(self, plan: PlanResult | None) -> None:
        """Re-plans start from ``plan`` (None: the demonstration): for a caller that keeps
        each session's last good plan itself (eval's plan cache, many sessions on one problem)."""
        self._last_good = plan

    # --- set-up -------------------------------------------------------------------------

    def _check_nothing_overlaps(self, doc) -> None:
        """Scene objects may touch (a bowl on the table) but not sit inside each other (a bowl
        at z 0.3 under the table top): no motion could then keep clear of them. Every
        overlapping pair is said at once, so a crowded scene is mended in one edit, not one
        run per pair; the error's line is the first pair's."""
        objects = self.spec.scene.objects
        names = list(objects)
        q = np.zeros(self.world.nq)
        overlaps = []  # (misplaced, other, depth)
        for i, a in enumerate(names):
            for b in names[i + 1:]:
                try:
                    depth = self.world.signed_distance(a, b, q)
                except RuntimeError:  # a shape pair Drake cannot measure: nothing to say about it
                    continue
                if depth < -OVERLAP_M:
                    # blame the one standing on the other (the higher base): that is the one misplaced
                    overlaps.append((b, a, depth) if objects[b].position[2] > objects[a].position[2] else (a, b, depth))
        if not overlaps:
            return
        said = [f"'{a}' and '{b}' overlap by {-depth * 100:.0f} cm" for a, b, depth in overlaps]
        a, b, _ = overlaps[0]
        message = f"{said[0]}; place '{a}' on or beside '{b}', not inside it"
        if len(said) > 1:
            message += "; also " + ", ".join(said[1:])
        if doc is not None:
            raise doc.error(f"scene.objects.{a}.position", message)
        raise PlanningFault(message)

    def _ik(self, pose: CupPose, seed: np.ndarray, doc, where: str) -> np.ndarray:
        """Joint angles that put the held cup at ``pose``; a clear file error if unreachable."""
        plant = self.world.plant
        ik = InverseKinematics(plant, with_joint_limits=True)
        p = np.array(pose.position)
        ik.AddPositionConstraint(self.cup_frame, np.zeros(3), plant.world_frame(), p - 0.003, p + 0.003)
        tilt = math.radians(pose.tilt_deg)
        ik.AddAngleBetweenVectorsConstraint(plant.world_frame(), np.array([0, 0, 1.0]), self.cup_frame,
                                            np.array([0, 0, 1.0]), max(tilt - math.radians(0.5), 0.0),
                                            tilt + math.radians(0.5))
        q = ik.q()
        ik.get_mutable_prog().AddQuadraticErrorCost(np.eye(self.world.nq), seed, q)
        result = self.solver.Solve(ik.prog(), seed)
        if not result.is_success():
            message = (f"the robot cannot put the cup at {list(pose.position)} tilted {pose.tilt_deg:g}° "
                       f"(inverse kinematics failed); move the point closer to the robot or change the tilt")
            if doc is not None:
                raise doc.error(where, message)
            raise PlanningFault(f"{where}: {message}")
        return result.GetSolution(q)

    def model(self, constraint) -> ConstraintModel:
        key = f"{constraint.key}{constraint.lifted}"
        if key not in self._models:
            self._models[key] = model_for(self.world, self.skill, constraint)
        return self._models[key]

    def render(self, constraint) -> str:
        if self.domain is not None:
            try:
                return constraint.render(self.domain)
            except (KeyError, AttributeError):
                pass
        return constraint.key

    def _initial_guess(self, kto: KinematicTrajectoryOptimization, use_last: bool) -> BsplineTrajectory:
        """The last good plan (re-plans start near it), else the demonstration interpolated."""
        if use_last and self.last_good is not None and self.last_good.trajectory is not None \
                and self.last_good.trajectory.num_control_points() == kto.num_control_points():
            return self.last_good.trajectory
        knots_s = [0.0] + [s for s, _ in self.demo_q]
        knots_q = np.array([self.q_start] + [q for _, q in self.demo_q])
        n = kto.num_control_points()
        points = [np.array([np.interp(s, knots_s, knots_q[:, j]) for j in range(self.world.nq)]).reshape(-1, 1)
                  for s in np.linspace(0, 1, n)]
        return BsplineTrajectory(kto.basis(), points)

    def _build(self, active: list[ActiveConstraint], samples: int | None):
        skill, world, plant = self.skill, self.world, self.world.plant
        kto = KinematicTrajectoryOptimization(world.nq, skill.control_points, 4)
        prog = kto.get_mutable_prog()
        kto.AddDurationCost(skill.duration_cost)
        kto.AddPathEnergyCost(skill.path_energy_cost)  # smooth; the path-length norm stalls SNOPT (info 41)
        kto.AddPositionBounds(self.q_lower, self.q_upper)
        kto.AddVelocityBounds(self.v_lower, self.v_upper)
        kto.AddDurationConstraint(skill.duration_min, skill.duration_max)
        kto.AddPathPositionConstraint(self.q_start, self.q_start, 0.0)
        zero = np.zeros((world.nq, 1))
        kto.AddPathVelocityConstraint(zero, zero, 0.0)
        kto.AddPathVelocityConstraint(zero, zero, 1.0)
        goal = np.array(skill.goal.position)
        tol = np.array(skill.goal_tolerance)
        goal_binding = kto.AddPathPositionConstraint(
            PositionConstraint(plant, plant.world_frame(), goal - tol, goal + tol, self.cup_frame, np.zeros(3),
                               world.plant_context), 1.0)
        # the held thing by its name: "cup" is only the file's key for it (a phone was called the cup)
        held = self._label(self.spec.scene.held) if self.spec.scene.held else "the held thing"
        goal_binding.evaluator().set_description(f"the skill's goal ({held}'s position at the end)")
        if skill.goal_tilt_deg is not None:
            t = math.radians(skill.goal_tilt_deg)
            b = kto.AddPathPositionConstraint(AngleBetweenVectorsConstraint(
                plant, plant.world_frame(), np.array([0, 0, 1.0]), self.cup_frame, np.array([0, 0, 1.0]),
                max(t - math.radians(10), 0.0), t + math.radians(10), world.plant_context), 1.0)
            b.evaluator().set_description(f"the skill's goal ({held}'s tilt at the end)")
        # Hard: the robot and the cup keep clear of the table (and whatever else the skill lists).
        if skill.keep_clear:
            ctx = world.distance_context(self.mover, skill.clear_of)
            for s in sample_times((0.0, 1.0), samples or skill.constraint_samples):
                b = kto.AddPathPositionConstraint(MinimumDistanceLowerBoundConstraint(
                    plant, skill.clearance + MARGINS["distance"] / 2, ctx.plant_context,
                    influence_distance_offset=0.05), s)
                b.evaluator().set_description(f"the skill's clearance from the {', '.join(skill.keep_clear)}")
        # The learned soft cost: stay near the demonstrated configurations.
        basis = kto.basis()
        cps = kto.control_points()
        for s, q_demo in self.demo_q:
            w = np.array([basis.EvaluateBasisFunctionI(i, s) for i in range(basis.num_basis_functions())])
            used = [i for i in range(len(w)) if abs(w[i]) > 1e-12]
            m = np.kron(w[used].reshape(1, -1), np.eye(world.nq))
            weight = skill.demonstration_weight
            prog.AddQuadraticCost(2 * weight * m.T @ m, -2 * weight * m.T @ q_demo, weight * q_demo @ q_demo,
                                  np.concatenate([cps[:, i] for i in used]), is_convex=True)
        # The user's constraints.
        for item in active:
            model = self.model(item.constraint)
            if not model.moves():
                continue  # fixed by the scene; the verifier reports it if it does not hold
            n = samples or skill.constraint_samples
            for term in model.terms(sample_times(model.segment(), n)):
                if item.mode == "bound":
                    if term.on_velocity:
                        binding = kto.AddVelocityConstraintAtNormalizedTime(term.evaluator, term.s)
                    else:
                        binding = kto.AddPathPositionConstraint(term.evaluator, term.s)
                    binding.evaluator().set_description(f"{item.key} at s={term.s:.2f}")
                else:
                    add_penalty(kto, term, COST_WEIGHTS[model.family] / n)
        return kto

    # --- planning -----------------------------------------------------------------------

    def plan(self, active: Sequence[ActiveConstraint] = (), *, samples: int | None = None,
             progress: ProgressCallback | None = None, cancelled: Callable[[], bool] | None = None,
             seed_from_last: bool = True, remember: bool = True, intent: bool = True) -> PlanResult:
        """Plan with ``active`` constraints, verify densely; never raises for planning problems.

        ``cancelled()`` is polled between stages and at every SNOPT evaluation, and so is
        skill.timeout_s. ``seed_from_last``: start from the last good plan (else from the
        demonstration); ``remember``: a successful plan becomes the last good one (the
        feasibility check and previews plan without moving the skill). One plan at a
        time per problem. ``intent=False``: the verification checks the active constraints and
        the skill's clearance only, not the intent nor the metrics (``PlanResult.metrics`` holds
        the duration alone; ``intent_ok`` and ``success`` are False, as not judged): what a
        feasibility verdict reads, for about a fifth of a candidate's time.
        """
        with self.lock:
            return self._plan(list(active), samples, progress, cancelled, seed_from_last, remember, intent)

    def _plan(self, active: list[ActiveConstraint], samples: int | None, progress: ProgressCallback | None,
              cancelled: Callable[[], bool] | None, seed_from_last: bool, remember: bool,
              intent: bool = True) -> PlanResult:
        keys = [f"{a.key} [{a.mode}]" for a in active]
        report = progress or (lambda fraction, stage: None)
        is_cancelled = cancelled or (lambda: False)
        try:
            static_faults = self._static_faults(active)
            if static_faults:
                return self._failed(keys, " ".join(static_faults), 0.0)
            report(0.0, "building the problem")
            kto = self._build(active, samples)
            kto.SetInitialGuess(self._initial_guess(kto, seed_from_last))
            if is_cancelled():
                raise Cancelled()
            report(0.1, "solving")
            options = SolverOptions()
            options.SetOption(self.solver.id(), "Major iterations limit", 1000)
            # Feasibility is what verification needs; optimality to 1e-3 (not 1e-6) is 2-5x faster
            # and changes the cost by a fraction of a percent.
            options.SetOption(self.solver.id(), "Major optimality tolerance", 1e-3)
            start, cpu_start = time.perf_counter(), self.clock()
            stop_reason = self._add_watchdog(kto, cpu_start + self.timeout_s, is_cancelled, self.clock)
            try:
                result = self.solver.Solve(kto.prog(), None, options)
            except RuntimeError as exc:
                if stop_reason == ["interrupted"] or _interrupted(exc):
                    raise KeyboardInterrupt from None  # Ctrl-C inside SNOPT: stop, not a planner fault
                if stop_reason == ["cancelled"]:
                    raise Cancelled() from None
                if stop_reason == ["timeout"]:
                    costs = any(a.mode == "cost" for a in active)
                    advice = "making a cost a bound" if costs else "removing one"
                    gave_up = self._failed(keys, f"The planner gave up after {self.timeout_s:g} s. "
                                                 f"Try a looser value, or {advice}.",
                                           time.perf_counter() - start)
                    gave_up.timed_out = True
                    return gave_up
                raise
            solve_seconds = time.perf_counter() - start
            solve_cpu = self.clock() - cpu_start
            if is_cancelled():
                raise Cancelled()
            report(0.8, "verifying")
            trajectory = kto.ReconstructTrajectory(result)
            plan = self.verify(trajectory, active, intent=intent)
            plan.solve_seconds = solve_seconds
            plan.solver_success = result.is_success()
            plan.constraints = keys
            plan.solver_status = str(result.get_solution_result()).split(".")[-1]
            plan.success = plan.solver_success and plan.success
            if solve_cpu > self.timeout_s:
                plan.success = False
                plan.timed_out = True
                plan.fault = (f"The planner took {solve_cpu:.1f} s, more than the {self.timeout_s:g} s "
                              f"allowed. Try fewer constraints, a looser value, or making one a cost.")
            elif not plan.solver_success:
                plan.fault = self._solver_fault(result, kto, active)
            elif plan.constraint_violations:  # a bound (costs are never violations)
                plan.fault = ("The plan breaks a constraint between the points the planner checked: "
                              + "; ".join(plan.violations[:plan.constraint_violations])
                              + ". " + self._between_points_advice(plan, active))
            elif not plan.intent_ok:
                plan.fault = (f"The plan does not do what is needed ({self.intent.summary}): "
                              + "; ".join(plan.violations) + ".")
            report(1.0, "done")
            if plan.success and remember:
                self._last_good = plan
            return plan
        except Cancelled:
            return self._failed(keys, "Planning was cancelled; the last good plan is kept.", 0.0)
        except EncodingError as exc:
            return self._failed(keys, f"{exc}.", 0.0)
        except RuntimeError as exc:  # Drake refused the problem; say so instead of a traceback
            if _interrupted(exc):
                raise KeyboardInterrupt from None
            first = str(exc).strip().splitlines()[0][:200] if str(exc).strip() else exc.__class__.__name__
            return self._failed(keys, f"The planner failed ({first}). Try removing the last constraint "
                                      f"or making it a cost.", 0.0)

    @staticmethod
    def _add_watchdog(kto, deadline: float, is_cancelled: Callable[[], bool],
                      clock: Callable[[], float]) -> list[str]:
        """A zero cost that aborts SNOPT on cancel or time-out (its own time limit is not honoured).

        SNOPT calls it at every evaluation; raising makes Drake end Solve() with a RuntimeError.
        """
        reason: list[str] = []

        def watchdog(x):
            try:
                if is_cancelled():
                    reason.append("cancelled")
                    raise Cancelled()
                if clock() > deadline:
                    reason.append("timeout")
                    raise TimeoutError()
            except KeyboardInterrupt:
                reason.append("interrupted")
                raise
            return 0.0 * x[0]

        kto.get_mutable_prog().AddCost(watchdog, [kto.duration()])
        return reason

    def _failed(self, keys, fault: str, solve_seconds: float) -> PlanResult:
        return PlanResult(False, False, False, solve_seconds, 0.0, {}, [], keys, fault=fault)

    def _static_faults(self, active: list[ActiveConstraint]) -> list[str]:
        """Constraints on things the robot does not move: they hold or not whatever the plan."""
        faults = []
        zero_v = np.zeros(self.world.plant.num_velocities())
        for item in active:
            model = self.model(item.constraint)
            if model.threshold() is None:
                faults.append(f"'{item.key}' has no value yet; say how much ({model.unit}).")
                continue
            if not model.moves() and not model.holds_at(self.q_start, None):
                faults.append(f"I cannot {self.render(item.constraint)}: none of it moves with the robot "
                              f"({model.quantity} is {model.format(model.measure(self.q_start))}). "
                              f"Remove this constraint.")
            elif item.mode == "bound" and model.moves() and model.segment()[0] <= 0.0 \
                    and not model.holds_at(self.q_start, zero_v):
                # The skill's start is fixed: a bound it breaks there is infeasible, whatever the solver
                # would try (so it is said as such, not as a time-out after seconds of searching).
                faults.append(f"It is impossible to {self.render(item.constraint)}: the skill starts where "
                              f"the {model.quantity} is {model.format(model.measure(self.q_start, zero_v))}, "
                              f"and its start is fixed.")
            elif item.mode == "bound" and model.moves() and model.segment()[0] <= 0.0 \
                    and not self._start_within_margin(model):
                # The start keeps the bound but not the margin the planner aims inside it (MARGINS), and
                # the planner holds that margin at s = 0 too: the solver can only fail, and its names
                # then blame the clearance or the goal (a scenario's start raised 5 cm sent its author there).
                faults.append(f"It is impossible to {self.render(item.constraint)}: the skill starts where "
                              f"the {model.quantity} is {model.format(model.measure(self.q_start, zero_v))}, "
                              f"too near the limit for the planner, which keeps a margin inside it from the "
                              f"first moment, and its start is fixed.")
        return faults

    def _start_within_margin(self, model) -> bool:
        """Whether the fixed start meets the bound's planned terms at s = 0 (the value less the
        planner's margin), as the solver must."""
        return all(term.on_velocity or term.evaluator.CheckSatisfied(self.q_start, 1e-6)
                   for term in model.terms([0.0]))

    def _solver_fault(self, result, kto, active: list[ActiveConstraint]) -> str:
        names = []
        try:
            names = list(result.GetInfeasibleConstraintNames(kto.prog()))
        except RuntimeError:
            pass
        # Names look like "upright(cup, angle) at s=0.50[0]: 0.9 <= 0.8 <= 1"; keep the words only.
        names = [n.split("[")[0].split(":")[0].strip() for n in names]
        blamed = [a for a in active if any(n.startswith(a.key) for n in names)]
        hard = sorted({n for n in names if n.startswith("the skill")})
        status = str(result.get_solution_result()).split(".")[-1]
        if not active:  # the trained skill alone: no constraint to blame, no good plan to keep
            why = f" ({', '.join(hard)})" if hard else ""
            return (f"no motion does the trained skill's task even with nothing added{why} [solver: {status}]; "
                    "check skill.goal and skill.start in the scenario file")
        if blamed:
            what = "; ".join(self.render(a.constraint) for a in blamed)
        else:
            what = "; ".join(self.render(a.constraint) for a in active)
        also = f" (it also conflicts with {', '.join(hard)})" if hard else ""
        log.info("no motion for %s: solver %s", what, status)  # the solver's code is for the log, not the person
        return f"I could not find a motion that can {what}{also}."

    # --- verification ---------------------------------------------------------------------

    def sample(self, trajectory, n: int | None = None):
        n = n or self.skill.verify_samples
        times = np.linspace(trajectory.start_time(), trajectory.end_time(), n)
        qs = trajectory.vector_values(times).T
        vs = trajectory.MakeDerivative(1).vector_values(times).T
        return times, qs, vs

    def verify(self, trajectory, active: list[ActiveConstraint], n: int | None = None, *,
               intent: bool = True) -> PlanResult:
        """Evaluate every active predicate and the intent on >= 100 samples of ``trajectory``
        (``intent=False``: the active predicates and the clearance only; see ``plan``)."""
        start = time.perf_counter()
        self.world.forget_distances()  # the memo only serves repeated queries within this check
        times, qs, vs = self.sample(trajectory, n)
        duration = times[-1] - times[0]
        s_of = (times - times[0]) / duration if duration > 0 else np.zeros_like(times)
        series = self.metric_series(qs, s_of) if intent else {}
        metrics = self.metrics_from(series, s_of) if intent else {}
        metrics["duration_s"] = float(duration)
        violations: list[str] = []
        moments: list[float | None] = []
        unmet_costs: list[str] = []
        clearance = None
        if self.skill.keep_clear:
            required = self.skill.clearance - 1e-6
            near = [(d, i) for i, d in enumerate(self.world.nearest_within(self.mover, self.skill.clear_of, q,
                                                                            max(required, 0.0)) for q in qs)
                    if d is not None and d < required]
            if near:
                clearance, worst = min(near)
                violations.append(self._clearance_words(qs[worst], clearance, times[worst] - times[0]))
                moments.append(float(times[worst] - times[0]))
        for item in active:
            model = self.model(item.constraint)
            seg = model.segment()
            worst_value, worst_time, ok = None, 0.0, True
            for t, s, q, v in zip(times, s_of, qs, vs):
                if not seg[0] - 1e-9 <= s <= seg[1] + 1e-9:
                    continue
                value = model.measure(q, v)
                if worst_value is None or (value > worst_value if model.worst == "max" else value < worst_value):
                    worst_value, worst_time = value, t
                if not model.holds_at(q, v):
                    ok = False
            if not ok:
                at = worst_time - times[0]
                words = (f"at {_at(at)} the {model.quantity} reaches "
                         f"{model.format(worst_value, beside=model.threshold())}")
                if worst_value < 0 and model.overlap and model.format(-worst_value) != model.format(0.0):
                    # a negative distance: the shapes overlap (by more than rounds to nothing)
                    words += f" (the two overlap by {model.format(-worst_value)})"
                if item.mode == "cost":  # preferred, not promised: said, never a violation
                    unmet_costs.append(f"{self.render(item.constraint)} is a cost and not fully met: {words}")
                    continue
                violations.append(f"{self.render(item.constraint)} does not hold: {words}")
                moments.append(float(at))
        constraint_violations = len(violations)
        intent_ok = True
        failed_checks: list[str] = []
        views = {name: view for name, view in self.legacy_views().items() if name in metrics}
        for check in self.intent.checks if intent else ():
            if check.predicate:
                value, ok, values = self._predicate_intent(check, s_of, qs, vs)
                metrics[check.metric] = value
                series[check.metric] = values
                views[check.metric] = self.metric_view(check)
            else:
                value = metrics.get(check.metric)
                ok = value is not None and check.holds(value)
            if not ok:
                intent_ok = False
                failed_checks.append(check.metric)
                at = self._worst_moment(check, series, times, s_of)
                words = self._intent_words(check, value)
                violations.append(words if at is None else _with_moment(words, at))
                moments.append(at)
        for name in self._restated(metrics):
            del metrics[name], views[name]
        verify_seconds = time.perf_counter() - start
        # success is "the skill is repaired": unjudged without the intent, so never claimed then
        success = not violations and intent
        intent_ok = intent_ok and intent
        samples = {"t": [float(t) for t in times]}
        samples.update({k: [float(x) for x in v] for k, v in series.items()})
        return PlanResult(success, True, intent_ok, 0.0, verify_seconds, metrics, violations, [],
                          samples=samples, trajectory=trajectory, constraint_violations=constraint_violations,
                          metric_views=views, clearance=clearance, moments=moments, unmet_costs=unmet_costs,
                          failed_checks=failed_checks)

    def _between_points_advice(self, plan: PlanResult, active) -> str:
        """What to try when the motion breaks a bound between the points the planner checked.
        A stricter value gives a bound with a value margin; a clearance or a bound with no
        value (above()) has none to give, and only more points (or more room) help: said so,
        since "a stricter value" sent a scenario's author looking for a value above() lacks."""
        own = plan.constraint_violations - (plan.clearance is not None)
        bounds = [a.constraint for a in active if a.mode != "cost"]
        advice = []
        # more points first, for a bound with a value too: a motion that dips 1 cm under a 30 cm
        # distance between the points dips as far under 32 cm, and 14 points instead of 10 held 30
        advice.append(f"more points checked along the motion (the scenario's skill.constraint_samples, now "
                      f"{self.skill.constraint_samples})" + (" or more room around the things to keep clear of"
                                                               if plan.clearance is not None else ""))
        if own and any(c.lifted for c in bounds):
            advice.append("a stricter value")
        return "Try " + ", or ".join(advice) + "."

    def nearest_clear_of(self, trajectory) -> tuple[float, str, str, float, float] | None:
        """Where ``trajectory`` comes nearest the skill's keep_clear objects within the distance the
        solver must keep (the clearance plus half the distance margin, as ``_build`` asks):
        (distance, mover, object, seconds from the start, share of the motion), or None when it
        keeps that far everywhere. A solver that finds no motion for the trained skill leaves its
        last try there when a waypoint pulls the arm into a keep_clear object (a docs-only author's
        laptop, 1 cm away, was blamed on skill.goal)."""
        if not self.skill.keep_clear or trajectory is None:
            return None
        limit = self.skill.clearance + MARGINS["distance"] / 2
        times, qs, _ = self.sample(trajectory)
        movers = ["arm"] + ([self.spec.scene.held] if self.spec.scene.held else [])
        best = None
        for t, q in zip(times, qs):
            for mover in movers:
                for obj in self.skill.keep_clear:
                    d = self.world.nearest_within(mover, obj, q, limit)
                    if d is not None and d < limit - 1e-4 and (best is None or d < best[0]):
                        best = (d, mover, obj, float(t - times[0]))
        if best is None:
            return None
        duration = times[-1] - times[0]
        return (*best, best[3] / duration if duration > 0 else 0.0)

    def _clearance_words(self, q, clearance: float, at: float) -> str:
        """"at 2.1 s the cup came within 0.4 cm of the laptop (it must keep 1 cm clear)":
        which moving part and which object, at the worst sample (a few queries, once)."""
        movers = ["arm"] + ([self.spec.scene.held] if self.spec.scene.held else [])
        limit = max(self.skill.clearance, 0.0) + 1e-3
        pairs = [(d, m, o) for m in movers for o in self.skill.keep_clear
                 if (d := self.world.nearest_within(m, o, q, limit)) is not None]
        _, mover, obj = min(pairs) if pairs else (clearance, None, None)
        who = self._label(mover) if mover else "the robot"
        what = self._label(obj) if obj else " or ".join(self._label(o) for o in self.skill.keep_clear)
        keep = f"it must keep {self.skill.clearance * 100:.0f} cm clear"
        if clearance <= -OVERLAP_M:
            return f"at {_at(at)} {who} went {-clearance * 100:.0f} cm into {what} ({keep})"
        if clearance <= 0:
            return f"at {_at(at)} {who} touched {what} ({keep})"
        return f"at {_at(at)} {who} came within {clearance * 100:.1f} cm of {what} ({keep})"

    def _worst_moment(self, check, series: dict[str, np.ndarray], times, s_of) -> float | None:
        """Seconds from the start at which a failed bounded intent check is worst (None for a
        share of the motion, or a metric with no series)."""
        if check.never:
            return None
        key = check.metric if check.predicate else LEGACY_VIEWS.get(check.metric, (None,) * 4)[3]
        values = series.get(key) if key else None
        if values is None or len(values) != len(times):
            return None
        lo, hi = self.intent_segment(check) if check.predicate else (
            tuple(self.skill.action_segment) if check.metric == "pour_offset_m" else (0.0, 1.0))
        inside = np.flatnonzero((s_of >= lo - 1e-9) & (s_of <= hi + 1e-9))
        if not inside.size:
            return None
        chosen = np.asarray(values, dtype=float)[inside]
        smallest = check.at_least is not None or (
            check.predicate and not check.bounded and self.model(check.constraint).worst == "min")
        i = inside[int(np.argmin(chosen) if smallest else np.argmax(chosen))]
        return float(times[i] - times[0])

    # --- intents stated with the domain's predicates ------------------------------------------

    def intent_segment(self, check) -> tuple[float, float]:
        if check.during == "whole":
            return (0.0, 1.0)
        if check.during == "action":
            return tuple(self.skill.action_segment)
        return (0.0, 1.0) if check.never else self.model(check.constraint).segment()

    def _predicate_intent(self, check, s_of, qs, vs) -> tuple[float, bool, np.ndarray]:
        """(reported value, whether the check holds, per-sample series) of a predicate intent.

        Bounded: the worst measure over the segment (the smallest for at_least, the largest
        for at_most). Unbounded: the predicate holds at every state of the segment; the
        value is its worst measure. never: the share of the segment's states where it
        holds (0 when it never does)."""
        model = self.model(check.constraint)
        lo, hi = self.intent_segment(check)
        inside = (s_of >= lo - 1e-9) & (s_of <= hi + 1e-9)
        values = np.array([model.measure(q, v) for q, v in zip(qs, vs)])
        if not inside.any():
            return math.nan, False, values
        if check.never or not check.bounded:
            holding = np.array([bool(model.holds_at(q, v)) for q, v in zip(qs, vs)])
            if check.never:
                share = float(holding[inside].mean())
                return share, share == 0.0, holding.astype(float)
            chosen = values[inside]
            worst = float(chosen.max() if model.worst == "max" else chosen.min())
            return worst, bool(holding[inside].all()), values
        chosen = values[inside]
        worst = float(chosen.min() if check.at_least is not None else chosen.max())
        return worst, check.holds(worst), values

    def legacy_views(self) -> dict[str, tuple[str, str, float, str | None]]:
        """The first scenarios' metric names, labelled with this scene's things: the held
        object's tilt is "largest tilt of the bowl" when the robot holds a bowl."""
        scene, target = self.spec.scene, self.skill.target
        labels = {"max_cup_tilt_deg": f"largest tilt of {self._label(scene.held)}",
                  "closest_to_person_m": f"closest to {self._label(scene.person)}",
                  "pour_offset_m": f"pour off the centre of {self._label(target)}" if target else None}
        return {name: (labels[name] or view[0], *view[1:]) for name, view in LEGACY_VIEWS.items()}

    def _restated(self, metrics: dict[str, float]) -> list[str]:
        """The first scenarios' metrics an intent check measures again: bowl_past_sam's
        min_distance(arm, sam) over the whole motion is closest_to_person_m, and the plan pane
        showed the one distance twice ("closest the robot arm comes to Sam", "closest to Sam").
        Same predicate on the same things over the whole motion, and the same value."""
        scene = self.spec.scene
        same = {"max_cup_tilt_deg": ("upright", (scene.held,)),
                "closest_to_person_m": ("min_distance", ("arm", scene.person))}
        restated = []
        for name, (family, args) in same.items():
            for check in self.intent.checks:
                if (check.predicate and name in metrics and check.metric in metrics
                        and check.constraint.function.name == family
                        and tuple(check.constraint.args[:len(args)]) == args
                        and self.intent_segment(check) == (0.0, 1.0)
                        and math.isclose(metrics[check.metric], metrics[name], abs_tol=1e-9)):
                    restated.append(name)
                    break
        return restated

    def metric_view(self, check) -> tuple[str, str, float, str | None]:
        """(label, shown unit, factor from SI, series key) of a predicate intent's metric."""
        if not check.predicate:
            return self.legacy_views().get(check.metric, (check.metric, "", 1.0, None))
        constraint = check.constraint
        names = [self._label(a) for a, p in zip(constraint.args, constraint.function.params)
                 if not (self.domain is not None and self.domain.types[p].lifted)]
        if self.domain is not None:  # the held thing first in a symmetric predicate's words
            names = constraint.in_words_order(self.domain, names)
        family = constraint.function.name
        if check.never:
            return (f"share of the motion with {names[0]} {family} {names[1]}", "%", 100.0, check.metric)
        model = self.model(constraint)
        unit, factor = {"deg": ("°", 1.0), "m": ("cm", 100.0), "m/s": ("cm/s", 100.0)}[model.unit or "m"]
        return ((model.label or check.metric).format(*names), unit, factor, check.metric)

    def _label(self, value: str) -> str:
        if self.domain is not None and value in self.domain.values:
            return self.domain.values[value].label
        return value

    def label(self, value: str) -> str:
        """A value's words ("the robot arm", "Alex"), as the plan's verdicts say it."""
        return self._label(value)

    def _measured_sentence(self, check, shown: str, label: str, overlap: bool = False) -> str:
        """A predicate intent's measure as a sentence ("the top speed of the robot arm is 147
        cm/s", "the robot arm comes within 12 cm of the child"): the plan's verdict, read first
        in the conversation, where the metric's table label ("top speed of the robot arm is")
        lacked its article or its verb."""
        constraint = check.constraint
        names = [self._label(a) for a, p in zip(constraint.args, constraint.function.params)
                 if not (self.domain is not None and self.domain.types[p].lifted)]
        if self.domain is not None:  # the held thing first in a symmetric predicate's words
            names = constraint.in_words_order(self.domain, names)
        model = self.model(constraint)
        # a negative distance is how deep the two overlap: "comes within -11 cm of the bottle" read as a typo
        form = model.overlap if overlap and model.overlap else model.measured
        if not form or form.count("{") - 1 > len(names):
            return f"{label} is {shown}"
        return form.format(*names, v=shown)

    def _intent_words(self, check, value: float | None) -> str:
        limit = check.at_most if check.at_most is not None else check.at_least
        if check.predicate:
            label, unit, factor, _ = self.metric_view(check)
            if value is None or not math.isfinite(value):
                return f"{label} could not be measured"
            if check.never:
                return f"{label} is {value * 100:.0f}% (it must never happen)"
            if not check.bounded:
                return (f"{self.render(check.constraint)} does not hold "
                        f"({label} reaches {_shown(value, unit, factor)})")
            words = "at most" if check.at_most is not None else "at least"
            overlap = value < 0 and bool(self.model(check.constraint).overlap)
            shown = _shown(-value, unit, factor) if overlap else _shown(value, unit, factor, beside=limit)
            return (f"{self._measured_sentence(check, shown, label, overlap)} "
                    f"({words} {_shown(limit, unit, factor)} is acceptable)")
        if value is None:
            return f"{METRICS[check.metric]} could not be measured"
        if check.metric == "max_cup_tilt_deg":
            return (f"{self._label(self.spec.scene.held)} tilts up to {number_apart(value, limit, 0)}° "
                    f"({check.bound_words()}° is acceptable)")
        if check.metric == "closest_to_person_m":
            return (f"the robot comes within {number_apart(value * 100, limit * 100, 0)} cm of "
                    f"{self._label(self.spec.scene.person)} (at least {limit * 100:.0f} cm is acceptable)")
        return (f"the pour is {number_apart(value * 100, limit * 100, 0)} cm from the centre of "
                f"{self._label(self.skill.target)} (at most {limit * 100:.0f} cm is acceptable)")

    def metric_series(self, qs: np.ndarray, s_of: np.ndarray) -> dict[str, np.ndarray]:
        world, scene = self.world, self.spec.scene
        tilt, dist, offset = [], [], []
        target = self.skill.target
        for q in qs:
            axis = world.axis(scene.held, q)
            tilt.append(math.degrees(math.acos(float(np.clip(axis[2], -1.0, 1.0)))))
            dist.append(world.signed_distance("arm", scene.person, q))
            if target is not None:
                centre = world.footprints[target].centre
                offset.append(float(np.linalg.norm(world.point(scene.held, q)[:2] - centre)))
        series = {"cup_tilt_deg": np.array(tilt), "distance_to_person_m": np.array(dist)}
        if target is not None:
            series["offset_from_target_m"] = np.array(offset)
        return series

    def metrics_from(self, series: dict[str, np.ndarray], s_of: np.ndarray) -> dict[str, float]:
        metrics = {"max_cup_tilt_deg": float(series["cup_tilt_deg"].max()),
                   "closest_to_person_m": float(series["distance_to_person_m"].min())}
        # the pour's own metric only for an intent that judges it: with skill.target set and an
        # intent of above(bottle, pot), check printed "pour off the centre of the plant pot 57 cm"
        # beside the intent's own "the bottle off the centre of the plant pot 57 cm"
        if "offset_from_target_m" in series and any(c.metric == "pour_offset_m" for c in self.intent.checks):
            seg = self.skill.action_segment
            mask = (s_of >= seg[0] - 1e-9) & (s_of <= seg[1] + 1e-9)
            metrics["pour_offset_m"] = float(series["offset_from_target_m"][mask].max())
        return metrics


def _interrupted(exc: RuntimeError) -> bool:
    """Drake turns a Python exception raised inside a solver callback into a RuntimeError
    carrying its traceback text; Ctrl-C there must stay an interrupt."""
    return "KeyboardInterrupt" in str(exc)


# How the named metrics of the first scenarios are shown: (label, unit, factor, series key).
LEGACY_VIEWS: dict[str, tuple[str, str, float, str | None]] = {
    "max_cup_tilt_deg": ("largest cup tilt", "°", 1.0, "cup_tilt_deg"),
    "closest_to_person_m": ("closest to the person", "cm", 100.0, "distance_to_person_m"),
    "pour_offset_m": ("pour off the target's centre", "cm", 100.0, "offset_from_target_m"),
}


def _with_moment(words: str, at: float) -> str:
    """"the cup tilts up to 62° (at most 25° is acceptable)" -> "... 62° at 0.6 s (at most ...)"."""
    head, sep, tail = words.partition(" (")
    return f"{head} at {_at(at)}{sep}{tail}"


def _at(seconds: float) -> str:
    """A moment of the motion in plain words: "2.1 s"."""
    return f"{seconds:.1f} s"


def _shown(value: float, unit: str, factor: float, beside: float | None = None) -> str:
    """``value`` (SI) in the shown unit; ``beside``: the limit (SI) it is said next to."""
    shown = value * factor
    decimals = 0 if abs(shown) >= 10 or shown == 0 else 1
    text = number_apart(shown, None if beside is None else beside * factor, decimals)
    return f"{text}°" if unit == "°" else f"{text}{unit}" if unit == "%" else f"{text} {unit}"


def describe_metrics(metrics: dict[str, float], views: dict | None = None,
                     before: dict[str, float] | None = None) -> str:
    """Metrics in words, each by its label: 'largest tilt of the cup 63°, closest to Alex 12 cm,
    top speed of the robot arm 23 cm/s' (``views``: a plan's ``metric_views``, which name the
    scene's things; without them the first scenarios' metrics get generic labels). ``before``:
    another plan's metrics, said as 'was -> now' where it differs (what a fix changed, its
    side effects too)."""
    views = views or {}
    names = [n for n in LEGACY_VIEWS if n in metrics] + [n for n in views if n not in LEGACY_VIEWS and n in metrics]
    parts = []
    for name in names:
        label, unit, factor, _ = views.get(name) or LEGACY_VIEWS[name]
        now = _shown(metrics[name], unit, factor)
        was = _shown(before[name], unit, factor) if before and math.isfinite(before.get(name, math.nan)) else now
        part = f"{label} {now}" if was == now else f"{label} {was} -> {now}"
        if math.isfinite(metrics[name]) and part not in parts:  # an intent on the held thing's tilt is that metric
            parts.append(part)
    return ", ".join(parts)


__all__ = ["PLANNER_VERSION", "PlanningProblem", "PlanResult", "PlanningFault", "describe_metrics", "METRICS"]

"""Every constraint function of the domain, with its two faces.

1. The paper's Boolean predicate over a state (``holds_at(q, v)``), built on a per-state
   quantity a person understands (``measure``: tilt in deg, distance in m, ...).
2. An optimisation encoding for ``KinematicTrajectoryOptimization``: a **bound** at sampled
   normalised times s, tightened by a margin because it only holds at the samples, or a
   **cost** (squared violation of the same bound, on the B-spline control points).

The lifted value the user gave (30 cm, 20 deg) feeds both faces.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from pydrake.multibody.inverse_kinematics import (
    AngleBetweenVectorsConstraint,
    MinimumDistanceLowerBoundConstraint,
    PositionConstraint,
)
from pydrake.autodiffutils import AutoDiffXd, ExtractGradient, ExtractValue, InitializeAutoDiff
from pydrake.solvers import MathematicalProgram

from parsec_tui.core.units import number_apart
from parsec_tui.errors import EncodingError
from parsec_tui.planning.world import PlanningWorld


# How much tighter a bound is than the user's value, so the path also holds between samples.
MARGINS = {"angle": 4.0, "distance": 0.02, "position": 0.01, "speed_fraction": 0.1}
# Cost-face weights: penalty per squared unit of the bound's violation.
COST_WEIGHTS = {"upright": 20000.0, "above": 5000.0, "below": 5000.0, "min_distance": 500.0,
                "max_distance": 5000.0, "max_speed": 500.0}


@dataclass(frozen=True)
class Term:
    """One Drake constraint of a bound face, applied at normalised time s."""

    evaluator: Any
    s: float
    on_velocity: bool  # evaluator takes [q; qdot] instead of q


def _lifted(constraint, name: str) -> float | None:
    return constraint.value(name)


class ConstraintModel:
    """Both faces of one constraint, for one world and skill."""

    family = ""
    unit = ""
    worst = "max"  # how the per-state measure aggregates over a path: max or min
    # How the measured quantity is said, every wording of a family in one place ({0}, {1}:
    # its things' labels; {v}: the value shown):
    quantity = ""  # plain words for the quantity alone ("closest distance")
    # with its things named, where it is said beside another measure (the plan's own
    # verdict: "the pour is 49 cm from the centre of the bowl")
    named = "the {q} of {0}"
    label = ""  # the plan table's label of an intent's metric ("closest {0} comes to {1}")
    measured = ""  # a bounded intent's measure as a sentence ("{0} comes within {v} of {1}")
    overlap = ""  # the same for a negative distance, the depth the shapes overlap ("{0} goes {v} into {1}")

    def __init__(self, world: PlanningWorld, skill, constraint):
        self.world = world
        self.skill = skill
        self.constraint = constraint
        self.args = tuple(constraint.args)

    # --- predicate face ---
    def measure(self, q: np.ndarray, v: np.ndarray | None = None) -> float:
        raise NotImplementedError

    def threshold(self) -> float | None:
        raise NotImplementedError

    def holds_at(self, q: np.ndarray, v: np.ndarray | None = None) -> bool:
        limit = self.threshold()
        value = self.measure(q, v)
        if limit is None:
            raise EncodingError(f"'{self.constraint.key}' has no value yet")
        return bool(value <= limit + 1e-9 if self.worst == "max" else value >= limit - 1e-9)

    def segment(self) -> tuple[float, float]:
        """Normalised-time range the constraint applies over."""
        return (0.0, 1.0)

    def moves(self) -> bool:
        """Whether the robot's motion can change the predicate (else it is fixed by the scene)."""
        return any(self.world.moves(a) for a in self.args)

    def named_quantity(self, label) -> str:
        """The quantity with the things it is measured on ("the robot arm's horizontal offset
        from the centre of the bowl"); ``label(value)``: a value's words."""
        return self.named.format(*(label(a) for a in self.args), q=self.quantity)

    def format(self, value: float, beside: float | None = None) -> str:
        """``value`` in the unit a person is shown; ``beside``: the limit it is said next to,
        which it then never prints as unless it is it (core.units.number_apart)."""
        if self.unit not in ("deg", "m", "m/s"):
            return f"{value:.3g}"
        factor, suffix = {"deg": (1.0, "°"), "m": (100.0, " cm"), "m/s": (100.0, " cm/s")}[self.unit]
        limit = None if beside is None else beside * factor
        return number_apart(value * factor, limit, 0) + suffix

    # --- optimisation face ---
    def terms(self, samples: list[float]) -> list[Term]:
        raise NotImplementedError


class Upright(ConstraintModel):
    """upright(objects|robots, angle): the tilt of the value's z axis from vertical is at most angle.

    Objects are upright when their z axis points up; robot parts when it points down.
    """

    family, unit, worst, quantity = "upright", "deg", "max", "tilt from vertical"
    named = "the tilt of {0} from vertical"
    label, measured = "largest tilt of {0}", "the largest tilt of {0} is {v}"

    def _reference(self) -> np.ndarray:
        return np.array([0.0, 0.0, -1.0]) if self.args[0] in ("arm", "gripper", "elbow") else np.array([0, 0, 1.0])

    def measure(self, q, v=None):
        axis = self.world.axis(self.args[0], q)
        return math.degrees(math.acos(float(np.clip(axis @ self._reference(), -1.0, 1.0))))

    def threshold(self):
        return _lifted(self.constraint, "angle")

    def moves(self):
        return self.world.moves(self.args[0])

    def terms(self, samples):
        limit = self.threshold() - MARGINS["angle"]
        if limit <= 0:
            raise EncodingError(f"{self.threshold():.0f}° is too strict to plan with; allow at least "
                                f"{MARGINS['angle'] + 1:.0f}°")
        frame, _ = self.world.reference(self.args[0])
        w = self.world
        return [Term(AngleBetweenVectorsConstraint(w.plant, w.plant.world_frame(), self._reference(), frame,
                                                   np.array([0, 0, 1.0]), 0.0, math.radians(limit), w.plant_context),
                     s, False) for s in samples]


class _Footprint:
    def footprint_of(self, value: str, q):
        w = self.world
        if value in w.footprints:
            fp = w.footprints[value]
            return fp.centre, fp.bottom, fp.top, fp.radius
        # A moving thing (the held cup, a robot part): a small disc around its point.
        p = w.point(value, q)
        return p[:2], p[2] - 0.05, p[2] + 0.05, 0.04

    def moves(self):
        return self.world.moves(self.args[0]) or self.world.moves(self.args[1])

    def _require_moving_part_and_fixed_object(self, relation: str) -> None:
        """Bounds are planned only for a part the robot moves ``relation`` ("over", "under") a fixed object."""
        if self.world.moves(self.args[1]) or not self.world.moves(self.args[0]):
            raise EncodingError(f"I can only plan '{self.family}' for a part the robot moves {relation} a fixed "
                                f"object; '{self.constraint.key}' is not of that kind")

    def _position_box_terms(self, samples, lb, ub):
        """Bounds keeping a's reference point inside [lb, ub] (world frame) at each sample."""
        frame, point = self.world.reference(self.args[0])
        w = self.world
        return [Term(PositionConstraint(w.plant, w.plant.world_frame(), lb, ub, frame, point, w.plant_context), s, False)
                for s in samples]


class Above(_Footprint, ConstraintModel):
    """above(a, b) during the action: a's point is over b's footprint and higher than b's top.

    The measure is the horizontal offset from b's centre (m); the predicate also needs height.
    """

    family, unit, worst, quantity = "above", "m", "max", "horizontal offset from the centre"
    named = "the horizontal offset of {0} from the centre of {1}"
    label, measured = "{0} off the centre of {1}", "{0} is {v} off the centre of {1}"

    def measure(self, q, v=None):
        centre, _, _, _ = self.footprint_of(self.args[1], q)
        return float(np.linalg.norm(self.world.point(self.args[0], q)[:2] - centre))

    def threshold(self):
        return self.world.footprints[self.args[1]].radius if self.args[1] in self.world.footprints else 0.04

    def holds_at(self, q, v=None):
        centre, _, top, radius = self.footprint_of(self.args[1], q)
        p = self.world.point(self.args[0], q)
        return bool(float(np.linalg.norm(p[:2] - centre)) <= radius + 1e-9 and p[2] >= top - 1e-9)

    def segment(self):
        return tuple(self.skill.action_segment)

    def terms(self, samples):
        self._require_moving_part_and_fixed_object("over")
        fp = self.world.footprints[self.args[1]]
        half = max(fp.radius - MARGINS["position"], 0.005) / math.sqrt(2.0)  # square inside the disc
        lb = np.array([fp.centre[0] - half, fp.centre[1] - half, fp.top + MARGINS["position"]])
        ub = np.array([fp.centre[0] + half, fp.centre[1] + half, fp.top + 1.5])
        return self._position_box_terms(samples, lb, ub)


class Below(_Footprint, ConstraintModel):
    """below(a, b): a's point stays lower than b's bottom; measure is the height above that bottom (m)."""

    family, unit, worst, quantity = "below", "m", "max", "height above the other's base"
    named = "the height of {0} above the base of {1}"
    label, measured = "{0} above the underside of {1}", "{0} is {v} above the underside of {1}"

    def measure(self, q, v=None):
        _, bottom, _, _ = self.footprint_of(self.args[1], q)
        return float(self.world.point(self.args[0], q)[2] - bottom)

    def threshold(self):
        return 0.0

    def terms(self, samples):
        self._require_moving_part_and_fixed_object("under")
        bottom = self.world.footprints[self.args[1]].bottom - MARGINS["position"]
        lb, ub = np.array([-10.0, -10.0, -10.0]), np.array([10.0, 10.0, bottom])
        return self._position_box_terms(samples, lb, ub)


class _Gap(ConstraintModel):
    """What min_distance and max_distance both measure: the signed distance between the two
    things' geometries (negative when they overlap), with the value in ``distance``."""

    def measure(self, q, v=None):
        if self.args[0] == self.args[1]:
            return 0.0  # a thing is no distance from itself (and its self-penetration is costly to compute)
        return self.world.signed_distance(self.args[0], self.args[1], q)

    def threshold(self):
        return _lifted(self.constraint, "distance")

    def moves(self):
        return self.world.moves(self.args[0]) or self.world.moves(self.args[1])


class MinDistance(_Gap):
    """min_distance(a, b, distance): the signed distance between their geometries is at least distance."""

    family, unit, worst, quantity = "min_distance", "m", "min", "closest distance"
    named = "the closest distance between {0} and {1}"
    label, measured = "closest {0} comes to {1}", "{0} comes within {v} of {1}"
    overlap = "{0} goes {v} into {1}"

    def terms(self, samples):
        ctx = self.world.distance_context(self.args[0], self.args[1])
        bound = self.threshold() + MARGINS["distance"]
        return [Term(MinimumDistanceLowerBoundConstraint(self.world.plant, bound, ctx.plant_context,
                                                         influence_distance_offset=0.1), s, False)
                for s in samples]


class MaxDistance(_Gap):
    """max_distance(a, b, distance): the gap between their geometries stays at most distance.

    The gap, like min_distance's, is the signed distance between the two (what "keep the
    bowl within 15 cm of the table" means), not between two centre points (a bowl carried
    along a 1.4 m table is never within 15 cm of its centre)."""

    family, unit, worst, quantity = "max_distance", "m", "max", "gap between them"
    named = "the gap between {0} and {1}"
    label, measured = "farthest {0} gets from {1}", "{0} gets {v} from {1}"
    overlap = "{0} goes {v} into {1}"

    def terms(self, samples):
        limit = self.threshold() - MARGINS["distance"]
        if limit <= 0:
            raise EncodingError(f"{self.format(self.threshold())} is too close to plan with")
        from pydrake.multibody.inverse_kinematics import MinimumDistanceUpperBoundConstraint

        ctx = self.world.distance_context(self.args[0], self.args[1])
        # a wide influence distance: pairs far beyond the bound must still pull them together
        return [Term(MinimumDistanceUpperBoundConstraint(self.world.plant, limit, ctx.plant_context,
                                                         influence_distance_offset=2.0), s, False)
                for s in samples]


class MaxSpeed(ConstraintModel):
    """max_speed(a, speed): the speed of a's reference point is at most speed (m/s)."""

    family, unit, worst, quantity = "max_speed", "m/s", "max", "top speed"
    label, measured = "top speed of {0}", "the top speed of {0} is {v}"

    def measure(self, q, v=None):
        if v is None or not self.world.moves(self.args[0]):
            return 0.0
        return float(np.linalg.norm(self.world.point_velocity(self.args[0], q, v)))

    def threshold(self):
        return _lifted(self.constraint, "speed")

    def moves(self):
        return self.world.moves(self.args[0])

    def terms(self, samples):
        limit = self.threshold() * (1.0 - MARGINS["speed_fraction"])
        evaluator, self._keepalive = _speed_constraint(self.world, self.args[0], limit)
        return [Term(evaluator, s, True) for s in samples]


def _speed_constraint(world: PlanningWorld, value: str, limit: float):
    """A Drake constraint on [q; qdot]: squared speed of the value's point <= limit^2."""
    from pydrake.multibody.tree import JacobianWrtVariable

    plant_ad = world.plant.ToAutoDiffXd()
    context_ad = plant_ad.CreateDefaultContext()
    frame, point = world.reference(value)
    frame_ad = plant_ad.get_frame(frame.index())
    point_ad = np.array([AutoDiffXd(c) for c in point])
    nq = world.nq

    def jacobian(q_value):
        world.plant.SetPositions(world.plant_context, q_value)
        return world.plant.CalcJacobianTranslationalVelocity(
            world.plant_context, JacobianWrtVariable.kV, frame, point, world.plant.world_frame(),
            world.plant.world_frame())

    def squared_speed(x):
        if x.dtype != object:
            vel = jacobian(x[:nq]) @ x[nq:]
            return np.array([vel @ vel])
        # Derivatives through a 7-wide AutoDiff (not the solver's ~30-wide one), chain rule in numpy.
        x_value, x_grad = ExtractValue(x).ravel(), ExtractGradient(x)
        q_value, v_value = x_value[:nq], x_value[nq:]
        jac = jacobian(q_value)
        vel = jac @ v_value
        plant_ad.SetPositions(context_ad, InitializeAutoDiff(q_value).ravel())
        jac_ad = plant_ad.CalcJacobianTranslationalVelocity(
            context_ad, JacobianWrtVariable.kV, frame_ad, point_ad, plant_ad.world_frame(), plant_ad.world_frame())
        dvel_dq = ExtractGradient(jac_ad @ v_value)  # 3 x nq
        df_dx = np.concatenate([2.0 * vel @ dvel_dq, 2.0 * vel @ jac])
        return np.array([AutoDiffXd(float(vel @ vel), df_dx @ x_grad)])

    prog = MathematicalProgram()
    x = prog.NewContinuousVariables(2 * nq)
    binding = prog.AddConstraint(squared_speed, np.array([0.0]), np.array([limit ** 2]), x)
    # The closure needs the AutoDiff plant, its context and the program alive as long as the evaluator.
    return binding.evaluator(), (plant_ad, context_ad, prog)


FAMILIES = {"upright": Upright, "above": Above, "below": Below, "min_distance": MinDistance,
            "max_distance": MaxDistance, "max_speed": MaxSpeed}


def model_for(world: PlanningWorld, skill, constraint) -> ConstraintModel:
    cls = FAMILIES.get(constraint.function.name)
    if cls is None:
        raise EncodingError(f"the planner has no encoding for '{constraint.function.name}' "
                            f"(it knows {', '.join(FAMILIES)})")
    return cls(world, skill, constraint)


def sample_times(segment: tuple[float, float], n: int) -> list[float]:
    return [float(s) for s in np.linspace(segment[0], segment[1], n)]


# --- the cost face: the same bound, as a squared violation on the control points --------------

def add_penalty(kto, term: Term, weight: float):
    """Add ``weight * |violation of term at s|^2`` as a cost over the active control points.

    KinematicTrajectoryOptimization has no path cost at a sampled s, so q(s) and qdot(s)
    are formed from the B-spline basis (linear in the control points; qdot divides by T).
    """
    basis = kto.basis()
    n = basis.num_basis_functions()
    h = 1e-4

    def weights(s):
        s = min(max(s, 0.0), 1.0)
        return np.array([basis.EvaluateBasisFunctionI(i, s) for i in range(n)])

    w = weights(term.s)
    s_lo, s_hi = max(term.s - h, 0.0), min(term.s + h, 1.0)
    dw = (weights(s_hi) - weights(s_lo)) / (s_hi - s_lo)
    used = [i for i in range(n) if abs(w[i]) > 1e-12 or (term.on_velocity and abs(dw[i]) > 1e-12)]
    w, dw = w[used], dw[used]
    cps = kto.control_points()
    nq = cps.shape[0]
    variables = np.concatenate([cps[:, i] for i in used] + ([np.array([kto.duration()])] if term.on_velocity else []))
    evaluator = term.evaluator
    lb, ub = evaluator.lower_bound(), evaluator.upper_bound()
    k = len(used)
    # x = A z for positions (and qdot = B z / T); the chain rule is done here in numpy, so the
    # evaluator sees only x with identity derivatives (AutoDiff arithmetic in Python is slow).
    a_map = np.kron(w.reshape(1, -1), np.eye(nq))
    b_map = np.kron(dw.reshape(1, -1), np.eye(nq))

    def penalty(x):
        """(value, d value / d x) of the squared violation at x (double)."""
        y_ad = evaluator.Eval(InitializeAutoDiff(x))
        y, dy = ExtractValue(y_ad).ravel(), ExtractGradient(y_ad)
        over = np.where(y < lb, y - lb, np.where(y > ub, y - ub, 0.0))
        return weight * float(over @ over), 2.0 * weight * over @ dy

    def cost(z):
        if z.dtype != object:
            x = a_map @ z[: nq * k]
            if term.on_velocity:
                x = np.concatenate([x, b_map @ z[: nq * k] / z[-1]])
            return penalty(x)[0]
        z_value, z_grad = ExtractValue(z).ravel(), ExtractGradient(z)
        points = z_value[: nq * k]
        x = a_map @ points
        dx_dz = np.hstack([a_map, np.zeros((nq, len(z) - nq * k))])
        if term.on_velocity:
            duration = z_value[-1]
            velocity = b_map @ points
            x = np.concatenate([x, velocity / duration])
            dv_dz = np.hstack([b_map / duration, (-velocity / duration ** 2).reshape(-1, 1)])
            dx_dz = np.vstack([dx_dz, dv_dz])
        value, dvalue_dx = penalty(x)
        return AutoDiffXd(value, dvalue_dx @ dx_dz @ z_grad)

    binding = kto.get_mutable_prog().AddCost(cost, variables)
    return binding

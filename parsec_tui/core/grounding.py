"""Evidence from the failed plan, as the dialogue sees it.

The planner (``parsec_tui.planning``) implements this protocol on the trajectory that
failed; query methods that go beyond the paper use it to demote candidates the failed
plan already satisfies and to show what a constraint would change. The core only
depends on this protocol, never on Drake.

What the planner and the questioner must agree on lives here too, beside the protocol:
which way each predicate family bounds its value (``FAMILY_BOUND``), the range of limits
a person plausibly asks for (``THRESHOLD_RANGE``), and ``violation_probability``, the
failed plan's verdict on a candidate whose limit may still be unknown. The feasibility
check (``planning.feasibility``) uses them to choose what to re-plan; the Bayesian
questioner uses them as evidence.
"""

from __future__ import annotations

import itertools
import logging
import math
from typing import Protocol, runtime_checkable

from parsec_tui.core.domain import Constraint, Domain
from parsec_tui.logs import record

log = logging.getLogger(__name__)


@runtime_checkable
class Grounding(Protocol):
    def violated(self, constraint: Constraint) -> bool | None:
        """Does the failed plan violate ``constraint``? None when it cannot be evaluated
        (e.g. a lifted value is still unknown and no default applies)."""

    def measured(self, constraint: Constraint) -> float | None:
        """The constraint's quantity on the failed plan, in SI units (closest distance
        in m, largest tilt in deg, top speed in m/s), or None."""

    def preview(self, constraint: Constraint) -> str | None:
        """A sentence on what adding ``constraint`` would change, or None."""

    def movable(self, constraint: Constraint) -> bool | None:
        """Can the robot's motion change whether ``constraint`` holds at all? False for a
        relation the scene fixes (two objects that are never moved); None if unknown."""

    def feasible(self, constraint: Constraint) -> bool | None:
        """Could the robot satisfy ``constraint`` and still do its skill (the planner's
        feasibility screen)? None when unknown. Optional, like ``movable``."""

    def focus(self, constraints: list[Constraint]) -> None:
        """The dialogue ranks these candidates highest, best first (a feasibility check
        still running checks them next). Optional, like ``movable``."""


# Which way each predicate family bounds its lifted value (the planner's predicates).
FAMILY_BOUND = {"min_distance": "min", "max_distance": "max", "max_speed": "max", "upright": "max"}

def giving_keys(domain: Domain, wanted: Constraint) -> list[str]:
    """The keys of the other constraints that give ``wanted``: the same predicate with one or
    more of its things replaced by the whole it is a part of (``part_of``), for a predicate
    whose bound on a whole holds for its parts (``ConstraintFunction.whole_bounds_parts``,
    declared in the domain file: a minimum distance; "keep the robot arm away from Alex" gives
    "... from Alex's head"; both argument orders of a symmetric one). A small gap, a point's
    speed or tilt, a relation of one point (above, below) say nothing of a part from its whole."""
    fn = wanted.function
    if not fn.whole_bounds_parts:
        return []
    options = []
    for a, t in zip(wanted.args, fn.params):
        whole = getattr(domain.values.get(a), "part_of", None) if not domain.types[t].lifted else None
        options.append((a, whole) if whole else (a,))
    out = []
    for args in itertools.product(*options):
        if args == wanted.args:
            continue
        out.append(f"{fn.name}({', '.join(args)})")
        if fn.symmetric:
            discrete = [i for i, t in enumerate(fn.params) if not domain.types[t].lifted]
            swapped = list(args)
            for i, j in zip(discrete, reversed(discrete)):
                swapped[i] = args[j]
            out.append(f"{fn.name}({', '.join(swapped)})")
    return list(dict.fromkeys(out))


def gives(domain: Domain, asked: Constraint, wanted: Constraint) -> bool:
    """Does doing ``asked`` give a person who wants ``wanted`` what they want (the same leaf,
    or one that bounds it through a whole, ``giving_keys``)? What a truthful person answers
    to "Should the robot arm stay away from Alex?" when they want it away from Alex's head:
    yes, that keeps it from the head."""
    return asked.key == wanted.key or asked.key in giving_keys(domain, wanted)


# Plausible limits a person might ask for, a priori (log-uniform between the two): a
# leaf whose value is still unknown is violated by the failed plan with the probability
# that such a limit would be broken by what the plan measured.
THRESHOLD_RANGE = {"distance": (0.05, 1.0), "angle": (5.0, 60.0), "speed": (0.02, 0.5)}


# Bump when what violation_probability computes changes (the feasibility cache is keyed on it).
VIOLATION_MODEL_VERSION = 1


def violation_probability(grounding: Grounding, domain: Domain, constraint: Constraint) -> float | None:
    """P(the failed plan violates ``constraint``), marginalising an unknown limit."""
    movable = getattr(grounding, "movable", None)  # optional: can the motion change it at all?
    if callable(movable):
        try:
            if movable(constraint) is False:
                return 0.0  # fixed by the scene: adding it cannot be the repair
        except Exception as exc:  # a planner fault: no evidence, the question goes on
            record(log, f"movable({constraint.key})", exc, logging.WARNING)
    try:
        verdict = grounding.violated(constraint)
    except Exception as exc:  # a planner fault must not end the dialogue; it is no evidence
        record(log, f"violated({constraint.key})", exc, logging.WARNING)
        return None
    if verdict is not None:
        return 1.0 if verdict else 0.0
    lifted = constraint.lifted_types(domain)
    bound = FAMILY_BOUND.get(constraint.function.name)
    if len(lifted) != 1 or bound is None or lifted[0] not in THRESHOLD_RANGE:
        return None
    try:
        measured = grounding.measured(constraint)
    except Exception as exc:  # as above: no evidence
        record(log, f"measured({constraint.key})", exc, logging.WARNING)
        return None
    if measured is None or not math.isfinite(measured):
        return None
    low, high = THRESHOLD_RANGE[lifted[0]]
    where = (math.log(max(measured, 1e-9)) - math.log(low)) / (math.log(high) - math.log(low))
    below = min(max(where, 0.0), 1.0)  # P(limit < measured)
    return 1.0 - below if bound == "min" else below


def task_allowed(grounding: Grounding, domain: Domain, constraint: Constraint) -> tuple[float, float] | None:
    """(P(the failed plan breaks the limit, and the task allows it), P(it keeps the limit, and
    the task allows it)) for a leaf whose limit is still unknown (``THRESHOLD_RANGE``'s prior),
    given where the task itself puts the held thing (optional ``grounding.at_ends(c)``: its
    distance from another thing at the skill's start, at the failed run's end, and how far the
    goal lets the end move; every motion that does the task shares them). A limit those break
    asks for another task, not another motion: a maximum below what the start or the goal's
    nearest point keeps ("keep the bottle within 40 cm of the plate" when it must end 97 cm
    from it), a minimum above what the start or the goal's farthest point keeps (the planner
    says which families the task places, ``planning.grounding.TASK_PLACED``). None where the
    task fixes nothing (the arm's pose, a tilt, a speed), the leaf has a value, or nothing was
    measured: ``violation_probability`` is then the whole evidence."""
    at_ends = getattr(grounding, "at_ends", None)
    lifted = constraint.lifted_types(domain)
    bound = FAMILY_BOUND.get(constraint.function.name)
    if not callable(at_ends) or len(lifted) != 1 or bound is None or lifted[0] not in THRESHOLD_RANGE:
        return None
    try:
        if grounding.violated(constraint) is not None:
            return None  # a limit the sentence gave: its own verdict
        ends = at_ends(constraint)
        measured = grounding.measured(constraint)
    except Exception as exc:  # a planner fault: no evidence of the task's ends
        record(log, f"at_ends({constraint.key})", exc, logging.WARNING)
        return None
    if not ends or len(ends) != 3 or measured is None or not all(math.isfinite(x) for x in (*ends, measured)):
        return None
    low, high = THRESHOLD_RANGE[lifted[0]]
    span = math.log(high) - math.log(low)

    def mass(a: float, b: float) -> float:  # the prior's mass of limits in [a, b]
        a, b = min(max(a, low), high), min(max(b, low), high)
        return max(math.log(b) - math.log(a), 0.0) / span

    start, end, slack = ends
    if bound == "min":  # allowed: limit <= what the start and the goal's farthest point keep; broken: > measured
        edge = min(start, end + slack)
        return mass(measured, edge), mass(low, min(measured, edge))
    edge = max(start, end - slack)  # allowed: limit >= the start's and the goal's nearest point's; broken: < measured
    return mass(edge, measured), mass(max(measured, edge), high)


def optional_feasible(grounding: Grounding, constraint: Constraint) -> bool | None:
    """Optional ``grounding.feasible(c)``: could the robot still do its skill with c?"""
    feasible = getattr(grounding, "feasible", None)
    if not callable(feasible):
        return None
    try:
        return feasible(constraint)
    except Exception as exc:  # no evidence, not an error
        record(log, f"feasible({constraint.key})", exc, logging.WARNING)
        return None


def carries_check(grounding) -> bool:
    """Does this evidence read a feasibility check, complete or still being made? A check
    just started has no verdict yet (an empty table), and reading its table's truth said no:
    the session then recorded the check unused and later rounds never read it, though the
    first dialogue read its verdicts as they came (issue 14: 'used: false' three times of three)."""
    return bool(getattr(grounding, "checking", False) or getattr(grounding, "feasibility", None))


class CheckedAlone:
    """The evidence of the plan in force after a fix (a later round), with the feasibility
    check's verdicts on the trained skill: each candidate was re-planned alone there, and one
    the robot cannot satisfy alone it cannot satisfy with more constraints either, while one
    it can is, as before, one a person may ask for. The verdict says the same of a leaf
    whichever round asks: the check need not be made again for the plan in force. Everything
    else (violated, measured, previews) is the plan in force's."""

    def __init__(self, plan, check):
        self._plan, self._check = plan, check

    def __getattr__(self, name):
        return getattr(self._plan, name)

    def feasible(self, constraint: Constraint) -> bool | None:
        return optional_feasible(self._check, constraint)


def carried_with(grounding: Grounding | None, value: str) -> frozenset[str]:
    """Optional ``grounding.carried_with(value)``: the values the motion carries rigidly
    with ``value`` (the scene's held thing and the hand holding it); empty when unknown."""
    method = getattr(grounding, "carried_with", None)
    if not callable(method):
        return frozenset()
    try:
        return frozenset(method(value) or ())
    except Exception as exc:  # no evidence, not an error
        record(log, f"carried_with({value})", exc, logging.WARNING)
        return frozenset()


def one_fix(grounding: Grounding | None, domain: Domain, a: Constraint, b: Constraint) -> bool:
    """Are ``a`` and ``b`` one fix: the same constraint, or the same point-motion predicate
    (``ConstraintFunction.point_motion``, declared in the domain file) with each argument carried rigidly with the other's ("move the bottle more slowly" and
    "the arm more slowly" while the hand holds the bottle)? The equivalence comes from the
    scene (what the robot holds, what is welded to what), never from the values' names."""
    if a.key == b.key:
        return True
    if a.function.name != b.function.name or not (a.function.point_motion and b.function.point_motion):
        return False
    lifted_a, lifted_b = a.lifted_types(domain), b.lifted_types(domain)
    if lifted_a != lifted_b:
        return False
    args_a = [x for x, t in zip(a.args, a.function.params) if not domain.types[t].lifted]
    args_b = [x for x, t in zip(b.args, b.function.params) if not domain.types[t].lifted]
    return len(args_a) == len(args_b) and all(
        x == y or y in carried_with(grounding, x) for x, y in zip(args_a, args_b))


def fix_classes(grounding: Grounding | None, domain: Domain, constraints: list[Constraint]) -> list[int]:
    """For each constraint, the index of the first one that is one fix with it (itself
    when none is): the leaves a person cannot tell apart as repairs."""
    out = list(range(len(constraints)))
    if grounding is None or not callable(getattr(grounding, "carried_with", None)):
        return out
    firsts: list[int] = []
    for j, c in enumerate(constraints):
        if not c.function.point_motion:
            continue
        rep = next((k for k in firsts if one_fix(grounding, domain, constraints[k], c)), None)
        if rep is None:
            firsts.append(j)
        else:
            out[j] = rep
    return out


def same_fix(grounding: Grounding | None, domain: Domain, intended: Constraint,
             candidates: list[Constraint]) -> list[Constraint]:
    """The candidates that are one fix with ``intended`` (``one_fix``), itself excluded."""
    return [c for c in candidates if c.key != intended.key and one_fix(grounding, domain, intended, c)]

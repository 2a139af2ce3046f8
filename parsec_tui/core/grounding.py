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

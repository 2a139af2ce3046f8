"""Evidence from the failed plan, as the dialogue sees it.

The planner (``parsec_tui.planning``) implements this protocol on the trajectory that
failed; query methods that go beyond the paper use it to demote candidates the failed
plan already satisfies and to show what a constraint would change. The core only
depends on this protocol, never on Drake.
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

from parsec_tui.core.domain import Constraint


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

"""A plan as RepairSession reads it (``planning.PlanResult``'s fields the session uses),
without Drake: the session tests' planners return these, each adding what its evidence
measures (``FakePlan`` subclasses with keyword-only fields)."""
from __future__ import annotations

from dataclasses import asdict, dataclass, field


@dataclass
class FakePlan:
    success: bool
    solver_success: bool = True
    constraint_violations: int = 0
    fault: str | None = None
    trajectory: object = "a trajectory"
    metrics: dict = field(default_factory=dict)
    violations: list = field(default_factory=list)
    constraints: list = field(default_factory=list)

    def to_json(self) -> dict:
        record = asdict(self)
        del record["trajectory"]
        return record

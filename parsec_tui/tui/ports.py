"""What the TUI needs from the rest of the house, as small typed Protocols.

The TUI is a view on one ``session.RepairSession`` (Algorithm 1, step by step): it calls
the session's steps from a background thread and shows what they return. These
Protocols say exactly what it calls and reads, so a reader can trace a constraint from a
keypress to ``Planner.plan`` (harlequin's ``adapter.py`` is the model). The real objects
(``RepairSession``, the planner process in ``planners.py``) and the test fakes implement
the same Protocols; ``tests/tui/test_ports.py`` checks both, signatures included.

Heavy types are imported for type checking only: importing this module costs nothing.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol, runtime_checkable

if TYPE_CHECKING:
    from parsec_tui.core.dialogue import Dialogue
    from parsec_tui.core.domain import ActiveConstraint, Domain
    from parsec_tui.core.feedback import FeedbackScorer
    from parsec_tui.core.grounding import Grounding
    from parsec_tui.core.turns import Answer, Question
    from parsec_tui.scenario import Scenario
    from parsec_tui.session.log import SessionLog
    from parsec_tui.session.repair import DialogueEnd, PlanStep, Reason

Progress = Callable[[float, str], None]  # (fraction done 0..1, stage in words)
Cancelled = Callable[[], bool]


@runtime_checkable
class Plan(Protocol):
    """What the TUI reads of a plan (``planning.PlanResult``, or the planner process's copy of it)."""

    @property
    def success(self) -> bool:
        """The skill does what is needed and every active constraint holds."""

    @property
    def solver_success(self) -> bool:
        """The solver found a motion (which may still break the intent)."""

    @property
    def fault(self) -> str | None:
        """Why the plan failed, in plain words; None when it worked."""

    @property
    def metrics(self) -> Mapping[str, float]:
        """Metric name -> value in SI units (``max_cup_tilt_deg``, ``closest_to_person_m``, ...)."""

    @property
    def violations(self) -> Sequence[str]:
        """Plain words, one per broken constraint or intent check."""

    @property
    def samples(self) -> Mapping[str, Sequence[float]]:
        """``t`` plus one series per sampled quantity, for the plot."""

    @property
    def constraint_violations(self) -> int:
        """How many of ``violations`` (they come first) are active constraints."""


@dataclass(frozen=True)
class MetricLimit:
    """One check of the scenario's intent ("the largest cup tilt at most 25°"), in SI units."""

    metric: str
    at_most: float | None = None
    at_least: float | None = None

    def holds(self, value: float) -> bool:
        if self.at_most is not None and value > self.at_most:
            return False
        return not (self.at_least is not None and value < self.at_least)


@runtime_checkable
class Planner(Protocol):
    """What the TUI plans with: the session's ``Planner`` (plan, grounding, feasibility) plus
    what the plan pane shows (the intent's limits) and a way to let it go."""

    def plan(self, active: Sequence[ActiveConstraint], *, progress: Progress | None = None,
             cancelled: Cancelled | None = None, seed_from_last: bool = True, remember: bool = True) -> Plan:
        """Plan with ``active``; never raises for planning problems (the plan's ``fault``).
        ``remember=False``: a probe (the nearest value the session offers), never the plan re-plans start from."""

    def grounding(self, plan: Plan) -> Grounding | None:
        """Evidence from ``plan`` for a dialogue; None without a trajectory."""

    def with_feasibility(self, baseline: Plan, *, compute: bool, live: bool = True,
                         on_compute: Callable[[], None] | None = None, running: bool = False) -> Grounding | None:
        """The baseline's evidence plus the feasibility check, when there is one (``running``:
        a check is being made in another process; its verdicts are read as they come)."""

    def limits(self) -> tuple[MetricLimit, ...]:
        """The intent's checks, first the one the plot shows."""

    def take_notices(self) -> list[str]:
        """What the planner could not do that the person should hear of once (a damaged
        feasibility cache file, a cache folder it cannot write), not handed out before."""

    def close(self) -> None:
        """Stop planning and free what the planner holds (a child process); idempotent."""


PlannerFactory = Callable[["Scenario"], Planner]  # called off the UI thread (pydrake, a process)
ScorerFactory = Callable[["Scenario"], "FeedbackScorer"]  # called off the UI thread (WordNet loads)


@runtime_checkable
class Session(Protocol):
    """The steps of Algorithm 1 the TUI drives (``session.repair.RepairSession``)."""

    scenario: Scenario
    active: list[ActiveConstraint]
    log: SessionLog | None
    scorer: FeedbackScorer | None
    dialogue: Dialogue | None  # the open dialogue (its state feeds the tree pane)

    @property
    def domain(self) -> Domain:
        """The scenario's domain."""

    @property
    def question(self) -> Question | None:
        """The pending question, None when no dialogue waits for an answer."""

    def start(self, *, progress: Progress | None = None, cancelled: Cancelled | None = None) -> PlanStep:
        """Plan the trained skill (no constraint)."""

    def explain(self, text: str, *, mode: str = "bound") -> Question | DialogueEnd:
        """A dialogue on the person's explanation: its first question, or its end."""

    def answer(self, answer: Answer | str) -> Question | DialogueEnd | Reason:
        """Answer the pending question (``AnswerError`` leaves it standing; a "why?" too, with its Reason)."""

    def why(self) -> str:
        """Why the open question is asked; with none open, what the last change did."""

    def stop_dialogue(self) -> DialogueEnd:
        """End the open dialogue with what it found (nothing, mid-way)."""

    def replan(self, *, progress: Progress | None = None, cancelled: Cancelled | None = None) -> PlanStep:
        """Plan with the active constraints and apply the infeasible-constraint policy."""

    def undo(self) -> ActiveConstraint | None:
        """Take back the constraint added last."""

    def remove(self, index: int) -> ActiveConstraint | None:
        """Take back the constraint at ``index``."""

    def set_mode(self, index: int, mode: str) -> ActiveConstraint | None:
        """Make the constraint at ``index`` a bound or a cost."""

    @property
    def repaired(self) -> bool:
        """The plan in force does what is needed."""

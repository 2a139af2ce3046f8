"""Messages the background steps post to the repair screen (harlequin's ``messages.py``):
typed payloads, the heavy types imported for type checking only."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from textual.message import Message

if TYPE_CHECKING:
    from parsec_tui.core.feedback import FeedbackScorer
    from parsec_tui.core.tree import Node, ParsecTree
    from parsec_tui.core.turns import Question
    from parsec_tui.scenario import Scenario
    from parsec_tui.session.repair import DialogueEnd, PlanStep, Reason

    from .ports import Planner, Session


@dataclass
class ScenarioLoaded(Message):
    scenario: Scenario
    tree: ParsecTree


@dataclass
class ScorerReady(Message):
    """WordNet and the quantity reader are loaded: explanations can be read."""

    scorer: FeedbackScorer


@dataclass
class SessionOpened(Message):
    """The planner is up and the session exists (the trained skill is being planned)."""

    session: Session
    planner: Planner


@dataclass
class PlanProgress(Message):
    """Progress of the running plan, 0..1 (queued updates collapse)."""

    fraction: float
    text: str = ""

    def can_replace(self, message: Message) -> bool:
        return isinstance(message, PlanProgress)


@dataclass
class Planned(Message):
    """A plan finished (the trained skill's, or a re-plan); ``step`` says what it did to the session."""

    step: PlanStep


@dataclass
class Turned(Message):
    """The dialogue moved: the next question, or its end (read in the step thread)."""

    turn: Question | DialogueEnd | Reason  # Reason: a "why?" was answered, the question stays
    said: str | None = None  # the answer that led here (None: an explanation started it)
    candidates: tuple[str, ...] = ()  # the best-ranked open constraints, in words for the tree pane
    marks: tuple[tuple[Node, str], ...] = ()  # (asked node, "yes" | "no" | "unsure") to mark in the tree
    recognised: bool | None = None  # did the explanation's words score anything (None: not an explanation)
    note: str = ""  # how the answer was read when the person did not say it ("I will use 42°, a middle value…")


@dataclass
class ConstraintsChanged(Message):
    """A constraint was taken back or changed by the person (undo, remove, bound/cost)."""

    note: str
    closed_question: bool = False  # an open question was set aside


@dataclass
class StepFailed(Message):
    """A step stopped on an error: ``text`` is one line fit for the person."""

    what: str  # "scenario" | "planner" | "scorer" | "answer" | "step"
    text: str

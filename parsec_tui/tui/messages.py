"""Messages the workers post to the app (module level, like harlequin: they bubble up to the App)."""
from __future__ import annotations

from typing import Any

from textual.message import Message


class ScenarioLoaded(Message):
    def __init__(self, scenario: Any, tree: Any) -> None:
        super().__init__()
        self.scenario = scenario
        self.tree = tree


class ScorerReady(Message):
    def __init__(self, scorer: Any) -> None:
        super().__init__()
        self.scorer = scorer


class PlannerReady(Message):
    def __init__(self, planner: Any) -> None:
        super().__init__()
        self.planner = planner


class PlanProgress(Message):
    """Progress of the running plan, 0..1 (queued updates collapse)."""

    def __init__(self, fraction: float, text: str = "") -> None:
        super().__init__()
        self.fraction = fraction
        self.text = text

    def can_replace(self, message: Message) -> bool:
        return isinstance(message, PlanProgress)


class PlanFinished(Message):
    def __init__(self, result: Any, baseline: bool, seconds: float) -> None:
        super().__init__()
        self.result = result
        self.baseline = baseline
        self.seconds = seconds


class DialogueStep(Message):
    """The engine moved: a new question, or the dialogue ended (question is None)."""

    def __init__(self, dialogue: Any, question: Any, answered: tuple[str, Any] | None = None) -> None:
        super().__init__()
        self.dialogue = dialogue
        self.question = question
        self.answered = answered  # (what the person said, the Answer) that led here


class BackgroundFailed(Message):
    """A worker hit an error; ``text`` is one line fit for the user."""

    def __init__(self, what: str, text: str) -> None:
        super().__init__()
        self.what = what
        self.text = text

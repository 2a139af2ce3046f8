"""What a query method is: a generator over a ``DialogueState`` that yields Questions
(through ``state.ask`` / ``state.resolve`` / ``state.pose``), receives Answers, and
returns the constraint(s) found or None."""

from __future__ import annotations

from collections.abc import Generator

from parsec_tui.core.domain import Constraint
from parsec_tui.core.state import DialogueState
from parsec_tui.core.turns import Answer, Question

Run = Generator[Question, Answer, "Constraint | list[Constraint] | None"]


class QueryMethod:
    name = "?"
    description = ""

    def run(self, state: DialogueState, explanation: str) -> Run:  # pragma: no cover - abstract
        raise NotImplementedError

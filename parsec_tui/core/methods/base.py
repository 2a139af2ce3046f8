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
    # Does the method read ``state.grounding`` (the failed plan's evidence and the
    # feasibility check)? eval plans and checks nothing for a study whose methods do not.
    uses_grounding = False

    def run(self, state: DialogueState, explanation: str) -> Run:  # pragma: no cover - abstract
        raise NotImplementedError

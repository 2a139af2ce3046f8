"""What the screen shows of a dialogue: the prompt for a question, the ranked candidates,
sentences. Pure functions over core types (no widgets), computed where the data is."""

from __future__ import annotations

from typing import TYPE_CHECKING

from parsec_tui.core.units import format_quantity

from .widgets.answer_bar import Prompt

if TYPE_CHECKING:
    from parsec_tui.core.state import DialogueState
    from parsec_tui.core.turns import Question


def prompt_for(question: Question) -> Prompt:
    """The answer bar's prompt for a pending question."""
    if question.kind == "value":
        suggested = None if question.suggested is None else format_quantity(question.unit or "", question.suggested)
        return Prompt("value", question, unit=question.unit, suggested=suggested)
    if question.kind == "choice":
        return Prompt("choice", question, options=tuple(text for text, _ in question.options))
    return Prompt("yes_no", question)


def candidates(state: DialogueState, count: int = 4) -> tuple[str, ...]:
    """The best-ranked open leaves: the method's own belief when it has one, else the scores."""
    if state.leaf_ranking is not None:
        best = [(n, p) for n, p in state.leaf_ranking() if state.is_open(n)][:count]
        return tuple(f"{n.constraint.key}  ({p:.0%})" for n, p in best if n.constraint is not None)
    leaves = [n for n in state.tree.leaves if state.is_open(n)]
    return tuple(f"{n.constraint.key}  ({state.node_scores[n.id]:.2f})"
                 for n in state.by_score(leaves)[:count] if n.constraint is not None)


def sentence(text: str, capital: bool = True) -> str:
    """'the cup tilted 44°' -> 'The cup tilted 44°.' (capital=False after a colon)."""
    text = text.strip()
    if not text:
        return ""
    if capital:
        text = text[0].upper() + text[1:]
    return text if text[-1] in ".!?" else text + "."

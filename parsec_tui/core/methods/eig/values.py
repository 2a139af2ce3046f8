"""Values read from the sentence ("at least 30 cm", "a bit farther"), and the proposal
question that confirms them."""

from __future__ import annotations

import logging
import re

from parsec_tui.core.domain import Constraint
from parsec_tui.core.methods.eig.evidence import Evidence
from parsec_tui.core.quantities import Quantity
from parsec_tui.core.state import DialogueState
from parsec_tui.core.tree import Node
from parsec_tui.core.turns import YES_NO, Question
from parsec_tui.core.units import format_quantity
from parsec_tui.logs import record

log = logging.getLogger(__name__)


def _measured(state: DialogueState, constraint: Constraint) -> float | None:
    if state.grounding is None:
        return None
    try:
        return state.grounding.measured(constraint)
    except Exception as exc:  # a planner fault: a relative value then stays unread
        record(log, f"measured({constraint.key})", exc, logging.WARNING)
        return None


def value_from_sentence(state: DialogueState, ev: Evidence, constraint: Constraint
                        ) -> tuple[Constraint, dict[str, Quantity]]:
    """Fill the constraint's lifted values from quantities in the explanation.

    With several quantities of one type, the one nearest (in the text) to the words that
    named the constraint's arguments wins; a relative one ("a bit farther") is resolved
    against what the failed plan measured, and stays unread without a measurement.
    """
    used: dict[str, Quantity] = {}
    for lifted_type in constraint.lifted_types(state.domain):
        if constraint.value(lifted_type) is not None:
            continue
        # a value that only tells what the failed run did ("it was up around half a metre")
        # is no limit: the value is asked instead
        candidates = [q for q in ev.limits() if q.lifted_type == lifted_type]
        if not candidates:
            continue
        anchors = [_char_position(ev.text, state, arg) for arg in constraint.args]
        anchors = [a for a in anchors if a is not None]

        def distance_to_args(q: Quantity) -> float:
            if not anchors:
                return 0.0
            return min(abs(q.span[0] - a) for a in anchors)

        absolute = [q for q in candidates if q.relative is None]
        chosen = min(absolute or candidates, key=distance_to_args)
        value = chosen.resolve(_measured(state, constraint))
        if value is None or value <= 0 or state.domain.types[lifted_type].implausible(value):
            continue  # "a million miles" is no limit: the value is asked instead
        constraint = constraint.with_value(lifted_type, value)
        used[lifted_type] = chosen
    return constraint, used


def _char_position(text: str, state: DialogueState, arg: str) -> int | None:
    element = state.domain.values.get(arg)
    if element is None:
        return None
    lowered = text.lower()
    found = [m.start() for w in element.exact for m in re.finditer(r"\b" + re.escape(w) + r"\b", lowered)]
    return min(found) if found else None


def leaf_question(state: DialogueState, node: Node, constraint: Constraint,
                  used: dict[str, Quantity]) -> Question:
    """The proposal: the leaf question, with the value read from the sentence inside it,
    and the consequence on the re-planned motion when the planner can preview it."""
    domain = state.domain
    if used:
        text = f"Should I {constraint.render(domain)}?"
        for lifted_type, q in used.items():
            if q.approximate:
                text = text[:-1] + f" (about {q.text}, roughly {format_quantity(domain.types[lifted_type].unit or '', constraint.value(lifted_type))})?"
    else:
        text = node.question(domain)
    preview = None
    if state.grounding is not None and constraint.is_resolved(domain):
        try:
            preview = state.grounding.preview(constraint)
        except Exception as exc:  # a planner fault: the question goes without its preview
            record(log, f"preview({constraint.key})", exc, logging.WARNING)
            preview = None
    if preview:
        preview = preview.strip()
        # what the re-planned motion does is the clause the "if" leads to; a sentence of its
        # own ("During the placing, ...", "I have not checked yet ...") follows a colon
        joint = "," if preview[:1].islower() else ":"
        text = f"If I {constraint.render(domain)}{joint} {preview} Shall I?"
    # the leaf's value type even when the sentence gave none: "20 degrees" answers it
    context = state.value_context(constraint)
    lifted = next(iter(used), None) or context.get("lifted_type")
    if lifted != context.get("lifted_type"):
        context = {}
    return Question(YES_NO, text, node, proposed=constraint, lifted_type=lifted,
                    unit=domain.types[lifted].unit if lifted else None,
                    suggested=constraint.value(lifted) if lifted in used else None,
                    measured=context.get("measured"), bound=context.get("bound"))

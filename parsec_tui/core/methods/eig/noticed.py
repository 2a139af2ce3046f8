"""What I noticed: when the explanation names little, one choice question lists what the
failed plan measured as wrong or unusual ("the cup: largest tilt from vertical 62°",
"the robot arm and Alex: closest distance 9 cm", "something else"). It asks in one turn
what a chain of yes/no questions would, and the person only has to recognise the problem.

The options are the most likely leaves (the posterior: explanation, failed plan,
feasibility check) that the failed plan likely violates (``violation_probability`` at
least UNUSUAL), that the robot could satisfy while doing its skill, and whose measurement
is known; one option per relation, the most likely instance (the cup's, the arm's and
the elbow's top speed are one kind of problem: the instance is for the next question). An answer is a "yes" to the chosen leaf,
"something else" a "no" to every listed one.
"""

from __future__ import annotations

import logging

import numpy as np

from parsec_tui.core.grounding import optional_feasible
from parsec_tui.core.methods.eig.search import PROPOSE, Search
from parsec_tui.core.state import DialogueState
from parsec_tui.core.turns import CHOICE, Answer, Question
from parsec_tui.core.units import format_quantity
from parsec_tui.logs import record

log = logging.getLogger(__name__)

MAX_OPTIONS = 3  # measurements listed (plus "something else"): more is a list nobody reads
UNUSUAL = 0.5  # P(the failed plan violates the leaf) from which its measurement is listed
SOMETHING_ELSE = "something else"


def noticed_text(state: DialogueState, constraint, measured: float) -> str:
    """"the cup: largest tilt from vertical 62°": the things and what was measured, in the
    planner's words when it has them (``Grounding.noticed``, optional)."""
    domain = state.domain
    things = [domain.values[a].label for a, t in zip(constraint.args, constraint.function.params)
              if not domain.types[t].lifted]
    what = None
    words = getattr(state.grounding, "noticed", None)
    if callable(words):
        try:
            what = words(constraint)
        except Exception as exc:  # no words for it: the measurement alone
            record(log, f"noticed({constraint.key})", exc, logging.WARNING)
    if not what:
        lifted = constraint.lifted_types(domain)
        unit = (domain.types[lifted[0]].unit or "") if lifted else ""
        what = f"{constraint.function.name.replace('_', ' ')} {format_quantity(unit, measured)}"
    return f"{' and '.join(things)}: {what}" if things else what


def noticed_question(state: DialogueState, search: Search, verdicts: dict[str, float | None]) -> Question | None:
    """The "what I noticed" question for this search, or None when it would not help:
    no failed plan, a posterior already sure enough to propose, or fewer than two
    measurements worth listing."""
    grounding = state.grounding
    if grounding is None:
        return None
    p, _ = search.posterior()
    if not p.size or p.max() >= PROPOSE:
        return None
    options: list[tuple[str, object]] = []
    seen: set[str] = set()
    for j in np.argsort(-p, kind="stable"):
        if p[j] <= 0:
            break
        c = search.model.constraints[j]
        if c.key in search.exclude or (verdicts.get(c.key) or 0.0) < UNUSUAL:
            continue
        if optional_feasible(grounding, c) is False:
            continue
        try:
            measured = grounding.measured(c)
        except Exception as exc:  # a planner fault: that measurement is not listed
            record(log, f"measured({c.key})", exc, logging.WARNING)
            continue
        if measured is None or measured != measured:
            continue
        if c.function.name in seen:
            continue  # the cup's, the arm's and the elbow's top speed: one kind of problem, asked once
        seen.add(c.function.name)
        options.append((noticed_text(state, c, measured), c))
        if len(options) == MAX_OPTIONS:
            break
    if len(options) < 2:
        return None
    options.append((SOMETHING_ELSE, None))
    listed = "; ".join(f"{i}) {text}" for i, (text, _) in enumerate(options, 1))
    return Question(CHOICE, f"Which of these went wrong? {listed}", state.tree.root, options=tuple(options))


def apply_choice(state: DialogueState, search: Search, question: Question, answer: Answer) -> None:
    """The chosen option is a "yes" to its leaf; "something else" a "no" to each listed one."""
    if answer.kind != "choice" or answer.choice is None or not 0 <= answer.choice < len(question.options):
        return  # "not sure": nothing learned
    chosen = question.options[answer.choice][1]
    for _, c in question.options:
        if c is None:
            continue
        node = state.tree.by_key.get(c.key)
        if node is None:
            continue
        if chosen is None:
            search.update(node, "no")
        elif c.key == chosen.key:
            search.update(node, "yes")


__all__ = ["MAX_OPTIONS", "SOMETHING_ELSE", "UNUSUAL", "apply_choice", "noticed_question", "noticed_text"]

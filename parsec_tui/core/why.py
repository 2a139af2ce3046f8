""""Why do you ask?": the reason for the pending question, in plain words, from what the
dialogue already holds: which of the person's words scored the question's things (the
feedback scorer's per-element scores and the word that gave each), how much of the
method's belief the question splits (its posterior when it has one, else the node's score),
what the failed run measured for the constraints it is about (the grounding), and the
answers so far. Nothing is scored or planned again. A "why?" is not an answer: it is
not recorded and counts as no question.
"""

from __future__ import annotations

import logging

from parsec_tui.core.answers import asks_why
from parsec_tui.core.methods.eig.noticed import noticed_text
from parsec_tui.core.state import DialogueState
from parsec_tui.core.text import quoted
from parsec_tui.core.tree import TYPE, Node, covers
from parsec_tui.core.turns import CHOICE, VALUE, Question
from parsec_tui.core.units import format_quantity
from parsec_tui.logs import record

log = logging.getLogger(__name__)

MENTIONED = 0.5  # a word scores an element at least this much to be named as pointing there


def _things(domain, node: Node) -> list[str]:
    """The elements a question is about: a leaf's arguments and types, a node's parameters."""
    if node.constraint is not None:
        c = node.constraint
        return list(dict.fromkeys([*c.args, *c.function.params]))
    if node.kind == TYPE:
        return [node.params[0], *domain.types[node.params[0]].values]
    return list(node.params)


def _label(domain, element: str) -> str:
    if element in domain.values:
        return domain.values[element].label
    if element in domain.types:
        return domain.types[element].noun
    return element


def _words(state: DialogueState, node: Node) -> list[str]:
    """"“spilled” (an angle)" for each word of the explanation that scored one of the
    question's things, strongest first, one per word."""
    scores = state.scores
    found: dict[str, tuple[float, str]] = {}
    for element in _things(state.domain, node):
        v = scores.values.get(element, 0.0)
        word = scores.evidence.get(element)
        if word and v >= MENTIONED and (word not in found or v > found[word][0]):
            found[word] = (v, element)
    ranked = sorted(found.items(), key=lambda kv: -kv[1][0])
    return [f"“{word}” ({_label(state.domain, element)}{'' if v >= 0.99 else f', {v:.2f}'})"
            for word, (v, element) in ranked]


def _belief(state: DialogueState, question: Question) -> str:
    """How the question splits what the method believes now."""
    node = question.node
    ranking = state.leaf_ranking() if state.leaf_ranking is not None else None
    if ranking:
        mass = sum(p for leaf, p in ranking if leaf.constraint is not None and covers(node, leaf.constraint))
        if question.proposed is not None or node.constraint is not None:
            best = ranking[0][0]
            top = "the likeliest" if best is node else "one"
            return f"It is {top} of the fixes I consider ({mass:.0%} of my belief)."
        return (f"Of the fixes I still consider, {mass:.0%} of my belief is on ones about {_node_words(state, node)}, "
                f"so a yes or a no tells me the most now.")
    score = state.node_scores[node.id]
    if score <= 0:
        return "Your words score the questions still open alike, so I ask them in turn."
    return f"Your words give it the highest score of the questions still open ({score:.2f})."


def _node_words(state: DialogueState, node: Node) -> str:
    domain = state.domain
    if node.kind == TYPE:
        return domain.types[node.params[0]].noun
    if node.constraint is not None:
        return node.constraint.render(domain)
    return " and ".join(_label(domain, p) for p in node.params)


def _measured(state: DialogueState, question: Question) -> str:
    """What the failed run measured for the constraints the question is about."""
    grounding = state.grounding
    if grounding is None:
        return ""
    if question.proposed is not None:
        constraints = [question.proposed]
    else:  # the likeliest constraints under the node that the failed run broke
        ranking = state.leaf_ranking() if state.leaf_ranking is not None else \
            [(leaf, state.node_scores[leaf.id]) for leaf in state.by_score(state.tree.leaves)]
        constraints = [leaf.constraint for leaf, _ in ranking
                       if leaf.constraint is not None and covers(question.node, leaf.constraint)][:6]
    said = []
    for c in constraints:
        try:
            measured = grounding.measured(c)
            broken = grounding.violated(c) if question.proposed is not None else True
        except Exception as exc:  # a planner fault: that measurement is not said
            record(log, f"why: measured({c.key})", exc, logging.WARNING)
            continue
        if measured is None or measured != measured or broken is False:
            continue
        text = noticed_text(state, c, measured)
        if text not in said:
            said.append(text)
        if len(said) == 2:
            break
    if not said:
        return ""
    if question.proposed is not None:
        verdict = grounding.violated(question.proposed)
        tail = {True: ", which this would change", False: ", which already holds"}.get(verdict, "")
        return f"On the failed run I measured {said[0]}{tail}."
    return f"On the failed run I measured {'; '.join(said)}."


def _answers(state: DialogueState) -> str:
    said = [(q, a) for q, a in state.turns if a.kind in ("yes", "no", "choice")][-2:]
    if not said:
        return ""
    parts = [f"{a.kind if a.kind != 'choice' else f'option {a.choice + 1}'} to “{q.text if q.kind != CHOICE else 'Which of these went wrong?'}”"
             for q, a in said]
    return "So far you said " + "; ".join(parts) + "."


def why_asked(state: DialogueState, question: Question, explanation: str = "") -> str:
    """The reason for ``question`` in a few plain sentences (see the module docstring)."""
    domain = state.domain
    text = explanation or state.scores.explanation
    if question.kind == CHOICE:
        opening = (f"“{quoted(text)}” names no relation or quantity I know, so I list what I measured on the "
                   "failed run as most likely wrong: pick what you saw, or 'something else'.")
        return " ".join(p for p in (opening, _answers(state)) if p)
    if question.kind == VALUE:
        c = question.proposed
        parts = [f"I need a limit to plan with: {c.render(domain) if c is not None else 'the value'}."]
        if question.suggested is not None:
            parts.append(f"You said {format_quantity(question.unit or '', question.suggested)}; Enter keeps it.")
        if question.measured is not None:
            parts.append(f"On the failed run it was {format_quantity(question.unit or '', question.measured)}.")
        return " ".join(parts)
    if question.parts:  # the whole reading: what named each part, and what a no leads to
        named = []
        for part in question.parts:
            words = _words(state, part.node)
            fix = part.proposed.render(domain) if part.proposed is not None else _node_words(state, part.node)
            named.append(f"{', '.join(words)} for “{fix}”" if words else f"“{fix}”")
        parts = [f"I read your sentence as asking for two fixes: {'; and '.join(named)}.",
                 "A yes adds both. If one is wrong, say which (\u201cno, not the second\u201d); a value "
                 "changes the fix of its kind (\u201cyes, but 40 cm\u201d); after a plain no I ask them one at a time."]
        parts += [_measured(state, part) for part in question.parts]
        return " ".join(p for p in parts + [_answers(state)] if p)
    words = _words(state, question.node)
    if words:
        opening = f"You said {', '.join(words)}."
    elif text and question.node.constraint is not None:
        opening = f"None of your words (“{quoted(text)}”) named this fix directly."
    elif text:
        opening = f"None of your words (“{quoted(text)}”) named {_node_words(state, question.node)} directly."
    else:
        opening = ""
    parts = [opening, _belief(state, question), _measured(state, question), _answers(state)]
    return " ".join(p for p in parts if p)


__all__ = ["asks_why", "why_asked"]

"""The dialogue engine: one resumable constraint-discovery dialogue (Algorithm 1,
lines 5-13, with Algorithm 2's AskQuestion), driven by whoever answers.

    dialogue = Dialogue(tree, scorer, "the cup spilled", method="tree-nlp", seed=3)
    q = dialogue.question
    while q is not None:
        q = dialogue.answer(respond(q))      # Answer.yes() / .no() / .of_value(0.3)
    dialogue.outcome.constraint

The TUI, ``ask``, scripted runs, the simulated user and ``eval`` all drive this class;
a query method (``core/methods.py``) is a generator that yields Questions and receives
Answers, so the engine holds no driver-specific logic.
"""

from __future__ import annotations

import random
from collections.abc import Callable, Generator, Iterable
from dataclasses import dataclass, field
from typing import Any, Literal

from parsec_tui.core.answers import AnswerError, polarity
from parsec_tui.core.domain import Constraint, Domain
from parsec_tui.core.feedback import ElementScores, FeedbackScorer
from parsec_tui.core.grounding import Grounding
from parsec_tui.core.scoring import score_tree
from parsec_tui.core.tree import TYPE, Node, ParsecTree

YES_NO, VALUE = "yes_no", "value"
AnswerKind = Literal["yes", "no", "value", "unsure", "correction"]


@dataclass(frozen=True)
class Question:
    kind: str  # YES_NO | VALUE
    text: str
    node: Node
    proposed: Constraint | None = None  # the constraint a yes would add (leaf questions)
    lifted_type: str | None = None  # VALUE questions: which quantity
    unit: str | None = None  # VALUE questions: SI unit the value is given in
    suggested: float | None = None  # a value already read from the explanation, to confirm

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {"kind": self.kind, "text": self.text, "node": self.node.id}
        if self.proposed is not None:
            out["proposed"] = self.proposed.key
        if self.lifted_type:
            out["lifted_type"] = self.lifted_type
            out["unit"] = self.unit
        return out


@dataclass(frozen=True)
class Answer:
    kind: AnswerKind
    value: float | None = None  # SI units (m, deg, m/s)
    text: str = ""

    @classmethod
    def yes(cls, text: str = "yes") -> "Answer":
        return cls("yes", text=text)

    @classmethod
    def no(cls, text: str = "no") -> "Answer":
        return cls("no", text=text)

    @classmethod
    def unsure(cls, text: str = "not sure") -> "Answer":
        return cls("unsure", text=text)

    @classmethod
    def of_value(cls, value: float, text: str = "") -> "Answer":
        return cls("value", value=float(value), text=text or f"{value:g}")

    @classmethod
    def correction(cls, text: str) -> "Answer":
        return cls("correction", text=text)

    def __str__(self) -> str:
        return self.text or self.kind


@dataclass
class Outcome:
    """How a dialogue ended: the constraint(s) found, or nothing, and what it cost."""

    constraints: list[Constraint]
    yes_no_questions: int
    followups: int
    turns: list[tuple[Question, Answer]]
    method: str
    explanation: str

    @property
    def found(self) -> bool:
        return bool(self.constraints)

    @property
    def constraint(self) -> Constraint | None:
        return self.constraints[0] if self.constraints else None

    def to_json(self, domain: Domain | None = None) -> dict[str, Any]:
        out: dict[str, Any] = {
            "constraint": self.constraint.key if self.constraint else None,
            "questions": [{"text": q.text, "kind": q.kind, "answer": a.text or a.kind} for q, a in self.turns],
            "yes_no_questions": self.yes_no_questions,
            "followups": self.followups,
            "found": self.found,
            "method": self.method,
        }
        if self.constraints:
            out["constraints"] = [c.to_json() for c in self.constraints]
            if domain is not None:
                out["rendered"] = [c.render(domain) for c in self.constraints]
        return out


_SCORE_CACHE: dict[tuple[int, int], tuple[ParsecTree, ElementScores, tuple[float, ...]]] = {}


def _node_scores(tree: ParsecTree, scores: ElementScores) -> tuple[float, ...]:
    """ScoreTree once per (tree, explanation scores): eval reuses them across trials."""
    key = (id(tree), id(scores))
    hit = _SCORE_CACHE.get(key)
    if hit is not None and hit[0] is tree and hit[1] is scores:
        return hit[2]
    if len(_SCORE_CACHE) > 512:
        _SCORE_CACHE.clear()
    node_scores = tuple(score_tree(tree, scores.values))  # shared, so read-only
    _SCORE_CACHE[key] = (tree, scores, node_scores)  # holding both keeps the ids valid
    return node_scores


class DialogueState:
    """What a query method can see and do: scores, answers so far, and ``ask``.

    It enforces the engine's promises: no node is asked twice, and a "no" to a
    parameter set rules out every node that contains it (a consistent user cannot
    want a constraint over a set they rejected).
    """

    def __init__(self, tree: ParsecTree, scores: ElementScores, seed: int | None,
                 exclude: Iterable[str] = (), grounding: Grounding | None = None,
                 scorer: FeedbackScorer | None = None):
        self.tree = tree
        self.domain = tree.domain
        self.scores = scores
        self.scorer = scorer
        self.node_scores = _node_scores(tree, scores)
        self.rng = random.Random(seed)
        # One random key per node = a shuffled child order, fixed for this dialogue
        # (the paper's shuffled trials). seed=None keeps the domain's own order.
        if seed is None:
            self.tiebreak = [float(n.id) for n in tree.nodes]
        else:
            self.tiebreak = [self.rng.random() for _ in tree.nodes]
        self.grounding = grounding
        self.answers: dict[int, str] = {}  # node id -> answer kind
        self.pruned = [False] * len(tree.nodes)
        self.excluded = set(exclude)
        for key in self.excluded:
            if key in tree.by_key:
                self.pruned[tree.by_key[key].id] = True
        self.turns: list[tuple[Question, Answer]] = []
        # A method with its own belief over the leaves (e.g. a posterior) sets this, so a
        # display can show what the method itself ranks first: () -> [(leaf, belief)].
        self.leaf_ranking: Callable[[], list[tuple[Node, float]]] | None = None
        self.yes_no_questions = 0
        self.followups = 0

    # ---------------------------------------------------------------- ordering
    def by_score(self, nodes: Iterable[Node]) -> list[Node]:
        """Highest score first; ties in this dialogue's shuffled order."""
        return sorted(nodes, key=lambda n: (-self.node_scores[n.id], self.tiebreak[n.id]))

    def shuffled(self, nodes: Iterable[Node]) -> list[Node]:
        return sorted(nodes, key=lambda n: self.tiebreak[n.id])

    # ---------------------------------------------------------------- asking
    def is_open(self, node: Node) -> bool:
        return not self.pruned[node.id]

    def record(self, question: Question, answer: Answer) -> None:
        self.turns.append((question, answer))
        if question.kind == YES_NO:
            self.yes_no_questions += 1
        else:
            self.followups += 1

    def ask(self, node: Node, text: str | None = None) -> Generator[Question, Answer, str]:
        """Ask whether ``node`` is relevant; returns the answer kind.

        A node already answered is not asked again: its earlier answer is returned.
        """
        if node.id in self.answers:
            return self.answers[node.id]
        twin = self.tree.twin.get(node.id)
        if twin is not None and twin in self.answers:  # the same question, already answered
            self.answers[node.id] = self.answers[twin]
            return self.answers[node.id]
        question = Question(YES_NO, text or node.question(self.domain), node, proposed=node.constraint)
        answer = yield question
        self.record(question, answer)
        self.answers[node.id] = answer.kind
        if twin is not None:
            self.answers[twin] = answer.kind
        if answer.kind == "no" or answer.kind == "correction" and polarity(answer.text) == "no":
            self.reject(node)  # "no, the bowl" says no to this node too
        return answer.kind

    def reject(self, node: Node) -> None:
        """Rule out ``node`` and every node containing its parameters."""
        if node.is_leaf:
            self.pruned[node.id] = True
            return
        if node.kind == TYPE:
            tname = node.params[0]
            for other in self.tree.nodes:
                if tname in self.tree.node_types[other.id]:
                    self.pruned[other.id] = True
            return
        params = node.param_set
        for other in self.tree.nodes:
            if other.kind != TYPE and params <= other.param_set:
                self.pruned[other.id] = True

    def resolve(self, constraint: Constraint, suggested: dict[str, float] | None = None
                ) -> Generator[Question, Answer, Constraint]:
        """Ask a follow-up for every lifted parameter that has no value yet."""
        for lifted_type in constraint.lifted_types(self.domain):
            if constraint.value(lifted_type) is not None:
                continue
            node = self.tree.leaf(constraint.key)
            question = Question(VALUE, constraint.followup(self.domain), node, proposed=constraint,
                                lifted_type=lifted_type, unit=self.domain.types[lifted_type].unit,
                                suggested=(suggested or {}).get(lifted_type))
            answer = yield question
            self.record(question, answer)
            constraint = constraint.with_value(lifted_type, answer.value)
        return constraint


class Dialogue:
    """One resumable constraint-discovery dialogue.

    ``question`` is the pending question (None once finished); ``answer()`` takes the
    user's reply and returns the next question; ``outcome`` is set when finished.
    """

    def __init__(self, tree: ParsecTree, scorer: FeedbackScorer | None, explanation: str,
                 method: str = "tree-nlp", *, seed: int | None = 0, exclude: Iterable[str] = (),
                 grounding: Grounding | None = None, scores: ElementScores | None = None):
        from parsec_tui.core.methods import get_method

        self.explanation = explanation
        self.method_name = method
        self.method = get_method(method)
        if scores is None:
            if scorer is None:
                raise ValueError("Dialogue needs a FeedbackScorer or precomputed scores")
            scores = scorer.score(explanation)
        self.state = DialogueState(tree, scores, seed, exclude, grounding, scorer)
        self.question: Question | None = None
        self.outcome: Outcome | None = None
        self._run = self.method.run(self.state, explanation)
        self._advance(None)

    @property
    def done(self) -> bool:
        return self.outcome is not None

    @property
    def domain(self) -> Domain:
        return self.state.domain

    def _advance(self, answer: Answer | None) -> None:
        try:
            self.question = next(self._run) if answer is None else self._run.send(answer)
        except StopIteration as stop:
            result = stop.value
            if result is None:
                found = []
            elif isinstance(result, Constraint):
                found = [result]
            else:
                found = list(result)
            self.question = None
            self.outcome = Outcome(found, self.state.yes_no_questions, self.state.followups,
                                   list(self.state.turns), self.method_name, self.explanation)

    def answer(self, answer: Answer | str) -> Question | None:
        """Give the answer to the pending question; returns the next one (or None)."""
        if self.question is None:
            raise AnswerError("The dialogue is over; there is no question to answer.")
        if isinstance(answer, str):
            from parsec_tui.core.answers import parse_answer

            answer = parse_answer(answer, self.question)
        if self.question.kind == VALUE:
            if answer.kind == "yes" and self.question.suggested is not None:
                answer = Answer.of_value(self.question.suggested, answer.text)
            if answer.kind == "unsure":  # the answer parser offers "not sure"; say what helps
                raise AnswerError(f"I need a value to plan with; a rough guess is fine, "
                                  f"e.g. {_example(self.question.unit)}.")
            if answer.kind != "value" or answer.value is None:
                raise AnswerError(f"Please give a value, e.g. {_example(self.question.unit)}.")
            if answer.value <= 0:
                raise AnswerError("The value has to be greater than zero.")
        elif answer.kind == "correction" and not self._names_something(answer.text):
            # "banana" (or "no, the spoon") names nothing the robot knows: it is no
            # correction. With a "no" in it, it is a plain no; otherwise it is no answer.
            if polarity(answer.text) != "no":
                raise AnswerError(
                    f"I didn't catch a yes or a no in \"{answer.text}\". Please answer yes, no or "
                    "not sure, or say what you meant, like \"no, the bowl\".")
            answer = Answer.no(answer.text)
        elif answer.kind == "value":
            # A leaf question that confirms a value read from the sentence (it carries
            # lifted_type) also takes another value: "no, 40 cm".
            if self.question.lifted_type is None or answer.value is None:
                raise AnswerError("Please answer yes or no.")
            if answer.value <= 0:
                raise AnswerError("The value has to be greater than zero.")
        self._advance(answer)
        return self.question

    def _names_something(self, text: str) -> bool:
        """Does ``text`` name any element of the domain (exactly or through WordNet)?"""
        scorer = self.state.scorer
        if scorer is not None:
            return any(v > 0 for v in scorer.score(text).values.values())
        from parsec_tui.core.feedback import normalise

        return bool(set(normalise(text)) & self.domain.vocabulary())


def _example(unit: str | None) -> str:
    return {"m": "'30 cm' or 'a foot'", "deg": "'15 degrees'", "m/s": "'10 cm/s'"}.get(unit or "", "'30 cm'")

"""The dialogue engine: one resumable constraint-discovery dialogue (Algorithm 1,
lines 5-13, with Algorithm 2's AskQuestion), driven by whoever answers.

    dialogue = Dialogue(tree, scorer, "the cup spilled", method="tree-nlp", seed=3)
    q = dialogue.question
    while q is not None:
        q = dialogue.answer(respond(q))      # Answer.yes() / .no() / .of_value(0.3)
    dialogue.outcome.constraint

The TUI, ``ask``, scripted runs, the simulated user and ``eval`` all drive this class;
a query method (``core/methods/``) is a generator that yields Questions and receives
Answers, so the engine holds no driver-specific logic.
"""

from __future__ import annotations

from collections.abc import Iterable

from parsec_tui.core.answers import AnswerError, parse_answer, polarity
from parsec_tui.core.domain import Constraint, Domain
from parsec_tui.core.feedback import ElementScores, FeedbackScorer
from parsec_tui.core.grounding import Grounding
from parsec_tui.core.methods import get_method
from parsec_tui.core.state import DialogueState, Lexicon
from parsec_tui.core.text import words
from parsec_tui.core.tree import ParsecTree
from parsec_tui.core.turns import VALUE, Answer, Outcome, Question
from parsec_tui.core.units import value_example


class Dialogue:
    """One resumable constraint-discovery dialogue.

    ``question`` is the pending question (None once finished); ``answer()`` takes the
    user's reply and returns the next question; ``outcome`` is set when finished.
    """

    def __init__(self, tree: ParsecTree, scorer: FeedbackScorer | None, explanation: str,
                 method: str = "tree-nlp", *, seed: int | None = 0, exclude: Iterable[str] = (),
                 grounding: Grounding | None = None, scores: ElementScores | None = None,
                 lexicon: Lexicon | None = None):
        """``lexicon``: words this person taught before (read, and taught what this
        dialogue confirms); None learns nothing."""
        self.explanation = explanation
        self.method_name = method
        self.method = get_method(method)
        if scores is None:
            if scorer is None:
                raise ValueError("Dialogue needs a FeedbackScorer or precomputed scores")
            scores = scorer.score(explanation)
        self.state = DialogueState(tree, scores, seed, exclude, grounding, scorer, lexicon)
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
            answer = parse_answer(answer, self.question)
        if self.question.kind == VALUE:
            if answer.kind == "yes" and self.question.suggested is not None:
                answer = Answer.of_value(self.question.suggested, answer.text)
            if answer.kind == "unsure":  # the answer parser offers "not sure"; say what helps
                raise AnswerError(f"I need a value to plan with; a rough guess is fine, "
                                  f"e.g. {value_example(self.question.unit)}.")
            if answer.kind != "value" or answer.value is None:
                raise AnswerError(f"Please give a value, e.g. {value_example(self.question.unit)}.")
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
        return bool(set(words(text)) & self.domain.vocabulary())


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

from collections.abc import Iterable, Sequence

from parsec_tui.core.answers import AnswerError, other_content, parse_answer, polarity, quantity_noun, unsure_value
from parsec_tui.errors import ExplanationError
from parsec_tui.core.domain import Constraint, Domain
from parsec_tui.core.feedback import ElementScores, FeedbackScorer
from parsec_tui.core.grounding import Grounding
from parsec_tui.core.methods import get_method
from parsec_tui.core.quantities import find_quantities
from parsec_tui.core.state import DialogueState, Lexicon
from parsec_tui.core.text import MAX_ANSWER_CHARS, explanation_problem, quoted, words
from parsec_tui.core.tree import ParsecTree
from parsec_tui.core.turns import CHOICE, VALUE, Answer, Outcome, Question
from parsec_tui.core.units import value_example
from parsec_tui.core.why import why_asked


def names_other_thing(text: str, constraint: Constraint, domain, scorer) -> bool:
    """Does ``text`` name a thing (exactly) that is none of ``constraint``'s arguments,
    nor a part or the whole of one, or a kind of thing none of them is? ("30 cm from the
    child", "be more careful with people" about the cup's tilt: a new wish.)"""
    related = domain.related_things(constraint.args)
    kinds = set(constraint.function.params)
    for element, v in scorer.score(text).values.items():
        kind = domain.types.get(element)
        if kind is not None and not kind.lifted and v >= 1.0 and element not in kinds:
            return True
        value = domain.values.get(element)
        if value is None or domain.types[value.type].lifted or v < 1.0:
            continue
        if element not in related:
            return True
    return False

class Dialogue:
    """One resumable constraint-discovery dialogue.

    ``question`` is the pending question (None once finished); ``answer()`` takes the
    user's reply and returns the next question; ``outcome`` is set when finished.
    """

    def __init__(self, tree: ParsecTree, scorer: FeedbackScorer | None, explanation: str,
                 method: str = "tree-nlp", *, seed: int | None = 0, exclude: Iterable[str] = (),
                 grounding: Grounding | None = None, scores: ElementScores | None = None,
                 lexicon: Lexicon | None = None, heard: Sequence[tuple[int, str]] = ()):
        """``lexicon``: words this person taught before (read, and taught what this
        dialogue confirms); None learns nothing. ``heard``: the person's yes/no answers in
        the session's earlier dialogues (``DialogueState.heard_answers``). An explanation longer than a few
        sentences raises ExplanationError (``check_explanation``)."""
        check_explanation(explanation)
        self.explanation = explanation
        self.method_name = method
        self.method = get_method(method)
        if scores is None:
            if scorer is None:
                raise ValueError("Dialogue needs a FeedbackScorer or precomputed scores")
            scores = scorer.score(explanation)
        self.state = DialogueState(tree, scores, seed, exclude, grounding, scorer, lexicon, heard)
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
                                   list(self.state.turns), self.method_name, self.explanation,
                                   self.state.choice_questions)

    def answer(self, answer: Answer | str) -> Question | None:
        """Give the answer to the pending question; returns the next one (or None)."""
        if self.question is None:
            raise AnswerError("The dialogue is over; there is no question to answer.")
        text = answer if isinstance(answer, str) else answer.text
        if len(text) > MAX_ANSWER_CHARS:
            raise AnswerError(f"That answer is too long for me ({len(text):,} characters); please "
                              "answer in a few words: yes, no, not sure, or what you meant.")
        if isinstance(answer, str):
            try:
                answer = parse_answer(answer, self.question)
            except AnswerError:
                # "the cup tilted", "it spilled": the option whose constraint the words speak for
                chosen = self._choice_by_meaning(answer) if self.question.kind == CHOICE else None
                if chosen is None:
                    raise
                answer = Answer.of_choice(chosen, answer)
        if answer.kind == "why":  # not an answer: the question stays open, nothing is recorded
            return self.question
        if self.question.kind == CHOICE:
            if answer.kind not in ("choice", "unsure"):
                raise AnswerError(f"Say a number from 1 to {len(self.question.options)}, or what you noticed.")
        elif self.question.kind == VALUE:
            if answer.kind == "yes" and self.question.suggested is not None:
                answer = Answer.of_value(self.question.suggested, answer.text)
            if answer.kind == "unsure":  # the prompt offers "not sure": the robot chooses, and says so
                answer = unsure_value(self.question, text=answer.text) or answer
            if answer.kind != "value" or answer.value is None:
                raise AnswerError(f"Please give a value, e.g. {value_example(self.question.unit)}.")
            self._check_value(self.question.lifted_type, answer.value)
        elif answer.kind == "correction" and (kind := self._only_another_quantity(answer.text)):
            # "30 cm" at "Should I keep the cup upright?": typed ahead for the value question
            # of the fix before, or meant for another; no yes and no no, so no answer (read
            # as a correction, it dropped the cup's question and steered to a distance)
            value = f", or a value like {value_example(self.question.unit)}"
            raise AnswerError(f"\"{quoted(answer.text)}\" is {kind}, and this question is not about one: "
                              f"{self.question.text} Please answer yes, no or not sure{value}.")
        elif answer.kind == "correction" and not self._names_something(answer.text):
            # "banana" (or "no, the spoon") names nothing the robot knows: it is no
            # correction. With a "no" in it, it is a plain no; otherwise it is no answer.
            if polarity(answer.text) != "no":
                raise AnswerError(
                    f"I didn't catch a yes or a no in \"{quoted(answer.text)}\". Please answer yes, no or "
                    "not sure, or say what you meant, like \"no, the bowl\".")
            answer = Answer.no(answer.text)
        elif answer.kind == "value" and self.question.parts:
            # the whole reading takes a value for the part of its kind ("yes, but 40 cm");
            # one that names something else too corrects the proposal instead
            said = [(part, v) for part, v in zip(self.question.parts, answer.part_values) if v is not None]
            if not said:
                raise AnswerError("Please answer yes or no.")
            if any(self._names_other(answer.text, part.proposed) for part, _ in said):
                answer = Answer.correction(answer.text)
            for part, v in said if answer.kind == "value" else ():
                self._check_value(part.lifted_type, v, part.unit)
        elif answer.kind == "value":
            # A leaf question with a value type also takes a value: "20 degrees", "no, 40
            # cm", "30 cm is enough". One that names something else too ("40 cm from
            # the child") corrects the proposal instead.
            if self.question.lifted_type is None or answer.value is None:
                raise AnswerError("Please answer yes or no.")
            if self._names_other(answer.text, self.question.proposed):
                answer = Answer.correction(answer.text)
            else:
                self._check_value(self.question.lifted_type, answer.value)
        self._advance(answer)
        return self.question

    def why(self) -> str:
        """Why the pending question is asked, in plain words (``core.why``)."""
        if self.question is None:
            return "There is no question open."
        return why_asked(self.state, self.question, self.explanation)

    def _choice_by_meaning(self, text: str) -> int | None:
        """The option (0-based) whose constraint the words of ``text`` support most, as the
        explanation's scorer reads them (its things, and its kind through WordNet: "tilted"
        speaks for an angle); None when no option, or more than one, is best."""
        scorer = self.state.scorer
        if scorer is None:
            return None
        values = scorer.score(text).values
        support = []
        for i, (_, c) in enumerate(self.question.options):
            if c is not None:
                elements = set(c.args) | set(c.function.params)
                support.append((sum(values.get(e, 0.0) for e in elements), i))
        support.sort(reverse=True)
        if not support or support[0][0] <= 0 or (len(support) > 1 and support[1][0] >= support[0][0] - 0.5):
            return None
        return support[0][1]

    def _check_value(self, lifted_type: str | None, value: float, unit: str | None = None) -> None:
        """A value no limit of its kind can mean (400°, a million miles) is asked back, in
        words, never planned with (``unit``: the one to give an example in, the question's)."""
        if not value > 0 or value != value:
            raise AnswerError("The value has to be greater than zero.")
        kind = self.domain.types.get(lifted_type) if lifted_type else None
        why = kind.implausible(value) if kind is not None else None
        if why:
            raise AnswerError(f"{why[:1].upper()}{why[1:]}; what value should I use, e.g. "
                              f"{value_example(unit or self.question.unit)}?")

    def _names_other(self, text: str, proposed: Constraint | None) -> bool:
        scorer = self.state.scorer
        if proposed is None or scorer is None:
            return False
        return names_other_thing(text, proposed, self.domain, scorer)

    def _only_another_quantity(self, text: str) -> str | None:
        """'a distance' when ``text`` is nothing but a quantity ("30 cm") of a kind the question
        does not ask, said with no yes or no; else None."""
        if polarity(text) is not None or self.question.lifted_type is None:
            return None  # at "Is it about the cup?" a distance still says what it is about
        said = find_quantities(text)
        if not said or any(q.lifted_type == self.question.lifted_type for q in said) or other_content(text):
            return None
        return quantity_noun(said[0].lifted_type)

    def _names_something(self, text: str) -> bool:
        """Does ``text`` name any element of the domain (exactly or through WordNet)?"""
        scorer = self.state.scorer
        if scorer is not None:
            return any(v > 0 for v in scorer.score(text).values.values())
        return bool(set(words(text)) & self.domain.vocabulary())



def check_explanation(text: str) -> None:
    """Raise ExplanationError when ``text`` is too long to be one explanation (before
    anything scores it: a 100 KB text would take minutes)."""
    problem = explanation_problem(text)
    if problem:
        raise ExplanationError(problem)

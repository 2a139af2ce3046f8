""""Why?" at any question: the reason from the dialogue's own evidence (the words that
scored the question's things, the method's belief, what the failed run measured, the
answers so far); the question stays open and no question is counted. Sentences and
measurements here are written for the tests."""

import pytest

from parsec_tui.core.answers import asks_why, parse_answer
from parsec_tui.core.turns import CHOICE, YES_NO
from tests.core.conftest import measured_dialogue as start  # the failed plan both test files share


@pytest.mark.parametrize("text", ["why", "why?", "Why do you ask?", "why is that", "how come?", "but why?",
                                  "why do you want to know"])
def test_a_question_about_the_question_is_recognised(text):
    assert asks_why(text) and parse_answer(text).kind == "why"


@pytest.mark.parametrize("text", ["why did you tilt the cup", "yes", "no, why would it", "the cup",
                                  "what about the bowl?", "I don't understand why you tipped the cup",
                                  # a meaning question with an answer after it is that answer
                                  "what did you mean? no, the cup", "what is the point, keep it 10 cm lower"])
def test_an_answer_or_an_explanation_is_no_why(text):
    assert not asks_why(text)


@pytest.mark.parametrize("text", ["what do you mean by offset", "What does that mean?", "huh?", "sorry?",
                                  "I don't understand", "i dont get it"])
def test_asking_what_the_question_means_is_no_answer(kitchen, text):
    # "what do you mean by offset" at "If I keep the phone above the charging pad ...,
    # the horizontal offset ... Shall I?" was read as a correction: a no to the phone's
    # place, and the next question proposed the arm's
    assert asks_why(text) and parse_answer(text).kind == "why"
    dialogue = start(kitchen, "you came too close to me")
    q = dialogue.question
    assert dialogue.answer(text) is q and dialogue.state.turns == []


def test_why_names_the_words_the_belief_and_the_measurement(kitchen):
    dialogue = start(kitchen, "you spilled my coffee")
    q = dialogue.question
    assert q.proposed.key == "upright(cup, angle)"
    why = dialogue.why()
    assert "“coffee” (the cup)" in why and "“spilled” (an angle)" in why  # the scorer's evidence
    assert "% of my belief" in why  # the posterior
    assert "largest tilt 62" in why  # the failed run's measurement


def test_why_leaves_the_question_open_and_counts_nothing(kitchen):
    dialogue = start(kitchen, "you came too close to me")
    q = dialogue.question
    assert dialogue.answer("why?") is q and dialogue.question is q
    assert dialogue.state.turns == [] and dialogue.state.yes_no_questions == 0
    while q is not None:
        q = dialogue.answer("yes" if q.kind == YES_NO else "30 cm")
    assert dialogue.outcome.all_questions == dialogue.outcome.yes_no_questions + dialogue.outcome.followups


def test_why_at_the_choice_question_says_what_the_list_is(kitchen):
    dialogue = start(kitchen, "that was bad")
    assert dialogue.question.kind == CHOICE
    assert "names no relation or quantity" in dialogue.why() and "failed run" in dialogue.why()
    q = dialogue.answer("1")
    assert "So far you said option 1" in dialogue.why()
    assert q is dialogue.question


def test_why_for_the_paper_methods_says_the_score(kitchen):
    dialogue = start(kitchen, "it went too fast", method="tree-nlp")
    why = dialogue.why()
    assert "“fast” (a speed)" in why and "highest score" in why


def test_why_at_a_value_question_says_what_was_measured(kitchen):
    dialogue = start(kitchen, "you came too close to me")
    q = dialogue.question
    while q.kind != "value":
        q = dialogue.answer("yes")
    assert "I need a limit to plan with" in dialogue.why() and "9 cm" in dialogue.why()

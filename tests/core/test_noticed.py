"""What I noticed: when the explanation names little, one choice question lists what the
failed plan measured as wrong, one option per relation, and "something else"; it is one
question, answered by number, letter or words, and the simulated user answers it truthfully.
Sentences and measurements here are written for the tests."""

import numpy as np
import pytest

from parsec_tui.core.answers import parse_answer
from parsec_tui.core.dialogue import Dialogue
from parsec_tui.core.simulated_user import SimulatedUser
from parsec_tui.core.turns import CHOICE, YES_NO
from parsec_tui.errors import AnswerError
from parsec_tui.evaluation.results import MethodTable
from tests.core.conftest import measured_dialogue as start  # the failed plan both test files share


def wanted(domain, key, value):
    c = domain.constraint(key)
    return c.with_value(c.lifted_types(domain)[0], value)


def test_a_vague_explanation_gets_one_choice_question_one_option_per_relation(kitchen):
    q = start(kitchen, "that was bad").question
    assert q.kind == CHOICE
    functions = [c.function.name for _, c in q.options if c is not None]
    assert len(functions) == len(set(functions)) >= 2  # the cup's and the arm's top speed: one option
    assert q.options[-1] == ("something else", None)
    assert "1) " in q.text and "something else" in q.text
    assert any("largest tilt 62" in text for text, _ in q.options)


def test_the_simulated_user_picks_the_intended_one_and_it_costs_one_question(kitchen):
    domain = kitchen[0]
    for method in ("eig", "eig-multi", "eig-robust"):
        dialogue = start(kitchen, "that was bad", method)
        user = SimulatedUser(domain, [wanted(domain, "upright(cup, angle)", 20.0)])
        q = dialogue.question
        first = user.respond(q)
        assert q.kind == CHOICE and q.options[first.choice][1].key == "upright(cup, angle)"
        q = dialogue.answer(first)
        assert q.kind == YES_NO and q.proposed is not None and q.proposed.key == "upright(cup, angle)"
        while q is not None:
            q = dialogue.answer(user.respond(q))
        outcome = dialogue.outcome
        assert outcome.constraint.key == "upright(cup, angle)"
        assert outcome.choice_questions == 1 and outcome.yes_no_questions <= 2
        assert outcome.all_questions == outcome.yes_no_questions + outcome.followups + 1


def test_something_else_says_no_to_every_listed_one(kitchen):
    domain = kitchen[0]
    dialogue = start(kitchen, "that was bad")
    listed = {c.key for _, c in dialogue.question.options if c is not None}
    intended = next(k for k in ("max_speed(arm, speed)", "max_speed(cup, speed)") if k not in listed)
    user = SimulatedUser(domain, [wanted(domain, intended, 0.1)])
    answer = user.respond(dialogue.question)
    assert answer.text == "something else"
    q = dialogue.answer(answer)
    assert q.proposed is None or q.proposed.key not in listed
    while q is not None:
        q = dialogue.answer(user.respond(q))
    assert dialogue.outcome.constraint.key == intended


def test_an_explanation_that_names_the_problem_asks_no_choice(kitchen):
    q = start(kitchen, "keep the cup upright").question
    assert q.kind == YES_NO


def test_no_choice_without_a_failed_plan(kitchen):
    domain, tree, scorer = kitchen
    assert Dialogue(tree, scorer, "that was bad", "eig-multi", seed=0).question.kind != CHOICE


@pytest.mark.parametrize("said, index", [
    ("2", 1), ("2.", 1), ("option 1", 0), ("the second one", 1), ("b", 1), ("first", 0),
    ("something else", -1), ("none of those", -1), ("no", -1),
])
def test_a_choice_is_answered_by_number_letter_or_words(kitchen, said, index):
    q = start(kitchen, "that was bad").question
    answer = parse_answer(said, q)
    assert answer.kind == "choice" and answer.choice == index % len(q.options)


def test_a_choice_answered_by_its_words(kitchen):
    q = start(kitchen, "that was bad").question
    i = next(i for i, (text, _) in enumerate(q.options) if "tilt" in text)
    assert parse_answer("the tilt", q).choice == i
    assert parse_answer("not sure", q).kind == "unsure"


@pytest.mark.parametrize("said", ["9", "banana", "yes"])
def test_a_choice_that_cannot_be_read_is_asked_again(kitchen, said):
    dialogue = start(kitchen, "that was bad")
    q = dialogue.question
    with pytest.raises(AnswerError):
        dialogue.answer(said)
    assert dialogue.question is q  # still standing


def test_not_sure_to_the_choice_learns_nothing_and_goes_on(kitchen):
    dialogue = start(kitchen, "that was bad")
    q = dialogue.answer("not sure")
    assert q is not None and q.kind != CHOICE


def test_eval_counts_yes_no_and_all_questions_apart():
    questions, followups, choices = np.array([[2.0, 1.0]]), np.array([[1.0, 0.0]]), np.array([[1.0, 1.0]])
    table = MethodTable("eig-multi", questions, followups, np.ones_like(questions, dtype=bool), choices)
    assert table.all_questions.tolist() == [[4.0, 2.0]]
    assert MethodTable("nlp", questions, followups, np.ones_like(questions, dtype=bool)).all_questions.tolist() \
        == [[3.0, 1.0]]


@pytest.mark.parametrize("said, key", [("the cup tilted", "upright(cup, angle)"), ("it spilled", "upright(cup, angle)"),
                                       ("you came too close to me", "min_distance(arm, alex, distance)")])
def test_a_choice_answered_in_words_of_its_meaning(kitchen, said, key):
    """Words no option shares ("tilted", "spilled") choose through the explanation's scorer:
    the option whose constraint they speak for."""
    dialogue = start(kitchen, "that was bad")
    q = dialogue.question
    dialogue.answer(said)
    question, answer = dialogue.state.turns[-1]
    assert question is q and answer.kind == "choice" and q.options[answer.choice][1].key == key


def test_words_that_speak_for_two_options_alike_are_asked_back(kitchen):
    dialogue = start(kitchen, "that was bad")
    q = dialogue.question
    with pytest.raises(AnswerError):
        dialogue.answer("the robot arm")  # the arm's speed or its distance from Alex
    assert dialogue.question is q

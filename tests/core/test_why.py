""""Why?" at any question: the reason from the dialogue's own evidence (the words that
scored the question's things, the method's belief, what the failed run measured, the
answers so far); the question stays open and no question is counted. Sentences and
measurements here are written for the tests."""

from pathlib import Path

import pytest

from parsec_tui.core.answers import asks_why, parse_answer
from parsec_tui.core.dialogue import Dialogue
from parsec_tui.core.domain import load_domain
from parsec_tui.core.feedback import FeedbackScorer
from parsec_tui.core.tree import ParsecTree
from parsec_tui.core.turns import CHOICE, YES_NO

ROOT = Path(__file__).resolve().parents[2]
MEASURED = {"upright(cup, angle)": 62.0, "max_speed(cup, speed)": 0.9, "max_speed(arm, speed)": 1.0,
            "min_distance(arm, alex, distance)": 0.09}


class Measured:
    """A failed plan that broke the listed constraints, with what it measured."""

    def violated(self, c):
        return c.key in MEASURED if not c.lifted else None

    def measured(self, c):
        return MEASURED.get(c.key)

    def preview(self, c):
        return None

    def noticed(self, c):
        words = {"upright": "largest tilt", "max_speed": "top speed", "min_distance": "closest distance"}
        return f"{words[c.function.name]} {MEASURED[c.key]:g}" if c.key in MEASURED else None


@pytest.fixture(scope="module")
def kitchen():
    domain = load_domain(ROOT / "scenarios/domains/kitchen.yaml")
    return domain, ParsecTree.build(domain), FeedbackScorer(domain)


@pytest.mark.parametrize("text", ["why", "why?", "Why do you ask?", "why is that", "how come?", "but why?",
                                  "why do you want to know"])
def test_a_question_about_the_question_is_recognised(text):
    assert asks_why(text) and parse_answer(text).kind == "why"


@pytest.mark.parametrize("text", ["why did you tilt the cup", "yes", "no, why would it", "the cup"])
def test_an_answer_or_an_explanation_is_no_why(text):
    assert not asks_why(text)


def start(kitchen, text, method="eig-multi"):
    domain, tree, scorer = kitchen
    return Dialogue(tree, scorer, text, method, seed=0, grounding=Measured())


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

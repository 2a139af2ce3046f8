"""Bad or surprising answers the dialogue must survive: a value given to a yes/no question,
values no limit can mean, very long answers and explanations (reliability review I01,
I05, I07, I08, I13, E03). Sentences written for these tests."""

from pathlib import Path

import pytest

from parsec_tui.core.dialogue import Dialogue, check_explanation
from parsec_tui.core.domain import load_domain
from parsec_tui.core.feedback import FeedbackScorer
from parsec_tui.core.tree import ParsecTree
from parsec_tui.errors import AnswerError, ExplanationError

ROOT = Path(__file__).resolve().parents[2]
ALL_METHODS = ["nlp", "tree-nlp", "eig", "eig-multi"]


@pytest.fixture(scope="module")
def kitchen():
    domain = load_domain(ROOT / "scenarios/domains/kitchen.yaml")
    return domain, ParsecTree.build(domain), FeedbackScorer(domain)


def dialogue_at_leaf(kitchen, text, key, method):
    """A dialogue answered "no" until it asks the leaf ``key`` (the nodes on its way "yes")."""
    domain, tree, scorer = kitchen
    dialogue = Dialogue(tree, scorer, text, method, seed=0)
    wanted = domain.constraint(key)
    for _ in range(40):
        q = dialogue.question
        if q.proposed is not None and q.proposed.key == key and q.kind == "yes_no":
            return dialogue
        relevant = q.node.param_set <= wanted.parameters if q.node.kind != "type" else \
            q.node.params[0] in wanted.function.params
        dialogue.answer("yes" if relevant and q.proposed is None else "no")
    raise AssertionError(f"{method} never asked {key}")


@pytest.mark.parametrize("method", ALL_METHODS)
@pytest.mark.parametrize("reply", ["20 degrees", "yes, 20 degrees", "ok, 20° then"])
def test_a_value_given_to_the_leaf_question_confirms_it_with_that_value(kitchen, method, reply):
    dialogue = dialogue_at_leaf(kitchen, "keep the cup upright", "upright(cup, angle)", method)
    assert dialogue.answer(reply) is None  # no follow-up: the value was given
    outcome = dialogue.outcome
    assert outcome.constraint.key == "upright(cup, angle)"
    assert outcome.constraint.value("angle") == pytest.approx(20.0)
    assert outcome.followups == 0


@pytest.mark.parametrize("reply, words", [
    ("400 degrees", "more than any angle"),
    ("1e308 degrees", "more than any angle"),
])
def test_an_implausible_angle_is_asked_back_never_accepted(kitchen, reply, words):
    dialogue = dialogue_at_leaf(kitchen, "keep the cup upright", "upright(cup, angle)", "eig")
    question = dialogue.answer("yes")
    assert question.kind == "value"
    with pytest.raises(AnswerError, match=words) as refused:
        dialogue.answer(reply)
    assert len(str(refused.value)) < 200  # 1e308 is not printed with its 300 digits
    assert dialogue.question is question  # still standing
    assert dialogue.answer("15 degrees") is None
    assert dialogue.outcome.constraint.value("angle") == pytest.approx(15.0)


def test_an_implausible_value_on_the_yes_no_question_is_refused_too(kitchen):
    dialogue = dialogue_at_leaf(kitchen, "keep the cup upright", "upright(cup, angle)", "eig-multi")
    question = dialogue.question
    with pytest.raises(AnswerError, match="180°"):
        dialogue.answer("yes, 400 degrees")
    assert dialogue.question is question


def test_a_million_miles_is_no_distance_limit(kitchen):
    domain, tree, scorer = kitchen
    dialogue = Dialogue(tree, scorer, "robot arm, keep away from Alex", "eig", seed=0)
    q = dialogue.question
    while q.kind != "value":
        q = dialogue.answer("yes")
    with pytest.raises(AnswerError, match="more than any distance"):
        dialogue.answer("a million miles")
    assert dialogue.answer("40 cm") is None
    assert dialogue.outcome.constraint.value("distance") == pytest.approx(0.4)


def test_an_implausible_value_in_the_explanation_is_not_used(kitchen):
    domain, tree, scorer = kitchen
    dialogue = Dialogue(tree, scorer, "keep the cup upright, 400 degrees at most", "eig", seed=0)
    q = dialogue.question
    assert "400" not in q.text
    while q is not None and q.kind != "value":
        q = dialogue.answer("yes")
    assert q is not None and q.kind == "value"  # asked, since 400° bounds nothing


def test_a_huge_answer_is_refused_without_echoing_it(kitchen):
    dialogue = dialogue_at_leaf(kitchen, "keep the cup upright", "upright(cup, angle)", "eig")
    with pytest.raises(AnswerError) as refused:
        dialogue.answer("y" * 100_000)
    assert len(str(refused.value)) < 200 and "100,000 characters" in str(refused.value)
    with pytest.raises(AnswerError) as unread:
        dialogue.answer("blorp " * 40)
    assert len(str(unread.value)) < 250  # quoted in part, not whole


def test_a_long_explanation_gets_a_clear_message_before_any_work(kitchen):
    domain, tree, scorer = kitchen
    long_text = "The cup spilled. " * 7000
    with pytest.raises(ExplanationError, match="too long") as refused:
        Dialogue(tree, scorer, long_text, "eig-multi")
    assert len(str(refused.value)) < 200
    check_explanation("You spilled the coffee. Keep the cup upright and stay away from me, please.")
    with pytest.raises(ExplanationError):
        check_explanation("word " * 200)  # one sentence, but no short one

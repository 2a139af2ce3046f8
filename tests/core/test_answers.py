"""parse_answer: yes/no/unsure by lexical polarity with negation, corrections, values."""

from types import SimpleNamespace

import pytest

from parsec_tui.core.answers import AnswerError, correction_text, parse_answer, polarity, rejected_text

YES_NO = SimpleNamespace(kind="yes_no", lifted_type=None, proposed=None)
LEAF_30CM = SimpleNamespace(kind="yes_no", lifted_type="distance",
                            proposed=SimpleNamespace(value=lambda t: 0.3))
VALUE_DISTANCE = SimpleNamespace(kind="value", lifted_type="distance", proposed=None)
VALUE_ANGLE = SimpleNamespace(kind="value", lifted_type="angle", proposed=None)


@pytest.mark.parametrize("text", [
    "yes", "Yes!", "yeah", "yep", "yup", "sure", "correct", "right", "y", "ok", "okay",
    "absolutely", "definitely", "that's correct", "that is right", "I think so", "of course",
    "yes please", "go ahead", "yes, do it", "not wrong", "uh-huh", "exactly", "sure thing",
    "no wait, yes",
])
def test_yes(text):
    assert parse_answer(text, YES_NO).kind == "yes"


@pytest.mark.parametrize("text", [
    "no", "No.", "nope", "nah", "n", "wrong", "not really", "definitely not", "absolutely not",
    "that's not right", "that is incorrect", "I don't think so", "don't", "please don't",
    "nope, not at all", "not correct", "yes... no", "never", "no, not the cup",
])
def test_no(text):
    assert parse_answer(text, YES_NO).kind == "no"


@pytest.mark.parametrize("text", [
    "not sure", "I'm not sure", "I don't know", "dunno", "maybe", "perhaps", "partly",
    "no idea", "kind of", "sort of", "not quite", "not exactly", "hard to say", "I am not certain",
    "possibly", "hmm",
    # a negation reaches past "really" to the word it negates (these were yes or no)
    "not really sure", "I don't really know", "I can't really tell", "I'm not really certain",
    "not particularly sure",
])
def test_unsure_is_neutral(text):
    assert parse_answer(text, YES_NO).kind == "unsure"


@pytest.mark.parametrize("text, meant", [
    ("no, the bowl", "the bowl"),
    ("not the cup, the plate", "the plate"),
    ("the plate, not the cup", "the plate"),
    ("no I meant the bowl", "the bowl"),
    ("no, it's about the laptop", "it about the laptop"),  # the one contractions table drops 's
    ("wrong, the child", "the child"),
    ("the sponge", "the sponge"),
    ("not my hand but my head", "my head"),
])
def test_corrections(text, meant):
    answer = parse_answer(text, YES_NO)
    assert answer.kind == "correction"
    assert answer.text == text
    assert correction_text(answer.text) == meant


def test_rejected_part_of_a_correction():
    assert rejected_text("not the cup, the plate") == "the cup"
    assert correction_text("no, not the cup") == ""


@pytest.mark.parametrize("text, value", [
    ("yes but 40 cm", 0.4),
    ("no, 40 cm", 0.4),
    ("make it half a metre", 0.5),
    ("a bit farther", 0.38),  # relative to the proposed 30 cm, to the cm it is said in
    ("yes, at least a foot", 0.3048),
])
def test_value_inside_a_constraint_question(text, value):
    answer = parse_answer(text, LEAF_30CM)
    assert answer.kind == "value"
    assert answer.value == pytest.approx(value, abs=1e-3)


def test_correction_with_value_is_a_correction():
    assert parse_answer("no, the bowl, 40cm", LEAF_30CM).kind == "correction"


@pytest.mark.parametrize("text, value", [
    ("30", 0.30), ("30 cm", 0.30), ("a foot", 0.3048), ("half a metre", 0.5),
    ("fifteen centimetres please", 0.15), ("at least 1 m", 1.0),
    # a fraction of a unit is a value, not a multiple of the value in play (these were refused,
    # and "quarter of a metre" was 1 m)
    ("a quarter of a metre", 0.25), ("about a quarter of a metre", 0.25), ("quarter of a metre", 0.25),
    ("the quarter of a metre", 0.25), ("half of a metre", 0.5), ("a fifth of a metre", 0.2),
])
def test_value_questions(text, value):
    answer = parse_answer(text, VALUE_DISTANCE)
    assert answer.kind == "value" and answer.value == pytest.approx(value)


def test_bare_number_angle_is_degrees():
    assert parse_answer("10", VALUE_ANGLE).value == pytest.approx(10.0)


@pytest.mark.parametrize("text", ["not sure", "I don't know", "up to you", "whatever you think"])
def test_value_question_unsure_gets_a_value_the_robot_chooses_and_says(text):
    # the prompt offers "not sure", so it is never refused: without a measurement of the
    # failed run, the middle of the plausible limits, said in the answer's note
    answer = parse_answer(text, VALUE_DISTANCE)
    assert answer.kind == "value" and 0.05 < answer.value < 1.0
    assert "middle value" in answer.note


@pytest.mark.parametrize("text, fragment", [
    ("banana", "I need a distance"),
    ("10 degrees", "sounds like angle"),
    ("", "didn't get an answer"),
])
def test_value_question_errors_are_friendly(text, fragment):
    with pytest.raises(AnswerError) as err:
        parse_answer(text, VALUE_DISTANCE)
    assert fragment in str(err.value)


@pytest.mark.parametrize("text", ["that's it", "", "   ", "12"])
def test_yes_no_errors_are_friendly(text):
    with pytest.raises(AnswerError) as err:
        parse_answer(text, YES_NO)
    assert "yes" in str(err.value)


def test_polarity_none_without_polarity_words():
    assert polarity("the bowl") is None


def test_returns_engine_answer():
    from parsec_tui.core.turns import Answer

    assert isinstance(parse_answer("yes", YES_NO), Answer)


def test_a_quantity_of_another_kind_at_a_yes_no_question_is_no_answer_and_loses_the_question_not(kitchen):
    """"30 cm" typed ahead at "Should I keep the cup upright?" (session 11, tea_and_face in the
    TUI: the person expected the distance's value question) was read as a correction: the
    cup's question was dropped and the dialogue steered to a distance. Now it is no answer:
    said so, and the question stays open; "yes" then answers it. With a no ("no, 30 cm") it
    is still a correction, and a value of the question's own kind still answers it."""
    from tests.core.conftest import measured_dialogue

    from parsec_tui.core.turns import YES_NO

    dialogue = measured_dialogue(kitchen, "keep the cup upright")
    question = dialogue.question
    assert question.kind == YES_NO and question.proposed.key == "upright(cup, angle)"
    with pytest.raises(AnswerError) as error:
        dialogue.answer("30 cm")
    assert "is a distance" in str(error.value) and question.text in str(error.value)
    assert dialogue.question is question and not dialogue.state.turns
    dialogue.answer("20 degrees")  # its own kind: yes, with that value
    assert dialogue.outcome is not None and dialogue.outcome.constraint.key == "upright(cup, angle)"
    other = measured_dialogue(kitchen, "keep the cup upright")
    other.answer("no, 30 cm")
    assert other.state.turns[-1][1].kind == "correction"

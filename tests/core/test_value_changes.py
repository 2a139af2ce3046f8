"""Reading a value change from what a person says (core/value_changes.py), and the
dialogue taking it at a proposal or a value question. Sentences written for these tests
(data/value_corrections.tsv is the held-out test, run by bench/value_changes.py)."""

from pathlib import Path

import pytest

from parsec_tui.core.answers import parse_answer
from parsec_tui.core.dialogue import Dialogue
from parsec_tui.core.domain import load_domain
from parsec_tui.core.feedback import FeedbackScorer
from parsec_tui.core.tree import ParsecTree
from parsec_tui.core.turns import VALUE, YES_NO, Question
from parsec_tui.core.value_changes import read_value_change

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("text, lifted, current, bound, expected", [
    ("30 cm is enough", "distance", 0.5, "min", 0.30),
    ("ok, then 30 cm will do", "distance", 0.5, "min", 0.30),
    ("make it 20", "distance", 0.5, "min", 0.20),  # a bare number in the unit shown (cm)
    ("make it 2", "distance", 1.5, "min", 2.0),  # shown as 1.50 m: metres
    ("let's say 15", "angle", 30.0, "max", 15.0),
    ("not 50, 40", "distance", 0.5, "min", 0.40),
    ("40 rather than 50", "distance", 0.5, "min", 0.40),
    ("half a metre please", "distance", 0.3, "min", 0.50),
    ("a foot is plenty", "distance", 0.5, "min", 0.3048),
    ("no faster than 10 cm/s", "speed", 0.25, "max", 0.10),
    ("keep 30 cm from me then", "distance", 0.5, "min", 0.30),
    ("halve that", "distance", 0.5, "min", 0.25),
    ("half of that", "speed", 0.4, "max", 0.20),
    ("double it", "speed", 0.25, "max", 0.50),
    ("three times as far", "distance", 0.1, "min", 0.30),
    ("20% more", "speed", 0.25, "max", 0.30),
    ("a quarter less", "angle", 20.0, "max", 15.0),
    ("10 cm more", "distance", 0.5, "min", 0.60),
    ("5 degrees less", "angle", 20.0, "max", 15.0),
    ("5 cm closer", "distance", 0.3, "min", 0.25),
    ("reduce it by 10", "distance", 0.5, "min", 0.40),
    ("add 5 cm", "distance", 0.5, "min", 0.55),
    ("take 5 cm off", "distance", 0.5, "min", 0.45),
    ("can you do 35 instead?", "distance", 0.5, "min", 0.35),
    ("more like 10 degrees", "angle", 20.0, "max", 10.0),
])
def test_a_value_said_outright_or_as_a_multiple_or_offset(text, lifted, current, bound, expected):
    change = read_value_change(text, lifted, current=current, bound=bound)
    assert change is not None and change.value == pytest.approx(expected, rel=0.01)


@pytest.mark.parametrize("text, lifted, current, bound, direction", [
    ("a bit less", "distance", 0.5, "min", -1),
    ("closer is fine", "distance", 0.5, "min", -1),
    ("you can come nearer", "distance", 0.5, "min", -1),
    ("give me more room", "distance", 0.3, "min", 1),
    ("back off a bit", "distance", 0.3, "min", 1),
    ("that is too close", "distance", 0.3, "min", 1),
    ("not so close", "distance", 0.3, "min", 1),
    ("be stricter", "distance", 0.3, "min", 1),  # a larger minimum
    ("be stricter", "angle", 20.0, "max", -1),  # a smaller maximum
    ("relax it a little", "angle", 10.0, "max", 1),
    ("that's too strict", "speed", 0.05, "max", 1),
    ("more upright please", "angle", 20.0, "max", -1),
    ("let it tilt a bit more", "angle", 20.0, "max", 1),
    ("less tilt", "angle", 20.0, "max", -1),
    ("slower", "speed", 0.25, "max", -1),
    ("slow down", "speed", 0.25, "max", -1),
    ("it can speed up", "speed", 0.25, "max", 1),
    ("not that fast", "speed", 0.3, "max", -1),
    ("too much", "distance", 0.5, "min", -1),
    ("lower it", "speed", 0.3, "max", -1),
    ("bump it up", "distance", 0.2, "min", 1),
    ("less than that", "distance", 0.5, "min", -1),
    ("not so strict", "angle", 10.0, "max", 1),
    ("give it more slack", "distance", 0.5, "min", -1),
])
def test_a_direction_moves_the_value_in_force(text, lifted, current, bound, direction):
    change = read_value_change(text, lifted, current=current, bound=bound)
    assert change is not None and change.direction == direction


def test_degree_words_set_the_step():
    small = read_value_change("a bit less", "distance", current=0.5, bound="min")
    plain = read_value_change("less", "distance", current=0.5, bound="min")
    large = read_value_change("much less", "distance", current=0.5, bound="min")
    assert small.value > plain.value > large.value
    assert small.describe() == "40 cm, a bit less than 50 cm"


@pytest.mark.parametrize("text, lifted", [
    ("yes", "distance"), ("no, the bowl", "distance"), ("perfect, keep it", "angle"),
    ("slower", "distance"),  # a speed word says nothing about a distance
    ("farther", "speed"), ("that's fine", "speed"),
])
def test_no_change_when_none_is_asked(text, lifted):
    assert read_value_change(text, lifted, current=0.3, bound="min") is None


def test_a_relative_change_without_a_value_applies_to_the_failed_run():
    change = read_value_change("a bit farther", "distance", current=None, measured=0.09, bound="min")
    assert change.value == pytest.approx(0.11) and "the 9 cm the failed run measured" in change.describe()
    assert read_value_change("a bit farther", "distance") is None  # nothing to go by


@pytest.fixture(scope="module")
def kitchen():
    domain = load_domain(ROOT / "scenarios/domains/kitchen.yaml")
    return domain, ParsecTree.build(domain), FeedbackScorer(domain)


def proposal(domain, tree, key, **values):
    c = domain.constraint(key)
    for lifted, v in values.items():
        c = c.with_value(lifted, v)
    lifted = c.lifted_types(domain)[0]
    return Question(YES_NO, "?", tree.leaf(key), proposed=c, lifted_type=lifted, unit=domain.types[lifted].unit,
                    bound="min" if "min_distance" in key else "max", measured=0.09 if lifted == "distance" else 62.0)


@pytest.mark.parametrize("reply, value", [
    ("ok, then 30 cm is enough", 0.30), ("a bit less", 0.40), ("closer is fine", 0.33), ("make it 20", 0.20),
    ("halve that", 0.25), ("no, 40 cm", 0.40), ("yes, but 60 cm", 0.60),
])
def test_a_proposal_answered_with_a_value_change(kitchen, reply, value):
    domain, tree, _ = kitchen
    q = proposal(domain, tree, "min_distance(arm, alex, distance)", distance=0.5)
    answer = parse_answer(reply, q)
    assert answer.kind == "value" and answer.value == pytest.approx(value, abs=0.005)


def test_a_value_change_that_names_something_else_is_a_correction(kitchen):
    domain, tree, scorer = kitchen
    dialogue = Dialogue(tree, scorer, "robot arm, keep 50 cm away from Alex", "eig", seed=0)
    q = dialogue.question
    assert q.proposed.key == "min_distance(arm, alex, distance)"
    nxt = dialogue.answer("no, 40 cm from the child")
    assert dialogue.state.turns[-1][1].kind == "correction"
    assert nxt is not None and "child" in nxt.text.lower()


@pytest.mark.parametrize("reply, value, note", [
    # the middle of the limits people ask for past the 9 cm (9 cm to 1 m, log-uniform)
    ("not sure", 0.30, "the middle of the limits people usually ask for above the 9 cm the failed run measured"),
    ("just a little", 0.11, "a little more than the 9 cm"),
    ("a bit farther", 0.11, "a bit more than the 9 cm"),
    ("35 cm", 0.35, ""),
])
def test_the_value_question_takes_not_sure_and_a_little(kitchen, reply, value, note):
    domain, tree, _ = kitchen
    q = proposal(domain, tree, "min_distance(arm, alex, distance)")
    q = Question(VALUE, "How far?", q.node, proposed=q.proposed, lifted_type="distance", unit="m",
                 measured=0.09, bound="min")
    answer = parse_answer(reply, q)
    assert answer.kind == "value" and answer.value == pytest.approx(value, abs=0.006)
    assert note in answer.note


def test_not_sure_without_a_measurement_gets_a_middle_value_said_as_such(kitchen):
    domain, tree, scorer = kitchen
    dialogue = Dialogue(tree, scorer, "keep the cup upright", "eig", seed=0)
    q = dialogue.answer("yes")
    assert q.kind == VALUE
    assert dialogue.answer("not sure") is None
    turn = dialogue.state.turns[-1][1]
    assert "middle value" in turn.note
    assert 5.0 < dialogue.outcome.constraint.value("angle") < 60.0


@pytest.mark.parametrize("text, value, how", [
    ("a quarter of that", 0.1, "multiple"), ("half of it", 0.2, "multiple"), ("a quarter less", 0.3, "multiple"),
    ("make it a quarter of a metre", 0.25, "said"),  # was 0.1: read as a quarter of the 40 cm in play
    ("a third of a foot", 0.3048 / 3, "said"),
    # a fraction of a unit with "more"/"further" is an amount added, not a multiple of the value
    ("a quarter of a metre more", 0.65, "offset"), ("half a metre more", 0.9, "offset"),
    ("a quarter metre further", 0.65, "offset"), ("a quarter more", 0.5, "multiple"),
])
def test_a_fraction_of_a_unit_is_a_value_a_fraction_of_that_a_multiple(text, value, how):
    change = read_value_change(text, "distance", current=0.4)
    assert change is not None and change.how == how and change.value == pytest.approx(value, abs=1e-4)


@pytest.mark.parametrize("measured, reply, value, note", [
    # bottle_to_sam's failed run: 1.51 m/s; 1.51 / 1.5 = 1.0 m/s is no limit anyone asks for,
    # and the range's edge, 50 cm/s, was too fast for everyone who wants it slower than that
    (1.51, "not sure", 0.1, "the middle of the limits people usually ask for below the 1.51 m/s"),
    (0.3, "not sure", 0.08, "below the 30 cm/s"),  # inside the range: its middle below what was measured
    (1.51, "just a little", 1.21, "a little less than the 1.51 m/s"),  # a degree says how much
])
def test_not_sure_to_a_speed_leaves_a_limit_people_ask_for(kitchen, measured, reply, value, note):
    domain, tree, _ = kitchen
    q = proposal(domain, tree, "max_speed(arm, speed)")
    q = Question(VALUE, "How fast?", q.node, proposed=q.proposed, lifted_type="speed", unit="m/s",
                 measured=measured, bound="max")
    answer = parse_answer(reply, q)
    assert answer.kind == "value" and answer.value == pytest.approx(value, abs=0.006)
    assert note in answer.note


@pytest.mark.parametrize("reply, kind, value", [
    ("1", "yes", None), ("1.", "yes", None), (" 0 ", "no", None),
    ("1 cm/s", "value", 0.01), ("10", "value", 0.10),  # a unit, or another number: a value as before
])
def test_a_bare_one_at_a_yes_no_question_is_yes(kitchen, reply, kind, value):
    domain, tree, _ = kitchen
    q = proposal(domain, tree, "max_speed(arm, speed)")
    answer = parse_answer(reply, q)
    assert answer.kind == kind
    if value is not None:
        assert answer.value == pytest.approx(value)


def test_a_word_of_no_dimension_after_another_quantity_is_that_quantity_s():
    # "It still tilts too much." with the cup's tilt and the arm's distance in force: the
    # distance was loosened 28 -> 19 cm in the TUI (session 14); "too much" is the tilt's
    assert read_value_change("it still tilts too much", "distance", current=0.28, bound="min") is None
    tilt = read_value_change("it still tilts too much", "angle", current=42.0, bound="max")
    assert tilt is not None and tilt.value < 42.0
    # with no quantity named, "too much" still changes whatever value is in play
    assert read_value_change("still too much", "distance", current=0.28, bound="min").value < 0.28

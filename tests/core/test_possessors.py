"""Whose part a word for a part names: "the arm" (no possessor, in a scene with a robot) is the
robot's, "my arm" / "his hand" / "Alex's arm" a person's, and in "hit Alex in the face" Alex
says whose face. Sentences here are written for the tests, not taken from any corpus."""

import pytest

from parsec_tui.core.dialogue import Dialogue
from parsec_tui.core.methods.eig.evidence import MODIFIER_WEIGHT, evidence_from
from parsec_tui.core.simulated_user import SimulatedUser
from parsec_tui.core.state import DialogueState

from tests.core.test_bayesian_questioner import FakeGrounding, kitchen  # noqa: F401 - the fixture


def _values(kitchen, text):
    domain, tree, scorer = kitchen
    state = DialogueState(tree, scorer.score("x"), 0, scorer=scorer)
    ev = evidence_from(state, text)
    return {e: v for e, v in ev.values.items() if v > 0}


def test_a_part_with_a_determiner_and_no_possessor_is_the_robots(kitchen):
    v = _values(kitchen, "please keep the arm well clear of the laptop")
    assert v["arm"] == pytest.approx(1.0) and "alex_hands" not in v
    v = _values(kitchen, "move the hand away from the bowl")
    assert v["gripper"] == pytest.approx(1.0) and "alex_hands" not in v
    v = _values(kitchen, "move your hand away from the bowl")
    assert v["gripper"] == pytest.approx(1.0) and "alex_hands" not in v


def test_a_possessor_says_whose_part_it_is(kitchen):
    v = _values(kitchen, "you knocked my arm")  # the speaker's, though "you" names the robot arm
    assert v["alex_hands"] == pytest.approx(1.0) and v["arm"] < 1.0
    v = _values(kitchen, "mind his hand next time")
    assert v["alex_hands"] == pytest.approx(1.0) and "gripper" not in v
    v = _values(kitchen, "stay clear of Alex's arm")
    assert v["alex_hands"] == pytest.approx(1.0) and "arm" not in v


def test_a_verb_or_its_decides_nothing(kitchen):
    v = _values(kitchen, "keep its hand still")
    assert v["gripper"] == pytest.approx(1.0) and v["alex_hands"] == pytest.approx(1.0)
    # said as a verb before its object the word names no part at all (evidence.verb_positions)
    v = _values(kitchen, "tilt it less as you hand it over")
    assert "gripper" not in v and "alex_hands" not in v


def test_a_raised_possessor_says_whose_part_and_the_part_is_meant(kitchen):
    v = _values(kitchen, "you almost bumped Alex on the arm")
    assert v["alex_hands"] == pytest.approx(1.0)
    assert v["alex"] == pytest.approx(MODIFIER_WEIGHT)
    v = _values(kitchen, "you nearly hit me in the face")
    assert v["alex_head"] == pytest.approx(1.0) and v["alex"] == pytest.approx(MODIFIER_WEIGHT)


# a failed run that tilted the cup and came close to all of Alex, his hands as well as his head
BROKE = {"upright(cup, angle)": 62.0, "min_distance(arm, alex_head, distance)": 0.1,
         "min_distance(arm, alex_hands, distance)": 0.1, "min_distance(arm, alex, distance)": 0.1}


def test_the_arm_without_a_possessor_lets_two_fixes_be_confirmed_at_once(kitchen):
    domain, tree, scorer = kitchen
    wanted = [domain.constraint("upright(cup, angle)").with_value("angle", 20.0),
              domain.constraint("min_distance(arm, alex_head, distance)").with_value("distance", 0.3)]
    person = SimulatedUser(domain, wanted)
    dialogue = Dialogue(tree, scorer, "keep the cup upright and keep the arm 30 cm away from Alex's head",
                        "eig-multi", seed=0, grounding=FakeGrounding(BROKE, BROKE))
    q = dialogue.question
    assert q.parts and {p.proposed.key for p in q.parts} == {c.key for c in wanted}
    while q is not None:
        q = dialogue.answer(person.respond(q))
    assert dialogue.outcome.yes_no_questions == 1

"""The robot's "you" as the subject of what it did names what it carries too
(``evidence._read_doer_and_load``): "you brushed through the flowers" may be the arm or the
held bowl. Each test fails without the reading.

Sentences here are written for the tests, not taken from any corpus."""

import pytest

from tests.core.test_bayesian_questioner import kitchen  # noqa: F401 - the fixture
from tests.core.test_named_reading import Holding, _evidence


@pytest.mark.parametrize("text", [
    "you brushed right through the flowers",
    "you almost knocked the vase over",
    "whoa, you nearly clipped the laptop",
])
def test_you_who_did_it_names_the_held_thing_as_the_robot(kitchen, text):
    ev = _evidence(kitchen, text, Holding("bowl"))
    assert ev.values["bowl"] == pytest.approx(ev.values["arm"]) and ev.values["arm"] > 0


@pytest.mark.parametrize("text", [
    "you should go around the flowers",  # a request made to the robot
    "can you keep away from the vase",
    "your arm knocked the vase",  # the arm, said
])
def test_a_request_to_you_or_your_arm_names_no_held_thing(kitchen, text):
    assert _evidence(kitchen, text, Holding("bowl")).values.get("bowl", 0.0) == 0.0


def test_without_a_scene_you_is_the_robot_alone(kitchen):
    assert _evidence(kitchen, "you brushed right through the flowers").values.get("bowl", 0.0) == 0.0


def test_a_sentence_that_says_which_did_it_is_read_as_said(kitchen):
    # the arm said by a noun, or the held thing named elsewhere in the sentence: a piece of it
    # searched alone ("you got way too close to her face") names no held thing
    from parsec_tui.core.methods.eig.evidence import evidence_from
    from parsec_tui.core.state import DialogueState

    domain, tree, scorer = kitchen
    assert _evidence(kitchen, "you nearly hit Alex with your arm", Holding("bowl")).values.get("bowl", 0.0) == 0.0
    whole = "you got way too close to her face, keep the bowl level"
    state = DialogueState(tree, scorer.score(whole), 0, scorer=scorer, grounding=Holding("bowl"))
    assert evidence_from(state, "you got way too close to her face").values.get("bowl", 0.0) == 0.0
    alone = "you got way too close to her face"
    state = DialogueState(tree, scorer.score(alone), 0, scorer=scorer, grounding=Holding("bowl"))
    assert evidence_from(state, alone).values["bowl"] > 0.0

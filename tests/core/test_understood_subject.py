"""The understood subject of an imperative with no object, in the two-fix reading's pieces
(``eig._with_understood_subject``): "stop a foot away from Alex's head" is said to the robot,
whose arm is the figure, not the cup another piece named.

Sentences here are written for the tests, not taken from any corpus."""

import pytest

from parsec_tui.core.dialogue import Dialogue
from parsec_tui.core.methods.eig import _with_understood_subject
from parsec_tui.core.methods.eig.evidence import PRONOUN_WEIGHT, evidence_from
from parsec_tui.core.state import DialogueState


@pytest.mark.parametrize("piece, addressed", [
    ("stop a foot away from Alex's head", True),  # "a foot" is a measure, no object
    ("then stay well back from her", True),
    ("keep the mug away from Alex's head", False),  # the mug is the verb's object
    ("keep it away from her", False),
    ("the arm came too close", False),  # no imperative
])
def test_an_imperative_with_no_object_is_said_to_the_robot(kitchen, piece, addressed):
    domain, tree, scorer = kitchen
    state = DialogueState(tree, scorer.score(piece), 0, (), None, scorer, None)
    ev = _with_understood_subject(state, evidence_from(state, piece, state.scores, {}), scorer.wn)
    assert (ev.values.get("arm", 0.0) >= PRONOUN_WEIGHT) == (addressed or ev.values.get("arm", 0.0) >= 0.99)


def test_two_fixes_whose_second_piece_names_no_figure(kitchen, monkeypatch):
    # the sentence read as two fixes: the distance said to the robot is the arm's, not the
    # cup's the first piece named
    from parsec_tui.core.methods import eig
    domain, tree, scorer = kitchen
    readings = []
    real = eig._PosteriorMethod._whole_reading
    monkeypatch.setattr(eig._PosteriorMethod, "_whole_reading",
                        lambda self, *a: readings.append(real(self, *a)) or readings[-1])
    Dialogue(tree, scorer, "hold the mug straight, no more than 20 degrees, and stop a foot away from Alex's head",
             "eig-multi", seed=0)
    reading = readings[0]
    keys = [c.key for c in eig.LeafModel.of(tree).constraints]
    score = {tuple(sorted((keys[i], keys[j]))): v for (i, j), v in reading.pairs.items()}
    arm = score[("min_distance(arm, alex_head, distance)", "upright(cup, angle)")]
    cup = score[("min_distance(cup, alex_head, distance)", "upright(cup, angle)")]
    assert arm > cup

"""A genitive ("Alex's face") is a modifier of the thing after it, as "my coffee" is.
Sentences here are written for the tests, not taken from any corpus."""

import pytest

from parsec_tui.core.methods.eig.evidence import MODIFIER_WEIGHT, evidence_from
from parsec_tui.core.state import DialogueState

from tests.core.test_bayesian_questioner import kitchen  # noqa: F401 - the fixture


def test_a_genitive_names_the_thing_it_modifies(kitchen):
    domain, tree, scorer = kitchen
    state = DialogueState(tree, scorer.score("x"), 0, scorer=scorer)
    ev = evidence_from(state, "you came too close to Alex's face")
    assert ev.values["alex_head"] == pytest.approx(1.0)
    assert ev.values["alex"] == pytest.approx(MODIFIER_WEIGHT)
    # no genitive: both named as before
    ev = evidence_from(state, "you came too close to Alex, right at the face")
    assert ev.values["alex"] == pytest.approx(1.0) and ev.values["alex_head"] == pytest.approx(1.0)
    # a genitive before a word that names nothing leaves the genitive's own thing
    ev = evidence_from(state, "you came too close to Alex's seat")
    assert ev.values["alex"] == pytest.approx(1.0)
    # a part of another whole after a genitive is not that whole's: "the kid's head" is no
    # head of Alex's (the only head the domain knows)
    ev = evidence_from(state, "you swung way too close to the kid's head")
    assert ev.values["child"] == pytest.approx(1.0)
    assert ev.values["alex_head"] == pytest.approx(MODIFIER_WEIGHT)

"""A person explains again because something still goes wrong after a fix is in force:
the words that named the fix speak for no other leaf (``evidence.explained_by``), and a
sentence about another kind of thing is no value change of the fix (``names_other_thing``).

Sentences here are written for the tests, not taken from any corpus."""

from pathlib import Path

import pytest

from parsec_tui.core.dialogue import Dialogue, names_other_thing
from parsec_tui.core.domain import load_domain
from parsec_tui.core.feedback import FeedbackScorer
from parsec_tui.core.methods.eig.evidence import evidence_from, explained_by
from parsec_tui.core.state import DialogueState
from parsec_tui.core.tree import ParsecTree

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def kitchen():
    domain = load_domain(ROOT / "scenarios/domains/kitchen.yaml")
    return domain, ParsecTree.build(domain), FeedbackScorer(domain)


def test_the_words_of_a_fix_in_force_are_explained_by_it(kitchen):
    domain, tree, scorer = kitchen
    text = "You tipped the mug and came way too close to Alex's face."
    state = DialogueState(tree, scorer.score(text), 0, (), None, scorer, None)
    ev = evidence_from(state, text, state.scores, {})
    upright = domain.constraint("upright(cup, angle)")
    assert ev.values.get("cup", 0) >= 0.99 and ev.values.get("alex_head", 0) >= 0.99
    heard_again = explained_by(ev, domain, [upright])
    assert heard_again.values.get("cup", 0) == 0 and heard_again.values.get("angle", 0) == 0
    assert all(v == 0 for (v, _), fn in zip(heard_again.function_scores, domain.functions) if fn.name == "upright")
    assert heard_again.values["alex_head"] == ev.values["alex_head"]  # the other fault keeps its words
    assert explained_by(ev, domain, []) is ev  # a first round hears everything


def test_a_second_round_on_the_same_sentence_asks_for_the_other_fault_first(kitchen):
    domain, tree, scorer = kitchen
    text = "You tipped the mug and came way too close to Alex's face."
    again = Dialogue(tree, scorer, text, "eig", seed=0, exclude=["upright(cup, angle)"]).question
    # the mug and its tilt are explained by the fix in force: the face is what is left
    assert again.proposed is not None and again.proposed.function.name == "min_distance", again.text
    assert {"alex", "alex_head"} & set(again.proposed.args) and "cup" not in again.proposed.args


def test_a_sentence_about_another_kind_of_thing_is_no_value_change(kitchen):
    domain, _, scorer = kitchen
    upright = domain.constraint("upright(cup, angle)").with_value("angle", 20.0)
    assert names_other_thing("please be more careful with people", upright, domain, scorer)
    assert not names_other_thing("please be more careful with the mug", upright, domain, scorer)

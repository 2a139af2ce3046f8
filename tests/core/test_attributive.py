"""A relation word said as the adjective of a noun that names nothing of the scene ("next
time") names no relation of two things (``evidence.attributive_positions``). Sentences here
are written for the tests, not taken from any corpus."""

from parsec_tui.core.methods.eig.evidence import evidence_from
from parsec_tui.core.state import DialogueState

from tests.core.test_bayesian_questioner import kitchen  # noqa: F401 - the fixture


def _said(kitchen, text):
    domain, tree, scorer = kitchen
    state = DialogueState(tree, scorer.score(text), 0, scorer=scorer)
    ev = evidence_from(state, text)
    return ev, {fn.name for fn, (v, _) in zip(domain.functions, ev.function_scores) if v > 0}


def test_next_time_names_no_distance(kitchen):
    ev, said = _said(kitchen, "keep the mug upright next time")
    assert "max_distance" not in said and "min_distance" not in said
    assert ev.values.get("distance", 0.0) == 0.0
    assert "upright" in said


def test_next_to_a_thing_still_names_it(kitchen):
    _, said = _said(kitchen, "keep the mug next to the bowl")
    assert "max_distance" in said
    _, said = _said(kitchen, "keep the mug close next time")  # "close" before no noun: still a distance
    assert "max_distance" in said


def test_an_adjective_of_a_quantity_keeps_its_kind(kitchen):
    _, said = _said(kitchen, "that was a fast motion, next time go slower")
    assert "max_speed" in said


def test_a_preposition_with_an_unused_adjective_sense_still_names_its_relation(kitchen):
    # "above" has an adjective sense WordNet's counts never saw used (0, against 41 as an
    # adverb): "above waist height" is the preposition, and above is named
    _, said = _said(kitchen, "hold the mug above waist height")
    assert "above" in said

"""How the Bayesian questioner reads relations beyond single words (a question that objects
to what the robot did, a measure's direction, a preposition with its ground understood),
and answers carried from one search to the next.

Sentences here are written for the tests, not taken from any corpus."""

import numpy as np
import pytest

from parsec_tui.core.dialogue import Dialogue
from parsec_tui.core.methods.eig.evidence import complaint_positions
from parsec_tui.core.simulated_user import SimulatedUser

from tests.core.test_bayesian_questioner import assert_multi_finds_only, kitchen, run  # noqa: F401 - the fixture and the driver


def _evidence(kitchen, text):
    from parsec_tui.core.methods.eig.evidence import evidence_from
    from parsec_tui.core.state import DialogueState

    domain, tree, scorer = kitchen
    state = DialogueState(tree, scorer.score(text), 0, scorer=scorer)
    return state, evidence_from(state, text)


def _likelihood(kitchen, text):
    from parsec_tui.core.methods.eig.model import LeafModel, leaf_log_likelihood

    domain, tree, scorer = kitchen
    state, ev = _evidence(kitchen, text)
    model = LeafModel.of(tree)
    lik = leaf_log_likelihood(model, domain, ev)
    return {c.key: lik[j] for j, c in enumerate(model.constraints)}


def _relation_scores(kitchen, text, name):
    domain = kitchen[0]
    state, ev = _evidence(kitchen, text)
    return [ev.function_scores[i][0] for i, fn in enumerate(domain.functions) if fn.name == name], ev


@pytest.mark.parametrize("text", [
    "why did you carry the cup over the bowl?",
    "why go up and over the bowl? keep the cup away from it",
])
def test_a_question_asking_why_the_robot_did_it_objects_to_it(kitchen, text):
    scores, ev = _relation_scores(kitchen, text, "above")
    assert all(v == 0.0 for v in scores)
    assert any(kitchen[0].functions[i].name == "above" for i in ev.negated)


def test_why_it_did_not_do_something_asks_for_it(kitchen):
    scores, ev = _relation_scores(kitchen, "why didn't you keep the cup over the bowl?", "above")
    assert not ev.negated and max(scores) == 1.0
    # the objection ends with its question: the next sentence is read as usual
    scores, ev = _relation_scores(kitchen, "why did you do that? keep the cup over the bowl", "above")
    assert not ev.negated and max(scores) == 1.0
    assert complaint_positions("why did you do that? keep it") == frozenset({1, 2, 3, 4})


@pytest.mark.parametrize("text", [
    "keep the bowl no more than 15 cm above the table",
    "keep the bowl a few centimetres over the table",
])
def test_a_preposition_after_a_measure_is_its_direction_not_a_relation(kitchen, text):
    scores, ev = _relation_scores(kitchen, text, "above")
    assert all(v == 0.0 for v in scores) and not ev.negated


def test_a_relation_after_a_thing_is_still_a_relation(kitchen):
    scores, _ = _relation_scores(kitchen, "keep the bowl over the table", "above")
    assert max(scores) == 1.0


def test_a_no_in_one_search_holds_for_the_next_clause(kitchen):
    # the second clause speaks for a relation the person refused during the first search
    domain, tree, scorer = kitchen
    text = "keep the bowl just above the table; close to the table"
    intended = domain.constraint("max_distance(bowl, table, distance)").with_value("distance", 0.15)
    for seed in range(3):
        user = SimulatedUser(domain, [intended], seed=seed)
        dialogue = Dialogue(tree, scorer, text, "eig-multi", seed=seed)
        asked, q = [], dialogue.question
        while q is not None:
            if q.kind != "value":  # the value follow-up is the confirmed leaf's own
                asked.append(q.node.id)
            q = dialogue.answer(user.respond(q))
        assert len(asked) == len(set(asked)), "a question was asked again"
        assert [c.key for c in dialogue.outcome.constraints] == ["max_distance(bowl, table, distance)"]


def test_a_search_hears_the_refusals_of_an_earlier_one(kitchen):
    from parsec_tui.core.methods.eig.model import LeafModel
    from parsec_tui.core.methods.eig.search import Search

    domain, tree, scorer = kitchen
    state, ev = _evidence(kitchen, "keep the cup over the bowl")
    model = LeafModel.of(tree)
    first = Search(state, model, ev, np.zeros(len(model.constraints)))
    node = tree.by_key["above(cup, bowl)"]
    first.update(node, "no")
    first.update(tree.by_key["above(cup, plate)"], "yes")  # a yes may be about the constraint found
    later = Search(state, model, ev, np.zeros(len(model.constraints)))
    later.heard(first.refused)
    p, _ = later.posterior()
    j = model.index[node.id]
    assert p[j] < 0.1 * np.median(p)
    assert later.refused == [node.id]


@pytest.mark.parametrize("text", ["keep the cup under", "bring the cup in from underneath"])
def test_a_locative_preposition_with_its_ground_understood_names_its_relation(kitchen, text):
    scores, ev = _relation_scores(kitchen, text, "below")
    assert max(scores) == 1.0
    # "over" with nothing after it stays a particle ("bring it over")
    scores, ev = _relation_scores(kitchen, "bring the cup over", "above")
    assert max(scores) == 0.0


@pytest.mark.parametrize("text, asks", [
    ("stay below it", True),
    ("just slide it across close to the table", True),
    ("do not raise it so high", True),
    ("it should remain beneath it", True),
    ("nearly clipped it", False),
    ("the trajectory goes over the shelf", False),
    ("you came down over it", False),
    ("that's asking for a spill", False),
])
def test_a_clause_asks_for_something_or_tells_what_happened(kitchen, text, asks):
    from parsec_tui.core.methods.eig import is_request

    assert is_request(text, kitchen[2].wn) is asks


def test_multi_offers_no_clause_that_only_reports_what_happened_to_the_things_found(kitchen):
    assert_multi_finds_only(kitchen, "You carried the mug above the bowl and nearly hit it; keep it away from the bowl.",
                            "min_distance(cup, bowl, distance)")


def test_multi_still_offers_a_reported_fault_of_another_thing(kitchen):
    outcome = run(kitchen, "you spilled the coffee and came too close to my face",
                  ["upright(cup, angle)", "min_distance(arm, alex_head, distance)"], method="eig-multi")
    assert {c.key for c in outcome.constraints} == {"upright(cup, angle)", "min_distance(arm, alex_head, distance)"}


def test_refusals_heard_leave_nothing_more_as_likely_as_before(kitchen):
    # the "no"s say which leaves a further clause cannot mean, not whether it means one
    from parsec_tui.core.methods.eig.model import LeafModel
    from parsec_tui.core.methods.eig.search import Search

    domain, tree, scorer = kitchen
    state, ev = _evidence(kitchen, "keep the cup over the bowl")
    model = LeafModel.of(tree)
    log_post = np.zeros(len(model.constraints))
    log_post[model.index[tree.by_key["above(cup, bowl)"].id]] = 3.0
    more = Search(state, model, ev, log_post.copy(), none_log=float(np.logaddexp.reduce(log_post)))
    _, none_before = more.posterior()
    more.heard([tree.by_key["above(cup, bowl)"].id])
    p, none_after = more.posterior()
    assert none_after == pytest.approx(none_before)
    assert p[model.index[tree.by_key["above(cup, bowl)"].id]] < 0.01

"""eig-multi's further clause: "nothing more" is a priori as likely as the clause's open
leaves together, and the clause's words weigh between the two (``nothing_more_log``).
Sentences here are written for the tests, not taken from any corpus."""

import numpy as np

from parsec_tui.core.methods.eig import nothing_more_log
from parsec_tui.core.methods.eig.model import LeafModel

from tests.core.test_bayesian_questioner import kitchen  # noqa: F401 - the fixture
from tests.core.test_clause_binding import FAST, _run

TILT_FAST = {"upright(cup, angle)": 62.0, **FAST}


def test_a_clause_that_names_a_fix_outright_proposes_it(kitchen):
    # found first: the tilt; "and way too fast" names a speed outright, so its search proposes
    # the cup's speed instead of asking "Is it about a speed?" first (3 questions before)
    asked, outcome = _run(kitchen, "the mug was tipped over and way too fast",
                          [("upright(cup, angle)", 20.0), ("max_speed(cup, speed)", 0.3)], TILT_FAST)
    assert {c.key for c in outcome.constraints} == {"upright(cup, angle)", "max_speed(cup, speed)"}
    assert all(q.node.constraint is not None for q in asked if q.kind == "yes_no")
    assert outcome.yes_no_questions == 2


def test_nothing_more_weighs_the_prior_of_the_open_leaves_only(kitchen):
    domain, tree, _ = kitchen
    model = LeafModel.of(tree)
    n = len(model.constraints)
    prior = np.full(n, -np.log(n))
    done = {model.constraints[0].key, model.constraints[1].key}
    # the open leaves' prior mass together, whatever the clause's words say of them
    assert np.isclose(nothing_more_log(model, prior, done), np.log((n - 2) / n))
    assert np.isclose(nothing_more_log(model, prior, set()), 0.0)


def test_a_clause_search_keeps_its_budget_until_the_person_confirms_something(kitchen):
    # "nothing more" may start small now (a clause that names a fix outright); a clause whose
    # words spread over many leaves keeps it small after each "no", and its search still
    # stops at its budget while the person has confirmed nothing in it
    from parsec_tui.core.methods.eig.evidence import evidence_from
    from parsec_tui.core.methods.eig.search import Search, run_search
    from parsec_tui.core.methods.eig.values import value_from_sentence
    from parsec_tui.core.state import DialogueState
    from parsec_tui.core.turns import Answer

    domain, tree, scorer = kitchen
    text = "way too close"
    state = DialogueState(tree, scorer.score(text), 0, scorer=scorer)
    ev = evidence_from(state, text)
    model = LeafModel.of(tree)
    log_post = np.zeros(len(model.constraints))
    more = Search(state, model, ev, log_post, none_log=float(np.log(1e-4) + np.logaddexp.reduce(log_post)), budget=2)
    search = run_search(state, more, lambda c: value_from_sentence(state, ev, c))
    asked = 0
    try:
        question = next(search)
        while True:
            asked += 1
            question = search.send(Answer("no"))
    except StopIteration as end:
        assert end.value is None
    assert asked == 2


def test_a_clause_that_names_nothing_of_the_fix_found_did_not_explain_it(kitchen):
    # found: the tilt, which the first clause asks for ("carry the mug level"); "his sleeve"
    # names nothing, so every leaf is as near its best there: read as the clause that
    # explained the tilt, it left the first clause to be searched again (two more questions)
    far = {"upright(cup, angle)": 62.0}
    far.update({f"max_distance(cup, {b}, distance)": 0.9 for b in ("bowl", "plate", "laptop", "table", "book")})
    asked, outcome = _run(kitchen, "carry the mug level close to the bowl please, the tea went all over the table "
                                   "and his sleeve", [("upright(cup, angle)", 20.0)], far)
    assert [c.key for c in outcome.constraints] == ["upright(cup, angle)"]
    upright = next(k for k, q in enumerate(asked) if q.node.constraint is not None
                   and q.node.constraint.key == "upright(cup, angle)" and q.kind == "yes_no")
    assert all(q.kind != "yes_no" for q in asked[upright + 1:])


def test_the_explaining_clause_is_chosen_among_those_that_speak_for_the_fix():
    from parsec_tui.core.methods.eig import explaining_clause

    says_it = np.array([2.0, 3.0, 0.5])  # the fix (leaf 0) said, beside a likelier reading
    says_nothing = np.array([-0.3, -0.2, -0.3])  # every leaf about as near the clause's best
    assert explaining_clause([says_it, says_nothing], 0) == 0
    assert explaining_clause([says_nothing, says_nothing - 1.0], 0) == 0  # none speaks for it: the nearest

"""What a relation's ground is: a relation relates a ground of the kind it takes ("knocked
into him" is no ``above``, whose ground is an object), and its word said of another kind of
ground still places one thing against the other (a further clause that says so is
searched); a word that bounds a quantity the other way round ("not within a foot") names no
predicate of its plain bound; a sentence whose every clause a fix in force explains says
nothing more, its pronouns included. Sentences here are written for the tests, not taken
from any corpus."""

from parsec_tui.core.dialogue import Dialogue
from parsec_tui.core.methods.eig import _names_a_predicate, _names_a_relation
from parsec_tui.core.methods.eig.evidence import evidence_from, explained_by
from parsec_tui.core.simulated_user import SimulatedUser
from parsec_tui.core.state import DialogueState

from tests.core.test_bayesian_questioner import FakeGrounding, kitchen  # noqa: F401 - the fixture


def _state(kitchen, text):
    domain, tree, scorer = kitchen
    return DialogueState(tree, scorer.score(text), 0, (), None, scorer, None)


def _names(domain, ev, family):
    return max(v for (v, _), fn in zip(ev.function_scores, domain.functions) if fn.name == family)


def test_a_relation_with_a_ground_of_its_kind_still_names_it(kitchen):
    # (a person's ground naming no above: tests/core/test_named_reading.py)
    domain = kitchen[0]
    for text in ("pour it into the bowl", "keep the cup over it", "don't carry it over her laptop"):
        ev = evidence_from(_state(kitchen, text), text)
        assert _names(domain, ev, "above") > 0 or ev.negated, text


def test_a_relation_word_said_of_another_kind_of_ground_still_places_two_things(kitchen):
    text = "then you swung the arm right into Sam"
    ev = evidence_from(_state(kitchen, text), text)
    assert not _names_a_predicate(ev) and _names_a_relation(ev)
    # no relation word of the domain ("in front of"), or no thing after it: nothing placed
    for text in ("you were in the wrong place", "you put the gripper in front of Alex"):
        assert not _names_a_relation(evidence_from(_state(kitchen, text), text)), text


def test_a_sentence_whose_every_clause_is_explained_says_nothing_more(kitchen):
    domain = kitchen[0]
    text = "Keep your arm away from Sam, you almost bumped into him."
    heard = explained_by(_state(kitchen, text), text, [domain.constraint("min_distance(arm, sam, distance)")], {})
    assert not any(v > 0 for v in heard.values.values())  # "your", "you", "him" are no mention of the arm
    assert not any(v > 0 for v, _ in heard.function_scores) and heard.text == text


def test_a_further_clause_that_places_the_arm_against_a_person_is_searched(kitchen):
    domain, tree, scorer = kitchen
    text = "you tipped the coffee and then swung the arm right into Sam"
    want = [domain.constraint("upright(cup, angle)").with_value("angle", 20.0),
            domain.constraint("min_distance(arm, sam, distance)").with_value("distance", 0.3)]
    broke = {"upright(cup, angle)", "min_distance(arm, sam, distance)", "min_distance(cup, sam, distance)"}
    person = SimulatedUser(domain, want)
    dialogue = Dialogue(tree, scorer, text, "eig-multi", seed=0, grounding=FakeGrounding(broke, broke))
    q = dialogue.question
    while q is not None:
        q = dialogue.answer(person.respond(q))
    assert {c.key for c in dialogue.outcome.constraints} == {c.key for c in want}


def test_a_bound_said_the_other_way_round_names_no_predicate_of_the_plain_one(kitchen):
    domain = kitchen[0]
    text = "and the arm should not come within a foot of Sam"
    ev = evidence_from(_state(kitchen, text), text)
    assert [(q.lifted_type, q.bound) for q in ev.quantities] == [("distance", "min")]
    assert _names(domain, ev, "max_distance") == 0  # "within" is the bound's word here
    text = "keep the cup within 10 cm of the bowl"
    assert _names(domain, evidence_from(_state(kitchen, text), text), "max_distance") >= 0.99
    # heard with the arm kept from Sam, the clause names nothing more
    text = "the arm should not come within a foot of Sam"
    heard = explained_by(_state(kitchen, text), text, [domain.constraint("min_distance(arm, sam, distance)")], {})
    assert not any(v > 0 for v, _ in heard.function_scores) and not heard.quantities

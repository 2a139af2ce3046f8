"""Where a one-thing request holds, and the words that say a quantity's bound
(``evidence.adjunct_positions``, ``evidence._bound_words_after``).

A top speed or a tilt bounds one thing: a place phrase said in the same clause after the
word that asks for it ("go slower near the child") cannot relate that thing to a second
one, and says where the request holds, as a when-clause does. A word that says a
quantity's bound after it ("20 cm a second tops") is the bound's, no relation word.

Sentences here are written for the tests, not taken from any corpus."""

import pytest

from parsec_tui.core.dialogue import Dialogue
from parsec_tui.core.methods.eig.evidence import CIRCUMSTANCE_MENTION, evidence_from
from parsec_tui.core.quantities import bound_after_length
from parsec_tui.core.state import DialogueState


def _evidence(kitchen, text):
    domain, tree, scorer = kitchen
    state = DialogueState(tree, scorer.score(text), 0, (), None, scorer, None)
    return evidence_from(state, text, state.scores, {})


def _names(domain, ev, family):
    return max(v for (v, _), fn in zip(ev.function_scores, domain.functions) if fn.name == family)


def test_a_place_phrase_after_a_speed_asked_for_says_where(kitchen):
    domain = kitchen[0]
    ev = _evidence(kitchen, "you have to drive much slower with the hot coffee near the child")
    assert ev.values["child"] == CIRCUMSTANCE_MENTION  # neither for nor against
    assert _names(domain, ev, "min_distance") <= CIRCUMSTANCE_MENTION
    assert _names(domain, ev, "max_speed") >= 0.99 and ev.values["cup"] >= 0.99
    domain, tree, scorer = kitchen
    question = Dialogue(tree, scorer, "you have to drive much slower with the hot coffee near the child",
                        "eig", seed=0).question
    asked = question.proposed.function.name if question.proposed is not None else None
    assert asked == "max_speed" or "speed" in question.node.params, question.text


@pytest.mark.parametrize("text, family, thing", [
    ("tilt it over the bowl", "above", "bowl"),  # the tilt said as the action: the place is asked for
    ("keep the coffee near the child", "min_distance", "child"),  # no one-thing request in the clause
    ("go slower, and stay near the child", "min_distance", "child"),  # another clause
])
def test_a_place_phrase_of_its_own_still_names_its_relation(kitchen, text, family, thing):
    domain = kitchen[0]
    ev = _evidence(kitchen, text)
    assert ev.values[thing] >= 0.99 and _names(domain, ev, family) >= 0.99


def test_the_words_of_a_bound_after_its_quantity_name_no_relation(kitchen):
    domain = kitchen[0]
    ev = _evidence(kitchen, "move it at 20 cm a second tops")
    assert [q.bound for q in ev.quantities] == ["max"]
    assert _names(domain, ev, "above") == 0.0  # "tops" is the bound, not the "top" of above
    assert _names(domain, _evidence(kitchen, "put it on top of the bowl"), "above") >= 0.99
    assert bound_after_length(["or", "more", "from"]) == 2 and bound_after_length(["from", "me"]) == 0


def test_a_relation_word_names_its_relation_to_its_ground(kitchen):
    # "beside the plate" says the bowl's place by the plate: a leaf that relates the bowl to
    # another thing (the vase) is not named by it, and is no likelier than a fix whose
    # predicate was not said at all; one that relates it to the plate is
    from parsec_tui.core.methods.eig.model import LeafModel, leaf_log_likelihood
    domain, tree, scorer = kitchen
    ev = _evidence(kitchen, "set the bowl down right beside the plate")
    assert set(ev.grounds.values()) == {frozenset({"plate"})}
    model = LeafModel.of(tree)
    ll = dict(zip((c.key for c in model.constraints), leaf_log_likelihood(model, domain, ev)))
    unsaid = ll["upright(bowl, angle)"]
    assert ll["max_distance(bowl, plate, distance)"] > unsaid > ll["max_distance(bowl, vase, distance)"]
    # a report says where it went wrong, and the fix may relate another ground ("it went all
    # over the table" when the bowl was meant); a word with no thing after it ("stay close")
    # names its relation to any ground
    assert not _evidence(kitchen, "the bowl ended up right beside the plate").grounds
    free = _evidence(kitchen, "the bowl should stay close")
    assert not free.grounds
    ll = dict(zip((c.key for c in model.constraints), leaf_log_likelihood(model, domain, free)))
    assert ll["max_distance(bowl, vase, distance)"] > ll["upright(bowl, angle)"]


def test_a_relation_said_twice_is_read_by_each_of_its_words(kitchen):
    # "onto the plate or into the bowl": the cup over the bowl is named by "into", though the
    # first word of above was said with the plate
    from parsec_tui.core.methods.eig.model import LeafModel, leaf_log_likelihood
    domain, tree, scorer = kitchen
    ev = _evidence(kitchen, "pour it onto the plate or into the bowl")
    assert set(ev.grounds.values()) == {frozenset({"plate"}), frozenset({"bowl"})}
    model = LeafModel.of(tree)
    ll = dict(zip((c.key for c in model.constraints), leaf_log_likelihood(model, domain, ev)))
    assert ll["above(cup, bowl)"] == pytest.approx(ll["above(cup, plate)"])


def test_a_persons_pronoun_as_a_ground_is_a_person(kitchen):
    # "away from him": the distance is from a person, whichever; a thing's distance (the
    # arm from the plate) is not named by it, as "away from Sam" would not name it
    from parsec_tui.core.methods.eig.model import LeafModel, leaf_log_likelihood
    domain, tree, scorer = kitchen
    ev = _evidence(kitchen, "keep the arm away from him")
    assert {"sam", "alex"} <= set().union(*ev.grounds.values())
    model = LeafModel.of(tree)
    ll = dict(zip((c.key for c in model.constraints), leaf_log_likelihood(model, domain, ev)))
    assert ll["min_distance(arm, sam, distance)"] > ll["min_distance(arm, plate, distance)"]
    # a thing named after the pronoun is its possessor's: "her laptop" is no person
    ev = _evidence(kitchen, "keep the arm away from her laptop")
    assert "sam" not in set().union(*ev.grounds.values(), set())


def test_a_relation_said_as_a_phrase_takes_its_ground_after_the_phrase(kitchen):
    # "stay away from him": the phrase "stay away" (a word of the distance) is said with the
    # same ground as its last word; its first word gave the distance to every leaf, the arm
    # kept from the laptop too, and tea_and_face's "you spilled it, keep the cup level and
    # stay away from him" did not ask "Both right?" (three questions where one does)
    from parsec_tui.core.methods.eig.model import LeafModel, leaf_log_likelihood
    domain, tree, scorer = kitchen
    ev = _evidence(kitchen, "stay away from him")
    assert len(ev.grounds) == 2 and all({"sam", "alex"} <= g for g in ev.grounds.values())
    model = LeafModel.of(tree)
    ll = dict(zip((c.key for c in model.constraints), leaf_log_likelihood(model, domain, ev)))
    unsaid = ll["upright(arm, angle)"]
    assert ll["min_distance(arm, alex, distance)"] > unsaid >= ll["min_distance(arm, laptop, distance)"]
    assert set(_evidence(kitchen, "keep clear of the laptop").grounds.values()) == {frozenset({"laptop"})}


def test_a_participle_after_an_unknown_ground_says_no_ground(kitchen):
    # "away from the little one standing by the table": the ground is "the little one", no
    # thing of the domain; "standing" (Sam's word in the kitchen) opens what is told of it
    assert not _evidence(kitchen, "stay away from the little one standing by the table").grounds
    assert set(_evidence(kitchen, "stay away from the standing guest").grounds.values()) == {frozenset({"sam"})}


def test_a_participle_before_the_thing_it_tells_of_keeps_the_ground(kitchen):
    # "over the big mixing bowl": "mixing" tells of the bowl named right after it (session 15's
    # review: the -ing rule ended the search there, and no ground was read)
    assert set(_evidence(kitchen, "hold the mug over the big mixing bowl").grounds.values()) == {frozenset({"bowl"})}

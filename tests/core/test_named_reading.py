"""Reading that explanations naming their fix depend on (session 11): a measure said as a
thing's extent, a container named by what it holds, a place preposition read as its goal
form. Each test fails without its mechanism.

Sentences here are written for the tests, not taken from any corpus."""

import pytest

from parsec_tui.core.quantities import find_quantities
from parsec_tui.core.methods.eig.evidence import evidence_from, goal_form
from parsec_tui.core.state import DialogueState

from tests.core.test_bayesian_questioner import kitchen, run  # noqa: F401 - the fixture and the driver


def _evidence(kitchen, text, grounding=None):
    domain, tree, scorer = kitchen
    state = DialogueState(tree, scorer.score(text), 0, scorer=scorer, grounding=grounding)
    return evidence_from(state, text)


# --------------------------------------------------------------------------- measure phrases

@pytest.mark.parametrize("text, metres", [
    ("leave a hand's width between the mug and the shelf", 0.1016),
    ("two hands' width from the edge is fine", 0.2032),
    ("one hand width away", 0.1016),
])
def test_a_count_of_a_unit_along_a_dimension_is_a_measure(text, metres):
    found = [q for q in find_quantities(text) if q.lifted_type == "distance"]
    assert len(found) == 1
    assert found[0].value == pytest.approx(metres) and found[0].approximate


@pytest.mark.parametrize("text", [
    "give me a hand with the cup",  # a hand, no dimension
    "a bowl's width from the edge",  # a bowl is no unit of length
    "the hand's height",  # no count
])
def test_no_measure_without_a_unit_a_count_and_a_dimension(text):
    assert not [q for q in find_quantities(text) if q.lifted_type == "distance"]


def test_the_hand_of_a_measure_names_no_hand(kitchen):
    ev = _evidence(kitchen, "keep the mug a hand's width from the bowl")
    assert ev.values.get("gripper", 0.0) == 0.0 and ev.values.get("alex_hands", 0.0) == 0.0
    assert [q.lifted_type for q in ev.quantities] == ["distance"]


# --------------------------------------------------------------------------- contents for container

class Holding:
    """A failed plan whose robot holds ``held`` in its gripper (``carried_with``)."""

    def __init__(self, held):
        self.held = held

    def carried_with(self, value):
        group = {self.held, "gripper", "arm"}
        return frozenset(group) if value in group else frozenset()

    def violated(self, c):
        return None

    def measured(self, c):
        return None

    def preview(self, c):
        return None


def test_what_a_held_container_holds_names_it(kitchen):
    text = "don't swing the porridge around so much"
    assert _evidence(kitchen, text).values.get("bowl", 0.0) < 1.0  # no scene: "porridge" names nothing
    assert _evidence(kitchen, text, Holding("bowl")).values["bowl"] == 1.0
    # the cup is the container carried: the porridge is in it
    ev = _evidence(kitchen, text, Holding("cup"))
    assert ev.values["cup"] == 1.0 and ev.values.get("bowl", 0.0) < 1.0


def test_contents_name_no_held_thing_that_is_no_container(kitchen):
    ev = _evidence(kitchen, "don't swing the porridge around so much", Holding("book"))
    assert ev.values.get("book", 0.0) < 1.0


def test_a_word_that_is_no_food_or_liquid_names_no_container(kitchen):
    ev = _evidence(kitchen, "you lifted it way up in the air", Holding("bowl"))
    assert ev.values.get("bowl", 0.0) < 1.0  # air is a gas


# --------------------------------------------------------------------------- goal forms

def test_goal_forms_come_from_the_closed_class():
    assert goal_form("on") == "onto" and goal_form("in") == "into"
    assert goal_form("over") is None and goal_form("plate") is None


def _above(kitchen, text):
    domain = kitchen[0]
    ev = _evidence(kitchen, text)
    return max(ev.function_scores[i][0] for i, fn in enumerate(domain.functions) if fn.name == "above")


def test_on_a_thing_names_the_relation_onto_names(kitchen):
    assert _above(kitchen, "set the mug down on the plate this time") == 1.0
    outcome = run(kitchen, "set the mug down on the plate this time", ["above(cup, plate)"], method="eig-multi")
    assert outcome.constraint.key == "above(cup, plate)" and outcome.yes_no_questions <= 2


@pytest.mark.parametrize("text", [
    "keep the mug in front of the plate",  # a complex preposition of its own
    "you bumped Alex on the hand",  # the ground is a person's part, not an object
    "put it down on the way",  # no thing after it
    "the mug was dripping on the plate",  # a report: where it happened, no goal asked for
])
def test_on_and_in_name_no_relation_without_an_object_ground(kitchen, text):
    assert _above(kitchen, text) == 0.0


@pytest.mark.parametrize("text", [
    "keep the arm off Alex, you nearly bumped into him",  # a person's pronoun
    "why did you swing the arm right into Alex?",  # a person named: no objection to above
])
def test_a_relation_preposition_with_a_person_ground_names_no_relation_of_objects(kitchen, text):
    domain = kitchen[0]
    ev = _evidence(kitchen, text)
    above = [i for i, fn in enumerate(domain.functions) if fn.name == "above"]
    assert all(ev.function_scores[i][0] == 0.0 for i in above)
    assert not set(above) & ev.negated
    assert _above(kitchen, "keep the cup over the bowl") == 1.0  # an object's ground still names it


# --------------------------------------------------------------------------- a verb before its object

@pytest.mark.parametrize("text", [
    "Hand the mug to Alex slowly",  # an imperative opens with it
    "keep it level when you hand it over",  # after its subject
])
def test_a_word_said_as_a_verb_names_no_thing(kitchen, text):
    ev = _evidence(kitchen, text)
    assert ev.values.get("gripper", 0.0) == 0.0 and ev.values.get("alex_hands", 0.0) == 0.0


def test_the_same_word_as_a_noun_still_names_its_thing(kitchen):
    assert _evidence(kitchen, "keep your hand away from the mug").values["gripper"] == 1.0
    assert _evidence(kitchen, "you bumped my hand").values["alex_hands"] == 1.0


# --------------------------------------------------------------------------- a height's ground

def test_a_height_with_no_ground_is_a_distance_from_the_surface_under_it(kitchen):
    ev = _evidence(kitchen, "don't lift the mug up so high")
    assert ev.values["distance"] == 1.0 and ev.values["table"] == pytest.approx(0.8)
    ev = _evidence(kitchen, "Lower! you carried it up by your shoulder")  # its clause ends at the "!"
    assert ev.values["table"] == pytest.approx(0.8)
    ev = _evidence(kitchen, "the mug was far too high for her")  # "for her" is no ground of a height
    assert ev.values["table"] == pytest.approx(0.8)


@pytest.mark.parametrize("text", [
    "keep the mug lower than the laptop",  # the comparison's own ground
    "hold the mug low over the bowl",  # a ground after it
    "the mug should stay far from the laptop",  # no height
])
def test_a_height_with_its_own_ground_names_no_surface(kitchen, text):
    assert _evidence(kitchen, text).values.get("table", 0.0) == 0.0


@pytest.mark.parametrize("text", [
    "keep the mug low over the bowl",
    "don't carry the mug so high above the laptop",
])
def test_a_height_by_a_preposition_is_a_distance_from_its_ground(kitchen, text):
    # the preposition says which way the measure goes, as after "15 cm": no relation of its own
    ev = _evidence(kitchen, text)
    assert ev.values["distance"] == 1.0 and ev.values.get("table", 0.0) == 0.0
    assert _above(kitchen, text) == 0.0


def test_a_height_by_a_preposition_asks_for_the_distance_not_the_relation(kitchen):
    outcome = run(kitchen, "keep the mug low over the table", ["max_distance(cup, table, distance)"])
    assert outcome.constraint.key == "max_distance(cup, table, distance)"
    assert outcome.yes_no_questions <= 3  # 8 when "over the table" was read as the cup above the table


# --------------------------------------------------------------------------- misspelt domain words

@pytest.mark.parametrize("text, read", [
    ("keep the sponge away from my fone", "keep the sponge away from my phone"),  # spelt by its sound (CMU)
    ("the sponeg hit the laptp", "the sponge hit the laptop"),  # typed: no dictionary knows it
    ("stay clear of Alexs laptop", "stay clear of alex's laptop"),  # a genitive with no apostrophe
    ("nope, try again", "nope, try again"),  # a word the pronouncing dictionary knows, said as no domain word
    ("keep teh cup lower", "keep teh cup lower"),  # as near a stop word ("the") as a domain word ("tea")
])
def test_a_misspelt_domain_word_is_read_in_its_spelling(kitchen, text, read):
    assert kitchen[2].respell(text) == read


def test_a_misspelt_thing_is_the_thing_meant(kitchen):
    ev = _evidence(kitchen, "keep that rag away from my fone")
    assert ev.values["phone"] == 1.0 and ev.values.get("alex", 0.0) < 0.5  # "my" says whose


# --------------------------------------------------------------------------- what the robot did, told

@pytest.mark.parametrize("text", [
    "you carried the mug right above the bowl, stay clear of it",  # a past form with no other reading
    "the coffee went all over the laptop",
    "you lifted the mug over the laptop",  # after its subject, "lifted" is the verb, not the adjective
])
def test_a_relation_said_in_a_report_of_what_the_robot_did_names_no_relation(kitchen, text):
    assert _above(kitchen, text) == 0.0


@pytest.mark.parametrize("text", [
    "keep the mug over the bowl",  # a request
    "the mug goes over the bowl",  # no past form: how it should be
    "it did not stay over the bowl",  # what the motion lacked: the fix
    "why did you carry the mug over the bowl?",  # a why-question objects to it (negated), as before
])
def test_a_relation_outside_a_report_still_names_its_relation(kitchen, text):
    domain = kitchen[0]
    ev = _evidence(kitchen, text)
    above = [i for i, fn in enumerate(domain.functions) if fn.name == "above"]
    assert _above(kitchen, text) == 1.0 or set(above) & ev.negated


def test_a_reported_relation_leaves_the_request_to_name_the_fix(kitchen):
    outcome = run(kitchen, "You carried the mug right above the laptop, stay clear of it.",
                  ["min_distance(cup, laptop, distance)"], method="eig-multi")
    # no failed plan here: the questions only find which distance (above, read as asked for, cost 8)
    assert outcome.constraint.key == "min_distance(cup, laptop, distance)" and outcome.yes_no_questions <= 3


def test_a_quantity_after_a_subject_and_its_verb_tells_what_the_robot_did(kitchen):
    # "raised" also reads as an adjective; after "you" it is the verb, so the half metre is
    # what the robot did, not the limit asked for
    ev = _evidence(kitchen, "You raised the bowl half a metre, carry it near the table.")
    assert [q.lifted_type for q in ev.quantities] == ["distance"] and ev.described == frozenset({0})
    assert not _evidence(kitchen, "keep the bowl half a metre from the laptop").described


# --------------------------------------------------------------------------- a pronoun with no antecedent

@pytest.mark.parametrize("text", [
    "Move it onto the plate, you were a bit off.",
    "can you set it down on the plate please",
])
def test_a_pronoun_before_any_thing_is_what_the_robot_carries(kitchen, text):
    assert _evidence(kitchen, text).values.get("sponge", 0.0) == 0.0  # no scene: nothing to refer to
    ev = _evidence(kitchen, text, Holding("sponge"))
    assert ev.values["sponge"] == pytest.approx(0.8)


@pytest.mark.parametrize("text", [
    "keep the laptop dry, stay clear of it",  # a thing the domain names before it
    # a physical thing WordNet knows ("you nearly knocked ..." would name the carried thing as
    # the doer's load, ``_read_doer_and_load``: here the arm is the doer)
    "the arm nearly knocked the merlot over, stay further from it",
    "do it like the other time",  # the deed
    "please never let it run like that",  # the one let run
    "it went all over the plate",  # no request: "it" may be the robot itself
])
def test_a_pronoun_after_its_antecedent_or_a_deed_names_no_carried_thing(kitchen, text):
    assert _evidence(kitchen, text, Holding("sponge")).values.get("sponge", 0.0) == 0.0


# --------------------------------------------------------------------------- a clause that says when

def test_a_clause_of_time_opened_by_before_or_until_is_the_situation(kitchen):
    from parsec_tui.core.methods.eig.evidence import CIRCUMSTANCE_MENTION

    for text in ("line the mug up over the bowl before you let go of it", "keep it level until you reach Alex"):
        assert _evidence(kitchen, text).values["arm"] == pytest.approx(CIRCUMSTANCE_MENTION)  # "you" there
    assert _evidence(kitchen, "line the mug up over the bowl, you let go of it").values["arm"] > CIRCUMSTANCE_MENTION


# --------------------------------------------------------------------------- a request's object the domain lacks

@pytest.mark.parametrize("text", [
    "keep those tulips well back from her head",
    "please line the gadget up over the plate",
])
def test_a_request_s_object_the_domain_lacks_is_what_the_robot_carries(kitchen, text):
    assert _evidence(kitchen, text).values.get("vase", 0.0) == 0.0  # no scene: nothing handled
    assert _evidence(kitchen, text, Holding("vase")).values["vase"] == pytest.approx(0.8)


@pytest.mark.parametrize("text", [
    "the tulips went right under my nose",  # no request
    "keep the plate away from her head",  # a thing the domain names
    "keep your distance from her head",  # no physical thing ("distance")
    "respect my personal space",  # "personal" modifies the object, a space: no thing ("a personal" is an ad)
])
def test_no_carried_thing_from_a_report_a_known_object_or_no_thing(kitchen, text):
    assert _evidence(kitchen, text, Holding("vase")).values.get("vase", 0.0) == 0.0


# --------------------------------------------------------------------------- session 14

def _fn(kitchen, text, name, grounding=None):
    domain = kitchen[0]
    ev = _evidence(kitchen, text, grounding)
    return max(ev.function_scores[i][0] for i, fn in enumerate(domain.functions) if fn.name == name)


@pytest.mark.parametrize("text", [
    "keep the bowl gliding just above the table",
    "hold the mug slightly over the plate",
    "carry the bowl a little above the table",
])
def test_a_relation_said_with_a_small_margin_also_names_the_closeness(kitchen, text):
    assert _fn(kitchen, text, "above") == 1.0
    assert _fn(kitchen, text, "max_distance") == 1.0


@pytest.mark.parametrize("text", ["keep the bowl above the table", "hold the mug right over the plate"])
def test_a_relation_with_no_margin_names_no_closeness(kitchen, text):
    assert _fn(kitchen, text, "above") == 1.0
    assert _fn(kitchen, text, "max_distance") == 0.0


def test_a_word_for_contents_of_a_container_not_carried_names_the_carried_container(kitchen):
    text = "Water got all over the table, hold it straight."  # "water" is the kitchen's cup's word
    assert _evidence(kitchen, text, Holding("bowl")).values["bowl"] == 1.0  # the bowl was carried
    assert _evidence(kitchen, text).values.get("bowl", 0.0) == 0.0  # no scene: the cup's word
    assert _evidence(kitchen, text, Holding("cup")).values.get("bowl", 0.0) == 0.0  # the cup was carried


@pytest.mark.parametrize("text", ["keep the cup far from him", "stay back from her"])
def test_a_third_person_s_pronoun_with_no_antecedent_is_a_person(kitchen, text):
    from parsec_tui.core.methods.eig.evidence import PRONOUN_WEIGHT

    assert _evidence(kitchen, text).values.get("humans", 0.0) == pytest.approx(PRONOUN_WEIGHT)


@pytest.mark.parametrize("text", [
    "Sam is right there, keep the cup far from him",  # its antecedent is said
    "keep the cup away from her head",  # a possessive
])
def test_a_person_s_pronoun_after_its_person_or_before_a_noun_is_no_new_person(kitchen, text):
    from parsec_tui.core.methods.eig.evidence import PRONOUN_WEIGHT

    assert _evidence(kitchen, text).values.get("humans", 0.0) < PRONOUN_WEIGHT


@pytest.mark.parametrize("text", [
    "the mug went right by the shelf; keep the mug below the shelf bottom",
    "past the shelf, then hold the mug under the shelf bottom",
])
def test_a_thing_named_twice_is_the_ground_where_it_is_said_again(text):
    # the shelf's first word is before the relation, its second right after it ("bottom",
    # a faint word of the robot's, comes later): the relation's ground is the shelf, a thing
    # the objects' below relates
    from parsec_tui.core.domain import load_domain
    from parsec_tui.core.feedback import FeedbackScorer
    from parsec_tui.core.tree import ParsecTree

    from tests.core.conftest import REPO

    domain = load_domain(REPO / "scenarios/domains/kitchen_shelf.yaml")
    scorer = FeedbackScorer(domain)
    state = DialogueState(ParsecTree.build(domain), scorer.score(text), 0, scorer=scorer)
    ev = evidence_from(state, text)
    assert [v for fn, (v, _) in zip(domain.functions, ev.function_scores) if fn.variant == "below(objects, objects)"] == [1.0]

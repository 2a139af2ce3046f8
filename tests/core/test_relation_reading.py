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


def test_a_refusal_heard_from_an_earlier_search_is_not_asked_again(kitchen):
    # the person said no to it once in this dialogue; a further clause that speaks for it
    # again ("...; keep it just above the table") does not ask it a second time
    from parsec_tui.core.methods.eig.model import LeafModel
    from parsec_tui.core.methods.eig.search import MAX_ASKS, Search

    domain, tree, scorer = kitchen
    state, ev = _evidence(kitchen, "keep it just above the table")
    model = LeafModel.of(tree)
    node = tree.by_key["above(bowl, table)"]
    first = Search(state, model, ev, np.zeros(len(model.constraints)))
    first.update(node, "no")
    boost = np.zeros(len(model.constraints))
    boost[model.index[node.id]] = 10.0  # the clause's words speak for it strongly
    later = Search(state, model, ev, boost, max_asks=1)
    assert later.may_ask(node, 0.9)
    later.heard(first.refused)
    assert not later.may_ask(node, 0.9)
    robust = Search(state, model, ev, boost, max_asks=MAX_ASKS)  # re-asking is how a slip is undone
    robust.heard(first.refused)
    assert robust.may_ask(node, 0.9)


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
    ("place it on the riser", True),  # a verb before its object, though "place" is said more as a noun
    ("place the mug there", True),
    ("the place it went", False),
    ("placed it beside the bowl", False),  # not its base form
    ("nearly clipped it", False),
    ("the trajectory goes over the shelf", False),
    ("you came down over it", False),
    ("that's asking for a spill", False),
])
def test_a_clause_asks_for_something_or_tells_what_happened(kitchen, text, asks):
    from parsec_tui.core.methods.eig import is_request

    assert is_request(text, kitchen[2].wn) is asks


def test_a_verb_before_its_object_asks_for_the_relation_its_place_preposition_names(kitchen):
    outcome = run(kitchen, "Place the mug on the plate!", ["above(cup, plate)"], method="eig-multi")
    assert outcome.constraint.key == "above(cup, plate)"
    assert outcome.yes_no_questions == 1  # 3 when "place" was read as a noun: "on" said where, not onto


def test_multi_offers_no_clause_that_only_reports_what_happened_to_the_things_found(kitchen):
    assert_multi_finds_only(kitchen, "You carried the mug above the bowl and nearly hit it; keep it away from the bowl.",
                            "min_distance(cup, bowl, distance)")


def test_multi_offers_no_report_that_names_no_other_thing(kitchen):
    # "you" is the robot every motion is done by and "it" the thing found: the report names
    # nothing the constraint found is not about
    assert_multi_finds_only(kitchen, "Keep the mug low, the bowl is right there and you came down over it.",
                            "below(cup, bowl)")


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


@pytest.mark.parametrize("text, described", [
    ("carry it near the table, it was up around half a metre", [True]),
    ("you came within 10 cm of me", [True]),
    ("the arm went 1.5 m/s and that is too fast, stay under 30 cm/s", [True, False]),
    ("keep it within 10 cm of the table", [False]),
    ("20 cm above the table is enough", [False]),
    ("it should have stayed under 15 cm", [False]),
    ("you came too close, farther was what I needed", [False]),  # relative: a change asked for
    ("the boy is about a metre tall, so hold the mug lower", [True]),  # a size (a measure before an adjective)
    ("the shelf is only 40 cm high", [True]),
    ("keep the mug 20 cm high", [False]),  # a request: the limit
])
def test_a_value_that_tells_what_the_failed_run_did_is_not_the_limit(kitchen, text, described):
    from parsec_tui.core.methods.eig.evidence import described_quantities
    from parsec_tui.core.quantities import find_quantities

    quantities = find_quantities(text)
    assert len(quantities) == len(described)
    told = described_quantities(text, quantities, kitchen[2].wn)
    assert [i in told for i in range(len(quantities))] == described
    assert described_quantities(text, quantities, None) == frozenset()  # without WordNet: as before


def test_a_described_value_is_asked_for_not_proposed(kitchen):
    # the failed run lifted the bowl 45 cm: "within 50 cm" would already hold
    from tests.core.test_bayesian_questioner import FakeGrounding

    key = "max_distance(bowl, table, distance)"
    grounding = FakeGrounding({key}, measured={key: 0.45})
    domain, tree, scorer = kitchen
    dialogue = Dialogue(tree, scorer, "keep the bowl near the table, it was up around half a metre", "eig",
                        grounding=grounding)
    q = dialogue.question
    assert q.proposed is None or q.proposed.value("distance") is None, q.text


def test_what_a_when_clause_names_is_the_situation_not_the_fix(kitchen):
    from parsec_tui.core.methods.eig.evidence import CIRCUMSTANCE_MENTION, circumstance_positions
    from parsec_tui.core.text import words

    text = "slow down when you hand the mug to Alex, you were too fast"
    told = [w for i, w in enumerate(words(text)) if i in circumstance_positions(text)]
    assert told == ["you", "hand", "the", "mug", "to", "alex"]
    state, ev = _evidence(kitchen, text)
    assert ev.values["alex"] == CIRCUMSTANCE_MENTION and ev.values["cup"] == CIRCUMSTANCE_MENTION
    assert ev.values["arm"] > CIRCUMSTANCE_MENTION  # "you" is said outside it too
    # a relation word inside it is neutral, not a mention of its predicate
    scores, ev = _relation_scores(kitchen, "move slowly while a person is that close to you", "min_distance")
    assert max(scores) <= CIRCUMSTANCE_MENTION
    scores, ev = _relation_scores(kitchen, "stay close to the bowl while you pour", "max_distance")
    assert max(scores) == 1.0  # the request itself still names it
    lik = _likelihood(kitchen, "move the arm slower when you are near Alex")
    assert lik["max_speed(arm, speed)"] > lik["min_distance(arm, alex, distance)"]


def test_a_unit_inside_a_measure_of_another_kind_names_that_kind_only(kitchen):
    # "metre" names a distance, but "ten metres a minute" is a speed
    state, ev = _evidence(kitchen, "carry the mug over, ten metres a minute is fast enough")
    assert [q.lifted_type for q in ev.quantities] == ["speed"]
    assert ev.values.get("distance", 0.0) == 0.0
    state, ev = _evidence(kitchen, "stay a metre away from me")  # a distance's own unit still names it
    assert [q.lifted_type for q in ev.quantities] == ["distance"]
    lik = _likelihood(kitchen, "carry the mug over, ten metres a minute is fast enough")
    assert lik["max_speed(cup, speed)"] > max(v for k, v in lik.items() if k.startswith("min_distance(cup"))


@pytest.mark.parametrize("text, at", [
    ("Robot, take your time", 0), ("Robot you lifted it too high", 0), ("hey robot, slow down", 1),
    ("Robot arm, stay away", None), ("Sawyer should keep its distance", None), ("Slow down, you are too fast", None),
])
def test_a_sentence_that_calls_its_listener(text, at):
    from parsec_tui.core.methods.eig.evidence import vocative_position

    assert vocative_position(text) == at


def test_calling_the_robot_names_it_no_more_than_you_does(kitchen):
    from parsec_tui.core.methods.eig.evidence import PRONOUN_WEIGHT

    state, called = _evidence(kitchen, "Robot, you lifted the mug way too high")
    state, said = _evidence(kitchen, "you lifted the mug way too high")
    assert called.values["arm"] == pytest.approx(said.values["arm"]) == pytest.approx(PRONOUN_WEIGHT)
    state, named = _evidence(kitchen, "Robot, keep the robot away from me")  # named again as the thing moved
    assert named.values["arm"] == 1.0
    state, alex = _evidence(kitchen, "Alex, you were too fast")  # a call to someone else names them
    assert alex.values.get("alex", 0.0) == 1.0


@pytest.mark.parametrize("clause, found, reading, offered", [
    # a report that names no thing but another predicate is another fault
    ("came way too close", "upright(cup, angle)", "min_distance(arm, alex, distance)", True),
    ("and you went far too fast", "upright(cup, angle)", "max_speed(arm, speed)", True),
    # one that refers back to the thing found ("it") tells what happened to it
    ("you came down over it", "below(cup, bowl)", "above(arm, bowl)", False),
    ("that's asking for a spill", "max_distance(cup, table, distance)", "upright(cup, angle)", False),
])
def test_a_report_that_names_no_thing_is_offered_unless_it_refers_back(kitchen, clause, found, reading, offered):
    from parsec_tui.core.methods.eig import asks_for_more

    domain, tree, scorer = kitchen
    _, ev = _evidence(kitchen, clause)
    found_c, reading_c = tree.by_key[found].constraint, tree.by_key[reading].constraint
    assert asks_for_more(domain, ev, [found_c], scorer.wn, reading_c) is offered


def test_where_a_relation_s_other_thing_is_names_no_argument(kitchen):
    from parsec_tui.core.methods.eig.evidence import CIRCUMSTANCE_MENTION, locator_positions
    from parsec_tui.core.text import words

    wordnet = kitchen[2].wn
    text = "keep away from the small boy playing beside the plate"
    tokens = words(text)
    assert [tokens[i] for i in sorted(locator_positions(tokens, wordnet))] == ["beside", "the", "plate"]
    state, ev = _evidence(kitchen, text)
    assert ev.values["plate"] <= CIRCUMSTANCE_MENTION  # where the boy is, not the thing to keep away from
    assert ev.values["child"] == 1.0
    # a participle after the verb's object is its complement: "over the bowl" is the relation
    for complement in ("keep the cup hovering over the bowl", "stop the arm swinging near my face"):
        assert not locator_positions(words(complement), wordnet)
    state, ev = _evidence(kitchen, "keep the cup hovering over the bowl")
    assert ev.values["bowl"] == 1.0

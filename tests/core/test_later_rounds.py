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
from parsec_tui.core.grounding import gives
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
    heard_again = explained_by(state, text, [upright], {}, scores=state.scores)
    assert heard_again.values.get("cup", 0) == 0 and heard_again.values.get("angle", 0) == 0
    assert all(v == 0 for (v, _), fn in zip(heard_again.function_scores, domain.functions) if fn.name == "upright")
    assert heard_again.values["alex_head"] == ev.values["alex_head"]  # the other fault keeps its words
    assert heard_again.text == text
    assert explained_by(state, text, [], {}, scores=state.scores) == ev  # a first round hears everything


def test_each_clause_is_read_once_when_a_fix_is_in_force(kitchen, monkeypatch):
    """Later rounds read a clause's evidence once (it was read two or three times) and
    the text's once, as heard."""
    from parsec_tui.core.methods.eig import evidence
    domain, tree, scorer = kitchen
    text = "You tipped the mug, and came way too close to Alex's face; don't do that."
    state = DialogueState(tree, scorer.score(text), 0, (), None, scorer, None)
    read = []
    real = evidence.evidence_from
    monkeypatch.setattr(evidence, "evidence_from", lambda state, t, *a, **k: read.append(t) or real(state, t, *a, **k))
    heard = evidence.explained_by(state, text, [domain.constraint("upright(cup, angle)")], {}, scores=state.scores)
    assert len(read) == 4 and len(set(read)) == 4  # three clauses, then the text as heard
    assert heard.text == text and heard.values.get("cup", 0) == 0


def _heard_again(kitchen, text, in_force):
    domain, tree, scorer = kitchen
    state = DialogueState(tree, scorer.score(text), 0, (), None, scorer, None)
    ev = evidence_from(state, text, state.scores, {})
    return ev, explained_by(state, text, [tree.by_key[k].constraint for k in in_force], {}, scores=state.scores)


def _names(domain, ev, family):
    return max(v for (v, _), fn in zip(ev.function_scores, domain.functions) if fn.name == family)


@pytest.mark.parametrize("text, thing", [
    ("now keep 10 cm from the vase", "vase"),
    ("keep the arm 10 cm from the vase too", "vase"),
    ("and stay 10 cm away from Alex's face", "alex_head"),
])
def test_a_second_fault_of_the_same_kind_keeps_its_words(kitchen, text, thing):
    # a distance from the laptop is in force: a distance from another thing is another fault,
    # and its relation, its quantity and its things all still speak for it
    domain = kitchen[0]
    ev, heard_again = _heard_again(kitchen, text, ["min_distance(arm, laptop, distance)"])
    assert heard_again.values[thing] == ev.values[thing] >= 0.99
    assert [q.lifted_type for q in heard_again.quantities] == ["distance"]
    assert _names(domain, heard_again, "min_distance") == _names(domain, ev, "min_distance")


def test_only_the_clause_that_named_the_fix_in_force_is_explained(kitchen):
    domain = kitchen[0]
    text = "You kept well away from the laptop, but now stay 10 cm away from the vase"
    ev, heard_again = _heard_again(kitchen, text, ["min_distance(arm, laptop, distance)"])
    assert ev.values["laptop"] >= 0.99 and heard_again.values.get("laptop", 0) == 0
    assert heard_again.values["vase"] >= 0.99 and _names(domain, heard_again, "min_distance") > 0.5
    assert [q.lifted_type for q in heard_again.quantities] == ["distance"]
    # a clause about the thing in force with another predicate is no restatement of the fix
    ev, heard_again = _heard_again(kitchen, "keep the cup away from Alex", ["upright(cup, angle)"])
    assert heard_again.values["cup"] == ev.values["cup"] >= 0.99


def test_a_second_round_on_the_same_sentence_asks_for_the_other_fault_first(kitchen):
    domain, tree, scorer = kitchen
    text = "You tipped the mug and came way too close to Alex's face."
    again = Dialogue(tree, scorer, text, "eig", seed=0, exclude=["upright(cup, angle)"]).question
    # the mug and its tilt are explained by the fix in force: the face is what is left (asked
    # as Alex's or his head's: the arm kept from Alex keeps it from his head, grounding.gives)
    asked = set(again.proposed.args) if again.proposed is not None else set(again.node.params)
    assert again.proposed is None or again.proposed.function.name == "min_distance", again.text
    assert {"alex", "alex_head"} & asked and "cup" not in asked, again.text


def test_a_sentence_about_another_kind_of_thing_is_no_value_change(kitchen):
    domain, _, scorer = kitchen
    upright = domain.constraint("upright(cup, angle)").with_value("angle", 20.0)
    assert names_other_thing("please be more careful with people", upright, domain, scorer)
    assert not names_other_thing("please be more careful with the mug", upright, domain, scorer)


def test_the_pairing_of_a_fix_in_force_is_explained_and_the_rest_of_its_clause_kept(kitchen):
    # one clause names the fix in force (the mug, tipped) beside another thing: the mug and
    # its tilt are explained, Alex is not
    domain = kitchen[0]
    text = "carry the mug close past Alex without tipping it"
    ev, heard_again = _heard_again(kitchen, text, ["upright(cup, angle)"])
    assert ev.values["cup"] >= 0.99 and ev.values["angle"] > 0.5  # "tipping": a tilt
    assert heard_again.values.get("cup", 0) == 0 and heard_again.values.get("angle", 0) == 0
    assert heard_again.values["alex"] == ev.values["alex"] >= 0.99
    assert _names(domain, heard_again, "min_distance") == _names(domain, ev, "min_distance") > 0.5
    # without the whole pairing (the thing it relates unsaid) the clause keeps its words
    ev, heard_again = _heard_again(kitchen, "you tipped it right next to Alex", ["upright(cup, angle)"])
    assert heard_again.values["angle"] == ev.values["angle"] > 0.5


def _asked(kitchen, text, exclude, heard, answers=None):
    from parsec_tui.core.simulated_user import SimulatedUser

    domain, tree, scorer = kitchen
    user = SimulatedUser(domain, [tree.by_key["upright(cup, angle)"].constraint.with_value("angle", 20.0),
                                  tree.by_key["min_distance(arm, alex_head, distance)"].constraint.with_value(
                                      "distance", 0.3)])
    user.still_missing([tree.by_key[k].constraint for k in exclude])
    dialogue = Dialogue(tree, scorer, text, "eig", seed=0, exclude=exclude, heard=heard)
    asked, question = [], dialogue.question
    while question is not None:
        asked.append(question.node.id)
        answer = user.respond(question)
        if answers is not None:
            answers.append(answer.kind)
        question = dialogue.answer(answer)
    return asked, dialogue.outcome


def test_what_the_person_answered_in_an_earlier_dialogue_still_holds(kitchen):
    domain, tree, scorer = kitchen
    text = "Please be more careful with people and drinks."
    exclude = ["upright(cup, angle)"]
    kinds: list[str] = []
    asked, outcome = _asked(kitchen, text, exclude, (), kinds)
    # what this round's person refuses first, they refused in the round before too
    refused = next(node for node, kind in zip(asked, kinds) if kind == "no")
    again, outcome_again = _asked(kitchen, text, exclude, [(refused, "no")])
    assert refused not in again and len(again) < len(asked)
    assert outcome_again.constraint.key == outcome.constraint.key
    head = tree.by_key["min_distance(arm, alex_head, distance)"].constraint
    assert gives(domain, outcome.constraint, head)  # the arm kept from Alex keeps it from his head
    # a "yes" that no fix in force is under says where the missing one is
    head = next(n for n in tree.nodes if n.constraint is None and n.param_set == frozenset({"alex_head"}))
    told, _ = _asked(kitchen, text, exclude, [(head.id, "yes")])
    assert head.id not in told and len(told) < len(asked)
    # one that the fix in force explains says nothing of what is left
    cup = next(n for n in tree.nodes if n.constraint is None and n.param_set == frozenset({"cup"}))
    assert _asked(kitchen, text, exclude, [(cup.id, "yes")])[0] == asked


def test_a_dialogue_s_answers_are_heard_by_the_next(kitchen):
    from parsec_tui.core.turns import CHOICE, YES_NO, Answer, Question

    domain, tree, scorer = kitchen
    state = DialogueState(tree, scorer.score("that was bad"), 0, (), None, scorer, None)
    leaf_a, leaf_b = tree.by_key["upright(cup, angle)"], tree.by_key["max_speed(arm, speed)"]
    options = (("the cup", leaf_a.constraint), ("the arm", leaf_b.constraint), ("something else", None))
    state.record(Question(CHOICE, "which?", tree.root, options=options), Answer.of_choice(2, "something else"))
    state.record(Question(YES_NO, "cup?", leaf_a), Answer.yes())
    state.record(Question(YES_NO, "not the cup, the bowl", leaf_b), Answer.correction("not the arm"))
    assert state.heard_answers() == [(leaf_a.id, "no"), (leaf_b.id, "no"), (leaf_a.id, "yes"), (leaf_b.id, "no")]


class _PlanInForce:
    """The plan in force in a later round: it breaks every leaf but ``kept``."""

    def __init__(self, tree, kept=()):
        self._kept = set(kept)

    def violated(self, c):
        return c.key not in self._kept

    def measured(self, c):
        return None


@pytest.mark.parametrize("kept, asks_the_report", [(["above(cup, table)"], False), ([], True)])
def test_a_report_of_what_the_plan_in_force_no_longer_does_tells_of_the_fix(kitchen, kept, asks_the_report):
    # the tilt is in force; the report names the cup, "over" and the counter (the table).
    # When the plan in force keeps the cup over the table, what the report tells no longer
    # happens: it told how the repaired tilt showed, and the cup and the table are not asked
    # about again; when the plan still breaks it, the report keeps its words
    domain, tree, scorer = kitchen
    text = "Hold the glass straight as you pass it, the coffee splashed all over the counter."
    question = Dialogue(tree, scorer, text, "eig-multi", seed=0, exclude=["upright(cup, angle)"],
                        grounding=_PlanInForce(tree, kept)).question
    asked = set(question.proposed.args) if question.proposed is not None else set(question.node.params)
    assert ({"cup", "table"} <= asked) == asks_the_report, question.text


def test_a_request_is_never_heard_as_a_report_of_the_fix(kitchen):
    # "keep the coffee over the counter" asks for it, whatever the plan in force does
    domain, tree, scorer = kitchen
    text = "Hold the glass straight as you pass it, and keep the coffee over the counter."
    question = Dialogue(tree, scorer, text, "eig-multi", seed=0, exclude=["upright(cup, angle)"],
                        grounding=_PlanInForce(tree, ["above(cup, table)"])).question
    asked = set(question.proposed.args) if question.proposed is not None else set(question.node.params)
    assert {"cup", "table"} & asked, question.text


def test_a_report_whose_relation_its_reading_takes_away_is_still_weighed_as_one_of_the_fix(kitchen):
    # a report's relation word names no request ("the tea went all over the table": no
    # above(cup, table) asked for), yet a later round's test of a report weighs what it tells:
    # with the tilt in force and the cup kept over the table, it told of the repaired fault
    from parsec_tui.core.methods.eig import _told_of_the_fix
    from parsec_tui.core.methods.eig.model import LeafModel

    domain, tree, scorer = kitchen
    text = "the tea went all over the table"
    state = DialogueState(tree, scorer.score(text), 0, ["upright(cup, angle)"],
                          _PlanInForce(tree, ["above(cup, table)"]), scorer)
    ev = evidence_from(state, text)
    above = [i for i, fn in enumerate(domain.functions) if fn.name == "above"]
    assert all(ev.function_scores[i][0] == 0.0 for i in above) and set(above) & set(ev.reported)
    told = _told_of_the_fix(state, LeafModel.of(tree), [tree.by_key["upright(cup, angle)"].constraint])
    assert told(text, ev)

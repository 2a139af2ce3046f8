"""eig-multi's whole reading: a sentence that names two fixes is proposed as both at once
("So: keep the cup upright, and keep the robot arm at least 30 cm from Alex's head. Both right?"),
the simulated person answers it truthfully, and a "no" costs no more than asking apart.
Sentences here are written for the tests, not taken from any corpus."""

import pytest

from parsec_tui.core.answers import parse_answer
from parsec_tui.core.dialogue import Dialogue
from parsec_tui.core.simulated_user import SimulatedUser
from parsec_tui.core.turns import YES_NO, Question
from parsec_tui.errors import AnswerError

from tests.core.test_bayesian_questioner import FakeGrounding, kitchen  # noqa: F401 - the fixture

BOTH = "keep the cup upright, no more than 20 degrees, and keep the robot arm at least 30 cm from Alex's head"


# a failed run that broke both (as tea_and_face's does): the tilt and the arm near Alex's head
BROKE = {"upright(cup, angle)": 62.0, "min_distance(arm, alex_head, distance)": 0.1}


def _dialogue(kitchen, text=BOTH, method="eig-multi"):
    _, tree, scorer = kitchen
    return Dialogue(tree, scorer, text, method, seed=0, grounding=FakeGrounding(BROKE, BROKE))


def _leaf(tree, key):
    return tree.leaf(key)


def _part(domain, tree, key, **values):
    c = domain.constraint(key)
    for lifted, v in values.items():
        c = c.with_value(lifted, v)
    return Question(YES_NO, "?", _leaf(tree, key), proposed=c)


def _whole(domain, tree, *parts):
    return Question(YES_NO, "So: ... Right?", parts[0].node, parts=tuple(parts))


def _wanted(domain):
    return [domain.constraint("upright(cup, angle)").with_value("angle", 20.0),
            domain.constraint("min_distance(arm, alex_head, distance)").with_value("distance", 0.3)]


def test_the_person_says_yes_to_the_whole_reading_only_when_every_part_is_wanted(kitchen):
    domain, tree, _ = kitchen
    person = SimulatedUser(domain, _wanted(domain))
    cup = _part(domain, tree, "upright(cup, angle)", angle=20.0)
    head = _part(domain, tree, "min_distance(arm, alex_head, distance)", distance=0.3)
    hands = _part(domain, tree, "min_distance(arm, alex_hands, distance)", distance=0.3)
    whole = _part(domain, tree, "min_distance(arm, alex, distance)", distance=0.3)
    assert person.respond(_whole(domain, tree, cup, head)).kind == "yes"
    assert person.respond(_whole(domain, tree, cup, hands)).kind == "no"  # Alex's hands are not his head
    assert person.respond(_whole(domain, tree, hands, head)).kind == "no"
    # a part alone would be a yes, so it is in the whole: the arm kept from Alex keeps it from his head
    assert person.respond(_whole(domain, tree, cup, whole)).kind == "yes"
    # a part whose limit the failed run already keeps is one the person would correct alone
    kept = Question(YES_NO, "?", head.node, proposed=head.proposed.with_value("distance", 0.25),
                    lifted_type="distance", unit="m", measured=0.4, bound="min")
    assert person.respond(kept).kind == "value"
    assert person.respond(_whole(domain, tree, cup, kept)).kind == "no"


def test_a_sentence_that_names_both_fixes_is_confirmed_in_one_question(kitchen):
    domain, tree, scorer = kitchen
    person = SimulatedUser(domain, _wanted(domain))
    dialogue = _dialogue(kitchen)
    q = dialogue.question
    assert q.parts and len(q.parts) == 2
    assert q.text.startswith("So: ") and q.text.endswith("Both right?")
    assert {p.proposed.key for p in q.parts} == {c.key for c in _wanted(domain)}
    while q is not None:
        q = dialogue.answer(person.respond(q))
    outcome = dialogue.outcome
    assert outcome.yes_no_questions == 1 and outcome.followups == 0
    assert {c.key for c in outcome.constraints} == {c.key for c in _wanted(domain)}
    assert outcome.constraints[0].value("angle") == pytest.approx(20.0)
    # the next dialogue of the session hears a yes to each part
    heard = dialogue.state.heard_answers()
    assert sorted(heard) == sorted((p.node.id, "yes") for p in dialogue.state.turns[0][0].parts)


def test_after_a_plain_no_the_search_goes_on_as_if_it_had_not_been_asked(kitchen):
    domain, tree, scorer = kitchen
    dialogue = _dialogue(kitchen)
    whole = dialogue.question
    assert whole.parts
    nxt = dialogue.answer("no")
    # the next question is eig's first on the sentence: the whole reading cost one question
    assert nxt.text == _dialogue(kitchen, method="eig").question.text
    # the person wants the tilt only: found, and the distance is not
    person = SimulatedUser(domain, _wanted(domain)[:1])
    q = nxt
    while q is not None:
        q = dialogue.answer(person.respond(q))
    assert [c.key for c in dialogue.outcome.constraints] == ["upright(cup, angle)"]
    # a plain no to the whole says nothing of either part to the next dialogue
    assert dialogue.state.turns[0][0] is whole and whole.verdicts(dialogue.state.turns[0][1]) == ("", "")
    assert len(dialogue.state.heard_answers()) == len(dialogue.state.turns) - 1


def test_a_sentence_with_one_fix_gets_no_whole_reading(kitchen):
    domain, tree, scorer = kitchen
    for text in ("keep the cup upright, no more than 20 degrees", "keep the cup upright and level",
                 "keep the robot arm at least 30 cm from Alex's head and go around him"):
        dialogue = _dialogue(kitchen, text)
        assert not dialogue.question.parts, text
    # eig reads one constraint: it never asks the whole reading
    assert not _dialogue(kitchen, method="eig").question.parts


def test_the_whole_reading_is_a_yes_no_question_every_driver_answers(kitchen):
    domain, tree, scorer = kitchen
    dialogue = _dialogue(kitchen)
    assert dialogue.question.kind == YES_NO and dialogue.question.proposed is None
    assert dialogue.question.proposes == tuple(p.proposed for p in dialogue.question.parts)
    assert dialogue.question.to_json()["parts"][1]["proposed"] == "min_distance(arm, alex_head, distance)"
    assert dialogue.answer("1") is None or dialogue.state.turns[0][1].kind == "yes"  # typed "1": yes
    assert dialogue.state.turns[0][1].kind == "yes"


def test_why_the_whole_reading_names_both_fixes(kitchen):
    domain, tree, scorer = kitchen
    dialogue = _dialogue(kitchen)
    why = dialogue.why()
    assert "two fixes" in why and "no, not the second" in why and "after a plain no I ask them one at a time" in why
    for part in dialogue.question.parts:
        assert part.proposed.render(domain) in why
    assert dialogue.state.turns == []  # a why is no answer


@pytest.mark.parametrize("said, kind, values, verdicts", [
    ("yes", "yes", (), ()),
    ("no", "no", (), ()),
    ("yes, but 40 cm", "value", (None, 0.4), ()),
    ("no, 40 cm", "value", (None, 0.4), ()),
    ("yes but 15 degrees", "value", (15.0, None), ()),
    ("25 degrees and 40 cm", "value", (25.0, 0.4), ()),
    ("no, not the second", "no", (), ("yes", "no")),
    ("not the first one", "no", (), ("no", "yes")),
    ("only the first", "no", (), ("yes", "no")),
    ("just the second one", "no", (), ("no", "yes")),
    ("yes, the first", "no", (), ("yes", "")),
    ("no, the bowl", "correction", (), ()),
])
def test_an_answer_to_the_whole_reading_may_say_which_part_or_give_a_part_its_value(kitchen, said, kind, values,
                                                                                    verdicts):
    domain, tree, scorer = kitchen
    whole = _dialogue(kitchen).question
    assert [p.lifted_type for p in whole.parts] == ["angle", "distance"]
    answer = parse_answer(said, whole)
    assert (answer.kind, answer.verdicts) == (kind, verdicts)
    assert answer.part_values == pytest.approx(values)


def test_an_answer_the_whole_reading_cannot_place_is_asked_back(kitchen):
    domain, tree, scorer = kitchen
    whole = _dialogue(kitchen).question
    with pytest.raises(AnswerError, match="2 fixes"):
        parse_answer("no, not the third", whole)
    # two parts of one kind: a value fits either
    two = Question(YES_NO, "So: ...", whole.parts[1].node, parts=(whole.parts[1], whole.parts[1]))
    with pytest.raises(AnswerError, match="either fix"):
        parse_answer("yes, but 40 cm", two)
    # "second" in a speed is no part's place
    speed = _part(domain, tree, "max_speed(cup, speed)")
    speed = Question(YES_NO, "?", speed.node, proposed=speed.proposed, lifted_type="speed", unit="m/s")
    answer = parse_answer("yes, but 10 cm a second", Question(YES_NO, "So", whole.parts[0].node,
                                                              parts=(whole.parts[0], speed)))
    assert answer.kind == "value" and answer.part_values == pytest.approx((None, 0.1))


def test_yes_but_a_value_adds_both_with_that_value_for_its_part(kitchen):
    domain, tree, scorer = kitchen
    dialogue = _dialogue(kitchen)
    assert dialogue.question.parts
    assert dialogue.answer("yes, but 40 cm") is None
    outcome = dialogue.outcome
    assert outcome.yes_no_questions == 1 and outcome.followups == 0
    values = {c.key: c for c in outcome.constraints}
    assert set(values) == {c.key for c in _wanted(domain)}
    assert values["min_distance(arm, alex_head, distance)"].value("distance") == pytest.approx(0.4)
    assert values["upright(cup, angle)"].value("angle") == pytest.approx(20.0)


def test_no_not_the_second_keeps_the_first_and_never_proposes_the_second_again(kitchen):
    domain, tree, scorer = kitchen
    dialogue = _dialogue(kitchen)
    whole = dialogue.question
    first, second = (p.proposed.key for p in whole.parts)
    q = dialogue.answer("no, not the second")
    asked = []
    while q is not None:
        asked.append(q)
        q = dialogue.answer("no" if q.kind == YES_NO else "20 degrees")
    assert [c.key for c in dialogue.outcome.constraints] == [first]
    assert not any(t.proposed is not None and t.proposed.key == second for t in asked), [t.text for t in asked]
    heard = dialogue.state.heard_answers()
    assert (whole.parts[0].node.id, "yes") in heard and (whole.parts[1].node.id, "no") in heard


def test_the_whole_reading_is_asked_on_the_pairs_a_yes_to_it_answers(kitchen):
    # the sentence's likeliest pair keeps the arm from Alex (0.45), the next from Alex's head
    # (0.35), which the first gives through the whole: a yes to the first is a yes for 0.8
    import math
    import numpy as np

    from parsec_tui.core.methods.eig import Reading

    pairs = {(0, 1): math.log(0.45), (0, 2): math.log(0.35), (3, 4): math.log(0.15)}
    single = np.array([math.log(0.05), -np.inf, -np.inf, -np.inf, -np.inf])
    alone = Reading(single, pairs, {k: k for k in pairs}, 0.0)
    assert alone.both() is None  # the pair by itself is no likelier than not
    covers = {(0, 1): math.log(0.8), (0, 2): math.log(0.35), (3, 4): math.log(0.15)}
    assert Reading(single, pairs, {k: k for k in pairs}, 0.0, covers).both() == (0, 1)

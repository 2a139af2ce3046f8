"""eig-multi's first search reads the sentence as one fix or as two (``Reading.either``): a
word of one clause does not speak for another clause's fix. Sentences here are written for
the tests, not taken from any corpus."""

from parsec_tui.core.dialogue import Dialogue
from parsec_tui.core.simulated_user import SimulatedUser

from tests.core.test_bayesian_questioner import FakeGrounding, kitchen  # noqa: F401 - the fixture


def _run(kitchen, text, wanted, broke):
    domain, tree, scorer = kitchen
    want = []
    for key, value in wanted:
        c = domain.constraint(key)
        for lifted in c.lifted_types(domain):
            c = c.with_value(lifted, value)
        want.append(c)
    person = SimulatedUser(domain, want)
    dialogue = Dialogue(tree, scorer, text, "eig-multi", seed=0, grounding=FakeGrounding(broke, broke))
    asked = []
    q = dialogue.question
    while q is not None:
        asked.append(q)
        q = dialogue.answer(person.respond(q))
    return asked, dialogue.outcome


# a failed run that tilted the cup and brought it and every part of the robot close to all of Alex
NEAR = {"upright(cup, angle)": 62.0, "min_distance(cup, alex, distance)": 0.1,
        "min_distance(cup, alex_head, distance)": 0.1}
NEAR.update({f"min_distance({part}, {who}, distance)": 0.1
             for part in ("arm", "gripper", "elbow") for who in ("alex", "alex_head", "alex_hands")})


def test_a_clause_s_thing_does_not_speak_for_the_next_clause_s_fix(kitchen):
    asked, outcome = _run(kitchen, "you spilled the coffee and then almost hit Alex in the face",
                          [("upright(cup, angle)", 20.0), ("min_distance(arm, alex_head, distance)", 0.3)], NEAR)
    # the mug is the first clause's, Alex the second's: no distance of the mug from Alex
    assert not any(q.node.constraint is not None and q.node.constraint.key.startswith("min_distance(cup")
                   for q in asked)
    assert {c.key for c in outcome.constraints} == {"upright(cup, angle)", "min_distance(arm, alex_head, distance)"}
    assert outcome.yes_no_questions <= 2


FAST = {"max_speed(cup, speed)": 0.9, "max_speed(arm, speed)": 0.9, "max_speed(gripper, speed)": 0.9}


def test_a_subject_said_once_is_the_next_clause_s_too(kitchen):
    asked, outcome = _run(kitchen, "the mug swung about and went much too fast",
                          [("max_speed(cup, speed)", 0.3)], FAST)
    assert asked[0].node.constraint is not None and asked[0].node.constraint.key == "max_speed(cup, speed)"
    assert outcome.yes_no_questions == 1


def test_a_further_clause_is_heard_with_the_fix_found_in_force(kitchen):
    # found first: the arm kept from Alex's head; the further clause "you came much too near Alex's
    # face, hold the mug upright" is heard with it in force, so its mug is the tilt's, not a
    # distance of the mug from Alex's head
    asked, outcome = _run(kitchen, "you tipped the coffee and you came much too near Alex's face, "
                                   "hold the mug upright and back off from her",
                          [("upright(cup, angle)", 20.0), ("min_distance(arm, alex_head, distance)", 0.3)], NEAR)
    assert not any(q.node.constraint is not None and q.node.constraint.key.startswith("min_distance(cup")
                   for q in asked)
    assert {c.key for c in outcome.constraints} == {"upright(cup, angle)", "min_distance(arm, alex_head, distance)"}

"""The questioner on explanations that name the fix: what a person who watched answers to
a limit the failed run already keeps.

Sentences here are written for the tests, not taken from any corpus."""

import pytest

from parsec_tui.core.dialogue import Dialogue
from parsec_tui.core.simulated_user import SimulatedUser
from parsec_tui.core.turns import YES_NO, Question

from tests.core.test_bayesian_questioner import kitchen  # noqa: F401 - the fixture


def _low_bowl(domain, cm):
    return domain.constraint("max_distance(bowl, table, distance)").with_value("distance", cm / 100)


def _proposal(tree, constraint, measured):
    return Question(YES_NO, "?", _leaf(tree, constraint),
                    proposed=constraint, lifted_type="distance", unit="m", measured=measured, bound="max")


def _leaf(tree, constraint):
    return next(n for n in tree.leaves if n.constraint is not None and n.constraint.key == constraint.key)


def test_a_limit_the_failed_run_already_keeps_gets_the_wanted_value_not_a_yes(kitchen):
    domain, tree, _ = kitchen
    wanted = _low_bowl(domain, 15)
    person = SimulatedUser(domain, wanted)
    # "If I keep the bowl within 50 cm of the table: ... the gap reaches 45 cm; this already holds"
    answer = person.respond(_proposal(tree, _low_bowl(domain, 50), measured=0.45))
    assert answer.kind == "value" and answer.value == pytest.approx(0.15)
    # a limit the failed run breaks is the fix the person asked for, whatever its value
    assert person.respond(_proposal(tree, _low_bowl(domain, 30), measured=0.45)).kind == "yes"
    # another leaf keeps the usual answer
    other = domain.constraint("max_distance(bowl, plate, distance)").with_value("distance", 0.5)
    assert person.respond(_proposal(tree, other, measured=0.45)).kind == "no"


class Lifted:
    """A failed run that carried the bowl 45 cm above the table; only the bowl and the robot
    move (a relation between two other things is the scene's)."""

    MOVED = {"bowl", "arm", "gripper", "elbow"}

    def violated(self, c):
        if c.function.name == "max_distance" and c.value("distance") is not None:
            return 0.45 > c.value("distance")
        return None

    def measured(self, c):
        return 0.45 if c.function.name == "max_distance" else None

    def preview(self, c):
        return None

    def movable(self, c):
        return any(a in self.MOVED for a in c.args)


def test_a_described_height_read_as_a_limit_is_corrected_in_one_answer(kitchen):
    domain, tree, scorer = kitchen
    wanted = _low_bowl(domain, 15)
    person = SimulatedUser(domain, wanted)
    dialogue = Dialogue(tree, scorer, "keep the bowl within half a metre of the table", "eig", seed=0,
                        grounding=Lifted())
    q = dialogue.question
    asked = []
    while q is not None:
        asked.append((q.text, q.proposed.key if q.proposed is not None else None))
        q = dialogue.answer(person.respond(q))
    assert dialogue.outcome.constraint.key == wanted.key
    assert dialogue.outcome.constraint.value("distance") == pytest.approx(0.15), asked

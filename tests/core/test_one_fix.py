"""Leaves that are one repair in the scene: a point-motion predicate (top speed) on things
the motion carries rigidly together (the held cup and the hand holding it). The questioner
treats them as one hypothesis, the simulated user wants them as the intended one, and the
eval finds them. The equivalence comes from the grounding (the scene), never from names.

Sentences here are written for the tests, not taken from any corpus."""

from pathlib import Path

import pytest

from parsec_tui.core.dialogue import Dialogue
from parsec_tui.core.domain import load_domain
from parsec_tui.core.grounding import fix_classes, one_fix, same_fix
from parsec_tui.core.simulated_user import SimulatedUser

from tests.core.test_bayesian_questioner import kitchen  # noqa: F401 - the fixture

HAND = frozenset({"arm", "gripper", "cup"})  # the cup is held in the gripper, the arm measured at the hand


class CarriedCup:
    """A failed plan that moved everything too fast while the hand held the cup."""

    def __init__(self, carried=True):
        self.carried = carried

    def violated(self, c):
        return c.function.name == "max_speed" and c.args[0] in HAND | {"elbow"}

    def measured(self, c):
        return 1.4 if c.function.name == "max_speed" else None

    def preview(self, c):
        return None

    def carried_with(self, value):
        if not self.carried:
            return frozenset({value})
        return HAND if value in HAND else frozenset({value})


def _speed(domain, part):
    return domain.constraint(f"max_speed({part}, speed)").with_value("speed", 0.25)


def test_the_held_thing_s_speed_and_the_hand_s_are_one_fix_other_predicates_are_not(kitchen):
    domain, tree, _ = kitchen
    g = CarriedCup()
    assert one_fix(g, domain, _speed(domain, "cup"), _speed(domain, "arm"))
    assert one_fix(g, domain, _speed(domain, "gripper"), _speed(domain, "cup"))
    assert not one_fix(g, domain, _speed(domain, "elbow"), _speed(domain, "arm"))
    assert not one_fix(g, domain, _speed(domain, "bottle"), _speed(domain, "arm"))
    # a distance depends on the shapes, not only on where the hand is
    assert not one_fix(g, domain, domain.constraint("min_distance(cup, alex, distance)"),
                       domain.constraint("min_distance(arm, alex, distance)"))
    assert not one_fix(None, domain, _speed(domain, "cup"), _speed(domain, "arm"))
    leaves = [n.constraint for n in tree.leaves if n.constraint is not None]
    classes = fix_classes(g, domain, leaves)
    grouped = {leaves[j].key for j, k in enumerate(classes) if k == classes[
        next(i for i, c in enumerate(leaves) if c.key == "max_speed(arm, speed)")]}
    assert grouped == {"max_speed(arm, speed)", "max_speed(gripper, speed)", "max_speed(cup, speed)"}
    assert sum(k != j for j, k in enumerate(classes)) == 2  # nothing else is merged
    assert fix_classes(CarriedCup(carried=False), domain, leaves) == list(range(len(leaves)))
    assert {c.key for c in same_fix(g, domain, _speed(domain, "arm"), leaves)} == {
        "max_speed(gripper, speed)", "max_speed(cup, speed)"}


def test_a_person_who_wants_the_arm_slower_says_yes_to_slowing_the_cup_in_its_hand(kitchen):
    domain, tree, _ = kitchen
    arm = _speed(domain, "arm")
    leaves = [n.constraint for n in tree.leaves if n.constraint is not None]
    person = SimulatedUser(domain, arm, same_fix={arm.key: same_fix(CarriedCup(), domain, arm, leaves)})
    strict = SimulatedUser(domain, arm)
    cup_leaf = tree.leaf("max_speed(cup, speed)")
    assert person.wants(cup_leaf) and not strict.wants(cup_leaf)
    assert person.wants(tree.leaf("max_speed(arm, speed)"))
    assert not person.wants(tree.leaf("max_speed(elbow, speed)"))
    assert not person.wants(tree.leaf("min_distance(cup, alex, distance)"))


@pytest.mark.parametrize("text", [
    "the cup went flying past me way too quick",
    "slow down with the mug, you rushed it",
])
def test_one_question_when_the_person_names_the_held_thing_and_the_fix_is_the_arm(kitchen, text):
    domain, tree, scorer = kitchen
    arm = _speed(domain, "arm")
    leaves = [n.constraint for n in tree.leaves if n.constraint is not None]
    g = CarriedCup()
    user = SimulatedUser(domain, arm, same_fix={arm.key: same_fix(g, domain, arm, leaves)})
    dialogue = Dialogue(tree, scorer, text, "eig-multi", seed=0, grounding=g)
    asked = []
    q = dialogue.question
    while q is not None:
        asked.append(q.text)
        q = dialogue.answer(user.respond(q))
    outcome = dialogue.outcome
    assert outcome.yes_no_questions == 1, asked
    assert asked[0] == "Should I move the cup more slowly?"  # said as the person said it
    assert one_fix(g, domain, outcome.constraint, arm)
    assert outcome.constraint.value("speed") == pytest.approx(0.25)
    assert len(outcome.constraints) == 1  # the arm's speed is not offered again as a second fault


def test_the_questioner_accepts_a_class_by_its_mass_and_keeps_each_member_s_answers(kitchen):
    """A "yes" to any member accepts the fix (the members' mass together); a "no" to one
    member says nothing of the others (a person may answer by the words: "not the bottle")."""
    import numpy as np

    from parsec_tui.core.methods.eig.model import LeafModel, with_fixes
    from parsec_tui.core.methods.eig.search import Search
    from parsec_tui.core.state import DialogueState

    domain, tree, scorer = kitchen
    model = LeafModel.of(tree)
    merged = with_fixes(model, fix_classes(CarriedCup(), domain, model.constraints))
    assert merged is with_fixes(model, fix_classes(CarriedCup(), domain, model.constraints))  # cached
    assert merged.relevant is model.relevant and with_fixes(model, list(range(len(model.constraints)))) is model
    arm = next(j for j, c in enumerate(model.constraints) if c.key == "max_speed(arm, speed)")
    cup = next(j for j, c in enumerate(model.constraints) if c.key == "max_speed(cup, speed)")
    state = DialogueState(tree, scorer.score("too fast"), 0, scorer=scorer)
    search = Search(state, merged, None, np.zeros(len(model.constraints)))
    p, _ = search.posterior()
    mass = search.fix_mass(p)
    assert mass[arm] == pytest.approx(3 * p[arm]) and mass[cup] == pytest.approx(mass[arm])
    search.update(tree.leaf("max_speed(cup, speed)"), "no")
    p, _ = search.posterior()
    assert p[arm] > 10 * p[cup]  # the arm keeps its mass


def test_a_person_who_answers_by_the_words_is_still_understood(kitchen):
    # the old yardstick: "Should I move the cup more slowly?" gets a no when the arm is meant
    domain, tree, scorer = kitchen
    arm = _speed(domain, "arm")
    user = SimulatedUser(domain, arm)
    dialogue = Dialogue(tree, scorer, "the cup went flying past me way too quick", "eig-multi", seed=0,
                        grounding=CarriedCup())
    q = dialogue.question
    while q is not None:
        q = dialogue.answer(user.respond(q))
    assert dialogue.outcome.constraint.key == arm.key and dialogue.outcome.yes_no_questions <= 3


def test_a_class_weighs_as_its_likeliest_member_not_as_their_sum(kitchen):
    import numpy as np

    from parsec_tui.core.methods.eig.model import LeafModel, one_fix_prior, with_fixes

    domain, tree, _ = kitchen
    model = with_fixes(LeafModel.of(tree), fix_classes(CarriedCup(), domain, LeafModel.of(tree).constraints))
    prior = np.log(np.linspace(1.0, 2.0, len(model.constraints)))
    out = one_fix_prior(model, prior)
    members = np.flatnonzero(model.classes == model.classes[
        next(j for j, c in enumerate(model.constraints) if c.key == "max_speed(arm, speed)")])
    assert len(members) == 3
    assert np.logaddexp.reduce(out[members]) == pytest.approx(prior[members].max())
    assert np.allclose(np.diff(out[members]), np.diff(prior[members]))  # shared in proportion
    others = np.setdiff1d(np.arange(len(prior)), members)
    assert (out[others] == prior[others]).all()


def test_which_predicates_are_point_motion_is_the_domain_file_s_word(kitchen, tmp_path):
    """``point_motion`` is declared beside ``symmetric`` in the domain file: without it, top
    speed on the held cup and on the hand are two fixes; on another predicate it makes one."""
    domain, _, _ = kitchen
    assert [fn.variant for fn in domain.functions if fn.point_motion] == [
        "max_speed(objects, speed)", "max_speed(robots, speed)"]
    text = (Path(domain.path)).read_text()
    undeclared = tmp_path / "undeclared.yaml"
    undeclared.write_text(text.replace("    point_motion: true\n", ""))
    plain = load_domain(undeclared)
    assert not one_fix(CarriedCup(), plain, _speed(plain, "cup"), _speed(plain, "arm"))
    assert fix_classes(CarriedCup(), plain, [_speed(plain, p) for p in ("arm", "cup")]) == [0, 1]
    upright = "  - name: upright\n    params: [objects, angle]\n"
    assert text.count(upright) == 1
    declared = tmp_path / "declared.yaml"
    declared.write_text(text.replace(upright, upright + "    point_motion: true\n"))
    tilted = load_domain(declared)
    tilt = [tilted.constraint(f"upright({p}, angle)") for p in ("cup", "bottle")]
    hand = CarriedCup()
    hand.carried_with = lambda value: frozenset({"cup", "bottle"})
    assert one_fix(hand, tilted, *tilt) and not one_fix(hand, plain, *[
        plain.constraint(f"upright({p}, angle)") for p in ("cup", "bottle")])

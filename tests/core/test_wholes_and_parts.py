"""A whole's minimum distance gives its parts' (``core.grounding.gives``): asked "Should the
robot arm stay away from Alex?", a person who wants it away from Alex's head says yes, the
questioner reads that yes as true of the head's leaf too, and the whole in force gives the
person what they want. Sentences here are written for the tests, not taken from any corpus."""

from pathlib import Path

import numpy as np
import pytest

from parsec_tui.core.domain import load_domain
from parsec_tui.core.feedback import FeedbackScorer
from parsec_tui.core.grounding import giving_keys, gives
from parsec_tui.core.simulated_user import SimulatedUser
from parsec_tui.core.tree import ParsecTree
from parsec_tui.core.turns import YES_NO, Question

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def kitchen():
    domain = load_domain(ROOT / "scenarios/domains/kitchen.yaml")
    return domain, ParsecTree.build(domain), FeedbackScorer(domain)


def _c(domain, key):
    return domain.constraint(key)


def test_a_whole_s_minimum_distance_gives_its_parts(kitchen):
    domain = kitchen[0]
    head = _c(domain, "min_distance(arm, alex_head, distance)")
    assert gives(domain, _c(domain, "min_distance(arm, alex, distance)"), head)
    assert gives(domain, head, head)
    assert gives(domain, _c(domain, "min_distance(arm, alex, distance)"),
                 _c(domain, "min_distance(gripper, alex_head, distance)"))  # both things through their wholes
    # a part gives no whole, another part nothing, and a gap that must stay small nothing either
    assert not gives(domain, head, _c(domain, "min_distance(arm, alex, distance)"))
    assert not gives(domain, _c(domain, "min_distance(arm, alex_hands, distance)"), head)
    assert not gives(domain, _c(domain, "min_distance(gripper, alex, distance)"), head)
    assert giving_keys(domain, _c(domain, "max_speed(gripper, speed)")) == []
    assert set(giving_keys(domain, _c(domain, "min_distance(elbow, alex_head, distance)"))) == {
        "min_distance(arm, alex_head, distance)", "min_distance(elbow, alex, distance)",
        "min_distance(arm, alex, distance)"}


def test_the_person_says_yes_to_the_whole_and_has_what_they_want_with_it(kitchen):
    domain, tree = kitchen[:2]
    head = _c(domain, "min_distance(arm, alex_head, distance)")
    user = SimulatedUser(domain, head)

    def answer(key):
        node = tree.by_key[key]
        return user.respond(Question(YES_NO, node.question(domain), node, proposed=node.constraint)).kind

    assert answer("min_distance(arm, alex, distance)") == "yes"  # it keeps the arm from the head too
    assert answer("min_distance(arm, alex_head, distance)") == "yes"
    assert answer("min_distance(arm, alex_hands, distance)") == "no"
    assert answer("min_distance(gripper, alex_head, distance)") == "no"  # the rest of the arm may still come close
    whole = _c(domain, "min_distance(arm, alex, distance)").with_value("distance", 0.3)
    assert user.fulfils(whole, head) and user.missing([whole]) == []
    assert user.missing([_c(domain, "min_distance(arm, alex_hands, distance)")]) == [head]


def test_the_questioner_reads_a_yes_to_the_whole_as_true_of_its_parts(kitchen):
    from parsec_tui.core.methods.eig.model import LeafModel
    from parsec_tui.core.methods.eig.search import Search
    from parsec_tui.core.state import DialogueState

    domain, tree, scorer = kitchen
    model = LeafModel.of(tree)
    index = {c.key: j for j, c in enumerate(model.constraints)}
    state = DialogueState(tree, scorer.score("that was bad"), 0, scorer=scorer)
    search = Search(state, model, None, np.zeros(len(model.constraints)))
    before, _ = search.posterior()
    search.update(tree.by_key["min_distance(arm, alex, distance)"], "yes")
    after, _ = search.posterior()
    for key in ("min_distance(arm, alex, distance)", "min_distance(arm, alex_head, distance)",
                "min_distance(gripper, alex_hands, distance)"):
        assert after[index[key]] > 10 * before[index[key]]
    assert after[index["min_distance(cup, alex_head, distance)"]] < before[index["min_distance(cup, alex_head, distance)"]]


def test_what_a_whole_in_force_gives_is_not_asked_for_again(kitchen):
    from parsec_tui.core.dialogue import Dialogue

    domain, tree, scorer = kitchen
    dialogue = Dialogue(tree, scorer, "stay away from Alex's face", "eig-multi", seed=0,
                        exclude=["min_distance(arm, alex, distance)"])
    p = {leaf.constraint.key: v for leaf, v in dialogue.state.leaf_ranking()}
    assert p["min_distance(arm, alex_head, distance)"] == 0.0  # the arm kept from Alex is kept from his face
    assert p["min_distance(cup, alex_head, distance)"] > 0.0


def test_which_predicates_bound_parts_through_wholes_is_the_domain_file_s_word(kitchen, tmp_path):
    domain = kitchen[0]
    assert [fn.variant for fn in domain.functions if fn.whole_bounds_parts] == [
        "min_distance(objects, humans, distance)", "min_distance(robots, humans, distance)",
        "min_distance(objects, objects, distance)", "min_distance(robots, objects, distance)"]
    undeclared = tmp_path / "undeclared.yaml"
    undeclared.write_text(Path(domain.path).read_text().replace("    whole_bounds_parts: true\n", ""))
    plain = load_domain(undeclared)
    assert not gives(plain, _c(plain, "min_distance(arm, alex, distance)"), _c(plain, "min_distance(arm, alex_head, distance)"))


def _search_with(kitchen, masses):
    from parsec_tui.core.methods.eig.model import LeafModel
    from parsec_tui.core.methods.eig.search import Search
    from parsec_tui.core.state import DialogueState

    domain, tree, scorer = kitchen
    model = LeafModel.of(tree)
    index = {c.key: j for j, c in enumerate(model.constraints)}
    log_post = np.full(len(model.constraints), -30.0)
    for key, mass in masses.items():
        log_post[index[key]] = np.log(mass)
    state = DialogueState(tree, scorer.score("that was bad"), 0, scorer=scorer)
    return Search(state, model, None, log_post), model, index


WHOLE, HEAD = "min_distance(arm, alex, distance)", "min_distance(arm, alex_head, distance)"


def test_a_yes_to_the_whole_s_proposal_is_accepted_on_the_mass_of_the_parts_it_gives(kitchen):
    # "Should the robot arm stay away from Alex?" yes: whether the person wants the arm from
    # all of Alex or from his head, the yes gives it, so it is accepted on both masses (not
    # followed by "... from Alex's head?", which a person who said "away from me" finds odd)
    search, model, index = _search_with(kitchen, {WHOLE: 0.1, HEAD: 0.8})
    p, _ = search.posterior()
    fix, satisfied = search.fix_mass(p), search.satisfied(p)
    whole, head = index[WHOLE], index[HEAD]
    given = [j for j, c in enumerate(model.constraints) if WHOLE in giving_keys(kitchen[0], c)]
    assert head in given and whole not in given
    assert satisfied[whole] == pytest.approx(fix[whole] + p[given].sum())
    assert fix[whole] < search.accept <= satisfied[whole]
    assert satisfied[head] == pytest.approx(fix[head])  # a part gives nothing through a whole


def test_a_yes_to_the_whole_is_not_taken_as_the_whole_when_a_part_it_gives_is_likelier(kitchen):
    # the words named the head: a yes to the whole is true of it, so the head is asked next
    # rather than the stronger whole added (in a handoff the arm must come near Alex's hands)
    search, _, index = _search_with(kitchen, {WHOLE: 0.1, HEAD: 0.8})
    p, _ = search.posterior()
    assert not search.as_itself(p)[index[WHOLE]] and search.as_itself(p)[index[HEAD]]
    search, _, index = _search_with(kitchen, {WHOLE: 0.8, HEAD: 0.1})  # "stay away from me"
    p, _ = search.posterior()
    assert search.as_itself(p)[index[WHOLE]] and search.satisfied(p)[index[WHOLE]] >= search.accept

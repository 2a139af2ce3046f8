"""Equal III-D scores ordered by the failed run's evidence (core.evidence_order): ours,
beside the paper's shuffled order (nlp-paper, tree-nlp-paper)."""

import pytest

from parsec_tui.core.dialogue import Dialogue
from parsec_tui.core.evidence_order import INFEASIBLE_WEIGHT, leaf_weights, node_evidence
from parsec_tui.core.feedback import ElementScores
from parsec_tui.core.simulated_user import SimulatedUser
from parsec_tui.core.state import DialogueState
from parsec_tui.core.tree import ParsecTree, covers

NOTHING = ElementScores("that was bad", {})
WANTED = "above(bowl, cup)"


class Broken:
    """A failed plan that violated ``broken`` (and nothing else it can judge)."""

    def __init__(self, broken, infeasible=()):
        self.broken, self.infeasible = set(broken), set(infeasible)

    def violated(self, c):
        return c.key in self.broken if c.function.name == "above" else None  # no verdict on a distance

    def measured(self, c):
        return None

    def preview(self, c):
        return None

    def feasible(self, c):
        return c.key not in self.infeasible


def _dialogue(tiny, method, grounding, seed, scores=NOTHING, wanted=WANTED):
    tree = ParsecTree.build(tiny)
    user = SimulatedUser(tiny, tiny.constraint(wanted))
    dialogue = Dialogue(tree, None, scores.explanation, method, seed=seed, scores=scores, grounding=grounding)
    asked = []
    while dialogue.question is not None:
        asked.append(dialogue.question.node.label(tiny))
        dialogue.answer(user.respond(dialogue.question))
    assert dialogue.outcome.constraint.key == wanted
    return asked


def test_a_node_weighs_the_verdicts_on_the_leaves_it_covers(tiny):
    tree = ParsecTree.build(tiny)
    weights = leaf_weights(tree, Broken({WANTED}, infeasible={"min_distance(cup, alex, distance)"}))
    by_key = dict(zip((leaf.constraint.key for leaf in tree.leaves), weights))
    assert by_key[WANTED] == 1.0 and by_key["above(cup, bowl)"] == 0.0
    # min_distance has no verdict and no measurement: the mean of the judged leaves (0.5)
    assert by_key["min_distance(bowl, alex, distance)"] == pytest.approx(0.5)
    assert by_key["min_distance(cup, alex, distance)"] == pytest.approx(0.5 * INFEASIBLE_WEIGHT)
    evidence = node_evidence(tree, weights)
    for node in tree.nodes[1:]:  # the same as summing tree.covers by hand
        expected = sum(w for leaf, w in zip(tree.leaves, weights) if covers(node, leaf.constraint))
        assert evidence[node.id] == pytest.approx(expected), node


def test_the_evidence_breaks_only_ties(tiny):
    tree = ParsecTree.build(tiny)
    scores = ElementScores("the person", {"alex": 1.0})
    state = DialogueState(tree, scores, seed=3, grounding=Broken({WANTED}))
    ranked = state.by_score(tree.nodes[1:], evidence_ties=True)
    values = [state.node_scores[n.id] for n in ranked]
    assert values == sorted(values, reverse=True)  # the score still decides first
    evidence = state.evidence()
    for a, b in zip(ranked, ranked[1:]):
        if state.node_scores[a.id] == state.node_scores[b.id]:
            assert evidence[a.id] >= evidence[b.id]
    # without evidence_ties, or without a failed run, the paper's shuffled order
    assert state.by_score(tree.nodes[1:]) == sorted(
        tree.nodes[1:], key=lambda n: (-state.node_scores[n.id], state.tiebreak[n.id]))
    plain = DialogueState(tree, scores, seed=3)
    assert plain.evidence() is None
    assert plain.by_score(tree.nodes[1:], evidence_ties=True) == state.by_score(tree.nodes[1:])


def test_tree_nlp_follows_the_broken_constraint_when_the_words_name_nothing(tiny):
    grounding = Broken({WANTED}, infeasible={"min_distance(cup, alex, distance)"})
    # every single-parameter node scores epsilon: the evidence picks objects (1 + 0.5 +
    # 0.025 under it), bowl (1.5 against the cup's 1.025), {cup, bowl} (1 against 0.5)
    for seed in range(5):
        assert _dialogue(tiny, "tree-nlp", grounding, seed) == [
            "objects", "bowl", "cup + bowl", WANTED]
        assert _dialogue(tiny, "nlp", grounding, seed) == [WANTED]
    # the paper's order is the shuffle, with or without the failed run
    paper = [_dialogue(tiny, "tree-nlp-paper", grounding, seed) for seed in range(5)]
    assert paper == [_dialogue(tiny, "tree-nlp-paper", None, seed) for seed in range(5)]
    assert len({tuple(p) for p in paper}) > 1

import math

import pytest

from parsec_tui.core.scoring import EPSILON, node_score, score_tree
from parsec_tui.core.tree import ParsecTree


@pytest.mark.parametrize("values, expected", [
    ([1.0], 1.0 + 1.0),
    ([0.5, 0.5], 1.0 + 0.25 / 2),
    ([1.0, 0.0, 1.0], 2.0 + 0.0),
    ([0.9, 0.6, 0.3], 1.8 + 0.162 / 3),
    ([0.0, 0.0], 0.0),  # ε applies to single-parameter nodes only
    ([0.0], EPSILON),
])
def test_node_score_formula(values, expected):
    assert math.isclose(node_score(values), expected)


def test_score_tree_uses_each_nodes_parameters(tiny):
    tree = ParsecTree.build(tiny)
    scores = score_tree(tree, {"cup": 1.0, "distance": 0.5})
    leaf = tree.leaf("min_distance(cup, alex, distance)")
    assert math.isclose(scores[leaf.id], 1.5 + 0.0)
    bowl = next(n for n in tree.nodes if n.params == ("bowl",))
    assert scores[bowl.id] == EPSILON
    assert scores[tree.root.id] == 0.0

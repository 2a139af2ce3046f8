"""Node relevance scoring (PARSEC Sec. III-D).

    score(node) = Σ v_i + (Π v_i) / |V|

over the node's parameters V, with v from feedback processing (III-C). A node with a
single parameter whose score is 0 gets ε instead, so that with no information the
nodes near the top of the tree come first.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

from parsec_tui.core.tree import ParsecTree

EPSILON = 0.001


def node_score(values: Sequence[float], epsilon: float = EPSILON) -> float:
    """The III-D score of a node whose parameters scored ``values``."""
    if not values:
        return 0.0
    score = sum(values) + math.prod(values) / len(values)
    if score == 0 and len(values) == 1:
        return epsilon
    return score


def score_tree(tree: ParsecTree, v: Mapping[str, float], epsilon: float = EPSILON) -> list[float]:
    """ScoreTree (Algorithm 1, line 7): the score of every node, indexed by node id.

    The root has no parameters and scores 0; it is never asked.
    """
    return [node_score([v.get(p, 0.0) for p in node.params], epsilon) for node in tree.nodes]

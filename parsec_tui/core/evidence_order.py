"""The order of equal scores: what the robot measured on the failed run (ours, not the paper's).

The paper's III-D score often ties: an explanation that names nothing the domain names
("that was bad", "missed") gives every single-parameter node ε and every other node 0,
and the paper breaks the ties by a shuffled child order (Sec. IV-B). A dialogue that has
the failed plan's evidence (``Grounding``) can break them by it instead, and only them:
the score still decides first.

A node's evidence is the mass of the failed run's verdicts on the leaves it covers (the
leaves a truthful "yes" to it would lead to): each leaf weighs P(the failed plan violates
it) (``violation_probability``), times ``INFEASIBLE_WEIGHT`` when the feasibility check
found the robot cannot do its skill with it. With a uniform prior over the leaves and
the fix violated by the failed plan, that sum is proportional to the posterior that the
fix lies under the node, so a parent with more broken, repairable leaves is asked first,
and among its children the one holding more of them.
"""

from __future__ import annotations

from collections.abc import Sequence
from itertools import combinations

from parsec_tui.core.grounding import Grounding, optional_feasible, violation_probability
from parsec_tui.core.tree import TYPE, ParsecTree

# A leaf the robot could not satisfy while doing its skill is rarely the fix (a person may
# still ask for the impossible): it keeps a small share of its weight, as in eig's model.
INFEASIBLE_WEIGHT = 0.05


def leaf_weights(tree: ParsecTree, grounding: Grounding) -> list[float]:
    """Per leaf (in ``tree.leaves`` order): P(violated), the mean of the judged leaves for
    one the evidence says nothing about, times ``INFEASIBLE_WEIGHT`` if infeasible."""
    domain = tree.domain
    raw = [violation_probability(grounding, domain, leaf.constraint) if leaf.constraint is not None else None
           for leaf in tree.leaves]
    known = [p for p in raw if p is not None]
    fallback = sum(known) / len(known) if known else 0.0
    weights = []
    for leaf, p in zip(tree.leaves, raw):
        w = fallback if p is None else p
        if leaf.constraint is not None and optional_feasible(grounding, leaf.constraint) is False:
            w *= INFEASIBLE_WEIGHT
        weights.append(w)
    return weights


def node_evidence(tree: ParsecTree, weights: Sequence[float]) -> tuple[float, ...]:
    """Per node id: the sum of ``weights`` over the leaves the node covers (``tree.covers``:
    a type among the leaf's parameter types, a set of its values, or the leaf itself)."""
    out = [0.0] * len(tree.nodes)
    combo_of = {n.param_set: n.id for n in tree.nodes if n.kind not in (TYPE, "root") and not n.is_leaf}
    type_of = {n.params[0]: n.id for n in tree.nodes if n.kind == TYPE}
    for leaf, w in zip(tree.leaves, weights):
        out[leaf.id] += w
        if leaf.constraint is None:
            continue
        for tname in set(leaf.constraint.function.params):
            if tname in type_of:
                out[type_of[tname]] += w
        values = sorted(leaf.constraint.parameters)
        for size in range(1, len(values) + 1):
            for subset in combinations(values, size):
                node = combo_of.get(frozenset(subset))
                if node is not None:
                    out[node] += w
    return tuple(out)


def evidence_order(tree: ParsecTree, grounding: Grounding) -> tuple[float, ...]:
    """``node_evidence`` for this tree and failed run, computed once and kept by the tree
    (eval asks it for every dialogue of a scenario)."""
    kept = tree.derived(("evidence_order", id(grounding)),
                        lambda: (grounding, node_evidence(tree, leaf_weights(tree, grounding))),
                        valid=lambda kept: kept[0] is grounding)  # the id of a freed grounding reused
    return kept[1]

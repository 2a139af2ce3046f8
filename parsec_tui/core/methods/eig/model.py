"""The hypothesis model: the leaves as hypotheses, and the likelihoods of the explanation
(P(E | l)) and of the failed plan (P(G | l)), with the prior over instances of a kind of fix.
The constants are chosen a priori (see the package docstring) and checked on the held-out
set in data/heldout/, never fitted to the eval corpus."""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field

import numpy as np

from parsec_tui.core.domain import Constraint, Domain
from parsec_tui.core.grounding import FAMILY_BOUND, giving_keys, optional_feasible, task_allowed, violation_probability
from parsec_tui.core.methods.eig.evidence import Evidence
from parsec_tui.core.state import DialogueState
from parsec_tui.core.tree import COMBO, ROOT, TYPE, Node, ParsecTree

THETA = 0.7  # a component of the intended constraint is mentioned
PHI = 0.03  # any other element is mentioned spuriously
EPSILON_GROUNDING = 0.05  # the failed plan's verdict on the intended constraint is wrong
EPSILON_FEASIBLE = 0.05  # the intended constraint is one the planner cannot satisfy
BOUND_AGREEMENT = 3.0
ORDER_AGREEMENT = 3.0


class Relevance:
    """Which leaves a truthful "yes" to each node is true for, as a sparse [node, leaf]
    matrix (CSR rows and CSC columns as numpy index arrays). A dense one has nodes x leaves
    cells, 95 million at 50 objects: it was the default method's wall at larger domains."""

    def __init__(self, n_nodes: int, n_leaves: int, node_of: np.ndarray, leaf_of: np.ndarray):
        self.shape = (n_nodes, n_leaves)
        order = np.lexsort((leaf_of, node_of))  # by node, then leaf
        self.row_leaves = leaf_of[order]
        self.row_start = np.zeros(n_nodes + 1, dtype=np.int64)
        np.cumsum(np.bincount(node_of, minlength=n_nodes), out=self.row_start[1:])
        order = np.lexsort((node_of, leaf_of))  # by leaf, then node
        self.col_nodes = node_of[order]
        self.col_start = np.zeros(n_leaves + 1, dtype=np.int64)
        np.cumsum(np.bincount(leaf_of, minlength=n_leaves), out=self.col_start[1:])
        self._row_of_entry = np.repeat(np.arange(n_nodes), np.diff(self.row_start))

    def leaves_of(self, node_id: int) -> np.ndarray:
        return self.row_leaves[self.row_start[node_id]:self.row_start[node_id + 1]]

    def row(self, node_id: int) -> np.ndarray:
        """[leaf] bool: the leaves a yes to this node is true for."""
        out = np.zeros(self.shape[1], dtype=bool)
        out[self.leaves_of(node_id)] = True
        return out

    def column(self, leaf: int) -> np.ndarray:
        """[node] bool: the nodes a truthful user says yes to if ``leaf`` is intended."""
        out = np.zeros(self.shape[0], dtype=bool)
        out[self.col_nodes[self.col_start[leaf]:self.col_start[leaf + 1]]] = True
        return out

    def node_sums(self, per_leaf: np.ndarray) -> np.ndarray:
        """[node] the sum of ``per_leaf`` over each node's leaves (the product with the
        dense 0/1 matrix, summed in leaf order per node)."""
        return np.bincount(self._row_of_entry, weights=per_leaf[self.row_leaves], minlength=self.shape[0])

    def dense(self) -> np.ndarray:
        out = np.zeros(self.shape, dtype=bool)
        out[self._row_of_entry, self.row_leaves] = True
        return out


@dataclass
class LeafModel:
    """Per tree: the leaves as hypotheses and which nodes a "yes" is true for."""

    tree: ParsecTree
    leaves: list[Node]
    constraints: list[Constraint]
    relevant: Relevance  # [node, leaf]: a truthful user says yes to node if l intended
    askable: list[Node]
    index: dict[int, int] = field(default_factory=dict)  # leaf node id -> hypothesis index
    single: dict[str, Node] = field(default_factory=dict)  # element -> its one-parameter node
    same_as: np.ndarray | None = None  # node id -> the first node asking the same thing
    leaf_ids: np.ndarray | None = None  # node id of each hypothesis
    classes: np.ndarray | None = None  # hypothesis -> its one-fix class representative (``with_fixes``)

    @classmethod
    def of(cls, tree: ParsecTree) -> "LeafModel":
        """The tree's model, built once per tree (the tree keeps it)."""
        return tree.derived("eig.LeafModel", lambda: cls._build(tree))

    @classmethod
    def _build(cls, tree: ParsecTree) -> "LeafModel":
        leaves = [n for n in tree.leaves if n.constraint is not None]
        constraints = [n.constraint for n in leaves]
        # A leaf's relevant nodes, found from the leaf: the nodes of its own key, the type
        # nodes of its parameter types, and the combinations that are subsets of its
        # parameter set (at most 2^k of them for k parameters), rather than testing every
        # node against every leaf.
        by_key: dict[str, list[int]] = {}
        by_type: dict[str, list[int]] = {}
        by_set: dict[frozenset, list[int]] = {}
        for node in tree.nodes:
            if node.kind == ROOT:
                continue
            if node.constraint is not None:
                by_key.setdefault(node.constraint.key, []).append(node.id)
            elif node.kind == TYPE:
                by_type.setdefault(node.params[0], []).append(node.id)
            else:
                by_set.setdefault(node.param_set, []).append(node.id)
        node_of: list[int] = []
        leaf_of: list[int] = []
        for j, c in enumerate(constraints):
            hits = list(by_key.get(c.key, ()))
            # a yes to a leaf that gives this one through a whole ("Should the robot arm stay
            # away from Alex?" when the arm is wanted away from Alex's head) is true for it too
            for key in giving_keys(tree.domain, c):
                hits.extend(by_key.get(key, ()))
            for tname in set(c.function.params):
                hits.extend(by_type.get(tname, ()))
            params = sorted(c.parameters)
            for k in range(len(params) + 1):
                for subset in itertools.combinations(params, k):
                    hits.extend(by_set.get(frozenset(subset), ()))
            node_of.extend(hits)
            leaf_of.extend([j] * len(hits))
        relevant = Relevance(len(tree.nodes), len(leaves), np.array(node_of, dtype=np.int64),
                             np.array(leaf_of, dtype=np.int64))
        askable = [n for n in tree.nodes if n.kind != ROOT]
        model = cls(tree, leaves, constraints, relevant, askable)
        model.index = {n.id: j for j, n in enumerate(leaves)}
        # nodes whose answer is the same under every leaf ask the same thing
        # ("Is the problem about an angle?" / "Is it about an angle?")
        seen: dict[bytes, int] = {}
        model.same_as = np.array([seen.setdefault(relevant.leaves_of(n.id).tobytes(), n.id)
                                  for n in tree.nodes])
        model.leaf_ids = np.array([n.id for n in leaves])
        # the node that asks about one value or type alone ("Is it about the bowl?")
        model.single = {n.params[0]: n for n in tree.nodes if n.kind in (COMBO, TYPE) and len(n.params) == 1}
        return model


def with_fixes(model: LeafModel, classes: list[int]) -> LeafModel:
    """The model with the leaves that are one fix in the scene (``core.grounding.fix_classes``:
    the index of each leaf's class representative). The members stay separate leaves with
    their own answers (a "no" to "move the bottle more slowly?" says nothing of the arm: a
    person may mean the arm and answer by the words), so the explanation still says which
    one the person named; the search proposes and accepts a class by its members' mass
    together (``Search.fix_mass``), and the prior weighs it as one (``one_fix_prior``).
    Cached per tree and classes."""
    if all(k == j for j, k in enumerate(classes)):
        return model
    key = "eig.LeafModel.fixes:" + ",".join(map(str, classes))

    def build() -> LeafModel:
        merged = LeafModel(model.tree, model.leaves, model.constraints, model.relevant, model.askable,
                           index=model.index, single=model.single, same_as=model.same_as,
                           leaf_ids=model.leaf_ids)
        merged.classes = np.array(classes, dtype=np.int64)
        return merged

    return model.tree.derived(key, build)


def one_fix_prior(model: LeafModel, prior: np.ndarray) -> np.ndarray:
    """The prior with each one-fix class (``with_fixes``) weighing as one hypothesis, not as
    the sum of its members: its members share the prior of the likeliest of them, in
    proportion to their own (so the class's mass is that prior times the members' mixture
    of likelihoods: the person means one fix and says it as one member or another)."""
    classes = model.classes
    if classes is None:
        return prior
    out = prior.copy()
    for k in np.unique(classes):
        members = np.flatnonzero(classes == k)
        if len(members) > 1:
            out[members] += prior[members].max() - np.logaddexp.reduce(prior[members])
    return out


def _ratio(v: float) -> float:
    v = min(max(v, 0.0), 1.0)
    return (THETA * v + (1 - THETA) * (1 - v)) / (PHI * v + (1 - PHI) * (1 - v))



def sensible_instance_prior(model: LeafModel, ground: np.ndarray) -> np.ndarray:
    """log P(l | G), up to a constant, when the person picks a kind of fix, then a
    *sensible* instance of it. (A modelling choice, not a derivation: the kind's weight
    is set by its best instance, not by all of them.)

    Uniform over constraint variants (the user first means a kind of constraint, as the
    tree groups them, so a variant with 90 argument pairs does not outweigh one with 10),
    then over the variant's instances as weighted by ``ground`` = log P(G | l), the
    failed-plan evidence (uniform without it). That evidence (violated, feasible) says
    which argument choices of a variant make sense in this scene; it should pick among
    them, not shrink the variant: "keep the cup over the X" has 40 argument choices of
    which the robot can do a handful, and those few inherit the variant's whole prior
    share instead of 7/40 of it. A variant keeps its share in proportion to how plausible its best instance is
    (exp of its best evidence relative to the best anywhere), so a kind of fix with no
    sensible instance still loses.
    """
    out = np.empty(len(model.constraints))
    groups: dict[str, list[int]] = {}
    for j, c in enumerate(model.constraints):
        groups.setdefault(c.function.variant, []).append(j)
    best = float(ground.max()) if len(ground) else 0.0
    parts = _argument_log_weights(model)
    for idx in groups.values():
        g = ground[idx]
        w = g + parts[idx]
        out[idx] = -math.log(len(groups)) + w - np.logaddexp.reduce(w) + (g.max() - best)
    return out


def _argument_log_weights(model: LeafModel) -> np.ndarray:
    """An argument is first a whole (Alex, the robot arm), then that whole itself or one
    of its parts (``part_of`` in the domain): half for the whole, the other half shared
    by its parts. So a part is meant less often than its whole unless it is named, and
    a whole with parts weighs as much in all as a value without any."""
    domain = model.tree.domain
    parts_of: dict[str, int] = {}
    for value in domain.values.values():
        if getattr(value, "part_of", None):
            parts_of[value.part_of] = parts_of.get(value.part_of, 0) + 1

    def weight(name: str) -> float:
        value = domain.values.get(name)
        whole = getattr(value, "part_of", None)
        if whole:
            return -math.log(2 * parts_of[whole])
        return -math.log(2) if name in parts_of else 0.0

    return np.array([sum(weight(a) for a in c.args) for c in model.constraints])


@dataclass
class _LikelihoodIndex:
    """What ``leaf_log_likelihood`` reads of each leaf, as arrays (built once per tree):
    its function variant, its discrete (argument, type) pairs in argument order, and for an
    asymmetric relation of two same-typed arguments, the figure and the ground."""

    variant: np.ndarray  # [leaf] index into domain.functions
    slots: np.ndarray  # [leaf, k] index into pairs (len(pairs) = no argument: adds 0)
    pairs: list[tuple[str, str]]
    ordered: np.ndarray  # leaves whose argument order the sentence may tell
    figure: np.ndarray  # [ordered] index into values_in_order
    ground: np.ndarray
    values_in_order: list[str]

    @classmethod
    def of(cls, model: "LeafModel", domain: Domain) -> "_LikelihoodIndex":
        return model.tree.derived("eig.LikelihoodIndex", lambda: cls._build(model, domain))

    @classmethod
    def _build(cls, model: "LeafModel", domain: Domain) -> "_LikelihoodIndex":
        fn_index = {fn.variant: i for i, fn in enumerate(domain.functions)}
        pair_index: dict[tuple[str, str], int] = {}
        value_index: dict[str, int] = {}
        variants, rows, ordered, figure, ground = [], [], [], [], []
        for j, c in enumerate(model.constraints):
            fn = c.function
            variants.append(fn_index[fn.variant])
            discrete = [(a, t) for a, t in zip(c.args, fn.params) if not domain.types[t].lifted]
            rows.append([pair_index.setdefault(pair, len(pair_index)) for pair in discrete])
            if len(discrete) == 2 and not fn.symmetric and discrete[0][1] == discrete[1][1]:
                ordered.append(j)
                figure.append(value_index.setdefault(discrete[0][0], len(value_index)))
                ground.append(value_index.setdefault(discrete[1][0], len(value_index)))
        width = max((len(r) for r in rows), default=0)
        slots = np.full((len(rows), width), len(pair_index), dtype=np.int64)
        for j, r in enumerate(rows):
            slots[j, :len(r)] = r
        return cls(np.array(variants, dtype=np.int64), slots, list(pair_index), np.array(ordered, dtype=np.int64),
                   np.array(figure, dtype=np.int64), np.array(ground, dtype=np.int64), list(value_index))


# log of _order_factor for each score -2..2 (index score + 2)
_ORDER_LOG = np.array([math.log(ORDER_AGREEMENT ** (score / 2)) for score in range(-2, 3)])


def _during_action(fn) -> bool:
    """Does the domain hold ``fn`` during the skill's action ("Should {0} be above {1}
    during {action}?")?"""
    return "{action}" in fn.question or "{action}" in fn.render_template


def leaf_log_likelihood(model: LeafModel, domain: Domain, ev: Evidence) -> np.ndarray:
    """log P(E | l) for every leaf, up to a constant.

    Per leaf: log r(v) of its predicate (its function's own words, its lifted type's words,
    a quantity of that type), plus log r(v) of each discrete argument, plus the agreement
    of a quantity's bound with the predicate's, plus the figure/ground order. Computed per
    function variant and per (argument, type) pair, then gathered for every leaf, adding
    the terms in that order (the same floating-point sums as one leaf at a time)."""
    index = _LikelihoodIndex.of(model, domain)
    # a distance said from the place of the action ("30cm from where you let go") is a
    # mention of the relations held during the action (their question or render says
    # {action}), not of its type's predicates between two things
    quantity_types = {q.lifted_type for n, q in enumerate(ev.quantities) if n not in ev.at_action}
    at_action = bool(ev.at_action)
    base, positions_of_relation, bound_terms = [], [], []
    for i, fn in enumerate(domain.functions):
        v_fn, fn_pos = ev.function_scores[i]
        lifted = [t for t in fn.params if domain.types[t].lifted]
        v_pred = max([v_fn] + [ev.values.get(t, 0.0) for t in lifted]
                     + [1.0 for t in lifted if t in quantity_types]
                     + [1.0 for _ in range(1) if at_action and _during_action(fn)])
        # a negated relation ("don't carry it over the laptop") is what must not happen:
        # the person would name it that way if it were not the fix (φ) rather than if it
        # were (θ), the mention ratio turned round
        # (as faintly as the word that said it: with probability w it was a mention)
        w = ev.negated_weight.get(i, 1.0)
        base.append(math.log(_ratio(v_pred)) + (math.log(w * PHI / THETA + (1.0 - w)) if i in ev.negated else 0.0))
        positions_of_relation.append(fn_pos)
        # the bound the sentence put on a quantity agrees with the predicate's bound? (not
        # for a quantity that tells what the failed run did: "you came within 10 cm of me")
        family_bound = FAMILY_BOUND.get(fn.name)
        bound_terms.append([(math.log(BOUND_AGREEMENT if q.bound == family_bound else 1 / BOUND_AGREEMENT)
                             if q.lifted_type in lifted and q.bound and family_bound and n not in ev.described
                             else None)
                            for n, q in enumerate(ev.quantities)])
    out = np.array(base)[index.variant]
    if ev.grounds:
        out = out + _ground_terms(model, domain, ev, index, quantity_types)
    arg_logs = np.array([math.log(_ratio(max(ev.values.get(arg, 0.0), 0.5 * ev.values.get(tname, 0.0))))
                         for arg, tname in index.pairs] + [0.0])
    for k in range(index.slots.shape[1]):
        out = out + arg_logs[index.slots[:, k]]
    for n in range(len(ev.quantities)):
        term = np.array([terms[n] if terms[n] is not None else 0.0 for terms in bound_terms])
        if any(terms[n] is not None for terms in bound_terms):
            out = out + term[index.variant]
    # figure before the relation word, ground after it
    if len(index.ordered):
        relation = np.array([np.nan if p is None else p for p in positions_of_relation])[index.variant[index.ordered]]
        where = np.array([ev.positions.get(v, np.nan) for v in index.values_in_order] or [np.nan], dtype=float)
        fig, gro = where[index.figure], where[index.ground]
        score = (np.where(np.isnan(fig), 0, np.where(fig < relation, 1, -1))
                 + np.where(np.isnan(gro), 0, np.where(gro > relation, 1, -1)))
        told = ~np.isnan(relation)
        ordered = index.ordered[told]
        out[ordered] = out[ordered] + _ORDER_LOG[score[told] + 2]
    return out


def _ground_terms(model: LeafModel, domain: Domain, ev: Evidence, index: "_LikelihoodIndex",
                  quantity_types: set[str]) -> np.ndarray:
    """Per leaf, what its predicate's mention loses when the word that named it was said
    with a ground the leaf does not relate (``Evidence.grounds``: "drop the bowl beside the
    plate" names no closeness of the bowl to the vase): that word is no mention of the
    leaf's predicate, and the predicate keeps the mentions said without a ground or with
    one of its own things (a part or whole of one counts). A quantity is a measure, said
    with no ground. 0 where nothing changes."""
    out = np.zeros(len(index.variant))
    masks = index.__dict__.setdefault("_ground_masks", {})
    for i, fn in enumerate(domain.functions):
        v_fn, fn_pos = ev.function_scores[i]
        lifted = [t for t in fn.params if domain.types[t].lifted]
        said = [(v, at) for at, v in ev.function_hits[i]] if i < len(ev.function_hits) else []
        sources = (said or [(v_fn, fn_pos)]) + [(ev.values.get(t, 0.0), ev.positions.get(t)) for t in lifted]
        sources += [(1.0, None) for t in lifted if t in quantity_types]
        v_pred = max(v for v, _ in sources)
        bound = [(v, ev.grounds[p]) for v, p in sources if p in ev.grounds and v > 0]
        if not bound:
            continue
        free = max([v for v, p in sources if p not in ev.grounds] or [0.0])
        if free >= v_pred:
            continue
        v_leaf = np.full(len(index.variant), free)
        for v, ground in bound:
            key = (i, ground)
            if key not in masks:
                related = domain.related_things(set(ground))
                masks[key] = np.array([index.variant[j] == i and bool(set(c.args) & related)
                                       for j, c in enumerate(model.constraints)])
            v_leaf = np.where(masks[key], np.maximum(v_leaf, v), v_leaf)
        of_fn = index.variant == i
        loss = np.log([_ratio(v) for v in v_leaf[of_fn]]) - math.log(_ratio(v_pred))
        out[of_fn] = loss
    return out


def _order_factor(figure: int | None, ground: int | None, relation: int) -> float:
    score = 0
    if figure is not None:
        score += 1 if figure < relation else -1
    if ground is not None:
        score += 1 if ground > relation else -1
    return ORDER_AGREEMENT ** (score / 2)


# Plausible limits a person might ask for, a priori (log-uniform between the two): a
# leaf whose value is still unknown is violated by the failed plan with the probability


def violation_log_likelihood(verdicts: list[float | None],
                              allowed: list[tuple[float, float] | None] | None = None) -> np.ndarray:
    """log P(G_l | l is the fix) / P(G_l | another leaf is), per leaf, from P(the failed plan
    violates l) (None: no evidence, 0): the fix is violated up to ε, relative to how often
    the plan violates a leaf at all (q). ``allowed`` (``core.grounding.task_allowed``, per
    leaf or None): the fix's unknown limit is also one the task's own start and goal keep, up
    to the same ε (a limit they break weighs ε): (P(broken and allowed), P(kept and allowed))
    stand in for (p, 1 - p) for the fix; another leaf's limit says nothing of the task."""
    out = np.zeros(len(verdicts))
    judged = [p for p in verdicts if p is not None]
    if not judged:
        return out
    q = min(max(sum(judged) / len(judged), 1e-3), 1 - 1e-3)
    for j, p in enumerate(verdicts):
        if p is None:
            continue
        broken, kept = p, 1 - p
        both = allowed[j] if allowed is not None else None
        if both is not None:  # a limit the task's ends break weighs ε
            broken = both[0] + EPSILON_GROUNDING * max(p - both[0], 0.0)
            kept = both[1] + EPSILON_GROUNDING * max(1 - p - both[1], 0.0)
        fix = (1 - EPSILON_GROUNDING) * broken + EPSILON_GROUNDING * kept  # P(G_l | l is the fix)
        other = q * p + (1 - q) * (1 - p)  # P(G_l | some other leaf is)
        out[j] = math.log(fix / other)
    return out


def grounding_log_likelihood(model: LeafModel, state: DialogueState, ev: Evidence,
                             values_for) -> tuple[np.ndarray, dict[str, float | None]]:
    """log P(G | l): if l is the fix, the failed plan violates it (up to ε); evidence on
    the other leaves is the same whichever is intended, so only l's own verdict counts,
    relative to how often the plan violates a leaf at all (q)."""
    out = np.zeros(len(model.constraints))
    verdicts: dict[str, float | None] = {}
    if state.grounding is None:
        return out, verdicts
    valued = [values_for(c)[0] for c in model.constraints]  # with the sentence's values, once per leaf
    for c, v in zip(model.constraints, valued):
        verdicts[c.key] = violation_probability(state.grounding, state.domain, v)
    if not any(p is not None for p in verdicts.values()):
        return out, verdicts
    out = violation_log_likelihood([verdicts[c.key] for c in model.constraints],
                                   [task_allowed(state.grounding, state.domain, v) for v in valued])
    # Re-planned with each candidate (PlanGrounding.feasible): the fix is one the robot can
    # satisfy while doing its skill, up to ε (a person may ask for the impossible; the
    # planner then says so). Same form as above, with r = the share of feasible leaves.
    feasible = {c.key: optional_feasible(state.grounding, v) for c, v in zip(model.constraints, valued)}
    screened = [f for f in feasible.values() if f is not None]
    if screened:
        r = min(max(sum(screened) / len(screened), 1e-3), 1 - 1e-3)
        for j, c in enumerate(model.constraints):
            f = feasible[c.key]
            if f is not None:
                out[j] += math.log((1 - EPSILON_FEASIBLE) / r) if f else math.log(EPSILON_FEASIBLE / (1 - r))
    return out, verdicts


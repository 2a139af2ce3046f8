"""Query methods beyond the paper (issue 7): a posterior over leaves, questions by
expected information gain, values read from the sentence, several constraints at once.

Registered methods
------------------
* ``eig``        posterior over leaves + expected-information-gain questions + proposal
                 stop rule; values from the sentence are confirmed inside the leaf question;
                 failure-grounded when a Grounding is given; corrections and "not sure".
* ``eig-robust`` ``eig`` that accepts a proposal only at posterior ≥ 0.97 (noisy users).
* ``eig-multi``  ``eig``, then each further clause of the explanation ("... and stay away
                 from my head") is searched for its own constraint, with a "nothing more"
                 hypothesis that ends the search after one "no".

The model (documented here because the numbers depend on it)
------------------------------------------------------------
Hypotheses are the leaves l (fully parameterised constraints). The posterior is

    P(l | E, G, A) ∝ P(E | l) · P(G | l) · Π_t P(a_t | q_t, l)

* Explanation E (semantic likelihood). A leaf's *components* are its predicate (the
  function, merged with its lifted type: "upright"/"tilt" both speak for the predicate)
  and each discrete argument. Each component of the intended constraint is mentioned
  with probability θ; any other element is mentioned spuriously with probability φ.
  The feedback scorer's v ∈ [0, 1] is read as the probability that the explanation
  mentions the element, so a component contributes the ratio
        r(v) = (θ·v + (1-θ)(1-v)) / (φ·v + (1-φ)(1-v)),
  which rewards mentioned components (r(1) = θ/φ) and mildly penalises unmentioned ones
  (r(0) = (1-θ)/(1-φ) < 1: an Occam factor against many-parameter leaves). Pronouns
  are weaker mentions than nouns (v halved), a possessive before a matched noun
  ("my coffee") is a modifier (v quartered). A quantity in the sentence is a mention
  of its lifted type, and its bound ("at least" vs "within") agrees or disagrees with
  the predicate's bound (min_distance is a minimum, max_* and upright a maximum). For
  two same-typed arguments of an asymmetric relation, English puts the figure before
  the relation word and the ground after it ("the cup over the bowl"), which orders them.
* Grounding G (failure evidence). If l is the fix, the failed plan violates it, up to a
  grounding error ε. Evidence about the other leaves does not depend on which one is
  intended, so only l's own predicate matters: a violated leaf gets (1-ε)/q, a satisfied
  one ε/(1-q), where q is the fraction of evaluated leaves the failed plan violates.
  Likewise the feasibility screen (``planning.screen``: each candidate re-planned
  alone): a leaf the robot cannot satisfy while doing its skill gets ε_f/(1-r), one it
  can (1-ε_f)/r. This evidence chooses among the instances of each kind of fix rather
  than shrinking the kind (``sensible_instance_prior``).
* Answers A. The user answers truthfully with probability 1-η (yes iff the node is part
  of l, as the simulated user and Algorithm 2 define relevance); "not sure" has the same
  likelihood under every leaf, so it changes nothing; a correction is a "no" to the node
  plus a new explanation weighed like E.

Question choice: the node (type, combination or leaf) with the largest expected
information gain H(P(yes)) - H(η) over the posterior. Stop rule: when the top leaf has
posterior ≥ PROPOSE, ask it (the proposal is a leaf question and counts as a yes/no
question); a "yes" that lifts it to ≥ ACCEPT ends the dialogue. Because no answer prunes
anything, a noisy "no" can be undone: a contradicted branch regains mass and is re-asked
(each node at most MAX_ASKS times).
"""

from __future__ import annotations

import json
import math
import os
import re
from collections.abc import Generator, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from parsec_tui.core.domain import Constraint, Domain, format_quantity
from parsec_tui.core.engine import VALUE, YES_NO, Answer, DialogueState, Question
from parsec_tui.core.feedback import ElementScores, normalise
from parsec_tui.core.methods import QueryMethod, register_method
from parsec_tui.core.answers import correction_text, rejected_text
from parsec_tui.core.quantities import Quantity, find_quantities
from parsec_tui.core.tree import COMBO, LEAF, ROOT, TYPE, Node, ParsecTree

# Model constants (chosen a priori and checked on the held-out set in data/heldout/,
# never fitted to the eval corpus).
THETA = 0.7  # a component of the intended constraint is mentioned
PHI = 0.03  # any other element is mentioned spuriously
ETA_CAREFUL, ETA_CARELESS = 0.02, 0.15  # how often a user's yes/no is wrong
USER_PRIOR = np.array([0.95, 0.05])  # P(careful), P(careless) before any answer
USER_PRIOR_ROBUST = np.array([0.8, 0.2])  # eig-robust expects more careless answers
EPSILON_GROUNDING = 0.05  # the failed plan's verdict on the intended constraint is wrong
EPSILON_FEASIBLE = 0.05  # the intended constraint is one the planner cannot satisfy
PROPOSE = 0.5  # propose the top leaf once it is this likely
ACCEPT = 0.85  # a "yes" to a proposal ends the dialogue once the leaf is this likely
ACCEPT_ROBUST = 0.97  # eig-robust: for users whose answers may be wrong
MAX_ASKS = 4  # re-asking a node lets a contradicted (noisy) answer be corrected
MAX_QUESTIONS = 80
MIN_GAIN = 0.02  # bits: a question expected to tell less is not worth a person's time
CLAUSE_BUDGET = 2  # questions at most for each further clause of eig-multi
PRONOUN_WEIGHT, MODIFIER_WEIGHT = 0.8, 0.3
BOUND_AGREEMENT = 3.0
ORDER_AGREEMENT = 3.0

# Closed-class English words (grammar, not tuned vocabulary).
PRONOUNS = {"i", "me", "my", "mine", "myself", "you", "your", "yours", "yourself", "he", "him",
            "his", "she", "her", "hers", "it", "its", "itself", "we", "us", "our", "they",
            "them", "their", "someone", "somebody"}
POSSESSIVES = {"my", "your", "his", "her", "its", "our", "their"}

# Which way each predicate family bounds its lifted value (the planner's predicates).
FAMILY_BOUND = {"min_distance": "min", "max_distance": "max", "max_speed": "max", "upright": "max"}


# --------------------------------------------------------------------------- tree model


@dataclass
class LeafModel:
    """Per tree: the leaves as hypotheses and which nodes a "yes" is true for."""

    tree: ParsecTree
    leaves: list[Node]
    constraints: list[Constraint]
    relevant: np.ndarray  # [node, leaf] bool: a truthful user says yes to node if l intended
    askable: list[Node]
    index: dict[int, int] = field(default_factory=dict)  # leaf node id -> hypothesis index
    single: dict[str, Node] = field(default_factory=dict)  # element -> its one-parameter node
    relevant_float: np.ndarray | None = None
    same_as: np.ndarray | None = None  # node id -> the first node asking the same thing
    leaf_ids: np.ndarray | None = None  # node id of each hypothesis

    @classmethod
    def of(cls, tree: ParsecTree) -> "LeafModel":
        cached = _MODELS.get(id(tree))
        if cached is not None and cached.tree is tree:
            return cached
        leaves = [n for n in tree.leaves if n.constraint is not None]
        constraints = [n.constraint for n in leaves]
        relevant = np.zeros((len(tree.nodes), len(leaves)), dtype=bool)
        leaf_types = [set(c.function.params) for c in constraints]
        leaf_params = [c.parameters for c in constraints]
        for node in tree.nodes:
            if node.kind == ROOT:
                continue
            for j, c in enumerate(constraints):
                if node.constraint is not None:
                    relevant[node.id, j] = node.constraint.key == c.key
                elif node.kind == TYPE:
                    relevant[node.id, j] = node.params[0] in leaf_types[j]
                else:
                    relevant[node.id, j] = node.param_set <= leaf_params[j]
        askable = [n for n in tree.nodes if n.kind != ROOT]
        model = cls(tree, leaves, constraints, relevant, askable)
        model.index = {n.id: j for j, n in enumerate(leaves)}
        model.relevant_float = relevant.astype(float)
        # nodes whose answer is the same under every leaf ask the same thing
        # ("Is the problem about an angle?" / "Is it about an angle?")
        seen: dict[bytes, int] = {}
        model.same_as = np.array([seen.setdefault(np.packbits(relevant[n.id]).tobytes(), n.id)
                                  for n in tree.nodes])
        model.leaf_ids = np.array([n.id for n in leaves])
        # the node that asks about one value or type alone ("Is it about the bowl?")
        model.single = {n.params[0]: n for n in tree.nodes if n.kind in (COMBO, TYPE) and len(n.params) == 1}
        _MODELS[id(tree)] = model
        return model


_MODELS: dict[int, LeafModel] = {}


# --------------------------------------------------------------------------- evidence


def _ratio(v: float) -> float:
    v = min(max(v, 0.0), 1.0)
    return (THETA * v + (1 - THETA) * (1 - v)) / (PHI * v + (1 - PHI) * (1 - v))


@dataclass
class Evidence:
    """What one text says about the domain: element mentions, predicate mentions, quantities."""

    text: str
    values: dict[str, float]  # element -> mention probability (after pronoun discounts)
    positions: dict[str, int]  # element -> token index of its evidence word
    function_scores: list[tuple[float, int | None]]  # per domain function variant
    quantities: list[Quantity]
    unknown: tuple[str, ...] = ()


def _function_scores(state: DialogueState, tokens: Sequence[str]) -> list[tuple[float, int | None]]:
    """v for each function variant from its own exact/similar words (the domain's
    ``functions[].exact/similar``, meant for methods beyond the paper)."""
    scorer = state.scorer
    out = []
    for fn in state.domain.functions:
        best, where = 0.0, None
        for i, word in enumerate(tokens):
            v = _function_word_score(scorer, fn, word)
            if v > best:
                best, where = v, i
        out.append((best, where))
    return out


_FN_CACHE: dict[tuple[int, str, str], float] = {}


def _function_word_score(scorer, fn, word: str) -> float:
    key = (id(scorer), fn.variant, word)
    cached = _FN_CACHE.get(key)
    if cached is not None:
        return cached
    if scorer is None:
        forms = {word, word[:-1]} if word.endswith("s") else {word}
        v = 1.0 if forms & fn.exact else 0.0
    else:
        forms = scorer._lemmas(word)
        if forms & fn.exact:
            v = 1.0
        elif scorer.measure == "exact" or not fn.similar:
            v = 0.0
        else:
            targets = _fn_targets(scorer, fn)
            v = 0.0
            for form in forms:
                for s in scorer._word_synsets(form):
                    for t in targets:
                        v = max(v, scorer.synset_similarity(s, t))
            v = _mention(scorer, v if v >= scorer.threshold else 0.0)
    _FN_CACHE[key] = v
    return v


_FN_TARGETS: dict[tuple[int, str], list] = {}


def _fn_targets(scorer, fn) -> list:
    key = (id(scorer), fn.variant)
    if key not in _FN_TARGETS:
        _FN_TARGETS[key] = scorer._target_synsets(fn)
    return _FN_TARGETS[key]


def evidence_from(state: DialogueState, text: str, scores: ElementScores | None = None,
                  learned: dict[str, dict[str, float]] | None = None) -> Evidence:
    if scores is None:
        if state.scorer is None:
            scores = ElementScores(text, {})
        else:
            scores = state.scorer.score(text)
    # Every word, stop words included: relation words ("over", "above", "under") are on
    # the standard stop list, but they name the predicate.
    tokens = normalise(text)
    quantities = find_quantities(text)
    # words that are part of a quantity ("a foot", "two hands") name a size, not a thing
    outside = text
    for q in quantities:
        outside = outside[:q.span[0]] + " " * (q.span[1] - q.span[0]) + outside[q.span[1]:]
    outside_words = set(normalise(outside))
    values: dict[str, float] = {}
    positions: dict[str, int] = {}
    for element, v in _explained_away(state.domain, scores, state.scorer).items():
        v = _mention(state.scorer, v)
        word = scores.evidence.get(element)
        index = tokens.index(word) if word in tokens else None
        if word is not None and word not in outside_words and element in state.domain.values \
                and not state.domain.types[state.domain.values[element].type].lifted:
            v = 0.0
        if word in PRONOUNS:
            following = tokens[index + 1] if index is not None and index + 1 < len(tokens) else None
            matched_next = following is not None and any(
                w == following for e, w in scores.evidence.items() if e != element)
            v *= MODIFIER_WEIGHT if (word in POSSESSIVES and matched_next) else PRONOUN_WEIGHT
        values[element] = v
        if index is not None:
            positions[element] = index
    # Words this user taught in earlier sessions.
    for word in scores.unknown:
        for element, weight in (learned or {}).get(word, {}).items():
            if weight > values.get(element, 0.0):
                values[element] = weight
                if word in tokens:
                    positions[element] = tokens.index(word)
    return Evidence(text, values, positions, _function_scores(state, tokens),
                    quantities, tuple(scores.unknown))


def _mention(scorer, v: float) -> float:
    """A WordNet similarity as a mention probability: 1 for an exact word, falling to 0
    at the scorer's threshold (below which it already counts nothing), so that a
    similarity just above it ("safe" ~ bowl 0.82) is a faint mention, not a strong one."""
    if v >= 1.0 or scorer is None or v <= 0.0:
        return v
    t = getattr(scorer, "threshold", 0.0)
    return max(0.0, (v - t) / (1.0 - t)) if t < 1.0 else v


def _explained_away(domain: Domain, scores: ElementScores, scorer=None) -> dict[str, float]:
    """One word names one thing: when a word matches a value exactly, its WordNet
    similarity to sibling values ("cup" ~ bowl 0.93) is no mention of them."""
    by_word: dict[str, list[str]] = {}
    for element, word in scores.evidence.items():
        if element in domain.values and not domain.types[domain.values[element].type].lifted:
            by_word.setdefault(word, []).append(element)
    values = dict(scores.values)
    if scorer is not None:
        # A word that exactly names several values ("arm": the robot arm, Alex's arms)
        # goes to the one the rest of the sentence also names ("robot arm").
        support: dict[str, int] = {}
        exact_by_token = []
        for token in scores.tokens:
            forms = scorer._lemmas(token)
            hits = [name for name, value in domain.values.items()
                    if not domain.types[value.type].lifted and forms & value.exact]
            exact_by_token.append(hits)
            for name in hits:
                support[name] = support.get(name, 0) + 1
        for hits in exact_by_token:
            if len(hits) > 1:
                most = max(support[h] for h in hits)
                for h in hits:
                    if support[h] < most and values.get(h, 0.0) >= 1.0:
                        values[h] = support[h] / most
    for word, elements in by_word.items():
        best = max(values[e] for e in elements)
        for e in elements:
            if values[e] < best:
                values[e] *= 1.0 - best
    return values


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


def leaf_log_likelihood(model: LeafModel, domain: Domain, ev: Evidence) -> np.ndarray:
    """log P(E | l) for every leaf, up to a constant."""
    fn_index = {fn.variant: i for i, fn in enumerate(domain.functions)}
    quantity_types = {q.lifted_type for q in ev.quantities}
    out = np.zeros(len(model.constraints))
    for j, c in enumerate(model.constraints):
        fn = c.function
        v_fn, fn_pos = ev.function_scores[fn_index[fn.variant]]
        lifted = [t for t in fn.params if domain.types[t].lifted]
        v_pred = max([v_fn] + [ev.values.get(t, 0.0) for t in lifted]
                     + [1.0 for t in lifted if t in quantity_types])
        log = math.log(_ratio(v_pred))
        discrete = [(a, t) for a, t in zip(c.args, fn.params) if not domain.types[t].lifted]
        for arg, tname in discrete:
            v_arg = max(ev.values.get(arg, 0.0), 0.5 * ev.values.get(tname, 0.0))
            log += math.log(_ratio(v_arg))
        # the bound the sentence put on a quantity agrees with the predicate's bound?
        family_bound = FAMILY_BOUND.get(fn.name)
        for q in ev.quantities:
            if q.lifted_type in lifted and q.bound and family_bound:
                log += math.log(BOUND_AGREEMENT if q.bound == family_bound else 1 / BOUND_AGREEMENT)
        # figure before the relation word, ground after it
        if (len(discrete) == 2 and not fn.symmetric and discrete[0][1] == discrete[1][1]
                and fn_pos is not None):
            log += math.log(_order_factor(ev.positions.get(discrete[0][0]),
                                          ev.positions.get(discrete[1][0]), fn_pos))
        out[j] = log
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
# that such a limit would be broken by what the plan measured.
THRESHOLD_RANGE = {"distance": (0.05, 1.0), "angle": (5.0, 60.0), "speed": (0.02, 0.5)}


def violation_probability(grounding, domain, constraint: Constraint) -> float | None:
    """P(the failed plan violates ``constraint``), marginalising an unknown limit."""
    movable = getattr(grounding, "movable", None)  # optional: can the motion change it at all?
    if callable(movable):
        try:
            if movable(constraint) is False:
                return 0.0  # fixed by the scene: adding it cannot be the repair
        except Exception:
            pass
    try:
        verdict = grounding.violated(constraint)
    except Exception:  # a planner fault must not end the dialogue; it is no evidence
        return None
    if verdict is not None:
        return 1.0 if verdict else 0.0
    lifted = constraint.lifted_types(domain)
    bound = FAMILY_BOUND.get(constraint.function.name)
    if len(lifted) != 1 or bound is None or lifted[0] not in THRESHOLD_RANGE:
        return None
    try:
        measured = grounding.measured(constraint)
    except Exception:
        return None
    if measured is None or not math.isfinite(measured):
        return None
    low, high = THRESHOLD_RANGE[lifted[0]]
    where = (math.log(max(measured, 1e-9)) - math.log(low)) / (math.log(high) - math.log(low))
    below = min(max(where, 0.0), 1.0)  # P(limit < measured)
    return 1.0 - below if bound == "min" else below


def _feasible(grounding, constraint: Constraint) -> bool | None:
    """Optional ``grounding.feasible(c)``: could the robot still do its skill with c?"""
    feasible = getattr(grounding, "feasible", None)
    if not callable(feasible):
        return None
    try:
        return feasible(constraint)
    except Exception:  # no evidence, not an error
        return None


def grounding_log_likelihood(model: LeafModel, state: DialogueState, ev: Evidence,
                             value_for) -> tuple[np.ndarray, dict[str, float | None]]:
    """log P(G | l): if l is the fix, the failed plan violates it (up to ε); evidence on
    the other leaves is the same whichever is intended, so only l's own verdict counts,
    relative to how often the plan violates a leaf at all (q)."""
    out = np.zeros(len(model.constraints))
    verdicts: dict[str, float | None] = {}
    if state.grounding is None:
        return out, verdicts
    valued = [value_for(c) for c in model.constraints]  # with the sentence's values, once per leaf
    for c, v in zip(model.constraints, valued):
        verdicts[c.key] = violation_probability(state.grounding, state.domain, v)
    judged = [v for v in verdicts.values() if v is not None]
    if not judged:
        return out, verdicts
    q = min(max(sum(judged) / len(judged), 1e-3), 1 - 1e-3)
    for j, c in enumerate(model.constraints):
        p = verdicts[c.key]
        if p is None:
            continue
        fix = (1 - EPSILON_GROUNDING) * p + EPSILON_GROUNDING * (1 - p)  # P(G_l | l is the fix)
        other = q * p + (1 - q) * (1 - p)  # P(G_l | some other leaf is)
        out[j] = math.log(fix / other)
    # Re-planned with each candidate (PlanGrounding.feasible): the fix is one the robot can
    # satisfy while doing its skill, up to ε (a person may ask for the impossible; the
    # planner then says so). Same form as above, with r = the share of feasible leaves.
    feasible = {c.key: _feasible(state.grounding, v) for c, v in zip(model.constraints, valued)}
    screened = [f for f in feasible.values() if f is not None]
    if screened:
        r = min(max(sum(screened) / len(screened), 1e-3), 1 - 1e-3)
        for j, c in enumerate(model.constraints):
            f = feasible[c.key]
            if f is not None:
                out[j] += math.log((1 - EPSILON_FEASIBLE) / r) if f else math.log(EPSILON_FEASIBLE / (1 - r))
    return out, verdicts


# --------------------------------------------------------------------------- values


def _measured(state: DialogueState, constraint: Constraint) -> float | None:
    if state.grounding is None:
        return None
    try:
        return state.grounding.measured(constraint)
    except Exception:
        return None


def value_from_sentence(state: DialogueState, ev: Evidence, constraint: Constraint
                        ) -> tuple[Constraint, dict[str, Quantity]]:
    """Fill the constraint's lifted values from quantities in the explanation.

    With several quantities of one type, the one nearest (in the text) to the words that
    named the constraint's arguments wins; a relative one ("a bit farther") is resolved
    against what the failed plan measured, and stays unread without a measurement.
    """
    used: dict[str, Quantity] = {}
    for lifted_type in constraint.lifted_types(state.domain):
        if constraint.value(lifted_type) is not None:
            continue
        candidates = [q for q in ev.quantities if q.lifted_type == lifted_type]
        if not candidates:
            continue
        anchors = [_char_position(ev.text, state, arg) for arg in constraint.args]
        anchors = [a for a in anchors if a is not None]

        def distance_to_args(q: Quantity) -> float:
            if not anchors:
                return 0.0
            return min(abs(q.span[0] - a) for a in anchors)

        absolute = [q for q in candidates if q.relative is None]
        chosen = min(absolute or candidates, key=distance_to_args)
        value = chosen.resolve(_measured(state, constraint))
        if value is None or value <= 0:
            continue
        constraint = constraint.with_value(lifted_type, value)
        used[lifted_type] = chosen
    return constraint, used


def _char_position(text: str, state: DialogueState, arg: str) -> int | None:
    element = state.domain.values.get(arg)
    if element is None:
        return None
    lowered = text.lower()
    found = [m.start() for w in element.exact for m in re.finditer(r"\b" + re.escape(w) + r"\b", lowered)]
    return min(found) if found else None


def leaf_question(state: DialogueState, node: Node, constraint: Constraint,
                  used: dict[str, Quantity]) -> Question:
    """The proposal: the leaf question, with the value read from the sentence inside it,
    and the consequence on the re-planned motion when the planner can preview it."""
    domain = state.domain
    if used:
        text = f"Should I {constraint.render(domain)}?"
        for lifted_type, q in used.items():
            if q.approximate:
                text = text[:-1] + f" (about {q.text}, roughly {format_quantity(domain.types[lifted_type].unit or '', constraint.value(lifted_type))})?"
    else:
        text = node.question(domain)
    preview = None
    if state.grounding is not None and constraint.is_resolved(domain):
        try:
            preview = state.grounding.preview(constraint)
        except Exception:
            preview = None
    if preview:
        text = f"If I {constraint.render(domain)}: {preview.strip()} Shall I?"
    lifted = next(iter(used), None)
    return Question(YES_NO, text, node, proposed=constraint, lifted_type=lifted,
                    unit=domain.types[lifted].unit if lifted else None,
                    suggested=constraint.value(lifted) if lifted else None)


# --------------------------------------------------------------------------- learning


@dataclass
class WordLearning:
    """Words a user taught: per user and domain, persisted as JSON in the user data dir.

    Off by default so that evaluation never reads or writes a person's lexicon; the TUI
    and ``ask`` turn it on with ``enable(user)``.
    """

    user: str | None = None
    directory: Path | None = None

    @property
    def enabled(self) -> bool:
        return self.user is not None

    def enable(self, user: str | None = None, directory: str | Path | None = None) -> None:
        if user is None:
            import getpass

            try:
                user = getpass.getuser()
            except Exception:
                user = "default"
        self.user = user
        if directory is None:
            import platformdirs

            directory = Path(platformdirs.user_data_dir("parsec-tui")) / "lexicon"
        self.directory = Path(directory)

    def disable(self) -> None:
        self.user = None

    def _path(self, domain: Domain) -> Path:
        safe = lambda s: re.sub(r"[^A-Za-z0-9_.-]", "_", s)  # noqa: E731
        return self.directory / f"{safe(self.user)}--{safe(domain.name)}.json"

    def load(self, domain: Domain) -> dict[str, dict[str, float]]:
        """word -> {element: weight}; a word taught for several elements splits its weight."""
        if not self.enabled:
            return {}
        try:
            counts = json.loads(self._path(domain).read_text(encoding="utf-8"))
        except (OSError, ValueError):
            return {}
        learned = {}
        for word, per_element in counts.items() if isinstance(counts, dict) else ():
            if not isinstance(per_element, dict):
                continue
            total = sum(float(n) for n in per_element.values() if isinstance(n, (int, float)))
            if total <= 0:
                continue
            learned[word] = {e: 0.9 * float(n) / total for e, n in per_element.items()
                             if e in domain.values or e in domain.types}
        return learned

    def teach(self, domain: Domain, words: Sequence[str], elements: Sequence[str]) -> None:
        if not self.enabled or not words or not elements:
            return
        path = self._path(domain)
        try:
            counts = json.loads(path.read_text(encoding="utf-8"))
            if not isinstance(counts, dict):
                counts = {}
        except (OSError, ValueError):
            counts = {}
        for word in words:
            entry = counts.setdefault(word, {})
            for element in elements:
                entry[element] = entry.get(element, 0) + 1.0 / len(elements)
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            tmp = path.with_suffix(".tmp")
            tmp.write_text(json.dumps(counts, indent=1, sort_keys=True), encoding="utf-8")
            os.replace(tmp, path)
        except OSError:
            pass  # failing to remember a word must not break the dialogue


LEARNING = WordLearning()


def _taught_elements(domain: Domain, ev: Evidence, confirmed: Sequence[Constraint]) -> list[str]:
    """The confirmed constraint's arguments the explanation did not name: what unknown
    words most likely meant ("put it in the Tupperware" -> bowl, and the held cup)."""
    out = []
    for c in confirmed:
        for arg, tname in zip(c.args, c.function.params):
            if domain.types[tname].lifted:
                continue
            if ev.values.get(arg, 0.0) < 0.5:
                out.append(arg)
    return list(dict.fromkeys(out))


# --------------------------------------------------------------------------- search


def _entropy(p: np.ndarray) -> np.ndarray:
    p = np.clip(p, 1e-12, 1 - 1e-12)
    return -(p * np.log2(p) + (1 - p) * np.log2(1 - p))


@dataclass
class Search:
    """One posterior search for a constraint.

    The user's reliability is unknown, so the posterior is a mixture over two error
    rates (a careful user, ETA_CAREFUL, and a careless one, ETA_CARELESS) with prior
    weights USER_PRIOR; answers that contradict each other shift weight to the careless
    component, which then asks for more confirmation before accepting. ``none_log`` adds
    a "no (further) constraint" hypothesis (used for the clauses of ``eig-multi``).
    """

    state: DialogueState
    model: LeafModel
    ev: Evidence
    log_post: np.ndarray  # prior + explanation + grounding, shared by both components
    none_log: float | None = None
    asks: dict[int, int] = field(default_factory=dict)  # canonical node id -> times asked
    said: dict[int, str] = field(default_factory=dict)  # canonical node id -> last yes/no
    exclude: set[str] = field(default_factory=set)
    questions: int = 0
    last_asked: int | None = None
    found: Sequence[Constraint] = ()  # constraints already agreed on in this dialogue
    budget: int = MAX_QUESTIONS
    leaves_only: bool = False  # ask proposals only (a further clause is an offer)
    accept: float = ACCEPT
    reask_only_contradicted: bool = False
    max_asks: int = MAX_ASKS
    user_prior: np.ndarray = field(default_factory=lambda: USER_PRIOR.copy())

    def __post_init__(self):
        self.etas = np.array([ETA_CAREFUL, ETA_CARELESS])
        self.answer_log = np.tile(np.log(self.user_prior)[:, None], (1, len(self.model.constraints)))
        self.none_answer_log = np.log(self.user_prior).copy()
        self.excluded_mask = np.array([c.key in self.exclude for c in self.model.constraints])
        # a node that is part of a constraint already found gets a "yes" whatever else
        # the user wants: it tells nothing about the next one
        self.settled = np.zeros(len(self.model.tree.nodes), dtype=bool)
        for c in self.found:
            j = next((k for k, x in enumerate(self.model.constraints) if x.key == c.key), None)
            if j is not None:
                self.settled |= self.model.relevant[:, j]

    def joint(self) -> tuple[np.ndarray, np.ndarray]:
        """Normalised P(leaf, reliability) [2, n] and P(none, reliability) [2]."""
        logs = self.log_post[None, :] + self.answer_log
        logs[:, self.excluded_mask] = -np.inf
        none = (self.none_log + self.none_answer_log) if self.none_log is not None else np.full(2, -np.inf)
        top = max(logs.max(), none.max())
        p, p_none = np.exp(logs - top), np.exp(none - top)
        total = p.sum() + p_none.sum()
        return p / total, p_none / total

    def posterior(self) -> tuple[np.ndarray, float]:
        p, p_none = self.joint()
        return p.sum(axis=0), float(p_none.sum())

    def key(self, node: Node) -> int:
        return int(self.model.same_as[node.id])

    def may_ask(self, node: Node, p_relevant: float) -> bool:
        """Never the same question (or one that asks the same thing) twice in a row, and
        at most MAX_ASKS times: asking again is how a slip gets undone."""
        key = self.key(node)
        if key == self.last_asked or self.asks.get(key, 0) >= self.max_asks:
            return False
        said = self.said.get(key)
        if said is None or not self.reask_only_contradicted:
            return True
        # again only when the posterior now disagrees with the last answer
        return (said == "yes") != (p_relevant >= 0.5)

    def update(self, node: Node, said: str) -> None:
        if said not in ("yes", "no"):
            return  # "not sure" is equally likely under every leaf
        if self.settled[node.id]:
            return
        rel = self.model.relevant[node.id][None, :]
        etas = self.etas[:, None]
        if said == "yes":
            self.answer_log += np.where(rel, np.log(1 - etas), np.log(etas))
            self.none_answer_log += np.log(etas[:, 0])
        else:
            self.answer_log += np.where(rel, np.log(etas), np.log(1 - etas))
            self.none_answer_log += np.log(1 - etas[:, 0])

    def add_evidence(self, ev: Evidence, weight: float = 1.0) -> None:
        self.log_post += weight * leaf_log_likelihood(self.model, self.state.domain, ev)

    def _one_step(self, p_joint: np.ndarray, p_none_joint: np.ndarray):
        """Expected questions for every node if asked now: 1 + Σ_answer P(answer)·H(after).

        Remaining questions after an answer are estimated by the entropy (bits) of the
        posterior over leaves, and are zero after a "yes" that would accept a proposal,
        so this is expected information gain that also values finishing: a leaf question
        wins once its "yes" is likely enough to end the dialogue. (The two reliability
        components are merged into their mass-weighted error rate; the entropies then
        follow in closed form from two matrix-vector products.)
        """
        p = p_joint.sum(axis=0)
        p_none = float(p_none_joint.sum())
        mass = p_joint.sum(axis=1) + p_none_joint
        eta = float((mass * self.etas).sum() / max(mass.sum(), 1e-300))
        rel = self.model.relevant_float
        plogp = np.where(p > 0, p * np.log2(np.where(p > 0, p, 1.0)), 0.0)
        total_plogp = plogp.sum() + (p_none * math.log2(p_none) if p_none > 0 else 0.0)
        in_mass = rel @ p  # P(node relevant)
        in_plogp = rel @ plogp
        out_mass = 1.0 - in_mass  # includes "none"
        out_plogp = total_plogp - in_plogp

        def entropy_after(a_in: float, a_out: float):
            z = a_in * in_mass + a_out * out_mass
            z = np.maximum(z, 1e-300)
            s = (a_in * (in_plogp + in_mass * math.log2(a_in)) +
                 a_out * (out_plogp + out_mass * math.log2(a_out)))
            return z, np.log2(z) - s / z

        p_yes, h_yes = entropy_after(1 - eta, eta)
        p_no, h_no = entropy_after(eta, 1 - eta)
        # a "yes" to a leaf that would be accepted leaves nothing to ask
        leaf_ids = self.model.leaf_ids
        accepted = p * (1 - eta) / np.maximum(p_yes[leaf_ids], 1e-300) >= self.accept
        h_yes[leaf_ids[accepted]] = 0.0
        costs = 1.0 + p_yes * h_yes + p_no * h_no
        return costs, in_mass, out_mass, -total_plogp

    def _askable(self, in_mass: np.ndarray, out_mass: np.ndarray) -> list[Node]:
        out = []
        for node in (self.model.leaves if self.leaves_only else self.model.askable):
            if self.settled[node.id]:
                continue
            if not self.may_ask(node, in_mass[node.id]):
                continue
            if in_mass[node.id] < 1e-9 or out_mass[node.id] < 1e-9:
                continue  # the answer is known: asking tells nothing
            out.append(node)
        return out

    def best_question(self) -> Node | None:
        """The node that minimises the expected number of questions still to ask (see
        ``_one_step``); None when no question is worth MIN_GAIN bits."""
        p_joint, p_none_joint = self.joint()
        costs, in_mass, out_mass, h_now = self._one_step(p_joint, p_none_joint)
        tiebreak = self.state.tiebreak
        nodes = self._askable(in_mass, out_mass)
        if not nodes:
            return None
        best = min(nodes, key=lambda n: costs[n.id] + 1e-9 * tiebreak[n.id])
        # a question must be worth something: below MIN_GAIN bits it is not asked
        return None if costs[best.id] >= 1.0 + h_now - MIN_GAIN else best


def _ask(state: DialogueState, question: Question) -> Generator[Question, Answer, Answer]:
    answer = yield question
    state.record(question, answer)
    state.answers[question.node.id] = answer.kind
    return answer


def run_search(state: DialogueState, search: Search, value_for
               ) -> Generator[Question, Answer, Constraint | None]:
    """Ask until a proposal is accepted (returns it) or nothing is worth asking (None)."""
    model = search.model
    while True:
        p, p_none = search.posterior()
        # a clause gets ``budget`` questions while "nothing more" is still plausible;
        # once the user has confirmed there is something, the search runs in full
        limit = search.budget if p_none >= 0.2 else MAX_QUESTIONS
        if search.questions >= limit:
            break
        if p_none >= search.accept:
            return None
        top = int(np.argmax(p))
        leaf = model.leaves[top]
        propose = p[top] >= PROPOSE and search.may_ask(leaf, float(p[top]))
        node = leaf if propose else search.best_question()
        if node is None:
            # nothing left to ask that could change the posterior: settle for the top
            # leaf if the user agreed to it, else ask it (once more) if allowed
            if search.said.get(search.key(leaf)) == "yes":
                return value_for(leaf.constraint)
            if search.key(leaf) == search.last_asked or search.asks.get(search.key(leaf), 0) >= search.max_asks:
                return None
            node = leaf
        key = search.key(node)
        search.asks[key] = search.asks.get(key, 0) + 1
        search.questions += 1
        search.last_asked = key
        if node.constraint is not None:
            constraint, used = value_for(node.constraint, with_used=True)
            question = leaf_question(state, node, constraint, used)
        else:
            question = Question(YES_NO, node.question(state.domain), node)
        answer = yield from _ask(state, question)
        kind = answer.kind
        if kind == "value" and node.constraint is not None:
            # "no, 40 cm": the right constraint with another value
            lifted = question.lifted_type or next(iter(node.constraint.lifted_types(state.domain)), None)
            if lifted and answer.value is not None and answer.value > 0:
                return question.proposed.with_value(lifted, answer.value)
            kind = "yes"
        if kind == "correction":
            # "not the plate, the bowl": a no to this question, a yes to "is it about the
            # bowl?" and a no to "is it about the plate?" (asked or not), plus the words
            # as new explanation. The posterior then jumps to the leaves with the bowl.
            search.update(node, "no")
            correction = evidence_from(state, correction_text(answer.text) or answer.text)
            for element, v in correction.values.items():
                single = model.single.get(element)
                if single is not None and v >= 0.8:
                    search.update(single, "yes")
            rejected = rejected_text(answer.text)
            if rejected:
                for element, v in evidence_from(state, rejected).values.items():
                    single = model.single.get(element)
                    if single is not None and v >= 0.8:
                        search.update(single, "no")
            search.add_evidence(correction)
            continue
        if kind == "unsure":
            search.asks[key] -= 1  # not answered, so it may come back (not right away)
        search.update(node, kind)
        if kind in ("yes", "no"):
            search.said[key] = kind
        if kind == "yes" and node.constraint is not None:
            p, _ = search.posterior()
            if p[model.index[node.id]] >= search.accept or search.asks[key] >= search.max_asks:
                return question.proposed
    return None


class _PosteriorMethod(QueryMethod):
    multi = False
    accept = ACCEPT
    # A careful user is never asked the same thing twice (the engine's promise);
    # eig-robust, for unreliable answers, re-asks contradicted ones up to MAX_ASKS times.
    reask_only_contradicted = True
    max_asks = 1
    user_prior = USER_PRIOR

    def run(self, state: DialogueState, explanation: str):
        model = LeafModel.of(state.tree)
        learned = LEARNING.load(state.domain)
        ev = evidence_from(state, explanation, state.scores, learned)

        def value_for(constraint: Constraint, with_used: bool = False):
            filled, used = value_from_sentence(state, ev, constraint)
            return (filled, used) if with_used else filled

        ground, _ = grounding_log_likelihood(model, state, ev, value_for)
        prior = sensible_instance_prior(model, ground)
        log_post = prior + leaf_log_likelihood(model, state.domain, ev)
        search = Search(state, model, ev, log_post, exclude=set(state.excluded),
                        accept=self.accept, user_prior=np.array(self.user_prior),
                        reask_only_contradicted=self.reask_only_contradicted, max_asks=self.max_asks)
        state.leaf_ranking = _ranking(search)
        found: list[Constraint] = []
        first = yield from run_search(state, search, value_for)
        if first is None:
            return None
        found.append(first)
        if self.multi:
            clauses = []
            for clause in further_clauses(explanation):
                clause_ev = evidence_from(state, clause, None, learned)
                clauses.append((clause_ev, leaf_log_likelihood(model, state.domain, clause_ev)))
            if clauses:
                # the clause that best explains the constraint just found is done
                j_first = next(j for j, c in enumerate(model.constraints) if c.key == first.key)
                explained = max(range(len(clauses)), key=lambda k: clauses[k][1][j_first] - clauses[k][1].max())
                clauses = [c for k, c in enumerate(clauses) if k != explained]
            for clause_ev, clause_log in clauses:
                if not _names_a_predicate(clause_ev):
                    continue
                clause_log = clause_log + prior

                def clause_value(constraint: Constraint, with_used: bool = False, _ev=clause_ev):
                    filled, used = value_from_sentence(state, _ev, constraint)
                    return (filled, used) if with_used else filled

                # "nothing more" starts as likely as all the clause's leaves together, and
                # a clause gets a few questions at most: it is an offer, not a new search
                more = Search(state, model, clause_ev, clause_log, none_log=float(np.logaddexp.reduce(clause_log)),
                              exclude={c.key for c in found} | set(state.excluded), found=list(found),
                              budget=CLAUSE_BUDGET, accept=self.accept, user_prior=np.array(self.user_prior),
                              max_asks=self.max_asks)
                state.leaf_ranking = _ranking(more)
                extra = yield from run_search(state, more, clause_value)
                if extra is not None:
                    found.append(extra)
        resolved = []
        for constraint in found:
            if not constraint.is_resolved(state.domain):
                constraint = yield from state.resolve(constraint)
            resolved.append(constraint)
        if LEARNING.enabled and ev.unknown:
            LEARNING.teach(state.domain, ev.unknown, _taught_elements(state.domain, ev, resolved))
        return resolved


def _ranking(search: Search):
    """The search's posterior over leaves, best first (what the TUI shows as candidates)."""
    def ranked() -> list[tuple[Node, float]]:
        p, _ = search.posterior()
        return [(search.model.leaves[i], float(p[i])) for i in np.argsort(-p, kind="stable")]
    return ranked


def further_clauses(explanation: str) -> list[str]:
    """The coordinated clauses after the first ("keep it upright and stay away from me")."""
    parts = re.split(r"\s*(?:;|\band also\b|\bas well as\b|\balso\b|\bplus\b|,?\s*\band\b)\s*",
                     explanation, flags=re.I)
    parts = [p.strip(" ,.!") for p in parts if p and len(p.split()) >= 2]
    return parts if len(parts) >= 2 else []


def _names_a_predicate(ev: Evidence) -> bool:
    """A clause asks for its own constraint only if it names a relation or a quantity."""
    return any(v >= 0.99 for v, _ in ev.function_scores) or bool(ev.quantities)


@register_method("eig", "posterior over leaves (explanation + failed plan), information-gain questions, values confirmed in the question")
class EIGMethod(_PosteriorMethod):
    multi = False


@register_method("eig-multi", "eig, and one more constraint per further clause of the explanation")
class EIGMultiMethod(_PosteriorMethod):
    multi = True


@register_method("eig-robust", "eig for an unreliable user: a yes ends the dialogue only at posterior 0.97")
class EIGRobustMethod(_PosteriorMethod):
    """Same model; it asks for more confirmation before accepting (for noisy answers,
    e.g. speech recognition), at the price of about one more question."""

    accept = ACCEPT_ROBUST
    user_prior = USER_PRIOR_ROBUST
    reask_only_contradicted = False  # confirming again is the point
    max_asks = MAX_ASKS

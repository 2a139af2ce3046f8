"""One posterior search: the expected-information-gain question, the proposal stop rule,
and the answers' effect on the posterior (corrections and "not sure" included)."""

from __future__ import annotations

import math
from collections.abc import Callable, Generator, Sequence
from dataclasses import dataclass, field, replace

import numpy as np

from parsec_tui.core.answers import correction_text, rejected_text
from parsec_tui.core.domain import Constraint
from parsec_tui.core.methods.eig.evidence import Evidence, _is_thing, evidence_from
from parsec_tui.core.methods.eig.model import LeafModel, leaf_log_likelihood
from parsec_tui.core.methods.eig.values import leaf_question
from parsec_tui.core.quantities import Quantity
from parsec_tui.core.state import DialogueState
from parsec_tui.core.tree import Node
from parsec_tui.core.turns import YES_NO, Answer, Question

ETA_CAREFUL, ETA_CARELESS = 0.02, 0.15  # how often a user's yes/no is wrong
USER_PRIOR = np.array([0.95, 0.05])  # P(careful), P(careless) before any answer
PROPOSE = 0.5  # propose the top leaf once it is this likely
ACCEPT = 0.85  # a "yes" to a proposal ends the dialogue once the leaf is this likely
MAX_ASKS = 4  # re-asking a node lets a contradicted (noisy) answer be corrected
MAX_QUESTIONS = 80
MIN_GAIN = 0.02  # bits: a question expected to tell less is not worth a person's time

# constraint -> (the constraint with the values the sentence gives, the quantities used)
ValuesFor = Callable[[Constraint], "tuple[Constraint, dict[str, Quantity]]"]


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
    refused: list[int] = field(default_factory=list)  # node ids answered "no", in order
    _gives_cache: list | None = field(default=None, init=False, repr=False)  # ``_given``, made once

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
                self.settled |= self.model.relevant.column(j)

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

    def fix_mass(self, p: np.ndarray) -> np.ndarray:
        """[leaf] the mass of the leaf's one-fix class (``model.with_fixes``): leaves that
        are one repair are proposed and accepted together, not as rivals."""
        classes = self.model.classes
        if classes is None:
            return p
        return np.bincount(classes, weights=p, minlength=len(p))[classes]

    def satisfied(self, p: np.ndarray, in_mass: np.ndarray | None = None) -> np.ndarray:
        """[leaf] the mass a "yes" to the leaf's proposal gives the person what they want: its
        one-fix class's (``fix_mass``) and that of the leaves it gives through a whole
        (``core.grounding.gives``: keeping the arm from Alex keeps it from his head), which
        its relevance holds beside itself. ``in_mass``: ``relevant.node_sums(p)``, if made."""
        in_mass = self.model.relevant.node_sums(p) if in_mass is None else in_mass
        return self.fix_mass(p) + in_mass[self.model.leaf_ids] - p

    def _given(self) -> list[tuple[int, np.ndarray]]:
        """(leaf, the other leaves it gives through a whole) for each leaf that gives some:
        a yes to its proposal is true of them (``LeafModel`` relevance). Made once."""
        if self._gives_cache is None:
            out = []
            for j, node_id in enumerate(self.model.leaf_ids):
                given = self.model.relevant.leaves_of(int(node_id))
                given = given[given != j]
                if given.size:
                    out.append((j, given))
            self._gives_cache = out
        return self._gives_cache

    def as_itself(self, p: np.ndarray) -> np.ndarray:
        """[leaf] may a yes to the leaf's proposal be accepted as that leaf: no leaf it gives
        through a whole is likelier than its one-fix class. After "you came too close to my
        face", a yes to "Should the robot arm stay away from Alex?" is true of the head, which
        the words name: the head is asked next, and the whole body, a stronger fix than said
        (in a handoff the arm must come near Alex's hands), is not added. A yes only changes
        the ratio of leaves it is not true of, so this holds before and after it."""
        ok = np.ones(len(p), dtype=bool)
        fix = None
        for j, given in self._given():
            fix = self.fix_mass(p) if fix is None else fix
            ok[j] = p[given].max() <= fix[j]
        return ok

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
        rel = self.model.relevant.row(node.id)[None, :]
        etas = self.etas[:, None]
        if said == "yes":
            self.answer_log += np.where(rel, np.log(1 - etas), np.log(etas))
            self.none_answer_log += np.log(etas[:, 0])
        else:
            self.answer_log += np.where(rel, np.log(etas), np.log(1 - etas))
            self.none_answer_log += np.log(1 - etas[:, 0])
            self.refused.append(node.id)

    def heard(self, refused: Sequence[int]) -> None:
        """The "no"s of an earlier search of this dialogue. A "no" says the node is part of
        no constraint the person wants, so it holds for every later search too (a "yes"
        may have been about the constraint found, and says nothing about the next). They
        say which leaves a further clause cannot mean, not whether it means one: "nothing
        more" keeps the share it had before them."""
        for node_id in refused:
            node = self.model.tree.nodes[node_id]
            self.update(node, "no")
            # asked and answered: not asked again in this dialogue (the engine's promise),
            # unless this search re-asks contradicted answers (eig-robust)
            key = self.key(node)
            self.asks[key] = self.asks.get(key, 0) + 1
            self.said[key] = "no"
        if self.none_log is not None and refused and (~self.excluded_mask).any():
            # per reliability component, "nothing more" against the leaves as it stood
            # against them before: its mass scales with theirs
            leaves = self.log_post[None, ~self.excluded_mask] + self.answer_log[:, ~self.excluded_mask]
            before = np.logaddexp.reduce(self.log_post[~self.excluded_mask])
            self.none_answer_log = np.logaddexp.reduce(leaves, axis=1) - before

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
        in_mass = self.model.relevant.node_sums(p)  # P(node relevant)
        mass = self.satisfied(p, in_mass)  # what a "yes" to a leaf gives the person
        p_none = float(p_none_joint.sum())
        reliability = p_joint.sum(axis=1) + p_none_joint
        eta = float((reliability * self.etas).sum() / max(reliability.sum(), 1e-300))
        rel = self.model.relevant
        plogp = np.where(p > 0, p * np.log2(np.where(p > 0, p, 1.0)), 0.0)
        total_plogp = plogp.sum() + (p_none * math.log2(p_none) if p_none > 0 else 0.0)
        in_plogp = rel.node_sums(plogp)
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
        accepted = (mass * (1 - eta) / np.maximum(p_yes[leaf_ids], 1e-300) >= self.accept) & self.as_itself(p)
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



def run_search(state: DialogueState, search: Search, values_for: ValuesFor
               ) -> Generator[Question, Answer, Constraint | None]:
    """Ask until a proposal is accepted (returns it) or nothing is worth asking (None)."""
    model = search.model
    while True:
        p, p_none = search.posterior()
        # a clause gets ``budget`` questions while "nothing more" is still plausible or the
        # person has confirmed nothing in it (a clause whose words spread over many leaves
        # keeps "nothing more" small and a "no" hardly moves it); once they have confirmed
        # there is something, the search runs in full
        confirmed = any(said == "yes" for said in search.said.values())
        limit = search.budget if search.none_log is not None and (p_none >= 0.2 or not confirmed) \
            else MAX_QUESTIONS
        if search.questions >= limit:
            break
        if p_none >= search.accept:
            return None
        mass = search.fix_mass(p)
        top = int(np.lexsort((p, mass))[-1])  # the likeliest fix, said as its likeliest member
        leaf = model.leaves[top]
        propose = mass[top] >= PROPOSE and search.may_ask(leaf, float(mass[top]))
        node = leaf if propose else search.best_question()
        if node is None:
            # nothing left to ask that could change the posterior: settle for the top
            # leaf if the user agreed to it, else ask it (once more) if allowed
            if search.said.get(search.key(leaf)) == "yes":
                return values_for(leaf.constraint)[0]
            if search.key(leaf) == search.last_asked or search.asks.get(search.key(leaf), 0) >= search.max_asks:
                return None
            node = leaf
        key = search.key(node)
        search.asks[key] = search.asks.get(key, 0) + 1
        search.questions += 1
        search.last_asked = key
        if node.constraint is not None:
            constraint, used = values_for(node.constraint)
            question = leaf_question(state, node, constraint, used)
        else:
            question = Question(YES_NO, node.question(state.domain), node)
        answer = yield from state.pose(question)
        kind = answer.kind
        if kind == "value" and node.constraint is not None:
            # "no, 40 cm": the right constraint with another value
            lifted = question.lifted_type or next(iter(node.constraint.lifted_types(state.domain)), None)
            if lifted and answer.value is not None and answer.value > 0:
                return question.proposed.with_value(lifted, answer.value)
            kind = "yes"
        if kind == "correction":
            correct(state, search, node, answer)
            continue
        if kind == "unsure":
            search.asks[key] -= 1  # not answered, so it may come back (not right away)
        search.update(node, kind)
        if kind in ("yes", "no"):
            search.said[key] = kind
        if kind == "yes" and node.constraint is not None:
            p, _ = search.posterior()
            j = model.index[node.id]
            if (search.satisfied(p)[j] >= search.accept and search.as_itself(p)[j]) or search.asks[key] >= search.max_asks:
                return question.proposed
    return None


def correct(state: DialogueState, search: Search, node: Node, answer: Answer, refuse: bool = True) -> None:
    """"not the plate, the bowl": a no to this question (``refuse``), a yes to "is it about
    the bowl?" and a no to "is it about the plate?" (asked or not), plus the words as new
    explanation. The posterior then jumps to the leaves with the bowl."""
    model = search.model
    if refuse:
        search.update(node, "no")
    correction = evidence_from(state, correction_text(answer.text) or answer.text)
    for element, v in correction.values.items():
        single = model.single.get(element)
        if single is not None and v >= 0.8:
            search.update(single, "yes")
    rejected = rejected_text(answer.text)
    refused_things: set[str] = set()
    if rejected:
        for element, v in evidence_from(state, rejected).values.items():
            single = model.single.get(element)
            if single is not None and v >= 0.8:
                search.update(single, "no")
                refused_things.add(element)
    _reground(state, search, refused_things, correction)
    search.add_evidence(correction)


def _reground(state: DialogueState, search: Search, refused: set[str], correction: Evidence) -> None:
    """"not the plate, the bowl" after "the cup should be over the plate": the thing the
    correction names takes the refused one's place as the ground of the sentence's relation
    word (``Evidence.grounds``), so "over" now names the cup over the bowl."""
    named = frozenset(e for e, v in correction.values.items() if v >= 0.8 and _is_thing(state.domain, e))
    if not refused or not named or not search.ev.grounds:
        return
    grounds = {at: (named if ground & refused else ground) for at, ground in search.ev.grounds.items()}
    if grounds == search.ev.grounds:
        return
    domain = state.domain
    regrounded = replace(search.ev, grounds=grounds)
    search.log_post = search.log_post + (leaf_log_likelihood(search.model, domain, regrounded)
                                         - leaf_log_likelihood(search.model, domain, search.ev))
    search.ev = regrounded


def ranking(search: Search) -> Callable[[], list[tuple[Node, float]]]:
    """The search's posterior over leaves, best first (what the TUI shows as candidates)."""
    def ranked() -> list[tuple[Node, float]]:
        p, _ = search.posterior()
        return [(search.model.leaves[i], float(p[i])) for i in np.argsort(-p, kind="stable")]
    return ranked

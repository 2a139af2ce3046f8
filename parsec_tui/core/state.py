"""What a query method sees and may do during one dialogue: the scores, the answers
so far, and ``ask`` / ``resolve``, which keep the engine's promises."""

from __future__ import annotations

import logging
import math
import random
from collections.abc import Callable, Generator, Iterable, Sequence
from typing import Protocol

from parsec_tui.core.answers import polarity
from parsec_tui.core.domain import Constraint, Domain
from parsec_tui.core.evidence_order import evidence_order
from parsec_tui.core.feedback import ElementScores, FeedbackScorer
from parsec_tui.core.grounding import FAMILY_BOUND, Grounding
from parsec_tui.core.scoring import score_tree
from parsec_tui.core.tree import TYPE, Node, ParsecTree
from parsec_tui.core.turns import CHOICE, VALUE, YES_NO, Answer, Question
from parsec_tui.logs import record

log = logging.getLogger(__name__)


def node_scores(tree: ParsecTree, scores: ElementScores) -> tuple[float, ...]:
    """ScoreTree once per tree and explanation scores (eval reuses them across trials);
    the tree keeps them, keyed by the scores' values (all that decides them)."""
    key = ("node_scores", tuple(sorted(scores.values.items())))
    return tree.derived(key, lambda: tuple(score_tree(tree, scores.values)))


class Lexicon(Protocol):
    """Words a person taught in earlier sessions ("the tupperware" -> bowl). The session
    layer owns one (``parsec_tui.session.lexicon``) and passes it in; a dialogue without
    one (eval, tests) neither reads nor writes any."""

    def learned(self, domain: Domain) -> dict[str, dict[str, float]]:
        """word -> {element: weight in [0, 1]}."""

    def teach(self, domain: Domain, words: Sequence[str], elements: Sequence[str], *,
              scene_specific: bool = False) -> None:
        """Remember that ``words`` meant ``elements`` (the dialogue confirmed them);
        ``scene_specific``: the word names a thing of this scenario only (a name)."""


class DialogueState:
    """What a query method can see and do: scores, answers so far, and ``ask``.

    It enforces the engine's promises: no node is asked twice, and a "no" to a
    parameter set rules out every node that contains it (a consistent user cannot
    want a constraint over a set they rejected).
    """

    def __init__(self, tree: ParsecTree, scores: ElementScores, seed: int | None,
                 exclude: Iterable[str] = (), grounding: Grounding | None = None,
                 scorer: FeedbackScorer | None = None, lexicon: Lexicon | None = None,
                 heard: Sequence[tuple[int, str]] = ()):
        self.tree = tree
        self.domain = tree.domain
        self.scores = scores
        self.scorer = scorer
        self.node_scores = node_scores(tree, scores)
        self.rng = random.Random(seed)
        # One random key per node = a shuffled child order, fixed for this dialogue
        # (the paper's shuffled trials). seed=None keeps the domain's own order.
        if seed is None:
            self.tiebreak = [float(n.id) for n in tree.nodes]
        else:
            self.tiebreak = [self.rng.random() for _ in tree.nodes]
        self.grounding = grounding
        self._evidence: tuple[float, ...] | None = None
        # Set by a method that orders equal scores by the failed run (nlp, tree-nlp), so
        # that what a display ranks (``by_score``) is what the method asks.
        self.evidence_ties = False
        self.lexicon = lexicon
        self.answers: dict[int, str] = {}  # node id -> answer kind
        self.pruned = [False] * len(tree.nodes)
        self.excluded = set(exclude)
        # (node id, "yes"/"no") the person answered in the session's earlier dialogues
        # (``heard_answers``); a method may read them (the Bayesian ones do), none must
        self.heard = tuple(heard)
        for key in self.excluded:
            if key in tree.by_key:
                self.pruned[tree.by_key[key].id] = True
        self.turns: list[tuple[Question, Answer]] = []
        # values a person gave while confirming a leaf ("yes, 20 degrees"): key -> {type: SI}
        self.given: dict[str, dict[str, float]] = {}
        # A method with its own belief over the leaves (e.g. a posterior) sets this, so a
        # display can show what the method itself ranks first: () -> [(leaf, belief)].
        self.leaf_ranking: Callable[[], list[tuple[Node, float]]] | None = None
        self.yes_no_questions = 0
        self.followups = 0  # value questions
        self.choice_questions = 0

    # ---------------------------------------------------------------- ordering
    def by_score(self, nodes: Iterable[Node], evidence_ties: bool | None = None) -> list[Node]:
        """Highest score first; ties in this dialogue's shuffled order (the paper's), or,
        with ``evidence_ties`` (default: the method's ``self.evidence_ties``) and a failed
        run to read, by what that run measured (``evidence_order``), then shuffled."""
        if evidence_ties is None:
            evidence_ties = self.evidence_ties
        evidence = self.evidence() if evidence_ties else None
        if evidence is None:
            return sorted(nodes, key=lambda n: (-self.node_scores[n.id], self.tiebreak[n.id]))
        return sorted(nodes, key=lambda n: (-self.node_scores[n.id], -evidence[n.id], self.tiebreak[n.id]))

    def evidence(self) -> tuple[float, ...] | None:
        """Per node, the failed run's verdicts on the leaves under it; None without a run."""
        if self.grounding is None:
            return None
        if self._evidence is None:
            self._evidence = evidence_order(self.tree, self.grounding)
        return self._evidence

    def shuffled(self, nodes: Iterable[Node]) -> list[Node]:
        return sorted(nodes, key=lambda n: self.tiebreak[n.id])

    # ---------------------------------------------------------------- asking
    def is_open(self, node: Node) -> bool:
        return not self.pruned[node.id]

    def record(self, question: Question, answer: Answer) -> None:
        self.turns.append((question, answer))
        if question.kind == YES_NO:
            self.yes_no_questions += 1
        elif question.kind == CHOICE:
            self.choice_questions += 1
        else:
            self.followups += 1

    def heard_answers(self) -> list[tuple[int, str]]:
        """This dialogue's yes/no answers as (node id, "yes"/"no"), for the session's next
        dialogue: a correction is a "no" to its node, a "what I noticed" choice a "yes" to
        the option chosen or, for "something else", a "no" to each option listed."""
        out: list[tuple[int, str]] = []
        for question, answer in self.turns:
            if question.kind == CHOICE:
                if answer.kind != "choice" or answer.choice is None or not 0 <= answer.choice < len(question.options):
                    continue
                chosen = question.options[answer.choice][1]
                for _, c in question.options:
                    node = self.tree.by_key.get(c.key) if c is not None else None
                    if node is not None and (chosen is None or c.key == chosen.key):
                        out.append((node.id, "no" if chosen is None else "yes"))
            elif question.kind == YES_NO and question.parts:
                # the whole reading: what the answer says of each part ("no, not the second");
                # a plain no says one at least is wrong, not which (the parts asked alone after it say)
                out.extend((part.node.id, verdict) for part, verdict in zip(question.parts, question.verdicts(answer))
                           if verdict and part.node is not None)
            elif question.kind == YES_NO and question.node is not None:
                kind = "no" if answer.kind == "correction" else answer.kind
                if kind in ("yes", "no"):
                    out.append((question.node.id, kind))
        return out

    def pose(self, question: Question) -> Generator[Question, Answer, Answer]:
        """Ask ``question`` as it is and record the answer (``ask`` words it from the node)."""
        answer = yield question
        self.record(question, answer)
        if not question.parts:  # a no to the whole reading is no answer to its first part
            self.answers[question.node.id] = answer.kind
        return answer

    def ask(self, node: Node, text: str | None = None) -> Generator[Question, Answer, str]:
        """Ask whether ``node`` is relevant; returns the answer kind.

        A node already answered is not asked again: its earlier answer is returned.
        """
        if node.id in self.answers:
            return self.answers[node.id]
        twin = self.tree.twin.get(node.id)
        if twin is not None and twin in self.answers:  # the same question, already answered
            self.answers[node.id] = self.answers[twin]
            return self.answers[node.id]
        question = Question(YES_NO, text or node.question(self.domain), node, proposed=node.constraint,
                            **self.value_context(node.constraint))
        answer = yield from self.pose(question)
        if answer.kind == "value" and question.lifted_type is not None and answer.value is not None:
            # "20 degrees" / "yes, 20 degrees" to "Should I keep the cup upright?": a yes
            # that also says the value, so the follow-up is not asked
            self.given.setdefault(node.constraint.key, {})[question.lifted_type] = answer.value
            self.answers[node.id] = "yes"
        kind = self.answers[node.id]
        if twin is not None:
            self.answers[twin] = kind
        if kind == "no" or kind == "correction" and polarity(answer.text) == "no":
            self.reject(node)  # "no, the bowl" says no to this node too
        return kind

    def value_type(self, constraint: Constraint | None) -> str | None:
        """The one lifted type a leaf's value is of (None: none, or several)."""
        if constraint is None:
            return None
        lifted = constraint.lifted_types(self.domain)
        return lifted[0] if len(lifted) == 1 else None

    def value_context(self, constraint: Constraint | None) -> dict:
        """What a question about ``constraint`` needs to read a value said in reply ("20
        degrees", "a bit farther", "not sure"): its value type and unit, what the failed
        plan measured, and which way the constraint bounds the value."""
        lifted = self.value_type(constraint)
        if lifted is None:
            return {}
        measured = None
        if self.grounding is not None:
            try:
                measured = self.grounding.measured(constraint)
            except Exception as exc:  # a planner fault: relative answers then stay unread
                record(log, f"measured({constraint.key})", exc, logging.WARNING)
        if measured is not None and not (math.isfinite(measured) and measured > 0):
            measured = None
        return {"lifted_type": lifted, "unit": self.domain.types[lifted].unit, "measured": measured,
                "bound": FAMILY_BOUND.get(constraint.function.name)}

    def reject(self, node: Node) -> None:
        """Rule out ``node`` and every node containing its parameters."""
        if node.is_leaf:
            self.pruned[node.id] = True
            return
        if node.kind == TYPE:
            tname = node.params[0]
            for other in self.tree.nodes:
                if tname in self.tree.node_types[other.id]:
                    self.pruned[other.id] = True
            return
        params = node.param_set
        for other in self.tree.nodes:
            if other.kind != TYPE and params <= other.param_set:
                self.pruned[other.id] = True

    def resolve(self, constraint: Constraint, suggested: dict[str, float] | None = None
                ) -> Generator[Question, Answer, Constraint]:
        """Ask a follow-up for every lifted parameter that has no value yet."""
        for lifted_type in constraint.lifted_types(self.domain):
            if constraint.value(lifted_type) is not None:
                continue
            given = self.given.get(constraint.key, {}).get(lifted_type)
            if given is not None:
                constraint = constraint.with_value(lifted_type, given)
                continue
            node = self.tree.leaf(constraint.key)
            context = self.value_context(constraint) if self.value_type(constraint) == lifted_type else {}
            question = Question(VALUE, constraint.followup(self.domain), node, proposed=constraint,
                                lifted_type=lifted_type, unit=self.domain.types[lifted_type].unit,
                                suggested=(suggested or {}).get(lifted_type),
                                measured=context.get("measured"), bound=context.get("bound"))
            answer = yield question
            self.record(question, answer)
            constraint = constraint.with_value(lifted_type, answer.value)
        return constraint

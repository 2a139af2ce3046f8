"""The paper's three query methods (Sec. IV) and Algorithm 2 (AskQuestion):

* ``nlp``      rank the leaves by their score and ask them in order;
* ``tree``     depth-first from the root with shuffled child order, no ranking;
* ``tree-nlp`` full PARSEC: every node ranked by score, each explored with
               Algorithm 2 (AskQuestion), children ranked by score.

The paper orders equal scores by a shuffled child order (Sec. IV-B); ``nlp`` and
``tree-nlp`` here order them by the failed run's evidence when the dialogue has it
(``core.evidence_order``: ours), then shuffled. ``nlp-paper`` and ``tree-nlp-paper``
are the paper's methods as written, ties shuffled. ``tree`` ranks nothing, so it stays
shuffled by definition.
"""

from __future__ import annotations

from collections.abc import Callable, Generator, Iterable

from parsec_tui.core.methods.base import QueryMethod, Run
from parsec_tui.core.state import DialogueState
from parsec_tui.core.tree import ROOT, Node
from parsec_tui.core.turns import Answer, Question


def ask_question(state: DialogueState, node: Node, order: Callable[[Iterable[Node]], list[Node]]
                 ) -> Generator[Question, Answer, Node | None]:
    """Algorithm 2 (AskQuestion): confirm ``node``, then search its children in ``order``.

    Returns the confirmed leaf, or None when the node or all of its children are rejected.
    """
    if not state.is_open(node):
        return None
    answer = yield from state.ask(node)
    if answer != "yes":
        return None
    if node.is_leaf:
        return node
    for child in order(node.children):
        found = yield from ask_question(state, child, order)
        if found is not None:
            return found
    return None


def _finish(state: DialogueState, leaf: Node | None) -> Run:
    if leaf is None or leaf.constraint is None:
        return None
    return (yield from state.resolve(leaf.constraint))


class NLPMethod(QueryMethod):
    name = "nlp"
    description = "rank the leaves by score (ties by the failed run's evidence) and ask them in order"
    uses_grounding = True
    evidence_ties = True  # equal scores in the order of the failed run's evidence (ours)

    def run(self, state: DialogueState, explanation: str) -> Run:
        state.evidence_ties = self.evidence_ties
        for leaf in state.by_score(state.tree.leaves):
            if not state.is_open(leaf):
                continue
            if (yield from state.ask(leaf)) == "yes":
                return (yield from _finish(state, leaf))
        return None


class TreeMethod(QueryMethod):
    name = "tree"
    description = "depth-first search of the PARSEC tree, shuffled child order"

    def run(self, state: DialogueState, explanation: str) -> Run:
        for node in state.shuffled(state.tree.root.children):
            leaf = yield from ask_question(state, node, state.shuffled)
            if leaf is not None:
                return (yield from _finish(state, leaf))
        return None


class TreeNLPMethod(QueryMethod):
    name = "tree-nlp"
    description = ("full PARSEC: every node ranked by the explanation (ties by the failed run's "
                   "evidence), explored with AskQuestion")
    uses_grounding = True
    evidence_ties = True

    def run(self, state: DialogueState, explanation: str) -> Run:
        state.evidence_ties = self.evidence_ties
        for node in state.by_score(n for n in state.tree.nodes if n.kind != ROOT):
            if not state.is_open(node) or node.id in state.answers:
                continue
            leaf = yield from ask_question(state, node, state.by_score)
            if leaf is not None:
                return (yield from _finish(state, leaf))
        return None


class PaperNLPMethod(NLPMethod):
    name = "nlp-paper"
    description = "nlp as the paper writes it: equal scores in shuffled order"
    uses_grounding = False
    evidence_ties = False


class PaperTreeNLPMethod(TreeNLPMethod):
    name = "tree-nlp-paper"
    description = "tree-nlp as the paper writes it: equal scores in shuffled order"
    uses_grounding = False
    evidence_ties = False


METHODS = (NLPMethod, TreeMethod, TreeNLPMethod, PaperNLPMethod, PaperTreeNLPMethod)

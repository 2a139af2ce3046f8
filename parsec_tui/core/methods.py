"""Query methods: how a dialogue walks the PARSEC tree.

A method is a generator over a ``DialogueState``: it yields Questions (through
``state.ask`` / ``state.resolve``), receives Answers, and returns the constraint(s)
found or None. The three methods of the paper's evaluation (Sec. IV):

* ``nlp``      rank the leaves by their score and ask them in order;
* ``tree``     depth-first from the root with shuffled child order, no ranking;
* ``tree-nlp`` full PARSEC: every node ranked by score, each explored with
               Algorithm 2 (AskQuestion), children ranked by score.

New methods register with ``@register_method("name")`` and appear in ``eval``.
"""

from __future__ import annotations

from collections.abc import Callable, Generator, Iterable

from parsec_tui.core.domain import Constraint
from parsec_tui.core.engine import Answer, DialogueState, Question
from parsec_tui.core.tree import ROOT, Node

Run = Generator[Question, Answer, "Constraint | list[Constraint] | None"]


class QueryMethod:
    name = "?"
    description = ""

    def run(self, state: DialogueState, explanation: str) -> Run:  # pragma: no cover - abstract
        raise NotImplementedError


METHODS: dict[str, QueryMethod] = {}

# What the product uses unless told otherwise: the method that needs the fewest questions
# at a 100% found-rate in our eval (issue 7). eig-multi asks exactly what eig asks when a
# sentence wants one constraint (the same counts on all 98 corpus and held-out
# explanations) and also finds a second one ("... and stay away from my head").
# The paper's baselines stay selectable.
DEFAULT_METHOD = "eig-multi"


def register_method(name: str, description: str = "") -> Callable[[type[QueryMethod]], type[QueryMethod]]:
    def decorate(cls: type[QueryMethod]) -> type[QueryMethod]:
        cls.name = name
        cls.description = description or (cls.__doc__ or "").strip().splitlines()[0]
        METHODS[name] = cls()
        return cls
    return decorate


def _load_plugins() -> None:
    """Import the modules that register methods beyond the paper's three."""
    import importlib

    for module in ("parsec_tui.core.methods_plus",):
        try:
            importlib.import_module(module)
        except ModuleNotFoundError as exc:
            if exc.name != module:
                raise


def available_methods() -> list[str]:
    _load_plugins()
    return list(METHODS)


def get_method(name: str) -> QueryMethod:
    if name not in METHODS:
        _load_plugins()
    try:
        return METHODS[name]
    except KeyError:
        raise ValueError(f"unknown method '{name}' (available: {', '.join(METHODS)})") from None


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


@register_method("nlp", "rank the leaves by score and ask them in order")
class NLPMethod(QueryMethod):
    def run(self, state: DialogueState, explanation: str) -> Run:
        for leaf in state.by_score(state.tree.leaves):
            if not state.is_open(leaf):
                continue
            if (yield from state.ask(leaf)) == "yes":
                return (yield from _finish(state, leaf))
        return None


@register_method("tree", "depth-first search of the PARSEC tree, shuffled child order")
class TreeMethod(QueryMethod):
    def run(self, state: DialogueState, explanation: str) -> Run:
        for node in state.shuffled(state.tree.root.children):
            leaf = yield from ask_question(state, node, state.shuffled)
            if leaf is not None:
                return (yield from _finish(state, leaf))
        return None


@register_method("tree-nlp", "full PARSEC: every node ranked by the explanation, explored with AskQuestion")
class TreeNLPMethod(QueryMethod):
    def run(self, state: DialogueState, explanation: str) -> Run:
        ranked = state.by_score(n for n in state.tree.nodes if n.kind != ROOT)
        for node in ranked:
            if not state.is_open(node) or node.id in state.answers:
                continue
            leaf = yield from ask_question(state, node, state.by_score)
            if leaf is not None:
                return (yield from _finish(state, leaf))
        return None

"""The PARSEC tree (Algorithm 3).

root → parameter types (and zero-argument functions) → parameter-value combinations of
growing size, each parent a subset of its child → fully parameterised constraints at
the leaves. A combination is a *set* of distinct values (``{cup, bowl}``); a leaf is an
ordered assignment (``above(cup, bowl)`` and ``above(bowl, cup)`` share the parent
``{cup, bowl}``). Lifted types appear as a single value named after the type
(``distance``) and are resolved by a follow-up question once a leaf is confirmed.

The structure is a DAG: ``{cup, alex, distance}`` has the parents ``{cup, alex}``,
``{cup, distance}`` and ``{alex, distance}``, exactly as Algorithm 3 adds an edge from
every previous-level subset.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field
from functools import cached_property

from parsec_tui.core.domain import Constraint, Domain
from parsec_tui.errors import ParsecError

ROOT, TYPE, FUNCTION, COMBO, LEAF = "root", "type", "function", "combo", "leaf"


@dataclass(eq=False)
class Node:
    """One tree node. ``params`` is its parameter set V (value names, or a type name)."""

    id: int
    kind: str
    params: tuple[str, ...]
    constraint: Constraint | None = None
    children: list["Node"] = field(default_factory=list)
    parents: list["Node"] = field(default_factory=list)
    level: int = 0

    @cached_property
    def param_set(self) -> frozenset[str]:
        return frozenset(self.params)

    @property
    def is_leaf(self) -> bool:
        return self.kind in (LEAF, FUNCTION)

    def __repr__(self) -> str:
        if self.constraint is not None:
            return f"Node({self.constraint.key})"
        return f"Node({self.kind}:{'+'.join(self.params)})"

    def label(self, domain: Domain) -> str:
        """Short text for tree displays."""
        if self.kind == ROOT:
            return "constraints"
        if self.constraint is not None:
            return self.constraint.key
        if self.kind == TYPE:
            return self.params[0]
        return " + ".join(self.params)

    def question(self, domain: Domain) -> str:
        """The yes/no question for this node, in natural wording."""
        if self.constraint is not None:
            return self.constraint.question(domain)
        if self.kind == TYPE:
            return f"Is the problem about {domain.types[self.params[0]].noun}?"
        names = [domain.values[p].label for p in self.params]  # a lifted value's label is its noun
        if len(names) == 1:
            return f"Is it about {names[0]}?"
        return f"Is it about {', '.join(names[:-1])} and {names[-1]}?"


def covers(node: Node, constraint: Constraint) -> bool:
    """Is ``node`` part of ``constraint`` (a truthful "yes" to the node when the constraint
    is wanted): the constraint's own leaf, a type among its parameters, or a set of its values."""
    if node.constraint is not None:
        return node.constraint.key == constraint.key
    if node.kind == TYPE:
        return node.params[0] in constraint.function.params
    return node.param_set <= constraint.parameters


class ParsecTree:
    """All nodes of the PARSEC tree for one domain, built once."""

    def __init__(self, domain: Domain, nodes: list[Node]):
        self.domain = domain
        self.nodes = nodes
        self.root = nodes[0]
        self.leaves = [n for n in nodes if n.is_leaf]
        self.by_key = {n.constraint.key: n for n in self.leaves if n.constraint is not None}
        # Which types a node involves: a "no" to a type rules out every node that has it.
        self.node_types: list[frozenset[str]] = [
            frozenset(
                n.params if n.kind == TYPE else (domain.values[p].type for p in n.params)
            )
            for n in nodes
        ]

        # A type with a single value (every lifted type) asks the same thing twice:
        # "Is the problem about an angle?" / "Is it about an angle?". Pair them so that
        # one answer serves both.
        self.twin: dict[int, int] = {}
        for node in nodes:
            if node.kind == TYPE and len(domain.types[node.params[0]].values) == 1 and len(node.children) == 1:
                (value_node,) = node.children
                self.twin[node.id] = value_node.id
                self.twin[value_node.id] = node.id
        # What is derived from the tree once and reused across dialogues (node scores per
        # explanation, a query method's hypothesis model): owned by the tree, so it lives
        # and dies with it. Values are shared, so they are read-only.
        self._derived: dict[object, object] = {}

    def derived(self, key: object, build, valid=None):
        """``build()`` once per hashable ``key`` for this tree, then the same object;
        ``valid(kept)`` false builds it again (a key made from an ``id()`` that was reused)."""
        try:
            kept = self._derived[key]
            if valid is None or valid(kept):
                return kept
        except KeyError:
            pass
        if len(self._derived) > 1024:  # eval scores thousands of explanations: stay bounded
            self._derived = {k: v for k, v in self._derived.items() if not isinstance(k, tuple)}
        value = self._derived[key] = build()
        return value

    def leaf(self, key: str) -> Node:
        return self.by_key[key]

    def __len__(self) -> int:
        return len(self.nodes)

    @classmethod
    def build(cls, domain: Domain) -> "ParsecTree":
        """Algorithm 3 (CreatePARSECTree). A domain past ``MAX_CONSTRAINTS`` is refused
        (``DomainTooLarge``) before anything is built."""
        check_size(domain)
        nodes: list[Node] = []

        def add(kind: str, params: tuple[str, ...], level: int, constraint: Constraint | None = None) -> Node:
            node = Node(len(nodes), kind, params, constraint, level=level)
            nodes.append(node)
            return node

        def link(parent: Node, child: Node) -> None:
            parent.children.append(child)
            child.parents.append(parent)

        root = add(ROOT, (), 0)
        for fn in domain.functions:  # lines 5-8: zero-argument functions hang off the root
            if not fn.params:
                link(root, add(FUNCTION, (), 1, Constraint(fn, ())))
        prev_level: list[Node] = []
        for tname in domain.types:  # lines 10-13
            node = add(TYPE, (tname,), 1)
            link(root, node)
            prev_level.append(node)

        max_args = max((len(fn.params) for fn in domain.functions), default=0)
        order = domain.value_order()
        type_node = {n.params[0]: n for n in prev_level}
        for i in range(1, max_args + 1):  # lines 14-27
            combos: dict[frozenset[str], Node] = {}
            leaves_by_combo: dict[frozenset[str], list[Constraint]] = {}
            for fn in domain.functions:
                for positions in itertools.combinations(range(len(fn.params)), i):
                    pools = [domain.types[fn.params[p]].values for p in positions]
                    for assignment in itertools.product(*pools):
                        combo = frozenset(assignment)
                        if len(combo) < i:  # a value cannot fill two slots
                            continue
                        if combo not in combos:
                            combos[combo] = add(COMBO, tuple(sorted(combo, key=order)), i + 1)
                        if i == len(fn.params):
                            if fn.symmetric and list(assignment) != sorted(assignment, key=order):
                                continue
                            leaves_by_combo.setdefault(combo, []).append(Constraint(fn, tuple(assignment)))
            # Line 21's parents of a combination are its subsets one element smaller (or, at the
            # first level, its value's type): looked up directly rather than by testing every
            # node of the previous level, so building stays near-linear in the number of nodes
            # (a 200-object kitchen took minutes). Parents keep the previous level's order.
            position = {id(p): k for k, p in enumerate(prev_level)}
            previous = {p.param_set: p for p in prev_level if p.kind == COMBO}
            for combo, node in combos.items():
                if i == 1:
                    (value,) = combo
                    parents = [type_node[domain.values[value].type]]
                else:
                    parents = [previous[combo - {v}] for v in combo if combo - {v} in previous]
                for parent in sorted(parents, key=lambda p: position[id(p)]):
                    link(parent, node)
                for constraint in leaves_by_combo.get(combo, []):
                    link(node, add(LEAF, constraint.args, i + 2, constraint))
            prev_level = list(combos.values())
        return cls(domain, nodes)


# The most constraints (leaves) a domain may have. Time and memory grow with the number of
# nodes (about 1.4 per leaf): 500 objects in the kitchen domain's functions are ~760,000
# leaves, ~1.7 GB and about 30 CPU seconds to the first question (bench/domain_scaling.py);
# twice the objects would be four times that, past what a person waits for.
MAX_CONSTRAINTS = 1_000_000


def constraint_count(domain: Domain) -> int:
    """How many leaves the tree would have, at most (every argument choice of every function)."""
    total = 0
    for fn in domain.functions:
        count = 1
        for tname in fn.params:
            count *= max(1, len(domain.types[tname].values))
        total += count
    return total


def check_size(domain: Domain) -> None:
    count = constraint_count(domain)
    if count > MAX_CONSTRAINTS:
        raise DomainTooLarge(domain, count)


class DomainTooLarge(ParsecError, ValueError):
    """The domain names more possible constraints than a dialogue can weigh."""

    def __init__(self, domain: Domain, count: int):
        sizes = ", ".join(f"{len(t.values)} {name}" for name, t in domain.types.items() if not t.lifted)
        where = f"{domain.path}: " if domain.path else ""
        super().__init__(
            f"{where}the domain '{domain.name}' allows {count:,} possible constraints ({sizes}); "
            f"parsec-tui weighs at most {MAX_CONSTRAINTS:,} (about 550 objects with the kitchen "
            "domain's functions). Leave out the values no scene of this domain uses, or split it "
            "into one domain per kind of task.")


"""The PARSEC tree pane: types → combinations → constraints, expanded lazily (~1000 nodes).

Asked nodes carry ✓ / ✗, the current question is highlighted and revealed, and a strip
above the tree lists the best-ranked candidates the engine reports.
"""
from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import TYPE_CHECKING

from rich.text import Text
from textual.containers import Vertical
from textual.widgets import Static, Tree
from textual.widgets.tree import TreeNode

if TYPE_CHECKING:
    from parsec_tui.core.tree import Node

MARKS = {"yes": ("✓ ", "bold green"), "no": ("✗ ", "red"), "unsure": ("? ", "yellow")}


def walk(node: Node) -> Iterator[Node]:
    """Every node once (the tree is a DAG)."""
    seen: set[int] = set()
    stack = [node]
    while stack:
        current = stack.pop()
        if id(current) in seen:
            continue
        seen.add(id(current))
        yield current
        stack.extend(reversed(current.children))


def path_to(root: Node, target: Node) -> list[Node] | None:
    """One path of nodes from root to target (the tree is a DAG: a node has several parents)."""
    seen: set[int] = set()

    def search(node: Node) -> list[Node] | None:
        if node is target:
            return [node]
        if id(node) in seen:
            return None
        seen.add(id(node))
        for child in node.children:
            found = search(child)
            if found:
                return [node, *found]
        return None

    return search(root)


class ParsecTreeView(Tree):
    """A Tree whose data are core tree nodes; children are added when a node is expanded."""

    def __init__(self, **kwargs) -> None:
        super().__init__("PARSEC tree", **kwargs)
        self.show_root = False
        self.guide_depth = 2
        self.describe: Callable[[Node], str] = lambda node: str(node)
        self.marks: dict[int, str] = {}  # id(core node) -> yes | no | unsure
        self.current: Node | None = None
        self._current_view: TreeNode | None = None  # where the node in question is shown (revealed again on resize)
        self._views: dict[int, list[TreeNode]] = {}  # id(core node) -> where it is shown (DAG)
        self._populated: set[int] = set()

    # building ---------------------------------------------------------------
    def load(self, core_root: Node, describe: Callable[[Node], str]) -> None:
        self.describe = describe
        self.marks.clear()
        self.current = None
        self._current_view = None
        self._views.clear()
        self._populated.clear()
        self.clear()
        self.root.data = core_root
        self._populate(self.root)
        self.root.expand()

    def _label(self, core: Node) -> Text:
        text = Text()
        mark = self.marks.get(id(core))
        if mark in MARKS:
            symbol, style = MARKS[mark]
            text.append(symbol, style=style)
        style = "reverse bold" if core is self.current else ""
        text.append(self.describe(core), style=style)
        if mark == "no":
            text.stylize("dim")
        return text

    def _populate(self, view: TreeNode) -> None:
        core = view.data
        if core is None or id(core) in self._populated:
            return
        self._populated.add(id(core))
        for child in core.children:
            has_children = bool(child.children)
            node = view.add(self._label(child), data=child, allow_expand=has_children)
            self._views.setdefault(id(child), []).append(node)

    def on_tree_node_expanded(self, event: Tree.NodeExpanded) -> None:
        self._populate(event.node)

    # marking ------------------------------------------------------------------
    def _relabel(self, core: Node) -> None:
        for view in self._views.get(id(core), ()):
            view.set_label(self._label(core))

    def clear_marks(self) -> None:
        """A new dialogue: the last one's answers no longer apply."""
        marked, self.marks = list(self.marks), {}
        for key in marked:
            for view in self._views.get(key, ()):
                if view.data is not None:
                    view.set_label(self._label(view.data))

    def mark(self, core: Node, answer: str) -> None:
        self.marks[id(core)] = answer
        self._relabel(core)

    def show_current(self, core: Node | None) -> None:
        previous, self.current = self.current, core
        self._current_view = None
        if previous is not None:
            self._relabel(previous)
        if core is None:
            return
        path = path_to(self.root.data, core) or []
        view = self.root
        for step in path[1:]:
            self._populate(view)
            view.expand()
            view = next((v for v in self._views.get(id(step), ()) if v.parent is view), view)
        self._relabel(core)
        if view is not self.root:
            # Lines of just-expanded nodes exist only after the next layout.
            self._current_view = view
            self.call_after_refresh(self._reveal, view)

    def on_resize(self, event) -> None:
        # A reveal made before the pane's height settled (the candidates box above it grew
        # after the question came) left the node in question below the view, for good: a
        # snapshot test waited on it five minutes under load. Each new size reveals it again.
        if self._current_view is not None:
            self.call_after_refresh(self._reveal, self._current_view)

    def _reveal(self, view: TreeNode) -> None:
        # The tree rebuilds its lines lazily (on idle, or when read), and move_cursor reads the
        # node's line before that: run after a refresh but before the idle, it put the cursor
        # on line 0 with the node's old line (-1). Reading last_line builds them first.
        self.last_line
        self.move_cursor(view)
        self.scroll_to_node(view, animate=False)

    def marked(self) -> dict[str, str]:
        """describe(node) -> mark, for tests."""
        out = {}
        for core in walk(self.root.data):
            if id(core) in self.marks:
                out[self.describe(core)] = self.marks[id(core)]
        return out


class ParsecTreePane(Vertical):
    BORDER_TITLE = "PARSEC tree"

    def compose(self):
        yield Static("", id="candidates")
        yield ParsecTreeView(id="parsec-tree")

    @property
    def tree_view(self) -> ParsecTreeView:
        return self.query_one(ParsecTreeView)

    def show_candidates(self, lines: list[str]) -> None:
        box = self.query_one("#candidates", Static)
        if not lines:
            box.update("")
            box.display = False
            return
        box.display = True
        text = Text("Best candidates\n", style="bold")
        for i, line in enumerate(lines, 1):
            text.append(f" {i}. {line}\n")
        text.rstrip()
        box.update(text)

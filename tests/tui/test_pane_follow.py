"""The tree pane shows the node in question and the conversation its latest turn, whatever
order Textual's refreshes and idles come in (a snapshot test waited 300 s for either once,
on a loaded machine). Each test makes the late order happen on purpose; the layout after it
is waited for as a state (``wait_until``, a hang detector), never for a number of frames."""
from __future__ import annotations

from textual.app import App

from parsec_tui.core.tree import Node
from parsec_tui.tui.widgets.conversation import ConversationPane
from parsec_tui.tui.widgets.parsec_tree import ParsecTreeView

from .conftest import wait_until


def deep_tree(width: int = 6, depth: int = 3) -> tuple[Node, Node]:
    """A core tree ``width`` wide and ``depth`` deep; and its last leaf (far down the lines)."""
    ids = iter(range(10_000))
    root = Node(next(ids), "root", ())

    def grow(parent: Node, level: int) -> None:
        for i in range(width):
            child = Node(next(ids), "group" if level < depth else "leaf", (f"v{level}_{i}",), level=level)
            child.parents.append(parent)
            parent.children.append(child)
            if level < depth:
                grow(child, level + 1)

    grow(root, 1)
    leaf = root
    while leaf.children:
        leaf = leaf.children[-1]
    return root, leaf


def cursor_shown(tree: ParsecTreeView) -> bool:
    """The tree's cursor line is inside its view (a laid-out view: a height of 0 is not yet)."""
    height = tree.scrollable_content_region.height
    return bool(height) and tree.scroll_y <= tree.cursor_line < tree.scroll_y + height


async def loaded_deep_tree(tree, pilot):
    """``deep_tree`` loaded into ``tree``: its deepest leaf."""
    root, leaf = deep_tree()
    tree.load(root, lambda node: repr(node))
    await pilot.pause()
    return leaf


class TreeApp(App):
    def compose(self):
        yield ParsecTreeView(id="tree")


class ConversationApp(App):
    CSS = "ConversationPane { height: 8; }"

    def compose(self):
        yield ConversationPane(id="conversation")


async def test_the_cursor_reaches_a_node_just_expanded_before_the_tree_rebuilt_its_lines():
    app = TreeApp()
    async with app.run_test(size=(60, 12)) as pilot:
        tree = app.query_one(ParsecTreeView)
        leaf = await loaded_deep_tree(tree, pilot)
        tree.show_current(leaf)  # expands the path: the tree's lines are stale until rebuilt
        view = next(v for v in tree._views[id(leaf)])
        tree._reveal(view)  # what call_after_refresh runs, here before any idle rebuilt them
        assert tree.cursor_node is view

        await wait_until(pilot, lambda: cursor_shown(tree))
        assert tree.cursor_node is view


async def test_the_conversation_stays_on_its_latest_turn_when_a_turn_grows_after_it_was_followed():
    app = ConversationApp()
    async with app.run_test(size=(40, 20)) as pilot:
        pane = app.query_one(ConversationPane)
        for i in range(12):
            pane.add("robot", f"turn {i}")
        await wait_until(pilot, lambda: pane.max_scroll_y > 0 and pane.scroll_y == pane.max_scroll_y)
        before = pane.max_scroll_y
        last = pane.children[-1]
        last.update("a turn whose words now wrap over many lines of this narrow pane " * 3)
        # no add(), no resize: the pane's size is the same, only its content grew
        await wait_until(pilot, lambda: pane.max_scroll_y > before and pane.scroll_y == pane.max_scroll_y)


class ShrinkingTreeApp(App):
    CSS = "#above { height: 1; } #tree { height: 1fr; }"

    def compose(self):
        from textual.widgets import Static

        yield Static("", id="above")
        yield ParsecTreeView(id="tree")


async def test_the_node_in_question_is_shown_again_when_the_tree_pane_shrinks_after_its_reveal():
    # the tree pane's box of best candidates grows after the question came: the tree gets
    # shorter, and the node revealed at its bottom line was left below the view for good
    app = ShrinkingTreeApp()
    async with app.run_test(size=(60, 24)) as pilot:
        tree = app.query_one(ParsecTreeView)
        leaf = await loaded_deep_tree(tree, pilot)
        tree.show_current(leaf)
        await wait_until(pilot, lambda: cursor_shown(tree))
        tall = tree.scrollable_content_region.height
        app.query_one("#above").styles.height = 12
        await wait_until(pilot, lambda: tree.scrollable_content_region.height < tall)
        await wait_until(pilot, lambda: cursor_shown(tree))

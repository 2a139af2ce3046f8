"""Snapshots of the key screens (TEXTUAL_ANIMATIONS=none, no cursor blink) at the three
supported sizes: 80x24 (the conversation, the current question, the plan verdict with
before/now and the constraint list all readable), 120x40 and 200x50."""
from __future__ import annotations

import pytest

from .conftest import SIZE, drive, make_app, ready, settle, type_text

SIZES = [(80, 24), (120, 40), (200, 50)]


async def still(app, pilot) -> None:
    """Layout and scrolling done: the conversation shows its latest message."""
    from .conftest import wait_until

    conversation = app.repair.conversation
    tree = app.repair.tree_pane.tree_view

    def revealed() -> bool:
        """The tree shows the node in question (its reveal runs after a refresh, which on a
        loaded machine came after the picture was taken, or before it). A state, not a
        size: a tree the layout hides (80x24) has nothing to show, but one shown whose
        height is not laid out yet is not ready (a height of 0 passed it before)."""
        if tree.current is None or not app.repair.tree_pane.display:  # no question, or no tree (80x24)
            return True
        height = tree.scrollable_content_region.height
        if not height:
            return False
        node = tree.cursor_node
        return (node is not None and node.data is tree.current
                and tree.scroll_y <= tree.cursor_line < tree.scroll_y + height)

    for _ in range(3):
        await pilot.wait_for_scheduled_animations()
        await pilot.pause()
        await wait_until(pilot, lambda: conversation.scroll_y == conversation.max_scroll_y and revealed())


def test_start_screen(snap_compare):
    app = make_app("handoff")

    async def start(pilot):
        await settle(app, pilot, until=lambda a: ready(a) and a.repair.plan_pane.state == "failed")
        await still(app, pilot)

    assert snap_compare(app, run_before=start, terminal_size=SIZE)


@pytest.mark.parametrize("size", SIZES, ids=lambda s: f"{s[0]}x{s[1]}")
def test_a_second_round_with_a_constraint_and_a_question(snap_compare, size):
    """One constraint added that did not fix the skill, and the next explanation's first question."""
    from .test_flow import _wants

    app = make_app("cleaning")

    async def second_round(pilot):
        await drive(app, pilot, "you came too close to me", user=_wants(app, "upright(cup, angle)", angle=20.0))
        await type_text(app, pilot, "you came too close to me")
        await settle(app, pilot, until=lambda a: a.repair.phase == "asking")
        await still(app, pilot)

    assert snap_compare(app, run_before=second_round, terminal_size=size)


@pytest.mark.parametrize("size", [(80, 24), (200, 50)], ids=lambda s: f"{s[0]}x{s[1]}")
def test_success(snap_compare, size):
    app = make_app("handoff")

    async def repair(pilot):
        await drive(app, pilot, "you spilled my coffee")
        assert app.repair.phase == "done"
        await still(app, pilot)

    assert snap_compare(app, run_before=repair, terminal_size=size)

"""Snapshots of the key screens at one fixed size (TEXTUAL_ANIMATIONS=none, no cursor blink)."""
from __future__ import annotations

from .conftest import SIZE, drive, make_app, settle, type_text


def test_start_screen(snap_compare):
    app = make_app("handoff")

    async def ready(pilot):
        await settle(app, pilot, until=lambda a: a.phase == "explain" and a.plan_pane.state == "failed"
                     and a.scorer is not None)

    assert snap_compare(app, run_before=ready, terminal_size=SIZE)


def test_a_question(snap_compare):
    app = make_app("handoff")

    async def ask(pilot):
        await settle(app, pilot, until=lambda a: a.phase == "explain" and a.plan_pane.state == "failed")
        await type_text(app, pilot, "the cup tilted too much")
        await settle(app, pilot, until=lambda a: a.phase == "asking")

    assert snap_compare(app, run_before=ask, terminal_size=SIZE)


def test_success(snap_compare):
    app = make_app("handoff")

    async def repair(pilot):
        await drive(app, pilot, "you spilled my coffee")
        assert app.phase == "done"

    assert snap_compare(app, run_before=repair, terminal_size=SIZE)

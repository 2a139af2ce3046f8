"""At 80x24 the plan pane's before and now columns stay whole: a long metric name gives way."""
from __future__ import annotations

from textual.widgets import DataTable

from .conftest import drive, make_app

NARROW = (80, 24)


async def test_before_and_now_fit_at_80_columns():
    app = make_app("handoff")
    async with app.run_test(size=NARROW) as pilot:
        await drive(app, pilot, "you spilled my coffee")
        pane = app.repair.plan_pane
        pane.now.metrics.setdefault("closest distance from the robot arm to the person", pane.now.metrics[
            next(iter(pane.now.metrics))])  # a name longer than the pane
        pane.show(pane.before, pane.now)
        await pilot.pause()
        table = pane.query_one("#plan-metrics", DataTable)
        assert pane.compact
        used = sum(column.get_render_width(table) for column in table.columns.values())
        assert used <= pane.content_size.width
        names = [str(table.get_cell_at((row, 0))) for row in range(table.row_count)]
        assert any(name.endswith("…") for name in names)

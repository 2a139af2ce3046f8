"""At 80x24 the plan pane's before and now columns stay whole: a long metric name wraps in
its own column, and past a few lines ends in "…"."""
from __future__ import annotations

from textual.widgets import DataTable

from .conftest import drive, make_app

NARROW = (80, 24)


async def test_before_and_now_fit_at_80_columns_and_long_names_wrap():
    app = make_app("handoff")
    async with app.run_test(size=NARROW) as pilot:
        await drive(app, pilot, "you spilled my coffee")
        pane = app.repair.plan_pane
        first = next(iter(pane.now.metrics))
        wordy = "closest distance that the robot arm's wrist ever comes to the person's left shoulder"
        pane.now.metrics.setdefault(wordy, pane.now.metrics[first])  # longer than four lines of the pane
        pane.show(pane.before, pane.now)
        await pilot.pause()
        table = pane.query_one("#plan-metrics", DataTable)
        assert pane.compact
        used = sum(column.get_render_width(table) for column in table.columns.values())
        assert used <= pane.content_size.width
        names = {str(table.get_cell_at((row, 0))): table.ordered_rows[row].height for row in range(table.row_count)}
        cut = next(name for name in names if name.startswith("closest distance"))
        assert names[cut] == pane.NAME_LINES and cut.endswith("…")
        assert "\n" in cut and "wrist" in cut  # wrapped, not cut at the first line
        assert all(height == 1 for name, height in names.items() if "\n" not in name)

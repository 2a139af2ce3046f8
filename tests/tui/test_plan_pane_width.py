"""At 80x24 the plan pane's values stay whole, the plan in force's under the trained plan's in
one column: a long metric name wraps in the rest of the width, and past a few lines ends in "…"."""
from __future__ import annotations

from textual.widgets import DataTable

from .conftest import drive, make_app

NARROW = (80, 24)


async def test_before_and_now_fit_at_80_columns_and_long_names_wrap():
    app = make_app("handoff")
    async with app.run_test(size=NARROW) as pilot:
        wordy = "closest distance that the robot arm's wrist ever comes to the person's left shoulder"
        pane, table = await _shown_with(app, pilot, [wordy])  # longer than four lines of the pane
        assert pane.compact
        used = sum(column.get_render_width(table) for column in table.columns.values())
        assert used <= pane.content_size.width
        assert [str(c.label) for c in table.columns.values()] == ["metric", pane.STACKED_HEADER]
        rows = [(str(table.get_cell_at((row, 0))), str(table.get_cell_at((row, 1))), table.ordered_rows[row].height)
                for row in range(table.row_count)]
        cut = next(row for row in rows if row[0].startswith("closest distance"))
        assert cut[2] == pane.NAME_LINES and cut[0].endswith("…")
        assert "\n" in cut[0] and "wrist" in cut[0]  # wrapped, not cut at the first line
        # after a re-plan each value is the trained plan's, then the plan in force's under it
        for name, value, height in rows:
            before, now = value.split("\n")
            assert now.startswith("→ ") and height == max(2, name.count("\n") + 1)
        # the name keeps the width the values leave: at 80 columns more than the 8 cells of three columns
        assert table.columns[next(iter(table.columns))].width > 12


async def test_a_table_taller_than_its_room_leaves_its_scrollbar_the_columns_it_takes():
    # lamp_dinner at 80x24, four metrics with long names: the table scrolled, and its scrollbar
    # covered the end of the values' column ("before → no")
    app = make_app("handoff")
    async with app.run_test(size=NARROW) as pilot:
        pane, table = await _shown_with(
            app, pilot, [f"the share of the motion with the bowl above the lamp, number {n}" for n in range(6)])
        assert table.max_scroll_y > 0  # it scrolls
        used = sum(column.get_render_width(table) for column in table.columns.values())
        assert used + table.styles.scrollbar_size_vertical <= pane.content_size.width


async def _shown_with(app, pilot, names):
    """The plan pane and its metrics table after a re-plan, with ``names`` added as metrics of
    the plan in force (each the value of its first metric)."""
    await drive(app, pilot, "you spilled my coffee")
    pane = app.repair.plan_pane
    first = next(iter(pane.now.metrics))
    for name in names:
        pane.now.metrics.setdefault(name, pane.now.metrics[first])
    pane.show(pane.before, pane.now)
    await pilot.pause()
    return pane, pane.query_one("#plan-metrics", DataTable)

"""The plan pane: the verdict (planning… / works / still failing), before-vs-now metrics with
the intent's limit, and a plot of the intent metric over the motion.

"now" is always the plan in force (the last one that worked, when a re-plan failed): a
failed attempt is described in the verdict line, never shown as if it were the plan.
"""
from __future__ import annotations

import math

from rich.text import Text
from textual import events
from textual.containers import Vertical
from textual.widgets import DataTable, ProgressBar, Static
from textual_plotext import PlotextPlot

from ..plan_view import MetricCell, PlanSummary, Series

STATUS_STYLE = {"planning": "bold yellow", "success": "bold green", "failed": "bold red", "idle": "dim"}
STATUS_MARK = {"planning": "… ", "success": "✓ ", "failed": "✗ ", "idle": ""}
COLOURS = {"before": "orange", "now": "green", "limit": "red"}  # plotext's names
KEY_STYLES = {"before": "dark_orange", "now": "green", "limit": "red"}  # the same colours in Rich


def nice_ticks(low: float, high: float, count: int = 5) -> list[float]:
    """Evenly spaced round ticks (1, 2 or 5 times a power of ten) covering [low, high]."""
    if not (math.isfinite(low) and math.isfinite(high)) or high <= low:
        return [low]
    raw = (high - low) / max(count - 1, 1)
    power = 10 ** math.floor(math.log10(raw))
    step = next(m * power for m in (1, 2, 5, 10) if m * power >= raw)
    start = math.floor(low / step) * step
    ticks, value = [], start
    while value <= high + step * 1e-9:
        ticks.append(round(value, 10))
        value += step
    return ticks


def tick_label(value: float) -> str:
    return f"{value:g}"


class PlanPane(Vertical):
    BORDER_TITLE = "Plan"

    def compose(self):
        yield Static("", id="plan-status")
        yield ProgressBar(total=1.0, show_eta=False, show_percentage=True, id="plan-progress")
        metrics = DataTable(id="plan-metrics", cursor_type="none", show_cursor=False, zebra_stripes=False)
        metrics.can_focus = False  # display only: tab should not stop here
        yield metrics
        yield PlotextPlot(id="plan-plot")
        yield Static("", id="plan-key")  # the curves' colours, under the plot (a legend box covers the curve)

    COMPACT_BELOW = 44  # columns: narrower, the "needed" column goes (the verdict line says it)

    def on_mount(self) -> None:
        self.compact = False
        self.query_one("#plan-metrics", DataTable).add_columns("metric", "before", "now", "needed")
        self.query_one("#plan-progress").display = False
        self.before: PlanSummary | None = None
        self.now: PlanSummary | None = None
        self.state = "idle"
        self.status_text = ""
        self.set_status("idle", "waiting for the skill to run")

    def set_status(self, state: str, text: str) -> None:
        self.state = state
        self.status_text = text
        self.query_one("#plan-status", Static).update(
            Text(STATUS_MARK.get(state, "") + text, style=STATUS_STYLE.get(state, "")))
        bar = self.query_one("#plan-progress", ProgressBar)
        bar.display = state == "planning"
        if state == "planning":
            bar.update(progress=0.0)
        self._fit_plot()

    def set_progress(self, fraction: float) -> None:
        self.query_one("#plan-progress", ProgressBar).update(progress=max(0.0, min(1.0, fraction)))

    def show(self, before: PlanSummary | None, now: PlanSummary | None) -> None:
        """The trained skill's plan and the plan in force (None: not planned yet)."""
        self.before, self.now = before, now
        self._metrics()
        self._plot()
        self._fit_plot()

    PLOT_LINES = 6  # a plot lower than this shows no curve one can read

    def _fit_plot(self) -> None:
        """Hide the plot when what is above it leaves it too little room (80x24 with long
        names), and show it again when there is room. Counted from what the pane shows, not
        from its children's laid-out sizes, so one state always gives one screen."""
        width, height = self.content_size
        if width <= 0 or height <= 0:
            return  # not laid out yet: on_resize comes
        no_room = False
        if self.styles.height is not None and not self.styles.height.is_auto:  # else it grows to what it shows
            status = Text(STATUS_MARK.get(self.state, "") + self.status_text).wrap(self.app.console, width)
            table = self.query_one("#plan-metrics", DataTable)
            rows = sum(row.height for row in table.ordered_rows)
            table_lines = 1 + rows if rows else 0  # its header and rows, up to its max-height
            cap = table.styles.max_height
            if cap is not None and cap.is_cells:
                table_lines = min(table_lines, int(cap.value))
            above = len(status) + (self.state == "planning") + table_lines  # the progress bar while planning
            no_room = height - above - 1 < self.PLOT_LINES  # 1: the key line
        for name in ("#plan-plot", "#plan-key"):
            self.query_one(name).set_class(no_room, "-no-room")

    def reset(self) -> None:
        self.show(None, None)

    def on_resize(self, event: events.Resize) -> None:
        compact = event.size.width < self.COMPACT_BELOW
        if compact != self.compact:
            self.compact = compact
            table = self.query_one("#plan-metrics", DataTable)
            table.clear(columns=True)
            if not compact:
                table.add_columns("metric", "before", "now", "needed")
            self._metrics()
        elif compact:
            self._metrics()  # the metric names are fitted to the width
        self._fit_plot()

    def _metrics(self) -> None:
        table = self.query_one("#plan-metrics", DataTable)
        table.clear()
        names: list[str] = []
        limits: dict[str, str] = {}
        for summary in (self.before, self.now):
            if summary is None:
                continue
            limits.update(summary.limits)
            names += [name for name in summary.metrics if name not in names]
        rows = [(name, self._cell(self.before, name), self._cell(self.now, name)) for name in names]
        if self.compact:
            # narrow: "now" goes under "before" in one column, so the name keeps the rest of
            # the width (at 80x24 three columns left it 8 cells: "largest tilt of the paint …").
            # Every width given, none measured later (a table drawn before its idle update
            # showed "12°" for "12° ✓").
            values = [self._stacked(before, now) for _, before, now in rows]
            value_width = max([len(self.STACKED_HEADER), *(line.cell_len for v in values for line in v)])
            name_width = max(8, self.content_size.width - value_width - 2 * 2)  # 2 * 2: cell padding
            # more lines than the table's max-height: its scrollbar takes columns off the last
            # one ("before → no" at 80x24 on lamp_dinner's four metrics), so the names give them
            cap = table.styles.max_height
            lines = 1 + sum(max(len(self._wrapped(name, name_width)), len(value)) for (name, _, _), value
                            in zip(rows, values))
            if cap is not None and cap.is_cells and lines > int(cap.value):
                name_width = max(8, name_width - table.styles.scrollbar_size_vertical)
            table.clear(columns=True)
            table.add_column("metric", width=name_width)
            table.add_column(self.STACKED_HEADER, width=value_width)
            for (name, _, _), value in zip(rows, values):
                lines = self._wrapped(name, name_width)
                table.add_row(Text("\n").join(lines), Text("\n").join(value), height=max(len(lines), len(value)))
        else:
            for name, before, now in rows:
                table.add_row(Text(name), before, now, limits.get(name, ""))
        table.set_class(not names, "-empty")

    NAME_LINES = 4  # a longer name ends in "…" on its last line

    def _wrapped(self, name: str, width: int) -> list[Text]:
        lines = list(Text(name).wrap(self.app.console, width))
        if len(lines) > self.NAME_LINES:
            lines = lines[: self.NAME_LINES]
            lines[-1].append(" …")
            lines[-1].truncate(width, overflow="ellipsis")
        return lines

    STACKED_HEADER = "before → now"

    def _stacked(self, before: Text, now: Text) -> list[Text]:
        """A compact row's values: "before", then "→ now" under it once a re-plan is in force."""
        if self.now is None or self.now is self.before:
            return [before]
        return [before, Text("→ ", style="dim") + now]

    @staticmethod
    def _cell(summary: PlanSummary | None, name: str) -> Text:
        cell: MetricCell | None = summary.metrics.get(name) if summary is not None else None
        if cell is None:
            return Text("—", style="dim")
        style = {True: "green", False: "bold red"}.get(cell.ok, "") if cell.ok is not None else ""
        mark = {True: " ✓", False: " ✗"}.get(cell.ok, "") if cell.ok is not None else ""
        return Text(cell.text + mark, style=style)

    def _plot(self) -> None:
        widget = self.query_one("#plan-plot", PlotextPlot)
        plt = widget.plt
        plt.clear_data()
        plt.clear_figure()
        series: list[tuple[str, Series]] = []
        if self.before is not None and self.before.series is not None:
            series.append(("before", self.before.series))
        if self.now is not None and self.now.series is not None and self.now is not self.before:
            series.append(("now", self.now.series))
        widget.set_class(not series, "-empty")  # a class, not display=: the layout may hide it too
        key = self.query_one("#plan-key", Static)
        key.set_class(not series, "-empty")
        if not series:
            return
        first = series[0][1]
        xs = [t for _, s in series for t in s.times]
        ys = [v for _, s in series for v in s.values] + ([first.limit] if first.limit is not None else [])
        for label, s in series:  # colours named in the title: a legend box would cover the curve
            plt.plot(list(s.times), list(s.values), marker="braille", color=COLOURS[label])
        if first.limit is not None:
            plt.hline(first.limit, COLOURS["limit"])
        x_ticks = nice_ticks(min(xs), max(xs))
        y_ticks = nice_ticks(min(ys), max(ys), 4)
        plt.xticks(x_ticks, [tick_label(t) for t in x_ticks])
        plt.yticks(y_ticks, [tick_label(t) for t in y_ticks])
        plt.title(f"{first.name} ({first.unit}) over time (s)")
        words = Text()
        for label in [name for name, _ in series] + (["limit"] if first.limit is not None else []):
            words.append("━━ ", style=KEY_STYLES[label])
            words.append(f"{label}   ")
        key.update(words)
        widget.refresh()

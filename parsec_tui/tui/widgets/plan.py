"""The plan pane: status (planning… / works / still failing), before-vs-after metrics, a plot
of the intent metric over the trajectory (tilt, or distance to the person, against time)."""
from __future__ import annotations

from rich.text import Text
from textual.containers import Vertical
from textual.widgets import DataTable, ProgressBar, Static
from textual_plotext import PlotextPlot

from ..plan_view import PlanSummary, Series

STATUS_STYLE = {"planning": "bold yellow", "success": "bold green", "failed": "bold red", "idle": "dim"}


class PlanPane(Vertical):
    BORDER_TITLE = "Plan"

    def compose(self):
        yield Static("", id="plan-status")
        yield ProgressBar(total=1.0, show_eta=False, show_percentage=True, id="plan-progress")
        metrics = DataTable(id="plan-metrics", cursor_type="none", show_cursor=False)
        metrics.can_focus = False  # display only: tab should not stop here
        yield metrics
        yield PlotextPlot(id="plan-plot")

    def on_mount(self) -> None:
        self.query_one("#plan-metrics", DataTable).add_columns("metric", "before", "now")
        self.query_one("#plan-progress").display = False
        self.before: PlanSummary | None = None
        self.after: PlanSummary | None = None
        self.state = "idle"
        self.set_status("idle", "waiting for the skill to run")

    def set_status(self, state: str, text: str) -> None:
        self.state = state
        self.query_one("#plan-status", Static).update(Text(text, style=STATUS_STYLE.get(state, "")))
        bar = self.query_one("#plan-progress", ProgressBar)
        bar.display = state == "planning"
        if state == "planning":
            bar.update(progress=0.0)

    def set_progress(self, fraction: float) -> None:
        self.query_one("#plan-progress", ProgressBar).update(progress=max(0.0, min(1.0, fraction)))

    def show_result(self, summary: PlanSummary, baseline: bool) -> None:
        if baseline:
            self.before, self.after = summary, None
        else:
            self.after = summary
        self._metrics()
        self._plot()

    def reset(self) -> None:
        self.before = self.after = None
        self._metrics()
        self._plot()

    def _metrics(self) -> None:
        table = self.query_one("#plan-metrics", DataTable)
        table.clear()
        names: list[str] = []
        for summary in (self.before, self.after):
            for name in (summary.metrics if summary else {}):
                if name not in names:
                    names.append(name)
        for name in names:
            before = self.before.metrics.get(name, "—") if self.before else "—"
            after = self.after.metrics.get(name, "—") if self.after else "—"
            table.add_row(name, before, after)
        table.display = bool(names)

    def _plot(self) -> None:
        widget = self.query_one("#plan-plot", PlotextPlot)
        plt = widget.plt
        plt.clear_data()
        plt.clear_figure()
        series: list[tuple[str, Series]] = []
        if self.before and self.before.series:
            series.append(("before", self.before.series))
        if self.after and self.after.series:
            series.append(("now", self.after.series))
        widget.display = bool(series)
        if not series:
            return
        first = series[0][1]
        for label, s in series:
            plt.plot(list(s.times), list(s.values), label=label, marker="braille")
        if first.limit is not None:
            plt.hline(first.limit, "red")
        plt.title(f"{first.name} ({first.unit}) over time")
        plt.xlabel("t (s)")
        widget.refresh()

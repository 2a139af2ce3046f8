"""What ``eval`` shows on the terminal: a progress bar while it runs, then a table."""

from __future__ import annotations

import time
from contextlib import contextmanager

from rich import box
from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn
from rich.table import Table

from parsec_tui.evaluation.results import ScenarioResult

_STATUS_STYLE = {"holds": "bold green", "n.s.": "yellow", "no": "red", "contra": "bold red", "n/a": "dim"}
# Short verdicts so the table fits 80 columns; the report spells them out.
_SHORT = {"holds": "holds", "not significant": "n.s.", "does not hold": "no", "contradicted": "contra",
          "n/a": "n/a"}


@contextmanager
def progress_bar(total: int, console: Console, enabled: bool = True):
    """Yields ``advance(n)``: a live bar on a terminal, a line per 10% in a log."""
    if not enabled:
        yield lambda n: None
        return
    if not console.is_terminal:
        started, done, step = time.perf_counter(), [0, 0], max(total // 10, 1)

        def log(n: int) -> None:
            done[0] += n
            if done[0] // step > done[1] and done[0] < total:
                done[1] = done[0] // step
                console.print(f"eval: {done[0]}/{total} dialogues ({100 * done[0] / total:.0f}%), "
                              f"{time.perf_counter() - started:.0f} s", highlight=False)
        yield log
        return
    columns = (TextColumn("dialogues"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
               TextColumn("eta"), TimeRemainingColumn())
    with Progress(*columns, console=console, transient=True) as progress:
        task = progress.add_task("eval", total=total)
        yield lambda n: progress.advance(task, n)


def _status(text: str) -> str:
    return f"[{_STATUS_STYLE.get(text, '')}]{text}[/]"


def results_table(results: list[ScenarioResult]) -> Table:
    table = Table(title="Mean yes/no questions until every intended constraint is found (all rounds)",
                  box=box.SIMPLE_HEAD)
    for column, justify in (("task", "left"), ("method", "left"), ("combined", "right"),
                            ("high", "right"), ("low", "right"), ("found", "right"), ("repaired", "right"), ("rounds", "right"),
                            ("follow-ups", "right"), ("all questions", "right"), ("all, low", "right")):
        table.add_column(column, justify=justify)
    for k, r in enumerate(results):
        best = min(r.methods, key=lambda m: r.mean_questions(m) or 0.0)
        for i, m in enumerate(r.methods):
            def cell(x):
                return "–" if x is None else f"{x:.1f}"
            combined = cell(r.mean_questions(m))
            table.add_row(r.scenario if i == 0 else "", f"[bold]{m}[/]" if m == best else m,
                          f"[bold]{combined}[/]" if m == best else combined,
                          cell(r.mean_questions(m, "high")), cell(r.mean_questions(m, "low")),
                          f"{r.found_rate(m):.0%}",
                          "–" if r.repaired_rate(m) is None else f"{r.repaired_rate(m):.0%}", f"{r.mean_rounds(m):.2f}", f"{r.mean_followups(m):.2f}",
                          cell(r.mean_all_questions(m)), cell(r.mean_all_questions(m, "low")),
                          end_section=i == len(r.methods) - 1 and k < len(results) - 1)
    return table


def hypotheses_table(results: list[ScenarioResult]) -> Table:
    table = Table(title="H1 (tree-nlp < nlp, tree) and H2 (tree, tree-nlp < nlp), Tukey HSD α = 0.05",
                  box=box.SIMPLE_HEAD, pad_edge=False)
    for column in ("task", "bin", "ANOVA by explanation", "H1", "H2", "ANOVA by skill", "H1", "H2"):
        table.add_column(column, no_wrap=True)
    for r in results:
        for bin_name in ("low", "high", "combined"):
            e, s = r.analysis(bin_name, "by_explanation"), r.analysis(bin_name, "by_skill")
            table.add_row(r.scenario if bin_name == "low" else "", bin_name, e.anova.compact(),
                          _status(_SHORT[e.h1.status]), _status(_SHORT[e.h2.status]),
                          s.anova.compact(), _status(_SHORT[s.h1.status]), _status(_SHORT[s.h2.status]),
                          end_section=bin_name == "combined")
    return table

"""PNG plots in the style of the paper's Fig. 4 (per task: low / high / combined
explanation bins, mean questions per method) and Fig. 5 (per task: average by skill)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only; never open a window (eval runs headless)
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from parsec_tui.evaluation.results import BINS, ScenarioResult  # noqa: E402

METHOD_COLOURS = {"nlp": "#4c72b0", "tree": "#dd8452", "tree-nlp": "#55a868"}
_EXTRA_COLOURS = ["#c44e52", "#8172b3", "#937860", "#da8bc3", "#8c8c8c", "#ccb974", "#64b5cd"]


def method_colours(methods: list[str]) -> dict[str, str]:
    extra = iter(_EXTRA_COLOURS * 3)
    return {m: METHOD_COLOURS.get(m) or next(extra) for m in methods}


def _methods(results: list[ScenarioResult]) -> list[str]:
    seen: dict[str, None] = {}
    for r in results:
        seen.update(dict.fromkeys(r.methods))
    return list(seen)


LOG_FLOOR = 0.8  # bottom of the log axis (every dialogue asks at least one question)


def _bars(ax, groups: list[str], series: dict[str, tuple[list[float], list[float]]], colours) -> None:
    """Grouped bars: ``series[method] = (means per group, error per group)``.

    Log scale: nlp's vague-explanation means (~200) would flatten every other bar (~5-15)
    on a linear axis. Each bar carries its value at its foot; the lower error bar stops at the floor.
    """
    width = 0.8 / max(len(series), 1)
    x = np.arange(len(groups))
    for k, (method, (means, errors)) in enumerate(series.items()):
        offset = (k - (len(series) - 1) / 2) * width
        lower = [min(e, max(m - LOG_FLOOR, 0.0)) for m, e in zip(means, errors)]
        ax.bar(x + offset, means, width, yerr=[lower, errors], capsize=2, label=method,
               color=colours[method], edgecolor="black", linewidth=0.5, error_kw={"linewidth": 0.8})
        for xi, m in zip(x + offset, means):
            if m > LOG_FLOOR * 1.5:  # the value inside the bar's foot, clear of the error bars
                ax.text(xi, LOG_FLOOR * 1.08, f"{m:.0f}" if m >= 10 else f"{m:.1f}", ha="center",
                        va="bottom", fontsize=6.5, rotation=90, color="white", fontweight="bold")
    ax.set_xticks(x, groups)
    ax.set_yscale("log")
    ax.set_ylim(bottom=LOG_FLOOR)
    ax.grid(axis="y", alpha=0.3, which="both")


def plot_by_explanation(results: list[ScenarioResult], path: Path) -> Path:
    """Fig. 4: one panel per task; error bars are one standard deviation over the
    bin's explanations (each explanation = its mean over trials)."""  # noqa: D401
    methods = _methods(results)
    colours = method_colours(methods)
    fig, axes = plt.subplots(1, len(results), figsize=(4.2 * len(results), 3.8), squeeze=False)
    for ax, result in zip(axes[0], results):
        labels, series = [], {m: ([], []) for m in methods if m in result.methods}
        for bin_name in BINS:
            labels.append(f"{bin_name}\n(n={len(result.rows(bin_name))})")
            for m in series:
                values = result.by_explanation(m, bin_name)
                series[m][0].append(float(values.mean()) if values.size else 0.0)
                series[m][1].append(float(values.std(ddof=1)) if values.size > 1 else 0.0)
        _bars(ax, labels, series, colours)
        ax.set_title(result.title or result.scenario)
        ax.set_ylabel("yes/no questions, mean by explanation (log)")
    axes[0][0].legend(title="method", fontsize=8)
    fig.suptitle("Questions until the intended constraint is found, by explanation quality")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def plot_by_skill(results: list[ScenarioResult], path: Path) -> Path:
    """Fig. 5: per task, each method's mean over trials of the per-trial average over
    all explanations; error bars are one standard deviation over trials."""
    methods = _methods(results)
    colours = method_colours(methods)
    fig, ax = plt.subplots(figsize=(2.2 + 2.4 * len(results), 3.8))
    series: dict[str, tuple[list[float], list[float]]] = {m: ([], []) for m in methods}
    for result in results:
        for m in methods:
            values = result.by_skill(m) if m in result.methods else np.zeros(0)
            series[m][0].append(float(values.mean()) if values.size else 0.0)
            series[m][1].append(float(values.std(ddof=1)) if values.size > 1 else 0.0)
    _bars(ax, [r.title or r.scenario for r in results], series, colours)
    ax.set_ylabel("yes/no questions, mean by skill (log)")
    ax.set_title("Average by skill, all explanations")
    ax.legend(title="method", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path

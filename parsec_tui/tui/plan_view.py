"""What the TUI shows of a plan: plain words and formatted metrics, from the plan's data.

The metric rendering is driven by the metric's name: a few names have a label of their
own, any other name is shown by its unit suffix (``_deg`` degrees, ``_m`` centimetres,
``_m_s`` cm/s, ``_s`` seconds), so a metric a scenario adds shows without code here.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

from parsec_tui.core.units import number_apart

from .ports import MetricLimit, Plan


@dataclass(frozen=True)
class MetricView:
    label: str  # "largest cup tilt"
    unit: str  # the unit shown: "°", "cm", "cm/s", "s", ""
    factor: float  # SI -> shown
    series: str | None = None  # the key of its time series in ``Plan.samples``


# Labels of the planner's own metric names (planning.spec.METRICS) and their time series.
NAMED = {
    "max_cup_tilt_deg": MetricView("max cup tilt", "°", 1.0, "cup_tilt_deg"),
    "closest_to_person_m": MetricView("closest to person", "cm", 100.0, "distance_to_person_m"),
    "pour_offset_m": MetricView("pour off centre", "cm", 100.0, "offset_from_target_m"),
    "duration_s": MetricView("duration", "s", 1.0),
}
SUFFIXES = (("_m_s", "cm/s", 100.0), ("_deg", "°", 1.0), ("_m", "cm", 100.0), ("_s", "s", 1.0))
SERIES_NAMES = {
    "cup_tilt_deg": "cup tilt",
    "distance_to_person_m": "distance to the person",
    "offset_from_target_m": "cup off the target's centre",
}


Views = Mapping[str, tuple[str, str, float, "str | None"]]  # name -> (label, unit, factor, series)


def views_of(plan: Plan) -> Views:
    """The views the planner gives for the metrics it names after a scenario's intent
    (``PlanResult.metric_views``: "largest tilt of the cup"); plans without any have none."""
    views = getattr(plan, "metric_views", None)
    return views if isinstance(views, Mapping) else {}


def metric_view(name: str, views: Views | None = None) -> MetricView:
    if views and name in views:
        label, unit, factor, series = views[name]
        return MetricView(str(label), str(unit), float(factor), series)
    if name in NAMED:
        return NAMED[name]
    for suffix, unit, factor in SUFFIXES:
        if name.endswith(suffix):
            return MetricView(name[: -len(suffix)].replace("_", " "), unit, factor, name)
    return MetricView(name.replace("_", " "), "", 1.0, name)


def fmt(value: float, view: MetricView, beside: float | None = None) -> str:
    """``value`` (SI) as shown; ``beside``: the limit (SI) it is shown next to, which it then
    never prints as unless it is it ("39.6 cm" against "≥ 40 cm", not "40 cm")."""
    shown = value * view.factor
    decimals = 0 if abs(shown) >= 10 else 1
    text = number_apart(shown, None if beside is None else beside * view.factor, decimals)
    return f"{text}°" if view.unit == "°" else f"{text} {view.unit}".strip()


def limit_words(limit: MetricLimit, views: Views | None = None) -> str:
    """'≤ 25°', '≥ 30 cm'."""
    view = metric_view(limit.metric, views)
    if limit.at_most is not None:
        return f"≤ {fmt(limit.at_most, view)}"
    if limit.at_least is not None:
        return f"≥ {fmt(limit.at_least, view)}"
    return ""


@dataclass(frozen=True)
class Series:
    name: str  # "cup tilt"
    unit: str  # "°"
    times: Sequence[float]
    values: Sequence[float]
    limit: float | None = None  # the intent's bound, drawn as a line


@dataclass(frozen=True)
class MetricCell:
    text: str  # "62°"
    ok: bool | None  # against the intent's limit; None when the intent does not check it


@dataclass(frozen=True)
class PlanSummary:
    success: bool
    headline: str  # plain words: "the cup tilts up to 62° (at most 25° is acceptable)"
    metrics: dict[str, MetricCell] = field(default_factory=dict)  # label -> value
    limits: dict[str, str] = field(default_factory=dict)  # label -> "≤ 25°"
    fault: str | None = None  # no motion at all (infeasible, cancelled, a planner fault)
    series: Series | None = None


def summarize(plan: Plan, limits: Sequence[MetricLimit] = ()) -> PlanSummary:
    checks = {limit.metric: limit for limit in limits}
    views = views_of(plan)
    violations = list(plan.violations)
    if plan.success:
        headline = _metric_words(plan.metrics, limits, views) or "the skill works"
    elif violations and plan.solver_success:
        headline = "; ".join(violations[:2])  # a motion exists but breaks the intent or a constraint
    else:
        headline = plan.fault or "the planner found no motion"
    metrics: dict[str, MetricCell] = {}
    shown_limits: dict[str, str] = {}
    ordered = [name for name in checks if name in plan.metrics] + [n for n in plan.metrics if n not in checks]
    for name in ordered:
        view = metric_view(name, views)
        if view.label in metrics:  # another name of what a check measures ("upright(cup)" and
            continue  # the planner's own cup tilt): once, with the check's verdict
        value = float(plan.metrics[name])
        limit = checks.get(name)
        metrics[view.label] = MetricCell(fmt(value, view, _bound(limit)), _verdict(plan, name, value, limit))
        if limit is not None:
            shown_limits[view.label] = limit_words(limit, views)
    # a fault is no motion at all (infeasible, cancelled, a planner fault), not a motion that fails
    no_motion = not plan.success and not (plan.solver_success and violations)
    fault = (plan.fault or headline) if no_motion else None
    return PlanSummary(plan.success, headline, metrics, shown_limits, fault, _series(plan, limits, views))


def _verdict(plan: Plan, name: str, value: float, limit: MetricLimit | None) -> bool | None:
    """A check's mark: its number met or not; a check with no number to meet ("above(bowl,
    plate)" during the placing: its value is the offset it measures) by the planner's verdict
    on the motion (``failed_checks``), never by its value (that gave a false ✓); none unjudged."""
    if limit is None:
        return None
    if _bound(limit) is not None:
        return limit.holds(value)
    failed = getattr(plan, "failed_checks", None)
    if failed is None or not plan.solver_success:
        return None
    return name not in failed


def _metric_words(metrics: Mapping[str, float], limits: Sequence[MetricLimit], views: Views) -> str:
    """'largest cup tilt 11° (≤ 25°)' for each metric the intent checks."""
    parts = []
    for limit in limits:
        if limit.metric in metrics:
            view = metric_view(limit.metric, views)
            value = float(metrics[limit.metric])
            bound = limit_words(limit, views)  # none for a check with no number ("above(bowl, plate)")
            parts.append(f"{view.label} {fmt(value, view, _bound(limit))}" + (f" ({bound})" if bound else ""))
    return ", ".join(parts)


def _bound(limit: MetricLimit | None) -> float | None:
    if limit is None:
        return None
    return limit.at_most if limit.at_most is not None else limit.at_least


def _series(plan: Plan, limits: Sequence[MetricLimit], views: Views) -> Series | None:
    samples = plan.samples
    if "t" not in samples:
        return None
    for limit in limits:  # the intent's first plotted metric (tilt for handoff, distance for cleaning)
        view = metric_view(limit.metric, views)
        if view.series and view.series in samples:
            bound = _bound(limit)
            return Series(SERIES_NAMES.get(view.series, view.label), view.unit, list(samples["t"]),
                          [v * view.factor for v in samples[view.series]],
                          None if bound is None else bound * view.factor)
    return None

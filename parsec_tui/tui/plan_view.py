"""What the TUI shows of a planner result (an adapter: the planner's PlanResult stays theirs)."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Sequence


@dataclass(frozen=True)
class Series:
    name: str  # "tilt of the cup"
    unit: str  # "°"
    times: Sequence[float]
    values: Sequence[float]
    limit: float | None = None  # the intent's bound, drawn as a line


@dataclass(frozen=True)
class PlanSummary:
    success: bool
    headline: str  # plain words: "the cup tilted 44° — it would spill"
    metrics: dict[str, str] = field(default_factory=dict)  # name -> formatted value
    violations: tuple[str, ...] = ()
    fault: str | None = None  # the planner could not run (not: the plan failed)
    series: Series | None = None


# The planner's metric names -> (label, unit, SI-to-shown factor, series key in PlanResult.samples)
METRIC_VIEW = {
    "max_cup_tilt_deg": ("largest cup tilt", "°", 1.0, "cup_tilt_deg"),
    "closest_to_person_m": ("closest to the person", "cm", 100.0, "distance_to_person_m"),
    "pour_offset_m": ("pour off the target's centre", "cm", 100.0, "offset_from_target_m"),
    "duration_s": ("duration", "s", 1.0, None),
}
SERIES_NAMES = {
    "cup_tilt_deg": "cup tilt",
    "distance_to_person_m": "distance to the person",
    "offset_from_target_m": "cup off the target's centre",
}


def summarize(result: Any) -> PlanSummary:
    """Read a planning result duck-typed (parsec_tui.planning's PlanResult, or a test double)."""
    success = bool(getattr(result, "success", False))
    fault = getattr(result, "fault", None)
    violations = tuple(str(v) for v in (getattr(result, "violations", None) or ()))
    solver_ok = getattr(result, "solver_success", True)
    metrics_raw = dict(getattr(result, "metrics", None) or {})
    headline = getattr(result, "headline", None)
    if not headline:
        if success:
            headline = _intent_words(result, metrics_raw) or _metrics_words(metrics_raw) or "the skill works"
        elif violations and solver_ok:
            headline = "; ".join(violations[:2])  # a plan exists but breaks the intent or a constraint
        else:
            headline = str(fault or "the planner found no plan")
    # A "fault" for the UI is a plan that could not be made at all (infeasible, timeout,
    # cancelled, bad encoding); a plan that exists but still fails is not a fault.
    is_fault = (not success) and not (violations and solver_ok)
    views = views_of(result)
    metrics = {}
    for name, value in metrics_raw.items():
        label, unit, factor, _ = views.get(name, (name, "", 1.0, None))
        metrics[label] = _fmt(value, unit, factor)
    return PlanSummary(success, str(headline), metrics, violations,
                       str(fault) if (is_fault and fault) else None, _series(result))


def views_of(result: Any) -> dict[str, tuple]:
    """How each metric is shown: the planner says it for the metrics it names after a
    scenario's intent (``metric_views``); the fixed ones are known here."""
    return {**METRIC_VIEW, **dict(getattr(result, "metric_views", None) or {})}


def _intent_words(result: Any, metrics: dict[str, float]) -> str:
    """'largest cup tilt 11° (at most 25°)' for each metric the scenario's intent checks."""
    problem = getattr(result, "problem", None)
    checks = getattr(getattr(problem, "intent", None), "checks", ()) or ()
    views = views_of(result)
    parts = []
    for check in checks:
        name = getattr(check, "metric", "")
        if name in metrics and name in views:
            label, unit, factor, _ = views[name]
            limit, word = (check.at_most, "at most") if check.at_most is not None else (check.at_least, "at least")
            bound = f" ({word} {_fmt(limit, unit, factor)})" if limit is not None else ""
            parts.append(f"{label} {_fmt(metrics[name], unit, factor)}{bound}")
    return ", ".join(parts)


def _metrics_words(metrics: dict[str, float]) -> str:
    parts = []
    for name, value in metrics.items():
        if name in METRIC_VIEW:
            label, unit, factor, _ = METRIC_VIEW[name]
            parts.append(f"{label} {_fmt(value, unit, factor)}")
    return ", ".join(parts)


def _series(result: Any) -> Series | None:
    raw = getattr(result, "series", None)
    if raw is not None:  # a ready series (test doubles)
        try:
            return Series(str(raw.name), str(raw.unit), list(raw.times), list(raw.values), raw.limit)
        except (AttributeError, TypeError):
            return None
    samples = getattr(result, "samples", None) or {}
    if "t" not in samples:
        return None
    # The intent's first check picks the metric to plot (tilt for handoff, distance for cleaning).
    problem = getattr(result, "problem", None)
    checks = getattr(getattr(problem, "intent", None), "checks", ()) or ()
    views = views_of(result)
    for check in checks:
        view = views.get(getattr(check, "metric", ""))
        if view and view[3] in samples:
            label, unit, factor, key = view
            limit = check.at_most if check.at_most is not None else check.at_least
            return Series(SERIES_NAMES.get(key, label), unit, list(samples["t"]),
                          [v * factor for v in samples[key]],
                          None if limit is None else limit * factor)
    return None


def _fmt(value: Any, unit: str = "", factor: float = 1.0) -> str:
    if isinstance(value, (int, float)):
        shown = value * factor
        text = f"{shown:.0f}" if abs(shown) >= 10 else f"{shown:.1f}"
        return f"{text}°" if unit == "°" else f"{text} {unit}".strip()
    return str(value)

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


def summarize(result: Any) -> PlanSummary:
    """Read a planning result duck-typed (the planner's PlanResult)."""
    success = bool(getattr(result, "success", False))
    fault = getattr(result, "fault", None) or getattr(result, "fault_message", None)
    violations = tuple(str(v) for v in (getattr(result, "violations", None) or ()))
    headline = getattr(result, "headline", None) or getattr(result, "summary", None)
    if not headline:
        if fault:
            headline = str(fault)
        elif success:
            headline = "the skill works"
        else:
            headline = violations[0] if violations else "the skill still fails"
    metrics_raw = getattr(result, "metrics", None) or {}
    metrics = {str(k): _fmt(v) for k, v in dict(metrics_raw).items()}
    series = None
    raw = getattr(result, "series", None) or getattr(result, "intent_series", None)
    if raw is not None:
        try:
            series = Series(
                name=str(getattr(raw, "name", "intent metric")),
                unit=str(getattr(raw, "unit", "")),
                times=list(getattr(raw, "times")),
                values=list(getattr(raw, "values")),
                limit=getattr(raw, "limit", None),
            )
        except (AttributeError, TypeError):
            series = None
    return PlanSummary(success, str(headline), metrics, violations, str(fault) if fault else None, series)


def _fmt(value: Any) -> str:
    if isinstance(value, float):
        return f"{value:.3g}"
    return str(value)

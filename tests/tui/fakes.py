"""Stand-ins injected through ParsecApp's constructor (tests only; never shipped).

FakePlanner answers like a planner would for a scenario: the plan succeeds once every
intended constraint is active with a value at least as strict as intended, a distance
over 2 m is infeasible, and the intent metric is a short deterministic time series.
"""
from __future__ import annotations

import threading
from dataclasses import dataclass, field


@dataclass
class FakeSeries:
    name: str
    unit: str
    times: list[float]
    values: list[float]
    limit: float | None = None


@dataclass
class FakeResult:
    success: bool
    headline: str
    metrics: dict = field(default_factory=dict)
    violations: list = field(default_factory=list)
    fault: str | None = None
    series: FakeSeries | None = None


class FakePlanner:
    def __init__(self, scenario, delay: float = 0.0, fail_always: bool = False):
        self.scenario = scenario
        self.delay = delay
        self.fail_always = fail_always
        self.calls: list[list[str]] = []

    def plan(self, active, progress=None, cancelled=lambda: False):
        constraints = [a.constraint for a in active]
        self.calls.append([c.key for c in constraints])
        steps = 10
        for i in range(steps):
            if cancelled():
                return FakeResult(False, "cancelled")
            if progress:
                progress((i + 1) / steps)
            if self.delay:
                threading.Event().wait(self.delay / steps)
        keys = {c.key for c in constraints}
        for c in constraints:
            d = c.value("distance")
            if d is not None and d > 2.0:
                return FakeResult(False, f"no plan can {c.render(self.scenario.domain)}",
                                  violations=["infeasible"], metrics={"closest to Alex": "—"})
        intended = {c.key for c in self.scenario.intended}
        ok = intended <= keys and not self.fail_always
        top = 12.0 if ok else 44.0
        times = [i * 0.2 for i in range(21)]
        values = [top * (1 - abs(t - 2.0) / 2.0) for t in times]
        headline = "the cup stays within 12° of upright" if ok else "the cup tilted 44° — it would spill"
        return FakeResult(ok, headline, metrics={"max tilt": f"{top:.0f}°"},
                          violations=[] if ok else [headline],
                          series=FakeSeries("tilt", "°", times, values, 20.0))


def fake_planner_factory(**kwargs):
    return lambda scenario: FakePlanner(scenario, **kwargs)

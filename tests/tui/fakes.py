"""Stand-ins injected through ParsecApp's constructor (tests only; never shipped). They
implement the same ``tui.ports`` Protocols as the real objects (test_ports.py checks it).

FakePlanner answers like a planner would for a scenario: the plan succeeds once every
intended constraint is active, a distance over 2 m is infeasible (no motion), and the
tilt of the cup is a short deterministic time series. ``gate``: every plan with a
constraint waits for it (a plan held in progress, for tests of what happens meanwhile).
"""
from __future__ import annotations

import threading
from collections.abc import Callable, Sequence

from parsec_tui.core.domain import ActiveConstraint
from parsec_tui.core.grounding import Grounding
from parsec_tui.tui.planners import PlanHandle, PlanRecord
from parsec_tui.tui.ports import MetricLimit

LIMIT_DEG = 25.0


class FakePlanner:
    def __init__(self, scenario, delay: float = 0.0, fail_always: bool = False,
                 gate: threading.Event | None = None, raise_on_constraints: str | None = None,
                 measured: dict[str, float] | None = None):
        self.scenario = scenario
        self.measured = measured  # constraint key -> what every plan measures (None: no evidence)
        self.delay = delay
        self.fail_always = fail_always
        self.gate = gate
        self.raise_on_constraints = raise_on_constraints
        self.calls: list[list[str]] = []
        self.waiting = threading.Event()  # set while a plan waits at the gate
        self.closed = False

    def plan(self, active: Sequence[ActiveConstraint], *, progress: Callable[[float, str], None] | None = None,
             cancelled: Callable[[], bool] | None = None, seed_from_last: bool = True,
             remember: bool = True) -> PlanRecord:
        cancelled = cancelled or (lambda: False)
        constraints = [a.constraint for a in active]
        keys = [c.key for c in constraints]
        self.calls.append(keys)
        if constraints and self.raise_on_constraints:
            raise RuntimeError(self.raise_on_constraints)
        if constraints and self.gate is not None:
            self.waiting.set()
            while not self.gate.wait(0.01):
                if cancelled():
                    break
            self.waiting.clear()
        steps = 10
        for i in range(steps):
            if cancelled():
                return PlanRecord.failed(active, "Planning was cancelled.")
            if progress:
                progress((i + 1) / steps, "solving")
            if self.delay:
                threading.Event().wait(self.delay / steps)
        for c in constraints:
            d = c.value("distance")
            if d is not None and d > 2.0:
                return PlanRecord.failed(active, f"I could not find a motion that can {c.render(self.scenario.domain)}.")
        intended = {c.key for c in self.scenario.intended}
        ok = intended <= set(keys) and not self.fail_always
        top = 12.0 if ok else 44.0
        times = [i * 0.2 for i in range(21)]
        values = [top * (1 - abs(t - 2.0) / 2.0) for t in times]
        violations = [] if ok else [f"the cup tilts up to {top:.0f}° (at most {LIMIT_DEG:.0f}° is acceptable)"]
        return PlanRecord(ok, True, ok, 0.01, 0.01, {"max_cup_tilt_deg": top, "duration_s": 4.0}, violations,
                          [f"{k} [bound]" for k in keys], fault=None if ok else "The plan does not do what is needed.",
                          samples={"t": times, "cup_tilt_deg": values}, trajectory=PlanHandle(len(self.calls), 0))

    def grounding(self, plan: PlanRecord) -> Grounding | None:
        if self.measured is None or plan.trajectory is None:
            return None
        return FakeGrounding({**self.measured, "upright(cup, angle)": plan.metrics["max_cup_tilt_deg"]})

    def with_feasibility(self, baseline: PlanRecord, *, compute: bool, live: bool = True,
                         on_compute: Callable[[], None] | None = None, running: bool = False) -> Grounding | None:
        return self.grounding(baseline)

    def limits(self) -> tuple[MetricLimit, ...]:
        return (MetricLimit("max_cup_tilt_deg", at_most=LIMIT_DEG),)

    def take_notices(self) -> list[str]:
        return []

    def close(self) -> None:
        self.closed = True
        if self.gate is not None:
            self.gate.set()


class FakeGrounding:
    """Evidence of a failed plan that broke each listed constraint, with what it measured."""

    def __init__(self, measured: dict[str, float]):
        self.values = measured

    def violated(self, c) -> bool | None:
        return (c.key in self.values) if not c.lifted else None

    def measured(self, c) -> float | None:
        return self.values.get(c.key)

    def preview(self, c) -> str | None:
        return None

    def quantity(self, c) -> str | None:
        return {"upright": "largest tilt", "max_speed": "top speed"}.get(c.function.name, "closest distance")

    def noticed(self, c) -> str | None:
        return f"{self.quantity(c)} {self.values[c.key]:g}" if c.key in self.values else None


def fake_planner_factory(**kwargs):
    return lambda scenario: FakePlanner(scenario, **kwargs)


# ---------------------------------------------------------------------- a planner process with the fake in it

HOLD_ENV = "PARSEC_TEST_HOLD"  # a file: while it exists, plans with a constraint are held mid-solve
STUCK_ENV = "PARSEC_TEST_STUCK"  # set: a held plan ignores cancel (a solve stuck in C code)
SILENT_ENV = "PARSEC_TEST_SILENT"  # set: a held plan also stops the heartbeat (a hung process)


class HeldPlanner(FakePlanner):
    """The fake planner, held by a file instead of an Event (it runs in another process)."""

    def __init__(self, scenario, child):
        super().__init__(scenario)
        self.child = child

    def plan(self, active, *, progress=None, cancelled=None, seed_from_last=True, remember=True):
        import os
        from pathlib import Path

        hold = os.environ.get(HOLD_ENV)
        if active and hold and Path(hold).exists():
            if progress:
                progress(0.05, "held at the gate")
            if os.environ.get(SILENT_ENV):
                self.child.beating.clear()
            while Path(hold).exists():
                if cancelled and cancelled() and not os.environ.get(STUCK_ENV):
                    break
                threading.Event().wait(0.01)
        return super().plan(active, progress=progress, cancelled=cancelled, seed_from_last=seed_from_last,
                            remember=remember)


def fake_child(conn, scenario_path, log_level="info", prefetch=None):
    """A planner process's main (``ProcessPlanner(child=fake_child)``) serving HeldPlanner."""
    from parsec_tui.scenario import load_scenario
    from parsec_tui.tui.planner_process import Child, quiet_child

    quiet_child(log_level)
    child = Child(conn)

    def build():
        planner = HeldPlanner(load_scenario(scenario_path), child)
        return planner, planner.limits(), True, []

    child.run(build, prefetch)


class FakeEvidence:
    """A grounding with an answer for every method the session and the questioner call; its
    feasibility check is still being made until ``feasible`` has been asked twice."""

    feasibility = True

    def __init__(self):
        self.check: str | None = "running"
        self.feasible_asked = 0
        self.focused: list[str] = []

    def violated(self, c):
        return "cup" in c.key

    def measured(self, c):
        return 0.25

    def preview(self, c):
        return f"adding {c.key} would change the tilt" if self.check is None else "not checked yet"

    def movable(self, c):
        return True

    def feasible(self, c):
        self.feasible_asked += 1
        if self.feasible_asked >= 2:
            self.check = None  # the check is complete
        return None if self.check is not None else True

    def quantity(self, c):
        return "largest tilt from vertical"

    def noticed(self, c):
        return f"largest tilt from vertical 62° (focus: {', '.join(self.focused)})"

    def focus(self, constraints):
        self.focused = [c.key for c in constraints]

    def carried_with(self, value):
        self.carried_asked = getattr(self, "carried_asked", 0) + 1
        return frozenset({"arm", "gripper", "cup"}) if value in ("arm", "gripper", "cup") else frozenset()


NOTICE = "The feasibility check cached in /x/handoff-1.json is unusable (bad JSON); I ignore it and check again."


class EvidencePlanner(FakePlanner):
    def with_feasibility(self, baseline, *, compute, live=True, on_compute=None, running=False):
        from parsec_tui.planning.feasibility_cache import notice

        notice(NOTICE, once_per="/x/handoff-1.json")  # what a damaged cache file says, in the child
        return FakeEvidence()


def evidence_child(conn, scenario_path, log_level="info", prefetch=None):
    """A planner process whose evidence is ``FakeEvidence``."""
    from parsec_tui.scenario import load_scenario
    from parsec_tui.tui.planner_process import Child, quiet_child

    quiet_child(log_level)
    child = Child(conn)

    def build():
        planner = EvidencePlanner(load_scenario(scenario_path))
        return planner, planner.limits(), True, []

    child.run(build, prefetch)

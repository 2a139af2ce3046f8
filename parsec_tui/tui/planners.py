"""The planners the TUI can plan with (``ports.Planner``), and the feasibility check it
starts in the background.

``local_planner`` plans in the TUI's own process (pydrake imported in the step thread).
Every function here is called off the UI thread.
"""

from __future__ import annotations

import logging
import os
import signal
import subprocess
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from parsec_tui.errors import PlannerUnavailable
from parsec_tui.planning.plan_json import plan_to_json

from .ports import Cancelled, MetricLimit, Progress

if TYPE_CHECKING:
    from parsec_tui.core.domain import ActiveConstraint
    from parsec_tui.core.grounding import Grounding
    from parsec_tui.planning.planner import PlanningProblem, PlanResult
    from parsec_tui.planning.scenario_planner import ScenarioPlanner
    from parsec_tui.scenario import Scenario

log = logging.getLogger(__name__)

NO_FEASIBILITY_ENV = ("PARSEC_NO_FEASIBILITY", "PARSEC_NO_SCREEN")  # the second: its older name


def limits_of(problem: PlanningProblem) -> tuple[MetricLimit, ...]:
    """The scenario intent's checks, in SI units."""
    return tuple(MetricLimit(check.metric, check.at_most, check.at_least) for check in problem.intent.checks)


@dataclass(frozen=True)
class PlanHandle:
    """Where a plan's trajectory lives (a planner process keeps it; this process has no Drake)."""

    plan_id: int
    generation: int  # the planner process that made it (a restarted one has no such plan)


@dataclass
class PlanRecord:
    """A plan as plain data (``ports.Plan``), the fields of ``planning.PlanResult`` without Drake:
    what a planner process sends back, and what a planner that cannot start returns."""

    success: bool
    solver_success: bool
    intent_ok: bool
    solve_seconds: float
    verify_seconds: float
    metrics: dict[str, float]
    violations: list[str]
    constraints: list[str]
    fault: str | None = None
    samples: dict[str, list[float]] = field(default_factory=dict)
    solver_status: str = ""
    constraint_violations: int = 0
    trajectory: PlanHandle | None = None  # None when nothing was solved
    metric_views: dict[str, tuple[str, str, float, str | None]] = field(default_factory=dict)  # see plan_view
    moments: list[float | None] = field(default_factory=list)  # see PlanResult.moments
    clearance: float | None = None  # see PlanResult.clearance
    timed_out: bool = False  # see PlanResult.timed_out
    unmet_costs: list[str] = field(default_factory=list)  # see PlanResult.unmet_costs
    failed_checks: list[str] | None = None  # see PlanResult.failed_checks (None: not said, e.g. an older record)

    @classmethod
    def failed(cls, active: Sequence[ActiveConstraint], fault: str) -> PlanRecord:
        return cls(False, False, False, 0.0, 0.0, {}, [], [f"{a.key} [{a.mode}]" for a in active], fault=fault)

    def to_json(self) -> dict[str, object]:  # the same record as PlanResult.to_json
        return plan_to_json(self)


class UnavailablePlanner:
    """A planner that cannot start here (no pydrake, a scene it cannot build): every plan
    fails with the reason, so the dialogue still works and the session says why."""

    def __init__(self, reason: str) -> None:
        self.reason = reason

    def plan(self, active: Sequence[ActiveConstraint], *, progress: Progress | None = None,
             cancelled: Cancelled | None = None, seed_from_last: bool = True, remember: bool = True) -> PlanRecord:
        return PlanRecord.failed(active, f"I cannot plan here: {self.reason}")

    def grounding(self, plan: PlanRecord) -> Grounding | None:
        return None

    def with_feasibility(self, baseline: PlanRecord, *, compute: bool, live: bool = True,
                         on_compute: Callable[[], None] | None = None, running: bool = False) -> Grounding | None:
        return None

    def limits(self) -> tuple[MetricLimit, ...]:
        return ()

    def take_notices(self) -> list[str]:
        return []

    def close(self) -> None:
        return None


class LocalPlanner:
    """The scenario's Drake planner in this process (``planning.ScenarioPlanner``)."""

    def __init__(self, planner: ScenarioPlanner, checks: FeasibilityChecks | None = None) -> None:
        self.inner = planner
        self.checks = checks
        self._limits = limits_of(planner.problem)

    def plan(self, active: Sequence[ActiveConstraint], *, progress: Progress | None = None,
             cancelled: Cancelled | None = None, seed_from_last: bool = True, remember: bool = True) -> PlanResult:
        return self.inner.plan(active, progress=progress, cancelled=cancelled, seed_from_last=seed_from_last,
                               remember=remember)

    def grounding(self, plan: PlanResult) -> Grounding | None:
        return self.inner.grounding(plan)

    def with_feasibility(self, baseline: PlanResult, *, compute: bool, live: bool = True,
                         on_compute: Callable[[], None] | None = None, running: bool = False) -> Grounding | None:
        # a check this app started in another process is read as it grows
        running = running or (self.checks is not None and self.checks.running())
        return self.inner.with_feasibility(baseline, compute=compute, live=live, on_compute=on_compute,
                                           running=running)

    def limits(self) -> tuple[MetricLimit, ...]:
        return self._limits

    def take_notices(self) -> list[str]:
        from parsec_tui.planning.feasibility_cache import take_notices

        return take_notices()

    def close(self) -> None:
        return None


def local_planner(scenario: Scenario, checks: FeasibilityChecks | None = None) -> LocalPlanner:
    """Build the scenario's planner here (imports pydrake; ~1-3 s) and start the feasibility
    check in ``checks`` (when given)."""
    try:
        from parsec_tui.planning.scenario_planner import ScenarioPlanner
    except ImportError as exc:
        raise PlannerUnavailable(f"the planner cannot start: {exc}") from None
    planner = LocalPlanner(ScenarioPlanner.from_scenario(scenario), checks)
    if checks is not None:
        checks.start(scenario)
    return planner


class FeasibilityChecks:
    """The feasibility check (every candidate constraint re-planned once, cached on disk;
    20-60 s the first time) run in separate, niced processes while the person reads and
    types, so the dialogue can tell what the robot can and cannot do."""

    def __init__(self) -> None:
        self._processes: list[subprocess.Popen[bytes]] = []

    def start(self, scenario: Scenario, *, cached: bool | None = None) -> bool:
        """Start it for ``scenario`` unless it is cached or turned off ($PARSEC_NO_FEASIBILITY=1).
        ``cached``: whether the cache holds it, when known (looking it up imports the planner)."""
        if any(os.environ.get(name) for name in NO_FEASIBILITY_ENV):
            return False
        if cached is None:
            from parsec_tui.planning.feasibility_cache import load_cached

            cached = load_cached(scenario) is not None
        if cached:
            return False
        output = _log_file()  # what it prints (an error, a notice) goes to the log, never the TUI's terminal
        try:
            # its own process group: stop() ends it with its worker processes
            process = subprocess.Popen(
                [sys.executable, "-m", "parsec_tui.cli", "feasibility", str(scenario.path), "--quiet"],
                stdin=subprocess.DEVNULL, stdout=output, stderr=output, start_new_session=True,
                preexec_fn=lambda: os.nice(CHECK_NICE))  # the app's own plans and keys come first
        except OSError as exc:  # no check: the dialogue works without it, with more questions
            log.warning("cannot start the feasibility check: %s", exc)
            return False
        finally:
            if output is not subprocess.DEVNULL:
                output.close()
        self._processes.append(process)
        return True

    def running(self) -> bool:
        return any(process.poll() is None for process in self._processes)

    @property
    def pids(self) -> list[int]:
        """The checks' own process ids (each leads the process group of its workers)."""
        return [process.pid for process in self._processes]

    def stop(self) -> None:
        """End every check with its workers (their process group), and wait for them."""
        for process in self._processes:
            _signal_group(process, signal.SIGTERM)
        for process in self._processes:
            try:
                process.wait(timeout=STOP_GRACE_S)
            except subprocess.TimeoutExpired:
                _signal_group(process, signal.SIGKILL)
                process.wait()
            _signal_group(process, signal.SIGKILL)  # a worker that outlived its check
        self._processes.clear()


CHECK_NICE = 10  # the feasibility check's niceness (the TUI's planner process: planner_process.CHILD_NICE)
STOP_GRACE_S = 5.0  # a stopped check that has not ended by then is killed


def _signal_group(process: subprocess.Popen[bytes], sig: int) -> None:
    try:
        os.killpg(process.pid, sig)
    except (ProcessLookupError, PermissionError):
        pass


def _log_file():
    """The log file, opened for appending (the check's output goes there), or DEVNULL."""
    from parsec_tui import logs

    try:
        path = logs.log_path()
        path.parent.mkdir(parents=True, exist_ok=True)
        return open(path, "ab")  # noqa: SIM115 - handed to the child, closed once it has it
    except OSError:
        return subprocess.DEVNULL


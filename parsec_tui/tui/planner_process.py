"""The planner in its own process: the TUI never stalls while Drake holds the GIL, and a
planner that crashes or hangs cannot take the TUI with it.

``ProcessPlanner`` (a ``ports.Planner``) starts a child process that builds the scenario's
``PlanningProblem`` once and then answers requests over a pipe: plan (sending progress
back), the evidence of a plan for a dialogue (``RemoteGrounding`` asks the child, which
holds the trajectory), and the feasibility check. Plans come back as ``PlanRecord``s
(plain data: this process never imports pydrake); their trajectories stay in the child.

- Cancel: the child is asked to stop (the planner polls it inside SNOPT); a child that
  does not answer within ``CANCEL_GRACE_S`` is killed, and a new one starts when the next
  request comes. So esc stops even a stuck solve within about a second.
- Crash: a child that dies mid-request is reported in plain words (``PlannerCrashed``);
  the session keeps its last good plan and the next request starts a new child.
- Hang: the child sends a heartbeat twice a second from its own thread; one that sends
  nothing for ``hang_after_s`` is killed and reported the same way.
- A child that cannot start at all (no pydrake, a scene it cannot build) says why once;
  every plan then fails with that reason, and no new child is tried.
- Prefetch (the TUI's planner): as soon as its problem is built the child plans the
  trained skill and makes that plan's evidence, with the answers to what a first dialogue
  asks of every candidate (``Prefetch``), while the person reads and types. The session
  then asks for exactly that (``RepairSession.start``, then ``with_feasibility`` of its
  baseline) and gets it at once: the same calls with the same arguments, answered earlier,
  so the questions are the ones ``ask`` and ``run`` ask. ``EarlyPlanner`` starts the child
  with the app, before the scenario is even loaded in the TUI's process.
- Start cache: the child keeps what it prefetched on disk (``start_cache``), and the next
  start of the same scenario (same data, versions and feasibility check) answers those
  first calls from that file in this process, before the child is even up: the first
  question never waits for pydrake. The child still makes the plan, under the same
  number (``PREFETCHED_PLAN``), for everything the file does not answer.

Plans made by a child that was since restarted are gone with it: their evidence then
answers "unknown" (None), which the dialogue treats as no evidence.

The child is started with "spawn" (a fresh interpreter: no copy of the TUI's threads or
its Textual state), which imports the parent's ``__main__`` again: a script that starts
the TUI needs an ``if __name__ == "__main__":`` guard (the console script and
``python -m parsec_tui`` have one).
"""

from __future__ import annotations

import dataclasses
import logging
import multiprocessing
import os
import queue
import signal
import sys
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Protocol

from parsec_tui.core.grounding import carries_check
from parsec_tui.errors import PlanningFault, describe
from parsec_tui.logs import record

from .planners import NO_FEASIBILITY_ENV, FeasibilityChecks, PlanHandle, PlanRecord
from .ports import Cancelled, MetricLimit, Progress

if TYPE_CHECKING:
    from multiprocessing.connection import Connection
    from multiprocessing.process import BaseProcess

    from parsec_tui.core.domain import ActiveConstraint, Constraint
    from parsec_tui.core.grounding import Grounding
    from parsec_tui.planning.planner import PlanResult
    from parsec_tui.scenario import Scenario

    from .start_cache import StartEvidence

    Plan = PlanResult | PlanRecord  # what a child's planner returns

log = logging.getLogger(__name__)

ChildMain = Callable[["Connection", str, str, "Prefetch | None"], None]  # (conn, scenario path, log level, prefetch)
Answered = tuple[str, str, tuple[tuple[str, float], ...], object]  # (method, constraint key, its values, answer)


class ScenarioPath(Protocol):
    """All a planner process needs of its scenario before it is loaded here: where it is."""

    @property
    def path(self) -> Path: ...

CANCEL_GRACE_S = 0.5  # a cancelled plan that has not stopped by then is killed with its process
HEARTBEAT_S = 0.5
HANG_AFTER_S = 60.0  # no word from the child for this long (not even a heartbeat): it is stuck
START_GRACE_S = 300.0  # the same while a new child starts (a python and pydrake on a loaded machine)
CHILD_NICE = 5  # the person's keys come before the planner's sums (2 cores, shared)
# Where a child keeps what it prefetched: its first plan and its first evidence (the start
# cache's plan and evidence refer to them before the child has made them).
PREFETCHED_PLAN = 1
PREFETCHED_GROUNDING = 1


def tracker_running() -> None:
    """Start multiprocessing's resource tracker with a real stderr. It passes
    ``sys.stderr.fileno()`` to the tracker, and under Textual ``sys.stderr`` is Textual's
    capture (fileno -1), so starting a child from inside the app would fail with "bad
    value(s) in fds_to_keep"; the tracker gets /dev/null for the few ms it takes."""
    from multiprocessing import resource_tracker

    stderr = sys.stderr
    try:
        ok = stderr is not None and stderr.fileno() >= 0
    except (AttributeError, OSError, ValueError):
        ok = False
    if ok:
        resource_tracker.ensure_running()
        return
    with open(os.devnull, "w") as devnull:
        sys.stderr = devnull
        try:
            resource_tracker.ensure_running()
        finally:
            sys.stderr = stderr


class PlannerCrashed(PlanningFault):
    """The planner process died or stopped answering; the message says so in plain words."""


@dataclass(frozen=True)
class Prefetch:
    """What the child makes before it is asked (see the module docstring). ``checks``: the
    TUI starts the feasibility check in another process when it is not cached, so the
    evidence then reads it as it grows (``running``), as ``with_feasibility`` will ask."""

    checks: bool
    live: bool = True  # the TUI's session re-plans a proposal for its preview (RepairSession.live_previews)
    help: bool = True  # while a check is being made, check its likeliest candidates here between requests


# What a dialogue asks of every candidate on the trained skill's plan, answered in one
# message with the evidence (RemoteGrounding keeps them). ``violated``, ``measured``,
# ``quantity`` and ``noticed`` only matter for candidates the motion can change (the
# questioner asks ``movable`` first); ``preview`` may re-plan and is asked when needed.
# ``carried_with`` is asked of the candidates' values, not of a constraint: what the motion
# carries rigidly with each (the scene's, the same for every plan; the questioner weighs the
# leaves it makes one fix as one hypothesis, as ``run``'s does).
TABLE_METHODS = ("movable", "feasible")
TABLE_MOVABLE = ("violated", "measured", "quantity", "noticed", "at_ends")
CARRIED = "carried_with"


@dataclass(frozen=True)
class ChildReady:
    """What the child says once its planning problem is built."""

    limits: tuple[MetricLimit, ...]
    feasibility_cached: bool


class ProcessPlanner:
    """A scenario's planner in a child process (``ports.Planner``)."""

    def __init__(self, scenario: Scenario | ScenarioPath, *, checks: FeasibilityChecks | None = None,
                 hang_after_s: float = HANG_AFTER_S, child: ChildMain | None = None,
                 context: str = "spawn", prefetch: bool = False, help_check: bool = True) -> None:
        """``child(conn, scenario_path, log_level, prefetch)`` is the child's main (default:
        ``serve``; tests give one that crashes or hangs on purpose). ``prefetch``: the child
        plans the trained skill and makes its evidence before it is asked (the TUI's
        session asks for them first; another first plan would find them made, a waste).
        ``help_check``: while a feasibility check is being made, the child checks its
        likeliest candidates between requests (``feasibility.CheckHelper``)."""
        self.help_check = help_check
        self.scenario = scenario
        self.checks = checks
        self.prefetch = prefetch
        self.hang_after_s = hang_after_s
        self._child_main = child or serve
        self._context = multiprocessing.get_context(context)
        self._lock = threading.Lock()  # one request at a time (the step thread; close from the UI thread)
        self._process: BaseProcess | None = None
        self._conn: Connection | None = None
        self._ready: ChildReady | None = None
        self._unavailable: str | None = None  # the child could not start: why (never retried)
        self._generation = 0
        self._requests = 0
        self._closed = False
        self._notices: list[str] = []  # what the child said the person should hear of, not handed out yet
        self._start: StartEvidence | None = None  # the start cache's answers for the first child's first calls
        self._start_looked = False
        self._start_given = False  # its evidence was handed out (once; then the child answers)
        self.carried: dict[str, frozenset[str]] = {}  # value -> what the motion carries with it (the scene's)
        self._check_started = False  # the feasibility check was started (by this planner, once)
        self._spawn()  # starts now: pydrake loads while the person reads the first screen

    @classmethod
    def start(cls, scenario: Scenario, checks: FeasibilityChecks | None = None) -> ProcessPlanner:
        return cls(scenario, checks=checks, prefetch=True)

    # ------------------------------------------------------------------ the child
    @property
    def pid(self) -> int | None:
        return self._process.pid if self._process is not None else None

    def _spawn(self) -> None:
        tracker_running()
        parent, child = self._context.Pipe()
        level = logging.getLevelName(logging.getLogger("parsec_tui").getEffectiveLevel()).lower()
        prefetch = None
        if self.prefetch and self._generation == 0:  # a restarted child: the session has its baseline
            checks = self.checks is not None and not any(os.environ.get(name) for name in NO_FEASIBILITY_ENV)
            prefetch = Prefetch(checks, help=self.help_check)
        process = self._context.Process(target=self._child_main,
                                        args=(child, str(self.scenario.path), level, prefetch),
                                        name="parsec-planner", daemon=True)
        process.start()
        child.close()
        self._generation += 1
        self._process, self._conn, self._ready = process, parent, None

    def _kill(self) -> None:
        process, conn = self._process, self._conn
        self._process = self._conn = None
        self._ready = None
        if process is not None and process.is_alive():
            process.kill()
        if process is not None:
            process.join(timeout=5)
        if conn is not None:
            conn.close()

    def _ensure(self, cancelled: Cancelled) -> ChildReady | None:
        """A child that is up (started now if the last one was killed); None if it cannot start."""
        if self._unavailable is not None or self._closed:
            return None
        if self._process is None:
            self._spawn()
        if self._ready is None:
            reply = self._wait(None, cancelled=cancelled, starting=True)
            if isinstance(reply, str):  # the child could not build the problem: why, in words
                self._unavailable = reply
                self._kill()
                return None
            if reply is None:  # cancelled while it started
                return None
            assert isinstance(reply, ChildReady)
            self._ready = reply
            if not reply.feasibility_cached:
                self._check_needed()
        return self._ready

    def _check_needed(self) -> None:
        """No complete feasibility check is cached: start one (once), as soon as that is
        known (the start cache's look-up reads it before the child is up, ~1.5 s sooner)."""
        if self.checks is not None and not self._check_started:
            self._check_started = True
            self.checks.start(self.scenario, cached=False)

    def _wait(self, request: int | None, *, cancelled: Cancelled | None = None, progress: Progress | None = None,
              on_event: Callable[[], None] | None = None, starting: bool = False) -> object:
        """The child's answer to ``request`` (or its ready message when ``starting``).

        Returns None when cancelled (the child is stopped); raises ``PlannerCrashed``."""
        conn, process = self._conn, self._process
        assert conn is not None and process is not None
        heard = time.monotonic()
        silence = max(self.hang_after_s, START_GRACE_S) if starting else self.hang_after_s
        cancel_sent: float | None = None
        while True:
            try:
                has_message = conn.poll(0.05)
            except (OSError, EOFError):
                has_message = False
                if self._closed:
                    return None
                self._crashed("its process ended")
            if has_message:
                try:
                    message = conn.recv()
                except (EOFError, OSError):
                    if self._closed:
                        return None
                    self._crashed("its process ended")
                heard = time.monotonic()
                kind = message[0]
                if kind == "beat":
                    pass
                elif kind == "ready" and starting:
                    return message[1]
                elif kind == "unavailable" and starting:
                    return message[1]
                elif kind == "progress" and message[1] == request and progress is not None:
                    progress(message[2], message[3])
                elif kind == "event" and message[1] == request and on_event is not None:
                    on_event()
                elif kind == "notice":
                    self._notices.append(message[1])
                elif kind == "result" and message[1] == request:
                    return message[2]
                elif kind == "error" and message[1] == request:
                    raise PlanningFault(message[2])
                continue
            if self._closed:
                return None
            if not process.is_alive():
                self._crashed(f"its process ended (exit code {process.exitcode})")
            now = time.monotonic()
            if cancelled is not None and cancelled():
                if cancel_sent is None:
                    cancel_sent = now
                    try:
                        conn.send(("cancel",))
                    except (OSError, BrokenPipeError):
                        pass
                elif now - cancel_sent > CANCEL_GRACE_S:
                    log.info("the planner did not stop within %.1f s of cancel: killed", CANCEL_GRACE_S)
                    self._kill()
                    return None
            if now - heard > silence:
                self._crashed(f"it gave no sign of life for {silence:.0f} s", hung=True)

    def _crashed(self, what: str, hung: bool = False) -> None:
        self._kill()
        if hung:
            text = (f"The planner stopped answering ({what}), so I stopped it; it starts again with the next "
                    "plan. The plan shown is still the one in force; F5 plans again.")
        else:
            text = (f"The planner stopped unexpectedly ({what}); it starts again with the next plan. The plan "
                    "shown is still the one in force; F5 plans again.")
        log.warning("planner process: %s", what)
        raise PlannerCrashed(text)

    def _ask(self, what: str, *args: object, cancelled: Cancelled | None = None, progress: Progress | None = None,
             on_event: Callable[[], None] | None = None) -> object:
        """Send a request and wait for its result: None when cancelled or the child cannot start."""
        with self._lock:
            if self._ensure(cancelled or (lambda: False)) is None:
                return None
            self._requests += 1
            request = self._requests
            assert self._conn is not None
            try:
                self._conn.send((what, request, *args))
            except (OSError, BrokenPipeError):
                self._crashed("its process ended")
            value = self._wait(request, cancelled=cancelled, progress=progress, on_event=on_event)
            if isinstance(value, PlanRecord) and value.trajectory is not None:  # which child holds it
                value.trajectory = PlanHandle(value.trajectory.plan_id, self._generation)
            return value

    # ------------------------------------------------------------------ the start cache
    def _started(self) -> StartEvidence | None:
        """The start cache's plan and evidence for the first child's prefetch, looked up once
        (at the session's first plan); None when there is none for the data as it is now, or
        the child will not make the same (no prefetch, a restarted child, a check to be made)."""
        if self._start_looked:
            return self._start
        self._start_looked = True
        if not self.prefetch or self._generation != 1 or self._unavailable is not None or self._closed:
            return None
        if getattr(self.scenario, "doc", None) is None:  # only its path is known: no key without its data
            return None
        checks_on = self.checks is not None and not any(os.environ.get(name) for name in NO_FEASIBILITY_ENV)
        try:
            from . import start_cache

            if checks_on and self.checks.running():
                return None  # a check is being made: the evidence changes as it grows
            self._start, complete = start_cache.lookup(self.scenario, live=True, checks=checks_on)
        except Exception as exc:  # the cache only saves time: without it the child answers
            record(log, "start cache", exc, logging.WARNING)
            self._start = None
            return None
        if checks_on and not complete:  # its verdicts come sooner the sooner it starts
            self._check_needed()
        return self._start

    def _started_handle(self) -> PlanHandle:
        return PlanHandle(PREFETCHED_PLAN, 1)

    # ------------------------------------------------------------------ ports.Planner
    def plan(self, active: Sequence[ActiveConstraint], *, progress: Progress | None = None,
             cancelled: Cancelled | None = None, seed_from_last: bool = True, remember: bool = True) -> PlanRecord:
        if not active and not seed_from_last and remember and not self._start_looked:
            started = self._started()  # the session's first plan: the trained skill, as prefetched
            if started is not None:
                return dataclasses.replace(started.plan, trajectory=self._started_handle())
        self._start_looked = True  # another plan first: the child's prefetch is no longer what the file says
        value = self._ask("plan", list(active), seed_from_last, remember, cancelled=cancelled, progress=progress)
        if isinstance(value, PlanRecord):
            return value
        if self._unavailable is not None:
            return PlanRecord.failed(active, f"I cannot plan here: {self._unavailable}")
        return PlanRecord.failed(active, "Planning was cancelled.")

    def grounding(self, plan: PlanRecord) -> RemoteGrounding | None:
        handle = plan.trajectory
        if handle is None or handle.generation != self._generation:
            return None
        value = self._ask("grounding", handle.plan_id)
        return RemoteGrounding(self, value, handle.generation, False) if isinstance(value, int) else None

    def with_feasibility(self, baseline: PlanRecord, *, compute: bool, live: bool = True,
                         on_compute: Callable[[], None] | None = None, running: bool = False
                         ) -> RemoteGrounding | None:
        handle = baseline.trajectory
        if handle is None or handle.generation != self._generation:
            return None
        running = running or (self.checks is not None and self.checks.running())  # read as it grows
        started = self._start
        if (started is not None and not self._start_given and handle == self._started_handle()
                and handle.generation == self._generation and not compute and live and not running):
            self._start_given = True  # answered once, as the child would have (then it is the child's)
            grounding = RemoteGrounding(self, PREFETCHED_GROUNDING, handle.generation, started.has_check)
            grounding.know(started.answers)
            grounding.settled = True
            return grounding
        value = self._ask("feasibility", handle.plan_id, compute, live, running, on_event=on_compute)
        if not isinstance(value, tuple):
            return None
        grounding_id, has_check, answers = value
        grounding = RemoteGrounding(self, grounding_id, handle.generation, bool(has_check))
        grounding.know(answers)
        if running and not compute and getattr(self.scenario, "domain", None) is not None:
            from parsec_tui.planning.feasibility_cache import RunningCheck

            grounding.check = RunningCheck(self.scenario)  # its verdicts and focus: the files, read here
        return grounding

    def limits(self) -> tuple[MetricLimit, ...]:
        if self._ready is not None:
            return self._ready.limits
        return self._start.limits if self._start is not None else ()

    def take_notices(self) -> list[str]:
        """The child's notices and this process's own (the caches it read: a damaged file)."""
        out, self._notices = self._notices, []
        for name in ("parsec_tui.planning.feasibility_cache", "parsec_tui.tui.start_cache",
                     "parsec_tui.core.wordnet_store"):
            module = sys.modules.get(name)  # not loaded here: nothing to say
            if module is not None:
                out += [text for text in module.take_notices() if text not in out]
        return out

    def close(self) -> None:
        """Stop the child now (quit, restart): it holds nothing worth waiting for."""
        self._closed = True
        self._kill()

    def ask_evidence(self, generation: int, grounding_id: int, method: str,
                     constraint: Constraint | str) -> tuple[object, bool]:
        """One question to a grounding in the child: (the answer, is it settled). None, not
        settled: unknown for now (its child is gone, or it failed)."""
        if generation != self._generation or self._closed or self._process is None:
            return None, False
        try:
            value = self._ask("ask", grounding_id, method, constraint)
        except PlanningFault as exc:  # no evidence, not an error: the dialogue goes on without it
            record(log, f"evidence {method}", exc, logging.WARNING)
            return None, False
        if isinstance(value, tuple) and len(value) == 2 and isinstance(value[1], bool):
            return value[0], value[1]
        return None, False

    def tell_focus(self, generation: int, grounding_id: int, constraints: list[Constraint]) -> None:
        """Pass the dialogue's focus to a grounding in the child (nothing when its child is gone)."""
        if generation != self._generation or self._closed or self._process is None:
            return
        try:
            self._ask("focus", grounding_id, constraints)
        except PlanningFault as exc:  # a focus is a hint: without it the check keeps its own order
            record(log, "evidence focus", exc, logging.WARNING)


@dataclass(frozen=True)
class _Located:
    path: Path


class EarlyPlanner:
    """The TUI's planner factory (``ports.PlannerFactory``) with its first child started at
    once, with the app: pydrake loads and the trained skill is planned while Textual starts
    and the scenario loads in this process. The factory hands that child to the scenario
    it was started for; any other scenario (or a restart) gets a new one."""

    def __init__(self, scenario_path: str | Path, checks: FeasibilityChecks | None = None) -> None:
        from parsec_tui.scenario import resolve_path

        self.checks = checks
        self._early: ProcessPlanner | None = None
        try:
            self._early = ProcessPlanner(_Located(resolve_path(scenario_path)), checks=checks, prefetch=True)
        except Exception as exc:  # no file there, or no process: the screen says why when it loads it
            record(log, "early planner process", exc, logging.INFO)

    def __call__(self, scenario: Scenario) -> ProcessPlanner:
        early, self._early = self._early, None
        if early is not None and Path(early.scenario.path) == Path(scenario.path):
            early.scenario = scenario
            return early
        if early is not None:
            early.close()
        return ProcessPlanner.start(scenario, self.checks)

    def close(self) -> None:
        """Stop a child no scenario took (quit before the scenario loaded)."""
        early, self._early = self._early, None
        if early is not None:
            early.close()


class RemoteGrounding:
    """The evidence of a plan the child holds (``core.grounding.Grounding`` and the optional
    methods the session and the questioner call: ``quantity``, ``noticed``, ``focus``), asked
    over the pipe. Answers are kept here, since a dialogue asks about the same leaves again,
    but only once they are settled: while a feasibility check is still being made,
    ``feasible`` and ``preview`` change as its verdicts arrive, so they are asked again."""

    def __init__(self, planner: ProcessPlanner, grounding_id: int, generation: int, feasibility: bool) -> None:
        self.planner = planner
        self.grounding_id = grounding_id
        self.generation = generation
        self.feasibility = feasibility  # does it carry the feasibility check (the session records it)
        self._answers: dict[tuple[str, str, tuple[tuple[str, float], ...]], object] = {}
        self.asked = 0  # questions that went to the child (the rest were known)
        self.known_ahead = 0  # answers that came with the evidence
        self.settled = False  # known to have no check being made (the start cache's): a focus tells nothing
        # a check being made for this plan (the one with nothing added): ``feasible`` and the
        # focus go to its files from here, as the child's grounding reads and writes them
        # (``feasibility_cache.RunningCheck``), not over the pipe: a first dialogue asks
        # ``feasible`` of every leaf, ~450 requests, each stopping the child's candidate in
        # progress, before it can say its focus
        self.check = None

    def know(self, answers: Sequence[Answered]) -> None:
        """Settled answers the child sent with the evidence (the prefetched table)."""
        self.known_ahead = len(answers)
        for method, key, lifted, value in answers:
            if method == CARRIED:  # the scene's: every grounding of this planner reads it
                self.planner.carried[key] = frozenset(value or ())
            else:
                self._answers[(method, key, tuple(lifted))] = value

    def _ask(self, method: str, constraint: Constraint) -> object:
        key = (method, constraint.key, constraint.lifted)
        if key in self._answers:
            return self._answers[key]
        self.asked += 1
        value, settled = self.planner.ask_evidence(self.generation, self.grounding_id, method, constraint)
        if settled:
            self._answers[key] = value
        return value

    def violated(self, constraint: Constraint) -> bool | None:
        value = self._ask("violated", constraint)
        return value if isinstance(value, bool) else None

    def measured(self, constraint: Constraint) -> float | None:
        value = self._ask("measured", constraint)
        return float(value) if isinstance(value, (int, float)) and not isinstance(value, bool) else None

    def preview(self, constraint: Constraint) -> str | None:
        value = self._ask("preview", constraint)
        return value if isinstance(value, str) else None

    def movable(self, constraint: Constraint) -> bool | None:
        value = self._ask("movable", constraint)
        return value if isinstance(value, bool) else None

    def feasible(self, constraint: Constraint) -> bool | None:
        if self.check is not None:
            return self.check.feasible(constraint, self.planner.scenario.domain)
        value = self._ask("feasible", constraint)
        return value if isinstance(value, bool) else None

    def quantity(self, constraint: Constraint) -> str | None:
        """What ``measured`` is, in words ("closest distance"), for saying what a change did."""
        value = self._ask("quantity", constraint)
        return value if isinstance(value, str) else None

    def noticed(self, constraint: Constraint) -> str | None:
        """What the plan measured for ``constraint``, in words ("largest tilt from vertical 62°")."""
        value = self._ask("noticed", constraint)
        return value if isinstance(value, str) else None

    def at_ends(self, constraint: Constraint) -> tuple[float, float, float] | None:
        """Where the task itself puts the held thing (``PlanGrounding.at_ends``)."""
        value = self._ask("at_ends", constraint)
        if isinstance(value, (list, tuple)) and len(value) == 3 and all(isinstance(x, (int, float)) for x in value):
            return tuple(float(x) for x in value)
        return None

    def carried_with(self, value: str) -> frozenset[str]:
        """The values the motion carries rigidly with ``value`` (the held thing, the hand
        holding it: ``PlanningWorld.carried_with``). The scene's, so known once for all the
        planner's groundings: from the prefetched table or the start cache, else asked."""
        known = self.planner.carried.get(value)
        if known is not None:
            return known
        self.asked += 1
        answer, settled = self.planner.ask_evidence(self.generation, self.grounding_id, CARRIED, value)
        carried = frozenset(answer) if isinstance(answer, (list, tuple, set, frozenset)) else frozenset()
        if settled:
            self.planner.carried[value] = carried
        return carried

    def focus(self, constraints: list[Constraint]) -> None:
        """The candidates the dialogue looks at, best first (a running check plans them next)."""
        if self.check is not None:
            self.check.focus([c.key for c in constraints])
        elif not self.settled:  # else no check reads it, and the child need not be asked (nor waited for)
            self.planner.tell_focus(self.generation, self.grounding_id, list(constraints))


# ---------------------------------------------------------------------- the child's side

# What a child's grounding answers about one constraint (RemoteGrounding's methods, focus apart).
EVIDENCE_METHODS = ("violated", "measured", "preview", "movable", "feasible", "quantity", "noticed", "at_ends",
                    CARRIED)
CHANGING = ("feasible", "preview")  # answers that change while a feasibility check is being made


class Planning(Protocol):
    """What the child plans with (``planning.ScenarioPlanner``; a fake in tests)."""

    def plan(self, active: Sequence[ActiveConstraint], *, progress: Progress | None = None,
             cancelled: Cancelled | None = None, seed_from_last: bool = True, remember: bool = True) -> Plan: ...

    def grounding(self, plan: Plan) -> Grounding | None: ...

    def with_feasibility(self, baseline: Plan, *, compute: bool, live: bool = True,
                         on_compute: Callable[[], None] | None = None, running: bool = False
                         ) -> Grounding | None: ...


# The planner, the intent's limits, is the check cached, and the candidates a dialogue asks
# about (the scenario tree's leaves: what the prefetched table answers for).
Built = tuple[Planning, tuple[MetricLimit, ...], bool, Sequence["Constraint"]]
class Helper(Protocol):
    """Checks one candidate of a check being made (``planning.feasibility.CheckHelper``)."""

    def step(self, cancelled: Cancelled | None = None) -> bool: ...


# What a prefetch made: the trained skill's plan, does its evidence carry the check, the
# table of answers, are they settled (no check being made).
Prefetched = tuple["Plan", bool, list[Answered], bool]


def serve(conn: Connection, scenario_path: str, log_level: str = "info", prefetch: Prefetch | None = None) -> None:
    """The child's main: build the scenario's problem once, then answer requests until the pipe closes."""
    quiet_child(log_level)
    Child(conn).run(lambda: build_real(scenario_path), prefetch, keep=keep_start)


def keep_start(planner: Planning, limits: tuple[MetricLimit, ...], live: bool,
               make: Callable[[], Prefetched | None]) -> None:
    """Prefetch with ``make`` and keep what it made in the start cache, when it is what the
    next start will ask for: settled (no check being made), a plan that did not run out of
    time, and the key the same before and after (a check that completed meanwhile changes it)."""
    from . import start_cache

    scenario = getattr(planner, "scenario", None)
    try:
        before = start_cache.key(scenario, live) if scenario is not None else None
    except Exception as exc:  # the cache only saves time
        record(log, "start cache key", exc, logging.WARNING)
        before = None
    made = make()
    if before is None or made is None:
        return
    baseline, has_check, answers, settled = made
    if not settled or baseline.trajectory is None or getattr(baseline, "timed_out", False):
        return
    try:
        if start_cache.key(scenario, live) == before:
            start_cache.store(scenario, before, start_cache.StartEvidence(
                record_of(baseline, None), tuple(limits), has_check, tuple(answers)))
    except Exception as exc:  # the cache only saves time: the next start waits for the planner
        record(log, "start cache", exc, logging.WARNING)


def build_real(scenario_path: str) -> Built:
    from parsec_tui.core.tree import ParsecTree
    from parsec_tui.planning.feasibility_cache import load_cached
    from parsec_tui.planning.scenario_planner import ScenarioPlanner
    from parsec_tui.scenario import load_scenario

    scenario = load_scenario(scenario_path)
    planner = ScenarioPlanner.from_scenario(scenario)
    limits = tuple(MetricLimit(c.metric, c.at_most, c.at_least) for c in planner.problem.intent.checks)
    leaves = [leaf.constraint for leaf in ParsecTree.build(scenario.domain).leaves if leaf.constraint is not None]
    return planner, limits, load_cached(scenario) is not None, leaves


def quiet_child(log_level: str) -> None:
    """The child draws nothing on the TUI's terminal: its output goes to /dev/null, its log
    to the one log file; ctrl+c is the TUI's, and the person's keys come first."""
    devnull = os.open(os.devnull, os.O_RDWR)
    for fd in (0, 1, 2):
        os.dup2(devnull, fd)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        os.nice(CHILD_NICE)
    except OSError:
        pass
    from parsec_tui import logs

    try:
        logs.setup(log_level)
    except ValueError:
        logs.setup(None)


class Child:
    """The child's side of the pipe: a heartbeat from the start, one reader (so a cancel
    reaches a plan while it solves), and the requests answered in order."""

    def __init__(self, conn: Connection) -> None:
        self.conn = conn
        self._sending = threading.Lock()
        self.beating = threading.Event()  # cleared: no more heartbeats (tests of a hung child)
        self.beating.set()
        self.cancel = threading.Event()
        self.requests: queue.SimpleQueue[tuple[object, ...] | None] = queue.SimpleQueue()
        threading.Thread(target=self._beat, name="planner-heartbeat", daemon=True).start()

    def send(self, message: tuple[object, ...]) -> None:
        with self._sending:
            self.conn.send(message)

    def _beat(self) -> None:  # importing pydrake and building the problem take a while: from the start
        while self.beating.is_set():
            try:
                self.send(("beat",))
            except (OSError, ValueError):
                return
            time.sleep(HEARTBEAT_S)

    def _read(self) -> None:
        try:
            while True:
                message = self.conn.recv()
                if message[0] == "cancel":
                    self.cancel.set()
                else:
                    self.requests.put(message)
        except (EOFError, OSError):
            self.requests.put(None)

    def run(self, build: Callable[[], Built], prefetch: Prefetch | None = None,
            keep: Callable[[Planning, tuple[MetricLimit, ...], bool, Callable[[], Prefetched | None]], None]
            | None = None) -> None:
        """``keep(planner, limits, live, make)``: prefetches with ``make`` and keeps what it made
        (``keep_start``: the start cache; only the real planner's child keeps it)."""
        try:
            planner, limits, cached, candidates = build()
        except ImportError as exc:
            self.send(("unavailable", f"the planner cannot start: {exc}"))
            return
        except Exception as exc:  # a scene it cannot build: said once, in the person's words
            record(log, "planner process start", exc, logging.WARNING)
            self.send(("unavailable", describe(exc)))
            return
        threading.Thread(target=self._read, name="planner-reader", daemon=True).start()
        self.send(("ready", ChildReady(limits, cached)))
        server = Server(planner, self)
        if prefetch is not None:
            def make() -> Prefetched | None:
                return server.prefetch(candidates, running=prefetch.checks and not cached, live=prefetch.live,
                                       help=prefetch.help)

            try:
                if keep is not None:
                    keep(planner, limits, prefetch.live, make)
                else:
                    make()
            except Exception as exc:  # nothing made ahead: each request is answered when it comes
                record(log, "planner process prefetch", exc, logging.WARNING)
        server.loop()


# The helper starts a candidate only once no request has come for this long: a dialogue asks
# its questions a few milliseconds apart, and each one would stop the candidate just started
# (its work lost, and the question waiting for the solver to notice).
HELP_QUIET_S = 0.25


class Server:
    """The child's requests, answered one at a time; plans and their evidence kept by number."""

    def __init__(self, planner: Planning, child: Child) -> None:
        self.planner = planner
        self.child = child
        self.plans: dict[int, Plan] = {}
        self.groundings: dict[int, Grounding] = {}
        self.baseline: Plan | None = None  # the prefetched plan of the trained skill, until asked for
        # (plan id, compute, live, running) -> (grounding id, has a check, answers): prefetched evidence
        self.evidence: dict[tuple[int, bool, bool, bool], tuple[int, bool, list[Answered]]] = {}
        self.helper: Helper | None = None  # checks candidates of a check being made, between requests
        self.clock = time.monotonic  # how long the requests have been quiet (HELP_QUIET_S)

    def prefetch(self, candidates: Sequence[Constraint], *, running: bool, live: bool,
                 help: bool = False) -> Prefetched | None:
        """Plan the trained skill and make its evidence as ``RepairSession`` will ask for them
        (``start``: no constraint, from scratch; then ``with_feasibility(compute=False)``),
        kept as ``PREFETCHED_PLAN`` and ``PREFETCHED_GROUNDING``. What was made, or None."""
        assert not self.plans and not self.groundings, "prefetch comes first"
        baseline = self.planner.plan([], seed_from_last=False)
        self.baseline = baseline
        self.plans[PREFETCHED_PLAN] = baseline
        if baseline.trajectory is None:
            return None
        grounding = self.planner.with_feasibility(baseline, compute=False, live=live, running=running)
        grounding_id = self._keep(grounding)
        if grounding_id is None:
            return None
        assert grounding_id == PREFETCHED_GROUNDING
        has_check = carries_check(grounding)
        answers = table(grounding, candidates)
        self.evidence[(PREFETCHED_PLAN, False, live, running)] = (grounding_id, has_check, answers)
        settled = getattr(grounding, "check", None) is None
        helper = getattr(self.planner, "check_helper", None)
        if help and not settled and callable(helper):  # a check is being made: help it while idle
            self.helper = helper(baseline, grounding)  # the evidence's measurements, shared
        return baseline, has_check, answers, settled

    def loop(self) -> None:
        answered = self.clock() - HELP_QUIET_S  # when the last request was answered
        while True:
            if self.helper is not None and self.child.requests.empty():
                quiet = self.clock() - answered
                if quiet >= HELP_QUIET_S:
                    self._help()
                    continue
                try:  # a dialogue asking its questions: the next one comes before a candidate would end
                    message = self.child.requests.get(timeout=HELP_QUIET_S - quiet)
                except queue.Empty:
                    continue
            else:
                message = self.child.requests.get()
            if message is None:
                return
            what, request, *args = message
            try:
                value = getattr(self, f"do_{what}")(request, *args)
            except Exception as exc:  # a fault in one request: said in words, the child carries on
                record(log, f"planner process {what}", exc, logging.WARNING)
                self.send_notices()
                self.child.send(("error", request, describe(exc)))
                answered = self.clock()
                continue
            self.send_notices()  # before the result: the parent has them when the request ends
            self.child.send(("result", request, value))
            answered = self.clock()

    def _help(self) -> None:
        """One candidate of the check being made, stopped as soon as a request comes."""
        assert self.helper is not None
        try:
            more = self.helper.step(cancelled=lambda: not self.child.requests.empty())
        except Exception as exc:  # the check process checks it instead
            record(log, "planner process check helper", exc, logging.WARNING)
            more = False
        if not more:
            self.helper = None

    def send_notices(self) -> None:
        """The feasibility cache's notices (a damaged file, a folder it cannot write): they
        are for the person, who sees the TUI, not this process's (silenced) terminal."""
        cache = sys.modules.get("parsec_tui.planning.feasibility_cache")  # not loaded: nothing to say
        for text in cache.take_notices() if cache is not None else ():
            self.child.send(("notice", text))

    def do_plan(self, request: int, active: list[ActiveConstraint], seed_from_last: bool,
                remember: bool = True) -> PlanRecord:
        if self.baseline is not None and not active and not seed_from_last and remember:
            baseline, self.baseline = self.baseline, None  # asked for once, as prefetched
            plan_id = next(i for i, plan in self.plans.items() if plan is baseline)
            return record_of(baseline, PlanHandle(plan_id, 0) if baseline.trajectory is not None else None)
        self.baseline = None  # another plan came first: the prefetched one is no longer what [] gives
        self.child.cancel.clear()
        result = self.planner.plan(active, progress=lambda f, text: self.child.send(("progress", request, f, text)),
                                   cancelled=self.child.cancel.is_set, seed_from_last=seed_from_last,
                                   remember=remember)
        plan_id = len(self.plans) + 1
        self.plans[plan_id] = result
        return record_of(result, PlanHandle(plan_id, 0) if result.trajectory is not None else None)

    def do_grounding(self, request: int, plan_id: int) -> int | None:
        plan = self.plans.get(plan_id)
        return self._keep(self.planner.grounding(plan) if plan is not None else None)

    def do_feasibility(self, request: int, plan_id: int, compute: bool, live: bool,
                       running: bool) -> tuple[int, bool] | None:
        plan = self.plans.get(plan_id)
        if plan is None:
            return None
        made = self.evidence.pop((plan_id, compute, live, running), None)
        if made is not None:
            return made
        grounding = self.planner.with_feasibility(plan, compute=compute, live=live, running=running,
                                                  on_compute=lambda: self.child.send(("event", request)))
        kept = self._keep(grounding)
        return None if kept is None else (kept, carries_check(grounding), [])

    def do_ask(self, request: int, grounding_id: int, method: str,
               constraint: Constraint | str) -> tuple[object, bool]:
        """(the answer, is it settled); an optional method the grounding lacks answers None.
        ``constraint``: a value's name for ``carried_with``."""
        grounding = self.groundings.get(grounding_id)
        answer = getattr(grounding, method, None) if method in EVIDENCE_METHODS else None
        if not callable(answer):
            return None, True
        value = answer(constraint)  # may read the check's latest verdicts, and find it complete
        if method == CARRIED:
            value = sorted(value or ())
        return value, method not in CHANGING or getattr(grounding, "check", None) is None

    def do_focus(self, request: int, grounding_id: int, constraints: list[Constraint]) -> None:
        focus = getattr(self.groundings.get(grounding_id), "focus", None)
        if callable(focus):
            focus(constraints)

    def _keep(self, grounding: Grounding | None) -> int | None:
        if grounding is None:
            return None
        grounding_id = len(self.groundings) + 1
        self.groundings[grounding_id] = grounding
        return grounding_id


def table(grounding: Grounding, candidates: Sequence[Constraint]) -> list[Answered]:
    """The settled answers of ``grounding`` to what a dialogue asks of each candidate."""
    settled = getattr(grounding, "check", None) is None  # else feasible() changes as the check grows
    out: list[Answered] = []
    for c in candidates:
        for method in TABLE_METHODS:
            if method in CHANGING and not settled:
                continue
            answer = getattr(grounding, method, None)
            if callable(answer):
                out.append((method, c.key, c.lifted, answer(c)))
        movable = getattr(grounding, "movable", None)
        if callable(movable) and movable(c) is False:
            continue
        for method in TABLE_MOVABLE:
            answer = getattr(grounding, method, None)
            if callable(answer):
                out.append((method, c.key, c.lifted, answer(c)))
    carried = getattr(grounding, CARRIED, None)
    if callable(carried):
        for value in dict.fromkeys(v for c in candidates for v in c.args):  # each value once, in order
            out.append((CARRIED, value, (), sorted(carried(value))))
    return out


def record_of(plan: Plan, handle: PlanHandle | None) -> PlanRecord:
    """A plan as plain data (its trajectory stays in this process)."""
    return PlanRecord(plan.success, plan.solver_success, plan.intent_ok, plan.solve_seconds, plan.verify_seconds,
                      dict(plan.metrics), list(plan.violations), list(plan.constraints), fault=plan.fault,
                      samples={k: list(v) for k, v in plan.samples.items()}, solver_status=plan.solver_status,
                      constraint_violations=plan.constraint_violations, trajectory=handle,
                      metric_views=dict(getattr(plan, "metric_views", None) or {}),
                      clearance=getattr(plan, "clearance", None),
                      moments=list(getattr(plan, "moments", None) or []),
                      timed_out=bool(getattr(plan, "timed_out", False)),
                      unmet_costs=list(getattr(plan, "unmet_costs", None) or []),
                      failed_checks=getattr(plan, "failed_checks", None))

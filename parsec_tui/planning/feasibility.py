"""The feasibility check: re-plan the skill with each candidate constraint, before any question.

A constraint the robot cannot satisfy while still doing its skill (keep the cup upright
while pouring, keep the gripper over a vase out of reach) is no repair the person can
want, whatever the words say; one it can satisfy is shown with its consequence ("the
offset becomes 8 cm; it was 49 cm"). The dialogue reads both through
``PlanGrounding.feasible`` / ``PlanGrounding.preview``.

Only candidates the failed plan may violate are checked (one it already satisfies is
no fix either, and the grounding says so without planning). A candidate whose limit is
still unknown is planned with the mildest limit a person might ask for that the failed
plan breaks: if even that is impossible, every stricter one is too.

Checking a scenario plans ~100-170 candidates (20-60 s on one core), so the result is
cached on disk (``feasibility_cache``, keyed by the data and the declared versions that
decide it) and computed in a separate process (``parsec-tui feasibility SCENARIO``) so
that it never blocks a UI. Its workers build the plant and the failed plan once: one
builds them and forks the others (``_worker``), and that process itself needs no Drake.
"""

from __future__ import annotations

import contextlib
import logging
import math
import os
import time
from dataclasses import asdict
from typing import Any

from parsec_tui.core.grounding import THRESHOLD_RANGE, violation_probability
from parsec_tui.core.domain import ActiveConstraint
from parsec_tui.planning.feasibility_cache import MILD, Verdict, load_cached, save
from parsec_tui.logs import record

log = logging.getLogger(__name__)



def mild_limit(constraint, domain, measured: float | None, worst: str) -> Any:
    """``constraint`` with the mildest plausible limit the failed plan breaks, or None
    when it has no single lifted value or nothing was measured: 10% better than measured,
    kept inside the range of limits a person plausibly asks for (THRESHOLD_RANGE, the
    dialogue's prior), so "top speed 1.09 m/s" is checked at 0.5 m/s, the loosest
    speed limit the dialogue expects anyone to ask for."""
    lifted = constraint.lifted_types(domain)
    if constraint.is_resolved(domain):
        return constraint
    if len(lifted) != 1 or measured is None or not math.isfinite(measured) or lifted[0] not in THRESHOLD_RANGE:
        return None
    low, high = THRESHOLD_RANGE[lifted[0]]
    if worst == "max":  # an upper limit (tilt, speed, distance at most)
        value = min(max(measured * (1 - MILD), low), high)
    else:  # a lower limit (distance at least)
        value = min(max(measured * (1 + MILD), low), high)
    return constraint.with_value(lifted[0], value)


def candidates(tree, grounding, domain) -> list:
    """Leaves the failed plan may violate (checking the others would tell nothing), in the
    order the first dialogue most likely needs them: by the questioner's prior given the
    failed plan, before any explanation (``sensible_instance_prior``: each kind of fix
    alike, within a kind the instances the failed plan surely breaks first, a whole before
    its parts). Ordering by the violation alone put the ~100 relations the plan breaks
    outright (above, below: probability 1) before every distance and speed, whose
    violation is a probability below 1 when no limit is known yet."""
    from parsec_tui.core.methods.eig.model import LeafModel, sensible_instance_prior, violation_log_likelihood

    model = LeafModel.of(tree)
    verdicts = [violation_probability(grounding, domain, c) for c in model.constraints]
    prior = sensible_instance_prior(model, violation_log_likelihood(verdicts))
    order = sorted(range(len(verdicts)), key=lambda j: (-prior[j], j))
    ranked = [model.constraints[j] for j in order if verdicts[j] is None or verdicts[j] > 0.0]
    return parts_after_wholes(ranked, domain, grounding.problem.world.moves)


def parts_after_wholes(ranked: list, domain, moves) -> list:
    """``ranked`` with each leaf on a part of a still thing right after the same leaf on its
    whole (min_distance(arm, alex_head) after min_distance(arm, alex)), for a function whose
    bound on a whole holds for its parts (``whole_bounds_parts``). The dialogue asks about
    the whole and then its part ("Should the robot arm stay away from Alex?", then about
    his head), so the part's verdict is wanted next; by the prior alone, which puts a whole
    before its parts and spreads each kind of fix over its instances, tea_and_face's
    intended head distance came 79th of 160 (22nd now; no other shipped scenario's intended
    fix moves by more than 2). A part of a thing the motion ``moves`` (the arm's gripper
    and elbow) is left where the prior put it: it moves with its whole, and the arm's
    distance is measured over its gripper too (moving those up as well put soup_low's and
    under_shelf's fixes 4 and 10 places later)."""
    from parsec_tui.core.domain import Constraint

    def whole_of(c):
        if not getattr(c.function, "whole_bounds_parts", False):
            return None
        args = tuple(domain.values[a].part_of if a in domain.values and domain.values[a].part_of
                     and not moves(domain.values[a].part_of) else a for a in c.args)
        return None if args == c.args else Constraint(c.function, args).key

    keys = {c.key for c in ranked}
    parts: dict[str, list] = {}
    for c in ranked:
        whole = whole_of(c)
        if whole in keys:
            parts.setdefault(whole, []).append(c)
    moved = {c.key for group in parts.values() for c in group}
    out = []
    for c in ranked:
        if c.key not in moved:
            out.append(c)
            out.extend(parts.get(c.key, ()))
    return out


def check_one(problem, grounding, domain, c, cancelled=None) -> Verdict | None:
    """Plan ``c`` alone from scratch (never from another candidate's plan, and never
    remembered as the problem's last good plan); None when it cannot be encoded or has
    no limit to plan with, or when ``cancelled()`` stopped it (no verdict: planned again later)."""
    from parsec_tui.planning.grounding import PlanGrounding, own_violations, planned_key

    started = time.perf_counter()
    try:
        model = problem.model(c)
        before = grounding.measured(c)
        planned = mild_limit(c, domain, before, model.worst)
    except Exception as exc:  # noqa: BLE001 - a candidate the planner cannot encode is no evidence
        record(log, f"feasibility: {c.key} not encodable", exc)
        return None
    if planned is None:
        return None
    failed = getattr(grounding, "failed", None)
    # the verdict reads the constraints and the clearance, never the intent or the metrics
    result = problem.plan([ActiveConstraint(planned)], seed_from_last=False, remember=False, cancelled=cancelled,
                          intent=False)
    if cancelled is not None and cancelled():
        return None
    if result.solver_success and own_violations(result, failed):
        # Solved, but the motion breaks a bound between the sampled times: the samples were
        # too sparse, which says nothing of the limit (a stricter one may well plan), so
        # plan once more with twice the samples before calling it infeasible.
        result = problem.plan([ActiveConstraint(planned)], samples=2 * problem.skill.constraint_samples,
                              seed_from_last=False, remember=False, cancelled=cancelled, intent=False)
        if cancelled is not None and cancelled():
            return None
    after = None
    if result.trajectory is not None and result.solver_success:
        try:
            # one measurement: each distance queried, not every pair tabulated (the same
            # numbers; the table cost half of each candidate's time)
            after = PlanGrounding(problem, result, tabulate=False).measured(planned)
        except Exception as exc:  # noqa: BLE001 - no measurement after is no evidence either
            record(log, f"feasibility: {c.key} not measurable after planning", exc)
            after = None
    feasible = bool(result.solver_success and not own_violations(result, failed))
    lifted = planned.lifted_types(domain)
    return Verdict(c.key, feasible, planned_key(planned), before, after, time.perf_counter() - started,
                   planned.value(lifted[0]) if lifted else None, model.worst)


def check(problem, baseline, tree, domain, progress=None, only: set[str] | None = None) -> dict[str, Verdict]:
    """Plan each candidate alone, in this process; ``only``: the keys to check."""
    from parsec_tui.planning.grounding import grounding_of

    grounding = grounding_of(problem, baseline)
    todo = [c for c in candidates(tree, grounding, domain) if only is None or c.key in only]
    out: dict[str, Verdict] = {}
    for i, c in enumerate(todo):
        verdict = check_one(problem, grounding, domain, c)
        if verdict is not None:
            out[c.key] = verdict
        if progress:
            progress(i + 1, len(todo))
    return out


class CheckHelper:
    """A planner that is loaded already (the TUI's planner process, with the trained plan
    made) checks candidates of a check another process is making, one at a time between
    its other work: the dialogue's focus first, then the likeliest. That check process
    starts seconds later (a fresh interpreter, pydrake, the problem, the baseline, the
    order), so the first verdicts the dialogue needs come from here. Each verdict is
    ``check_one``'s, on the same problem and failed plan, so it is the one the check
    would make; it goes to the helper file (``feasibility_cache.save_helped``), which the
    check takes instead of planning it and the running check's readers merge."""

    def __init__(self, problem, baseline, scenario, evidence=None):
        """``evidence``: a grounding of ``baseline`` made already (the prefetch's): its samples
        and measurements are shared (the same numbers, not measured again: ~0.25 CPU s
        before the first verdict)."""
        from parsec_tui.planning.grounding import PlanGrounding, grounding_of

        self.problem = problem
        self.scenario = scenario
        sampled = getattr(evidence, "sampled", None)
        if sampled is not None and getattr(evidence, "failed", None) is baseline:
            self.grounding = PlanGrounding(problem, baseline, sampled=sampled)
        else:
            self.grounding = grounding_of(problem, baseline)
        self.table: dict[str, Verdict] = {}
        self._key: str | None = None  # the check's cache key (reading the domain files for it costs ~0.04 s)
        self._order: list | None = None
        self._tried: set[str] = set()

    def step(self, cancelled=None) -> bool:
        """Check one more candidate (unless ``cancelled()`` stops it: it is tried again);
        False when none is left to check here (all done, or the check is complete)."""
        from parsec_tui.planning.feasibility_cache import (cache_key, load_check, read_focus, read_planning,
                                                           save_helped, write_planning)

        if self.grounding is None:
            return False
        if self._order is None:
            self._order = candidates(_tree(self.scenario), self.grounding, self.scenario.domain)
            self._key = cache_key(self.scenario)
        found = load_check(self.scenario, self._key)
        if found is not None and found[1]:
            return False
        done = set(found[0]) | set(found[2]) if found is not None else set()
        by_key = {c.key: c for c in self._order}
        # not what the check's workers are planning now: one candidate planned twice is one
        # verdict fewer before the dialogue needs it (at the end, the check plans those)
        planning = read_planning(self.scenario, "check", self._key)
        key = next_candidate(list(by_key), read_focus(self.scenario, self._key),
                             done | self._tried | set(self.table) | planning)
        if key is None:
            return False
        self._tried.add(key)
        write_planning(self.scenario, "helper", [key], self._key)
        try:
            verdict = check_one(self.problem, self.grounding, self.scenario.domain, by_key[key], cancelled=cancelled)
        finally:
            write_planning(self.scenario, "helper", [], self._key)
        if cancelled is not None and cancelled():
            self._tried.discard(key)  # stopped for other work: tried again later
            return True
        if verdict is not None:
            self.table[key] = verdict
            save_helped(self.scenario, self.table, self._key)
        return True


ORDER = "\x00order"  # a request to a worker: the candidates' keys, in checking order (no key looks like it)


def _end_with_parent(parent: int) -> None:
    """A worker ends when the process that started it ends, even killed (Linux: the kernel's
    parent-death signal; elsewhere it ends at its next request, on the closed pipe)."""
    import signal

    try:
        import ctypes

        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError, TypeError):
        pass
    if os.getppid() != parent:  # it ended before that was set
        os._exit(0)


def _worker(path: str, conns: list, parent: int | None = None) -> None:
    """Checking processes: this one builds the plant and the failed plan once, then forks a
    copy of itself for each pipe after the first (a warm worker: no interpreter, pydrake
    import, plant or failed plan made again, ~2 CPU s each on a 2-core machine where the
    check starts beside the TUI's planner) and serves the first itself (``_serve``). Where
    a process cannot fork, ``run_check`` starts one of these per pipe."""
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the parent stops the workers
    if parent is not None:
        _end_with_parent(parent)
    try:
        from parsec_tui.planning.grounding import grounding_of
        from parsec_tui.planning.planner import PlanningProblem
        from parsec_tui.scenario import load_scenario

        scenario = load_scenario(path)
        problem = PlanningProblem.from_scenario(scenario)
        grounding = grounding_of(problem, problem.plan([]))
        tree = _tree(scenario)
    except Exception as exc:  # noqa: BLE001 - a worker that fails leaves its share to the others
        record(log, "feasibility worker failed", exc)
        for conn in conns:
            _say_failed(conn, str(exc))
        return

    def serve(conn) -> None:
        _serve(conn, scenario, problem, grounding, tree)

    copies = [pid for pid in (_fork_serving(conn, conns, serve) for conn in conns[1:]) if pid is not None]
    serve(conns[0])
    for pid in copies:  # a copy ends with this process (its parent-death signal): not before its last answer
        with contextlib.suppress(OSError):
            os.waitpid(pid, 0)


def _fork_serving(conn, conns: list, serve) -> int | None:
    """A copy of this process, built already, serving ``conn``: its pid (None when it could
    not be made: said on ``conn``, and the other workers share its candidates)."""
    import warnings

    builder = os.getpid()
    try:
        with warnings.catch_warnings():
            # numpy's BLAS keeps an idle thread; it stops it around a fork itself (pthread_atfork)
            warnings.simplefilter("ignore", DeprecationWarning)
            pid = os.fork()
    except OSError as exc:
        record(log, "feasibility worker copy failed", exc)
        _say_failed(conn, str(exc))
        conn.close()
        return None
    if pid == 0:  # the copy: it serves its pipe and ends there, never returning into the builder's work
        code = 0
        try:
            for other in conns:
                if other is not conn:
                    other.close()
            _end_with_parent(builder)
            serve(conn)
        except BaseException:  # noqa: BLE001 - said by _serve; the copy just ends
            code = 1
        finally:
            os._exit(code)
    conn.close()  # this process's copy of it: the check sees the pipe end with the copy
    return pid


def _serve(conn, scenario, problem, grounding, tree) -> None:
    """One worker's requests: a candidate's key (its verdict), ``ORDER`` (the candidates in
    checking order, ``candidates``; None when the failed plan has no motion), or None (done)."""
    try:
        constraints = {leaf.constraint.key: leaf.constraint for leaf in tree.leaves}
        conn.send(("ready", None, None))
        while True:
            key = conn.recv()
            if key is None:
                break
            if key == ORDER:
                order = None if grounding is None else [c.key for c in candidates(tree, grounding, scenario.domain)]
                conn.send(("order", None, order))
                continue
            verdict = check_one(problem, grounding, scenario.domain, constraints[key]) if grounding else None
            conn.send(("verdict", key, None if verdict is None else asdict(verdict)))
    except (EOFError, BrokenPipeError, KeyboardInterrupt):
        pass
    except Exception as exc:  # noqa: BLE001 - a worker that fails leaves its share to the others
        record(log, "feasibility worker failed", exc)
        _say_failed(conn, str(exc))


def _say_failed(conn, why: str) -> None:
    try:
        conn.send(("failed", None, why))
    except OSError:
        pass


def _tree(scenario):
    from parsec_tui.core.tree import ParsecTree

    return ParsecTree.build(scenario.domain)


def next_candidate(order: list[str], focus, taken: set[str], elsewhere=frozenset()) -> str | None:
    """The next candidate to check: the dialogue's focus first (best first), then the
    likeliest violations; None when every one is checked or being checked. ``elsewhere``:
    being planned by another process (the TUI's helper), taken only when nothing else is
    left (that process may stop before its verdict)."""
    for key in [k for k in focus if k in set(order)] + list(order):
        if key not in taken and key not in elsewhere:
            return key
    return next_candidate(order, focus, taken) if elsewhere else None


def run_check(scenario, jobs: int = 2, problem=None, baseline=None, progress=None,
              save_every_s: float = 0.5, only: set[str] | None = None) -> dict[str, Verdict]:
    """Check every candidate on ``jobs`` worker processes, likeliest first, writing the
    partial table to the cache as verdicts arrive (a dialogue reads it while it grows;
    ``feasibility_cache.load_check``), and re-ordering what is left whenever a dialogue
    says what it is looking at (``feasibility_cache.write_focus``). A partial table left
    by an interrupted check is resumed, not redone.

    The plant and the failed plan are built once, in one worker, and the others are forked
    from it (``_worker``); the first worker ready says the order, so this process imports
    no Drake and builds nothing (unless ``problem`` and ``baseline`` are given: the order
    is then read from them here)."""
    import multiprocessing
    from multiprocessing.connection import wait

    from parsec_tui.planning.feasibility_cache import (cache_key, helped_path, load_check, load_helped, planning_path,
                                                       read_focus, read_planning, save, write_planning)

    ctx = multiprocessing.get_context("spawn")  # Drake and threads: a fresh interpreter builds the workers
    pipes = [ctx.Pipe() for _ in range(max(1, jobs))]
    ends = [child for _, child in pipes]
    groups = [ends] if hasattr(os, "fork") else [[end] for end in ends]  # no fork: each worker builds its own
    processes = []
    for group in groups:  # started first: they load Drake while this process reads the cache
        process = ctx.Process(target=_worker, args=(str(scenario.path), group, os.getpid()), daemon=True)
        process.start()
        processes.append(process)
    for end in ends:
        end.close()
    try:
        order: list[str] = []
        known = False  # is the order known (from a worker, or from ``baseline`` here)
        if problem is not None and baseline is not None:
            from parsec_tui.planning.grounding import grounding_of

            grounding = grounding_of(problem, baseline)
            if grounding is None:
                return {}
            order, known = [c.key for c in candidates(_tree(scenario), grounding, scenario.domain)
                            if only is None or c.key in only], True
        previous = load_check(scenario)
        table: dict[str, Verdict] = dict(previous[0]) if previous else {}
        skipped: set[str] = set(previous[2]) if previous else set()
        done: set[str] = set(table) | {k for k in order if k in skipped}
        busy: dict = {}
        alive = {parent for parent, _ in pipes}
        idle: list = []  # ready before the order is known
        asked = None  # the worker asked for the order
        last_save = time.perf_counter()

        wanted = set(order)
        files = cache_key(scenario)  # once: it reads the domain files (~0.04 s), and each dispatch reads twice
        write_planning(scenario, "check", (), files)  # an interrupted check's last word is void

        def next_key():
            for key, verdict in load_helped(scenario, files).items():  # a loaded planner checked these meanwhile
                if key in wanted and key not in done:
                    table[key] = verdict
                    done.add(key)
            return next_candidate(order, read_focus(scenario, files), done | set(busy.values()),
                                  read_planning(scenario, "helper", files))

        def send(conn, message) -> None:
            try:
                conn.send(message)
            except OSError:  # it ended: its recv says so
                pass

        def dispatch(conn) -> None:
            key = next_key()
            if key is None:
                send(conn, None)
                alive.discard(conn)
            else:
                busy[conn] = key
                send(conn, key)

        while alive:
            for conn in wait(list(alive)):
                try:
                    kind, key, payload = conn.recv()
                except (EOFError, OSError):
                    kind, key, payload = "failed", None, "ended"
                if kind == "failed":
                    alive.discard(conn)
                    busy.pop(conn, None)  # its candidate goes to another worker
                    if conn in idle:
                        idle.remove(conn)
                    if conn is asked:  # another one says the order
                        asked = idle.pop(0) if idle else None
                        if asked is not None:
                            send(asked, ORDER)
                    continue
                if kind == "order":
                    if payload is None:  # the failed plan has no motion: nothing to check
                        return {}
                    order, known = [k for k in payload if only is None or k in only], True
                    wanted.update(order)
                    done.update(k for k in order if k in skipped)
                    for waiting in [conn, *idle]:
                        dispatch(waiting)
                    idle.clear()
                elif not known:  # ready, and the order not known yet
                    if asked is None:
                        asked = conn
                        send(conn, ORDER)
                    else:
                        idle.append(conn)
                    continue
                else:
                    if kind == "verdict":
                        busy.pop(conn, None)
                        done.add(key)
                        if payload is None:
                            skipped.add(key)
                        else:
                            table[key] = Verdict(**payload)
                        if progress:
                            progress(len(done), len(order))
                    dispatch(conn)
                write_planning(scenario, "check", busy.values(), files)  # the helper plans others
            if time.perf_counter() - last_save >= save_every_s:
                save(scenario, _ordered(table, order), complete=False, skipped=skipped, key=files)
                last_save = time.perf_counter()
        for process in processes:
            process.join(timeout=5)
        if known:
            next_key()  # the helper's last verdicts too
        complete = known and all(k in done for k in order)
        table = _ordered(table, order) if known else table
        save(scenario, table, complete=complete, skipped=skipped, key=files)
        if complete:  # the check holds them now
            with contextlib.suppress(OSError):
                helped_path(scenario).unlink(missing_ok=True)
                for who in ("check", "helper"):
                    planning_path(scenario, who, files).unlink(missing_ok=True)
        return table
    finally:
        for process in processes:
            if process.is_alive():
                process.terminate()
            process.join(timeout=5)
        for conn, _ in pipes:
            conn.close()
        # a check that stopped plans nothing now: its last word would keep the TUI's helper
        # off those candidates in the next session
        with contextlib.suppress(OSError):
            planning_path(scenario, "check").unlink(missing_ok=True)


def _ordered(table: dict, order: list[str]) -> dict:
    return {k: table[k] for k in order if k in table}


def feasibility_for(scenario, problem=None, baseline=None, progress=None, jobs: int = 1) -> dict[str, Verdict]:
    """The scenario's feasibility check from the cache, or computed now (on ``jobs``
    worker processes, or in this process with jobs 1) and cached."""
    table = load_cached(scenario)
    if table is not None:
        return table
    from parsec_tui.planning.planner import PlanningProblem

    if jobs > 1:
        return run_check(scenario, jobs, problem, baseline, progress)
    problem = problem or PlanningProblem.from_scenario(scenario)
    baseline = baseline or problem.plan([])
    if baseline.trajectory is None:
        return {}
    table = check(problem, baseline, _tree(scenario), scenario.domain, progress)
    save(scenario, table)
    return table


def attach(problem, baseline, scenario, *, compute: bool = False, live: bool = False, on_compute=None,
           running: bool = False):
    """The failed plan's grounding with the scenario's feasibility check, when there is
    one: from the cache, or (``compute``) computed now, after calling ``on_compute()``;
    ``running``: a check is being made in another process, so its verdicts are read as
    they arrive (the dialogue says which it has not checked yet). Without any, the plain
    grounding, or None. The check only holds for ``baseline``, the run with no
    constraint added."""
    from parsec_tui.planning.feasibility_cache import load_check
    from parsec_tui.planning.grounding import RunningCheck

    from parsec_tui.planning.grounding import grounding_of

    grounding = grounding_of(problem, baseline) if baseline is not None else None
    if grounding is None:
        return None
    found = load_check(scenario)
    if found is not None and found[1]:
        return grounding.with_feasibility(found[0], live=live)
    if compute:
        if on_compute:
            on_compute()
        table = feasibility_for(scenario, problem, baseline)
        return grounding.with_feasibility(table, live=live) if table else grounding
    if running or found is not None:
        return grounding.with_feasibility(found[0] if found else {}, live=live, check=RunningCheck(scenario))
    return grounding

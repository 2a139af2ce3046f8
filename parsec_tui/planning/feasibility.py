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
that it never blocks a UI.
"""

from __future__ import annotations

import logging
import math
import time
from typing import Any

from parsec_tui.core.grounding import THRESHOLD_RANGE, violation_probability
from parsec_tui.core.domain import ActiveConstraint
from parsec_tui.planning.feasibility_cache import MILD, Verdict, load_cached, save
from parsec_tui.logs import record
from parsec_tui.planning.grounding import grounding_of, planned_key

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
    """Leaves the failed plan may violate (checking the others would tell nothing)."""
    out = []
    for leaf in tree.leaves:
        p = violation_probability(grounding, domain, leaf.constraint)
        if p is None or p > 0.0:
            out.append(leaf.constraint)
    return out


def check(problem, baseline, tree, domain, progress=None, only: set[str] | None = None) -> dict[str, Verdict]:
    """Plan each candidate alone from scratch (never from another candidate's plan, and
    never remembered as the problem's last good plan); ``only``: the keys to check (a
    share of the work for one process)."""
    grounding = grounding_of(problem, baseline)
    todo = [c for c in candidates(tree, grounding, domain) if only is None or c.key in only]
    out: dict[str, Verdict] = {}
    for i, c in enumerate(todo):
        started = time.perf_counter()
        try:
            model = problem.model(c)
            before = grounding.measured(c)
            planned = mild_limit(c, domain, before, model.worst)
        except Exception as exc:  # noqa: BLE001 - a candidate the planner cannot encode is no evidence
            record(log, f"feasibility: {c.key} not encodable", exc)
            planned, before = None, None
        if planned is None:
            continue
        result = problem.plan([ActiveConstraint(planned)], seed_from_last=False, remember=False)
        after = None
        if result.trajectory is not None and result.solver_success:
            try:
                after = grounding_of(problem, result).measured(planned)
            except Exception as exc:  # noqa: BLE001 - no measurement after is no evidence either
                record(log, f"feasibility: {c.key} not measurable after planning", exc)
                after = None
        feasible = bool(result.solver_success and not result.constraint_violations)
        lifted = planned.lifted_types(domain)
        out[c.key] = Verdict(c.key, feasible, planned_key(planned), before, after, time.perf_counter() - started,
                              planned.value(lifted[0]) if lifted else None, model.worst)
        if progress:
            progress(i + 1, len(todo))
    return out


def _check_share(path: str, keys: list[str]) -> dict[str, Verdict]:
    """Worker process: its own plant and failed plan, then its share of the candidates."""
    from parsec_tui.core.tree import ParsecTree
    from parsec_tui.planning.planner import PlanningProblem
    from parsec_tui.scenario import load_scenario

    scenario = load_scenario(path)
    problem = PlanningProblem.from_scenario(scenario)
    baseline = problem.plan([])
    if baseline.trajectory is None:
        return {}
    return check(problem, baseline, ParsecTree.build(scenario.domain), scenario.domain, only=set(keys))


def feasibility_for(scenario, problem=None, baseline=None, progress=None, jobs: int = 1) -> dict[str, Verdict]:
    """The scenario's feasibility check from the cache, or computed now (on ``jobs``
    processes) and cached."""
    table = load_cached(scenario)
    if table is not None:
        return table
    from parsec_tui.core.tree import ParsecTree
    from parsec_tui.planning.planner import PlanningProblem

    problem = problem or PlanningProblem.from_scenario(scenario)
    baseline = baseline or problem.plan([])
    if baseline.trajectory is None:
        return {}
    tree = ParsecTree.build(scenario.domain)
    if jobs > 1:
        from concurrent.futures import ProcessPoolExecutor

        keys = [c.key for c in candidates(tree, grounding_of(problem, baseline), scenario.domain)]
        shares = [keys[i::jobs] for i in range(jobs)]
        table = {}
        with ProcessPoolExecutor(max_workers=jobs) as pool:
            for part in pool.map(_check_share, [str(scenario.path)] * jobs, shares):
                table.update(part)
        table = {k: table[k] for k in keys if k in table}  # candidate order, whatever the split
    else:
        table = check(problem, baseline, tree, scenario.domain, progress)
    save(scenario, table)
    return table


def attach(problem, baseline, scenario, *, compute: bool = False, live: bool = False, on_compute=None):
    """The failed plan's grounding with the scenario's feasibility check, when there is
    one: from the cache, or (``compute``) computed now, after calling ``on_compute()``.
    Without one (or a trajectory) the plain grounding, or None. The check only holds for
    ``baseline``, the run with no constraint added."""
    grounding = grounding_of(problem, baseline) if baseline is not None else None
    if grounding is None:
        return None
    table = load_cached(scenario)
    if table is None and compute:
        if on_compute:
            on_compute()
        table = feasibility_for(scenario, problem, baseline)
    return grounding.with_feasibility(table, live=live) if table else grounding

"""Feasibility screen: re-plan the skill with each candidate constraint, before any question.

A constraint the robot cannot satisfy while still doing its skill (keep the cup upright
while pouring, keep the gripper over a vase out of reach) is no repair the person can
want, whatever the words say; one it can satisfy is shown with its consequence ("the
offset becomes 8 cm; it was 49 cm"). The dialogue reads both through
``PlanGrounding.feasible`` / ``PlanGrounding.replanned``.

Only candidates the failed plan may violate are screened (one it already satisfies is
no fix either, and the grounding says so without planning). A candidate whose limit is
still unknown is planned with the mildest limit a person might ask for that the failed
plan breaks: if even that is impossible, every stricter one is too.

Screening a scenario plans ~100-170 candidates (20-60 s on one core), so the result is
cached on disk under a hash of everything that decides it (scenario, domain and model
files, this module's version, drake's version) and computed in a separate process
(``python -m parsec_tui.planning.screen SCENARIO``) so that it never blocks a UI.
"""

from __future__ import annotations

import argparse
import contextlib
import hashlib
import json
import math
import os
import re
import sys
import time
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from parsec_tui.core.grounding import FAMILY_BOUND, THRESHOLD_RANGE, violation_probability
from parsec_tui.planning.grounding import planned_key
from parsec_tui.resources import models_dir

SCREEN_VERSION = 2  # bump when what a screen computes changes
MILD = 0.1  # the mildest limit asked for: 10% better than the failed plan measured
STALE_AFTER_S = 7 * 24 * 3600  # an older screen of the same scenario is deleted after a week


@dataclass
class Screened:
    key: str  # the candidate's key (without a value)
    feasible: bool
    planned: str  # the constraint actually planned (with the limit used, if any)
    measured_before: float | None
    measured_after: float | None
    seconds: float
    limit: float | None = None  # the value planned with (None: the constraint has none)
    worst: str = "max"  # "max": the limit is an upper bound (tilt, speed); "min": a lower one

    def holds_for(self, value: float | None) -> bool | None:
        """Is a constraint with limit ``value`` feasible, as far as this screen tells? A
        stricter limit than one found infeasible is infeasible too, a milder one than one
        found feasible is feasible; the other cases were not planned (None)."""
        if value is None or self.limit is None or math.isclose(value, self.limit, rel_tol=1e-6):
            return self.feasible
        milder = value > self.limit if self.worst == "max" else value < self.limit
        if self.feasible:
            return True if milder else None
        return None if milder else False


def mild_limit(constraint, domain, measured: float | None, worst: str) -> Any:
    """``constraint`` with the mildest plausible limit the failed plan breaks, or None
    when it has no single lifted value or nothing was measured: 10% better than measured,
    kept inside the range of limits a person plausibly asks for (THRESHOLD_RANGE, the
    dialogue's prior), so "top speed 1.09 m/s" is screened at 0.5 m/s, the loosest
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
    """Leaves the failed plan may violate (screening the others would tell nothing)."""
    out = []
    for leaf in tree.leaves:
        p = violation_probability(grounding, domain, leaf.constraint)
        if p is None or p > 0.0:
            out.append(leaf.constraint)
    return out


def screen(problem, baseline, tree, domain, progress=None, only: set[str] | None = None) -> dict[str, Screened]:
    """Plan each candidate alone from scratch (never from another candidate's plan);
    ``only``: the keys to screen (a share of the work for one process)."""
    grounding = baseline.grounding
    todo = [c for c in candidates(tree, grounding, domain) if only is None or c.key in only]
    try:
        return _screen(problem, grounding, todo, domain, progress)
    finally:
        problem.last_good = baseline if baseline.success else None  # screening must not move the skill


def _screen(problem, grounding, todo, domain, progress) -> dict[str, Screened]:
    out: dict[str, Screened] = {}
    for i, c in enumerate(todo):
        started = time.perf_counter()
        try:
            model = problem.model(c)
            before = grounding.measured(c)
            planned = mild_limit(c, domain, before, model.worst)
        except Exception:  # noqa: BLE001 - a candidate the planner cannot encode is no evidence
            planned, before = None, None
        if planned is None:
            continue
        result = problem.plan([planned], seed_from_last=False)
        after = None
        if result.trajectory is not None and result.solver_success:
            try:
                after = type(grounding)(problem, result).measured(planned)
            except Exception:  # noqa: BLE001
                after = None
        feasible = bool(result.solver_success and not result.constraint_violations)
        lifted = planned.lifted_types(domain)
        out[c.key] = Screened(c.key, feasible, planned_key(planned), before, after, time.perf_counter() - started,
                              planned.value(lifted[0]) if lifted else None, model.worst)
        if progress:
            progress(i + 1, len(todo))
    return out


# --------------------------------------------------------------------------- cache


def _files_for(scenario) -> list[Path]:
    files = [Path(scenario.path)]
    domain_field = scenario.doc.data.get("domain") if hasattr(scenario.doc, "data") else None
    if isinstance(domain_field, str):  # else the domain is inline, inside the scenario file
        files.append(Path(scenario.path).parent / domain_field)
    models = models_dir()
    if models.is_dir():
        files += sorted(p for p in models.rglob("*") if p.is_file())
    return files


def cache_key(scenario) -> str:
    import pydrake

    h = hashlib.sha256(f"screen v{SCREEN_VERSION} drake {getattr(pydrake, '__version__', '?')}".encode())
    for path in _files_for(scenario):
        h.update(str(path.name).encode())
        try:
            h.update(path.read_bytes())
        except OSError:
            pass
    # the code that decides the candidates, their mild limits and feasibility too (a change
    # to this module's way of screening bumps SCREEN_VERSION instead)
    import inspect

    from parsec_tui.core import grounding as core_grounding

    h.update(repr((MILD, THRESHOLD_RANGE, FAMILY_BOUND)).encode())
    h.update(inspect.getsource(core_grounding.violation_probability).encode())
    here = Path(__file__).parent
    for p in [here / m for m in ("planner.py", "constraints.py", "world.py", "spec.py", "grounding.py")] + \
            [here.parent / "core" / m for m in ("domain.py", "tree.py")]:
        if p.exists():
            h.update(p.read_bytes())
    return h.hexdigest()[:20]


def cache_dir() -> Path:
    override = os.environ.get("PARSEC_CACHE_DIR")
    if override:
        return Path(override) / "screen"
    from platformdirs import user_cache_dir

    return Path(user_cache_dir("parsec-tui")) / "screen"


def cache_path(scenario) -> Path:
    return cache_dir() / f"{scenario.name}-{cache_key(scenario)}.json"


def load_cached(scenario) -> dict[str, Screened] | None:
    path = cache_path(scenario)
    try:
        data = json.loads(path.read_text())
        return {k: Screened(**v) for k, v in data["screened"].items()}
    except (OSError, ValueError, KeyError, TypeError):
        return None


def save(scenario, table: dict[str, Screened]) -> Path | None:
    """Write the screen to the cache; None when the cache cannot be written (the screen
    is then used from memory this time and computed again next time)."""
    path = cache_path(scenario)
    tmp = path.with_name(f"{path.stem}.{os.getpid()}.tmp")  # one per process: two writers never mix
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp.write_text(json.dumps({"version": SCREEN_VERSION, "scenario": str(scenario.path),
                                   "screened": {k: asdict(v) for k, v in table.items()}}, indent=1))
        tmp.replace(path)  # atomic: a reader never sees half a file
        # screens of this scenario's older files or code, once they are a week old (another
        # checkout sharing the cache may still use a recent one)
        mine = re.compile(rf"^{re.escape(scenario.name)}-[0-9a-f]{{20}}\.json$")
        for stale in path.parent.iterdir():
            if stale != path and mine.match(stale.name) and time.time() - stale.stat().st_mtime > STALE_AFTER_S:
                stale.unlink(missing_ok=True)
    except OSError:
        with contextlib.suppress(OSError):
            tmp.unlink(missing_ok=True)
        return None
    return path


def _screen_share(path: str, keys: list[str]) -> dict[str, Screened]:
    """Worker process: its own plant and failed plan, then its share of the candidates."""
    from parsec_tui.core.tree import ParsecTree
    from parsec_tui.planning.planner import PlanningProblem
    from parsec_tui.scenario import load_scenario

    scenario = load_scenario(path)
    problem = PlanningProblem.from_scenario(scenario)
    baseline = problem.plan([])
    if baseline.trajectory is None:
        return {}
    return screen(problem, baseline, ParsecTree.build(scenario.domain), scenario.domain, only=set(keys))


def screened_for(scenario, problem=None, baseline=None, progress=None, jobs: int = 1) -> dict[str, Screened]:
    """The scenario's screen from the cache, or computed now (on ``jobs`` processes) and cached."""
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

        keys = [c.key for c in candidates(tree, baseline.grounding, scenario.domain)]
        shares = [keys[i::jobs] for i in range(jobs)]
        table = {}
        with ProcessPoolExecutor(max_workers=jobs) as pool:
            for part in pool.map(_screen_share, [str(scenario.path)] * jobs, shares):
                table.update(part)
        table = {k: table[k] for k in keys if k in table}  # candidate order, whatever the split
    else:
        table = screen(problem, baseline, tree, scenario.domain, progress)
    save(scenario, table)
    return table


def attach(baseline, scenario, problem=None, *, compute: bool = False, live: bool = False,
           on_compute=None):
    """The failed plan's grounding with the scenario's screen, when there is one: from the
    cache, or (``compute``) computed now, after calling ``on_compute()``. Without a screen
    (or a trajectory) the plain grounding, or None. The screen only holds for ``baseline``,
    the run with no constraint added."""
    grounding = baseline.grounding if baseline is not None else None
    if grounding is None:
        return None
    table = load_cached(scenario)
    if table is None and compute:
        if on_compute:
            on_compute()
        table = screened_for(scenario, problem or baseline.problem, baseline)
    return grounding.use_screen(table, live=live) if table else grounding


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m parsec_tui.planning.screen",
                                     description="Re-plan every candidate constraint of a scenario once "
                                                 "and cache which ones the robot can satisfy.")
    parser.add_argument("scenarios", nargs="+")
    parser.add_argument("--quiet", action="store_true")
    parser.add_argument("--jobs", type=int, default=1, help="processes to share the candidates (default 1)")
    args = parser.parse_args(argv)
    from parsec_tui.scenario import load_scenario
    from parsec_tui.yamlio import FileError

    for name in args.scenarios:
        try:
            scenario = load_scenario(name)
        except FileError as exc:
            print(f"parsec-tui screen: {exc}", file=sys.stderr)
            return 2
        started = time.perf_counter()

        def progress(done, total):
            if not args.quiet and (done % 10 == 0 or done == total):
                print(f"\r{scenario.name}: {done}/{total}", end="", file=sys.stderr, flush=True)

        table = screened_for(scenario, progress=None if args.jobs > 1 else progress, jobs=max(args.jobs, 1))
        if not args.quiet:
            feasible = sum(s.feasible for s in table.values())
            where = cache_path(scenario) if load_cached(scenario) is not None else \
                f"not cached: cannot write {cache_dir()} (set PARSEC_CACHE_DIR to a writable folder)"
            print(f"\r{scenario.name}: {len(table)} candidates re-planned, {feasible} feasible, "
                  f"{time.perf_counter() - started:.1f} s -> {where}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

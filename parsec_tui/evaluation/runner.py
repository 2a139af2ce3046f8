"""Run the study: every scenario x explanation x method x trial, in worker processes.

A work unit is one (scenario, explanation): the worker scores the explanation once
(WordNet is the expensive part) and reuses the scores for every method and trial.
Trial t uses seed ``seed + t``, so the dialogue's shuffled child order differs per trial
but is the same for every method and explanation in that trial (as in the paper's
100 shuffled trials). Each worker loads WordNet and builds the trees once, in its
initializer.
"""

from __future__ import annotations

import logging
import multiprocessing
import os
import signal
import time
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_EXCEPTION, ProcessPoolExecutor, wait
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from parsec_tui.evaluation.corpus import Explanation
from parsec_tui.evaluation.results import MethodTable, ScenarioResult
from parsec_tui.evaluation.rounds import TrialError  # noqa: F401 - the runner's error, raised in rounds
from parsec_tui.logs import record

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Task:
    """One scenario of the study, in a form that pickles cheaply to workers."""

    scenario_path: str
    name: str
    title: str
    target: tuple[str, ...]
    explanations: tuple[Explanation, ...]
    corpus_path: str


@dataclass(frozen=True)
class UnitResult:
    task: int
    explanation: int
    questions: dict[str, list[int]]  # method -> per trial: yes/no questions over every round
    followups: dict[str, list[int]]
    found: dict[str, list[bool]]  # every intended constraint found
    choices: dict[str, list[int]]  # "what I noticed" questions (each one question)
    rounds: dict[str, list[int]]  # explanations the simulated person gave
    first_questions: dict[str, list[int]]  # the first round's yes/no questions (the yardstick before)
    first_found: dict[str, list[bool]]  # the first round's first constraint is intended (the yardstick before)
    repaired: dict[str, list[bool]]  # the plan in force at the end passes the intent
    scores: dict[str, float]  # the explanation's non-zero element scores v (III-C)
    ranking: dict  # the best-scored tree nodes (III-D) and where the intended leaf ranks
    seconds: float  # wall time inside the unit
    cpu_seconds: float  # CPU time inside the unit (the machine may be shared)
    cpu_by_method: dict[str, float]  # CPU time of each method's dialogues
    plans: int = 0  # re-plans made for later rounds in this unit (the rest came from the cache)
    plan_cpu_s: float = 0.0  # their CPU time



# --- worker side ----------------------------------------------------------------------

_WORKER: dict = {}


def has_planning(scenario) -> bool:
    """Does the scenario describe a robot skill to plan (its ``scene`` and ``skill``)?"""
    data = getattr(scenario.doc, "data", None)
    return isinstance(data, dict) and "scene" in data and "skill" in data


def eval_planner(scenario, grounding: bool):
    """What every trial's session plans with: with ``grounding``, the scenario's planner
    with its plans kept per constraint set (``rounds.PlanCache``), its failed run planned
    and its evidence made now; otherwise (or with nothing to plan, or no trajectory) a
    planner that plans nothing (``rounds.Unplanned``). Imports Drake only with grounding."""
    from parsec_tui.evaluation.rounds import PlanCache, Unplanned

    if not grounding or not has_planning(scenario):
        return Unplanned()
    from parsec_tui.planning.scenario_planner import ScenarioPlanner

    cache = PlanCache(ScenarioPlanner.from_scenario(scenario))
    plans = cache.for_session()
    baseline = plans.plan([], seed_from_last=False)
    if baseline.trajectory is None or not baseline.solver_success:
        # the skill cannot be done as written (the session would stop before any dialogue,
        # and every trial would count 0 questions and nothing found): measure the dialogues
        # without plan evidence, and say so (`parsec-tui check` tells the author why)
        log.warning("%s: the trained skill cannot be planned (%s); its dialogues get no failed-plan evidence",
                    scenario.name, getattr(baseline, "fault", None) or "no motion")
        return Unplanned()
    # live_previews off (nobody reads the questions' previews here); made once, here, as a session would
    plans.with_feasibility(baseline, compute=True, live=False)
    cache.plans, cache.seconds = 0, 0.0  # the set-up's plans are not the later rounds' cost
    return cache


def without_feasibility(scenario_paths: Sequence[str]) -> list[str]:
    """Scenarios whose feasibility check is not cached yet (the first grounded run plans
    every candidate once: 20-60 s per scenario)."""
    from parsec_tui.planning.feasibility_cache import load_cached
    from parsec_tui.scenario import load_scenario

    scenarios = [(p, load_scenario(p)) for p in scenario_paths]
    return [p for p, scenario in scenarios if has_planning(scenario) and load_cached(scenario) is None]


def init_worker(scenario_paths: Sequence[str], load_wordnet: bool = True, grounding: bool = False) -> None:
    """Per process: load the scenarios, build each domain's tree and scorer once, and,
    with ``grounding``, plan each failed skill once (its evidence is cached per leaf; the
    later rounds' re-plans are kept per constraint set)."""
    from parsec_tui.core.feedback import FeedbackScorer
    from parsec_tui.core.tree import ParsecTree
    from parsec_tui.scenario import load_scenario

    # Ctrl-C is the parent's to handle: it stops the pool and says so in one line,
    # instead of every worker printing a KeyboardInterrupt traceback.
    if multiprocessing.parent_process() is not None:
        signal.signal(signal.SIGINT, signal.SIG_IGN)
    started = time.perf_counter()
    contexts = {}
    try:
        for path in scenario_paths:
            scenario = load_scenario(path)
            scorer = FeedbackScorer(scenario.domain)
            if load_wordnet:
                scorer.wn  # noqa: B018 - load now, not inside the first timed unit
            tree = ParsecTree.build(scenario.domain)
            contexts[path] = (scenario, tree, scorer, eval_planner(scenario, grounding))
    except Exception as exc:  # noqa: BLE001
        # An initializer that raises breaks the pool with a worker traceback; keep the
        # error and hand it to the parent from the first task instead.
        record(log, "eval worker set-up", exc, logging.WARNING)
        _WORKER["error"] = exc
    _WORKER["contexts"] = contexts
    _WORKER["same_fix"] = {}  # per scenario, with these contexts' planners (run_unit)
    _WORKER["setup_s"] = time.perf_counter() - started


def _worker_context(path: str):
    if "error" in _WORKER:
        raise _WORKER["error"]
    return _WORKER["contexts"][path]


def run_unit(task_index: int, task: Task, explanation_index: int, methods: Sequence[str],
             trials: int, seed: int, noise: float = 0.0, found_is_enough: bool = False) -> UnitResult:
    """Every method and trial on one explanation: each trial is one simulated person's
    repair session (``rounds.run_trial``), explaining again while an intended constraint
    is missing."""
    from parsec_tui.evaluation.rounds import run_trial, same_fix_leaves

    started, cpu_started = time.perf_counter(), time.process_time()
    scenario, tree, scorer, planner = _worker_context(task.scenario_path)
    plans_before, plan_s_before = planner.plans, planner.seconds
    explanation = task.explanations[explanation_index].text
    scores = scorer.score(explanation)  # once per explanation (the scorer keeps it), for all methods and trials
    limit = len(tree.nodes) + 16  # a method may ask each node at most once, plus follow-ups
    same_fixes = _WORKER.setdefault("same_fix", {})  # the scene's: once per worker and scenario
    if task.scenario_path not in same_fixes:
        same_fixes[task.scenario_path] = same_fix_leaves(scenario, tree, planner)
    same_fix = same_fixes[task.scenario_path]
    rows: dict[str, dict[str, list]] = {}
    cpu_by_method: dict[str, float] = {}
    for method in methods:
        method_started = time.process_time()
        row: dict[str, list] = {k: [] for k in ("questions", "followups", "found", "choices", "rounds",
                                                "first_questions", "first_found", "repaired")}
        for trial in range(trials):
            outcome = run_trial(scenario, tree, scorer, planner, explanation, method, seed=seed + trial, noise=noise,
                                limit=limit, where=f"method '{method}' on {task.name}", same_fix=same_fix,
                                found_is_enough=found_is_enough)
            for k in row:
                row[k].append(getattr(outcome, k))
        rows[method] = row
        cpu_by_method[method] = time.process_time() - method_started
    recognised = {name: round(v, 3) for name, v in scores.values.items() if v > 0}
    column = lambda k: {m: rows[m][k] for m in methods}  # noqa: E731
    return UnitResult(task_index, explanation_index, column("questions"), column("followups"), column("found"),
                      column("choices"), column("rounds"), column("first_questions"), column("first_found"),
                      column("repaired"), recognised, node_ranking(tree, scores.values, task.target),
                      time.perf_counter() - started, time.process_time() - cpu_started, cpu_by_method,
                      planner.plans - plans_before, planner.seconds - plan_s_before)


def node_ranking(tree, values, targets: Sequence[str], top: int = 3) -> dict:
    """The ``top`` nodes by their III-D score, and for the first intended leaf how many
    nodes score above it and level with it: what tree-nlp and nlp walk before it."""
    from parsec_tui.core.scoring import score_tree

    scores = score_tree(tree, values)
    nodes = [n for n in tree.nodes if n.kind != "root"]
    best = sorted(nodes, key=lambda n: (-scores[n.id], n.id))[:top]
    out: dict = {"top": [[n.label(tree.domain), round(scores[n.id], 3)] for n in best]}
    target = next((k for k in targets if k in tree.by_key), None)
    if target is not None:
        mine = scores[tree.leaf(target).id]
        out.update(target=target, score=round(mine, 3),
                   above=sum(scores[n.id] > mine for n in nodes),
                   level=sum(scores[n.id] == mine for n in nodes) - 1)
    return out


def worker_setup_seconds() -> float:
    return _WORKER.get("setup_s", 0.0)


# --- parent side ----------------------------------------------------------------------


@dataclass
class RunTiming:
    wall_s: float  # everything, including worker start-up
    setup_s: float  # the slowest worker's initializer (WordNet, trees)
    unit_s: float  # the sum of the work units' wall time, all workers
    cpu_s: float  # the sum of the work units' CPU time, all workers
    dialogues: int
    ms_per_dialogue: dict[str, float]  # CPU milliseconds per dialogue, by method
    plans: int = 0  # re-plans for later rounds (each constraint set once per worker)
    plan_cpu_s: float = 0.0

    @property
    def trials_s(self) -> float:
        """Wall time once WordNet is loaded: what the speed target is about."""
        return max(self.wall_s - self.setup_s, 0.0)

    def describe(self, jobs: int) -> str:
        per = 1000 * self.cpu_s / max(self.dialogues, 1)
        return (f"{self.dialogues} dialogues in {self.trials_s:.1f} s wall on {jobs} process(es), after "
                f"{self.setup_s:.1f} s setup (WordNet, trees, the failed plans when grounded); {self.cpu_s:.1f} CPU-s in the trials "
                f"({per:.2f} ms per dialogue, so {self.cpu_s / jobs:.1f} s on {jobs} idle core(s)); "
                "CPU ms per dialogue: " + ", ".join(f"{m} {v:.2f}" for m, v in self.ms_per_dialogue.items())
                + (f"; {self.plans} re-plans for later rounds ({self.plan_cpu_s:.1f} CPU-s, in the trials)"
                   if self.plans else ""))


def _setup_probe(_: int) -> float:
    if "error" in _WORKER:
        raise _WORKER["error"]
    time.sleep(0.3)  # long enough that every worker picks up one probe
    return worker_setup_seconds()


def run_study(tasks: Sequence[Task], methods: Sequence[str], trials: int, seed: int, jobs: int,
              progress: Callable[[int], None] | None = None,
              grounding: bool = False, noise: float = 0.0,
              found_is_enough: bool = False) -> tuple[list[ScenarioResult], RunTiming]:
    """Run everything; ``progress(n)`` is called with the dialogues just finished. With
    ``grounding`` every dialogue gets the failed plan's evidence, as in the TUI (nlp and
    tree-nlp order equal scores by it; tree and the -paper methods ignore it). ``noise``: the simulated user's chance of a wrong answer."""
    paths = list(dict.fromkeys(t.scenario_path for t in tasks))
    units = [(i, t, k) for i, t in enumerate(tasks) for k in range(len(t.explanations))]
    per_unit = len(methods) * trials
    started = time.perf_counter()
    results: list[UnitResult] = []
    if grounding:  # each scenario's feasibility checked once, on every core, before the workers load it
        from parsec_tui.planning.feasibility import feasibility_for
        from parsec_tui.scenario import load_scenario

        for path in without_feasibility(paths):
            feasibility_for(load_scenario(path), jobs=jobs)
    if jobs <= 1:
        init_worker(paths, grounding=grounding)
        setup_s = _setup_probe(0) if "error" in _WORKER else worker_setup_seconds()
        for i, task, k in units:
            results.append(run_unit(i, task, k, methods, trials, seed, noise, found_is_enough))
            if progress:
                progress(per_unit)
    else:
        # forkserver, not fork: the parent may be multi-threaded (a test runner, a log
        # handler), and a child forked while another thread holds a lock can deadlock.
        with ProcessPoolExecutor(max_workers=jobs, initializer=init_worker,
                                 initargs=(paths, True, grounding),
                                 mp_context=multiprocessing.get_context("forkserver")) as pool:
            try:
                # Start every worker (and load WordNet) before the timed part begins.
                setup_s = max(pool.map(_setup_probe, range(jobs)))
                pending = {pool.submit(run_unit, i, task, k, methods, trials, seed, noise, found_is_enough) for i, task, k in units}
                while pending:
                    done, pending = wait(pending, timeout=0.2, return_when=FIRST_EXCEPTION)
                    for future in done:
                        results.append(future.result())  # re-raises a worker's error here
                        if progress:
                            progress(per_unit)
            except BaseException as exc:
                record(log, "eval stopped", exc)
                # Do not wait for the running units (an interrupt should stop now).
                for process in list((getattr(pool, "_processes", None) or {}).values()):
                    process.terminate()
                pool.shutdown(wait=False, cancel_futures=True)
                raise
    per_method = {m: 1000 * sum(r.cpu_by_method[m] for r in results) / max(len(units) * trials, 1)
                  for m in methods}
    timing = RunTiming(time.perf_counter() - started, setup_s, sum(r.seconds for r in results),
                       sum(r.cpu_seconds for r in results), len(units) * per_unit, per_method,
                       sum(r.plans for r in results), sum(r.plan_cpu_s for r in results))
    return assemble(tasks, methods, trials, seed, results), timing


def assemble(tasks: Sequence[Task], methods: Sequence[str], trials: int, seed: int,
             units: Sequence[UnitResult]) -> list[ScenarioResult]:
    out = []
    for i, task in enumerate(tasks):
        n = len(task.explanations)
        shape = (n, trials)
        fields = ("questions", "followups", "found", "choices", "rounds", "first_questions", "first_found",
                  "repaired")
        arrays = {m: {k: np.zeros(shape, dtype=bool if k.endswith("found") or k == "repaired" else float)
                      for k in fields}
                  for m in methods}
        for unit in units:
            if unit.task != i:
                continue
            for m in methods:
                for k in fields:
                    arrays[m][k][unit.explanation] = getattr(unit, k)[m]
        result = ScenarioResult(task.name, task.title, list(task.target), list(task.explanations), trials, seed)
        result.scores = [{} for _ in range(n)]
        result.rankings = [{} for _ in range(n)]
        for unit in units:
            if unit.task == i:
                result.scores[unit.explanation] = unit.scores
                result.rankings[unit.explanation] = unit.ranking
        for m in methods:
            result.methods[m] = MethodTable(m, **arrays[m])
        out.append(result)
    return out


def default_jobs() -> int:
    return os.cpu_count() or 1


def default_corpus(scenario_path: Path, name: str) -> Path:
    """``scenarios/explanations/<name>.txt`` beside the scenario file."""
    return scenario_path.parent / "explanations" / f"{name or scenario_path.stem}.txt"

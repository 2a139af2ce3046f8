"""The TUI's only doorway to the core and the planner (imported lazily: the first screen
must not wait for WordNet or pydrake). Everything here is a thin call into
``parsec_tui.core`` / ``parsec_tui.planning``; no part of the algorithm lives here.
"""
from __future__ import annotations

import logging
from pathlib import Path
from typing import Any, Callable

from parsec_tui.core.domain import ActiveConstraint
from parsec_tui.errors import PlannerUnavailable

log = logging.getLogger(__name__)


# ---------------------------------------------------------------- scenario + tree
def load(path: str | Path) -> tuple[Any, Any]:
    from parsec_tui.core.tree import ParsecTree
    from parsec_tui.scenario import load_scenario

    scenario = load_scenario(path)
    return scenario, ParsecTree.build(scenario.domain)


# ---------------------------------------------------------------- scorer
def real_scorer(scenario: Any) -> Any:
    from parsec_tui.core.feedback import FeedbackScorer

    scorer = FeedbackScorer(scenario.domain)
    scorer.score("the cup")  # loads WordNet and the domain's synsets now, in the worker
    warm_up_answers()
    return scorer


def warm_up_answers() -> None:
    """The quantity reader loads pint and quantulum3 on first use (seconds): do it here."""
    from parsec_tui.core.quantities import parse_quantity

    parse_quantity("30 cm", "distance")


# ---------------------------------------------------------------- dialogue
def new_dialogue(tree: Any, scorer: Any, explanation: str, method: str, seed: int | None,
                 grounding: Any = None, active: list[Any] = (), lexicon: Any = None) -> Any:
    from parsec_tui.core.dialogue import Dialogue

    return Dialogue(tree, scorer, explanation, method, seed=seed,
                    exclude=[c.key for c in active], grounding=grounding, lexicon=lexicon)


def parse_answer(text: str, question: Any) -> Any:
    from parsec_tui.core.answers import parse_answer as parse

    return parse(text, question)


def answer_of(kind: str) -> Any:
    from parsec_tui.core.turns import Answer

    return {"yes": Answer.yes, "no": Answer.no, "unsure": Answer.unsure}[kind]()


def suggested_text(question: Any) -> str | None:
    """'30 cm' when a value question already has a value read from the explanation."""
    value = getattr(question, "suggested", None)
    if value is None or getattr(question, "kind", "") != "value":
        return None
    from parsec_tui.core.units import format_quantity

    return format_quantity(question.unit or "", value)


def candidates(dialogue: Any, domain: Any, count: int = 4) -> list[str]:
    """The best-ranked open leaves, as the engine scores them."""
    state = getattr(dialogue, "state", None)
    if state is None:
        return []
    ranking = getattr(state, "leaf_ranking", None)
    if ranking is not None:  # the method's own belief (a posterior probability)
        best = [(n, p) for n, p in ranking() if state.is_open(n)][:count]
        return [f"{n.constraint.key}  ({p:.0%})" for n, p in best if n.constraint is not None]
    leaves = [n for n in state.tree.leaves if state.is_open(n)]
    best = state.by_score(leaves)[:count]
    return [f"{n.constraint.key}  ({state.node_scores[n.id]:.2f})" for n in best if n.constraint is not None]


def outcome_record(outcome: Any, domain: Any) -> dict[str, Any]:
    return dict(outcome.to_json(domain))


def key(constraint: Any) -> str:
    return getattr(constraint, "key", str(constraint))


def active_constraint(constraint: Any, domain: Any) -> ActiveConstraint:
    return ActiveConstraint(constraint)


# ---------------------------------------------------------------- planner
def real_planner(scenario: Any) -> Any:
    """The scenario's Drake planner (pydrake is imported here, in a worker)."""
    try:
        from parsec_tui.planning.scenario_planner import ScenarioPlanner
    except ImportError as exc:
        raise PlannerUnavailable(f"the planner cannot start: {exc}") from None
    planner = ScenarioPlanner.from_scenario(scenario)
    start_feasibility_check(scenario)
    return planner


_CHECKS: list[Any] = []  # feasibility checks running in other processes
NO_FEASIBILITY_ENV = ("PARSEC_NO_FEASIBILITY", "PARSEC_NO_SCREEN")  # the second: its older name


def start_feasibility_check(scenario: Any) -> None:
    """Re-plan every candidate constraint once in a separate process (the check is cached
    on disk; the first time takes 20-60 s while the person watches and types), so the
    dialogue can tell what the robot can and cannot do. PARSEC_NO_FEASIBILITY=1 turns it off."""
    import os
    import subprocess
    import sys

    from parsec_tui.planning.feasibility_cache import load_cached

    if any(os.environ.get(name) for name in NO_FEASIBILITY_ENV) or load_cached(scenario) is not None:
        return
    try:
        _CHECKS.append(subprocess.Popen(
            [sys.executable, "-m", "parsec_tui.cli", "feasibility", str(scenario.path), "--quiet"],
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
            preexec_fn=lambda: os.nice(10)))  # the app's own plans and keys come first
    except OSError as exc:  # no check: the dialogue works without it, with more questions
        log.warning("cannot start the feasibility check: %s", exc)
        return
    if len(_CHECKS) == 1:
        import atexit

        atexit.register(stop_feasibility_checks)  # whatever way the app ends


def feasibility_running() -> bool:
    return any(process.poll() is None for process in _CHECKS)


def stop_feasibility_checks() -> None:
    for process in _CHECKS:
        if process.poll() is None:
            process.terminate()
    _CHECKS.clear()


def plan(planner: Any, active: list[ActiveConstraint], *, progress: Callable[..., None],
         cancelled: Callable[[], bool]) -> Any:
    return planner.plan(list(active), progress=progress, cancelled=cancelled)


def grounding(planner: Any, result: Any, scenario: Any = None) -> Any:
    """The failed plan as evidence for the dialogue, when the planner offers it; on the
    first run (no constraint added yet) with the feasibility check, once it is cached."""
    if result is None or planner is None or not hasattr(planner, "grounding"):
        return None
    if scenario is not None and not getattr(result, "constraints", None):
        return planner.with_feasibility(result, compute=False, running=feasibility_running())
    return planner.grounding(result)

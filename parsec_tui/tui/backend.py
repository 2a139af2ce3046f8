"""The TUI's only doorway to the core and the planner (imported lazily: the first screen
must not wait for WordNet or pydrake). Everything here is a thin call into
``parsec_tui.core`` / ``parsec_tui.planning``; no part of the algorithm lives here.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any, Callable

from .widgets.constraints import ActiveConstraint


# ---------------------------------------------------------------- scenario + tree
def load(path: str | Path) -> tuple[Any, Any]:
    from parsec_tui.core.tree import ParsecTree
    from parsec_tui.scenario import load_scenario

    scenario = load_scenario(path)
    return scenario, ParsecTree.build(scenario.domain)


def describe_node(node: Any, domain: Any) -> str:
    """Tree label: plain words for leaves, the parameter set for inner nodes."""
    constraint = getattr(node, "constraint", None)
    if constraint is not None:
        return constraint.key
    return node.label(domain)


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
    try:
        return dict(outcome.to_json(domain))
    except Exception:  # an older/newer Outcome: keep what is sure to be there
        constraint = getattr(outcome, "constraint", None)
        return {"constraint": key(constraint) if constraint is not None else None}


def key(constraint: Any) -> str:
    return getattr(constraint, "key", str(constraint))


def active_constraint(constraint: Any, domain: Any) -> ActiveConstraint:
    values = []
    for lifted_type in constraint.lifted_types(domain):
        v = constraint.value(lifted_type)
        if v is not None:
            from parsec_tui.core.units import format_quantity

            values.append(format_quantity(domain.types[lifted_type].unit or "", v))
    return ActiveConstraint(constraint, constraint.render(domain), ", ".join(values))


# ---------------------------------------------------------------- planner
class PlannerUnavailable(RuntimeError):
    pass


def real_planner(scenario: Any) -> Any:
    """The Drake planning problem for the scenario (pydrake is imported here, in a worker)."""
    try:
        from parsec_tui.planning.planner import PlanningProblem
    except ImportError as exc:
        raise PlannerUnavailable(f"the planner cannot start: {exc}") from None
    problem = PlanningProblem.from_scenario(scenario)
    start_screen(scenario)
    return problem


_SCREENS: list[Any] = []  # feasibility screens running in other processes


def start_screen(scenario: Any) -> None:
    """Re-plan every candidate constraint once in a separate process (the screen is cached
    on disk; the first time takes 20-60 s while the person watches and types), so the
    dialogue can tell what the robot can and cannot do. PARSEC_NO_SCREEN=1 turns it off."""
    import os
    import subprocess
    import sys

    from parsec_tui.planning.screen import load_cached

    if os.environ.get("PARSEC_NO_SCREEN") or load_cached(scenario) is not None:
        return
    try:
        _SCREENS.append(subprocess.Popen(
            [sys.executable, "-m", "parsec_tui.planning.screen", str(scenario.path), "--quiet"],
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
            preexec_fn=lambda: os.nice(10)))  # the app's own plans and keys come first
    except OSError:
        return  # no screen: the dialogue works without it, with more questions
    if len(_SCREENS) == 1:
        import atexit

        atexit.register(stop_screens)  # whatever way the app ends


def screen_running() -> bool:
    return any(process.poll() is None for process in _SCREENS)


def stop_screens() -> None:
    for process in _SCREENS:
        if process.poll() is None:
            process.terminate()
    _SCREENS.clear()


def plan(planner: Any, active: list[ActiveConstraint], *, progress: Callable[..., None],
         cancelled: Callable[[], bool]) -> Any:
    constraints = [a.constraint for a in active]
    modes = {a.constraint.key: a.mode for a in active}
    return planner.plan(constraints, modes=modes, progress=progress, cancelled=cancelled)


def grounding(result: Any, scenario: Any = None) -> Any:
    """The failed plan as evidence for the dialogue, when the planner offers it; on the
    first run (no constraint added yet) with the feasibility screen, once it is cached."""
    if result is None:
        return None
    evidence = getattr(result, "grounding", None)
    if evidence is not None and scenario is not None and not getattr(result, "constraints", None) \
            and hasattr(evidence, "use_screen"):
        from parsec_tui.planning.screen import attach

        evidence = attach(result, scenario, live=True)
    return evidence


# ---------------------------------------------------------------- script export
def to_script(records: list[dict[str, Any]], scenario_path: Path) -> str:
    from .transcript import script_lines

    header = [f"# parsec-tui session on {scenario_path}",
              f"# replay: parsec-tui run {scenario_path} --script THIS_FILE"]
    return "\n".join([*header, *script_lines(records)]) + "\n"


# ---------------------------------------------------------------- errors
def friendly(exc: BaseException) -> str:
    """One line for the person; never a traceback."""
    text = str(exc).strip() or exc.__class__.__name__
    name = exc.__class__.__name__
    if name in ("FileError", "AnswerError", "WordNetMissing", "PlannerUnavailable", "PlanningFault", "EncodingError"):
        return text
    if isinstance(exc, MemoryError):
        return "out of memory"
    return f"{text} ({name})"

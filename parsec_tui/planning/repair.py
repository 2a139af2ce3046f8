"""The repair loop (PARSEC Algorithm 1): plan, detect failure, ask, constrain, re-plan, verify.

``repair()`` is driven by a *responder*, which stands in for the person: it gives the
explanation of each iteration, answers the dialogue's questions and may choose a mode.
``SimulatedResponder`` answers from the scenario's intended fix (core SimulatedUser);
``ScriptResponder`` replays a script file (``parsec_tui/script.py``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable, Protocol

from parsec_tui.core.answers import AnswerError, parse_answer
from parsec_tui.core.dialogue import Dialogue
from parsec_tui.core.turns import Answer, Question
from parsec_tui.core.methods import DEFAULT_METHOD
from parsec_tui.planning.constraints import ActiveConstraint
from parsec_tui.planning.planner import PlanningProblem, PlanResult
from parsec_tui.yamlio import FileError

EventCallback = Callable[[str, dict[str, Any]], None]


class Responder(Protocol):
    def explanation(self, iteration: int, last: PlanResult) -> str | None:
        """What went wrong, in the person's words; None to give up."""

    def answer(self, question: Question) -> Answer | None:
        """The reply to ``question``; None when the person has no more to say."""

    def mode(self, iteration: int) -> str:
        """"bound" or "cost" for the constraint this iteration finds."""

    def undo(self, iteration: int) -> int:
        """How many of the constraints added so far to drop before this iteration."""


class SimulatedResponder:
    """A truthful simulated user who wants the scenario's intended constraints."""

    def __init__(self, scenario, explanation: str | None = None, *, mode: str = "bound",
                 noise: float = 0.0, seed: int | None = 0):
        from parsec_tui.core.simulated_user import SimulatedUser

        if not scenario.intended:
            raise FileError(scenario.path, "the scenario names no intended fix for the simulated user")
        self.user = SimulatedUser(scenario.domain, scenario.intended, noise=noise, seed=seed)
        self.text = (explanation or scenario.example_explanation or "").strip()
        if not self.text:
            raise FileError(scenario.path, "no explanation given and the scenario has no example_explanation")
        self._mode = mode

    def explanation(self, iteration: int, last: PlanResult) -> str | None:
        return self.text

    def answer(self, question: Question) -> Answer | None:
        return self.user.respond(question)

    def mode(self, iteration: int) -> str:
        return self._mode

    def undo(self, iteration: int) -> int:
        return 0


class ScriptResponder:
    """Replays ``explain:`` / ``answer:`` lines of a script; bad answers name their line."""

    def __init__(self, script, explanation: str | None = None, scenario: Any = None):
        self.script = script
        self.override = explanation  # --explanation replaces the first explain: line
        self.scenario = scenario  # its vocabulary adapts recognition of turns that name a WAV file
        self._answers: list = []
        self._started = 0  # iterations whose explanation was taken
        self._left: list[int] = []  # answer lines a finished dialogue did not need

    def explanation(self, iteration: int, last: PlanResult) -> str | None:
        if iteration >= len(self.script.iterations):
            return None
        item = self.script.iterations[iteration]
        self._left += [a.line for a in self._answers]
        self._answers = list(item.answers)
        self._started = max(self._started, iteration + 1)
        if iteration == 0 and self.override:
            return self.override
        return self._heard(item.explanation, "free")

    def _heard(self, line, mode: str) -> str:
        """The line's text, or what is heard in the WAV file it names (relative to the script)."""
        if not line.text.strip().lower().endswith(".wav"):
            return line.text
        from pathlib import Path

        from parsec_tui.speech import SpeechError, script_turn_text

        try:
            return script_turn_text(line.text, Path(str(self.script.path)).parent, self.scenario, mode)
        except SpeechError as exc:
            raise FileError(self.script.path, str(exc), line.line) from None

    def answer(self, question: Question) -> Answer | None:
        if not self._answers:
            return None
        self._line = self._answers.pop(0)
        text = self._line.text
        if text.strip().lower().endswith(".wav"):
            from parsec_tui.speech import mode_for

            heard = self._heard(self._line, mode_for(question))  # the question's answer grammar
            self._line = type(self._line)(self._line.line, f"{text.strip()} (heard '{heard}')")
            text = heard
        try:
            return parse_answer(text, question)
        except AnswerError as exc:
            raise self.answer_error(question, exc) from None

    def answer_error(self, question: Question, exc: Exception) -> FileError:
        """The dialogue refused the last answer: blame its script line."""
        return FileError(self.script.path, f"'{self._line.text}' does not answer \"{question.text}\": {exc}",
                         self._line.line)

    def unused_lines(self) -> list[int]:
        """Script lines the session never used: answers after a dialogue had ended, and the
        explain:/answer: lines of iterations it never reached (repaired earlier, or out of turns)."""
        lines = self._left + [a.line for a in self._answers]
        for item in self.script.iterations[self._started:]:
            lines += [item.explanation.line] + [a.line for a in item.answers]
        return sorted(lines)

    def mode(self, iteration: int) -> str:
        return self.script.iterations[iteration].mode

    def undo(self, iteration: int) -> int:
        return self.script.iterations[iteration].undo_before

    def trailing_undo(self) -> int:
        """``undo`` lines after the last explanation: constraints taken back at the end
        (only when the session got that far)."""
        return self.script.trailing_undo if self._started >= len(self.script.iterations) else 0


@dataclass
class RepairOutcome:
    record: dict[str, Any]  # JSON-able, see ``repair``
    baseline: PlanResult
    final: PlanResult  # the last good plan (the baseline when nothing worked)
    active: list[ActiveConstraint] = field(default_factory=list)

    @property
    def repaired(self) -> bool:
        return bool(self.record["repaired"])


def repair(problem: PlanningProblem, scenario, responder: Responder, *, method: str = DEFAULT_METHOD,
           max_iterations: int = 3, tree=None, scorer=None, seed: int | None = 0,
           on_event: EventCallback | None = None, screen: bool | None = None) -> RepairOutcome:
    """Run Algorithm 1; returns the record

    ``{"scenario", "method", "baseline": {"success", "metrics", ...}, "iterations": [{"explanation",
    "constraint", "rendered", "mode", "yes_no_questions", "followups", "questions", "plan": {...}}],
    "repaired", "constraints"}``.
    """
    from parsec_tui.core.feedback import FeedbackScorer
    from parsec_tui.core.tree import ParsecTree

    emit = on_event or (lambda kind, data: None)
    baseline = problem.plan([], seed_from_last=False)
    record: dict[str, Any] = {"scenario": scenario.name, "method": method, "baseline": baseline.to_json(),
                              "iterations": [], "repaired": False, "constraints": []}
    emit("baseline", {"plan": baseline})
    if baseline.success:
        record["repaired"] = True
        record["note"] = "the trained skill already does what is needed; nothing to repair"
        return RepairOutcome(record, baseline, baseline)
    if baseline.trajectory is None:
        record["note"] = f"the trained skill could not be planned: {baseline.fault}"
        return RepairOutcome(record, baseline, baseline)

    tree = tree or ParsecTree.build(scenario.domain)
    scorer = scorer or FeedbackScorer(scenario.domain)
    grounding = baseline.grounding
    # The feasibility screen (planning.screen) for the first dialogue: from the cache, or
    # computed now with screen=True; screen=False never uses it.
    first_grounding = grounding
    if screen is not False and grounding is not None:
        from parsec_tui.planning.screen import attach

        first_grounding = attach(baseline, scenario, problem, compute=bool(screen), live=True,
                                 on_compute=lambda: emit("screening", {}))  # the first time: 20-60 s
    active: list[ActiveConstraint] = []
    final = baseline
    last = baseline
    for iteration in range(max_iterations):
        explanation = responder.explanation(iteration, last)
        if explanation is None:
            record["gave_up"] = True
            break
        for _ in range(min(responder.undo(iteration), len(active))):
            dropped = active.pop()
            emit("undo", {"constraint": dropped.key})
        dialogue = Dialogue(tree, scorer, explanation, method, seed=seed, exclude=[a.key for a in active],
                            grounding=first_grounding if not active else grounding)
        emit("explanation", {"text": explanation, "iteration": iteration})
        question = dialogue.question
        while question is not None:
            answer = responder.answer(question)
            if answer is None:
                break  # the person had nothing more to say: this dialogue finds nothing
            emit("question", {"question": question, "answer": answer})
            try:
                question = dialogue.answer(answer)
            except AnswerError as exc:
                explain = getattr(responder, "answer_error", None)
                raise (explain(question, exc) if explain else exc) from None
        outcome = dialogue.outcome
        entry: dict[str, Any] = {"explanation": explanation, "constraint": None, "mode": None,
                                 "yes_no_questions": dialogue.state.yes_no_questions,
                                 "followups": dialogue.state.followups, "plan": None}
        if outcome is None or not outcome.found:
            entry["note"] = "the dialogue found no constraint"
            record["iterations"].append(entry)
            emit("no_constraint", {"entry": entry})
            continue
        entry["questions"] = outcome.to_json(scenario.domain)["questions"]
        constraint = outcome.constraint
        mode = responder.mode(iteration)
        for found in outcome.constraints:  # eig-multi may find several in one turn
            active.append(ActiveConstraint(found, mode))
            emit("constraint", {"constraint": found, "mode": mode})
        entry.update(constraint=constraint.key, rendered=constraint.render(scenario.domain), mode=mode,
                     values=dict(constraint.lifted))
        if len(outcome.constraints) > 1:
            entry["constraints"] = [c.key for c in outcome.constraints]
        plan = problem.plan(active)
        last = plan
        entry["plan"] = plan.to_json()
        record["iterations"].append(entry)
        emit("plan", {"plan": plan, "entry": entry})
        if not plan.solver_success or plan.constraint_violations:
            # These constraints cannot be met with the others: drop them, keep the last good plan.
            del active[len(active) - len(outcome.constraints):]
            entry["dropped"] = True
            continue
        final = plan
        if plan.success:
            record["repaired"] = True
            break
    trailing = min(getattr(responder, "trailing_undo", lambda: 0)(), len(active))
    if trailing:
        # The session ended by taking constraints back: the result is the plan without them.
        for _ in range(trailing):
            emit("undo", {"constraint": active.pop().key})
        final = problem.plan(active)
        record["undone_at_end"] = trailing
        record["repaired"] = bool(final.success)
    record["constraints"] = [{"constraint": a.key, "mode": a.mode, "values": dict(a.constraint.lifted)}
                             for a in active]
    record["final"] = final.to_json()
    return RepairOutcome(record, baseline, final, active)

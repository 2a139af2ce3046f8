"""One repair session: PARSEC Algorithm 1, step by step.

    session = RepairSession(planner, scenario, method="eig-multi")
    step = session.start()                    # plan the trained skill: PlanStep
    turn = session.explain("you spilled it")  # the first Question, or DialogueEnd
    while isinstance(turn, Question):
        turn = session.answer(reply(turn))    # AnswerError leaves the question standing
    if turn.added:
        step = session.replan()               # PlanStep: repaired? dropped?
    session.undo(); session.replan()          # take the last constraint back

Every driver uses this one loop: ``run`` and scripts through ``drive`` with a responder,
eval for the first dialogue's evidence, and the TUI (next) from its event loop. Each
step is synchronous and returns a typed value; the slow ones (``start``, ``replan``, the
first ``explain`` when the feasibility check is computed) take ``progress`` and
``cancelled`` callbacks so a UI can run them in a worker.

The policy for a constraint the robot cannot plan with (the solver finds no motion, or
the motion breaks the constraint between its checked points): the constraints added by
the last dialogue are taken back, the last plan that worked is kept, and the session
says so in one sentence (``PlanStep.message``), the same in every driver.

The evidence a dialogue gets: with no constraint added, the trained skill's failed plan
and (for the session's first dialogue, and then consistently) the feasibility check;
otherwise the latest plan that was kept. This layer imports no Drake: it talks to the
planner through the ``Planner`` protocol (``planning.ScenarioPlanner`` implements it).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol

from parsec_tui.core.dialogue import Dialogue, check_explanation
from parsec_tui.core.domain import MODES, ActiveConstraint
from parsec_tui.core.feedback import FeedbackScorer
from parsec_tui.core.grounding import Grounding
from parsec_tui.core.methods import DEFAULT_METHOD
from parsec_tui.core.state import Lexicon
from parsec_tui.core.tree import ParsecTree
from parsec_tui.core.turns import Answer, Outcome, Question
from parsec_tui.errors import AnswerError, FileError
from parsec_tui.session.log import SessionLog

if TYPE_CHECKING:
    from parsec_tui.planning.planner import PlanResult
    from parsec_tui.scenario import Scenario

Progress = Callable[[float, str], None]
Cancelled = Callable[[], bool]
EventCallback = Callable[[str, dict[str, Any]], None]


class Planner(Protocol):
    """What the session needs from a planner (``planning.ScenarioPlanner``)."""

    def plan(self, active: Sequence[ActiveConstraint], *, progress: Progress | None = None,
             cancelled: Cancelled | None = None, seed_from_last: bool = True) -> PlanResult:
        """Plan with ``active``; never raises for planning problems (``PlanResult.fault``)."""

    def grounding(self, plan: PlanResult) -> Grounding | None:
        """Evidence from ``plan`` for a dialogue; None without a trajectory."""

    def with_feasibility(self, baseline: PlanResult, *, compute: bool, live: bool = True,
                         on_compute: Callable[[], None] | None = None, running: bool = False) -> Grounding | None:
        """The baseline's evidence plus the feasibility check (from its cache, or computed
        now with ``compute``), or the plain evidence when there is none."""


GOAL_UNREACHABLE = "the trained skill cannot reach its goal"


def infeasible(plan: PlanResult) -> bool:
    """No motion with these constraints: the solver failed, or the motion breaks one of
    them between the points the planner checked."""
    return not plan.solver_success or bool(plan.constraint_violations)


def took_back_message(dropped: Sequence[ActiveConstraint], domain) -> str:
    """The one wording of the infeasible-constraint policy."""
    what = " and ".join(a.constraint.render(domain) for a in dropped)
    return (f"I could not plan a motion that does its task and can {what}, so I took "
            f"{'them' if len(dropped) > 1 else 'it'} back; the last plan that worked is kept. "
            "Say what went wrong in other words, or add it as a cost (mode: cost).")


@dataclass(frozen=True)
class PlanStep:
    """What one plan did to the session."""

    plan: PlanResult
    baseline: bool  # the trained skill's own plan (no constraint added)
    repaired: bool  # the skill works now
    kept: bool  # the plan is the session's current one (it was feasible)
    cancelled: bool = False
    dropped: tuple[ActiveConstraint, ...] = ()  # taken back by the infeasible-constraint policy
    message: str = ""  # one sentence for the person ("" when the plan speaks for itself)


@dataclass(frozen=True)
class DialogueEnd:
    """A dialogue finished: what it found, now active (``added``)."""

    outcome: Outcome
    added: tuple[ActiveConstraint, ...]
    entry: dict[str, Any]  # the iteration's record (JSON-able)


@dataclass
class RepairSession:
    planner: Planner
    scenario: Scenario
    method: str = DEFAULT_METHOD
    seed: int | None = 0
    feasibility: bool | None = None  # True: compute if needed; None: use it when cached; False: never
    tree: ParsecTree | None = None
    scorer: FeedbackScorer | None = None
    lexicon: Lexicon | None = None
    on_feasibility: Callable[[], None] | None = None  # called before the check is computed (20-60 s)
    live_previews: bool = True  # a proposal the check did not plan is re-planned for its preview (not in eval)
    log: SessionLog | None = None  # the session log (JSON lines); session.script writes it as a replayable script

    active: list[ActiveConstraint] = field(default_factory=list)
    baseline: PlanResult | None = None
    current: PlanResult | None = None  # the latest plan that was kept (the last good plan)
    last: PlanResult | None = None  # the latest plan, kept or not
    dialogue: Dialogue | None = None
    feasibility_used: bool | None = None  # decided by the first dialogue, then kept
    record: dict[str, Any] = field(default_factory=dict)
    _pending: list[ActiveConstraint] = field(default_factory=list)  # added since the last kept plan
    _entry: dict[str, Any] | None = None
    _mode: str = "bound"
    _evidence: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.tree = self.tree or ParsecTree.build(self.scenario.domain)
        self.scorer = self.scorer or FeedbackScorer(self.scenario.domain)
        self.record = {"scenario": self.scenario.name, "method": self.method, "baseline": None,
                       "iterations": [], "repaired": False, "constraints": []}
        self.log = self.log if self.log is not None else SessionLog(path=None)
        self.log.write("scenario", name=self.scenario.name, path=str(self.scenario.path), method=self.method,
                       seed=self.seed)

    # ------------------------------------------------------------------ state
    @property
    def domain(self):
        return self.scenario.domain

    @property
    def question(self) -> Question | None:
        return self.dialogue.question if self.dialogue is not None else None

    @property
    def repaired(self) -> bool:
        return bool(self.current is not None and self.current.success)

    @property
    def can_plan(self) -> bool:
        """Was there a trained skill to start from (its own plan was found)?"""
        return self.baseline is not None and self.baseline.trajectory is not None and not self.goal_unreachable

    @property
    def goal_unreachable(self) -> bool:
        """The solver ran on the trained skill alone, with nothing added, and found no motion:
        the scenario's skill cannot be done (its goal out of reach, or inside something), so
        no constraint a person adds can repair it, and there is no good plan to keep."""
        plan = self.baseline
        return plan is not None and plan.trajectory is not None and not plan.solver_success

    # ------------------------------------------------------------------ steps
    def start(self, *, progress: Progress | None = None, cancelled: Cancelled | None = None) -> PlanStep:
        """Plan the trained skill with no constraint (Algorithm 1, line 1)."""
        plan = self.planner.plan([], progress=progress, cancelled=cancelled, seed_from_last=False)
        self.baseline = self.current = self.last = plan
        self.record["baseline"] = plan.to_json()
        self._log_plan(plan, baseline=True)
        message = ""
        if plan.success:
            self.record["repaired"] = True
            message = self.record["note"] = "the trained skill already does what is needed; nothing to repair"
        elif plan.trajectory is None:
            message = self.record["note"] = f"the trained skill could not be planned: {plan.fault}"
        elif self.goal_unreachable:
            self.record["goal_unreachable"] = True
            message = self.record["note"] = f"skill.goal: {GOAL_UNREACHABLE} ({plan.fault})"
        return PlanStep(plan, baseline=True, repaired=plan.success, kept=True, message=message)

    def evidence(self) -> Grounding | None:
        """What the next dialogue knows of the failure (see the module docstring)."""
        if self.baseline is None:
            return None
        if not self.active:
            if self.feasibility is False or self.feasibility_used is False:
                return self._grounding_of(self.baseline)
            if "feasibility" not in self._evidence:
                self._evidence["feasibility"] = self.planner.with_feasibility(
                    self.baseline, compute=bool(self.feasibility), live=self.live_previews,
                on_compute=self.on_feasibility)
            return self._evidence["feasibility"]
        return self._grounding_of(self.current or self.baseline)

    def _grounding_of(self, plan: PlanResult) -> Grounding | None:
        cached = self._evidence.get("plan")
        if cached is not None and cached[0] is plan:
            return cached[1]
        grounding = self.planner.grounding(plan)
        self._evidence["plan"] = (plan, grounding)
        return grounding

    def explain(self, text: str, *, mode: str = "bound") -> Question | DialogueEnd:
        """Start a dialogue on the person's explanation; its first question, or its end."""
        if mode not in MODES:
            raise ValueError(f"mode must be one of {MODES}, not {mode!r}")
        check_explanation(text)  # before the feasibility check or any scoring
        self.log.write("explanation", text=text)
        evidence = self.evidence()
        if not self.active and self.feasibility_used is None:
            self.feasibility_used = bool(getattr(evidence, "feasibility", None))
            self.log.write("feasibility", used=self.feasibility_used)
        self._mode = mode
        self.dialogue = Dialogue(self.tree, self.scorer, text, self.method, seed=self.seed,
                                 exclude=[a.key for a in self.active], grounding=evidence, lexicon=self.lexicon)
        self._entry = {"explanation": text, "constraint": None, "mode": None, "yes_no_questions": 0,
                       "followups": 0, "plan": None}
        self.record["iterations"].append(self._entry)
        return self._turn()

    def answer(self, answer: Answer | str) -> Question | DialogueEnd:
        """Answer the pending question. AnswerError (the answer cannot be read) leaves it standing."""
        if self.dialogue is None or self.dialogue.question is None:
            raise AnswerError("There is no question to answer; say what went wrong first.")
        question = self.dialogue.question
        self.dialogue.answer(answer)  # raises AnswerError before anything changes
        accepted = self.dialogue.state.turns[-1][1] if self.dialogue.state.turns else None
        self.log.write("answer", text=answer if isinstance(answer, str) else answer.text,
                       kind=getattr(accepted, "kind", None), value=getattr(accepted, "value", None),
                       question=question.text)
        return self._turn()

    def stop_dialogue(self) -> DialogueEnd:
        """The person has no more to say: the dialogue ends with what it found (nothing)."""
        if self.dialogue is None:
            raise AnswerError("There is no dialogue to stop.")
        outcome = self.dialogue.outcome or Outcome([], self.dialogue.state.yes_no_questions,
                                                   self.dialogue.state.followups, list(self.dialogue.state.turns),
                                                   self.method, self.dialogue.explanation)
        return self._finish(outcome)

    def _turn(self) -> Question | DialogueEnd:
        assert self.dialogue is not None
        if self.dialogue.question is not None:
            return self.dialogue.question
        return self._finish(self.dialogue.outcome)

    def _finish(self, outcome: Outcome) -> DialogueEnd:
        entry = self._entry if self._entry is not None else {}
        state = self.dialogue.state if self.dialogue is not None else None
        entry["yes_no_questions"] = state.yes_no_questions if state else outcome.yes_no_questions
        entry["followups"] = state.followups if state else outcome.followups
        self.dialogue = None
        self.log.write("outcome", **outcome.to_json(self.domain))
        if not outcome.found:
            entry["note"] = "the dialogue found no constraint"
            return DialogueEnd(outcome, (), entry)
        entry["questions"] = outcome.to_json(self.domain)["questions"]
        constraint = outcome.constraint
        added = tuple(ActiveConstraint(c, self._mode) for c in outcome.constraints)  # eig-multi may find several
        self.active.extend(added)
        self._pending.extend(added)
        for item in added:
            self.log.write("constraint", constraint=item.key, text=item.constraint.render(self.domain), mode=item.mode)
        entry.update(constraint=constraint.key, rendered=constraint.render(self.domain), mode=self._mode,
                     values=dict(constraint.lifted))
        if len(outcome.constraints) > 1:
            entry["constraints"] = [c.key for c in outcome.constraints]
        return DialogueEnd(outcome, added, entry)

    def replan(self, *, progress: Progress | None = None, cancelled: Cancelled | None = None) -> PlanStep:
        """Plan with the active constraints (Algorithm 1, line 14) and apply the policy."""
        plan = self.planner.plan(list(self.active), progress=progress, cancelled=cancelled)
        self.last = plan
        self._log_plan(plan, baseline=False)
        if self._entry is not None and self._entry.get("plan") is None and self._entry.get("constraint"):
            self._entry["plan"] = plan.to_json()
        if cancelled is not None and cancelled():
            return PlanStep(plan, baseline=False, repaired=False, kept=False, cancelled=True,
                            message="Planning was cancelled; the constraints stay and the last plan is kept.")
        if infeasible(plan):
            dropped = tuple(self._pending)
            if dropped:
                for item in dropped:
                    self.active.remove(item)
                self.log.write("dropped", constraints=[a.key for a in dropped])
                if self._entry is not None and self._entry.get("constraint"):
                    self._entry["dropped"] = True
            self._pending.clear()
            message = took_back_message(dropped, self.domain) if dropped else ""
            return PlanStep(plan, baseline=False, repaired=False, kept=False, dropped=dropped, message=message)
        self._pending.clear()
        self.current = plan
        self.record["repaired"] = bool(plan.success)
        return PlanStep(plan, baseline=False, repaired=plan.success, kept=True)

    def undo(self) -> ActiveConstraint | None:
        """Take back the constraint added last (the driver re-plans)."""
        if not self.active:
            return None
        item = self.active.pop()
        if item in self._pending:
            self._pending.remove(item)
        self.log.write("undo", constraint=item.key)
        return item

    def remove(self, index: int) -> ActiveConstraint | None:
        if not 0 <= index < len(self.active):
            return None
        item = self.active.pop(index)
        if item in self._pending:
            self._pending.remove(item)
        self.log.write("remove_constraint", constraint=item.key)
        return item

    def set_mode(self, index: int, mode: str) -> ActiveConstraint | None:
        if mode not in MODES or not 0 <= index < len(self.active):
            return None
        old = self.active[index]
        item = self.active[index] = ActiveConstraint(old.constraint, mode)
        if old in self._pending:
            self._pending[self._pending.index(old)] = item
        self.log.write("mode", constraint=item.key, mode=mode)
        return item

    def _log_plan(self, plan: PlanResult, baseline: bool) -> None:
        self.log.write("plan", baseline=baseline, success=plan.success, metrics=dict(plan.metrics),
                       violations=list(plan.violations), fault=plan.fault,
                       constraints=[a.key for a in self.active])

    def finish(self) -> dict[str, Any]:
        """The session's record (JSON-able), with the constraints that stand and the final plan."""
        self.record["constraints"] = [{"constraint": a.key, "mode": a.mode, "values": dict(a.constraint.lifted)}
                                      for a in self.active]
        if self.current is not None:
            self.record["final"] = self.current.to_json()
        return self.record


# ---------------------------------------------------------------------- responders


class Responder(Protocol):
    def explanation(self, iteration: int, last: PlanResult) -> str | None:
        """What went wrong, in the person's words; None to give up."""

    def answer(self, question: Question) -> Answer | None:
        """The reply to ``question``; None when the person has no more to say."""

    def mode(self, iteration: int) -> str:
        """"bound" or "cost" for the constraint this iteration finds."""

    def undo(self, iteration: int) -> int:
        """How many of the constraints added so far to drop before this iteration."""

    def trailing_undo(self) -> int:
        """How many constraints to take back once the session has ended."""

    def answer_error(self, question: Question, exc: AnswerError) -> Exception:
        """The error to raise for an answer the dialogue refused."""


class SimulatedResponder:
    """A truthful simulated user who wants the scenario's intended constraints."""

    def __init__(self, scenario: Scenario, explanation: str | None = None, *, mode: str = "bound",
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

    def trailing_undo(self) -> int:
        return 0

    def answer_error(self, question: Question, exc: AnswerError) -> Exception:
        return exc


@dataclass
class RepairOutcome:
    record: dict[str, Any]  # JSON-able, see ``drive``
    baseline: PlanResult
    final: PlanResult  # the last good plan (the baseline when nothing worked)
    active: list[ActiveConstraint] = field(default_factory=list)

    @property
    def repaired(self) -> bool:
        return bool(self.record["repaired"])


def drive(session: RepairSession, responder: Responder, *, max_iterations: int = 3,
          on_event: EventCallback | None = None) -> RepairOutcome:
    """Algorithm 1 with a responder in the person's place; returns the record

    ``{"scenario", "method", "baseline": {"success", "metrics", ...}, "iterations": [{"explanation",
    "constraint", "rendered", "mode", "yes_no_questions", "followups", "questions", "plan": {...}}],
    "repaired", "constraints", "final"}``.
    """
    emit = on_event or (lambda kind, data: None)
    start = session.start()
    emit("baseline", {"plan": start.plan})
    if start.repaired or not session.can_plan:
        return RepairOutcome(session.finish(), start.plan, start.plan)
    for iteration in range(max_iterations):
        explanation = responder.explanation(iteration, session.last)
        if explanation is None:
            session.record["gave_up"] = True
            break
        undone = [session.undo() for _ in range(min(responder.undo(iteration), len(session.active)))]
        for item in undone:
            emit("undo", {"constraint": item.key})
        if undone:
            emit("plan", {"plan": session.replan().plan, "entry": None})  # as the TUI does after an undo
        turn = session.explain(explanation, mode=responder.mode(iteration))
        emit("explanation", {"text": explanation, "iteration": iteration})
        while isinstance(turn, Question):
            answer = responder.answer(turn)
            if answer is None:
                turn = session.stop_dialogue()  # the person had nothing more to say
                break
            emit("question", {"question": turn, "answer": answer})
            try:
                turn = session.answer(answer)
            except AnswerError as exc:
                raise responder.answer_error(turn, exc) from None
        if not turn.added:
            emit("no_constraint", {"entry": turn.entry})
            continue
        for item in turn.added:
            emit("constraint", {"constraint": item.constraint, "mode": item.mode})
        step = session.replan()
        emit("plan", {"plan": step.plan, "entry": turn.entry})
        if step.dropped:
            emit("dropped", {"constraints": list(step.dropped), "message": step.message})
        if step.repaired:
            break
    trailing = min(responder.trailing_undo(), len(session.active))
    if trailing:
        # The session ended by taking constraints back: the result is the plan without them.
        for _ in range(trailing):
            emit("undo", {"constraint": session.undo().key})
        session.replan()
        session.record["undone_at_end"] = trailing
    record = session.finish()
    return RepairOutcome(record, session.baseline, session.current, list(session.active))


__all__ = ["GOAL_UNREACHABLE", "DialogueEnd", "PlanStep", "Planner", "RepairOutcome", "RepairSession", "Responder",
           "SimulatedResponder", "drive", "infeasible", "took_back_message"]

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
otherwise the latest plan that was kept, with the check's verdicts on each candidate
alone when the first dialogue used it (``core.grounding.CheckedAlone``: what the robot
cannot do alone it cannot do with more constraints). This layer imports no Drake: it talks to the
planner through the ``Planner`` protocol (``planning.ScenarioPlanner`` implements it).
"""

from __future__ import annotations

import logging
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol

from parsec_tui.core.dialogue import Dialogue, check_explanation, names_other_thing
from parsec_tui.core.domain import MODES, ActiveConstraint, Constraint
from parsec_tui.core.feedback import FeedbackScorer
from parsec_tui.core.grounding import CheckedAlone, Grounding, carries_check
from parsec_tui.core.methods import DEFAULT_METHOD
from parsec_tui.core.state import Lexicon
from parsec_tui.core.tree import ParsecTree
from parsec_tui.core.answers import asks_why, parse_answer, polarity
from parsec_tui.core.grounding import FAMILY_BOUND
from parsec_tui.core.turns import CHOICE, YES_NO, Answer, Outcome, Question
from parsec_tui.core.text import words
from parsec_tui.core.units import format_quantity
from parsec_tui.core.value_changes import display_round, read_value_change
from parsec_tui.errors import AnswerError, FileError
from parsec_tui.logs import record
from parsec_tui.session.log import SessionLog

log = logging.getLogger(__name__)

NEAREST_PROBES = 4  # plans to find the nearest value the planner can do (bisection, ~11% apart on 5x)

if TYPE_CHECKING:
    from parsec_tui.planning.planner import PlanResult
    from parsec_tui.scenario import Scenario

Progress = Callable[[float, str], None]
Cancelled = Callable[[], bool]
EventCallback = Callable[[str, dict[str, Any]], None]


class Planner(Protocol):
    """What the session needs from a planner (``planning.ScenarioPlanner``)."""

    def plan(self, active: Sequence[ActiveConstraint], *, progress: Progress | None = None,
             cancelled: Cancelled | None = None, seed_from_last: bool = True,
             remember: bool = True) -> PlanResult:
        """Plan with ``active``; never raises for planning problems (``PlanResult.fault``).
        ``remember=False``: a probe, which never becomes the plan re-plans start from."""

    def grounding(self, plan: PlanResult) -> Grounding | None:
        """Evidence from ``plan`` for a dialogue; None without a trajectory."""

    def with_feasibility(self, baseline: PlanResult, *, compute: bool, live: bool = True,
                         on_compute: Callable[[], None] | None = None, running: bool = False) -> Grounding | None:
        """The baseline's evidence plus the feasibility check (from its cache, or computed
        now with ``compute``), or the plain evidence when there is none."""


GOAL_UNREACHABLE = "the trained skill cannot reach its goal"


def not_planned(plan: PlanResult) -> bool:
    """The planner returned no motion and says why (``fault``): there is no run to repair.
    A plan without a fault and without a motion (eval's ``rounds.NotPlanned``: nothing is
    planned at all) still has a skill to repair."""
    return plan.trajectory is None and bool(plan.fault)


def infeasible(plan: PlanResult) -> bool:
    """No motion with these constraints: the solver failed, or the motion breaks one of
    them between the points the planner checked."""
    return not plan.solver_success or bool(plan.constraint_violations)


def changed_back_message(changes: Sequence["ValueChanged"], domain) -> str:
    """The policy's wording when the plan that failed was a value change: the old value stays."""
    parts = []
    for change in changes:
        asked = change.new.constraint.render(domain)
        if change.old is not None:
            parts.append(f"I could not plan a motion that does its task and can {asked}, so I kept "
                         f"the value before: I {change.old.constraint.render(domain)}.")
        else:
            parts.append(f"I could not plan a motion that does its task and can {asked} either.")
    return " ".join(parts)


def took_back_message(dropped: Sequence[ActiveConstraint], domain, advice: bool = True) -> str:
    """The one wording of the infeasible-constraint policy (``advice``: say what to try;
    not when the session offers the nearest value it can do instead)."""
    what = " and ".join(a.constraint.render(domain) for a in dropped)
    message = (f"I could not plan a motion that does its task and can {what}, so I took "
               f"{'them' if len(dropped) > 1 else 'it'} back; the last plan that worked is kept.")
    if advice:
        message += f" {ADVICE}"
    return message


def kept_some_message(kept: Sequence[ActiveConstraint], dropped: Sequence[ActiveConstraint], domain,
                      advice: bool = True) -> str:
    """The policy's wording when some of the constraints found at once plan and the rest do not."""
    said = lambda items: " and ".join(a.constraint.render(domain) for a in items)  # noqa: E731
    message = (f"I could not plan a motion that does its task and can {said([*kept, *dropped])} together, "
               f"so I will {said(kept)}, and I took back: {said(dropped)}.")
    if advice:
        message += f" {ADVICE}"
    return message


ADVICE = "Say what went wrong in other words."  # after a constraint was taken back (a bound is offered as a cost)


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
    offer: Question | None = None  # after a failed plan: the nearest value the planner can do, to confirm
    changed: tuple[ValueChanged, ...] = ()  # value changes this plan tried


@dataclass(frozen=True)
class ValueChanged:
    """The value of a constraint in force changed ("30 cm is enough"): from ``old`` (None
    when it was taken back by the last plan, and comes back with the new value) to ``new``."""

    old: ActiveConstraint | None
    new: ActiveConstraint
    before: float | None  # the old value, SI
    after: float  # the new value, SI
    how: str  # how the value was read or chosen, for the person ("40 cm, a bit less than 50 cm")
    chosen: bool = False  # the robot picked the value for words that said no amount (``_past_in_force``)


@dataclass(frozen=True)
class DialogueEnd:
    """A dialogue finished: what it found, now active (``added``). A value change of the
    constraint in play ends a turn the same way, with ``changed`` saying what changed."""

    outcome: Outcome
    added: tuple[ActiveConstraint, ...]
    entry: dict[str, Any]  # the iteration's record (JSON-able)
    changed: tuple[ValueChanged, ...] = ()
    message: str = ""  # one sentence for the person ("" when there is nothing to add)


@dataclass(frozen=True)
class Reason:
    """The answer to a "why?": the reason for the open question (which stays open), or,
    with no question open, what the last fix changed. Not an answer; no question counted."""

    text: str
    question: Question | None  # the question still open (None: none was)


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
    offer: Question | None = None  # the session's own question: the nearest value, or the fix as a cost
    _offer_for: ActiveConstraint | None = None
    _offer_kind: str = ""  # "nearest" (a value the planner can do), "cost" (the fix preferred, not promised),
    # "part" (the bound on a part of the whole, which planned no nearer), or "repeat" (the
    # sentence that found the constraint in play said again: more of it?)
    _changes: list[ValueChanged] = field(default_factory=list)  # value changes since the last kept plan
    _offer_why: str = ""  # how the offer's value was found, for a "why?"
    _offer_part: Any = None  # "part": the bound offered on a part of the whole taken back
    _offer_declined: tuple[str, ...] = ()  # "part": the parts offered so far
    _offer_said: str = ""  # "repeat": the sentence said again, and its mode and value change
    _offer_mode: str = "bound"
    _offer_how: str = ""
    last_dropped: tuple[ActiveConstraint, ...] = ()  # what the last plan took back (the value in play)
    _heard: list[tuple[int, str]] = field(default_factory=list)  # the person's yes/no answers so far (node id, kind)
    # the keys of the last dialogue's constraints whose value the person left to the robot
    # ("no idea, you decide": ``Answer.chosen``)
    _picked: frozenset[str] = frozenset()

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
        """The pending question: the session's offer after a failed plan, else the dialogue's."""
        if self.offer is not None:
            return self.offer
        return self.dialogue.question if self.dialogue is not None else None

    @property
    def repaired(self) -> bool:
        return bool(self.current is not None and self.current.success)

    @property
    def can_plan(self) -> bool:
        """Was there a trained skill to start from (its own plan was found)?"""
        return self.baseline is not None and not not_planned(self.baseline) and not self.goal_unreachable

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
        elif not_planned(plan):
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
        grounding = self._grounding_of(self.current or self.baseline)
        check = self._evidence.get("feasibility") if self.feasibility_used else None
        if grounding is None or check is None:
            return grounding
        # a later round: the plan in force, and what the check found of each candidate alone
        return CheckedAlone(grounding, check)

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
        self._close_offer()
        in_play = self.value_change_in_play(text)
        if in_play is not None and self._found_by(text, in_play[0]):
            return self._repeat_offer(*in_play, text, mode)  # more of it, or something else? asked
        if in_play is not None:  # "ok, keep 30 cm from me then": the value, not a new search
            item, change = in_play
            return self._apply_change(item, change.value, change.describe(), text, chosen=change.chosen)
        return self._start_dialogue(text, mode)

    def _start_dialogue(self, text: str, mode: str, note: str | None = None) -> Question | DialogueEnd:
        evidence = self.evidence()
        if not self.active and self.feasibility_used is None:
            self.feasibility_used = carries_check(evidence)
            self.log.write("feasibility", used=self.feasibility_used)
        self._mode = mode
        self.dialogue = Dialogue(self.tree, self.scorer, text, self.method, seed=self.seed,
                                 exclude=[a.key for a in self.active], grounding=evidence, lexicon=self.lexicon,
                                 heard=self._heard)
        self._entry = {"explanation": text, "constraint": None, "mode": None, "yes_no_questions": 0,
                       "followups": 0, "plan": None}
        if note:
            self._entry["note"] = note
        self.record["iterations"].append(self._entry)
        return self._turn()

    def answer(self, answer: Answer | str) -> Question | DialogueEnd | Reason:
        """Answer the pending question. AnswerError (the answer cannot be read) leaves it standing;
        so does a "why?", which returns the Reason.

        The answer may change the value of the constraint in play instead: at the offer
        after a failed plan ("yes", "35 cm then"), or, at a question that proposes no
        constraint, for the constraint added last ("30 cm is enough"), which ends the
        dialogue the person has moved on from."""
        if asks_why(answer if isinstance(answer, str) else "") or getattr(answer, "kind", None) == "why":
            self.log.write("why", question=self.question.text if self.question is not None else None)
            return Reason(self.why(), self.question)
        if self.offer is not None:
            return self._answer_offer(answer)
        if self.dialogue is None or self.dialogue.question is None:
            raise AnswerError("There is no question to answer; say what went wrong first.")
        question = self.dialogue.question
        if isinstance(answer, str) and question.proposed is None and question.kind != CHOICE and not question.parts:
            in_play = self.value_change_in_play(answer, polar=False)
            if in_play is not None:
                item, change = in_play
                self.log.write("answer", text=answer, kind="value_change", value=change.value,
                               question=question.text)
                self.dialogue = None
                if self._entry is not None:
                    self._entry["note"] = "the person changed a value instead"
                return self._apply_change(item, change.value, change.describe(), answer)
        self.dialogue.answer(answer)  # raises AnswerError before anything changes
        accepted = self.dialogue.state.turns[-1][1] if self.dialogue.state.turns else None
        self.log.write("answer", text=answer if isinstance(answer, str) else answer.text,
                       kind=getattr(accepted, "kind", None), value=getattr(accepted, "value", None),
                       question=question.text)
        return self._turn()

    # ------------------------------------------------------------------ why?
    def why(self) -> str:
        """Why the open question is asked (the dialogue's reasons, or how the offer's value
        was found); with none open, what the last change did, with the measurements
        before and now."""
        if self.offer is not None:
            if self._offer_kind == "cost":
                return ("I could not plan a motion that does its task and can do this as a bound. As a cost, "
                        "the planner keeps the task and gets as near to it as it can; I planned it that way once "
                        "to see that it works.")
            return self._offer_why or "It is the nearest value I could plan."
        if self.dialogue is not None and self.dialogue.question is not None:
            return self.dialogue.why()
        return self.what_changed()

    def what_changed(self) -> str:
        """"I added: keep the cup upright (tilt at most 20°). The largest tilt from vertical
        was 62°, now 16°. The skill works now." From the trained skill's plan and the plan in force."""
        if self.baseline is None:
            return "I have not run the skill yet."
        parts = []
        if self.last is not None and self.last is not self.current and self.last_dropped:
            what = " and ".join(a.constraint.render(self.domain) for a in self.last_dropped)
            parts.append(f"The last plan failed ({self.last.fault or 'no motion'}), so I took back: {what}.")
        if not self.active:
            parts.append("Nothing is added yet: say what went wrong, and I will ask until I know what to add.")
            return " ".join(parts)
        parts.append("I added: " + "; ".join(a.constraint.render(self.domain) + ("" if a.mode == "bound" else
                                                                                 " (as a cost)")
                                             for a in self.active) + ".")
        before_g = self.planner.grounding(self.baseline)
        now_g = self._grounding_of(self.current) if self.current is not None else None
        for item in self.active:
            c = item.constraint
            lifted = self._value_type(c)
            unit = (self.domain.types[lifted].unit or "") if lifted else ""
            try:
                before = before_g.measured(c) if before_g is not None else None
                now = now_g.measured(c) if now_g is not None else None
                quantity = getattr(now_g or before_g, "quantity", lambda _: None)(c)
                if before is not None and now is not None and quantity and not lifted:
                    # no value of its own ("keep the cup above the bowl"): the planner's words and unit
                    words = [getattr(g, "noticed", lambda _: None)(c) for g in (before_g, now_g)]
                    if all(w and w.startswith(quantity) for w in words):
                        before, now = (w[len(quantity):].strip() for w in words)
            except Exception as exc:  # a planner fault: the change is said without its numbers
                record(log, f"what changed: measured({c.key})", exc, logging.WARNING)
                continue
            if before is None or now is None or not quantity:
                continue
            if lifted:
                before, now = format_quantity(unit, before), format_quantity(unit, now)
            if isinstance(before, str):
                parts.append(f"The {quantity} was {before}, now {now}.")
        if self.current is not None:
            if self.current.success:
                parts.append("The skill works now.")
            elif self.current.violations:
                parts.append(f"It still fails: {self.current.violations[0]}.")
        return " ".join(parts)

    def stop_dialogue(self) -> DialogueEnd:
        """The person has no more to say: the dialogue ends with what it found (nothing).
        The session's own offer (the nearest value) is declined the same way."""
        if self.dialogue is None and self.offer is not None:
            offer = self.offer
            self.decline_offer()
            return DialogueEnd(Outcome([], 0, 0, [], self.method, ""), (),
                               {"explanation": None, "constraint": None, "note": f"set aside: {offer.text}"})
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
        if state is not None:
            self._heard.extend(state.heard_answers())  # what the person said holds for the next dialogue
        entry["yes_no_questions"] = state.yes_no_questions if state else outcome.yes_no_questions
        entry["followups"] = state.followups if state else outcome.followups
        self.dialogue = None
        self.log.write("outcome", **outcome.to_json(self.domain))
        self._picked = frozenset(q.proposed.key for q, a in outcome.turns if getattr(a, "chosen", False)
                                 and getattr(q, "proposed", None) is not None)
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
        changes, self._changes = tuple(self._changes), []
        if infeasible(plan) and not changes and len(self._pending) > 1:
            kept = self._keep_what_plans(progress=progress, cancelled=cancelled)
            if kept is not None:
                return kept
        if infeasible(plan):
            dropped = tuple(self._pending)
            restored = []
            if dropped:
                for item in dropped:
                    change = next((c for c in changes if c.new == item), None)
                    if change is not None and change.old is not None:
                        self.active[self.active.index(item)] = change.old  # the value in force before stays
                        restored.append(change.old)
                    else:
                        self.active.remove(item)
                self.log.write("dropped", constraints=[a.key for a in dropped])
                if self._entry is not None and self._entry.get("constraint"):
                    self._entry["dropped"] = True
            self._pending.clear()
            self.last_dropped = dropped
            offer = None
            if dropped:
                removed = [a for a in dropped if all(r.key != a.key for r in restored)]  # not back at a value before
                offer = self._nearest_offer(dropped, progress=progress, cancelled=cancelled)
                picked = (changes and all(c.chosen for c in changes)
                          and {c.new.key for c in changes} == {a.key for a in dropped}) \
                    or (not changes and all(a.key in self._picked for a in dropped))
                if offer is not None and self._offer_kind == "nearest" and picked:
                    asked = [c.new.constraint for c in changes] if changes else [a.constraint for a in dropped]
                    return self._take_nearest(asked, plan, progress=progress, cancelled=cancelled)
                if offer is None:
                    offer = self._part_offer(dropped, progress=progress, cancelled=cancelled)
                if offer is None and len(removed) == len(dropped):
                    offer = self._cost_offer(removed, progress=progress, cancelled=cancelled)
            if dropped and changes:
                message = changed_back_message(changes, self.domain)
            else:
                message = took_back_message(dropped, self.domain, advice=offer is None) if dropped else ""
            return PlanStep(plan, baseline=False, repaired=False, kept=False, dropped=dropped, message=message,
                            offer=offer, changed=changes)
        self._pending.clear()
        self.last_dropped = ()
        self.current = plan
        self.record["repaired"] = bool(plan.success)
        message = self._changed_message(changes, plan) if changes else ""
        return PlanStep(plan, baseline=False, repaired=plan.success, kept=True, message=message, changed=changes)

    def _take_nearest(self, asked_for: Sequence[Constraint], failed: PlanResult, *, progress: Progress | None,
                      cancelled: Cancelled | None, lead: str = "") -> PlanStep:
        """The value that failed was the robot's own pick for words that said no amount
        ("Still too fast." read as 7 cm/s, ``_past_in_force``; "no idea, you decide" to a
        value question, ``Answer.chosen``), and a nearer value plans: the nearest is taken
        without asking, as the person asked for no amount the offer would weaken ("I can move
        the robot arm no faster than 11 cm/s here; shall I?" was one more question to the
        same wish), and the skill is re-planned with it. ``lead``: the policy's words said
        before it (``kept_some_message``: some of the constraints found at once planned)."""
        item, best = self._offer_for, self.offer.suggested
        unit = self.domain.types[self._value_type(item.constraint)].unit or ""
        self.log.write("nearest_taken", constraint=item.key, value=best)
        self._close_offer()
        # taken once: if the nearest fails on the real plan too, that is offered, not retaken
        self._picked = self._picked - {item.key}
        self._apply_change(item, best, f"{format_quantity(unit, best)}, the nearest value I can do", "")
        step = self.replan(progress=progress, cancelled=cancelled)
        asked = " and ".join(c.render(self.domain) for c in asked_for)
        said = (f"{lead} The nearest I can do is {format_quantity(unit, best)}." if lead else
                f"I could not plan a motion that does its task and can {asked}; the nearest I can do is "
                f"{format_quantity(unit, best)}.")
        return PlanStep(step.plan, baseline=False, repaired=step.repaired, kept=step.kept, cancelled=step.cancelled,
                        dropped=step.dropped, message=" ".join(m for m in (said, step.message) if m),
                        offer=step.offer, changed=step.changed)

    def _keep_what_plans(self, *, progress: Progress | None, cancelled: Cancelled | None) -> PlanStep | None:
        """A dialogue added several constraints at once ("keep the cup upright, and the arm
        at least 30 cm from Alex") and they do not plan together: keep those that do, in the
        order they were found, and take the rest back as the policy does a single one
        (offering the nearest value it can when one is taken back). A person who asked for
        two fixes and watched one of them fail still wants the other: taking both back made
        them ask for both again. None when nothing plans (each fails even alone): the policy
        takes them all back as before."""
        pending = list(self._pending)
        base = [a for a in self.active if a not in pending]
        kept: list[ActiveConstraint] = []
        for item in pending:
            if cancelled is not None and cancelled():
                return None
            probe = self.planner.plan([*base, *kept, item], cancelled=cancelled, remember=False)
            if not infeasible(probe):
                kept.append(item)
        if not kept:
            return None
        plan = self.planner.plan([*base, *kept], progress=progress, cancelled=cancelled)
        if infeasible(plan):  # not the probe's plan after all: the policy as before
            return None
        dropped = tuple(a for a in pending if a not in kept)
        for item in dropped:
            self.active.remove(item)
        self.log.write("dropped", constraints=[a.key for a in dropped])
        if self._entry is not None and self._entry.get("constraint") in {a.key for a in dropped}:
            self._entry["dropped"] = True
        self.last = plan
        self._log_plan(plan, baseline=False)
        self._pending.clear()
        self.current = plan
        self.record["repaired"] = bool(plan.success)
        self.last_dropped = dropped
        offer = self._nearest_offer(dropped, progress=progress, cancelled=cancelled)
        message = kept_some_message(kept, dropped, self.domain, advice=offer is None)
        if offer is not None and self._offer_kind == "nearest" and all(a.key in self._picked for a in dropped):
            # the value taken back was the robot's own pick ("no idea, you decide"): the nearest it
            # can do is taken without asking, as ``replan`` does for a single constraint
            return self._take_nearest([a.constraint for a in dropped], plan, progress=progress, cancelled=cancelled,
                                      lead=message)
        if offer is None:
            offer = self._cost_offer(dropped, progress=progress, cancelled=cancelled)
            message = kept_some_message(kept, dropped, self.domain, advice=offer is None)
        return PlanStep(plan, baseline=False, repaired=plan.success, kept=True, dropped=dropped, message=message,
                        offer=offer)

    # ------------------------------------------------------------------ values in play
    def in_play(self) -> list[ActiveConstraint]:
        """The constraints a value change may be about, most likely first: what the last
        plan took back (the person answers its failure), then the ones added last."""
        out = [a for a in reversed(self.last_dropped)]
        out += [a for a in reversed(self.active) if a.key not in {d.key for d in out}]
        return [a for a in out if self._value_type(a.constraint) is not None]

    def _value_type(self, constraint) -> str | None:
        lifted = constraint.lifted_types(self.domain)
        return lifted[0] if len(lifted) == 1 else None

    def _measured(self, constraint) -> float | None:
        plan = self.current or self.baseline
        grounding = self._grounding_of(plan) if plan is not None else None
        if grounding is None:
            return None
        try:
            value = grounding.measured(constraint)
        except Exception as exc:  # a planner fault: a relative change then has nothing to go by
            record(log, f"measured({constraint.key})", exc, logging.WARNING)
            return None
        return value if value is not None and math.isfinite(value) and value > 0 else None

    def value_change_in_play(self, text: str, polar: bool = True):
        """(the constraint in play, the ValueChange ``text`` asks of it), or None when the
        text asks for none: it names no value or direction of the constraint's kind, or it
        names a thing the constraint is not about ("30 cm from the child" is a new wish).
        ``polar=False``: a yes or no in it makes it an answer to the question, not a change."""
        if not polar and polarity(text) in ("yes", "no"):
            return None
        tried: set[str] = set()
        for item in self.in_play():
            # the one in play, or, when its kind of value reads no change ("Still too close."
            # with a speed added last), the latest of the kind the words change: words of one
            # dimension ("close" a distance) name which; guessing among several of one kind
            # would surprise, so only the latest of each kind is read
            c = item.constraint
            lifted = self._value_type(c)
            if lifted in tried:
                continue
            tried.add(lifted)
            change = read_value_change(text, lifted, current=c.value(lifted), measured=self._measured(c),
                                       bound=FAMILY_BOUND.get(c.function.name))
            if change is None:
                continue
            if names_other_thing(text, c, self.domain, self.scorer):
                return None
            if change.value is None or not change.value > 0:
                return None
            current = c.value(lifted)
            if current is not None and display_round(lifted, change.value) == display_round(lifted, current):
                # the value in force, asked again ("back off to at least 30 cm" while 30 cm is
                # kept): no change, so the person is saying what still goes wrong, a new explanation
                return None
            if item in self.last_dropped and self._tightens(c, lifted, change.value):
                # The planner could not do this constraint even at its value: asking for
                # more of it ("you came too close to me" after 3 m failed) cannot be a
                # change to it, so the text is read as what it says, a new explanation.
                return None
            return item, self._past_in_force(item, lifted, change)
        return None

    def _past_in_force(self, item: ActiveConstraint, lifted: str, change):
        """A plain direction that asks more of a value in force the plan keeps ("Still too
        close." with the arm kept 14 cm from the child): the person has seen that value and
        says it is not enough, and did not say by how much. All the robot knows is that the
        limit they want lies past what the plan in force keeps and within the limits people
        plausibly ask for (``THRESHOLD_RANGE``, the dialogue's prior, log-uniform), so the new
        value halves that range (its median given what was seen: 14 cm kept -> 37 cm, with
        1 m the farthest limit people ask for): a person then finds their limit in a round
        or two, where the direction's own step (1.5 times) took a round for each half again.
        A degree word ("a bit closer", "much farther") says how much, and is kept as read;
        so is a change that asks less, or of a value the last plan could not keep."""
        from parsec_tui.core.grounding import THRESHOLD_RANGE
        from parsec_tui.core.value_changes import PLAIN_STEP, SMALL_STEP, ValueChange

        c = item.constraint
        current, bound = c.value(lifted), FAMILY_BOUND.get(c.function.name)
        if (change.how != "direction" or item not in self.active or item in self.last_dropped
                or lifted not in THRESHOLD_RANGE or current is None or not current > 0
                or not self._tightens(c, lifted, change.value)):
            return change
        if max(change.value / current, current / change.value) < (SMALL_STEP + PLAIN_STEP) / 2:
            return change  # "a bit": the person said how much
        seen = self._measured(c)
        kept = current if seen is None else (max(current, seen) if bound == "min" else min(current, seen))
        low, high = THRESHOLD_RANGE[lifted]
        end = high if bound == "min" else low
        if not (kept < end if bound == "min" else kept > end):
            return change
        value = display_round(lifted, math.sqrt(kept * end))
        if not self._tightens(c.with_value(lifted, change.value), lifted, value):
            return change  # the step read asks as much already
        return ValueChange(lifted, value, current, kept, "direction", change.words, chosen=True)

    def _found_by(self, text: str, item: ActiveConstraint) -> bool:
        """Was ``text`` (word for word) the explanation of an earlier dialogue of this session
        that found ``item``? Then the same sentence said again after the re-plan is
        ambiguous (``_repeat_offer``). Not when the last time it was said it was read as a
        change of this constraint's value ("Still too close." tightened it): said again after
        that re-plan, it asks for the same change again, which is not ambiguous."""
        said = words(text)
        last = None
        for entry in self.record["iterations"]:
            found = {entry.get("constraint")} | set(entry.get("constraints") or ())
            if item.key in found and words(entry.get("explanation") or "") == said:
                last = entry
        return last is not None and "value_change" not in last

    @staticmethod
    def _tightens(constraint, lifted: str, value: float) -> bool:
        """Would ``value`` ask more of ``constraint`` than its current value?"""
        current = constraint.value(lifted)
        bound = FAMILY_BOUND.get(constraint.function.name)
        if current is None or bound is None:
            return False
        return value > current if bound == "min" else value < current

    def change_value(self, item: ActiveConstraint, value: float, how: str = "", said: str = "") -> DialogueEnd:
        """Set the value of ``item`` (active, or just taken back by a failed plan) to
        ``value`` (SI); the driver re-plans. AnswerError for a value no limit can mean."""
        lifted = self._value_type(item.constraint)
        if lifted is None:
            raise AnswerError(f"'{item.constraint.render(self.domain)}' has no value to change.")
        why = self.domain.types[lifted].implausible(value)
        if why:
            raise AnswerError(f"{why[:1].upper()}{why[1:]}; say another value.")
        return self._apply_change(item, value, how or format_quantity(self.domain.types[lifted].unit or "", value),
                                  said)

    def _apply_change(self, item: ActiveConstraint, value: float, how: str, said: str,
                      chosen: bool = False) -> DialogueEnd:
        lifted = self._value_type(item.constraint)
        why = self.domain.types[lifted].implausible(value)
        if why:
            raise AnswerError(f"{why[:1].upper()}{why[1:]}; say another value.")
        self._close_offer()
        new = ActiveConstraint(item.constraint.with_value(lifted, value), item.mode)
        before = item.constraint.value(lifted)
        # taken back by the last plan, its value before may have stayed in force (a value
        # change that did not plan): the new value replaces that one, never stands beside it
        # (two tilt limits of the cup were in force at once after a nearest value was taken)
        kept = item if item in self.active else next((a for a in self.active if a.key == item.key), None)
        if kept is not None:
            self.active[self.active.index(kept)] = new
            old = kept
            before = kept.constraint.value(lifted)
            if kept in self._pending:
                self._pending.remove(kept)
        else:  # taken back by the last plan: it comes back with the new value
            self.active.append(new)
            old = None
        self.last_dropped = tuple(a for a in self.last_dropped if a.key != item.key)
        self._pending.append(new)
        change = ValueChanged(old, new, before, value, how, chosen)
        self._changes.append(change)
        self.log.write("value_change", constraint=new.key, before=before, after=value, how=how,
                       text=new.constraint.render(self.domain))
        outcome = Outcome([new.constraint], 0, 0, [], self.method, said)
        entry = {"explanation": said, "constraint": new.key, "rendered": new.constraint.render(self.domain),
                 "mode": new.mode, "values": dict(new.constraint.lifted), "yes_no_questions": 0, "followups": 0,
                 "plan": None, "value_change": {"before": before, "after": value, "how": how}}
        self.record["iterations"].append(entry)
        self._entry = entry
        message = f"I will {new.constraint.render(self.domain)}"
        if before is not None:
            shown = format_quantity(self.domain.types[lifted].unit or '', before)
            was = f"it was {shown}" if old is not None else f"{shown} was more than I could plan"
            # inside the rendering's own brackets when it ends with some: "(tilt at most 20°; it was 42°)"
            message = f"{message[:-1]}; {was})" if message.endswith(")") else f"{message} ({was})"
        return DialogueEnd(outcome, (new,), entry, changed=(change,), message=message + ".")

    def _changed_message(self, changes: Sequence[ValueChanged], plan: PlanResult) -> str:
        """"With 30 cm, the closest distance becomes 31 cm." for each change the kept plan
        made: what the change did. The change itself ("I will keep the robot arm at least
        30 cm from Alex (it was 50 cm).") was said when it was made, before the plan."""
        grounding = self._grounding_of(plan)
        parts = []
        for change in changes:
            c = change.new.constraint
            unit = self.domain.types[self._value_type(c)].unit or ""
            after = quantity = None
            if grounding is not None:
                try:
                    after = grounding.measured(c)
                    quantity = getattr(grounding, "quantity", lambda _: None)(c)
                except Exception as exc:  # a planner fault: the change is said without its effect
                    record(log, f"measured({c.key}) after a change", exc, logging.WARNING)
            if after is not None and quantity:
                parts.append(f"With {format_quantity(unit, change.after)}, the {quantity} becomes "
                             f"{format_quantity(unit, after)}.")
        return " ".join(parts)

    # ------------------------------------------------------------------ the offer
    def _nearest_offer(self, dropped: Sequence[ActiveConstraint], *, progress: Progress | None,
                       cancelled: Cancelled | None) -> Question | None:
        """After a failed plan, the nearest value of the constraint taken back that the
        planner can do, as a question ("I can keep the robot arm at least 38 cm from Alex
        here; shall I?"), found by bisection between what the kept plan measures and the
        value asked (NEAREST_PROBES plans). None for a constraint with no value, or
        when no value is better than the kept plan's own."""
        item = next((a for a in dropped if self._value_type(a.constraint) is not None), None)
        if item is None or len(dropped) != 1:
            return None
        c = item.constraint
        lifted = self._value_type(c)
        asked, bound = c.value(lifted), FAMILY_BOUND.get(c.function.name)
        measured = self._measured(c)
        if asked is None or bound not in ("min", "max") or measured is None:
            return None
        stricter = (lambda a, b: a > b) if bound == "min" else (lambda a, b: a < b)
        if not stricter(asked, measured):
            return None  # the kept plan already does it: the failure is something else
        others = [a for a in self.active if a.key != c.key]
        found = self._nearest_value(c, item.mode, others, measured, asked, progress=progress, cancelled=cancelled)
        if found is None:
            self.log.write("nearest", constraint=c.key, asked=asked, found=None)
            return None
        best, good, bad = found
        offered = c.with_value(lifted, best)
        self.log.write("nearest", constraint=c.key, asked=asked, found=best)
        unit = self.domain.types[lifted].unit or ""
        shown = lambda v: format_quantity(unit, v)  # noqa: E731
        self._offer_why = (f"I could not plan a motion that can {c.render(self.domain)}. The plan in force has "
                           f"{shown(measured)}; I planned {NEAREST_PROBES} values between that and {shown(asked)}: "
                           f"{shown(good)} worked and {shown(bad)} did not, so {shown(best)} is the nearest I can do.")
        self._offer_for, self._offer_kind = item, "nearest"
        unit = self.domain.types[lifted].unit
        self.offer = Question(YES_NO, f"I can {offered.render(self.domain)} here; shall I?",
                              self.tree.leaf(c.key), proposed=offered, lifted_type=lifted, unit=unit,
                              suggested=best, measured=measured, bound=bound)
        return self.offer

    def _nearest_value(self, c, mode: str, others: Sequence[ActiveConstraint], measured: float, asked: float, *,
                       progress: Progress | None, cancelled: Cancelled | None) -> tuple[float, float, float] | None:
        """The value of ``c`` nearest ``asked`` that plans with ``others``, by bisection from
        ``measured`` (what the plan in force keeps; NEAREST_PROBES plans, never remembered),
        rounded to a display step on the side that plans: (that value, the last value that
        planned, the last that did not). None when it is not a display step (or 5%) better
        than ``measured``, or planning was cancelled."""
        lifted = self._value_type(c)
        bound = FAMILY_BOUND.get(c.function.name)
        stricter = (lambda a, b: a > b) if bound == "min" else (lambda a, b: a < b)
        good, bad = measured, asked
        for i in range(NEAREST_PROBES):
            if cancelled is not None and cancelled():
                return None
            if progress is not None:
                progress(i / NEAREST_PROBES, "looking for the nearest value I can do")
            probe = math.sqrt(good * bad)
            plan = self.planner.plan([*others, ActiveConstraint(c.with_value(lifted, probe), mode)],
                                     cancelled=cancelled, remember=False)
            if infeasible(plan):
                bad = probe
            else:
                good = probe
        best = display_round(lifted, good)
        step = display_round(lifted, 1e-9)  # one display step (1 cm, 1°, 1 cm/s)
        if bound == "min" and best > good:
            best = max(best - step, step)
        elif bound == "max" and best < good:
            best = best + step
        if not stricter(best, measured) or abs(best - measured) < max(step, 0.05 * measured):
            return None
        return best, good, bad

    def _part_offer(self, dropped: Sequence[ActiveConstraint], *, progress: Progress | None = None,
                    cancelled: Cancelled | None = None, declined: Sequence[str] = ()) -> Question | None:
        """The constraint taken back was on a whole and no nearer value of it plans ("Still
        too close." with the robot arm kept 26 cm from Alex, 39 cm asked, and nothing between
        planned): the same bound on one of its parts, as near the value asked as the planner
        can do with what is in force ("Is it Alex's head? I can keep the robot arm at least
        33 cm from Alex's head here; shall I?"). What is still too close to a whole is one of
        its parts, and a part may be kept farther than the whole can be. The parts come the
        nearest first on the plan in force (what is still too close is likeliest the part
        the motion comes nearest to), one a question: a no offers the next (``declined``: the
        parts refused). None for a constraint with no parts, or when no part plans nearer."""
        from parsec_tui.core.grounding import giving_keys

        if len(dropped) != 1:
            return None
        item = dropped[0]
        c = item.constraint
        lifted = self._value_type(c)
        bound = FAMILY_BOUND.get(c.function.name)
        asked = c.value(lifted) if lifted is not None else None
        if asked is None or bound not in ("min", "max") or not c.function.whole_bounds_parts:
            return None
        stricter = (lambda a, b: a > b) if bound == "min" else (lambda a, b: a < b)
        parts: list = []
        for leaf in self.tree.leaves:
            lc = leaf.constraint
            if lc is None or lc.key == c.key or lc.key in declined or c.key not in giving_keys(self.domain, lc):
                continue
            if any(a.key == lc.key for a in self.active):
                continue
            measured = self._measured(lc)
            if measured is not None and stricter(asked, measured):
                # the nearest first as the person sees it (to a display step), then the parts
                # of fewer of its things (the arm from Alex's head before the gripper from it)
                shown = display_round(lifted, measured)
                replaced = sum(a != b for a, b in zip(lc.args, c.args))
                parts.append(((shown if bound == "min" else -shown), replaced, len(parts), lc, measured))
        others = [a for a in self.active if a.key != c.key]  # the part in place of the whole
        in_force = next((a for a in self.active if a.key == c.key), None)
        for *_, part, measured in sorted(parts, key=lambda p: p[:3]):
            found = self._nearest_value(part, item.mode, others, measured, asked,
                                        progress=progress, cancelled=cancelled)
            if found is None:
                continue
            best, good, bad = found
            offered = part.with_value(lifted, best)
            unit = self.domain.types[lifted].unit or ""
            shown = lambda v: format_quantity(unit, v)  # noqa: E731
            self.log.write("part_offer", constraint=c.key, part=part.key, asked=asked, found=best)
            self._offer_why = (f"I could not plan a motion that can {c.render(self.domain)}, nor any value nearer "
                               f"it than the one in force. What is still off may be one part of it: I planned "
                               f"{NEAREST_PROBES} values for this part between the {shown(measured)} the plan in "
                               f"force has and {shown(asked)}: {shown(good)} worked and {shown(bad)} did not.")
            self._offer_for, self._offer_kind, self._offer_part = item, "part", offered
            self._offer_declined = (*declined, part.key)
            instead = f", in place of: {in_force.constraint.render(self.domain)}" if in_force is not None else ""
            self.offer = Question(YES_NO, f"I can {offered.render(self.domain)} here{instead}. Shall I?",
                                  self.tree.leaf(part.key), proposed=offered, lifted_type=lifted,
                                  unit=self.domain.types[lifted].unit, suggested=best, measured=measured,
                                  bound=bound)
            return self.offer
        self.log.write("part_offer", constraint=c.key, part=None, asked=asked)
        return None

    def _add_part(self, item: ActiveConstraint, part, said: str) -> DialogueEnd:
        """The part offer taken: the bound on the part is added in place of the whole's (the
        driver re-plans)."""
        new = ActiveConstraint(part, item.mode)
        replaced = [a for a in self.active if a.key == item.key]
        for a in replaced:
            self.active.remove(a)
            if a in self._pending:
                self._pending.remove(a)
        if replaced:
            self.log.write("remove_constraint", constraint=item.key)
        self.active.append(new)
        self._pending.append(new)
        self.last_dropped = tuple(a for a in self.last_dropped if a.key != item.key)
        rendered = part.render(self.domain)
        self.log.write("constraint", constraint=new.key, text=rendered, mode=new.mode)
        outcome = Outcome([part], 0, 0, [], self.method, said)
        entry = {"explanation": said, "constraint": new.key, "rendered": rendered, "mode": new.mode,
                 "values": dict(part.lifted), "yes_no_questions": 0, "followups": 0, "plan": None,
                 "note": f"a part of {item.key}, which planned no nearer"}
        self.record["iterations"].append(entry)
        self._entry = entry
        return DialogueEnd(outcome, (new,), entry, message=f"I will {rendered}.")

    def _cost_offer(self, dropped: Sequence[ActiveConstraint], lead: str = "", *,
                    progress: Progress | None = None, cancelled: Cancelled | None = None) -> Question | None:
        """After a bound was taken back (and no nearer value was taken): the same fix as a
        cost, which the planner pursues as far as the task allows. Offered only when one
        probe plan (never remembered) shows it plans and moves what it is about ("I can plan
        it as a cost instead: preferred, not promised, and the closest distance becomes 36 cm.
        Shall I add it that way?"). None for a cost, or when the probe does not help."""
        if len(dropped) != 1 or dropped[0].mode != "bound" or (cancelled is not None and cancelled()):
            return None
        item = dropped[0]
        c = item.constraint
        if progress is not None:
            progress(0.0, "planning it as a cost")
        others = [a for a in self.active if a.key != c.key]
        probe = self.planner.plan([*others, ActiveConstraint(c, "cost")], cancelled=cancelled, remember=False)
        if infeasible(probe) or (cancelled is not None and cancelled()):
            self.log.write("cost_offer", constraint=c.key, plans=False)
            return None
        effect = ""
        lifted = self._value_type(c)
        before, after = self._measured(c), self._measured_on(probe, c)
        if lifted is not None and before is not None and after is not None:
            bound = FAMILY_BOUND.get(c.function.name)
            step = display_round(lifted, 1e-9)
            moved = after - before if bound == "min" else before - after if bound == "max" else None
            if moved is not None and moved < step:
                self.log.write("cost_offer", constraint=c.key, plans=True, moves=False)
                return None  # it plans, but changes nothing a person would see
            quantity = getattr(self._grounding_of(probe), "quantity", lambda _: None)(c)
            if quantity:
                unit = self.domain.types[lifted].unit or ""
                effect = f", and the {quantity} becomes {format_quantity(unit, after)}"
        self._offer_for, self._offer_kind, self._offer_why = item, "cost", ""
        self.offer = Question(YES_NO, f"{lead}I can plan it as a cost instead: preferred, not promised{effect}. "
                                      "Shall I add it that way?", self.tree.leaf(c.key), proposed=c)
        self.log.write("cost_offer", constraint=c.key, plans=True)
        return self.offer

    def _repeat_offer(self, item: ActiveConstraint, change, said: str, mode: str) -> Question:
        """The sentence that found ``item`` said again after the re-plan: it may ask for more
        of it ("Tip it less." with the tilt kept at 20°: less still) or say that something
        else still goes wrong (the arm still in Alex's face), and only the person knows, so
        one question asks ("More of the same: shall I keep the cup upright (tilt at most 14°;
        now 20°)?"). A yes (or a value) changes the value; a no starts the dialogue on the
        sentence, which excludes what is in force. Read either way without asking, one of
        the two people is served wrong every round."""
        c = item.constraint
        lifted = self._value_type(c)
        unit = self.domain.types[lifted].unit or ""
        offered = c.with_value(lifted, change.value)
        shown = offered.render(self.domain)
        now = f"now {format_quantity(unit, c.value(lifted))}" if c.value(lifted) is not None else ""
        if now:
            shown = f"{shown[:-1]}; {now})" if shown.endswith(")") else f"{shown} ({now})"
        self._offer_for, self._offer_kind = item, "repeat"
        self._offer_said, self._offer_mode, self._offer_how = said, mode, change.describe()
        self._offer_why = (f"You said this before, and I added: {c.render(self.domain)}. Said again, it may ask "
                           "for more of that, or say that something else still goes wrong; a no and I ask about "
                           "the rest.")
        self.log.write("repeat_offer", constraint=c.key, value=change.value, text=said)
        self.dialogue = None  # the last one ended; a no starts the next
        self.offer = Question(YES_NO, f"More of the same: shall I {shown}?", self.tree.leaf(c.key),
                              proposed=offered, lifted_type=lifted, unit=unit, suggested=change.value)
        return self.offer

    def _measured_on(self, plan: PlanResult, constraint) -> float | None:
        """What ``plan`` measures of ``constraint`` (a probe's evidence; never the session's)."""
        try:
            grounding = self.planner.grounding(plan)
            value = grounding.measured(constraint) if grounding is not None else None
        except Exception as exc:  # a planner fault: the offer is made without its effect
            record(log, f"measured({constraint.key}) on a probe", exc, logging.WARNING)
            return None
        return value if value is not None and math.isfinite(value) else None

    def _answer_offer(self, answer: Answer | str) -> Question | DialogueEnd:
        offer, item, kind = self.offer, self._offer_for, self._offer_kind
        parsed = parse_answer(answer, offer) if isinstance(answer, str) else answer
        text = answer if isinstance(answer, str) else answer.text
        lifted = offer.lifted_type or self._value_type(item.constraint)
        if parsed.kind == "correction" and isinstance(answer, str):
            # "keep the cup upright": not a reply to the offer but a new explanation
            self.log.write("answer", text=text, kind="correction", value=None, question=offer.text)
            self._close_offer()
            return self.explain(answer, mode=item.mode)
        if parsed.kind == "value" and parsed.value is not None and lifted is not None:
            unit = offer.unit or self.domain.types[lifted].unit or ""
            value, how = parsed.value, parsed.note or format_quantity(unit, parsed.value)
        elif kind == "part" and parsed.kind != "value":
            self.log.write("answer", text=text, kind=parsed.kind, value=None, question=offer.text)
            part, declined = self._offer_part, self._offer_declined
            self._close_offer()
            if parsed.kind == "yes":
                return self._add_part(item, part, text)
            following = self._part_offer((item,), declined=declined)  # no: the next part
            if following is not None:
                return following
            outcome = Outcome([], 0, 0, [(offer, parsed)], self.method, text)
            entry = {"explanation": None, "constraint": None, "note": "the part offer was declined"}
            return DialogueEnd(outcome, (), entry, message=f"Then I will not {part.render(self.domain)}. {ADVICE}")
        elif parsed.kind == "yes" and kind == "cost":
            self.log.write("answer", text=text, kind="yes", value=None, question=offer.text)
            self._close_offer()
            return self._add_as_cost(item, text)
        elif parsed.kind == "yes":
            value, how = offer.suggested, self._offer_how if kind == "repeat" else "the nearest value I can do"
        elif kind == "repeat":  # no (or not sure): the sentence says what else still goes wrong
            self.log.write("answer", text=text, kind=parsed.kind, value=None, question=offer.text)
            said, mode = self._offer_said, self._offer_mode
            self._close_offer()
            return self._start_dialogue(said, mode, note=f"said again; asked '{offer.text}': {parsed.kind}")
        else:  # no, not sure, or something else: the constraint stays taken back
            self.log.write("answer", text=text, kind=parsed.kind, value=None, question=offer.text)
            self._close_offer()
            refused = f"Then I will not {item.constraint.render(self.domain)}. "
            if kind == "nearest":
                cost = self._cost_offer((item,), lead=refused)
                if cost is not None:
                    return cost
            outcome = Outcome([], 0, 0, [(offer, parsed)], self.method, text)
            entry = {"explanation": None, "constraint": None, "note": f"the {kind} offer was declined"}
            return DialogueEnd(outcome, (), entry, message=refused + ADVICE)
        self.log.write("answer", text=text, kind="value", value=value, question=offer.text)
        why = self.domain.types[lifted].implausible(value)
        if why:
            raise AnswerError(f"{why[:1].upper()}{why[1:]}; say another value.")
        part = self._offer_part
        self._close_offer()
        if kind == "part":  # "no, 35 cm": the part at that value
            return self._add_part(item, part.with_value(lifted, value), text)
        return self._apply_change(item, value, how, text)

    def _add_as_cost(self, item: ActiveConstraint, said: str) -> DialogueEnd:
        """The fix the planner could not promise comes back as a cost (the driver re-plans)."""
        new = ActiveConstraint(item.constraint, "cost")
        self.active.append(new)
        self._pending.append(new)
        self.last_dropped = tuple(a for a in self.last_dropped if a.key != item.key)
        rendered = new.constraint.render(self.domain)
        self.log.write("constraint", constraint=new.key, text=rendered, mode="cost")
        outcome = Outcome([new.constraint], 0, 0, [], self.method, said)
        entry = {"explanation": said, "constraint": new.key, "rendered": rendered, "mode": "cost",
                 "values": dict(new.constraint.lifted), "yes_no_questions": 0, "followups": 0, "plan": None,
                 "note": "a bound the planner could not do, added as a cost"}
        self.record["iterations"].append(entry)
        self._entry = entry
        return DialogueEnd(outcome, (new,), entry,
                           message=f"I will try to {rendered} as far as the task allows (a cost, not promised).")

    def _close_offer(self) -> None:
        self.offer = None
        self._offer_for = None
        self._offer_kind = ""
        self._offer_part = None

    def decline_offer(self) -> None:
        """The person has nothing to say to the offer: the constraint stays taken back."""
        if self.offer is not None:
            self.log.write("offer_declined", question=self.offer.text)
        self._close_offer()

    def undo(self) -> ActiveConstraint | None:
        """Take back the constraint added last (the driver re-plans)."""
        self._close_offer()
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
                 noise: float = 0.0, seed: int | None = 0, same_fix: dict | None = None,
                 found_is_enough: bool = False):
        from parsec_tui.core.simulated_user import SimulatedUser

        if not scenario.intended:
            raise FileError(scenario.path, "the scenario names no intended fix for the simulated user")
        self.user = SimulatedUser(scenario.domain, scenario.intended, noise=noise, seed=seed, same_fix=same_fix)
        self.text = (explanation or scenario.example_explanation or "").strip()
        self.found_is_enough = found_is_enough  # the yardstick before session 14: stop once found
        self._still_wrong: str | None = None
        if not self.text:
            raise FileError(scenario.path, "no explanation given and the scenario has no example_explanation")
        self._mode = mode

    def explanation(self, iteration: int, last: PlanResult) -> str | None:
        return self.next_text(self.text)

    def next_text(self, first: str) -> str:
        """A later round's words: "Still too close." when every constraint wanted is in force
        and the plan still breaks a value wanted (``satisfied``), else the first sentence again."""
        return self._still_wrong or first

    def satisfied(self, session: "RepairSession") -> bool:
        """The person's reason to stop (``drive``'s ``until``), asked after each round's
        re-plan: every constraint they want is in force, and the skill works (the plan in
        force passes its intent; a plan of nothing, eval's ``--grounding none``, cannot be
        seen to fail). A person whose skill still fails goes on, as a real person would, and
        says what they still see (``SimulatedUser.still_wrong``: "Still too close.") when what
        they asked for is in force at a value that does not do it. From then on they answer
        about what is still missing (``SimulatedUser.still_missing``), what they see still
        going wrong: without it a second round was answered as if nothing were fixed ("Is it
        about the robot arm and a distance?" yes, with the arm already kept from Sam)."""
        self._still_wrong = None
        if self.user.still_missing([a.constraint for a in session.active]):
            return False
        current = getattr(session, "current", None)
        if not self.found_is_enough and current is not None and current.trajectory is not None \
                and not session.repaired:
            measured = getattr(session.planner.grounding(current), "measured", None)
            if callable(measured):  # what the person sees of the plan in force
                self._still_wrong = self.user.still_wrong(measured)
            return False
        return True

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


def _replan(session: RepairSession, turn: DialogueEnd, emit: EventCallback) -> PlanStep:
    """Plan with what ``turn`` added, and tell the driver what happened."""
    for item in turn.added:
        emit("constraint", {"constraint": item.constraint, "mode": item.mode})
    step = session.replan()
    emit("plan", {"plan": step.plan, "entry": turn.entry})
    if step.dropped:
        emit("dropped", {"constraints": list(step.dropped), "message": step.message})
    elif step.message:
        emit("said", {"message": step.message})  # what a value change did
    return step


def _ask(session: RepairSession, responder: Responder, turn: Question | DialogueEnd, emit: EventCallback,
         answer: Answer | None = None) -> DialogueEnd:
    """Answer questions with ``responder`` until the turn ends (``answer``: the first one's,
    already given); a "why?" is said and leaves its question open."""
    while isinstance(turn, Question):
        if answer is None:
            answer = responder.answer(turn)
        if answer is None:
            return session.stop_dialogue()  # the person had nothing more to say
        emit("question", {"question": turn, "answer": answer})
        try:
            step = session.answer(answer)
        except AnswerError as exc:
            raise responder.answer_error(turn, exc) from None
        answer = None
        if isinstance(step, Reason):
            emit("said", {"message": step.text})
            continue
        turn = step
    return turn


ROUNDS = 3  # explanations a responder gives at most: a person whose skill still fails explains again


def drive(session: RepairSession, responder: Responder, *, max_iterations: int = ROUNDS,
          on_event: EventCallback | None = None,
          until: Callable[[RepairSession], bool] | None = None) -> RepairOutcome:
    """Algorithm 1 with a responder in the person's place: explain, answer, re-plan, and
    explain again while the skill still fails (the next dialogue excludes what is active
    and reads the evidence of the plan in force), at most ``max_iterations`` times.
    ``until``: the person's own reason to stop instead of a repaired plan (eval's: every
    constraint they want is in force), asked after each dialogue's re-plan (and its offers):
    what is in force is what the plan kept, not what the dialogue found (a constraint the
    re-plan takes back as infeasible is not in force). Returns the record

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
        turn = _ask(session, responder, turn, emit)
        if not turn.added:
            if until is not None and until(session):
                break
            emit("no_constraint", {"entry": turn.entry})
            continue
        step = _replan(session, turn, emit)
        while session.offer is not None:  # the nearest value the planner can do, to confirm
            offer = session.offer
            answer = responder.answer(offer)
            if answer is None:
                session.decline_offer()
                break
            turn = _ask(session, responder, offer, emit, answer)  # a new explanation to it: its dialogue
            if not turn.added:
                emit("said", {"message": turn.message})
                break
            step = _replan(session, turn, emit)
        if step.repaired if until is None else until(session):  # an offer taken may have done it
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


__all__ = ["GOAL_UNREACHABLE", "ROUNDS", "DialogueEnd", "PlanStep", "Planner", "Reason", "RepairOutcome", "RepairSession",
           "Responder",
           "SimulatedResponder", "ValueChanged", "changed_back_message", "drive", "infeasible", "kept_some_message",
           "took_back_message"]

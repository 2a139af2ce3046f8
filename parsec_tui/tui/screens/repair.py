"""The repair screen: a view on one ``session.RepairSession``.

The screen holds no part of Algorithm 1. It sends what the person does to the session as
steps (``steps.StepRunner``: one background thread, in order) and shows what the steps
return (``messages.py``): the next question, the end of a dialogue, a plan and what the
session did with it. The infeasible-constraint policy and its wording are the
session's (``PlanStep.message``), so the TUI says what ``run`` says, and a saved session
replays with ``run --script`` to the same outcome.

Typing is never refused: what is sent while the robot works is queued, shown as pending,
and used, in order, when the robot is ready for it.
"""
from __future__ import annotations

import logging
import time
from collections import deque
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

from rich.text import Text
from textual import events, on
from textual.binding import Binding
from textual.message import Message
from textual.containers import Horizontal, Vertical
from textual.reactive import reactive
from textual.screen import Screen
from textual.widgets import Header, Input

from parsec_tui.core.methods import DEFAULT_METHOD
from parsec_tui.core.turns import CHOICE, Question
from parsec_tui.errors import describe
from parsec_tui.logs import record
from parsec_tui.session.log import SessionLog
from parsec_tui.core.answers import asks_why
from parsec_tui.session.repair import DialogueEnd, PlanStep, Reason, RepairSession
from parsec_tui.session.script import write_script

from ..dialogue_view import candidates, prompt_for, sentence
from ..messages import (
    ConstraintsChanged,
    Planned,
    PlanProgress,
    ScenarioLoaded,
    ScorerReady,
    SessionOpened,
    StepFailed,
    Turned,
)
from ..plan_view import PlanSummary, summarize
from ..planners import UnavailablePlanner
from ..steps import StepRunner
from ..widgets.answer_bar import AnswerBar, Prompt
from ..widgets.constraints import ConstraintsPane, ConstraintTable
from ..widgets.footer import KeyFooter
from ..widgets.conversation import ConversationPane
from ..widgets.parsec_tree import ParsecTreePane
from ..widgets.plan import PlanPane
from ..widgets.push_to_talk import PushToTalk
from .scenario_picker import ScenarioPicker, scenario_files, scenario_title

if TYPE_CHECKING:
    from parsec_tui.core.domain import ActiveConstraint
    from parsec_tui.core.feedback import FeedbackScorer
    from parsec_tui.core.state import Lexicon
    from parsec_tui.core.tree import ParsecTree
    from parsec_tui.scenario import Scenario

    from ..ports import Cancelled, Planner, PlannerFactory, ScorerFactory, Session

log = logging.getLogger(__name__)

WARM_UP_AFTER_S = 1.0  # how long after the first turn is shown the warm-up (after_first_turn) starts

# (action, title, help) for the command palette and the help screen; keys come from BINDINGS.
COMMANDS = [
    ("undo", "Undo last constraint", "Take back the constraint added last and plan again"),
    ("replan", "Plan again", "Plan the skill again with the constraints in force"),
    ("cancel_plan", "Cancel plan", "Stop the plan that is running"),
    ("toggle_mode", "Bound or cost", "Switch the selected constraint between must hold (bound) and preferred (cost)"),
    ("restart", "Restart", "Forget the constraints and start this scenario over"),
    ("switch_scenario", "Switch scenario", "Pick another scenario file"),
    ("save", "Save session", "Write the session as a replayable script and a plain-text transcript"),
]

PHASES = ("loading", "explain", "thinking", "asking", "planning", "done", "broken")
ANSWER_WORDS = {"yes": "yes", "no": "no", "unsure": "not sure", "why": "why?"}


class RepairScreen(Screen[None]):
    # Plain keys every terminal sends; priority so they work while typing in the answer box.
    BINDINGS = [
        Binding("f1", "app.help", "Help", id="repair.help", priority=True),  # first in the footer
        Binding("ctrl+z", "undo", "Undo", id="repair.undo", priority=True),
        Binding("f5", "replan", "Plan", id="repair.replan", priority=True),
        Binding("escape", "cancel_plan", "Cancel", id="repair.cancel"),
        Binding("ctrl+t", "toggle_mode", "Bound/cost", id="repair.mode", priority=True),
        Binding("ctrl+s", "save", "Save", id="repair.save", priority=True),
        Binding("ctrl+r", "restart", "Restart", id="repair.restart", priority=True, show=False),
        Binding("ctrl+o", "switch_scenario", "Scenario", id="repair.scenario", priority=True, show=False),
    ]
    HORIZONTAL_BREAKPOINTS = [(0, "-narrow"), (110, "-normal"), (170, "-wide")]
    VERTICAL_BREAKPOINTS = [(0, "-short"), (32, "-tall")]

    phase: reactive[str] = reactive("loading", init=False)
    planning: reactive[bool] = reactive(False, init=False)  # a plan (the trained skill's or a re-plan) runs

    def __init__(self, scenario_path: str | Path, *, method: str = DEFAULT_METHOD, seed: int | None = 0,
                 planner_factory: PlannerFactory, scorer_factory: ScorerFactory,
                 data_dir: Path | None = None, lexicon: Lexicon | None = None,
                 after_first_turn: Callable[[], None] | None = None) -> None:
        """``after_first_turn``: run on the loader thread a second after the first turn is shown (a
        warm-up the first question should not wait for)."""
        super().__init__()
        self.after_first_turn = after_first_turn
        self._warm_up_timed = False
        self.scenario_path = Path(scenario_path)
        self.method = method
        self.seed = seed
        self.planner_factory = planner_factory
        self.scorer_factory = scorer_factory
        self.data_dir = data_dir
        self.lexicon = lexicon
        self.scorers: dict[str, FeedbackScorer] = {}  # domain name -> scorer (WordNet loads once)
        self._noticed: set[str] = set()  # notices said (once each while the app runs)
        self._lexicon_notices = 0  # how many of the lexicon's notices were said
        self.steps: StepRunner | None = None
        self.loader: StepRunner | None = None
        self.opened = 0  # scenarios opened on this screen (ctrl+o opens another)
        self.post: Callable[[Message], object] = self.post_message
        self._early_log = SessionLog(path=None)
        self._reset()

    # ------------------------------------------------------------------ state
    def _reset(self) -> None:
        self.scenario: Scenario | None = None
        self.parsec_tree: ParsecTree | None = None
        self.session: Session | None = None
        self.planner: Planner | None = None
        self.scorer: FeedbackScorer | None = None
        self.scorer_error: str | None = None
        self.question: Question | None = None  # the question the person sees
        self.baseline: PlanSummary | None = None
        self.current: PlanSummary | None = None  # the plan in force
        self.pending: deque[str] = deque()  # sent while the robot worked, used in order
        self.told_failure = False
        self.said: str | None = None  # the last explanation a dialogue started from
        # after a fix that still fails: Enter on an empty box hears that explanation again
        # (two faults said at once: the person should not have to type it twice)
        self.again: str | None = None
        self._why_back = "explain"  # the phase a "why?" with no question open returns to
        self.replan_when_open = False  # a constraint change came before the session was open

    @property
    def active(self) -> list[ActiveConstraint]:
        return list(self.session.active) if self.session is not None else []

    @property
    def session_log(self) -> SessionLog:
        """The session log (a log in memory before the session exists)."""
        if self.session is not None and self.session.log is not None:
            return self.session.log
        return self._early_log

    # ------------------------------------------------------------------ layout
    def compose(self):
        # Kept as attributes: steps' messages may arrive while a modal screen is on top.
        self.conversation = ConversationPane(id="conversation")
        self.answer_bar = AnswerBar(id="answer-bar")
        self.tree_pane = ParsecTreePane(id="tree-pane")
        self.constraints_pane = ConstraintsPane(id="constraints-pane")
        self.plan_pane = PlanPane(id="plan-pane")
        yield Header(show_clock=False, icon="")
        with Horizontal(id="main"):
            with Vertical(id="left"):
                yield self.conversation
                yield self.answer_bar
            with Horizontal(id="right"):  # stacked, side by side when wide (app.tcss)
                with Vertical(id="status"):
                    yield self.constraints_pane
                    yield self.plan_pane
                yield self.tree_pane
        yield KeyFooter(compact=True)

    def on_mount(self) -> None:
        if self.app.is_headless:  # a blinking cursor makes snapshots flaky
            self.answer_bar.input.cursor_blink = False
        for pane in (self.conversation, self.tree_pane, self.constraints_pane, self.plan_pane):
            pane.border_title = type(pane).BORDER_TITLE
        self.start_scenario(self.scenario_path)

    def on_unmount(self) -> None:
        self.close()

    def close(self) -> None:
        """Stop the steps and the planner (quit, restart, another scenario)."""
        for runner in (self.steps, self.loader):
            if runner is not None:
                runner.close()
        self.steps = self.loader = None
        if self.planner is not None:
            self.planner.close()
        self.planner = None

    def show_notices(self) -> None:
        """What the planner and the person's word list could not do (a damaged cache or word
        file, a folder that cannot be written), said plainly in the conversation, once each."""
        texts = self.planner.take_notices() if self.planner is not None else []
        notices = getattr(self.lexicon, "notices", None)  # session.lexicon.UserLexicon's, said once each
        if isinstance(notices, list):
            texts += [text for text in notices[self._lexicon_notices:] if isinstance(text, str)]
            self._lexicon_notices = len(notices)
        for text in texts:
            if text not in self._noticed:
                self._noticed.add(text)
                self.say("note", sentence(text))

    def say(self, who: str, text: str) -> None:
        if not self.conversation.is_attached:  # quitting: a step's last message came after the panes went
            return
        self.conversation.add(who, text)

    def words(self, item: ActiveConstraint) -> str:
        assert self.scenario is not None
        return item.constraint.render(self.scenario.domain)

    # ------------------------------------------------------------------ reactive state
    def watch_phase(self, phase: str) -> None:
        self._show_prompt()
        self.refresh_bindings()
        if phase in ("explain", "asking", "done"):
            self.call_after_refresh(self._release_pending)

    def watch_planning(self, planning: bool) -> None:
        self._show_prompt()
        self.refresh_bindings()

    def _show_prompt(self) -> None:
        phase = self.phase
        if phase == "asking" and self.question is not None:
            prompt = prompt_for(self.question)
        elif phase == "explain" and self.again:
            prompt = Prompt(phase, suggested=self.again)
        elif phase in ("explain", "done"):
            prompt = Prompt(phase)
        elif phase == "broken":
            prompt = Prompt("off")
        else:
            prompt = Prompt("busy")
        self.answer_bar.ask(prompt)

    def _release_pending(self) -> None:
        """Use the next text sent ahead, now that the robot is ready for it."""
        if not self.pending or self.phase not in ("explain", "asking", "done") or not self._ready_for_text():
            return
        text = self.pending.popleft()
        self.answer_bar.show_pending(list(self.pending))
        self._use_text(text)

    def _ready_for_text(self) -> bool:
        if self.phase == "asking":
            return self.question is not None
        return self.session is not None and (self.scorer is not None or self.scorer_error is not None)

    # ------------------------------------------------------------------ scenario
    def start_scenario(self, path: Path) -> None:
        self.close()
        self._reset()
        self.scenario_path = Path(path)
        self.opened += 1  # what the steps of the scenario before post from now on is late
        self.post = self._poster(self.opened)
        self.steps = StepRunner(self.post, name="parsec-session")
        self.loader = StepRunner(self.post, name="parsec-loader")
        self.conversation.clear_turns()
        self.constraints_pane.show([])
        self.plan_pane.reset()
        self.plan_pane.set_status("idle", "loading the scenario…")
        self.tree_pane.show_candidates([])
        self.answer_bar.show_pending([])
        self.planning = False
        self.phase = "loading"
        self._show_prompt()
        self.steps.submit("scenario", self._load_step(self.scenario_path))

    def _poster(self, opened: int) -> Callable[[Message], object]:
        """How this scenario's steps post: each message carries the scenario's number, so
        one a step of the scenario before sends after ctrl+o (it was running, and its
        result was on its way) is recognised and dropped (``late``)."""
        def post(message: Message) -> object:
            message.opened = opened  # type: ignore[attr-defined]
            return self.post_message(message)

        return post

    def late(self, message: Message) -> bool:
        """Was ``message`` sent by a step of a scenario this screen has left?"""
        return getattr(message, "opened", self.opened) != self.opened

    @staticmethod
    def _load_step(path: Path) -> Callable[[Cancelled], ScenarioLoaded]:
        def load(cancelled: Cancelled) -> ScenarioLoaded:
            from parsec_tui.core.tree import ParsecTree
            from parsec_tui.scenario import load_scenario

            scenario = load_scenario(path)
            return ScenarioLoaded(scenario, ParsecTree.build(scenario.domain))

        return load

    def on_scenario_loaded(self, message: ScenarioLoaded) -> None:
        if self.late(message):
            return
        scenario = self.scenario = message.scenario
        self.parsec_tree = message.tree
        self.scenario_path = Path(scenario.path)  # "handoff" -> its file
        self.app.sub_title = scenario.title or scenario.name
        self.answer_bar.domain = scenario.domain
        domain = scenario.domain
        self.tree_pane.tree_view.load(message.tree.root, lambda node: node.label(domain))
        description = (scenario.description or "").strip()
        failure = (scenario.failure_summary or "").strip()
        self.told_failure = bool(failure)
        if failure:  # known from the scenario file: the first screen says it at once
            self.say("robot", f"{description} {sentence(failure)} What went wrong?".strip())
        else:
            self.say("robot", f"{description} Let me run the skill…".strip())
        self.plan_pane.set_status("planning", "running the skill… (esc cancels)")
        self.planning = True
        self.phase = "explain"
        assert self.steps is not None and self.loader is not None
        self.loader.submit("scorer", self._scorer_step(scenario))
        self.steps.submit("planner", self._open_step(scenario, message.tree))

    def _scorer_step(self, scenario: Scenario) -> Callable[[Cancelled], ScorerReady]:
        cached = self.scorers.get(scenario.domain.name)
        factory = self.scorer_factory

        def load(cancelled: Cancelled) -> ScorerReady:
            return ScorerReady(cached if cached is not None else factory(scenario))

        return load

    def on_scorer_ready(self, message: ScorerReady) -> None:
        if self.scenario is None or self.late(message):
            return
        self.scorers[self.scenario.domain.name] = self.scorer = message.scorer
        scorer = message.scorer
        holder = self

        def attach(cancelled: Cancelled) -> None:
            if holder.session is not None:
                holder.session.scorer = scorer

        if self.steps is not None:
            self.steps.submit("scorer", attach)
        self._release_pending()

    def _open_step(self, scenario: Scenario, tree: ParsecTree) -> Callable[[Cancelled], list[Message]]:
        factory, data_dir = self.planner_factory, self.data_dir
        method, seed, lexicon = self.method, self.seed, self.lexicon
        scorer = self.scorers.get(scenario.domain.name)
        post = self.post

        def open_session(cancelled: Cancelled) -> list[Message]:
            out: list[Message] = []
            try:
                planner: Planner = factory(scenario)
            except Exception as exc:  # no planner here: the dialogue still works, plans fail with the reason
                record(log, "TUI planner", exc, logging.WARNING)
                planner = UnavailablePlanner(describe(exc))
                out.append(StepFailed("planner", describe(exc)))
            session = RepairSession(planner, scenario, method=method, seed=seed, tree=tree, scorer=scorer,
                                    lexicon=lexicon, log=SessionLog.start(data_dir, scenario.name))
            out.append(SessionOpened(session, planner))
            post_all(post, out)
            step = session.start(progress=lambda f, text: post(PlanProgress(f, text)), cancelled=cancelled)
            return [Planned(step)]

        return open_session

    def on_session_opened(self, message: SessionOpened) -> None:
        if self.late(message):  # a session of the scenario before: its planner is nobody's now
            message.planner.close()
            return
        self.session, self.planner = message.session, message.planner
        if self.scorer is not None:
            message.session.scorer = self.scorer  # loaded before the session existed
        if self.session.log is not None and self.session.log.error:
            self.notify(self.session.log.error, title="Session log", severity="warning")
        self.refresh_bindings()
        if self.replan_when_open:
            self.replan_when_open = False
            self._replan()
        self._release_pending()

    # ------------------------------------------------------------------ plans
    def on_plan_progress(self, message: PlanProgress) -> None:
        if self.late(message):
            return
        self.plan_pane.set_progress(message.fraction)
        if message.text and self.planning:
            self.plan_pane.set_status("planning", f"planning… {message.text} (esc cancels)")

    def _summary(self, step: PlanStep) -> PlanSummary:
        limits = self.planner.limits() if self.planner is not None else ()
        return summarize(step.plan, limits)

    def on_planned(self, message: Planned) -> None:
        if self.late(message):
            return
        self.show_notices()
        step = message.step
        self.planning = False
        summary = self._summary(step)
        if step.baseline:
            self.baseline = self.current = summary
            self.plan_pane.show(self.baseline, self.current)
            self._baseline_planned(step, summary)
            return
        if step.kept:
            self.current = summary
        self.plan_pane.show(self.baseline, self.current)
        self.constraints_pane.show(self.active, self.scenario.domain if self.scenario else None)
        self.tree_pane.tree_view.show_current(None)
        if step.cancelled:
            self.plan_pane.set_status("idle", "planning cancelled: the plan shown is the one in force")
            self.say("note", f"{step.message} F5 plans again; ctrl+z takes the last constraint back.")
        elif step.dropped:
            if step.kept:  # some of the constraints found at once plan: the plan in force has them
                self.plan_pane.set_status("success" if step.repaired else "failed",
                                          f"{'works now' if step.repaired else 'still failing'}: {summary.headline}")
                self.say("robot", f"{step.message} {sentence(summary.headline)}")
            else:
                self.plan_pane.set_status("failed", f"that did not work: {self._why(step, summary)}")
                self.say("robot", f"{sentence(self._why(step, summary))} {step.message}")
            if step.offer is not None and self.session is not None and self.session.question is step.offer:
                # the nearest value the planner can do: the session's own yes/no question
                self._show_question(step.offer)
                return
        elif not step.kept:
            self.plan_pane.set_status("failed", f"no motion: {self._why(step, summary)}")
            self.say("error", f"I could not plan: {sentence(self._why(step, summary), capital=False)} "
                              "The plan shown is the last one that worked.")
        elif step.repaired:
            self.plan_pane.set_status("success", f"works now: {summary.headline}")
            self.say("robot", f"{_then(step.message)}Done: the skill works now. {sentence(summary.headline)}")
        else:
            self.plan_pane.set_status("failed", f"still failing: {summary.headline}")
            self.again = self.said
            more = " (Enter alone goes on with what you said before.)" if self.again else ""
            self.say("robot", f"{_then(step.message)}It still fails: {sentence(summary.headline, capital=False)} "
                              f"What else went wrong?{more}")
        if self.phase in ("planning", "thinking", "explain", "done"):
            self.phase = "done" if self.session is not None and self.session.repaired else "explain"

    @staticmethod
    def _why(step: PlanStep, summary: PlanSummary) -> str:
        return summary.fault or summary.headline

    def _baseline_planned(self, step: PlanStep, summary: PlanSummary) -> None:
        if step.cancelled:
            self.plan_pane.set_status("idle", "planning cancelled (F5 plans the skill)")
            return
        if step.plan.fault is not None and not step.plan.solver_success:
            self.plan_pane.set_status("failed", f"the skill could not be planned: {summary.headline}")
            self.say("error", f"The skill could not be planned: {sentence(summary.headline, capital=False)}")
            return
        if step.repaired:
            self.plan_pane.set_status("success", f"the skill works: {summary.headline}")
            self.say("robot", f"The skill ran fine this time ({summary.headline}). Tell me if something is still wrong.")
            if self.phase == "explain":
                self.phase = "done"
            return
        self.plan_pane.set_status("failed", f"failed: {summary.headline}")
        if not self.told_failure:
            self.told_failure = True
            self.say("robot", f"It failed: {sentence(summary.headline, capital=False)} What went wrong?")
        elif summary.headline and summary.headline.lower() not in self.conversation.turns[0].text.lower():
            self.say("robot", f"I measured it: {sentence(summary.headline, capital=False)}")

    def _replan(self) -> None:
        session = self.session
        if session is None or self.steps is None:
            self.replan_when_open = True
            return
        self.planning = True
        self.plan_pane.set_status("planning", "planning… (esc cancels)")
        post = self.post

        def replan(cancelled: Cancelled) -> Planned:
            return Planned(session.replan(progress=lambda f, text: post(PlanProgress(f, text)), cancelled=cancelled))

        self.steps.submit("plan", replan)

    # ------------------------------------------------------------------ text and choices
    @on(AnswerBar.Submitted)
    def on_text(self, message: AnswerBar.Submitted) -> None:
        self._take(message.text)

    @on(AnswerBar.Chosen)
    def on_choice(self, message: AnswerBar.Chosen) -> None:
        if message.kind in ANSWER_WORDS:
            self._take(ANSWER_WORDS[message.kind])
        elif message.kind == "option" and message.index is not None:
            # an option answers the choice question open now, never the next one: a digit key
            # answers at once, and the Enter a person types after it selected the list's
            # highlighted option again, which was queued and read as "1" (1 cm/s) by the next
            if self.phase == "asking" and self.question is not None and self.question.kind == CHOICE:
                self._take(str(message.index))

    def _take(self, text: str) -> None:
        """Use the text now if the robot is ready for it, else queue it (never drop it)."""
        if self.phase == "broken":
            self.say("note", "There is no scenario to repair: ctrl+o picks one.")
            return
        if not self.pending and self.phase in ("explain", "asking", "done") and self._ready_for_text():
            self._use_text(text)
            return
        self.pending.append(text)
        self.answer_bar.show_pending(list(self.pending))

    def _use_text(self, text: str) -> None:
        self.say("user", text)
        if self.phase == "asking" and self.question is not None:
            self._answer(text)
        else:
            self._explain(text)

    def _explain(self, text: str) -> None:
        session = self.session
        if asks_why(text) and session is not None and self.steps is not None:
            # no question open: what the last change did (the session's words)
            back = self.phase

            def why(cancelled: Cancelled) -> Turned:
                return Turned(Reason(session.why(), None), said=text)

            self.phase = "thinking"
            self._why_back = back
            self.steps.submit("why", why)
            return
        if self.scorer is None and self.scorer_error:
            self.say("error", f"I cannot read explanations: {sentence(self.scorer_error, capital=False)}")
            return
        assert session is not None and self.steps is not None
        self.said, self.again = text, None
        self.phase = "thinking"
        self.tree_pane.tree_view.clear_marks()

        def explain(cancelled: Cancelled) -> Turned:
            return _turned(session, session.explain(text))

        self.steps.submit("explanation", explain)

    def _answer(self, text: str) -> None:
        session = self.session
        assert session is not None and self.steps is not None
        self.phase = "thinking"

        def answer(cancelled: Cancelled) -> Turned:
            before = _answered(session)
            return _turned(session, session.answer(text), said=text, answered_before=before)

        self.steps.submit("answer", answer)

    def on_turned(self, message: Turned) -> None:
        if self.session is None or self.scenario is None or self.late(message):
            return
        if self.after_first_turn is not None and not self._warm_up_timed:
            # while the person reads the first turn, not at once: the warm-up's imports hold the
            # GIL for about a second, and drawing that very turn waited for them (one timer)
            self._warm_up_timed = True
            self.set_timer(WARM_UP_AFTER_S, self._warm_up)
        self.show_notices()
        turn = message.turn
        if isinstance(turn, Reason):  # "why?": the reason, and the question (if any) stays open
            self.say("robot", turn.text)
            if turn.question is not None:
                self.question = turn.question
                self.phase = "asking"
                self._show_prompt()
            else:
                self.phase = self._why_back if self._why_back in ("explain", "done") else "explain"
            return
        self.tree_pane.show_candidates(list(message.candidates))
        for node, kind in message.marks:
            self.tree_pane.tree_view.mark(node, kind)
        if message.note:  # the person did not say this value: which one the robot took, and how to change it
            self.say("robot", message.note)
        if message.said is None and message.recognised is False:
            self.say("note", "I did not recognise any of those words, so I will ask step by step.")
        if isinstance(turn, Question):
            self._show_question(turn)
            return
        self.question = None
        self.tree_pane.tree_view.show_current(None)
        if not turn.added:
            # the session's own words when it has them (a declined offer says what to try)
            self.say("robot", turn.message or "I could not find a rule that fits. Could you say what went wrong "
                                              "in other words?")
            self.phase = "explain"
            return
        self.constraints_pane.show(self.active, self.scenario.domain)
        if turn.message:  # the session's words: a value changed (from what to what), a fix taken as a cost
            self.say("robot", f"{turn.message} Planning again…")
        else:
            self.say("robot", f"Got it: I will {' and '.join(self.words(i) for i in turn.added)}. Planning again…")
        self.phase = "planning"
        self._replan()

    def _warm_up(self) -> None:
        warm, self.after_first_turn = self.after_first_turn, None
        if warm is not None and self.loader is not None:
            self.loader.submit("warm-up", lambda cancelled: warm())

    def _show_question(self, question: Question) -> None:
        self.question = question
        self.tree_pane.tree_view.show_current(question.node)
        self.say("robot", question.text)
        self.session_log.write("question", text=question.text, kind=question.kind)
        self.phase = "asking"
        self._show_prompt()  # a new question in the same phase

    def on_step_failed(self, message: StepFailed) -> None:
        if self.late(message):
            return
        self.show_notices()
        self.session_log.write("problem", what=message.what, text=message.text)
        if message.what == "answer" and self.question is not None:
            self.session_log.write("bad_answer", text=self.conversation.turns[-1].text, error=message.text)
            self.say("error", message.text)  # the question stays just above: not repeated
            self.phase = "asking"
            self._release_pending()
            return
        if message.what == "scenario":
            self.plan_pane.set_status("failed", "no scenario")
            self.say("error", f"{message.text}. Press ctrl+o to pick another scenario.".replace("..", "."))
            self.planning = False
            self.phase = "broken"
            return
        if message.what == "planner":
            self.say("error", f"The planner could not start: {sentence(message.text, capital=False)} "
                              "I can still ask questions; plans will fail until it starts (ctrl+r tries again).")
            return
        if message.what == "scorer":
            self.scorer_error = message.text
            self.say("error", f"I cannot read explanations: {sentence(message.text, capital=False)}")
            self._release_pending()
            return
        self.say("error", sentence(message.text))
        if message.what == "plan":
            self.planning = False
            self.plan_pane.set_status("failed", "the plan stopped on an error: the plan shown is the one in force")
        if self.phase in ("thinking", "planning"):
            self.phase = "asking" if self.session is not None and self.session.question is not None else "explain"

    @on(PushToTalk.Confirming)
    def on_speech_confirming(self, message: PushToTalk.Confirming) -> None:
        choices = message.choices
        others = "".join(f" or “{c}”" for c in choices[1:])
        self.say("robot", f"I heard “{choices[0]}”{others}: which is right? (Enter: the first; "
                          "No: say or type it again)")

    @on(PushToTalk.Notice)
    def on_speech_notice(self, message: PushToTalk.Notice) -> None:
        self.say("note", message.text)

    # ------------------------------------------------------------------ typing anywhere
    def on_key(self, event: events.Key) -> None:
        """A printable key no pane used goes to the answer box (typing never goes nowhere)."""
        box = self.answer_bar.input
        if not event.is_printable or event.character is None or isinstance(self.focused, Input):
            return
        bound = self.active_bindings.get(event.key)
        if bound is not None and bound.enabled:
            return  # a key of the focused pane (y / n / u on the buttons, m and x in the table)
        box.focus()
        box.insert_text_at_cursor(event.character)
        event.stop()

    # ------------------------------------------------------------------ actions
    def check_action(self, action: str, parameters: tuple[object, ...]) -> bool | None:
        """None shows a key disabled in the footer; every key stays listed where it applies."""
        if action == "undo":
            return True if self.active and self.phase != "loading" else None
        if action == "toggle_mode":
            return True if self.active else None
        if action == "cancel_plan":
            return True if self.planning else None
        if action == "replan":
            return True if self.session is not None and not self.planning and self.phase != "asking" else None
        if action == "save":
            return True if self.scenario is not None else None
        return True

    def _change_constraints(self, what: str, change: Callable[[Session], ActiveConstraint | None],
                            note: Callable[[ActiveConstraint], str]) -> None:
        """Undo, remove, bound/cost: an open question is set aside (it was about the plan
        before the change), a running plan is stopped, and the skill is planned again."""
        session = self.session
        if session is None or self.steps is None:
            return
        closing = self.phase in ("asking", "thinking") or session.question is not None
        if self.planning:
            self.steps.cancel_current()
        self.question = None
        self.phase = "planning"
        self.planning = True
        self.plan_pane.set_status("planning", "planning… (esc cancels)")
        post = self.post

        def step(cancelled: Cancelled) -> list[Message]:
            out: list[Message] = []
            closed = False
            if session.question is not None:
                session.stop_dialogue()  # the question was about the plan before this change
                closed = True
            item = change(session)
            if item is not None:
                out.append(ConstraintsChanged(note(item), closed_question=closed))
            post_all(post, out)
            return [Planned(session.replan(progress=lambda f, text: post(PlanProgress(f, text)),
                                           cancelled=cancelled))]

        self.steps.submit(what, step)
        if closing:
            self.tree_pane.tree_view.show_current(None)

    def on_constraints_changed(self, message: ConstraintsChanged) -> None:
        if self.late(message):
            return
        if self.scenario is not None:
            self.constraints_pane.show(self.active, self.scenario.domain)
        extra = " I set the open question aside." if message.closed_question else ""
        self.say("note", f"{message.note}{extra} Planning again…")

    def action_undo(self) -> None:
        if not self.active:
            self.notify("There is no constraint to undo.")
            return
        self._change_constraints("undo", lambda s: s.undo(), lambda item: f"Took back: {self.words(item)}.")

    @on(ConstraintTable.RemoveRequested)
    def remove_constraint(self, message: ConstraintTable.RemoveRequested) -> None:
        index = message.index
        if 0 <= index < len(self.active):
            self._change_constraints("remove", lambda s: s.remove(index),
                                     lambda item: f"Removed: {self.words(item)}.")

    @on(ConstraintTable.ModeToggled)
    def on_mode_toggled(self, message: ConstraintTable.ModeToggled) -> None:
        self._toggle(message.index)

    def action_toggle_mode(self) -> None:
        table = self.constraints_pane.query_one(ConstraintTable)
        self._toggle(table.cursor_row if table.row_count else len(self.active) - 1)

    def _toggle(self, index: int) -> None:
        active = self.active
        if not 0 <= index < len(active):
            return
        mode = "cost" if active[index].mode == "bound" else "bound"

        def note(item: ActiveConstraint) -> str:
            what = "must hold (a bound)" if item.mode == "bound" else "is preferred (a cost)"
            return f"Now “{self.words(item)}” {what}."

        self._change_constraints("mode", lambda s: s.set_mode(index, mode), note)

    def action_replan(self) -> None:
        if self.phase == "asking":
            self.notify("Answer the question first, or ctrl+z to take the last constraint back.")
            return
        if self.planning:
            return
        self.phase = "planning" if self.phase != "done" else "planning"
        self._replan()

    def action_cancel_plan(self) -> None:
        if self.planning and self.steps is not None and self.steps.cancel_current():
            self.plan_pane.set_status("planning", "cancelling…")

    def action_restart(self) -> None:
        self.start_scenario(self.scenario_path)

    def action_switch_scenario(self) -> None:
        titles = {path: scenario_title(path) for path in scenario_files(self.scenario_path)}

        def picked(path: Path | None) -> None:
            if path is not None:
                self.start_scenario(path)

        self.app.push_screen(ScenarioPicker(self.scenario_path, titles), picked)

    def action_save(self) -> None:
        folder = (self.data_dir or Path.cwd()) / "sessions"
        log_path = self.session_log.path
        stem = log_path.stem if log_path is not None else f"session-{int(time.time())}"
        script, text = folder / f"{stem}.script", folder / f"{stem}.txt"
        try:
            folder.mkdir(parents=True, exist_ok=True)
            script.write_text(write_script(self.session_log.records, self.scenario_path), encoding="utf-8")
            text.write_text(self.conversation.plain_text() + "\n", encoding="utf-8")
        except OSError as exc:
            self.notify(f"Could not save: {exc.strerror or exc}", severity="error")
            return
        self.session_log.write("saved", script=str(script), text=str(text))
        name = self.scenario.name if self.scenario is not None else str(self.scenario_path)
        self.say("note", f"Saved the session to {_home(script)} (and the transcript beside it). "
                         f"Replay it with: parsec-tui run {name} --script {_home(script)}")
        self.notify(script.name, title="Saved", timeout=6)


def _answered(session: Session) -> int:
    """How many answers the session's dialogue holds (its own state, read in the step thread)."""
    dialogue = session.dialogue
    return len(dialogue.state.turns) if dialogue is not None and dialogue.state is not None else 0


def _turned(session: Session, turn: Question | DialogueEnd | Reason, said: str | None = None,
            answered_before: int | None = None) -> Turned:
    """What the screen needs of a dialogue step, read in the step thread (the dialogue's
    state belongs to that thread). ``answered_before``: the dialogue's answers before this
    one (its note is said only when this answer went to the dialogue, not to an offer)."""
    if isinstance(turn, Reason):
        return Turned(turn, said)
    dialogue = session.dialogue
    state = dialogue.state if dialogue is not None else None
    marks = []
    turns = state.turns if state is not None else (turn.outcome.turns if isinstance(turn, DialogueEnd) else [])
    note = ""
    if said is not None and turns:
        question, answer = turns[-1]
        if question.kind == "yes_no" and question.parts:
            # the whole reading marks each part the answer says something of ("no, not the
            # second"); a plain no says one of them is wrong, not which
            marks.extend((part.node, verdict) for part, verdict in zip(question.parts, question.verdicts(answer))
                         if verdict)
        elif question.kind == "yes_no":
            marks.append((question.node, answer.kind))
        if answered_before is not None and len(turns) > answered_before:
            note = getattr(answer, "note", "") or ""  # a value the robot chose ("not sure") or worked out, as ask says
    recognised = None
    if state is not None and said is None:
        recognised = bool(state.scores.values)
    return Turned(turn, said, candidates=candidates(state) if state is not None else (), marks=tuple(marks),
                  recognised=recognised, note=note)


def _then(message: str) -> str:
    """The session's sentence on what a value change did, before the verdict ("" when none)."""
    return f"{sentence(message)} " if message else ""


def post_all(post: Callable[[Message], object], messages: list[Message]) -> None:
    for message in messages:
        post(message)
    messages.clear()


def _home(path: Path) -> str:
    """The path with the home folder as ~ (shorter in a narrow terminal)."""
    try:
        return "~/" + str(path.relative_to(Path.home()))
    except ValueError:
        return str(path)

"""The parsec-tui app: one controller that drives the core Dialogue and the planner.

The app holds no part of the algorithm. It keeps the conversation state (the active
constraints, the current question), starts the slow work in thread workers (scenario,
WordNet scorer, planner, dialogue steps) and shows what they post back (messages.py).
Algorithm 1's loop lives here only as "plan; if it fails, ask again".
"""
from __future__ import annotations

import asyncio
import logging
import threading
import time
from concurrent.futures import Future, ThreadPoolExecutor
from pathlib import Path
from typing import Any, Callable, Iterable

from textual import on, work
from textual.app import App, SystemCommand
from textual.binding import Binding
from textual.containers import Horizontal, Vertical
from textual.screen import Screen
from textual.widgets import Footer, Header, Input
from textual.worker import get_current_worker

from parsec_tui.core.domain import ActiveConstraint
from parsec_tui.core.methods import DEFAULT_METHOD
from parsec_tui.errors import ParsecError, describe
from parsec_tui.logs import record
from parsec_tui.session.log import SessionLog, default_data_dir
from parsec_tui.session.script import write_script

from . import backend
from .messages import (
    BackgroundFailed,
    DialogueStep,
    PlanFinished,
    PlannerReady,
    PlanProgress,
    ScenarioLoaded,
    ScorerReady,
)
from .plan_view import PlanSummary, summarize
from .screens.help import HelpScreen
from .screens.scenario_picker import ScenarioPicker
from .widgets.answer_bar import AnswerBar
from .widgets.constraints import ConstraintsPane, ConstraintTable
from .widgets.conversation import ConversationPane
from .widgets.parsec_tree import ParsecTreePane
from .widgets.plan import PlanPane

log = logging.getLogger(__name__)

# (action, title, help) for the command palette; keys come from BINDINGS.
COMMANDS = [
    ("help", "Help", "List every key and what the robot is doing"),
    ("undo", "Undo last constraint", "Remove the constraint added last and plan again"),
    ("replan", "Plan again", "Plan the skill again with the active constraints"),
    ("cancel_plan", "Cancel plan", "Stop the plan that is running"),
    ("restart", "Restart", "Forget the constraints and start this scenario over"),
    ("switch_scenario", "Switch scenario", "Pick another scenario file"),
    ("save", "Save session", "Write the session as a replayable script and a plain-text transcript"),
]


WORKER_THREAD = "parsec-worker"


class DaemonExecutor(ThreadPoolExecutor):
    """Thread workers in daemon threads: quitting never waits for WordNet or a plan to finish
    (the default executor joins its threads at exit, which kept the process up ~15 s)."""

    def submit(self, fn, /, *args, **kwargs) -> Future:
        future: Future = Future()

        def run() -> None:
            if not future.set_running_or_notify_cancel():
                return
            try:
                future.set_result(fn(*args, **kwargs))
            except BaseException as exc:  # handed to the awaiting worker, which reports it
                future.set_exception(exc)

        threading.Thread(target=run, name=WORKER_THREAD, daemon=True).start()
        return future

    def shutdown(self, wait: bool = True, *, cancel_futures: bool = False) -> None:
        return None


def live(handler):
    """Skip a worker's message that arrives while the app is shutting down (no screen left)."""
    import functools

    @functools.wraps(handler)
    def wrapper(self, *args, **kwargs):
        if not self.screen_stack or self._exit_renderables or not self.is_running:
            return None
        return handler(self, *args, **kwargs)

    return wrapper


def sentence(text: str, capital: bool = True) -> str:
    """'the cup tilted 44°' -> 'The cup tilted 44°.' (capital=False after a colon)."""
    text = text.strip()
    if not text:
        return ""
    if capital:
        text = text[0].upper() + text[1:]
    return text if text[-1] in ".!?" else text + "."


class ParsecApp(App[int]):
    TITLE = "parsec-tui"
    CSS_PATH = [Path(__file__).parent / "app.tcss", Path(__file__).parent / "panes.tcss"]
    COMMAND_PALETTE_BINDING = "ctrl+p"
    # Plain keys that every terminal sends; priority so they work while typing.
    BINDINGS = [
        Binding("f1", "help", "Help", id="app.help", priority=True),
        Binding("ctrl+z", "undo", "Undo", id="app.undo", priority=True),
        Binding("f5", "replan", "Plan again", id="app.replan", priority=True),
        Binding("escape", "cancel_plan", "Cancel plan", id="app.cancel"),
        Binding("ctrl+r", "restart", "Restart", id="app.restart", priority=True),
        Binding("ctrl+o", "switch_scenario", "Scenario", id="app.scenario", priority=True),
        Binding("ctrl+s", "save", "Save", id="app.save", priority=True),
        Binding("ctrl+q", "quit", "Quit", id="app.quit", priority=True),
    ]

    def __init__(
        self,
        scenario_path: str | Path,
        method: str = DEFAULT_METHOD,
        seed: int = 0,
        *,
        planner_factory: Callable[[Any], Any] | None = None,
        scorer_factory: Callable[[Any], Any] | None = None,
        data_dir: Path | None | bool = True,
        lexicon: Any = None,
    ) -> None:
        """``planner_factory(scenario)`` and ``scorer_factory(scenario)`` default to the real
        Drake planner and WordNet scorer; tests inject others. ``data_dir=None`` writes no
        transcript; ``True`` uses the user's data directory. ``lexicon``: the person's taught
        words (``session.lexicon.UserLexicon``), read and taught by every dialogue; None
        learns nothing."""
        super().__init__()
        self.scenario_path = Path(scenario_path)
        self.method = method
        self.seed = seed
        self.lexicon = lexicon
        self.planner_factory = planner_factory or backend.real_planner
        self.scorer_factory = scorer_factory or backend.real_scorer
        self.data_dir = default_data_dir() if data_dir is True else (data_dir or None)
        self._scorers: dict[str, Any] = {}  # domain name -> scorer (WordNet loads once)
        self._reset_state()

    # ------------------------------------------------------------------ state
    def _reset_state(self) -> None:
        self.scenario: Any = None
        self.parsec_tree: Any = None
        self.scorer: Any = None
        self.planner: Any = None
        self.dialogue: Any = None
        self.question: Any = None
        self.asked: Any = None  # the question being answered while the engine works
        self.phase = "loading"  # loading | explain | thinking | asking | planning | done | broken
        self.active: list[ActiveConstraint] = []
        self.baseline: Any = None  # the first run's result (the "before" of the metrics)
        self.last_failed: Any = None  # the latest failed plan: evidence (grounding) for the next dialogue
        self.session_feasibility: bool | None = None  # did the session's first dialogue use the feasibility check
        self.last_summary: PlanSummary | None = None
        self.pending_explanation: str | None = None
        self.told_failure = False  # has the conversation said how the skill failed?
        self.plan_cancel = False  # read by the planner's cooperative cancel
        self.plan_running = False  # a plan (the first run or a re-plan) is in a worker
        self.replan_pending = False  # a constraint came before the planner was ready
        self.planner_error: str | None = None  # the planner cannot start (no pydrake, bad scene)
        self.scorer_error: str | None = None  # WordNet could not be loaded
        self.transcript = SessionLog(path=None)

    # ------------------------------------------------------------------ layout
    def compose(self):
        # Kept as attributes: workers' messages may arrive while a modal screen is on top,
        # where a query would search the wrong screen.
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
            with Vertical(id="right"):
                yield self.tree_pane
                yield self.constraints_pane
                yield self.plan_pane
        yield Footer()

    def on_mount(self) -> None:
        asyncio.get_running_loop().set_default_executor(DaemonExecutor(max_workers=1))
        if self.is_headless:  # a blinking cursor makes snapshots flaky
            self.answer_bar.input.cursor_blink = False
        for pane in (self.conversation, self.tree_pane, self.constraints_pane, self.plan_pane):
            pane.border_title = type(pane).BORDER_TITLE
        self.start_scenario(self.scenario_path)

    def background_failed(self, what: str, exc: BaseException) -> None:
        """A worker's fault: logged (traceback at debug), then one line for the person."""
        record(log, f"TUI {what}", exc, logging.INFO if isinstance(exc, ParsecError) else logging.WARNING)
        self.post_message(BackgroundFailed(what, describe(exc)))

    def say(self, who: str, text: str) -> None:
        self.conversation.add(who, text)

    def words(self, item: ActiveConstraint) -> str:
        """An active constraint in plain words (with its value)."""
        return item.constraint.render(self.scenario.domain)

    def set_phase(self, phase: str) -> None:
        self.phase = phase
        mode = {"explain": "explain", "done": "done"}.get(phase, "busy")
        if phase == "asking" and self.question is not None:
            mode = "value" if self.question.kind == "value" else "yes_no"
        self.answer_bar.set_mode(mode, unit=getattr(self.question, "unit", None),
                                 suggested=backend.suggested_text(self.question))
        self.refresh_bindings()

    # ------------------------------------------------------------------ scenario
    def start_scenario(self, path: Path) -> None:
        self.workers.cancel_all()
        self.plan_cancel = True
        self._reset_state()
        self.scenario_path = Path(path)
        self.conversation.clear_turns()
        self.constraints_pane.show([])
        self.plan_pane.reset()
        self.plan_pane.set_status("idle", "loading the scenario…")
        self.tree_pane.show_candidates([])
        self.set_phase("loading")
        self.load_scenario(self.scenario_path)

    @work(thread=True, exclusive=True, group="scenario", exit_on_error=False, description="load scenario")
    def load_scenario(self, path: Path) -> None:
        try:
            scenario, tree = backend.load(path)
        except Exception as exc:  # FileError and friends: one line for the person
            self.background_failed("scenario", exc)
            return
        self.post_message(ScenarioLoaded(scenario, tree))

    @live
    def on_scenario_loaded(self, message: ScenarioLoaded) -> None:
        self.scenario, self.parsec_tree = message.scenario, message.tree
        self.scenario_path = Path(getattr(self.scenario, "path", self.scenario_path))  # "handoff" -> its file
        name = getattr(self.scenario, "name", self.scenario_path.stem)
        self.sub_title = getattr(self.scenario, "title", "") or name
        self.transcript = SessionLog.start(self.data_dir, name)
        self.session_feasibility = None  # a new session log: its first dialogue decides again
        self.transcript.write("scenario", name=name, path=str(self.scenario_path), method=self.method, seed=self.seed)
        if self.transcript.error:
            self.notify(self.transcript.error, title="Session log", severity="warning")
        domain = self.scenario.domain
        self.tree_pane.tree_view.load(self.parsec_tree.root, lambda node: node.label(domain))
        description = (getattr(self.scenario, "description", "") or "").strip()
        failure = (getattr(self.scenario, "failure_summary", "") or "").strip()
        self.told_failure = bool(failure)
        if failure:  # known from the scenario file: the first screen says it at once
            self.say("robot", f"{description} {sentence(failure)} What went wrong?".strip())
        else:
            self.say("robot", f"{description} Let me run the skill…".strip())
        self.set_phase("explain")
        self.plan_pane.set_status("planning", "running the skill… (esc cancels)")
        self.plan_running = True
        self.load_planner_and_run(self.scenario)
        self.load_scorer(self.scenario)

    @work(thread=True, exclusive=True, group="scorer", exit_on_error=False, description="load WordNet")
    def load_scorer(self, scenario: Any) -> None:
        key = getattr(scenario.domain, "name", "domain")
        try:
            scorer = self._scorers.get(key) or self.scorer_factory(scenario)
        except Exception as exc:
            self.background_failed("scorer", exc)
            return
        self._scorers[key] = scorer
        self.post_message(ScorerReady(scorer))

    @live
    def on_scorer_ready(self, message: ScorerReady) -> None:
        self.scorer = message.scorer
        if self.pending_explanation is not None:
            text, self.pending_explanation = self.pending_explanation, None
            self.begin_dialogue(text)

    # ------------------------------------------------------------------ planning
    @work(thread=True, exclusive=True, group="plan", exit_on_error=False, description="run the skill")
    def load_planner_and_run(self, scenario: Any) -> None:
        started = time.monotonic()
        try:
            planner = self.planner_factory(scenario)
        except Exception as exc:
            self.background_failed("planner", exc)
            return
        self.post_message(PlannerReady(planner))
        self._run_plan(planner, [], baseline=True, started=started)

    @live
    def on_planner_ready(self, message: PlannerReady) -> None:
        self.planner = message.planner
        self.refresh_bindings()
        if backend.feasibility_running():
            self.say("note", "While you type, I am trying out each change I could make, to learn which "
                             "ones I can do (about half a minute, once per scenario).")

    def _run_plan(self, planner: Any, active: list[ActiveConstraint], baseline: bool, started: float) -> None:
        """Runs in a worker thread."""
        worker = get_current_worker()
        self.plan_cancel = False

        def cancelled() -> bool:
            return self.plan_cancel or worker.is_cancelled

        def progress(fraction: float, text: str = "") -> None:
            self.post_message(PlanProgress(fraction, text))

        try:
            result = backend.plan(planner, active, progress=progress, cancelled=cancelled)
        except Exception as exc:
            self.background_failed("plan", exc)
            return
        if cancelled():
            self.post_message(BackgroundFailed("cancelled", "planning cancelled"))
            return
        self.post_message(PlanFinished(result, baseline, time.monotonic() - started))

    @work(thread=True, exclusive=True, group="plan", exit_on_error=False, description="plan the skill")
    def replan_worker(self, active: list[ActiveConstraint]) -> None:
        self._run_plan(self.planner, active, baseline=False, started=time.monotonic())

    def start_replan(self) -> None:
        if self.planner_error:
            self.say("error", f"I cannot plan: {sentence(self.planner_error, capital=False)} "
                              "The constraint is kept; ctrl+s saves the session to replay later.")
            self.set_phase("explain")
            return
        if self.planner is None or (self.plan_running and self.last_summary is None):
            self.replan_pending = True  # the first run is still going: plan right after it
            self.say("note", "The planner is still starting; I will plan as soon as it is ready.")
            self.set_phase("planning")
            return
        self.set_phase("planning")
        self.plan_pane.set_status("planning", "planning… (esc cancels)")
        self.plan_running = True
        self.replan_worker(list(self.active))

    @live
    def on_plan_progress(self, message: PlanProgress) -> None:
        self.plan_pane.set_progress(message.fraction)
        if message.text:
            self.plan_pane.set_status("planning", f"planning… {message.text} (esc cancels)")

    @live
    def on_plan_finished(self, message: PlanFinished) -> None:
        self.plan_running = False
        summary = summarize(message.result)
        self.last_summary = summary
        self.call_after_refresh(self.refresh_bindings)
        self.plan_pane.show_result(summary, baseline=message.baseline)
        self.transcript.write(
            "plan",
            baseline=message.baseline,
            success=summary.success,
            headline=summary.headline,
            metrics=summary.metrics,
            violations=list(summary.violations),
            fault=summary.fault,
            seconds=round(message.seconds, 3),
            constraints=[backend.key(a.constraint) for a in self.active],
        )
        if message.baseline and self.replan_pending:
            self.replan_pending = False
            self.call_later(self.start_replan)
        if message.baseline:
            self.baseline = message.result
            if not summary.success:
                self.last_failed = message.result
            if summary.fault:
                self.plan_pane.set_status("failed", f"the planner could not run: {summary.fault}")
                self.say("error", f"The planner could not run: {summary.fault}")
                return
            if summary.success:
                self.plan_pane.set_status("success", f"the skill works: {summary.headline}")
                self.say("robot", f"The skill ran fine this time ({summary.headline}). Tell me if something is still wrong.")
                self.set_phase("done")
                return
            self.plan_pane.set_status("failed", f"failed: {summary.headline}")
            if not self.told_failure:
                self.told_failure = True
                self.say("robot", f"It failed: {sentence(summary.headline, capital=False)} What went wrong?")
            elif summary.headline and summary.headline.lower() not in self.conversation.turns[0].text.lower():
                self.say("robot", f"I measured it: {sentence(summary.headline, capital=False)}")
            return
        if not summary.success and not summary.fault:
            self.last_failed = message.result
        if summary.success:
            self.plan_pane.set_status("success", f"works now: {summary.headline}")
            self.say("robot", f"Done — the skill works now: {sentence(summary.headline, capital=False)}")
            self.set_phase("done")
        elif summary.fault:
            self.plan_pane.set_status("failed", f"planner problem: {summary.fault}")
            self.say("error", f"The planner stopped: {sentence(summary.fault)} Press ctrl+z to undo the last "
                              "constraint, or say again what went wrong.")
            self.set_phase("explain")
        else:
            self.plan_pane.set_status("failed", f"still failing: {summary.headline}")
            self.say("robot", f"It still fails: {sentence(summary.headline, capital=False)} What else went wrong?")
            self.set_phase("explain")

    # ------------------------------------------------------------------ dialogue
    @on(AnswerBar.Submitted)
    def on_text(self, message: AnswerBar.Submitted) -> None:
        text = message.text
        if self.phase in ("explain", "done"):
            self.say("user", text)
            self.transcript.write("explanation", text=text)
            self.begin_dialogue(text)
        elif self.phase == "asking" and self.question is not None:
            self.give_answer(None, text)  # read in the worker: the quantity reader can be slow
        elif self.phase == "loading":
            self.say("note", "One moment — the scenario is still loading.")
        else:
            self.say("note", "One moment — I am still working on the last step.")

    @on(AnswerBar.Chosen)
    def on_choice(self, message: AnswerBar.Chosen) -> None:
        if self.phase != "asking" or self.question is None or self.question.kind != "yes_no":
            return
        words = {"yes": "yes", "no": "no", "unsure": "not sure"}
        self.give_answer(backend.answer_of(message.kind), words[message.kind])

    def begin_dialogue(self, explanation: str) -> None:
        if self.scorer is None and self.scorer_error:
            self.say("error", f"I cannot read explanations: {sentence(self.scorer_error, capital=False)}")
            self.set_phase("explain")
            return
        if self.scorer is None:
            self.pending_explanation = explanation
            self.set_phase("thinking")
            self.say("note", "Loading word meanings (WordNet, a few seconds)…")
            return
        self.set_phase("thinking")
        self.dialogue_start_worker(explanation)

    @work(thread=True, exclusive=True, group="dialogue", exit_on_error=False, description="score the explanation")
    def dialogue_start_worker(self, explanation: str) -> None:
        try:
            # The first dialogue decides whether this session uses the feasibility check
            # (a replay of the saved script uses it, or not, the same way throughout).
            evidence = backend.grounding(self.planner, self.last_failed,
                                         self.scenario if self.session_feasibility is not False else None)
            if not self.active and evidence is not None and self.session_feasibility is None:
                self.session_feasibility = bool(getattr(evidence, "feasibility", None))
                self.call_from_thread(self.transcript.write, "feasibility", used=self.session_feasibility)
            dialogue = backend.new_dialogue(
                self.parsec_tree, self.scorer, explanation, self.method, self.seed,
                grounding=evidence, active=[a.constraint for a in self.active], lexicon=self.lexicon,
            )
            question = dialogue.question
        except Exception as exc:
            self.background_failed("dialogue", exc)
            return
        self.post_message(DialogueStep(dialogue, question))

    @work(thread=True, exclusive=True, group="dialogue", exit_on_error=False, description="next question")
    def dialogue_answer_worker(self, dialogue: Any, answer: Any, said: str) -> None:
        try:
            if answer is None:
                answer = backend.parse_answer(said, dialogue.question)
            question = dialogue.answer(answer)
        except ValueError as exc:  # AnswerError: nothing changed, the same question stands
            self.post_message(BackgroundFailed("answer", describe(exc)))
            return
        except Exception as exc:
            self.background_failed("dialogue", exc)
            return
        self.post_message(DialogueStep(dialogue, question, answered=(said, answer)))

    def give_answer(self, answer: Any, said: str) -> None:
        """``answer`` None: the worker reads ``said`` with the core's parse_answer."""
        self.say("user", said)
        self.asked = self.question
        self.question = None
        self.set_phase("thinking")
        self.dialogue_answer_worker(self.dialogue, answer, said)

    @live
    def on_dialogue_step(self, message: DialogueStep) -> None:
        if self.phase != "thinking":
            return  # restarted meanwhile
        asked, self.asked = self.asked, None
        if message.answered is not None and asked is not None:
            said, answer = message.answered
            self.transcript.write("answer", text=said, kind=getattr(answer, "kind", None),
                                  value=getattr(answer, "value", None), question=asked.text)
        if asked is not None and asked.kind == "yes_no":
            turns = getattr(self.dialogue.state, "answers", {})
            self.tree_pane.tree_view.mark(asked.node, turns.get(asked.node.id, "unsure"))
        self.dialogue, self.question = message.dialogue, message.question
        self.tree_pane.show_candidates(backend.candidates(self.dialogue, self.scenario.domain))
        scores = getattr(getattr(self.dialogue, "state", None), "scores", None)
        if message.answered is None and scores is not None and not scores.values:
            self.say("note", "I did not recognise any of those words, so I will ask step by step.")
        if self.question is not None:
            self.tree_pane.tree_view.show_current(self.question.node)
            self.say("robot", self.question.text)
            self.transcript.write("question", text=self.question.text, kind=self.question.kind)
            self.set_phase("asking")
            return
        self.tree_pane.tree_view.show_current(None)
        outcome = self.dialogue.outcome
        found = list(getattr(outcome, "constraints", None) or [])  # some methods find several
        self.transcript.write("outcome", **backend.outcome_record(outcome, self.scenario.domain))
        if not found:
            self.say("robot", "I could not find a rule that fits. Could you say what went wrong in other words?")
            self.set_phase("explain")
            return
        items = [backend.active_constraint(c, self.scenario.domain) for c in found]
        for item in items:
            self.active.append(item)
            self.transcript.write("constraint", constraint=backend.key(item.constraint), text=self.words(item),
                                  mode=item.mode)
        self.constraints_pane.show(self.active, self.scenario.domain)
        self.say("robot", f"Got it: I will {' and '.join(self.words(i) for i in items)}. Planning again…")
        self.start_replan()

    @live
    def on_background_failed(self, message: BackgroundFailed) -> None:
        self.transcript.write("problem", what=message.what, text=message.text)
        if message.what == "answer" and self.asked is not None:
            self.question, self.asked = self.asked, None
            self.transcript.write("bad_answer", text=self.conversation.turns[-1].text, error=message.text)
            self.say("error", message.text)  # the question stays just above: not repeated
            self.set_phase("asking")
            return
        if message.what in ("cancelled", "plan", "planner"):
            self.plan_running = False
            self.refresh_bindings()
        if message.what == "cancelled":
            self.plan_pane.set_status("idle", "planning cancelled — F5 plans again, ctrl+z undoes")
            self.say("note", "Planning cancelled. F5 plans again; ctrl+z removes the last constraint.")
            if self.phase == "planning":
                self.set_phase("explain")
            return
        if message.what == "scenario":
            self.plan_pane.set_status("failed", "no scenario")
            self.say("error", f"{message.text} — press ctrl+o to pick another scenario.")
            self.set_phase("broken")
            return
        if message.what == "planner":
            self.planner_error = message.text
            self.replan_pending = False
        if message.what in ("planner", "plan"):
            self.plan_pane.set_status("failed", f"planner problem: {message.text}")
            self.say("error", f"The planner could not run: {sentence(message.text)}")
            if self.phase == "planning":
                self.set_phase("explain")
            return
        self.say("error", message.text)
        if message.what == "scorer":
            self.pending_explanation = None
            self.scorer_error = message.text
        self.set_phase("explain")

    # ------------------------------------------------------------------ actions
    def check_action(self, action: str, parameters: tuple[object, ...]) -> bool | None:
        if action == "undo":
            return bool(self.active)
        if action == "cancel_plan":
            return self.plan_running
        if action == "replan":
            return self.planner is not None and not self.plan_running and self.phase != "loading"
        if action == "save":
            return self.scenario is not None
        return True

    async def action_quit(self) -> None:
        self.plan_cancel = True  # the planner stops at its next check instead of delaying exit
        backend.stop_feasibility_checks()
        await super().action_quit()

    def action_help(self) -> None:
        longer = {action: help_text for action, _, help_text in COMMANDS}
        longer["quit"] = "Quit (the session is written to disk as it goes)"
        keys = []
        for binding in self.BINDINGS:
            if isinstance(binding, Binding):
                keys.append((binding.key.split(",")[0], longer.get(binding.action, binding.description)))
        where = str(self.transcript.path) if self.transcript.path else "not written (no data directory)"
        self.push_screen(HelpScreen(keys, session=where))

    def _constraints_changed(self, note: str) -> None:
        self.constraints_pane.show(self.active, self.scenario.domain)
        self.say("note", note)
        if self.phase == "asking":
            return  # the dialogue goes on; the next confirmed constraint re-plans with these
        self.start_replan()

    def action_undo(self) -> None:
        if not self.active:
            self.notify("There is no constraint to undo.")
            return
        self.plan_cancel = True
        item = self.active.pop()
        self.transcript.write("undo", constraint=backend.key(item.constraint))
        self._constraints_changed(f"Removed: {self.words(item)}.")

    @on(ConstraintTable.RemoveRequested)
    def remove_constraint(self, message: ConstraintTable.RemoveRequested) -> None:
        if 0 <= message.index < len(self.active):
            self.plan_cancel = True
            item = self.active.pop(message.index)
            self.transcript.write("remove_constraint", constraint=backend.key(item.constraint))
            self._constraints_changed(f"Removed: {self.words(item)}.")

    @on(ConstraintTable.ModeToggled)
    def toggle_mode(self, message: ConstraintTable.ModeToggled) -> None:
        if 0 <= message.index < len(self.active):
            self.plan_cancel = True
            old = self.active[message.index]
            item = self.active[message.index] = ActiveConstraint(old.constraint, "cost" if old.mode == "bound" else "bound")
            self.transcript.write("mode", constraint=backend.key(item.constraint), mode=item.mode)
            what = "must hold" if item.mode == "bound" else "is preferred (a cost)"
            self._constraints_changed(f"Now “{self.words(item)}” {what}.")

    def action_replan(self) -> None:
        if self.phase == "asking":
            self.notify("Answer the question first (or ctrl+r to restart).")
            return
        self.start_replan()

    def action_cancel_plan(self) -> None:
        if self.plan_running:
            self.plan_cancel = True
            self.workers.cancel_group(self, "plan")
            self.plan_pane.set_status("planning", "cancelling…")

    def action_restart(self) -> None:
        self.start_scenario(self.scenario_path)

    def action_switch_scenario(self) -> None:
        titles = {}
        from .screens.scenario_picker import scenario_files, scenario_title

        for path in scenario_files(self.scenario_path):
            titles[path] = scenario_title(path)

        def picked(path: Path | None) -> None:
            if path is not None:
                self.start_scenario(path)

        self.push_screen(ScenarioPicker(self.scenario_path, titles), picked)

    def action_save(self) -> None:
        folder = (self.data_dir or Path.cwd()) / "sessions"
        stem = self.transcript.path.stem if self.transcript.path else f"session-{int(time.time())}"
        script = folder / f"{stem}.script"
        text = folder / f"{stem}.txt"
        try:
            folder.mkdir(parents=True, exist_ok=True)
            script.write_text(write_script(self.transcript.records, self.scenario_path), encoding="utf-8")
            text.write_text(self.conversation.plain_text() + "\n", encoding="utf-8")
        except OSError as exc:
            self.notify(f"Could not save: {exc.strerror or exc}", severity="error")
            return
        self.transcript.write("saved", script=str(script), text=str(text))
        self.notify(f"Replay with: parsec-tui run {self.scenario_path} --script {script}", title=f"Saved {script.name}", timeout=8)

    def _fatal_error(self) -> None:
        """A bug must not print a traceback at the person: log it, say one line, exit."""
        import traceback

        log.error("internal error in the TUI", exc_info=True)

        import tempfile

        where = self.data_dir or Path(tempfile.gettempdir()) / "parsec-tui"  # never litter the cwd
        log = where / "crash.log"
        try:
            where.mkdir(parents=True, exist_ok=True)
            with log.open("a", encoding="utf-8") as handle:
                handle.write(f"--- {time.ctime()} {self.scenario_path}\n{traceback.format_exc()}\n")
            detail = f"details in {log}"
        except OSError:
            detail = "the details could not be written"
        saved = f"the session so far is in {self.transcript.path}; " if self.transcript.path else ""
        self.bell()
        self._exit_renderables.append(f"parsec-tui stopped on an internal error: {saved}{detail}.")
        self._close_messages_no_wait()

    def get_system_commands(self, screen: Screen) -> Iterable[SystemCommand]:
        yield from super().get_system_commands(screen)
        for action, title, help_text in COMMANDS:
            yield SystemCommand(title, help_text, lambda a=action: self.run_action(a))

"""The parsec-tui app: keys that work everywhere, the command palette, help, quit.

Everything about repairing a skill is on the repair screen (``screens/repair.py``), a
view on one ``session.RepairSession``; the app only chooses what plans and what reads
explanations (``planner_factory``, ``scorer_factory``) and hands them over (posting's
App / MainScreen split).
"""
from __future__ import annotations

import functools
import logging
import tempfile
import time
import traceback
from collections.abc import Iterable
from pathlib import Path
from typing import TYPE_CHECKING

from textual.app import App, SystemCommand
from textual.binding import Binding
from textual.screen import Screen

from parsec_tui.core.methods import DEFAULT_METHOD
from parsec_tui.session.log import default_data_dir

from .planner_process import EarlyPlanner
from .planners import FeasibilityChecks
from .screens.help import HelpScreen
from .screens.repair import COMMANDS, RepairScreen

if TYPE_CHECKING:
    from parsec_tui.core.feedback import FeedbackScorer
    from parsec_tui.core.state import Lexicon
    from parsec_tui.scenario import Scenario

    from .ports import PlannerFactory, ScorerFactory

log = logging.getLogger(__name__)


def real_scorer(scenario: Scenario) -> FeedbackScorer:
    """The WordNet scorer, loaded now (in the loader thread)."""
    from parsec_tui.core.feedback import FeedbackScorer

    scorer = FeedbackScorer(scenario.domain)
    scorer.score("the cup")
    return scorer


def warm_quantities() -> None:
    """Load the quantity reader (pint and quantulum3 load on first use: ~1 CPU second) once
    the first turn is on screen, while the person reads it: an explanation without a number
    never needs it, and loading it before (it holds the GIL) made that first question wait
    for it; one with a number loads it then."""
    try:
        from parsec_tui.core.quantities import parse_quantity

        parse_quantity("30 cm", "distance")
    except Exception as exc:  # only a warm-up: the first explanation with a number loads it then
        log.warning("quantity reader warm-up failed: %s", exc)


class ParsecApp(App[int]):
    TITLE = "parsec-tui"
    CSS_PATH = [Path(__file__).parent / "app.tcss", Path(__file__).parent / "panes.tcss"]
    COMMAND_PALETTE_BINDING = "ctrl+p"
    BINDINGS = [
        Binding("f1", "help", "Help", id="app.help", priority=True, show=False),  # the repair screen shows it
        Binding("ctrl+q", "quit", "Quit", id="app.quit", priority=True),
    ]

    def __init__(self, scenario_path: str | Path, method: str = DEFAULT_METHOD, seed: int | None = 0, *,
                 planner_factory: PlannerFactory | None = None, scorer_factory: ScorerFactory | None = None,
                 data_dir: Path | None | bool = True, lexicon: Lexicon | None = None) -> None:
        """``planner_factory(scenario)`` and ``scorer_factory(scenario)`` default to the Drake
        planner in its own process and the WordNet scorer; tests inject others. ``data_dir=None`` writes no
        session log; ``True`` uses the user's data directory. ``lexicon``: the person's taught
        words (``session.lexicon.UserLexicon``); None learns nothing."""
        super().__init__()
        self.checks = FeasibilityChecks()
        self.scenario_path = Path(scenario_path)
        self.method = method
        self.seed = seed
        self.lexicon = lexicon
        self.early: EarlyPlanner | None = None
        if planner_factory is None:  # the planner process starts now, before Textual and the scenario
            self.early = planner_factory = EarlyPlanner(self.scenario_path, self.checks)
        self.planner_factory: PlannerFactory = planner_factory
        self.scorer_factory: ScorerFactory = scorer_factory or real_scorer
        self.data_dir = default_data_dir() if data_dir is True else (data_dir or None)

    def get_default_screen(self) -> RepairScreen:
        return RepairScreen(self.scenario_path, method=self.method, seed=self.seed,
                            planner_factory=self.planner_factory, scorer_factory=self.scorer_factory,
                            data_dir=self.data_dir, lexicon=self.lexicon,
                            after_first_turn=warm_quantities if self.scorer_factory is real_scorer else None)

    @property
    def repair(self) -> RepairScreen:
        """The repair screen (under any modal screen on top)."""
        for screen in reversed(self.screen_stack):
            if isinstance(screen, RepairScreen):
                return screen
        raise LookupError("no repair screen")

    def action_help(self) -> None:
        if isinstance(self.screen, HelpScreen):
            return
        longer = {action: help_text for action, _, help_text in COMMANDS}
        longer["quit"] = "Quit (the session is written to disk as it goes)"
        longer["help"] = "This help"
        keys = []
        for binding in [*RepairScreen.BINDINGS, *self.BINDINGS]:
            if isinstance(binding, Binding) and binding.action != "app.help":
                keys.append((binding.key.split(",")[0], longer.get(binding.action, binding.description)))
        path = self.repair.session_log.path
        self.push_screen(HelpScreen(keys, session=str(path) if path else "not written (no data directory)"))

    async def action_quit(self) -> None:
        self.repair.close()  # the planner process and the feasibility check stop now
        if self.early is not None:
            self.early.close()
        self.checks.stop()
        self.exit(0)

    def get_system_commands(self, screen: Screen) -> Iterable[SystemCommand]:
        """Only this app's own commands, and only those that can run now."""
        yield SystemCommand("Help", "List every key and what the robot is doing", self.action_help)
        try:
            repair = self.repair
        except LookupError:
            repair = None
        for action, title, help_text in COMMANDS:
            if repair is not None and repair.check_action(action, ()) is True:
                yield SystemCommand(title, help_text, functools.partial(repair.run_action, action))
        yield SystemCommand("Quit", "Quit (the session is on disk already)", self.action_quit)

    def _fatal_error(self) -> None:
        """A bug must not print a traceback at the person: log it, say one line, exit."""
        log.error("internal error in the TUI", exc_info=True)
        where = self.data_dir or Path(tempfile.gettempdir()) / "parsec-tui"  # never litter the cwd
        crash = where / "crash.log"
        try:
            where.mkdir(parents=True, exist_ok=True)
            with crash.open("a", encoding="utf-8") as handle:
                handle.write(f"--- {time.ctime()} {self.scenario_path}\n{traceback.format_exc()}\n")
            detail = f"details in {crash}"
        except OSError:
            detail = "the details could not be written"
        try:
            path = self.repair.session_log.path
        except LookupError:
            path = None
        saved = f"the session so far is in {path}; " if path else ""
        self.bell()
        self._exit_renderables.append(f"parsec-tui stopped on an internal error: {saved}{detail}.")
        self._close_messages_no_wait()

"""Shared pieces for the TUI tests: the real WordNet scorer (loaded once), a fake planner,
scenario fixtures, and `drive` (a simulated user pressing keys in the running app).

Waiting is by condition, never by a time budget: `wait_until`'s limit only turns a hang
into a failure (CI machines are loaded)."""
from __future__ import annotations

from pathlib import Path

import pytest

from parsec_tui.tui.app import ParsecApp

from .fakes import FakePlanner

FIXTURES = Path(__file__).parent / "fixtures"
SIZE = (120, 40)  # the size of the flow tests; snapshots also at 80x24 and 200x50
SCENARIOS = ["handoff", "pouring", "cleaning"]
HANG = 300.0  # seconds: a hang detector, not a speed check
_SCORERS: dict[str, object] = {}


def cached_scorer(scenario):
    """The real FeedbackScorer, built once per domain per test session (WordNet ~3 s)."""
    from parsec_tui.tui.app import real_scorer

    key = scenario.domain.name
    if key not in _SCORERS:
        _SCORERS[key] = real_scorer(scenario)
    return _SCORERS[key]


def scenario_file(name: str) -> Path:
    return FIXTURES / f"{name}.yaml"


def make_app(name: str = "handoff", *, planner=None, data_dir=None, **kwargs) -> ParsecApp:
    factory = planner or (lambda scenario: FakePlanner(scenario))
    return ParsecApp(scenario_file(name), planner_factory=factory, scorer_factory=cached_scorer,
                     data_dir=data_dir, **kwargs)


def idle(screen) -> bool:
    """Nothing is running or queued in the screen's background steps."""
    return (screen.steps is None or not screen.steps.busy) and (screen.loader is None or not screen.loader.busy)


async def wait_until(pilot, condition, timeout: float = HANG) -> None:
    """Poll until ``condition()`` holds, letting the app process its messages."""
    import time

    end = time.monotonic() + timeout
    while not condition():
        if time.monotonic() > end:
            raise AssertionError("condition not met before the hang detector fired")
        await pilot.pause(0.02)


async def settle(app, pilot, until=None) -> None:
    """Wait until the background steps are idle, their messages handled, and ``until(app)`` holds."""
    screen = app.repair

    def done() -> bool:
        return idle(screen) and (until is None or until(app))

    await wait_until(pilot, done)
    await pilot.pause()
    await wait_until(pilot, done)


def asking_or_idle(app) -> bool:
    return app.repair.phase in ("asking", "explain", "done", "broken")


def ready(app) -> bool:
    """The trained skill is planned and explanations can be read."""
    s = app.repair
    return s.phase in ("explain", "done") and s.session is not None and s.scorer is not None and not s.planning


def say_value(question, value: float) -> str:
    unit = getattr(question, "unit", None)
    if unit == "m":
        return f"{value * 100:g} cm"
    if unit == "deg":
        return f"{value:g} degrees"
    if unit == "m/s":
        return f"{value * 100:g} cm/s"
    return f"{value:g}"


async def type_text(app, pilot, text: str) -> None:
    """Set the text box and press Enter (pilot.press per letter is slow with workers)."""
    box = app.repair.answer_bar.input
    box.focus()
    await pilot.pause()
    box.value = text
    await pilot.press("enter")


async def explain_until_asked(app, pilot, explanation: str) -> None:
    """Wait for the explanation prompt, explain, and wait for the first question."""
    await settle(app, pilot, until=ready)
    await type_text(app, pilot, explanation)
    await settle(app, pilot, until=lambda a: a.repair.phase == "asking")


async def answer_as(app, pilot, user) -> None:
    """Answer every question as ``user`` (a core SimulatedUser) would, by keys."""
    s = app.repair
    for _ in range(80):
        if s.phase != "asking":
            return
        question = s.question
        answer = user.respond(question)
        if question.kind == "value":
            await type_text(app, pilot, say_value(question, answer.value))
        else:
            await pilot.press({"yes": "y", "no": "n"}.get(answer.kind, "u"))
        await settle(app, pilot, until=lambda a: a.repair.phase in ("asking", "explain", "done", "broken"))


async def answer_into_a_held_plan(app, pilot, explanation: str) -> None:
    """Explain and answer as the intended-fix user until the re-plan starts, for a planner
    whose plans wait at a gate (``FakePlanner(gate=...)``): nothing waits for the plan."""
    from parsec_tui.core.simulated_user import SimulatedUser

    await settle(app, pilot, until=ready)
    s = app.repair
    user = SimulatedUser(s.scenario.domain, s.scenario.intended)
    await type_text(app, pilot, explanation)
    await settle(app, pilot, until=lambda a: a.repair.phase == "asking")
    while s.phase == "asking":
        question = s.question
        answer = user.respond(question)
        if question.kind == "value":
            await type_text(app, pilot, say_value(question, answer.value))
        else:
            await pilot.press({"yes": "y", "no": "n"}.get(answer.kind, "u"))
        await wait_until(pilot, lambda: s.question is not question and s.phase in ("asking", "planning")
                         and (s.phase == "asking" or s.planner.waiting.is_set()))


async def drive(app, pilot, explanation: str, user=None) -> None:
    """Explain, then answer each question as ``user`` would (default: wants the intended fix)."""
    from parsec_tui.core.simulated_user import SimulatedUser

    await settle(app, pilot, until=ready)
    s = app.repair
    user = user or SimulatedUser(s.scenario.domain, s.scenario.intended)
    await type_text(app, pilot, explanation)
    await settle(app, pilot, until=asking_or_idle)
    await answer_as(app, pilot, user)


@pytest.fixture
def data_dir(tmp_path) -> Path:
    return tmp_path / "data"

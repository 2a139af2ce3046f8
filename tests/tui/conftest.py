"""Shared pieces for the TUI tests: the real WordNet scorer (loaded once), a fake planner,
scenario fixtures, and `drive` (a simulated user pressing keys in the running app)."""
from __future__ import annotations

from pathlib import Path

import pytest

from parsec_tui.tui.app import ParsecApp

from .fakes import FakePlanner

FIXTURES = Path(__file__).parent / "fixtures"
SIZE = (120, 40)  # one terminal size for every TUI test and snapshot
SCENARIOS = ["handoff", "pouring", "cleaning"]
_SCORERS: dict[str, object] = {}


def cached_scorer(scenario):
    """The real FeedbackScorer, built once per domain per test session (WordNet ~3 s)."""
    from parsec_tui.tui.backend import real_scorer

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


async def settle(app, pilot, until=None, rounds: int = 60) -> None:
    """Wait for workers and messages; optionally until ``until(app)`` holds."""
    for _ in range(rounds):
        await app.workers.wait_for_complete()
        await pilot.pause()
        if until is None or until(app):
            return
    raise AssertionError(f"app did not settle: phase={app.phase!r}")


async def wait_until(pilot, condition, timeout: float = 300.0) -> None:
    """Poll without waiting for workers (for a worker that is meant to keep running).

    ``timeout`` only turns a hang into a failure; it is no speed check (CI machines are busy)."""
    import time

    end = time.monotonic() + timeout
    while not condition():
        if time.monotonic() > end:
            raise AssertionError("condition not met in time")
        await pilot.pause(0.05)


def asking_or_idle(app) -> bool:
    return app.phase in ("asking", "explain", "done", "broken")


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
    box = app.answer_bar.input
    box.focus()
    await pilot.pause()
    box.value = text
    await pilot.press("enter")


async def explain_until_asked(app, pilot, explanation: str) -> None:
    """Wait for the explanation prompt, explain, and wait for the first question."""
    await settle(app, pilot, until=lambda a: a.phase == "explain")
    await type_text(app, pilot, explanation)
    await settle(app, pilot, until=lambda a: a.phase == "asking")


async def drive(app, pilot, explanation: str, user=None, max_turns: int = 80) -> None:
    """Explain, then answer each question as ``user`` (a core SimulatedUser) would, by keys."""
    from parsec_tui.core.simulated_user import SimulatedUser

    await settle(app, pilot, until=lambda a: a.phase == "explain" and a.planner is not None)
    user = user or SimulatedUser(app.scenario.domain, app.scenario.intended)
    await type_text(app, pilot, explanation)
    await settle(app, pilot, until=asking_or_idle)
    for _ in range(max_turns):
        if app.phase != "asking":
            break
        question = app.question
        answer = user.respond(question)
        if question.kind == "value":
            await type_text(app, pilot, say_value(question, answer.value))
        else:
            await pilot.press({"yes": "y", "no": "n"}.get(answer.kind, "u"))
        await settle(app, pilot, until=lambda a: a.phase in ("asking", "explain", "done", "broken"))


@pytest.fixture
def data_dir(tmp_path) -> Path:
    return tmp_path / "data"

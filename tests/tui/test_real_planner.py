"""The whole TUI flow on the project's scenarios with the real Drake planner and WordNet."""
from __future__ import annotations

from pathlib import Path

import pytest

from parsec_tui.tui.app import ParsecApp

from .conftest import SCENARIOS, SIZE, cached_scorer, drive

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.slow
@pytest.mark.parametrize("name", SCENARIOS)
async def test_each_scenario_is_repaired_with_the_real_planner(name):
    app = ParsecApp(ROOT / "scenarios" / f"{name}.yaml", scorer_factory=cached_scorer, data_dir=None)
    async with app.run_test(size=SIZE) as pilot:
        await drive(app, pilot, app_explanation(name))
        s = app.repair
        turns = [f"{t.who}: {t.text}" for t in s.conversation.turns]
        assert s.phase == "done", "\n".join(turns)
        assert s.plan_pane.state == "success"
        assert [a.constraint.key for a in s.active] == [c.key for c in s.scenario.intended]
        assert not [t for t in s.conversation.turns if t.who == "error"], "\n".join(turns)
        assert s.plan_pane.now is not None and s.plan_pane.now.series is not None  # the plot has the plan in force


def app_explanation(name: str) -> str:
    from parsec_tui.scenario import load_scenario

    return load_scenario(ROOT / "scenarios" / f"{name}.yaml").example_explanation

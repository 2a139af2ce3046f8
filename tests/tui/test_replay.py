"""A session saved in the TUI replays with ``run --script`` to the TUI's own outcome, the
infeasible-constraint case included: both drive the one RepairSession, with the one policy
(constraints the last dialogue added are taken back, the last plan that worked is kept)."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from parsec_tui.core.simulated_user import SimulatedUser
from parsec_tui.session.repair import RepairSession, drive as drive_session
from parsec_tui.session.script import ScriptResponder, load_script
from parsec_tui.tui.app import ParsecApp

from .conftest import SIZE, cached_scorer, drive, make_app, ready, settle

ROOT = Path(__file__).resolve().parents[2]


def wanting(scenario, key: str, **values) -> SimulatedUser:
    c = scenario.domain.constraint(key)
    for lifted, v in values.items():
        c = c.with_value(lifted, v)
    return SimulatedUser(scenario.domain, [c])


def essentials(record: dict) -> dict:
    return {
        "repaired": record["repaired"],
        "constraints": [(c["constraint"], c["mode"], c["values"]) for c in record["constraints"]],
        "iterations": [(i["explanation"], i["constraint"], i.get("dropped", False), i["yes_no_questions"],
                        i["followups"]) for i in record["iterations"]],
    }


async def save(app, pilot) -> Path:
    await pilot.press("ctrl+s")
    await pilot.pause()
    saved = [r for r in app.repair.session_log.records if r["event"] == "saved"]
    return Path(saved[-1]["script"])


async def test_a_tui_session_replays_to_the_same_outcome_with_the_session_driver(data_dir):
    """Fake planner (no plan beyond 2 m): an infeasible 3 m taken back, then the real fix."""
    app = make_app("cleaning", data_dir=data_dir)
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot, until=ready)
        s = app.repair
        scenario = s.scenario
        await drive(app, pilot, "you came too close to me",
                    user=wanting(scenario, "min_distance(arm, alex, distance)", distance=3.0))
        assert s.active == [] and any(r["event"] == "dropped" for r in s.session_log.records)
        await drive(app, pilot, "you came too close to me")
        assert s.phase == "done"
        script_path = await save(app, pilot)
        live = s.session.finish()
    script = load_script(script_path)
    from .fakes import FakePlanner

    replayed = drive_session(RepairSession(FakePlanner(scenario), scenario, method=script.method,
                                           feasibility=script.feasibility), ScriptResponder(script)).record
    assert essentials(replayed) == essentials(live)
    assert [i.get("dropped", False) for i in replayed["iterations"]] == [True, False]


@pytest.mark.slow
async def test_run_script_of_a_tui_session_reproduces_it_with_the_real_planner(data_dir, capsys):
    """The real Drake planner: keeping the cup upright cannot be planned while pouring (taken
    back, said once), then the fix; ``parsec-tui run --script`` of the saved file agrees."""
    path = ROOT / "scenarios" / "pouring.yaml"
    app = ParsecApp(path, scorer_factory=cached_scorer, data_dir=data_dir)
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot, until=ready)
        s = app.repair
        await drive(app, pilot, "keep the cup upright", user=wanting(s.scenario, "upright(cup, angle)", angle=10.0))
        said = [t.text for t in s.conversation.turns if "took it back" in t.text]
        assert s.active == [] and len(said) == 1 and "the last plan that worked is kept" in said[0]
        await drive(app, pilot, "pour it into the bowl")
        assert s.phase == "done", [t.text for t in s.conversation.turns]
        script_path = await save(app, pilot)
        live = s.session.finish()

    from parsec_tui.cli import main

    capsys.readouterr()
    code = main(["run", str(path), "--script", str(script_path), "--json"])
    replayed = json.loads(capsys.readouterr().out)
    assert code == 0
    assert essentials(replayed) == essentials(live)
    assert [i.get("dropped", False) for i in replayed["iterations"]] == [True, False]

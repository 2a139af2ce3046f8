"""The TUI's seam to the session is typed: the real objects and the test fakes implement the
same Protocols (tui/ports.py), down to their signatures, and no module of the TUI that
talks to the session says ``Any``."""
from __future__ import annotations

import ast
import inspect
from pathlib import Path

import pytest

from parsec_tui.scenario import load_scenario
from parsec_tui.session.repair import RepairSession
from parsec_tui.tui import ports
from parsec_tui.tui.planners import LocalPlanner, PlanRecord, UnavailablePlanner

from .conftest import scenario_file
from .fakes import FakePlanner

TUI = Path(ports.__file__).parent


def protocol_methods(protocol) -> list[str]:
    return sorted(name for name, value in vars(protocol).items()
                  if not name.startswith("_") and callable(value) and not isinstance(value, property))


def shape(function) -> list[tuple[str, object, object]]:
    """Parameter names, kinds and defaults (annotations are strings under TYPE_CHECKING)."""
    return [(p.name, p.kind, p.default) for p in inspect.signature(function).parameters.values()]


def assert_implements(cls, protocol) -> None:
    for name in protocol_methods(protocol):
        assert hasattr(cls, name), f"{cls.__name__} lacks {protocol.__name__}.{name}"
        assert shape(getattr(cls, name)) == shape(getattr(protocol, name)), \
            f"{cls.__name__}.{name}{inspect.signature(getattr(cls, name))} is not " \
            f"{protocol.__name__}.{name}{inspect.signature(getattr(protocol, name))}"


PLANNERS = [FakePlanner, LocalPlanner, UnavailablePlanner]


@pytest.mark.parametrize("cls", PLANNERS, ids=lambda c: c.__name__)
def test_every_planner_the_tui_uses_implements_the_planner_protocol(cls):
    assert_implements(cls, ports.Planner)


def test_the_fake_planner_is_a_planner_and_its_plans_are_plans():
    scenario = load_scenario(scenario_file("handoff"))
    planner = FakePlanner(scenario)
    assert isinstance(planner, ports.Planner)
    assert isinstance(UnavailablePlanner("no pydrake"), ports.Planner)
    plan = planner.plan([])
    assert isinstance(plan, ports.Plan) and isinstance(plan, PlanRecord)
    assert isinstance(PlanRecord.failed([], "no"), ports.Plan)


def test_the_repair_session_is_the_session_the_tui_drives():
    assert_implements(RepairSession, ports.Session)
    scenario = load_scenario(scenario_file("handoff"))
    session = RepairSession(FakePlanner(scenario), scenario)
    assert isinstance(session, ports.Session)


def test_a_planning_result_has_what_the_tui_reads_of_a_plan():
    """planning.PlanResult (Drake's side) and PlanRecord (the copy without Drake) hold the same fields."""
    from dataclasses import fields

    from parsec_tui.planning.planner import PlanResult

    members = {name for name, value in vars(ports.Plan).items() if isinstance(value, property)}
    assert members <= {f.name for f in fields(PlanResult)}
    assert {f.name for f in fields(PlanResult)} == {f.name for f in fields(PlanRecord)}


def any_names(path: Path) -> list[int]:
    """Lines where ``Any`` is used as a name (typing.Any), read from the source."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    return [node.lineno for node in ast.walk(tree)
            if isinstance(node, ast.Name) and node.id == "Any"
            or isinstance(node, ast.alias) and node.name == "Any"]


def test_no_any_on_the_seam_to_the_session():
    # push_to_talk talks to the speech engines (not the session), through their own types
    modules = [p for p in TUI.rglob("*.py") if p.name != "push_to_talk.py"]
    assert len(modules) >= 10
    found = {str(p.relative_to(TUI)): any_names(p) for p in modules}
    assert {name: lines for name, lines in found.items() if lines} == {}

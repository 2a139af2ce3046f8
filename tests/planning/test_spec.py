"""Scenario planning sections are validated with field names and line numbers."""

from __future__ import annotations

from pathlib import Path

import pytest

from parsec_tui.planning import PlanningProblem, load_planning_spec
from parsec_tui.scenario import load_scenario
from parsec_tui.yamlio import FileError

SOURCE = Path(__file__).resolve().parents[2] / "scenarios" / "handoff.yaml"


def edited(tmp_path, old, new):
    text = SOURCE.read_text().replace("domain: domains/kitchen.yaml", f"domain: {SOURCE.parent}/domains/kitchen.yaml")
    assert old in text
    path = tmp_path / "edited.yaml"
    path.write_text(text.replace(old, new, 1))
    line = next((i for i, l in enumerate(text.replace(old, new, 1).splitlines(), 1) if new.strip() and new.strip().split("\n")[0] in l), None)
    return load_scenario(path), line


@pytest.mark.parametrize("old,new,field,words", [
    ("  timeout_s: 5.0", "  timeout_secs: 5.0", "skill.timeout_secs", "unknown field"),
    ("    cup: [0.97, 0.0, 0.95]\n    tolerance", "    cup: [0.97, 0.0]\n    tolerance", "skill.goal.cup", "3 numbers"),
    ("    - {metric: max_cup_tilt_deg, at_most: 25}", "    - {metric: spill_volume, at_most: 25}",
     "intent.require[0].metric", "unknown metric"),
    ("  action_segment: [0.8, 1.0]", "  action_segment: [0.9, 0.2]", "skill.action_segment", "start < end"),
    ("    sponge: {model: sponge.sdf, position: [0.55, -0.3, 0.75], radius: 0.06, height: 0.03}\n", "",
     "scene.objects", "'sponge' has no place in the scene"),
    # a model file that does not exist is named before Drake fails on it with a RuntimeError
    ("table:  {model: table.sdf,", "table:  {model: tabel.sdf,", "scene.objects.table.model",
     "no model file 'tabel.sdf': a path is read from the scenario file's folder"),
    ("  robot: sawyer.urdf", "  robot: package://parsec_models/sawyer2.urdf", "scene.robot",
     "no model file 'sawyer2.urdf'"),
    # Values that no robot scene means: refused where they are written (reliability review)
    ("    - {metric: max_cup_tilt_deg, at_most: 25}", "    - {metric: max_cup_tilt_deg, at_most: .inf}",
     "intent.require[0].at_most", "finite number"),
    ("  control_points: 10 ", "  control_points: 10.5 ", "skill.control_points", "whole number"),
    ("alex:  {model: seated_person.sdf,   position: [1.62, 0.0, 0.0]",
     "alex:  {model: seated_person.sdf,   position: [1.0e+300, 0.0, 0.0]", "scene.humans.alex.position[0]",
     "outside the allowed range"),
    ("  seed_deg: [0, -40, 0, 80, 0, 50, 0]", "  seed_deg: [1.0e+308, -40, 0, 80, 0, 50, 0]", "skill.seed_deg[0]",
     "outside the allowed range"),
])
def test_bad_fields_are_named_with_their_line(tmp_path, old, new, field, words):
    scenario, _ = edited(tmp_path, old, new)
    with pytest.raises(FileError) as err:
        load_planning_spec(scenario.doc, scenario.domain)
    message = str(err.value)
    assert f"field '{field}'" in message and words in message and ", line " in message


def test_a_model_path_is_looked_for_beside_the_scenario_file_first(tmp_path):
    # a docs-only author's own candle could only be named by an absolute file:// URL, so
    # the scenario broke when its folder moved; a path now works as `domain:` does
    models = Path(__file__).resolve().parents[2] / "models"
    (tmp_path / "things").mkdir()
    (tmp_path / "things" / "my_table.sdf").write_text((models / "table.sdf").read_text())
    scenario, _ = edited(tmp_path, "table:  {model: table.sdf,", "table:  {model: things/my_table.sdf,")
    spec = load_planning_spec(scenario.doc, scenario.domain)
    assert spec.scene.objects["table"].model == (tmp_path / "things" / "my_table.sdf").resolve().as_uri()
    # a shipped model's name still means the shipped model when nothing is beside the file
    assert spec.scene.objects["plate"].model == "package://parsec_models/plate.sdf"


def test_objects_placed_inside_each_other_are_refused_at_their_line(tmp_path):
    scenario, line = edited(tmp_path, "bowl:   {model: bowl.sdf,   position: [0.75, -0.45, 0.75]",
                            "bowl:   {model: bowl.sdf,   position: [0.75, -0.45, 0.72]")
    with pytest.raises(FileError) as err:
        PlanningProblem.from_scenario(scenario)
    assert f"line {line}" in str(err.value) and "field 'scene.objects.bowl.position'" in str(err.value)
    assert "'bowl' and 'table' overlap" in str(err.value)


def test_every_overlapping_pair_is_said_at_once(tmp_path):
    """A crowded scene is mended in one edit: the error names each pair, not the first alone."""
    scenario, line = edited(tmp_path, "bowl:   {model: bowl.sdf,   position: [0.75, -0.45, 0.75]",
                            "bowl:   {model: bowl.sdf,   position: [0.75, -0.45, 0.72]")
    path = Path(scenario.doc.path)
    path.write_text(path.read_text().replace("position: [1.08, -0.5, 0.75]", "position: [1.08, -0.5, 0.70]"))
    with pytest.raises(FileError) as err:
        PlanningProblem.from_scenario(load_scenario(path))
    message = str(err.value)
    assert "'bowl' and 'table' overlap" in message and "'book' and 'table' overlap" in message


def test_unreachable_waypoint_is_reported_at_its_line(tmp_path):
    scenario, line = edited(tmp_path, "      - {s: 0.35, cup: [0.72, 0.25, 1.02], tilt_deg: 45}",
                            "      - {s: 0.35, cup: [2.5, 0.25, 1.02], tilt_deg: 45}")
    with pytest.raises(FileError) as err:
        PlanningProblem.from_scenario(scenario)
    assert f"line {line}" in str(err.value) and "cannot put the cup" in str(err.value)


def test_the_three_scenarios_load():
    for name in ("handoff", "pouring", "cleaning"):
        scenario = load_scenario(name)
        spec = load_planning_spec(scenario.doc, scenario.domain)
        assert spec.scene.held == "cup" and spec.intent.checks


def test_a_model_file_drake_cannot_parse_is_a_file_error(tmp_path):
    # was a pydrake RuntimeError traceback from Parser.AddModels
    bad = tmp_path / "broken.sdf"
    bad.write_text("<sdf version='1.7'><model name='x'><link name='a'>")
    scenario, _ = edited(tmp_path, "table:  {model: table.sdf,", f"table:  {{model: 'file://{bad}',")
    with pytest.raises(FileError) as err:
        PlanningProblem.from_scenario(scenario)
    assert str(err.value).startswith(f"file://{bad}: Drake could not load this model")

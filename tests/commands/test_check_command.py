"""parsec-tui check: ready, not ready (said why) and unusable scenario files, by exit code."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from parsec_tui.cli import main

SCENARIOS = Path(__file__).resolve().parents[2] / "scenarios"


def _copy(tmp_path, name, old, new) -> Path:
    text = (SCENARIOS / f"{name}.yaml").read_text()
    text = text.replace("domain: domains/", f"domain: {SCENARIOS}/domains/")
    assert old in text
    path = tmp_path / f"{name}_edited.yaml"
    path.write_text(text.replace(old, new))
    return path


def test_a_ready_scenario_exits_0_with_its_failed_intent_and_fix(capsys):
    rc = main(["check", "soup_low", "--no-fixes", "--json"])
    record = json.loads(capsys.readouterr().out)
    assert rc == 0 and record["ready"] is True and record["problems"] == []
    assert record["baseline"]["intent_ok"] is False
    assert record["intended"]["plan"]["success"] is True
    assert record["intended"]["constraints"] == ["max_distance(bowl, table, distance)"]


def test_an_intent_the_baseline_already_meets_is_not_ready(tmp_path, capsys):
    path = _copy(tmp_path, "soup_low", '{holds: "max_distance(bowl, table)", at_most: 20 cm}',
                 '{holds: "max_distance(bowl, table)", at_most: 200 cm}')
    rc = main(["check", str(path), "--no-fixes"])
    out = capsys.readouterr().out
    assert rc == 1
    assert "NOT READY" in out and "already does what the intent asks" in out


@pytest.mark.parametrize("old,new,field", [
    ('{holds: "below(cup, shelf)"}', '{holds: "below(cup, attic)"}', "intent.require"),
    ('{never: "above(cup, shelf)"}', '{never: "above(cup, shelf)", at_most: 3 cm}', "intent.require"),
])
def test_a_bad_intent_is_one_line_naming_the_field_exit_2(tmp_path, capsys, old, new, field):
    path = _copy(tmp_path, "under_shelf", old, new)
    rc = main(["check", str(path), "--no-fixes"])
    err = capsys.readouterr().err
    assert rc == 2 and "Traceback" not in err
    assert str(path) in err and field in err


def test_a_similar_word_wordnet_lacks_is_named_before_anything_is_planned(tmp_path, capsys):
    # a docs-only author's misspelt sense ("flamez.n.07") passed check, and failed only
    # once a dialogue first needed WordNet for that value
    domain = (SCENARIOS / "domains/kitchen.yaml").read_text()
    assert "similar: [cup.n.01," in domain
    (tmp_path / "kitchen.yaml").write_text(domain.replace("similar: [cup.n.01,", "similar: [cupz.n.07,", 1))
    text = (SCENARIOS / "handoff.yaml").read_text()
    assert "domain: domains/kitchen.yaml" in text
    path = tmp_path / "handoff.yaml"
    path.write_text(text.replace("domain: domains/kitchen.yaml", "domain: kitchen.yaml"))
    rc = main(["check", str(path), "--no-fixes"])
    out, err = capsys.readouterr()
    assert rc == 2 and "Traceback" not in err
    assert "'cupz.n.07' is not a WordNet 3.0 synset" in err and "types.objects.values.cup.similar" in err
    assert "trained skill" not in out  # nothing was planned


def test_a_skill_the_solver_cannot_do_alone_is_not_ready_naming_skill_goal(tmp_path, capsys):
    """check says what `run` and the TUI refuse before any dialogue: a trained skill whose goal
    is out of reach is not ready (skill.goal, its line), not a skill that 'fails its intent,
    as it should' with only its intended fix blamed."""
    path = _copy(tmp_path, "handoff", "    cup: [0.97, 0.0, 0.95]\n", "    cup: [3.0, 3.0, 3.0]\n")
    line = next(i for i, l in enumerate(path.read_text().splitlines(), 1) if l.strip().startswith("goal:"))
    rc = main(["check", str(path), "--no-fixes"])
    out = capsys.readouterr().out
    assert rc == 1
    assert f"NOT READY: line {line}, field 'skill.goal' (or skill.start, line {line - 1}): the trained skill cannot reach its goal" in out
    assert "as it should" not in out and "intended fix" not in out


def test_a_start_inside_the_table_is_named_as_the_likely_cause(tmp_path, capsys):
    """Every motion begins at skill.start: when the skill's own clearance is broken at 0.0 s,
    check names skill.start (its line) beside skill.goal."""
    path = _copy(tmp_path, "handoff", "start: {cup: [0.6, 0.35, 0.82]}", "start: {cup: [0.6, 0.35, 0.78]}")
    line = next(i for i, l in enumerate(path.read_text().splitlines(), 1) if l.strip().startswith("start:"))
    rc = main(["check", str(path), "--no-fixes"])
    out = capsys.readouterr().out
    assert rc == 1
    assert "at 0.0 s the cup went" in out and "into the table" in out
    assert f"NOT READY: line {line}, field 'skill.start'" in out


def test_two_intended_fixes_are_each_needed(capsys):
    rc = main(["check", "tea_and_face", "--no-fixes", "--json"])
    record = json.loads(capsys.readouterr().out)
    assert rc == 0 and record["ready"] is True
    assert record["intended"]["each_needed"] == {"upright(cup, angle)": True,
                                                 "min_distance(arm, alex_head, distance)": True}


def test_an_intended_fix_the_others_make_needless_is_not_ready(tmp_path, capsys):
    """Upright alone keeps the arm 27 cm from Alex's head: an intent asking 20 cm needs no
    distance fix, so the scenario's second fault is not one (the session would stop after
    the first round, and eval could never find both)."""
    path = _copy(tmp_path, "tea_and_face", '{holds: "min_distance(arm, alex_head)", at_least: 28 cm}',
                 '{holds: "min_distance(arm, alex_head)", at_least: 20 cm}')
    rc = main(["check", str(path), "--no-fixes"])
    out = capsys.readouterr().out
    assert rc == 1
    assert "NOT READY: the intended fix to keep the robot arm at least 30 cm from Alex's head is not needed" in out


def test_check_shows_the_held_things_speed_and_what_the_arm_passes_nearest(capsys):
    """A second fault nobody meant is visible: the held thing's top speed (a rush no metric
    shows) and the arm's nearest things, with what the intended fix changed."""
    rc = main(["check", "soup_low", "--no-fixes", "--json"])
    record = json.loads(capsys.readouterr().out)
    assert rc == 0
    measured = record["also_measured"]
    assert "max_speed(bowl, speed)" in measured and measured["max_speed(bowl, speed)"] > 0.3
    parts = {"alex_head", "alex_hands"}  # listed after Alex's own (the next test)
    people = {"alex", "sam", "child"}  # every other person follows, however far (a later test)
    distances = [k for k in measured if k.startswith("min_distance(arm, ") and k.split(", ")[1] not in parts | people]
    assert 1 <= len(distances) <= 4
    assert [measured[k] for k in distances] == sorted(measured[k] for k in distances)
    main(["check", "soup_low", "--no-fixes"])
    out = capsys.readouterr().out
    assert "also measured (no check judges these): top speed of the bowl" in out
    assert "the robot arm passes" in out


def test_check_says_how_long_the_plan_takes_beside_duration_min(capsys):
    """duration.min slows a motion only once it is more than the duration the optimiser
    chose: check prints the plan's duration, the trained one and the fix's, so an author can
    see which (a docs-only author scaled speeds by 1/min from a min the plan was above)."""
    rc = main(["check", "cleaning", "--no-fixes", "--json"])
    record = json.loads(capsys.readouterr().out)
    assert rc == 0 and record["duration_s"] >= 1.0 - 1e-6
    main(["check", "cleaning", "--no-fixes"])
    out = capsys.readouterr().out
    assert f"  the motion takes {record['duration_s']:.1f} s (skill.duration min 1, max 8)" in out
    assert "also changed: " in out and "the motion takes 1.0 s -> " in out  # the intended fix's


def test_a_person_the_arm_passes_near_is_followed_by_their_parts(capsys):
    """'closest to Alex 18 cm' does not say whether it is the hands a handover reaches or the
    head: each part's distance follows the person's, and none is nearer than the whole."""
    rc = main(["check", "handoff", "--no-fixes", "--json"])
    measured = json.loads(capsys.readouterr().out)["also_measured"]
    keys = list(measured)
    assert rc == 0
    at = keys.index("min_distance(arm, alex, distance)")
    following = keys[at + 1:at + 3]
    assert sorted(following) == ["min_distance(arm, alex_hands, distance)", "min_distance(arm, alex_head, distance)"]
    assert min(measured[k] for k in following) >= measured[keys[at]] - 1e-9
    assert measured["min_distance(arm, alex_head, distance)"] > measured["min_distance(arm, alex_hands, distance)"]


def test_a_thing_the_trained_arm_passes_through_is_a_warning_not_a_refusal(tmp_path, capsys):
    """A vase standing where the forearm sweeps is knocked over by the trained motion: check
    says so (WARNING, the thing named), and the scenario stays ready (it may be meant)."""
    path = _copy(tmp_path, "under_shelf", "vase:   {model: vase.sdf,   position: [0.5, 0.62, 0.75]",
                 "vase:   {model: vase.sdf,   position: [0.5, 0.5, 0.75]")
    rc = main(["check", str(path), "--no-fixes"])
    out = capsys.readouterr().out
    assert rc == 0
    assert "WARNING: the robot arm goes" in out and "into the vase" in out


def test_a_thing_parked_on_the_floor_where_a_person_stands_is_a_warning(tmp_path, capsys):
    """Things the story does not use are parked on the floor; one parked under Sam's feet
    passed check unseen (only things were compared with things). Things on a table are not
    compared: a seated person's hands reach over its edge in most shipped scenes."""
    path = _copy(tmp_path, "bottle_to_sam", "book:   {model: book.sdf,   position: [1.15, 0.05, 0.75], yaw_deg: 20",
                 "book:   {model: book.sdf,   position: [0.25, -0.95, 0.0], yaw_deg: 20")
    rc = main(["check", str(path), "--no-fixes"])
    out = capsys.readouterr().out
    assert rc == 0
    assert "WARNING: Sam and the book overlap by " in out
    assert "cm (line 27): park a thing on the floor away from people" in out
    main(["check", "under_shelf", "--no-fixes"])  # Alex's knees under the table, hands over it
    assert "overlap by" not in capsys.readouterr().out


def test_an_intended_fix_the_solver_cannot_find_says_to_try_more_points_first(monkeypatch, capsys):
    """Two docs-only authors' intended distances got "I could not find a motion" at 10 points
    and planned at 16 or 24 (dev7 salad_wine with the bottle at x 0.88): check says so."""
    from dataclasses import replace

    from parsec_tui.planning.planner import PlanningProblem

    plan = PlanningProblem.plan

    def solver_fails_with_a_constraint(self, active=(), **kw):
        result = plan(self, active, **kw)
        if not active:
            return result
        return replace(result, success=False, solver_success=False,
                       fault="I could not find a motion that can keep the bowl within 15 cm of the table.")

    monkeypatch.setattr(PlanningProblem, "plan", solver_fails_with_a_constraint)
    rc = main(["check", "soup_low", "--no-fixes"])
    out = capsys.readouterr().out
    assert rc == 1
    assert ("within 15 cm of the table. Try more points checked along the motion first "
            "(skill.constraint_samples, now 10: 16, then 24), then more room.") in out


def test_a_thing_the_intent_names_is_no_warning_when_the_arm_touches_it(capsys):
    """over_laptop's arm dips into the laptop its cup must keep away from: that is the fault
    the scenario is about, not a thing knocked over by accident."""
    rc = main(["check", "over_laptop", "--no-fixes", "--json"])
    record = json.loads(capsys.readouterr().out)
    assert rc == 0 and record["also_measured"]["min_distance(arm, laptop, distance)"] < 0
    assert not [w for w in record["warnings"] if "laptop" in w]


def test_what_an_intent_check_measures_is_not_measured_again_aside(tmp_path, capsys):
    """With the held bowl's top speed an intent check, its line says it; the 'also measured'
    line keeps to what no check judges (it printed the speed twice)."""
    path = _copy(tmp_path, "soup_low", '{holds: "max_distance(bowl, table)", at_most: 20 cm}',
                 '{holds: "max_distance(bowl, table)", at_most: 20 cm}\n    - {holds: "max_speed(bowl)", at_most: 900 cm/s}')
    main(["check", str(path), "--no-fixes", "--json"])
    record = json.loads(capsys.readouterr().out)
    assert "max_speed(bowl, speed)" not in record["also_measured"]
    assert any(k.startswith("min_distance(arm, ") for k in record["also_measured"])


def test_check_validates_the_explanations_file_eval_would_read(tmp_path, capsys):
    """An author can check the explanations file's format without running eval (which shows
    the questioner's results before the sentences are final): counts by mark, or the line."""
    rc = main(["check", "soup_low", "--no-fixes", "--json"])
    shipped = json.loads(capsys.readouterr().out)["explanations"]
    assert rc == 0 and shipped["count"] == shipped["high"] + shipped["low"] > 0
    bad = tmp_path / "said.txt"
    bad.write_text("high| keep the bowl low\n\nmedium| it splashed\n")
    rc = main(["check", "soup_low", "--no-fixes", "--explanations", str(bad), "--json"])
    record = json.loads(capsys.readouterr().out)
    assert rc == 1 and record["ready"] is False
    assert any("said.txt, line 3" in p and "unknown quality label 'medium'" in p for p in record["problems"])
    bad.write_text("high| keep the bowl low\nit splashed\n")
    rc = main(["check", "soup_low", "--no-fixes", "--explanations", str(bad)])
    out = capsys.readouterr().out
    assert rc == 0 and "2 (1 high, 0 low, 1 unlabelled)" in out and "WARNING: 1 explanation(s)" in out


def test_a_model_in_the_authors_own_models_folder_is_named_with_the_path_to_write(tmp_path, capsys):
    """`model: stand.sdf` with the file in a models/ folder beside the scenario is not found (a
    path is read from the scenario's folder): the error says where it looked and what to write,
    and nothing says "valid" before it (that line came first, the error glued after it)."""
    (tmp_path / "models").mkdir()
    (tmp_path / "models" / "stand.sdf").write_text((SCENARIOS.parent / "models" / "shelf.sdf").read_text())
    path = _copy(tmp_path, "under_shelf", "model: shelf.sdf", "model: stand.sdf")
    rc = main(["check", str(path), "--no-fixes"])
    out, err = capsys.readouterr()
    assert rc == 2 and "valid" not in out
    assert f"({tmp_path.resolve() / 'stand.sdf'} is not there)" in err
    assert f"There is {tmp_path.resolve() / 'models' / 'stand.sdf'}: write 'model: models/stand.sdf'." in err


def test_a_gap_that_rounds_to_nothing_is_said_as_touching():
    """'the robot arm goes 0 cm into it' read oddly to a docs-only author: it touches."""
    from parsec_tui.commands.check import _aside_words
    from parsec_tui.planning.planner import PlanningProblem
    from parsec_tui.scenario import load_scenario

    scenario = load_scenario("handoff")
    problem = PlanningProblem.from_scenario(scenario)
    c = scenario.domain.constraint("min_distance(arm, table, distance)")
    assert _aside_words(problem, c, -0.002) == "the robot arm touches the table"
    assert _aside_words(problem, c, 0.003) == "the robot arm touches the table"
    assert _aside_words(problem, c, -0.05) == "the robot arm goes 5 cm into the table"
    assert _aside_words(problem, c, 0.12, was=-0.05) == "the robot arm goes 5 cm into the table -> passes 12 cm from it"
    assert _aside_words(problem, c, -0.002, was=-0.05) == "the robot arm goes 5 cm into the table -> touches it"
    assert _aside_words(problem, c, 0.01, was=0.14) == "the robot arm passes 14 cm from the table -> 1 cm"


def test_a_waypoint_that_pulls_the_arm_into_a_keep_clear_thing_is_named(monkeypatch, tmp_path, capsys):
    """dev8's varnish_bench: a waypoint 4 cm too near the laptop (in keep_clear) left the solver
    no motion for the trained skill, and check blamed only skill.goal, after measuring that last
    try as "trained skill". Here a waypoint low over the bowl (kept clear) takes the arm to it,
    and the solver is made to fail: the approach is named, with the waypoint nearest it."""
    from dataclasses import replace

    from parsec_tui.planning.planner import PlanningProblem

    path = _copy(tmp_path, "bottle_to_sam", "{s: 0.5, cup: [0.7, -0.3, 1.05]}", "{s: 0.5, cup: [0.7, -0.3, 0.80]}")
    path.write_text(path.read_text().replace("keep_clear: {objects: [table]", "keep_clear: {objects: [table, bowl]"))
    plan = PlanningProblem.plan

    def the_trained_skill_fails(self, active=(), **kw):
        result = plan(self, active, **kw)
        return result if active else replace(result, success=False, solver_success=False, fault="no motion")

    monkeypatch.setattr(PlanningProblem, "plan", the_trained_skill_fails)
    rc = main(["check", str(path), "--no-fixes"])
    out = capsys.readouterr().out
    line = next(i for i, l in enumerate(path.read_text().splitlines(), 1) if "{s: 0.5," in l)
    assert rc == 1
    assert "trained skill, the solver's last try (no motion it can do, see NOT READY):" in out
    assert f"NOT READY: line {line}, field 'skill.demonstration.waypoints[0]': the solver's last try takes " in out
    assert "of the bowl at " in out and "the waypoint at s 0.5" in out and "move it away from the bowl" in out
    assert out.index("move it away from the bowl") < out.index("cannot reach its goal")


def _with_grandma(tmp_path, head_words: str, similar: str = "[head.n.01]") -> Path:
    (tmp_path / "grandma.yaml").write_text(f"""name: grandma-home
extends: kitchen_shelf.yaml
add_values:
  humans:
    grandma: {{label: Grandma, exact: [grandma, granny], similar: [grandma.n.01]}}
    grandma_head: {{label: Grandma's head, part_of: grandma, exact: {head_words}, similar: {similar}}}
  objects:
    stand: {{label: the plant stand, exact: [stand, can, riser], similar: [pedestal.n.01, stool]}}
""")
    path = _copy(tmp_path, "under_shelf", "    child: {model: child.sdf,           position: [0.6, 1.4, 0.0], yaw_deg: -90}\n",
                 "    child: {model: child.sdf,           position: [0.6, 1.4, 0.0], yaw_deg: -90}\n"
                 "    grandma: {model: seated_person.sdf, position: [-0.9, 1.0, 0.0], yaw_deg: 0}\n")
    text = path.read_text().replace(f"domain: {SCENARIOS}/domains/kitchen_shelf.yaml", "domain: grandma.yaml")
    text = text.replace("    alex_hands: {person: alex, prefix: hand}\n",
                        "    alex_hands: {person: alex, prefix: hand}\n    grandma_head: {person: grandma, prefix: head}\n")
    shelf = (SCENARIOS.parent / "models" / "shelf.sdf").read_text()
    (tmp_path / "stand.sdf").write_text(shelf.replace('<model name="shelf">', '<model name="stand">'))
    text = text.replace("    sponge: {model: sponge.sdf,", "    stand: {model: stand.sdf, position: [-1.2, -1.0, 0.0], radius: 0.1, height: 0.03}\n"
                        "    sponge: {model: sponge.sdf,")
    path.write_text(text)
    return path


def test_the_words_and_senses_of_the_values_an_authors_domain_adds_are_listed(tmp_path, capsys):
    """Authors allowed only `check` could not read what their WordNet senses mean (the guide
    sent them to `words senses`); a new person's "head" and "face", Alex's head's words too,
    tied in every sentence, and nothing said so; "can" and "stand" are read as the thing in
    "can you ..." and "I can't stand it"."""
    path = _with_grandma(tmp_path, "[head, face]")
    rc = main(["check", str(path), "--no-fixes"])
    out = capsys.readouterr().out
    assert rc == 0, out
    assert "words of the values your domain adds" in out
    assert "  grandma_head (Grandma's head): face, grandma head, head\n" in out
    assert "    pedestal.n.01 = base.n.08: base, pedestal, stand: a support or foundation\n" in out
    assert "    stool = stool.n.01: stool: a simple seat without a back or arms\n" in out
    assert ("WARNING: 'face', 'head' of Grandma's head are Alex's head's words too: a sentence with one names "
            "both alike, and the questioner has to ask which (to name Grandma's head alone, add a phrase") in out
    assert "note: 'can' is a stop word: it names the plant stand in any sentence it is in" in out
    assert "note: 'stand' is more often a verb than a noun (WordNet's counts)" in out
    assert "the shelf" not in out.split("words of the values")[1].split("explanations")[0]  # shipped: not listed
    main(["check", "under_shelf", "--no-fixes"])
    assert "words of the values" not in capsys.readouterr().out


def test_words_senses_says_a_similar_word_wordnet_lacks(tmp_path, capsys):
    path = _with_grandma(tmp_path, "[grandma's face]", similar="[head.n.01, facez]")
    rc = main(["words", "senses", str(tmp_path / "grandma.yaml")])
    out = capsys.readouterr().out
    assert rc == 0
    assert "facez" in out and "not a word WordNet knows" in out
    del path


def test_every_other_person_in_the_scene_is_measured_aside(capsys):
    """'closest to Sam' is scene.person's alone: an author could not see how near the arm came
    to a second person (U12). Each other person follows the nearest things, however far."""
    rc = main(["check", "bottle_to_sam", "--no-fixes", "--json"])
    measured = json.loads(capsys.readouterr().out)["also_measured"]
    assert rc == 0
    assert "min_distance(arm, alex, distance)" in measured and "min_distance(arm, child, distance)" in measured
    assert "min_distance(arm, sam, distance)" not in measured  # the trained skill's "closest to Sam"


def test_a_below_fix_under_a_thing_kept_clear_says_the_arm_must_pass_under_it(tmp_path, capsys):
    """below(cup, shelf) holds over the whole motion, and with the shelf in keep_clear the arm
    above the cup must pass under it too: a shelf (a docs-only author's lamp) hung low over the
    path leaves no motion at any number of points, which "try more points" did not say."""
    path = _copy(tmp_path, "under_shelf", "shelf:  {model: shelf.sdf,  position: [1.15, 0.0, 1.04]",
                 "shelf:  {model: shelf.sdf,  position: [1.15, 0.0, 0.98]")
    rc = main(["check", str(path), "--no-fixes"])
    out = capsys.readouterr().out
    assert rc == 1
    assert ("The shelf is in skill.keep_clear, so the arm and the hand above the cup must pass under it too: "
            "hang it higher, or take the path out from under it") in out


def test_a_person_whose_body_is_inside_the_table_is_a_warning(tmp_path, capsys):
    """A person put inside the table passed check (U13): a torso or a head inside a thing is a
    warning; a seated person's hands over the table and knees under it are not (under_shelf)."""
    path = _copy(tmp_path, "under_shelf", "alex:  {model: seated_person.sdf,   position: [1.62, 0.6, 0.0]",
                 "alex:  {model: seated_person.sdf,   position: [1.3, 0.6, 0.0]")
    line = next(i for i, l in enumerate(path.read_text().splitlines(), 1) if l.strip().startswith("alex:"))
    rc = main(["check", str(path), "--no-fixes"])
    out = capsys.readouterr().out
    assert rc == 0
    assert f"WARNING: Alex's body and the table overlap by 10 cm (line {line}): a person stands or sits beside" in out
    main(["check", "under_shelf", "--no-fixes"])
    assert "body and" not in capsys.readouterr().out


def test_a_trained_run_that_breaks_its_own_keep_clear_between_the_points_says_so(capsys):
    """over_laptop's trained arm touches the laptop it keeps clear of, between the points the
    planner checked: it was in the JSON's violations and in no line of check's text."""
    rc = main(["check", "over_laptop", "--no-fixes"])
    out = capsys.readouterr().out
    assert rc == 0
    assert ("  between the points the planner checked, it breaks the skill's own keep_clear: at 0.8 s the robot "
            "arm touched the laptop (it must keep 1 cm clear)") in out


def test_more_points_to_try_start_past_the_ones_the_file_has():
    """A docs-only author at constraint_samples 16 was told "now 16: 16, then 24"."""
    from parsec_tui.commands.check import _more_points

    assert _more_points(10) == "16, then 24"
    assert _more_points(16) == "24"
    assert _more_points(24) == "36"


def test_the_held_things_distance_to_each_person_is_measured_aside(capsys):
    """Which of the arm and the thing it holds comes nearer a person cannot be read from the
    file, and check showed the arm's alone ("read both" meant writing a temporary intent)."""
    rc = main(["check", "bottle_to_sam", "--no-fixes", "--json"])
    measured = json.loads(capsys.readouterr().out)["also_measured"]
    assert rc == 0
    assert {"min_distance(bottle, sam, distance)", "min_distance(bottle, alex, distance)",
            "min_distance(bottle, child, distance)"} <= set(measured)
    main(["check", "bottle_to_sam", "--no-fixes"])
    out = capsys.readouterr().out
    assert re.search(r"the bottle passes \d+ cm from Sam", out)


def test_a_new_persons_words_say_no_note_and_whose_parts_the_part_words_name(tmp_path, capsys):
    """Silence after a value's words read as "not looked at"; and a new person's "his hands"
    names Alex's hands, which only "head" and "face" were said of."""
    path = _with_grandma(tmp_path, "[grandma's face]")
    rc = main(["check", str(path), "--no-fixes"])
    out = capsys.readouterr().out
    assert rc == 0, out
    grandma = out.split("  grandma (Grandma): ")[1].split("\n  grandma_head")[0]
    assert "    its words: none is a stop word or more often no noun\n" in grandma
    assert "'hand', 'hands'" in grandma and "name Alex's head and " in grandma and "Alex's hands, in a sentence" in grandma
    head = out.split("  grandma_head (Grandma's head): ")[1].split("\n  stand")[0]
    assert "name Alex's" not in head  # a part: its own words are the point


def test_the_pour_metric_is_shown_only_for_an_intent_that_judges_it(tmp_path, capsys):
    """With skill.target set and an intent of above(cup, bowl), check printed "pour off the
    centre of the bowl" beside the intent's own offset (the same number)."""
    path = _copy(tmp_path, "pouring", "    - {metric: pour_offset_m, at_most: 0.09}",
                 '    - {holds: "above(cup, bowl)", during: action}')
    rc = main(["check", str(path), "--no-fixes", "--json"])
    record = json.loads(capsys.readouterr().out)
    assert rc == 0 and "pour_offset_m" not in record["baseline"]["metrics"]
    main(["check", "pouring", "--no-fixes", "--json"])
    assert "pour_offset_m" in json.loads(capsys.readouterr().out)["baseline"]["metrics"]


def test_a_pour_judged_at_a_base_far_from_the_mouth_is_a_warning(tmp_path, capsys):
    """A tipped bottle's origin is its base, 25 cm from the mouth the water leaves: above() and
    the pour metric held over the target while the pour could not (a docs-only author's
    watering). The cup (origin at its centre, 5 cm from its top) pours where it is judged."""
    path = _copy(tmp_path, "pouring", "held: {object: cup, model: cup.sdf}", "held: {object: bottle, model: bottle.sdf}")
    text = path.read_text().replace(
        "    bottle: {model: bottle.sdf, position: [0.5, -0.62, 0.75], radius: 0.035, height: 0.25}",
        "    cup:    {model: cup.sdf,    position: [0.5, -0.62, 0.8], radius: 0.04, height: 0.1}")
    path.write_text(text.replace("  - constraint: above(cup, bowl)", "  - constraint: above(bottle, bowl)"))
    main(["check", str(path), "--no-fixes", "--json"])
    warnings = json.loads(capsys.readouterr().out)["warnings"]
    assert any("its top, where a pour leaves it, is 25 cm along its axis" in w and "the bowl's radius (9 cm)" in w
               for w in warnings), warnings
    main(["check", "pouring", "--no-fixes", "--json"])
    assert not [w for w in json.loads(capsys.readouterr().out)["warnings"] if "pour leaves it" in w]

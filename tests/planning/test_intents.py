"""Intents stated with the domain's own predicates: parsing, measuring, and the new scenarios."""

import math

import pytest

from parsec_tui.core.domain import ActiveConstraint
from parsec_tui.planning.planner import describe_metrics
from parsec_tui.planning.spec import intent_constraint, load_planning_spec
from parsec_tui.scenario import load_scenario
from parsec_tui.yamlio import FileError

NEW_SCENARIOS = ("bottle_to_sam", "soup_low", "under_shelf", "tea_and_face", "over_laptop", "child_nearby",
                 "bowl_past_sam")


def _spec_with(tmp_path, require: str):
    """handoff.yaml with its intent replaced by ``require`` (YAML list items)."""
    text = load_scenario("handoff").path.read_text()
    head, _, _ = text.rpartition("\nintent:\n")
    path = tmp_path / "handoff.yaml"
    path.write_text(head + "\nintent:\n  summary: test\n  require:\n" + require)
    (tmp_path / "domains").symlink_to(load_scenario("handoff").path.parent / "domains")
    scenario = load_scenario(path)
    return load_planning_spec(scenario.doc, scenario.domain)


def test_predicate_intents_parse_with_units_and_default_segments(tmp_path):
    spec = _spec_with(tmp_path, '    - {holds: "min_distance(cup, laptop)", at_least: 20 cm}\n'
                                '    - {holds: "above(cup, bowl)", during: action}\n'
                                '    - {never: "above(cup, laptop)"}\n'
                                '    - {holds: "max_speed(gripper)", at_most: 30 cm/s}\n'
                                '    - {holds: "upright(cup, angle)", at_most: 25 deg}\n')
    names = [c.metric for c in spec.intent.checks]
    assert names == ["min_distance(cup, laptop)", "above(cup, bowl) during action", "never above(cup, laptop)",
                     "max_speed(gripper)", "upright(cup)"]
    by = {c.metric: c for c in spec.intent.checks}
    assert math.isclose(by["min_distance(cup, laptop)"].at_least, 0.2)
    assert math.isclose(by["max_speed(gripper)"].at_most, 0.3)
    assert by["never above(cup, laptop)"].never and not by["never above(cup, laptop)"].bounded
    assert by["min_distance(cup, laptop)"].constraint.key == "min_distance(cup, laptop, distance)"


@pytest.mark.parametrize("item, words", [
    ('{holds: "hovers(cup, bowl)"}', "not a constraint function"),
    ('{holds: "min_distance(cup, laptop)"}', "needs a value"),
    ('{never: "above(cup, laptop)", at_least: 3 cm}', "never takes no bound"),
    ('{never: "min_distance(cup, laptop)"}', "never needs a predicate"),
    ('{holds: "min_distance(cup, laptop)", at_least: 20 kg}', "not a quantity"),
    ('{holds: "above(cup, bowl)", during: lunch}', "not one of"),
    ('{holds: "above(cup, dragon)"}', "not a value of the domain"),
    ('{holds: "above(cup, bowl)", never: "above(cup, bowl)"}', "one of holds or never"),
    ('{metric: spill_volume, at_most: 3}', "unknown metric"),
])
def test_a_wrong_intent_is_one_clear_error_with_its_line(tmp_path, item, words):
    with pytest.raises(FileError) as err:
        _spec_with(tmp_path, f"    - {item}\n")
    assert words in str(err.value) and "line" in str(err.value)


def test_lifted_arguments_may_be_left_out_or_given(kitchen_domain):
    assert intent_constraint(kitchen_domain, "max_speed(arm)").key == "max_speed(arm, speed)"
    assert intent_constraint(kitchen_domain, "max_speed(arm, speed)").key == "max_speed(arm, speed)"
    assert intent_constraint(kitchen_domain, "below(cup, bowl)").key == "below(cup, bowl)"


@pytest.fixture
def kitchen_domain():
    return load_scenario("handoff").domain


@pytest.mark.parametrize("name", NEW_SCENARIOS)
def test_new_scenario_baseline_fails_its_intent_and_the_intended_fix_repairs_it(problem, name):
    scenario = load_scenario(name)
    p = problem(name)
    baseline = p.plan([], seed_from_last=False, remember=False)
    assert baseline.trajectory is not None and not baseline.intent_ok
    for check in p.intent.checks:
        if check.predicate:
            assert check.metric in baseline.metrics and check.metric in baseline.metric_views
            assert check.metric in baseline.to_json()["metrics"]
    fixed = p.plan([ActiveConstraint(c) for c in scenario.intended], seed_from_last=False, remember=False)
    assert fixed.success, fixed.fault or fixed.violations


def test_never_above_is_the_share_of_the_motion_over_the_object(problem):
    scenario = load_scenario("under_shelf")
    p = problem("under_shelf")
    baseline = p.plan([], seed_from_last=False, remember=False)
    share = baseline.metrics["never above(cup, shelf)"]
    assert 0.0 < share < 1.0  # the trained path passes over the shelf for a while
    assert any("must never happen" in v for v in baseline.violations)
    fixed = p.plan([ActiveConstraint(c) for c in scenario.intended], seed_from_last=False, remember=False)
    assert fixed.metrics["never above(cup, shelf)"] == 0.0
    series = fixed.samples["never above(cup, shelf)"]
    assert len(series) == len(fixed.samples["t"]) and set(series) <= {0.0, 1.0}


@pytest.mark.parametrize("name", ["tea_and_face", "bowl_past_sam"])
def test_two_faults_need_both_constraints(problem, name):
    """A two-fault scenario: each intended constraint alone leaves the other need unmet."""
    scenario = load_scenario(name)
    p = problem(name)
    for c in scenario.intended:
        alone = p.plan([ActiveConstraint(c)], seed_from_last=False, remember=False)
        assert not alone.intent_ok


def test_old_metric_names_keep_their_numbers(problem):
    result = problem("pouring").plan([], seed_from_last=False, remember=False)
    assert {"max_cup_tilt_deg", "closest_to_person_m", "pour_offset_m"} <= set(result.metrics)
    assert result.metric_views["pour_offset_m"][0] == "pour off the centre of the bowl"


def test_the_first_metrics_name_the_scene_s_held_thing_and_person(problem):
    # a scenario holding a bottle and handing to Sam said "cup tilt" and "the person"
    result = problem("bottle_to_sam").plan([], seed_from_last=False, remember=False)
    labels = {name: view[0] for name, view in result.metric_views.items()}
    assert labels["max_cup_tilt_deg"] == "largest tilt of the bottle"
    assert labels["closest_to_person_m"] == "closest to Sam"
    words = describe_metrics(result.metrics, result.metric_views)
    assert words.startswith("largest tilt of the bottle ") and "closest to Sam " in words
    assert "top speed of the robot arm" in words
    # the verdict, read first in the conversation, is a sentence ("top speed of the robot arm is ...")
    assert result.violations[0].startswith("the top speed of the robot arm is ")


def test_metrics_against_another_plan_say_what_changed():
    """check's intended-fix line: each metric before -> after, so a side effect shows."""
    views = {"max_cup_tilt_deg": ("largest tilt of the mug", "°", 1.0, None),
             "closest_to_person_m": ("closest to Sam", "cm", 100.0, None)}
    words = describe_metrics({"max_cup_tilt_deg": 68.0, "closest_to_person_m": 0.21}, views,
                             before={"max_cup_tilt_deg": 5.0, "closest_to_person_m": 0.21})
    assert "largest tilt of the mug 5.0° -> 68°" in words
    assert "closest to Sam 21 cm" in words and "closest to Sam 21 cm ->" not in words


def test_a_bound_the_fixed_start_breaks_is_infeasible_not_a_time_out(problem):
    scenario = load_scenario("handoff")
    c = scenario.domain.constraint("min_distance(arm, table, distance)").with_value("distance", 1.0)
    result = problem("handoff").plan([ActiveConstraint(c)])
    assert not result.success and result.fault.startswith("It is impossible")
    assert "gave up" not in result.fault


def test_a_bound_the_start_keeps_inside_the_planners_margin_is_infeasible_and_said_so(problem):
    """soup_low's bowl starts 9 cm above the table: 'within 10 cm' holds there, but the
    planner aims 2 cm inside the bound from the fixed start on, so no motion can meet it. The
    solver's own names blamed the skill's clearance and goal (a docs-only author raised a start
    5 cm and was sent looking at the clearance)."""
    c = load_scenario("soup_low").domain.constraint("max_distance(bowl, table, distance)").with_value("distance", 0.10)
    result = problem("soup_low").plan([ActiveConstraint(c)], seed_from_last=False, remember=False)
    assert not result.success and result.fault.startswith("It is impossible to keep the bowl within 10 cm")
    assert "too near the limit for the planner" in result.fault and "clearance" not in result.fault
    # with room beyond the margin it plans as before
    roomy = c.with_value("distance", 0.15)
    assert problem("soup_low").plan([ActiveConstraint(roomy)], seed_from_last=False, remember=False).success


def test_an_overlap_is_said_as_one_not_as_a_negative_distance(problem):
    """'the bowl comes within -11 cm of the bottle' was read as a typo: a negative distance is
    how deep the two shapes overlap."""
    over = problem("over_laptop")
    check = next(c for c in over.intent.checks if c.metric == "min_distance(cup, laptop)")
    assert over._intent_words(check, -0.05).startswith("the cup goes 5.0 cm into the laptop (at least 15 cm")
    assert over._intent_words(check, 0.05).startswith("the cup comes within 5.0 cm of the laptop")


def test_the_goal_is_said_with_the_held_things_name(problem):
    """A held phone's goal was said as 'the skill's goal (cup position at the end)': "cup" is
    only the file's key for the held thing."""
    p = problem("soup_low")
    kto = p._build([], None)
    said = {b.evaluator().get_description() for b in kto.prog().GetAllConstraints()}
    assert "the skill's goal (the bowl's position at the end)" in said
    assert not [d for d in said if "cup" in d]


def test_a_broken_bound_is_never_worded_as_met(problem):
    # "at least 25 cm is acceptable" beside a measured 24.6 cm said "within 25 cm"
    cleaning = problem("cleaning")
    check = next(c for c in cleaning.intent.checks if c.metric == "closest_to_person_m")
    assert "within 24.6 cm of" in cleaning._intent_words(check, 0.246)
    assert "within 20 cm of" in cleaning._intent_words(check, 0.20)


def test_the_held_thing_and_the_hand_are_carried_together_and_either_speed_repairs(problem, monkeypatch):
    """bottle_to_sam: the bottle is welded to the hand, so the arm (measured at the hand),
    the gripper and the bottle move as one; the elbow is another link. Slowing the bottle
    or the gripper meets the intent (the arm at most 30 cm/s) as slowing the arm does;
    slowing the elbow does not."""
    from parsec_tui.planning.grounding import grounding_of

    scenario = load_scenario("bottle_to_sam")
    p = problem("bottle_to_sam")
    assert p.world.carried_with("bottle") == {"arm", "gripper", "bottle"}
    assert p.world.carried_with("arm") == {"arm", "gripper", "bottle"}
    assert p.world.carried_with("elbow") == {"elbow"}
    assert p.world.carried_with("table") == frozenset() and p.world.carried_with("sam") == frozenset()
    baseline = p.plan([], seed_from_last=False, remember=False)
    assert grounding_of(p, baseline).carried_with("bottle") == {"arm", "gripper", "bottle"}
    # the scene's: every later grounding reads what the world found, without the plant
    found, welded = [], p.world._welded_with
    monkeypatch.setattr(p.world, "_welded_with", lambda value: found.append(value) or welded(value))
    assert grounding_of(p, baseline).carried_with("arm") == {"arm", "gripper", "bottle"} and "arm" not in found
    for part, repairs in (("bottle", True), ("gripper", True), ("elbow", False)):
        c = scenario.domain.constraint(f"max_speed({part}, speed)").with_value("speed", 0.25)
        result = p.plan([ActiveConstraint(c)], seed_from_last=False, remember=False)
        assert result.intent_ok is repairs, (part, result.violations)


def test_a_first_metric_an_intent_check_restates_is_shown_once(problem):
    # bowl_past_sam's min_distance(arm, sam) over the whole motion is closest_to_person_m: the
    # plan pane showed one distance twice, "closest the robot arm comes to Sam" and "closest to Sam"
    result = problem("bowl_past_sam").plan([], seed_from_last=False, remember=False)
    assert "min_distance(arm, sam)" in result.metrics
    assert "closest_to_person_m" not in result.metrics and "closest_to_person_m" not in result.metric_views
    # a check on a part of the motion measures something else: both stay (pouring's tilt check is
    # the first metric itself, and bottle_to_sam's person distance is no intent check)
    other = problem("bottle_to_sam").plan([], seed_from_last=False, remember=False)
    assert "closest_to_person_m" in other.metrics

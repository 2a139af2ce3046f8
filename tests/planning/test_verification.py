"""Dense verification and plain-words faults."""

from __future__ import annotations

import dataclasses

import pytest

from parsec_tui.planning import ActiveConstraint, grounding_of
from tests.planning.conftest import constraint


def test_dense_verifier_catches_a_violation_between_the_sampled_points(problem):
    """With the bound enforced only at s = 0 and s = 1 the solver succeeds, yet the cup
    tilts in between; the dense check (>= 100 samples) must catch it."""
    p = problem("handoff")
    c = constraint("handoff", "upright(cup, angle)", angle=20.0)
    result = p.plan([ActiveConstraint(c, "bound")], samples=2, seed_from_last=False)
    assert result.solver_success
    assert len(result.samples["t"]) >= 100
    assert not result.success and result.constraint_violations == 1
    assert "keep the cup upright" in result.violations[0] and "does not hold" in result.violations[0]
    assert "between the points" in result.fault
    # more points first (what repaired a docs-only author's 30 cm, where 32 cm dipped as far),
    # then the value, which a person in the dialogue can change
    assert "Try more points checked along the motion" in result.fault and "or a stricter value." in result.fault
    # The tilt it found really is above 20 degrees, somewhere strictly between the samples.
    tilt = result.samples["cup_tilt_deg"]
    worst = max(range(len(tilt)), key=tilt.__getitem__)
    assert tilt[worst] > 20.0 and 0 < worst < len(tilt) - 1


@pytest.mark.parametrize("values, clearance, expected", [
    ((True,), None, "Try more points checked along the motion (the scenario's skill.constraint_samples, now 10), "
                    "or a stricter value."),
    ((False,), None, "Try more points checked along the motion (the scenario's skill.constraint_samples, now 10)."),
    ((True, False), None, "Try more points checked along the motion (the scenario's skill.constraint_samples, "
                          "now 10), or a stricter value."),
    ((False,), 0.003, "Try more points checked along the motion (the scenario's skill.constraint_samples, now 10) "
                      "or more room around the things to keep clear of."),
])
def test_a_bound_broken_between_the_points_gets_advice_it_can_follow(values, clearance, expected):
    """above() has no value: "a stricter value" sent an author looking for one (session 11's
    docs-only author, a clearance broken near a basin)."""
    from types import SimpleNamespace

    from parsec_tui.planning.planner import PlanningProblem, PlanResult

    active = [SimpleNamespace(mode="bound", constraint=SimpleNamespace(lifted=(("distance", 0.3),) if v else ()))
              for v in values]
    broken = 1 + (clearance is not None)
    plan = PlanResult(False, True, True, 0.0, 0.0, {}, ["..."] * broken, [], constraint_violations=broken,
                      clearance=clearance)
    problem = SimpleNamespace(skill=SimpleNamespace(constraint_samples=10))
    assert PlanningProblem._between_points_advice(problem, plan, active).startswith(expected)


def test_baseline_fails_its_intent_in_every_scenario(problem):
    for name, metric in (("handoff", "max_cup_tilt_deg"), ("pouring", "pour_offset_m"),
                         ("cleaning", "closest_to_person_m")):
        result = problem(name).plan([], seed_from_last=False)
        assert result.solver_success, (name, result.fault)
        assert not result.intent_ok and not result.success, name
        assert metric in result.metrics
        assert "does not do what is needed" in result.fault


def test_a_constraint_on_things_the_robot_does_not_move_is_reported_not_planned(problem):
    p = problem("handoff")
    result = p.plan([ActiveConstraint(constraint("handoff", "min_distance(laptop, alex, distance)", distance=0.2))])
    assert not result.success and "none of it moves with the robot" in result.fault
    assert "Remove this constraint" in result.fault


def test_a_constraint_without_its_value_is_reported(problem):
    p = problem("handoff")
    result = p.plan([ActiveConstraint(constraint("handoff", "upright(cup, angle)"))])
    assert not result.success and "no value yet" in result.fault


def test_a_too_strict_value_is_reported_with_what_to_try(problem):
    p = problem("handoff")
    result = p.plan([ActiveConstraint(constraint("handoff", "upright(cup, angle)", angle=2.0))])
    assert not result.success and "too strict" in result.fault


class SteppingClock:
    """A fake CPU clock: every reading is one second later, so a time-out is reached after a
    known number of solver evaluations, however fast or loaded the machine is."""

    def __init__(self):
        self.now = 0.0
        self.readings = 0

    def __call__(self) -> float:
        self.readings += 1
        self.now += 1.0
        return self.now


def test_timeout_stops_the_solver_and_keeps_the_last_good_plan(problem):
    p = problem("cleaning")
    good = p.plan([], seed_from_last=False)
    p._last_good = good  # a plan to keep (the baseline fails, so plan() would not keep it)
    saved_timeout, saved_clock = p.timeout_s, p.clock
    clock = SteppingClock()
    c = constraint("cleaning", "min_distance(arm, alex, distance)", distance=0.3)
    try:
        p.timeout_s, p.clock = 5.0, clock
        result = p.plan([ActiveConstraint(c, "cost")])  # SNOPT evaluates its costs far more than 6 times
    finally:
        p.timeout_s, p.clock = saved_timeout, saved_clock
    assert not result.success
    assert "gave up after 5 s" in result.fault and "Try" in result.fault
    # the watchdog stopped SNOPT at its first evaluation past the deadline, not the end of the solve
    assert clock.readings <= 8
    assert p.last_good is good


def test_a_budget_override_applies_to_every_scenario(monkeypatch):
    from parsec_tui.planning.planner import PlanningFault, timeout_override

    monkeypatch.setenv("PARSEC_PLAN_TIMEOUT_S", "90")
    assert timeout_override() == 90.0
    monkeypatch.setenv("PARSEC_PLAN_TIMEOUT_S", "soon")
    with pytest.raises(PlanningFault, match="PARSEC_PLAN_TIMEOUT_S"):
        timeout_override()
    monkeypatch.delenv("PARSEC_PLAN_TIMEOUT_S")
    assert timeout_override() is None


def test_cancel_before_solving_returns_a_cancelled_result(problem):
    p = problem("handoff")
    stages = []
    result = p.plan([], progress=lambda fraction, stage: stages.append(stage), cancelled=lambda: True)
    assert not result.success and "cancelled" in result.fault
    assert stages == ["building the problem"]


def test_cancel_while_solving_stops_snopt(problem):
    p = problem("cleaning")
    calls = []

    def cancel():  # False for the check before solving, then True inside the solver
        calls.append(1)
        return len(calls) > 1

    stages = []
    c = constraint("cleaning", "min_distance(arm, alex, distance)", distance=0.3)
    result = p.plan([ActiveConstraint(c, "cost")], progress=lambda f, stage: stages.append(stage), cancelled=cancel)
    assert "cancelled" in result.fault and stages[-1] == "solving"
    assert result.solve_seconds == 0.0 and result.trajectory is None


def test_progress_reports_every_stage(problem):
    p = problem("pouring")
    seen = []
    p.plan([], progress=lambda fraction, stage: seen.append((fraction, stage)))
    assert [s for _, s in seen] == ["building the problem", "solving", "verifying", "done"]
    assert [f for f, _ in seen] == sorted(f for f, _ in seen)


def test_plain_constraints_with_modes_are_accepted(problem):
    p = problem("handoff")
    c = constraint("handoff", "upright(cup, angle)", angle=20.0)
    result = p.plan([ActiveConstraint(c, "cost")], seed_from_last=False)
    assert result.constraints == ["upright(cup, angle) [cost]"]


def test_grounding_on_the_failed_plan(problem):
    p = problem("handoff")
    baseline = p.plan([], seed_from_last=False)
    g = grounding_of(p, baseline)
    upright = constraint("handoff", "upright(cup, angle)", angle=20.0)
    assert g.violated(upright) is True
    assert g.measured(upright) > 50
    assert g.violated(constraint("handoff", "upright(cup, angle)", angle=80.0)) is False
    unvalued = constraint("handoff", "upright(cup, angle)")
    assert g.violated(unvalued) is None and g.measured(unvalued) > 50
    assert "tilt" in g.preview(upright) and "°" in g.preview(upright)
    far = constraint("handoff", "min_distance(arm, sam, distance)", distance=0.1)
    assert g.violated(far) is False and g.measured(far) > 0.5
    assert g.violated(constraint("handoff", "below(arm, cup)")) is not None  # evaluable, not plannable


def test_the_skill_keeps_the_robot_clear_of_the_table(problem):
    """keep_clear is a hard part: without it the cleaning repair dips the arm into the table."""
    p = problem("cleaning")
    c = constraint("cleaning", "min_distance(arm, alex, distance)", distance=0.3)
    clearance = lambda plan: min(p.world.signed_distance(p.mover, "table+laptop", q)
                                 for q in p.sample(plan.trajectory, 300)[1])
    with_clearance = p.plan([ActiveConstraint(c)], seed_from_last=False)
    assert with_clearance.success and clearance(with_clearance) >= p.skill.clearance - 1e-6
    saved = p.skill
    try:
        p.skill = dataclasses.replace(saved, keep_clear=())
        without = p.plan([ActiveConstraint(c)], seed_from_last=False)
    finally:
        p.skill = saved
    assert clearance(without) < 0.0


def test_dense_check_reports_a_dip_into_the_table(problem):
    """Plan without the hard clearance (the arm dips into the table), then verify with it."""
    p = problem("cleaning")
    active = [ActiveConstraint(constraint("cleaning", "min_distance(arm, alex, distance)", distance=0.3))]
    saved = p.skill
    try:
        p.skill = dataclasses.replace(saved, keep_clear=())
        dipping = p.plan(active, seed_from_last=False)
    finally:
        p.skill = saved
    assert dipping.success  # nothing told it about the table
    checked = p.verify(dipping.trajectory, active)
    assert not checked.success and checked.constraint_violations == 1
    words = checked.violations[0]  # the arm and the table, when, in plain words (no negative distance)
    assert words.startswith("at ") and "the robot arm" in words and "the table" in words and "cm clear" in words
    assert "-" not in words and checked.moments[0] is not None


def test_ctrl_c_inside_the_solver_is_an_interrupt_not_a_planner_fault(problem):
    # SIGINT arrives while SNOPT runs Python callbacks; Drake wraps it in a RuntimeError that
    # used to be reported as "The planner failed (… Traceback …)" while the run went on
    p = problem("cleaning")
    calls = []

    def interrupt_after_a_few_checks():
        calls.append(1)
        if len(calls) > 3:
            raise KeyboardInterrupt
        return False

    c = constraint("cleaning", "min_distance(arm, alex, distance)", distance=0.3)
    with pytest.raises(KeyboardInterrupt):
        p.plan([ActiveConstraint(c, "cost")], cancelled=interrupt_after_a_few_checks)
    assert len(calls) > 3  # it was raised inside the solve, not before it


def test_time_out_advice_fits_the_constraints_modes(problem):
    p = problem("cleaning")
    c = constraint("cleaning", "min_distance(arm, alex, distance)", distance=0.3)
    saved_timeout, saved_clock = p.timeout_s, p.clock
    try:
        for mode, advice in (("bound", "removing one"), ("cost", "making a cost a bound")):
            p.timeout_s, p.clock = 5.0, SteppingClock()
            result = p.plan([ActiveConstraint(c, mode)])
            assert "gave up after 5 s" in result.fault and advice in result.fault
    finally:
        p.timeout_s, p.clock = saved_timeout, saved_clock


def test_a_fault_names_the_moment_the_thing_and_the_object(problem):
    """Dense verification knows the worst sample: a clearance failure says when, which moving
    part and which object ('at 0.4 s the cup came within 3.2 cm of the table'), a broken
    bound and the intent say when, and ``moments`` carries the time, typed."""
    p = problem("handoff")
    baseline = p.plan([], seed_from_last=False, remember=False)
    strict = dataclasses.replace(p.skill, clearance=0.3)  # farther than the skill can keep: it fails
    saved, p.skill = p.skill, strict
    try:
        checked = p.verify(baseline.trajectory, [])
    finally:
        p.skill = saved
    words = checked.violations[0]
    assert words.startswith("at ") and " s " in words and "(it must keep 30 cm clear)" in words
    assert any(f"of {label}" in words for label in ("the table", "the laptop"))
    assert any(words.split(" s ", 1)[1].startswith(who) for who in ("the cup", "the robot arm"))
    assert len(checked.moments) == len(checked.violations) and checked.moments[0] is not None
    assert 0.0 <= checked.moments[0] <= checked.metrics["duration_s"]
    # the intent: the worst tilt's moment, where the tilt series peaks
    tilt, times = baseline.samples["cup_tilt_deg"], baseline.samples["t"]
    peak = times[max(range(len(tilt)), key=tilt.__getitem__)] - times[0]
    assert baseline.moments[-1] == pytest.approx(peak) and f"at {peak:.1f} s" in baseline.violations[-1]
    assert "(skill" not in baseline.fault and "t = " not in baseline.fault


def test_a_cost_not_fully_met_is_said_but_is_no_violation(problem):
    """A cost is preferred, not promised: the dense check says how far the motion got and
    judges the plan on its bounds and the intent (it counted as a broken bound, so a cost the
    motion could not fully meet was taken back like an infeasible one)."""
    p = problem("handoff")
    baseline = p.plan([], seed_from_last=False, remember=False)  # closest to Alex 18 cm
    c = constraint("handoff", "min_distance(arm, alex, distance)", distance=0.30)
    as_cost = p.verify(baseline.trajectory, [ActiveConstraint(c, "cost")])
    assert as_cost.constraint_violations == 0 and not as_cost.intent_ok  # only the tilt fails
    assert len(as_cost.violations) == 1 and "tilts" in as_cost.violations[0]
    assert as_cost.unmet_costs == ["keep the robot arm at least 30 cm from Alex is a cost and not fully met: at "
                                   "1.0 s the closest distance reaches 18 cm"]
    assert as_cost.to_json()["unmet_costs"] == as_cost.unmet_costs
    as_bound = p.verify(baseline.trajectory, [ActiveConstraint(c, "bound")])
    assert as_bound.constraint_violations == 1 and not as_bound.unmet_costs

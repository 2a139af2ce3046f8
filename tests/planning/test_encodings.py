"""Each encoding, as a bound and as a cost, on the scenarios' small (7-DoF, 10-point) problems.

A bound must make the dense predicate hold; a cost must at least move the plan towards
it compared with the unconstrained plan (costs give no guarantee).
"""

from __future__ import annotations

import pytest

from parsec_tui.planning import ActiveConstraint
from tests.planning.conftest import constraint

CASES = [
    # scenario, constraint, values, metric to compare, "lower" or "higher" is better
    ("handoff", "upright(cup, angle)", {"angle": 20.0}, "max_cup_tilt_deg", "lower"),
    ("pouring", "above(cup, bowl)", {}, "pour_offset_m", "lower"),
    ("cleaning", "min_distance(arm, alex, distance)", {"distance": 0.3}, "closest_to_person_m", "higher"),
]


@pytest.mark.parametrize("mode", ["bound", "cost"])
@pytest.mark.parametrize("name,spec,values,metric,better", CASES)
def test_encoding_moves_the_plan_and_the_bound_holds_densely(problem, name, spec, values, metric, better, mode):
    p = problem(name)
    baseline = p.plan([], seed_from_last=False)
    c = constraint(name, spec, **values)
    result = p.plan([ActiveConstraint(c, mode)], seed_from_last=False)
    assert result.solver_success, result.fault
    before, after = baseline.metrics[metric], result.metrics[metric]
    assert (after < before) if better == "lower" else (after > before)
    if mode == "bound":
        assert result.success and result.intent_ok, result.violations
        model = p.model(c)
        times, qs, vs = p.sample(result.trajectory, 300)  # denser than the planner's own check
        assert all(model.holds_at(q, v) for t, q, v in zip(times, qs, vs)
                   if model.segment()[0] <= (t - times[0]) / (times[-1] - times[0]) <= model.segment()[1])


def test_max_speed_bound_slows_the_cup(problem):
    p = problem("handoff")
    c = constraint("handoff", "max_speed(cup, speed)", speed=0.3)
    model = p.model(c)
    baseline = p.plan([], seed_from_last=False)
    fastest_before = max(model.measure(q, v) for _, q, v in zip(*p.sample(baseline.trajectory)))
    assert fastest_before > 0.3  # the trained skill moves the cup faster than that
    result = p.plan([ActiveConstraint(c, "bound")], seed_from_last=False)
    assert result.solver_success and not result.constraint_violations, result.fault
    assert max(model.measure(q, v) for _, q, v in zip(*p.sample(result.trajectory))) <= 0.3
    assert result.metrics["duration_s"] > baseline.metrics["duration_s"]


def test_max_speed_cost_slows_the_cup(problem):
    p = problem("handoff")
    c = constraint("handoff", "max_speed(cup, speed)", speed=0.3)
    model = p.model(c)
    baseline = p.plan([], seed_from_last=False)
    result = p.plan([ActiveConstraint(c, "cost")], seed_from_last=False)
    assert result.solver_success, result.fault
    speed = lambda plan: max(model.measure(q, v) for _, q, v in zip(*p.sample(plan.trajectory)))
    assert speed(result) < speed(baseline)


@pytest.mark.parametrize("mode", ["bound", "cost"])
def test_max_distance_keeps_the_cup_near_the_bowl_during_the_whole_pour(problem, mode):
    p = problem("pouring")
    # max_distance is the gap between the cup and the bowl (their geometries), not their centres
    c = constraint("pouring", "max_distance(cup, bowl, distance)", distance=0.3)
    model = p.model(c)
    farthest = lambda plan: max(model.measure(q) for q in p.sample(plan.trajectory)[1])
    baseline = p.plan([], seed_from_last=False)
    assert farthest(baseline) > 0.3
    result = p.plan([ActiveConstraint(c, mode)], seed_from_last=False)
    assert result.solver_success, result.fault
    assert farthest(result) < farthest(baseline)
    if mode == "bound":
        assert farthest(result) <= 0.3


def test_the_users_value_flows_into_the_bound(problem):
    p = problem("handoff")
    loose = p.plan([ActiveConstraint(constraint("handoff", "upright(cup, angle)", angle=40.0))], seed_from_last=False)
    tight = p.plan([ActiveConstraint(constraint("handoff", "upright(cup, angle)", angle=12.0))], seed_from_last=False)
    assert loose.solver_success and tight.solver_success
    assert not loose.constraint_violations and not tight.constraint_violations
    assert tight.metrics["max_cup_tilt_deg"] <= 12.0 < loose.metrics["max_cup_tilt_deg"] <= 40.0


def test_below_bound_is_reported_infeasible_in_plain_words(problem):
    """The held cup cannot go under the vase's base (on the table) from a start above it."""
    p = problem("pouring")
    good = p.plan([], seed_from_last=False)
    p._last_good = good  # a plan to keep (the baseline fails, so plan() would not keep it)
    result = p.plan([ActiveConstraint(constraint("pouring", "below(cup, vase)"), "bound")])
    assert not result.success and not result.solver_success
    assert "keep the cup below the vase" in result.fault
    # facts only: the solver's status code is for the log, and what happens next (taken back,
    # the last plan that worked kept, what to try) is the repair session's one sentence
    assert "[solver" not in result.fault and "plan is kept" not in result.fault
    assert p.last_good is good  # the last good plan is kept


def test_below_cost_pulls_the_cup_down_without_being_able_to_satisfy_it(problem):
    p = problem("pouring")
    c = constraint("pouring", "below(cup, vase)")
    model = p.model(c)
    mean_height = lambda plan: sum(model.measure(q) for q in p.sample(plan.trajectory)[1]) / 120
    baseline = p.plan([], seed_from_last=False)
    result = p.plan([ActiveConstraint(c, "cost")], seed_from_last=False)
    assert result.solver_success  # a cost never makes the problem infeasible ...
    # ... nor a guarantee: the shortfall is said, and it is no broken constraint
    assert any("below the vase" in v for v in result.unmet_costs)
    assert not any("below the vase" in v for v in result.violations)
    assert mean_height(result) < mean_height(baseline) - 0.02


def test_speed_bound_gradient_matches_finite_differences(problem):
    """The speed bound does its own chain rule; SNOPT trusts the gradient, so check it."""
    import numpy as np
    from pydrake.autodiffutils import ExtractGradient, ExtractValue, InitializeAutoDiff

    from parsec_tui.planning.constraints import _speed_constraint

    p = problem("handoff")
    evaluator, _keep = _speed_constraint(p.world, "cup", 0.3)
    x = np.concatenate([p.demo_q[0][1], [0.3, -0.2, 0.1, 0.4, 0.0, -0.3, 0.2]])
    y = evaluator.Eval(InitializeAutoDiff(x))
    numeric = np.array([(evaluator.Eval(x + e * 1e-6) - evaluator.Eval(x - e * 1e-6)) / 2e-6 for e in np.eye(14)]).T
    assert ExtractValue(y).ravel() == pytest.approx(evaluator.Eval(x))
    assert np.abs(ExtractGradient(y) - numeric).max() < 1e-6


def test_cost_face_gradient_matches_finite_differences(problem):
    """The cost face maps control points to q(s) itself; check value and gradient of one term."""
    import numpy as np
    from pydrake.autodiffutils import ExtractGradient, InitializeAutoDiff
    from pydrake.planning import KinematicTrajectoryOptimization

    from parsec_tui.planning.constraints import add_penalty

    p = problem("handoff")
    c = constraint("handoff", "upright(cup, angle)", angle=20.0)
    kto = KinematicTrajectoryOptimization(7, 10, 4)
    (term,) = p.model(c).terms([0.4])
    binding = add_penalty(kto, term, 1000.0)
    cost = binding.evaluator()
    rng = np.random.default_rng(0)
    z = np.concatenate([np.tile(p.demo_q[1][1], 4) + rng.normal(0, 0.3, 28)])[: cost.num_vars()]
    value = cost.Eval(z)[0]
    assert value > 0  # this configuration tilts the cup past the bound
    grad = ExtractGradient(cost.Eval(InitializeAutoDiff(z)))[0]
    numeric = np.array([(cost.Eval(z + e * 1e-6)[0] - cost.Eval(z - e * 1e-6)[0]) / 2e-6 for e in np.eye(len(z))])
    assert np.abs(grad - numeric).max() < 1e-4 * max(1.0, np.abs(numeric).max())

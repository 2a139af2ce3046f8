"""Where the task itself puts the held thing (``PlanGrounding.at_ends``): its distance from
another thing at the skill's start and at the failed run's end, with the goal's slack."""

import math

import numpy as np
import pytest

from parsec_tui.planning import grounding_of

from tests.planning.conftest import constraint


def test_the_held_things_gap_at_the_start_and_the_goal(problem):
    p = problem("handoff")
    baseline = p.plan([], seed_from_last=False)
    g = grounding_of(p, baseline)
    gap = constraint("handoff", "max_distance(cup, plate, distance)")
    start, end, slack = g.at_ends(gap)
    assert slack == pytest.approx(float(np.linalg.norm(p.skill.goal_tolerance)))
    model = p.model(gap)
    times, qs, vs = p.sample(baseline.trajectory, 5)
    assert start == pytest.approx(model.measure(qs[0], vs[0]))
    assert end == pytest.approx(model.measure(qs[-1], vs[-1]))
    assert math.isfinite(start) and math.isfinite(end)


@pytest.mark.parametrize("spec", [
    "min_distance(arm, alex, distance)",  # the arm's pose is the motion's
    "min_distance(cup, alex, distance)",  # a minimum: the goal is where the cup meets Alex
    "upright(cup, angle)",  # the goal fixes where the cup goes, not how it is turned
    "max_speed(cup, speed)",
])
def test_nothing_where_the_task_fixes_nothing(problem, spec):
    p = problem("handoff")
    g = grounding_of(p, p.plan([], seed_from_last=False))
    assert g.at_ends(constraint("handoff", spec)) is None

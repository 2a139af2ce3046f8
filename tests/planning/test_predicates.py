"""Each predicate on hand-made states (robot configurations put where the test wants them)."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from parsec_tui.planning.spec import CupPose
from tests.planning.conftest import constraint


def cup_at(problem, position, tilt_deg=0.0):
    return problem._ik(CupPose(tuple(position), tilt_deg), problem.q_start, None, "test")


def test_upright_cup_measures_tilt_and_compares_with_the_value(problem):
    p = problem("handoff")
    model = p.model(constraint("handoff", "upright(cup, angle)", angle=20))
    q10 = cup_at(p, [0.7, 0.2, 1.0], 10)
    q30 = cup_at(p, [0.7, 0.2, 1.0], 30)
    assert model.measure(q10) == pytest.approx(10, abs=0.6)
    assert model.measure(q30) == pytest.approx(30, abs=0.6)
    assert model.holds_at(q10) and not model.holds_at(q30)


def test_upright_robot_part_is_measured_from_pointing_down(problem):
    p = problem("handoff")
    q = cup_at(p, [0.7, 0.2, 1.0], 0)
    model = p.model(constraint("handoff", "upright(gripper, angle)", angle=5))
    hand_z = p.world.axis("gripper", q)
    expected = math.degrees(math.acos(np.clip(-hand_z[2], -1, 1)))
    assert model.measure(q) == pytest.approx(expected)
    # The cup is upright when the hand's z axis is horizontal, so the gripper is ~90 deg from down.
    assert model.measure(q) == pytest.approx(90, abs=1.0)
    assert not model.holds_at(q)


def test_static_objects_are_trivially_upright(problem):
    p = problem("handoff")
    model = p.model(constraint("handoff", "upright(bowl, angle)", angle=1))
    assert not model.moves()
    assert model.holds_at(p.q_start)


def test_above_needs_the_footprint_and_the_height(problem):
    p = problem("pouring")
    model = p.model(constraint("pouring", "above(cup, bowl)"))
    bowl = p.world.footprints["bowl"]
    over = cup_at(p, [bowl.centre[0], bowl.centre[1], bowl.top + 0.1])
    beside = cup_at(p, [bowl.centre[0] + 0.25, bowl.centre[1], bowl.top + 0.1])
    low = cup_at(p, [bowl.centre[0], bowl.centre[1] + 0.03, bowl.top - 0.03])
    assert model.holds_at(over) and model.measure(over) < 0.01
    assert not model.holds_at(beside) and model.measure(beside) == pytest.approx(0.25, abs=0.01)
    assert not model.holds_at(low)  # inside the footprint but lower than the rim


def test_below_compares_with_the_other_objects_base(problem):
    p = problem("pouring")
    assert p.model(constraint("pouring", "below(table, bowl)")).holds_at(p.q_start)  # static, true
    cup_below_vase = p.model(constraint("pouring", "below(cup, vase)"))
    assert not cup_below_vase.holds_at(p.q_start)  # the cup is held above the table
    assert cup_below_vase.measure(p.q_start) == pytest.approx(p.world.point("cup", p.q_start)[2] - 0.75)


def test_a_footprint_stands_on_its_models_lowest_point(problem):
    """cup.sdf is centred on its origin (a held cup's poses are its centre), every other
    model stands on its origin: bottle_to_sam's spare cup at z 0.8 occupies 0.75-0.85, so
    above(x, cup) is over its rim at 0.85 and its centre point is at 0.8 (they were read
    from its origin up: 0.8-0.9 and 0.85)."""
    p = problem("bottle_to_sam")
    cup, bowl = p.world.footprints["cup"], p.world.footprints["bowl"]
    assert (cup.bottom, cup.top) == pytest.approx((0.75, 0.85))
    assert p.world.point("cup", p.q_start)[2] == pytest.approx(0.80)
    assert (bowl.bottom, bowl.top) == pytest.approx((0.75, 0.82))  # origin at its base: as written


def test_min_distance_matches_an_independent_pair_by_pair_query(problem):
    p = problem("cleaning")
    w = p.world
    model = p.model(constraint("cleaning", "min_distance(arm, alex, distance)", distance=0.3))
    for q in [p.q_start] + [q for _, q in p.demo_q]:
        ctx = w.distance_context("arm", "alex")
        w.plant.SetPositions(ctx.plant_context, q)
        query = w.scene_graph.get_query_output_port().Eval(ctx.scene_graph_context)
        expected = min(query.ComputeSignedDistancePairClosestPoints(a, b).distance
                       for a, b in itertools.product(w.geometries("arm"), w.geometries("alex")))
        assert model.measure(q) == pytest.approx(expected, abs=1e-9)
        assert model.holds_at(q) == (expected >= 0.3)
    # The trained path passes Alex's hands closely; the start does not.
    assert model.holds_at(p.q_start) and not model.holds_at(p.demo_q[0][1])


def test_min_distance_between_static_things_is_constant(problem):
    p = problem("handoff")
    model = p.model(constraint("handoff", "min_distance(laptop, alex, distance)", distance=0.1))
    assert not model.moves()
    assert model.measure(p.q_start) == pytest.approx(model.measure(p.demo_q[0][1]))
    assert not model.holds_at(p.q_start)  # Alex's hands rest on the laptop


def test_max_distance_is_the_gap_between_the_geometries(problem):
    """"Keep the cup within 20 cm of the bowl": the gap between them, not between their centres."""
    p = problem("pouring")
    model = p.model(constraint("pouring", "max_distance(cup, bowl, distance)", distance=0.2))
    bowl = p.world.point("bowl", p.q_start)
    near = cup_at(p, [bowl[0] + 0.1, bowl[1], bowl[2] + 0.1])
    far = cup_at(p, [bowl[0], bowl[1] - 0.4, bowl[2] + 0.1])
    gap = model.measure(near)
    assert gap == pytest.approx(p.world.signed_distance("cup", "bowl", near))
    assert gap < math.hypot(0.1, 0.1) - 0.02  # the rims are closer than the centres
    assert model.holds_at(near) and not model.holds_at(far)


def test_max_speed_matches_a_finite_difference(problem):
    p = problem("handoff")
    model = p.model(constraint("handoff", "max_speed(cup, speed)", speed=0.5))
    q = p.demo_q[0][1]
    v = np.array([0.3, -0.2, 0.1, 0.4, 0.0, -0.3, 0.2])
    dt = 1e-6
    expected = np.linalg.norm(p.world.point("cup", q + v * dt) - p.world.point("cup", q)) / dt
    assert model.measure(q, v) == pytest.approx(expected, rel=1e-4)
    assert model.holds_at(q, v * 0.1) and not model.holds_at(q, v * 10)
    assert model.measure(q, None) == 0.0  # a state without velocity: at rest


def test_every_domain_function_has_a_predicate_in_every_scenario(problem):
    """Every value the domain names has geometry, so every leaf can be evaluated."""
    for name in ("handoff", "pouring", "cleaning"):
        p = problem(name)
        for c in _all_leaves(p.domain):
            for t in c.lifted_types(p.domain):
                c = c.with_value(t, {"angle": 20.0, "distance": 0.2, "speed": 0.5}[t])
            model = p.model(c)
            assert isinstance(model.holds_at(p.q_start, np.zeros(7)), bool), c.key


def _all_leaves(domain):
    from parsec_tui.core.domain import Constraint

    return [Constraint(fn, tuple(args)) for fn in domain.functions
            for args in itertools.product(*(domain.types[t].values for t in fn.params))]


def test_tabulated_distances_equal_pair_queries(problem):
    """Grounding reads distances from one all-pairs query per state; they must match the per-pair path."""
    p = problem("cleaning")
    w = p.world
    q = p.demo_q[0][1]
    w.tabulate_distances([q])
    table = w._tables[q.tobytes()]
    for a, b in [("arm", "alex"), ("gripper", "alex_hands"), ("cup", "table"), ("elbow", "laptop"), ("arm", "cup")]:
        assert w._from_table(table, a, b) == pytest.approx(w._query_pair(a, b, q), abs=1e-9), (a, b)


def test_a_thing_is_no_distance_from_itself(problem):
    p = problem("handoff")
    model = p.model(constraint("handoff", "min_distance(cup, cup, distance)", distance=0.1))
    assert model.measure(p.q_start) == 0.0 and not model.holds_at(p.q_start)

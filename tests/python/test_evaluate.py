"""arena.evaluate: a trajectory of one's own, scored as the planner scores its front."""

import numpy as np
import pytest

import arena


def test_a_front_member_evaluates_to_its_own_objectives_and_metrics(example, environment, python_plan):
    for member in python_plan.front[:: max(1, len(python_plan.front) // 5)]:
        e = arena.evaluate(example, member, environment=environment)
        np.testing.assert_array_equal(e.objectives, member.objectives)
        assert e.metrics.to_dict() == member.metrics.to_dict()
        assert e.feasible and e.constraints_met and e.passes_dense_check
        assert e.collision_violation == 0 and e.acceleration_violation == 0
        # The same from its control points alone.
        again = arena.evaluate(example, member.control_points, environment=environment)
        np.testing.assert_array_equal(again.objectives, member.objectives)


def test_a_straight_line_through_the_scene_collides(example, environment):
    a, b = example.start.position, example.goal.position
    rows = [np.r_[a + (b - a) * k / 8, 0.0 if k in (0, 8) else 1.5, 1.0] for k in range(9)]
    e = arena.evaluate(example, np.array(rows), environment=environment)
    assert not e.feasible and not e.constraints_met and not e.passes_dense_check
    assert e.collision_violation > 0 and not e.metrics.collision_free
    assert e.min_clearance < example.robot_radius
    # Its time objective is the time rule's duration on N_nurbs samples; the dense check's length is the
    # polyline of its dense samples: nearly the chord, the control polygon being straight.
    trajectory = arena.Trajectory(np.array(rows))
    assert e.objectives[0] == pytest.approx(trajectory.sample(example.planner.samples).t[-1], rel=1e-12)
    assert e.metrics.length_m == pytest.approx(np.linalg.norm(b - a), rel=1e-9)


def test_a_member_lifted_by_a_metre_is_scored_anew(example, environment, python_plan):
    member = python_plan.selected_trajectory
    points = member.control_points
    points[1:-1, 2] += 1.0
    e = arena.evaluate(example, arena.Trajectory(points), environment=environment)
    assert not np.array_equal(e.objectives, member.objectives)
    lifted = arena.Trajectory(points)
    assert e.objectives[0] == pytest.approx(lifted.sample(example.planner.samples).t[-1], rel=1e-12)
    # The dense check's duration and length are the time rule's and the chords' over 2000 samples (it adds the
    # knots to its rows).
    dense = lifted.sample(2000)
    assert e.metrics.duration_s == pytest.approx(dense.t[-1], rel=1e-6)
    assert e.metrics.length_m == pytest.approx(np.linalg.norm(np.diff(dense.position, axis=0), axis=1).sum(), rel=1e-6)
    assert e.metrics.max_speed_mps == pytest.approx(dense.speed.max(), rel=1e-6)


def test_other_knots_are_refused(example, environment, python_plan):
    nurbs = python_plan.front[0].nurbs
    knots = nurbs.knots.copy()
    inner = slice(nurbs.degree + 1, len(knots) - nurbs.degree - 1)
    knots[inner] = knots[inner] ** 1.5  # still increasing in [0, 1]
    bent = arena.Trajectory(nurbs.control_points, nurbs.degree, list(knots))
    with pytest.raises(ValueError, match="trajectory.knots: the objectives are defined on the clamped uniform"):
        arena.evaluate(example, bent, environment=environment)

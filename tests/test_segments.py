"""ruckig segments stored as phase arrays: sampling agrees with ruckig, position extrema are exact."""

import numpy as np
import pytest
import ruckig

from swivel.trajectories.limits import KinematicLimits
from swivel.trajectories.segments import PositionLimitError, Segment, SegmentPlanner, evaluate, position_range


def _limits(dof=2, lower=-10.0, upper=10.0):
    return KinematicLimits(
        lower=np.full(dof, lower),
        upper=np.full(dof, upper),
        velocity=np.full(dof, 1.5),
        acceleration=np.full(dof, 5.0),
        jerk=np.full(dof, 50.0),
        names=tuple(f"j{i}" for i in range(dof)),
    )


def _state(*values):
    return tuple(np.array(v, dtype=float) for v in values)


def test_evaluate_matches_ruckig_at_time():
    limits = _limits()
    start, target = _state([0, 0.2], [0.5, -0.3], [1.0, 0.0]), _state([1.0, -0.4], [0.8, 0.0], [0.0, 0.5])
    segment = SegmentPlanner(limits).segment(start, target)
    reference = ruckig.Trajectory(2)
    given = ruckig.InputParameter(2)
    given.current_position, given.current_velocity, given.current_acceleration = (s.tolist() for s in start)
    given.target_position, given.target_velocity, given.target_acceleration = (s.tolist() for s in target)
    given.max_velocity, given.max_acceleration, given.max_jerk = [1.5] * 2, [5.0] * 2, [50.0] * 2
    ruckig.Ruckig(2).calculate(given, reference)
    assert abs(reference.duration - segment.duration) < 1e-12
    times = np.linspace(0, segment.duration, 101)
    p, v, a, _ = evaluate(segment, times)
    for k, t in enumerate(times):
        rp, rv, ra = reference.at_time(t)
        np.testing.assert_allclose([p[k], v[k], a[k]], [rp, rv, ra], atol=1e-9)
    np.testing.assert_allclose(p[-1], target[0], atol=1e-12)
    np.testing.assert_allclose(v[-1], target[1], atol=1e-9)


def test_position_range_finds_the_turning_point_in_a_zero_jerk_phase():
    # Moving up at 1 rad/s while decelerating at 3 rad/s^2 (zero jerk): the turning point lies mid-phase.
    durations = np.array([[0.5, 0, 0, 0, 0, 0, 0]])
    segment = Segment(
        duration=0.5,
        phase_start=np.cumsum(durations, axis=1) - durations,
        jerk=np.zeros((1, 7)),
        position=np.array([[0.0] + [0.5 - 3 * 0.25 / 2] * 6]),
        velocity=np.array([[1.0, -0.5, -0.5, -0.5, -0.5, -0.5, -0.5]]),
        acceleration=np.full((1, 7), -3.0),
    )
    low, high = position_range(segment, durations, np.array([0.125]))
    assert abs(high[0] - 1 / 6) < 1e-12  # v^2 / (2 |a|)
    assert low[0] == 0.0  # the start; the end is at 0.125


def test_segment_reports_the_joint_that_leaves_its_limits():
    planner = SegmentPlanner(_limits(dof=2, lower=-1.0, upper=1.0))
    with pytest.raises(PositionLimitError) as error:
        planner.segment(_state([0.95, 0.0], [1.4, 0.0], [0.0, 0.0]), _state([0.0, 0.1], [0.0, 0.0], [0.0, 0.0]))
    assert error.value.joints == [0]


def test_duration_is_infinite_when_the_motion_must_leave_the_position_limits():
    limits = _limits(dof=1, lower=-1.0, upper=1.0)
    planner = SegmentPlanner(limits)
    # Leaving 0.95 at 1.4 rad/s toward the limit: stopping takes more than 0.05 rad.
    start, target = _state([0.95], [1.4], [0.0]), _state([0.0], [0.0], [0.0])
    assert planner.duration(start, target) == float("inf")
    assert np.isfinite(planner.duration(_state([0.95], [-1.4], [0.0]), target))

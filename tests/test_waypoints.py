"""Multi-waypoint jerk-limited planning: exact pass-through, limits everywhere, shorter than stop-and-go."""

import numpy as np
import pytest
import ruckig
from hypothesis import given, settings
from hypothesis import strategies as st

from swivel import InvalidInputError, load_model
from swivel.trajectories import limits_for, plan_waypoints, sample_joint_trajectory
from swivel.trajectories.samples import check_limits
from swivel.trajectories.sampling_kernel import position_range_phases
from swivel.trajectories.segments import JERK_PHASES
from swivel.trajectories.waypoint_search import JointTimes, StateSearch, descend, phase_range

IIWA = load_model("kuka-iiwa14")
LIMITS = limits_for(IIWA, np.radians([85, 85, 100, 75, 130, 135, 135]), [5.0] * 7, [50.0] * 7)


def _dense(trajectory):
    return sample_joint_trajectory(trajectory, 2000.0)


@settings(max_examples=15, deadline=None)
@given(st.integers(0, 2**31 - 1), st.integers(2, 6))
def test_random_waypoints_pass_exactly_and_respect_every_limit(seed, count):
    rng = np.random.default_rng(seed)
    waypoints = rng.uniform(IIWA.lower, IIWA.upper, size=(count, 7))
    trajectory = plan_waypoints(waypoints, LIMITS)
    samples = _dense(trajectory)  # raises if any sample leaves a limit
    at = np.searchsorted(samples.t, trajectory.waypoint_times)
    np.testing.assert_allclose(samples.t[at], trajectory.waypoint_times, atol=0)
    np.testing.assert_allclose(samples.q[at], waypoints, atol=1e-9)
    assert trajectory.duration <= trajectory.stop_and_go_duration + 1e-9
    # the reported derivatives are those of the positions
    np.testing.assert_allclose(np.gradient(samples.q, samples.t, axis=0)[1:-1], samples.qd[1:-1], atol=5e-3)


def test_pass_through_is_shorter_than_stopping_when_the_joints_keep_their_direction():
    waypoints = np.linspace(np.full(7, -0.8), np.full(7, 0.8), 5)
    trajectory = plan_waypoints(waypoints, LIMITS)
    assert trajectory.duration < 0.8 * trajectory.stop_and_go_duration
    assert np.all(np.abs(trajectory.waypoint_velocity[1:-1]) > 0.1)
    stop_and_go = plan_waypoints(waypoints, LIMITS, optimise=False)
    assert stop_and_go.duration == pytest.approx(trajectory.stop_and_go_duration)
    np.testing.assert_array_equal(stop_and_go.waypoint_velocity, 0)


def test_waypoints_next_to_the_position_limits_stay_inside_them():
    upper = IIWA.upper - 1e-3
    waypoints = np.array([np.zeros(7), upper, upper * 0.2, upper, np.zeros(7)])
    samples = _dense(plan_waypoints(waypoints, LIMITS))
    assert np.all(samples.q <= IIWA.upper + 1e-9)


def test_start_and_target_states_are_honoured():
    v0, v1 = np.full(7, 0.3), np.full(7, -0.2)
    trajectory = plan_waypoints([np.zeros(7), np.full(7, 0.5)], LIMITS, start_velocity=v0, target_velocity=v1)
    samples = _dense(trajectory)
    np.testing.assert_allclose(samples.qd[0], v0, atol=1e-9)
    np.testing.assert_allclose(samples.qd[-1], v1, atol=1e-9)


def test_bad_waypoints_and_limits_name_the_culprit():
    waypoints = np.zeros((3, 7))
    waypoints[2, 3] = 3.0
    with pytest.raises(InvalidInputError, match=r"waypoint 2: joint 4 \(A4\) = 3 rad lies outside"):
        plan_waypoints(waypoints, LIMITS)
    with pytest.raises(InvalidInputError, match=r"limits.jerk\[2\] \(A3\) must be positive and finite"):
        limits_for(IIWA, None, [5.0] * 7, [50, 50, 0, 50, 50, 50, 50])
    with pytest.raises(InvalidInputError, match=r"limits\.velocity is required"):
        limits_for(load_model("human-arm-left"), None, [5.0] * 7, [50.0] * 7)
    with pytest.raises(InvalidInputError, match="start_velocity"):
        plan_waypoints(np.zeros((2, 7)), LIMITS, start_velocity=[9.0] * 7)


def test_check_limits_reports_a_violation():
    samples = _dense(plan_waypoints([np.zeros(7), np.full(7, 0.5)], LIMITS))
    samples.qd[5, 2] = 2 * LIMITS.velocity[2]
    with pytest.raises(Exception, match="velocity limit of joint 3"):
        check_limits(samples, LIMITS)


def test_a_spent_search_budget_still_gives_a_valid_trajectory():
    waypoints = np.random.default_rng(7).uniform(IIWA.lower, IIWA.upper, size=(200, 7))
    trajectory = plan_waypoints(waypoints, LIMITS, search_time=0.0)  # no improvement step at all
    samples = sample_joint_trajectory(trajectory, 50.0)
    np.testing.assert_allclose(samples.q[np.searchsorted(samples.t, trajectory.waypoint_times)], waypoints, atol=1e-9)
    assert trajectory.duration <= trajectory.stop_and_go_duration + 1e-9


def test_sample_count_is_capped():
    slow = limits_for(IIWA, [0.01] * 7, [5.0] * 7, [50.0] * 7)
    trajectory = plan_waypoints([np.zeros(7), np.full(7, 2.0)], slow)  # 200 s
    with pytest.raises(InvalidInputError, match="more than the cap of 500000: lower sample_rate"):
        sample_joint_trajectory(trajectory, 10_000.0)


def test_a_requested_duration_stretches_the_plan_and_keeps_every_limit():
    waypoints = np.random.default_rng(3).uniform(IIWA.lower, IIWA.upper, size=(5, 7))
    fastest = plan_waypoints(waypoints, LIMITS)
    slow = plan_waypoints(waypoints, LIMITS, duration=1.7 * fastest.duration)
    assert slow.duration == pytest.approx(1.7 * fastest.duration, rel=1e-12)
    assert slow.minimum_duration == pytest.approx(fastest.duration)
    samples = _dense(slow)  # raises if any sample leaves a limit
    np.testing.assert_allclose(samples.q[np.searchsorted(samples.t, slow.waypoint_times)], waypoints, atol=1e-9)
    np.testing.assert_allclose(slow.waypoint_times, 1.7 * fastest.waypoint_times, rtol=1e-12)
    # the same path, slower: peak velocity / 1.7, acceleration / 1.7^2
    fast_samples = _dense(fastest)
    assert np.abs(samples.qd).max() == pytest.approx(np.abs(fast_samples.qd).max() / 1.7, rel=1e-3)
    assert np.abs(samples.qdd).max() == pytest.approx(np.abs(fast_samples.qdd).max() / 1.7**2, rel=1e-3)
    np.testing.assert_allclose(samples.qd[[0, -1]], 0, atol=1e-12)


def test_a_duration_below_the_minimum_is_refused_with_the_minimum():
    waypoints = np.linspace(np.full(7, -0.5), np.full(7, 0.5), 3)
    minimum = plan_waypoints(waypoints, LIMITS).duration
    with pytest.raises(InvalidInputError, match=rf"shorter than the minimum {minimum:.6g} s"):
        plan_waypoints(waypoints, LIMITS, duration=0.9 * minimum)
    assert plan_waypoints(waypoints, LIMITS, duration=minimum).duration == pytest.approx(minimum)


def test_a_duration_with_moving_end_states_keeps_them():
    waypoints = np.linspace(np.zeros(7), np.full(7, 0.8), 3)
    v0 = np.full(7, 0.2)
    fastest = plan_waypoints(waypoints, LIMITS, start_velocity=v0)
    slow = plan_waypoints(waypoints, LIMITS, start_velocity=v0, duration=1.3 * fastest.duration)
    assert slow.duration == pytest.approx(1.3 * fastest.duration, rel=1e-9)
    samples = _dense(slow)
    np.testing.assert_allclose(samples.qd[0], v0, atol=1e-9)
    np.testing.assert_allclose(samples.q[np.searchsorted(samples.t, slow.waypoint_times)], waypoints, atol=1e-9)


def test_a_deadline_stops_the_search():
    from swivel.deadline import Deadline
    from swivel.errors import DeadlineExceeded

    deadline = Deadline(None)
    deadline.cancel()
    with pytest.raises(DeadlineExceeded):
        plan_waypoints(np.random.default_rng(1).uniform(IIWA.lower, IIWA.upper, size=(6, 7)), LIMITS, deadline=deadline)


@settings(max_examples=40, deadline=None)
@given(st.integers(0, 2**31 - 1))
def test_the_search_s_scalar_position_range_equals_the_compiled_one(seed):
    """phase_range (the search's per-profile exact extrema) against the kernel the segments are checked with."""
    rng = np.random.default_rng(seed)
    times = JointTimes(LIMITS, 1)
    velocity, acceleration = rng.uniform(-0.6, 0.6, 2) * LIMITS.velocity[0], rng.uniform(-1, 1, 2)
    times.load(0, 0, (0.0, velocity[0], acceleration[0]), (rng.uniform(-1, 1), velocity[1], acceleration[1]))
    if times(0, 0) == np.inf:
        return
    profile = times._trajectory.profiles[0][0]
    durations = np.array([profile.t])
    low, high = np.empty(1), np.empty(1)
    phases = [np.array([values[:JERK_PHASES]]) for values in (profile.p, profile.v, profile.a)]
    start = np.cumsum(durations, axis=1) - durations
    position_range_phases(start, durations, np.array([profile.j]), *phases, np.array([profile.p[-1]]), low, high)
    np.testing.assert_allclose(phase_range(profile.t, profile.j, profile.p, profile.v, profile.a), [low[0], high[0]])


def test_a_pass_through_state_ruckig_would_refuse_is_rejected_without_asking_it():
    """A state (v, a) was reached from v - a|a|/(2 j) at zero acceleration: beyond the velocity limit ruckig
    raises for the segment ending there (the search screens it first); forwards, v + a|a|/(2 j) must hold."""
    points = np.stack([IIWA.lower * 0.5, np.zeros(7), IIWA.upper * 0.5])
    search = StateSearch(JointTimes(LIMITS, 2), LIMITS, points, np.zeros((3, 7)), np.zeros((3, 7)))
    v_max, acceleration = LIMITS.velocity[0], 2.0
    drift = acceleration**2 / (2 * LIMITS.jerk[0])
    search.states[1][0][1], search.states[2][0][1] = -v_max + drift / 2, acceleration  # only backwards beyond
    assert not search.holds_velocity(1, 0)
    search.times.load(0, 0, (points[0, 0], 0.0, 0.0), (points[1, 0], -v_max + drift / 2, acceleration))
    with pytest.raises(ruckig.RuckigError):
        search.times._ruckig.calculate(search.times.inputs[0][0], search.times._trajectory)
    search.states[1][0][1] = v_max - drift  # forwards exactly at the limit, backwards inside
    assert search.holds_velocity(1, 0)
    search.states[1][0][1] = v_max - drift / 2  # forwards beyond: a braking phase
    assert not search.holds_velocity(1, 0)


def test_refreshed_rows_equal_a_table_built_from_scratch():
    rng = np.random.default_rng(7)
    points = rng.uniform(IIWA.lower, IIWA.upper, size=(5, 7))
    velocity = np.zeros((5, 7))
    velocity[1:-1] = 0.2 * np.sign(rng.normal(size=(3, 7))) * LIMITS.velocity
    times = JointTimes(LIMITS, 4)
    search = StateSearch(times, LIMITS, points, velocity, np.zeros((5, 7)))
    descend(search, set())
    search.freeze(2, 3)
    search.exact.add(1)
    search.refresh({1, 2})
    fresh = StateSearch(JointTimes(LIMITS, 4), LIMITS, points, search.velocity, search.acceleration, {1})
    assert search.table == fresh.table

"""Cartesian paths: exact IK at every sample, the hand on the path, continuous branch and phi, limits."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from swivel import PathError, forward_kinematics, load_model
from swivel.kinematics.rotations import rotation_angle
from swivel.trajectories import CartesianLimits, PhiPolicy, limits_for, plan_cartesian
from swivel.trajectories.path import pose_path

ARM = load_model("human-arm-left")
LIMITS = limits_for(ARM, [2.0] * 7, [10.0] * 7, [100.0] * 7)
Q_START = np.radians([56, 87, -47, 107, -15, -3, 11])  # the test lines stay in reach and inside the limits
START = forward_kinematics(ARM, Q_START)


def _line(offset):
    end = START.pose[0].copy()
    end[:3, 3] += offset
    return np.stack([START.pose[0], end])


def _check(trajectory, model=ARM):
    fk = forward_kinematics(model, trajectory.samples.q)
    np.testing.assert_allclose(fk.pose[:, :3, 3], trajectory.hand_poses[:, :3, 3], atol=1e-9)
    assert rotation_angle(fk.pose[:, :3, :3], trajectory.hand_poses[:, :3, :3]).max() < 1e-9
    np.testing.assert_allclose(fk.phi, trajectory.phi, atol=1e-7)
    # continuous: no joint moves more per sample than its velocity limit allows
    steps = np.abs(np.diff(trajectory.samples.q, axis=0))
    dt = np.diff(trajectory.samples.t)[:, None]
    assert np.all(steps <= LIMITS.velocity * dt * 1.01 + 1e-9)


@pytest.mark.parametrize(
    "policy",
    [
        PhiPolicy("closest_q"),
        PhiPolicy("max_margin"),
        PhiPolicy("fixed", phi=float(START.phi[0])),
        PhiPolicy("interpolate", phis=(float(START.phi[0]), float(START.phi[0]) - 0.3)),
    ],
    ids=lambda p: p.kind,
)
def test_line_every_policy(policy):
    poses = _line([0.0, 0.15, -0.1])
    trajectory = plan_cartesian(ARM, poses, LIMITS, phi_policy=policy, q0=Q_START, sample_rate=500)
    _check(trajectory)
    # hand on the straight line between the two poses
    p0, p1 = poses[:, :3, 3]
    hand = trajectory.hand_poses[:, :3, 3]
    direction = (p1 - p0) / np.linalg.norm(p1 - p0)
    off_line = (hand - p0) - np.outer((hand - p0) @ direction, direction)
    assert np.abs(off_line).max() < 1e-9
    np.testing.assert_allclose(hand[[0, -1]], [p0, p1], atol=1e-12)
    assert trajectory.samples.qd[[0, -1]] == pytest.approx(0, abs=1e-9)
    if policy.kind == "fixed":
        np.testing.assert_allclose(trajectory.phi, policy.phi, atol=1e-9)
    if policy.kind == "interpolate":
        np.testing.assert_allclose(trajectory.phi[[0, -1]], policy.phis, atol=1e-9)
    if policy.kind == "closest_q":
        np.testing.assert_allclose(trajectory.samples.q[0], Q_START, atol=1e-3)


def test_linear_stops_at_each_pose_and_none_passes_through():
    square = _line([0.0, 0.1, 0.0])
    corner = square[1].copy()
    corner[:3, 3] += [0.0, 0.0, -0.1]
    poses = np.concatenate([square, corner[None]])
    linear = plan_cartesian(ARM, poses, LIMITS, q0=Q_START, sample_rate=200)
    _check(linear)
    at = np.searchsorted(linear.samples.t, linear.waypoint_times)
    assert np.abs(linear.samples.qd[at]).max() < 1e-9
    # a dense arc as given: one motion, no stop at the listed poses
    angles = np.linspace(0, np.pi / 2, 40)
    arc = np.repeat(START.pose[:1], angles.size, axis=0)
    arc[:, 1, 3] += 0.08 * np.sin(angles)
    arc[:, 2, 3] += 0.08 * (np.cos(angles) - 1)
    dense = plan_cartesian(ARM, arc, LIMITS, interpolation="none", q0=Q_START, sample_rate=200)
    _check(dense)
    at = np.searchsorted(dense.samples.t, dense.waypoint_times[1:-1])
    assert np.all(np.abs(dense.samples.qd[at]).max(axis=1) > 1e-3)
    np.testing.assert_allclose(dense.hand_poses[at, :3, 3], arc[1:-1, :3, 3], atol=1e-6)


def test_cartesian_speed_limit_is_respected():
    poses = _line([0.0, 0.15, 0.0])
    trajectory = plan_cartesian(
        ARM,
        poses,
        limits_for(ARM, [10.0] * 7, [50.0] * 7, [500.0] * 7),
        q0=Q_START,
        cartesian_limits=CartesianLimits(speed=0.05),
        sample_rate=1000,
    )
    hand = trajectory.hand_poses[:, :3, 3]
    speed = np.linalg.norm(np.diff(hand, axis=0), axis=1) / np.diff(trajectory.samples.t)
    assert speed.max() <= 0.05 * (1 + 1e-3)
    assert speed.max() > 0.03  # and it is not absurdly slow


def test_unreachable_path_says_where():
    # the seed chain has no joint limits, so the straight line outward fails by reach alone
    seed = load_model("human-arm-seed")
    start = forward_kinematics(seed, Q_START)
    end = start.pose[0].copy()
    end[:3, 3] += 0.6 * start.hand[0] / np.linalg.norm(start.hand[0])
    seed_limits = limits_for(seed, [2.0] * 7, [10.0] * 7, [100.0] * 7)
    with pytest.raises(PathError, match="out of reach") as error:
        plan_cartesian(seed, np.stack([start.pose[0], end]), seed_limits, q0=Q_START)
    assert 0 < error.value.fraction < 1
    assert np.linalg.norm(np.array(error.value.pose)[:3, 3]) > 0.5


def test_repeated_pose_is_rejected():
    with pytest.raises(Exception, match="poses 0 and 1 are the same"):
        pose_path(np.stack([START.pose[0], START.pose[0]]))


@settings(max_examples=12, deadline=None)
@given(
    st.sampled_from(["human-arm-left", "kuka-iiwa14"]),
    st.integers(0, 2**31 - 1),
    st.sampled_from(["closest_q", "max_margin", "fixed"]),
    st.sampled_from(["linear", "none"]),
)
def test_random_paths_are_followed_exactly_or_refused_with_a_place(model_id, seed, kind, interpolation):
    model = load_model(model_id)
    limits = limits_for(model, [2.0] * 7, [10.0] * 7, [100.0] * 7)
    rng = np.random.default_rng(seed)
    q0 = rng.uniform(model.lower + 0.15 * (model.upper - model.lower), model.upper - 0.15 * (model.upper - model.lower))
    start = forward_kinematics(model, q0)
    end = start.pose[0].copy()
    end[:3, 3] += rng.normal(size=3) * 0.05
    policy = PhiPolicy(kind, phi=float(start.phi[0])) if kind == "fixed" else PhiPolicy(kind)
    try:
        trajectory = plan_cartesian(
            model, np.stack([start.pose[0], end]), limits, interpolation, policy, q0=q0, sample_rate=200
        )
    except PathError as error:
        assert 0.0 <= error.fraction <= 1.0 and np.array(error.pose).shape == (4, 4)
        return
    fk = forward_kinematics(model, trajectory.samples.q)
    np.testing.assert_allclose(fk.pose, trajectory.hand_poses, atol=1e-9)
    assert np.all((trajectory.samples.q >= model.lower - 1e-9) & (trajectory.samples.q <= model.upper + 1e-9))
    np.testing.assert_allclose(trajectory.hand_poses[[0, -1]], [start.pose[0], end], atol=1e-9)


def test_a_wrist_gimbal_crossing_is_followed_continuously():
    # theta6 from +0.3 to -0.3 rad: the configuration's wrist-branch label flips at theta6 = 0, its joints do not.
    iiwa = load_model("kuka-iiwa14")
    q_start = np.array([0.3, 0.7, 0.2, -1.3, 0.4, 0.3, 0.2])
    q_end = q_start.copy()
    q_end[5] = -0.3
    poses = forward_kinematics(iiwa, np.stack([q_start, q_end])).pose
    limits = limits_for(iiwa, None, [5.0] * 7, [50.0] * 7)
    trajectory = plan_cartesian(iiwa, poses, limits, phi_policy=PhiPolicy("closest_q"), q0=q_start, sample_rate=500)
    q = trajectory.samples.q
    np.testing.assert_allclose(q[0], q_start, atol=1e-6)
    np.testing.assert_allclose(q[-1], q_end, atol=1e-2)  # the same wrist flip; phi may differ slightly
    assert q[:, 5].max() > 0.29 and q[:, 5].min() < -0.29
    assert np.all(np.abs(np.diff(q, axis=0)) <= limits.velocity * np.diff(trajectory.samples.t)[:, None] * 1.01 + 1e-9)
    np.testing.assert_allclose(forward_kinematics(iiwa, q).pose, trajectory.hand_poses, atol=1e-9)


def _crawl_case():
    """A 0.22 m line with 34 degrees of re-orientation (issue 16's crawl case, on the human arm)."""
    from scipy.spatial.transform import Rotation

    end = START.pose[0].copy()
    end[:3, 3] += 0.22 * np.array([0.0, 0.2, -0.09]) / np.linalg.norm([0.0, 0.2, -0.09])
    end[:3, :3] = Rotation.from_rotvec(np.radians(34) * np.array([0.0, 0.0, 1.0])).as_matrix() @ end[:3, :3]
    return np.stack([START.pose[0], end])


def test_a_time_optimal_path_never_crawls_and_its_acceleration_is_continuous():
    trajectory = plan_cartesian(
        ARM, _crawl_case(), LIMITS, q0=Q_START, cartesian_limits=CartesianLimits(speed=0.5), sample_rate=1000
    )
    samples = trajectory.samples
    # jerk bound between every pair of samples: no saw-tooth, no jump of acceleration anywhere
    step = np.abs(np.diff(samples.qdd, axis=0)) / np.diff(samples.t)[:, None]
    assert np.all(step <= LIMITS.jerk * (1 + 1e-6))
    # time-optimal: at every instant some limit is well used (the subsection scheme had 1.6 s below 8%)
    usage = np.max(
        [
            np.abs(samples.qd / LIMITS.velocity).max(axis=1),
            np.abs(samples.qdd / LIMITS.acceleration).max(axis=1),
            np.abs(samples.qddd / LIMITS.jerk).max(axis=1),
            trajectory.hand_speed / 0.5,
        ],
        axis=0,
    )
    assert np.all(usage >= 0.5)
    assert trajectory.hand_speed.max() <= 0.5 * (1 + 1e-9)


@settings(max_examples=5, deadline=None)
@given(st.integers(0, 2**31 - 1), st.floats(0.05, 0.25), st.floats(0.0, 0.6))
def test_random_lines_keep_every_limit_with_continuous_acceleration(seed, length, rotation):
    from scipy.spatial.transform import Rotation

    from swivel.trajectories.samples import check_limits

    rng = np.random.default_rng(seed)
    end = START.pose[0].copy()
    direction = rng.normal(size=3)
    end[:3, 3] += length * direction / np.linalg.norm(direction)
    turn = Rotation.from_rotvec(rotation * Rotation.random(random_state=seed).as_rotvec())
    end[:3, :3] = turn.as_matrix() @ end[:3, :3]
    try:
        trajectory = plan_cartesian(ARM, np.stack([START.pose[0], end]), LIMITS, q0=Q_START, sample_rate=500)
    except PathError:
        return
    check_limits(trajectory.samples, LIMITS)
    step = np.abs(np.diff(trajectory.samples.qdd, axis=0)) / np.diff(trajectory.samples.t)[:, None]
    assert np.all(step <= LIMITS.jerk * (1 + 1e-6))
    np.testing.assert_allclose(trajectory.samples.qd[[0, -1]], 0, atol=1e-9)
    fk = forward_kinematics(ARM, trajectory.samples.q)
    np.testing.assert_allclose(fk.pose[:, :3, 3], trajectory.hand_poses[:, :3, 3], atol=1e-9)
    # (no per-sample continuity check here: a line passing within a grid step of a wrist gimbal has a joint
    # turn sharper than the 0.5 mm grid resolves; see the README's limitations)

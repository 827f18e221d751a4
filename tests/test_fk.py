"""Forward kinematics: the seed's example poses (digest 2.7, with the pose-16 fix), batches, points."""

import numpy as np
import pytest

from swivel import InvalidInputError, forward_kinematics, seed_arm
from tests.conftest import BUILTIN_IDS

L1, L2, L3 = 1.0, 0.1, 0.01  # distinct orders of magnitude so that no terms cancel
L = L1 + L2 + L3

# (non-zero joint angles in deg by joint number, R rows, p): digest section 2.7 and test case B.
SEED_POSES = [
    ({}, [(1, 0, 0), (0, -1, 0), (0, 0, -1)], (0, 0, -L)),
    ({2: 180}, [(-1, 0, 0), (0, -1, 0), (0, 0, 1)], (0, 0, L)),
    ({2: 90}, [(0, 0, 1), (0, -1, 0), (1, 0, 0)], (L, 0, 0)),
    ({4: 90}, [(0, 0, 1), (0, -1, 0), (1, 0, 0)], (L2 + L3, 0, -L1)),
    ({1: 90, 2: 90, 3: 90, 4: 90}, [(0, 0, 1), (-1, 0, 0), (0, -1, 0)], (L2 + L3, L1, 0)),
    ({1: 90, 2: 90, 3: 90}, [(1, 0, 0), (0, 0, 1), (0, -1, 0)], (0, L, 0)),
    ({1: 90, 2: 90}, [(0, 1, 0), (0, 0, 1), (1, 0, 0)], (0, L, 0)),
    ({1: 90}, [(0, 1, 0), (1, 0, 0), (0, 0, -1)], (0, 0, -L)),
    ({1: 90, 4: 90}, [(0, 1, 0), (0, 0, 1), (1, 0, 0)], (0, L2 + L3, -L1)),
    ({1: 90, 3: 90}, [(1, 0, 0), (0, -1, 0), (0, 0, -1)], (0, 0, -L)),
    ({2: 90, 4: 90}, [(-1, 0, 0), (0, -1, 0), (0, 0, 1)], (L1, 0, L2 + L3)),
    ({3: 90}, [(0, -1, 0), (-1, 0, 0), (0, 0, -1)], (0, 0, -L)),
    ({2: 90, 3: 90}, [(0, 0, 1), (-1, 0, 0), (0, -1, 0)], (L, 0, 0)),
    ({3: 90, 4: 90}, [(0, -1, 0), (0, 0, -1), (1, 0, 0)], (0, -(L2 + L3), -L1)),
    ({2: 90, 3: 90, 4: 90}, [(-1, 0, 0), (0, 0, -1), (0, -1, 0)], (L1, -(L2 + L3), 0)),
    # Right-arm examples (theta1, theta3 negated); pose 16 with the digest's fix p_y = -l1.
    ({1: -90, 2: 90, 3: -90, 4: 90}, [(0, 0, 1), (1, 0, 0), (0, 1, 0)], (L2 + L3, -L1, 0)),
    ({1: -90, 2: 90, 3: -90}, [(1, 0, 0), (0, 0, -1), (0, 1, 0)], (0, -L, 0)),
    ({1: -90, 4: 90}, [(0, -1, 0), (0, 0, -1), (1, 0, 0)], (0, -(L2 + L3), -L1)),
    # Test case B's FK: all seven at 90 deg.
    ({i: 90 for i in range(1, 8)}, [(0, 1, 0), (1, 0, 0), (0, 0, -1)], (L2, L1, -L3)),
]


def _arm():
    return seed_arm(lengths={"upper_arm": L1, "forearm": L2, "hand": L3})  # the thesis's chain and frames


@pytest.mark.parametrize(("angles", "rotation", "position"), SEED_POSES)
def test_seed_example_poses(angles, rotation, position):
    q = np.zeros(7)
    for joint, value in angles.items():
        q[joint - 1] = np.radians(value)
    result = forward_kinematics(_arm(), q)
    np.testing.assert_allclose(result.pose[0, :3, :3], np.array(rotation, float), atol=1e-12)
    np.testing.assert_allclose(result.pose[0, :3, 3], position, atol=1e-12)


def test_points_follow_the_segments():
    arm = _arm()
    rng = np.random.default_rng(1)
    result = forward_kinematics(arm, rng.uniform(-3, 3, (50, 7)))
    np.testing.assert_allclose(result.shoulder, 0.0, atol=1e-15)
    np.testing.assert_allclose(np.linalg.norm(result.elbow - result.shoulder, axis=1), L1, rtol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(result.wrist - result.elbow, axis=1), L2, rtol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(result.hand - result.wrist, axis=1), L3, rtol=1e-12)
    # The hand point is l3 along the hand axis a (the pose's z column) from the wrist: m = p - l3 a.
    np.testing.assert_allclose(result.wrist, result.hand - L3 * result.pose[:, :3, 2], atol=1e-14)


@pytest.mark.parametrize("model_id", BUILTIN_IDS)
def test_batch_equals_single(model_id):
    from swivel import load_model

    model = load_model(model_id)
    rng = np.random.default_rng(2)
    q = rng.uniform(np.maximum(model.lower, -4), np.minimum(model.upper, 4), (20, 7))
    batch = forward_kinematics(model, q)
    for i in range(len(q)):
        single = forward_kinematics(model, q[i])
        np.testing.assert_allclose(single.pose[0], batch.pose[i], atol=1e-15)
        assert single.phi[0] == pytest.approx(batch.phi[i], abs=1e-15)


def test_kuka_is_straight_up_at_zero():
    from swivel import load_model

    for model_id, height in (
        ("kuka-iiwa14", 0.36 + 0.42 + 0.40 + 0.126),
        ("kuka-iiwa7", 0.34 + 0.4 + 0.4 + 0.126),
    ):
        result = forward_kinematics(load_model(model_id), np.zeros(7))
        np.testing.assert_allclose(result.hand[0], [0, 0, height], atol=1e-12)
        assert not result.phi_defined[0]  # straight arm: phi undefined


@pytest.mark.parametrize("bad", [np.zeros(6), np.zeros((2, 8)), [0, 0, 0, np.nan, 0, 0, 0], [np.inf] * 7])
def test_bad_configurations_are_rejected(bad):
    with pytest.raises(InvalidInputError):
        forward_kinematics(_arm(), bad)

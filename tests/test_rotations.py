"""Rotation helpers and the validation of user rotations and poses."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from swivel import InvalidInputError, pose_from_matrix, pose_from_position_quaternion
from swivel.kinematics.pose import poses_from_matrices, poses_from_positions_quaternions
from swivel.kinematics.rotations import matrix_to_quaternion, quaternion_to_matrix

unit_quaternions = (
    st.lists(st.floats(-1, 1), min_size=4, max_size=4)
    .filter(lambda q: np.linalg.norm(q) > 0.1)
    .map(lambda q: np.array(q) / np.linalg.norm(q))
)


@settings(deadline=None)  # the first example may compile the kernel (a cold numba cache)
@given(unit_quaternions)
def test_quaternion_matrix_roundtrip(q):
    r = quaternion_to_matrix(q)
    np.testing.assert_allclose(r.T @ r, np.eye(3), atol=1e-12)
    back = matrix_to_quaternion(r)
    assert back[0] >= 0
    assert min(np.abs(back - q).max(), np.abs(back + q).max()) < 1e-9  # q and -q are the same rotation


def test_pose_from_matrix_projects_small_errors():
    m = np.eye(4)
    m[0, 1] = 1e-7
    pose = pose_from_matrix(m)
    np.testing.assert_allclose(pose[:3, :3].T @ pose[:3, :3], np.eye(3), atol=1e-15)


@pytest.mark.parametrize(
    ("matrix", "message"),
    [
        (np.eye(3), "must be 4x4"),
        (np.diag([1.0, 1.0, 1.0, 2.0]), "last row"),
        (np.diag([1.0, 1.1, 1.0, 1.0]), "not orthonormal"),
        (np.diag([1.0, 1.0, -1.0, 1.0]), "reflection"),
        (np.full((4, 4), np.nan), "non-finite"),
    ],
)
def test_bad_matrices(matrix, message):
    with pytest.raises(InvalidInputError, match=message):
        pose_from_matrix(matrix)


@pytest.mark.parametrize(
    ("position", "quaternion", "message"),
    [
        ([0, 0], [1, 0, 0, 0], "3 components"),
        ([0, 0, np.inf], [1, 0, 0, 0], "non-finite"),
        ([0, 0, 0], [1, 0, 0], "4 components"),
        ([0, 0, 0], [2, 0, 0, 0], "not a unit quaternion"),
    ],
)
def test_bad_position_quaternion(position, quaternion, message):
    with pytest.raises(InvalidInputError, match=message):
        pose_from_position_quaternion(position, quaternion)


@pytest.mark.parametrize(
    ("rotation", "expected"),
    [
        (np.eye(3), [1, 0, 0, 0]),  # Shepperd's trace case
        (np.diag([1.0, -1.0, -1.0]), [0, 1, 0, 0]),  # pi about x: the x case
        (np.diag([-1.0, 1.0, -1.0]), [0, 0, 1, 0]),  # pi about y
        (np.diag([-1.0, -1.0, 1.0]), [0, 0, 0, 1]),  # pi about z
        (quaternion_to_matrix(np.array([-0.5, 0.5, -0.5, 0.5])), [0.5, -0.5, 0.5, -0.5]),  # w >= 0 by sign
    ],
)
def test_matrix_to_quaternion_in_each_of_shepperds_cases(rotation, expected):
    np.testing.assert_allclose(matrix_to_quaternion(rotation), expected, atol=1e-15)
    stacked = matrix_to_quaternion(np.stack([rotation, rotation]).reshape(2, 1, 3, 3))
    assert stacked.shape == (2, 1, 4)
    np.testing.assert_allclose(stacked[1, 0], expected, atol=1e-15)


def test_poses_beyond_ten_thousand_kilometres_are_refused_by_index():
    near, far = np.eye(4), np.eye(4)
    far[1, 3] = -1.5e7
    with pytest.raises(InvalidInputError, match=r"poses\[1\] position \[0.0, -15000000.0, 0.0\] m is beyond 1e\+07 m"):
        poses_from_matrices([near, far])
    with pytest.raises(InvalidInputError, match=r"poses\[1\] position .* is beyond"):
        poses_from_positions_quaternions([[0, 0, 0], [0, 2e7, 0]], [[1, 0, 0, 0]] * 2)
    near[0, 3] = 1e7  # the bound itself is accepted (UTM northings fit)
    assert pose_from_matrix(near)[0, 3] == 1e7

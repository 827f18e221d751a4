"""Helical axes: IHA of known motions (hinge, screw, pure translation, reversals); FHA recovered exactly,
also at phi -> 0 and phi -> pi."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from swivel.errors import InvalidInputError
from swivel.motion import finite_axes, instantaneous_axes
from swivel.motion.helical import angle_step_pairs
from tests.motion_helpers import angle_between, point_line_distance

RATE = 1000.0


def _screw_motion(axis, point, angle, pitch):
    rotation = Rotation.from_rotvec(angle[:, None] * axis).as_matrix()
    translation = point - rotation @ point + (pitch * angle)[:, None] * axis
    return rotation, translation


def test_iha_of_a_screw_is_the_axis_with_speed_pitch_times_omega():
    axis, point = np.array([0.0, 0.6, 0.8]), np.array([0.02, 0.0, 0.0])
    t = np.arange(2000) / RATE
    angle = 0.5 * np.sin(2 * np.pi * 0.7 * t)
    rotation, translation = _screw_motion(axis, point, angle, pitch=0.004)
    result = instantaneous_axes(rotation, translation, RATE, min_speed=0.2)
    ok = result.valid
    assert 0.8 < ok.mean() < 1.0  # reversals (omega -> 0) are masked
    assert angle_between(result.direction[ok], axis).max() < 1e-5
    assert point_line_distance(result.point[ok], point, axis).max() < 1e-6  # O(dt^2) differences
    np.testing.assert_allclose(result.translation[ok] / result.rotation[ok], 0.004, atol=1e-6)  # v = p |omega|
    assert np.isnan(result.point[~ok]).all() and np.isnan(result.direction[~ok]).all()


def test_pure_translation_has_no_axis_and_leaks_no_nan_into_rotation():
    frames = 50
    rotation = np.repeat(np.eye(3)[None], frames, axis=0)
    translation = np.outer(np.arange(frames) / RATE, [0.1, 0, 0])
    result = instantaneous_axes(rotation, translation, RATE)
    assert not result.valid.any() and np.isfinite(result.rotation).all()
    with pytest.raises(InvalidInputError, match="at least 3 frames"):
        instantaneous_axes(rotation[:2], translation[:2], RATE)


@settings(max_examples=40, deadline=None)
@given(
    direction=st.lists(st.floats(-1, 1), min_size=3, max_size=3).filter(lambda v: np.linalg.norm(v) > 0.1),
    offset=st.lists(st.floats(-0.5, 0.5), min_size=3, max_size=3),
    angle=st.one_of(st.floats(1e-3, np.pi - 1e-3), st.just(np.pi - 1e-8)),
    pitch=st.floats(-0.05, 0.05),
)
def test_fha_recovers_axis_point_angle_and_slide(direction, offset, angle, pitch):
    u = np.asarray(direction) / np.linalg.norm(direction)
    s = np.asarray(offset) - (np.asarray(offset) @ u) * u  # the axis point nearest the origin
    rotation = np.stack([np.eye(3), Rotation.from_rotvec(angle * u).as_matrix()])
    translation = np.stack([np.zeros(3), s - rotation[1] @ s + pitch * angle * u])
    fha = finite_axes(rotation, translation, np.array([[0, 1]]))
    assert fha.valid[0]
    assert angle_between(fha.direction[0], u)[0] < 1e-9
    assert fha.rotation[0] == pytest.approx(angle, abs=1e-9)
    np.testing.assert_allclose(fha.point[0], s, atol=1e-9)
    sign = np.sign(fha.direction[0] @ u)
    assert fha.translation[0] == pytest.approx(sign * pitch * angle, abs=1e-9)


def test_fha_below_the_minimum_angle_is_flagged_not_garbage():
    u = np.array([0.0, 0.0, 1.0])
    rotation = np.stack([np.eye(3), Rotation.from_rotvec(1e-8 * u).as_matrix()])
    translation = np.array([[0, 0, 0], [0.01, 0, 0]], dtype=float)
    fha = finite_axes(rotation, translation, np.array([[0, 1]]), min_angle=1e-6)
    assert not fha.valid[0] and np.isnan(fha.point[0]).all()
    assert fha.rotation[0] == pytest.approx(1e-8, rel=1e-6)
    free = finite_axes(rotation, translation, np.array([[0, 1]]), min_angle=0.0)
    assert angle_between(free.direction[0], u)[0] < 1e-7  # the direction itself is still accurate


def test_angle_step_pairs():
    angles = np.radians(np.arange(0, 31, 1.0))
    rotation = Rotation.from_rotvec(angles[:, None] * [0, 0, 1]).as_matrix()
    pairs = angle_step_pairs(rotation, np.radians(5.0) - 1e-9)
    assert pairs.tolist() == [[0, 5], [5, 10], [10, 15], [15, 20], [20, 25], [25, 30]]
    assert angle_step_pairs(rotation, 0.1, step=3)[:2].tolist() == [[0, 3], [1, 4]]

"""Söderkvist-Wedin cluster poses: exact without noise (also near 180 deg and coplanar), det +1, collinear
clusters refused, and a fixed template that averages noise."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from swivel.errors import InvalidInputError
from swivel.motion import fit_poses, template_from
from swivel.motion.cluster import relative_poses

NONCOPLANAR = np.array([[0.03, 0.04, 0.0], [-0.03, 0.04, 0.02], [0.03, -0.04, 0.03], [-0.03, -0.04, -0.01]])
COPLANAR = np.array([[0.03, 0.04, 0.0], [-0.03, 0.04, 0.0], [0.03, -0.04, 0.0], [-0.03, -0.05, 0.0]])


def _apply(rotation, translation, template):
    return np.einsum("fij,mj->fmi", rotation, template) + translation[:, None, :]


@settings(max_examples=40, deadline=None)
@given(
    axis=st.lists(st.floats(-1, 1), min_size=3, max_size=3).filter(lambda v: np.linalg.norm(v) > 0.1),
    angle=st.one_of(st.floats(0, np.pi), st.floats(np.pi - 1e-6, np.pi)),
    translation=st.lists(st.floats(-2, 2), min_size=3, max_size=3),
    coplanar=st.booleans(),
)
def test_noise_free_pose_is_exact(axis, angle, translation, coplanar):
    template = COPLANAR if coplanar else NONCOPLANAR
    rotation = Rotation.from_rotvec(angle * np.asarray(axis) / np.linalg.norm(axis)).as_matrix()[None]
    t = np.asarray(translation)[None]
    poses = fit_poses(template, _apply(rotation, t, template))
    assert np.abs(poses.rotation - rotation).max() < 1e-9
    assert np.abs(poses.translation - t).max() < 1e-9
    assert np.linalg.det(poses.rotation[0]) == pytest.approx(1.0, abs=1e-12)
    assert poses.rms[0] < 1e-12


def test_collinear_and_small_clusters_are_refused():
    line = np.array([[0, 0, 0], [0.01, 0, 0], [0.03, 0, 0.0]])
    with pytest.raises(InvalidInputError, match="collinear"):
        fit_poses(line, line[None])
    with pytest.raises(InvalidInputError, match="at least 3 markers"):
        fit_poses(line[:2], line[None, :2])


def test_mean_template_beats_the_first_frame_under_noise():
    rng = np.random.default_rng(5)
    frames = 400
    rotation = Rotation.from_rotvec(rng.normal(0, 0.5, (frames, 3))).as_matrix()
    translation = rng.normal(0, 0.3, (frames, 3))
    noisy = _apply(rotation, translation, NONCOPLANAR) + rng.normal(0, 5e-4, (frames, 4, 3))
    errors = {}
    for mode in ("first", "mean"):
        template = template_from(noisy, mode)
        poses = fit_poses(template, noisy)
        # the template frame differs from the true one by a constant pose: compare relative rotations
        relative = np.einsum("fji,fjk->fik", poses.rotation[:1], poses.rotation)
        truth = np.einsum("fji,fjk->fik", rotation[:1], rotation)
        errors[mode] = np.degrees(Rotation.from_matrix(relative @ truth.transpose(0, 2, 1)).magnitude()).mean()
    assert errors["mean"] < errors["first"]
    assert poses.rms.mean() < 1e-3


def test_relative_pose_is_the_distal_frame_seen_from_the_proximal():
    rng = np.random.default_rng(2)
    r1, r2 = Rotation.random(5, random_state=rng).as_matrix(), Rotation.random(5, random_state=rng).as_matrix()
    t1, t2 = rng.normal(size=(5, 3)), rng.normal(size=(5, 3))
    p = fit_poses(NONCOPLANAR, _apply(r1, t1, NONCOPLANAR))
    d = fit_poses(NONCOPLANAR, _apply(r2, t2, NONCOPLANAR))
    rotation, translation = relative_poses(p, d)
    for i in range(5):
        t_prox, t_dist = np.eye(4), np.eye(4)
        t_prox[:3, :3], t_prox[:3, 3] = r1[i], t1[i]
        t_dist[:3, :3], t_dist[:3, 3] = r2[i], t2[i]
        expected = np.linalg.inv(t_prox) @ t_dist
        np.testing.assert_allclose(rotation[i], expected[:3, :3], atol=1e-12)
        np.testing.assert_allclose(translation[i], expected[:3, 3], atol=1e-12)

"""Segment frames from landmarks: right-handed orthonormal axes along the documented directions."""

import numpy as np
import pytest

from swivel.errors import InvalidInputError
from swivel.motion import segment_frames
from swivel.motion.frames import PRESETS


def _check(frames):
    r = frames.rotation
    np.testing.assert_allclose(r.transpose(0, 2, 1) @ r, np.broadcast_to(np.eye(3), r.shape), atol=1e-12)
    np.testing.assert_allclose(np.linalg.det(r), 1, atol=1e-12)


def test_leg_shell_frame_of_the_orthosis_study():
    # left leg, lab x anterior, y lateral (for the left leg, medial -> lateral), z up
    med_dis, lat_dis, med_prox = np.array([[0, -0.03, 0.1]]), np.array([[0, 0.03, 0.1]]), np.array([[0, -0.03, 0.3]])
    frames = segment_frames("midpoint", {"first": med_dis, "second": lat_dis, "third": med_prox})
    _check(frames)
    np.testing.assert_allclose(frames.rotation[0], np.eye(3), atol=1e-12)  # u anterior, v lateral, w up
    np.testing.assert_allclose(frames.origin[0], [0, 0, 0.1])


def test_bone_frames_of_the_subtalar_study():
    frames = segment_frames("origin-axis", {"origin": [0, 0, 0], "x_point": [0.02, 0, 0], "aux": [0, 0.01, 0]})
    _check(frames)
    # x = AstrAM - AstrAL, y = x cross (aux - origin) = +z of the lab, z = x cross y = -y of the lab
    np.testing.assert_allclose(frames.rotation[0], [[1, 0, 0], [0, 0, -1], [0, 1, 0]], atol=1e-12)


def test_isb_presets_point_where_wu_2005_says():
    # lab: X forward, Y up, Z right
    thorax = segment_frames(
        "isb-thorax",
        {"IJ": [0.05, 0.0, 0], "C7": [-0.07, 0.05, 0], "PX": [0.08, -0.2, 0], "T8": [-0.1, -0.15, 0]},
    )
    _check(thorax)
    x, y, z = thorax.rotation[0].T
    assert x[0] > 0.9 and y[1] > 0.9 and z[2] > 0.99
    humerus = segment_frames("isb-humerus-right", {"GH": [0, 0, 0], "EL": [0, -0.3, 0.03], "EM": [0, -0.3, -0.03]})
    _check(humerus)
    x, y, z = humerus.rotation[0].T
    np.testing.assert_allclose([x, y, z], np.eye(3), atol=1e-12)


def test_degenerate_landmarks_and_unknown_presets():
    with pytest.raises(InvalidInputError, match="collinear"):
        segment_frames("midpoint", {"first": [0, 0, 0], "second": [1, 0, 0], "third": [2, 0, 0]})
    with pytest.raises(InvalidInputError, match="unknown frame preset"):
        segment_frames("isb-pelvis", {})
    with pytest.raises(InvalidInputError, match="landmark\\(s\\) aux missing"):
        segment_frames("origin-axis", {"origin": [0, 0, 0], "x_point": [1, 0, 0]})
    assert set(PRESETS) == {"midpoint", "origin-axis", "isb-thorax", "isb-humerus-right"}

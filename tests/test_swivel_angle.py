"""The swivel-angle convention (docs/conventions.md), tested on hand-built geometry."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from swivel import forward_kinematics, solve_at_phi
from swivel.kinematics.swivel_angle import fallback_reference, swivel_angle
from tests.conftest import CASE_A, thesis_arm

UP = np.array([0.0, 0.0, 1.0])
FALLBACK = fallback_reference(UP)


def _phi(elbow, wrist=(1.0, 0.0, 0.0)):
    phi, defined, fallback = swivel_angle(
        np.zeros((1, 3)), np.array([elbow], float), np.array([wrist], float), UP, FALLBACK
    )
    return float(phi[0]), bool(defined[0]), bool(fallback[0])


def test_zero_is_elbow_on_the_up_side():
    assert _phi((0.5, 0.0, 0.3))[0] == pytest.approx(0.0)


def test_right_handed_about_shoulder_to_wrist():
    # S->W along +X: a right-handed quarter turn from +Z (up) brings the elbow to -Y.
    assert _phi((0.5, -0.3, 0.0))[0] == pytest.approx(np.pi / 2)
    assert _phi((0.5, 0.3, 0.0))[0] == pytest.approx(-np.pi / 2)
    assert _phi((0.5, 0.0, -0.3))[0] == pytest.approx(np.pi)


def test_straight_arm_has_no_phi():
    assert _phi((0.5, 0.0, 0.0))[1] is False


def test_fallback_reference_when_shoulder_wrist_is_vertical():
    phi, defined, fallback = _phi((0.3, 0.0, -0.5), wrist=(0.0, 0.0, -1.0))
    assert defined and fallback
    assert phi == pytest.approx(0.0)  # elbow toward the fallback reference, world +X
    np.testing.assert_allclose(FALLBACK, [1.0, 0.0, 0.0])


def test_thesis_elbow_positions():
    # Digest 2.8: elbow positions of test case A at phi = 0, 90, 180, 270 (lengths 100/80/20, scaled).
    expected = {
        0: (69.3891, 21.3505, 68.7700),
        90: (94.2840, -31.1255, 11.9048),
        180: (85.3728, 26.2686, -44.9605),
        270: (60.4779, 78.7446, 11.9048),
    }
    arm = thesis_arm()
    for phi_deg, elbow in expected.items():
        result = solve_at_phi(arm, CASE_A[None], np.radians([phi_deg]))
        fk = forward_kinematics(arm, result.q[0, 0])
        np.testing.assert_allclose(fk.elbow[0] * 100, elbow, atol=1e-4)
        assert np.degrees(fk.phi[0]) % 360 == pytest.approx(phi_deg, abs=1e-9)


@settings(max_examples=100, deadline=None)
@given(
    direction=st.lists(st.floats(-1.0, 1.0), min_size=3, max_size=3),
    near_up=st.booleans(),
)
def test_compiled_reference_direction_is_the_numpy_one(direction, near_up):
    """The kernels' reference direction (swivel.kinematics.kernels) equals reference_direction, fallback too."""
    from swivel.kinematics.kernels import reference_direction_into
    from swivel.kinematics.swivel_angle import PARALLEL_TOLERANCE, fallback_reference, reference_direction

    up = np.array([0.0, 0.0, 1.0])
    m = np.array(direction) * (1e-8 if near_up else 1.0) + (up if near_up else 0.0)
    if np.linalg.norm(m) < 1e-3:
        return
    m_hat = m / np.linalg.norm(m)
    fallback = fallback_reference(up)
    expected, used = reference_direction(m_hat, up, fallback)
    k_hat = np.empty(3)
    compiled_used = reference_direction_into(m_hat, up, fallback, PARALLEL_TOLERANCE, k_hat)
    assert compiled_used == bool(used)
    np.testing.assert_allclose(k_hat, expected, atol=1e-12)
    assert abs(k_hat @ m_hat) < 1e-12

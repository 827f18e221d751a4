"""Subtalar joint models (Huesa Berral 2016): the reference values of H2, the invariants, t_max, the errata as
printed against the corrected forms, the screw axes, and phi identified by IPOPT."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from swivel.errors import InvalidInputError
from swivel.motion import SubtalarJoint, identify_phi, travel_limit

MM = 1e-3
R, r, PHI = 17.85, 20.98, np.radians(45.0)  # [mm], [mm], [rad]

# t [deg]: y(t) [mm], E(t) [mm], finite rotation [deg], unit eigen-axis (u_z < 0), (X, Y) at Z = 1
TABLE = [
    (5, 38.6555, (3.3843, 38.6555, 38.6822), 7.737, (-0.0333, 0.6457, -0.7629), (0.04366, -0.84635)),
    (10, 38.1226, (6.7428, 38.1226, 38.2401), 15.607, (-0.0671, 0.6384, -0.7668), (0.08749, -0.83254)),
    (20, 35.8246, (13.2806, 35.8246, 36.4883), 32.538, (-0.1384, 0.6042, -0.7847), (0.17633, -0.76994)),
    (30, 30.9968, (19.4150, 30.9968, 33.6278), 54.735, (-0.2214, 0.5176, -0.8264), (0.26795, -0.62635)),
    (36, 23.7099, (22.8237, 23.7099, 31.4141), 84.260, (-0.2884, 0.3592, -0.8876), (0.32492, -0.40472)),
]


def _h2_k(t, corrected=True):
    """K of (50)-(52): printed with sin^2(phi); the corrected form has sin(phi)."""
    h = (R + r) - r * np.cos(t)
    return (np.sin(PHI) if corrected else np.sin(PHI) ** 2) / np.sqrt(R**2 - h**2 * np.sin(PHI) ** 2)


def _axis_at_unit_z(t, code_cos_squared=False):
    """(75)/(76) solved for X, Y at Z = 1 with the sign fixed; the thesis code has cos^2 in Den's last term."""
    k = _h2_k(t)
    d = np.sqrt(R**2 / np.tan(PHI) ** 2 + 2 * r * (R + r) * (np.cos(t) - 1))
    last = (k * r * np.sin(t)) ** 2 * (np.cos(t) ** 2 if code_cos_squared else np.cos(t))
    den = k**2 * np.cos(t) * d**2 - k * d * (1 + np.cos(t)) + 1 + last
    return -np.sin(t) * (k * d - 1) / den, -k * r * np.sin(t) ** 2 / den


def test_reference_table_of_h2():
    joint = SubtalarJoint("H2")
    for t_deg, y, e, rot, u, xy in TABLE:
        t = np.radians(t_deg)
        centre, rotation = joint.centre(t)[0] / MM, joint.orientation(t)[0]
        assert centre[1] == pytest.approx(y, abs=1e-4)
        np.testing.assert_allclose(centre, e, atol=1e-4)
        rotvec = Rotation.from_matrix(rotation).as_rotvec()
        assert np.degrees(np.linalg.norm(rotvec)) == pytest.approx(rot, abs=1e-3)
        axis = rotvec / np.linalg.norm(rotvec) * -np.sign(rotvec[2])
        np.testing.assert_allclose(axis, u, atol=1e-4)
        np.testing.assert_allclose(axis[:2] / axis[2] * -1 * -1, xy, atol=1e-4)  # (X, Y) at Z = 1
        np.testing.assert_allclose(_axis_at_unit_z(t), xy, atol=1e-5)  # corrected (75)/(76) agree


def test_errata_as_printed_fail_and_as_corrected_hold():
    t = np.radians(30.0)
    joint = SubtalarJoint("H2")
    d = joint.centre(t)[0, 1] / MM - r / np.tan(PHI)
    e1_printed = _h2_k(t, corrected=False) * np.array([d * np.cos(t), -r * np.sin(t), -d * np.sin(t)])
    assert np.linalg.norm(e1_printed) == pytest.approx(np.sin(PHI), abs=1e-9)  # not unit: the printed K is wrong
    e1 = joint.orientation(t)[0][:, 0]
    assert np.linalg.norm(e1) == pytest.approx(1, abs=1e-12)
    assert _h2_k(t) == pytest.approx(1 / np.sqrt(d**2 + r**2 * np.sin(t) ** 2), rel=1e-12)
    np.testing.assert_allclose(_axis_at_unit_z(t, code_cos_squared=True), (0.2994, -0.6999), atol=1e-4)
    np.testing.assert_allclose(_axis_at_unit_z(t), (0.2679, -0.6264), atol=1e-4)


def test_range_limit_and_the_less_restrictive_root():
    assert np.degrees(SubtalarJoint("H2").t_max) == pytest.approx(36.4435, abs=5e-5)
    assert np.degrees(travel_limit(R, r, PHI)) == pytest.approx(36.4435, abs=5e-5)
    k_root = np.degrees(np.arccos((R + r - R / np.sin(PHI)) / r))
    assert k_root == pytest.approx(49.64, abs=5e-3) and k_root > 36.4435
    with pytest.raises(InvalidInputError, match=r"t_max = 36\.4435"):
        SubtalarJoint("H2").centre(np.radians(37.0))
    with pytest.raises(InvalidInputError, match="unknown subtalar hypothesis"):
        SubtalarJoint("H4")  # type: ignore[arg-type]


@settings(max_examples=25, deadline=None)
@given(
    sphere=st.floats(0.008, 0.03),
    cylinder=st.floats(0.008, 0.03),
    phi=st.floats(np.radians(15), np.radians(75)),
    fraction=st.floats(-0.999, 0.999),
)
def test_invariants_over_random_geometry(sphere, cylinder, phi, fraction):
    for hypothesis, pitch in (("H1", 0.0), ("H2", 0.0), ("H3", 0.01)):
        joint = SubtalarJoint(hypothesis, sphere, cylinder, phi, pitch)
        t = fraction * joint.t_max
        rotation, centre = joint.orientation(t)[0], joint.centre(t)[0]
        np.testing.assert_allclose(rotation.T @ rotation, np.eye(3), atol=1e-9)
        assert np.linalg.det(rotation) == pytest.approx(1, abs=1e-9)
        if hypothesis == "H2":
            anchor, radius = np.array([0, cylinder / np.tan(phi), cylinder]), sphere / np.sin(phi)
        elif hypothesis == "H1":
            anchor, radius = np.zeros(3), (sphere + cylinder) / np.sin(phi)
        else:
            anchor, radius = np.array([0, -pitch * t, 0]), (sphere + cylinder) / np.sin(phi)
        assert np.linalg.norm(centre - anchor) == pytest.approx(radius, rel=1e-9)


def test_screw_axes():
    h1 = SubtalarJoint("H1")
    omega, point, pitch = h1.screw_axis(np.radians([-20.0, 5.0, 30.0]))
    np.testing.assert_allclose(omega, np.tile([0, 1, 0], (3, 1)), atol=1e-12)  # the Y axis ...
    np.testing.assert_allclose(point[:, [0, 2]], 0, atol=1e-12)  # ... through the origin
    np.testing.assert_allclose(pitch, 0, atol=1e-12)
    h3 = SubtalarJoint("H3", pitch=0.002)
    assert h3.screw_axis(0.1)[2][0] == pytest.approx(-0.002)  # E moves by -pitch t along +Y
    h2 = SubtalarJoint("H2")
    omega, point, pitch = h2.screw_axis(np.radians([1.0, 20.0, 30.0, 36.0]))
    np.testing.assert_allclose(np.linalg.norm(omega, axis=1), [1.544, 1.863, 3.061, 13.886], atol=1e-3)
    p = np.array([0, r, r]) * MM
    n = omega / np.linalg.norm(omega, axis=1, keepdims=True)
    distance = np.linalg.norm(np.cross(point - p, n), axis=1) / MM
    np.testing.assert_allclose(distance[:2], [0.028, 2.35], atol=5e-3)
    np.testing.assert_allclose(pitch[:2] / MM, [-0.33, -5.4], atol=0.01)


def test_phi_identified_from_noisy_axes():
    true = SubtalarJoint("H2", phi=np.radians(40.0))
    t = np.linspace(-0.9, 0.9, 30) * true.t_max
    omega, point, _ = true.screw_axis(t)
    rng = np.random.default_rng(1)
    directions = omega / np.linalg.norm(omega, axis=1, keepdims=True) + rng.normal(0, np.radians(0.5), omega.shape)
    fit = identify_phi(directions, point + rng.normal(0, 2e-4, point.shape))
    assert np.degrees(fit.phi) == pytest.approx(40.0, abs=0.5)
    exact = identify_phi(omega)  # directions only, no noise
    assert exact.phi == pytest.approx(np.radians(40.0), abs=1e-8)
    np.testing.assert_allclose(exact.t, t, atol=1e-6)
    with pytest.raises(InvalidInputError, match="at least 3"):
        identify_phi(omega[:2])

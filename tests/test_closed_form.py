"""Closed-form IK at a swivel angle: the thesis's numbers, identities on every built-in, degenerate cases."""

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from swivel import BRANCHES, NotSRSError, forward_kinematics, load_model, solve_at_phi
from swivel.kinematics.model import ArmModel, Joint
from tests.conftest import BUILTIN_IDS, CASE_A, CASE_B, angle_difference, thesis_arm

# Test case A as printed in the thesis (digest 5.4): (phi, joint, value) in degrees, truncated to 2 decimals.
PRINTED_A = [
    (0, 1, 17.10),
    (80, 1, -18.34),
    (280, 1, 52.55),
    (0, 2, 133.44),
    (180, 2, 63.28),
    (0, 3, 180.0),
    (180, 3, 360.0),
    (360, 3, 540.0),
    (0, 5, 206.78),
    (220, 5, 153.16),
    (0, 6, 40.74),
    (120, 6, 64.86),
    (80, 7, 1.44),
]
# Values printed with fewer digits: half a unit of their last digit.
PRINTED_A_COARSE = [(0, 4, 81.0, 0.5), (0, 7, 69.0, 0.5), (280, 7, 177.3, 0.05)]


def _thesis_branch(phi_deg, pose=CASE_A):
    result = solve_at_phi(thesis_arm(), pose[None], np.radians([phi_deg]))
    assert BRANCHES[0] == (1, 1, 1)
    return np.degrees(result.q[0, 0]), result


@pytest.mark.parametrize(("phi", "joint", "printed"), PRINTED_A)
def test_case_a_printed_values(phi, joint, printed):
    q, _ = _thesis_branch(phi)
    # The thesis truncates to two decimals: the true value lies in [printed, printed + 0.01) up to sign.
    assert abs(np.degrees(angle_difference(np.radians(q[joint - 1]), np.radians(printed)))) <= 0.01 + 1e-9


@pytest.mark.parametrize(("phi", "joint", "printed", "tolerance"), PRINTED_A_COARSE)
def test_case_a_coarse_values(phi, joint, printed, tolerance):
    q, _ = _thesis_branch(phi)
    assert abs(np.degrees(angle_difference(np.radians(q[joint - 1]), np.radians(printed)))) <= tolerance


def test_case_a_theta6_minimum_is_the_digests_not_the_thesiss():
    # The thesis prints 26.46 deg at phi = 290; the corrected algorithm gives about 27.07 (digest 7, item 35).
    q, _ = _thesis_branch(290)
    assert q[5] == pytest.approx(27.07, abs=0.01)


def test_case_a_theta4_constant_and_exact_over_a_sweep():
    phis = np.radians(np.arange(0, 360, 1.0))
    arm = thesis_arm()
    result = solve_at_phi(arm, np.repeat(CASE_A[None], len(phis), 0), phis)
    np.testing.assert_allclose(np.degrees(result.q[:, 0, 3]), np.degrees(np.arccos(0.15625)), atol=1e-10)
    assert result.position_error.max() < 1e-12 and result.orientation_error.max() < 1e-12
    fk = forward_kinematics(arm, result.q[:, 0])
    np.testing.assert_allclose(angle_difference(fk.phi, phis), 0.0, atol=1e-12)


def test_case_b_all_ninety_at_270():
    q, result = _thesis_branch(270, CASE_B)
    np.testing.assert_allclose(q, 90.0, atol=1e-9)
    assert result.position_error[0, 0] < 1e-12


# ---------------------------------------------------------------------------------------- properties
def _configurations(model, data, inside=True):
    lo = np.where(np.isfinite(model.lower), model.lower, -np.pi) if inside else np.full(7, -np.pi)
    hi = np.where(np.isfinite(model.upper), model.upper, np.pi) if inside else np.full(7, np.pi)
    return np.array([data.draw(st.floats(float(a), float(b))) for a, b in zip(lo, hi, strict=True)])


PROPERTY = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])


@pytest.mark.parametrize("model_id", BUILTIN_IDS)
@PROPERTY
@given(data=st.data())
def test_roundtrip_q_fk_ik_returns_q(model_id, data):
    model = load_model(model_id)
    q = _configurations(model, data)
    fk = forward_kinematics(model, q)
    result = solve_at_phi(model, fk.pose, fk.phi)
    assert result.reachable[0]
    assert result.position_error.max() < 1e-9 and result.orientation_error.max() < 1e-9
    distance = np.abs(angle_difference(result.q[0], q)).max(axis=1)
    if fk.phi_defined[0] and not (result.shoulder_singular.any() or result.wrist_singular.any()):
        # Near a gimbal or a straight arm the individual angles are ill-conditioned: error ~ eps / sin(middle).
        conditioning = max(float(np.prod(np.abs(np.sin(q[[1, 3, 5]])))), 1e-300)
        assert distance.min() < 1e-9 + 1e-13 / conditioning
    # Every returned branch reproduces the pose and the swivel angle.
    back = forward_kinematics(model, result.q[0])
    np.testing.assert_allclose(back.pose, np.repeat(fk.pose, 8, 0), atol=1e-9)
    if fk.phi_defined[0]:
        np.testing.assert_allclose(angle_difference(back.phi, fk.phi[0]), 0.0, atol=1e-9)


@pytest.mark.parametrize("model_id", BUILTIN_IDS)
@PROPERTY
@given(data=st.data(), phi=st.floats(-np.pi, np.pi))
def test_fk_of_ik_is_the_target_at_any_phi(model_id, data, phi):
    model = load_model(model_id)
    fk = forward_kinematics(model, _configurations(model, data, inside=False))
    assume(np.linalg.norm(fk.wrist - fk.shoulder) > 1e-6)  # folded onto itself: SW undefined (own test)
    target = fk.pose
    result = solve_at_phi(model, target, np.array([phi]))
    assert result.reachable[0]
    assert result.position_error.max() < 1e-9 and result.orientation_error.max() < 1e-9
    back = forward_kinematics(model, result.q[0])
    if not result.elbow_singular[0]:
        assert np.abs(angle_difference(back.phi, phi)).max() < 1e-9
    assert np.all(np.isfinite(result.q))


@PROPERTY
@given(data=st.data(), phi=st.floats(-np.pi, np.pi))
def test_branch_flips_of_the_human_arm(data, phi):
    # Digest 3.9: shoulder flip (t1+pi, -t2, t3+pi), elbow flip (t3+pi, -t4, t5+pi), wrist flip (t5+pi, -t6, t7+pi).
    arm = thesis_arm()
    target = forward_kinematics(arm, _configurations(arm, data)).pose
    q = solve_at_phi(arm, target, np.array([phi])).q[0]
    index = {b: i for i, b in enumerate(BRANCHES)}
    pi = np.pi
    for flip, joints in (((-1, 1, 1), (0, 1, 2)), ((1, -1, 1), (2, 3, 4)), ((1, 1, -1), (4, 5, 6))):
        other = q[index[flip]]
        expected = q[0].copy()
        expected[list(joints)] += [pi, 0, pi]
        expected[joints[1]] = -q[0][joints[1]]
        if np.abs(np.sin(q[0][[1, 3, 5]])).min() < 1e-6:
            continue  # at a gimbal or a straight arm coupled joints are re-shared (tested below)
        np.testing.assert_allclose(angle_difference(other, expected), 0.0, atol=1e-7)


# ---------------------------------------------------------------------------------------- degenerate cases
def _solve(model, q, phi=None):
    fk = forward_kinematics(model, q)
    phi = fk.phi if phi is None else np.array([phi])
    result = solve_at_phi(model, fk.pose, phi)
    assert np.all(np.isfinite(result.q))
    assert result.position_error.max() < 1e-9 and result.orientation_error.max() < 1e-9
    return fk, result


@pytest.mark.parametrize("offset", [0.0, 1e-10, 1e-8, 1e-5])
def test_arm_hanging_shoulder_gimbal(offset):
    arm = load_model("human-arm-seed")  # the thesis's chain: theta1 - theta3 is the coupled rotation
    q = np.array([0.3, offset, 0.5, 1.2, 0.1, 0.4, 0.05])
    _, result = _solve(arm, q)
    if offset == 0.0:
        assert result.shoulder_singular[0, 0]
        # The coupled rotation theta1 - theta3 is what the pose fixes; it is preserved.
        assert angle_difference(result.q[0, 0, 0] - result.q[0, 0, 2], q[0] - q[2]) == pytest.approx(0, abs=1e-9)
        assert result.within_limits[0, 0]
    else:
        assert not result.shoulder_singular[0, 0]


@pytest.mark.parametrize("offset", [0.0, 1e-10, 1e-7])
def test_wrist_straight_gimbal(offset):
    arm = load_model("human-arm-seed")  # the thesis's roll-bend-roll wrist: gimbal with the wrist straight
    q = np.array([0.3, 0.8, 0.5, 1.2, 0.4, offset, 0.2])
    _, result = _solve(arm, q)
    assert bool(result.wrist_singular[0, 0]) == (offset == 0.0)
    if offset == 0.0:
        assert angle_difference(result.q[0, 0, 4] + result.q[0, 0, 6], q[4] + q[6]) == pytest.approx(0, abs=1e-9)


@pytest.mark.parametrize("side", ["left", "right"])
def test_anatomical_arm_hanging_keeps_the_humeral_rotation(side):
    # ISB Y-X-Y: with the arm hanging only theta1 + theta3 (the humeral rotation) is fixed by the pose
    arm = load_model(f"human-arm-{side}")
    q = np.array([0.3, 0.0, 0.5, 1.2, 0.1, 0.4, 0.05])
    _, result = _solve(arm, q)
    b = int(np.argmax(result.within_limits[0]))  # the branch inside the limits
    assert result.within_limits[0, b] and result.shoulder_singular[0, b]
    assert angle_difference(result.q[0, b, 0] + result.q[0, b, 2], q[0] + q[2]) == pytest.approx(0, abs=1e-9)
    np.testing.assert_allclose(result.q[0, b, 3:], q[3:], atol=1e-9)


@pytest.mark.parametrize("phi", [0.0, 1.0, -2.5])
def test_straight_arm_any_phi(phi):
    arm = load_model("human-arm-left")
    _, result = _solve(arm, np.array([0.2, 0.9, 0.3, 0.0, 0.3, 0.4, 0.1]), phi)
    assert result.elbow_singular[0]


@pytest.mark.parametrize("tilt", [0.0, 1e-9, 1e-4])
def test_shoulder_wrist_line_along_up(tilt):
    # Wrist straight below the shoulder: the reference plane is undefined at tilt 0 (fallback reference).
    arm = load_model("human-arm-seed")
    srs = arm.srs
    d = 0.45
    flex = np.arccos((d**2 - srs.upper_arm**2 - srs.forearm**2) / (2 * srs.upper_arm * srs.forearm))
    # elevation that puts the wrist on -Z: angle at the shoulder between S->E and S->W
    cos_a = (srs.upper_arm**2 + d**2 - srs.forearm**2) / (2 * srs.upper_arm * d)
    q = np.array([0.2 + tilt, np.arccos(cos_a), 0.0, flex, 0.0, 0.3, 0.0])
    fk = forward_kinematics(arm, q)
    for phi in (0.0, 2.0):
        result = solve_at_phi(arm, fk.pose, np.array([phi]))
        assert np.all(np.isfinite(result.q)) and result.position_error.max() < 1e-9
        back = forward_kinematics(arm, result.q[0])
        assert np.abs(angle_difference(back.phi, phi)).max() < 1e-6


def test_unreachable_reports_distance_and_stays_finite():
    arm = load_model("human-arm-seed")  # its grip point lies along the hand frame's z
    pose = np.eye(4)
    pose[:3, 3] = [1.0, 0.0, 0.0]
    result = solve_at_phi(arm, pose[None], np.array([0.0]))
    assert not result.reachable[0]
    wrist_distance = np.linalg.norm(pose[:3, 3] - arm.srs.upper_arm * 0 - pose[:3, 2] * arm.tool[2, 3])
    assert result.reach_excess[0] == pytest.approx(wrist_distance - arm.srs.max_reach)
    assert np.all(np.isfinite(result.q))


def test_too_close_is_unreachable():
    arm = load_model("kuka-iiwa14")
    pose = np.eye(4)
    pose[:3, 3] = arm.srs.shoulder + np.array([0.0, 0.0, 0.126])  # wrist centre at the shoulder centre
    result = solve_at_phi(arm, pose[None], np.array([0.0]))
    assert not result.reachable[0] and result.reach_excess[0] > 0.0


def test_wrist_at_shoulder_is_not_solved():
    arm = load_model("kuka-iiwa7")  # equal segments: folding the elbow fully puts W on S
    fk = forward_kinematics(arm, np.array([0.0, 0.0, 0.0, np.pi, 0.0, 0.0, 0.0]))
    result = solve_at_phi(arm, fk.pose, np.zeros(1))
    assert not result.reachable[0] and result.reach_excess[0] == 0.0
    assert np.all(np.isfinite(result.q))


def test_non_srs_model_is_refused_with_a_reason():
    joints = tuple(
        Joint(f"j{i}", a=0.05 if i == 5 else 0.0, alpha=np.pi / 2 * (i % 2), d=0.3 * (i in (2, 4))) for i in range(7)
    )
    model = ArmModel("offset wrist", "modified", joints)
    with pytest.raises(NotSRSError, match="wrist axes 5-7 do not meet"):
        solve_at_phi(model, np.eye(4)[None], np.zeros(1))


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**31), phi=st.floats(-3.0, 3.0))
def test_triple_rates_match_finite_differences(seed, phi):
    """dtheta/dphi in closed form (the triples' angular velocity solved for the joint rates, which the phi
    optimiser steps with) against central differences of the joint angles along the self-motion."""
    from swivel.solvers import closed_form_kernel as kernel
    from swivel.solvers import margin_kernel
    from swivel.solvers.closed_form import kernel_constants

    model = load_model(BUILTIN_IDS[seed % len(BUILTIN_IDS)])
    constants = kernel_constants(model)
    rng = np.random.default_rng(seed)
    pose = forward_kinematics(model, rng.uniform(np.maximum(model.lower, -3), np.minimum(model.upper, 3))).pose[0]
    frame, rotation7, m, m_rate = np.empty((3, 3)), np.empty((3, 3)), np.empty((3, 3)), np.empty((3, 3))
    affine, work = np.empty((2, 3, 3, 3)), np.empty((3, 3, 3))
    x4, _, reachable, _ = kernel.pose_setup(pose, constants, frame, rotation7)
    assert reachable
    kernel.elbow_setup(0, x4, constants, frame, rotation7, affine, np.empty((6, 3)), np.empty((6, 3, 3)))
    triple_p, triple_scalars = constants[kernel.TRIPLE_P], constants[kernel.TRIPLE_SCALARS]
    joints, gimbal = constants[kernel.JOINTS], constants[kernel.TOLERANCES][kernel.GIMBAL_TOL]

    def angles(at, triple, root):
        kernel.affine_at(affine, triple, np.sin(at), np.cos(at), m)
        return kernel.triple_angles(m, triple_p, triple_scalars, joints, triple, root, gimbal, work)

    h = 1e-6
    for triple in range(2):
        for root in range(2):
            *theta, c1, s1, singular = angles(phi, triple, root)
            kernel.affine_at(affine, triple, np.sin(phi), np.cos(phi), m)
            margin_kernel.affine_rate_at(affine, triple, np.sin(phi), np.cos(phi), m_rate)
            *rates, finite = margin_kernel.triple_rates(m, m_rate, triple_p, triple, c1, s1)
            assume(finite and not singular and abs(np.cos(theta[1] + joints[kernel.OFFSET, 4 * triple + 1])) < 0.999)
            ahead, behind = np.array(angles(phi + h, triple, root)[:3]), np.array(angles(phi - h, triple, root)[:3])
            numeric = angle_difference(ahead, behind) / (2 * h)
            np.testing.assert_allclose(rates, numeric, rtol=1e-4, atol=1e-5)

"""Anatomical angles (ISB, MoBL-ARMS) read from posture geometry: known postures, mirror symmetry, inverses."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from swivel import load_model
from swivel.anatomy import (
    ISB_NAMES,
    MOBL_NAMES,
    anatomical_angles,
    angles_from_geometry,
    configuration_from_angles,
    isb_to_mobl,
    mobl_to_isb,
)
from swivel.errors import InvalidInputError
from swivel.kinematics.fk import forward_kinematics
from swivel.kinematics.swivel_angle import swivel_angle
from swivel.solvers.closed_form import solve_at_phi
from tests.conftest import angle_difference

FORWARD, UP = np.array([1.0, 0, 0]), np.array([0, 0, 1.0])
SIDES = ("left", "right")


def lateral(side):
    """The arm's outward direction in the base frame (X forward, Y left, Z up)."""
    return np.array([0, 1.0, 0]) if side == "left" else np.array([0, -1.0, 0])


def _rotate(v, axis, angle):
    axis = axis / np.linalg.norm(axis)
    return v * np.cos(angle) + np.cross(axis, v) * np.sin(angle) + axis * (axis @ v) * (1 - np.cos(angle))


def posture(upper_arm, forearm, palm, fingers):
    """Points and hand frame of a posture given by unit directions (shoulder at the origin)."""
    elbow = 0.3 * np.asarray(upper_arm, float)
    wrist = elbow + 0.25 * np.asarray(forearm, float)
    palm, fingers = np.asarray(palm, float), np.asarray(fingers, float)
    rotation = np.stack([palm, np.cross(fingers, palm), fingers], axis=-1)
    return np.zeros((1, 3)), elbow[None], wrist[None], rotation[None]


def isb_of(side, *directions, axis=None):
    result = angles_from_geometry(*posture(*directions), side, None if axis is None else np.asarray(axis)[None])
    return dict(zip(ISB_NAMES, np.degrees(result.isb[0]), strict=True)), result


def expect(angles, **degrees):
    for name, value in degrees.items():
        assert angle_difference(np.radians(angles[name]), np.radians(value)) == pytest.approx(0, abs=1e-9), (
            name,
            angles[name],
        )


@pytest.mark.parametrize("side", SIDES)
def test_anatomical_position_is_zero_with_the_forearm_supinated(side):
    # Arm hanging, palm forward: ISB's zero, except that pronation counts from neutral (full supination = -90).
    angles, result = isb_of(side, -UP, -UP, FORWARD, -UP, axis=np.cross(UP, -FORWARD))  # as Y_h x Y_f when flexed
    expect(angles, elevation=0, elbow_flexion=0, pronation=-90, wrist_flexion=0, wrist_deviation=0)
    expect(angles, plane_of_elevation=0, axial_rotation=0)
    assert result.shoulder_gimbal[0] and result.elbow_straight[0]


@pytest.mark.parametrize("side", SIDES)
def test_abduction_in_the_frontal_plane_and_forward_flexion(side):
    out = lateral(side)
    angles, _ = isb_of(side, out, out, -UP, out)  # abducted 90, straight, palm down
    expect(angles, plane_of_elevation=0, elevation=90, elbow_flexion=0)
    angles, _ = isb_of(side, FORWARD, FORWARD, -UP, FORWARD)  # flexed forward 90, palm down
    expect(angles, plane_of_elevation=90, elevation=90, elbow_flexion=0, pronation=90)
    angles, _ = isb_of(side, UP, UP, -out, UP)  # overhead
    expect(angles, elevation=180)
    tilted = _rotate(out, UP, -np.radians(30) if side == "left" else np.radians(30))  # 30 deg forward of the side
    angles, _ = isb_of(side, _rotate(-UP, np.cross(UP, tilted), -np.radians(60)), tilted, -UP, tilted)
    expect(angles, plane_of_elevation=30, elevation=60)


@pytest.mark.parametrize("side", SIDES)
def test_elbow_at_90_with_the_forearm_neutral_prone_and_supine(side):
    out = lateral(side)
    thumb_up, _ = isb_of(side, -UP, FORWARD, -out, FORWARD)  # palm faces the trunk
    expect(thumb_up, elevation=0, elbow_flexion=90, pronation=0, wrist_flexion=0, wrist_deviation=0)
    expect(thumb_up, axial_rotation=0, plane_of_elevation=0)
    palm_down, _ = isb_of(side, -UP, FORWARD, -UP, FORWARD)  # typing
    expect(palm_down, elbow_flexion=90, pronation=90)
    palm_up, _ = isb_of(side, -UP, FORWARD, UP, FORWARD)  # carrying a tray
    expect(palm_up, elbow_flexion=90, pronation=-90)


@pytest.mark.parametrize("side", SIDES)
def test_internal_rotation_and_the_wrist(side):
    out = lateral(side)
    inward = _rotate(FORWARD, UP, np.radians(-30) if side == "left" else np.radians(30))  # forearm toward the trunk
    palm = -np.cross(UP, inward) if side == "left" else np.cross(UP, inward)  # thumb up: palm faces medially
    angles, _ = isb_of(side, -UP, inward, palm, inward)
    expect(angles, elevation=0, elbow_flexion=90, axial_rotation=30, pronation=0)
    # Thumb up, the hand bent 40 deg toward the palm (flexion), then 20 deg toward the little finger (ulnar).
    bent = _rotate(FORWARD, UP, np.radians(-40) if side == "left" else np.radians(40))
    bent_palm = -np.cross(UP, bent) if side == "left" else np.cross(UP, bent)
    angles, _ = isb_of(side, -UP, FORWARD, bent_palm, bent)
    expect(angles, wrist_flexion=40, wrist_deviation=0, pronation=0)
    ulnar = _rotate(FORWARD, np.array([0, 1.0, 0]), np.radians(20))  # thumb up: ulnar is down, either side
    angles, _ = isb_of(side, -UP, FORWARD, -out, ulnar)
    expect(angles, wrist_flexion=0, wrist_deviation=20)


def test_a_straight_arm_takes_the_chain_elbow_axis():
    arm = load_model("human-arm-left")
    q = np.radians([20, 70, 40, 0, 30, 10, 5])  # straight elbow
    bent = q.copy()
    bent[3] = 1e-6  # barely flexed: the points alone still define the humerus frame
    straight, nearly = anatomical_angles(arm, q), anatomical_angles(arm, bent)
    assert straight.elbow_straight[0] and not nearly.elbow_straight[0]
    np.testing.assert_allclose(angle_difference(straight.isb, nearly.isb), 0, atol=1e-5)


def _mirror(fk):
    mirror = np.diag([1.0, -1.0, 1.0])
    palm, fingers = fk.pose[:, :3, 0] @ mirror, fk.pose[:, :3, 2] @ mirror
    rotation = np.stack([palm, np.cross(fingers, palm), fingers], axis=-1)  # the hand frame stays right-handed
    return fk.shoulder @ mirror, fk.elbow @ mirror, fk.wrist @ mirror, rotation


def _random_q(arm, seed, n):
    """``n`` configurations inside every limit of ``arm``, the coupled ones included (rejection sampling)."""
    rng = np.random.default_rng(seed)
    q = np.empty((0, 7))
    while len(q) < n:
        draw = rng.uniform(arm.lower, arm.upper, size=(4 * n, 7))
        q = np.concatenate([q, draw[arm.within_limits(draw)]])
    return q[:n]


@settings(max_examples=25, deadline=None)
@given(st.integers(0, 2**31))
def test_mirror_images_have_equal_angles(seed):
    arm = load_model("human-arm-left")
    q = _random_q(arm, seed, 20)
    fk = forward_kinematics(arm, q)
    left = anatomical_angles(arm, q)
    right = angles_from_geometry(*_mirror(fk), "right")
    keep = ~(left.shoulder_gimbal | left.elbow_straight | left.wrist_gimbal)
    np.testing.assert_allclose(angle_difference(left.isb, right.isb)[keep], 0, atol=1e-9)
    np.testing.assert_allclose(angle_difference(left.mobl_arms, right.mobl_arms)[keep], 0, atol=1e-9)


@pytest.mark.parametrize("model_id", ["human-arm-left", "human-arm-right"])
def test_inverse_conversion_is_exact(model_id):
    arm = load_model(model_id)
    q = _random_q(arm, 7, 200)
    angles = anatomical_angles(arm, q)
    back = configuration_from_angles(arm, angles.isb)
    assert back.position_residual.max() < 1e-12 and back.orientation_residual.max() < 1e-12
    fk, fk_back = forward_kinematics(arm, q), forward_kinematics(arm, back.q)
    for point in ("elbow", "wrist", "hand"):
        np.testing.assert_allclose(getattr(fk_back, point), getattr(fk, point), atol=1e-12)
    np.testing.assert_allclose(angle_difference(anatomical_angles(arm, back.q).isb, angles.isb), 0, atol=1e-9)
    assert back.within_limits.all()  # q itself was inside, so an in-limit branch exists


def test_postures_stated_in_world_terms_solve_on_both_arms():
    # Elbow at the side flexed 90 deg, palm down, fingers forward (typing): through IK, whatever the chain's zeros.
    for side in SIDES:
        arm = load_model(f"human-arm-{side}")
        srs = arm.srs
        shoulder, elbow, wrist, rotation = posture(-UP, FORWARD, -UP, FORWARD)
        elbow, wrist = srs.upper_arm * elbow / 0.3, srs.upper_arm * elbow / 0.3 + srs.forearm * FORWARD
        pose = np.eye(4)
        pose[:3, :3], pose[:3, 3] = rotation[0], wrist[0] + FORWARD * np.linalg.norm(arm.tool[:3, 3])
        phi, _, _ = swivel_angle(shoulder, elbow, wrist, arm.up, arm.points.fallback)
        solved = solve_at_phi(arm, pose[None], phi)
        good = solved.position_error[0] < 1e-9
        assert good.any()
        angles = anatomical_angles(arm, solved.q[0, good])
        for row in np.degrees(angles.isb):
            values = dict(zip(ISB_NAMES, row, strict=True))
            expect(values, elevation=0, elbow_flexion=90, pronation=90, wrist_flexion=0, wrist_deviation=0)


@settings(max_examples=25, deadline=None)
@given(st.integers(0, 2**31))
def test_isb_and_mobl_convert_exactly(seed):
    rng = np.random.default_rng(seed)
    isb = rng.uniform(-np.pi, np.pi, size=(50, 7))
    isb[:, 1] = rng.uniform(0.01, np.pi - 0.01, 50)
    isb[:, 3] = rng.uniform(0.01, np.pi - 0.01, 50)
    isb[:, 5] = rng.uniform(-1.5, 1.5, 50)
    mobl = isb_to_mobl(isb)
    np.testing.assert_allclose(angle_difference(mobl_to_isb(mobl), isb), 0, atol=1e-9)
    np.testing.assert_allclose(angle_difference(mobl[:, 2], isb[:, 2] + isb[:, 0]), 0, atol=1e-12)


def test_mobl_coordinates_of_known_postures():
    # MoBL-ARMS undoes the plane of elevation before the axial rotation: flexed forward with no rotation of the
    # humerus about its own axis reads shoulder_rot = 0 but ISB axial rotation = -90.
    angles = angles_from_geometry(*posture(FORWARD, FORWARD, -UP, FORWARD), "left")
    mobl = dict(zip(MOBL_NAMES, np.degrees(angles.mobl_arms[0]), strict=True))
    isb = dict(zip(ISB_NAMES, np.degrees(angles.isb[0]), strict=True))
    expect(mobl, elv_angle=90, shoulder_elv=90, shoulder_rot=0, elbow_flexion=0, pro_sup=90, deviation=0, flexion=0)
    expect(isb, axial_rotation=-90)


def test_robots_need_a_side():
    iiwa = load_model("kuka-iiwa14")
    with pytest.raises(InvalidInputError, match="side"):
        anatomical_angles(iiwa, np.zeros(7))
    angles = anatomical_angles(iiwa, _random_q(iiwa, 1, 10), side="right")
    assert np.all(np.isfinite(angles.isb))
    back = configuration_from_angles(iiwa, angles.isb, side="right")
    assert back.position_residual.max() < 1e-9 and back.orientation_residual.max() < 1e-9


def test_a_chain_without_an_upper_arm_is_a_clear_error():
    spec = {
        "name": "no upper arm",
        "dh_convention": "modified",
        "joints": [{"name": f"j{i}", "alpha": 1.5708 * (i % 2)} for i in range(7)],
    }
    with pytest.raises(InvalidInputError, match="upper arm and a forearm"):
        anatomical_angles(load_model(spec), np.zeros(7), side="left")


@pytest.mark.parametrize("model_id", ["human-arm-left", "human-arm-right"])
def test_the_anatomical_arms_joints_are_the_isb_angles(model_id):
    """Two independent definitions agree: the built-in arms' joint conventions (DH offsets, the mirror) and the
    ISB angles read from the posture's geometry give the same numbers, joint for joint, on both sides."""
    arm = load_model(model_id)
    q = _random_q(arm, 11, 300)
    angles = anatomical_angles(arm, q)
    keep = ~(angles.shoulder_gimbal | angles.elbow_straight | angles.wrist_gimbal)
    assert keep.sum() > 250
    np.testing.assert_allclose(angle_difference(angles.isb, q)[keep], 0, atol=1e-9)

"""The built-in human arms: every joint's zero and positive direction by FK, the mirror identity, sourced limits
on both sides, ordinary postures admitted and impossible ones excluded, scaling, and the seed chain kept."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from swivel import InvalidModelError, forward_kinematics, human_arm, load_model
from swivel.models.human_arm import DEFAULT_HEIGHT, FOREARM_RATIO, HAND_RATIO, UPPER_ARM_RATIO

LEFT, RIGHT, SEED = load_model("human-arm-left"), load_model("human-arm-right"), load_model("human-arm-seed")
MIRROR = np.diag([1.0, -1.0, 1.0, 1.0])
FORWARD, LATERAL, UP = np.eye(3)  # left arm: +Y is lateral; the right arm's lateral is -Y


def deg(*values):
    return np.radians(values)


def frame(model, q_deg):
    """(elbow, wrist, fingers, palm normal) at q [deg]; the right arm is reported mirrored back (y -> -y)."""
    fk = forward_kinematics(model, deg(*q_deg))
    s = np.array([1.0, -1.0, 1.0]) if model is RIGHT else np.ones(3)
    pose = fk.pose[0]
    return fk.elbow[0] * s, fk.wrist[0] * s, pose[:3, 2] * s, pose[:3, 0] * s


BOTH = pytest.mark.parametrize("model", [LEFT, RIGHT], ids=["left", "right"])


@BOTH
def test_zero_posture_hangs_with_the_thumb_forward(model):
    # q = 0: arm hanging, elbow straight, forearm neutral (palm toward the body), wrist straight
    elbow, wrist, fingers, palm = frame(model, (0, 0, 0, 0, 0, 0, 0))
    assert elbow[2] < 0 and wrist[2] < elbow[2] and np.allclose(elbow[:2], 0) and np.allclose(wrist[:2], 0)
    np.testing.assert_allclose(fingers, -UP, atol=1e-12)
    np.testing.assert_allclose(palm, -LATERAL, atol=1e-12)  # palm faces medially: the thumb points forward


@BOTH
def test_plane_of_elevation_zero_is_abduction_and_positive_is_anterior(model):
    _, wrist0, _, _ = frame(model, (0, 90, 0, 0, 0, 0, 0))
    _, wrist90, _, _ = frame(model, (90, 90, 0, 0, 0, 0, 0))
    assert np.argmax(wrist0) == 1 and wrist0[1] > 0.5  # theta1 = 0: the arm raised to the side
    assert np.argmax(wrist90) == 0 and wrist90[0] > 0.5  # theta1 = +90: raised forward (flexion plane)


@BOTH
def test_elevation_positive_raises_the_arm(model):
    _, wrist, _, _ = frame(model, (90, 150, 0, 0, 0, 0, 0))
    assert wrist[2] > 0.4  # 150 deg of elevation: above the shoulder


@BOTH
def test_humeral_rotation_positive_is_internal(model):
    # elbow at the side flexed 90: theta3 + theta1 = 0 points the forearm forward, + turns it toward the trunk
    _, neutral, _, _ = frame(model, (0, 0, 0, 90, 0, 0, 0))
    _, internal, _, _ = frame(model, (0, 0, 40, 90, 0, 0, 0))
    _, same, _, _ = frame(model, (30, 0, 10, 90, 0, 0, 0))  # only the sum matters when hanging
    assert neutral[0] > 0.25 and abs(neutral[1]) < 1e-12
    assert internal[1] < -0.15  # medial
    np.testing.assert_allclose(same, internal, atol=1e-12)


@BOTH
def test_elbow_flexion_positive_brings_the_forearm_forward(model):
    elbow, wrist, _, _ = frame(model, (0, 0, 0, 90, 0, 0, 0))
    np.testing.assert_allclose((wrist - elbow) / np.linalg.norm(wrist - elbow), FORWARD, atol=1e-12)


@BOTH
def test_pronation_positive_turns_the_palm_down_with_the_elbow_at_90(model):
    _, _, _, neutral = frame(model, (0, 0, 0, 90, 0, 0, 0))
    _, _, _, pronated = frame(model, (0, 0, 0, 90, 90, 0, 0))
    _, _, _, supinated = frame(model, (0, 0, 0, 90, -90, 0, 0))
    np.testing.assert_allclose(neutral, -LATERAL, atol=1e-12)  # thumb up
    np.testing.assert_allclose(pronated, -UP, atol=1e-12)
    np.testing.assert_allclose(supinated, UP, atol=1e-12)


@BOTH
def test_wrist_flexion_positive_bends_the_hand_toward_the_palm(model):
    _, _, fingers, _ = frame(model, (0, 0, 0, 0, 0, 60, 0))
    assert fingers @ -LATERAL > 0.8  # toward the palm side (medial at q = 0)


@BOTH
def test_wrist_deviation_positive_is_ulnar(model):
    # at q = 0 the thumb points forward, so the little finger (ulnar) side is backward
    _, _, fingers, _ = frame(model, (0, 0, 0, 0, 0, 0, 30))
    np.testing.assert_allclose(fingers, [-0.5, 0.0, -np.sqrt(3) / 2], atol=1e-12)


def test_hand_frame_is_right_handed_with_y_ulnar_on_the_left_and_radial_on_the_right():
    for model in (LEFT, RIGHT):
        rotation = forward_kinematics(model, np.zeros(7)).pose[0, :3, :3]
        assert np.linalg.det(rotation) == pytest.approx(1.0)
        np.testing.assert_allclose(rotation[:, 1], np.cross(rotation[:, 2], rotation[:, 0]), atol=1e-12)
        # q = 0, thumb forward: y points backward, the little finger on the left, the thumb's opposite ...
        np.testing.assert_allclose(rotation[:, 1], [-1.0 if model is LEFT else 1.0, 0, 0], atol=1e-12)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.floats(-4.0, 4.0), min_size=7, max_size=7))
def test_right_arm_is_the_mirror_image_of_the_left(q):
    left, right = forward_kinematics(LEFT, q), forward_kinematics(RIGHT, q)
    np.testing.assert_allclose(MIRROR @ left.pose[0] @ MIRROR, right.pose[0], atol=1e-12)
    for point in ("shoulder", "elbow", "wrist", "hand"):
        np.testing.assert_allclose(getattr(left, point)[0] * [1, -1, 1], getattr(right, point)[0], atol=1e-12)
    assert LEFT.within_limits(q) == RIGHT.within_limits(q)


def test_both_arms_have_the_same_sourced_limits():
    np.testing.assert_allclose(LEFT.lower, RIGHT.lower)
    np.testing.assert_allclose(LEFT.upper, RIGHT.upper)
    expected = [(-90, 130), (0, 180), (-180, 180), (0, 150), (-80, 80), (-70, 80), (-20, 30)]
    np.testing.assert_allclose(np.degrees(np.column_stack([LEFT.lower, LEFT.upper])), expected)
    (rotation,) = LEFT.coupled_limits
    assert rotation.name == "humeral_rotation" and rotation.coefficients == (1, 0, 1, 0, 0, 0, 0)
    assert np.degrees([rotation.lower, rotation.upper]) == pytest.approx([-90, 70])
    assert RIGHT.coupled_limits == LEFT.coupled_limits


ADMITTED = {  # [deg]: plane, elevation, ISB axial rotation, elbow, pronation, wrist flexion, deviation
    "arm at the side": (0, 0, 0, 0, 0, 0, 0),
    "elbow at 90, thumb up": (0, 0, 0, 90, 0, 0, 0),
    "typing": (30, 20, 10, 90, 70, 0, 20),
    "reaching forward": (90, 90, -90, 10, 60, 0, 0),
    "abduction to the side": (0, 90, 0, 0, 0, 0, 0),
    "overhead reach": (60, 160, -60, 20, 0, -20, 0),
    "hand behind the head": (40, 140, -100, 130, 0, 40, 0),
    "cross-body reach": (120, 90, -80, 30, 40, 10, 0),
}
EXCLUDED = {
    "elbow hyperextended": ((0, 60, 0, -20, 0, 0, 0), "elbow_flexion"),
    "elbow beyond full flexion": ((0, 60, 0, 160, 0, 0, 0), "elbow_flexion"),
    "forearm over-pronated": ((0, 60, 0, 90, 100, 0, 0), "forearm_pronation"),
    "forearm over-supinated": ((0, 60, 0, 90, -100, 0, 0), "forearm_pronation"),
    "wrist hyperflexed": ((0, 60, 0, 90, 0, 100, 0), "wrist_flexion"),
    "wrist hyperextended": ((0, 60, 0, 90, 0, -80, 0), "wrist_flexion"),
    "radial deviation past 20": ((0, 60, 0, 90, 0, 0, -30), "wrist_deviation"),
    "humerus across to the far side": ((150, 90, -150, 0, 0, 0, 0), "shoulder_plane"),
    "internal rotation past 70 at the side": ((0, 10, 100, 90, 0, 0, 0), "humeral_rotation"),
    "external rotation past 90 in the flexion plane": ((90, 90, -190 + 360, 90, 0, 0, 0), "humeral_rotation"),
}


@BOTH
@pytest.mark.parametrize("name", ADMITTED)
def test_admitted_postures(model, name):
    assert model.within_limits(deg(*ADMITTED[name]))


@BOTH
@pytest.mark.parametrize("name", EXCLUDED)
def test_excluded_postures_name_the_limit(model, name):
    from swivel.kinematics.limit_check import violations

    q, blocking = EXCLUDED[name]
    assert not model.within_limits(deg(*q))
    assert blocking in [v.name for v in violations(model, deg(*q))]


def test_default_segments_from_height_ratios():
    srs = LEFT.srs
    assert srs.upper_arm == pytest.approx(UPPER_ARM_RATIO * DEFAULT_HEIGHT)
    assert srs.forearm == pytest.approx(FOREARM_RATIO * DEFAULT_HEIGHT)
    assert np.linalg.norm(LEFT.tool[:3, 3]) == pytest.approx(HAND_RATIO * DEFAULT_HEIGHT)


def test_scaling_by_height_and_lengths():
    tall = load_model({"id": "human-arm-left", "height": 1.90})
    assert tall.srs.upper_arm == pytest.approx(0.186 * 1.90)
    custom = load_model({"id": "human-arm-right", "lengths": {"upper_arm": 0.30, "forearm": 0.25, "hand": 0.08}})
    assert (custom.srs.upper_arm, custom.srs.forearm) == pytest.approx((0.30, 0.25))
    hanging = forward_kinematics(custom, np.zeros(7)).hand[0]
    np.testing.assert_allclose(hanging, [0, 0, -(0.30 + 0.25 + 0.08)], atol=1e-12)
    assert custom.coupled_limits == LEFT.coupled_limits


def test_seed_chain_is_kept_with_its_own_frames():
    # the thesis's q = 0: hanging with the palm forward, R = diag(1, -1, -1) (digest section 2.7, pose 1)
    fk = forward_kinematics(SEED, np.zeros(7))
    np.testing.assert_allclose(fk.pose[0, :3, :3], np.diag([1.0, -1.0, -1.0]), atol=1e-12)
    assert np.all(np.isinf(SEED.lower)) and not SEED.coupled_limits
    # pose 5: theta1..4 = 90 -> p = (l2 + l3, l1, 0)
    l1, l2, l3 = SEED.srs.upper_arm, SEED.srs.forearm, SEED.tool[2, 3]
    np.testing.assert_allclose(
        forward_kinematics(SEED, deg(90, 90, 90, 90, 0, 0, 0)).hand[0], [l2 + l3, l1, 0], atol=1e-12
    )


@pytest.mark.parametrize(
    "kwargs",
    [
        {"height": 0.1},
        {"height": float("nan")},
        {"lengths": {"upper_arm": -0.3}},
        {"lengths": {"thumb": 0.05}},
        {"height": 1.7, "lengths": {"hand": 0.1}},
    ],
)
def test_bad_scaling_is_rejected(kwargs):
    with pytest.raises(InvalidModelError):
        human_arm("left", **kwargs)

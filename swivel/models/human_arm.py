"""The built-in 7-DOF human arms, left and right, scaled to a person, and the seed thesis's chain.

Anatomical arms (``human-arm-left``, ``human-arm-right``): joint zeros and directions follow ISB
(Wu et al. 2005) and MoBL-ARMS (Holzbaur et al. 2005): plane of elevation, elevation, axial rotation
(shoulder, thorax Y-X-Y), elbow flexion, forearm pronation from the thumb-up neutral, wrist flexion then
deviation (Z-X). Base frame at the shoulder centre: X forward, Y left, Z up, for both arms. The left arm is
built below; the right arm is its mirror image (:func:`swivel.kinematics.mirror.mirror_model`), so
``FK_right(q) = S FK_left(q) S`` (S: y -> -y) with the same joint values and limits.

Seed arm (``human-arm-seed``): the thesis's chain and frames exactly (Bazaine Zea 1999, modified DH, every
a = 0, alpha = 0, 90, 90, -90, 90, -90, 90 deg, d3 = upper arm, d5 = forearm, the grip point along z7), left
arm, no joint limits (the thesis has none). Conventions, ranges and sources: ``docs/human-arm.md``.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from swivel.errors import InvalidModelError
from swivel.kinematics.mirror import mirror_model
from swivel.kinematics.model import ArmModel, CoupledLimit, Joint, WristRegion
from swivel.kinematics.rotations import homogeneous

#: Default stature [m]: 50th-percentile adult male (Huston 2009).
DEFAULT_HEIGHT = 1.759
#: Segment length / stature (Drillis & Contini 1966 in Winter, Fig. 4.1): upper arm, forearm.
UPPER_ARM_RATIO = 0.186
FOREARM_RATIO = 0.146
#: Wrist to grip point: the hand's centre of mass, 0.506 of the hand length (0.108 H) from the wrist
#: (Winter Table 4.1).
HAND_RATIO = 0.506 * 0.108

JOINT_NAMES = (
    "shoulder_plane",
    "shoulder_elevation",
    "shoulder_rotation",
    "elbow_flexion",
    "forearm_pronation",
    "wrist_flexion",
    "wrist_deviation",
)

#: Joint limits [deg], both arms; sources in docs/human-arm.md.
LIMITS_DEG = (
    (-90.0, 130.0),  # plane of elevation: 0 abduction plane, + anterior (MoBL-ARMS elv_angle)
    (0.0, 180.0),  # elevation: 0 hanging (AAOS flexion / abduction 180; MoBL-ARMS shoulder_elv)
    (-180.0, 180.0),  # ISB axial rotation: bounded through the coupled humeral rotation below
    (0.0, 150.0),  # elbow flexion (AAOS 0 .. 150)
    (-80.0, 80.0),  # supination 80 (-) .. pronation 80 (+) from thumb-up neutral (AAOS)
    (-70.0, 80.0),  # wrist extension 70 (-) .. flexion 80 (+) (AAOS)
    (-20.0, 30.0),  # radial deviation 20 (-) .. ulnar deviation 30 (+) (AAOS)
)
#: Humeral axial rotation q1 + q3 (MoBL-ARMS shoulder_rot: the rotation with the plane of elevation undone)
#: [deg]: external 90 (-) .. internal 70 (+) (AAOS).
HUMERAL_ROTATION_DEG = (-90.0, 70.0)
#: The wrist region [deg]: extension 70 (-) .. flexion 80 (+), radial 20 (-) .. ulnar 30 (+) deviation on the
#: axes (AAOS), quarter-ellipse cones between them (``swivel.solvers.wrist``); the box above is its outer bound.
WRIST_REGION_DEG = (-70.0, 80.0, -20.0, 30.0)

# The left chain (modified DH): alpha_{i-1} [deg], theta offset [deg], and which segment is d_i.
_ANATOMICAL_ALPHAS_DEG = (0.0, 90.0, -90.0, 90.0, -90.0, 90.0, 90.0)
_ANATOMICAL_OFFSETS_DEG = (90.0, 0.0, 90.0, 0.0, 90.0, 90.0, 0.0)
_SEED_ALPHAS_DEG = (0.0, 90.0, 90.0, -90.0, 90.0, -90.0, 90.0)
#: The hand frame in joint frame 7 (a quarter turn about y7): fingers along x7, palm normal along -z7.
_HAND_IN_J7 = np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])
_SEED_NAMES = tuple(f"theta{i}" for i in range(1, 8))


def segment_lengths(
    height: float | None = None, lengths: Mapping[str, float] | None = None
) -> tuple[float, float, float]:
    """(upper_arm, forearm, hand) [m] from explicit ``lengths`` or from ``height`` [m] and the ratios."""
    if lengths is not None and height is not None:
        raise InvalidModelError("give either height or lengths, not both")
    if lengths is not None:
        unknown = set(lengths) - {"upper_arm", "forearm", "hand"}
        if unknown:
            raise InvalidModelError(f"unknown segment(s) {sorted(unknown)}; expected upper_arm, forearm, hand")
        h = DEFAULT_HEIGHT
        values = (
            float(lengths.get("upper_arm", UPPER_ARM_RATIO * h)),
            float(lengths.get("forearm", FOREARM_RATIO * h)),
            float(lengths.get("hand", HAND_RATIO * h)),
        )
    else:
        h = DEFAULT_HEIGHT if height is None else float(height)
        if not (np.isfinite(h) and 0.5 <= h <= 2.5):
            raise InvalidModelError(f"height must be between 0.5 and 2.5 m, got {height}")
        values = (UPPER_ARM_RATIO * h, FOREARM_RATIO * h, HAND_RATIO * h)
    for name, value in zip(("upper_arm", "forearm", "hand"), values, strict=True):
        if not (np.isfinite(value) and value > 0):
            raise InvalidModelError(f"segment length {name} must be positive and finite, got {value}")
        if value > 1.5:
            raise InvalidModelError(f"segment length {name} = {value} m is not a human segment (max 1.5 m)")
    return values


def _limits_rad(limits: list[tuple[float, float]] | None) -> list[tuple[float, float]]:
    if limits is not None:
        return limits
    return [(float(np.radians(lo)), float(np.radians(hi))) for lo, hi in LIMITS_DEG]


def humeral_rotation_limit() -> CoupledLimit:
    """The coupled limit on the humeral axial rotation q1 + q3 [rad] (AAOS external 90, internal 70 deg)."""
    lo, hi = np.radians(HUMERAL_ROTATION_DEG)
    return CoupledLimit("humeral_rotation", (1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0), float(lo), float(hi))


def wrist_region() -> WristRegion:
    """The wrist flexion/deviation region [rad] (AAOS ranges on the axes, elliptic between them)."""
    f_lo, f_hi, d_lo, d_hi = (float(v) for v in np.radians(WRIST_REGION_DEG))
    return WristRegion("wrist_region", f_lo, f_hi, d_lo, d_hi)


def _describe(side: str, lengths: tuple[float, float, float]) -> str:
    upper_arm, forearm, hand = lengths
    return (
        f"7-DOF {side} human arm, ISB / MoBL-ARMS joint conventions, base at the {side} shoulder: X forward, "
        f"Y left, Z up. Segments [m]: upper_arm {upper_arm:.4f}, forearm {forearm:.4f}, hand {hand:.4f}."
    )


def human_arm(
    side: str = "left",
    height: float | None = None,
    lengths: Mapping[str, float] | None = None,
    limits: list[tuple[float, float]] | None = None,
) -> ArmModel:
    """The anatomical arm for ``side``, scaled by ``height`` [m] or explicit segment ``lengths`` [m].

    Zero posture: arm hanging, elbow straight, forearm in neutral (thumb forward, palm toward the body),
    wrist straight. Hand frame: z toward the fingertips, x out of the palm, y = z x x (toward the little finger
    on the left hand, the thumb on the right).
    """
    if side not in ("left", "right"):
        raise InvalidModelError(f"side must be 'left' or 'right', got {side!r}")
    segments = segment_lengths(height, lengths)
    upper_arm, forearm, hand = segments
    d = (0.0, 0.0, upper_arm, 0.0, forearm, 0.0, 0.0)
    joints = tuple(
        Joint(
            name=name,
            a=0.0,
            alpha=float(np.radians(alpha)),
            d=di,
            theta_offset=float(np.radians(offset)),
            lower=lo,
            upper=hi,
        )
        for name, alpha, offset, di, (lo, hi) in zip(
            JOINT_NAMES, _ANATOMICAL_ALPHAS_DEG, _ANATOMICAL_OFFSETS_DEG, d, _limits_rad(limits), strict=True
        )
    )
    left = ArmModel(
        name="Human arm (left)",
        dh_convention="modified",
        joints=joints,
        base=homogeneous(np.diag([1.0, -1.0, -1.0])),  # joint 1 turns about the downward vertical
        tool=homogeneous(_HAND_IN_J7, np.array([hand, 0.0, 0.0])),  # z7 is the deviation axis
        id="human-arm-left",
        description=_describe("left", segments),
        coupled_limits=(humeral_rotation_limit(),),
        wrist_region=wrist_region(),
    )
    if side == "left":
        return left
    return mirror_model(left, "Human arm (right)", "human-arm-right", _describe("right", segments))


#: Which way is medial along the world Y axis (+1: the left arms, whose +Y points to the body; -1: the right arm).
MEDIAL_SIGN = {"human-arm-left": 1.0, "human-arm-right": -1.0, "human-arm-seed": 1.0}


def medial_sign(model: ArmModel) -> float | None:
    """+1 or -1 for a built-in human arm (see ``MEDIAL_SIGN``), None for any other model."""
    return MEDIAL_SIGN.get(model.id or "")


def seed_arm(
    height: float | None = None,
    lengths: Mapping[str, float] | None = None,
    limits: list[tuple[float, float]] | None = None,
) -> ArmModel:
    """The seed thesis's left-arm chain and frames exactly (no joint limits unless ``limits`` [rad] are given)."""
    upper_arm, forearm, hand = segment_lengths(height, lengths)
    bounds = limits if limits is not None else [(-np.inf, np.inf)] * 7
    d = (0.0, 0.0, upper_arm, 0.0, forearm, 0.0, 0.0)
    joints = tuple(
        Joint(name=name, a=0.0, alpha=float(np.radians(alpha)), d=di, lower=lo, upper=hi)
        for name, alpha, di, (lo, hi) in zip(_SEED_NAMES, _SEED_ALPHAS_DEG, d, bounds, strict=True)
    )
    return ArmModel(
        name="Human arm (left), seed-004 chain",
        dh_convention="modified",
        joints=joints,
        tool=homogeneous(translation=np.array([0.0, 0.0, hand])),
        id="human-arm-seed",
        description=(
            "The thesis's 7-DOF left arm (Bazaine Zea 1999) with its own frames: base at the left shoulder, "
            f"X forward, Y left, Z up, q = 0 hanging with the palm forward; no joint limits. Segments [m]: "
            f"upper_arm {upper_arm:.4f}, forearm {forearm:.4f}, hand {hand:.4f}."
        ),
    )

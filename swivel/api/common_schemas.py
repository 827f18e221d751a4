"""The request parts every route shares (SI units, radians; NaN and Infinity rejected): the strict base, vectors,
poses and model references. Re-exported by :mod:`swivel.api.schemas`."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Discriminator, Field, Tag

from swivel.kinematics.model import MAX_ANGLE, MAX_LENGTH

Vector3 = Annotated[list[float], Field(min_length=3, max_length=3)]
Quaternion = Annotated[list[float], Field(min_length=4, max_length=4, description="unit quaternion [w, x, y, z]")]
Row4 = Annotated[list[float], Field(min_length=4, max_length=4)]
Matrix4 = Annotated[list[Row4], Field(min_length=4, max_length=4, description="4x4 homogeneous transform [m]")]
JointVector = Annotated[list[float], Field(min_length=7, max_length=7, description="joint values [rad]")]
#: A swivel angle from a request [rad]: bounded (a larger one is a unit mistake), wrapped to (-pi, pi].
PhiIn = Annotated[float, Field(ge=-MAX_ANGLE, le=MAX_ANGLE, description="swivel angle [rad], |phi| <= 1000")]


class Strict(BaseModel):
    """Base of every request schema: unknown fields, non-finite numbers and values of another JSON type are
    validation errors (strict: ``false`` or ``"0.1"`` is not a number, ``"off"`` not a boolean; an integer is a
    number)."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, strict=True)


class MatrixPose(Strict):
    matrix: Matrix4 = Field(
        description="transform_hand_to_world [m]: rotation block orthonormal to 1e-3 (the nearest rotation is "
        "used), last row [0, 0, 0, 1]",
        examples=[
            [
                [-0.3974, 0.3956, 0.828, 0.624],
                [-0.881, -0.4168, -0.2237, 0.0172],
                [0.2566, -0.8184, 0.5142, 0.1112],
                [0, 0, 0, 1],
            ]
        ],
    )


class PositionQuaternionPose(Strict):
    position: Vector3 = Field(description="hand position in the model's world frame [m]")
    quaternion: Quaternion


class AnatomicalPose(Strict):
    """A hand pose in anatomical terms (human models): unit vectors in the model's base frame."""

    position: Vector3 = Field(description="hand (grip) point in the model's world frame [m]")
    palm_normal: Vector3 = Field(description="outward normal of the palm (the hand frame's x), unit")
    fingers: Vector3 = Field(description="wrist-to-fingertips direction (the hand frame's z), unit, normal to palm")


def _pose_kind(value: object) -> str:
    if isinstance(value, dict):
        if "matrix" in value:
            return "matrix"
        return "anatomical" if "palm_normal" in value or "fingers" in value else "position_quaternion"
    if isinstance(value, AnatomicalPose):
        return "anatomical"
    return "matrix" if isinstance(value, MatrixPose) else "position_quaternion"


Pose = Annotated[
    Annotated[MatrixPose, Tag("matrix")]
    | Annotated[PositionQuaternionPose, Tag("position_quaternion")]
    | Annotated[AnatomicalPose, Tag("anatomical")],
    Discriminator(_pose_kind),
    Field(
        description='{"matrix": 4x4}, {"position": [3], "quaternion": [w, x, y, z]}, or for human models '
        '{"position": [3], "palm_normal": [3], "fingers": [3]}'
    ),
]


class Lengths(Strict):
    upper_arm: float | None = Field(None, gt=0, description="shoulder to elbow centre [m]")
    forearm: float | None = Field(None, gt=0, description="elbow to wrist centre [m]")
    hand: float | None = Field(None, gt=0, description="wrist centre to grip point [m]")


class BuiltinOverride(Strict):
    id: str = Field(examples=["human-arm-left"])
    height: float | None = Field(None, gt=0, description="stature [m]; segment lengths from ratios")
    lengths: Lengths | None = None
    limits: (
        Annotated[list[Annotated[list[float], Field(min_length=2, max_length=2)]], Field(min_length=7, max_length=7)]
        | None
    ) = Field(None, description="[[lower, upper] x 7] [rad]")


class InlineJoint(Strict):
    name: str = Field(min_length=1, max_length=64)
    a: float = Field(0.0, ge=-MAX_LENGTH, le=MAX_LENGTH, description="DH link length [m]")
    alpha: float = Field(0.0, description="DH link twist [rad]")
    d: float = Field(0.0, ge=-MAX_LENGTH, le=MAX_LENGTH, description="DH link offset [m]")
    theta_offset: float = Field(0.0, description="added to the joint variable [rad]")
    lower: float | None = Field(None, description="lower limit [rad] (none: unlimited)")
    upper: float | None = Field(None, description="upper limit [rad] (none: unlimited)")
    velocity: float | None = Field(None, gt=0, description="velocity limit [rad/s]")


class CoupledLimitIn(Strict):
    name: str = Field(min_length=1, max_length=64, examples=["humeral_rotation"])
    coefficients: JointVector = Field(
        description="c in lower <= c . q <= upper; exact solver: +-1 on joints 1 and 3 or on 5 and 7",
        examples=[[1, 0, 1, 0, 0, 0, 0]],
    )
    lower: float = Field(ge=-MAX_ANGLE, le=MAX_ANGLE, description="[rad]")
    upper: float = Field(ge=-MAX_ANGLE, le=MAX_ANGLE, description="[rad], less than a turn above lower")


class WristRegionIn(Strict):
    name: str = Field("wrist_region", min_length=1, max_length=64)
    flexion: tuple[float, float] = Field(
        description="q6 bounds on its axis [rad]: lower in (-pi/2, 0), upper in (0, pi/2)", examples=[[-1.22, 1.4]]
    )
    deviation: tuple[float, float] = Field(
        description="q7 bounds on its axis [rad], likewise", examples=[[-0.35, 0.52]]
    )


class InlineModel(Strict):
    name: str = Field("inline model", max_length=128)
    dh_convention: Literal["modified", "standard"]
    joints: Annotated[list[InlineJoint], Field(min_length=7, max_length=7)]
    coupled_limits: Annotated[list[CoupledLimitIn], Field(max_length=8)] | None = Field(
        None, description="limits on linear combinations of joints (the combination compared modulo 2 pi)"
    )
    wrist_region: WristRegionIn | None = Field(
        None,
        description="a quarter-ellipse region of the forearm axis seen from the hand instead of the corners of "
        "the q6 x q7 box (docs/human-arm.md); needs joints 6, 7 perpendicular to each other and to joint 5",
    )
    base: MatrixPose | None = Field(None, description="transform_chain_base_to_world")
    tool: MatrixPose | None = Field(None, description="transform_hand_to_last_DH_frame")
    up: Vector3 | None = Field(None, description="swivel reference direction in the world frame (default +Z)")


def _model_kind(value: object) -> str:
    if isinstance(value, str):
        return "id"
    if isinstance(value, dict):
        return "inline" if "joints" in value else "override"
    return "inline" if isinstance(value, InlineModel) else "override"


ModelRef = Annotated[
    Annotated[str, Tag("id")] | Annotated[BuiltinOverride, Tag("override")] | Annotated[InlineModel, Tag("inline")],
    Discriminator(_model_kind),
    Field(
        description='a built-in id, a built-in with overrides ({"id", "height" | "lengths" | '
        '"limits"}), or an inline DH definition ({"name", "dh_convention", "joints"})',
        examples=["human-arm-left"],
    ),
]

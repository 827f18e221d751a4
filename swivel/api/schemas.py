"""Request and response schemas of the HTTP API (SI units, radians). NaN and Infinity are rejected."""

from __future__ import annotations

from typing import Annotated, Any, Literal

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


class InlineModel(Strict):
    name: str = Field("inline model", max_length=128)
    dh_convention: Literal["modified", "standard"]
    joints: Annotated[list[InlineJoint], Field(min_length=7, max_length=7)]
    coupled_limits: Annotated[list[CoupledLimitIn], Field(max_length=8)] | None = Field(
        None, description="limits on linear combinations of joints (the combination compared modulo 2 pi)"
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


_POSE_EXAMPLE = {
    "matrix": [
        [-0.3974, 0.3956, 0.828, 0.624],
        [-0.881, -0.4168, -0.2237, 0.0172],
        [0.2566, -0.8184, 0.5142, 0.1112],
        [0, 0, 0, 1],
    ]
}


def _examples(*bodies: Any) -> Any:
    """``json_schema_extra`` with request examples for /docs (each one is exercised by the API tests)."""
    return {"examples": list(bodies)}


class FKRequest(Strict):
    model_config = ConfigDict(
        json_schema_extra=_examples(
            {"model": "human-arm-left", "q": [0.1745, 1.3963, 0.3491, 0.6981, 0.7854, 0.1745, 0.0]}
        )
    )

    model: ModelRef
    q: JointVector = Field(examples=[[0.3, 1.2, 0.0, 1.4, 0.0, 0.2, 0.0]])


class PoseOut(BaseModel):
    matrix: list[list[float]] = Field(description="transform_hand_to_world, 4x4 [m]")
    position: list[float] = Field(description="[m]")
    quaternion: list[float] = Field(description="[w, x, y, z], w >= 0")


class Points(BaseModel):
    shoulder: list[float] = Field(description="shoulder centre [m]")
    elbow: list[float] = Field(description="elbow centre [m]")
    wrist: list[float] = Field(description="wrist centre [m]")
    hand: list[float] = Field(description="hand (tool) point [m]")


class LimitViolation(BaseModel):
    """A joint (or a coupled combination) outside its limits."""

    name: str = Field(description="joint name, or the coupled limit's name")
    # Defaults: some routes leave out null fields (response_model_exclude_none), so these may be absent.
    joint: int | None = Field(None, description="1-based joint index; null or absent for a coupled limit")
    value: float = Field(description="the value [rad] (a coupled combination wrapped next to its bounds)")
    lower: float | None = Field(None, description="[rad]; null or absent when unlimited")
    upper: float | None = Field(None, description="[rad]; null or absent when unlimited")


class FKResponse(BaseModel):
    pose: PoseOut
    points: Points
    within_limits: bool = Field(description="every joint and coupled limit holds")
    outside: list[LimitViolation] = Field(description="the joints and coupled limits outside their limits")
    hint: str | None = Field(None, description="e.g. joint values that look like degrees")
    phi: float | None = Field(description="swivel angle [rad] in (-pi, pi]; null when the arm is straight")
    phi_reference: Literal["up", "fallback"] = Field(
        description="'fallback' when the shoulder-wrist line is parallel to up (see docs/conventions.md)"
    )


class MaxMargin(Strict):
    type: Literal["max_margin"] = "max_margin"


class ClosestPhi(Strict):
    type: Literal["closest_phi"]
    phi: PhiIn = Field(description="preferred swivel angle [rad], |phi| <= 1000")


class ClosestQ(Strict):
    type: Literal["closest_q"]
    q: JointVector = Field(description="reference configuration [rad]")
    joint_weights: JointVector | None = Field(None, description="weights of sum w_j (q_j - q_ref_j)^2 (default 1)")


class Natural(Strict):
    type: Literal["natural"]
    head: Vector3 | None = Field(None, description="virtual head target [m, world frame]; default from the model")


class Weighted(Strict):
    type: Literal["weighted"]
    margin_weight: float = Field(0.0, ge=0, description="weight of -(limit margin)")
    phi_weight: float = Field(0.0, ge=0, description="weight of (phi - phi_target)^2 [1/rad^2]")
    q_weight: float = Field(0.0, ge=0, description="weight of sum w_j (q_j - q_ref_j)^2 [1/rad^2]")
    phi: PhiIn | None = Field(None, description="phi target [rad] of the phi term, |phi| <= 1000")
    natural: bool = Field(False, description="use the natural-posture prediction as the phi target")
    head: Vector3 | None = None
    q: JointVector | None = Field(None, description="reference configuration [rad] of the q term")
    joint_weights: JointVector | None = None


ObjectiveSpec = Annotated[
    MaxMargin | ClosestPhi | ClosestQ | Natural | Weighted,
    Field(discriminator="type", description="how to choose phi when it is not given (default max_margin)"),
]


class IKRequest(Strict):
    model_config = ConfigDict(
        json_schema_extra=_examples(
            {"model": "human-arm-left", "pose": _POSE_EXAMPLE},
            {"model": "human-arm-left", "pose": _POSE_EXAMPLE, "phi": -2.7958},
            {
                "model": {"id": "human-arm-right", "height": 1.68},
                "pose": {"position": [0.45, -0.05, 0.05], "quaternion": [0.5, 0.5, 0.5, 0.5]},
                "objective": {"type": "natural"},
            },
            {
                "model": "kuka-iiwa14",
                "pose": {"position": [0.5, 0.1, 0.5], "quaternion": [0, 1, 0, 0]},
                "objective": {"type": "closest_q", "q": [0, 0.5, 0, -1.2, 0, 1.0, 0]},
            },
        )
    )

    model: ModelRef
    pose: Pose
    phi: PhiIn | None = Field(
        None,
        description="swivel angle [rad], |phi| <= 1000, wrapped to (-pi, pi]; omit it to optimise phi against the "
        "joint limits",
        examples=[-2.7958],
    )
    objective: ObjectiveSpec | None = Field(None, description="used when phi is omitted (default max_margin)")
    respect_limits: bool = Field(True, description="with phi: return only solutions within the joint limits")


class Branch(BaseModel):
    shoulder: Literal[1, -1] = Field(description="sign of sin(theta2) (built-ins)")
    elbow: Literal[1, -1] = Field(description="sign of sin(theta4)")
    wrist: Literal[1, -1] = Field(description="sign of sin(theta6)")


class IKSolution(BaseModel):
    q: list[float] = Field(description="joint values [rad], the representative inside the limits when one exists")
    limit_margin: float = Field(
        description="smallest distance of a joint to its nearer limit / its half-range "
        "(1 = all centred, 0 = at a limit, < 0 outside)"
    )
    phi: float = Field(description="swivel angle [rad] in (-pi, pi]")
    branch: Branch
    within_limits: bool
    position_error: float = Field(description="|p_FK(q) - p_target| [m]")
    orientation_error: float = Field(description="angle of R_FK(q)^T R_target [rad]")
    singular: list[Literal["shoulder", "elbow", "wrist", "phi_reference"]] = Field(
        description="degenerate cases met: shoulder/wrist gimbal (coupled joints share the rotation), straight "
        "arm, shoulder-wrist line parallel to up (fallback reference)"
    )


class FeasiblePhi(BaseModel):
    branch: Branch
    intervals: list[list[float]] = Field(
        description="sorted disjoint [lo, hi] [rad] within [-pi, pi] where every joint is inside its limits"
    )


class BranchViolations(BaseModel):
    branch: Branch
    outside: list[LimitViolation]


class IKResponse(BaseModel):
    solutions: list[IKSolution] = Field(
        description="with phi: the branches at phi; without: the best first, then "
        "the best of each other feasible branch"
    )
    feasible_phi: list[FeasiblePhi] | None = Field(
        None, description="without phi, or with a phi where no branch is within the limits: the exact feasible sets"
    )
    phi_requested: float | None = Field(
        None, description="the phi sent [rad] when it lay outside (-pi, pi]: solutions carry it wrapped"
    )
    detail: str | None = Field(None, description="with phi and no solution within the limits: why")
    outside: list[BranchViolations] | None = Field(
        None, description="with phi and no solution within the limits: each branch's joints outside"
    )


class BatchRequest(Strict):
    model_config = ConfigDict(
        json_schema_extra=_examples(
            {
                "model": "kuka-iiwa14",
                "poses": [
                    {"position": [0.5, 0.1, 0.5], "quaternion": [0, 1, 0, 0]},
                    {"position": [0.5, 0.15, 0.5], "quaternion": [0, 1, 0, 0]},
                ],
                "sequence": True,
            }
        )
    )

    model: ModelRef
    poses: Annotated[list[Pose], Field(min_length=1, max_length=100_000)]
    objective: ObjectiveSpec | None = None
    sequence: bool = Field(False, description="each pose after the first uses closest_q to the previous answer")


class BatchResult(BaseModel):
    status: Literal["ok", "unreachable", "infeasible"]
    solution: IKSolution | None
    detail: str | None = None


class BatchResponse(BaseModel):
    results: list[BatchResult]


class SweepRequest(Strict):
    model_config = ConfigDict(json_schema_extra=_examples({"model": "human-arm-left", "pose": _POSE_EXAMPLE}))

    model: ModelRef
    pose: Pose
    step: float = Field(0.0174532925199433, gt=1e-4, le=0.5, description="phi step [rad] (default 1 deg)")


class SweepBranch(BaseModel):
    branch: Branch
    q: list[list[float]] = Field(description="joint values [rad] per phi, unwrapped along phi for display")
    within_limits: list[bool]
    intervals: list[list[float]] = Field(description="exact feasible phi intervals [rad]")


class SweepResponse(BaseModel):
    phi: list[float] = Field(description="[rad]")
    joint_names: list[str]
    limits: list[list[float | None]] = Field(description="[lower, upper] [rad] per joint; null when unlimited")
    branches: list[SweepBranch]


class JointOut(BaseModel):
    name: str
    a: float = Field(description="[m]")
    alpha: float = Field(description="[rad]")
    d: float = Field(description="[m]")
    theta_offset: float = Field(description="[rad]")
    lower: float | None = Field(description="[rad]; null when unlimited")
    upper: float | None = Field(description="[rad]; null when unlimited")
    velocity: float | None = Field(description="[rad/s]")


class ModelSummary(BaseModel):
    id: str
    name: str
    dof: int
    srs: bool = Field(description="closed-form IK applies")
    description: str


class CoupledLimitOut(BaseModel):
    name: str
    coefficients: list[float]
    lower: float = Field(description="[rad]")
    upper: float = Field(description="[rad]")


class ModelDetail(ModelSummary):
    dh_convention: Literal["modified", "standard"]
    joints: list[JointOut]
    coupled_limits: list[CoupledLimitOut] = Field(description="limits on linear combinations of joints")
    base: list[list[float]] = Field(description="transform_chain_base_to_world")
    tool: list[list[float]] = Field(description="transform_hand_to_last_DH_frame")
    up: list[float]


class ModelList(BaseModel):
    models: list[ModelSummary]


class Problem(BaseModel):
    """RFC 9457 problem details."""

    type: str = Field(examples=["/problems/unreachable"])
    title: str
    status: int
    detail: str
    instance: str | None = None
    errors: list[dict[str, object]] | None = Field(None, description="field-level validation errors")
    request_id: str | None = Field(None, description="the X-Request-ID of the request, to quote in reports")


class ProblemType(BaseModel):
    """What a problem ``type`` means."""

    type: str = Field(examples=["/problems/unreachable"])
    title: str
    status: int
    description: str

"""Request and response schemas of the HTTP API (SI units, radians). NaN and Infinity are rejected."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from swivel.api.common_schemas import AnatomicalPose as AnatomicalPose
from swivel.api.common_schemas import BuiltinOverride as BuiltinOverride
from swivel.api.common_schemas import CoupledLimitIn as CoupledLimitIn
from swivel.api.common_schemas import InlineJoint as InlineJoint
from swivel.api.common_schemas import InlineModel as InlineModel
from swivel.api.common_schemas import JointVector as JointVector
from swivel.api.common_schemas import Lengths as Lengths
from swivel.api.common_schemas import Matrix4 as Matrix4
from swivel.api.common_schemas import MatrixPose as MatrixPose
from swivel.api.common_schemas import ModelRef as ModelRef
from swivel.api.common_schemas import PhiIn as PhiIn
from swivel.api.common_schemas import Pose as Pose
from swivel.api.common_schemas import PositionQuaternionPose as PositionQuaternionPose
from swivel.api.common_schemas import Quaternion as Quaternion
from swivel.api.common_schemas import Row4 as Row4
from swivel.api.common_schemas import Strict as Strict
from swivel.api.common_schemas import Vector3 as Vector3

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


class WristRegionOut(BaseModel):
    name: str
    flexion: tuple[float, float] = Field(description="q6 bounds on its axis [rad] (extension, flexion)")
    deviation: tuple[float, float] = Field(description="q7 bounds on its axis [rad] (radial, ulnar)")


class ModelDetail(ModelSummary):
    dh_convention: Literal["modified", "standard"]
    joints: list[JointOut]
    coupled_limits: list[CoupledLimitOut] = Field(description="limits on linear combinations of joints")
    wrist_region: WristRegionOut | None = Field(
        None, description="the region of the wrist's tilt (quarter-ellipse cones), besides the boxes of q6 and q7"
    )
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

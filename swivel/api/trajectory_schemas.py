"""Request and response schemas of the trajectory endpoints (SI units, radians, seconds)."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Discriminator, Field

from swivel.api.schemas import JointVector, ModelRef, PhiIn, Pose, PoseOut, Strict, _examples

PositiveVector = Annotated[list[Annotated[float, Field(gt=0)]], Field(min_length=7, max_length=7)]
MAX_WAYPOINTS = 1_000
MAX_POSES = 100_000

Include = Literal["phi", "hand_pose"]


class JointLimitsSpec(Strict):
    velocity: PositiveVector | None = Field(None, description="|qd| per joint [rad/s] (default: the model's)")
    acceleration: PositiveVector = Field(description="|qdd| per joint [rad/s^2]")
    jerk: PositiveVector = Field(description="|qddd| per joint [rad/s^3]")


class StateSpec(Strict):
    velocity: JointVector | None = Field(None, description="[rad/s] (default 0)")
    acceleration: JointVector | None = Field(None, description="[rad/s^2] (default 0)")


_LIMITS_EXAMPLE = {
    "velocity": [1.4835, 1.4835, 1.7453, 1.309, 2.2689, 2.3562, 2.3562],
    "acceleration": [5, 5, 5, 5, 5, 5, 5],
    "jerk": [50, 50, 50, 50, 50, 50, 50],
}


class JointTrajectoryRequest(Strict):
    model_config = ConfigDict(
        json_schema_extra=_examples(
            {
                "model": "kuka-iiwa14",
                "waypoints": [
                    [0, 0, 0, 0, 0, 0, 0],
                    [0.5, 0.3, 0, -1.0, 0, 0.5, 0],
                    [1.0, 0.6, 0.2, -1.4, 0.3, 0.8, 0],
                ],
                "limits": _LIMITS_EXAMPLE,
                "sample_rate": 100,
            }
        )
    )

    model: ModelRef
    waypoints: list[JointVector] = Field(
        min_length=2, max_length=MAX_WAYPOINTS, description="joint configurations to pass through exactly [rad]"
    )
    limits: JointLimitsSpec
    start: StateSpec | None = Field(None, description="state at the first waypoint (default rest)")
    target: StateSpec | None = Field(None, description="state at the last waypoint (default rest)")
    optimise: bool = Field(True, description="choose pass-through velocities (false: stop at every waypoint)")
    duration: float | None = Field(
        None,
        gt=0,
        le=1e6,
        description="total time to take [s], at least the minimum (the fastest plan is stretched in time); "
        "a shorter one is a 422 giving the minimum",
    )
    sample_rate: float = Field(100.0, gt=0, le=10_000, description="[Hz]")
    include: list[Include] = Field(default_factory=list, description="extra per-sample outputs")


class FixedPhi(Strict):
    type: Literal["fixed"]
    phi: PhiIn = Field(description="[rad], |phi| <= 1000")


class InterpolatePhi(Strict):
    type: Literal["interpolate"]
    phis: list[PhiIn] = Field(min_length=2, description="one swivel angle per pose [rad], linear in between")


class ClosestQPhi(Strict):
    type: Literal["closest_q"]


class MaxMarginPhi(Strict):
    type: Literal["max_margin"]


PhiPolicySpec = Annotated[FixedPhi | InterpolatePhi | ClosestQPhi | MaxMarginPhi, Discriminator("type")]


class CartesianLimitsSpec(Strict):
    speed: float | None = Field(None, gt=0, description="hand speed bound [m/s]")
    acceleration: float | None = Field(None, gt=0, description="hand acceleration bound [m/s^2]")


_HAND_QUATERNION = [0.7399, 0.1469, 0.3352, -0.5644]
_LINE_POSES = [  # a 15 cm reach to the side and down, hand orientation held
    {"position": [0.342, -0.05, 0.237], "quaternion": _HAND_QUATERNION},
    {"position": [0.342, 0.1, 0.137], "quaternion": _HAND_QUATERNION},
]


class CartesianTrajectoryRequest(Strict):
    model_config = ConfigDict(
        json_schema_extra=_examples(
            {
                "model": "human-arm-left",
                "poses": _LINE_POSES,
                "interpolation": "linear",
                "phi_policy": {"type": "closest_q"},
                "q0": [0.9774, 1.5184, -0.8203, 1.8675, -0.2618, -0.0524, 0.192],
                "limits": {"velocity": [2] * 7, "acceleration": [10] * 7, "jerk": [100] * 7},
                "cartesian_limits": {"speed": 0.3},
                "sample_rate": 100,
                "include": ["phi", "hand_pose"],
            }
        )
    )

    model: ModelRef
    poses: list[Pose] = Field(min_length=2, max_length=MAX_POSES, description="hand poses along the path")
    interpolation: Literal["linear", "none"] = Field(
        "linear",
        description="linear: straight lines between poses, slerped orientation, stopping at each pose; "
        "none: the poses are a dense path travelled without stopping",
    )
    phi_policy: PhiPolicySpec = Field(default_factory=lambda: ClosestQPhi(type="closest_q"))
    q0: JointVector | None = Field(None, description="reference configuration for the start [rad]")
    limits: JointLimitsSpec
    cartesian_limits: CartesianLimitsSpec | None = None
    sample_rate: float = Field(100.0, gt=0, le=10_000, description="[Hz]")
    include: list[Include] = Field(default_factory=list, description="extra per-sample outputs")


class SamplesOut(BaseModel):
    t: list[float] = Field(description="sample times [s], every waypoint instant included")
    q: list[list[float]] = Field(description="[rad] per sample")
    qd: list[list[float]] = Field(description="[rad/s]")
    qdd: list[list[float]] = Field(description="[rad/s^2]")
    qddd: list[list[float]] = Field(description="[rad/s^3], piecewise constant")
    phi: list[float | None] | None = Field(
        None, description="swivel angle [rad] per sample (include phi); null where undefined (a straight arm)"
    )
    hand_pose: list[PoseOut] | None = Field(None, description="hand pose per sample (include hand_pose)")


class TrajectoryResponse(BaseModel):
    duration: float = Field(description="[s]")
    waypoint_times: list[float] = Field(description="instant each waypoint (or given pose) is reached [s]")
    joint_names: list[str]
    samples: SamplesOut
    stop_and_go_duration: float | None = Field(
        None, description="joint plans: duration if stopping at each waypoint [s]"
    )
    minimum_duration: float | None = Field(None, description="joint plans: duration of the fastest plan found [s]")
    branch: int | None = Field(None, description="Cartesian plans: the closed-form branch followed")

"""Request and response schemas of ``POST /v1/ik/numeric`` (SI units, radians; NaN and Infinity rejected)."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Discriminator, Field, Tag

from swivel.api.schemas import ModelRef, PhiIn, Pose, Strict
from swivel.solvers.numeric.solve import NumericIKInput
from swivel.solvers.numeric.urdf import MAX_URDF_BYTES

#: The defaults, declared once (the core's): the schemas below show them.
DEFAULTS = NumericIKInput()

#: Server-side cap on ``max_time`` [s]: a request cannot hold a worker longer than this.
MAX_TIME_CAP = 10.0


def _examples(*bodies: Any) -> Any:
    """``json_schema_extra`` with request examples for /docs (each is exercised by tests/test_numeric_api.py)."""
    return {"examples": list(bodies)}


_IIWA_POSE = {"position": [0.5, 0.1, 0.5], "quaternion": [0, 1, 0, 0]}
# A 7-joint URDF chain (alternating z and y axes, 0.2 m links), so that generated requests reach URDF parsing.
_URDF_EXAMPLE = {
    "urdf": '<robot name="seven">'
    + "".join(f'<link name="l{i}"/>' for i in range(8))
    + "".join(
        f'<joint name="j{i + 1}" type="revolute"><parent link="l{i}"/><child link="l{i + 1}"/>'
        f'<origin xyz="0 0 {0.2 if i else 0.1}"/><axis xyz="0 {i % 2} {1 - i % 2}"/>'
        '<limit lower="-2.9" upper="2.9" effort="1" velocity="2"/></joint>'
        for i in range(7)
    )
    + "</robot>",
    "base_link": "l0",
    "tip_link": "l7",
}


class UrdfModel(Strict):
    urdf: str = Field(max_length=MAX_URDF_BYTES, description="URDF text (no DOCTYPE or entities)")
    base_link: str = Field(min_length=1, max_length=256, description="the chain's base link (the world frame)")
    tip_link: str = Field(min_length=1, max_length=256, description="the chain's tip link (the hand frame)")


def _numeric_model_kind(value: object) -> str:
    if isinstance(value, dict):
        return "urdf" if "urdf" in value else "dh"
    return "urdf" if isinstance(value, UrdfModel) else "dh"


NumericModelRef = Annotated[
    Annotated[ModelRef, Tag("dh")] | Annotated[UrdfModel, Tag("urdf")],
    Discriminator(_numeric_model_kind),
    Field(
        description="as for /v1/ik (a built-in id, overrides, an inline DH model), or a URDF chain "
        '{"urdf", "base_link", "tip_link"} with 6 to 10 revolute joints',
        examples=["kuka-iiwa14"],
    ),
]


class Weights(Strict):
    position: float = Field(DEFAULTS.position_weight, ge=0, description="weight of |p - p*|^2 [1/m^2]")
    orientation: float = Field(
        DEFAULTS.orientation_weight, ge=0, description="weight of the rotation error; 0: position only"
    )
    reference: float = Field(
        DEFAULTS.reference_weight, ge=0, description="ipopt: weight of |q - q0|^2 [1/rad^2] (needs q0)"
    )
    margin: float = Field(
        DEFAULTS.margin_weight, ge=0, description="ipopt: weight pulling joints to the middle of their limits"
    )
    posture: float = Field(
        DEFAULTS.posture_weight, ge=0, description="mink: posture-task cost (toward q0 or the limits' centre)"
    )


class Tolerance(Strict):
    position: float = Field(DEFAULTS.position_tolerance, gt=0, le=0.1, description="success threshold [m]")
    orientation: float = Field(
        DEFAULTS.orientation_tolerance, gt=0, le=1.0, description="success threshold [rad] (also on phi)"
    )


AxisBound = Annotated[float, Field(gt=0)] | None


class AxisTolerance(Strict):
    position: Annotated[list[AxisBound], Field(min_length=3, max_length=3)] | None = Field(
        None,
        description="bounds [tx, ty, tz] [m] on |p_FK - p_target| per axis of `frame`; null entry: free; "
        "omitted: each tolerance.position",
    )
    orientation: Annotated[list[AxisBound], Field(min_length=3, max_length=3)] | None = Field(
        None,
        description="bounds [rx, ry, rz] [rad] on the rotation vector of R_target^T R_FK (frame target) or "
        "R_FK R_target^T (frame world) per axis; null entry or >= pi: free; omitted: each tolerance.orientation",
    )
    frame: Literal["target", "world"] = Field("target", description="the target's hand frame, or the world frame")


class NumericIKRequest(Strict):
    model_config = ConfigDict(
        json_schema_extra=_examples(
            {"model": "kuka-iiwa14", "pose": _IIWA_POSE, "method": "ipopt"},
            {"model": "kuka-iiwa14", "pose": _IIWA_POSE, "method": "ipopt", "phi": 0.5, "all": True},
            {
                "model": "kuka-iiwa14",
                "pose": _IIWA_POSE,
                "method": "mink",
                "q0": [0, 0.5, 0, -1.2, 0, 1.0, 0],
                "tolerance": {"position": 1e-6, "orientation": 1e-6},
                "max_time": 0.5,
            },
            {
                "model": "kuka-iiwa14",
                "pose": _IIWA_POSE,
                "method": "ipopt",
                "axis_tolerance": {"position": [1e-6, 1e-6, 1e-6], "orientation": [1e-6, 1e-6, None]},
            },
            {  # mink with a fixed joint (lower == upper) and costs six decades apart
                "model": {"id": "kuka-iiwa14", "limits": [[-2.9, 2.9], [0.5, 0.5], *[[-2.0, 2.0]] * 5]},
                "pose": _IIWA_POSE,
                "method": "mink",
                "weights": {"position": 1e6, "orientation": 1.0, "posture": 1e-3},
                "max_time": 0.3,
            },
            {"model": _URDF_EXAMPLE, "pose": {"position": [0.1, 0.2, 0.5], "quaternion": [1, 0, 0, 0]}},
            {"model": _URDF_EXAMPLE, "pose": _IIWA_POSE, "method": "mink", "max_time": 0.3},
        )
    )

    model: NumericModelRef
    pose: Pose
    method: Literal["ipopt", "mink"] = Field(
        "ipopt", description="ipopt: multi-start optimisation; mink: differential IK iterated from q0"
    )
    q0: Annotated[list[float], Field(min_length=1, max_length=10)] | None = Field(
        None, description="initial guess [rad], one value per joint"
    )
    weights: Weights | None = None
    tolerance: Tolerance | None = None
    phi: PhiIn | None = Field(None, description="ipopt, SRS models: swivel angle [rad] to hold (constraint)")
    phi_interval: Annotated[list[PhiIn], Field(min_length=2, max_length=2)] | None = Field(
        None, description="ipopt, SRS models: [lo, hi] [rad] the swivel angle must lie in"
    )
    max_time: float = Field(
        DEFAULTS.max_time, gt=0, le=MAX_TIME_CAP, description=f"deadline [s], at most {MAX_TIME_CAP}"
    )
    all: bool = Field(False, description="ipopt: run every start and return all distinct solutions")
    starts: int = Field(DEFAULTS.starts, ge=1, le=64, description="ipopt: largest number of starts")
    seed: int = Field(DEFAULTS.seed, ge=0, le=2**32 - 1, description="ipopt: seed of the random starts")
    axis_tolerance: AxisTolerance | None = Field(
        None,
        description="ipopt: per-axis boxes as constraints instead of the full-pose tolerance (weights.position "
        "and weights.orientation then do not apply); e.g. orientation [1e-6, 1e-6, null]: any rotation about the "
        "tool z axis",
    )


class AxisErrorsOut(BaseModel):
    position: list[float] = Field(description="p_FK - p_target [m] in `frame`")
    orientation: list[float] = Field(description="rotation vector [rad] of the orientation error in `frame`")
    frame: Literal["target", "world"]


class NumericSolutionOut(BaseModel):
    q: list[float] = Field(description="joint values [rad]")
    within_limits: bool
    position_error: float = Field(description="|p_FK(q) - p_target| [m]")
    orientation_error: float = Field(description="angle of R_FK(q)^T R_target [rad]")
    phi: float | None = Field(description="swivel angle [rad] of q (DH models; null for URDF or a straight arm)")
    status: str = Field(description="the solver's status (IPOPT's return_status, or mink's converged/...)")
    iterations: int
    start: Literal["q0", "closed_form", "library", "centre", "random"] = Field(description="the start it came from")
    axis_errors: AxisErrorsOut | None = Field(
        None, description="the per-axis errors when axis_tolerance was given (each within its bound), else null"
    )


class NumericIKResponse(BaseModel):
    method: Literal["ipopt", "mink"]
    solutions: list[NumericSolutionOut] = Field(description="solutions within the tolerance, best first")
    starts_tried: int
    elapsed: float = Field(description="solver wall time [s]")

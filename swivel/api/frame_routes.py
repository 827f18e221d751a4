"""``POST /v1/fk/frames``: every joint frame of one or many configurations, for drawing an arm (the viewer)."""

from __future__ import annotations

from typing import Annotated

import anyio.to_thread
import numpy as np
from fastapi import APIRouter, Response
from pydantic import BaseModel, ConfigDict, Field

from swivel.api import schemas
from swivel.api.routes import ERRORS, json_response, limit_out, resolve_model
from swivel.ik import joint_margins
from swivel.kinematics.fk import forward_kinematics, joint_frames

router = APIRouter()

#: Configurations per call: a 10 s trajectory at 100 Hz fits; the answer stays under ~20 MB.
MAX_CONFIGURATIONS = 1_000
#: Up to this many configurations are answered on the event loop (well under a millisecond each).
ON_LOOP = 8


class FramesRequest(schemas.Strict):
    model_config = ConfigDict(
        json_schema_extra=schemas._examples(
            {"model": "kuka-iiwa14", "q": [[0, 0.5, 0, -1.2, 0, 1.0, 0], [0.1, 0.5, 0, -1.2, 0, 1.0, 0]]}
        )
    )

    model: schemas.ModelRef
    q: Annotated[list[schemas.JointVector], Field(min_length=1, max_length=MAX_CONFIGURATIONS)] = Field(
        description=f"joint configurations [rad], at most {MAX_CONFIGURATIONS}"
    )


class JointLimits(BaseModel):
    name: str
    lower: float | None = Field(description="[rad]; null when unlimited")
    upper: float | None = Field(description="[rad]; null when unlimited")


class Configuration(BaseModel):
    frames: list[list[list[float]]] = Field(description="transform_joint_i_to_world per joint, 4x4 [m]")
    pose: list[list[float]] = Field(description="transform_hand_to_world, 4x4 [m]")
    points: schemas.Points
    phi: float | None = Field(description="swivel angle [rad] in (-pi, pi]; null when the arm is straight")
    margins: list[float | None] = Field(
        description="per joint: distance to the nearer limit over the half-range (1 centred, 0 on a limit, "
        "negative outside); null for an unlimited joint or a range of a turn or more"
    )


class FramesResponse(BaseModel):
    joints: list[JointLimits]
    base: list[list[float]] = Field(description="transform_chain_base_to_world, 4x4 [m]")
    up: list[float] = Field(description="the swivel reference direction in the world frame")
    configurations: list[Configuration]


@router.post(
    "/v1/fk/frames",
    response_model=FramesResponse,
    tags=["kinematics"],
    summary="Every joint frame, the hand pose, the arm points and the limit margins of configurations",
    responses=ERRORS,
)
async def fk_frames(request: FramesRequest) -> Response:
    """For drawing an arm: each joint's frame (its z axis is the joint axis), the chain base, the hand pose, the
    shoulder/elbow/wrist/hand points and each joint's limit margin, for up to 1,000 configurations.
    """
    # A few configurations (a viewer's live solve) answer on the event loop like /v1/fk; more go to the pool.
    if len(request.q) <= ON_LOOP:
        return frames_answer(request)
    return await anyio.to_thread.run_sync(frames_answer, request)


def frames_answer(request: FramesRequest) -> Response:
    model = resolve_model(request.model)
    q = np.asarray(request.q, dtype=float)
    frames = joint_frames(model, q)
    fk = forward_kinematics(model, q)
    margins = joint_margins(model, q)
    configurations = [
        Configuration(
            frames=frames[i].tolist(),
            pose=fk.pose[i].tolist(),
            points=schemas.Points(
                shoulder=fk.shoulder[i].tolist(),
                elbow=fk.elbow[i].tolist(),
                wrist=fk.wrist[i].tolist(),
                hand=fk.hand[i].tolist(),
            ),
            phi=float(fk.phi[i]) if fk.phi_defined[i] else None,
            margins=[None if np.isnan(m) else float(m) for m in margins[i]],
        )
        for i in range(q.shape[0])
    ]
    return json_response(
        FramesResponse(
            joints=[JointLimits(name=j.name, lower=limit_out(j.lower), upper=limit_out(j.upper)) for j in model.joints],
            base=model.base.tolist(),
            up=model.up.tolist(),
            configurations=configurations,
        )
    )

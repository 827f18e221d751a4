"""Anatomy routes: anatomical angles of configurations (and back), the OpenSim model of a chain."""

from __future__ import annotations

from typing import Annotated, Any

import numpy as np
from fastapi import APIRouter, Depends, Query, Response

from swivel.anatomy import ISB_NAMES, MOBL_NAMES, anatomical_angles, configuration_from_angles, mobl_to_isb, model_side
from swivel.api import anatomy_schemas as schemas
from swivel.api.limits import check_count, max_batch_poses
from swivel.api.routes import ERRORS, resolve_model
from swivel.models import load_model
from swivel.osim import osim_model

router = APIRouter()

OSIM_MEDIA_TYPE = "application/xml"
_OSIM_RESPONSES: dict[int | str, dict[str, Any]] = {
    200: {"content": {OSIM_MEDIA_TYPE: {}}, "description": "The OpenSim 4 model (.osim XML)"}
}


@router.post(
    "/v1/joint-angles",
    response_model=schemas.JointAnglesResponse,
    response_model_exclude_none=True,
    tags=["anatomy"],
    summary="Anatomical angles (ISB, MoBL-ARMS) of configurations, or the configuration of anatomical angles",
    responses=ERRORS,
)
def joint_angles(
    request: schemas.JointAnglesRequest, max_configurations: Annotated[int, Depends(max_batch_poses)]
) -> schemas.JointAnglesResponse:
    """Per configuration (``q`` or ``qs``): the ISB angles (Wu et al. 2005) and the MoBL-ARMS coordinates read
    from the posture's geometry (FK points and hand frame), with the degenerate cases met. With ``isb`` or
    ``mobl_arms`` instead: the joint values whose posture has those angles (closed-form IK) and the residuals.
    Angles in radians, or degrees with ``degrees``. At most ``SWIVEL_MAX_BATCH_POSES`` configurations.
    """
    model = resolve_model(request.model)
    side = model_side(model, request.side)
    to_rad = np.radians if request.degrees else np.asarray
    inverse = None
    if request.q is not None or request.qs is not None:
        q = np.atleast_2d(to_rad(np.asarray(request.q if request.q is not None else request.qs, dtype=float)))
        check_count("qs", len(q), max_configurations)
    else:
        if request.isb is not None:
            isb = to_rad(np.array([[getattr(request.isb, name) for name in ISB_NAMES]]))
        else:
            mobl = to_rad(np.array([[getattr(request.mobl_arms, name) for name in MOBL_NAMES]]))
            isb = mobl_to_isb(mobl)
        inverse = configuration_from_angles(model, isb, side)
        q = inverse.q
    angles = anatomical_angles(model, q, side)
    out = np.degrees if request.degrees else np.asarray
    isb_out, mobl_out, q_out = out(angles.isb).tolist(), out(angles.mobl_arms).tolist(), out(q).tolist()
    flags = np.stack([angles.shoulder_gimbal, angles.elbow_straight, angles.wrist_gimbal], axis=-1)
    configurations = [
        schemas.JointAnglesOut(
            q=q_out[k],
            isb=schemas.ISBAngles(**dict(zip(ISB_NAMES, isb_out[k], strict=True))),
            mobl_arms=schemas.MoBLAngles(**dict(zip(MOBL_NAMES, mobl_out[k], strict=True))),
            singular=[name for name, flag in zip(("shoulder", "elbow", "wrist"), flags[k], strict=True) if flag],
        )
        for k in range(len(q))
    ]
    if inverse is not None:
        configurations[0].inverse = schemas.InverseOut(
            position_residual=float(inverse.position_residual[0]),
            orientation_residual=float(out(inverse.orientation_residual[0])),
            within_limits=bool(inverse.within_limits[0]),
        )
    return schemas.JointAnglesResponse(side=side, degrees=request.degrees, configurations=configurations)


def _osim_response(text: str, filename: str) -> Response:
    return Response(
        text, media_type=OSIM_MEDIA_TYPE, headers={"Content-Disposition": f'attachment; filename="{filename}.osim"'}
    )


@router.get(
    "/v1/models/{model_id}/osim",
    response_class=Response,
    tags=["models"],
    summary="A built-in model as an OpenSim 4 model (.osim)",
    responses={**_OSIM_RESPONSES, 404: ERRORS[404]},
)
def get_osim(
    model_id: str, clamped: Annotated[bool, Query(description="clamp coordinates to their ranges")] = False
) -> Response:
    """The chain as bodies and pin joints whose coordinates carry the joint names, limits and defaults, with the
    markers ``shoulder``, ``elbow``, ``wrist``, ``hand``, ``hand_x``, ``hand_y`` at Swivel's FK points (see
    docs/opensim.md). OpenSim's ground is the model's world frame (Z up)."""
    model = load_model(model_id)
    return _osim_response(osim_model(model, clamped=clamped), model_id)


@router.post(
    "/v1/models/osim",
    response_class=Response,
    tags=["models"],
    summary="Any model (built-in with overrides, or inline DH) as an OpenSim 4 model (.osim)",
    responses={**_OSIM_RESPONSES, **ERRORS},
)
def post_osim(request: schemas.OsimRequest) -> Response:
    """As ``GET /v1/models/{id}/osim``, for the ``model`` of the body."""
    model = resolve_model(request.model)
    return _osim_response(osim_model(model, clamped=request.clamped), "model")

"""``POST /v1/viewer/phi-grid``: one branch's exact IK solutions at every phi of a grid, drawable, in one answer.

The viewer fetches this when a phi drag starts and then shows, for each slider position, the grid solution at
that phi: a drag costs one request instead of one per input event, and every configuration shown is still an
exact closed-form solution (the hand on its target to round-off). Each grid phi is also what ``POST /v1/ik``
solves at that phi, so a solve at release gives the same joint values.
"""

from __future__ import annotations

import math
from typing import Annotated, Any

import numpy as np
from fastapi import APIRouter, Depends, Response
from pydantic import BaseModel, ConfigDict, Field

from swivel.api import schemas
from swivel.api.poses import parse_pose
from swivel.api.routes import BRANCH_LABELS, ERRORS, feasible_sets, json_response, resolve_model
from swivel.api.work import Work, guarded
from swivel.ik import joint_margins
from swivel.kinematics.fk import forward_kinematics, joint_frames
from swivel.kinematics.rotations import FloatArray
from swivel.solvers.closed_form import BRANCHES, check_reachable, require_srs, solve_at_phi
from swivel.solvers.redundancy import resolve

router = APIRouter()

#: Grid points per turn by default: a 0.5 deg grid (the viewer's slider step).
DEFAULT_POINTS = 720
#: At most this many (0.1 deg); the answer is ~2.3 kB of JSON per point.
MAX_POINTS = 3_600
#: Numbers per grid point: q, 7 frames, pose (3x4 each: the last row is always 0 0 0 1), 4 points, phi, margins.
VALUES_PER_POINT = 7 + 7 * 12 + 12 + 4 * 3 + 1 + 7
#: Grid requests at once (a drag start sends one; they are ~10-50 ms of CPU each).
CONCURRENT = 2


class PhiGridRequest(schemas.Strict):
    model_config = ConfigDict(
        json_schema_extra=schemas._examples(
            {
                "model": "human-arm-left",
                "pose": schemas._POSE_EXAMPLE,
                "branch": {"shoulder": 1, "elbow": 1, "wrist": 1},
                "points": 720,
            }
        )
    )

    model: schemas.ModelRef
    pose: schemas.Pose
    branch: schemas.Branch
    points: int = Field(
        DEFAULT_POINTS,
        ge=4,
        le=MAX_POINTS,
        description=f"grid points per turn: phi_k = -pi + 2 pi k / points [rad], k = 0 .. points - 1, k = 0 as +pi "
        f"(default {DEFAULT_POINTS}: 0.5 deg; at most {MAX_POINTS})",
    )


class PhiGridResponse(BaseModel):
    branch: schemas.Branch
    step: float = Field(description="grid step 2 pi / points [rad]")
    phi: list[float] = Field(description="the grid phi_k = -pi + k step [rad] in (-pi, pi]: phi_0 is +pi")
    q: list[list[float]] = Field(description="per grid phi: the branch's joint values [rad] (as POST /v1/ik)")
    within_limits: list[bool] = Field(description="per grid phi: every joint inside its limits")
    margins: list[list[float | None]] = Field(
        description="per grid phi and joint: distance to the nearer limit over the half-range (1 centred, 0 on a "
        "limit, negative outside); null for an unlimited joint (as POST /v1/fk/frames)"
    )
    frames: list[list[list[list[float]]]] = Field(
        description="per grid phi: transform_joint_i_to_world of each joint, the top 3 rows of 4x4 [m]"
    )
    pose: list[list[list[float]]] = Field(description="per grid phi: FK's transform_hand_to_world, top 3 rows [m]")
    points: dict[str, list[list[float]]] = Field(
        description="per grid phi: the shoulder, elbow, wrist and hand points in the world frame [m]"
    )
    fk_phi: list[float | None] = Field(description="per grid phi: FK's swivel angle of q [rad] in (-pi, pi]")
    min_margin: list[list[float | None]] = Field(
        description="per branch (the order of feasible_phi) and grid phi: the smallest joint margin; null when "
        "every joint is unlimited"
    )
    feasible_phi: list[schemas.FeasiblePhi] = Field(description="exact feasible phi intervals of every branch")


def _nan_to_none(values: FloatArray) -> list[Any]:
    """Nested lists of ``values`` with NaN as None (JSON null)."""
    if values.ndim == 1:
        return [None if math.isnan(v) else v for v in values.tolist()]
    return [_nan_to_none(row) for row in values]


@router.post(
    "/v1/viewer/phi-grid",
    response_model=PhiGridResponse,
    tags=["viewer"],
    summary="One branch's solutions at every phi of a grid, with frames and margins (the viewer's phi drag)",
    responses=ERRORS,
)
def phi_grid(request: PhiGridRequest, work: Annotated[Work, Depends(guarded("viewer", limit=CONCURRENT))]) -> Response:
    """For hand ``pose``: the closed-form solution of ``branch`` at phi_k = -pi + 2 pi k / ``points``, each with its
    joint frames, hand pose, arm points, FK's phi and limit margins; every branch's smallest margin along the
    grid; and the exact feasible intervals. Solutions ignore the limits (the margins show them), like
    ``POST /v1/ik`` with ``respect_limits: false``. An unreachable pose is a 422 ``unreachable``.
    """
    what = f"phi-grid answer values ({VALUES_PER_POINT} per point)"
    work.budget.check(what, request.points * VALUES_PER_POINT, work.budget.answer_values, "SWIVEL_MAX_ANSWER_VALUES")
    model = resolve_model(request.model)
    require_srs(model)
    pose = parse_pose(request.pose, model)
    step = 2 * math.pi / request.points
    phi: FloatArray = -math.pi + step * np.arange(request.points, dtype=np.float64)
    phi[0] = math.pi  # in (-pi, pi], where POST /v1/ik solves: its answer at -pi is the one at +pi
    solved = solve_at_phi(model, np.repeat(pose[None], phi.size, 0), phi)
    check_reachable(model, solved)
    work.deadline.check()
    b = BRANCHES.index((request.branch.shoulder, request.branch.elbow, request.branch.wrist))
    q = solved.q[:, b]
    fk = forward_kinematics(model, q)
    margins = joint_margins(model, solved.q.reshape(-1, model.dof)).reshape(phi.size, len(BRANCHES), model.dof)
    smallest = np.min(np.where(np.isnan(margins), np.inf, margins), axis=2)  # inf: every joint unlimited
    work.deadline.check()
    answer = PhiGridResponse(
        branch=BRANCH_LABELS[b],
        step=step,
        phi=phi.tolist(),
        q=q.tolist(),
        within_limits=solved.within_limits[:, b].tolist(),
        margins=_nan_to_none(margins[:, b]),
        frames=joint_frames(model, q)[:, :, :3].tolist(),
        pose=fk.pose[:, :3].tolist(),
        points={name: getattr(fk, name).tolist() for name in ("shoulder", "elbow", "wrist", "hand")},
        fk_phi=[p if defined else None for p, defined in zip(fk.phi.tolist(), fk.phi_defined.tolist(), strict=True)],
        min_margin=_nan_to_none(np.where(np.isinf(smallest), np.nan, smallest).T),
        feasible_phi=feasible_sets(resolve(model, pose[None]).intervals_of(0)),
    )
    return json_response(answer)  # serialised here, in the worker thread

"""``POST /v1/ik/numeric``: IPOPT or mink IK for any chain. Validate, call the core, shape the answer."""

from __future__ import annotations

from typing import Annotated

import numpy as np
from fastapi import APIRouter, Depends, Response

from swivel.api import numeric_schemas as ns
from swivel.api import schemas
from swivel.api.poses import parse_pose
from swivel.api.routes import error_responses, json_response, resolve_model
from swivel.api.work import Work, guarded
from swivel.solvers.numeric.chain import Chain, chain_from_model
from swivel.solvers.numeric.ipopt import MAX_ITERATIONS, AxisTolerance
from swivel.solvers.numeric.mink_ik import MinkIKInput
from swivel.solvers.numeric.result import NumericSolution, check_converged
from swivel.solvers.numeric.solve import NumericIKInput, solve_numeric
from swivel.solvers.numeric.urdf import chain_from_urdf

router = APIRouter()

_RESPONSES = error_responses(
    "Invalid input or model, phi on a non-SRS model, not converged (with the best residual), deadline"
)


def _chain(ref: str | schemas.BuiltinOverride | schemas.InlineModel | ns.UrdfModel) -> Chain:
    if isinstance(ref, ns.UrdfModel):
        return chain_from_urdf(ref.urdf, ref.base_link, ref.tip_link)
    return chain_from_model(resolve_model(ref))


def _axis_tolerance(given: ns.AxisTolerance | None) -> AxisTolerance | None:
    """The request's boxes for the core (null entries: free, i.e. infinite)."""
    if given is None:
        return None

    def bounds(values: list[float | None] | None) -> tuple[float, float, float] | None:
        if values is None:
            return None
        x, y, z = (np.inf if v is None else v for v in values)
        return (x, y, z)

    return AxisTolerance(position=bounds(given.position), orientation=bounds(given.orientation), frame=given.frame)


def _solution(solution: NumericSolution) -> ns.NumericSolutionOut:
    errors = solution.axis_errors
    return ns.NumericSolutionOut(
        q=solution.q.tolist(),
        within_limits=solution.within_limits,
        position_error=solution.position_error,
        orientation_error=solution.orientation_error,
        phi=solution.phi,
        status=solution.status,
        iterations=solution.iterations,
        start=solution.start,
        axis_errors=None
        if errors is None
        else ns.AxisErrorsOut(
            position=errors.position.tolist(), orientation=errors.orientation.tolist(), frame=errors.frame
        ),
    )


@router.post(
    "/v1/ik/numeric",
    response_model=ns.NumericIKResponse,
    tags=["kinematics"],
    summary="Numeric IK for any chain: IPOPT (multi-start, phi constraints) or mink (differential IK)",
    responses=_RESPONSES,
)
def ik_numeric(request: ns.NumericIKRequest, work: Annotated[Work, Depends(guarded("numeric"))]) -> Response:
    """Joint values reaching ``pose`` within ``tolerance`` (default 1e-6 m and 1e-6 rad) inside the limits.

    ``ipopt`` minimises the weighted pose error with the limits as bounds, from ``q0``, the closed-form
    solutions (SRS models), the limits' centre and seeded random starts, stopping at the first start that meets
    the tolerance (``all``: every distinct solution). ``phi`` / ``phi_interval`` constrain the swivel angle
    (SRS models, same convention as /v1/ik). ``axis_tolerance`` (ipopt) replaces the full-pose tolerance by
    per-axis boxes on the position error [m] and the orientation error's rotation vector [rad], in the target's
    hand frame or the world, as constraints (null: a free axis, e.g. any rotation about the tool z axis); each
    solution then reports its ``axis_errors``. ``mink`` iterates differential IK from ``q0`` with position and
    velocity limits. No solution within ``max_time`` or at all: a 422 ``not-converged`` problem
    with ``best``, the smallest residual reached. More than ``SWIVEL_MAX_NUMERIC_ITERATIONS`` (starts x
    iterations per start) is a 413 before any work.
    """  # a sync endpoint: FastAPI runs it in its thread pool, off the event loop
    work.budget.check(
        f"numeric IK iterations (starts x {iterations_per_start(request)} per start)",
        (1 if request.method == "mink" else request.starts) * iterations_per_start(request),
        work.budget.numeric_iterations,
        "SWIVEL_MAX_NUMERIC_ITERATIONS",
    )
    chain = _chain(request.model)
    pose = parse_pose(request.pose)
    weights = request.weights or ns.Weights()
    tolerance = request.tolerance or ns.Tolerance()
    result = solve_numeric(
        chain,
        pose,
        NumericIKInput(
            method=request.method,
            q0=None if request.q0 is None else np.asarray(request.q0),
            # weights.position is position_weight, and so on: one name per weight, with the "_weight" suffix
            **{f"{name}_weight": value for name, value in weights.model_dump().items()},
            phi=request.phi,
            phi_interval=None if request.phi_interval is None else (request.phi_interval[0], request.phi_interval[1]),
            **{f"{name}_tolerance": value for name, value in tolerance.model_dump().items()},
            max_time=request.max_time,
            starts=request.starts,
            seed=request.seed,
            all_solutions=request.all,
            axis_tolerance=_axis_tolerance(request.axis_tolerance),
        ),
        deadline=work.deadline,
    )
    check_converged(result)
    return json_response(
        ns.NumericIKResponse(
            method=result.method,
            solutions=[_solution(s) for s in result.solutions],
            starts_tried=result.starts_tried,
            elapsed=result.elapsed,
        )
    )


def iterations_per_start(request: ns.NumericIKRequest) -> int:
    """The most iterations one start may take (mink: its steps; IPOPT: by the constraints' kind)."""
    if request.method == "mink":
        return MinkIKInput().max_iterations
    axis = "axis" if request.axis_tolerance is not None else ""
    phi = "phi" if request.phi is not None or request.phi_interval is not None else ""
    return MAX_ITERATIONS["_".join(part for part in (axis, phi) if part) or "free"]

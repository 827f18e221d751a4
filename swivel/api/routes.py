"""HTTP routes: validate, call the core, shape the answer. No kinematics here."""

from __future__ import annotations

from typing import Annotated, Any, Literal

import numpy as np
from fastapi import APIRouter, Depends, Request, Response
from pydantic import BaseModel

from swivel.api import schemas
from swivel.api.poses import parse_pose
from swivel.api.problems import KINDS, problem_response
from swivel.api.work import Work, guarded
from swivel.ik import IKAnswer, Solution, solve_ik
from swivel.kinematics.fk import forward_kinematics
from swivel.kinematics.limit_check import Violation, degrees_hint, describe, violations
from swivel.kinematics.model import ArmModel
from swivel.kinematics.rotations import FloatArray, matrix_to_quaternion
from swivel.models import BUILTIN_MODEL_IDS, load_model
from swivel.plots import PLOT_MEDIA_TYPES, sweep_plot
from swivel.solvers.closed_form import BRANCHES, check_reachable, require_srs
from swivel.solvers.redundancy import Objective
from swivel.solvers.sweep import sweep_phi, sweep_points

router = APIRouter()


def error_responses(unprocessable: str) -> dict[int | str, dict[str, Any]]:
    """The problem answers a route documents in OpenAPI; ``unprocessable`` says what its 422 covers."""
    return {
        status: {"model": schemas.Problem, "content": {"application/problem+json": {}}, "description": text}
        for status, text in ((400, "Malformed JSON"), (404, "Unknown model"), (422, unprocessable))
    }


ERRORS = error_responses("Invalid input, invalid model, not SRS, unreachable or infeasible pose")


def json_response(body: BaseModel, exclude_none: bool = False) -> Response:
    """``body`` as JSON, serialised by the model itself: the route's ``response_model`` still documents it,
    and FastAPI's second validation pass over a response we built is skipped (the hot single-pose routes)."""
    return Response(body.model_dump_json(exclude_none=exclude_none), media_type="application/json")


def resolve_model(ref: str | schemas.BuiltinOverride | schemas.InlineModel) -> ArmModel:
    """The core model for a request's ``model`` field."""
    return load_model(ref if isinstance(ref, str) else ref.model_dump(exclude_none=True))


def limit_out(value: float) -> float | None:
    return float(value) if np.isfinite(value) else None


def _summary(model: ArmModel) -> dict[str, Any]:
    return {
        "id": model.id or model.name,
        "name": model.name,
        "dof": model.dof,
        "srs": model.srs is not None,
        "description": model.description,
    }


def pose_out(matrix: FloatArray) -> schemas.PoseOut:
    return schemas.PoseOut(
        matrix=matrix.tolist(),
        position=matrix[:3, 3].tolist(),
        quaternion=matrix_to_quaternion(matrix[:3, :3]).tolist(),
    )


def solution_out(solution: Solution) -> schemas.IKSolution:
    """A use-case solution as its schema."""
    return schemas.IKSolution(
        q=solution.q.tolist(),
        limit_margin=solution.limit_margin,
        phi=solution.phi,
        branch=BRANCH_LABELS[solution.branch],
        within_limits=solution.within_limits,
        position_error=solution.position_error,
        orientation_error=solution.orientation_error,
        singular=list(solution.singular),
    )


def objective_of(spec: schemas.ObjectiveSpec | None) -> Objective:
    """The core objective for a request's ``objective`` field."""
    if spec is None:
        return Objective()
    fields = spec.model_dump(exclude_none=True)
    kind = fields.pop("type")
    for key in ("q", "joint_weights", "head"):
        if key in fields:
            fields[key] = tuple(fields[key])
    return Objective(kind=kind, **fields)


#: The eight branch labels, built once (answers share them; nothing mutates them).
BRANCH_LABELS = tuple(schemas.Branch(shoulder=s, elbow=e, wrist=w) for s, e, w in BRANCHES)


@router.get("/healthz", tags=["service"], summary="Liveness")
async def healthz() -> dict[str, str]:  # async: answers on the event loop even when the thread pool is busy
    return {"status": "ok"}


@router.head("/healthz", include_in_schema=False)  # probes that send HEAD (the GET above documents it)
async def healthz_head() -> Response:
    return Response(media_type="application/json")


@router.get(
    "/problems/{slug}",
    response_model=schemas.ProblemType,
    tags=["service"],
    summary="What a problem type means",
    responses={404: {"description": "No such problem type"}},
)
def problem_type(slug: str, request: Request) -> Response | schemas.ProblemType:
    kind = KINDS.get(slug)
    if kind is None:
        shown = slug if len(slug) <= 64 else f"{slug[:64]}..."
        return problem_response("not-found", f"no problem type {shown!r}; known: {', '.join(KINDS)}", request)
    return schemas.ProblemType(type=kind.type, title=kind.title, status=kind.status, description=kind.description)


@router.get("/v1/models", response_model=schemas.ModelList, tags=["models"], summary="List built-in models")
def list_models() -> schemas.ModelList:
    return schemas.ModelList(models=[schemas.ModelSummary(**_summary(load_model(i))) for i in BUILTIN_MODEL_IDS])


@router.get(
    "/v1/models/{model_id}",
    response_model=schemas.ModelDetail,
    tags=["models"],
    summary="A built-in model's full definition",
    responses={404: ERRORS[404]},
)
def get_model(model_id: str) -> schemas.ModelDetail:
    model = load_model(model_id)
    return schemas.ModelDetail(
        **_summary(model),
        dh_convention=model.dh_convention,
        joints=[
            schemas.JointOut(
                name=j.name,
                a=j.a,
                alpha=j.alpha,
                d=j.d,
                theta_offset=j.theta_offset,
                lower=limit_out(j.lower),
                upper=limit_out(j.upper),
                velocity=j.velocity,
            )
            for j in model.joints
        ],
        base=model.base.tolist(),
        tool=model.tool.tolist(),
        up=model.up.tolist(),
        coupled_limits=[
            schemas.CoupledLimitOut(name=c.name, coefficients=list(c.coefficients), lower=c.lower, upper=c.upper)
            for c in model.coupled_limits
        ],
        wrist_region=None
        if (region := model.wrist_region) is None
        else schemas.WristRegionOut(
            name=region.name,
            flexion=(region.flexion_lower, region.flexion_upper),
            deviation=(region.deviation_lower, region.deviation_upper),
        ),
    )


@router.post(
    "/v1/fk",
    response_model=schemas.FKResponse,
    tags=["kinematics"],
    summary="Forward kinematics",
    responses=ERRORS,
)
async def fk(request: schemas.FKRequest) -> Response:  # async: one pose, ~0.1 ms (see ik)
    """Hand pose, shoulder/elbow/wrist/hand points [m] and swivel angle phi [rad] for joint values q [rad]."""
    model = resolve_model(request.model)
    result = forward_kinematics(model, request.q)
    outside = violations(model, np.asarray(request.q))
    return json_response(
        schemas.FKResponse(
            pose=pose_out(result.pose[0]),
            points=schemas.Points(
                shoulder=result.shoulder[0].tolist(),
                elbow=result.elbow[0].tolist(),
                wrist=result.wrist[0].tolist(),
                hand=result.hand[0].tolist(),
            ),
            phi=float(result.phi[0]) if result.phi_defined[0] else None,
            phi_reference="fallback" if result.phi_fallback[0] else "up",
            within_limits=not outside,
            outside=[violation_out(v) for v in outside],
            hint=degrees_hint(np.asarray(request.q)),
        )
    )


def violation_out(v: Violation) -> schemas.LimitViolation:
    return schemas.LimitViolation(name=v.name, joint=v.joint, value=v.value, lower=v.lower, upper=v.upper)


@router.post(
    "/v1/ik",
    response_model=schemas.IKResponse,
    response_model_exclude_none=True,
    tags=["kinematics"],
    summary="Closed-form IK: at a given swivel angle, or with phi optimised against the joint limits",
    responses=ERRORS,
)
# async, on the event loop: one pose is ~0.2-1 ms of CPU, less than the thread-pool hop costs under load.
# Unbounded work (batches, sweeps) stays in sync handlers, which FastAPI runs in the thread pool.
async def ik(request: schemas.IKRequest) -> Response:
    """With ``phi``: all eight branches (shoulder, elbow, wrist) reaching ``pose`` with the elbow at ``phi``; with
    ``respect_limits`` (default) only those inside the joint limits (an empty list is a valid answer).

    Without ``phi``: the exact feasible swivel-angle intervals of every branch and the best solution for the
    ``objective`` (default ``max_margin``), then the best of each other feasible branch. A reachable pose the
    limits exclude for every phi is a 422 ``infeasible`` naming the blocking joints.
    """
    model = resolve_model(request.model)
    require_srs(model)
    pose = parse_pose(request.pose, model)
    if request.phi is not None:
        answer = solve_ik(model, pose, request.phi, respect_limits=request.respect_limits)
        return json_response(at_phi_response(answer), exclude_none=True)
    answer = solve_ik(model, pose, objective=objective_of(request.objective))
    if answer.status == "infeasible":
        raise answer.infeasible_error()
    return json_response(
        schemas.IKResponse(
            solutions=[solution_out(s) for s in answer.solutions], feasible_phi=feasible_sets(answer.feasible_phi)
        ),
        exclude_none=True,
    )


def feasible_sets(feasible_phi: list[list[tuple[float, float]]] | None) -> list[schemas.FeasiblePhi]:
    """Per branch, its exact feasible phi intervals [rad] as the answers carry them."""
    return [
        schemas.FeasiblePhi(branch=BRANCH_LABELS[b], intervals=[list(i) for i in intervals])
        for b, intervals in enumerate(feasible_phi or [])
    ]


def at_phi_response(answer: IKAnswer) -> schemas.IKResponse:
    """The answer at a given phi; with no branch inside the limits, why and where phi is feasible."""
    solutions = [solution_out(s) for s in answer.solutions]
    if answer.status == "ok":
        return schemas.IKResponse(solutions=solutions, phi_requested=answer.phi_requested)
    outside = answer.outside or []
    where = "other phi (feasible_phi)" if answer.feasible_anywhere else "no phi"
    detail = (
        f"no branch is within the joint limits at phi = {answer.phi:.6g} rad; the closest branch breaks "
        f"{describe(outside[answer.closest_branch])}; the limits admit {where}"
    )
    return schemas.IKResponse(
        solutions=[],
        phi_requested=answer.phi_requested,
        detail=detail,
        feasible_phi=feasible_sets(answer.feasible_phi),
        outside=[
            schemas.BranchViolations(branch=BRANCH_LABELS[b], outside=[violation_out(v) for v in violations])
            for b, violations in enumerate(outside)
        ],
    )


def batch_result(answer: IKAnswer) -> schemas.BatchResult:
    if answer.status == "ok":
        return schemas.BatchResult(status="ok", solution=solution_out(answer.solutions[0]))
    return schemas.BatchResult(status=answer.status, solution=None, detail=answer.reason())


@router.post(
    "/v1/ik/sweep",
    response_model=schemas.SweepResponse,
    tags=["kinematics"],
    summary="Joint angles as functions of phi (the thesis's graphs R-1 to R-10), as data or a plot",
    responses={
        **ERRORS,
        200: {
            "content": {"image/png": {}, "image/svg+xml": {}},
            "description": "JSON, or the plot with ?format=png|svg",
        },
    },
)
def ik_sweep(
    request: schemas.SweepRequest,
    work: Annotated[Work, Depends(guarded("sweep"))],
    format: Literal["json", "png", "svg"] = "json",
) -> Response:
    """theta_1..theta_7 over phi in [-pi, pi) for every branch, with the limits and the exact feasible intervals.

    ``?format=png`` or ``svg`` returns the plot: one panel per joint, limits shaded, feasible phi marked, angles
    unwrapped along phi for display. At most ``SWIVEL_MAX_SWEEP_POINTS`` angles (2 pi / step) and, as JSON,
    ``SWIVEL_MAX_ANSWER_VALUES`` numbers: past either a 413 before any work.
    """
    points = sweep_points(request.step)
    work.budget.check("sweep angles (2 pi / step)", points, work.budget.sweep_points, "SWIVEL_MAX_SWEEP_POINTS")
    if format == "json":  # per angle: phi, and per branch 7 joint values and a within-limits flag
        per_angle = 1 + len(BRANCHES) * (7 + 1)
        what = f"sweep answer values ({per_angle} per angle)"
        work.budget.check(what, points * per_angle, work.budget.answer_values, "SWIVEL_MAX_ANSWER_VALUES")
    model = resolve_model(request.model)
    require_srs(model)
    pose = parse_pose(request.pose, model)[None]
    sweep = sweep_phi(model, pose[0], request.step, deadline=work.deadline)
    check_reachable(model, sweep)
    work.deadline.check()
    if format != "json":
        return Response(content=sweep_plot(model, sweep, format), media_type=PLOT_MEDIA_TYPES[format])
    return json_response(
        schemas.SweepResponse(
            phi=sweep.phi.tolist(),
            joint_names=model.joint_names,
            limits=[[limit_out(j.lower), limit_out(j.upper)] for j in model.joints],
            branches=[
                schemas.SweepBranch(
                    branch=BRANCH_LABELS[b],
                    q=sweep.q_unwrapped[:, b].tolist(),
                    within_limits=sweep.within_limits[:, b].tolist(),
                    intervals=[list(i) for i in sweep.intervals[b]],
                )
                for b in range(len(BRANCHES))
            ],
        )
    )

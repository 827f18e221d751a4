"""Trajectory routes: validate, translate to the use case (:mod:`swivel.plan`), shape the answer."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Annotated, Any

from fastapi import APIRouter, Depends, Request, Response

from swivel.api import trajectory_schemas as ts
from swivel.api.poses import parse_poses
from swivel.api.routes import ERRORS, json_response, resolve_model
from swivel.api.schemas import PoseOut
from swivel.api.streaming import ndjson_rows, wants_ndjson
from swivel.api.work import Budget, Work, fields_per_sample, guarded
from swivel.deadline import Deadline
from swivel.errors import TooLargeError
from swivel.kinematics.model import ArmModel
from swivel.plan import CartesianPlanInput, JointPlanInput, Plan, path_grid_points, plan_joint, plan_path
from swivel.plan_answer import plan_answer
from swivel.solvers.closed_form import require_srs
from swivel.trajectories import CartesianLimits, KinematicLimits, PhiPolicy, limits_for

router = APIRouter(tags=["trajectories"])


def _limits(model: ArmModel, spec: ts.JointLimitsSpec) -> KinematicLimits:
    return limits_for(model, spec.velocity, spec.acceleration, spec.jerk)


def _answer_budget(budget: Budget | None, dof: int, include: Sequence[str]) -> int | None:
    """The most samples an answer may have: the answer-values budget over the numbers per sample (None: no cap)."""
    return None if budget is None else max(1, budget.answer_values // fields_per_sample(dof, include))


def _over_budget(error: TooLargeError, dof: int, include: Sequence[str], budget: Budget | None) -> TooLargeError:
    if budget is None:
        return error
    per_sample = fields_per_sample(dof, include)
    what = f"trajectory answer values ({per_sample} per sample; lower sample_rate or include less)"
    return TooLargeError(what, error.count * per_sample, budget.answer_values, setting="SWIVEL_MAX_ANSWER_VALUES")


def answer(plan: Plan) -> ts.TrajectoryResponse:
    """The answer of a plan, from the builder ``swivel plan`` writes its JSON with (so the two agree); not
    validated again (the values are ours, and the samples are the answer's bulk)."""
    body = plan_answer(plan)
    samples = body["samples"]
    hand = samples["hand_pose"]
    if hand is not None:
        samples["hand_pose"] = [PoseOut.model_construct(**pose) for pose in hand]
    return ts.TrajectoryResponse.model_construct(**{**body, "samples": ts.SamplesOut.model_construct(**samples)})


def joint_input(request: ts.JointTrajectoryRequest) -> JointPlanInput:
    """The use case's input of a joint request."""
    model = resolve_model(request.model)
    start, target = request.start or ts.StateSpec(), request.target or ts.StateSpec()
    return JointPlanInput(
        model=model,
        waypoints=request.waypoints,
        limits=_limits(model, request.limits),
        start_velocity=start.velocity,
        start_acceleration=start.acceleration,
        target_velocity=target.velocity,
        target_acceleration=target.acceleration,
        optimise=request.optimise,
        duration=request.duration,
        sample_rate=request.sample_rate,
        include=tuple(request.include),
    )


def cartesian_input(request: ts.CartesianTrajectoryRequest) -> CartesianPlanInput:
    """The use case's input of a Cartesian request."""
    model = resolve_model(request.model)
    require_srs(model)
    spec = request.phi_policy
    bounds = request.cartesian_limits or ts.CartesianLimitsSpec()
    return CartesianPlanInput(
        model=model,
        poses=parse_poses(request.poses, model),
        limits=_limits(model, request.limits),
        interpolation=request.interpolation,
        phi_policy=PhiPolicy(
            kind=spec.type,
            phi=getattr(spec, "phi", None),
            phis=tuple(spec.phis) if isinstance(spec, ts.InterpolatePhi) else None,
        ),
        q0=request.q0,
        cartesian_limits=CartesianLimits(speed=bounds.speed, acceleration=bounds.acceleration),
        sample_rate=request.sample_rate,
        include=tuple(request.include),
    )


def plan_joint_request(
    request: ts.JointTrajectoryRequest, deadline: Deadline | None = None, budget: Budget | None = None
) -> Plan:
    """Plan a joint request; its samples are counted against ``budget`` (None: no cap) before they are made."""
    plan_input = joint_input(request)
    dof = plan_input.model.dof
    try:
        return plan_joint(plan_input, deadline=deadline, max_samples=_answer_budget(budget, dof, request.include))
    except TooLargeError as error:
        raise _over_budget(error, dof, request.include, budget) from None


def plan_cartesian_request(
    request: ts.CartesianTrajectoryRequest,
    progress: Callable[[float], None] | None = None,
    deadline: Deadline | None = None,
    budget: Budget | None = None,
) -> Plan:
    """Plan a Cartesian request; its grid points and samples are counted against ``budget`` (None: no cap) first."""
    plan_input = cartesian_input(request)
    dof = plan_input.model.dof
    if budget is not None:
        budget.check(
            "Cartesian path grid points (0.5 mm apart, at least 65 per pose pair)",
            path_grid_points(plan_input.poses, plan_input.interpolation),
            budget.path_grid_points,
            "SWIVEL_MAX_PATH_GRID_POINTS",
        )
    try:
        return plan_path(
            plan_input, progress=progress, deadline=deadline, max_samples=_answer_budget(budget, dof, request.include)
        )
    except TooLargeError as error:
        raise _over_budget(error, dof, request.include, budget) from None


def _answer(response: ts.TrajectoryResponse, http: Request) -> Response:
    """JSON, or with ``Accept: application/x-ndjson`` a header line and one line per sample (streamed)."""
    if not wants_ndjson(http):
        return json_response(response)  # serialised here, in the worker thread
    samples = response.samples
    hand = None if samples.hand_pose is None else [p.model_dump() for p in samples.hand_pose]
    columns: dict[str, Sequence[Any] | None] = {"t": samples.t, "q": samples.q, "qd": samples.qd}
    columns.update(qdd=samples.qdd, qddd=samples.qddd, phi=samples.phi, hand_pose=hand)
    return ndjson_rows(response.model_dump(exclude={"samples"}), columns)


#: The NDJSON answer in the OpenAPI document.
_STREAMED = {
    **ERRORS,
    200: {
        "description": "JSON; or with Accept: application/x-ndjson a first line with everything but the samples, "
        "then one line per sample (t, q, qd, qdd, qddd, and phi / hand_pose when included), streamed",
        "content": {
            "application/x-ndjson": {
                "schema": {"type": "string"},
                "example": '{"duration": 1.2, "waypoint_times": [0, 1.2], "joint_names": ["A1", "..."]}\n'
                '{"t": 0.0, "q": [0, 0, 0, 0, 0, 0, 0], "qd": ["..."], "qdd": ["..."], "qddd": ["..."]}\n',
            }
        },
    },
}


@router.post("/v1/trajectories/joint", response_model=ts.TrajectoryResponse, responses=_STREAMED)
def joint_trajectory(
    request: ts.JointTrajectoryRequest, work: Annotated[Work, Depends(guarded("trajectory"))], http: Request
) -> Response:
    """Time-optimal jerk-limited motion through joint waypoints (passes each exactly), sampled at a rate.

    Every sample is checked against the position, velocity, acceleration and jerk limits before it is
    returned. A waypoint outside the position limits, or a limit that is not positive and finite, is a 422
    naming the waypoint and joint. More than ``SWIVEL_MAX_ANSWER_VALUES`` numbers in the answer is a 413.
    """
    plan = plan_joint_request(request, work.deadline, work.budget)
    work.deadline.check()
    return _answer(answer(plan), http)


@router.post("/v1/trajectories/cartesian", response_model=ts.TrajectoryResponse, responses=_STREAMED)
def cartesian_trajectory(
    request: ts.CartesianTrajectoryRequest, work: Annotated[Work, Depends(guarded("trajectory"))], http: Request
) -> Response:
    """A hand path (straight lines with slerped orientation, or a dense pose list) with a phi policy; every
    sample is an exact closed-form IK solution of a path point. A path the arm cannot follow is a 422
    ``path-blocked`` problem giving where along the path (``fraction``, ``pose``) and why. More than
    ``SWIVEL_MAX_PATH_GRID_POINTS`` grid points or ``SWIVEL_MAX_ANSWER_VALUES`` numbers is a 413."""
    plan = plan_cartesian_request(request, deadline=work.deadline, budget=work.budget)
    work.deadline.check()
    return _answer(answer(plan), http)

"""Trajectory routes: validate, call the planners, shape the samples. Shared with ``swivel plan``."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Annotated

import numpy as np
from fastapi import APIRouter, Depends, Response

from swivel.api import trajectory_schemas as ts
from swivel.api.poses import parse_poses
from swivel.api.routes import ERRORS, json_response, pose_out, resolve_model
from swivel.api.work import Budget, Work, fields_per_sample, guarded
from swivel.deadline import Deadline
from swivel.errors import TooLargeError
from swivel.kinematics.fk import forward_kinematics
from swivel.kinematics.model import ArmModel
from swivel.solvers.closed_form import require_srs
from swivel.trajectories import (
    CartesianLimits,
    KinematicLimits,
    PhiPolicy,
    Samples,
    limits_for,
    plan_cartesian,
    plan_waypoints,
    sample_joint_trajectory,
)
from swivel.trajectories.cartesian import MAX_SUBSECTIONS, SUBSECTION_LENGTH
from swivel.trajectories.path import pose_path

router = APIRouter(tags=["trajectories"])


def _samples_out(samples: Samples, phi: np.ndarray | None, hand: np.ndarray | None) -> ts.SamplesOut:
    """The samples as the answer's lists, not validated again (they are ours, and this is the answer's bulk)."""
    return ts.SamplesOut.model_construct(
        t=samples.t.tolist(),
        q=samples.q.tolist(),
        qd=samples.qd.tolist(),
        qdd=samples.qdd.tolist(),
        qddd=samples.qddd.tolist(),
        phi=None if phi is None else [None if np.isnan(v) else v for v in phi.tolist()],
        hand_pose=None if hand is None else [pose_out(m) for m in hand],
    )


def _limits(model: ArmModel, spec: ts.JointLimitsSpec) -> KinematicLimits:
    return limits_for(model, spec.velocity, spec.acceleration, spec.jerk)


@dataclass(frozen=True)
class Planned:
    """A planned request: the answer, plus what the CLI writes files and plots from (no second pass)."""

    model: ArmModel
    limits: KinematicLimits
    samples: Samples
    response: ts.TrajectoryResponse
    phi: np.ndarray | None = None  # Cartesian plans: swivel angle [rad] per sample
    hand_speed: np.ndarray | None = None  # Cartesian plans: hand speed [m/s] per sample


def path_subsections(poses: np.ndarray, interpolation: str) -> int:
    """The 2 cm sub-sections the Cartesian planner will plan for these poses (known before it starts)."""
    path = pose_path(poses)
    ends = path.knots if interpolation == "linear" else np.array([0.0, path.length])
    counts = np.clip(np.ceil(np.diff(ends) / SUBSECTION_LENGTH), 1, MAX_SUBSECTIONS)
    return int(counts.sum())


def _answer_budget(budget: Budget | None, dof: int, include: Sequence[str]) -> int | None:
    """The most samples an answer may have: the answer-values budget over the numbers per sample (None: no cap)."""
    return None if budget is None else max(1, budget.answer_values // fields_per_sample(dof, include))


def _over_budget(error: TooLargeError, dof: int, include: Sequence[str], budget: Budget | None) -> TooLargeError:
    if budget is None:
        return error
    per_sample = fields_per_sample(dof, include)
    what = f"trajectory answer values ({per_sample} per sample; lower sample_rate or include less)"
    return TooLargeError(what, error.count * per_sample, budget.answer_values, setting="SWIVEL_MAX_ANSWER_VALUES")


def plan_joint_request(
    request: ts.JointTrajectoryRequest, deadline: Deadline | None = None, budget: Budget | None = None
) -> Planned:
    """Plan and sample a joint-space request; the samples are counted against ``budget`` (None: no cap) before
    they are made."""
    model = resolve_model(request.model)
    limits = _limits(model, request.limits)
    start, target = request.start or ts.StateSpec(), request.target or ts.StateSpec()
    trajectory = plan_waypoints(
        request.waypoints,
        limits,
        start_velocity=start.velocity,
        start_acceleration=start.acceleration,
        target_velocity=target.velocity,
        target_acceleration=target.acceleration,
        optimise=request.optimise,
        deadline=deadline,
        duration=request.duration,
    )
    try:
        samples = sample_joint_trajectory(
            trajectory, request.sample_rate, _answer_budget(budget, model.dof, request.include)
        )
    except TooLargeError as error:
        raise _over_budget(error, model.dof, request.include, budget) from None
    phi = hand = None
    if request.include:
        fk = forward_kinematics(model, samples.q)
        # phi is undefined for a straight arm: null there, not the 0.0 the kernel leaves
        phi = np.where(fk.phi_defined, fk.phi, np.nan) if "phi" in request.include and model.srs is not None else None
        hand = fk.pose if "hand_pose" in request.include else None
    response = ts.TrajectoryResponse(
        duration=trajectory.duration,
        waypoint_times=trajectory.waypoint_times.tolist(),
        joint_names=model.joint_names,
        samples=_samples_out(samples, phi, hand),
        stop_and_go_duration=trajectory.stop_and_go_duration,
        minimum_duration=trajectory.minimum_duration,
    )
    return Planned(model, limits, samples, response)


def plan_cartesian_request(
    request: ts.CartesianTrajectoryRequest,
    progress: Callable[[float], None] | None = None,
    deadline: Deadline | None = None,
    budget: Budget | None = None,
) -> Planned:
    """Plan and sample a Cartesian request; its sub-sections and samples are counted against ``budget`` (None: no
    cap) first."""
    model = resolve_model(request.model)
    require_srs(model)
    poses = parse_poses(request.poses, model)
    if budget is not None:
        budget.check(
            "Cartesian path sub-sections (2 cm each, at least one per pose pair)",
            path_subsections(poses, request.interpolation),
            budget.path_subsections,
            "SWIVEL_MAX_PATH_SUBSECTIONS",
        )
    limits = _limits(model, request.limits)
    spec = request.phi_policy
    policy = PhiPolicy(
        kind=spec.type,
        phi=getattr(spec, "phi", None),
        phis=tuple(spec.phis) if isinstance(spec, ts.InterpolatePhi) else None,
    )
    bounds = request.cartesian_limits or ts.CartesianLimitsSpec()
    try:
        trajectory = plan_cartesian(
            model,
            poses,
            limits,
            interpolation=request.interpolation,
            phi_policy=policy,
            q0=request.q0,
            cartesian_limits=CartesianLimits(speed=bounds.speed, acceleration=bounds.acceleration),
            sample_rate=request.sample_rate,
            progress=progress,
            deadline=deadline,
            max_samples=_answer_budget(budget, model.dof, request.include),
        )
    except TooLargeError as error:
        raise _over_budget(error, model.dof, request.include, budget) from None
    response = ts.TrajectoryResponse(
        duration=trajectory.duration,
        waypoint_times=trajectory.waypoint_times.tolist(),
        joint_names=model.joint_names,
        samples=_samples_out(
            trajectory.samples,
            trajectory.phi if "phi" in request.include else None,
            trajectory.hand_poses if "hand_pose" in request.include else None,
        ),
        branch=trajectory.branch,
    )
    return Planned(model, limits, trajectory.samples, response, trajectory.phi, trajectory.hand_speed)


@router.post("/v1/trajectories/joint", response_model=ts.TrajectoryResponse, responses=ERRORS)
def joint_trajectory(
    request: ts.JointTrajectoryRequest, work: Annotated[Work, Depends(guarded("trajectory"))]
) -> Response:
    """Time-optimal jerk-limited motion through joint waypoints (passes each exactly), sampled at a rate.

    Every sample is checked against the position, velocity, acceleration and jerk limits before it is
    returned. A waypoint outside the position limits, or a limit that is not positive and finite, is a 422
    naming the waypoint and joint. More than ``SWIVEL_MAX_ANSWER_VALUES`` numbers in the answer is a 413.
    """
    planned = plan_joint_request(request, work.deadline, work.budget)
    work.deadline.check()
    return json_response(planned.response)  # serialised here, in the worker thread


@router.post("/v1/trajectories/cartesian", response_model=ts.TrajectoryResponse, responses=ERRORS)
def cartesian_trajectory(
    request: ts.CartesianTrajectoryRequest, work: Annotated[Work, Depends(guarded("trajectory"))]
) -> Response:
    """A hand path (straight lines with slerped orientation, or a dense pose list) with a phi policy; every
    sample is an exact closed-form IK solution of a path point. A path the arm cannot follow is a 422
    ``path-blocked`` problem giving where along the path (``fraction``, ``pose``) and why. More than
    ``SWIVEL_MAX_PATH_SUBSECTIONS`` sub-sections or ``SWIVEL_MAX_ANSWER_VALUES`` numbers is a 413."""
    planned = plan_cartesian_request(request, deadline=work.deadline, budget=work.budget)
    work.deadline.check()
    return json_response(planned.response)  # serialised here, in the worker thread

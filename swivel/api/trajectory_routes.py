"""Trajectory routes: validate, call the planners, shape the samples. Shared with ``swivel plan``."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from fastapi import APIRouter

from swivel.api import trajectory_schemas as ts
from swivel.api.routes import ERRORS, parse_poses, pose_out, resolve_model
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

router = APIRouter(tags=["trajectories"])


def _samples_out(samples: Samples, phi: np.ndarray | None, hand: np.ndarray | None) -> ts.SamplesOut:
    return ts.SamplesOut(
        t=samples.t.tolist(),
        q=samples.q.tolist(),
        qd=samples.qd.tolist(),
        qdd=samples.qdd.tolist(),
        qddd=samples.qddd.tolist(),
        phi=None if phi is None else phi.tolist(),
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


def plan_joint_request(request: ts.JointTrajectoryRequest) -> Planned:
    """Plan and sample a joint-space request."""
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
        duration=request.duration,
    )
    samples = sample_joint_trajectory(trajectory, request.sample_rate)
    phi = hand = None
    if request.include:
        fk = forward_kinematics(model, samples.q)
        phi = fk.phi if "phi" in request.include and model.srs is not None else None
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
    request: ts.CartesianTrajectoryRequest, progress: Callable[[float], None] | None = None
) -> Planned:
    """Plan and sample a Cartesian request."""
    model = resolve_model(request.model)
    require_srs(model)
    limits = _limits(model, request.limits)
    spec = request.phi_policy
    policy = PhiPolicy(
        kind=spec.type,
        phi=getattr(spec, "phi", None),
        phis=tuple(spec.phis) if isinstance(spec, ts.InterpolatePhi) else None,
    )
    bounds = request.cartesian_limits or ts.CartesianLimitsSpec()
    trajectory = plan_cartesian(
        model,
        parse_poses(request.poses),
        limits,
        interpolation=request.interpolation,
        phi_policy=policy,
        q0=request.q0,
        cartesian_limits=CartesianLimits(speed=bounds.speed, acceleration=bounds.acceleration),
        sample_rate=request.sample_rate,
        progress=progress,
    )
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
def joint_trajectory(request: ts.JointTrajectoryRequest) -> ts.TrajectoryResponse:
    """Time-optimal jerk-limited motion through joint waypoints (passes each exactly), sampled at a rate.

    Every sample is checked against the position, velocity, acceleration and jerk limits before it is
    returned. A waypoint outside the position limits, or a limit that is not positive and finite, is a 422
    naming the waypoint and joint.
    """
    return plan_joint_request(request).response


@router.post("/v1/trajectories/cartesian", response_model=ts.TrajectoryResponse, responses=ERRORS)
def cartesian_trajectory(request: ts.CartesianTrajectoryRequest) -> ts.TrajectoryResponse:
    """A hand path (straight lines with slerped orientation, or a dense pose list) with a phi policy; every
    sample is an exact closed-form IK solution of a path point. A path the arm cannot follow is a 422
    ``path-blocked`` problem giving where along the path (``fraction``, ``pose``) and why."""
    return plan_cartesian_request(request).response

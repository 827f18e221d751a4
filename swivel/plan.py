"""Use case: plan a trajectory and sample it. The HTTP route and ``swivel plan`` only translate to it.

Joint plans pass through waypoints (:func:`swivel.trajectories.plan_waypoints`); Cartesian plans follow a hand
path with a phi policy (:func:`swivel.trajectories.plan_cartesian`). Inputs are core types (models, limits,
4x4 poses), not request schemas; the answer carries the samples and what an answer or a plot needs.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from swivel.deadline import Deadline
from swivel.kinematics.fk import forward_kinematics
from swivel.kinematics.model import ArmModel
from swivel.kinematics.rotations import FloatArray
from swivel.solvers.closed_form import require_srs
from swivel.trajectories import (
    CartesianLimits,
    KinematicLimits,
    PhiPolicy,
    Samples,
    plan_cartesian,
    plan_waypoints,
    sample_joint_trajectory,
)
from swivel.trajectories.path import pose_path
from swivel.trajectories.path_grid import Interpolation, grid_points

Include = Literal["phi", "hand_pose"]


@dataclass(frozen=True)
class JointPlanInput:
    """A joint-space plan: through ``waypoints`` (M, dof) [rad] within ``limits``.

    Attributes:
        start_velocity, start_acceleration, target_velocity, target_acceleration: End states [rad/s],
            [rad/s^2] (None: rest).
        optimise: Choose pass-through states (True) or stop at every waypoint.
        duration: Total time [s] (at least the minimum; None: the fastest).
        sample_rate: [Hz].
        include: Extra per-sample outputs: ``phi`` and/or ``hand_pose``.
    """

    model: ArmModel
    waypoints: object
    limits: KinematicLimits
    start_velocity: object = None
    start_acceleration: object = None
    target_velocity: object = None
    target_acceleration: object = None
    optimise: bool = True
    duration: float | None = None
    sample_rate: float = 100.0
    include: Sequence[Include] = ()


@dataclass(frozen=True)
class CartesianPlanInput:
    """A Cartesian plan: the hand along ``poses`` (M, 4, 4) ``transform_hand_to_world`` within ``limits``.

    Attributes:
        interpolation: ``linear`` (straight pieces, stopping at each pose) or ``none`` (one dense path).
        phi_policy: How the swivel angle evolves.
        q0: Reference configuration [rad] for the start (None: none).
        cartesian_limits: Hand speed [m/s] and acceleration [m/s^2] bounds.
        sample_rate: [Hz].
        include: Extra per-sample outputs: ``phi`` and/or ``hand_pose``.
    """

    model: ArmModel
    poses: FloatArray
    limits: KinematicLimits
    interpolation: Interpolation = "linear"
    phi_policy: PhiPolicy = field(default_factory=PhiPolicy)
    q0: object = None
    cartesian_limits: CartesianLimits = field(default_factory=CartesianLimits)
    sample_rate: float = 100.0
    include: Sequence[Include] = ()


@dataclass(frozen=True)
class Plan:
    """A sampled plan.

    Attributes:
        kind: ``joint`` or ``cartesian``.
        samples: t, q, qd, qdd, qddd (checked against ``limits``).
        waypoint_times: Instant [s] of each waypoint or given pose.
        sample_phi: Swivel angle [rad] per sample when ``phi`` was included (NaN where undefined), else None.
        sample_hand: Hand pose (K, 4, 4) per sample when ``hand_pose`` was included, else None.
        stop_and_go_duration, minimum_duration: Joint plans: stopping at every waypoint [s]; the fastest [s].
        branch: Cartesian plans: the closed-form branch at the start.
        phi, hand_speed: Cartesian plans: phi [rad] and hand speed [m/s] per sample (for plots).
    """

    kind: Literal["joint", "cartesian"]
    model: ArmModel
    limits: KinematicLimits
    samples: Samples
    duration: float
    waypoint_times: FloatArray
    sample_phi: FloatArray | None = None
    sample_hand: FloatArray | None = None
    stop_and_go_duration: float | None = None
    minimum_duration: float | None = None
    branch: int | None = None
    phi: FloatArray | None = None
    hand_speed: FloatArray | None = None


def plan_joint(plan_input: JointPlanInput, *, deadline: Deadline | None = None, max_samples: int | None = None) -> Plan:
    """Plan and sample a joint-space motion.

    Raises:
        InvalidInputError: Waypoints, states or duration invalid (the message says which).
        TooLargeError: More than ``max_samples`` samples (before they are made).
        DeadlineExceeded: ``deadline`` expired.
    """
    request, model = plan_input, plan_input.model
    trajectory = plan_waypoints(
        request.waypoints,
        request.limits,
        start_velocity=request.start_velocity,
        start_acceleration=request.start_acceleration,
        target_velocity=request.target_velocity,
        target_acceleration=request.target_acceleration,
        optimise=request.optimise,
        deadline=deadline,
        duration=request.duration,
    )
    samples = sample_joint_trajectory(trajectory, request.sample_rate, max_samples)
    phi = hand = None
    if request.include:
        fk = forward_kinematics(model, samples.q)
        if "phi" in request.include and model.srs is not None:
            phi = np.where(fk.phi_defined, fk.phi, np.nan)  # undefined for a straight arm: not the kernel's 0.0
        hand = fk.pose if "hand_pose" in request.include else None
    return Plan(
        kind="joint",
        model=model,
        limits=request.limits,
        samples=samples,
        duration=trajectory.duration,
        waypoint_times=trajectory.waypoint_times,
        sample_phi=phi,
        sample_hand=hand,
        stop_and_go_duration=trajectory.stop_and_go_duration,
        minimum_duration=trajectory.minimum_duration,
    )


def plan_path(
    plan_input: CartesianPlanInput,
    *,
    progress: Callable[[float], None] | None = None,
    deadline: Deadline | None = None,
    max_samples: int | None = None,
) -> Plan:
    """Plan and sample a Cartesian motion (the model must be an SRS arm).

    Raises:
        PathError: The path cannot be followed (where and why).
        InvalidInputError: Malformed inputs.
        TooLargeError: More than ``max_samples`` samples (before they are made).
        DeadlineExceeded: ``deadline`` expired.
    """
    request, model = plan_input, plan_input.model
    require_srs(model)
    trajectory = plan_cartesian(
        model,
        request.poses,
        request.limits,
        interpolation=request.interpolation,
        phi_policy=request.phi_policy,
        q0=request.q0,
        cartesian_limits=request.cartesian_limits,
        sample_rate=request.sample_rate,
        progress=progress,
        deadline=deadline,
        max_samples=max_samples,
    )
    return Plan(
        kind="cartesian",
        model=model,
        limits=request.limits,
        samples=trajectory.samples,
        duration=trajectory.duration,
        waypoint_times=trajectory.waypoint_times,
        sample_phi=trajectory.phi if "phi" in request.include else None,
        sample_hand=trajectory.hand_poses if "hand_pose" in request.include else None,
        branch=trajectory.branch,
        phi=trajectory.phi,
        hand_speed=trajectory.hand_speed,
    )


def path_grid_points(poses: FloatArray, interpolation: Interpolation) -> int:
    """The grid points a Cartesian plan of ``poses`` solves (its work grows with them), known before it starts.

    Raises:
        InvalidInputError: The poses do not make a path.
    """
    return grid_points(pose_path(np.asarray(poses, dtype=float)), interpolation)

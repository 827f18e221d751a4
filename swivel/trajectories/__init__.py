"""Time-parameterised trajectories: jerk-limited joint motions through waypoints, Cartesian paths with a
phi policy, sampled at a rate and checked against their limits; export to CSV, JSON and OpenSim .mot."""

from swivel.trajectories.cartesian import CartesianLimits, CartesianTrajectory, PhiPolicy, plan_cartesian
from swivel.trajectories.limits import KinematicLimits, limits_for
from swivel.trajectories.samples import Samples, TrajectoryLimitError, sample_joint_trajectory
from swivel.trajectories.waypoints import JointTrajectory, plan_waypoints

__all__ = [
    "CartesianLimits",
    "CartesianTrajectory",
    "JointTrajectory",
    "KinematicLimits",
    "PhiPolicy",
    "Samples",
    "TrajectoryLimitError",
    "limits_for",
    "plan_cartesian",
    "plan_waypoints",
    "sample_joint_trajectory",
]

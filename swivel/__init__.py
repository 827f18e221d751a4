"""Swivel: inverse kinematics and trajectories for 7-DOF arms (human arms and SRS robots).

The flat public API of the library; the HTTP service (``swivel.service``) and the CLI (``swivel.cli``) are
built on exactly these functions. Units: metres and radians throughout.
"""

import swivel._numba_cache  # noqa: F401  (first: sets numba's cache directory before numba loads)
from swivel.anatomy import AnatomicalAngles, anatomical_angles, configuration_from_angles
from swivel.errors import (
    InfeasibleError,
    InvalidInputError,
    InvalidModelError,
    NotSRSError,
    PathError,
    SwivelError,
    UnknownModelError,
    UnreachableError,
)
from swivel.kinematics.anatomical_pose import pose_from_hand_vectors
from swivel.kinematics.fk import FKResult, forward_kinematics
from swivel.kinematics.model import ArmModel, CoupledLimit, Joint
from swivel.kinematics.pose import pose_from_matrix, pose_from_position_quaternion
from swivel.kinematics.swivel_angle import swivel_angle
from swivel.models import BUILTIN_MODEL_IDS, builtin_model, human_arm, kuka_iiwa, load_model, seed_arm
from swivel.osim import osim_model
from swivel.solvers.closed_form import BRANCHES, ClosedFormIK, solve_at_phi
from swivel.solvers.redundancy import Objective, Resolution, resolve
from swivel.trajectories import (
    CartesianLimits,
    CartesianTrajectory,
    JointTrajectory,
    KinematicLimits,
    PhiPolicy,
    Samples,
    limits_for,
    plan_cartesian,
    plan_waypoints,
    sample_joint_trajectory,
)

__version__ = "0.1.0"

__all__ = [
    "BRANCHES",
    "BUILTIN_MODEL_IDS",
    "AnatomicalAngles",
    "ArmModel",
    "CartesianLimits",
    "CartesianTrajectory",
    "ClosedFormIK",
    "CoupledLimit",
    "FKResult",
    "InfeasibleError",
    "InvalidInputError",
    "InvalidModelError",
    "Joint",
    "JointTrajectory",
    "KinematicLimits",
    "NotSRSError",
    "Objective",
    "PathError",
    "PhiPolicy",
    "Resolution",
    "Samples",
    "SwivelError",
    "UnknownModelError",
    "UnreachableError",
    "anatomical_angles",
    "builtin_model",
    "configuration_from_angles",
    "forward_kinematics",
    "human_arm",
    "kuka_iiwa",
    "limits_for",
    "load_model",
    "osim_model",
    "plan_cartesian",
    "plan_waypoints",
    "pose_from_hand_vectors",
    "pose_from_matrix",
    "pose_from_position_quaternion",
    "resolve",
    "sample_joint_trajectory",
    "seed_arm",
    "solve_at_phi",
    "swivel_angle",
]

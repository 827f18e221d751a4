"""Swivel: inverse kinematics and trajectories for 7-DOF arms (human arms and SRS robots).

The flat public API of the library; the HTTP service (``swivel.service``) and the CLI (``swivel.cli``) are
built on exactly these functions. Units: metres and radians throughout.
"""

from typing import TYPE_CHECKING

import swivel._numba_cache  # noqa: F401  (first: sets numba's cache directory before numba loads)

if TYPE_CHECKING:  # the same names, for type checkers and readers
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
    from swivel.kinematics.model import ArmModel, CoupledLimit, Joint, WristRegion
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

#: Where each public name lives: imported on first use (PEP 562), so that ``import swivel`` (and the CLI's
#: start) does not load numba, scipy and every kernel up front.
_EXPORTS = {
    "AnatomicalAngles": "swivel.anatomy",
    "anatomical_angles": "swivel.anatomy",
    "configuration_from_angles": "swivel.anatomy",
    "InfeasibleError": "swivel.errors",
    "InvalidInputError": "swivel.errors",
    "InvalidModelError": "swivel.errors",
    "NotSRSError": "swivel.errors",
    "PathError": "swivel.errors",
    "SwivelError": "swivel.errors",
    "UnknownModelError": "swivel.errors",
    "UnreachableError": "swivel.errors",
    "pose_from_hand_vectors": "swivel.kinematics.anatomical_pose",
    "FKResult": "swivel.kinematics.fk",
    "forward_kinematics": "swivel.kinematics.fk",
    "ArmModel": "swivel.kinematics.model",
    "CoupledLimit": "swivel.kinematics.model",
    "WristRegion": "swivel.kinematics.model",
    "Joint": "swivel.kinematics.model",
    "pose_from_matrix": "swivel.kinematics.pose",
    "pose_from_position_quaternion": "swivel.kinematics.pose",
    "swivel_angle": "swivel.kinematics.swivel_angle",
    "BUILTIN_MODEL_IDS": "swivel.models",
    "builtin_model": "swivel.models",
    "human_arm": "swivel.models",
    "kuka_iiwa": "swivel.models",
    "load_model": "swivel.models",
    "seed_arm": "swivel.models",
    "osim_model": "swivel.osim",
    "BRANCHES": "swivel.solvers.closed_form",
    "ClosedFormIK": "swivel.solvers.closed_form",
    "solve_at_phi": "swivel.solvers.closed_form",
    "Objective": "swivel.solvers.redundancy",
    "Resolution": "swivel.solvers.redundancy",
    "resolve": "swivel.solvers.redundancy",
    "CartesianLimits": "swivel.trajectories",
    "CartesianTrajectory": "swivel.trajectories",
    "JointTrajectory": "swivel.trajectories",
    "KinematicLimits": "swivel.trajectories",
    "PhiPolicy": "swivel.trajectories",
    "Samples": "swivel.trajectories",
    "limits_for": "swivel.trajectories",
    "plan_cartesian": "swivel.trajectories",
    "plan_waypoints": "swivel.trajectories",
    "sample_joint_trajectory": "swivel.trajectories",
}


def __getattr__(name: str) -> object:
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'swivel' has no attribute {name!r}")
    import importlib

    value = getattr(importlib.import_module(module), name)
    globals()[name] = value  # once: later lookups do not come here
    return value


def __dir__() -> list[str]:
    return sorted({*globals(), *_EXPORTS})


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
    "WristRegion",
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

"""Kinematic limits of a trajectory: position bounds from the model, velocity/acceleration/jerk per joint."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from swivel.errors import InvalidInputError
from swivel.kinematics.model import ArmModel
from swivel.kinematics.rotations import FloatArray

# Tolerances of the final check of every returned trajectory (documented in the README):
# positions may exceed a bound by POSITION_TOLERANCE [rad]; derivatives by DERIVATIVE_TOLERANCE relative.
POSITION_TOLERANCE = 1e-9
DERIVATIVE_TOLERANCE = 1e-9


@dataclass(frozen=True)
class KinematicLimits:
    """Per-joint limits a trajectory must respect.

    Attributes:
        lower, upper: Position bounds [rad], shape (dof,) (may be infinite).
        velocity: |qd| bound [rad/s], shape (dof,).
        acceleration: |qdd| bound [rad/s^2], shape (dof,).
        jerk: |qddd| bound [rad/s^3], shape (dof,).
        names: Joint names, used in error messages.
    """

    lower: FloatArray
    upper: FloatArray
    velocity: FloatArray
    acceleration: FloatArray
    jerk: FloatArray
    names: tuple[str, ...]

    @property
    def dof(self) -> int:
        return len(self.names)


def _bound(
    values: Sequence[float] | FloatArray | None, fallback: FloatArray | None, what: str, names: Sequence[str]
) -> FloatArray:
    if values is None:
        if fallback is None:
            raise InvalidInputError(f"limits.{what} is required: the model defines no {what} limits")
        return fallback
    array = np.asarray(values, dtype=float)
    if array.shape != (len(names),):
        raise InvalidInputError(f"limits.{what} must have {len(names)} values, got shape {array.shape}")
    if np.all(np.isfinite(array) & (array > 0)):
        return array
    for index, (name, value) in enumerate(zip(names, array, strict=True)):
        if not (np.isfinite(value) and value > 0):
            raise InvalidInputError(
                f"limits.{what}[{index}] ({name}) must be positive and finite, got {value!r}: "
                "such limits admit no motion"
            )
    return array


def limits_for(
    model: ArmModel,
    velocity: Sequence[float] | FloatArray | None = None,
    acceleration: Sequence[float] | FloatArray | None = None,
    jerk: Sequence[float] | FloatArray | None = None,
) -> KinematicLimits:
    """The model's position limits with given (or the model's) velocity, acceleration and jerk bounds.

    Args:
        model: The arm; its position limits always apply, its velocity limits when ``velocity`` is omitted.
        velocity: [rad/s] per joint.
        acceleration: [rad/s^2] per joint.
        jerk: [rad/s^3] per joint.

    Raises:
        InvalidInputError: A bound is missing, has the wrong size, or is not positive and finite.
    """
    names = tuple(model.joint_names)
    model_velocity = [j.velocity for j in model.joints]
    fallback = None if any(v is None for v in model_velocity) else np.array(model_velocity, dtype=float)
    return KinematicLimits(
        lower=model.lower,
        upper=model.upper,
        velocity=_bound(velocity, fallback, "velocity", names),
        acceleration=_bound(acceleration, None, "acceleration", names),
        jerk=_bound(jerk, None, "jerk", names),
        names=names,
    )


def check_waypoints(waypoints: object, limits: KinematicLimits) -> FloatArray:
    """Waypoints as an (M, dof) array inside the position limits, or InvalidInputError naming the culprit."""
    array = np.asarray(waypoints, dtype=float)
    if array.ndim != 2 or array.shape[1] != limits.dof or array.shape[0] < 2:
        raise InvalidInputError(
            f"waypoints must be at least 2 configurations of {limits.dof} joint values, got shape {array.shape}"
        )
    if np.all(np.isfinite(array)) and np.all((array >= limits.lower) & (array <= limits.upper)):
        return array
    for index, row in enumerate(array):
        for joint, (value, lo, hi) in enumerate(zip(row, limits.lower, limits.upper, strict=True)):
            if not np.isfinite(value):
                raise InvalidInputError(f"waypoint {index}: joint {joint + 1} ({limits.names[joint]}) is not finite")
            if not lo <= value <= hi:
                raise InvalidInputError(
                    f"waypoint {index}: joint {joint + 1} ({limits.names[joint]}) = {value:.6g} rad lies outside "
                    f"its limits [{lo:.6g}, {hi:.6g}] rad"
                )
    return array

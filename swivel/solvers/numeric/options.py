"""The options every numeric IK method shares, declared once: :class:`PoseOptions` is the base of
``IpoptIKInput``, ``MinkIKInput`` and (through ``IpoptIKInput``) ``NumericIKInput``. One name per weight:
``position_weight``, ``orientation_weight`` (and ``posture_weight`` for mink's posture task)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from swivel.errors import InvalidInputError
from swivel.kinematics.rotations import FloatArray


@dataclass(frozen=True)
class PoseOptions:
    """What every numeric method takes besides the target pose.

    Attributes:
        q0: Initial guess [rad] (ipopt: tried first; mink: the start and the posture target).
        position_weight: w_p [1/m^2] of the position error.
        orientation_weight: w_o of the orientation error; 0 means position only (orientation is then neither
            optimised nor checked).
        position_tolerance: Success threshold on |p - p*| [m].
        orientation_tolerance: Success threshold on the rotation angle [rad] (and on the phi error [rad]).
        max_time: Deadline for the whole solve [s].
    """

    q0: FloatArray | None = None
    position_weight: float = 1.0
    orientation_weight: float = 1.0
    position_tolerance: float = 1e-6
    orientation_tolerance: float = 1e-6
    max_time: float = 1.0


def check_non_negative(options: object, names: tuple[str, ...]) -> None:
    """InvalidInputError unless each named attribute of ``options`` is finite and >= 0."""
    for name in names:
        value = getattr(options, name)
        if not (np.isfinite(value) and value >= 0):
            raise InvalidInputError(f"{name} must be finite and >= 0, got {value}")


def check_positive(options: object, names: tuple[str, ...]) -> None:
    """InvalidInputError unless each named attribute of ``options`` is finite and > 0."""
    for name in names:
        value = getattr(options, name)
        if not (np.isfinite(value) and value > 0):
            raise InvalidInputError(f"{name} must be finite and > 0, got {value}")

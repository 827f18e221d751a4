"""Angle wrapping and the tolerance at the joint-limit edges, re-exported for the solvers: the one definition
of each (and the convention, (-pi, pi]) is ``swivel.kinematics.angles``."""

from __future__ import annotations

from swivel.kinematics.angles import LIMIT_TOLERANCE, TWO_PI, wrap_to_pi

__all__ = ["LIMIT_TOLERANCE", "TWO_PI", "wrap_to_pi"]

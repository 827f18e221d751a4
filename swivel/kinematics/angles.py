"""Angles, written once: wrapping, the joint limits' half-range, and the 2 pi shift of an angle into its limits.

Conventions (tested in ``tests/test_angles.py``):

* **Wrapping** maps an angle to the half-open interval **(-pi, pi]**: pi stays pi, -pi becomes pi. Every
  wrapped angle Swivel reports (phi, joint values of the closed form, anatomical angles, angle differences)
  uses it. :func:`wrap_angle` is the scalar form (compiled, for the kernels), :func:`wrap_to_pi` the
  vectorised numpy form; both give the same value to round-off.
* **Half-range** of a joint's limits: ``max((upper - lower) / 2, HALF_RANGE_FLOOR)``, and ``unlimited`` (pi by
  default: a full circle) for a joint without finite limits. It normalises limit margins: a margin of 1 is the
  middle of the range, 0 a limit.
* **Shift into limits**: an angle outside ``[lower, upper]`` is moved by the smallest whole number of turns
  (2 pi) that brings it inside, within ``tolerance`` (and then clamped onto the limit); an angle inside, or
  with no such shift, is returned as it is. :func:`representative` first wraps the angle (the closed form's
  joint values), except inside a range narrower than a turn where no other shift exists.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from swivel.kinematics.rotations import FloatArray

TWO_PI = 2.0 * math.pi
#: Angles within this distance [rad] outside a limit are clamped onto it (round-off at the limit edges).
LIMIT_TOLERANCE = 1e-10
#: Smallest half-range [rad]: a joint fixed by equal limits still normalises margins by a finite number.
HALF_RANGE_FLOOR = 1e-12


@njit(cache=True, inline="always")
def wrap_angle(angle):  # type: ignore[no-untyped-def]
    """One angle [rad] wrapped to (-pi, pi]; a loop, not fmod: the kernels' angles are within a few turns."""
    if not math.isfinite(angle):
        return angle
    if abs(angle) > 64.0:  # far out (user input): one fmod instead of a long loop
        angle = (angle + math.pi) % TWO_PI - math.pi
    while angle > math.pi:
        angle -= TWO_PI
    while angle <= -math.pi:
        angle += TWO_PI
    return angle


def wrap_to_pi(angle: FloatArray | float) -> FloatArray:
    """Angles [rad] (any shape) wrapped to (-pi, pi] (vectorised :func:`wrap_angle`)."""
    wrapped = np.mod(np.asarray(angle, dtype=float) + np.pi, TWO_PI) - np.pi
    return np.asarray(np.where(wrapped == -np.pi, np.pi, wrapped))


def angle_difference(a: FloatArray | float, b: FloatArray | float) -> FloatArray:
    """``a - b`` [rad] wrapped to (-pi, pi]: the signed shortest rotation from b to a."""
    return wrap_to_pi(np.asarray(a, dtype=float) - np.asarray(b, dtype=float))


@njit(cache=True, inline="always")
def half_range(lower, upper, unlimited):  # type: ignore[no-untyped-def]
    """Half the range [rad] of one joint's limits (floored), ``unlimited`` where a limit is infinite."""
    if not (math.isfinite(lower) and math.isfinite(upper)):
        return unlimited
    return max(0.5 * (upper - lower), HALF_RANGE_FLOOR)


def half_ranges(lower: FloatArray, upper: FloatArray, unlimited: float = math.pi) -> FloatArray:
    """Half the range [rad] of each joint's limits (vectorised :func:`half_range`)."""
    lower, upper = np.asarray(lower, dtype=float), np.asarray(upper, dtype=float)
    finite = np.isfinite(lower) & np.isfinite(upper)
    width = np.where(finite, upper, 0.0) - np.where(finite, lower, 0.0)
    return np.asarray(np.where(finite, np.maximum(0.5 * width, HALF_RANGE_FLOOR), unlimited))


def limit_centres(lower: FloatArray, upper: FloatArray) -> FloatArray:
    """Middle of each joint's limits [rad], 0 for joints without finite limits."""
    lower, upper = np.asarray(lower, dtype=float), np.asarray(upper, dtype=float)
    finite = np.isfinite(lower) & np.isfinite(upper)
    return np.asarray(np.where(finite, 0.5 * (np.where(finite, lower, 0.0) + np.where(finite, upper, 0.0)), 0.0))


@njit(cache=True, inline="always")
def shift_into_limits(angle, lower, upper, tolerance):  # type: ignore[no-untyped-def]
    """``angle`` [rad] moved by the smallest number of turns into [lower, upper] (see the module docstring)."""
    if lower - tolerance <= angle <= upper + tolerance:
        return min(max(angle, lower), upper)
    if angle < lower:  # the smallest upward shift that reaches the lower limit
        candidate = angle + TWO_PI * math.ceil((lower - tolerance - angle) / TWO_PI)
    else:
        candidate = angle - TWO_PI * math.ceil((angle - upper - tolerance) / TWO_PI)
    if lower - tolerance <= candidate <= upper + tolerance:
        return min(max(candidate, lower), upper)
    return angle


@njit(cache=True, inline="always")
def representative(angle, lower, upper, tolerance):  # type: ignore[no-untyped-def]
    """The 2 pi shift of ``angle`` in [lower, upper] nearest to its wrapped value (clamped onto the limits when
    within ``tolerance`` outside them), else the angle wrapped to (-pi, pi]."""
    if lower <= angle <= upper and upper - lower < TWO_PI:
        return angle  # the only shift inside a range narrower than a turn: no wrapping needed
    return shift_into_limits(wrap_angle(angle), lower, upper, tolerance)


@njit(cache=True, nogil=True)
def _shift_rows(q, lower, upper, tolerance, out):  # type: ignore[no-untyped-def]
    for n in range(q.shape[0]):
        for j in range(q.shape[1]):
            out[n, j] = shift_into_limits(q[n, j], lower[j], upper[j], tolerance)


def shift_all_into_limits(q: FloatArray, lower: FloatArray, upper: FloatArray, tolerance: float = 0.0) -> FloatArray:
    """Configurations ``q`` (..., n) [rad] with each joint shifted into its limits (n,) where a shift exists."""
    q = np.asarray(q, dtype=float)
    rows = np.ascontiguousarray(q.reshape(-1, q.shape[-1]))
    out = np.empty_like(rows)
    _shift_rows(rows, np.asarray(lower, dtype=float), np.asarray(upper, dtype=float), float(tolerance), out)
    return out.reshape(q.shape)

"""Helical axes of a distal segment relative to a proximal one: instantaneous (IHA, Woltring) and finite
(FHA, Chasles) axes, each as a point, a unit direction, a rotation and a translation along the axis.

IHA: ω = vee(Ṙ Rᵀ), n = ω/|ω|, s = d + ω × ḋ / |ω|² (the axis point nearest the distal origin d),
axial speed v = n·ḋ. Velocities by second-order central differences (one-sided at the ends) of poses that should be
low-pass filtered first; frames with |ω| below ``min_speed`` are masked, since the axis is ill-posed there.

FHA between poses (R, p), with x ↦ R(x − s) + s + h u: u and ϕ from the rotation's quaternion (well
conditioned up to ϕ = π), s = (I − Rᵀ) p / (4 sin²(ϕ/2)) (the axis point nearest the origin; never the
singular inverse of R − I), h = u·p. Below ``min_angle`` the axis is undefined (pure translation).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from swivel.errors import InvalidInputError
from swivel.kinematics.rotations import FloatArray, rotation_angle


@dataclass(frozen=True)
class HelicalAxes:
    """A bundle of helical axes, one per frame or frame pair, in the proximal frame.

    Attributes:
        point: (n, 3) [m] a point of each axis (NaN where undefined).
        direction: (n, 3) unit directions (NaN where undefined).
        rotation: (n,) [rad/s] |ω| for IHA, [rad] ϕ for FHA.
        translation: (n,) [m/s] axial speed for IHA, [m] axial displacement h for FHA.
        valid: (n,) where the axis is defined (|ω| ≥ min_speed, or ϕ ≥ min_angle).
        frames: (n, 2) the frame pair of each axis (i, i) for IHA, (i, j) for FHA.
    """

    point: FloatArray
    direction: FloatArray
    rotation: FloatArray
    translation: FloatArray
    valid: NDArray[np.bool_]
    frames: NDArray[np.intp]


def vee(skew: FloatArray) -> FloatArray:
    """The vector of the skew-symmetric part of (..., 3, 3) matrices."""
    return 0.5 * np.stack(
        [skew[..., 2, 1] - skew[..., 1, 2], skew[..., 0, 2] - skew[..., 2, 0], skew[..., 1, 0] - skew[..., 0, 1]],
        axis=-1,
    )


def instantaneous_axes(
    rotation: FloatArray, translation: FloatArray, rate: float, min_speed: float = np.radians(10.0)
) -> HelicalAxes:
    """IHA per frame of the relative poses (rotation (F, 3, 3), translation (F, 3) [m]) sampled at ``rate`` [Hz].

    Args:
        min_speed: [rad/s] frames with |ω| below it are invalid (default 10 deg/s).
    """
    frames = rotation.shape[0]
    if frames < 3:
        raise InvalidInputError(f"instantaneous helical axes need at least 3 frames, got {frames}")
    if not min_speed > 0:
        raise InvalidInputError(f"min_speed must be positive [rad/s], got {min_speed}")
    dt = 1.0 / rate
    rotation_rate = np.gradient(rotation, dt, axis=0, edge_order=2)
    velocity = np.gradient(translation, dt, axis=0, edge_order=2)
    omega = vee(rotation_rate @ rotation.transpose(0, 2, 1))
    speed = np.linalg.norm(omega, axis=1)
    valid = speed >= min_speed
    safe = np.where(valid, speed, 1.0)
    direction = omega / safe[:, None]
    point = translation + np.cross(omega, velocity) / safe[:, None] ** 2
    axial = np.einsum("fi,fi->f", direction, velocity)
    direction[~valid] = np.nan
    point[~valid] = np.nan
    axial[~valid] = np.nan
    index = np.arange(frames)
    return HelicalAxes(point, direction, speed, axial, valid, np.stack([index, index], axis=1))


def _axis_angle(rotation: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Unit axes (n, 3) and angles in [0, π] (n,) of rotations (scipy's quaternion route: no cancellation
    near 0 or π)."""
    from scipy.spatial.transform import Rotation

    rotvec = Rotation.from_matrix(rotation).as_rotvec()
    angle = np.linalg.norm(rotvec, axis=1)
    return rotvec / np.where(angle > 0, angle, 1.0)[:, None], angle


def finite_axes(
    rotation: FloatArray,
    translation: FloatArray,
    pairs: NDArray[np.intp],
    min_angle: float = 1e-6,
) -> HelicalAxes:
    """FHA of the motion from pose i to pose j for each row (i, j) of ``pairs``, in the proximal frame.

    The displacement is T_j T_i⁻¹ (the motion that carries the distal segment from pose i to pose j).
    """
    i, j = pairs[:, 0], pairs[:, 1]
    r = rotation[j] @ rotation[i].transpose(0, 2, 1)
    p = translation[j] - np.einsum("fab,fb->fa", r, translation[i])
    axis, angle = _axis_angle(r)
    valid = angle >= min_angle
    denominator = 4.0 * np.sin(0.5 * angle) ** 2
    point = np.einsum("fab,fb->fa", np.eye(3) - r.transpose(0, 2, 1), p) / np.where(valid, denominator, 1.0)[:, None]
    along = np.einsum("fi,fi->f", axis, p)
    point[~valid] = np.nan
    axis = axis.copy()
    axis[~valid] = np.nan
    return HelicalAxes(point, axis, angle, along, valid, pairs)


def angle_step_pairs(rotation: FloatArray, min_angle: float, step: int | None = None) -> NDArray[np.intp]:
    """Frame pairs for finite axes: (i, i + step), or greedily from each pose to the first later pose at least
    ``min_angle`` [rad] away, the next pair starting where the last ended."""
    frames = rotation.shape[0]
    if step is not None:
        if not 1 <= step < frames:
            raise InvalidInputError(f"step must be 1..{frames - 1} frames, got {step}")
        start = np.arange(frames - step)
        return np.stack([start, start + step], axis=1)
    pairs = []
    i = 0
    while i < frames - 1:
        far = np.flatnonzero(rotation_angle(rotation[i], rotation[i + 1 :]) >= min_angle)
        if far.size == 0:
            break
        j = i + 1 + int(far[0])
        pairs.append((i, j))
        i = j
    return np.array(pairs, dtype=np.intp).reshape(-1, 2)

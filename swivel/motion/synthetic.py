"""Synthetic trials with known truth: hinge, ball, screw and evolving-axis (subtalar H2) joints, with the
proximal segment fixed or moving ("suspended"), markers from cluster templates, optional Gaussian noise.

Units: metres, radians, seconds. The truth is given in the proximal segment's frame and per frame in the lab.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from scipy.spatial.transform import Rotation

from swivel.errors import InvalidInputError
from swivel.kinematics.rotations import FloatArray
from swivel.motion.markers import MarkerData

JointKind = Literal["hinge", "ball", "screw", "subtalar-h2"]

#: 4-marker clusters like the shells of the ankle-orthosis study: 60 x 80 mm, not coplanar [m].
PROXIMAL_TEMPLATE = np.array([[0.03, 0.04, 0.16], [-0.03, 0.04, 0.19], [0.03, -0.04, 0.21], [-0.03, -0.04, 0.15]])
DISTAL_TEMPLATE = np.array([[0.09, 0.04, -0.04], [0.05, 0.04, -0.07], [0.09, -0.04, -0.08], [0.05, -0.04, -0.03]])


@dataclass(frozen=True)
class Truth:
    """The joint as built: ``point``/``direction`` [m] in the proximal segment frame (``direction`` None for a
    ball joint, whose ``point`` is the centre), ``pitch`` [m/rad] for a screw, and per-frame lab lines."""

    kind: str
    point: FloatArray
    direction: FloatArray | None
    point_lab: FloatArray
    direction_lab: FloatArray | None
    pitch: float = 0.0


@dataclass(frozen=True)
class SyntheticTrial:
    markers: MarkerData
    proximal: tuple[str, ...]
    distal: tuple[str, ...]
    truth: Truth
    relative_rotation: FloatArray  # distal segment in the proximal segment frame, (frames, 3, 3)
    relative_translation: FloatArray  # (frames, 3) [m]
    proximal_rotation: FloatArray = field(repr=False)  # proximal segment in the lab
    proximal_translation: FloatArray = field(repr=False)


def _moving_proximal(times: FloatArray, rng: np.random.Generator) -> tuple[FloatArray, FloatArray]:
    """A smooth wandering pose (up to ~25 deg, ~0.15 m): sums of slow sinusoids with random phases."""
    phases = rng.uniform(0, 2 * np.pi, (2, 3))
    rates = np.array([0.31, 0.47, 0.23])
    rotvec = 0.25 * np.sin(2 * np.pi * rates * times[:, None] + phases[0])
    translation = np.array([0.8, 0.4, 0.9]) + 0.15 * np.sin(2 * np.pi * rates[::-1] * times[:, None] + phases[1])
    return Rotation.from_rotvec(rotvec).as_matrix(), translation


def _relative_motion(
    kind: JointKind,
    times: FloatArray,
    range_of_motion: float,
    cycles: float,
    point: FloatArray,
    direction: FloatArray,
    pitch: float,
) -> tuple[FloatArray, FloatArray]:
    duration = times[-1] if times[-1] > 0 else 1.0
    wave = np.sin(2 * np.pi * cycles * times / duration)
    if kind == "ball":
        second = np.sin(2 * np.pi * cycles * 1.37 * times / duration + 1.0)
        third = np.sin(2 * np.pi * cycles * 0.61 * times / duration + 2.0)
        rotvec = 0.5 * range_of_motion * np.column_stack([wave, second, 0.6 * third])
        rotation = Rotation.from_rotvec(rotvec).as_matrix()
        return rotation, point - rotation @ point
    if kind == "subtalar-h2":
        from swivel.motion.subtalar import SubtalarJoint

        joint = SubtalarJoint("H2")
        t = 0.5 * range_of_motion * wave
        return joint.orientation(t), joint.centre(t)
    angle = 0.5 * range_of_motion * wave
    rotation = Rotation.from_rotvec(angle[:, None] * direction).as_matrix()
    translation = point - rotation @ point + (pitch * angle)[:, None] * direction
    return rotation, translation


def synthetic_trial(
    kind: JointKind = "hinge",
    frames: int = 500,
    rate: float = 100.0,
    range_of_motion: float = np.radians(50.0),
    cycles: float = 5.0,
    suspended: bool = False,
    noise: float = 0.0,
    point: FloatArray | None = None,
    direction: FloatArray | None = None,
    pitch: float = 0.0,
    seed: int = 0,
) -> SyntheticTrial:
    """Markers of two 4-marker clusters about a known joint.

    Args:
        kind: "hinge", "ball", "screw" (a hinge with ``pitch`` [m/rad]) or "subtalar-h2" (the evolving axis).
        range_of_motion: [rad] peak to peak (for "subtalar-h2": of the travel angle t, within ±t_max).
        suspended: the proximal segment moves too (else it is fixed at a lab pose).
        noise: [m] standard deviation of independent Gaussian noise on every coordinate.
        point, direction: the joint in the proximal segment frame (default (0.01, 0.0, 0.0) m, an oblique
            axis mostly along y).
    """
    if frames < 3 or rate <= 0:
        raise InvalidInputError("a synthetic trial needs at least 3 frames and a positive rate")
    point = np.array([0.01, 0.0, 0.0]) if point is None else np.asarray(point, dtype=float)
    direction = np.array([0.2, 0.95, -0.1]) if direction is None else np.asarray(direction, dtype=float)
    direction = direction / np.linalg.norm(direction)
    rng = np.random.default_rng(seed)
    times = np.arange(frames) / rate
    relative_rotation, relative_translation = _relative_motion(
        kind, times, range_of_motion, cycles, point, direction, pitch if kind == "screw" else 0.0
    )
    if suspended:
        proximal_rotation, proximal_translation = _moving_proximal(times, rng)
    else:
        fixed = Rotation.from_rotvec([0.1, -0.2, 0.3]).as_matrix()
        proximal_rotation = np.repeat(fixed[None], frames, axis=0)
        proximal_translation = np.repeat(np.array([[0.8, 0.4, 0.9]]), frames, axis=0)
    distal_rotation = proximal_rotation @ relative_rotation
    distal_translation = proximal_translation + np.einsum("fij,fj->fi", proximal_rotation, relative_translation)
    proximal_markers = np.einsum("fij,mj->fmi", proximal_rotation, PROXIMAL_TEMPLATE) + proximal_translation[:, None]
    distal_markers = np.einsum("fij,mj->fmi", distal_rotation, DISTAL_TEMPLATE) + distal_translation[:, None]
    positions = np.concatenate([proximal_markers, distal_markers], axis=1)
    if noise > 0:
        positions = positions + rng.normal(0.0, noise, positions.shape)
    proximal_names, distal_names = ("P1", "P2", "P3", "P4"), ("D1", "D2", "D3", "D4")
    markers = MarkerData(proximal_names + distal_names, positions, rate, "m")
    axis_direction = None if kind in ("ball", "subtalar-h2") else direction
    truth = Truth(
        kind=kind,
        point=point,
        direction=axis_direction,
        point_lab=np.einsum("fij,j->fi", proximal_rotation, point) + proximal_translation,
        direction_lab=None if axis_direction is None else np.einsum("fij,j->fi", proximal_rotation, direction),
        pitch=pitch if kind == "screw" else 0.0,
    )
    return SyntheticTrial(
        markers,
        proximal_names,
        distal_names,
        truth,
        relative_rotation,
        relative_translation,
        proximal_rotation,
        proximal_translation,
    )

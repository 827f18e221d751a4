"""Segment frames from landmarks, per frame: the two rules of the source studies and two ISB presets.

Every rule returns ``transform_segment_to_lab`` as rotations (frames, 3, 3) with the axes as columns and
origins (frames, 3) [m]. Landmarks are (frames, 3) arrays [m].
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np

from swivel.errors import InvalidInputError
from swivel.kinematics.rotations import FloatArray

_DEGENERATE = 1e-9  # [m^2] cross products below this: the landmarks are collinear


def _unit(vector: FloatArray, what: str) -> FloatArray:
    norm = np.linalg.norm(vector, axis=-1, keepdims=True)
    if (norm < _DEGENERATE).any() or not np.isfinite(norm).all():
        raise InvalidInputError(f"segment frame: {what} is undefined (coincident or collinear landmarks, or a gap)")
    return np.asarray(vector / norm, dtype=float)


@dataclass(frozen=True)
class SegmentFrames:
    rotation: FloatArray  # (frames, 3, 3), columns = the segment axes in the lab
    origin: FloatArray  # (frames, 3) [m]


def midpoint_frame(first: FloatArray, second: FloatArray, third: FloatArray) -> SegmentFrames:
    """Bellaera (2021) technical and anatomical frames: origin at the midpoint of the first two landmarks,
    v along first→second, u = v × (third − origin), w = u × v; axes (u, v, w). For the leg shell: first =
    medial distal, second = lateral distal, third = medial proximal marker (u points anterior on a left leg)."""
    origin = 0.5 * (first + second)
    v = _unit(second - first, "v (first -> second)")
    u = _unit(np.cross(v, third - origin), "u (normal to the three landmarks)")
    return SegmentFrames(np.stack([u, v, np.cross(u, v)], axis=-1), origin)


def origin_axis_frame(origin: FloatArray, x_point: FloatArray, aux: FloatArray) -> SegmentFrames:
    """Huesa Berral (2016) bone frames: x = x_point − origin, y = x × (aux − origin), z = x × y; origin at
    ``origin``. Talus: origin AstrAL, x_point AstrAM, aux AstrPL; calcaneus: CalMS, CalLI, CalMI."""
    x = _unit(x_point - origin, "x (origin -> x_point)")
    y = _unit(np.cross(x, aux - origin), "y (normal to the three landmarks)")
    return SegmentFrames(np.stack([x, y, np.cross(x, y)], axis=-1), origin)


def isb_thorax(ij: FloatArray, c7: FloatArray, px: FloatArray, t8: FloatArray) -> SegmentFrames:
    """ISB thorax (Wu et al. 2005): origin IJ; Y from mid(PX, T8) to mid(IJ, C7), up; Z normal to the plane
    (IJ, C7, mid(PX, T8)), pointing right; X = Y × Z, forward."""
    upper, lower = 0.5 * (ij + c7), 0.5 * (px + t8)
    y = _unit(upper - lower, "Y (mid PX-T8 -> mid IJ-C7)")
    z = _unit(np.cross(ij - lower, c7 - lower), "Z (normal to IJ, C7, mid PX-T8)")
    z = _unit(z - np.einsum("fi,fi->f", z, y)[:, None] * y, "Z")
    return SegmentFrames(np.stack([np.cross(y, z), y, z], axis=-1), ij)


def isb_humerus_right(gh: FloatArray, el: FloatArray, em: FloatArray) -> SegmentFrames:
    """ISB humerus, option 1, right arm (Wu et al. 2005): origin GH; Y from mid(EL, EM) to GH; X normal to
    the plane (EL, EM, GH), forward; Z = X × Y, right (lateral)."""
    y = _unit(gh - 0.5 * (el + em), "Y (mid EL-EM -> GH)")
    x = _unit(np.cross(y, el - em), "X (normal to EL, EM, GH)")
    return SegmentFrames(np.stack([x, y, np.cross(x, y)], axis=-1), gh)


#: Preset name -> (rule, landmark roles in argument order).
PRESETS: Mapping[str, tuple[Callable[..., SegmentFrames], tuple[str, ...]]] = {
    "midpoint": (midpoint_frame, ("first", "second", "third")),
    "origin-axis": (origin_axis_frame, ("origin", "x_point", "aux")),
    "isb-thorax": (isb_thorax, ("IJ", "C7", "PX", "T8")),
    "isb-humerus-right": (isb_humerus_right, ("GH", "EL", "EM")),
}


def segment_frames(preset: str, landmarks: Mapping[str, FloatArray]) -> SegmentFrames:
    """Frames by a preset rule from named landmarks (each (frames, 3) [m]); the roles are the preset's."""
    if preset not in PRESETS:
        raise InvalidInputError(f"unknown frame preset {preset!r}: expected one of {', '.join(PRESETS)}")
    rule, roles = PRESETS[preset]
    missing = [role for role in roles if role not in landmarks]
    if missing:
        raise InvalidInputError(f"frame preset {preset}: landmark(s) {', '.join(missing)} missing")
    return rule(*(np.atleast_2d(np.asarray(landmarks[role], dtype=float)) for role in roles))

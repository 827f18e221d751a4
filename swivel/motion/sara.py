"""Functional joint axes and centres from two moving segments: SARA (Ehrig et al. 2007, J Biomech 40:2150)
and SCoRE (Ehrig et al. 2006, J Biomech 39:2798).

Both solve the stacked linear system [R_1(t_i)  −R_2(t_i)] (c_1; c_2) = t_2(t_i) − t_1(t_i): a point fixed
in both segment frames. A ball joint makes the 3N×6 matrix full rank (one centre, SCoRE); a hinge makes it
rank 5, and the right singular vector of the smallest singular value is the axis direction in both frames
(SARA). The point is the rank-5 truncated pseudo-inverse solution (the seed code's normal-equation inverse of
the rank-5 matrix is singular; the pseudo-inverse is what was meant).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from swivel.errors import InvalidInputError
from swivel.kinematics.rotations import FloatArray
from swivel.motion.cluster import ClusterPoses

#: σ5/σ1 (axis) or σ6/σ1 (centre) below this: the trial has too little motion for the method.
MIN_MOTION_RATIO = 1e-4
#: auto mode: an axis when σ6/σ5 is below this, else a centre.
AXIS_RANK_RATIO = 0.1

Mode = Literal["axis", "centre", "auto"]


@dataclass(frozen=True)
class JointFit:
    """A point (and for an axis, a direction) fixed in both segments.

    Attributes:
        kind: "axis" or "centre".
        point_proximal, point_distal: [m] the point in each segment's frame (for an axis, the minimum-norm
            point: the axis point nearest both frame origins together).
        direction_proximal, direction_distal: unit axis direction in each frame (None for a centre).
        singular_values: the six singular values of the stacked matrix, descending [unitless].
        residual: (frames,) [m] ‖R_1 c_1 + t_1 − (R_2 c_2 + t_2)‖ per frame.
        point_lab, direction_lab: (frames, 3) the mean of the two segments' estimates in the lab, per frame.
    """

    kind: Literal["axis", "centre"]
    point_proximal: FloatArray
    point_distal: FloatArray
    direction_proximal: FloatArray | None
    direction_distal: FloatArray | None
    singular_values: FloatArray
    residual: FloatArray
    point_lab: FloatArray
    direction_lab: FloatArray | None

    @property
    def rms_residual(self) -> float:
        return float(np.sqrt(np.mean(self.residual**2)))


def _system(proximal: ClusterPoses, distal: ClusterPoses) -> tuple[FloatArray, FloatArray]:
    frames = proximal.rotation.shape[0]
    if distal.rotation.shape[0] != frames:
        raise InvalidInputError(f"the two segments have {frames} and {distal.rotation.shape[0]} frames")
    matrix = np.concatenate([proximal.rotation, -distal.rotation], axis=2).reshape(3 * frames, 6)
    rhs = (distal.translation - proximal.translation).reshape(3 * frames)
    return matrix, rhs


def _fit(proximal: ClusterPoses, distal: ClusterPoses, kind: Literal["axis", "centre"], u, s, vt, rhs) -> JointFit:  # type: ignore[no-untyped-def]
    rank = 5 if kind == "axis" else 6
    solution = vt[:rank].T @ ((u[:, :rank].T @ rhs) / s[:rank])
    c1, c2 = solution[:3], solution[3:]
    lab1 = np.einsum("fij,j->fi", proximal.rotation, c1) + proximal.translation
    lab2 = np.einsum("fij,j->fi", distal.rotation, c2) + distal.translation
    n1 = n2 = direction_lab = None
    if kind == "axis":
        null = vt[5]
        n1, n2 = null[:3] / np.linalg.norm(null[:3]), null[3:] / np.linalg.norm(null[3:])
        d1 = np.einsum("fij,j->fi", proximal.rotation, n1)
        d2 = np.einsum("fij,j->fi", distal.rotation, n2)
        mean = d1 + d2  # both halves of the null vector carry the same sign: R1 n1 = R2 n2
        direction_lab = mean / np.linalg.norm(mean, axis=1, keepdims=True)
    return JointFit(
        kind=kind,
        point_proximal=c1,
        point_distal=c2,
        direction_proximal=n1,
        direction_distal=n2,
        singular_values=s,
        residual=np.linalg.norm(lab1 - lab2, axis=1),
        point_lab=0.5 * (lab1 + lab2),
        direction_lab=direction_lab,
    )


def sara(proximal: ClusterPoses, distal: ClusterPoses, mode: Mode = "axis") -> JointFit:
    """SARA: the functional axis (rank 5) or, with ``mode="centre"`` or an ``auto`` decision, the centre.

    Args:
        proximal, distal: the segments' poses ``transform_cluster_to_lab`` over the same frames.
        mode: "axis", "centre", or "auto" (axis when σ6/σ5 < 0.1).

    Raises:
        InvalidInputError: the trial has too little motion (σ5/σ1, or for a centre σ6/σ1, below 1e-4).
    """
    matrix, rhs = _system(proximal, distal)
    u, s, vt = np.linalg.svd(matrix, full_matrices=False)
    if mode == "auto":
        mode = "axis" if s[5] < AXIS_RANK_RATIO * s[4] else "centre"
    if s[4] < MIN_MOTION_RATIO * s[0]:
        raise InvalidInputError(
            f"not enough relative rotation for a functional {mode}: sigma5/sigma1 = {s[4] / s[0]:.1e} "
            f"(needs at least {MIN_MOTION_RATIO:g})"
        )
    if mode == "centre":
        _check_centre(s)
    return _fit(proximal, distal, mode, u, s, vt, rhs)


def _check_centre(s: FloatArray) -> None:
    if s[5] < AXIS_RANK_RATIO * s[4]:
        raise InvalidInputError(
            f"the motion is about one axis only (sigma6/sigma5 = {s[5] / s[4]:.1e} < {AXIS_RANK_RATIO}): no unique "
            "centre; rotate about more axes, or ask for the axis"
        )


def score(proximal: ClusterPoses, distal: ClusterPoses) -> JointFit:
    """SCoRE: the centre of a ball joint, the full-rank least-squares point fixed in both segments.

    Raises:
        InvalidInputError: the motion is (nearly) about one axis (σ6/σ5 < 0.1), so the centre is not unique.
    """
    matrix, rhs = _system(proximal, distal)
    u, s, vt = np.linalg.svd(matrix, full_matrices=False)
    if s[4] < MIN_MOTION_RATIO * s[0]:
        raise InvalidInputError(
            f"not enough relative rotation for a functional centre: sigma5/sigma1 = {s[4] / s[0]:.1e}"
        )
    _check_centre(s)
    return _fit(proximal, distal, "centre", u, s, vt, rhs)

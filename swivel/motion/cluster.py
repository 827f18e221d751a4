"""Rigid-cluster pose by least squares (Söderkvist & Wedin 1993): R, t with y_k = R x_k + t for each frame.

The cluster template ``x_k`` (local coordinates) comes from a static trial, one frame, or the trial mean
(iterated), never from each frame itself: only a fixed template lets the fit average the markers' noise.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from swivel.errors import InvalidInputError
from swivel.kinematics.rotations import FloatArray

TemplateMode = Literal["mean", "first"]
#: A cluster whose second singular value (of the centred template) is below this fraction of the first
#: is collinear: its rotation about the marker line is undefined.
COLLINEAR_RATIO = 1e-3


@dataclass(frozen=True)
class ClusterPoses:
    """Poses ``transform_cluster_to_lab`` per frame.

    Attributes:
        rotation: (frames, 3, 3), det +1.
        translation: (frames, 3) [m], the lab position of the template origin.
        rms: (frames,) [m] root-mean-square marker residual of each frame's fit.
    """

    rotation: FloatArray
    translation: FloatArray
    rms: FloatArray


def check_cluster(template: FloatArray, what: str = "cluster") -> None:
    """Raise unless ``template`` (markers, 3) has at least 3 finite, non-collinear markers."""
    if template.ndim != 2 or template.shape[1] != 3:
        raise InvalidInputError(f"{what}: expected markers x 3 coordinates, got shape {template.shape}")
    if template.shape[0] < 3:
        raise InvalidInputError(f"{what}: a rigid cluster needs at least 3 markers, got {template.shape[0]}")
    if not np.isfinite(template).all():
        raise InvalidInputError(f"{what}: the template has non-finite coordinates")
    singular = np.linalg.svd(template - template.mean(axis=0), compute_uv=False)
    if singular[0] == 0 or singular[1] < COLLINEAR_RATIO * singular[0]:
        raise InvalidInputError(f"{what}: the markers are collinear (or coincide): the cluster pose is undefined")


def fit_poses(template: FloatArray, positions: FloatArray) -> ClusterPoses:
    """Least-squares rigid poses of ``template`` (markers, 3) onto ``positions`` (frames, markers, 3) [m].

    Z = Y_c X_cᵀ = U D Vᵀ; R = U diag(1, 1, det(U Vᵀ)) Vᵀ (the reflection guard keeps det R = +1 also for
    coplanar clusters); t = ȳ − R x̄.
    """
    check_cluster(template)
    if positions.ndim != 3 or positions.shape[1:] != template.shape:
        raise InvalidInputError(
            f"cluster positions must have shape (frames, {template.shape[0]}, 3), got {positions.shape}"
        )
    x_mean = template.mean(axis=0)
    y_mean = positions.mean(axis=1)
    z = np.einsum("fmi,mj->fij", positions - y_mean[:, None, :], template - x_mean)
    u, _, vt = np.linalg.svd(z)
    sign = np.sign(np.linalg.det(u @ vt))
    sign[sign == 0] = 1.0
    u[:, :, 2] *= sign[:, None]
    rotation = u @ vt
    translation = y_mean - rotation @ x_mean
    fitted = np.einsum("fij,mj->fmi", rotation, template) + translation[:, None, :]
    rms = np.sqrt(((fitted - positions) ** 2).sum(axis=2).mean(axis=1))
    return ClusterPoses(rotation, translation, rms)


def template_from(positions: FloatArray, mode: TemplateMode = "mean", iterations: int = 3) -> FloatArray:
    """A cluster template (markers, 3) [m] from gap-free ``positions`` (frames, markers, 3).

    ``first``: the first frame, centred on its centroid. ``mean``: start from the first frame, fit every frame,
    map each frame's markers back into the cluster frame and average; repeated ``iterations`` times.
    """
    if positions.shape[0] == 0 or not np.isfinite(positions).all():
        raise InvalidInputError("a cluster template needs at least one frame with every marker visible")
    template: FloatArray = positions[0] - positions[0].mean(axis=0)
    check_cluster(template)
    if mode == "first":
        return template
    for _ in range(iterations):
        poses = fit_poses(template, positions)
        local = np.einsum("fji,fmj->fmi", poses.rotation, positions - poses.translation[:, None, :])
        mean = local.mean(axis=0)
        template = mean - mean.mean(axis=0)
    return template


def relative_poses(proximal: ClusterPoses, distal: ClusterPoses) -> tuple[FloatArray, FloatArray]:
    """The distal cluster's pose in the proximal frame per frame: R = R_pᵀ R_d, p = R_pᵀ (t_d − t_p)."""
    rotation = np.einsum("fji,fjk->fik", proximal.rotation, distal.rotation)
    translation = np.einsum("fji,fj->fi", proximal.rotation, distal.translation - proximal.translation)
    return rotation, translation

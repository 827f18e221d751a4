"""Mean axis of a bundle of lines and its dispersion (Woltring 1991, as in Leardini's routine), and where a
line crosses two parallel planes (the orthosis joint placement of Bellaera 2021).

Q_i = I − n_i n_iᵀ, Q = mean Q_i. The pivot c_opt minimises the mean squared distance to the lines:
Q c_opt = mean(Q_i C_i); d_eff = sqrt(mean((c_opt − C_i)ᵀ Q_i (c_opt − C_i))) is that RMS distance. The mean
direction n_opt is the eigenvector of Q's smallest eigenvalue λ = mean sin²χ_i, and χ_eff = arcsin √λ.
A bundle of parallel lines makes Q singular (rank 2): then c_opt is the point of the mean line nearest the
reference point (the pseudo-inverse solution), instead of an inverse of a singular matrix.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from swivel.errors import InvalidInputError
from swivel.kinematics.rotations import FloatArray

#: Q's smallest eigenvalue (mean sin² of the tilts) below this: the lines are parallel (to ~1e-5 rad), c_opt
#: is not unique.
PARALLEL_EIGENVALUE = 1e-10


@dataclass(frozen=True)
class MeanAxis:
    """The mean line (``point`` c_opt [m], unit ``direction`` n_opt) and the bundle's dispersion.

    Attributes:
        d_eff: [m] RMS distance from c_opt to the lines.
        chi_eff: [rad] angular dispersion arcsin √λ_min.
        parallel: the lines are parallel, so c_opt is the mean line's point nearest ``reference``.
        count: lines used.
    """

    point: FloatArray
    direction: FloatArray
    d_eff: float
    chi_eff: float
    parallel: bool
    count: int


def mean_axis(points: FloatArray, directions: FloatArray, reference: FloatArray | None = None) -> MeanAxis:
    """Mean axis of lines (points (n, 3) [m], directions (n, 3), any length and sign; NaN rows are dropped).

    Args:
        reference: [m] for a parallel bundle, c_opt is the mean line's point nearest it (default the origin).

    Raises:
        InvalidInputError: no line left, a zero direction, or shapes that differ.
    """
    points, directions = np.asarray(points, dtype=float), np.asarray(directions, dtype=float)
    if points.shape != directions.shape or points.ndim != 2 or points.shape[1] != 3:
        raise InvalidInputError(f"points and directions must both be (n, 3), got {points.shape}, {directions.shape}")
    keep = np.isfinite(points).all(axis=1) & np.isfinite(directions).all(axis=1)
    points, directions = points[keep], directions[keep]
    if points.shape[0] == 0:
        raise InvalidInputError("the bundle has no defined axis")
    norms = np.linalg.norm(directions, axis=1)
    if (norms == 0).any():
        raise InvalidInputError("an axis direction is the zero vector")
    n = directions / norms[:, None]
    q_i = np.eye(3) - np.einsum("fi,fj->fij", n, n)
    q = q_i.mean(axis=0)
    rhs = np.einsum("fij,fj->i", q_i, points) / points.shape[0]
    eigenvalues, eigenvectors = np.linalg.eigh(q)  # ascending
    direction = eigenvectors[:, 0]
    aligned = n * np.where(n @ direction < 0, -1.0, 1.0)[:, None]  # n and −n are one line; the mean needs a sign
    if direction @ aligned.mean(axis=0) < 0:
        direction = -direction
    parallel = bool(eigenvalues[0] < PARALLEL_EIGENVALUE)
    origin = np.zeros(3) if reference is None else np.asarray(reference, dtype=float)
    if parallel:
        inverse = sum(np.outer(v, v) / e for e, v in zip(eigenvalues[1:], eigenvectors[:, 1:].T, strict=True))
        point = inverse @ (rhs - q @ origin) + origin
    else:
        point = np.linalg.solve(q, rhs)
    offset = point - points
    # Each term is >= 0 in exact arithmetic; round-off makes it slightly negative when c_opt lies on the lines.
    d_eff = float(np.sqrt(max(float(np.einsum("fi,fij,fj->f", offset, q_i, offset).mean()), 0.0)))
    if not (np.isfinite(point).all() and np.isfinite(d_eff)):
        raise InvalidInputError("the coordinates are too large for a finite mean axis (overflow)")
    # λ_min = n_optᵀ Q n_opt = mean |n_i × n_opt|², summed from the cross products: no sqrt(eps) floor.
    sin_squared = float(np.mean(np.sum(np.cross(n, direction) ** 2, axis=1)))
    chi = float(np.arcsin(np.sqrt(min(sin_squared, 1.0))))
    return MeanAxis(point, direction, d_eff, chi, parallel, int(points.shape[0]))


@dataclass(frozen=True)
class PlaneCrossings:
    """Where a line crosses the planes x_k = +h and x_k = −h of a frame, and its orientation there.

    Attributes:
        positive, negative: [m] the crossing points A (x_k = +h) and B (x_k = −h).
        transverse, frontal: [rad] atan2 of the direction's other two components over its k component
            (with k = 1, the v axis: atan2(n_u, n_v) and atan2(n_w, n_v)).
    """

    positive: FloatArray
    negative: FloatArray
    transverse: float
    frontal: float


def plane_crossings(point: FloatArray, direction: FloatArray, half_width: float, axis: int = 1) -> PlaneCrossings:
    """A = c + n (h − c_k)/n_k and B = c + n (−h − c_k)/n_k for the line (c, n) and the planes x_k = ±h.

    Raises:
        InvalidInputError: the line is parallel to the planes (|n_k| < 1e-9 of |n|).
    """
    c, n = np.asarray(point, dtype=float), np.asarray(direction, dtype=float)
    n = n / np.linalg.norm(n)
    if abs(n[axis]) < 1e-9:
        raise InvalidInputError(f"the axis is parallel to the planes x{axis} = ±h: it never crosses them")
    if n[axis] < 0:
        n = -n
    others = [i for i in range(3) if i != axis]
    return PlaneCrossings(
        positive=c + n * (half_width - c[axis]) / n[axis],
        negative=c + n * (-half_width - c[axis]) / n[axis],
        transverse=float(np.arctan2(n[others[0]], n[axis])),
        frontal=float(np.arctan2(n[others[1]], n[axis])),
    )

"""Damped Newton (Levenberg-Marquardt) steps on the pose error, clipped to the joint limits: a cheap first try
for the IPOPT starts.

IPOPT costs about 0.6 ms per call before its first iteration and 0.15 ms per iteration (measured on the iiwa);
a Newton step costs about 0.1 ms, and :func:`damped_newton_batch` steps several starts at once for about the
price of one (numpy batches; the time is per-call overhead). From good starts (the nearest library
configurations) a few steps usually meet the tolerance; when they do not (a limit in the way, a singularity,
far starts), IPOPT takes over from the better of each start and its Newton end point.

Step: ``dq = J^T (J J^T + lambda I)^-1 e`` with ``e`` = (p* - p, log(R* R^T)) in the world frame, the rows
weighted by sqrt of the pose weights, and ``lambda`` = :data:`DAMPING` * |e|^2 (large far away, vanishing at the
solution); the step is capped at :data:`MAX_STEP` rad and the result clipped into the limits.
"""

from __future__ import annotations

import numpy as np

from swivel.kinematics.rotations import FloatArray
from swivel.solvers.numeric.casadi_chain import casadi_chain, mapped_fk_jacobian
from swivel.solvers.numeric.chain import Chain

#: Steps per start at most.
MAX_STEPS = 20
#: lambda = DAMPING * |e|^2 (e in m and rad).
DAMPING = 1e-2
#: Largest joint step [rad] (max norm).
MAX_STEP = 0.5


def rotation_log(rotation: FloatArray) -> FloatArray:
    """Rotation vector [rad] (axis * angle, angle in [0, pi]) of a 3x3 rotation."""
    skew = 0.5 * np.array(
        [rotation[2, 1] - rotation[1, 2], rotation[0, 2] - rotation[2, 0], rotation[1, 0] - rotation[0, 1]]
    )
    sine = float(np.linalg.norm(skew))
    cosine = 0.5 * (float(np.trace(rotation)) - 1.0)
    angle = float(np.arctan2(sine, cosine))
    if sine < 1e-9:
        if cosine > 0:  # near identity: the vee of the skew part is the rotation vector to second order
            return skew
        # near pi: the axis from the symmetric part (R + I) / 2 = a a^T
        symmetric = 0.5 * (rotation + np.eye(3))
        axis = symmetric[int(np.argmax(np.diag(symmetric)))]
        return np.asarray(angle * axis / np.linalg.norm(axis))
    return np.asarray(skew * (angle / sine))


def damped_newton(
    chain: Chain,
    target: FloatArray,
    q0: FloatArray,
    position_weight: float,
    orientation_weight: float,
    position_tolerance: float,
    orientation_tolerance: float,
) -> tuple[FloatArray, int]:
    """Newton steps from ``q0`` [rad] toward ``target`` (4, 4) [m] until within tolerance (and one more step, kept
    if it helps: residuals then end near round-off, not just under the tolerance) or :data:`MAX_STEPS`.

    Returns:
        The last configuration (inside the limits) [rad] and the number of steps taken.
    """
    functions = casadi_chain(chain)
    position_only = orientation_weight == 0
    rows = slice(0, 3) if position_only else slice(0, 6)
    scale = np.sqrt(np.array([position_weight] * 3 + [orientation_weight] * 3))[rows]
    q = np.clip(np.asarray(q0, dtype=float), chain.lower, chain.upper)
    met: tuple[FloatArray, float, int] | None = None  # (q, |error|, step) once within tolerance
    for step in range(MAX_STEPS + 1):
        transform, jacobian = functions.fk_jacobian(q)
        transform, jacobian = np.asarray(transform), np.asarray(jacobian)
        position_error = target[:3, 3] - transform[:3, 3]
        rotation_error = rotation_log(target[:3, :3] @ transform[:3, :3].T)
        error = np.concatenate([position_error, rotation_error])[rows] * scale
        size = float(np.linalg.norm(error))
        if met is not None:  # one step past the tolerance: Newton's quadratic convergence, nearly for free
            return (q, step) if size < met[1] else (met[0], met[2])
        if np.linalg.norm(position_error) <= position_tolerance and (
            position_only or np.linalg.norm(rotation_error) <= orientation_tolerance
        ):
            met = (q, size, step)
        elif step == MAX_STEPS:
            break
        weighted = jacobian[rows] * scale[:, None]
        damping = DAMPING * size**2
        dq = weighted.T @ np.linalg.solve(weighted @ weighted.T + damping * np.eye(weighted.shape[0]), error)
        largest = float(np.abs(dq).max())
        if largest > MAX_STEP:
            dq *= MAX_STEP / largest
        q = np.clip(q + dq, chain.lower, chain.upper)
    return q, MAX_STEPS


def rotation_logs(rotation: FloatArray) -> FloatArray:
    """Rotation vectors (B, 3) [rad] of rotations (B, 3, 3) (:func:`rotation_log`, vectorised)."""
    skew = 0.5 * np.stack(
        [
            rotation[:, 2, 1] - rotation[:, 1, 2],
            rotation[:, 0, 2] - rotation[:, 2, 0],
            rotation[:, 1, 0] - rotation[:, 0, 1],
        ],
        axis=-1,
    )
    sine = np.linalg.norm(skew, axis=-1)
    cosine = 0.5 * (np.trace(rotation, axis1=1, axis2=2) - 1.0)
    angle = np.arctan2(sine, cosine)
    out = skew * np.where(sine < 1e-9, 1.0, angle / np.maximum(sine, 1e-300))[:, None]
    for index in np.flatnonzero((sine < 1e-9) & (cosine < 0)):  # near pi: rare, exact scalar branch
        out[index] = rotation_log(rotation[index])
    return out


def _frames_batch(chain: Chain, q: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Hand poses (B, 4, 4) and geometric Jacobians (B, 6, n) of configurations (B, n), in one CasADi call."""
    count, n = q.shape
    transforms, jacobians = mapped_fk_jacobian(chain, count)(q.T)
    transform = np.asarray(transforms).reshape(4, count, 4).transpose(1, 0, 2)
    return transform, np.asarray(jacobians).reshape(6, count, n).transpose(1, 0, 2)


def damped_newton_batch(
    chain: Chain,
    target: FloatArray,
    q0: FloatArray,
    position_weight: float,
    orientation_weight: float,
    position_tolerance: float,
    orientation_tolerance: float,
) -> tuple[int | None, FloatArray, int]:
    """Newton steps from several starts ``q0`` (B, n) [rad] at once, until one meets the tolerance.

    Returns:
        ``(index, q, steps)``: the first start (lowest index) that met the tolerance, or None; ``q`` (B, n) each
        start's best configuration met (smallest weighted error, inside the limits; the winner's after one more
        step when that helped); the number of steps taken.
    """
    position_only = orientation_weight == 0
    rows = slice(0, 3) if position_only else slice(0, 6)
    scale = np.sqrt(np.array([position_weight] * 3 + [orientation_weight] * 3))[rows]
    q = np.clip(np.asarray(q0, dtype=float), chain.lower, chain.upper)
    eye = np.eye(3 if position_only else 6)
    met: tuple[int, FloatArray, float] | None = None
    best_q, best_size = q.copy(), np.full(q.shape[0], np.inf)
    for step in range(MAX_STEPS + 1):
        transform, jacobian = _frames_batch(chain, q)
        position_error = target[:3, 3] - transform[:, :3, 3]
        rotation_error = rotation_logs(target[:3, :3] @ np.swapaxes(transform[:, :3, :3], 1, 2))
        error = np.concatenate([position_error, rotation_error], axis=1)[:, rows] * scale
        size = np.linalg.norm(error, axis=1)
        improved = size < best_size
        best_q[improved], best_size[improved] = q[improved], size[improved]
        if met is not None:  # one step past the tolerance: kept only if it helped (best_q holds the better)
            return met[0], best_q, step
        ok = np.linalg.norm(position_error, axis=1) <= position_tolerance
        if not position_only:
            ok &= np.linalg.norm(rotation_error, axis=1) <= orientation_tolerance
        if np.any(ok):
            index = int(np.flatnonzero(ok)[0])
            met = (index, q[index].copy(), float(size[index]))
            if step == MAX_STEPS:
                return index, best_q, step
        elif step == MAX_STEPS:
            break
        weighted = jacobian[:, rows] * scale[None, :, None]
        damping = DAMPING * size**2
        gram = weighted @ np.swapaxes(weighted, 1, 2) + damping[:, None, None] * eye
        dq = np.einsum("bji,bj->bi", weighted, np.linalg.solve(gram, error[..., None])[..., 0])
        largest = np.abs(dq).max(axis=1)
        dq *= np.minimum(1.0, MAX_STEP / np.maximum(largest, 1e-300))[:, None]
        q = np.clip(q + dq, chain.lower, chain.upper)
    return None, best_q, MAX_STEPS

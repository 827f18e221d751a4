"""Compiled (numba) damped Newton steps on a general revolute chain: FK, geometric Jacobian, pose error, one
Levenberg-Marquardt step, all in scalar loops (a step costs about a microsecond, not the ~0.1 ms of the same
step through numpy or a CasADi call). Layout and meaning in ``swivel.solvers.numeric.newton``.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from swivel.kinematics.kernels import axis_rotation_kernel, rotation_angle_kernel


@njit(cache=True, nogil=True)
def _forward_and_jacobian(fixed, axes, offsets, q, transform, jacobian):
    """transform <- hand pose (4x4); jacobian <- (6, n): rows 0-2 linear, 3-5 angular (world frame)."""
    n = q.shape[0]
    origins = np.empty((n, 3))
    omegas = np.empty((n, 3))
    current = fixed[0].copy()
    rotated = np.empty((4, 4))
    rotation = np.empty((3, 3))
    for i in range(n):
        x, y, z = axes[i, 0], axes[i, 1], axes[i, 2]
        angle = q[i] + offsets[i]
        r00, r01, r02, r10, r11, r12, r20, r21, r22 = axis_rotation_kernel(x, y, z, math.cos(angle), math.sin(angle))
        rotation[0, 0], rotation[0, 1], rotation[0, 2] = r00, r01, r02
        rotation[1, 0], rotation[1, 1], rotation[1, 2] = r10, r11, r12
        rotation[2, 0], rotation[2, 1], rotation[2, 2] = r20, r21, r22
        for r in range(3):
            for k in range(3):
                rotated[r, k] = (
                    current[r, 0] * rotation[0, k] + current[r, 1] * rotation[1, k] + current[r, 2] * rotation[2, k]
                )
            rotated[r, 3] = current[r, 3]
            origins[i, r] = current[r, 3]
        rotated[3, 0], rotated[3, 1], rotated[3, 2], rotated[3, 3] = 0.0, 0.0, 0.0, 1.0
        for r in range(3):
            omegas[i, r] = rotated[r, 0] * x + rotated[r, 1] * y + rotated[r, 2] * z
        following = fixed[i + 1]
        for r in range(4):
            for k in range(4):
                current[r, k] = (
                    rotated[r, 0] * following[0, k]
                    + rotated[r, 1] * following[1, k]
                    + rotated[r, 2] * following[2, k]
                    + rotated[r, 3] * following[3, k]
                )
    transform[:, :] = current
    for i in range(n):
        dx = current[0, 3] - origins[i, 0]
        dy = current[1, 3] - origins[i, 1]
        dz = current[2, 3] - origins[i, 2]
        wx, wy, wz = omegas[i, 0], omegas[i, 1], omegas[i, 2]
        jacobian[0, i] = wy * dz - wz * dy
        jacobian[1, i] = wz * dx - wx * dz
        jacobian[2, i] = wx * dy - wy * dx
        jacobian[3, i] = wx
        jacobian[4, i] = wy
        jacobian[5, i] = wz


@njit(cache=True, nogil=True)
def _rotation_error(target, transform, out):
    """out[0:3] <- rotation vector of R* R^T (world frame) [rad]."""
    m = np.empty((3, 3))
    for r in range(3):
        for k in range(3):
            m[r, k] = target[r, 0] * transform[k, 0] + target[r, 1] * transform[k, 1] + target[r, 2] * transform[k, 2]
    sx = 0.5 * (m[2, 1] - m[1, 2])
    sy = 0.5 * (m[0, 2] - m[2, 0])
    sz = 0.5 * (m[1, 0] - m[0, 1])
    sine = math.sqrt(sx * sx + sy * sy + sz * sz)
    cosine = 0.5 * (m[0, 0] + m[1, 1] + m[2, 2] - 1.0)
    angle = rotation_angle_kernel(m[2, 1] - m[1, 2], m[0, 2] - m[2, 0], m[1, 0] - m[0, 1], m[0, 0] + m[1, 1] + m[2, 2])
    if sine >= 1e-9:
        factor = angle / sine
        out[0], out[1], out[2] = sx * factor, sy * factor, sz * factor
    elif cosine > 0.0:
        out[0], out[1], out[2] = sx, sy, sz
    else:  # near pi: the axis from the symmetric part (R + I) / 2 = a a^T
        best = 0
        for d in range(1, 3):
            if m[d, d] > m[best, best]:
                best = d
        ax = 0.5 * (m[best, 0] + (1.0 if best == 0 else 0.0))
        ay = 0.5 * (m[best, 1] + (1.0 if best == 1 else 0.0))
        az = 0.5 * (m[best, 2] + (1.0 if best == 2 else 0.0))
        norm = math.sqrt(ax * ax + ay * ay + az * az)
        out[0], out[1], out[2] = angle * ax / norm, angle * ay / norm, angle * az / norm


@njit(cache=True, nogil=True)
def _solve_spd(matrix, rhs, size):
    """Solve matrix[:size, :size] x = rhs[:size] (symmetric positive definite) by Cholesky; rhs <- x."""
    lower = np.zeros((size, size))
    for i in range(size):
        for j in range(i + 1):
            total = matrix[i, j]
            for k in range(j):
                total -= lower[i, k] * lower[j, k]
            if i == j:
                lower[i, i] = math.sqrt(max(total, 1e-300))
            else:
                lower[i, j] = total / lower[j, j]
    for i in range(size):
        total = rhs[i]
        for k in range(i):
            total -= lower[i, k] * rhs[k]
        rhs[i] = total / lower[i, i]
    for i in range(size - 1, -1, -1):
        total = rhs[i]
        for k in range(i + 1, size):
            total -= lower[k, i] * rhs[k]
        rhs[i] = total / lower[i, i]


@njit(cache=True, inline="always")
def _damped_step(jacobian, scale, error, rows, damping, gram, y, dq):
    """dq <- A^T (A A^T + damping I)^-1 e with A = diag(scale) J (first ``rows`` rows); returns max |dq_j|."""
    n = dq.shape[0]
    for r in range(rows):
        for k in range(r + 1):
            total = 0.0
            for j in range(n):
                total += scale[r] * jacobian[r, j] * scale[k] * jacobian[k, j]
            gram[r, k] = total
            gram[k, r] = total
        gram[r, r] += damping
        y[r] = error[r]
    _solve_spd(gram, y, rows)
    largest = 0.0
    for j in range(n):
        total = 0.0
        for r in range(rows):
            total += scale[r] * jacobian[r, j] * y[r]
        dq[j] = total
        largest = max(largest, abs(total))
    return largest


@njit(cache=True, nogil=True)
def newton_batch(
    fixed,
    axes,
    offsets,
    lower,
    upper,
    target,
    seeds,
    weights,
    tolerances,
    settings,
    best_q,
):
    """Damped Newton from each seed in turn until one meets the tolerance.

    Args (arrays): fixed (n+1, 4, 4), axes (n, 3), offsets/lower/upper (n,), target (4, 4), seeds (B, n),
        weights (2,) = position, orientation weight (orientation 0: position only), tolerances (2,) [m, rad],
        settings (3,) = max steps, damping, max step [rad]; best_q (B, n) out: each seed's best iterate.

    Returns:
        (index of the first seed that met the tolerance or -1, steps taken on it).
    """
    n = seeds.shape[1]
    max_steps = int(settings[0])
    damping_factor, max_step = settings[1], settings[2]
    position_only = weights[1] == 0.0
    rows = 3 if position_only else 6
    scale = np.empty(6)
    for r in range(3):
        scale[r] = math.sqrt(weights[0])
        scale[r + 3] = math.sqrt(weights[1])
    transform = np.empty((4, 4))
    jacobian = np.empty((6, n))
    error = np.empty(6)
    rotation_error = np.empty(3)
    gram = np.empty((6, 6))
    y = np.empty(6)
    q = np.empty(n)
    dq = np.empty(n)
    for seed in range(seeds.shape[0]):
        for j in range(n):
            q[j] = min(max(seeds[seed, j], lower[j]), upper[j])
            best_q[seed, j] = q[j]
        best_size = np.inf
        met_size = -1.0  # >= 0 once the tolerance was met (one more step is then taken)
        met_steps = 0
        for step in range(max_steps + 1):
            _forward_and_jacobian(fixed, axes, offsets, q, transform, jacobian)
            _rotation_error(target, transform, rotation_error)
            position_norm = 0.0
            for r in range(3):
                error[r] = target[r, 3] - transform[r, 3]
                position_norm += error[r] * error[r]
                error[r + 3] = rotation_error[r]
            position_norm = math.sqrt(position_norm)
            rotation_norm = math.sqrt(rotation_error[0] ** 2 + rotation_error[1] ** 2 + rotation_error[2] ** 2)
            size = 0.0
            for r in range(rows):
                error[r] *= scale[r]
                size += error[r] * error[r]
            size = math.sqrt(size)
            if size < best_size:
                best_size = size
                for j in range(n):
                    best_q[seed, j] = q[j]
            if met_size >= 0.0:
                return seed, met_steps + 1 if size < met_size else met_steps
            if position_norm <= tolerances[0] and (position_only or rotation_norm <= tolerances[1]):
                met_size, met_steps = size, step
                if step == max_steps:
                    return seed, step
            elif step == max_steps:
                break
            largest = _damped_step(jacobian, scale, error, rows, damping_factor * size * size, gram, y, dq)
            factor = 1.0 if largest <= max_step else max_step / largest
            for j in range(n):
                q[j] = min(max(q[j] + factor * dq[j], lower[j]), upper[j])
    return -1, max_steps

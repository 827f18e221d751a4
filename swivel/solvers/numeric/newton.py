"""Damped Newton (Levenberg-Marquardt) steps on the pose error, clipped to the joint limits: a cheap first try
for the IPOPT starts.

IPOPT costs about 0.6 ms per call before its first iteration and 0.15 ms per iteration (measured on the iiwa);
a compiled Newton step (:func:`damped_newton_batch`, ``newton_kernel``) costs about a microsecond. From good
starts (the nearest library configurations) a few steps usually meet the tolerance; when they do not (a limit
in the way, a singularity, far starts), IPOPT takes over from each start's best Newton iterate.
:func:`damped_newton` is the same step in numpy with the CasADi Jacobian (the reference the kernel is tested
against).

Step: ``dq = J^T (J J^T + lambda I)^-1 e`` with ``e`` = (p* - p, log(R* R^T)) in the world frame, the rows
weighted by sqrt of the pose weights, and ``lambda`` = :data:`DAMPING` * |e|^2 (large far away, vanishing at the
solution); the step is capped at :data:`MAX_STEP` rad and the result clipped into the limits.
"""

from __future__ import annotations

import numpy as np

from swivel.kinematics.chain import require_uncoupled
from swivel.kinematics.rotations import FloatArray
from swivel.solvers.numeric.casadi_chain import casadi_chain
from swivel.solvers.numeric.chain import Chain, rotation_vector
from swivel.solvers.numeric.newton_kernel import newton_batch

#: Steps per start at most.
MAX_STEPS = 20
#: lambda = DAMPING * |e|^2 (e in m and rad).
DAMPING = 1e-2
#: Largest joint step [rad] (max norm).
MAX_STEP = 0.5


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
        rotation_error = rotation_vector(target[:3, :3] @ transform[:3, :3].T)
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


def damped_newton_batch(
    chain: Chain,
    target: FloatArray,
    q0: FloatArray,
    position_weight: float,
    orientation_weight: float,
    position_tolerance: float,
    orientation_tolerance: float,
) -> tuple[int | None, FloatArray, int]:
    """Newton steps from each start ``q0`` (B, n) [rad] in turn (compiled), until one meets the tolerance.

    Returns:
        ``(index, q, steps)``: the first start (lowest index) that met the tolerance, or None; ``q`` (B, n) each
        start's best configuration met (smallest weighted error, inside the limits; the winner's after one more
        step when that helped; starts after the winner are not stepped and come back clipped into the limits);
        the steps taken on the winner.
    """
    require_uncoupled(chain, "Newton")
    seeds = np.ascontiguousarray(q0, dtype=float)
    best_q = np.clip(seeds, chain.lower, chain.upper)  # seeds after the winner are not visited: they stay as given
    index, steps = newton_batch(
        chain.fixed,
        chain.axes,
        chain.offsets,
        chain.lower,
        chain.upper,
        np.ascontiguousarray(target, dtype=float),
        seeds,
        np.array([position_weight, orientation_weight]),
        np.array([position_tolerance, orientation_tolerance]),
        np.array([MAX_STEPS, DAMPING, MAX_STEP], dtype=float),
        best_q,
    )
    return (None if index < 0 else int(index)), best_q, int(steps)

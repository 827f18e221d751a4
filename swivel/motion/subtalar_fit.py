"""Identify the subtalar model's ϕ from measured instantaneous axes (the future work of Huesa Berral 2016):
least squares in CasADi, solved by IPOPT, over ϕ and each sample's travel angle t_i.

Objective: Σ ‖n_model(t_i, ϕ) × n_i‖² + w Σ (distance of the measured axis point s_i to the model's axis
line / (R + r))², with |t_i| < t_max(ϕ) written as cos t_i ≥ 1 − R²/(2r(R+r)tan²ϕ) + margin, ϕ in [5°, 85°].
Axes are in the calcaneus (cylinder) frame; the registration of that frame to a lab frame is not estimated.
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

from swivel.errors import InvalidInputError, NotConvergedError
from swivel.kinematics.rotations import FloatArray
from swivel.motion.subtalar import SubtalarJoint, screw_expressions

PHI_BOUNDS = (np.radians(5.0), np.radians(85.0))
_MARGIN = 1e-4  # keeps cos t_i off the range limit, where the axis speed diverges


@dataclass(frozen=True)
class PhiFit:
    """ϕ [rad], the travel angles t (n,) [rad], the final cost, IPOPT's status and iteration count."""

    phi: float
    t: FloatArray
    cost: float
    status: str
    iterations: int


def _screw_function(joint: SubtalarJoint) -> ca.Function:
    t, phi = ca.SX.sym("t"), ca.SX.sym("phi")
    omega, point, _ = screw_expressions(joint.hypothesis, t, phi, joint.sphere, joint.cylinder, joint.pitch)
    return ca.Function("screw", [t, phi], [omega / ca.norm_2(omega), point])


def _initial_t(joint: SubtalarJoint, directions: FloatArray) -> FloatArray:
    grid = np.linspace(-0.98, 0.98, 99) * joint.t_max
    omega, _, _ = joint.screw_axis(grid)
    model = omega / np.linalg.norm(omega, axis=1, keepdims=True)
    misfit = np.linalg.norm(np.cross(directions[:, None, :], model[None, :, :]), axis=2)
    return np.asarray(grid[np.argmin(misfit, axis=1)], dtype=float)


def identify_phi(
    directions: FloatArray,
    points: FloatArray | None = None,
    joint: SubtalarJoint | None = None,
    point_weight: float = 1.0,
    max_time: float = 10.0,
) -> PhiFit:
    """ϕ of ``joint`` (default: H2 with the thesis's R and r; its own ϕ is the starting guess) from measured
    axis directions (n, 3) and optionally axis points (n, 3) [m] in the calcaneus frame.

    Raises:
        InvalidInputError: fewer than 3 axes, or shapes that differ.
        NotConvergedError: IPOPT failed or ran past ``max_time`` [s].
    """
    joint = joint or SubtalarJoint("H2")
    directions = np.asarray(directions, dtype=float)
    if directions.ndim != 2 or directions.shape[1] != 3 or directions.shape[0] < 3:
        raise InvalidInputError(f"identify_phi needs at least 3 axis directions (n, 3), got {directions.shape}")
    directions = directions / np.linalg.norm(directions, axis=1, keepdims=True)
    count = directions.shape[0]
    if points is not None and np.shape(points) != directions.shape:
        raise InvalidInputError(f"axis points must have the directions' shape {directions.shape}")
    screw = _screw_function(joint).map(count)
    phi, t = ca.MX.sym("phi"), ca.MX.sym("t", 1, count)
    model_n, model_s = screw(t, ca.repmat(phi, 1, count))
    cost = ca.sumsqr(ca.cross(model_n, ca.DM(directions.T), 1))
    if points is not None:
        offset = (ca.DM(np.asarray(points, dtype=float).T) - model_s) / (joint.sphere + joint.cylinder)
        along = ca.sum1(offset * model_n)
        cost += point_weight * (ca.sumsqr(offset) - ca.sumsqr(along))
    limit = 1 - joint.sphere**2 / (2 * joint.cylinder * (joint.sphere + joint.cylinder) * ca.tan(phi) ** 2)
    problem = {"x": ca.vertcat(phi, t.T), "f": cost, "g": ca.cos(t.T) - limit}
    options = {
        "ipopt.print_level": 0,
        "ipopt.sb": "yes",
        "print_time": False,
        "ipopt.max_wall_time": max_time,
        "ipopt.tol": 1e-12,
    }
    solver = ca.nlpsol("identify_phi", "ipopt", problem, options)  # type: ignore[arg-type]
    start = np.concatenate([[joint.phi], _initial_t(joint, directions)])
    lower = np.concatenate([[PHI_BOUNDS[0]], np.full(count, -np.pi / 2)])
    upper = np.concatenate([[PHI_BOUNDS[1]], np.full(count, np.pi / 2)])
    result = solver(x0=start, lbx=lower, ubx=upper, lbg=_MARGIN, ubg=np.inf)
    stats = solver.stats()
    x = np.asarray(result["x"]).ravel()
    if not stats.get("success", False):
        raise NotConvergedError(f"identify_phi: IPOPT stopped with {stats.get('return_status')}")
    return PhiFit(float(x[0]), x[1:], float(result["f"]), str(stats["return_status"]), int(stats["iter_count"]))

"""Redundancy resolution under coupled limits: the kernel's per-joint intervals cut exactly by the coupled
limits (:mod:`swivel.solvers.coupled`), then each branch's optimum searched again over what is left.

The objective is the kernel's (``redundancy_kernel.cost_of``) with the coupled limits' margins in the limit
margin. Search: every feasible interval is priced on a grid (at least 360 points a turn, its ends, and the
preferred phi when it lies inside, so that ``closest_phi`` is exact), then a zooming grid refines the
best grid point's neighbourhood by finer grids to below 1e-9 rad.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from swivel.kinematics.model import ArmModel
from swivel.kinematics.rotations import FloatArray
from swivel.solvers.angles import wrap_to_pi
from swivel.solvers.closed_form import BRANCHES, solve_at_phi
from swivel.solvers.coupled import coupled_margins, refine_intervals

Intervals = list[list[tuple[float, float]]]
#: Grid density [points per turn], then zoom steps of a finer grid (each 32 times narrower: 2 pi / 360 ->
#: below 1e-9 rad in five).
GRID_PER_TURN = 360
ZOOM_STEPS = 5
ZOOM_POINTS = 65
ELBOW = 3


@dataclass
class Objectives:
    """The kernel's objective arrays: weights (3,), phi0 (N,), q_ref (N, 7), q_weights (7,)."""

    weights: FloatArray
    phi0: FloatArray
    q_ref: FloatArray
    q_weights: FloatArray


@dataclass
class CoupledOutcome:
    intervals: list[Intervals]
    best_phi: FloatArray
    best_q: FloatArray
    best_cost: FloatArray
    coupled_ever_within: np.ndarray
    closest_q: FloatArray
    closest_phi: FloatArray
    closest_violation: FloatArray


def box_margin(model: ArmModel, q: FloatArray, skip_elbow: bool) -> FloatArray:
    """The kernel's per-joint margin (``limit_margin``) of configurations q (..., 7), vectorised."""
    lower, upper = model.lower, model.upper
    half = 0.5 * (upper - lower)
    counted = np.isfinite(lower) & np.isfinite(upper) & (half < np.pi)
    if skip_elbow:
        counted[ELBOW] = False
    if not counted.any():
        return np.ones(np.shape(q)[:-1])
    q = np.asarray(q, dtype=float)[..., counted]
    per_joint = np.minimum(q - lower[counted], upper[counted] - q) / half[counted]
    return np.asarray(np.minimum(per_joint.min(axis=-1), 1.0))


def total_margin(model: ArmModel, q: FloatArray, skip_elbow: bool) -> FloatArray:
    """Smallest normalised margin of the per-joint and the coupled limits."""
    margin = box_margin(model, q, skip_elbow)
    if model.coupled_limits:
        margin = np.minimum(margin, coupled_margins(model, q).min(axis=-1))
    return margin


def _costs(model: ArmModel, q: FloatArray, phi: FloatArray, obj: Objectives, rows: np.ndarray) -> FloatArray:
    w_margin, w_phi, w_q = obj.weights.tolist()
    cost = np.zeros(phi.shape)
    if w_margin:
        cost -= w_margin * total_margin(model, q, skip_elbow=True)
    if w_phi:
        cost += w_phi * wrap_to_pi(phi - obj.phi0[rows]) ** 2
    if w_q:
        cost += w_q * (obj.q_weights * wrap_to_pi(q - obj.q_ref[rows]) ** 2).sum(axis=-1)
    return np.asarray(cost)


def _evaluate(
    model: ArmModel, poses: FloatArray, rows: np.ndarray, branches: np.ndarray, phi: FloatArray, obj: Objectives
) -> tuple[FloatArray, FloatArray]:
    q = solve_at_phi(model, poses[rows], phi).q[np.arange(phi.size), branches]
    return q, _costs(model, q, phi, obj, rows)


def _grid(lo: float, hi: float, phi0: float) -> list[float]:
    count = max(2, int(np.ceil((hi - lo) / (2 * np.pi) * GRID_PER_TURN)) + 1)
    points = np.linspace(lo, hi, count).tolist()
    return [*points, phi0] if lo < phi0 < hi else points


def optimise(
    model: ArmModel, poses: FloatArray, intervals: list[Intervals], obj: Objectives, rows: list[int]
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Best phi, q and cost of every branch of ``rows`` over its ``intervals`` (cost inf where empty)."""
    n = poses.shape[0]
    best_phi, best_q, best_cost = np.zeros((n, 8)), np.zeros((n, 8, 7)), np.full((n, 8), np.inf)
    samples = [
        (row, b, lo, hi, x)
        for row in rows
        for b in range(len(BRANCHES))
        for lo, hi in intervals[row][b]
        for x in _grid(lo, hi, float(wrap_to_pi(obj.phi0[row])))
    ]
    if not samples:
        return best_phi, best_q, best_cost
    s_row, s_branch = np.array([s[0] for s in samples]), np.array([s[1] for s in samples])
    s_lo, s_hi, s_x = (np.array([s[k] for s in samples]) for k in (2, 3, 4))
    q, cost = _evaluate(model, poses, s_row, s_branch, s_x, obj)
    pair = s_row * 8 + s_branch
    order = np.lexsort((cost, pair))
    first = order[np.r_[True, pair[order][1:] != pair[order][:-1]]]  # each pair's cheapest sample
    rows_k, branch_k, lo_k, hi_k = s_row[first], s_branch[first], s_lo[first], s_hi[first]
    x, f, q_best = s_x[first], cost[first], q[first]
    width = 2 * np.pi / GRID_PER_TURN
    for _ in range(ZOOM_STEPS):  # a finer grid about the best point so far, each 32 times narrower
        offsets = np.linspace(-width, width, ZOOM_POINTS)
        xs = np.clip(x[:, None] + offsets, lo_k[:, None], hi_k[:, None])
        k = xs.shape[1]
        q_z, f_z = _evaluate(model, poses, np.repeat(rows_k, k), np.repeat(branch_k, k), xs.ravel(), obj)
        f_z, q_z = f_z.reshape(-1, k), q_z.reshape(-1, k, 7)
        pick = np.argmin(f_z, axis=1)
        better = f_z[np.arange(pick.size), pick] < f
        x = np.where(better, xs[np.arange(pick.size), pick], x)
        f = np.where(better, f_z[np.arange(pick.size), pick], f)
        q_best = np.where(better[:, None], q_z[np.arange(pick.size), pick], q_best)
        width *= 2.0 / (ZOOM_POINTS - 1)
    best_phi[rows_k, branch_k] = x
    best_q[rows_k, branch_k] = q_best
    best_cost[rows_k, branch_k] = f
    return best_phi, best_q, best_cost


def _closest(model: ArmModel, pose: FloatArray) -> tuple[FloatArray, float, float]:
    """The configuration on a 1-degree phi grid with the smallest normalised violation of any limit."""
    phi = np.linspace(-np.pi, np.pi, 360, endpoint=False)
    q = solve_at_phi(model, np.repeat(pose[None], phi.size, 0), phi).q  # (P, 8, 7)
    violation = np.maximum(-total_margin(model, q, skip_elbow=False), 0.0)
    k = int(np.argmin(violation))
    p, b = divmod(k, 8)
    return q[p, b], float(phi[p]), float(violation[p, b])


def resolve_coupled(
    model: ArmModel,
    poses: FloatArray,
    obj: Objectives,
    sequence: bool,
    kernel_intervals: list[Intervals],
    feasible_rows: list[int],
    reachable_rows: list[int],
) -> CoupledOutcome:
    """Intervals, optima and diagnosis of every pose with the coupled limits (see the module docstring)."""
    n = poses.shape[0]
    intervals: list[Intervals] = [[[] for _ in BRANCHES] for _ in range(n)]
    for row in feasible_rows:
        intervals[row] = refine_intervals(model, poses[row], kernel_intervals[row])
    if sequence and n > 1:
        best_phi, best_q, best_cost = np.zeros((n, 8)), np.zeros((n, 8, 7)), np.full((n, 8), np.inf)
        previous: FloatArray | None = None
        follow = Objectives(np.array([0.0, 0.0, 1.0]), obj.phi0, obj.q_ref.copy(), obj.q_weights)
        for row in range(n):
            step = obj
            if previous is not None:  # closest_q to the previous answer (only row ``row`` of q_ref is read)
                follow.q_ref[row] = previous
                step = follow
            phi_r, q_r, cost_r = optimise(model, poses, intervals, step, [row])
            best_phi[row], best_q[row], best_cost[row] = phi_r[row], q_r[row], cost_r[row]
            if np.isfinite(cost_r[row]).any():
                previous = q_r[row, int(np.argmin(cost_r[row]))]
    else:
        best_phi, best_q, best_cost = optimise(model, poses, intervals, obj, list(range(n)))
    ever = np.zeros((n, len(model.coupled_limits)), dtype=bool)
    closest_q, closest_phi, closest_violation = np.zeros((n, 7)), np.zeros(n), np.zeros(n)
    whole = [[(-np.pi, np.pi)] for _ in BRANCHES]
    for row in reachable_rows:
        if np.isfinite(best_cost[row]).any():
            ever[row] = True  # feasible: every coupled limit holds somewhere
            continue
        for k in range(len(model.coupled_limits)):
            ever[row, k] = any(refine_intervals(model, poses[row], whole, (k,)))
        closest_q[row], closest_phi[row], closest_violation[row] = _closest(model, poses[row])
    return CoupledOutcome(intervals, best_phi, best_q, best_cost, ever, closest_q, closest_phi, closest_violation)

"""What a workspace map holds per cell, and its computation for a block of cells (no Dask here).

For a hand position p and each orientation R_k of the set, the hand pose (R_k, p) is resolved with phi free
(:func:`swivel.solvers.redundancy.resolve`, objective ``max_margin``): the exact feasible phi intervals of every
branch and the best limit margin. Per cell, over the N orientations:

* ``reachable_fraction``: the fraction of orientations with a configuration inside every joint limit.
* ``shell_fraction``: the fraction whose wrist centre lies in the reachable shell (limits ignored).
* ``phi_measure_mean`` / ``phi_measure_max`` [rad]: the total length of the feasible phi intervals summed over
  the eight branches (each branch is a distinct arm configuration), the mean over all N orientations
  (infeasible ones count 0) and the largest.
* ``margin_max``: the best limit margin (smallest distance of a phi-dependent joint to its nearer limit, over
  its half-range; 1 = centred, 0 = at a limit) over the orientations; ``margin_mean`` its mean over the
  reachable ones; NaN where no orientation is reachable.
* ``best_orientation``: the index of the orientation with ``margin_max`` (-1 where none is reachable).
"""

from __future__ import annotations

import numpy as np

from swivel.kinematics.model import ArmModel
from swivel.kinematics.rotations import FloatArray
from swivel.maps.orientations import rotations
from swivel.solvers.redundancy import Objective, resolve

#: Hand poses per resolve call (bounds a task's memory: about 3 kB a pose).
POSES_PER_BLOCK = 4096

#: Per-cell variables: (dtype, units, description). The order is the Dataset's.
VARIABLES: dict[str, tuple[str, str, str]] = {
    "reachable_fraction": ("float64", "1", "fraction of orientations reachable inside the joint limits"),
    "shell_fraction": ("float64", "1", "fraction of orientations whose wrist centre is in the reachable shell"),
    "phi_measure_mean": ("float64", "rad", "feasible swivel-angle measure (sum over branches), mean over orientations"),
    "phi_measure_max": ("float64", "rad", "feasible swivel-angle measure (sum over branches), largest"),
    "margin_max": ("float64", "1", "best joint-limit margin (fraction of half-range) over orientations"),
    "margin_mean": ("float64", "1", "best joint-limit margin, mean over the reachable orientations"),
    "best_orientation": ("int64", "1", "index of the orientation with margin_max (-1: none reachable)"),
}


def hand_poses(positions: FloatArray, quaternions: FloatArray) -> FloatArray:
    """Every (position, orientation) pair as ``transform_hand_to_world``, shape (cells * N, 4, 4), cell-major."""
    rotation = rotations(quaternions)
    cells, count = positions.shape[0], quaternions.shape[0]
    poses = np.zeros((cells, count, 4, 4))
    poses[:, :, :3, :3] = rotation[None]
    poses[:, :, :3, 3] = positions[:, None, :]
    poses[:, :, 3, 3] = 1.0
    return poses.reshape(cells * count, 4, 4)


def _pose_stats(model: ArmModel, poses: FloatArray) -> tuple[np.ndarray, np.ndarray, FloatArray, FloatArray]:
    """Per pose: within limits, in the shell, the feasible phi measure [rad], the best margin (NaN if none)."""
    resolution = resolve(model, poses, Objective("max_margin"))
    ok = resolution.best_branch >= 0
    slots = np.arange(resolution.interval_array.shape[2])
    used = slots[None, None, :] < resolution.interval_count[:, :, None]
    lengths = np.diff(resolution.interval_array, axis=-1)[..., 0]
    measure = np.where(used, lengths, 0.0).sum(axis=(1, 2))
    best = resolution.best_cost[np.arange(poses.shape[0]), np.maximum(resolution.best_branch, 0)]
    margin = np.where(ok, -best, np.nan)  # max_margin's cost is minus the margin
    return ok, resolution.reachable.copy(), measure, margin


def map_cells(model: ArmModel, positions: FloatArray, quaternions: FloatArray) -> dict[str, np.ndarray]:
    """The :data:`VARIABLES` of the cells at ``positions`` (M, 3) [m] over ``quaternions`` (N, 4) [w, x, y, z].

    Returns:
        One array (M,) per variable name.
    """
    positions = np.asarray(positions, dtype=float).reshape(-1, 3)
    count = quaternions.shape[0]
    cells_per_call = max(1, POSES_PER_BLOCK // count)
    parts = []
    for start in range(0, positions.shape[0], cells_per_call):
        block = positions[start : start + cells_per_call]
        ok, shell, measure, margin = _pose_stats(model, hand_poses(block, quaternions))
        parts.append([a.reshape(block.shape[0], count) for a in (ok, shell, measure, margin)])
    ok, shell, measure, margin = (np.concatenate([p[i] for p in parts]) for i in range(4))
    any_ok = ok.any(axis=1)
    best = np.where(any_ok, np.argmax(np.where(ok, margin, -np.inf), axis=1), -1)
    with np.errstate(invalid="ignore"):  # all-NaN rows are the unreachable cells: NaN is their answer
        margin_max = np.where(any_ok, np.nanmax(np.where(ok, margin, -np.inf), axis=1), np.nan)
        margin_mean = np.where(any_ok, np.nansum(margin, axis=1) / np.maximum(ok.sum(axis=1), 1), np.nan)
    return {
        "reachable_fraction": ok.mean(axis=1),
        "shell_fraction": shell.mean(axis=1),
        "phi_measure_mean": measure.mean(axis=1),
        "phi_measure_max": measure.max(axis=1),
        "margin_max": margin_max,
        "margin_mean": margin_mean,
        "best_orientation": best.astype(np.int64),
    }

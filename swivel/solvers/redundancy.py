"""Redundancy resolution: exact feasible swivel-angle intervals per branch and phi optimised against limits.

Data in, data out: an :class:`Objective`, poses (N, 4, 4), and a :class:`Resolution` back. The method is in
``redundancy_kernel`` and the kernels it lists (coupled limits included: ``coupled_kernel``); the objectives
are:

* ``max_margin`` (default): maximise the smallest distance of any joint to its nearer limit, each normalised
  by the joint's half-range (1 = every joint centred, 0 = one at a limit), and of every coupled limit. The
  elbow is left out: its angle is fixed by the pose, the same for every phi, and would make the optimum flat
  whenever it is the nearest.
* ``closest_phi``: the feasible phi nearest (around the circle) to a preferred ``phi``: solved exactly.
* ``closest_q``: minimise ``sum_j w_j (q_j - q_ref_j)^2`` (angle differences wrapped): continuity.
* ``natural`` (human arms): ``closest_phi`` to the swivel angle that a published criterion predicts
  (:mod:`swivel.solvers.natural`).
* ``weighted``: ``w_margin * (-margin) + w_phi * dphi^2 + w_q * sum_j w_j dq_j^2``.

Ties between branches (costs within ``TIE_TOLERANCE``, relative, of the lowest) go to the earlier branch of
``BRANCHES``, by one rule (``redundancy_kernel.best_of``) for ``best_branch`` and :meth:`Resolution.ranked_branches`;
flat optima go to the smaller phi.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Any, Literal

import numpy as np

from swivel.deadline import Deadline, check
from swivel.errors import InvalidInputError
from swivel.kinematics.chain import Chain
from swivel.kinematics.limit_check import describe, violations
from swivel.kinematics.model import MAX_ANGLE, ArmModel
from swivel.kinematics.pose import MAX_POSITION
from swivel.kinematics.rotations import FloatArray
from swivel.solvers.branch_kernel import (
    OBJECTIVE_CLOSEST_PHI,
    OBJECTIVE_CLOSEST_Q,
    OBJECTIVE_MAX_MARGIN,
    OBJECTIVE_WEIGHTED,
)
from swivel.solvers.closed_form import kernel_constants
from swivel.solvers.coupled import coupled_table, limit_names
from swivel.solvers.interval_kernel import MAX_INTERVALS
from swivel.solvers.natural import natural_phi
from swivel.solvers.redundancy_kernel import best_of, resolve_batch

ObjectiveKind = Literal["max_margin", "closest_phi", "closest_q", "natural", "weighted"]


#: Largest objective weight: costs stay finite (beyond it only the weights' ratios matter anyway).
MAX_WEIGHT = 1e6


@dataclass(frozen=True)
class Objective:
    """What "best" means when phi is free.

    Attributes:
        kind: One of ``max_margin``, ``closest_phi``, ``closest_q``, ``natural``, ``weighted``.
        phi: Preferred swivel angle [rad] (``closest_phi``, or the phi term of ``weighted``).
        q: Reference configuration [rad] (``closest_q``, or the q term of ``weighted``).
        joint_weights: Per-joint weights of the joint distance (default all 1).
        margin_weight, phi_weight, q_weight: Term weights of ``weighted``.
        natural: Use the natural-posture prediction as the phi target of ``weighted``.
        head: Virtual head target [m, world frame] of ``natural`` (default from the model, see natural.py).
    """

    kind: ObjectiveKind = "max_margin"
    phi: float | None = None
    q: tuple[float, ...] | None = None
    joint_weights: tuple[float, ...] | None = None
    margin_weight: float = 0.0
    phi_weight: float = 0.0
    q_weight: float = 0.0
    natural: bool = False
    head: tuple[float, float, float] | None = None

    def __post_init__(self) -> None:
        needs = {"closest_phi": self.phi is None, "closest_q": self.q is None}
        if needs.get(self.kind):
            raise InvalidInputError(f"objective {self.kind} needs {'phi' if self.kind == 'closest_phi' else 'q'}")
        if self.kind == "weighted":
            if min(self.margin_weight, self.phi_weight, self.q_weight) < 0:
                raise InvalidInputError("objective weights must be non-negative")
            if self.margin_weight + self.phi_weight + self.q_weight == 0:
                raise InvalidInputError("a weighted objective needs at least one positive weight")
            if self.phi_weight > 0 and self.phi is None and not self.natural:
                raise InvalidInputError("phi_weight needs phi (or natural: true)")
            if self.q_weight > 0 and self.q is None:
                raise InvalidInputError("q_weight needs q")
        for name, values in (("q", self.q), ("joint_weights", self.joint_weights)):
            if values is not None and (len(values) != 7 or not np.all(np.isfinite(values))):
                raise InvalidInputError(f"{name} must have 7 finite values, got {list(values)}")
        if self.joint_weights is not None and min(self.joint_weights) < 0:
            raise InvalidInputError("joint_weights must be non-negative")
        if self.phi is not None and not np.isfinite(self.phi):
            raise InvalidInputError("phi must be finite")
        angles = [abs(a) for a in (self.phi, *(self.q or ())) if a is not None]
        if angles and max(angles) > MAX_ANGLE:
            raise InvalidInputError(f"objective angles must be at most {MAX_ANGLE:g} rad in size")
        weights = (self.margin_weight, self.phi_weight, self.q_weight, *(self.joint_weights or ()))
        if max(weights) > MAX_WEIGHT:
            raise InvalidInputError(f"objective weights must be at most {MAX_WEIGHT:g}, got {max(weights):g}")
        if self.head is not None and not (len(self.head) == 3 and np.all(np.abs(self.head) <= MAX_POSITION)):
            raise InvalidInputError(f"head must be 3 coordinates of at most {MAX_POSITION:g} m, got {list(self.head)}")


@dataclass(frozen=True)
class Resolution:
    """Feasible swivel-angle sets and optimal solutions for N poses (branches in ``BRANCHES`` order).

    Attributes:
        interval_array, interval_count: ``interval_array[n, b, :interval_count[n, b]]`` are the sorted disjoint
            ``(lo, hi)`` [rad] within [-pi, pi] where branch b of pose n is inside every joint limit (an interval
            wrapping past pi is split in two); :meth:`intervals_of` gives them as lists.
        best_phi, best_q, best_cost: Each branch's optimum (N, 8), (N, 8, 7), (N, 8); cost inf if infeasible.
        best_branch: Index of the best branch per pose, -1 if none is feasible (N,).
        reachable, reach_excess: As in the closed-form result.
        joint_ever_within: Whether joint j is inside its limits for some phi on some branch (N, 7).
        closest_q, closest_phi, closest_violation: For infeasible poses, the evaluated configuration with the
            smallest limit violation (normalised by half-range, as the margin).
        coupled_ever_within: Whether coupled limit k holds for some phi on some branch (N, L).
    """

    interval_array: FloatArray
    interval_count: np.ndarray
    best_phi: FloatArray
    best_q: FloatArray
    best_cost: FloatArray
    best_branch: np.ndarray
    reachable: np.ndarray
    reach_excess: FloatArray
    joint_ever_within: np.ndarray
    closest_q: FloatArray
    closest_phi: FloatArray
    closest_violation: FloatArray
    coupled_ever_within: np.ndarray | None = None

    @property
    def status(self) -> list[str]:
        """Per pose: ``ok``, ``unreachable`` or ``infeasible`` (reachable, but no branch inside the limits)."""
        return [_status(r, b) for r, b in zip(self.reachable.tolist(), self.best_branch.tolist(), strict=True)]

    def status_of(self, row: int) -> str:
        """:attr:`status` of pose ``row`` alone."""
        return _status(bool(self.reachable[row]), int(self.best_branch[row]))

    def intervals_of(self, row: int) -> list[list[tuple[float, float]]]:
        """The feasible intervals of pose ``row``, one list per branch."""
        counts = self.interval_count[row].tolist()
        return [[(lo, hi) for lo, hi in self.interval_array[row, b, :n].tolist()] for b, n in enumerate(counts)]

    def ranked_branches(self, row: int) -> list[int]:
        """Feasible branches of pose ``row``, best first, by the tie rule of :attr:`best_branch` applied again to
        the branches not yet ranked (so ``ranked_branches(row)[0] == best_branch[row]``)."""
        costs = np.array(self.best_cost[row], dtype=float)
        ranked: list[int] = []
        while (branch := int(best_of(costs))) >= 0:
            ranked.append(branch)
            costs[branch] = np.inf
        return ranked


def _status(reachable: bool, best_branch: int) -> str:
    return "unreachable" if not reachable else ("ok" if best_branch >= 0 else "infeasible")


#: The kernels' objective code of each term alone (``branch_kernel``), in the order of the weights.
_TERM_CODES = (OBJECTIVE_MAX_MARGIN, OBJECTIVE_CLOSEST_PHI, OBJECTIVE_CLOSEST_Q)


def _kernel_objective(
    model: ArmModel | Chain, poses: FloatArray, objective: Objective
) -> tuple[int, FloatArray, FloatArray, FloatArray, FloatArray]:
    """The kernels' objective code, term weights (3,), phi0 (N,), q_ref (N, 7) and q_weights (7,).

    A weighted objective with one positive weight is that term alone (same optimum, its exact method)."""
    n = poses.shape[0]
    weights = {
        "max_margin": (1.0, 0.0, 0.0),
        "closest_phi": (0.0, 1.0, 0.0),
        "natural": (0.0, 1.0, 0.0),
        "closest_q": (0.0, 0.0, 1.0),
        "weighted": (objective.margin_weight, objective.phi_weight, objective.q_weight),
    }[objective.kind]
    terms = [k for k, w in enumerate(weights) if w > 0]
    code = _TERM_CODES[terms[0]] if len(terms) == 1 else OBJECTIVE_WEIGHTED
    phi0 = np.zeros(n)
    if objective.kind == "natural" or (objective.kind == "weighted" and objective.natural):
        if isinstance(model, Chain):
            raise InvalidInputError("the natural objective needs a DH arm model (its id names the arm's side)")
        phi0 = natural_phi(model, poses, objective.head)
    elif objective.phi is not None:
        phi0 = np.full(n, float(objective.phi))
    q_ref = np.zeros((n, 7)) if objective.q is None else np.tile(np.asarray(objective.q, dtype=float), (n, 1))
    q_weights = np.ones(7) if objective.joint_weights is None else np.asarray(objective.joint_weights, dtype=float)
    return code, np.array(weights, dtype=float), phi0, q_ref, q_weights


#: Poses per kernel call when a deadline is given: it is checked between chunks (a chunk takes ~25 ms).
RESOLVE_CHUNK = 256


def resolve(
    model: ArmModel | Chain,
    poses: FloatArray,
    objective: Objective | None = None,
    sequence: bool = False,
    *,
    deadline: Deadline | None = None,
) -> Resolution:
    """Feasible phi intervals and the best solution of every branch for hand poses (N, 4, 4).

    With ``sequence``, each pose after the first minimises the joint distance to the previous answer
    (``closest_q``), so that a sequence of poses gives a continuous arm motion. With a ``deadline`` the poses are
    solved in chunks of :data:`RESOLVE_CHUNK` with a check between them (a sequence carries over exactly).

    Raises:
        InvalidInputError: poses of the wrong shape or not finite.
        DeadlineExceeded: ``deadline`` expired or was cancelled.
    """
    objective = objective or Objective()
    poses = np.ascontiguousarray(poses, dtype=float)
    if poses.ndim != 3 or poses.shape[1:] != (4, 4) or not np.all(np.isfinite(poses)):
        raise InvalidInputError(f"poses must be finite with shape (N, 4, 4), got {poses.shape}")
    if deadline is None or poses.shape[0] <= RESOLVE_CHUNK:
        check(deadline)
        return _resolve(model, poses, objective, sequence, None)
    parts: list[Resolution] = []
    previous = None
    for start in range(0, poses.shape[0], RESOLVE_CHUNK):
        deadline.check()
        part = _resolve(model, poses[start : start + RESOLVE_CHUNK], objective, sequence, previous)
        parts.append(part)
        last = int(part.best_branch[-1])
        previous = part.best_q[-1, last] if last >= 0 else None
    # Each field end to end; a field that is None (no coupled limits) stays None.
    joined: dict[str, Any] = {}
    for f in fields(Resolution):
        arrays = [getattr(p, f.name) for p in parts]
        joined[f.name] = None if arrays[0] is None else np.concatenate(arrays)
    return Resolution(**joined)


def _resolve(
    model: ArmModel | Chain, poses: FloatArray, objective: Objective, sequence: bool, previous: FloatArray | None
) -> Resolution:
    """One kernel call; ``previous``: the answer before these poses in a sequence (None: none)."""
    constants = (*kernel_constants(model), coupled_table(model))
    code, weights, phi0, q_ref, q_weights = _kernel_objective(model, poses, objective)
    n = poses.shape[0]
    intervals = np.zeros((n, 8, MAX_INTERVALS, 2))
    counts = np.zeros((n, 8), dtype=np.int64)
    best_phi, best_q, best_cost = np.zeros((n, 8)), np.zeros((n, 8, 7)), np.zeros((n, 8))
    best_branch = np.full(n, -1, dtype=np.int64)
    reachable, excess = np.zeros(n, dtype=bool), np.zeros(n)
    ever_within = np.zeros((n, 7), dtype=bool)
    coupled_ever_within = np.zeros((n, constants[-1].shape[0]), dtype=bool)
    closest_q, closest_phi, closest_violation = np.zeros((n, 7)), np.zeros(n), np.zeros(n)
    resolve_batch(
        poses,
        constants,
        code,
        weights,
        phi0,
        q_ref,
        q_weights,
        sequence,
        np.zeros(7) if previous is None else np.ascontiguousarray(previous, dtype=float),
        sequence and previous is not None,
        intervals,
        counts,
        best_phi,
        best_q,
        best_cost,
        best_branch,
        reachable,
        excess,
        ever_within,
        coupled_ever_within,
        closest_q,
        closest_phi,
        closest_violation,
    )
    finite = np.isfinite(best_cost)
    return Resolution(
        interval_array=intervals,
        interval_count=counts,
        best_phi=best_phi,
        best_q=best_q,
        best_cost=np.where(finite, best_cost, np.inf),
        best_branch=best_branch,
        reachable=reachable,
        reach_excess=excess,
        joint_ever_within=ever_within,
        closest_q=closest_q,
        closest_phi=closest_phi,
        closest_violation=closest_violation,
        coupled_ever_within=coupled_ever_within if constants[-1].shape[0] else None,
    )


def blocking_message(model: ArmModel, resolution: Resolution, row: int, degrees: bool = False) -> str:
    """Why pose ``row`` is infeasible: the joints whose limits exclude every phi, and the closest alternative
    (its phi in degrees if ``degrees``, else radians)."""
    blocked = [j for j in range(model.dof) if not resolution.joint_ever_within[row, j]]
    names = [f"joint {j + 1} ({model.joint_names[j]})" for j in blocked]
    if resolution.coupled_ever_within is not None:
        rows = zip(limit_names(model), resolution.coupled_ever_within[row].tolist(), strict=True)
        names += [name for name, ever in rows if not ever]
    if len(names) == 1:
        reason = f"{names[0]} limits exclude every phi on every branch"
    elif names:
        reason = f"limits of {', '.join(names)} each exclude every phi on every branch"
    else:
        reason = "no joint alone is blocking, but together the joint limits exclude every phi on every branch"
    phi = float(resolution.closest_phi[row])
    outside = violations(model, resolution.closest_q[row], tolerance=1e-9)
    return (
        f"{reason}; the closest configuration violates its limits by {resolution.closest_violation[row]:.3g} "
        f"of a half-range at phi = {np.degrees(phi) if degrees else phi:.6g} {'deg' if degrees else 'rad'}"
        + (f": {describe(outside, degrees)}" if outside else "")
    )

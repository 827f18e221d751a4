"""Results of the numeric IK solvers (IPOPT and mink): plain data out."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from swivel.errors import DeadlineError, NotConvergedError
from swivel.kinematics.angles import shift_all_into_limits
from swivel.kinematics.rotations import FloatArray
from swivel.solvers.numeric.chain import Chain

StartKind = Literal["q0", "closed_form", "library", "centre", "random"]
NumericMethod = Literal["ipopt", "mink"]


AxisFrame = Literal["target", "world"]


@dataclass(frozen=True)
class AxisErrors:
    """Per-axis pose errors of a solution (see ``swivel.solvers.numeric.chain.axis_errors``).

    Attributes:
        position: Components of p_FK - p_target [m] in ``frame``, shape (3,).
        orientation: Rotation vector [rad] of R_target^T R_FK (``target``) or R_FK R_target^T (``world``), (3,).
        frame: ``target`` (the target's hand frame) or ``world``.
        violation: Sum over the six components of how far each lies outside its box (0 inside) [m + rad].
    """

    position: FloatArray
    orientation: FloatArray
    frame: AxisFrame
    violation: float


@dataclass(frozen=True)
class NumericSolution:
    """One configuration a solver reached, with residuals from the plain numpy FK.

    Attributes:
        q: Joint values [rad], shape (n,).
        within_limits: Every joint inside its position limits.
        position_error: |p_FK(q) - p_target| [m].
        orientation_error: Angle of R_FK(q)^T R_target [rad].
        phi: Swivel angle [rad] of q for DH models (None for URDF chains or a straight arm).
        status: The solver's status (IPOPT's ``return_status``; mink: ``converged``, ``max_iterations`` ...).
        iterations: Solver iterations spent on this solution.
        start: Which start it came from (``q0``, ``closed_form``, ``library``, ``centre``, ``random``).
        success: Within limits and within the requested tolerances (and phi target, if any); with per-axis
            tolerances, within the boxes instead of the full-pose tolerance.
        axis_errors: The per-axis errors when per-axis tolerances were requested (ipopt), else None.
    """

    q: FloatArray
    within_limits: bool
    position_error: float
    orientation_error: float
    phi: float | None
    status: str
    iterations: int
    start: StartKind
    success: bool
    axis_errors: AxisErrors | None = None


@dataclass(frozen=True)
class NumericIKResult:
    """The outcome of one numeric IK solve.

    Attributes:
        method: ``ipopt`` or ``mink``.
        solutions: Solutions meeting the tolerance, best first (empty if none did).
        best: The smallest residual reached over all starts, successful or not (None if no start ran).
        starts_tried: Starts that ran.
        deadline_exceeded: The deadline ended the search before any start succeeded.
        elapsed: Wall time of the solve [s].
    """

    method: NumericMethod
    solutions: tuple[NumericSolution, ...]
    best: NumericSolution | None
    starts_tried: int
    deadline_exceeded: bool
    elapsed: float

    @property
    def converged(self) -> bool:
        return bool(self.solutions)


def wrap_into_limits(chain: Chain, q: FloatArray) -> FloatArray:
    """``q`` [rad] with each joint shifted by a multiple of 2 pi into its limits where one such shift exists."""
    return shift_all_into_limits(q, chain.lower, chain.upper)


def best_of(result: NumericIKResult) -> dict[str, object] | None:
    """The best residual reached, as plain data (for error reports)."""
    best = result.best
    if best is None:
        return None
    return {
        "q": best.q.tolist(),
        "position_error": best.position_error,
        "orientation_error": best.orientation_error,
        "within_limits": best.within_limits,
        "phi": best.phi,
        "status": best.status,
        "axis_errors": None if best.axis_errors is None else axis_errors_data(best.axis_errors),
    }


def axis_errors_data(errors: AxisErrors) -> dict[str, object]:
    """Per-axis errors as plain data (position [m], orientation [rad], frame)."""
    return {"position": errors.position.tolist(), "orientation": errors.orientation.tolist(), "frame": errors.frame}


def check_converged(result: NumericIKResult) -> None:
    """Raise DeadlineError or NotConvergedError (with the best residual) if no solution met the tolerance."""
    if result.converged:
        return
    best = result.best
    reached = (
        "no start could run"
        if best is None
        else f"the best residual reached is {best.position_error:.3g} m and {best.orientation_error:.3g} rad"
        + ("" if best.within_limits else " (outside the joint limits)")
        + (
            ""
            if best is None or best.axis_errors is None
            else f"; per axis ({best.axis_errors.frame} frame) {np.round(best.axis_errors.position, 6).tolist()} m "
            f"and {np.round(best.axis_errors.orientation, 6).tolist()} rad, "
            f"{best.axis_errors.violation:.3g} outside the boxes"
        )
    )
    if result.deadline_exceeded:
        raise DeadlineError(
            f"{result.method} used up max_time after {result.starts_tried} start(s) ({result.elapsed:.3g} s); "
            f"{reached}",
            best=best_of(result),
        )
    raise NotConvergedError(
        f"{result.method} found no solution within the tolerance and the joint limits in {result.starts_tried} "
        f"start(s); {reached}",
        best=best_of(result),
    )

"""One entry point for numeric IK: pick the method, map the shared options onto its input, solve."""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np

from swivel.deadline import Deadline
from swivel.errors import InvalidInputError
from swivel.kinematics.rotations import FloatArray
from swivel.solvers.numeric.chain import Chain
from swivel.solvers.numeric.ipopt import AxisTolerance, IpoptIKInput, solve_ipopt
from swivel.solvers.numeric.mink_ik import MinkIKInput, solve_mink
from swivel.solvers.numeric.result import NumericIKResult, NumericMethod


@dataclass(frozen=True)
class NumericIKInput:
    """Options shared by the API and the CLI (see :class:`IpoptIKInput` and :class:`MinkIKInput`).

    Attributes:
        method: ``ipopt`` (multi-start optimisation) or ``mink`` (iterated differential IK from q0).
        q0: Initial guess [rad] (mink: the start and the posture target).
        position_weight [1/m^2], orientation_weight: Pose-error weights (orientation 0: position only).
        reference_weight: ipopt: weight of |q - q0|^2 [1/rad^2]. margin_weight: ipopt: limit-margin weight.
        posture_weight: mink: posture-task cost.
        phi [rad], phi_interval [rad]: ipopt on SRS models: swivel-angle target or window.
        position_tolerance [m], orientation_tolerance [rad]: Success thresholds.
        max_time: Deadline [s].
        starts, seed, all_solutions: ipopt multi-start.
        axis_tolerance: ipopt: per-axis boxes [m, rad] as constraints instead of the full-pose tolerance.
    """

    method: NumericMethod = "ipopt"
    q0: FloatArray | None = None
    position_weight: float = 1.0
    orientation_weight: float = 1.0
    reference_weight: float = 0.0
    margin_weight: float = 0.0
    posture_weight: float = 1e-3
    phi: float | None = None
    phi_interval: tuple[float, float] | None = None
    position_tolerance: float = 1e-6
    orientation_tolerance: float = 1e-6
    max_time: float = 1.0
    starts: int = 32
    seed: int = 0
    all_solutions: bool = False
    axis_tolerance: AxisTolerance | None = None


_SPEC_FIELDS = {f.name for f in fields(NumericIKInput)}


def solve_numeric(
    chain: Chain, transform_hand_to_world: FloatArray, spec: NumericIKInput, *, deadline: Deadline | None = None
) -> NumericIKResult:
    """Numeric IK of one target pose (4, 4) [m] by ``spec.method``, stopping when ``deadline`` expires.

    Raises:
        InvalidInputError: malformed options, or options the method does not have (phi or axis_tolerance with
            mink).
        NotSRSError: a phi target on a chain that is not SRS.
        DeadlineExceeded: ``deadline`` expired or was cancelled.
    """
    q0 = None if spec.q0 is None else np.asarray(spec.q0, dtype=float)
    if spec.method == "ipopt":
        # Every IpoptIKInput option of the same name comes from the shared spec (q0 as an array).
        shared = {f.name: getattr(spec, f.name) for f in fields(IpoptIKInput) if f.name in _SPEC_FIELDS}
        return solve_ipopt(chain, transform_hand_to_world, IpoptIKInput(**{**shared, "q0": q0}), deadline=deadline)
    if spec.method == "mink":
        if spec.phi is not None or spec.phi_interval is not None:
            raise InvalidInputError("phi and phi_interval apply to method ipopt only (mink has no swivel task)")
        if spec.all_solutions:
            raise InvalidInputError("all applies to method ipopt only (mink follows one path from q0)")
        if spec.axis_tolerance is not None:
            raise InvalidInputError(
                "axis_tolerance applies to method ipopt only (mink's frame task has no per-axis constraints)"
            )
        return solve_mink(
            chain,
            transform_hand_to_world,
            MinkIKInput(
                q0=q0,
                position_cost=spec.position_weight,
                orientation_cost=spec.orientation_weight,
                posture_cost=spec.posture_weight,
                position_tolerance=spec.position_tolerance,
                orientation_tolerance=spec.orientation_tolerance,
                max_time=spec.max_time,
            ),
            deadline=deadline,
        )
    raise InvalidInputError(f"unknown method {spec.method!r}; numeric methods are ipopt and mink")

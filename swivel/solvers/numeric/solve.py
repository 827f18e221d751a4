"""One entry point for numeric IK: pick the method, map the shared options onto its input, solve."""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np

from swivel.deadline import Deadline
from swivel.errors import InvalidInputError
from swivel.kinematics.rotations import FloatArray
from swivel.solvers.numeric.chain import Chain
from swivel.solvers.numeric.ipopt import IpoptIKInput, solve_ipopt
from swivel.solvers.numeric.mink_ik import MinkIKInput, solve_mink
from swivel.solvers.numeric.options import PoseOptions
from swivel.solvers.numeric.result import NumericIKResult, NumericMethod


@dataclass(frozen=True)
class NumericIKInput(IpoptIKInput):
    """Options shared by the API and the CLI: every :class:`IpoptIKInput` option (declared there and in
    ``swivel.solvers.numeric.options.PoseOptions``, once), the method and mink's posture weight.

    Attributes:
        method: ``ipopt`` (multi-start optimisation) or ``mink`` (iterated differential IK from q0).
        posture_weight: mink: posture-task cost.
    """

    method: NumericMethod = "ipopt"
    posture_weight: float = 1e-3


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
        shared = {f.name: getattr(spec, f.name) for f in fields(IpoptIKInput)}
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
                **{**{f.name: getattr(spec, f.name) for f in fields(PoseOptions)}, "q0": q0},
                posture_weight=spec.posture_weight,
            ),
            deadline=deadline,
        )
    raise InvalidInputError(f"unknown method {spec.method!r}; numeric methods are ipopt and mink")

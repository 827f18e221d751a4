"""What an IPOPT IK request asks for: the options (:class:`IpoptIKInput`) and per-axis tolerances
(:class:`AxisTolerance`), validated against a chain; the method is in ``swivel.solvers.numeric.ipopt``."""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Literal

import numpy as np

from swivel.errors import InvalidInputError, NotSRSError
from swivel.kinematics.rotations import FloatArray
from swivel.solvers.numeric.chain import Chain, validated_q
from swivel.solvers.numeric.options import PoseOptions, check_non_negative, check_positive
from swivel.solvers.numeric.result import AxisFrame

#: Which NLP a request needs: the full pose or per-axis boxes, each with or without a swivel-angle constraint.
Mode = Literal["free", "phi", "axis", "axis_phi"]


@dataclass(frozen=True)
class AxisTolerance:
    """Per-axis tolerances: boxes on the pose error's components, honoured as IPOPT inequality constraints.

    Attributes:
        position: Bounds (tx, ty, tz) [m] on |e_i|, e = p_FK - p_target expressed in ``frame``; None: each the
            scalar ``position_tolerance``. ``math.inf`` (or any large value) leaves an axis free.
        orientation: Bounds (rx, ry, rz) [rad] on |w_i|, w the rotation vector of R_target^T R_FK (``target``)
            or R_FK R_target^T (``world``); None: each the scalar ``orientation_tolerance``. ``math.inf`` (or
            anything >= pi) leaves an axis free, e.g. ``(1e-6, 1e-6, inf)``: any rotation about the tool z axis.
        frame: ``target`` (the target's hand frame) or ``world``.
    """

    position: tuple[float, float, float] | None = None
    orientation: tuple[float, float, float] | None = None
    frame: AxisFrame = "target"

    def resolved(self, position_tolerance: float, orientation_tolerance: float) -> AxisTolerance:
        """These tolerances with defaults filled in and checked (InvalidInputError)."""
        if self.frame not in ("target", "world"):
            raise InvalidInputError(f"axis_tolerance frame must be 'target' or 'world', got {self.frame!r}")
        bounds = []
        for name, given, default in (
            ("position", self.position, position_tolerance),
            ("orientation", self.orientation, orientation_tolerance),
        ):
            values = (default,) * 3 if given is None else tuple(float(v) for v in given)
            if len(values) != 3 or not all(v > 0 for v in values):  # NaN fails v > 0 too
                raise InvalidInputError(f"axis_tolerance {name} must be 3 values > 0 (inf: free), got {given}")
            bounds.append((values[0], values[1], values[2]))
        return replace(self, position=bounds[0], orientation=bounds[1])

    def boxes(self) -> FloatArray:
        """The six bounds (position [m], orientation [rad]), shape (6,) (after :meth:`resolved`)."""
        assert self.position is not None and self.orientation is not None
        return np.array([*self.position, *self.orientation])


@dataclass(frozen=True)
class IpoptIKInput(PoseOptions):
    """What to solve for (all optional but the target, which is passed separately).

    Attributes:
        q0, position_weight, orientation_weight, position_tolerance, orientation_tolerance, max_time: As in
            :class:`~swivel.solvers.numeric.options.PoseOptions` (max_time: all starts).
        reference_q: q_ref [rad] of the reference term.
        reference_weight: w_ref [1/rad^2] (0: off).
        margin_weight: w_margin (0: off): pulls joints toward the middle of their limits.
        phi: Swivel-angle target [rad] (SRS models only), honoured as an equality constraint.
        phi_interval: ``(lo, hi)`` [rad], lo <= hi, hi - lo <= 2 pi: phi must lie in it (SRS models only).
        starts: Largest number of starts (q0 and closed-form starts included).
        seed: Seed of the random starts (deterministic for a given seed).
        all_solutions: Run every start and return every distinct solution instead of the first.
        closed_form_start: Seed SRS models with the closed-form solutions.
        presolve: Try damped Newton steps (``swivel.solvers.numeric.newton``) from each start before IPOPT
            (pose targets without phi, preferences or per-axis tolerances only); IPOPT then runs only if they
            fall short.
        axis_tolerance: Per-axis boxes as constraints (see :class:`AxisTolerance`); the pose weights and the
            full-pose tolerance then do not apply (the scalar tolerances are the boxes' defaults).
    """

    reference_q: FloatArray | None = None
    reference_weight: float = 0.0
    margin_weight: float = 0.0
    phi: float | None = None
    phi_interval: tuple[float, float] | None = None
    starts: int = 32
    seed: int = 0
    all_solutions: bool = False
    closed_form_start: bool = True
    presolve: bool = True
    axis_tolerance: AxisTolerance | None = None

    def validated(self, chain: Chain) -> IpoptIKInput:
        """This input checked against ``chain`` (InvalidInputError / NotSRSError with a precise message)."""
        check_non_negative(self, ("position_weight", "orientation_weight", "reference_weight", "margin_weight"))
        if self.position_weight + self.orientation_weight == 0:
            raise InvalidInputError("position_weight and orientation_weight cannot both be 0")
        check_positive(self, ("position_tolerance", "orientation_tolerance", "max_time"))
        if self.starts < 1:
            raise InvalidInputError(f"starts must be >= 1, got {self.starts}")
        q0 = None if self.q0 is None else validated_q(chain, self.q0, "q0")
        reference = None if self.reference_q is None else validated_q(chain, self.reference_q, "reference_q")
        if self.reference_weight > 0 and reference is None and q0 is None:
            raise InvalidInputError("reference_weight needs reference_q (or q0)")
        if (self.phi is not None or self.phi_interval is not None) and chain.srs is None:
            raise NotSRSError(f"chain {chain.name!r} is not SRS: a swivel-angle target does not apply")
        if self.phi is not None and self.phi_interval is not None:
            raise InvalidInputError("give phi or phi_interval, not both")
        if self.phi is not None and not np.isfinite(self.phi):
            raise InvalidInputError("phi must be finite")
        if self.phi_interval is not None:
            lo, hi = self.phi_interval
            if not (np.isfinite(lo) and np.isfinite(hi) and lo <= hi <= lo + 2 * np.pi):
                raise InvalidInputError(f"phi_interval must be finite with lo <= hi <= lo + 2 pi, got {[lo, hi]}")
        axis = None
        if self.axis_tolerance is not None:
            axis = self.axis_tolerance.resolved(self.position_tolerance, self.orientation_tolerance)
        return replace(self, q0=q0, reference_q=reference if reference is not None else q0, axis_tolerance=axis)

    def mode(self) -> Mode:
        """Which NLP this input needs."""
        phi = self.phi is not None or self.phi_interval is not None
        if self.axis_tolerance is not None:
            return "axis_phi" if phi else "axis"
        return "phi" if phi else "free"

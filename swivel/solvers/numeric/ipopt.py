"""Optimisation-based IK with IPOPT (through CasADi) for any revolute chain.

Problem, for a target ``transform_hand_to_world`` T* = (R*, p*)::

    min_q  w_p |p(q) - p*|^2 + w_o ||R(q) - R*||_F^2 / 2          (pose residual; w_o = 0: position only)
         + w_ref |q - q_ref|^2 + w_margin sum_j ((q_j - c_j) / h_j)^2   (optional preferences)
    s.t.   lower <= q <= upper
           phi(q) = phi*  or  |phi(q) - phi_c| <= h_phi               (SRS models, swivel angle as in
                                                                       swivel.kinematics.swivel_angle)

Per-axis tolerances (:class:`AxisTolerance`) replace the pose residual by inequality constraints::

    min_q  w_ref |q - q_ref|^2 + w_margin sum_j ((q_j - c_j) / h_j)^2 + w_reg |q - q_start|^2
    s.t.   |e_i(q)| <= t_i,  |w_i(q)| <= r_i   (i = x, y, z; infinite bounds leave an axis free)
           lower <= q <= upper,  phi as above

with e the position error and w the orientation error's rotation vector, both in the target's hand frame
(e = R*^T (p - p*), w = log(R*^T R)) or in the world (R* e and R* w: p - p* and log(R R*^T)); w_reg
(:data:`REGULARISER`) keeps the problem well posed where the boxes leave freedom, pulling toward each start. The
NLP's rotation vector is ``swivel.solvers.numeric.casadi_chain.symbolic_rotation_vector`` (smooth at the
identity, its accuracy near pi stated there); success is judged with the exact one, against the boxes and the
limits, not the full-pose tolerance. The Newton presolve is skipped in this mode (it solves the full pose).

``||R - R*||_F^2 / 2 = 2 (1 - cos theta)`` is smooth and behaves like theta^2. A reachable target has a
zero-residual optimum, where IPOPT's Newton steps converge quadratically; the preference terms would bias
that optimum, so a start that ends outside the tolerance with preferences on is polished once with them off
(the preferences then choose *which* exact solution, not how exact it is).

Starts, in order: ``q0``; for SRS models the closed-form solutions (at ``phi`` when given, else the
redundancy resolution's optimum per branch); the configuration of a library (4,096 Halton points in the
limits, per chain) whose hand pose is nearest the target; the limits' centre; the next five nearest library
configurations; then seeded uniform random configurations.

Two passes. First, cheap: the first :data:`NEWTON_SWEEP` starts are checked as they are, then all get up to 20
damped Newton steps at once (``presolve``; pose targets without phi or preferences). IPOPT's fixed cost per
call (about 0.6 ms) is several batched Newton steps' worth, and from near starts those steps usually suffice.
Then IPOPT from every start the first pass left short (from the better of the start and its Newton end point):
limits in the way, singular or far starts; then from the later starts. The first start that meets the
tolerance ends the search unless ``all_solutions``. The deadline is passed to IPOPT's own ``max_wall_time``
(and ``max_cpu_time``) for every start, with what is left of it. The clock starts after the one-time
preparation of the chain (:func:`prepare`), which the service does at start-up for the built-in models.
"""

from __future__ import annotations

import itertools
import math
import threading
import time
from collections.abc import Iterator
from dataclasses import dataclass, replace
from functools import lru_cache
from typing import Any, Literal

import casadi as ca
import numpy as np

from swivel.deadline import Deadline, check
from swivel.errors import InvalidInputError, NotSRSError
from swivel.kinematics.fk import forward_kinematics
from swivel.kinematics.rotations import FloatArray
from swivel.solvers.numeric.casadi_chain import casadi_chain, symbolic_rotation_vector
from swivel.solvers.numeric.chain import Chain, axis_errors, chain_forward, pose_errors, validated_q
from swivel.solvers.numeric.newton import damped_newton_batch
from swivel.solvers.numeric.result import (
    AxisErrors,
    AxisFrame,
    NumericIKResult,
    NumericSolution,
    StartKind,
    wrap_into_limits,
)
from swivel.solvers.numeric.seeds import nearest_seeds

#: Per-start wall-time limits [s] the solvers are built for: a start gets the largest one that fits in what is
#: left of the deadline (IPOPT's time limit is fixed when a CasADi solver is created).
TIME_LADDER = (0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 30.0)
#: IPOPT iterations per start: a converging start needs 5-20 (measured); past that a redundant arm tends to
#: wander along its null space with the residual already at round-off, so the next start is the better bet.
#: With the phi constraint convergence is slower (measured: up to ~100 iterations from random starts).
#: Per-axis boxes (constraints instead of a zero-residual least squares) converge more slowly too.
MAX_ITERATIONS = {"free": 30, "phi": 150, "axis": 100, "axis_phi": 150}
#: Two solutions closer than this (max |dq| [rad]) are the same one (``all_solutions``).
DISTINCT_TOLERANCE = 1e-3
#: Regularisation of |n| for the phi constraint (straight arm, where phi is undefined).
_PHI_EPS = 1e-12

#: How many of the seed library's nearest configurations are tried (``swivel.solvers.numeric.seeds``).
LIBRARY_STARTS = 6

#: Starts that get damped Newton steps before any IPOPT call (measured: the first 6 library seeds' Newton steps
#: reach 1e-6 for 98% of random reachable poses on the iiwa and the Panda).
NEWTON_SWEEP = 8

#: Weight w_reg [1/rad^2] of |q - q_start|^2 in the per-axis mode (the only cost term without preferences).
REGULARISER = 1e-6
#: The NLP's boxes are this fraction narrower than the requested ones, so that IPOPT's constraint round-off
#: (at most ``constr_viol_tol``) cannot push a solution outside a requested box.
BOX_MARGIN = 1e-3
#: Absolute slack [m or rad] of the success check on each box (FK round-off between CasADi and numpy).
BOX_SLACK = 1e-12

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
class IpoptIKInput:
    """What to solve for (all optional but the target, which is passed separately).

    Attributes:
        q0: Initial guess [rad], tried first.
        position_weight: w_p [1/m^2].
        orientation_weight: w_o; 0 means position only (orientation is then neither optimised nor checked).
        reference_q: q_ref [rad] of the reference term.
        reference_weight: w_ref [1/rad^2] (0: off).
        margin_weight: w_margin (0: off): pulls joints toward the middle of their limits.
        phi: Swivel-angle target [rad] (SRS models only), honoured as an equality constraint.
        phi_interval: ``(lo, hi)`` [rad], lo <= hi, hi - lo <= 2 pi: phi must lie in it (SRS models only).
        position_tolerance: Success threshold on |p - p*| [m].
        orientation_tolerance: Success threshold on the rotation angle [rad] (and on the phi error [rad]).
        max_time: Deadline for the whole solve [s] (all starts).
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

    q0: FloatArray | None = None
    position_weight: float = 1.0
    orientation_weight: float = 1.0
    reference_q: FloatArray | None = None
    reference_weight: float = 0.0
    margin_weight: float = 0.0
    phi: float | None = None
    phi_interval: tuple[float, float] | None = None
    position_tolerance: float = 1e-6
    orientation_tolerance: float = 1e-6
    max_time: float = 1.0
    starts: int = 32
    seed: int = 0
    all_solutions: bool = False
    closed_form_start: bool = True
    presolve: bool = True
    axis_tolerance: AxisTolerance | None = None

    def validated(self, chain: Chain) -> IpoptIKInput:
        """This input checked against ``chain`` (InvalidInputError / NotSRSError with a precise message)."""
        scalars = {
            "position_weight": self.position_weight,
            "orientation_weight": self.orientation_weight,
            "reference_weight": self.reference_weight,
            "margin_weight": self.margin_weight,
        }
        for name, value in scalars.items():
            if not (np.isfinite(value) and value >= 0):
                raise InvalidInputError(f"{name} must be finite and >= 0, got {value}")
        if self.position_weight + self.orientation_weight == 0:
            raise InvalidInputError("position_weight and orientation_weight cannot both be 0")
        for name, value in (
            ("position_tolerance", self.position_tolerance),
            ("orientation_tolerance", self.orientation_tolerance),
            ("max_time", self.max_time),
        ):
            if not (np.isfinite(value) and value > 0):
                raise InvalidInputError(f"{name} must be finite and > 0, got {value}")
        if self.starts < 1:
            raise InvalidInputError(f"starts must be >= 1, got {self.starts}")
        q0 = None if self.q0 is None else validated_q(chain, self.q0, "q0")
        reference = None if self.reference_q is None else validated_q(chain, self.reference_q, "reference_q")
        if self.reference_weight > 0 and reference is None and q0 is None:
            raise InvalidInputError("reference_weight needs reference_q (or q0)")
        if (self.phi is not None or self.phi_interval is not None) and not chain.srs:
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


@dataclass(frozen=True, eq=False)
class _Problem:
    """The NLP of one chain and phi mode: CasADi expressions, parameter layout, the limits' centre and width."""

    nlp: dict[str, ca.SX]
    centre: FloatArray
    half: FloatArray


def _parameter_size(dof: int) -> int:
    # p* (3), R* (9, column-major), w_p, w_o, q_ref (n), w_ref, w_margin, cos phi_c, sin phi_c,
    # q_start (n), w_reg, M (9, column-major: the per-axis errors' frame, I for target and R* for world)
    return 3 + 9 + 2 + dof + 2 + 2 + dof + 1 + 9


@lru_cache(maxsize=128)
def _problem(chain: Chain, mode: Mode) -> _Problem:
    """Build the NLP expressions once per (chain, mode); g is the phi pair (phi modes), then the six per-axis
    errors (axis modes)."""
    functions = casadi_chain(chain)
    n = chain.dof
    q = ca.SX.sym("q", n)
    p = ca.SX.sym("p", _parameter_size(n))
    position_target, rotation_target = p[0:3], ca.reshape(p[3:12], 3, 3)
    w_p, w_o = p[12], p[13]
    q_ref = p[14 : 14 + n]
    w_ref, w_margin = p[14 + n], p[15 + n]
    cos_c, sin_c = p[16 + n], p[17 + n]
    q_start, w_reg = p[18 + n : 18 + 2 * n], p[18 + 2 * n]
    frame = ca.reshape(p[19 + 2 * n : 28 + 2 * n], 3, 3)
    hand = functions.fk(q)
    position_error = hand[:3, 3] - position_target
    rotation_error = hand[:3, :3] - rotation_target
    finite = np.isfinite(chain.lower) & np.isfinite(chain.upper)
    centre = chain.centre()
    half = np.where(finite, np.maximum(0.5 * (np.where(finite, chain.upper - chain.lower, 0.0)), 1e-9), np.inf)
    margin = ca.sumsqr((q - ca.DM(centre)) / ca.DM(np.where(finite, half, 1.0)) * ca.DM(finite.astype(float)))
    cost = (
        w_p * ca.sumsqr(position_error)
        + 0.5 * w_o * ca.sumsqr(rotation_error)
        + w_ref * ca.sumsqr(q - q_ref)
        + w_margin * margin
        + w_reg * ca.sumsqr(q - q_start)
    )
    nlp: dict[str, ca.SX] = {"x": q, "p": p, "f": cost}
    constraints = []
    if mode in ("phi", "axis_phi"):
        assert chain.arm is not None and functions.arm_points is not None
        shoulder, elbow, wrist = functions.arm_points(q)
        m = wrist - shoulder
        m = m / ca.norm_2(m)
        up = ca.DM(chain.arm.up)
        k = up - ca.dot(m, up) * m
        se = elbow - shoulder
        perpendicular = se - ca.dot(se, m) * m
        # phi = atan2((k x p).m, k.p); rotate by -phi_c so that the constraint is on the deviation from phi_c.
        x = ca.dot(k, perpendicular)
        y = ca.dot(ca.cross(k, perpendicular), m)
        x_c, y_c = cos_c * x + sin_c * y, cos_c * y - sin_c * x
        norm = ca.sqrt(x_c**2 + y_c**2 + _PHI_EPS)
        # sin and cos of (phi - phi_c). No fallback reference here (SW parallel to up): such solutions are
        # checked afterwards with the exact convention and fail the phi test if they disagree.
        constraints += [y_c / norm, x_c / norm]
    if mode in ("axis", "axis_phi"):
        # Target-frame errors; the world frame's are R* times them (log(R R*^T) = R* log(R*^T R) R*^T's vee).
        rotation_target_t = rotation_target.T
        constraints += [
            frame @ (rotation_target_t @ position_error),
            frame @ symbolic_rotation_vector(rotation_target_t @ hand[:3, :3]),
        ]
    if constraints:
        nlp["g"] = ca.vertcat(*constraints)
    return _Problem(nlp=nlp, centre=centre, half=half)


def _ipopt_options(time_limit: float, mode: Mode = "free") -> dict[str, Any]:
    axis = {  # boxes: IPOPT's default constr_viol_tol (1e-4) would be wider than the boxes
        "ipopt.constr_viol_tol": 1e-12,
        "ipopt.acceptable_constr_viol_tol": 1e-10,
    }
    return {
        **(axis if mode in ("axis", "axis_phi") else {}),
        "print_time": False,
        "ipopt.print_level": 0,
        "ipopt.sb": "yes",  # no banner
        "ipopt.max_iter": MAX_ITERATIONS[mode],
        # Residuals are checked by us afterwards (a start that stopped short just fails); these stop IPOPT once
        # the gradient of the zero-residual least squares is at round-off level (measured: 17 iterations median
        # from the limits' centre on the iiwa, 40 of 40 random poses within 1e-6).
        "ipopt.tol": 1e-10,
        "ipopt.acceptable_tol": 1e-8,
        "ipopt.acceptable_iter": 1,
        "ipopt.nlp_scaling_method": "none",
        "ipopt.mu_init": 1e-3,
        "ipopt.max_wall_time": time_limit,
        "ipopt.max_cpu_time": time_limit,
        "ipopt.bound_relax_factor": 0.0,  # solutions strictly inside the limits
        "ipopt.bound_push": 1e-8,  # keep warm starts (closed-form solutions) where they are
        "ipopt.bound_frac": 1e-8,
        "ipopt.mu_strategy": "adaptive",
        "ipopt.hessian_approximation": "exact",
    }


@lru_cache(maxsize=256)
def _solver(chain: Chain, mode: Mode, time_limit: float) -> tuple[ca.Function, threading.Lock]:
    """The IPOPT solver of (chain, mode) with a per-start time limit [s] (built on first use, then cached), and
    a lock: ``stats()`` reports the last call, so a call and its stats must not interleave with another
    thread's (the service solves in a thread pool)."""
    return ca.nlpsol(
        f"ik_{mode}", "ipopt", _problem(chain, mode).nlp, _ipopt_options(time_limit, mode)
    ), threading.Lock()


@lru_cache(maxsize=256)
def prepare(chain: Chain) -> None:
    """One-time work per chain, done before a solve's clock starts: the NLPs, and for DH models the arm points
    and the compiled closed-form kernels (loaded from numba's disk cache on first use, up to a second)."""
    _problem(chain, "free")
    _problem(chain, "axis")
    seeds = np.tile(chain.centre(), (2, 1))  # compiles (or loads) the Newton kernel
    damped_newton_batch(chain, chain_forward(chain, seeds[0]), seeds, 1.0, 1.0, 1e-6, 1e-6)
    if chain.arm is not None:
        forward_kinematics(chain.arm, chain.centre())
        if chain.srs:
            _problem(chain, "phi")
            _problem(chain, "axis_phi")
            from swivel.solvers.closed_form import solve_at_phi
            from swivel.solvers.redundancy import resolve

            pose = forward_kinematics(chain.arm, chain.centre()).pose
            solve_at_phi(chain.arm, pose, np.zeros(1))
            resolve(chain.arm, pose)


def warm_up(chain: Chain) -> None:
    """:func:`prepare`, and build the solvers a default request uses (so that a first request does not pay)."""
    prepare(chain)
    for limit in TIME_LADDER[:9]:
        _solver(chain, "free", limit)


def _closed_form_starts(chain: Chain, target: FloatArray, spec: IpoptIKInput) -> list[FloatArray]:
    """Closed-form solutions (SRS models): at phi (or the interval's centre), else the resolved optimum per branch."""
    from swivel.solvers.closed_form import solve_at_phi
    from swivel.solvers.redundancy import resolve

    arm = chain.arm
    assert arm is not None
    phi = spec.phi
    if phi is None and spec.phi_interval is not None:
        phi = 0.5 * (spec.phi_interval[0] + spec.phi_interval[1])
    if phi is not None:
        result = solve_at_phi(arm, target[None], np.array([phi]))
        order = np.argsort(~result.within_limits[0], kind="stable")  # branches inside the limits first
        return [result.q[0, b] for b in order]
    resolution = resolve(arm, target[None])
    ranked = resolution.ranked_branches(0)
    if ranked:
        return [resolution.best_q[0, b] for b in ranked]
    return [resolution.closest_q[0]] if resolution.reachable[0] else []


def _starts(chain: Chain, target: FloatArray, spec: IpoptIKInput) -> Iterator[tuple[StartKind, FloatArray]]:
    """The starts in order (module docstring), at most ``spec.starts``; lazy, so that a search that ends early
    never computes the later ones."""

    def all_starts() -> Iterator[tuple[StartKind, FloatArray]]:
        if spec.q0 is not None:
            yield "q0", spec.q0
        if chain.srs and spec.closed_form_start:
            closed_q = _closed_form_starts(chain, target, spec)
            closed = list(wrap_into_limits(chain, np.array(closed_q))) if closed_q else []
            q0 = spec.q0
            if q0 is not None:  # nearest to the caller's guess first
                closed.sort(key=lambda q: float(np.abs(q - q0).max()))
            for q in closed:
                yield "closed_form", q
        free_rotation = spec.axis_tolerance is not None and bool(np.any(spec.axis_tolerance.boxes()[3:] >= np.pi))
        library = nearest_seeds(chain, target, LIBRARY_STARTS, spec.orientation_weight == 0 or free_rotation)
        yield "library", library[0]
        yield "centre", chain.centre()
        for q in library[1:]:
            yield "library", q
        rng = np.random.default_rng(spec.seed)
        low, high = chain.sample_bounds()
        while True:
            yield "random", rng.uniform(low, high)

    return itertools.islice(all_starts(), spec.starts)


def _parameters(chain: Chain, target: FloatArray, spec: IpoptIKInput, preferences: bool) -> FloatArray:
    phi_centre = spec.phi
    if spec.phi_interval is not None:
        phi_centre = 0.5 * (spec.phi_interval[0] + spec.phi_interval[1])
    phi_centre = 0.0 if phi_centre is None else phi_centre
    q_ref = spec.reference_q if spec.reference_q is not None else np.zeros(chain.dof)
    axis = spec.axis_tolerance
    weights = [0.0, 0.0] if axis is not None else [spec.position_weight, spec.orientation_weight]
    frame = target[:3, :3] if axis is not None and axis.frame == "world" else np.eye(3)
    return np.concatenate(
        [
            target[:3, 3],
            target[:3, :3].ravel(order="F"),
            weights,
            q_ref,
            [spec.reference_weight if preferences else 0.0, spec.margin_weight if preferences else 0.0],
            [np.cos(phi_centre), np.sin(phi_centre)],
            np.zeros(chain.dof),  # q_start: set per start (_from_start)
            [REGULARISER if axis is not None else 0.0],
            frame.ravel(order="F"),
        ]
    )


def _from_start(parameters: FloatArray, dof: int, x0: FloatArray) -> FloatArray:
    """``parameters`` with q_start = x0 (the per-axis mode's regulariser pulls toward the start)."""
    out = parameters.copy()
    out[18 + dof : 18 + 2 * dof] = x0
    return out


def _constraint_bounds(spec: IpoptIKInput, mode: Mode) -> tuple[list[float], list[float]]:
    """lbg, ubg: the phi pair's, then the boxes (narrowed by :data:`BOX_MARGIN`; inf stays free)."""
    lower: list[float] = []
    upper: list[float] = []
    if mode in ("phi", "axis_phi"):
        lower, upper = _phi_bounds(spec)
    if spec.axis_tolerance is not None:
        boxes = spec.axis_tolerance.boxes() * (1 - BOX_MARGIN)
        lower += (-boxes).tolist()
        upper += boxes.tolist()
    return lower, upper


def _phi_bounds(spec: IpoptIKInput) -> tuple[list[float], list[float]]:
    if spec.phi is not None:  # sin(dev) = 0 and cos(dev) >= 0
        return [0.0, 0.0], [0.0, np.inf]
    assert spec.phi_interval is not None
    half = 0.5 * (spec.phi_interval[1] - spec.phi_interval[0])
    return [-np.inf, float(np.cos(half))], [np.inf, np.inf]


def _phi_ok(chain: Chain, phi: float | None, spec: IpoptIKInput) -> bool:
    if spec.phi is None and spec.phi_interval is None:
        return True
    if phi is None:
        return False
    if spec.phi is not None:
        return abs(float(np.angle(np.exp(1j * (phi - spec.phi))))) <= spec.orientation_tolerance
    assert spec.phi_interval is not None
    lo, hi = spec.phi_interval
    centre, half = 0.5 * (lo + hi), 0.5 * (hi - lo)
    return abs(float(np.angle(np.exp(1j * (phi - centre))))) <= half + spec.orientation_tolerance


def _evaluate(
    chain: Chain, target: FloatArray, spec: IpoptIKInput, q: FloatArray, status: str, iterations: int, start: StartKind
) -> NumericSolution:
    """A solution's residuals from Swivel's own FK (DH models; numpy for URDF chains), independent of the CasADi
    graph that produced it, and its phi (DH models)."""
    q = wrap_into_limits(chain, np.clip(q, chain.lower, chain.upper))
    phi = None
    if chain.arm is not None:  # Swivel's compiled DH FK, which also gives phi
        fk = forward_kinematics(chain.arm, q)
        transform = fk.pose[0]
        phi = float(fk.phi[0]) if fk.phi_defined[0] else None
    else:
        transform = chain_forward(chain, q)
    position_error, orientation_error = pose_errors(transform, target)
    inside = bool(np.all((q >= chain.lower) & (q <= chain.upper)))
    position_only = spec.orientation_weight == 0
    errors = None
    if spec.axis_tolerance is not None:
        position, orientation = axis_errors(transform, target, spec.axis_tolerance.frame)
        outside = np.abs(np.concatenate([position, orientation])) - spec.axis_tolerance.boxes()
        violation = float(np.maximum(outside, 0.0).sum())
        errors = AxisErrors(position, orientation, spec.axis_tolerance.frame, violation)
        pose_ok = bool(np.all(outside <= BOX_SLACK))
    else:
        pose_ok = position_error <= spec.position_tolerance and (
            position_only or orientation_error <= spec.orientation_tolerance
        )
    success = inside and pose_ok and _phi_ok(chain, phi, spec)
    return NumericSolution(
        q=q,
        within_limits=inside,
        position_error=position_error,
        orientation_error=orientation_error,
        phi=phi,
        status=status,
        iterations=iterations,
        start=start,
        success=success,
        axis_errors=errors,
    )


def _time_limit(remaining: float) -> float | None:
    fitting = [limit for limit in TIME_LADDER if limit <= remaining]
    return fitting[-1] if fitting else None


def _run(
    chain: Chain, mode: Mode, spec: IpoptIKInput, x0: FloatArray, parameters: FloatArray, deadline: float
) -> tuple[FloatArray, str, int] | None:
    """One IPOPT solve from ``x0``; None if too little time is left to start it."""
    limit = _time_limit(deadline - time.monotonic())
    if limit is None:
        return None
    solver, lock = _solver(chain, mode, limit)  # built on first use of this limit: about 20 ms, once
    if spec.axis_tolerance is not None:
        parameters = _from_start(parameters, chain.dof, x0)
    arguments: dict[str, Any] = {"x0": x0, "p": parameters, "lbx": chain.lower, "ubx": chain.upper}
    if mode != "free":
        arguments["lbg"], arguments["ubg"] = _constraint_bounds(spec, mode)
    with lock:
        out = solver(**arguments)
        stats = solver.stats()
    return np.asarray(out["x"]).ravel(), str(stats["return_status"]), int(stats["iter_count"])


def _rank_key(solution: NumericSolution) -> tuple[bool, float, float]:
    violation = 0.0 if solution.axis_errors is None else solution.axis_errors.violation
    return (not solution.success, violation, solution.position_error + solution.orientation_error)


def solve_ipopt(
    chain: Chain,
    transform_hand_to_world: FloatArray,
    spec: IpoptIKInput | None = None,
    *,
    deadline: Deadline | None = None,
) -> NumericIKResult:
    """IK for one target pose by IPOPT with seeded multi-start (see the module docstring).

    Args:
        chain: The chain (``chain_from_model(model)`` or a URDF chain).
        transform_hand_to_world: Target pose (4, 4) [m] with an exact rotation (``swivel.pose_from_matrix``).
        spec: Weights, tolerances (full pose, or per-axis boxes), phi, deadline and start options (defaults: full
            pose, 1e-6 m / 1e-6 rad, 1 s).
        deadline: Checked between starts; the starts' time limits fit in what is left of it as well.

    Returns:
        The solutions meeting the tolerance (best first; the first found unless ``all_solutions``), the best
        residual reached, and whether the deadline cut the search.

    Raises:
        InvalidInputError: malformed options (wrong q0 size, NaN, negative weights, ...).
        NotSRSError: a phi target on a chain that is not SRS.
        DeadlineExceeded: ``deadline`` expired or was cancelled.
    """
    spec = (spec or IpoptIKInput()).validated(chain)
    target = np.asarray(transform_hand_to_world, dtype=float)
    if target.shape != (4, 4) or not np.all(np.isfinite(target)):
        raise InvalidInputError(f"the target pose must be a finite 4x4 matrix, got shape {target.shape}")
    prepare(chain)
    started = time.monotonic()
    token = deadline
    deadline_at = started + min(spec.max_time, math.inf if token is None else token.remaining())
    mode = spec.mode()
    preferences = spec.reference_weight > 0 or spec.margin_weight > 0
    with_preferences = _parameters(chain, target, spec, preferences=True)
    without_preferences = _parameters(chain, target, spec, preferences=False) if preferences else with_preferences
    found: list[NumericSolution] = []
    best: NumericSolution | None = None
    tried, deadline_hit = 0, False

    def record(solution: NumericSolution) -> bool:
        """Keep the best and the distinct successes; True when the search is over."""
        nonlocal best
        if best is None or _rank_key(solution) < _rank_key(best):
            best = solution
        if solution.success and all(np.abs(solution.q - other.q).max() > DISTINCT_TOLERANCE for other in found):
            found.append(solution)
            return not spec.all_solutions
        return False

    # Pass 1, cheap: the first starts as they are (closed-form starts are exact), then (presolve) damped Newton
    # steps from all of them at once.
    starts = _starts(chain, target, spec)  # lazy: pass 2 draws the later (random) starts only if it gets there
    first = list(itertools.islice(starts, NEWTON_SWEEP))
    # (kind, where IPOPT starts, its residual if known)
    pending: list[tuple[StartKind, FloatArray, NumericSolution | None]] = []
    done = False
    for kind, x0 in first:
        if kind not in ("q0", "closed_form"):  # only these can be exact already (Newton checks the rest)
            pending.append((kind, x0, None))
            continue
        solution = _evaluate(chain, target, spec, x0, "start_met_tolerance", 0, kind)
        if solution.success and not preferences:
            tried += 1
            if record(solution):
                done = True
                break
            continue
        if best is None or _rank_key(solution) < _rank_key(best):
            best = solution
        pending.append((kind, x0, solution))
    newton = spec.presolve and mode == "free" and not preferences  # never for per-axis boxes
    if newton and pending and not done and time.monotonic() < deadline_at:
        winner, reached, steps = damped_newton_batch(
            chain,
            target,
            np.array([x0 for _, x0, _ in pending]),
            spec.position_weight,
            spec.orientation_weight,
            spec.position_tolerance,
            spec.orientation_tolerance,
        )
        if winner is not None:
            solution = _evaluate(chain, target, spec, reached[winner], "newton", steps, pending[winner][0])
            tried += 1
            done = record(solution) if solution.success else False
        if not done:  # IPOPT goes on from each start's best Newton iterate (the start itself if none was better)
            updated: list[tuple[StartKind, FloatArray, NumericSolution | None]] = []
            for (kind, _, _), q in zip(pending, reached, strict=True):
                stepped = _evaluate(chain, target, spec, q, "newton", steps, kind)
                if best is None or _rank_key(stepped) < _rank_key(best):
                    best = stepped
                updated.append((kind, q, stepped))
            pending = updated
    # Pass 2: IPOPT from every start that pass 1 left short, then from the remaining starts, in order.
    later = ((kind, x0, 0) for kind, x0 in starts)
    queue = itertools.chain(((k, x, 0 if p is None else p.iterations) for k, x, p in pending), later)
    for kind, x0, spent in () if done else queue:
        check(token)
        run = _run(chain, mode, spec, x0, with_preferences, deadline_at)
        if run is None:
            deadline_hit = True
            break
        q, status, iterations = run
        solution = _evaluate(chain, target, spec, q, status, spent + iterations, kind)
        tried += 1
        if not solution.success and preferences:
            polished = _run(chain, mode, spec, solution.q, without_preferences, deadline_at)
            if polished is not None:
                q, status, more = polished
                solution = _evaluate(chain, target, spec, q, status, solution.iterations + more, kind)
        if solution.status in ("Maximum_WallTime_Exceeded", "Maximum_CpuTime_Exceeded") and not solution.success:
            deadline_hit = True
        if record(solution):
            break
        if time.monotonic() >= deadline_at:
            deadline_hit = not found
            break
    found.sort(key=_rank_key)
    solutions = tuple(found)
    return NumericIKResult(
        method="ipopt",
        solutions=solutions,
        best=best,
        starts_tried=tried,
        deadline_exceeded=deadline_hit and not found,
        elapsed=time.monotonic() - started,
    )

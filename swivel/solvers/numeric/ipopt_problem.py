"""The NLP that ``swivel.solvers.numeric.ipopt`` hands to IPOPT: its CasADi expressions (built once per chain and
mode), the parameter vector's named layout, IPOPT's options, and the constraint bounds of a request.

The parameter vector ``p`` carries everything that changes between requests (target, weights, phi, start), so
one compiled solver per (chain, mode, time limit) serves them all. Its fields, in order, are
:data:`PARAMETER_FIELDS`; :class:`ParameterLayout` is the only place that knows where each one sits.
"""

from __future__ import annotations

import math
import threading
from collections.abc import Mapping
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import casadi as ca
import numpy as np

from swivel.kinematics.angles import half_ranges
from swivel.kinematics.rotations import FloatArray
from swivel.solvers.numeric.casadi_chain import casadi_chain, symbolic_rotation_vector
from swivel.solvers.numeric.chain import Chain
from swivel.solvers.numeric.ipopt_input import IpoptIKInput, Mode

#: IPOPT iterations per start: a converging start needs 5-20 (measured); past that a redundant arm tends to
#: wander along its null space with the residual already at round-off, so the next start is the better bet.
#: With the phi constraint convergence is slower (measured: up to ~100 iterations from random starts).
#: Per-axis boxes (constraints instead of a zero-residual least squares) converge more slowly too.
MAX_ITERATIONS = {"free": 30, "phi": 150, "axis": 100, "axis_phi": 150}
#: Regularisation of |n| for the phi constraint (straight arm, where phi is undefined).
_PHI_EPS = 1e-12
#: Weight w_reg [1/rad^2] of |q - q_start|^2 in the per-axis mode (the only cost term without preferences).
REGULARISER = 1e-6
#: The NLP's boxes are this fraction narrower than the requested ones, so that IPOPT's constraint round-off
#: (at most ``constr_viol_tol``) cannot push a solution outside a requested box.
BOX_MARGIN = 1e-3

#: The parameter vector's fields: name and shape ("n": one value per joint). 3x3 matrices are column-major.
PARAMETER_FIELDS: tuple[tuple[str, tuple[int | str, ...]], ...] = (
    ("position_target", (3,)),  # p* [m]
    ("rotation_target", (3, 3)),  # R*
    ("position_weight", ()),  # w_p [1/m^2]
    ("orientation_weight", ()),  # w_o
    ("reference_q", ("n",)),  # q_ref [rad]
    ("reference_weight", ()),  # w_ref [1/rad^2]
    ("margin_weight", ()),  # w_margin
    ("cos_phi_centre", ()),  # cos phi_c
    ("sin_phi_centre", ()),  # sin phi_c
    ("start_q", ("n",)),  # q_start [rad]: the per-axis mode's regulariser pulls toward it
    ("regulariser", ()),  # w_reg [1/rad^2]
    ("error_frame", (3, 3)),  # M: the per-axis errors' frame, I for target and R* for world
)


@lru_cache(maxsize=16)
def _shapes(dof: int) -> dict[str, tuple[int, ...]]:
    return {name: tuple(dof if size == "n" else int(size) for size in shape) for name, shape in PARAMETER_FIELDS}


@lru_cache(maxsize=16)
def _slices(dof: int) -> dict[str, slice]:
    out, start = {}, 0
    for name, shape in _shapes(dof).items():
        out[name] = slice(start, start + math.prod(shape))
        start += math.prod(shape)
    return out


@dataclass(frozen=True)
class ParameterLayout:
    """Where each of :data:`PARAMETER_FIELDS` sits in the parameter vector of a chain with ``dof`` joints."""

    dof: int

    def shape(self, name: str) -> tuple[int, ...]:
        """The shape of field ``name``."""
        return _shapes(self.dof)[name]

    @property
    def slices(self) -> dict[str, slice]:
        """Each field's slice of the vector (do not modify: shared)."""
        return _slices(self.dof)

    @property
    def size(self) -> int:
        """Length of the vector."""
        return int(next(reversed(self.slices.values())).stop)

    def split(self, p: ca.SX) -> dict[str, ca.SX]:
        """The fields of a symbolic vector ``p``: scalars, vectors and 3x3 matrices."""
        out = {}
        for name, part in self.slices.items():
            shape = self.shape(name)
            out[name] = p[part.start] if shape == () else (ca.reshape(p[part], 3, 3) if len(shape) == 2 else p[part])
        return out

    def pack(self, values: Mapping[str, Any]) -> FloatArray:
        """The vector holding ``values`` (every field, each of its shape)."""
        if set(values) != set(self.slices):
            raise ValueError(f"parameter fields {sorted(set(values) ^ set(self.slices))} missing or unknown")
        out = np.empty(self.size)
        for name, part in self.slices.items():
            value = np.asarray(values[name], dtype=float)
            if value.shape != self.shape(name):
                raise ValueError(f"parameter {name} must have shape {self.shape(name)}, got {value.shape}")
            out[part] = value.ravel(order="F")
        return out

    def with_field(self, parameters: FloatArray, name: str, value: FloatArray) -> FloatArray:
        """A copy of ``parameters`` with field ``name`` replaced."""
        out = parameters.copy()
        out[self.slices[name]] = np.asarray(value, dtype=float).ravel(order="F")
        return out


@dataclass(frozen=True, eq=False)
class Problem:
    """The NLP of one chain and mode: CasADi expressions, and the parameter layout they read."""

    nlp: dict[str, ca.SX]
    layout: ParameterLayout


def _margin_cost(chain: Chain, q: ca.SX) -> ca.SX:
    """sum_j ((q_j - c_j) / h_j)^2 over the joints with finite limits."""
    finite = np.isfinite(chain.lower) & np.isfinite(chain.upper)
    half = half_ranges(chain.lower, chain.upper, unlimited=1.0)
    return ca.sumsqr((q - ca.DM(chain.centre())) / ca.DM(half) * ca.DM(finite.astype(float)))


def _phi_constraint(chain: Chain, q: ca.SX, fields: dict[str, ca.SX]) -> ca.SX:
    """sin and cos of (phi - phi_c), phi as in ``swivel.kinematics.swivel_angle`` (without its fallback
    reference for SW parallel to up: such solutions are checked afterwards with the exact convention)."""
    points = casadi_chain(chain).arm_points
    assert points is not None
    shoulder, elbow, wrist = points(q)
    m = wrist - shoulder
    m = m / ca.norm_2(m)
    up = ca.DM(chain.up)
    k = up - ca.dot(m, up) * m
    se = elbow - shoulder
    perpendicular = se - ca.dot(se, m) * m
    # phi = atan2((k x p).m, k.p); rotate by -phi_c so that the constraint is on the deviation from phi_c.
    x = ca.dot(k, perpendicular)
    y = ca.dot(ca.cross(k, perpendicular), m)
    cos_c, sin_c = fields["cos_phi_centre"], fields["sin_phi_centre"]
    x_c, y_c = cos_c * x + sin_c * y, cos_c * y - sin_c * x
    norm = ca.sqrt(x_c**2 + y_c**2 + _PHI_EPS)
    return ca.vertcat(y_c / norm, x_c / norm)


@lru_cache(maxsize=128)
def problem(chain: Chain, mode: Mode) -> Problem:
    """Build the NLP expressions once per (chain, mode); g is the phi pair (phi modes), then the six per-axis
    errors (axis modes)."""
    layout = ParameterLayout(chain.dof)
    q = ca.SX.sym("q", chain.dof)
    p = ca.SX.sym("p", layout.size)
    fields = layout.split(p)
    hand = casadi_chain(chain).fk(q)
    position_error = hand[:3, 3] - fields["position_target"]
    rotation_target = fields["rotation_target"]
    cost = (
        fields["position_weight"] * ca.sumsqr(position_error)
        + 0.5 * fields["orientation_weight"] * ca.sumsqr(hand[:3, :3] - rotation_target)
        + fields["reference_weight"] * ca.sumsqr(q - fields["reference_q"])
        + fields["margin_weight"] * _margin_cost(chain, q)
        + fields["regulariser"] * ca.sumsqr(q - fields["start_q"])
    )
    nlp: dict[str, ca.SX] = {"x": q, "p": p, "f": cost}
    constraints = []
    if mode in ("phi", "axis_phi"):
        constraints.append(_phi_constraint(chain, q, fields))
    if mode in ("axis", "axis_phi"):
        # Target-frame errors; the world frame's are R* times them (log(R R*^T) = R* log(R*^T R) R*^T's vee).
        frame, rotation_target_t = fields["error_frame"], rotation_target.T
        constraints += [
            frame @ (rotation_target_t @ position_error),
            frame @ symbolic_rotation_vector(rotation_target_t @ hand[:3, :3]),
        ]
    if constraints:
        nlp["g"] = ca.vertcat(*constraints)
    return Problem(nlp=nlp, layout=layout)


def ipopt_options(time_limit: float, mode: Mode = "free") -> dict[str, Any]:
    """IPOPT's options for a per-start wall-time limit [s] and a mode."""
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
def solver(chain: Chain, mode: Mode, time_limit: float) -> tuple[ca.Function, threading.Lock]:
    """The IPOPT solver of (chain, mode) with a per-start time limit [s] (built on first use, then cached), and
    a lock: ``stats()`` reports the last call, so a call and its stats must not interleave with another
    thread's (the service solves in a thread pool)."""
    return ca.nlpsol(f"ik_{mode}", "ipopt", problem(chain, mode).nlp, ipopt_options(time_limit, mode)), threading.Lock()


def parameters(chain: Chain, target: FloatArray, spec: IpoptIKInput, preferences: bool) -> FloatArray:
    """The parameter vector of a request (``start_q`` zero: set per start with :meth:`ParameterLayout.with_field`);
    ``preferences`` False switches the reference and margin terms off (the polishing solve)."""
    phi_centre = spec.phi
    if spec.phi_interval is not None:
        phi_centre = 0.5 * (spec.phi_interval[0] + spec.phi_interval[1])
    phi_centre = 0.0 if phi_centre is None else phi_centre
    axis = spec.axis_tolerance
    return ParameterLayout(chain.dof).pack(
        {
            "position_target": target[:3, 3],
            "rotation_target": target[:3, :3],
            "position_weight": 0.0 if axis is not None else spec.position_weight,
            "orientation_weight": 0.0 if axis is not None else spec.orientation_weight,
            "reference_q": spec.reference_q if spec.reference_q is not None else np.zeros(chain.dof),
            "reference_weight": spec.reference_weight if preferences else 0.0,
            "margin_weight": spec.margin_weight if preferences else 0.0,
            "cos_phi_centre": np.cos(phi_centre),
            "sin_phi_centre": np.sin(phi_centre),
            "start_q": np.zeros(chain.dof),
            "regulariser": REGULARISER if axis is not None else 0.0,
            "error_frame": target[:3, :3] if axis is not None and axis.frame == "world" else np.eye(3),
        }
    )


def constraint_bounds(spec: IpoptIKInput, mode: Mode) -> tuple[list[float], list[float]]:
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

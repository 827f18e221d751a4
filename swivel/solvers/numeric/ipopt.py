"""Optimisation-based IK with IPOPT (through CasADi) for any revolute chain: the search over starts.

Modules: ``ipopt_input`` (the request), ``ipopt_problem`` (the NLP, its parameter layout, IPOPT's options),
``ipopt_starts`` (the starts), this one (the two passes and the judging of results).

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
(``ipopt_problem.REGULARISER``) keeps the problem well posed where the boxes leave freedom, pulling toward each
start. The NLP's rotation vector is ``swivel.solvers.numeric.casadi_chain.symbolic_rotation_vector`` (smooth at the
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
import time
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any

import numpy as np

from swivel.deadline import Deadline, check
from swivel.errors import InvalidInputError
from swivel.kinematics.angles import angle_difference
from swivel.kinematics.fk import forward_kinematics
from swivel.kinematics.rotations import FloatArray
from swivel.solvers.numeric.chain import Chain, axis_errors, chain_forward, pose_errors
from swivel.solvers.numeric.ipopt_input import AxisTolerance, IpoptIKInput, Mode
from swivel.solvers.numeric.ipopt_problem import (
    MAX_ITERATIONS,
    ParameterLayout,
    constraint_bounds,
    parameters,
    problem,
    solver,
)
from swivel.solvers.numeric.ipopt_starts import LIBRARY_STARTS, starts
from swivel.solvers.numeric.newton import damped_newton_batch
from swivel.solvers.numeric.result import AxisErrors, NumericIKResult, NumericSolution, StartKind, wrap_into_limits

__all__ = [
    "LIBRARY_STARTS",
    "MAX_ITERATIONS",
    "AxisTolerance",
    "IpoptIKInput",
    "Mode",
    "prepare",
    "solve_ipopt",
    "warm_up",
]

#: Per-start wall-time limits [s] the solvers are built for: a start gets the largest one that fits in what is
#: left of the deadline (IPOPT's time limit is fixed when a CasADi solver is created).
TIME_LADDER = (0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 30.0)
#: Two solutions closer than this (max |dq| [rad]) are the same one (``all_solutions``).
DISTINCT_TOLERANCE = 1e-3
#: Starts that get damped Newton steps before any IPOPT call (measured: the first 6 library seeds' Newton steps
#: reach 1e-6 for 98% of random reachable poses on the iiwa and the Panda).
NEWTON_SWEEP = 8
#: Absolute slack [m or rad] of the success check on each box (FK round-off between CasADi and numpy).
BOX_SLACK = 1e-12
#: IPOPT statuses that mean the start ran out of time.
_OUT_OF_TIME = ("Maximum_WallTime_Exceeded", "Maximum_CpuTime_Exceeded")


@lru_cache(maxsize=256)
def prepare(chain: Chain) -> None:
    """One-time work per chain, done before a solve's clock starts: the NLPs, and for DH models the arm points
    and the compiled closed-form kernels (loaded from numba's disk cache on first use, up to a second)."""
    problem(chain, "free")
    problem(chain, "axis")
    seeds = np.tile(chain.centre(), (2, 1))  # compiles (or loads) the Newton kernel
    damped_newton_batch(chain, chain_forward(chain, seeds[0]), seeds, 1.0, 1.0, 1e-6, 1e-6)
    if chain.points is not None:
        forward_kinematics(chain, chain.centre())
        if chain.srs is not None:
            problem(chain, "phi")
            problem(chain, "axis_phi")
            from swivel.solvers.closed_form import solve_at_phi
            from swivel.solvers.redundancy import resolve

            pose = forward_kinematics(chain, chain.centre()).pose
            solve_at_phi(chain, pose, np.zeros(1))
            resolve(chain, pose)


def warm_up(chain: Chain) -> None:
    """:func:`prepare`, and build the solvers a default request uses (so that a first request does not pay)."""
    prepare(chain)
    for limit in TIME_LADDER[:9]:
        solver(chain, "free", limit)


def _phi_ok(phi: float | None, spec: IpoptIKInput) -> bool:
    if spec.phi is None and spec.phi_interval is None:
        return True
    if phi is None:
        return False
    if spec.phi is not None:
        return abs(float(angle_difference(phi, spec.phi))) <= spec.orientation_tolerance
    assert spec.phi_interval is not None
    lo, hi = spec.phi_interval
    centre, half = 0.5 * (lo + hi), 0.5 * (hi - lo)
    return abs(float(angle_difference(phi, centre))) <= half + spec.orientation_tolerance


def _reached(chain: Chain, q: FloatArray) -> tuple[FloatArray, float | None]:
    """The hand pose at ``q`` from Swivel's own FK (the compiled FK, which also gives phi, for 7-joint chains; numpy
    for the others), independent of the CasADi graph that produced ``q``."""
    if chain.points is None:
        return chain_forward(chain, q), None
    fk = forward_kinematics(chain, q)
    return fk.pose[0], (float(fk.phi[0]) if fk.phi_defined[0] else None)


def _evaluate(
    chain: Chain, target: FloatArray, spec: IpoptIKInput, q: FloatArray, status: str, iterations: int, start: StartKind
) -> NumericSolution:
    """A solution's residuals, its phi (DH models), and whether it meets the request."""
    q = wrap_into_limits(chain, np.clip(q, chain.lower, chain.upper))
    transform, phi = _reached(chain, q)
    position_error, orientation_error = pose_errors(transform, target)
    inside = bool(np.all((q >= chain.lower) & (q <= chain.upper)))
    errors = None
    if spec.axis_tolerance is not None:
        position, orientation = axis_errors(transform, target, spec.axis_tolerance.frame)
        outside = np.abs(np.concatenate([position, orientation])) - spec.axis_tolerance.boxes()
        violation = float(np.maximum(outside, 0.0).sum())
        errors = AxisErrors(position, orientation, spec.axis_tolerance.frame, violation)
        pose_ok = bool(np.all(outside <= BOX_SLACK))
    else:
        pose_ok = position_error <= spec.position_tolerance and (
            spec.orientation_weight == 0 or orientation_error <= spec.orientation_tolerance
        )
    return NumericSolution(
        q=q,
        within_limits=inside,
        position_error=position_error,
        orientation_error=orientation_error,
        phi=phi,
        status=status,
        iterations=iterations,
        start=start,
        success=inside and pose_ok and _phi_ok(phi, spec),
        axis_errors=errors,
    )


def _time_limit(remaining: float) -> float | None:
    fitting = [limit for limit in TIME_LADDER if limit <= remaining]
    return fitting[-1] if fitting else None


def _rank_key(solution: NumericSolution) -> tuple[bool, float, float]:
    violation = 0.0 if solution.axis_errors is None else solution.axis_errors.violation
    return (not solution.success, violation, solution.position_error + solution.orientation_error)


@dataclass(frozen=True)
class _Request:
    """One solve's fixed inputs: the validated request, its NLP mode, parameter vectors and deadline."""

    chain: Chain
    target: FloatArray
    spec: IpoptIKInput
    mode: Mode
    deadline_at: float  # time.monotonic() [s]
    token: Deadline | None
    preferences: bool  # reference or margin terms on
    with_preferences: FloatArray
    without_preferences: FloatArray

    def evaluate(self, q: FloatArray, status: str, iterations: int, start: StartKind) -> NumericSolution:
        return _evaluate(self.chain, self.target, self.spec, q, status, iterations, start)

    def run(self, x0: FloatArray, parameter_vector: FloatArray) -> tuple[FloatArray, str, int] | None:
        """One IPOPT solve from ``x0``; None if too little time is left to start it."""
        limit = _time_limit(self.deadline_at - time.monotonic())
        if limit is None:
            return None
        nlp_solver, lock = solver(self.chain, self.mode, limit)  # built on first use of this limit: ~20 ms, once
        if self.spec.axis_tolerance is not None:  # the regulariser pulls toward this start
            parameter_vector = ParameterLayout(self.chain.dof).with_field(parameter_vector, "start_q", x0)
        arguments: dict[str, Any] = {"x0": x0, "p": parameter_vector, "lbx": self.chain.lower, "ubx": self.chain.upper}
        if self.mode != "free":
            arguments["lbg"], arguments["ubg"] = constraint_bounds(self.spec, self.mode)
        with lock:
            out = nlp_solver(**arguments)
            stats = nlp_solver.stats()
        return np.asarray(out["x"]).ravel(), str(stats["return_status"]), int(stats["iter_count"])


@dataclass
class _Search:
    """What the search has found so far: the distinct successes, the best result, the starts tried."""

    all_solutions: bool
    found: list[NumericSolution] = field(default_factory=list)
    best: NumericSolution | None = None
    tried: int = 0
    deadline_hit: bool = False

    def consider(self, solution: NumericSolution, accept: bool = True) -> bool:
        """The one place the best result is updated; ``accept`` False keeps a success out of the solutions (a
        start that preferences may still improve). True when the search is over."""
        if self.best is None or _rank_key(solution) < _rank_key(self.best):
            self.best = solution
        distinct = all(np.abs(solution.q - other.q).max() > DISTINCT_TOLERANCE for other in self.found)
        if accept and solution.success and distinct:
            self.found.append(solution)
            return not self.all_solutions
        return False


#: A start still to run IPOPT from: its kind, where IPOPT starts, and its evaluation if it has one.
_Pending = tuple[StartKind, FloatArray, NumericSolution | None]


def _check_starts(request: _Request, search: _Search, first: list[tuple[StartKind, FloatArray]]) -> list[_Pending]:
    """Pass 1a: q0 and closed-form starts as they are (they can be exact already); None when one ends the search."""
    pending: list[_Pending] = []
    for kind, x0 in first:
        if kind not in ("q0", "closed_form"):  # only these can be exact already (Newton checks the rest)
            pending.append((kind, x0, None))
            continue
        solution = request.evaluate(x0, "start_met_tolerance", 0, kind)
        accepted = solution.success and not request.preferences
        search.tried += int(accepted)
        if search.consider(solution, accept=accepted):
            return []
        if not accepted:
            pending.append((kind, x0, solution))
    return pending


def _newton_pass(request: _Request, search: _Search, pending: list[_Pending]) -> tuple[list[_Pending], bool]:
    """Pass 1b: damped Newton steps from all pending starts at once; IPOPT goes on from each start's best Newton
    iterate (the start itself if none was better). True when the search is over."""
    spec = request.spec
    winner, reached, steps = damped_newton_batch(
        request.chain,
        request.target,
        np.array([x0 for _, x0, _ in pending]),
        spec.position_weight,
        spec.orientation_weight,
        spec.position_tolerance,
        spec.orientation_tolerance,
    )
    if winner is not None:
        solution = request.evaluate(reached[winner], "newton", steps, pending[winner][0])
        search.tried += 1
        if solution.success and search.consider(solution):
            return [], True
    evaluated = [request.evaluate(q, "newton", steps, kind) for (kind, _, _), q in zip(pending, reached, strict=True)]
    for solution in evaluated:
        search.consider(solution, accept=False)
    stepped: list[_Pending] = [(kind, q, s) for (kind, _, _), q, s in zip(pending, reached, evaluated, strict=True)]
    return stepped, False


def _solve_from(request: _Request, kind: StartKind, x0: FloatArray, spent: int) -> NumericSolution | None:
    """IPOPT from ``x0`` (then, if that fell short with preferences on, polished without them); None: no time."""
    run = request.run(x0, request.with_preferences)
    if run is None:
        return None
    q, status, iterations = run
    solution = request.evaluate(q, status, spent + iterations, kind)
    if not solution.success and request.preferences:
        polished = request.run(solution.q, request.without_preferences)
        if polished is not None:
            q, status, more = polished
            solution = request.evaluate(q, status, solution.iterations + more, kind)
    return solution


def _ipopt_pass(request: _Request, search: _Search, queue: Iterable[tuple[StartKind, FloatArray, int]]) -> None:
    """Pass 2: IPOPT from each start in ``queue`` until one ends the search or the time is up."""
    for kind, x0, spent in queue:
        check(request.token)
        solution = _solve_from(request, kind, x0, spent)
        if solution is None:
            search.deadline_hit = True
            return
        search.tried += 1
        if solution.status in _OUT_OF_TIME and not solution.success:
            search.deadline_hit = True
        if search.consider(solution):
            return
        if time.monotonic() >= request.deadline_at:
            search.deadline_hit = not search.found
            return


def _request(
    chain: Chain, transform_hand_to_world: FloatArray, spec: IpoptIKInput | None, token: Deadline | None
) -> _Request:
    spec = (spec or IpoptIKInput()).validated(chain)
    target = np.asarray(transform_hand_to_world, dtype=float)
    if target.shape != (4, 4) or not np.all(np.isfinite(target)):
        raise InvalidInputError(f"the target pose must be a finite 4x4 matrix, got shape {target.shape}")
    prepare(chain)
    preferences = spec.reference_weight > 0 or spec.margin_weight > 0
    with_preferences = parameters(chain, target, spec, preferences=True)
    return _Request(
        chain=chain,
        target=target,
        spec=spec,
        mode=spec.mode(),
        deadline_at=time.monotonic() + min(spec.max_time, math.inf if token is None else token.remaining()),
        token=token,
        preferences=preferences,
        with_preferences=with_preferences,
        without_preferences=parameters(chain, target, spec, preferences=False) if preferences else with_preferences,
    )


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
    request = _request(chain, transform_hand_to_world, spec, deadline)
    started = time.monotonic()
    search = _Search(all_solutions=request.spec.all_solutions)
    queue: Iterator[tuple[StartKind, FloatArray]] = starts(chain, request.target, request.spec)  # lazy
    first = list(itertools.islice(queue, NEWTON_SWEEP))
    pending = _check_starts(request, search, first)
    done = bool(search.found) and not search.all_solutions
    newton = request.spec.presolve and request.mode == "free" and not request.preferences  # never for boxes
    if newton and pending and not done and time.monotonic() < request.deadline_at:
        pending, done = _newton_pass(request, search, pending)
    if not done:
        restarts = ((kind, x0, 0 if seen is None else seen.iterations) for kind, x0, seen in pending)
        _ipopt_pass(request, search, itertools.chain(restarts, ((kind, x0, 0) for kind, x0 in queue)))
    return NumericIKResult(
        method="ipopt",
        solutions=tuple(sorted(search.found, key=_rank_key)),
        best=search.best,
        starts_tried=search.tried,
        deadline_exceeded=search.deadline_hit and not search.found,
        elapsed=time.monotonic() - started,
    )

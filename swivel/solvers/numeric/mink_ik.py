"""Differential IK with mink: a hand FrameTask, a PostureTask, ConfigurationLimit and VelocityLimit.

Each step solves mink's QP for joint velocities v [rad/s] over ``dt`` [s] and integrates ``q + v dt``: the
hand error shrinks by up to the task gain per step, the velocities stay within the joints' velocity limits
and the configuration within the position limits. :func:`differential_step` is one such step (for tracking a
Cartesian path at a control rate); :func:`solve_mink` iterates it from ``q0`` to convergence.

The posture task pulls toward ``q0`` (or the limits' centre) and keeps the redundant arm away from drifting,
but it also biases the fixed point away from the exact pose; so once the hand error is below
:data:`POSTURE_OFF_BELOW` the posture task is dropped and the frame task alone converges to the tolerance.

Each call makes its own ``MjData`` (through mink's Configuration); the compiled model is shared, so calls are
safe from several threads.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from functools import lru_cache

import mink
import numpy as np

from swivel.deadline import Deadline, check
from swivel.errors import InvalidInputError, NotConvergedError
from swivel.kinematics.rotations import FloatArray
from swivel.solvers.numeric.chain import Chain, chain_forward, pose_errors, validated_q
from swivel.solvers.numeric.mujoco_model import HAND_SITE, mujoco_joint_name, mujoco_model
from swivel.solvers.numeric.options import PoseOptions, check_non_negative, check_positive
from swivel.solvers.numeric.result import NumericIKResult, NumericSolution, StartKind

#: Combined hand error (position [m] + orientation [rad]) below which the posture task is dropped.
POSTURE_OFF_BELOW = 1e-3
#: QP solver used by mink (bundled through qpsolvers).
QP_SOLVER = "daqp"
#: Levenberg-Marquardt damping of the QP: regularises the redundant arm's null space; vanishes at the solution.
DAMPING = 1e-9


@dataclass(frozen=True)
class MinkIKInput(PoseOptions):
    """Options of the iterated differential IK.

    Attributes:
        q0, position_weight, orientation_weight, position_tolerance, orientation_tolerance, max_time: As in
            :class:`~swivel.solvers.numeric.options.PoseOptions` (q0, default the limits' centre, is the start
            and the posture target; the weights are the frame task's costs).
        posture_weight: Posture-task cost (0: off).
        dt: Integration step [s]; with the velocity limits it bounds each step to ``v_max dt`` (the default,
            0.5 s, lets a solve take large steps; tracking uses the control period in :func:`differential_step`).
        max_iterations: Steps at most.
    """

    posture_weight: float = 1e-3
    dt: float = 0.5
    max_iterations: int = 1000

    def validated(self, chain: Chain) -> MinkIKInput:
        check_non_negative(self, ("position_weight", "orientation_weight", "posture_weight"))
        if self.position_weight == 0:
            raise InvalidInputError("position_weight must be > 0")
        check_positive(self, ("dt", "position_tolerance", "orientation_tolerance", "max_time"))
        if self.max_iterations < 1:
            raise InvalidInputError("max_iterations must be >= 1")
        if self.q0 is not None:
            validated_q(chain, self.q0, "q0")
        return self


@lru_cache(maxsize=128)
def _limits(chain: Chain) -> list[mink.Limit]:
    """Position and velocity limits of ``chain`` (stateless in mink: built once per chain)."""
    model = mujoco_model(chain)
    fixed = chain.lower == chain.upper  # a fixed joint does not move: velocity 0 (MuJoCo has no empty range)
    velocities = {mujoco_joint_name(i): 0.0 if fixed[i] else float(v) for i, v in enumerate(chain.velocity)}
    return [mink.ConfigurationLimit(model), mink.VelocityLimit(model, velocities)]


def _frame_task(target: FloatArray, position_weight: float, orientation_weight: float) -> mink.FrameTask:
    task = mink.FrameTask(HAND_SITE, "site", position_cost=position_weight, orientation_cost=orientation_weight)
    task.set_target(mink.SE3.from_matrix(target))
    return task


def _step(
    chain: Chain,
    configuration: mink.Configuration,
    tasks: list[mink.Task],
    dt: float,
) -> FloatArray:
    try:
        velocity = mink.solve_ik(configuration, tasks, dt, QP_SOLVER, damping=DAMPING, limits=_limits(chain))
    except mink.NoSolutionFound as error:  # e.g. a badly conditioned QP (costs many decades apart)
        raise NotConvergedError(f"mink's QP ({QP_SOLVER}) found no step from this configuration") from error
    configuration.integrate_inplace(velocity, dt)
    # Integration can overshoot a limit by round-off; clamp so that "within limits" is exact.
    q = np.clip(configuration.q, chain.lower, chain.upper)
    configuration.update(q)
    return np.asarray(q, dtype=float).copy()


def differential_step(
    chain: Chain,
    q: FloatArray,
    transform_hand_to_world: FloatArray,
    dt: float,
    posture_q: FloatArray | None = None,
    posture_weight: float = 1e-3,
    position_weight: float = 1.0,
    orientation_weight: float = 1.0,
) -> FloatArray:
    """One differential-IK step toward a target hand pose.

    Args:
        chain: The chain.
        q: Current configuration [rad], shape (n,).
        transform_hand_to_world: Target pose (4, 4) [m].
        dt: Control period [s].
        posture_q: Posture target [rad] (default: ``q``, i.e. damp motion away from the current posture).
        posture_weight, position_weight, orientation_weight: Task costs (mink's ``cost``).

    Returns:
        ``q_next`` [rad], inside the position limits, reached with joint speeds within the velocity limits.
    """
    q = validated_q(chain, q)
    if not (np.isfinite(dt) and dt > 0):
        raise InvalidInputError(f"dt must be finite and > 0, got {dt}")
    configuration = mink.Configuration(mujoco_model(chain), q=np.clip(q, chain.lower, chain.upper))
    tasks: list[mink.Task] = [_frame_task(transform_hand_to_world, position_weight, orientation_weight)]
    if posture_weight > 0:
        posture = mink.PostureTask(mujoco_model(chain), cost=posture_weight)
        posture.set_target(q if posture_q is None else validated_q(chain, posture_q, "posture_q"))
        tasks.append(posture)
    return _step(chain, configuration, tasks, dt)


def solve_mink(
    chain: Chain,
    transform_hand_to_world: FloatArray,
    spec: MinkIKInput | None = None,
    *,
    deadline: Deadline | None = None,
) -> NumericIKResult:
    """Iterate differential IK from ``q0`` until the hand pose is within tolerance (or steps/time run out).

    The task costs are scaled so that the largest is 1 (the QP's minimiser is the same; its conditioning is
    not: costs of 1e6 made daqp fail). A QP that still finds no step ends the iteration (status ``qp_failed``).

    Args:
        chain: The chain.
        transform_hand_to_world: Target pose (4, 4) [m] with an exact rotation.
        spec: Options (defaults: start at the limits' centre, 1e-6 m / 1e-6 rad, 1 s).
        deadline: Checked every step.

    Returns:
        A result with one solution if converged; ``best`` is where the iteration ended (its status says why).

    Raises:
        DeadlineExceeded: ``deadline`` expired or was cancelled.
    """
    spec = (spec or MinkIKInput()).validated(chain)
    target = np.asarray(transform_hand_to_world, dtype=float)
    if target.shape != (4, 4) or not np.all(np.isfinite(target)):
        raise InvalidInputError(f"the target pose must be a finite 4x4 matrix, got shape {target.shape}")
    _limits(chain)  # one-time per chain (the MuJoCo model, mink's limits): before the clock starts
    started = time.monotonic()
    start_kind: StartKind = "centre" if spec.q0 is None else "q0"
    q = chain.centre() if spec.q0 is None else np.clip(np.asarray(spec.q0, dtype=float), chain.lower, chain.upper)
    model = mujoco_model(chain)
    configuration = mink.Configuration(model, q=q)
    scale = max(spec.position_weight, spec.orientation_weight, spec.posture_weight)
    frame = _frame_task(target, spec.position_weight / scale, spec.orientation_weight / scale)
    posture = mink.PostureTask(model, cost=spec.posture_weight / scale) if spec.posture_weight > 0 else None
    if posture is not None:
        posture.set_target(q)
    q, status, iterations, (position, orientation) = _iterate(
        chain, configuration, q, (frame, posture), target, spec, started, deadline
    )
    solution = NumericSolution(
        q=q,
        within_limits=bool(np.all((q >= chain.lower) & (q <= chain.upper))),
        position_error=position,
        orientation_error=orientation,
        phi=_phi(chain, q),
        status=status,
        iterations=iterations,
        start=start_kind,
        success=status == "converged",
    )
    return NumericIKResult(
        method="mink",
        solutions=(solution,) if solution.success else (),
        best=solution,
        starts_tried=1,
        deadline_exceeded=status == "deadline",
        elapsed=time.monotonic() - started,
    )


def _iterate(
    chain: Chain,
    configuration: mink.Configuration,
    q: FloatArray,
    tasks: tuple[mink.FrameTask, mink.PostureTask | None],
    target: FloatArray,
    spec: MinkIKInput,
    started: float,
    deadline: Deadline | None,
) -> tuple[FloatArray, str, int, tuple[float, float]]:
    """Differential-IK steps until converged, out of steps or time, stalled or a QP fails: (q, status,
    iterations, (position error [m], orientation error [rad]))."""
    frame, posture = tasks
    position_only = spec.orientation_weight == 0

    def errors(q: FloatArray) -> tuple[float, float]:
        return pose_errors(chain_forward(chain, q), target)

    def converged(position: float, orientation: float) -> bool:
        return position <= spec.position_tolerance and (position_only or orientation <= spec.orientation_tolerance)

    position, orientation = errors(q)
    status, iterations = "max_iterations", 0
    previous = np.inf
    stalled = 0
    while not converged(position, orientation):
        if iterations >= spec.max_iterations:
            break
        if time.monotonic() - started >= spec.max_time:
            status = "deadline"
            break
        check(deadline)
        combined = position + (0.0 if position_only else orientation)
        active: list[mink.Task] = [frame]
        if posture is not None and combined > POSTURE_OFF_BELOW:
            active.append(posture)
        try:
            q = _step(chain, configuration, active, spec.dt)
        except NotConvergedError:
            status = "qp_failed"
            break
        iterations += 1
        position, orientation = errors(q)
        combined = position + (0.0 if position_only else orientation)
        # A step that no longer reduces the error (a limit or the workspace boundary holds the hand) 20 times
        # in a row ends the iteration: more steps would only spend the deadline.
        stalled = stalled + 1 if combined > previous * (1 - 1e-6) else 0
        previous = min(previous, combined)
        if stalled >= 20:
            status = "stalled"
            break
    else:
        status = "converged"
    return q, status, iterations, (position, orientation)


def _phi(chain: Chain, q: FloatArray) -> float | None:
    if chain.points is None:
        return None
    from swivel.kinematics.fk import forward_kinematics

    fk = forward_kinematics(chain, q)
    return float(fk.phi[0]) if fk.phi_defined[0] else None

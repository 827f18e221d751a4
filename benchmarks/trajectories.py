"""Trajectory benchmarks: multi-waypoint duration vs stop-and-go, a long search and TOPP-RA (same run);
Swivel's point-to-point layer vs raw ruckig; a 1 m Cartesian line at 1 kHz on the human arm."""

from __future__ import annotations

import logging
import time

import numpy as np
import ruckig
from scipy.spatial.transform import Rotation

from benchmarks.baseline import old_cartesian, old_waypoints
from benchmarks.time_optimal import REFERENCE_NODES, cached, cartesian_reference, waypoint_reference
from swivel import PathError, forward_kinematics, load_model
from swivel.trajectories import (
    CartesianLimits,
    PhiPolicy,
    TrajectoryLimitError,
    limits_for,
    plan_cartesian,
    plan_waypoints,
    sample_joint_trajectory,
)

SEED = 20261214
IIWA = load_model("kuka-iiwa14")
IIWA_LIMITS = limits_for(IIWA, np.radians([85, 85, 100, 75, 130, 135, 135]), [5.0] * 7, [50.0] * 7)

Row = tuple[str, str, str, str]


def _toppra_duration(waypoints: np.ndarray) -> tuple[float, bool, float]:
    """TOPP-RA on a cubic spline through the waypoints (velocity and acceleration limits only).

    Returns the duration, whether its samples stay inside the position limits, and its peak jerk relative
    to the jerk limit."""
    import toppra
    import toppra.algorithm
    import toppra.constraint

    logging.getLogger("toppra").setLevel(logging.ERROR)
    path = toppra.SplineInterpolator(np.linspace(0, 1, len(waypoints)), waypoints)
    velocity = np.stack([-IIWA_LIMITS.velocity, IIWA_LIMITS.velocity], axis=1)
    acceleration = np.stack([-IIWA_LIMITS.acceleration, IIWA_LIMITS.acceleration], axis=1)
    instance = toppra.algorithm.TOPPRA(
        [
            toppra.constraint.JointVelocityConstraint(velocity),
            toppra.constraint.JointAccelerationConstraint(acceleration),
        ],
        path,
        parametrizer="ParametrizeConstAccel",
    )
    trajectory = instance.compute_trajectory()
    times = np.linspace(0, trajectory.duration, 5000)
    q, qdd = trajectory(times), trajectory(times, 2)
    inside = bool(np.all((q >= IIWA.lower - 1e-9) & (q <= IIWA.upper + 1e-9)))
    jerk = np.abs(np.diff(qdd, axis=0) / np.diff(times)[:, None]).max(axis=0) / IIWA_LIMITS.jerk
    return float(trajectory.duration), inside, float(jerk.max())


def waypoint_problems(count: int, problems: int) -> list[np.ndarray]:
    """``problems`` random sets of ``count`` iiwa14 waypoints inside the limits (fixed seed per count)."""
    rng = np.random.default_rng(SEED + count)
    return [rng.uniform(IIWA.lower, IIWA.upper, size=(count, 7)) for _ in range(problems)]


def _cpu(call):  # type: ignore[no-untyped-def]
    start = time.process_time()
    result = call()
    return result, time.process_time() - start


def waypoint_rows(problems: int = 50, problems_10: int | None = None) -> list[Row]:
    """Swivel's planner and the one before issue 16, each against the collocation reference, on ``problems``
    5-waypoint and ``problems_10`` (default the same) 10-waypoint problems."""
    rows: list[Row] = []
    spread = "{:.4f} median, {:.4f} max"
    for count, size in ((5, problems), (10, problems if problems_10 is None else problems_10)):
        ratios: dict[str, list[float]] = {"new": [], "old": []}
        cpu: dict[str, list[float]] = {"new": [], "old": []}
        for waypoints in waypoint_problems(count, size):
            reference = waypoint_reference(waypoints, IIWA_LIMITS)
            for name, planner in (("new", plan_waypoints), ("old", old_waypoints.plan_waypoints)):
                trajectory, seconds = _cpu(lambda planner=planner, w=waypoints: planner(w, IIWA_LIMITS))
                sample_joint_trajectory(trajectory, 1000.0)  # raises if any sample leaves a limit
                ratios[name].append(trajectory.duration / reference)
                cpu[name].append(seconds)
        new, old = np.array(ratios["new"]), np.array(ratios["old"])
        rows += [
            (
                f"{size} x {count} waypoints, iiwa14: Swivel",
                f"{np.median(cpu['new']) * 1e3:.2f} ms CPU",
                "duration / time-optimal " + spread.format(np.median(new), new.max()),
                f"{100 * np.mean(new <= 1.02):.0f}% within 1.02x (worst: problem {int(np.argmax(new))}); every sample "
                "within limits (1 kHz check)",
            ),
            (
                "  before issue 16 (7-DOF coordinate descent)",
                f"{np.median(cpu['old']) * 1e3:.2f} ms CPU",
                spread.format(np.median(old), old.max()),
                f"speed-up {np.median(cpu['old']) / np.median(cpu['new']):.1f}x (median CPU)",
            ),
        ]
    return rows


def toppra_rows(problems: int = 50) -> list[Row]:
    """TOPP-RA on a cubic spline through the same 5-waypoint problems (velocity and acceleration only)."""
    topp, inside, jerk = [], [], []
    for waypoints in waypoint_problems(5, problems):
        duration, within, peak = _toppra_duration(waypoints)
        topp.append(duration / waypoint_reference(waypoints, IIWA_LIMITS))
        inside.append(within)
        jerk.append(peak)
    ratio = np.array(topp)
    return [
        (
            "  TOPP-RA, cubic spline (v, a only), 5 waypoints",
            "",
            f"duration / time-optimal {np.median(ratio):.3f} median ({ratio.min():.3f} .. {ratio.max():.3f})",
            f"{100 * (1 - np.mean(inside)):.0f}% leave position limits, jerk up to "
            f"{np.median(jerk):.0f}x limit (median)",
        )
    ]


def point_to_point_rows(problems: int = 2000) -> list[Row]:
    rng = np.random.default_rng(SEED + 1)
    pairs = rng.uniform(IIWA.lower, IIWA.upper, size=(problems, 2, 7))
    otg, given, output = ruckig.Ruckig(7), ruckig.InputParameter(7), ruckig.Trajectory(7)
    given.max_velocity = IIWA_LIMITS.velocity.tolist()
    given.max_acceleration = IIWA_LIMITS.acceleration.tolist()
    given.max_jerk = IIWA_LIMITS.jerk.tolist()

    def raw(pair: np.ndarray, rate: float | None) -> None:
        given.current_position, given.target_position = pair[0].tolist(), pair[1].tolist()
        otg.calculate(given, output)
        if rate is not None:
            for t in np.arange(0, output.duration, 1 / rate):
                output.at_time(t)

    def ours(pair: np.ndarray, rate: float | None) -> None:
        trajectory = plan_waypoints(pair, IIWA_LIMITS)
        if rate is not None:
            sample_joint_trajectory(trajectory, rate)

    ours(pairs[0], 100.0)  # compile the sampling kernel outside the timing
    rows: list[Row] = []
    for rate, label in ((None, "plan only"), (100.0, "plan + samples at 100 Hz"), (1000.0, "plan + 1 kHz")):
        count = problems if rate is None else problems // 10
        timings = {}
        for name, call in (("raw", raw), ("ours", ours)):
            start = time.perf_counter()
            for pair in pairs[:count]:
                call(pair, rate)
            timings[name] = (time.perf_counter() - start) / count
        rows.append(
            (
                f"point to point, {label}",
                f"{timings['ours'] * 1e6:.1f} us",
                f"raw ruckig {timings['raw'] * 1e6:.1f} us",
                f"overhead ratio {timings['ours'] / timings['raw']:.2f}",
            )
        )
    return rows


# Issue 16's crawl case was measured on the built-in human arm before issue 13 changed its conventions and
# limits: the seed chain with those limits reproduces it (its postures are in that convention).
OLD_HUMAN_LIMITS_DEG = [(-40, 130), (0, 180), (-90, 160), (0, 150), (-80, 80), (-70, 80), (-30, 30)]
HUMAN = load_model({"id": "human-arm-seed", "limits": np.radians(OLD_HUMAN_LIMITS_DEG).tolist()})
HUMAN_LIMITS = limits_for(HUMAN, [2.0] * 7, [10.0] * 7, [100.0] * 7)
CRAWL_Q0 = np.radians([30, 60, 20, 70, 0, 10, 0])
HAND_SPEED = 0.5  # [m/s]
REFUSED: list[np.ndarray] = []  # lines skipped because a planner's final limit check refused them


def crawl_case() -> np.ndarray:
    """Issue 16's crawl case on the human arm: a 0.22 m line with 34 degrees of re-orientation."""
    start = forward_kinematics(HUMAN, CRAWL_Q0).pose[0]
    end = start.copy()
    end[:3, 3] += 0.22 * np.array([0.0, 0.2, -0.09]) / np.linalg.norm([0.0, 0.2, -0.09])
    end[:3, :3] = Rotation.from_rotvec(np.radians(34) * np.array([0.0, 0.0, 1.0])).as_matrix() @ end[:3, :3]
    return np.stack([start, end])


def random_lines(count: int) -> list[tuple[np.ndarray, np.ndarray]]:
    """``count`` followable lines (0.1-0.25 m, up to 0.5 rad of re-orientation) from random human-arm postures."""
    rng = np.random.default_rng(SEED + 2)
    span = HUMAN.upper - HUMAN.lower
    lines: list[tuple[np.ndarray, np.ndarray]] = []
    for _ in range(20 * count):
        if len(lines) == count:
            break
        q0 = rng.uniform(HUMAN.lower + 0.15 * span, HUMAN.upper - 0.15 * span)
        start = forward_kinematics(HUMAN, q0).pose[0]
        end = start.copy()
        direction = rng.normal(size=3)
        end[:3, 3] += rng.uniform(0.1, 0.25) * direction / np.linalg.norm(direction)
        rotation = Rotation.from_rotvec(rng.uniform(0, 0.5) * Rotation.random(random_state=rng).as_rotvec())
        end[:3, :3] = rotation.as_matrix() @ end[:3, :3]
        poses = np.stack([start, end])
        speed = CartesianLimits(speed=HAND_SPEED)
        try:
            old_cartesian.plan_cartesian(HUMAN, poses, HUMAN_LIMITS, q0=q0, cartesian_limits=speed)
            plan_cartesian(HUMAN, poses, HUMAN_LIMITS, q0=q0, cartesian_limits=speed)
        except PathError:
            continue
        except TrajectoryLimitError:  # a known gap: see the README (positions between grid points)
            REFUSED.append(poses)
            continue
        lines.append((poses, q0))
    return lines


def _cartesian_case(poses: np.ndarray, q0: np.ndarray, speed: float | None) -> dict[str, float]:
    new, new_cpu = _cpu(
        lambda: plan_cartesian(HUMAN, poses, HUMAN_LIMITS, q0=q0, cartesian_limits=CartesianLimits(speed=speed))
    )
    old, old_cpu = _cpu(
        lambda: old_cartesian.plan_cartesian(
            HUMAN, poses, HUMAN_LIMITS, q0=q0, cartesian_limits=old_cartesian.CartesianLimits(speed=speed)
        )
    )
    key = ["cartesian", np.round(poses, 12).tolist(), q0.tolist(), speed, REFERENCE_NODES, "converged"]
    colloc = cached(key, lambda: cartesian_reference(HUMAN, poses, HUMAN_LIMITS, q0, speed, PhiPolicy()))
    topp = cached(
        [*key, "toppra"], lambda: cartesian_reference(HUMAN, poses, HUMAN_LIMITS, q0, speed, PhiPolicy(), toppra=True)
    )
    return {"new": new.duration, "old": old.duration, "ref": colloc, "topp": topp, "cpu": new_cpu, "old_cpu": old_cpu}


def cartesian_optimality_rows(lines: int = 20) -> list[Row]:
    """The crawl case and random lines: duration / the reference, new planner and the one before issue 16."""
    crawl = _cartesian_case(crawl_case(), CRAWL_Q0, HAND_SPEED)
    rows: list[Row] = [
        (
            "Cartesian crawl case (0.22 m, 34 deg; 2 rad/s, 10, 100; 0.5 m/s)",
            f"{crawl['cpu'] * 1e3:.0f} ms CPU (before: {crawl['old_cpu'] * 1e3:.0f})",
            f"{crawl['new']:.3f} s = {crawl['new'] / crawl['ref']:.3f}x reference {crawl['ref']:.3f} s",
            f"before issue 16: {crawl['old']:.3f} s = {crawl['old'] / crawl['ref']:.2f}x; TOPP-RA v/a bound "
            f"{crawl['topp']:.3f} s",
        )
    ]
    cases = []
    for poses, q0 in random_lines(lines):
        try:
            cases.append(_cartesian_case(poses, q0, HAND_SPEED))
        except (TrajectoryLimitError, RuntimeError):  # a planner refused it, or the reference did not converge
            REFUSED.append(poses)
    new = np.array([c["new"] / c["ref"] for c in cases])
    old = np.array([c["old"] / c["ref"] for c in cases])
    lower = np.array([c["new"] / c["topp"] for c in cases])
    rows.append(
        (
            f"{len(cases)} random lines, human arm, same limits",
            f"{np.median([c['cpu'] for c in cases]) * 1e3:.0f} ms CPU median",
            f"duration / reference {np.median(new):.3f} median, {new.max():.3f} max",
            f"before issue 16: {np.median(old):.2f} median, {old.max():.2f} max; / TOPP-RA v/a bound "
            f"{np.median(lower):.2f} median; {int(np.sum(new > 1.1))} above 1.1x; {len(REFUSED)} lines skipped "
            "(final limit check refused)",
        )
    )
    return rows


def cartesian_rows() -> list[Row]:
    # The seed chain with the built-in arm's limits before issue 13 (these postures are in its convention).
    arm = HUMAN
    limits = limits_for(arm, [3.0] * 7, [20.0] * 7, [200.0] * 7)
    # Two postures whose hand positions are 1.11 m apart; the line is cut to 1 m from the first.
    q_start = np.array([1.11, 0.869, -1.266, 0.875, -0.671, -0.346, -0.031])
    q_end = np.array([-0.26, 2.097, 0.464, 0.828, 0.935, -0.56, -0.233])
    start, end = forward_kinematics(arm, np.stack([q_start, q_end])).pose
    end = end.copy()
    end[:3, 3] = start[:3, 3] + (end[:3, 3] - start[:3, 3]) / np.linalg.norm(end[:3, 3] - start[:3, 3])
    timings, trajectory = [], None
    for _ in range(3):
        begin = time.perf_counter()
        trajectory = plan_cartesian(
            arm, np.stack([start, end]), limits, phi_policy=PhiPolicy("max_margin"), q0=q_start, sample_rate=1000.0
        )
        timings.append(time.perf_counter() - begin)
    assert trajectory is not None
    error = np.abs(forward_kinematics(arm, trajectory.samples.q).pose[:, :3, 3] - trajectory.hand_poses[:, :3, 3])
    return [
        (
            "Cartesian 1 m line, human-arm-seed (pre-issue-13 limits), 1 kHz",
            f"{np.median(timings) * 1e3:.0f} ms",
            f"{trajectory.samples.t.size} samples, {trajectory.duration:.2f} s motion",
            f"max_margin phi; hand off path {error.max():.1e} m",
        )
    ]

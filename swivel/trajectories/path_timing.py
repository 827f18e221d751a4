"""Time-optimal jerk-limited timing s(t) of a joint path q(s), by direct collocation (CasADi + IPOPT).

Along the path qd = q' sd, qdd = q'' sd^2 + q' sdd and qddd = q''' sd^3 + 3 q'' sd sdd + q' sddd. The path
parameter s [m] moves with piecewise-constant jerk u_k over NODES intervals whose end points are fixed in s
(so q', q'', q''' are known numbers there) and whose durations h_k are free; the node states (sd, sdd)
obey the exact constant-jerk integration; every joint's velocity, acceleration and jerk (with the jerk on
both sides of a node) and the hand speed and acceleration are bounded at every node; minimise sum h_k.
The limits then hold at the nodes; in between, the caller measures the motion densely and stretches it in
time by the smallest factor that brings it inside (time scaling divides every joint's velocity by k, its
acceleration by k^2, its jerk by k^3), so the result never leaves the limits. A conservative 1-D ruckig motion
with constant bounds (the earlier method, one section at a time) is the start of the solve and the fallback
should IPOPT fail.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np

from swivel.deadline import Deadline
from swivel.errors import InvalidInputError
from swivel.kinematics.rotations import FloatArray
from swivel.trajectories.limits import KinematicLimits
from swivel.trajectories.segments import SegmentPlanner

NODES = 120  # collocation intervals per section
SOLVER_TIME = 5.0  # [s] IPOPT's CPU budget per section (less when a deadline is nearer)


@dataclass(frozen=True)
class PathDerivatives:
    """q(s) of one section, sampled on a grid: s (G,), q', q'', q''' (G, dof), hand p', p'' (G, 3)."""

    s: FloatArray
    d1: FloatArray
    d2: FloatArray
    d3: FloatArray
    hand1: FloatArray
    hand2: FloatArray

    def at(self, s: FloatArray) -> tuple[FloatArray, ...]:
        """(q', q'', q''', p', p'') at ``s``, linearly interpolated."""
        return tuple(
            np.stack([np.interp(s, self.s, values[:, j]) for j in range(values.shape[1])], axis=1)
            for values in (self.d1, self.d2, self.d3, self.hand1, self.hand2)
        )


@dataclass(frozen=True)
class PathTiming:
    """s(t) from rest at s = 0 to rest at s = length: constant jerk ``jerk[k]`` from node time ``starts[k]``
    with node state ``state[k]`` (s, sd, sdd); ``stretch`` >= 1 slows it down uniformly."""

    starts: FloatArray
    state: FloatArray
    jerk: FloatArray
    stretch: float = 1.0

    @property
    def duration(self) -> float:
        return float(self.starts[-1] * self.stretch)

    def slowed(self, factor: float) -> PathTiming:
        return PathTiming(self.starts, self.state, self.jerk, self.stretch * factor)

    def at(self, times: FloatArray) -> FloatArray:
        """(s, sd, sdd, sddd) at ``times`` [s], shape (K, 4)."""
        tau = np.asarray(times, dtype=float) / self.stretch
        k = np.clip(np.searchsorted(self.starts, tau, side="right") - 1, 0, self.jerk.size - 1)
        dt = tau - self.starts[k]
        s, sd, sdd = self.state[k].T
        u = self.jerk[k]
        k2, k3 = self.stretch**2, self.stretch**3
        return np.stack(
            [
                s + dt * (sd + dt * (sdd / 2 + dt * u / 6)),
                (sd + dt * (sdd + dt * u / 2)) / self.stretch,
                (sdd + dt * u) / k2,
                u / k3,
            ],
            axis=1,
        )


def _integrate(h: FloatArray, u: FloatArray) -> FloatArray:
    """Node states (N+1, 3) of constant jerk u over durations h from rest at 0."""
    state = np.zeros((h.size + 1, 3))
    for k, (dt, jerk) in enumerate(zip(h, u, strict=True)):
        s, sd, sdd = state[k]
        state[k + 1] = (
            s + dt * sd + dt**2 * sdd / 2 + dt**3 * jerk / 6,
            sd + dt * sdd + dt**2 * jerk / 2,
            sdd + dt * jerk,
        )
    return state


def _land_exactly(h: FloatArray, u: FloatArray, length: float) -> FloatArray:
    """The smallest change of u that makes the motion end exactly at rest at ``length`` (the end state is
    linear in u for fixed h)."""
    effect = np.zeros((3, h.size))
    for k in range(h.size):
        unit = np.zeros(h.size)
        unit[k] = 1.0
        effect[:, k] = _integrate(h, unit)[-1]
    miss = np.array([length, 0.0, 0.0]) - _integrate(h, u)[-1]
    return np.asarray(u + effect.T @ np.linalg.lstsq(effect @ effect.T, miss, rcond=None)[0], dtype=float)


def speed_bounds(
    d1: FloatArray, d2: FloatArray, d3: FloatArray, velocity: FloatArray, acceleration: FloatArray, jerk: FloatArray
) -> tuple[float, float, float]:
    """Constant bounds (sd, sdd, sddd) keeping every coordinate with derivative bounds d1, d2, d3 along s
    inside its velocity, acceleration and jerk (half of the acceleration and a quarter of the jerk kept for
    the curvature terms): conservative, used for the start of the solve."""
    with np.errstate(divide="ignore", invalid="ignore"):
        speed = np.min(np.concatenate([velocity / d1, np.sqrt(0.5 * acceleration / d2), np.cbrt(0.25 * jerk / d3)]))
        accel = np.min(np.concatenate([(acceleration - d2 * speed**2) / d1, 0.25 * jerk / (3 * d2 * speed)]))
        jerk_s = np.min((jerk - d3 * speed**3 - 3 * d2 * speed * accel) / d1)
    bounds = (float(speed), float(accel), float(jerk_s))
    if not all(np.isfinite(b) and b > 0 for b in bounds):
        raise InvalidInputError("the path does not move the arm: no finite path-speed bound")
    return bounds


def conservative_timing(path: PathDerivatives, limits: KinematicLimits, speed: float | None) -> PathTiming:
    """One rest-to-rest ruckig motion of s with constant bounds valid over the whole section, as nodes."""
    d1, d2, d3 = (1.01 * np.abs(d).max(axis=0) for d in (path.d1, path.d2, path.d3))
    velocity, acceleration, jerk = limits.velocity, limits.acceleration, limits.jerk
    if speed is not None:
        d1, d2, d3 = (
            np.append(d1, 1.01 * np.linalg.norm(path.hand1, axis=1).max()),
            np.append(d2, 0.0),
            np.append(d3, 0.0),
        )
        velocity, acceleration, jerk = (
            np.append(velocity, speed),
            np.append(acceleration, np.inf),
            np.append(jerk, np.inf),
        )
    sd, sdd, sddd = speed_bounds(d1, d2, d3, velocity, acceleration, jerk)
    length = float(path.s[-1] - path.s[0])
    one = KinematicLimits(np.zeros(1), np.array([length]), np.array([sd]), np.array([sdd]), np.array([sddd]), ("s",))
    segment = SegmentPlanner(one).segment((np.zeros(1),) * 3, (np.array([length]), np.zeros(1), np.zeros(1)))
    starts = segment.phase_start[0]
    keep = np.concatenate([[True], np.diff(starts) > 0])  # drop empty phases
    starts = np.append(starts[keep], segment.duration)
    state = np.stack([segment.position[0], segment.velocity[0], segment.acceleration[0]], axis=1)[keep]
    state = np.vstack([state, [length, 0.0, 0.0]])
    return PathTiming(starts, state, segment.jerk[0][keep])


def _resampled(timing: PathTiming, s_nodes: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Durations between the instants ``timing`` passes ``s_nodes`` and its states there (start values)."""
    fine = np.linspace(0.0, timing.duration, 20 * s_nodes.size)
    values = timing.at(fine)
    times = np.interp(s_nodes, np.maximum.accumulate(values[:, 0]), fine)
    times[0], times[-1] = 0.0, timing.duration
    return np.diff(times), timing.at(times)


def optimal_timing(
    path: PathDerivatives,
    limits: KinematicLimits,
    speed: float | None = None,
    hand_acceleration: float | None = None,
    nodes: int = NODES,
    deadline: Deadline | None = None,
    solver_time: float = SOLVER_TIME,
) -> PathTiming:
    """The collocation's time-optimal s(t) (limits met at its nodes); the conservative motion if it fails.

    Raises:
        DeadlineExceeded: ``deadline`` expired.
    """
    if deadline is not None:
        deadline.check()
    start = conservative_timing(path, limits, speed)
    s_nodes = np.linspace(path.s[0], path.s[-1], nodes + 1)
    length = float(s_nodes[-1] - s_nodes[0])
    h0, state0 = _resampled(start, s_nodes - s_nodes[0])
    h0 = np.maximum(h0, 1e-6)
    d1, d2, d3, p1, p2 = path.at(s_nodes)
    opti = ca.Opti()
    h, sd, sdd, u = opti.variable(nodes), opti.variable(nodes + 1), opti.variable(nodes + 1), opti.variable(nodes)
    step = np.diff(s_nodes)
    opti.subject_to(h * sd[:-1] + h**2 / 2 * sdd[:-1] + h**3 / 6 * u == ca.DM(step))
    opti.subject_to(sd[1:] == sd[:-1] + h * sdd[:-1] + h**2 / 2 * u)
    opti.subject_to(sdd[1:] == sdd[:-1] + h * u)
    for x in (sd, sdd):
        opti.subject_to(x[0] == 0)
        opti.subject_to(x[nodes] == 0)
    with np.errstate(divide="ignore"):
        top = np.min(limits.velocity / np.abs(d1), axis=1)
        if speed is not None:
            top = np.minimum(top, speed / np.linalg.norm(p1, axis=1))
    opti.subject_to(opti.bounded(0, sd, np.minimum(top, 1e6)))
    opti.subject_to(h >= 1e-6)
    u_before, u_after = ca.vertcat(0, u), ca.vertcat(u, 0)
    for j in range(limits.dof):
        acc = d2[:, j] * sd**2 + d1[:, j] * sdd
        opti.subject_to(opti.bounded(-limits.acceleration[j], acc, limits.acceleration[j]))
        curvature = d3[:, j] * sd**3 + 3 * d2[:, j] * sd * sdd
        for jerk_s in (u_before, u_after):
            opti.subject_to(opti.bounded(-limits.jerk[j], curvature + d1[:, j] * jerk_s, limits.jerk[j]))
    if hand_acceleration is not None:
        hand = [ca.DM(p2[:, i]) * sd**2 + ca.DM(p1[:, i]) * sdd for i in range(3)]
        opti.subject_to(hand[0] ** 2 + hand[1] ** 2 + hand[2] ** 2 <= hand_acceleration**2)
    opti.minimize(ca.sum1(h))
    opti.set_initial(h, h0)
    opti.set_initial(sd, state0[:, 1])
    opti.set_initial(sdd, state0[:, 2])
    opti.set_initial(u, np.diff(state0[:, 2]) / h0)
    budget = solver_time if deadline is None else max(min(solver_time, deadline.remaining()), 1e-3)
    options: dict[str, Any] = {"print_level": 0, "sb": "yes", "max_cpu_time": budget, "tol": 1e-8, "max_iter": 500}
    opti.solver("ipopt", {"print_time": False, "expand": True}, options)
    try:
        solution = opti.solve()
        durations, jerk = np.asarray(solution.value(h)).ravel(), np.asarray(solution.value(u)).ravel()
    except RuntimeError:
        if deadline is not None:
            deadline.check()
        return start
    if not (np.all(np.isfinite(durations)) and np.all(durations > 0)):
        return start
    jerk = _land_exactly(durations, jerk, length)
    state = _integrate(durations, jerk)
    state[:, 0] += s_nodes[0]
    return PathTiming(np.concatenate([[0.0], np.cumsum(durations)]), state, jerk)


def limit_excess(
    path: PathDerivatives,
    timing: PathTiming,
    limits: KinematicLimits,
    speed: float | None = None,
    hand_acceleration: float | None = None,
    samples: int = 20_000,
) -> float:
    """The smallest time stretch (>= 1) that brings ``timing`` inside every limit on a dense time grid and at
    the instants it passes each grid point of ``path`` (between those the derivatives are interpolated)."""
    times = np.union1d(np.linspace(0.0, timing.duration, samples), timing.starts * timing.stretch)
    passing = np.maximum.accumulate(timing.at(times)[:, 0])  # and the instants s passes each grid point
    times = np.union1d(times, np.interp(path.s, passing, times))
    s, sd, sdd, sddd = timing.at(times).T
    d1, d2, d3, p1, p2 = path.at(np.clip(s, path.s[0], path.s[-1]))
    sd, sdd, sddd = sd[:, None], sdd[:, None], sddd[:, None]
    ratios = [
        np.abs(d1 * sd).max(axis=0) / limits.velocity,
        np.sqrt(np.abs(d2 * sd**2 + d1 * sdd).max(axis=0) / limits.acceleration),
        np.cbrt(np.abs(d3 * sd**3 + 3 * d2 * sd * sdd + d1 * sddd).max(axis=0) / limits.jerk),
    ]
    # The samples' qdd interpolates q'' and q' linearly between grid points: its time derivative uses their
    # slopes in the cell (on both sides of a grid point), which differ from q''' where the path turns
    # sharply (next to a wrist gimbal); bound that jerk too.
    width = np.diff(path.s)[:, None]
    slope1, slope2 = np.diff(path.d1, axis=0) / width, np.diff(path.d2, axis=0) / width
    for side in ("left", "right"):
        cell = np.clip(np.searchsorted(path.s, s, side=side) - 1, 0, width.size - 1)
        jerk = slope2[cell] * sd**3 + (2 * d2 + slope1[cell]) * sd * sdd + d1 * sddd
        ratios.append(np.cbrt(np.abs(jerk).max(axis=0) / limits.jerk))
    if speed is not None:
        ratios.append(np.array([np.linalg.norm(p1 * sd, axis=1).max() / speed]))
    if hand_acceleration is not None:
        ratios.append(np.sqrt([np.linalg.norm(p2 * sd**2 + p1 * sdd, axis=1).max() / hand_acceleration]))
    return max(1.0, float(np.max(np.concatenate(ratios))))


@dataclass(frozen=True)
class PathMotion:
    """s(t) section after section, each from rest to rest (:mod:`swivel.trajectories.path_timing`)."""

    timings: tuple[PathTiming, ...]

    @property
    def ends(self) -> FloatArray:
        """Start time of each section [s], plus the end time."""
        return np.concatenate([[0.0], np.cumsum([t.duration for t in self.timings])])

    @property
    def duration(self) -> float:
        return float(self.ends[-1])

    def at(self, times: FloatArray) -> tuple[np.ndarray, FloatArray]:
        """Section index and (s, sd, sdd, sddd) as a (K, 4) array at ``times``."""
        ends = self.ends
        index = np.clip(np.searchsorted(ends, times, side="right") - 1, 0, len(self.timings) - 1)
        motion = np.zeros((times.size, 4))
        for i, timing in enumerate(self.timings):
            rows = index == i
            if rows.any():
                motion[rows] = timing.at(times[rows] - ends[i])
        return index, motion

    def times_at(self, s_targets: FloatArray) -> FloatArray:
        """Instants [s] at which the (monotone) motion passes ``s_targets``."""
        fine = np.linspace(0.0, self.duration, 50_001)
        s_fine = np.maximum.accumulate(self.at(fine)[1][:, 0])
        times = np.interp(s_targets, s_fine, fine)
        for _ in range(3):  # Newton on s(t) = target
            s, sd = self.at(times)[1][:, :2].T
            times = np.clip(
                times - np.where(sd > 1e-12, (s - s_targets) / np.maximum(sd, 1e-12), 0.0), 0, self.duration
            )
        return times

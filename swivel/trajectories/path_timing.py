"""Near time-optimal jerk-limited timing s(t) of a joint path q(s): sequential linear programmes (HiGHS).

Along the path qd = q' sd, qdd = q'' sd^2 + q' sdd and qddd = q''' sd^3 + 3 q'' sd sdd + q' sddd. In the
squared path speed x = sd^2 and a = sdd (dx/ds = 2 a) the velocity and acceleration bounds are linear
(TOPP-RA's observation), and the jerk is linear once sd is fixed: the profile on NODES intervals equally
spaced in s is the largest one (max sum x) of a few LPs, the jerk bounds of each taken with sd from the one
before. s(t) has constant jerk between the nodes. The limits hold at the nodes; in between, the caller
measures the motion densely and stretches it in time by the smallest factor that brings it inside (time
scaling divides every joint's velocity by k, its acceleration by k^2, its jerk by k^3), so the result never
leaves the limits. A conservative 1-D ruckig motion with constant bounds is the fallback should an LP fail.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import sparse
from scipy.optimize import linprog

from swivel.deadline import Deadline, check
from swivel.errors import InvalidInputError
from swivel.kinematics.rotations import FloatArray
from swivel.trajectories.limits import KinematicLimits
from swivel.trajectories.segments import SegmentPlanner

NODES = 100  # LP intervals per section
JERK_SWEEPS = 2  # LPs with the jerk bounds after the velocity-and-acceleration one (a third gains < 0.5%)
TRUST = 0.1  # a jerk sweep may raise sd by this fraction over the sweep before
LP_TIME = 5.0  # [s] HiGHS's budget per LP (less when a deadline is nearer)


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
    linear in u for fixed h: a unit jerk over interval k adds (h^3/6, h^2/2, h) there, carried over the time
    T after it as s += sd T + sdd T^2 / 2, sd += sdd T)."""
    after = np.concatenate([np.cumsum(h[::-1])[::-1][1:], [0.0]])
    effect = np.stack(
        [h**3 / 6 + h**2 / 2 * after + h * after**2 / 2, h**2 / 2 + h * after, h],
    )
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


def _squared_speed_caps(
    path: PathDerivatives, limits: KinematicLimits, speed: float | None, s_nodes: FloatArray, p1: FloatArray
) -> FloatArray:
    """Upper bounds of x = sd^2 at the nodes: every joint's velocity limit over the largest |q'| near the node,
    the hand speed over |p'|; 0 at both ends (at rest)."""
    with np.errstate(divide="ignore"):
        top = np.min((limits.velocity / _envelope(path.s, np.abs(path.d1), s_nodes)) ** 2, axis=1)
        if speed is not None:
            top = np.minimum(top, (speed / np.linalg.norm(p1, axis=1)) ** 2)
    top = np.minimum(top, 1e12)
    top[[0, -1]] = 0.0
    return np.asarray(top)


def _node_profile(
    path: PathDerivatives,
    limits: KinematicLimits,
    speed: float | None,
    hand_acceleration: float | None,
    nodes: int,
    deadline: Deadline | None,
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Node positions s_k, squared path speeds x_k = sd^2 and path accelerations a_k = sdd of the largest
    profile (max sum x) inside every joint's velocity, acceleration and jerk bound and the hand's bounds.

    A linear programme in (x, a) on nodes equally spaced in s: x_{k+1} - x_k = ds (a_k + a_{k+1}) (exact
    for a linear in s; the first and last intervals use the constant-jerk-from-rest relation x = 1.5 s a);
    velocity and hand speed bound x; the acceleration q'' x + q' a is linear; the jerk
    sd (q''' x + 3 q'' a + q' da/ds) is linear once sd is fixed, so the jerk sweeps take sd from the profile
    before (first the velocity-and-acceleration optimum, which lies above the jerk-limited one).
    """
    s_nodes = np.linspace(path.s[0], path.s[-1], nodes + 1)
    step = float(s_nodes[1] - s_nodes[0])
    middle = (s_nodes[1:] + s_nodes[:-1]) / 2
    d1, d2, _, p1, p2 = path.at(s_nodes)
    m1, m2, m3, _, _ = path.at(middle)
    count, width = nodes + 1, 2 * (nodes + 1)
    top = _squared_speed_caps(path, limits, speed, s_nodes, p1)
    x_of, a_of = np.arange(count), count + np.arange(count)  # variable columns
    equality, blocks, bounds = _static_rows(d1, d2, p1, p2, limits, hand_acceleration, step, x_of, a_of)
    objective = np.concatenate([-np.ones(count), np.zeros(count)])
    jerk = _jerk_rows(m1, m2, m3, x_of, a_of, step, width)
    # From rest with constant jerk j over ds: sdd reaches a = (6 ds j^2)^(1/3); the joints' jerk there is q' j
    # (sd is still 0), so the first and last intervals bound a exactly (a secant of a(s) would take half of j).
    with np.errstate(divide="ignore"):
        rest_jerk = [float(np.min(limits.jerk / np.abs(m1[k]))) for k in (0, -1)]
    rest_acceleration = [min(1e12, (6 * step * j**2) ** (1 / 3)) for j in rest_jerk]
    cap = top  # upper bound of x in this LP: the jerk bounds take sd at this cap, so they are never optimistic
    solution, x = np.zeros(width), None
    for sweep in range(1 + JERK_SWEEPS):
        check(deadline)
        sweep_blocks, sweep_bounds = list(blocks), list(bounds)
        if x is not None:  # trust region around the profile before: sd at most (1 + TRUST) times its sd
            cap = np.minimum(top, np.maximum(x * (1.0 if sweep == 1 else (1 + TRUST) ** 2), x + 1e-6 * x.max()))
            cap[[0, -1]] = 0.0
            middle_speed = np.sqrt(np.maximum((cap[:-1] + cap[1:]) / 2, 1e-12))
            jerk_bound = limits.jerk[None, :] / middle_speed[:, None]
            jerk_bound[[0, -1]] = 1e30  # the rest intervals: bounded exactly below
            jerk_bound = jerk_bound.ravel()
            sweep_blocks += [jerk, -jerk]
            sweep_bounds += [jerk_bound, jerk_bound]
            # time is the sum of ds / sd: its gradient in x, -x^(-3/2) / 2, weighs the slow places most
            weight = np.maximum(x, 1e-3 * x.max()) ** -1.5
            objective = np.concatenate([-weight / weight.max(), np.zeros(count)])
        variable_bounds = [(0.0, float(c)) for c in cap] + [(None, None)] * count
        variable_bounds[a_of[0]] = variable_bounds[a_of[-1]] = (0.0, 0.0)
        if x is not None:
            variable_bounds[a_of[1]] = (None, rest_acceleration[0])
            variable_bounds[a_of[-2]] = (-rest_acceleration[1], None)
        result = linprog(
            objective,
            A_ub=sparse.vstack(sweep_blocks, format="csr"),
            b_ub=np.concatenate(sweep_bounds),
            A_eq=equality,
            b_eq=np.zeros(nodes),
            bounds=variable_bounds,
            method="highs",
            options={"time_limit": _time_limit(deadline)},
        )
        if result.status != 0:
            check(deadline)
            if sweep >= 2:  # the trust region left the jerk-feasible set: keep the last profile
                break
            raise _NoProfile(str(result.message))
        solution = result.x
        x = np.maximum(solution[:count], 0.0)
        if not x.max() > 0:  # e.g. a hand acceleration bound of 5e-324 m/s^2
            raise InvalidInputError("the limits admit no motion along this path (a bound is too small)")
    assert x is not None
    return s_nodes, x, solution[count:]


def _static_rows(
    d1: FloatArray,
    d2: FloatArray,
    p1: FloatArray,
    p2: FloatArray,
    limits: KinematicLimits,
    hand_acceleration: float | None,
    step: float,
    x_of: np.ndarray,
    a_of: np.ndarray,
) -> tuple[sparse.csr_matrix, list[sparse.csr_matrix], list[FloatArray]]:
    """The x-a relation per interval (equalities) and the joints' (and hand's) acceleration rows at the nodes."""
    count, dof = d1.shape
    nodes, width = count - 1, 2 * count
    own, other = np.full(nodes, step), np.full(nodes, step)
    own[0], other[0] = 0.0, 1.5 * step  # x_1 = 1.5 ds a_1 from rest
    own[-1], other[-1] = 1.5 * step, 0.0  # x_{N-1} = -1.5 ds a_{N-1} to rest
    rows = np.arange(nodes)
    equality = sparse.csr_matrix(
        (
            np.concatenate([np.ones(nodes), -np.ones(nodes), -own, -other]),
            (np.tile(rows, 4), np.concatenate([x_of[1:], x_of[:-1], a_of[:-1], a_of[1:]])),
        ),
        shape=(nodes, width),
    )
    node = np.repeat(np.arange(count), dof)
    acc = sparse.csr_matrix(
        (
            np.concatenate([d2.ravel(), d1.ravel()]),
            (np.tile(np.arange(count * dof), 2), np.concatenate([x_of[node], a_of[node]])),
        ),
        shape=(count * dof, width),
    )
    acc_bound = np.tile(limits.acceleration, count)
    blocks, bounds = [acc, -acc], [acc_bound, acc_bound]
    if hand_acceleration is not None:
        hand = _hand_rows(p1, p2, x_of, a_of, width)
        blocks.append(hand)
        bounds.append(np.full(hand.shape[0], hand_acceleration))
    return equality, blocks, bounds


def _envelope(s: FloatArray, values: FloatArray, s_nodes: FloatArray) -> FloatArray:
    """Per node, the largest of ``values`` (G, n) on the grid between its two neighbouring nodes (a sharp turn
    of the joint path, next to a wrist gimbal, peaks between nodes)."""
    edges = np.searchsorted(s, s_nodes)
    low = edges[np.maximum(np.arange(edges.size) - 1, 0)]
    high = np.maximum(edges[np.minimum(np.arange(edges.size) + 1, edges.size - 1)], low + 1)
    return np.array([values[lo : hi + 1].max(axis=0) for lo, hi in zip(low, high, strict=True)])


class _NoProfile(Exception):
    """The LP found no profile (numerical trouble): the caller falls back to the conservative motion."""


def _time_limit(deadline: Deadline | None) -> float:
    return LP_TIME if deadline is None else max(1e-3, min(LP_TIME, deadline.remaining()))


def _jerk_rows(
    m1: FloatArray, m2: FloatArray, m3: FloatArray, x_of: np.ndarray, a_of: np.ndarray, step: float, width: int
) -> sparse.csr_matrix:
    """q''' x_m + 3 q'' a_m + q' (a_{k+1} - a_k) / ds per interval k and joint (x_m, a_m: the mean of its ends)."""
    nodes, dof = m1.shape
    k = np.repeat(np.arange(nodes), dof)
    d1, d2, d3 = m1.ravel(), m2.ravel(), m3.ravel()
    values = [d3 / 2, d3 / 2, 1.5 * d2 - d1 / step, 1.5 * d2 + d1 / step]
    columns = [x_of[k], x_of[k + 1], a_of[k], a_of[k + 1]]
    return sparse.csr_matrix(
        (np.concatenate(values), (np.tile(np.arange(nodes * dof), 4), np.concatenate(columns))),
        shape=(nodes * dof, width),
    )


def _hand_rows(p1: FloatArray, p2: FloatArray, x_of: np.ndarray, a_of: np.ndarray, width: int) -> sparse.csr_matrix:
    """e . (p'' x + p' a) for 26 directions e at each node: a polyhedron around the hand-acceleration ball
    (its corners reach 1.1x the bound; the dense check stretches what passes it)."""
    grid = np.array([[i, j, k] for i in (-1, 0, 1) for j in (-1, 0, 1) for k in (-1, 0, 1) if (i, j, k) != (0, 0, 0)])
    directions = grid / np.linalg.norm(grid, axis=1, keepdims=True)
    count = p1.shape[0]
    node = np.repeat(np.arange(count), len(directions))
    return sparse.csr_matrix(
        (
            np.concatenate([(p2 @ directions.T).ravel(), (p1 @ directions.T).ravel()]),
            (np.tile(np.arange(node.size), 2), np.concatenate([x_of[node], a_of[node]])),
        ),
        shape=(node.size, width),
    )


def _constant_jerk_steps(step: FloatArray, x: FloatArray, acceleration: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Durations and jerks of constant-jerk intervals from rest through the nodes: each h from
    ds = h sd + h^2 (2 sdd + a_{k+1}) / 6 (the profile's s and sdd met at its end, from the integrated sd)."""
    h, jerk = np.empty(step.size), np.empty(step.size)
    speed, start_acc = 0.0, 0.0
    for k in range(step.size):
        end_acc = float(acceleration[k + 1])
        c1, c2 = speed, (2 * start_acc + end_acc) / 6
        root = float("nan")
        disc = c1 * c1 + 4 * c2 * float(step[k])
        if disc >= 0 and c1 + np.sqrt(disc) > 0:
            root = 2 * float(step[k]) / (c1 + np.sqrt(disc))  # the positive root, stably
        if not root > 0:  # the profile's own mean speed over the interval
            root = 2 * float(step[k]) / max(float(np.sqrt(x[k]) + np.sqrt(x[k + 1])), 1e-300)
        h[k], jerk[k] = root, (end_acc - start_acc) / root
        speed += root * (start_acc + end_acc) / 2
        start_acc = end_acc
    return h, jerk


def _timing_from_profile(s_nodes: FloatArray, x: FloatArray, acceleration: FloatArray) -> PathTiming:
    """Constant jerk between the nodes, built from rest forwards up to the fastest node and from rest
    backwards (the time-reversed motion) after it, so that the small drift of the integrated sd against the
    profile's meets in the cruise, not at a rest end; then landed exactly at rest."""
    step = np.diff(s_nodes)
    middle = int(np.clip(np.argmax(x), 1, step.size - 1))
    h_in, jerk_in = _constant_jerk_steps(step[:middle], x[: middle + 1], acceleration[: middle + 1])
    h_out, jerk_out = _constant_jerk_steps(step[middle:][::-1], x[middle:][::-1], -acceleration[middle:][::-1])
    h = np.concatenate([h_in, h_out[::-1]])
    jerk = np.concatenate([jerk_in, jerk_out[::-1]])
    if not (np.all(np.isfinite(h) & (h > 0)) and np.all(np.isfinite(jerk))):
        raise _NoProfile("the profile does not move")
    jerk = _land_exactly(h, jerk, float(s_nodes[-1] - s_nodes[0]))
    state = _integrate(h, jerk)
    state[:, 0] += s_nodes[0]
    return PathTiming(np.concatenate([[0.0], np.cumsum(h)]), state, jerk)


def optimal_timing(
    path: PathDerivatives,
    limits: KinematicLimits,
    speed: float | None = None,
    hand_acceleration: float | None = None,
    nodes: int = NODES,
    deadline: Deadline | None = None,
) -> PathTiming:
    """The near time-optimal jerk-limited s(t) of the sequential LPs (limits met at their nodes: the caller
    checks densely and stretches), or the conservative motion if the LPs find none.

    Raises:
        DeadlineExceeded: ``deadline`` expired.
    """
    check(deadline)
    try:
        return _timing_from_profile(*_node_profile(path, limits, speed, hand_acceleration, nodes, deadline))
    except _NoProfile:
        return conservative_timing(path, limits, speed)

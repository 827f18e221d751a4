"""Compiled sampling of constant-jerk phase profiles (numba): one pass over samples and joints."""

import math

from numba import njit


@njit(cache=True, nogil=True)
def evaluate_phases(phase_start, jerk, position, velocity, acceleration, times, q, qd, qdd, qddd):
    """Fill q, qd, qdd, qddd (K, dof) at ``times`` (K,) from per-joint phases (dof, phases): the last phase
    whose start is <= t (so zero-length phases are skipped), extrapolated within it."""
    dof = jerk.shape[0]
    for k in range(times.shape[0]):
        t = times[k]
        for joint in range(dof):
            phase = 0
            for candidate in range(1, phase_start.shape[1]):
                if phase_start[joint, candidate] <= t:
                    phase = candidate
            tau = t - phase_start[joint, phase]
            j = jerk[joint, phase]
            a0 = acceleration[joint, phase]
            v0 = velocity[joint, phase]
            qddd[k, joint] = j
            qdd[k, joint] = a0 + j * tau
            qd[k, joint] = v0 + tau * (a0 + tau * j / 2.0)
            q[k, joint] = position[joint, phase] + tau * (v0 + tau * (a0 / 2.0 + tau * j / 6.0))


@njit(cache=True, nogil=True)
def position_range_phases(phase_start, durations, jerk, position, velocity, acceleration, end, low, high):
    """Fill low, high (dof,) with each joint's extreme positions: phase starts, ``end`` and every turning
    point (velocity zero) strictly inside a phase."""
    dof = jerk.shape[0]
    for joint in range(dof):
        lo = min(end[joint], position[joint, 0])
        hi = max(end[joint], position[joint, 0])
        for k in range(jerk.shape[1]):
            p0 = position[joint, k]
            lo = min(lo, p0)
            hi = max(hi, p0)
            duration = durations[joint, k]
            if duration <= 0.0:
                continue
            j = jerk[joint, k]
            a0 = acceleration[joint, k]
            v0 = velocity[joint, k]
            roots = (-1.0, -1.0)
            if j == 0.0:
                if a0 != 0.0:
                    roots = (-v0 / a0, -1.0)
            else:
                disc = a0 * a0 - 2.0 * j * v0
                if disc >= 0.0:
                    root = disc**0.5
                    roots = ((-a0 - root) / j, (-a0 + root) / j)
            for tau in roots:
                if 0.0 < tau < duration:
                    value = p0 + tau * (v0 + tau * (a0 / 2.0 + tau * j / 6.0))
                    lo = min(lo, value)
                    hi = max(hi, value)
        low[joint] = lo
        high[joint] = hi


@njit(cache=True, nogil=True)
def follow_branches(q, start, branches):
    """Fill ``branches`` (N,) with, at each row of q (N, 8, dof), the branch nearest (in wrapped joint
    distance) to the previous row's choice, from ``start``: a continuous motion through a wrist or shoulder
    gimbal (the middle joint of a triple through 0) changes its branch label, not its joint values."""
    two_pi = 2.0 * math.pi
    branches[0] = start
    for k in range(1, q.shape[0]):
        previous = branches[k - 1]
        best, best_distance = previous, math.inf
        for b in range(q.shape[1]):
            distance = 0.0
            for j in range(q.shape[2]):
                d = (q[k, b, j] - q[k - 1, previous, j] + math.pi) % two_pi - math.pi
                distance += d * d
            if distance < best_distance:
                best, best_distance = b, distance
        branches[k] = best


@njit(cache=True, nogil=True)
def nearest_branches(q, reference, branches):
    """Fill ``branches`` (K,) with the branch of q (K, 8, dof) nearest each row of ``reference`` (K, dof)."""
    two_pi = 2.0 * math.pi
    for k in range(q.shape[0]):
        best, best_distance = 0, math.inf
        for b in range(q.shape[1]):
            distance = 0.0
            for j in range(q.shape[2]):
                d = (q[k, b, j] - reference[k, j] + math.pi) % two_pi - math.pi
                distance += d * d
            if distance < best_distance:
                best, best_distance = b, distance
        branches[k] = best


@njit(cache=True, nogil=True)
def first_violation(q, qd, qdd, qddd, lower, upper, bounds, position_tolerance, relative_tolerance):
    """The first limit a sampled trajectory leaves, as (kind, sample, joint); kind -1 when none, 0 for a
    non-finite value, 1 position, 2 velocity, 3 acceleration, 4 jerk (``bounds`` (3, dof): v, a, j), checked in
    that order of kinds, each over samples then joints."""
    rows, dof = q.shape
    for values in (q, qd, qdd, qddd):
        for k in range(rows):
            for j in range(dof):
                if not math.isfinite(values[k, j]):
                    return 0, k, j
    for k in range(rows):
        for j in range(dof):
            if q[k, j] < lower[j] - position_tolerance or q[k, j] > upper[j] + position_tolerance:
                return 1, k, j
    for kind in range(3):
        values = qd if kind == 0 else (qdd if kind == 1 else qddd)
        for k in range(rows):
            for j in range(dof):
                if abs(values[k, j]) > bounds[kind, j] * (1.0 + relative_tolerance):
                    return kind + 2, k, j
    return -1, 0, 0

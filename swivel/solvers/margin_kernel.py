"""Compiled global ``max_margin`` of one branch: an ascent led by the joints' phi-rates, then exact level sets.

An ascent led by the joints' (and the coupled combinations') phi-rates (closed form,
the joints' phi-rates, :func:`triple_rates`) finds a local maximum to ``PHI_TOLERANCE``, then the set where the margin
beats it is computed exactly, like the feasible set with every limit moved inwards by that margin; empty, the
maximum is global, else the search goes on inside it.
"""

from __future__ import annotations

import math
from collections import namedtuple

import numpy as np
from numba import njit

from swivel.solvers.branch_kernel import (
    ELBOW,
    W_MARGIN,
    has_margin,
    root_values,
)
from swivel.solvers.brent_kernel import (
    PHI_TOLERANCE,
    brent_full,
)
from swivel.solvers.closed_form_kernel import (
    HALF,
    JOINTS,
    LOWER,
    OFFSET,
    TOLERANCES,
    TRIPLE_P,
    TRIPLE_SCALARS,
    UPPER,
    affine_at,
    arc_table,
    first_joint,
    wrap_to_pi,
)
from swivel.solvers.coupled_kernel import (
    C_HALF,
    C_LOWER,
    C_UPPER,
    COUPLED,
    DOF,
    row_margin_slope,
)
from swivel.solvers.interval_kernel import (
    MAX_BREAKPOINTS,
    MAX_INTERVALS,
    intersect,
    join_wrap,
    root_sets,
)

#: How much [normalised margin] a better max_margin optimum must beat the best one found for the level-set
#: check to look for it (below it, round-off slivers would cost rounds), and the most search rounds (one
#: round: local ascent, then the level-set check).
LEVEL_TOLERANCE = 1e-9
MAX_ROUNDS = 8

#: Scratch of the global max_margin, allocated once per batch (:func:`margin_buffers`): of the level sets, bounds
#: (2, DOF + L), arc table (DOF, 5), breakpoints, per-root sets and counts, and the roots to compute; of the
#: ascent, margins g, slopes and the previous slopes (DOF + L,), dm/dphi (3, 3) and joint rates (DOF,); the
#: candidate and previous interval lists (MAX_INTERVALS, 2).
LevelBuffers = namedtuple(
    "LevelBuffers",
    "bounds table breakpoints sets set_counts roots g slope previous_slope m_rate rates candidates previous",
)


@njit(cache=True, nogil=True)
def margin_buffers(bounds_size):
    """:data:`LevelBuffers` for a model with ``bounds_size`` = DOF + L margins."""
    return LevelBuffers(
        np.empty((2, bounds_size)),
        np.empty((DOF, 5)),
        np.empty(MAX_BREAKPOINTS),
        np.empty((2, 2, MAX_INTERVALS, 2)),
        np.zeros((2, 2), dtype=np.int64),
        np.zeros(2, dtype=np.int64),
        np.empty(bounds_size),
        np.empty(bounds_size),
        np.empty(bounds_size),
        np.empty((3, 3)),
        np.empty(DOF),
        np.empty((MAX_INTERVALS, 2)),
        np.empty((MAX_INTERVALS, 2)),
    )


@njit(cache=True, inline="always")
def affine_rate_at(affine, triple, sin_phi, cos_phi, out):
    """d/dphi of :func:`affine_at`."""
    for i in range(3):
        for j in range(3):
            out[i, j] = affine[triple, 0, i, j] * cos_phi - affine[triple, 1, i, j] * sin_phi


@njit(cache=True, inline="always")
def triple_rates(m, m_rate, triple_p, triple, cos_t1, sin_t1):
    """Joint rates dt/dphi of a triple solution of ``m`` moving at ``m_rate`` = dm/dphi: ``(r1, r2, r3, ok)``.

    The angular velocity of the triple, vee(m' m^T), is t1' z1 + t2' z2 + t3' z3 with the joint axes z1 = e_z,
    z2 = Rz(t1) P1 e_z, z3 = m e_z; Cramer's rule solves for the rates. ``ok`` is False near a gimbal (z1 and
    z3 parallel), where the rates are unbounded.
    """
    wx = m_rate[2, 0] * m[1, 0] + m_rate[2, 1] * m[1, 1] + m_rate[2, 2] * m[1, 2]
    wy = m_rate[0, 0] * m[2, 0] + m_rate[0, 1] * m[2, 1] + m_rate[0, 2] * m[2, 2]
    wz = m_rate[1, 0] * m[0, 0] + m_rate[1, 1] * m[0, 1] + m_rate[1, 2] * m[0, 2]
    z2x = cos_t1 * triple_p[triple, 1, 0, 2] - sin_t1 * triple_p[triple, 1, 1, 2]
    z2y = sin_t1 * triple_p[triple, 1, 0, 2] + cos_t1 * triple_p[triple, 1, 1, 2]
    z2z = triple_p[triple, 1, 2, 2]
    z3x, z3y, z3z = m[0, 2], m[1, 2], m[2, 2]
    det = z2x * z3y - z2y * z3x
    if abs(det) < 1e-9:
        return 0.0, 0.0, 0.0, False
    r1 = (wx * (z2y * z3z - z2z * z3y) + wy * (z2z * z3x - z2x * z3z) + wz * det) / det
    r2 = (wx * z3y - wy * z3x) / det
    r3 = (wy * z2x - wx * z2y) / det
    return r1, r2, r3, True


@njit(cache=True, inline="always")
def margin_slopes(phi, ctx, m_rate, rates, g, slope):
    """Normalised margins g (DOF + L,) of the phi-dependent joints (others +inf) and of the L coupled limits,
    and their phi-derivatives at phi, for one branch (``ctx``: its ``BranchContext``; its joint values into
    ``ctx.q``, their rates into ``rates``).

    Returns ``(active, ok)``: the joint with the smallest margin, and False where a triple is at a gimbal (its
    rates unbounded) or no joint depends on phi.
    """
    affine, model, shoulder_root, wrist_root, q, m, work = (
        ctx.affine,
        ctx.model,
        ctx.shoulder_root,
        ctx.wrist_root,
        ctx.q,
        ctx.m,
        ctx.work,
    )
    triple_p, triple_scalars, joints = model[TRIPLE_P], model[TRIPLE_SCALARS], model[JOINTS]
    tolerances, coupled = model[TOLERANCES], model[COUPLED]
    s, c = math.sin(phi), math.cos(phi)
    ok = True
    for triple in range(2):
        affine_at(affine, triple, s, c, m)
        affine_rate_at(affine, triple, s, c, m_rate)
        first = first_joint(triple)
        q[first], q[first + 1], q[first + 2], c1, s1, singular = root_values(
            m, triple_p, triple_scalars, joints, tolerances, triple, shoulder_root if triple == 0 else wrist_root, work
        )
        r1, r2, r3, finite = triple_rates(m, m_rate, triple_p, triple, c1, s1)
        ok = ok and finite and not singular
        for k in range(3):
            j = first + k
            rate = r1 if k == 0 else (r2 if k == 1 else r3)
            rates[j] = rate
            if has_margin(joints, j):
                half = joints[HALF, j]
                below, above = q[j] - joints[LOWER, j], joints[UPPER, j] - q[j]
                g[j] = min(below, above) / half
                slope[j] = (rate if below <= above else -rate) / half
            else:
                g[j], slope[j] = math.inf, 0.0
    g[ELBOW], slope[ELBOW] = math.inf, 0.0
    for k in range(coupled.shape[0]):  # m, m_rate: the wrist triple's (the loop's last)
        g[DOF + k], slope[DOF + k] = row_margin_slope(q, rates, m, m_rate, coupled, k)
    active, smallest = -1, math.inf
    for j in range(g.shape[0]):
        if g[j] < smallest:
            active, smallest = j, g[j]
    return active, ok and active >= 0


@njit(cache=True, nogil=True)
def ascend_margin(lo, hi, x, ctx, buffers):
    """A local maximum of one branch's margin in (lo, hi) from x: ``(phi, margin)`` (margin -inf when no joint
    depends on phi).

    The margin is the smallest of smooth joint margins and does not exceed its value at x at either end (the
    ends of a level set), so a maximum lies ahead of x in the direction of its slope. Each step goes to where
    the joints' tangents predict the first turn: a kink (the active joint's tangent meets another's: Newton's
    step on m_a - m_b) or, with the previous point's slope of the same joint, a smooth maximum (a secant step
    on the slope); the bracket where the slope changes sign keeps every step inside (bisection otherwise).
    Near a gimbal (unbounded rates) Brent's method finishes. ``buffers``: :data:`LevelBuffers`.
    """
    g, slope, previous_slope = buffers.g, buffers.slope, buffers.previous_slope
    m_rate, rates = buffers.m_rate, buffers.rates
    weight = ctx.goal.weights[W_MARGIN]
    best_x, best = x, -math.inf
    previous_x, previous_active = math.nan, -1
    for step_index in range(61):  # the first evaluation, then at most 60 steps
        active, ok = margin_slopes(x, ctx, m_rate, rates, g, slope)
        if step_index == 0:
            if active < 0:
                return x, -math.inf
            best = g[active]
        elif ok and g[active] > best:
            best_x, best = x, g[active]
        if step_index == 60:
            break
        if not ok:
            phi, cost = brent_full(lo, hi, best_x, -weight * best, ctx)
            return phi, -cost / weight
        rate = slope[active]
        if rate == 0.0:
            break
        if rate > 0.0:
            lo = x
        else:
            hi = x
        if hi - lo <= PHI_TOLERANCE:
            break
        step = math.inf  # distance to the first predicted turn, along the slope
        for j in range(g.shape[0]):
            if j != active and math.isfinite(g[j]) and (slope[j] - rate) * rate < 0.0:
                step = min(step, (g[j] - g[active]) / abs(slope[j] - rate))
        if previous_active == active and previous_slope[active] != rate:
            secant = -rate * (x - previous_x) / (rate - previous_slope[active])
            if secant * rate > 0.0:
                step = min(step, abs(secant))
        candidate = x + (step if rate > 0.0 else -step)
        if not lo < candidate < hi:
            candidate = 0.5 * (lo + hi)
        if abs(candidate - x) < 0.25 * PHI_TOLERANCE:
            break  # the predicted turn is within tolerance of x
        previous_x, previous_active = x, active
        previous_slope[:] = slope
        x = candidate
    return best_x, best


@njit(cache=True, nogil=True)
def level_bounds(joints, coupled, level, lower, upper):
    """Bounds (DOF + L,) of the margin level set {phi : the margin of every phi-dependent joint and of every
    coupled limit >= level}: the joints', then the L coupled combinations' (level 0: the limits themselves)."""
    for j in range(DOF):
        lower[j], upper[j] = joints[LOWER, j], joints[UPPER, j]
        if j != ELBOW and has_margin(joints, j):
            lower[j] += level * joints[HALF, j]
            upper[j] -= level * joints[HALF, j]
    for k in range(coupled.shape[0]):
        lower[DOF + k] = coupled[k, C_LOWER] + level * coupled[k, C_HALF]
        upper[DOF + k] = coupled[k, C_UPPER] - level * coupled[k, C_HALF]


@njit(cache=True, nogil=True)
def branch_level_set(level, ctx, within, within_count, buffers, out):
    """Intervals (wrap joined) inside ``within`` where the branch's margin exceeds ``level``, into ``out``;
    returns their count."""
    affine, model, shoulder_root, wrist_root, m, work = (
        ctx.affine,
        ctx.model,
        ctx.shoulder_root,
        ctx.wrist_root,
        ctx.m,
        ctx.work,
    )
    bounds, table, breakpoints = buffers.bounds, buffers.table, buffers.breakpoints
    sets, set_counts, roots = buffers.sets, buffers.set_counts, buffers.roots
    level_bounds(model[JOINTS], model[COUPLED], level, bounds[0], bounds[1])
    arc_table(bounds[0], bounds[1], model[JOINTS][OFFSET], table)
    for triple in range(2):
        root = shoulder_root if triple == 0 else wrist_root
        roots[0] = roots[1] = root
        if triple == 1:  # the wrist's set matters only where the shoulder's is
            within, within_count = sets[0, shoulder_root], set_counts[0, shoulder_root]
        root_sets(
            affine,
            model,
            triple,
            bounds[0],
            bounds[1],
            table,
            roots,
            within,
            within_count,
            breakpoints,
            sets[triple],
            set_counts[triple],
            m,
            work,
        )
        if set_counts[triple, root] == 0:
            return 0
    count = intersect(
        sets[0, shoulder_root], set_counts[0, shoulder_root], sets[1, wrist_root], set_counts[1, wrist_root], out
    )
    return join_wrap(out, count)


@njit(cache=True, nogil=True)
def maximise_margin(intervals, count, ctx, buffers):
    """The global maximum of one branch's margin over its feasible intervals: ``(phi, cost)``.

    Each round ascends from the widest interval of the candidate set to a local maximum (:func:`ascend_margin`),
    then computes exactly, as for the feasible set but with the limits moved inwards, the set where the margin
    exceeds the best found by ``LEVEL_TOLERANCE``: when it is empty the optimum is global, otherwise it is the
    next round's candidate set (inside the last one: the level only rises, so the search narrows).
    """
    weight = ctx.goal.weights[W_MARGIN]
    candidates, previous = buffers.candidates, buffers.previous
    candidates[:count] = intervals[:count]
    n = join_wrap(candidates, count)
    best_phi, best_margin = intervals[0, 0], -math.inf
    for _ in range(MAX_ROUNDS):
        if n == 0:
            break
        pick = 0
        for c in range(1, n):
            if candidates[c, 1] - candidates[c, 0] > candidates[pick, 1] - candidates[pick, 0]:
                pick = c
        lo, hi = candidates[pick, 0], candidates[pick, 1]
        start = 0.5 * (lo + hi)
        if hi - lo >= 2.0 * math.pi:  # the whole circle: the margin at start + 2 pi is its margin at start
            lo, hi = start - 2.0 * math.pi, start + 2.0 * math.pi
        phi, margin = ascend_margin(lo, hi, start, ctx, buffers)
        if margin == -math.inf:  # no joint depends on phi: margin 1 everywhere, the smallest phi is chosen
            return intervals[0, 0], -weight
        if margin > best_margin:
            best_phi, best_margin = phi, margin
        if best_margin + LEVEL_TOLERANCE >= 1.0:
            break  # no margin exceeds 1 (every joint centred)
        previous[:n] = candidates[:n]
        n = branch_level_set(best_margin + LEVEL_TOLERANCE, ctx, previous, n, buffers, candidates)
    return wrap_to_pi(best_phi), -weight * best_margin

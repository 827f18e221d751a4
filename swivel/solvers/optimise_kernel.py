"""Compiled best phi of the four branches of one elbow root, per objective code (``branch_kernel``):
``max_margin`` globally by level sets (``margin_kernel``), ``closest_phi`` exactly per interval, other objectives
by one coarse grid over the feasible intervals that prices all four branches at once, each branch's best grid
point refined by Brent's method (``brent_kernel``) to ``PHI_TOLERANCE``."""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from swivel.solvers.branch_kernel import (
    OBJECTIVE_CLOSEST_PHI,
    OBJECTIVE_MAX_MARGIN,
    branch_angles,
    branch_context,
    cost_of,
    root_values,
)
from swivel.solvers.brent_kernel import (
    brent_full,
    nearest_in_interval,
)
from swivel.solvers.closed_form_kernel import (
    JOINTS,
    TOLERANCES,
    TRIPLE_P,
    TRIPLE_SCALARS,
    affine_at,
)
from swivel.solvers.coupled_kernel import (
    COUPLED,
)
from swivel.solvers.margin_kernel import (
    maximise_margin,
)

#: Coarse-grid density [points per full turn] of the grid-and-Brent search.
GRID_PER_TURN = 24


@njit(cache=True, nogil=True)
def optimise_elbow(
    intervals,
    counts,
    buffers,
    branches,
    roots,
    t4,
    elbow_q,
    affine,
    model,
    goal,
    best_phi,
    best_cost,
    q,
    m,
    work,
    theta,
):
    """Best phi of the four branches of one elbow root (``branches[k]`` has roots ``roots[k]``) for the pose's
    objective ``goal`` (``branch_kernel.PoseGoal``: the objective code and its terms).

    OBJECTIVE_CLOSEST_PHI is exact per interval, OBJECTIVE_MAX_MARGIN global by level sets
    (:func:`maximise_margin`). Otherwise one coarse grid over the union of the feasible intervals (plus every
    interval's midpoint and ends) prices all four branches per evaluation, and Brent's method refines each
    branch's best grid point within its grid cell. ``buffers``: scratch for the level sets (``LevelBuffers``).
    """
    triple_p, triple_scalars, joints, tolerances = (
        model[TRIPLE_P],
        model[TRIPLE_SCALARS],
        model[JOINTS],
        model[TOLERANCES],
    )
    weights, phi0, q_ref, q_weights = goal.weights, goal.phi0, goal.q_ref, goal.q_weights
    exact_phi = goal.objective == OBJECTIVE_CLOSEST_PHI
    if goal.objective == OBJECTIVE_MAX_MARGIN:
        for k in range(4):
            b = branches[k]
            if counts[b] == 0:
                continue
            ctx = branch_context(t4, affine, model, roots[k, 0], roots[k, 2], goal, q, m, work)
            best_phi[b], best_cost[b] = maximise_margin(intervals[b], counts[b], ctx, buffers)
        return
    h = 2.0 * math.pi / GRID_PER_TURN
    cell = np.full((4, 2), math.nan)
    total = 0
    for k in range(4):
        total += counts[branches[k]]
    if total == 0:
        return
    samples = np.empty(GRID_PER_TURN + 3 * total)
    for i in range(GRID_PER_TURN):
        samples[i] = -math.pi + (i + 0.5) * h
    n_samples = GRID_PER_TURN
    for k in range(4):
        b = branches[k]
        for c in range(counts[b]):
            lo, hi = intervals[b, c, 0], intervals[b, c, 1]
            if exact_phi:
                phi = nearest_in_interval(lo, hi, phi0)
                branch_angles(phi, t4, affine, model, roots[k, 0], roots[k, 2], q, m, work)
                cost = cost_of(q, phi, joints, model[COUPLED], weights, phi0, q_ref, q_weights)
                if cost < best_cost[b]:
                    best_cost[b], best_phi[b] = cost, phi
            else:  # the midpoint, and the ends: a reference outside the feasible set has its optimum at an end
                samples[n_samples], samples[n_samples + 1], samples[n_samples + 2] = 0.5 * (lo + hi), lo, hi
                n_samples += 3
    if exact_phi:
        return
    m_at = np.empty((2, 3, 3))
    have_m = np.empty(2, dtype=np.bool_)
    have_root = np.empty((2, 2), dtype=np.bool_)
    for i in range(n_samples):
        phi = samples[i]
        sin_phi, cos_phi = math.sin(phi), math.cos(phi)
        have_m[:] = False
        have_root[:, :] = False
        for k in range(4):
            b = branches[k]
            for c in range(counts[b]):
                lo, hi = intervals[b, c, 0], intervals[b, c, 1]
                if not lo <= phi <= hi:
                    continue
                for triple in range(2):  # only the roots some containing branch needs, each once
                    root = roots[k, 2 * triple]
                    if have_root[triple, root]:
                        continue
                    if not have_m[triple]:
                        affine_at(affine, triple, sin_phi, cos_phi, m_at[triple])
                        have_m[triple] = True
                    theta[triple, root, 0], theta[triple, root, 1], theta[triple, root, 2], _, _, _ = root_values(
                        m_at[triple], triple_p, triple_scalars, joints, tolerances, triple, root, work
                    )
                    have_root[triple, root] = True
                q[0:3], q[3], q[4:7] = theta[0, roots[k, 0]], elbow_q, theta[1, roots[k, 2]]
                cost = cost_of(q, phi, joints, model[COUPLED], weights, phi0, q_ref, q_weights)
                if cost < best_cost[b]:
                    best_cost[b], best_phi[b] = cost, phi
                    cell[k, 0], cell[k, 1] = max(lo, phi - h), min(hi, phi + h)
    for k in range(4):
        b = branches[k]
        if math.isnan(cell[k, 0]):
            continue
        ctx = branch_context(t4, affine, model, roots[k, 0], roots[k, 2], goal, q, m, work)
        phi, cost = brent_full(cell[k, 0], cell[k, 1], best_phi[b], best_cost[b], ctx)
        if cost <= best_cost[b]:
            best_cost[b], best_phi[b] = cost, phi

"""Compiled loops of the redundancy resolution: exact feasible swivel-angle intervals and the best phi.

Exact intervals (``interval_kernel``): every limit crossing along the self-motion is a root of
``a sin(phi) + b cos(phi) + c = 0`` in closed form; the arcs between the crossings are classified at their
midpoints, and a branch's feasible set is the intersection of its shoulder root's and its wrist root's sets
(when its elbow angle, the same for every phi, is inside).

Optimisation. ``max_margin`` (the default) is solved globally per branch: an ascent led by the joints' phi-rates
(closed form, :func:`triple_rates`) finds a local maximum to ``PHI_TOLERANCE``, then the set where the margin
beats it is computed exactly, like the feasible set with every limit moved inwards by that margin; empty, the
maximum is global, else the search goes on inside it. ``closest_phi`` alone is solved in closed form. Other
objectives: one coarse grid over the feasible intervals of the four branches of an elbow root prices all four
at once and brackets each branch's best point, which Brent's bounded method refines to ``PHI_TOLERANCE``.

Modules, one concept each: ``interval_kernel`` (exact intervals), ``margin_kernel`` (global max_margin),
``brent_kernel`` (1-D minimisation), ``optimise_kernel`` (the search per elbow root and objective),
``branch_kernel`` (one branch's joints and cost, shared by all), this one (a batch of poses, diagnosis, the
best branch).

Hot loops take arrays whole with their indices and return scalars: in numba a view or a tuple of arrays
unpacked per call costs a reference count per array, more than the arithmetic of a triple solve.
"""

from __future__ import annotations

import math
from collections import namedtuple

import numpy as np
from numba import njit

from swivel.solvers.branch_kernel import (
    ELBOW,
    OBJECTIVE_CLOSEST_Q,
    PoseGoal,
    branch_angles,
    limit_violation,
)
from swivel.solvers.closed_form_kernel import (
    JOINTS,
    LIMIT_TOL,
    LOWER,
    OFFSET,
    TOLERANCES,
    UPPER,
    arc_table,
    branch_index,
    elbow_setup,
    pose_setup,
    representative,
)
from swivel.solvers.coupled_kernel import (
    COUPLED,
    DOF,
    coupled_crossings,
    coupled_violation,
    row_inside,
)
from swivel.solvers.interval_kernel import (
    MAX_BREAKPOINTS,
    MAX_INTERVALS,
    intersect,
    limit_crossings,
    root_sets,
    sorted_cuts,
)
from swivel.solvers.margin_kernel import (
    level_bounds,
    margin_buffers,
)
from swivel.solvers.optimise_kernel import (
    optimise_elbow,
)

#: Costs this close to the lowest (relative; absolute below 1) are a tie between branches: see :func:`best_of`.
TIE_TOLERANCE = 1e-12


@njit(cache=True, nogil=True)
def diagnose(
    n,
    affine,
    t4s,
    model,
    limit_table,
    limit_bounds,
    breakpoints,
    q,
    m,
    work,
    joint_ever_within_out,
    coupled_ever_within_out,
    closest_q_out,
    closest_phi_out,
    closest_violation_out,
):
    """For an infeasible pose: which joints and coupled limits are ever inside their limits, and the
    least-violating configuration among the arc midpoints of every branch (the arcs between every crossing of
    a joint limit or a coupled bound, so "ever inside" is exact)."""
    joints, coupled, tolerance = model[JOINTS], model[COUPLED], model[TOLERANCES][LIMIT_TOL]
    lower, upper = limit_bounds[0], limit_bounds[1]
    for elbow_root in range(2):
        count = limit_crossings(affine[elbow_root], model, limit_table, breakpoints, 0)
        for triple in range(2):
            count = coupled_crossings(affine[elbow_root], coupled, triple, lower, upper, breakpoints, count)
        count = sorted_cuts(breakpoints, count)
        for k in range(count - 1):
            if breakpoints[k + 1] - breakpoints[k] <= 1e-15:
                continue
            mid = 0.5 * (breakpoints[k] + breakpoints[k + 1])
            for shoulder_root in range(2):
                for wrist_root in range(2):
                    branch_angles(
                        mid, t4s[elbow_root], affine[elbow_root], model, shoulder_root, wrist_root, q, m, work
                    )
                    for j in range(DOF):
                        if joints[LOWER, j] <= q[j] <= joints[UPPER, j]:
                            joint_ever_within_out[n, j] = True
                    for k in range(coupled.shape[0]):
                        if row_inside(q, coupled, k, lower, upper, tolerance):
                            coupled_ever_within_out[n, k] = True
                    violation = max(limit_violation(q, joints), coupled_violation(q, coupled))
                    if violation < closest_violation_out[n]:
                        closest_violation_out[n] = violation
                        closest_phi_out[n] = mid
                        closest_q_out[n] = q


@njit(cache=True, nogil=True)
def best_of(costs):
    """The best branch of one pose by the one tie rule of Swivel: the first branch (in ``BRANCHES`` order) whose
    cost is within ``TIE_TOLERANCE`` (relative; absolute below 1) of the lowest; -1 when no cost is finite."""
    lowest = math.inf
    for b in range(costs.shape[0]):
        lowest = min(lowest, costs[b])
    if lowest == math.inf:
        return -1
    tied = lowest + TIE_TOLERANCE * max(1.0, abs(lowest))
    for b in range(costs.shape[0]):
        if costs[b] <= tied:
            return b
    return -1


#: Scratch of one batch, allocated once (:func:`batch_scratch`): the swivel frame, R_J7, m (3, 3); the affine
#: forms of both elbow roots (2, 2, 3, 3, 3) and their elbow angles (2,); set-up and triple buffers;
#: breakpoints; per-triple root sets and counts; the four branches of an elbow (indices, roots); the grid's
#: root values (2, 2, 3); a configuration (DOF,); the limits as arcs and as bounds (2, DOF + L); the margin
#: search's buffers; the roots of every branch (8, 3).
BatchScratch = namedtuple(
    "BatchScratch",
    "frame rotation7 m affine t4s setup_work setup_work3 triple_work breakpoints sets "
    "set_counts elbow_branches elbow_roots theta q limit_table limit_bounds margin "
    "roots_of",
)


@njit(cache=True, nogil=True)
def batch_scratch(model):
    """The :data:`BatchScratch` of a batch of poses for ``model`` (limit arcs and bounds filled in)."""
    joints = model[JOINTS]
    bounds_size = DOF + model[COUPLED].shape[0]
    limit_table, limit_bounds = np.empty((DOF, 5)), np.empty((2, bounds_size))
    arc_table(joints[LOWER], joints[UPPER], joints[OFFSET], limit_table)
    level_bounds(joints, model[COUPLED], 0.0, limit_bounds[0], limit_bounds[1])
    roots_of = np.zeros((8, 3), dtype=np.int64)
    for b in range(8):  # shoulder, elbow, wrist root of each branch
        shoulder_root, elbow_root, wrist_root = b // 4, (b // 2) % 2, b % 2
        branch = branch_index(model, shoulder_root, elbow_root, wrist_root)
        roots_of[branch, 0], roots_of[branch, 1], roots_of[branch, 2] = shoulder_root, elbow_root, wrist_root
    return BatchScratch(
        np.empty((3, 3)),
        np.empty((3, 3)),
        np.empty((3, 3)),
        np.empty((2, 2, 3, 3, 3)),
        np.empty(2),
        np.empty((6, 3)),
        np.empty((6, 3, 3)),
        np.empty((3, 3, 3)),
        np.empty(MAX_BREAKPOINTS),
        np.empty((2, 2, MAX_INTERVALS, 2)),
        np.zeros((2, 2), dtype=np.int64),
        np.empty(4, dtype=np.int64),
        np.empty((4, 3), dtype=np.int64),
        np.empty((2, 2, 3)),
        np.empty(DOF),
        limit_table,
        limit_bounds,
        margin_buffers(bounds_size),
        roots_of,
    )


@njit(cache=True, nogil=True)
def elbow_intervals(elbow_root, model, scratch, intervals_out, counts_out):
    """Feasible intervals of the four branches of one elbow root into ``intervals_out[branch]`` and
    ``counts_out[branch]`` (the elbow's affine forms in ``scratch.affine[elbow_root]``); whether any is not empty.

    The wrist's sets are computed only when a shoulder root has feasible phi (every branch needs both)."""
    affine, sets, set_counts = scratch.affine[elbow_root], scratch.sets, scratch.set_counts
    bounds = scratch.limit_bounds
    both_roots, circle = np.array([0, 1]), np.array([[-math.pi, math.pi]])
    set_counts[1, :] = 0
    for triple in range(2):
        if triple == 1 and set_counts[0, 0] == 0 and set_counts[0, 1] == 0:
            break
        root_sets(
            affine,
            model,
            triple,
            bounds[0],
            bounds[1],
            scratch.limit_table,
            both_roots,
            circle,
            1,
            scratch.breakpoints,
            sets[triple],
            set_counts[triple],
            scratch.m,
            scratch.triple_work,
        )
    feasible = False
    for k in range(4):
        shoulder_root, wrist_root = k // 2, k % 2
        branch = branch_index(model, shoulder_root, elbow_root, wrist_root)
        scratch.elbow_roots[k, 0], scratch.elbow_roots[k, 1], scratch.elbow_roots[k, 2] = (
            shoulder_root,
            elbow_root,
            wrist_root,
        )
        scratch.elbow_branches[k] = branch
        counts_out[branch] = intersect(
            sets[0, shoulder_root],
            set_counts[0, shoulder_root],
            sets[1, wrist_root],
            set_counts[1, wrist_root],
            intervals_out[branch],
        )
        feasible = feasible or counts_out[branch] > 0
    return feasible


@njit(cache=True, nogil=True)
def solve_pose(x4, model, goal, scratch, intervals_out, counts_out, best_phi_out, best_cost_out):
    """Feasible intervals and each branch's optimum of one reachable pose (set up by ``pose_setup`` into
    ``scratch``, which returned the elbow half-angle ``x4``); whether some branch is feasible."""
    joints, limit_tolerance = model[JOINTS], model[TOLERANCES][LIMIT_TOL]
    feasible = False
    for elbow_root in range(2):
        scratch.t4s[elbow_root], _ = elbow_setup(
            elbow_root,
            x4,
            model,
            scratch.frame,
            scratch.rotation7,
            scratch.affine[elbow_root],
            scratch.setup_work,
            scratch.setup_work3,
        )
        t4 = scratch.t4s[elbow_root]
        elbow = representative(t4 - joints[OFFSET, ELBOW], joints[LOWER, ELBOW], joints[UPPER, ELBOW], limit_tolerance)
        if not joints[LOWER, ELBOW] <= elbow <= joints[UPPER, ELBOW]:
            continue  # the elbow angle is the same for every phi: this elbow branch is out
        if not elbow_intervals(elbow_root, model, scratch, intervals_out, counts_out):
            continue
        feasible = True
        optimise_elbow(
            intervals_out,
            counts_out,
            scratch.margin,
            scratch.elbow_branches,
            scratch.elbow_roots,
            t4,
            elbow,
            scratch.affine[elbow_root],
            model,
            goal,
            best_phi_out,
            best_cost_out,
            scratch.q,
            scratch.m,
            scratch.triple_work,
            scratch.theta,
        )
    return feasible


@njit(cache=True, nogil=True)
def best_configurations(model, scratch, counts, best_phi, best_q_out):
    """Joint values at each feasible branch's best phi into ``best_q_out`` (8, DOF)."""
    for branch in range(8):
        if counts[branch] == 0:
            continue
        s_root, e_root, w_root = scratch.roots_of[branch, 0], scratch.roots_of[branch, 1], scratch.roots_of[branch, 2]
        branch_angles(
            best_phi[branch],
            scratch.t4s[e_root],
            scratch.affine[e_root],
            model,
            s_root,
            w_root,
            best_q_out[branch],
            scratch.m,
            scratch.triple_work,
        )


@njit(cache=True, nogil=True)
def resolve_batch(
    poses,
    model,
    objective,
    weights,
    phi0,
    q_ref,
    q_weights,
    sequence,
    previous,
    previous_given,
    intervals_out,
    interval_count_out,
    best_phi_out,
    best_q_out,
    best_cost_out,
    best_branch_out,
    reachable_out,
    reach_excess_out,
    joint_ever_within_out,
    coupled_ever_within_out,
    closest_q_out,
    closest_phi_out,
    closest_violation_out,
):
    """Feasible phi intervals of every branch and the best phi per branch, for each pose, for the objective code
    ``objective`` (``branch_kernel``) with its term ``weights``.

    ``model``: :func:`swivel.solvers.closed_form.kernel_constants` with the coupled-limit table appended (entry
    :data:`~swivel.solvers.coupled_kernel.COUPLED`); the intervals and the margin count those limits too.

    With ``sequence``, pose n > 0 minimises the weighted joint distance to the best answer of pose n - 1
    (``q_weights``), whatever ``weights`` say, so that a sequence of poses gives a continuous motion; with
    ``previous_given``, pose 0 too, to ``previous`` (7,) (the answer before this chunk of a longer sequence).
    """
    scratch = batch_scratch(model)
    sequence_weights = np.array([0.0, 0.0, 1.0])  # OBJECTIVE_CLOSEST_Q
    reference = previous.copy()
    have_previous = previous_given
    for n in range(poses.shape[0]):
        x4, excess, reachable, _ = pose_setup(poses[n], model, scratch.frame, scratch.rotation7)
        reachable_out[n] = reachable
        reach_excess_out[n] = excess
        interval_count_out[n, :] = 0
        best_cost_out[n, :] = math.inf
        best_branch_out[n] = -1
        joint_ever_within_out[n, :] = False
        coupled_ever_within_out[n, :] = False
        closest_violation_out[n] = math.inf
        if not reachable:
            have_previous = False
            continue
        if sequence and have_previous:
            goal = PoseGoal(OBJECTIVE_CLOSEST_Q, sequence_weights, phi0[n], reference, q_weights)
        else:
            goal = PoseGoal(objective, weights, phi0[n], q_ref[n], q_weights)
        if solve_pose(
            x4, model, goal, scratch, intervals_out[n], interval_count_out[n], best_phi_out[n], best_cost_out[n]
        ):
            coupled_ever_within_out[n, :] = True
        else:
            diagnose(
                n,
                scratch.affine,
                scratch.t4s,
                model,
                scratch.limit_table,
                scratch.limit_bounds,
                scratch.breakpoints,
                scratch.q,
                scratch.m,
                scratch.triple_work,
                joint_ever_within_out,
                coupled_ever_within_out,
                closest_q_out,
                closest_phi_out,
                closest_violation_out,
            )
        # Joint values at each branch's best phi (recomputed: the optimiser's buffer holds its last trial).
        best_configurations(model, scratch, interval_count_out[n], best_phi_out[n], best_q_out[n])
        best_branch = best_of(best_cost_out[n])
        best_branch_out[n] = best_branch
        if best_branch >= 0:
            reference[:] = best_q_out[n, best_branch]
            have_previous = True
        else:
            have_previous = False

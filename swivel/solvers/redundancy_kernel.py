"""Compiled loops of the redundancy resolution: exact feasible swivel-angle intervals and the best phi.

Exact intervals. Along the self-motion ``P0^T R(phi) = A sin(phi) + B cos(phi) + C`` for each spherical
triple (see ``closed_form_kernel``). A joint of a triple ``Rz(t1) P1 Rz(t2) P2 Rz(t3)`` sits at a value t
exactly where a scalar condition that is *linear* in that matrix holds, so every limit crossing solves
``a sin(phi) + b cos(phi) + c = 0`` in closed form:

* first joint at t1:  ``(Rz(t1) P1 e_z) . (M(phi) e_z) = (P2)_zz``  (the twist between axes 2 and 3),
* middle joint at t2: ``(M(phi))_zz = rho cos(t2 - base) + delta``,
* last joint at t3:   ``e_z . M(phi) Rz(-t3) P2^T e_z = (P1)_zz``   (the twist between axes 1 and 2).

For each triple, these roots (for both of its roots at once), the stationary points of ``(M)_zz`` (where a
gimbal can occur and the outer angles may jump) and +-pi cut the circle into arcs on which none of its joints
crosses a limit. Each arc is classified by solving the triple at its midpoint: not a sampling of phi, one
evaluation per arc, and every interval end is a closed-form root. A branch's feasible set is the intersection
of its shoulder root's and its wrist root's sets (when its elbow angle, the same for every phi, is inside).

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

import numpy as np
from numba import njit

from swivel.solvers.branch_kernel import (
    ELBOW,
    OBJECTIVE_CLOSEST_Q,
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
    LevelBuffers,
    level_bounds,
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
    joints = model[JOINTS]
    frame, rotation7, m = np.empty((3, 3)), np.empty((3, 3)), np.empty((3, 3))
    affine = np.empty((2, 2, 3, 3, 3))
    t4s = np.empty(2)
    setup_work, setup_work3, triple_work = np.empty((6, 3)), np.empty((6, 3, 3)), np.empty((3, 3, 3))
    breakpoints = np.empty(MAX_BREAKPOINTS)
    roots_of = np.zeros((8, 3), dtype=np.int64)
    sets = np.empty((2, 2, MAX_INTERVALS, 2))
    set_counts = np.zeros((2, 2), dtype=np.int64)
    elbow_roots = np.empty((4, 3), dtype=np.int64)
    elbow_branches = np.empty(4, dtype=np.int64)
    theta4 = np.empty((2, 2, 3))
    limit_tolerance = model[TOLERANCES][LIMIT_TOL]
    q = np.empty(DOF)
    sequence_weights = np.array([0.0, 0.0, 1.0])  # OBJECTIVE_CLOSEST_Q
    both_roots = np.array([0, 1])
    circle = np.array([[-math.pi, math.pi]])
    limit_table = np.empty((DOF, 5))
    arc_table(joints[LOWER], joints[UPPER], joints[OFFSET], limit_table)
    bounds_size = DOF + model[COUPLED].shape[0]
    limit_bounds = np.empty((2, bounds_size))
    level_bounds(joints, model[COUPLED], 0.0, limit_bounds[0], limit_bounds[1])
    level_buffers = LevelBuffers(
        np.empty((2, bounds_size)),
        np.empty((DOF, 5)),
        np.empty(MAX_BREAKPOINTS),
        np.empty((2, 2, MAX_INTERVALS, 2)),
        np.zeros((2, 2), dtype=np.int64),
        np.zeros(2, dtype=np.int64),
    )
    reference = previous.copy()
    have_previous = previous_given
    for n in range(poses.shape[0]):
        x4, excess, reachable, _ = pose_setup(poses[n], model, frame, rotation7)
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
        use_sequence = sequence and have_previous
        pose_weights = sequence_weights if use_sequence else weights
        pose_objective = OBJECTIVE_CLOSEST_Q if use_sequence else objective
        pose_reference = reference if use_sequence else q_ref[n]
        feasible_somewhere = False
        for elbow_root in range(2):
            t4s[elbow_root], _ = elbow_setup(
                elbow_root, x4, model, frame, rotation7, affine[elbow_root], setup_work, setup_work3
            )
            for shoulder_root in range(2):
                for wrist_root in range(2):
                    branch = branch_index(model, shoulder_root, elbow_root, wrist_root)
                    roots_of[branch, 0], roots_of[branch, 1], roots_of[branch, 2] = (
                        shoulder_root,
                        elbow_root,
                        wrist_root,
                    )
            elbow = representative(
                t4s[elbow_root] - joints[OFFSET, ELBOW], joints[LOWER, ELBOW], joints[UPPER, ELBOW], limit_tolerance
            )
            if not joints[LOWER, ELBOW] <= elbow <= joints[UPPER, ELBOW]:
                continue  # the elbow angle is the same for every phi: this elbow branch is out
            for triple in range(2):
                root_sets(
                    affine[elbow_root],
                    model,
                    triple,
                    limit_bounds[0],
                    limit_bounds[1],
                    limit_table,
                    both_roots,
                    circle,
                    1,
                    breakpoints,
                    sets[triple],
                    set_counts[triple],
                    m,
                    triple_work,
                )
            for shoulder_root in range(2):
                for wrist_root in range(2):
                    branch = branch_index(model, shoulder_root, elbow_root, wrist_root)
                    interval_count_out[n, branch] = intersect(
                        sets[0, shoulder_root],
                        set_counts[0, shoulder_root],
                        sets[1, wrist_root],
                        set_counts[1, wrist_root],
                        intervals_out[n, branch],
                    )
                    feasible_somewhere = feasible_somewhere or interval_count_out[n, branch] > 0
            for k in range(4):
                elbow_roots[k, 0], elbow_roots[k, 1], elbow_roots[k, 2] = k // 2, elbow_root, k % 2
                elbow_branches[k] = branch_index(model, k // 2, elbow_root, k % 2)
            optimise_elbow(
                intervals_out[n],
                interval_count_out[n],
                level_buffers,
                elbow_branches,
                elbow_roots,
                t4s[elbow_root],
                elbow,
                affine[elbow_root],
                model,
                pose_objective,
                pose_weights,
                phi0[n],
                pose_reference,
                q_weights,
                best_phi_out[n],
                best_cost_out[n],
                q,
                m,
                triple_work,
                theta4,
            )
        if feasible_somewhere:
            coupled_ever_within_out[n, :] = True
        else:
            diagnose(
                n,
                affine,
                t4s,
                model,
                limit_table,
                limit_bounds,
                breakpoints,
                q,
                m,
                triple_work,
                joint_ever_within_out,
                coupled_ever_within_out,
                closest_q_out,
                closest_phi_out,
                closest_violation_out,
            )
        # Joint values at each branch's best phi (recomputed: the optimiser's buffer holds its last trial).
        for branch in range(8):
            if interval_count_out[n, branch] == 0:
                continue
            s_root, e_root, w_root = roots_of[branch, 0], roots_of[branch, 1], roots_of[branch, 2]
            branch_angles(
                best_phi_out[n, branch],
                t4s[e_root],
                affine[e_root],
                model,
                s_root,
                w_root,
                best_q_out[n, branch],
                m,
                triple_work,
            )
        best_branch = best_of(best_cost_out[n])
        best_branch_out[n] = best_branch
        if best_branch >= 0:
            reference[:] = best_q_out[n, best_branch]
            have_previous = True
        else:
            have_previous = False

"""Compiled pieces shared by every search over one branch: its joint values at a swivel angle, the margin,
the objective's cost, and the :data:`BranchContext` that carries one branch of one pose to the 1-D searches.
"""

from __future__ import annotations

import math
from collections import namedtuple

from numba import njit

from swivel.solvers.closed_form_kernel import (
    GIMBAL_TOL,
    HALF,
    JOINTS,
    LIMIT_TOL,
    LOWER,
    OFFSET,
    TOLERANCES,
    TRIPLE_P,
    TRIPLE_SCALARS,
    UPPER,
    affine_at,
    first_joint,
    representative,
    triple_angles,
    wrap_to_pi,
)
from swivel.solvers.coupled_kernel import (
    COUPLED,
    DOF,
    coupled_margin,
)

#: The elbow joint (0-based): its angle is the same for every phi.
ELBOW = 3
#: Objective codes (``objective`` of the kernels): what the cost of a configuration is.
#: MAX_MARGIN: -w_margin * margin; CLOSEST_PHI: w_phi * dphi^2 (solved exactly per interval); CLOSEST_Q:
#: w_q * sum(q_weights * dq^2); WEIGHTED: the sum of the three terms.
OBJECTIVE_MAX_MARGIN, OBJECTIVE_CLOSEST_PHI, OBJECTIVE_CLOSEST_Q, OBJECTIVE_WEIGHTED = range(4)
# Entries of ``weights``: the cost is w_margin * (-margin) + w_phi * dphi^2 + w_q * sum(q_weights * dq^2).
W_MARGIN, W_PHI, W_Q = range(3)

#: What "best" means for one pose: the objective code, its term weights (3,), the phi target [rad], the reference
#: configuration (DOF,) [rad] and the joint weights (DOF,).
PoseGoal = namedtuple("PoseGoal", ["objective", "weights", "phi0", "q_ref", "q_weights"])
#: Everything the 1-D optimisers need about one branch of one pose (``goal``: its :data:`PoseGoal`; ``q``,
#: ``m``, ``work``: buffers; ``q`` receives the joints of the last evaluation).
BranchContext = namedtuple(
    "BranchContext", ["t4", "affine", "model", "shoulder_root", "wrist_root", "goal", "q", "m", "work"]
)


@njit(cache=True, inline="always")
def has_margin(joints, j):
    """Whether joint j counts in the limit margin: finite limits less than a turn apart."""
    return math.isfinite(joints[LOWER, j]) and math.isfinite(joints[UPPER, j]) and joints[HALF, j] < math.pi


@njit(cache=True, inline="always")
def limit_margin(q, joints, skip=-1):
    """Smallest distance of any joint to its nearer limit, normalised by the joint's half-range (1 = centred).

    Joint ``skip`` is left out (the elbow, whose angle does not depend on phi, so that max_margin is not flat).
    """
    margin = 1.0
    for j in range(q.shape[0]):
        if j == skip:
            continue
        if has_margin(joints, j):
            margin = min(margin, min(q[j] - joints[LOWER, j], joints[UPPER, j] - q[j]) / joints[HALF, j])
    return margin


@njit(cache=True, inline="always")
def limit_violation(q, joints):
    """Largest distance of any joint outside its limits, normalised by the half-range (0 when inside)."""
    violation = 0.0
    for j in range(q.shape[0]):
        outside = max(joints[LOWER, j] - q[j], q[j] - joints[UPPER, j], 0.0)
        violation = max(violation, outside / max(joints[HALF, j], 1e-12))
    return violation


@njit(cache=True, inline="always")
def cost_of(q, phi, joints, coupled, weights, phi0, q_ref, q_weights):
    """The objective's cost of configuration q at swivel angle phi (lower is better); the margin counts the
    joints (but the elbow) and the ``coupled`` limits."""
    cost = 0.0
    if weights[W_MARGIN] != 0.0:
        cost -= weights[W_MARGIN] * min(limit_margin(q, joints, ELBOW), coupled_margin(q, coupled))
    if weights[W_PHI] != 0.0:
        d = wrap_to_pi(phi - phi0)
        cost += weights[W_PHI] * d * d
    if weights[W_Q] != 0.0:
        for j in range(DOF):
            d = wrap_to_pi(q[j] - q_ref[j])
            cost += weights[W_Q] * q_weights[j] * d * d
    return cost


@njit(cache=True, inline="always")
def branch_context(t4, affine, model, shoulder_root, wrist_root, goal, q, m, work):
    """The :data:`BranchContext` of one branch of one pose."""
    return BranchContext(t4, affine, model, shoulder_root, wrist_root, goal, q, m, work)


@njit(cache=True, nogil=True)
def branch_cost(phi, ctx):
    """Cost of one branch at phi; ``ctx``: its :data:`BranchContext` (``ctx.q`` receives the joints)."""
    model, q, goal = ctx.model, ctx.q, ctx.goal
    branch_angles(phi, ctx.t4, ctx.affine, model, ctx.shoulder_root, ctx.wrist_root, q, ctx.m, ctx.work)
    return cost_of(q, phi, model[JOINTS], model[COUPLED], goal.weights, goal.phi0, goal.q_ref, goal.q_weights)


@njit(cache=True, inline="always")
def root_values(m, triple_p, triple_scalars, joints, tolerances, triple, root, work):
    """Joint values of one root of one triple (0 shoulder, 1 wrist) for m = P0^T R, shifted into the limits.

    Returns the triple's three values, cos t1 and sin t1 (see :func:`triple_angles`) and whether it is at a
    gimbal.
    """
    th1, th2, th3, c1, s1, singular = triple_angles(
        m, triple_p, triple_scalars, joints, triple, root, tolerances[GIMBAL_TOL], work
    )
    first, tolerance = first_joint(triple), tolerances[LIMIT_TOL]
    v1 = representative(th1, joints[LOWER, first], joints[UPPER, first], tolerance)
    v2 = representative(th2, joints[LOWER, first + 1], joints[UPPER, first + 1], tolerance)
    v3 = representative(th3, joints[LOWER, first + 2], joints[UPPER, first + 2], tolerance)
    return v1, v2, v3, c1, s1, singular


@njit(cache=True, nogil=True)
def branch_angles(phi, t4, affine, model, shoulder_root, wrist_root, q, m, work):
    """Joint values q (7,) of one branch at swivel angle phi, shifted into the limits (m, work: buffers)."""
    triple_p, triple_scalars, joints, tolerances = (
        model[TRIPLE_P],
        model[TRIPLE_SCALARS],
        model[JOINTS],
        model[TOLERANCES],
    )
    s, c = math.sin(phi), math.cos(phi)
    for triple in range(2):
        affine_at(affine, triple, s, c, m)
        root = shoulder_root if triple == 0 else wrist_root
        first = first_joint(triple)
        q[first], q[first + 1], q[first + 2], _, _, _ = root_values(
            m, triple_p, triple_scalars, joints, tolerances, triple, root, work
        )
    q[3] = representative(t4 - joints[OFFSET, ELBOW], joints[LOWER, ELBOW], joints[UPPER, ELBOW], tolerances[LIMIT_TOL])

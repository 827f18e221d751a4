"""Compiled exact feasible swivel-angle intervals of one triple and their set operations.

Along the self-motion ``P0^T R(phi) = A sin(phi) + B cos(phi) + C`` for each spherical triple (see
``closed_form_kernel``). A joint of a triple ``Rz(t1) P1 Rz(t2) P2 Rz(t3)`` sits at a value t exactly where a
scalar condition that is *linear* in that matrix holds, so every limit crossing solves
``a sin(phi) + b cos(phi) + c = 0`` in closed form:

* first joint at t1:  ``(Rz(t1) P1 e_z) . (M(phi) e_z) = (P2)_zz``  (the twist between axes 2 and 3),
* middle joint at t2: ``(M(phi))_zz = rho cos(t2 - base) + delta``,
* last joint at t3:   ``e_z . M(phi) Rz(-t3) P2^T e_z = (P1)_zz``   (the twist between axes 1 and 2),
* a coupled limit on its outer joints: ``coupled_kernel``.

For each triple, these roots (for both of its roots at once), the stationary points of ``(M)_zz`` (where a
gimbal can occur and the outer angles may jump) and +-pi cut the circle into arcs on which none of its joints
or combinations crosses a limit. Each arc is classified by solving the triple at its midpoint: not a sampling
of phi, one evaluation per arc, and every interval end is a closed-form root. A branch's feasible set is the
intersection of its shoulder root's and its wrist root's sets.
"""

from __future__ import annotations

import math

from numba import njit

from swivel.solvers.branch_kernel import (
    root_values,
)
from swivel.solvers.closed_form_kernel import (
    GIMBAL_TOL,
    JOINTS,
    LIMIT_TOL,
    TOLERANCES,
    TRIPLE_COS_BASE,
    TRIPLE_DELTA,
    TRIPLE_P,
    TRIPLE_RHO,
    TRIPLE_SCALARS,
    TRIPLE_SIN_BASE,
    TWO_PI,
    add_roots,
    affine_at,
    direction_within,
    first_joint,
    triple_directions,
    wrap_to_pi,
)
from swivel.solvers.coupled_kernel import (
    COUPLED,
    coupled_crossings,
    triple_coupled_inside,
    triple_has_coupled,
)

#: Cut points of one triple's own joints (2 gimbal candidates, 2 roots of each of 6 limit equations), of one
#: coupled combination, and the two ends +-pi; a wrist region adds ``wrist_kernel.REGION_CUTS``.
JOINT_CUTS, COMBINATION_CUTS, END_CUTS = 14, 4, 2
#: Capacity of the interval list per branch and of the breakpoint list per elbow branch. A model's table must
#: fit (``swivel.solvers.coupled.check_capacity`` raises InvalidModelError otherwise), so no crossing and no
#: interval is ever dropped: a triple with c cuts has at most ceil((c - 1) / 2) intervals per root, a branch
#: at most the sum of its two roots' counts minus one. The human arms (one combination, one region) need 27.
MAX_INTERVALS = 32
MAX_BREAKPOINTS = 96


# nogil (here and below): no Python objects inside, so a worker thread running a large batch releases the
# GIL and the server's event loop keeps answering.
@njit(cache=True, nogil=True)
def triple_crossings(affine, model, triple, table, out, count):
    """Append every phi at which a joint of triple ``triple`` meets one of its bounds (both roots of the triple),
    and the stationary points of its M_zz. ``table``: the bounds as :func:`arc_table` arcs (the joint limits,
    or the bounds of a margin level set)."""
    triple_p, triple_scalars = model[TRIPLE_P], model[TRIPLE_SCALARS]
    rho = triple_scalars[triple, TRIPLE_RHO]
    cos_base, sin_base = triple_scalars[triple, TRIPLE_COS_BASE], triple_scalars[triple, TRIPLE_SIN_BASE]
    delta = triple_scalars[triple, TRIPLE_DELTA]
    # Stationary points of M_zz: where the middle joint is extremal (and a gimbal may occur).
    psi = math.atan2(affine[triple, 0, 2, 2], affine[triple, 1, 2, 2])
    if count + 2 <= out.shape[0]:
        out[count] = wrap_to_pi(psi)
        out[count + 1] = wrap_to_pi(psi + math.pi)
        count += 2
    for local in range(3):
        joint = first_joint(triple) + local
        if table[joint, 4] == math.inf:
            continue
        for end in range(2):  # t = lower + offset, then t = upper + offset
            ct, st = table[joint, 0], table[joint, 1]
            if end == 1:
                ct, st = ct * table[joint, 2] - st * table[joint, 3], st * table[joint, 2] + ct * table[joint, 3]
            if local == 0:
                g0 = ct * triple_p[triple, 1, 0, 2] - st * triple_p[triple, 1, 1, 2]
                g1 = st * triple_p[triple, 1, 0, 2] + ct * triple_p[triple, 1, 1, 2]
                g2 = triple_p[triple, 1, 2, 2]
                a = g0 * affine[triple, 0, 0, 2] + g1 * affine[triple, 0, 1, 2] + g2 * affine[triple, 0, 2, 2]
                b = g0 * affine[triple, 1, 0, 2] + g1 * affine[triple, 1, 1, 2] + g2 * affine[triple, 1, 2, 2]
                c = g0 * affine[triple, 2, 0, 2] + g1 * affine[triple, 2, 1, 2] + g2 * affine[triple, 2, 2, 2]
                c -= triple_p[triple, 2, 2, 2]
            elif local == 1:
                a, b = affine[triple, 0, 2, 2], affine[triple, 1, 2, 2]
                c = affine[triple, 2, 2, 2] - (rho * (ct * cos_base + st * sin_base) + delta)
            else:
                h0 = ct * triple_p[triple, 2, 2, 0] + st * triple_p[triple, 2, 2, 1]  # Rz(-t) P2^T e_z
                h1 = -st * triple_p[triple, 2, 2, 0] + ct * triple_p[triple, 2, 2, 1]
                h2 = triple_p[triple, 2, 2, 2]
                a = affine[triple, 0, 2, 0] * h0 + affine[triple, 0, 2, 1] * h1 + affine[triple, 0, 2, 2] * h2
                b = affine[triple, 1, 2, 0] * h0 + affine[triple, 1, 2, 1] * h1 + affine[triple, 1, 2, 2] * h2
                c = affine[triple, 2, 2, 0] * h0 + affine[triple, 2, 2, 1] * h1 + affine[triple, 2, 2, 2] * h2
                c -= triple_p[triple, 1, 2, 2]
            count = add_roots(a, b, c, out, count)
    return count


@njit(cache=True, nogil=True)
def limit_crossings(affine, model, table, out, count):
    """Append the crossings of both triples."""
    count = triple_crossings(affine, model, 0, table, out, count)
    return triple_crossings(affine, model, 1, table, out, count)


@njit(cache=True, nogil=True)
def sorted_cuts(breakpoints, count):
    """Append +-pi to ``breakpoints[:count]`` and sort in place (insertion: a few dozen values); returns the
    new count."""
    breakpoints[count] = -math.pi
    breakpoints[count + 1] = math.pi
    count += 2
    for i in range(1, count):
        value, k = breakpoints[i], i - 1
        while k >= 0 and breakpoints[k] > value:
            breakpoints[k + 1] = breakpoints[k]
            k -= 1
        breakpoints[k + 1] = value
    return count


@njit(cache=True, nogil=True)
def root_sets(
    affine, model, triple, lower, upper, table, roots, within, within_count, breakpoints, sets, counts, m, work
):
    """Phi intervals where roots ``roots[0]..roots[1]`` of one triple keep its three joints in [lower, upper]
    (``table``: those bounds as :func:`arc_table` arcs).

    Into ``sets[root, :counts[root]]``. The triple's crossings of the bounds and its gimbal candidates cut the
    circle into arcs on which membership is constant; each arc is classified at its midpoint. Arcs that do not
    overlap ``within[:within_count]`` (sorted intervals, the first may run past pi) are skipped: the caller
    wants the set only there (pass the full circle for all of it).
    """
    triple_p, triple_scalars, gimbal_tolerance = model[TRIPLE_P], model[TRIPLE_SCALARS], model[TOLERANCES][GIMBAL_TOL]
    coupled = model[COUPLED]
    with_coupled = triple_has_coupled(coupled, triple)
    count = triple_crossings(affine, model, triple, table, breakpoints, 0)
    count = sorted_cuts(breakpoints, coupled_crossings(affine, coupled, triple, lower, upper, breakpoints, count))
    counts[:] = 0
    open_end_0 = open_end_1 = -math.inf
    for k in range(count - 1):
        lo, hi = breakpoints[k], breakpoints[k + 1]
        if hi - lo <= 1e-15 or not overlaps(within, within_count, lo, hi):
            continue
        mid = 0.5 * (lo + hi)
        affine_at(affine, triple, math.sin(mid), math.cos(mid), m)
        for root in range(roots[0], roots[1] + 1):
            inside = triple_inside(m, triple_p, triple_scalars, gimbal_tolerance, triple, root, table, work)
            if inside < 0:
                inside = triple_within(m, model, triple, root, lower, upper, work)
            if inside and with_coupled:
                inside = triple_coupled_within(m, model, triple, root, lower, upper, work)
            if not inside:
                continue
            c = counts[root]
            open_end = open_end_0 if root == 0 else open_end_1
            if c > 0 and lo - open_end <= 1e-15:  # adjacent (a skipped sliver arc in between)
                sets[root, c - 1, 1] = hi
            elif c < MAX_INTERVALS:
                sets[root, c, 0] = lo
                sets[root, c, 1] = hi
                counts[root] = c + 1
            if root == 0:
                open_end_0 = hi
            else:
                open_end_1 = hi


@njit(cache=True, inline="always")
def overlaps(intervals, count, lo, hi):
    """Whether [lo, hi] (within [-pi, pi]) overlaps one of ``intervals[:count]`` (the first may run past pi)."""
    for c in range(count):
        if intervals[c, 0] < hi and lo < intervals[c, 1]:
            return True
        if intervals[c, 1] > math.pi and intervals[c, 0] < hi + TWO_PI and lo + TWO_PI < intervals[c, 1]:
            return True
    return False


@njit(cache=True, nogil=True)
def intersect(a, na, b, nb, out):
    """Intersection of two sorted disjoint interval lists into ``out``; returns its length."""
    i = j = count = 0
    while i < na and j < nb and count < out.shape[0]:
        lo, hi = max(a[i, 0], b[j, 0]), min(a[i, 1], b[j, 1])
        if hi - lo > 1e-15:
            out[count, 0], out[count, 1] = lo, hi
            count += 1
        if a[i, 1] < b[j, 1]:
            i += 1
        else:
            j += 1
    return count


@njit(cache=True, nogil=True, inline="always")
def triple_within(m, model, triple, root, lower, upper, work):
    """Whether root ``root`` of triple ``triple`` (0 shoulder, 1 wrist) puts its three joints in [lower, upper]."""
    v1, v2, v3, _, _, _ = root_values(
        m, model[TRIPLE_P], model[TRIPLE_SCALARS], model[JOINTS], model[TOLERANCES], triple, root, work
    )
    first = first_joint(triple)
    return (
        lower[first] <= v1 <= upper[first]
        and lower[first + 1] <= v2 <= upper[first + 1]
        and lower[first + 2] <= v3 <= upper[first + 2]
    )


@njit(cache=True, inline="always")
def triple_coupled_within(m, model, triple, root, lower, upper, work):
    """Whether root ``root`` of triple ``triple`` satisfies the triple's coupled limits (bounds of combination k
    at ``lower[DOF + k]``, ``upper[DOF + k]``)."""
    v1, _, v3, _, _, _ = root_values(
        m, model[TRIPLE_P], model[TRIPLE_SCALARS], model[JOINTS], model[TOLERANCES], triple, root, work
    )
    return triple_coupled_inside(v1, v3, m, model[COUPLED], triple, lower, upper, model[TOLERANCES][LIMIT_TOL])


@njit(cache=True, inline="always")
def triple_inside(m, triple_p, triple_scalars, gimbal_tolerance, triple, root, table, work):
    """:func:`triple_within` by the angles' cosines and sines (no atan2): 1 inside, 0 outside, -1 at a gimbal
    (where the shared angles decide: call :func:`triple_within`)."""
    c1, s1, c2, s2, c3, s3, _, singular = triple_directions(
        m, triple_p, triple_scalars, triple, root, gimbal_tolerance, work
    )
    if singular:
        return -1
    first = first_joint(triple)
    inside = (
        direction_within(c1, s1, table, first)
        and direction_within(c2, s2, table, first + 1)
        and direction_within(c3, s3, table, first + 2)
    )
    return 1 if inside else 0


@njit(cache=True, inline="always")
def join_wrap(intervals, count):
    """Join a set's pieces at -pi and pi into one interval [lo, hi + 2 pi] (in place); returns the new count.

    The joined interval comes first. A set covering the whole circle stays [-pi, pi].
    """
    if count < 2 or intervals[0, 0] != -math.pi or intervals[count - 1, 1] != math.pi:
        return count
    lo, hi = intervals[count - 1, 0], intervals[0, 1] + 2.0 * math.pi
    intervals[0, 0], intervals[0, 1] = lo, hi
    return count - 1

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

Hot loops take arrays whole with their indices and return scalars: in numba a view or a tuple of arrays
unpacked per call costs a reference count per array, more than the arithmetic of a triple solve.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from swivel.solvers.closed_form_kernel import (
    GIMBAL_TOL,
    HALF,
    JOINTS,
    LIMIT_TOL,
    LOWER,
    OFFSET,
    TOLERANCES,
    TRIPLE_COS_BASE,
    TRIPLE_DELTA,
    TRIPLE_P,
    TRIPLE_RHO,
    TRIPLE_SCALARS,
    TRIPLE_SIN_BASE,
    TWO_PI,
    UPPER,
    affine_at,
    affine_rate_at,
    arc_table,
    branch_index,
    direction_within,
    elbow_setup,
    pose_setup,
    representative,
    triple_angles,
    triple_directions,
    triple_rates,
    wrap_to_pi,
)

#: Capacity of the interval list per branch and of the breakpoint list per elbow branch.
#: A triple has at most 16 cut points (2 gimbal candidates, 2 roots of each of 6 limit equations, and +-pi), so
#: 15 arcs and at most 8 intervals per root; two such lists intersect in at most 15 intervals.
MAX_INTERVALS = 16
MAX_BREAKPOINTS = 80
#: Optimiser tolerance [rad] and coarse-grid density [points per full turn].
PHI_TOLERANCE = 1e-9
GRID_PER_TURN = 24
#: How much [normalised margin] a better max_margin optimum must beat the best one found for the level-set
#: check to look for it (below it, round-off slivers would cost rounds), and the most search rounds (one
#: round: local ascent, then the level-set check).
LEVEL_TOLERANCE = 1e-9
MAX_ROUNDS = 8
#: The elbow joint (0-based): its angle is the same for every phi.
ELBOW = 3
# Entries of ``weights``: the cost is w_margin * (-margin) + w_phi * dphi^2 + w_q * sum(q_weights * dq^2).
W_MARGIN, W_PHI, W_Q = range(3)


@njit(cache=True, inline="always")
def _add_roots(a, b, c, out, count):
    """Append the roots in (-pi, pi] of a sin(phi) + b cos(phi) + c = 0 to ``out``; returns the new count."""
    r = math.hypot(a, b)
    if r < 1e-15:
        return count
    ratio = -c / r
    if abs(ratio) > 1.0 + 1e-12 or count + 2 > out.shape[0]:
        return count
    psi = math.atan2(a, b)
    d = math.acos(min(max(ratio, -1.0), 1.0))
    out[count] = wrap_to_pi(psi + d)
    out[count + 1] = wrap_to_pi(psi - d)
    return count + 2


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
        joint = 4 * triple + local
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
            count = _add_roots(a, b, c, out, count)
    return count


@njit(cache=True, nogil=True)
def limit_crossings(affine, model, table, out, count):
    """Append the crossings of both triples."""
    count = triple_crossings(affine, model, 0, table, out, count)
    return triple_crossings(affine, model, 1, table, out, count)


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
def cost_of(q, phi, joints, weights, phi0, q_ref, q_weights):
    """The objective's cost of configuration q at swivel angle phi (lower is better)."""
    cost = 0.0
    if weights[W_MARGIN] != 0.0:
        cost -= weights[W_MARGIN] * limit_margin(q, joints, ELBOW)
    if weights[W_PHI] != 0.0:
        d = wrap_to_pi(phi - phi0)
        cost += weights[W_PHI] * d * d
    if weights[W_Q] != 0.0:
        for j in range(7):
            d = wrap_to_pi(q[j] - q_ref[j])
            cost += weights[W_Q] * q_weights[j] * d * d
    return cost


@njit(cache=True, nogil=True)
def branch_cost(phi, ctx):
    """Cost of one branch at phi; ``ctx`` is the :func:`branch_context` tuple (its ``q`` receives the joints)."""
    t4, affine, model, shoulder_root, wrist_root, weights, phi0, q_ref, q_weights, q, m, work = ctx
    branch_angles(phi, t4, affine, model, shoulder_root, wrist_root, q, m, work)
    return cost_of(q, phi, model[JOINTS], weights, phi0, q_ref, q_weights)


@njit(cache=True, inline="always")
def branch_context(t4, affine, model, shoulder_root, wrist_root, weights, phi0, q_ref, q_weights, q, m, work):
    """Everything the 1-D optimisers need about one branch of one pose, as one tuple."""
    return (t4, affine, model, shoulder_root, wrist_root, weights, phi0, q_ref, q_weights, q, m, work)


@njit(cache=True, inline="always")
def root_values(m, triple_p, triple_scalars, joints, tolerances, triple, root, work):
    """Joint values of one root of one triple (0 shoulder, 1 wrist) for m = P0^T R, shifted into the limits.

    Returns the triple's three values, cos t1 and sin t1 (see :func:`triple_angles`) and whether it is at a
    gimbal.
    """
    th1, th2, th3, c1, s1, singular = triple_angles(
        m, triple_p, triple_scalars, joints, triple, root, tolerances[GIMBAL_TOL], work
    )
    first, tolerance = 4 * triple, tolerances[LIMIT_TOL]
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
        first = 4 * triple
        q[first], q[first + 1], q[first + 2], _, _, _ = root_values(
            m, triple_p, triple_scalars, joints, tolerances, triple, root, work
        )
    q[3] = representative(t4 - joints[OFFSET, ELBOW], joints[LOWER, ELBOW], joints[UPPER, ELBOW], tolerances[LIMIT_TOL])


@njit(cache=True, nogil=True)
def root_angles(phi, affine, model, theta, m, work):
    """Joint values of both roots of both triples at phi, shifted into the limits: theta[triple, root, 3]."""
    triple_p, triple_scalars, joints, tolerances = (
        model[TRIPLE_P],
        model[TRIPLE_SCALARS],
        model[JOINTS],
        model[TOLERANCES],
    )
    s, c = math.sin(phi), math.cos(phi)
    for triple in range(2):
        affine_at(affine, triple, s, c, m)
        for root in range(2):
            theta[triple, root, 0], theta[triple, root, 1], theta[triple, root, 2], _, _, _ = root_values(
                m, triple_p, triple_scalars, joints, tolerances, triple, root, work
            )


@njit(cache=True, nogil=True)
def nearest_in_interval(lo, hi, phi0):
    """The point of [lo, hi] nearest to phi0 around the circle (closest_phi, exact)."""
    if lo <= phi0 <= hi:
        return phi0
    return lo if abs(wrap_to_pi(lo - phi0)) <= abs(wrap_to_pi(hi - phi0)) else hi


@njit(cache=True, nogil=True)
def brent_minimize(a, b, x, fx, ctx, tolerance):
    """Brent's bounded minimisation on [a, b] from the point x (cost fx) to ``tolerance`` [rad] (absolute).

    Returns the best point, its cost and the final bracket.

    Parabolic steps where the cost is smooth, golden-section steps at the kinks of the max-min margin.
    """
    golden_mean = 0.5 * (3.0 - math.sqrt(5.0))
    xf, nfc, fulc = x, x, x
    ffulc = fnfc = fx
    rat = e = 0.0
    tol1 = tolerance / 3.0
    tol2 = 2.0 * tol1
    xm = 0.5 * (a + b)
    for _ in range(200):
        if abs(xf - xm) <= tol2 - 0.5 * (b - a):
            break
        golden = True
        if abs(e) > tol1:
            golden = False
            r = (xf - nfc) * (fx - ffulc)
            qq = (xf - fulc) * (fx - fnfc)
            p = (xf - fulc) * qq - (xf - nfc) * r
            qq = 2.0 * (qq - r)
            if qq > 0.0:
                p = -p
            qq = abs(qq)
            r = e
            e = rat
            if abs(p) < abs(0.5 * qq * r) and p > qq * (a - xf) and p < qq * (b - xf):
                rat = p / qq
                x = xf + rat
                if (x - a) < tol2 or (b - x) < tol2:
                    rat = tol1 if xm >= xf else -tol1
            else:
                golden = True
        if golden:
            e = (a - xf) if xf >= xm else (b - xf)
            rat = golden_mean * e
        step = max(abs(rat), tol1)
        x = xf + (step if rat >= 0.0 else -step)
        fu = branch_cost(x, ctx)
        if fu <= fx:
            if x >= xf:
                a = xf
            else:
                b = xf
            fulc, ffulc = nfc, fnfc
            nfc, fnfc = xf, fx
            xf, fx = x, fu
        else:
            if x < xf:
                a = x
            else:
                b = x
            if fu <= fnfc or nfc == xf:
                fulc, ffulc = nfc, fnfc
                nfc, fnfc = x, fu
            elif fu <= ffulc or fulc in (xf, nfc):
                fulc, ffulc = x, fu
        xm = 0.5 * (a + b)
    return xf, fx, a, b


@njit(cache=True, nogil=True)
def brent_full(lo, hi, x, fx, ctx):
    x, fx, _, _ = brent_minimize(lo, hi, x, fx, ctx, PHI_TOLERANCE)
    return x, fx


@njit(cache=True, inline="always")
def margin_slopes(
    phi, affine, triple_p, triple_scalars, joints, tolerances, shoulder_root, wrist_root, q, m, m_rate, work, g, slope
):
    """Normalised margins g (7,) of the phi-dependent joints (others +inf) and their phi-derivatives at phi,
    for one branch (its joint values into q).

    Returns ``(active, ok)``: the joint with the smallest margin, and False where a triple is at a gimbal (its
    rates unbounded) or no joint depends on phi.
    """
    s, c = math.sin(phi), math.cos(phi)
    ok = True
    for triple in range(2):
        affine_at(affine, triple, s, c, m)
        affine_rate_at(affine, triple, s, c, m_rate)
        first = 4 * triple
        q[first], q[first + 1], q[first + 2], c1, s1, singular = root_values(
            m, triple_p, triple_scalars, joints, tolerances, triple, shoulder_root if triple == 0 else wrist_root, work
        )
        r1, r2, r3, finite = triple_rates(m, m_rate, triple_p, triple, c1, s1)
        ok = ok and finite and not singular
        for k in range(3):
            j = first + k
            rate = r1 if k == 0 else (r2 if k == 1 else r3)
            if has_margin(joints, j):
                half = joints[HALF, j]
                below, above = q[j] - joints[LOWER, j], joints[UPPER, j] - q[j]
                g[j] = min(below, above) / half
                slope[j] = (rate if below <= above else -rate) / half
            else:
                g[j], slope[j] = math.inf, 0.0
    g[ELBOW], slope[ELBOW] = math.inf, 0.0
    active, smallest = -1, math.inf
    for j in range(7):
        if g[j] < smallest:
            active, smallest = j, g[j]
    return active, ok and active >= 0


@njit(cache=True, nogil=True)
def ascend_margin(lo, hi, x, ctx, g, slope, previous_slope):
    """A local maximum of one branch's margin in (lo, hi) from x: ``(phi, margin)`` (margin -inf when no joint
    depends on phi).

    The margin is the smallest of smooth joint margins and does not exceed its value at x at either end (the
    ends of a level set), so a maximum lies ahead of x in the direction of its slope. Each step goes to where
    the joints' tangents predict the first turn: a kink (the active joint's tangent meets another's: Newton's
    step on m_a - m_b) or, with the previous point's slope of the same joint, a smooth maximum (a secant step
    on the slope); the bracket where the slope changes sign keeps every step inside (bisection otherwise).
    Near a gimbal (unbounded rates) Brent's method finishes.
    """
    _, affine, model, shoulder_root, wrist_root, weights, _, _, _, q, m, work = ctx
    triple_p, triple_scalars, joints, tolerances = (
        model[TRIPLE_P],
        model[TRIPLE_SCALARS],
        model[JOINTS],
        model[TOLERANCES],
    )
    m_rate = np.empty((3, 3))
    weight = weights[W_MARGIN]
    active, ok = margin_slopes(
        x, affine, triple_p, triple_scalars, joints, tolerances, shoulder_root, wrist_root, q, m, m_rate, work, g, slope
    )
    if active < 0:
        return x, -math.inf
    best_x, best = x, g[active]
    previous_x, previous_active = math.nan, -1
    for _ in range(60):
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
        for j in range(7):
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
        active, ok = margin_slopes(
            x,
            affine,
            triple_p,
            triple_scalars,
            joints,
            tolerances,
            shoulder_root,
            wrist_root,
            q,
            m,
            m_rate,
            work,
            g,
            slope,
        )
        if ok and g[active] > best:
            best_x, best = x, g[active]
    return best_x, best


@njit(cache=True, nogil=True)
def level_bounds(joints, level, lower, upper):
    """Bounds (7,) of the margin level set {phi : the margin of every phi-dependent joint >= level}."""
    for j in range(7):
        lower[j], upper[j] = joints[LOWER, j], joints[UPPER, j]
        if j != ELBOW and has_margin(joints, j):
            lower[j] += level * joints[HALF, j]
            upper[j] -= level * joints[HALF, j]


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


@njit(cache=True, nogil=True)
def branch_level_set(level, ctx, within, within_count, buffers, out):
    """Intervals (wrap joined) inside ``within`` where the branch's margin exceeds ``level``, into ``out``;
    returns their count."""
    _, affine, model, shoulder_root, wrist_root, _, _, _, _, _, m, work = ctx
    bounds, table, breakpoints, sets, set_counts, roots = buffers
    level_bounds(model[JOINTS], level, bounds[0], bounds[1])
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
def maximise_margin(intervals, count, ctx, buffers, candidates, previous, g, slope, previous_slope):
    """The global maximum of one branch's margin over its feasible intervals: ``(phi, cost)``.

    Each round ascends from the widest interval of the candidate set to a local maximum (:func:`ascend_margin`),
    then computes exactly, as for the feasible set but with the limits moved inwards, the set where the margin
    exceeds the best found by ``LEVEL_TOLERANCE``: when it is empty the optimum is global, otherwise it is the
    next round's candidate set (inside the last one: the level only rises, so the search narrows).
    """
    weight = ctx[5][W_MARGIN]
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
        phi, margin = ascend_margin(lo, hi, start, ctx, g, slope, previous_slope)
        if margin == -math.inf:  # no joint depends on phi: margin 1 everywhere, the smallest phi is chosen
            return intervals[0, 0], -weight
        if margin > best_margin:
            best_phi, best_margin = phi, margin
        if best_margin + LEVEL_TOLERANCE >= 1.0:
            break  # no margin exceeds 1 (every joint centred)
        previous[:n] = candidates[:n]
        n = branch_level_set(best_margin + LEVEL_TOLERANCE, ctx, previous, n, buffers, candidates)
    return wrap_to_pi(best_phi), -weight * best_margin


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
    weights,
    phi0,
    q_ref,
    q_weights,
    best_phi,
    best_cost,
    q,
    m,
    work,
    theta,
):
    """Best phi of the four branches of one elbow root (``branches[k]`` has roots ``roots[k]``).

    closest_phi alone is exact per interval, max_margin alone global by level sets (:func:`maximise_margin`).
    Otherwise one coarse grid over the union of the feasible intervals (plus every interval's midpoint and
    ends) prices all four branches per evaluation, and Brent's method refines each branch's best grid point
    within its grid cell. ``buffers``: scratch for the level sets.
    """
    triple_p, triple_scalars, joints, tolerances = (
        model[TRIPLE_P],
        model[TRIPLE_SCALARS],
        model[JOINTS],
        model[TOLERANCES],
    )
    exact_phi = weights[W_MARGIN] == 0.0 and weights[W_Q] == 0.0
    pure_margin = weights[W_PHI] == 0.0 and weights[W_Q] == 0.0
    if pure_margin:
        g, slope, previous_slope = np.empty(7), np.empty(7), np.empty(7)
        candidates, previous = np.empty((MAX_INTERVALS, 2)), np.empty((MAX_INTERVALS, 2))
        for k in range(4):
            b = branches[k]
            if counts[b] == 0:
                continue
            ctx = branch_context(
                t4, affine, model, roots[k, 0], roots[k, 2], weights, phi0, q_ref, q_weights, q, m, work
            )
            best_phi[b], best_cost[b] = maximise_margin(
                intervals[b], counts[b], ctx, buffers, candidates, previous, g, slope, previous_slope
            )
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
                root_angles(phi, affine, model, theta, m, work)
                q[0:3], q[3], q[4:7] = theta[0, roots[k, 0]], elbow_q, theta[1, roots[k, 2]]
                cost = cost_of(q, phi, joints, weights, phi0, q_ref, q_weights)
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
                cost = cost_of(q, phi, joints, weights, phi0, q_ref, q_weights)
                if cost < best_cost[b]:
                    best_cost[b], best_phi[b] = cost, phi
                    cell[k, 0], cell[k, 1] = max(lo, phi - h), min(hi, phi + h)
    for k in range(4):
        b = branches[k]
        if math.isnan(cell[k, 0]):
            continue
        ctx = branch_context(t4, affine, model, roots[k, 0], roots[k, 2], weights, phi0, q_ref, q_weights, q, m, work)
        phi, cost = brent_full(cell[k, 0], cell[k, 1], best_phi[b], best_cost[b], ctx)
        if cost <= best_cost[b]:
            best_cost[b], best_phi[b] = cost, phi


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
    count = sorted_cuts(breakpoints, triple_crossings(affine, model, triple, table, breakpoints, 0))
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
    first = 4 * triple
    return (
        lower[first] <= v1 <= upper[first]
        and lower[first + 1] <= v2 <= upper[first + 1]
        and lower[first + 2] <= v3 <= upper[first + 2]
    )


@njit(cache=True, inline="always")
def triple_inside(m, triple_p, triple_scalars, gimbal_tolerance, triple, root, table, work):
    """:func:`triple_within` by the angles' cosines and sines (no atan2): 1 inside, 0 outside, -1 at a gimbal
    (where the shared angles decide: call :func:`triple_within`)."""
    c1, s1, c2, s2, c3, s3, _, singular = triple_directions(
        m, triple_p, triple_scalars, triple, root, gimbal_tolerance, work
    )
    if singular:
        return -1
    first = 4 * triple
    inside = (
        direction_within(c1, s1, table, first)
        and direction_within(c2, s2, table, first + 1)
        and direction_within(c3, s3, table, first + 2)
    )
    return 1 if inside else 0


@njit(cache=True, nogil=True)
def diagnose(
    n,
    affine,
    t4s,
    model,
    limit_table,
    breakpoints,
    q,
    m,
    work,
    joint_ever_within_out,
    closest_q_out,
    closest_phi_out,
    closest_violation_out,
):
    """For an infeasible pose: which joints are ever inside their limits, and the least-violating configuration
    among the arc midpoints of every branch."""
    joints = model[JOINTS]
    for elbow_root in range(2):
        count = sorted_cuts(breakpoints, limit_crossings(affine[elbow_root], model, limit_table, breakpoints, 0))
        for k in range(count - 1):
            if breakpoints[k + 1] - breakpoints[k] <= 1e-15:
                continue
            mid = 0.5 * (breakpoints[k] + breakpoints[k + 1])
            for shoulder_root in range(2):
                for wrist_root in range(2):
                    branch_angles(
                        mid, t4s[elbow_root], affine[elbow_root], model, shoulder_root, wrist_root, q, m, work
                    )
                    for j in range(7):
                        if joints[LOWER, j] <= q[j] <= joints[UPPER, j]:
                            joint_ever_within_out[n, j] = True
                    violation = limit_violation(q, joints)
                    if violation < closest_violation_out[n]:
                        closest_violation_out[n] = violation
                        closest_phi_out[n] = mid
                        closest_q_out[n] = q


@njit(cache=True, nogil=True)
def resolve_batch(
    poses,
    model,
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
    reachable_out,
    reach_excess_out,
    joint_ever_within_out,
    closest_q_out,
    closest_phi_out,
    closest_violation_out,
):
    """Feasible phi intervals of every branch and the best phi per branch, for each pose.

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
    q = np.empty(7)
    sequence_weights = np.array([0.0, 0.0, 1.0])
    both_roots = np.array([0, 1])
    circle = np.array([[-math.pi, math.pi]])
    limit_table = np.empty((7, 5))
    arc_table(joints[LOWER], joints[UPPER], joints[OFFSET], limit_table)
    level_buffers = (
        np.empty((2, 7)),
        np.empty((7, 5)),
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
        joint_ever_within_out[n, :] = False
        closest_violation_out[n] = math.inf
        if not reachable:
            have_previous = False
            continue
        use_sequence = sequence and have_previous
        pose_weights = sequence_weights if use_sequence else weights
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
                    joints[LOWER],
                    joints[UPPER],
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
        if not feasible_somewhere:
            diagnose(
                n,
                affine,
                t4s,
                model,
                limit_table,
                breakpoints,
                q,
                m,
                triple_work,
                joint_ever_within_out,
                closest_q_out,
                closest_phi_out,
                closest_violation_out,
            )
        # Joint values at each branch's best phi (recomputed: the optimiser's buffer holds its last trial).
        best_branch, best_cost = -1, math.inf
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
            if best_branch < 0 or best_cost_out[n, branch] < best_cost - 1e-12 * max(1.0, abs(best_cost)):
                best_branch, best_cost = branch, best_cost_out[n, branch]
        if best_branch >= 0:
            reference[:] = best_q_out[n, best_branch]
            have_previous = True
        else:
            have_previous = False

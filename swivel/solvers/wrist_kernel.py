"""Compiled pieces of the wrist region (:class:`~swivel.kinematics.model.WristRegion`): its margin, its
phi-slope and its exact crossings along the self-motion.

``v`` is the axis of joint 5 (the forearm's long axis) seen in the frame of joint 7: the third row of the wrist
triple's ``M = Rz(t5) P1 Rz(t6) P2 Rz(t7)``, so a function of t6 and t7 only, the same for both wrist roots,
and affine in (sin phi, cos phi) along the self-motion. In the region frame (``v_r = Q v``) the region at
scale s is, in the quadrant (sign x, sign y) with that side's limits F, D:
``(x / tan(s F))^2 + (y / tan(s D))^2 <= z^2``, z > 0 (s = 1: the limits). The margin is ``1 - s*`` with s*
the scale whose boundary passes through v: 1 at neutral, 0 on the boundary, ``1 - q6 / F`` on the q6 axis;
its level set ``margin >= L`` is the region at scale ``1 - L`` (exact level sets for ``max_margin``).

A crossing of the boundary at scale s is a zero of the quadratic form ``v_r^T diag(1/a^2, 1/b^2, -1) v_r``
(a = tan(s F), b = tan(s D)), a trigonometric polynomial of degree 2 in phi: with t = tan((phi - phi0) / 2)
a quartic in t, whose real roots are isolated by the roots of its derivatives (closed-form quadratic, then
bracketed monotone pieces) and polished by Newton in phi. The quadrant switches (x = 0, y = 0) are
``a sin + b cos + c`` roots. Roots of a quadrant's form outside that quadrant are extra cuts (harmless: each
arc between cuts is classified at its midpoint).

Row layout (a row of the coupled table, ``coupled_kernel``): columns from ``W_P`` on, below.
"""

from __future__ import annotations

import math

from numba import njit

from swivel.solvers.closed_form_kernel import add_roots, wrap_to_pi

#: Columns of a region row: P1^T e_z (3), P2^T row-major (9), Q row-major (9), offsets of joints 6, 7 (2), the
#: limits [rad] of the +x, -x, +y, -y sides (4, positive).
W_P, W_H, W_Q, W_OFFSETS, W_LIMITS = 8, 11, 20, 29, 31
REGION_COLUMNS = 35
#: Cut points one region adds to its triple: 4 quadrant forms with at most 4 roots each, 2 quadrant switches.
REGION_CUTS = 20
#: Largest tilt limit used in a form [rad] (a scaled limit at 90 deg would make its tangent infinite).
_MAX_TILT = 0.5 * math.pi - 1e-9


@njit(cache=True, inline="always")
def region_frame(wx, wy, wz, row):
    """``Q w``: a direction in the frame of joint 7 seen in the region frame."""
    q = W_Q
    x = row[q] * wx + row[q + 1] * wy + row[q + 2] * wz
    y = row[q + 3] * wx + row[q + 4] * wy + row[q + 5] * wz
    z = row[q + 6] * wx + row[q + 7] * wy + row[q + 8] * wz
    return x, y, z


@njit(cache=True, inline="always")
def region_direction(q6, q7, row):
    """v (the forearm axis seen from the hand) in the region frame for joint values q6, q7 [rad]."""
    t6, t7 = q6 + row[W_OFFSETS], q7 + row[W_OFFSETS + 1]
    c6, s6, c7, s7 = math.cos(t6), math.sin(t6), math.cos(t7), math.sin(t7)
    p0, p1, p2 = row[W_P], row[W_P + 1], row[W_P + 2]
    a0, a1, a2 = c6 * p0 + s6 * p1, -s6 * p0 + c6 * p1, p2  # Rz(-t6) P1^T e_z
    h = W_H
    b0 = row[h] * a0 + row[h + 1] * a1 + row[h + 2] * a2  # P2^T a
    b1 = row[h + 3] * a0 + row[h + 4] * a1 + row[h + 5] * a2
    b2 = row[h + 6] * a0 + row[h + 7] * a1 + row[h + 8] * a2
    return region_frame(c7 * b0 + s7 * b1, -s7 * b0 + c7 * b1, b2, row)  # Q Rz(-t7) b


@njit(cache=True, inline="always")
def quadrant_limits(x, y, row):
    """The limits (F, D) [rad] of the quadrant of (x, y)."""
    f = row[W_LIMITS] if x >= 0.0 else row[W_LIMITS + 1]
    d = row[W_LIMITS + 2] if y >= 0.0 else row[W_LIMITS + 3]
    return f, d


@njit(cache=True, inline="always")
def _form(sigma, big_x, big_y, f, d):
    """h(sigma) = (X / tan(sigma F))^2 + (Y / tan(sigma D))^2 and its derivative in sigma."""
    sf, cf, sd, cd = math.sin(sigma * f), math.cos(sigma * f), math.sin(sigma * d), math.cos(sigma * d)
    ux, uy = big_x * cf / sf, big_y * cd / sd
    h = ux * ux + uy * uy
    dh = -2.0 * (big_x * big_x * f * cf / (sf * sf * sf) + big_y * big_y * d * cd / (sd * sd * sd))
    return h, dh


@njit(cache=True, inline="always")
def _fallback(x, y, z, cap):
    """Margin far outside (no scale up to ``cap`` reaches v): ``1 - cap - tilt / pi``, below every other."""
    return 1.0 - cap - math.atan2(math.hypot(x, y), z) / math.pi


@njit(cache=True, nogil=True)
def region_scale(x, y, z, row):
    """``(s*, F, D, ok)``: the scale s* whose boundary passes through v = (x, y, z) (region frame), the
    quadrant's limits, and False where no scale reaches v (z <= 0 or beyond the cap): then s* is the cap."""
    f, d = quadrant_limits(x, y, row)
    cap = _MAX_TILT / max(f, d)
    rho = math.hypot(x, y)
    if z <= 0.0:
        return cap, f, d, False
    if rho == 0.0:
        return 0.0, f, d, True
    big_x, big_y = abs(x) / z, abs(y) / z
    h_cap, _ = _form(cap, big_x, big_y, f, d)
    if h_cap > 1.0:
        return cap, f, d, False
    # start: the tilt over the boundary's tilt in this azimuth (exact on the axes)
    cx, cy = abs(x) / rho, abs(y) / rho
    boundary = math.atan(1.0 / math.hypot(cx / math.tan(f), cy / math.tan(d)))
    lo, hi = 0.0, cap
    sigma = min(max(math.atan2(rho, z) / boundary, 1e-300), cap)
    for _ in range(80):
        h, dh = _form(sigma, big_x, big_y, f, d)
        if h > 1.0:
            lo = sigma
        else:
            hi = sigma
        step = (h - 1.0) / dh if dh != 0.0 else 0.0
        candidate = sigma - step
        if not lo < candidate < hi:
            candidate = 0.5 * (lo + hi)
        if abs(candidate - sigma) <= 1e-16 * max(1.0, sigma) or hi - lo <= 1e-16:
            sigma = candidate
            break
        sigma = candidate
    return sigma, f, d, True


@njit(cache=True, inline="always")
def region_margin(x, y, z, row):
    """Normalised margin of v = (x, y, z) (region frame) to the region: 1 - s* (1 neutral, 0 on the boundary,
    < 0 outside)."""
    sigma, _, _, ok = region_scale(x, y, z, row)
    if ok:
        return 1.0 - sigma
    return _fallback(x, y, z, sigma)


@njit(cache=True, nogil=True)
def region_margin_slope(x, y, z, dx, dy, dz, row):
    """The margin of v = (x, y, z) and its derivative along v' = (dx, dy, dz) (region frame)."""
    sigma, f, d, ok = region_scale(x, y, z, row)
    if not ok:
        rho = math.hypot(x, y)
        rate = 0.0
        if rho > 0.0:
            rate = ((x * dx + y * dy) / rho * z - rho * dz) / (rho * rho + z * z)
        return _fallback(x, y, z, sigma), -rate / math.pi
    if sigma == 0.0:
        return 1.0, 0.0
    sx, sy = (1.0 if x >= 0.0 else -1.0), (1.0 if y >= 0.0 else -1.0)
    big_x, big_y = sx * x / z, sy * y / z
    rate_x, rate_y = sx * (dx * z - x * dz) / (z * z), sy * (dy * z - y * dz) / (z * z)
    tf, td = math.tan(sigma * f), math.tan(sigma * d)
    _, dh = _form(sigma, big_x, big_y, f, d)
    dh_dphi = 2.0 * big_x / (tf * tf) * rate_x + 2.0 * big_y / (td * td) * rate_y
    return 1.0 - sigma, dh_dphi / dh  # d(1 - s*)/dphi = (dh/dphi) / (dh/ds)


# ------------------------------------------------------------------------------------------- crossings
@njit(cache=True, inline="always")
def _poly(c, degree, t):
    """p(t) and p'(t) of the polynomial with coefficients c[0..degree] (c[i]: of t^i)."""
    p, dp = c[degree], 0.0
    for i in range(degree - 1, -1, -1):
        dp = dp * t + p
        p = p * t + c[i]
    return p, dp


@njit(cache=True, nogil=True)
def _monotone_root(c, degree, lo, hi, p_lo):
    """The root of a polynomial monotone on [lo, hi] with a sign change (p(lo) = p_lo): Newton kept inside
    the bracket, bisection otherwise."""
    t = 0.5 * (lo + hi)
    for _ in range(200):
        p, dp = _poly(c, degree, t)
        if p == 0.0:
            return t
        if (p > 0.0) == (p_lo > 0.0):
            lo = t
        else:
            hi = t
        candidate = t - p / dp if dp != 0.0 else 0.5 * (lo + hi)
        if not lo < candidate < hi:
            candidate = 0.5 * (lo + hi)
        if abs(candidate - t) <= 1e-15 * max(1.0, abs(t)) or hi - lo <= 1e-15 * max(1.0, abs(t)):
            return candidate
        t = candidate
    return t


@njit(cache=True, nogil=True)
def _roots_between(c, degree, knots, knot_count, out):
    """Real roots of a polynomial in each piece between consecutive sorted ``knots`` (where it is monotone),
    and the knots where it vanishes (tangency, to round-off), into ``out``; returns their count."""
    count = 0
    scale = 0.0
    for i in range(degree + 1):
        scale = max(scale, abs(c[i]))
    p_prev, _ = _poly(c, degree, knots[0])
    for k in range(knot_count - 1):
        p_next, _ = _poly(c, degree, knots[k + 1])
        if (p_prev < 0.0) != (p_next < 0.0) and p_prev != 0.0 and p_next != 0.0:
            out[count] = _monotone_root(c, degree, knots[k], knots[k + 1], p_prev)
            count += 1
        elif 0 < k + 1 < knot_count - 1 and abs(p_next) <= 1e-13 * scale:
            out[count] = knots[k + 1]
            count += 1
        p_prev = p_next
    return count


@njit(cache=True, nogil=True)
def quartic_real_roots(c, out, scratch):
    """Real roots of ``c[4] t^4 + ... + c[0]`` (c[4] != 0) into ``out``; returns their count (at most 4).

    The roots of p''' (linear) and p'' (quadratic) are closed-form; between them p' is monotone, so its roots
    are bracketed; between those p is monotone, so are its. Everything inside the Cauchy bound.
    """
    bound = 0.0
    for i in range(4):
        bound = max(bound, abs(c[i] / c[4]))
    bound = 1.0 + bound
    knots, d1, found = scratch[0], scratch[1], scratch[2]
    # roots of p'' = 12 c4 t^2 + 6 c3 t + 2 c2 (stable quadratic formula)
    a2, a1, a0 = 12.0 * c[4], 6.0 * c[3], 2.0 * c[2]
    n = 0
    knots[n] = -bound
    n += 1
    disc = a1 * a1 - 4.0 * a2 * a0
    if disc > 0.0:
        qq = -0.5 * (a1 + math.copysign(math.sqrt(disc), a1))
        r1, r2 = qq / a2, (a0 / qq if qq != 0.0 else -a1 / a2)
        for r in (min(r1, r2), max(r1, r2)):
            if -bound < r < bound:
                knots[n] = r
                n += 1
    knots[n] = bound
    n += 1
    d1[0], d1[1], d1[2], d1[3] = c[1], 2.0 * c[2], 3.0 * c[3], 4.0 * c[4]
    m = _roots_between(d1, 3, knots, n, found)  # the critical points of p
    knots[0] = -bound
    for i in range(m):
        knots[i + 1] = found[i]
    knots[m + 1] = bound
    return _roots_between(c, 4, knots, m + 2, out)


@njit(cache=True, inline="always")
def _form_at(vs, vc, v0, weights, s, c):
    """Q(phi) = v^T diag(weights) v and dQ/dphi for v = vs sin + vc cos + v0 (rows: x, y, z)."""
    q, dq = 0.0, 0.0
    for i in range(3):
        v = vs[i] * s + vc[i] * c + v0[i]
        dv = vs[i] * c - vc[i] * s
        q += weights[i] * v * v
        dq += 2.0 * weights[i] * v * dv
    return q, dq


@njit(cache=True, nogil=True)
def form_crossings(vs, vc, v0, weights, scratch, out, count):
    """Append the phi in (-pi, pi] where ``v^T diag(weights) v = 0`` (v = vs sin + vc cos + v0); returns the
    new count. The quartic is taken about the phi0 (of four) where the form is largest, so that its leading
    coefficient Q(phi0 + pi) is not small."""
    best, phi0 = -1.0, 0.0
    for k in range(4):
        angle = 0.5 * math.pi * k
        q, _ = _form_at(vs, vc, v0, weights, math.sin(angle + math.pi), math.cos(angle + math.pi))
        if abs(q) > best:
            best, phi0 = abs(q), angle
    if best <= 1e-300:
        return count
    cs, sn = math.cos(phi0), math.sin(phi0)
    aa = ab = ac = bb = bc = cc = 0.0  # the form's products of A, B, C (A: sin, B: cos terms about phi0)
    for i in range(3):
        a, b = vs[i] * cs - vc[i] * sn, vs[i] * sn + vc[i] * cs
        w = weights[i]
        aa += w * a * a
        ab += w * a * b
        ac += w * a * v0[i]
        bb += w * b * b
        bc += w * b * v0[i]
        cc += w * v0[i] * v0[i]
    coefficients = scratch[3]
    coefficients[0] = bb + cc + 2.0 * bc
    coefficients[1] = 4.0 * ab + 4.0 * ac
    coefficients[2] = 4.0 * aa - 2.0 * bb + 2.0 * cc
    coefficients[3] = 4.0 * ac - 4.0 * ab
    coefficients[4] = bb + cc - 2.0 * bc
    roots = scratch[4]
    n = quartic_real_roots(coefficients, roots, scratch)
    for k in range(n):
        if count >= out.shape[0]:
            break
        phi = phi0 + 2.0 * math.atan(roots[k])
        for _ in range(2):  # Newton polish on the trigonometric form
            q, dq = _form_at(vs, vc, v0, weights, math.sin(phi), math.cos(phi))
            if dq == 0.0:
                break
            better = phi - q / dq
            q_better, _ = _form_at(vs, vc, v0, weights, math.sin(better), math.cos(better))
            if abs(q_better) >= abs(q):
                break
            phi = better
        out[count] = wrap_to_pi(phi)
        count += 1
    return count


@njit(cache=True, nogil=True)
def region_crossings(affine, row, level, scratch, out, count):
    """Append every phi where v crosses the boundary of the region at scale ``1 - level`` (the region at
    level 0), and its quadrant switches; ``affine``: the wrist triple's sin, cos and constant terms of M.
    Returns the new count."""
    vs, vc, v0, weights = scratch[5], scratch[6], scratch[7], scratch[8]
    for term in range(3):
        target = vs if term == 0 else (vc if term == 1 else v0)
        x, y, z = region_frame(affine[term, 2, 0], affine[term, 2, 1], affine[term, 2, 2], row)
        target[0], target[1], target[2] = x, y, z
    count = add_roots(vs[0], vc[0], v0[0], out, count)
    count = add_roots(vs[1], vc[1], v0[1], out, count)
    scale = 1.0 - level
    for side_x in range(2):
        for side_y in range(2):
            a = math.tan(min(scale * row[W_LIMITS + side_x], _MAX_TILT))
            b = math.tan(min(scale * row[W_LIMITS + 2 + side_y], _MAX_TILT))
            if a <= 0.0 or b <= 0.0:
                continue
            weights[0], weights[1], weights[2] = 1.0 / (a * a), 1.0 / (b * b), -1.0
            if count + 4 > out.shape[0]:
                return count
            count = form_crossings(vs, vc, v0, weights, scratch, out, count)
    return count


@njit(cache=True, nogil=True)
def region_margin_batch(q6, q7, row, out):
    """The region margins of joint values q6, q7 (N,) [rad] into ``out`` (N,)."""
    for n in range(q6.shape[0]):
        x, y, z = region_direction(q6[n], q7[n], row)
        out[n] = region_margin(x, y, z, row)

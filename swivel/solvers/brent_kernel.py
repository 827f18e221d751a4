"""Compiled 1-D minimisation of one branch's cost over phi: Brent's bounded method, and the exact nearest
point of an interval (``closest_phi``)."""

from __future__ import annotations

import math

from numba import njit

from swivel.solvers.branch_kernel import (
    branch_cost,
)
from swivel.solvers.closed_form_kernel import (
    wrap_to_pi,
)

#: Optimiser tolerance [rad].
PHI_TOLERANCE = 1e-9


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

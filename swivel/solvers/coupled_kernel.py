"""Compiled pieces of the coupled limits (limits on ``c1 (q_a + sign q_c)``, the outer joints of one triple).

The method is :mod:`swivel.solvers.coupled`'s: the rotation (sign +1) or reflection (sign -1) part of the
upper-left 2x2 block of a triple's matrix ``M = Rz(t1) P1 Rz(t2) P2 Rz(t3)`` turns by ``t1 + sign t3``, so a
bound K of the combination is met exactly where ``Im(z(M) e^{-ik}) = 0`` with ``k = c1 K + phase``. Along
the self-motion M is affine in (sin phi, cos phi), so that condition is ``a sin(phi) + b cos(phi) + c = 0``.

``coupled`` is a table (L, ``COUPLED_COLUMNS``), one row per limit, columns named below; it is the last entry
of the redundancy kernels' model tuple (:data:`COUPLED`). Bounds arrays of the interval kernels hold the
seven joints' bounds and then the L combinations' bounds: combination k is entry ``DOF + k``.

A row of kind ``KIND_REGION`` is a wrist region (``wrist_kernel``) instead: its "bound" ``lower[DOF + k]`` is
the margin level (0: the region itself; ``C_LOWER`` 0 and ``C_HALF`` 1, so the margin level sets move it like a
combination's bound), and every function below dispatches on the kind.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from swivel.solvers.closed_form_kernel import TWO_PI, add_roots, first_joint
from swivel.solvers.wrist_kernel import (
    REGION_COLUMNS,
    region_crossings,
    region_direction,
    region_frame,
    region_margin,
    region_margin_slope,
)

#: Joints of a chain the closed form solves; combination k's bounds follow the joints' in a bounds array.
DOF = 7
#: Entry of the redundancy kernels' model tuple (after ``closed_form_kernel``'s nine) holding the table.
COUPLED = 9
# Columns of the ``coupled`` table.
C_TRIPLE, C_FIRST_SIGN, C_PAIR_SIGN, C_PHASE, C_LOWER, C_UPPER, C_HALF, C_KIND = range(8)
COUPLED_COLUMNS = REGION_COLUMNS
#: Kinds of row (column ``C_KIND``): a combination of two outer joints, or a wrist region (``wrist_kernel``).
KIND_COMBINATION, KIND_REGION = 0, 1
#: The joints (0-based) a wrist region depends on.
REGION_JOINTS = (5, 6)


@njit(cache=True, inline="always")
def combination_raw(q1, q3, coupled, k):
    """``c1 (q1 + sign q3)`` [rad] of limit k, unwrapped, for the outer joint values q1, q3 of its triple."""
    return coupled[k, C_FIRST_SIGN] * (q1 + coupled[k, C_PAIR_SIGN] * q3)


@njit(cache=True, inline="always")
def outer_joints(coupled, k):
    """0-based indices of the two joints limit k combines."""
    first = first_joint(int(coupled[k, C_TRIPLE]))
    return first, first + 2


@njit(cache=True, inline="always")
def raw_inside(raw, lower, upper, tolerance):
    """Whether the angle ``raw`` lies in [lower, upper] modulo 2 pi (within ``tolerance`` at both ends)."""
    return (raw - (lower - tolerance)) % TWO_PI <= upper - lower + 2.0 * tolerance


@njit(cache=True, inline="always")
def raw_margin(raw, lower, upper, half):
    """Normalised margin of the angle ``raw`` to [lower, upper] modulo 2 pi (1 centred, < 0 outside)."""
    value = lower + (raw - lower) % TWO_PI
    if value <= upper:
        return min(value - lower, upper - value) / half
    return -min(value - upper, lower + TWO_PI - value) / half


@njit(cache=True, inline="always")
def coupled_margin(q, coupled):
    """Smallest normalised margin of configuration q (7,) to the coupled limits (1 when there are none)."""
    margin = 1.0
    for k in range(coupled.shape[0]):
        margin = min(margin, row_margin(q, coupled, k))
    return margin


@njit(cache=True, inline="always")
def row_margin(q, coupled, k):
    """Normalised margin of configuration q (7,) to row k of the table (a combination or a region)."""
    if coupled[k, C_KIND] == KIND_REGION:
        x, y, z = region_direction(q[REGION_JOINTS[0]], q[REGION_JOINTS[1]], coupled[k])
        return region_margin(x, y, z, coupled[k])
    a, c = outer_joints(coupled, k)
    raw = combination_raw(q[a], q[c], coupled, k)
    return raw_margin(raw, coupled[k, C_LOWER], coupled[k, C_UPPER], coupled[k, C_HALF])


@njit(cache=True, inline="always")
def row_inside(q, coupled, k, lower, upper, tolerance):
    """Whether q (7,) satisfies row k with its bounds at ``lower[DOF + k]``, ``upper[DOF + k]`` (a region: its
    margin is at least the level ``lower[DOF + k]``)."""
    if coupled[k, C_KIND] == KIND_REGION:
        return row_margin(q, coupled, k) >= lower[DOF + k] - tolerance
    a, c = outer_joints(coupled, k)
    return raw_inside(combination_raw(q[a], q[c], coupled, k), lower[DOF + k], upper[DOF + k], tolerance)


@njit(cache=True, inline="always")
def row_margin_slope(q, rates, m, m_rate, coupled, k):
    """Row k's margin at one branch and its phi-derivative: q, rates: the joints and their phi-rates; m,
    m_rate: the wrist triple's M and its phi-rate (a region reads v from M's third row)."""
    if coupled[k, C_KIND] == KIND_REGION:
        x, y, z = region_frame(m[2, 0], m[2, 1], m[2, 2], coupled[k])
        dx, dy, dz = region_frame(m_rate[2, 0], m_rate[2, 1], m_rate[2, 2], coupled[k])
        return region_margin_slope(x, y, z, dx, dy, dz, coupled[k])
    a, c = outer_joints(coupled, k)
    raw = combination_raw(q[a], q[c], coupled, k)
    lower, upper, half = coupled[k, C_LOWER], coupled[k, C_UPPER], coupled[k, C_HALF]
    rate = combination_raw(rates[a], rates[c], coupled, k)
    value = lower + (raw - lower) % TWO_PI
    return raw_margin(raw, lower, upper, half), (rate if value - lower <= upper - value else -rate) / half


@njit(cache=True, inline="always")
def coupled_violation(q, coupled):
    """Largest normalised violation of the coupled limits by q (7,) (0 when inside all)."""
    return max(0.0, -coupled_margin(q, coupled))


@njit(cache=True, inline="always")
def triple_has_coupled(coupled, triple):
    """Whether some coupled limit combines joints of triple ``triple``."""
    for k in range(coupled.shape[0]):
        if int(coupled[k, C_TRIPLE]) == triple:
            return True
    return False


@njit(cache=True, inline="always")
def triple_coupled_inside(v1, v3, m, coupled, triple, lower, upper, tolerance):
    """Whether the outer joint values v1, v3 of triple ``triple`` (M: m) satisfy its coupled limits, with the
    bounds of row k at ``lower[DOF + k]``, ``upper[DOF + k]``."""
    for k in range(coupled.shape[0]):
        if int(coupled[k, C_TRIPLE]) != triple:
            continue
        if coupled[k, C_KIND] == KIND_REGION:
            x, y, z = region_frame(m[2, 0], m[2, 1], m[2, 2], coupled[k])
            if region_margin(x, y, z, coupled[k]) < lower[DOF + k] - tolerance:
                return False
            continue
        if not raw_inside(combination_raw(v1, v3, coupled, k), lower[DOF + k], upper[DOF + k], tolerance):
            return False
    return True


@njit(cache=True, nogil=True)
def coupled_crossings(affine, coupled, triple, lower, upper, out, count):
    """Append every phi at which a coupled combination of triple ``triple`` meets one of its bounds
    (``lower[DOF + k]``, ``upper[DOF + k]``); ``affine[triple]``: the sin, cos and constant terms of M(phi).
    Returns the new count. Each bound gives the roots of one ``a sin + b cos + c = 0`` (both roots of the
    triple have the same M, so the same roots). A region row adds its crossings at its level instead."""
    scratch = np.empty((0, 0))
    for k in range(coupled.shape[0]):
        if int(coupled[k, C_TRIPLE]) != triple:
            continue
        if coupled[k, C_KIND] == KIND_REGION:
            if scratch.shape[0] == 0:
                scratch = np.empty((9, 8))
            count = region_crossings(affine[triple], coupled[k], lower[DOF + k], scratch, out, count)
            continue
        sign = coupled[k, C_PAIR_SIGN]
        for end in range(2):
            bound = lower[DOF + k] if end == 0 else upper[DOF + k]
            phase = coupled[k, C_FIRST_SIGN] * bound + coupled[k, C_PHASE]
            cos_k, sin_k = math.cos(phase), math.sin(phase)
            a = _rotated_imaginary(affine, triple, 0, sign, cos_k, sin_k)
            b = _rotated_imaginary(affine, triple, 1, sign, cos_k, sin_k)
            c = _rotated_imaginary(affine, triple, 2, sign, cos_k, sin_k)
            count = add_roots(a, b, c, out, count)
    return count


@njit(cache=True, inline="always")
def _rotated_imaginary(affine, triple, term, sign, cos_k, sin_k):
    """``Im(z e^{-ik})`` of term ``term`` (0 sin, 1 cos, 2 constant) of M's block part z (rotation: sign +1)."""
    real = 0.5 * (affine[triple, term, 0, 0] + sign * affine[triple, term, 1, 1])
    imaginary = 0.5 * (affine[triple, term, 1, 0] - sign * affine[triple, term, 0, 1])
    return imaginary * cos_k - real * sin_k

"""Compiled inner loops of the closed-form SRS solver (see ``closed_form.py`` for the method and the API).

Every joint angle along the self-motion is a closed-form function of the swivel angle phi: the orientation of
joint frame 3 is affine in (sin phi, cos phi), ``R_J3 = A sin(phi) + B cos(phi) + C``, and so is the
wrist's ``R_J4^T R_J7``. The per-pose set-up (:func:`pose_setup`) and the per-elbow-branch affine forms
(:func:`elbow_setup`) are computed once; any phi and branch then costs two small triple solves.

``model`` is the tuple packed by :func:`swivel.solvers.closed_form.kernel_constants`; the index names below
say what each row holds.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from swivel.kinematics.angles import TWO_PI as TWO_PI
from swivel.kinematics.angles import representative as representative
from swivel.kinematics.angles import wrap_angle
from swivel.kinematics.kernels import (
    chain_pose,
    cross3,
    dot3,
    matmul3,
    matmul3_tn,
    normalize3,
    reference_direction_into,
    remove_component,
    rotate_z_columns,
    rotation_angle,
)

# Entries of the ``model`` tuple.
POINTS, F3, F7_INVERSE, FUSED, TRIPLE_P, SCALARS, TRIPLE_SCALARS, JOINTS, TOLERANCES = range(9)
# Rows of ``points`` (3-vectors).
SHOULDER, SHOULDER_IN_J3, ELBOW_IN_J3, AXIS4_IN_J3, WRIST_IN_J4, WRIST_IN_J7, UP, FALLBACK = range(8)
# Entries of ``scalars``.
REACH_A, REACH_B, REACH_C, ELBOW_SIGN, ELBOW_NORMAL_SIGN = range(5)
# Rows of ``triple_scalars`` (one row per triple: 0 shoulder, 1 wrist).
TRIPLE_RHO, TRIPLE_BASE, TRIPLE_DELTA, TRIPLE_SIGN, TRIPLE_COS_BASE, TRIPLE_SIN_BASE = range(6)
# Rows of ``joints``.
OFFSET, LOWER, UPPER, CENTRE, HALF = range(5)
# Entries of ``tolerances``.
REACH_TOL, GIMBAL_TOL, STRAIGHT_TOL, PARALLEL_TOL, MIN_DISTANCE, LIMIT_TOL = range(6)
# Rows of the per-pose ``frame``: the swivel frame and the wrist-frame rotation.
M_HAT, K_HAT, MK_HAT = range(3)

#: The kernels' name for ``swivel.kinematics.angles.wrap_angle`` (the one wrapping, to (-pi, pi]).
wrap_to_pi = wrap_angle


@njit(cache=True, inline="always")
def first_joint(triple):
    """0-based index of the first joint of triple ``triple`` (0 shoulder: joints 0-2; 1 wrist: joints 4-6; the
    elbow, joint 3, sits between them)."""
    return 4 * triple


@njit(cache=True, inline="always")
def add_roots(a, b, c, out, count):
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


# ------------------------------------------------------------------------------------------ triples
# nogil (here and below): no Python objects inside, so a worker thread running a large batch releases the
# GIL and the server's event loop keeps answering.
@njit(cache=True, nogil=True)
def triple_consistent(m, triple_scalars):
    """Whether some spherical triple produces ``m = P0^T R`` (always true for +-90 deg twists)."""
    rho, delta = triple_scalars[TRIPLE_RHO], triple_scalars[TRIPLE_DELTA]
    c = (m[2, 2] - delta) / rho
    return -1.0 - 1e-9 <= c <= 1.0 + 1e-9


# Hot path: arrays go in whole with their indices and results come back as scalars; a view or a tuple of
# arrays unpacked per call costs numba a reference count per array, more than the arithmetic here.
@njit(cache=True, inline="always")
def triple_directions(m, triple_p, triple_scalars, triple, root, gimbal_tolerance, work):
    """Cosines and sines of the three angles of root ``root`` (0: t2 = base + x, 1: base - x) of triple
    ``triple``, ``m = Rz(t1) P1 Rz(t2) P2 Rz(t3)``, without trigonometric calls.

    ``m`` is ``P0^T R``; ``work`` a (3, 3, 3) buffer (``work[0]`` receives P1 Rz(t2)). Returns
    ``(c1, s1, c2, s2, c3, s3, gimbal_sign, singular)``; at a gimbal (axis 3 along axis 1) t1 is set to 0, t3
    carries the coupled rotation, and ``gimbal_sign`` says whether axes 1 and 3 point the same way.
    """
    rho, delta = triple_scalars[triple, TRIPLE_RHO], triple_scalars[triple, TRIPLE_DELTA]
    # rho cos(x) + delta = y_z (y = m e_z); 1 -+ cos(x) from the in-plane part of y keeps full precision near
    # a gimbal, where acos(y_z) would lose half the digits.
    y_z = m[2, 2]
    in_plane_sq = m[0, 2] ** 2 + m[1, 2] ** 2
    one_minus = in_plane_sq / (1.0 + y_z) if y_z > 0 else 1.0 - y_z
    one_plus = in_plane_sq / (1.0 - y_z) if y_z < 0 else 1.0 + y_z
    one_minus_cos = max((rho + delta - 1.0 + one_minus) / rho, 0.0)
    one_plus_cos = max((rho - delta - 1.0 + one_plus) / rho, 0.0)
    cos_x = 0.5 * (one_plus_cos - one_minus_cos)
    sin_x = math.sqrt(one_minus_cos * one_plus_cos)
    if root == 1:
        sin_x = -sin_x
    cos_base, sin_base = triple_scalars[triple, TRIPLE_COS_BASE], triple_scalars[triple, TRIPLE_SIN_BASE]
    c2 = cos_base * cos_x - sin_base * sin_x
    s2 = sin_base * cos_x + cos_base * sin_x
    for i in range(3):  # work[0] = P1 Rz(t2)
        work[0, i, 0] = c2 * triple_p[triple, 1, i, 0] + s2 * triple_p[triple, 1, i, 1]
        work[0, i, 1] = c2 * triple_p[triple, 1, i, 1] - s2 * triple_p[triple, 1, i, 0]
        work[0, i, 2] = triple_p[triple, 1, i, 2]
    # a P2 (a = work[0]): column 2 is axis 3, columns 0 and 1 give t3.
    for i in range(3):
        for col in range(3):
            work[1, i, col] = (
                work[0, i, 0] * triple_p[triple, 2, 0, col]
                + work[0, i, 1] * triple_p[triple, 2, 1, col]
                + work[0, i, 2] * triple_p[triple, 2, 2, col]
            )
    axis_x, axis_y = work[1, 0, 2], work[1, 1, 2]
    axis_norm = math.sqrt(axis_x * axis_x + axis_y * axis_y)
    singular = axis_norm < gimbal_tolerance
    if singular:
        c1, s1 = 1.0, 0.0
    else:  # t1 turns axis 3's in-plane direction onto y's
        scale = axis_norm * math.sqrt(in_plane_sq)
        c1 = (axis_x * m[0, 2] + axis_y * m[1, 2]) / scale
        s1 = (axis_x * m[1, 2] - axis_y * m[0, 2]) / scale
    # t3 from K = (Rz(t1) a P2)^T m = Rz(t3): only K[0, 0] and K[1, 0] are needed.
    c3 = s3 = 0.0
    for col in range(2):
        m0, m1, m2 = work[1, 0, col], work[1, 1, col], work[1, 2, col]
        r0, r1 = c1 * m0 - s1 * m1, s1 * m0 + c1 * m1
        value = r0 * m[0, 0] + r1 * m[1, 0] + m2 * m[2, 0]
        if col == 0:
            c3 = value
        else:
            s3 = value
    gimbal_sign = 1.0 if work[1, 2, 2] >= 0 else -1.0
    return c1, s1, c2, s2, c3, s3, gimbal_sign, singular


@njit(cache=True, inline="always")
def triple_angles(m, triple_p, triple_scalars, joints, triple, root, gimbal_tolerance, work):
    """Joint variables of root ``root`` of triple ``triple`` (0 shoulder, 1 wrist) for ``m = P0^T R``.

    Returns ``(theta_a, theta_b, theta_c, cos_t1, sin_t1, singular)``: the triple's joints in order, the
    cosine and sine of its first joint variable (for ``margin_kernel.triple_rates``), and True at a gimbal
    (axis 3 along axis 1), where the coupled rotation is shared so that both outer joints sit equally deep
    inside their limits. Three atan2 per call: the sines and cosines come from :func:`triple_directions`.
    """
    c1, s1, c2, s2, c3, s3, sign, singular = triple_directions(
        m, triple_p, triple_scalars, triple, root, gimbal_tolerance, work
    )
    first = first_joint(triple)
    th1 = math.atan2(s1, c1) - joints[OFFSET, first]
    th2 = math.atan2(s2, c2) - joints[OFFSET, first + 1]
    th3 = math.atan2(s3, c3) - joints[OFFSET, first + 2]
    if singular:
        centre1, centre3 = joints[CENTRE, first], joints[CENTRE, first + 2]
        half1, half3 = joints[HALF, first], joints[HALF, first + 2]
        sigma = th1 + sign * th3
        excess = wrap_to_pi(sigma - (centre1 + sign * centre3))
        th1 = centre1 + excess * half1 / (half1 + half3)
        th3 = sign * (sigma - th1)
    return th1, th2, th3, c1, s1, singular


@njit(cache=True, nogil=True)
def arc_table(lower, upper, offsets, table):
    """Per joint, the arc of joint variables t = theta + offset inside [lower, upper], for
    :func:`direction_within`: ``table[j] = (cos a, sin a, cos w, sin w, w)`` from a = lower + offset over a width w
    (w = inf: the joint is inside for every angle). One row per joint of ``table``: ``lower`` and ``upper`` may
    go on with the coupled combinations' bounds (``coupled_kernel``), which have no arc here."""
    for j in range(table.shape[0]):
        width = upper[j] - lower[j]
        if not (math.isfinite(lower[j]) and math.isfinite(upper[j])) or width >= TWO_PI:
            table[j, 4] = math.inf
            continue
        start = lower[j] + offsets[j]
        table[j, 0], table[j, 1] = math.cos(start), math.sin(start)
        table[j, 2], table[j, 3], table[j, 4] = math.cos(width), math.sin(width), width


@njit(cache=True, inline="always")
def direction_within(c, s, table, j):
    """Whether the angle with cosine c and sine s lies in arc ``j`` of :func:`arc_table` (some 2 pi shift of it
    within the limits), by signs and cosines instead of an atan2."""
    width = table[j, 4]
    if width == math.inf:
        return True
    cos_start, sin_start, cos_width = table[j, 0], table[j, 1], table[j, 2]
    c_rel = c * cos_start + s * sin_start  # the angle from the arc's start, delta in [0, 2 pi)
    s_rel = s * cos_start - c * sin_start
    if width <= math.pi:  # delta <= width <= pi
        return s_rel >= 0.0 and c_rel >= cos_width
    c_past = c_rel * cos_width + s_rel * table[j, 3]  # outside: delta - width in (0, 2 pi - width), below pi
    s_past = s_rel * cos_width - c_rel * table[j, 3]
    return not (s_past > 0.0 and c_past > cos_width)


# ------------------------------------------------------------------------------------------ set-up
@njit(cache=True, nogil=True)
def pose_setup(pose, model, frame, rotation7):
    """Swivel frame (rows m_hat, k_hat, m_hat x k_hat) and R_J7 of one pose.

    Returns ``(x4, reach_excess, reachable, used_fallback)``: the half-angle of the elbow roots, how far [m] the
    wrist centre lies outside the reachable shell (0 inside), and flags.
    """
    points, f7_inverse, scalars, tolerances = model[POINTS], model[F7_INVERSE], model[SCALARS], model[TOLERANCES]
    rho4 = math.hypot(scalars[REACH_B], scalars[REACH_C])
    max_reach = math.sqrt(max(scalars[REACH_A] + rho4, 0.0))
    min_reach = math.sqrt(max(scalars[REACH_A] - rho4, 0.0))
    matmul3(pose[:3, :3], f7_inverse[:3, :3], rotation7)
    m_hat, k_hat, mk_hat = frame[M_HAT], frame[K_HAT], frame[MK_HAT]
    for i in range(3):
        p7 = pose[i, 0] * f7_inverse[0, 3] + pose[i, 1] * f7_inverse[1, 3] + pose[i, 2] * f7_inverse[2, 3]
        m_hat[i] = dot3(rotation7[i], points[WRIST_IN_J7]) + p7 + pose[i, 3] - points[SHOULDER, i]
    distance = math.sqrt(dot3(m_hat, m_hat))
    excess = max(distance - max_reach, min_reach - distance, 0.0)
    reachable = excess <= tolerances[REACH_TOL] and distance > tolerances[MIN_DISTANCE]
    x4 = math.acos(min(max((distance * distance - scalars[REACH_A]) / rho4, -1.0), 1.0))
    for i in range(3):
        m_hat[i] = m_hat[i] / distance if distance > tolerances[MIN_DISTANCE] else points[UP, i]
    used_fallback = reference_direction_into(m_hat, points[UP], points[FALLBACK], tolerances[PARALLEL_TOL], k_hat)
    cross3(m_hat, k_hat, mk_hat)
    return x4, (0.0 if excess <= tolerances[REACH_TOL] else excess), reachable, used_fallback


@njit(cache=True, nogil=True)
def elbow_setup(elbow_root, x4, model, frame, rotation7, affine, work, work3):
    """Elbow angle t4 of one elbow root and the affine forms ``affine[triple, (sin, cos, 1)]`` of P0^T R.

    ``work`` is a (6, 3) and ``work3`` a (6, 3, 3) buffer. Returns ``(t4, straight)``.
    """
    points, f3, triple_p = model[POINTS], model[F3], model[TRIPLE_P]
    scalars, tolerances = model[SCALARS], model[TOLERANCES]
    base4 = math.atan2(scalars[REACH_C], scalars[REACH_B])
    t4 = base4 + x4 if elbow_root == 0 else base4 - x4
    elbow_label = (1.0 if elbow_root == 0 else -1.0) * scalars[ELBOW_SIGN]
    u1, u2, u3, rz_w, upper_arm = work[0], work[1], work[2], work[3], work[4]
    c4, s4 = math.cos(t4), math.sin(t4)
    w4 = points[WRIST_IN_J4]
    rz_w[0], rz_w[1], rz_w[2] = c4 * w4[0] - s4 * w4[1], s4 * w4[0] + c4 * w4[1], w4[2]
    for i in range(3):
        u1[i] = f3[i, 3] + dot3(f3[i, :3], rz_w) - points[SHOULDER_IN_J3, i]
        upper_arm[i] = points[ELBOW_IN_J3, i] - points[SHOULDER_IN_J3, i]
    normalize3(u1)
    upper_arm_norm = math.sqrt(dot3(upper_arm, upper_arm))
    u2[:] = upper_arm
    remove_component(u2, u1)
    offset = math.sqrt(dot3(u2, u2))
    if offset < 1e-12 * upper_arm_norm:  # flat triangle: the elbow axis orients the arm plane
        u3[:] = points[AXIS4_IN_J3]
        remove_component(u3, u1)
        normalize3(u3)
        for i in range(3):
            u3[i] *= scalars[ELBOW_NORMAL_SIGN] * elbow_label
        cross3(u3, u1, u2)
    remove_component(u2, u1)
    normalize3(u2)
    cross3(u1, u2, u3)
    straight = offset < tolerances[STRAIGHT_TOL] * upper_arm_norm

    # R_J3(phi) = m u1^T + p(phi) u2^T + (m x p(phi)) u3^T with p = cos k + sin (m x k), m x p = cos (m x k) - sin k.
    m_hat, k_hat, mk_hat = frame[M_HAT], frame[K_HAT], frame[MK_HAT]
    r3 = work3[0:3]
    for i in range(3):
        for j in range(3):
            r3[0, i, j] = mk_hat[i] * u2[j] - k_hat[i] * u3[j]
            r3[1, i, j] = k_hat[i] * u2[j] + mk_hat[i] * u3[j]
            r3[2, i, j] = m_hat[i] * u1[j]
    # Wrist: P4^T R_J4^T R_J7 = G R_J3^T R_J7 with G = P4^T Rz(t4)^T R_F3^T.
    g, rz4, tmp = work3[3], work3[4], work3[5]
    rz4[:, :] = f3[:3, :3]
    rotate_z_columns(rz4, t4)  # R_F3 Rz(t4)
    p4 = triple_p[1, 0]
    for i in range(3):  # g = P4^T (R_F3 Rz(t4))^T
        for j in range(3):
            g[i, j] = p4[0, i] * rz4[j, 0] + p4[1, i] * rz4[j, 1] + p4[2, i] * rz4[j, 2]
    for coefficient in range(3):
        matmul3_tn(triple_p[0, 0], r3[coefficient], affine[0, coefficient])
        matmul3_tn(r3[coefficient], rotation7, tmp)
        matmul3(g, tmp, affine[1, coefficient])
    return t4, straight


@njit(cache=True, inline="always")
def affine_at(affine, triple, sin_phi, cos_phi, out):
    """``P0^T R`` of triple ``triple`` at phi from its affine form ``affine[triple, (sin, cos, 1)]``."""
    for i in range(3):
        for j in range(3):
            out[i, j] = affine[triple, 0, i, j] * sin_phi + affine[triple, 1, i, j] * cos_phi + affine[triple, 2, i, j]


@njit(cache=True, inline="always")
def within_limits(q, joints):
    for j in range(q.shape[0]):
        if not joints[LOWER, j] <= q[j] <= joints[UPPER, j]:
            return False
    return True


@njit(cache=True, inline="always")
def branch_index(model, shoulder_root, elbow_root, wrist_root):
    """Index in BRANCHES (shoulder, elbow, wrist labels, +1 first) of a combination of roots."""
    scalars, triple_scalars = model[SCALARS], model[TRIPLE_SCALARS]
    s = shoulder_root if triple_scalars[0, TRIPLE_SIGN] > 0 else 1 - shoulder_root
    e = elbow_root if scalars[ELBOW_SIGN] > 0 else 1 - elbow_root
    w = wrist_root if triple_scalars[1, TRIPLE_SIGN] > 0 else 1 - wrist_root
    return 4 * s + 2 * e + w


# ------------------------------------------------------------------------------------------ at a given phi
@njit(cache=True, nogil=True)
def solve_batch(
    poses,
    phis,
    model,
    q_out,
    within_out,
    position_error_out,
    orientation_error_out,
    reachable_out,
    reach_excess_out,
    shoulder_singular_out,
    elbow_singular_out,
    wrist_singular_out,
    fallback_out,
):
    """All eight branches for each pose at its phi; see ``closed_form.solve_at_phi`` for the outputs."""
    fused, joints, triple_p, triple_scalars = model[FUSED], model[JOINTS], model[TRIPLE_P], model[TRIPLE_SCALARS]
    gimbal_tolerance, limit_tolerance = model[TOLERANCES][GIMBAL_TOL], model[TOLERANCES][LIMIT_TOL]
    roots, singular = np.empty((2, 2, 3)), np.empty((2, 2), dtype=np.bool_)
    no_frames = np.empty(0, dtype=np.int64)
    frames = np.empty((0, 4, 4))
    frame, rotation7, m = np.empty((3, 3)), np.empty((3, 3)), np.empty((3, 3))
    affine = np.empty((2, 3, 3, 3))
    setup_work, setup_work3, triple_work = np.empty((6, 3)), np.empty((6, 3, 3)), np.empty((3, 3, 3))
    pose_fk, fk_work, tmp = np.empty((4, 4)), np.empty((4, 4)), np.empty((3, 3))
    q = np.empty(7)
    for n in range(poses.shape[0]):
        pose = poses[n]
        x4, excess, reachable, used_fallback = pose_setup(pose, model, frame, rotation7)
        reach_excess_out[n] = excess
        fallback_out[n] = used_fallback
        straight = False
        sin_phi, cos_phi = math.sin(phis[n]), math.cos(phis[n])
        for elbow_root in range(2):
            t4, is_straight = elbow_setup(elbow_root, x4, model, frame, rotation7, affine, setup_work, setup_work3)
            straight = straight or is_straight
            for triple in range(2):  # both roots of the shoulder (0) and wrist (1) triples
                affine_at(affine, triple, sin_phi, cos_phi, m)
                reachable = reachable and triple_consistent(m, triple_scalars[triple])
                for root in range(2):
                    (
                        roots[triple, root, 0],
                        roots[triple, root, 1],
                        roots[triple, root, 2],
                        _,
                        _,
                        singular[triple, root],
                    ) = triple_angles(m, triple_p, triple_scalars, joints, triple, root, gimbal_tolerance, triple_work)
            for shoulder_root in range(2):
                for wrist_root in range(2):
                    q[0:3] = roots[0, shoulder_root]
                    q[3] = t4 - joints[OFFSET, 3]
                    q[4:7] = roots[1, wrist_root]
                    for j in range(7):
                        q[j] = representative(q[j], joints[LOWER, j], joints[UPPER, j], limit_tolerance)
                    branch = branch_index(model, shoulder_root, elbow_root, wrist_root)
                    q_out[n, branch] = q
                    within_out[n, branch] = within_limits(q, joints)
                    shoulder_singular_out[n, branch] = singular[0, shoulder_root]
                    wrist_singular_out[n, branch] = singular[1, wrist_root]
                    chain_pose(q, fused, joints[OFFSET], pose_fk, frames, no_frames, fk_work)
                    dx = pose_fk[0, 3] - pose[0, 3]
                    dy = pose_fk[1, 3] - pose[1, 3]
                    dz = pose_fk[2, 3] - pose[2, 3]
                    position_error_out[n, branch] = math.sqrt(dx * dx + dy * dy + dz * dz)
                    orientation_error_out[n, branch] = rotation_angle(pose_fk[:3, :3], pose[:3, :3], tmp)
        elbow_singular_out[n] = straight
        reachable_out[n] = reachable

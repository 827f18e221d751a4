"""Coupled joint limits: exact feasible swivel-angle intervals for limits on linear combinations of joints.

A :class:`~swivel.kinematics.model.CoupledLimit` bounds ``c . q``. The closed form covers the sum or the
difference of the two outer joints of one spherical triple, ``M = Rz(t1) P1 Rz(t2) P2 Rz(t3)`` (t = q +
offset), when the middle factor makes that combination a function of M alone, as in a Y-X-Y shoulder, where
``q1 + q3`` is the humeral axial rotation with the plane of elevation undone (MoBL-ARMS ``shoulder_rot``).

Why it is exact. The upper-left 2x2 block of M is ``R(t1) W R(t3)`` (W: that block of ``P1 Rz(t2) P2``).
Split a 2x2 block into its rotation part ``((B00 + B11) + i (B10 - B01)) / 2`` and its reflection part
``((B00 - B11) + i (B10 + B01)) / 2``: the first turns by ``t1 + t3``, the second by ``t1 - t3``. When the
chosen part of W has a phase kappa independent of t2 (checked for the model), ``t1 +- t3 = arg(z(M)) - kappa``.
Along the self-motion M is affine in (sin phi, cos phi) (``closed_form_kernel``), so it is fixed exactly by its
values at three angles, and the combination meets a bound K exactly where ``Im(z(M) e^{-iK}) = 0``:
``a sin(phi) + b cos(phi) + c = 0``, solved in closed form. These roots, the stationary points of M_zz
(where the middle joint turns and a gimbal may occur) and the ends of the per-joint intervals cut each
interval into arcs on which the combination crosses no bound; each arc is classified at its midpoint.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from swivel.errors import InvalidModelError
from swivel.kinematics.angles import LIMIT_TOLERANCE, wrap_to_pi
from swivel.kinematics.model import ArmModel, CoupledLimit, coupled_inside
from swivel.kinematics.rotations import FloatArray
from swivel.solvers.closed_form import BRANCHES, require_srs, solve_at_phi

#: A phase of W this far [rad] from constant (over t2) means the combination is not a function of M.
PHASE_TOLERANCE = 1e-9


@dataclass(frozen=True)
class CoupledForm:
    """How one coupled limit is solved: joints ``first`` and ``first + 2`` (0-based) of triple ``triple``.

    ``value = c1 (t1 + sign t3) - c1 (o1 + sign o3)``; ``kappa``: the phase of W's part that turns with it.
    """

    limit: CoupledLimit
    triple: int
    first: int
    c1: float
    sign: float
    kappa: float

    def phase_at(self, bound: float, offsets: FloatArray) -> float:
        """arg z(M) [rad] where the combination equals ``bound``."""
        o1, o3 = offsets[self.first], offsets[self.first + 2]
        return float(self.c1 * bound + o1 + self.sign * o3 + self.kappa)


def _block_part(m: FloatArray, sign: float) -> np.ndarray:
    """The rotation (sign +1) or reflection (sign -1) part of the upper-left 2x2 blocks of ``m`` (..., 3, 3)."""
    if sign > 0:
        return np.asarray(0.5 * ((m[..., 0, 0] + m[..., 1, 1]) + 1j * (m[..., 1, 0] - m[..., 0, 1])))
    return np.asarray(0.5 * ((m[..., 0, 0] - m[..., 1, 1]) + 1j * (m[..., 1, 0] + m[..., 0, 1])))


def _rot_z(t: FloatArray) -> FloatArray:
    c, s = np.cos(t), np.sin(t)
    out = np.zeros((*np.shape(t), 3, 3))
    out[..., 0, 0], out[..., 0, 1], out[..., 1, 0], out[..., 1, 1], out[..., 2, 2] = c, -s, s, c, 1.0
    return out


def _form(model: ArmModel, limit: CoupledLimit) -> CoupledForm:
    c = np.asarray(limit.coefficients, dtype=float)
    used = np.flatnonzero(c)
    supported = [(0, 2), (4, 6)]
    pair = tuple(int(j) for j in used)
    if pair not in supported or not np.allclose(np.abs(c[used]), 1.0, rtol=0, atol=1e-12):
        raise InvalidModelError(
            f"coupled limit {limit.name!r}: the exact solver takes coefficients +-1 on joints 1 and 3 or on "
            f"joints 5 and 7 (the outer joints of a spherical triple), got {c.tolist()}"
        )
    for j in pair:
        joint = model.joints[j]
        if not (np.isfinite(joint.lower) and np.isfinite(joint.upper) and joint.upper - joint.lower <= 2 * np.pi):
            raise InvalidModelError(
                f"coupled limit {limit.name!r}: joint {j + 1} ({joint.name}) needs finite limits at most a turn "
                "apart (they fix which value of the angle the combination adds)"
            )
    geometry = require_srs(model)
    triple = 0 if pair[0] == 0 else 1
    constants = geometry.shoulder_triple if triple == 0 else geometry.wrist_triple
    sign = float(np.sign(c[pair[0]]) * np.sign(c[pair[1]]))
    t2 = np.linspace(-np.pi, np.pi, 73)
    w = constants.p1 @ _rot_z(t2) @ constants.p2
    part = _block_part(w, sign)
    kappa = float(np.angle(part[np.argmax(np.abs(part))]))
    if np.max(np.abs((part * np.exp(-1j * kappa)).imag)) > PHASE_TOLERANCE:
        kind = "sum" if sign > 0 else "difference"
        raise InvalidModelError(
            f"coupled limit {limit.name!r}: in this chain the {kind} of joints {pair[0] + 1} and {pair[1] + 1} "
            "depends on the middle joint of their triple, not only on its orientation: no exact solution"
        )
    return CoupledForm(limit=limit, triple=triple, first=pair[0], c1=float(np.sign(c[pair[0]])), sign=sign, kappa=kappa)


@lru_cache(maxsize=512)
def coupled_forms(model: ArmModel) -> tuple[CoupledForm, ...]:
    """The exact forms of ``model``'s coupled limits (InvalidModelError for a combination without one)."""
    return tuple(_form(model, limit) for limit in model.coupled_limits)


def triple_matrix(model: ArmModel, triple: int, q: FloatArray) -> FloatArray:
    """``M = Rz(t1) P1 Rz(t2) P2 Rz(t3)`` of triple ``triple`` for configurations q (..., 7)."""
    geometry = require_srs(model)
    constants = geometry.shoulder_triple if triple == 0 else geometry.wrist_triple
    first = 4 * triple
    t = np.asarray(q, dtype=float)[..., first : first + 3] + model.theta_offsets[first : first + 3]
    return np.asarray(_rot_z(t[..., 0]) @ constants.p1 @ _rot_z(t[..., 1]) @ constants.p2 @ _rot_z(t[..., 2]))


def coupled_within(model: ArmModel, q: FloatArray, tolerance: float = LIMIT_TOLERANCE) -> np.ndarray:
    """Whether configurations q (..., 7) satisfy every coupled limit."""
    inside = np.ones(np.shape(q)[:-1], dtype=bool)
    for limit in model.coupled_limits:
        inside &= coupled_inside(limit, q, tolerance)
    return inside


def coupled_margins(model: ArmModel, q: FloatArray) -> FloatArray:
    """Normalised margins (..., L) of the coupled limits (1 = centred, 0 = at a bound, < 0 outside)."""
    q = np.asarray(q, dtype=float)
    out = np.empty((*q.shape[:-1], len(model.coupled_limits)))
    for k, limit in enumerate(model.coupled_limits):
        value = limit.value(q)
        inside = np.minimum(value - limit.lower, limit.upper - value)
        # outside: the distance to the nearer bound around the circle, negative
        outside = -np.minimum(value - limit.upper, limit.lower + 2 * np.pi - value)
        out[..., k] = np.where(value <= limit.upper, inside, outside) / limit.half
    return out


# ------------------------------------------------------------------------------------- exact intervals
def _affine_forms(model: ArmModel, pose: FloatArray) -> FloatArray:
    """A, B, C of ``M_b(phi) = A sin + B cos + C`` per branch b and triple: shape (2, 8, 3, 3, 3)."""
    phis = np.array([0.0, 0.5 * np.pi, np.pi])
    q = solve_at_phi(model, np.repeat(pose[None], 3, 0), phis).q  # (3, 8, 7)
    out = np.empty((2, len(BRANCHES), 3, 3, 3))
    for triple in range(2):
        m = triple_matrix(model, triple, q)  # (3, 8, 3, 3)
        c = 0.5 * (m[0] + m[2])
        out[triple, :, 0], out[triple, :, 1], out[triple, :, 2] = m[1] - c, 0.5 * (m[0] - m[2]), c
    return out


def _roots(a: float, b: float, c: float) -> list[float]:
    """phi in (-pi, pi] with a sin(phi) + b cos(phi) + c = 0."""
    r = float(np.hypot(a, b))
    if r < 1e-15 or abs(c) > r * (1 + 1e-12):
        return []
    psi, d = np.arctan2(a, b), np.arccos(np.clip(-c / r, -1.0, 1.0))
    return [float(wrap_to_pi(psi + d)), float(wrap_to_pi(psi - d))]


def _cut_points(model: ArmModel, forms: tuple[CoupledForm, ...], affine: FloatArray, branch: int) -> list[float]:
    """Every phi where a coupled combination of ``branch`` meets a bound, and the stationary points of M_zz."""
    cuts: list[float] = []
    for triple in {f.triple for f in forms}:
        zz = affine[triple, branch, :, 2, 2]
        psi = float(np.arctan2(zz[0], zz[1]))
        cuts += [psi, float(wrap_to_pi(psi + np.pi))]
    for form in forms:
        z = _block_part(affine[form.triple, branch], form.sign)  # (3,): the sin, cos and constant terms
        for bound in (form.limit.lower, form.limit.upper):
            k = form.phase_at(bound, model.theta_offsets)
            coefficients = z.imag * np.cos(k) - z.real * np.sin(k)
            cuts += _roots(*coefficients.tolist())
    return cuts


def _arcs(intervals: list[tuple[float, float]], cuts: list[float]) -> list[tuple[float, float]]:
    """``intervals`` cut at ``cuts`` (each point interval stays whole)."""
    out = []
    for lo, hi in intervals:
        inner = sorted(c for c in cuts if lo < c < hi)
        ends = [lo, *inner, hi]
        out += list(itertools.pairwise(ends)) if hi > lo else [(lo, hi)]
    return out


def _merge(arcs: list[tuple[float, float]]) -> list[tuple[float, float]]:
    merged: list[tuple[float, float]] = []
    for lo, hi in arcs:
        if merged and lo <= merged[-1][1]:
            merged[-1] = (merged[-1][0], max(hi, merged[-1][1]))
        else:
            merged.append((lo, hi))
    return merged


def refine_intervals(
    model: ArmModel,
    pose: FloatArray,
    intervals: list[list[tuple[float, float]]],
    limits: tuple[int, ...] | None = None,
) -> list[list[tuple[float, float]]]:
    """Per branch, the parts of ``intervals`` where the coupled limits (indices ``limits``, default all) hold."""
    forms = coupled_forms(model)
    chosen = forms if limits is None else tuple(forms[k] for k in limits)
    affine = _affine_forms(model, pose)
    arcs = [_arcs(intervals[b], _cut_points(model, chosen, affine, b)) for b in range(len(BRANCHES))]
    mids = [(b, 0.5 * (lo + hi)) for b in range(len(BRANCHES)) for lo, hi in arcs[b]]
    if not mids:
        return [[] for _ in BRANCHES]
    phis = np.array([m for _, m in mids])
    q = solve_at_phi(model, np.repeat(pose[None], phis.size, 0), phis).q
    keep = np.ones(phis.size, dtype=bool)
    for form in chosen:
        keep &= coupled_inside(form.limit, q[np.arange(phis.size), [b for b, _ in mids]], LIMIT_TOLERANCE)
    out: list[list[tuple[float, float]]] = [[] for _ in BRANCHES]
    k = 0
    for b in range(len(BRANCHES)):
        kept = [arc for arc, ok in zip(arcs[b], keep[k : k + len(arcs[b])], strict=True) if ok]
        out[b] = _merge(kept)
        k += len(arcs[b])
    return out

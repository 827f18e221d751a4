"""Coupled joint limits: exact feasible swivel-angle intervals for limits on linear combinations of joints.

A :class:`~swivel.kinematics.model.CoupledLimit` bounds ``c . q``. The closed form covers the sum or the
difference of the two outer joints of one spherical triple, ``M = Rz(t1) P1 Rz(t2) P2 Rz(t3)`` (t = q +
offset), when the middle factor makes that combination a function of M alone, as in a Y-X-Y shoulder, where
``q1 + q3`` is the humeral axial rotation with the plane of elevation undone (MoBL-ARMS ``shoulder_rot``).

Why it is exact. The upper-left 2x2 block of M is ``R(t1) W R(t3)`` (W: that block of ``P1 Rz(t2) P2``).
Split a 2x2 block into its rotation part ``((B00 + B11) + i (B10 - B01)) / 2`` and its reflection part
``((B00 - B11) + i (B10 + B01)) / 2``: the first turns by ``t1 + t3``, the second by ``t1 - t3``. When the
chosen part of W has a phase kappa independent of t2 (checked for the model), ``t1 +- t3 = arg(z(M)) - kappa``.
Along the self-motion M is affine in (sin phi, cos phi) (``closed_form_kernel``), and the combination meets a
bound K exactly where ``Im(z(M) e^{-iK}) = 0``: ``a sin(phi) + b cos(phi) + c = 0``, solved in closed form.
The compiled interval kernels (``redundancy_kernel``, ``coupled_kernel``) add these roots to the cut points of
the triple (with the stationary points of M_zz and the joints' own crossings), so that each arc between
cuts, classified at its midpoint, crosses no bound of a joint or of a combination. This module checks a
model's combinations and packs them for the kernels (:func:`coupled_table`); the margins below are the
kernels' in numpy, for answers and tests.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from swivel.errors import InvalidModelError
from swivel.kinematics.angles import LIMIT_TOLERANCE
from swivel.kinematics.chain import Chain, as_chain
from swivel.kinematics.model import ArmModel, CoupledLimit, coupled_inside
from swivel.kinematics.rotations import FloatArray
from swivel.solvers.closed_form import require_srs
from swivel.solvers.coupled_kernel import (
    C_FIRST_SIGN,
    C_HALF,
    C_KIND,
    C_LOWER,
    C_PAIR_SIGN,
    C_PHASE,
    C_TRIPLE,
    C_UPPER,
    COUPLED_COLUMNS,
    KIND_REGION,
)
from swivel.solvers.interval_kernel import (
    COMBINATION_CUTS,
    END_CUTS,
    JOINT_CUTS,
    MAX_BREAKPOINTS,
    MAX_INTERVALS,
)
from swivel.solvers.wrist import region_margins, region_row, region_within
from swivel.solvers.wrist_kernel import REGION_CUTS

#: The elbow joint (0-based), left out of the margin that max_margin maximises (its angle is fixed by the pose).
ELBOW = 3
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


def _form(model: ArmModel | Chain, limit: CoupledLimit) -> CoupledForm:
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
        lower, upper = float(model.lower[j]), float(model.upper[j])
        if not (np.isfinite(lower) and np.isfinite(upper) and upper - lower <= 2 * np.pi):
            raise InvalidModelError(
                f"coupled limit {limit.name!r}: joint {j + 1} ({model.joint_names[j]}) needs finite limits at most a "
                "turn apart (they fix which value of the angle the combination adds)"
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
def coupled_forms(model: ArmModel | Chain) -> tuple[CoupledForm, ...]:
    """The exact forms of ``model``'s coupled limits (InvalidModelError for a combination without one)."""
    return tuple(_form(model, limit) for limit in model.coupled_limits)


@lru_cache(maxsize=512)
def coupled_table(model: ArmModel | Chain) -> FloatArray:
    """The kernels' table of ``model``'s coupled limits and then its wrist region, shape (L, COUPLED_COLUMNS)
    (layout in ``coupled_kernel``).

    Raises:
        InvalidModelError: a combination without an exact form (see :func:`coupled_forms`), a wrist region on
            a wrist it does not fit (``swivel.solvers.wrist.region_frame``), or more limits than the kernels'
            buffers hold (:func:`check_capacity`).
    """
    rows = len(model.coupled_limits) + (model.wrist_region is not None)
    table = np.zeros((rows, COUPLED_COLUMNS))
    for k, form in enumerate(coupled_forms(model)):
        table[k, C_TRIPLE], table[k, C_FIRST_SIGN], table[k, C_PAIR_SIGN] = form.triple, form.c1, form.sign
        table[k, C_PHASE] = form.phase_at(0.0, as_chain(model).offsets)
        table[k, C_LOWER], table[k, C_UPPER], table[k, C_HALF] = form.limit.lower, form.limit.upper, form.limit.half
    if model.wrist_region is not None:
        table[-1] = region_row(model)
        table[-1, C_TRIPLE], table[-1, C_KIND], table[-1, C_HALF] = 1.0, KIND_REGION, 1.0  # bound: the level
    check_capacity(table)
    table.flags.writeable = False
    return table


def limit_names(model: ArmModel) -> list[str]:
    """Names of the coupled table's rows: the coupled limits with their combination, then the wrist region."""
    names = [f"coupled limit {c.name} ({combination_text(c.coefficients)})" for c in model.coupled_limits]
    if model.wrist_region is not None:
        names.append(f"wrist region {model.wrist_region.name} (joints 6 and 7)")
    return names


def check_capacity(table: FloatArray) -> None:
    """Raise InvalidModelError when a table's crossings or intervals could overflow the kernels' buffers.

    A triple with c cut points has at most ceil((c - 1) / 2) feasible intervals per root; a branch at most the
    sum over its two triples minus one; an elbow branch's breakpoint list holds both triples' cuts. With these
    bounds inside ``MAX_INTERVALS`` and ``MAX_BREAKPOINTS`` no interval is ever dropped.
    """
    cuts = [JOINT_CUTS + END_CUTS, JOINT_CUTS + END_CUTS]
    for row in table:
        cuts[int(row[C_TRIPLE])] += REGION_CUTS if row[C_KIND] == KIND_REGION else COMBINATION_CUTS
    per_root = [(c - 1 + 1) // 2 for c in cuts]
    if per_root[0] + per_root[1] - 1 > MAX_INTERVALS or sum(cuts) - END_CUTS > MAX_BREAKPOINTS:
        raise InvalidModelError(
            f"too many coupled limits: {len(table)} rows need up to {per_root[0] + per_root[1] - 1} feasible "
            f"intervals per branch and {sum(cuts) - END_CUTS} crossings; the solver holds {MAX_INTERVALS} and "
            f"{MAX_BREAKPOINTS}"
        )


def coupled_within(model: ArmModel, q: FloatArray, tolerance: float = LIMIT_TOLERANCE) -> np.ndarray:
    """Whether configurations q (..., 7) satisfy every coupled limit and the wrist region."""
    inside = np.ones(np.shape(q)[:-1], dtype=bool)
    for limit in model.coupled_limits:
        inside &= coupled_inside(limit, q, tolerance)
    if model.wrist_region is not None:
        inside &= region_within(model, q, tolerance)
    return inside


def coupled_margins(model: ArmModel, q: FloatArray) -> FloatArray:
    """Normalised margins (..., L) of the coupled limits and then the wrist region (1 = centred, 0 = at a
    bound, < 0 outside)."""
    q = np.asarray(q, dtype=float)
    out = np.empty((*q.shape[:-1], len(model.coupled_limits) + (model.wrist_region is not None)))
    for k, limit in enumerate(model.coupled_limits):
        value = limit.value(q)
        inside = np.minimum(value - limit.lower, limit.upper - value)
        # outside: the distance to the nearer bound around the circle, negative
        outside = -np.minimum(value - limit.upper, limit.lower + 2 * np.pi - value)
        out[..., k] = np.where(value <= limit.upper, inside, outside) / limit.half
    if model.wrist_region is not None:
        out[..., -1] = region_margins(model, q)
    return out


def box_margin(model: ArmModel, q: FloatArray, skip_elbow: bool) -> FloatArray:
    """The kernels' per-joint margin (``limit_margin``) of configurations q (..., 7), vectorised."""
    lower, upper = model.lower, model.upper
    half = 0.5 * (upper - lower)
    counted = np.isfinite(lower) & np.isfinite(upper) & (half < np.pi)
    if skip_elbow:
        counted[ELBOW] = False
    if not counted.any():
        return np.ones(np.shape(q)[:-1])
    q = np.asarray(q, dtype=float)[..., counted]
    per_joint = np.minimum(q - lower[counted], upper[counted] - q) / half[counted]
    return np.asarray(np.minimum(per_joint.min(axis=-1), 1.0))


def total_margin(model: ArmModel, q: FloatArray, skip_elbow: bool) -> FloatArray:
    """Smallest normalised margin of the per-joint and the coupled limits of configurations q (..., 7)."""
    margin = box_margin(model, q, skip_elbow)
    if model.coupled_limits or model.wrist_region is not None:
        margin = np.minimum(margin, coupled_margins(model, q).min(axis=-1))
    return margin


def combination_text(coefficients: tuple[float, ...]) -> str:
    """``q1 + q3`` for coefficients (1, 0, 1, 0, 0, 0, 0)."""
    terms = [(c, j + 1) for j, c in enumerate(coefficients) if c != 0]
    text = ""
    for k, (c, j) in enumerate(terms):
        sign = "-" if c < 0 else ("+" if k else "")
        size = "" if abs(c) == 1 else f"{abs(c):g} "
        text += f"{' ' if k else ''}{sign}{' ' if k else ''}{size}q{j}"
    return text.strip()

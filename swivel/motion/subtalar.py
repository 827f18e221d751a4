"""Subtalar joint models (Huesa Berral 2016, Universidad de Málaga): the talar head, a sphere of radius R,
moves on the calcaneal posterior facet, a cylinder of radius r about the Y axis; ϕ is the angle between the
cylinder axis and the joint axis. One degree of freedom, the travel angle t [rad].

- H1, fixed axis (a revolute joint about Y through the origin): A = R_y(t),
  E = ((R+r) sin t, (R+r) cot ϕ, (R+r) cos t).
- H3, screw: A = R_y(t), E as H1 with y shifted by −pitch·t (the thesis leaves the pitch open; default 0).
- H2, evolving axis (|E − P| constant, P = (0, r cot ϕ, r)):
  y(t) = r cot ϕ + √(R² cot²ϕ + 2r(R+r)(cos t − 1)), D = y − r cot ϕ, K = 1/√(D² + r² sin²t),
  e1 = K (D cos t, −r sin t, −D sin t), e2 = K (r sin t cos t, D, −r sin²t), e3 = (sin t, 0, cos t).

Errata of the thesis fixed here: the normalisation is K = sin ϕ/√(R² − h² sin²ϕ) (printed with sin²ϕ, which
gives columns of norm sin ϕ), equal to 1/√(D² + r² sin²t); the axis components (75)/(76) carry a minus sign;
the code's cos² in their denominator is cos. Range: the root is real for |t| ≤ t_max =
arccos(1 − R²/(2 r (R+r) tan²ϕ)), 36.4435° for R = 17.85 mm, r = 20.98 mm, ϕ = 45°; the axis speed diverges
there. The same range is used for all three hypotheses, as in the thesis's plots.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import Any, Literal

import casadi as ca
import numpy as np

from swivel.errors import InvalidInputError
from swivel.kinematics.rotations import FloatArray

Hypothesis = Literal["H1", "H2", "H3"]
SPHERE_RADIUS = 0.01785  # [m] talar head, the thesis's scan
CYLINDER_RADIUS = 0.02098  # [m] posterior facet
AXIS_ANGLE = np.radians(45.0)  # ϕ, after Viladot (2003)


def travel_limit(sphere: float, cylinder: float, phi: float) -> float:
    """t_max [rad] = arccos(1 − R²/(2 r (R+r) tan²ϕ)), π when the bound does not bind."""
    cosine = 1.0 - sphere**2 / (2.0 * cylinder * (sphere + cylinder) * np.tan(phi) ** 2)
    return float(np.arccos(max(cosine, -1.0)))


def pose_expressions(hypothesis: str, t: Any, phi: Any, sphere: Any, cylinder: Any, pitch: Any = 0.0) -> Any:
    """A(t) (3x3) and E(t) (3) as casadi expressions of symbols or numbers (the one source of the formulas)."""
    s, c, cot = ca.sin(t), ca.cos(t), 1.0 / ca.tan(phi)
    big = sphere + cylinder
    if hypothesis == "H2":
        y = cylinder * cot + ca.sqrt(sphere**2 * cot**2 + 2 * cylinder * big * (c - 1))
        d = y - cylinder * cot
        k = 1.0 / ca.sqrt(d**2 + cylinder**2 * s**2)
        e1 = k * ca.vertcat(d * c, -cylinder * s, -d * s)
        e2 = k * ca.vertcat(cylinder * s * c, d, -cylinder * s**2)
    else:
        y = big * cot - (pitch * t if hypothesis == "H3" else 0.0)
        e1 = ca.vertcat(c, 0, -s)
        e2 = ca.vertcat(0, 1, 0)
    e3 = ca.vertcat(s, 0, c)
    return ca.horzcat(e1, e2, e3), ca.vertcat(big * s, y, big * c)


def screw_expressions(hypothesis: str, t: Any, phi: Any, sphere: Any, cylinder: Any, pitch: Any = 0.0) -> Any:
    """ω = vee(dA/dt Aᵀ) per unit of t, the axis point s = E + ω × dE/dt / |ω|² and the pitch ω·Ė/|ω|² [m/rad].

    ``t`` must be a casadi symbol (the derivatives are automatic differentiation)."""
    rotation, centre = pose_expressions(hypothesis, t, phi, sphere, cylinder, pitch)
    rate = ca.reshape(ca.jacobian(ca.vec(rotation), t), 3, 3)
    spin = rate @ rotation.T
    omega = 0.5 * ca.vertcat(spin[2, 1] - spin[1, 2], spin[0, 2] - spin[2, 0], spin[1, 0] - spin[0, 1])
    velocity = ca.jacobian(centre, t)
    squared = ca.dot(omega, omega)
    return omega, centre + ca.cross(omega, velocity) / squared, ca.dot(omega, velocity) / squared


@dataclass(frozen=True)
class SubtalarJoint:
    """One hypothesis with its geometry: ``sphere`` R and ``cylinder`` r [m], ``phi`` ϕ [rad], ``pitch`` [m/rad]
    (H3 only). The talus frame (A, E) is given relative to the calcaneus (cylinder) frame."""

    hypothesis: Hypothesis = "H2"
    sphere: float = SPHERE_RADIUS
    cylinder: float = CYLINDER_RADIUS
    phi: float = AXIS_ANGLE
    pitch: float = 0.0

    def __post_init__(self) -> None:
        if self.hypothesis not in ("H1", "H2", "H3"):
            raise InvalidInputError(f"unknown subtalar hypothesis {self.hypothesis!r}: expected H1, H2 or H3")
        if not (self.sphere > 0 and self.cylinder > 0 and 0 < self.phi < np.pi / 2):
            raise InvalidInputError("subtalar model: R and r must be positive and phi in (0, pi/2) rad")

    @property
    def t_max(self) -> float:
        """The travel range |t| ≤ t_max [rad]."""
        return travel_limit(self.sphere, self.cylinder, self.phi)

    @cached_property
    def _functions(self) -> tuple[ca.Function, ca.Function]:
        t = ca.SX.sym("t")
        rotation, centre = pose_expressions(self.hypothesis, t, self.phi, self.sphere, self.cylinder, self.pitch)
        omega, point, pitch = screw_expressions(self.hypothesis, t, self.phi, self.sphere, self.cylinder, self.pitch)
        return ca.Function("pose", [t], [ca.vec(rotation), centre]), ca.Function("screw", [t], [omega, point, pitch])

    def _travel(self, t: FloatArray | float) -> FloatArray:
        travel = np.atleast_1d(np.asarray(t, dtype=float))
        if (np.abs(travel) > self.t_max * (1 + 1e-12)).any() or not np.isfinite(travel).all():
            raise InvalidInputError(f"travel angle outside |t| <= t_max = {np.degrees(self.t_max):.4f} deg")
        return travel

    def orientation(self, t: FloatArray | float) -> FloatArray:
        """A(t) (n, 3, 3): the talus axes e1, e2, e3 as columns, in the calcaneus frame."""
        travel = self._travel(t)
        flat = np.asarray(self._functions[0].map(travel.size)(travel)[0])
        return flat.T.reshape(-1, 3, 3).transpose(0, 2, 1)

    def centre(self, t: FloatArray | float) -> FloatArray:
        """E(t) (n, 3) [m]: the sphere centre in the calcaneus frame."""
        travel = self._travel(t)
        return np.asarray(self._functions[0].map(travel.size)(travel)[1]).T

    def screw_axis(self, t: FloatArray | float) -> tuple[FloatArray, FloatArray, FloatArray]:
        """Instantaneous screw axis per unit of t: ω (n, 3) [rad/rad], the axis point nearest E (n, 3) [m] and
        the pitch (n,) [m/rad], in the calcaneus frame (undefined at t = ±t_max for H2)."""
        travel = self._travel(t)
        omega, point, pitch = self._functions[1].map(travel.size)(travel)
        return np.asarray(omega).T, np.asarray(point).T, np.asarray(pitch).ravel()

"""Fixed-versus-evolving axis test: is one hinge axis, fixed in both segments, enough to explain the motion?

The test the subtalar study (Huesa Berral 2016) could not make numerically: fit one fixed axis (SARA), then
compare its joint residual with the residual the marker noise alone explains (the clusters' own rigid-fit
RMS). A fixed hinge leaves a residual of the order of the noise; an evolving axis (or a screw) leaves a
systematic one. The spread of the finite helical axes is reported alongside.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from swivel.motion.analysis import Prepared
from swivel.motion.cluster import relative_poses
from swivel.motion.helical import angle_step_pairs, finite_axes
from swivel.motion.mean_axis import MeanAxis, mean_axis
from swivel.motion.sara import JointFit, sara

#: Joint residual over noise residual above this: the axis is not fixed.
DEFAULT_RATIO = 3.0
#: [m] floor of the noise residual (noise-free data): a fixed axis then needs a residual below ~3e-9 m.
NOISE_FLOOR = 1e-9


@dataclass(frozen=True)
class FixedAxisTest:
    """``ratio`` = joint residual RMS / cluster-fit RMS; ``evolving`` when it exceeds ``threshold``.

    Attributes:
        joint_rms, noise_rms: [m]. ``fha``: dispersion of finite helical axes (``min_angle`` apart).
    """

    fit: JointFit
    joint_rms: float
    noise_rms: float
    ratio: float
    threshold: float
    evolving: bool
    fha: MeanAxis | None


def fixed_axis_test(
    prepared: Prepared, threshold: float = DEFAULT_RATIO, min_angle: float = np.radians(5.0)
) -> FixedAxisTest:
    """Test one trial (the prepared poses of two clusters); see the module docstring."""
    fit = sara(prepared.proximal, prepared.distal, "axis")
    noise = float(np.sqrt(np.mean(prepared.proximal.rms**2 + prepared.distal.rms**2)))
    noise_rms = max(noise, NOISE_FLOOR)
    ratio = fit.rms_residual / noise_rms
    rotation, translation = relative_poses(prepared.proximal, prepared.distal)
    pairs = angle_step_pairs(rotation, min_angle)
    fha = None
    if pairs.shape[0] >= 2:
        helical = finite_axes(rotation, translation, pairs, min_angle)
        fha = mean_axis(helical.point[helical.valid], helical.direction[helical.valid])
    return FixedAxisTest(fit, fit.rms_residual, noise, ratio, threshold, bool(ratio > threshold), fha)

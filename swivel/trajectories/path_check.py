"""The dense limit check of a path timing: the time stretch that brings s(t) inside every limit."""

from __future__ import annotations

import numpy as np

from swivel.trajectories.limits import KinematicLimits
from swivel.trajectories.path_timing import PathDerivatives, PathTiming


def limit_excess(
    path: PathDerivatives,
    timing: PathTiming,
    limits: KinematicLimits,
    speed: float | None = None,
    hand_acceleration: float | None = None,
    samples: int = 20_000,
) -> float:
    """The smallest time stretch (>= 1) that brings ``timing`` inside every limit on a dense time grid and at
    the instants it passes each grid point of ``path`` (between those the derivatives are interpolated)."""
    times = np.union1d(np.linspace(0.0, timing.duration, samples), timing.starts * timing.stretch)
    passing = np.maximum.accumulate(timing.at(times)[:, 0])  # and the instants s passes each grid point
    times = np.union1d(times, np.interp(path.s, passing, times))
    s, sd, sdd, sddd = timing.at(times).T
    d1, d2, d3, p1, p2 = path.at(np.clip(s, path.s[0], path.s[-1]))
    sd, sdd, sddd = sd[:, None], sdd[:, None], sddd[:, None]
    ratios = [
        np.abs(d1 * sd).max(axis=0) / limits.velocity,
        np.sqrt(np.abs(d2 * sd**2 + d1 * sdd).max(axis=0) / limits.acceleration),
        np.cbrt(np.abs(d3 * sd**3 + 3 * d2 * sd * sdd + d1 * sddd).max(axis=0) / limits.jerk),
    ]
    # The samples' qdd interpolates q'' and q' linearly between grid points: its time derivative uses their
    # slopes in the cell (on both sides of a grid point), which differ from q''' where the path turns
    # sharply (next to a wrist gimbal); bound that jerk too.
    width = np.diff(path.s)[:, None]
    slope1, slope2 = np.diff(path.d1, axis=0) / width, np.diff(path.d2, axis=0) / width
    for side in ("left", "right"):
        cell = np.clip(np.searchsorted(path.s, s, side=side) - 1, 0, width.size - 1)
        jerk = slope2[cell] * sd**3 + (2 * d2 + slope1[cell]) * sd * sdd + d1 * sddd
        ratios.append(np.cbrt(np.abs(jerk).max(axis=0) / limits.jerk))
    if speed is not None:
        ratios.append(np.array([np.linalg.norm(p1 * sd, axis=1).max() / speed]))
    if hand_acceleration is not None:
        ratios.append(np.sqrt([np.linalg.norm(p2 * sd**2 + p1 * sdd, axis=1).max() / hand_acceleration]))
    return max(1.0, float(np.max(np.concatenate(ratios))))

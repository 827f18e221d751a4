"""Plots for people (matplotlib, headless): theta_i(phi) sweeps and trajectories against time."""

from __future__ import annotations

import io
from collections.abc import Sequence
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import numpy as np

    from swivel.kinematics.model import ArmModel
    from swivel.solvers.sweep import Sweep
    from swivel.trajectories.limits import KinematicLimits
    from swivel.trajectories.samples import Samples

#: The image formats the plots render, with their media types (the HTTP answers' and the files' suffixes).
PLOT_MEDIA_TYPES = {"png": "image/png", "svg": "image/svg+xml"}


def sweep_plot(model: ArmModel, sweep: Sweep, image_format: str = "png") -> bytes:
    """One panel per joint: theta(phi) of each branch that is feasible somewhere (else the first branch),
    joint limits shaded grey, feasible stretches drawn thick, the first feasible branch's feasible phi in green.
    Degrees for the reader."""
    import matplotlib
    import numpy as np

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from swivel.solvers.closed_form import BRANCHES

    plotted = [b for b in range(len(BRANCHES)) if sweep.intervals[b]] or [0]
    phi_deg = np.degrees(sweep.phi)
    figure, axes = plt.subplots(7, 1, figsize=(9, 14), sharex=True, constrained_layout=True)
    colours = plt.get_cmap("tab10")
    for joint, axis in enumerate(axes):
        lo, hi = model.lower[joint], model.upper[joint]
        for k, branch in enumerate(plotted):
            values = np.degrees(sweep.q_unwrapped[:, branch, joint])
            label = "branch s/e/w " + "/".join(f"{v:+d}" for v in BRANCHES[branch])
            axis.plot(phi_deg, values, color=colours(k), linewidth=0.8, alpha=0.6, label=label)
            feasible = np.where(sweep.within_limits[:, branch], values, np.nan)
            axis.plot(phi_deg, feasible, color=colours(k), linewidth=2.5)
            if np.isfinite(lo) and np.isfinite(hi):
                # shade the limit band at every 2*pi shift the unwrapped curve visits
                low, high = np.nanmin(values), np.nanmax(values)
                if hi - lo >= 2 * np.pi:  # every angle has a shift inside: one band (limits of +-1000 rad were
                    axis.axhspan(low, high, color="0.88", zorder=0)  # hundreds of thousands of bands, 28 s)
                    continue
                first = int(np.floor((low - np.degrees(hi)) / 360))
                last = int(np.ceil((high - np.degrees(lo)) / 360))
                for shift in range(first, last + 1):
                    axis.axhspan(np.degrees(lo) + 360 * shift, np.degrees(hi) + 360 * shift, color="0.88", zorder=0)
        low = min(np.nanmin(np.degrees(sweep.q_unwrapped[:, b, joint])) for b in plotted)
        high = max(np.nanmax(np.degrees(sweep.q_unwrapped[:, b, joint])) for b in plotted)
        pad = max(10.0, 0.1 * (high - low))
        axis.set_ylim(low - pad, high + pad)
        axis.set_ylabel(f"θ{joint + 1} {model.joints[joint].name} [deg]", fontsize=8)
        axis.grid(True, linewidth=0.3)
    for branch in plotted[:1]:  # the first feasible branch's feasible phi, lightly, behind everything
        for lo_phi, hi_phi in sweep.intervals[branch]:
            for axis in axes:
                axis.axvspan(np.degrees(lo_phi), np.degrees(hi_phi), color="tab:green", alpha=0.07, zorder=0)
    axes[0].legend(fontsize=7, loc="upper right")
    axes[0].set_title(f"{model.name}: joint angles along the self-motion (grey: limits, thick: feasible)", fontsize=9)
    axes[-1].set_xlabel("swivel angle φ [deg]")
    buffer = io.BytesIO()
    figure.savefig(buffer, format=image_format, dpi=90)
    plt.close(figure)
    return buffer.getvalue()


def trajectory_plot(
    names: Sequence[str],
    samples: Samples,
    limits: KinematicLimits | None = None,
    image_format: str = "png",
    phi: np.ndarray | None = None,
    hand_speed: np.ndarray | None = None,
) -> bytes:
    """Panels against time: q [deg], qd [deg/s], qdd [deg/s^2] of every joint, each joint's limits
    (position, velocity, acceleration) drawn dashed in its colour; for Cartesian plans also the hand speed
    [m/s] and the swivel angle phi [deg] when given (one value per sample)."""
    import matplotlib
    import numpy as np

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    extra = [
        (label, values) for label, values in (("hand speed [m/s]", hand_speed), ("φ [deg]", phi)) if values is not None
    ]
    figure, axes = plt.subplots(
        3 + len(extra), 1, figsize=(10, 9 + 2.5 * len(extra)), sharex=True, constrained_layout=True
    )
    colours = plt.get_cmap("tab10")
    panels = (
        ("q [deg]", samples.q, None if limits is None else (limits.lower, limits.upper)),
        ("qd [deg/s]", samples.qd, None if limits is None else (-limits.velocity, limits.velocity)),
        ("qdd [deg/s²]", samples.qdd, None if limits is None else (-limits.acceleration, limits.acceleration)),
    )
    for axis, (label, values) in zip(axes[3:], extra, strict=True):
        axis.plot(samples.t, np.degrees(np.unwrap(values)) if label.startswith("φ") else values, color="black")
        axis.set_ylabel(label)
        axis.grid(True, alpha=0.3)
    for axis, (label, values, bound) in zip(axes[:3], panels, strict=True):
        for joint, name in enumerate(names):
            axis.plot(samples.t, np.degrees(values[:, joint]), color=colours(joint), linewidth=1.2, label=name)
            for value in () if bound is None else (bound[0][joint], bound[1][joint]):
                if np.isfinite(value):
                    axis.axhline(np.degrees(value), color=colours(joint), linestyle="--", linewidth=0.7)
        axis.set_ylabel(label)
        axis.grid(True, alpha=0.3)
    axes[0].legend(loc="upper right", fontsize="small", ncol=min(len(names), 4))
    axes[-1].set_xlabel("time [s]")
    buffer = io.BytesIO()
    figure.savefig(buffer, format=image_format, dpi=110)
    plt.close(figure)
    return buffer.getvalue()

"""A figure of a functional axis for a paper: the bundle of per-frame (or helical) axes, the mean axis, and
the proximal and distal segment frames, in the proximal cluster frame (matplotlib, headless)."""

from __future__ import annotations

import io

import numpy as np

from swivel.kinematics.rotations import FloatArray
from swivel.motion.analysis import AxisAnalysis
from swivel.motion.markers import unit_scale

MAX_LINES = 150  # more would only darken the figure


def _segment(point: FloatArray, direction: FloatArray, centre: FloatArray, half: float) -> FloatArray:
    """Two end points of the line (point, direction) around its point nearest ``centre``."""
    n = direction / np.linalg.norm(direction)
    middle = point + ((centre - point) @ n) * n
    return np.stack([middle - half * n, middle + half * n])


def _frame(axes3d: object, rotation: FloatArray, origin: FloatArray, length: float, label: str) -> None:
    for k, colour in enumerate(("tab:red", "tab:green", "tab:blue")):
        tip = origin + length * rotation[:, k]
        axes3d.plot(*np.stack([origin, tip]).T, color=colour, linewidth=2.0)  # type: ignore[attr-defined]
    axes3d.text(*origin, f" {label}", fontsize=10)  # type: ignore[attr-defined]


def axis_plot(analysis: AxisAnalysis, units: str = "mm", image_format: str = "png", title: str | None = None) -> bytes:
    """PNG or SVG bytes: axes in the proximal frame, lengths in ``units``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    scale = unit_scale(units)
    centre = analysis.dispersion.point
    prepared = analysis.prepared
    distal_rotation = prepared.proximal.rotation[0].T @ prepared.distal.rotation[0]
    distal_origin = prepared.proximal.rotation[0].T @ (
        prepared.distal.translation[0] - prepared.proximal.translation[0]
    )
    extent = max(float(np.linalg.norm(distal_origin - centre)), float(np.linalg.norm(centre)), 0.02)
    half = 0.8 * extent
    figure = plt.figure(figsize=(6.5, 5.5), constrained_layout=True)
    axes3d = figure.add_subplot(projection="3d")
    picks = np.linspace(0, analysis.bundle_points.shape[0] - 1, min(MAX_LINES, analysis.bundle_points.shape[0]))
    for i in np.unique(picks.astype(int)):
        ends = _segment(analysis.bundle_points[i], analysis.bundle_directions[i], centre, half) / scale
        axes3d.plot(*ends.T, color="tab:gray", linewidth=0.6, alpha=0.35)
    mean = _segment(analysis.point, analysis.direction, centre, 1.2 * half) / scale
    axes3d.plot(*mean.T, color="black", linewidth=3.0, label="mean axis")
    axes3d.plot(
        [], [], color="tab:gray", linewidth=1.0, label=f"{analysis.method.upper()} axes ({analysis.dispersion.count})"
    )
    for colour, name in (("tab:red", "x"), ("tab:green", "y"), ("tab:blue", "z")):
        axes3d.plot([], [], color=colour, linewidth=2.0, label=f"segment {name} axis")
    length = 0.4 * extent / scale
    _frame(axes3d, np.eye(3), np.zeros(3), length, "proximal")
    _frame(axes3d, distal_rotation, distal_origin / scale, length, "distal")
    everything = np.concatenate([mean, [np.zeros(3), distal_origin / scale]])
    low, high = everything.min(axis=0), everything.max(axis=0)
    middle, radius = 0.5 * (low + high), 0.55 * float((high - low).max())
    axes3d.set_xlim(middle[0] - radius, middle[0] + radius)
    axes3d.set_ylim(middle[1] - radius, middle[1] + radius)
    axes3d.set_zlim(middle[2] - radius, middle[2] + radius)
    axes3d.set_box_aspect((1, 1, 1))
    for setter, name in ((axes3d.set_xlabel, "x"), (axes3d.set_ylabel, "y"), (axes3d.set_zlabel, "z")):
        setter(f"{name} [{units}]", fontsize=11)
    spread = analysis.dispersion
    axes3d.set_title(
        title
        or f"{analysis.method.upper()}: d_eff = {spread.d_eff / scale:.3g} {units}, "
        f"chi_eff = {np.degrees(spread.chi_eff):.3g} deg",
        fontsize=12,
    )
    axes3d.legend(loc="upper left", fontsize=10)
    buffer = io.BytesIO()
    figure.savefig(buffer, format=image_format, dpi=200)
    plt.close(figure)
    return buffer.getvalue()

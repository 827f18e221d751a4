"""Slice plots of a workspace map (matplotlib, headless): planes through the shoulder, colour = reachable fraction."""

from __future__ import annotations

import io
from typing import TYPE_CHECKING, Any

import numpy as np

from swivel.errors import InvalidInputError
from swivel.kinematics.rotations import FloatArray

if TYPE_CHECKING:
    import xarray as xr

#: The planes drawn: (the axis held fixed, the two in-plane axes), each through the shoulder's grid plane.
PLANES = (("z", "x", "y"), ("y", "x", "z"), ("x", "y", "z"))


def _edges(centres: FloatArray) -> FloatArray:
    middle = 0.5 * (centres[1:] + centres[:-1])
    return np.concatenate([[2 * centres[0] - middle[0]], middle, [2 * centres[-1] - middle[-1]]])


def _panel(axis: Any, dataset: xr.Dataset, fixed: str, across: str, up: str, variable: str, top: float) -> Any:
    import matplotlib

    shoulder = dict(zip(("x", "y", "z"), dataset.attrs["shoulder_m"], strict=True))
    plane = dataset[variable].sel({fixed: shoulder[fixed]}, method="nearest")
    at = float(plane[fixed])
    values = plane.transpose(up, across).values
    colours = matplotlib.colormaps["viridis"].with_extremes(bad="0.88")  # grey: no orientation reachable
    image = axis.pcolormesh(
        _edges(dataset[across].values),
        _edges(dataset[up].values),
        np.ma.masked_where(~(values > 0), values),
        cmap=colours,
        vmin=0.0,
        vmax=top,
        shading="flat",
    )
    reach, offset = float(dataset.attrs["hand_reach_m"]), abs(at - shoulder[fixed])
    if offset < reach:  # the hand's reach sphere cut by this plane
        radius = np.sqrt(reach**2 - offset**2)
        angle = np.linspace(0, 2 * np.pi, 361)
        circle = (shoulder[across] + radius * np.cos(angle), shoulder[up] + radius * np.sin(angle))
        axis.plot(*circle, "k--", lw=0.8, label="largest hand reach")
    axis.plot(shoulder[across], shoulder[up], marker="+", color="red", markersize=12, mew=2, label="shoulder")
    axis.set_aspect("equal")
    axis.set_xlabel(f"{across} [m]")
    axis.set_ylabel(f"{up} [m]")
    axis.set_title(f"plane {fixed} = {at:.3f} m", fontsize=10)
    axis.legend(loc="lower left", fontsize=7, framealpha=0.7)
    return image


def slice_plot(dataset: xr.Dataset, image_format: str = "png", variable: str = "reachable_fraction") -> bytes:
    """The map's planes through the shoulder (horizontal, then the two vertical ones), colour = ``variable``
    (a fraction, 0 to the map's largest value rounded up to a tenth; grey where 0); the dashed circle is the
    hand's largest reach. Returns the image bytes."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    planes = [p for p in PLANES if dataset.sizes[p[1]] > 1 and dataset.sizes[p[2]] > 1]
    if not planes:
        raise InvalidInputError("a slice plot needs at least two grid points along two axes")
    figure, axes = plt.subplots(1, len(planes), figsize=(5.2 * len(planes), 5.0), constrained_layout=True)
    axes = np.atleast_1d(axes)
    # the colour scale ends at the map's largest value, rounded up to a tenth: low fractions stay distinguishable
    top = max(0.1, float(np.ceil(np.nan_to_num(float(dataset[variable].max())) * 10) / 10))
    for axis, (fixed, across, up) in zip(axes, planes, strict=True):
        image = _panel(axis, dataset, fixed, across, up, variable, top)
    count = dataset.attrs["orientation_count"]
    bar = figure.colorbar(image, ax=list(axes), shrink=0.85)
    bar.set_label(f"{variable.replace('_', ' ')} (grey: 0)")
    model = dataset.attrs["model_id"] or dataset.attrs["model_name"]
    title = f"{model}: {dataset[variable].attrs['long_name']}, {count} per cell; planes through the shoulder"
    figure.suptitle(title, fontsize=11)
    buffer = io.BytesIO()
    with matplotlib.rc_context({"svg.fonttype": "none"}):  # SVG text stays text (searchable, selectable)
        figure.savefig(buffer, format=image_format, dpi=110)
    plt.close(figure)
    return buffer.getvalue()

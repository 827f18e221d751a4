"""The answers of a functional joint axis or centre as plain data (lengths in the answer's unit, angles in
radians): the use case behind POST /v1/motion/axis[/file], /v1/motion/centre[/file] and ``swivel axis`` /
``swivel centre``, which only shape them (schemas, JSON, tables)."""

from __future__ import annotations

from typing import Any, Literal

from swivel.errors import InvalidInputError
from swivel.kinematics.rotations import FloatArray
from swivel.motion import Prepared, functional_centre, plane_crossings
from swivel.motion.analysis import AxisAnalysis
from swivel.motion.markers import MarkerData, unit_scale
from swivel.motion.mean_axis import MeanAxis

Units = Literal["mm", "m"]
#: The frame an axis answer's ``axis``, ``dispersion`` and ``crossings`` are in.
AXIS_FRAME = (
    "the proximal template's frame: a given template's own frame, else origin at the cluster centroid and "
    "the lab's axes at the first frame used"
)


def marker_names(text: str, what: str) -> list[str]:
    """Comma-separated marker names of a rigid cluster (at least 3); ``what`` names the field in errors."""
    names = [n.strip() for n in text.split(",") if n.strip()]
    if len(names) < 3:
        raise InvalidInputError(f"{what}: a rigid cluster needs at least 3 marker names, got {len(names)}")
    return names


def answer_units(markers: MarkerData) -> Units:
    """The unit to answer in: the file's own when it is mm or m, else mm."""
    return "m" if markers.units == "m" else "mm"


def frames_used(prepared: Prepared, first_frame: int) -> dict[str, int]:
    """How many frames were used and the first and last, numbered as in the source."""
    return {
        "count": int(prepared.frames.size),
        "first": first_frame + int(prepared.frames[0]),
        "last": first_frame + int(prepared.frames[-1]),
    }


def cluster_rms(prepared: Prepared, scale: float) -> dict[str, float]:
    """Mean rigid-fit RMS of each cluster [answer units]."""
    return {
        "proximal": float(prepared.proximal.rms.mean() / scale),
        "distal": float(prepared.distal.rms.mean() / scale),
    }


def dispersion(spread: MeanAxis, scale: float) -> dict[str, Any]:
    """Woltring's mean axis of a bundle and its spread [answer units, rad]."""
    return {
        "point": (spread.point / scale).tolist(),
        "direction": spread.direction.tolist(),
        "d_eff": spread.d_eff / scale,
        "chi_eff": spread.chi_eff,
        "parallel": spread.parallel,
        "count": spread.count,
    }


def crossings(
    point: FloatArray, direction: FloatArray, half_width: float | None, scale: float
) -> dict[str, Any] | None:
    """Where the line crosses y = +-half_width ([answer units]; None without a half-width)."""
    if half_width is None:
        return None
    c = plane_crossings(point, direction, half_width * scale)
    return {
        "positive": (c.positive / scale).tolist(),
        "negative": (c.negative / scale).tolist(),
        "transverse": c.transverse,
        "frontal": c.frontal,
    }


def axis_answer(analysis: AxisAnalysis, units: Units, half_width: float | None, first_frame: int = 1) -> dict[str, Any]:
    """The answer to an axis request, in ``units`` (the fields of the API's AxisResponse, in its order)."""
    scale = unit_scale(units)
    fit = analysis.fit
    return {
        "method": analysis.method,
        "units": units,
        "frame": AXIS_FRAME,
        "axis": {"point": (analysis.point / scale).tolist(), "direction": analysis.direction.tolist()},
        "axis_lab": {
            "points": (analysis.point_lab / scale).tolist(),
            "directions": analysis.direction_lab.tolist(),
        },
        "singular_values": None if fit is None else fit.singular_values.tolist(),
        "residual_rms": None if fit is None else fit.rms_residual / scale,
        "dispersion": dispersion(analysis.dispersion, scale),
        "crossings": crossings(analysis.point, analysis.direction, half_width, scale),
        "cluster_rms": cluster_rms(analysis.prepared, scale),
        "frames_used": frames_used(analysis.prepared, first_frame),
        "effective_cutoff": analysis.prepared.effective_cutoff,
    }


def centre_answer(prepared: Prepared, method: str, units: Units, first_frame: int = 1) -> dict[str, Any]:
    """The answer to a centre request, in ``units`` (the fields of the API's CentreResponse, in its order)."""
    scale = unit_scale(units)
    fit = functional_centre(prepared, method)  # type: ignore[arg-type]
    return {
        "method": method,
        "units": units,
        "kind": fit.kind,
        "centre_proximal": (fit.point_proximal / scale).tolist(),
        "centre_distal": (fit.point_distal / scale).tolist(),
        "centre_lab": (fit.point_lab / scale).tolist(),
        "singular_values": fit.singular_values.tolist(),
        "residual_rms": fit.rms_residual / scale,
        "cluster_rms": cluster_rms(prepared, scale),
        "frames_used": frames_used(prepared, first_frame),
        "effective_cutoff": prepared.effective_cutoff,
    }


def without_none(value: Any) -> Any:
    """``value`` with every None-valued key dropped, recursively (the API's ``exclude_none`` answers)."""
    if isinstance(value, dict):
        return {k: without_none(v) for k, v in value.items() if v is not None}
    if isinstance(value, list):
        return [without_none(v) for v in value]
    return value

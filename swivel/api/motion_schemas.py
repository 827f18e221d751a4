"""Request and response schemas of the motion-capture endpoints. Lengths in the request's ``units`` (mm or m,
echoed in the answer), angles in radians, rates in Hz; a gap in a marker array is ``null``."""

from __future__ import annotations

from typing import Annotated, Literal

import numpy as np
from pydantic import ConfigDict, Field

from swivel.api.schemas import Strict, _examples
from swivel.motion.synthetic import synthetic_trial

Units = Literal["mm", "m"]
#: Bounds that keep every sum of squares finite (a lab is not 1e7 units across).
Coordinate = Annotated[float, Field(ge=-1e7, le=1e7)]
Component = Annotated[float, Field(ge=-1e6, le=1e6)]
Vector3 = Annotated[list[Coordinate], Field(min_length=3, max_length=3, description="x, y, z [units], |.| <= 1e7")]
Direction3 = Annotated[list[Component], Field(min_length=3, max_length=3, description="components <= 1e6")]
MaybeCoordinate = Annotated[
    list[Coordinate | None], Field(min_length=3, max_length=3, description="x, y, z or nulls (a gap)")
]
FrameMarkers = Annotated[list[MaybeCoordinate], Field(min_length=1, description="one frame: markers x 3")]
MarkerArray = Annotated[list[FrameMarkers], Field(min_length=1, description="frames x markers x 3 [units]")]


def _example_trial(kind: Literal["hinge", "ball"]) -> dict[str, object]:
    """A small noise-free trial (40 frames at 100 Hz, 3 markers per cluster) for /docs, in mm."""
    trial = synthetic_trial(kind, frames=40, cycles=1.0, range_of_motion=np.radians(60.0))
    mm = np.round(trial.markers.positions * 1e3, 4)
    return {"proximal": {"markers": mm[:, :3].tolist()}, "distal": {"markers": mm[:, 4:7].tolist()}}


class Cluster(Strict):
    markers: MarkerArray = Field(description="positions of one rigid cluster (>= 3 non-collinear markers)")
    template: list[Vector3] | None = Field(
        None,
        description="the cluster's markers in its own frame, e.g. from a static trial [units]; default: "
        "from this trial (see template)",
    )


class FilterSpec(Strict):
    """Zero-phase Butterworth low-pass (applied forward and backward); the answer reports its -3 dB point."""

    cutoff: float = Field(7.0, gt=0, description="design cut-off [Hz]")
    order: int = Field(4, ge=1, le=10)
    trim: int = Field(20, ge=0, le=10_000, description="frames dropped at each end after filtering")


class TrialOptions(Strict):
    units: Units = Field("mm", description="length unit of the markers, echoed in the answer")
    rate: float = Field(100.0, gt=0, le=100_000, description="sampling rate [Hz]")
    filter: FilterSpec | None = Field(
        default_factory=FilterSpec, description="null: no filter (default: order 4, 7 Hz, trim 20)"
    )
    gaps: Literal["longest", "mask"] = Field(
        "longest", description="frames with a missing marker: keep the longest gap-free window, or skip them"
    )
    template: Literal["mean", "first"] = Field("mean", description="cluster template: trial mean or first frame")


class AxisOptions(TrialOptions):
    method: Literal["sara", "iha", "fha"] = Field(description="SARA (bilateral), instantaneous or finite helical")
    min_speed: float = Field(0.1745, gt=0, description="IHA: frames with |omega| below it are skipped [rad/s]")
    min_angle: float = Field(0.0873, gt=0, le=3.14, description="FHA: rotation between the paired poses [rad]")
    step: int | None = Field(None, ge=1, description="FHA: pair frames i, i+step instead (frames)")
    half_width: float | None = Field(
        None,
        gt=0,
        le=1e7,
        description="also give where the axis crosses the planes y = +-half_width of the proximal frame",
    )


class AxisRequest(AxisOptions):
    model_config = ConfigDict(
        json_schema_extra=_examples(
            {"method": "sara", "units": "mm", "rate": 100, "filter": None, **_example_trial("hinge")}
        )
    )

    proximal: Cluster
    distal: Cluster


class CentreOptions(TrialOptions):
    method: Literal["score", "sara"] = Field(
        description="SCoRE (a ball joint's centre), or SARA with the rank from the singular values"
    )


class CentreRequest(CentreOptions):
    model_config = ConfigDict(
        json_schema_extra=_examples({"method": "score", "units": "mm", "filter": None, **_example_trial("ball")})
    )

    proximal: Cluster
    distal: Cluster


class Line(Strict):
    point: Vector3 = Field(description="[units]")
    direction: Direction3 = Field(description="any length, any sign")


class FramesUsed(Strict):
    count: int
    first: int = Field(description="number of the first frame used, counted as in the source (1-based)")
    last: int


class Dispersion(Strict):
    """Woltring's mean axis of the bundle and the bundle's spread."""

    point: list[float] = Field(description="c_opt [units]")
    direction: list[float] = Field(description="n_opt (unit)")
    d_eff: float = Field(description="RMS distance from c_opt to the axes [units]")
    chi_eff: float = Field(description="angular dispersion [rad]")
    parallel: bool = Field(description="all axes parallel: c_opt is the mean axis point nearest the reference")
    count: int


class Crossings(Strict):
    positive: list[float] = Field(description="where the axis crosses y = +half_width [units]")
    negative: list[float] = Field(description="where it crosses y = -half_width [units]")
    transverse: float = Field(description="atan2(n_x, n_y) [rad]")
    frontal: float = Field(description="atan2(n_z, n_y) [rad]")


class LabLines(Strict):
    points: list[list[float]] = Field(description="per frame used [units]")
    directions: list[list[float]]


class AxisResponse(Strict):
    method: str
    units: Units
    frame: str = Field(
        "the proximal template's frame: a given template's own frame, else origin at the cluster centroid and "
        "the lab's axes at the first frame used",
        description="the frame of ``axis``, ``dispersion`` and ``crossings``",
    )
    axis: Line
    axis_lab: LabLines = Field(description="the axis in the lab, per frame used")
    singular_values: list[float] | None = Field(None, description="SARA: the six singular values, descending")
    residual_rms: float | None = Field(None, description="SARA: RMS of |R1 c1 + t1 - (R2 c2 + t2)| [units]")
    dispersion: Dispersion
    crossings: Crossings | None = None
    cluster_rms: dict[str, float] = Field(description="mean rigid-fit RMS of each cluster [units]")
    frames_used: FramesUsed
    effective_cutoff: float | None = Field(description="-3 dB frequency of the forward-backward filter [Hz]")


class CentreResponse(Strict):
    method: str
    units: Units
    kind: Literal["centre", "axis"] = Field(
        description="SARA on a hinge-like trial: 'axis', and the point is the axis point nearest both frame origins"
    )
    centre_proximal: list[float] = Field(description="in the proximal cluster frame [units]")
    centre_distal: list[float] = Field(description="in the distal cluster frame [units]")
    centre_lab: list[list[float]] = Field(description="per frame used, the mean of both estimates [units]")
    singular_values: list[float]
    residual_rms: float = Field(description="[units]")
    cluster_rms: dict[str, float]
    frames_used: FramesUsed
    effective_cutoff: float | None


class MeanAxisRequest(Strict):
    model_config = ConfigDict(
        json_schema_extra=_examples(
            {
                "units": "mm",
                "axes": [
                    {"point": [0, 0, 0], "direction": [0.05, 1, 0]},
                    {"point": [0, 0, 0], "direction": [-0.05, 1, 0]},
                    {"point": [1, 0, 0], "direction": [0, -1, 0]},
                ],
                "half_width": 40,
            }
        )
    )

    units: Units = "mm"
    axes: list[Line] = Field(min_length=1, max_length=100_000)
    reference: Vector3 | None = Field(None, description="parallel bundles: c_opt is nearest it [units]")
    half_width: float | None = Field(None, gt=0, le=1e7, description="crossings with y = +-half_width [units]")


class MeanAxisResponse(Dispersion):
    units: Units
    crossings: Crossings | None = None


class SegmentPosesRequest(Strict):
    model_config = ConfigDict(
        json_schema_extra=_examples(
            {
                "units": "mm",
                "markers": [
                    [[30, 40, 160], [-30, 40, 190], [30, -40, 210]],
                    [[31, 40, 160], [-29, 40, 190], [31, -40, 210]],
                ],
            },
            {
                "units": "mm",
                "preset": "midpoint",
                "landmarks": {"first": [[0, -30, 100]], "second": [[0, 30, 100]], "third": [[0, -30, 300]]},
            },
        )
    )

    units: Units = "mm"
    markers: MarkerArray | None = Field(None, description="a rigid cluster: Söderkvist-Wedin poses per frame")
    template: list[Vector3] | None = Field(None, description="cluster template (markers x 3) [units]; default mean")
    preset: Literal["midpoint", "origin-axis", "isb-thorax", "isb-humerus-right"] | None = Field(
        None, description="or: anatomical/technical frames from named landmarks by this rule"
    )
    landmarks: dict[str, list[Vector3]] | None = Field(None, description="role -> frames x 3 [units]")


class SegmentPosesResponse(Strict):
    units: Units
    rotation: list[list[list[float]]] = Field(description="per frame, transform_segment_to_lab rotation")
    translation: list[list[float]] = Field(description="per frame, origin in the lab [units]")
    rms: list[float] | None = Field(None, description="cluster fit: per-frame RMS marker residual [units]")
    template: list[list[float]] | None = Field(None, description="cluster fit: the template used [units]")

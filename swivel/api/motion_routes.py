"""Motion-capture routes: validate, bound the work, call swivel.motion, shape the answer. Marker arrays come
as JSON, or as an uploaded C3D / TRC / Vicon CSV file (multipart/form-data) with the clusters' marker names."""

from __future__ import annotations

from typing import Annotated, Any, Literal

import numpy as np
from fastapi import APIRouter, File, Form, Request, UploadFile

from swivel.api import motion_schemas as ms
from swivel.api.routes import error_responses
from swivel.errors import InvalidInputError
from swivel.kinematics.rotations import FloatArray
from swivel.motion import (
    LowPass,
    Options,
    Prepared,
    fit_poses,
    functional_axis,
    mean_axis,
    parse_markers,
    prepare,
    segment_frames,
    template_from,
)
from swivel.motion.analysis import AxisAnalysis, check_budget
from swivel.motion.markers import MarkerData, as_marker_array, unit_scale
from swivel.motion_answers import answer_units, axis_answer, centre_answer, crossings, dispersion, marker_names

router = APIRouter(tags=["motion capture"])
ERRORS = error_responses(
    "Invalid input: a file that is not C3D/TRC/CSV, a missing marker name, a cluster with fewer than 3 or collinear "
    "markers, too few gap-free frames, or too little motion for the method"
)
DEFAULT_MAX_FRAMES, DEFAULT_MAX_MARKERS = 100_000, 200


def _caps(request: Request) -> tuple[int, int]:
    settings = getattr(request.app.state, "settings", None)
    frames = getattr(settings, "max_motion_frames", DEFAULT_MAX_FRAMES)
    markers = getattr(settings, "max_motion_markers", DEFAULT_MAX_MARKERS)
    return int(frames), int(markers)


def _options(spec: ms.TrialOptions, **extra: Any) -> Options:
    lowpass = None if spec.filter is None else LowPass(spec.filter.cutoff, spec.filter.order, spec.filter.trim)
    return Options(lowpass=lowpass, gaps=spec.gaps, template=spec.template, **extra)


def _axis_options(spec: ms.AxisOptions) -> Options:
    return _options(spec, min_speed=spec.min_speed, min_angle=spec.min_angle, step=spec.step)


def _templates(body: ms.AxisRequest | ms.CentreRequest) -> tuple[FloatArray | None, FloatArray | None]:
    scale = unit_scale(body.units)
    return tuple(  # type: ignore[return-value]
        None if c.template is None else np.asarray(c.template, dtype=float) * scale
        for c in (body.proximal, body.distal)
    )


def _clusters(request: Request, body: ms.AxisRequest | ms.CentreRequest) -> tuple[FloatArray, FloatArray]:
    frames = [len(body.proximal.markers), len(body.distal.markers)]
    markers = max(len(f) for c in (body.proximal, body.distal) for f in c.markers)
    check_budget(max(frames), markers * 2, *_caps(request))
    proximal = as_marker_array(body.proximal.markers, body.units, "proximal.markers")
    distal = as_marker_array(body.distal.markers, body.units, "distal.markers")
    return proximal, distal


def axis_response(
    analysis: AxisAnalysis, units: ms.Units, half_width: float | None, first_frame: int = 1
) -> ms.AxisResponse:
    """The answer to an axis request (in ``units``); the use case's data, as the schema."""
    return ms.AxisResponse(**axis_answer(analysis, units, half_width, first_frame))


def centre_response(prepared: Prepared, method: str, units: ms.Units, first_frame: int = 1) -> ms.CentreResponse:
    """The answer to a centre request (in ``units``); the use case's data, as the schema."""
    return ms.CentreResponse(**centre_answer(prepared, method, units, first_frame))


@router.post("/v1/motion/axis", response_model=ms.AxisResponse, responses=ERRORS)
def motion_axis(request: Request, body: ms.AxisRequest) -> ms.AxisResponse:
    """The functional axis of the distal cluster relative to the proximal one: SARA (Ehrig et al. 2007), the
    mean of instantaneous helical axes, or of finite helical axes; with the bundle's dispersion (Woltring)."""
    proximal, distal = _clusters(request, body)
    prepared = prepare(proximal, distal, body.rate, _axis_options(body), _templates(body))
    return axis_response(functional_axis(prepared, body.method, _axis_options(body)), body.units, body.half_width)


@router.post("/v1/motion/centre", response_model=ms.CentreResponse, responses=ERRORS)
def motion_centre(request: Request, body: ms.CentreRequest) -> ms.CentreResponse:
    """The centre of a ball joint: SCoRE (Ehrig et al. 2006), or SARA with the rank from the singular values."""
    proximal, distal = _clusters(request, body)
    prepared = prepare(proximal, distal, body.rate, _options(body), _templates(body))
    return centre_response(prepared, body.method, body.units)


def _upload(
    request: Request, file: UploadFile, proximal: str, distal: str
) -> tuple[MarkerData, FloatArray, FloatArray]:
    markers = parse_markers(file.file.read(), file.filename or "upload")
    check_budget(markers.frames, len(markers.names), *_caps(request))
    return (
        markers,
        markers.select(marker_names(proximal, "proximal"), "proximal"),
        markers.select(marker_names(distal, "distal"), "distal"),
    )


FileField = Annotated[UploadFile, File(description="a C3D, OpenSim TRC or Vicon Trajectories CSV file")]
NamesField = Annotated[str, Form(description="comma-separated marker names of the cluster (>= 3)")]
FilterField = Annotated[bool, Form(description="apply the low-pass (order, cutoff, trim below)")]


@router.post("/v1/motion/axis/file", response_model=ms.AxisResponse, responses=ERRORS)
def motion_axis_file(
    request: Request,
    file: FileField,
    proximal: NamesField,
    distal: NamesField,
    method: Annotated[Literal["sara", "iha", "fha"], Form()],
    filter: FilterField = True,
    cutoff: Annotated[float, Form(gt=0)] = 7.0,
    order: Annotated[int, Form(ge=1, le=10)] = 4,
    trim: Annotated[int, Form(ge=0, le=10_000)] = 20,
    gaps: Annotated[Literal["longest", "mask"], Form()] = "longest",
    min_speed: Annotated[float, Form(gt=0)] = 0.1745,
    min_angle: Annotated[float, Form(gt=0, le=3.14)] = 0.0873,
    half_width: Annotated[float | None, Form(gt=0, le=1e7)] = None,
) -> ms.AxisResponse:
    """``/v1/motion/axis`` on an uploaded file (multipart/form-data): rate and units come from the file, the
    answer is in the file's units (mm for cm files). The upload counts against the body cap (413)."""
    markers, p, d = _upload(request, file, proximal, distal)
    options = Options(
        lowpass=LowPass(cutoff, order, trim) if filter else None, gaps=gaps, min_speed=min_speed, min_angle=min_angle
    )
    analysis = functional_axis(prepare(p, d, markers.rate, options), method, options)
    return axis_response(analysis, answer_units(markers), half_width, markers.first_frame)


@router.post("/v1/motion/centre/file", response_model=ms.CentreResponse, responses=ERRORS)
def motion_centre_file(
    request: Request,
    file: FileField,
    proximal: NamesField,
    distal: NamesField,
    method: Annotated[Literal["score", "sara"], Form()],
    filter: FilterField = True,
    cutoff: Annotated[float, Form(gt=0)] = 7.0,
    order: Annotated[int, Form(ge=1, le=10)] = 4,
    trim: Annotated[int, Form(ge=0, le=10_000)] = 20,
    gaps: Annotated[Literal["longest", "mask"], Form()] = "longest",
) -> ms.CentreResponse:
    """``/v1/motion/centre`` on an uploaded file (multipart/form-data); see ``/v1/motion/axis/file``."""
    markers, p, d = _upload(request, file, proximal, distal)
    options = Options(lowpass=LowPass(cutoff, order, trim) if filter else None, gaps=gaps)
    return centre_response(prepare(p, d, markers.rate, options), method, answer_units(markers), markers.first_frame)


@router.post("/v1/motion/mean-axis", response_model=ms.MeanAxisResponse, responses=ERRORS)
def motion_mean_axis(body: ms.MeanAxisRequest) -> ms.MeanAxisResponse:
    """Woltring's mean axis of a bundle of lines (c_opt, n_opt) and its dispersion (d_eff, chi_eff)."""
    scale = unit_scale(body.units)
    points = np.array([a.point for a in body.axes]) * scale
    directions = np.array([a.direction for a in body.axes])
    reference = None if body.reference is None else np.asarray(body.reference) * scale
    result = mean_axis(points, directions, reference)
    return ms.MeanAxisResponse(
        units=body.units,
        crossings=None
        if (lines := crossings(result.point, result.direction, body.half_width, scale)) is None
        else ms.Crossings(**lines),
        **dispersion(result, scale),
    )


@router.post("/v1/motion/segment-poses", response_model=ms.SegmentPosesResponse, responses=ERRORS)
def motion_segment_poses(request: Request, body: ms.SegmentPosesRequest) -> ms.SegmentPosesResponse:
    """Per-frame segment poses: a rigid cluster by Söderkvist-Wedin least squares (``markers``, optional
    ``template``), or frames from named landmarks by a preset rule (``preset``, ``landmarks``)."""
    scale = unit_scale(body.units)
    if (body.markers is None) == (body.preset is None):
        raise InvalidInputError("give either markers (a cluster) or preset and landmarks")
    if body.markers is not None:
        check_budget(len(body.markers), max(len(f) for f in body.markers), *_caps(request))
        positions = as_marker_array(body.markers, body.units)
        if not np.isfinite(positions).all():
            raise InvalidInputError("markers: null coordinates; segment poses need every marker in every frame")
        template = template_from(positions) if body.template is None else np.asarray(body.template) * scale
        poses = fit_poses(template, positions)
        return ms.SegmentPosesResponse(
            units=body.units,
            rotation=poses.rotation.tolist(),
            translation=(poses.translation / scale).tolist(),
            rms=(poses.rms / scale).tolist(),
            template=(template / scale).tolist(),
        )
    landmarks = {role: np.asarray(v, dtype=float) * scale for role, v in (body.landmarks or {}).items()}
    check_budget(max((len(v) for v in landmarks.values()), default=0), len(landmarks), *_caps(request))
    frames = segment_frames(str(body.preset), landmarks)
    return ms.SegmentPosesResponse(
        units=body.units, rotation=frames.rotation.tolist(), translation=(frames.origin / scale).tolist()
    )

"""From a trial to a joint: select frames, filter, fit cluster poses, then SARA / IHA / FHA (axis) or SCoRE /
SARA (centre), with the bundle's mean axis and dispersion. The one pipeline of the HTTP API and the CLI."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from swivel.errors import InvalidInputError, TooLargeError
from swivel.kinematics.rotations import FloatArray
from swivel.motion.cluster import ClusterPoses, TemplateMode, check_cluster, fit_poses, relative_poses, template_from
from swivel.motion.filtering import LowPass, lowpass
from swivel.motion.gaps import GapPolicy, select_frames, valid_frames
from swivel.motion.helical import HelicalAxes, angle_step_pairs, finite_axes, instantaneous_axes
from swivel.motion.mean_axis import MeanAxis, mean_axis
from swivel.motion.sara import JointFit, sara, score

AxisMethod = Literal["sara", "iha", "fha"]
CentreMethod = Literal["score", "sara"]
MIN_FRAMES = 10
DEFAULT_LOWPASS = LowPass()


@dataclass(frozen=True)
class Options:
    """How to prepare a trial. ``lowpass`` None: no filter. ``min_speed`` [rad/s] (IHA), ``min_angle`` [rad]
    and ``step`` [frames] (FHA pairs: fixed step, else the first later pose ``min_angle`` away)."""

    lowpass: LowPass | None = DEFAULT_LOWPASS
    gaps: GapPolicy = "longest"
    template: TemplateMode = "mean"
    min_speed: float = float(np.radians(10.0))
    min_angle: float = float(np.radians(5.0))
    step: int | None = None


@dataclass(frozen=True)
class Prepared:
    proximal: ClusterPoses
    distal: ClusterPoses
    frames: NDArray[np.intp]  # indices into the trial of the frames used
    rate: float
    effective_cutoff: float | None  # [Hz]


def check_budget(frames: int, markers: int, max_frames: int, max_markers: int) -> None:
    """A 413 ``too-large`` problem before any work when a trial exceeds the service's caps."""
    if frames > max_frames:
        raise TooLargeError("frames (SWIVEL_MAX_MOTION_FRAMES)", frames, max_frames)
    if markers > max_markers:
        raise TooLargeError("markers (SWIVEL_MAX_MOTION_MARKERS)", markers, max_markers)


def prepare(
    proximal: FloatArray,
    distal: FloatArray,
    rate: float,
    options: Options,
    templates: tuple[FloatArray | None, FloatArray | None] = (None, None),
) -> Prepared:
    """Cluster poses over the usable frames of two clusters (each (frames, markers, 3) [m]).

    ``templates``: each cluster's template (markers, 3) [m], e.g. from a static trial; None: from this trial
    (``options.template``).

    Raises:
        InvalidInputError: a cluster with fewer than 3 or collinear markers, too few gap-free frames, or a
            filter that does not fit the data.
    """
    for what, cluster in (("proximal", proximal), ("distal", distal)):
        if cluster.ndim != 3 or cluster.shape[2] != 3:
            raise InvalidInputError(f"{what} cluster: expected (frames, markers, 3), got {cluster.shape}")
        if cluster.shape[1] < 3:
            raise InvalidInputError(f"{what} cluster: a rigid cluster needs at least 3 markers, got {cluster.shape[1]}")
    if proximal.shape[0] != distal.shape[0]:
        raise InvalidInputError(f"the clusters have {proximal.shape[0]} and {distal.shape[0]} frames")
    minimum = MIN_FRAMES + (2 * options.lowpass.trim if options.lowpass else 0)
    selection = select_frames(valid_frames(proximal, distal), options.gaps, minimum)
    frames = selection.frames
    p, d = proximal[frames], distal[frames]
    cutoff = None
    if options.lowpass is not None:
        if not selection.contiguous:
            raise InvalidInputError("the filter needs contiguous frames: use gaps='longest' or filter=null")
        filtered_p, filtered_d = lowpass(p, rate, options.lowpass), lowpass(d, rate, options.lowpass)
        p, d, cutoff = filtered_p.data, filtered_d.data, filtered_p.effective_cutoff
        frames = frames[options.lowpass.trim : frames.size - options.lowpass.trim]
    poses = []
    for what, cluster, given in (("proximal", p, templates[0]), ("distal", d, templates[1])):
        check_cluster(cluster[0] - cluster[0].mean(axis=0), f"{what} cluster")
        if given is not None:
            check_cluster(np.asarray(given, dtype=float), f"{what} template")
        template = template_from(cluster, options.template) if given is None else np.asarray(given, dtype=float)
        poses.append(fit_poses(template, cluster))
    return Prepared(poses[0], poses[1], frames, rate, cutoff)


@dataclass(frozen=True)
class AxisAnalysis:
    """A functional axis in the proximal cluster frame (its origin the cluster centroid, its axes the lab's at
    the template pose), the per-frame lab lines, the bundle (in the proximal frame) and its dispersion."""

    method: str
    point: FloatArray
    direction: FloatArray
    point_lab: FloatArray
    direction_lab: FloatArray
    bundle_points: FloatArray
    bundle_directions: FloatArray
    dispersion: MeanAxis
    fit: JointFit | None
    helical: HelicalAxes | None
    prepared: Prepared


def _to_proximal(prepared: Prepared, points: FloatArray, directions: FloatArray) -> tuple[FloatArray, FloatArray]:
    rotation, origin = prepared.proximal.rotation, prepared.proximal.translation
    local_points = np.einsum("fji,fj->fi", rotation, points - origin)
    return local_points, np.einsum("fji,fj->fi", rotation, directions)


def _to_lab(prepared: Prepared, point: FloatArray, direction: FloatArray) -> tuple[FloatArray, FloatArray]:
    rotation, origin = prepared.proximal.rotation, prepared.proximal.translation
    return np.einsum("fij,j->fi", rotation, point) + origin, np.einsum("fij,j->fi", rotation, direction)


def _assemble(
    method: str,
    prepared: Prepared,
    point: FloatArray,
    direction: FloatArray,
    points: FloatArray,
    directions: FloatArray,
    dispersion: MeanAxis,
    fit: JointFit | None = None,
    helical: HelicalAxes | None = None,
) -> AxisAnalysis:
    point_lab, direction_lab = _to_lab(prepared, point, direction)
    return AxisAnalysis(
        method, point, direction, point_lab, direction_lab, points, directions, dispersion, fit, helical, prepared
    )


def functional_axis(prepared: Prepared, method: AxisMethod, options: Options) -> AxisAnalysis:
    """The axis by SARA (bilateral, no velocities), IHA (per frame) or FHA (between frame pairs)."""
    if method == "sara":
        fit = sara(prepared.proximal, prepared.distal, "axis")
        assert fit.direction_proximal is not None and fit.direction_lab is not None
        points, directions = _to_proximal(prepared, fit.point_lab, fit.direction_lab)
        dispersion = mean_axis(points, directions, reference=fit.point_proximal)
        return _assemble(
            method, prepared, fit.point_proximal, fit.direction_proximal, points, directions, dispersion, fit
        )
    rotation, translation = relative_poses(prepared.proximal, prepared.distal)
    if method == "iha":
        helical = instantaneous_axes(rotation, translation, prepared.rate, options.min_speed)
    elif method == "fha":
        pairs = angle_step_pairs(rotation, options.min_angle, options.step)
        helical = finite_axes(rotation, translation, pairs, options.min_angle)
    else:
        raise InvalidInputError(f"unknown axis method {method!r}: expected sara, iha or fha")
    if helical.valid.sum() < 2:
        what = "|omega| >= min_speed" if method == "iha" else "a rotation of min_angle"
        raise InvalidInputError(f"not enough motion for {method}: {int(helical.valid.sum())} axis(es) with {what}")
    points, directions = helical.point[helical.valid], helical.direction[helical.valid]
    dispersion = mean_axis(points, directions)
    return _assemble(
        method, prepared, dispersion.point, dispersion.direction, points, directions, dispersion, helical=helical
    )


def functional_centre(prepared: Prepared, method: CentreMethod) -> JointFit:
    """The joint centre by SCoRE, or by SARA with the rank decided from the singular values (a hinge-like
    trial then gives the axis point nearest both frame origins, with ``kind`` "axis")."""
    if method == "score":
        return score(prepared.proximal, prepared.distal)
    if method == "sara":
        return sara(prepared.proximal, prepared.distal, "auto")
    raise InvalidInputError(f"unknown centre method {method!r}: expected score or sara")

"""The whole pipeline from a real file: synthetic truth written as TRC and C3D, read back, axis and centre
recovered; gaps, filters, the work caps."""

import numpy as np
import pytest

from swivel.errors import InvalidInputError, TooLargeError
from swivel.motion import (
    MarkerData,
    Options,
    functional_axis,
    functional_centre,
    prepare,
    read_markers,
    synthetic_trial,
    write_markers,
)
from swivel.motion.analysis import check_budget
from tests.motion_helpers import axis_errors

RAW = Options(lowpass=None)


def _from_file(trial, path, units="mm"):
    write_markers(path, trial.markers, units=units)
    markers = read_markers(path)
    return prepare(markers.select(trial.proximal), markers.select(trial.distal), markers.rate, RAW)


@pytest.mark.parametrize("suspended", [False, True])
def test_axis_and_centre_through_trc_are_exact(tmp_path, suspended):
    hinge = synthetic_trial("hinge", suspended=suspended, seed=1)
    angle, distance = axis_errors(functional_axis(_from_file(hinge, tmp_path / "h.trc"), "sara", RAW), hinge.truth)
    assert angle < 1e-8 and distance < 1e-9  # 1e-6 mm
    ball = synthetic_trial("ball", suspended=suspended, seed=1)
    fit = functional_centre(_from_file(ball, tmp_path / "b.trc", units="m"), "score")
    assert np.linalg.norm(fit.point_lab - ball.truth.point_lab, axis=1).max() < 1e-9


@pytest.mark.parametrize("suspended", [False, True])
def test_through_c3d_the_only_error_is_the_formats_float32(tmp_path, suspended):
    trial = synthetic_trial("hinge", suspended=suspended, seed=2)
    from_file = functional_axis(_from_file(trial, tmp_path / "h.c3d"), "sara", RAW)
    rounded = MarkerData(
        trial.markers.names, (trial.markers.positions * 1e3).astype(np.float32).astype(float) * 1e-3, 100.0
    )
    in_memory = functional_axis(
        prepare(rounded.select(trial.proximal), rounded.select(trial.distal), 100.0, RAW), "sara", RAW
    )
    np.testing.assert_allclose(from_file.point_lab, in_memory.point_lab, atol=1e-13)
    np.testing.assert_allclose(from_file.direction_lab, in_memory.direction_lab, atol=1e-13)
    angle, distance = axis_errors(from_file, trial.truth)
    assert angle < 1e-5 and distance < 1e-6  # float32 at ~1 m: 6e-5 mm per coordinate


def test_gaps_take_the_longest_window_and_the_mask_policy_skips_frames():
    trial = synthetic_trial("hinge", frames=600, seed=3)
    positions = trial.markers.positions.copy()
    positions[100, 0] = np.nan
    positions[450:455, 6] = np.nan
    markers = MarkerData(trial.markers.names, positions, 100.0)
    prox, dist = markers.select(trial.proximal), markers.select(trial.distal)
    longest = prepare(prox, dist, 100.0, RAW)
    assert longest.frames[0] == 101 and longest.frames[-1] == 449
    masked = prepare(prox, dist, 100.0, Options(lowpass=None, gaps="mask"))
    assert masked.frames.size == 600 - 6
    angle, distance = axis_errors(functional_axis(masked, "sara", RAW), trial.truth)
    assert angle < 1e-8 and distance < 1e-9
    with pytest.raises(InvalidInputError, match="contiguous frames"):
        prepare(prox, dist, 100.0, Options(gaps="mask"))


def test_filtered_pipeline_reports_the_frames_and_cutoff():
    trial = synthetic_trial("hinge", noise=5e-4, seed=4)
    prepared = prepare(trial.markers.select(trial.proximal), trial.markers.select(trial.distal), 100.0, Options())
    assert prepared.frames.tolist() == list(range(20, 480))
    assert 5.5 < prepared.effective_cutoff < 7.0
    for method in ("sara", "iha", "fha"):
        angle, distance = axis_errors(functional_axis(prepared, method, Options()), trial.truth)
        assert angle < np.radians(3.0) and distance < 3e-3, method


def test_bad_clusters_are_named():
    trial = synthetic_trial("hinge", frames=100)
    prox, dist = trial.markers.select(trial.proximal), trial.markers.select(trial.distal)
    with pytest.raises(InvalidInputError, match="proximal cluster: a rigid cluster needs at least 3 markers"):
        prepare(prox[:, :2], dist, 100.0, RAW)
    collinear = np.stack([prox[:, 0], prox[:, 1], 2 * prox[:, 1] - prox[:, 0]], axis=1)
    with pytest.raises(InvalidInputError, match="distal cluster: the markers are collinear"):
        prepare(prox, collinear, 100.0, RAW)
    with pytest.raises(InvalidInputError, match="not enough motion for iha"):
        still = synthetic_trial("hinge", frames=100, range_of_motion=0.0)
        p = prepare(still.markers.select(still.proximal), still.markers.select(still.distal), 100.0, RAW)
        functional_axis(p, "iha", RAW)


def test_work_caps_name_the_setting():
    with pytest.raises(TooLargeError, match="SWIVEL_MAX_MOTION_FRAMES"):
        check_budget(200_001, 8, 200_000, 100)
    with pytest.raises(TooLargeError, match="SWIVEL_MAX_MOTION_MARKERS"):
        check_budget(10, 101, 200_000, 100)


def test_templates_from_a_static_trial():
    from swivel.motion.synthetic import DISTAL_TEMPLATE, PROXIMAL_TEMPLATE

    trial = synthetic_trial("hinge", suspended=True, seed=5)
    prox, dist = trial.markers.select(trial.proximal), trial.markers.select(trial.distal)
    static = prepare(prox, dist, 100.0, RAW, (PROXIMAL_TEMPLATE, DISTAL_TEMPLATE))
    np.testing.assert_allclose(static.proximal.rotation, trial.proximal_rotation, atol=1e-12)  # the segment frame
    angle, distance = axis_errors(functional_axis(static, "sara", RAW), trial.truth)
    assert angle < 1e-8 and distance < 1e-9
    with pytest.raises(InvalidInputError, match="cluster positions must have shape"):
        prepare(prox, dist, 100.0, RAW, (PROXIMAL_TEMPLATE[:3], None))
    with pytest.raises(InvalidInputError, match="proximal template: the markers are collinear"):
        prepare(prox, dist, 100.0, RAW, (np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0.0]]), None))

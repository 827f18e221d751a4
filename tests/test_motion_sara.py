"""SARA and SCoRE on synthetic truth: exact without noise (fixed and suspended proximal segment), errors
that grow with noise and shrink with range of motion, invariances, the rank decision, too little motion."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from swivel.errors import InvalidInputError
from swivel.motion import Options, functional_axis, functional_centre, prepare, sara, score, synthetic_trial
from swivel.motion.cluster import ClusterPoses
from tests.motion_helpers import axis_errors

RAW = Options(lowpass=None)


def _prepared(trial, options=RAW):
    return prepare(trial.markers.select(trial.proximal), trial.markers.select(trial.distal), 100.0, options)


@pytest.mark.parametrize("suspended", [False, True])
def test_noise_free_hinge_is_exact(suspended):
    trial = synthetic_trial("hinge", suspended=suspended)
    analysis = functional_axis(_prepared(trial), "sara", RAW)
    angle, distance = axis_errors(analysis, trial.truth)
    assert angle < 1e-8 and distance < 1e-9  # 1e-9 m = 1e-6 mm
    s = analysis.fit.singular_values
    assert s[5] / s[4] < 1e-10 and analysis.fit.rms_residual < 1e-12
    assert analysis.dispersion.d_eff < 1e-12 and analysis.dispersion.chi_eff < 1e-8


@pytest.mark.parametrize("suspended", [False, True])
def test_noise_free_ball_centre_is_exact(suspended):
    trial = synthetic_trial("ball", suspended=suspended)
    prepared = _prepared(trial)
    for fit in (functional_centre(prepared, "score"), functional_centre(prepared, "sara")):
        assert fit.kind == "centre"
        assert np.linalg.norm(fit.point_lab - trial.truth.point_lab, axis=1).max() < 1e-9


def test_auto_mode_chooses_the_axis_for_a_hinge_and_score_refuses_it():
    prepared = _prepared(synthetic_trial("hinge", noise=2e-4))
    assert sara(prepared.proximal, prepared.distal, "auto").kind == "axis"
    with pytest.raises(InvalidInputError, match="about one axis only"):
        score(prepared.proximal, prepared.distal)


def _mean_errors(noise, rom=0.8726646259971648, seeds=4):  # 50 deg
    angles, distances = [], []
    for seed in range(seeds):
        trial = synthetic_trial("hinge", noise=noise, range_of_motion=rom, suspended=True, seed=seed)
        angle, distance = axis_errors(functional_axis(_prepared(trial, Options()), "sara", Options()), trial.truth)
        angles.append(angle)
        distances.append(distance)
    return np.mean(angles), np.mean(distances)


def test_errors_grow_with_noise_and_shrink_with_range_of_motion():
    by_noise = [_mean_errors(sigma) for sigma in (1e-4, 5e-4, 1e-3)]
    assert by_noise[0][0] < by_noise[1][0] < by_noise[2][0]
    assert by_noise[0][1] < by_noise[1][1] < by_noise[2][1]
    by_rom = [_mean_errors(5e-4, np.radians(rom), seeds=3) for rom in (10, 20, 50)]
    assert by_rom[0][0] > by_rom[1][0] > by_rom[2][0]
    ratios = []
    for rom in (5, 10, 20, 50):
        trial = synthetic_trial("hinge", noise=5e-4, range_of_motion=np.radians(rom))
        s = functional_axis(_prepared(trial), "sara", RAW).fit.singular_values
        ratios.append(s[4] / s[5])
    assert ratios == sorted(ratios)  # sigma5/sigma6 falls as the range of motion shrinks


def _moved(poses: ClusterPoses, rotation, translation):
    return ClusterPoses(rotation @ poses.rotation, poses.translation @ rotation.T + translation, poses.rms)


def test_the_line_is_invariant_to_lab_frame_and_segment_order():
    prepared = _prepared(synthetic_trial("hinge", noise=5e-4, suspended=True))
    base = sara(prepared.proximal, prepared.distal)
    change = Rotation.from_rotvec([0.4, -1.2, 2.0]).as_matrix()
    shift = np.array([3.0, -1.0, 0.5])
    moved = sara(_moved(prepared.proximal, change, shift), _moved(prepared.distal, change, shift))
    np.testing.assert_allclose(moved.point_proximal, base.point_proximal, atol=1e-9)
    assert abs(moved.direction_proximal @ base.direction_proximal) == pytest.approx(1, abs=1e-12)
    swapped = sara(prepared.distal, prepared.proximal)
    np.testing.assert_allclose(swapped.point_lab, base.point_lab, atol=1e-9)
    np.testing.assert_allclose(np.abs(np.einsum("fi,fi->f", swapped.direction_lab, base.direction_lab)), 1, atol=1e-9)


def test_a_trial_without_motion_is_refused():
    trial = synthetic_trial("hinge", range_of_motion=0.0)
    with pytest.raises(InvalidInputError, match="not enough relative rotation"):
        functional_axis(_prepared(trial), "sara", RAW)


def test_sara_dispersion_is_far_below_the_helical_axes_at_the_seed_noise():
    """Bellaera (2021), Tables 4.1/4.2 (briefcase hinge, 100 Hz, 7 Hz filter): SARA d_eff 0.045-0.100 mm and
    chi 0.007-0.010 deg, IHA d_eff 1.4-4.4 mm. Synthetic hinge, marker noise 0.1 mm, same pipeline."""
    for suspended in (False, True):
        trial = synthetic_trial("hinge", frames=1000, noise=1e-4, suspended=suspended, seed=11)
        prepared = _prepared(trial, Options())
        s = functional_axis(prepared, "sara", Options()).dispersion
        iha = functional_axis(prepared, "iha", Options()).dispersion
        assert s.d_eff * 1e3 < 0.1 and np.degrees(s.chi_eff) < 0.05
        assert iha.d_eff * 1e3 > 1.0 and iha.d_eff > 20 * s.d_eff and iha.chi_eff > 10 * s.chi_eff

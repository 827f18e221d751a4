"""Fixed-versus-evolving axis test: a hinge passes, the subtalar H2 motion and a screw do not."""

import numpy as np
import pytest

from swivel.motion import Options, fixed_axis_test, prepare, synthetic_trial


def _test(kind, noise):
    trial = synthetic_trial(kind, noise=noise, suspended=True, range_of_motion=np.radians(60.0), pitch=0.005)
    prepared = prepare(trial.markers.select(trial.proximal), trial.markers.select(trial.distal), 100.0, Options())
    return fixed_axis_test(prepared)


@pytest.mark.parametrize("noise", [2e-4, 1e-3])
def test_a_hinge_is_fixed_and_an_evolving_axis_is_not(noise):
    hinge, h2 = _test("hinge", noise), _test("subtalar-h2", noise)
    assert not hinge.evolving and hinge.ratio < hinge.threshold
    assert h2.evolving and h2.joint_rms > 3 * hinge.joint_rms
    assert h2.fha is not None and hinge.fha is not None
    assert h2.fha.chi_eff > hinge.fha.chi_eff  # the finite axes of H2 spread in direction too


def test_a_screw_is_not_a_fixed_hinge():
    assert _test("screw", 2e-4).evolving

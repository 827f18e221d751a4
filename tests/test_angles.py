"""The one angle convention (swivel.kinematics.angles): wrapping to (-pi, pi], half-ranges, shifting into limits;
the compiled and the vectorised forms agree, and the solvers' copies are gone (they re-export these)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from swivel.kinematics import angles
from swivel.kinematics.angles import (
    HALF_RANGE_FLOOR,
    TWO_PI,
    angle_difference,
    half_range,
    half_ranges,
    limit_centres,
    representative,
    shift_all_into_limits,
    shift_into_limits,
    wrap_angle,
    wrap_to_pi,
)

finite_angles = st.floats(-200.0, 200.0, allow_nan=False)


def test_wrap_range_is_half_open_at_minus_pi():
    assert wrap_to_pi(np.pi) == np.pi
    assert wrap_to_pi(-np.pi) == np.pi
    assert wrap_angle(-math.pi) == math.pi
    assert wrap_angle(math.pi) == math.pi
    assert wrap_to_pi(3 * np.pi) == pytest.approx(np.pi)
    assert wrap_to_pi(0.0) == 0.0
    np.testing.assert_allclose(wrap_to_pi([7.0, -7.0]), [7.0 - TWO_PI, -7.0 + TWO_PI], atol=1e-15)


@settings(max_examples=200, deadline=None)
@given(angle=finite_angles)
def test_compiled_and_vectorised_wrapping_agree(angle):
    scalar, vector = wrap_angle(angle), float(wrap_to_pi(angle))
    assert -math.pi < scalar <= math.pi
    assert -math.pi < vector <= math.pi
    assert abs(angle_difference(scalar, vector)) < 1e-12
    # same angle: a whole number of turns away
    turns = (angle - scalar) / TWO_PI
    assert abs(turns - round(turns)) < 1e-12


def test_non_finite_angles_stay():
    assert math.isnan(wrap_angle(math.nan))
    assert wrap_angle(math.inf) == math.inf


def test_angle_difference_is_the_shortest_signed_rotation():
    assert angle_difference(3.0, -3.0) == pytest.approx(6.0 - TWO_PI)
    assert angle_difference(-3.0, 3.0) == pytest.approx(TWO_PI - 6.0)
    assert angle_difference(0.1, 0.3) == pytest.approx(-0.2)


def test_half_range_floor_and_unlimited():
    lower = np.array([-1.0, 0.5, -np.inf, 0.0])
    upper = np.array([1.0, 0.5, 1.0, np.inf])
    np.testing.assert_array_equal(half_ranges(lower, upper), [1.0, HALF_RANGE_FLOOR, np.pi, np.pi])
    np.testing.assert_array_equal(half_ranges(lower, upper, np.inf)[2:], [np.inf, np.inf])
    for lo, hi in zip(lower, upper, strict=True):
        assert half_range(lo, hi, np.pi) == half_ranges(np.array([lo]), np.array([hi]))[0]
    np.testing.assert_array_equal(limit_centres(lower, upper), [0.0, 0.5, 0.0, 0.0])


def test_coupled_limit_half_uses_the_same_floor():
    from swivel.kinematics.model import CoupledLimit

    assert CoupledLimit("x", (1.0,) * 7, 0.2, 0.2).half == HALF_RANGE_FLOOR
    assert CoupledLimit("x", (1.0,) * 7, -0.5, 1.5).half == 1.0


@settings(max_examples=200, deadline=None)
@given(angle=finite_angles, lower=st.floats(-7.0, 7.0), width=st.floats(0.0, 8.0))
def test_shift_into_limits(angle, lower, width):
    upper = lower + width
    shifted = shift_into_limits(angle, lower, upper, 0.0)
    turns = (shifted - angle) / TWO_PI
    assert abs(turns - round(turns)) < 1e-9  # a whole number of turns
    if lower <= angle <= upper:
        assert shifted == angle
    elif lower <= shifted <= upper:
        # the smallest shift: one turn less would leave the limits
        back = shifted - TWO_PI * np.sign(shifted - angle)
        assert not lower + 1e-9 <= back <= upper - 1e-9  # (round-off at the edges aside)
    else:
        assert shifted == angle
        assert width < TWO_PI  # a range of a turn or more always holds a shift
    vector = shift_all_into_limits(np.array([[angle]]), np.array([lower]), np.array([upper]))
    assert vector[0, 0] == shifted


def test_shift_clamps_within_tolerance():
    assert shift_into_limits(1.0 + 1e-12, 0.0, 1.0, 1e-10) == 1.0
    assert shift_into_limits(1.0 + 1e-12, 0.0, 1.0, 0.0) == 1.0 + 1e-12  # no turn fits a range this narrow
    assert shift_into_limits(-0.1 - TWO_PI, -0.2, 0.2, 0.0) == pytest.approx(-0.1)


def test_representative_wraps_then_shifts():
    # inside a range narrower than a turn: untouched, even beyond pi
    assert representative(3.5, 3.0, 4.0, 0.0) == 3.5
    # wide limits: the wrapped value if it is inside
    assert representative(7.0, -10.0, 10.0, 0.0) == pytest.approx(7.0 - TWO_PI)
    # outside: the shift of the wrapped value into the limits
    assert representative(-2.0, 4.0, 5.0, 0.0) == pytest.approx(-2.0 + TWO_PI)
    # no shift fits: the wrapped value
    assert representative(8.0, 3.0, 3.1, 0.0) == pytest.approx(8.0 - TWO_PI)


def test_solvers_reexport_the_one_definition():
    from swivel.solvers import angles as solver_angles
    from swivel.solvers import closed_form_kernel

    assert solver_angles.wrap_to_pi is angles.wrap_to_pi
    assert solver_angles.LIMIT_TOLERANCE is angles.LIMIT_TOLERANCE
    assert closed_form_kernel.wrap_to_pi is angles.wrap_angle
    assert closed_form_kernel.representative is angles.representative

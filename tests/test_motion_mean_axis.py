"""Woltring's mean axis: the identities (identical, tilted, offset, sign flips) and the plane crossings."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from swivel.errors import InvalidInputError
from swivel.motion import mean_axis, plane_crossings


def test_identical_axes_give_zero_dispersion_and_the_line():
    point, direction = np.array([0.01, 0.02, -0.03]), np.array([0.0, 1.0, 0.0])
    result = mean_axis(np.tile(point, (5, 1)), np.tile(direction, (5, 1)))
    assert result.parallel and result.d_eff == pytest.approx(0, abs=1e-15) and result.chi_eff == 0
    assert abs(result.direction @ direction) == pytest.approx(1)
    np.testing.assert_allclose(result.point, [0.01, 0.0, -0.03], atol=1e-15)  # nearest the origin


@settings(max_examples=30, deadline=None)
@given(theta=st.floats(np.radians(0.01), np.radians(44.0)), common=st.lists(st.floats(-1, 1), min_size=3, max_size=3))
def test_tilted_pair_gives_chi_theta(theta, common):
    directions = np.array([[np.sin(theta), np.cos(theta), 0.0], [-np.sin(theta), np.cos(theta), 0.0]])
    result = mean_axis(np.tile(common, (2, 1)), directions)
    assert result.chi_eff == pytest.approx(theta, rel=1e-9, abs=1e-12)
    assert result.d_eff == pytest.approx(0, abs=1e-9)
    np.testing.assert_allclose(result.point, common, atol=1e-9)
    np.testing.assert_allclose(result.direction, [0, 1, 0], atol=1e-9)


@settings(max_examples=30, deadline=None)
@given(delta=st.floats(1e-4, 0.1), flips=st.lists(st.booleans(), min_size=4, max_size=4))
def test_parallel_offset_gives_d_eff_delta_and_signs_do_not_matter(delta, flips):
    points = np.array([[delta, 0, 0], [-delta, 0, 0], [0, 0, delta], [0, 0, -delta]])
    directions = np.tile([0.0, 1.0, 0.0], (4, 1)) * np.where(flips, -1.0, 1.0)[:, None]
    result = mean_axis(points, directions)
    assert result.parallel and result.d_eff == pytest.approx(delta, rel=1e-9)
    assert result.chi_eff == pytest.approx(0, abs=1e-7)
    np.testing.assert_allclose(result.point, 0, atol=1e-12)


def test_sign_flips_of_a_random_bundle_change_nothing():
    rng = np.random.default_rng(4)
    points, directions = rng.normal(size=(20, 3)), rng.normal([0, 1, 0], 0.2, (20, 3))
    flipped = directions * rng.choice([-1.0, 1.0], (20, 1))
    a, b = mean_axis(points, directions), mean_axis(points, flipped)
    assert a.d_eff == pytest.approx(b.d_eff, rel=1e-12) and a.chi_eff == pytest.approx(b.chi_eff, rel=1e-12)
    np.testing.assert_allclose(a.point, b.point, atol=1e-12)
    np.testing.assert_allclose(a.direction, b.direction * np.sign(a.direction @ b.direction), atol=1e-12)
    assert a.direction @ np.array([0, 1, 0]) > 0  # aligned with the bundle's mean direction


def test_nan_rows_are_dropped_and_empty_bundles_refused():
    points = np.array([[0, 0, 0], [np.nan, 0, 0]], dtype=float)
    assert mean_axis(points, np.array([[0, 1, 0], [0, 1, 0]], dtype=float)).count == 1
    with pytest.raises(InvalidInputError, match="no defined axis"):
        mean_axis(np.full((2, 3), np.nan), np.full((2, 3), np.nan))


def test_plane_crossings():
    crossings = plane_crossings(np.array([0.005, 0.01, -0.02]), np.array([0, -1.0, 0]), 0.04)
    np.testing.assert_allclose(crossings.positive, [0.005, 0.04, -0.02])
    np.testing.assert_allclose(crossings.negative, [0.005, -0.04, -0.02])
    assert crossings.transverse == 0 and crossings.frontal == 0
    tilted = plane_crossings(np.zeros(3), np.array([-np.sin(0.3), np.cos(0.3), 0]), 0.04)
    assert tilted.transverse == pytest.approx(-0.3)
    with pytest.raises(InvalidInputError, match="parallel to the planes"):
        plane_crossings(np.zeros(3), np.array([1.0, 0, 0]), 0.04)


def test_one_line_far_from_the_origin_has_zero_dispersion_not_nan():
    # Found by the contract fuzz (a 500): with c_opt on the line, round-off made the mean squared distance
    # slightly negative and its square root NaN.
    point = np.array([346768.4767907802, -7981534.905345841, 929396.4144480973])
    direction = np.array([-999999.9999999999, -205537.72140918113, 44350.745379331056])
    result = mean_axis(point[None], direction[None], np.array([8085161.713203669, 7917923.974290516, 1.8e-137]))
    assert result.d_eff == pytest.approx(0.0, abs=1e-6 * np.linalg.norm(point))
    assert np.isfinite(result.point).all() and result.chi_eff == pytest.approx(0.0, abs=1e-7)

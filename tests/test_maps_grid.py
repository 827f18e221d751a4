"""swivel.maps.grid and swivel.maps.orientations: the grid syntax, the default grid, the orientation set."""

from __future__ import annotations

import numpy as np
import pytest

from swivel import forward_kinematics, load_model
from swivel.errors import InvalidInputError, TooLargeError
from swivel.maps import MAX_CELLS, default_grid, hand_reach, parse_grid, super_fibonacci
from swivel.maps.compute import chunk_slices, orientation_set


def test_parse_grid_axes_and_round_trip():
    grid = parse_grid("-0.5:0.5:3, 0:1:5,0.2:0.2:1")
    assert grid.shape == (3, 5, 1) and grid.cells == 15
    np.testing.assert_array_equal(grid.x, [-0.5, 0.0, 0.5])
    np.testing.assert_array_equal(grid.z, [0.2])
    assert parse_grid(grid.spec()).spec() == grid.spec()
    positions = grid.positions()
    assert positions.shape == (15, 3)
    np.testing.assert_array_equal(positions[1], [-0.5, 0.25, 0.2])  # C order of (x, y, z): z fastest, then y


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("0:1:2,0:1:2", "must be xmin:xmax:n"),
        ("0:1,0:1:2,0:1:2", "must be min:max:n"),
        ("a:1:2,0:1:2,0:1:2", "with numbers"),
        ("0:1:0,0:1:2,0:1:2", "n (points) must be a whole number >= 1"),
        ("0:1:2.5,0:1:2,0:1:2", "whole number"),
        ("0:nan:2,0:1:2,0:1:2", "finite"),
        ("1:0:2,0:1:2,0:1:2", "min < max"),
        ("0:1:1,0:1:2,0:1:2", "min = max for n = 1"),
        ("0:1:101,0:1:100,0:1:100", "exceeds the cap of 1000000"),
    ],
)
def test_parse_grid_rejects(text, message):
    with pytest.raises(InvalidInputError, match=message.replace("(", r"\(").replace(")", r"\)")):
        parse_grid(text)


def test_too_many_cells_is_too_large():
    with pytest.raises(TooLargeError) as caught:
        parse_grid("0:1:1000,0:1:1000,0:1:2")
    assert caught.value.cap == MAX_CELLS and caught.value.count == 2_000_000


@pytest.mark.parametrize("model_id", ["human-arm-left", "kuka-iiwa14"])
def test_default_grid_is_centred_on_the_shoulder_and_covers_the_reach(model_id):
    model = load_model(model_id)
    grid = default_grid(model)
    assert all(n % 2 == 1 for n in grid.shape)
    centre = np.array([axis[axis.size // 2] for axis in (grid.x, grid.y, grid.z)])
    np.testing.assert_allclose(centre, model.srs.shoulder, atol=1e-12)  # the planes through it are grid planes
    reach = hand_reach(model)
    np.testing.assert_allclose([grid.x[-1] - grid.x[0], grid.z[-1] - grid.z[0]], 2 * reach)
    # hand_reach bounds every configuration's hand distance from the shoulder, and is nearly attained
    rng = np.random.default_rng(7)
    fk = forward_kinematics(model, rng.uniform(-np.pi, np.pi, (4000, 7)))
    distance = np.linalg.norm(fk.hand - model.srs.shoulder, axis=1)
    assert distance.max() <= reach + 1e-12
    assert distance.max() > 0.97 * reach


def test_chunks_cover_every_cell_once():
    for cells, orientations, workers in [(1, 32, 2), (1000, 32, 2), (1331, 7, 1), (5, 4096, 3)]:
        slices = chunk_slices(cells, orientations, workers)
        covered = np.concatenate([np.arange(cells)[s] for s in slices])
        np.testing.assert_array_equal(covered, np.arange(cells))
        assert len(slices) >= min(cells, 4 * workers)


def _rotation_angle(q, r):  # angle [rad] between the rotations of unit quaternions, all pairs
    return 2 * np.arccos(np.clip(np.abs(q @ r.T), 0.0, 1.0))


def test_super_fibonacci_is_deterministic_unit_and_spread_evenly():
    q = super_fibonacci(256)
    assert q.shape == (256, 4)
    np.testing.assert_allclose(np.linalg.norm(q, axis=1), 1.0, atol=1e-12)
    assert np.all(q[:, 0] >= 0)
    np.testing.assert_array_equal(q, super_fibonacci(256))
    # uniform on SO(3) has E[q q^T] = I / 4
    np.testing.assert_allclose(q.T @ q / 256, np.eye(4) / 4, atol=0.01)
    # covering: the largest gap seen from 3,000 random rotations is smaller than a random set's of the same size
    rng = np.random.default_rng(3)
    probes = rng.normal(size=(3000, 4))
    probes /= np.linalg.norm(probes, axis=1, keepdims=True)
    random_set = rng.normal(size=(256, 4))
    random_set /= np.linalg.norm(random_set, axis=1, keepdims=True)
    gap = _rotation_angle(probes, q).min(axis=1).max()
    random_gap = _rotation_angle(probes, random_set).min(axis=1).max()
    assert gap < 0.8 * random_gap
    # and no two of its rotations nearly coincide
    pairwise = _rotation_angle(q, q) + np.eye(256) * 10
    assert pairwise.min() > 0.1


def test_orientation_set_checks_its_input():
    with pytest.raises(InvalidInputError, match="at least 1"):
        orientation_set(0)
    with pytest.raises(TooLargeError, match="orientations: 5000 exceeds the cap of 4096"):
        orientation_set(5000)
    with pytest.raises(InvalidInputError, match="unit quaternions"):
        orientation_set(np.array([[2.0, 0, 0, 0]]))
    with pytest.raises(InvalidInputError, match=r"shape \(3,\)"):
        orientation_set(np.array([1.0, 0, 0]))
    np.testing.assert_array_equal(orientation_set(np.array([[1.0, 0, 0, 0]])), [[1.0, 0, 0, 0]])

"""The seed library: an even cover of the joint space, and the nearest poses by the documented distance."""

from __future__ import annotations

import numpy as np

from swivel import forward_kinematics, load_model
from swivel.solvers.numeric.chain import chain_forward, chain_from_model
from swivel.solvers.numeric.seeds import LIBRARY_ROTATION_SCALE, halton, nearest_seeds, seed_library


def test_halton_covers_the_unit_cube_evenly():
    points = halton(4096, 7)
    assert points.shape == (4096, 7) and points.min() >= 0 and points.max() < 1
    np.testing.assert_array_equal(points, halton(4096, 7))  # deterministic
    counts = np.histogram(points[:, 6], bins=8, range=(0, 1))[0]
    assert counts.min() >= 4096 / 8 - 8  # low discrepancy: every eighth holds its share


def test_nearest_seeds_match_a_brute_force_search():
    model = load_model("kuka-iiwa14")
    chain = chain_from_model(model)
    library = seed_library(chain)
    assert np.all(library.q >= model.lower) and np.all(library.q <= model.upper)
    target = forward_kinematics(model, np.array([0.3, 0.6, -0.4, -1.2, 0.5, 0.9, 0.2])).pose[0]
    poses = np.stack([chain_forward(chain, q) for q in library.q])
    rotation = 3.0 - np.einsum("nij,ij->n", poses[:, :3, :3], target[:3, :3])
    full = np.sum((poses[:, :3, 3] - target[:3, 3]) ** 2, axis=1) + LIBRARY_ROTATION_SCALE**2 * rotation
    position = np.sum((poses[:, :3, 3] - target[:3, 3]) ** 2, axis=1)
    for position_only, distance in ((False, full), (True, position)):
        nearest = nearest_seeds(chain, target, 3, position_only)
        expected = library.q[np.argsort(distance)[:3]]
        np.testing.assert_allclose(np.array(nearest), expected)

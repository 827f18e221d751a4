"""swivel.maps.cells: a map's values against direct computations, cell by cell and pose by pose."""

from __future__ import annotations

import numpy as np
import pytest

from swivel import load_model, resolve, solve_at_phi
from swivel.maps import hand_reach, map_cells, super_fibonacci
from swivel.maps.cells import hand_poses
from swivel.solvers.coupled import total_margin

PHI_SAMPLES = 2000


def _cells(model):  # a few cells from the shoulder out to beyond the hand's reach, some partly reachable
    reach, shoulder = hand_reach(model), model.srs.shoulder
    directions = np.array([[1.0, 0.0, 0.0], [0.6, 0.6, -0.5], [0.2, -0.7, 0.3], [0.0, 0.5, 0.8]])
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    scales = np.array([0.45, 0.7, 0.85, 1.02])
    return shoulder + reach * scales[:, None] * directions


def _sampled_margin(model, q):  # the max_margin margin of configurations q (..., 7): the one margin, elbow left out
    return total_margin(model, q, skip_elbow=True)


@pytest.mark.parametrize("model_id", ["human-arm-left", "kuka-iiwa14"])
def test_values_against_per_pose_resolve_and_a_dense_phi_scan(model_id):
    model = load_model(model_id)
    positions, quaternions = _cells(model), super_fibonacci(12)
    values = map_cells(model, positions, quaternions)
    poses = hand_poses(positions, quaternions).reshape(len(positions), len(quaternions), 4, 4)
    phis = np.linspace(-np.pi, np.pi, PHI_SAMPLES, endpoint=False)
    partly = 0
    for cell in range(len(positions)):
        # reachable fraction: one resolve call per pose
        statuses = [resolve(model, poses[cell, k][None]).status_of(0) for k in range(len(quaternions))]
        fraction = np.mean([s == "ok" for s in statuses])
        assert values["reachable_fraction"][cell] == fraction
        assert values["shell_fraction"][cell] == np.mean([s != "unreachable" for s in statuses])
        partly += 0 < fraction < 1
        # phi measure and margin: the closed form at PHI_SAMPLES swivel angles, branch by branch
        scan = solve_at_phi(model, np.repeat(poses[cell], PHI_SAMPLES, 0), np.tile(phis, len(quaternions)))
        solved = scan.within_limits & (scan.position_error <= 1e-9) & (scan.orientation_error <= 1e-9)
        inside = solved.reshape(len(quaternions), PHI_SAMPLES, 8)  # (the closed form stretches to far poses)
        measure = 2 * np.pi * inside.mean(axis=1).sum(axis=1)  # per orientation, summed over branches
        np.testing.assert_allclose(values["phi_measure_mean"][cell], measure.mean(), atol=0.03)
        np.testing.assert_allclose(values["phi_measure_max"][cell], measure.max(), atol=0.05)
        margins = np.where(inside, _sampled_margin(model, scan.q.reshape(*inside.shape, 7)), -np.inf).max(axis=(1, 2))
        if fraction == 0:
            assert np.isnan(values["margin_max"][cell]) and values["best_orientation"][cell] == -1
            continue
        # the exact optimum is at least the best sample and beats it by no more than the sampling step allows
        assert values["margin_max"][cell] >= margins.max() - 1e-9
        assert values["margin_max"][cell] <= margins.max() + 0.01
        assert margins[values["best_orientation"][cell]] >= margins.max() - 0.01
        feasible = margins[np.isfinite(margins)]
        np.testing.assert_allclose(values["margin_mean"][cell], feasible.mean(), atol=0.01)
    assert values["shell_fraction"][-1] == 0  # the last cell lies beyond the hand's reach
    assert partly >= 1  # the cells test something between all and nothing


def test_beyond_the_hand_reach_nothing_is_reachable():
    model = load_model("human-arm-left")
    far = model.srs.shoulder + np.array([[hand_reach(model) * 1.001, 0.0, 0.0], [0.0, 0.0, -2.0]])
    values = map_cells(model, far, super_fibonacci(8))
    np.testing.assert_array_equal(values["shell_fraction"], 0.0)
    np.testing.assert_array_equal(values["reachable_fraction"], 0.0)
    np.testing.assert_array_equal(values["phi_measure_max"], 0.0)


def test_blocks_do_not_change_the_answer(monkeypatch):
    model = load_model("kuka-iiwa14")
    positions, quaternions = _cells(model), super_fibonacci(10)
    whole = map_cells(model, positions, quaternions)
    monkeypatch.setattr("swivel.maps.cells.POSES_PER_BLOCK", 7)  # one cell per resolve call
    for name, value in map_cells(model, positions, quaternions).items():
        np.testing.assert_array_equal(value, whole[name])

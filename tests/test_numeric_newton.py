"""Damped Newton presolve: the rotation log map (chain.rotation_vector), convergence from a near start, limits kept."""

from __future__ import annotations

import numpy as np
import pytest

from swivel import forward_kinematics, load_model
from swivel.kinematics.rotations import quaternion_to_matrix
from swivel.models.franka import franka_panda
from swivel.solvers.numeric.chain import chain_forward, chain_from_model, pose_errors, rotation_vector
from swivel.solvers.numeric.newton import damped_newton, damped_newton_batch


def _rotation(vector):
    angle = np.linalg.norm(vector)
    axis = vector / angle
    return quaternion_to_matrix(np.concatenate([[np.cos(angle / 2)], np.sin(angle / 2) * axis]))


@pytest.mark.parametrize("angle", [1e-10, 1e-5, 0.3, 2.0, np.pi - 1e-4, np.pi])
def test_rotation_log_inverts_the_exponential(angle):
    rng = np.random.default_rng(int(angle * 1000))
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    vector = rotation_vector(_rotation(angle * axis))
    np.testing.assert_allclose(_rotation(vector), _rotation(angle * axis), atol=1e-9)
    assert np.linalg.norm(vector) == pytest.approx(angle, abs=1e-9)


@pytest.mark.parametrize("model", [load_model("kuka-iiwa14"), franka_panda()], ids=lambda m: m.name)
def test_converges_from_a_near_start_inside_the_limits(model):
    chain = chain_from_model(model)
    rng = np.random.default_rng(7)
    converged = 0
    for q in rng.uniform(model.lower, model.upper, (20, 7)):
        pose = forward_kinematics(model, q).pose[0]
        start = np.clip(q + rng.normal(0, 0.1, 7), model.lower, model.upper)
        solution, steps = damped_newton(chain, pose, start, 1.0, 1.0, 1e-6, 1e-6)
        assert np.all(solution >= model.lower) and np.all(solution <= model.upper)
        position, orientation = pose_errors(chain_forward(chain, solution), pose)
        if position <= 1e-6 and orientation <= 1e-6:
            converged += 1
            assert steps <= 20
    assert converged >= 18  # a limit can block the straight Newton path; IPOPT handles those


@pytest.mark.parametrize("model", [load_model("kuka-iiwa14"), franka_panda()], ids=lambda m: m.name)
def test_compiled_batch_picks_the_first_seed_that_converges(model):
    chain = chain_from_model(model)
    rng = np.random.default_rng(8)
    for q in rng.uniform(model.lower, model.upper, (10, 7)):
        pose = forward_kinematics(model, q).pose[0]
        far = rng.uniform(model.lower, model.upper, (2, 7))
        near = np.clip(q + rng.normal(0, 0.05, 7), model.lower, model.upper)
        seeds = np.vstack([far, near])
        index, reached, steps = damped_newton_batch(chain, pose, seeds, 1.0, 1.0, 1e-6, 1e-6)
        assert index is not None and 0 <= index <= 2 and steps <= 21
        assert np.all(reached >= model.lower) and np.all(reached <= model.upper)
        position, orientation = pose_errors(chain_forward(chain, reached[index]), pose)
        assert position <= 1e-6 and orientation <= 1e-6
        # every other seed's best iterate is no worse than the seed itself
        for k in range(3):
            before = pose_errors(chain_forward(chain, seeds[k]), pose)
            after = pose_errors(chain_forward(chain, reached[k]), pose)
            assert np.hypot(*after) <= np.hypot(*before) * (1 + 1e-9) + 1e-12


def test_compiled_batch_position_only_and_a_half_turn():
    model = load_model("kuka-iiwa14")
    chain = chain_from_model(model)
    q = np.array([0.3, 0.6, -0.4, -1.2, 0.5, 0.9, 0.2])
    pose = forward_kinematics(model, q).pose[0]
    flipped = pose.copy()
    flipped[:3, :3] = pose[:3, :3] @ np.diag([-1.0, -1.0, 1.0])  # half a turn about the hand's z axis
    index, reached, _ = damped_newton_batch(chain, flipped, q[None], 1.0, 1.0, 1e-6, 1e-6)
    assert np.all(np.isfinite(reached))
    index, reached, _ = damped_newton_batch(chain, flipped, q[None] + 0.1, 1.0, 0.0, 1e-6, 1e-6)
    assert index == 0 and pose_errors(chain_forward(chain, reached[0]), flipped)[0] <= 1e-6


def test_compiled_kernel_takes_the_same_steps_as_the_numpy_reference():
    model = franka_panda()
    chain = chain_from_model(model)
    rng = np.random.default_rng(9)
    compared = 0
    for q in rng.uniform(model.lower, model.upper, (10, 7)):
        pose = forward_kinematics(model, q).pose[0]
        start = np.clip(q + rng.normal(0, 0.2, 7), model.lower, model.upper)
        reference, reference_steps = damped_newton(chain, pose, start, 1.0, 0.5, 1e-6, 1e-6)
        index, reached, steps = damped_newton_batch(chain, pose, start[None], 1.0, 0.5, 1e-6, 1e-6)
        if index is None:  # the same 20 steps without meeting the tolerance: the best iterate vs the last
            continue
        assert steps == reference_steps
        np.testing.assert_allclose(reached[0], reference, atol=1e-9)
        compared += 1
    assert compared >= 7

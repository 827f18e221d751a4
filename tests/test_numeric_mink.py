"""mink differential IK: the MuJoCo model's FK equals Swivel's, convergence from q0, limits, the step API."""

from __future__ import annotations

import numpy as np
import pytest

from swivel import InvalidInputError, forward_kinematics, load_model
from swivel.models.franka import franka_panda
from swivel.solvers.numeric.chain import chain_forward, chain_from_model, pose_errors
from swivel.solvers.numeric.mink_ik import MinkIKInput, differential_step, solve_mink
from swivel.solvers.numeric.mujoco_model import mujoco_hand_pose


def _models():
    return [load_model("kuka-iiwa14"), load_model("human-arm-left"), franka_panda()]


@pytest.mark.parametrize("model", _models(), ids=lambda m: m.name)
def test_mujoco_fk_equals_swivel_fk(model):
    chain = chain_from_model(model)
    rng = np.random.default_rng(1)
    for q in rng.uniform(model.lower, model.upper, (25, 7)):
        np.testing.assert_allclose(mujoco_hand_pose(chain, q), forward_kinematics(model, q).pose[0], atol=1e-12)


@pytest.mark.parametrize("model", _models(), ids=lambda m: m.name)
def test_converges_from_a_nearby_q0(model):
    chain = chain_from_model(model)
    rng = np.random.default_rng(2)
    for q in rng.uniform(model.lower, model.upper, (8, 7)):
        pose = forward_kinematics(model, q).pose[0]
        q0 = np.clip(q + rng.normal(0.0, 0.3, 7), model.lower, model.upper)
        result = solve_mink(chain, pose, MinkIKInput(q0=q0))
        assert result.converged, result.best
        solution = result.solutions[0]
        assert np.all(solution.q >= model.lower) and np.all(solution.q <= model.upper)
        position, orientation = pose_errors(forward_kinematics(model, solution.q).pose[0], pose)
        assert position <= 1e-6 and orientation <= 1e-6


def test_position_only_and_unreachable():
    model = load_model("kuka-iiwa14")
    chain = chain_from_model(model)
    pose = forward_kinematics(model, np.full(7, 0.3)).pose[0]
    result = solve_mink(chain, pose, MinkIKInput(orientation_weight=0.0))
    assert result.converged and result.solutions[0].position_error <= 1e-6
    far = np.eye(4)
    far[:3, 3] = [2.0, 0.0, 0.4]
    result = solve_mink(chain, far)
    assert not result.converged
    assert result.best.status in ("stalled", "max_iterations") and result.best.position_error > 0.5
    assert result.best.within_limits


def test_step_respects_velocity_and_position_limits_and_reduces_the_error():
    model = franka_panda()
    chain = chain_from_model(model)
    q = chain.centre()
    target = forward_kinematics(model, np.clip(q + 0.8, model.lower, model.upper)).pose[0]
    dt = 0.01
    before = sum(pose_errors(chain_forward(chain, q), target))
    for _ in range(50):
        q_next = differential_step(chain, q, target, dt)
        assert np.all(np.abs(q_next - q) <= chain.velocity * dt * (1 + 1e-6))
        assert np.all(q_next >= chain.lower) and np.all(q_next <= chain.upper)
        q = q_next
    assert sum(pose_errors(chain_forward(chain, q), target)) < 0.5 * before


def test_bad_input():
    chain = chain_from_model(load_model("kuka-iiwa14"))
    with pytest.raises(InvalidInputError, match="q0 must have 7 values"):
        solve_mink(chain, np.eye(4), MinkIKInput(q0=np.zeros(8)))
    with pytest.raises(InvalidInputError, match="dt"):
        differential_step(chain, np.zeros(7), np.eye(4), dt=0.0)
